#pragma once
// The metadata a result file records about its run (scenario as submitted, solver version,
// active physics, kernel, integrator), the same for landslide-solve and the daemon.
#include "io/run_files.hpp"
#include "landslide/v1/scenario.pb.h"
#include "scene/scene.hpp"
#include "sim/config.hpp"

namespace landslide::scenefile {

io::RunMetadata run_metadata(const v1::Scenario& scenario, const scene::Scene& scene, const sim::Config<2>& config);

}  // namespace landslide::scenefile
