#include "contour.hpp"

#include <array>
#include <cassert>

namespace sentinel::plot {

std::vector<std::pair<Vec2, Vec2>> contour_segments(const std::vector<double>& values,
                                                    std::size_t columns, std::size_t rows,
                                                    double threshold, Vec2 origin, Vec2 step) {
  assert(values.size() == columns * rows);
  std::vector<std::pair<Vec2, Vec2>> segments;
  const auto at = [&](std::size_t c, std::size_t r) { return values[r * columns + c]; };
  const auto point = [&](double c, double r) {
    return Vec2(origin.x() + c * step.x(), origin.y() + r * step.y());
  };
  for (std::size_t r = 0; r + 1 < rows; ++r) {
    for (std::size_t c = 0; c + 1 < columns; ++c) {
      // Corners counter-clockwise from the bottom-left; edge e joins corner e and e + 1.
      const std::array<double, 4> v{at(c, r), at(c + 1, r), at(c + 1, r + 1), at(c, r + 1)};
      const std::array<std::pair<double, double>, 4> corner{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
      int mask = 0;
      for (int k = 0; k < 4; ++k)
        if (v[k] > threshold) mask |= 1 << k;
      if (mask == 0 || mask == 15) continue;
      // Where the field crosses the threshold on edge e (between corners e and e + 1).
      const auto crossing = [&](int e) {
        const int a = e, b = (e + 1) % 4;
        const double t = (threshold - v[a]) / (v[b] - v[a]);
        return point(
            static_cast<double>(c) + corner[a].first + t * (corner[b].first - corner[a].first),
            static_cast<double>(r) + corner[a].second + t * (corner[b].second - corner[a].second));
      };
      std::vector<int> edges;  // the crossed edges, in order around the square
      for (int e = 0; e < 4; ++e)
        if (((mask >> e) & 1) != ((mask >> ((e + 1) % 4)) & 1)) edges.push_back(e);
      if (edges.size() == 2) {
        segments.push_back({crossing(edges[0]), crossing(edges[1])});
        continue;
      }
      // A saddle (mask 5 or 10): four crossings. When the centre is above the threshold the
      // above-corners connect through it, so each below-corner is cut off on its own.
      assert(edges.size() == 4);
      const double centre = (v[0] + v[1] + v[2] + v[3]) / 4.0;
      const bool joined = (centre > threshold) == ((mask & 1) != 0);
      // Corner 0's two edges are 3 and 0; joined means corner 0 belongs with corner 2.
      if (joined) {
        segments.push_back({crossing(0), crossing(1)});
        segments.push_back({crossing(2), crossing(3)});
      } else {
        segments.push_back({crossing(3), crossing(0)});
        segments.push_back({crossing(1), crossing(2)});
      }
    }
  }
  return segments;
}

}  // namespace sentinel::plot
