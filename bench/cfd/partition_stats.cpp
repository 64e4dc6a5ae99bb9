// cfd_partition_stats: how a mesh splits for a distributed run. For each part count, METIS
// k-way on the cell graph (partition_cells, as mpirun flexflight-cfd does) and, per part, its own
// cells and its halo (partition_sizes, subdomain.hpp: the node layer extract_subdomain builds).
// Prints per part count: the own cells' largest / mean (load imbalance), the halo's share of the
// own cells (total, and the largest of one part), the neighbours per part (messages per exchange:
// largest and mean), and the cut faces. Usage: cfd_partition_stats <mesh.msh> [parts ...] (default
// 2 4 8 16 32 64 128 256)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include <flexflight/cfd/cell_partition.hpp>
#include <flexflight/cfd/mesh.hpp>
#include <flexflight/cfd/subdomain.hpp>

namespace {

struct Stats {
  int parts = 0;
  double imbalance = 0, halo_total = 0, halo_worst = 0, neighbours_mean = 0;
  int neighbours_max = 0;
  long long cut_faces = 0;
};

Stats partition_stats(const ff::cfd::Mesh& mesh, int parts) {
  const std::vector<int> part = ff::cfd::partition_cells(mesh, parts);
  const std::vector<ff::cfd::PartitionSize> sizes = ff::cfd::partition_sizes(mesh, part, parts);
  Stats s;
  s.parts = parts;
  long long total_halo = 0, total_neighbours = 0;
  int largest = 0;
  for (const ff::cfd::PartitionSize& z : sizes) {
    total_halo += z.halo;
    total_neighbours += z.neighbours;
    largest = std::max(largest, z.owned);
    s.halo_worst = std::max(s.halo_worst, static_cast<double>(z.halo) / z.owned);
    s.neighbours_max = std::max(s.neighbours_max, z.neighbours);
  }
  const int nc = mesh.num_cells();
  s.imbalance = static_cast<double>(largest) * parts / nc;
  s.halo_total = static_cast<double>(total_halo) / nc;
  s.neighbours_mean = static_cast<double>(total_neighbours) / parts;
  for (int f = 0; f < mesh.num_interior_faces(); ++f)
    if (part[mesh.face_owner[f]] != part[mesh.face_neighbour[f]]) ++s.cut_faces;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: cfd_partition_stats <mesh.msh> [parts ...]\n");
    return 2;
  }
  try {
    const ff::cfd::Mesh mesh = ff::cfd::Mesh::read(argv[1]);
    std::vector<int> counts;
    for (int i = 2; i < argc; ++i) counts.push_back(std::atoi(argv[i]));
    if (counts.empty()) counts = {2, 4, 8, 16, 32, 64, 128, 256};
    std::printf("%s: %d cells, %d interior faces\n", argv[1], mesh.num_cells(),
                mesh.num_interior_faces());
    std::printf(
        "| parts | own cells per part | imbalance (largest / mean) | halo / own, all parts | "
        "halo / own, worst part | neighbours per part, mean / largest | cut faces |\n"
        "| --- | --- | --- | --- | --- | --- | --- |\n");
    for (int parts : counts) {
      const Stats s = partition_stats(mesh, parts);
      std::printf("| %d | %d | %.3f | %.1f %% | %.1f %% | %.1f / %d | %lld |\n", parts,
                  mesh.num_cells() / parts, s.imbalance, 100.0 * s.halo_total, 100.0 * s.halo_worst,
                  s.neighbours_mean, s.neighbours_max, s.cut_faces);
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cfd_partition_stats: %s\n", e.what());
    return 1;
  }
  return 0;
}
