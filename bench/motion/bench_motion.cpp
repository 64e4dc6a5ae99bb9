// IDW mesh deformation on a ~100k-node slender-body mesh: tree (block interaction lists, dipole
// or quadrupole expansions) against the direct sum in the same process, wall and CPU time of one
// deformation each, and the tree's largest node difference. Usage: bench_motion [s] (gmsh size
// scale, default 0.37); FF_BENCH_TUNE="leaf_size block_size" overrides the two sizes.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <utility>

#include <flexflight/motion/elastic_deformer.hpp>

namespace {

using ff::motion::Vec3;

ff::motion::SurfaceMotion bending(const ff::cfd::Mesh& m, const std::vector<int>& wall) {
  ff::motion::SurfaceMotion s;
  for (int i : wall) {
    const Vec3& p = m.nodes[static_cast<std::size_t>(i)];
    const double u = (p.x() - 0.5) / 0.5, amp = 0.0045;
    const Vec3 rot(0.0, -amp * 4.0 * u, 0.0), arm(0.0, p.y(), p.z());
    s.displacement.push_back(Vec3(0.0, 0.0, amp * (u * u - 1.0 / 3.0)) + rot.cross(arm));
    s.rotation.push_back(rot);
    s.velocity.push_back(s.displacement.back());
    s.angular_velocity.push_back(rot);
  }
  return s;
}

double seconds(const std::chrono::steady_clock::time_point& t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const double s = argc > 1 ? std::atof(argv[1]) : 0.37;
  const std::string msh = "bench_slender_body_s" + std::to_string(s) + ".msh";
  if (!std::filesystem::exists(msh)) {
    const std::string cmd = std::string("\"") + FF_GMSH + "\" -3 \"" + FF_MOTION_GEO +
                            "\" -format msh41 -setnumber s " + std::to_string(s) + " -o " + msh +
                            " > " + msh + ".log 2>&1";
    if (std::system(cmd.c_str()) != 0) {
      std::fprintf(stderr, "gmsh failed: %s\n", cmd.c_str());
      return 1;
    }
  }
  const ff::cfd::Mesh mesh = ff::cfd::Mesh::read(msh);
  std::printf("mesh: %zu nodes, %d cells\n", mesh.nodes.size(), mesh.num_cells());
  const char* tune = std::getenv("FF_BENCH_TUNE");  // "leaf_size block_size" (tuning)
  const std::pair<int, double> cases[] = {{1, 0.3}, {1, 0.2}, {1, 0.1}, {2, 0.5}, {2, 0.4}};
  for (const auto& [order, theta] : cases) {
    ff::motion::DeformerOptions options;
    options.idw.theta = theta;
    options.idw.order = order;
    if (tune) std::sscanf(tune, "%d %d", &options.idw.leaf_size, &options.idw.block_size);
    options.check_validity = false;
    ff::motion::ElasticDeformer d(mesh, ff::motion::BodyPlacement{}, nullptr, options);
    const auto wall = bending(mesh, d.wall_nodes());
    auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const std::vector<Vec3> tree = d.deform(wall).nodes;
    const double t_tree = seconds(t0);
    const double cpu_tree = double(std::clock() - c0) / CLOCKS_PER_SEC;
    static std::vector<Vec3> direct;
    static double t_direct = 0.0;
    if (direct.empty()) {
      d.set_direct(true);
      t0 = std::chrono::steady_clock::now();
      const std::clock_t c1 = std::clock();
      direct = d.deform(wall).nodes;
      t_direct = seconds(t0);
      std::printf("sources %zu (wall %zu), direct sum: %.3f s (cpu %.3f s)\n",
                  d.idw().tree().order().size(), d.wall_nodes().size(), t_direct,
                  double(std::clock() - c1) / CLOCKS_PER_SEC);
    }
    double err = 0.0, smax = 0.0;
    for (std::size_t i = 0; i < tree.size(); ++i) {
      err = std::max(err, (tree[i] - direct[i]).norm());
      smax = std::max(smax, (direct[i] - mesh.nodes[i]).norm());
    }
    std::printf(
        "order %d, theta %.2f: tree %.3f s (cpu %.3f s), speed-up %.1f, max difference %.3g m = "
        "%.3g of "
        "max displacement\n",
        order, theta, t_tree, cpu_tree, t_direct / t_tree, err, err / smax);
  }
  ff::motion::ElasticDeformer d(mesh, ff::motion::BodyPlacement{}, nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  d.deform(bending(mesh, d.wall_nodes()));
  std::printf("default (theta 0.2) with the validity check: %.3f s\n", seconds(t0));
  return 0;
}
