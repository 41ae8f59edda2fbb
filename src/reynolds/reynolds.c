/* tpjb reynolds: cell-centred finite volumes for the generalized Reynolds
 * equation on one pad, Reynolds (Swift-Stieber) cavitation as a linear
 * complementarity problem solved by a primal-dual active set method, KLU
 * for the linear algebra.  overview.md §3, §10; docs/theory/reynolds.md gives
 * the numbered equations (R1)-(R12) cited in the comments.
 *
 * Per solve: conductances, diagonal and full-film right side once (R4-R6);
 * per active-set iteration: assemble the reduced matrix on the fixed
 * pattern (R10), solve it, one residual sweep (R3), one set update (R9).
 * The solve is either conjugate gradients preconditioned by the numeric
 * factors of an earlier matrix, to a relative residual of 1e-15 (R13-R15,
 * when bc.reuse_factorization), or one klu_refactor + one klu_solve.
 * Sensitivities solve with the final matrix the same way (R16).  No
 * allocation after create, except the fallback klu_factor when a
 * refactorization is rejected (never for valid input). */
#include "reynolds_impl.h"
#include "reynolds_kernels.h"

#include <limits.h>
#include <math.h>
#include <string.h>

/* ---------------------------------------------------------------------- */
/* create / destroy                                                        */
/* ---------------------------------------------------------------------- */

void tpjb_reynolds_bc_default(tpjb_reynolds_bc *bc) {
  if (!bc) return;
  memset(bc, 0, sizeof *bc);
  bc->max_iter = 100;
  bc->r_tol = 1e-10;
  bc->reuse_factorization = 1;
  bc->reuse_max_iter = 8;
  bc->linear_solver = TPJB_REYNOLDS_LINEAR_AUTO;
  bc->mg_rtol = TPJB__REYNOLDS_MG_RTOL;
  bc->mg_max_iter = TPJB__REYNOLDS_MG_MAX_ITER;
}

const char *tpjb_reynolds_linear_solver_name(int solver) {
#define TPJB_REYNOLDS_X_(constant, value, name)                                \
  if (solver == (value)) return name;
  TPJB_REYNOLDS_LINEAR_SOLVERS(TPJB_REYNOLDS_X_)
#undef TPJB_REYNOLDS_X_
  return NULL;
}

int tpjb_reynolds_linear_solver_of_name(const char *name) {
  if (!name) return -1;
#define TPJB_REYNOLDS_X_(constant, value, str)                                 \
  if (!strcmp(name, str)) return value;
  TPJB_REYNOLDS_LINEAR_SOLVERS(TPJB_REYNOLDS_X_)
#undef TPJB_REYNOLDS_X_
  return -1;
}

void tpjb_reynolds_params_default(tpjb_reynolds_params *p) {
  if (!p) return;
  p->pcg_rtol = TPJB__REYNOLDS_PCG_RTOL_DEFAULT;
  p->pcg_row_rtol = TPJB__REYNOLDS_PCG_ROW_RTOL_DEFAULT;
  p->rcond_min = TPJB__REYNOLDS_RCOND_MIN_DEFAULT;
  p->seam_rtol = TPJB__REYNOLDS_SEAM_RTOL_DEFAULT;
  p->pin_release = TPJB__REYNOLDS_PIN_RELEASE_DEFAULT;
}

/* v in (0, hi] (open at hi when hi_open); NaN fails */
static int param_in(tpjb_ctx *ctx, const char *name, double v, double hi,
                    int hi_open) {
  if (v > 0.0 && (hi_open ? v < hi : v <= hi)) return TPJB_SUCCESS;
  return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                    "reynolds: %s = %g must be in (0, %g%c", name, v, hi,
                    hi_open ? ')' : ']');
}

