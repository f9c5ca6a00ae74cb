// The map figures: plan (thesis Fig. 5.3), tree (Fig. 5.5), comparison (Fig. 5.3's solid and
// dashed lines) and progression (Fig. 5.2/5.5's panels).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <set>

#include "plot/figures.hpp"
#include "plot/painter.hpp"
#include "plot/result_view.hpp"
#include "sentinel/error.hpp"

namespace sentinel::plot {
namespace {

const Rgb kInk{0.1, 0.1, 0.1};
const Rgb kWhite{1, 1, 1};
const Rgb kBlack{0, 0, 0};

/// Colours of the capture sets present in the trees of a figure: the empty set cyan, the
/// others by increasing bitmask red, magenta, black, then the fixed palette (thesis Fig. 5.5).
/// One map for a whole figure, so that a progression's panels agree.
class CaptureSetColours {
 public:
  void add(const TreeView& tree) {
    for (const TreeNodeView& node : tree.nodes)
      if (node.captured_mask != 0) masks_.insert(node.captured_mask);
    for (const TreeNodeView& node : tree.nodes)
      if (node.captured_mask == 0) has_empty_ = true;
  }
  Rgb colour(std::uint64_t mask) const {
    if (mask == 0) return empty_capture_set_colour();
    const auto rank = static_cast<std::size_t>(std::distance(masks_.begin(), masks_.find(mask)));
    return capture_set_colour(rank);
  }
  void add_legend(std::vector<LegendEntry>& legend) const {
    if (has_empty_) legend.push_back({LegendEntry::Symbol::dot, colour(0), "tree: none captured"});
    for (std::uint64_t mask : masks_) {
      std::string label = "tree: captured ";
      bool first = true;
      for (int evader = 0; evader < 64; ++evader)
        if (mask & (std::uint64_t{1} << evader)) {
          label += (first ? "" : ", ") + evader_name(static_cast<std::size_t>(evader));
          first = false;
        }
      legend.push_back({LegendEntry::Symbol::dot, colour(mask), label});
    }
  }

