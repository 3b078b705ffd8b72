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
    if (v_dot_x >= 0.0) return 0.0;
    const double mu = h * v_dot_x / (r2 + 0.01 * h * h);
    return (-alpha * c_mean * mu + beta * mu * mu) / rho_mean;
  }
};

}  // namespace landslide::physics
