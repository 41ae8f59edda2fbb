/* tpjb bearing: the coupled Newton iteration, the fast path
 * (docs/theory/equilibrium.md E2): truncated-SVD step, step limit,
 * line search, cavitated-set prediction, freezing of unloaded pads.
 * Calls evaluate.c and bearing.c (equilibrium_impl.h). */
#include <lapacke.h>
#include <math.h>
#include <string.h>

#include "equilibrium_impl.h"

/* A tilting pad whose film force is negligible (below
 * solver.newton.unloaded_tol, 1e-7, of the force scale) is unloaded: its tilt is then indeterminate (overview.md §10; e.g.
 * the upper pads of a bearing without preload), and Newton only creeps
 * towards the degenerate root. Hold its degrees of freedom at their values
 * and drop them from the unknowns; the pad is reported unloaded. Returns
 * the number of pads frozen now. */
static int freeze_unloaded(tpjb_bearing *B) {
  const tpjb_case *c = &B->c;
  double Fmax = 0.0;
  for (int i = 0; i < B->n_pads; i++)
    Fmax = fmax(Fmax, fabs(B->ev[i].Q[TPJB_Q_PIVOT]));
  double W = hypot(c->operating.load[0], c->operating.load[1]);
  double Fs = fmax(Fmax, c->operating.given_position ? 0.0 : W);
  int nf = 0;
  for (int i = 0; i < B->n_pads; i++) {
    if (!c->bearing.pads[i].tilt_free || B->frozen[i]) continue;
    if (fabs(B->ev[i].Q[TPJB_Q_PIVOT]) < c->solver.newton.unloaded_tol * Fs) {
      B->frozen[i] = 1;
      if (tpjb_pivot_is_flexible(&c->bearing.pads[i].pivot))
        B->pad_q[i][1] = tpjb_pivot_deflection(&c->bearing.pads[i].pivot, 0.0);
      nf++;
    }
  }
  if (nf) tpjb__eq_build_map(B);
  return nf;
}

/* Predict each pad's cavitated set at x0 + alpha dx (scaled step in B->dx)
 * from the linearized pressure of the Jacobian evaluation at x0. */
static void predict_sets(tpjb_bearing *B, double alpha) {
  for (int i = 0; i < B->n_pads; i++) {
    double dq[TPJB_Q_COUNT] = {0};
    for (int v = 0; v < B->nv; v++) {
      const tpjb_system_dof *dv = &B->map.dof[v];
      double d = alpha * B->dx[v] * dv->x_scale;
      if (dv->pad < 0 || dv->pad == i) dq[dv->kind] = d; /* kind = film q */
    }
    tpjb_pad_predict(B->pads[i], dq);
  }
}

/* Newton step dx = -J^+ r from the truncated SVD of the scaled Jacobian.
 * A direction in which the bearing has no stiffness (the horizontal of a
 * two-pad bearing with pivots on the load line: there a journal shift is
 * exactly a pad tilt, overview.md §1) makes J singular; the step is then
 * completed in the null space so that the journal moves as little as
 * possible, which keeps it where symmetry puts it instead of drifting on
 * round-off. Destroys J. Returns the LAPACK info. */
lapack_int tpjb__eq_newton_step(tpjb_bearing *B) {
  const int n = B->nv;
  lapack_int info = LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'S', 'S', n, n, B->J,
                                        n, B->sv, B->U, n, B->VT, n,
                                        B->lswork, B->lslwork);
  if (info != 0) return info;
  double smax = B->sv[0], cut = B->c.solver.newton.svd_cut * smax;
  int rank = 0;
  for (int k = 0; k < n; k++) { /* tmp = Sigma^+ U^T (-r) */
    double d = 0;
    for (int m = 0; m < n; m++) d -= B->U[m + n * k] * B->r[m];
    B->tmp[k] = B->sv[k] > cut ? d / B->sv[k] : 0.0;
    if (B->sv[k] > cut) rank++;
  }
  for (int m = 0; m < n; m++) { /* dx = V tmp */
    double d = 0;
    for (int k = 0; k < rank; k++) d += B->VT[k + n * m] * B->tmp[k];
    B->dx[m] = d;
  }
  B->rank = rank;
  /* null-space completion: minimize the journal components of x + dx */
  int nj = 0, jv[2];
  for (int v = 0; v < n && nj < 2; v++)
    if (B->map.dof[v].pad < 0) jv[nj++] = v;
  if (rank < n && nj > 0) {
    tpjb__eq_get_x(B, B->x0);
    for (int k = rank; k < n; k++) {
      /* null vector k: row k of VT; Gram-Schmidt against earlier ones is
       * not needed since the rows of VT are orthonormal, but their journal
       * parts are not: take them one at a time on the running target */
      double a = 0, b = 0;
      for (int q = 0; q < nj; q++) {
        double nvj = B->VT[k + n * jv[q]];
        a += nvj * nvj;
        b += nvj * (B->x0[jv[q]] + B->dx[jv[q]]);
      }
      if (a < 1e-12) continue;
      double c = -b / a;
      for (int m = 0; m < n; m++) B->dx[m] += c * B->VT[k + n * m];
    }
  }
  return 0;
}

/* Newton iteration on the current unknown map from the current state, to
 * max |scaled residual| <= tol. hist (may be NULL) gets the residual per
 * iteration. allow_freeze: unloaded pads may be frozen near convergence.
 * Returns 0 when converged, else a negative status (message recorded). */
