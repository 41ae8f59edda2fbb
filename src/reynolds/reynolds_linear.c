/* tpjb reynolds: the linear solves of the active-set iteration and of the
 * sensitivities: conjugate gradients preconditioned by stale factors and
 * the reuse decision (R13-R16), the direct and multigrid paths
 * (reynolds.md §3.5, §3.6).  Calls only reynolds_assemble.c and
 * reynolds_mg.c. */
#include "reynolds_impl.h"

#include <limits.h>
#include <math.h>
#include <string.h>

/* ---------------------------------------------------------------------- */
/* preconditioned conjugate gradients on stale factors (reynolds.md §3.5)  */
/* ---------------------------------------------------------------------- */

/* max(m, |v|) without the libm call of fmax (not inlined: NaN rules).  A
 * NaN is skipped here; PCG catches it in its dot products instead. */
static inline double max_abs(double m, double v) {
  const double a = fabs(v);
  return a > m ? a : m;
}

double tpjb__reynolds_norm_inf(const double *v, int n) {
  double m = 0.0;
  for (int c = 0; c < n; c++)
    m = max_abs(m, v[c]);
  return m;
}

/* res = b - A x with the current Ax; returns ||res||_inf.  A is exactly
 * symmetric (assemble writes a_LR and a_RL with the same operations), so
 * column c of the CSC arrays is row c: a gather, no scatter. */
static double residual_of(const tpjb_reynolds *r, const double *b,
                          const double *x, double *res) {
  const int *Ap = r->Ap, *Ai = r->Ai;
  const double *Ax = r->Ax;
  double m = 0.0;
  for (int c = 0; c < r->n; c++) {
    double acc = b[c];
    for (int q = Ap[c]; q < Ap[c + 1]; q++)
      acc -= Ax[q] * x[Ai[q]];
    res[c] = acc;
    m = max_abs(m, acc);
  }
  return m;
}

/* Row-wise test of a residual res = b - A x (R14): |res_c| <= PCG_ROW_RTOL
 * (sum_t |A_ct| |x_t| + |b_c|) in every row. The norm-wise test alone
 * lets the rows of a nearly closed film, whose coefficients h^3 are up to
 * 1e8 below the largest, keep a relative error of PCG_RTOL times that
 * ratio (a stale pressure there while the load is carried there). */
static int rowwise_ok(const tpjb_reynolds *r, const double *b,
                      const double *x, const double *res) {
  const int *Ap = r->Ap, *Ai = r->Ai;
  const double *Ax = r->Ax;
  for (int c = 0; c < r->n; c++) {
    double w = fabs(b[c]); /* A symmetric: row c is column c */
    for (int q = Ap[c]; q < Ap[c + 1]; q++)
      w += fabs(Ax[q]) * fabs(x[Ai[q]]);
    if (fabs(res[c]) > r->prm.pcg_row_rtol * w) return 0;
  }
  return 1;
}

/* CG rate bound (R13) of the factors for the current coefficients:
 * rho = (sqrt(kappa) - 1)/(sqrt(kappa) + 1), kappa = max/min over the faces
 * of G / G_factored (a bound on cond(M^-1 A) for the same active set). */
double tpjb__reynolds_drift_rho(const tpjb_reynolds *r) {
  const int nx = r->grid.nx, nz = r->grid.nz;
  double lo = HUGE_VAL, hi = 0.0;
  for (int j = 0; j < nz; j++)
    for (int i = 0; i < nx + (r->grid.periodic_x ? 0 : 1); i++) {
      const int f = i + (nx + 1) * j;
      const double q = r->gx[f] / r->gxf[f];
      lo = q < lo ? q : lo;
      hi = q > hi ? q : hi;
    }
  for (int f = 0; f < r->nfz; f++) {
    const double q = r->gz[f] / r->gzf[f];
    lo = q < lo ? q : lo;
    hi = q > hi ? q : hi;
  }
  if (!(lo > 0.0) || !isfinite(hi)) return 1.0;
  const double sk = sqrt(hi / lo);
  return (sk - 1.0) / (sk + 1.0);
}

/* Applications PCG is expected to need (R15): the CG bound
 * 2 rho^k <= need for the coefficient drift, plus 1.5 per cell of a set
 * m cells off the factored one (each changed cell adds up to two outlying
 * eigenvalues; measured: about 1.5 iterations per cell). */
static int predict_applications(double rho, double need, int m) {
  if (!(rho < 1.0)) return INT_MAX / 4;
  double k = 1.0;
  if (rho > 0.0 && need < 2.0) k = fmax(1.0, ceil(log(0.5 * need) / log(rho)));
  k += ceil(1.5 * m);
  return k < INT_MAX / 4 ? (int)k : INT_MAX / 4;
}

