// The feasibility figure of a map (docs/maps.md): a heat map of the closest capture distance
// over the starts tried, escapes shaded apart, the boundary of "everyone captured" drawn as a
// contour, the fixed players and the safe house on top, and a colour bar in metres.
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "contour.hpp"
#include "figures.hpp"
#include "painter.hpp"
#include "sentinel/error.hpp"
#include "sentinel/feasibility_map.hpp"

namespace sentinel::plot {
namespace {

constexpr const char* kPurpose = "the feasibility figure";

/// Viridis, sampled at nine points and interpolated: perceptually even and legible in grey.
Rgb viridis(double t) {
  static const std::array<Rgb, 9> stops{{{0.267, 0.005, 0.329},
                                         {0.279, 0.175, 0.483},
                                         {0.230, 0.322, 0.546},
                                         {0.173, 0.449, 0.558},
                                         {0.128, 0.567, 0.551},
                                         {0.153, 0.683, 0.500},
                                         {0.369, 0.789, 0.383},
                                         {0.678, 0.864, 0.190},
                                         {0.993, 0.906, 0.144}}};
  t = std::clamp(t, 0.0, 1.0) * (stops.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(t), stops.size() - 2);
  const double f = t - static_cast<double>(i);
  return {stops[i].r + f * (stops[i + 1].r - stops[i].r),
          stops[i].g + f * (stops[i + 1].g - stops[i].g),
          stops[i].b + f * (stops[i + 1].b - stops[i].b)};
}

Rgb escape_shade() {
  return {0.62, 0.62, 0.62};
}

/// A vertical colour bar of capture distance from 0 (bottom) to `top` metres.
void draw_distance_bar(cairo_t* cr, double x, double top, double h, double top_value,
                       const Style& s) {
  const double w = 16 * s.unit;
  const int bands = 64;
  for (int b = 0; b < bands; ++b) {
    set_colour(cr, viridis((b + 0.5) / bands));
    cairo_rectangle(cr, x, top + h - (b + 1) * h / bands, w, h / bands + 0.3);
    cairo_fill(cr);
  }
  set_colour(cr, {0.2, 0.2, 0.2});
  cairo_set_line_width(cr, s.thin());
  cairo_rectangle(cr, x, top, w, h);
  cairo_stroke(cr);
  for (int t = 0; t <= 4; ++t) {
    const double value = top_value * t / 4.0, y = top + h - h * t / 4.0;
    cairo_move_to(cr, x + w, y);
    cairo_line_to(cr, x + w + 4 * s.unit, y);
    cairo_stroke(cr);
    draw_text(cr, x + w + 6 * s.unit, y + 0.35 * s.small_font(), short_number(value, 3),
              s.small_font(), Anchor::left, {0.2, 0.2, 0.2});
  }
  draw_vertical_text(cr, x + w + 62 * s.unit, top + h / 2, "closest capture distance (m)",
                     s.small_font(), {0.2, 0.2, 0.2});
}

/// Everyone captured in the cell's game (a cell outside the model is not).
bool everyone_captured(const MapCell& cell) {
  return cell.outcome && cell.outcome->escapes == 0;
}

/// The largest capture distance among the cells where everyone is captured: the colour bar's
/// top.
double top_distance(const FeasibilityMap& map) {
  double top = 0.0;
  for (const MapCell& cell : map.cells)
    if (everyone_captured(cell) && std::isfinite(cell.outcome->distance))
      top = std::max(top, cell.outcome->distance);
  return top > 0.0 ? top : 1.0;  // nobody captured anywhere: a bar from 0 to 1 m
}

/// A cell's colour: escapes shaded apart, else the capture distance on viridis.
Rgb cell_colour(const MapCell& cell, double top) {
  return cell.outcome->escapes > 0 ? escape_shade() : viridis(cell.outcome->distance / top);
}

std::string method_text(const MapSettings& settings) {
  return settings.method == MapMethod::plan ? "tree planner" : "one-by-one policy (V)";
}

/// The boundary of "everyone captured": the 0.5 contour of its indicator sampled at the cells'
/// points (`origin` + index · `step` in world units), mapped to the image by `to_image`.
template <class ToImage>
void draw_captured_boundary(cairo_t* cr, const std::vector<MapCell>& cells, std::size_t columns,
                            std::size_t rows, Vec2 origin, Vec2 step, const ToImage& to_image,
                            const Style& s) {
  std::vector<double> captured(cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k)
    captured[k] = everyone_captured(cells[k]) ? 1.0 : 0.0;
  set_colour(cr, {0, 0, 0});
  cairo_set_line_width(cr, s.line());
  for (const auto& [a, b] : contour_segments(captured, columns, rows, 0.5, origin, step)) {
    const Vec2 ia = to_image(a), ib = to_image(b);
    cairo_move_to(cr, ia.x(), ia.y());
    cairo_line_to(cr, ib.x(), ib.y());
  }
  cairo_stroke(cr);
}

class FeasibilityFigure final : public Figure {
 public:
  FeasibilityFigure(FeasibilityMap map, const FigureOptions& options)
      : map_(std::move(map)),
        arena_(map_.scenario.arena),
        vary_evader_(map_.settings.vary == MapParameter::evader),
        varied_(map_.settings.evader),
        columns_(map_.settings.columns),
        rows_(map_.settings.rows),
        top_(top_distance(map_)) {
    const double aspect = arena_.height / arena_.width;
    const auto size = settle_size(options, true, 800,
                                  SizeRule{[this, aspect](double w, double) {
                                             const Style s = style_for(w, w);
                                             return margin_top(s) + margin_bottom(s) +
                                                    (w - margin_left(s) - margin_right(s)) * aspect;
                                           },
                                           [this, aspect](double h, double) {
                                             const Style s = style_for(h, h);
                                             return margin_left(s) + margin_right(s) +
                                                    (h - margin_top(s) - margin_bottom(s)) / aspect;
                                           }});
    width_ = size.first;
    height_ = size.second;
    style_ = style_for(width_, height_);
    legend_ = make_legend();
  }

