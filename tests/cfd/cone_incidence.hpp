#pragma once
// The 10 degree cone at Mach 3 and small incidence, on one of two families: the tetrahedral
// tests/cfd/geo/cone3d.geo (level n: cell size h0 / 1.26^n, the whole cone) or the structured
// conical grid tests/cfd/geo/cone3d_structured.geo (level n: every spacing h0 / 2^(n/2), the
// half y <= 0 with a symmetry plane; the loads below are doubled for it). Steady second-order
// solution and the wall-pressure measurements compared with Stone's first-order theory
// (conical_flow.hpp).
//
// Axes: mesh x along the cone axis (apex at the origin), free stream V (cos a, 0, sin a), so
// the windward ray is -z; phi = atan2(y, -z) (phi = 0 windward, as in conical_flow.hpp).
// Measured on the wall faces with centroid x in the band [band_lo, band_hi] (away from the apex,
// whose cells are coarser per distance from it, and from the outlet): the area-weighted least-
// squares fit Cp = a0 + a1 cos phi + b1 sin phi + a2 cos 2phi. a1 holds no alpha^2 term (that
// one is in a0 and a2), so a1 / alpha is Stone's Cp1 up to O(alpha^2); the same fit in bins of x
// shows whether the solution is conical (the bins agree). Loads over the whole wall: CN = Fz /
// (q pi R^2) (towards the leeward side, +z), CN / alpha and CN / sin alpha (they differ by
// alpha^2/6 = 2e-4 at 2 deg), and x_cp = -My / Fz, My about the apex with the whole wall force
// (axial part included, as in Stone's x_cp = 2 L / (3 cos^2 theta_c)).
#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <flexflight/cfd/solver.hpp>
#include "cfd_test_util.hpp"
#include "conical_flow.hpp"

