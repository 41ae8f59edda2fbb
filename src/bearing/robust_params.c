/* tpjb bearing: the tolerances and limits of the robust path of the
 * static equilibrium, their defaults and their check
 * (docs/theory/equilibrium.md E2-E4, E6; docs/user/input.md section
 * solver.robust). */
#include "bearing_impl.h"

void tpjb_robust_params_default(tpjb_robust_params *p) {
  p->pressure_tol = 1e-9;
  p->pivot_start_iters = 40;
  p->pivot_start_tol = 1e-9;
  p->s_probe = 1e-4;
  p->pad_tol = 0.1;
  p->pad_accept = 1e3;
  p->tilt_max_iter = 80;
  p->pad_max_iter = 60;
  p->max_backtrack = 12;
  p->polish_residual = 1e-6;
  p->capacity_hmin = 0.1;
  p->capacity_probes = 12;
  p->cont_start = 0.03125;
  p->cont_solves = 40;
  p->cont_min_factor = 1.01;
  p->cone_angle_eps = 1e-9;
  p->polar_nphi = 72;
  p->polar_dmax = 64.0;
  p->polar_bisect = 14;
  p->polar_rf_iters = 100;
  p->polar_fold_extend = 8;
}

#define BAD(key, range, fmt, v)                                               \
  TPJB_ERROR(ctx, TPJB_ERR_INPUT, "solver.robust." key ": must be in " range \
             ", got " fmt, v)
/* a double in (lo, hi) with the bounds open or closed as written */
#define DBL(key, v, ok, range)                                                 \
  if (!(ok)) return BAD(key, range, "%g", v)
#define INTR(key, v, lo, hi, range)                                            \
  if ((v) < (lo) || (v) > (hi)) return BAD(key, range, "%d", v)

int tpjb__robust_params_check(const tpjb_robust_params *p, tpjb_ctx *ctx) {
  DBL("pressure_tol", p->pressure_tol,
      p->pressure_tol >= 0.0 && p->pressure_tol < 1.0, "[0, 1)");
  INTR("pivot_start_iters", p->pivot_start_iters, 1, 1000, "[1, 1000]");
  DBL("pivot_start_tol", p->pivot_start_tol,
      p->pivot_start_tol > 0.0 && p->pivot_start_tol < 1.0, "(0, 1)");
  DBL("s_probe", p->s_probe, p->s_probe > 0.0 && p->s_probe < 0.5,
      "(0, 0.5)");
  DBL("pad_tol", p->pad_tol, p->pad_tol > 0.0 && p->pad_tol <= 1.0,
      "(0, 1]");
  DBL("pad_accept", p->pad_accept,
      p->pad_accept >= 1.0 && p->pad_accept <= 1e12, "[1, 1e12]");
  INTR("tilt_max_iter", p->tilt_max_iter, 1, 100000, "[1, 100000]");
  INTR("pad_max_iter", p->pad_max_iter, 1, 100000, "[1, 100000]");
  INTR("max_backtrack", p->max_backtrack, 0, 100, "[0, 100]");
  DBL("polish_residual", p->polish_residual,
      p->polish_residual >= 0.0 && p->polish_residual < 1.0, "[0, 1)");
  DBL("capacity_hmin", p->capacity_hmin,
      p->capacity_hmin >= 0.0 && p->capacity_hmin <= 1.0, "[0, 1]");
  INTR("capacity_probes", p->capacity_probes, 1, 52, "[1, 52]");
  DBL("cont_start", p->cont_start, p->cont_start > 0.0 && p->cont_start <= 1.0,
      "(0, 1]");
  INTR("cont_solves", p->cont_solves, 1, 100000, "[1, 100000]");
  DBL("cont_min_factor", p->cont_min_factor,
      p->cont_min_factor > 1.0 && p->cont_min_factor < 2.0, "(1, 2)");
  DBL("cone_angle_eps", p->cone_angle_eps,
      p->cone_angle_eps >= 0.0 && p->cone_angle_eps <= 0.1, "[0, 0.1]");
  INTR("polar_nphi", p->polar_nphi, 4, 100000, "[4, 100000]");
  DBL("polar_dmax", p->polar_dmax, p->polar_dmax > 0.0 && p->polar_dmax <= 1e6,
      "(0, 1e6]");
  INTR("polar_bisect", p->polar_bisect, 0, 60, "[0, 60]");
  INTR("polar_rf_iters", p->polar_rf_iters, 1, 100000, "[1, 100000]");
  INTR("polar_fold_extend", p->polar_fold_extend, 0, 64, "[0, 64]");
  return TPJB_SUCCESS;
}
