#pragma once
// Shepard re-interpolation of the soil stress, a stress regularisation applied every N steps
// (docs/physics.md §1.3; Nguyen et al. 2017, Landslides 14:69–81, use MLS or Shepard filters so):
//   σ̃ᵢ = Σⱼ σⱼ Vⱼ Wᵢⱼ / Σⱼ Vⱼ Wᵢⱼ,   Vⱼ = mⱼ/ρⱼ,
// over the particles of i's own slide within the kernel support, i itself included (W(0)).
// Zero-order consistent: a uniform stress is kept exactly. A checkerboard is averaged away,
// and so is part of any curvature of the stress field (the filter's cost). The Drucker–Prager
// admissible set is convex, so averaging admissible stresses gives an admissible one.
#include "physics/stress_tensor.hpp"

namespace landslide::physics {

template <int D>
struct ShepardStressSums {
  static constexpr int K = kStressComponents<D>;
  double weight = 0.0;
  double stress[K] = {};

  // One particle j (i itself too) of volume V_j at kernel value W_ij.
  void add(double volume, double w, const double* stress_j) {
    const double vw = volume * w;
    weight += vw;
    for (int c = 0; c < K; ++c) stress[c] += vw * stress_j[c];
  }
  // The filtered stress; `fallback` (i's own) where nothing was summed.
  void result(const double* fallback, double* out) const {
    for (int c = 0; c < K; ++c) out[c] = weight > 0.0 ? stress[c] / weight : fallback[c];
  }
};

}  // namespace landslide::physics
