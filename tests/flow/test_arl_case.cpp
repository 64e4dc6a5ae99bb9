// The default flight case end to end: `flexflight run arl_finner.ssp` (the
// README's command) with the packed RigidBody and Flow FMUs, from the paper's
// Tab. 1 (../shared/cases/arl_finner.md). Checks the run time, the conversion
// of Tab. 1 into our frames both ways (the values typed in here from the
// table, against the run's state at t = 0), the initial total angle of attack
// (DESIGN.md: a few tenths of a degree, derived in the paper's own frame), the
// range, the largest yaw against linear theory's epicyclic arms from the
// initial state; and, on a small-yaw variant of the same system (the linear
// coefficient regime), the pitch/yaw epicyclic motion against McCoy's linear
// theory with the shipped coefficients at the mean flight condition (the run
// has gravity and Mach-dependent coefficients, so the tolerances are wider
// than the clean linear-theory test's), with the strip model's table and with
// the CFD sweep's table (arl_finner_cfd_coefficients.csv).
#include "csv_columns.hpp"
#include "fmu_testing.hpp"

#include <flexflight/aero/coefficient_table.hpp>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

using Complex = std::complex<double>;

namespace {

// The paper's mass properties and the derived caliber (examples/arl_finner/README.md).
constexpr double mass = 4.84e-2, Ixx = 7.40e-7, Iyy = 4.84e-5, d = 0.010641;

std::string env(const char* name) {
  const char* v = std::getenv(name);
  if (v == nullptr) throw std::runtime_error(std::string(name) + " is not set (run through ctest)");
  return v;
}

struct ArlRun {
  std::map<std::string, std::vector<double>> c;
  double wall = 0.0;
  std::size_t rows() const { return c.at("time").size(); }
  double at(const std::string& n, std::size_t i) const { return c.at(n).at(i); }
  Eigen::Vector3d vec(const std::string& n, std::size_t i) const {
    return {at(n + "[1]", i), at(n + "[2]", i), at(n + "[3]", i)};
  }
  Eigen::Quaterniond quat(std::size_t i) const {
    return {at("body.quat[1]", i), at("body.quat[2]", i), at("body.quat[3]", i),
            at("body.quat[4]", i)};
  }
};

ArlRun fly(const std::string& name, const std::string& settings) {
  ArlRun out;
  const std::string csv = name + ".csv";
  const std::string cmd = "'" + env("FF_FLEXFLIGHT") + "' run '" + env("FF_ARL_SSP") +
                          "' --no-progress --every 10 " + settings + " -o " + csv + " > " + name +
                          ".log 2>&1";
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system(cmd.c_str());
  out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (rc != 0) throw std::runtime_error(cmd + " failed (see " + name + ".log)");
  out.c = ff::testing::read_csv_columns(csv);
  return out;
}

// The shipped case: Tab. 1.
const ArlRun& run() {
  static const ArlRun r = fly("arl_finner_test", "");
  return r;
}

// Small yaw: body axis 0.22 deg off the velocity, transverse rates 3 and -2 rad/s.
const std::string small_yaw_settings =
    "--set body.v_I0[1]=1020.88 --set body.v_I0[2]=0 --set body.v_I0[3]=0 "
    "--set body.euler0[1]=0.0017453 --set body.euler0[2]=0.0034907 --set body.euler0[3]=0 "
    "--set body.omega_B0[1]=2500 --set body.omega_B0[2]=3 --set body.omega_B0[3]=-2";
const ArlRun& small_yaw_run() {
  static const ArlRun r = fly("arl_finner_small_yaw", small_yaw_settings);
  return r;
}

// The same flight with the rigid body's tolerances 1000 times tighter.
const ArlRun& tight_run() {
  static const ArlRun r = fly("arl_finner_tight", "--set body.rtol=1e-13 --set body.atol=1e-15");
  return r;
}

// Tab. 1 as the paper prints it (x downrange, y left, z up).
struct Table1 {
  Eigen::Vector3d r{4.593, -0.200, -0.159};         // C.G. position [m]
  Eigen::Vector3d v{1030.81, 22.064, 86.278};       // C.G. velocity [m/s]
  double phi = 2.051, theta = 0.088, psi = -0.023;  // Euler angles about X, Y, Z [rad]
  Eigen::Vector3d omega{2518.39, -52.802, 22.233};  // body rates [rad/s]
};

// The paper's body axis in its own axes: T_B-I's first row.
Eigen::Vector3d paper_body_axis(const Table1& t) {
  return {std::cos(t.theta) * std::cos(t.psi), -std::cos(t.theta) * std::sin(t.psi),
          std::sin(t.theta)};
}

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 /
         std::numbers::pi;
}

