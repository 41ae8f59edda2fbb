/* The Morton loop's state between thermal steps (morton_loop.h,
 * tpjb__morton_loop_save/_restore; journal_thermal.h,
 * tpjb_journal_morton_save/_restore; docs/theory/thermal_transient.md §12
 * "Segments and resume"), on rotor-paper000-w1-thd at 8000 rpm, the
 * bearings at their steady THD solution:
 *   - loop A steps twice (the windows from rest, then warm), its state is
 *     saved, it steps a third time;
 *   - loop B, created on a second rotor built from the same case, restored
 *     from A's saved state: saved again, the same values bit for bit; its
 *     step from the same n = 1 state equals A's third step bit for bit
 *     (the new states, the outputs, the windows' states and counters;
 *     the film balance's round-off closure, 4e-10 W of 13.6 kW, to
 *     1e-12 of the dissipation):
 *     the saved state is all a step carries, and a window does not depend
 *     on the bearing's history of windows (a segment's new rotor);
 *   - loop C, new on a third rotor (not restored), takes that step from
 *     rest: it differs (its window_error is the first window's, the
 *     counters start again), so the comparison above can fail;
 *   - a truncated state, one with a value too many and another loop's
 *     (other response nodes) refused (TPJB_ERR_INPUT). */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/morton_loop.h"
#include "test.h"
#include "tpjb/analysis.h"

static tpjb_ctx *ctx;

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

int main(void) {
  tpjb_ctx_create(NULL, &ctx);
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
  CHECK(memcmp(yA, yB, sizeof(double) * (size_t)ns) == 0);
  const tpjb__morton_loop_out *oA = tpjb__morton_loop_last(A.l), *oB = tpjb__morton_loop_last(B.l);
  CHECK(memcmp(oA, oB, sizeof *oA) == 0);
  for (int b = 0; b < nb; b++) {
    const tpjb_journal_morton_state *a = tpjb__morton_loop_window(A.l, b),
                                    *q = tpjb__morton_loop_window(B.l, b);
    /* all but the film's closure: its round-off (4e-10 W of 13.6 kW)
     * follows the energy solver's last committed field, which the
     * windows before leave on A's bearing and not on B's */
    CHECK(memcmp(a, q, offsetof(tpjb_journal_morton_state, film_closure)) == 0);
    CHECK(offsetof(tpjb_journal_morton_state, film_closure) + sizeof(double) == sizeof *a);
    CHECK(a->film_closure < 1e-12 * a->film_dissipation &&
          q->film_closure < 1e-12 * q->film_dissipation);
    CHECK(a->windows == 3 && q->windows == 3);
    printf("bearing %d: dT %.9g K, window_error %.3e, %ld windows, %ld mechanical steps "
           "(A and B the same bits)\n",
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
