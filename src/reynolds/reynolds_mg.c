/* tpjb reynolds: black-box multigrid preconditioner on the structured
 * cell grid of one pad (docs/theory/reynolds.md §3.6, (R17)-(R20)).
 * reynolds_mg.h states the method and the contract; in short: coarse
 * points at the odd cell indices of each coarsened direction, Dendy's
 * operator-dependent interpolation, Galerkin 9-point coarse operators,
 * symmetric Gauss-Seidel V-cycle, KLU on the coarsest level. */
#include "reynolds_mg.h"

#include <klu.h>
#include <math.h>
#include <string.h>

/* 9-point stencil entry k = (di + 1) + 3 (dj + 1) of a cell:
 *   6 NW  7 N  8 NE
 *   3 W   4 C  5 E
 *   0 SW  1 S  2 SE     (symmetric: a(c, k) = a(nbr(c, k), 8 - k)) */
enum { K_C = 4 };

typedef struct {
  int nx, nz, n, per;  /* cells; periodic in x */
  int fx, fz;          /* coarsening to level + 1 (1 or 2); 0 on the coarsest */
  double ratio;        /* estimated Gx / Gz of the cells (R17) */
  double *a;           /* 9 n stencil */
  double *dinv;        /* n, 1 / a_cc */
  double *x, *b, *res; /* n work: iterate, right side, residual */
  /* interpolation from level + 1 to this level (not on the coarsest):
   * column i has the x-parents xc[2i + s] (s = 0 west, 1 east), row j the
   * z-parents zc[2j + t] (t = 0 south, 1 north), coarse columns and rows
   * (a missing or single parent repeated, with weight 0); the weight of
   * parent (xc[2i + s], zc[2j + t]) in cell c is pw[4c + s + 2t] (R18) */
  int *xc, *zc; /* 2 nx, 2 nz */
  double *pw;   /* 4 n */
  /* relx[6i + 2(d+1) + s]: coarse column of x-parent s of column i + d
   * (d = -1, 0, 1) minus xc[2i], in -1..1 (periodic wrap); relz the same
   * for rows (0 outside the grid) */
  signed char *relx, *relz;
  /* the transpose, for the restriction: coarse column X has the fine
   * children kx[3X + m] (-1: none) whose parent slot X is ks[3X + m];
   * coarse row Z the children kz[3Z + m], slots kt[3Z + m] */
  int *kx, *kz;
  signed char *ks, *kt;
} mg_level;

struct tpjb__mg {
  tpjb_ctx *ctx;
  int nlev, good;
  mg_level L[TPJB__MG_MAX_LEVELS];
  double *cw, *cs, *d; /* level-0 five-point operator (caller's) */
  /* coarsest level: CSC pattern of its 9-point stencil, KLU */
  int cn, cnnz;
  int *Ap, *Ai, *pos; /* pos: 9 cn, Ax index of entry (c, k) or -1 */
  double *Ax, *cb;
  klu_common common;
  klu_symbolic *sym;
  klu_numeric *num;
  long coarse_facts;
};

/* ---------------------------------------------------------------------- */
/* neighbours                                                              */
/* ---------------------------------------------------------------------- */

/* West and east neighbour columns of column i (-1: none). */
static inline int col_w(const mg_level *L, int i) {
  return i > 0 ? i - 1 : (L->per ? L->nx - 1 : -1);
}
static inline int col_e(const mg_level *L, int i) {
  return i < L->nx - 1 ? i + 1 : (L->per ? 0 : -1);
}

/* The 9 neighbours (stencil order, nb[4] = the cell) of cell (i, j), -1
 * outside the grid. */
static inline void neighbours(const mg_level *L, int i, int j, int nb[9]) {
  const int w = col_w(L, i), e = col_e(L, i), nx = L->nx;
  const int col[3] = {w, i, e};
  for (int t = 0; t < 3; t++) {
    const int jj = j + t - 1;
    for (int q = 0; q < 3; q++)
      nb[3 * t + q] =
          (jj < 0 || jj >= L->nz || col[q] < 0) ? -1 : col[q] + nx * jj;
  }
}

/* ---------------------------------------------------------------------- */
/* create / destroy                                                        */
/* ---------------------------------------------------------------------- */

void tpjb__mg_destroy(tpjb__mg **mp) {
  if (!mp || !*mp) return;
  tpjb__mg *mg = *mp;
  tpjb_ctx *ctx = mg->ctx;
  if (mg->num) klu_free_numeric(&mg->num, &mg->common);
  if (mg->sym) klu_free_symbolic(&mg->sym, &mg->common);
  for (int l = 0; l < TPJB__MG_MAX_LEVELS; l++) {
    mg_level *L = &mg->L[l];
    void *arr[] = {L->a,  L->dinv, L->x,    L->b,  L->res, L->xc, L->zc,
                   L->pw, L->relx, L->relz, L->kx, L->kz,  L->ks, L->kt};
    for (size_t q = 0; q < sizeof arr / sizeof arr[0]; q++)
      tpjb_free(ctx, arr[q]);
  }
  void *arr[] = {mg->cw, mg->cs,  mg->d,  mg->Ap,
                 mg->Ai, mg->pos, mg->Ax, mg->cb};
  for (size_t q = 0; q < sizeof arr / sizeof arr[0]; q++)
    tpjb_free(ctx, arr[q]);
  tpjb_free(ctx, mg);
  *mp = NULL;
}

/* Parents of index i along a direction of n cells coarsened by f (R18):
 * f = 1, itself; f = 2, odd i is the coarse point (i - 1)/2, even i lies
 * between i - 1 and i + 1 (coarse (i - 2)/2 and i/2, periodic wrap at
 * i = 0; at a Dirichlet end the one parent is repeated, its twin weight
 * comes out 0 from the stencil). */
