#include "scenefile/scenario_record.hpp"

#include "scenefile/scene_file.hpp"

namespace landslide::scenefile {

io::ScenarioRecord scenario_record(const v1::Scenario& scenario) {
  io::ScenarioRecord record;
  record.json = scenario_to_json(scenario, false);
  v1::Scenario resumable = scenario;
  resumable.mutable_run()->clear_end_time();
  resumable.mutable_run()->clear_output_interval();
  resumable.mutable_run()->clear_checkpoint_interval();
  resumable.mutable_run()->clear_threads();
  record.resume_json = scenario_to_json(resumable, false);
  record.name = scenario.name();
  return record;
}

}  // namespace landslide::scenefile
