#include "job_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>

extern char** environ;  // NOLINT: POSIX

namespace ff::flow {
namespace {

// Parent pid and start time of a process (/proc/<pid>/stat); false if it is gone or a zombie.
bool process_stat(pid_t pid, pid_t& parent, unsigned long long& start) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(in, text)) return false;
  const auto close = text.rfind(')');  // the command name may hold spaces and parentheses
  if (close == std::string::npos) return false;
  std::istringstream rest(text.substr(close + 2));
  char state = 0;
  long long ppid = 0;
  rest >> state >> ppid;
  std::string skip;
  for (int field = 5; field < 22; ++field) rest >> skip;  // fields 5..21
  rest >> start;
  parent = static_cast<pid_t>(ppid);
  return static_cast<bool>(rest) && state != 'Z' && state != 'X';
}

std::string describe_status(int status) {
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return "killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
  }
  return "status " + std::to_string(status);
}

}  // namespace

TempDir::TempDir(const std::string& prefix) {
  std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr)
    throw std::runtime_error("cannot make a temporary folder " + pattern + ": " +
                             std::strerror(errno));
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::optional<std::filesystem::path> find_program(const std::string& name) {
  if (name.empty()) return std::nullopt;
  auto executable = [](const std::filesystem::path& p) {
    std::error_code ec;
    return std::filesystem::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
  };
  if (name.find('/') != std::string::npos)
    return executable(name) ? std::optional(std::filesystem::absolute(name)) : std::nullopt;
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const auto p = std::filesystem::path(dir.empty() ? "." : dir) / name;
    if (executable(p)) return std::filesystem::absolute(p);
  }
  return std::nullopt;
}

std::string tail_lines(const std::filesystem::path& file, int lines) {
  std::ifstream in(file);
  std::deque<std::string> last;
  std::string line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of("- \t") == std::string::npos) continue;  // blank, or a rule
    last.push_back(line);
    if (static_cast<int>(last.size()) > lines) last.pop_front();
  }
  std::string out;
  for (const auto& l : last) out += (out.empty() ? "" : " | ") + l;
  return out;
}

JobProcess::JobProcess(const std::vector<std::string>& argv, const std::filesystem::path& log) {
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<char*> env;
  for (char** e = environ; e != nullptr && *e != nullptr; ++e) {
    const std::string_view v(*e);
    if (v.starts_with("OMPI_") || v.starts_with("PMIX_") || v.starts_with("PMI_")) continue;
    env.push_back(*e);
  }
  env.push_back(nullptr);

  posix_spawn_file_actions_t files;
  posix_spawnattr_t attr;
  posix_spawn_file_actions_init(&files);
  posix_spawnattr_init(&attr);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (int sig : {SIGPIPE, SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGCHLD, SIGUSR1, SIGUSR2})
    sigaddset(&defaults, sig);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr,
                           POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  const int rc = ::posix_spawn(&pid_, argv.at(0).c_str(), &files, &attr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    pid_ = -1;
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
  }
}

JobProcess::~JobProcess() { stop(2.0); }

void JobProcess::refresh_descendants() {
  if (ended_ || pid_ <= 0) return;
  std::map<pid_t, std::vector<std::pair<pid_t, unsigned long long>>> children;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || !std::all_of(name.begin(), name.end(), ::isdigit)) continue;
    const auto pid = static_cast<pid_t>(std::stol(name));
    pid_t parent = 0;
    unsigned long long start = 0;
    if (process_stat(pid, parent, start)) children[parent].emplace_back(pid, start);
  }
  std::vector<pid_t> open{pid_};
  while (!open.empty()) {
    const pid_t p = open.back();
    open.pop_back();
    for (const auto& entry : children[p]) {
      const Known child{entry.first, entry.second};
      open.push_back(child.pid);
      const bool seen = std::any_of(known_.begin(), known_.end(), [&](const Known& k) {
        return k.pid == child.pid && k.start == child.start;
      });
      if (!seen) known_.push_back(child);
    }
  }
}

std::vector<pid_t> JobProcess::living_descendants() const {
  std::vector<pid_t> alive;
  for (const Known& k : known_) {
    pid_t parent = 0;
    unsigned long long start = 0;
    if (process_stat(k.pid, parent, start) && start == k.start) alive.push_back(k.pid);
  }
  return alive;
}

std::optional<std::string> JobProcess::poll_exit() {
  if (ended_ || pid_ <= 0) return ended_;
  refresh_descendants();
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == pid_)
    ended_ = describe_status(status);
  else if (r < 0 && errno == ECHILD)  // reaped elsewhere (SIGCHLD ignored by the host)
    ended_ = "ended (its status was not available to the FMU)";
  return ended_;
}

std::optional<std::string> JobProcess::wait_exit(double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!poll_exit() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return ended_;
}

void JobProcess::signal_all(int sig) const {
  if (!ended_ && pid_ > 0) ::kill(-pid_, sig);
  for (const pid_t p : living_descendants()) ::kill(p, sig);
}

void JobProcess::stop(double grace) {
  if (pid_ <= 0) return;
  refresh_descendants();
  if (!ended_ || !living_descendants().empty()) {
    signal_all(SIGTERM);
    signal_all(SIGCONT);
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace);
    while ((!poll_exit() || !living_descendants().empty()) &&
           std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    signal_all(SIGKILL);
  }
  if (!ended_) {
    int status = 0;
    pid_t r = 0;
    do {
      r = ::waitpid(pid_, &status, 0);
    } while (r < 0 && errno == EINTR);
    ended_ = r == pid_ ? describe_status(status) : "ended";
  }
}

}  // namespace ff::flow
