// The feasibility figure of a map (docs/maps.md): a heat map of the closest capture distance
// over the starts tried, escapes shaded apart, the boundary of "everyone captured" drawn as a
// contour, the fixed players and the safe house on top, and a colour bar in metres. Where no
// start captures everyone, the distance says nothing (there is none to rank): the cells are
// coloured by how many evaders escape instead.
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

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

/// Everyone captured in the cell's game (a cell outside the model is not).
bool everyone_captured(const MapCell& cell) {
  return cell.outcome && cell.outcome->escapes == 0;
}

/// A number of evaders that escape, as a sequential ramp from light orange (`fewest`, the
/// fewest on the map) to dark red (`most`): a count, so the bar shows one band per value
/// instead of a continuous scale, and the map's own range, so that its counts stand apart.
Rgb escape_count_colour(int escapes, int fewest, int most) {
  static const std::array<Rgb, 4> stops{
      {{0.992, 0.831, 0.620}, {0.988, 0.553, 0.349}, {0.843, 0.188, 0.122}, {0.498, 0.0, 0.0}}};
  const double t =
      most > fewest ? std::clamp(double(escapes - fewest) / double(most - fewest), 0.0, 1.0) : 0.5;
  const double at = t * (stops.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(at), stops.size() - 2);
  const double f = at - static_cast<double>(i);
  return {stops[i].r + f * (stops[i + 1].r - stops[i].r),
          stops[i].g + f * (stops[i + 1].g - stops[i].g),
          stops[i].b + f * (stops[i + 1].b - stops[i].b)};
}

/// How a map's cells are coloured, and its colour bar: by the closest capture distance, with
/// the cells where someone escapes shaded apart, when some cell captures everyone; else by the
/// number of evaders that escape (the distance ranks nothing where everyone's plan fails).
class CellScale {
 public:
  explicit CellScale(const FeasibilityMap& map) {
    double top = 0.0;
    bool captured_somewhere = false;
    for (const MapCell& cell : map.cells) {
      if (!cell.outcome) continue;
      if (everyone_captured(cell)) {
        captured_somewhere = true;
        if (std::isfinite(cell.outcome->distance)) top = std::max(top, cell.outcome->distance);
      } else {
        fewest_ = fewest_ == 0 ? cell.outcome->escapes : std::min(fewest_, cell.outcome->escapes);
        most_ = std::max(most_, cell.outcome->escapes);
      }
    }
    by_escapes_ = !captured_somewhere && most_ > 0;
    if (by_escapes_) {
      // Every count when they are few; else whole round steps, so that labels do not crowd.
      const int step = most_ - fewest_ <= 10 ? 1 : most_ - fewest_ <= 25 ? 2 : 5;
      for (int n = fewest_; n <= most_; ++n)
        if (n % step == 0 || most_ - fewest_ <= 10) ticks_.push_back(n);
    } else {
      // Round ticks from 0 to the first one at or above the largest distance: the bar's range.
      ticks_ = round_ticks_from_zero(top > 0.0 ? top : 1.0);
    }
  }

  bool by_escapes() const { return by_escapes_; }
  /// Some cell lets an evader escape (shaded apart on a distance scale).
  bool has_escapes() const { return most_ > 0; }
  /// The distance scale's top (its last tick), in metres.
  double top() const { return ticks_.back(); }

  Rgb colour(const MapCell& cell) const {
    if (by_escapes_) return escape_count_colour(cell.outcome->escapes, fewest_, most_);
    return cell.outcome->escapes > 0 ? escape_shade() : viridis(cell.outcome->distance / top());
  }

