// Reading YAML (and JSON, a subset of it) field by field, with errors that name the field, its
// value and the rule: shared by the scenario and batch-spec readers.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <initializer_list>
#include <limits>
#include <set>
#include <string>

#include "sentinel/error.hpp"
#include "sentinel/geometry.hpp"

namespace sentinel::yaml_fields {

inline std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "null";
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

/// Rejects keys outside `allowed`: a typo must not be silently ignored.
inline void check_keys(const YAML::Node& map, const std::string& path,
                       std::initializer_list<const char*> allowed) {
  std::string list;
  for (const char* key : allowed) list += std::string(list.empty() ? "" : ", ") + key;
  std::set<std::string> seen;
  for (const auto& entry : map) {
    if (!entry.first.IsScalar())
      throw InputError(path.empty() ? "scenario (top level)" : path, describe(entry.first),
                       "keys must be plain names; allowed here: " + list);
    const std::string key = entry.first.Scalar();
    if (!seen.insert(key).second)
      throw InputError(path.empty() ? key : path + "." + key, describe(entry.second),
                       "is given twice");
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (!known)
      throw InputError(path.empty() ? key : path + "." + key, describe(entry.second),
                       "unknown key; allowed here: " + list);
  }
}

inline YAML::Node require_map(const YAML::Node& parent, const std::string& key,
                              const std::string& path) {
  const YAML::Node node = parent[key];
  if (!node.IsDefined()) throw InputError(path, "missing", "is required");
  if (!node.IsMap()) throw InputError(path, describe(node), "must be a mapping");
  return node;
}

inline double read_number(const YAML::Node& node, const std::string& path) {
  if (!node.IsDefined()) throw InputError(path, "missing", "is required");
  if (!node.IsScalar()) throw InputError(path, describe(node), "must be a number");
  const std::string text = node.Scalar();
  if (node.Tag() == "!")  // a quoted scalar is a string, even when it looks like a number
    throw InputError(path, "\"" + text + "\"", "must be a number, not a quoted string");
  // YAML's special values (.nan, .inf in any case, and plain nan/inf) are read so that they
  // reach the finiteness rule and get its message.
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == ".nan" || lower == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (lower == ".inf" || lower == "+.inf" || lower == "inf" || lower == "+inf")
    return std::numeric_limits<double>::infinity();
  if (lower == "-.inf" || lower == "-inf") return -std::numeric_limits<double>::infinity();
  // Decimal notation only (std::stod would also take hexadecimal).
  const bool decimal =
      !text.empty() && text.find_first_not_of("0123456789+-.eE") == std::string::npos;
  std::size_t used = 0;
  double value = 0.0;
  if (decimal) {
    try {
      value = std::stod(text, &used);
    } catch (const std::out_of_range&) {  // e.g. 1e999: reaches the finiteness rule
      return text.front() == '-' ? -std::numeric_limits<double>::infinity()
                                 : std::numeric_limits<double>::infinity();
    } catch (const std::exception&) {
      used = 0;
    }
  }
  if (used == 0 || used != text.size()) throw InputError(path, text, "must be a number");
  return value;
}

inline double read_number_or(const YAML::Node& parent, const std::string& key,
                             const std::string& path, double fallback) {
  const YAML::Node node = parent[key];
  return node.IsDefined() ? read_number(node, path) : fallback;
}

inline Vec2 read_point(const YAML::Node& node, const std::string& path) {
  if (!node.IsDefined()) throw InputError(path, "missing", "is required");
  if (!node.IsSequence() || node.size() != 2)
    throw InputError(path, describe(node), "must be a point [x, y]");
  return {read_number(node[0], path + "[0]"), read_number(node[1], path + "[1]")};
}

inline YAML::Node parse_yaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw InputError::plain(source, "is not valid YAML or JSON (line " +
                                        std::to_string(error.mark.line + 1) + ", column " +
                                        std::to_string(error.mark.column + 1) + "): " + error.msg);
  }
}

}  // namespace sentinel::yaml_fields
