/* The Morton loop's state between thermal steps (morton_loop.h,
 * tpjb__morton_loop_save/_restore; journal_thermal.h,
 * tpjb_journal_morton_save/_restore; docs/theory/thermal_transient.md §12
 * "Segments and resume"), on rotor-paper000-w1-thd at 8000 rpm, the
 * bearings at their steady THD solution:
 *   - loop A steps twice (the windows from rest, then warm), its state is
 *     saved, it steps a third time;
 *   - loop B, created on a second rotor built from the same case, restored
 *     from A's saved state: saved again, the same values bit for bit; its
 *     step from the same n = 1 state equals A's third step (the windows'
 *     counters, mechanical steps and flux solves exactly; the new states,
 *     the outputs and the windows' values to 1e-9 of each quantity's
 *     size, ROUND below; the film balance's round-off closure, 4e-10 W of
 *     13.6 kW, to 1e-12 of the dissipation):
 *     the saved state is all a step carries, and a window does not depend
 *     on the bearing's history of windows (a segment's new rotor);
 *   - loop C, new on a third rotor (not restored), takes that step from
 *     rest: it differs (its window_error is the first window's, the
 *     counters start again), so the comparison above can fail;
 *   - a truncated state, one with a value too many and another loop's
 *     (other response nodes) refused (TPJB_ERR_INPUT).
 * A bearing case's rotating journal (thermal_transient.md §9 "Segments
 * and resume": each segment a new bearing and journal restored from the
 * last window's state), florence-five-pad at THD on a coarse mesh
 * (20 x 6 x 6, 4 phases, 3 revolutions), 8000 rpm, 2e-4 kg m, each
 * bearing at its static THD solution:
 *   - journal A steps twice (0.5 s each) and is saved, then steps again;
 *   - journal B on a second bearing, restored: saved again bit for bit,
 *     the same state; its step equals A's third (counters exactly, the
 *     n = 1 state and the window's values within ROUND of their size);
 *   - journal C, new on a third bearing: its step from rest differs;
 *   - a truncated state, and the states of another case (other cells:
 *     refused by the restore; another mesh: by the next step) refused. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/morton_loop.h"
#include "test.h"
#include "tpjb/analysis.h"

static tpjb_ctx *ctx;

/* A and B step the same state on different bearings (other addresses):
 * OpenBLAS's kernels on some processors (AVX-512) take the arrays' heads
 * by their alignment, so the sums of the film and energy solves differ in
 * their last bits between the two (measured: 3e-13 of the n = 1 state,
 * the same step and solve counts; bit for bit with the Haswell kernel).
 * The same step from rest (loop C below) is 1.3e-5 of the n = 1 state
 * off (its window_error 6.3e-4 against 7.8e-7), so 1e-9 of each
 * quantity's size still tells a restored window from a new one. */
#define ROUND 1e-9

/* max |a - b| over n values within ROUND of scale (scale <= 0: of the
 * largest |a|) */
static int near(const double *a, const double *b, int n, double scale, const char *what) {
  double d = 0.0, m = 0.0;
  for (int i = 0; i < n; i++) d = fmax(d, fabs(a[i] - b[i])), m = fmax(m, fabs(a[i]));
  const double sc = scale > 0.0 ? scale : m;
  if (d > ROUND * sc) printf("%s: %.3e apart over %.3e\n", what, d, sc);
  return d <= ROUND * sc;
}

typedef struct {
  tpjb_rotor *r;
  tpjb__morton_loop *l;
} side;

static int make(side *s, const tpjb_io_rotor_case *rc, const tpjb_io_transient *t, int nb,
                const int *sup, int n_resp, const double *resp_at, double w) {
  int st = tpjb_rotor_create(&rc->rotor, ctx, &s->r);
  if (st >= 0) st = tpjb_rotor_set_speed(s->r, w, ctx);
  if (st >= 0)
    st = tpjb__morton_loop_create(s->r, nb, sup, &rc->analysis.morton, &t->thermal.rotating,
                                  1, n_resp, resp_at, ctx, &s->l);
  if (st < 0) fprintf(stderr, "setup: %s\n", tpjb_ctx_message(ctx));
  return st;
}

/* A bearing case's window state (the segments of tpjb transient on a
 * bearing case): the sets of the case, the journal on a new bearing at
 * its static solution. */
