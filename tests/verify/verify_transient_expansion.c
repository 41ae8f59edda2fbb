/* The film expansion between exact solves (docs/theory/transient.md T17)
 * against the exact films (another path through the engine), on the same
 * meshes and tolerances:
 *
 * 1. florence-five-pad's rigid journal (30 x 10 cells) released 0.5 um off
 *    its equilibrium, 30 ms: every sample's journal X, Y within 1e-3 of
 *    the largest motion of the exact run; the film solves (residuals and
 *    Jacobians) at most a tenth of the exact run's; the measured error of
 *    the expansions within twice their tolerance.
 * 2. the W1 rotor (Craig-Bampton, 30 x 10 cells) at 8000 rpm with its
 *    unbalance from the static solution, 30 ms: the four response nodes'
 *    x, y within 1e-3 of the largest motion; the film solves at most a
 *    tenth.
 * 3. a large motion: plain-journal (36 x 12 cells) at 1.2 times the onset
 *    speed released 5 um off its equilibrium (the orbit grows towards the
 *    limit cycle of verify_transient_whirl), 0.1 s: the expansions are
 *    renewed far more often per step than in 1 (or paused), and the
 *    journal stays within 1 % of the exact run's largest motion.
 * 4. under a speed profile the expansions carry the speed term (T17c):
 *    the same release with a ramp 8000 -> 8400 rpm over 10 ms, then held,
 *    within 2e-3 of the exact run's motion (measured 1.14e-3; with the
 *    ramp's residuals exact it was below 1e-3: the ramp's offset, 0.5 um
 *    of journal motion, is the expansion's own one-sided error of a few
 *    film_tol C_b, verify_transient_expramp) with a tenth of its film
 *    solves.
 * 5. a rotating load at rtol 1e-8 (below): the expansions pause and
 *    resume; steps, error-test failures and motion against the exact run.
 * Case 1 also counts the error-test failures: a renewal blends its model
 * in (T17) and costs IDA none of its own. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test.h"
#include "tpjb/io.h"
#include "tpjb/tpjb.h"
#include "verify_expansion_common.h"

#define RPM (TPJB_PI / 30.0)

/* a rigid journal on `name` with sets, released by dx (X and Y) off its
 * equilibrium, exact and expanded; returns the relative difference and
 * the expanded run's renewals per step */
static double rigid(const char *name, const char *const *sets, int ns,
                    double dx, double te, double dt, int ramp, double *per_step,
                    long *solves, tpjb_ctx *ctx) {
  tpjb_case *c = malloc(sizeof *c);
  tpjb_bearing_result *res = malloc(sizeof *res);
  tpjb_bearing *b = NULL;
  ve_trace *tc[2] = {calloc(1, sizeof(ve_trace)), calloc(1, sizeof(ve_trace))};
  double out = INFINITY;
  CHECK_STATUS(tpjb_io_case_read(name, sets, ns, c, ctx), 0);
  CHECK_STATUS(tpjb_bearing_create(c, ctx, &b), 0);
  CHECK_STATUS(tpjb_bearing_solve_static(b, ctx, res), 0);
  tpjb_transient_stats st[2];
  for (int e = 0; e < 2; e++) {
    tpjb_transient_params p;
    tpjb_transient_params_default(&p);
    p.film_model = e ? TPJB_TRANSIENT_FILM_EXPANSION : TPJB_TRANSIENT_FILM_EXACT;
    if (ramp) {
      const double w0 = c->operating.speed;
      p.n_speed = 3;
      p.speed_t[0] = 0.0, p.speed_w[0] = w0;
      p.speed_t[1] = 0.005, p.speed_w[1] = w0;
      p.speed_t[2] = 0.015, p.speed_w[2] = w0 * 1.05;
    }
    tpjb_transient *T = NULL;
    CHECK_STATUS(tpjb_transient_create(tpjb_bearing_system(b), NULL, &p, ctx, &T), 0);
    if (!T) break;
    double x0[TPJB_SYSTEM_MAX_DOFS];
    tpjb_transient_base_state(T, x0);
    x0[0] += dx;
    x0[1] += dx;
    CHECK_STATUS(tpjb_transient_run(T, 0.0, x0, NULL, te, dt, ve_keep, tc[e], &st[e], ctx), 0);
    ve_print_stats(e ? "  expansion" : "  exact", &st[e]);
    tpjb_transient_destroy(&T);
  }
  out = ve_rel_diff(tc[1], tc[0], NULL);
  *per_step = (double)st[1].film_refreshes / (double)st[1].steps;
  solves[0] = st[0].residuals + st[0].jacobians;
  solves[1] = st[1].residuals + st[1].jacobians;
  solves[2] = (long)ceil(st[1].film_error * 1000.0);
  solves[3] = st[1].film_paused;
  solves[4] = st[0].rejected;
  solves[5] = st[1].rejected;
  tpjb_bearing_destroy(&b);
  free(c);
  free(res);
  free(tc[0]);
  free(tc[1]);
  return out;
}