int tpjb_reynolds_set_params(tpjb_reynolds *r, const tpjb_reynolds_params *p,
                             tpjb_ctx *ctx) {
  if (!r || !p || !ctx)
    return ctx ? TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                            "reynolds: set_params needs a solver and params")
               : TPJB_ERR_INPUT;
  int st = param_in(ctx, "pcg_rtol", p->pcg_rtol, 1e-6, 0);
  if (!st) st = param_in(ctx, "pcg_row_rtol", p->pcg_row_rtol, 1e-6, 0);
  if (!st) st = param_in(ctx, "rcond_min", p->rcond_min, 1e-3, 0);
  if (!st) st = param_in(ctx, "seam_rtol", p->seam_rtol, 1e-2, 0);
  if (!st) st = param_in(ctx, "pin_release", p->pin_release, 1.0, 1);
  if (st) return st;
  r->prm = *p;
  return TPJB_SUCCESS;
}

const tpjb_reynolds_params *tpjb_reynolds_params_of(const tpjb_reynolds *r) {
  return &r->prm;
}

void tpjb_reynolds_destroy(tpjb_reynolds **rp) {
  if (!rp || !*rp) return;
  tpjb_reynolds *r = *rp;
  tpjb_ctx *ctx = r->ctx;
  if (r->numeric) klu_free_numeric(&r->numeric, &r->common);
  if (r->symbolic) klu_free_symbolic(&r->symbolic, &r->common);
  tpjb__mg_destroy(&r->mg);
  tpjb__jfo_destroy(r);
  void *arrays[] = {r->kx,      r->kz,       r->cx,      r->s,       r->p,
                    r->cav,     r->qx,       r->qz,      r->gx,      r->gz,
                    r->diag,    r->f0,       r->pw,      r->rw,      r->qxw,
                    r->qzw,     r->cavw,     r->cavh,    r->Ap,      r->Ai,
                    r->Ax,      r->pos_diag, r->posx_lr, r->posx_rl, r->posz_sn,
                    r->posz_ns, r->bw,       r->rr,      r->zz,      r->dd,
                    r->qq,      r->cavf,     r->gxf,     r->gzf,     r->cavp,
                    r->ppred,   r->sguess,   r->pin};
  for (size_t a = 0; a < sizeof arrays / sizeof arrays[0]; a++)
    tpjb_free(ctx, arrays[a]);
  tpjb_free(ctx, r);
  *rp = NULL;
}
int tpjb_reynolds_create(const tpjb_reynolds_grid *grid, tpjb_ctx *ctx,
                         tpjb_reynolds **out) {
  if (out) *out = NULL;
  if (!out || !ctx)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "reynolds: NULL %s",
                      out ? "context" : "output pointer");
  if (!grid) return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "reynolds: NULL grid");
  if (grid->nx < 2 || grid->nz < 2)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "reynolds: grid nx = %d, nz = %d; both must be >= 2",
                      grid->nx, grid->nz);
  if (!(grid->lx > 0.0) || !(grid->lz > 0.0) || !isfinite(grid->lx) ||
      !isfinite(grid->lz))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "reynolds: grid lx = %g m, lz = %g m; both must be "
                      "positive and finite",
                      grid->lx, grid->lz);
  /* 5 (nx+1) (nz+1) bounds every array length, including nnz */
  if ((long long)(grid->nx + 1) * (grid->nz + 1) > INT_MAX / 5)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "reynolds: grid %d x %d is too large for int indices",
                      grid->nx, grid->nz);

  tpjb_reynolds *r = tpjb_calloc(ctx, 1, sizeof *r);
  if (!r) return TPJB_ERR_NOMEM;
  r->ctx = ctx;
  r->grid = *grid;
  tpjb_reynolds_params_default(&r->prm);
  r->grid.periodic_x = grid->periodic_x ? 1 : 0;
  const int nx = grid->nx, nz = grid->nz;
  r->n = nx * nz;
  r->nfx = (nx + 1) * nz;
  r->nfz = nx * (nz + 1);
  r->dx = grid->lx / nx;
  r->dz = grid->lz / nz;
  tpjb_reynolds_bc_default(&r->bc);
  const size_t n = (size_t)r->n, nfx = (size_t)r->nfx, nfz = (size_t)r->nfz;
  const size_t sd = sizeof(double);