  FigureContent::ColourBar bar() const {
    FigureContent::ColourBar bar;
    bar.discrete = by_escapes_;
    bar.label = by_escapes_ ? "evaders that escape" : "closest capture distance (m)";
    bar.ticks = ticks_;
    if (by_escapes_) {
      // One band per count, labelled at its middle: the ends are half a count out.
      bar.low = fewest_ - 0.5;
      bar.high = most_ + 0.5;
      for (double n : ticks_) bar.tick_labels.push_back(std::to_string(static_cast<int>(n)));
    } else {
      bar.low = 0.0;
      bar.high = top();
      const double step = ticks_.size() > 1 ? ticks_[1] - ticks_[0] : 1.0;
      for (double v : ticks_) bar.tick_labels.push_back(tick_text(v, step));
    }
    return bar;
  }

  /// A vertical colour bar `h` tall at (x, top): low values at the bottom.
  void draw_bar(cairo_t* cr, double x, double top, double h, const Style& s) const {
    const FigureContent::ColourBar b = bar();
    const double w = 16 * s.unit;
    const auto y_of = [&](double v) { return top + h - h * (v - b.low) / (b.high - b.low); };
    if (by_escapes_) {
      for (int n = fewest_; n <= most_; ++n) {
        set_colour(cr, escape_count_colour(n, fewest_, most_));
        cairo_rectangle(cr, x, y_of(n + 0.5), w, y_of(n - 0.5) - y_of(n + 0.5));
        cairo_fill(cr);
      }
    } else {
      const int bands = 64;
      for (int i = 0; i < bands; ++i) {
        set_colour(cr, viridis((i + 0.5) / bands));
        cairo_rectangle(cr, x, top + h - (i + 1) * h / bands, w, h / bands + 0.3);
        cairo_fill(cr);
      }
    }
    set_colour(cr, {0.2, 0.2, 0.2});
    cairo_set_line_width(cr, s.thin());
    cairo_rectangle(cr, x, top, w, h);
    cairo_stroke(cr);
    double widest = 0;
    for (std::size_t i = 0; i < b.ticks.size(); ++i) {
      const double y = y_of(b.ticks[i]);
      cairo_move_to(cr, x + w, y);
      cairo_line_to(cr, x + w + 4 * s.unit, y);
      cairo_stroke(cr);
      draw_text(cr, x + w + 6 * s.unit, y + 0.35 * s.small_font(), b.tick_labels[i], s.small_font(),
                Anchor::left, {0.2, 0.2, 0.2});
      widest = std::max(widest, text_width(cr, b.tick_labels[i], s.small_font()));
    }
    draw_vertical_text(cr, x + w + 6 * s.unit + widest + 1.1 * s.small_font(), top + h / 2, b.label,
                       s.small_font(), {0.2, 0.2, 0.2});
  }

 private:
  bool by_escapes_ = false;
  int fewest_ = 0, most_ = 0;  ///< escapes over the cells that let some evader escape
  std::vector<double> ticks_;
};

/// Some cell of the map is outside the model (left white).
bool has_invalid_cells(const FeasibilityMap& map) {
  return std::any_of(map.cells.begin(), map.cells.end(),
                     [](const MapCell& cell) { return !cell.outcome; });
}

LegendEntry outside_model_entry() {
  return {LegendEntry::Symbol::cell, kWhite, "outside the model (not played)"};
}

std::string method_text(const MapSettings& settings) {
  return settings.method == MapMethod::plan ? "tree planner" : "one-by-one policy (V)";
}

/// The boundary of "everyone captured": the 0.5 contour of its indicator sampled at the cells'
/// points (`origin` + index · `step` in world units). None when every cell is on one side.
std::vector<std::pair<Vec2, Vec2>> captured_boundary(const std::vector<MapCell>& cells,
                                                     std::size_t columns, std::size_t rows,
                                                     Vec2 origin, Vec2 step) {
  std::vector<double> captured(cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k)
    captured[k] = everyone_captured(cells[k]) ? 1.0 : 0.0;
  return contour_segments(captured, columns, rows, 0.5, origin, step);
}

