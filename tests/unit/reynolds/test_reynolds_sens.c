/* Sensitivity with the cavitation set frozen (docs/theory/reynolds.md §4,
 * §5.5): tpjb_reynolds_sensitivity against central finite differences of full
 * solves, on cavitating films:
 *  - partial pad (60-300 deg), parameter eps (h = C (1 + eps cos theta),
 *    dk = 3 k/h dh, dc = c/h dh; ds = NULL), with a squeeze term;
 *  - the same pad, parameter eps_dot in the squeeze s = rho C cos(theta)
 *    eps_dot (dkx = dkz = dcx = NULL, only ds);
 *  - 360 deg journal (periodic x), parameter eps;
 *  - exact check: h scaled by lambda with all boundary pressures = p_cav
 *    = 0 and no squeeze gives p ~ lambda^-2 exactly (same set), so
 *    dp/dlambda = -2 p at lambda = 1.
 * Agreement required: max |dp - dp_FD| <= 1e-5 max |dp_FD|, with the
 * cavitated set identical at q - dq, q, q + dq.
 * Factorization reuse (reynolds.md §3.5, on by default): the sensitivity
 * after the cold solve and after a warm solve back at q (PCG on stale
 * factors, or a refactorization) equal those of a solver without reuse to
 * 1e-10 of max |dp|;
 * the original scheme (reuse off) is checked once more to cost exactly one
 * solve and no factorization per sensitivity; and on a Newton-like
 * sequence (solve + 4 or 1 sensitivities per step) reuse gives the same
 * dp and never more factorizations than the original scheme; and
 * sensitivities certain to take the PCG path (stale factors of the same
 * set, 1e-6 away) agree with the direct ones. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "reynolds_test_util.h"
#include "test.h"

static const double RHO = 870.0, MU = 0.02;
static long sens_by_pcg = 0; /* sensitivities solved by PCG, all tests */
static const double RJ = 0.05, CL = 100e-6, LB = 0.05, OMEGA = 300.0;

typedef struct {
  tpjb_reynolds_grid grid;
  journal_film film;
  double eps_dot; /* 1/s */
  tpjb_reynolds_bc bc;
} problem;

enum { P_EPS, P_EPS_DOT, P_SCALE };

static void set_param(problem *pb, int which, double q) {
  if (which == P_EPS)
    pb->film.eps = q;
  else if (which == P_EPS_DOT)
    pb->eps_dot = q;
  else
    pb->film.scale = q;
}

/* Fill coefficients (deriv = 0) or their derivatives with respect to the
 * parameter (deriv = 1) into kx.. s. */
static void fill(const problem *pb, int which, int deriv, double *kx,
                 double *kz, double *cx, double *s) {
  const tpjb_reynolds_grid *g = &pb->grid;
  journal_film f = pb->film;
  f.param = which == P_SCALE ? 1 : 0;
  if (!deriv || which != P_EPS_DOT)
    fill_journal(g, &f, RHO, MU, OMEGA * RJ, deriv, kx, kz, cx);
  const double dx = g->lx / g->nx;
  if (s)
    for (int j = 0; j < g->nz; j++)
      for (int i = 0; i < g->nx; i++) {
        const double ct = cos(f.theta0 + (i + 0.5) * dx / RJ);
        /* s = d(rho h)/dt = rho C cos(theta) eps_dot */
        s[i + g->nx * j] = RHO * CL * ct * (deriv ? 1.0 : pb->eps_dot);
      }
}

static int solve_at(tpjb_reynolds *r, problem *pb, int which, double q,
                    tpjb_ctx *ctx) {
  set_param(pb, which, q);
  fill(pb, which, 0, test_kx(r), test_kz(r),
       test_cx(r), test_s(r));
  return test_solve(r, &pb->bc, ctx);
}

