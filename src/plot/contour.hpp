// Marching squares: the line where a field sampled on a grid crosses a threshold.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "sentinel/geometry.hpp"

namespace sentinel::plot {

/// The contour `threshold` of `values` sampled at the grid points origin + (c·step.x,
/// r·step.y), row-major (values[r * columns + c]): one segment per crossing inside each square
/// of four neighbouring samples, its ends interpolated linearly along the square's edges.
/// Saddle squares (two opposite corners above) are split by the mean of the four corners, so
/// that the lines never cross.
std::vector<std::pair<Vec2, Vec2>> contour_segments(const std::vector<double>& values,
                                                    std::size_t columns, std::size_t rows,
                                                    double threshold, Vec2 origin, Vec2 step);

}  // namespace sentinel::plot
