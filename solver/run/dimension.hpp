#pragma once
// The dimension the front ends (landslide-solve, the daemon) run, chosen here once. It is 2:
// sim::setup_2d sets up plane scenes, and sim::unsupported refuses 3D ones until the 3D
// set-up exists; the solver itself is dimension-generic (Simulation<3> runs its smoke case).
#include "probes/probe_set.hpp"
#include "sim/simulation.hpp"

namespace landslide::run {

inline constexpr int kDim = 2;
using Simulation = sim::Simulation<kDim>;
using ProbeSet = probes::ProbeSet<kDim>;

}  // namespace landslide::run