  FigureLayout layout(std::size_t panel) const override {
    if (panel != 0) throw InputError("panel", std::to_string(panel), "the figure has one panel");
    FigureLayout l;
    l.image_width = width_;
    l.image_height = height_;
    l.arena_width = arena_.width;
    l.arena_height = arena_.height;
    const double room_w = width_ - margin_left(style_) - margin_right(style_);
    const double room_h = height_ - margin_top(style_) - margin_bottom(style_);
    l.pixels_per_metre = std::min(room_w / arena_.width, room_h / arena_.height);
    l.arena_left = margin_left(style_) + (room_w - l.pixels_per_metre * arena_.width) / 2;
    l.arena_top = margin_top(style_) + (room_h - l.pixels_per_metre * arena_.height) / 2;
    return l;
  }

  FigureContent content(std::size_t panel) const override {
    if (panel != 0) throw InputError("panel", std::to_string(panel), "the figure has one panel");
    FigureContent c;
    c.legend = legend_;
    return c;
  }

  void draw(cairo_t* cr) const override {
    paint_background(cr, width_, height_);
    const FigureLayout l = layout(0);
    const Style& s = style_;
    const double cell_w = l.pixels_per_metre * arena_.width / columns_;
    const double cell_h = l.pixels_per_metre * arena_.height / rows_;
    // Cells, bottom row first (world y up, image y down), without antialiasing: smoothed
    // edges would show the background as seams between neighbouring cells.
    cairo_save(cr);
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
    for (std::size_t r = 0; r < rows_; ++r) {
      for (std::size_t col = 0; col < columns_; ++col) {
        const MapCell& cell = map_.at(col, r);
        if (!cell.outcome) continue;  // outside the model: left white
        set_colour(cr, cell_colour(cell, top_));
        const double x = l.arena_left + col * cell_w;
        const double y = l.arena_top + (rows_ - 1 - r) * cell_h;
        // A hair of overlap so that no seam shows between cells in vector formats.
        cairo_rectangle(cr, x, y, cell_w + 0.3, cell_h + 0.3);
        cairo_fill(cr);
      }
    }
    cairo_restore(cr);
    // The boundary of "everyone captured": the 0.5 contour of its indicator at cell centres.
    const Vec2 origin(0.5 * arena_.width / columns_, 0.5 * arena_.height / rows_);
    const Vec2 step(arena_.width / columns_, arena_.height / rows_);
    draw_captured_boundary(
        cr, map_.cells, columns_, rows_, origin, step, [&](const Vec2& x) { return l.to_image(x); },
        s);
    // The arena, the safe house and the players that stay put.
    set_colour(cr, {0.2, 0.2, 0.2});
    cairo_set_line_width(cr, s.thin());
    cairo_rectangle(cr, l.arena_left, l.arena_top, l.pixels_per_metre * arena_.width,
                    l.pixels_per_metre * arena_.height);
    cairo_stroke(cr);
    cairo_save(cr);
    cairo_rectangle(cr, l.arena_left, l.arena_top, l.pixels_per_metre * arena_.width,
                    l.pixels_per_metre * arena_.height);
    cairo_clip(cr);
    const SafeHouse& safe = map_.scenario.safe_house;
    const Vec2 centre = l.to_image(safe.center);
    cairo_arc(cr, centre.x(), centre.y(), safe.radius * l.pixels_per_metre, 0, 2 * M_PI);
    set_colour(cr, safe_house_edge());
    cairo_set_line_width(cr, s.line());
    cairo_stroke(cr);
    cairo_restore(cr);
    const Scenario& scenario = map_.scenario;
    for (std::size_t i = 0; i < scenario.evader_count(); ++i) {
      if (vary_evader_ && i == varied_) continue;
      const Vec2 at = l.to_image(scenario.evaders.positions[i]);
      draw_circle_marker(cr, at, s.marker(), s.line(), evader_colour(i), {1, 1, 1});
      draw_text(cr, at.x() + 1.6 * s.marker(), at.y() - 0.8 * s.marker(), evader_name(i), s.font(),
                Anchor::left, evader_colour(i), true, true);
    }
    if (vary_evader_) {
      const Vec2 at = l.to_image(scenario.pursuer.position);
      draw_circle_marker(cr, at, s.marker(), s.line(), pursuer_colour(), {1, 1, 1});
      draw_text(cr, at.x() + 1.6 * s.marker(), at.y() - 0.8 * s.marker(), "P", s.font(),
                Anchor::left, pursuer_colour(), true, true);
    }
    draw_title(cr);
    draw_colour_bar(cr, l);
    draw_legend(cr, legend_, margin_left(s), height_ - margin_bottom(s) + 1.2 * s.font(),
                width_ - margin_left(s) - margin_right(s), s);
  }

