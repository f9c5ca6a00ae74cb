// The chart figures: convergence of the best value (against nodes and against time) and
// every player's speed and distance travelled against time (thesis Fig. 6.5).
#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>
#include <utility>

#include "figures.hpp"
#include "painter.hpp"
#include "sentinel/closed_loop.hpp"
#include "sentinel/error.hpp"
#include "sentinel/planner.hpp"

namespace sentinel::plot {
namespace {

const Rgb kCaptureLine{0.45, 0.45, 0.45};
const Rgb kEscapeLine{0.85, 0.2, 0.2};

/// Room around a chart's plotting box for its title, tick labels and axis labels.
struct ChartMargins {
  double left, right, top, bottom;
};
ChartMargins chart_margins(const Style& style) {
  return {5.6 * style.font(), 1.6 * style.font(), 2.4 * style.font(), 4.4 * style.font()};
}

/// A data series of a chart: a polyline in one colour and stroke.
struct Series {
  std::vector<Vec2> points;  // data coordinates
  Rgb colour;
  LineStyle line;
};

/// The stroke of the capture and escape time lines, shared by the lines and their legend.
const LineStyle kMarkerLine{0.5, {1, 1.5}};

void draw_series(cairo_t* cr, const ChartFrame& frame, const Series& series, const Style& style) {
  if (series.points.empty()) return;
  std::vector<Vec2> image;
  image.reserve(series.points.size());
  for (const Vec2& p : series.points) image.push_back(frame.to_image(p.x(), p.y()));
  cairo_save(cr);
  cairo_rectangle(cr, frame.left, frame.top, frame.width, frame.height);
  cairo_clip(cr);
  set_colour(cr, series.colour);
  set_line_style(cr, series.line, style);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  stroke_polyline(cr, image);
  cairo_restore(cr);
}

/// A vertical dotted line at x (a capture or escape time).
void draw_marker_line(cairo_t* cr, const ChartFrame& frame, double x, Rgb colour,
                      const Style& style) {
  const double px = frame.to_image(x, frame.y_low).x();
  cairo_save(cr);
  set_colour(cr, colour);
  set_line_style(cr, kMarkerLine, style);
  stroke_polyline(cr, {{px, frame.top}, {px, frame.top + frame.height}});
  cairo_restore(cr);
}

void draw_figure_title(cairo_t* cr, double width, double baseline, const std::string& text,
                       const Style& style) {
  double size = style.title_font();
  const double natural = text_width(cr, text, size, true);
  if (natural > width * 0.95) size *= width * 0.95 / natural;
  draw_text(cr, width / 2, baseline, text, size, Anchor::centre, kInk, true);
}

/// The page of a chart figure: white background and the title; what is left for panels.
struct ChartPage {
  double margin, legend_space, title_height;
};

/// Where a chart page's parts go; measured only, nothing drawn.
ChartPage chart_page(cairo_t* cr, double width, const std::vector<LegendEntry>& entries,
                     const Style& style) {
  ChartPage page;
  page.margin = 1.0 * style.font();
  page.legend_space = legend_height(cr, entries, width - 2 * page.margin, style);
  page.title_height = 2.4 * style.title_font();
  return page;
}

ChartPage begin_chart_page(cairo_t* cr, double width, double height,
                           const std::vector<LegendEntry>& entries, const std::string& title,
                           const std::string& summary, const Style& style) {
  paint_background(cr, width, height);
  const ChartPage page = chart_page(cr, width, entries, style);
  std::string heading = title;
  if (!summary.empty()) heading += " · " + summary;
  draw_figure_title(cr, width, page.margin + 1.2 * style.title_font(), heading, style);
  return page;
}

/// The scenario in a chart's title; "" without one (it only feeds the title).
std::string scenario_summary(const std::optional<Scenario>& scenario) {
  if (!scenario) return "";
  return std::to_string(scenario->evader_count()) + " evader" +
         (scenario->evader_count() == 1 ? "" : "s") +
         ", k = " + short_number(scenario->speed_ratio()) +
         ", r = " + short_number(scenario->pursuer.capture_radius) + " m";
}

/// The time at which evader `evader` stopped moving for good (its escape time when it
/// escaped): the first sample after which its position never changes again.
double time_stopped(const Trajectory& trajectory, std::size_t evader) {
  const std::vector<Vec2>& path = trajectory.evaders[evader];
  std::size_t last_move = 0;
  for (std::size_t i = 1; i < path.size(); ++i)
    if (path[i] != path[i - 1]) last_move = i;
  return trajectory.t[last_move];
}

/// The time intervals [from, to] during which the pursuer turned on the spot: each run of
/// flagged samples, up to the next sample (the turn lasts until the control instant after).
std::vector<std::pair<double, double>> stationary_turns(
    const std::vector<ClosedLoopSample>& series) {
  std::vector<std::pair<double, double>> spans;
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (!series[i].stationary_turn) continue;
    std::size_t end = i;
    while (end + 1 < series.size() && series[end + 1].stationary_turn) ++end;
    spans.emplace_back(series[i].time, series[std::min(end + 1, series.size() - 1)].time);
    i = end;
  }
  return spans;
}

/// Whether segment a–b passes through `box` (Liang–Barsky clipping).
bool segment_crosses(const Vec2& a, const Vec2& b, const ImageBox& box) {
  double t0 = 0, t1 = 1;
  const Vec2 d = b - a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() - box.left, box.right - a.x(), a.y() - box.top, box.bottom - a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0)
      t0 = std::max(t0, r);
    else
      t1 = std::min(t1, r);
    if (t0 > t1) return false;
  }
  return true;
}

