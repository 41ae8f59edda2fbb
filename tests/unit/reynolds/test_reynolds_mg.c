/* Multigrid path of the Reynolds solver (docs/theory/reynolds.md §3.6,
 * §5.9):
 *  - the multigrid path (PCG + black-box multigrid V-cycle) gives the
 *    pressures, cavitated sets and sensitivities of the direct path (KLU)
 *    on cavitating films: a partial pad, a 360 deg journal (periodic x),
 *    a half pad with the z = 0 symmetry plane, odd grid sizes, a
 *    periodic grid whose coarsening stops at an odd size, anisotropic
 *    cells (semi-coarsening);
 *  - the complementarity conditions hold on the multigrid solution (exact
 *    p >= p_cav, cavitated cells at p_cav, residuals at round-off);
 *  - O(n): the PCG iterations per linear system stay bounded (<= 15) as
 *    the grid is refined 4x twice, for the complementarity solve, a
 *    sensitivity and (white-box) a residual reduction of 1e-10 from 0;
 *  - auto takes multigrid above TPJB_REYNOLDS_MG_AUTO_CELLS on a fit
 *    hierarchy, direct below it or on an unfit one; one solver switches
 *    between paths; the KLU fallback when PCG is cut short; bc checks;
 *    allocation-failure injection into the hierarchy's create. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "reynolds/reynolds_impl.h"
#include "reynolds_test_util.h"
#include "test.h"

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

static const double RHO = 870.0, MU = 0.02; /* kg/m^3, Pa s */
static const double RJ = 0.05, CL = 100e-6, OMEGA = 300.0;

typedef struct {
  const char *name;
  int nx, nz, periodic, sym;
  double th0, th1; /* deg */
  double eps, lz, pb;
} film_case;

static double deg(double d) {
  return d * TPJB_PI / 180.0;
}

static tpjb_reynolds_grid grid_of(const film_case *fc) {
  tpjb_reynolds_grid g = {fc->nx, fc->nz, RJ * deg(fc->th1 - fc->th0), fc->lz,
                          fc->periodic};
  return g;
}

/* A solver for the case with the journal film at eps (coefficients set). */
static tpjb_reynolds *make(const film_case *fc, double eps, tpjb_ctx *ctx) {
  tpjb_reynolds_grid g = grid_of(fc);
  tpjb_reynolds *r = NULL;
  CHECK_STATUS(test_create(&g, ctx, &r), TPJB_SUCCESS);
  if (!r) return NULL;
  tpjb_reynolds_set_symmetric_z0(r, fc->sym);
  journal_film film = {RJ, CL, eps, deg(fc->th0), 1.0, 0};
  fill_journal(&g, &film, RHO, MU, OMEGA * RJ, 0, test_kx(r),
               test_kz(r), test_cx(r));
  return r;
}

static tpjb_reynolds_bc bc_of(const film_case *fc, int solver) {
  tpjb_reynolds_bc bc;
  tpjb_reynolds_bc_default(&bc);
  bc.p_lead = bc.p_trail = bc.p_side = fc->pb;
  bc.p_cav = 0.0;
  bc.linear_solver = solver;
  return bc;
}

/* d/d eps coefficients of the case (for a sensitivity) */
typedef struct {
  double *dkx, *dkz, *dcx;
} deriv;

static deriv deriv_of(const film_case *fc, double eps) {
  tpjb_reynolds_grid g = grid_of(fc);
  deriv d;
  d.dkx = malloc(sizeof(double) * (size_t)((g.nx + 1) * g.nz));
  d.dcx = malloc(sizeof(double) * (size_t)((g.nx + 1) * g.nz));
  d.dkz = malloc(sizeof(double) * (size_t)(g.nx * (g.nz + 1)));
  journal_film film = {RJ, CL, eps, deg(fc->th0), 1.0, 0};
  fill_journal(&g, &film, RHO, MU, OMEGA * RJ, 1, d.dkx, d.dkz, d.dcx);
  return d;
}

static void deriv_free(deriv *d) {
  free(d->dkx);
  free(d->dkz);
  free(d->dcx);
}

