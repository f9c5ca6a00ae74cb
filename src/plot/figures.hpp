// The figures behind render_figure: each kind reads (and so validates) everything it needs
// from the result when it is made, and only then draws, so that bad input never leaves a
// half-drawn file behind.
#pragma once

#include <cairo.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "sentinel/plot.hpp"

namespace sentinel::plot {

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

/// The size of a figure: the option when set, else `natural`; InputError when out of range.
double figure_size(int option, double natural, const char* field);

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
