#pragma once
// Isotropic linear elasticity, rate form (Bui et al. 2008, eq. 8 without the plastic part):
//   σ̇ᵉ = 2G ė + K ε̇_kk I,   ė = ε̇ − (ε̇_kk/3) I,
//   K = E / (3(1 − 2ν)),  G = E / (2(1 + ν)),
// with the P-wave modulus M = K + 4G/3 setting the soil sound speed c_P = √(M/ρ) that
// limits the time step (docs/physics.md §1.6).
#include <cmath>

#include "physics/stress_tensor.hpp"

namespace landslide::physics {

struct ElasticModuli {
  double bulk = 0.0;   // K, Pa
  double shear = 0.0;  // G, Pa

  static ElasticModuli from_young(double youngs_modulus, double poisson_ratio) {
    return {youngs_modulus / (3.0 * (1.0 - 2.0 * poisson_ratio)), youngs_modulus / (2.0 * (1.0 + poisson_ratio))};
  }
  double p_wave_modulus() const { return bulk + 4.0 * shear / 3.0; }
  double p_wave_speed(double density) const { return std::sqrt(p_wave_modulus() / density); }

  // σ̇ᵉ for a strain rate ε̇ (symmetric).
  Tensor3 elastic_rate(const Tensor3& strain_rate) const {
    const double volumetric = strain_rate.trace();
    return 2.0 * shear * deviator(strain_rate) + (bulk * volumetric) * Tensor3::Identity();
  }
};

}  // namespace landslide::physics