typedef struct {
  double W0[2], A, Omega, dir;
} rotating_load;

static void load_rotating(double t, void *user, double W[4]) {
  const rotating_load *L = user;
  W[0] = L->W0[0] + L->A * cos(L->Omega * t);
  W[1] = L->W0[1] + L->dir * L->A * sin(L->Omega * t);
  W[2] = W[3] = 0.0;
}

/* 5. verify_transient_unbalance's small orbit: florence-five-pad (30 x 10)
 * under a rotating load whose orbit is 0.01 C_b, at rtol 1e-8 (film_tol
 * 1e-7): the expansions would be renewed every few steps, faster than a
 * blend takes over, so they pause (exact films) and resume where an
 * expansion holds. The steps within 1.5 times the exact run's (measured
 * 2383 against 1730; 42171 when each renewal changed the model at once),
 * the journal within 1e-3 of the orbit's size of the exact run. */
static void small_orbit(tpjb_ctx *ctx) {
  const char *sets[] = {"mesh.circumferential=30", "mesh.axial=10"};
  tpjb_case *c = malloc(sizeof *c);
  tpjb_bearing_result *res = malloc(sizeof *res);
  tpjb_bearing *b = NULL;
  ve_trace *tc[2] = {calloc(1, sizeof(ve_trace)), calloc(1, sizeof(ve_trace))};
  CHECK_STATUS(tpjb_io_case_read("florence-five-pad", sets, 2, c, ctx), 0);
  CHECK_STATUS(tpjb_bearing_create(c, ctx, &b), 0);
  CHECK_STATUS(tpjb_bearing_solve_static(b, ctx, res), 0);
  tpjb_system *S = tpjb_bearing_system(b);
  const double Om = c->operating.speed, rev = 2 * TPJB_PI / Om;
  const double mj = hypot(c->operating.load[0], c->operating.load[1]) / 9.80665;
  /* a quarter of the static load rotating at the speed */
  rotating_load L = {{c->operating.load[0], c->operating.load[1]},
                     0.25 * hypot(c->operating.load[0], c->operating.load[1]), Om,
                     tpjb_system_direction(S)};
  tpjb_system_set_load(S, NULL, load_rotating, &L);
  tpjb_transient_stats st[2];
  for (int e = 0; e < 2; e++) {
    tpjb_transient_params p;
    tpjb_transient_params_default(&p);
    p.journal_mass = mj;
    p.rtol = 1e-8;
    p.film_model = e ? TPJB_TRANSIENT_FILM_EXPANSION : TPJB_TRANSIENT_FILM_EXACT;
    tpjb_transient *T = NULL;
    CHECK_STATUS(tpjb_transient_create(S, NULL, &p, ctx, &T), 0);
    if (!T) break;
    tc[e]->cb = tpjb_transient_map(T)->dof[0].x_scale;
    double x0[TPJB_SYSTEM_MAX_DOFS];
    tpjb_transient_base_state(T, x0);
    CHECK_STATUS(tpjb_transient_run(T, 0.0, x0, NULL, 12 * rev, rev / 64, ve_keep, tc[e],
                                    &st[e], ctx), 0);
    ve_print_stats(e ? "  expansion" : "  exact", &st[e]);
    tpjb_transient_destroy(&T);
  }
  const double d = ve_rel_diff(tc[1], tc[0], NULL);
  double amp = 0.0;
  for (long k = 0; k < tc[0]->k; k++)
    amp = fmax(amp, fabs(tc[0]->v[k][0] - tc[0]->v[0][0]) / tc[0]->cb);
  printf("  X moves %.3g C_b; difference %.3e of the motion; steps %ld -> %ld, "
         "error-test failures %ld -> %ld\n", amp, d, st[0].steps, st[1].steps,
         st[0].rejected, st[1].rejected);
  CHECK(d < 1e-3);
  CHECK(st[1].steps * 2 <= st[0].steps * 3);
  tpjb_bearing_destroy(&b);
  free(c);
  free(res);
  free(tc[0]);
  free(tc[1]);
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  const char *ff[] = {"mesh.circumferential=30", "mesh.axial=10"};
  long s[6];
  double r1 = 0.0;
  printf("1. florence-five-pad, rigid journal released 0.5 um, 30 ms\n");
  double d1 = rigid("florence-five-pad", ff, 2, 0.5e-6, 0.03, 1e-4, 0, &r1, s, ctx);
  printf("  difference %.3e of the motion; film solves %ld -> %ld; renewals "
         "per step %.4f\n", d1, s[0], s[1], r1);
  CHECK(d1 < 1e-3);
  CHECK(s[1] * 10 <= s[0]);
  CHECK(s[2] <= 2000); /* the error measured within 2 tolerances */
  /* the renewals blended in (C5 in time): no error-test failures of their
   * own (measured 2 against the exact run's 2; 17 when the change was a
   * jump in the derivatives) */
  printf("  error-test failures %ld (exact %ld)\n", s[5], s[4]);
  CHECK(s[5] <= s[4] + 2);

  printf("2. W1 rotor, Craig-Bampton, 8000 rpm, unbalance, 30 ms\n");
  tpjb_io_rotor_case *rc = malloc(sizeof *rc);
  CHECK_STATUS(ve_read_w1_coarse(rc, ctx), 0);
  tpjb_rotor *r = NULL;
  CHECK_STATUS(tpjb_rotor_create(&rc->rotor, ctx, &r), 0);
  CHECK_STATUS(tpjb_rotor_set_speed(r, 8000.0 * RPM, ctx), 0);
  ve_trace *tc[2] = {calloc(1, sizeof(ve_trace)), calloc(1, sizeof(ve_trace))};
  tpjb_transient_stats st[2];
  for (int e = 0; e < 2 && r; e++) {
    tpjb_transient_params p;
    tpjb_transient_params_default(&p);
    p.reduction = TPJB_TRANSIENT_CRAIG_BAMPTON;
    p.film_model = e ? TPJB_TRANSIENT_FILM_EXPANSION : TPJB_TRANSIENT_FILM_EXACT;
    tpjb_transient *T = NULL;
    CHECK_STATUS(tpjb_transient_rotor_create(r, &p, ctx, &T), 0);
    if (!T) break;
    tc[e]->tr = T;
    tc[e]->n_nodes = 4;
    for (int j = 0; j < 4; j++)
      tc[e]->nodes[j] = tpjb_rotor_node_at(r, rc->analysis.response_at[j]);
    double *x0 = calloc((size_t)tpjb_transient_n_state(T), sizeof *x0);
    tpjb_transient_base_state(T, x0);
    const double dt = 2 * TPJB_PI / (8000.0 * RPM) / 32;
    CHECK_STATUS(tpjb_transient_run(T, 0.0, x0, NULL, 0.03, dt, ve_keep, tc[e], &st[e], ctx), 0);
    ve_print_stats(e ? "  expansion" : "  exact", &st[e]);
    free(x0);
    tpjb_transient_destroy(&T);
  }
  const double d2 = ve_rel_diff(tc[1], tc[0], NULL);
  const long e2 = st[0].residuals + st[0].jacobians, x2 = st[1].residuals + st[1].jacobians;
  printf("  difference %.3e of the motion; film solves %ld -> %ld\n", d2, e2, x2);
  CHECK(d2 < 1e-3);
  CHECK(x2 * 10 <= e2);
  CHECK(st[1].film_error <= 2.0);
  free(tc[0]);
  free(tc[1]);
  tpjb_rotor_destroy(&r);
  free(rc);

  printf("3. plain-journal at 1.2 x the onset (9105 rpm), released 5 um, 0.1 s\n");
  const char *pj[] = {"mesh.circumferential=36", "mesh.axial=12", "operating.speed=9105 rpm"};
  double r3 = 0.0;
  const double d3 = rigid("plain-journal", pj, 3, 5e-6, 0.1, 2e-4, 0, &r3, s, ctx);
  printf("  difference %.3e of the motion; film solves %ld -> %ld; renewals "
         "per step %.4f, paused steps %ld\n", d3, s[0], s[1], r3, s[3]);
  CHECK(d3 < 1e-2);
  CHECK(r3 > 10.0 * r1 || s[3] > 0);

  printf("4. florence-five-pad, a ramp of 5 %% after 5 ms\n");
  double r4 = 0.0;
  const double d4 = rigid("florence-five-pad", ff, 2, 0.5e-6, 0.03, 1e-4, 1, &r4, s, ctx);
  printf("  difference %.3e of the motion; film solves %ld -> %ld\n", d4, s[0], s[1]);
  CHECK(d4 < 2e-3);
  CHECK(s[1] * 10 <= s[0]);
  printf("5. florence-five-pad under a rotating load, rtol 1e-8, 12 revolutions\n");
  small_orbit(ctx);
  tpjb_ctx_destroy(&ctx);
  return test_report("verify_transient_expansion");
}