/// Whether any of the polylines (image coordinates) passes through `box`.
bool crosses_any(const ImageBox& box, const std::vector<std::vector<Vec2>>& lines) {
  for (const std::vector<Vec2>& line : lines)
    for (std::size_t i = 1; i < line.size(); ++i)
      if (segment_crosses(line[i - 1], line[i], box)) return true;
  return false;
}

/// Best value (closest capture distance) against tree size and against planning time.
class ConvergenceFigure : public Figure {
 public:
  ConvergenceFigure(const nlohmann::json& result, const FigureOptions& options) {
    PlanRecord record = read_checked([&] {
      return read_plan_record(JsonField::root(result, "", "the convergence figure"),
                              {.result = {}, .progress = true});
    });
    points_ = std::move(record.progress);
    summary_ = scenario_summary(record.document.scenario);
    // A side given alone keeps the natural 1000 × 460 shape.
    std::tie(width_, height_) = settle_size(options, true, 1000, fixed_aspect(1000.0 / 460.0));
    style_ = style_for(width_ * 0.9, height_ * 1.7);
  }

  void draw(cairo_t* cr) const override {
    const std::vector<LegendEntry> entries = legend();
    const ChartPage page = begin_chart_page(cr, width_, height_, entries,
                                            "Best value as the tree grows", summary_, style_);
    const double margin = page.margin, legend_space = page.legend_space;
    const double title_height = page.title_height;

    const ChartMargins m = chart_margins(style_);
    const double panel_top = margin + title_height;
    const double panel_height = height_ - panel_top - legend_space - margin;
    const double panel_width = width_ / 2;
    double y_low = 0, y_high = 0;
    value_range(y_low, y_high);
    for (int panel = 0; panel < 2; ++panel) {
      const bool by_time = panel == 1;
      ChartFrame frame;
      frame.left = panel_width * panel + m.left;
      frame.top = panel_top + m.top;
      frame.width = std::max(panel_width - m.left - m.right, 10.0);
      frame.height = std::max(panel_height - m.top - m.bottom, 10.0);
      frame.x_low = 0;
      frame.x_high = 0;
      for (const PlannerProgress& p : points_)
        frame.x_high = std::max(frame.x_high, x_of(p, by_time));
      if (!(frame.x_high > 0)) frame.x_high = 1;
      double unused = 0;
      nice_range(unused, frame.x_high);
      frame.y_low = y_low;
      frame.y_high = y_high;
      draw_chart_axes(cr, frame, by_time ? "planning time (s)" : "nodes in the tree",
                      "closest capture distance (m)", by_time ? "against time" : "against nodes",
                      style_);
      draw_points(cr, frame, by_time);
    }
    draw_legend(cr, entries, margin, height_ - margin - legend_space, width_ - 2 * margin, style_);
  }

  FigureLayout layout(std::size_t) const override {
    throw InputError("kind", "convergence", "a chart has no arena map; use a map kind");
  }

  FigureContent content(std::size_t panel) const override {
    if (panel > 1)
      throw InputError("panel", std::to_string(panel), "a convergence figure has panels 0 and 1");
    FigureContent content;
    content.legend = legend();
    content.curves.push_back({"P", pursuer_colour(), {}, {}});
    return content;
  }

