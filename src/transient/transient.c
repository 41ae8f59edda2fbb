/* The mechanical transient of a bearing system with SUNDIALS IDA.
 * docs/theory/transient.md T1-T4. */
#include "tpjb/transient.h"

#include <ida/ida.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdio.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

struct tpjb_transient {
  tpjb_system *S;
  tpjb_ctx *ctx;            /* the context of the running call */
  tpjb_ctx *actx;           /* the context of create (its allocator) */
  tpjb_transient_params p;
  tpjb_system_map map;
  int n;                    /* map.n; the state has 2 n entries */
  double m_j;               /* journal mass, kg */
  /* work arrays, allocated once (docs/dev/code.md rule 8) */
  double *M;                /* n x n mass with m_j, column-major */
  double *F, *dFdx, *dFdv;  /* n, n x n, n x n */
  tpjb_pad_eval *ev;        /* n_pads */
  SUNContext sun;
  void *ida;
  N_Vector y, yp, id, atol;
  SUNMatrix J;
  SUNLinearSolver LS;
  long residuals, jacobians;
  int status;               /* first tpjb error of a callback */
  double t_fail;
};

void tpjb_transient_params_default(tpjb_transient_params *p) {
  memset(p, 0, sizeof *p);
  p->rtol = 1e-6;
  p->atol = 0.0;
  p->rate_scale = 0.0;
  p->journal_mass = 0.0;
  p->gravity = 9.80665;
  p->pad_inertia = 1;
  p->max_steps = 20000;
  p->h_max = 0.0;
}

/* A failed evaluation in an IDA callback: the first error is kept with its
 * time; a closed film at a trial state is recoverable (IDA retries with a
 * smaller step), anything else stops the run. */
static int callback_failed(tpjb_transient *tr, int st, double t) {
  if (!tr->status) {
    tr->status = st;
    tr->t_fail = t;
  }
  return st == TPJB_ERR_NO_SOLUTION ? 1 : -1;
}

/* G = [x' - v; M v' - F(x, v, t)], transient.md T2. */
static int residual_fn(realtype t, N_Vector yy, N_Vector yp, N_Vector rr,
                       void *user) {
  tpjb_transient *tr = user;
  const int n = tr->n;
  const double *y = N_VGetArrayPointer(yy), *d = N_VGetArrayPointer(yp);
  double *r = N_VGetArrayPointer(rr);
  tr->residuals++;
  int st = tpjb_system_residual(tr->S, &tr->map, y, y + n, t, tr->F, NULL,
                                NULL, tr->ev, tr->ctx);
  if (st < 0) return callback_failed(tr, st, t);
  for (int i = 0; i < n; i++) r[i] = d[i] - y[n + i];
  for (int i = 0; i < n; i++) {
    double s = -tr->F[i];
    for (int k = 0; k < n; k++) s += tr->M[i + n * k] * d[n + k];
    r[n + i] = s;
  }
  return 0;
}

/* dG/dy + cj dG/dy' = [[cj I, -I], [-dF/dx, cj M - dF/dv]], T3. */
static int jacobian_fn(realtype t, realtype cj, N_Vector yy, N_Vector yp,
                       N_Vector rr, SUNMatrix Jm, void *user, N_Vector t1,
                       N_Vector t2, N_Vector t3) {
  (void)yp; (void)rr; (void)t1; (void)t2; (void)t3;
  tpjb_transient *tr = user;
  const int n = tr->n, N = 2 * n;
  const double *y = N_VGetArrayPointer(yy);
  tr->jacobians++;
  int st = tpjb_system_residual(tr->S, &tr->map, y, y + n, t, tr->F,
                                tr->dFdx, tr->dFdv, tr->ev, tr->ctx);
  if (st < 0) return callback_failed(tr, st, t);
  double *A = SUNDenseMatrix_Data(Jm); /* column-major, leading dim N */
  memset(A, 0, sizeof(double) * (size_t)N * (size_t)N);
  for (int i = 0; i < n; i++) {
    A[i + (size_t)N * i] = cj;
    A[i + (size_t)N * (n + i)] = -1.0;
  }
  for (int c = 0; c < n; c++)
    for (int r = 0; r < n; r++) {
      A[(n + r) + (size_t)N * c] = -tr->dFdx[r + n * c];
      A[(n + r) + (size_t)N * (n + c)] =
          cj * tr->M[r + n * c] - tr->dFdv[r + n * c];
    }
  return 0;
}

