// The slender-body strip model: the body and its fins cut into strips, each
// carrying a normal force from its local incidence; the axial force from a
// drag table.
//   body strip [x_a, x_b]:  f = -qbar S_ref n_b c / V,  n_b = 2 (S(x_b) - S(x_a)) / S_ref
//                           (slender-body theory; c the local cross-flow velocity (y, z))
//   fin strip (spanwise):   f = -qbar K cn(M) dA (c_n / V - delta) e_n
//                           (panel slope of fin_theory.hpp, interference K, e_n the
//                            panel normal, delta = cant + deflection)
//   crossflow strip [x_a, x_b] (only when the drag table has CDc > 0):
//                           f = -qbar CDc(M) A_p |c| c / V^2
//                           (viscous crossflow, Allen & Perkins: A_p the strip's
//                            planform area, CDc = eta c_dc; the nonlinear normal
//                            force of large yaw)
// The local cross-flow at a strip whose point is r (body axes, from the
// centroid) includes the rotation rates and the elastic state of its station:
//   c = v_B + omega_B x r + u_dot_el - theta_el x v_B      (components normal to the axis)
// with theta_el = (0, theta_y, theta_z) the elastic rotation of the section
// and u_dot_el = (0, y_dot, z_dot) its elastic velocity (modal issue:
// theta = sum Phi'_i q_i, u_dot = sum Phi_i q_dot_i).
// Outputs F_B, M_B about the centroid and every strip's force, from which the
// generalised forces Q_i = sum_strips f . Phi_i follow.
#pragma once

#include <flexflight/aero/coefficient_table.hpp>
#include <flexflight/aero/flight_condition.hpp>
#include <flexflight/aero/geometry.hpp>

#include <Eigen/Core>

#include <span>
#include <vector>

namespace ff::aero {

struct Strip {
  enum class Kind { Body, Fin, Crossflow };
  Kind kind = Kind::Body;
  double station = 0.0;  // from the nose [m] (body: the strip's centre of d_s/dx)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // body axes, from the centroid [m]
  double weight = 0.0;  // body: n_b; fin: panel area dA [m2]; crossflow: planform area [m2]
  int fin_set = -1;     // fin strips: index of the set, fin index in it, spanwise fraction
  int fin = -1;
  double eta = 0.0;
  double chord = 0.0;         // fin strips: local chord [m]
  double leading_edge = 0.0;  // fin strips: station of the local leading edge [m]
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // fin strips: panel normal e_n
  double interference = 1.0;
};

// Elastic state at every strip (indices as StripModel::strips()); empty
// vectors mean rigid.
struct StripElastic {
  std::vector<Eigen::Vector2d> rotation;  // (theta_y, theta_z) [rad]
  std::vector<Eigen::Vector2d> velocity;  // (y_dot, z_dot) [m/s]
};

struct StripLoads : AeroLoads {
  std::vector<Eigen::Vector3d> strip_force;  // per strip [N], body axes
};

struct StripSettings {
  int body_strips = 200;  // at least; every profile station is a strip boundary too
  int fin_strips = 10;    // spanwise, per fin
};

class StripModel {
 public:
  StripModel(BodyProfile body, std::vector<FinSet> fins, CoefficientTable drag,
             const ReferenceGeometry& ref, const StripSettings& settings = {});

  // `deflection[k]`: extra deflection of fin k of the first fin set (the
  // shared delta[4]); missing entries are 0.
  StripLoads loads(const FlightCondition& fc, const StripElastic* elastic = nullptr,
                   std::span<const double> deflection = {}) const;

  const std::vector<Strip>& strips() const { return strips_; }
  const BodyProfile& body() const { return body_; }
  const std::vector<FinSet>& fins() const { return fins_; }
  const ReferenceGeometry& reference() const { return ref_; }

  // The linear coefficients at each Mach number (small-perturbation
  // derivatives of the strip loads), as a coefficient-model table with the
  // moment reference at the centroid: CNa, Cma, CN2, Cm2 (from the loads at
  // alpha = 1e-5 and `alpha_large`: per unit sin(alpha) the normal force is
  // CNa + CN2 sin(alpha) exactly, the crossflow being the model's only
  // nonlinearity in yaw),
  // Cmq (rate terms only: no Cmadot), Clp, Cld (per radian of deflection of
  // every fin of every set), xcp in calibers from the nose, and CX0, CX2 from
  // the drag table.
  CoefficientTable coefficient_table(const std::vector<double>& machs,
                                     double speed_of_sound = 340.294, double density = 1.225,
                                     double alpha_large = 0.2) const;

 private:
  std::vector<double> body_cuts(int n) const;  // strip boundaries along the body
  void build_body_strips(int n);
  void build_crossflow_strips(int n);
  void build_fin_strips(int n);
  // `extra`: a deflection added to every fin of every set (for Cld).
  StripLoads compute(const FlightCondition& fc, const StripElastic* elastic,
                     std::span<const double> deflection, double extra) const;

  BodyProfile body_;
  std::vector<FinSet> fins_;
  CoefficientTable drag_;
  ReferenceGeometry ref_;
  std::vector<Strip> strips_;
};

// Q = sum over strips of f . Phi (Phi: the mode's translation at each strip, body axes).
double generalised_force(const StripLoads& loads, std::span<const Eigen::Vector3d> mode);

}  // namespace ff::aero
