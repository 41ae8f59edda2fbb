/* Timing report (prints medians; asserts only consistency of the counts,
 * never a time).  overview.md §10 quotes the floor on this machine: a KLU
 * refactorization of the 5-point operator costs about 12 us on 20 x 10,
 * 0.11 ms on 40 x 20 and 0.38 ms on 40 x 40; one solve 2 to 30 us.
 * Measured here on a cavitating partial journal pad (60-300 deg,
 * eps = 0.6), on nx x nx grids 20, 40, 80, 160 (docs/theory/reynolds.md
 * §6), each on the direct path with factorization reuse off (the
 * original scheme: one refactorization per active-set iteration) and on
 * (PCG on stale factors, §3.5), and on the multigrid path (§3.6):
 *   refactor       klu_refactor alone (white-box, reynolds_impl.h)
 *   klu_solve      one triangular solve alone
 *   cold solve     tpjb_reynolds_reset + tpjb_reynolds_solve: all active-set
 *                  iterations from full film (with reuse, the factors left
 *                  by the previous solve are there to be tried)
 *   warm solve     tpjb_reynolds_solve after h changed by about 1e-3 (eps
 *                  = 0.6 (1 + 1e-3 sin(2.4 k + 1)) at repetition k, a
 *                  Newton step of the pad equilibrium)
 *   sensitivity    the first tpjb_reynolds_sensitivity after such a warm
 *                  solve (d/d eps), one per solve
 *   Newton step    a warm solve followed by 4 sensitivities
 * and the growth exponent d ln t / d ln n between successive grids. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "reynolds/reynolds_impl.h"
#include "reynolds_test_util.h"
#include "test.h"

enum { T_REFACTOR, T_KLU_SOLVE, T_COLD, T_WARM, T_SENS, T_STEP, T_COUNT };
#define STEP_SENS 4 /* sensitivities per Newton step */

typedef struct {
  int nx, n;
  long lu;                 /* nnz(L+U) */
  double refactor_cost;    /* flops refactor / flops solve */
  double t[3][T_COUNT];    /* medians, s: [variant][item]; variants: direct
                              with reuse off, on; multigrid */
  double fact_warm[3];     /* factorizations per warm solve */
  double pcg_warm[3];      /* PCG iterations per warm solve (multigrid:
                              V-cycles) */
  double pcg_sens[3];      /* the same per first sensitivity */
  double fact_sens[3];     /* factorizations per first sensitivity */
  double fact_step[3];     /* factorizations per Newton step */
  double it_cold, it_warm; /* active-set iterations, cold and warm */
  long fact_cold[3];       /* factorizations per cold solve */
} grid_result;

static void fill_state(const tpjb_reynolds_grid *grid, double eps, double *kx,
                       double *kz, double *cx, int deriv) {
  const double th0 = 60.0 * TPJB_PI / 180;
  journal_film film = {0.05, 100e-6, eps, th0, 1.0, 0};
  fill_journal(grid, &film, 870.0, 0.02, 15.0, deriv, kx, kz, cx);
}

