#include "run/loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace landslide::run {
namespace {

// Periodic events fire at k·interval, the first at t = 0: by time t (having fired at t)
// floor(t/interval) + 1 of them are done, and that count is the next one's index.
int fired_by(double t, double interval) {
  if (!(interval > 0.0)) return -1;
  return static_cast<int>(std::floor(t / interval + 1e-9)) + 1;
}

}  // namespace

template <int D>
sim::RunOutcome loop(sim::Simulation<D>& sim, probes::ProbeSet<D>& probes, io::Writer<D>* output,
                     Observer<D>& observer, const LoopOptions& options) {
  using clock = std::chrono::steady_clock;
  const auto& c = sim.config();
  const auto start = clock::now();
  auto last_progress = start;
  const std::int64_t first_step = sim.step_count();
  const double first_time = sim.time();
  // A fresh run starts with snapshot 0 due; a resumed one has written everything up to now.
  const bool fresh = sim.step_count() == 0;
  int snapshot = fresh ? (c.output_interval > 0.0 ? 0 : -1) : fired_by(sim.time(), c.output_interval);
  int checkpoint = fresh ? 1 : fired_by(sim.time(), c.checkpoint_interval);
  sim::RunOutcome out;

  auto elapsed = [&] { return std::chrono::duration<double>(clock::now() - start).count(); };
  auto progress = [&] {
    sim::Progress p;
    p.time = sim.time();
    p.end_time = c.end_time;
    p.dt = sim.dt();
    p.step = sim.step_count();
    p.fraction = std::min(1.0, sim.time() / c.end_time);
    p.wall_seconds = elapsed();
    p.set_rates(sim.time() - first_time, static_cast<double>(sim.step_count() - first_step),
                static_cast<double>(sim.size()));
    return p;
  };
  auto periodic_output = [&] {
    if (output && snapshot >= 0 && sim.time() + 1e-12 >= snapshot * c.output_interval) {
      output->snapshot(sim, snapshot);
      snapshot = fired_by(sim.time(), c.output_interval);
    }
    if (output && c.checkpoint_interval > 0.0 && sim.time() + 1e-12 >= checkpoint * c.checkpoint_interval) {
      output->checkpoint(sim, probes);
      checkpoint = fired_by(sim.time(), c.checkpoint_interval);
    }
  };

  if (const int n = probes.sample_due(sim)) observer.on_samples(probes, n);
  periodic_output();
  observer.on_progress(progress());

  while (sim.time() < c.end_time - 1e-12) {
    if (observer.should_stop()) {
      out.status = sim::RunStatus::Stopped;
      if (output) output->checkpoint(sim, probes);
      break;
    }
    if (auto d = sim.step()) {
      out.status = sim::RunStatus::Failed;
      out.diagnostic = d;
      break;
    }
    if (const int n = probes.sample_due(sim)) observer.on_samples(probes, n);
    periodic_output();
    if (std::chrono::duration<double>(clock::now() - last_progress).count() >= options.progress_interval) {
      last_progress = clock::now();
      observer.on_progress(progress());
    }
  }
  const sim::Progress last = progress();
  if (out.status != sim::RunStatus::Failed) observer.on_progress(last);
  out.steps = sim.step_count() - first_step;
  out.wall_seconds = last.wall_seconds;
  out.particle_steps_per_second = last.particle_steps_per_second;
  return out;
}

template sim::RunOutcome loop<2>(sim::Simulation<2>&, probes::ProbeSet<2>&, io::Writer<2>*, Observer<2>&,
                                 const LoopOptions&);
template sim::RunOutcome loop<3>(sim::Simulation<3>&, probes::ProbeSet<3>&, io::Writer<3>*, Observer<3>&,
                                 const LoopOptions&);

}  // namespace landslide::run
