// The packed RigidBody.fmu, unzipped, dlopened and driven through the FMI C
// API alone: schema, shared names, closed-form references, step-size
// independence, bit-for-bit rollback and serialization, refusals.
#include "fmu_testing.hpp"
#include "references.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

using ff::master::FmuCallError;
using ff::master::FmuInstance;
using ff::master::ImportedFmu;

namespace {

constexpr double g0 = 9.80665;

const ImportedFmu& rigidbody() {
  static const ImportedFmu fmu(ff::testing::fmu_path("RigidBody"));
  return fmu;
}

void set3(FmuInstance& inst, const std::string& base, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) inst.set_real(base + "[" + std::to_string(i + 1) + "]", v[i]);
}
Eigen::Vector3d get3(FmuInstance& inst, const std::string& base) {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = inst.get_real(base + "[" + std::to_string(i + 1) + "]");
  return v;
}
Eigen::Quaterniond get_quat(FmuInstance& inst) {
  return {inst.get_real("quat[1]"), inst.get_real("quat[2]"), inst.get_real("quat[3]"),
          inst.get_real("quat[4]")};
}
using ff::testing::initialize;
// A spinning, slightly yawing projectile-like body with constant loads.
void set_spinning_body(FmuInstance& inst) {
  inst.set_real("mass", 20.0);
  inst.set_real("Ixx", 0.05);
  inst.set_real("Iyy", 0.9);
  inst.set_real("Izz", 0.9);
  inst.set_real("Ixz", 0.01);
  set3(inst, "r_I0", {0.0, 0.0, -10.0});
  set3(inst, "v_I0", {800.0, 0.0, -30.0});
  set3(inst, "euler0", {0.0, 0.04, 0.0});
  set3(inst, "omega_B0", {300.0, 2.0, -1.0});
  set3(inst, "F_B", {-400.0, 15.0, -20.0});
  set3(inst, "M_B", {-0.5, 3.0, -2.0});
}
// Every output, in one vector.
std::vector<double> outputs(FmuInstance& inst) { return ff::testing::real_outputs(inst); }

TEST(RigidBodyFmu, DescriptionValidatesAndUsesTheSharedNames) {
  const auto xml = rigidbody().root() / "modelDescription.xml";
  EXPECT_EQ(ff::testing::xmllint_errors(xml, ff::testing::fmi2_schema()), "");
  const auto& cs = rigidbody().capabilities();
  EXPECT_TRUE(cs.can_handle_variable_communication_step_size);
  EXPECT_TRUE(cs.can_get_and_set_fmu_state);
  EXPECT_TRUE(cs.can_serialize_fmu_state);
  EXPECT_TRUE(cs.can_interpolate_inputs);
  using ff::md::Causality;
  auto expect = [](const std::string& name, Causality c) {
    const auto* v = rigidbody().description().find(name);
    ASSERT_NE(v, nullptr) << name;
    EXPECT_EQ(v->causality, c) << name;
  };
  for (const char* base : {"r_I", "v_I", "v_B", "euler", "omega_B", "a_B", "omegadot_B"})
    for (int i = 1; i <= 3; ++i)
      expect(std::string(base) + "[" + std::to_string(i) + "]", Causality::Output);
  for (int i = 1; i <= 4; ++i) expect("quat[" + std::to_string(i) + "]", Causality::Output);
  for (const char* name : {"alpha", "beta", "alpha_total"}) expect(name, Causality::Output);
  for (int i = 1; i <= 3; ++i) {
    expect("F_B[" + std::to_string(i) + "]", Causality::Input);
    expect("M_B[" + std::to_string(i) + "]", Causality::Input);
  }
  for (const char* name :
       {"mass", "Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz", "g", "rtol", "atol", "method"})
    expect(name, Causality::Parameter);
}

