/* Complementarity (Reynolds cavitation) on converging-diverging films
 * (docs/theory/reynolds.md §5.3, §5.6):
 *  - a partial pad of a journal bearing, h = C (1 + eps cos theta), from
 *    60 to 300 deg (converging, then diverging), p = 1 bar on the edges,
 *    p_cav = 0: p >= p_cav everywhere, r >= -tol on cavitated cells,
 *    (p - p_cav) r = 0 to round-off, agreement with an independent
 *    projected-SOR solution of the same LCP;
 *  - a Newton-style second solve with slightly perturbed coefficients and
 *    the same set: 1 active-set iteration, solved by PCG on the stale
 *    factors (0 factorizations); without reuse 1 factorization, 1 solve;
 *  - reset() restarts from full film and finds the same solution;
 *  - max_iter too small: TPJB_ERR_NOT_CONVERGED, outputs untouched;
 *  - a 360 deg journal (periodic x) with cavitation, against PSOR;
 *  - factorization reuse on a sequence of slowly changing films: same
 *    pressures with reuse on and off, fewer factorizations than solves;
 *  - the cycling guard (reynolds.md §3.7): degenerate problems whose
 *    exact solution has cells with p = p_cav and r = 0 at once, solved
 *    with the exact dual test (r_tol = 0), where round-off makes the
 *    active set cycle; the guard detects the recurring set, finishes
 *    with monotone updates, and the result satisfies complementarity to
 *    round-off;
 *  - pinned cells (reynolds.md §3.8): held at p_cav, against projected
 *    SOR with the cell held, the pressure they miss reported, released
 *    when not degenerate. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "reynolds_test_util.h"
#include "test.h"

static const double RHO = 870.0, MU = 0.02; /* kg/m^3, Pa s */
static const double RJ = 0.05, CL = 100e-6, LB = 0.05, OMEGA = 300.0;

typedef struct {
  double pmax, flow, worst_cav_r, worst_free_r, worst_compl;
  int ncav;
} lcp_report;

/* Check the complementarity conditions of the current solution from the
 * solver's face fluxes (independent summation). */
static lcp_report check_lcp(const tpjb_reynolds *r, const tpjb_reynolds_bc *bc,
                            const double *s) {
  const tpjb_reynolds_grid *g = tpjb_reynolds_grid_of(r);
  const int n = g->nx * g->nz;
  double *qx = malloc(sizeof(double) * (size_t)((g->nx + 1) * g->nz));
  double *qz = malloc(sizeof(double) * (size_t)(g->nx * (g->nz + 1)));
  double *res = malloc(sizeof(double) * (size_t)n);
  lcp_report rep = {0, 0, HUGE_VAL, 0, 0, 0};
  residual_from_fluxes(r, s, qx, qz, res);
  const double *p = tpjb_reynolds_pressure(r);
  const unsigned char *cav = tpjb_reynolds_cavitated(r);
  for (int f = 0; f < (g->nx + 1) * g->nz; f++)
    rep.flow = fmax(rep.flow, fabs(qx[f]) * g->lz / g->nz);
  int below = 0, cav_not_at_pcav = 0;
  for (int c = 0; c < n; c++) {
    rep.pmax = fmax(rep.pmax, p[c]);
    if (p[c] < bc->p_cav) below++;
    if (cav[c]) {
      rep.ncav++;
      if (p[c] != bc->p_cav) cav_not_at_pcav++;
      rep.worst_cav_r = fmin(rep.worst_cav_r, res[c]);
    } else {
      rep.worst_free_r = fmax(rep.worst_free_r, fabs(res[c]));
    }
    rep.worst_compl = fmax(rep.worst_compl, fabs((p[c] - bc->p_cav) * res[c]));
  }
  CHECK(below == 0);           /* p >= p_cav, exactly */
  CHECK(cav_not_at_pcav == 0); /* cavitated cells sit at p_cav, exactly */
  /* residuals relative to the largest face flow (kg/s) */
  CHECK(rep.worst_cav_r >= -1e-9 * rep.flow);
  CHECK(rep.worst_free_r <= 1e-11 * rep.flow);
  CHECK(rep.worst_compl <= 1e-11 * rep.flow * rep.pmax);
  free(qx);
  free(qz);
  free(res);
  return rep;
}

static double max_diff(const double *a, const double *b, int n) {
  double d = 0.0;
  for (int c = 0; c < n; c++)
    d = fmax(d, fabs(a[c] - b[c]));
  return d;
}

/* The partial pad of the tests below: 60 to 300 deg, 80 x 20 cells, eps
 * 0.6, 1 bar on the edges, p_cav = 0. NULL when the create fails. */
