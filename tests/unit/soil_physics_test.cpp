// Each soil term on hand-computed states: yield constants, return mapping, the plastic
// multiplier's consistency, the Jaumann rotation, and the stress pair terms on a particle pair.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "physics/artificial_stress.hpp"
#include "physics/continuity.hpp"
#include "physics/cubic_spline.hpp"
#include "physics/drucker_prager.hpp"
#include "physics/jaumann_rate.hpp"
#include "physics/linear_elasticity.hpp"
#include "physics/soil_wall_contact.hpp"
#include "physics/renormalised_gradient.hpp"
#include "physics/shepard_stress.hpp"
#include "physics/soil_density_floor.hpp"
#include "physics/stress_diffusion.hpp"
#include "physics/stress_tensor.hpp"

namespace landslide::physics {
namespace {

using V2 = sph::Vec<2>;
constexpr double kDeg = std::numbers::pi / 180.0;

DruckerPrager soil(double phi_deg, double c = 0.0, double psi_deg = 0.0,
                   DilatancyForm form = DilatancyForm::AlphaPsi) {
  return DruckerPrager::make(5.84e6, 0.3, phi_deg * kDeg, c, psi_deg * kDeg, form);
}

TEST(DruckerPrager, PlaneStrainConstantsMatchTheHandTable) {
  // α_φ = tanφ/√(9 + 12 tan²φ), k_c/c = 3/√(9 + 12 tan²φ), worked by hand to 6 digits.
  const struct {
    double phi, alpha, kc_per_c;
  } table[] = {{10.0, 0.057594, 0.979895}, {19.8, 0.110813, 0.923388}, {21.9, 0.121543, 0.907043},
               {30.0, 0.160128, 0.832050}, {43.0, 0.211526, 0.680501}};
  for (const auto& row : table) {
    const DruckerPrager m = soil(row.phi, 1000.0);
    EXPECT_NEAR(m.alpha_phi, row.alpha, 1e-6) << row.phi;
    EXPECT_NEAR(m.k_c / 1000.0, row.kc_per_c, 1e-6) << row.phi;
  }
}

TEST(DruckerPrager, DilatancyFormsDifferAsDocumented) {
  // Bui (2008): α_ψ = 3 sinψ; α_ψ form: tanψ/√(9 + 12 tan²ψ); ratio ≈ 9 for small ψ.
  const DruckerPrager bui = soil(30.0, 0.0, 10.0, DilatancyForm::Bui2008);
  const DruckerPrager alpha = soil(30.0, 0.0, 10.0, DilatancyForm::AlphaPsi);
  EXPECT_NEAR(bui.alpha_psi, 3.0 * std::sin(10.0 * kDeg), 1e-12);
  EXPECT_NEAR(alpha.alpha_psi, DruckerPrager::plane_strain_alpha(10.0 * kDeg), 1e-12);
  EXPECT_NEAR(bui.alpha_psi / alpha.alpha_psi, 9.0, 0.1);
}

TEST(LinearElasticity, ModuliAndPWaveSpeedOfTheBuiColumn) {
  const ElasticModuli e = ElasticModuli::from_young(5.84e6, 0.3);
  EXPECT_NEAR(e.bulk, 5.84e6 / 1.2, 1.0);
  EXPECT_NEAR(e.shear, 5.84e6 / 2.6, 1.0);
  EXPECT_NEAR(e.p_wave_speed(2040.0), 62.1, 0.05);  // docs/physics.md §1.3: 62.1 m/s
  // A uniaxial compression rate ε̇_xx = −1 gives σ̇_xx = −M, σ̇_yy = σ̇_zz = −λ.
  Tensor3 rate = Tensor3::Zero();
  rate(0, 0) = -1.0;
  const Tensor3 s = e.elastic_rate(rate);
  EXPECT_NEAR(s(0, 0), -e.p_wave_modulus(), 1e-6);
  EXPECT_NEAR(s(1, 1), -(e.bulk - 2.0 * e.shear / 3.0), 1e-6);
  EXPECT_NEAR(s(2, 2), s(1, 1), 1e-9);
}

Tensor3 state(double xx, double yy, double xy, double zz) {
  const double packed[4] = {xx, yy, xy, zz};
  return unpack_stress<2>(packed);
}

TEST(DruckerPrager, ReturnMappingLandsOnTheYieldSurface) {
  const DruckerPrager m = soil(30.0, 2000.0);
  Tensor3 s = state(-10e3, -30e3, 12e3, -20e3);
  ASSERT_GT(m.yield(s), 0.0);  // the trial is outside
  const double i1 = first_invariant(s);
  m.return_map(s);
  EXPECT_NEAR(m.yield(s), 0.0, 1e-9 * m.strength(i1));
  EXPECT_NEAR(first_invariant(s), i1, 1e-9);  // radial: the mean stress is kept
  // Inside stays untouched.
  Tensor3 inside = state(-20e3, -20e3, 100.0, -20e3);
  const Tensor3 before = inside;
  m.return_map(inside);
  EXPECT_EQ(inside, before);
}

TEST(DruckerPrager, TensionIsCrackedToTheApex) {
  const DruckerPrager cohesionless = soil(30.0);
  Tensor3 s = state(500.0, 300.0, 50.0, 400.0);
  cohesionless.return_map(s);
  EXPECT_NEAR(s.norm(), 0.0, 1e-12);  // apex of a cohesionless cone: no stress at all
  const DruckerPrager cohesive = soil(30.0, 1000.0);
  Tensor3 t = state(20e3, 20e3, 0.0, 20e3);
  cohesive.return_map(t);
  EXPECT_NEAR(first_invariant(t), cohesive.k_c / cohesive.alpha_phi, 1e-6);
  EXPECT_NEAR(second_invariant(t), 0.0, 1e-12);
}

TEST(DruckerPrager, PlasticRateKeepsTheStressOnTheSurfaceUnderLoading) {
  // On the surface, ḟ = (s/(2√J2) + α_φ I):σ̇ must vanish when the multiplier is active.
  for (auto form : {DilatancyForm::AlphaPsi, DilatancyForm::Bui2008}) {
    for (double psi : {0.0, 10.0, 30.0}) {
      const DruckerPrager m = soil(30.0, 1000.0, psi, form);
      Tensor3 s = state(-10e3, -40e3, 15e3, -25e3);
      m.return_map(s);
      Tensor3 shear = Tensor3::Zero();
      shear(0, 1) = shear(1, 0) = 0.01;  // 1/s, loading in shear
      shear(0, 0) = 0.002;
      const auto r = m.rate(s, shear);
      ASSERT_GT(r.multiplier, 0.0);
      const Tensor3 dev = deviator(s);
      const Tensor3 normal = dev / (2.0 * std::sqrt(second_invariant(s))) + m.alpha_phi * Tensor3::Identity();
      const double f_dot = (normal.array() * r.stress_rate.array()).sum();
      EXPECT_NEAR(f_dot, 0.0, 1e-6 * r.stress_rate.norm()) << psi;
      // Unloading is elastic: the multiplier clamps to 0.
      const auto back = m.rate(s, -shear);
      EXPECT_EQ(back.multiplier, 0.0);
      EXPECT_TRUE(back.stress_rate.isApprox(m.elastic.elastic_rate(-shear)));
    }
  }
}

TEST(DruckerPrager, DilatancyAngleSetsThePlasticVolumeChange) {
  // The plastic part of the mean-stress rate is −3Kα_ψ λ̇: zero for ψ = 0.
  const DruckerPrager m = soil(30.0, 1000.0, 0.0);
  Tensor3 s = state(-10e3, -40e3, 15e3, -25e3);
  m.return_map(s);
  Tensor3 shear = Tensor3::Zero();
  shear(0, 1) = shear(1, 0) = 0.01;
  const auto r = m.rate(s, shear);
  EXPECT_NEAR(r.stress_rate.trace(), m.elastic.elastic_rate(shear).trace(), 1e-6);
}

TEST(Jaumann, RigidRotationCarriesTheStressRoundUnchanged) {
  // v = Ω × x: L = [[0, −Ω], [Ω, 0]]; ε̇ = 0, so σ̇ is the rotation alone. Integrate with RK4:
  // after an eighth of a turn σ = R σ0 Rᵀ has σ_xy = (σ0_xx − σ0_yy)/2 (this fixes the sense
  // of rotation), after a quarter σ_xx and σ_yy have swapped; the invariants never change.
  const double omega = 2.0;
  Eigen::Matrix2d l;
  l << 0.0, -omega, omega, 0.0;
  const Tensor3 grad = embed_gradient<2>(l);
  EXPECT_NEAR(strain_rate(grad).norm(), 0.0, 1e-15);
  const Tensor3 spin = spin_rate(grad);
  Tensor3 s = state(-3e3, -1e3, 0.0, -2e3);
  const double i1 = first_invariant(s), j2 = second_invariant(s);
  const int steps = 2000;
  const double dt = (std::numbers::pi / 2.0 / omega) / steps;
  auto f = [&](const Tensor3& x) { return jaumann_rotation(x, spin); };
  for (int k = 0; k < steps; ++k) {
    const Tensor3 k1 = f(s), k2 = f(s + 0.5 * dt * k1), k3 = f(s + 0.5 * dt * k2), k4 = f(s + dt * k3);
    s += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    if (k + 1 == steps / 2) {
      EXPECT_NEAR(s(0, 1), (-3e3 - -1e3) / 2.0, 1e-6);
    }
  }
  EXPECT_NEAR(first_invariant(s), i1, 1e-6);
  EXPECT_NEAR(second_invariant(s), j2, 1e-3);
  EXPECT_NEAR(s(0, 0), -1e3, 1e-6);
  EXPECT_NEAR(s(1, 1), -3e3, 1e-6);
  EXPECT_NEAR(s(2, 2), -2e3, 1e-12);
}

TEST(StressTensor, PackedRoundTripAndTraction) {
  const double packed[4] = {-1.0, -2.0, 0.5, -1.5};
  const Tensor3 t = unpack_stress<2>(packed);
  double back[4];
  pack_stress<2>(t, back);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(back[c], packed[c]);
  const V2 traction = stress_dot<2>(packed, V2(1.0, 0.0));
  EXPECT_EQ(traction, V2(-1.0, 0.5));
  EXPECT_NEAR(first_invariant(t), -4.5, 1e-15);
  // J2 = ½ s:s with s = σ + 1.5 I: (0.5² + 0.5² + 0 + 2·0.5²)/2 = 0.5.
  EXPECT_NEAR(second_invariant(t), 0.5, 1e-15);
}

TEST(SoilPair, StressDivergenceAndVelocityGradientOnAHandPair) {
  // Two particles Δx = 0.01 apart along x, h = 0.013, cubic spline. q = 0.01/0.013:
  // F = α(−3 + 2.25 q)/h², α = 10/(7π h²).
  const double h = 0.013, dx = 0.01, m = 2040.0 * dx * dx, rho = 2040.0;
  const CubicSpline<2> k(h);
  const double q = dx / h;
  const double alpha = 10.0 / (7.0 * std::numbers::pi * h * h);
  const double f = alpha * (-3.0 + 2.25 * q) / (h * h);
  EXPECT_NEAR(k.grad_factor(dx), f, 1e-9 * std::abs(f));
  const V2 xij(-dx, 0.0);  // i at the origin, j at +Δx
  const V2 grad = f * xij;
  // Uniform σ_xx = −p: the pair pushes i away from j with 2 m p/ρ² |∇W|.
  const double p = 1000.0;
  const double si[4] = {-p, 0.0, 0.0, 0.0}, sj[4] = {-p, 0.0, 0.0, 0.0};
  const V2 acc = m * (stress_dot<2>(si, grad) + stress_dot<2>(sj, grad)) / (rho * rho);
  EXPECT_NEAR(acc.x(), -2.0 * m * p / (rho * rho) * std::abs(f) * dx, 1e-12);
  EXPECT_EQ(acc.y(), 0.0);
  // Shear σ_xy = τ on both: a force along y only.
  const double ti[4] = {0.0, 0.0, 500.0, 0.0};
  const V2 shear = m * 2.0 * stress_dot<2>(ti, grad) / (rho * rho);
  EXPECT_EQ(shear.x(), 0.0);
  EXPECT_NEAR(shear.y(), 2.0 * m * 500.0 / (rho * rho) * f * -dx, 1e-12);
  // Velocity gradient from j moving at u = 0.1 in y: L_yx = V (v_j − v_i)_y ∂W/∂x = V·0.1·(−f Δx).
  const V2 vij(0.0, -0.1);
  const Eigen::Matrix2d l = -(m / rho) * vij * grad.transpose();
  EXPECT_NEAR(l(1, 0), (m / rho) * 0.1 * f * -dx, 1e-12);
  EXPECT_EQ(l(0, 0), 0.0);
  EXPECT_EQ(l(0, 1), 0.0);
}

TEST(StressDiffusion, LeavesTheGeostaticGradientAlone) {
  // Two particles one above the other in a K0 state: no diffusion; a perturbed one relaxes.
  const double rho = 2000.0, g = 9.81, k0 = 0.5, dy = 0.01;
  const double syy_i = -rho * g * 0.1, syy_j = -rho * g * (0.1 + dy);  // j below i
  const double si[4] = {k0 * syy_i, syy_i, 0.0, k0 * syy_i}, sj[4] = {k0 * syy_j, syy_j, 0.0, k0 * syy_j};
  const StressDiffusion<2> d{2.0 * 0.1 * 0.013 * 60.0, 0.013};
  double rate[4] = {};
  d.add(rate, si, sj, rho * g * dy, k0, -1e5, dy, 1e-4);
  for (double r : rate) EXPECT_NEAR(r, 0.0, 1e-9);
  const double bumped[4] = {si[0], si[1], 100.0, si[3]};
  double r2[4] = {};
  d.add(r2, bumped, sj, rho * g * dy, k0, -1e5, dy, 1e-4);
  EXPECT_LT(r2[2], 0.0);  // σ_xy above its neighbour's relaxes down
}

TEST(StressDiffusion, ConsistentFormLeavesALinearFieldAloneAndDiffusesTheRest) {
  // i at (0.01, 0), j at the origin; σ_xx rises 1000 Pa/m along x and both particles know it.
  const double h = 0.012, r = 0.01, coef = 2.0 * 0.1 * h * 60.0, vol = 1e-4, f = -1e5;
  const StressDiffusion<2> d{coef, h};
  const V2 xij(r, 0.0);
  double gi[8] = {}, gj[8] = {};  // component c's gradient at [2c, 2c + 1]
  gi[0] = gj[0] = 1000.0;
  gi[3] = gj[3] = -500.0;  // ∂σ_yy/∂y: across the pair, so it does not enter
  const double si[4] = {1000.0 * r, 0.0, 0.0, 0.0}, sj[4] = {0.0, 0.0, 0.0, 0.0};
  double rate[4] = {};
  d.add_consistent(rate, si, sj, gi, gj, xij, f, r, vol);
  for (double x : rate) EXPECT_NEAR(x, 0.0, 1e-12);
  // The plain form would relax that linear σ_xx: 2ζhc V F r/(r + 0.01h) × 10 Pa.
  const double scale = coef * vol * f * r / (r + 0.01 * h);  // −1.42292...
  EXPECT_NEAR(scale, -0.144 * 10.0 * 0.01 / 0.01012, 1e-12);
  double plain[4] = {};
  d.add(plain, si, sj, 0.0, 0.5, f, r, vol);
  EXPECT_NEAR(plain[0], scale * 10.0, 1e-12);
  // A jump the gradients do not explain (σ_xy 5 Pa above, no gradient) is diffused whole.
  const double bumped[4] = {si[0], 0.0, 5.0, 0.0};
  double r2[4] = {};
  d.add_consistent(r2, bumped, sj, gi, gj, xij, f, r, vol);
  EXPECT_NEAR(r2[2], scale * 5.0, 1e-12);
  EXPECT_LT(r2[2], 0.0);
  EXPECT_NEAR(r2[0], 0.0, 1e-12);
}

TEST(RenormalisedGradient, LinearFieldExactAtAFreeSurfaceAndZeroOnALine) {
  // Particle i on the flat top of a lattice (neighbours below and beside it only) sees the
  // field f = 3x − 7y + 2 and a second field g = x².
  const double dx = 0.01, h = 1.21 * dx;
  const CubicSpline<2> k(h);
  RenormalisedGradient<2, 2> top, line;
  const V2 xi(0.0, 0.0);
  auto field = [](const V2& p) { return 3.0 * p.x() - 7.0 * p.y() + 2.0; };
  for (int a = -3; a <= 3; ++a) {
    for (int b = -3; b <= 0; ++b) {
      const V2 xj(a * dx, b * dx);
      const double rr = (xi - xj).norm();
      if ((a == 0 && b == 0) || rr >= 2.0 * h) continue;
      const double diff[2] = {field(xj) - field(xi), xj.x() * xj.x()};
      top.add(xi - xj, k.grad_factor(rr), dx * dx, diff);
      if (b == 0) line.add(xi - xj, k.grad_factor(rr), dx * dx, diff);
    }
  }
  const Eigen::Matrix<double, 2, 2> g = top.solve();
  EXPECT_NEAR(g(0, 0), 3.0, 1e-9);
  EXPECT_NEAR(g(1, 0), -7.0, 1e-9);
  EXPECT_NEAR(g(0, 1), 0.0, 1e-9);  // ∂(x²)/∂x at x = 0, by symmetry
  // Neighbours on one line only span no plane: no gradient rather than a wild one.
  EXPECT_EQ(line.solve(), (Eigen::Matrix<double, 2, 2>::Zero()));
}

TEST(SoilWall, ExtrapolatedStressAddsTheWeightAndNoSlipMirrorsVelocity) {
  SoilWallSums<2> sums;
  const double s[4] = {-500.0, -1000.0, 20.0, -500.0};
  // One soil particle 0.01 m above the wall particle, moving at 0.2 m/s along x.
  sums.add(1.0, s, 2000.0, V2(0.0, -0.01), V2(0.2, 0.0));
  double out[4];
  sums.stress(V2(0.0, -9.81), out);
  const double extra = 2000.0 * 9.81 * 0.01;  // ρ g Δy more compression below
  EXPECT_NEAR(out[0], -500.0 - extra, 1e-9);
  EXPECT_NEAR(out[1], -1000.0 - extra, 1e-9);
  EXPECT_NEAR(out[2], 20.0, 1e-12);
  EXPECT_NEAR(out[3], -500.0 - extra, 1e-9);
  EXPECT_EQ(sums.no_slip_velocity(), V2(-0.2, 0.0));
}

TEST(SoilWall, CoulombFrictionIsCappedByTheNormalPushAndBySlip) {
  const double mu = std::tan(30.0 * kDeg);
  // Fast slip: friction is μ a_n against the slip.
  const V2 fast = coulomb_friction<2>(V2(1.0, 0.0), 10.0, mu, 1e-5);
  EXPECT_NEAR(fast.x(), -mu * 10.0, 1e-12);
  EXPECT_EQ(fast.y(), 0.0);
  // Slow slip: no more than stops it in one step.
  const V2 slow = coulomb_friction<2>(V2(1e-6, 0.0), 10.0, mu, 1e-5);
  EXPECT_NEAR(slow.x(), -1e-6 / 1e-5, 1e-12);
  // Pulled off the wall, or no slip: no friction.
  EXPECT_EQ(coulomb_friction<2>(V2(1.0, 0.0), -1.0, mu, 1e-5), V2::Zero());
  EXPECT_EQ(coulomb_friction<2>(V2::Zero(), 10.0, mu, 1e-5), V2::Zero());
}

TEST(ArtificialStress, OnlyTensilePrincipalStressesAreCountered) {
  const double rho = 2000.0, eps = 0.3;
  // Uniaxial tension along x: R_xx = −ε σ/ρ², nothing else; compression gives nothing.
  const double tension[4] = {1000.0, -500.0, 0.0, 0.0};
  double r[4];
  artificial_stress<2>(tension, rho, eps, r);
  EXPECT_NEAR(r[0], -eps * 1000.0 / (rho * rho), 1e-15);
  EXPECT_NEAR(r[1], 0.0, 1e-18);
  EXPECT_NEAR(r[2], 0.0, 1e-18);
  // Pure shear τ: principal +τ along (1, 1)/√2, so R = −ετ/ρ² · ½[[1, 1], [1, 1]].
  const double shear[4] = {0.0, 0.0, 400.0, 0.0};
  artificial_stress<2>(shear, rho, eps, r);
  const double half = -0.5 * eps * 400.0 / (rho * rho);
  EXPECT_NEAR(r[0], half, 1e-15);
  EXPECT_NEAR(r[1], half, 1e-15);
  EXPECT_NEAR(r[2], half, 1e-15);
  EXPECT_EQ(r[3], 0.0);
  // The pair factor is 1 at the lattice spacing and falls off faster than W.
  EXPECT_DOUBLE_EQ(artificial_stress_factor(0.5, 0.5, 4.0), 1.0);
  EXPECT_NEAR(artificial_stress_factor(0.25, 0.5, 4.0), 1.0 / 16.0, 1e-15);
  // Integer exponents go by squaring, the rest through pow: both are (W/W(Δp))ⁿ.
  EXPECT_NEAR(artificial_stress_factor(0.3, 0.5, 3.0), 0.216, 1e-15);
  EXPECT_NEAR(artificial_stress_factor(0.3, 0.5, 2.5), 0.278854800, 1e-9);
}

// Shepard filter, by hand: particle i (V = 2.5e-5 m², σ_xx = −1000 Pa, W(0) = 100) and one
// neighbour j (V = 2.0e-5 m², σ_xx = −4000 Pa, W = 40): weights 2.5e-3 and 8e-4, so
// σ̃_xx = (2.5e-3·(−1000) + 8e-4·(−4000)) / 3.3e-3 = −5700/3.3 = −1727.27 Pa. A uniform field is
// kept exactly, and with no weight the particle keeps its own stress.
TEST(ShepardStress, WeightedMeanOfAHandPairKeepsAUniformField) {
  const double si[4] = {-1000.0, -2000.0, 300.0, -1500.0};
  const double sj[4] = {-4000.0, -2000.0, -300.0, -1500.0};
  ShepardStressSums<2> sums;
  sums.add(2.5e-5, 100.0, si);
  sums.add(2.0e-5, 40.0, sj);
  double out[4];
  sums.result(si, out);
  EXPECT_NEAR(out[0], -5.7 / 3.3 * 1000.0, 1e-9);
  EXPECT_NEAR(out[1], -2000.0, 1e-9);
  EXPECT_NEAR(out[2], (2.5e-3 * 300.0 - 8e-4 * 300.0) / 3.3e-3, 1e-9);
  EXPECT_NEAR(out[3], -1500.0, 1e-9);
  ShepardStressSums<2> none;
  none.result(si, out);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(out[c], si[c]);
}

// The floor on a hand-computed pair: two soil particles Δx = 1 cm apart, i moving away from j
// at 1 m/s. Continuity gives dρᵢ/dt = mⱼ vᵢⱼ·∇ᵢWᵢⱼ < 0; over the dt that thins by 30 kg/m³ it
// takes a grain at 500 kg/m³ below the floor 0.25 · 1950 = 487.5, which holds it there, and
// leaves a grain at 1500 at 1470.
TEST(SoilDensityFloor, HoldsAGrainThinnedBelowAQuarterOfItsDensity) {
  const CubicSpline<2> w(1.21e-2);
  const V2 xij(1e-2, 0.0), vij(1.0, 0.0);
  const double rate = continuity_rate<2>(1950.0e-4, vij, V2(w.grad_factor(1e-2) * xij));
  ASSERT_LT(rate, 0.0);
  const double dt = 30.0 / -rate;
  const SoilDensityFloor floor = SoilDensityFloor::of(0.25, 1950.0);
  EXPECT_DOUBLE_EQ(floor.floor, 487.5);
  EXPECT_DOUBLE_EQ(floor.apply(500.0 + dt * rate), 487.5);
  EXPECT_NEAR(floor.apply(1500.0 + dt * rate), 1470.0, 1e-9);
  EXPECT_DOUBLE_EQ(SoilDensityFloor::of(0.0, 1950.0).apply(10.0), 10.0) << "off at 0";
}

}  // namespace
}  // namespace landslide::physics
