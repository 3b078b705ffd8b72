#include "scenefile/run_metadata.hpp"

#include <algorithm>

#include "scenefile/scene_file.hpp"

#ifndef LANDSLIDE_VERSION
#error "LANDSLIDE_VERSION must be defined by the build"
#endif

namespace landslide::scenefile {

io::RunMetadata run_metadata(const v1::Scenario& scenario, const scene::Scene& scene, const sim::Config<2>& config) {
  io::RunMetadata meta;
  meta.scenario_json = scenario_to_json(scenario, false);
  v1::Scenario resumable = scenario;
  resumable.mutable_run()->clear_end_time();
  resumable.mutable_run()->clear_output_interval();
  resumable.mutable_run()->clear_checkpoint_interval();
  resumable.mutable_run()->clear_threads();
  meta.resume_json = scenario_to_json(resumable, false);
  meta.scenario_name = scenario.name();
  meta.solver_version = LANDSLIDE_VERSION;
  meta.physics = config.plan.describe();
  if (std::any_of(scene.slides.begin(), scene.slides.end(), scene::settles_initial_stress)) {
    meta.physics.emplace_back("soil: initial stress by damped gravity loading before t = 0 (SETTLE)");
  }
  meta.kernel = scene.numerics.kernel == scene::Kernel::WendlandC2 ? "wendland_c2" : "cubic_spline";
  meta.integrator = "kick_drift_kick";
  return meta;
}

}  // namespace landslide::scenefile
