#pragma once
// From a validated scene to a run: the configuration (physics plan, numerics, probes) and
// the initial particles (lattice layout; hydrostatic pressure and density in the water,
// the solitary wave's surface and velocity where the scene has one).
#include <optional>
#include <string>

#include "scene/scene.hpp"
#include "sim/config.hpp"

namespace landslide::sim {

struct Setup2 {
  Config<2> config;
  InitialParticles<2> particles;
};

// Why this solver cannot run a valid scene yet (soil, rigid or Bingham slides; 3D), naming
// the field; nullopt when it can.
std::optional<std::string> unsupported(const scene::Scene& scene);

// Throws std::invalid_argument naming the field when the scene asks for something this
// solver cannot run yet (soil, rigid or Bingham slides; 3D scenes).
Setup2 setup_2d(const scene::Scene& scene);

}  // namespace landslide::sim
