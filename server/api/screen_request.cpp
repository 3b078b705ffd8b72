#include "api/screen_request.hpp"

#include <numbers>

namespace landslide::server {

screening::SlideImpact to_impact(const v1::ScreenRequest& r) {
  screening::SlideImpact in;
  in.slide_speed = r.slide_speed();
  in.slide_thickness = r.slide_thickness();
  in.slide_volume = r.slide_volume();
  in.slide_density = r.slide_density() != 0.0 ? r.slide_density() : 1620.0;
  in.water_depth = r.water_depth();
  in.slope_angle = r.slope_angle_deg() * std::numbers::pi / 180.0;
  in.channel_width = r.channel_width() != 0.0 ? r.channel_width() : 1.0;
  in.porosity = r.porosity() != 0.0 ? r.porosity() : 0.35;
  in.water_density = r.water_density() != 0.0 ? r.water_density() : 1000.0;
  in.distances.assign(r.distances().begin(), r.distances().end());
  return in;
}

v1::ScreenResponse to_proto(const screening::Screening& s) {
  v1::ScreenResponse out;
  out.set_froude(s.froude);
  out.set_relative_thickness(s.relative_thickness);
  out.set_relative_mass(s.relative_mass);
  out.set_impulse_product(s.impulse_product);
  out.set_max_amplitude(s.max_amplitude);
  out.set_max_height(s.max_height);
  out.set_max_location(s.max_location);
  out.set_max_period(s.max_period);
  for (const auto& w : s.at_distances) {
    auto* a = out.add_at_distances();
    a->set_x(w.x);
    a->set_height(w.height);
    a->set_amplitude(w.amplitude);
    a->set_period(w.period);
    a->set_beyond_peak(w.beyond_peak);
  }
  for (const auto& r : s.ranges) {
    auto* c = out.add_ranges();
    c->set_parameter(r.parameter);
    c->set_value(r.value);
    c->set_min(r.min);
    c->set_max(r.max);
    c->set_inside(r.inside);
  }
  out.set_inside_validity(s.inside_validity);
  return out;
}

}  // namespace landslide::server
