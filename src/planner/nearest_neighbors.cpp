#include "sentinel/nearest_neighbors.hpp"

#include <algorithm>
#include <limits>
#include <memory>

// nanoflann 1.4 leaves a bounding box member uninitialised until its first build; GCC 12
// flags the copy in the dynamic adaptor's constructor. The value is never read before it is
// set, so the warning is silenced for nanoflann's header only (clang has no such warning).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <nanoflann.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace sentinel {
namespace {

/// Point storage that nanoflann reads; a moved item gets a fresh point (the old one is
/// removed from the index), so point indices only grow.
struct PointCloud {
  std::vector<Vec2> points;
  std::vector<int> item_of_point;

  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][dim]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using KdIndex =
    nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud>,
                                               PointCloud, 2, std::size_t>;

class KdTreeNeighbors final : public NearestNeighbors {
 public:
  KdTreeNeighbors() { clear(); }

  void set(int id, const Vec2& position) override {
    if (cloud_.points.size() + 1 >= kMaxPoints) compact();
    if (id >= static_cast<int>(point_of_item_.size())) point_of_item_.resize(id + 1, -1);
    if (point_of_item_[id] >= 0)
      index_->removePoint(point_of_item_[id]);
    else
      ++size_;
    const std::size_t point = cloud_.points.size();
    cloud_.points.push_back(position);
    cloud_.item_of_point.push_back(id);
    point_of_item_[id] = static_cast<int>(point);
    index_->addPoints(point, point);
  }

  int nearest(const Vec2& q, double& distance) const override {
    if (size_ == 0) return -1;
    std::size_t point = 0;
    double distance2 = std::numeric_limits<double>::infinity();
    nanoflann::KNNResultSet<double, std::size_t> result(1);
    result.init(&point, &distance2);
    index_->findNeighbors(result, q.data(), nanoflann::SearchParams());
    distance = std::sqrt(distance2);
    return cloud_.item_of_point[point];
  }

  void within(const Vec2& q, double radius, std::vector<int>& out) const override {
    out.clear();
    std::vector<std::pair<std::size_t, double>> matches;
    nanoflann::RadiusResultSet<double, std::size_t> result(radius * radius, matches);
    index_->findNeighbors(result, q.data(), nanoflann::SearchParams());
    for (const auto& [point, d2] : matches) out.push_back(cloud_.item_of_point[point]);
    std::sort(out.begin(), out.end());
  }

  std::size_t size() const override { return size_; }

  void clear() override {
    // nanoflann's dynamic index cannot forget points: a new one replaces it.
    index_.reset();
    cloud_ = {};
    point_of_item_.clear();
    size_ = 0;
    index_ = std::make_unique<KdIndex>(2, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(10),
                                       kMaxPoints);
  }

 private:
  /// Moved items leave removed points behind; the index is rebuilt from the live ones before
  /// it reaches the capacity it was sized for.
  static constexpr std::size_t kMaxPoints = std::size_t{1} << 26;

  void compact() {
    std::vector<std::pair<int, Vec2>> live;
    for (std::size_t id = 0; id < point_of_item_.size(); ++id)
      if (point_of_item_[id] >= 0)
        live.emplace_back(static_cast<int>(id), cloud_.points[point_of_item_[id]]);
    clear();
    for (const auto& [id, x] : live) set(id, x);
  }

 public:
 private:
  PointCloud cloud_;
  std::unique_ptr<KdIndex> index_;
  std::vector<int> point_of_item_;
  std::size_t size_ = 0;
};

class LinearNeighbors final : public NearestNeighbors {
 public:
  void set(int id, const Vec2& position) override {
    if (id >= static_cast<int>(positions_.size())) {
      positions_.resize(id + 1);
      present_.resize(id + 1, false);
    }
    positions_[id] = position;
    present_[id] = true;
  }
  int nearest(const Vec2& q, double& distance) const override {
    int best = -1;
    distance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < positions_.size(); ++i) {
      if (!present_[i]) continue;
      const double d = (positions_[i] - q).norm();
      if (d < distance) {
        distance = d;
        best = static_cast<int>(i);
      }
    }
    return best;
  }
  void within(const Vec2& q, double radius, std::vector<int>& out) const override {
    out.clear();
    for (std::size_t i = 0; i < positions_.size(); ++i)
      if (present_[i] && (positions_[i] - q).squaredNorm() < radius * radius)
        out.push_back(static_cast<int>(i));
  }
  std::size_t size() const override {
    return static_cast<std::size_t>(std::count(present_.begin(), present_.end(), true));
  }
  void clear() override {
    positions_.clear();
    present_.clear();
  }

 private:
  std::vector<Vec2> positions_;
  std::vector<bool> present_;
};

}  // namespace

std::unique_ptr<NearestNeighbors> make_kd_tree_neighbors() {
  return std::make_unique<KdTreeNeighbors>();
}
std::unique_ptr<NearestNeighbors> make_linear_neighbors() {
  return std::make_unique<LinearNeighbors>();
}

}  // namespace sentinel
