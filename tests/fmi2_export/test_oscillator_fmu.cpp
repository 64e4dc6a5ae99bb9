// The packed Oscillator.fmu, unzipped, dlopened and driven through the FMI C
// API alone, against the closed-form solution of the damped oscillator.
#include "fmu_testing.hpp"
#include "oscillator_reference.hpp"

#include <gtest/gtest.h>

#include <cstring>

using ff::master::FmuInstance;
using ff::master::ImportedFmu;

namespace {

const ImportedFmu& oscillator() {
  static const ImportedFmu fmu(ff::testing::fmu_path("Oscillator"));
  return fmu;
}

struct Trajectory {
  std::vector<double> x, v;
};

// Steps [0, t_end] with step h, F = F0 + F1 t given at each step start.
Trajectory run(FmuInstance& inst, double h, int steps, double F0, double F1, bool derivatives) {
  ff::testing::initialize(inst);
  const auto vr_F = inst.vr("F"), vr_x = inst.vr("x"), vr_v = inst.vr("v");
  Trajectory r;
  for (int i = 0; i < steps; ++i) {
    const double t = i * h;
    inst.set_real(vr_F, F0 + F1 * t);
    if (derivatives) ff::testing::set_input_derivative(inst, "F", F1);
    inst.do_step(t, h);
    r.x.push_back(inst.get_real(vr_x));
    r.v.push_back(inst.get_real(vr_v));
  }
  return r;
}

const ff::testfmu::OscillatorReference kRef{1.0, 0.4, 4.0, 1.0, 0.0, 0.5, 0.0};

}  // namespace

TEST(OscillatorFmu, MatchesClosedFormWithConstantForce) {
  FmuInstance inst(oscillator(), "osc");
  const double h = 0.01;
  const int steps = 1000;  // 10 s, several periods (2 pi / 1.99 ≈ 3.2 s)
  const Trajectory r = run(inst, h, steps, kRef.F0, 0.0, false);
  double worst = 0;
  for (int i = 0; i < steps; ++i) {
    double x, v;
    kRef.at((i + 1) * h, x, v);
    worst = std::max({worst, std::abs(r.x[i] - x), std::abs(r.v[i] - v)});
  }
  // RK4 with 1e-3 s substeps: global error ~1e-12; 1e-9 leaves margin.
  EXPECT_LT(worst, 1e-9);
}

TEST(OscillatorFmu, InterpolatesLinearInputsWithInputDerivatives) {
  ASSERT_TRUE(oscillator().capabilities().can_interpolate_inputs);
  auto ref = kRef;
  ref.F1 = 0.3;  // N/s
  const double h = 0.1;
  const int steps = 100;
  FmuInstance with(oscillator(), "with_derivatives");
  FmuInstance without(oscillator(), "held_inputs");
  with.set_integer(with.vr("substeps"), 100);  // RK4 at 1e-3 s: error ~1e-12
  without.set_integer(without.vr("substeps"), 100);
  const Trajectory a = run(with, h, steps, ref.F0, ref.F1, true);
  const Trajectory b = run(without, h, steps, ref.F0, ref.F1, false);
  double err_with = 0, err_without = 0;
  for (int i = 0; i < steps; ++i) {
    double x, v;
    ref.at((i + 1) * h, x, v);
    err_with = std::max(err_with, std::abs(a.x[i] - x));
    err_without = std::max(err_without, std::abs(b.x[i] - x));
  }
  EXPECT_LT(err_with, 1e-9);     // ramp reproduced exactly up to RK4 error
  EXPECT_GT(err_without, 1e-4);  // holding the input is first-order wrong
}

TEST(OscillatorFmu, TwoInstancesStepIndependently) {
  FmuInstance a(oscillator(), "a");
  FmuInstance b(oscillator(), "b");
  b.set_real("x0", -2.0);
  b.set_real("k", 9.0);
  a.setup_experiment(0.0);
  b.setup_experiment(0.0);
  a.enter_initialization_mode();
  b.enter_initialization_mode();
  a.exit_initialization_mode();
  b.exit_initialization_mode();
  auto ref_b = kRef;
  ref_b.x0 = -2.0;
  ref_b.k = 9.0;
  ref_b.F0 = 0.0;
  auto ref_a = kRef;
  ref_a.F0 = 0.0;
  for (int i = 0; i < 300; ++i) {  // interleaved steps
    a.do_step(i * 0.01, 0.01);
    b.do_step(i * 0.01, 0.01);
  }
  double xa, va, xb, vb;
  ref_a.at(3.0, xa, va);
  ref_b.at(3.0, xb, vb);
  EXPECT_NEAR(a.get_real("x"), xa, 1e-9);
  EXPECT_NEAR(b.get_real("x"), xb, 1e-9);
  EXPECT_EQ(b.get_integer(b.vr("steps_taken")), 3000);
}

