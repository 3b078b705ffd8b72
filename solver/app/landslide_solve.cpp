// landslide-solve: the stand-alone solver front end.
//
//   landslide-solve --validate SCENE.yaml [--json] [--set FIELD=VALUE]... [--max-particles N]
//
// Exit status: 0 valid, 2 invalid (or unreadable), 64 usage error.
#include <CLI/CLI.hpp>

#include <iostream>

#include "scenefile/report_text.hpp"
#include "scenefile/scene_file.hpp"
#include "scenefile/translate.hpp"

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
  const auto report = loaded.ok() ? landslide::scenefile::validate_scenario(loaded.scenario, limits)
                                  : landslide::scenefile::report_from_parse_issues(loaded.issues);
  if (json) {
    std::cout << landslide::scenefile::report_to_json(report) << "\n";
  } else {
    std::cout << landslide::scenefile::format_report(report, scene_path, loaded.scenario.name());
  }
  return report.valid() ? 0 : 2;
}