/* Compare sensitivity and central differences; returns relative error. */
static double check_param(const char *name, problem pb, int which, double q0,
                          double dq, tpjb_ctx *ctx) {
  tpjb_reynolds *r = NULL;
  CHECK_STATUS(test_create(&pb.grid, ctx, &r), TPJB_SUCCESS);
  if (!r) return NAN;
  const int n = pb.grid.nx * pb.grid.nz;
  const int nfx = (pb.grid.nx + 1) * pb.grid.nz;
  const int nfz = pb.grid.nx * (pb.grid.nz + 1);
  double *dkx = calloc((size_t)nfx, sizeof(double));
  double *dkz = calloc((size_t)nfz, sizeof(double));
  double *dcx = calloc((size_t)nfx, sizeof(double));
  double *ds = calloc((size_t)n, sizeof(double));
  double *dp = calloc((size_t)n, sizeof(double));
  double *p0 = calloc((size_t)n, sizeof(double));
  double *pp = calloc((size_t)n, sizeof(double));
  double *pm = calloc((size_t)n, sizeof(double));
  unsigned char *cav0 = calloc((size_t)n, 1);

  CHECK_STATUS(solve_at(r, &pb, which, q0, ctx), TPJB_SUCCESS);
  memcpy(p0, tpjb_reynolds_pressure(r), sizeof(double) * (size_t)n);
  memcpy(cav0, tpjb_reynolds_cavitated(r), (size_t)n);
  const int ncav = tpjb_reynolds_stats_of(r)->n_cavitated;
  const tpjb_reynolds_stats s0 = *tpjb_reynolds_stats_of(r);
  fill(&pb, which, 1, dkx, dkz, dcx, ds);
  const int has_k = which != P_EPS_DOT, has_s = which == P_EPS_DOT;
  const double *Dkx = has_k ? dkx : NULL, *Dkz = has_k ? dkz : NULL;
  const double *Dcx = has_k ? dcx : NULL, *Ds = has_s ? ds : NULL;
  CHECK_STATUS(tpjb_reynolds_sensitivity(r, Dkx, Dkz, Dcx, Ds, dp, ctx),
               TPJB_SUCCESS);
  {
    /* one direct solve with the current factors (the original scheme, and
     * reuse when the last active-set iteration refactored), or PCG on the
     * stale factors, or (PCG rejected) one refactorization + solve */
    const tpjb_reynolds_stats *s1 = tpjb_reynolds_stats_of(r);
    const long df = s1->factorizations - s0.factorizations;
    const long dsv = s1->solves - s0.solves;
    const long dpcg =
        s1->preconditioned_iterations - s0.preconditioned_iterations;
    const long dav = s1->refactorizations_avoided - s0.refactorizations_avoided;
    CHECK(dsv == dpcg + (dav ? 0 : 1));
    CHECK(df <= 1 && (!dav || df == 0));
    if (!pb.bc.reuse_factorization) CHECK(df == 0 && dsv == 1);
  }
  /* the same state solved from scratch without reuse (exact factors of
   * the final matrix): the sensitivities agree to round-off */
  double *dp_ref = calloc((size_t)n, sizeof(double));
  {
    tpjb_reynolds *r0 = NULL;
    CHECK_STATUS(test_create(&pb.grid, ctx, &r0), TPJB_SUCCESS);
    tpjb_reynolds_bc b0 = pb.bc;
    b0.reuse_factorization = 0;
    problem pr0 = pb;
    pr0.bc = b0;
    if (r0) {
      CHECK_STATUS(solve_at(r0, &pr0, which, q0, ctx), TPJB_SUCCESS);
      CHECK_STATUS(
          tpjb_reynolds_sensitivity(r0, Dkx, Dkz, Dcx, Ds, dp_ref, ctx),
          TPJB_SUCCESS);
      CHECK(tpjb_reynolds_stats_of(r0)->factorizations ==
            tpjb_reynolds_stats_of(r0)->iterations);
      test_destroy(&r0);
    }
  }

  CHECK_STATUS(solve_at(r, &pb, which, q0 + dq, ctx), TPJB_SUCCESS);
  memcpy(pp, tpjb_reynolds_pressure(r), sizeof(double) * (size_t)n);
  CHECK(memcmp(cav0, tpjb_reynolds_cavitated(r), (size_t)n) == 0);
  CHECK_STATUS(solve_at(r, &pb, which, q0 - dq, ctx), TPJB_SUCCESS);
  memcpy(pm, tpjb_reynolds_pressure(r), sizeof(double) * (size_t)n);
  CHECK(memcmp(cav0, tpjb_reynolds_cavitated(r), (size_t)n) == 0);

  /* back at q0 by a warm solve: with reuse its active-set system is solved
   * by PCG on the factors of an earlier matrix, and so is the sensitivity,
   * unless (R15, R16) it refactors first */
  double *dp_warm = calloc((size_t)n, sizeof(double));
  CHECK_STATUS(solve_at(r, &pb, which, q0, ctx), TPJB_SUCCESS);
  CHECK(memcmp(cav0, tpjb_reynolds_cavitated(r), (size_t)n) == 0);
  const tpjb_reynolds_stats s2 = *tpjb_reynolds_stats_of(r);
  CHECK_STATUS(tpjb_reynolds_sensitivity(r, Dkx, Dkz, Dcx, Ds, dp_warm, ctx),
               TPJB_SUCCESS);
  const tpjb_reynolds_stats *s3 = tpjb_reynolds_stats_of(r);
  const long sens_pcg =
      s3->preconditioned_iterations - s2.preconditioned_iterations;
  {
    const long dav = s3->refactorizations_avoided - s2.refactorizations_avoided;
    const long df = s3->factorizations - s2.factorizations;
    const long dsv = s3->solves - s2.solves;
    if (dav) /* PCG on stale factors */
      CHECK(df == 0 && dsv == sens_pcg && sens_pcg <= pb.bc.reuse_max_iter);
    else /* one solve, after a refactorization if the factors were stale */
      CHECK(df <= 1 && dsv == sens_pcg + 1);
    if (!pb.bc.reuse_factorization) CHECK(dav == 0 && df == 0 && dsv == 1);
    sens_by_pcg += dav;
  }
  double dref = 0.0, dwarm = 0.0, sref = 0.0;
  for (int c = 0; c < n; c++) {
    dref = fmax(dref, fabs(dp[c] - dp_ref[c]));
    dwarm = fmax(dwarm, fabs(dp_warm[c] - dp_ref[c]));
    sref = fmax(sref, fabs(dp_ref[c]));
  }
  CHECK(dref <= 1e-10 * sref);
  CHECK(dwarm <= 1e-10 * sref);

  double err = 0.0, scale = 0.0, err_scale = 0.0, pmax = 0.0;
  int cav_nonzero = 0;
  for (int c = 0; c < n; c++) {
    const double fd = (pp[c] - pm[c]) / (2 * dq);
    err = fmax(err, fabs(dp[c] - fd));
    scale = fmax(scale, fabs(fd));
    pmax = fmax(pmax, fabs(p0[c]));
    if (cav0[c] && dp[c] != 0.0) cav_nonzero++;
    if (which == P_SCALE) err_scale = fmax(err_scale, fabs(dp[c] + 2 * p0[c]));
  }
  const double rel = err / scale;
  printf("%-34s %2d x %2d, %4d cavitated: max|dp/dq| = %.4e, max |dp - "
         "dp_FD| = %.3e (relative %.2e, dq = %g)\n",
         name, pb.grid.nx, pb.grid.nz, ncav, scale, err, rel, dq);
  CHECK(ncav > 0);
  CHECK(cav_nonzero == 0);
  CHECK(rel <= 1e-5);
  printf("%-34s reuse vs no reuse: max |dp - dp_ref| = %.2e after the cold "
         "solve, %.2e after a warm solve (%ld PCG iterations), relative to "
         "max |dp_ref|\n",
         "", dref / sref, dwarm / sref, sens_pcg);
  if (which == P_SCALE) {
    printf("%-34s exact dp/dlambda = -2 p: max |dp + 2 p| = %.3e (relative "
           "%.2e)\n",
           "", err_scale, err_scale / (2 * pmax));
    CHECK(err_scale <= 1e-10 * 2 * pmax);
  }
  free(dkx);
  free(dkz);
  free(dcx);
  free(ds);
  free(dp);
  free(p0);
  free(pp);
  free(pm);
  free(cav0);
  free(dp_ref);
  free(dp_warm);
  test_destroy(&r);
  return rel;
}

