#pragma once
// Agglomeration of the IDW source points (surface nodes) into a k-d tree of clusters: each
// cluster keeps its area-weighted centroid, its radius about it and its total area, so the
// far-field clusters of an inverse-distance sum can be replaced by one expansion (Barnes-Hut).
#include <Eigen/Core>
#include <vector>

namespace ff::motion {

struct SourceCluster {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< area-weighted
  double radius = 0.0;                                 ///< largest distance of a member from it
  double area = 0.0;                                   ///< sum of the members' areas
  int begin = 0;                                       ///< members: order()[begin, end)
  int end = 0;
  int left = -1;  ///< children, -1 for a leaf
  int right = -1;
};

class SourceTree {
 public:
  /// Splits at the median of the longest extent until a cluster has <= leaf_size points.
  /// Areas must be > 0. Cluster 0 is the root; children come after their parent.
  SourceTree(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& areas,
             int leaf_size = 8);

  [[nodiscard]] const std::vector<SourceCluster>& clusters() const { return clusters_; }
  [[nodiscard]] const std::vector<int>& order() const { return order_; }
  [[nodiscard]] int depth() const { return depth_; }

 private:
  int build(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& areas, int begin,
            int end, int leaf_size, int level);

  std::vector<SourceCluster> clusters_;
  std::vector<int> order_;
  int depth_ = 0;
};

}  // namespace ff::motion
