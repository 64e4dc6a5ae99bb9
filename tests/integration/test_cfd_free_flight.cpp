// A coupled CFD free flight in CI: RigidBody + Flow with model = cfd on Flow.fmu's default coarse
// mesh (flow_cfd_body.msh, a finless cone-cylinder of the ARL caliber), run by the `flexflight`
// command on the ARL system (examples/arl_finner/arl_finner.ssp, FMUs loaded through the FMI C
// API) with the centroid moved forward so that the body is statically stable, started at 1 deg
// pitch with the case's 2500 rad/s spin (the mesh turns 7.2 deg a step).
//
// Reference, independent of the coupled CFD run: the same flight with model = coefficients fed
// by a steady sweep of the CFD solver alone (`flexflight-cfd`, Mach 3, alpha -2/0/2 deg) on the
// same mesh, the table made here. The two share the mesh and the flux scheme but nothing of the
// moving-mesh (ALE) time stepping, the FMU's frames, the placement of the mesh by the attitude
// or the loads' transformation to body axes; a sign or frame error there, or a mesh motion that
// spoils the flow at this spin, changes the pitch motion by O(1).
//
// Expected differences (why the tolerances): the quasi-steady table has no pitch damping (the
// unsteady flow gives Cmq + Cmalpha_dot ~ -95 on this body, fmu_flow/README.md: an amplitude
// change of ~ 6 % over the flight) and no lag; the steady residuals on this mesh stall near 2
// orders with forces wandering ~ 0.1-1 %; the mesh is not symmetric (at alpha = 0 a yaw moment
// of ~ 30 % of the pitch moment at 1 deg, turning with the spin in the CFD run, absent from the
// table; the faceted slip walls' roll moment is in the table as Cld). So: the total angle of
// attack and the pitch angle within 15 % of the initial angle, the body axes within 25 % of it,
// the speed within 0.05 %.
//
// Also: a second, shorter run repeats the first steps bit for bit (the FMU is deterministic with
// 2 threads), and with --log-level info its log ends with the CFD's cost per step, whose parts
// add up to the step.
#include "fmu_testing.hpp"

#include <Eigen/Dense>

#include <gtest/gtest.h>

#include <regex>

#include "csv_columns.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using ff::testing::Columns;

std::string env(const char* name) {
  const char* v = std::getenv(name);
  if (v == nullptr) throw std::runtime_error(std::string(name) + " is not set (run through ctest)");
  return v;
}

Columns read_csv(const std::string& file) { return ff::testing::read_csv_columns(file); }

