// What a run does when an FMU discards a step (fmi2DoStep returns
// fmi2Discard), per FMI 2.0 co-simulation:
// - fmi2GetBooleanStatus(fmi2Terminated) true: the FMU ends the simulation at
//   fmi2GetRealStatus(fmi2LastSuccessfulTime); the run records that time and
//   ends normally.
// - otherwise, when every component declares canGetAndSetFMUstate and
//   canHandleVariableCommunicationStepSize, the step is retried: every FMU is
//   set back to its state at the step's start and the step is taken again in
//   halves, at most `max_halvings` times (sub-steps down to h / 2^max_halvings);
//   the communication point is then reached by sub-steps of the size that
//   worked, doubled again after two successes in a row. The state at the
//   step's start comes from a checkpoint (every FMU's state, saved every
//   `checkpoint_interval` communication steps) and repeating the steps taken
//   since, so that a run without discards pays one fmi2GetFMUstate per FMU per
//   `checkpoint_interval` steps; within a retried step every sub-step is saved.
// - otherwise the discard fails the run, as an fmi2Error would.
#pragma once

#include <flexflight/master/coupling.hpp>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ff::master {

struct Termination {
  std::string component;  // the FMU that asked to end
  double time = 0.0;      // its fmi2LastSuccessfulTime
};

class DiscardHandler {
 public:
  explicit DiscardHandler(CoupledSystem& system, int max_halvings = 10,
                          int checkpoint_interval = 64);
  ~DiscardHandler();
  DiscardHandler(const DiscardHandler&) = delete;
  DiscardHandler& operator=(const DiscardHandler&) = delete;

  // Whether a discarded step (without termination) can be retried, and if
  // not, why (the component lacking a capability).
  bool can_retry() const { return can_retry_; }
  const std::string& no_retry_reason() const { return no_retry_reason_; }

  // Advances every component from t to t_next with `coupling` (sub-steps when
  // a step is discarded). Returns the termination when an FMU ends the
  // simulation (every component's outputs then read for the last row: see
  // terminate_at); nullopt when t_next was reached. Throws the
  // StepDiscarded (or any failure) when the step cannot be completed. The
  // coupling must repeat a step exactly given the same system state (true of
  // Jacobi and Gauss-Seidel).
  std::optional<Termination> advance(CouplingAlgorithm& coupling, double t, double t_next);

  long retries() const { return retries_; }                // discarded (sub-)steps taken again
  double smallest_step() const { return smallest_step_; }  // smallest sub-step used (0: none)

 private:
  void keep_start_outputs();
  void checkpoint();                         // save every FMU's state here
  void rewind(CouplingAlgorithm& coupling);  // to the start of the step: checkpoint + repeat
  // The row at the termination: the terminating component's outputs at its
  // last successful time, the others' at the step's start (rewound when the
  // system can be; else connected outputs from then and unconnected ones as
  // the FMUs have them).
  Termination terminate_at(const std::string& component, CouplingAlgorithm& coupling);
  // The termination, or nullopt when the step may be retried; throws when not.
  std::optional<Termination> check_discard(const StepDiscarded& d, CouplingAlgorithm& coupling);
  std::optional<Termination> sub_steps(CouplingAlgorithm& coupling, double t, double t_next);

  CoupledSystem& system_;
  int max_halvings_;
  int checkpoint_interval_;
  bool can_retry_ = true;
  bool checkpoint_fresh_ = true;
  std::string no_retry_reason_;
  std::unique_ptr<SystemSnapshot> snapshot_;
  std::vector<std::pair<double, double>> since_checkpoint_;  // (t, h) of the steps taken since
  std::vector<std::vector<double>> start_out_;  // per component: outputs at the step's start
  long retries_ = 0;
  double smallest_step_ = 0.0;
};

}  // namespace ff::master
