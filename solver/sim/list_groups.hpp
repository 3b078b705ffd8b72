#pragma once
// The run's neighbour lists (sph/neighbour_lists.hpp) and their groups: a particle's partners
// split by the partner's phase, so that every interaction loops over its own partners without
// a phase test. Water and soil list every phase; a wall lists the water and the soil it
// extrapolates from.
#include "sph/neighbour_lists.hpp"

namespace landslide::sim {

inline constexpr int kListWater = 0, kListSoil = 1, kListWall = 2;

template <int D>
using Lists = sph::NeighbourLists<D, 3>;

}  // namespace landslide::sim
