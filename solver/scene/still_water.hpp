#pragma once
// The still water of a scene at t = 0: its level, depth, and the optional solitary wave
// laid on it (Boussinesq profile, e.g. Dean & Dalrymple, "Water Wave Mechanics", §11.2):
//   η(x) = A sech²(k (x − x0)),  k = sqrt(3A / (4h³)),  c = sqrt(g (h + A)),  u = c η / (h + η).
#include <optional>

#include "scene/scene.hpp"

namespace landslide::scene {

// Highest top of the water regions, or water.level when given; nullopt without water.
std::optional<double> still_water_level(const Scene& s);
// Lowest bottom of the water regions; nullopt without water.
std::optional<double> water_bottom(const Scene& s);
// level − bottom (0 without water).
double water_depth(const Scene& s);

struct SolitaryProfile {
  double amplitude, crest_x, depth, k, celerity;
  double eta(double x) const;       // m above still water
  double velocity(double x) const;  // horizontal, m/s
};
std::optional<SolitaryProfile> solitary_profile(const Scene& s);

}  // namespace landslide::scene
