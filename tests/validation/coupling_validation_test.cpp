// Soil–water interface coupling (docs/physics.md §1.4 option B) at coarse resolution: the bundled fast
// subaerial slide (V9) makes a wave of Heller & Hager's size, the water stops the slide and
// no water ends up inside it; a submerged stable heap stays put; the hard cases H1 and
// H5 run stably. The finer runs are in bench/ (bash bench/run.sh coupled).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fast_slide_formula.hpp"
#include "probes/water_in_slide.hpp"
#include "scene_run.hpp"

namespace landslide::testing {
namespace {


// Water more than Δx inside the slide at the end of a run (water_in_slide.hpp).
int water_deeper_than_dx_in_soil(const SceneRun& r) {
  probes::WaterInSlide<2> counter(r.config.dx, r.config.grid_lo, r.config.grid_hi);
  return static_cast<int>(counter.count(r.sim->particles(), r.config.grid_lo, r.config.grid_hi));
}

double max_of(const probes::Series& s, int column = 0) {
  double m = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < s.t.size(); ++k) m = std::max(m, s.values[k * s.columns + column]);
  return m;
}

TEST(V9FastSlide, CoarseSlideMakesAHellerHagerWaveAndStopsInTheWater) {
  // Δx = 2 cm: 15 particles over the depth, 7 over the slide's thickness.
  const auto r = run_scene("scenes/fast_slide_subaerial.yaml",
                           {"resolution.dx=0.02", "run.end_time=1.6", "run.output_interval=0"}, 2);
  ASSERT_EQ(r.outcome.status, sim::RunStatus::Completed) << (r.outcome.diagnostic ? r.outcome.diagnostic->message() : "");

  // The near-field maximum a_M against the formula, over the gauges 1.7–3.7 m past the toe
  // (g1, 0.7 m past it, stands in the slide's own splash and is left out), after the report's
  // 25 ms running median, which drops splash crossing a gauge. V_s is Heller & Hager's, as in
  // the V7 sweep: the centroid's speed at the still-water level. V7 asks for ±30 %; at this
  // resolution a_M moves by ±20 % with small changes of the model (+17 % to +40 % so far,
  // bench/results/coupled_bench.md; +20 % with XSPH, the default since 2026-12-18) and ±10 %
  // by chance (bench/v7_spread.py), so the coarse test holds ±50 %: the wave's size, which a
  // coupling that does not push the water misses by far.
  const auto formula = fast_slide_formula(impact_speed(4.0));
  const double a_m = filtered_max_crest(r, {"g2", "g3", "g4"});
  std::printf("a_M = %.3f m against Heller & Hager's %.3f m (P = %.2f)\n", a_m, formula.max_amplitude,
              formula.impulse_product);
  EXPECT_NEAR(a_m, formula.max_amplitude, 0.5 * formula.max_amplitude);
  // The wave travels: it reaches g4 (3.7 m out) after g2.
  const auto& g2 = r.series("g2");
  const auto& g4 = r.series("g4");
  auto arrival = [](const probes::Series& g) { return probes::ProbeSet<2>::summarise(g, 0.01).arrival_time; };
  EXPECT_LT(arrival(g2), arrival(g4));

  // The water takes the slide's momentum: its kinetic energy peaks at impact and is nearly gone.
  const auto& energy = r.series("soil_energy");
  const double peak = max_of(energy);
  const double last = energy.values.back();
  std::printf("soil kinetic energy: peak %.1f J/m, at t = %.2f s %.2f J/m\n", peak, energy.t.back(), last);
  EXPECT_LT(last, 0.05 * peak);

  // The target is none: the separation (the default) keeps the water out (0 of 4605 on
  // 2026-12-23 and 2026-12-24).
  const int inside = water_deeper_than_dx_in_soil(r);
  std::printf("water particles more than dx inside the slide: %d of %zu; %lld trades drained\n", inside,
              r.sim->fluid_count(), static_cast<long long>(r.sim->drained_count()));
  EXPECT_EQ(inside, 0);
}

// A dense heap with faces flatter than φ under still water stays put and makes no wave: its
// effective stress starts from the buoyant unit weight and the pore pressure holds it up.
// Without the pore pressure's lift (checked once) the same heap settles at 11 mm/s rms.
void expect_heap_at_rest(const std::vector<std::string>& overrides) {
  const auto r = run_scene("tests/scenes/submerged_heap.yaml", overrides, 2);
  ASSERT_EQ(r.outcome.status, sim::RunStatus::Completed) << (r.outcome.diagnostic ? r.outcome.diagnostic->message() : "");
  const double soil_mass = static_cast<double>(r.sim->soil_count()) * r.config.soil.materials[0].mass;
  const double v_rms = std::sqrt(2.0 * max_of(r.series("soil_energy")) / soil_mass);
  std::printf("heap: max rms speed %.2g m/s\n", v_rms);
  EXPECT_LT(v_rms, 4e-3);
  for (const char* gauge : {"above_heap", "beside_heap"}) {
    const auto summary = probes::ProbeSet<2>::summarise(r.series(gauge), 0.001);
    std::printf("%s: crest %.2g m, trough %.2g m\n", gauge, summary.max_crest, summary.min_trough);
    EXPECT_LT(std::max(summary.max_crest, -summary.min_trough), 1e-3) << gauge;
  }
  const auto& height = r.series("height");
  EXPECT_NEAR(height.values.back(), height.values.front(), 0.25 * r.config.dx);
  EXPECT_EQ(water_deeper_than_dx_in_soil(r), 0);
}

// The default interface coupling carries the unlike-pair separation (soil_water_coupling.hpp),
// whose gate is closed where the interface is where it should be, so at its strongest it
// leaves the heap as it was; the plain pair force alone holds the heap too.
TEST(SubmergedSoil, StableHeapStaysPutAndMakesNoWave) { expect_heap_at_rest({}); }
TEST(InterfaceSeparation, StableHeapStaysPutWithoutItToo) { expect_heap_at_rest({"numerics.interface_separation=0"}); }

// ... and it keeps the water out of the slow slide (V8, Δx = 3 cm to 2 s), where the plain
// interface coupling lets the phases interleave (15 water particles inside at the end, 117 at
// 1 cm; docs/notes/water_enclosed_by_slide.md), without loading the slide: the front and the trough above it move as
// in the plain run while nothing has mixed yet.
TEST(InterfaceSeparation, KeepsTheWaterOutOfTheSlowSlideWithoutHoldingItBack) {
  const std::vector<std::string> separated = {"resolution.dx=0.03", "run.output_interval=0"};
  std::vector<std::string> without = separated;
  without.push_back("numerics.interface_separation=0");
  const auto plain = run_scene("scenes/slow_slide_submerged.yaml", without, 2);
  const auto r = run_scene("scenes/slow_slide_submerged.yaml", separated, 2);
  ASSERT_GT(r.config.water.interface_separation, 0.0);  // on by default
  ASSERT_EQ(r.outcome.status, sim::RunStatus::Completed) << (r.outcome.diagnostic ? r.outcome.diagnostic->message() : "");
  const auto& inside = r.series("water_in_slide");
  std::printf("water inside the slide: at most %.0f, at the end %.0f (without the separation %.0f)\n", max_of(inside),
              inside.values.back(), plain.series("water_in_slide").values.back());
  EXPECT_LE(max_of(inside), 1.0);
  EXPECT_EQ(water_deeper_than_dx_in_soil(r), static_cast<int>(inside.values.back()));
  auto at = [](const probes::Series& s, double t) {
    std::size_t k = 0;
    while (k + 1 < s.t.size() && s.t[k] < t - 1e-9) ++k;
    return s.values[k * s.columns];
  };
  const double front = at(r.series("front"), 1.0), plain_front = at(plain.series("front"), 1.0);
  const double trough = at(r.series("g_above_slide"), 0.5), plain_trough = at(plain.series("g_above_slide"), 0.5);
  std::printf("at 1 s the front is at %.3f m (plain %.3f m); at 0.5 s the water above it at %.4f m (plain %.4f m)\n",
              front, plain_front, trough, plain_trough);
  EXPECT_NEAR(front, plain_front, r.config.dx);
  EXPECT_NEAR(trough, plain_trough, 1e-3);
}

// A water particle that the slide has closed round drains out of it (trapped_water_drainage.hpp).
// Planted here: in the heap at rest, a grain five rows under its top (at x = 1.01 m, y = 0.09 m,
// the top at 0.19 m) trades places with a water particle at the same height beside the heap,
// so the water particle sits in a one-site hole with soil all round. The drainage (on by
// default here) trades it upward one site a step until it is out; turned off, nothing moves it,
// and it is still inside at the end.
struct Pocket {
  int inside;            // water more than Δx inside the heap at the end
  std::int64_t drained;  // trades
  double height_above_top;  // the planted particle's height above the heap's top, y − 0.19 m
};
Pocket plant_a_pocket_and_run(const std::vector<std::string>& overrides) {
  std::vector<std::string> o = overrides;
  o.push_back("run.end_time=0.02");
  SceneRun r = prepare_scene("tests/scenes/submerged_heap.yaml", o, 2);
  const std::int32_t id = plant_water_pocket(r, {1.01, 0.09}, {0.21, 0.09});
  auto& store = r.sim->particles();
  run::Observer<2> quiet;
  r.outcome = run::loop(*r.sim, *r.probes, static_cast<io::Writer<2>*>(nullptr), quiet);
  EXPECT_EQ(r.outcome.status, sim::RunStatus::Completed);
  Pocket out{water_deeper_than_dx_in_soil(r), r.sim->drained_count(), 0.0};
  const std::int32_t* ids = store.i32(sph::Field::Id);
  for (std::size_t i = 0; i < store.size(); ++i) {
    if (ids[i] == id) out.height_above_top = store.vec(sph::Field::Position)[i][1] - 0.19;
  }
  return out;
}

TEST(InterfaceDrainage, WaterTheSlideHasClosedRoundDrainsOutOfIt) {
  const Pocket drained = plant_a_pocket_and_run({});
  const Pocket kept = plant_a_pocket_and_run({"numerics.interface_drainage=false"});
  std::printf("with drainage: %d inside, %lld trades, the pocket %.3f m above the top; without: %d inside, %.3f m\n",
              drained.inside, static_cast<long long>(drained.drained), drained.height_above_top, kept.inside,
              kept.height_above_top);
  EXPECT_EQ(kept.inside, 1);
  EXPECT_EQ(kept.drained, 0);
  EXPECT_LT(kept.height_above_top, -0.05);  // where it was planted, 0.1 m down
  EXPECT_EQ(drained.inside, 0);
  EXPECT_GE(drained.drained, 4);            // five rows to the top, fewer if the last is only partly soil
  EXPECT_LE(drained.drained, 6);
  EXPECT_GT(drained.height_above_top, -0.03);  // within the top row or above it
}

// Total energy (water and soil, kinetic + potential) never rises above its start: the hard
// cases' "bounded energy budget".
void expect_energy_bounded(const SceneRun& r) {
  const auto& e = r.series("energy");
  const double start = e.values[2];
  const double peak = max_of(e, 2);
  std::printf("total energy: start %.2f J/m, peak %.2f J/m, end %.2f J/m\n", start, peak, e.values.back());
  EXPECT_LE(peak, start + 1e-3 * std::abs(start));
}

// H5: a thin water layer (3Δx) over a slide: the heap, made much weaker than its faces (φ = 10°
// against 21.8°), slumps under 6 cm of water. It must run to its end stably, with no water
// inside it.
TEST(H5ThinWaterOverSlide, SlumpingHeapUnderThreeParticlesOfWaterRunsStably) {
  const auto r = run_scene("tests/scenes/submerged_heap.yaml",
                           {"water.regions[0].box.max.y=0.26", "water.level=0.26",
                            "slides[0].drucker_prager.friction_deg=10"},
                           2);
  ASSERT_EQ(r.outcome.status, sim::RunStatus::Completed) << (r.outcome.diagnostic ? r.outcome.diagnostic->message() : "");
  const auto& height = r.series("height");
  const double drop = height.values.front() - height.values.back();
  std::printf("heap top dropped %.3f m\n", drop);
  EXPECT_GT(drop, r.config.dx);  // it slumps: a slide, not a heap at rest
  EXPECT_EQ(water_deeper_than_dx_in_soil(r), 0);
  expect_energy_bounded(r);
}

// H1: the fast slide at the top of V9's range, launched at 7 m/s so that it meets the water
// at about 8 m/s (coarse here; the fine run is in bench/). Stable, bounded, and the water
// stays out of the slide.
TEST(H1FastestSlide, EightMetresPerSecondImpactRunsStably) {
  const auto r = run_scene("scenes/fast_slide_subaerial.yaml",
                           {"resolution.dx=0.03", "run.end_time=1.0", "run.output_interval=0",
                            "slides[0].initial_velocity.x=4.95", "slides[0].initial_velocity.y=-4.95"},
                           2);
  ASSERT_EQ(r.outcome.status, sim::RunStatus::Completed) << (r.outcome.diagnostic ? r.outcome.diagnostic->message() : "");
  std::printf("front speed max %.2f m/s, %lld particles left over the top\n", max_of(r.series("front"), 1),
              static_cast<long long>(r.sim->lost_count()));
  EXPECT_GT(max_of(r.series("front"), 1), 6.5);
  const int inside = water_deeper_than_dx_in_soil(r);
  std::printf("water particles more than dx inside the slide: %d of %zu\n", inside, r.sim->fluid_count());
  EXPECT_EQ(inside, 0);
  expect_energy_bounded(r);
}

}  // namespace
}  // namespace landslide::testing
