// Owners of SUNDIALS handles (RAII), shared by the CVODE and ARKODE wrappers.
#pragma once

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace ff::rb::sundials {

struct ContextFree {
  void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct VectorFree {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixFree {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinearSolverFree {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct NonlinearSolverFree {
  void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); }
};
template <class Handle, class Free>
using Owned = std::unique_ptr<std::remove_pointer_t<Handle>, Free>;

inline void check_created(const void* handle, const char* what) {
  if (handle == nullptr)
    throw std::runtime_error(std::string("SUNDIALS: could not create ") + what);
}

// A new context, thrown on failure.
inline Owned<SUNContext, ContextFree> make_context() {
  SUNContext ctx = nullptr;
  if (SUNContext_Create(nullptr, &ctx) != 0) check_created(nullptr, "a SUNContext");
  return Owned<SUNContext, ContextFree>(ctx);
}

}  // namespace ff::rb::sundials
