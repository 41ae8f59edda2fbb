/* The pad's edge-pressure sensitivity (tpjb_pad_edge_sensitivity) and the
 * flows' first-order response (tpjb_pad_flow_response; docs/theory/
 * supply.md §6, S9) against central differences of whole evaluations, on
 * a loaded tilting pad with a cavitated region (the same cavitated set at
 * both sides, so the differences are of the same discrete map):
 *  - the edge pressures: the pressure field, the generalized forces and
 *    the flows (the solution is affine in them: to round-off);
 *  - each degree of freedom's coordinate (the thickness and the
 *    pressure's response): the flows to the differences' error (1e-5);
 *  - each rate and an added thickness rate (affine): to round-off;
 *  - an added film thickness dw (tpjb_pad_film_sensitivity's dp): 1e-5. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "test.h"
#include "tpjb/pad.h"

#define NX 30
#define NZ 12

static double maxabs(const double *a, int n) {
  double m = 0.0;
  for (int k = 0; k < n; k++) m = fmax(m, fabs(a[k]));
  return m;
}

/* the flows (lead, trail, side) of an evaluation */
static void flows(const tpjb_pad_eval *e, double f[3]) {
  f[0] = e->flow_lead;
  f[1] = e->flow_trail;
  f[2] = e->flow_side;
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  tpjb_pad_params pp;
  tpjb_pad_params_default(&pp);
  pp.arc = 70 * TPJB_PI / 180;
  pp.theta_lead = (270 - 35) * TPJB_PI / 180;
  pp.offset = 0.5;
  pp.Cp = 1.5e-4;
  pp.preload = 0.4;
  pp.thickness = 0.015;
  pp.tilt_free = 1;
  pp.pitch_free = 1;
  tpjb_pad *p = NULL;
  CHECK_STATUS(tpjb_pad_create(&pp, 0.05, 0.05, 1, 0, NX, NZ, ctx, &p), 0);
  if (!p) return test_report("test_pad_flow_response");
  const double pl0 = 2.0e4, pt0 = 1.0e4; /* the grooves' pressures */
  tpjb_pad_set_edge_pressures(p, pl0, pt0);
  tpjb_pad_conditions cond = {500.0, 0.02, 860.0, 0.0, 0.0,
                              TPJB_PAD_CAVITATION_REYNOLDS,
                              {TPJB_TURBULENCE_LAMINAR, 0.0, 0.0}};
  double q[TPJB_Q_COUNT] = {0};
  q[TPJB_Q_EX] = 1e-5;
  q[TPJB_Q_EY] = -5e-5;
  q[TPJB_Q_TILT] = 2e-4;
  q[TPJB_Q_PIVOT] = 3e-6;
  q[TPJB_Q_PITCH] = 1e-4;
  q[TPJB_Q_AX] = 2e-4;
  const unsigned mask = (1u << TPJB_Q_COUNT) - 1;
  const int nc = NX * NZ;
  double *dpe = calloc(2 * (size_t)nc, sizeof(double));
  double *dpw = calloc((size_t)nc, sizeof(double));
  double *dw = calloc((size_t)nc, sizeof(double));
  double *p0 = calloc((size_t)nc, sizeof(double));
  double dQe[2][TPJB_Q_COUNT], fle[2][3], flx[TPJB_Q_COUNT][3],
      flv[TPJB_Q_COUNT][3], flw[3], flwd[3];
  tpjb_pad_eval ev, ep, em;
  /* an added thickness: a smooth bump of 2 um */
  for (int j = 0; j < NZ; j++)
    for (int i = 0; i < NX; i++)
      dw[i + NX * j] = 2e-6 * sin(TPJB_PI * (i + 0.5) / NX) *
                       (1.0 + 0.3 * cos(TPJB_PI * (j + 0.5) / NZ));
  /* ---- the responses at the base evaluation */
  CHECK_STATUS(tpjb_pad_evaluate(p, q, NULL, &cond,
                                 TPJB_PAD_JACOBIAN | TPJB_PAD_DAMPING, mask,
                                 &ev, ctx), 0);
  CHECK(ev.n_cavitated > 0);
  printf("pad: flows lead %.6g, trail %.6g, side %.6g m^3/s, %d cells "
         "cavitated\n", ev.flow_lead, ev.flow_trail, ev.flow_side,
         ev.n_cavitated);
  memcpy(p0, tpjb_pad_pressure(p), sizeof(double) * (size_t)nc);
  for (int e = 0; e < 2; e++) {
    CHECK_STATUS(tpjb_pad_edge_sensitivity(p, e == 0, e == 1, dpe + nc * e,
                                           dQe[e], ctx), 0);
    CHECK_STATUS(tpjb_pad_flow_response(p, &cond, -1, NULL, dpe + nc * e,
                                        e == 0, e == 1, fle[e], ctx), 0);
  }
  for (int l = 0; l < TPJB_Q_COUNT; l++) {
    CHECK_STATUS(tpjb_pad_flow_response(p, &cond, l, NULL,
                                        tpjb_pad_pressure_sensitivity(p, l),
                                        0.0, 0.0, flx[l], ctx), 0);
    CHECK_STATUS(tpjb_pad_flow_response(p, &cond, -1, NULL,
                                        tpjb_pad_pressure_rate_sensitivity(p, l),
                                        0.0, 0.0, flv[l], ctx), 0);
  }
  CHECK_STATUS(tpjb_pad_film_sensitivity(p, &cond, dw, NULL, dpw, NULL, ctx), 0);
  CHECK_STATUS(tpjb_pad_flow_response(p, &cond, -1, dw, dpw, 0.0, 0.0, flw,
                                      ctx), 0);
  CHECK_STATUS(tpjb_pad_film_sensitivity(p, &cond, NULL, dw, dpw, NULL, ctx), 0);
  CHECK_STATUS(tpjb_pad_flow_response(p, &cond, -1, NULL, dpw, 0.0, 0.0, flwd,
                                      ctx), 0);
  const double fs = fmax(fabs(ev.flow_lead), fabs(ev.flow_trail));
  double fp[3], fm[3];

  /* ---- the edge pressures: affine */
  double err_p = 0.0, err_q = 0.0, err_f = 0.0, big_p = 0.0;
  for (int e = 0; e < 2; e++) {
    const double h = 500.0;
    tpjb_pad_set_edge_pressures(p, pl0 + (e == 0) * h, pt0 + (e == 1) * h);
    CHECK_STATUS(tpjb_pad_evaluate(p, q, NULL, &cond, 0, 0, &ep, ctx), 0);
    double *pp1 = malloc(sizeof(double) * (size_t)nc);
    memcpy(pp1, tpjb_pad_pressure(p), sizeof(double) * (size_t)nc);
    tpjb_pad_set_edge_pressures(p, pl0 - (e == 0) * h, pt0 - (e == 1) * h);
    CHECK_STATUS(tpjb_pad_evaluate(p, q, NULL, &cond, 0, 0, &em, ctx), 0);
    CHECK(ep.n_cavitated == ev.n_cavitated && em.n_cavitated == ev.n_cavitated);
    const double *pm1 = tpjb_pad_pressure(p);
    big_p = fmax(big_p, maxabs(dpe + nc * e, nc));
    for (int c = 0; c < nc; c++)
      err_p = fmax(err_p, fabs((pp1[c] - pm1[c]) / (2 * h) - dpe[nc * e + c]));
    const double qs = maxabs(dQe[e], TPJB_Q_COUNT);
    for (int k = 0; k < TPJB_Q_COUNT; k++)
      err_q = fmax(err_q, fabs((ep.Q[k] - em.Q[k]) / (2 * h) - dQe[e][k]) / qs);
    flows(&ep, fp);
    flows(&em, fm);
    for (int k = 0; k < 3; k++)
      err_f = fmax(err_f, fabs((fp[k] - fm[k]) / (2 * h) - fle[e][k]) * h / fs);
    free(pp1);
  }
  tpjb_pad_set_edge_pressures(p, pl0, pt0);
  printf("edges: dp %.3e of %.3e, dQ %.3e (relative), flows %.3e of the flow "
         "(500 Pa)\n", err_p, big_p, err_q, err_f);
  CHECK(big_p > 0.1 && big_p <= 1.0 + 1e-12); /* a unit edge change */
  CHECK(err_p <= 1e-8 * big_p);
  CHECK(err_q <= 1e-8);
  CHECK(err_f <= 1e-10);

  /* ---- the coordinates and the rates */
  const double scale[TPJB_Q_COUNT] = {1e-5, 1e-5, 1e-4, 1e-4, 1e-4, 1e-5, 1e-4};
  double err_x = 0.0, err_v = 0.0;
  for (int l = 0; l < TPJB_Q_COUNT; l++) {
    const double dq = 1e-4 * scale[l];
    double qp[TPJB_Q_COUNT], qm[TPJB_Q_COUNT];
    for (int k = 0; k < TPJB_Q_COUNT; k++) qp[k] = qm[k] = q[k];
    qp[l] += dq;
    qm[l] -= dq;
    tpjb_pad_evaluate(p, qp, NULL, &cond, 0, 0, &ep, ctx);
    tpjb_pad_evaluate(p, qm, NULL, &cond, 0, 0, &em, ctx);
    CHECK(ep.n_cavitated == ev.n_cavitated && em.n_cavitated == ev.n_cavitated);
    flows(&ep, fp);
    flows(&em, fm);
    for (int k = 0; k < 3; k++)
      err_x = fmax(err_x, fabs((fp[k] - fm[k]) / (2 * dq) - flx[l][k]) *
                              scale[l] / fs);
    double qd[TPJB_Q_COUNT] = {0};
    qd[l] = 1e-3 * scale[l] * 500.0;
    tpjb_pad_evaluate(p, q, qd, &cond, 0, 0, &ep, ctx);
    qd[l] = -qd[l];
    tpjb_pad_evaluate(p, q, qd, &cond, 0, 0, &em, ctx);
    CHECK(ep.n_cavitated == ev.n_cavitated && em.n_cavitated == ev.n_cavitated);
    flows(&ep, fp);
    flows(&em, fm);
    for (int k = 0; k < 3; k++)
      err_v = fmax(err_v, fabs((fp[k] - fm[k]) / (-2 * qd[l]) - flv[l][k]) *
                              scale[l] * 500.0 / fs);
  }
  printf("coordinates: flows %.3e, rates %.3e of the flow (per scale)\n",
         err_x, err_v);
  CHECK(err_x <= 1e-5);
  CHECK(err_v <= 1e-10);

  /* ---- an added thickness and its rate */
  {
    const double a = 1e-3; /* 2 nm */
    double *wp = malloc(sizeof(double) * (size_t)nc);
    for (int c = 0; c < nc; c++) wp[c] = a * dw[c];
    tpjb_pad_set_deformation(p, wp);
    tpjb_pad_evaluate(p, q, NULL, &cond, 0, 0, &ep, ctx);
    for (int c = 0; c < nc; c++) wp[c] = -a * dw[c];
    tpjb_pad_set_deformation(p, wp);
    tpjb_pad_evaluate(p, q, NULL, &cond, 0, 0, &em, ctx);
    tpjb_pad_set_deformation(p, NULL);
    CHECK(ep.n_cavitated == ev.n_cavitated && em.n_cavitated == ev.n_cavitated);
    flows(&ep, fp);
    flows(&em, fm);
    double ew = 0.0, ed = 0.0;
    for (int k = 0; k < 3; k++)
      ew = fmax(ew, fabs((fp[k] - fm[k]) / (2 * a) - flw[k]) / fs);
    for (int c = 0; c < nc; c++) wp[c] = 0.01 * dw[c]; /* 2e-8 m/s */
    tpjb_pad_set_deformation_rate(p, wp);
    tpjb_pad_evaluate(p, q, NULL, &cond, 0, 0, &ep, ctx);
    for (int c = 0; c < nc; c++) wp[c] = -0.01 * dw[c];
    tpjb_pad_evaluate(p, q, NULL, &cond, 0, 0, &em, ctx);
    tpjb_pad_set_deformation_rate(p, NULL);
    CHECK(ep.n_cavitated == ev.n_cavitated && em.n_cavitated == ev.n_cavitated);
    flows(&ep, fp);
    flows(&em, fm);
    for (int k = 0; k < 3; k++)
      ed = fmax(ed, fabs((fp[k] - fm[k]) / (2 * 0.01) - flwd[k]) * 0.01 / fs);
    printf("added thickness: flows %.3e of the flow (per unit of dw), its rate "
           "%.3e (at 2e-8 m/s)\n", ew, ed);
    CHECK(maxabs(flw, 3) > 1e-3 * fs); /* a 2 um bump moves the flows */
    CHECK(ew <= 1e-5 * maxabs(flw, 3) / fs + 1e-12);
    CHECK(ed <= 1e-10);
    free(wp);
  }
  /* HD: no film properties, no flow density of their own */
  CHECK(tpjb_pad_flow_density(p) == 0.0);
  /* JFO: refused (no sensitivity of the JFO film here) */
  {
    tpjb_pad_conditions cj = cond;
    cj.cavitation = TPJB_PAD_CAVITATION_JFO;
    CHECK_STATUS(tpjb_pad_evaluate(p, q, NULL, &cj, 0, 0, &ep, ctx), 0);
    double f3[3];
    CHECK_STATUS(tpjb_pad_edge_sensitivity(p, 1.0, 0.0, dpw, NULL, ctx),
                 TPJB_ERR_INPUT);
    CHECK_STATUS(tpjb_pad_flow_response(p, &cj, -1, NULL, NULL, 1.0, 0.0, f3,
                                        ctx), TPJB_ERR_INPUT);
  }
  free(dpe);
  free(dpw);
  free(dw);
  free(p0);
  tpjb_pad_destroy(&p);
  tpjb_ctx_destroy(&ctx);
  return test_report("test_pad_flow_response");
}