/* Solve A x = b (A = current Ax) by conjugate gradients preconditioned with
 * the numeric factors in r->numeric, which belong to an earlier matrix of
 * the same pattern: SPD, so M^-1 = klu_solve is SPD (to round-off) and CG
 * applies (R13).  x holds the start on entry (replaced by 0 when that is
 * worse than 0) and the iterate on exit; the active set of A is m cells
 * off the factored one; ratio0 estimates ||A|| ||x|| / ||b|| of the solution
 * for the prediction when the start is 0.  Converged when the true
 * residual satisfies
 * ||b - A x||_inf <= PCG_RTOL (||A|| ||x|| + ||b||)  (R14).  Returns the
 * preconditioner applications used (0 when the start already passes), -2
 * when the prediction (R15) exceeds kcap (nothing spent), or -1 when not
 * converged within kcap applications, when the rate so far predicts far
 * more than kcap (R15), or on breakdown. */
static int pcg_solve(tpjb_reynolds *r, const double *b, double *x, int kcap,
                     int m, double ratio0) {
  const int n = r->n;
  double *res = r->rr, *z = r->zz, *d = r->dd, *q = r->qq;
  const int *Ap = r->Ap, *Ai = r->Ai;
  const double *Ax = r->Ax;
  const double tol = r->prm.pcg_rtol, an = r->anorm;
  const double bn = tpjb__reynolds_norm_inf(b, n);
  double rn = residual_of(r, b, x, res);
  if (!(rn <= bn)) { /* the start is worse than x = 0 (or not finite) */
    memset(x, 0, (size_t)n * sizeof(double));
    memcpy(res, b, (size_t)n * sizeof(double));
    rn = bn;
  }
  double xn = tpjb__reynolds_norm_inf(x, n);
  if (rn <= tol * (an * xn + bn) && rowwise_ok(r, b, x, res)) return 0;
  const double need =
      xn > 0.0 ? tol * (an * xn + bn) / rn : tol * (1.0 + ratio0);
  if (predict_applications(r->rho, need, m) > kcap) return -2;
  double rz = 0.0, rn1 = rn;
  for (int k = 1; k <= kcap; k++) {
    /* z = M^-1 res, one klu_solve with the stale factors */
    memcpy(z, res, (size_t)n * sizeof(double));
    r->stats.solves++;
    r->stats.preconditioned_iterations++;
    if (!klu_solve(r->symbolic, r->numeric, n, 1, z, &r->common)) return -1;
    double rz_new = 0.0;
    for (int c = 0; c < n; c++)
      rz_new += res[c] * z[c];
    if (!(rz_new > 0.0) || !isfinite(rz_new)) return -1; /* breakdown */
    if (k == 1) {
      memcpy(d, z, (size_t)n * sizeof(double));
    } else {
      const double beta = rz_new / rz;
      for (int c = 0; c < n; c++)
        d[c] = z[c] + beta * d[c];
    }
    rz = rz_new;
    double dq = 0.0; /* q = A d (gather, A symmetric), dq = d' A d */
    for (int c = 0; c < n; c++) {
      double acc = 0.0;
      for (int t = Ap[c]; t < Ap[c + 1]; t++)
        acc += Ax[t] * d[Ai[t]];
      q[c] = acc;
      dq += d[c] * acc;
    }
    if (!(dq > 0.0) || !isfinite(dq)) return -1;
    const double alpha = rz / dq;
    xn = rn = 0.0;
    for (int c = 0; c < n; c++) {
      x[c] += alpha * d[c];
      res[c] -= alpha * q[c];
      xn = max_abs(xn, x[c]);
      rn = max_abs(rn, res[c]);
    }
    if (!isfinite(xn) || !isfinite(rn)) return -1;
    const double target = tol * (an * xn + bn);
    if (rn <= target) {
      /* confirm with the true residual, which replaces the recursive one
       * (they drift apart by round-off) if the iteration goes on */
      rn = residual_of(r, b, x, res);
      if (rn <= target && rowwise_ok(r, b, x, res)) return k;
    }
    /* (R15) give up early when the mean rate since the first application
     * (the first step, from M^-1 b or the start, is no guide) predicts a
     * total far beyond the cap: rho = (rn_k / rn_1)^(1/(k-1)),
     * K = k + ln(target / rn_k) / ln(rho) > kcap (1 + 4/k) */
    if (k == 1) rn1 = rn;
    if (k >= 3 && k < kcap) {
      if (!(rn < rn1)) return -1;
      const double K = k + (k - 1) * log(target / rn) / log(rn / rn1);
      if (K > kcap * (1.0 + 4.0 / k)) return -1;
    }
  }
  return -1;
}

