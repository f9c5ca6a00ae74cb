// The figures and viewer that `sentinel plan` draws of its own result.
#include <algorithm>
#include <cctype>
#include <filesystem>

#include "cli/commands.hpp"
#include "sentinel/error.hpp"
#include "sentinel/plot.hpp"

namespace sentinel::cli {

void check_figure_options(const std::string& figure, const std::string& kind,
                          const std::string& html) {
  // Checked before planning, so that a typo costs nothing and nothing is written.
  if (!figure.empty()) {
    std::string extension = std::filesystem::path(figure).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension != ".svg" && extension != ".png" && extension != ".pdf")
      throw InputError("--figure", figure, "must end in .svg, .png or .pdf");
    if (!kind.empty()) parse_figure_kind(kind, "--kind");
  }
  if (!html.empty() && std::filesystem::path(html).filename().empty())
    throw InputError("--html", html, "must name a file");
}

void render_requested_figures(const nlohmann::json& result, const std::string& figure,
                              const std::string& kind, const std::string& html) {
  if (!figure.empty()) {
    FigureOptions options;
    options.kind = kind.empty() ? default_figure_kind(result) : parse_figure_kind(kind, "--kind");
    options.output_field = "--figure";
    render_figure(result, figure, options);
  }
  if (!html.empty()) write_output(html, viewer_html(result));
}

}  // namespace sentinel::cli
