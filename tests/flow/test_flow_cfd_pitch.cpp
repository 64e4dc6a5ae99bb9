// Pitch damping of the Flow FMU with model = cfd, through the FMI C API, on a mesh made here by
// gmsh from tests/flow/geo/cone_cylinder_revolved.geo (the Flow FMU's cone-cylinder body: d =
// 10.641 mm, 3-calibre cone, 10 calibres; half body, hexahedra, mirror symmetric about z = 0),
// second order, Mach 2.97 at 1 km, moments about x_m = 6.58 calibres from the nose.
//
// 1. Steady flow at +alpha with ff_cfd alone (mesh axes, the FMU's solver settings): the residual
//    falls several orders; the cone's axial force matches Taylor-Maccoll cone flow; the cone's
//    normal-force slope is near 2 (slender-body and linear theory give 2 for any slender cone);
//    the afterbody carries lift (supersonic carry-over, zero in slender-body theory). The mesh is
//    mirror symmetric, so -alpha is the same discrete problem with the signs changed: CN(0) = 0,
//    checked on the FMU's own steady solution at alpha = 0.
// 2. Forced pitch oscillation theta = A sin(W t) at constant inertial velocity (alpha = theta,
//    q = theta'), least squares of Cm = Cm0 + Cm_alpha theta + (Cmq + Cm_alphadot) theta' d / V
//    over the last period (k = W d / 2V = 0.016): (a) the in-phase part equals the steady
//    Cm_alpha (quasi-steady limit, k small); (b) the out-of-phase part is damping (< 0), and its
//    ratio to the stiffness agrees with the strip model of the same body (model = strip) within
//    the terms the strip model leaves out, as sized by slender-body theory (see the assertion).
// 3. With FF_PITCH_PLUNGE=1 (flow_cfd_pitch_fine): a plunge oscillation with ff_cfd alone gives
//    Cm_alphadot by itself.
// Environment: FF_PITCH_N (mesh scale, 1), FF_PITCH_STEPS (steps a period, 40), FF_PITCH_INNER
// (sub-iterations, 30), FF_PITCH_STEADY (steady iterations, 600), FF_PITCH_PLUNGE (0).
#include "cfd_flow_options.hpp"
#include "cfd_test_util.hpp"
#include "flow_test_util.hpp"
#include "fmu_testing.hpp"

#include <flexflight/atmosphere/isa1976.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <flexflight/cfd/ale.hpp>
#include <flexflight/cfd/forces.hpp>
#include <flexflight/cfd/solver.hpp>

using ff::master::FmuInstance;
using ff::master::ImportedFmu;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kD = 0.010641;     // m, body diameter, reference length (S = pi d^2 / 4)
constexpr double kLn = 3 * kD;      // m, conical nose
constexpr double kL = 10 * kD;      // m, body length
constexpr double kXcg = 0.07;       // m from the nose: centroid and moment reference
constexpr double kAltitude = 1000;  // m
constexpr double kV = 1000;         // m/s
constexpr double kTip = 0.02;       // the mesh's nose starts at x = kTip kLn (the .geo's `tip`)

std::string env(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  if (v != nullptr) return v;
  if (fallback != nullptr) return fallback;
  throw std::runtime_error(std::string("environment variable ") + name + " unset");
}

struct Settings {
  double n = 1.0;          // mesh: scales the cell counts of cone_cylinder_revolved.geo
  int steps = 40;          // physical steps per period
  int inner = 30;          // dual-time sub-iterations per step
  int steady = 600;        // steady iterations at most
  double amplitude = 1.0;  // deg: oscillation amplitude and steady angle of attack
  double omega = 3000;     // rad/s
  bool plunge = false;     // also the plunge oscillation (ff_cfd alone): Cm_alphadot by itself
};

Settings settings() {
  Settings s;
  s.n = std::stod(env("FF_PITCH_N", "1"));
  s.steps = std::stoi(env("FF_PITCH_STEPS", "40"));
  s.inner = std::stoi(env("FF_PITCH_INNER", "30"));
  s.steady = std::stoi(env("FF_PITCH_STEADY", "600"));
  s.plunge = env("FF_PITCH_PLUNGE", "0") == "1";
  return s;
}

