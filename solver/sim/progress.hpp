#pragma once
// How far a run has come, as its observers see it: the run loop reports the simulated time,
// and the settling of a slide's initial stress before t = 0 (initial_settling.hpp) reports its
// pre-phase in the same terms, with `settling` set (time and end_time then the pre-phase's).
#include <algorithm>
#include <cstdint>

namespace landslide::sim {

struct Progress {
  double time = 0.0, end_time = 0.0, dt = 0.0, fraction = 0.0;
  std::int64_t step = 0;
  double wall_seconds = 0.0, eta_seconds = 0.0;
  double particle_steps_per_second = 0.0;
  bool settling = false;

  // ETA and throughput from what the phase has done in wall_seconds: `done` simulated seconds
  // of `end_time - time` still to go, `steps` steps of `particles` particles.
  void set_rates(double done, double steps, double particles) {
    eta_seconds = done > 0.0 ? std::max(0.0, wall_seconds * (end_time - time) / done) : 0.0;
    particle_steps_per_second = wall_seconds > 0.0 ? steps * particles / wall_seconds : 0.0;
  }
};

}  // namespace landslide::sim
