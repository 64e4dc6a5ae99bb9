// Test FMU "TrimAero": a linear aerodynamic coefficient model with the fin
// (elevator) derivatives the Flow FMU's coefficient model does not have
// (its delta enters the roll moment only), plus a thrust along body x:
//   alpha = atan2(w, u), beta = asin(v / V), qbar = rho V^2 / 2, de = delta[1]
//   F_B = (T - q_s CX0, -q_s CNa beta, -q_s (CNa alpha + CNd de))
//   M_B = qSd (0, Cma alpha + Cmd de + Cmq q d / (2V), -Cma beta + Cmq r d / (2V))
// It takes the RigidBody FMU's outputs by the shared names (v_B, omega_B)
// and the fin deflections delta[4], like Flow.
#include <flexflight/fmi2/model.hpp>

#include <array>
#include <cmath>
#include <stdexcept>

namespace ff::testfmu {

class TrimAero final : public fmi::Model {
 public:
  explicit TrimAero(const fmi::ModelContext& context) : Model(context) {
    auto& t = variables();
    t.real("rho", rho_, "air density").parameter().unit("kg/m3").min(0.0);
    t.real("S_ref", S_, "reference area").parameter().unit("m2").min(0.0);
    t.real("d_ref", d_, "reference length").parameter().unit("m").min(0.0);
    t.real("CX0", cx0_, "axial force coefficient (drag > 0)").parameter();
    t.real("CNa", cna_, "normal force slope [1/rad]").parameter();
    t.real("Cma", cma_, "pitching moment slope [1/rad]").parameter();
    t.real("CNd", cnd_, "normal force per fin deflection [1/rad]").parameter();
    t.real("Cmd", cmd_, "pitching moment per fin deflection [1/rad]").parameter();
    t.real("Cmq", cmq_, "pitch damping").parameter();
    t.real("thrust", thrust_, "thrust along body x").parameter().unit("N");
    t.real_array("v_B", v_, "velocity, body axes").input().unit("m/s");
    t.real_array("omega_B", w_, "body rates").input().unit("rad/s");
    t.real_array("delta", delta_, "fin deflections; delta[1] pitches").input().unit("rad");
    t.real_array("F_B", F_, "force, body axes").output().unit("N");
    t.real_array("M_B", M_, "moment about the centroid, body axes").output().unit("N.m");
    t.real("alpha", alpha_, "angle of attack").output().unit("rad");
  }
  fmi::ModelInfo info() const override {
    fmi::ModelInfo i;
    i.model_name = "TrimAero";
    i.model_identifier = "TrimAero";
    i.description = "Linear coefficient aerodynamics with fin derivatives and thrust (test FMU)";
    i.version = "1.0";
    i.capabilities.can_interpolate_inputs = false;
    i.default_experiment = {0.0, 1.0, std::nullopt, 0.01};
    return i;
  }
  void exit_initialization() override { compute_outputs(); }
  void do_step(double, double) override { compute_outputs(); }
  void compute_outputs() override {
    const double V = std::sqrt(v_[0] * v_[0] + v_[1] * v_[1] + v_[2] * v_[2]);
    if (!(V > 0)) {  // before the first input (initialization): no load
      F_ = {thrust_, 0.0, 0.0};
      M_ = {};
      alpha_ = 0.0;
      return;
    }
    alpha_ = std::atan2(v_[2], v_[0]);
    const double beta = std::asin(v_[1] / V);
    const double qs = 0.5 * rho_ * V * V * S_, qsd = qs * d_, k = d_ / (2 * V);
    F_ = {thrust_ - qs * cx0_, -qs * cna_ * beta, -qs * (cna_ * alpha_ + cnd_ * delta_[0])};
    M_ = {0.0, qsd * (cma_ * alpha_ + cmd_ * delta_[0] + cmq_ * w_[1] * k),
          qsd * (-cma_ * beta + cmq_ * w_[2] * k)};
  }

 private:
  double rho_ = 1.225, S_ = 0.01, d_ = 0.1, cx0_ = 0.0, cna_ = 10.0, cma_ = -20.0, cnd_ = 3.0,
         cmd_ = -15.0, cmq_ = -100.0, thrust_ = 0.0, alpha_ = 0.0;
  std::array<double, 3> v_{}, w_{}, F_{}, M_{};
  std::array<double, 4> delta_{};
};

}  // namespace ff::testfmu

FF_FMI2_MODEL(ff::testfmu::TrimAero)