 private:
  static double x_of(const PlannerProgress& p, bool by_time) {
    return by_time ? p.seconds : static_cast<double>(p.nodes);
  }
  /// The best plan's closest capture distance; none when nobody is captured (+∞).
  static std::optional<double> distance_of(const PlannerProgress& p) {
    if (!std::isfinite(p.best.distance)) return std::nullopt;
    return p.best.distance;
  }

  void value_range(double& low, double& high) const {
    std::optional<double> lo, hi;
    for (const PlannerProgress& p : points_)
      if (const std::optional<double> d = distance_of(p)) {
        lo = lo ? std::min(*lo, *d) : *d;
        hi = hi ? std::max(*hi, *d) : *d;
      }
    low = lo.value_or(0.0);
    high = hi.value_or(1.0);
    const double pad = (high - low) * 0.08;
    low -= pad;
    high += pad;
    nice_range(low, high);
  }

  void draw_points(cairo_t* cr, const ChartFrame& frame, bool by_time) const {
    // The best value only changes when a better plan turns up, so it is drawn as steps.
    Series steps{{}, pursuer_colour(), {}};
    for (const PlannerProgress& p : points_) {
      const std::optional<double> distance = distance_of(p);
      if (p.best.escapes > 0 || !distance) continue;
      const Vec2 point{x_of(p, by_time), *distance};
      if (!steps.points.empty()) steps.points.push_back({point.x(), steps.points.back().y()});
      steps.points.push_back(point);
    }
    draw_series(cr, frame, steps, style_);
    const Rgb escape_colour = capture_set_colour(0);
    for (const PlannerProgress& p : points_) {
      const double x = x_of(p, by_time);
      const std::optional<double> distance = distance_of(p);
      if (p.best.escapes == 0 && distance) {
        draw_circle_marker(cr, frame.to_image(x, *distance), style_.marker() * 0.65, style_.thin(),
                           pursuer_colour(), pursuer_colour());
      } else {
        // With escapes the distance (over the captured evaders only) ranks below any
        // escape-free plan; with nobody captured there is none, so the mark sits on the axis.
        const double y = distance ? *distance : frame.y_low;
        draw_triangle_marker(cr, frame.to_image(x, y), style_.marker() * 0.95, style_.line() * 0.7,
                             escape_colour, kWhite);
      }
    }
  }

  std::vector<LegendEntry> legend() const {
    return {{LegendEntry::Symbol::line, pursuer_colour(), "best plan, no escape"},
            {LegendEntry::Symbol::hollow_triangle, capture_set_colour(0),
             "best plan lets evaders escape (on the axis: nobody captured)"}};
  }

  std::vector<PlannerProgress> points_;
  std::string summary_;
  Style style_;
};

/// A closed-loop run's extra curves on the timeseries charts, thin so that the true curves
/// stay in front and drawn over them so that they stay visible: the Kalman filter's speed
/// estimate (what thesis Fig. 6.5 plots) in short dashes, and the distance the plan's own
/// model promised in long ones. One stroke for every player: the colour says whose it is.
const LineStyle kEstimateLine{0.6, {2, 1.5}};
const LineStyle kPlannedLine{0.6, {6, 2}};
/// The shading of the pursuer's stationary turns (thesis eq. 6.9): its speed drops to zero
/// there by design, not by a fault of the controller.
const Rgb kTurnBand{0.86, 0.9, 0.97};

/// Every player's speed and distance travelled against time, from the sampled trajectory;
/// for a closed-loop run (thesis Fig. 6.5) also the Kalman filter's speed estimate, the
/// pursuer's stationary turns and the planned distance travelled.
class TimeseriesFigure : public Figure {
 public:
  TimeseriesFigure(const nlohmann::json& result, const FigureOptions& options) {
    RunRecord run = read_checked([&] {
      return read_run_record(JsonField::root(result, "", "the timeseries figure"),
                             {.scenario = true, .flight = true});
    });
    const Flight& flight = run.document.result.flight;
    t_ = flight.trajectory.t;
    // A model's game (plan, value, simulation, optimisation) flies at constant speeds: its
    // speed and distance travelled are straight lines. What it shows instead is how each
    // evader's distance to the pursuer and to the safe house evolves, and where it ends.
    game_ = run.document.kind != "run";
    safe_ = run.document.scenario->safe_house;
    captures_ = flight.captures;
    for (std::size_t e = 0; e < flight.trajectory.evaders.size(); ++e)
      ends_.push_back(time_stopped(flight.trajectory, e));
    for (const CaptureEvent& c : flight.captures)
      ends_[static_cast<std::size_t>(c.evader)] = c.time;
    for (const EscapeEvent& e : flight.escape_events)
      escapes_.push_back(static_cast<std::size_t>(e.evader));
    // Each time line says whose capture or escape it marks: several evaders may end close
    // together, and the lines alone would not tell which is which.
    for (const CaptureEvent& c : flight.captures)
      marks_.push_back(
          {c.time, kCaptureLine, "capture " + evader_name(static_cast<std::size_t>(c.evader))});
    for (const EscapeEvent& e : flight.escape_events) {
      const auto evader = static_cast<std::size_t>(e.evader);
      marks_.push_back(
          {time_stopped(flight.trajectory, evader), kEscapeLine, "escape " + evader_name(evader)});
    }
    std::stable_sort(marks_.begin(), marks_.end(),
                     [](const Mark& a, const Mark& b) { return a.time < b.time; });
    players_.push_back(flight.trajectory.pursuer);
    for (const auto& path : flight.trajectory.evaders) players_.push_back(path);
    series_ = std::move(run.series);
    if (run.planned) planned_ = std::move(run.planned->trajectory);
    turns_ = stationary_turns(series_);
    summary_ = scenario_summary(run.document.scenario);
    // A side given alone keeps the natural 900 × 720 shape.
    std::tie(width_, height_) = settle_size(options, true, 900, fixed_aspect(900.0 / 720.0));
    style_ = style_for(width_, height_ * 1.15);
  }

