// Drawing helpers over Cairo shared by every figure: colours, text, markers, the legend and
// chart axes. Sizes are in image units (pixels for PNG, points for SVG/PDF) scaled by
// Style::unit so that a figure keeps its proportions at any size.
#pragma once

#include <cairo.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sentinel/geometry.hpp"

namespace sentinel::plot {

struct Rgb {
  double r = 0, g = 0, b = 0;
};

/// Text, axes and outlines: near-black, softer than pure black on a white page.
inline constexpr Rgb kInk{0.1, 0.1, 0.1};
inline constexpr Rgb kWhite{1, 1, 1};

/// Parses "#rrggbb" (the palettes below are written that way to match the viewer's CSS).
Rgb hex_colour(const char* hex);

Rgb pursuer_colour();
/// Evader i's colour: a fixed palette that avoids the tree's cyan, red, magenta and black.
Rgb evader_colour(std::size_t evader);
/// Colour of the rank-th non-empty capture set (ordered by bitmask): red, magenta, black, then
/// a fixed palette. The empty set is cyan (empty_capture_set_colour).
Rgb capture_set_colour(std::size_t rank);
Rgb empty_capture_set_colour();
Rgb safe_house_fill();
Rgb safe_house_edge();
Rgb entry_boundary_colour();

/// How a line is stroked, in units of Style::line() so that it scales with the figure: the
/// width, and the dash pattern's on/off lengths (empty: solid). Curves and their legend
/// symbols share one LineStyle, so that the legend shows the very line drawn.
struct LineStyle {
  double width = 1;
  std::vector<double> dash;
};
inline bool operator==(const LineStyle& a, const LineStyle& b) {
  return a.width == b.width && a.dash == b.dash;
}
inline bool operator!=(const LineStyle& a, const LineStyle& b) {
  return !(a == b);
}

/// Evader i's dash pattern in the charts, where evaders running at one speed draw coinciding
/// curves that colour alone cannot tell apart. Each index below the palette size gets its own
/// pattern; past it the pattern is shifted, so that (colour, dash) stays unique per evader.
std::vector<double> evader_dash(std::size_t evader);

/// "E0", "E1", ...: an evader's name in every figure.
std::string evader_name(std::size_t evader);

void set_colour(cairo_t* cr, Rgb colour, double alpha = 1.0);
/// Fills the whole image white (SVG and PDF surfaces start transparent).
void paint_background(cairo_t* cr, double width, double height);

/// A rectangle in image coordinates (y down).
struct ImageBox {
  double left = 0, top = 0, right = 0, bottom = 0;
  /// True when the two share interior points (touching edges do not count).
  bool overlaps(const ImageBox& other) const {
    return left < other.right && other.left < right && top < other.bottom && other.top < bottom;
  }
  bool inside(const ImageBox& other) const {
    return left >= other.left && right <= other.right && top >= other.top && bottom <= other.bottom;
  }
};

/// Line widths, font and marker sizes for one figure or panel.
struct Style {
  double unit = 1.0;  ///< 1 for an 800-unit figure
  double font() const { return clamp_min(13.0 * unit, 8.0); }
  double small_font() const { return clamp_min(11.0 * unit, 7.0); }
  double title_font() const { return clamp_min(16.0 * unit, 9.0); }
  double line() const { return clamp_min(2.0 * unit, 1.0); }
  double thin() const { return clamp_min(1.0 * unit, 0.5); }
  double marker() const { return clamp_min(6.0 * unit, 3.0); }