static const char *const bearing_sets[] = {
    "model.level=thd", "mesh.circumferential=20", "mesh.axial=6", "mesh.film=6",
    "transient={duration: 10 s, thermal: {rotating_journal: {unbalance: 2e-4, phases: 4, "
    "window_revolutions: 3}}}"};

static int journal_on(const char *const *sets, int n_sets, int cells, tpjb_bearing **b,
                      tpjb_journal_morton **m) {
  tpjb_case *c = calloc(1, sizeof *c);
  tpjb_io_transient *t = calloc(1, sizeof *t);
  tpjb_bearing_result *res = calloc(1, sizeof *res);
  int st = c && t && res ? tpjb_io_case_read_transient("florence-five-pad", sets, n_sets, c,
                                                       t, ctx)
                         : TPJB_ERR_NOMEM;
  if (st >= 0) st = tpjb_bearing_create(c, ctx, b);
  if (st >= 0) st = tpjb_bearing_solve_static(*b, ctx, res);
  tpjb_journal_morton_params mp;
  tpjb_journal_morton_params_default(&mp);
  if (st >= 0) {
    const tpjb_io_transient_rotating *r = &t->thermal.rotating;
    mp.tp.journal_unbalance = r->unbalance;
    mp.revolutions = r->revolutions;
    mp.phases = r->phases;
    if (cells > 0) mp.cells = cells;
    st = tpjb_journal_morton_create(*b, &mp, ctx, m);
  }
  if (st < 0) fprintf(stderr, "bearing setup: %s\n", tpjb_ctx_message(ctx));
  free(c);
  free(t);
  free(res);
  return st;
}