double run(const std::string& cmd, const std::string& log) {
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system((cmd + " > " + log + " 2>&1").c_str());
  if (rc != 0) throw std::runtime_error(cmd + " failed (see " + log + ")");
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

constexpr double kXcg = 0.040;   // m from the nose: centre of pressure at ~ 4.8 calibers, aft of it
constexpr double kD = 0.010641;  // reference diameter [m]
constexpr double kStep = 5e-5;   // s
constexpr double kStop = 0.012;  // s, about half a pitch period
const std::string kPitch0 = "0.017453";  // rad, theta0 = 1 deg (velocity along x: alpha0 = 1 deg)

// The system's common settings: the ARL case with the cone-cylinder's centroid, no initial
// pitch or yaw rate, 1 deg pitch, velocity along x at Mach 3, 2500 rad/s spin, no roll, at the
// origin (set here: the shipped case flies the paper's Tab. 1).
std::string flight(const std::string& model_settings, const std::string& csv, double stop) {
  std::ostringstream cmd;
  cmd << "'" << env("FF_FLEXFLIGHT") << "' run '" << env("FF_ARL_SSP") << "' --no-progress"
      << " --step " << kStep << " --stop " << stop << " -o " << csv << " --set flow.x_cg=" << kXcg
      << " --set flow.x_ref=" << kXcg
      << " --set 'body.euler0[1]=0' --set 'body.euler0[2]=" << kPitch0
      << "' --set 'body.omega_B0[2]=0' --set 'body.omega_B0[3]=0'"
      << " --set 'body.euler0[3]=0' --set 'body.omega_B0[1]=2500' --set 'body.v_I0[1]=1020.88'"
      << " --set 'body.v_I0[2]=0' --set 'body.v_I0[3]=0' --set 'body.r_I0[1]=0'"
      << " --set 'body.r_I0[2]=0' --set 'body.r_I0[3]=0' " << model_settings;
  return cmd.str();
}

const std::string kCfd =
    "--set flow.model=cfd --set flow.mesh_file=flow_cfd_body.msh --set flow.cfd_order=1 "
    "--set flow.cfd_inner_iterations=10 --set flow.cfd_cfl=20 --set flow.cfd_threads=2";

struct Flights {
  Columns cfd, table, repeat;
  double wall_cfd = 0, wall_sweep = 0;
};

const Flights& flights() {
  static const Flights f = [] {
    Flights out;
    // The steady sweep on the FMU's own mesh (the file inside Flow.fmu, unpacked while `flow`
    // lives).
    const ff::master::ImportedFmu flow(ff::testing::fmu_path("Flow"));
    const auto mesh = flow.resources() / "flow_cfd_body.msh";
    {
      std::ofstream cfg("sweep.cfg");
      cfg.precision(17);
      cfg << "mesh = " << mesh.string() << "\norder = 1\ncfl = 20\ncfl_start = 5\n"
          << "max_iterations = 300\nresidual_drop = 4\nref_area = "
          << 0.25 * std::numbers::pi * kD * kD << "\nref_length = " << kD
          << "\nmoment_center = " << kXcg << " 0 0\n"
          << "pressure = 101325\ntemperature = 288.15\n"
          << "sweep_mach = 3\nsweep_alpha = -2 0 2\noutput = sweep\nwrite_vtk = false\n";
    }
    out.wall_sweep = run("'" + env("FF_FLEXFLIGHT_CFD") + "' sweep.cfg --threads 2", "sweep.log");
    // The table: the sweep's fit, with the steady roll moment at alpha = 0 as Cld at fin_cant =
    // 1 rad (the faceted slip walls of the coarse mesh give the finless body a small roll moment,
    // Cl = -CMx in the solver's mesh axes).
    const Columns sweep = read_csv("sweep_sweep.csv");
    double Cl0 = 0;
    for (std::size_t i = 0; i < sweep.at("alpha_deg").size(); ++i)
      if (sweep.at("alpha_deg")[i] == 0.0) Cl0 = -sweep.at("CMx")[i];
    {
      const Columns fit = read_csv("sweep_coefficients.csv");
      std::ofstream t("table.csv");
      t.precision(17);
      t << "mach,CX0,CX2,CNa,Cma,Cld\n"
        << fit.at("mach")[0] << ',' << fit.at("CX0")[0] << ',' << fit.at("CX2")[0] << ','
        << fit.at("CNa")[0] << ',' << fit.at("Cma")[0] << ',' << Cl0 << '\n';
    }
    const std::string table = std::filesystem::absolute("table.csv").string();
    out.wall_cfd = run(flight(kCfd, "cfd.csv", kStop), "cfd.log");
    run(flight(kCfd, "cfd_repeat.csv", 20 * kStep) + " --log-level info", "cfd_repeat.log");
    run(flight("--set flow.model=coefficients --set flow.coefficients_file=" + table +
                   " --set flow.fin_cant=1",
               "table_flight.csv", kStop),
        "table_flight.log");
    out.cfd = read_csv("cfd.csv");
    out.repeat = read_csv("cfd_repeat.csv");
    out.table = read_csv("table_flight.csv");
    std::printf("  sweep %.1f s wall, CFD flight %.1f s wall (%zu steps, %.0f cells)\n",
                out.wall_sweep, out.wall_cfd, out.cfd.at("time").size() - 1,
                out.cfd.at("flow.cfd_cells").back());
    return out;
  }();
  return f;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

TEST(CfdFreeFlight, FollowsTheCoefficientModelOfTheSteadySweep) {
  const Flights& f = flights();
  const auto& t = f.cfd.at("time");
  ASSERT_EQ(t.size(), f.table.at("time").size());
  ASSERT_NEAR(t.back(), kStop, 1e-12);
  const double q_max = max_abs(f.table.at("body.omega_B[2]"));
  const double alpha0 = std::stod(kPitch0);
  // Largest difference of a column over the flight.
  auto largest = [&](const std::string& name) {
    double m = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      m = std::max(m, std::abs(f.cfd.at(name)[i] - f.table.at(name)[i]));
    return m;
  };
  double d_v = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    d_v =
        std::max(d_v, std::abs(f.cfd.at("flow.airspeed")[i] / f.table.at("flow.airspeed")[i] - 1));
  const double dq = largest("body.omega_B[2]"), dr = largest("body.omega_B[3]");
  const double dtheta = largest("body.euler[2]"), dpsi = largest("body.euler[1]");
  const double dalpha = largest("flow.alpha_total"), dp = largest("body.omega_B[1]");
  const std::size_t n = t.size() - 1;
  const double deg = 180 / std::numbers::pi;
  std::printf(
      "  at t = %.4f s (CFD / table): q %.3f / %.3f, r %.3f / %.3f, p %.2f / %.2f rad/s, "
      "alpha_t %.4f / %.4f deg\n",
      t[n], f.cfd.at("body.omega_B[2]")[n], f.table.at("body.omega_B[2]")[n],
      f.cfd.at("body.omega_B[3]")[n], f.table.at("body.omega_B[3]")[n],
      f.cfd.at("body.omega_B[1]")[n], f.table.at("body.omega_B[1]")[n],
      f.cfd.at("flow.alpha_total")[n] * deg, f.table.at("flow.alpha_total")[n] * deg);
  std::printf(
      "  largest differences: q %.3f, r %.3f rad/s (largest |q| %.3f); theta %.2e, psi "
      "%.2e, alpha_t %.2e rad (alpha0 %.2e); speed %.2e relative; spin %.3f rad/s\n",
      dq, dr, q_max, dtheta, dpsi, dalpha, alpha0, d_v, dp);
  // Angle between the two body axes (the attitude, whatever the roll angle).
  double daxis = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    auto axis = [&](const Columns& c) {
      const double w = c.at("body.quat[1]")[i], x = c.at("body.quat[2]")[i],
                   y = c.at("body.quat[3]")[i], z = c.at("body.quat[4]")[i];
      return Eigen::Vector3d(1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y));
    };
    const Eigen::Vector3d e1 = axis(f.cfd), e2 = axis(f.table);
    daxis = std::max(daxis, std::atan2(e1.cross(e2).norm(), e1.dot(e2)));
  }
  const double spin_change = std::abs(f.table.at("body.omega_B[1]")[n] - 2500);
  std::printf("  body axes apart by %.2e rad at most (alpha0 %.2e); spin change %.2f rad/s\n",
              daxis, alpha0, spin_change);
  EXPECT_GT(q_max, 1.0);  // the body pitched: a real signal
  EXPECT_LT(dalpha, 0.15 * alpha0);
  EXPECT_LT(dtheta, 0.15 * alpha0);
  // The yaw, out of the plane of the initial pitch, comes from the gyroscopic coupling (small
  // here) and, in the CFD run, from the mesh's asymmetric yaw moment (about 30 % of the pitch
  // moment at 1 deg in the sweep, turning with the spin): the axes' bound is wider.
  EXPECT_LT(daxis, 0.25 * alpha0);
  EXPECT_LT(d_v, 5e-4);
  // The spin changes by the faceted mesh's roll moment; steady (table) and moving-mesh values
  // of it differ by ~ 20 %.
  EXPECT_LT(dp, 0.3 * spin_change + 0.5);
}

