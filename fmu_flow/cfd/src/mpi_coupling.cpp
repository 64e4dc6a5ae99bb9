#include <flexflight/cfd/mpi_coupling.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include <flexflight/cfd/cell_partition.hpp>

namespace ff::cfd {
namespace {
void check(int status, const char* call) {
  if (status != MPI_SUCCESS)
    throw std::runtime_error(std::string("MpiCoupling: ") + call + " failed (MPI error " +
                             std::to_string(status) + ")");
}
}  // namespace

Subdomain distribute_mesh(const Mesh& whole, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  std::vector<int> part;
  std::string error;
  if (rank == 0) try {
      part = partition_cells(whole, size);
    } catch (const std::exception& e) {
      error = e.what();
    }
  int failed = error.empty() ? 0 : 1;
  check(MPI_Bcast(&failed, 1, MPI_INT, 0, comm), "MPI_Bcast");
  if (failed != 0) throw std::runtime_error(rank == 0 ? error : "partitioning failed on rank 0");
  part.resize(static_cast<std::size_t>(whole.num_cells()));
  check(MPI_Bcast(part.data(), whole.num_cells(), MPI_INT, 0, comm), "MPI_Bcast");
  return extract_subdomain(whole, part, rank);
}

MpiCoupling::MpiCoupling(MPI_Comm comm, const Subdomain& subdomain)
    : owned_(subdomain.owned), total_(subdomain.total_cells) {
  check(MPI_Comm_dup(comm, &comm_), "MPI_Comm_dup");
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  halo_ = std::make_unique<HaloExchange>(comm_, subdomain.neighbours);
}

MpiCoupling::~MpiCoupling() {
  halo_.reset();
  if (comm_ != MPI_COMM_NULL) MPI_Comm_free(&comm_);
}

void MpiCoupling::sum(std::span<double> values) {
  check(MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE,
                      MPI_SUM, comm_),
        "MPI_Allreduce");
}

std::string first_message(MPI_Comm comm, const std::string& local) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  int first = local.empty() ? size : rank;
  check(MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, comm), "MPI_Allreduce");
  if (first == size) return {};
  std::string text = rank == first ? local : std::string();
  int length = static_cast<int>(text.size());
  check(MPI_Bcast(&length, 1, MPI_INT, first, comm), "MPI_Bcast");
  text.resize(static_cast<std::size_t>(length));
  check(MPI_Bcast(text.data(), length, MPI_CHAR, first, comm), "MPI_Bcast");
  return text;
}

std::string MpiCoupling::first_message(const std::string& local) {
  return cfd::first_message(comm_, local);
}

}  // namespace ff::cfd
