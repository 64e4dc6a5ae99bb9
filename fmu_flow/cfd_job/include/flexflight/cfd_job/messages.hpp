#pragma once
// Payloads of the CFD job's messages (channel.hpp), written with ff::cfd::StateWriter and read
// with StateReader: every decode checks that the payload is used up exactly, so a message of
// another layout is an error naming the message, not a silent misreading.
//
// Requests and their replies (any request may also get `error` with a message):
//   init(InitRequest)            -> cells(long long: cells of the whole mesh)
//   steady(CfdInputs)            -> loads(CfdLoads)
//   step(CfdInputs, dt)          -> loads(CfdLoads)
//   write_vtk(VtkRequest)        -> ok
//   save                         -> state(JobState)
//   restore(JobState)            -> loads(CfdLoads: the restored solution's)
//   quit                         -> ok (then the job ends)
#include <cstdint>
#include <string>
#include <vector>

#include <flexflight/cfd_flow/cfd_flow.hpp>
#include <flexflight/cfd_job/channel.hpp>

namespace ff::cfd_job {

/// Protocol version, checked by init (a server of another build refuses it by name).
inline constexpr std::uint32_t kProtocolVersion = 6;

struct InitRequest {
  std::string mesh_file;  ///< resolved path
  double x_cg = 0;        ///< m from the nose
  flow::CfdSettings settings;
  std::string modal_file;  ///< resolved path; empty: none (n_modes = 0)
  int n_modes = 0;
};

struct StepRequest {
  flow::CfdInputs inputs;
  double dt = 0;  ///< s (steady: unused)
};

struct VtkRequest {
  std::string prefix;
  double p_inf = 0, q_inf = 0;  ///< Pa
};

/// The answer to steady, step and restore: the loads, with the inner-iteration statistics and
/// the cost of the physical steps so far (rank 0's clocks).
struct LoadsReply {
  flow::CfdLoads loads;
  flow::CfdInnerStatistics inner;
  flow::CfdStepCost cost;
};

/// A job's FMU state: every rank's own bytes (DistributedCfdFlow::save), in rank order.
struct JobState {
  std::vector<std::vector<char>> ranks;
};

[[nodiscard]] Message init_message(const InitRequest& r);
[[nodiscard]] InitRequest read_init(const Message& m);

[[nodiscard]] Message steady_message(const flow::CfdInputs& in);
[[nodiscard]] Message step_message(const flow::CfdInputs& in, double dt);
/// steady or step.
[[nodiscard]] StepRequest read_step(const Message& m);

[[nodiscard]] Message vtk_message(const VtkRequest& r);
[[nodiscard]] VtkRequest read_vtk(const Message& m);

[[nodiscard]] Message loads_message(const LoadsReply& reply);
[[nodiscard]] LoadsReply read_loads(const Message& m);

[[nodiscard]] Message cells_message(long long cells);
[[nodiscard]] long long read_cells(const Message& m);

/// Type State (a reply) or Restore (a request) with the same layout.
[[nodiscard]] Message state_message(MessageType type, const JobState& state);
[[nodiscard]] JobState read_state(const Message& m);
/// The layout of state_message's payload, on its own (the FMU state's bytes of a job).
[[nodiscard]] std::vector<char> state_bytes(const JobState& state);
[[nodiscard]] JobState state_from_bytes(const std::vector<char>& bytes);

[[nodiscard]] Message error_message(const std::string& text);
[[nodiscard]] std::string read_error(const Message& m);

/// A request without payload (save, quit) or the reply ok.
[[nodiscard]] Message empty_message(MessageType type);

}  // namespace ff::cfd_job
