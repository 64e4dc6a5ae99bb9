// Surface displacement from a modal data file reproduces sum Phi_i q_i at the beam nodes exactly;
// a bending deformation of a few mm of the slender body stays valid, an excessive one is refused
// naming the cell; the validity check sees an inverted cell of every type.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <string>

#include <flexflight/motion/elastic_deformer.hpp>
#include <flexflight/motion/mesh_validity.hpp>
#include <flexflight/motion/modal_surface.hpp>
#include "motion_test_util.hpp"

namespace ff::motion {
namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

// Two modes on 11 stations over 1 m: pitch bending (tz, ry = dtz/ds) and a yaw/torsion mix.
ff::modal::ModalData write_and_read_modes() {
  ff::modal::ModalData data;
  data.title = "motion test";
  const int n = 11;
  for (int i = 0; i < n; ++i) data.stations.push_back(0.1 * i);
  for (int k = 0; k < 2; ++k) {
    ff::modal::Mode mode;
    mode.frequency_hz = 30.0 + 50.0 * k;
    mode.kind = k == 0 ? ff::modal::ModeKind::BendingZ : ff::modal::ModeKind::Other;
    mode.shape.resize(n, 6);
    for (int i = 0; i < n; ++i) {
      const double s = data.stations[at(i)], u = (s - 0.5) / 0.5;
      if (k == 0)
        mode.shape.row(i) << 0.0, 0.0, u * u - 1.0 / 3.0, 0.0, 4.0 * u, 0.0;
      else
        mode.shape.row(i) << 0.01 * u, 0.3 * u * u * u, 0.0, 0.2 * u, 0.0, -2.7 * u * u;
    }
    data.modes.push_back(mode);
  }
  const auto file = std::filesystem::current_path() / "motion_test.modal";
  ff::modal::write_modal_data(data, file);
  return ff::modal::read_modal_data(file);
}

TEST(ModalSurface, ReproducesModalSumAtTheBeamNodes) {
  const ff::modal::ModalData data = write_and_read_modes();
  // Points at every beam station: on the axis and with arms in the section.
  std::vector<Vec3> points;
  std::vector<std::size_t> node;
  for (std::size_t i = 0; i < data.nodes(); ++i)
    for (const Vec3& arm : {Vec3(0, 0, 0), Vec3(0, 0.05, 0), Vec3(0, -0.03, 0.04)}) {
      points.push_back(Vec3(-data.stations[i], 0.0, 0.0) + arm);
      node.push_back(i);
    }
  const ModalSurface surface(data, points);
  Eigen::VectorXd q(2), qdot(2);
  q << 0.004, -0.0015;
  qdot << 0.3, 0.7;
  SurfaceMotion out;
  surface.evaluate(q, qdot, out);
  double err = 0.0, verr = 0.0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    Vec3 t = Vec3::Zero(), r = Vec3::Zero(), td = Vec3::Zero(), rd = Vec3::Zero();
    for (std::size_t k = 0; k < 2; ++k) {
      const auto& row = data.modes[k].shape.row(static_cast<Eigen::Index>(node[p]));
      t += q[static_cast<Eigen::Index>(k)] * Vec3(row[0], row[1], row[2]);
      r += q[static_cast<Eigen::Index>(k)] * Vec3(row[3], row[4], row[5]);
      td += qdot[static_cast<Eigen::Index>(k)] * Vec3(row[0], row[1], row[2]);
      rd += qdot[static_cast<Eigen::Index>(k)] * Vec3(row[3], row[4], row[5]);
    }
    const Vec3 arm = points[p] - Vec3(-data.stations[node[p]], 0, 0);
    err = std::max(err, (out.displacement[p] - (t + r.cross(arm))).norm());
    err = std::max(err, (out.rotation[p] - r).norm());
    verr = std::max(verr, (out.velocity[p] - (td + rd.cross(arm))).norm());
  }
  std::printf("modal surface at the beam nodes: max |d - sum Phi q| %.3g m, velocity %.3g m/s\n",
              err, verr);
  EXPECT_LT(err, 1e-17);
  EXPECT_LT(verr, 1e-16);
}

class SlenderBody : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    mesh_ = new ff::cfd::Mesh(test::mesh_from_geo("slender_body", "s", 1.0));
  }
  static void TearDownTestSuite() { delete mesh_; }
  static ff::cfd::Mesh* mesh_;
  static BodyPlacement placement() {  // mesh x aft from the nose, z up
    BodyPlacement b;
    b.body_from_mesh = Eigen::Vector3d(-1.0, 1.0, -1.0).asDiagonal();
    return b;
  }
};
ff::cfd::Mesh* SlenderBody::mesh_ = nullptr;

