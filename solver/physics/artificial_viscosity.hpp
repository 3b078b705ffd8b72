#pragma once
// Monaghan (1992) artificial viscosity, the pair contribution to particle i:
//   dvᵢ/dt += −mⱼ Πᵢⱼ ∇ᵢWᵢⱼ,
//   Πᵢⱼ = (−α c̄ᵢⱼ μᵢⱼ + β μᵢⱼ²) / ρ̄ᵢⱼ  when vᵢⱼ·xᵢⱼ < 0 (approaching), else 0,
//   μᵢⱼ = h vᵢⱼ·xᵢⱼ / (|xᵢⱼ|² + 0.01 h²),  c̄, ρ̄ the pair means.
namespace landslide::physics {

struct ArtificialViscosity {
  double alpha, beta, h;

  // Π for a pair, given vᵢⱼ·xᵢⱼ and |xᵢⱼ|²; 0 for separating pairs.
  double pi(double v_dot_x, double r2, double c_mean, double rho_mean) const {
    const double denom = r2 + eps2();
    return pi_q(v_dot_x, denom, 1.0 / (denom * rho_mean), c_mean, rho_mean);
  }
  // The same from denom = |xᵢⱼ|² + 0.01 h² and q = 1/(denom ρ̄), so that one division serves
  // both quotients (μ = h vᵢⱼ·xᵢⱼ ρ̄ q, 1/ρ̄ = denom q) and a pair loop can share it with the
  // kernel's 1/r. A select, not a branch, so pair loops vectorise.
  double pi_q(double v_dot_x, double denom, double q, double c_mean, double rho_mean) const {
    const double mu = h * v_dot_x * rho_mean * q;
    return v_dot_x < 0.0 ? mu * (-alpha * c_mean + beta * mu) * denom * q : 0.0;
  }
  double eps2() const { return 0.01 * h * h; }
};

}  // namespace landslide::physics