/* Complementarity of the current solution from the solver's face fluxes
 * (independent summation): returns the largest |r| on full-film cells
 * relative to the largest face flow; checks p >= p_cav and the cavitated
 * cells at p_cav exactly, r >= -1e-9 max flow on them. */
static double check_lcp(const tpjb_reynolds *r, double p_cav) {
  const tpjb_reynolds_grid *g = tpjb_reynolds_grid_of(r);
  const int n = g->nx * g->nz, nfx = (g->nx + 1) * g->nz;
  double *qx = malloc(sizeof(double) * (size_t)nfx);
  double *qz = malloc(sizeof(double) * (size_t)(g->nx * (g->nz + 1)));
  double *res = malloc(sizeof(double) * (size_t)n);
  double *s = calloc((size_t)n, sizeof(double));
  residual_from_fluxes(r, s, qx, qz, res);
  const double *p = tpjb_reynolds_pressure(r);
  const unsigned char *cav = tpjb_reynolds_cavitated(r);
  double flow = 0.0, free_r = 0.0, cav_r = HUGE_VAL;
  int below = 0, off = 0;
  for (int f = 0; f < nfx; f++)
    flow = fmax(flow, fabs(qx[f]) * g->lz / g->nz);
  for (int c = 0; c < n; c++) {
    if (p[c] < p_cav) below++;
    if (cav[c]) {
      if (p[c] != p_cav) off++;
      cav_r = fmin(cav_r, res[c]);
    } else {
      free_r = fmax(free_r, fabs(res[c]));
    }
  }
  CHECK(below == 0);
  CHECK(off == 0);
  CHECK(cav_r >= -1e-9 * flow);
  free(qx);
  free(qz);
  free(res);
  free(s);
  return free_r / flow;
}

static double max_abs_of(const double *v, int n) {
  double m = 0.0;
  for (int c = 0; c < n; c++)
    m = fmax(m, fabs(v[c]));
  return m;
}

/* Multigrid against direct on one case: pressures, sets, a sensitivity,
 * the complementarity conditions. */
