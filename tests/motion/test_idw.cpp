// IDW volume deformation (Eq. 4, Luke et al. 2012): a rigid translation and a rigid rotation of
// the whole boundary are reproduced exactly in the volume (rotation handling), the tree sums
// match the direct sums within the stated tolerance, and with the far field held the
// displacement decays away from the body exactly as the weights say, continuously.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <utility>

#include <flexflight/motion/elastic_deformer.hpp>
#include <flexflight/motion/idw_interpolation.hpp>
#include "motion_test_util.hpp"

namespace ff::motion {
namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

class IdwTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    mesh_ = new ff::cfd::Mesh(test::mesh_from_geo("slender_body", "s", 1.0));
  }
  static void TearDownTestSuite() { delete mesh_; }
  static ff::cfd::Mesh* mesh_;
};
ff::cfd::Mesh* IdwTest::mesh_ = nullptr;

// Every boundary node of the mesh moves with one rigid motion r -> R (r - c) + c + t.
TEST_F(IdwTest, WholeBoundaryRigidMotionIsExact) {
  const ff::cfd::Mesh& m = *mesh_;
  DeformerOptions no_check;
  no_check.check_validity = false;
  ElasticDeformer layout(m, BodyPlacement{}, nullptr, no_check);
  std::vector<int> boundary = layout.wall_nodes();
  boundary.insert(boundary.end(), layout.fixed_nodes().begin(), layout.fixed_nodes().end());
  std::vector<char> is_boundary(m.nodes.size(), 0);
  std::vector<Vec3> sources, interior;
  std::vector<double> areas(boundary.size(), 1.0);
  for (int i : boundary) {
    sources.push_back(m.nodes[at(i)]);
    is_boundary[at(i)] = 1;
  }
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    if (!is_boundary[i]) interior.push_back(m.nodes[i]);
  IdwInterpolation idw(sources, areas, 2.0);
  const Mat3 rot = Eigen::AngleAxisd(0.35, Vec3(0.2, 1.0, -0.4).normalized()).toRotationMatrix();
  const Vec3 c(0.4, 0.02, -0.03), t(0.05, -0.02, 0.01);
  for (const bool rotate : {false, true}) {
    const Mat3 r = rotate ? rot : Mat3::Identity();
    AffineField f;
    for (const Vec3& p : sources) {
      f.matrix.push_back(r - Mat3::Identity());
      f.vector.push_back(r * (p - c) + c + t - p);
    }
    idw.set_alpha(idw.luke_alpha(f.vector));
    idw.set_fields({f});
    for (const bool direct : {true, false}) {
      std::vector<std::vector<Vec3>> out;
      idw.evaluate(interior, out, direct);
      double err = 0.0;
      for (std::size_t k = 0; k < interior.size(); ++k)
        err = std::max(err, (out[0][k] - (r * (interior[k] - c) + c + t - interior[k])).norm());
      std::printf("rigid %s, %s sum: max volume error %.3g m (|t| %.3g m)\n",
                  rotate ? "rotation 0.35 rad + translation" : "translation",
                  direct ? "direct" : "tree", err, t.norm());
      EXPECT_LT(err, 1e-13);
    }
  }
  // Without the rotation handling (plain IDW of the displacements) the rotation is not exact.
  AffineField plain;
  for (const Vec3& p : sources) plain.vector.push_back(rot * (p - c) + c + t - p);
  idw.set_fields({plain});
  std::vector<std::vector<Vec3>> out;
  idw.evaluate(interior, out, true);
  double err = 0.0;
  for (std::size_t k = 0; k < interior.size(); ++k)
    err = std::max(err, (out[0][k] - (rot * (interior[k] - c) + c + t - interior[k])).norm());
  std::printf("plain IDW (no rotations): max error %.3g m\n", err);
  EXPECT_GT(err, 1e-2);
}

