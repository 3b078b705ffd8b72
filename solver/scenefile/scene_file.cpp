#include "scenefile/scene_file.hpp"

#include <google/protobuf/util/json_util.h>

#include <fstream>
#include <sstream>

namespace landslide::scenefile {

LoadResult parse_scene_yaml(const std::string& text, const std::vector<std::string>& overrides) {
  LoadResult r;
  if (text.size() > kMaxSceneBytes) {
    r.issues.push_back({"", 0, "scene is " + std::to_string(text.size()) + " bytes; the limit is " +
                                   std::to_string(kMaxSceneBytes)});
    return r;
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    r.issues.push_back({"", e.mark.line >= 0 ? e.mark.line + 1 : 0, "YAML syntax error: " + e.msg});
    return r;
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) {
    r.issues.push_back({"", root.Mark().line + 1, "a scene file must be a mapping of Scenario fields"});
    return r;
  }
  const auto* type = v1::Scenario::descriptor();
  for (const std::string& spec : overrides) apply_override(root, type, spec, r.issues);
  if (!r.issues.empty()) return r;

  const std::string json = yaml_to_json(root, type, r.issues);
  if (!r.issues.empty()) return r;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;
  const auto status = google::protobuf::util::JsonStringToMessage(json, &r.scenario, options);
  if (!status.ok()) r.issues.push_back({"", 0, "scene does not match the schema: " + std::string(status.message())});
  return r;
}

LoadResult load_scene_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    LoadResult r;
    r.issues.push_back({"", 0, "cannot open scene file '" + path + "'"});
    return r;
  }
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg()));
  in.seekg(0);
  if (size > kMaxSceneBytes) {
    LoadResult r;
    r.issues.push_back({"", 0, "scene file is " + std::to_string(size) + " bytes; the limit is " +
                                   std::to_string(kMaxSceneBytes)});
    return r;
  }
  std::ostringstream buf;
  buf << in.rdbuf();
  return parse_scene_yaml(buf.str(), overrides);
}

std::string format_issue(const ParseIssue& issue, const std::string& file) {
  std::string out;
  if (!file.empty()) out += file + ":";
  if (issue.line > 0) out += std::to_string(issue.line) + ":";
  if (!out.empty()) out += " ";
  if (!issue.field_path.empty()) out += issue.field_path + ": ";
  return out + issue.message;
}

std::string message_to_json(const google::protobuf::Message& message, bool pretty, bool defaults) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  options.add_whitespace = pretty;
  options.always_print_primitive_fields = defaults;
  std::string out;
  (void)google::protobuf::util::MessageToJsonString(message, &out, options);
  return out;
}

}  // namespace landslide::scenefile
