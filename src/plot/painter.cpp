#include "painter.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace sentinel::plot {
namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return 0;
}

// The viewer (viewer.cpp) uses the same hex strings, so that a figure and the page agree.
constexpr std::array<const char*, 8> kEvaderPalette = {"#e08a0b", "#2a9d3f", "#7d4fb8", "#8c564b",
                                                       "#8a8a1a", "#55708f", "#c06c84", "#1b7a7a"};
constexpr std::array<const char*, 11> kCaptureSetPalette = {
    "#e41a1c", "#d01cb0", "#000000",  // the thesis' subtrees 1, 2 and 3 (Fig. 5.5)
    "#ff8c00", "#228b22", "#4169e1", "#8b4513", "#808080", "#6a3d9a", "#b8860b", "#ff69b4"};

}  // namespace

Rgb hex_colour(const char* hex) {
  if (hex[0] == '#') ++hex;
  auto channel = [&](int i) {
    return (hex_digit(hex[2 * i]) * 16 + hex_digit(hex[2 * i + 1])) / 255.0;
  };
  return {channel(0), channel(1), channel(2)};
}

Rgb pursuer_colour() {
  return hex_colour("#1f5fbf");
}
Rgb evader_colour(std::size_t evader) {
  return hex_colour(kEvaderPalette[evader % kEvaderPalette.size()]);
}
std::vector<double> evader_dash(std::size_t evader) {
  // Solid, dashed, dotted, dash-dot, long dash, short dash, dash-dot-dot, long-short: as many
  // as the palette has colours, each with a period short enough to show in a legend symbol.
  static const std::array<std::vector<double>, kEvaderPalette.size()> patterns = {{
      {},
      {4, 2},
      {1, 1.6},
      {4, 1.6, 1, 1.6},
      {7, 2},
      {2, 1.6},
      {4, 1.6, 1, 1.6, 1, 1.6},
      {7, 1.6, 2, 1.6},
  }};
  // Colours repeat every palette-size evaders; shifting the pattern by one per lap keeps the
  // pair (colour, dash) unique for the first palette-size² evaders (64, the most there are).
  const std::size_t lap = evader / kEvaderPalette.size();
  return patterns[(evader + lap) % patterns.size()];
}

Rgb capture_set_colour(std::size_t rank) {
  return hex_colour(kCaptureSetPalette[rank % kCaptureSetPalette.size()]);
}
Rgb empty_capture_set_colour() {
  return hex_colour("#00bcd4");
}
Rgb safe_house_fill() {
  return hex_colour("#f6e3a1");
}
Rgb safe_house_edge() {
  return hex_colour("#b8912b");
}
Rgb entry_boundary_colour() {
  return hex_colour("#b03060");
}

std::string evader_name(std::size_t evader) {
  // Appended rather than `"E" + std::string`, which GCC 12 misreports under -Wrestrict.
  std::string name = "E";
  name += std::to_string(evader);
  return name;
}

void set_colour(cairo_t* cr, Rgb colour, double alpha) {
  cairo_set_source_rgba(cr, colour.r, colour.g, colour.b, alpha);
}

Style style_for(double width, double height) {
  Style style;
  style.unit = std::min(width, height) / 800.0;
  return style;
}

void use_font(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
}

double text_width(cairo_t* cr, const std::string& text, double size, bool bold) {
  use_font(cr, size, bold);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  return extents.x_advance;
}

ImageBox text_box(cairo_t* cr, double x, double baseline, const std::string& text, double size,
                  bool bold) {
  use_font(cr, size, bold);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  const double halo = 0.15 * size;  // half the halo's stroke width (draw_text)
  return {x + extents.x_bearing - halo, baseline + extents.y_bearing - halo,
          x + extents.x_bearing + extents.width + halo,
          baseline + extents.y_bearing + extents.height + halo};
}

void draw_text(cairo_t* cr, double x, double y, const std::string& text, double size, Anchor anchor,
               Rgb colour, bool bold, bool halo) {
  const double width = text_width(cr, text, size, bold);
  const double start = anchor == Anchor::left     ? x
                       : anchor == Anchor::centre ? x - width / 2
                                                  : x - width;
  cairo_save(cr);
  cairo_move_to(cr, start, y);
  cairo_text_path(cr, text.c_str());
  if (halo) {
    cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
    cairo_set_line_width(cr, size * 0.3);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke_preserve(cr);
  }
  set_colour(cr, colour);
  cairo_fill(cr);
  cairo_restore(cr);
}