// A bending-like wall motion with the far field held: tree against direct.
SurfaceMotion bending_wall(const ff::cfd::Mesh& m, const std::vector<int>& wall, double amp) {
  SurfaceMotion s;
  for (int i : wall) {
    const Vec3& p = m.nodes[at(i)];
    const double u = (p.x() - 0.5) / 0.5;  // -1 nose .. 1 base
    const double tz = amp * (u * u - 1.0 / 3.0), ry = -amp * 2.0 * u / 0.5;
    const Vec3 rot(0.0, ry, 0.0), arm(0.0, p.y(), p.z());
    s.displacement.push_back(Vec3(0.0, 0.0, tz) + rot.cross(arm));
    s.rotation.push_back(rot);
    s.velocity.push_back(10.0 * s.displacement.back());
    s.angular_velocity.push_back(10.0 * rot);
  }
  return s;
}

TEST_F(IdwTest, TreeMatchesDirectSumWithinTolerance) {
  const ff::cfd::Mesh& m = *mesh_;
  for (const double theta : {0.3, 0.2, 0.15, 0.1}) {
    DeformerOptions options;
    options.idw.theta = theta;
    ElasticDeformer d(m, BodyPlacement{}, nullptr, options);
    const SurfaceMotion wall = bending_wall(m, d.wall_nodes(), 0.01);
    d.set_direct(true);
    const std::vector<Vec3> direct = d.deform(wall).nodes;
    d.set_direct(false);
    const DeformedMesh& tree = d.deform(wall);
    double err = 0.0;
    for (std::size_t i = 0; i < direct.size(); ++i)
      err = std::max(err, (direct[i] - tree.nodes[i]).norm());
    const double rel = err / tree.max_wall_displacement;
    std::printf(
        "tree (theta %.2f) vs direct: max node difference %.3g m = %.3g of the largest "
        "wall displacement (%zu sources, %zu nodes)\n",
        theta, err, rel, d.idw().tree().order().size(), direct.size());
    // The stated accuracy (README): 0.3 theta^2 of the largest wall displacement.
    EXPECT_LT(rel, 0.3 * theta * theta);
  }
}

// Points are evaluated in blocks sharing one interaction list (conservative opening angle):
// any block size keeps the tree within the stated accuracy, one point a block included; the
// quadrupole expansion (order 2) is an order of theta more accurate than the dipole.
TEST_F(IdwTest, AnyEvaluationBlockSizeAndOrderKeepTheAccuracy) {
  const ff::cfd::Mesh& m = *mesh_;
  std::vector<Vec3> direct;
  for (const int order : {1, 2})
    for (const int block_size : {1, 4, 64}) {
      const double theta = order == 1 ? 0.2 : 0.4;
      DeformerOptions options;
      options.idw.theta = theta;
      options.idw.order = order;
      options.idw.block_size = block_size;
      ElasticDeformer d(m, BodyPlacement{}, nullptr, options);
      const SurfaceMotion wall = bending_wall(m, d.wall_nodes(), 0.01);
      if (direct.empty()) {
        d.set_direct(true);
        direct = d.deform(wall).nodes;
        d.set_direct(false);
      }
      const DeformedMesh& tree = d.deform(wall);
      double err = 0.0;
      for (std::size_t i = 0; i < direct.size(); ++i)
        err = std::max(err, (direct[i] - tree.nodes[i]).norm());
      const double rel = err / tree.max_wall_displacement;
      std::printf(
          "order %d, block size %d (theta %.2f): max node difference %.3g of the largest wall "
          "displacement\n",
          order, block_size, theta, rel);
      // Order 1: 0.3 theta^2 (README); order 2: 0.15 theta^3 (0.1 on this mesh).
      EXPECT_LT(rel, order == 1 ? 0.3 * theta * theta : 0.15 * theta * theta * theta);
    }
}