static void bearing_case(void) {
  const int ns_sets = (int)(sizeof bearing_sets / sizeof bearing_sets[0]);
  tpjb_bearing *bA = NULL, *bB = NULL, *bC = NULL, *bD = NULL;
  tpjb_journal_morton *A = NULL, *B = NULL, *C = NULL, *D = NULL;
  CHECK(journal_on(bearing_sets, ns_sets, 0, &bA, &A) >= 0);
  if (!A) return;
  const int ns = tpjb_journal_morton_n_state(A);
  CHECK(ns == 2 * 40);
  double *y = calloc(5 * (size_t)ns, sizeof(double));
  double *y1 = y, *y2 = y + ns, *yA = y + 2 * ns, *yB = y + 3 * ns, *yC = y + 4 * ns;
  CHECK(tpjb_journal_morton_step(A, bA, 0.5, 0.5, NULL, y1, ctx) >= 0);
  CHECK(tpjb_journal_morton_step(A, bA, 1.0, 0.5, y1, y2, ctx) >= 0);
  const long n = tpjb_journal_morton_save(A, NULL, 0);
  double *v = malloc(sizeof(double) * (size_t)(2 * n + 1)), *v2 = v + n;
  CHECK(n > 1000 && tpjb_journal_morton_save(A, v, n) == n);
  const tpjb_journal_morton_state msA0 = *tpjb_journal_morton_last(A);
  CHECK(msA0.windows == 2);
  CHECK(tpjb_journal_morton_step(A, bA, 1.5, 0.5, y2, yA, ctx) >= 0);
  /* B: a new bearing and journal from A's state after two steps */
  CHECK(journal_on(bearing_sets, ns_sets, 0, &bB, &B) >= 0);
  CHECK(B && tpjb_journal_morton_restore(B, v, n, ctx) == n);
  CHECK(B && tpjb_journal_morton_save(B, v2, n) == n &&
        memcmp(v, v2, sizeof(double) * (size_t)n) == 0);
  CHECK(B && memcmp(tpjb_journal_morton_last(B), &msA0, sizeof msA0) == 0);
  CHECK(B && tpjb_journal_morton_step(B, bB, 1.5, 0.5, y2, yB, ctx) >= 0);
  const tpjb_journal_morton_state *a = tpjb_journal_morton_last(A),
                                  *q = B ? tpjb_journal_morton_last(B) : a;
  CHECK(near(yA, yB, ns, 0.0, "bearing: the n = 1 state"));
  CHECK(a->windows == 3 && q->windows == 3 && a->mech_steps == q->mech_steps &&
        a->flux_solves == q->flux_solves);
  CHECK(near(a->Q1, q->Q1, 2, 0.0, "bearing: Q1") && near(&a->Q0, &q->Q0, 1, 0.0, "Q0") &&
        near(&a->H, &q->H, 1, 0.0, "H") && near(a->Q1_prev, q->Q1_prev, 2, 0.0, "Q1_prev") &&
        near(&a->window_error, &q->window_error, 1, 1.0, "window_error") &&
        near(a->vib, q->vib, 2, 0.0, "vib") && near(a->T1, q->T1, 2, 0.0, "T1") &&
        near(&a->dT, &q->dT, 1, 0.0, "dT") && near(&a->phase, &q->phase, 1, TPJB_PI, "phase") &&
        near(&a->film_heat_stored, &q->film_heat_stored, 1, a->film_dissipation, "stored"));
  double dab = 0.0, yab = 0.0;
  for (int i = 0; i < ns; i++) dab = fmax(dab, fabs(yA[i] - yB[i])), yab = fmax(yab, fabs(yA[i]));
  printf("bearing case: dT %.9g K, phase %.6f deg, window_error %.3e, %ld windows, %ld "
         "mechanical steps; A and B %.1e of the n = 1 state apart\n",
         a->dT, a->phase * 180.0 / TPJB_PI, a->window_error, a->windows, a->mech_steps,
         dab / yab);
  /* C: the same step from rest on a new bearing */
  CHECK(journal_on(bearing_sets, ns_sets, 0, &bC, &C) >= 0);
  CHECK(C && tpjb_journal_morton_step(C, bC, 1.5, 0.5, y2, yC, ctx) >= 0);
  if (C) {
    double dmax = 0.0, ymax = 0.0;
    for (int i = 0; i < ns; i++)
      dmax = fmax(dmax, fabs(yC[i] - yA[i])), ymax = fmax(ymax, fabs(yA[i]));
    const tpjb_journal_morton_state *c = tpjb_journal_morton_last(C);
    printf("bearing case from rest: the n = 1 state %.2e of its size apart, dT %.2e, "
           "window_error %.3e against %.3e, %ld window\n",
           dmax / ymax, fabs(c->dT / a->dT - 1.0), c->window_error, a->window_error,
           c->windows);
    CHECK(dmax > 1e3 * ROUND * ymax);
    CHECK(c->window_error > 5.0 * a->window_error && c->windows == 1);
  }
  /* refusals: truncated; another case's (other cells, another mesh) */
  tpjb_journal_morton_destroy(&C);
  tpjb_bearing_destroy(&bC);
  CHECK(journal_on(bearing_sets, ns_sets, 0, &bC, &C) >= 0);
  CHECK(C && tpjb_journal_morton_restore(C, v, n - 1, ctx) == TPJB_ERR_INPUT);
  CHECK(journal_on(bearing_sets, ns_sets, 20, &bD, &D) >= 0);
  CHECK(D && tpjb_journal_morton_restore(D, v, n, ctx) == TPJB_ERR_INPUT);
  tpjb_journal_morton_destroy(&D);
  tpjb_bearing_destroy(&bD);
  const char *other[5];
  memcpy(other, bearing_sets, sizeof other);
  other[1] = "mesh.circumferential=24";
  CHECK(journal_on(other, ns_sets, 0, &bD, &D) >= 0);
  CHECK(D && tpjb_journal_morton_restore(D, v, n, ctx) == n);
  CHECK(D && tpjb_journal_morton_step(D, bD, 1.5, 0.5, y2, yC, ctx) == TPJB_ERR_INPUT &&
        strstr(tpjb_ctx_message(ctx), "another case's state"));
  printf("another mesh's state: %s\n", tpjb_ctx_message(ctx));
  tpjb_journal_morton *all[4] = {A, B, C, D};
  tpjb_bearing *bs[4] = {bA, bB, bC, bD};
  for (int k = 0; k < 4; k++) {
    tpjb_journal_morton_destroy(&all[k]);
    tpjb_bearing_destroy(&bs[k]);
  }
  free(v);
  free(y);
}