namespace ff::cfd::test {

struct ConeIncidenceCase {
  double mach = 3.0, alpha_deg = 2.0, cone_deg = 10.0, gamma = 1.4;
  double band_lo = 0.35, band_hi = 0.9;  ///< x band of the fit (L = 1)
  double cfl = 20.0, cfl_start = 2.0;
  int max_iterations = 3000;
  double residual_drop = 8.0;
  int threads = 2;
  /// Nested family: level n split this many times (cell size / 2^split), see cone3d.geo.
  int split = 0;
  /// The structured family cone3d_structured.geo instead of cone3d.geo (split must be 0).
  bool structured = false;
  /// Venkatakrishnan's K (the solver's default unless set); <= 0 runs without the limiter.
  double venkat_k = SpatialOptions{}.venkat_k;
};

struct PressureFit {
  double x_lo = 0, x_hi = 0;
  int faces = 0;
  double a0 = 0, a1 = 0, b1 = 0, a2 = 0;  ///< Cp = a0 + a1 cos phi + b1 sin phi + a2 cos 2 phi
};

struct ConeIncidenceRun {
  int level = 0, split = 0, cells = 0, wall_faces = 0;
  bool half_mesh = false;  ///< the mesh is the half y <= 0 (a `symmetry` patch); loads doubled
  double alpha = 0;        ///< rad
  int iterations = 0;
  double orders = 0;
  bool converged = false;
  double seconds = 0;                       ///< wall time of the steady run
  std::vector<std::pair<int, double>> log;  ///< (iteration, relative residual) every 50
  PressureFit band;
  std::vector<PressureFit> bins;  ///< x bins of 0.1
  PressureFit half[2];            ///< the two halves of the band
  double cp1 = 0;                 ///< band a1 / alpha, per rad
  double p0_ratio = 0;            ///< band a0 as p / p_inf
  double CN = 0, CN_alpha = 0, CN_sin = 0, x_cp = 0;
  /// CN/alpha of a conical pressure field with the band's Cp1: Cp1 / (2 tan theta_c).
  double CN_alpha_band = 0;
};

namespace cone_incidence {

/// Level n of cone3d.geo split `split` times (gmsh meshes and refines inside the .geo, so
/// without -3, which would mesh again); split 0 is mesh_from_geo.
inline std::string mesh(int level, int split, double cone_deg, bool structured) {
  const std::string tag = "n" + std::to_string(level) + "s" + std::to_string(split);
  if (structured) {
    if (split != 0) throw std::invalid_argument("cone3d_structured.geo has no split levels");
    return mesh_from_geo("cone3d_structured", {{"n", level}, {"cone", cone_deg}}, tag, true);
  }
  if (split == 0) return mesh_from_geo("cone3d", {{"n", level}, {"cone", cone_deg}}, tag);
  const std::string src = env("FF_SOURCE_DIR") + "/tests/cfd/geo/cone3d.geo";
  const std::string out = (std::filesystem::current_path() / ("cone3d_" + tag + ".msh")).string();
  const std::string cmd = '"' + env("FF_GMSH") + "\" \"" + src + "\" -setnumber n " +
                          std::to_string(level) + " -setnumber split " + std::to_string(split) +
                          " -setnumber cone " + std::to_string(cone_deg) +
                          " -format msh41 -save -o \"" + out + "\" > \"" + out + ".log\" 2>&1";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("gmsh failed: " + cmd);
  return out;
}

inline PressureFit fit(const Mesh& mesh, const std::vector<double>& pb, double p_inf, double q,
                       double lo, double hi) {
  const Patch& wall = mesh.patches[static_cast<std::size_t>(mesh.patch_index("wall"))];
  const bool half_mesh = mesh.patch_index("symmetry") >= 0;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  PressureFit out;
  out.x_lo = lo;
  out.x_hi = hi;
  for (int f = wall.first_face; f < wall.first_face + wall.num_faces; ++f) {
    const Vec3& c = mesh.face_centroid[f];
    if (c[0] < lo || c[0] > hi) continue;
    const double cp = (pb[static_cast<std::size_t>(f - mesh.num_interior_faces())] - p_inf) / q;
    // On a half mesh each face stands for itself and its mirror image (phi -> -phi), so the
    // fit is over the whole circle there too (and its sin phi part is zero by construction).
    for (int copy = 0; copy < (half_mesh ? 2 : 1); ++copy) {
      const double sign = copy == 0 ? 1.0 : -1.0;
      const double phi = std::atan2(sign * c[1], -c[2]);
      const Eigen::Vector4d basis(1.0, std::cos(phi), std::sin(phi), std::cos(2.0 * phi));
      m += mesh.face_area[f] * basis * basis.transpose();
      b += mesh.face_area[f] * cp * basis;
    }
    ++out.faces;
  }
  const Eigen::Vector4d a = m.ldlt().solve(b);
  out.a0 = a[0];
  out.a1 = a[1];
  out.b1 = a[2];
  out.a2 = a[3];
  return out;
}

}  // namespace cone_incidence

/// Meshes level n of the family (cone3d.geo or cone3d_structured.geo), runs the steady solution
/// and measures.
inline ConeIncidenceRun run_cone_incidence(int level, const ConeIncidenceCase& k = {}) {
  constexpr double deg = std::numbers::pi / 180.0;
  const std::string msh = cone_incidence::mesh(level, k.split, k.cone_deg, k.structured);
  const Mesh mesh = Mesh::read(msh);
  Gas gas;
  gas.gamma = k.gamma;
  const double alpha = k.alpha_deg * deg;
  const Vec5 inf = freestream_primitive(gas, k.mach, alpha, 0.0, 101325.0, 288.15);
  BoundaryConditions bc(mesh, gas, inf);
  SpatialOptions sp;  // the defaults: second order, node Green-Gauss, Venkatakrishnan
  if (k.venkat_k > 0.0)
    sp.venkat_k = k.venkat_k;
  else
    sp.limiter = false;
  SolverOptions so;
  so.cfl = k.cfl;
  so.cfl_start = k.cfl_start;
  so.max_iterations = k.max_iterations;
  so.residual_drop = k.residual_drop;
  ThreadPool pool(k.threads);
  Solver solver(mesh, gas, bc, sp, so, pool);
  solver.initialise(inf);
  ConeIncidenceRun run;
  run.level = level;
  run.split = k.split;
  run.alpha = alpha;
  run.cells = mesh.num_cells();
  const auto t0 = std::chrono::steady_clock::now();
  const SteadyResult res = solver.run_steady([&](const IterationRecord& r) {
    if (r.iteration % 50 == 0) run.log.emplace_back(r.iteration, r.relative);
  });
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.iterations = res.iterations;
  run.orders = res.orders_dropped;
  run.converged = res.converged;
  StateField r;
  solver.spatial().evaluate(solver.state(), r);  // boundary pressures of the final state
  const std::vector<double>& pb = solver.spatial().boundary_pressure();
  const double p_inf = inf[4];
  const double q = 0.5 * k.gamma * p_inf * k.mach * k.mach;
  run.band = cone_incidence::fit(mesh, pb, p_inf, q, k.band_lo, k.band_hi);
  for (int i = 0; i < 10; ++i)
    run.bins.push_back(cone_incidence::fit(mesh, pb, p_inf, q, 0.1 * i, 0.1 * (i + 1)));
  const double mid = 0.5 * (k.band_lo + k.band_hi);
  run.half[0] = cone_incidence::fit(mesh, pb, p_inf, q, k.band_lo, mid);
  run.half[1] = cone_incidence::fit(mesh, pb, p_inf, q, mid, k.band_hi);
  run.cp1 = run.band.a1 / alpha;
  run.p0_ratio = 1.0 + run.band.a0 * q / p_inf;
  // Whole-wall loads; face normals point out of the fluid, into the body.
  const Patch& wall = mesh.patches[static_cast<std::size_t>(mesh.patch_index("wall"))];
  run.wall_faces = wall.num_faces;
  run.half_mesh = mesh.patch_index("symmetry") >= 0;
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  for (int f = wall.first_face; f < wall.first_face + wall.num_faces; ++f) {
    const double dp = pb[static_cast<std::size_t>(f - mesh.num_interior_faces())] - p_inf;
    const Vec3 df = dp * mesh.face_area[f] * mesh.face_normal[f];
    force += df;
    moment += mesh.face_centroid[f].cross(df);
  }
  if (run.half_mesh) {  // the mirror half y >= 0 adds the same Fz and My (and cancels Fy, Mx, Mz)
    force *= 2.0;
    moment *= 2.0;
  }
  const double radius = std::tan(k.cone_deg * deg);  // L = 1
  const double base = std::numbers::pi * radius * radius;
  run.CN = force[2] / (q * base);
  run.CN_alpha_band = run.cp1 / (2.0 * radius);
  run.CN_alpha = run.CN / alpha;
  run.CN_sin = run.CN / std::sin(alpha);
  run.x_cp = -moment[1] / force[2];
  return run;
}

/// Prints one run against the reference.
inline void print_cone_incidence(const ConeIncidenceRun& r, const StoneCone& ref) {
  auto pct = [](double v, double ref_value) { return 100.0 * (v / ref_value - 1.0); };
  std::printf(
      "level %d split %d: %d cells, %d wall faces; %d iterations, %.2f orders (%s), %.1f s\n",
      r.level, r.split, r.cells, r.wall_faces, r.iterations, r.orders,
      r.converged ? "converged" : "NOT converged", r.seconds);
  std::printf("  residual:");
  for (const auto& [it, rel] : r.log) std::printf(" %d:%.2e", it, rel);
  std::printf(
      "\n  band x in [%.2f, %.2f] (%d faces): Cp = %.6f + %.6f cos + %.2e sin + %.2e cos2\n",
      r.band.x_lo, r.band.x_hi, r.band.faces, r.band.a0, r.band.a1, r.band.b1, r.band.a2);
  std::printf("  Cp0 %.6f (Taylor-Maccoll %.6f, %+.3f %%), p0/p_inf %.6f (%.6f, %+.3f %%)\n",
              r.band.a0, ref.cp0, pct(r.band.a0, ref.cp0), r.p0_ratio, ref.p0,
              pct(r.p0_ratio, ref.p0));
  std::printf("  Cp1 = a1/alpha %.6f /rad (Stone %.6f, %+.3f %%)\n", r.cp1, ref.cp1,
              pct(r.cp1, ref.cp1));
  std::printf(
      "  CN %.6f; CN/alpha %.6f /rad (Stone %.6f, %+.3f %%), CN/sin(alpha) %.6f (%+.3f %%)\n", r.CN,
      r.CN_alpha, ref.CN_alpha, pct(r.CN_alpha, ref.CN_alpha), r.CN_sin,
      pct(r.CN_sin, ref.CN_alpha));
  std::printf("  CN/alpha from the band's Cp1 (conical field) %.6f (%+.3f %%)\n", r.CN_alpha_band,
              pct(r.CN_alpha_band, ref.CN_alpha));
  std::printf("  band halves: Cp0 %+.3f %% / %+.3f %%, Cp1 %+.3f %% / %+.3f %% off the reference\n",
              pct(r.half[0].a0, ref.cp0), pct(r.half[1].a0, ref.cp0),
              pct(r.half[0].a1 / r.alpha, ref.cp1), pct(r.half[1].a1 / r.alpha, ref.cp1));
  std::printf("  x_cp/L %.6f (Stone %.6f, %+.3f %%)\n", r.x_cp, ref.x_cp, pct(r.x_cp, ref.x_cp));
  std::printf("  conical check, fit per x bin (x_lo-x_hi faces: Cp0 err %%, Cp1 err %%):\n");
  for (const PressureFit& b : r.bins)
    std::printf("    %.2f-%.2f %5d: %+.3f %+.3f\n", b.x_lo, b.x_hi, b.faces, pct(b.a0, ref.cp0),
                pct(b.a1 / r.alpha, ref.cp1));
  std::fflush(stdout);
}

}  // namespace ff::cfd::test