TEST(RigidBodyFmu, InitialOutputsFollowTheConventions) {
  FmuInstance inst(rigidbody(), "conventions");
  set3(inst, "v_I0", {100.0, 0.0, 0.0});
  set3(inst, "euler0", {0.05, 0.1, 0.3});  // psi, theta, phi
  initialize(inst);
  const Eigen::Matrix3d c = ff::rb::test::dcm_321(0.05, 0.1, 0.3);
  const Eigen::Vector3d v_B = c * Eigen::Vector3d(100.0, 0.0, 0.0);
  EXPECT_LT((get3(inst, "v_B") - v_B).norm(), 1e-12);
  EXPECT_NEAR(inst.get_real("alpha"), std::atan2(v_B.z(), v_B.x()), 1e-14);
  EXPECT_NEAR(inst.get_real("beta"), std::asin(v_B.y() / 100.0), 1e-14);
  EXPECT_LT((get3(inst, "euler") - Eigen::Vector3d(0.05, 0.1, 0.3)).norm(), 1e-14);
  // v_I = R(q) v_B with R(q) the body-to-inertial rotation of quat.
  EXPECT_LT((get_quat(inst).toRotationMatrix() - c.transpose()).norm(), 1e-15);
  // Free fall: a_B is gravity in body axes.
  EXPECT_LT((get3(inst, "a_B") - c * Eigen::Vector3d(0.0, 0.0, g0)).norm(), 1e-13);
}

TEST(RigidBodyFmu, OutputsFollowParametersDuringInitialization) {
  FmuInstance inst(rigidbody(), "init_mode");
  inst.setup_experiment(0.0);
  inst.enter_initialization_mode();
  inst.set_real("r_I0[1]", 5.0);
  inst.set_real("euler0[2]", 0.25);
  EXPECT_EQ(inst.get_real("r_I[1]"), 5.0);
  EXPECT_NEAR(inst.get_real("euler[2]"), 0.25, 1e-15);
  inst.set_real("mass", 0.0);  // invalid for now (mass > 0): outputs still answer
  EXPECT_EQ(inst.get_real("r_I[1]"), 5.0);
  inst.set_real("mass", 2.0);
  inst.exit_initialization_mode();
  EXPECT_EQ(inst.get_real("r_I[1]"), 5.0);
}

TEST(RigidBodyFmu, DefaultExperimentRunsAsShippedAndFallsFreely) {
  FmuInstance inst(rigidbody(), "defaults");
  const auto& de = rigidbody().description().default_experiment;
  ASSERT_TRUE(de.stop_time && de.step_size);
  initialize(inst);
  const int n = static_cast<int>(std::lround(*de.stop_time / *de.step_size));
  for (int i = 0; i < n; ++i) inst.do_step(i * *de.step_size, *de.step_size);
  const double t = n * *de.step_size;
  // 1000 doSteps, each integration within atol + rtol |y| (defaults 1e-12,
  // 1e-10; CVODE would restart at order 1 at each): allow 1000 rtol.
  const double err_r = std::abs(inst.get_real("r_I[3]") - 0.5 * g0 * t * t) / (0.5 * g0 * t * t);
  const double err_v = std::abs(inst.get_real("v_I[3]") - g0 * t) / (g0 * t);
  std::printf(
      "[measured] FMU defaults, %d steps: free fall r %.3e v %.3e relative (tolerance 1e-7)\n", n,
      err_r, err_v);
  EXPECT_LE(err_r, 1e-7);
  EXPECT_LE(err_v, 1e-7);
}

TEST(RigidBodyFmu, BallisticParabolaThroughTheCApi) {
  FmuInstance inst(rigidbody(), "ballistic");
  const Eigen::Vector3d r0(0.0, 0.0, -1500.0), v0(320.0, 4.0, -180.0);
  set3(inst, "r_I0", r0);
  set3(inst, "v_I0", v0);
  set3(inst, "omega_B0", {60.0, 0.3, -0.2});
  initialize(inst);
  double worst = 0.0;
  const double h = 0.2;
  for (int i = 0; i < 200; ++i) {
    inst.do_step(i * h, h);
    const double t = (i + 1) * h;
    const Eigen::Vector3d r_ref = r0 + v0 * t + 0.5 * Eigen::Vector3d(0, 0, g0) * t * t;
    worst = std::max(worst, (get3(inst, "r_I") - r_ref).norm() / r_ref.norm());
  }
  std::printf("[measured] FMU ballistic position, max relative error %.3e (tolerance 1e-10)\n",
              worst);
  EXPECT_LE(worst, 1e-10);
}

