#pragma once
// Wendland C2 kernel (Wendland 1995; Dehnen & Aly 2012), support 2h, q = r/h:
//   W(q) = α_D (1 − q/2)⁴ (2q + 1)  for 0 ≤ q < 2,  α_2 = 7/(4π h²), α_3 = 21/(16π h³).
// dW/dq = −5 α_D q (1 − q/2)³, so ∇ᵢWᵢⱼ = F (xᵢ − xⱼ) with F = −5 α_D (1 − q/2)³ / h², times
// grad_scale (1 here; the run's kernel is normalised on its lattice,
// lattice_gradient_normalisation.hpp).
#include <numbers>

namespace landslide::physics {

template <int D>
struct WendlandC2 {
  static constexpr double support = 2.0;
  double h, inv_h, alpha;
  double grad_scale = 1.0;

  explicit WendlandC2(double h_)
      : h(h_), inv_h(1.0 / h_),
        alpha(D == 2 ? 7.0 / (4.0 * std::numbers::pi * h_ * h_) : 21.0 / (16.0 * std::numbers::pi * h_ * h_ * h_)) {}

  // Selects, not branches (pair loops vectorise).
  double w(double r) const {
    const double q = r * inv_h;
    const double t = 1.0 - 0.5 * q;
    const double t2 = t * t;
    return q < 2.0 ? alpha * t2 * t2 * (2.0 * q + 1.0) : 0.0;
  }

  double grad_factor(double r) const {
    const double q = r * inv_h;
    const double t = 1.0 - 0.5 * q;
    return q < 2.0 ? -5.0 * grad_scale * alpha * t * t * t * inv_h * inv_h : 0.0;
  }
  // The cubic spline's signature for a shared 1/r; Wendland's F needs none.
  double grad_factor(double r, double /*inv_r*/) const { return grad_factor(r); }
};

}  // namespace landslide::physics
