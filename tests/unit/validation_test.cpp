#include "scene/validate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "scene/estimate.hpp"
#include "scenefile/scene_file.hpp"
#include "scenefile/translate.hpp"

namespace landslide {
namespace {

namespace fs = std::filesystem;

scene::Scene load(const fs::path& path, const std::vector<std::string>& overrides = {}) {
  const auto r = scenefile::load_scene_file(path.string(), overrides);
  EXPECT_TRUE(r.ok()) << path << ": " << (r.ok() ? "" : scenefile::format_issue(r.issues.front()));
  return scenefile::to_scene(r.scenario);
}

fs::path source(const std::string& rel) { return fs::path(LANDSLIDE_SOURCE_DIR) / rel; }

std::vector<std::string> error_paths(const scene::Report& r) {
  std::vector<std::string> out;
  for (const auto& i : r.issues) {
    if (i.severity == scene::Severity::Error) out.push_back(i.field_path);
  }
  return out;
}

TEST(Validation, EveryBundledSceneIsValidWithoutWarnings) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(source("scenes"))) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const auto report = scene::validate(load(e.path()));
    for (const auto& i : report.issues) ADD_FAILURE() << i.field_path << ": " << i.message;
    EXPECT_GT(report.estimate.total_particles, 0);
    EXPECT_GT(report.estimate.time_step, 0.0);
    EXPECT_GT(report.estimate.steps, 0);
    ++n;
  }
  EXPECT_GE(n, 7);
}

TEST(Validation, TheBaseOfTheInvalidScenesIsValid) {
  const auto report = scene::validate(load(source("tests/scenes/base_valid.yaml")));
  EXPECT_TRUE(report.valid());
  EXPECT_TRUE(report.issues.empty());
}

// Each file in tests/scenes/invalid breaks the base scene once; its header names the path
// that must be reported first ("# expect: PATH") and, for YAML errors, the line.
TEST(Validation, EveryInvalidSceneIsRejectedWithItsFieldPath) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(source("tests/scenes/invalid"))) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().filename().string());
    std::ifstream in(e.path());
    std::string line, expected_path;
    int expected_line = 0;
    while (std::getline(in, line) && line.rfind("#", 0) == 0) {
      if (line.rfind("# expect: ", 0) == 0) expected_path = line.substr(10);
      if (line.rfind("# expect-line: ", 0) == 0) expected_line = std::stoi(line.substr(15));
    }
    if (line.rfind("# expect:", 0) == 0) expected_path.clear();  // "# expect: " with nothing after it
    const auto loaded = scenefile::load_scene_file(e.path().string());
    std::string first_path;
    int first_line = 0;
    if (!loaded.ok()) {
      first_path = loaded.issues.front().field_path;
      first_line = loaded.issues.front().line;
    } else {
      const auto report = scene::validate(scenefile::to_scene(loaded.scenario));
      ASSERT_FALSE(report.valid());
      first_path = error_paths(report).front();
    }
    EXPECT_EQ(first_path, expected_path);
    if (expected_line) {
      EXPECT_EQ(first_line, expected_line);
    }
    ++n;
  }
  EXPECT_GE(n, 30);
}

TEST(Validation, ReportsEveryProblemAtOnce) {
  const auto s = load(source("tests/scenes/base_valid.yaml"),
                      {"resolution.dx=-1", "run.end_time=0", "slides[0].drucker_prager.poisson_ratio=0.7",
                       "gauges[0].x=-0.1"});
  const auto paths = error_paths(scene::validate(s));
  for (const char* p : {"resolution.dx", "run.end_time", "slides[0].drucker_prager.poisson_ratio", "gauges[0].x"}) {
    EXPECT_NE(std::find(paths.begin(), paths.end(), p), paths.end()) << p;
  }
}

// A valid scene whose only issue is a warning on `field`.
void expect_one_warning(const scene::Report& report, const std::string& field) {
  EXPECT_TRUE(report.valid());
  ASSERT_EQ(report.issues.size(), 1u);
  EXPECT_EQ(report.issues[0].severity, scene::Severity::Warning);
  EXPECT_EQ(report.issues[0].field_path, field);
}

TEST(Validation, DilatancyAboveFrictionIsAWarningOnly) {
  const auto s = load(source("tests/scenes/base_valid.yaml"), {"slides[0].drucker_prager.dilatancy_deg=40"});
  expect_one_warning(scene::validate(s), "slides[0].drucker_prager.dilatancy_deg");
}

