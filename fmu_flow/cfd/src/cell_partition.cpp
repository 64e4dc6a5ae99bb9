#include <flexflight/cfd/cell_partition.hpp>

#include <metis.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ff::cfd {

std::vector<int> partition_cells(const Mesh& mesh, int parts) {
  const int nc = mesh.num_cells();
  if (parts < 1 || parts > nc)
    throw std::runtime_error("partition_cells: " + std::to_string(parts) +
                             " partitions of a mesh of " + std::to_string(nc) + " cells");
  std::vector<int> part(static_cast<std::size_t>(nc), 0);
  if (parts == 1) return part;
  // Compressed adjacency of the cell graph: a cell's face neighbours.
  std::vector<idx_t> xadj(static_cast<std::size_t>(nc) + 1, 0);
  for (int f = 0; f < mesh.num_interior_faces(); ++f) {
    ++xadj[static_cast<std::size_t>(mesh.face_owner[f]) + 1];
    ++xadj[static_cast<std::size_t>(mesh.face_neighbour[f]) + 1];
  }
  for (int c = 0; c < nc; ++c) xadj[c + 1] += xadj[c];
  std::vector<idx_t> adjncy(static_cast<std::size_t>(xadj.back()));
  std::vector<idx_t> fill(xadj.begin(), xadj.end() - 1);
  for (int f = 0; f < mesh.num_interior_faces(); ++f) {
    adjncy[static_cast<std::size_t>(fill[mesh.face_owner[f]]++)] = mesh.face_neighbour[f];
    adjncy[static_cast<std::size_t>(fill[mesh.face_neighbour[f]]++)] = mesh.face_owner[f];
  }
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_NUMBERING] = 0;
  idx_t vertices = nc, constraints = 1, count = parts, cut = 0;
  std::vector<idx_t> result(static_cast<std::size_t>(nc), 0);
  const int status =
      METIS_PartGraphKway(&vertices, &constraints, xadj.data(), adjncy.data(), nullptr, nullptr,
                          nullptr, &count, nullptr, nullptr, options, &cut, result.data());
  if (status != METIS_OK)
    throw std::runtime_error("partition_cells: METIS_PartGraphKway failed (status " +
                             std::to_string(status) + ") for " + std::to_string(parts) +
                             " partitions of " + std::to_string(nc) + " cells");
  std::vector<int> size(static_cast<std::size_t>(parts), 0);
  for (int c = 0; c < nc; ++c) {
    part[c] = static_cast<int>(result[c]);
    ++size[static_cast<std::size_t>(part[c])];
  }
  const auto empty = std::find(size.begin(), size.end(), 0);
  if (empty != size.end())
    throw std::runtime_error("partition_cells: METIS left partition " +
                             std::to_string(empty - size.begin()) + " of " + std::to_string(parts) +
                             " empty (" + std::to_string(nc) + " cells)");
  return part;
}

}  // namespace ff::cfd