#define ALLOC(field, count, size)                                              \
  do {                                                                         \
    r->field = tpjb_calloc(ctx, (count), (size));                              \
    if (!r->field) goto nomem;                                                 \
  } while (0)
  ALLOC(kx, nfx, sd);
  ALLOC(cx, nfx, sd);
  ALLOC(kz, nfz, sd);
  ALLOC(s, n, sd);
  ALLOC(p, n, sd);
  ALLOC(cav, n, 1);
  ALLOC(qx, nfx, sd);
  ALLOC(qz, nfz, sd);
  ALLOC(gx, nfx, sd);
  ALLOC(gz, nfz, sd);
  ALLOC(diag, n, sd);
  ALLOC(f0, n, sd);
  ALLOC(pw, n, sd);
  ALLOC(rw, n, sd);
  ALLOC(qxw, nfx, sd);
  ALLOC(qzw, nfz, sd);
  ALLOC(cavw, n, 1);
  ALLOC(cavh, n, 1);
  ALLOC(bw, n, sd);
  ALLOC(rr, n, sd);
  ALLOC(zz, n, sd);
  ALLOC(dd, n, sd);
  ALLOC(qq, n, sd);
  ALLOC(cavp, n, 1);
  ALLOC(pin, n, 1);
  ALLOC(ppred, n, sd);

  /* The path of auto (reynolds.md §3.6): multigrid from
   * TPJB_REYNOLDS_MG_AUTO_CELLS cells on when the hierarchy is fit; only
   * that path's structures are built here, the other's at the first
   * solve that asks for it. */
  int st = TPJB_SUCCESS;
  if (r->n >= TPJB_REYNOLDS_MG_AUTO_CELLS) {
    st = tpjb__mg_create(nx, nz, r->grid.periodic_x, r->dx, r->dz, ctx, &r->mg);
    if (st == TPJB_ERR_NOMEM) goto nomem;
    if (st == TPJB_SUCCESS && tpjb__mg_good(r->mg)) {
      r->auto_mg = 1;
      ALLOC(sguess, (size_t)TPJB__REYNOLDS_SENS_MEMORY * n, sd);
    } else {
      tpjb__mg_destroy(&r->mg);
    }
    if (st) tpjb_ctx_clear(ctx); /* a KLU failure there only means: direct */
    st = TPJB_SUCCESS;
  }
#undef ALLOC
  if (!r->auto_mg) st = tpjb__reynolds_direct_setup(r, ctx);
  if (st) {
    tpjb_reynolds_destroy(&r);
    return st;
  }
  *out = r;
  return TPJB_SUCCESS;

nomem:
  tpjb_reynolds_destroy(&r);
  return TPJB_ERR_NOMEM; /* recorded by tpjb_calloc */
}

const tpjb_reynolds_grid *tpjb_reynolds_grid_of(const tpjb_reynolds *r) {
  return r ? &r->grid : NULL;
}
int tpjb_reynolds_set_coefficients(tpjb_reynolds *r, const double *kx,
                                   const double *kz, const double *cx,
                                   const double *s, tpjb_ctx *ctx) {
  if (!r)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "reynolds: NULL solver");
  const size_t nx = (size_t)r->grid.nx, nz = (size_t)r->grid.nz;
  const size_t nfx = (nx + 1) * nz, nfz = nx * (nz + 1), nc = nx * nz;
  /* copied: the solver owns its matrix data (docs/dev/code.md rule 7) */
  if (kx) memcpy(r->kx, kx, sizeof(double) * nfx);
  else memset(r->kx, 0, sizeof(double) * nfx);
  if (kz) memcpy(r->kz, kz, sizeof(double) * nfz);
  else memset(r->kz, 0, sizeof(double) * nfz);
  if (cx) memcpy(r->cx, cx, sizeof(double) * nfx);
  else memset(r->cx, 0, sizeof(double) * nfx);
  if (s) memcpy(r->s, s, sizeof(double) * nc);
  else memset(r->s, 0, sizeof(double) * nc);
  return TPJB_SUCCESS;
}
const double *tpjb_reynolds_pressure(const tpjb_reynolds *r) {
  return r ? r->p : NULL;
}
const unsigned char *tpjb_reynolds_cavitated(const tpjb_reynolds *r) {
  return r ? r->cav : NULL;
}
const tpjb_reynolds_stats *tpjb_reynolds_stats_of(const tpjb_reynolds *r) {
  return r ? &r->stats : NULL;
}
void tpjb_reynolds_set_symmetric_z0(tpjb_reynolds *r, int on) {
  if (!r) return;
  r->symmetric_z0 = on ? 1 : 0;
  r->warm = r->hinted = 0;
}

