#pragma once
// The PartitionCoupling of a distributed run over MPI: halo exchange and global reductions.
#include <mpi.h>

#include <memory>
#include <string>

#include <flexflight/cfd/halo_exchange.hpp>
#include <flexflight/cfd/partition_coupling.hpp>
#include <flexflight/cfd/subdomain.hpp>

namespace ff::cfd {

/// Collective: rank 0 partitions `whole` into one partition a rank (METIS, cell_partition.hpp)
/// and broadcasts the partition numbers; every rank returns its partition (extract_subdomain).
/// Every rank passes the same mesh (built from the same file the same way). Throws on every rank
/// when the partitioning fails, with rank 0's message.
[[nodiscard]] Subdomain distribute_mesh(const Mesh& whole, MPI_Comm comm);

/// Collective: the message of the lowest rank whose `local` is not empty, on every rank (empty
/// when no rank has one).
[[nodiscard]] std::string first_message(MPI_Comm comm, const std::string& local);

/// Works on a duplicate of the given communicator (its own message space), freed on
/// destruction; rank r of it holds partition r.
class MpiCoupling final : public PartitionCoupling {
 public:
  MpiCoupling(MPI_Comm comm, const Subdomain& subdomain);
  ~MpiCoupling() override;

  [[nodiscard]] int owned_cells() const override { return owned_; }
  [[nodiscard]] long long total_cells() const override { return total_; }
  void exchange(std::span<const HaloField> fields) override { halo_->exchange(fields); }
  /// MPI_Allreduce (MPI_SUM).
  void sum(std::span<double> values) override;
  /// MPI_Allreduce (MPI_MIN) of the ranks that have a message, then MPI_Bcast of its text.
  [[nodiscard]] std::string first_message(const std::string& local) override;

  [[nodiscard]] MPI_Comm comm() const { return comm_; }
  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] HaloExchange& halo() { return *halo_; }

 private:
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  int owned_ = 0;
  long long total_ = 0;
  std::unique_ptr<HaloExchange> halo_;  ///< built on comm_, destroyed before it is freed
};

}  // namespace ff::cfd
