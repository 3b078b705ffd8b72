#pragma once
// Drainage of water that a slide has closed round, under the interface coupling (docs/physics.md §1.4
// option B, soil_water_coupling.hpp). That coupling treats the slide as impermeable, so a water
// particle the soil has closed round on every side is held where it is: the unlike-pair
// separation pushes it from every side and the pushes cancel (docs/notes/water_enclosed_by_slide.md: 1–2 such particles
// in the fine V8 and H1 runs). A real slide is permeable and a pocket of water smaller than Δx
// drains out of it; the model cannot resolve that flow, so it moves the pocket out a lattice
// site at a time. A water particle w is trapped when, over its neighbours within the kernel's
// support (itself left out),
//   S_w = Σ_soil W_wj / Σ_j W_wj > 0.9     and     Σ_j W_wj ≥ ¾ Σ_lattice W,
// the measure of "more than Δx inside the slide" (probes/water_in_slide.hpp, which uses the
// cubic spline at h = 1.21Δx, the default kernel) on a full neighbourhood; it then trades places
// with the soil particle s above it that is nearest to the vertical among those within 1.5Δx,
//   x_w ↔ x_s   for the s of largest cos θ = (y_s − y_w)/r_ws, which must exceed 1/2 (θ < 60°),
// every other field (velocity, density, stress) staying with its particle, and only while the
// pocket is in compression, p_w > 0: a closing skeleton squeezes its pore water out, so a
// pocket at positive pressure drains, whereas water at suction sits in a gap a dilating
// skeleton has opened and is drawing water into (negative excess pore pressure), the opposite
// flow, which a trade would reverse. Upward because the
// pocket is lighter than the soil about it: a column of the slide ends at its top, which is in
// water or air, so repeated trades always lead out. Mass and momentum are unchanged; the
// potential energy changes by (m_w − m_s) |g| (y_s − y_w), which is negative for soil denser
// than water, so the closure only ever takes energy out. The trade's rule is ours; its effect
// is counted (Simulation::drained_count, the summary's water_drained) so a run shows how much
// of its result it owes to it. The compression condition came from a dilating slide: before it,
// a water particle at −12 kPa was traded up through 16 grains and the first of them, traded
// down into the gap, thinned out until the run blew up. Even so, the slow slide at Δx = 1 cm
// blew up at 1.76 s with it on, again from a traded grain thinned to 0.01 ρₛ₀ in a loosened
// deposit; the soil density floor (soil_density_floor.hpp) stops that, and the run now ends
// with no water inside. On by default wherever the separation is (numerics.interface_drainage;
// the validation report runs with it since 2026-12-24).
#include <cmath>

#include "sph/vec.hpp"

namespace landslide::physics {

struct TrappedWaterDrainage {
  static constexpr double kSlideShare = 0.9;
  static constexpr double kFullness = 0.75;
  static constexpr double kReach = 1.5;         // partner within this many Δx
  static constexpr double kMinCosine = 0.5;     // and within 60° of the vertical

  double full_sum;  // Σ_lattice W: the kernel sum around a particle of a full lattice of spacing Δx
  double dx;

  // Trapped: more than Δx inside the slide, with a full neighbourhood (a drop among a few
  // grains thrown into the air is not a pocket).
  bool trapped(double soil_sum, double all_sum) const {
    return all_sum >= kFullness * full_sum && soil_sum > kSlideShare * all_sum;
  }

  // Only a pocket in compression drains (above); water at suction stays where it is.
  static bool squeezed(double water_pressure) { return water_pressure > 0.0; }

  // How good a trade partner a soil particle at x_s − x_w = d is: cos θ to the vertical, or a
  // negative number where it may not be one. vertical is the axis gravity acts along.
  template <int D>
  double partner_score(const sph::Vec<D>& d, int vertical) const {
    const double r = d.norm();
    if (!(r > 0.0) || r > kReach * dx) return -1.0;
    const double c = d[vertical] / r;
    return c > kMinCosine ? c : -1.0;
  }
};

}  // namespace landslide::physics