void tpjb_reynolds_reset(tpjb_reynolds *r) {
  if (r) r->warm = r->hinted = 0;
}

int tpjb_reynolds_pin_cavitated(tpjb_reynolds *r, int cell, tpjb_ctx *ctx) {
  if (!r) return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "reynolds: NULL solver");
  if (cell < 0 || cell >= r->n)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "reynolds: cell %d to pin outside 0..%d", cell, r->n - 1);
  if (!r->pin[cell]) r->n_pinned++;
  r->pin[cell] = PIN_CAV;
  return TPJB_SUCCESS;
}

int tpjb_reynolds_freeze_set(tpjb_reynolds *r, tpjb_ctx *ctx) {
  if (!r) return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "reynolds: NULL solver");
  for (int c = 0; c < r->n; c++) {
    if (!r->pin[c]) r->n_pinned++;
    r->pin[c] = r->cav[c] ? PIN_FROZEN_CAV : PIN_FROZEN_FREE;
  }
  return TPJB_SUCCESS;
}

void tpjb_reynolds_unpin_all(tpjb_reynolds *r) {
  if (!r || !r->n_pinned) return;
  memset(r->pin, 0, (size_t)r->n);
  r->n_pinned = 0;
}

const unsigned char *tpjb_reynolds_pinned(const tpjb_reynolds *r) {
  return r ? r->pin : NULL;
}

/* Start set of the next solve: the last set (or full film), plus the cells
 * whose predicted pressure is below p_cav. A cell that should leave the
 * set is found by the active-set iteration as usual. */
void tpjb_reynolds_predict(tpjb_reynolds *r, const double *p_pred,
                           double p_cav) {
  if (!r || !p_pred) return;
  for (int c = 0; c < r->n; c++)
    r->cavh[c] = (r->warm && r->cav[c]) || p_pred[c] < p_cav;
  memcpy(r->ppred, p_pred, (size_t)r->n * sizeof(double));
  r->hinted = 1;
}