int main(void) {
  tpjb_ctx_create(NULL, &ctx);
  bearing_case();
  const char *sets[1] = {"transient={duration: 10 s, speed: 8000 rpm, thermal: "
                         "{rotating_journal: {}}}"};
  tpjb_io_rotor_case *rc = calloc(1, sizeof *rc);
  tpjb_case *c = calloc(1, sizeof *c);
  tpjb_io_transient *t = calloc(1, sizeof *t);
  int st = tpjb_io_rotor_read("rotor-paper000-w1-thd", sets, 1, rc, ctx);
  if (st >= 0) st = tpjb_io_case_read_transient("rotor-paper000-w1-thd", sets, 1, c, t, ctx);
  CHECK(st >= 0);
  if (st < 0) return 1;
  int sup[8], nb = 0;
  for (int s = 0; s < rc->rotor.n_supports && nb < 8; s++)
    if (rc->rotor.supports[s].kind == TPJB_SUPPORT_BEARING) sup[nb++] = s;
  const double resp_at[2] = {0.0, 1.25}, w = t->speed[0];
  side A = {0}, B = {0}, C = {0};
  CHECK(nb == 2);
  CHECK(make(&A, rc, t, nb, sup, 2, resp_at, w) >= 0);
  const int ns = tpjb__morton_loop_n_state(A.l);
  CHECK(ns == 2 * 2 * 40); /* 2 bearings, 40 cells, Re and Im */
  double *y = calloc(6 * (size_t)ns, sizeof(double));
  double *y1 = y, *y2 = y + ns, *yA = y + 2 * ns, *yB = y + 3 * ns, *yC = y + 4 * ns;
  /* two steps of 0.5 s: the first windows from rest, then warm */
  CHECK(tpjb__morton_loop_step(A.l, NULL, 0.5, 0.5, NULL, y1, ctx) >= 0);
  CHECK(tpjb__morton_loop_step(A.l, NULL, 1.0, 0.5, y1, y2, ctx) >= 0);
  const long n = tpjb__morton_loop_save(A.l, NULL, 0);
  double *v = malloc(sizeof(double) * (size_t)(2 * n + 1)), *v2 = v + n;
  CHECK(n > 1000 && tpjb__morton_loop_save(A.l, v, n) == n);
  CHECK(tpjb__morton_loop_save(A.l, v, n - 1) == n); /* too small: the size only */
  const tpjb_journal_morton_state msA0 = *tpjb__morton_loop_window(A.l, 0);
  CHECK(msA0.windows == 2);
  CHECK(tpjb__morton_loop_step(A.l, NULL, 1.5, 0.5, y2, yA, ctx) >= 0);
  /* B: a new rotor and loop from A's state after two steps */
  CHECK(make(&B, rc, t, nb, sup, 2, resp_at, w) >= 0);
  CHECK_STATUS(tpjb__morton_loop_restore(B.l, v, n, ctx), TPJB_SUCCESS);
  CHECK(tpjb__morton_loop_save(B.l, v2, n) == n);
  CHECK(memcmp(v, v2, sizeof(double) * (size_t)n) == 0);
  CHECK(memcmp(tpjb__morton_loop_window(B.l, 0), &msA0, sizeof msA0) == 0);
  CHECK(tpjb__morton_loop_step(B.l, NULL, 1.5, 0.5, y2, yB, ctx) >= 0);
  CHECK(near(yA, yB, ns, 0.0, "the n = 1 states"));
  const tpjb__morton_loop_out *oA = tpjb__morton_loop_last(A.l), *oB = tpjb__morton_loop_last(B.l);
  CHECK(near(oA->T[0], oB->T[0], 2 * nb, 0.0, "T~") && near(oA->dT, oB->dT, nb, 0.0, "dT") &&
        near(oA->phase, oB->phase, nb, TPJB_PI, "phase") &&
        near(oA->bow, oB->bow, nb, 0.0, "bow") &&
        near(oA->bow_phase, oB->bow_phase, nb, TPJB_PI, "bow phase") &&
        near(oA->orbit[0], oB->orbit[0], 2 * nb, 0.0, "orbit"));
  CHECK(oA->n_resp == oB->n_resp && near(oA->resp, oB->resp, oA->n_resp, 0.0, "response"));
  for (int b = 0; b < nb; b++) {
    const tpjb_journal_morton_state *a = tpjb__morton_loop_window(A.l, b),
                                    *q = tpjb__morton_loop_window(B.l, b);
    /* all but the film's closure: its round-off (4e-10 W of 13.6 kW)
     * follows the energy solver's last committed field, which the
     * windows before leave on A's bearing and not on B's */
    CHECK(a->windows == q->windows && a->mech_steps == q->mech_steps &&
          a->flux_solves == q->flux_solves);
    CHECK(near(a->Q1, q->Q1, 2, 0.0, "Q1") && near(&a->Q0, &q->Q0, 1, 0.0, "Q0") &&
          near(&a->H, &q->H, 1, 0.0, "H") && near(a->Q1_prev, q->Q1_prev, 2, 0.0, "Q1_prev") &&
          near(&a->window_error, &q->window_error, 1, 1.0, "window_error") &&
          near(a->vib, q->vib, 2, 0.0, "vib") &&
          near(&a->orbit_amplitude, &q->orbit_amplitude, 1, 0.0, "orbit") &&
          near(a->T1, q->T1, 2, 0.0, "T1") && near(&a->dT, &q->dT, 1, 0.0, "dT") &&
          near(&a->phase, &q->phase, 1, TPJB_PI, "phase") &&
          near(&a->film_dissipation, &q->film_dissipation, 1, 0.0, "dissipation") &&
          near(&a->film_heat_out, &q->film_heat_out, 1, a->film_dissipation, "heat out") &&
          near(&a->film_heat_journal, &q->film_heat_journal, 1, a->film_dissipation,
               "heat to the journal") &&
          near(&a->film_heat_stored, &q->film_heat_stored, 1, a->film_dissipation,
               "heat stored"));
    CHECK(offsetof(tpjb_journal_morton_state, film_closure) + sizeof(double) == sizeof *a);
    CHECK(a->film_closure < 1e-12 * a->film_dissipation &&
          q->film_closure < 1e-12 * q->film_dissipation);
    CHECK(a->windows == 3 && q->windows == 3);
    printf("bearing %d: dT %.9g K, window_error %.3e, %ld windows, %ld mechanical steps "
           "(A and B within round-off)\n",
           b + 1, oA->dT[b], a->window_error, a->windows, a->mech_steps);
  }
  /* C: the same step from rest (no restored state) */
  CHECK(make(&C, rc, t, nb, sup, 2, resp_at, w) >= 0);
  CHECK(tpjb__morton_loop_step(C.l, NULL, 1.5, 0.5, y2, yC, ctx) >= 0);
  {
    double dmax = 0.0, ymax = 0.0;
    for (int i = 0; i < ns; i++) {
      dmax = fmax(dmax, fabs(yC[i] - yA[i]));
      ymax = fmax(ymax, fabs(yA[i]));
    }
    const tpjb_journal_morton_state *a = tpjb__morton_loop_window(A.l, 0),
                                    *q = tpjb__morton_loop_window(C.l, 0);
    printf("from rest: the n = 1 state %.2e of its size apart, window_error %.3e against "
           "%.3e, %ld window\n",
           dmax / ymax, q->window_error, a->window_error, q->windows);
    CHECK(dmax > 1e-9 * ymax);
    CHECK(q->window_error > 5.0 * a->window_error && q->windows == 1);
  }
  /* refusals */
  tpjb__morton_loop_destroy(&C.l);
  tpjb_rotor_destroy(&C.r);
  CHECK(make(&C, rc, t, nb, sup, 2, resp_at, w) >= 0);
  CHECK_STATUS(tpjb__morton_loop_restore(C.l, v, n - 1, ctx), TPJB_ERR_INPUT);
  double *v3 = malloc(sizeof(double) * (size_t)(n + 1));
  memcpy(v3, v, sizeof(double) * (size_t)n);
  v3[n] = 0.0;
  CHECK_STATUS(tpjb__morton_loop_restore(C.l, v3, n + 1, ctx), TPJB_ERR_INPUT);
  tpjb__morton_loop *l1 = NULL;
  CHECK(tpjb__morton_loop_create(C.r, nb, sup, &rc->analysis.morton, &t->thermal.rotating, 1,
                                 1, resp_at, ctx, &l1) >= 0);
  CHECK_STATUS(tpjb__morton_loop_restore(l1, v, n, ctx), TPJB_ERR_INPUT);
  tpjb__morton_loop_destroy(&l1);
  free(v3);
  side *all[3] = {&A, &B, &C};
  for (int k = 0; k < 3; k++) {
    tpjb__morton_loop_destroy(&all[k]->l);
    tpjb_rotor_destroy(&all[k]->r);
  }
  free(v);
  free(y);
  free(rc);
  free(c);
  free(t);
  tpjb_ctx_destroy(&ctx);
  return test_report("verify_morton_state");
}
