// The KINSOL wrapper: one dense-LU Newton solve with line search per call.
#include "catena/solvers/kinsol.hpp"

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>

namespace catena {

namespace {

struct Callbacks {
  int n;
  const KinsolResidual* f;
  const KinsolJacobian* jac;
};

int kin_residual(N_Vector u, N_Vector fu, void* data) {
  const auto* cb = static_cast<const Callbacks*>(data);
  return (*cb->f)(N_VGetArrayPointer(u), N_VGetArrayPointer(fu)) ? 0 : 1;  // 1: recoverable
}

int kin_jacobian(N_Vector u, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector) {
  const auto* cb = static_cast<const Callbacks*>(data);
  return (*cb->jac)(N_VGetArrayPointer(u), SUNDenseMatrix_Data(J)) ? 0 : 1;
}

void kin_silent(int, const char*, const char*, char*, void*) {}

std::string flag_text(int flag) {
  switch (flag) {
    case KIN_SUCCESS: return "converged";
    case KIN_INITIAL_GUESS_OK: return "the initial guess satisfies the tolerance";
    case KIN_STEP_LT_STPTOL: return "stalled: the step is below the step tolerance";
    case KIN_LINESEARCH_NONCONV: return "the line search failed";
    case KIN_MAXITER_REACHED: return "too many iterations";
    case KIN_MXNEWT_5X_EXCEEDED: return "five steps of maximal length in a row (divergence)";
    case KIN_LINESEARCH_BCFAIL: return "the line search could not satisfy the beta condition";
    case KIN_LSETUP_FAIL:
    case KIN_LSOLVE_FAIL: return "the linear solve failed (singular Jacobian)";
    case KIN_SYSFUNC_FAIL:
    case KIN_FIRST_SYSFUNC_ERR:
    case KIN_REPTD_SYSFUNC_ERR: return "the system could not be evaluated";
    default: return "KINSOL failed with flag " + std::to_string(flag);
  }
}

// RAII for the SUNDIALS objects of one solve.
struct Workspace {
  SUNContext ctx = nullptr;
  N_Vector u = nullptr, us = nullptr, fs = nullptr;
  SUNMatrix J = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  ~Workspace() {
    if (mem) KINFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (J) SUNMatDestroy(J);
    for (N_Vector v : {u, us, fs})
      if (v) N_VDestroy(v);
    if (ctx) SUNContext_Free(&ctx);
  }
};

}  // namespace

KinsolResult kinsol_solve(int n, double* x, const KinsolResidual& f, const KinsolJacobian& jac,
                          const KinsolOptions& opt) {
  KinsolResult r;
  Workspace w;
  if (SUNContext_Create(nullptr, &w.ctx) != 0) {
    r.message = "cannot create a SUNDIALS context";
    return r;
  }
  w.u = N_VNew_Serial(n, w.ctx);
  w.us = N_VNew_Serial(n, w.ctx);
  w.fs = N_VNew_Serial(n, w.ctx);
  double* u = N_VGetArrayPointer(w.u);
  double* us = N_VGetArrayPointer(w.us);
  double* fs = N_VGetArrayPointer(w.fs);
  for (int k = 0; k < n; ++k) {
    u[k] = x[k];
    const double xs = int(opt.x_scale.size()) == n ? opt.x_scale[k] : std::max(1.0, std::fabs(x[k]));
    us[k] = 1.0 / xs;
    fs[k] = int(opt.f_scale.size()) == n ? 1.0 / opt.f_scale[k] : 1.0;
  }
  Callbacks cb{n, &f, &jac};
  w.J = SUNDenseMatrix(n, n, w.ctx);
  w.LS = SUNLinSol_Dense(w.u, w.J, w.ctx);
  w.mem = KINCreate(w.ctx);
  KINSetErrHandlerFn(w.mem, kin_silent, nullptr);
  KINSetPrintLevel(w.mem, 0);
  if (KINInit(w.mem, kin_residual, w.u) != KIN_SUCCESS) {
    r.message = "KINInit failed";
    return r;
  }
  KINSetUserData(w.mem, &cb);
  KINSetLinearSolver(w.mem, w.LS, w.J);
  KINSetJacFn(w.mem, kin_jacobian);
  KINSetMaxSetupCalls(w.mem, 1);  // a fresh Jacobian at every step: exact Newton
  KINSetNumMaxIters(w.mem, opt.max_iterations);
  KINSetFuncNormTol(w.mem, opt.residual_tolerance);
  KINSetScaledStepTol(w.mem, opt.step_tolerance);
  r.flag = KINSol(w.mem, w.u, opt.line_search ? KIN_LINESEARCH : KIN_NONE, w.us, w.fs);
  long iters = 0;
  KINGetNumNonlinSolvIters(w.mem, &iters);
  r.iterations = int(iters);
  r.message = flag_text(r.flag);
  for (int k = 0; k < n; ++k) x[k] = u[k];
  std::vector<double> fx(n);
  r.residual = 0.0;
  if (f(x, fx.data())) {
    for (double v : fx) r.residual = std::max(r.residual, std::fabs(v));
  } else {
    r.residual = INFINITY;
  }
  r.converged = (r.flag == KIN_SUCCESS || r.flag == KIN_INITIAL_GUESS_OK) && std::isfinite(r.residual);
  return r;
}

}  // namespace catena
