#pragma once
// The run loop: steps a simulation to its end time, samples probes at their intervals,
// writes snapshots and checkpoints through an Output, and reports to an Observer, which
// can also stop the run (cancel, shutdown). The daemon drives the same loop with its own
// observer and output.
#include <chrono>
#include <optional>
#include <string>

#include "probes/probe_set.hpp"
#include "sim/progress.hpp"
#include "sim/simulation.hpp"

namespace landslide::sim {

template <int D>
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on_progress(const Progress&) {}
  // Called after probes took `new_samples` samples.
  virtual void on_samples(const probes::ProbeSet<D>&, int /*new_samples*/) {}
  virtual bool should_stop() { return false; }
};

template <int D>
class Output {
 public:
  virtual ~Output() = default;
  virtual void snapshot(const Simulation<D>& sim, int index) = 0;
  virtual void checkpoint(const Simulation<D>& sim, const probes::ProbeSet<D>& probes) = 0;
};

enum class RunStatus { Completed, Stopped, Failed };

struct RunOutcome {
  RunStatus status = RunStatus::Completed;
  std::optional<Diagnostic> diagnostic;
  std::int64_t steps = 0;  // steps taken in this call (a resumed run counts from its restart)
  double wall_seconds = 0.0;
  double particle_steps_per_second = 0.0;  // every particle the step updates, walls included
};

struct RunOptions {
  double progress_interval = 0.5;  // s of wall time between on_progress calls
};

template <int D>
RunOutcome run(Simulation<D>& sim, probes::ProbeSet<D>& probes, Output<D>* output, Observer<D>& observer,
               const RunOptions& options = {});

extern template RunOutcome run<2>(Simulation<2>&, probes::ProbeSet<2>&, Output<2>*, Observer<2>&, const RunOptions&);
extern template RunOutcome run<3>(Simulation<3>&, probes::ProbeSet<3>&, Output<3>*, Observer<3>&, const RunOptions&);

}  // namespace landslide::sim
