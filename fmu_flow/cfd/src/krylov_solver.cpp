#include <flexflight/cfd/krylov_solver.hpp>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_spgmr.h>

#include <cstring>
#include <stdexcept>
#include <string>

namespace ff::cfd {
namespace {
constexpr int kEquations = 5;

void copy_in(N_Vector from, StateField& to) {
  std::memcpy(static_cast<void*>(to.data()), N_VGetArrayPointer(from), to.size() * sizeof(Vec5));
}
void copy_out(const StateField& from, N_Vector to) {
  std::memcpy(N_VGetArrayPointer(to), static_cast<const void*>(from.data()),
              from.size() * sizeof(Vec5));
}
}  // namespace

// Vec5 is five packed doubles, so a StateField is the contiguous array SUNDIALS works on.
static_assert(sizeof(Vec5) == kEquations * sizeof(double));

struct KrylovSolver::Impl {
  SUNContext context = nullptr;
  N_Vector x = nullptr, b = nullptr, scale = nullptr;
  SUNLinearSolver gmres = nullptr;
  StateField in, out;
  const Product* apply = nullptr;
  const Product* precondition = nullptr;

  static int atimes(void* data, N_Vector v, N_Vector z) {
    auto* self = static_cast<Impl*>(data);
    copy_in(v, self->in);
    (*self->apply)(self->in, self->out);
    copy_out(self->out, z);
    return 0;
  }
  static int psolve(void* data, N_Vector r, N_Vector z, realtype /*tol*/, int /*lr*/) {
    auto* self = static_cast<Impl*>(data);
    copy_in(r, self->in);
    (*self->precondition)(self->in, self->out);
    copy_out(self->out, z);
    return 0;
  }

  ~Impl() {
    if (gmres != nullptr) SUNLinSolFree(gmres);
    for (N_Vector v : {x, b, scale})
      if (v != nullptr) N_VDestroy(v);
    if (context != nullptr) SUNContext_Free(&context);
  }
};

KrylovSolver::KrylovSolver(int cells, int krylov_vectors, int restarts)
    : impl_(std::make_unique<Impl>()), krylov_vectors_(krylov_vectors) {
  if (cells <= 0 || krylov_vectors <= 0)
    throw std::invalid_argument("KrylovSolver: cells and krylov_vectors must be positive");
  Impl& s = *impl_;
  if (SUNContext_Create(nullptr, &s.context) != 0)
    throw std::runtime_error("KrylovSolver: SUNContext_Create failed");
  const auto n = static_cast<sunindextype>(cells) * kEquations;
  s.x = N_VNew_Serial(n, s.context);
  s.b = N_VNew_Serial(n, s.context);
  s.scale = N_VNew_Serial(n, s.context);
  if (s.x == nullptr || s.b == nullptr || s.scale == nullptr)
    throw std::runtime_error("KrylovSolver: could not allocate " + std::to_string(n) +
                             "-entry vectors");
  s.gmres = SUNLinSol_SPGMR(s.x, SUN_PREC_RIGHT, krylov_vectors, s.context);
  if (s.gmres == nullptr) throw std::runtime_error("KrylovSolver: SUNLinSol_SPGMR failed");
  SUNLinSol_SPGMRSetMaxRestarts(s.gmres, restarts);
  SUNLinSolSetATimes(s.gmres, &s, &Impl::atimes);
  SUNLinSolSetPreconditioner(s.gmres, &s, nullptr, &Impl::psolve);
  // The weight scales the residual, whose norm the tolerance is on. With right preconditioning
  // SPGMR's Krylov vectors live in the residual's space and reach the preconditioner through the
  // inverse of the second scaling, so both are the weight (with none as the second, the
  // preconditioner is fed weighted residuals and GMRES stalls).
  SUNLinSolSetScalingVectors(s.gmres, s.scale, s.scale);
  if (SUNLinSolInitialize(s.gmres) != 0)
    throw std::runtime_error("KrylovSolver: SUNLinSolInitialize failed");
  s.in.resize(static_cast<std::size_t>(cells));
  s.out.resize(static_cast<std::size_t>(cells));
}

KrylovSolver::~KrylovSolver() = default;

KrylovSolver::Result KrylovSolver::solve(const Product& apply, const Product& precondition,
                                         const StateField& b, const StateField& weight,
                                         double tolerance, StateField& x) {
  Impl& s = *impl_;
  if (b.size() != s.in.size() || weight.size() != s.in.size())
    throw std::invalid_argument("KrylovSolver::solve: field sizes differ from the solver's");
  s.apply = &apply;
  s.precondition = &precondition;
  copy_out(b, s.b);
  copy_out(weight, s.scale);
  N_VConst(0.0, s.x);
  SUNLinSolSetZeroGuess(s.gmres, SUNTRUE);
  Result result;
  result.initial_norm = N_VWL2Norm(s.b, s.scale);
  if (SUNLinSolSetup(s.gmres, nullptr) != 0)
    throw std::runtime_error("KrylovSolver: SUNLinSolSetup failed");
  // SPGMR's tolerance is on the scaled residual norm.
  const int flag = SUNLinSolSolve(s.gmres, nullptr, s.x, s.b, tolerance * result.initial_norm);
  result.iterations = SUNLinSolNumIters(s.gmres);
  result.residual_norm = SUNLinSolResNorm(s.gmres);
  result.converged = flag == SUNLS_SUCCESS;
  result.reduced = result.converged || flag == SUNLS_RES_REDUCED;
  if (flag < 0)
    throw std::runtime_error("KrylovSolver: SPGMR failed unrecoverably (flag " +
                             std::to_string(flag) + ")");
  x.resize(b.size());
  copy_in(s.x, x);
  return result;
}

}  // namespace ff::cfd