static tpjb_reynolds *partial_pad_create(tpjb_ctx *ctx, tpjb_reynolds_grid *grid,
                                         journal_film *film,
                                         tpjb_reynolds_bc *bc) {
  const double th0 = 60.0 * TPJB_PI / 180, th1 = 300.0 * TPJB_PI / 180;
  const tpjb_reynolds_grid g = {80, 20, RJ * (th1 - th0), LB, 0};
  const journal_film f = {RJ, CL, 0.6, th0, 1.0, 0};
  tpjb_reynolds *r = NULL;
  *grid = g;
  *film = f;
  CHECK_STATUS(test_create(grid, ctx, &r), TPJB_SUCCESS);
  if (!r) return NULL;
  fill_journal(grid, film, RHO, MU, OMEGA * RJ, 0, test_kx(r),
               test_kz(r), test_cx(r));
  tpjb_reynolds_bc_default(bc);
  bc->p_lead = bc->p_trail = bc->p_side = 1e5;
  bc->p_cav = 0.0;
  return r;
}

static void partial_pad(tpjb_ctx *ctx) {
  tpjb_reynolds_grid grid;
  journal_film film;
  tpjb_reynolds_bc bc;
  tpjb_reynolds *r = partial_pad_create(ctx, &grid, &film, &bc);
  if (!r) return;
  const int n = grid.nx * grid.nz;
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  const tpjb_reynolds_stats st0 = *tpjb_reynolds_stats_of(r);
  lcp_report rep = check_lcp(r, &bc, test_s(r));
  printf("partial pad 80x20: p_max = %.4e Pa, %d cavitated cells, %d "
         "active-set iterations, %ld factorizations\n",
         rep.pmax, rep.ncav, st0.iterations, st0.factorizations);
  printf("  min r on cavitated = %.3e, max |r| on full film = %.3e, max "
         "|(p - p_cav) r| = %.3e (flow scale %.3e kg/s)\n",
         rep.worst_cav_r, rep.worst_free_r, rep.worst_compl, rep.flow);
  CHECK(rep.ncav > 50 && rep.ncav < n - 50);
  CHECK(rep.pmax > 1e6);
  CHECK(st0.iterations >= 2);
  /* each active-set iteration is one refactorization + solve, or one PCG
   * solve on the factors of an earlier iteration (reuse, the default) */
  CHECK(st0.factorizations + st0.refactorizations_avoided == st0.iterations);
  CHECK(st0.solves == st0.factorizations + st0.preconditioned_iterations);
  CHECK(st0.factorizations < st0.iterations);
  CHECK(st0.n_cavitated == rep.ncav);
  CHECK(st0.residual <= 1e-11 * rep.flow);

  /* independent reference: projected SOR on the same discrete LCP */
  double *pref = malloc(sizeof(double) * (size_t)n);
  const int sweeps = psor_reference(
      &grid, test_kx(r), test_kz(r), test_cx(r),
      test_s(r), &bc, 1.9, 1e-13, 100000, pref);
  CHECK(sweeps > 0);
  const double dref = max_diff(tpjb_reynolds_pressure(r), pref, n);
  printf("  PSOR reference (%d sweeps): max |p - p_psor| = %.3e Pa\n", sweeps,
         dref);
  CHECK(dref <= 1e-9 * rep.pmax);

  /* Newton-style re-solve: coefficients perturbed, same set */
  unsigned char *cav0 = malloc((size_t)n);
  memcpy(cav0, tpjb_reynolds_cavitated(r), (size_t)n);
  film.eps *= 1.0 + 1e-7;
  fill_journal(&grid, &film, RHO, MU, OMEGA * RJ, 0, test_kx(r),
               test_kz(r), test_cx(r));
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  const tpjb_reynolds_stats st1 = *tpjb_reynolds_stats_of(r);
  CHECK(memcmp(cav0, tpjb_reynolds_cavitated(r), (size_t)n) == 0);
  CHECK(st1.iterations == 1);
  CHECK(st1.factorizations == st0.factorizations); /* PCG on stale factors */
  CHECK(st1.refactorizations_avoided - st0.refactorizations_avoided == 1);
  CHECK(st1.solves - st0.solves ==
        st1.preconditioned_iterations - st0.preconditioned_iterations);
  CHECK(st1.solves - st0.solves >= 1 && st1.solves - st0.solves <= 8);
  check_lcp(r, &bc, test_s(r));
  printf("  warm re-solve: %d iteration, %ld factorization, %ld solves "
         "(PCG on stale factors)\n",
         st1.iterations, st1.factorizations - st0.factorizations,
         st1.solves - st0.solves);
  /* the same without reuse (the original scheme): every active-set
   * iteration refactors; the warm re-solve is 1 factorization, 1 solve */
  {
    tpjb_reynolds *r2 = NULL;
    CHECK_STATUS(test_create(&grid, ctx, &r2), TPJB_SUCCESS);
    if (r2) {
      tpjb_reynolds_bc bc0 = bc;
      bc0.reuse_factorization = 0;
      journal_film f0 = film;
      f0.eps = 0.6;
      fill_journal(&grid, &f0, RHO, MU, OMEGA * RJ, 0, test_kx(r2),
                   test_kz(r2), test_cx(r2));
      CHECK_STATUS(test_solve(r2, &bc0, ctx), TPJB_SUCCESS);
      const tpjb_reynolds_stats a = *tpjb_reynolds_stats_of(r2);
      CHECK(a.factorizations == a.iterations && a.solves == a.iterations);
      CHECK(a.iterations == st0.iterations);
      CHECK(a.preconditioned_iterations == 0 &&
            a.refactorizations_avoided == 0 && a.reuse_rejected == 0);
      fill_journal(&grid, &film, RHO, MU, OMEGA * RJ, 0, test_kx(r2),
                   test_kz(r2), test_cx(r2));
      CHECK_STATUS(test_solve(r2, &bc0, ctx), TPJB_SUCCESS);
      const tpjb_reynolds_stats b = *tpjb_reynolds_stats_of(r2);
      CHECK(b.iterations == 1);
      CHECK(b.factorizations - a.factorizations == 1);
      CHECK(b.solves - a.solves == 1);
      const double d =
          max_diff(tpjb_reynolds_pressure(r), tpjb_reynolds_pressure(r2), n);
      printf("  without reuse: cold %d factorizations, warm 1 + 1; max |p "
             "- p_reuse| = %.3e Pa\n",
             (int)a.factorizations, d);
      CHECK(d <= 1e-12 * rep.pmax);
      test_destroy(&r2);
    }
  }

  /* reset: full-film start again, same answer */
  double *p1 = malloc(sizeof(double) * (size_t)n);
  memcpy(p1, tpjb_reynolds_pressure(r), sizeof(double) * (size_t)n);
  tpjb_reynolds_reset(r);
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  CHECK(tpjb_reynolds_stats_of(r)->iterations == st0.iterations);
  CHECK(max_diff(p1, tpjb_reynolds_pressure(r), n) <= 1e-12 * rep.pmax);

  /* not converged: outputs untouched, sensitivity refused */
  memcpy(p1, tpjb_reynolds_pressure(r), sizeof(double) * (size_t)n);
  tpjb_reynolds_reset(r);
  tpjb_reynolds_bc bc1 = bc;
  bc1.max_iter = 1;
  CHECK_STATUS(test_solve(r, &bc1, ctx), TPJB_ERR_NOT_CONVERGED);
  printf("  max_iter = 1: \"%s\"\n", tpjb_ctx_message(ctx));
  CHECK(strstr(tpjb_ctx_message(ctx), "after 1 active-set iterations") != NULL);
  CHECK(strstr(tpjb_ctx_message(ctx), "cells changed in the last") != NULL);
  CHECK(max_diff(p1, tpjb_reynolds_pressure(r), n) == 0.0);
  CHECK(tpjb_reynolds_stats_of(r)->iterations == st0.iterations);
  double *dp = malloc(sizeof(double) * (size_t)n);
  CHECK_STATUS(tpjb_reynolds_sensitivity(r, NULL, NULL, NULL, NULL, dp, ctx),
               TPJB_ERR_INPUT);
  /* the reset holds until a solve succeeds: full-film start again */
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  CHECK(tpjb_reynolds_stats_of(r)->iterations == st0.iterations);
  CHECK(max_diff(p1, tpjb_reynolds_pressure(r), n) <= 1e-12 * rep.pmax);

  /* mass balance with cavitation (header, edge_flows):
   * lead - trail - side = sum_F s dx dz - sum_C (net outflow of c) */
  {
    double *s = test_s(r);
    for (int c = 0; c < n; c++)
      s[c] = RHO * CL * 0.3 * sin(0.7 * c); /* squeeze */
    CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
    check_lcp(r, &bc, s);
    double *qx = malloc(sizeof(double) * (size_t)((grid.nx + 1) * grid.nz));
    double *qz = malloc(sizeof(double) * (size_t)grid.nx * (grid.nz + 1));
    double *res = malloc(sizeof(double) * (size_t)n);
    residual_from_fluxes(r, s, qx, qz, res);
    const unsigned char *cav = tpjb_reynolds_cavitated(r);
    const double area = grid.lx / grid.nx * grid.lz / grid.nz;
    double sum = 0.0, mag = 0.0, lead, trail, side;
    for (int c = 0; c < n; c++) {
      const double term = cav[c] ? -(res[c] - s[c] * area) : s[c] * area;
      sum += term;
      mag += fabs(term);
    }
    tpjb_reynolds_edge_flows(r, &lead, &trail, &side);
    mag += fabs(lead) + fabs(trail) + fabs(side);
    printf("  cavitating mass balance: lead %.6e trail %.6e side %.6e kg/s, "
           "defect %.3e (relative %.2e)\n",
           lead, trail, side, lead - trail - side - sum,
           fabs(lead - trail - side - sum) / mag);
    CHECK(fabs(lead - trail - side - sum) <= 1e-12 * mag);
    free(qx);
    free(qz);
    free(res);
  }
  free(pref);
  free(cav0);
  free(p1);
  free(dp);
  test_destroy(&r);
}

