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
/* geometry helpers                                                       */
/* ---------------------------------------------------------------------- */

/* Cells on either side of x-face (i, j): *L (at x - dx/2) and *R (at
 * x + dx/2), -1 for the Dirichlet side of a boundary face.  Returns 0 for
 * the periodic alias face i = nx (not a face of its own), else 1. */
static int xface_cells(const tpjb_reynolds *r, int i, int j, int *L, int *R) {
  const int nx = r->grid.nx;
  if (r->grid.periodic_x) {
    if (i == nx) return 0;
    *L = (i == 0 ? nx - 1 : i - 1) + nx * j; /* wrap: x = 0 == x = lx */
    *R = i + nx * j;
    return 1;
  }
  *L = i > 0 ? i - 1 + nx * j : -1;
  *R = i < nx ? i + nx * j : -1;
  return 1;
}

/* Cells on either side of z-face (i, j): *S (z - dz/2), *N (z + dz/2). */
static void zface_cells(const tpjb_reynolds *r, int i, int j, int *S, int *N) {
  const int nx = r->grid.nx, nz = r->grid.nz;
  *S = j > 0 ? i + nx * (j - 1) : -1;
  *N = j < nz ? i + nx * j : -1;
}

/* Index in Ax of entry (row, col); -1 if absent (cannot happen for the
 * 5-point pattern built below). */
static int csc_find(const int *Ap, const int *Ai, int row, int col) {
  for (int q = Ap[col]; q < Ap[col + 1]; q++)
    if (Ai[q] == row) return q;
  return -1;
}

/* ---------------------------------------------------------------------- */
/* discrete fluxes: the one definition used by residual, flows, sensitivity */
/* ---------------------------------------------------------------------- */

/* out_c = sum over the faces of cell c of the outward mass flow
 *         + s_c dx dz                                    (R3), kg/s
 * = (A p - f)_c of the full-film system.  Face flows (R2) use kx, kz, cx on
 * the faces; boundary faces take the half-cell gradient to the Dirichlet
 * value (R4).  Any of kx, kz, cx, s may be NULL (zero): with the derivative
 * arrays this is d(A p - f)/dq at fixed p (R12).  qx, qz (face flows along
 * +x, +z, kg/s) may be NULL. */
static void cell_balance(const tpjb_reynolds *r, const double *kx,
                         const double *kz, const double *cx, const double *s,
                         const double *p, const tpjb_reynolds_bc *bc,
                         double *qx, double *qz, double *out) {
  const int nx = r->grid.nx, nz = r->grid.nz, n = r->n;
  const double dx = r->dx, dz = r->dz, area = dx * dz;
  for (int c = 0; c < n; c++)
    out[c] = s ? s[c] * area : 0.0;
  for (int j = 0; j < nz; j++) {
    for (int i = 0; i <= nx; i++) {
      const int f = i + (nx + 1) * j;
      int L, R;
      if (!xface_cells(r, i, j, &L, &R)) { /* periodic alias of face 0 */
        if (qx) qx[f] = qx[(nx + 1) * j];
        continue;
      }
      const int bnd = L < 0 || R < 0;
      const double g =
          kx ? tpjb__fv_conductance(kx[f], dz, bnd ? 0.5 * dx : dx) : 0.0;
      const double pL = L >= 0 ? p[L] : bc->p_lead;  /* x = 0 face */
      const double pR = R >= 0 ? p[R] : bc->p_trail; /* x = lx face */
      const double Q = tpjb__fv_face_flow(g, pL, pR, cx ? cx[f] : 0.0, dz);
      if (qx) qx[f] = Q;
      if (L >= 0) out[L] += Q; /* leaves L */
      if (R >= 0) out[R] -= Q; /* enters R */
    }
  }
  for (int j = 0; j <= nz; j++) {
    for (int i = 0; i < nx; i++) {
      const int f = i + nx * j;
      int S, N;
      zface_cells(r, i, j, &S, &N);
      const int bnd = S < 0 || N < 0;
      const double g = (kz && !(j == 0 && r->symmetric_z0))
                           ? tpjb__fv_conductance(kz[f], dx, bnd ? 0.5 * dz : dz)
                           : 0.0; /* symmetry plane: no flux */
      const double pS = S >= 0 ? p[S] : bc->p_side;
      const double pN = N >= 0 ? p[N] : bc->p_side;
      const double Q = tpjb__fv_face_flow(g, pS, pN, 0.0, dx);
      if (qz) qz[f] = Q;
      if (S >= 0) out[S] += Q;
      if (N >= 0) out[N] -= Q;
    }
  }
}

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

