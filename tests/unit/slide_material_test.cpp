// The slide material contract (physics/slide_material.hpp) material by material, on
// hand-computed states in the manner of a constitutive-model library: the yield surface, the
// return mapping onto the cone and its apex, the tension cut-off, the plastic multiplier's
// consistency, the objectivity of the stress rate, the Bingham viscosity at low and high shear
// rate, and the kick that advances only the state a law keeps (a rigid slide: none).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "physics/bingham_fluid.hpp"
#include "physics/drucker_prager.hpp"
#include "physics/rigid_slide.hpp"
#include "physics/slide_material.hpp"
#include "sim/soil_evaluation.hpp"

namespace landslide::physics {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// φ = 30°: α_φ = tan30°/√(9 + 12 tan²30°) = 1/√39 = 0.1601282; k_c = 3c/√13.
DruckerPrager soil(double c = 0.0) { return DruckerPrager::make(5.84e6, 0.3, 30.0 * kDeg, c, 0.0, DilatancyForm::AlphaPsi); }

Tensor3 state(double xx, double yy, double xy, double zz) {
  const double packed[4] = {xx, yy, xy, zz};
  return unpack_stress<2>(packed);
}

// A rotation by θ about the out-of-plane axis.
Tensor3 rotation(double theta) {
  Tensor3 r = Tensor3::Identity();
  r(0, 0) = r(1, 1) = std::cos(theta);
  r(1, 0) = std::sin(theta);
  r(0, 1) = -r(1, 0);
  return r;
}

// σ = −p I + τ (e_x e_yᵀ + e_y e_xᵀ): I1 = −3p, √J2 = |τ|.
Tensor3 sheared(double p, double tau) { return state(-p, -p, tau, -p); }

TEST(SlideMaterial, EachLawDeclaresItsState) {
  EXPECT_EQ(DruckerPrager::kState.size(), 2u);
  EXPECT_TRUE(has_state<DruckerPrager>(sph::Field::Stress));
  EXPECT_TRUE(has_state<DruckerPrager>(sph::Field::PlasticStrain));
  EXPECT_TRUE(has_state<BinghamFluid>(sph::Field::Stress));
  EXPECT_TRUE(RigidSlide::kState.empty());
  EXPECT_TRUE(DruckerPrager::kSkeleton);
  EXPECT_FALSE(BinghamFluid::kSkeleton);
}

TEST(DruckerPragerLaw, YieldValueOfAHandState) {
  // σ = diag(−10, −30, −20) kPa: I1 = −60 kPa, s = diag(10, −10, 0) kPa, √J2 = 10 kPa, so
  // f = 10⁴ − 6·10⁴/√39 = 392.311 Pa (cohesionless); with c = 1 kPa f drops by k_c = 832.050 Pa.
  const Tensor3 s = state(-10e3, -30e3, 0.0, -20e3);
  EXPECT_NEAR(soil().yield(s), 392.3108, 1e-4);
  EXPECT_NEAR(soil(1000.0).yield(s), 392.3108 - 832.0503, 1e-4);
}

TEST(DruckerPragerLaw, UpdateIsTheReturnMappingOfTheTrialStress) {
  // A shear kick off the cone: the update lands on f = 0 at the trial's mean stress.
  const DruckerPrager m = soil(1000.0);
  const Tensor3 from = sheared(10e3, 1000.0);
  Tensor3 rate = Tensor3::Zero();
  rate(0, 1) = rate(1, 0) = 2e6;  // Pa/s
  const Tensor3 after = m.update(from, rate, 0.01, 2000.0);
  Tensor3 trial = from + 0.01 * rate;
  m.return_map(trial);
  EXPECT_EQ(after, trial);
  EXPECT_NEAR(first_invariant(after), -30e3, 1e-9);
  EXPECT_NEAR(m.yield(after), 0.0, 1e-12 * m.strength(-30e3));
  // √J2 = k_c + α_φ 3p = 832.050 + 4803.845 Pa, all of it in the shear.
  EXPECT_NEAR(after(0, 1), 5635.8949, 1e-3);
}

TEST(DruckerPragerLaw, ApexReturnOfAShearedTensileTrial) {
  // The cut-off is the apex I1 = k_c/α_φ = 3c/tan φ = 5196.152 Pa (c = 1 kPa): a trial beyond it,
  // sheared or not, returns to the apex, a pure mean stress with no deviator left.
  const DruckerPrager m = soil(1000.0);
  Tensor3 t = state(4000.0, 2000.0, 3000.0, 3000.0);
  m.return_map(t);
  EXPECT_NEAR(first_invariant(t), 5196.1524, 1e-4);
  EXPECT_NEAR(t(0, 0), 5196.1524 / 3.0, 1e-4);
  EXPECT_NEAR(second_invariant(t), 0.0, 1e-9);
  EXPECT_NEAR(m.yield(t), 0.0, 1e-9);
}

TEST(DruckerPragerLaw, TensionBelowTheCutOffKeepsItsMeanStress) {
  // I1 = 3000 Pa of tension, below the apex: the strength there is k_c − 3000 α_φ = 351.666 Pa,
  // so a shear of 2 kPa is scaled to it radially and the tension stays.
  const DruckerPrager m = soil(1000.0);
  Tensor3 t = state(1000.0, 1000.0, 2000.0, 1000.0);
  m.return_map(t);
  EXPECT_NEAR(first_invariant(t), 3000.0, 1e-9);
  EXPECT_NEAR(t(0, 1), 351.6658, 1e-4);
  EXPECT_NEAR(m.yield(t), 0.0, 1e-9);
}

TEST(DruckerPragerLaw, SteadyShearOnTheConeIsPerfectlyPlastic) {
  // On the cohesionless cone at p = 10 kPa (τ = 3·10⁴/√39 = 4803.845 Pa) under the strain rate
  // ε̇_xy = γ = 0.01/s (ψ = 0): λ̇ = (G/√J2) s:ε̇ / G = 2γ, the plastic rate cancels the elastic
  // 2Gγ exactly, and the reported plastic strain rate is λ̇/√3 = 0.0115470/s.
  const DruckerPrager m = soil();
  const Tensor3 s = sheared(10e3, 4803.844614152614);
  ASSERT_NEAR(m.yield(s), 0.0, 1e-9);
  Tensor3 l = Tensor3::Zero();
  l(0, 1) = l(1, 0) = 0.01;
  const MaterialRate r = m.rates(s, l);
  EXPECT_NEAR(r.plastic_rate, 0.02 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(r.stress_rate.norm(), 0.0, 1e-9 * 2.0 * m.elastic.shear * 0.01);
  // A kick keeps the stress on the surface: f = 0 within round-off, the multiplier ≥ 0.
  const Tensor3 after = m.update(s, r.stress_rate, 1e-3, 2000.0);
  EXPECT_NEAR(m.yield(after), 0.0, 1e-9);
  // Unloading (the reverse shear) is elastic: no plastic rate at all.
  const MaterialRate back = m.rates(s, -l);
  EXPECT_EQ(back.plastic_rate, 0.0);
  EXPECT_TRUE(back.stress_rate.isApprox(m.elastic.elastic_rate(-l)));
  // Inside the cone nothing yields.
  EXPECT_EQ(m.rates(sheared(10e3, 1000.0), l).plastic_rate, 0.0);
}

TEST(DruckerPragerLaw, ARigidSpinOnlyRotatesTheStress) {
  // L = [[0, −Ω], [Ω, 0]], Ω = 2/s: ε̇ = 0, so even on the cone the rate is the rotation
  // ωσ − σω alone, with no plastic flow; it is traceless and orthogonal to the deviator (I1
  // and J2 do not change), and its shear is −Ω (σ_yy − σ_xx) = −4 kPa for σ_xx = −3,
  // σ_yy = −1 kPa.
  const DruckerPrager m = soil();
  Tensor3 s = state(-3e3, -1e3, 0.0, -2e3);
  Tensor3 l = Tensor3::Zero();
  l(0, 1) = -2.0;
  l(1, 0) = 2.0;
  const MaterialRate r = m.rates(s, l);
  EXPECT_EQ(r.plastic_rate, 0.0);
  EXPECT_NEAR(r.stress_rate(0, 1), -4e3, 1e-9);
  EXPECT_NEAR(r.stress_rate.trace(), 0.0, 1e-9);
  EXPECT_NEAR((deviator(s).array() * r.stress_rate.array()).sum(), 0.0, 1e-6);
  // On the cone as well: a spin is no loading.
  const Tensor3 on = sheared(10e3, 4803.844614152614);
  EXPECT_EQ(m.rates(on, l).plastic_rate, 0.0);
}

TEST(DruckerPragerLaw, ConstitutiveRateIsFrameIndifferent) {
  // Rotating the state and the strain rate by R rotates the objective rate by R (isotropy):
  // rate(RσRᵀ, RDRᵀ) = R rate(σ, D) Rᵀ, and the multiplier is the same.
  const DruckerPrager m = soil(1000.0);
  Tensor3 s = state(-10e3, -40e3, 15e3, -25e3);
  m.return_map(s);
  Tensor3 d = Tensor3::Zero();
  d(0, 0) = 0.002;
  d(0, 1) = d(1, 0) = 0.01;
  const Tensor3 r = rotation(35.0 * kDeg);
  const auto plain = m.rate(s, d);
  const auto turned = m.rate(r * s * r.transpose(), r * d * r.transpose());
  ASSERT_GT(plain.multiplier, 0.0);
  EXPECT_NEAR(turned.multiplier, plain.multiplier, 1e-12 * plain.multiplier);
  EXPECT_LT((turned.stress_rate - r * plain.stress_rate * r.transpose()).norm(), 1e-9 * plain.stress_rate.norm());
}

const BinghamFluid kFluid{100.0, 0.5, 10.0, TaitEos(1500.0, 20.0)};

// Simple shear v_x = γ y: L_xy = γ, so γ̇ = γ.
Tensor3 simple_shear(double rate) {
  Tensor3 l = Tensor3::Zero();
  l(0, 1) = rate;
  return l;
}

TEST(BinghamLaw, ViscousStressAtHighAndLowShearRate) {
  // τ_y = 100 Pa, μ_B = 0.5 Pa s, m = 10 s. At γ̇ = 2/s the fluid is yielded: τ_xy =
  // τ_y (1 − e^{−20}) + μ_B γ̇ = 101.0 Pa, Bingham's τ_y + μ_B γ̇. At γ̇ = 10⁻⁶/s it is
  // "unyielded", a fluid of viscosity μ_B + τ_y m = 1000.5 Pa s: τ_xy = 1.0005 mPa.
  const MaterialRate fast = kFluid.rates(Tensor3::Zero(), simple_shear(2.0));
  EXPECT_NEAR(fast.stress_rate(0, 1), 101.0, 1e-6);
  EXPECT_NEAR(fast.plastic_rate, 2.0 / std::sqrt(3.0), 1e-12);
  const MaterialRate slow = kFluid.rates(Tensor3::Zero(), simple_shear(1e-6));
  EXPECT_NEAR(slow.stress_rate(0, 1), 1.0004950e-3, 1e-12);
  EXPECT_NEAR(slow.stress_rate(0, 0), 0.0, 1e-15);
  // The viscous time-step limit and the sound speed the contract reports.
  EXPECT_DOUBLE_EQ(kFluid.max_kinematic_viscosity(1500.0), 1000.5 / 1500.0);
  EXPECT_DOUBLE_EQ(kFluid.signal_speed(1500.0), 20.0);
}

TEST(BinghamLaw, StressIsAFunctionOfTheStateNotOfItsHistory) {
  // The update is τ − p(ρ) I whatever the previous stress and the step; a spin alone gives no
  // viscous stress (a rigidly rotating fluid is at rest in its own frame).
  Tensor3 tau = Tensor3::Zero();
  tau(0, 1) = tau(1, 0) = 30.0;
  const Tensor3 a = kFluid.update(Tensor3::Zero(), tau, 1e-3, 1515.0);
  const Tensor3 b = kFluid.update(state(-5e3, 7e3, 900.0, 1.0), tau, 0.5, 1515.0);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, kFluid.stress(tau, 1515.0));
  Tensor3 spin = Tensor3::Zero();
  spin(0, 1) = -1.0;
  spin(1, 0) = 1.0;
  const MaterialRate r = kFluid.rates(Tensor3::Zero(), spin);
  EXPECT_EQ(r.stress_rate.norm(), 0.0);
  EXPECT_EQ(r.plastic_rate, 0.0);
}

TEST(BinghamLaw, ViscousStressIsFrameIndifferent) {
  Tensor3 d = Tensor3::Zero();
  d(0, 0) = 0.3;
  d(1, 1) = -0.1;
  d(0, 1) = d(1, 0) = 0.2;
  const Tensor3 r = rotation(-50.0 * kDeg);
  const Tensor3 turned = kFluid.deviatoric_stress(r * d * r.transpose());
  EXPECT_LT((turned - r * kFluid.deviatoric_stress(d) * r.transpose()).norm(), 1e-12 * turned.norm());
}

// Two soil particles of slides 0 and 1, with a stress, a stress rate and a plastic rate.
sph::ParticleStore<2> two_slides() {
  sph::ParticleStore<2> store(2, {.soil = true});
  std::uint8_t* phase = store.u8(sph::Field::Phase);
  std::uint8_t* body = store.u8(sph::Field::Body);
  for (std::size_t i = 0; i < 2; ++i) {
    phase[i] = static_cast<std::uint8_t>(scene::Phase::Soil);
    body[i] = static_cast<std::uint8_t>(i);
    pack_stress<2>(sheared(10e3, 500.0), &store.f64(sph::Field::Stress)[4 * i]);
    pack_stress<2>(sheared(0.0, 1e5), &store.f64(sph::Field::StressRate)[4 * i]);
    pack_stress<2>(Tensor3::Zero(), &store.f64(sph::Field::StressPred)[4 * i]);
    store.f64(sph::Field::PlasticStrain)[i] = 0.1;
    store.f64(sph::Field::PlasticRate)[i] = 2.0;
    store.f64(sph::Field::Density)[i] = store.f64(sph::Field::DensityPred)[i] = 2000.0;
  }
  return store;
}

TEST(SlideKick, ARigidSlideHasNoStressUpdate) {
  sph::ParticleStore<2> store = two_slides();
  const sph::ParticleStore<2> before = two_slides();
  sim::kick_slide_state<2>(RigidSlide{}, 0, store, 0.01, true, 1);
  for (const sph::Field f : {sph::Field::Stress, sph::Field::StressPred, sph::Field::PlasticStrain}) {
    const int k = f == sph::Field::PlasticStrain ? 2 : 8;
    for (int c = 0; c < k; ++c) EXPECT_EQ(store.f64(f)[c], before.f64(f)[c]) << sph::spec(f).name;
  }
}

TEST(SlideKick, ALawAdvancesOnlyItsOwnSlide) {
  // Slide 0, Drucker–Prager: σ ← update(σ, σ̇, ½Δt), the prediction from the kicked σ, and
  // εᵖ ← εᵖ + ½Δt ε̇ᵖ = 0.1 + 0.01·2; slide 1's particle is not touched.
  const DruckerPrager m = soil(1000.0);
  sph::ParticleStore<2> store = two_slides();
  sim::kick_slide_state<2>(m, 0, store, 0.01, true, 1);
  const Tensor3 rate = sheared(0.0, 1e5);
  const Tensor3 kicked = m.update(sheared(10e3, 500.0), rate, 0.01, 2000.0);
  EXPECT_EQ(unpack_stress<2>(&store.f64(sph::Field::Stress)[0]), kicked);
  EXPECT_EQ(unpack_stress<2>(&store.f64(sph::Field::StressPred)[0]), m.update(kicked, rate, 0.01, 2000.0));
  EXPECT_DOUBLE_EQ(store.f64(sph::Field::PlasticStrain)[0], 0.12);
  EXPECT_EQ(unpack_stress<2>(&store.f64(sph::Field::Stress)[4]), sheared(10e3, 500.0));
  EXPECT_EQ(store.f64(sph::Field::PlasticStrain)[1], 0.1);
}

}  // namespace
}  // namespace landslide::physics
