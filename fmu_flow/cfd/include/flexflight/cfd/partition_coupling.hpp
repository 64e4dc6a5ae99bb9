#pragma once
// What a solver on one partition of a distributed mesh needs from the other partitions: halo
// values and global sums. ff_cfd defines the interface only (no MPI here: the FMUs link ff_cfd);
// ff_cfd_mpi implements it with MPI (mpi_coupling.hpp). A solver without a coupling works on a
// whole mesh, exactly as before.
//
// A partition's mesh (subdomain.hpp) holds its own cells first, [0, owned_cells()), then its halo
// cells: every cell of another partition that shares a node with one of its own. Every halo cell
// is some other partition's own cell, whose values exchange() copies in.
#include <span>
#include <string>
#include <vector>

#include <flexflight/cfd/types.hpp>

namespace ff::cfd {

/// One per-cell field for an exchange: `components` contiguous doubles per cell of the
/// partition's mesh (own cells, then halo cells).
struct HaloField {
  double* data = nullptr;
  int components = 0;
};

[[nodiscard]] inline HaloField halo_field(StateField& field) {
  static_assert(sizeof(Vec5) == 5 * sizeof(double));
  return {field.data()->data(), 5};
}
[[nodiscard]] inline HaloField halo_field(std::vector<Grad5>& field) {
  static_assert(sizeof(Grad5) == 15 * sizeof(double));
  return {field.data()->data(), 15};
}
[[nodiscard]] inline HaloField halo_field(std::vector<double>& field) { return {field.data(), 1}; }

class PartitionCoupling {
 public:
  virtual ~PartitionCoupling() = default;
  PartitionCoupling() = default;
  PartitionCoupling(const PartitionCoupling&) = delete;
  PartitionCoupling& operator=(const PartitionCoupling&) = delete;

  /// Cells [0, owned_cells()) of the partition's mesh are its own; the rest are halo cells.
  [[nodiscard]] virtual int owned_cells() const = 0;
  /// Own cells of all partitions together.
  [[nodiscard]] virtual long long total_cells() const = 0;
  /// Every halo cell of every field gets its owner's values (collective).
  virtual void exchange(std::span<const HaloField> fields) = 0;
  /// Sums over all partitions, in place (collective).
  virtual void sum(std::span<double> values) = 0;
  /// The message of the lowest-numbered partition whose `local` is not empty; empty when no
  /// partition has one (collective: every partition gets the same answer).
  [[nodiscard]] virtual std::string first_message(const std::string& local) = 0;
};

}  // namespace ff::cfd