  void draw(cairo_t* cr) const override {
    const std::vector<LegendEntry> entries = legend();
    const ChartPage page = begin_chart_page(
        cr, width_, height_, entries,
        game_ ? "Distances over time" : "Speed and distance travelled", summary_, style_);
    const Panels panels = layout_panels(page);
    for (int panel = 0; panel < 2; ++panel) {
      const ChartFrame& frame = panels.frames[panel];
      // Under the grid, so that the grid still reads across a turn.
      for (const auto& [from, to] : turns_) draw_band(cr, frame, from, to);
      draw_chart_axes(cr, frame, "time (s)", y_label(panel), panel_title(panel), style_);
      for (const Mark& mark : marks_) draw_marker_line(cr, frame, mark.time, mark.colour, style_);
      const std::vector<Curve>& curves = panels.curves[panel];
      // Per group (the true curves, then a run's thin extras over them): evaders first so that
      // the pursuer stays on top; where evaders' curves coincide, the gaps of the later ones'
      // dashes show the earlier ones beneath.
      if (game_) {
        // Later evaders first, so that E0 ends on top where curves coincide.
        for (auto c = curves.rbegin(); c != curves.rend(); ++c) draw_curve(cr, frame, *c);
        draw_game_events(cr, frame, panel);
      } else {
        const std::size_t players = players_.size();
        for (std::size_t group = 0; group < curves.size(); group += players) {
          for (std::size_t i = 1; i < players; ++i) draw_curve(cr, frame, curves[group + i]);
          draw_curve(cr, frame, curves[group]);
        }
      }
      // Labels last, so that no curve covers them.
      for (const PlacedLabel& label : all_labels(cr, frame, panel, curves))
        draw_text(cr, label.x, label.baseline, label.text, label.size, Anchor::left, label.colour,
                  label.bold, true);
    }
    draw_legend(cr, entries, page.margin, height_ - page.margin - page.legend_space,
                width_ - 2 * page.margin, style_);
  }

  FigureLayout layout(std::size_t) const override {
    throw InputError("kind", "timeseries", "a chart has no arena map; use a map kind");
  }

  FigureContent content(std::size_t panel) const override {
    if (panel > 1)
      throw InputError("panel", std::to_string(panel), "a timeseries figure has panels 0 and 1");
    MeasureContext measure;
    FigureContent content;
    content.legend = legend();
    const Panels panels = layout_panels(chart_page(measure.get(), width_, content.legend, style_));
    content.labels = all_labels(measure.get(), panels.frames[panel], static_cast<int>(panel),
                                panels.curves[panel]);
    content.curves = panels.curves[panel];
    content.spans = turns_;
    content.chart = panels.frames[panel];
    content.x_label = "time (s)";
    content.y_label = y_label(static_cast<int>(panel));
    content.title = game_ ? "Distances over time" : "Speed and distance travelled";
    return content;
  }

 private:
  /// A capture or escape time line and its label.
  struct Mark {
    double time;
    Rgb colour;
    std::string text;
  };

  struct Panels {
    ChartFrame frames[2];  // speed above, distance below
    /// Each panel's curves in legend order: the true ones, one per player (the pursuer first),
    /// then a run's extras (speed: the Kalman estimates; distance: the planned distances).
    std::vector<Curve> curves[2];
  };