static void parents_1d(int i, int n, int f, int per, int *c0, int *c1) {
  if (f == 1 || i % 2) {
    *c0 = *c1 = f == 1 ? i : i / 2;
    return;
  }
  const int lo = i >= 1 ? i / 2 - 1 : (per ? n / 2 - 1 : -1);
  const int hi = i + 1 <= n - 1 ? i / 2 : -1;
  *c0 = lo >= 0 ? lo : hi;
  *c1 = hi >= 0 ? hi : lo;
}

/* Children of coarse index X along a direction of n fine cells coarsened
 * by f (the transpose of parents_1d): f = 1, X itself (slot 0); f = 2,
 * the F cell 2X (X is its second parent), the coarse point 2X + 1 and
 * the F cell 2X + 2 (X is its first parent; periodic: 0 past the end). */
static void children_1d(int X, int n, int f, int per, int *k, signed char *s) {
  k[1] = k[2] = -1;
  s[0] = s[1] = s[2] = 0;
  if (f == 1) {
    k[0] = X;
    return;
  }
  k[0] = 2 * X, s[0] = 1;
  k[1] = 2 * X + 1;
  k[2] = 2 * X + 2 < n ? 2 * X + 2 : (per ? 0 : -1);
}

static void interp_pattern(mg_level *L, int cnx, int cnz) {
  const int nx = L->nx, nz = L->nz;
  for (int X = 0; X < cnx; X++)
    children_1d(X, nx, L->fx, L->per, L->kx + 3 * X, L->ks + 3 * X);
  for (int Z = 0; Z < cnz; Z++)
    children_1d(Z, nz, L->fz, 0, L->kz + 3 * Z, L->kt + 3 * Z);
  for (int i = 0; i < nx; i++)
    parents_1d(i, nx, L->fx, L->per, &L->xc[2 * i], &L->xc[2 * i + 1]);
  for (int j = 0; j < nz; j++)
    parents_1d(j, nz, L->fz, 0, &L->zc[2 * j], &L->zc[2 * j + 1]);
  for (int i = 0; i < nx; i++)
    for (int d = -1; d <= 1; d++)
      for (int q = 0; q < 2; q++) {
        const int ii = d < 0 ? col_w(L, i) : d > 0 ? col_e(L, i) : i;
        int r = ii >= 0 ? L->xc[2 * ii + q] - L->xc[2 * i] : 0;
        if (r > 1) r -= cnx; /* periodic wrap (coarse nx >= 3) */
        if (r < -1) r += cnx;
        L->relx[6 * i + 2 * (d + 1) + q] = (signed char)r;
      }
  for (int j = 0; j < nz; j++)
    for (int d = -1; d <= 1; d++)
      for (int q = 0; q < 2; q++) {
        const int jj = j + d;
        L->relz[6 * j + 2 * (d + 1) + q] =
            (signed char)((jj >= 0 && jj < nz)
                              ? L->zc[2 * jj + q] - L->zc[2 * j]
                              : 0);
      }
}

/* Neighbour k of cell (i, j), -1 outside the grid. */
static int nbr(const mg_level *L, int i, int j, int k) {
  int nb[9];
  neighbours(L, i, j, nb);
  return nb[k];
}

/* CSC pattern of the coarsest level's 9-point stencil (rows sorted,
 * duplicates merged), pos of every stencil entry; then KLU analysis and
 * a factorization of a model matrix (diagonally dominant, so KLU keeps
 * diagonal pivots, valid for every SPD matrix of the pattern). */
static int coarse_pattern(tpjb__mg *mg) {
  const mg_level *L = &mg->L[mg->nlev - 1];
  const int n = L->n;
  int q = 0;
  for (int j = 0; j < L->nz; j++)
    for (int i = 0; i < L->nx; i++) {
      const int c = i + L->nx * j;
      int rows[9], m = 0;
      for (int k = 0; k < 9; k++) {
        const int g = k == K_C ? c : nbr(L, i, j, k);
        if (g >= 0) rows[m++] = g;
      }
      for (int a = 1; a < m; a++) /* insertion sort, m <= 9 */
        for (int b = a; b > 0 && rows[b - 1] > rows[b]; b--) {
          const int t = rows[b];
          rows[b] = rows[b - 1];
          rows[b - 1] = t;
        }
      mg->Ap[c] = q;
      for (int a = 0; a < m; a++)
        if (a == 0 || rows[a] != rows[a - 1]) mg->Ai[q++] = rows[a];
      for (int k = 0; k < 9; k++) {
        const int g = k == K_C ? c : nbr(L, i, j, k);
        mg->pos[9 * c + k] = -1;
        if (g < 0) continue;
        for (int t = mg->Ap[c]; t < q; t++)
          if (mg->Ai[t] == g) mg->pos[9 * c + k] = t; /* entry (g, c) */
      }
    }
  mg->Ap[n] = q;
  mg->cnnz = q;
  klu_defaults(&mg->common);
  mg->sym = klu_analyze(n, mg->Ap, mg->Ai, &mg->common);
  if (!mg->sym)
    return mg->common.status == KLU_OUT_OF_MEMORY ? TPJB_ERR_NOMEM
                                                  : TPJB_ERR_INTERNAL;
  memset(mg->Ax, 0, (size_t)q * sizeof(double));
  for (int c = 0; c < n; c++)
    for (int k = 0; k < 9; k++)
      if (mg->pos[9 * c + k] >= 0)
        mg->Ax[mg->pos[9 * c + k]] += k == K_C ? 9.0 : -1.0;
  mg->num = klu_factor(mg->Ap, mg->Ai, mg->Ax, mg->sym, &mg->common);
  if (!mg->num)
    return mg->common.status == KLU_OUT_OF_MEMORY ? TPJB_ERR_NOMEM
                                                  : TPJB_ERR_INTERNAL;
  return TPJB_SUCCESS;
}