int tpjb_reynolds_solve(tpjb_reynolds *r, const tpjb_reynolds_bc *bc,
                        tpjb_ctx *ctx) {
  if (!r) return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "reynolds: NULL solver");
  int st = tpjb__reynolds_check_bc(bc, ctx);
  if (st) return st;
  if ((st = tpjb__reynolds_check_coefficients(r, ctx))) return st;
  const int path = tpjb__reynolds_pick_path(r, bc);
  if ((st = tpjb__reynolds_ensure_path(r, path, ctx))) return st;

  const int n = r->n, nx = r->grid.nx;
  const double p_cav = bc->p_cav;
  /* scale of the pressure differences in the tolerance of (R9) */
  double pb = fabs(bc->p_side - p_cav);
  if (!r->grid.periodic_x)
    pb = fmax(pb, fmax(fabs(bc->p_lead - p_cav), fabs(bc->p_trail - p_cav)));

  tpjb__reynolds_face_conductances(r);
  tpjb__reynolds_full_film_rhs(r, bc);
  if (r->hinted)
    memcpy(r->cavw, r->cavh, (size_t)n); /* predicted set */
  else if (r->warm)
    memcpy(r->cavw, r->cav, (size_t)n);
  else
    memset(r->cavw, 0, (size_t)n); /* first solve: full film */
  if (r->n_pinned) /* (R22) pinned cells are cavitated in every iterate */
    for (int c = 0; c < n; c++)
      if (r->pin[c]) r->cavw[c] = r->pin[c] != PIN_FROZEN_FREE;

  r->sens_per_solve = r->sens_count; /* (R16) */
  r->sens_count = 0;
  r->mg_sens_calls = 0;
  const int hinted = r->hinted;
  r->hinted = 0;        /* a hint serves one solve */
  r->have_solution = 0; /* the factors are about to change */
  r->path = path;
  r->stats.linear_solver = path;
  r->stats.mg_levels = r->mg ? tpjb__mg_levels(r->mg) : 0;
  int changes = 0;
  int reuse = bc->reuse_factorization != 0;
  if (path == TPJB_REYNOLDS_LINEAR_DIRECT && r->numeric && r->fact_solver)
    r->rho = tpjb__reynolds_drift_rho(r); /* (R13) */
  /* cycling guard (R21): hash and size of the current set, those of the
   * sets of the preceding iterations, monotone updates once one recurs */
  unsigned long long hash = 0;
  int size = 0, nhist = 0, monotone = 0;
  for (int c = 0; c < n; c++)
    if (r->cavw[c]) hash ^= tpjb__reynolds_set_key(c), size++;
  for (int it = 1; it <= bc->max_iter; it++) {
    if (path == TPJB_REYNOLDS_LINEAR_MULTIGRID) {
      tpjb__reynolds_assemble_rhs(r, r->cavw, p_cav, r->bw); /* (R10) */
      tpjb__reynolds_assemble_mg(r, r->cavw);
      if ((st = tpjb__reynolds_mg_numeric(r, ctx))) return st;
      /* start: the previous iterate; first: the last solution, or the
       * predicted pressure when it has the smaller residual; exact on
       * the cavitated rows */
      if (it == 1) tpjb__reynolds_mg_start(r, hinted, p_cav);
      for (int c = 0; c < n; c++)
        if (r->cavw[c]) r->pw[c] = p_cav;
      if ((st = tpjb__reynolds_mg_system(r, bc, r->cavw, r->bw, r->pw, ctx))) return st;
    } else if ((st = tpjb__reynolds_direct_system(r, bc, it, &reuse, ctx))) {
      return st;
    }
    double pscale = pb;
    for (int c = 0; c < n; c++) {
      if (r->cavw[c]) r->pw[c] = p_cav; /* the constraint itself, exact */
      if (!isfinite(r->pw[c]))
        return TPJB_ERROR(ctx, TPJB_ERR_SINGULAR,
                          "reynolds: non-finite pressure at cell (i, j) = "
                          "(%d, %d) after the solve",
                          c % nx, c / nx);
      pscale = fmax(pscale, fabs(r->pw[c] - p_cav));
    }
    /* r = A p - f of the full operator: net outflow + s dx dz   (R3) */
    tpjb__reynolds_cell_balance(r, r->kx, r->kz, r->cx, r->s, r->pw, bc, r->qxw, r->qzw,
                 r->rw);
    /* Set update (R9), the HIK test lambda + c (p_cav - p) > 0 with
     * c = a_cc: on a cavitated cell lambda = r_c and p = p_cav, on a free
     * cell lambda = 0.  A cavitated cell is kept unless its multiplier is
     * negative beyond round-off (never, once the guard (R21) has switched
     * to monotone updates); a free cell enters when p < p_cav. */
    const double tau = bc->r_tol * pscale;
    r->hist_hash[nhist % TPJB__REYNOLDS_CYCLE_MEMORY] = hash;
    r->hist_size[nhist % TPJB__REYNOLDS_CYCLE_MEMORY] = size;
    nhist++;
    memcpy(r->cavp, r->cavw, (size_t)n);
    changes = 0;
    for (int c = 0; c < n; c++) {
      const unsigned char was = r->cavw[c];
      /* (R22) a cell held cavitated that would take more than the
       * release fraction of the pressure scale is not degenerate: freed */
      if (r->pin[c] == PIN_CAV &&
          -r->rw[c] > r->prm.pin_release * pscale * r->diag[c]) {
        r->pin[c] = 0;
        r->n_pinned--;
        r->stats.pins_released++;
      }
      if (r->pin[c] == PIN_FROZEN_FREE) continue; /* never in the set */
      r->cavw[c] = was ? (monotone || r->pin[c] ||
                          !(r->rw[c] < -tau * r->diag[c]))
                       : r->pw[c] < p_cav;
      if (r->cavw[c] != was) {
        changes++;
        hash ^= tpjb__reynolds_set_key(c);
        size += was ? -1 : 1;
      }
    }
    if (changes > 0 && !monotone &&
        tpjb__reynolds_cycle_guard(r->cavp, r->cavw, n, r->hist_hash,
                                   r->hist_size, nhist, &hash, &size,
                                   &changes)) {
      /* (R21) the set recurs: from here on cells only enter; this update
       * keeps the cells it released */
      monotone = 1;
      r->stats.cycles_detected++;
    }
    if (changes == 0) { /* converged: commit outputs */
      double res = 0.0, dual = 0.0, pin_dual = 0.0;
      int ncav = 0;
      for (int c = 0; c < n; c++) {
        if (r->cavw[c]) {
          ncav++;
          if (r->rw[c] < 0.0 && pscale > 0.0)
            dual = fmax(dual, -r->rw[c] / (r->diag[c] * pscale));
          if (r->pin[c] && r->rw[c] < 0.0) /* (R22) */
            pin_dual = fmax(pin_dual, -r->rw[c] / r->diag[c]);
        } else {
          if (r->pin[c] && r->pw[c] < p_cav) /* (R22) held free */
            pin_dual = fmax(pin_dual, p_cav - r->pw[c]);
          res = fmax(res, fabs(r->rw[c]));
        }
      }
      memcpy(r->p, r->pw, (size_t)n * sizeof(double));
      memcpy(r->cav, r->cavw, (size_t)n);
      memcpy(r->qx, r->qxw, (size_t)r->nfx * sizeof(double));
      memcpy(r->qz, r->qzw, (size_t)r->nfz * sizeof(double));
      r->stats.iterations = it;
      r->stats.n_cavitated = ncav;
      r->stats.residual = res;
      r->stats.dual_violation = dual;
      r->stats.n_pinned = r->n_pinned;
      r->stats.pinned_pressure = pin_dual;
      r->bc = *bc;
      r->have_solution = 1; /* factors are those of the final set */
      r->warm = 1;
      return TPJB_SUCCESS;
    }
  }
  return TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                    "reynolds: cavitation set still changing after %d "
                    "active-set iterations (%d cells changed in the last)",
                    bc->max_iter, changes);
}

