#include "cfd_job_client.hpp"

#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

// The build tree's flexflight-cfd (fmu/CMakeLists.txt), the default server after FLEXFLIGHT_CFD.
#ifndef FF_FLEXFLIGHT_CFD_BUILD
#define FF_FLEXFLIGHT_CFD_BUILD ""
#endif

namespace ff::flow {
namespace {

using cfd_job::Message;
using cfd_job::MessageType;

constexpr double kQuitWait = 5.0;   // s: for the reply to quit and the launcher's end after it
constexpr double kStopGrace = 2.0;  // s: SIGTERM to SIGKILL

// Thrown by the wait check when the launcher has ended.
class JobEnded : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string seconds(double s) {
  std::string t = std::to_string(s);
  t.erase(t.find_last_not_of('0') + 1);
  if (!t.empty() && t.back() == '.') t.pop_back();
  return t + " s";
}

}  // namespace

std::filesystem::path resolve_cfd_server(const std::string& server) {
  if (!server.empty()) {
    if (auto p = find_program(server)) return *p;
    throw std::invalid_argument("cfd_server = '" + server + "': " +
                                (server.find('/') != std::string::npos
                                     ? "no executable file there"
                                     : "no executable of that name on PATH"));
  }
  std::string tried;
  if (const char* env = std::getenv("FLEXFLIGHT_CFD"); env != nullptr && *env != '\0') {
    if (auto p = find_program(env)) return *p;
    throw std::invalid_argument(std::string("cfd_server is empty and the environment's "
                                            "FLEXFLIGHT_CFD = '") +
                                env + "' is no executable file");
  }
  tried = "FLEXFLIGHT_CFD (not set)";
  const std::string build = FF_FLEXFLIGHT_CFD_BUILD;
  if (!build.empty()) {
    if (auto p = find_program(build)) return *p;
    tried += ", the build tree's " + build + " (absent)";
  }
  if (auto p = find_program("flexflight-cfd")) return *p;
  throw std::invalid_argument("cfd_server is empty and no flexflight-cfd was found: tried " +
                              tried + ", flexflight-cfd on PATH (none); set cfd_server");
}

std::filesystem::path resolve_mpirun(const std::string& mpirun) {
  if (auto p = find_program(mpirun)) return *p;
  throw std::invalid_argument("cfd_mpirun = '" + mpirun + "': " +
                              (mpirun.find('/') != std::string::npos
                                   ? "no executable file there"
                                   : "no executable of that name on PATH"));
}

CfdJob::CfdJob(const CfdJobOptions& options, const cfd_job::InitRequest& init)
    : options_(options), dir_("ff_cfd_job_") {
  if (options.ranks < 1) throw std::invalid_argument("cfd_ranks must be >= 1");
  if (!(options.timeout > 0)) throw std::invalid_argument("cfd_timeout must be > 0");
  const std::filesystem::path mpirun = resolve_mpirun(options.mpirun);
  const std::filesystem::path server = resolve_cfd_server(options.server);
  const std::filesystem::path socket = dir_.path() / "job.sock";
  log_ = dir_.path() / "job.log";
  cfd_job::UniqueFd listener = cfd_job::listen_unix(socket);
  std::vector<std::string> argv{mpirun.string(), "-np", std::to_string(options.ranks),
                                "--oversubscribe"};
  if (::geteuid() == 0) argv.emplace_back("--allow-run-as-root");
  for (const std::string& a :
       {std::string("--bind-to"), std::string("none"), server.string(), std::string("--serve"),
        socket.string(), std::string("-t"), std::to_string(init.settings.threads)})
    argv.push_back(a);
  for (const auto& a : argv) command_ += (command_.empty() ? "" : " ") + a;
  process_.emplace(argv, log_);
  try {
    try {
      channel_.emplace(cfd_job::accept_unix(listener, options_.timeout, [this] { check_alive(); }));
    } catch (const JobEnded& e) {
      fail("ended (" + std::string(e.what()) + ") before it connected");
    } catch (const cfd_job::ChannelTimeout&) {
      fail("did not connect within cfd_timeout = " + seconds(options_.timeout) +
           ": taken as hung and killed");
    }
    cells_ = cfd_job::read_cells(request(cfd_job::init_message(init), MessageType::Cells));
  } catch (...) {
    shut_down();
    throw;
  }
}

CfdJob::~CfdJob() {
  try {
    shut_down();
  } catch (...) {  // a destructor ends the job whatever happens
  }
}

void CfdJob::check_alive() {
  if (auto ended = process_->poll_exit()) throw JobEnded(*ended);
}

void CfdJob::fail(const std::string& what) {
  process_->stop(kStopGrace);
  broken_ = "CFD job (" + command_ + ", pid " + std::to_string(process_->pid()) + ") " + what;
  const std::string tail = tail_lines(log_, 8);
  if (!tail.empty()) broken_ += "; its last output: " + tail;
  channel_.reset();
  throw std::runtime_error(broken_);
}

void CfdJob::shut_down() {
  if (broken_.empty() && channel_) {
    try {
      channel_->send(cfd_job::empty_message(MessageType::Quit), kQuitWait,
                     [this] { check_alive(); });
      (void)channel_->receive(kQuitWait, [this] { check_alive(); });
      process_->wait_exit(kQuitWait);
    } catch (const std::exception&) {  // stopped below
    }
  }
  channel_.reset();
  if (process_) process_->stop(kStopGrace);
}

Message CfdJob::request(const Message& m, MessageType expected) {
  if (!broken_.empty()) throw std::runtime_error(broken_);
  const std::string name = "'" + cfd_job::message_name(m.type) + "'";
  Message reply;
  const cfd_job::WaitCheck check = [this] { check_alive(); };
  try {
    // The launcher is asked before and after too: its ranks may outlive it and still answer,
    // but a job without its launcher is gone all the same.
    check_alive();
    channel_->send(m, options_.timeout, check);
    reply = channel_->receive(options_.timeout, check);
    check_alive();
  } catch (const JobEnded& e) {
    fail("ended (" + std::string(e.what()) + ") during the request " + name);
  } catch (const cfd_job::ChannelTimeout&) {
    fail("gave no reply to the request " + name +
         " within cfd_timeout = " + seconds(options_.timeout) + ": taken as hung and killed");
  } catch (const cfd_job::ChannelError& e) {
    const auto ended = process_->wait_exit(kQuitWait);
    fail("lost the connection during the request " + name + " (" + e.what() + ")" +
         (ended ? "; the launcher ended: " + *ended : std::string()));
  }
  if (reply.type == MessageType::Error)
    throw std::runtime_error("CFD job: " + cfd_job::read_error(reply));
  if (reply.type != expected)
    fail("answered the request " + name + " with '" + cfd_job::message_name(reply.type) + "'");
  return reply;
}

const CfdLoads& CfdJob::steady(const CfdInputs& in) {
  reply_ = cfd_job::read_loads(request(cfd_job::steady_message(in), MessageType::Loads));
  return reply_.loads;
}

const CfdLoads& CfdJob::step(const CfdInputs& end, double dt) {
  reply_ = cfd_job::read_loads(request(cfd_job::step_message(end, dt), MessageType::Loads));
  return reply_.loads;
}

void CfdJob::write_vtk(const std::string& prefix, double p_inf, double q_inf) {
  (void)request(cfd_job::vtk_message({prefix, p_inf, q_inf}), MessageType::Ok);
}

void CfdJob::save(std::vector<char>& bytes) {
  const Message reply = request(cfd_job::empty_message(MessageType::Save), MessageType::State);
  bytes = reply.payload;  // the layout of cfd_job::state_bytes
}

void CfdJob::restore(const std::vector<char>& bytes) {
  reply_ = cfd_job::read_loads(request(Message{MessageType::Restore, bytes}, MessageType::Loads));
}

}  // namespace ff::flow
