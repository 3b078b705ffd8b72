#pragma once
// A rigid slide (the rigid block/wedge comparison model, issue 7): stress-free, it moves as
// one body, either by prescribed keyframes (prescribed_motion.hpp: only the water feels it) or
// sliding freely, one translating body under gravity, the water's reaction and wall contact
// (rigid_body_contact.hpp):
//   M dV/dt = M g + Σᵢ mᵢ aᵢ^water + wall contact,   every particle's v = V.
// As a slide material (slide_material.hpp) it keeps no state and has no stress update, takes
// no part in the soil's pair sums and limits the time step by no wave speed of its own.
#include <array>
#include <optional>
#include <string_view>

#include "physics/prescribed_motion.hpp"
#include "physics/slide_material.hpp"

namespace landslide::physics {

struct RigidSlide {
  static constexpr std::string_view kName = "rigid";
  static constexpr std::array<sph::Field, 0> kState{};
  static constexpr bool kSkeleton = false;

  bool free_sliding = false;       // moved by gravity, water and walls, not keyframes
  std::optional<double> basal_mu;  // free sliding: tan δ; nullopt = the touching walls' own
  PrescribedMotion motion;         // not free sliding

  double signal_speed(double) const { return 0.0; }
  double max_kinematic_viscosity(double) const { return 0.0; }
};

static_assert(SlideMaterial<RigidSlide>);

}  // namespace landslide::physics
