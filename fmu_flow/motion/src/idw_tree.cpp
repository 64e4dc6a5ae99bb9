#include <flexflight/motion/idw_tree.hpp>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <stdexcept>

namespace ff::motion {

namespace {
std::size_t at(int i) { return static_cast<std::size_t>(i); }
}  // namespace

SourceTree::SourceTree(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& areas,
                       int leaf_size) {
  if (points.empty()) throw std::invalid_argument("IDW: no source points");
  if (points.size() != areas.size()) throw std::invalid_argument("IDW: points and areas differ");
  for (double a : areas)
    if (!(a > 0.0)) throw std::invalid_argument("IDW: source areas must be > 0");
  order_.resize(points.size());
  std::iota(order_.begin(), order_.end(), 0);
  clusters_.reserve(2 * points.size() / static_cast<std::size_t>(std::max(1, leaf_size)) + 2);
  build(points, areas, 0, static_cast<int>(points.size()), std::max(1, leaf_size), 1);
}

int SourceTree::build(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& areas,
                      int begin, int end, int leaf_size, int level) {
  depth_ = std::max(depth_, level);
  const int index = static_cast<int>(clusters_.size());
  clusters_.emplace_back();
  SourceCluster c;
  c.begin = begin;
  c.end = end;
  Eigen::Vector3d lo = points[at(order_[at(begin)])], hi = lo;
  for (int k = begin; k < end; ++k) {
    const auto i = at(order_[at(k)]);
    c.area += areas[i];
    c.centroid += areas[i] * points[i];
    lo = lo.cwiseMin(points[i]);
    hi = hi.cwiseMax(points[i]);
  }
  c.centroid /= c.area;
  for (int k = begin; k < end; ++k)
    c.radius = std::max(c.radius, (points[at(order_[at(k)])] - c.centroid).norm());
  if (end - begin > leaf_size && (hi - lo).maxCoeff() > 0.0) {
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    const int mid = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                     [&](int a, int b) { return points[at(a)][axis] < points[at(b)][axis]; });
    c.left = build(points, areas, begin, mid, leaf_size, level + 1);
    c.right = build(points, areas, mid, end, leaf_size, level + 1);
  }
  clusters_[at(index)] = c;
  return index;
}

}  // namespace ff::motion
