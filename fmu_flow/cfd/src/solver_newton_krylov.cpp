// Solver::newton_krylov_step: the Newton–Krylov increment of one pseudo-time iteration.
#include <flexflight/cfd/solver.hpp>

#include <algorithm>
#include <cmath>

namespace ff::cfd {
namespace {
// Size of the finite-difference perturbation, relative to each equation's state scale.
constexpr double kPerturbation = 1e-7;
}  // namespace

void Solver::newton_krylov_step(double cfl, double physical_dt, double bdf_a) {
  const int nc = mesh_.num_cells();
  const auto cells = static_cast<std::size_t>(nc);
  // r_ holds -R*(u) and diag_ the pseudo-time plus physical-time diagonal (iterate()).
  const auto& lsum = spatial_.cell_spectral_radius();
  // State scale per equation (mass, momentum vector, energy): the RMS over the cells.
  Vec5 scale = Vec5::Zero();
  for (const Vec5& u : u_) {
    scale[0] += u[0] * u[0];
    scale[1] += u.segment<3>(1).squaredNorm();
    scale[4] += u[4] * u[4];
  }
  scale = (scale / static_cast<double>(nc)).cwiseSqrt().cwiseMax(1e-300);
  scale[2] = scale[3] = scale[1];
  // Residual weight: R*/V relative to the state scale, as the monitored RMS residual.
  krylov_weight_.resize(cells);
  for (int c = 0; c < nc; ++c) krylov_weight_[c] = scale.cwiseInverse() / mesh_.volume[c];
  perturbed_.resize(cells);

  // (V/dtau + dR*/dU) v, R* differenced about u_ with the limiter values held.
  const KrylovSolver::Product jacobian = [&](const StateField& v, StateField& out) {
    double norm = 0.0;
    for (const Vec5& x : v) norm += x.cwiseQuotient(scale).squaredNorm();
    norm = std::sqrt(norm / static_cast<double>(nc));
    out.resize(cells);
    if (!(norm > 0.0)) {
      std::fill(out.begin(), out.end(), Vec5::Zero());
      return;
    }
    const double eps = kPerturbation / norm;
    pool_.parallel_for(nc, [&](int b, int e, int) {
      for (int c = b; c < e; ++c) perturbed_[c] = u_[c] + eps * v[c];
    });
    spatial_.linearised_residual(perturbed_, perturbed_residual_);
    if (physical_dt > 0.0) physical_source(perturbed_, perturbed_residual_, physical_dt, bdf_a);
    pool_.parallel_for(nc, [&](int b, int e, int) {
      for (int c = b; c < e; ++c) {
        const double pseudo = lsum[c] / (cfl * cfl_factor_[c]);
        // r_ = -R*(u), so R*(u + eps v) - R*(u) = perturbed + r_
        out[c] = pseudo * v[c] + (perturbed_residual_[c] + r_[c]) / eps;
      }
    });
  };
  const KrylovSolver::Product lusgs = [&](const StateField& rhs, StateField& out) {
    // (linearised_residual leaves the spectral radii those of u_)
    lusgs_.solve(u_, rhs, diag_, spatial_.face_spectral_radius(), spatial_.face_grid_speed(), out,
                 pool_);
  };
  const KrylovSolver::Result result =
      krylov_->solve(jacobian, lusgs, r_, krylov_weight_, options_.krylov_tolerance, du_);
  krylov_iterations_ += result.iterations;
  // GMRES, from zero, could not lower the residual at all: the LU-SGS increment instead.
  if (!result.reduced) lusgs(r_, du_);
}

}  // namespace ff::cfd