int tpjb__mg_create(int nx, int nz, int periodic, double dx, double dz,
                    tpjb_ctx *ctx, tpjb__mg **out) {
  *out = NULL;
  tpjb__mg *mg = tpjb_calloc(ctx, 1, sizeof *mg);
  if (!mg) return TPJB_ERR_NOMEM;
  mg->ctx = ctx;
  /* level sizes (R17): coarsen the strongly coupled direction alone while
   * the coupling ratio Gx/Gz = (dz/dx)^2 (kx = kz) is beyond 2, both
   * directions otherwise; a direction is coarsened only while it keeps
   * >= 2 cells (periodic: even, >= 4 coarse cells, so that the wrap
   * stays unambiguous) */
  mg_level *L = &mg->L[0];
  L->nx = nx, L->nz = nz, L->n = nx * nz, L->per = periodic ? 1 : 0;
  L->ratio = (dz / dx) * (dz / dx);
  int nlev = 1, good = 1;
  const int no_coarsening = periodic && nx < 3;
  while (!no_coarsening && nlev < TPJB__MG_MAX_LEVELS &&
         L->n > TPJB__MG_COARSE_CELLS) {
    const int canx = L->per ? (L->nx % 2 == 0 && L->nx >= 8) : L->nx >= 4;
    const int canz = L->nz >= 4;
    int fx = 1, fz = 1;
    if (L->ratio > TPJB__MG_SEMI_RATIO && canx)
      fx = 2;
    else if (L->ratio < 1.0 / TPJB__MG_SEMI_RATIO && canz)
      fz = 2;
    else if (canx && canz)
      fx = fz = 2;
    else if (canx)
      fx = 2;
    else if (canz)
      fz = 2;
    else
      break;
    /* a weakly coupled direction coarsened: point smoothing degrades */
    if ((fz == 2 && L->ratio > TPJB__MG_MAX_ANISOTROPY) ||
        (fx == 2 && L->ratio < 1.0 / TPJB__MG_MAX_ANISOTROPY))
      good = 0;
    L->fx = fx, L->fz = fz;
    mg_level *C = &mg->L[nlev];
    C->nx = L->nx / fx, C->nz = L->nz / fz, C->n = C->nx * C->nz;
    C->per = L->per;
    C->ratio = L->ratio * (fx == 2 ? 0.25 : 1.0) * (fz == 2 ? 4.0 : 1.0);
    L = C;
    nlev++;
  }
  if (L->n > TPJB__MG_GOOD_COARSE_CELLS) good = 0;
  mg->nlev = nlev;
  mg->good = good;

  const size_t sd = sizeof(double), si = sizeof(int);
#define ALLOC(ptr, count, size)                                                \
  do {                                                                         \
    (ptr) = tpjb_calloc(ctx, (count), (size));                                 \
    if (!(ptr)) goto nomem;                                                    \
  } while (0)
  for (int l = 0; l < nlev; l++) {
    mg_level *M = &mg->L[l];
    const size_t n = (size_t)M->n;
    /* level 0 keeps its operator as the caller's five-point arrays (its
     * stencil is formed on the fly, fine_stencil_at) and takes x, b from
     * the PCG; only a level-0 coarsest grid needs the 9-point array */
    if (l > 0 || nlev == 1) {
      ALLOC(M->a, 9 * n, sd);
      ALLOC(M->x, n, sd);
      ALLOC(M->b, n, sd);
    }
    ALLOC(M->dinv, n, sd);
    ALLOC(M->res, n, sd);
    if (l < nlev - 1) {
      ALLOC(M->xc, 2 * (size_t)M->nx, si);
      ALLOC(M->zc, 2 * (size_t)M->nz, si);
      ALLOC(M->pw, 4 * n, sd);
      ALLOC(M->relx, 6 * (size_t)M->nx, 1);
      ALLOC(M->relz, 6 * (size_t)M->nz, 1);
      const size_t cnx = (size_t)mg->L[l + 1].nx, cnz = (size_t)mg->L[l + 1].nz;
      ALLOC(M->kx, 3 * cnx, si);
      ALLOC(M->ks, 3 * cnx, 1);
      ALLOC(M->kz, 3 * cnz, si);
      ALLOC(M->kt, 3 * cnz, 1);
      interp_pattern(M, mg->L[l + 1].nx, mg->L[l + 1].nz);
    }
  }
  {
    const size_t n0 = (size_t)mg->L[0].n;
    ALLOC(mg->cw, n0, sd);
    ALLOC(mg->cs, n0, sd);
    ALLOC(mg->d, n0, sd);
    const mg_level *Lc = &mg->L[nlev - 1];
    const size_t cn = (size_t)Lc->n;
    mg->cn = Lc->n;
    ALLOC(mg->Ap, cn + 1, si);
    ALLOC(mg->Ai, 9 * cn, si);
    ALLOC(mg->pos, 9 * cn, si);
    ALLOC(mg->Ax, 9 * cn, sd);
    ALLOC(mg->cb, cn, sd);
  }
#undef ALLOC
  const int st = coarse_pattern(mg);
  if (st) {
    tpjb__mg_destroy(&mg);
    return TPJB_ERROR(ctx, st,
                      "reynolds: KLU setup of the coarsest multigrid level "
                      "failed on a %d x %d grid",
                      nx, nz);
  }
  *out = mg;
  return TPJB_SUCCESS;
nomem:
  tpjb__mg_destroy(&mg);
  return TPJB_ERR_NOMEM; /* recorded by tpjb_calloc */
}

double *tpjb__mg_cw(tpjb__mg *mg) {
  return mg->cw;
}
double *tpjb__mg_cs(tpjb__mg *mg) {
  return mg->cs;
}
double *tpjb__mg_diag(tpjb__mg *mg) {
  return mg->d;
}
int tpjb__mg_levels(const tpjb__mg *mg) {
  return mg->nlev;
}
int tpjb__mg_good(const tpjb__mg *mg) {
  return mg->good;
}
long tpjb__mg_coarse_factorizations(const tpjb__mg *mg) {
  return mg->coarse_facts;
}
void tpjb__mg_level_size(const tpjb__mg *mg, int l, int *nx, int *nz) {
  *nx = mg->L[l].nx;
  *nz = mg->L[l].nz;
}

/* ---------------------------------------------------------------------- */
/* numeric setup (R18, R19)                                                */
/* ---------------------------------------------------------------------- */

