#pragma once
// XSPH (Monaghan 1989, JCP 82:1; docs/physics.md §1.2): particles drift with a locally averaged
// velocity instead of their own,
//   dxᵢ/dt = vᵢ + ε Σⱼ Vⱼ (vⱼ − vᵢ) Wᵢⱼ,   Vⱼ = mⱼ/ρⱼ,
// while the momentum equation keeps vᵢ. The correction is a smoothing of the drift only:
// neighbours moving together are left alone, a particle running against its neighbours is
// held back, which keeps particles from streaming through each other at high speed (and
// water from streaming into a slide: the remedy list of docs/physics.md §4 for interface penetration).
// ε = 0.5 is the value in circulation (tiSPHi, Chrono::FSI).
#include "sph/vec.hpp"

namespace landslide::physics {

// One neighbour's part of ε Σⱼ Vⱼ (vⱼ − vᵢ) Wᵢⱼ; v_ij = vᵢ − vⱼ.
template <int D>
inline sph::Vec<D> xsph_velocity(double epsilon, double volume_j, double w_ij, const sph::Vec<D>& v_ij) {
  return (-epsilon * volume_j * w_ij) * v_ij;
}

}  // namespace landslide::physics