TEST(ArlCase, ShippedSystemFilesAreSchemaValid) {
  const std::filesystem::path dir =
      std::filesystem::path(env("FF_SOURCE_DIR")) / "examples/arl_finner";
  EXPECT_EQ(ff::testing::xmllint_errors(dir / "SystemStructure.ssd",
                                        ff::testing::ssp1_schema("SystemStructureDescription.xsd")),
            "");
  EXPECT_EQ(
      ff::testing::xmllint_errors(dir / "arl_finner.ssv",
                                  ff::testing::ssp1_schema("SystemStructureParameterValues.xsd")),
      "");
}

TEST(ArlCase, RunsInUnderFiveSeconds) {
  std::printf("  flexflight run arl_finner.ssp: %.3f s wall, %zu rows\n", run().wall, run().rows());
#ifndef FF_SANITIZED_BUILD  // instrumented code runs 15-25 times slower
  EXPECT_LT(run().wall, 5.0);
#endif
  const double range = run().at("body.r_I[1]", run().rows() - 1) - run().at("body.r_I[1]", 0);
  EXPECT_NEAR(range, 100.0, 5.0);  // the paper's ~100 m
}

TEST(ArlCase, DefaultTolerancesMatchATightReferenceRunToOnePartInAMillion) {
  // Range, spin and yaw at the end, and the largest total yaw, of the shipped
  // run (rtol 1e-10) against rtol 1e-13: within 1e-6 relative (the yaw angle
  // relative to its largest magnitude over the flight).
  const ArlRun &a = run(), &b = tight_run();
  ASSERT_EQ(a.rows(), b.rows());
  const std::size_t n = a.rows() - 1;
  auto rel = [](double x, double ref) { return std::abs(x - ref) / std::abs(ref); };
  const double range_a = a.at("body.r_I[1]", n) - a.at("body.r_I[1]", 0);
  const double range_b = b.at("body.r_I[1]", n) - b.at("body.r_I[1]", 0);
  double psi_max = 0.0, yaw_a = 0.0, yaw_b = 0.0;
  for (std::size_t i = 0; i <= n; ++i) {
    psi_max = std::max(psi_max, std::abs(b.at("body.euler[1]", i)));
    yaw_a = std::max(yaw_a, a.at("body.alpha_total", i));
    yaw_b = std::max(yaw_b, b.at("body.alpha_total", i));
  }
  const double d_range = rel(range_a, range_b);
  const double d_spin = rel(a.at("body.omega_B[1]", n), b.at("body.omega_B[1]", n));
  const double d_psi = std::abs(a.at("body.euler[1]", n) - b.at("body.euler[1]", n)) / psi_max;
  const double d_yaw = rel(yaw_a, yaw_b);
  std::printf(
      "  against rtol 1e-13: range %.2e, spin %.2e, yaw angle %.2e, largest total yaw %.2e\n",
      d_range, d_spin, d_psi, d_yaw);
  EXPECT_LT(d_range, 1e-6);
  EXPECT_LT(d_spin, 1e-6);
  EXPECT_LT(d_psi, 1e-6);
  EXPECT_LT(d_yaw, 1e-6);
}

