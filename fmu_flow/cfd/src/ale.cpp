#include <flexflight/cfd/ale.hpp>

#include <span>
#include <stdexcept>
#include <string>

#include <flexflight/cfd/mesh_geometry.hpp>

namespace ff::cfd {
namespace {

/// Contribution of one oriented polygon (fanned about its node mean) to the volume of a closed
/// polyhedron, relative to the point ref.
double polygon_volume(std::span<const Vec3> x, const Vec3& ref) {
  const std::size_t n = x.size();
  Vec3 fc = Vec3::Zero();
  for (const Vec3& p : x) fc += p;
  fc /= static_cast<double>(n);
  double v = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    v += (x[k] - fc).cross(x[(k + 1) % n] - fc).dot(fc - ref) / 6.0;
  return v;
}

}  // namespace

void update_mesh_geometry(Mesh& mesh, const std::vector<Vec3>& nodes) {
  if (nodes.size() != mesh.nodes.size())
    throw std::invalid_argument("update_mesh_geometry: " + std::to_string(nodes.size()) +
                                " node positions for a mesh of " +
                                std::to_string(mesh.nodes.size()) + " nodes");
  mesh.nodes = nodes;
  std::vector<Vec3> x;
  for (int c = 0; c < mesh.num_cells(); ++c) {
    x.clear();
    for (int k = mesh.cell_node_start[c]; k < mesh.cell_node_start[c + 1]; ++k)
      x.push_back(nodes[static_cast<std::size_t>(mesh.cell_nodes[k])]);
    const CellGeometry g = cell_geometry(mesh.cell_type[c], x);
    if (!(g.min_sub_volume > 0.0))
      throw MeshError("moving mesh: element " + std::to_string(mesh.element_tag[c]) +
                          " inverted or flat (smallest sub-volume " +
                          std::to_string(g.min_sub_volume) + ")",
                      mesh.element_tag[c]);
    mesh.volume[c] = g.volume;
    mesh.centroid[c] = g.centroid;
  }
  for (int f = 0; f < mesh.num_faces(); ++f) {
    x.clear();
    for (int k = mesh.face_node_start[f]; k < mesh.face_node_start[f + 1]; ++k)
      x.push_back(nodes[static_cast<std::size_t>(mesh.face_nodes[k])]);
    const FaceGeometry g = face_geometry(x);
    mesh.face_area[f] = g.area_vector.norm();
    if (!(mesh.face_area[f] > 0.0))
      throw MeshError("moving mesh: element " +
                          std::to_string(mesh.element_tag[mesh.face_owner[f]]) +
                          ": face of zero area",
                      mesh.element_tag[mesh.face_owner[f]]);
    mesh.face_normal[f] = g.area_vector / mesh.face_area[f];
    mesh.face_centroid[f] = g.centroid;
  }
}

double face_swept_volume(const Mesh& mesh, int face, const std::vector<Vec3>& x0,
                         const std::vector<Vec3>& x1) {
  const int start = mesh.face_node_start[face];
  const int n = mesh.face_node_start[face + 1] - start;
  Vec3 top[4], bottom[4];
  Vec3 ref = Vec3::Zero();
  for (int k = 0; k < n; ++k) {
    const auto node = static_cast<std::size_t>(mesh.face_nodes[start + k]);
    top[k] = x1[node];
    bottom[n - 1 - k] = x0[node];  // reversed: the old face bounds the region from behind
    ref += x0[node] + x1[node];
  }
  ref /= 2.0 * n;
  double v = polygon_volume(std::span<const Vec3>(top, static_cast<std::size_t>(n)), ref) +
             polygon_volume(std::span<const Vec3>(bottom, static_cast<std::size_t>(n)), ref);
  for (int k = 0; k < n; ++k) {
    const auto a = static_cast<std::size_t>(mesh.face_nodes[start + k]);
    const auto b = static_cast<std::size_t>(mesh.face_nodes[start + (k + 1) % n]);
    const Vec3 side[4] = {x0[a], x0[b], x1[b], x1[a]};  // outward for a counter-clockwise face
    v += polygon_volume(side, ref);
  }
  return v;
}

AleGeometry::AleGeometry(Mesh& mesh)
    : mesh_(mesh),
      x_nm1_(mesh.nodes),
      x_n_(mesh.nodes),
      vol_n_(mesh.volume),
      vol_nm1_(mesh.volume),
      swept_prev_(static_cast<std::size_t>(mesh.num_faces()), 0.0),
      swept_(static_cast<std::size_t>(mesh.num_faces()), 0.0) {}

void AleGeometry::set_next_nodes(std::vector<Vec3> nodes, std::vector<Vec3> velocities) {
  if (nodes.size() != mesh_.nodes.size())
    throw std::invalid_argument("moving mesh: " + std::to_string(nodes.size()) +
                                " node positions for a mesh of " +
                                std::to_string(mesh_.nodes.size()) + " nodes");
  if (!velocities.empty() && velocities.size() != nodes.size())
    throw std::invalid_argument("moving mesh: " + std::to_string(velocities.size()) +
                                " node velocities for " + std::to_string(nodes.size()) + " nodes");
  next_ = std::move(nodes);
  next_velocity_ = std::move(velocities);
  pending_ = true;
}

void AleGeometry::advance(double dt, bool bdf2, GridFlux mode, std::vector<double>& vgn,
                          std::vector<Vec3>& vg) {
  const std::vector<Vec3> x1 = pending_ ? next_ : mesh_.nodes;
  // Levels shift: n-1 <- n <- current.
  x_nm1_ = x_n_;
  x_n_ = mesh_.nodes;
  vol_nm1_ = vol_n_;
  vol_n_ = mesh_.volume;
  swept_prev_.swap(swept_);
  const int nf = mesh_.num_faces();
  for (int f = 0; f < nf; ++f)
    swept_[static_cast<std::size_t>(f)] = face_swept_volume(mesh_, f, x_n_, x1);
  update_mesh_geometry(mesh_, x1);
  // Node velocities at n+1: given, or the BDF difference of the positions.
  std::vector<Vec3> v = next_velocity_;
  if (v.empty() || !pending_) {
    v.resize(x1.size());
    for (std::size_t i = 0; i < x1.size(); ++i)
      v[i] = bdf2 ? Vec3((1.5 * x1[i] - 2.0 * x_n_[i] + 0.5 * x_nm1_[i]) / dt)
                  : Vec3((x1[i] - x_n_[i]) / dt);
  }
  pending_ = false;
  next_velocity_.clear();
  vgn.resize(static_cast<std::size_t>(nf));
  vg.resize(static_cast<std::size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    const auto fi = static_cast<std::size_t>(f);
    Vec3 mean = Vec3::Zero();
    const int s = mesh_.face_node_start[f], e = mesh_.face_node_start[f + 1];
    for (int k = s; k < e; ++k) mean += v[static_cast<std::size_t>(mesh_.face_nodes[k])];
    mean /= static_cast<double>(e - s);
    const Vec3& n = mesh_.face_normal[f];
    if (mode == GridFlux::SweptVolume) {
      const double dv = bdf2 ? 1.5 * swept_[fi] - 0.5 * swept_prev_[fi] : swept_[fi];
      vgn[fi] = dv / (dt * mesh_.face_area[f]);
    } else {
      vgn[fi] = mean.dot(n);
    }
    vg[fi] = mean + (vgn[fi] - mean.dot(n)) * n;
  }
}

}  // namespace ff::cfd
