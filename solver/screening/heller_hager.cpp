#include "screening/heller_hager.hpp"

#include <cmath>
#include <numbers>

namespace landslide::screening {

std::vector<std::string> check_inputs(const SlideImpact& in) {
  std::vector<std::string> problems;
  auto positive = [&](const char* name, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) problems.push_back(std::string(name) + ": must be a finite number > 0");
  };
  positive("slide_speed", in.slide_speed);
  positive("slide_thickness", in.slide_thickness);
  positive("slide_volume", in.slide_volume);
  positive("slide_density", in.slide_density);
  positive("water_depth", in.water_depth);
  positive("channel_width", in.channel_width);
  positive("water_density", in.water_density);
  positive("gravity", in.gravity);
  if (!(in.slope_angle > 0.0 && in.slope_angle <= std::numbers::pi / 2)) {
    problems.push_back("slope_angle_deg: must be in (0, 90] degrees");
  }
  if (!(in.porosity >= 0.0 && in.porosity < 1.0)) problems.push_back("porosity: must be in [0, 1)");
  for (std::size_t i = 0; i < in.distances.size(); ++i) {
    if (!(in.distances[i] > 0.0) || !std::isfinite(in.distances[i])) {
      problems.push_back("distances[" + std::to_string(i) + "]: must be a finite number > 0");
    }
  }
  return problems;
}

Screening screen(const SlideImpact& in) {
  Screening out{};
  const double h = in.water_depth;
  const double sqrt_gh = std::sqrt(in.gravity * h);
  const double slide_mass = in.slide_density * in.slide_volume;
  out.froude = in.slide_speed / sqrt_gh;
  out.relative_thickness = in.slide_thickness / h;
  out.relative_mass = slide_mass / (in.water_density * in.channel_width * h * h);
  const double p = out.froude * std::sqrt(out.relative_thickness) * std::pow(out.relative_mass, 0.25) *
                   std::sqrt(std::cos(6.0 / 7.0 * in.slope_angle));
  out.impulse_product = p;
  out.max_amplitude = h * 4.0 / 9.0 * std::pow(p, 0.8);
  out.max_height = h * 5.0 / 9.0 * std::pow(p, 0.8);
  out.max_location = h * 5.5 * std::sqrt(p);
  out.max_period = 9.0 * std::sqrt(p) * std::sqrt(h / in.gravity);

  for (double x : in.distances) {
    WaveAt w{x, out.max_height, out.max_amplitude, out.max_period, x > out.max_location};
    if (w.beyond_peak) {
      const double xh = x / h;
      w.height = h * 0.75 * std::pow(p * std::pow(xh, -1.0 / 3.0), 0.8);
      w.amplitude = 0.8 * w.height;
      w.period = 9.0 * std::pow(p, 0.25) * std::pow(xh, 5.0 / 16.0) * std::sqrt(h / in.gravity);
    }
    out.at_distances.push_back(w);
  }

  // Validity box of the underlying experiments (VAW manual Table 3-2, 2D channel).
  const double deg = in.slope_angle * 180.0 / std::numbers::pi;
  auto range = [&](const std::string& name, double v, double lo, double hi) {
    out.ranges.push_back({name, v, lo, hi, v >= lo && v <= hi});
  };
  range("F", out.froude, 0.86, 6.83);
  range("S", out.relative_thickness, 0.09, 1.64);
  range("M", out.relative_mass, 0.11, 10.02);
  range("D", in.slide_density / in.water_density, 0.59, 1.72);
  range("V", in.slide_volume / (in.channel_width * h * h), 0.05, 5.94);
  range("B", in.channel_width / h, 0.74, 3.33);
  range("P", p, 0.17, 8.13);
  range("alpha", deg, 30.0, 90.0);
  range("n", in.porosity * 100.0, 30.7, 43.3);
  for (double x : in.distances) range("X", x / h, 2.7, 59.2);
  out.inside_validity = true;
  for (const auto& r : out.ranges) out.inside_validity = out.inside_validity && r.inside;
  return out;
}

}  // namespace landslide::screening
