#pragma once
// Inverse-distance-weighted interpolation of surface motion into the volume (the paper's Eq. 4)
// with the weights, blending and rotation handling of Luke, Collins & Blades (J. Comput. Phys.
// 231, 2012):
//   w_i(r) = A_i [ (L_def / d_i)^a + (alpha L_def / d_i)^b ],  d_i = |r - p_i|,
//   f(r)   = sum_i w_i(r) [ M_i (r - p_i) + u_i ] / sum_i w_i(r).
// Each source carries an affine map, not just a vector: for a displacement M_i = R_i - I (R_i
// the local rotation of the surface at p_i) and u_i its displacement, so a rigid motion of the
// sources is reproduced exactly everywhere; for a velocity M_i = [omega_i x], u_i = v_i.
// Sums are direct (O(N_points x N_sources)) or over the SourceTree: a cluster seen within the
// opening angle theta (radius < theta * distance) enters as its monopole plus dipole expansion
// about its area-weighted centroid (error O(theta^2) relative to the cluster's share; with
// order 2 also the quadrupole, O(theta^3)). Points are evaluated in blocks (leaves of a k-d tree
// of the points) sharing one interaction list built with radius < theta * (distance - block
// radius), so every point meets its own criterion.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include <flexflight/motion/idw_tree.hpp>

namespace ff::motion {

struct IdwParameters {
  int a = 3;            ///< far exponent (Luke et al.)
  int b = 5;            ///< near exponent (Luke et al.)
  double eta = 5.0;     ///< alpha = eta * max_i |s_i - s_mean| / L_def (Luke et al.)
  double theta = 0.2;   ///< tree opening angle (error ~0.2 theta^2 max s); 0 = direct sum
  int leaf_size = 8;    ///< sources per tree leaf
  int order = 1;        ///< cluster expansion: 1 monopole + dipole, 2 also quadrupole
  int block_size = 16;  ///< evaluation points sharing one interaction list (tree evaluation)
  int threads = 2;      ///< std::thread workers for the evaluation
};

/// One affine field per source: value at r is M_i (r - p_i) + u_i.
struct AffineField {
  std::vector<Eigen::Matrix3d> matrix;  ///< empty = zero matrices (plain IDW of u)
  std::vector<Eigen::Vector3d> vector;
};

class IdwInterpolation {
 public:
  /// Sources (reference positions) with their areas A_i; l_def > 0 the deformation length.
  IdwInterpolation(std::vector<Eigen::Vector3d> sources, std::vector<double> areas, double l_def,
                   IdwParameters params = {});

  /// Luke et al.'s blending alpha = eta * max |s_i - s_mean| / L_def, s_mean area-weighted.
  [[nodiscard]] double luke_alpha(const std::vector<Eigen::Vector3d>& displacement) const;
  void set_alpha(double alpha) { alpha_ = alpha; }
  [[nodiscard]] double alpha() const { return alpha_; }
  [[nodiscard]] double l_def() const { return l_def_; }
  [[nodiscard]] const IdwParameters& parameters() const { return params_; }
  [[nodiscard]] const SourceTree& tree() const { return tree_; }

  /// Loads the fields (same count of entries as sources) and the cluster expansions.
  void set_fields(const std::vector<AffineField>& fields);

  /// Evaluates every loaded field at the points; out[f][k] is field f at point k.
  /// `direct` forces the exact sum whatever theta is. `wanted` (one flag a point; null: all):
  /// only the flagged points are evaluated (the others are left zero), each exactly as in an
  /// evaluation of all points (the blocks are formed from all points).
  void evaluate(const std::vector<Eigen::Vector3d>& points,
                std::vector<std::vector<Eigen::Vector3d>>& out, bool direct = false,
                const std::vector<char>* wanted = nullptr) const;

  /// Weight of a source area A at distance d (for tests): A [(L/d)^a + (alpha L/d)^b].
  [[nodiscard]] double weight(double area, double d) const;

 private:
  using Vec12 = Eigen::Matrix<double, 12, 1>;
  /// Direct sum for points [first, last).
  void evaluate_direct(const std::vector<Eigen::Vector3d>& points,
                       std::vector<std::vector<Eigen::Vector3d>>& out, std::size_t first,
                       std::size_t last, const std::vector<char>* wanted) const;
  /// Tree sum for the points of one leaf of `blocks` (a k-d tree of the points).
  void evaluate_block(const std::vector<Eigen::Vector3d>& points, const SourceTree& blocks,
                      int leaf, std::vector<std::vector<Eigen::Vector3d>>& out,
                      const std::vector<char>* wanted) const;
  /// Interaction lists of one block of points (a leaf of a k-d tree of the points): clusters
  /// within the opening angle from every point of the block, and the leaves left over.
  void interaction_lists(const Eigen::Vector3d& centre, double radius, std::vector<int>& far,
                         std::vector<int>& near) const;
  /// Adds sources [first, last) (tree order) to den and num; exact = a source the point
  /// coincides with (tree order), else -1.
  void add_sources(const Eigen::Vector3d& r, int first, int last, double& den,
                   std::vector<Vec12>& num, int& exact) const;
  /// Adds cluster c's monopole + dipole expansion.
  void add_expansion(const Eigen::Vector3d& r, int c, double& den, std::vector<Vec12>& num) const;
  void store(const Eigen::Vector3d& r, std::size_t k, double den, const std::vector<Vec12>& num,
             int exact, std::vector<std::vector<Eigen::Vector3d>>& out) const;

  std::vector<Eigen::Vector3d> sources_;
  std::vector<double> areas_;
  double l_def_;
  IdwParameters params_;
  SourceTree tree_;
  double alpha_ = 0.0;
  int num_fields_ = 0;
  std::vector<double> sx_, sy_, sz_, sa_;  ///< sources and areas in tree order (SoA)
  std::vector<Vec12>
      source_data_;              ///< [k * numFields + f], k in tree order: M row-major, k = u - M p
  std::vector<Vec12> monopole_;  ///< [cluster * numFields + f]: sum A (M, k)
  std::vector<Vec12> dipole_;    ///< [(cluster * numFields + f) * 3 + j]: sum A (p-c)_j (M, k)
  /// [(cluster * numFields + f) * 6 + m]: sum A (p-c)_j (p-c)_k (M, k), m = xx yy zz xy xz yz
  std::vector<Vec12> quadrupole_;
  std::vector<double> area_quadrupole_;  ///< [cluster * 6 + m]: sum A (p-c)_j (p-c)_k
};

}  // namespace ff::motion
