// Static aeroelasticity by the modal approach (the paper's Eq. 13, K q = Q):
// at a fixed flight state the generalised forces of quasi-steady strip
// aerodynamics are linear in the modal coordinates, Q(q) = Q0 + A q, so
//   equilibrium   (K - A) q = Q0
//   divergence    the smallest dynamic pressure at which K - (qbar/qbar0) A
//                 is singular: qbar_D = qbar0 / lambda_max, lambda_max the
//                 largest real positive eigenvalue of K^-1 A.
// A is found column by column from the generalised forces of any load model.
#pragma once

#include <Eigen/Core>

#include <functional>
#include <optional>

namespace ff::aero {

using ModalForces = std::function<Eigen::VectorXd(const Eigen::VectorXd& q)>;

struct LinearModalForces {
  Eigen::VectorXd Q0;  // Q(0)
  Eigen::MatrixXd A;   // d_q/dq (the aerodynamic stiffness, with a minus sign)
};

// Q0 and A by central differences with step h in every coordinate (exact for
// loads linear in q).
LinearModalForces linearise(const ModalForces& forces, Eigen::Index n_modes, double h = 1e-6);

// K: modal stiffnesses (diagonal, > 0). Throws std::invalid_argument on sizes
// or a K <= 0; std::runtime_error when K - A is singular.
Eigen::VectorXd static_equilibrium(const Eigen::VectorXd& K, const LinearModalForces& f);

// The dynamic pressure of divergence, when A was taken at dynamic pressure
// qbar0; empty when no real positive eigenvalue exists (no divergence).
std::optional<double> divergence_dynamic_pressure(const Eigen::VectorXd& K,
                                                  const Eigen::MatrixXd& A, double qbar0);

}  // namespace ff::aero
