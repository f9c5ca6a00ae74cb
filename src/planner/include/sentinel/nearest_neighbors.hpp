// Nearest-neighbour search over the planner's node positions, behind one interface so that
// the k-d tree can be checked against brute force (OMPL's NearestNeighbors idea).
#pragma once

#include <memory>
#include <vector>

#include "sentinel/geometry.hpp"

namespace sentinel {

class NearestNeighbors {
 public:
  virtual ~NearestNeighbors() = default;
  /// Adds (or moves) item `id` to `position`. Ids are small non-negative integers.
  virtual void set(int id, const Vec2& position) = 0;
  /// The item nearest to q (smallest id among equals), -1 when empty; `distance` receives it.
  virtual int nearest(const Vec2& q, double& distance) const = 0;
  /// Every item closer than `radius` to q, sorted by id.
  virtual void within(const Vec2& q, double radius, std::vector<int>& out) const = 0;
  virtual std::size_t size() const = 0;
  /// Forgets every item.
  virtual void clear() = 0;
};

/// A dynamic k-d tree (nanoflann's KDTreeSingleIndexDynamicAdaptor).
std::unique_ptr<NearestNeighbors> make_kd_tree_neighbors();
/// A linear scan: the reference the k-d tree is tested against.
std::unique_ptr<NearestNeighbors> make_linear_neighbors();

}  // namespace sentinel
