// Reading scenarios (YAML or JSON, one schema) and writing results as JSON.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sentinel/scenario.hpp"

namespace sentinel {

/// The largest scenario file Sentinel reads (16 MiB: a scenario of 64 evaders with comments and
/// its closed-loop settings is a few kilobytes), and the largest result or waypoint file
/// (512 MiB: a plan JSON with a tree of about two million nodes). Larger inputs are refused
/// before they are read (docs/hardening.md).
inline constexpr std::size_t kMaxScenarioBytes = std::size_t{16} << 20;
inline constexpr std::size_t kMaxResultBytes = std::size_t{512} << 20;

/// The whole text of the file `path` ("-": standard input) that `field` names, of at most
/// `max_bytes`; InputError with the reason (no such file, permission denied, a directory, too
/// large) when it cannot be read.
std::string read_text_file(const std::string& path, const std::string& field,
                           std::size_t max_bytes);

/// ".json" of "A.JSON": a file name's extension in lower case, by which readers and writers pick
/// a format ("" when it has none).
std::string lowercase_extension(const std::string& path);

/// Refuses, as InputError(field, path, ...), a path no file can be written to: a directory,
/// or one whose directory does not exist. Every writer checks its target with it first (the
/// CLI's outputs, the Python module's save, html and figure).
void check_writable_path(const std::string& field, const std::string& path);

/// Parses a scenario from YAML or JSON text (JSON is YAML, so one parser serves both) and
/// validates it. `source` names the input in messages; a source named *.json is read as strict
/// JSON (no trailing comma, no comment), as other JSON tools read it. Unknown keys are errors.
/// Throws InputError naming the field, its value and the rule.
Scenario parse_scenario(const std::string& text, const std::string& source = "scenario");

/// Reads and parses a scenario file; a missing or unreadable file is an InputError too.
Scenario load_scenario(const std::string& path);

/// How the message of the InputError for a Sentinel result given where a scenario belongs
/// begins (after "SOURCE: "), so that a caller may say where a result goes instead.
inline constexpr const char* kResultNotScenario = "is a Sentinel result";

/// The scenario in the input schema (so that a result can be replayed from its own JSON).
nlohmann::json scenario_to_json(const Scenario& scenario);

}  // namespace sentinel