int tpjb__eq_newton(tpjb_bearing *B, tpjb_ctx *ctx, double tol, int max_iter,
                  int allow_freeze, double *hist, int *iters, double *rnorm_out,
                  long *evals) {
  const tpjb_solver_params *sp = &B->c.solver;
  const tpjb_newton_params *np = &sp->newton;
  int nv = B->nv, it = 0, st;
  double rnorm = INFINITY;
  st = tpjb__eq_evaluate(B, B->r, B->J);
  (*evals)++;
  if (st < 0 || st == 1) {
    *iters = 0;
    *rnorm_out = rnorm;
    if (st == 1)
      return TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                        "a tilting pad carries no pressure at the starting "
                        "point");
    return st;
  }
  rnorm = tpjb__eq_max_abs(B->r, nv);
  double rconv = tpjb__eq_conv_norm(B, B->r, nv); /* the convergence measure */
  double recent[TPJB__NEWTON_MAX_STALL + 1]; /* last residuals (stagnation) */
  const int nrec = TPJB__NEWTON_MAX_STALL + 1;
  for (it = 0; it < max_iter; it++) {
    if (hist && it < 64) hist[it] = rconv;
    if (rconv <= tol) break;
    /* stagnation: not halved in stall_iters iterations far from
     * convergence (a pad stuck near a spurious branch); the robust path
     * takes over (E2) */
    if (it >= np->stall_iters && rnorm > np->stall_factor * tol &&
        rnorm > 0.5 * recent[(it - np->stall_iters) % nrec]) {
      st = TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                      "no progress at iteration %d, residual %.3g", it, rnorm);
      break;
    }
    recent[it % nrec] = rnorm;
    /* Newton step J dx = -r by truncated SVD (singular values below
     * svd_cut, 1e-10, of the largest dropped), see newton_step. */
    lapack_int info = tpjb__eq_newton_step(B);
    if (info != 0) {
      st = TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                      "least-squares Newton step failed (LAPACK info %d) at "
                      "iteration %d, residual %.3g", (int)info, it, rnorm);
      break;
    }
    /* step limit (E2): STEP_LIMIT on the films (journal and pivot
     * deflections, film_step) and on the scaled tilts and pitches */
    double dmax = 0.0, de[2] = {0.0, 0.0}, du[TPJB_MAX_PADS] = {0.0};
    for (int v = 0; v < nv; v++) {
      const double d = B->dx[v] * B->map.dof[v].x_scale;
      switch (B->map.dof[v].kind) {
      case TPJB_DOF_X: de[0] = d; break;
      case TPJB_DOF_Y: de[1] = d; break;
      case TPJB_DOF_PIVOT: du[B->map.dof[v].pad] = d; break;
      default: dmax = fmax(dmax, fabs(B->dx[v]));
      }
    }
    dmax = fmax(dmax, tpjb__eq_film_step(B, de, du));
    double lim = STEP_LIMIT / (dmax > STEP_LIMIT ? dmax : STEP_LIMIT);
    tpjb__eq_get_x(B, B->x0);
    double phi0 = tpjb__eq_sumsq(B->r, nv), alpha = lim;
    int accepted = 0;
    for (int bt = 0; bt <= sp->max_backtrack; bt++) {
      for (int v = 0; v < nv; v++) B->x[v] = B->x0[v] + alpha * B->dx[v];
      /* near convergence the linearized pressure predicts the cells that
       * cavitate; far from it, it is a worse start than the last set
       * (measured: more active-set iterations) */
      if (bt == 0 && alpha * dmax < np->predict_step) predict_sets(B, alpha);
      tpjb__eq_set_x(B, B->x);
      st = tpjb__eq_evaluate(B, B->r, B->J);
      (*evals)++;
      if (st < 0 && st != TPJB_ERR_NO_SOLUTION) break;
      if (st == 0 && tpjb__eq_sumsq(B->r, nv) <= (1.0 - np->armijo * alpha) * phi0) {
        accepted = 1;
        break;
      }
      alpha *= 0.5;
    }
    if (st < 0 && st != TPJB_ERR_NO_SOLUTION) break;
    if (!accepted) {
      tpjb__eq_set_x(B, B->x0);
      int st2 = tpjb__eq_evaluate(B, B->r, B->J);
      (*evals)++;
      (void)st2;
      st = TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                      "line search failed at iteration %d, residual %.3g "
                      "(tolerance %.3g)", it, rconv, tol);
      break;
    }
    st = 0;
    if (allow_freeze && tpjb__eq_max_abs(B->r, nv) < np->freeze_residual &&
        freeze_unloaded(B)) {
      nv = B->nv; /* fewer unknowns: re-evaluate */
      st = tpjb__eq_evaluate(B, B->r, B->J);
      (*evals)++;
      if (st != 0) break;
    }
    rnorm = tpjb__eq_max_abs(B->r, nv);
    rconv = tpjb__eq_conv_norm(B, B->r, nv);
    if (rconv <= tol) {
      it++;
      break;
    }
    if (alpha * tpjb__eq_max_abs(B->dx, nv) < sp->step_tol) {
      /* the step is below solver.step_tol and the residual still above
       * tol: round-off or a kink, not an equilibrium within tolerance */
      it++;
      st = TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                      "the step fell below solver.step_tol at iteration %d "
                      "with the residual %.3g above the tolerance %.3g", it,
                      rconv, tol);
      break;
    }
  }
  *iters = it;
  *rnorm_out = rconv;
  if (st < 0) return st;
  if (rconv <= tol) return 0;
  return TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                    "no convergence in %d iterations, residual %.3g "
                    "(tolerance %.3g)", max_iter, rconv, tol);
}