/* Cap on the applications of one PCG (R15): reuse_max_iter, and no more
 * than the refactorization plus solve it replaces. */
static int pcg_cap(const tpjb_reynolds *r, const tpjb_reynolds_bc *bc) {
  int kcap = bc->reuse_max_iter;
  const double kref = ceil(r->refactor_cost + 1.0);
  if (kref < kcap) kcap = kref < 2.0 ? 2 : (int)kref;
  return kcap;
}

static int set_distance(const tpjb_reynolds *r, const unsigned char *set) {
  int m = 0;
  for (int c = 0; c < r->n; c++)
    m += set[c] != r->cavf[c];
  return m;
}

/* Solve the current system A x = b by PCG on the stale factors if allowed
 * and promising (R15).  set is A's active set, x the start, ratio0 as in
 * pcg_solve.  Returns the applications used, or a negative value:
 * refactor. */
int tpjb__reynolds_try_reuse(tpjb_reynolds *r, const tpjb_reynolds_bc *bc,
                     const unsigned char *set, const double *b, double *x,
                     double ratio0) {
  if (!bc->reuse_factorization || !r->numeric || !r->fact_solver || r->refresh)
    return -2;
  const int kcap = pcg_cap(r, bc);
  const int m = set_distance(r, set);
  if (m >= kcap) return -2; /* set moved too far: not worth a try */
  const int k = pcg_solve(r, b, x, kcap, m, ratio0);
  if (k == -2) return k; /* predicted too expensive, nothing spent */
  if (k < 0) {
    r->stats.reuse_rejected++;
    return k;
  }
  r->stats.refactorizations_avoided++;
  /* Ski rental on a set mismatch: factors of a set m cells off cost about
   * m extra applications in every system solved with them; once that has
   * added up to a refactorization (R + 1 solves), the next system
   * refactors (a fresh preconditioner) instead of trying PCG. */
  if (m > 0) {
    r->stale_penalty += m < k ? m : k;
    if (r->stale_penalty > r->refactor_cost + 1.0) r->refresh = 1;
  }
  return k;
}

/* The factors now belong to the current Ax, of active set `set`. */
void tpjb__reynolds_mark_factored(tpjb_reynolds *r, const unsigned char *set) {
  r->fact_solver = r->fact_current = 1;
  r->refresh = 0;
  r->stale_penalty = 0.0;
  r->rho = 0.0;
  memcpy(r->cavf, set, (size_t)r->n);
  memcpy(r->gxf, r->gx, (size_t)r->nfx * sizeof(double));
  memcpy(r->gzf, r->gz, (size_t)r->nfz * sizeof(double));
}

/* Expected applications of one PCG sensitivity from 0 with the current
 * factors, for the active set `set` (R16). */
int tpjb__reynolds_predict_sensitivity(const tpjb_reynolds *r,
                               const unsigned char *set) {
  return predict_applications(r->rho,
                              r->prm.pcg_rtol * (1.0 + r->sens_ratio),
                              set_distance(r, set));
}

/* ---------------------------------------------------------------------- */
/* solve: primal-dual active set (Hintermueller, Ito, Kunisch 2002)        */
/* ---------------------------------------------------------------------- */

int tpjb__reynolds_check_bc(const tpjb_reynolds_bc *bc, tpjb_ctx *ctx) {
  if (!bc) return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "reynolds: NULL bc");
  if (!isfinite(bc->p_lead) || !isfinite(bc->p_trail) ||
      !isfinite(bc->p_side) || !isfinite(bc->p_cav))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "reynolds: boundary pressures must be finite (p_lead = "
                      "%g, p_trail = %g, p_side = %g, p_cav = %g Pa)",
                      bc->p_lead, bc->p_trail, bc->p_side, bc->p_cav);
  if (bc->max_iter < 1)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "reynolds: max_iter = %d must be >= 1", bc->max_iter);
  if (!(bc->r_tol >= 0.0) || !isfinite(bc->r_tol))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "reynolds: r_tol = %g must be >= 0 and finite",
                      bc->r_tol);
  if (bc->reuse_factorization && bc->reuse_max_iter < 1)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "reynolds: reuse_max_iter = %d must be >= 1 when "
                      "reuse_factorization is set",
                      bc->reuse_max_iter);
  if (bc->linear_solver < TPJB_REYNOLDS_LINEAR_AUTO ||
      bc->linear_solver > TPJB_REYNOLDS_LINEAR_MULTIGRID)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "reynolds: linear_solver = %d must be 0 (auto), 1 "
                      "(direct) or 2 (multigrid)",
                      bc->linear_solver);
  if (!(bc->mg_rtol >= 0.0 && bc->mg_rtol < 1.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "reynolds: mg_rtol = %g must be in [0, 1)", bc->mg_rtol);
  if (bc->mg_max_iter < 0)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "reynolds: mg_max_iter = %d must be >= 0",
                      bc->mg_max_iter);
  return TPJB_SUCCESS;
}