TEST(RigidBodyFmu, InputDerivativesMakeTheForceLinearOverTheStep) {
  // Fixed attitude, F_B = F0 + F1 t: the position is a cubic. With the
  // derivatives the FMU meets it to round-off; holding inputs does not.
  const Eigen::Vector3d F0(30.0, -6.0, 9.0), F1(-12.0, 4.0, 3.0);
  const double m = 3.0, h = 0.5;
  const int steps = 8;
  auto run = [&](bool derivatives) {
    FmuInstance inst(rigidbody(), derivatives ? "ramp_derivatives" : "ramp_held");
    inst.set_real("mass", m);
    inst.set_real("rtol", 1e-12);
    set3(inst, "euler0", {-0.7, 0.4, 1.1});
    initialize(inst);
    for (int i = 0; i < steps; ++i) {
      set3(inst, "F_B", F0 + F1 * (i * h));
      if (derivatives) {
        for (int k = 0; k < 3; ++k)
          ff::testing::set_input_derivative(inst, ff::testing::element("F_B", k + 1), F1[k]);
      }
      inst.do_step(i * h, h);
    }
    return get3(inst, "r_I");
  };
  const double t = steps * h;
  const Eigen::Matrix3d r = ff::rb::test::dcm_321(-0.7, 0.4, 1.1).transpose();
  const Eigen::Vector3d ref =
      r * (F0 * t * t / 2 + F1 * t * t * t / 6) / m + Eigen::Vector3d(0, 0, g0) * t * t / 2;
  const double with = (run(true) - ref).norm() / ref.norm();
  const double held = (run(false) - ref).norm() / ref.norm();
  std::printf("[measured] FMU force ramp: relative error %.3e with derivatives, %.3e held\n", with,
              held);
  EXPECT_LE(with, 1e-10);
  EXPECT_GT(held, 1e-4);
}

TEST(RigidBodyFmu, SameSpanInOneTenOrThousandDoSteps) {
  struct End {
    Eigen::Vector3d r, v, w;
    Eigen::Quaterniond q;
  };
  auto run = [](int n) {
    FmuInstance inst(rigidbody(), "split_" + std::to_string(n));
    set_spinning_body(inst);
    initialize(inst);
    for (int i = 0; i < n; ++i) inst.do_step(i * (1.0 / n), 1.0 / n);
    return End{get3(inst, "r_I"), get3(inst, "v_I"), get3(inst, "omega_B"), get_quat(inst)};
  };
  const End a = run(1), b = run(10), c = run(1000);
  // Default rtol 1e-10. The split runs end internal steps at every
  // communication point, so they gather other local errors: allow 100 rtol,
  // relative to each quantity's size (the attitude relative to the 300 rad swept).
  const double swept = 300.0;
  auto diff = [&](const End& x) {
    return std::max({(x.r - a.r).norm() / a.r.norm(), (x.v - a.v).norm() / a.v.norm(),
                     (x.w - a.w).norm() / a.w.norm(),
                     ff::rb::test::attitude_error(x.q, a.q) / swept});
  };
  std::printf("[measured] FMU 10 vs 1 doSteps %.3e, 1000 vs 1 doSteps %.3e (tolerance 1e-8)\n",
              diff(b), diff(c));
  EXPECT_LE(diff(b), 1e-8);
  EXPECT_LE(diff(c), 1e-8);
}

