#pragma once
// Density diffusion in the continuity equation (δ-SPH family), the pair contribution to i:
//   Dᵢ += 2δ h c0 ψᵢⱼ (xⱼᵢ·∇ᵢWᵢⱼ)/|xᵢⱼ|² Vⱼ,   Vⱼ = mⱼ/ρⱼ.
// With ∇ᵢWᵢⱼ = F xᵢⱼ this is −2δ h c0 ψᵢⱼ F Vⱼ.
//  * Molteni & Colagrossi (2009): ψᵢⱼ = ρⱼ − ρᵢ.
//  * Fourtakas et al. (2019): only the dynamic part, ψᵢⱼ = (ρⱼ − ρᵢ) − (ρⱼᴴ − ρᵢᴴ), with the
//    hydrostatic difference ρⱼᴴ − ρᵢᴴ = ρ0 [(1 + ε)^(1/γ) − 1], ε = ρ0 g (yᵢ − yⱼ)/B, so still
//    water under gravity feels no diffusion (Molteni–Colagrossi drifts it at the free surface).
//    Within a kernel support ε ≲ 10⁻³, so the power is expanded to second order,
//    ε/γ − (γ−1)ε²/(2γ²), which is exact to ~10⁻¹⁰ and keeps pow() out of the pair loop.

namespace landslide::physics {

struct DensityDiffusion {
  double coefficient;  // 2 δ h c0
  bool hydrostatic_correction;
  double rho0, g_over_b;  // ρ0 and ρ0 |g| / B (B of the Tait EOS)
  double inv_gamma;

  // dy = yᵢ − yⱼ (vertical, up).
  double rate(double rho_i, double rho_j, double dy, double grad_factor, double volume_j) const {
    double psi = rho_j - rho_i;
    if (hydrostatic_correction) psi -= rho0 * hydrostatic_ratio(g_over_b * dy);
    return -coefficient * psi * grad_factor * volume_j;
  }

  // (1 + ε)^(1/γ) − 1 to second order in ε.
  double hydrostatic_ratio(double eps) const { return eps * inv_gamma * (1.0 - 0.5 * (1.0 - inv_gamma) * eps); }
};

}  // namespace landslide::physics