static void agreement(const film_case *fc, tpjb_ctx *ctx) {
  const tpjb_reynolds_grid g = grid_of(fc);
  const int n = g.nx * g.nz;
  tpjb_reynolds *rd = make(fc, fc->eps, ctx), *rm = make(fc, fc->eps, ctx);
  if (!rd || !rm) return;
  tpjb_reynolds_bc bd = bc_of(fc, TPJB_REYNOLDS_LINEAR_DIRECT);
  tpjb_reynolds_bc bm = bc_of(fc, TPJB_REYNOLDS_LINEAR_MULTIGRID);
  CHECK_STATUS(test_solve(rd, &bd, ctx), TPJB_SUCCESS);
  CHECK_STATUS(test_solve(rm, &bm, ctx), TPJB_SUCCESS);
  const tpjb_reynolds_stats *sd = tpjb_reynolds_stats_of(rd);
  const tpjb_reynolds_stats *sm = tpjb_reynolds_stats_of(rm);
  CHECK(sd->linear_solver == TPJB_REYNOLDS_LINEAR_DIRECT);
  CHECK(sm->linear_solver == TPJB_REYNOLDS_LINEAR_MULTIGRID);
  CHECK(sm->factorizations == 0 && sm->mg_fallbacks == 0);
  CHECK(sm->mg_setups == sm->iterations); /* one per active-set iteration */
  const double *pd = tpjb_reynolds_pressure(rd),
               *pm = tpjb_reynolds_pressure(rm);
  const unsigned char *cd = tpjb_reynolds_cavitated(rd);
  const unsigned char *cm = tpjb_reynolds_cavitated(rm);
  double dmax = 0.0;
  int set_diff = 0;
  for (int c = 0; c < n; c++) {
    dmax = fmax(dmax, fabs(pd[c] - pm[c]));
    set_diff += cd[c] != cm[c];
  }
  const double pmax = max_abs_of(pd, n);
  CHECK(set_diff == 0);
  CHECK(sd->n_cavitated > 0); /* every case cavitates */
  CHECK(dmax <= 1e-10 * pmax);
  const double fr = check_lcp(rm, bm.p_cav);
  CHECK(fr <= 1e-11);
  /* sensitivity d/d eps */
  deriv dv = deriv_of(fc, fc->eps);
  double *dpd = malloc(sizeof(double) * (size_t)n);
  double *dpm = malloc(sizeof(double) * (size_t)n);
  CHECK_STATUS(
      tpjb_reynolds_sensitivity(rd, dv.dkx, dv.dkz, dv.dcx, NULL, dpd, ctx),
      TPJB_SUCCESS);
  CHECK_STATUS(
      tpjb_reynolds_sensitivity(rm, dv.dkx, dv.dkz, dv.dcx, NULL, dpm, ctx),
      TPJB_SUCCESS);
  double sdiff = 0.0;
  for (int c = 0; c < n; c++)
    sdiff = fmax(sdiff, fabs(dpd[c] - dpm[c]));
  const double smax = max_abs_of(dpd, n);
  CHECK(sdiff <= 1e-9 * smax);
  int lx = 0, lz = 0;
  tpjb__mg_level_size(rm->mg, tpjb__mg_levels(rm->mg) - 1, &lx, &lz);
  printf("%-26s %3d x %-3d %d levels (coarsest %d x %d), %2d active-set it., "
         "%3d cavitated: max|p_mg - p_klu| = %.1e p_max, free |r| = %.1e "
         "max flow, max|dp_mg - dp_klu| = %.1e max|dp|; PCG iterations "
         "per system <= %d\n",
         fc->name, g.nx, g.nz, sm->mg_levels, lx, lz, sm->iterations,
         sm->n_cavitated, dmax / pmax, fr, sdiff / smax, sm->mg_max_iterations);
  CHECK(sm->mg_levels >= 3);
  /* a fit hierarchy converges fast; the unfit one (auto takes direct
   * there) still converges, more slowly */
  if (tpjb__mg_good(rm->mg))
    CHECK(sm->mg_max_iterations <= 15);
  else
    CHECK(sm->mg_max_iterations <= 60);
  free(dpd);
  free(dpm);
  deriv_free(&dv);
  test_destroy(&rd);
  test_destroy(&rm);
}

/* O(n): iteration counts on grids refined 4x twice (cells), the
 * multigrid hierarchy gaining one level each time. */
static void bounded_iterations(tpjb_ctx *ctx) {
  int it_solve[3], it_sens[3], it_red[3];
  for (int k = 0; k < 3; k++) {
    const int m = 1 << k;
    film_case fc = {"partial pad", 40 * m, 20 * m, 0,  0, 60,
                    300,           0.6,    0.05,   1e5};
    const tpjb_reynolds_grid g = grid_of(&fc);
    const int n = g.nx * g.nz;
    tpjb_reynolds *r = make(&fc, fc.eps, ctx);
    if (!r) return;
    tpjb_reynolds_bc bc = bc_of(&fc, TPJB_REYNOLDS_LINEAR_MULTIGRID);
    CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
    const tpjb_reynolds_stats *st = tpjb_reynolds_stats_of(r);
    it_solve[k] = st->mg_max_iterations;
    /* a sensitivity from 0 (the first after a solve has no start) */
    deriv dv = deriv_of(&fc, fc.eps);
    double *dp = malloc(sizeof(double) * (size_t)n);
    CHECK_STATUS(
        tpjb_reynolds_sensitivity(r, dv.dkx, dv.dkz, dv.dcx, NULL, dp, ctx),
        TPJB_SUCCESS);
    it_sens[k] = st->mg_last_iterations;
    /* white-box: residual reduction 1e-10 from 0 for a pseudo-random
     * right side (all frequencies), on the final reduced matrix */
    double *b = malloc(sizeof(double) * (size_t)n);
    double *x = calloc((size_t)n, sizeof(double));
    double *w = malloc(sizeof(double) * 4 * (size_t)n);
    unsigned long long seed = 12345;
    for (int c = 0; c < n; c++) {
      seed = seed * 6364136223846793005ull + 1442695040888963407ull;
      b[c] = (double)(seed >> 11) / 9007199254740992.0 - 0.5;
    }
    int its = -1;
    CHECK(tpjb__mg_pcg(r->mg, b, x, 0.0, 1e-10 * max_abs_of(b, n), r->anorm,
                       100, w, w + n, w + 2 * n, w + 3 * n, &its) == 0);
    it_red[k] = its;
    printf("O(n): %3d x %-3d (%5d cells, %d levels): PCG iterations per "
           "system of the solve <= %2d, sensitivity from 0 %2d, residual "
           "reduction 1e-10 from 0 %2d\n",
           g.nx, g.nz, n, st->mg_levels, it_solve[k], it_sens[k], it_red[k]);
    CHECK(it_solve[k] <= 15 && it_sens[k] <= 15 && it_red[k] <= 15);
    free(b);
    free(x);
    free(w);
    free(dp);
    deriv_free(&dv);
    test_destroy(&r);
  }
  /* refined 16x in cells: at most 2 iterations more than on the coarsest */
  CHECK(it_solve[2] <= it_solve[0] + 2);
  CHECK(it_sens[2] <= it_sens[0] + 2);
  CHECK(it_red[2] <= it_red[0] + 2);
}

