/* tpjb bearing: the limits of the mechanical Newton iteration, their
 * defaults and their check (docs/theory/equilibrium.md E2, docs/user/
 * input.md section solver.newton). */
#include "bearing_impl.h"

void tpjb_newton_params_default(tpjb_newton_params *p) {
  p->svd_cut = 1e-10;
  p->step_limit = 0.5;
  p->stall_iters = 5;
  p->stall_factor = 1e3;
  p->predict_step = 0.05;
  p->freeze_residual = 1e-4;
  p->unloaded_tol = 1e-7;
  p->armijo = 1e-4;
}

#define BAD(key, range, fmt, v)                                               \
  TPJB_ERROR(ctx, TPJB_ERR_INPUT, "solver.newton." key ": must be in " range \
             ", got " fmt, v)

int tpjb__newton_params_check(const tpjb_newton_params *p, tpjb_ctx *ctx) {
  if (!(p->svd_cut > 0.0 && p->svd_cut < 1.0))
    return BAD("svd_cut", "(0, 1)", "%g", p->svd_cut);
  if (!(p->step_limit > 0.0 && p->step_limit <= 100.0))
    return BAD("step_limit", "(0, 100]", "%g", p->step_limit);
  if (p->stall_iters < 1 || p->stall_iters > TPJB__NEWTON_MAX_STALL)
    return BAD("stall_iterations", "[1, 63]", "%d", p->stall_iters);
  if (!(p->stall_factor >= 1.0 && p->stall_factor <= 1e12))
    return BAD("stall_factor", "[1, 1e12]", "%g", p->stall_factor);
  if (!(p->predict_step >= 0.0 && p->predict_step <= 1e3))
    return BAD("predict_step", "[0, 1000]", "%g", p->predict_step);
  if (!(p->freeze_residual >= 0.0 && p->freeze_residual < 1.0))
    return BAD("freeze_residual", "[0, 1)", "%g", p->freeze_residual);
  if (!(p->unloaded_tol >= 0.0 && p->unloaded_tol < 1.0))
    return BAD("unloaded_tol", "[0, 1)", "%g", p->unloaded_tol);
  if (!(p->armijo >= 0.0 && p->armijo < 1.0))
    return BAD("armijo", "[0, 1)", "%g", p->armijo);
  return TPJB_SUCCESS;
}
