#include <flexflight/master/csv_recorder.hpp>
#include <flexflight/master/step_control.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace ff::master {

StepDoublingControl::StepDoublingControl(std::unique_ptr<CouplingAlgorithm> inner,
                                         StepControlOptions options)
    : inner_(std::move(inner)), options_(std::move(options)) {
  if (!(options_.min_step > 0.0) || !(options_.max_step >= options_.min_step))
    throw std::invalid_argument("step control needs 0 < min step <= max step");
  if (!(options_.rel_tolerance >= 0.0) || !(options_.abs_tolerance >= 0.0) ||
      options_.rel_tolerance + options_.abs_tolerance <= 0.0)
    throw std::invalid_argument("step control tolerances must be >= 0 and not both 0");
  if (options_.order < 1) throw std::invalid_argument("step control order must be >= 1");
}

StepDoublingControl::~StepDoublingControl() = default;

std::vector<std::string> StepDoublingControl::prepare(CoupledSystem& sys) {
  for (std::size_t i = 0; i < sys.size(); ++i)
    if (!sys.component(i).capabilities().can_handle_variable_communication_step_size)
      throw std::invalid_argument("step control: component '" + sys.component(i).name() +
                                  "' cannot change its communication step "
                                  "(canHandleVariableCommunicationStepSize=false)");
  slots_.clear();
  for (std::size_t i = 0; i < sys.size(); ++i) {
    const Component& c = sys.component(i);
    const std::size_t n = options_.error_on.empty() ? c.connected_outputs() : c.out_names.size();
    for (std::size_t k = 0; k < n; ++k) {
      bool take = options_.error_on.empty();
      for (const auto& p : options_.error_on)
        take = take || glob_match(p, c.name() + "." + c.out_names[k]);
      if (take) slots_.push_back({i, k});
    }
  }
  if (slots_.empty())
    throw std::invalid_argument(
        "step control: no output to estimate the error on (connect outputs, or record the "
        "ones named by the error patterns)");
  std::vector<std::string> notes = inner_->prepare(sys);
  snapshot_ = std::make_unique<SystemSnapshot>(sys);
  notes.push_back("step doubling on " + std::to_string(slots_.size()) + " outputs, steps in [" +
                  std::to_string(options_.min_step) + ", " + std::to_string(options_.max_step) +
                  "] s");
  stats_ = {};
  h_ = options_.initial_step;
  return notes;
}

void StepDoublingControl::outputs(CoupledSystem& sys, std::vector<double>& y) const {
  y.resize(slots_.size());
  // The couplings read only the connected outputs after a step: read the
  // others chosen by --error-on here.
  std::size_t refreshed = sys.size();
  for (const auto& s : slots_) {
    Component& c = sys.component(s.component);
    if (s.slot >= c.connected_outputs() && refreshed != s.component) {
      sys.read_recorded_outputs(c);
      refreshed = s.component;
    }
  }
  for (std::size_t j = 0; j < slots_.size(); ++j)
    y[j] = sys.component(slots_[j].component).out[slots_[j].slot];
}

void StepDoublingControl::step(CoupledSystem& sys, double t, double h_comm) {
  if (h_ <= 0.0) h_ = std::min(options_.max_step, h_comm);
  const double t_end = t + h_comm;
  const double divisor = std::pow(2.0, options_.order) - 1.0;
  while (t < t_end - 1e-12 * h_comm) {
    const double remaining = t_end - t;
    // Take the rest when it is within 1 % of h (no sliver steps).
    const bool last = h_ >= remaining * 0.99;
    const double h = last ? remaining : h_;
    snapshot_->save();
    inner_->step(sys, t, h);
    outputs(sys, y_full_);
    snapshot_->restore();
    inner_->step(sys, t, 0.5 * h);
    inner_->step(sys, t + 0.5 * h, 0.5 * h);
    stats_.fmu_steps += 3;
    outputs(sys, y_half_);
    double err = 0.0;
    for (std::size_t j = 0; j < y_half_.size(); ++j) {
      const double s = std::abs(y_half_[j] - y_full_[j]) /
                       (options_.abs_tolerance + options_.rel_tolerance * std::abs(y_half_[j]));
      err = std::max(err, std::isnan(s) ? std::numeric_limits<double>::infinity() : s / divisor);
    }
    const double factor =
        err == 0.0 ? 2.0
                   : std::clamp(0.9 * std::pow(1.0 / err, 1.0 / (options_.order + 1)), 0.2, 2.0);
    if (err <= 1.0) {
      t = last ? t_end : t + h;
      ++stats_.accepted;
      stats_.smallest = stats_.accepted == 1 ? h : std::min(stats_.smallest, h);
      stats_.largest = std::max(stats_.largest, h);
      // A shortened last step does not shrink the proposal.
      h_ = std::clamp(std::max(h, last ? h_ : h) * factor, options_.min_step, options_.max_step);
      continue;
    }
    ++stats_.rejected;
    snapshot_->restore();
    if (h <= options_.min_step * (1.0 + 1e-12)) {
      std::ostringstream msg;
      msg << "step control: the error estimate " << err << " exceeds the tolerance (rel "
          << options_.rel_tolerance << ", abs " << options_.abs_tolerance
          << ") at the minimum step " << options_.min_step << " s, t = " << t << " s";
      throw StepControlFailure(msg.str());
    }
    h_ = std::clamp(h * factor, options_.min_step, options_.max_step);
  }
}

std::string StepDoublingControl::report() const {
  std::ostringstream s;
  s << stats_.accepted << " accepted and " << stats_.rejected << " rejected steps ("
    << stats_.fmu_steps << " coupled steps), h in [" << stats_.smallest << ", " << stats_.largest
    << "] s";
  return s.str();
}

}  // namespace ff::master