static void time_grid(int nx, int reps, int cold_reps, grid_result *out,
                      tpjb_ctx *ctx) {
  const int nz = nx;
  const double th0 = 60.0 * TPJB_PI / 180, th1 = 300.0 * TPJB_PI / 180;
  tpjb_reynolds_grid grid = {nx, nz, 0.05 * (th1 - th0), 0.05, 0};
  const int n = nx * nz, nfx = (nx + 1) * nz, nfz = nx * (nz + 1);
  double *t = malloc(sizeof(double) * (size_t)reps);
  double *b = malloc(sizeof(double) * (size_t)n);
  double *dp = malloc(sizeof(double) * (size_t)n);
  double *dk[3];
  for (int a = 0; a < 3; a++)
    dk[a] = malloc(sizeof(double) * (size_t)(a == 1 ? nfz : nfx));
  fill_state(&grid, 0.6, dk[0], dk[1], dk[2], 1);
  memset(out, 0, sizeof *out);
  out->nx = nx;
  out->n = n;

  for (int reuse = 0; reuse < 3; reuse++) {
    tpjb_reynolds *r = NULL;
    CHECK_STATUS(test_create(&grid, ctx, &r), TPJB_SUCCESS);
    if (!r) break;
    tpjb_reynolds_bc bc;
    tpjb_reynolds_bc_default(&bc);
    bc.p_lead = bc.p_trail = bc.p_side = 1e5;
    const int mg = reuse == 2; /* variant 2: multigrid */
    bc.reuse_factorization = reuse == 1;
    bc.linear_solver =
        mg ? TPJB_REYNOLDS_LINEAR_MULTIGRID : TPJB_REYNOLDS_LINEAR_DIRECT;
    /* multigrid: count V-cycles where the direct path counts PCG */
#define PCG_COUNT(st) (mg ? (st)->mg_iterations : (st)->preconditioned_iterations)
    /* state k: eps = 0.6 (1 + 1e-3 sin(2.4 k + 1)), a quasi-random walk
     * within 1e-3 of 0.6, so successive films (and the film of the last
     * factorization) differ by up to 2e-3 in eps, ~1e-3 in h */
#define SET_STATE(k)                                                           \
  fill_state(&grid, 0.6 * (1.0 + 1e-3 * sin(2.4 * (k) + 1.0)),                 \
             test_kx(r), test_kz(r), test_cx(r), 0)
    fill_state(&grid, 0.6, test_kx(r), test_kz(r),
               test_cx(r), 0);
    CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
    const tpjb_reynolds_stats *st = tpjb_reynolds_stats_of(r);
    if (!mg) out->refactor_cost = r->refactor_cost; /* KLU set up now */

    /* cold: reset + solve */
    long f0 = st->factorizations;
    for (int k = 0; k < cold_reps; k++) {
      tpjb_reynolds_reset(r);
      const double t0 = tpjb_wall_time();
      test_solve(r, &bc, ctx);
      t[k] = tpjb_wall_time() - t0;
    }
    out->fact_cold[reuse] = (st->factorizations - f0) / cold_reps;
    out->it_cold = st->iterations;
    out->t[reuse][T_COLD] = test_median(t, cold_reps);
    if (!reuse)
      CHECK(st->factorizations - f0 == (long)cold_reps * st->iterations);
    if (mg) CHECK(st->factorizations == 0 && st->mg_fallbacks == 0);

    /* warm: h perturbed by ~1e-3 between successive solves */
    f0 = st->factorizations;
    long p0 = PCG_COUNT(st), i0 = 0;
    for (int k = 0; k < reps; k++) {
      SET_STATE(k);
      const double t0 = tpjb_wall_time();
      test_solve(r, &bc, ctx);
      t[k] = tpjb_wall_time() - t0;
      i0 += st->iterations;
    }
    out->t[reuse][T_WARM] = test_median(t, reps);
    out->fact_warm[reuse] = (double)(st->factorizations - f0) / reps;
    out->pcg_warm[reuse] = (double)(PCG_COUNT(st) - p0) / reps;
    out->it_warm = (double)i0 / reps;
    if (mg)
      CHECK(st->factorizations == 0);
    else if (reuse)
      CHECK(st->factorizations - f0 < reps); /* fewer than solves */
    else
      CHECK(st->factorizations - f0 == i0);

    /* the first sensitivity after a warm solve */
    long ps = 0, fs = 0;
    for (int k = 0; k < reps; k++) {
      SET_STATE(k);
      test_solve(r, &bc, ctx);
      p0 = PCG_COUNT(st);
      f0 = st->factorizations;
      const double t0 = tpjb_wall_time();
      tpjb_reynolds_sensitivity(r, dk[0], dk[1], dk[2], NULL, dp, ctx);
      t[k] = tpjb_wall_time() - t0;
      ps += PCG_COUNT(st) - p0;
      fs += st->factorizations - f0;
    }
    out->t[reuse][T_SENS] = test_median(t, reps);
    out->pcg_sens[reuse] = (double)ps / reps;
    out->fact_sens[reuse] = (double)fs / reps;
    if (!reuse) CHECK(st->preconditioned_iterations == 0);

    /* a Newton step: warm solve + STEP_SENS sensitivities */
    f0 = st->factorizations;
    for (int k = 0; k < reps; k++) {
      SET_STATE(k);
      const double t0 = tpjb_wall_time();
      test_solve(r, &bc, ctx);
      for (int q = 0; q < STEP_SENS; q++)
        tpjb_reynolds_sensitivity(r, dk[0], dk[1], dk[2], NULL, dp, ctx);
      t[k] = tpjb_wall_time() - t0;
    }
    out->t[reuse][T_STEP] = test_median(t, reps);
    out->fact_step[reuse] = (double)(st->factorizations - f0) / reps;

    if (!reuse) {
      for (int k = 0; k < reps; k++) { /* klu_refactor alone */
        const double t0 = tpjb_wall_time();
        const int ok = klu_refactor(r->Ap, r->Ai, r->Ax, r->symbolic,
                                    r->numeric, &r->common);
        t[k] = tpjb_wall_time() - t0;
        if (!ok) CHECK(ok);
      }
      out->t[0][T_REFACTOR] = test_median(t, reps);
      for (int k = 0; k < reps; k++) { /* klu_solve alone */
        for (int c = 0; c < n; c++)
          b[c] = 1.0;
        const double t0 = tpjb_wall_time();
        klu_solve(r->symbolic, r->numeric, n, 1, b, &r->common);
        t[k] = tpjb_wall_time() - t0;
      }
      out->t[0][T_KLU_SOLVE] = test_median(t, reps);
      out->lu = r->numeric->lnz + r->numeric->unz;
    }
#undef SET_STATE
#undef PCG_COUNT
    test_destroy(&r);
  }
  printf("%3d x %-3d: nnz(L+U) %7ld (refactor = %4.1f solves in flops), "
         "refactor %9.1f us, klu_solve %7.1f us, %.0f cold / %.2f warm "
         "active-set iterations\n",
         nx, nz, out->lu, out->refactor_cost, 1e6 * out->t[0][T_REFACTOR],
         1e6 * out->t[0][T_KLU_SOLVE], out->it_cold, out->it_warm);
  for (int reuse = 0; reuse < 3; reuse++)
    printf("   %-9s: cold %9.1f us (%ld fact.), warm %9.1f us (%.2f fact., "
           "%.2f PCG it.), first sensitivity %8.1f us (%.2f fact., %.2f PCG "
           "it.), Newton step %9.1f us (%.2f fact.)\n",
           reuse == 2 ? "multigrid" : reuse ? "reuse on" : "reuse off",
           1e6 * out->t[reuse][T_COLD],
           out->fact_cold[reuse], 1e6 * out->t[reuse][T_WARM],
           out->fact_warm[reuse], out->pcg_warm[reuse],
           1e6 * out->t[reuse][T_SENS], out->fact_sens[reuse],
           out->pcg_sens[reuse], 1e6 * out->t[reuse][T_STEP],
           out->fact_step[reuse]);
  fflush(stdout);
  free(t);
  free(b);
  free(dp);
  for (int a = 0; a < 3; a++)
    free(dk[a]);
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  enum { NG = 4 };
  const int nxs[NG] = {20, 40, 80, 160};
  const int reps[NG] = {301, 201, 61, 21};
  const int cold[NG] = {41, 41, 15, 7};
  grid_result g[NG];
  printf("medians (warm and sensitivity: %d/%d/%d/%d repetitions, cold: "
         "%d/%d/%d/%d)\n",
         reps[0], reps[1], reps[2], reps[3], cold[0], cold[1], cold[2],
         cold[3]);
  for (int k = 0; k < NG; k++)
    time_grid(nxs[k], reps[k], cold[k], &g[k], ctx);
  printf("growth exponent d ln t / d ln n (n = cells):\n");
  const char *names[T_COUNT] = {"refactor",   "klu_solve",   "cold solve",
                                "warm solve", "sensitivity", "Newton step"};
  for (int item = 0; item < T_COUNT; item++)
    for (int reuse = 0; reuse < 3; reuse++) {
      if (item <= T_KLU_SOLVE && reuse) continue;
      printf("  %-12s %-9s", names[item],
             item <= T_KLU_SOLVE
                 ? ""
                 : (reuse == 2 ? "multigrid" : reuse ? "reuse on" : "reuse off"));
      for (int k = 1; k < NG; k++)
        printf("  %3d->%-3d %5.2f", nxs[k - 1], nxs[k],
               log(g[k].t[reuse][item] / g[k - 1].t[reuse][item]) /
                   log((double)g[k].n / g[k - 1].n));
      printf("\n");
    }
  tpjb_ctx_destroy(&ctx);
  return test_report("test_reynolds_timing");
}
