// `sentinel export RESULT.json --format csv|geojson|qgc [--origin LAT,LON[,ALT]] [--out F]
//  [--evaders] [--altitude M] [--tolerance M]`: a result's paths for an autopilot, a GIS or a
// ground station (docs/export.md).
#include <iostream>

#include "commands.hpp"
#include "flags.hpp"
#include "outputs.hpp"
#include "sentinel/error.hpp"
#include "sentinel/export.hpp"

namespace sentinel::cli {
namespace {

struct ExportArguments {
  std::string result_path, format, origin, out, altitude, tolerance;
  bool evaders = false;
  bool origin_given = false;  ///< --origin was typed, even as "" (which is refused, not ignored)
};

/// The library's field names (validate_export_options) and the flags that set them.
constexpr std::pair<const char*, const char*> kExportFlags[] = {
    {"export.origin", "--origin"},
    {"export.evaders", "--evaders"},
    {"export.altitude", "--altitude"},
    {"export.tolerance", "--tolerance"},
};

InputError in_flag_terms(const InputError& e) {
  std::string field = e.field();
  for (const auto& [name, flag] : kExportFlags)
    if (field.rfind(name, 0) == 0) field = flag + field.substr(std::string(name).size());
  return InputError(field, e.value(), e.rule());
}

int run_export(const ExportArguments& args) {
  refuse_outputs_over_inputs({{"--out", args.out}}, {{"result", args.result_path}});
  ExportOptions options;
  if (args.format.empty()) throw InputError("--format", "missing", "give csv, geojson or qgc");
  options.format = parse_export_format("--format", args.format);
  if (args.origin_given) options.origin = parse_geo_origin("--origin", args.origin);
  options.evaders = args.evaders;
  const RealRule positive{.min = 0.0, .min_inclusive = false};
  if (!args.altitude.empty()) options.altitude = parse_real("--altitude", args.altitude, positive);
  if (!args.tolerance.empty())
    options.tolerance = parse_real("--tolerance", args.tolerance, positive);
  try {
    validate_export_options(options);
  } catch (const InputError& e) {
    throw in_flag_terms(e);
  }
  Outputs outputs;
  outputs.claim("--out", args.out.empty() ? "-" : args.out);

  const std::string source = "result " + args.result_path;
  const nlohmann::json j = parse_json_text(read_file_text(args.result_path, "result"), source);
  check_json_format(j, source);
  if (j.is_object() && j.contains("kind") && j["kind"] == "map")
    throw InputError("result", args.result_path,
                     "is a map (kind \"map\"): it has no path to export; export a value, "
                     "simulate, plan, optimize or run result");
  const ResultDocument document = read_result(JsonField::root(j, source, "the result"),
                                              {.scenario = true, .flight = true, .path = false});
  std::string text;
  try {
    text = export_result(document, options);
  } catch (const InputError& e) {
    throw in_flag_terms(e);
  }
  outputs.set_text("--out", std::move(text));
  outputs.commit();
  if (!args.out.empty())
    std::cerr << "wrote " << args.out << " (" << export_format_name(options.format) << ")\n";
  return 0;
}

}  // namespace

void register_export_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "export",
      "Write a result's paths for an autopilot, a GIS or a ground station: timed poses "
      "(csv), GeoJSON, a QGroundControl mission (docs/export.md)");
  static ExportArguments args;
  cmd->add_option("result", args.result_path,
                  "Result JSON written by Sentinel: value, simulate, plan, optimize or run --json "
                  "(- for stdin)")
      ->required();
  cmd->add_option("--format", args.format,
                  "csv (timed poses t,x,y,heading,speed), geojson (RFC 7946, WGS 84) or qgc "
                  "(a QGroundControl .plan mission)");
  cmd->add_option("--origin", args.origin,
                  "LAT,LON[,ALT]: where the arena's origin lies (degrees, metres above the WGS 84 "
                  "ellipsoid); x points east, y north. Required for geojson and qgc; adds "
                  "latitude, longitude and course to csv");
  cmd->add_option("--out", args.out, "Write to this file instead of standard output");
  cmd->add_flag("--evaders", args.evaders, "csv: the evaders' paths too (a player column)");
  cmd->add_option("--altitude", args.altitude,
                  "qgc: the mission's altitude above home, m (default 50)");
  cmd->add_option("--tolerance", args.tolerance,
                  "qgc: how far the mission's legs may stray from the path, m, also the "
                  "waypoints' acceptance radius (default 1 % of the arena's larger side)");
  add_command(cmd, [cmd] {
    args.origin_given = cmd->count("--origin") > 0;
    return run_export(args);
  });
}

}  // namespace sentinel::cli
