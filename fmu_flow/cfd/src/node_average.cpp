#include <flexflight/cfd/node_average.hpp>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace ff::cfd {

NodeAverage::NodeAverage(const Mesh& mesh) : mesh_(mesh) {
  // Stencils: the cells around a node and, for a node on the boundary, its boundary faces (the
  // values the boundary conditions impose there).
  const Mesh& m = mesh_;
  const auto nn = m.nodes.size();
  const int nc = m.num_cells();
  const int ni = m.num_interior_faces();
  boundary_.assign(nn, 0);
  for (int f = ni; f < m.num_faces(); ++f)
    for (int k = m.face_node_start[f]; k < m.face_node_start[f + 1]; ++k)
      boundary_[static_cast<std::size_t>(m.face_nodes[k])] = 1;
  std::vector<int> count(nn + 1, 0);
  for (int c = 0; c < nc; ++c)
    for (int k = m.cell_node_start[c]; k < m.cell_node_start[c + 1]; ++k)
      ++count[m.cell_nodes[k] + 1];
  for (int f = ni; f < m.num_faces(); ++f)
    for (int k = m.face_node_start[f]; k < m.face_node_start[f + 1]; ++k)
      ++count[m.face_nodes[k] + 1];
  for (std::size_t n = 0; n < nn; ++n) count[n + 1] += count[n];
  start_ = count;
  entry_.assign(static_cast<std::size_t>(start_.back()), 0);
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (int c = 0; c < nc; ++c)
    for (int k = m.cell_node_start[c]; k < m.cell_node_start[c + 1]; ++k)
      entry_[fill[m.cell_nodes[k]]++] = c;
  // A partition's cells in the whole mesh's order, so that its node values and weights are
  // summed in the same order as on the whole mesh (bit-identical at its own cells' nodes).
  if (!m.global_cell.empty())
    for (std::size_t n = 0; n < nn; ++n)  // the node's cells so far: [start_[n], fill[n])
      std::sort(entry_.begin() + start_[n], entry_.begin() + fill[n],
                [&](int a, int b) { return m.global_cell[a] < m.global_cell[b]; });
  for (int f = ni; f < m.num_faces(); ++f)
    for (int k = m.face_node_start[f]; k < m.face_node_start[f + 1]; ++k)
      entry_[fill[m.face_nodes[k]]++] = nc + (f - ni);
  update_geometry();
}

void NodeAverage::update_geometry() {
  const Mesh& m = mesh_;
  const int nn = static_cast<int>(m.nodes.size());
  const int nc = m.num_cells();
  const int ni = m.num_interior_faces();
  weight_.assign(entry_.size(), 0.0);
  convex_.assign(static_cast<std::size_t>(nn), 1);
  exact_.assign(static_cast<std::size_t>(nn), 0);
  std::vector<Vec3> d;
  for (int n = 0; n < nn; ++n) {
    const int lo = start_[n], hi = start_[n + 1];
    if (lo == hi) continue;  // a node no cell uses
    d.resize(static_cast<std::size_t>(hi - lo));
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    Vec3 b = Vec3::Zero();
    double scale = 0.0;
    for (int k = lo; k < hi; ++k) {
      const int e = entry_[k];
      const Vec3 x = e < nc ? m.centroid[e] : m.face_centroid[ni + (e - nc)];
      d[k - lo] = x - m.nodes[n];
      scale = std::max(scale, d[k - lo].norm());
    }
    Vec3 lambda = Vec3::Zero();
    for (int k = lo; k < hi; ++k) {
      const Vec3 dk = d[k - lo] / scale;
      const double w0 = 1.0 / std::max(dk.norm(), 1e-12);
      a += w0 * dk * dk.transpose();
      b += w0 * dk;
    }
    Eigen::FullPivLU<Eigen::Matrix3d> lu(a);
    bool exact = lu.rank() == 3 && lu.rcond() > 1e-10;
    if (exact) lambda = -lu.solve(b);
    double sum = 0.0, sum0 = 0.0;
    for (int k = lo; k < hi; ++k) {
      const Vec3 dk = d[k - lo] / scale;
      const double w0 = 1.0 / std::max(dk.norm(), 1e-12);
      double factor = 1.0 + lambda.dot(dk);
      // A boundary node lies at the edge of its stencil (outside it at a corner of the domain):
      // its value is extrapolated, unclipped, so that it stays exact for a linear field.
      if (boundary_[static_cast<std::size_t>(n)] == 0 && (factor < 0.0 || factor > 2.0)) {
        factor = std::clamp(factor, 0.0, 2.0);
        exact = false;
      }
      weight_[k] = w0 * factor;
      sum += weight_[k];
      sum0 += w0;
    }
    if (sum <= 1e-3 * sum0) {  // weights that (nearly) cancel: plain inverse distance
      exact = false;
      for (int k = lo; k < hi; ++k) weight_[k] = 1.0 / std::max(d[k - lo].norm(), 1e-300);
      sum = 0.0;
      for (int k = lo; k < hi; ++k) sum += weight_[k];
    }
    for (int k = lo; k < hi; ++k) weight_[k] /= sum;
    exact_[static_cast<std::size_t>(n)] = exact ? 1 : 0;
    bool convex = true;
    for (int k = lo; k < hi; ++k) convex = convex && weight_[k] >= 0.0;
    convex_[static_cast<std::size_t>(n)] = convex ? 1 : 0;
  }
}

void NodeAverage::compute(const StateField& w, const StateField& wb, StateField& node_values,
                          ThreadPool& pool) const {
  const int nn = static_cast<int>(start_.size()) - 1;
  const int nc = mesh_.num_cells();
  node_values.resize(static_cast<std::size_t>(nn));
  pool.parallel_for(nn, [&](int begin, int end, int) {
    for (int n = begin; n < end; ++n) {
      Vec5 v = Vec5::Zero();
      for (int k = start_[n]; k < start_[n + 1]; ++k) {
        const int e = entry_[k];
        v.noalias() += weight_[k] * (e < nc ? w[e] : wb[e - nc]);
      }
      node_values[n] = v;
    }
  });
}

}  // namespace ff::cfd
