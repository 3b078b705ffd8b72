#include "scene/still_water.hpp"

#include <cmath>

#include "geometry/polygon.hpp"
#include "scene/particle_layout.hpp"

namespace landslide::scene {

std::optional<double> still_water_level(const Scene& s) {
  if (s.water.level) return s.water.level;
  std::optional<double> top;
  for (const Region& r : s.water.regions) {
    const auto outline = region_outline(r);
    if (outline.size() < 3) continue;
    const double y = geometry::bounds(outline).max.y();
    if (!top || y > *top) top = y;
  }
  return top;
}

std::optional<double> water_bottom(const Scene& s) {
  std::optional<double> bottom;
  for (const Region& r : s.water.regions) {
    const auto outline = region_outline(r);
    if (outline.size() < 3) continue;
    const double y = geometry::bounds(outline).min.y();
    if (!bottom || y < *bottom) bottom = y;
  }
  return bottom;
}

double water_depth(const Scene& s) {
  const auto top = still_water_level(s), bottom = water_bottom(s);
  return (top && bottom && *top > *bottom) ? *top - *bottom : 0.0;
}

double SolitaryProfile::eta(double x) const {
  const double c = std::cosh(k * (x - crest_x));
  return amplitude / (c * c);
}

// A wave of permanent form carries the mass flux c η through the frame moving with it, over the
// depth h + η under its surface: u = c η/(h + η), uniform over the depth (u = c η/h gives the crest
// 20 % too much speed at A/h = 0.2, and it grows and sheds a trough:
// docs/notes/v6_solitary_wave_loss.md).
double SolitaryProfile::velocity(double x) const {
  const double e = eta(x);
  return celerity * e / (depth + e);
}

std::optional<SolitaryProfile> solitary_profile(const Scene& s) {
  if (!s.water.solitary_wave) return std::nullopt;
  const double h = water_depth(s);
  const double a = s.water.solitary_wave->amplitude;
  if (!(h > 0.0) || !(a > 0.0)) return std::nullopt;
  const double g = s.gravity.norm();
  return SolitaryProfile{a, s.water.solitary_wave->crest_x, h, std::sqrt(3.0 * a / (4.0 * h * h * h)),
                         std::sqrt(g * (h + a))};
}

}  // namespace landslide::scene
