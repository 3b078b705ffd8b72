#include "scenefile/yaml_json.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>

namespace landslide::scenefile {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::EnumDescriptor;
using google::protobuf::FieldDescriptor;

int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

const FieldDescriptor* find_field(const Descriptor* type, const std::string& key) {
  if (const FieldDescriptor* f = type->FindFieldByName(key)) return f;
  if (const FieldDescriptor* f = type->FindFieldByCamelcaseName(key)) return f;
  return nullptr;
}

std::string unknown_field_message(const Descriptor* type, const std::string& key) {
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (int i = 0; i < type->field_count(); ++i) {
    const std::string& name = type->field(i)->name();
    const std::size_t d = edit_distance(lower(key), name);
    if (d < best_d) {
      best_d = d;
      best = name;
    }
  }
  std::string msg = "unknown field '" + key + "' in " + type->name();
  if (!best.empty() && best_d <= std::max<std::size_t>(2, key.size() / 3)) msg += "; did you mean '" + best + "'?";
  return msg;
}

void append_json_string(std::string& out, const std::string& s) {
  out += '"';
  for (unsigned char ch : s) {
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (ch < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", ch);
          out += buf;
        } else {
          out += static_cast<char>(ch);
        }
    }
  }
  out += '"';
}

const char* kind_name(const YAML::Node& n) {
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return "a list";
  if (n.IsNull()) return "nothing (null)";
  return "a scalar";
}

class Converter {
 public:
  explicit Converter(std::vector<ParseIssue>& issues) : issues_(issues) {}

  void message(const YAML::Node& node, const Descriptor* type, const std::string& path, std::string& out) {
    if (node.IsNull()) {
      out += "{}";
      return;
    }
    if (!node.IsMap()) {
      fail(path, node, std::string("expected a mapping of ") + type->name() + " fields, got " + kind_name(node));
      out += "{}";
      return;
    }
    out += '{';
    bool first = true;
    std::map<const FieldDescriptor*, std::string> seen;
    std::map<const google::protobuf::OneofDescriptor*, std::string> oneofs;
    for (auto it = node.begin(); it != node.end(); ++it) {
      // Copies: the iterator hands out a temporary pair, references into it would dangle.
      const YAML::Node key_node = it->first;
      const YAML::Node value_node = it->second;
      const std::string key = key_node.IsScalar() ? key_node.Scalar() : std::string();
      const std::string fpath = path.empty() ? key : path + "." + key;
      if (!key_node.IsScalar()) {
        fail(path, key_node, "mapping keys must be field names");
        continue;
      }
      const FieldDescriptor* f = find_field(type, key);
      if (!f) {
        fail(fpath, key_node, unknown_field_message(type, key));
        continue;
      }
      const std::string canonical = path.empty() ? f->name() : path + "." + f->name();
      if (!seen.emplace(f, key).second) {
        fail(canonical, key_node, "field given twice ('" + seen[f] + "' and '" + key + "')");
        continue;
      }
      if (const auto* o = f->real_containing_oneof()) {
        auto [pos, fresh] = oneofs.emplace(o, f->name());
        if (!fresh) {
          fail(canonical, key_node, "only one of the '" + o->name() + "' choices may be set ('" + pos->second +
                                        "' is set already)");
          continue;
        }
      }
      if (!first) out += ',';
      first = false;
      append_json_string(out, f->name());
      out += ':';
      field(value_node, f, canonical, out);
    }
    out += '}';
  }

 private:
  void fail(const std::string& path, const YAML::Node& node, const std::string& message) {
    issues_.push_back({path, line_of(node), message});
  }

  void field(const YAML::Node& node, const FieldDescriptor* f, const std::string& path, std::string& out) {
    if (f->is_map()) {
      const FieldDescriptor* value_f = f->message_type()->map_value();
      if (!node.IsMap() && !node.IsNull()) {
        fail(path, node, std::string("expected a mapping, got ") + kind_name(node));
        out += "{}";
        return;
      }
      out += '{';
      bool first = true;
      for (auto it = node.begin(); node.IsMap() && it != node.end(); ++it) {
        if (!it->first.IsScalar()) {
          fail(path, it->first, "map keys must be scalars");
          continue;
        }
        if (!first) out += ',';
        first = false;
        append_json_string(out, it->first.Scalar());
        out += ':';
        value(it->second, value_f, path + "." + it->first.Scalar(), out);
      }
      out += '}';
    } else if (f->is_repeated()) {
      if (!node.IsSequence() && !node.IsNull()) {
        fail(path, node, std::string("expected a list, got ") + kind_name(node));
        out += "[]";
        return;
      }
      out += '[';
      for (std::size_t i = 0; node.IsSequence() && i < node.size(); ++i) {
        if (i) out += ',';
        value(node[i], f, path + "[" + std::to_string(i) + "]", out);
      }
      out += ']';
    } else {
      value(node, f, path, out);
    }
  }

  bool scalar(const YAML::Node& node, const std::string& path, const char* expected) {
    if (node.IsScalar()) return true;
    fail(path, node, std::string("expected ") + expected + ", got " + kind_name(node));
    return false;
  }

