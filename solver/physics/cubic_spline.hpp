#pragma once
// Cubic B-spline kernel, Monaghan & Lattanzio (1985), support 2h, q = r/h:
//   W(q) = α_D [1 − 3/2 q² + 3/4 q³]   for 0 ≤ q < 1
//        = α_D 1/4 (2 − q)³            for 1 ≤ q < 2,   0 otherwise,
//   α_2 = 10/(7π h²), α_3 = 1/(π h³).
// grad_factor returns F with ∇ᵢWᵢⱼ = F · (xᵢ − xⱼ), i.e. F = (dW/dr)/r, finite as r → 0, times
// grad_scale (1 here; the run's kernel is normalised on its lattice,
// lattice_gradient_normalisation.hpp).
#include <numbers>

namespace landslide::physics {

template <int D>
struct CubicSpline {
  static constexpr double support = 2.0;  // in units of h
  double h, inv_h, alpha;
  double grad_scale = 1.0;

  explicit CubicSpline(double h_)
      : h(h_), inv_h(1.0 / h_),
        alpha(D == 2 ? 10.0 / (7.0 * std::numbers::pi * h_ * h_) : 1.0 / (std::numbers::pi * h_ * h_ * h_)) {}

  // Both pieces are evaluated and one is selected (no branch), so pair loops vectorise; the
  // unselected piece may be infinite at r = 0 and is discarded.
  double w(double r) const {
    const double q = r * inv_h;
    const double t = 2.0 - q;
    const double inner = alpha * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double outer = alpha * 0.25 * t * t * t;
    return q < 1.0 ? inner : (q < 2.0 ? outer : 0.0);
  }
  double grad_factor(double r) const { return grad_factor(r, 1.0 / r); }
  // The same with 1/r given (a pair loop that shares one division among its quotients).
  double grad_factor(double r, double inv_r) const {
    const double q = r * inv_h;
    const double t = 2.0 - q;
    // dW/dq = α(−3q + 9/4 q²) for q < 1;  −3/4 α (2 − q)² for 1 ≤ q < 2.  F = dW/dq / (h r).
    const double inner = grad_scale * alpha * (-3.0 + 2.25 * q) * inv_h * inv_h;
    const double outer = -0.75 * grad_scale * alpha * t * t * inv_h * inv_r;
    return q < 1.0 ? inner : (q < 2.0 ? outer : 0.0);
  }
};

}  // namespace landslide::physics