/* Path of a solve: the requested one, or for auto the one of create. */
int tpjb__reynolds_pick_path(const tpjb_reynolds *r, const tpjb_reynolds_bc *bc) {
  if (bc->linear_solver != TPJB_REYNOLDS_LINEAR_AUTO) return bc->linear_solver;
  return r->auto_mg ? TPJB_REYNOLDS_LINEAR_MULTIGRID
                    : TPJB_REYNOLDS_LINEAR_DIRECT;
}

/* Build the structures of a path not built at create (once per solver;
 * the only allocation of a solve). Allocation through the creating
 * context, errors to the caller's. */
int tpjb__reynolds_ensure_path(tpjb_reynolds *r, int path, tpjb_ctx *ctx) {
  if (path == TPJB_REYNOLDS_LINEAR_DIRECT) {
    if (r->symbolic) return TPJB_SUCCESS;
    return tpjb__reynolds_direct_setup(r, ctx);
  }
  if (r->mg) return TPJB_SUCCESS;
  int st = tpjb__mg_create(r->grid.nx, r->grid.nz, r->grid.periodic_x, r->dx,
                           r->dz, r->ctx, &r->mg);
  if (!st) {
    r->sguess = tpjb_calloc(r->ctx, (size_t)TPJB__REYNOLDS_SENS_MEMORY * r->n,
                            sizeof(double));
    if (!r->sguess) {
      tpjb__mg_destroy(&r->mg);
      st = TPJB_ERR_NOMEM;
    }
  }
  if (st)
    return TPJB_ERROR(ctx, st,
                      "reynolds: building the multigrid hierarchy of the %d x "
                      "%d grid failed: %s",
                      r->grid.nx, r->grid.nz, tpjb_ctx_message(r->ctx));
  return TPJB_SUCCESS;
}

/* Numbers of the hierarchy for the current level-0 operator (R18-R20). */
int tpjb__reynolds_mg_numeric(tpjb_reynolds *r, tpjb_ctx *ctx) {
  const int st = tpjb__mg_setup(r->mg, ctx);
  if (st) return st;
  r->stats.mg_setups++;
  r->mg_current = 1;
  return TPJB_SUCCESS;
}

static double mg_rtol_of(const tpjb_reynolds_bc *bc) {
  return bc->mg_rtol > 0.0 ? bc->mg_rtol : TPJB__REYNOLDS_MG_RTOL;
}
static int mg_max_iter_of(const tpjb_reynolds_bc *bc) {
  return bc->mg_max_iter > 0 ? bc->mg_max_iter : TPJB__REYNOLDS_MG_MAX_ITER;
}

/* Solve the current system A x = b of active set `set` on the multigrid
 * path: PCG preconditioned by the V-cycle from the start in x (R20), to
 * mg_rtol; if that fails, KLU on the same matrix (built on first use).
 * b is not changed (it may not alias x). */
int tpjb__reynolds_mg_system(tpjb_reynolds *r, const tpjb_reynolds_bc *bc,
                     const unsigned char *set, const double *b, double *x,
                     tpjb_ctx *ctx) {
  int k = 0;
  const int ok =
      tpjb__mg_pcg(r->mg, b, x, mg_rtol_of(bc), 0.0, r->anorm,
                   mg_max_iter_of(bc), r->rr, r->zz, r->dd, r->qq, &k) == 0;
  r->stats.mg_iterations += k;
  if (ok) {
    r->stats.mg_systems++;
    r->stats.mg_last_iterations = k;
    if (k > r->stats.mg_max_iterations) r->stats.mg_max_iterations = k;
    return TPJB_SUCCESS;
  }
  /* fallback: never taken in the tests; kept for degenerate input */
  r->stats.mg_fallbacks++;
  int st = tpjb__reynolds_ensure_path(r, TPJB_REYNOLDS_LINEAR_DIRECT, ctx);
  if (st) return st;
  if (!r->fact_current) { /* else: factored by an earlier fallback */
    tpjb__reynolds_assemble_csc(r, set);
    if ((st = tpjb__reynolds_factorize(r, ctx))) {
      r->fact_solver = 0;
      return st;
    }
    tpjb__reynolds_mark_factored(r, set);
  }
  memcpy(x, b, (size_t)r->n * sizeof(double));
  r->stats.solves++;
  if (!klu_solve(r->symbolic, r->numeric, r->n, 1, x, &r->common))
    return TPJB_ERROR(ctx, TPJB_ERR_INTERNAL,
                      "reynolds: klu_solve failed (KLU status %d)",
                      r->common.status);
  return TPJB_SUCCESS;
}

