#include "serve.hpp"

#include <mpi.h>

#include <chrono>
#include <climits>
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <flexflight/cfd/mpi_session.hpp>
#include <flexflight/cfd_flow/distributed_cfd_flow.hpp>
#include <flexflight/cfd_job/channel.hpp>
#include <flexflight/cfd_job/messages.hpp>
#include "flexflight/modal/modal_data.hpp"

namespace ff::cfd_serve {
namespace {

using cfd_job::Message;
using cfd_job::MessageType;

constexpr double kReplyTimeout = 120.0;              // s: the FMU reads replies at once
constexpr std::chrono::microseconds kIdlePoll{500};  // ranks > 0 waiting for a request

void bcast_string(std::string& s, int root) {
  auto n = static_cast<long long>(s.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, root, MPI_COMM_WORLD);
  s.resize(static_cast<std::size_t>(n));
  MPI_Bcast(s.data(), static_cast<int>(n), MPI_CHAR, root, MPI_COMM_WORLD);
}

// The error of the lowest rank with a non-empty `local`, on every rank ("" if none): the ranks
// agree on whether a step that runs on each rank alone failed.
std::string agree(const std::string& local, int rank, int size) {
  int first = local.empty() ? size : rank;
  MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first == size) return {};
  std::string text = rank == first ? local : std::string();
  bcast_string(text, first);
  return size > 1 ? "rank " + std::to_string(first) + ": " + text : text;
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what()[0] != '\0' ? e.what() : "unknown error";
  }
  return {};
}

class Server {
 public:
  Server(const cfd::MpiSession& mpi, const std::string& socket_path, int threads)
      : rank_(mpi.rank()), size_(mpi.size()), threads_(threads) {
    if (rank_ == 0) channel_.emplace(cfd_job::connect_unix(socket_path));
  }

  int run() {
    for (;;) {
      Message m = next_request();
      if (m.type == MessageType::Quit) {
        reply(cfd_job::empty_message(MessageType::Ok));
        return 0;
      }
      handle(m);
    }
  }

  // Rank 0, after an error outside the requests' handling: the message, if it still can.
  void try_report(const std::string& text) {
    if (rank_ != 0 || !channel_ || lost_) return;
    try {
      channel_->send(cfd_job::error_message(text), 5.0);
    } catch (const std::exception&) {  // the job ends anyway
    }
  }