TEST(Validation, ASmoothingRatioWhereStillWaterDriftsIsAWarning) {
  auto report = scene::validate(load(source("tests/scenes/base_valid.yaml"), {"numerics.smoothing_ratio=1.3"}));
  expect_one_warning(report, "numerics.smoothing_ratio");
  report = scene::validate(load(source("tests/scenes/base_valid.yaml"), {"numerics.smoothing_ratio=1.22"}));
  EXPECT_TRUE(report.issues.empty());
  // Wendland C2 has its own window, 1.98-2.01, and its own default, 2.
  report = scene::validate(load(source("tests/scenes/base_valid.yaml"),
                                {"numerics.kernel=KERNEL_WENDLAND_C2", "numerics.smoothing_ratio=2"}));
  EXPECT_TRUE(report.issues.empty());
  report = scene::validate(load(source("tests/scenes/base_valid.yaml"),
                                {"numerics.kernel=KERNEL_WENDLAND_C2", "numerics.smoothing_ratio=1.5"}));
  expect_one_warning(report, "numerics.smoothing_ratio");
  EXPECT_NE(report.issues.front().message.find("Wendland C2"), std::string::npos);
  const auto wendland = load(source("tests/scenes/base_valid.yaml"), {"numerics.kernel=KERNEL_WENDLAND_C2"});
  EXPECT_DOUBLE_EQ(wendland.numerics.smoothing_ratio, 2.0);
  EXPECT_TRUE(scene::validate(wendland).issues.empty());
}

TEST(Validation, InterfaceSeparationUnderSeepageIsAWarning) {
  // SEEPAGE has no interface pair force, so the unlike-pair repulsion would be ignored silently.
  const std::string scene = source("scenes/slow_slide_submerged.yaml");
  EXPECT_TRUE(scene::validate(load(scene, {"numerics.coupling=COUPLING_SEEPAGE"})).issues.empty());
  EXPECT_TRUE(scene::validate(load(scene, {"numerics.interface_separation=0.2"})).issues.empty());
  expect_one_warning(scene::validate(load(scene, {"numerics.coupling=COUPLING_SEEPAGE",
                                                  "numerics.interface_separation=0.2"})),
                     "numerics.interface_separation");
}

TEST(Validation, InterfaceDrainageWithoutTheSeparationIsAWarning) {
  // The drainage reads the separation's shares: without them it would be ignored silently.
  const std::string scene = source("scenes/slow_slide_submerged.yaml");
  EXPECT_TRUE(scene::validate(load(scene, {"numerics.interface_drainage=true"})).issues.empty());
  EXPECT_TRUE(scene::validate(load(scene, {})).issues.empty());
  EXPECT_TRUE(scene::validate(load(scene, {"numerics.interface_separation=0"})).issues.empty());
  expect_one_warning(scene::validate(load(scene, {"numerics.interface_separation=0", "numerics.interface_drainage=true"})),
                     "numerics.interface_drainage");
  expect_one_warning(scene::validate(load(scene, {"numerics.coupling=COUPLING_SEEPAGE", "numerics.interface_drainage=true"})),
                     "numerics.interface_drainage");
}

TEST(Validation, AGaugeOverDryGroundIsAWarningOutsideTheDomainAnError) {
  // Shore (run-up) and dry-floor gauges are legitimate: they read NaN until water arrives.
  auto report = scene::validate(load(source("tests/scenes/base_valid.yaml"), {"gauges[0].x=0.5"}));
  expect_one_warning(report, "gauges[0].x");
  report = scene::validate(load(source("tests/scenes/base_valid.yaml"), {"gauges[0].x=2.5"}));
  EXPECT_EQ(error_paths(report), std::vector<std::string>{"gauges[0].x"});
}

TEST(Validation, NaNVertexIsNamed) {
  const auto s = load(source("tests/scenes/base_valid.yaml"), {"slides[0].region.polygon.vertices[2].y=.nan"});
  const auto paths = error_paths(scene::validate(s));
  ASSERT_FALSE(paths.empty());
  EXPECT_EQ(paths.front(), "slides[0].region.polygon.vertices[2].y");
}

TEST(Validation, ParticleLimitIsConfigurable) {
  const auto s = load(source("scenes/dam_break_martin_moyce.yaml"));
  scene::Limits limits;
  limits.max_particles = 1000;
  const auto report = scene::validate(s, limits);
  ASSERT_FALSE(report.valid());
  EXPECT_EQ(error_paths(report).front(), "resolution.dx");
  EXPECT_TRUE(scene::validate(s).valid());
}

TEST(Validation, ThreeDimensionalScenesAreRefusedClearly) {
  auto s = load(source("scenes/hydrostatic_tank.yaml"));
  s.dimension = 3;
  const auto report = scene::validate(s);
  ASSERT_FALSE(report.valid());
  EXPECT_EQ(report.issues.front().field_path, "dimension");
}