/* ---------------------------------------------------------------------- */
/* sensitivity, flows                                                      */
/* ---------------------------------------------------------------------- */

static int sensitivity_solve(tpjb_reynolds *r, double *dp, tpjb_ctx *ctx);

int tpjb_reynolds_sensitivity(tpjb_reynolds *r, const double *dkx,
                              const double *dkz, const double *dcx,
                              const double *ds, double *dp, tpjb_ctx *ctx) {
  if (!r || !dp)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "reynolds: NULL %s",
                      r ? "dp" : "solver");
  if (!r->have_solution)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "reynolds: sensitivity needs a successful solve first "
                      "(none, or the last solve failed)");
  /* A dp = df/dq - (dA/dq) p = -d(A p - f)/dq at fixed p, on the free set;
   * dp = 0 on cavitated cells (rows a_cc dp_c = 0)           (R11, R12) */
  tpjb__reynolds_cell_balance(r, dkx, dkz, dcx, ds, r->p, &r->bc, NULL, NULL, dp);
  for (int c = 0; c < r->n; c++)
    dp[c] = r->cav[c] ? 0.0 : -dp[c];
  return sensitivity_solve(r, dp, ctx);
}

/* A dp = b (b in dp, 0 on the cavitated cells) with the last solve's
 * matrix: the paths of tpjb_reynolds_sensitivity */
