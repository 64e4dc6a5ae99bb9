#include <flexflight/master/system.hpp>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace ff::master {

Component::Component(std::string name, std::shared_ptr<const ImportedFmu> fmu, LogSink sink,
                     bool logging_on)
    : name_(std::move(name)), fmu_(std::move(fmu)) {
  instance_ = std::make_unique<FmuInstance>(*fmu_, name_, std::move(sink), logging_on);
}

std::size_t Component::add_output(const md::ScalarVariable& v, bool connected) {
  for (std::size_t i = 0; i < out_vrs.size(); ++i)
    if (out_vrs[i] == v.value_reference) {
      if (connected && i >= n_connected_)
        throw std::logic_error("connected output '" + v.name + "' added after recorded ones");
      return i;
    }
  if (connected && n_connected_ != out_vrs.size())
    throw std::logic_error("connected output '" + v.name + "' added after recorded ones");
  out_vrs.push_back(v.value_reference);
  out_names.push_back(v.name);
  out.push_back(0.0);
  out_prev.push_back(0.0);
  out_der.push_back(0.0);
  if (connected) {
    ++n_connected_;
    out_orders.push_back(1);
  }
  return out_vrs.size() - 1;
}

std::size_t Component::add_input(const md::ScalarVariable& v) {
  in_vrs.push_back(v.value_reference);
  in_orders.push_back(1);
  in.push_back(0.0);
  in_der.push_back(0.0);
  return in_vrs.size() - 1;
}

std::size_t CoupledSystem::index(const std::string& n) const {
  for (std::size_t i = 0; i < components.size(); ++i)
    if (components[i]->name() == n) return i;
  std::string known;
  for (const auto& c : components) known += (known.empty() ? "" : ", ") + c->name();
  throw std::out_of_range("system '" + name + "' has no component '" + n +
                          "' (components: " + known + ")");
}

void CoupledSystem::do_step(Component& c, double t, double h) {
  const auto t0 = std::chrono::steady_clock::now();
  const fmi2Status st = c.instance().api().fmi2DoStep(c.instance().component(), t, h, fmi2True);
  c.step_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (c.instance().check(st, "fmi2DoStep", true) == fmi2Discard) {
    std::ostringstream msg;
    msg << std::setprecision(10) << "fmi2DoStep of '" << c.name() << "' returned Discard (t = " << t
        << " s, step " << h << " s)";
    throw StepDiscarded(msg.str(), c.name());
  }
  ++c.steps;
  c.previous_step = h;
  c.time = t + h;
}

namespace {
// Reads output slots [first, last) of c; NonFiniteOutput on NaN/inf.
void read_slots(Component& c, std::size_t first, std::size_t last) {
  if (last <= first) return;
  FmuInstance& inst = c.instance();
  inst.check(inst.api().fmi2GetReal(inst.component(), c.out_vrs.data() + first, last - first,
                                    c.out.data() + first),
             "fmi2GetReal");
  for (std::size_t i = first; i < last; ++i)
    if (!std::isfinite(c.out[i])) {
      std::ostringstream msg;
      msg << "output '" << c.name() << "." << c.out_names[i] << "' is " << c.out[i];
      throw NonFiniteOutput(msg.str(), fmi2Error);
    }
}
}  // namespace

void CoupledSystem::read_outputs(Component& c) { read_slots(c, 0, c.out_vrs.size()); }
void CoupledSystem::read_connected_outputs(Component& c) {
  read_slots(c, 0, c.connected_outputs());
}
void CoupledSystem::read_recorded_outputs(Component& c) {
  read_slots(c, c.connected_outputs(), c.out_vrs.size());
}

void CoupledSystem::read_output_derivatives(Component& c) {
  const std::size_t n = c.connected_outputs();
  if (n == 0) return;
  if (c.capabilities().max_output_derivative_order >= 1) {
    FmuInstance& inst = c.instance();
    inst.check(inst.api().fmi2GetRealOutputDerivatives(inst.component(), c.out_vrs.data(), n,
                                                       c.out_orders.data(), c.out_der.data()),
               "fmi2GetRealOutputDerivatives");
    return;
  }
  for (std::size_t i = 0; i < n; ++i)
    c.out_der[i] = c.previous_step > 0 ? (c.out[i] - c.out_prev[i]) / c.previous_step : 0.0;
}

