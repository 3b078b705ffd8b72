#pragma once
// The human-readable form of a ValidationReport, shared by landslide-solve and the
// landslide CLI so that both print the same thing for the same scene.
#include <string>

#include "landslide/v1/validation.pb.h"
#include "scenefile/scene_file.hpp"

namespace landslide::scenefile {

// `file` prefixes YAML line numbers ("scene.yaml:12: ..."); `name` is the scenario name.
std::string format_report(const v1::ValidationReport& report, const std::string& file, const std::string& name);

// Parse problems as a report, so that callers print one kind of answer.
v1::ValidationReport report_from_parse_issues(const std::vector<ParseIssue>& issues);

// The report as protobuf JSON (proto field names, defaults printed).
std::string report_to_json(const v1::ValidationReport& report);

}  // namespace landslide::scenefile