void draw_vertical_text(cairo_t* cr, double x, double y, const std::string& text, double size,
                        Rgb colour) {
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, -std::numbers::pi / 2);
  draw_text(cr, 0, 0, text, size, Anchor::centre, colour);
  cairo_restore(cr);
}

void stroke_polyline(cairo_t* cr, const std::vector<Vec2>& points) {
  if (points.empty()) return;
  cairo_new_path(cr);
  cairo_move_to(cr, points[0].x(), points[0].y());
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x(), points[i].y());
  cairo_stroke(cr);
}

void draw_cross(cairo_t* cr, Vec2 at, double arm, double width, Rgb colour) {
  cairo_save(cr);
  clear_dash(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_new_path(cr);
  cairo_move_to(cr, at.x() - arm, at.y() - arm);
  cairo_line_to(cr, at.x() + arm, at.y() + arm);
  cairo_move_to(cr, at.x() - arm, at.y() + arm);
  cairo_line_to(cr, at.x() + arm, at.y() - arm);
  // A white outline first keeps the cross readable where it sits on a trajectory.
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_line_width(cr, width * 2.2);
  cairo_stroke_preserve(cr);
  set_colour(cr, colour);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
  cairo_restore(cr);
}

void draw_circle_marker(cairo_t* cr, Vec2 at, double radius, double width, Rgb edge, Rgb fill) {
  cairo_save(cr);
  clear_dash(cr);
  cairo_new_path(cr);
  cairo_arc(cr, at.x(), at.y(), radius, 0, 2 * std::numbers::pi);
  set_colour(cr, fill);
  cairo_fill_preserve(cr);
  set_colour(cr, edge);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
  cairo_restore(cr);
}

void draw_triangle_marker(cairo_t* cr, Vec2 at, double size, double width, Rgb edge, Rgb fill) {
  cairo_save(cr);
  clear_dash(cr);
  cairo_new_path(cr);
  cairo_move_to(cr, at.x(), at.y() - size);
  cairo_line_to(cr, at.x() + size * 0.9, at.y() + size * 0.6);
  cairo_line_to(cr, at.x() - size * 0.9, at.y() + size * 0.6);
  cairo_close_path(cr);
  set_colour(cr, fill);
  cairo_fill_preserve(cr);
  set_colour(cr, edge);
  cairo_set_line_width(cr, width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke(cr);
  cairo_restore(cr);
}

void draw_square_marker(cairo_t* cr, Vec2 at, double size, Rgb fill) {
  cairo_new_path(cr);
  cairo_rectangle(cr, at.x() - size, at.y() - size, 2 * size, 2 * size);
  set_colour(cr, fill);
  cairo_fill(cr);
}

void draw_heading_arrow(cairo_t* cr, Vec2 at, Vec2 direction, double length, double width,
                        Rgb colour) {
  const Vec2 tip = at + length * direction, side(-direction.y(), direction.x());
  const double head = 0.4 * length;
  cairo_save(cr);
  clear_dash(cr);
  set_colour(cr, colour);
  cairo_new_path(cr);
  cairo_move_to(cr, at.x(), at.y());
  cairo_line_to(cr, tip.x() - 0.5 * head * direction.x(), tip.y() - 0.5 * head * direction.y());
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
  const Vec2 base = tip - head * direction;
  cairo_move_to(cr, tip.x(), tip.y());
  cairo_line_to(cr, base.x() + 0.45 * head * side.x(), base.y() + 0.45 * head * side.y());
  cairo_line_to(cr, base.x() - 0.45 * head * side.x(), base.y() - 0.45 * head * side.y());
  cairo_close_path(cr);
  cairo_fill(cr);
  cairo_restore(cr);
}

void draw_diamond_marker(cairo_t* cr, Vec2 at, double size, double width, Rgb edge) {
  cairo_save(cr);
  clear_dash(cr);
  cairo_new_path(cr);
  cairo_move_to(cr, at.x(), at.y() - size);
  cairo_line_to(cr, at.x() + size, at.y());
  cairo_line_to(cr, at.x(), at.y() + size);
  cairo_line_to(cr, at.x() - size, at.y());
  cairo_close_path(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_fill_preserve(cr);
  set_colour(cr, edge);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
  cairo_restore(cr);
}

void set_dash(cairo_t* cr, double on, double off) {
  const double pattern[] = {on, off};
  cairo_set_dash(cr, pattern, 2, 0);
}

void clear_dash(cairo_t* cr) {
  cairo_set_dash(cr, nullptr, 0, 0);
}

void set_line_style(cairo_t* cr, const LineStyle& line, const Style& style) {
  cairo_set_line_width(cr, style.line() * line.width);
  std::vector<double> dash;
  for (double length : line.dash) dash.push_back(length * style.line());
  cairo_set_dash(cr, dash.data(), static_cast<int>(dash.size()), 0);
}

namespace {

double symbol_width(const Style& style) {
  return 2.4 * style.font();
}
double entry_width(cairo_t* cr, const LegendEntry& entry, const Style& style) {
  return symbol_width(style) + 0.4 * style.font() + text_width(cr, entry.label, style.font()) +
         1.3 * style.font();
}
double row_height(const Style& style) {
  return 1.6 * style.font();
}

/// Splits the entries into rows that fit `width`: the index of each row's first entry.
std::vector<std::size_t> legend_rows(cairo_t* cr, const std::vector<LegendEntry>& entries,
                                     double width, const Style& style) {
  std::vector<std::size_t> starts;
  double used = 0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double w = entry_width(cr, entries[i], style);
    if (starts.empty() || used + w > width) {
      starts.push_back(i);
      used = 0;
    }
    used += w;
  }
  return starts;
}

void draw_symbol(cairo_t* cr, const LegendEntry& entry, double x, double y, const Style& style) {
  using Symbol = LegendEntry::Symbol;
  const double w = symbol_width(style);
  const Vec2 mid{x + w / 2, y};
  const Rgb white{1, 1, 1};
  cairo_save(cr);
  switch (entry.symbol) {
    case Symbol::line:
    case Symbol::dashed_line: {
      // The curve's own stroke, so that the legend shows the line as it is drawn.
      LineStyle line = entry.line;
      if (entry.symbol == Symbol::dashed_line && line.dash.empty()) line.dash = {2.5, 1.5};
      set_colour(cr, entry.colour);
      set_line_style(cr, line, style);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
      stroke_polyline(cr, {{x, y}, {x + w, y}});
      break;
    }
    case Symbol::dotted_ring:
      // As drawn around the pursuer on the map (draw_events), at a legend symbol's size.
      cairo_new_path(cr);
      cairo_arc(cr, mid.x(), mid.y(), style.marker() * 1.3, 0, 2 * std::numbers::pi);
      set_colour(cr, entry.colour, 0.7);
      cairo_set_line_width(cr, style.thin());
      set_dash(cr, 1.5 * style.thin(), 2 * style.thin());
      cairo_stroke(cr);
      break;
    case Symbol::cross:
      draw_cross(cr, mid, style.marker(), style.line(), entry.colour);
      break;
    case Symbol::start:
      draw_circle_marker(cr, mid, style.marker(), style.line(), entry.colour, white);
      break;
    case Symbol::escape:
      draw_triangle_marker(cr, mid, style.marker() * 1.2, style.thin(), {0, 0, 0}, entry.colour);
      break;
    case Symbol::hollow_triangle:
      draw_triangle_marker(cr, mid, style.marker() * 1.1, style.line() * 0.75, entry.colour, white);
      break;
    case Symbol::dot:
      draw_circle_marker(cr, mid, style.marker() * 0.5, style.thin() * 0.5, entry.colour,
                         entry.colour);
      break;
    case Symbol::square:
      draw_square_marker(cr, mid, style.marker() * 0.55, entry.colour);
      break;
    case Symbol::ring:
      cairo_new_path(cr);
      cairo_arc(cr, mid.x(), mid.y(), style.marker() * 1.2, 0, 2 * std::numbers::pi);
      set_colour(cr, entry.colour);
      cairo_set_line_width(cr, style.line());
      cairo_stroke(cr);
      break;
    case Symbol::diamond:
      draw_diamond_marker(cr, mid, style.marker() * 0.8, style.thin() * 1.5, entry.colour);
      break;
    case Symbol::arrow:
      draw_heading_arrow(cr, mid - Vec2(0.35 * w, 0.0), Vec2(1.0, 0.0), 0.7 * w, style.line(),
                         entry.colour);
      break;
    case Symbol::cell:
      cairo_new_path(cr);
      cairo_rectangle(cr, x + 0.2 * w, y - 0.45 * style.font(), 0.6 * w, 0.9 * style.font());
      set_colour(cr, entry.colour);
      cairo_fill_preserve(cr);
      set_colour(cr, {0.45, 0.45, 0.45});
      cairo_set_line_width(cr, style.thin());
      cairo_stroke(cr);
      break;
    case Symbol::dots: {
      // At most four dots fit the symbol's width; they stand for the rest as well.
      const std::size_t shown = std::min<std::size_t>(entry.colours.size(), 4);
      for (std::size_t i = 0; i < shown; ++i) {
        const Vec2 at{x + w * (i + 0.5) / static_cast<double>(shown), y};
        draw_circle_marker(cr, at, style.marker() * 0.5, style.thin() * 0.5, entry.colours[i],
                           entry.colours[i]);
      }
      break;
    }
    case Symbol::patch:
      cairo_new_path(cr);
      cairo_rectangle(cr, x, y - 0.45 * style.font(), w, 0.9 * style.font());
      set_colour(cr, entry.colour);
      cairo_fill_preserve(cr);
      set_colour(cr, safe_house_edge());
      cairo_set_line_width(cr, style.thin());
      cairo_stroke(cr);
      break;
  }
  cairo_restore(cr);
}

}  // namespace

double legend_height(cairo_t* cr, const std::vector<LegendEntry>& entries, double width,
                     const Style& style) {
  if (entries.empty()) return 0;
  return legend_rows(cr, entries, width, style).size() * row_height(style);
}

void draw_legend(cairo_t* cr, const std::vector<LegendEntry>& entries, double x, double y,
                 double width, const Style& style) {
  const std::vector<std::size_t> starts = legend_rows(cr, entries, width, style);
  for (std::size_t row = 0; row < starts.size(); ++row) {
    const std::size_t end = row + 1 < starts.size() ? starts[row + 1] : entries.size();
    double row_width = 0;
    for (std::size_t i = starts[row]; i < end; ++i) row_width += entry_width(cr, entries[i], style);
    double cursor = x + std::max(0.0, (width - row_width) / 2);
    const double middle = y + (row + 0.5) * row_height(style);
    for (std::size_t i = starts[row]; i < end; ++i) {
      draw_symbol(cr, entries[i], cursor, middle, style);
      draw_text(cr, cursor + symbol_width(style) + 0.4 * style.font(), middle + 0.36 * style.font(),
                entries[i].label, style.font(), Anchor::left, {0.1, 0.1, 0.1});
      cursor += entry_width(cr, entries[i], style);
    }
  }
}

namespace {
double nice_step(double span, int target) {
  const double raw = span / std::max(target, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * magnitude >= raw * (1 - 1e-9)) return m * magnitude;
  return 10 * magnitude;
}
}  // namespace

void nice_range(double& low, double& high) {
  if (!(high > low)) {
    const double pad = low == 0 ? 1.0 : std::abs(low) * 0.1;
    low -= pad;
    high += pad;
  }
  const double step = nice_step(high - low, 6);
  low = std::floor(low / step + 1e-9) * step;
  high = std::ceil(high / step - 1e-9) * step;
}

std::vector<double> nice_ticks(double low, double high, int target) {
  std::vector<double> ticks;
  if (!(high > low)) return ticks;
  const double step = nice_step(high - low, target);
  for (double v = std::ceil(low / step - 1e-9) * step; v <= high + step * 1e-9; v += step)
    ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return ticks;
}

std::vector<double> round_ticks_from_zero(double top, int target) {
  if (!(top > 0)) top = 1;
  // Of the steps that give about `target` intervals, the one whose last tick overshoots `top`
  // least (a bar mostly empty at its end would waste its colours), then the fewest ticks.
  const double magnitude = std::pow(10.0, std::floor(std::log10(top / std::max(target, 1))));
  double best_step = 0, best_over = 0;
  int best_count = 0;
  for (double scale : {0.1, 1.0, 10.0})
    for (double m : {1.0, 2.0, 5.0}) {
      const double step = m * magnitude * scale;
      const auto count = static_cast<int>(std::ceil(top / step - 1e-9));
      if (count < std::max(target - 2, 1) || count > target + 2) continue;
      const double over = count * step - top;
      if (best_count == 0 || over < best_over - 1e-9 * top ||
          (over <= best_over + 1e-9 * top && count < best_count)) {
        best_step = step;
        best_over = over;
        best_count = count;
      }
    }
  std::vector<double> ticks;
  for (int i = 0; i <= best_count; ++i) ticks.push_back(i * best_step);
  return ticks;
}

std::string fixed_text(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string text(buffer);
  if (text.find_first_not_of("-0.") == std::string::npos && text[0] == '-') text.erase(0, 1);
  return text;
}

std::string tick_text(double value, double step) {
  int decimals = 0;
  while (decimals < 8) {
    const double scaled = step * std::pow(10.0, decimals);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) break;
    ++decimals;
  }
  return fixed_text(value, decimals);
}

void draw_chart_axes(cairo_t* cr, const ChartFrame& frame, const std::string& x_label,
                     const std::string& y_label, const std::string& title, const Style& style) {
  const Rgb ink{0.15, 0.15, 0.15};
  const std::vector<double> x_ticks = nice_ticks(frame.x_low, frame.x_high);
  const std::vector<double> y_ticks = nice_ticks(frame.y_low, frame.y_high, 5);
  const double tick = 0.45 * style.font();
  cairo_save(cr);
  clear_dash(cr);
  // Grid first, so that the data drawn later lies on top of it.
  cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
  cairo_set_line_width(cr, style.thin());
  for (double x : x_ticks) {
    const double px = frame.to_image(x, 0).x();
    stroke_polyline(cr, {{px, frame.top}, {px, frame.top + frame.height}});
  }
  for (double y : y_ticks) {
    const double py = frame.to_image(0, y).y();
    stroke_polyline(cr, {{frame.left, py}, {frame.left + frame.width, py}});
  }
  set_colour(cr, ink);
  cairo_set_line_width(cr, style.thin() * 1.2);
  cairo_rectangle(cr, frame.left, frame.top, frame.width, frame.height);
  cairo_stroke(cr);
  const double x_step = x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : 1.0;
  const double y_step = y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : 1.0;
  const double bottom = frame.top + frame.height;
  for (double x : x_ticks) {
    const double px = frame.to_image(x, 0).x();
    stroke_polyline(cr, {{px, bottom}, {px, bottom + tick}});
    draw_text(cr, px, bottom + tick + 1.05 * style.small_font(), tick_text(x, x_step),
              style.small_font(), Anchor::centre, ink);
  }
  double widest = 0;
  for (double y : y_ticks) {
    const double py = frame.to_image(0, y).y();
    stroke_polyline(cr, {{frame.left - tick, py}, {frame.left, py}});
    const std::string label = tick_text(y, y_step);
    widest = std::max(widest, text_width(cr, label, style.small_font()));
    draw_text(cr, frame.left - tick - 0.3 * style.font(), py + 0.36 * style.small_font(), label,
              style.small_font(), Anchor::right, ink);
  }
  draw_text(cr, frame.left + frame.width / 2, bottom + tick + 2.6 * style.font(), x_label,
            style.font(), Anchor::centre, ink);
  draw_vertical_text(cr, frame.left - tick - 0.6 * style.font() - widest - 0.7 * style.font(),
                     frame.top + frame.height / 2, y_label, style.font(), ink);
  if (!title.empty())
    draw_text(cr, frame.left + frame.width / 2, frame.top - 0.7 * style.font(), title,
              style.font() * 1.1, Anchor::centre, ink, true);
  cairo_restore(cr);
}

void paint_background(cairo_t* cr, double width, double height) {
  cairo_save(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_rectangle(cr, 0, 0, width, height);
  cairo_fill(cr);
  cairo_restore(cr);
}

}  // namespace sentinel::plot
