// flexflight-fuzz: seeded random fmi2 call sequences against one FMU, each
// sequence in a forked child (crash = killed by a signal, hang = its alarm
// fired). Prints the counts; exits 1 on any crash, hang or oracle violation
// (call_sequence.hpp), 2 on bad arguments.
//
//   flexflight-fuzz FMU --sequences N [--seed S] [--calls K] [--alarm SECONDS] [--allow-cfd]
//                       [--quiet] [--from I] [--trace] [--jobs N]   (replay sequence I: --from I
//                       --sequences 1)
#include "call_sequence.hpp"

#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace {

// SIGINT/SIGTERM: start no more sequences, report what ran.
volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_stop(int) { g_stop = 1; }

constexpr int kMaxJobs = 16;

struct Shared {
  ff::fuzz::Tally tally;  // the sums over the completed sequences
  char report[kMaxJobs][4096];
};

// A child's counts into the shared sums (children may run side by side).
void add_to(ff::fuzz::Tally& sum, const ff::fuzz::Tally& t) {
  auto add = [](std::uint64_t& to, std::uint64_t x) {
    __atomic_add_fetch(&to, x, __ATOMIC_RELAXED);
  };
  add(sum.sequences, t.sequences);
  add(sum.calls, t.calls);
  add(sum.ok, t.ok);
  add(sum.refused, t.refused);
  add(sum.fatal, t.fatal);
  add(sum.steps_ok, t.steps_ok);
  add(sum.restores_refused, t.restores_refused);
  add(sum.ok_where_error_required, t.ok_where_error_required);
  add(sum.partial_restores, t.partial_restores);
  add(sum.non_finite_outputs, t.non_finite_outputs);
}

struct Options {
  std::string fmu;
  long sequences = 1000;
  std::uint64_t seed = 1;
  ff::fuzz::FuzzOptions fuzz;
  unsigned alarm_s = 60;
  bool quiet = false;
  long first = 0;      // --from: the index of the first sequence (to replay one)
  bool trace = false;  // print every call of every sequence
  int jobs = 1;        // children at a time
};

std::uint64_t seed_of(const Options& o, long i) {
  return o.seed * 1'000'003ULL + static_cast<std::uint64_t>(i);
}