TEST(Estimate, HydrostaticTankByHand) {
  const auto report = scene::validate(load(source("scenes/hydrostatic_tank.yaml")));
  const auto& e = report.estimate;
  EXPECT_EQ(e.water_particles, 100 * 50);  // 1 m x 0.5 m at dx = 0.01
  EXPECT_DOUBLE_EQ(e.smoothing_length, 1.21 * 0.01);
  // c0 = 10 U_max with U_max = 2 sqrt(g H) (dam-break front), H = 0.5 m.
  EXPECT_NEAR(e.sound_speed, 20.0 * std::sqrt(9.81 * 0.5), 1e-9);
  // Δt = CFL h / (c0 + U_max).
  EXPECT_NEAR(e.time_step, 0.2 * 0.0121 / (e.sound_speed * 1.1), 1e-12);
  EXPECT_EQ(e.time_step_limit, "water CFL");
  EXPECT_EQ(e.steps, static_cast<std::int64_t>(std::ceil(2.26 / e.time_step)));
  EXPECT_EQ(e.soil_sound_speed, 0.0);
}

TEST(Estimate, SoilPWaveSpeedOfTheBuiColumn) {
  // docs/physics.md §1.3: E = 5.84 MPa, ν = 0.3, ρ = 2040 kg/m^3 give c_P = 62.1 m/s.
  scene::DruckerPrager m;
  m.youngs_modulus = 5.84e6;
  m.poisson_ratio = 0.3;
  m.density = 2040;
  EXPECT_NEAR(scene::p_wave_speed(m), 62.1, 0.05);
  const auto report = scene::validate(load(source("scenes/column_collapse_bui2008.yaml")));
  EXPECT_EQ(report.estimate.time_step_limit, "soil CFL");
  EXPECT_EQ(report.estimate.soil_particles, 100 * 50);  // 0.2 m x 0.1 m at dx = 0.002
  EXPECT_EQ(report.estimate.water_particles, 0);
  EXPECT_EQ(report.estimate.sound_speed, 0.0);  // no water: no water limit in the plan
}

TEST(Estimate, StiffSoilShrinksTheTimeStep) {
  const auto soft = scene::validate(load(source("scenes/column_collapse_bui2008.yaml")));
  const auto stiff = scene::validate(
      load(source("scenes/column_collapse_bui2008.yaml"), {"slides[0].drucker_prager.youngs_modulus=100e6"}));
  EXPECT_LT(stiff.estimate.time_step, soft.estimate.time_step / 3.0);
  EXPECT_GT(stiff.estimate.steps, soft.estimate.steps * 3);
}

TEST(Estimate, ParticlesAcrossSlideSetsTheSpacing) {
  const auto s = load(source("scenes/column_collapse_bui2008.yaml"), {"resolution.particles_across_slide=25"});
  EXPECT_DOUBLE_EQ(scene::resolved_dx(s), 0.1 / 25);
  const auto report = scene::validate(s);
  EXPECT_TRUE(report.valid());
  EXPECT_DOUBLE_EQ(report.estimate.dx, 0.004);
}

TEST(Estimate, SolitaryWaveAddsItsHump) {
  const auto with = scene::validate(load(source("scenes/solitary_wave.yaml")));
  auto still = load(source("scenes/solitary_wave.yaml"));
  still.water.solitary_wave.reset();
  const auto without = scene::validate(still);
  // Hump volume ∫η dx = 2A/k (per unit width) over dx² per particle.
  const double k = std::sqrt(3 * 0.1 / (4 * 0.5 * 0.5 * 0.5));
  const double expected = 2 * 0.1 / k / (0.02 * 0.02);
  EXPECT_NEAR(static_cast<double>(with.estimate.water_particles - without.estimate.water_particles), expected,
              0.05 * expected);
}

TEST(ValidationProto, ReportTranslatesWithPathsAndEstimate) {
  const auto loaded = scenefile::load_scene_file(source("tests/scenes/invalid/end_time_zero.yaml").string());
  ASSERT_TRUE(loaded.ok());
  const auto report = scenefile::validate_scenario(loaded.scenario);
  EXPECT_FALSE(report.valid());
  ASSERT_GE(report.issues_size(), 1);
  EXPECT_EQ(report.issues(0).field_path(), "run.end_time");
  EXPECT_EQ(report.issues(0).severity(), v1::SEVERITY_ERROR);
  EXPECT_GT(report.estimate().total_particles(), 0);  // run errors do not hide the estimate
}

}  // namespace
}  // namespace landslide
