// The halo exchange under mpirun: on a METIS partition of the hybrid mesh (every cell type),
// own cells hold a function of their global cell number, halo cells NaN; after the exchange
// every halo cell of every field holds its owner's value, exactly; and the coupling's sums and
// first message agree on every rank.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <string>

#include <flexflight/cfd/mpi_coupling.hpp>
#include "mpi_test_util.hpp"

namespace ff::cfd {
namespace {

double value(int global_cell, int field, int component) {
  return 1000.0 * global_cell + 100.0 * field + component + 0.5;
}

TEST(CfdHaloExchange, EveryHaloCellGetsItsOwnersValues) {
  const int rank = test::mpi_rank(), size = test::mpi_size();
  const Mesh whole = test::read_whole_mesh("hybrid", {}, "halo_exchange_np" + std::to_string(size));
  const Subdomain sub = test::my_partition(whole);
  const Mesh& m = sub.mesh;
  MpiCoupling coupling(MPI_COMM_WORLD, sub);
  const int nc = m.num_cells();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  StateField a(static_cast<std::size_t>(nc));
  std::vector<Grad5> g(static_cast<std::size_t>(nc));
  std::vector<double> s(static_cast<std::size_t>(nc));
  auto fill = [&](int c, bool own) {
    const int id = m.global_cell[c];
    for (int k = 0; k < 5; ++k) a[c][k] = own ? value(id, 0, k) : nan;
    for (int k = 0; k < 15; ++k) g[c].data()[k] = own ? value(id, 1, k) : nan;
    s[c] = own ? value(id, 2, 0) : nan;
  };
  for (int c = 0; c < nc; ++c) fill(c, c < sub.owned);

  // Several fields of different widths in one exchange, started and finished apart, twice
  // (buffers reused).
  for (int round = 0; round < 2; ++round) {
    const HaloField fields[] = {halo_field(a), halo_field(g), halo_field(s)};
    coupling.halo().begin(fields);
    coupling.halo().finish();
    int wrong = 0;
    for (int c = 0; c < nc; ++c) {
      const int id = m.global_cell[c];
      for (int k = 0; k < 5; ++k) wrong += a[c][k] == value(id, 0, k) ? 0 : 1;
      for (int k = 0; k < 15; ++k) wrong += g[c].data()[k] == value(id, 1, k) ? 0 : 1;
      wrong += s[c] == value(id, 2, 0) ? 0 : 1;
    }
    EXPECT_EQ(wrong, 0) << "rank " << rank << ", round " << round;
    for (int c = sub.owned; c < nc; ++c) fill(c, false);
  }

  // Every cell is someone's own cell exactly once; the halo is complete (every cell sharing a
  // node with an own cell is here) and the halo of all ranks together was checked above.
  double counts[2] = {static_cast<double>(sub.owned), static_cast<double>(nc - sub.owned)};
  coupling.sum(counts);
  EXPECT_EQ(counts[0], whole.num_cells());
  if (rank == 0)
    std::cout << size << " ranks: " << counts[1] << " halo cells exchanged (of "
              << whole.num_cells() << " cells)\n";
  if (size > 1) {
    EXPECT_GT(counts[1], 0.0);
  }
  std::vector<char> local(static_cast<std::size_t>(whole.num_cells()), 0);
  for (int id : m.global_cell) local[static_cast<std::size_t>(id)] = 1;
  int missing = 0;
  for (int c = 0; c < sub.owned; ++c) {
    const int id = m.global_cell[c];
    for (int k = whole.cell_node_start[id]; k < whole.cell_node_start[id + 1]; ++k)
      for (int e = 0; e < whole.num_cells(); ++e) {
        if (local[static_cast<std::size_t>(e)] != 0) continue;
        for (int j = whole.cell_node_start[e]; j < whole.cell_node_start[e + 1]; ++j)
          missing += whole.cell_nodes[j] == whole.cell_nodes[k] ? 1 : 0;
      }
  }
  EXPECT_EQ(missing, 0) << "rank " << rank << ": cells sharing a node with an own cell absent";

  // The message of the lowest rank that has one reaches every rank.
  const std::string none = coupling.first_message("");
  EXPECT_TRUE(none.empty());
  const std::string mine =
      rank == size - 1 || rank == size / 2 ? "rank " + std::to_string(rank) : "";
  EXPECT_EQ(coupling.first_message(mine), "rank " + std::to_string(size / 2));
}

}  // namespace
}  // namespace ff::cfd
