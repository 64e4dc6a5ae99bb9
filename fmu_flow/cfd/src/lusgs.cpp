#include "ff/cfd/lusgs.hpp"

#include <algorithm>
#include <atomic>

namespace ff::cfd {

LuSgs::LuSgs(const Mesh& mesh, const Gas& gas, int blocks, double omega)
    : mesh_(mesh), gas_(gas), omega_(omega) {
  const int nb = std::max(1, std::min(blocks, mesh.numCells()));
  for (int b = 0; b <= nb; ++b)
    blockStart_.push_back(static_cast<int>(static_cast<long long>(mesh.numCells()) * b / nb));
}

void LuSgs::solve(const StateField& u, const StateField& rhs, const std::vector<double>& diagonal,
                  const std::vector<double>& faceLambda, const std::vector<double>& faceGridSpeed,
                  StateField& du, ThreadPool& pool) const {
  du.resize(u.size());
  // The blocks go to the threads first come, first served.
  std::atomic<int> next{0};
  pool.run([&](int) {
    for (int b = next.fetch_add(1); b < blocks(); b = next.fetch_add(1))
      sweepBlock(b, u, rhs, diagonal, faceLambda, faceGridSpeed, du);
  });
}

void LuSgs::sweepBlock(int block, const StateField& u, const StateField& rhs,
                       const std::vector<double>& diag, const std::vector<double>& faceLambda,
                       const std::vector<double>& vgn, StateField& du) const {
  const Mesh& m = mesh_;
  const int lo = blockStart_[static_cast<std::size_t>(block)];
  const int hi = blockStart_[static_cast<std::size_t>(block) + 1];
  const double w = omega_;
  std::vector<double> d(static_cast<std::size_t>(hi - lo));
  // Diagonal: V/dt + 0.5 omega sum(lambda S).
  for (int c = lo; c < hi; ++c) {
    double l = 0.0;
    for (int k = m.cellFaceStart[c]; k < m.cellFaceStart[c + 1]; ++k)
      l += faceLambda[m.cellFaces[k]];
    d[static_cast<std::size_t>(c - lo)] = diag[c] + 0.5 * w * l;
  }
  // Off-diagonal product 0.5 A(U_j) dU_j S_ij - 0.5 omega lambda dU_j (exact Jacobian product).
  auto offDiagonal = [&](int c, int f, int j) -> Vec5 {
    const double sign = m.faceOwner[f] == c ? 1.0 : -1.0;
    const Vec3 n = sign * m.faceNormal[f];
    const double g = sign * vgn[f];
    const Vec5 df = eulerJacobianProduct(gas_, u[j], du[j], n, g);
    return 0.5 * (df * m.faceArea[f] - w * faceLambda[f] * du[j]);
  };
  for (int c = lo; c < hi; ++c) {  // forward (lower) sweep
    Vec5 s = rhs[c];
    for (int k = m.cellFaceStart[c]; k < m.cellFaceStart[c + 1]; ++k) {
      const int f = m.cellFaces[k];
      const int j = m.faceOwner[f] == c ? m.faceNeighbour[f] : m.faceOwner[f];
      if (j >= lo && j < c) s -= offDiagonal(c, f, j);
    }
    du[c] = s / d[static_cast<std::size_t>(c - lo)];
  }
  for (int c = hi - 1; c >= lo; --c) {  // backward (upper) sweep
    Vec5 s = Vec5::Zero();
    bool any = false;
    for (int k = m.cellFaceStart[c]; k < m.cellFaceStart[c + 1]; ++k) {
      const int f = m.cellFaces[k];
      const int j = m.faceOwner[f] == c ? m.faceNeighbour[f] : m.faceOwner[f];
      if (j > c && j < hi) {
        s += offDiagonal(c, f, j);
        any = true;
      }
    }
    if (any) du[c] -= s / d[static_cast<std::size_t>(c - lo)];
  }
}

}  // namespace ff::cfd
