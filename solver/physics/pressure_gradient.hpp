#pragma once
// Symmetric SPH pressure gradient (Monaghan 1992), the pair contribution to particle i:
//   dvᵢ/dt += −mⱼ (pᵢ/ρᵢ² + pⱼ/ρⱼ²) ∇ᵢWᵢⱼ
// Antisymmetric in i ↔ j, so pair forces cancel and momentum is conserved.
#include "sph/vec.hpp"

namespace landslide::physics {

// The scalar that multiplies ∇ᵢWᵢⱼ; callers fold it with other scalar terms before one
// vector multiply.
inline double pressure_gradient_factor(double m_j, double p_over_rho2_i, double p_over_rho2_j) {
  return -m_j * (p_over_rho2_i + p_over_rho2_j);
}

}  // namespace landslide::physics
