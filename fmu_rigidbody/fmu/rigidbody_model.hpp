// The RigidBody FMU's model: the 6-DOF library behind the shared variable
// names of DESIGN.md. All state lives in registered variables (r_I, v_I,
// quat, omega_B, and erk_step, the Runge–Kutta's next internal step), and
// the integrator starts afresh at every doStep, so the export
// layer's FMU state alone reproduces a run bit for bit.
#pragma once

#include <flexflight/fmi2/model.hpp>
#include <flexflight/rigidbody/propagator.hpp>

#include <array>
#include <memory>

namespace ff::rb {

class RigidBodyModel final : public fmi::Model {
 public:
  explicit RigidBodyModel(const fmi::ModelContext& context);

  fmi::ModelInfo info() const override;
  void enter_initialization() override;
  void exit_initialization() override;
  void do_step(double t, double h) override;
  void compute_outputs() override;
  void save_state(md::ByteWriter& out) const override;
  void restore_state(md::ByteReader& in) override;

  enum MethodChoice { Adams = 1, Bdf = 2, Erk = 3, Dopri5 = 4 };

 private:
  void register_parameters();
  void register_inputs_and_outputs();
  void configure();            // validate parameters, build the propagator
  void load_initial_state();   // state variables from the *0 parameters
  State state() const;         // from the state variables
  void store(const State& s);  // into the state variables
  Loads loads() const;         // inputs and their derivatives
  void check_rotation_per_step(const Loads& l, double h) const;  // bounded integrator work
  void update_outputs(const Eigen::Vector3d& F_B, const Eigen::Vector3d& M_B);

  using Vec3 = std::array<double, 3>;
  // Parameters
  double mass_ = 1.0;
  InertiaParameters inertia_{};
  double g_ = 9.80665;
  Vec3 r_I0_{}, v_I0_{}, euler0_{}, omega_B0_{};
  double rtol_ = 1e-10, atol_ = 1e-12, max_step_ = 0.0;
  int method_ = Dopri5;
  int max_steps_ = 1'000'000;
  // Inputs
  Vec3 F_B_{}, M_B_{};
  // State (outputs)
  Vec3 r_I_{}, v_I_{}, omega_B_{};
  std::array<double, 4> quat_{1.0, 0.0, 0.0, 0.0};
  double erk_step_ = 0.0;  // first internal step of the next doStep (Runge–Kutta; 0: none) [s]
  // Derived outputs
  Vec3 v_B_{}, euler_{}, a_B_{}, omegadot_B_{};
  double alpha_ = 0.0, beta_ = 0.0, alpha_total_ = 0.0;

  std::array<md::ValueReference, 3> vr_F_B_{}, vr_M_B_{};
  std::unique_ptr<RigidBodyPropagator> propagator_;
  bool in_initialization_ = false;
};

}  // namespace ff::rb