void tpjb_transient_destroy(tpjb_transient **trp) {
  if (!trp || !*trp) return;
  tpjb_transient *tr = *trp;
  tpjb_ctx *ctx = tr->actx;
  if (tr->ida) IDAFree(&tr->ida);
  if (tr->LS) SUNLinSolFree(tr->LS);
  if (tr->J) SUNMatDestroy(tr->J);
  if (tr->y) N_VDestroy(tr->y);
  if (tr->yp) N_VDestroy(tr->yp);
  if (tr->id) N_VDestroy(tr->id);
  if (tr->atol) N_VDestroy(tr->atol);
  if (tr->sun) SUNContext_Free(&tr->sun);
  tpjb_free(ctx, tr->M);
  tpjb_free(ctx, tr->F);
  tpjb_free(ctx, tr->dFdx);
  tpjb_free(ctx, tr->dFdv);
  tpjb_free(ctx, tr->ev);
  tpjb_free(ctx, tr);
  *trp = NULL;
}

int tpjb_transient_create(tpjb_system *S, const tpjb_system_map_spec *spec,
                          const tpjb_transient_params *p, tpjb_ctx *ctx,
                          tpjb_transient **out) {
  if (!S || !out)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient: NULL argument");
  *out = NULL;
  tpjb_transient_params defaults;
  if (!p) {
    tpjb_transient_params_default(&defaults);
    p = &defaults;
  }
  if (!(p->rtol > 0.0 && p->rtol < 1.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient: rtol must be in (0, 1) (got %g)", p->rtol);
  if (!(p->gravity > 0.0) && !(p->journal_mass > 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient: gravity must be > 0 (got %g m/s^2)",
                      p->gravity);
  const int np = tpjb_system_n_pads(S);
  tpjb_system_map_spec dspec;
  if (!spec) {
    memset(&dspec, 0, sizeof dspec);
    dspec.journal = 1;
    spec = &dspec; /* fixed pads are held by the map itself */
  }
  if (spec->slopes)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient: journal slopes as degrees of freedom need "
                      "the rotor's transverse inertia (not yet supported)");
  if (!spec->journal)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient: the journal X, Y must be degrees of freedom");

  tpjb_transient *tr = tpjb_calloc(ctx, 1, sizeof *tr);
  if (!tr) return TPJB_ERR_NOMEM;
  tr->S = S;
  tr->ctx = tr->actx = ctx;
  tr->p = *p;
  if (!(tr->p.atol > 0.0)) tr->p.atol = 1e-3 * tr->p.rtol;
  if (tr->p.max_steps <= 0) tr->p.max_steps = 20000;
  tpjb_system_map_build(S, spec, &tr->map);
  const int n = tr->n = tr->map.n, N = 2 * n;
  double W[4];
  tpjb_system_load(S, 0.0, W);
  tr->m_j = p->journal_mass > 0.0 ? p->journal_mass
                                  : hypot(W[0], W[1]) / p->gravity;
  if (!(tr->m_j > 0.0)) {
    tpjb_transient_destroy(&tr);
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient: journal mass must be > 0 (got %g kg; "
                      "no load to take |W|/g from)", p->journal_mass);
  }
  const size_t nn = (size_t)n * (size_t)n;
  tr->M = tpjb_calloc(ctx, nn, sizeof(double));
  tr->F = tpjb_calloc(ctx, (size_t)n, sizeof(double));
  tr->dFdx = tpjb_calloc(ctx, nn, sizeof(double));
  tr->dFdv = tpjb_calloc(ctx, nn, sizeof(double));
  tr->ev = tpjb_calloc(ctx, (size_t)(np > 0 ? np : 1), sizeof(tpjb_pad_eval));
  if (!tr->M || !tr->F || !tr->dFdx || !tr->dFdv || !tr->ev) {
    tpjb_transient_destroy(&tr);
    return TPJB_ERR_NOMEM;
  }
  /* mass: the pads' (T1), the journal's on X, Y */
  if (p->pad_inertia) tpjb_system_mass(S, &tr->map, NULL, tr->M);
  for (int i = 0; i < n; i++) {
    tpjb_dof_kind k = tr->map.dof[i].kind;
    if (k == TPJB_DOF_X || k == TPJB_DOF_Y) tr->M[i + n * i] = tr->m_j;
  }

  int fail = SUNContext_Create(NULL, &tr->sun) != 0;
  if (!fail) {
    tr->y = N_VNew_Serial(N, tr->sun);
    tr->yp = N_VNew_Serial(N, tr->sun);
    tr->id = N_VNew_Serial(N, tr->sun);
    tr->atol = N_VNew_Serial(N, tr->sun);
    tr->J = SUNDenseMatrix(N, N, tr->sun);
    fail = !tr->y || !tr->yp || !tr->id || !tr->atol || !tr->J;
  }
  if (!fail) {
    tr->LS = SUNLinSol_Dense(tr->y, tr->J, tr->sun);
    tr->ida = IDACreate(tr->sun);
    fail = !tr->LS || !tr->ida;
  }
  if (!fail) {
    N_VConst(0.0, tr->y);
    N_VConst(0.0, tr->yp);
    N_VConst(1.0, tr->atol);
    fail = IDAInit(tr->ida, residual_fn, 0.0, tr->y, tr->yp) != IDA_SUCCESS ||
           IDASetUserData(tr->ida, tr) != IDA_SUCCESS ||
           IDASVtolerances(tr->ida, tr->p.rtol, tr->atol) != IDA_SUCCESS ||
           IDASetLinearSolver(tr->ida, tr->LS, tr->J) != IDA_SUCCESS ||
           IDASetJacFn(tr->ida, jacobian_fn) != IDA_SUCCESS ||
           IDASetMaxNumSteps(tr->ida, tr->p.max_steps) != IDA_SUCCESS ||
           (tr->p.h_max > 0.0 &&
            IDASetMaxStep(tr->ida, tr->p.h_max) != IDA_SUCCESS);
  }
  /* differential components (T2): every x; v where its row of M is not
   * zero (a massless pad's velocity is algebraic) */
  if (!fail) {
    double *id = N_VGetArrayPointer(tr->id);
    for (int i = 0; i < n; i++) {
      id[i] = 1.0;
      double mrow = 0.0;
      for (int k = 0; k < n; k++) mrow += fabs(tr->M[i + n * k]);
      id[n + i] = mrow > 0.0 ? 1.0 : 0.0;
    }
    fail = IDASetId(tr->ida, tr->id) != IDA_SUCCESS;
  }
  if (fail) {
    tpjb_transient_destroy(&tr);
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM,
                      "transient: SUNDIALS IDA set-up failed (%d states)", N);
  }
  *out = tr;
  return TPJB_SUCCESS;
}

const tpjb_system_map *tpjb_transient_map(const tpjb_transient *tr) {
  return &tr->map;
}

double tpjb_transient_journal_mass(const tpjb_transient *tr) { return tr->m_j; }

void tpjb_transient_base_state(const tpjb_transient *tr, double *x) {
  tpjb_system_gather(&tr->map, tpjb_system_state_of(tr->S), x);
}

static int fail_status(tpjb_transient *tr, int flag, double t,
                       tpjb_ctx *ctx) {
  if (tr->status == TPJB_ERR_NO_SOLUTION) {
    char msg[1024];
    snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
    return TPJB_ERROR(ctx, TPJB_ERR_NO_SOLUTION,
                      "transient at t = %.9g s: %s", tr->t_fail, msg);
  }
  if (tr->status < 0 && flag == IDA_RES_FAIL) {
    char msg[1024];
    snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
    return TPJB_ERROR(ctx, tr->status, "transient at t = %.9g s: %s",
                      tr->t_fail, msg);
  }
  return TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                    "transient: IDA failed at t = %.9g s: %s (flag %d)", t,
                    IDAGetReturnFlagName(flag), flag);
}

