#pragma once
// The end-of-run summary of landslide-solve, as text for people and JSON for scripts:
// particle counts, steps, simulated time, wall time, particle-steps per second, and per
// gauge / probe summaries.
#include <string>

#include "probes/probe_set.hpp"
#include "sim/run_outcome.hpp"
#include "sim/simulation.hpp"

namespace landslide::app {

std::string summary_json(const sim::Simulation<2>& sim, const probes::ProbeSet<2>& probes,
                         const sim::RunOutcome& outcome, double threshold, const std::string& result);
std::string summary_text(const sim::Simulation<2>& sim, const probes::ProbeSet<2>& probes,
                         const sim::RunOutcome& outcome, double threshold, const std::string& result);

}  // namespace landslide::app
