// The figures behind render_figure: each kind reads (and so validates) everything it needs
// from the result when it is made, and only then draws, so that bad input never leaves a
// half-drawn file behind. The result is read by the library's readers, one per kind of
// document (docs/json.md): read_result, read_plan_record, read_run_record and read_map; the
// plot module reads no member of a result itself.
#pragma once

#include <cairo.h>

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "painter.hpp"
#include "sentinel/error.hpp"
#include "sentinel/plot.hpp"

namespace sentinel::plot {

/// `error` with a word on where its member comes from when it is a member some documents only
/// have when asked for (a plan's tree and snapshots) or only some kinds have; else `error`.
InputError with_origin(const InputError& error);

/// Calls `read` (a library reader), rethrowing its InputError through with_origin.
template <class Read>
auto read_checked(Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const InputError& e) {
    throw with_origin(e);
  }
}

/// A text label placed on a figure: drawn left-anchored at (x, baseline), covering `box`
/// (halo included), and naming the thing at `anchor` (a capture cross, a marker line's top).
struct PlacedLabel {
  std::string text;
  double x = 0, baseline = 0, size = 0;
  bool bold = false;
  Rgb colour;
  ImageBox box;
  Vec2 anchor{0, 0};
};

/// A drawn curve: whose it is, how it is stroked and what it passes through.
struct Curve {
  std::string name;  ///< "P", "E0", ...; "P Kalman estimate", "P planned" for a run's extras
  Rgb colour;
  LineStyle line;
  /// The vertices as drawn, in data coordinates: (time, value) on a chart, metres on a map.
  std::vector<Vec2> points;
};

/// What one panel of a figure shows and where, worked out by the code that draws it (so that
/// tests check what is drawn): the legend, the text labels, the boxes of the markers that labels
/// keep clear of, the curves (a chart's in legend order, a map's in drawing order, bottom
/// first), and a chart's shaded time spans.
struct FigureContent {
  std::vector<LegendEntry> legend;
  std::vector<PlacedLabel> labels;
  std::vector<ImageBox> markers;
  /// A vehicle's heading arrows as drawn (docs/model.md §7): at the start and at each pose of
  /// its path, in data coordinates.
  std::vector<Pose> headings;
  std::vector<Curve> curves;
  /// [from, to] in data coordinates: a run's stationary turns shaded on the timeseries charts.
  std::vector<std::pair<double, double>> spans;
  /// The figure's title as drawn ("" for a panel without one).
  std::string title;
  /// A map's colour bar: what it measures, the values at its ends, and its ticks as labelled.
  struct ColourBar {
    std::string label;
    double low = 0, high = 0;
    std::vector<double> ticks;
    std::vector<std::string> tick_labels;
    bool discrete = false;  ///< one band per whole value (a count), not a continuous ramp
  };
  std::optional<ColourBar> colour_bar;
  /// The tick labels along a map's or chart's x and y axes, and the axes' names (none: empty).
  std::vector<std::string> x_ticks, y_ticks;
  std::string x_label, y_label;
  /// A chart panel's plotting box and data ranges (to find a data point's pixel).
  std::optional<ChartFrame> chart;
};

class Figure {
 public:
  virtual ~Figure() = default;
  /// Image size: the options' size, or the kind's own when those are 0.
  double width() const { return width_; }
  double height() const { return height_; }
  /// Draws the whole figure (white background included) onto `cr`.
  virtual void draw(cairo_t* cr) const = 0;
  /// Where the arena of panel `panel` lands; InputError for charts and missing panels.
  virtual FigureLayout layout(std::size_t panel) const = 0;
  /// What panel `panel` shows (0 for the one-panel kinds; a chart's panels count from the top);
  /// InputError for a panel that does not exist.
  virtual FigureContent content(std::size_t panel) const = 0;

 protected:
  double width_ = 800, height_ = 800;
};

/// Reads `result` for `options.kind` and settles the size; InputError for anything missing.
std::unique_ptr<Figure> make_figure(const nlohmann::json& result, const FigureOptions& options);

// The kinds (maps.cpp, charts.cpp).
std::unique_ptr<Figure> make_map_figure(const nlohmann::json& result, const FigureOptions& options);
std::unique_ptr<Figure> make_progression_figure(const nlohmann::json& result,
                                                const FigureOptions& options);
std::unique_ptr<Figure> make_convergence_figure(const nlohmann::json& result,
                                                const FigureOptions& options);
std::unique_ptr<Figure> make_timeseries_figure(const nlohmann::json& result,
                                               const FigureOptions& options);
// feasibility_figure.cpp
std::unique_ptr<Figure> make_feasibility_figure(const nlohmann::json& result,
                                                const FigureOptions& options);

/// The size of a figure: the option when set, else `natural`; InputError when out of range.
double figure_size(int option, double natural, const char* field);

/// How a figure's missing side follows from the other: the height that a figure of the given
/// width needs (`height_for(width, height_guess)`) and the width that one of the given height
/// needs (`width_for(height, width_guess)`). The guesses matter because text, and so margins
/// and legend rows, scale with the figure's smaller side.
struct SizeRule {
  std::function<double(double, double)> height_for;
  std::function<double(double, double)> width_for;
};

/// The figure's width and height: each given option is kept (InputError when out of range); a
/// missing side is derived from the given one by `rule`; with neither given, the width is
/// `natural` when `width_leads`, else the height is, and the other side is derived. Derived
/// sides are whole units within the allowed range.
std::pair<double, double> settle_size(const FigureOptions& options, bool width_leads,
                                      double natural, const SizeRule& rule);

/// A rule for figures of a fixed aspect (width / height).
SizeRule fixed_aspect(double aspect);

/// A scratch context for measuring text, with the same font settings as drawing contexts,
/// so that layouts computed without a target surface match the drawn ones.
class MeasureContext {
 public:
  MeasureContext();
  ~MeasureContext();
  MeasureContext(const MeasureContext&) = delete;
  MeasureContext& operator=(const MeasureContext&) = delete;
  cairo_t* get() const { return cr_; }

 private:
  cairo_surface_t* surface_;
  cairo_t* cr_;
};

/// Short number text for titles: at most `digits` significant digits, no trailing zeros.
std::string short_number(double value, int digits = 4);

}  // namespace sentinel::plot