/* Relative defect of the cavitating mass balance (R7) of the current
 * solution: lead - trail - side = sum_F s dx dz - sum_C (net outflow). */
static double mass_defect(const tpjb_reynolds *r, const double *s) {
  const tpjb_reynolds_grid *g = tpjb_reynolds_grid_of(r);
  const int n = g->nx * g->nz;
  double *qx = malloc(sizeof(double) * (size_t)((g->nx + 1) * g->nz));
  double *qz = malloc(sizeof(double) * (size_t)g->nx * (g->nz + 1));
  double *res = malloc(sizeof(double) * (size_t)n);
  residual_from_fluxes(r, s, qx, qz, res);
  const unsigned char *cav = tpjb_reynolds_cavitated(r);
  const double area = g->lx / g->nx * g->lz / g->nz;
  double sum = 0.0, mag = 0.0, lead, trail, side;
  for (int c = 0; c < n; c++) {
    const double term = cav[c] ? -(res[c] - s[c] * area) : s[c] * area;
    sum += term;
    mag += fabs(term);
  }
  tpjb_reynolds_edge_flows(r, &lead, &trail, &side);
  mag += fabs(lead) + fabs(trail) + fabs(side);
  free(qx);
  free(qz);
  free(res);
  return fabs(lead - trail - side - sum) / mag;
}

