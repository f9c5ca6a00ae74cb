// Figures of Sentinel results (Cairo: SVG, PNG or PDF, chosen by the file's extension) and the
// self-contained HTML viewer that replays a chase in a browser.
//
// Every function here reads the JSON documents Sentinel writes (docs/json.md). A field that a
// figure needs but the JSON lacks, or holds in the wrong shape, is an InputError naming the
// field (e.g. "tree", "snapshots[1].trajectory.t"); nothing is written then. Figures are written
// atomically: drawn into a temporary file beside the target, then renamed into place.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "sentinel/geometry.hpp"

namespace sentinel {

/// What a figure shows (the thesis figure it imitates in brackets).
enum class FigureKind {
  plan,         ///< arena, safe house, every trajectory, captures and escapes (Fig. 5.3)
  tree,         ///< the plan over its random tree, nodes coloured by capture set (Fig. 5.5)
  progression,  ///< a row of tree panels, one per entry of "snapshots" (Fig. 5.2, 5.5)
  comparison,   ///< two results on one map: the first solid, the second dashed (Fig. 5.3)
  convergence,  ///< best value against nodes and against time, from "progress"
  /// against time: for a closed-loop run every robot's speed and distance travelled (Fig. 6.5);
  /// for a model's game (plan, value, ...) each evader's distance from the pursuer and to the
  /// safe house, to its capture or escape (its speeds are constant there)
  timeseries,
  feasibility,  ///< a map's heat map of capture distance over the starts tried (thesis §7.2)
};

/// "plan", "tree", ... as callers spell them.
std::string_view figure_kind_name(FigureKind kind);
/// Every kind's name, in declaration order (for help texts and option checks).
std::vector<std::string> figure_kind_names();
/// The kind named `name`; InputError(field, name, "must be one of ...") otherwise. `field` is
/// the caller's name for the choice (a command's option, a function's argument).
FigureKind parse_figure_kind(const std::string& name, const std::string& field);
/// The figure a result is best shown as: feasibility for a map, tree when it carries "tree",
/// else plan (a closed-loop run's too: `sentinel run --figure` draws the same).
FigureKind default_figure_kind(const nlohmann::json& result);

struct FigureOptions {
  FigureKind kind = FigureKind::plan;
  /// Size of the image: pixels for PNG, points for SVG and PDF. 0 picks the kind's own size
  /// (800 × 800 for the maps, one 400-wide panel per snapshot for progression, 1000 × 460 for
  /// convergence, 900 × 720 for timeseries).
  int width = 0;
  int height = 0;
  /// The second result of a comparison figure (required for it, ignored by the others).
  const nlohmann::json* compare = nullptr;
  /// Legend names of the two results of a comparison; empty: "planner" and "collocation".
  std::string label, compare_label;
  /// Names the output path in error messages: the caller's name for it (its option, its argument).
  std::string output_field = "output";
};

/// Draws `result` as `options.kind` into `path` (.svg, .png or .pdf, any letter case).
/// Throws InputError for a bad extension (naming `path` and the allowed ones), a field the
/// kind needs and the JSON lacks, a size out of range, or a path that cannot be written.
void render_figure(const nlohmann::json& result, const std::string& path,
                   const FigureOptions& options);

/// Where the arena of a map figure (plan, tree, comparison, progression) lands in the image,
/// so that callers and tests can find a world point's pixel. Image coordinates have their
/// origin at the top-left corner and y pointing down; world coordinates are metres.
struct FigureLayout {
  double image_width = 0, image_height = 0;  ///< whole image
  double arena_left = 0, arena_top = 0;      ///< image position of the world point (0, H)
  double pixels_per_metre = 1;
  double arena_width = 0, arena_height = 0;  ///< W, H in metres

  /// The image position of world point `world`.
  Vec2 to_image(const Vec2& world) const {
    return {arena_left + pixels_per_metre * world.x(),
            arena_top + pixels_per_metre * (arena_height - world.y())};
  }
  /// The world point drawn at image position `image`.
  Vec2 to_world(const Vec2& image) const {
    return {(image.x() - arena_left) / pixels_per_metre,
            arena_height - (image.y() - arena_top) / pixels_per_metre};
  }
};

/// The layout `render_figure` uses for `result` and `options`; `panel` selects a panel of a
/// progression figure (0 for the other map kinds). InputError for the chart kinds
/// (convergence, timeseries), which have no arena, and for a panel that does not exist.
FigureLayout figure_layout(const nlohmann::json& result, const FigureOptions& options,
                           std::size_t panel = 0);

/// One self-contained HTML page (no network access, no external scripts or fonts) that
/// replays `result` on a canvas: play/pause, a time slider and a playback speed, and, when
/// the result has a tree (or snapshots), a slider that grows the tree node by node. Opening it
/// with the URL fragment `#selftest` makes it exercise its own controls and write
/// "SELFTEST: pass" or "SELFTEST: fail ..." into the element #selftest; every script error is
/// recorded in #errors (attribute data-error-count). InputError when `result` lacks the
/// scenario or the trajectory.
std::string viewer_html(const nlohmann::json& result);

}  // namespace sentinel
