// The water–water interaction kernel (interactions/water_water.hpp) on a hand-computed pair:
// its sums equal the physics headers' pair terms added by hand, in both viscosity variants,
// and a listed partner beyond the support (the lists' skin) adds exactly nothing.
#include "interactions/water_water.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "physics/cubic_spline.hpp"

namespace landslide::interactions {
namespace {

using sph::Vec;

struct Pair {
  const double h = 0.012, m = 0.1, c0 = 20.0, eps = 0.5;
  const physics::CubicSpline<2> kernel{h};
  const physics::ArtificialViscosity av{0.02, 0.0, h};
  const physics::LaminarViscosity laminar{1e-3, h};
  const physics::DensityDiffusion diffusion{2 * 0.1 * h * c0, true, 1000.0, 1000.0 * 9.81 / 57000.0, 1.0 / 7.0};
  // Particle 1 inside the support of 0, approaching it; particle 2 listed but 2.1 h away.
  std::vector<Vec<2>> x{{0.0, 0.0}, {0.010, 0.006}, {0.0252, 0.0}};
  std::vector<Vec<2>> v{{0.3, -0.1}, {-0.2, 0.05}, {1.0, 1.0}};
  std::vector<double> rho{1001.0, 999.5, 1000.0};
  std::vector<float> pterm{1.2e-3f, 0.9e-3f, 1.0e-3f};
  std::vector<float> vol{1.0e-4f, 1.01e-4f, 1.0e-4f};
  std::vector<std::int32_t> partners{1, 2};

  WaterWater<2, physics::CubicSpline<2>> kernel_of_interaction() const {
    return {kernel, 4 * h * h, m, c0, eps, av, laminar, diffusion,
            x.data(), v.data(), rho.data(), pterm.data(), vol.data(), nullptr};
  }
};

TEST(WaterWater, SumsEqualThePairTermsAddedByHand) {
  const Pair s;
  const Vec<2> xij = s.x[0] - s.x[1], vij = s.v[0] - s.v[1];
  const double r = xij.norm(), f = s.kernel.grad_factor(r), w = s.kernel.w(r);
  ASSERT_LT(vij.dot(xij), 0.0) << "the pair must approach, so that the viscosity acts";
  const double scalar = physics::pressure_gradient_factor(s.m, s.pterm[0], s.pterm[1]) -
                        s.m * s.av.pi(vij.dot(xij), r * r, s.c0, 0.5 * (s.rho[0] + s.rho[1]));
  const Vec<2> acc = scalar * f * xij;
  const double rate = s.m * vij.dot(xij) * f + s.diffusion.rate(s.rho[0], s.rho[1], xij[1], f, s.vol[1]);
  const Vec<2> drift = -s.eps * static_cast<double>(s.vol[1]) * w * vij;

  WaterSums<2> sums;
  s.kernel_of_interaction().gather({false, true, true, false}, 0, s.partners.data(), s.partners.data() + 2, sums);
  for (int d = 0; d < 2; ++d) {
    EXPECT_NEAR(sums.acc[d], acc[d], 1e-12 * acc.norm());
    EXPECT_NEAR(sums.drift[d], drift[d], 1e-12 * drift.norm());
  }
  EXPECT_NEAR(sums.rate, rate, 1e-12 * std::abs(rate));
}

TEST(WaterWater, LaminarVariantTradesTheArtificialViscosityForTheViscousTerm) {
  const Pair s;
  const Vec<2> xij = s.x[0] - s.x[1], vij = s.v[0] - s.v[1];
  const double r = xij.norm(), f = s.kernel.grad_factor(r);
  const Vec<2> acc = physics::pressure_gradient_factor(s.m, s.pterm[0], s.pterm[1]) * f * xij +
                     s.laminar.factor(s.m, f, r * r, s.rho[0], s.rho[1]) * vij;
  WaterSums<2> sums;
  s.kernel_of_interaction().gather({true, false, false, false}, 0, s.partners.data(), s.partners.data() + 2, sums);
  for (int d = 0; d < 2; ++d) EXPECT_NEAR(sums.acc[d], acc[d], 1e-12 * acc.norm());
  EXPECT_NEAR(sums.rate, s.m * vij.dot(xij) * f, 1e-12 * std::abs(s.m * vij.dot(xij) * f));
  EXPECT_EQ(sums.drift, Vec<2>::Zero());
}

TEST(WaterWater, APartnerBeyondTheSupportAddsExactlyNothing) {
  const Pair s;
  WaterSums<2> with, without;
  const auto k = s.kernel_of_interaction();
  k.gather({false, true, true, false}, 0, s.partners.data(), s.partners.data() + 2, with);
  k.gather({false, true, true, false}, 0, s.partners.data(), s.partners.data() + 1, without);
  EXPECT_EQ(with.acc, without.acc);
  EXPECT_EQ(with.rate, without.rate);
  EXPECT_EQ(with.drift, without.drift);
}

}  // namespace
}  // namespace landslide::interactions
