#pragma once
// Drucker–Prager elastic–perfectly plastic soil (Bui et al. 2008, Int. J. Numer. Anal. Meth.
// Geomech. 32:1537; docs/physics.md §1.3), tension positive:
//   yield        f = √J2 + α_φ I1 − k_c,
//   plane-strain Mohr–Coulomb fit  α_φ = tanφ/√(9 + 12 tan²φ),  k_c = 3c/√(9 + 12 tan²φ),
//   potential    g = √J2 + α_ψ I1 with α_ψ = 3 sinψ (Bui 2008) or tanψ/√(9 + 12 tan²ψ)
//                (the α_ψ form of current SPHinXsys); the scene picks one and the result
//                file records it,
//   multiplier   λ̇ = [3α_φ K ε̇_kk + (G/√J2) s:ε̇] / (9 α_φ α_ψ K + G), clamped to λ̇ ≥ 0
//                (unloading is elastic), active only on the yield surface,
//   plastic rate σ̇ᵖ = λ̇ [3K α_ψ I + (G/√J2) s],
//   return       after every stress update: tension cracking (I1 moved to the apex k_c/α_φ
//                when −α_φ I1 + k_c < 0), then radial scaling s ← r s, r = (−α_φ I1 + k_c)/√J2
//                when r < 1.
// With α_ψ = 3 sinψ the formulas are Bui's own (27 α_φ K sinψ + G, 9K sinψ I).
// As a slide material (slide_material.hpp) the stress is objective: dσ/dt = σ̊ + ω σ − σ ω
// (jaumann_rate.hpp), advanced by σ ← return_map(σ + Δt dσ/dt); its state is σ and the
// accumulated equivalent plastic strain ∫ λ̇/√3 dt.
#include <algorithm>
#include <array>
#include <cmath>

#include "physics/jaumann_rate.hpp"
#include "physics/linear_elasticity.hpp"
#include "physics/slide_material.hpp"
#include "physics/stress_tensor.hpp"

namespace landslide::physics {

enum class DilatancyForm { Bui2008, AlphaPsi };

struct DruckerPrager {
  static constexpr std::string_view kName = "Drucker-Prager";
  static constexpr std::array kState{sph::Field::Stress, sph::Field::PlasticStrain};
  static constexpr bool kSkeleton = true;

  ElasticModuli elastic;
  double alpha_phi = 0.0;  // α_φ
  double k_c = 0.0;        // Pa
  double alpha_psi = 0.0;  // α_ψ of the plastic potential

  // Plane-strain fit: α = tan a / √(9 + 12 tan² a).
  static double plane_strain_alpha(double angle) {
    const double t = std::tan(angle);
    return t / std::sqrt(9.0 + 12.0 * t * t);
  }

  static DruckerPrager make(double youngs_modulus, double poisson_ratio, double friction, double cohesion,
                            double dilatancy, DilatancyForm form) {
    DruckerPrager m;
    m.elastic = ElasticModuli::from_young(youngs_modulus, poisson_ratio);
    const double t = std::tan(friction);
    m.alpha_phi = plane_strain_alpha(friction);
    m.k_c = 3.0 * cohesion / std::sqrt(9.0 + 12.0 * t * t);
    m.alpha_psi = form == DilatancyForm::Bui2008 ? 3.0 * std::sin(dilatancy) : plane_strain_alpha(dilatancy);
    return m;
  }

  // −α_φ I1 + k_c: the largest √J2 the soil carries at this mean stress.
  double strength(double i1) const { return k_c - alpha_phi * i1; }
  double yield(const Tensor3& stress) const {
    return std::sqrt(second_invariant(stress)) - strength(first_invariant(stress));
  }

  struct Rate {
    Tensor3 stress_rate;  // constitutive (objective) rate σ̊ = σ̇ᵉ − σ̇ᵖ
    double multiplier;    // λ̇ ≥ 0
  };

  // The constitutive rate at a stress state (on or inside the surface) for a strain rate.
  Rate rate(const Tensor3& stress, const Tensor3& strain_rate) const {
    Rate out{elastic.elastic_rate(strain_rate), 0.0};
    const double j2 = second_invariant(stress);
    const double sqrt_j2 = std::sqrt(j2);
    constexpr double kTinyJ2 = 1e-20;  // Pa²: below this the deviator has no direction
    // On the surface within a relative 1e-6 (the return mapping leaves it exactly there,
    // up to rounding).
    const double f_tol = 1e-6 * (std::abs(k_c) + std::abs(alpha_phi * first_invariant(stress)) + 1e-12);
    if (j2 <= kTinyJ2 || yield(stress) < -f_tol) return out;
    const Tensor3 s = deviator(stress);
    const double k = elastic.bulk, g = elastic.shear;
    const double s_dot_e = (s.array() * strain_rate.array()).sum();
    const double lambda =
        (3.0 * alpha_phi * k * strain_rate.trace() + (g / sqrt_j2) * s_dot_e) / (9.0 * alpha_phi * alpha_psi * k + g);
    if (!(lambda > 0.0)) return out;  // elastic unloading (and NaN-safe)
    out.multiplier = lambda;
    out.stress_rate -= lambda * ((3.0 * k * alpha_psi) * Tensor3::Identity() + (g / sqrt_j2) * s);
    return out;
  }

  // Puts a trial stress back into the admissible region (in place).
  void return_map(Tensor3& stress) const {
    double i1 = first_invariant(stress);
    if (strength(i1) < 0.0 && alpha_phi > 0.0) {
      const double shift = (i1 - k_c / alpha_phi) / 3.0;
      stress.diagonal().array() -= shift;
      i1 = k_c / alpha_phi;
    }
    const double sqrt_j2 = std::sqrt(second_invariant(stress));
    const double limit = std::max(0.0, strength(i1));
    if (sqrt_j2 > limit) {
      const double r = limit / sqrt_j2;
      stress = r * deviator(stress) + (i1 / 3.0) * Tensor3::Identity();
    }
  }

  double signal_speed(double density) const { return elastic.p_wave_speed(density); }
  double max_kinematic_viscosity(double) const { return 0.0; }

  // The Jaumann rate dσ/dt for a velocity gradient L, and λ̇/√3 = √(2/3 ėᵖ:ėᵖ) for this
  // potential.
  MaterialRate rates(const Tensor3& stress, const Tensor3& velocity_gradient) const {
    const Rate constitutive = rate(stress, strain_rate(velocity_gradient));
    return {constitutive.stress_rate + jaumann_rotation(stress, spin_rate(velocity_gradient)),
            constitutive.multiplier * (1.0 / std::sqrt(3.0))};
  }

  Tensor3 update(const Tensor3& stress, const Tensor3& stress_rate, double dt, double) const {
    Tensor3 trial = stress + dt * stress_rate;
    return_map(trial);
    return trial;
  }
};

static_assert(SlideMaterial<DruckerPrager>);

}  // namespace landslide::physics
