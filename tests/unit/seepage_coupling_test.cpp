// physics/seepage_coupling.hpp on hand-computed numbers: Darcy and Ergun drag coefficients, the
// porosity of a dilating skeleton, the drag's relaxation, one water–soil pair whose forces
// must cancel, and the skeleton's buoyancy as the sum of those pairs' reactions.
#include "physics/seepage_coupling.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "physics/cubic_spline.hpp"
#include "sph/vec.hpp"

namespace landslide::physics {
namespace {

const SeepageCoupling kWater{8.0e-4 * 1000.0, 1000.0, 1.0e-3, 9.81};

TEST(SeepageCoupling, DarcyDragIsNSquaredRhoGOverK) {
  const SeepageSoil sand{0.4, 1600.0, 1.0e-3, 0.0};
  // 0.4² · 1000 · 9.81 / 1e-3
  EXPECT_NEAR(kWater.beta(sand, 0.4, 3.0), 1.5696e6, 1e-6);
}

TEST(SeepageCoupling, ErgunDragAddsTheViscousAndTheInertialTerms) {
  const SeepageSoil granulate{0.39, 1620.0, 0.0, 0.004};
  // 150 · 1e-3 · 0.61² / (0.39² · 0.004²) = 22 935.16; 1.75 · 0.61 · 1000 · 1 / (0.39 · 0.004) = 684 294.9
  EXPECT_NEAR(kWater.beta(granulate, 0.39, 0.0), 22935.16, 0.05);
  EXPECT_NEAR(kWater.beta(granulate, 0.39, 1.0), 22935.16 + 684294.87, 0.1);
}

TEST(SeepageCoupling, PorosityOpensAsTheSkeletonDilates) {
  const SeepageSoil sand{0.4, 1600.0, 1.0e-3, 0.0};
  EXPECT_NEAR(sand.porosity(1600.0), 0.4, 1e-12);
  EXPECT_NEAR(sand.porosity(1500.0), 1.0 - 0.6 * 1500.0 / 1600.0, 1e-12);  // 0.4375
  EXPECT_NEAR(sand.porosity(4000.0), 0.05, 1e-12);                        // held above 0
}

TEST(SeepageCoupling, RelaxationIsOneForSlowDragAndStopsTheSlipAtMostForStiff) {
  EXPECT_NEAR(SeepageCoupling::relaxation(0.0), 1.0, 1e-15);
  EXPECT_NEAR(SeepageCoupling::relaxation(1.0), 1.0 - std::exp(-1.0), 1e-15);
  // κΔt = 50: unrelaxed, the drag would reverse the slip 49 times over within the step; relaxed,
  // it removes 1 − e^{−50} of it.
  EXPECT_NEAR(50.0 * SeepageCoupling::relaxation(50.0), 1.0, 1e-15);
}

TEST(SeepageCoupling, AWaterSoilPairPushesTheWaterOutAlongGradNAndItsForcesCancel) {
  // Water i (m = 0.8 kg/m, ρ̄ = 600, p = 2000 Pa) and soil s (mₛ = 0.648, ρ̄ₛ = 1620, so
  // Vₛ = 4e-4 m², n = 0.4) at x_is = (0.01, 0), ∇W = f x_is with f = −100 m⁻⁴, W = 1000 m⁻².
  const double f = -100.0, w = 1000.0, vol_s = 4.0e-4, n_s = 0.4, rho_bar = 600.0, m_s = 0.648;
  const sph::Vec<2> x_is(0.01, 0.0), v_is(-0.5, 0.2);
  const double pf = kWater.pressure_factor(2000.0, rho_bar, n_s, vol_s, f);
  EXPECT_NEAR(pf, 2000.0 / 600.0 * 0.6 * 4.0e-4 * 100.0, 1e-12);  // 0.08 > 0: away from the soil
  const double df = SeepageCoupling::drag_factor(1.0e6, vol_s, w, rho_bar, 0.5);
  EXPECT_NEAR(df, -0.5 * 4.0e-4 * 1.0e6 * 1000.0 / 600.0, 1e-9);  // −333.3 1/s: against the slip
  const sph::Vec<2> a_water = pf * x_is + df * v_is;
  // The soil's side, as interactions/soil_water.hpp writes it: (m_w/mₛ)(pf x_si + df v_si) with
  // the same factors.
  const sph::Vec<2> a_soil = (kWater.water_mass / m_s) * (pf * (-x_is) + df * (-v_is));
  EXPECT_NEAR((kWater.water_mass * a_water + m_s * a_soil).norm(), 0.0, 1e-12);
}

// A soil particle (n = 0.4, ρ̄ₛ = 1590) amid pore water on its Δx/√n lattice at the pressure
// ρ_w g (1 − y) and the partial density n ρ_w: the reactions of the water's p∇n pulls, summed as
// the soil's pass sums them, are its buoyancy −(1 − n)∇p/ρ̄ₛ = 0.6 · 9810/1590 = 3.70 m/s² upwards,
// once (a second −∇((1 − n) p) term on top once doubled it). The lattice is coarse for the
// kernel (spacing 1.22 h), so one position gets 0.9 to 2.5 times that; averaged over where the
// particle may sit in a lattice cell, the sum becomes the kernel's integral and the exact value.
TEST(SeepageCoupling, ThePullsReactionsBuoyTheSkeletonOnceOnAverageOverTheLattice) {
  const double dx = 0.01, h = 1.3 * dx, n = 0.4, rho_s = 1590.0, m_s = rho_s * dx * dx;
  const double spacing = dx / std::sqrt(n), m_w = 1000.0 * dx * dx, rho_bar = n * 1000.0;
  const SeepageCoupling water{m_w, 1000.0, 1.0e-3, 9.81};
  const CubicSpline<2> kernel(h);
  constexpr int kOffsets = 16;
  sph::Vec<2> mean = sph::Vec<2>::Zero();
  double lowest = 1e9, highest = -1e9;
  for (int ox = 0; ox < kOffsets; ++ox) {
    for (int oy = 0; oy < kOffsets; ++oy) {
      const sph::Vec<2> xs(0.5 + (ox + 0.5) / kOffsets * spacing, 0.5 + (oy + 0.5) / kOffsets * spacing);
      sph::Vec<2> a = sph::Vec<2>::Zero();
      for (int ix = -5; ix <= 6; ++ix) {
        for (int iy = -5; iy <= 6; ++iy) {
          const sph::Vec<2> xj(0.5 + ix * spacing, 0.5 + iy * spacing), xsj = xs - xj;
          const double r = xsj.norm();
          if (r >= 2.0 * h) continue;
          const double p = 9810.0 * (1.0 - xj.y());
          a += (m_w / m_s * water.pressure_factor(p, rho_bar, n, m_s / rho_s, kernel.grad_factor(r))) * xsj;
        }
      }
      mean += a / (kOffsets * kOffsets);
      lowest = std::min(lowest, a.y());
      highest = std::max(highest, a.y());
    }
  }
  const double buoyancy = (1.0 - n) * 9810.0 / rho_s;
  EXPECT_NEAR(mean.x(), 0.0, 1e-3 * buoyancy);
  EXPECT_NEAR(mean.y(), buoyancy, 0.02 * buoyancy);
  // The scatter one position has, which the docs quote.
  EXPECT_LT(lowest, 0.95 * buoyancy);
  EXPECT_GT(highest, 2.0 * buoyancy);
}

}  // namespace
}  // namespace landslide::physics
