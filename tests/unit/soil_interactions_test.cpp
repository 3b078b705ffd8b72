// The soil's interaction kernels (interactions/soil_soil.hpp, soil_wall.hpp, soil_water.hpp) on
// hand-computed pairs: under an isotropic stress σ = −q I the stress divergence is a pressure
// gradient that can be written out by hand; a free-slip wall pushes only along its normal and a
// Coulomb wall's push is kept aside for the contact; and the soil's reaction from water is the
// water's pair force reversed (m_s a_s = −m_w a_w), under both couplings.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "interactions/soil_soil.hpp"
#include "interactions/soil_wall.hpp"
#include "interactions/soil_water.hpp"
#include "interactions/water_soil_interface.hpp"
#include "interactions/water_soil_seepage.hpp"
#include "physics/cubic_spline.hpp"
#include "physics/tait_eos.hpp"

namespace landslide::interactions {
namespace {

using sph::Vec;
using Kernel = physics::CubicSpline<2>;
constexpr int K = physics::kStressComponents<2>;

// Particle 0 is soil; particle 1 its partner inside the support, receding from it (so the
// artificial viscosity is off and the pair terms are the stress's alone); particle 2 is listed
// but 2.1 h away.
struct Scene {
  const double h = 0.012, dx = 0.01;
  const Kernel kernel{h};
  std::vector<sim::SoilMaterial> materials{sim::SoilMaterial{}};
  std::vector<Vec<2>> x{{0.0, 0.0}, {0.008, 0.005}, {0.0252, 0.0}};
  std::vector<Vec<2>> v{{0.1, 0.0}, {0.3, 0.2}, {0.0, 0.0}};
  std::vector<double> rho{2000.0, 2010.0, 2000.0};
  std::vector<double> stress = isotropic({-1.0e3, -2.5e3, -1.0e3});
  std::vector<float> pterm{0.0f, 0.0f, 0.0f};
  std::vector<std::uint8_t> body{0, 0, 0};
  std::vector<std::int32_t> partners{1, 2};

