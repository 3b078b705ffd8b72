#pragma once
// Loading scene files: YAML text (plus --set overrides) -> landslide.v1.Scenario.
#include <string>
#include <vector>

#include "landslide/v1/scenario.pb.h"
#include "scenefile/yaml_json.hpp"

namespace landslide::scenefile {

// Scene files larger than this are refused before parsing.
inline constexpr std::size_t kMaxSceneBytes = 4 * 1024 * 1024;

struct LoadResult {
  v1::Scenario scenario;
  std::vector<ParseIssue> issues;
  bool ok() const { return issues.empty(); }
};

LoadResult parse_scene_yaml(const std::string& text, const std::vector<std::string>& overrides = {});
LoadResult load_scene_file(const std::string& path, const std::vector<std::string>& overrides = {});

// "path:line: field: message" (parts omitted when empty), for terminals and logs.
std::string format_issue(const ParseIssue& issue, const std::string& file = "");

// Any message as protobuf JSON with proto field names (the form scene files and --json use).
// `defaults` prints fields at their default value too (for reports read by scripts).
std::string message_to_json(const google::protobuf::Message& message, bool pretty, bool defaults);

// The protobuf JSON mapping of a scenario (valid YAML as well).
inline std::string scenario_to_json(const v1::Scenario& scenario, bool pretty = true) {
  return message_to_json(scenario, pretty, false);
}

}  // namespace landslide::scenefile
