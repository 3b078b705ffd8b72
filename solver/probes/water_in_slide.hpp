#pragma once
// Water inside a slide: how many water particles sit more than Δx inside the slide, the measure
// of "no water particle may end up inside the slide by more than Δx". A water particle i counts
// when, over its neighbours j within 2h (itself and particles lost from the run left out),
//   Σ_{j in a slide} W_ij > 0.9 Σ_j W_ij      and      Σ_j W_ij ≥ ¾ Σ_lattice W,
// with the cubic spline at h = 1.21Δx, whatever kernel the run uses, so that the count means the
// same in every run; Σ_lattice W is the sum around a particle of a full square (cubic) lattice
// of spacing Δx. On that lattice a water particle in the first row above a flat slide surface
// scores a share of 0.32, one that took the place of a surface slide particle 0.68, and one
// 1.5Δx deep 0.99: above 0.9 means more than Δx inside. The fullness condition leaves out a
// drop among a few grains thrown into the air (5 neighbours, where a particle inside anything
// has about 20). Walls count as not slide, so water caught between a slide and its bed is
// under the slide, not inside it.
#include <cmath>
#include <cstdint>
#include <memory>

#include "physics/cubic_spline.hpp"
#include "physics/lattice_gradient_normalisation.hpp"
#include "physics/trapped_water_drainage.hpp"
#include "scene/particle_layout.hpp"
#include "sph/cell_grid.hpp"
#include "sph/particle_store.hpp"

namespace landslide::probes {

template <int D>
class WaterInSlide {
 public:
  static constexpr double kSmoothingRatio = 1.21;

  WaterInSlide(double dx, const sph::Vec<D>& grid_lo, const sph::Vec<D>& grid_hi)
      : h_(kSmoothingRatio * dx), kernel_(h_), lo_(grid_lo), hi_(grid_hi),
        inside_{physics::lattice_kernel_sum<D>(kernel_, dx), dx} {}

  // The count over the water particles inside [lo, hi]. Bins the particles on its own grid (the
  // run's is stale once the store is re-sorted), allocated at the first call.
  std::int64_t count(const sph::ParticleStore<D>& store, const sph::Vec<D>& lo, const sph::Vec<D>& hi) {
    constexpr auto kWater = static_cast<std::uint8_t>(scene::Phase::Water);
    constexpr auto kSoil = static_cast<std::uint8_t>(scene::Phase::Soil);
    constexpr auto kLost = static_cast<std::uint8_t>(scene::Phase::Lost);
    const std::size_t n = store.size();
    const sph::Vec<D>* x = store.vec(sph::Field::Position);
    const std::uint8_t* phase = store.u8(sph::Field::Phase);
    if (!grid_) grid_ = std::make_unique<sph::CellGrid<D>>(lo_, hi_, h_, n, 2);
    grid_->build(x, n);
    const double support2 = 4.0 * h_ * h_;
    std::int64_t inside = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (phase[i] != kWater || grid_->parked(i) || !sph::in_box<D>(x[i], lo, hi)) continue;
      double all = 0.0, slide = 0.0;
      grid_->for_each_within(i, x, support2, [&](std::size_t j, double r2) {
        if (phase[j] == kLost) return;
        const double w = kernel_.w(std::sqrt(r2));
        all += w;
        if (phase[j] == kSoil) slide += w;
      });
      if (inside_.trapped(slide, all)) ++inside;
    }
    return inside;
  }

 private:
  double h_;
  physics::CubicSpline<D> kernel_;
  sph::Vec<D> lo_, hi_;
  physics::TrappedWaterDrainage inside_;  // the one test of "more than Δx inside", shared with the drainage
  std::unique_ptr<sph::CellGrid<D>> grid_;
};

}  // namespace landslide::probes
