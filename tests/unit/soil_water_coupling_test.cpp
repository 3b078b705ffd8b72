// The interface coupling's pair force on a hand-computed water–soil pair.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/cubic_spline.hpp"
#include "physics/lattice_gradient_normalisation.hpp"
#include "physics/soil_water_coupling.hpp"
#include "physics/trapped_water_drainage.hpp"

namespace landslide::physics {
namespace {

using V2 = sph::Vec<2>;

// Water at the origin moving at +0.5 m/s, soil 0.8Δx to its right moving at −0.5 m/s (Δx = 1 cm,
// h = 1.3 cm, m_w = 0.1 kg/m, c0 = 30 m/s, α = 0.02); p_w = 2000 Pa at ρ_w = 1000.9 and the
// soil's extrapolated p̂ = 1500 Pa at ρ̂ = 1000.6. By hand:
//   F = ∇W/r = σ/(h r) (−3q + 9/4 q²) = −2.57190e7 (q = 0.615, σ = 10/(7π h²)),
//   Π = −α c0 μ/ρ_w = 9.4906e-4 with μ = h v·x/(r² + 0.01h²), v·x = −0.008,
//   R = 0.01 c0² (1 − r/Δx) ½(2 − q_R)² / r² = 2250 (q_R = 2r/Δx = 1.6), so
//   factor = −m_w (p_w/ρ_w² + p̂/ρ̂² + Π) F + R.
TEST(SoilWaterCoupling, PairForceByHand) {
  const double dx = 0.01, h = 0.013, r = 0.008, c0 = 30.0;
  const SoilWaterInterface coupling{0.1, c0, {0.02, 0.0, h}, {0.01 * c0 * c0, dx}, TaitEos(1000.0, c0), 9810.0, 1.0};
  const CubicSpline<2> kernel(h);
  const V2 x_ws(-r, 0.0), v_ws(1.0, 0.0);
  const double f = kernel.grad_factor(r);
  EXPECT_NEAR(f, -2.5719032e7, 1e1);
  const double pw = 2000.0 / (1000.9 * 1000.9), ps = 1500.0 / (1000.6 * 1000.6);
  const double factor = coupling.water_factor(pw, ps, 1000.9, v_ws.dot(x_ws), r * r, r, f, 0.0);
  const double expected_pi = 0.02 * c0 * h * r / (r * r + 0.01 * h * h) / 1000.9;
  EXPECT_NEAR(expected_pi, 9.4906e-4, 1e-8);
  EXPECT_NEAR(coupling.repulsion.factor(r), 2250.0, 1e-9);
  EXPECT_NEAR(factor, -0.1 * (pw + ps + expected_pi) * f + 2250.0, 1e-9 * std::abs(factor));
  // Pressure and the approaching pair's viscosity both push the water away from the soil.
  const V2 a_water = factor * x_ws;
  EXPECT_NEAR(a_water.x(), -109.43, 0.01);
  EXPECT_DOUBLE_EQ(a_water.y(), 0.0);
}

// The unlike-pair repulsion on a receding pair one Δx apart (Π = 0, R = 0), with the water in
// tension: p_w/ρ_w² = −5e-4, p̂/ρ̂² = 1.5e-3, so the pressure term 1.0e-3 becomes
// 1.0e-3 + 0.2 (5e-4 + 1.5e-3) = 1.4e-3; F(r = 0.01, h = 0.013) = −2.02078e7 (q = 0.769), and
// factor = −m_w · 1.4e-3 · F = 2829.09 instead of 2020.78: a push apart, 40 % harder.
TEST(SoilWaterCoupling, UnlikePairRepulsionRaisesThePressureTermByHand) {
  const double dx = 0.01, h = 0.013, r = 0.01, c0 = 30.0;
  SoilWaterInterface coupling{0.1, c0, {0.02, 0.0, h}, {0.01 * c0 * c0, dx}, TaitEos(1000.0, c0), 9810.0, 1.0};
  const double f = CubicSpline<2>(h).grad_factor(r);
  EXPECT_NEAR(f, -2.0207811e7, 1e1);
  EXPECT_NEAR(coupling.water_factor(-5e-4, 1.5e-3, 999.0, 0.001, r * r, r, f, 1.0), 2020.781, 1e-3);
  coupling.separation = 0.2;
  EXPECT_NEAR(coupling.water_factor(-5e-4, 1.5e-3, 999.0, 0.001, r * r, r, f, 1.0), 2829.094, 1e-3);
  // Half gated: 1.0e-3 + 0.5 · 0.2 · 2.0e-3 = 1.2e-3, factor 2424.94.
  EXPECT_NEAR(coupling.water_factor(-5e-4, 1.5e-3, 999.0, 0.001, r * r, r, f, 0.5), 2424.937, 1e-3);
  // Closed gate: the plain pair force.
  EXPECT_NEAR(coupling.water_factor(-5e-4, 1.5e-3, 999.0, 0.001, r * r, r, f, 0.0), 2020.781, 1e-3);
}

// The gate opens only where a particle has crossed into the other phase. On a square lattice
// (cubic spline, h = 1.21Δx, the particle itself left out) the other phase's share of the
// kernel sum is 0.3155 in the first row beside a flat interface, 0.5655 in a 90° dent, and
// 0.8155 at the bottom of a slot one particle wide and two deep.
TEST(SoilWaterCoupling, SeparationGateIsClosedAtAFlatInterfaceAndOpenInside) {
  EXPECT_DOUBLE_EQ(SoilWaterInterface::separation_gate(0.3155, 0.3155), 0.0);
  EXPECT_DOUBLE_EQ(SoilWaterInterface::separation_gate(0.5, 0.0), 0.0);
  EXPECT_NEAR(SoilWaterInterface::separation_gate(0.5655, 0.3155), 0.262, 1e-9);
  EXPECT_NEAR(SoilWaterInterface::separation_gate(0.3155, 0.5655), 0.262, 1e-9);  // either side opens it
  EXPECT_DOUBLE_EQ(SoilWaterInterface::separation_gate(0.8155, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(SoilWaterInterface::separation_gate(0.0, 1.0), 1.0);
}

// Both sides evaluate the same expression (the soil with x_sw = −x_ws and v_sw = −v_ws), so
// m_w a_w + mₛ aₛ = 0 to rounding, with the unlike-pair separation partly open.
TEST(SoilWaterCoupling, PairForcesCancel) {
  const double h = 0.013, c0 = 30.0, m_w = 0.1, m_s = 0.162;
  const SoilWaterInterface coupling{m_w, c0, {0.02, 0.0, h}, {0.01 * c0 * c0, 0.01}, TaitEos(1000.0, c0), 9810.0, 1.0, 0.5};
  const CubicSpline<2> kernel(h);
  const V2 x_w(0.1, 0.2), x_s(0.109, 0.196), v_w(0.3, -0.2), v_s(-0.4, 0.1);
  const double pw = 1800.0 / (1000.8 * 1000.8), ps = 900.0 / (1000.4 * 1000.4);
  const V2 x_ws = x_w - x_s, x_sw = x_s - x_w;
  const double r = x_ws.norm();
  const V2 a_w = coupling.water_factor(pw, ps, 1000.8, (v_w - v_s).dot(x_ws), r * r, r, kernel.grad_factor(r), 0.7) * x_ws;
  const V2 a_s = (m_w / m_s *
                  coupling.water_factor(pw, ps, 1000.8, (v_s - v_w).dot(x_sw), r * r, r, kernel.grad_factor(r), 0.7)) *
                 x_sw;
  EXPECT_GT(a_w.norm(), 50.0);
  EXPECT_NEAR((m_w * a_w + m_s * a_s).norm(), 0.0, 1e-12 * m_w * a_w.norm());
}

// The hydrostatic pore pressure below the still-water level, and none above it.
TEST(SoilWaterCoupling, PorePressureIsHydrostaticBelowTheLevel) {
  const SoilWaterInterface coupling{0.1, 30.0, {0.02, 0.0, 0.013}, {9.0, 0.01}, TaitEos(1000.0, 30.0), 9810.0, 1.6};
  EXPECT_DOUBLE_EQ(coupling.pore_pressure(0.6), 9810.0);
  EXPECT_DOUBLE_EQ(coupling.pore_pressure(1.7), 0.0);
  // p/ρ̂² with ρ̂ = ρ0 (1 + p/B)^(1/7), B = ρ0 c0²/7 = 128571 Pa: ρ̂ = 1010.560 at 9810 Pa.
  EXPECT_NEAR(coupling.pore_term(0.6), 9810.0 / (1010.5595 * 1010.5595), 1e-9);
}

// Inside a submerged slide the pore pressure's pair sum is the buoyancy: a soil particle
// (ρₛ = 1950) amid a square lattice of soil with the hydrostatic pore pressure feels
// ρ_w g/ρₛ = 5.03 m/s² upwards (the lattice sum of the kernel gradient is exact to ~1 %).
TEST(SoilWaterCoupling, PorePressureLiftsSubmergedSoilByItsBuoyancy) {
  const double dx = 0.01, h = 1.3 * dx, rho_s = 1950.0, m_s = rho_s * dx * dx, m_w = 1000.0 * dx * dx;
  const SoilWaterInterface coupling{m_w, 40.0, {0.02, 0.0, h}, {16.0, dx}, TaitEos(1000.0, 40.0), 9810.0, 1.6};
  const CubicSpline<2> kernel(h);
  const V2 xi(0.5, 0.5);
  V2 a = V2::Zero();
  for (int ix = -3; ix <= 3; ++ix) {
    for (int iy = -3; iy <= 3; ++iy) {
      if (ix == 0 && iy == 0) continue;
      const V2 xj = xi + V2(ix * dx, iy * dx), xij = xi - xj;
      const double r = xij.norm();
      if (r >= 2.0 * h) continue;
      a += coupling.pore_factor(coupling.pore_term(xi.y()), coupling.pore_term(xj.y()), kernel.grad_factor(r), m_s) * xij;
    }
  }
  EXPECT_NEAR(a.x(), 0.0, 1e-9);
  EXPECT_NEAR(a.y(), 1000.0 * 9.81 / rho_s, 0.02 * 1000.0 * 9.81 / rho_s);
}

// The full lattice's kernel sum that drainage and the water-in-slide probe measure fullness
// against, cubic spline at h = 1.21Δx: within 2h = 2.42Δx lie 4 neighbours at Δx, 4 at √2Δx,
// 4 at 2Δx and 8 at √5Δx, q = r/h = 0.8264, 1.1688, 1.6529, 1.8480, so by hand
//   Σ W / σ = 4 (1 − 1.5q² + 0.75q³) + 4·¼(2 − q)³ + 4·¼(2 − q)³ + 8·¼(2 − q)³
//           = 4·0.39884 + 4·0.14358 + 4·0.010455 + 8·0.00087812 = 2.21852,  σ = 10/(7π h²).
TEST(TrappedWaterDrainage, LatticeKernelSumByHand) {
  const double dx = 0.01, h = 1.21 * dx;
  const double sigma = 10.0 / (7.0 * M_PI * h * h);
  EXPECT_NEAR(lattice_kernel_sum<2>(CubicSpline<2>(h), dx) / sigma, 2.218516, 1e-5);
}

// Trapped: more than 90 % of a full neighbourhood's kernel sum is soil. The partner is soil
// within 1.5Δx and 60° of straight above, the nearer the vertical the better.
TEST(TrappedWaterDrainage, TrappedAndPartnerByHand) {
  const double dx = 0.01;
  const TrappedWaterDrainage rule{2.0, dx};
  EXPECT_TRUE(rule.trapped(1.9, 2.0));    // share 0.95 of a full sum
  EXPECT_FALSE(rule.trapped(1.7, 2.0));   // 0.85: at most Δx in (0.68 in a surface grain's place)
  EXPECT_FALSE(rule.trapped(1.4, 1.45));  // 0.97 of a sparse one (0.725 full): a drop among grains
  EXPECT_TRUE(rule.trapped(1.46, 1.5));   // 0.97 of 0.75 full
  EXPECT_TRUE(TrappedWaterDrainage::squeezed(300.0));     // a pocket in the deposit, squeezed
  EXPECT_FALSE(TrappedWaterDrainage::squeezed(-12.0e3));  // water a dilating skeleton draws in
  EXPECT_FALSE(TrappedWaterDrainage::squeezed(0.0));
  EXPECT_DOUBLE_EQ(rule.partner_score<2>(V2(0.0, dx), 1), 1.0);                     // straight above
  EXPECT_NEAR(rule.partner_score<2>(V2(dx, dx), 1), std::sqrt(0.5), 1e-15);         // 45°, √2Δx
  EXPECT_LT(rule.partner_score<2>(V2(dx, 0.5 * dx), 1), 0.0);                       // 63° from the vertical
  EXPECT_LT(rule.partner_score<2>(V2(dx, 0.0), 1), 0.0);                            // beside
  EXPECT_LT(rule.partner_score<2>(V2(0.0, -dx), 1), 0.0);                           // below
  EXPECT_LT(rule.partner_score<2>(V2(0.0, 1.6 * dx), 1), 0.0);                      // beyond 1.5Δx
  EXPECT_LT(rule.partner_score<2>(V2(0.0, 0.0), 1), 0.0);                           // itself
}

}  // namespace
}  // namespace landslide::physics
