// The packed Flow.fmu through the FMI C API alone: schema, shared names,
// loads equal to the aero library's on the shipped case data (both models),
// refusals with clear messages, wind, FMU state.
#include "fmu_testing.hpp"

#include <flexflight/aero/coefficient_model.hpp>
#include <flexflight/aero/strip_model.hpp>
#include <flexflight/atmosphere/isa1976.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

using ff::master::FmuCallError;
using ff::master::FmuInstance;
using ff::master::ImportedFmu;

namespace {

const ImportedFmu& flow() {
  static const ImportedFmu fmu(ff::testing::fmu_path("Flow"));
  return fmu;
}

// The ARL defaults of the FMU (fmu_flow/fmu/flow_model.hpp, examples/arl_finner).
ff::aero::ReferenceGeometry arl_reference() {
  const double d = 0.010641;
  return {d, 0.25 * std::numbers::pi * d * d, 0.09211, 0.09211};
}

void set3(FmuInstance& inst, const std::string& base, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) inst.set_real(base + "[" + std::to_string(i + 1) + "]", v[i]);
}
Eigen::Vector3d get3(FmuInstance& inst, const std::string& base) {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = inst.get_real(base + "[" + std::to_string(i + 1) + "]");
  return v;
}

const Eigen::Vector3d v_B{1000.0, -4.0, 9.0}, omega{2500.0, 3.0, -2.0};

void fly_state(FmuInstance& inst, double z = -100.0) {
  set3(inst, "r_I", {5.0, 0.0, z});
  set3(inst, "v_B", v_B);
  set3(inst, "omega_B", omega);
}

void initialize(FmuInstance& inst) {
  inst.setup_experiment(0.0);
  inst.enter_initialization_mode();
  inst.exit_initialization_mode();
}

void expect_loads(FmuInstance& inst, const ff::aero::AeroLoads& ref) {
  EXPECT_LT((get3(inst, "F_B") - ref.F_B).norm(), 1e-12 * ref.F_B.norm());
  EXPECT_LT((get3(inst, "M_B") - ref.M_B).norm(), 1e-12 * ref.M_B.norm());
}

TEST(FlowFmu, DescriptionIsSchemaValidWithTheSharedNames) {
  EXPECT_EQ(ff::testing::xmllint_errors(flow().root() / "modelDescription.xml",
                                        ff::testing::fmi2_schema()),
            "");
  for (const char* in : {"r_I[3]", "v_B[1]", "quat[4]", "omega_B[2]", "delta[4]"})
    EXPECT_EQ(flow().variable(in).causality, ff::md::Causality::Input) << in;
  for (const char* out : {"F_B[1]", "M_B[3]", "mach", "alpha", "beta", "qbar", "Cm"})
    EXPECT_EQ(flow().variable(out).causality, ff::md::Causality::Output) << out;
  const auto& caps = flow().capabilities();
  EXPECT_TRUE(caps.can_handle_variable_communication_step_size);
  EXPECT_TRUE(caps.can_get_and_set_fmu_state);
  EXPECT_TRUE(caps.can_serialize_fmu_state);
}

TEST(FlowFmu, CoefficientModelOnTheShippedTable) {
  FmuInstance inst(flow(), "flow");
  fly_state(inst);
  inst.set_real("fin_cant", 0.02);
  initialize(inst);
  const ff::aero::CoefficientModel lib(
      ff::aero::CoefficientTable::read_csv(flow().resources() / "arl_finner_coefficients.csv"),
      arl_reference());
  const auto air = ff::atmosphere::Isa1976().at(100.0);
  const auto fc = ff::aero::FlightCondition::make(v_B, omega, air);
  expect_loads(inst, lib.loads(fc, 0.02));
  EXPECT_NEAR(inst.get_real("mach"), fc.mach, 1e-12);
  EXPECT_NEAR(inst.get_real("qbar"), fc.qbar, 1e-9);
  EXPECT_NEAR(inst.get_real("alpha"), std::atan2(9.0, 1000.0), 1e-15);
  // Direct feedthrough: new inputs, new outputs without a step.
  set3(inst, "v_B", {900.0, 0.0, 0.0});
  EXPECT_NEAR(inst.get_real("F_B[3]"), 0.0, 1e-12);
  EXPECT_EQ(inst.do_step(0.0, 1e-4), fmi2OK);
}

