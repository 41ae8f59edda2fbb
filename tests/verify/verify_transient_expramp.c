/* The film expansion through a speed ramp (docs/theory/transient.md T17c):
 * the expansions carry the films' derivative in the journal speed, so that
 * a run-up keeps them; against the exact films (another path through the
 * engine) on the same meshes and tolerances:
 *
 * 1. florence-five-pad's rigid journal (30 x 10 cells) from its
 *    equilibrium at 6000 rpm along a ramp to 8000 rpm over 50 ms, held
 *    10 ms, at film_tol 1e-5 (the default 10 rtol) and 1e-6: at 1e-5 every
 *    sample's journal X, Y within RIGID_BOUND film_tol C_b of the exact
 *    run's, the difference falling at least 3 times with the tolerance
 *    (it is the expansion's), the film solves (residuals and Jacobians
 *    besides the samples') at most a fifth of the exact run's, the
 *    renewals made during the ramp (not paused), the measured error of the
 *    expansions within twice their tolerance.
 * 2. the W1 rotor (Craig-Bampton, 30 x 10 cells) with its unbalance from
 *    the static solution at 4000 rpm along a ramp of 40000 rpm/s to
 *    5200 rpm (30 ms): the four response nodes' x, y within ROTOR_BOUND
 *    film_tol C_b, the film solves at most a fifth.
 *
 * The bounds: the expansion's force error is held below film_tol in the
 * force scales f_i = sum_j |dF_i/dx_j| s_j + |dF_i/dv_j| s_j r (T17),
 * which count the film's stiffness with the pads held and its damping
 * over the rate scale; the journal's quasi-static response to a force
 * error sees the bearing's stiffness with the pads following, a few times
 * smaller, and along a ramp the error is one-sided (each expansion lags
 * the speed), so that the displacement error is a few film_tol C_b:
 * measured 3.6 (rigid), bound 10; at the rotor's nodes the shaft's
 * flexibility adds the disc's response to the bearings' error (measured
 * 22, bound 40). Both measured differences fall with film_tol in
 * proportion (rigid 2.8e-3 and 7.2e-4 of the motion at 1e-5 and 1e-6). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test.h"
#include "tpjb/io.h"
#include "tpjb/tpjb.h"
#include "verify_expansion_common.h"

#define RPM (TPJB_PI / 30.0)
#define RIGID_BOUND 10.0
#define ROTOR_BOUND 40.0
#define W1_CB 70e-6 /* rotor-paper000-w1's bearings: C_b = 0.070 mm */

/* the film solves of a run other than the samples' (one exact solve each) */
static long solves(const tpjb_transient_stats *st) {
  return st->residuals + st->jacobians;
}

static void ramp(tpjb_transient_params *p, double w0, double w1, double t1,
                 double t2) {
  p->n_speed = 3;
  p->speed_t[0] = 0.0, p->speed_w[0] = w0;
  p->speed_t[1] = t1, p->speed_w[1] = w1;
  p->speed_t[2] = t2, p->speed_w[2] = w1;
}

/* returns the largest difference in units of film_tol C_b */
static double rigid(double ft, tpjb_ctx *ctx) {
  const char *sets[] = {"mesh.circumferential=30", "mesh.axial=10",
                        "operating.speed=6000 rpm"};
  tpjb_case *c = malloc(sizeof *c);
  tpjb_bearing_result *res = malloc(sizeof *res);
  tpjb_bearing *b = NULL;
  ve_trace *tc[2] = {calloc(1, sizeof(ve_trace)), calloc(1, sizeof(ve_trace))};
  CHECK_STATUS(tpjb_io_case_read("florence-five-pad", sets, 3, c, ctx), 0);
  CHECK_STATUS(tpjb_bearing_create(c, ctx, &b), 0);
  CHECK_STATUS(tpjb_bearing_solve_static(b, ctx, res), 0);
  tpjb_transient_stats st[2];
  memset(st, 0, sizeof st);
  double xs = 0.0;
  for (int e = 0; e < 2 && b; e++) {
    tpjb_transient_params p;
    tpjb_transient_params_default(&p);
    p.film_model = e ? TPJB_TRANSIENT_FILM_EXPANSION : TPJB_TRANSIENT_FILM_EXACT;
    p.film_tol = ft;
    ramp(&p, 6000.0 * RPM, 8000.0 * RPM, 0.05, 0.06);
    tpjb_transient *T = NULL;
    CHECK_STATUS(tpjb_transient_create(tpjb_bearing_system(b), NULL, &p, ctx, &T), 0);
    if (!T) break;
    double x0[TPJB_SYSTEM_MAX_DOFS];
    tpjb_transient_base_state(T, x0);
    xs = tpjb_transient_map(T)->dof[0].x_scale;
    CHECK_STATUS(tpjb_transient_run(T, 0.0, x0, NULL, 0.06, 2e-4, ve_keep, tc[e], &st[e], ctx), 0);
    ve_print_stats(e ? "  expansion" : "  exact", &st[e]);
    tpjb_transient_destroy(&T);
  }
  double motion = 0.0;
  const double d = ve_rel_diff(tc[1], tc[0], &motion);
  const double a = d * motion / (ft * xs);
  printf("  film_tol %.0e: journal moves %.3g m (%.3g C_b); difference %.3e of "
         "the motion, %.3g film_tol C_b; film solves %ld -> %ld\n", ft, motion,
         motion / xs, d, a, solves(&st[0]), solves(&st[1]));
  if (ft >= 1e-5) CHECK(a < RIGID_BOUND); /* at 1e-6 IDA's own error (rtol 1e-6) joins */
  CHECK(solves(&st[1]) * 5 <= solves(&st[0]));
  CHECK(st[1].film_refreshes >= 2 && st[1].film_paused * 2 < st[1].steps);
  CHECK(st[1].film_error <= 2.0);
  tpjb_bearing_destroy(&b);
  free(c);
  free(res);
  free(tc[0]);
  free(tc[1]);
  return a;
}