TEST(CfdFreeFlight, RepeatsBitForBit) {
  const Flights& f = flights();
  const auto& t = f.repeat.at("time");
  ASSERT_EQ(t.size(), 21u);
  for (const auto& [name, values] : f.repeat) {
    ASSERT_TRUE(f.cfd.count(name)) << name;
    for (std::size_t i = 0; i < t.size(); ++i)
      EXPECT_EQ(values[i], f.cfd.at(name)[i]) << name << " at t = " << t[i];
  }
}

// "CFD: 20 physical steps of N cells, T ms a step: mesh motion a, geometry and GCL b,
// sub-iterations c, loads and Q d, FMU exchange e ms; ..." (fmu_flow/fmu/flow_model_cfd.cpp).
TEST(CfdFreeFlight, LogsTheCostPerStep) {
  (void)flights();
  std::ifstream in("cfd_repeat.log");
  std::stringstream text;
  text << in.rdbuf();
  const std::string log = text.str();
  const std::regex line(
      "CFD: 20 physical steps of ([0-9]+) cells, ([0-9.]+) ms a step: mesh motion ([0-9.]+), "
      "geometry and GCL ([0-9.]+), sub-iterations ([0-9.]+), loads and Q ([0-9.]+), FMU "
      "exchange ([0-9.]+) ms");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, line)) << log;
  std::printf("  %s\n", m.str().c_str());
  double parts = 0.0;
  for (int k = 3; k <= 7; ++k) parts += std::stod(m[k].str());
  const double step = std::stod(m[2].str()), iterations = std::stod(m[5].str());
  EXPECT_NEAR(parts, step, 0.01 * step + 0.02);  // the parts as printed (2 decimals)
  EXPECT_GT(iterations, 0.5 * step);             // the sub-iterations are most of a step
  EXPECT_EQ(log.find("logCalls"), std::string::npos) << "info must not trace the calls";
}

}  // namespace

