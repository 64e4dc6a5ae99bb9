#include <flexflight/motion/mesh_validity.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <sstream>

#include <flexflight/cfd/mesh_geometry.hpp>

namespace ff::motion {

namespace {

using ff::cfd::CellType;
std::size_t at(int i) { return static_cast<std::size_t>(i); }

// Corners in gmsh local numbers: corner, then three neighbours in right-handed order.
struct Corners {
  int count = 0;
  std::array<std::array<int, 4>, 8> c{};
};

const Corners& corners(CellType type) {
  static const Corners tet{1, {{{0, 1, 2, 3}}}};
  static const Corners pyramid{4, {{{0, 1, 3, 4}, {1, 2, 0, 4}, {2, 3, 1, 4}, {3, 0, 2, 4}}}};
  static const Corners prism{
      6, {{{0, 1, 2, 3}, {1, 2, 0, 4}, {2, 0, 1, 5}, {3, 5, 4, 0}, {4, 3, 5, 1}, {5, 4, 3, 2}}}};
  static const Corners hex{8,
                           {{{0, 1, 3, 4},
                             {1, 2, 0, 5},
                             {2, 3, 1, 6},
                             {3, 0, 2, 7},
                             {4, 7, 5, 0},
                             {5, 4, 6, 1},
                             {6, 5, 7, 2},
                             {7, 6, 4, 3}}}};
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

}  // namespace

MeshValidity::MeshValidity(const ff::cfd::Mesh& mesh, const std::vector<Vec3>& reference_nodes)
    : mesh_(&mesh), reference_(reference_nodes) {
  start_.reserve(at(mesh.num_cells()) + 1);
  start_.push_back(0);
  for (int c = 0; c < mesh.num_cells(); ++c) {
    measures(c, reference_, reference_measure_);
    start_.push_back(static_cast<int>(reference_measure_.size()));
  }
}

void MeshValidity::measures(int c, const std::vector<Vec3>& x, std::vector<double>& out) const {
  const CellType type = mesh_->cell_type[at(c)];
  const int* nodes = &mesh_->cell_nodes[at(mesh_->cell_node_start[at(c)])];
  std::array<Vec3, 8> p;
  const auto& topo = ff::cfd::cell_topology(type);
  for (int k = 0; k < topo.num_nodes; ++k) p[at(k)] = x[at(nodes[k])];
  const Corners& cs = corners(type);
  for (int k = 0; k < cs.count; ++k) {
    const auto& q = cs.c[at(k)];
    const Vec3& o = p[at(q[0])];
    out.push_back((p[at(q[1])] - o).dot((p[at(q[2])] - o).cross(p[at(q[3])] - o)));
  }
  // Subtetrahedra of the solver's decomposition (node mean, face centroid, face edge).
  Vec3 mean = Vec3::Zero();
  for (int k = 0; k < topo.num_nodes; ++k) mean += p[at(k)];
  mean /= topo.num_nodes;
  for (int f = 0; f < topo.num_faces; ++f) {
    const int n = topo.face_size[at(f)];
    Vec3 fc = Vec3::Zero();
    for (int k = 0; k < n; ++k) fc += p[at(topo.faces[at(f)][at(k)])];
    fc /= n;
    for (int k = 0; k < n; ++k) {
      const Vec3& a = p[at(topo.faces[at(f)][at(k)])];
      const Vec3& b = p[at(topo.faces[at(f)][at((k + 1) % n)])];
      out.push_back((a - fc).cross(b - fc).dot(fc - mean) / 6.0);
    }
  }
}

CellQuality MeshValidity::worst(const std::vector<Vec3>& nodes) const {
  CellQuality q;
  q.min_ratio = 1e300;
  std::vector<double> m;
  for (int c = 0; c < mesh_->num_cells(); ++c) {
    m.clear();
    measures(c, nodes, m);
    double ratio = 1e300;
    for (std::size_t k = 0; k < m.size(); ++k)
      ratio = std::min(ratio, m[k] / reference_measure_[at(start_[at(c)]) + k]);
    if (ratio < q.min_ratio) {
      q.min_ratio = ratio;
      q.cell = c;
    }
  }
  if (q.cell < 0) return q;
  const auto c = at(q.cell);
  std::array<Vec3, 8> x0, x1;
  const auto type = mesh_->cell_type[c];
  const int n = ff::cfd::cell_topology(type).num_nodes;
  for (int k = 0; k < n; ++k) {
    const auto node = at(mesh_->cell_nodes[at(mesh_->cell_node_start[c] + k)]);
    x0[at(k)] = reference_[node];
    x1[at(k)] = nodes[node];
    q.max_displacement = std::max(q.max_displacement, (nodes[node] - reference_[node]).norm());
  }
  q.reference_volume = ff::cfd::cell_geometry(type, {x0.data(), at(n)}).volume;
  q.volume = ff::cfd::cell_geometry(type, {x1.data(), at(n)}).volume;
  q.cell_size = std::cbrt(std::abs(q.reference_volume));
  return q;
}

void MeshValidity::require(const std::vector<Vec3>& nodes) const {
  const CellQuality q = worst(nodes);
  if (q.cell < 0 || q.min_ratio > min_ratio_) return;
  const auto c = at(q.cell);
  std::ostringstream msg;
  msg << "mesh motion: cell " << q.cell << " (gmsh element " << mesh_->element_tag[c] << ", "
      << ff::cfd::cell_type_name(mesh_->cell_type[c])
      << ") is inverted after the deformation: volume " << q.volume << " m^3 (was "
      << q.reference_volume << "), smallest corner Jacobian or "
      << "sub-volume " << q.min_ratio << " of its reference value; its nodes moved up to "
      << q.max_displacement << " m = " << q.max_displacement / q.cell_size << " cell sizes";
  throw MeshMotionError(msg.str(), q.cell, mesh_->element_tag[c]);
}

}  // namespace ff::motion