static void rotor(tpjb_ctx *ctx) {
  tpjb_io_rotor_case *rc = malloc(sizeof *rc);
  CHECK_STATUS(ve_read_w1_coarse(rc, ctx), 0);
  tpjb_rotor *r = NULL;
  CHECK_STATUS(tpjb_rotor_create(&rc->rotor, ctx, &r), 0);
  CHECK_STATUS(tpjb_rotor_set_speed(r, 4000.0 * RPM, ctx), 0);
  ve_trace *tc[2] = {calloc(1, sizeof(ve_trace)), calloc(1, sizeof(ve_trace))};
  tpjb_transient_stats st[2];
  memset(st, 0, sizeof st);
  const double te = 0.03;
  for (int e = 0; e < 2 && r; e++) {
    tpjb_transient_params p;
    tpjb_transient_params_default(&p);
    p.reduction = TPJB_TRANSIENT_CRAIG_BAMPTON;
    p.film_model = e ? TPJB_TRANSIENT_FILM_EXPANSION : TPJB_TRANSIENT_FILM_EXACT;
    ramp(&p, 4000.0 * RPM, 5200.0 * RPM, te, te + 0.01);
    tpjb_transient *T = NULL;
    CHECK_STATUS(tpjb_transient_rotor_create(r, &p, ctx, &T), 0);
    if (!T) break;
    tc[e]->tr = T;
    tc[e]->n_nodes = 4;
    for (int j = 0; j < 4; j++)
      tc[e]->nodes[j] = tpjb_rotor_node_at(r, rc->analysis.response_at[j]);
    double *x0 = calloc((size_t)tpjb_transient_n_state(T), sizeof *x0);
    tpjb_transient_base_state(T, x0);
    CHECK_STATUS(tpjb_transient_run(T, 0.0, x0, NULL, te, 2.5e-4, ve_keep, tc[e], &st[e], ctx), 0);
    ve_print_stats(e ? "  expansion" : "  exact", &st[e]);
    free(x0);
    tpjb_transient_destroy(&T);
  }
  double motion = 0.0;
  const double d = ve_rel_diff(tc[1], tc[0], &motion);
  const double a = d * motion / (1e-5 * W1_CB);
  printf("  nodes move %.3g m; difference %.3e of the motion, %.3g film_tol "
         "C_b; film solves %ld -> %ld\n", motion, d, a, solves(&st[0]),
         solves(&st[1]));
  CHECK(a < ROTOR_BOUND);
  CHECK(solves(&st[1]) * 5 <= solves(&st[0]));
  CHECK(st[1].film_error <= 2.0);
  free(tc[0]);
  free(tc[1]);
  tpjb_rotor_destroy(&r);
  free(rc);
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  printf("1. florence-five-pad, rigid journal, 6000 -> 8000 rpm over 50 ms\n");
  const double a5 = rigid(1e-5, ctx), a6 = rigid(1e-6, ctx);
  /* the difference is the expansion's own, of the order of film_tol */
  CHECK(a5 * 1e-5 > 3.0 * a6 * 1e-6);
  printf("2. W1 rotor, Craig-Bampton 30 x 10, 4000 -> 5200 rpm over 30 ms\n");
  rotor(ctx);
  tpjb_ctx_destroy(&ctx);
  return test_report("verify_transient_expramp");
}