TEST(ArlCase, TableOneConvertsIntoOurFramesAndBack) {
  const Table1 t;
  const ArlRun& r = run();
  // Forward: y and z change sign; the Euler angles keep their values; p stays, q and r flip.
  const Eigen::Vector3d flip(1.0, -1.0, -1.0);
  EXPECT_LT((r.vec("body.r_I", 0) - flip.cwiseProduct(t.r)).norm(), 1e-12);
  EXPECT_LT((r.vec("body.v_I", 0) - flip.cwiseProduct(t.v)).norm(), 1e-9);
  EXPECT_LT((r.vec("body.omega_B", 0) - flip.cwiseProduct(t.omega)).norm(), 1e-9);
  // Back: the run's attitude at t = 0 in the paper's frame. Our body x axis,
  // turned into the paper's axes, is the first row of its T_B-I; our Euler
  // angles 3-2-1 from the quaternion are its (psi, theta, phi).
  const Eigen::Matrix3d R = r.quat(0).normalized().toRotationMatrix();  // body -> inertial
  const Eigen::Vector3d axis_paper = flip.cwiseProduct(Eigen::Vector3d(R.col(0)));
  EXPECT_LT((axis_paper - paper_body_axis(t)).norm(), 1e-12);
  EXPECT_NEAR(r.at("body.euler[1]", 0), t.psi, 1e-12);
  EXPECT_NEAR(r.at("body.euler[2]", 0), t.theta, 1e-12);
  EXPECT_NEAR(r.at("body.euler[3]", 0), t.phi, 1e-12);
  // The paper's body y', z' axes are ours turned by pi about x.
  const Eigen::Vector3d y_paper = -flip.cwiseProduct(Eigen::Vector3d(R.col(1)));
  const Eigen::Vector3d omega_I_paper = flip.cwiseProduct(R * r.vec("body.omega_B", 0));
  EXPECT_NEAR(omega_I_paper.dot(y_paper), t.omega.y(), 1e-9);
}

TEST(ArlCase, InitialTotalAngleOfAttackIsAFewTenthsOfADegree) {
  // Derived in the paper's frame alone (its body axis against its velocity),
  // and in ours (the run's body axis against its velocity, and alpha_total).
  const Table1 t;
  const double paper = angle_deg(paper_body_axis(t), t.v);
  const Eigen::Vector3d e = run().quat(0).toRotationMatrix().col(0);
  const double ours = angle_deg(e, run().vec("body.v_I", 0));
  std::printf("  initial total angle of attack: %.4f deg (paper's frame), %.4f deg (run)\n", paper,
              ours);
  EXPECT_NEAR(ours, paper, 1e-9);
  EXPECT_NEAR(run().at("body.alpha_total", 0) * 180 / std::numbers::pi, paper, 1e-9);
  EXPECT_GT(paper, 0.1);
  EXPECT_LT(paper, 0.3);  // DESIGN.md: within about 0.3 deg
}

// Complex yaw xi = (v - e)_y + i (v - e)_z against arc length.
void complex_yaw(const ArlRun& r, std::vector<double>& s, std::vector<Complex>& xi) {
  s.assign(1, 0.0);
  xi.clear();
  for (std::size_t i = 0; i < r.rows(); ++i) {
    const Eigen::Vector3d v = r.vec("body.v_I", i);
    const Eigen::Vector3d e = r.quat(i).toRotationMatrix().col(0), u = v.normalized();
    xi.emplace_back(u.y() - e.y(), u.z() - e.z());
    if (i > 0)
      s.push_back(s.back() + 0.5 * (v.norm() + r.vec("body.v_I", i - 1).norm()) *
                                 (r.at("time", i) - r.at("time", i - 1)));
  }
}