 private:
  std::set<std::uint64_t> masks_;  // ordered by bitmask
  bool has_empty_ = false;
};

std::string plural(std::size_t n, const std::string& word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

std::string scenario_text(const ScenarioView& scenario) {
  return plural(scenario.evader_count(), "evader") +
         ", k = " + short_number(scenario.speed_ratio()) +
         ", r = " + short_number(scenario.capture_radius) + " m";
}

/// The plan's value as the planner ranks it: escapes first, then the closest capture.
std::string value_text(const PlanView& plan) {
  std::size_t escapes = plan.escapes.size();
  std::optional<double> distance;
  if (plan.value) {
    escapes = static_cast<std::size_t>(plan.value->escapes);
    distance = plan.value->distance;
  } else {
    for (const CaptureView& c : plan.captures)
      distance = distance ? std::min(*distance, c.distance) : c.distance;
  }
  std::string text;
  if (escapes > 0) text = plural(escapes, "escape");
  if (distance)
    text += (text.empty() ? "" : ", ") + std::string("closest capture ") +
            fixed_text(*distance, 3) + " m";
  if (text.empty()) text = "no capture";
  return text;
}

/// The largest font size not above `size` at which `text` fits `width`.
double fitted_font(cairo_t* cr, const std::string& text, double size, double width, bool bold) {
  const double natural = text_width(cr, text, size, bold);
  return natural <= width ? size : std::max(size * width / natural, 6.0);
}

/// Where the parts of one map panel go: title, arena, scale-bar row, legend.
struct MapFrame {
  FigureLayout layout;
  double title_baseline = 0;
  double subtitle_baseline = 0;  ///< a second, smaller title line
  double centre_x = 0;
  double title_width = 0;
  double scale_row_top = 0;
  double legend_top = 0, legend_left = 0, legend_width = 0;
};

struct Box {
  double left, top, width, height;
};

MapFrame frame_map(cairo_t* measure, const Box& box, double image_width, double image_height,
                   const ScenarioView& scenario, const Style& style, int title_lines,
                   const std::vector<LegendEntry>* legend) {
  MapFrame frame;
  const double margin = 1.4 * style.font();
  const double title_height = title_lines == 0   ? 0
                              : title_lines == 1 ? 2.1 * style.title_font()
                                                 : 2.1 * style.title_font() + 1.5 * style.font();
  const double scale_height = 2.6 * style.font();
  const double legend_width = box.width - 2 * margin;
  const double legend_space =
      legend ? legend_height(measure, *legend, legend_width, style) + 0.4 * style.font() : 0;
  const double free_width = std::max(box.width - 2 * margin, 10.0);
  const double free_height =
      std::max(box.height - 2 * margin - title_height - scale_height - legend_space, 10.0);
  const double ppm = std::min(free_width / scenario.width, free_height / scenario.height);
  const double arena_height = ppm * scenario.height;
  const double top = box.top + margin + std::max(0.0, (free_height - arena_height) / 2);

  FigureLayout& layout = frame.layout;
  layout.image_width = image_width;
  layout.image_height = image_height;
  layout.arena_width = scenario.width;
  layout.arena_height = scenario.height;
  layout.pixels_per_metre = ppm;
  layout.arena_left = box.left + (box.width - ppm * scenario.width) / 2;
  layout.arena_top = top + title_height;
  frame.title_baseline = top + 1.35 * style.title_font();
  frame.subtitle_baseline = frame.title_baseline + 1.55 * style.font();
  frame.centre_x = box.left + box.width / 2;
  frame.title_width = box.width - 2 * margin;
  frame.scale_row_top = layout.arena_top + arena_height + 0.5 * style.font();
  frame.legend_top = frame.scale_row_top + scale_height;
  frame.legend_left = box.left + margin;
  frame.legend_width = legend_width;
  return frame;
}

std::vector<Vec2> to_image(const FigureLayout& layout, const std::vector<Vec2>& world) {
  std::vector<Vec2> image;
  image.reserve(world.size());
  for (const Vec2& x : world) image.push_back(layout.to_image(x));
  return image;
}

/// Safe house (the disk clipped to the arena), arena outline and the dashed entry boundary.
void draw_arena(cairo_t* cr, const FigureLayout& layout, const ScenarioView& scenario,
                const Style& style) {
  const Vec2 top_left = layout.to_image({0, scenario.height});
  const double w = layout.pixels_per_metre * scenario.width;
  const double h = layout.pixels_per_metre * scenario.height;
  cairo_save(cr);
  cairo_rectangle(cr, top_left.x(), top_left.y(), w, h);
  cairo_clip(cr);
  const Vec2 centre = layout.to_image(scenario.safe_center);
  cairo_new_path(cr);
  cairo_arc(cr, centre.x(), centre.y(), scenario.safe_radius * layout.pixels_per_metre, 0,
            2 * std::numbers::pi);
  set_colour(cr, safe_house_fill());
  cairo_fill_preserve(cr);
  set_colour(cr, safe_house_edge());
  cairo_set_line_width(cr, style.line() * 0.8);
  cairo_stroke(cr);
  cairo_restore(cr);

  cairo_save(cr);
  set_colour(cr, kInk);
  cairo_set_line_width(cr, style.thin() * 1.4);
  cairo_rectangle(cr, top_left.x(), top_left.y(), w, h);
  cairo_stroke(cr);
  // Xenter: the boundary points with x ≤ W/2 (docs/model.md §1).
  const double half = scenario.width / 2;
  set_colour(cr, entry_boundary_colour());
  cairo_set_line_width(cr, style.line() * 1.6);
  set_dash(cr, 5 * style.line(), 3 * style.line());
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  stroke_polyline(
      cr, to_image(layout, {{half, scenario.height}, {0, scenario.height}, {0, 0}, {half, 0}}));
  cairo_restore(cr);
}

void draw_tree(cairo_t* cr, const FigureLayout& layout, const TreeView& tree,
               const CaptureSetColours& colours, const Style& style) {
  cairo_save(cr);
  cairo_set_line_width(cr, style.thin() * 0.9);
  set_dash(cr, 3 * style.thin(), 2.2 * style.thin());
  for (const TreeNodeView& node : tree.nodes) {
    const TreeNodeView* parent = tree.node(node.parent);
    if (!parent) continue;
    set_colour(cr, colours.colour(node.captured_mask), 0.75);
    stroke_polyline(cr, {layout.to_image(parent->position), layout.to_image(node.position)});
  }
  clear_dash(cr);
  const double dot = std::max(style.marker() * 0.42, 1.5);
  for (const TreeNodeView& node : tree.nodes) {
    const Vec2 at = layout.to_image(node.position);
    const Rgb colour = colours.colour(node.captured_mask);
    if (node.kind == "spawn") {
      draw_square_marker(cr, at, dot * 1.15, colour);
    } else {
      cairo_new_path(cr);
      cairo_arc(cr, at.x(), at.y(), dot, 0, 2 * std::numbers::pi);
      set_colour(cr, colour);
      cairo_fill(cr);
    }
  }
  cairo_restore(cr);
}

void draw_best_node(cairo_t* cr, const FigureLayout& layout, const TreeView& tree,
                    const Style& style) {
  const TreeNodeView* best = tree.node(tree.best);
  if (!best) return;
  const Vec2 at = layout.to_image(best->position);
  cairo_save(cr);
  cairo_new_path(cr);
  cairo_arc(cr, at.x(), at.y(), style.marker() * 1.2, 0, 2 * std::numbers::pi);
  set_colour(cr, kBlack);
  cairo_set_line_width(cr, style.line());
  cairo_stroke(cr);
  cairo_restore(cr);
}

void draw_paths(cairo_t* cr, const FigureLayout& layout, const PlanView& plan, const Style& style,
                bool dashed) {
  cairo_save(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, dashed ? CAIRO_LINE_CAP_BUTT : CAIRO_LINE_CAP_ROUND);
  if (dashed)
    set_dash(cr, 4 * style.line(), 2.5 * style.line());
  else
    clear_dash(cr);
  for (std::size_t e = 0; e < plan.trajectory.evaders.size(); ++e) {
    set_colour(cr, evader_colour(e));
    cairo_set_line_width(cr, style.line());
    stroke_polyline(cr, to_image(layout, plan.trajectory.evaders[e]));
  }
  // The pursuer last and a little wider: its path is the plan.
  set_colour(cr, pursuer_colour());
  cairo_set_line_width(cr, style.line() * 1.2);
  stroke_polyline(cr, to_image(layout, plan.trajectory.pursuer));
  cairo_restore(cr);
}

/// Start circles with the players' names, placed toward the arena's inside.
void draw_starts(cairo_t* cr, const FigureLayout& layout, const ScenarioView& scenario,
                 const Style& style) {
  auto mark = [&](const Vec2& world, Rgb colour, const std::string& name) {
    const Vec2 at = layout.to_image(world);
    draw_circle_marker(cr, at, style.marker(), style.line(), colour, kWhite);
    const double gap = style.marker() + 0.35 * style.font();
    const bool right = world.x() < scenario.width / 2;
    double y = at.y() + 0.36 * style.font();
    if (world.y() > scenario.height * 0.94) y = at.y() + gap + 0.8 * style.font();
    if (world.y() < scenario.height * 0.06) y = at.y() - gap;
    draw_text(cr, right ? at.x() + gap : at.x() - gap, y, name, style.font(),
              right ? Anchor::left : Anchor::right, colour, true, true);
  };
  for (std::size_t e = 0; e < scenario.evader_count(); ++e)
    mark(scenario.evader_starts[e], evader_colour(e), evader_name(e));
  mark(scenario.pursuer_start, pursuer_colour(), "P");
}

/// Where `path` (sampled at trajectory.t) is at time t, linear between samples.
Vec2 position_at(const TrajectoryView& trajectory, const std::vector<Vec2>& path, double t) {
  const auto after = std::upper_bound(trajectory.t.begin(), trajectory.t.end(), t);
  if (after == trajectory.t.begin()) return path.front();
  if (after == trajectory.t.end()) return path.back();
  const auto i = static_cast<std::size_t>(after - trajectory.t.begin());
  const double t0 = trajectory.t[i - 1], t1 = trajectory.t[i];
  const double f = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
  return path[i - 1] + f * (path[i] - path[i - 1]);
}

/// The index of the capture that sets the plan's value (the closest one), or -1.
int binding_capture(const PlanView& plan) {
  int best = -1;
  for (std::size_t i = 0; i < plan.captures.size(); ++i)
    if (best < 0 ||
        plan.captures[i].distance < plan.captures[static_cast<std::size_t>(best)].distance)
      best = static_cast<int>(i);
  return best;
}

/// Waypoints, escapes, and capture crosses labelled with their distance to the safe house.
/// `labels_below` puts the labels under the crosses (the second result of a comparison).
void draw_events(cairo_t* cr, const FigureLayout& layout, const PlanView& plan,
                 double capture_radius, const Style& style, Rgb cross_colour, bool labels_below) {
  // With r > 0 the pursuer catches from a distance: a dotted circle of radius r around it at
  // the capture instant shows why its path stops short of the cross.
  if (capture_radius > 0)
    for (const CaptureView& capture : plan.captures) {
      const Vec2 at =
          layout.to_image(position_at(plan.trajectory, plan.trajectory.pursuer, capture.time));
      cairo_save(cr);
      cairo_new_path(cr);
      cairo_arc(cr, at.x(), at.y(), capture_radius * layout.pixels_per_metre, 0,
                2 * std::numbers::pi);
      set_colour(cr, pursuer_colour(), 0.7);
      cairo_set_line_width(cr, style.thin());
      set_dash(cr, 1.5 * style.thin(), 2 * style.thin());
      cairo_stroke(cr);
      cairo_restore(cr);
    }
  for (const Vec2& w : plan.waypoints)
    draw_diamond_marker(cr, layout.to_image(w), style.marker() * 0.7, style.thin() * 1.4,
                        pursuer_colour());
  for (int evader : plan.escapes) {
    const std::vector<Vec2>& path = plan.trajectory.evaders[static_cast<std::size_t>(evader)];
    draw_triangle_marker(cr, layout.to_image(path.back()), style.marker() * 1.5, style.thin() * 1.3,
                         kBlack, evader_colour(static_cast<std::size_t>(evader)));
  }
  const int binding = binding_capture(plan);
  const double arm = style.marker() * 1.05;
  const Vec2 arena_top_left = layout.to_image({0, layout.arena_height});
  const Vec2 arena_bottom_right = layout.to_image({layout.arena_width, 0});
  for (std::size_t i = 0; i < plan.captures.size(); ++i) {
    const CaptureView& capture = plan.captures[i];
    const Vec2 at = layout.to_image(capture.point);
    draw_cross(cr, at, arm, style.line() * 1.2, cross_colour);
    const std::string label = fixed_text(capture.distance, 3) + " m";
    const bool bold = static_cast<int>(i) == binding;
    const double width = text_width(cr, label, style.font(), bold);
    const double gap = arm + 0.3 * style.font();
    const bool left = at.x() + gap + width > arena_bottom_right.x();
    bool below = labels_below;
    if (!below && at.y() - gap - style.font() < arena_top_left.y()) below = true;
    if (below && at.y() + gap + style.font() > arena_bottom_right.y()) below = false;
    const double y = below ? at.y() + gap + 0.8 * style.font() : at.y() - gap;
    draw_text(cr, left ? at.x() - gap : at.x() + gap, y, label, style.font(),
              left ? Anchor::right : Anchor::left, kInk, bold, true);
  }
}

/// A bar of a round length (about a quarter of the arena) with its length, and the arena's
/// size at the right.
void draw_scale_bar(cairo_t* cr, const MapFrame& frame, const Style& style, bool with_size) {
  const FigureLayout& layout = frame.layout;
  double length = 0.1;
  for (double candidate : {0.1, 0.2, 0.25, 0.5, 1.0, 2.0, 2.5, 5.0, 10.0, 20.0, 25.0, 50.0, 100.0,
                           200.0, 250.0, 500.0, 1000.0})
    if (candidate <= layout.arena_width / 4) length = candidate;
  const double x0 = layout.arena_left;
  const double x1 = x0 + length * layout.pixels_per_metre;
  const double y = frame.scale_row_top + 0.9 * style.font();
  const double tick = 0.4 * style.font();
  cairo_save(cr);
  clear_dash(cr);
  set_colour(cr, kInk);
  cairo_set_line_width(cr, style.line());
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  stroke_polyline(cr, {{x0, y - tick}, {x0, y}, {x1, y}, {x1, y - tick}});
  cairo_restore(cr);
  draw_text(cr, (x0 + x1) / 2, y + 1.2 * style.font(), short_number(length) + " m", style.font(),
            Anchor::centre, kInk);
  if (with_size)
    draw_text(cr, layout.arena_left + layout.pixels_per_metre * layout.arena_width,
              y + 1.2 * style.font(),
              "arena " + short_number(layout.arena_width) + " m × " +
                  short_number(layout.arena_height) + " m",
              style.small_font(), Anchor::right, {0.35, 0.35, 0.35});
}

void add_common_legend(std::vector<LegendEntry>& legend, const ScenarioView& scenario, bool escapes,
                       bool waypoints) {
  using Symbol = LegendEntry::Symbol;
  legend.push_back({Symbol::line, pursuer_colour(), "pursuer P"});
  for (std::size_t e = 0; e < scenario.evader_count(); ++e)
    legend.push_back({Symbol::line, evader_colour(e), "evader " + evader_name(e)});
  legend.push_back({Symbol::start, {0.3, 0.3, 0.3}, "start"});
  legend.push_back({Symbol::cross, kBlack, "capture (distance to safe house)"});
  if (escapes) legend.push_back({Symbol::escape, {0.6, 0.6, 0.6}, "escape"});
  if (waypoints) legend.push_back({Symbol::diamond, pursuer_colour(), "waypoint"});
  legend.push_back({Symbol::patch, safe_house_fill(), "safe house"});
  legend.push_back({Symbol::dashed_line, entry_boundary_colour(), "entry boundary"});
}

void add_tree_legend(std::vector<LegendEntry>& legend, const CaptureSetColours& colours,
                     const std::vector<const TreeView*>& trees) {
  colours.add_legend(legend);
  bool spawn = false, best = false;
  for (const TreeView* tree : trees) {
    for (const TreeNodeView& node : tree->nodes) spawn = spawn || node.kind == "spawn";
    best = best || tree->node(tree->best) != nullptr;
  }
  if (spawn) legend.push_back({LegendEntry::Symbol::square, {0.35, 0.35, 0.35}, "spawned node"});
  if (best) legend.push_back({LegendEntry::Symbol::ring, kBlack, "best node"});
}

/// plan, tree and comparison: one map with a title and a legend.
class MapFigure : public Figure {
 public:
  MapFigure(const nlohmann::json& result, const FigureOptions& options) : kind_(options.kind) {
    const std::string purpose = "the " + std::string(figure_kind_name(kind_)) + " figure";
    const Field root(result, "", purpose);
    scenario_ = read_scenario(root);
    plan_ = read_plan(root, scenario_, kind_ == FigureKind::tree);
    if (plan_.tree) colours_.add(*plan_.tree);
    if (kind_ == FigureKind::comparison) {
      if (!options.compare)
        throw InputError("compare", "missing",
                         "the comparison figure needs a second result (--compare OTHER.json)");
      const Field other(*options.compare, "compare", purpose);
      other_scenario_ = read_scenario(other);
      const ScenarioView& a = scenario_;
      const ScenarioView& b = *other_scenario_;
      if (a.width != b.width || a.height != b.height || a.safe_center != b.safe_center ||
          a.safe_radius != b.safe_radius)
        throw InputError("compare.scenario",
                         "arena " + short_number(b.width) + " x " + short_number(b.height),
                         "must have the first result's arena and safe house to share its map");
      other_ = read_plan(other, b, false);
      label_ = options.label.empty() ? "planner" : options.label;
      other_label_ = options.compare_label.empty() ? "collocation" : options.compare_label;
    }
    width_ = figure_size(options.width, 800, "width");
    height_ = figure_size(options.height, 800, "height");
    style_ = style_for(width_, height_);
  }

  void draw(cairo_t* cr) const override {
    paint_background(cr, width_, height_);
    const std::vector<LegendEntry> entries = legend();
    const MapFrame frame = map_frame(cr, entries);
    const FigureLayout& layout = frame.layout;
    const std::string heading = title(), subheading = subtitle();
    draw_text(cr, frame.centre_x, frame.title_baseline, heading,
              fitted_font(cr, heading, style_.title_font(), frame.title_width, true),
              Anchor::centre, kInk, true);
    draw_text(cr, frame.centre_x, frame.subtitle_baseline, subheading,
              fitted_font(cr, subheading, style_.font(), frame.title_width, false), Anchor::centre,
              {0.3, 0.3, 0.3});
    draw_arena(cr, layout, scenario_, style_);
    if (plan_.tree) draw_tree(cr, layout, *plan_.tree, colours_, style_);
    if (other_) draw_paths(cr, layout, *other_, style_, true);
    draw_paths(cr, layout, plan_, style_, false);
    draw_starts(cr, layout, scenario_, style_);
    if (plan_.tree) draw_best_node(cr, layout, *plan_.tree, style_);
    if (other_)
      draw_events(cr, layout, *other_, other_scenario_->capture_radius, style_, {0.4, 0.4, 0.4},
                  true);
    draw_events(cr, layout, plan_, scenario_.capture_radius, style_, kBlack, false);
    draw_scale_bar(cr, frame, style_, true);
    draw_legend(cr, entries, frame.legend_left, frame.legend_top, frame.legend_width, style_);
  }

  FigureLayout layout(std::size_t panel) const override {
    if (panel != 0)
      throw InputError("panel", std::to_string(panel),
                       "a " + std::string(figure_kind_name(kind_)) + " figure has one panel, 0");
    MeasureContext measure;
    return map_frame(measure.get(), legend()).layout;
  }

 private:
  MapFrame map_frame(cairo_t* measure, const std::vector<LegendEntry>& entries) const {
    return frame_map(measure, {0, 0, width_, height_}, width_, height_, scenario_, style_, 2,
                     &entries);
  }

  std::vector<LegendEntry> legend() const {
    std::vector<LegendEntry> entries;
    if (other_) {
      entries.push_back({LegendEntry::Symbol::line, kInk, label_});
      entries.push_back({LegendEntry::Symbol::dashed_line, kInk, other_label_});
    }
    const bool escapes = !plan_.escapes.empty() || (other_ && !other_->escapes.empty());
    const bool waypoints = !plan_.waypoints.empty() || (other_ && !other_->waypoints.empty());
    add_common_legend(entries, scenario_, escapes, waypoints);
    if (plan_.tree) add_tree_legend(entries, colours_, {&*plan_.tree});
    return entries;
  }

  std::string title() const {
    switch (kind_) {
      case FigureKind::tree: {
        const long nodes =
            plan_.node_count ? *plan_.node_count : static_cast<long>(plan_.tree->nodes.size());
        return "Random tree, N = " + std::to_string(nodes) + " · " + scenario_text(scenario_);
      }
      case FigureKind::comparison:
        return label_ + " (solid) vs " + other_label_ + " (dashed) · " + scenario_text(scenario_);
      default:
        return "Plan · " + scenario_text(scenario_);
    }
  }

  std::string subtitle() const {
    if (other_)
      return label_ + ": " + value_text(plan_) + " · " + other_label_ + ": " + value_text(*other_);
    return value_text(plan_);
  }

  FigureKind kind_;
  ScenarioView scenario_;
  PlanView plan_;
  std::optional<ScenarioView> other_scenario_;
  std::optional<PlanView> other_;
  std::string label_, other_label_;
  CaptureSetColours colours_;
  Style style_;
};

/// A row of tree panels, one per snapshot, titled "N = ...", with one legend under them all.
class ProgressionFigure : public Figure {
 public:
  ProgressionFigure(const nlohmann::json& result, const FigureOptions& options) {
    const Field root(result, "", "the progression figure");
    scenario_ = read_scenario(root);
    snapshots_ = read_snapshots(root, scenario_);
    for (const PlanView& snapshot : snapshots_) colours_.add(*snapshot.tree);
    const double count = static_cast<double>(snapshots_.size());
    width_ = figure_size(options.width, std::clamp(400.0 * count, 600.0, 4000.0), "width");
    height_ = figure_size(options.height, 540, "height");
    // The panels are small: size text for a panel a little larger than it really is, so that
    // it stays legible.
    style_ = style_for(1.6 * width_ / count, 1.6 * height_);
  }

  void draw(cairo_t* cr) const override {
    paint_background(cr, width_, height_);
    const std::vector<LegendEntry> entries = legend();
    const Frames frames = layout_panels(cr, entries);
    const std::string heading = "Random tree as it grows · " + scenario_text(scenario_);
    draw_text(cr, width_ / 2, frames.title_baseline, heading,
              fitted_font(cr, heading, style_.title_font(), width_ * 0.95, true), Anchor::centre,
              kInk, true);
    for (std::size_t i = 0; i < snapshots_.size(); ++i) {
      const PlanView& snapshot = snapshots_[i];
      const MapFrame& frame = frames.panels[i];
      const std::string panel_title =
          "N = " + std::to_string(*snapshot.node_count) + " · " + value_text(snapshot);
      draw_text(cr, frame.centre_x, frame.title_baseline, panel_title,
                fitted_font(cr, panel_title, style_.font(), frame.title_width, true),
                Anchor::centre, kInk, true);
      draw_arena(cr, frame.layout, scenario_, style_);
      draw_tree(cr, frame.layout, *snapshot.tree, colours_, style_);
      draw_paths(cr, frame.layout, snapshot, style_, false);
      draw_starts(cr, frame.layout, scenario_, style_);
      draw_best_node(cr, frame.layout, *snapshot.tree, style_);
      draw_events(cr, frame.layout, snapshot, scenario_.capture_radius, style_, kBlack, false);
      if (i == 0) draw_scale_bar(cr, frame, style_, false);
    }
    draw_legend(cr, entries, frames.legend_left, frames.legend_top, frames.legend_width, style_);
  }

  FigureLayout layout(std::size_t panel) const override {
    if (panel >= snapshots_.size())
      throw InputError(
          "panel", std::to_string(panel),
          "must be below the number of snapshots, " + std::to_string(snapshots_.size()));
    MeasureContext measure;
    return layout_panels(measure.get(), legend()).panels[panel].layout;
  }

 private:
  struct Frames {
    double title_baseline = 0;
    std::vector<MapFrame> panels;
    double legend_top = 0, legend_left = 0, legend_width = 0;
  };

  Frames layout_panels(cairo_t* measure, const std::vector<LegendEntry>& entries) const {
    Frames frames;
    const double margin = 1.2 * style_.font();
    const double title_height = 2.2 * style_.title_font();
    frames.legend_left = margin;
    frames.legend_width = width_ - 2 * margin;
    const double legend_space = legend_height(measure, entries, frames.legend_width, style_);
    frames.title_baseline = margin + 1.2 * style_.title_font();
    const double panels_top = margin + title_height;
    const double panels_height = std::max(height_ - panels_top - legend_space - margin, 40.0);
    const double panel_width = width_ / static_cast<double>(snapshots_.size());
    for (std::size_t i = 0; i < snapshots_.size(); ++i)
      frames.panels.push_back(frame_map(
          measure, {panel_width * static_cast<double>(i), panels_top, panel_width, panels_height},
          width_, height_, scenario_, style_, 1, nullptr));
    frames.legend_top = panels_top + panels_height;
    return frames;
  }

  std::vector<LegendEntry> legend() const {
    std::vector<LegendEntry> entries;
    bool escapes = false, waypoints = false;
    std::vector<const TreeView*> trees;
    for (const PlanView& snapshot : snapshots_) {
      escapes = escapes || !snapshot.escapes.empty();
      waypoints = waypoints || !snapshot.waypoints.empty();
      trees.push_back(&*snapshot.tree);
    }
    add_common_legend(entries, scenario_, escapes, waypoints);
    add_tree_legend(entries, colours_, trees);
    return entries;
  }

  ScenarioView scenario_;
  std::vector<PlanView> snapshots_;
  CaptureSetColours colours_;
  Style style_;
};

}  // namespace

std::unique_ptr<Figure> make_map_figure(const nlohmann::json& result,
                                        const FigureOptions& options) {
  return std::make_unique<MapFigure>(result, options);
}

std::unique_ptr<Figure> make_progression_figure(const nlohmann::json& result,
                                                const FigureOptions& options) {
  return std::make_unique<ProgressionFigure>(result, options);
}

}  // namespace sentinel::plot
