#pragma once
// Kernel gradient normalised on the particle lattice.
//   An SPH gradient reproduces a linear field f = a·x exactly when the kernel's first moment
//     M_ab = Σⱼ Vⱼ (xⱼ − xᵢ)_a (∇ᵢWᵢⱼ)_b
//   is the identity (the first-order consistency condition; Bonet & Lok 1999, CMAME 180:97,
//   correct it particle by particle). The continuous integral is the identity; the sum over the
//   square (cubic) lattice the particles start on is not, and it is isotropic, M = m I:
//     m = −Δx^D Σ_{k ∈ Z^D, k ≠ 0} F(|k| Δx) (k₀ Δx)²,   F = (dW/dr)/r,
//   e.g. m = 0.9927 for the 2D cubic spline at h = 1.21 Δx (1.0105 at 1.3 Δx). Still water then
//   settles where the discrete pressure gradient carries its weight, at a pressure ρ g (H − y)/m:
//   0.7 % high at the floor of a tank.
// Dividing ∇W by m (one constant for the run) makes the lattice's pressure gradient, continuity
// and velocity gradient exact for linear fields. Every pair term keeps its antisymmetry, so
// momentum is conserved as before; the kernel values W (densities, probes, walls) are untouched.
#include <array>
#include <cmath>

namespace landslide::physics {

// Calls f(k, |k|²) for every lattice offset k ≠ 0 with every |k_d| ≤ ⌈2h/Δx⌉ (the cube round the kernel's support).
template <int D, typename Kernel, typename F>
void for_each_lattice_offset(const Kernel& kernel, double dx, F&& f) {
  const int reach = static_cast<int>(std::ceil(Kernel::support * kernel.h / dx));
  std::array<int, D> k;
  k.fill(-reach);
  while (true) {
    double r2 = 0.0;
    for (int d = 0; d < D; ++d) r2 += double(k[d]) * k[d];
    if (r2 > 0.0) f(k, r2);
    int d = 0;
    while (d < D && ++k[d] > reach) k[d++] = -reach;
    if (d == D) break;
  }
}

// m for `kernel` (with grad_scale = 1) on the lattice of spacing dx in D dimensions.
template <int D, typename Kernel>
double lattice_gradient_moment(const Kernel& kernel, double dx) {
  double sum = 0.0;
  for_each_lattice_offset<D>(kernel, dx, [&](const std::array<int, D>& k, double r2) {
    const double x0 = k[0] * dx;
    sum += kernel.grad_factor(std::sqrt(r2) * dx) * x0 * x0;
  });
  return -std::pow(dx, D) * sum;
}

// Σ_{k ≠ 0} W(|k| Δx): the kernel sum around a particle of a full lattice of spacing dx, itself
// left out (the reference a neighbourhood's fullness is measured against).
template <int D, typename Kernel>
double lattice_kernel_sum(const Kernel& kernel, double dx) {
  double sum = 0.0;
  for_each_lattice_offset<D>(kernel, dx, [&](const std::array<int, D>&, double r2) { sum += kernel.w(std::sqrt(r2) * dx); });
  return sum;
}

// The kernel with its gradient divided by its lattice moment.
template <int D, typename Kernel>
Kernel normalised_on_lattice(Kernel kernel, double dx) {
  kernel.grad_scale = 1.0;
  kernel.grad_scale = 1.0 / lattice_gradient_moment<D>(kernel, dx);
  return kernel;
}

}  // namespace landslide::physics
