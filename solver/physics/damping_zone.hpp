#pragma once
// Sponge layer absorbing waves at a truncated end: over the layer the velocity relaxes
// towards zero at a rate growing quadratically from 0 at x_start to `strength` at x_end,
//   v ← v · max(0, 1 − Δt · s ((x − x_start)/(x_end − x_start))²)
// (a quadratic ramp, as in the damping zones of DualSPHysics and SPHinXsys, avoids
// reflecting at the layer's start).
#include <algorithm>

namespace landslide::physics {

struct DampingZone {
  double x_start, x_end, strength;

  // Multiplier for the velocity of a particle at horizontal position x over a step dt.
  double factor(double x, double dt) const {
    const double s = (x - x_start) / (x_end - x_start);
    if (s <= 0.0) return 1.0;
    const double ramp = std::min(s, 1.0);
    return std::max(0.0, 1.0 - dt * strength * ramp * ramp);
  }
};

}  // namespace landslide::physics
