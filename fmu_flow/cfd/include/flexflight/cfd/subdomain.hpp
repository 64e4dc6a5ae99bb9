#pragma once
// One partition of a mesh for a distributed run: its own cells plus a halo, as a Mesh the
// solver runs on unchanged, and who sends whom which halo cells.
//
// Halo: every cell of another partition that shares a node with an own cell (one layer in the
// node sense). That is what the own cells' residual needs, given two exchanges per residual
// (spatial_operator.cpp, solver.cpp): the residual of an own cell sums the face fluxes of its
// faces; a face flux reconstructs both sides with their limited gradients, so the face
// neighbours' gradients and limiter values are needed (exchanged after they are computed); the
// own cell's node-based gradient takes the values of its nodes, each a weighted average of every
// cell around the node and of the node's boundary faces (wall faces with the owner's lagged,
// exchanged gradient): all of them are cells sharing a node with the own cell; and the limiter
// bounds come from the face neighbours, the boundary faces and the same node values. With the
// state exchanged before the residual and the reconstruction data after the gradients, the own
// cells' residual is that of the whole mesh, bit for bit (tests/cfd/test_distributed_residual).
// Without the second exchange the halo would have to hold the node neighbours of the node
// neighbours (about three face layers), and still the lagged wall gradients would spread.
#include <vector>

#include <flexflight/cfd/mesh.hpp>

namespace ff::cfd {

/// The halo traffic with one other partition.
struct HaloNeighbour {
  int rank = 0;           ///< the other partition
  std::vector<int> send;  ///< own cells (local numbers) in its halo, in the whole mesh's order
  int recv_first = 0;     ///< its cells in this halo: local [recv_first, recv_first + recv_count)
  int recv_count = 0;
};

struct Subdomain {
  /// Own cells [0, owned) in the whole mesh's order, then the halo cells grouped by owner
  /// partition, each group in the whole mesh's order; mesh.global_cell maps back. Geometry and
  /// face orientations are copied from the whole mesh. Faces between a halo cell and a cell
  /// beyond the halo are left out: the halo's own residual is never used.
  Mesh mesh;
  std::vector<int> global_node;  ///< per node of mesh, its node in the whole mesh (ascending)
  int owned = 0;
  long long total_cells = 0;  ///< cells of the whole mesh
  std::vector<HaloNeighbour> neighbours;
};

/// One partition's size: own cells, halo cells (the other partitions' cells that share a node
/// with an own cell, as extract_subdomain's halo) and the partitions they come from.
struct PartitionSize {
  int owned = 0, halo = 0, neighbours = 0;
};

/// The sizes of every partition in [0, parts) in one pass over the whole mesh (for partition
/// statistics; extract_subdomain builds one partition's mesh).
[[nodiscard]] std::vector<PartitionSize> partition_sizes(const Mesh& whole,
                                                         const std::vector<int>& part, int parts);

/// The partition `rank` of `whole` (part: partition of every cell, e.g. partition_cells).
/// Throws std::runtime_error for a part vector of the wrong size or an empty partition.
[[nodiscard]] Subdomain extract_subdomain(const Mesh& whole, const std::vector<int>& part,
                                          int rank);

}  // namespace ff::cfd