TEST(OscillatorFmu, StateRollbackAndSerializationAreBitForBit) {
  FmuInstance inst(oscillator(), "rollback");
  inst.set_real("F", 0.25);
  inst.setup_experiment(0.0);
  inst.enter_initialization_mode();
  inst.exit_initialization_mode();
  for (int i = 0; i < 50; ++i) inst.do_step(i * 0.01, 0.01);
  fmi2FMUstate saved = inst.get_state();
  const std::vector<char> bytes = inst.serialize_state(saved);
  auto continue_run = [&] {
    std::vector<double> xs;
    for (int i = 50; i < 150; ++i) {
      inst.set_real("F", 0.25 + 0.01 * i);
      inst.do_step(i * 0.01, 0.01);
      xs.push_back(inst.get_real("x"));
      xs.push_back(inst.get_real("v"));
    }
    return xs;
  };
  const auto first = continue_run();
  inst.set_state(saved);
  const auto second = continue_run();
  ASSERT_EQ(first.size(), second.size());
  EXPECT_EQ(0, std::memcmp(first.data(), second.data(), first.size() * sizeof(double)));

  // A second instance restored from the serialized bytes continues identically.
  FmuInstance other(oscillator(), "restored");
  other.setup_experiment(0.0);
  other.enter_initialization_mode();
  other.exit_initialization_mode();
  fmi2FMUstate from_bytes = other.deserialize_state(bytes);
  other.set_state(from_bytes);
  std::vector<double> third;
  for (int i = 50; i < 150; ++i) {
    other.set_real("F", 0.25 + 0.01 * i);
    other.do_step(i * 0.01, 0.01);
    third.push_back(other.get_real("x"));
    third.push_back(other.get_real("v"));
  }
  EXPECT_EQ(0, std::memcmp(first.data(), third.data(), first.size() * sizeof(double)));
  EXPECT_EQ(other.get_string(other.vr("status")), "oscillator: stepped");
  inst.free_state(saved);
  other.free_state(from_bytes);
  EXPECT_EQ(saved, nullptr);
}

TEST(OscillatorFmu, CorruptSerializedStateIsRefused) {
  ff::testing::LogCapture log;
  FmuInstance inst(oscillator(), "corrupt", log.sink());
  std::vector<char> junk(40, 'x');
  EXPECT_THROW(inst.deserialize_state(junk), ff::master::FmuCallError);
  EXPECT_TRUE(log.contains("not a flexflight FMU state"));
  // Truncated real state: refused already by fmi2DeSerializeFMUstate, which
  // checks the whole state (header sizes, checksum, every section).
  inst.setup_experiment(0.0);
  inst.enter_initialization_mode();
  inst.exit_initialization_mode();
  fmi2FMUstate s = inst.get_state();
  auto bytes = inst.serialize_state(s);
  bytes.resize(bytes.size() / 2);
  EXPECT_THROW(inst.deserialize_state(bytes), ff::master::FmuCallError);
  EXPECT_TRUE(log.contains("payload bytes"));
  inst.free_state(s);
}

TEST(OscillatorFmu, OutputAndDirectionalDerivatives) {
  FmuInstance inst(oscillator(), "derivatives");
  inst.set_real("F", 0.5);
  inst.setup_experiment(0.0);
  inst.enter_initialization_mode();
  inst.exit_initialization_mode();
  inst.do_step(0.0, 0.1);
  const fmi2ValueReference vr_x = inst.vr("x"), vr_v = inst.vr("v"), vr_a = inst.vr("a");
  const fmi2ValueReference vr_F = inst.vr("F");
  const fmi2Integer order = 1;
  double dx = 0;
  inst.check(inst.api().fmi2GetRealOutputDerivatives(inst.component(), &vr_x, 1, &order, &dx),
             "fmi2GetRealOutputDerivatives");
  EXPECT_DOUBLE_EQ(dx, inst.get_real(vr_v));
  // d a / d F = 1/m (= 1) by the equation of motion.
  const double seed = 1.0;
  double da = 0;
  inst.check(
      inst.api().fmi2GetDirectionalDerivative(inst.component(), &vr_a, 1, &vr_F, 1, &seed, &da),
      "fmi2GetDirectionalDerivative");
  EXPECT_NEAR(da, 1.0, 1e-8);
  // The evaluation left the FMU as it was.
  EXPECT_DOUBLE_EQ(inst.get_real(vr_F), 0.5);
  const fmi2Integer order2 = 2;
  EXPECT_EQ(inst.api().fmi2GetRealOutputDerivatives(inst.component(), &vr_x, 1, &order2, &dx),
            fmi2Error);
}

TEST(OscillatorFmu, EveryVariableTypeRoundTrips) {
  FmuInstance inst(oscillator(), "types");
  inst.set_integer(inst.vr("substeps"), 20);
  inst.set_integer(inst.vr("integrator"), 1);
  inst.set_boolean(inst.vr("damping_on"), false);
  inst.set_string(inst.vr("label"), "undamped");
  inst.setup_experiment(0.0);
  inst.enter_initialization_mode();
  EXPECT_EQ(inst.get_integer(inst.vr("substeps")), 20);
  EXPECT_EQ(inst.get_integer(inst.vr("integrator")), 1);
  EXPECT_FALSE(inst.get_boolean(inst.vr("damping_on")));
  EXPECT_EQ(inst.get_string(inst.vr("label")), "undamped");
  inst.exit_initialization_mode();
  EXPECT_EQ(inst.get_string(inst.vr("status")), "undamped: initialized");
  inst.do_step(0.0, 0.01);
  EXPECT_EQ(inst.get_integer(inst.vr("steps_taken")), 20);
  EXPECT_TRUE(inst.get_boolean(inst.vr("moving")));
  // Undamped explicit Euler gains energy: E_1 = E_0 (1 + k dt^2 / m)^n.
  const double dt = 0.01 / 20;
  EXPECT_NEAR(inst.get_real("energy"), 2.0 * std::pow(1.0 + 4.0 * dt * dt, 20), 1e-12);
}

TEST(OscillatorFmu, ResourcesFolderIsPassedAsFileUri) {
  const auto& fmu = oscillator();
  EXPECT_EQ(fmu.resource_uri().rfind("file:///", 0), 0u);
  EXPECT_TRUE(std::filesystem::exists(fmu.resources() / "readme.txt"));
}
