// The seepage coupling (docs/physics.md §1.4 option A, physics/seepage_coupling.hpp) at coarse
// resolution: the bundled fast slide as Fritz's permeable granulate (n = 0.39, 4 mm grains, so
// Ergun's drag) makes Heller & Hager's wave and lets water into its pores; a stable heap with
// water in its pores stays nearly put; and what the coupling refuses, with the field named.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fast_slide_formula.hpp"
#include "scenefile/scene_file.hpp"
#include "scenefile/translate.hpp"
#include "scene/particle_layout.hpp"
#include "scene_run.hpp"
#include "sim/setup.hpp"

namespace landslide::testing {
namespace {

const std::vector<std::string> kCoarseFastSlide = {"resolution.dx=0.03", "run.end_time=1.6", "run.output_interval=0"};

std::vector<std::string> with_seepage(std::vector<std::string> o) {
  o.insert(o.end(), {"numerics.coupling=COUPLING_SEEPAGE", "slides[0].drucker_prager.porosity=0.39",
                     "slides[0].drucker_prager.grain_diameter=0.004"});
  return o;
}

double max_of(const probes::Series& s) {
  double m = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < s.t.size(); ++k) m = std::max(m, s.values[k * s.columns]);
  return m;
}

// The coarse check of the seepage coupling on the fast slide: a wave of Heller & Hager's size
// (V7's ±30 % widened by one run's chance, ±10 %: +30 % here, +28 % with h = 1.3 Δx), and a
// slide that the water and the drag stop. It does not compare
// the couplings: one run's a_M carries a breaking wave's chance (2.5 % standard deviation, up to
// ±10 %, from micrometre-per-second nudges of the launch: bench/v7_spread.py), and small changes of
// either model move it by as much; the sweep compares them (5 of 8 runs inside ±30 % under
// seepage, 2 under the interface coupling, docs/validation/README.md).
TEST(SeepageFastSlide, PermeableGranulateMakesAHellerHagerWaveAndStops) {
  const auto r = run_scene("scenes/fast_slide_subaerial.yaml", with_seepage(kCoarseFastSlide), 2);
  ASSERT_EQ(r.outcome.status, sim::RunStatus::Completed) << (r.outcome.diagnostic ? r.outcome.diagnostic->message() : "");
  const double formula = fast_slide_formula(impact_speed(4.0)).max_amplitude;
  const double a_m = filtered_max_crest(r, {"g2", "g3", "g4"});
  std::printf("a_M: %.3f m, Heller & Hager %.3f m\n", a_m, formula);
  EXPECT_NEAR(a_m, formula, 0.4 * formula);
  const auto& energy = r.series("soil_energy");
  std::printf("soil kinetic energy: peak %.1f J/m, at %.2f s %.2f J/m\n", max_of(energy), energy.t.back(),
              energy.values.back());
  EXPECT_LT(energy.values.back(), 0.05 * max_of(energy));
  // Water enters the granulate's pores: some water particles sit deep inside the slide, where
  // the interface coupling keeps them out.
  const auto& store = r.sim->particles();
  const double* porosity = store.f64(sph::Field::Porosity);
  const auto* phase = store.u8(sph::Field::Phase);
  int in_pores = 0;
  for (std::size_t i = 0; i < store.size(); ++i) {
    if (phase[i] == static_cast<std::uint8_t>(scene::Phase::Water) && porosity[i] < 0.6) ++in_pores;
  }
  std::printf("water particles in the pores (n < 0.6): %d\n", in_pores);
  EXPECT_GT(in_pores, 5);
}

// The stable submerged heap of tests/scenes/submerged_heap.yaml (φ = 40°, faces at 21.8°) as a
// skeleton of n = 0.4 (its dry density, 1950 − 0.4 · 1000 = 1550 kg/m³) whose pores the water
// fills, k = 1 mm/s. The pore water's lattice (spacing Δx/√n) meets the open water's at the
// heap's faces, and the heap creeps where the interface coupling's holds still: 19 mm/s rms at
// most, its top 6.4 mm lower after 1 s, against 1.2 mm/s under the interface coupling. Broken
// once (the water's p∇n pull, and so the skeleton's buoyancy, dropped), it reaches 27 mm/s.
TEST(SeepageSubmergedHeap, StableHeapWithWaterInItsPoresStaysNearlyPut) {
  const auto r = run_scene("tests/scenes/submerged_heap.yaml",
                           {"numerics.coupling=COUPLING_SEEPAGE", "slides[0].drucker_prager.porosity=0.4",
                            "slides[0].drucker_prager.permeability=0.001", "slides[0].drucker_prager.density=1550"},
                           2);
  ASSERT_EQ(r.outcome.status, sim::RunStatus::Completed) << (r.outcome.diagnostic ? r.outcome.diagnostic->message() : "");
  const double soil_mass = static_cast<double>(r.sim->soil_count()) * r.config.soil.materials[0].mass;
  const double v_rms = std::sqrt(2.0 * max_of(r.series("soil_energy")) / soil_mass);
  const auto& height = r.series("height");
  std::printf("heap: max rms speed %.3g m/s, top moved %.2g m\n", v_rms, height.values.back() - height.values.front());
  EXPECT_LT(v_rms, 0.023);
  EXPECT_NEAR(height.values.back(), height.values.front(), 0.4 * r.config.dx);
  for (const char* gauge : {"above_heap", "beside_heap"}) {
    const auto summary = probes::ProbeSet<2>::summarise(r.series(gauge), 0.001);
    EXPECT_LT(std::max(summary.max_crest, -summary.min_trough), 2e-3) << gauge;
  }
}

// What sim::unsupported says of a scene file with overrides.
std::string refusal(const std::string& scene, const std::vector<std::string>& overrides) {
  const auto loaded = scenefile::load_scene_file(source_path(scene), overrides);
  EXPECT_TRUE(loaded.ok());
  return sim::unsupported(scenefile::to_scene(loaded.scenario)).value_or("");
}

TEST(SeepageCouplingScope, RefusesWhatItDoesNotModelNamingTheField) {
  // A rigid (or Bingham) slide is impermeable.
  const std::string rigid = refusal("tests/scenes/piston_bore.yaml", {"numerics.coupling=COUPLING_SEEPAGE"});
  EXPECT_EQ(rigid.rfind("slides[0]:", 0), 0u) << rigid;
  EXPECT_EQ(refusal("scenes/fast_slide_subaerial.yaml", {"numerics.coupling=COUPLING_HYBRID"}).rfind("numerics.coupling:", 0), 0u);
  EXPECT_EQ(refusal("scenes/fast_slide_subaerial.yaml", with_seepage({})), "");
}

}  // namespace
}  // namespace landslide::testing