TEST(ArlCase, LargestYawMatchesTheEpicyclicArmsOfTheInitialState) {
  // Linear theory at t = 0: xi = K_f e^{phi_f s} + K_s e^{phi_s s} with
  // phi = i (P +- D) / 2 (no damping), from xi(0) and xi'(0) = the transverse
  // angular velocity in inertial axes over V (the yaw of the velocity turns
  // slowly). The largest |xi| is then about |K_f| + |K_s|; the run adds the
  // damping (smaller) and the crossflow terms (Cm2 > 0 weakens the restoring
  // moment: larger): within 25 %.
  const ArlRun& r = run();
  const double V = r.vec("body.v_I", 0).norm(), p = r.at("body.omega_B[1]", 0);
  const auto c = ff::aero::CoefficientTable::read_csv(
                     ff::master::ImportedFmu(ff::testing::fmu_path("Flow")).resources() /
                     "arl_finner_coefficients.csv")
                     .at(r.at("flow.mach", 0));
  const double rho = r.at("flow.rho", 0), S = 0.25 * std::numbers::pi * d * d;
  const double P = Ixx * p / (Iyy * V), M = rho * S * d * c.Cma / (2 * Iyy);
  const double D = std::sqrt(P * P - 4 * M);
  const Complex phi_f(0.0, (P + D) / 2), phi_s(0.0, (P - D) / 2);
  std::vector<double> s;
  std::vector<Complex> xi;
  complex_yaw(r, s, xi);
  const Eigen::Matrix3d R = r.quat(0).toRotationMatrix();
  const Eigen::Vector3d w_I = R * r.vec("body.omega_B", 0);
  // e' = (w x e) / V; xi' = -(e')_y - i (e')_z.
  const Eigen::Vector3d de = w_I.cross(Eigen::Vector3d(R.col(0))) / V;
  const Complex xi0 = xi[0], dxi0(-de.y(), -de.z());
  const Complex K_f = (dxi0 - phi_s * xi0) / (phi_f - phi_s), K_s = xi0 - K_f;
  double largest = 0.0, largest_total = 0.0;
  for (std::size_t i = 0; i < xi.size(); ++i) {
    largest = std::max(largest, std::abs(xi[i]));
    largest_total = std::max(largest_total, r.at("body.alpha_total", i));
  }
  const double predicted = std::abs(K_f) + std::abs(K_s);
  std::printf(
      "  largest |xi| %.3f deg (alpha_total %.3f deg), linear-theory arms %.3f + %.3f "
      "= %.3f deg\n",
      std::asin(largest) * 180 / std::numbers::pi, largest_total * 180 / std::numbers::pi,
      std::abs(K_f) * 180 / std::numbers::pi, std::abs(K_s) * 180 / std::numbers::pi,
      predicted * 180 / std::numbers::pi);
  EXPECT_NEAR(largest / predicted, 1.0, 0.25);
  EXPECT_GT(largest_total * 180 / std::numbers::pi, 2.0);  // "several degrees"
}