TEST_F(SlenderBody, BendingOfAFewMillimetresStaysValid) {
  const ff::modal::ModalData data = write_and_read_modes();
  ElasticDeformer d(*mesh_, placement(), &data);
  Eigen::VectorXd q(2), qdot(2);
  q << 0.0045, 0.0;  // 3 mm at the nose and base, -1.5 mm in the middle
  qdot << 0.5, 0.0;
  const DeformedMesh& out = d.deform_modal(q, qdot);
  const MeshValidity validity(*mesh_, mesh_->nodes);
  const CellQuality worst = validity.worst(out.nodes);
  std::printf(
      "bending: wall displacement up to %.3g mm, alpha %.3g, worst cell %d keeps %.3f of "
      "its smallest corner Jacobian\n",
      1e3 * out.max_wall_displacement, out.alpha, worst.cell, worst.min_ratio);
  EXPECT_NEAR(out.max_wall_displacement, 0.003, 3e-4);
  EXPECT_GT(worst.min_ratio, 0.5);
}

// A partition of a distributed mesh deforms only its nodes (targets), from the whole wall: each
// target must get exactly (bit for bit) what the deformation of the whole mesh gives it, or two
// partitions sharing a node would place it differently. Targets: every third node in reverse
// order (wall, far-field and interior nodes), by the tree and by the direct sum.
TEST_F(SlenderBody, TargetNodesGetTheWholeMeshDeformation) {
  const ff::modal::ModalData data = write_and_read_modes();
  Eigen::VectorXd q(2), qdot(2);
  q << 0.0045, -0.001;
  qdot << 0.5, 0.2;
  std::vector<int> targets;
  for (int i = static_cast<int>(mesh_->nodes.size()) - 1; i >= 0; i -= 3) targets.push_back(i);
  DeformerOptions unchecked;
  unchecked.check_validity = false;
  for (const bool direct : {false, true}) {
    ElasticDeformer whole(*mesh_, placement(), &data);
    ElasticDeformer part(*mesh_, placement(), &data, unchecked, targets);
    whole.set_direct(direct);
    part.set_direct(direct);
    const DeformedMesh& w = whole.deform_modal(q, qdot);
    const DeformedMesh& p = part.deform_modal(q, qdot);
    ASSERT_EQ(p.nodes.size(), targets.size());
    int differ = 0;
    for (std::size_t k = 0; k < targets.size(); ++k) {
      differ += p.nodes[k] != w.nodes[at(targets[k])] ? 1 : 0;
      differ += p.velocity[k] != w.velocity[at(targets[k])] ? 1 : 0;
    }
    std::printf("%s: %zu target nodes of %zu, %d differ from the whole mesh's deformation\n",
                direct ? "direct sum" : "tree", targets.size(), mesh_->nodes.size(), differ);
    EXPECT_EQ(differ, 0);
    EXPECT_EQ(p.alpha, w.alpha);
  }
  EXPECT_THROW(ElasticDeformer(*mesh_, placement(), &data, DeformerOptions{}, targets),
               std::invalid_argument);  // the validity check needs the whole mesh
}

TEST_F(SlenderBody, ExcessiveBendingIsRefusedNamingTheCell) {
  const ff::modal::ModalData data = write_and_read_modes();
  ElasticDeformer d(*mesh_, placement(), &data);
  Eigen::VectorXd q(2), qdot = Eigen::VectorXd::Zero(2);
  q << 0.6, 0.0;  // 0.4 m deflection of a 0.1 m body, 2.4 rad section rotations
  try {
    d.deform_modal(q, qdot);
    FAIL() << "excessive bending accepted";
  } catch (const MeshMotionError& e) {
    std::printf("refused: %s\n", e.what());
    EXPECT_GE(e.cell(), 0);
    EXPECT_LT(e.cell(), mesh_->num_cells());
    EXPECT_EQ(e.element(), mesh_->element_tag[at(e.cell())]);
    EXPECT_NE(std::string(e.what()).find("cell " + std::to_string(e.cell())), std::string::npos);
  }
}

TEST(MeshValidity, SeesAnInvertedCellOfEveryType) {
  const ff::cfd::Mesh mesh = test::mesh_from_geo("hybrid_cells", "h", 0.25);
  const MeshValidity validity(mesh, mesh.nodes);
  EXPECT_NEAR(validity.worst(mesh.nodes).min_ratio, 1.0, 1e-12);
  for (const auto type : {ff::cfd::CellType::Tet, ff::cfd::CellType::Pyramid,
                          ff::cfd::CellType::Prism, ff::cfd::CellType::Hex}) {
    int cell = -1;
    for (int c = 0; c < mesh.num_cells() && cell < 0; ++c)
      if (mesh.cell_type[at(c)] == type) cell = c;
    ASSERT_GE(cell, 0);
    // Push the cell's first node through the cell, past its centroid.
    const auto node = at(mesh.cell_nodes[at(mesh.cell_node_start[at(cell)])]);
    std::vector<Vec3> x = mesh.nodes;
    x[node] += 1.6 * (mesh.centroid[at(cell)] - x[node]);
    try {
      validity.require(x);
      FAIL() << "inverted cell accepted";
    } catch (const MeshMotionError& e) {
      bool has_node = false;
      for (int k = mesh.cell_node_start[at(e.cell())]; k < mesh.cell_node_start[at(e.cell()) + 1];
           ++k)
        has_node = has_node || at(mesh.cell_nodes[at(k)]) == node;
      EXPECT_TRUE(has_node) << e.what();
      std::printf("%s\n", e.what());
    }
  }
}

}  // namespace
}  // namespace ff::motion
