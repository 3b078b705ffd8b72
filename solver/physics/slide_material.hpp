#pragma once
// The contract every slide material keeps (after CB-Geo mpm's materials/material.h: a stress
// update over named state variables), so that a new material is one header plus its tests.
// A material M is a small value type, its constants resolved once at set-up, and declares
//   M::kName           its name, for logs and messages;
//   M::kState          the particle fields that carry its history (sph/particle_fields.hpp):
//                      the stress kick advances exactly these, and each is checkpointed, so a
//                      resumed run repeats the continuous one;
//   M::kSkeleton       its stress is a granular skeleton's: effective (the pore pressure acts
//                      beside it) and a history that the stress diffusion and the Shepard
//                      filter may smooth; false for a fluid whose stress is total and a
//                      function of the current state;
//   signal_speed(ρ)    the fastest wave it carries at density ρ, for the CFL limit, m/s;
//   max_kinematic_viscosity(ρ)  the largest μ/ρ it reaches, for the viscous limit
//                      Δt ≤ 0.125 h²/ν (0: none), m²/s;
// and, when it has a stress (Field::Stress among its state), for the pair loops' σ:
//   rates(σ, L)        what an evaluation leaves in the stress-rate slot for the velocity
//                      gradient L = ∂v/∂x (3×3; ε̇ and ω from jaumann_rate.hpp) and its
//                      equivalent plastic (or viscous) shear strain rate;
//   update(σ, σ̇, Δt, ρ)  the stress after a kick of Δt, inside its admissible region.
// A material without a stress (rigid) takes no part in the soil's pair sums: it moves as one
// body. The list of materials a run knows is sim/config.hpp's SlideLaw.
#include <algorithm>
#include <concepts>
#include <string_view>

#include "physics/stress_tensor.hpp"
#include "sph/particle_fields.hpp"

namespace landslide::physics {

// One particle's output of rates(): σ̇ (or what the material keeps in its slot) and the
// equivalent shear strain rate √(2/3 ė:ė) of its plastic or viscous flow, 1/s.
struct MaterialRate {
  Tensor3 stress_rate;
  double plastic_rate = 0.0;
};

template <typename M>
constexpr bool has_state(sph::Field field) {
  return std::find(M::kState.begin(), M::kState.end(), field) != M::kState.end();
}

// A resumed run repeats the continuous one only if every state variable is checkpointed.
template <typename M>
constexpr bool state_is_checkpointed() {
  return std::all_of(M::kState.begin(), M::kState.end(), [](sph::Field f) { return sph::spec(f).checkpoint; });
}

template <typename M>
concept SlideMaterial = requires(const M& m, double x) {
  { M::kName } -> std::convertible_to<std::string_view>;
  { M::kState.size() } -> std::convertible_to<std::size_t>;
  { M::kSkeleton } -> std::convertible_to<bool>;
  { m.signal_speed(x) } -> std::same_as<double>;
  { m.max_kinematic_viscosity(x) } -> std::same_as<double>;
} && state_is_checkpointed<M>() && (!has_state<M>(sph::Field::Stress) || requires(const M& m, const Tensor3& t, double x) {
  { m.rates(t, t) } -> std::same_as<MaterialRate>;
  { m.update(t, t, x, x) } -> std::same_as<Tensor3>;
});

}  // namespace landslide::physics