/* A Newton-like sequence, as the bearing equilibrium runs it: 8 steps of
 * eps (1e-3 apart, the set changing on the way), each a warm solve
 * followed by nsens sensitivities (of d/d eps, d/d eps_dot, d/d lambda,
 * d/d eps).
 * With reuse (limits 8 and 2) every dp equals the one without reuse to
 * 1e-10 of max |dp|, and reuse never needs more factorizations than the
 * original scheme (a sensitivity refactors only a matrix whose active-set
 * iteration did not). */
static void newton_steps(int nsens, tpjb_ctx *ctx) {
  const double th0 = 60.0 * TPJB_PI / 180, th1 = 300.0 * TPJB_PI / 180;
  problem pb = {{60, 20, RJ * (th1 - th0), LB, 0},
                {RJ, CL, 0.6, th0, 1.0, 0},
                0.5,
                {.max_iter = 100}};
  tpjb_reynolds_bc_default(&pb.bc);
  pb.bc.p_lead = pb.bc.p_trail = pb.bc.p_side = 1e5;
  const int n = pb.grid.nx * pb.grid.nz;
  const int nfx = (pb.grid.nx + 1) * pb.grid.nz;
  const int nfz = pb.grid.nx * (pb.grid.nz + 1);
  enum { NV = 3 };
  tpjb_reynolds *r[NV] = {NULL, NULL, NULL};
  problem p[NV] = {pb, pb, pb};
  p[0].bc.reuse_factorization = 0; /* reference */
  p[2].bc.reuse_max_iter = 2;
  for (int v = 0; v < NV; v++)
    CHECK_STATUS(test_create(&pb.grid, ctx, &r[v]), TPJB_SUCCESS);
  if (!r[0] || !r[1] || !r[2]) return;
  double *dkx = calloc((size_t)nfx, sizeof(double));
  double *dkz = calloc((size_t)nfz, sizeof(double));
  double *dcx = calloc((size_t)nfx, sizeof(double));
  double *ds = calloc((size_t)n, sizeof(double));
  double *dp[NV];
  for (int v = 0; v < NV; v++)
    dp[v] = calloc((size_t)n, sizeof(double));
  double worst = 0.0;
  int ok = 1, same = 1;
  long pcg_here = 0;
  for (int step = 0; step < 8; step++) {
    const double eps = 0.6 * (1.0 + 1e-3 * step);
    for (int v = 0; v < NV; v++) {
      ok &= solve_at(r[v], &p[v], P_EPS, eps, ctx) == TPJB_SUCCESS;
      same &= memcmp(tpjb_reynolds_cavitated(r[v]),
                     tpjb_reynolds_cavitated(r[0]), (size_t)n) == 0;
    }
    const int which[4] = {P_EPS, P_EPS_DOT, P_SCALE, P_EPS};
    for (int q = 0; q < nsens; q++) {
      const long av0 = tpjb_reynolds_stats_of(r[1])->refactorizations_avoided;
      const long f0 = tpjb_reynolds_stats_of(r[1])->factorizations;
      problem pq = p[0];
      fill(&pq, which[q], 1, dkx, dkz, dcx, ds);
      const int has_s = which[q] == P_EPS_DOT;
      for (int v = 0; v < NV; v++)
        ok &= tpjb_reynolds_sensitivity(r[v], has_s ? NULL : dkx,
                                        has_s ? NULL : dkz, has_s ? NULL : dcx,
                                        has_s ? ds : NULL, dp[v],
                                        ctx) == TPJB_SUCCESS;
      const long dav =
          tpjb_reynolds_stats_of(r[1])->refactorizations_avoided - av0;
      if (dav) CHECK(tpjb_reynolds_stats_of(r[1])->factorizations == f0);
      pcg_here += dav;
      double sref = 0.0, d1 = 0.0;
      for (int c = 0; c < n; c++) {
        sref = fmax(sref, fabs(dp[0][c]));
        for (int v = 1; v < NV; v++)
          d1 = fmax(d1, fabs(dp[v][c] - dp[0][c]));
      }
      worst = fmax(worst, d1 / sref);
    }
  }
  const tpjb_reynolds_stats *s0 = tpjb_reynolds_stats_of(r[0]);
  const tpjb_reynolds_stats *s1 = tpjb_reynolds_stats_of(r[1]);
  const tpjb_reynolds_stats *s2 = tpjb_reynolds_stats_of(r[2]);
  printf("Newton-like sequence 60 x 20, 8 x (solve + %d sensitivities): "
         "factorizations %ld without reuse, %ld with (%ld PCG iterations, "
         "%ld solves, %ld sensitivities by PCG), %ld with reuse_max_iter = "
         "2; max |dp - dp_ref| = %.2e of max |dp_ref|\n",
         nsens, s0->factorizations, s1->factorizations,
         s1->preconditioned_iterations, s1->solves, pcg_here,
         s2->factorizations, worst);
  sens_by_pcg += pcg_here;
  CHECK(ok);
  CHECK(same);
  CHECK(worst <= 1e-10);
  CHECK(s1->factorizations <= s0->factorizations);
  CHECK(s2->factorizations <= s0->factorizations);
  CHECK(s0->solves == s0->factorizations + 8 * nsens);
  free(dkx);
  free(dkz);
  free(dcx);
  free(ds);
  for (int v = 0; v < NV; v++) {
    free(dp[v]);
    test_destroy(&r[v]);
  }
}

