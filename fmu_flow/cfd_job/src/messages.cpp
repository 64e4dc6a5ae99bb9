#include <flexflight/cfd_job/messages.hpp>

#include <flexflight/cfd/state_io.hpp>

#include <stdexcept>

namespace ff::cfd_job {
namespace {

using cfd::StateReader;
using cfd::StateWriter;

constexpr std::uint64_t kStateMagic = 0x3154534A43464646;  // "FFFCJST1"

void put_string(StateWriter& w, const std::string& s) {
  w.put_vector(std::vector<char>(s.begin(), s.end()));
}
std::string get_string(StateReader& r) {
  std::vector<char> v;
  r.get_vector(v);
  return {v.begin(), v.end()};
}

void put_vector(StateWriter& w, const Eigen::VectorXd& v) {
  w.put_vector(std::vector<double>(v.data(), v.data() + v.size()));
}
Eigen::VectorXd get_eigen(StateReader& r) {
  std::vector<double> v;
  r.get_vector(v);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Message make(MessageType type, StateWriter& w) { return {type, std::move(w.bytes())}; }

void expect(const Message& m, MessageType type) {
  if (m.type != type)
    throw ChannelError("expected message '" + message_name(type) + "', got '" +
                       message_name(m.type) + "'");
}

// Runs read on the payload; any error or a payload not used up names the message.
template <class F>
auto decode(const Message& m, F&& read) {
  try {
    StateReader r(m.payload);
    auto value = read(r);
    if (!r.at_end()) throw std::runtime_error("bytes left over (another layout)");
    return value;
  } catch (const ChannelError&) {
    throw;
  } catch (const std::exception& e) {
    throw ChannelError("malformed payload of message '" + message_name(m.type) + "' (" +
                       std::to_string(m.payload.size()) + " bytes): " + e.what());
  }
}

void put_inputs(StateWriter& w, const flow::CfdInputs& in) {
  w.put(in.v_air_I);
  w.put(in.quat);
  w.put(in.omega_B);
  put_vector(w, in.q);
  put_vector(w, in.qdot);
  w.put(in.density);
  w.put(in.pressure);
}

void write_state(StateWriter& w, const JobState& s) {
  w.put(kStateMagic);
  w.put(static_cast<std::uint32_t>(s.ranks.size()));
  for (const auto& bytes : s.ranks) w.put_vector(bytes);
}

JobState get_state(StateReader& r) {
  if (r.get<std::uint64_t>() != kStateMagic)
    throw std::runtime_error("not the FMU state of a CFD job (cfd_ranks > 1)");
  JobState s;
  s.ranks.resize(r.get<std::uint32_t>());
  for (auto& bytes : s.ranks) r.get_vector(bytes);
  return s;
}

}  // namespace

Message init_message(const InitRequest& q) {
  StateWriter w;
  w.put(kProtocolVersion);
  put_string(w, q.mesh_file);
  w.put(q.x_cg);
  const flow::CfdSettings& s = q.settings;
  w.put(s.cfl);
  w.put(s.inner_iterations);
  w.put(s.inner_drop);
  w.put(s.inner_load_tolerance);
  w.put(s.predictor);
  w.put(s.order);
  w.put(s.viscous);
  w.put(s.krylov_vectors);
  w.put(s.krylov_cfl);
  w.put(s.steady_iterations);
  w.put(s.steady_drop);
  w.put(s.limiter_length);
  w.put(s.threads);
  w.put(s.gamma);
  w.put(s.gas_constant);
  put_string(w, q.modal_file);
  w.put(q.n_modes);
  return make(MessageType::Init, w);
}

InitRequest read_init(const Message& m) {
  expect(m, MessageType::Init);
  return decode(m, [](StateReader& r) {
    const auto version = r.get<std::uint32_t>();
    if (version != kProtocolVersion)
      throw std::runtime_error("protocol version " + std::to_string(version) +
                               ", this server speaks " + std::to_string(kProtocolVersion) +
                               " (FMU and flexflight-cfd of different builds)");
    InitRequest q;
    q.mesh_file = get_string(r);
    q.x_cg = r.get<double>();
    flow::CfdSettings& s = q.settings;
    s.cfl = r.get<double>();
    s.inner_iterations = r.get<int>();
    s.inner_drop = r.get<double>();
    s.inner_load_tolerance = r.get<double>();
    s.predictor = r.get<int>();
    s.order = r.get<int>();
    s.viscous = r.get<int>();
    s.krylov_vectors = r.get<int>();
    s.krylov_cfl = r.get<double>();
    s.steady_iterations = r.get<int>();
    s.steady_drop = r.get<double>();
    s.limiter_length = r.get<double>();
    s.threads = r.get<int>();
    s.gamma = r.get<double>();
    s.gas_constant = r.get<double>();
    q.modal_file = get_string(r);
    q.n_modes = r.get<int>();
    return q;
  });
}

Message steady_message(const flow::CfdInputs& in) {
  StateWriter w;
  put_inputs(w, in);
  w.put(0.0);
  return make(MessageType::Steady, w);
}

Message step_message(const flow::CfdInputs& in, double dt) {
  StateWriter w;
  put_inputs(w, in);
  w.put(dt);
  return make(MessageType::Step, w);
}

StepRequest read_step(const Message& m) {
  if (m.type != MessageType::Steady) expect(m, MessageType::Step);
  return decode(m, [](StateReader& r) {
    StepRequest q;
    q.inputs.v_air_I = r.get<Eigen::Vector3d>();
    q.inputs.quat = r.get<Eigen::Vector4d>();
    q.inputs.omega_B = r.get<Eigen::Vector3d>();
    q.inputs.q = get_eigen(r);
    q.inputs.qdot = get_eigen(r);
    q.inputs.density = r.get<double>();
    q.inputs.pressure = r.get<double>();
    q.dt = r.get<double>();
    return q;
  });
}

Message vtk_message(const VtkRequest& q) {
  StateWriter w;
  put_string(w, q.prefix);
  w.put(q.p_inf);
  w.put(q.q_inf);
  return make(MessageType::WriteVtk, w);
}

VtkRequest read_vtk(const Message& m) {
  expect(m, MessageType::WriteVtk);
  return decode(m, [](StateReader& r) {
    VtkRequest q;
    q.prefix = get_string(r);
    q.p_inf = r.get<double>();
    q.q_inf = r.get<double>();
    return q;
  });
}

Message loads_message(const LoadsReply& reply) {
  const flow::CfdLoads& l = reply.loads;
  StateWriter w;
  w.put(l.F_B);
  w.put(l.M_B);
  put_vector(w, l.Q);
  w.put(l.inner_iterations);
  w.put(l.residual_drop);
  w.put(l.converged);
  w.put(l.load_error);
  w.put(reply.inner);
  w.put(reply.cost);
  return make(MessageType::Loads, w);
}

LoadsReply read_loads(const Message& m) {
  expect(m, MessageType::Loads);
  return decode(m, [](StateReader& r) {
    LoadsReply reply;
    flow::CfdLoads& l = reply.loads;
    l.F_B = r.get<Eigen::Vector3d>();
    l.M_B = r.get<Eigen::Vector3d>();
    l.Q = get_eigen(r);
    l.inner_iterations = r.get<int>();
    l.residual_drop = r.get<double>();
    l.converged = r.get<bool>();
    l.load_error = r.get<double>();
    reply.inner = r.get<flow::CfdInnerStatistics>();
    reply.cost = r.get<flow::CfdStepCost>();
    return reply;
  });
}

Message cells_message(long long cells) {
  StateWriter w;
  w.put(cells);
  return make(MessageType::Cells, w);
}

long long read_cells(const Message& m) {
  expect(m, MessageType::Cells);
  return decode(m, [](StateReader& r) { return r.get<long long>(); });
}

Message state_message(MessageType type, const JobState& state) {
  StateWriter w;
  write_state(w, state);
  return make(type, w);
}

JobState read_state(const Message& m) {
  if (m.type != MessageType::Restore) expect(m, MessageType::State);
  return decode(m, [](StateReader& r) { return get_state(r); });
}

std::vector<char> state_bytes(const JobState& state) {
  StateWriter w;
  write_state(w, state);
  return std::move(w.bytes());
}

JobState state_from_bytes(const std::vector<char>& bytes) {
  return read_state(Message{MessageType::State, bytes});
}

Message error_message(const std::string& text) {
  StateWriter w;
  put_string(w, text);
  return make(MessageType::Error, w);
}

std::string read_error(const Message& m) {
  expect(m, MessageType::Error);
  return decode(m, [](StateReader& r) { return get_string(r); });
}

Message empty_message(MessageType type) { return {type, {}}; }

}  // namespace ff::cfd_job
