/* Contract of include/tpjb/reynolds.h (docs/theory/reynolds.md §5.7):
 *  - the discrete system against a dense reference assembled here from the
 *    header's equations (random coefficients; Dirichlet, periodic, and
 *    periodic nx = 2 where two faces join the same pair of cells);
 *  - the assembled matrix is a symmetric M-matrix, also with cavitation
 *    (white-box, through reynolds_impl.h);
 *  - bad coefficients: TPJB_ERR_SINGULAR naming the face (i, j); bad s,
 *    cx, seam, bc, grid: TPJB_ERR_INPUT with the values; outputs untouched;
 *  - allocation-failure injection in create (cleanup through destroy;
 *    leaks show under ASan);
 *  - NULL handling, defaults, counters. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "reynolds/reynolds_impl.h"
#include "test.h"
#include "reynolds_test_util.h"

#define CHECK_MSG(ctx, text)                                                   \
  do {                                                                         \
    const char *m_ = tpjb_ctx_message(ctx);                                    \
    test_checks++;                                                             \
    if (!strstr(m_, (text))) {                                                 \
      test_failures++;                                                         \
      fprintf(stderr, "%s:%d: message \"%s\" lacks \"%s\"\n", __FILE__,        \
              __LINE__, m_, (text));                                           \
    }                                                                          \
  } while (0)

static unsigned long long rng_state = 88172645463325252ull;
static double urand(void) { /* xorshift64, uniform in [0, 1) */
  rng_state ^= rng_state << 13;
  rng_state ^= rng_state >> 7;
  rng_state ^= rng_state << 17;
  return (double)(rng_state >> 11) * (1.0 / 9007199254740992.0);
}

/* Dense Gaussian elimination with partial pivoting, a (n x n, row major). */
static void dense_solve(int n, double *a, double *b) {
  for (int k = 0; k < n; k++) {
    int piv = k;
    for (int i = k + 1; i < n; i++)
      if (fabs(a[i * n + k]) > fabs(a[piv * n + k])) piv = i;
    for (int j = 0; j < n; j++) {
      const double t = a[k * n + j];
      a[k * n + j] = a[piv * n + j];
      a[piv * n + j] = t;
    }
    const double t = b[k];
    b[k] = b[piv];
    b[piv] = t;
    for (int i = k + 1; i < n; i++) {
      const double l = a[i * n + k] / a[k * n + k];
      for (int j = k; j < n; j++)
        a[i * n + j] -= l * a[k * n + j];
      b[i] -= l * b[k];
    }
  }
  for (int k = n - 1; k >= 0; k--) {
    for (int j = k + 1; j < n; j++)
      b[k] -= a[k * n + j] * b[j];
    b[k] /= a[k * n + k];
  }
}

/* Full-film system straight from the header: each face contributes its
 * mass flow Q = G (p_a - p_b) + c len (G = k len/dist) to the balance
 * outflow - inflow + s dx dz = 0 of the cells on either side. */
