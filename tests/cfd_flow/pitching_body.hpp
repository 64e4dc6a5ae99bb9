#pragma once
// The moving-mesh case of the cfd_flow tests: the Flow FMU's cone-cylinder body as a half mesh
// of hexahedra (tests/flow/geo/cone_cylinder_revolved.geo at n = 0.75, 5,184 cells; supersonic
// outflow at the base plane, so no base wake keeps the residual up) at Mach 2.9, pitching
// 2 deg +- 1 deg at 2.5 kHz about its centroid (x = 60 mm) and bending in one mode (0.05 mm at
// 4 kHz), second order, from the free stream.
#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <flexflight/cfd_flow/cfd_flow.hpp>

namespace ff::flow::test {

constexpr double kCentroid = 0.06;  // m aft of the nose
constexpr double kDt = 1e-5;        // s: the air passes 1 % of the body (0.106 m) a step

inline std::string env(const char* name) {
  const char* v = std::getenv(name);
  if (v == nullptr)
    throw std::runtime_error(std::string("environment variable ") + name + " unset");
  return v;
}

/// gmsh -3 of the half cone-cylinder into ./<name>.msh; returns the path.
inline std::string make_half_cone_cylinder(const std::string& name) {
  const std::string path = (std::filesystem::current_path() / (name + ".msh")).string();
  std::ostringstream cmd;
  cmd << '"' << env("FF_GMSH") << "\" -3 \"" << env("FF_SOURCE_DIR")
      << "/tests/flow/geo/cone_cylinder_revolved.geo\" -format msh41 -setnumber n 0.75 -o \""
      << path << "\" > \"" << path << ".log\" 2>&1";
  if (std::system(cmd.str().c_str()) != 0)
    throw std::runtime_error("gmsh failed, see " + path + ".log");
  return path;
}

/// One mode in the pitch plane, zero at the nose tip and at the base (where the wall meets the
/// fixed inflow and outflow planes) and 1 in the middle (stations along the body's 0.106 m).
inline modal::ModalData bending_mode() {
  std::istringstream in(
      "flexflight-modal 1\ntitle test bending\nnodes 3\nmodes 1\nnode 1 0\nnode 2 0.0532\n"
      "node 3 0.10641\nmode 1 frequency 2000 kind bending_z\n1 0 0 0 0 0 0\n2 0 0 1 0 0 0\n"
      "3 0 0 0 0 0 0\n");
  return modal::read_modal_data(in, "test bending");
}

/// Second order, CFL 20, from the free stream (no steady solution); at most 200 sub-iterations
/// a step, until the residual fell inner_drop orders.
inline CfdSettings pitching_settings(int threads, double inner_drop) {
  CfdSettings s;
  s.order = 2;
  s.cfl = 20.0;
  s.inner_iterations = 200;
  s.inner_drop = inner_drop;
  s.steady_iterations = 0;
  s.threads = threads;
  return s;
}

/// The pose at time t: pitch theta = 2 deg + 1 deg sin(w t) about body y, the mode
/// q = 5e-5 sin(w_q t) (0.05 mm in the middle).
inline CfdInputs pitching_inputs(double t) {
  constexpr double deg = std::numbers::pi / 180.0;
  const double w = 2.0 * std::numbers::pi * 2500.0, wq = 2.0 * std::numbers::pi * 4000.0;
  const double theta = 2.0 * deg + 1.0 * deg * std::sin(w * t);
  CfdInputs in;
  in.v_air_I = Eigen::Vector3d(-1000.0, 0.0, 0.0);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()));
  in.quat = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  in.omega_B = Eigen::Vector3d(0.0, 1.0 * deg * w * std::cos(w * t), 0.0);
  in.q = Eigen::VectorXd::Constant(1, 5e-5 * std::sin(wq * t));
  in.qdot = Eigen::VectorXd::Constant(1, 5e-5 * wq * std::cos(wq * t));
  in.density = 1.2;
  in.pressure = 1e5;
  return in;
}

/// Loads of a solve: F_B, M_B, Q (7 numbers).
using Record = std::vector<double>;
inline Record record(const CfdLoads& l) {
  return {l.F_B.x(), l.F_B.y(), l.F_B.z(), l.M_B.x(), l.M_B.y(), l.M_B.z(), l.Q[0]};
}

/// Largest relative difference of force, moment and Q between two records.
inline double load_difference(const Record& a, const Record& ref) {
  auto norm3 = [](const Record& r, int i) { return std::hypot(r[i], r[i + 1], r[i + 2]); };
  double d = 0.0;
  for (int part : {0, 3}) {
    const double dn =
        std::hypot(a[part] - ref[part], a[part + 1] - ref[part + 1], a[part + 2] - ref[part + 2]);
    d = std::max(d, dn / norm3(ref, part));
  }
  return std::max(d, std::abs(a[6] - ref[6]) / std::abs(ref[6]));
}

}  // namespace ff::flow::test
