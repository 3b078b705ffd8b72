// landslide-solve: the stand-alone solver front end.
//
//   landslide-solve --validate SCENE.yaml [--json] [--set FIELD=VALUE]... [--max-particles N]
//
// Exit status: 0 valid, 2 invalid (or unreadable), 64 usage error.
#include <CLI/CLI.hpp>
#include <google/protobuf/util/json_util.h>

#include <cstdio>
#include <iostream>

#include "scenefile/scene_file.hpp"
#include "scenefile/translate.hpp"

namespace {

using landslide::v1::ValidationReport;

std::string human_bytes(std::int64_t b) {
  char buf[32];
  if (b >= (1LL << 30)) std::snprintf(buf, sizeof buf, "%.2f GiB", b / double(1LL << 30));
  else if (b >= (1LL << 20)) std::snprintf(buf, sizeof buf, "%.1f MiB", b / double(1LL << 20));
  else std::snprintf(buf, sizeof buf, "%.1f KiB", b / 1024.0);
  return buf;
}

void print_text(const std::string& file, const landslide::v1::Scenario* scenario, const ValidationReport& r) {
  std::printf("scene:    %s%s%s\n", file.c_str(), scenario && !scenario->name().empty() ? "  — " : "",
              scenario ? scenario->name().c_str() : "");
  std::printf("valid:    %s\n", r.valid() ? "yes" : "no");
  for (const auto& i : r.issues()) {
    std::string where = i.line() > 0 ? file + ":" + std::to_string(i.line()) + ": " : "";
    std::printf("%s: %s%s%s%s\n", i.severity() == landslide::v1::SEVERITY_WARNING ? "warning" : "error",
                where.c_str(), i.field_path().c_str(), i.field_path().empty() ? "" : ": ", i.message().c_str());
  }
  if (!r.has_estimate() || r.estimate().total_particles() == 0) return;
  const auto& e = r.estimate();
  std::printf("particles: %lld  (water %lld, soil %lld, rigid %lld, wall %lld)\n",
              static_cast<long long>(e.total_particles()), static_cast<long long>(e.water_particles()),
              static_cast<long long>(e.soil_particles()), static_cast<long long>(e.rigid_particles()),
              static_cast<long long>(e.wall_particles()));
  std::printf("spacing:  dx = %g m, h = %g m\n", e.dx(), e.smoothing_length());
  if (e.sound_speed() > 0) std::printf("water:    c0 = %.3g m/s\n", e.sound_speed());
  if (e.soil_sound_speed() > 0) std::printf("soil:     c_P = %.3g m/s\n", e.soil_sound_speed());
  if (e.time_step() > 0) {
    std::printf("time:     dt = %.3g s (%s), %lld steps\n", e.time_step(), e.time_step_limit().c_str(),
                static_cast<long long>(e.steps()));
  }
  std::printf("memory:   %s\n", human_bytes(e.memory_bytes()).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"landslide-solve: validate (and, with the water solver, run) a landslide scene"};
  std::string scene_path;
  bool validate = false, json = false;
  std::vector<std::string> overrides;
  landslide::scene::Limits limits;
  app.add_option("scene", scene_path, "scene file (YAML)")->required();
  app.add_flag("--validate", validate, "check the scene and print the report with the cost estimate");
  app.add_flag("--json", json, "print the report as JSON (landslide.v1.ValidationReport)");
  app.add_option("--set", overrides, "override a field before validation, e.g. resolution.dx=0.005")
      ->type_name("FIELD=VALUE");
  app.add_option("--max-particles", limits.max_particles, "particle limit")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 64;
  }
  if (!validate) {
    std::cerr << "landslide-solve: this build checks scenes only; pass --validate\n";
    return 64;
  }

  const auto loaded = landslide::scenefile::load_scene_file(scene_path, overrides);
  ValidationReport report;
  if (!loaded.ok()) {
    report.set_valid(false);
    for (const auto& i : loaded.issues) {
      auto* issue = report.add_issues();
      issue->set_severity(landslide::v1::SEVERITY_ERROR);
      issue->set_field_path(i.field_path);
      issue->set_message(i.message);
      issue->set_line(i.line);
    }
  } else {
    report = landslide::scenefile::validate_scenario(loaded.scenario, limits);
  }

  if (json) {
    google::protobuf::util::JsonPrintOptions options;
    options.preserve_proto_field_names = true;
    options.always_print_primitive_fields = true;
    std::string out;
    (void)google::protobuf::util::MessageToJsonString(report, &out, options);
    std::cout << out << "\n";
  } else {
    print_text(scene_path, loaded.ok() ? &loaded.scenario : nullptr, report);
  }
  return report.valid() ? 0 : 2;
}
