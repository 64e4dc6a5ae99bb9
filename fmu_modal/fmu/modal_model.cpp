#include "modal_model.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ff::modal {

namespace {
md::BaseUnit per_second() {
  md::BaseUnit b;
  b.s = -1;
  return b;
}
std::string element(const char* base, std::size_t i) {
  return std::string(base) + "[" + std::to_string(i + 1) + "]";
}
}  // namespace

ModalModel::ModalModel(const fmi::ModelContext& context) : Model(context) {
  damping_ratio_.fill(0.02);
  auto& t = variables();
  t.add_unit({"Hz", per_second(), {}});
  t.string("modal_file", modal_file_,
           "modal data file (fmu_modal/README.md); relative paths resolve in resources/ first")
      .parameter();
  t.integer("n_modes", n_modes_, "modes used, the first n_modes of the file; the rest stay 0")
      .parameter()
      .min(0)
      .max(static_cast<double>(N));
  t.boolean("static", static_,
            "true: quasi-static q = K^-1 Q (the paper's Eq. 13); false: M q'' + C q' + K q = Q")
      .parameter();
  t.boolean("file_damping", file_damping_,
            "true: damping ratios from the modal data file; false: from damping_ratio")
      .parameter();
  t.real_array("damping_ratio", damping_ratio_, "modal damping ratios zeta (file_damping false)")
      .parameter()
      .min(0.0);
  t.real_array("q0", q0_, "initial modal coordinates (dynamic case)").parameter();
  t.real_array("qdot0", qdot0_, "initial modal rates (dynamic case)").parameter();
  t.real_array("frequency", frequency_, "natural frequencies of the modes used (0 beyond n_modes)")
      .calculated_parameter()
      .unit("Hz")
      .depends_on({"modal_file", "n_modes"});
  t.real_array("modal.Q", Q_, "generalised forces Q_i = sum over the surface of p Phi_i . dS")
      .input();
  t.real_array("modal.q", q_, "modal coordinates (displacement w = sum Phi_i q_i)")
      .output()
      .depends_on({"modal.Q", "static", "n_modes", "modal_file", "q0"});
  t.real_array("modal.qdot", qdot_, "modal rates dq/dt")
      .output()
      .depends_on({"modal.Q", "static", "n_modes", "modal_file", "qdot0"});
  const auto vrs = t.value_references("modal.Q");
  for (std::size_t i = 0; i < N; ++i) vr_Q_[i] = vrs.at(i);
}

fmi::ModelInfo ModalModel::info() const {
  fmi::ModelInfo i;
  i.model_name = "Modal";
  i.model_identifier = "Modal";
  i.description =
      "Modal structural dynamics M q'' + C q' + K q = Q or K q = Q from a modal data file "
      "(default: the AIM-7-like beam, 16 modes)";
  i.version = "1.0";
  i.capabilities.can_handle_variable_communication_step_size = true;
  i.capabilities.can_interpolate_inputs = true;
  i.capabilities.can_get_and_set_fmu_state = true;
  i.capabilities.can_serialize_fmu_state = true;
  i.default_experiment = {0.0, 1.0, std::nullopt, 1e-3};
  return i;
}

ModalModel::Key ModalModel::key() const {
  return {modal_file_, n_modes_, file_damping_, damping_ratio_};
}

void ModalModel::configure() {
  const Key k = key();
  if (loaded_ && *loaded_ == k) return;
  oscillators_.clear();
  loaded_.reset();
  frequency_.fill(0.0);
  if (n_modes_ < 0 || n_modes_ > static_cast<int>(N))
    throw std::invalid_argument("n_modes = " + std::to_string(n_modes_) + " is outside 0.." +
                                std::to_string(N));
  const auto n = static_cast<std::size_t>(n_modes_);
  std::vector<ModalOscillator> osc;
  if (n > 0) {
    const std::filesystem::path path = context().resolve(modal_file_);
    const ModalData data = read_modal_data(path);
    if (data.modes.size() < n)
      throw std::invalid_argument("n_modes = " + std::to_string(n) + " but modal_file " +
                                  path.string() + " has " + std::to_string(data.modes.size()) +
                                  " modes");
    for (std::size_t i = 0; i < n; ++i) {
      const Mode& m = data.modes[i];
      const double zeta = file_damping_ ? m.damping_ratio : damping_ratio_[i];
      if (!(zeta >= 0) || !std::isfinite(zeta))
        throw std::invalid_argument(element("damping_ratio", i) + " must be >= 0");
      osc.emplace_back(m.omega(), zeta, m.generalized_mass);
      frequency_[i] = m.frequency_hz;
    }
  }
  oscillators_ = std::move(osc);
  loaded_ = k;
}

