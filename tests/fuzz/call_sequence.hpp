// One seeded random sequence of fmi2 calls against one instance of an FMU,
// with valid and invalid arguments, and the oracle that judges each answer:
// fmi2OK where the standard requires an error, a refused fmi2SetFMUstate
// that changed the instance (partial restore), fmi2OK from doStep or
// exitInitializationMode with a non-finite Real output, any call but
// fmi2FreeInstance answering fmi2OK after fmi2Fatal.
#pragma once

#include <flexflight/master/imported_fmu.hpp>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace ff::fuzz {

// Counts of one run, kept in memory shared with the parent process (each
// sequence runs in a forked child, one at a time).
struct Tally {
  std::uint64_t sequences = 0;
  std::uint64_t calls = 0;
  std::uint64_t ok = 0;
  std::uint64_t refused = 0;  // fmi2Error, fmi2Discard, fmi2Warning
  std::uint64_t fatal = 0;
  std::uint64_t steps_ok = 0;
  std::uint64_t restores_refused = 0;
  std::uint64_t ok_where_error_required = 0;
  std::uint64_t partial_restores = 0;
  std::uint64_t non_finite_outputs = 0;
};

struct FuzzOptions {
  int max_calls = 60;
  bool allow_cfd = false;  // Flow: let `model` be 3 (cfd); seconds per call
};

class CallSequence {
 public:
  CallSequence(const master::ImportedFmu& fmu, std::uint64_t seed, const FuzzOptions& options,
               Tally& tally);
  ~CallSequence();
  CallSequence(const CallSequence&) = delete;
  CallSequence& operator=(const CallSequence&) = delete;

  // Runs the sequence; returns "" or the first violation with the calls so far.
  std::string run();
  const std::vector<std::string>& calls() const { return log_; }

 private:
  enum State : unsigned { Inst = 1, Init = 2, Step = 4, Term = 8, Err = 16, Fatal = 32 };
  struct Saved {
    void* state = nullptr;
    unsigned possible = 0;
    double time = 0.0;
    double stop = 1e300;
  };

  // One call: judged by the oracle against the states it is legal in.
  void call(const std::string& what, unsigned legal, bool must_fail, int status);
  void one_call();
  void happy_start();
  void set_values();
  void get_values();
  void do_step();
  void state_calls();
  void serialize_round_trip();
  void misc_calls();
  void check_outputs(const char* after);
  std::vector<char> snapshot();

  const md::ScalarVariable& pick(md::VarType type, bool settable_only);
  double real_value(const md::ScalarVariable& v, bool& must_fail);
  int integer_value(const md::ScalarVariable& v, bool& must_fail);
  std::string string_value(const md::ScalarVariable& v);
  bool settable(const md::ScalarVariable& v, unsigned state) const;
  unsigned settable_states(const md::ScalarVariable& v) const;
  double uniform(double a, double b) { return std::uniform_real_distribution<>(a, b)(rng_); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  std::size_t index(std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
  }

  const master::ImportedFmu& fmu_;
  const master::Fmi2Api& api_;
  FuzzOptions options_;
  Tally& tally_;
  std::mt19937_64 rng_;
  void* c_ = nullptr;  // fmi2Component
  unsigned possible_ = Inst;
  double time_ = 0.0;
  double stop_time_ = 1e300;
  std::vector<Saved> saved_;
  std::vector<std::string> log_;  // the calls so far, for a violation report
  std::string violation_;
  std::string last_message_;  // the FMU's last log message
  std::vector<const md::ScalarVariable*> by_type_[5];
};

}  // namespace ff::fuzz