/* auto: multigrid from TPJB_REYNOLDS_MG_AUTO_CELLS cells on a fit
 * hierarchy; direct below, and on a periodic grid of odd length whose
 * cells are too anisotropic for the coarsening it allows. */
static void auto_choice(tpjb_ctx *ctx) {
  const film_case big = {"big", 100, 48, 0, 0, 60, 300, 0.6, 0.05, 1e5};
  const film_case small = {"small", 60, 40, 0, 0, 60, 300, 0.6, 0.05, 1e5};
  const film_case unfit = {"unfit", 99, 100, 1, 0, 0, 360, 0.6, 0.5, 1e5};
  CHECK(big.nx * big.nz >= TPJB_REYNOLDS_MG_AUTO_CELLS);
  CHECK(small.nx * small.nz < TPJB_REYNOLDS_MG_AUTO_CELLS);
  CHECK(unfit.nx * unfit.nz >= TPJB_REYNOLDS_MG_AUTO_CELLS);
  const film_case *fcs[3] = {&big, &small, &unfit};
  const int expect[3] = {TPJB_REYNOLDS_LINEAR_MULTIGRID,
                         TPJB_REYNOLDS_LINEAR_DIRECT,
                         TPJB_REYNOLDS_LINEAR_DIRECT};
  for (int a = 0; a < 3; a++) {
    tpjb_reynolds *r = make(fcs[a], fcs[a]->eps, ctx);
    if (!r) return;
    CHECK(r->auto_mg == (expect[a] == TPJB_REYNOLDS_LINEAR_MULTIGRID));
    CHECK((r->mg != NULL) == r->auto_mg);        /* built at create */
    CHECK((r->symbolic != NULL) == !r->auto_mg); /* only that path's */
    tpjb_reynolds_bc bc = bc_of(fcs[a], TPJB_REYNOLDS_LINEAR_AUTO);
    CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
    CHECK(tpjb_reynolds_stats_of(r)->linear_solver == expect[a]);
    test_destroy(&r);
  }
}

/* One solver, the paths in turn (each built at its first use), and the
 * KLU fallback of a PCG cut short (mg_max_iter = 1). */