static int sensitivity_solve(tpjb_reynolds *r, double *dp, tpjb_ctx *ctx) {
  if (r->path == TPJB_REYNOLDS_LINEAR_MULTIGRID) {
    /* multigrid path: PCG from 0 with the hierarchy of the final matrix,
     * to the solve's tolerance (R20) */
    memcpy(r->bw, dp, (size_t)r->n * sizeof(double));
    /* start: the same-numbered sensitivity after the previous solve (a
     * start worse than 0 is replaced by 0 in the PCG) */
    const int k = r->mg_sens_calls++;
    double *keep = k < TPJB__REYNOLDS_SENS_MEMORY
                       ? r->sguess + (size_t)k * r->n
                       : NULL;
    if (keep && r->sguess_ok[k]) {
      for (int c = 0; c < r->n; c++)
        dp[c] = r->cav[c] ? 0.0 : keep[c];
    } else {
      memset(dp, 0, (size_t)r->n * sizeof(double));
    }
    const int st = tpjb__reynolds_mg_system(r, &r->bc, r->cav, r->bw, dp, ctx);
    if (st) {
      r->have_solution = 0;
      return st;
    }
    for (int c = 0; c < r->n; c++)
      if (r->cav[c]) dp[c] = 0.0;
    if (keep) {
      memcpy(keep, dp, (size_t)r->n * sizeof(double));
      r->sguess_ok[k] = 1;
    }
    return TPJB_SUCCESS;
  }
  r->sens_count++;
  const double bn = tpjb__reynolds_norm_inf(dp, r->n);
  if (!r->fact_current) {
    /* The factors belong to an earlier matrix (the last solve ended on a
     * PCG iteration): PCG on the current Ax from 0, or refactor it, after
     * which every further sensitivity of this matrix is one solve (R16).
     * With R = refactorization + solve in solves, k the predicted
     * applications (R15) at c solves each and d the sensitivities still
     * expected for this matrix (as many as after the previous solve):
     * PCG when c d k <= R - 1 + d, and only while the PCG sensitivities of
     * this matrix have spent no more than R (ski rental). */
    const double R = r->refactor_cost + 1.0, c = TPJB__REYNOLDS_PCG_ITER_COST;
    const int d = r->sens_per_solve - r->sens_count + 1 > 1
                      ? r->sens_per_solve - r->sens_count + 1
                      : 1;
    const int k = tpjb__reynolds_predict_sensitivity(r, r->cav);
    if (c * d * k <= R - 1.0 + d && c * (r->sens_spent + k) <= R) {
      memcpy(r->bw, dp, (size_t)r->n * sizeof(double));
      memset(dp, 0, (size_t)r->n * sizeof(double));
      const int kk = tpjb__reynolds_try_reuse(r, &r->bc, r->cav, r->bw, dp, r->sens_ratio);
      if (kk >= 0) {
        r->sens_spent += kk;
        if (bn > 0.0) r->sens_ratio = r->anorm * tpjb__reynolds_norm_inf(dp, r->n) / bn;
        for (int q = 0; q < r->n; q++)
          if (r->cav[q]) dp[q] = 0.0;
        return TPJB_SUCCESS;
      }
      memcpy(dp, r->bw, (size_t)r->n * sizeof(double)); /* refactor */
    }
    const int st = tpjb__reynolds_factorize(r, ctx);
    if (st) {
      r->fact_solver = 0;
      r->have_solution = 0; /* no factors left */
      return st;
    }
    tpjb__reynolds_mark_factored(r, r->cav);
  }
  r->stats.solves++;
  if (!klu_solve(r->symbolic, r->numeric, r->n, 1, dp, &r->common))
    return TPJB_ERROR(ctx, TPJB_ERR_INTERNAL,
                      "reynolds: klu_solve failed (KLU status %d)",
                      r->common.status);
  for (int c = 0; c < r->n; c++)
    if (r->cav[c]) dp[c] = 0.0;
  if (bn > 0.0) r->sens_ratio = r->anorm * tpjb__reynolds_norm_inf(dp, r->n) / bn;
  return TPJB_SUCCESS;
}