/// The boundary's segments, mapped to the image by `to_image`.
template <class ToImage>
void draw_captured_boundary(cairo_t* cr, const std::vector<std::pair<Vec2, Vec2>>& segments,
                            const ToImage& to_image, const Style& s) {
  set_colour(cr, {0, 0, 0});
  cairo_set_line_width(cr, s.line());
  for (const auto& [a, b] : segments) {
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
        scale_(map_),
        boundary_(
            captured_boundary(map_.cells, columns_, rows_,
                              Vec2(0.5 * arena_.width / columns_, 0.5 * arena_.height / rows_),
                              Vec2(arena_.width / columns_, arena_.height / rows_))) {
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
    c.title = title();
    c.colour_bar = scale_.bar();
    for (const auto& [value, text] : axis_ticks(arena_.width)) c.x_ticks.push_back(text);
    for (const auto& [value, text] : axis_ticks(arena_.height)) c.y_ticks.push_back(text);
    c.x_label = "x (m)";
    c.y_label = "y (m)";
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
        set_colour(cr, scale_.colour(cell));
        const double x = l.arena_left + col * cell_w;
        const double y = l.arena_top + (rows_ - 1 - r) * cell_h;
        // A hair of overlap so that no seam shows between cells in vector formats.
        cairo_rectangle(cr, x, y, cell_w + 0.3, cell_h + 0.3);
        cairo_fill(cr);
      }
    }
    cairo_restore(cr);
    draw_captured_boundary(
        cr, boundary_, [&](const Vec2& x) { return l.to_image(x); }, s);
    // The arena, the safe house and the players that stay put.
    set_colour(cr, {0.2, 0.2, 0.2});
    cairo_set_line_width(cr, s.thin());
    cairo_rectangle(cr, l.arena_left, l.arena_top, l.pixels_per_metre * arena_.width,
                    l.pixels_per_metre * arena_.height);
    cairo_stroke(cr);
    draw_axes(cr, l);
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
    scale_.draw_bar(cr, l.arena_left + l.pixels_per_metre * arena_.width + 22 * s.unit, l.arena_top,
                    l.pixels_per_metre * arena_.height, s);
    draw_legend(cr, legend_, margin_left(s), height_ - margin_bottom(s) + 3.6 * s.font(),
                width_ - margin_left(s) - margin_right(s), s);
  }

 private:
  double margin_left(const Style& s) const { return 62 * s.unit; }
  double margin_right(const Style& s) const { return 110 * s.unit; }
  double margin_top(const Style& s) const { return 70 * s.unit; }
  double margin_bottom(const Style& s) const { return 112 * s.unit; }

  /// An axis's ticks over [0, extent] metres and their labels.
  static std::vector<std::pair<double, std::string>> axis_ticks(double extent) {
    const std::vector<double> values = nice_ticks(0.0, extent, 5);
    const double step = values.size() > 1 ? values[1] - values[0] : 1.0;
    std::vector<std::pair<double, std::string>> ticks;
    for (double v : values) ticks.emplace_back(v, tick_text(v, step));
    return ticks;
  }

  /// Ticks and labels in metres under and left of the arena, so that a start can be read off.
  void draw_axes(cairo_t* cr, const FigureLayout& l) const {
    const Style& s = style_;
    const Rgb ink{0.2, 0.2, 0.2};
    const double tick = 0.45 * s.font();
    const double bottom = l.arena_top + l.pixels_per_metre * arena_.height;
    cairo_save(cr);
    set_colour(cr, ink);
    cairo_set_line_width(cr, s.thin());
    for (const auto& [x, text] : axis_ticks(arena_.width)) {
      const double px = l.to_image({x, 0}).x();
      stroke_polyline(cr, {{px, bottom}, {px, bottom + tick}});
      draw_text(cr, px, bottom + tick + 1.05 * s.small_font(), text, s.small_font(), Anchor::centre,
                ink);
    }
    double widest = 0;
    for (const auto& [y, text] : axis_ticks(arena_.height)) {
      const double py = l.to_image({0, y}).y();
      stroke_polyline(cr, {{l.arena_left - tick, py}, {l.arena_left, py}});
      draw_text(cr, l.arena_left - tick - 0.25 * s.font(), py + 0.36 * s.small_font(), text,
                s.small_font(), Anchor::right, ink);
      widest = std::max(widest, text_width(cr, text, s.small_font()));
    }
    cairo_restore(cr);
    draw_text(cr, l.arena_left + l.pixels_per_metre * arena_.width / 2,
              bottom + tick + 2.5 * s.font(), "x (m)", s.small_font(), Anchor::centre, ink);
    draw_vertical_text(cr, l.arena_left - tick - 0.25 * s.font() - widest - 0.9 * s.small_font(),
                       l.arena_top + l.pixels_per_metre * arena_.height / 2, "y (m)",
                       s.small_font(), ink);
  }

  std::vector<LegendEntry> make_legend() const {
    std::vector<LegendEntry> legend;
    // The escape counts have the colour bar; on a distance scale the grey needs a word.
    if (!scale_.by_escapes() && scale_.has_escapes())
      legend.emplace_back(LegendEntry::Symbol::cell, escape_shade(), "an evader escapes");
    if (has_invalid_cells(map_)) legend.push_back(outside_model_entry());
    if (!boundary_.empty())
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

  std::string title() const {
    const std::string varied =
        vary_evader_ ? evader_name(varied_) + "'s start varied" : "pursuer start varied";
    return "Capture feasibility · " + varied;
  }

  void draw_title(cairo_t* cr) const {
    const Style& s = style_;
    draw_text(cr, width_ / 2, 28 * s.unit, title(), s.title_font(), Anchor::centre, {0.1, 0.1, 0.1},
              true);
    draw_text(cr, width_ / 2, 50 * s.unit,
              std::to_string(columns_) + " × " + std::to_string(rows_) + " cells, " +
                  method_text(map_.settings) +
                  " · k = " + short_number(map_.scenario.speed_ratio()) +
                  ", r = " + short_number(map_.scenario.pursuer.capture_radius) + " m" +
                  (scale_.by_escapes() ? " · no start captures everyone" : ""),
              s.small_font(), Anchor::centre, {0.35, 0.35, 0.35});
  }

  FeasibilityMap map_;
  Arena arena_;
  bool vary_evader_ = false;
  std::size_t varied_ = 0, columns_ = 0, rows_ = 0;
  CellScale scale_;
  std::vector<std::pair<Vec2, Vec2>> boundary_;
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
        scale_(map_) {
    const auto size = settle_size(options, true, 800, fixed_aspect(4.0 / 3.0));
    width_ = size.first;
    height_ = size.second;
    style_ = style_for(width_, height_);
    dx_ = (axes_[0].to - axes_[0].from) / (columns_ - 1);
    if (axes_.size() == 2) {
      dy_ = (axes_[1].to - axes_[1].from) / (rows_ - 1);
      boundary_ = captured_boundary(map_.cells, columns_, rows_, {axes_[0].from, axes_[1].from},
                                    {dx_, dy_});
    }
    if (!scale_.by_escapes() && scale_.has_escapes())
      legend_.emplace_back(LegendEntry::Symbol::cell,
                           axes_.size() == 2 ? escape_shade() : kEscapeBand, "an evader escapes");
    if (has_invalid_cells(map_)) legend_.push_back(outside_model_entry());
    if (axes_.size() == 2) {
      if (!boundary_.empty())
        legend_.emplace_back(LegendEntry::Symbol::line, Rgb{0, 0, 0},
                             "boundary of everyone captured");
    } else if (scale_.by_escapes()) {
      legend_.emplace_back(LegendEntry::Symbol::line, capture_set_colour(0), "evaders that escape");
    } else {
      legend_.emplace_back(LegendEntry::Symbol::line, pursuer_colour(), "closest capture distance");
    }
  }

  FigureLayout layout(std::size_t) const override {
    throw InputError("layout", "parameter map", "has no arena to lay out");
  }
  FigureContent content(std::size_t panel) const override {
    if (panel != 0) throw InputError("panel", std::to_string(panel), "the figure has one panel");
    FigureContent c;
    c.legend = legend_;
    c.title = title();
    if (axes_.size() == 2) c.colour_bar = scale_.bar();
    const ChartFrame f = frame();
    c.x_label = axis_label(axes_[0]);
    c.y_label = axes_.size() == 2 ? axis_label(axes_[1]) : curve_label();
    const std::vector<double> xs = nice_ticks(f.x_low, f.x_high);
    const std::vector<double> ys = nice_ticks(f.y_low, f.y_high, 5);
    for (double x : xs) c.x_ticks.push_back(tick_text(x, xs.size() > 1 ? xs[1] - xs[0] : 1.0));
    for (double y : ys) c.y_ticks.push_back(tick_text(y, ys.size() > 1 ? ys[1] - ys[0] : 1.0));
    return c;
  }

  void draw(cairo_t* cr) const override {
    paint_background(cr, width_, height_);
    const Style& s = style_;
    const ChartFrame f = frame();
    if (axes_.size() == 2) {
      draw_chart_axes(cr, f, axis_label(axes_[0]), axis_label(axes_[1]), "", s);
      draw_heat_map(cr, f);
      scale_.draw_bar(cr, f.left + f.width + 22 * s.unit, f.top, f.height, s);
    } else {
      draw_chart_axes(cr, f, axis_label(axes_[0]), curve_label(), "", s);
      draw_curve(cr, f);
    }
    draw_text(cr, width_ / 2, 28 * s.unit, title(), s.title_font(), Anchor::centre, {0.1, 0.1, 0.1},
              true);
    draw_text(cr, width_ / 2, 50 * s.unit,
              std::to_string(columns_) + (rows_ > 1 ? " × " + std::to_string(rows_) : "") +
                  " settings, " + method_text(map_.settings) + " · " +
                  std::to_string(map_.scenario.evader_count()) + " evaders" +
                  (scale_.by_escapes() ? " · no setting captures everyone" : ""),
              s.small_font(), Anchor::centre, {0.35, 0.35, 0.35});
    draw_legend(cr, legend_, f.left, height_ - 45 * s.unit, f.width, s);
  }

 private:
  static constexpr Rgb kEscapeBand{0.82, 0.82, 0.82};

  static std::string axis_label(const ParameterRange& a) {
    switch (a.name) {
      case ParameterRange::Name::speed_ratio:
        return "speed ratio k = vP/vE";
      case ParameterRange::Name::capture_radius:
        return "capture radius r (m)";
      case ParameterRange::Name::turn_radius:
        return "turn radius ρ (m)";
    }
    return "";
  }
  /// The one-parameter chart's y axis: the distance, or the escapes where nobody is captured.
  std::string curve_label() const {
    return scale_.by_escapes() ? "evaders that escape" : "closest capture distance (m)";
  }

  std::string title() const {
    std::string title = "Capture feasibility · " + axis_label(axes_[0]);
    if (axes_.size() == 2) title += " and " + axis_label(axes_[1]);
    return title;
  }

  ChartFrame frame() const {
    const Style& s = style_;
    ChartFrame f;
    f.left = 80 * s.unit;
    f.top = 70 * s.unit;
    f.width = width_ - f.left - (axes_.size() == 2 ? 130 : 30) * s.unit;
    f.height = height_ - f.top - 110 * s.unit;
    // Each value is a cell centred on it: the frame reaches half a step past either end.
    f.x_low = axes_[0].from - dx_ / 2;
    f.x_high = axes_[0].to + dx_ / 2;
    if (axes_.size() == 2) {
      f.y_low = axes_[1].from - dy_ / 2;
      f.y_high = axes_[1].to + dy_ / 2;
    } else if (scale_.by_escapes()) {
      f.y_low = 0.0;
      // Whole counts: at least four of them on the axis, so that its ticks fall on them.
      f.y_high = std::max(static_cast<double>(map_.scenario.evader_count()), 3.0) + 0.5;
    } else {
      f.y_low = 0.0;
      f.y_high = scale_.top();
    }
    return f;
  }

  void draw_heat_map(cairo_t* cr, const ChartFrame& f) const {
    cairo_save(cr);
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
    for (std::size_t r = 0; r < rows_; ++r)
      for (std::size_t c = 0; c < columns_; ++c) {
        const MapCell& cell = map_.at(c, r);
        if (!cell.outcome) continue;
        set_colour(cr, scale_.colour(cell));
        const Vec2 a = f.to_image(axes_[0].from + (c - 0.5) * dx_, axes_[1].from + (r + 0.5) * dy_);
        const Vec2 b = f.to_image(axes_[0].from + (c + 0.5) * dx_, axes_[1].from + (r - 0.5) * dy_);
        cairo_rectangle(cr, a.x(), a.y(), b.x() - a.x() + 0.3, b.y() - a.y() + 0.3);
        cairo_fill(cr);
      }
    cairo_restore(cr);
    draw_captured_boundary(
        cr, boundary_, [&](const Vec2& x) { return f.to_image(x.x(), x.y()); }, style_);
    set_colour(cr, {0.15, 0.15, 0.15});
    cairo_set_line_width(cr, style_.thin() * 1.2);
    cairo_rectangle(cr, f.left, f.top, f.width, f.height);
    cairo_stroke(cr);
  }

  void draw_curve(cairo_t* cr, const ChartFrame& f) const {
    const bool by_escapes = scale_.by_escapes();
    // On a distance scale, escapes: a shaded band over each value where an evader escapes
    // (opaque and without antialiasing, so that neighbouring bands join without seams).
    cairo_save(cr);
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
    for (std::size_t c = 0; c < columns_ && !by_escapes; ++c) {
      const MapCell& cell = map_.cells[c];
      if (!cell.outcome || cell.outcome->escapes == 0) continue;
      const Vec2 a = f.to_image(axes_[0].from + (c - 0.5) * dx_, f.y_high);
      const Vec2 b = f.to_image(axes_[0].from + (c + 0.5) * dx_, f.y_low);
      set_colour(cr, kEscapeBand);
      cairo_rectangle(cr, a.x(), a.y(), b.x() - a.x() + 0.3, b.y() - a.y());
      cairo_fill(cr);
    }
    cairo_restore(cr);
    // The capture distance where everyone is captured, broken where an evader escapes; or,
    // where nobody is, the number of evaders that escape.
    const Rgb colour = by_escapes ? capture_set_colour(0) : pursuer_colour();
    set_colour(cr, colour);
    cairo_set_line_width(cr, style_.line());
    std::vector<Vec2> run;
    const auto flush = [&] {
      if (run.size() > 1) stroke_polyline(cr, run);
      for (const Vec2& p : run)
        draw_circle_marker(cr, p, 0.4 * style_.marker(), style_.thin(), colour, colour);
      run.clear();
    };
    for (std::size_t c = 0; c < columns_; ++c) {
      const MapCell& cell = map_.cells[c];
      const double x = axes_[0].from + c * dx_;
      if (by_escapes && cell.outcome)
        run.push_back(f.to_image(x, cell.outcome->escapes));
      else if (!by_escapes && everyone_captured(cell) && std::isfinite(cell.outcome->distance))
        run.push_back(f.to_image(x, cell.outcome->distance));
      else
        flush();
    }
    flush();
  }

  FeasibilityMap map_;
  std::vector<ParameterRange> axes_;  ///< across the columns, then (if any) the rows
  std::size_t columns_ = 0, rows_ = 0;
  CellScale scale_;
  double dx_ = 1, dy_ = 1;  ///< the parameters' steps from one cell to the next
  std::vector<std::pair<Vec2, Vec2>> boundary_;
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