/* Factorization reuse (reynolds.md §3.5) on a sequence of slowly changing
 * films, as in a Newton iteration: 11 solves with h scaled by
 * 1 + 1e-3 k (uniform: A scales by (1 + 1e-3 k)^3) or with
 * eps scaled by 1 + 1e-3 k (non-uniform), cavitating, with a squeeze term.
 * With reuse on (limits 8 and 1) and off: same cavitated set, pressures
 * within 1e-12 of p_max, complementarity and mass balance to round-off
 * for all; reuse needs fewer factorizations than solves. */
static void reuse_sequence(int nonuniform, tpjb_ctx *ctx) {
  const double th0 = 60.0 * TPJB_PI / 180, th1 = 300.0 * TPJB_PI / 180;
  tpjb_reynolds_grid grid = {60, 20, RJ * (th1 - th0), LB, 0};
  tpjb_reynolds *ron = NULL, *roff = NULL, *rone = NULL;
  CHECK_STATUS(test_create(&grid, ctx, &ron), TPJB_SUCCESS);
  CHECK_STATUS(test_create(&grid, ctx, &roff), TPJB_SUCCESS);
  CHECK_STATUS(test_create(&grid, ctx, &rone), TPJB_SUCCESS);
  if (!ron || !roff || !rone) return;
  const int n = grid.nx * grid.nz;
  tpjb_reynolds_bc bon, boff, bone;
  tpjb_reynolds_bc_default(&bon);
  bon.p_lead = bon.p_trail = bon.p_side = 1e5;
  CHECK(bon.reuse_factorization == 1 && bon.reuse_max_iter == 8);
  boff = bon;
  boff.reuse_factorization = 0;
  bone = bon; /* one PCG iteration allowed: mostly rejected, refactor */
  bone.reuse_max_iter = 1;
  double worst_p = 0.0, worst_mass = 0.0, pmax = 0.0;
  int same_sets = 1, ok = 1, changed = 0;
  unsigned char *cprev = calloc((size_t)n, 1);
  for (int k = 0; k <= 10; k++) {
    journal_film film = {RJ, CL, 0.6, th0, 1.0, 0};
    if (nonuniform)
      film.eps *= 1.0 + 1e-3 * k;
    else
      film.scale = 1.0 + 1e-3 * k;
    tpjb_reynolds *rr[3] = {ron, roff, rone};
    const tpjb_reynolds_bc *bb[3] = {&bon, &boff, &bone};
    for (int v = 0; v < 3; v++) {
      fill_journal(&grid, &film, RHO, MU, OMEGA * RJ, 0,
                   test_kx(rr[v]), test_kz(rr[v]),
                   test_cx(rr[v]));
      double *s = test_s(rr[v]);
      for (int c = 0; c < n; c++)
        s[c] = RHO * CL * 0.3 * sin(0.7 * c); /* squeeze */
      const int st = test_solve(rr[v], bb[v], ctx);
      ok &= st == TPJB_SUCCESS;
      const lcp_report rep = check_lcp(rr[v], bb[v], s);
      pmax = fmax(pmax, rep.pmax);
      worst_mass = fmax(worst_mass, mass_defect(rr[v], s));
    }
    for (int v = 0; v < 3; v += 2) {
      worst_p = fmax(worst_p, max_diff(tpjb_reynolds_pressure(rr[v]),
                                       tpjb_reynolds_pressure(roff), n) /
                                  pmax);
      same_sets &= memcmp(tpjb_reynolds_cavitated(rr[v]),
                          tpjb_reynolds_cavitated(roff), (size_t)n) == 0;
    }
    if (k > 0)
      for (int c = 0; c < n; c++)
        changed += cprev[c] != tpjb_reynolds_cavitated(ron)[c];
    memcpy(cprev, tpjb_reynolds_cavitated(ron), (size_t)n);
  }
  const tpjb_reynolds_stats *a = tpjb_reynolds_stats_of(ron);
  const tpjb_reynolds_stats *b = tpjb_reynolds_stats_of(roff);
  const tpjb_reynolds_stats *e = tpjb_reynolds_stats_of(rone);
  printf("reuse sequence (%s, 11 solves, %d set changes along it): reuse "
         "%ld factorizations, %ld PCG iterations, %ld rejected, %ld "
         "solves; no reuse %ld factorizations, %ld solves; reuse_max_iter "
         "= 1: %ld factorizations, %ld rejected\n",
         nonuniform ? "eps * (1 + 1e-3 k)" : "h * (1 + 1e-3 k)", changed,
         a->factorizations, a->preconditioned_iterations, a->reuse_rejected,
         a->solves, b->factorizations, b->solves, e->factorizations,
         e->reuse_rejected);
  printf("  max |p_reuse - p| / p_max = %.3e (both limits), worst "
         "mass-balance defect "
         "%.2e (relative)\n",
         worst_p, worst_mass);
  CHECK(ok);
  CHECK(same_sets);
  CHECK(worst_p <= 1e-12);
  CHECK(worst_mass <= 1e-12);
  CHECK(a->factorizations < 11);
  CHECK(a->factorizations < b->factorizations);
  CHECK(b->preconditioned_iterations == 0 && b->refactorizations_avoided == 0);
  CHECK(e->factorizations <= b->factorizations);
  free(cprev);
  test_destroy(&rone);
  test_destroy(&ron);
  test_destroy(&roff);
}

