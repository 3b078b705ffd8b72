#pragma once
// How a run of the solver ended, as the run loop (run/loop.hpp) reports it and the result
// file (io/run_files.hpp) records it.
#include <cstdint>
#include <optional>

#include "sim/diagnostic.hpp"

namespace landslide::sim {

enum class RunStatus { Completed, Stopped, Failed };

struct RunOutcome {
  RunStatus status = RunStatus::Completed;
  std::optional<Diagnostic> diagnostic;
  std::int64_t steps = 0;  // steps taken in this call (a resumed run counts from its restart)
  double wall_seconds = 0.0;
  double particle_steps_per_second = 0.0;  // every particle the step updates, walls included
};

}  // namespace landslide::sim
