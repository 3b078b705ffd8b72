// landslide validate SCENE.yaml [--set FIELD=VALUE]...
// Reads the scene locally (YAML problems are reported with their line), then asks the server
// to validate it against its own limits. Exit 0 valid, 2 invalid, 4 server unreachable.
#include <iostream>

#include "commands.hpp"
#include "scenefile/report_text.hpp"
#include "scenefile/scene_file.hpp"

namespace landslide::cli {

Runner add_validate_command(CLI::App& app, const GlobalOptions& global) {
  auto* cmd = app.add_subcommand("validate", "check a scene on the server and print its cost estimate");
  auto path = std::make_shared<std::string>();
  auto overrides = std::make_shared<std::vector<std::string>>();
  cmd->add_option("scene", *path, "scene file (YAML)")->required();
  cmd->add_option("--set", *overrides, "override a field, e.g. resolution.dx=0.005")->type_name("FIELD=VALUE");
  return [cmd, path, overrides, &global]() -> int {
    if (!*cmd) return -1;
    const auto loaded = scenefile::load_scene_file(*path, *overrides);
    v1::ValidationReport report;
    if (!loaded.ok()) {
      report = scenefile::report_from_parse_issues(loaded.issues);
    } else {
      Connection conn(global);
      v1::ValidateScenarioRequest request;
      *request.mutable_scenario() = loaded.scenario;
      auto ctx = conn.context();
      const auto status = conn.stub().ValidateScenario(ctx.get(), request, &report);
      if (!status.ok()) return report_rpc_error("validate", status);
    }
    if (global.json) {
      std::cout << scenefile::report_to_json(report) << "\n";
    } else {
      std::cout << scenefile::format_report(report, *path, loaded.scenario.name());
    }
    return report.valid() ? kOk : kInvalid;
  };
}

}  // namespace landslide::cli