 private:
  double margin_left(const Style& s) const { return 20 * s.unit; }
  double margin_right(const Style& s) const { return 110 * s.unit; }
  double margin_top(const Style& s) const { return 70 * s.unit; }
  double margin_bottom(const Style& s) const { return 70 * s.unit; }

  std::vector<LegendEntry> make_legend() const {
    std::vector<LegendEntry> legend;
    legend.emplace_back(LegendEntry::Symbol::patch, escape_shade(), "an evader escapes");
    legend.emplace_back(LegendEntry::Symbol::line, Rgb{0, 0, 0}, "boundary of everyone captured");
    // The colour of the first evader drawn (the varied one is not).
    const std::size_t shown = vary_evader_ && varied_ == 0 ? 1 : 0;
    if (shown < map_.scenario.evader_count())
      legend.emplace_back(LegendEntry::Symbol::start, evader_colour(shown), "evader start");
    if (vary_evader_)
      legend.emplace_back(LegendEntry::Symbol::start, pursuer_colour(), "pursuer start");
    legend.emplace_back(LegendEntry::Symbol::line, safe_house_edge(), "safe house");
    return legend;
  }

  void draw_title(cairo_t* cr) const {
    const Style& s = style_;
    const std::string varied =
        vary_evader_ ? evader_name(varied_) + "'s start varied" : "pursuer start varied";
    draw_text(cr, width_ / 2, 28 * s.unit, "Capture feasibility · " + varied, s.title_font(),
              Anchor::centre, {0.1, 0.1, 0.1}, true);
    draw_text(cr, width_ / 2, 50 * s.unit,
              std::to_string(columns_) + " × " + std::to_string(rows_) + " cells, " +
                  method_text(map_.settings) +
                  " · k = " + short_number(map_.scenario.speed_ratio()) +
                  ", r = " + short_number(map_.scenario.pursuer.capture_radius) + " m",
              s.small_font(), Anchor::centre, {0.35, 0.35, 0.35});
  }

