#pragma once
// Non-blocking halo exchange between the partitions of a distributed mesh (MPI point to point).
#include <mpi.h>

#include <span>
#include <vector>

#include <flexflight/cfd/partition_coupling.hpp>
#include <flexflight/cfd/subdomain.hpp>

namespace ff::cfd {

/// Copies the own cells' values that other partitions hold as halo into their halo cells: per
/// neighbour one message each way, MPI_Irecv posted first, then the packed MPI_Isend, then
/// MPI_Waitall; several fields go in one message. begin() and finish() apart let a caller work
/// between them (fields must stay in place until finish()).
class HaloExchange {
 public:
  /// comm: the partitions' communicator (rank = partition number); neighbours as
  /// extract_subdomain made them.
  HaloExchange(MPI_Comm comm, std::vector<HaloNeighbour> neighbours);
  ~HaloExchange();
  HaloExchange(const HaloExchange&) = delete;
  HaloExchange& operator=(const HaloExchange&) = delete;

  /// Posts the receives, packs the own cells' values and posts the sends. Throws
  /// std::logic_error when an exchange is already in progress.
  void begin(std::span<const HaloField> fields);
  /// Waits for every message and copies the received values into the halo cells.
  void finish();
  void exchange(std::span<const HaloField> fields) {
    begin(fields);
    finish();
  }

  [[nodiscard]] const std::vector<HaloNeighbour>& neighbours() const { return neighbours_; }

 private:
  MPI_Comm comm_;
  std::vector<HaloNeighbour> neighbours_;
  std::vector<std::vector<double>> send_, recv_;  ///< per neighbour
  std::vector<MPI_Request> requests_;             ///< receives, then sends; empty when idle
  std::vector<HaloField> fields_;                 ///< of the exchange in progress
  int per_cell_ = 0;                              ///< doubles per cell of those fields
};

}  // namespace ff::cfd
