#pragma once
// The processes of a Flow FMU's CFD job (cfd_ranks > 1): a private temporary folder, and the
// launcher (mpirun) started with posix_spawn in a process group of its own, its output going to
// a file; stopping it ends the launcher's group and every process it started (found through
// /proc), so no rank outlives the FMU instance. Linux (/proc), no MPI.
#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ff::flow {

/// A fresh folder <temp>/<prefix>XXXXXX (mode 0700), removed with its contents by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// The program `name` names: itself if it holds a '/', else the first executable of that name
/// on PATH; nullopt if there is none.
[[nodiscard]] std::optional<std::filesystem::path> find_program(const std::string& name);

/// The last `lines` lines of a text file that are not blank or rules of dashes ("" if it is
/// missing), joined by " | ".
[[nodiscard]] std::string tail_lines(const std::filesystem::path& file, int lines);

class JobProcess {
 public:
  /// Starts argv[0] (a path) with argv, stdin from /dev/null, stdout and stderr to `log`, in a
  /// new process group, with the default signal dispositions and without the environment of
  /// an enclosing MPI launch (OMPI_*, PMIX_*, PMI_*). Throws naming the program on failure.
  JobProcess(const std::vector<std::string>& argv, const std::filesystem::path& log);
  ~JobProcess();
  JobProcess(const JobProcess&) = delete;
  JobProcess& operator=(const JobProcess&) = delete;

  [[nodiscard]] pid_t pid() const { return pid_; }
  /// If the launcher has ended (reaped here): how, e.g. "exit status 1" or "killed by signal 9
  /// (Killed)"; nullopt while it runs.
  std::optional<std::string> poll_exit();
  /// poll_exit, waiting up to `seconds` for the end.
  std::optional<std::string> wait_exit(double seconds);
  /// Ends the job: SIGTERM (and SIGCONT, for a stopped job) to the launcher's group and its
  /// descendants, up to `grace` seconds for the launcher to end, then SIGKILL to all of them;
  /// reaps the launcher. Idempotent.
  void stop(double grace);

 private:
  struct Known {
    pid_t pid;
    unsigned long long start;  ///< start time (/proc/<pid>/stat), against reused pids
  };
  void refresh_descendants();  // adds the launcher's current descendants to known_
  [[nodiscard]] std::vector<pid_t> living_descendants() const;
  void signal_all(int sig) const;
  pid_t pid_ = -1;
  std::vector<Known> known_;          ///< every descendant seen (the ranks outlive a killed mpirun)
  std::optional<std::string> ended_;  ///< how the launcher ended, once reaped
};

}  // namespace ff::flow