/* 5-point pattern of A in CSC, rows sorted, duplicates merged (periodic
 * nx = 2: west and east neighbours coincide).  Column c holds c and its
 * W, E, S, N neighbours; A is structurally symmetric. */
static void build_pattern(tpjb_reynolds *r) {
  const int nx = r->grid.nx, nz = r->grid.nz, per = r->grid.periodic_x;
  int q = 0;
  for (int j = 0; j < nz; j++) {
    for (int i = 0; i < nx; i++) {
      const int c = i + nx * j;
      int rows[5], m = 0;
      rows[m++] = c;
      if (i > 0)
        rows[m++] = c - 1;
      else if (per)
        rows[m++] = c + nx - 1;
      if (i < nx - 1)
        rows[m++] = c + 1;
      else if (per)
        rows[m++] = c - (nx - 1);
      if (j > 0) rows[m++] = c - nx;
      if (j < nz - 1) rows[m++] = c + nx;
      for (int a = 1; a < m; a++) /* insertion sort, m <= 5 */
        for (int b = a; b > 0 && rows[b - 1] > rows[b]; b--) {
          const int t = rows[b];
          rows[b] = rows[b - 1];
          rows[b - 1] = t;
        }
      r->Ap[c] = q;
      for (int a = 0; a < m; a++)
        if (a == 0 || rows[a] != rows[a - 1]) r->Ai[q++] = rows[a];
    }
  }
  r->Ap[r->n] = q;
  r->nnz = q;
  for (int c = 0; c < r->n; c++)
    r->pos_diag[c] = csc_find(r->Ap, r->Ai, c, c);
  for (int j = 0; j < nz; j++)
    for (int i = 0; i <= nx; i++) {
      const int f = i + (nx + 1) * j;
      int L = -1, R = -1;
      r->posx_lr[f] = r->posx_rl[f] = -1;
      if (!xface_cells(r, i, j, &L, &R) || L < 0 || R < 0) continue;
      r->posx_lr[f] = csc_find(r->Ap, r->Ai, L, R); /* a_LR: row L, col R */
      r->posx_rl[f] = csc_find(r->Ap, r->Ai, R, L);
    }
  for (int j = 0; j <= nz; j++)
    for (int i = 0; i < nx; i++) {
      const int f = i + nx * j;
      int S, N;
      zface_cells(r, i, j, &S, &N);
      r->posz_sn[f] = r->posz_ns[f] = -1;
      if (S < 0 || N < 0) continue;
      r->posz_sn[f] = csc_find(r->Ap, r->Ai, S, N);
      r->posz_ns[f] = csc_find(r->Ap, r->Ai, N, S);
    }
}

/* Structures of the direct path: symbolic analysis once (BTF + AMD on the
 * fixed pattern), then one numeric factorization with partial pivoting of
 * a model matrix of the pattern (diagonal: the column's entry count,
 * off-diagonals -1; strictly diagonally dominant).  Every A the solver
 * meets is an SPD M-matrix on the same pattern, for which the diagonal
 * pivots chosen here stay valid, so solves only refactor (no allocation).
 * KLU allocates through SuiteSparse's allocator, not the context's. */
/* The arrays of the direct path (CSC pattern and its positions, the
 * conductances and set of the last factorization), allocated through the
 * creating context and the pattern built, once; the multigrid path does
 * not need them (reynolds.md §3.6). */
static int direct_alloc(tpjb_reynolds *r, tpjb_ctx *ctx) {
  if (r->pattern_built) return TPJB_SUCCESS;
  const size_t n = (size_t)r->n, nfx = (size_t)r->nfx, nfz = (size_t)r->nfz;
  const size_t nnz_max = 5 * n, sd = sizeof(double), si = sizeof(int);
  struct {
    void **ptr;
    size_t count, size;
  } arr[] = {{(void **)&r->Ap, n + 1, si},      {(void **)&r->Ai, nnz_max, si},
             {(void **)&r->Ax, nnz_max, sd},    {(void **)&r->pos_diag, n, si},
             {(void **)&r->posx_lr, nfx, si},   {(void **)&r->posx_rl, nfx, si},
             {(void **)&r->posz_sn, nfz, si},   {(void **)&r->posz_ns, nfz, si},
             {(void **)&r->cavf, n, 1},         {(void **)&r->gxf, nfx, sd},
             {(void **)&r->gzf, nfz, sd}};
  for (size_t a = 0; a < sizeof arr / sizeof arr[0]; a++) {
    if (*arr[a].ptr) continue; /* from an earlier attempt */
    *arr[a].ptr = tpjb_calloc(r->ctx, arr[a].count, arr[a].size);
    if (!*arr[a].ptr) {
      if (ctx == r->ctx) return TPJB_ERR_NOMEM; /* recorded by tpjb_calloc */
      return TPJB_ERROR(ctx, TPJB_ERR_NOMEM,
                        "reynolds: out of memory for the direct path of the "
                        "%d x %d grid",
                        r->grid.nx, r->grid.nz);
    }
  }
  build_pattern(r);
  r->pattern_built = 1;
  return TPJB_SUCCESS;
}

