#pragma once
// Restarted GMRES (SUNDIALS SPGMR) on cell fields, matrix-free: the operator and the right
// preconditioner are callbacks. Used for the Newton step of the implicit pseudo-time iteration
// (Solver, SolverOptions::krylov_vectors), where the operator is a finite-difference
// Jacobian-vector product of the residual and the preconditioner the LU-SGS sweep.
#include <functional>
#include <memory>

#include <flexflight/cfd/types.hpp>

namespace ff::cfd {

class KrylovSolver {
 public:
  /// out = A v (or out = M^-1 v for the preconditioner); both fields hold `cells` states.
  using Product = std::function<void(const StateField& v, StateField& out)>;

  struct Result {
    int iterations = 0;          ///< Krylov iterations (operator products)
    double residual_norm = 0.0;  ///< scaled residual norm at the end
    double initial_norm = 0.0;   ///< scaled norm of the right-hand side
    bool converged = false;      ///< the relative tolerance was met
    bool reduced = false;        ///< the residual fell, if not to the tolerance
  };

  /// cells: length of the fields; krylov_vectors: GMRES's subspace size (restart length);
  /// restarts: how many times it may restart.
  KrylovSolver(int cells, int krylov_vectors, int restarts = 0);
  ~KrylovSolver();
  KrylovSolver(const KrylovSolver&) = delete;
  KrylovSolver& operator=(const KrylovSolver&) = delete;

  /// Solves A x = b, right-preconditioned by M, from x = 0, to ||b - A x|| <= tolerance ||b|| in
  /// the 2-norm weighted by `weight` per cell and equation (weight[c][k] multiplies entry k of
  /// cell c). Throws std::runtime_error when SPGMR fails unrecoverably (a callback's failure).
  Result solve(const Product& apply, const Product& precondition, const StateField& b,
               const StateField& weight, double tolerance, StateField& x);

  [[nodiscard]] int krylov_vectors() const { return krylov_vectors_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int krylov_vectors_;
};

}  // namespace ff::cfd
