#pragma once
// Helpers of the CFD tests under mpirun: a mesh made by gmsh on rank 0 and read by every rank,
// and this rank's partition of it (METIS on rank 0, as flexflight-cfd does).
#include <mpi.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <flexflight/cfd/cell_partition.hpp>
#include <flexflight/cfd/mesh.hpp>
#include <flexflight/cfd/subdomain.hpp>
#include "cfd_test_util.hpp"

namespace ff::cfd::test {

inline int mpi_rank(MPI_Comm comm = MPI_COMM_WORLD) {
  int r = 0;
  MPI_Comm_rank(comm, &r);
  return r;
}
inline int mpi_size(MPI_Comm comm = MPI_COMM_WORLD) {
  int s = 1;
  MPI_Comm_size(comm, &s);
  return s;
}

/// gmsh on rank 0 (the tag names the file: make it differ between tests and rank counts that
/// CTest may run at once), then every rank reads it.
inline Mesh read_whole_mesh(const std::string& geo, const std::map<std::string, double>& numbers,
                            const std::string& tag, const MeshOptions& options = {}) {
  std::string path, error;
  if (mpi_rank() == 0) try {
      path = mesh_from_geo(geo, numbers, tag);
    } catch (const std::exception& e) {
      error = e.what();
    }
  int failed = error.empty() ? 0 : 1;
  MPI_Bcast(&failed, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (failed != 0) throw std::runtime_error(mpi_rank() == 0 ? error : "gmsh failed on rank 0");
  int length = static_cast<int>(path.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD);
  path.resize(static_cast<std::size_t>(length));
  MPI_Bcast(path.data(), length, MPI_CHAR, 0, MPI_COMM_WORLD);
  return Mesh::read(path, options);
}

/// This rank's partition of the whole mesh into as many parts as there are ranks.
inline Subdomain my_partition(const Mesh& whole) {
  std::vector<int> part(static_cast<std::size_t>(whole.num_cells()), 0);
  if (mpi_rank() == 0) part = partition_cells(whole, mpi_size());
  MPI_Bcast(part.data(), whole.num_cells(), MPI_INT, 0, MPI_COMM_WORLD);
  return extract_subdomain(whole, part, mpi_rank());
}

}  // namespace ff::cfd::test