static int direct_setup(tpjb_reynolds *r, tpjb_ctx *ctx) {
  const int ast = direct_alloc(r, ctx);
  if (ast) return ast;
  klu_common *cm = &r->common;
  klu_defaults(cm);
  r->symbolic = klu_analyze(r->n, r->Ap, r->Ai, cm);
  if (r->symbolic) {
    for (int c = 0; c < r->n; c++)
      for (int q = r->Ap[c]; q < r->Ap[c + 1]; q++)
        r->Ax[q] = r->Ai[q] == c ? (double)(r->Ap[c + 1] - r->Ap[c]) : -1.0;
    r->numeric = klu_factor(r->Ap, r->Ai, r->Ax, r->symbolic, cm);
  }
  if (r->symbolic && r->numeric && cm->status == KLU_OK) {
    /* cost of a refactorization in units of one solve (R15): its flops
     * over those of the two triangular solves, 2 nnz(L+U); the pivot
     * sequence and so both counts are fixed by this factorization */
    r->refactor_cost = 8.0;
    if (klu_flops(r->symbolic, r->numeric, cm) && cm->flops > 0)
      r->refactor_cost =
          cm->flops / (2.0 * (double)(r->numeric->lnz + r->numeric->unz));
    r->fact_solver = r->fact_current = 0; /* the model matrix */
    return TPJB_SUCCESS;
  }
  const int kst = cm->status;
  if (r->numeric) klu_free_numeric(&r->numeric, cm);
  if (r->symbolic) klu_free_symbolic(&r->symbolic, cm);
  if (kst == KLU_OUT_OF_MEMORY)
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM,
                      "reynolds: KLU out of memory analysing %d x %d grid",
                      r->grid.nx, r->grid.nz);
  return TPJB_ERROR(ctx, TPJB_ERR_INTERNAL,
                    "reynolds: KLU setup failed on %d x %d grid (status %d)",
                    r->grid.nx, r->grid.nz, kst);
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
  if (!r->auto_mg) st = direct_setup(r, ctx);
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

/* ---------------------------------------------------------------------- */
/* assembly                                                                */
/* ---------------------------------------------------------------------- */

/* Validate the caller's coefficients: k > 0 and finite (else the operator
 * is not an M-matrix), cx and s finite, periodic seam consistent. */
static int check_coefficients(const tpjb_reynolds *r, tpjb_ctx *ctx) {
  const int nx = r->grid.nx, nz = r->grid.nz;
  for (int j = 0; j < nz; j++)
    for (int i = 0; i <= nx; i++) {
      const int f = i + (nx + 1) * j;
      if (!(r->kx[f] > 0.0) || !isfinite(r->kx[f]))
        return TPJB_ERROR(ctx, TPJB_ERR_SINGULAR,
                          "reynolds: kx = %g m s on x-face (i, j) = (%d, %d) "
                          "is not positive and finite",
                          r->kx[f], i, j);
      if (!isfinite(r->cx[f]))
        return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                          "reynolds: cx = %g kg/(m s) on x-face (i, j) = "
                          "(%d, %d) is not finite",
                          r->cx[f], i, j);
    }
  for (int j = r->symmetric_z0 ? 1 : 0; j <= nz; j++)
    for (int i = 0; i < nx; i++) {
      const int f = i + nx * j;
      if (!(r->kz[f] > 0.0) || !isfinite(r->kz[f]))
        return TPJB_ERROR(ctx, TPJB_ERR_SINGULAR,
                          "reynolds: kz = %g m s on z-face (i, j) = (%d, %d) "
                          "is not positive and finite",
                          r->kz[f], i, j);
    }
  for (int c = 0; c < r->n; c++)
    if (!isfinite(r->s[c]))
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "reynolds: s = %g kg/(m^2 s) at cell (i, j) = (%d, %d) "
                        "is not finite",
                        r->s[c], c % nx, c / nx);
  if (r->grid.periodic_x)
    for (int j = 0; j < nz; j++) {
      const int f0 = (nx + 1) * j, f1 = f0 + nx;
      const double tol = TPJB__REYNOLDS_SEAM_RTOL;
      if (fabs(r->kx[f1] - r->kx[f0]) > tol * fmax(r->kx[f0], r->kx[f1]) ||
          fabs(r->cx[f1] - r->cx[f0]) >
              tol * fmax(fabs(r->cx[f0]), fabs(r->cx[f1])))
        return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                          "reynolds: periodic seam row j = %d: x-face %d has "
                          "kx = %g m s, cx = %g kg/(m s) but x-face 0 has "
                          "kx = %g, cx = %g (must be equal)",
                          j, nx, r->kx[f1], r->cx[f1], r->kx[f0], r->cx[f0]);
    }
  return TPJB_SUCCESS;
}

