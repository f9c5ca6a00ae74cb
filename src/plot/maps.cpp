// The map figures: plan (thesis Fig. 5.3; for a closed-loop run the flown paths over the
// planned ones, as Figs. 6.4/6.6 draw experiment thick and simulation thin), tree (Fig. 5.5),
// comparison (Fig. 5.3's solid and dashed lines) and progression (Fig. 5.2/5.5's panels).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <set>

#include "figures.hpp"
#include "painter.hpp"
#include "sentinel/closed_loop.hpp"
#include "sentinel/error.hpp"
#include "sentinel/planner.hpp"

namespace sentinel::plot {
namespace {

const Rgb kBlack{0, 0, 0};

/// One plan as a map draws it, made of what the library read: the game flown (the result's
/// own, a snapshot's, or a closed-loop run's plan as its model replays it), the pursuer's
/// waypoints, and the tree with its size when the plan kept one.
struct MapPlan {
  Flight flight;
  std::vector<Vec2> waypoints;
  /// A vehicle's start and the poses of its legs, drawn as heading arrows; empty for a point.
  std::vector<Pose> headings;
  std::optional<PlanTree> tree;
  std::optional<std::size_t> nodes;            ///< stats.nodes
  std::optional<std::size_t> requested_nodes;  ///< a snapshot's: the count it was asked at
};

/// The waypoints worth a marker: a collocation path's are its mesh nodes (some sixty, crowded
/// where the mesh was refined), which the drawn path already shows, so it has none.
std::vector<Vec2> marked_waypoints(const Result& result) {
  if (result.method == "collocation") return {};
  return all_waypoints(result.legs);
}

MapPlan map_plan(ResultDocument& document) {
  std::vector<Vec2> waypoints = marked_waypoints(document.result);
  std::vector<Pose> headings;
  if (document.scenario && document.scenario->pursuer.is_vehicle()) {
    headings.push_back({document.scenario->pursuer.position, *document.scenario->pursuer.heading});
    for (const PursuerLeg& leg : document.result.legs)
      for (std::size_t k = 0; k < leg.waypoints.size() && k < leg.headings.size(); ++k)
        headings.push_back({leg.waypoints[k], leg.headings[k]});
  }
  return {std::move(document.result.flight), std::move(waypoints), std::move(headings), {}, {}, {}};
}

/// A heading arrow's image direction (the image's y axis points down).
Vec2 image_direction(const FigureLayout& layout, const Pose& pose) {
  const Vec2 a = layout.to_image(pose.position);
  const Vec2 b =
      layout.to_image(pose.position + Vec2(std::cos(pose.heading), std::sin(pose.heading)));
  return (b - a).normalized();
}

/// What a result is, as a map's title names it: by the kind of document and, for an
/// optimisation, by the method whose path it reports (it keeps the plan or the policy when
/// no solution beats them).
std::string result_name(const std::string& kind, const std::string& method) {
  if (kind == "optimization") {
    if (method == "collocation") return "Optimised by collocation";
    if (method == "tree") return "Optimisation kept the tree plan";
    if (method == "policy") return "Optimisation fell back on the one-by-one policy";
    return "Optimisation";
  }
  if (kind == "value") return "One-by-one policy";
  if (kind == "simulation") return "Simulated path";
  if (kind == "run") return "Closed-loop run";
  return "Plan";
}

MapPlan map_plan(PlanRecord& record) {
  MapPlan plan = map_plan(record.document);
  plan.tree = std::move(record.tree);
  plan.nodes = record.nodes;
  plan.requested_nodes = record.requested_nodes;
  return plan;
}

/// The node `id` of `tree` (its ids are its indices), or nullptr (-1: no node).
const PlanTree::Node* tree_node(const PlanTree& tree, int id) {
  return id >= 0 && static_cast<std::size_t>(id) < tree.nodes.size()
             ? &tree.nodes[static_cast<std::size_t>(id)]
             : nullptr;
}

/// A capture set as a bitmask: the order the colours are given in (a scenario has at most 64
/// evaders, docs/model.md §1).
std::uint64_t capture_mask(const EvaderSet& captured) {
  std::uint64_t mask = 0;
  for (int evader : captured.indices()) mask |= std::uint64_t{1} << evader;
  return mask;
}

/// The strokes of the map's lines, shared by draw_paths, draw_arena and the legend.
const LineStyle kPursuerPath{1.2, {}};
const LineStyle kEvaderPath{1.0, {}};
const LineStyle kComparedPath{1.0, {4, 2.5}};  // the second result of a comparison
// A closed-loop run's plan as its own model replays it, thin and dashed under the flown paths:
// thesis Figs. 6.4 and 6.6 draw the experiment thick and the simulation thin.
const LineStyle kPlannedPath{0.6, {3, 2}};
const LineStyle kEntryBoundary{1.6, {5, 3}};

// Marker sizes, shared by the drawing and by label placement's marker boxes.
double cross_arm(const Style& style) {
  return style.marker() * 1.05;
}
double cross_width(const Style& style) {
  return style.line() * 1.2;
}
double best_ring_radius(const Style& style) {
  return style.marker() * 1.2;
}

/// Colours of the capture sets present in the trees of a figure: the empty set cyan, the
/// others by increasing bitmask red, magenta, black, then the fixed palette (thesis Fig. 5.5).
/// One map for a whole figure, so that a progression's panels agree.
class CaptureSetColours {
 public:
  void add(const PlanTree& tree) {
    for (const PlanTree::Node& node : tree.nodes)
      if (const std::uint64_t mask = capture_mask(node.captured); mask != 0) masks_.insert(mask);
    for (const PlanTree::Node& node : tree.nodes)
      if (node.captured.empty()) has_empty_ = true;
  }
  Rgb colour(std::uint64_t mask) const {
    if (mask == 0) return empty_capture_set_colour();
    const auto rank = static_cast<std::size_t>(std::distance(masks_.begin(), masks_.find(mask)));
    return capture_set_colour(rank);
  }
  /// At most two rows however many capture sets there are (2^n − 1 with n evaders): the
  /// nodes before any capture, and the subtrees after one, a colour per capture set. Which
  /// set a colour stands for shows on the map, where each subtree grows from its capture.
  void add_legend(std::vector<LegendEntry>& legend) const {
    if (has_empty_) legend.push_back({LegendEntry::Symbol::dot, colour(0), "tree: none captured"});
    if (masks_.empty()) return;
    LegendEntry subtrees{LegendEntry::Symbol::dots, colour(*masks_.begin()),
                         masks_.size() == 1 ? "tree: captured " + members(*masks_.begin())
                                            : "tree: some captured (a colour per set)"};
    for (std::uint64_t mask : masks_) subtrees.colours.push_back(colour(mask));
    legend.push_back(std::move(subtrees));
  }

