#include "sundials_handles.hpp"

#include <flexflight/rigidbody/erk_integrator.hpp>

#include <arkode/arkode_erkstep.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ff::rb {

namespace {
struct ErkFree {
  void operator()(void* mem) const { ERKStepFree(&mem); }
};
}  // namespace

struct ErkIntegrator::Impl {
  sundials::Owned<SUNContext, sundials::ContextFree> context;
  sundials::Owned<N_Vector, sundials::VectorFree> y;
  std::unique_ptr<void, ErkFree> erk;

  OdeSystem* system = nullptr;   // during integrate() only
  std::exception_ptr rhs_error;  // thrown by the system during integrate()
  long rhs_calls = 0;            // this integrate() call
  std::string message;           // ARKODE's last error message

  static int rhs(double t, N_Vector y, N_Vector ydot, void* data) {
    auto& self = *static_cast<Impl*>(data);
    if (self.rhs_error) return -1;
    ++self.rhs_calls;
    try {
      const auto n = static_cast<std::size_t>(N_VGetLength_Serial(y));
      self.system->rhs(t, std::span<const double>(N_VGetArrayPointer_Serial(y), n),
                       std::span<double>(N_VGetArrayPointer_Serial(ydot), n));
      return 0;
    } catch (...) {
      self.rhs_error = std::current_exception();
      return -1;  // unrecoverable: ERKStepEvolve returns at once
    }
  }
  static void error_handler(int /*code*/, const char* module, const char* function, char* msg,
                            void* data) {
    auto& self = *static_cast<Impl*>(data);
    self.message = std::string(module) + "::" + function + ": " + msg;
  }
};

ErkIntegrator::ErkIntegrator(std::size_t size, const IntegratorSettings& settings)
    : size_(size), settings_(settings), impl_(std::make_unique<Impl>()) {
  settings_.validate();
  if (settings_.method != Method::Erk)
    throw std::invalid_argument("ErkIntegrator: the method must be erk");
  if (size == 0) throw std::invalid_argument("ErkIntegrator: the system has no state");
  impl_->context = sundials::make_context();
  SUNContext ctx = impl_->context.get();
  impl_->y.reset(N_VNew_Serial(static_cast<sunindextype>(size), ctx));
  sundials::check_created(impl_->y.get(), "an N_Vector");
  N_VConst(0.0, impl_->y.get());
  impl_->erk.reset(ERKStepCreate(&Impl::rhs, 0.0, impl_->y.get(), ctx));
  sundials::check_created(impl_->erk.get(), "ERKStep memory");
  void* mem = impl_->erk.get();
  check(ERKStepSetErrHandlerFn(mem, &Impl::error_handler, impl_.get()), "ERKStepSetErrHandlerFn");
  check(ERKStepSetUserData(mem, impl_.get()), "ERKStepSetUserData");
  check(ERKStepSetTableNum(mem, ARKODE_DORMAND_PRINCE_7_4_5), "ERKStepSetTableNum");
  // Every call ends at its stop time, so the dense output is never asked for:
  // the cheapest interpolant (degree 1) keeps its upkeep small.
  check(ERKStepSetInterpolantDegree(mem, 1), "ERKStepSetInterpolantDegree");
  check(ERKStepSStolerances(mem, settings_.rtol, settings_.atol), "ERKStepSStolerances");
  check(ERKStepSetMaxNumSteps(mem, settings_.max_steps), "ERKStepSetMaxNumSteps");
  if (settings_.max_step > 0.0)
    check(ERKStepSetMaxStep(mem, settings_.max_step), "ERKStepSetMaxStep");
}

ErkIntegrator::~ErkIntegrator() = default;

void ErkIntegrator::check(int flag, const char* call) const {
  if (flag >= 0) return;
  // ERKStepGetReturnFlagName returns a malloc'ed string.
  const std::unique_ptr<char, decltype(&std::free)> name(ERKStepGetReturnFlagName(flag),
                                                         &std::free);
  std::ostringstream msg;
  msg << "ARKODE " << call << " failed (" << (name ? name.get() : "?") << ")";
  if (!impl_->message.empty()) msg << ": " << impl_->message;
  throw std::runtime_error(msg.str());
}

IntegrationStats ErkIntegrator::integrate(OdeSystem& system, double t0, double t1,
                                          std::span<double> y, double first_step) {
  if (y.size() != size_) throw std::invalid_argument("ErkIntegrator: state size mismatch");
  if (!(t1 > t0)) {
    std::ostringstream msg;
    msg << "ErkIntegrator: the end time " << t1 << " is not after the start " << t0;
    throw std::invalid_argument(msg.str());
  }
  if (!std::isfinite(first_step) || first_step < 0.0)
    throw std::invalid_argument("ErkIntegrator: the first step must be finite and >= 0");
  void* mem = impl_->erk.get();
  N_Vector v = impl_->y.get();
  double* data = N_VGetArrayPointer_Serial(v);
  std::copy(y.begin(), y.end(), data);
  impl_->message.clear();
  impl_->rhs_error = nullptr;
  impl_->rhs_calls = 0;
  check(ERKStepReInit(mem, &Impl::rhs, t0, v), "ERKStepReInit");
  check(ERKStepSetInitStep(mem, std::min(first_step, t1 - t0)), "ERKStepSetInitStep");
  check(ERKStepSetStopTime(mem, t1), "ERKStepSetStopTime");

  impl_->system = &system;
  double t_reached = t0;
  const int flag = ERKStepEvolve(mem, t1, v, &t_reached, ARK_NORMAL);
  impl_->system = nullptr;
  if (impl_->rhs_error) std::rethrow_exception(impl_->rhs_error);
  check(flag, "ERKStepEvolve");
  if (t_reached != t1) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "ARKODE stopped at t = " << t_reached << " before the end of the step " << t1;
    throw std::runtime_error(msg.str());
  }
  std::copy(data, data + size_, y.begin());

  IntegrationStats stats;
  check(ERKStepGetNumSteps(mem, &stats.steps), "ERKStepGetNumSteps");
  stats.rhs_evaluations = impl_->rhs_calls;
  check(ERKStepGetNumErrTestFails(mem, &stats.error_test_failures), "ERKStepGetNumErrTestFails");
  check(ERKStepGetCurrentStep(mem, &stats.next_step), "ERKStepGetCurrentStep");
  return stats;
}

}  // namespace ff::rb