int usage(const char* msg) {
  std::fprintf(
      stderr,
      "flexflight-fuzz: %s\nusage: flexflight-fuzz FMU --sequences N [--seed S] "
      "[--calls K] [--alarm SECONDS] [--allow-cfd] [--quiet] [--from I] [--trace] [--jobs N]\n",
      msg);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--sequences")
        o.sequences = std::stol(value());
      else if (a == "--seed")
        o.seed = std::stoull(value());
      else if (a == "--calls")
        o.fuzz.max_calls = std::stoi(value());
      else if (a == "--alarm")
        o.alarm_s = static_cast<unsigned>(std::stoul(value()));
      else if (a == "--allow-cfd")
        o.fuzz.allow_cfd = true;
      else if (a == "--quiet")
        o.quiet = true;
      else if (a == "--from")
        o.first = std::stol(value());
      else if (a == "--trace")
        o.trace = true;
      else if (a == "--jobs")
        o.jobs = std::stoi(value());
      else if (!a.empty() && a[0] == '-')
        throw std::invalid_argument("unknown option " + a);
      else
        o.fmu = a;
    }
    if (o.fmu.empty()) throw std::invalid_argument("no FMU given");
    if (o.sequences < 1 || o.fuzz.max_calls < 1 || o.alarm_s < 1)
      throw std::invalid_argument("--sequences, --calls and --alarm must be >= 1");
    if (o.jobs < 1 || o.jobs > kMaxJobs)
      throw std::invalid_argument("--jobs must be in 1.." + std::to_string(kMaxJobs));
  } catch (const std::exception& e) {
    return usage(e.what());
  }

  try {
    const ff::master::ImportedFmu fmu(o.fmu);  // unpacked and loaded once, before the forks
    void* mem =
        mmap(nullptr, sizeof(Shared), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (mem == MAP_FAILED) throw std::runtime_error("mmap failed");
    auto* shared = new (mem) Shared{};
    long crashes = 0, hangs = 0, violations = 0, slow = 0, slowest_index = 0;
    double slowest = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    struct Running {
      pid_t pid = 0;
      long index = 0;
      std::chrono::steady_clock::time_point start;
    };
    std::vector<Running> slots(static_cast<std::size_t>(o.jobs));
    auto finish = [&](std::size_t k, int status) {
      const Running& r = slots[k];
      const double took =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count();
      if (took > slowest) slowest = took, slowest_index = r.index;
      if (took > 1.0) ++slow;
      std::string what;
      if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM)
        ++hangs, what = "hang (alarm)";
      else if (WIFSIGNALED(status))
        ++crashes, what = std::string("crash: ") + strsignal(WTERMSIG(status));
      else if (WEXITSTATUS(status) == 3)
        ++violations, what = shared->report[k];
      else if (WEXITSTATUS(status) != 0)
        ++crashes, what = "exit code " + std::to_string(WEXITSTATUS(status));
      if (!what.empty())
        std::printf("sequence %ld (seed %llu): %s\n", r.index,
                    static_cast<unsigned long long>(seed_of(o, r.index)), what.c_str());
      slots[k].pid = 0;
    };
    auto wait_one = [&] {
      int status = 0;
      const pid_t pid = waitpid(-1, &status, 0);
      if (pid < 0) return;
      for (std::size_t k = 0; k < slots.size(); ++k)
        if (slots[k].pid == pid) finish(k, status);
    };
    std::signal(SIGINT, on_stop);
    std::signal(SIGTERM, on_stop);
    long launched = 0;
    for (long i = o.first; i < o.first + o.sequences && g_stop == 0; ++i, ++launched) {
      std::size_t k = 0;
      for (;;) {  // a free slot, waiting for a child to end when there is none
        while (k < slots.size() && slots[k].pid != 0) ++k;
        if (k < slots.size()) break;
        wait_one();
        k = 0;
      }
      std::fflush(nullptr);
      slots[k].start = std::chrono::steady_clock::now();
      slots[k].index = i;
      const pid_t pid = fork();
      if (pid < 0) throw std::runtime_error("fork failed");
      if (pid == 0) {
        std::signal(SIGINT, SIG_DFL);
        std::signal(SIGTERM, SIG_DFL);
        alarm(o.alarm_s);
        int code = 0;
        ff::fuzz::Tally local;
        {
          ff::fuzz::CallSequence sequence(fmu, seed_of(o, i), o.fuzz, local);
          const std::string report = sequence.run();
          if (o.trace)
            for (const auto& line : sequence.calls()) std::fprintf(stderr, "  %s\n", line.c_str());
          if (!report.empty()) {
            std::snprintf(shared->report[k], sizeof shared->report[k], "%s", report.c_str());
            code = 3;
          }
        }
        add_to(shared->tally, local);
        _exit(code);
      }
      slots[k].pid = pid;
      if (!o.quiet && (i + 1 - o.first) % 2000 == 0)
        std::printf("... %ld sequences, %.0f s\n", i + 1 - o.first,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    while (std::any_of(slots.begin(), slots.end(), [](const Running& r) { return r.pid != 0; }))
      wait_one();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto& t = shared->tally;
    std::printf(
        "%s: %ld sequences (%llu completed), %llu calls (%llu fmi2OK, %llu refused, %llu fatal), "
        "%llu steps, %llu refused restores, in %.1f s (slowest sequence %ld: %.2f s; %ld over 1 "
        "s)\n"
        "  crashes %ld, hangs %ld, fmi2OK where an error is required %llu, partial restores "
        "%llu, non-finite outputs %llu\n",
        fmu.description().model_name.c_str(), launched,
        static_cast<unsigned long long>(t.sequences), static_cast<unsigned long long>(t.calls),
        static_cast<unsigned long long>(t.ok), static_cast<unsigned long long>(t.refused),
        static_cast<unsigned long long>(t.fatal), static_cast<unsigned long long>(t.steps_ok),
        static_cast<unsigned long long>(t.restores_refused), seconds, slowest_index, slowest, slow,
        crashes, hangs, static_cast<unsigned long long>(t.ok_where_error_required),
        static_cast<unsigned long long>(t.partial_restores),
        static_cast<unsigned long long>(t.non_finite_outputs));
    if (g_stop != 0)
      std::printf("  stopped by a signal after %ld of %ld sequences\n", launched, o.sequences);
    munmap(mem, sizeof(Shared));
    return crashes + hangs + violations == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flexflight-fuzz: %s\n", e.what());
    return 1;
  }
}
