#pragma once
// Heller & Hager's prediction for the bundled fast slide (scenes/fast_slide_subaerial.yaml):
// 0.8 m × 0.15 m of granulate (1620 kg/m³, porosity 0.39) on a 45° ramp into h = 0.3 m, meeting
// the water at `speed`; the impact speed they would take for a launch speed; and the crest a
// run makes, measured as bench/heller_hager.py does.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "scene_run.hpp"
#include "screening/heller_hager.hpp"

namespace landslide::testing {

inline screening::Screening fast_slide_formula(double speed) {
  screening::SlideImpact in;
  in.slide_speed = speed;
  in.slide_thickness = 0.15;
  in.slide_volume = 0.8 * 0.15;
  in.slide_density = 1620.0;
  in.water_depth = 0.3;
  in.slope_angle = std::numbers::pi / 4.0;
  in.channel_width = 1.0;
  in.porosity = 0.39;
  return screening::screen(in);
}

// The largest crest over the gauges that lasts 25 ms (probes::sustained_crest): splash
// crossing a gauge for a sample or two (a 0.9 m "crest" in 0.3 m of water at 6.6 m/s impact)
// is not the wave, whose crest lasts 0.2 s and more (the report takes the same).
inline double filtered_max_crest(const SceneRun& r, const std::vector<std::string>& gauges) {
  double best = -std::numeric_limits<double>::infinity();
  for (const auto& name : gauges) best = std::max(best, probes::sustained_crest(r.series(name)));
  return best;
}

// The scene's slide (0.8 m × 0.15 m, its lower edge 0.4728 m up the 45° ramp from the
// shoreline) reaches the still-water level with its centroid at Heller & Hager's V_s: the
// launch speed plus the drop with the bed's 24° friction.
inline double impact_speed(double launch) {
  const double drop = (0.4728 + 0.4 + 0.075) / std::numbers::sqrt2;
  const double slope = std::numbers::pi / 4.0;
  const double bed = 24.0 * std::numbers::pi / 180.0;
  return std::sqrt(launch * launch + 2.0 * 9.81 * drop * (1.0 - std::tan(bed) / std::tan(slope)));
}

}  // namespace landslide::testing
