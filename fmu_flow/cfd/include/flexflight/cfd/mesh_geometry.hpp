#pragma once
// Local topology of the four cell types and the geometry of faces and cells.
#include <array>
#include <span>

#include <flexflight/cfd/mesh.hpp>

namespace ff::cfd {

/// Faces of a cell type in gmsh local node numbers, each counter-clockwise seen from outside.
struct CellTopology {
  int num_nodes = 0;
  int num_faces = 0;
  std::array<std::array<int, 4>, 6> faces{};  ///< -1 pads triangles
  std::array<int, 6> face_size{};
};

[[nodiscard]] const CellTopology& cell_topology(CellType type);
[[nodiscard]] CellType cell_type_from_gmsh(int gmsh_type);
/// "tetrahedron", "pyramid", "prism" or "hexahedron", for messages.
[[nodiscard]] const char* cell_type_name(CellType type);

struct FaceGeometry {
  Vec3 area_vector = Vec3::Zero();  ///< |S| = area, direction by the node order
  Vec3 centroid = Vec3::Zero();
};

/// Triangle or (possibly warped) quadrilateral; the area vector is exact for the bilinear face.
[[nodiscard]] FaceGeometry face_geometry(std::span<const Vec3> x);

struct CellGeometry {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
  double min_sub_volume = 0.0;  ///< smallest signed tetrahedron of the decomposition
};

/// Volume and centroid by decomposition into tetrahedra (node mean, face centroid, face edge);
/// a negative min_sub_volume means an inverted or tangled cell.
[[nodiscard]] CellGeometry cell_geometry(CellType type, std::span<const Vec3> x);

}  // namespace ff::cfd