/* Face conductances (R4) and diagonal a_cc = sum of the cell's
 * conductances, including boundary faces (R5). */
static void face_conductances(tpjb_reynolds *r) {
  const int nx = r->grid.nx, nz = r->grid.nz;
  const double dx = r->dx, dz = r->dz;
  memset(r->diag, 0, (size_t)r->n * sizeof(double));
  for (int j = 0; j < nz; j++)
    for (int i = 0; i <= nx; i++) {
      const int f = i + (nx + 1) * j;
      int L, R;
      if (!xface_cells(r, i, j, &L, &R)) {
        r->gx[f] = r->gx[(nx + 1) * j];
        continue;
      }
      const int bnd = L < 0 || R < 0;
      const double g = tpjb__fv_conductance(r->kx[f], dz, bnd ? 0.5 * dx : dx);
      r->gx[f] = g;
      if (L >= 0) r->diag[L] += g;
      if (R >= 0) r->diag[R] += g;
    }
  for (int j = 0; j <= nz; j++)
    for (int i = 0; i < nx; i++) {
      const int f = i + nx * j;
      int S, N;
      zface_cells(r, i, j, &S, &N);
      const int bnd = S < 0 || N < 0;
      const double g = (j == 0 && r->symmetric_z0)
                           ? 0.0 /* symmetry plane: no flux */
                           : tpjb__fv_conductance(r->kz[f], dx, bnd ? 0.5 * dz : dz);
      r->gz[f] = g;
      if (S >= 0) r->diag[S] += g;
      if (N >= 0) r->diag[N] += g;
    }
}

/* Full-film right side (R6):
 *   f_c = -s_c dx dz - (net Couette outflow of c) + sum_bnd G_b p_b */
static void full_film_rhs(tpjb_reynolds *r, const tpjb_reynolds_bc *bc) {
  const int nx = r->grid.nx, nz = r->grid.nz;
  const double dx = r->dx, dz = r->dz;
  for (int c = 0; c < r->n; c++)
    r->f0[c] = -r->s[c] * dx * dz;
  for (int j = 0; j < nz; j++)
    for (int i = 0; i <= nx; i++) {
      const int f = i + (nx + 1) * j;
      int L, R;
      if (!xface_cells(r, i, j, &L, &R)) continue;
      const double couette = r->cx[f] * dz; /* kg/s along +x */
      if (L >= 0)
        r->f0[L] -= couette;
      else
        r->f0[R] += r->gx[f] * bc->p_lead;
      if (R >= 0)
        r->f0[R] += couette;
      else
        r->f0[L] += r->gx[f] * bc->p_trail;
    }
  for (int j = 0; j <= nz; j += nz) /* only the two boundary rows */
    for (int i = 0; i < nx; i++) {
      const int f = i + nx * j;
      const int c = j == 0 ? i : i + nx * (nz - 1);
      r->f0[c] += r->gz[f] * bc->p_side;
    }
}

/* Reduced system for the active set cav (R10): free rows keep the full
 * operator but their couplings to cavitated cells move to the right side
 * (p = p_cav there); a cavitated row becomes a_cc p_c = a_cc p_cav, with its
 * couplings zeroed in both row and column, so A stays symmetric and the
 * pattern (and the pivot sequence) never change.  This part: the right
 * side. */
