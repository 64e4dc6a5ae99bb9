#include <flexflight/cfd/mpi_coupling.hpp>

#include <stdexcept>
#include <string>

namespace ff::cfd {
namespace {
void check(int status, const char* call) {
  if (status != MPI_SUCCESS)
    throw std::runtime_error(std::string("MpiCoupling: ") + call + " failed (MPI error " +
                             std::to_string(status) + ")");
}
}  // namespace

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

std::string MpiCoupling::first_message(const std::string& local) {
  int first = local.empty() ? size_ : rank_;
  check(MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, comm_), "MPI_Allreduce");
  if (first == size_) return {};
  std::string text = rank_ == first ? local : std::string();
  int length = static_cast<int>(text.size());
  check(MPI_Bcast(&length, 1, MPI_INT, first, comm_), "MPI_Bcast");
  text.resize(static_cast<std::size_t>(length));
  check(MPI_Bcast(text.data(), length, MPI_CHAR, first, comm_), "MPI_Bcast");
  return text;
}

}  // namespace ff::cfd
