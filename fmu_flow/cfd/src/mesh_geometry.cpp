#include <flexflight/cfd/mesh_geometry.hpp>

#include <stdexcept>

namespace ff::cfd {

const CellTopology& cell_topology(CellType type) {
  // gmsh reference elements; faces ordered counter-clockwise seen from outside.
  static const CellTopology tet{
      4, 4, {{{0, 2, 1, -1}, {0, 1, 3, -1}, {0, 3, 2, -1}, {1, 2, 3, -1}}}, {3, 3, 3, 3}};
  static const CellTopology pyramid{
      5,
      5,
      {{{0, 3, 2, 1}, {0, 1, 4, -1}, {1, 2, 4, -1}, {2, 3, 4, -1}, {3, 0, 4, -1}}},
      {4, 3, 3, 3, 3}};
  static const CellTopology prism{
      6,
      5,
      {{{0, 2, 1, -1}, {3, 4, 5, -1}, {0, 1, 4, 3}, {1, 2, 5, 4}, {0, 3, 5, 2}}},
      {3, 3, 4, 4, 4}};
  static const CellTopology hex{
      8,
      6,
      {{{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}},
      {4, 4, 4, 4, 4, 4}};
  switch (type) {
    case CellType::Tet:
      return tet;
    case CellType::Pyramid:
      return pyramid;
    case CellType::Prism:
      return prism;
    case CellType::Hex:
      return hex;
  }
  return tet;
}

const char* cell_type_name(CellType type) {
  switch (type) {
    case CellType::Tet:
      return "tetrahedron";
    case CellType::Pyramid:
      return "pyramid";
    case CellType::Prism:
      return "prism";
    case CellType::Hex:
      return "hexahedron";
  }
  return "cell";
}

CellType cell_type_from_gmsh(int gmsh_type) {
  switch (gmsh_type) {
    case kTet4:
      return CellType::Tet;
    case kPyramid5:
      return CellType::Pyramid;
    case kPrism6:
      return CellType::Prism;
    case kHex8:
      return CellType::Hex;
    default:
      throw std::invalid_argument("not a volume element type");
  }
}

FaceGeometry face_geometry(std::span<const Vec3> x) {
  FaceGeometry g;
  if (x.size() == 3) {
    g.area_vector = 0.5 * (x[1] - x[0]).cross(x[2] - x[0]);
    g.centroid = (x[0] + x[1] + x[2]) / 3.0;
    return g;
  }
  g.area_vector = 0.5 * (x[2] - x[0]).cross(x[3] - x[1]);
  const Vec3 mean = 0.25 * (x[0] + x[1] + x[2] + x[3]);
  const double a2 = g.area_vector.squaredNorm();
  double wsum = 0.0;
  Vec3 c = Vec3::Zero();
  for (std::size_t k = 0; k < 4; ++k) {
    const Vec3& a = x[k];
    const Vec3& b = x[(k + 1) % 4];
    const double w = a2 > 0.0 ? (a - mean).cross(b - mean).dot(g.area_vector) : 1.0;
    c += w * (mean + a + b) / 3.0;
    wsum += w;
  }
  g.centroid = wsum != 0.0 ? Vec3(c / wsum) : mean;
  return g;
}

CellGeometry cell_geometry(CellType type, std::span<const Vec3> x) {
  const CellTopology& topo = cell_topology(type);
  Vec3 mean = Vec3::Zero();
  for (int k = 0; k < topo.num_nodes; ++k) mean += x[static_cast<std::size_t>(k)];
  mean /= topo.num_nodes;
  CellGeometry g;
  g.min_sub_volume = 1e300;
  Vec3 moment = Vec3::Zero();
  for (int f = 0; f < topo.num_faces; ++f) {
    const auto fi = static_cast<std::size_t>(f);
    const int n = topo.face_size[fi];
    Vec3 fc = Vec3::Zero();
    for (int k = 0; k < n; ++k)
      fc += x[static_cast<std::size_t>(topo.faces[fi][static_cast<std::size_t>(k)])];
    fc /= n;
    for (int k = 0; k < n; ++k) {
      const Vec3& a = x[static_cast<std::size_t>(topo.faces[fi][static_cast<std::size_t>(k)])];
      const Vec3& b =
          x[static_cast<std::size_t>(topo.faces[fi][static_cast<std::size_t>((k + 1) % n)])];
      const double v = (a - fc).cross(b - fc).dot(fc - mean) / 6.0;
      g.volume += v;
      g.min_sub_volume = std::min(g.min_sub_volume, v);
      moment += v * 0.25 * (mean + fc + a + b);
    }
  }
  g.centroid = g.volume != 0.0 ? Vec3(moment / g.volume) : mean;
  return g;
}

}  // namespace ff::cfd
