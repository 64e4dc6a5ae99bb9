#pragma once
// Partitioning of a mesh's cells for a distributed run: METIS k-way on the cell graph.
#include <vector>

#include <flexflight/cfd/mesh.hpp>

namespace ff::cfd {

/// The partition of every cell, in [0, parts): METIS_PartGraphKway (METIS 5, default options,
/// load imbalance within 3 %) on the graph whose vertices are the cells and whose edges are the
/// interior faces, so that few faces are cut. parts = 1 gives all zeros. Throws
/// std::runtime_error when METIS fails, parts exceeds the cells, or a partition is empty.
[[nodiscard]] std::vector<int> partition_cells(const Mesh& mesh, int parts);

}  // namespace ff::cfd
