#pragma once
// Cost estimate of a scene: particles per phase (by generating the initial layout, after
// a cheap area bound rules out runaway counts), sound speeds, the binding time-step
// limit, steps and memory. Problems found on the way (over the particle limit, a body
// with no particle at this Δx) are reported through the checker.
#include "geometry/polygon.hpp"
#include "scene/checker.hpp"
#include "scene/scene.hpp"
#include "scene/validate.hpp"
#include "sph/particle_store.hpp"

namespace landslide::scene {

// Resident bytes per particle: the field table's storage plus the grid's two indices. Every
// phase shares one store; a scene with soil gives every particle the soil group's fields.
struct MemoryModel {
  static constexpr std::int64_t kGridBytes = 8;
  std::int64_t water = static_cast<std::int64_t>(sph::ParticleStore<2>::bytes_per_particle(sph::FieldGroup::Core)) + kGridBytes;
  std::int64_t soil = water + static_cast<std::int64_t>(sph::ParticleStore<2>::bytes_per_particle(sph::FieldGroup::Soil));
  std::int64_t rigid = water;
  std::int64_t wall = water;
  // Every particle, when the scene's water drifts with XSPH.
  std::int64_t xsph = static_cast<std::int64_t>(sph::ParticleStore<2>::bytes_per_particle(sph::FieldGroup::Xsph));
  // Every particle, when the soil's stress diffusion is the consistent one.
  std::int64_t stress_gradient =
      static_cast<std::int64_t>(sph::ParticleStore<2>::bytes_per_particle(sph::FieldGroup::StressGradient));
  // Every particle, when the interface coupling's unlike-pair separation is on.
  std::int64_t separation = static_cast<std::int64_t>(sph::ParticleStore<2>::bytes_per_particle(sph::FieldGroup::Separation));
};

// The height of water the sound speed must hold up: from the water's bottom to its top or the
// still-water level, whichever is higher.
double column_height(const Scene& s);
// The water sound speed the solver will use: the scene's, or max(10 U_max, 10 sqrt(g H)).
double water_sound_speed(const Scene& s);
// U_max estimate used for c0 (docs/physics.md §1.2): dam-break front, wave celerity, slide impact.
double expected_max_speed(const Scene& s);
// P-wave speed sqrt((K + 4G/3)/ρ) of a Drucker–Prager soil (docs/physics.md §1.3).
double p_wave_speed(const DruckerPrager& m);
// A Bingham slide's weakly compressible sound speed: the water's c0 where there is water (one
// speed for both fluids), else 10 U_max.
double bingham_sound_speed(const Scene& s);

// `poll` is called every few thousand lattice points of the layout walk (a Budget's hook).
Estimate estimate_cost(Checker& c, const Scene& s, const Limits& limits, const MemoryModel& mem = {},
                       const geometry::Poll& poll = {});

}  // namespace landslide::scene