static void switching_and_fallback(tpjb_ctx *ctx) {
  const film_case fc = {"partial pad", 60, 40, 0, 0, 60, 300, 0.6, 0.05, 1e5};
  const int n = fc.nx * fc.nz;
  tpjb_reynolds *r = make(&fc, fc.eps, ctx);
  if (!r) return;
  CHECK(r->mg == NULL); /* 2400 cells: direct at create */
  tpjb_reynolds_bc bd = bc_of(&fc, TPJB_REYNOLDS_LINEAR_DIRECT);
  tpjb_reynolds_bc bm = bc_of(&fc, TPJB_REYNOLDS_LINEAR_MULTIGRID);
  CHECK_STATUS(test_solve(r, &bd, ctx), TPJB_SUCCESS);
  double *p0 = malloc(sizeof(double) * (size_t)n);
  memcpy(p0, tpjb_reynolds_pressure(r), sizeof(double) * (size_t)n);
  const double pmax = max_abs_of(p0, n);
  tpjb_reynolds_reset(r);
  CHECK_STATUS(test_solve(r, &bm, ctx), TPJB_SUCCESS);
  const tpjb_reynolds_stats *st = tpjb_reynolds_stats_of(r);
  CHECK(r->mg != NULL && st->linear_solver == TPJB_REYNOLDS_LINEAR_MULTIGRID);
  double d1 = 0.0;
  for (int c = 0; c < n; c++)
    d1 = fmax(d1, fabs(tpjb_reynolds_pressure(r)[c] - p0[c]));
  CHECK(d1 <= 1e-10 * pmax);
  /* fallback: every system of a cold solve needs more than 1 iteration */
  tpjb_reynolds_bc bf = bm;
  bf.mg_max_iter = 1;
  tpjb_reynolds_reset(r);
  const long fb0 = st->mg_fallbacks;
  CHECK_STATUS(test_solve(r, &bf, ctx), TPJB_SUCCESS);
  CHECK(st->mg_fallbacks > fb0);
  double d2 = 0.0;
  for (int c = 0; c < n; c++)
    d2 = fmax(d2, fabs(tpjb_reynolds_pressure(r)[c] - p0[c]));
  CHECK(d2 <= 1e-12 * pmax);
  double *dp = malloc(sizeof(double) * (size_t)n);
  deriv dv = deriv_of(&fc, fc.eps);
  CHECK_STATUS(
      tpjb_reynolds_sensitivity(r, dv.dkx, dv.dkz, dv.dcx, NULL, dp, ctx),
      TPJB_SUCCESS);
  /* back to direct on the same object */
  tpjb_reynolds_reset(r);
  CHECK_STATUS(test_solve(r, &bd, ctx), TPJB_SUCCESS);
  CHECK(st->linear_solver == TPJB_REYNOLDS_LINEAR_DIRECT);
  double d3 = 0.0;
  for (int c = 0; c < n; c++)
    d3 = fmax(d3, fabs(tpjb_reynolds_pressure(r)[c] - p0[c]));
  CHECK(d3 <= 1e-12 * pmax);
  printf("paths on one solver: multigrid %.1e, fallback (%ld systems) %.1e, "
         "direct again %.1e of p_max from the first direct solve\n",
         d1 / pmax, st->mg_fallbacks - fb0, d2 / pmax, d3 / pmax);
  deriv_free(&dv);
  free(dp);
  free(p0);
  test_destroy(&r);
}

static void bc_checks(tpjb_ctx *ctx) {
  const film_case fc = {"pad", 20, 10, 0, 0, 60, 300, 0.6, 0.05, 1e5};
  tpjb_reynolds *r = make(&fc, fc.eps, ctx);
  if (!r) return;
  tpjb_reynolds_bc bc = bc_of(&fc, TPJB_REYNOLDS_LINEAR_AUTO);
  CHECK(bc.mg_rtol == 1e-14 && bc.mg_max_iter == 60);
  CHECK(bc.linear_solver == TPJB_REYNOLDS_LINEAR_AUTO);
  CHECK_STR(tpjb_reynolds_linear_solver_name(TPJB_REYNOLDS_LINEAR_MULTIGRID),
            "multigrid");
  CHECK(tpjb_reynolds_linear_solver_name(7) == NULL);
  CHECK(tpjb_reynolds_linear_solver_of_name("direct") ==
        TPJB_REYNOLDS_LINEAR_DIRECT);
  CHECK(tpjb_reynolds_linear_solver_of_name("auto") ==
        TPJB_REYNOLDS_LINEAR_AUTO);
  CHECK(tpjb_reynolds_linear_solver_of_name("mg") == -1);
  CHECK(tpjb_reynolds_linear_solver_of_name(NULL) == -1);
  tpjb_reynolds_bc b = bc;
  b.linear_solver = 3;
  CHECK_STATUS(test_solve(r, &b, ctx), TPJB_ERR_INPUT);
  CHECK_MSG(ctx, "linear_solver = 3");
  b = bc;
  b.mg_rtol = 1.0;
  CHECK_STATUS(test_solve(r, &b, ctx), TPJB_ERR_INPUT);
  CHECK_MSG(ctx, "mg_rtol = 1");
  b.mg_rtol = NAN;
  CHECK_STATUS(test_solve(r, &b, ctx), TPJB_ERR_INPUT);
  b = bc;
  b.mg_max_iter = -1;
  CHECK_STATUS(test_solve(r, &b, ctx), TPJB_ERR_INPUT);
  CHECK_MSG(ctx, "mg_max_iter = -1");
  /* zeros select the defaults (a bc filled by hand) */
  b = bc;
  b.linear_solver = TPJB_REYNOLDS_LINEAR_MULTIGRID;
  b.mg_rtol = 0.0;
  b.mg_max_iter = 0;
  CHECK_STATUS(test_solve(r, &b, ctx), TPJB_SUCCESS);
  CHECK(tpjb_reynolds_stats_of(r)->mg_fallbacks == 0);
  test_destroy(&r);
}

