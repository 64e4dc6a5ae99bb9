// Trim with Ipopt through `flexflight trim`, checked against closed forms.
// 1. Rigid missile, linear coefficients with fin derivatives (TrimAero FMU;
//    the Flow FMU's coefficient model has no pitch-fin derivative) and the
//    RigidBody FMU, level flight at 1 g: with q = 0 the moment balance gives
//    de = -Cma alpha / Cmd, the normal balance q_s (CNa - CNd Cma / Cmd) alpha
//    = m g cos(alpha) (solved here by Newton to round-off), the axial one
//    T = q_s CX0 + m g sin(alpha). The trim must match to 1e-6.
// 2. The same system with the fin bounded to +-1 mrad: infeasible, reported.
// 3. The flexible missile (examples/flexible_missile, strip aerodynamics,
//    static modal structure, zero drag): body level, vertical velocity and
//    the pitch combination of the wing deflections free; the trimmed run
//    starts with |accelerations| < 1e-6 g and holds the equilibrium for 1 s.
#include "master_test_support.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace fs = std::filesystem;
namespace tst = ff::testing;
namespace master = ff::master;

namespace {

constexpr double kG = 9.80665, kMass = 10.0, kV = 300.0, kRho = 1.0, kS = 0.01, kD = 0.1;
constexpr double kCX0 = 0.3, kCNa = 12.0, kCma = -25.0, kCNd = 4.0, kCmd = -20.0;

struct RigidMissile {
  master::TemporaryDirectory dir{"ff-test-trim"};
  fs::path ssd = dir.path() / "missile.ssd";
  RigidMissile() {
    fs::create_symlink(tst::fmu_path("RigidBody"), dir.path() / "RigidBody.fmu");
    fs::create_symlink(tst::fmu_path("TrimAero"), dir.path() / "TrimAero.fmu");
    std::string links;
    for (int i = 1; i <= 3; ++i) {
      const std::string k = "[" + std::to_string(i) + "]";
      links += tst::connection_xml("body.v_B" + k, "aero.v_B" + k) +
               tst::connection_xml("body.omega_B" + k, "aero.omega_B" + k) +
               tst::connection_xml("aero.F_B" + k, "body.F_B" + k) +
               tst::connection_xml("aero.M_B" + k, "body.M_B" + k);
    }
    char values[1024];
    std::snprintf(values, sizeof values,
                  "body.mass=%g body.Ixx=0.1 body.Iyy=2 body.Izz=2 body.v_I0[1]=%g aero.rho=%g "
                  "aero.S_ref=%g aero.d_ref=%g aero.CX0=%g aero.CNa=%g aero.Cma=%g aero.CNd=%g "
                  "aero.Cmd=%g aero.Cmq=-200",
                  kMass, kV, kRho, kS, kD, kCX0, kCNa, kCma, kCNd, kCmd);
    std::string params;
    std::istringstream in(values);
    for (std::string nv; in >> nv;) {
      const auto eq = nv.find('=');
      params += "        <ssv:Parameter name=\"" + nv.substr(0, eq) + "\"><ssv:Real value=\"" +
                nv.substr(eq + 1) + "\"/></ssv:Parameter>\n";
    }
    tst::write_file(
        ssd, tst::ssd_text("missile",
                           "    <ssd:ParameterBindings><ssd:ParameterBinding>\n"
                           "      <ssd:ParameterValues><ssv:ParameterSet version=\"1.0\" "
                           "name=\"p\"><ssv:Parameters>\n" +
                               params +
                               "      </ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues>\n"
                               "    </ssd:ParameterBinding></ssd:ParameterBindings>\n"
                               "    <ssd:Elements>\n" +
                               tst::component_xml("body", "RigidBody.fmu", {}) +
                               tst::component_xml("aero", "TrimAero.fmu", {}) +
                               "    </ssd:Elements>\n    <ssd:Connections>\n" + links +
                               "    </ssd:Connections>\n"));
  }
  fs::path spec(const std::string& fin_bounds) const {
    const fs::path f = dir.path() / "level.trim";
    tst::write_file(f,
                    "# 1 g level flight: pitch attitude (= alpha), fin, thrust\n"
                    "free body.euler0[2] start=0 min=-0.5 max=0.5 scale=0.1\n"
                    "free aero.delta[1] start=0 " +
                        fin_bounds +
                        " scale=0.1\n"
                        "free aero.thrust start=0 min=-1000 max=1000 scale=100\n"
                        "residual body.a_B[1] = 0 scale=9.80665\n"
                        "residual body.a_B[3] = 0 scale=9.80665\n"
                        "residual body.omegadot_B[2] = 0\n"
                        "tolerance 1e-12\n");
    return f;
  }
};

// The closed form: alpha, fin, thrust.
void closed_form(double& alpha, double& fin, double& thrust) {
  const double qs = 0.5 * kRho * kV * kV * kS, k = qs * (kCNa - kCNd * kCma / kCmd);
  alpha = kMass * kG / k;
  for (int i = 0; i < 50; ++i)
    alpha -= (k * alpha - kMass * kG * std::cos(alpha)) / (k + kMass * kG * std::sin(alpha));
  fin = -kCma * alpha / kCmd;
  thrust = qs * kCX0 + kMass * kG * std::sin(alpha);
}

double ssv_value(const fs::path& ssv, const std::string& name) {
  const std::string text = tst::read_file(ssv);
  const auto at = text.find("name=\"" + name + "\"");
  if (at == std::string::npos) throw std::runtime_error(name + " not in " + ssv.string());
  const auto v = text.find("value=\"", at) + 7;
  return std::stod(text.substr(v, text.find('"', v) - v));
}

}  // namespace