TEST(FlowFmu, StripModelOnTheShippedGeometry) {
  FmuInstance inst(flow(), "flow");
  inst.set_integer(inst.vr("model"), 2);
  fly_state(inst);
  inst.set_real("delta[2]", 0.01);
  initialize(inst);
  const auto res = flow().resources();
  const ff::aero::StripModel lib(
      ff::aero::BodyProfile::read_csv(res / "arl_finner_body.csv"),
      ff::aero::read_fin_sets_csv(res / "arl_finner_fins.csv"),
      ff::aero::CoefficientTable::read_drag_csv(res / "arl_finner_drag.csv"), arl_reference());
  const double deflection[4] = {0.0, 0.01, 0.0, 0.0};
  const auto fc = ff::aero::FlightCondition::make(v_B, omega, ff::atmosphere::Isa1976().at(100.0));
  expect_loads(inst, lib.loads(fc, nullptr, deflection));
}

TEST(FlowFmu, WindEntersTheAirRelativeVelocity) {
  FmuInstance inst(flow(), "flow");
  fly_state(inst);
  set3(inst, "wind_I", {0.0, 0.0, 9.0});  // a down-draught; identity attitude
  initialize(inst);
  EXPECT_NEAR(inst.get_real("alpha"), 0.0, 1e-15);
  EXPECT_NEAR(inst.get_real("airspeed"), std::sqrt(1000.0 * 1000.0 + 16.0), 1e-9);
}

std::string init_error(const std::function<void(FmuInstance&)>& setup) {
  ff::testing::LogCapture log;
  FmuInstance inst(flow(), "flow", log.sink());
  fly_state(inst);
  setup(inst);
  inst.setup_experiment(0.0);
  inst.enter_initialization_mode();
  EXPECT_THROW(inst.exit_initialization_mode(), FmuCallError);
  std::string all;
  for (const auto& e : log.entries()) all += e.message + "\n";
  return all;
}

TEST(FlowFmu, RefusesBadParametersWithClearMessages) {
  std::string e = init_error([](FmuInstance& i) {
    i.set_integer(i.vr("model"), 3);
    i.set_string(i.vr("mesh_file"), "nope.msh");
  });
  EXPECT_NE(e.find("mesh_file"), std::string::npos) << e;
  EXPECT_NE(e.find("nope.msh"), std::string::npos) << e;
  e = init_error([](FmuInstance& i) { i.set_string(i.vr("coefficients_file"), "nope.csv"); });
  EXPECT_NE(e.find("coefficients_file"), std::string::npos) << e;
  EXPECT_NE(e.find("nope.csv"), std::string::npos) << e;
  e = init_error([](FmuInstance& i) { i.set_real("d_ref", 0.0); });
  EXPECT_NE(e.find("d_ref"), std::string::npos) << e;
  e = init_error([](FmuInstance& i) { i.set_real("r_I[3]", -90000.0); });
  EXPECT_NE(e.find("h0 - r_I[3]"), std::string::npos) << e;
}

TEST(FlowFmu, RefusesNonFiniteInputsAtAStep) {
  ff::testing::LogCapture log;
  FmuInstance inst(flow(), "flow", log.sink());
  fly_state(inst);
  initialize(inst);
  // Refused by fmi2SetReal already (the export layer takes no non-finite input); the step
  // then runs with the value before.
  EXPECT_THROW(inst.set_real("omega_B[2]", std::nan("")), FmuCallError);
  EXPECT_TRUE(log.contains("'omega_B[2]' = nan is not finite"));
  EXPECT_EQ(inst.do_step(0.0, 1e-4), fmi2OK);
}

TEST(FlowFmu, StateRoundTrip) {
  FmuInstance inst(flow(), "flow");
  fly_state(inst);
  initialize(inst);
  const Eigen::Vector3d F0 = get3(inst, "F_B");
  fmi2FMUstate s = inst.get_state();
  const auto bytes = inst.serialize_state(s);
  set3(inst, "v_B", {700.0, 10.0, 0.0});
  EXPECT_EQ(inst.do_step(0.0, 1e-4), fmi2OK);
  fmi2FMUstate back = inst.deserialize_state(bytes);
  inst.set_state(back);
  EXPECT_EQ(get3(inst, "F_B"), F0);
  inst.free_state(s);
  inst.free_state(back);
}

}  // namespace

// An importer that iterates in initialization mode (fixed-point initialization, trim) reads
// the loads of the current inputs before exitInitializationMode, and the same ones after it.
TEST(FlowFmu, LoadsAreAvailableInInitializationMode) {
  FmuInstance inst(flow(), "init_mode");
  inst.setup_experiment(0.0);
  inst.enter_initialization_mode();
  fly_state(inst);
  const Eigen::Vector3d during = get3(inst, "F_B");
  EXPECT_GT(during.norm(), 0.0);
  inst.exit_initialization_mode();
  EXPECT_EQ(get3(inst, "F_B"), during);
}