/* The 9-point stencil (corners 0) of level-0 cell c = (i, j) from cw, cs,
 * d, into s. */
static inline void fine_stencil_at(const tpjb__mg *mg, int c, int i, int j,
                                   double s[9]) {
  const mg_level *L = &mg->L[0];
  const int e = col_e(L, i);
  s[0] = s[2] = s[6] = s[8] = 0.0;
  s[K_C] = mg->d[c];
  s[3] = -mg->cw[c]; /* 0 at a Dirichlet end */
  s[5] = e >= 0 ? -mg->cw[e + L->nx * j] : 0.0;
  s[1] = -mg->cs[c];
  s[7] = j < L->nz - 1 ? -mg->cs[c + L->nx] : 0.0;
}

/* Stencil of cell c = (i, j) of level L: its row of the 9-point array,
 * or on level 0 (which has none unless it is the coarsest) formed in
 * buf. */
static inline const double *stencil_of(const tpjb__mg *mg, const mg_level *L,
                                       int c, int i, int j, double buf[9]) {
  if (L->a) return L->a + 9 * c;
  fine_stencil_at(mg, c, i, j, buf);
  return buf;
}

/* Level 0: 1/diagonal (and the 9-point array when level 0 is the
 * coarsest). */
static void fine_stencil(tpjb__mg *mg) {
  mg_level *L = &mg->L[0];
  const int nx = L->nx, nz = L->nz;
  for (int c = 0; c < L->n; c++)
    L->dinv[c] = mg->d[c] > 0.0 ? 1.0 / mg->d[c] : 0.0;
  if (!L->a) return;
  for (int j = 0; j < nz; j++)
    for (int i = 0; i < nx; i++)
      fine_stencil_at(mg, i + nx * j, i, j, L->a + 9 * (i + nx * j));
}

/* Interpolation weights of a level from its stencil (R18, Dendy 1982):
 *  coarse point: 1 (injection);
 *  F in x only:  w_side = -a'_side / a'_C, the stencil collapsed along z
 *                (a'_W = a_SW + a_W + a_NW, a'_C = a_S + a_C + a_N);
 *  F in z only:  the same collapsed along x;
 *  F in both:    w_J = -sum_k a_k P(nbr_k, J) / a_C over the neighbours
 *                (the corner J itself, weight 1, and the two edge cells
 *                next to it, with their weights from the cases above).
 * A decoupled (cavitated) row has no off-diagonal entries: its weights
 * are 0, and no neighbour takes a weight from it; a missing side (a
 * Dirichlet end) has no stencil entries, so its weight is 0 too. */
static void interp_weights(const tpjb__mg *mg, mg_level *L) {
  const int nx = L->nx, nz = L->nz;
  double buf[9];
  for (int j = 0; j < nz; j++) {
    const int zf = L->fz == 2 && j % 2 == 0;
    for (int i = 0; i < nx; i++) {
      const int xf = L->fx == 2 && i % 2 == 0, c = i + nx * j;
      const double *s = stencil_of(mg, L, c, i, j, buf);
      double *w = L->pw + 4 * c;
      w[0] = w[1] = w[2] = w[3] = 0.0;
      if (!xf && !zf) {
        w[0] = 1.0;
      } else if (xf != zf) {
        const double lo = xf ? s[0] + s[3] + s[6] : s[0] + s[1] + s[2];
        const double hi = xf ? s[2] + s[5] + s[8] : s[6] + s[7] + s[8];
        const double cc = xf ? s[1] + s[4] + s[7] : s[3] + s[4] + s[5];
        if (cc > 1e-12 * s[K_C]) {
          w[0] = -lo / cc;
          w[xf ? 1 : 2] = -hi / cc;
        }
      }
    }
  }
  if (L->fx != 2 || L->fz != 2) return;
  for (int j = 0; j < nz; j += 2)
    for (int i = 0; i < nx; i += 2) { /* F in both: even i and j */
      const int c = i + nx * j;
      const double *s = stencil_of(mg, L, c, i, j, buf);
      double *w = L->pw + 4 * c;
      if (!(s[K_C] > 0.0)) continue;
      const int cw = col_w(L, i), ce = col_e(L, i);
      const int xn[2] = {cw >= 0 ? cw + nx * j : -1,
                         ce >= 0 ? ce + nx * j : -1};
      const int zn[2] = {j > 0 ? c - nx : -1, j < nz - 1 ? c + nx : -1};
      for (int t = 0; t < 2; t++)
        for (int q = 0; q < 2; q++) {
          double acc = s[2 * q + 6 * t]; /* the corner, weight 1 */
          const double az = s[t ? 7 : 1], ax = s[q ? 5 : 3];
          if (az != 0.0 && zn[t] >= 0) acc += az * L->pw[4 * zn[t] + q];
          if (ax != 0.0 && xn[q] >= 0) acc += ax * L->pw[4 * xn[q] + 2 * t];
          w[q + 2 * t] = -acc / s[K_C];
        }
    }
}

/* Galerkin product A_{l+1} = P' A_l P (R19), row by row of the fine
 * level: t = (A P)(f, .) on the 3 x 3 coarse cells around the first
 * parent of f (the parents of f's neighbours lie there, R18), then
 * A_{l+1}(I, .) += P(f, I) t for the parents I of f. Then exact symmetry
 * (the two triangles are accumulated in different orders) and
 * 1/diagonal. */
