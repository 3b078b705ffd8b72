#include "scenefile/scene_file.hpp"
#include "scenefile/translate.hpp"

#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace landslide::scenefile {
namespace {

namespace fs = std::filesystem;
using google::protobuf::util::MessageDifferencer;

std::vector<fs::path> bundled_scenes() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(LANDSLIDE_SOURCE_DIR) / "scenes")) {
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(SceneFile, AllEightBundledScenesExist) {
  std::vector<std::string> names;
  for (const auto& p : bundled_scenes()) names.push_back(p.stem().string());
  for (const char* expected : {"hydrostatic_tank", "dam_break_martin_moyce", "dam_break_buchner", "dam_break_lobovsky",
                               "solitary_wave", "column_collapse_bui2008", "slow_slide_submerged",
                               "fast_slide_subaerial"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
}

TEST(SceneFile, BundledScenesRoundTripThroughJsonAndBinary) {
  for (const auto& path : bundled_scenes()) {
    SCOPED_TRACE(path.string());
    const auto first = load_scene_file(path.string());
    ASSERT_TRUE(first.ok()) << format_issue(first.issues.front());
    // JSON is YAML too: the printed mapping must load back to the same message.
    const auto second = parse_scene_yaml(scenario_to_json(first.scenario));
    ASSERT_TRUE(second.ok()) << format_issue(second.issues.front());
    EXPECT_TRUE(MessageDifferencer::Equals(first.scenario, second.scenario));
    v1::Scenario third;
    ASSERT_TRUE(third.ParseFromString(first.scenario.SerializeAsString()));
    EXPECT_TRUE(MessageDifferencer::Equals(first.scenario, third));
  }
}

TEST(SceneFile, ReadsFieldsUnitsAndEnums) {
  const auto r = parse_scene_yaml(R"(
name: t
resolution: {dx: 0.005}
run: {endTime: 1.5}          # lowerCamelCase is the JSON name and accepted too
numerics: {kernel: wendland_c2, density_diffusion: DENSITY_DIFFUSION_NONE}
probes: [{name: p, kind: pressure, position: {x: 1, y: 2}}]
)");
  ASSERT_TRUE(r.ok()) << format_issue(r.issues.front());
  EXPECT_EQ(r.scenario.name(), "t");
  EXPECT_DOUBLE_EQ(r.scenario.resolution().dx(), 0.005);
  EXPECT_DOUBLE_EQ(r.scenario.run().end_time(), 1.5);
  EXPECT_EQ(r.scenario.numerics().kernel(), v1::KERNEL_WENDLAND_C2);
  EXPECT_EQ(r.scenario.numerics().density_diffusion(), v1::DENSITY_DIFFUSION_NONE);
  EXPECT_EQ(r.scenario.probes(0).kind(), v1::PROBE_KIND_PRESSURE);
  EXPECT_DOUBLE_EQ(r.scenario.probes(0).position().y(), 2.0);
}

TEST(SceneFile, NonFiniteNumbersReachValidation) {
  const auto r = parse_scene_yaml("resolution: {dx: .nan}\nrun: {end_time: -.inf}\n");
  ASSERT_TRUE(r.ok()) << format_issue(r.issues.front());
  EXPECT_TRUE(std::isnan(r.scenario.resolution().dx()));
  EXPECT_TRUE(std::isinf(r.scenario.run().end_time()));
}

struct BadCase {
  const char* yaml;
  const char* path;
  int line;
  const char* message_part;
};

class SceneFileErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(SceneFileErrors, NameFieldPathAndLine) {
  const BadCase& c = GetParam();
  const auto r = parse_scene_yaml(c.yaml);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.issues.front().field_path, c.path);
  EXPECT_EQ(r.issues.front().line, c.line);
  EXPECT_NE(r.issues.front().message.find(c.message_part), std::string::npos) << r.issues.front().message;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SceneFileErrors,
    ::testing::Values(
        BadCase{"name: a\nrun:\n  end_tim: 2\n", "run.end_tim", 3, "did you mean 'end_time'"},
        BadCase{"name: a\nbogus: 1\n", "bogus", 2, "unknown field 'bogus' in Scenario"},
        BadCase{"name: a\nresolution:\n  dx: [1, 2]\n", "resolution.dx", 3, "expected a number, got a list"},
        BadCase{"name: [a]\n", "name", 1, "expected a string"},
        BadCase{"dimension: 2.5\n", "dimension", 1, "expected an integer"},
        BadCase{"dimension: 99999999999\n", "dimension", 1, "out of range"},
        BadCase{"numerics:\n  artificial_stress: maybe\n", "numerics.artificial_stress", 2, "true or false"},
        BadCase{"numerics:\n  kernel: GAUSSIAN\n", "numerics.kernel", 2, "one of: KERNEL_CUBIC_SPLINE, KERNEL_WENDLAND_C2"},
        BadCase{"run:\n  end_time: 1\n  endTime: 2\n", "run.end_time", 3, "given twice"},
        BadCase{"resolution:\n  dx: 0.01\n  particles_across_slide: 10\n", "resolution.particles_across_slide", 3,
                "only one of the 'spacing' choices"},
        BadCase{"slides:\n  - name: a\n  - 3\n", "slides[1]", 3, "expected a mapping of Slide fields"},
        BadCase{"gauges: {name: g}\n", "gauges", 1, "expected a list"},
        BadCase{"- a\n- b\n", "", 1, "must be a mapping"},
        BadCase{"name: a\nrun:\n  end_time: 1\n   oops: 2\n", "", 4, "YAML syntax error"},
        BadCase{"name: a\nrun:\n  end_time: [1, 2\n", "", 4, "YAML syntax error"},
        BadCase{"a: b: c\n", "", 1, "YAML syntax error"},
        BadCase{"domain:\n  box: {min: {x: 0, y: 0}, max: {x: 1, y: 1}\nresolution: {dx: 1}\n", "", 3,
                "YAML syntax error"}),
    [](const ::testing::TestParamInfo<BadCase>& p) { return "case" + std::to_string(p.index); });

TEST(SceneFile, OverridesSetFieldsBeforeParsing) {
  const std::string text = "name: a\nresolution:\n  dx: 0.01\nslides:\n  - name: s\n    drucker_prager: {friction_deg: 30}\n";
  const auto r = parse_scene_yaml(text, {"resolution.dx=0.005", "run.end_time=1.5",
                                         "slides[0].drucker_prager.friction_deg=35", "slides[1].name=second",
                                         "numerics.kernel=WENDLAND_C2"});
  ASSERT_TRUE(r.ok()) << format_issue(r.issues.front());
  EXPECT_DOUBLE_EQ(r.scenario.resolution().dx(), 0.005);
  EXPECT_DOUBLE_EQ(r.scenario.run().end_time(), 1.5);
  EXPECT_DOUBLE_EQ(r.scenario.slides(0).drucker_prager().friction_deg(), 35.0);
  ASSERT_EQ(r.scenario.slides_size(), 2);
  EXPECT_EQ(r.scenario.slides(1).name(), "second");
  EXPECT_EQ(r.scenario.numerics().kernel(), v1::KERNEL_WENDLAND_C2);
}

// A bundled scene's numerics after the defaults are filled in.
scene::Numerics bundled_numerics(const std::string& file, const std::vector<std::string>& overrides) {
  const auto r = load_scene_file((fs::path(LANDSLIDE_SOURCE_DIR) / "scenes" / file).string(), overrides);
  EXPECT_TRUE(r.ok()) << file;
  return to_scene(r.scenario).numerics;
}

// XSPH is on by default only where water meets soil under the interface coupling.
TEST(SceneFile, XsphDefaultsToTheInterfaceWithSoilOnly) {
  auto epsilon = [](const std::string& file, const std::vector<std::string>& overrides) {
    return bundled_numerics(file, overrides).xsph_epsilon;
  };
  EXPECT_DOUBLE_EQ(epsilon("fast_slide_subaerial.yaml", {}), 0.5);
  EXPECT_DOUBLE_EQ(epsilon("fast_slide_subaerial.yaml", {"numerics.xsph_epsilon=0"}), 0.0);
  EXPECT_DOUBLE_EQ(epsilon("fast_slide_subaerial.yaml", {"numerics.coupling=COUPLING_SEEPAGE"}), 0.0);
  EXPECT_DOUBLE_EQ(epsilon("dam_break_buchner.yaml", {}), 0.0);
  EXPECT_DOUBLE_EQ(epsilon("dam_break_buchner.yaml", {"numerics.xsph_epsilon=0.3"}), 0.3);
  EXPECT_DOUBLE_EQ(epsilon("column_collapse_bui2008.yaml", {}), 0.0);
}

// So is the gated interface separation, and it stays off when a scene turns it off.
TEST(SceneFile, InterfaceSeparationDefaultsToTheInterfaceWithSoilOnly) {
  auto epsilon = [](const std::string& file, const std::vector<std::string>& overrides) {
    return bundled_numerics(file, overrides).interface_separation;
  };
  EXPECT_DOUBLE_EQ(epsilon("slow_slide_submerged.yaml", {}), 1.0);
  EXPECT_DOUBLE_EQ(epsilon("fast_slide_subaerial.yaml", {}), 1.0);
  EXPECT_DOUBLE_EQ(epsilon("fast_slide_subaerial.yaml", {"numerics.interface_separation=0"}), 0.0);
  EXPECT_DOUBLE_EQ(epsilon("fast_slide_subaerial.yaml", {"numerics.interface_separation=0.3"}), 0.3);
  EXPECT_DOUBLE_EQ(epsilon("fast_slide_subaerial.yaml", {"numerics.coupling=COUPLING_SEEPAGE"}), 0.0);
  EXPECT_DOUBLE_EQ(epsilon("dam_break_buchner.yaml", {}), 0.0);
  EXPECT_DOUBLE_EQ(epsilon("column_collapse_bui2008.yaml", {}), 0.0);
}

// The drainage of trapped water follows the separation: on wherever it is, off elsewhere, and
// a scene may turn it off.
TEST(SceneFile, InterfaceDrainageFollowsTheSeparation) {
  auto drainage = [](const std::string& file, const std::vector<std::string>& overrides) {
    return bundled_numerics(file, overrides).interface_drainage;
  };
  EXPECT_TRUE(drainage("slow_slide_submerged.yaml", {}));
  EXPECT_TRUE(drainage("fast_slide_subaerial.yaml", {}));
  EXPECT_FALSE(drainage("fast_slide_subaerial.yaml", {"numerics.interface_drainage=false"}));
  EXPECT_FALSE(drainage("fast_slide_subaerial.yaml", {"numerics.interface_separation=0"}));
  EXPECT_FALSE(drainage("fast_slide_subaerial.yaml", {"numerics.coupling=COUPLING_SEEPAGE"}));
  EXPECT_FALSE(drainage("dam_break_buchner.yaml", {}));
  EXPECT_FALSE(drainage("column_collapse_bui2008.yaml", {}));
}

// The soil density floor is on at 0.25 ρₛ₀ unless a scene sets it (0 turns it off).
TEST(SceneFile, SoilDensityFloorDefaultsToAQuarter) {
  auto floor = [](const std::vector<std::string>& overrides) {
    return bundled_numerics("slow_slide_submerged.yaml", overrides).soil_density_floor;
  };
  EXPECT_DOUBLE_EQ(floor({}), 0.25);
  EXPECT_DOUBLE_EQ(floor({"numerics.soil_density_floor=0"}), 0.0);
  EXPECT_DOUBLE_EQ(floor({"numerics.soil_density_floor=0.5"}), 0.5);
}

TEST(SceneFile, OverrideOfOneofMemberReplacesItsSibling) {
  const auto r = parse_scene_yaml("resolution: {dx: 0.01}\n", {"resolution.particles_across_slide=20"});
  ASSERT_TRUE(r.ok()) << format_issue(r.issues.front());
  EXPECT_EQ(r.scenario.resolution().spacing_case(), v1::Resolution::kParticlesAcrossSlide);
  EXPECT_EQ(r.scenario.resolution().particles_across_slide(), 20);
}

TEST(SceneFile, OverrideUsesTheFileSpellingOfAKey) {
  const auto r = parse_scene_yaml("run: {endTime: 1}\n", {"run.end_time=3"});
  ASSERT_TRUE(r.ok()) << format_issue(r.issues.front());
  EXPECT_DOUBLE_EQ(r.scenario.run().end_time(), 3.0);
}

TEST(SceneFile, BadOverridesNameTheirPath) {
  struct Case {
    const char* spec;
    const char* path;
  };
  for (const Case& c : {Case{"resolution.dxx=1", "resolution.dxx"}, Case{"slides[3].name=x", "slides[3]"},
                        Case{"run.end_time.x=1", "run.end_time"}, Case{"slides.name=x", "slides"},
                        Case{"no_equals_sign", "no_equals_sign"}, Case{"run[0].end_time=1", "run"}}) {
    SCOPED_TRACE(c.spec);
    const auto r = parse_scene_yaml("name: a\nslides: [{name: s}]\n", {c.spec});
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.issues.front().field_path, c.path);
  }
  const auto typed = parse_scene_yaml("name: a\n", {"resolution.dx=fine"});
  ASSERT_FALSE(typed.ok());
  EXPECT_EQ(typed.issues.front().field_path, "resolution.dx");
}

TEST(SceneFile, RefusesOversizedScenes) {
  const std::string huge(kMaxSceneBytes + 1, '#');
  const auto r = parse_scene_yaml(huge);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.issues.front().message.find("limit"), std::string::npos);
}

TEST(SceneFile, MissingFileIsAnIssueNotACrash) {
  const auto r = load_scene_file("/nonexistent/scene.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.issues.front().message.find("cannot open"), std::string::npos);
}

TEST(SceneFile, FormatIssue) {
  EXPECT_EQ(format_issue({"run.end_time", 4, "must be > 0"}, "a.yaml"), "a.yaml:4: run.end_time: must be > 0");
  EXPECT_EQ(format_issue({"", 0, "oops"}), "oops");
}

}  // namespace
}  // namespace landslide::scenefile
