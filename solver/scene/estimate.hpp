#pragma once
// Cost estimate of a scene: particles per phase (by generating the initial layout, after
// a cheap area bound rules out runaway counts), sound speeds, the binding time-step
// limit, steps and memory. Problems found on the way (over the particle limit, a body
// with no particle at this Δx) are reported through the checker.
#include "scene/checker.hpp"
#include "scene/scene.hpp"
#include "scene/validate.hpp"

namespace landslide::scene {

// Expected resident bytes per particle of each phase, from the solver's field lists.
struct MemoryModel {
  std::int64_t water = 136;
  std::int64_t soil = 240;
  std::int64_t rigid = 96;
  std::int64_t wall = 72;
};

// The water sound speed the solver will use: the scene's, or max(10 U_max, 10 sqrt(g H)).
double water_sound_speed(const Scene& s);
// U_max estimate used for c0 (MODEL.md §1.2): dam-break front, wave celerity, slide impact.
double expected_max_speed(const Scene& s);
// P-wave speed sqrt((K + 4G/3)/ρ) of a Drucker–Prager soil (MODEL.md §1.3).
double p_wave_speed(const DruckerPrager& m);

Estimate estimate_cost(Checker& c, const Scene& s, const Limits& limits, const MemoryModel& mem = {});

}  // namespace landslide::scene