  std::string y_label(int panel) const {
    if (game_) return panel == 0 ? "distance from P (m)" : "distance to the safe house (m)";
    return panel == 0 ? "speed (m/s)" : "distance travelled (m)";
  }
  std::string panel_title(int panel) const {
    if (game_)
      return panel == 0 ? "each evader's distance from the pursuer"
                        : "each evader's distance to the safe house";
    return panel == 0 ? "speed" : "distance travelled";
  }

  /// Evader `e`'s distance from the pursuer (panel 0) or to the safe house's edge (panel 1)
  /// while it is in the game: up to its capture or escape.
  Curve game_curve(std::size_t e, int panel) const {
    Curve c = curve(e + 1);
    const std::vector<Vec2>& path = players_[e + 1];
    for (std::size_t i = 0; i < t_.size(); ++i) {
      const double value = panel == 0
                               ? (path[i] - players_[0][i]).norm()
                               : std::max((path[i] - safe_.center).norm() - safe_.radius, 0.0);
      if (t_[i] > ends_[e]) {
        // The last sample may lie past the end: cut the curve at the end time itself.
        if (!c.points.empty() && t_[i - 1] < ends_[e]) {
          const double f = (ends_[e] - t_[i - 1]) / (t_[i] - t_[i - 1]);
          c.points.push_back({ends_[e], c.points.back().y() + f * (value - c.points.back().y())});
        }
        break;
      }
      c.points.push_back({t_[i], value});
    }
    return c;
  }

  /// Where a capture or escape is marked on a game's panel: the end of the evader's curve.
  static Vec2 end_of(const Curve& c) { return c.points.empty() ? Vec2{0, 0} : c.points.back(); }

  /// A game's captures (crosses) and escapes (triangles), at the end of each evader's curve.
  void draw_game_events(cairo_t* cr, const ChartFrame& frame, int panel) const {
    for (std::size_t e : escapes_)
      draw_triangle_marker(cr, image_of(frame, end_of(game_curve(e, panel))), style_.marker() * 1.2,
                           style_.thin() * 1.3, kInk, evader_colour(e));
    for (const CaptureEvent& c : captures_)
      draw_cross(cr, image_of(frame, end_of(game_curve(static_cast<std::size_t>(c.evader), panel))),
                 style_.marker(), style_.line(), kInk);
  }
  static Vec2 image_of(const ChartFrame& frame, const Vec2& data) {
    return frame.to_image(data.x(), data.y());
  }

  /// The time lines' labels, and on a game's safe-house panel each capture's distance to the
  /// safe house beside its cross: clear of each other, of the frame's edges and, where there is
  /// room, of the curves.
  std::vector<PlacedLabel> all_labels(cairo_t* cr, const ChartFrame& frame, int panel,
                                      const std::vector<Curve>& curves) const {
    std::vector<PlacedLabel> placed = mark_labels(cr, frame);
    if (!game_ || panel != 1) return placed;
    const double size = style_.small_font();
    const double gap = style_.marker() + 0.3 * size;
    const double row = 1.25 * size;
    const ImageBox inside{frame.left, frame.top, frame.left + frame.width,
                          frame.top + frame.height};
    std::vector<std::vector<Vec2>> lines;
    for (const Curve& c : curves) {
      std::vector<Vec2> image;
      for (const Vec2& p : c.points) image.push_back(image_of(frame, p));
      lines.push_back(std::move(image));
    }
    int closest = -1;
    for (std::size_t i = 0; i < captures_.size(); ++i)
      if (closest < 0 ||
          captures_[i].distance < captures_[static_cast<std::size_t>(closest)].distance)
        closest = static_cast<int>(i);
    for (std::size_t i = 0; i < captures_.size(); ++i) {
      // With dozens of captures their labels would crowd out the chart: the closest one only.
      if (captures_.size() > kLegendEvaders && static_cast<int>(i) != closest) continue;
      const CaptureEvent& c = captures_[i];
      const auto e = static_cast<std::size_t>(c.evader);
      const Vec2 at = image_of(frame, end_of(curves[e]));
      const std::string text = evader_name(e) + " " + fixed_text(c.distance, 3) + " m";
      const bool bold = static_cast<int>(i) == closest;
      const double width = text_width(cr, text, size, bold);
      std::optional<PlacedLabel> label;
      // Spots nearest first: right then left of the cross, above then below, farther out.
      for (int pass = 0; pass < 2 && !label; ++pass)
        for (int k = 0; k < 12 && !label; ++k)
          for (const double x : {at.x() + gap, at.x() - gap - width})
            for (const double baseline :
                 {at.y() - gap - k * row, at.y() + gap + 0.8 * size + k * row}) {
              if (label) break;
              const ImageBox box = text_box(cr, x, baseline, text, size, bold);
              if (!box.inside(inside) || overlaps_any(box, placed)) continue;
              if (pass == 0 && crosses_any(box, lines)) continue;
              label = PlacedLabel{text, x, baseline, size, bold, kInk, box, at};
            }
      if (label) placed.push_back(*label);
    }
    return placed;
  }