/* Start of the first system of a solve on the multigrid path, into pw:
 * the last solution, or the prediction of tpjb_reynolds_predict when that
 * has the smaller residual (both exact on the cavitated rows). */
void tpjb__reynolds_mg_start(tpjb_reynolds *r, int hinted, double p_cav) {
  const int n = r->n;
  memcpy(r->pw, r->p, (size_t)n * sizeof(double));
  if (!hinted) return;
  double *a = r->rr, *b = r->zz;
  for (int c = 0; c < n; c++) {
    a[c] = r->cavw[c] ? p_cav : r->p[c];
    b[c] = r->cavw[c] ? p_cav : r->ppred[c];
    if (!isfinite(b[c])) return; /* a set hint, not a pressure */
  }
  double ra = 0.0, rb = 0.0;
  tpjb__mg_matvec(r->mg, a, r->dd);
  tpjb__mg_matvec(r->mg, b, r->qq);
  for (int c = 0; c < n; c++) {
    ra = fmax(ra, fabs(r->bw[c] - r->dd[c]));
    rb = fmax(rb, fabs(r->bw[c] - r->qq[c]));
  }
  if (rb < ra) memcpy(r->pw, b, (size_t)n * sizeof(double));
}

/* One active-set system on the direct path (R10, R13-R16): PCG on stale
 * factors when allowed and promising, else refactorization and one solve.
 * The iterate goes to r->pw. */
int tpjb__reynolds_direct_system(tpjb_reynolds *r, const tpjb_reynolds_bc *bc,
                         int it, int *reuse, tpjb_ctx *ctx) {
  const int n = r->n;
  const double p_cav = bc->p_cav;
  int st;
  tpjb__reynolds_assemble(r, r->cavw, p_cav, r->bw); /* (R10) */
  int solved = 0;
  if (*reuse && r->numeric && r->fact_solver) {
    /* start: the previous iterate (first iteration: the last solution),
     * exact on the cavitated rows */
    if (it == 1) memcpy(r->pw, r->p, (size_t)n * sizeof(double));
    for (int c = 0; c < n; c++)
      if (r->cavw[c]) r->pw[c] = p_cav;
    if (it == 1 && r->sens_per_solve > 0) {
      /* (R16) d sensitivities are expected after this solve (as many
       * as after the previous one).  PCG path: this system by PCG, then
       * the sensitivities by PCG or by one refactorization; direct
       * path: refactor now, every sensitivity one solve.  Costs in
       * solves, with k_s, k predicted by (R15). */
      const double R = r->refactor_cost + 1.0,
                   c = TPJB__REYNOLDS_PCG_ITER_COST;
      const int d = r->sens_per_solve;
      const double an = r->anorm, bn = tpjb__reynolds_norm_inf(r->bw, n);
      const double rn = residual_of(r, r->bw, r->pw, r->rr);
      const double need = r->prm.pcg_rtol *
                          (an * tpjb__reynolds_norm_inf(r->pw, n) + bn) / fmax(rn, 1e-300);
      const int m = set_distance(r, r->cavw);
      const double ks = tpjb__reynolds_predict_sensitivity(r, r->cavw);
      const double kp = predict_applications(r->rho, need, m);
      const double sens_pcg = fmin(c * d * ks, R - 1.0 + d);
      if (c * kp + sens_pcg >= R + d) *reuse = 0;
    }
    if (*reuse) solved = tpjb__reynolds_try_reuse(r, bc, r->cavw, r->bw, r->pw, 0.0) >= 0;
  }
  if (!solved) {
    if ((st = tpjb__reynolds_factorize(r, ctx))) {
      r->fact_solver = 0; /* numeric freed */
      return st;
    }
    tpjb__reynolds_mark_factored(r, r->cavw);
    memcpy(r->pw, r->bw, (size_t)n * sizeof(double));
    r->stats.solves++;
    if (!klu_solve(r->symbolic, r->numeric, n, 1, r->pw, &r->common))
      return TPJB_ERROR(ctx, TPJB_ERR_INTERNAL,
                        "reynolds: klu_solve failed (KLU status %d)",
                        r->common.status);
  }
  return TPJB_SUCCESS;
}