  void draw_colour_bar(cairo_t* cr, const FigureLayout& l) const {
    draw_distance_bar(cr, l.arena_left + l.pixels_per_metre * arena_.width + 22 * style_.unit,
                      l.arena_top, l.pixels_per_metre * arena_.height, top_, style_);
  }

  FeasibilityMap map_;
  Arena arena_;
  bool vary_evader_ = false;
  std::size_t varied_ = 0, columns_ = 0, rows_ = 0;
  double top_ = 0.0;
  Style style_;
  std::vector<LegendEntry> legend_;
};

/// A map over one or two game parameters (k, r): a heat map over (k, r) with the boundary of
/// "everyone captured" drawn, or, for one parameter, the capture distance against it with the
/// values where an evader escapes shaded.
class ParameterMapFigure final : public Figure {
 public:
  ParameterMapFigure(FeasibilityMap map, const FigureOptions& options)
      : map_(std::move(map)),
        axes_(map_.settings.parameters),
        columns_(map_.settings.columns),
        rows_(map_.settings.rows),
        top_(top_distance(map_)) {
    const auto size = settle_size(options, true, 800, fixed_aspect(4.0 / 3.0));
    width_ = size.first;
    height_ = size.second;
    style_ = style_for(width_, height_);
    legend_.emplace_back(LegendEntry::Symbol::patch, escape_shade(), "an evader escapes");
    if (axes_.size() == 2)
      legend_.emplace_back(LegendEntry::Symbol::line, Rgb{0, 0, 0},
                           "boundary of everyone captured");
    else
      legend_.emplace_back(LegendEntry::Symbol::line, pursuer_colour(), "closest capture distance");
  }

  FigureLayout layout(std::size_t) const override {
    throw InputError("layout", "parameter map", "has no arena to lay out");
  }
  FigureContent content(std::size_t panel) const override {
    if (panel != 0) throw InputError("panel", std::to_string(panel), "the figure has one panel");
    FigureContent c;
    c.legend = legend_;
    return c;
  }

  void draw(cairo_t* cr) const override {
    paint_background(cr, width_, height_);
    const Style& s = style_;
    ChartFrame f;
    f.left = 80 * s.unit;
    f.top = 70 * s.unit;
    f.width = width_ - f.left - (axes_.size() == 2 ? 130 : 30) * s.unit;
    f.height = height_ - f.top - 110 * s.unit;
    // Each value is a cell centred on it: the frame reaches half a step past either end.
    const double dx = (axes_[0].to - axes_[0].from) / (columns_ - 1);
    f.x_low = axes_[0].from - dx / 2;
    f.x_high = axes_[0].to + dx / 2;
    std::string title = "Capture feasibility · " + axis_label(axes_[0]);
    if (axes_.size() == 2) {
      const double dy = (axes_[1].to - axes_[1].from) / (rows_ - 1);
      f.y_low = axes_[1].from - dy / 2;
      f.y_high = axes_[1].to + dy / 2;
      title += " and " + axis_label(axes_[1]);
      draw_chart_axes(cr, f, axis_label(axes_[0]), axis_label(axes_[1]), "", s);
      draw_heat_map(cr, f, dx, dy);
      draw_distance_bar(cr, f.left + f.width + 22 * s.unit, f.top, f.height, top_, s);
    } else {
      f.y_low = 0.0;
      f.y_high = top_ * 1.1;
      draw_chart_axes(cr, f, axis_label(axes_[0]), "closest capture distance (m)", "", s);
      draw_curve(cr, f, dx);
    }
    draw_text(cr, width_ / 2, 28 * s.unit, title, s.title_font(), Anchor::centre, {0.1, 0.1, 0.1},
              true);
    draw_text(cr, width_ / 2, 50 * s.unit,
              std::to_string(columns_) + (rows_ > 1 ? " × " + std::to_string(rows_) : "") +
                  " settings, " + method_text(map_.settings) + " · " +
                  std::to_string(map_.scenario.evader_count()) + " evaders",
              s.small_font(), Anchor::centre, {0.35, 0.35, 0.35});
    draw_legend(cr, legend_, f.left, height_ - 45 * s.unit, f.width, s);
  }

