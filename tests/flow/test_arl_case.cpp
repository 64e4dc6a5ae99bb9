// The default flight case end to end: `flexflight run arl_finner.ssp` (the
// README's command) with the packed RigidBody and Flow FMUs; checks the run
// time, the initial alignment of the body axis with the velocity (DESIGN.md:
// within about 0.3 deg), the range, and the pitch/yaw epicyclic motion against
// McCoy's linear theory with the shipped coefficients at the mean flight
// condition (the run has gravity and Mach-dependent coefficients, so the
// tolerances are wider than the clean linear-theory test's).
#include "csv_columns.hpp"
#include "fmu_testing.hpp"

#include <flexflight/aero/coefficient_table.hpp>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

using cd = std::complex<double>;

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

const ArlRun& run() {
  static const ArlRun r = [] {
    ArlRun out;
    const std::string csv = "arl_finner_test.csv";
    const std::string cmd = "'" + env("FF_FLEXFLIGHT") + "' run '" + env("FF_ARL_SSP") +
                            "' --no-progress --every 10 -o " + csv + " > arl_finner_test.log 2>&1";
    const auto t0 = std::chrono::steady_clock::now();
    const int rc = std::system(cmd.c_str());
    out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (rc != 0) throw std::runtime_error(cmd + " failed (see arl_finner_test.log)");
    out.c = ff::testing::read_csv_columns(csv);
    return out;
  }();
  return r;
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
  EXPECT_LT(run().wall, 5.0);
  EXPECT_NEAR(run().at("body.r_I[1]", run().rows() - 1), 100.0, 5.0);  // the paper's ~100 m
}

TEST(ArlCase, BodyAxisStartsWithinAThirdOfADegreeOfTheVelocity) {
  const Eigen::Vector3d e = run().quat(0).toRotationMatrix().col(0);
  const Eigen::Vector3d v = run().vec("body.v_I", 0).normalized();
  const double angle = std::acos(std::min(1.0, e.dot(v))) * 180 / std::numbers::pi;
  std::printf("  initial angle between body axis and velocity: %.3f deg\n", angle);
  EXPECT_LT(angle, 0.3);
}

TEST(ArlCase, EpicyclicMotionFollowsLinearTheory) {
  const ArlRun& r = run();
  // Complex yaw against arc length, resampled on a uniform grid.
  std::vector<double> s{0.0};
  std::vector<cd> xi;
  double V_sum = 0, p_sum = 0, rho_sum = 0, M_sum = 0;
  for (std::size_t i = 0; i < r.rows(); ++i) {
    const Eigen::Vector3d v = r.vec("body.v_I", i);
    const Eigen::Vector3d e = r.quat(i).toRotationMatrix().col(0), u = v.normalized();
    xi.emplace_back(u.y() - e.y(), u.z() - e.z());
    if (i > 0)
      s.push_back(s.back() + 0.5 * (v.norm() + r.vec("body.v_I", i - 1).norm()) *
                                 (r.at("time", i) - r.at("time", i - 1)));
    V_sum += v.norm(), p_sum += r.at("body.omega_B[1]", i), rho_sum += r.at("flow.rho", i);
    M_sum += r.at("flow.mach", i);
  }
  const double n = static_cast<double>(r.rows());
  const double V = V_sum / n, p = p_sum / n, rho = rho_sum / n, mach = M_sum / n;
  const double h = 0.1;
  std::vector<cd> u;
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
  std::vector<cd> roots;
  for (const cd& z : Eigen::ComplexEigenSolver<Eigen::Matrix3cd>(companion).eigenvalues())
    roots.push_back(std::log(z) / h);
  std::sort(roots.begin(), roots.end(),
            [](cd x, cd y) { return std::abs(x.imag()) > std::abs(y.imag()); });
  roots.resize(2);
  if (roots[0].imag() < roots[1].imag()) std::swap(roots[0], roots[1]);

  // McCoy's linear theory (as in test_linear_theory.cpp) at the mean condition.
  const auto c = ff::aero::CoefficientTable::read_csv(
                     ff::master::ImportedFmu(ff::testing::fmu_path("Flow")).resources() /
                     "arl_finner_coefficients.csv")
                     .at(mach);
  const double S = 0.25 * std::numbers::pi * d * d, rs = rho * S / (2 * mass);
  const double P = Ixx * p / (Iyy * V), M = rho * S * d * c.Cma / (2 * Iyy);
  const double H = rs * (c.CNa - 2 * c.CX0 - mass * d * d / Iyy * c.Cmq);
  const double T = rs * (c.CNa - c.CX0 + mass * d * d / Ixx * c.Cmpa);
  const double D = std::sqrt(P * P - 4 * M);
  const cd theory[2] = {cd(-(H - P * (2 * T - H) / D) / 2, (P + D) / 2),
                        cd(-(H + P * (2 * T - H) / D) / 2, (P - D) / 2)};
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

}  // namespace