TEST(Trim, RigidMissileLevelFlightMatchesTheClosedForm) {
  RigidMissile m;
  const fs::path ssv = m.dir.path() / "trim.ssv";
  const auto t0 = std::chrono::steady_clock::now();
  const tst::CommandResult r = tst::run_flexflight(
      {"trim", m.ssd.string(), "--spec", m.spec("min=-0.5 max=0.5").string(), "-o", ssv.string()});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::printf("%s(wall %.3f s)\n", r.output.c_str(), seconds);
  double alpha = 0, fin = 0, thrust = 0;
  closed_form(alpha, fin, thrust);
  const double a = ssv_value(ssv, "body.euler0[2]"), d = ssv_value(ssv, "aero.delta[1]"),
               t = ssv_value(ssv, "aero.thrust");
  std::printf(
      "alpha %.12f (closed form %.12f, error %.2e), fin %.12f (%.12f, %.2e), thrust "
      "%.9f N (%.9f, %.2e)\n",
      a, alpha, a - alpha, d, fin, d - fin, t, thrust, t - thrust);
  EXPECT_NEAR(a, alpha, 1e-6);
  EXPECT_NEAR(d, fin, 1e-6);
  EXPECT_NEAR(t, thrust, 1e-6 * thrust);
  // `run` takes the parameter set; the trimmed state holds.
  const fs::path csv = m.dir.path() / "run.csv";
  const tst::CommandResult run =
      tst::run_flexflight({"run", m.ssd.string(), "--parameters", ssv.string(), "--stop", "1",
                           "--step", "0.01", "-o", csv.string(), "--record", "body.a_B*",
                           "--record", "body.omegadot_B*", "--record", "body.alpha"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const tst::Csv table = tst::read_csv(csv);
  double worst = 0.0, drift = 0.0;
  for (const auto& row : table.rows) {
    for (const char* c : {"body.a_B[1]", "body.a_B[2]", "body.a_B[3]"})
      worst = std::max(worst, std::abs(row[table.column(c)]) / kG);
    drift = std::max(drift, std::abs(row[table.column("body.alpha")] - alpha));
  }
  std::printf("run over 1 s: max |a| %.2e g, max |alpha - alpha_trim| %.2e rad\n", worst, drift);
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(drift, 1e-6);
}

TEST(Trim, InfeasibleSpecificationNamesTheOpenResiduals) {
  RigidMissile m;
  const fs::path ssv = m.dir.path() / "trim.ssv";
  const tst::CommandResult r =
      tst::run_flexflight({"trim", m.ssd.string(), "--spec",
                           m.spec("min=-0.001 max=0.001").string(), "-o", ssv.string()});
  std::printf("%s", r.output.c_str());
  EXPECT_EQ(r.exit_code, 5) << r.output;
  EXPECT_NE(r.output.find("trim FAILED"), std::string::npos);
  EXPECT_NE(r.output.find("did not close"), std::string::npos);
  EXPECT_TRUE(fs::exists(ssv));
}

TEST(Trim, SpecificationErrorsNameTheLine) {
  RigidMissile m;
  const fs::path bad = m.dir.path() / "bad.trim";
  tst::write_file(bad, "free body.euler0[2]\nresidual body.nothing = 0\n");
  const tst::CommandResult r =
      tst::run_flexflight({"trim", m.ssd.string(), "--spec", bad.string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.trim:2:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no variable 'nothing'"), std::string::npos) << r.output;
  tst::write_file(bad, "free body.a_B[1]\nresidual body.a_B[3] = 0\n");
  const tst::CommandResult r2 =
      tst::run_flexflight({"trim", m.ssd.string(), "--spec", bad.string()});
  EXPECT_EQ(r2.exit_code, 2) << r2.output;
  EXPECT_NE(r2.output.find("bad.trim:1:"), std::string::npos) << r2.output;
}

TEST(Trim, FlexibleMissileStartsInEquilibriumAndHoldsItForOneSecond) {
  const fs::path ssd = fs::path(FF_FLEXIBLE_MISSILE) / "SystemStructure.ssd";
  if (!fs::exists(ssd)) GTEST_SKIP() << ssd << " is not built";
  master::TemporaryDirectory dir("ff-test-trim-flex");
  const fs::path spec = dir.path() / "flexible.trim", ssv = dir.path() / "trim.ssv";
  // Body level (no thrust, zero drag: the equilibrium is a straight glide or
  // climb with the body axis horizontal); the wings' pitch combination
  // (fins 1 and 4 up, 2 and 3 down: no side force, no roll) and the
  // vertical velocity are free.
  tst::write_file(spec,
                  "free body.v_I0[3] start=0 min=-100 max=100\n"
                  "free flow.delta[1] start=0 min=-0.3 max=0.3 scale=0.01 tie=flow.delta[4]:1 "
                  "tie=flow.delta[2]:-1 tie=flow.delta[3]:-1\n"
                  "residual body.a_B[3] = 0 scale=9.80665\n"
                  "residual body.omegadot_B[2] = 0\n"
                  "tolerance 1e-10\n");
  const std::vector<std::string> settings{
      "--set", "modal.static=true",
      "--set", "body.euler0[1]=0",
      "--set", "body.euler0[2]=0",
      "--set", std::string("flow.drag_file=") + FF_TEST_DATA + "/zero_drag.csv"};
  std::vector<std::string> args{"trim", ssd.string(), "--spec", spec.string(), "-o", ssv.string()};
  args.insert(args.end(), settings.begin(), settings.end());
  const auto t0 = std::chrono::steady_clock::now();
  const tst::CommandResult r = tst::run_flexflight(args);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::printf("%s(wall %.3f s)\n", r.output.c_str(), seconds);
  const fs::path csv = dir.path() / "run.csv";
  std::vector<std::string> run{
      "run",      ssd.string(), "--parameters", ssv.string(),      "--stop",   "1",
      "-o",       csv.string(), "--record",     "body.a_B*",       "--record", "body.omegadot_B*",
      "--record", "body.alpha", "--record",     "body.omega_B[2]", "--record", "flow.rho"};
  run.insert(run.end(), settings.begin(), settings.end());
  const tst::CommandResult rr = tst::run_flexflight(run);
  ASSERT_EQ(rr.exit_code, 0) << rr.output;
  const tst::Csv table = tst::read_csv(csv);
  auto a = [&](const std::vector<double>& row) {
    double s = 0.0;
    for (const char* c : {"body.a_B[1]", "body.a_B[2]", "body.a_B[3]"})
      s = std::max(s, std::abs(row[table.column(c)]) / kG);
    return s;
  };
  const auto& first = table.rows.front();
  const double rho0 = first[table.column("flow.rho")], alpha0 = first[table.column("body.alpha")];
  double worst = 0.0, unexplained = 0.0, dalpha = 0.0, q = 0.0, w = 0.0;
  for (const auto& row : table.rows) {
    worst = std::max(worst, a(row));
    // The climb (or descent) crosses the ISA density gradient: the lift,
    // mg at t0, scales with rho, so a_z = g (1 - rho / rho0).
    const double expected = kG * (1.0 - row[table.column("flow.rho")] / rho0);
    unexplained = std::max(unexplained, std::abs(row[table.column("body.a_B[3]")] - expected) / kG);
    dalpha = std::max(dalpha, std::abs(row[table.column("body.alpha")] - alpha0));
    q = std::max(q, std::abs(row[table.column("body.omega_B[2]")]));
    w = std::max(w, std::abs(row[table.column("body.omegadot_B[2]")]));
  }
  std::printf(
      "flexible run over 1 s (%zu rows): |a| at t0 %.2e g, max |a| %.2e g (not explained "
      "by the density change of the climb: %.2e g), max |alpha - alpha0| %.2e rad, max "
      "|q| %.2e rad/s, max |qdot| %.2e rad/s2\n",
      table.rows.size(), a(first), worst, unexplained, dalpha, q, w);
  EXPECT_LT(a(first), 1e-6);
  EXPECT_LT(std::abs(first[table.column("body.omegadot_B[2]")]), 1e-6);
  // Without thrust the only equilibrium with the body level is a straight
  // climb (or glide), which crosses the ISA density gradient: over the run
  // the density changes by eps = max |1 - rho/rho0|. A rigid body would keep
  // its angle of attack (lift and pitching moment both scale with rho), but
  // the flexible one's elastic deformation scales with the dynamic pressure,
  // which moves its moment balance and so its trim angle by O(eps alpha0);
  // the lift follows. What the run may drift by is bounded by that, with a
  // factor 2 of margin; anything else (a trim that is not an equilibrium, a
  // coupling error) shows as a larger drift.
  double eps = 0.0;
  for (const auto& row : table.rows)
    eps = std::max(eps, std::abs(1.0 - row[table.column("flow.rho")] / rho0));
  std::printf("density change over the run %.2e, alpha0 %.3e rad\n", eps, alpha0);
  ASSERT_GT(eps, 0.0);
  EXPECT_LT(dalpha, 2.0 * eps * std::abs(alpha0));
  EXPECT_LT(unexplained, 2.0 * eps);
  EXPECT_LT(worst, 2.0 * eps);
  EXPECT_LT(q, 4.0 * eps * std::abs(alpha0));  // rad/s: the drift of alpha over about 1 s
}
