// The Flow FMU with model = cfd and cfd_ranks = 2 (the CFD as a separate MPI job, flexflight-cfd
// --serve, started by the FMU) through the FMI C API, on the shipped coarse mesh
// (flow_cfd_body.msh), first order, 1 thread per rank; cfd_server is left empty, so the FMU
// finds the build tree's flexflight-cfd itself.
// - FMU state through the job: get/set and serialized states repeat the following steps bit for
//   bit (the same job, the same ranks);
// - two instances in one process have a job each;
// - with two rigid-translation modes (Phi = e_z, e_y in body axes) the job's Q_1 and Q_2 are its
//   F_B[3] and F_B[2] (within 1e-12 of |F|): the generalised forces are summed over the ranks'
//   wall faces as the forces are;
// - a job killed with SIGKILL mid-run: the next fmi2DoStep gives fmi2Error within 30 s, the
//   logged message naming the job and the signal; no rank is left;
// - a rank killed during a step: fmi2Error within 30 s naming the job and the request;
// - a state of cfd_ranks = 1 restored into a job, and one of 2 ranks into a job of 3: fmi2Error
//   naming it, and the job goes on
//   (and writes the step's VTK pieces and index files);
// - a hung job (SIGSTOP on every process of it) with cfd_timeout = 4 s: fmi2Error naming the
//   timeout within cfd_timeout + 5 s; no process of the job is left;
// - a bad cfd_server, a bad cfd_mpirun and a server that is not one give fmi2Error naming them;
// - a malformed modal file (read by the job) gives fmi2Error naming its file and line;
// - the host process killed without freeing the instance: the job ends by itself.
// The coupled comparison of cfd_ranks = 2 with cfd_ranks = 1 is
// tests/integration/test_cfd_job_ranks.cpp.
#include "fmu_testing.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

using ff::master::FmuCallError;
using ff::master::FmuInstance;
using ff::master::ImportedFmu;

namespace {

const ImportedFmu& flow() {
  static const ImportedFmu fmu(ff::testing::fmu_path("Flow"));
  return fmu;
}

constexpr double kStep = 2e-5;  // s

void set3(FmuInstance& inst, const std::string& base, double x, double y, double z) {
  inst.set_real(base + "[1]", x);
  inst.set_real(base + "[2]", y);
  inst.set_real(base + "[3]", z);
}

std::vector<double> loads(FmuInstance& inst) {
  std::vector<double> v;
  for (const char* base : {"F_B", "M_B"})
    for (int i = 1; i <= 3; ++i) v.push_back(inst.get_real(ff::testing::element(base, i)));
  return v;
}

void setup(FmuInstance& inst, int ranks, double timeout = 120.0) {
  inst.set_integer(inst.vr("model"), 3);
  inst.set_real("x_cg", 0.07);
  inst.set_integer(inst.vr("cfd_order"), 1);
  inst.set_integer(inst.vr("cfd_steady_iterations"), 20);
  inst.set_integer(inst.vr("cfd_inner_iterations"), 5);
  inst.set_integer(inst.vr("cfd_threads"), 1);
  inst.set_integer(inst.vr("cfd_ranks"), ranks);
  inst.set_real("cfd_timeout", timeout);
  set3(inst, "r_I", 0.0, 0.0, -1000.0);
  set3(inst, "v_B", 1000.0, 5.0, 17.455);
  set3(inst, "omega_B", 20.0, 3.0, -2.0);
}

// /proc/<pid>/stat: parent pid and state ('Z' zombie); false when the process is gone.
bool stat_of(pid_t pid, pid_t& parent, char& state) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(in, text)) return false;
  std::istringstream rest(text.substr(text.rfind(')') + 2));
  long long ppid = 0;
  rest >> state >> ppid;
  parent = static_cast<pid_t>(ppid);
  return true;
}

bool alive(pid_t pid) {
  pid_t parent = 0;
  char state = 0;
  return stat_of(pid, parent, state) && state != 'Z' && state != 'X';
}