  void value(const YAML::Node& node, const FieldDescriptor* f, const std::string& path, std::string& out) {
    using FD = FieldDescriptor;
    switch (f->cpp_type()) {
      case FD::CPPTYPE_MESSAGE:
        message(node, f->message_type(), path, out);
        return;
      case FD::CPPTYPE_ENUM:
        enum_value(node, f->enum_type(), path, out);
        return;
      case FD::CPPTYPE_BOOL: {
        if (!scalar(node, path, "true or false")) break;
        const std::string v = lower(node.Scalar());
        if (v == "true" || v == "false") {
          out += v;
          return;
        }
        fail(path, node, "expected true or false, got '" + node.Scalar() + "'");
        break;
      }
      case FD::CPPTYPE_STRING:
        if (!scalar(node, path, "a string")) break;
        append_json_string(out, node.Scalar());
        return;
      case FD::CPPTYPE_INT32:
      case FD::CPPTYPE_INT64:
      case FD::CPPTYPE_UINT32:
      case FD::CPPTYPE_UINT64: {
        if (!scalar(node, path, "an integer")) break;
        const std::string& s = node.Scalar();
        errno = 0;
        char* end = nullptr;
        const long long v = std::strtoll(s.c_str(), &end, 10);
        const bool is32 = f->cpp_type() == FD::CPPTYPE_INT32 || f->cpp_type() == FD::CPPTYPE_UINT32;
        const bool is_unsigned = f->cpp_type() == FD::CPPTYPE_UINT32 || f->cpp_type() == FD::CPPTYPE_UINT64;
        if (s.empty() || *end != '\0' || errno == ERANGE) {
          fail(path, node, "expected an integer, got '" + s + "'");
          break;
        }
        if ((is32 && (v > std::numeric_limits<std::int32_t>::max() || v < std::numeric_limits<std::int32_t>::min())) ||
            (is_unsigned && v < 0)) {
          fail(path, node, "integer " + s + " is out of range for this field");
          break;
        }
        out += std::to_string(v);
        return;
      }
      case FD::CPPTYPE_DOUBLE:
      case FD::CPPTYPE_FLOAT: {
        if (!scalar(node, path, "a number")) break;
        number(node, path, out);
        return;
      }
    }
    out += "null";
  }

  void number(const YAML::Node& node, const std::string& path, std::string& out) {
    const std::string s = node.Scalar();
    const std::string l = lower(s);
    // YAML's and JSON's spellings of the non-finite values; validation then names the field.
    if (l == ".nan" || l == "nan") {
      out += "\"NaN\"";
      return;
    }
    if (l == ".inf" || l == "+.inf" || l == "inf" || l == "infinity") {
      out += "\"Infinity\"";
      return;
    }
    if (l == "-.inf" || l == "-inf" || l == "-infinity") {
      out += "\"-Infinity\"";
      return;
    }
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || (errno == ERANGE && std::isinf(v))) {
      fail(path, node, "expected a number, got '" + s + "'");
      out += "null";
      return;
    }
    if (std::isinf(v) || std::isnan(v)) {
      out += v > 0 ? "\"Infinity\"" : (v < 0 ? "\"-Infinity\"" : "\"NaN\"");
      return;
    }
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    out += buf;
  }

  void enum_value(const YAML::Node& node, const EnumDescriptor* e, const std::string& path, std::string& out) {
    if (!scalar(node, path, "an enum name")) {
      out += "null";
      return;
    }
    const std::string given = node.Scalar();
    // The canonical form is the full name (KERNEL_WENDLAND_C2), which the bundled scenes use
    // so that any protobuf JSON parser reads them. As a convenience for hand-written scenes
    // the part after the enum's prefix is accepted too, in any case (WENDLAND_C2,
    // wendland_c2); the prefix is what every value shares with *_UNSPECIFIED.
    std::string prefix;
    if (const auto* unspecified = e->FindValueByNumber(0)) {
      const std::string& n = unspecified->name();
      const auto pos = n.rfind("UNSPECIFIED");
      if (pos != std::string::npos) prefix = n.substr(0, pos);
    }
    std::string upper = given;
    std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return std::toupper(c); });
    const google::protobuf::EnumValueDescriptor* v = e->FindValueByName(upper);
    if (!v) v = e->FindValueByName(prefix + upper);
    if (v) {
      append_json_string(out, v->name());
      return;
    }
    // List the canonical (full) names: they are what every protobuf JSON parser accepts.
    std::string allowed;
    for (int i = 1; i < e->value_count(); ++i) allowed += (i > 1 ? ", " : "") + e->value(i)->name();
    fail(path, node, "unknown value '" + given + "' for " + e->name() + "; one of: " + allowed);
    out += "null";
  }

  std::vector<ParseIssue>& issues_;
};

struct Segment {
  std::string name;
  long index = -1;  // -1: no index
};