static void dense_reference(int nx, int nz, int periodic) {
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  const double lx = 0.03 * nx, lz = 0.02 * nz;
  tpjb_reynolds_grid grid = {nx, nz, lx, lz, periodic};
  tpjb_reynolds *r = NULL;
  CHECK_STATUS(test_create(&grid, ctx, &r), TPJB_SUCCESS);
  if (!r) return;
  const int n = nx * nz;
  const double dx = lx / nx, dz = lz / nz;
  double *kx = test_kx(r), *kz = test_kz(r);
  double *cx = test_cx(r), *s = test_s(r);
  for (int f = 0; f < (nx + 1) * nz; f++) {
    kx[f] = 1e-10 * (0.2 + urand());
    cx[f] = 0.01 * (urand() - 0.3);
  }
  for (int f = 0; f < nx * (nz + 1); f++)
    kz[f] = 1e-10 * (0.2 + urand());
  for (int c = 0; c < n; c++)
    s[c] = 0.5 * (urand() - 0.5);
  if (periodic)
    for (int j = 0; j < nz; j++) {
      kx[nx + (nx + 1) * j] = kx[(nx + 1) * j];
      cx[nx + (nx + 1) * j] = cx[(nx + 1) * j];
    }
  tpjb_reynolds_bc bc;
  tpjb_reynolds_bc_default(&bc);
  bc.p_lead = 3e5;
  bc.p_trail = -1e5;
  bc.p_side = 2e5;
  bc.p_cav = -1e15;
  double *A = calloc((size_t)n * n, sizeof(double));
  double *f = calloc((size_t)n, sizeof(double));
  for (int c = 0; c < n; c++)
    f[c] = -s[c] * dx * dz;
  for (int j = 0; j < nz; j++)
    for (int i = 0; i < nx; i++) {
      const int c = i + nx * j;
      /* east face of c */
      {
        const int fe = i + 1 + (nx + 1) * j;
        const int e = i < nx - 1 ? c + 1 : (periodic ? nx * j : -1);
        const double g = kx[fe] * dz / (e < 0 ? dx / 2 : dx);
        A[c * n + c] += g;
        f[c] -= cx[fe] * dz; /* Couette outflow */
        if (e >= 0) {
          A[c * n + e] -= g;
          A[e * n + e] += g;
          A[e * n + c] -= g;
          f[e] += cx[fe] * dz;
        } else {
          f[c] += g * bc.p_trail;
        }
      }
      if (i == 0 && !periodic) { /* lead face */
        const double g = kx[(nx + 1) * j] * dz / (dx / 2);
        A[c * n + c] += g;
        f[c] += g * bc.p_lead + cx[(nx + 1) * j] * dz;
      }
      /* north face of c */
      {
        const int fn = i + nx * (j + 1);
        const int no = j < nz - 1 ? c + nx : -1;
        const double g = kz[fn] * dx / (no < 0 ? dz / 2 : dz);
        A[c * n + c] += g;
        if (no >= 0) {
          A[c * n + no] -= g;
          A[no * n + no] += g;
          A[no * n + c] -= g;
        } else {
          f[c] += g * bc.p_side;
        }
      }
      if (j == 0) {
        const double g = kz[i] * dx / (dz / 2);
        A[c * n + c] += g;
        f[c] += g * bc.p_side;
      }
    }
  dense_solve(n, A, f);
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  const double *p = tpjb_reynolds_pressure(r);
  double err = 0.0, pm = 0.0;
  for (int c = 0; c < n; c++) {
    err = fmax(err, fabs(p[c] - f[c]));
    pm = fmax(pm, fabs(f[c]));
  }
  printf("dense reference %d x %d %s: max |p - p_dense| = %.3e (p_max %.3e)\n",
         nx, nz, periodic ? "periodic" : "dirichlet", err, pm);
  CHECK(err <= 1e-11 * pm);
  free(A);
  free(f);
  test_destroy(&r);
  tpjb_ctx_destroy(&ctx);
}

/* White-box: the CSC matrix after the last iteration is symmetric, has a
 * positive diagonal and non-positive off-diagonals, and cavitated rows and
 * columns carry no off-diagonal value. */
static void check_matrix(const tpjb_reynolds *r) {
  int asym = 0, sign = 0, cavcoup = 0;
  for (int col = 0; col < r->n; col++)
    for (int q = r->Ap[col]; q < r->Ap[col + 1]; q++) {
      const int row = r->Ai[q];
      const double v = r->Ax[q];
      if (row == col) {
        if (!(v > 0)) sign++;
        continue;
      }
      if (v > 0) sign++;
      if ((r->cav[row] || r->cav[col]) && v != 0.0) cavcoup++;
      int found = 0;
      for (int t = r->Ap[row]; t < r->Ap[row + 1]; t++)
        if (r->Ai[t] == col) found = 1, asym += r->Ax[t] != v;
      asym += !found;
    }
  CHECK(asym == 0);
  CHECK(sign == 0);
  CHECK(cavcoup == 0);
}

