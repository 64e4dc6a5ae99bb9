// METIS partitions of the cell graph and the subdomains cut from them (own cells, node-layer
// halo, copied geometry, send and receive lists), checked against the whole mesh in one process.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <set>

#include <flexflight/cfd/cell_partition.hpp>
#include <flexflight/cfd/subdomain.hpp>
#include "cfd_test_util.hpp"

namespace ff::cfd {
namespace {

// The halo by its definition, straight from the whole mesh: the cells of other partitions that
// share a node with a cell of `rank`.
std::set<int> halo_by_definition(const Mesh& m, const std::vector<int>& part, int rank) {
  std::vector<std::set<int>> around(m.nodes.size());
  for (int c = 0; c < m.num_cells(); ++c)
    for (int k = m.cell_node_start[c]; k < m.cell_node_start[c + 1]; ++k)
      around[static_cast<std::size_t>(m.cell_nodes[k])].insert(c);
  std::set<int> halo;
  for (int c = 0; c < m.num_cells(); ++c) {
    if (part[c] != rank) continue;
    for (int k = m.cell_node_start[c]; k < m.cell_node_start[c + 1]; ++k)
      for (int e : around[static_cast<std::size_t>(m.cell_nodes[k])])
        if (part[e] != rank) halo.insert(e);
  }
  return halo;
}

class CfdPartition : public ::testing::TestWithParam<int> {};

TEST_P(CfdPartition, SubdomainsCoverTheMeshWithNodeHalosAndMatchingTraffic) {
  const int parts = GetParam();
  const Mesh whole = Mesh::read(test::mesh_from_geo("hybrid", {}, "partition"));
  const std::vector<int> part = partition_cells(whole, parts);
  ASSERT_EQ(part.size(), static_cast<std::size_t>(whole.num_cells()));
  std::vector<int> size(static_cast<std::size_t>(parts), 0);
  for (int p : part) {
    ASSERT_GE(p, 0);
    ASSERT_LT(p, parts);
    ++size[static_cast<std::size_t>(p)];
  }
  const double mean = static_cast<double>(whole.num_cells()) / parts;
  const double imbalance = *std::max_element(size.begin(), size.end()) / mean;
  int cut = 0;
  for (int f = 0; f < whole.num_interior_faces(); ++f)
    if (part[whole.face_owner[f]] != part[whole.face_neighbour[f]]) ++cut;
  std::cout << parts << " parts of " << whole.num_cells() << " cells: largest / mean " << imbalance
            << ", " << cut << " of " << whole.num_interior_faces() << " interior faces cut\n";
  EXPECT_LE(imbalance, 1.05);  // METIS k-way's default tolerance is 3 %

  std::vector<Subdomain> subs;
  for (int r = 0; r < parts; ++r) subs.push_back(extract_subdomain(whole, part, r));
  std::vector<int> owner_count(static_cast<std::size_t>(whole.num_cells()), 0);
  long long halo_total = 0;
  for (int r = 0; r < parts; ++r) {
    const Subdomain& s = subs[static_cast<std::size_t>(r)];
    const Mesh& m = s.mesh;
    ASSERT_EQ(m.global_cell.size(), static_cast<std::size_t>(m.num_cells()));
    EXPECT_EQ(s.total_cells, whole.num_cells());
    for (int c = 0; c < s.owned; ++c) {
      const int g = m.global_cell[c];
      EXPECT_EQ(part[g], r);
      ++owner_count[static_cast<std::size_t>(g)];
      if (c > 0) {
        EXPECT_LT(m.global_cell[c - 1], g) << "own cells in the whole mesh's order";
      }
    }
    // The halo is the node layer, grouped by owner, each group in global order.
    const std::set<int> expected = halo_by_definition(whole, part, r);
    const std::set<int> halo(m.global_cell.begin() + s.owned, m.global_cell.end());
    EXPECT_EQ(halo, expected) << "partition " << r;
    halo_total += m.num_cells() - s.owned;
    for (int c = s.owned + 1; c < m.num_cells(); ++c) {
      const int a = m.global_cell[c - 1], b = m.global_cell[c];
      EXPECT_TRUE(part[a] < part[b] || (part[a] == part[b] && a < b));
    }
    // Every cell's data copied; an own cell keeps all its faces, with the same neighbours, areas
    // and orientation, in the whole mesh's order.
    for (int c = 0; c < m.num_cells(); ++c) {
      const int g = m.global_cell[c];
      EXPECT_EQ(m.volume[c], whole.volume[g]);
      EXPECT_EQ(m.centroid[c], whole.centroid[g]);
      EXPECT_EQ(m.element_tag[c], whole.element_tag[g]);
      if (c >= s.owned) continue;
      const int nf = m.cell_face_start[c + 1] - m.cell_face_start[c];
      ASSERT_EQ(nf, whole.cell_face_start[g + 1] - whole.cell_face_start[g]) << "cell " << g;
      for (int k = 0; k < nf; ++k) {
        const int f = m.cell_faces[m.cell_face_start[c] + k];
        const int wf = whole.cell_faces[whole.cell_face_start[g] + k];
        EXPECT_EQ(m.face_area[f], whole.face_area[wf]);
        EXPECT_EQ(m.face_normal[f], whole.face_normal[wf]);
        EXPECT_EQ(m.face_patch[f], whole.face_patch[wf]);
        EXPECT_EQ(m.global_cell[m.face_owner[f]], whole.face_owner[wf]);
        const int nbr = m.face_neighbour[f];
        EXPECT_EQ(nbr >= 0 ? m.global_cell[nbr] : -1, whole.face_neighbour[wf]);
      }
    }
    for (std::size_t p = 0; p < m.patches.size(); ++p)
      for (int f = m.patches[p].first_face; f < m.patches[p].first_face + m.patches[p].num_faces;
           ++f)
        EXPECT_EQ(m.face_patch[f], static_cast<int>(p));
  }
  for (int n : owner_count) EXPECT_EQ(n, 1);
  std::cout << "halo cells " << halo_total << " ("
            << 100.0 * static_cast<double>(halo_total) / whole.num_cells() << " % of the cells)\n";
  if (parts > 1) {
    EXPECT_GT(halo_total, 0);
  }

  // What r sends q is what q receives from r, cell for cell.
  for (int r = 0; r < parts; ++r)
    for (const HaloNeighbour& h : subs[static_cast<std::size_t>(r)].neighbours) {
      const Subdomain& q = subs[static_cast<std::size_t>(h.rank)];
      const auto back = std::find_if(q.neighbours.begin(), q.neighbours.end(),
                                     [&](const HaloNeighbour& x) { return x.rank == r; });
      ASSERT_NE(back, q.neighbours.end());
      ASSERT_EQ(static_cast<int>(h.send.size()), back->recv_count);
      for (std::size_t i = 0; i < h.send.size(); ++i)
        EXPECT_EQ(subs[static_cast<std::size_t>(r)].mesh.global_cell[h.send[i]],
                  q.mesh.global_cell[back->recv_first + static_cast<int>(i)]);
    }
}

// partition_sizes (one pass, for statistics) against the subdomains themselves.
TEST_P(CfdPartition, SizesEqualTheSubdomains) {
  const int parts = GetParam();
  const Mesh whole = Mesh::read(test::mesh_from_geo("hybrid", {}, "partition_sizes"));
  const std::vector<int> part = partition_cells(whole, parts);
  const std::vector<PartitionSize> sizes = partition_sizes(whole, part, parts);
  ASSERT_EQ(sizes.size(), static_cast<std::size_t>(parts));
  for (int r = 0; r < parts; ++r) {
    const Subdomain s = extract_subdomain(whole, part, r);
    const PartitionSize& z = sizes[static_cast<std::size_t>(r)];
    EXPECT_EQ(z.owned, s.owned) << "partition " << r;
    EXPECT_EQ(z.halo, s.mesh.num_cells() - s.owned) << "partition " << r;
    EXPECT_EQ(z.neighbours, static_cast<int>(s.neighbours.size())) << "partition " << r;
  }
  EXPECT_THROW((void)partition_sizes(whole, std::vector<int>(3, 0), parts), std::runtime_error);
}

INSTANTIATE_TEST_SUITE_P(Parts, CfdPartition, ::testing::Values(1, 2, 3, 5));

TEST(CfdPartitionErrors, RefusesImpossibleRequests) {
  const Mesh whole = Mesh::read(test::mesh_from_geo("hybrid", {}, "partition_errors"));
  EXPECT_THROW((void)partition_cells(whole, 0), std::runtime_error);
  EXPECT_THROW((void)partition_cells(whole, whole.num_cells() + 1), std::runtime_error);
  EXPECT_THROW((void)extract_subdomain(whole, std::vector<int>(3, 0), 0), std::runtime_error);
  const std::vector<int> all_zero(static_cast<std::size_t>(whole.num_cells()), 0);
  EXPECT_THROW((void)extract_subdomain(whole, all_zero, 1), std::runtime_error);  // empty
}

}  // namespace
}  // namespace ff::cfd