// The job's processes: the launcher (a child of this process) first, then its descendants.
std::vector<pid_t> job_processes() {
  std::vector<std::pair<pid_t, pid_t>> all;  // pid, parent
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    pid_t parent = 0;
    char state = 0;
    const auto pid = static_cast<pid_t>(std::stol(name));
    if (stat_of(pid, parent, state) && state != 'Z') all.emplace_back(pid, parent);
  }
  std::vector<pid_t> job{};
  for (const auto& [pid, parent] : all)
    if (parent == ::getpid()) job.push_back(pid);
  for (std::size_t k = 0; k < job.size(); ++k)
    for (const auto& [pid, parent] : all)
      if (parent == job[k]) job.push_back(pid);
  return job;
}

bool all_gone(const std::vector<pid_t>& pids, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (;;) {
    bool any = false;
    for (pid_t p : pids) any = any || alive(p);
    if (!any) return true;
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

// fmi2DoStep from t over kStep: its status and wall time (s).
std::pair<fmi2Status, double> timed_step(FmuInstance& inst, double t) {
  const auto t0 = std::chrono::steady_clock::now();
  fmi2Status status = fmi2OK;
  try {
    inst.do_step(t, kStep);
  } catch (const FmuCallError& e) {
    status = e.status();
  }
  return {status, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
}

std::string messages(const ff::testing::LogCapture& log) {
  std::string all;
  for (const auto& e : log.entries()) all += e.message + "\n";
  return all;
}

TEST(FlowCfdJob, StateThroughTheJobRepeatsStepsBitForBit) {
  FmuInstance inst(flow(), "cfd2");
  setup(inst, 2);
  ff::testing::initialize(inst);
  ASSERT_EQ(job_processes().size(), 3u) << "mpirun and two ranks";
  ASSERT_EQ(inst.do_step(0.0, kStep), fmi2OK);
  const std::vector<double> first = loads(inst);
  fmi2FMUstate s = inst.get_state();
  const std::vector<char> bytes = inst.serialize_state(s);
  std::printf("job state: %zu bytes (two ranks)\n", bytes.size());
  std::vector<std::vector<double>> steps;
  for (int k = 1; k <= 2; ++k) {
    ASSERT_EQ(inst.do_step(k * kStep, kStep), fmi2OK);
    steps.push_back(loads(inst));
  }
  auto replay = [&](const char* what) {
    EXPECT_EQ(loads(inst), first) << what << ": the restored outputs";
    for (int k = 1; k <= 2; ++k) {
      ASSERT_EQ(inst.do_step(k * kStep, kStep), fmi2OK);
      EXPECT_EQ(loads(inst), steps[static_cast<std::size_t>(k - 1)]) << what << " step " << k;
    }
  };
  inst.set_state(s);
  replay("get/set state");
  fmi2FMUstate d = inst.deserialize_state(bytes);
  inst.set_state(d);
  replay("serialized state");
  inst.free_state(d);
  inst.free_state(s);
}

TEST(FlowCfdJob, GeneralisedForcesAreSummedOverTheRanks) {
  // Two rigid translations (z, then y) on nodes at the nose and beyond the base: Q_1 = F_B[3],
  // Q_2 = F_B[2], whichever rank holds which wall face; the job reads the file on every rank.
  const std::filesystem::path file = std::filesystem::current_path() / "job_translations.modal";
  std::ofstream(file) << "flexflight-modal 1\ntitle rigid translations\nnodes 2\nmodes 2\n"
                         "node 1 0\nnode 2 0.2\nmode 1 frequency 1 kind other\n1 0 0 1 0 0 0\n"
                         "2 0 0 1 0 0 0\nmode 2 frequency 1 kind other\n1 0 1 0 0 0 0\n"
                         "2 0 1 0 0 0 0\n";
  FmuInstance inst(flow(), "cfd_modal");
  setup(inst, 2);
  inst.set_string(inst.vr("modal_file"), file.string());
  inst.set_integer(inst.vr("n_modes"), 2);
  inst.set_real("modal.q[1]", 1e-5);
  inst.set_real("modal.qdot[1]", 0.5);
  ff::testing::initialize(inst);
  for (int k = 0; k < 2; ++k) {
    ASSERT_EQ(inst.do_step(k * kStep, kStep), fmi2OK);
    const std::vector<double> v = loads(inst);
    const double F = std::hypot(v[0], v[1], v[2]);
    const double q1 = inst.get_real("modal.Q[1]"), q2 = inst.get_real("modal.Q[2]");
    std::printf("step %d: F_B = (%.6f %.6f %.6f) N, Q = (%.6f %.6f)\n", k + 1, v[0], v[1], v[2], q1,
                q2);
    EXPECT_GT(F, 0.0);
    EXPECT_NEAR(q1, v[2], 1e-12 * F);
    EXPECT_NEAR(q2, v[1], 1e-12 * F);
  }
}

TEST(FlowCfdJob, TwoInstancesHaveAJobEach) {
  FmuInstance a(flow(), "cfd_a"), b(flow(), "cfd_b");
  setup(a, 2);
  setup(b, 2);
  ff::testing::initialize(a);
  ff::testing::initialize(b);
  EXPECT_EQ(job_processes().size(), 6u) << "two launchers with two ranks each";
  ASSERT_EQ(a.do_step(0.0, kStep), fmi2OK);
  ASSERT_EQ(b.do_step(0.0, kStep), fmi2OK);
  EXPECT_EQ(loads(a), loads(b));  // the same case, independent jobs
}

TEST(FlowCfdJob, KilledJobGivesErrorNamingIt) {
  ff::testing::LogCapture log;
  std::vector<pid_t> job;
  {
    FmuInstance inst(flow(), "cfd_killed", log.sink());
    setup(inst, 2);
    ff::testing::initialize(inst);
    ASSERT_EQ(inst.do_step(0.0, kStep), fmi2OK);
    job = job_processes();
    ASSERT_EQ(job.size(), 3u);
    ASSERT_EQ(::kill(-job[0], SIGKILL), 0);  // the launcher's process group: mpirun alone
    // Until the launcher has died (a zombie: this process, which hosts the FMU, reaps it).
    for (int k = 0; k < 250 && alive(job[0]); ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_FALSE(alive(job[0]));
    const auto [status, seconds] = timed_step(inst, kStep);
    std::printf("killed job: fmi2Error after %.2f s: %s", seconds, messages(log).c_str());
    EXPECT_EQ(status, fmi2Error);
    EXPECT_LT(seconds, 30.0);
    EXPECT_TRUE(log.contains("CFD job (")) << messages(log);
    EXPECT_TRUE(log.contains("killed by signal 9")) << messages(log);
    // Every later call says the same, at once.
    EXPECT_THROW(inst.do_step(kStep, kStep), FmuCallError);
  }
  EXPECT_TRUE(all_gone(job, 5.0)) << "a process of the killed job is left";
}

TEST(FlowCfdJob, RankKilledDuringAStepGivesError) {
  ff::testing::LogCapture log;
  std::vector<pid_t> job;
  FmuInstance inst(flow(), "cfd_rank_killed", log.sink());
  setup(inst, 2);
  inst.set_integer(inst.vr("cfd_inner_iterations"), 20000);  // a step of minutes
  ff::testing::initialize(inst);
  job = job_processes();
  ASSERT_EQ(job.size(), 3u);
  std::chrono::steady_clock::time_point killed;
  std::thread killer([&] {
    std::this_thread::sleep_for(std::chrono::seconds(1));
    killed = std::chrono::steady_clock::now();
    ::kill(job[2], SIGKILL);  // one rank, inside the step
  });
  fmi2Status status = fmi2OK;
  try {
    inst.do_step(0.0, kStep);
  } catch (const FmuCallError& e) {
    status = e.status();
  }
  const auto end = std::chrono::steady_clock::now();
  killer.join();
  const double seconds = std::chrono::duration<double>(end - killed).count();
  std::printf("rank killed: fmi2Error %.2f s after the kill: %s", seconds, messages(log).c_str());
  EXPECT_EQ(status, fmi2Error);
  EXPECT_LT(seconds, 30.0);
  EXPECT_TRUE(log.contains("CFD job (")) << messages(log);
  EXPECT_TRUE(log.contains("during the request 'step'")) << messages(log);
  EXPECT_TRUE(all_gone(job, 1.0)) << "a process of the job is left";
}

TEST(FlowCfdJob, RefusedRestoreLeavesTheJobUp) {
  std::vector<char> in_process;
  {
    FmuInstance one(flow(), "cfd1");
    setup(one, 1);
    ff::testing::initialize(one);
    fmi2FMUstate s = one.get_state();
    in_process = one.serialize_state(s);
    one.free_state(s);
  }
  ff::testing::LogCapture log;
  FmuInstance inst(flow(), "cfd2", log.sink());
  setup(inst, 2);
  // Relative: inside the working folder, which the job shares with this process.
  const std::filesystem::path vtk = "cfd_job_vtk_" + std::to_string(::getpid());
  inst.set_integer(inst.vr("vtk_every"), 1);
  inst.set_string(inst.vr("vtk_prefix"), vtk.string());
  ff::testing::initialize(inst);
  fmi2FMUstate d = inst.deserialize_state(in_process);
  EXPECT_THROW(inst.set_state(d), FmuCallError);
  std::printf("refused: %s", messages(log).c_str());
  EXPECT_TRUE(log.contains("not the FMU state of a CFD job")) << messages(log);
  inst.free_state(d);
  EXPECT_EQ(inst.do_step(0.0, kStep), fmi2OK);  // the job answers still
  // A state of this two-rank job into a job of three ranks: refused by name.
  fmi2FMUstate two = inst.get_state();
  const std::vector<char> two_ranks = inst.serialize_state(two);
  inst.free_state(two);
  {
    ff::testing::LogCapture log3;
    FmuInstance three(flow(), "cfd3", log3.sink());
    setup(three, 3);
    ff::testing::initialize(three);
    fmi2FMUstate s3 = three.deserialize_state(two_ranks);
    EXPECT_THROW(three.set_state(s3), FmuCallError);
    three.free_state(s3);
    EXPECT_TRUE(log3.contains("saved by a job of 2 ranks; this job has 3")) << messages(log3);
  }
  // ... and wrote the step's fields: every rank its pieces, rank 0 the index files.
  for (const char* f : {"_1.pvtu", "_1_surface.pvtp", "_1_0.vtu", "_1_1.vtu"}) {
    const std::filesystem::path file = vtk.string() + f;
    EXPECT_TRUE(std::filesystem::exists(file)) << file;
    std::filesystem::remove(file);
  }
  for (const char* f : {"_1_0_surface.vtp", "_1_1_surface.vtp"})
    std::filesystem::remove(vtk.string() + f);
}

TEST(FlowCfdJob, HungJobTimesOutAndIsCleanedUp) {
  constexpr double kTimeout = 4.0;  // s
  ff::testing::LogCapture log;
  FmuInstance inst(flow(), "cfd_hung", log.sink());
  setup(inst, 2, kTimeout);
  // No steady solve: start-up and the first step stay well inside the short timeout on a
  // loaded machine.
  inst.set_integer(inst.vr("cfd_steady_iterations"), 0);
  ff::testing::initialize(inst);
  ASSERT_EQ(inst.do_step(0.0, kStep), fmi2OK);
  const std::vector<pid_t> job = job_processes();
  ASSERT_EQ(job.size(), 3u);
  for (pid_t p : job) ASSERT_EQ(::kill(p, SIGSTOP), 0);
  const auto [status, seconds] = timed_step(inst, kStep);
  std::printf("hung job: fmi2Error after %.2f s (cfd_timeout %.0f s): %s", seconds, kTimeout,
              messages(log).c_str());
  EXPECT_EQ(status, fmi2Error);
  EXPECT_GT(seconds, kTimeout - 0.5);
  EXPECT_LT(seconds, kTimeout + 5.0);
  EXPECT_TRUE(log.contains("within cfd_timeout = 4 s")) << messages(log);
  // Cleaned up while the instance still lives.
  EXPECT_TRUE(all_gone(job, 1.0)) << "a process of the hung job is left";
  EXPECT_TRUE(job_processes().empty());
}

// Initialization mode entered and left: fmi2OK, or the status of the call that failed.
fmi2Status initialization_status(FmuInstance& inst) {
  inst.setup_experiment(0.0);
  try {
    inst.enter_initialization_mode();
    inst.exit_initialization_mode();
  } catch (const FmuCallError& e) {
    return e.status();
  }
  return fmi2OK;
}

std::string refused(const std::string& name, const std::string& value) {
  ff::testing::LogCapture log;
  FmuInstance inst(flow(), "cfd_bad", log.sink());
  setup(inst, 2, 30.0);
  inst.set_string(inst.vr(name), value);
  const fmi2Status status = initialization_status(inst);
  EXPECT_EQ(status, fmi2Error) << name << " = " << value;
  EXPECT_TRUE(job_processes().empty());
  return messages(log);
}

TEST(FlowCfdJob, BadServerOrLauncherIsNamed) {
  std::string m = refused("cfd_server", "/nonexistent/flexflight-cfd");
  EXPECT_NE(m.find("cfd_server = '/nonexistent/flexflight-cfd': no executable file there"),
            std::string::npos)
      << m;
  m = refused("cfd_mpirun", "no-such-mpirun");
  EXPECT_NE(m.find("cfd_mpirun = 'no-such-mpirun': no executable of that name on PATH"),
            std::string::npos)
      << m;
  // A program that is no CFD server: the launcher ends before anything connects.
  m = refused("cfd_server", "/bin/false");
  std::printf("not a server: %s", m.c_str());
  EXPECT_NE(m.find("before it connected"), std::string::npos) << m;
}

// The server reads the modal file itself: a malformed one comes back as an error reply that
// names the file and line, and the job is ended.
TEST(FlowCfdJob, MalformedModalFileOnTheServerIsNamed) {
  const std::filesystem::path file = std::filesystem::current_path() / "job_bad.modal";
  std::ofstream(file) << "flexflight-modal 1\ntitle bad\nnodes 2\nmodes 1\nnode 1 0\n"
                         "node 2 zero\n";
  ff::testing::LogCapture log;
  FmuInstance inst(flow(), "cfd_bad_modal", log.sink());
  setup(inst, 2, 30.0);
  inst.set_string(inst.vr("modal_file"), file.string());
  inst.set_integer(inst.vr("n_modes"), 1);
  const fmi2Status status = initialization_status(inst);
  const std::string m = messages(log);
  std::printf("malformed modal file: %s", m.c_str());
  EXPECT_EQ(status, fmi2Error);
  EXPECT_NE(m.find("job_bad.modal:6"), std::string::npos) << m;
}

// The process hosting the FMU dies (SIGKILL: no fmi2FreeInstance): the job sees its socket
// close and ends by itself, leaving no process behind.
TEST(FlowCfdJob, HostProcessDeathEndsTheJob) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t host = ::fork();
  ASSERT_GE(host, 0);
  if (host == 0) {  // the host: start a job, tell its processes, wait to be killed
    ::close(fds[0]);
    try {
      FmuInstance inst(flow(), "cfd_host");
      setup(inst, 2);
      ff::testing::initialize(inst);
      const std::vector<pid_t> job = job_processes();
      const auto n = static_cast<int>(job.size());
      if (::write(fds[1], &n, sizeof n) != sizeof n ||
          ::write(fds[1], job.data(), job.size() * sizeof(pid_t)) < 0)
        ::_exit(2);
      for (;;) ::pause();
    } catch (...) {
      ::_exit(3);
    }
  }
  ::close(fds[1]);
  int n = 0;
  ASSERT_EQ(::read(fds[0], &n, sizeof n), static_cast<ssize_t>(sizeof n)) << "the host failed";
  std::vector<pid_t> job(static_cast<std::size_t>(n));
  ASSERT_EQ(::read(fds[0], job.data(), job.size() * sizeof(pid_t)),
            static_cast<ssize_t>(job.size() * sizeof(pid_t)));
  ::close(fds[0]);
  ASSERT_EQ(job.size(), 3u) << "mpirun and two ranks";
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(::kill(host, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(host, &status, 0), host);
  const bool gone = all_gone(job, 30.0);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("host killed: the job's %zu processes %s after %.2f s\n", job.size(),
              gone ? "ended" : "still there", seconds);
  EXPECT_TRUE(gone);
  if (!gone)
    for (pid_t p : job) ::kill(p, SIGKILL);
}

}  // namespace
