// `sentinel plot RESULT.json --out FIG.(svg|png|pdf) [--kind ...] [--compare OTHER.json]
//  [--width PX] [--height PX] [--html run.html]`: figures and the HTML replay of a result.
#include <iostream>
#include <sstream>
#include <utility>

#include "commands.hpp"
#include "flags.hpp"
#include "outputs.hpp"
#include "sentinel/error.hpp"
#include "sentinel/flight.hpp"
#include "sentinel/plot.hpp"
#include "sentinel/result_json.hpp"

namespace sentinel::cli {
namespace {

/// Reads a Sentinel result from `path` ("-": standard input, so that `sentinel value --json |
/// sentinel plot - --out fig.png` works).
nlohmann::json read_result(const std::string& path, const std::string& field) {
  const std::string source = field + " " + path;
  nlohmann::json j = parse_json_text(read_file_text(path, field), source);
  check_json_format(j, source);
  return j;
}

struct PlotArguments {
  std::string result_path, figure_path, kind, compare_path, html_path, label, compare_label;
  std::string width, height;  ///< as typed (converted by the tool: see cli/flags.hpp)
};

int run_plot(const PlotArguments& args) {
  refuse_outputs_over_inputs({{"--out", args.figure_path}, {"--html", args.html_path}},
                             {{"result", args.result_path}, {"--compare", args.compare_path}});
  if (args.figure_path.empty() && args.html_path.empty())
    throw InputError("--out", "missing",
                     "give a figure file (--out FIG.svg|png|pdf), --html FILE, or both");
  // Every flag and path is checked before anything is read or drawn.
  FigureOptions options;
  options.output_field = "--out";
  options.label = args.label;
  options.compare_label = args.compare_label;
  if (!args.width.empty())
    options.width = static_cast<int>(parse_whole("--width", args.width, 16, 20000));
  if (!args.height.empty())
    options.height = static_cast<int>(parse_whole("--height", args.height, 16, 20000));
  if (args.figure_path.empty()) {
    for (const auto& [flag, value] :
         {std::pair<const char*, const std::string&>{"--kind", args.kind},
          {"--compare", args.compare_path},
          {"--width", args.width},
          {"--height", args.height},
          {"--label", args.label},
          {"--compare-label", args.compare_label}})
      if (!value.empty()) throw InputError(flag, value, "only applies to a figure (--out FIG)");
  } else {
    check_figure_path("--out", args.figure_path);
    if (!args.kind.empty()) options.kind = parse_figure_kind(args.kind, "--kind");
  }
  // The legend names come with a comparison only.
  if (args.compare_path.empty())
    for (const auto& [flag, value] :
         {std::pair<const char*, const std::string&>{"--label", args.label},
          {"--compare-label", args.compare_label}})
      if (!value.empty())
        throw InputError(flag, value,
                         "names a result in a comparison only: add --compare OTHER.json, or "
                         "leave it out");
  Outputs outputs;
  if (!args.figure_path.empty()) outputs.claim("--out", args.figure_path);
  if (!args.html_path.empty()) outputs.claim("--html", args.html_path);

  const nlohmann::json result = read_result(args.result_path, "result");
  std::ostringstream report;
  if (!args.figure_path.empty()) {
    if (args.kind.empty())
      options.kind =
          args.compare_path.empty() ? default_figure_kind(result) : FigureKind::comparison;
    nlohmann::json other;
    if (options.kind == FigureKind::comparison) {
      if (args.compare_path.empty())
        throw InputError("--compare", "missing", "--kind comparison needs a second result");
      other = read_result(args.compare_path, "--compare");
      options.compare = &other;
    } else if (!args.compare_path.empty()) {
      throw InputError("--compare", args.compare_path,
                       "only applies to --kind comparison, not --kind " +
                           std::string(figure_kind_name(options.kind)));
    }
    outputs.write_file(
        "--out", [&](const std::string& temporary) { render_figure(result, temporary, options); });
    report << "wrote " << args.figure_path << " (" << figure_kind_name(options.kind)
           << " figure)\n";
  }
  if (!args.html_path.empty()) {
    outputs.set_text("--html", viewer_html(result));
    report << "wrote " << args.html_path << " (viewer)\n";
  }
  outputs.commit();
  std::cout << report.str();
  return 0;
}

}  // namespace

void register_plot_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "plot", "Draw a result (from value, simulate or plan --json) as a figure or an HTML replay");
  static PlotArguments args;
  std::string kinds;
  for (const std::string& name : figure_kind_names()) kinds += (kinds.empty() ? "" : "|") + name;
  cmd->add_option("result", args.result_path, "Result JSON written by Sentinel (- for stdin)")
      ->required();
  // --out as in every command: the file it writes, here the figure (plot writes no data);
  // -o, its short form, is kept for the scripts that use it.
  cmd->add_option("--out,-o", args.figure_path,
                  "Figure file (-o for short); its extension picks the format: .svg, .png or .pdf");
  cmd->add_option("--kind", args.kind,
                  kinds +
                      " (default: feasibility for a map, tree when the result has a tree, else "
                      "plan, a run's too, as run --figure; comparison with --compare)");
  cmd->add_option("--compare", args.compare_path,
                  "A second result for the comparison figure (drawn dashed)");
  cmd->add_option("--label", args.label, "Legend name of RESULT in a comparison (planner)");
  cmd->add_option("--compare-label", args.compare_label,
                  "Legend name of the --compare result (collocation)");
  cmd->add_option("--width", args.width,
                  "Image width: pixels for PNG, points for SVG/PDF (default: the kind's own)");
  cmd->add_option("--height", args.height, "Image height, as --width");
  cmd->add_option("--html", args.html_path,
                  "Write the animated, self-contained HTML viewer to this file");
  add_command(cmd, [] { return run_plot(args); });
}

}  // namespace sentinel::cli