namespace {
template <class T, class Map>
T mapped(const Map& m, const T& v) {
  const auto it = m.find(v);
  return it == m.end() ? v : it->second;
}
}  // namespace

const DiscreteLink* CoupledSystem::transfer_discrete(Component& c) {
  const DiscreteLink* changed = nullptr;
  auto pass = [&](DiscreteLink& l, auto value) {
    if (changed == nullptr && !(std::holds_alternative<decltype(value)>(l.last) &&
                                std::get<decltype(value)>(l.last) == value))
      changed = &l;
    l.last = value;
    return value;
  };
  for (std::size_t li : c.discrete_links) {
    DiscreteLink& l = discrete_links[li];
    FmuInstance& from = components[l.src]->instance();
    FmuInstance& to = c.instance();
    switch (l.type) {
      case md::VarType::Integer:
      case md::VarType::Enumeration:
        to.set_integer(l.dst_vr, pass(l, mapped(l.map.integer_map, from.get_integer(l.src_vr))));
        break;
      case md::VarType::Boolean:
        to.set_boolean(l.dst_vr, pass(l, mapped(l.map.boolean_map, from.get_boolean(l.src_vr))));
        break;
      case md::VarType::String:
        to.set_string(l.dst_vr, pass(l, mapped(l.map.enumeration_map, from.get_string(l.src_vr))));
        break;
      case md::VarType::Real:
        break;
    }
  }
  return changed;
}

void CoupledSystem::write_inputs(Component& c, bool with_derivatives) {
  if (c.in_vrs.empty()) return;
  FmuInstance& inst = c.instance();
  inst.check(
      inst.api().fmi2SetReal(inst.component(), c.in_vrs.data(), c.in_vrs.size(), c.in.data()),
      "fmi2SetReal");
  if (with_derivatives)
    inst.check(
        inst.api().fmi2SetRealInputDerivatives(inst.component(), c.in_vrs.data(), c.in_vrs.size(),
                                               c.in_orders.data(), c.in_der.data()),
        "fmi2SetRealInputDerivatives");
}

SystemSnapshot::SystemSnapshot(CoupledSystem& system) : lifetime_(system.lifetime) {
  for (auto& c : system.components) components_.push_back(c.get());
  saved_.resize(components_.size());
  save();
}

SystemSnapshot::~SystemSnapshot() {
  if (lifetime_.expired()) return;  // the FMU instances freed their states
  for (std::size_t i = 0; i < saved_.size(); ++i) {
    if (saved_[i].state == nullptr) continue;
    try {
      components_[i]->instance().free_state(saved_[i].state);
    } catch (const std::exception&) {  // nothing more to do while unwinding
    }
  }
}

void SystemSnapshot::require_system(const char* what) const {
  if (lifetime_.expired())
    throw std::logic_error(std::string("SystemSnapshot::") + what +
                           ": the system of this snapshot no longer exists");
}

void SystemSnapshot::save() {
  require_system("save");
  for (std::size_t i = 0; i < saved_.size(); ++i) {
    Component& c = *components_[i];
    Saved& s = saved_[i];
    s.state = c.instance().get_state(s.state);
    s.out = c.out;
    s.out_prev = c.out_prev;
    s.out_der = c.out_der;
    s.in = c.in;
    s.in_der = c.in_der;
    s.time = c.time;
    s.previous_step = c.previous_step;
  }
}

void SystemSnapshot::restore() {
  require_system("restore");
  for (std::size_t i = 0; i < saved_.size(); ++i) {
    Component& c = *components_[i];
    const Saved& s = saved_[i];
    c.instance().set_state(s.state);
    c.out = s.out;
    c.out_prev = s.out_prev;
    c.out_der = s.out_der;
    c.in = s.in;
    c.in_der = s.in_der;
    c.time = s.time;
    c.previous_step = s.previous_step;
  }
}

}  // namespace ff::master