static void assemble_rhs(const tpjb_reynolds *r, const unsigned char *cav,
                         double p_cav, double *rhs) {
  const int nx = r->grid.nx, nz = r->grid.nz;
  for (int c = 0; c < r->n; c++)
    rhs[c] = cav[c] ? r->diag[c] * p_cav : r->f0[c];
  for (int j = 0; j < nz; j++)
    for (int i = 0; i <= nx; i++) {
      const int f = i + (nx + 1) * j;
      int L, R;
      if (!xface_cells(r, i, j, &L, &R) || L < 0 || R < 0) continue;
      if (cav[L] != cav[R]) rhs[cav[L] ? R : L] += r->gx[f] * p_cav;
    }
  for (int j = 1; j < nz; j++) /* interior z-faces */
    for (int i = 0; i < nx; i++) {
      const int f = i + nx * j, S = f - nx, N = f;
      if (cav[S] != cav[N]) rhs[cav[S] ? N : S] += r->gz[f] * p_cav;
    }
}

/* The matrix of (R10) in CSC on the fixed pattern (direct path), and
 * ||A||_inf. */
static void assemble_csc(tpjb_reynolds *r, const unsigned char *cav) {
  const int nx = r->grid.nx, nz = r->grid.nz;
  double *Ax = r->Ax;
  memset(Ax, 0, (size_t)r->nnz * sizeof(double));
  for (int c = 0; c < r->n; c++)
    Ax[r->pos_diag[c]] = r->diag[c];
  for (int j = 0; j < nz; j++)
    for (int i = 0; i <= nx; i++) {
      const int f = i + (nx + 1) * j;
      int L, R;
      if (!xface_cells(r, i, j, &L, &R) || L < 0 || R < 0) continue;
      if (!cav[L] && !cav[R]) {
        Ax[r->posx_lr[f]] -= r->gx[f]; /* a_LR = a_RL = -G (accumulates */
        Ax[r->posx_rl[f]] -= r->gx[f]; /* when two faces join one pair) */
      }
    }
  for (int j = 1; j < nz; j++) /* interior z-faces */
    for (int i = 0; i < nx; i++) {
      const int f = i + nx * j, S = f - nx, N = f;
      if (!cav[S] && !cav[N]) {
        Ax[r->posz_sn[f]] -= r->gz[f];
        Ax[r->posz_ns[f]] -= r->gz[f];
      }
    }
  /* ||A||_inf for the PCG stopping test (column sums = row sums) */
  double an = 0.0;
  for (int c = 0; c < r->n; c++) {
    double sum = 0.0;
    for (int q = r->Ap[c]; q < r->Ap[c + 1]; q++)
      sum += fabs(Ax[q]);
    an = fmax(an, sum);
  }
  r->anorm = an;
  r->fact_current = 0; /* Ax has changed */
  r->sens_spent = 0;
}

static void assemble(tpjb_reynolds *r, const unsigned char *cav, double p_cav,
                     double *rhs) {
  assemble_rhs(r, cav, p_cav, rhs);
  assemble_csc(r, cav);
}

/* The matrix of (R10) as the five-point level-0 operator of the multigrid
 * path (reynolds_mg.h: couplings cw to the west and cs to the south
 * neighbour, zero where either cell is cavitated, and the diagonal), and
 * ||A||_inf. */
static void assemble_mg(tpjb_reynolds *r, const unsigned char *cav) {
  const int nx = r->grid.nx, nz = r->grid.nz, per = r->grid.periodic_x;
  double *cw = tpjb__mg_cw(r->mg), *cs = tpjb__mg_cs(r->mg);
  double *d = tpjb__mg_diag(r->mg);
  memcpy(d, r->diag, (size_t)r->n * sizeof(double));
  for (int j = 0; j < nz; j++)
    for (int i = 0; i < nx; i++) {
      const int c = i + nx * j;
      const int w = i > 0 ? c - 1 : (per ? c + nx - 1 : -1);
      cw[c] = (w >= 0 && !cav[c] && !cav[w]) ? r->gx[i + (nx + 1) * j] : 0.0;
      cs[c] = (j > 0 && !cav[c] && !cav[c - nx]) ? r->gz[c] : 0.0;
    }
  double an = 0.0;
  for (int j = 0; j < nz; j++)
    for (int i = 0; i < nx; i++) {
      const int c = i + nx * j;
      const int e = i < nx - 1 ? c + 1 : (per ? c - nx + 1 : -1);
      double sum = d[c] + cw[c] + cs[c];
      if (e >= 0) sum += cw[e];
      if (j < nz - 1) sum += cs[c + nx];
      an = fmax(an, sum);
    }
  r->anorm = an;
  r->mg_current = 0;   /* numbers follow in mg_numeric */
  r->fact_current = 0; /* KLU factors (of a fallback) are of another A */
}