// Newton–Krylov sub-iterations (cfd_krylov_vectors) at second order on the same body: 10 coupled
// steps, each converged 6 orders, by two different Newton–Krylov settings (GMRES vectors and
// CFL). The converged steps solve the same discrete equations, so the two flights' loads agree
// to the iteration error: measured 2.3e-8 of the largest |F| component and 8.1e-7 of |M|'s
// (bound 1e-4 of each). With first-order holds set during the Newton iterations the moments
// differed by 1.4e-3; with Newton–Krylov in the initial steady solution from 2 orders on (the
// limiters then froze at different states), by 6.1e-5.
TEST(CfdFreeFlight, NewtonKrylovConvergesEverySecondOrderStep) {
  const std::string common =
      "--set flow.model=cfd --set flow.mesh_file=flow_cfd_body.msh --set flow.cfd_order=2 "
      "--set flow.cfd_threads=2 --set flow.cfd_inner_drop=6 --set flow.cfd_inner_iterations=60 ";
  const double stop = 10 * kStep;
  const double wall_a = run(flight(common + "--set flow.cfd_krylov_vectors=10 "
                                            "--set flow.cfd_krylov_cfl=2000",
                                   "nk_a.csv", stop),
                            "nk_a.log");
  const double wall_b = run(flight(common + "--set flow.cfd_krylov_vectors=20 "
                                            "--set flow.cfd_krylov_cfl=500",
                                   "nk_b.csv", stop),
                            "nk_b.log");
  const Columns a = read_csv("nk_a.csv"), b = read_csv("nk_b.csv");
  ASSERT_EQ(a.at("time").size(), 11u);
  ASSERT_EQ(b.at("time").size(), 11u);
  EXPECT_EQ(a.at("flow.cfd_unconverged_steps").back(), 0.0);
  EXPECT_EQ(b.at("flow.cfd_unconverged_steps").back(), 0.0);
  double worst_used = 0;
  for (std::size_t i = 1; i < a.at("time").size(); ++i)
    worst_used =
        std::max({worst_used, a.at("flow.cfd_inner_used")[i], b.at("flow.cfd_inner_used")[i]});
  for (const char* vec : {"flow.F_B", "flow.M_B"}) {
    double magnitude = 0, diff = 0;
    for (int k = 1; k <= 3; ++k) {
      const std::string name = std::string(vec) + "[" + std::to_string(k) + "]";
      magnitude = std::max(magnitude, max_abs(a.at(name)));
      for (std::size_t i = 0; i < a.at(name).size(); ++i)
        diff = std::max(diff, std::abs(a.at(name)[i] - b.at(name)[i]));
    }
    std::printf("  %s: largest difference %.3g of the largest component %.4g (%.2g)\n", vec, diff,
                magnitude, diff / magnitude);
    EXPECT_LT(diff, 1e-4 * magnitude) << vec;
  }
  std::printf(
      "  Newton-Krylov flights: %.1f s and %.1f s wall, at most %.0f sub-iterations a step\n",
      wall_a, wall_b, worst_used);
  EXPECT_LE(worst_used, 40.0);
}
