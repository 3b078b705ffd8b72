#pragma once
// Regularised Bingham fluid, the non-Newtonian comparison slide (issue 7; the paper compares its
// elasto-plastic slide with one): the stress is a function of the current state, not of its
// history,
//   σ = −p I + 2 μ_eff(γ̇) D',   D' = D − (tr D / 3) I,   γ̇ = √(2 D':D'),
//   μ_eff(γ̇) = μ_B + τ_y (1 − exp(−m γ̇)) / γ̇          (Papanastasiou 1987, J. Rheol. 31:385)
// which tends to μ_B + τ_y m as γ̇ → 0, so unyielded material is a very viscous fluid rather
// than a singular one; and p is the weakly compressible Tait pressure of the slide's own
// density (tait_eos.hpp, as the water). μ_eff never exceeds μ_B + τ_y m, which therefore sets
// the explicit viscous time-step limit 0.125 h² ρ / μ (scene/estimate.cpp, Simulation).
// As a slide material (slide_material.hpp) an evaluation leaves τ = 2 μ_eff D' in the
// stress-rate slot and the kick sets σ = τ − p(ρ) I; no pore pressure acts on it (its stress
// is total) and it keeps no stress history, only the accumulated shear strain ∫ γ̇/√3 dt.
#include <array>
#include <cmath>

#include "physics/jaumann_rate.hpp"
#include "physics/slide_material.hpp"
#include "physics/stress_tensor.hpp"
#include "physics/tait_eos.hpp"

namespace landslide::physics {

struct BinghamFluid {
  static constexpr std::string_view kName = "Bingham";
  static constexpr std::array kState{sph::Field::Stress, sph::Field::PlasticStrain};
  static constexpr bool kSkeleton = false;

  double yield_stress = 0.0;       // τ_y, Pa
  double plastic_viscosity = 0.0;  // μ_B, Pa s
  double regularisation = 100.0;   // m, s
  TaitEos eos{1000.0, 1.0};

  double max_viscosity() const { return plastic_viscosity + yield_stress * regularisation; }

  // μ_eff at shear rate γ̇; the series 1 − e^{−x} ≈ x − x²/2 keeps it exact for tiny γ̇.
  double viscosity(double shear_rate) const {
    const double x = regularisation * shear_rate;
    const double yield_part = x < 1e-6 ? yield_stress * regularisation * (1.0 - 0.5 * x)
                                       : yield_stress * -std::expm1(-x) / shear_rate;
    return plastic_viscosity + yield_part;
  }

  static double shear_rate(const Tensor3& strain_rate) {
    const Tensor3 dev = deviator(strain_rate);
    return std::sqrt(2.0 * (dev.array() * dev.array()).sum());
  }

  // The deviatoric (viscous) stress 2 μ_eff D' for a strain rate D.
  Tensor3 deviatoric_stress(const Tensor3& strain_rate) const {
    return 2.0 * viscosity(shear_rate(strain_rate)) * deviator(strain_rate);
  }

  // σ = τ − p(ρ) I from the deviatoric stress τ and the density.
  Tensor3 stress(const Tensor3& deviatoric, double rho) const {
    return deviatoric - eos.pressure(rho) * Tensor3::Identity();
  }

  double signal_speed(double) const { return eos.c0; }
  double max_kinematic_viscosity(double density) const { return max_viscosity() / density; }

  // τ for the velocity gradient L (the spin does not enter a stress that has no history), and
  // γ̇/√3 = √(2/3 D':D'), the soil's measure of shear.
  MaterialRate rates(const Tensor3&, const Tensor3& velocity_gradient) const {
    const Tensor3 d = strain_rate(velocity_gradient);
    return {deviatoric_stress(d), shear_rate(d) * (1.0 / std::sqrt(3.0))};
  }

  // σ = τ − p(ρ) I from the τ of the last evaluation: the previous stress and Δt do not enter.
  Tensor3 update(const Tensor3&, const Tensor3& viscous_stress, double, double rho) const {
    return stress(viscous_stress, rho);
  }
};

static_assert(SlideMaterial<BinghamFluid>);

}  // namespace landslide::physics
