#pragma once
// Convergence of the loads over the sub-iterations of one physical step (dual time): the error
// left in the loads, estimated from their successive changes as for a linearly converging
// iteration. With d_k the change of sub-iteration k (relative, below) and rho the largest of the
// last three contractions d_j / d_(j-1), j = k-2..k (all relative to the loads after k), the
// loads are e_k = d_k rho / (1 - rho) from the step's converged loads: exactly so for a
// geometric approach, and an upper bound while the contraction is at most rho. The sub-iterations
// of dual time do not converge monotonically (a change can grow again a few sub-iterations on),
// hence the largest of three; e_k is infinite until four changes are known and while rho >= 1.
//
// Relative change d_k = max(|dF| / |F|, |dM| / (|M| + |F| l), max_i |dQ_i| / (max_i |Q_i| +
// |F| phi)), F, M, Q the loads after sub-iteration k: l (the body's diameter, or span) and phi (the
// largest mode-shape displacement on the wall) keep a vanishing moment or generalised force from
// making round-off look like a change.
#include <Eigen/Core>
#include <deque>

namespace ff::flow {

class LoadConvergence {
 public:
  /// moment_arm > 0 (m; the body's diameter or span: a moment change of d |F| moment_arm moves
  /// the centre of pressure by d of it); mode_scale >= 0 (m per unit modal coordinate; 0
  /// without modes).
  LoadConvergence(double moment_arm, double mode_scale);

  /// Forgets the previous step's loads.
  void start();
  /// The loads after a sub-iteration; returns the estimated error e_k.
  double add(const Eigen::Vector3d& force, const Eigen::Vector3d& moment,
             const Eigen::VectorXd& generalised);
  /// The last estimate (infinite before two changes).
  [[nodiscard]] double error() const { return error_; }

 private:
  double moment_arm_, mode_scale_;
  int count_ = 0;
  struct Change {
    Eigen::Vector3d force, moment;
    Eigen::VectorXd generalised;
  };
  static constexpr std::size_t kWindow = 3;  ///< contractions the estimate takes the largest of

  Eigen::Vector3d force_, moment_;  ///< the last loads
  Eigen::VectorXd generalised_;
  std::deque<Change> changes_;  ///< the last kWindow + 1 changes, newest first
  double error_;
};

}  // namespace ff::flow
