#pragma once
// Empirical screening of landslide-generated impulse waves in a 2D channel:
// Heller & Hager (2010), "Impulse product parameter in landslide generated impulse waves",
// J. Waterway Port Coastal Ocean Eng. 136(3):145, as transcribed in the VAW manual
// (Heller, Hager & Minor 2009, VAW-Mitteilung 211, Eqs. 3.12-3.19) and Evers et al. (2019).
//
//   F = V_s / sqrt(g h),  S = s / h,  M = m_s / (ρ_w b h²)
//   P = F S^(1/2) M^(1/4) cos(6α/7)^(1/2)
//   a_M/h = (4/9) P^(4/5),  H_M/h = (5/9) P^(4/5),  x_M/h = (11/2) P^(1/2),  T_M sqrt(g/h) = 9 P^(1/2)
//   x > x_M:  H(x)/h = (3/4) [P (x/h)^(-1/3)]^(4/5),  a(x) = 0.8 H(x),  T(x) sqrt(g/h) = 9 P^(1/4) (x/h)^(5/16)
//
// The near-field maxima and the far-field decay law do not join at x_M (H(x_M)/H_M = 1.125
// at P = 0.13, 0.777 at P = 2.08), so at x <= x_M the maxima are reported, never the decay law.
#include <string>
#include <vector>

namespace landslide::screening {

struct SlideImpact {
  double slide_speed = 0.0;      // V_s, m/s
  double slide_thickness = 0.0;  // s, m
  double slide_volume = 0.0;     // bulk V, m^3
  double slide_density = 1620.0; // bulk ρ_s, kg/m^3
  double water_depth = 0.0;      // h, m
  double slope_angle = 0.0;      // α, rad
  double channel_width = 1.0;    // b, m
  double porosity = 0.35;        // n, only range-checked
  double water_density = 1000.0; // ρ_w, kg/m^3
  double gravity = 9.81;         // m/s^2
  std::vector<double> distances; // x, m
};

struct RangeCheck {
  std::string parameter;
  double value, min, max;
  bool inside;
};

struct WaveAt {
  double x, height, amplitude, period;
  bool beyond_peak;
};

struct Screening {
  double froude, relative_thickness, relative_mass, impulse_product;
  double max_amplitude, max_height, max_location, max_period;
  std::vector<WaveAt> at_distances;
  std::vector<RangeCheck> ranges;
  bool inside_validity;
};

// Input problems (non-positive depth, speed, ...) as "field: message" strings; empty when usable.
std::vector<std::string> check_inputs(const SlideImpact& in);

// Requires check_inputs(in) to be empty.
Screening screen(const SlideImpact& in);

}  // namespace landslide::screening
