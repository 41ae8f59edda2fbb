/* tpjb reynolds: the grid's faces and 5-point pattern, the discrete fluxes
 * (R3), the assembly of the conductances, right sides and reduced matrix
 * (R4-R10) and its numeric factorization.  The lowest file of the module:
 * it calls no other file of it.  docs/theory/reynolds.md. */
#include "reynolds_impl.h"
#include "reynolds_kernels.h"

#include <math.h>
#include <string.h>

/* ---------------------------------------------------------------------- */
/* geometry helpers                                                       */
/* ---------------------------------------------------------------------- */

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
void tpjb__reynolds_cell_balance(const tpjb_reynolds *r, const double *kx,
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
      if (!tpjb__reynolds_xface_cells(r, i, j, &L, &R)) { /* periodic alias of face 0 */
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
      tpjb__reynolds_zface_cells(r, i, j, &S, &N);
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
      if (!tpjb__reynolds_xface_cells(r, i, j, &L, &R) || L < 0 || R < 0) continue;
      r->posx_lr[f] = csc_find(r->Ap, r->Ai, L, R); /* a_LR: row L, col R */
      r->posx_rl[f] = csc_find(r->Ap, r->Ai, R, L);
    }
  for (int j = 0; j <= nz; j++)
    for (int i = 0; i < nx; i++) {
      const int f = i + nx * j;
      int S, N;
      tpjb__reynolds_zface_cells(r, i, j, &S, &N);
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

int tpjb__reynolds_direct_setup(tpjb_reynolds *r, tpjb_ctx *ctx) {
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

/* ---------------------------------------------------------------------- */
/* assembly                                                                */
/* ---------------------------------------------------------------------- */

/* Validate the caller's coefficients: k > 0 and finite (else the operator
 * is not an M-matrix), cx and s finite, periodic seam consistent. */
int tpjb__reynolds_check_coefficients(const tpjb_reynolds *r, tpjb_ctx *ctx) {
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
      const double tol = r->prm.seam_rtol;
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
void tpjb__reynolds_face_conductances(tpjb_reynolds *r) {
  const int nx = r->grid.nx, nz = r->grid.nz;
  const double dx = r->dx, dz = r->dz;
  memset(r->diag, 0, (size_t)r->n * sizeof(double));
  for (int j = 0; j < nz; j++)
    for (int i = 0; i <= nx; i++) {
      const int f = i + (nx + 1) * j;
      int L, R;
      if (!tpjb__reynolds_xface_cells(r, i, j, &L, &R)) {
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
      tpjb__reynolds_zface_cells(r, i, j, &S, &N);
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
void tpjb__reynolds_full_film_rhs(tpjb_reynolds *r, const tpjb_reynolds_bc *bc) {
  const int nx = r->grid.nx, nz = r->grid.nz;
  const double dx = r->dx, dz = r->dz;
  for (int c = 0; c < r->n; c++)
    r->f0[c] = -r->s[c] * dx * dz;
  for (int j = 0; j < nz; j++)
    for (int i = 0; i <= nx; i++) {
      const int f = i + (nx + 1) * j;
      int L, R;
      if (!tpjb__reynolds_xface_cells(r, i, j, &L, &R)) continue;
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
void tpjb__reynolds_assemble_rhs(const tpjb_reynolds *r, const unsigned char *cav,
                         double p_cav, double *rhs) {
  const int nx = r->grid.nx, nz = r->grid.nz;
  for (int c = 0; c < r->n; c++)
    rhs[c] = cav[c] ? r->diag[c] * p_cav : r->f0[c];
  for (int j = 0; j < nz; j++)
    for (int i = 0; i <= nx; i++) {
      const int f = i + (nx + 1) * j;
      int L, R;
      if (!tpjb__reynolds_xface_cells(r, i, j, &L, &R) || L < 0 || R < 0) continue;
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
void tpjb__reynolds_assemble_csc(tpjb_reynolds *r, const unsigned char *cav) {
  const int nx = r->grid.nx, nz = r->grid.nz;
  double *Ax = r->Ax;
  memset(Ax, 0, (size_t)r->nnz * sizeof(double));
  for (int c = 0; c < r->n; c++)
    Ax[r->pos_diag[c]] = r->diag[c];
  for (int j = 0; j < nz; j++)
    for (int i = 0; i <= nx; i++) {
      const int f = i + (nx + 1) * j;
      int L, R;
      if (!tpjb__reynolds_xface_cells(r, i, j, &L, &R) || L < 0 || R < 0) continue;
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

void tpjb__reynolds_assemble(tpjb_reynolds *r, const unsigned char *cav, double p_cav,
                     double *rhs) {
  tpjb__reynolds_assemble_rhs(r, cav, p_cav, rhs);
  tpjb__reynolds_assemble_csc(r, cav);
}

/* The matrix of (R10) as the five-point level-0 operator of the multigrid
 * path (reynolds_mg.h: couplings cw to the west and cs to the south
 * neighbour, zero where either cell is cavitated, and the diagonal), and
 * ||A||_inf. */
void tpjb__reynolds_assemble_mg(tpjb_reynolds *r, const unsigned char *cav) {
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
  r->mg_current = 0;   /* numbers follow in tpjb__reynolds_mg_numeric */
  r->fact_current = 0; /* KLU factors (of a fallback) are of another A */
}

/* Numeric factorization of the current Ax on the fixed pattern: klu_refactor
 * (same pivots), accepted when it succeeds and rcond >= RCOND_MIN; otherwise
 * a fresh klu_factor with partial pivoting.  Both count in the stats. */
int tpjb__reynolds_factorize(tpjb_reynolds *r, tpjb_ctx *ctx) {
  klu_common *cm = &r->common;
  if (r->numeric) {
    r->stats.factorizations++;
    if (klu_refactor(r->Ap, r->Ai, r->Ax, r->symbolic, r->numeric, cm) &&
        cm->status == KLU_OK && klu_rcond(r->symbolic, r->numeric, cm) &&
        cm->rcond >= r->prm.rcond_min) /* false for NaN too */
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
      cm->rcond >= r->prm.rcond_min)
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
                    cm->rcond, r->prm.rcond_min, cm->status);
}

int tpjb__reynolds_pattern(tpjb_reynolds *r, tpjb_ctx *ctx) {
  return direct_alloc(r, ctx);
}