 private:
  static double clamp_min(double x, double low) { return x < low ? low : x; }
};

/// The style whose unit fits a box of the given size (800 × 800 → 1).
Style style_for(double width, double height);

/// Sets the sans-serif face and the size; metrics are unhinted so that layout is the same on
/// every surface type.
void use_font(cairo_t* cr, double size, bool bold = false);
double text_width(cairo_t* cr, const std::string& text, double size, bool bold = false);
/// The box that `text` covers when drawn left-anchored at (x, baseline) with a halo: its ink
/// grown by the halo's half width. Label placement keeps these boxes apart.
ImageBox text_box(cairo_t* cr, double x, double baseline, const std::string& text, double size,
                  bool bold = false);

enum class Anchor { left, centre, right };
/// Draws text with its baseline's anchor point at (x, y); a white halo keeps it legible over
/// lines when `halo`.
void draw_text(cairo_t* cr, double x, double y, const std::string& text, double size, Anchor anchor,
               Rgb colour, bool bold = false, bool halo = false);
/// Text rotated 90° counter-clockwise, centred on (x, y) (a chart's y-axis label).
void draw_vertical_text(cairo_t* cr, double x, double y, const std::string& text, double size,
                        Rgb colour);

void stroke_polyline(cairo_t* cr, const std::vector<Vec2>& points);
void draw_cross(cairo_t* cr, Vec2 at, double arm, double width, Rgb colour);
void draw_circle_marker(cairo_t* cr, Vec2 at, double radius, double width, Rgb edge, Rgb fill);
void draw_triangle_marker(cairo_t* cr, Vec2 at, double size, double width, Rgb edge, Rgb fill);
void draw_square_marker(cairo_t* cr, Vec2 at, double size, Rgb fill);
void draw_diamond_marker(cairo_t* cr, Vec2 at, double size, double width, Rgb edge);
/// An arrow from `at` along the image direction `direction` (a unit vector), `length` pixels
/// long with a filled head: a vehicle's heading (docs/model.md §7).
void draw_heading_arrow(cairo_t* cr, Vec2 at, Vec2 direction, double length, double width,
                        Rgb colour);
void set_dash(cairo_t* cr, double on, double off);
void clear_dash(cairo_t* cr);
/// Sets the width and dash of `line` scaled by `style` (an empty dash clears it).
void set_line_style(cairo_t* cr, const LineStyle& line, const Style& style);

/// A legend row: a small symbol and its label.
struct LegendEntry {
  enum class Symbol {
    line,             ///< a line in `colour` stroked as `line` (solid by default)
    dashed_line,      ///< the same, with a short dash when `line` has none
    cross,            ///< capture cross
    start,            ///< hollow circle
    escape,           ///< triangle
    dot,              ///< tree node
    square,           ///< spawned tree node
    ring,             ///< best node
    diamond,          ///< waypoint
    patch,            ///< filled area (safe house)
    hollow_triangle,  ///< a chart point with escapes
    dotted_ring,      ///< the capture radius drawn around the pursuer
    cell,             ///< a map cell's colour, outlined so that a white one shows
    dots,             ///< a row of tree nodes, one in each of `colours`
    arrow,            ///< a vehicle's heading
  };
  LegendEntry(Symbol symbol, Rgb colour, std::string label, LineStyle line = {})
      : symbol(symbol), colour(colour), label(std::move(label)), line(std::move(line)) {}
  Symbol symbol;
  Rgb colour;
  std::string label;
  LineStyle line;            ///< for the line symbols: the stroke of the curve the entry stands for
  std::vector<Rgb> colours;  ///< for dots: the colours it stands for (the first few are shown)
};

/// Lays the entries out in rows within `width`: returns the height they take.
double legend_height(cairo_t* cr, const std::vector<LegendEntry>& entries, double width,
                     const Style& style);
/// Draws the legend with its top-left corner at (x, y), rows filling `width`, each row centred.
void draw_legend(cairo_t* cr, const std::vector<LegendEntry>& entries, double x, double y,
                 double width, const Style& style);

/// A chart's plotting box and its data ranges.
struct ChartFrame {
  double left = 0, top = 0, width = 0, height = 0;  ///< the plotting box, image units
  double x_low = 0, x_high = 1, y_low = 0, y_high = 1;

  Vec2 to_image(double x, double y) const {
    return {left + (x - x_low) / (x_high - x_low) * width,
            top + height - (y - y_low) / (y_high - y_low) * height};
  }
};

/// Rounds a range outwards to "nice" tick values (1, 2, 2.5, 5 × 10^k) and widens an empty
/// one, so that the axes start and end on a labelled tick.
void nice_range(double& low, double& high);
/// The tick values of [low, high] (about `target` of them).
std::vector<double> nice_ticks(double low, double high, int target = 6);
/// Ticks from 0 up to at least `top` in steps of 1, 2 or 5 × 10^k (about `target` of them), the
/// last one at or above `top`: a colour bar's, whose every label then has as many decimals.
std::vector<double> round_ticks_from_zero(double top, int target = 5);
/// Draws the box, grid, ticks, tick labels, axis labels and the panel title.
void draw_chart_axes(cairo_t* cr, const ChartFrame& frame, const std::string& x_label,
                     const std::string& y_label, const std::string& title, const Style& style);

/// A number with `decimals` digits after the point, trailing zeros kept ("0.527").
std::string fixed_text(double value, int decimals);
/// A tick label: the shortest text that tells neighbouring ticks apart ("0.25", "100").
std::string tick_text(double value, double step);

}  // namespace sentinel::plot