TEST(RigidBodyFmu, RollbackAndSerializedStateReproduceTheRunBitForBit) {
  FmuInstance inst(rigidbody(), "rollback");
  set_spinning_body(inst);
  initialize(inst);
  const double h = 1e-3;
  for (int i = 0; i < 20; ++i) inst.do_step(i * h, h);
  fmi2FMUstate saved = inst.get_state();
  const std::vector<char> bytes = inst.serialize_state(saved);
  auto continue_run = [&](FmuInstance& x) {
    std::vector<double> out;
    for (int i = 20; i < 120; ++i) {
      x.set_real("M_B[2]", 3.0 + 0.1 * i);  // inputs change at every communication point
      x.do_step(i * h, h);
      const auto o = outputs(x);
      out.insert(out.end(), o.begin(), o.end());
    }
    return out;
  };
  const auto first = continue_run(inst);
  inst.set_state(saved);
  const auto second = continue_run(inst);
  ASSERT_EQ(first.size(), second.size());
  EXPECT_EQ(0, std::memcmp(first.data(), second.data(), first.size() * sizeof(double)));

  FmuInstance other(rigidbody(), "restored");
  initialize(other);  // default parameters: the state brings its own
  fmi2FMUstate from_bytes = other.deserialize_state(bytes);
  other.set_state(from_bytes);
  const auto third = continue_run(other);
  ASSERT_EQ(first.size(), third.size());
  EXPECT_EQ(0, std::memcmp(first.data(), third.data(), first.size() * sizeof(double)));
  inst.free_state(saved);
  other.free_state(from_bytes);
}

TEST(RigidBodyFmu, InstancesAreIndependent) {
  FmuInstance a(rigidbody(), "a"), b(rigidbody(), "b"), alone(rigidbody(), "alone");
  set_spinning_body(a);
  set_spinning_body(alone);
  b.set_real("mass", 7.0);
  set3(b, "omega_B0", {-5.0, 1.0, 2.0});
  initialize(a);
  initialize(b);
  initialize(alone);
  for (int i = 0; i < 50; ++i) {  // interleaved
    a.do_step(i * 0.01, 0.01);
    b.do_step(i * 0.01, 0.01);
  }
  for (int i = 0; i < 50; ++i) alone.do_step(i * 0.01, 0.01);
  EXPECT_EQ(outputs(a), outputs(alone));
  EXPECT_NE(outputs(a), outputs(b));
}

struct Refusal {
  const char* parameter;
  double value;
  const char* message;
  bool by_set_real;  // outside the declared range or not finite: fmi2SetReal refuses it
};

TEST(RigidBodyFmu, RefusesBadParametersWithAMessage) {
  const Refusal cases[] = {
      {"mass", 0.0, "mass", false},
      {"mass", -2.0, "'mass' = -2 is below its minimum 0", true},
      {"Ixy", 5.0, "not positive definite", false},
      {"Izz", -1.0, "'Izz' = -1 is below its minimum 0", true},
      {"rtol", 0.0, "rtol", false},
      {"v_I0[2]", std::numeric_limits<double>::quiet_NaN(), "'v_I0[2]' = nan is not finite", true}};
  for (const auto& c : cases) {
    ff::testing::LogCapture log;
    FmuInstance inst(rigidbody(), "refuse", log.sink(), true);
    if (c.by_set_real) {
      EXPECT_THROW(inst.set_real(c.parameter, c.value), FmuCallError) << c.parameter;
      EXPECT_TRUE(log.contains(c.message))
          << c.parameter << ": no log message with '" << c.message << "'";
      continue;
    }
    inst.set_real(c.parameter, c.value);
    inst.setup_experiment(0.0);
    inst.enter_initialization_mode();
    EXPECT_THROW(inst.exit_initialization_mode(), FmuCallError) << c.parameter;
    EXPECT_TRUE(log.contains(c.message))
        << c.parameter << ": no log message with '" << c.message << "'";
  }
}

TEST(RigidBodyFmu, RefusesNanInputsWithAMessage) {
  ff::testing::LogCapture log;
  FmuInstance inst(rigidbody(), "nan_input", log.sink(), true);
  initialize(inst);
  inst.do_step(0.0, 0.01);
  // Refused by fmi2SetReal already; the step runs with the value before.
  EXPECT_THROW(inst.set_real("F_B[2]", std::numeric_limits<double>::quiet_NaN()), FmuCallError);
  EXPECT_TRUE(log.contains("'F_B[2]' = nan is not finite"));
  EXPECT_EQ(inst.do_step(0.01, 0.01), fmi2OK);
}

}  // namespace
