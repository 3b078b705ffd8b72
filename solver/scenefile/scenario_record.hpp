#pragma once
// The scenario as the files of its run record it (io::ScenarioRecord), the same for
// landslide-solve and the daemon; the run layer (run/run.hpp) adds the solver's side.
#include "io/run_files.hpp"
#include "landslide/v1/scenario.pb.h"

namespace landslide::scenefile {

io::ScenarioRecord scenario_record(const v1::Scenario& scenario);

}  // namespace landslide::scenefile