 private:
  static std::string members(std::uint64_t mask) {
    std::string text;
    for (int evader = 0; evader < 64; ++evader)
      if (mask & (std::uint64_t{1} << evader))
        text += (text.empty() ? "" : ", ") + evader_name(static_cast<std::size_t>(evader));
    return text;
  }

  std::set<std::uint64_t> masks_;  // ordered by bitmask
  bool has_empty_ = false;
};

std::string plural(std::size_t n, const std::string& word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

std::string scenario_text(const Scenario& scenario) {
  return plural(scenario.evader_count(), "evader") +
         ", k = " + short_number(scenario.speed_ratio()) +
         ", r = " + short_number(scenario.pursuer.capture_radius) + " m";
}

/// The plan's value as the planner ranks it: escapes first, then the closest capture.
std::string value_text(const MapPlan& plan) {
  const Outcome& value = plan.flight.value;
  std::string text;
  if (value.escapes > 0) text = plural(static_cast<std::size_t>(value.escapes), "escape");
  if (std::isfinite(value.distance))  // +∞: nobody captured
    text += (text.empty() ? "" : ", ") + std::string("closest capture ") +
            fixed_text(value.distance, 3) + " m";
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
  /// The room the arena could fill (it fills one side of it, keeping its shape): what a
  /// figure's size is fitted to.
  double free_width = 0, free_height = 0;
};

struct Box {
  double left, top, width, height;
};

MapFrame frame_map(cairo_t* measure, const Box& box, double image_width, double image_height,
                   const Scenario& scenario, const Style& style, int title_lines,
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
  const Arena& arena = scenario.arena;
  const double ppm = std::min(free_width / arena.width, free_height / arena.height);
  const double arena_height = ppm * arena.height;
  const double top = box.top + margin + std::max(0.0, (free_height - arena_height) / 2);

  FigureLayout& layout = frame.layout;
  layout.image_width = image_width;
  layout.image_height = image_height;
  layout.arena_width = arena.width;
  layout.arena_height = arena.height;
  layout.pixels_per_metre = ppm;
  layout.arena_left = box.left + (box.width - ppm * arena.width) / 2;
  layout.arena_top = top + title_height;
  frame.title_baseline = top + 1.35 * style.title_font();
  frame.subtitle_baseline = frame.title_baseline + 1.55 * style.font();
  frame.centre_x = box.left + box.width / 2;
  frame.title_width = box.width - 2 * margin;
  frame.scale_row_top = layout.arena_top + arena_height + 0.5 * style.font();
  frame.legend_top = frame.scale_row_top + scale_height;
  frame.legend_left = box.left + margin;
  frame.legend_width = legend_width;
  frame.free_width = free_width;
  frame.free_height = free_height;
  return frame;
}

/// The height that a map frame `width` wide (height `height` so far) needs so that the arena
/// fills its width: the current height plus what the arena lacks, or less what it leaves.
double height_fitting_width(const MapFrame& frame, double height) {
  const double ppm = frame.free_width / frame.layout.arena_width;
  return height + ppm * frame.layout.arena_height - frame.free_height;
}
/// The same the other way round: the width at which the arena fills the frame's height.
double width_fitting_height(const MapFrame& frame, double width) {
  const double ppm = frame.free_height / frame.layout.arena_height;
  return width + ppm * frame.layout.arena_width - frame.free_width;
}

std::vector<Vec2> to_image(const FigureLayout& layout, const std::vector<Vec2>& world) {
  std::vector<Vec2> image;
  image.reserve(world.size());
  for (const Vec2& x : world) image.push_back(layout.to_image(x));
  return image;
}

/// Safe house (the disk clipped to the arena), arena outline and the dashed entry boundary.
void draw_arena(cairo_t* cr, const FigureLayout& layout, const Scenario& scenario,
                const Style& style) {
  const Arena& arena = scenario.arena;
  const Vec2 top_left = layout.to_image({0, arena.height});
  const double w = layout.pixels_per_metre * arena.width;
  const double h = layout.pixels_per_metre * arena.height;
  cairo_save(cr);
  cairo_rectangle(cr, top_left.x(), top_left.y(), w, h);
  cairo_clip(cr);
  const Vec2 centre = layout.to_image(scenario.safe_house.center);
  cairo_new_path(cr);
  cairo_arc(cr, centre.x(), centre.y(), scenario.safe_house.radius * layout.pixels_per_metre, 0,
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
  const double half = arena.width / 2;
  set_colour(cr, entry_boundary_colour());
  set_line_style(cr, kEntryBoundary, style);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  stroke_polyline(cr,
                  to_image(layout, {{half, arena.height}, {0, arena.height}, {0, 0}, {half, 0}}));
  cairo_restore(cr);
}

void draw_tree(cairo_t* cr, const FigureLayout& layout, const PlanTree& tree,
               const CaptureSetColours& colours, const Style& style) {
  cairo_save(cr);
  cairo_set_line_width(cr, style.thin() * 0.9);
  set_dash(cr, 3 * style.thin(), 2.2 * style.thin());
  for (const PlanTree::Node& node : tree.nodes) {
    const PlanTree::Node* parent = tree_node(tree, node.parent);
    if (!parent) continue;
    set_colour(cr, colours.colour(capture_mask(node.captured)), 0.75);
    stroke_polyline(cr, {layout.to_image(parent->position), layout.to_image(node.position)});
  }
  clear_dash(cr);
  const double dot = std::max(style.marker() * 0.42, 1.5);
  for (const PlanTree::Node& node : tree.nodes) {
    const Vec2 at = layout.to_image(node.position);
    const Rgb colour = colours.colour(capture_mask(node.captured));
    if (node.kind == PlanTree::EdgeKind::spawn) {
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

void draw_best_node(cairo_t* cr, const FigureLayout& layout, const PlanTree& tree,
                    const Style& style) {
  const PlanTree::Node* best = tree_node(tree, tree.best);
  if (!best) return;
  const Vec2 at = layout.to_image(best->position);
  cairo_save(cr);
  cairo_new_path(cr);
  cairo_arc(cr, at.x(), at.y(), best_ring_radius(style), 0, 2 * std::numbers::pi);
  set_colour(cr, kBlack);
  cairo_set_line_width(cr, style.line());
  cairo_stroke(cr);
  cairo_restore(cr);
}

/// One plan's paths in drawing order, each player's in its colour and stroked with `evader`'s
/// dash: the evaders, then the pursuer last and `pursuer_width` wide (its path is the plan).
/// `what` follows the players' names ("P", "E0", or "P planned" with what = " planned").
std::vector<Curve> path_curves(const MapPlan& plan, const LineStyle& evader, double pursuer_width,
                               const std::string& what) {
  const Trajectory& trajectory = plan.flight.trajectory;
  std::vector<Curve> curves;
  for (std::size_t e = 0; e < trajectory.evaders.size(); ++e)
    curves.push_back({evader_name(e) + what, evader_colour(e), evader, trajectory.evaders[e]});
  curves.push_back(
      {"P" + what, pursuer_colour(), {pursuer_width, evader.dash}, trajectory.pursuer});
  return curves;
}

/// The main result's paths; a comparison's second result dashed.
std::vector<Curve> path_curves(const MapPlan& plan, bool dashed) {
  return path_curves(plan, dashed ? kComparedPath : kEvaderPath, kPursuerPath.width, "");
}

void draw_paths(cairo_t* cr, const FigureLayout& layout, const std::vector<Curve>& curves,
                const Style& style) {
  cairo_save(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const Curve& curve : curves) {
    // Round caps would fill a dash's gaps.
    cairo_set_line_cap(cr, curve.line.dash.empty() ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
    set_colour(cr, curve.colour);
    set_line_style(cr, curve.line, style);
    stroke_polyline(cr, to_image(layout, curve.points));
  }
  cairo_restore(cr);
}

/// A player's start circle and its name, placed toward the arena's inside.
struct StartMark {
  Vec2 at;  ///< image position
  Rgb colour;
  PlacedLabel name;
};

std::vector<StartMark> start_marks(cairo_t* cr, const FigureLayout& layout,
                                   const Scenario& scenario, const Style& style) {
  std::vector<StartMark> marks;
  const Arena& arena = scenario.arena;
  auto mark = [&](const Vec2& world, Rgb colour, const std::string& name) {
    const Vec2 at = layout.to_image(world);
    const double gap = style.marker() + 0.35 * style.font();
    const bool right = world.x() < arena.width / 2;
    double y = at.y() + 0.36 * style.font();
    if (world.y() > arena.height * 0.94) y = at.y() + gap + 0.8 * style.font();
    if (world.y() < arena.height * 0.06) y = at.y() - gap;
    const double width = text_width(cr, name, style.font(), true);
    const double x = right ? at.x() + gap : at.x() - gap - width;
    marks.push_back({at,
                     colour,
                     {name, x, y, style.font(), true, colour,
                      text_box(cr, x, y, name, style.font(), true), at}});
  };
  for (std::size_t e = 0; e < scenario.evader_count(); ++e)
    mark(scenario.evaders.positions[e], evader_colour(e), evader_name(e));
  mark(scenario.pursuer.position, pursuer_colour(), "P");
  return marks;
}

void draw_starts(cairo_t* cr, const FigureLayout& layout, const Scenario& scenario,
                 const Style& style) {
  for (const StartMark& mark : start_marks(cr, layout, scenario, style)) {
    draw_circle_marker(cr, mark.at, style.marker(), style.line(), mark.colour, kWhite);
    draw_text(cr, mark.name.x, mark.name.baseline, mark.name.text, mark.name.size, Anchor::left,
              mark.name.colour, true, true);
  }
}

/// Where `path` (sampled at trajectory.t) is at time t, linear between samples.
Vec2 position_at(const Trajectory& trajectory, const std::vector<Vec2>& path, double t) {
  const auto after = std::upper_bound(trajectory.t.begin(), trajectory.t.end(), t);
  if (after == trajectory.t.begin()) return path.front();
  if (after == trajectory.t.end()) return path.back();
  const auto i = static_cast<std::size_t>(after - trajectory.t.begin());
  const double t0 = trajectory.t[i - 1], t1 = trajectory.t[i];
  const double f = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
  return path[i - 1] + f * (path[i] - path[i - 1]);
}

/// The index of the capture that sets the plan's value (the closest one), or -1.
int binding_capture(const MapPlan& plan) {
  const std::vector<CaptureEvent>& captures = plan.flight.captures;
  int best = -1;
  for (std::size_t i = 0; i < captures.size(); ++i)
    if (best < 0 || captures[i].distance < captures[static_cast<std::size_t>(best)].distance)
      best = static_cast<int>(i);
  return best;
}

/// One plan's events on a map: its capture circles, waypoints, escapes and capture crosses in
/// `cross_colour`, and the crosses' labels (distance to the safe house) in `label_colour`,
/// preferably below the crosses when `labels_below` (the second result of a comparison).
struct EventLayer {
  const MapPlan* plan;
  double capture_radius;
  Rgb cross_colour, label_colour;
  bool labels_below;
};

ImageBox square_box(const Vec2& centre, double half) {
  return {centre.x() - half, centre.y() - half, centre.x() + half, centre.y() + half};
}

/// With r > 0 the pursuer catches from a distance: a dotted circle of radius r around it at the
/// capture instant shows why its path stops short of the cross.
void draw_capture_circles(cairo_t* cr, const FigureLayout& layout, const EventLayer& layer,
                          const Style& style) {
  if (!(layer.capture_radius > 0)) return;
  const Trajectory& trajectory = layer.plan->flight.trajectory;
  for (const CaptureEvent& capture : layer.plan->flight.captures) {
    const Vec2 at = layout.to_image(position_at(trajectory, trajectory.pursuer, capture.time));
    cairo_save(cr);
    cairo_new_path(cr);
    cairo_arc(cr, at.x(), at.y(), layer.capture_radius * layout.pixels_per_metre, 0,
              2 * std::numbers::pi);
    set_colour(cr, pursuer_colour(), 0.7);
    cairo_set_line_width(cr, style.thin());
    set_dash(cr, 1.5 * style.thin(), 2 * style.thin());
    cairo_stroke(cr);
    cairo_restore(cr);
  }
}

/// Waypoints, escapes and capture crosses (their labels come last, from place_capture_labels).
void draw_event_markers(cairo_t* cr, const FigureLayout& layout, const EventLayer& layer,
                        const Style& style) {
  const MapPlan& plan = *layer.plan;
  for (const Pose& pose : plan.headings)
    draw_heading_arrow(cr, layout.to_image(pose.position), image_direction(layout, pose),
                       style.marker() * 6.0, style.line(), pursuer_colour());
  for (const Vec2& w : plan.waypoints)
    draw_diamond_marker(cr, layout.to_image(w), style.marker() * 0.7, style.thin() * 1.4,
                        pursuer_colour());
  // An escape is marked where the evader's path ends.
  for (const EscapeEvent& escape : plan.flight.escape_events) {
    const auto evader = static_cast<std::size_t>(escape.evader);
    const std::vector<Vec2>& path = plan.flight.trajectory.evaders[evader];
    draw_triangle_marker(cr, layout.to_image(path.back()), style.marker() * 1.5, style.thin() * 1.3,
                         kBlack, evader_colour(evader));
  }
  for (const CaptureEvent& capture : plan.flight.captures)
    draw_cross(cr, layout.to_image(capture.point), cross_arm(style), cross_width(style),
               layer.cross_colour);
}

/// The boxes of the map's markers that labels keep clear of, so that no marker hides a label:
/// start circles and names, waypoints, escapes, capture crosses and the best node's ring.
std::vector<ImageBox> marker_boxes(cairo_t* cr, const FigureLayout& layout,
                                   const Scenario& scenario, const PlanTree* tree,
                                   const std::vector<EventLayer>& layers, const Style& style) {
  std::vector<ImageBox> boxes;
  for (const StartMark& mark : start_marks(cr, layout, scenario, style)) {
    boxes.push_back(square_box(mark.at, style.marker() + style.line() / 2));
    boxes.push_back(mark.name.box);
  }
  for (const EventLayer& layer : layers) {
    const MapPlan& plan = *layer.plan;
    for (const Vec2& w : plan.waypoints)
      boxes.push_back(square_box(layout.to_image(w), style.marker() * 0.7 + style.thin()));
    for (const Pose& pose : plan.headings)  // (the arrow's middle: it is 6 markers long)
      boxes.push_back(square_box(
          layout.to_image(pose.position) + 3.0 * style.marker() * image_direction(layout, pose),
          3.0 * style.marker()));
    for (const EscapeEvent& escape : plan.flight.escape_events)
      boxes.push_back(square_box(
          layout.to_image(
              plan.flight.trajectory.evaders[static_cast<std::size_t>(escape.evader)].back()),
          style.marker() * 1.5 + style.thin()));
    // The cross's white outline is 2.2 stroke widths wide.
    for (const CaptureEvent& capture : plan.flight.captures)
      boxes.push_back(
          square_box(layout.to_image(capture.point), cross_arm(style) + 1.1 * cross_width(style)));
  }
  if (tree)
    if (const PlanTree::Node* best = tree_node(*tree, tree->best))
      boxes.push_back(
          square_box(layout.to_image(best->position), best_ring_radius(style) + style.line() / 2));
  return boxes;
}

/// Places the capture labels of every layer (the first layer's first): each at the first spot
/// around its cross, nearest first and on the layer's preferred side, that stays inside the
/// arena and clear of the other labels and of the markers. Failing that, clear of the labels
/// inside the arena; failing that, clear of the labels anywhere, farther and farther out. So
/// labels never overlap each other, and markers hide none that has room beside its cross.
std::vector<PlacedLabel> place_capture_labels(cairo_t* cr, const FigureLayout& layout,
                                              const std::vector<EventLayer>& layers,
                                              const std::vector<ImageBox>& markers,
                                              const Style& style) {
  const Vec2 corner = layout.to_image({layout.arena_width, 0});
  const ImageBox arena{layout.arena_left, layout.arena_top, corner.x(), corner.y()};
  const double size = style.font();
  const double gap = cross_arm(style) + 0.3 * size;
  const double row = 1.2 * size;  // one more row out
  std::vector<PlacedLabel> placed;
  const auto clear_of = [](const ImageBox& box, const std::vector<ImageBox>& others) {
    return std::none_of(others.begin(), others.end(),
                        [&](const ImageBox& other) { return other.overlaps(box); });
  };
  const auto clear_of_labels = [&](const ImageBox& box) {
    return std::none_of(placed.begin(), placed.end(),
                        [&](const PlacedLabel& label) { return label.box.overlaps(box); });
  };
  for (const EventLayer& layer : layers) {
    const std::vector<CaptureEvent>& captures = layer.plan->flight.captures;
    const int binding = binding_capture(*layer.plan);
    for (std::size_t i = 0; i < captures.size(); ++i) {
      const Vec2 at = layout.to_image(captures[i].point);
      const std::string text = fixed_text(captures[i].distance, 3) + " m";
      const bool bold = static_cast<int>(i) == binding;
      const double width = text_width(cr, text, size, bold);
      const double right = at.x() + gap, left = at.x() - gap - width, centre = at.x() - width / 2;
      // The spots of ring k (x of the text's left end, baseline), in order of preference.
      const auto ring = [&](int k) {
        const double above = at.y() - gap - k * row;
        const double below = at.y() + gap + 0.8 * size + k * row;
        const double near = layer.labels_below ? below : above;
        const double far = layer.labels_below ? above : below;
        std::vector<std::pair<double, double>> spots = {
            {right, near}, {left, near}, {right, far}, {left, far}};
        if (k == 0) {
          spots.push_back({right, at.y() + 0.36 * size});
          spots.push_back({left, at.y() + 0.36 * size});
        }
        spots.push_back({centre, near});
        spots.push_back({centre, far});
        return spots;
      };
      std::optional<PlacedLabel> label;
      const auto try_spots = [&](int k, bool in_arena, bool avoid_markers) {
        for (const auto& [x, baseline] : ring(k)) {
          const ImageBox box = text_box(cr, x, baseline, text, size, bold);
          if ((in_arena && !box.inside(arena)) || (avoid_markers && !clear_of(box, markers)) ||
              !clear_of_labels(box))
            continue;
          label = PlacedLabel{text, x, baseline, size, bold, layer.label_colour, box, at};
          return true;
        }
        return false;
      };
      constexpr int kRings = 8;
      for (int k = 0; k < kRings && !label; ++k) try_spots(k, true, true);
      for (int k = 0; k < kRings && !label; ++k) try_spots(k, true, false);
      // Ends: the labels placed so far are finitely many, so some ring is clear of them all.
      for (int k = 0; !label; ++k) try_spots(k, false, false);
      placed.push_back(*label);
    }
  }
  return placed;
}

/// The labels, with a thin leader to the cross of any that had to move away from it.
void draw_capture_labels(cairo_t* cr, const std::vector<PlacedLabel>& labels, const Style& style) {
  const double near = cross_arm(style) + 1.2 * style.font();
  for (const PlacedLabel& label : labels) {
    const Vec2 nearest{std::clamp(label.anchor.x(), label.box.left, label.box.right),
                       std::clamp(label.anchor.y(), label.box.top, label.box.bottom)};
    if ((nearest - label.anchor).norm() <= near) continue;
    // From the cross's edge, so that the cross stays clean.
    const Vec2 from = label.anchor + cross_arm(style) * (nearest - label.anchor).normalized();
    cairo_save(cr);
    set_colour(cr, label.colour, 0.6);
    cairo_set_line_width(cr, style.thin());
    clear_dash(cr);
    stroke_polyline(cr, {from, nearest});
    cairo_restore(cr);
  }
  for (const PlacedLabel& label : labels)
    draw_text(cr, label.x, label.baseline, label.text, label.size, Anchor::left, label.colour,
              label.bold, true);
}

/// Everything a map panel draws over the paths: capture circles, markers, then the labels last,
/// so that no marker covers a label.
void draw_overlays(cairo_t* cr, const FigureLayout& layout, const std::vector<EventLayer>& layers,
                   const std::vector<PlacedLabel>& labels, const Style& style) {
  for (const EventLayer& layer : layers) draw_capture_circles(cr, layout, layer, style);
  // Drawn bottom layer first: the first layer (the main result) ends on top.
  for (auto layer = layers.rbegin(); layer != layers.rend(); ++layer)
    draw_event_markers(cr, layout, *layer, style);
  draw_capture_labels(cr, labels, style);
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

/// The legend's line for the capture circles drawn with radius `radius` (none when 0).
void add_capture_radius_legend(std::vector<LegendEntry>& legend, double radius,
                               const std::string& whose) {
  if (!(radius > 0)) return;
  legend.emplace_back(LegendEntry::Symbol::dotted_ring, pursuer_colour(),
                      "capture radius r = " + short_number(radius) + " m around P" + whose);
}

void add_common_legend(std::vector<LegendEntry>& legend, const Scenario& scenario, bool escapes,
                       bool waypoints) {
  using Symbol = LegendEntry::Symbol;
  legend.emplace_back(Symbol::line, pursuer_colour(), "pursuer P", kPursuerPath);
  for (std::size_t e = 0; e < scenario.evader_count(); ++e)
    legend.emplace_back(Symbol::line, evader_colour(e), "evader " + evader_name(e), kEvaderPath);
  legend.emplace_back(Symbol::start, Rgb{0.3, 0.3, 0.3}, "start");
  legend.emplace_back(Symbol::cross, kBlack, "capture (distance to safe house)");
  if (escapes) legend.emplace_back(Symbol::escape, Rgb{0.6, 0.6, 0.6}, "escape");
  if (waypoints) legend.emplace_back(Symbol::diamond, pursuer_colour(), "waypoint");
  if (scenario.pursuer.is_vehicle())
    legend.emplace_back(
        Symbol::arrow, pursuer_colour(),
        "heading (turn radius ρ = " + short_number(*scenario.pursuer.turn_radius) + " m)");
  legend.emplace_back(Symbol::patch, safe_house_fill(), "safe house");
  legend.emplace_back(Symbol::line, entry_boundary_colour(), "entry boundary", kEntryBoundary);
}

void add_tree_legend(std::vector<LegendEntry>& legend, const CaptureSetColours& colours,
                     const std::vector<const PlanTree*>& trees) {
  colours.add_legend(legend);
  bool spawn = false, best = false;
  for (const PlanTree* tree : trees) {
    for (const PlanTree::Node& node : tree->nodes)
      spawn = spawn || node.kind == PlanTree::EdgeKind::spawn;
    best = best || tree_node(*tree, tree->best) != nullptr;
  }
  if (spawn) legend.push_back({LegendEntry::Symbol::square, {0.35, 0.35, 0.35}, "spawned node"});
  if (best) legend.push_back({LegendEntry::Symbol::ring, kBlack, "best node"});
}

/// plan, tree and comparison: one map with a title and a legend.
class MapFigure : public Figure {
 public:
  MapFigure(const nlohmann::json& result, const FigureOptions& options) : kind_(options.kind) {
    const std::string purpose = "the " + std::string(figure_kind_name(kind_)) + " figure";
    const JsonField root = JsonField::root(result, "", purpose);
    const ResultNeeds game{.scenario = true, .flight = true};
    if (kind_ == FigureKind::tree) {
      PlanRecord record =
          read_checked([&] { return read_plan_record(root, {.result = game, .tree = true}); });
      scenario_ = std::move(*record.document.scenario);
      plan_ = map_plan(record);
      colours_.add(*plan_.tree);
    } else if (kind_ == FigureKind::comparison) {
      ResultDocument document = read_checked([&] { return read_result(root, game); });
      scenario_ = std::move(*document.scenario);
      plan_ = map_plan(document);
    } else {
      // Any result; a closed-loop run's plan as its model replays it is drawn under the run.
      // (A comparison already draws a second result dashed; a run's plan there would be a
      // third.)
      RunRecord run = read_checked([&] { return read_run_record(root, game); });
      name_ = result_name(run.document.kind, run.document.result.method);
      scenario_ = std::move(*run.document.scenario);
      plan_ = map_plan(run.document);
      if (run.planned) planned_ = MapPlan{std::move(*run.planned), {}, {}, {}, {}, {}};
    }
    if (kind_ == FigureKind::comparison) {
      if (!options.compare)
        throw InputError("compare", "missing",
                         "the comparison figure needs a second result to compare with");
      ResultDocument other = read_checked(
          [&] { return read_result(JsonField::root(*options.compare, "compare", purpose), game); });
      other_scenario_ = std::move(*other.scenario);
      const Scenario& a = scenario_;
      const Scenario& b = *other_scenario_;
      if (a.arena.width != b.arena.width || a.arena.height != b.arena.height ||
          a.safe_house.center != b.safe_house.center || a.safe_house.radius != b.safe_house.radius)
        throw InputError(
            "compare: scenario",
            "arena " + short_number(b.arena.width) + " x " + short_number(b.arena.height),
            "must have the first result's arena and safe house to share its map");
      other_ = map_plan(other);
      label_ = options.label.empty() ? "planner" : options.label;
      other_label_ = options.compare_label.empty() ? "collocation" : options.compare_label;
    }
    // The canvas takes the arena's shape (plus the title, scale and legend rows), so that a
    // wide arena leaves no blank band: the longer side of the arena sets which of the
    // canvas's sides is 800, or the side given alone is kept, and the other one follows.
    const SizeRule rule{[this](double width, double height) {
                          return height_fitting_width(trial_frame(width, height), height);
                        },
                        [this](double height, double width) {
                          // No narrower than half the height: the title and the legend need
                          // room, even if a tall arena then leaves some at its sides.
                          return std::max(width_fitting_height(trial_frame(width, height), width),
                                          0.5 * height);
                        }};
    std::tie(width_, height_) =
        settle_size(options, scenario_.arena.width >= scenario_.arena.height, 800, rule);
    style_ = style_for(width_, height_);
  }

  void draw(cairo_t* cr) const override {
    paint_background(cr, width_, height_);
    const std::vector<LegendEntry> entries = legend();
    const MapFrame frame = map_frame(cr, entries, width_, height_, style_);
    const FigureLayout& layout = frame.layout;
    const std::vector<EventLayer> layers = event_layers();
    const std::vector<PlacedLabel> labels = place_capture_labels(
        cr, layout, layers, marker_boxes(cr, layout, scenario_, tree(), layers, style_), style_);
    const std::string heading = title(), subheading = subtitle();
    draw_text(cr, frame.centre_x, frame.title_baseline, heading,
              fitted_font(cr, heading, style_.title_font(), frame.title_width, true),
              Anchor::centre, kInk, true);
    draw_text(cr, frame.centre_x, frame.subtitle_baseline, subheading,
              fitted_font(cr, subheading, style_.font(), frame.title_width, false), Anchor::centre,
              {0.3, 0.3, 0.3});
    draw_arena(cr, layout, scenario_, style_);
    if (plan_.tree) draw_tree(cr, layout, *plan_.tree, colours_, style_);
    draw_paths(cr, layout, curves(), style_);
    draw_starts(cr, layout, scenario_, style_);
    if (plan_.tree) draw_best_node(cr, layout, *plan_.tree, style_);
    draw_overlays(cr, layout, layers, labels, style_);
    draw_scale_bar(cr, frame, style_, true);
    draw_legend(cr, entries, frame.legend_left, frame.legend_top, frame.legend_width, style_);
  }

  FigureLayout layout(std::size_t panel) const override {
    if (panel != 0)
      throw InputError("panel", std::to_string(panel),
                       "a " + std::string(figure_kind_name(kind_)) + " figure has one panel, 0");
    MeasureContext measure;
    return map_frame(measure.get(), legend(), width_, height_, style_).layout;
  }

  FigureContent content(std::size_t panel) const override {
    const FigureLayout map = layout(panel);
    MeasureContext measure;
    FigureContent content;
    content.legend = legend();
    const std::vector<EventLayer> layers = event_layers();
    content.markers = marker_boxes(measure.get(), map, scenario_, tree(), layers, style_);
    content.labels = place_capture_labels(measure.get(), map, layers, content.markers, style_);
    content.headings = plan_.headings;
    content.curves = curves();
    content.title = title();
    return content;
  }

 private:
  /// Every path in drawing order: a run's plan lowest, then a compared result, then the main
  /// result on top.
  std::vector<Curve> curves() const {
    std::vector<Curve> all;
    const auto add = [&all](std::vector<Curve> more) {
      all.insert(all.end(), more.begin(), more.end());
    };
    if (planned_) add(path_curves(*planned_, kPlannedPath, kPlannedPath.width, " planned"));
    if (other_) add(path_curves(*other_, true));
    add(path_curves(plan_, false));
    return all;
  }

  MapFrame map_frame(cairo_t* measure, const std::vector<LegendEntry>& entries, double width,
                     double height, const Style& style) const {
    return frame_map(measure, {0, 0, width, height}, width, height, scenario_, style, 2, &entries);
  }

  /// The frame of a trial size, while the figure's size is being settled.
  MapFrame trial_frame(double width, double height) const {
    MeasureContext measure;
    return map_frame(measure.get(), legend(), width, height, style_for(width, height));
  }

  const PlanTree* tree() const { return plan_.tree ? &*plan_.tree : nullptr; }

  /// The main result's events first (its labels get the first pick of spots and its markers
  /// are drawn on top), then the compared result's, in grey with labels preferably below.
  std::vector<EventLayer> event_layers() const {
    std::vector<EventLayer> layers{{&plan_, scenario_.pursuer.capture_radius, kBlack, kInk, false}};
    if (other_)
      layers.push_back({&*other_,
                        other_scenario_->pursuer.capture_radius,
                        {0.4, 0.4, 0.4},
                        {0.33, 0.33, 0.33},
                        true});
    return layers;
  }

  std::vector<LegendEntry> legend() const {
    std::vector<LegendEntry> entries;
    if (other_) {
      entries.emplace_back(LegendEntry::Symbol::line, kInk, label_, kEvaderPath);
      entries.emplace_back(LegendEntry::Symbol::line, kInk, other_label_, kComparedPath);
    }
    if (planned_) {
      entries.emplace_back(LegendEntry::Symbol::line, kInk, "flown", kEvaderPath);
      entries.emplace_back(LegendEntry::Symbol::line, kInk, "planned (model)", kPlannedPath);
    }
    const bool escapes =
        !plan_.flight.escape_events.empty() || (other_ && !other_->flight.escape_events.empty());
    const bool waypoints = !plan_.waypoints.empty() || (other_ && !other_->waypoints.empty());
    add_common_legend(entries, scenario_, escapes, waypoints);
    // The circles are drawn around the pursuer at captures, so only a plan with captures
    // has them; a compared result with another radius gets its own line.
    const double radius = plan_.flight.captures.empty() ? 0 : scenario_.pursuer.capture_radius;
    const double other_radius =
        other_ && !other_->flight.captures.empty() ? other_scenario_->pursuer.capture_radius : 0;
    if (other_radius > 0 && other_radius != radius) {
      add_capture_radius_legend(entries, radius, " (" + label_ + ")");
      add_capture_radius_legend(entries, other_radius, " (" + other_label_ + ")");
    } else {
      add_capture_radius_legend(entries, std::max(radius, other_radius), "");
    }
    if (plan_.tree) add_tree_legend(entries, colours_, {&*plan_.tree});
    return entries;
  }

  std::string title() const {
    switch (kind_) {
      case FigureKind::tree: {
        const std::size_t nodes = plan_.nodes ? *plan_.nodes : plan_.tree->nodes.size();
        return "Random tree, N = " + std::to_string(nodes) + " · " + scenario_text(scenario_);
      }
      case FigureKind::comparison:
        return label_ + " (solid) vs " + other_label_ + " (dashed) · " + scenario_text(scenario_);
      default:
        return name_ + " · " + scenario_text(scenario_);
    }
  }

  std::string subtitle() const {
    if (other_)
      return label_ + ": " + value_text(plan_) + " · " + other_label_ + ": " + value_text(*other_);
    if (planned_) return "flown: " + value_text(plan_) + " · planned: " + value_text(*planned_);
    return value_text(plan_);
  }

  FigureKind kind_;
  Scenario scenario_;
  MapPlan plan_;
  std::optional<Scenario> other_scenario_;
  std::optional<MapPlan> other_;
  std::optional<MapPlan> planned_;  ///< a closed-loop run's plan, replayed by its model
  std::string label_, other_label_;
  std::string name_ = "Plan";  ///< what the result is, for the plan figure's title
  CaptureSetColours colours_;
  Style style_;
};

/// "N = 500 · closest capture ...". Asked for N, a snapshot holds N + 1 nodes when the N-th
/// sample spawned a capture node (the pair is never split): the title says so rather than
/// show a count nobody asked for.
std::string snapshot_title(const MapPlan& snapshot) {
  const std::size_t nodes = *snapshot.nodes;
  const std::size_t asked = snapshot.requested_nodes.value_or(nodes);
  return "N = " + std::to_string(std::min(asked, nodes)) +
         (nodes > asked ? " (+" + std::to_string(nodes - asked) + " spawned)" : "") + " · " +
         value_text(snapshot);
}

/// A row of tree panels, one per snapshot, titled "N = ...", with one legend under them all.
class ProgressionFigure : public Figure {
 public:
  ProgressionFigure(const nlohmann::json& result, const FigureOptions& options) {
    const JsonField root = JsonField::root(result, "", "the progression figure");
    // Every snapshot is read with its tree and its size (the panels' titles).
    PlanRecord record = read_checked(
        [&] { return read_plan_record(root, {.result = {.scenario = true}, .snapshots = true}); });
    scenario_ = std::move(*record.document.scenario);
    for (PlanRecord& snapshot : record.snapshots) snapshots_.push_back(map_plan(snapshot));
    for (const MapPlan& snapshot : snapshots_) colours_.add(*snapshot.tree);
    const double count = static_cast<double>(snapshots_.size());
    // Panels about 400 wide (narrower for a tall arena, down to half that, so that the row
    // stays in proportion), and a height that fits the arena's shape in them: no blank band
    // under or beside it. A side given alone is kept, and the other one follows.
    const double aspect = std::clamp(scenario_.arena.width / scenario_.arena.height, 0.5, 1.0);
    const SizeRule rule{
        [this](double width, double height) {
          return height_fitting_width(trial_panel(width, height), height);
        },
        [this, count](double height, double width) {
          const MapFrame panel = trial_panel(width, height);
          return width + count * (width_fitting_height(panel, width / count) - width / count);
        }};
    std::tie(width_, height_) =
        settle_size(options, true, std::clamp(400.0 * aspect * count, 600.0, 4000.0), rule);
    style_ = panel_style(width_, height_);
  }

  void draw(cairo_t* cr) const override {
    paint_background(cr, width_, height_);
    const std::vector<LegendEntry> entries = legend();
    const Frames frames = layout_panels(cr, entries, width_, height_, style_);
    const std::string heading = "Random tree as it grows · " + scenario_text(scenario_);
    draw_text(cr, width_ / 2, frames.title_baseline, heading,
              fitted_font(cr, heading, style_.title_font(), width_ * 0.95, true), Anchor::centre,
              kInk, true);
    for (std::size_t i = 0; i < snapshots_.size(); ++i) {
      const MapPlan& snapshot = snapshots_[i];
      const MapFrame& frame = frames.panels[i];
      const std::string panel_title = snapshot_title(snapshot);
      draw_text(cr, frame.centre_x, frame.title_baseline, panel_title,
                fitted_font(cr, panel_title, style_.font(), frame.title_width, true),
                Anchor::centre, kInk, true);
      draw_arena(cr, frame.layout, scenario_, style_);
      draw_tree(cr, frame.layout, *snapshot.tree, colours_, style_);
      draw_paths(cr, frame.layout, path_curves(snapshot, false), style_);
      draw_starts(cr, frame.layout, scenario_, style_);
      draw_best_node(cr, frame.layout, *snapshot.tree, style_);
      const std::vector<EventLayer> layers = event_layers(snapshot);
      const std::vector<PlacedLabel> labels = place_capture_labels(
          cr, frame.layout, layers,
          marker_boxes(cr, frame.layout, scenario_, &*snapshot.tree, layers, style_), style_);
      draw_overlays(cr, frame.layout, layers, labels, style_);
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
    return layout_panels(measure.get(), legend(), width_, height_, style_).panels[panel].layout;
  }

  FigureContent content(std::size_t panel) const override {
    const FigureLayout map = layout(panel);
    const MapPlan& snapshot = snapshots_[panel];
    MeasureContext measure;
    FigureContent content;
    content.title = snapshot_title(snapshot);
    content.legend = legend();
    const std::vector<EventLayer> layers = event_layers(snapshot);
    content.markers = marker_boxes(measure.get(), map, scenario_, &*snapshot.tree, layers, style_);
    content.labels = place_capture_labels(measure.get(), map, layers, content.markers, style_);
    return content;
  }

 private:
  /// The panels are small: text is sized for a panel a little larger than it really is, so
  /// that it stays legible.
  Style panel_style(double width, double height) const {
    return style_for(1.6 * width / static_cast<double>(snapshots_.size()), 1.6 * height);
  }

  /// The first panel's frame at a trial size, while the figure's size is being settled.
  MapFrame trial_panel(double width, double height) const {
    MeasureContext measure;
    return layout_panels(measure.get(), legend(), width, height, panel_style(width, height))
        .panels.front();
  }

  std::vector<EventLayer> event_layers(const MapPlan& snapshot) const {
    return {{&snapshot, scenario_.pursuer.capture_radius, kBlack, kInk, false}};
  }

  struct Frames {
    double title_baseline = 0;
    std::vector<MapFrame> panels;
    double legend_top = 0, legend_left = 0, legend_width = 0;
  };

  Frames layout_panels(cairo_t* measure, const std::vector<LegendEntry>& entries, double width,
                       double height, const Style& style) const {
    Frames frames;
    const double margin = 1.2 * style.font();
    const double title_height = 2.2 * style.title_font();
    frames.legend_left = margin;
    frames.legend_width = width - 2 * margin;
    const double legend_space = legend_height(measure, entries, frames.legend_width, style);
    frames.title_baseline = margin + 1.2 * style.title_font();
    const double panels_top = margin + title_height;
    const double panels_height = std::max(height - panels_top - legend_space - margin, 40.0);
    const double panel_width = width / static_cast<double>(snapshots_.size());
    for (std::size_t i = 0; i < snapshots_.size(); ++i)
      frames.panels.push_back(frame_map(
          measure, {panel_width * static_cast<double>(i), panels_top, panel_width, panels_height},
          width, height, scenario_, style, 1, nullptr));
    frames.legend_top = panels_top + panels_height;
    return frames;
  }

  std::vector<LegendEntry> legend() const {
    std::vector<LegendEntry> entries;
    bool escapes = false, waypoints = false;
    std::vector<const PlanTree*> trees;
    for (const MapPlan& snapshot : snapshots_) {
      escapes = escapes || !snapshot.flight.escape_events.empty();
      waypoints = waypoints || !snapshot.waypoints.empty();
      trees.push_back(&*snapshot.tree);
    }
    add_common_legend(entries, scenario_, escapes, waypoints);
    // The circles are drawn around the pursuer at captures: only when some panel has one.
    const bool captures = std::any_of(snapshots_.begin(), snapshots_.end(),
                                      [](const MapPlan& s) { return !s.flight.captures.empty(); });
    add_capture_radius_legend(entries, captures ? scenario_.pursuer.capture_radius : 0, "");
    add_tree_legend(entries, colours_, trees);
    return entries;
  }

  Scenario scenario_;
  std::vector<MapPlan> snapshots_;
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