  Scene() {
    materials[0].rho0 = 2000.0;
    materials[0].mass = 2000.0 * dx * dx;
    materials[0].c_p = 60.0;
  }
  static std::vector<double> isotropic(std::vector<double> sigma) {
    std::vector<double> packed;
    for (double s : sigma) {
      physics::Tensor3 t = s * physics::Tensor3::Identity();
      packed.resize(packed.size() + K);
      physics::pack_stress<2>(t, &packed[packed.size() - K]);
    }
    return packed;
  }
  SoilParticle<2> particle() const {
    return {0, x[0], v[0], rho[0], 1.0 / (rho[0] * rho[0]), pterm[0], &stress[0], &materials[0], {0.0, h}, nullptr, 0.0};
  }
  sph::Partners list(int n) const { return {partners.data(), partners.data() + n}; }
};

TEST(SoilSoil, IsotropicStressGivesThePressureGradientWrittenOutByHand) {
  const Scene s;
  const SoilSoil<2, Kernel> kernel{s.kernel, 4 * s.h * s.h, {0.1, 0.0, s.h}, false, 0.0, 0.0, &s.materials,
                                   s.x.data(), s.v.data(), s.rho.data(), s.stress.data(), nullptr, s.pterm.data(),
                                   nullptr, s.body.data()};
  const Vec<2> xij = s.x[0] - s.x[1], vij = s.v[0] - s.v[1];
  ASSERT_GT(vij.dot(xij), 0.0) << "the pair must recede, so that the viscosity is off";
  const double m = s.materials[0].mass, f = s.kernel.grad_factor(xij.norm());
  // σ = −q I: m (σᵢ/ρᵢ² + σⱼ/ρⱼ²)·∇W = −m (qᵢ/ρᵢ² + qⱼ/ρⱼ²) F xᵢⱼ.
  const Vec<2> acc = -m * (1.0e3 / (2000.0 * 2000.0) + 2.5e3 / (2010.0 * 2010.0)) * f * xij;
  SoilSums<2> sums;
  kernel.gather(s.particle(), s.list(2), sums);
  for (int d = 0; d < 2; ++d) EXPECT_NEAR(sums.acc[d], acc[d], 1e-12 * acc.norm());
  EXPECT_NEAR(sums.rate, m * vij.dot(xij) * f, 1e-12 * std::abs(m * vij.dot(xij) * f));
  const Eigen::Matrix2d grad_v = -(m / 2010.0) * vij * (f * xij).transpose();
  EXPECT_LT((sums.grad_v - grad_v).norm(), 1e-12 * grad_v.norm());

  SoilSums<2> without;
  kernel.gather(s.particle(), s.list(1), without);
  EXPECT_EQ(sums.acc, without.acc) << "a listed partner beyond the support adds exactly nothing";
  EXPECT_EQ(sums.grad_v, without.grad_v);
}

// Particle 1 is a wall particle whose normal points at the soil; the soil slides along the
// wall and leaves it, so Π is off.
TEST(SoilWall, AFreeSlipWallPushesAlongItsNormalAndACoulombWallKeepsThePushAside) {
  Scene s;
  s.x[1] = {0.003, -0.008};
  std::vector<Vec<2>> wall_v(3, Vec<2>::Zero());
  std::vector<Vec<2>> normal(3, Vec<2>(0.0, 1.0));
  std::vector<double> p(3, 0.0);
  std::vector<sim::SoilWallContact> walls{{scene::WallContact::FreeSlip, 0.0}};
  const physics::WallRepulsion repulsion{0.01 * 60.0 * 60.0, s.dx};
  auto kernel = [&] {
    return SoilWall<2, Kernel>{s.kernel, 4 * s.h * s.h, {0.1, 0.0, s.h}, repulsion, &walls, nullptr, s.x.data(),
                               s.stress.data(), wall_v.data(), normal.data(), p.data(), s.rho.data(), nullptr,
                               s.body.data()};
  };
  const Vec<2> xij = s.x[0] - s.x[1];
  const double m = s.materials[0].mass, r = xij.norm(), f = s.kernel.grad_factor(r);
  // The wall stands in for soil of particle 0's mass and density: m (σᵢ + σⱼ)/ρᵢ² · ∇W, its
  // normal part only.
  const Vec<2> fw = -m * (1.0e3 + 2.5e3) / (2000.0 * 2000.0) * f * xij;
  const Vec<2> push(0.0, fw[1]);
  const Vec<2> repel = repulsion.factor(r) * xij;
  SoilSums<2> free_slip;
  kernel().gather(s.particle(), s.list(1), free_slip);
  for (int d = 0; d < 2; ++d) EXPECT_NEAR(free_slip.acc[d], push[d] + repel[d], 1e-12 * (push + repel).norm());
  EXPECT_NEAR(free_slip.rate, m * s.v[0].dot(f * xij), 1e-12 * std::abs(m * s.v[0].dot(f * xij)));
  EXPECT_EQ(free_slip.normal, normal[1]);
  EXPECT_EQ(free_slip.f_coulomb, Vec<2>::Zero());

  walls[0] = {scene::WallContact::Coulomb, 0.4};
  SoilSums<2> coulomb;
  kernel().gather(s.particle(), s.list(1), coulomb);
  for (int d = 0; d < 2; ++d) EXPECT_NEAR(coulomb.acc[d], repel[d], 1e-12 * repel.norm());
  for (int d = 0; d < 2; ++d) EXPECT_NEAR(coulomb.f_coulomb[d], push[d], 1e-12 * push.norm());
  EXPECT_EQ(coulomb.mu, 0.4);
}

// Particle 1 is water. The soil's reaction and the water's pair force from the water's own
// kernel are equal and opposite, momentum for momentum.
TEST(SoilWater, TheReactionIsTheWatersPairForceReversedUnderEitherCoupling) {
  Scene s;
  s.pterm = {2.0e-3f, 1.5e-3f, 0.0f};
  s.rho[1] = 1002.0;
  const double m_w = 1000.0 * s.dx * s.dx, m_s = s.materials[0].mass;
  const physics::WallRepulsion repulsion{0.01 * 30.0 * 30.0, s.dx};
  const physics::SoilWaterInterface coupling{m_w, 30.0, {0.1, 0.0, s.h}, repulsion, physics::TaitEos(1000.0, 30.0),
                                             1000.0 * 9.81, 1.0, 0.0};
  const std::vector<std::int32_t> soil_partner{0};
  const sph::Partners water{s.partners.data(), s.partners.data() + 1};

  // Interface: the water's side reads the soil as a wall moving with it.
  const SoilWaterInterface<2, Kernel> on_soil{s.kernel, 4 * s.h * s.h, &coupling, s.x.data(), s.v.data(),
                                              s.rho.data(), s.pterm.data(), nullptr};
  const WaterSoilInterface<2, Kernel> on_water{s.kernel, 4 * s.h * s.h, m_w, 0.0, false, false, &coupling,
                                               &s.materials, s.x.data(), s.v.data(), s.rho.data(), s.pterm.data(),
                                               s.body.data(), nullptr};
  Vec<2> a_s = Vec<2>::Zero();
  on_soil.gather(s.particle(), water, a_s);
  WaterSums<2> w;
  on_water.gather(1, soil_partner.data(), soil_partner.data() + 1, w);
  ASSERT_GT(a_s.norm(), 0.0);
  EXPECT_LT((m_s * a_s + m_w * w.acc).norm(), 1e-12 * m_s * a_s.norm());

  // Seepage: the p∇n pull and the drag, the soil a porous skeleton.
  s.materials[0].seepage = {0.4, 2000.0, 0.0, 0.004};
  const physics::SeepageCoupling seepage{m_w, 1000.0, 1.0e-3, 9.81};
  std::vector<double> p{0.0, 1500.0, 0.0}, porosity{0.4, 1.0, 1.0}, drag{50.0, 30.0, 0.0};
  const SoilWaterSeepage<2, Kernel> seep_on_soil{s.kernel, 4 * s.h * s.h, 1e-4, &seepage, s.x.data(), s.v.data(),
                                                 s.rho.data(), p.data(), porosity.data(), drag.data()};
  const WaterSoilSeepage<2, Kernel> seep_on_water{s.kernel, 4 * s.h * s.h, 1e-4, &seepage, &s.materials, s.x.data(),
                                                  s.v.data(), s.rho.data(), p.data(), porosity.data(), drag.data(),
                                                  s.body.data()};
  Vec<2> b_s = Vec<2>::Zero();
  seep_on_soil.gather(s.particle(), water, b_s);
  WaterSums<2> b_w;
  seep_on_water.gather(1, soil_partner.data(), soil_partner.data() + 1, b_w);
  ASSERT_GT(b_s.norm(), 0.0);
  EXPECT_LT((m_s * b_s + m_w * b_w.acc).norm(), 1e-12 * m_s * b_s.norm());
}

}  // namespace
}  // namespace landslide::interactions