  static bool overlaps_any(const ImageBox& box, const std::vector<PlacedLabel>& labels) {
    return std::any_of(labels.begin(), labels.end(),
                       [&](const PlacedLabel& l) { return l.box.overlaps(box); });
  }

  /// Player i's stroke (0 the pursuer): the evaders share one speed, so their curves often
  /// coincide; a colour and a dash pattern of its own keeps each one recognisable.
  static Curve curve(std::size_t player) {
    if (player == 0) return {"P", pursuer_colour(), {1.2, {}}, {}};
    const std::size_t evader = player - 1;
    return {evader_name(evader), evader_colour(evader), {1.0, evader_dash(evader)}, {}};
  }
  /// A run's extra curve of player i: its colour, the extra's stroke, named "P <what>".
  static Curve extra_curve(std::size_t player, const std::string& what, const LineStyle& line) {
    const Curve own = curve(player);
    return {own.name + " " + what, own.colour, line, {}};
  }

  void draw_curve(cairo_t* cr, const ChartFrame& frame, const Curve& curve) const {
    draw_series(cr, frame, {curve.points, curve.colour, curve.line}, style_);
  }

  void draw_band(cairo_t* cr, const ChartFrame& frame, double from, double to) const {
    const double x0 = std::max(frame.to_image(from, 0).x(), frame.left);
    const double x1 = std::min(frame.to_image(to, 0).x(), frame.left + frame.width);
    if (!(x1 > x0)) return;
    cairo_save(cr);
    set_colour(cr, kTurnBand);
    cairo_rectangle(cr, x0, frame.top, x1 - x0, frame.height);
    cairo_fill(cr);
    cairo_restore(cr);
  }

  Panels layout_panels(const ChartPage& page) const {
    Panels panels;
    double top_speed = 0, top_distance = 0;
    std::vector<Curve>& speeds = panels.curves[0];
    std::vector<Curve>& distances = panels.curves[1];
    if (game_) {
      for (std::size_t e = 0; e + 1 < players_.size(); ++e) {
        speeds.push_back(game_curve(e, 0));
        distances.push_back(game_curve(e, 1));
      }
    } else {
      for (std::size_t i = 0; i < players_.size(); ++i) {
        speeds.push_back(speed_curve(t_, players_[i], curve(i)));
        distances.push_back(distance_curve(t_, players_[i], curve(i)));
      }
    }
    if (!series_.empty())
      for (std::size_t i = 0; i < players_.size(); ++i) {
        Curve estimate = extra_curve(i, "Kalman estimate", kEstimateLine);
        for (const ClosedLoopSample& s : series_)
          estimate.points.push_back(
              {s.time, i == 0 ? s.pursuer_speed_estimate : s.evader_speed_estimates[i - 1]});
        speeds.push_back(std::move(estimate));
      }
    if (planned_)
      for (std::size_t i = 0; i < players_.size(); ++i)
        distances.push_back(distance_curve(planned_->t,
                                           i == 0 ? planned_->pursuer : planned_->evaders[i - 1],
                                           extra_curve(i, "planned", kPlannedLine)));
    for (const Curve& c : speeds)
      for (const Vec2& p : c.points) top_speed = std::max(top_speed, p.y());
    for (const Curve& c : distances)
      for (const Vec2& p : c.points) top_distance = std::max(top_distance, p.y());
    const ChartMargins m = chart_margins(style_);
    const double panels_top = page.margin + page.title_height;
    const double panel_height = (height_ - panels_top - page.legend_space - page.margin) / 2;
    // A run's series and plan share the flight's clock but need not end with it.
    double t_first = t_.front(), t_last = t_.back();
    if (!series_.empty()) {
      t_first = std::min(t_first, series_.front().time);
      t_last = std::max(t_last, series_.back().time);
    }
    if (planned_) {
      t_first = std::min(t_first, planned_->t.front());
      t_last = std::max(t_last, planned_->t.back());
    }
    double t_low = t_first, t_high = t_last;
    if (!(t_high > t_low)) t_high = t_low + 1;
    nice_range(t_low, t_high);
    t_low = std::max(t_low, std::min(0.0, t_first));
    for (int panel = 0; panel < 2; ++panel) {
      ChartFrame& frame = panels.frames[panel];
      frame.left = m.left;
      frame.top = panels_top + panel * panel_height + m.top;
      frame.width = std::max(width_ - m.left - m.right, 10.0);
      frame.height = std::max(panel_height - m.top - m.bottom, 10.0);
      frame.x_low = t_low;
      frame.x_high = t_high;
      frame.y_low = 0;
      const double top = panel == 0 ? top_speed : top_distance;
      frame.y_high = top * (panel == 0 ? 1.1 : 1.05);
      if (!(frame.y_high > 0)) frame.y_high = 1;
      double unused = 0;
      nice_range(unused, frame.y_high);
      make_room_for_labels(frame, top);
    }
    return panels;
  }