/* Full film with squeeze: lead - trail - side = sum s dx dz (round-off). */
static void mass_conservation(int periodic, tpjb_ctx *ctx) {
  const double th0 = periodic ? 0.0 : 30.0 * TPJB_PI / 180;
  const double arc = periodic ? 2 * TPJB_PI : 150.0 * TPJB_PI / 180;
  tpjb_reynolds_grid grid = {60, 24, RJ * arc, LB, periodic};
  journal_film film = {RJ, CL, 0.5, th0, 1.0, 0};
  tpjb_reynolds *r = NULL;
  CHECK_STATUS(test_create(&grid, ctx, &r), TPJB_SUCCESS);
  if (!r) return;
  const int n = grid.nx * grid.nz;
  fill_journal(&grid, &film, RHO, MU, OMEGA * RJ, 0, test_kx(r),
               test_kz(r), test_cx(r));
  double *s = test_s(r);
  const double dx = grid.lx / grid.nx, dz = grid.lz / grid.nz;
  double S = 0.0;
  for (int j = 0; j < grid.nz; j++)
    for (int i = 0; i < grid.nx; i++) {
      /* journal moving towards theta = 0 at 5 mm/s: s = rho dh/dt */
      const double th = th0 + (i + 0.5) * dx / RJ;
      s[i + grid.nx * j] = RHO * (-5e-3) * cos(th) + 0.5 * RHO * 1e-3;
      S += s[i + grid.nx * j] * dx * dz;
    }
  tpjb_reynolds_bc bc;
  tpjb_reynolds_bc_default(&bc);
  bc.p_lead = 2e5;
  bc.p_trail = 0.5e5;
  bc.p_side = 0.0;
  bc.p_cav = -1e12; /* full film */
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  CHECK(tpjb_reynolds_stats_of(r)->n_cavitated == 0);
  double lead, trail, side;
  tpjb_reynolds_edge_flows(r, &lead, &trail, &side);
  const double defect = lead - trail - side - S;
  const double mag = fabs(lead) + fabs(trail) + fabs(side) + fabs(S);
  printf("mass balance %s: lead %.6e trail %.6e side %.6e, int s = %.6e "
         "kg/s, defect %.3e (relative %.2e)\n",
         periodic ? "periodic" : "partial ", lead, trail, side, S, defect,
         fabs(defect) / mag);
  CHECK(fabs(defect) <= 1e-12 * mag);
  CHECK(fabs(S) > 0.05 * mag); /* the squeeze term matters in the balance */
  if (periodic) CHECK(lead == trail);
  /* edge flows equal the face fluxes times face length */
  double *qx = malloc(sizeof(double) * (size_t)((grid.nx + 1) * grid.nz));
  tpjb_reynolds_face_fluxes(r, qx, NULL);
  double lead2 = 0.0;
  for (int j = 0; j < grid.nz; j++)
    lead2 += qx[(grid.nx + 1) * j] * dz;
  CHECK_CLOSE(lead2, lead, 1e-14, 0.0);
  (void)n;
  free(qx);
  test_destroy(&r);
}