static void galerkin(const tpjb__mg *mg, const mg_level *F, mg_level *C) {
  const int nx = F->nx, nz = F->nz, cnx = C->nx;
  const int *xc = F->xc, *zc = F->zc;
  int slots[4], ns = 0; /* parent slots that can carry a weight */
  for (int m = 0; m < 4; m++)
    if ((F->fx == 2 || !(m & 1)) && (F->fz == 2 || !(m & 2))) slots[ns++] = m;
  const int off[9] = {-nx - 1, -nx, -nx + 1, -1, 0, 1, nx - 1, nx, nx + 1};
  double *ac = C->a;
  memset(ac, 0, (size_t)9 * C->n * sizeof(double));
  for (int j = 0; j < nz; j++) {
    const signed char *relz = F->relz + 6 * j;
    for (int i = 0; i < nx; i++) {
      const int f = i + nx * j;
      double buf[9];
      const double *s = stencil_of(mg, F, f, i, j, buf);
      int nb[9];
      if (i > 0 && i < nx - 1 && j > 0 && j < nz - 1)
        for (int k = 0; k < 9; k++)
          nb[k] = f + off[k];
      else
        neighbours(F, i, j, nb);
      const signed char *relx = F->relx + 6 * i;
      double t9[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
      for (int k = 0; k < 9; k++) {
        if (s[k] == 0.0 || nb[k] < 0) continue;
        const double *wg = F->pw + 4 * nb[k];
        const int dx1 = k % 3, dz1 = k / 3;
        for (int u = 0; u < ns; u++) {
          const int q = slots[u];
          if (wg[q] == 0.0) continue;
          const int rx = relx[2 * dx1 + (q & 1)], rz = relz[2 * dz1 + (q >> 1)];
          t9[(rx + 1) + 3 * (rz + 1)] += s[k] * wg[q];
        }
      }
      const double *wf = F->pw + 4 * f;
      for (int u = 0; u < ns; u++) {
        const int m = slots[u];
        const double w = wf[m];
        if (w == 0.0) continue;
        const int rix = relx[2 + (m & 1)], riz = relz[2 + (m >> 1)];
        double *row =
            ac + 9 * (xc[2 * i + (m & 1)] + cnx * zc[2 * j + (m >> 1)]);
        for (int t = 0; t < 9; t++) {
          if (t9[t] == 0.0) continue;
          const int ddx = t % 3 - 1 - rix, ddz = t / 3 - 1 - riz;
          if (ddx < -1 || ddx > 1 || ddz < -1 || ddz > 1) continue; /* none */
          row[(ddx + 1) + 3 * (ddz + 1)] += w * t9[t];
        }
      }
    }
  }
  for (int j = 0; j < C->nz; j++)
    for (int i = 0; i < cnx; i++) {
      const int c = i + cnx * j;
      int nb[9];
      neighbours(C, i, j, nb);
      for (int k = 0; k < K_C; k++) {
        const int g = nb[k];
        if (g < 0) continue;
        const double avg = 0.5 * (ac[9 * c + k] + ac[9 * g + 8 - k]);
        ac[9 * c + k] = ac[9 * g + 8 - k] = avg;
      }
      const double d = ac[9 * c + K_C];
      C->dinv[c] = d > 0.0 ? 1.0 / d : 0.0;
    }
}

int tpjb__mg_setup(tpjb__mg *mg, tpjb_ctx *ctx) {
  fine_stencil(mg);
  for (int l = 0; l + 1 < mg->nlev; l++) {
    interp_weights(mg, &mg->L[l]);
    galerkin(mg, &mg->L[l], &mg->L[l + 1]);
  }
  /* coarsest: refactor on the fixed pivot sequence, checked (R20) */
  const mg_level *Lc = &mg->L[mg->nlev - 1];
  memset(mg->Ax, 0, (size_t)mg->cnnz * sizeof(double));
  for (int c = 0; c < Lc->n; c++)
    for (int k = 0; k < 9; k++)
      if (mg->pos[9 * c + k] >= 0)
        mg->Ax[mg->pos[9 * c + k]] += Lc->a[9 * c + k];
  klu_common *cm = &mg->common;
  mg->coarse_facts++;
  if (mg->num && klu_refactor(mg->Ap, mg->Ai, mg->Ax, mg->sym, mg->num, cm) &&
      cm->status == KLU_OK && klu_rcond(mg->sym, mg->num, cm) &&
      cm->rcond >= TPJB__MG_RCOND_MIN)
    return TPJB_SUCCESS;
  if (mg->num) klu_free_numeric(&mg->num, cm);
  mg->coarse_facts++;
  mg->num = klu_factor(mg->Ap, mg->Ai, mg->Ax, mg->sym, cm);
  if (mg->num && cm->status == KLU_OK && klu_rcond(mg->sym, mg->num, cm) &&
      cm->rcond >= TPJB__MG_RCOND_MIN)
    return TPJB_SUCCESS;
  const int nomem = cm->status == KLU_OUT_OF_MEMORY;
  if (mg->num) klu_free_numeric(&mg->num, cm);
  if (nomem)
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM,
                      "reynolds: KLU out of memory on the coarsest multigrid "
                      "level (%d cells)",
                      Lc->n);
  return TPJB_ERROR(ctx, TPJB_ERR_SINGULAR,
                    "reynolds: singular coarsest multigrid operator (%d x %d "
                    "cells, KLU status %d, rcond %g)",
                    Lc->nx, Lc->nz, cm->status, cm->rcond);
}

/* ---------------------------------------------------------------------- */
/* level 0: five-point operator                                            */
/* ---------------------------------------------------------------------- */

/* sum over the neighbours of cell (i, j) of coupling times x (level 0),
 * all neighbours, or with `first` only those before the cell in the
 * forward order (the others are not yet set in a first sweep from 0) */
static inline double nb5(const tpjb__mg *mg, const double *x, int i, int j,
                         int first) {
  const int nx = mg->L[0].nx, nz = mg->L[0].nz, per = mg->L[0].per;
  const int row = nx * j, c = row + i;
  const double *cw = mg->cw, *cs = mg->cs;
  double s = 0.0;
  if (i > 0)
    s += cw[c] * x[c - 1];
  else if (per && !first)
    s += cw[c] * x[row + nx - 1];
  if (i < nx - 1) {
    if (!first) s += cw[c + 1] * x[c + 1];
  } else if (per) {
    s += cw[row] * x[row]; /* cell 0 of the row: set before, also in a first */
  }
  if (j > 0) s += cs[c] * x[c - nx];
  if (j < nz - 1 && !first) s += cs[c + nx] * x[c + nx];
  return s;
}

