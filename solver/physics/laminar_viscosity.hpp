#pragma once
// Laminar viscosity (Morris et al. 1997, in the form of Lo & Shao 2002 used by DualSPHysics),
// the pair contribution to particle i:
//   dvᵢ/dt += mⱼ 4ν (xᵢⱼ·∇ᵢWᵢⱼ) / ((ρᵢ + ρⱼ)(|xᵢⱼ|² + 0.01h²)) vᵢⱼ
// With ∇ᵢWᵢⱼ = F xᵢⱼ, xᵢⱼ·∇ᵢWᵢⱼ = F r² (F < 0, so the term damps vᵢⱼ).
namespace landslide::physics {

struct LaminarViscosity {
  double nu, h;

  // The scalar that multiplies vᵢⱼ.
  double factor(double m_j, double grad_factor, double r2, double rho_i, double rho_j) const {
    return m_j * 4.0 * nu * grad_factor * r2 / ((rho_i + rho_j) * (r2 + 0.01 * h * h));
  }
};

}  // namespace landslide::physics
