#pragma once
// Tait equation of state for weakly compressible water (Monaghan 1994; Batchelor 1967):
//   p = B [(ρ/ρ0)^γ − 1],  B = ρ0 c0² / γ,  γ = 7,
// and its inverse ρ = ρ0 (1 + p/B)^(1/γ) for wall particles and hydrostatic initialisation.
#include <cmath>

namespace landslide::physics {

struct TaitEos {
  double rho0, c0, b;
  static constexpr double gamma = 7.0;

  TaitEos(double rho0_, double c0_) : rho0(rho0_), c0(c0_), b(rho0_ * c0_ * c0_ / gamma) {}

  double pressure(double rho) const {
    const double r = rho / rho0;
    const double r2 = r * r;
    const double r4 = r2 * r2;
    return b * (r4 * r2 * r - 1.0);  // (ρ/ρ0)^7 by multiplication: pow() is slow here
  }

  double density(double p) const { return rho0 * std::pow(1.0 + p / b, 1.0 / gamma); }

  // Sound speed at density ρ: c² = dp/dρ = c0² (ρ/ρ0)^(γ−1).
  double sound_speed(double rho) const { return c0 * std::pow(rho / rho0, 0.5 * (gamma - 1.0)); }
};

}  // namespace landslide::physics