/* Numeric factorization of the current Ax on the fixed pattern: klu_refactor
 * (same pivots), accepted when it succeeds and rcond >= RCOND_MIN; otherwise
 * a fresh klu_factor with partial pivoting.  Both count in the stats. */
static int factorize(tpjb_reynolds *r, tpjb_ctx *ctx) {
  klu_common *cm = &r->common;
  if (r->numeric) {
    r->stats.factorizations++;
    if (klu_refactor(r->Ap, r->Ai, r->Ax, r->symbolic, r->numeric, cm) &&
        cm->status == KLU_OK && klu_rcond(r->symbolic, r->numeric, cm) &&
        cm->rcond >= TPJB__REYNOLDS_RCOND_MIN) /* false for NaN too */
      return TPJB_SUCCESS;
    klu_free_numeric(&r->numeric, cm);
  }
  r->stats.factorizations++;
  r->numeric = klu_factor(r->Ap, r->Ai, r->Ax, r->symbolic, cm);
  if (!r->numeric && cm->status == KLU_OUT_OF_MEMORY)
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM,
                      "reynolds: KLU out of memory in "
                      "klu_factor");
  if (r->numeric && cm->status == KLU_OK &&
      klu_rcond(r->symbolic, r->numeric, cm) &&
      cm->rcond >= TPJB__REYNOLDS_RCOND_MIN)
    return TPJB_SUCCESS;
  const int col = cm->singular_col, nx = r->grid.nx;
  if (r->numeric) klu_free_numeric(&r->numeric, cm);
  if (col >= 0 && col < r->n)
    return TPJB_ERROR(ctx, TPJB_ERR_SINGULAR,
                      "reynolds: singular Reynolds matrix (KLU status %d), "
                      "zero pivot at cell (i, j) = (%d, %d)",
                      cm->status, col % nx, col / nx);
  return TPJB_ERROR(ctx, TPJB_ERR_SINGULAR,
                    "reynolds: ill-conditioned Reynolds matrix, rcond = %g < "
                    "%g (KLU status %d)",
                    cm->rcond, TPJB__REYNOLDS_RCOND_MIN, cm->status);
}

/* ---------------------------------------------------------------------- */
/* preconditioned conjugate gradients on stale factors (reynolds.md §3.5)  */
/* ---------------------------------------------------------------------- */

/* max(m, |v|) without the libm call of fmax (not inlined: NaN rules).  A
 * NaN is skipped here; PCG catches it in its dot products instead. */
static inline double max_abs(double m, double v) {
  const double a = fabs(v);
  return a > m ? a : m;
}

static double norm_inf(const double *v, int n) {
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
    if (fabs(res[c]) > TPJB__REYNOLDS_PCG_ROW_RTOL * w) return 0;
  }
  return 1;
}

/* CG rate bound (R13) of the factors for the current coefficients:
 * rho = (sqrt(kappa) - 1)/(sqrt(kappa) + 1), kappa = max/min over the faces
 * of G / G_factored (a bound on cond(M^-1 A) for the same active set). */
