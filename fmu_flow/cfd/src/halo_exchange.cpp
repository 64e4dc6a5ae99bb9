#include <flexflight/cfd/halo_exchange.hpp>

#include <stdexcept>
#include <string>

namespace ff::cfd {
namespace {
constexpr int kHaloTag = 16;

void check(int status, const char* call) {
  if (status != MPI_SUCCESS)
    throw std::runtime_error(std::string("halo exchange: ") + call + " failed (MPI error " +
                             std::to_string(status) + ")");
}
}  // namespace

HaloExchange::HaloExchange(MPI_Comm comm, std::vector<HaloNeighbour> neighbours)
    : comm_(comm),
      neighbours_(std::move(neighbours)),
      send_(neighbours_.size()),
      recv_(neighbours_.size()) {}

HaloExchange::~HaloExchange() {
  // An exchange left in progress (an exception between begin and finish): its buffers must
  // outlive the messages.
  if (!requests_.empty())
    MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
}

void HaloExchange::begin(std::span<const HaloField> fields) {
  if (!requests_.empty())
    throw std::logic_error("HaloExchange::begin: the previous exchange is not finished");
  fields_.assign(fields.begin(), fields.end());
  per_cell_ = 0;
  for (const HaloField& f : fields_) per_cell_ += f.components;
  const std::size_t n = neighbours_.size();
  requests_.assign(2 * n, MPI_REQUEST_NULL);
  for (std::size_t i = 0; i < n; ++i) {
    const HaloNeighbour& h = neighbours_[i];
    recv_[i].resize(static_cast<std::size_t>(h.recv_count) * per_cell_);
    check(MPI_Irecv(recv_[i].data(), static_cast<int>(recv_[i].size()), MPI_DOUBLE, h.rank,
                    kHaloTag, comm_, &requests_[i]),
          "MPI_Irecv");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const HaloNeighbour& h = neighbours_[i];
    std::vector<double>& buf = send_[i];
    buf.resize(h.send.size() * static_cast<std::size_t>(per_cell_));
    double* out = buf.data();
    for (int c : h.send)
      for (const HaloField& f : fields_) {
        const double* in = f.data + static_cast<std::ptrdiff_t>(c) * f.components;
        for (int k = 0; k < f.components; ++k) *out++ = in[k];
      }
    check(MPI_Isend(buf.data(), static_cast<int>(buf.size()), MPI_DOUBLE, h.rank, kHaloTag, comm_,
                    &requests_[n + i]),
          "MPI_Isend");
  }
}

void HaloExchange::finish() {
  if (requests_.empty()) return;
  const int status =
      MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
  requests_.clear();
  check(status, "MPI_Waitall");
  for (std::size_t i = 0; i < neighbours_.size(); ++i) {
    const HaloNeighbour& h = neighbours_[i];
    const double* in = recv_[i].data();
    for (int c = h.recv_first; c < h.recv_first + h.recv_count; ++c)
      for (const HaloField& f : fields_) {
        double* out = f.data + static_cast<std::ptrdiff_t>(c) * f.components;
        for (int k = 0; k < f.components; ++k) out[k] = *in++;
      }
  }
  fields_.clear();
}

}  // namespace ff::cfd