/* 360 deg journal, periodic in x, cavitating; against PSOR. */
static void full_journal(tpjb_ctx *ctx) {
  tpjb_reynolds_grid grid = {72, 16, 2 * TPJB_PI * RJ, LB, 1};
  journal_film film = {RJ, CL, 0.7, 0.0, 1.0, 0};
  tpjb_reynolds *r = NULL;
  CHECK_STATUS(test_create(&grid, ctx, &r), TPJB_SUCCESS);
  if (!r) return;
  const int n = grid.nx * grid.nz;
  fill_journal(&grid, &film, RHO, MU, OMEGA * RJ, 0, test_kx(r),
               test_kz(r), test_cx(r));
  tpjb_reynolds_bc bc;
  tpjb_reynolds_bc_default(&bc);
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  lcp_report rep = check_lcp(r, &bc, test_s(r));
  const tpjb_reynolds_stats *st = tpjb_reynolds_stats_of(r);
  /* cavitation in the divergent half (theta in (pi, 2 pi)), pressure peak
   * in the convergent half */
  const double *p = tpjb_reynolds_pressure(r);
  int imax = 0;
  for (int c = 0; c < n; c++)
    if (p[c] > p[imax]) imax = c;
  const double th_max = ((imax % grid.nx) + 0.5) * 2 * TPJB_PI / grid.nx;
  printf("360 deg journal 72x16: p_max = %.4e Pa at %.1f deg, %d cavitated, "
         "%d iterations\n",
         rep.pmax, th_max * 180 / TPJB_PI, rep.ncav, st->iterations);
  CHECK(th_max > 0.0 && th_max < TPJB_PI);
  CHECK(rep.ncav > n / 4 && rep.ncav < 3 * n / 4);
  double *pref = malloc(sizeof(double) * (size_t)n);
  const int sweeps = psor_reference(
      &grid, test_kx(r), test_kz(r), test_cx(r),
      test_s(r), &bc, 1.9, 1e-13, 100000, pref);
  const double dref = max_diff(p, pref, n);
  printf("  PSOR reference (%d sweeps): max |p - p_psor| = %.3e Pa\n", sweeps,
         dref);
  CHECK(sweeps > 0);
  CHECK(dref <= 1e-9 * rep.pmax);
  free(pref);
  test_destroy(&r);
}

/* Degenerate LCP: p* = A X^2 (1 + sin(pi Z) / 2) with X = (x_i - x_i0)/lx
 * on cell centres, zero on the column i0 (p* = p_cav there), and s chosen
 * so that the full-film balance of p* vanishes (r = 0 on every cell, up
 * to round-off): the column i0 is biactive. Candidates differ in the
 * amplitude A; with r_tol = 0 and refactorization at every iteration the
 * sequence of sets is deterministic, and for some candidates round-off
 * makes it cycle (a cell enters with p < p_cav by 1e-17, then leaves
 * with r < 0 by 1e-17, and so on: without the guard, NOT_CONVERGED after
 * max_iter). */
static void cycling_guard(int solver, tpjb_ctx *ctx) {
  const int nx = 40, nz = 10, n = nx * nz, i0 = nx / 2;
  const tpjb_reynolds_grid g = {nx, nz, 0.1, 0.05, 0};
  const double dx = g.lx / nx, dz = g.lz / nz;
  double *ps = malloc(sizeof(double) * (size_t)n);
  int cycled = 0, failed = 0, infeasible = 0;
  double worst_dual = 0.0;
  const int candidates = 200;
  for (int cand = 0; cand < candidates; cand++) {
    tpjb_reynolds *r = NULL;
    if (test_create(&g, ctx, &r) != TPJB_SUCCESS) break;
    double *kx = test_kx(r), *kz = test_kz(r);
    double *s = test_s(r);
    for (int f = 0; f < (nx + 1) * nz; f++)
      kx[f] = 1e-9 * (1.0 + 0.3 * sin((double)f));
    for (int f = 0; f < nx * (nz + 1); f++)
      kz[f] = 1e-9 * (1.0 + 0.3 * cos((double)f));
    const double amp = 1e5 * (1.0 + 0.01 * cand);
    tpjb_reynolds_bc bc;
    tpjb_reynolds_bc_default(&bc);
    bc.p_cav = 0.0;
    bc.r_tol = 0.0; /* the exact dual test */
    bc.reuse_factorization = 0;
    bc.linear_solver = solver;
    bc.max_iter = 50;
    bc.p_lead = bc.p_trail = 0.375 * amp;
    bc.p_side = 0.3 * amp;
    for (int j = 0; j < nz; j++)
      for (int i = 0; i < nx; i++) {
        const double X = (i - i0) * dx / g.lx;
        ps[i + nx * j] =
            amp * X * X * (1.0 + 0.5 * sin(TPJB_PI * (j + 0.5) / nz));
      }
    /* s = -(net outflow of p*) / (dx dz), faces as in (R2)-(R4) */
    for (int j = 0; j < nz; j++)
      for (int i = 0; i < nx; i++) {
        const int c = i + nx * j;
        const double gw = kx[i + (nx + 1) * j] * dz / (i == 0 ? 0.5 * dx : dx);
        const double ge =
            kx[i + 1 + (nx + 1) * j] * dz / (i == nx - 1 ? 0.5 * dx : dx);
        const double gs = kz[i + nx * j] * dx / (j == 0 ? 0.5 * dz : dz);
        const double gn =
            kz[i + nx * (j + 1)] * dx / (j == nz - 1 ? 0.5 * dz : dz);
        const double out =
            gw * (ps[c] - (i == 0 ? bc.p_lead : ps[c - 1])) +
            ge * (ps[c] - (i == nx - 1 ? bc.p_trail : ps[c + 1])) +
            gs * (ps[c] - (j == 0 ? bc.p_side : ps[c - nx])) +
            gn * (ps[c] - (j == nz - 1 ? bc.p_side : ps[c + nx]));
        s[c] = -out / (dx * dz);
      }
    const int st = test_solve(r, &bc, ctx);
    const tpjb_reynolds_stats *S = tpjb_reynolds_stats_of(r);
    if (st != TPJB_SUCCESS) failed++;
    if (S->cycles_detected) {
      cycled++;
      worst_dual = fmax(worst_dual, S->dual_violation);
    }
    const double *p = tpjb_reynolds_pressure(r);
    for (int c = 0; c < n; c++)
      if (p[c] < bc.p_cav) infeasible++;
    test_destroy(&r);
  }
  printf("cycling guard (%s): %d of %d degenerate problems cycled, all "
         "solved (%d failed); largest dual violation after a cycle %.1e "
         "(units of r_tol)\n",
         solver == TPJB_REYNOLDS_LINEAR_DIRECT ? "direct" : "multigrid",
         cycled, candidates, failed, worst_dual);
  CHECK(failed == 0);
  CHECK(infeasible == 0);
  CHECK(worst_dual <= 1e-14);
  /* direct path: round-off cycles in a few per cent of the candidates
   * (5 of 60 measured); the multigrid path's round-off differs */
  if (solver == TPJB_REYNOLDS_LINEAR_DIRECT) CHECK(cycled >= 1);
  free(ps);
}