static void matrix_structure(tpjb_ctx *ctx) {
  tpjb_reynolds_grid grid = {12, 6, 0.1, 0.05, 0};
  tpjb_reynolds *r = NULL;
  CHECK_STATUS(test_create(&grid, ctx, &r), TPJB_SUCCESS);
  if (!r) return;
  CHECK(r->nnz == 5 * 72 - 2 * 12 - 2 * 6);
  double *kx = test_kx(r), *kz = test_kz(r);
  double *cx = test_cx(r);
  for (int j = 0; j < 6; j++)
    for (int i = 0; i <= 12; i++) {
      const double h = 1.0 + 0.8 * cos(2 * TPJB_PI * i / 12.0); /* conv-div */
      kx[i + 13 * j] = 1e-10 * h * h * h;
      cx[i + 13 * j] = 0.01 * h;
    }
  for (int f = 0; f < 12 * 7; f++)
    kz[f] = 1e-10;
  tpjb_reynolds_bc bc;
  tpjb_reynolds_bc_default(&bc);
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  CHECK(tpjb_reynolds_stats_of(r)->n_cavitated > 0);
  check_matrix(r);
  test_destroy(&r);
  /* periodic nx = 2: one pattern entry shared by two faces */
  tpjb_reynolds_grid g2 = {2, 3, 0.1, 0.05, 1};
  CHECK_STATUS(test_create(&g2, ctx, &r), TPJB_SUCCESS);
  if (!r) return;
  CHECK(r->nnz == 6 + 6 + 2 * 4); /* diag, E = W neighbour, 4 z-couplings */
  test_destroy(&r);
}

/* Allocator that fails on the k-th call (counting from 0). */
typedef struct {
  int calls, fail_at;
} fail_alloc;
static void *fa_malloc(size_t size, void *u) {
  fail_alloc *a = u;
  return a->calls++ == a->fail_at ? NULL : malloc(size ? size : 1);
}
static void *fa_calloc(size_t n, size_t size, void *u) {
  fail_alloc *a = u;
  return a->calls++ == a->fail_at ? NULL : calloc(n ? n : 1, size ? size : 1);
}
static void fa_free(void *p, void *u) {
  (void)u;
  free(p);
}

static void alloc_failures(void) {
  tpjb_reynolds_grid grid = {8, 5, 0.1, 0.05, 0};
  int k, ok = 0, bad = 0;
  for (k = 0; k < 1000 && !ok; k++) {
    fail_alloc fa = {0, -1};
    tpjb_allocator al = {fa_malloc, fa_calloc, fa_free, &fa};
    tpjb_ctx *ctx = NULL;
    if (tpjb_ctx_create(&al, &ctx)) continue; /* the context itself */
    fa.calls = 0;
    fa.fail_at = k;
    tpjb_reynolds *r = (tpjb_reynolds *)&grid; /* must be overwritten */
    const int st = test_create(&grid, ctx, &r);
    if (st == TPJB_SUCCESS) {
      ok = 1;
      test_destroy(&r);
      CHECK(r == NULL);
    } else if (st != TPJB_ERR_NOMEM || r != NULL ||
               tpjb_ctx_status(ctx) != TPJB_ERR_NOMEM) {
      bad++;
    }
    tpjb_ctx_destroy(&ctx);
  }
  printf("allocation failure injection: create survives failures of each "
         "of its first %d allocations\n",
         k - 1);
  CHECK(ok);
  CHECK(bad == 0);
  CHECK(k - 1 >= 35); /* the struct and its 34 arrays, PCG work included */
}

