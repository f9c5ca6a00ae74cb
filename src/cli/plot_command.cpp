// `sentinel plot RESULT.json -o FIG.(svg|png|pdf) [--kind ...] [--compare OTHER.json]
//  [--width PX] [--height PX] [--html run.html]`: figures and the HTML replay of a result.
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "cli/commands.hpp"
#include "sentinel/error.hpp"
#include "sentinel/plot.hpp"

namespace sentinel::cli {
namespace {

/// Reads a result JSON from `path` ("-": standard input, so that `sentinel value --json |
/// sentinel plot - -o fig.png` works).
nlohmann::json read_result(const std::string& path, const std::string& field) {
  std::string text;
  if (path == "-") {
    text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(field, path, "cannot be read");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError::plain(field + " " + path, std::string("is not valid JSON: ") + e.what());
  }
}

struct PlotArguments {
  std::string result_path, figure_path, kind, compare_path, html_path, label, compare_label;
  int width = 0, height = 0;
};

int run_plot(const PlotArguments& args) {
  if (args.figure_path.empty() && args.html_path.empty())
    throw InputError("-o", "missing",
                     "give a figure file (-o FIG.svg|png|pdf), --html FILE, or both");
  const nlohmann::json result = read_result(args.result_path, "result");

  if (!args.figure_path.empty()) {
    FigureOptions options;
    options.output_field = "-o";
    options.width = args.width;
    options.height = args.height;
    options.label = args.label;
    options.compare_label = args.compare_label;
    if (!args.kind.empty())
      options.kind = parse_figure_kind(args.kind, "--kind");
    else if (!args.compare_path.empty())
      options.kind = FigureKind::comparison;
    else
      options.kind = default_figure_kind(result);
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
    render_figure(result, args.figure_path, options);
    std::cout << "wrote " << args.figure_path << " (" << figure_kind_name(options.kind)
              << " figure)\n";
  }
  if (!args.html_path.empty()) {
    write_output(args.html_path, viewer_html(result));
    std::cout << "wrote " << args.html_path << " (viewer)\n";
  }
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
  cmd->add_option("-o,--out", args.figure_path,
                  "Figure file; its extension picks the format: .svg, .png or .pdf");
  cmd->add_option("--kind", args.kind,
                  kinds +
                      " (default: tree when the result has a tree, else plan; comparison "
                      "with --compare)");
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
