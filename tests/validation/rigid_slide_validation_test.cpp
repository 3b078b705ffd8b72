// Rigid slides against theory.
// In prescribed motion (physics/prescribed_motion.hpp), as a moving boundary for the water: a
// piston pushed into still water at U makes the shallow-water bore whose level and speed follow
// from mass and momentum across it (Stoker 1957, §10.6),
//   U = (h1 − h) √(g (h1 + h) / (2 h h1)),   c = h1 U / (h1 − h),
// here h = 0.3 m, U = 0.3 m/s: h1 = 0.3547 m, c = 1.95 m/s (tests/scenes/piston_bore.yaml).
// Sliding freely (physics/rigid_body_contact.hpp): a dry block on a Coulomb ramp slides at
// g (sin θ − tan δ cos θ) or stays (tests/scenes/rigid_block_incline.yaml); a block in still
// water floats at the water's density and sinks at (ρ_b − ρ_w) g / (ρ_b + C_a ρ_w) when heavier
// (tests/scenes/rigid_block_buoyancy.yaml).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene/particle_layout.hpp"
#include "scene_run.hpp"

namespace landslide::testing {
namespace {

constexpr double kG = 9.81, kDepth = 0.3, kPistonSpeed = 0.3;

double piston_speed_for(double h1) {
  return (h1 - kDepth) * std::sqrt(kG * (h1 + kDepth) / (2.0 * kDepth * h1));
}

// h1 by bisection on the monotone piston_speed_for.
double bore_level() {
  double lo = kDepth, hi = 2.0 * kDepth;
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    (piston_speed_for(mid) < kPistonSpeed ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double mean_between(const probes::Series& s, double t0, double t1) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < s.t.size(); ++k) {
    if (s.t[k] >= t0 && s.t[k] <= t1) {
      sum += s.values[k];
      ++n;
    }
  }
  return n > 0 ? sum / n : std::nan("");
}

TEST(RigidPiston, PushesTheShallowWaterBoreOfItsSpeed) {
  const auto r = run_scene("tests/scenes/piston_bore.yaml", {"resolution.dx=0.02", "run.output_interval=0"}, 2);
  ASSERT_EQ(r.outcome.status, sim::RunStatus::Completed) << (r.outcome.diagnostic ? r.outcome.diagnostic->message() : "");
  const double h1 = bore_level();
  const double jump = h1 - kDepth, celerity = h1 * kPistonSpeed / jump;
  ASSERT_NEAR(h1, 0.3547, 5e-4);

  // The piston follows its keyframes: a 0.1 s ramp to U, then U held, from its face at 0.14 m.
  const auto& front = r.series("front");
  const double t_end = front.t.back();
  EXPECT_NEAR(front.values[(front.t.size() - 1) * front.columns], 0.14 + kPistonSpeed * (t_end - 0.05), 1e-4);

  auto arrival = [](const probes::Series& g) { return probes::ProbeSet<2>::summarise(g, 0.01).arrival_time; };
  const auto& g15 = r.series("g1_5");
  const auto& g35 = r.series("g3_5");
  const double speed = 2.0 / (arrival(g35) - arrival(g15));
  // At Δx = 2 cm (15 particles over the depth) the undular bore's leading wave runs 4 % slow and
  // its mean level stands 9–10 % high, the first undulation weighing on a record that ends
  // before many follow; the bounds hold 6 % and 15 %.
  std::printf("bore speed %.3f m/s (theory %.3f m/s)\n", speed, celerity);
  EXPECT_NEAR(speed, celerity, 0.06 * celerity);
  // The undular bore's mean level from 0.2 s behind its front to the end of the record (the
  // reflection from the far wall comes later).
  for (const char* name : {"g1_5", "g2_5", "g3_5"}) {
    const auto& g = r.series(name);
    const double level = mean_between(g, arrival(g) + 0.2, t_end);
    std::printf("%s: mean level behind the bore %.4f m (theory %.4f m)\n", name, level, jump);
    EXPECT_NEAR(level, jump, 0.15 * jump);
  }
}


// Every particle of a rigid body moves with the same velocity: the body keeps its shape.
double rigid_velocity_spread(const SceneRun& r) {
  const auto& store = r.sim->particles();
  const auto* v = store.vec(sph::Field::Velocity);
  const auto* phase = store.u8(sph::Field::Phase);
  const sph::Vec<2>* first = nullptr;
  double spread = 0.0;
  for (std::size_t i = 0; i < store.size(); ++i) {
    if (phase[i] != static_cast<std::uint8_t>(scene::Phase::Soil)) continue;
    if (!first) first = &v[i];
    spread = std::max(spread, (v[i] - *first).norm());
  }
  return spread;
}

// Along-slope distance the block's front has travelled on the 30° ramp, at sample k.
double slope_travel(const probes::Series& front, std::size_t k) {
  return (front.values[k * front.columns] - front.values[0]) / std::cos(M_PI / 6);
}

TEST(RigidBlockIncline, SlidesAtGTimesSinMinusMuCosAndStaysWhenFrictionHolds) {
  constexpr double kDelta = 20.0 * M_PI / 180;
  const auto r = run_scene("tests/scenes/rigid_block_incline.yaml", {}, 2);
  ASSERT_EQ(r.outcome.status, sim::RunStatus::Completed) << (r.outcome.diagnostic ? r.outcome.diagnostic->message() : "");
  const double a = kG * (std::sin(M_PI / 6) - std::tan(kDelta) * std::cos(M_PI / 6));  // 1.813 m/s²
  const auto& front = r.series("front");
  for (std::size_t k = 10; k < front.t.size(); k += 10) {
    const double expected = 0.5 * a * front.t[k] * front.t[k];
    EXPECT_NEAR(slope_travel(front, k), expected, 0.01 * expected + 1e-4) << "t = " << front.t[k];
  }
  std::printf("block on the ramp: %.4f m at %.3f s (theory %.4f m)\n", slope_travel(front, front.t.size() - 1),
              front.t.back(), 0.5 * a * front.t.back() * front.t.back());
  EXPECT_EQ(rigid_velocity_spread(r), 0.0);

  // Friction at 35° holds the block on the 30° ramp.
  const auto held = run_scene("tests/scenes/rigid_block_incline.yaml", {"slides[0].rigid.free_sliding.basal_friction_deg=35"}, 2);
  ASSERT_EQ(held.outcome.status, sim::RunStatus::Completed);
  const auto& still = held.series("front");
  EXPECT_LT(std::abs(slope_travel(still, still.t.size() - 1)), 1e-6);
}

// The block's bottom (the deposit probe: the highest soil edge, less its 0.2 m height, is the
// bottom when the block stays square), from its start.
double sink(const probes::Series& top, std::size_t k) { return top.values[k] - top.values[0]; }

TEST(RigidBlockBuoyancy, FloatsAtTheWatersDensityAndSinksWithItsAddedMassWhenHeavier) {
  const auto neutral = run_scene("tests/scenes/rigid_block_buoyancy.yaml", {"resolution.dx=0.02"}, 2);
  ASSERT_EQ(neutral.outcome.status, sim::RunStatus::Completed)
      << (neutral.outcome.diagnostic ? neutral.outcome.diagnostic->message() : "");
  const auto& top = neutral.series("deposit");
  double drift = 0.0;
  for (std::size_t k = 0; k < top.t.size(); ++k) drift = std::max(drift, std::abs(sink(top, k)));
  // Free of the water's pressure it would fall 1.2 m in 0.5 s.
  std::printf("neutral block: largest drift %.2e m in %.2f s\n", drift, top.t.back());
  EXPECT_LT(drift, 1e-3);

  const auto heavy = run_scene("tests/scenes/rigid_block_buoyancy.yaml", {"resolution.dx=0.02", "slides[0].rigid.density=2000"}, 2);
  ASSERT_EQ(heavy.outcome.status, sim::RunStatus::Completed);
  const auto& fall = heavy.series("deposit");
  constexpr double kAddedMass = 1.19;  // square prism (Newman 1977)
  const double theory = (2000.0 - 1000.0) * kG / (2000.0 + kAddedMass * 1000.0);  // 3.08 m/s²
  // The first 0.05 s, before the wake's drag grows: y = −a t²/2.
  const auto k = static_cast<std::size_t>(std::lower_bound(fall.t.begin(), fall.t.end(), 0.05) - fall.t.begin());
  const double a = -2.0 * sink(fall, k) / (fall.t[k] * fall.t[k]);
  std::printf("heavy block: initial acceleration %.3f m/s² (added-mass theory %.3f m/s²)\n", a, theory);
  EXPECT_NEAR(a, theory, 0.1 * theory);
  EXPECT_EQ(rigid_velocity_spread(heavy), 0.0);
}

}  // namespace
}  // namespace landslide::testing