std::string make_mesh(double n) {
  const std::string geo =
      env("FF_SOURCE_DIR", nullptr) + "/tests/flow/geo/cone_cylinder_revolved.geo";
  std::ostringstream name;
  name << "cone_cylinder_revolved_" << n << ".msh";
  const std::string out = (std::filesystem::current_path() / name.str()).string();
  std::ostringstream cmd;
  cmd << '"' << env("FF_GMSH", nullptr) << "\" -3 \"" << geo << "\" -format msh41 -setnumber n "
      << n << " -setnumber tip " << kTip << " -o \"" << out << "\" > \"" << out << ".log\" 2>&1";
  if (std::system(cmd.str().c_str()) != 0) throw std::runtime_error("gmsh failed: " + cmd.str());
  return out;
}

const ImportedFmu& flow() {
  static const ImportedFmu fmu(ff::testing::fmu_path("Flow"));
  return fmu;
}

void set3(FmuInstance& inst, const std::string& base, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) inst.set_real(base + "[" + std::to_string(i + 1) + "]", v[i]);
}

double qbar_S() {  // N
  const double rho = ff::atmosphere::Isa1976().at(kAltitude).density;
  return 0.5 * rho * kV * kV * 0.25 * kPi * kD * kD;
}

struct Steady {
  double CN_alpha = 0, Cm_alpha = 0;  // per rad, body axes, about x_m
  double CN_cone = 0, CN_afterbody = 0;
  double CX_cone = 0;               // pressure force on the cone along the axis (aft), / (q S)
  double Cmq_strip_of_loading = 0;  // -sum dCN/dalpha (x - x_m)^2 / d^2 of this loading
  double orders = 0;
  int iterations = 0;
};

// The pseudo-time settings of the ff_cfd-alone references (steady start as the FMU's).
ff::cfd::SolverOptions steady_options(const Settings& set) {
  ff::cfd::SolverOptions so;
  so.cfl = 20.0;
  so.cfl_start = 5.0;
  so.max_iterations = set.steady;
  so.residual_drop = 6.0;
  return so;
}

// ff_cfd alone at +alpha, in mesh axes (x aft, z up: body = diag(-1, 1, -1)), with the settings
// the Flow FMU gives its solver; the half mesh carries half the loads.
Steady steady_cfd(const std::string& msh, const Settings& set) {
  namespace cfd = ff::cfd;
  const cfd::Mesh mesh = cfd::Mesh::read(msh);
  const auto air = ff::atmosphere::Isa1976().at(kAltitude);
  const cfd::Gas gas;
  cfd::ThreadPool pool(2);
  const cfd::SpatialOptions sp =
      ff::flow::test::cfd_flow_spatial_options(2, kD);  // the FMU's d_ref
  const cfd::SolverOptions so = steady_options(set);
  const double alpha = set.amplitude * kPi / 180;
  cfd::Vec5 w;
  w << air.density, kV * std::cos(alpha), 0.0, kV * std::sin(alpha), air.pressure;
  cfd::BoundaryConditions bc(mesh, gas, w);
  cfd::Solver solver(mesh, gas, bc, sp, so, pool);
  solver.initialise(w);
  const cfd::SteadyResult r = solver.run_steady();
  Steady out;
  out.orders = r.orders_dropped;
  out.iterations = r.iterations;
  const double q_s = qbar_S(), half = 2.0;
  const auto& pb = solver.spatial().boundary_pressure();
  double cn = 0, cm = 0, cone = 0, q2 = 0, cx = 0;
  for (const auto& p : mesh.patches) {
    if (p.type != cfd::BcType::SlipWall) continue;
    for (int i = p.first_face; i < p.first_face + p.num_faces; ++i) {
      const Eigen::Vector3d f =
          (pb[static_cast<std::size_t>(i - mesh.num_interior_faces())] - air.pressure) *
          mesh.face_area[i] * mesh.face_normal[i] * (half / q_s);
      const Eigen::Vector3d x = mesh.face_centroid[i];
      // Normal force up (+z mesh = -z body); nose-up moment about y (body y = mesh y).
      cn += f.z();
      cm += (x - Eigen::Vector3d(kXcg, 0, 0)).cross(f).y() / kD;
      q2 += f.z() * std::pow((x.x() - kXcg) / kD, 2);
      if (x.x() < kLn) {
        cone += f.z();
        cx += f.x();
      }
    }
  }
  out.CN_alpha = cn / alpha;
  out.Cm_alpha = cm / alpha;
  out.CN_cone = cone / alpha;
  out.CN_afterbody = (cn - cone) / alpha;
  out.CX_cone = cx;
  out.Cmq_strip_of_loading = -q2 / alpha;
  return out;
}

