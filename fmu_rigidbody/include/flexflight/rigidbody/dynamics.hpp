// The 6-DOF rigid-body equations (paper Eq. 8-10) over a flat earth:
//   r_I_dot   = v_I
//   v_I_dot   = R(q) F_B / m + (0, 0, g)                 (z down)
//   q_dot     = 1/2 q * (0, omega_B)
//   omega_dot = J^-1 (M_B - omega_B x J omega_B)
// with F_B, M_B the applied (aerodynamic) force and moment about the
// centroid in body axes. No FMI here.
#pragma once

#include <flexflight/rigidbody/attitude.hpp>
#include <flexflight/rigidbody/mass_properties.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <span>

namespace ff::rb {

// The integrated state; packed as 13 doubles r_I, v_I, q (w, x, y, z), omega_B.
struct State {
  static constexpr std::size_t size = 13;

  Eigen::Vector3d r_I = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_I = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();

  void pack(std::span<double, size> y) const;
  static State unpack(std::span<const double, size> y);
};

// Force and moment over a step, linear in the time tau since its start:
// F(tau) = F_B + F_B_dot tau (F_B_dot = 0 holds the input over the step).
struct Loads {
  Eigen::Vector3d F_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d M_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d F_B_dot = Eigen::Vector3d::Zero();
  Eigen::Vector3d M_B_dot = Eigen::Vector3d::Zero();

  Eigen::Vector3d force(double tau) const { return F_B + tau * F_B_dot; }
  Eigen::Vector3d moment(double tau) const { return M_B + tau * M_B_dot; }
};

// What the state implies, for outputs.
struct Kinematics {
  Eigen::Vector3d v_B;         // velocity in body axes
  EulerAngles euler;           // 3-2-1
  AeroAngles aero;             // alpha, beta, total angle of attack
  Eigen::Vector3d a_B;         // inertial acceleration (gravity included) in body axes
  Eigen::Vector3d omegadot_B;  // angular acceleration in body axes
};

class RigidBodyDynamics {
 public:
  RigidBodyDynamics(MassProperties body, double gravity);

  const MassProperties& body() const { return body_; }
  double gravity() const { return gravity_; }

  // Inertial acceleration for the attitude q (need not be unit) and force F_B.
  Eigen::Vector3d acceleration_I(const Eigen::Quaterniond& q, const Eigen::Vector3d& F_B) const;
  // Euler's equation for the rotation.
  Eigen::Vector3d angular_acceleration(const Eigen::Vector3d& omega_B,
                                       const Eigen::Vector3d& M_B) const;
  // The right-hand side on packed states.
  void derivative(std::span<const double, State::size> y, const Eigen::Vector3d& F_B,
                  const Eigen::Vector3d& M_B, std::span<double, State::size> ydot) const;

  Kinematics kinematics(const State& s, const Eigen::Vector3d& F_B,
                        const Eigen::Vector3d& M_B) const;

  // Rotational kinetic energy and angular momentum in inertial axes.
  double rotational_energy(const State& s) const;
  Eigen::Vector3d angular_momentum_I(const State& s) const;

 private:
  MassProperties body_;
  double gravity_;
};

}  // namespace ff::rb