TEST_F(IdwTest, DisplacementDecaysAsTheWeightsSay) {
  const ff::cfd::Mesh& m = *mesh_;
  ElasticDeformer d(m, BodyPlacement{}, nullptr);
  d.set_direct(true);
  const Vec3 t(0.0, 0.0, 0.004);
  SurfaceMotion wall;
  for (std::size_t k = 0; k < d.wall_nodes().size(); ++k) {
    wall.displacement.push_back(t);
    wall.rotation.push_back(Vec3::Zero());
    wall.velocity.push_back(Vec3::Zero());
    wall.angular_velocity.push_back(Vec3::Zero());
  }
  const DeformedMesh& out = d.deform(wall);
  for (int i : d.fixed_nodes()) EXPECT_EQ((out.nodes[at(i)] - m.nodes[at(i)]).norm(), 0.0);
  // Reference: s(r) = t W_wall / (W_wall + W_far), the weights evaluated here.
  std::vector<double> area(m.nodes.size(), 0.0);
  for (int f = m.num_interior_faces(); f < m.num_faces(); ++f)
    for (int k = m.face_node_start[at(f)]; k < m.face_node_start[at(f) + 1]; ++k)
      area[at(m.face_nodes[at(k)])] +=
          m.face_area[at(f)] / (m.face_node_start[at(f) + 1] - m.face_node_start[at(f)]);
  const double ldef = d.idw().l_def(), alpha = out.alpha;
  auto w = [&](int i, const Vec3& r) {
    const double dist = (r - m.nodes[at(i)]).norm();
    return area[at(i)] * (std::pow(ldef / dist, 3) + std::pow(alpha * ldef / dist, 5));
  };
  std::vector<char> boundary(m.nodes.size(), 0);
  for (int i : d.wall_nodes()) boundary[at(i)] = 1;
  for (int i : d.fixed_nodes()) boundary[at(i)] = 1;
  double err = 0.0;
  int checked = 0;
  for (std::size_t n = 0; n < m.nodes.size(); n += 7) {
    if (boundary[n]) continue;
    double ww = 0.0, wf = 0.0;
    for (int i : d.wall_nodes()) ww += w(i, m.nodes[n]);
    for (int i : d.fixed_nodes()) wf += w(i, m.nodes[n]);
    err = std::max(err, (out.nodes[n] - m.nodes[n] - t * ww / (ww + wf)).norm());
    ++checked;
  }
  std::printf("decay: %d nodes, max difference to t W_wall/(W_wall+W_far) %.3g m\n", checked, err);
  EXPECT_LT(err, 1e-12 * t.norm() * 1e3);
  // Decay with the distance from the axis segment, and continuity along every edge.
  auto axis_distance = [](const Vec3& p) {
    const double x = std::clamp(p.x(), 0.0, 1.0);
    return (p - Vec3(x, 0.0, 0.0)).norm();
  };
  std::vector<double> bin_max(6, 0.0);
  for (std::size_t n = 0; n < m.nodes.size(); ++n) {
    const auto bin = static_cast<std::size_t>(std::min(5.0, axis_distance(m.nodes[n]) / 0.1));
    bin_max[bin] = std::max(bin_max[bin], (out.nodes[n] - m.nodes[n]).norm() / t.norm());
  }
  std::printf("largest |s|/|t| by distance from the axis (0.1 m bins): ");
  for (double b : bin_max) std::printf("%.3f ", b);
  std::printf("\n");
  for (std::size_t b = 1; b + 1 < bin_max.size(); ++b) EXPECT_LT(bin_max[b + 1], bin_max[b]);
  // Continuity: along lines out of the nose tip and out of the cylinder, halving the sample
  // spacing halves the largest jump between neighbouring samples (Lipschitz, no step).
  const IdwInterpolation& idw = d.idw();
  for (const auto& [from, to] : {std::pair{Vec3(-1e-3, 0, 0), Vec3(-0.59, 0, 0)},
                                 std::pair{Vec3(0.5, 0, 0.0505), Vec3(0.5, 0, 0.59)}}) {
    double jumps[2] = {0.0, 0.0};
    for (int level = 0; level < 2; ++level) {
      const int n = 200 << level;
      std::vector<Vec3> line;
      for (int k = 0; k <= n; ++k) line.push_back(from + (to - from) * (k / double(n)));
      std::vector<std::vector<Vec3>> s;
      idw.evaluate(line, s, true);
      for (int k = 0; k < n; ++k)
        jumps[level] = std::max(jumps[level], (s[0][at(k + 1)] - s[0][at(k)]).norm() / t.norm());
    }
    std::printf(
        "line from (%.3g %.3g %.3g): largest jump %.3g of |t| at 200 samples, %.3g at "
        "400\n",
        from.x(), from.y(), from.z(), jumps[0], jumps[1]);
    EXPECT_LT(jumps[1], 0.6 * jumps[0]);
    EXPECT_LT(jumps[0], 0.2);
  }
}

}  // namespace
}  // namespace ff::motion
