#pragma once
// The run loop: steps a simulation to its end time, samples probes at their intervals,
// writes snapshots and checkpoints through an io::Writer, and reports to an Observer, which
// can also stop the run (cancel, shutdown). It sits above sim/ and probes/, which it joins,
// so neither of them needs the other's run-time view.
#include "io/writer.hpp"
#include "probes/probe_set.hpp"
#include "sim/progress.hpp"
#include "sim/run_outcome.hpp"
#include "sim/simulation.hpp"

namespace landslide::run {

template <int D>
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on_progress(const sim::Progress&) {}
  // Called after probes took `new_samples` samples.
  virtual void on_samples(const probes::ProbeSet<D>&, int /*new_samples*/) {}
  virtual bool should_stop() { return false; }
};

struct LoopOptions {
  double progress_interval = 0.5;  // s of wall time between on_progress calls
};

template <int D>
sim::RunOutcome loop(sim::Simulation<D>& sim, probes::ProbeSet<D>& probes, io::Writer<D>* output,
                     Observer<D>& observer, const LoopOptions& options = {});

extern template sim::RunOutcome loop<2>(sim::Simulation<2>&, probes::ProbeSet<2>&, io::Writer<2>*, Observer<2>&,
                                        const LoopOptions&);
extern template sim::RunOutcome loop<3>(sim::Simulation<3>&, probes::ProbeSet<3>&, io::Writer<3>*, Observer<3>&,
                                        const LoopOptions&);

}  // namespace landslide::run