 private:
  // Rank 0 reads the request and broadcasts it (a restore's payload stays on rank 0, which
  // scatters the ranks' parts). End of the connection: quit.
  Message next_request() {
    Message m;
    std::uint32_t type = static_cast<std::uint32_t>(MessageType::Quit);
    if (rank_ == 0 && !lost_) {
      try {
        m = channel_->receive(-1.0);
        type = static_cast<std::uint32_t>(m.type);
      } catch (const cfd_job::ChannelClosed&) {
        std::cerr << "flexflight-cfd --serve: the FMU closed the connection; ending the job\n";
        lost_ = true;
      } catch (const cfd_job::ChannelError& e) {
        std::cerr << "flexflight-cfd --serve: " << e.what() << "; ending the job\n";
        lost_ = true;
      }
    }
    idle_bcast(type);
    m.type = static_cast<MessageType>(type);
    if (m.type == MessageType::Restore || m.type == MessageType::Quit) return m;
    auto n = static_cast<long long>(m.payload.size());
    MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    if (n > INT_MAX) throw std::runtime_error("request of " + std::to_string(n) + " bytes");
    m.payload.resize(static_cast<std::size_t>(n));
    MPI_Bcast(m.payload.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
    return m;
  }

  // MPI_Bcast of the next request's type from rank 0, without the busy wait of a blocking
  // collective: between requests (while the FMU's host computes) the other ranks sleep.
  void idle_bcast(std::uint32_t& type) const {
    MPI_Request request = MPI_REQUEST_NULL;
    MPI_Ibcast(&type, 1, MPI_UINT32_T, 0, MPI_COMM_WORLD, &request);
    if (rank_ == 0) {
      MPI_Wait(&request, MPI_STATUS_IGNORE);
      return;
    }
    for (int done = 0;;) {
      MPI_Test(&request, &done, MPI_STATUS_IGNORE);
      if (done != 0) return;
      std::this_thread::sleep_for(kIdlePoll);
    }
  }

  void reply(const Message& m) {
    if (rank_ != 0 || lost_) return;
    try {
      channel_->send(m, kReplyTimeout);
    } catch (const cfd_job::ChannelError& e) {
      std::cerr << "flexflight-cfd --serve: " << e.what() << "; ending the job\n";
      lost_ = true;  // the next request is quit
    }
  }

  void handle(const Message& m) {
    std::string error;
    std::optional<Message> answer;
    switch (m.type) {
      case MessageType::Init:
        error = init(m, answer);
        break;
      case MessageType::Steady:
      case MessageType::Step:
        error = step(m, answer);
        break;
      case MessageType::WriteVtk:
        error = write_vtk(m, answer);
        break;
      case MessageType::Save:
        error = save(answer);
        break;
      case MessageType::Restore:
        error = restore(m, answer);
        break;
      default:
        error = "unknown request '" + cfd_job::message_name(m.type) + "'";
    }
    if (rank_ != 0) return;  // the answer is rank 0's
    reply(error.empty() ? *answer : cfd_job::error_message(error));
  }

  [[nodiscard]] std::string no_case() const {
    return flow_ ? std::string() : "no CFD case: the init request failed or did not come";
  }

  std::string init(const Message& m, std::optional<Message>& answer) {
    flow_.reset();
    cfd_job::InitRequest q;
    std::unique_ptr<modal::ModalData> data;
    // Reading the request and the modal file is each rank's own: agreed before the collective
    // constructor.
    std::string error =
        agree(error_of([&] {
                q = cfd_job::read_init(m);
                if (threads_ > 0) q.settings.threads = threads_;
                if (q.n_modes > 0) {
                  data = std::make_unique<modal::ModalData>(modal::read_modal_data(q.modal_file));
                  if (data->modes.size() < static_cast<std::size_t>(q.n_modes))
                    throw std::invalid_argument("n_modes = " + std::to_string(q.n_modes) +
                                                " but modal_file " + q.modal_file + " has " +
                                                std::to_string(data->modes.size()) + " modes");
                }
              }),
              rank_, size_);
    if (!error.empty()) return error;
    error = error_of([&] {
      flow_ = std::make_unique<flow::DistributedCfdFlow>(MPI_COMM_WORLD, q.mesh_file, q.x_cg,
                                                         q.settings, data.get(), q.n_modes);
    });
    if (error.empty()) answer = cfd_job::cells_message(flow_->cells());
    return error;
  }

  std::string step(const Message& m, std::optional<Message>& answer) {
    cfd_job::StepRequest q;
    std::string error = no_case();
    if (error.empty()) error = agree(error_of([&] { q = cfd_job::read_step(m); }), rank_, size_);
    if (!error.empty()) return error;
    error = error_of([&] {
      if (m.type == MessageType::Steady)
        flow_->steady(q.inputs);
      else
        flow_->step(q.inputs, q.dt);
    });
    if (error.empty())
      answer = cfd_job::loads_message({flow_->loads(), flow_->inner_statistics(), flow_->cost()});
    return error;
  }

  std::string write_vtk(const Message& m, std::optional<Message>& answer) {
    cfd_job::VtkRequest q;
    std::string error = no_case();
    if (error.empty()) error = agree(error_of([&] { q = cfd_job::read_vtk(m); }), rank_, size_);
    if (!error.empty()) return error;
    error = error_of([&] { flow_->write_vtk(q.prefix, q.p_inf, q.q_inf); });
    if (error.empty()) answer = cfd_job::empty_message(MessageType::Ok);
    return error;
  }

  // Every rank's bytes to rank 0 (MPI_Gatherv), in rank order.
  std::string save(std::optional<Message>& answer) {
    std::string error = no_case();
    std::vector<char> mine;
    if (error.empty()) error = error_of([&] { flow_->save(mine); });
    if (!error.empty()) return error;
    std::vector<long long> sizes(static_cast<std::size_t>(size_));
    auto my_size = static_cast<long long>(mine.size());
    MPI_Allgather(&my_size, 1, MPI_LONG_LONG, sizes.data(), 1, MPI_LONG_LONG, MPI_COMM_WORLD);
    long long total = 0;
    for (long long s : sizes) total += s;
    if (total > INT_MAX)
      return "the job's state of " + std::to_string(total) +
             " bytes is above the 2 GiB one gather can move";
    std::vector<int> counts(sizes.begin(), sizes.end()), displs(counts.size(), 0);
    for (std::size_t r = 1; r < counts.size(); ++r) displs[r] = displs[r - 1] + counts[r - 1];
    std::vector<char> all(rank_ == 0 ? static_cast<std::size_t>(total) : 0);
    MPI_Gatherv(mine.data(), static_cast<int>(mine.size()), MPI_CHAR, all.data(), counts.data(),
                displs.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
    if (rank_ != 0) return {};
    cfd_job::JobState state;
    for (std::size_t r = 0; r < counts.size(); ++r)
      state.ranks.emplace_back(all.begin() + displs[r], all.begin() + displs[r] + counts[r]);
    answer = cfd_job::state_message(MessageType::State, state);
    return {};
  }

  // The reverse: rank 0 checks the state and scatters each rank's part (MPI_Scatterv).
  std::string restore(const Message& m, std::optional<Message>& answer) {
    std::string problem = no_case();
    cfd_job::JobState state;
    std::vector<int> counts(static_cast<std::size_t>(size_)), displs(counts.size(), 0);
    std::vector<char> all;
    if (rank_ == 0 && problem.empty()) {
      problem = error_of([&] {
        state = cfd_job::read_state(m);
        if (state.ranks.size() != static_cast<std::size_t>(size_))
          throw std::invalid_argument("the FMU state was saved by a job of " +
                                      std::to_string(state.ranks.size()) + " ranks; this job has " +
                                      std::to_string(size_) + " (cfd_ranks must be the same)");
        long long total = 0;
        for (std::size_t r = 0; r < counts.size(); ++r) {
          total += static_cast<long long>(state.ranks[r].size());
          if (total > INT_MAX) throw std::invalid_argument("FMU state above 2 GiB");
          counts[r] = static_cast<int>(state.ranks[r].size());
          if (r > 0) displs[r] = displs[r - 1] + counts[r - 1];
        }
        all.reserve(static_cast<std::size_t>(total));
        for (const auto& part : state.ranks) all.insert(all.end(), part.begin(), part.end());
      });
    }
    bcast_string(problem, 0);
    if (!problem.empty()) return problem;
    MPI_Bcast(counts.data(), size_, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<char> mine(static_cast<std::size_t>(counts[static_cast<std::size_t>(rank_)]));
    MPI_Scatterv(all.data(), counts.data(), displs.data(), MPI_CHAR, mine.data(),
                 static_cast<int>(mine.size()), MPI_CHAR, 0, MPI_COMM_WORLD);
    std::string error = error_of([&] { flow_->restore(mine); });
    if (error.empty())
      answer = cfd_job::loads_message({flow_->loads(), flow_->inner_statistics(), flow_->cost()});
    return error;
  }

  int rank_ = 0, size_ = 1, threads_ = 0;
  std::optional<cfd_job::Channel> channel_;  ///< rank 0
  bool lost_ = false;                        ///< rank 0: the connection is gone
  std::unique_ptr<flow::DistributedCfdFlow> flow_;
};

}  // namespace

int run_serve(int& argc, char**& argv, const std::string& socket_path, int threads) {
  cfd::MpiSession mpi(argc, argv);
  std::unique_ptr<Server> server;
  try {
    server = std::make_unique<Server>(mpi, socket_path, threads);
    return server->run();
  } catch (const std::exception& e) {
    // May be this rank's alone (the others may wait in a collective call): end the job.
    const std::string text = "flexflight-cfd --serve (rank " + std::to_string(mpi.rank()) + " of " +
                             std::to_string(mpi.size()) + "): " + e.what();
    std::cerr << text << std::endl;
    if (server) server->try_report(text);
    mpi.abort(1);
  }
}

}  // namespace ff::cfd_serve
