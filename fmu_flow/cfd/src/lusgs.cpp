#include <flexflight/cfd/lusgs.hpp>

#include <algorithm>
#include <atomic>

namespace ff::cfd {

LuSgs::LuSgs(const Mesh& mesh, const Gas& gas, int blocks, double omega, int cells)
    : mesh_(mesh), gas_(gas), omega_(omega) {
  const int n = cells >= 0 ? std::min(cells, mesh.num_cells()) : mesh.num_cells();
  const int nb = std::max(1, std::min(blocks, n));
  for (int b = 0; b <= nb; ++b)
    block_start_.push_back(static_cast<int>(static_cast<long long>(n) * b / nb));
  // Far-field and outflow faces: their ghost state is built from the cell's own, so the face's
  // whole Jacobian acts on the cell and none of it on a neighbour: omega lambda, not half of it,
  // goes into the diagonal. With the half, cells with two or three far-field faces (the corners
  // of a box at incidence) went into a period-2 cycle (AIM-7, alpha = 2 deg: the residual
  // stalled at 2.6 orders). Walls, symmetry planes and inflow keep the half. On walls the
  // whole would be consistent too (a mirrored ghost), and it removes the period-2 cycle at the
  // base's edge next to a fin's trailing edge at alpha = 0 (ARL 227k cells: 3.6 orders instead
  // of 2.7, loads steady to 7.8e-6 instead of 1.8e-5), but it makes the coarse closed body of
  // cfd_distributed_case (3335 tets, alpha = 2 deg, limiter never frozen) diverge.
  const int ni = mesh.num_interior_faces();
  face_weight_.assign(static_cast<std::size_t>(mesh.num_faces()), 1.0);
  for (int f = ni; f < mesh.num_faces(); ++f) {
    const BcType t = mesh.patches[static_cast<std::size_t>(mesh.face_patch[f])].type;
    if (t == BcType::Farfield || t == BcType::SupersonicOutlet) face_weight_[f] = 2.0;
  }
}

void LuSgs::solve(const StateField& u, const StateField& rhs, const std::vector<double>& diagonal,
                  const std::vector<double>& face_lambda,
                  const std::vector<double>& face_grid_speed, StateField& du,
                  ThreadPool& pool) const {
  du.resize(u.size());
  // The blocks go to the threads first come, first served.
  std::atomic<int> next{0};
  pool.run([&](int) {
    for (int b = next.fetch_add(1); b < blocks(); b = next.fetch_add(1))
      sweep_block(b, u, rhs, diagonal, face_lambda, face_grid_speed, du);
  });
}

void LuSgs::sweep_block(int block, const StateField& u, const StateField& rhs,
                        const std::vector<double>& diag, const std::vector<double>& face_lambda,
                        const std::vector<double>& vgn, StateField& du) const {
  const Mesh& m = mesh_;
  const int lo = block_start_[static_cast<std::size_t>(block)];
  const int hi = block_start_[static_cast<std::size_t>(block) + 1];
  const double w = omega_;
  std::vector<double> d(static_cast<std::size_t>(hi - lo));
  // Diagonal: V/dt + 0.5 omega sum(weight lambda S), weight 2 on far-field and outflow faces.
  for (int c = lo; c < hi; ++c) {
    double l = 0.0;
    for (int k = m.cell_face_start[c]; k < m.cell_face_start[c + 1]; ++k) {
      const int f = m.cell_faces[k];
      l += face_weight_[f] * face_lambda[f];
    }
    d[static_cast<std::size_t>(c - lo)] = diag[c] + 0.5 * w * l;
  }
  // Off-diagonal product 0.5 A(U_j) dU_j S_ij - 0.5 omega lambda dU_j (exact Jacobian product).
  auto off_diagonal = [&](int c, int f, int j) -> Vec5 {
    const double sign = m.face_owner[f] == c ? 1.0 : -1.0;
    const Vec3 n = sign * m.face_normal[f];
    const double g = sign * vgn[f];
    const Vec5 df = euler_jacobian_product(gas_, u[j], du[j], n, g);
    return 0.5 * (df * m.face_area[f] - w * face_lambda[f] * du[j]);
  };
  for (int c = lo; c < hi; ++c) {  // forward (lower) sweep
    Vec5 s = rhs[c];
    for (int k = m.cell_face_start[c]; k < m.cell_face_start[c + 1]; ++k) {
      const int f = m.cell_faces[k];
      const int j = m.face_owner[f] == c ? m.face_neighbour[f] : m.face_owner[f];
      if (j >= lo && j < c) s -= off_diagonal(c, f, j);
    }
    du[c] = s / d[static_cast<std::size_t>(c - lo)];
  }
  for (int c = hi - 1; c >= lo; --c) {  // backward (upper) sweep
    Vec5 s = Vec5::Zero();
    bool any = false;
    for (int k = m.cell_face_start[c]; k < m.cell_face_start[c + 1]; ++k) {
      const int f = m.cell_faces[k];
      const int j = m.face_owner[f] == c ? m.face_neighbour[f] : m.face_owner[f];
      if (j > c && j < hi) {
        s += off_diagonal(c, f, j);
        any = true;
      }
    }
    if (any) du[c] -= s / d[static_cast<std::size_t>(c - lo)];
  }
}

}  // namespace ff::cfd
