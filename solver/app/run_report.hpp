#pragma once
// The end-of-run summary of landslide-solve, as text for people and JSON for scripts:
// particle counts, steps, simulated time, wall time, particle-steps per second, and per
// gauge / probe summaries.
#include <string>

#include "run/dimension.hpp"
#include "sim/run_outcome.hpp"

namespace landslide::app {

std::string summary_json(const run::Simulation& sim, const run::ProbeSet& probes,
                         const sim::RunOutcome& outcome, double threshold, const std::string& result);
std::string summary_text(const run::Simulation& sim, const run::ProbeSet& probes,
                         const sim::RunOutcome& outcome, double threshold, const std::string& result);

}  // namespace landslide::app
