#include <flexflight/master/discard_handler.hpp>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace ff::master {

namespace {
std::string seconds(double t) {
  std::ostringstream s;
  s << std::setprecision(10) << t << " s";
  return s.str();
}
}  // namespace

DiscardHandler::DiscardHandler(CoupledSystem& system, int max_halvings, int checkpoint_interval)
    : system_(system),
      max_halvings_(max_halvings),
      checkpoint_interval_(checkpoint_interval),
      start_out_(system.size()) {
  for (std::size_t i = 0; i < system.size() && can_retry_; ++i) {
    const Component& c = system.component(i);
    if (!c.capabilities().can_get_and_set_fmu_state) {
      can_retry_ = false;
      no_retry_reason_ = "component '" + c.name() + "' cannot get and set its state";
    } else if (!c.capabilities().can_handle_variable_communication_step_size) {
      can_retry_ = false;
      no_retry_reason_ = "component '" + c.name() + "' cannot change its step size";
    }
  }
}

DiscardHandler::~DiscardHandler() = default;

void DiscardHandler::keep_start_outputs() {
  for (std::size_t i = 0; i < system_.size(); ++i) start_out_[i] = system_.component(i).out;
}

void DiscardHandler::checkpoint() {
  if (snapshot_)
    snapshot_->save();
  else
    snapshot_ = std::make_unique<SystemSnapshot>(system_);
  since_checkpoint_.clear();
}

Termination DiscardHandler::terminate_at(const std::string& name, CouplingAlgorithm& coupling) {
  Component& c = system_.component(system_.index(name));
  const double t_last = c.instance().last_successful_time();
  system_.read_outputs(c);  // at t_last
  const std::vector<double> last = c.out;
  if (can_retry_) {
    // Every other component exactly at the step's start: rewind the system.
    rewind(coupling);
    for (std::size_t i = 0; i < system_.size(); ++i) system_.read_outputs(system_.component(i));
  } else {
    for (std::size_t i = 0; i < system_.size(); ++i) {
      Component& o = system_.component(i);
      if (&o == &c) continue;
      o.out = start_out_[i];  // connected outputs at the step's start
      system_.read_recorded_outputs(o);
    }
  }
  c.out = last;
  c.time = t_last;
  return {name, t_last};
}

std::optional<Termination> DiscardHandler::check_discard(const StepDiscarded& d,
                                                         CouplingAlgorithm& coupling) {
  Component& c = system_.component(system_.index(d.component()));
  if (c.instance().terminated_status()) return terminate_at(d.component(), coupling);
  if (!can_retry_)
    throw StepDiscarded(std::string(d.what()) + "; not retried: " + no_retry_reason_,
                        d.component());
  return std::nullopt;
}

void DiscardHandler::rewind(CouplingAlgorithm& coupling) {
  snapshot_->restore();
  const std::vector<std::pair<double, double>> steps = std::move(since_checkpoint_);
  for (const auto& [t, h] : steps) {
    try {
      coupling.step(system_, t, h);
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("repeating the step from t = ") + seconds(t) +
                               " after a discarded step failed: " + e.what());
    }
  }
  checkpoint();
}

std::optional<Termination> DiscardHandler::advance(CouplingAlgorithm& coupling, double t,
                                                   double t_next) {
  if (can_retry_ &&
      (!snapshot_ || static_cast<int>(since_checkpoint_.size()) >= checkpoint_interval_ ||
       !checkpoint_fresh_)) {
    checkpoint();
    checkpoint_fresh_ = true;
  }
  keep_start_outputs();
  try {
    coupling.step(system_, t, t_next - t);
  } catch (const StepDiscarded& d) {
    if (auto term = check_discard(d, coupling)) return term;
    ++retries_;
    rewind(coupling);  // every FMU back at t
    return sub_steps(coupling, t, t_next);
  }
  if (can_retry_) since_checkpoint_.emplace_back(t, t_next - t);
  return std::nullopt;
}

std::optional<Termination> DiscardHandler::sub_steps(CouplingAlgorithm& coupling, double t,
                                                     double t_next) {
  const double whole = t_next - t;
  double sub = 0.5 * whole;
  int successes = 0;
  checkpoint_fresh_ = false;  // the next communication step checkpoints anew
  while (true) {
    const double end = t + sub >= t_next - 1e-9 * whole ? t_next : t + sub;
    keep_start_outputs();
    checkpoint();
    try {
      coupling.step(system_, t, end - t);
    } catch (const StepDiscarded& d) {
      if (auto term = check_discard(d, coupling)) return term;
      snapshot_->restore();
      if (0.5 * (end - t) < whole * std::ldexp(1.0, -max_halvings_) * (1.0 - 1e-9))
        throw StepDiscarded(std::string(d.what()) + "; retried with steps halved " +
                                std::to_string(max_halvings_) + " times, down to " +
                                seconds(end - t),
                            d.component());
      ++retries_;
      sub = 0.5 * (end - t);
      successes = 0;
      continue;
    }
    if (smallest_step_ == 0.0 || end - t < smallest_step_) smallest_step_ = end - t;
    t = end;
    if (t == t_next) return std::nullopt;
    if (++successes >= 2) {
      sub = std::min(2.0 * sub, whole);
      successes = 0;
    }
  }
}

}  // namespace ff::master