double tpjb__mg_matvec(const tpjb__mg *mg, const double *x, double *y) {
  const int nx = mg->L[0].nx, nz = mg->L[0].nz;
  const double *cw = mg->cw, *cs = mg->cs, *d = mg->d;
  for (int j = 0; j < nz; j++) {
    const int row = nx * j;
    if (j > 0 && j < nz - 1 && nx > 2) {
      y[row] = d[row] * x[row] - nb5(mg, x, 0, j, 0);
      for (int c = row + 1; c < row + nx - 1; c++)
        y[c] = d[c] * x[c] - (cw[c] * x[c - 1] + cw[c + 1] * x[c + 1] +
                              cs[c] * x[c - nx] + cs[c + nx] * x[c + nx]);
      const int c = row + nx - 1;
      y[c] = d[c] * x[c] - nb5(mg, x, nx - 1, j, 0);
    } else {
      for (int i = 0; i < nx; i++)
        y[row + i] = d[row + i] * x[row + i] - nb5(mg, x, i, j, 0);
    }
  }
  double dot = 0.0;
  for (int c = 0; c < mg->L[0].n; c++)
    dot += x[c] * y[c];
  return dot;
}

/* res = b - A x right after a first forward sweep from 0 (level 0): the
 * sweep zeroed each row with the neighbours before it, so
 * res_c = -sum over the neighbours after c of a_cg x_g. */
static void residual0_after_first(const tpjb__mg *mg, const double *x,
                                  double *res) {
  const int nx = mg->L[0].nx, nz = mg->L[0].nz, per = mg->L[0].per;
  const double *cw = mg->cw, *cs = mg->cs;
  for (int j = 0; j < nz; j++) {
    const int row = nx * j;
    const double *csn = cs + row + nx, *xn = x + row + nx;
    double *rr = res + row;
    const double *cwr = cw + row, *xr = x + row;
    if (j < nz - 1)
      for (int i = 0; i < nx - 1; i++)
        rr[i] = cwr[i + 1] * xr[i + 1] + csn[i] * xn[i];
    else
      for (int i = 0; i < nx - 1; i++)
        rr[i] = cwr[i + 1] * xr[i + 1];
    rr[nx - 1] = j < nz - 1 ? csn[nx - 1] * xn[nx - 1] : 0.0;
    if (per) rr[0] += cwr[0] * xr[nx - 1]; /* west of cell 0 comes later */
  }
}

/* Lexicographic Gauss-Seidel sweep on level 0: forward (first: from
 * x = 0, whatever x holds) or backward. */
static void gs0_forward(const tpjb__mg *mg, const double *b, double *x,
                        int first) {
  const int nx = mg->L[0].nx, nz = mg->L[0].nz;
  const double *cw = mg->cw, *cs = mg->cs, *dinv = mg->L[0].dinv;
  for (int j = 0; j < nz; j++) {
    const int row = nx * j;
    const int fast = j > 0 && (first || j < nz - 1);
    x[row] = (b[row] + nb5(mg, x, 0, j, first)) * dinv[row];
    if (fast && first) {
      for (int c = row + 1; c < row + nx - 1; c++)
        x[c] = (b[c] + cw[c] * x[c - 1] + cs[c] * x[c - nx]) * dinv[c];
    } else if (fast) {
      for (int c = row + 1; c < row + nx - 1; c++)
        x[c] = (b[c] + cw[c] * x[c - 1] + cw[c + 1] * x[c + 1] +
                cs[c] * x[c - nx] + cs[c + nx] * x[c + nx]) *
               dinv[c];
    } else {
      for (int i = 1; i < nx - 1; i++)
        x[row + i] = (b[row + i] + nb5(mg, x, i, j, first)) * dinv[row + i];
    }
    if (nx > 1)
      x[row + nx - 1] =
          (b[row + nx - 1] + nb5(mg, x, nx - 1, j, first)) * dinv[row + nx - 1];
  }
}

static void gs0_backward(const tpjb__mg *mg, const double *b, double *x) {
  const int nx = mg->L[0].nx, nz = mg->L[0].nz;
  const double *cw = mg->cw, *cs = mg->cs, *dinv = mg->L[0].dinv;
  for (int j = nz - 1; j >= 0; j--) {
    const int row = nx * j;
    const int fast = j > 0 && j < nz - 1;
    if (nx > 1)
      x[row + nx - 1] =
          (b[row + nx - 1] + nb5(mg, x, nx - 1, j, 0)) * dinv[row + nx - 1];
    if (fast) {
      for (int c = row + nx - 2; c > row; c--)
        x[c] = (b[c] + cw[c] * x[c - 1] + cw[c + 1] * x[c + 1] +
                cs[c] * x[c - nx] + cs[c + nx] * x[c + nx]) *
               dinv[c];
    } else {
      for (int i = nx - 2; i > 0; i--)
        x[row + i] = (b[row + i] + nb5(mg, x, i, j, 0)) * dinv[row + i];
    }
    x[row] = (b[row] + nb5(mg, x, 0, j, 0)) * dinv[row];
  }
}

/* ---------------------------------------------------------------------- */
/* levels >= 1: nine-point operator                                        */
/* ---------------------------------------------------------------------- */

/* sum over the off-diagonal neighbours of a_k x_nbr for cell (i, j); with
 * `first` only the neighbours before the cell in the forward order */
static inline double off9(const mg_level *L, const double *s, const double *x,
                          int i, int j, int first) {
  int nb[9];
  neighbours(L, i, j, nb);
  const int c = nb[K_C];
  double acc = 0.0;
  for (int k = 0; k < 9; k++)
    if (k != K_C && nb[k] >= 0 && (!first || nb[k] < c)) acc += s[k] * x[nb[k]];
  return acc;
}

