// render_figure: picks the figure kind, checks the output path, and writes the file
// atomically through a Cairo surface of the format that the extension names.
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "figures.hpp"
#include "painter.hpp"
#include "sentinel/error.hpp"
#include "sentinel/io.hpp"
#include "sentinel/planner.hpp"

namespace sentinel {
namespace {

constexpr std::array<std::pair<FigureKind, std::string_view>, 7> kKindNames = {{
    {FigureKind::plan, "plan"},
    {FigureKind::tree, "tree"},
    {FigureKind::progression, "progression"},
    {FigureKind::comparison, "comparison"},
    {FigureKind::convergence, "convergence"},
    {FigureKind::timeseries, "timeseries"},
    {FigureKind::feasibility, "feasibility"},
}};

enum class ImageFormat { svg, png, pdf };

ImageFormat format_of(const std::string& path, const std::string& field) {
  const std::string extension = lowercase_extension(path);
  if (extension == ".svg") return ImageFormat::svg;
  if (extension == ".png") return ImageFormat::png;
  if (extension == ".pdf") return ImageFormat::pdf;
  throw InputError(field, path, "must end in .svg, .png or .pdf (the extension picks the format)");
}

/// A file beside `target`, so that the final rename stays within one file system.
std::filesystem::path temporary_beside(const std::filesystem::path& target) {
  // Built by appending: GCC 12 misreports `"." + std::string` under -Wrestrict.
  std::string name = ".";
  name += target.filename().string();
  name += ".tmp";
  name += std::to_string(getpid());
  return target.parent_path() / name;
}

/// Removes the temporary file unless the figure made it into place.
class TemporaryFile {
 public:
  explicit TemporaryFile(std::filesystem::path path) : path_(std::move(path)) {}
  ~TemporaryFile() {
    std::error_code ignored;
    if (!kept_) std::filesystem::remove(path_, ignored);
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const std::filesystem::path& path() const { return path_; }
  void keep() { kept_ = true; }

 private:
  std::filesystem::path path_;
  bool kept_ = false;
};

/// Owns a surface and its context; destroying them finishes a vector surface's file.
class Drawing {
 public:
  Drawing(ImageFormat format, const std::string& file, double width, double height) {
    switch (format) {
      case ImageFormat::svg:
        surface_ = cairo_svg_surface_create(file.c_str(), width, height);
        break;
      case ImageFormat::pdf:
        surface_ = cairo_pdf_surface_create(file.c_str(), width, height);
        break;
      case ImageFormat::png:
        surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(width),
                                              static_cast<int>(height));
        break;
    }
    cr_ = cairo_create(surface_);
  }
  ~Drawing() { release(); }
  Drawing(const Drawing&) = delete;
  Drawing& operator=(const Drawing&) = delete;

  cairo_t* context() const { return cr_; }
  cairo_surface_t* surface() const { return surface_; }

  /// Flushes everything to the file (vector formats) and returns the first error, if any.
  cairo_status_t finish() {
    cairo_status_t status = cairo_status(cr_);
    cairo_surface_finish(surface_);
    if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface_);
    return status;
  }