int tpjb_transient_run(tpjb_transient *tr, double t0, const double *x0,
                       const double *v0, double t_end, double dt_out,
                       tpjb_transient_output_fn fn, void *user,
                       tpjb_transient_stats *stats, tpjb_ctx *ctx) {
  if (!tr || !x0)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient: NULL argument");
  if (!(t_end > t0) || !(dt_out > 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient: need t_end > t0 and dt_out > 0 (got t0 = "
                      "%g s, t_end = %g s, dt_out = %g s)", t0, t_end, dt_out);
  const double wall0 = tpjb_wall_time();
  const long fact0 = tpjb_system_factorizations(tr->S);
  const int n = tr->n;
  tr->ctx = ctx;
  tr->status = 0;
  tr->residuals = tr->jacobians = 0;
  if (stats) memset(stats, 0, sizeof *stats);
  double *y = N_VGetArrayPointer(tr->y), *yp = N_VGetArrayPointer(tr->yp);
  memcpy(y, x0, sizeof(double) * (size_t)n);
  for (int i = 0; i < n; i++) y[n + i] = v0 ? v0[i] : 0.0;

  /* absolute tolerances (T4): the rate scale from the journal's film
   * stiffness at the initial state unless given */
  double rate = tr->p.rate_scale;
  if (!(rate > 0.0)) {
    tr->jacobians++;
    int st = tpjb_system_residual(tr->S, &tr->map, y, y + n, t0, tr->F,
                                  tr->dFdx, tr->dFdv, tr->ev, ctx);
    if (st < 0) return st;
    double k = 0.0;
    int nk = 0;
    for (int i = 0; i < n; i++) {
      tpjb_dof_kind kd = tr->map.dof[i].kind;
      if (kd == TPJB_DOF_X || kd == TPJB_DOF_Y) {
        k += fabs(tr->dFdx[i + n * i]);
        nk++;
      }
    }
    rate = nk ? sqrt(k / nk / tr->m_j) : 0.0;
    if (!(rate > 0.0)) rate = 1.0;
  }
  double *at = N_VGetArrayPointer(tr->atol);
  for (int i = 0; i < n; i++) {
    at[i] = tr->p.atol * tr->map.dof[i].x_scale;
    at[n + i] = at[i] * rate;
  }
  N_VConst(0.0, tr->yp);
  for (int i = 0; i < n; i++) yp[i] = y[n + i];
  int flag = IDAReInit(tr->ida, t0, tr->y, tr->yp);
  if (flag == IDA_SUCCESS)
    flag = IDASVtolerances(tr->ida, tr->p.rtol, tr->atol);
  /* consistent v' (and algebraic v of massless pads) at t0 */
  if (flag == IDA_SUCCESS) {
    const double t1 = t0 + fmin(dt_out, t_end - t0);
    flag = IDACalcIC(tr->ida, IDA_YA_YDP_INIT, t1);
    if (flag == IDA_SUCCESS) flag = IDAGetConsistentIC(tr->ida, tr->y, tr->yp);
  }
  if (flag != IDA_SUCCESS) return fail_status(tr, flag, t0, ctx);
  IDASetStopTime(tr->ida, t_end);

  int rc = TPJB_SUCCESS, stop = 0;
  double t = t0;
  long samples = 0;
  if (fn) {
    samples++;
    stop = fn(t0, n, y, y + n, user);
  }
  for (long k = 1; !stop; k++) {
    double tout = t0 + (double)k * dt_out;
    if (tout > t_end * (1.0 + 1e-14)) break;
    if (tout > t_end) tout = t_end;
    flag = IDASolve(tr->ida, tout, &t, tr->y, tr->yp, IDA_NORMAL);
    if (flag < 0) {
      rc = fail_status(tr, flag, t, ctx);
      break;
    }
    /* a closed film at a trial state that smaller steps avoided is not
     * the run's error */
    if (tr->status) {
      tr->status = 0;
      tpjb_ctx_clear(ctx);
    }
    if (fn) {
      samples++;
      stop = fn(t, n, y, y + n, user);
    }
    if (tout >= t_end) break;
  }
  if (stats) {
    long v = 0;
    IDAGetNumSteps(tr->ida, &v);
    stats->steps = v;
    IDAGetNumErrTestFails(tr->ida, &v);
    stats->rejected = v;
    IDAGetNumNonlinSolvConvFails(tr->ida, &v);
    stats->nonlinear_fails = v;
    stats->residuals = tr->residuals;
    stats->jacobians = tr->jacobians;
    stats->factorizations = tpjb_system_factorizations(tr->S) - fact0;
    stats->samples = samples;
    stats->t_final = t;
    stats->wall = tpjb_wall_time() - wall0;
  }
  return rc;
}
