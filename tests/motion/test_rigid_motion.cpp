// Rigid motion (Eq. 1-2): edge lengths and cell volumes preserved to round-off, node positions
// equal to r0 + dr_cg + (T - I)(r0 - r0_cg) node by node, velocities v_cg + omega x (r - r_cg)
// equal to the finite difference of the positions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>

#include <flexflight/cfd/mesh_geometry.hpp>
#include <flexflight/motion/rigid_motion.hpp>
#include "motion_test_util.hpp"

namespace ff::motion {
namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

RigidPose some_pose(double t) {
  RigidPose p;
  p.r_I = Vec3(120.0 + 300.0 * t, -4.0 + 2.0 * t, -800.0 + 10.0 * t);
  p.v_I = Vec3(300.0, 2.0, 10.0);
  Eigen::Quaterniond q = Eigen::AngleAxisd(0.3 + 0.2 * t, Vec3::UnitZ()) *
                         Eigen::AngleAxisd(-0.1 + 0.5 * t, Vec3::UnitY()) *
                         Eigen::AngleAxisd(2.0 + 40.0 * t, Vec3::UnitX());
  p.quat = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  p.omega_B = Vec3(40.0, 1.5, -0.7);
  return p;
}

class RigidMotionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    mesh_ = new ff::cfd::Mesh(test::mesh_from_geo("slender_body", "s", 2.0));
  }
  static void TearDownTestSuite() { delete mesh_; }
  static ff::cfd::Mesh* mesh_;
  BodyPlacement placement() const {
    BodyPlacement b;
    b.body_from_mesh = Eigen::Vector3d(-1.0, 1.0, -1.0).asDiagonal();
    b.cg_mesh = Vec3(0.55, 0.0, 0.0);
    return b;
  }
};
ff::cfd::Mesh* RigidMotionTest::mesh_ = nullptr;

TEST_F(RigidMotionTest, PreservesEdgesAndVolumesAndMatchesEq1) {
  const ff::cfd::Mesh& m = *mesh_;
  const RigidMotion motion(placement());
  std::vector<Vec3> r0, v0, r, v;
  const RigidPose p0 = some_pose(0.0), p1 = some_pose(0.013);
  motion.place(p0, m.nodes, nullptr, r0, v0);
  motion.place(p1, m.nodes, nullptr, r, v);
  const double scale = p1.r_I.norm();
  // Eq. 1-2 node by node, incrementally from the placement at p0.
  const Mat3 t = body_to_inertial(p1.quat) * body_to_inertial(p0.quat).transpose();
  double eq_err = 0.0;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const Vec3 eq = r0[i] + (p1.r_I - p0.r_I) + (t - Mat3::Identity()) * (r0[i] - p0.r_I);
    eq_err = std::max(eq_err, (eq - r[i]).norm());
  }
  EXPECT_LT(eq_err, 1e-13 * scale);
  // Edges of every face and every cell volume.
  double edge_err = 0.0, vol_err = 0.0;
  for (int f = 0; f < m.num_faces(); ++f) {
    const int b = m.face_node_start[at(f)], e = m.face_node_start[at(f) + 1];
    for (int k = b; k < e; ++k) {
      const auto i = at(m.face_nodes[at(k)]), j = at(m.face_nodes[at(k + 1 < e ? k + 1 : b)]);
      const double l0 = (m.nodes[i] - m.nodes[j]).norm(), l1 = (r[i] - r[j]).norm();
      edge_err = std::max(edge_err, std::abs(l1 - l0) / l0);
    }
  }
  for (int c = 0; c < m.num_cells(); ++c) {
    std::vector<Vec3> x;
    for (int k = m.cell_node_start[at(c)]; k < m.cell_node_start[at(c) + 1]; ++k)
      x.push_back(r[at(m.cell_nodes[at(k)])]);
    const double vol = ff::cfd::cell_geometry(m.cell_type[at(c)], x).volume;
    vol_err = std::max(vol_err, std::abs(vol - m.volume[at(c)]) / m.volume[at(c)]);
  }
  // Positions are ~1e3 m from the origin, edges ~1e-2 m: round-off of |r| ~ 1e-13 m.
  RecordProperty("edge_rel_err", std::to_string(edge_err));
  RecordProperty("volume_rel_err", std::to_string(vol_err));
  std::printf("Eq.1-2 max node error %.3g m; edge length rel. error %.3g; volume %.3g\n", eq_err,
              edge_err, vol_err);
  EXPECT_LT(edge_err, 1e-9);
  EXPECT_LT(vol_err, 1e-8);
}

TEST_F(RigidMotionTest, VelocityIsTheRateOfThePositions) {
  const ff::cfd::Mesh& m = *mesh_;
  const RigidMotion motion(placement());
  const RigidPose p = some_pose(0.0);
  // Pose a step h later: r_cg + v h, attitude rotated by omega_B h in body axes.
  const double h = 1e-6;
  RigidPose ph = p;
  ph.r_I += h * p.v_I;
  const Eigen::Quaterniond q(p.quat[0], p.quat[1], p.quat[2], p.quat[3]);
  const Eigen::Quaterniond qh =
      q * Eigen::Quaterniond(Eigen::AngleAxisd(p.omega_B.norm() * h, p.omega_B.normalized()));
  ph.quat = Eigen::Vector4d(qh.w(), qh.x(), qh.y(), qh.z());
  std::vector<Vec3> r, v, rh, vh;
  motion.place(p, m.nodes, nullptr, r, v);
  motion.place(ph, m.nodes, nullptr, rh, vh);
  double err = 0.0, vmax = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    err = std::max(err, ((rh[i] - r[i]) / h - 0.5 * (v[i] + vh[i])).norm());
    vmax = std::max(vmax, v[i].norm());
  }
  EXPECT_LT(err, 1e-5 * vmax);
}

}  // namespace
}  // namespace ff::motion