/* interior cell: all 8 neighbours exist, at fixed offsets */
static inline double off9_in(const double *s, const double *x, int c, int nx) {
  return s[0] * x[c - nx - 1] + s[1] * x[c - nx] + s[2] * x[c - nx + 1] +
         s[3] * x[c - 1] + s[5] * x[c + 1] + s[6] * x[c + nx - 1] +
         s[7] * x[c + nx] + s[8] * x[c + nx + 1];
}

static void gs9_forward(const mg_level *L, const double *b, double *x,
                        int first) {
  const int nx = L->nx, nz = L->nz;
  const double *a = L->a, *dinv = L->dinv;
  for (int j = 0; j < nz; j++) {
    const int row = nx * j;
    if (j == 0 || (!first && j == nz - 1) || nx < 3) {
      for (int i = 0; i < nx; i++)
        x[row + i] = (b[row + i] - off9(L, a + 9 * (row + i), x, i, j, first)) *
                     dinv[row + i];
      continue;
    }
    x[row] = (b[row] - off9(L, a + 9 * row, x, 0, j, first)) * dinv[row];
    if (first) { /* only the neighbours before the cell are set */
      for (int c = row + 1; c < row + nx - 1; c++) {
        const double *s = a + 9 * c;
        x[c] = (b[c] - (s[0] * x[c - nx - 1] + s[1] * x[c - nx] +
                        s[2] * x[c - nx + 1] + s[3] * x[c - 1])) *
               dinv[c];
      }
    } else {
      for (int c = row + 1; c < row + nx - 1; c++)
        x[c] = (b[c] - off9_in(a + 9 * c, x, c, nx)) * dinv[c];
    }
    const int c = row + nx - 1;
    x[c] = (b[c] - off9(L, a + 9 * c, x, nx - 1, j, first)) * dinv[c];
  }
}

static void gs9_backward(const mg_level *L, const double *b, double *x) {
  const int nx = L->nx, nz = L->nz;
  const double *a = L->a, *dinv = L->dinv;
  for (int j = nz - 1; j >= 0; j--) {
    const int row = nx * j;
    if (j == 0 || j == nz - 1 || nx < 3) {
      for (int i = nx - 1; i >= 0; i--)
        x[row + i] = (b[row + i] - off9(L, a + 9 * (row + i), x, i, j, 0)) *
                     dinv[row + i];
      continue;
    }
    int c = row + nx - 1;
    x[c] = (b[c] - off9(L, a + 9 * c, x, nx - 1, j, 0)) * dinv[c];
    for (c = row + nx - 2; c > row; c--)
      x[c] = (b[c] - off9_in(a + 9 * c, x, c, nx)) * dinv[c];
    x[row] = (b[row] - off9(L, a + 9 * row, x, 0, j, 0)) * dinv[row];
  }
}

/* res = b - A x right after a first forward sweep from 0: minus the sum
 * over the neighbours after the cell (as residual0_after_first). */
static double after9(const mg_level *L, const double *x, int i, int j) {
  int nb[9];
  neighbours(L, i, j, nb);
  const double *s = L->a + 9 * nb[K_C];
  double o = 0.0;
  for (int k = 0; k < 9; k++)
    if (nb[k] > nb[K_C]) o += s[k] * x[nb[k]];
  return -o;
}

static void residual9_after_first(const mg_level *L, const double *x,
                                  double *res) {
  const int nx = L->nx, nz = L->nz;
  for (int j = 0; j < nz; j++) {
    const int row = nx * j;
    if (j == nz - 1 || nx < 3) {
      for (int i = 0; i < nx; i++)
        res[row + i] = after9(L, x, i, j);
      continue;
    }
    res[row] = after9(L, x, 0, j);
    for (int c = row + 1; c < row + nx - 1; c++) {
      const double *s = L->a + 9 * c;
      res[c] = -(s[5] * x[c + 1] + s[6] * x[c + nx - 1] + s[7] * x[c + nx] +
                 s[8] * x[c + nx + 1]);
    }
    res[row + nx - 1] = after9(L, x, nx - 1, j);
  }
}

/* ---------------------------------------------------------------------- */
/* V-cycle (R20)                                                           */
/* ---------------------------------------------------------------------- */

/* C->b = P' res (P from level l + 1 to level l), gathered per coarse
 * cell from its children (at most 3 x 3) */
static void restrict_to(const mg_level *F, const double *res, mg_level *C) {
  const int nx = F->nx, cnx = C->nx, cnz = C->nz;
  for (int Z = 0; Z < cnz; Z++) {
    const int *kz = F->kz + 3 * Z;
    const double *rp[3], *wp[3]; /* child rows: residual, weights (slot t) */
    int nb = 0;
    for (int b = 0; b < 3 && kz[b] >= 0; b++, nb++) {
      rp[b] = res + nx * kz[b];
      wp[b] = F->pw + 4 * nx * kz[b] + 2 * F->kt[3 * Z + b];
    }
    double *cb = C->b + cnx * Z;
    if (F->fx == 1) { /* children: the same column, slot 0 */
      for (int X = 0; X < cnx; X++) {
        double acc = 0.0;
        for (int b = 0; b < nb; b++)
          acc += wp[b][4 * X] * rp[b][X];
        cb[X] = acc;
      }
      continue;
    }
    for (int X = 0; X < cnx; X++) {
      double acc = 0.0;
      if (2 * X + 2 < nx) { /* columns 2X (slot 1), 2X + 1, 2X + 2 (0) */
        const int i = 2 * X;
        for (int b = 0; b < nb; b++)
          acc += wp[b][4 * i + 1] * rp[b][i] + wp[b][4 * i + 4] * rp[b][i + 1] +
                 wp[b][4 * i + 8] * rp[b][i + 2];
      } else {
        const int *kx = F->kx + 3 * X;
        const signed char *ks = F->ks + 3 * X;
        for (int b = 0; b < nb; b++)
          for (int a = 0; a < 3 && kx[a] >= 0; a++)
            acc += wp[b][4 * kx[a] + ks[a]] * rp[b][kx[a]];
      }
      cb[X] = acc;
    }
  }
}

