// Mesh reader and mesh: ASCII and binary MSH 4.1, hybrid cells, geometry, reordering, refusal
// of bad meshes with the element's number.
#include <gtest/gtest.h>

#include <fstream>

#include <flexflight/cfd/mesh.hpp>
#include "cfd_test_util.hpp"

namespace ff::cfd {
namespace {

int count_type(const Mesh& m, CellType t) {
  return static_cast<int>(std::count(m.cell_type.begin(), m.cell_type.end(), t));
}

TEST(CfdMesh, HybridAsciiAndBinaryAgree) {
  const Mesh a = Mesh::read(test::mesh_from_geo("hybrid", {}, "ascii", false));
  const Mesh b = Mesh::read(test::mesh_from_geo("hybrid", {}, "binary", true));
  EXPECT_GT(count_type(a, CellType::Tet), 0);
  EXPECT_GT(count_type(a, CellType::Pyramid), 0);
  EXPECT_GT(count_type(a, CellType::Prism), 0);
  EXPECT_GT(count_type(a, CellType::Hex), 0);
  ASSERT_EQ(a.num_cells(), b.num_cells());
  ASSERT_EQ(a.num_faces(), b.num_faces());
  ASSERT_EQ(a.num_interior_faces(), b.num_interior_faces());
  double va = 0.0, vb = 0.0;
  for (int c = 0; c < a.num_cells(); ++c) {
    va += a.volume[c];
    vb += b.volume[c];
  }
  EXPECT_NEAR(va, 4.0, 1e-12);
  EXPECT_NEAR(vb, 4.0, 1e-12);
  ASSERT_EQ(a.patches.size(), 1u);
  EXPECT_EQ(a.patches[0].type, BcType::Farfield);
}

TEST(CfdMesh, GeometryClosesAndCentroidsAreInside) {
  const Mesh m = Mesh::read(test::mesh_from_geo("hybrid", {}, "geometry"));
  EXPECT_LT(max_closure_error(m), 1e-13);
  Vec3 s = Vec3::Zero();
  double area = 0.0;
  for (int f = m.num_interior_faces(); f < m.num_faces(); ++f) {
    s += m.face_area[f] * m.face_normal[f];
    area += m.face_area[f];
  }
  EXPECT_NEAR(area, 2.0 * (2.0 + 4.0 + 2.0), 1e-12);  // box 2 x 1 x 2
  EXPECT_LT(s.norm(), 1e-12);
  for (int c = 0; c < m.num_cells(); ++c)
    for (int k = m.cell_face_start[c]; k < m.cell_face_start[c + 1]; ++k) {
      const int f = m.cell_faces[k];
      const double sign = m.face_owner[f] == c ? 1.0 : -1.0;
      // Outward normals: the face centroid lies on the outer side of the cell centroid.
      EXPECT_GT(sign * m.face_normal[f].dot(m.face_centroid[f] - m.centroid[c]), 0.0);
    }
}

int bandwidth(const Mesh& m) {
  int bw = 0;
  for (int f = 0; f < m.num_interior_faces(); ++f)
    bw = std::max(bw, std::abs(m.face_owner[f] - m.face_neighbour[f]));
  return bw;
}

TEST(CfdMesh, ReverseCuthillMcKeeNarrowsTheBand) {
  const std::string msh = test::mesh_from_geo("hybrid", {{"h", 0.125}}, "rcm");
  MeshOptions plain;
  plain.reorder = false;
  const Mesh a = Mesh::read(msh, plain);
  const Mesh b = Mesh::read(msh);
  std::cout << "bandwidth without reordering " << bandwidth(a) << ", with RCM " << bandwidth(b)
            << '\n';
  EXPECT_LT(bandwidth(b), bandwidth(a));
  EXPECT_EQ(a.num_cells(), b.num_cells());
}

// A hand-written MSH 4.1 file: nodes, then volume and surface elements given as text.
std::string write_msh(const std::string& name, const std::string& nodes, int num_nodes,
                      const std::string& volume_block, const std::string& surface_block,
                      int num_elements) {
  std::string path = (std::filesystem::current_path() / (name + ".msh")).string();
  std::ofstream out(path);
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n2\n2 1 \"farfield\"\n3 2 "
         "\"fluid\"\n$EndPhysicalNames\n$Entities\n0 0 1 1\n1 0 0 0 1 1 1 1 1 0\n1 0 0 0 1 1 1 1 2 "
         "0\n$EndEntities\n$Nodes\n1 "
      << num_nodes << " 1 " << num_nodes << "\n3 1 0 " << num_nodes << '\n';
  for (int i = 1; i <= num_nodes; ++i) out << i << '\n';
  out << nodes << "$EndNodes\n$Elements\n2 " << num_elements << " 1 100\n"
      << volume_block << surface_block << "$EndElements\n";
  return path;
}

const char* kTetNodes = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
const char* kTetFaces = "2 1 2 4\n11 1 3 2\n12 1 2 4\n13 1 4 3\n14 2 3 4\n";

void expect_refused(const std::string& path, std::int64_t element, const std::string& words) {
  try {
    (void)Mesh::read(path);
    FAIL() << "mesh accepted: " << path;
  } catch (const MeshError& e) {
    EXPECT_EQ(e.element(), element) << e.what();
    EXPECT_NE(std::string(e.what()).find("element " + std::to_string(element)), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(CfdMesh, AcceptsAValidTetrahedron) {
  const Mesh m =
      Mesh::read(write_msh("tet_ok", kTetNodes, 4, "3 1 4 1\n7 1 2 3 4\n", kTetFaces, 5));
  EXPECT_EQ(m.num_cells(), 1);
  EXPECT_NEAR(m.volume[0], 1.0 / 6.0, 1e-15);
}

TEST(CfdMesh, RefusesInvertedCell) {
  expect_refused(write_msh("tet_inverted", kTetNodes, 4, "3 1 4 1\n7 1 3 2 4\n", kTetFaces, 5), 7,
                 "inverted");
}

TEST(CfdMesh, RefusesDegenerateCell) {
  expect_refused(write_msh("tet_flat", "0 0 0\n1 0 0\n0 1 0\n0.3 0.3 0\n", 4,
                           "3 1 4 1\n8 1 2 3 4\n", kTetFaces, 5),
                 8, "degenerate");
}

TEST(CfdMesh, RefusesHangingFace) {
  // Only three of the four faces are on the boundary.
  expect_refused(write_msh("tet_hanging", kTetNodes, 4, "3 1 4 1\n9 1 2 3 4\n",
                           "2 1 2 3\n11 1 3 2\n12 1 2 4\n13 1 4 3\n", 4),
                 9, "hanging face");
}

TEST(CfdMesh, RefusesUnknownElementType) {
  // A 10-node tetrahedron (gmsh type 11).
  const std::string nodes =
      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n0.5 0 0\n0.5 0.5 0\n0 0.5 0\n0 0 0.5\n0.5 0 0.5\n0 0.5 0.5\n";
  expect_refused(write_msh("tet10", nodes, 10, "3 1 11 1\n42 1 2 3 4 5 6 7 8 9 10\n", kTetFaces, 5),
                 42, "unknown element type 11");
}

TEST(CfdMesh, BoundaryTypesFromNames) {
  EXPECT_EQ(bc_type_from_name("wall"), BcType::SlipWall);
  EXPECT_EQ(bc_type_from_name("wall_body"), BcType::SlipWall);
  EXPECT_EQ(bc_type_from_name("farfield"), BcType::Farfield);
  EXPECT_EQ(bc_type_from_name("inlet"), BcType::SupersonicInlet);
  EXPECT_EQ(bc_type_from_name("outlet-1"), BcType::SupersonicOutlet);
  EXPECT_EQ(bc_type_from_name("symmetry"), BcType::Symmetry);
  EXPECT_THROW((void)bc_type_from_name("walls"), std::runtime_error);
  EXPECT_THROW((void)bc_type_from_name("fluid"), std::runtime_error);
}

}  // namespace
}  // namespace ff::cfd