  /// Raises the frame's top so that the curves (up to `top`) stay below the band the time
  /// lines' labels take along it: labels and curves would otherwise cross.
  void make_room_for_labels(ChartFrame& frame, double top) const {
    MeasureContext measure;
    double band = 0;
    for (const PlacedLabel& l : mark_labels(measure.get(), frame))
      band = std::max(band, l.box.bottom - frame.top);
    if (!(band > 0)) return;
    band += 0.3 * style_.font();

    const double needed = frame.y_low + (top - frame.y_low) * frame.height / (frame.height - band);
    if (needed <= frame.y_high) return;
    frame.y_high = needed;
    double unused = 0;
    nice_range(unused, frame.y_high);
  }

  /// The time lines' labels along the top of `frame`, each just right of its line (left of it
  /// near the right edge); a label that would touch an earlier one goes a row lower, so that
  /// labels of lines close in time never overlap (and one with no room left is dropped).
  std::vector<PlacedLabel> mark_labels(cairo_t* cr, const ChartFrame& frame) const {
    std::vector<PlacedLabel> placed;
    const double size = style_.small_font();
    const double gap = 0.3 * style_.font();
    const double row = 1.3 * size;
    for (const Mark& mark : marks_) {
      const double px = frame.to_image(mark.time, frame.y_low).x();
      const double width = text_width(cr, mark.text, size);
      double x = px + gap;
      if (x + width > frame.left + frame.width) x = px - gap - width;
      // Rows down to a third of the frame at most: past that, with dozens of lines, a label
      // would cover the chart it names; its line, in the legend's colour, still says what it is.
      for (int r = 0;; ++r) {
        const double baseline = frame.top + gap + size + r * row;
        if (r > 0 && baseline > frame.top + frame.height / 3) break;
        const ImageBox box = text_box(cr, x, baseline, mark.text, size);
        const bool clear = std::none_of(placed.begin(), placed.end(),
                                        [&](const PlacedLabel& l) { return l.box.overlaps(box); });
        if (!clear) continue;
        placed.push_back({mark.text, x, baseline, size, false, mark.colour, box, {px, frame.top}});
        break;
      }
    }
    return placed;
  }

  /// Speed over each sampling interval of `t` as a step line. Intervals shorter than a
  /// nanosecond (the simulator ends a step at a capture, so some are empty or nearly so) are
  /// skipped: their finite differences are dominated by rounding.
  static Curve speed_curve(const std::vector<double>& t, const std::vector<Vec2>& path,
                           Curve stroke) {
    const double shortest = 1e-9 * std::max(1.0, std::abs(t.back()));
    for (std::size_t i = 1; i < t.size(); ++i) {
      const double dt = t[i] - t[i - 1];
      if (dt <= shortest) continue;
      const double speed = (path[i] - path[i - 1]).norm() / dt;
      stroke.points.push_back({t[i - 1], speed});
      stroke.points.push_back({t[i], speed});
    }
    return stroke;
  }

  static Curve distance_curve(const std::vector<double>& t, const std::vector<Vec2>& path,
                              Curve stroke) {
    double travelled = 0;
    stroke.points.push_back({t[0], 0});
    for (std::size_t i = 1; i < t.size(); ++i) {
      travelled += (path[i] - path[i - 1]).norm();
      stroke.points.push_back({t[i], travelled});
    }
    return stroke;
  }

