#include "sundials_handles.hpp"

#include <flexflight/rigidbody/cvode_integrator.hpp>

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace ff::rb {

namespace {
struct CvodeFree {
  void operator()(void* mem) const { CVodeFree(&mem); }
};
using sundials::check_created;
using sundials::ContextFree;
using sundials::LinearSolverFree;
using sundials::MatrixFree;
using sundials::NonlinearSolverFree;
using sundials::Owned;
using sundials::VectorFree;
}  // namespace

struct CvodeIntegrator::Impl {
  Owned<SUNContext, ContextFree> context;
  Owned<N_Vector, VectorFree> y;
  Owned<SUNMatrix, MatrixFree> matrix;
  Owned<SUNLinearSolver, LinearSolverFree> linear_solver;
  Owned<SUNNonlinearSolver, NonlinearSolverFree> nonlinear_solver;
  std::unique_ptr<void, CvodeFree> cvode;

  OdeSystem* system = nullptr;   // during integrate() only
  std::exception_ptr rhs_error;  // thrown by the system during integrate()
  std::string message;           // CVODE's last error message

  static int rhs(double t, N_Vector y, N_Vector ydot, void* data) {
    auto& self = *static_cast<Impl*>(data);
    // CVODE 6.4's fixed-point path retries a failed right-hand side with a
    // smaller step; after the first exception every call fails, so the
    // step fails for good and CVode returns.
    if (self.rhs_error) return -1;
    try {
      const auto n = static_cast<std::size_t>(N_VGetLength_Serial(y));
      self.system->rhs(t, std::span<const double>(N_VGetArrayPointer_Serial(y), n),
                       std::span<double>(N_VGetArrayPointer_Serial(ydot), n));
      return 0;
    } catch (...) {
      self.rhs_error = std::current_exception();
      return -1;  // unrecoverable: CVode returns at once
    }
  }
  static void error_handler(int /*code*/, const char* module, const char* function, char* msg,
                            void* data) {
    auto& self = *static_cast<Impl*>(data);
    self.message = std::string(module) + "::" + function + ": " + msg;
  }
};

CvodeIntegrator::CvodeIntegrator(std::size_t size, const IntegratorSettings& settings)
    : size_(size), settings_(settings), impl_(std::make_unique<Impl>()) {
  settings_.validate();
  if (settings_.method != Method::Adams && settings_.method != Method::Bdf)
    throw std::invalid_argument("CvodeIntegrator: the method must be adams or bdf");
  if (size == 0) throw std::invalid_argument("CvodeIntegrator: the system has no state");
  impl_->context = sundials::make_context();
  SUNContext ctx = impl_->context.get();
  impl_->y.reset(N_VNew_Serial(static_cast<sunindextype>(size), ctx));
  check_created(impl_->y.get(), "an N_Vector");
  N_VConst(0.0, impl_->y.get());

  const bool bdf = settings_.method == Method::Bdf;
  impl_->cvode.reset(CVodeCreate(bdf ? CV_BDF : CV_ADAMS, ctx));
  check_created(impl_->cvode.get(), "CVODE memory");
  void* mem = impl_->cvode.get();
  check(CVodeSetErrHandlerFn(mem, &Impl::error_handler, impl_.get()), "CVodeSetErrHandlerFn");
  check(CVodeInit(mem, &Impl::rhs, 0.0, impl_->y.get()), "CVodeInit");
  check(CVodeSetUserData(mem, impl_.get()), "CVodeSetUserData");
  check(CVodeSStolerances(mem, settings_.rtol, settings_.atol), "CVodeSStolerances");
  check(CVodeSetMaxNumSteps(mem, settings_.max_steps), "CVodeSetMaxNumSteps");
  if (settings_.max_step > 0.0) check(CVodeSetMaxStep(mem, settings_.max_step), "CVodeSetMaxStep");
  if (bdf) {
    const auto n = static_cast<sunindextype>(size);
    impl_->matrix.reset(SUNDenseMatrix(n, n, ctx));
    check_created(impl_->matrix.get(), "a dense matrix");
    impl_->linear_solver.reset(SUNLinSol_Dense(impl_->y.get(), impl_->matrix.get(), ctx));
    check_created(impl_->linear_solver.get(), "a dense linear solver");
    check(CVodeSetLinearSolver(mem, impl_->linear_solver.get(), impl_->matrix.get()),
          "CVodeSetLinearSolver");
  } else {
    impl_->nonlinear_solver.reset(SUNNonlinSol_FixedPoint(impl_->y.get(), 0, ctx));
    check_created(impl_->nonlinear_solver.get(), "a fixed-point solver");
    check(CVodeSetNonlinearSolver(mem, impl_->nonlinear_solver.get()), "CVodeSetNonlinearSolver");
  }
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::check(int flag, const char* call) const {
  if (flag >= 0) return;
  // CVodeGetReturnFlagName returns a malloc'ed string.
  const std::unique_ptr<char, decltype(&std::free)> name(CVodeGetReturnFlagName(flag), &std::free);
  std::ostringstream msg;
  msg << "CVODE " << call << " failed (" << (name ? name.get() : "?") << ")";
  if (!impl_->message.empty()) msg << ": " << impl_->message;
  throw std::runtime_error(msg.str());
}

IntegrationStats CvodeIntegrator::integrate(OdeSystem& system, double t0, double t1,
                                            std::span<double> y, double /*first_step*/) {
  if (y.size() != size_) throw std::invalid_argument("CvodeIntegrator: state size mismatch");
  if (!(t1 > t0)) {
    std::ostringstream msg;
    msg << "CvodeIntegrator: the end time " << t1 << " is not after the start " << t0;
    throw std::invalid_argument(msg.str());
  }
  void* mem = impl_->cvode.get();
  N_Vector v = impl_->y.get();
  double* data = N_VGetArrayPointer_Serial(v);
  std::copy(y.begin(), y.end(), data);
  impl_->message.clear();
  impl_->rhs_error = nullptr;
  check(CVodeReInit(mem, t0, v), "CVodeReInit");
  check(CVodeSetStopTime(mem, t1), "CVodeSetStopTime");

  impl_->system = &system;
  double t_reached = t0;
  const int flag = CVode(mem, t1, v, &t_reached, CV_NORMAL);
  impl_->system = nullptr;
  if (impl_->rhs_error) std::rethrow_exception(impl_->rhs_error);
  check(flag, "CVode");
  if (t_reached != t1) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "CVODE stopped at t = " << t_reached << " before the end of the step " << t1;
    throw std::runtime_error(msg.str());
  }
  std::copy(data, data + size_, y.begin());

  IntegrationStats stats;
  check(CVodeGetNumSteps(mem, &stats.steps), "CVodeGetNumSteps");
  check(CVodeGetNumRhsEvals(mem, &stats.rhs_evaluations), "CVodeGetNumRhsEvals");
  if (settings_.method == Method::Bdf) {
    long jacobian_rhs = 0;  // difference-quotient Jacobian
    check(CVodeGetNumLinRhsEvals(mem, &jacobian_rhs), "CVodeGetNumLinRhsEvals");
    stats.rhs_evaluations += jacobian_rhs;
  }
  check(CVodeGetNumNonlinSolvConvFails(mem, &stats.nonlinear_failures),
        "CVodeGetNumNonlinSolvConvFails");
  check(CVodeGetNumErrTestFails(mem, &stats.error_test_failures), "CVodeGetNumErrTestFails");
  return stats;
}

}  // namespace ff::rb