/* Pinned cells (reynolds.md §3.8, R22) on the partial pad: a cell pinned
 * where the solution is cavitated anyway changes nothing and misses no
 * pressure; the free cell of smallest pressure pinned gives the solution
 * of the LCP with that cell held at p_cav (against projected SOR with the
 * cell held), complementarity everywhere else, and the pressure it misses
 * equals -r_c / a_cc with r_c from the face fluxes and a_cc from the face
 * coefficients (both independent of the solver); a pin on the peak cell
 * (missing far more than 1e-3 of the peak) is released and the solution
 * is the unpinned one; a pin outside the grid is refused. */
static void pinned_cells(tpjb_ctx *ctx) {
  tpjb_reynolds_grid grid;
  journal_film film;
  tpjb_reynolds_bc bc;
  tpjb_reynolds *r = partial_pad_create(ctx, &grid, &film, &bc);
  if (!r) return;
  const int n = grid.nx * grid.nz, nx = grid.nx;
  const double dx = grid.lx / nx, dz = grid.lz / grid.nz;
  double *p0 = malloc(sizeof(double) * (size_t)n);
  double *pref = malloc(sizeof(double) * (size_t)n);
  double *qx = malloc(sizeof(double) * (size_t)((nx + 1) * grid.nz));
  double *qz = malloc(sizeof(double) * (size_t)(nx * (grid.nz + 1)));
  double *res = malloc(sizeof(double) * (size_t)n);
  unsigned char *fixed = calloc((size_t)n, 1);
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  memcpy(p0, tpjb_reynolds_pressure(r), sizeof(double) * (size_t)n);
  const unsigned char *cav = tpjb_reynolds_cavitated(r);
  int ccav = -1, cfree = -1, cpeak = 0;
  double pmax = 0.0;
  for (int c = 0; c < n; c++) {
    const int i = c % nx, j = c / nx;
    const int interior = i > 0 && i < nx - 1 && j > 0 && j < grid.nz - 1;
    if (p0[c] > pmax) pmax = p0[c], cpeak = c;
    if (!interior) continue;
    if (cav[c] && ccav < 0) ccav = c;
    if (!cav[c] && (cfree < 0 || p0[c] < p0[cfree])) cfree = c;
  }
  CHECK(ccav >= 0 && cfree >= 0);
  if (ccav < 0 || cfree < 0) goto done;

  /* (a) a cavitated cell pinned */
  CHECK_STATUS(tpjb_reynolds_pin_cavitated(r, ccav, ctx), TPJB_SUCCESS);
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  const tpjb_reynolds_stats *st = tpjb_reynolds_stats_of(r);
  CHECK(st->n_pinned == 1);
  CHECK(st->pinned_pressure == 0.0);
  CHECK(max_diff(tpjb_reynolds_pressure(r), p0, n) <= 1e-12 * pmax);

  /* (b) the free cell of least pressure pinned as well */
  CHECK_STATUS(tpjb_reynolds_pin_cavitated(r, cfree, ctx), TPJB_SUCCESS);
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  const double *p = tpjb_reynolds_pressure(r);
  fixed[ccav] = fixed[cfree] = 1;
  const int sweeps = psor_reference_fixed(
      &grid, test_kx(r), test_kz(r), test_cx(r),
      test_s(r), &bc, fixed, 1.9, 1e-13, 100000, pref);
  CHECK(sweeps > 0);
  residual_from_fluxes(r, test_s(r), qx, qz, res);
  {
    const double *kx = test_kx(r), *kz = test_kz(r);
    const int i = cfree % nx, j = cfree / nx;
    const int fw = i + (nx + 1) * j, fs = i + nx * j;
    const double acc = (kx[fw] + kx[fw + 1]) * dz / dx +
                       (kz[fs] + kz[fs + nx]) * dx / dz;
    const double miss = -res[cfree] / acc;
    printf("pinned: free cell (%d, %d) at %.4g Pa (%.2g p_max) held at p_cav: "
           "misses %.4g Pa (solver %.4g Pa); |p - p_psor| %.3g Pa\n", i, j,
           p0[cfree], p0[cfree] / pmax, miss, st->pinned_pressure,
           max_diff(p, pref, n));
    CHECK(st->n_pinned == 2);
    CHECK(p[cfree] == bc.p_cav && p[ccav] == bc.p_cav);
    CHECK(res[cfree] < 0.0);
    CHECK_CLOSE(st->pinned_pressure, miss, 1e-9, 0);
    CHECK(max_diff(p, pref, n) <= 1e-9 * pmax);
    /* complementarity on every other cell */
    int bad = 0;
    for (int c = 0; c < n; c++) {
      if (c == cfree || c == ccav) continue;
      if (p[c] < bc.p_cav) bad++;
      if (tpjb_reynolds_cavitated(r)[c] && res[c] < -1e-12 * acc * pmax) bad++;
    }
    CHECK(bad == 0);
  }

  /* (c) the peak cell pinned: released, the unpinned solution */
  tpjb_reynolds_unpin_all(r);
  CHECK(tpjb_reynolds_pinned(r)[cfree] == 0);
  const long released = st->pins_released;
  CHECK_STATUS(tpjb_reynolds_pin_cavitated(r, cpeak, ctx), TPJB_SUCCESS);
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  CHECK(st->n_pinned == 0 && st->pins_released == released + 1);
  CHECK(tpjb_reynolds_pinned(r)[cpeak] == 0);
  CHECK(max_diff(tpjb_reynolds_pressure(r), p0, n) <= 1e-9 * pmax);

  /* (e) the set frozen (tpjb_reynolds_freeze_set): a film moved so far
   * that its own set differs keeps the frozen one; every cell misses at
   * most what stats.pinned_pressure says: -r_c / a_cc on the cavitated
   * cells, p_cav - p on the full-film ones (both recomputed here) */
  tpjb_reynolds_unpin_all(r);
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  unsigned char *set0 = malloc((size_t)n);
  memcpy(set0, tpjb_reynolds_cavitated(r), (size_t)n);
  CHECK_STATUS(tpjb_reynolds_freeze_set(r, ctx), TPJB_SUCCESS);
  journal_film moved = film;
  moved.eps *= 0.8;
  moved.theta0 += 0.05;
  fill_journal(&grid, &moved, RHO, MU, OMEGA * RJ, 0, test_kx(r),
               test_kz(r), test_cx(r));
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  CHECK(memcmp(set0, tpjb_reynolds_cavitated(r), (size_t)n) == 0);
  CHECK(st->n_pinned == n);
  {
    const double *kx = test_kx(r), *kz = test_kz(r);
    const double *pf = tpjb_reynolds_pressure(r);
    residual_from_fluxes(r, test_s(r), qx, qz, res);
    double worst = 0.0, pm = 0.0;
    for (int c = 0; c < n; c++) {
      const int i = c % nx, j = c / nx, nz = grid.nz;
      const int fw = i + (nx + 1) * j, fs = i + nx * j;
      /* a_cc: the faces' conductances, half cells at the edges */
      const double acc = kx[fw] * dz / (i == 0 ? 0.5 * dx : dx) +
                         kx[fw + 1] * dz / (i == nx - 1 ? 0.5 * dx : dx) +
                         kz[fs] * dx / (j == 0 ? 0.5 * dz : dz) +
                         kz[fs + nx] * dx / (j == nz - 1 ? 0.5 * dz : dz);
      worst = fmax(worst, set0[c] ? -res[c] / acc : bc.p_cav - pf[c]);
      pm = fmax(pm, pf[c]);
    }
    const double missed = st->pinned_pressure;
    printf("frozen set: the moved film misses at most %.4g Pa (%.2g of its "
           "p_max), recomputed %.4g Pa\n", missed, missed / pm, worst);
    CHECK(missed > 0.0);
    CHECK_CLOSE(missed, worst, 1e-9, 0);
    /* the moved film's own set differs */
    tpjb_reynolds_unpin_all(r);
    CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
    CHECK(memcmp(set0, tpjb_reynolds_cavitated(r), (size_t)n) != 0);
  }
  free(set0);

  /* (d) outside the grid */
  CHECK_STATUS(tpjb_reynolds_pin_cavitated(r, n, ctx), TPJB_ERR_INPUT);
  tpjb_ctx_clear(ctx);
done:
  free(p0);
  free(pref);
  free(qx);
  free(qz);
  free(res);
  free(fixed);
  test_destroy(&r);
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  cycling_guard(TPJB_REYNOLDS_LINEAR_DIRECT, ctx);
  cycling_guard(TPJB_REYNOLDS_LINEAR_MULTIGRID, ctx);
  partial_pad(ctx);
  mass_conservation(0, ctx);
  mass_conservation(1, ctx);
  full_journal(ctx);
  reuse_sequence(0, ctx);
  reuse_sequence(1, ctx);
  pinned_cells(ctx);
  tpjb_ctx_destroy(&ctx);
  return test_report("test_reynolds_lcp");
}
