#pragma once
// YAML scene text -> protobuf JSON mapping, checked against the message descriptor on the
// way so that every structural problem (unknown field, wrong type, bad enum name, two
// members of one oneof) is reported with its field path and the YAML line it sits on.
// The JSON that comes out uses proto field names and canonical enum names; it is then
// handed to protobuf's own JSON parser, so the schema has exactly one definition.
#include <google/protobuf/descriptor.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace landslide::scenefile {

struct ParseIssue {
  std::string field_path;  // protobuf JSON path; "" for the document itself
  int line = 0;            // 1-based YAML line, 0 when not from the file
  std::string message;
};

// Converts `node` (a mapping describing a message of type `type`) to JSON text. Problems are
// appended to `issues`; the returned JSON is meaningful only when none were added.
std::string yaml_to_json(const YAML::Node& node, const google::protobuf::Descriptor* type,
                         std::vector<ParseIssue>& issues);

// Applies one `FIELD=VALUE` override (FIELD a protobuf JSON path such as
// `resolution.dx` or `slides[0].drucker_prager.friction_deg`; VALUE parsed as YAML) to the
// document `root` of type `type`. Setting one member of a oneof clears its siblings.
// Returns false and appends an issue when the path does not name a field.
bool apply_override(YAML::Node root, const google::protobuf::Descriptor* type, const std::string& spec,
                    std::vector<ParseIssue>& issues);

}  // namespace landslide::scenefile