static void errors(tpjb_ctx *ctx) {
  tpjb_reynolds *r = (tpjb_reynolds *)ctx;
  /* grids */
  tpjb_reynolds_grid g1 = {1, 5, 0.1, 0.05, 0};
  CHECK_STATUS(test_create(&g1, ctx, &r), TPJB_ERR_INPUT);
  CHECK(r == NULL);
  CHECK_MSG(ctx, "nx = 1");
  tpjb_reynolds_grid g2 = {4, 5, 0.1, 0.0, 0};
  CHECK_STATUS(test_create(&g2, ctx, &r), TPJB_ERR_INPUT);
  CHECK_MSG(ctx, "lz = 0 m");
  tpjb_reynolds_grid g3 = {4, 5, NAN, 0.1, 0};
  CHECK_STATUS(test_create(&g3, ctx, &r), TPJB_ERR_INPUT);
  tpjb_reynolds_grid g4 = {100000, 100000, 0.1, 0.1, 0};
  CHECK_STATUS(test_create(&g4, ctx, &r), TPJB_ERR_INPUT);
  CHECK_MSG(ctx, "too large");
  CHECK_STATUS(test_create(NULL, ctx, &r), TPJB_ERR_INPUT);
  CHECK_STATUS(test_create(&g1, ctx, NULL), TPJB_ERR_INPUT);

  tpjb_reynolds_grid grid = {6, 5, 0.06, 0.05, 0};
  CHECK_STATUS(test_create(&grid, ctx, &r), TPJB_SUCCESS);
  if (!r) return;
  CHECK(tpjb_reynolds_grid_of(r)->nx == 6);
  const tpjb_reynolds_stats *st = tpjb_reynolds_stats_of(r);
  CHECK(st->factorizations == 0 && st->solves == 0 && st->iterations == 0);
  CHECK(st->preconditioned_iterations == 0 &&
        st->refactorizations_avoided == 0 && st->reuse_rejected == 0);
  double lead = 1, trail = 1, side = 1;
  tpjb_reynolds_edge_flows(r, &lead, &trail, &side);
  CHECK(lead == 0 && trail == 0 && side == 0);
  tpjb_reynolds_edge_flows(r, NULL, NULL, NULL);
  double dp[30];
  CHECK_STATUS(tpjb_reynolds_sensitivity(r, NULL, NULL, NULL, NULL, dp, ctx),
               TPJB_ERR_INPUT);
  CHECK_MSG(ctx, "successful solve first");

  tpjb_reynolds_bc bc;
  tpjb_reynolds_bc_default(&bc);
  CHECK(bc.max_iter == 100 && bc.r_tol == 1e-10 && bc.p_lead == 0 &&
        bc.p_trail == 0 && bc.p_side == 0 && bc.p_cav == 0);
  CHECK(bc.reuse_factorization == 1 && bc.reuse_max_iter == 8);
  /* all coefficients still 0 from create */
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_ERR_SINGULAR);
  CHECK_MSG(ctx, "x-face (i, j) = (0, 0)");

  double *kx = test_kx(r), *kz = test_kz(r);
  double *cx = test_cx(r), *s = test_s(r);
  for (int f = 0; f < 7 * 5; f++)
    kx[f] = 1e-10, cx[f] = 0.01 * (1 - f % 7 / 7.);
  for (int f = 0; f < 6 * 6; f++)
    kz[f] = 1e-10;
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  double p_good[30];
  memcpy(p_good, tpjb_reynolds_pressure(r), sizeof p_good);
  CHECK(st->factorizations >= 1 &&
        st->solves == st->factorizations + st->preconditioned_iterations);

  kx[3 + 7 * 2] = 0.0; /* x-face (3, 2) */
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_ERR_SINGULAR);
  printf("zero kx: \"%s\"\n", tpjb_ctx_message(ctx));
  CHECK_MSG(ctx, "kx = 0 m s on x-face (i, j) = (3, 2)");
  kx[3 + 7 * 2] = 1e-10;
  kx[6 + 7 * 4] = -2e-10; /* trailing boundary face (6, 4) */
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_ERR_SINGULAR);
  CHECK_MSG(ctx, "kx = -2e-10 m s on x-face (i, j) = (6, 4)");
  kx[6 + 7 * 4] = 1e-10;
  kz[1 + 6 * 4] = NAN; /* z-face (1, 4) */
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_ERR_SINGULAR);
  printf("NaN kz: \"%s\"\n", tpjb_ctx_message(ctx));
  CHECK_MSG(ctx, "on z-face (i, j) = (1, 4)");
  kz[1 + 6 * 4] = INFINITY;
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_ERR_SINGULAR);
  kz[1 + 6 * 4] = 1e-10;
  s[2 + 6 * 3] = INFINITY;
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_ERR_INPUT);
  CHECK_MSG(ctx, "cell (i, j) = (2, 3)");
  s[2 + 6 * 3] = 0.0;
  cx[5] = NAN;
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_ERR_INPUT);
  CHECK_MSG(ctx, "cx = nan");
  cx[5] = 0.01;
  /* outputs untouched by the failures; the factors still match them */
  CHECK(memcmp(p_good, tpjb_reynolds_pressure(r), sizeof p_good) == 0);
  CHECK_STATUS(tpjb_reynolds_sensitivity(r, NULL, NULL, NULL, NULL, NULL, ctx),
               TPJB_ERR_INPUT);
  CHECK_STATUS(tpjb_reynolds_sensitivity(r, NULL, NULL, NULL, NULL, dp, ctx),
               TPJB_SUCCESS);
  for (int c = 0; c < 30; c++)
    CHECK(dp[c] == 0.0); /* zero derivative */

  /* bc */
  tpjb_reynolds_bc b2 = bc;
  b2.max_iter = 0;
  CHECK_STATUS(test_solve(r, &b2, ctx), TPJB_ERR_INPUT);
  CHECK_MSG(ctx, "max_iter = 0");
  b2 = bc;
  b2.r_tol = -1.0;
  CHECK_STATUS(test_solve(r, &b2, ctx), TPJB_ERR_INPUT);
  CHECK_MSG(ctx, "r_tol = -1");
  b2 = bc;
  b2.reuse_max_iter = 0;
  CHECK_STATUS(test_solve(r, &b2, ctx), TPJB_ERR_INPUT);
  CHECK_MSG(ctx, "reuse_max_iter = 0 must be >= 1");
  b2.reuse_factorization = 0; /* the limit is not used then */
  CHECK_STATUS(test_solve(r, &b2, ctx), TPJB_SUCCESS);
  b2 = bc;
  b2.p_side = NAN;
  CHECK_STATUS(test_solve(r, &b2, ctx), TPJB_ERR_INPUT);
  CHECK_STATUS(test_solve(r, NULL, ctx), TPJB_ERR_INPUT);
  CHECK_STATUS(test_solve(NULL, &bc, ctx), TPJB_ERR_INPUT);
  test_destroy(&r);
  CHECK(r == NULL);

  /* periodic seam: face nx must equal face 0 */
  tpjb_reynolds_grid gp = {6, 5, 0.06, 0.05, 1};
  CHECK_STATUS(test_create(&gp, ctx, &r), TPJB_SUCCESS);
  if (!r) return;
  kx = test_kx(r);
  kz = test_kz(r);
  for (int f = 0; f < 7 * 5; f++)
    kx[f] = 1e-10;
  for (int f = 0; f < 6 * 6; f++)
    kz[f] = 1e-10;
  kx[6 + 7 * 1] = 1.1e-10;
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_ERR_INPUT);
  CHECK_MSG(ctx, "periodic seam row j = 1");
  kx[6 + 7 * 1] = 1e-10 * (1 + 1e-14); /* round-off is accepted */
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  test_destroy(&r);

  /* NULL tolerance */
  tpjb_reynolds_destroy(NULL);
  test_destroy(&r);
  tpjb_reynolds_reset(NULL);
  tpjb_reynolds_bc_default(NULL);
  CHECK(tpjb_reynolds_pressure(NULL) == NULL);
  CHECK_STATUS(tpjb_reynolds_set_coefficients(NULL, NULL, NULL, NULL, NULL, ctx),
               TPJB_ERR_INPUT);
  CHECK(tpjb_reynolds_stats_of(NULL) == NULL);
  tpjb_reynolds_edge_flows(NULL, &lead, NULL, NULL);
  CHECK(lead == 0.0);
  tpjb_reynolds_face_fluxes(NULL, NULL, NULL);
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  dense_reference(5, 4, 0);
  dense_reference(5, 4, 1);
  dense_reference(2, 3, 1);
  dense_reference(3, 2, 0);
  matrix_structure(ctx);
  errors(ctx);
  alloc_failures();
  tpjb_ctx_destroy(&ctx);
  return test_report("test_reynolds_api");
}