struct Fit {
  double c0, c_alpha, c_q;
};

// Least squares of y = c0 + c_alpha theta + c_q theta'.
Fit fit(const std::vector<Eigen::Vector3d>& rows, const std::vector<double>& y) {
  Eigen::MatrixXd A(static_cast<Eigen::Index>(rows.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    A.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
    b[static_cast<Eigen::Index>(i)] = y[i];
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  return {c[0], c[1], c[2]};
}

// The forced motion at time t: attitude, body velocity (inertial velocity V e_x), body rate;
// returns (1, theta, theta').
Eigen::Vector3d pitch_state(FmuInstance& inst, double t, double amp, double w) {
  const double th = amp * std::sin(w * t), thd = amp * w * std::cos(w * t);
  inst.set_real("quat[1]", std::cos(0.5 * th));
  inst.set_real("quat[3]", std::sin(0.5 * th));
  set3(inst, "v_B", {kV * std::cos(th), 0.0, kV * std::sin(th)});
  set3(inst, "omega_B", {0.0, thd, 0.0});
  return {1.0, th, thd};
}

struct Dynamic {
  Fit cm, cn;  // coefficients: per rad and per (theta' d / V)
  double CN0 = 0;
  int cells = 0;
};

Dynamic oscillate(const std::string& msh, const Settings& set) {
  const double amp = set.amplitude * kPi / 180, w = set.omega;
  const double h = 2 * kPi / w / set.steps;
  FmuInstance inst(flow(), "cfd");
  inst.set_integer(inst.vr("model"), 3);
  inst.set_string(inst.vr("mesh_file"), msh);
  inst.set_real("x_cg", kXcg);
  inst.set_integer(inst.vr("cfd_order"), 2);
  inst.set_real("cfd_cfl", 20.0);
  inst.set_integer(inst.vr("cfd_steady_iterations"), set.steady);
  inst.set_real("cfd_steady_drop", 6.0);
  inst.set_integer(inst.vr("cfd_inner_iterations"), set.inner);
  inst.set_real("cfd_inner_drop", 3.0);
  set3(inst, "r_I", {0.0, 0.0, -kAltitude});
  pitch_state(inst, 0.0, amp, w);
  inst.setup_experiment(0.0);
  inst.enter_initialization_mode();
  inst.exit_initialization_mode();
  Dynamic out;
  out.cells = inst.get_integer(inst.vr("cfd_cells"));
  out.CN0 = -2 * inst.get_real("F_B[3]") / qbar_S();  // steady, alpha = 0
  // A quarter period of start-up (the flow adjusts to the sudden rate within a few body
  // lengths, L / V = 0.05 periods), then one period fitted.
  const int start = set.steps / 4;
  std::vector<Eigen::Vector3d> rows;
  std::vector<double> m, n;
  const double q_s = qbar_S();
  for (int k = 0; k < start + set.steps; ++k) {
    pitch_state(inst, k * h, amp, w);
    EXPECT_EQ(inst.do_step(k * h, h), fmi2OK);
    if (k < start) continue;
    const double t = (k + 1) * h;  // the loads are those at the end of the step
    rows.emplace_back(1.0, amp * std::sin(w * t), amp * w * std::cos(w * t) * kD / kV);
    m.push_back(2 * inst.get_real("M_B[2]") / (q_s * kD));
    n.push_back(-2 * inst.get_real("F_B[3]") / q_s);
  }
  out.cm = fit(rows, m);
  out.cn = fit(rows, n);
  return out;
}

// Plunge: ff_cfd alone on the mesh translated rigidly in z (mesh axes, inertial frame, the air at
// V e_x), h(t) = (V A / W) cos(W t), so alpha = -h' / V = A sin(W t) and q = 0: the
// out-of-phase part is Cm_alphadot alone, Cmq follows from the pitch oscillation.
Fit plunge_cfd(const std::string& msh, const Settings& set) {
  namespace cfd = ff::cfd;
  cfd::Mesh mesh = cfd::Mesh::read(msh);
  const std::vector<cfd::Vec3> nodes0 = mesh.nodes;
  const auto air = ff::atmosphere::Isa1976().at(kAltitude);
  const cfd::Gas gas;
  cfd::ThreadPool pool(2);
  const cfd::SpatialOptions sp =
      ff::flow::test::cfd_flow_spatial_options(2, kD);  // the FMU's d_ref
  cfd::SolverOptions so = steady_options(set);
  so.inner_iterations = set.inner;
  so.inner_drop = 3.0;
  cfd::Vec5 w;
  w << air.density, kV, 0.0, 0.0, air.pressure;
  cfd::BoundaryConditions bc(mesh, gas, w);
  const double amp = set.amplitude * kPi / 180, om = set.omega;
  const double dt = 2 * kPi / om / set.steps;
  auto z = [&](double t) { return kV * amp / om * std::cos(om * t); };
  auto zdot = [&](double t) { return -kV * amp * std::sin(om * t); };
  // Start from the steady flow at alpha = 0 with the mesh at h(0).
  {
    std::vector<cfd::Vec3> x = nodes0;
    for (auto& p : x) p.z() += z(0.0);
    cfd::update_mesh_geometry(mesh, x);
  }
  cfd::Solver solver(mesh, gas, bc, sp, so, pool);
  solver.spatial().update_geometry();
  solver.initialise(w);
  solver.run_steady();
  const int start = set.steps / 4;
  std::vector<Eigen::Vector3d> rows;
  std::vector<double> m;
  const double q_s = qbar_S();
  for (int k = 0; k < start + set.steps; ++k) {
    const double t = (k + 1) * dt;
    std::vector<cfd::Vec3> x = nodes0, v(nodes0.size(), cfd::Vec3(0, 0, zdot(t)));
    for (auto& p : x) p.z() += z(t);
    solver.set_node_positions(std::move(x), std::move(v));
    solver.advance(dt);
    if (k < start) continue;
    cfd::ReferenceValues ref;
    ref.moment_center = Eigen::Vector3d(kXcg, 0, z(t));
    const cfd::ForceCoefficients f = cfd::integrate_forces(
        mesh, solver.spatial().boundary_pressure(), air.pressure, 1, 0, 0, ref);
    rows.emplace_back(1.0, amp * std::sin(om * t), amp * om * std::cos(om * t) * kD / kV);
    m.push_back(2 * f.moment.y() / (q_s * kD));
  }
  return fit(rows, m);
}

// The strip model of the same body (no fins), quasi-steady, at the states of the oscillation.
Fit strip_model(const Settings& set) {
  const auto body = ff::flow::test::write_file("cone_cylinder.csv",
                                               "x,r\n0,0\n0.031923,0.0053205\n0.10641,0.0053205\n");
  FmuInstance strip(flow(), "strip");
  strip.set_integer(strip.vr("model"), 2);
  strip.set_string(strip.vr("body_file"), body.string());
  strip.set_string(strip.vr("fins_file"), "");
  strip.set_real("x_cg", kXcg);
  strip.set_real("x_ref", kXcg);
  set3(strip, "r_I", {0.0, 0.0, -kAltitude});
  const double amp = set.amplitude * kPi / 180, w = set.omega;
  pitch_state(strip, 0.0, amp, w);
  strip.setup_experiment(0.0);
  strip.enter_initialization_mode();
  strip.exit_initialization_mode();
  std::vector<Eigen::Vector3d> rows;
  std::vector<double> m;
  for (int k = 0; k < set.steps; ++k) {
    Eigen::Vector3d r = pitch_state(strip, k * 2 * kPi / w / set.steps, amp, w);
    r[2] *= kD / kV;
    rows.push_back(r);
    m.push_back(strip.get_real("M_B[2]") / (qbar_S() * kD));
  }
  return fit(rows, m);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(FlowCfdPitch, DampingAgreesWithSteadyStiffnessAndTheStripModel) {
  const Settings set = settings();
  const auto t0 = std::chrono::steady_clock::now();
  const std::string msh = make_mesh(set.n);

  // 1. Steady flow.
  const Steady st = steady_cfd(msh, set);
  const double t_steady = seconds_since(t0);
  const auto air = ff::atmosphere::Isa1976().at(kAltitude);
  const double mach = kV / air.speed_of_sound, gamma = 1.4;
  const auto tm = ff::cfd::test::taylor_maccoll(mach, std::atan(0.5 * kD / kLn), gamma);
  // Taylor-Maccoll: the cone's pressure acts on its projected area, the base area less the cut
  // tip's (a fraction kTip^2).
  const double cx_tm =
      (tm.surface_pressure - 1.0) / (0.5 * gamma * mach * mach) * (1 - kTip * kTip);
  std::printf("steady, alpha %.1f deg: %d iterations, residual %.2f orders down\n", set.amplitude,
              st.iterations, st.orders);
  std::printf("  CN_alpha %.4f = cone %.4f + afterbody %.4f, Cm_alpha %.4f (per rad)\n",
              st.CN_alpha, st.CN_cone, st.CN_afterbody, st.Cm_alpha);
  std::printf("  cone CX %.5f, Taylor-Maccoll %.5f (p_c/p_inf %.5f)\n", st.CX_cone, cx_tm,
              tm.surface_pressure);
  EXPECT_GE(st.orders, 3.0);                     // observed 6.0 in 249 iterations (n = 1)
  EXPECT_NEAR(st.CX_cone, cx_tm, 0.02 * cx_tm);  // observed -1.1 % (n = 1)
  // Slender-body and linear theory: a cone's CN_alpha = 2 (per base area). The Euler value at
  // a 9.5 deg cone and Mach 3 (M tan(delta) = 0.5) is a little lower; observed 1.81 (n = 1):
  // -9 %, within 12 %.
  EXPECT_NEAR(st.CN_cone, 2.0, 0.24);
  // Afterbody carry-over lift: positive and smaller than the nose's (observed 1.24, n = 1).
  EXPECT_GT(st.CN_afterbody, 0.0);
  EXPECT_LT(st.CN_afterbody, st.CN_cone);

  // 2. Forced oscillation through the FMU.
  const Dynamic dy = oscillate(msh, set);
  const double t_dynamic = seconds_since(t0) - t_steady;
  const Fit sm = strip_model(set);
  const double R_cfd = dy.cm.c_q / dy.cm.c_alpha, R_strip = sm.c_q / sm.c_alpha;
  // Slender-body theory (f = -(d/dt + V d/dx)(rho S w) on every section, pointed nose, base area
  // S_b = S, volume vol): CN_alpha = 2, Cm_alpha = 2 (x_m - l + vol / S) / d and, for pitching
  // about x_m, Cmq + Cm_alphadot = -2 ((l - x_m) / d)^2. The strip model keeps only the local
  // incidence of each section, -2 / (S d^2) int S' (x - x_m)^2 dx; the rest, the apparent mass
  // of the volume, +4 / (S d^2) int S (x_m - x) dx, is what it leaves out.
  const double vol_S = kLn / 3 + (kL - kLn);                                         // m
  const double xc = (kLn / 3 * 0.75 * kLn + (kL - kLn) * 0.5 * (kL + kLn)) / vol_S;  // centroid
  const double sbt_cma = 2 * (kXcg - kL + vol_S) / kD;
  const double sbt_damp = -2 * std::pow((kL - kXcg) / kD, 2);
  const double sbt_volume = 4 * vol_S * (kXcg - xc) / (kD * kD);
  const double R_sbt = sbt_damp / sbt_cma;
  std::printf("FMU (%d cells, %d steps a period, %d sub-iterations): CN(alpha = 0) %.2e\n",
              dy.cells, set.steps, set.inner, dy.CN0);
  std::printf(
      "  oscillation: CN_alpha %.4f, CNq + CN_alphadot %.3f, Cm_alpha %.4f, "
      "Cmq + Cm_alphadot %.3f, ratio %.3f\n",
      dy.cn.c_alpha, dy.cn.c_q, dy.cm.c_alpha, dy.cm.c_q, R_cfd);
  std::printf("  strip model: Cm_alpha %.4f, Cmq %.3f, ratio %.3f\n", sm.c_alpha, sm.c_q, R_strip);
  std::printf(
      "  slender-body theory: Cm_alpha %.4f, Cmq + Cm_alphadot %.3f (volume term %+.3f), "
      "ratio %.3f\n",
      sbt_cma, sbt_damp, sbt_volume, R_sbt);
  std::printf("  strip damping of the CFD's steady loading: %.3f, ratio %.3f\n",
              st.Cmq_strip_of_loading, st.Cmq_strip_of_loading / st.Cm_alpha);
  std::printf("  time: steady %.1f s, oscillation %.1f s\n", t_steady, t_dynamic);

  // Mirror-symmetric mesh: no normal force at alpha = 0 (round-off and the 6-order residual).
  EXPECT_LT(std::abs(dy.CN0), 1e-4 * st.CN_alpha);
  // (a) Quasi-steady stiffness: observed +1.5 % (Cm) and +2.7 % (CN) at n = 1.
  EXPECT_NEAR(dy.cm.c_alpha, st.Cm_alpha, 0.05 * st.Cm_alpha);
  EXPECT_NEAR(dy.cn.c_alpha, st.CN_alpha, 0.10 * st.CN_alpha);
  // (b) Damping, and its size against the strip model: the ratio damping / stiffness depends on
  // the body and the pivot, not on the level of the loads. The Euler solution holds what the
  // strip model leaves out (apparent mass; the supersonic delay of the afterbody's carry-over
  // lift behind the nose; the afterbody lift itself), so the tolerance is the size slender-body
  // theory gives these terms for this body: |R_cfd - R_strip| <= |R_sbt - R_strip|.
  // Observed R_cfd = -5.25 (n = 1) against R_strip = -4.73 and R_sbt = -2.56:
  // the Euler damping is larger than the strip model's, not smaller as slender-body theory would
  // have it (the plunge below and fmu_flow/README.md: the afterbody's carry-over lift).
  EXPECT_LT(dy.cm.c_q, 0.0);
  EXPECT_LT(sm.c_q, 0.0);
  EXPECT_LE(std::abs(R_cfd - R_strip), std::abs(R_sbt - R_strip));

  if (!set.plunge) return;
  const auto t1 = std::chrono::steady_clock::now();
  const Fit pl = plunge_cfd(msh, set);
  std::printf(
      "plunge (ff_cfd): Cm_alpha %.4f, Cm_alphadot %.3f -> Cmq %.3f; slender-body Cmq %.3f, "
      "Cm_alphadot %+.3f  [%.1f s]\n",
      pl.c_alpha, pl.c_q, dy.cm.c_q - pl.c_q, sbt_damp - 0.5 * sbt_volume, 0.5 * sbt_volume,
      seconds_since(t1));
  // Quasi-steady stiffness again (observed -1.8 % at n = 1, +0.6 % at n = 2), and the pitch rate
  // carries most of the damping: slender-body theory gives |Cm_alphadot| = 0.42 |Cmq + Cm_alphadot|
  // for this body (+9.8: the apparent mass); the Euler solution -6.0 (n = 1) and -3.9 (n = 2), 0.1
  // of the total and of the other sign: the afterbody's carry-over lift follows the nose's
  // incidence with the delay of the distance over V (fmu_flow/README.md, model = cfd).
  EXPECT_NEAR(pl.c_alpha, st.Cm_alpha, 0.05 * st.Cm_alpha);
  EXPECT_LT(std::abs(pl.c_q), 0.5 * std::abs(dy.cm.c_q));
}

}  // namespace