/* The PCG path of a sensitivity, made certain: factors of exactly the
 * final set (a cold solve without reuse), then a warm solve with eps
 * changed by 1e-6 (PCG, same set), then the sensitivity (PCG on those
 * stale factors: m = 0 and a tiny drift make it predicted cheap), against
 * a fresh solver without reuse at the same eps. */
static void sensitivity_by_pcg(tpjb_ctx *ctx) {
  const double th0 = 60.0 * TPJB_PI / 180, th1 = 300.0 * TPJB_PI / 180;
  problem pb = {{60, 20, RJ * (th1 - th0), LB, 0},
                {RJ, CL, 0.6, th0, 1.0, 0},
                0.5,
                {.max_iter = 100}};
  tpjb_reynolds_bc_default(&pb.bc);
  pb.bc.p_lead = pb.bc.p_trail = pb.bc.p_side = 1e5;
  const int n = pb.grid.nx * pb.grid.nz;
  const int nfx = (pb.grid.nx + 1) * pb.grid.nz;
  const int nfz = pb.grid.nx * (pb.grid.nz + 1);
  tpjb_reynolds *r = NULL, *r0 = NULL;
  CHECK_STATUS(test_create(&pb.grid, ctx, &r), TPJB_SUCCESS);
  CHECK_STATUS(test_create(&pb.grid, ctx, &r0), TPJB_SUCCESS);
  if (!r || !r0) return;
  problem off = pb;
  off.bc.reuse_factorization = 0;
  CHECK_STATUS(solve_at(r, &off, P_EPS, 0.6, ctx), TPJB_SUCCESS);
  CHECK_STATUS(solve_at(r, &pb, P_EPS, 0.6 * (1 + 1e-6), ctx), TPJB_SUCCESS);
  CHECK_STATUS(solve_at(r0, &off, P_EPS, 0.6 * (1 + 1e-6), ctx), TPJB_SUCCESS);
  const tpjb_reynolds_stats s1 = *tpjb_reynolds_stats_of(r);
  double *dkx = calloc((size_t)nfx, sizeof(double));
  double *dkz = calloc((size_t)nfz, sizeof(double));
  double *dcx = calloc((size_t)nfx, sizeof(double));
  double *ds = calloc((size_t)n, sizeof(double));
  double *dp = calloc((size_t)n, sizeof(double));
  double *dp0 = calloc((size_t)n, sizeof(double));
  const int which[2] = {P_EPS, P_EPS_DOT};
  double worst = 0.0;
  for (int q = 0; q < 2; q++) {
    problem pq = pb;
    fill(&pq, which[q], 1, dkx, dkz, dcx, ds);
    const int hs = which[q] == P_EPS_DOT;
    CHECK_STATUS(tpjb_reynolds_sensitivity(r, hs ? NULL : dkx, hs ? NULL : dkz,
                                           hs ? NULL : dcx, hs ? ds : NULL, dp,
                                           ctx),
                 TPJB_SUCCESS);
    CHECK_STATUS(tpjb_reynolds_sensitivity(r0, hs ? NULL : dkx, hs ? NULL : dkz,
                                           hs ? NULL : dcx, hs ? ds : NULL, dp0,
                                           ctx),
                 TPJB_SUCCESS);
    double d = 0.0, sc = 0.0;
    for (int c = 0; c < n; c++) {
      d = fmax(d, fabs(dp[c] - dp0[c]));
      sc = fmax(sc, fabs(dp0[c]));
    }
    worst = fmax(worst, d / sc);
  }
  const tpjb_reynolds_stats *s2 = tpjb_reynolds_stats_of(r);
  printf("sensitivities by PCG on stale factors (warm solve 1e-6 away): 2 "
         "sensitivities, %ld PCG iterations, %ld factorizations; max |dp - "
         "dp_ref| = %.2e of max |dp_ref|\n",
         s2->preconditioned_iterations - s1.preconditioned_iterations,
         s2->factorizations - s1.factorizations, worst);
  CHECK(s1.refactorizations_avoided == 1); /* the warm solve */
  CHECK(s2->refactorizations_avoided - s1.refactorizations_avoided == 2);
  CHECK(s2->factorizations == s1.factorizations);
  CHECK(worst <= 1e-10);
  sens_by_pcg += 2;
  free(dkx);
  free(dkz);
  free(dcx);
  free(ds);
  free(dp);
  free(dp0);
  test_destroy(&r);
  test_destroy(&r0);
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  const double th0 = 60.0 * TPJB_PI / 180, th1 = 300.0 * TPJB_PI / 180;
  problem pad = {{60, 20, RJ * (th1 - th0), LB, 0},
                 {RJ, CL, 0.6, th0, 1.0, 0},
                 0.5,
                 {.max_iter = 100}};
  tpjb_reynolds_bc_default(&pad.bc);
  pad.bc.p_lead = pad.bc.p_trail = pad.bc.p_side = 1e5;
  check_param("partial pad, d/d eps", pad, P_EPS, 0.6, 1e-5, ctx);
  check_param("partial pad, d/d eps_dot (ds only)", pad, P_EPS_DOT, 0.5, 1e-3,
              ctx);
  problem ring = {{72, 16, 2 * TPJB_PI * RJ, LB, 1},
                  {RJ, CL, 0.7, 0.0, 1.0, 0},
                  0.0,
                  {.max_iter = 100}};
  tpjb_reynolds_bc_default(&ring.bc);
  check_param("360 deg journal, d/d eps", ring, P_EPS, 0.7, 1e-5, ctx);
  problem scaled = pad;
  scaled.eps_dot = 0.0;
  tpjb_reynolds_bc_default(&scaled.bc);
  check_param("partial pad, d/d lambda (h scale)", scaled, P_SCALE, 1.0, 1e-5,
              ctx);
  problem pad0 = pad; /* the original scheme: refactor every iteration */
  pad0.bc.reuse_factorization = 0;
  check_param("partial pad, d/d eps, no reuse", pad0, P_EPS, 0.6, 1e-5, ctx);
  newton_steps(4, ctx);
  newton_steps(1, ctx);
  sensitivity_by_pcg(ctx);
  printf("sensitivities solved by PCG on stale factors: %ld\n", sens_by_pcg);
  CHECK(sens_by_pcg > 0);
  tpjb_ctx_destroy(&ctx);
  return test_report("test_reynolds_sens");
}