/* x += P xc: coarse points take 1 term, edge cells 2, F-F cells 4 */
static void prolong_add(const mg_level *F, const mg_level *C, double *x) {
  const int nx = F->nx, nz = F->nz, cnx = C->nx;
  const int *xc = F->xc;
  for (int j = 0; j < nz; j++) {
    const double *e0 = C->x + cnx * F->zc[2 * j];
    const double *e1 = C->x + cnx * F->zc[2 * j + 1];
    const double *w = F->pw + 4 * nx * j;
    double *xr = x + nx * j;
    const int zf = F->fz == 2 && j % 2 == 0; /* an F row: 2 z-terms */
    if (F->fx == 2) {
      for (int i = 1; i < nx; i += 2) { /* coarse columns */
        const int X = xc[2 * i];
        xr[i] += w[4 * i] * e0[X] + (zf ? w[4 * i + 2] * e1[X] : 0.0);
      }
      for (int i = 0; i < nx; i += 2) { /* F columns */
        const int X0 = xc[2 * i], X1 = xc[2 * i + 1];
        double acc = w[4 * i] * e0[X0] + w[4 * i + 1] * e0[X1];
        if (zf) acc += w[4 * i + 2] * e1[X0] + w[4 * i + 3] * e1[X1];
        xr[i] += acc;
      }
    } else if (zf) {
      for (int i = 0; i < nx; i++)
        xr[i] += w[4 * i] * e0[i] + w[4 * i + 2] * e1[i];
    } else {
      for (int i = 0; i < nx; i++)
        xr[i] += w[4 * i] * e0[i];
    }
  }
}

static void cycle(tpjb__mg *mg, int l, const double *b, double *x) {
  mg_level *L = &mg->L[l];
  if (l == mg->nlev - 1) {
    memcpy(mg->cb, b, (size_t)L->n * sizeof(double));
    if (mg->num) klu_solve(mg->sym, mg->num, L->n, 1, mg->cb, &mg->common);
    memcpy(x, mg->cb, (size_t)L->n * sizeof(double));
    return;
  }
  mg_level *C = &mg->L[l + 1];
  if (l == 0) {
    gs0_forward(mg, b, x, 1);
    residual0_after_first(mg, x, L->res);
  } else {
    gs9_forward(L, b, x, 1);
    residual9_after_first(L, x, L->res);
  }
  restrict_to(L, L->res, C);
  cycle(mg, l + 1, C->b, C->x);
  prolong_add(L, C, x);
  if (l == 0)
    gs0_backward(mg, b, x);
  else
    gs9_backward(L, b, x);
}

void tpjb__mg_vcycle(tpjb__mg *mg, const double *r, double *z) {
  cycle(mg, 0, r, z);
}

/* ---------------------------------------------------------------------- */
/* PCG                                                                     */
/* ---------------------------------------------------------------------- */

/* ||v||_inf, NaN when v holds a NaN or an infinity */
static double norm_inf(const double *v, int n) {
  double m = 0.0, sum = 0.0;
  for (int c = 0; c < n; c++) {
    const double a = fabs(v[c]);
    m = a > m ? a : m;
    sum += a;
  }
  return isfinite(sum) ? m : NAN;
}

/* res = b - A x; returns ||res||_inf */
static double true_residual(const tpjb__mg *mg, const double *b,
                            const double *x, double *res) {
  tpjb__mg_matvec(mg, x, res);
  const int n = mg->L[0].n;
  for (int c = 0; c < n; c++)
    res[c] = b[c] - res[c];
  return norm_inf(res, n);
}

int tpjb__mg_pcg(tpjb__mg *mg, const double *b, double *x, double rtol,
                 double atol, double anorm, int max_iter, double *res,
                 double *z, double *d, double *q, int *iters) {
  const int n = mg->L[0].n;
  *iters = 0;
  const double bn = norm_inf(b, n);
  double rn = true_residual(mg, b, x, res);
  if (!(rn <= bn)) { /* the start is worse than 0 (or not finite) */
    memset(x, 0, (size_t)n * sizeof(double));
    memcpy(res, b, (size_t)n * sizeof(double));
    rn = bn;
  }
  double xn = norm_inf(x, n);
  if (rn <= rtol * (anorm * xn + bn) + atol) return 0;
  double rz = 0.0;
  int fails = 0;
  for (int k = 1; k <= max_iter; k++) {
    *iters = k;
    tpjb__mg_vcycle(mg, res, z);
    double rz_new = 0.0;
    for (int c = 0; c < n; c++)
      rz_new += res[c] * z[c];
    if (!(rz_new > 0.0) || !isfinite(rz_new)) return -1; /* breakdown */
    if (k == 1) {
      memcpy(d, z, (size_t)n * sizeof(double)); /* d may hold garbage */
    } else {
      const double beta = rz_new / rz;
      for (int c = 0; c < n; c++)
        d[c] = z[c] + beta * d[c];
    }
    rz = rz_new;
    const double dq = tpjb__mg_matvec(mg, d, q);
    if (!(dq > 0.0) || !isfinite(dq)) return -1;
    const double alpha = rz / dq;
    rn = 0.0; /* NaN caught by the dot products and the confirmation */
    for (int c = 0; c < n; c++) {
      x[c] += alpha * d[c];
      res[c] -= alpha * q[c];
      const double a = fabs(res[c]);
      rn = a > rn ? a : rn;
    }
    /* ||x|| at the first iteration (the V-cycle brings x within a few
     * per cent of the solution), then only when the test may pass */
    if (k > 1 && rn > 2.0 * (rtol * (anorm * xn + bn) + atol)) continue;
    xn = norm_inf(x, n);
    if (!isfinite(xn)) return -1;
    const double target = rtol * (anorm * xn + bn) + atol;
    if (rn <= target) {
      /* confirm with the true residual, which replaces the recursive one
       * if the iteration goes on */
      rn = true_residual(mg, b, x, res);
      if (rn <= target) return 0;
      if (++fails > 4) return -1; /* stagnating at round-off: give up */
    }
  }
  return -1;
}
