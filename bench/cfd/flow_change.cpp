// cfd_flow_change: where a steady run does not settle. Runs a case file to iteration n2 and
// reports
//  - the wall force and moment of the nose, the body and the base (the projectile of
//    projectile.geo: nose cone 0 <= x < 3, cylinder to x = 10, base at x = 10) over the
//    iterations n1..n2: mean, standard deviation, min, max of CX, CY, CN, Cm (CMy);
//  - the change of the solution between n1, (n1 + n2) / 2 and n2 binned in x and in the distance
//    r from the axis: RMS and largest |dp| / p_inf and the correlation of the two half-window
//    changes (near +1: a drift, near -1: an oscillation);
//  - where the residual is at n2 (share of the sum of squared energy residuals / volume);
//  - the cells that change most.
// Usage: cfd_flow_change <case.cfg> <n1> <n2> [key=value ...]
// Optional: writes <output>_change.csv (cell centroid, dp1, dp2, residual) for plotting.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <flexflight/cfd/case_runner.hpp>

namespace {
using namespace ff::cfd;

constexpr std::array<double, 10> kXEdges{-4, 0, 3, 6, 9, 10, 11, 12, 14, 18.01};
constexpr std::array<double, 6> kREdges{0, 0.6, 1, 2, 4, 8};

int bin(double v, const double* edges, int n) {
  for (int k = 0; k + 1 < n; ++k)
    if (v < edges[k + 1]) return k;
  return n - 2;
}

struct Series {
  std::vector<double> v;
  void add(double x) { v.push_back(x); }
  [[nodiscard]] double mean() const {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0 : s / static_cast<double>(v.size());
  }
  [[nodiscard]] double std() const {
    const double m = mean();
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return v.empty() ? 0 : std::sqrt(s / static_cast<double>(v.size()));
  }
};
}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: cfd_flow_change <case.cfg> <n1> <n2> [key=value ...]\n";
    return 1;
  }
  try {
    Config config = Config::from_file(argv[1]);
    const int n1 = std::stoi(argv[2]), n2 = std::stoi(argv[3]);
    const int nm = (n1 + n2) / 2;
    // hold_xmin / hold_xmax (not case keys): cells with centroid x in [hold_xmin, hold_xmax]
    // reconstruct first order throughout (to see whether a region's noise is its own).
    // seed (not a case key): relative density perturbation, a smooth pattern, added to the free
    // stream initial state (with bc.wall = farfield the exact solution is the free stream).
    double hold_min = 1e30, hold_max = -1e30, seed = 0.0;
    for (int k = 4; k < argc; ++k) {
      const std::string kv = argv[k];
      const auto eq = kv.find('=');
      if (eq == std::string::npos) throw std::runtime_error("need key=value: " + kv);
      const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
      if (key == "hold_xmin")
        hold_min = std::stod(value);
      else if (key == "hold_xmax")
        hold_max = std::stod(value);
      else if (key == "seed")
        seed = std::stod(value);
      else
        config.set(key, value);
    }
    config.set("max_iterations", std::to_string(n2));
    CaseSetup s = read_case_setup(config);
    s.solver.residual_drop = 99.0;  // run to n2
    const Mesh mesh = Mesh::read(s.mesh.string(), mesh_options(s));
    ThreadPool pool(s.threads);
    const double deg = std::numbers::pi / 180.0;
    const Vec5 inf = freestream_primitive(s.gas, s.mach, s.alpha_deg * deg, s.beta_deg * deg,
                                          s.pressure, s.temperature);
    const double q_inf = 0.5 * inf[0] * inf.segment<3>(1).squaredNorm();
    BoundaryConditions bc(mesh, s.gas, inf);
    Solver solver(mesh, s.gas, bc, s.spatial, s.solver, pool);
    solver.initialise([&](const Vec3& x) {
      Vec5 w = inf;
      w[0] *= 1.0 + seed * std::sin(3.1 * x.x() + 1.3) * std::sin(2.3 * x.y() + 0.7) *
                        std::sin(1.7 * x.z() + 0.2);
      return w;
    });
    for (int c = 0; c < mesh.num_cells(); ++c)
      if (mesh.centroid[c].x() >= hold_min && mesh.centroid[c].x() <= hold_max)
        solver.spatial().hold_first_order(c, std::numeric_limits<int>::max());
    const int ni = mesh.num_interior_faces();
    // Wall regions: nose tip (x < 1), rest of the nose, cylinder, last caliber of the
    // cylinder, base (normals +-x at x = 10).
    constexpr int kRegions = 5;
    const char* region_name[kRegions] = {"nose<1", "nose1-3", "cyl3-9", "cyl9-10", "base"};
    std::vector<int> region(static_cast<std::size_t>(mesh.num_boundary_faces()), -1);
    for (const Patch& p : mesh.patches) {
      if (p.type != BcType::SlipWall) continue;
      for (int f = p.first_face; f < p.first_face + p.num_faces; ++f) {
        const Vec3& c = mesh.face_centroid[f];
        region[f - ni] = std::abs(mesh.face_normal[f].x()) > 0.9 && c.x() > 9.99
                             ? 4
                             : (c.x() < 1.0 ? 0 : (c.x() < 3.0 ? 1 : (c.x() < 9.0 ? 2 : 3)));
      }
    }
    std::array<std::array<Series, 4>, kRegions> forces;  // region x (CX, CY, CN, Cm)
    StateField w1, wm;
    int held = 0;
    auto monitor = [&](const IterationRecord& r) {
      if (r.iteration == n1) w1 = solver.primitive();
      if (r.iteration == nm) wm = solver.primitive();
      held = r.first_order_cells;
      if (r.iteration % 100 == 0)
        std::fprintf(stderr, "iteration %d  orders %.2f  first-order cells %d\n", r.iteration,
                     -std::log10(r.relative), r.first_order_cells);
      if (r.iteration < n1) return;
      std::array<Vec3, kRegions> f{}, m{};
      for (auto& v : f) v.setZero();
      for (auto& v : m) v.setZero();
      const auto& pb = solver.spatial().boundary_pressure();
      for (int b = 0; b < mesh.num_boundary_faces(); ++b) {
        if (region[b] < 0) continue;
        const int face = ni + b;
        const Vec3 df = (pb[b] - inf[4]) * mesh.face_area[face] * mesh.face_normal[face];
        f[region[b]] += df;
        m[region[b]] += (mesh.face_centroid[face] - s.reference.moment_center).cross(df);
      }
      const double qs = q_inf * s.reference.area;
      for (int g = 0; g < kRegions; ++g) {
        forces[g][0].add(f[g].x() / qs);
        forces[g][1].add(f[g].y() / qs);
        forces[g][2].add(f[g].z() / qs);
        forces[g][3].add(m[g].y() / (qs * s.reference.length));
      }
    };
    const SteadyResult res = solver.run_steady(monitor);
    const StateField w2 = solver.primitive();
    std::printf("%d iterations, %.2f orders, %d cells held first order at the end\n",
                res.iterations, res.orders_dropped, held);
    std::printf(
        "\nwall loads over iterations %d..%d (coefficients, moment about the case's "
        "moment_center)\n%-9s %-3s %11s %10s %11s %11s\n",
        n1, n2, "region", "", "mean", "std", "min", "max");
    const char* comp[4] = {"CX", "CY", "CN", "Cm"};
    for (int g = 0; g < kRegions; ++g)
      for (int k = 0; k < 4; ++k) {
        const auto& v = forces[g][k].v;
        std::printf("%-9s %-3s %11.5f %10.5f %11.5f %11.5f\n", region_name[g], comp[k],
                    forces[g][k].mean(), forces[g][k].std(), *std::min_element(v.begin(), v.end()),
                    *std::max_element(v.begin(), v.end()));
      }
    // Residual at n2.
    StateField r;
    solver.spatial().evaluate(solver.state(), r);
    const int nx = static_cast<int>(kXEdges.size()) - 1, nr = static_cast<int>(kREdges.size()) - 1;
    std::vector<double> sum2(nx * nr, 0), dmax(nx * nr, 0), res2(nx * nr, 0), c12(nx * nr, 0),
        s1(nx * nr, 0), s2(nx * nr, 0);
    std::vector<int> count(nx * nr, 0);
    double res_total = 0, change_total = 0;
    const int nc = mesh.num_cells();
    std::vector<double> dp(static_cast<std::size_t>(nc));
    std::ofstream csv(s.output + "_change.csv");
    csv << "x,y,z,dp1,dp2,res_energy,p,mach\n";
    for (int c = 0; c < nc; ++c) {
      const Vec3& x = mesh.centroid[c];
      const double rad = std::hypot(x.y(), x.z());
      const int k = bin(x.x(), kXEdges.data(), nx + 1) * nr + bin(rad, kREdges.data(), nr + 1);
      const double d1 = (wm[c][4] - w1[c][4]) / inf[4], d2 = (w2[c][4] - wm[c][4]) / inf[4];
      const double d = (w2[c][4] - w1[c][4]) / inf[4];
      dp[c] = std::abs(d);
      const double re = r[c][4] / mesh.volume[c];
      sum2[k] += d * d;
      dmax[k] = std::max(dmax[k], std::abs(d));
      res2[k] += re * re;
      c12[k] += d1 * d2;
      s1[k] += d1 * d1;
      s2[k] += d2 * d2;
      ++count[k];
      res_total += re * re;
      change_total += d * d;
      csv << x.x() << ',' << x.y() << ',' << x.z() << ',' << d1 << ',' << d2 << ',' << re << ','
          << w2[c][4] / inf[4] << ',' << w2[c].segment<3>(1).norm() / s.gas.sound_speed(w2[c])
          << '\n';
    }
    std::printf(
        "\nchange of p between iterations %d and %d, binned in x and r = hypot(y, z)\n"
        "(cells, share of sum dp^2, RMS and max |dp|/p_inf, corr(first half, second "
        "half), share of the energy residual^2 at %d)\n",
        n1, n2, n2);
    std::printf("%-13s %-9s %7s %7s %9s %9s %6s %7s\n", "x", "r", "cells", "dp2 %", "rms", "max",
                "corr", "res2 %");
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < nr; ++j) {
        const int k = i * nr + j;
        if (count[k] == 0) continue;
        std::printf("[%5.1f,%5.1f) [%3.1f,%3.1f) %7d %7.2f %9.2e %9.2e %6.2f %7.2f\n", kXEdges[i],
                    kXEdges[i + 1], kREdges[j], kREdges[j + 1], count[k],
                    100 * sum2[k] / change_total, std::sqrt(sum2[k] / count[k]), dmax[k],
                    c12[k] / std::sqrt(std::max(s1[k] * s2[k], 1e-300)), 100 * res2[k] / res_total);
      }
    std::vector<int> order(static_cast<std::size_t>(nc));
    for (int c = 0; c < nc; ++c) order[c] = c;
    std::partial_sort(order.begin(), order.begin() + 15, order.end(),
                      [&](int a, int b) { return dp[a] > dp[b]; });
    std::printf("\ncells that changed most (|dp|/p_inf, centroid, p/p_inf, Mach at %d)\n", n2);
    for (int k = 0; k < 15; ++k) {
      const int c = order[k];
      const Vec3& x = mesh.centroid[c];
      const double mach = w2[c].segment<3>(1).norm() / s.gas.sound_speed(w2[c]);
      std::printf("%9.2e  (%7.3f %7.3f %7.3f)  p %8.4f  M %6.3f  element %lld\n", dp[c], x.x(),
                  x.y(), x.z(), w2[c][4] / inf[4], mach,
                  static_cast<long long>(mesh.element_tag[c]));
    }
  } catch (const std::exception& e) {
    std::cerr << "cfd_flow_change: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
