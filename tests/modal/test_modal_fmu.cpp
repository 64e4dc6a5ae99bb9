// The packed Modal.fmu through the FMI C API alone: schema and names, the
// shipped default case, static response K⁻¹Q, dynamic step and harmonic
// responses against the closed forms, damping from the parameters, bit-for-bit
// rollback and serialization, refusals naming the file and the line.
#include "fmu_testing.hpp"
#include "references.hpp"

#include <flexflight/modal/modal_data.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

using ff::master::FmuCallError;
using ff::master::FmuInstance;
using ff::master::ImportedFmu;

namespace {

constexpr int N = 16;

const ImportedFmu& modal_fmu() {
  static const ImportedFmu fmu(ff::testing::fmu_path("Modal"));
  return fmu;
}
// The shipped default case, read with the one reader.
const ff::modal::ModalData& shipped() {
  static const ff::modal::ModalData data =
      ff::modal::read_modal_data(modal_fmu().resources() / "aim7.modal");
  return data;
}
std::string at(const char* base, int i) { return ff::testing::element(base, i); }
using ff::testing::initialize;
void set_derivative(FmuInstance& inst, const std::string& name, double value) {
  ff::testing::set_input_derivative(inst, name, value);
}
std::vector<double> outputs(FmuInstance& inst) { return ff::testing::real_outputs(inst); }
std::filesystem::path temp_file(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("ff_modal_test_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST(ModalFmu, DescriptionValidatesAndUsesTheSharedNames) {
  const auto xml = modal_fmu().root() / "modelDescription.xml";
  EXPECT_EQ(ff::testing::xmllint_errors(xml, ff::testing::fmi2_schema()), "");
  const auto& cs = modal_fmu().capabilities();
  EXPECT_TRUE(cs.can_handle_variable_communication_step_size);
  EXPECT_TRUE(cs.can_get_and_set_fmu_state);
  EXPECT_TRUE(cs.can_serialize_fmu_state);
  EXPECT_TRUE(cs.can_interpolate_inputs);
  using ff::md::Causality;
  auto expect = [](const std::string& name, Causality c) {
    const auto* v = modal_fmu().description().find(name);
    ASSERT_NE(v, nullptr) << name;
    EXPECT_EQ(v->causality, c) << name;
  };
  for (int i = 1; i <= N; ++i) {
    expect(at("modal.Q", i), Causality::Input);
    expect(at("modal.q", i), Causality::Output);
    expect(at("modal.qdot", i), Causality::Output);
    expect(at("damping_ratio", i), Causality::Parameter);
    expect(at("frequency", i), Causality::CalculatedParameter);
  }
  EXPECT_EQ(modal_fmu().description().find("modal.Q[17]"), nullptr);
  for (const char* p : {"n_modes", "modal_file", "static", "file_damping"})
    expect(p, Causality::Parameter);
  EXPECT_TRUE(std::filesystem::exists(modal_fmu().resources() / "aim7.modal"));
  EXPECT_TRUE(std::filesystem::exists(modal_fmu().resources() / "aim7.beam"));
}

TEST(ModalFmu, DefaultCaseRunsAsShipped) {
  FmuInstance inst(modal_fmu(), "defaults");
  const auto& de = modal_fmu().description().default_experiment;
  ASSERT_TRUE(de.stop_time && de.step_size);
  initialize(inst);
  EXPECT_EQ(inst.get_integer(inst.vr("n_modes")), N);
  for (int i = 1; i <= N; ++i)
    EXPECT_EQ(inst.get_real(at("frequency", i)),
              shipped().modes[static_cast<std::size_t>(i - 1)].frequency_hz);
  inst.set_real("modal.Q[1]", 1.0);
  const int n = static_cast<int>(std::lround(*de.stop_time / *de.step_size));
  for (int i = 0; i < n; ++i) inst.do_step(i * *de.step_size, *de.step_size);
  EXPECT_TRUE(std::isfinite(inst.get_real("modal.q[1]")));
  EXPECT_NE(inst.get_real("modal.q[1]"), 0.0);
  EXPECT_EQ(inst.get_real("modal.q[2]"), 0.0);
}

TEST(ModalFmu, StaticResponseIsKInverseQ) {
  FmuInstance inst(modal_fmu(), "static");
  inst.set_boolean(inst.vr("static"), true);
  inst.set_integer(inst.vr("n_modes"), 12);
  initialize(inst);
  std::vector<double> Q(N), d_q(N);
  for (int i = 0; i < N; ++i) {
    Q[static_cast<std::size_t>(i)] = 100.0 * std::sin(1.0 + i);
    d_q[static_cast<std::size_t>(i)] = 40.0 * std::cos(2.0 + i);
    inst.set_real(at("modal.Q", i + 1), Q[static_cast<std::size_t>(i)]);
  }
  double worst = 0.0;
  auto check = [&](double h) {
    for (int i = 0; i < N; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const double q = inst.get_real(at("modal.q", i + 1));
      if (i >= 12) {
        EXPECT_EQ(q, 0.0);
        continue;
      }
      const double K = shipped().modes[k].stiffness();
      const double ref = (Q[k] + d_q[k] * h) / K;
      worst = std::max(worst, std::abs(q - ref) / std::abs(ref));
      EXPECT_NEAR(inst.get_real(at("modal.qdot", i + 1)), h > 0 ? d_q[k] / K : 0.0,
                  1e-14 * std::abs(d_q[k] / K));
    }
  };
  check(0.0);  // direct feedthrough before any step
  for (int i = 0; i < N; ++i)
    set_derivative(inst, at("modal.Q", i + 1), d_q[static_cast<std::size_t>(i)]);
  inst.do_step(0.0, 0.01);
  check(0.01);  // the input as interpolated to the step's end
  std::printf("[measured] Modal FMU static: max |q - K^-1 Q| / |K^-1 Q| = %.2e (tolerance 1e-15)\n",
              worst);
  EXPECT_LE(worst, 1e-15);
}

TEST(ModalFmu, DynamicStepResponseOfOneModeIsTheClosedForm) {
  FmuInstance inst(modal_fmu(), "step");
  inst.set_integer(inst.vr("n_modes"), 3);
  initialize(inst);
  const ff::modal::Mode& m = shipped().modes[2];
  const ff::modal::test::Oscillator ref{m.omega(), m.damping_ratio, m.generalized_mass};
  const double F = 25.0, h = 1e-3;
  inst.set_real("modal.Q[3]", F);
  double worst = 0.0, worst_rate = 0.0;
  for (int i = 0; i < 400; ++i) {
    inst.do_step(i * h, h);
    const double t = (i + 1) * h;
    const double q_static = F / m.stiffness();
    worst = std::max(worst, std::abs(inst.get_real("modal.q[3]") - ref.step(F, t)) / q_static);
    const double wd = ref.omega_d();
    const double rate = q_static * std::exp(-ref.sigma() * t) * std::sin(wd * t) *
                        (ref.sigma() * ref.sigma() / wd + wd);
    worst_rate = std::max(worst_rate,
                          std::abs(inst.get_real("modal.qdot[3]") - rate) / (q_static * m.omega()));
    EXPECT_EQ(inst.get_real("modal.q[1]"), 0.0);
  }
  std::printf(
      "[measured] Modal FMU step response of mode 3 (%.1f Hz), 400 steps: q error %.2e, "
      "qdot error %.2e (tolerance 1e-11)\n",
      m.frequency_hz, worst, worst_rate);
  EXPECT_LT(worst, 1e-11);
  EXPECT_LT(worst_rate, 1e-11);
}

TEST(ModalFmu, HarmonicResponseWithParameterDamping) {
  // Mode 1 at ζ = 0.1 from damping_ratio, forced at 0.9 ω with piecewise-linear Q.
  auto run = [](int steps_per_period, double& worst, double& amplitude) {
    FmuInstance inst(modal_fmu(), "harmonic");
    inst.set_integer(inst.vr("n_modes"), 1);
    inst.set_boolean(inst.vr("file_damping"), false);
    inst.set_real("damping_ratio[1]", 0.1);
    initialize(inst);
    const ff::modal::Mode& m = shipped().modes[0];
    const ff::modal::test::Oscillator ref{m.omega(), 0.1, m.generalized_mass};
    const double F = 10.0, Omega = 0.9 * m.omega();
    const double h = 2 * std::numbers::pi / Omega / steps_per_period;
    worst = amplitude = 0.0;
    for (int i = 0; i < 10 * steps_per_period; ++i) {
      const double Qa = F * std::sin(Omega * i * h), Qb = F * std::sin(Omega * (i + 1) * h);
      inst.set_real("modal.Q[1]", Qa);
      set_derivative(inst, "modal.Q[1]", (Qb - Qa) / h);
      inst.do_step(i * h, h);
      const double q_ref = ref.harmonic(F, Omega, (i + 1) * h);
      amplitude = std::max(amplitude, std::abs(q_ref));
      worst = std::max(worst, std::abs(inst.get_real("modal.q[1]") - q_ref));
    }
  };
  double e1, e2, a;
  run(50, e1, a);
  run(100, e2, a);
  std::printf(
      "[measured] Modal FMU harmonic response, zeta 0.1: error %.2e (50 steps/period), "
      "%.2e (100), order %.2f, of amplitude %.2e\n",
      e1 / a, e2 / a, std::log2(e1 / e2), a);
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.2);
  EXPECT_LT(e2 / a, 1e-3);
}

TEST(ModalFmu, RollbackAndSerializedStateReproduceTheRunBitForBit) {
  FmuInstance inst(modal_fmu(), "rollback");
  inst.set_integer(inst.vr("n_modes"), 10);
  inst.set_real("q0[2]", 1e-3);
  initialize(inst);
  const double h = 2e-4;
  for (int i = 0; i < 20; ++i) {
    inst.set_real("modal.Q[1]", 50.0 * i);
    inst.do_step(i * h, h);
  }
  fmi2FMUstate saved = inst.get_state();
  const std::vector<char> bytes = inst.serialize_state(saved);
  auto continue_run = [&](FmuInstance& x) {
    std::vector<double> out;
    for (int i = 20; i < 120; ++i) {
      for (int k = 1; k <= 10; ++k) x.set_real(at("modal.Q", k), 30.0 * std::sin(0.1 * i * k));
      set_derivative(x, "modal.Q[4]", 7.0 * i);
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

  FmuInstance other(modal_fmu(), "restored");
  other.set_integer(other.vr("n_modes"), 2);  // the state brings its own parameters
  initialize(other);
  fmi2FMUstate from_bytes = other.deserialize_state(bytes);
  other.set_state(from_bytes);
  const auto third = continue_run(other);
  ASSERT_EQ(first.size(), third.size());
  EXPECT_EQ(0, std::memcmp(first.data(), third.data(), first.size() * sizeof(double)));
  inst.free_state(saved);
  other.free_state(from_bytes);
}

TEST(ModalFmu, RefusesBadModalDataNamingFileAndLine) {
  // Line 6 of the shipped file onwards is the node table; take the good
  // file and break it in three ways.
  std::ifstream in(modal_fmu().resources() / "aim7.modal");
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto mode1 = good.find("\nmode 1 frequency ");
  ASSERT_NE(mode1, std::string::npos);
  const std::size_t mode1_line = static_cast<std::size_t>(std::count(
                                     good.begin(), good.begin() + static_cast<long>(mode1), '\n')) +
                                 2;
  std::string negative = good;
  negative.replace(mode1, 18, "\nmode 1 frequency -");
  std::string fewer_rows = good;
  const auto mode2 = fewer_rows.find("\nmode 2 ");
  const auto last_row = fewer_rows.rfind('\n', mode2 - 1);
  fewer_rows.erase(last_row, mode2 - last_row);  // mode 1 loses its last shape row
  struct Case {
    std::string file_name, text, needle;
  } cases[] = {
      {"negative.modal", negative, "negative.modal:" + std::to_string(mode1_line) + ":"},
      {"fewer.modal", fewer_rows, "fewer.modal:"},
      {"garbage.modal", "flexflight-modal 1\nnodes two\n", "garbage.modal:2:"},
  };
  for (const Case& c : cases) {
    const auto path = temp_file(c.file_name, c.text);
    ff::testing::LogCapture log;
    FmuInstance inst(modal_fmu(), "refuse", log.sink(), true);
    inst.set_string(inst.vr("modal_file"), path.string());
    inst.setup_experiment(0.0);
    inst.enter_initialization_mode();
    EXPECT_THROW(inst.exit_initialization_mode(), FmuCallError) << c.file_name;
    EXPECT_TRUE(log.contains(c.needle))
        << c.file_name << ": no log message with '" << c.needle << "'";
    std::filesystem::remove(path);
  }
  EXPECT_TRUE(std::string(negative).find("frequency -") != std::string::npos);
}

TEST(ModalFmu, RefusesBadParametersAndInputs) {
  {
    ff::testing::LogCapture log;
    FmuInstance inst(modal_fmu(), "missing", log.sink(), true);
    inst.set_string(inst.vr("modal_file"), "no_such_file.modal");
    inst.setup_experiment(0.0);
    inst.enter_initialization_mode();
    EXPECT_THROW(inst.exit_initialization_mode(), FmuCallError);
    EXPECT_TRUE(log.contains("no_such_file.modal"));
  }
  {
    const auto path = temp_file("two.modal",
                                "flexflight-modal 1\nnodes 2\nmodes 1\nnode 1 0\nnode 2 1\n"
                                "mode 1 frequency 5\n1 0 0 1 0 0 0\n2 0 0 1 0 0 0\n");
    ff::testing::LogCapture log;
    FmuInstance inst(modal_fmu(), "too_many", log.sink(), true);
    inst.set_string(inst.vr("modal_file"), path.string());
    inst.set_integer(inst.vr("n_modes"), 4);
    inst.setup_experiment(0.0);
    inst.enter_initialization_mode();
    EXPECT_THROW(inst.exit_initialization_mode(), FmuCallError);
    EXPECT_TRUE(log.contains("n_modes = 4"));
    std::filesystem::remove(path);
  }
  {
    ff::testing::LogCapture log;
    FmuInstance inst(modal_fmu(), "damping", log.sink(), true);
    inst.set_boolean(inst.vr("file_damping"), false);
    // Below the declared minimum 0: refused by fmi2SetReal already.
    EXPECT_THROW(inst.set_real("damping_ratio[3]", -0.5), FmuCallError);
    EXPECT_TRUE(log.contains("'damping_ratio[3]' = -0.5 is below its minimum 0"));
  }
  {
    ff::testing::LogCapture log;
    FmuInstance inst(modal_fmu(), "nan", log.sink(), true);
    initialize(inst);
    inst.do_step(0.0, 1e-3);
    EXPECT_THROW(inst.set_real("modal.Q[5]", std::numeric_limits<double>::quiet_NaN()),
                 FmuCallError);
    EXPECT_TRUE(log.contains("'modal.Q[5]' = nan is not finite"));
    EXPECT_EQ(inst.do_step(1e-3, 1e-3), fmi2OK);
  }
}