bool parse_path(const std::string& path, std::vector<Segment>& out) {
  std::size_t i = 0;
  while (i < path.size()) {
    Segment seg;
    while (i < path.size() && path[i] != '.' && path[i] != '[') seg.name += path[i++];
    if (seg.name.empty()) return false;
    if (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos || close == i + 1) return false;
      const std::string digits = path.substr(i + 1, close - i - 1);
      if (!std::all_of(digits.begin(), digits.end(), ::isdigit) || digits.size() > 6) return false;
      seg.index = std::stol(digits);
      i = close + 1;
    }
    out.push_back(seg);
    if (i < path.size()) {
      if (path[i] != '.') return false;
      ++i;
      if (i == path.size()) return false;
    }
  }
  return !out.empty();
}

// The key under which `f` already appears in `map` (either spelling), or its proto name.
std::string key_for(const YAML::Node& map, const Descriptor* type, const FieldDescriptor* f) {
  if (map.IsMap()) {
    for (auto it = map.begin(); it != map.end(); ++it) {
      if (it->first.IsScalar() && find_field(type, it->first.Scalar()) == f) return it->first.Scalar();
    }
  }
  return f->name();
}

void clear_oneof_siblings(YAML::Node map, const Descriptor* type, const FieldDescriptor* f) {
  const auto* o = f->real_containing_oneof();
  if (!o || !map.IsMap()) return;
  std::vector<std::string> drop;
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar()) continue;
    const FieldDescriptor* other = find_field(type, it->first.Scalar());
    if (other && other != f && other->real_containing_oneof() == o) drop.push_back(it->first.Scalar());
  }
  for (const std::string& k : drop) map.remove(k);
}

}  // namespace

std::string yaml_to_json(const YAML::Node& node, const Descriptor* type, std::vector<ParseIssue>& issues) {
  std::string out;
  Converter(issues).message(node, type, "", out);
  return out;
}

bool apply_override(YAML::Node root, const Descriptor* type, const std::string& spec, std::vector<ParseIssue>& issues) {
  const std::size_t eq = spec.find('=');
  const std::string field_path = spec.substr(0, eq);
  std::vector<Segment> segments;
  if (eq == std::string::npos || !parse_path(field_path, segments)) {
    issues.push_back({field_path, 0, "--set expects FIELD=VALUE with FIELD a path like resolution.dx or slides[0].name"});
    return false;
  }
  YAML::Node value;
  try {
    value = YAML::Load(spec.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    issues.push_back({field_path, 0, "--set value is not valid YAML: " + e.msg});
    return false;
  }

  // Navigation uses reset(): yaml-cpp's operator= on a bound Node overwrites the node it
  // refers to, which would clobber the document.
  YAML::Node cur = root;
  const Descriptor* cur_type = type;
  std::string done;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const Segment& seg = segments[s];
    const FieldDescriptor* f = find_field(cur_type, seg.name);
    const std::string here = done.empty() ? seg.name : done + "." + seg.name;
    if (!f) {
      issues.push_back({here, 0, "--set: " + unknown_field_message(cur_type, seg.name)});
      return false;
    }
    if (seg.index >= 0 && (!f->is_repeated() || f->is_map())) {
      issues.push_back({here, 0, "--set: field '" + f->name() + "' is not a list and takes no [index]"});
      return false;
    }
    const bool last = s + 1 == segments.size();
    if (!last && f->cpp_type() != FieldDescriptor::CPPTYPE_MESSAGE) {
      issues.push_back({here, 0, "--set: field '" + f->name() + "' is a scalar and has no sub-fields"});
      return false;
    }
    if (!last && f->is_repeated() && seg.index < 0) {
      issues.push_back({here, 0, "--set: field '" + f->name() + "' is a list; give an index, e.g. " + f->name() + "[0]"});
      return false;
    }
    if (!cur.IsMap() && !cur.IsNull()) {
      issues.push_back({done, 0, "--set: this part of the scene is not a mapping"});
      return false;
    }
    clear_oneof_siblings(cur, cur_type, f);
    const std::string key = key_for(cur, cur_type, f);
    YAML::Node child = cur[key];
    if (seg.index >= 0) {
      if (!child.IsSequence() || static_cast<std::size_t>(seg.index) > child.size()) {
        const std::size_t size = child.IsSequence() ? child.size() : 0;
        issues.push_back({here + "[" + std::to_string(seg.index) + "]", 0,
                          "--set: index out of range (the list has " + std::to_string(size) + " entries)"});
        return false;
      }
      if (static_cast<std::size_t>(seg.index) == child.size()) child.push_back(YAML::Node(YAML::NodeType::Map));
      if (last) {
        child[seg.index] = value;
        return true;
      }
      cur.reset(child[seg.index]);
    } else {
      if (last) {
        cur[key] = value;
        return true;
      }
      if (!child.IsDefined() || child.IsNull()) {
        cur[key] = YAML::Node(YAML::NodeType::Map);
        child.reset(cur[key]);
      }
      cur.reset(child);
    }
    cur_type = f->message_type();
    done = here + (seg.index >= 0 ? "[" + std::to_string(seg.index) + "]" : "");
  }
  return true;
}

}  // namespace landslide::scenefile
