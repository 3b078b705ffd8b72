#pragma once
// Short-range wall repulsion, a safety net under the Adami boundary (after Monaghan & Kajtar
// 2009, in the form of docs/physics.md §1.5): for a fluid particle closer to a wall particle than
// the lattice spacing Δp, an acceleration along xᵢⱼ
//   a = 0.01 c0² χ(r) f(q) / r,   χ = 1 − r/Δp,   q = 2r/Δp,
//   f = 2/3 (q < 2/3),  2q − 3/2 q² (2/3 ≤ q < 1),  ½ (2 − q)² (1 ≤ q < 2).
// Particles at rest sit one Δp from the first wall layer, where χ = 0, so the net is slack in
// still water; it catches isolated spray whose extrapolated wall pressure is ~0.
namespace landslide::physics {

struct WallRepulsion {
  double c0_sq_scaled;  // 0.01 c0²
  double dp;            // lattice spacing Δp

  // Magnitude of the acceleration divided by r (so that a = factor · xᵢⱼ); 0 beyond Δp.
  double factor(double r) const {
    if (r >= dp || r <= 0.0) return 0.0;
    const double chi = 1.0 - r / dp;
    const double q = 2.0 * r / dp;
    double f;
    if (q < 2.0 / 3.0) f = 2.0 / 3.0;
    else if (q < 1.0) f = 2.0 * q - 1.5 * q * q;
    else f = 0.5 * (2.0 - q) * (2.0 - q);
    return c0_sq_scaled * chi * f / (r * r);
  }
};

}  // namespace landslide::physics