 private:
  void release() {
    if (cr_) cairo_destroy(cr_);
    if (surface_) cairo_surface_destroy(surface_);
    cr_ = nullptr;
    surface_ = nullptr;
  }
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

}  // namespace

std::string_view figure_kind_name(FigureKind kind) {
  for (const auto& [k, name] : kKindNames)
    if (k == kind) return name;
  return "plan";
}

std::vector<std::string> figure_kind_names() {
  std::vector<std::string> names;
  for (const auto& entry : kKindNames) names.emplace_back(entry.second);
  return names;
}

FigureKind parse_figure_kind(const std::string& name, const std::string& field) {
  for (const auto& [kind, kind_name] : kKindNames)
    if (name == kind_name) return kind;
  std::string allowed;
  for (const auto& entry : kKindNames)
    allowed += (allowed.empty() ? "" : ", ") + std::string(entry.second);
  throw InputError(field, name, "must be one of " + allowed);
}

FigureKind default_figure_kind(const nlohmann::json& result) {
  // The plan reader reads any result (a map's common members too) and says its kind and
  // whether it holds a tree.
  const PlanRecord record = plot::read_checked(
      [&] { return read_plan_record(JsonField::root(result, "", "the figure"), {}); });
  if (record.document.kind == "map") return FigureKind::feasibility;
  return record.tree ? FigureKind::tree : FigureKind::plan;
}

void render_figure(const nlohmann::json& result, const std::string& path,
                   const FigureOptions& options) {
  const ImageFormat format = format_of(path, options.output_field);
  // Everything the figure needs is read (and checked) before any file is created.
  const std::unique_ptr<plot::Figure> figure = plot::make_figure(result, options);
  const std::filesystem::path target(path);
  TemporaryFile temporary(temporary_beside(target));
  cairo_status_t status;
  {
    Drawing drawing(format, temporary.path().string(), figure->width(), figure->height());
    figure->draw(drawing.context());
    if (format == ImageFormat::png) {
      cairo_surface_flush(drawing.surface());
      status = cairo_status(drawing.context());
      if (status == CAIRO_STATUS_SUCCESS)
        status = cairo_surface_write_to_png(drawing.surface(), temporary.path().c_str());
    } else {
      status = drawing.finish();
    }
  }
  if (status != CAIRO_STATUS_SUCCESS)
    throw InputError(options.output_field, path,
                     std::string("cannot be written: ") + cairo_status_to_string(status));
  std::error_code error;
  std::filesystem::rename(temporary.path(), target, error);
  if (error) throw InputError(options.output_field, path, "cannot be written: " + error.message());
  temporary.keep();
}

FigureLayout figure_layout(const nlohmann::json& result, const FigureOptions& options,
                           std::size_t panel) {
  return plot::make_figure(result, options)->layout(panel);
}

namespace plot {
namespace {
constexpr int kSmallestSide = 100, kLargestSide = 8000;

/// A derived side: whole units (PNG pixels, so that every format agrees), within range.
double whole_side(double side) {
  return std::clamp(std::ceil(side - 1e-6), double{kSmallestSide}, double{kLargestSide});
}
}  // namespace

InputError with_origin(const InputError& error) {
  if (error.value() != "missing") return error;
  // The member's own name: the path's last part ("snapshots[1].tree", "compare: trajectory").
  const std::string& field = error.field();
  const std::size_t cut = field.find_last_of(". ");
  const std::string key = cut == std::string::npos ? field : field.substr(cut + 1);
  const char* origin = key == "tree"        ? " (written when the plan keeps its tree)"
                       : key == "snapshots" ? " (written when the plan is asked for snapshots)"
                       : key == "progress"  ? " (every plan has it)"
                       : key == "trajectory" || key == "scenario"
                           ? " (every result of a played game has it)"
                           : "";
  if (*origin == '\0') return error;
  return InputError(error.field(), error.value(), error.rule() + origin);
}

std::unique_ptr<Figure> make_figure(const nlohmann::json& result, const FigureOptions& options) {
  switch (options.kind) {
    case FigureKind::plan:
    case FigureKind::tree:
    case FigureKind::comparison:
      return make_map_figure(result, options);
    case FigureKind::progression:
      return make_progression_figure(result, options);
    case FigureKind::convergence:
      return make_convergence_figure(result, options);
    case FigureKind::timeseries:
      return make_timeseries_figure(result, options);
    case FigureKind::feasibility:
      return make_feasibility_figure(result, options);
  }
  return make_map_figure(result, options);
}

double figure_size(int option, double natural, const char* field) {
  constexpr int kSmallest = kSmallestSide, kLargest = kLargestSide;
  if (option == 0) return natural;
  if (option < kSmallest || option > kLargest)
    throw InputError(field, std::to_string(option),
                     "must be between " + std::to_string(kSmallest) + " and " +
                         std::to_string(kLargest) + " (0 for the figure's own size)");
  return option;
}

std::pair<double, double> settle_size(const FigureOptions& options, bool width_leads,
                                      double natural, const SizeRule& rule) {
  const double given_width = figure_size(options.width, 0, "width");
  const double given_height = figure_size(options.height, 0, "height");
  if (given_width > 0 && given_height > 0) return {given_width, given_height};
  const bool derive_height = given_width > 0 || (given_height == 0 && width_leads);
  const double lead = derive_height ? (given_width > 0 ? given_width : natural)
                                    : (given_height > 0 ? given_height : natural);
  // Text scales with the smaller side, which may be the one being derived: a few rounds of
  // fixed-point iteration settle it (each changes the result by a fraction of the text's share).
  double other = lead;
  for (int round = 0; round < 8; ++round)
    other = whole_side(derive_height ? rule.height_for(lead, other) : rule.width_for(lead, other));
  return derive_height ? std::make_pair(lead, other) : std::make_pair(other, lead);
}

SizeRule fixed_aspect(double aspect) {
  return {[aspect](double width, double) { return width / aspect; },
          [aspect](double height, double) { return height * aspect; }};
}

MeasureContext::MeasureContext()
    : surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1)),
      cr_(cairo_create(surface_)) {}

MeasureContext::~MeasureContext() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

std::string short_number(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

}  // namespace plot
}  // namespace sentinel