  std::vector<LegendEntry> legend() const {
    if (game_) return game_legend();
    std::vector<LegendEntry> entries;
    // With a run's extras beside them, the plain curves need saying what they are.
    const bool series = !series_.empty();
    const std::string whose = series && planned_ ? " (true, flown)"
                              : series           ? " (true)"
                              : planned_         ? " (flown)"
                                                 : "";
    for (std::size_t i = 0; i < players_.size(); ++i) {
      const Curve stroke = curve(i);
      entries.emplace_back(LegendEntry::Symbol::line, stroke.colour,
                           (i == 0 ? "pursuer P" : "evader " + stroke.name) + whose, stroke.line);
    }
    if (series)
      for (std::size_t i = 0; i < players_.size(); ++i) {
        const Curve stroke = extra_curve(i, "Kalman estimate", kEstimateLine);
        entries.emplace_back(LegendEntry::Symbol::line, stroke.colour, stroke.name + " (speed)",
                             stroke.line);
      }
    if (planned_)
      for (std::size_t i = 0; i < players_.size(); ++i) {
        const Curve stroke = extra_curve(i, "planned", kPlannedLine);
        entries.emplace_back(LegendEntry::Symbol::line, stroke.colour,
                             stroke.name + " (model, distance)", stroke.line);
      }
    if (!turns_.empty())
      entries.emplace_back(LegendEntry::Symbol::patch, kTurnBand, "P turning on the spot");
    add_time_mark_entries(entries);
    return entries;
  }

  /// The capture and escape time lines, each once, when any is drawn.
  void add_time_mark_entries(std::vector<LegendEntry>& entries) const {
    const auto has = [&](Rgb colour) {
      return std::any_of(marks_.begin(), marks_.end(), [&](const Mark& m) {
        return m.colour.r == colour.r && m.colour.g == colour.g && m.colour.b == colour.b;
      });
    };
    if (has(kCaptureLine))
      entries.emplace_back(LegendEntry::Symbol::line, kCaptureLine, "capture time", kMarkerLine);
    if (has(kEscapeLine))
      entries.emplace_back(LegendEntry::Symbol::line, kEscapeLine, "escape time", kMarkerLine);
  }

  std::vector<LegendEntry> game_legend() const {
    std::vector<LegendEntry> entries;
    const std::size_t evaders = players_.size() - 1;
    if (evaders > kLegendEvaders) {
      // A row per evader would leave no room for the charts: one for them all.
      LegendEntry all{LegendEntry::Symbol::dots, evader_colour(0),
                      "evaders E0 to " + evader_name(evaders - 1) + ", a colour and dash each"};
      for (std::size_t e = 0; e < evaders; ++e) all.colours.push_back(evader_colour(e));
      entries.push_back(std::move(all));
    }
    for (std::size_t i = 1; i < players_.size() && evaders <= kLegendEvaders; ++i) {
      const Curve stroke = curve(i);
      entries.emplace_back(LegendEntry::Symbol::line, stroke.colour, "evader " + stroke.name,
                           stroke.line);
    }
    if (!captures_.empty())
      entries.emplace_back(LegendEntry::Symbol::cross, kInk, "capture (distance to safe house)");
    if (!escapes_.empty())
      entries.emplace_back(LegendEntry::Symbol::escape, Rgb{0.6, 0.6, 0.6}, "escape");
    add_time_mark_entries(entries);
    return entries;
  }

  static constexpr std::size_t kLegendEvaders = 12;  ///< beyond, one legend row for them all
  bool game_ = false;  ///< a model's game, drawn as distances; a run as speed and distance
  SafeHouse safe_;
  std::vector<CaptureEvent> captures_;
  std::vector<std::size_t> escapes_;  ///< the evaders that escape
  std::vector<double> ends_;          ///< when each evader leaves the game
  std::vector<double> t_;
  std::vector<std::vector<Vec2>> players_;        // the pursuer, then the evaders
  std::vector<Mark> marks_;                       // by time
  std::vector<ClosedLoopSample> series_;          // a closed-loop run's controller view, or none
  std::optional<Trajectory> planned_;             // a closed-loop run's plan, replayed by its model
  std::vector<std::pair<double, double>> turns_;  // the pursuer's stationary turns
  std::string summary_;
  Style style_;
};

}  // namespace

std::unique_ptr<Figure> make_convergence_figure(const nlohmann::json& result,
                                                const FigureOptions& options) {
  return std::make_unique<ConvergenceFigure>(result, options);
}

std::unique_ptr<Figure> make_timeseries_figure(const nlohmann::json& result,
                                               const FigureOptions& options) {
  return std::make_unique<TimeseriesFigure>(result, options);
}

}  // namespace sentinel::plot