static double drift_rho(const tpjb_reynolds *r) {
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
  const double tol = TPJB__REYNOLDS_PCG_RTOL, an = r->anorm;
  const double bn = norm_inf(b, n);
  double rn = residual_of(r, b, x, res);
  if (!(rn <= bn)) { /* the start is worse than x = 0 (or not finite) */
    memset(x, 0, (size_t)n * sizeof(double));
    memcpy(res, b, (size_t)n * sizeof(double));
    rn = bn;
  }
  double xn = norm_inf(x, n);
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
static int try_reuse(tpjb_reynolds *r, const tpjb_reynolds_bc *bc,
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
static void mark_factored(tpjb_reynolds *r, const unsigned char *set) {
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
static int predict_sensitivity(const tpjb_reynolds *r,
                               const unsigned char *set) {
  return predict_applications(r->rho,
                              TPJB__REYNOLDS_PCG_RTOL * (1.0 + r->sens_ratio),
                              set_distance(r, set));
}

/* ---------------------------------------------------------------------- */
/* solve: primal-dual active set (Hintermueller, Ito, Kunisch 2002)        */
/* ---------------------------------------------------------------------- */

static int check_bc(const tpjb_reynolds_bc *bc, tpjb_ctx *ctx) {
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
static int pick_path(const tpjb_reynolds *r, const tpjb_reynolds_bc *bc) {
  if (bc->linear_solver != TPJB_REYNOLDS_LINEAR_AUTO) return bc->linear_solver;
  return r->auto_mg ? TPJB_REYNOLDS_LINEAR_MULTIGRID
                    : TPJB_REYNOLDS_LINEAR_DIRECT;
}

/* Build the structures of a path not built at create (once per solver;
 * the only allocation of a solve). Allocation through the creating
 * context, errors to the caller's. */
static int ensure_path(tpjb_reynolds *r, int path, tpjb_ctx *ctx) {
  if (path == TPJB_REYNOLDS_LINEAR_DIRECT) {
    if (r->symbolic) return TPJB_SUCCESS;
    return direct_setup(r, ctx);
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
static int mg_numeric(tpjb_reynolds *r, tpjb_ctx *ctx) {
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
static int mg_system(tpjb_reynolds *r, const tpjb_reynolds_bc *bc,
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
  int st = ensure_path(r, TPJB_REYNOLDS_LINEAR_DIRECT, ctx);
  if (st) return st;
  if (!r->fact_current) { /* else: factored by an earlier fallback */
    assemble_csc(r, set);
    if ((st = factorize(r, ctx))) {
      r->fact_solver = 0;
      return st;
    }
    mark_factored(r, set);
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
static void mg_start(tpjb_reynolds *r, int hinted, double p_cav) {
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

/* Zobrist key of a cell for the set hashes of the cycling guard (R21):
 * the hash of a set is the XOR of its cells' keys, updated per change. */
static inline unsigned long long zkey(int c) {
  unsigned long long z = ((unsigned long long)c + 1ull) * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull; /* splitmix64 finalizer */
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/* One active-set system on the direct path (R10, R13-R16): PCG on stale
 * factors when allowed and promising, else refactorization and one solve.
 * The iterate goes to r->pw. */
static int direct_system(tpjb_reynolds *r, const tpjb_reynolds_bc *bc,
                         int it, int *reuse, tpjb_ctx *ctx) {
  const int n = r->n;
  const double p_cav = bc->p_cav;
  int st;
  assemble(r, r->cavw, p_cav, r->bw); /* (R10) */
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
      const double an = r->anorm, bn = norm_inf(r->bw, n);
      const double rn = residual_of(r, r->bw, r->pw, r->rr);
      const double need = TPJB__REYNOLDS_PCG_RTOL *
                          (an * norm_inf(r->pw, n) + bn) / fmax(rn, 1e-300);
      const int m = set_distance(r, r->cavw);
      const double ks = predict_sensitivity(r, r->cavw);
      const double kp = predict_applications(r->rho, need, m);
      const double sens_pcg = fmin(c * d * ks, R - 1.0 + d);
      if (c * kp + sens_pcg >= R + d) *reuse = 0;
    }
    if (*reuse) solved = try_reuse(r, bc, r->cavw, r->bw, r->pw, 0.0) >= 0;
  }
  if (!solved) {
    if ((st = factorize(r, ctx))) {
      r->fact_solver = 0; /* numeric freed */
      return st;
    }
    mark_factored(r, r->cavw);
    memcpy(r->pw, r->bw, (size_t)n * sizeof(double));
    r->stats.solves++;
    if (!klu_solve(r->symbolic, r->numeric, n, 1, r->pw, &r->common))
      return TPJB_ERROR(ctx, TPJB_ERR_INTERNAL,
                        "reynolds: klu_solve failed (KLU status %d)",
                        r->common.status);
  }
  return TPJB_SUCCESS;
}

int tpjb_reynolds_solve(tpjb_reynolds *r, const tpjb_reynolds_bc *bc,
                        tpjb_ctx *ctx) {
  if (!r) return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "reynolds: NULL solver");
  int st = check_bc(bc, ctx);
  if (st) return st;
  if ((st = check_coefficients(r, ctx))) return st;
  const int path = pick_path(r, bc);
  if ((st = ensure_path(r, path, ctx))) return st;

  const int n = r->n, nx = r->grid.nx;
  const double p_cav = bc->p_cav;
  /* scale of the pressure differences in the tolerance of (R9) */
  double pb = fabs(bc->p_side - p_cav);
  if (!r->grid.periodic_x)
    pb = fmax(pb, fmax(fabs(bc->p_lead - p_cav), fabs(bc->p_trail - p_cav)));

  face_conductances(r);
  full_film_rhs(r, bc);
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
    r->rho = drift_rho(r); /* (R13) */
  /* cycling guard (R21): hash and size of the current set, those of the
   * sets of the preceding iterations, monotone updates once one recurs */
  unsigned long long hash = 0;
  int size = 0, nhist = 0, monotone = 0;
  for (int c = 0; c < n; c++)
    if (r->cavw[c]) hash ^= zkey(c), size++;
  for (int it = 1; it <= bc->max_iter; it++) {
    if (path == TPJB_REYNOLDS_LINEAR_MULTIGRID) {
      assemble_rhs(r, r->cavw, p_cav, r->bw); /* (R10) */
      assemble_mg(r, r->cavw);
      if ((st = mg_numeric(r, ctx))) return st;
      /* start: the previous iterate; first: the last solution, or the
       * predicted pressure when it has the smaller residual; exact on
       * the cavitated rows */
      if (it == 1) mg_start(r, hinted, p_cav);
      for (int c = 0; c < n; c++)
        if (r->cavw[c]) r->pw[c] = p_cav;
      if ((st = mg_system(r, bc, r->cavw, r->bw, r->pw, ctx))) return st;
    } else if ((st = direct_system(r, bc, it, &reuse, ctx))) {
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
    cell_balance(r, r->kx, r->kz, r->cx, r->s, r->pw, bc, r->qxw, r->qzw,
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
          -r->rw[c] > TPJB__REYNOLDS_PIN_RELEASE * pscale * r->diag[c]) {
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
        hash ^= zkey(c);
        size += was ? -1 : 1;
      }
    }
    if (changes > 0 && !monotone) {
      int seen = 0;
      const int m = nhist < TPJB__REYNOLDS_CYCLE_MEMORY
                        ? nhist
                        : TPJB__REYNOLDS_CYCLE_MEMORY;
      for (int q = 0; q < m; q++)
        seen |= r->hist_hash[q] == hash && r->hist_size[q] == size;
      if (seen) {
        /* (R21) the set recurs: from here on cells only enter; this
         * update keeps the cells it released */
        monotone = 1;
        r->stats.cycles_detected++;
        for (int c = 0; c < n; c++)
          if (r->cavp[c] && !r->cavw[c]) {
            r->cavw[c] = 1;
            changes--;
            hash ^= zkey(c);
            size++;
          }
      }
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
  cell_balance(r, dkx, dkz, dcx, ds, r->p, &r->bc, NULL, NULL, dp);
  for (int c = 0; c < r->n; c++)
    dp[c] = r->cav[c] ? 0.0 : -dp[c];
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
    const int st = mg_system(r, &r->bc, r->cav, r->bw, dp, ctx);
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
  const double bn = norm_inf(dp, r->n);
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
    const int k = predict_sensitivity(r, r->cav);
    if (c * d * k <= R - 1.0 + d && c * (r->sens_spent + k) <= R) {
      memcpy(r->bw, dp, (size_t)r->n * sizeof(double));
      memset(dp, 0, (size_t)r->n * sizeof(double));
      const int kk = try_reuse(r, &r->bc, r->cav, r->bw, dp, r->sens_ratio);
      if (kk >= 0) {
        r->sens_spent += kk;
        if (bn > 0.0) r->sens_ratio = r->anorm * norm_inf(dp, r->n) / bn;
        for (int q = 0; q < r->n; q++)
          if (r->cav[q]) dp[q] = 0.0;
        return TPJB_SUCCESS;
      }
      memcpy(dp, r->bw, (size_t)r->n * sizeof(double)); /* refactor */
    }
    const int st = factorize(r, ctx);
    if (st) {
      r->fact_solver = 0;
      r->have_solution = 0; /* no factors left */
      return st;
    }
    mark_factored(r, r->cav);
  }
  r->stats.solves++;
  if (!klu_solve(r->symbolic, r->numeric, r->n, 1, dp, &r->common))
    return TPJB_ERROR(ctx, TPJB_ERR_INTERNAL,
                      "reynolds: klu_solve failed (KLU status %d)",
                      r->common.status);
  for (int c = 0; c < r->n; c++)
    if (r->cav[c]) dp[c] = 0.0;
  if (bn > 0.0) r->sens_ratio = r->anorm * norm_inf(dp, r->n) / bn;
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

void tpjb_reynolds_face_fluxes(const tpjb_reynolds *r, double *qx, double *qz) {
  if (!r) return;
  if (qx)
    for (int f = 0; f < r->nfx; f++)
      qx[f] = r->qx[f] / r->dz;
  if (qz)
    for (int f = 0; f < r->nfz; f++)
      qz[f] = r->qz[f] / r->dx;
}

int tpjb__reynolds_pattern(tpjb_reynolds *r, tpjb_ctx *ctx) {
  return direct_alloc(r, ctx);
}
