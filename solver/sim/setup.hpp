#pragma once
// From a validated scene to a run: the configuration (physics plan, numerics, probes) and
// the initial particles (lattice layout; hydrostatic pressure and density in the water,
// the solitary wave's surface and velocity where the scene has one; the soil's initial stress).
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "scene/scene.hpp"
#include "sim/config.hpp"
#include "sim/progress.hpp"

namespace landslide::sim {

struct Setup2 {
  Config<2> config;
  InitialParticles<2> particles;
};

// Why this solver cannot run a valid scene yet (soil, rigid or Bingham slides; 3D), naming
// the field; nullopt when it can.
std::optional<std::string> unsupported(const scene::Scene& scene);

// What the settling of a slide's initial stress (initial_settling.hpp) reports while it runs,
// for a front end that shows it or may stop it. Both are asked every few hundred steps:
// `should_stop` true throws SetupStopped; `progress` gets the pre-phase's Progress (settling
// set), at most once per `interval` seconds of wall time, and once when it is done.
struct SettlingWatch {
  std::function<bool()> should_stop;
  std::function<void(const Progress&)> progress;
  double interval = 0.5;
};
struct SetupStopped : std::runtime_error {
  SetupStopped() : std::runtime_error("stopped while settling the initial stress") {}
};

// Throws std::invalid_argument naming the field when the scene asks for something this
// solver cannot run yet (3D scenes; see unsupported()), or when the settling of a slide's
// initial stress fails. `threads` > 0 overrides the scene's run.threads (the settling runs
// on them). `settle` false skips the settling, for a run about to be resumed from a
// checkpoint (which holds the settled stress already).
Setup2 setup_2d(const scene::Scene& scene, int threads = 0, bool settle = true, const SettlingWatch& watch = {});

}  // namespace landslide::sim