// The small-yaw flight's epicyclic frequencies and damping against McCoy's linear theory with
// the coefficients of `table` (a file of the Flow FMU's resources) at the flight's mean Mach.
void expect_linear_theory(const ArlRun& r, const std::string& table) {
  // Complex yaw against arc length, resampled on a uniform grid.
  std::vector<double> s;
  std::vector<Complex> xi;
  complex_yaw(r, s, xi);
  double V_sum = 0, p_sum = 0, rho_sum = 0, M_sum = 0;
  for (std::size_t i = 0; i < r.rows(); ++i) {
    V_sum += r.vec("body.v_I", i).norm(), p_sum += r.at("body.omega_B[1]", i);
    rho_sum += r.at("flow.rho", i), M_sum += r.at("flow.mach", i);
  }
  const double n = static_cast<double>(r.rows());
  const double V = V_sum / n, p = p_sum / n, rho = rho_sum / n, mach = M_sum / n;
  const double h = 0.1;
  std::vector<Complex> u;
  for (double x = 0.0; x <= s.back(); x += h) {
    const auto k =
        static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), x) - s.begin()) - 1;
    const std::size_t k1 = std::min(k + 1, s.size() - 1);
    const double f = k1 == k ? 0.0 : (x - s[k]) / (s[k1] - s[k]);
    u.push_back(xi[k] + f * (xi[k1] - xi[k]));
  }
  // Linear prediction of order 3 (the third root takes the slow gravity drift).
  const auto m = static_cast<Eigen::Index>(u.size()) - 3;
  Eigen::MatrixXcd A(m, 3);
  Eigen::VectorXcd b(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    const auto i = static_cast<std::size_t>(k);
    A(k, 0) = u[i + 2], A(k, 1) = u[i + 1], A(k, 2) = u[i];
    b(k) = -u[i + 3];
  }
  const Eigen::VectorXcd a = A.colPivHouseholderQr().solve(b);
  Eigen::Matrix3cd companion = Eigen::Matrix3cd::Zero();
  companion.row(0) = -a.transpose();
  companion(1, 0) = companion(2, 1) = 1.0;
  std::vector<Complex> roots;
  for (const Complex& z : Eigen::ComplexEigenSolver<Eigen::Matrix3cd>(companion).eigenvalues())
    roots.push_back(std::log(z) / h);
  std::sort(roots.begin(), roots.end(),
            [](Complex x, Complex y) { return std::abs(x.imag()) > std::abs(y.imag()); });
  roots.resize(2);
  if (roots[0].imag() < roots[1].imag()) std::swap(roots[0], roots[1]);

  // McCoy's linear theory (as in test_linear_theory.cpp) at the mean condition.
  const auto c = ff::aero::CoefficientTable::read_csv(
                     ff::master::ImportedFmu(ff::testing::fmu_path("Flow")).resources() / table)
                     .at(mach);
  const double S = 0.25 * std::numbers::pi * d * d, rs = rho * S / (2 * mass);
  const double P = Ixx * p / (Iyy * V), M = rho * S * d * c.Cma / (2 * Iyy);
  const double H = rs * (c.CNa - 2 * c.CX0 - mass * d * d / Iyy * c.Cmq);
  const double T = rs * (c.CNa - c.CX0 + mass * d * d / Ixx * c.Cmpa);
  const double D = std::sqrt(P * P - 4 * M);
  const Complex theory[2] = {Complex(-(H - P * (2 * T - H) / D) / 2, (P + D) / 2),
                             Complex(-(H + P * (2 * T - H) / D) / 2, (P - D) / 2)};
  std::printf("  mean Mach %.3f, V %.1f m/s, p %.0f rad/s\n", mach, V, p);
  for (int k = 0; k < 2; ++k) {
    const auto i = static_cast<std::size_t>(k);
    std::printf(
        "  %s: %.2f rad/s (%.2f Hz; theory %.2f rad/s, %+.2f%%), damping %.2f 1/s "
        "(theory %.2f, %+.1f%%)\n",
        k == 0 ? "fast" : "slow", roots[i].imag() * V, roots[i].imag() * V / (2 * std::numbers::pi),
        theory[i].imag() * V, 100 * (roots[i].imag() / theory[i].imag() - 1), roots[i].real() * V,
        theory[i].real() * V, 100 * (roots[i].real() / theory[i].real() - 1));
    EXPECT_NEAR(roots[i].imag() / theory[i].imag(), 1.0, 0.03);
    EXPECT_NEAR(roots[i].real() / theory[i].real(), 1.0, 0.15);
  }
}

TEST(ArlCase, SmallYawEpicyclicMotionFollowsLinearTheory) {
  expect_linear_theory(small_yaw_run(), "arl_finner_coefficients.csv");
}

// The shipped table of the CFD sweep (fmu_flow/resources/arl_finner_cfd_coefficients.csv, in
// Flow.fmu): the same small-yaw flight flown with it, selected by its resource name.
TEST(ArlCase, SmallYawFlightWithTheCfdTableFollowsLinearTheory) {
  const std::string table = "arl_finner_cfd_coefficients.csv";
  const ArlRun r = fly("arl_finner_small_yaw_cfd_table",
                       small_yaw_settings + " --set flow.coefficients_file=" + table);
  expect_linear_theory(r, table);
}

}  // namespace