 private:
  static std::string axis_label(const ParameterRange& a) {
    return a.name == ParameterRange::Name::speed_ratio ? "speed ratio k = vP/vE"
                                                       : "capture radius r (m)";
  }

  void draw_heat_map(cairo_t* cr, const ChartFrame& f, double dx, double dy) const {
    cairo_save(cr);
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
    for (std::size_t r = 0; r < rows_; ++r)
      for (std::size_t c = 0; c < columns_; ++c) {
        const MapCell& cell = map_.at(c, r);
        if (!cell.outcome) continue;
        set_colour(cr, cell_colour(cell, top_));
        const Vec2 a = f.to_image(axes_[0].from + (c - 0.5) * dx, axes_[1].from + (r + 0.5) * dy);
        const Vec2 b = f.to_image(axes_[0].from + (c + 0.5) * dx, axes_[1].from + (r - 0.5) * dy);
        cairo_rectangle(cr, a.x(), a.y(), b.x() - a.x() + 0.3, b.y() - a.y() + 0.3);
        cairo_fill(cr);
      }
    cairo_restore(cr);
    draw_captured_boundary(
        cr, map_.cells, columns_, rows_, {axes_[0].from, axes_[1].from}, {dx, dy},
        [&](const Vec2& x) { return f.to_image(x.x(), x.y()); }, style_);
    set_colour(cr, {0.15, 0.15, 0.15});
    cairo_set_line_width(cr, style_.thin() * 1.2);
    cairo_rectangle(cr, f.left, f.top, f.width, f.height);
    cairo_stroke(cr);
  }

  void draw_curve(cairo_t* cr, const ChartFrame& f, double dx) const {
    // Escapes: a shaded band over each value where an evader escapes (opaque and without
    // antialiasing, so that neighbouring bands join without seams).
    cairo_save(cr);
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
    for (std::size_t c = 0; c < columns_; ++c) {
      const MapCell& cell = map_.cells[c];
      if (!cell.outcome || cell.outcome->escapes == 0) continue;
      const Vec2 a = f.to_image(axes_[0].from + (c - 0.5) * dx, f.y_high);
      const Vec2 b = f.to_image(axes_[0].from + (c + 0.5) * dx, f.y_low);
      set_colour(cr, {0.82, 0.82, 0.82});
      cairo_rectangle(cr, a.x(), a.y(), b.x() - a.x() + 0.3, b.y() - a.y());
      cairo_fill(cr);
    }
    cairo_restore(cr);
    // The capture distance where everyone is captured, broken where an evader escapes.
    set_colour(cr, pursuer_colour());
    cairo_set_line_width(cr, style_.line());
    std::vector<Vec2> run;
    const auto flush = [&] {
      if (run.size() > 1) stroke_polyline(cr, run);
      for (const Vec2& p : run)
        draw_circle_marker(cr, p, 0.4 * style_.marker(), style_.thin(), pursuer_colour(),
                           pursuer_colour());
      run.clear();
    };
    for (std::size_t c = 0; c < columns_; ++c) {
      const MapCell& cell = map_.cells[c];
      if (everyone_captured(cell) && std::isfinite(cell.outcome->distance))
        run.push_back(f.to_image(axes_[0].from + c * dx, cell.outcome->distance));
      else
        flush();
    }
    flush();
  }

  FeasibilityMap map_;
  std::vector<ParameterRange> axes_;  ///< across the columns, then (if any) the rows
  std::size_t columns_ = 0, rows_ = 0;
  double top_ = 0.0;
  Style style_;
  std::vector<LegendEntry> legend_;
};

}  // namespace

std::unique_ptr<Figure> make_feasibility_figure(const nlohmann::json& result,
                                                const FigureOptions& options) {
  FeasibilityMap map = read_checked([&] { return read_map(result, "", kPurpose); });
  if (map.settings.vary == MapParameter::parameters)
    return std::make_unique<ParameterMapFigure>(std::move(map), options);
  return std::make_unique<FeasibilityFigure>(std::move(map), options);
}

}  // namespace sentinel::plot