void ModalModel::check_inputs() const {
  for (std::size_t i = 0; i < N; ++i) {
    if (!std::isfinite(Q_[i]))
      throw std::invalid_argument("input " + element("modal.Q", i) + " is not finite");
    if (!std::isfinite(input_derivative(vr_Q_[i], 1)))
      throw std::invalid_argument("der(" + element("modal.Q", i) + ") is not finite");
  }
}

void ModalModel::update_static(double h) {
  for (std::size_t i = 0; i < N; ++i) {
    if (i >= active()) {
      q_[i] = qdot_[i] = 0.0;
      continue;
    }
    const double Q_dot = input_derivative(vr_Q_[i], 1);
    q_[i] = oscillators_[i].static_response(Q_[i] + Q_dot * h);
    qdot_[i] = oscillators_[i].static_response(Q_dot);
  }
}

void ModalModel::enter_initialization() { in_initialization_ = true; }

void ModalModel::exit_initialization() {
  configure();
  for (std::size_t i = 0; i < N; ++i) {
    if (!std::isfinite(q0_[i])) throw std::invalid_argument(element("q0", i) + " is not finite");
    if (!std::isfinite(qdot0_[i]))
      throw std::invalid_argument(element("qdot0", i) + " is not finite");
  }
  check_inputs();
  in_initialization_ = false;
  compute_outputs();
  std::ostringstream msg;
  msg << "Modal: " << active() << " modes from " << modal_file_ << ", "
      << (static_ ? "static (q = K^-1 Q)" : "dynamic (exact for piecewise-linear Q)");
  if (active() > 0) msg << ", first " << frequency_[0] << " Hz";
  logger().info(msg.str());
}

void ModalModel::compute_outputs() {
  if (in_initialization_) {
    // Parameters may change until exitInitializationMode: follow them; a bad
    // file is reported by exitInitializationMode.
    try {
      configure();
    } catch (const std::exception&) {
      oscillators_.clear();
      loaded_.reset();
    }
    if (!static_) {
      for (std::size_t i = 0; i < N; ++i) {
        q_[i] = i < active() ? q0_[i] : 0.0;
        qdot_[i] = i < active() ? qdot0_[i] : 0.0;
      }
      return;
    }
  }
  if (static_) update_static(0.0);  // direct feedthrough; dynamic outputs are state
}

void ModalModel::do_step(double /*t*/, double h) {
  configure();
  check_inputs();
  if (static_) {
    update_static(h);
    return;
  }
  for (std::size_t i = 0; i < active(); ++i) {
    const ModalState next =
        oscillators_[i].step({q_[i], qdot_[i]}, Q_[i], input_derivative(vr_Q_[i], 1), h);
    q_[i] = next.q;
    qdot_[i] = next.qdot;
  }
}

void ModalModel::save_state(md::ByteWriter& out) const {
  out.put(in_initialization_);
  // Configured from exactly these parameters (in initialization mode they may
  // have changed since the last configure()).
  out.put(loaded_.has_value() && *loaded_ == key());
}

void ModalModel::restore_state(md::ByteReader& in) {
  const bool in_initialization = in.get<bool>();
  const bool configured = in.get<bool>();
  // The layer has restored the parameters: rebuild from them if they differ,
  // or stay unconfigured as the saved instance was (so that putting back a
  // state saved before initialization cannot fail on its parameters).
  if (configured) {
    configure();
  } else {
    oscillators_.clear();
    loaded_.reset();
  }
  in_initialization_ = in_initialization;
}

}  // namespace ff::modal

FF_FMI2_MODEL(ff::modal::ModalModel)
