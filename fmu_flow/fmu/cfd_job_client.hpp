#pragma once
// The Flow FMU's side of a CFD job (cfd_ranks > 1): CfdJob starts
//   <mpirun> -np N --oversubscribe [--allow-run-as-root] --bind-to none
//            <flexflight-cfd> --serve <socket> -t <threads>
// in a process group of its own, accepts its connection on a socket in a private temporary
// folder and talks to it in the messages of fmu_flow/cfd_job (no MPI in the FMU). Every request
// waits for its reply with poll(), asking at least once a second whether the launcher is still
// there: a job that ended is reported at once with its exit status or signal and the last lines
// of its output; no reply within the timeout is taken as a hang and the job is killed. Either
// leaves the CfdJob broken: every later call throws the same message. The destructor sends quit,
// waits briefly, then ends the launcher's group and every process it started (job_process.hpp)
// and removes the folder.
#include <optional>
#include <string>
#include <vector>

#include <flexflight/cfd_job/channel.hpp>
#include <flexflight/cfd_job/messages.hpp>

#include "cfd_backend.hpp"
#include "job_process.hpp"

namespace ff::flow {

struct CfdJobOptions {
  int ranks = 2;
  std::string mpirun = "mpirun";  ///< the parameter cfd_mpirun (a path, or a name on PATH)
  std::string server;             ///< cfd_server; empty: FLEXFLIGHT_CFD, the build's, PATH
  double timeout = 600.0;         ///< s, cfd_timeout: start-up and every reply
};

/// The flexflight-cfd that `server` (the parameter cfd_server) names, or the first of
/// $FLEXFLIGHT_CFD, the build tree's and flexflight-cfd on PATH when it is empty; throws naming
/// every place it looked.
[[nodiscard]] std::filesystem::path resolve_cfd_server(const std::string& server);
/// The launcher `mpirun` names (cfd_mpirun); throws naming it.
[[nodiscard]] std::filesystem::path resolve_mpirun(const std::string& mpirun);

class CfdJob final : public CfdBackend {
 public:
  /// Starts the job and sends `init` (threads: init.settings.threads, per rank).
  CfdJob(const CfdJobOptions& options, const cfd_job::InitRequest& init);
  ~CfdJob() override;
  CfdJob(const CfdJob&) = delete;
  CfdJob& operator=(const CfdJob&) = delete;

  const CfdLoads& steady(const CfdInputs& in) override;
  const CfdLoads& step(const CfdInputs& end, double dt) override;
  [[nodiscard]] const CfdLoads& loads() const override { return reply_.loads; }
  [[nodiscard]] const CfdInnerStatistics& inner_statistics() const override { return reply_.inner; }
  [[nodiscard]] const CfdStepCost& cost() const override { return reply_.cost; }
  [[nodiscard]] long long cells() const override { return cells_; }
  void write_vtk(const std::string& prefix, double p_inf, double q_inf) override;
  void save(std::vector<char>& bytes) override;
  void restore(const std::vector<char>& bytes) override;

  /// The launcher's process id (its process group's too).
  [[nodiscard]] pid_t pid() const { return process_->pid(); }

 private:
  /// Sends the request and returns the reply of type `expected`; an error reply throws its
  /// message (the job goes on); a dead, silent or disconnected job breaks this CfdJob.
  cfd_job::Message request(const cfd_job::Message& m, cfd_job::MessageType expected);
  [[noreturn]] void fail(const std::string& what);
  void check_alive();
  void shut_down();

  CfdJobOptions options_;
  std::string command_;  ///< the launch command, for messages
  TempDir dir_;
  std::filesystem::path log_;
  std::optional<JobProcess> process_;
  std::optional<cfd_job::Channel> channel_;
  cfd_job::LoadsReply reply_;  ///< the last steady, step or restore
  long long cells_ = 0;
  std::string broken_;  ///< non-empty: the job is gone, and why
};

}  // namespace ff::flow