void tpjb_reynolds_edge_flows(const tpjb_reynolds *r, double *lead,
                              double *trail, double *side) {
  double ql = 0.0, qt = 0.0, qs = 0.0;
  if (r) {
    const int nx = r->grid.nx, nz = r->grid.nz;
    for (int j = 0; j < nz; j++) {
      ql += r->qx[(nx + 1) * j];      /* along +x into the pad at x = 0 */
      qt += r->qx[(nx + 1) * j + nx]; /* along +x out at x = lx */
    }
    for (int i = 0; i < nx; i++)
      qs += r->qz[i + nx * nz] - r->qz[i]; /* out at z = lz and z = 0 (R7) */
  }
  if (lead) *lead = ql;
  if (trail) *trail = qt;
  if (side) *side = qs;
}

int tpjb_reynolds_boundary_sensitivity(tpjb_reynolds *r, double d_lead,
                                       double d_trail, double *dp,
                                       tpjb_ctx *ctx) {
  if (!r || !dp)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "reynolds: NULL %s",
                      r ? "dp" : "solver");
  if (!r->have_solution)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "reynolds: sensitivity needs a successful solve first "
                      "(none, or the last solve failed)");
  /* the boundary values enter A p - f through the edge faces only: its
   * derivative is the balance of p = 0 with the changes as the boundary
   * values and no Couette flow or source (R11) */
  tpjb_reynolds_bc bc = r->bc;
  bc.p_lead = r->grid.periodic_x ? 0.0 : d_lead;
  bc.p_trail = r->grid.periodic_x ? 0.0 : d_trail;
  bc.p_side = 0.0;
  memset(r->pw, 0, (size_t)r->n * sizeof(double));
  tpjb__reynolds_cell_balance(r, r->kx, r->kz, NULL, NULL, r->pw, &bc, NULL,
                              NULL, dp);
  for (int c = 0; c < r->n; c++)
    dp[c] = r->cav[c] ? 0.0 : -dp[c];
  return sensitivity_solve(r, dp, ctx);
}

void tpjb_reynolds_edge_flow_response(tpjb_reynolds *r, const double *dkx,
                                      const double *dkz, const double *dcx,
                                      const double *dp, double d_lead,
                                      double d_trail, double *lead,
                                      double *trail, double *side) {
  double ql = 0.0, qt = 0.0, qs = 0.0;
  if (r && r->have_solution) {
    const int nx = r->grid.nx, nz = r->grid.nz;
    /* the face flows are bilinear in the coefficients and (p, boundary
     * values) plus the Couette term: their change is that of the
     * coefficients at the solution's p and boundary values plus that of
     * p and the boundary values at the solution's coefficients */
    for (int pass = 0; pass < 2; pass++) {
      if (pass == 0 && !dkx && !dkz && !dcx) continue;
      if (pass == 1 && !dp && d_lead == 0.0 && d_trail == 0.0) continue;
      tpjb_reynolds_bc bc = r->bc;
      const double *p = r->p;
      if (pass == 1) {
        bc.p_lead = d_lead;
        bc.p_trail = d_trail;
        bc.p_side = 0.0;
        if (dp) {
          p = dp;
        } else {
          memset(r->pw, 0, (size_t)r->n * sizeof(double));
          p = r->pw;
        }
      }
      tpjb__reynolds_cell_balance(r, pass ? r->kx : dkx, pass ? r->kz : dkz,
                                  pass ? NULL : dcx, NULL, p, &bc, r->qxw,
                                  r->qzw, r->rw);
      for (int j = 0; j < nz; j++) {
        ql += r->qxw[(nx + 1) * j];
        qt += r->qxw[(nx + 1) * j + nx];
      }
      for (int i = 0; i < nx; i++) qs += r->qzw[i + nx * nz] - r->qzw[i];
    }
  }
  if (lead) *lead = ql;
  if (trail) *trail = qt;
  if (side) *side = qs;
}

void tpjb_reynolds_face_fluxes(const tpjb_reynolds *r, double *qx, double *qz) {
  if (!r) return;
  if (qx)
    for (int f = 0; f < r->nfx; f++)
      qx[f] = r->qx[f] / r->dz;
  if (qz)
    for (int f = 0; f < r->nfz; f++)
      qz[f] = r->qz[f] / r->dx;
}