/* allocation-failure injection into a create that builds the hierarchy */
typedef struct {
  int calls, fail_at;
} fail_alloc;
static void *fa_malloc(size_t n, void *u) {
  fail_alloc *a = u;
  return a->calls++ == a->fail_at ? NULL : malloc(n ? n : 1);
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
  tpjb_reynolds_grid grid = {100, 64, 0.2, 0.05, 1};
  int k, ok = 0, bad = 0;
  for (k = 0; k < 2000 && !ok; k++) {
    fail_alloc fa = {0, -1};
    tpjb_allocator al = {fa_malloc, fa_calloc, fa_free, &fa};
    tpjb_ctx *ctx = NULL;
    if (tpjb_ctx_create(&al, &ctx)) continue;
    fa.calls = 0;
    fa.fail_at = k;
    tpjb_reynolds *r = NULL;
    const int st = test_create(&grid, ctx, &r);
    if (st == TPJB_SUCCESS) {
      ok = 1;
      CHECK(r->mg != NULL);
      test_destroy(&r);
    } else if (st != TPJB_ERR_NOMEM || r != NULL) {
      bad++;
    }
    tpjb_ctx_destroy(&ctx);
  }
  printf("allocation failure injection (multigrid create): survives failures "
         "of each of its first %d allocations\n",
         k - 1);
  CHECK(ok);
  CHECK(bad == 0);
  CHECK(k - 1 > 40); /* the solver's arrays and the hierarchy's */
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  const film_case cases[] = {
      {"partial pad", 120, 40, 0, 0, 60, 300, 0.6, 0.05, 1e5},
      {"360 deg journal (periodic)", 144, 32, 1, 0, 0, 360, 0.7, 0.05, 1e5},
      {"half pad (symmetric z0)", 120, 20, 0, 1, 60, 300, 0.6, 0.025, 1e5},
      {"odd sizes", 75, 33, 0, 0, 60, 300, 0.6, 0.05, 1e5},
      {"periodic, odd coarse size", 90, 30, 1, 0, 0, 360, 0.7, 0.05, 1e5},
      {"anisotropic cells", 200, 16, 0, 0, 60, 300, 0.6, 0.05, 1e5},
      {"anisotropic, z strong", 40, 120, 0, 0, 60, 300, 0.6, 0.1, 1e5},
      {"unfit for auto (forced)", 99, 100, 1, 0, 0, 360, 0.6, 0.5, 1e5},
  };
  for (size_t a = 0; a < sizeof cases / sizeof cases[0]; a++)
    agreement(&cases[a], ctx);
  bounded_iterations(ctx);
  auto_choice(ctx);
  switching_and_fallback(ctx);
  bc_checks(ctx);
  alloc_failures();
  tpjb_ctx_destroy(&ctx);
  return test_report("test_reynolds_mg");
}
