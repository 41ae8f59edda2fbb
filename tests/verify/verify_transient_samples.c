/* The output samples from the film expansion (docs/theory/transient.md
 * T17 "Samples") against the exact films at the same state, and the run
 * with exact samples against the one with the expansion's:
 *
 * 1. florence-five-pad's rigid journal (30 x 10 cells) released 0.5 um off
 *    its equilibrium, 30 ms, samples every 0.1 ms; 2. the W1 rotor
 *    (Craig-Bampton, 30 x 10 cells) at 8000 rpm with its unbalance from
 *    the static solution, 20 ms, 32 samples a revolution. Both with
 *    film_tol = rtol (a case's default) and sample_films exact, then
 *    expansion. At every sample of the expansion run, the sample's
 *    bearing state is solved exactly on a second, identical bearing
 *    system (a second bearing, a second rotor: the run's films untouched):
 *
 *  - the film force within FORCE_BOUND film_tol of the force scales f_i
 *    (measured 0.55 rigid, 0.38 rotor)
 *    (the force of a change of every coordinate by its tolerance scale,
 *    T17, from the exact derivatives at the start): the expansion's own
 *    error, held below film_tol at renewals and checks (the expansions'
 *    largest measured error, transient.films.largest_error, is a few
 *    film_tol between the 50-step checks);
 *  - each pad's force on the journal (Q_EX, Q_EY) within PAD_BOUND film_tol
 *    of the journal's force scales (the renewals hold the bearing's sum,
 *    not each pad's: measured 6.3 rigid, 1.4 rotor);
 *  - h_min equal to the exact one within 1e-12 of it (the same geometry);
 *  - p_max within P_BOUND film_tol of p_max: the pressure's expansion has
 *    the force's order (the force is the pressure against smooth weights),
 *    its peak's relative curvature larger, and the cavitated set frozen
 *    (measured 14.7 rigid, 50.2 rotor: 1.5e-5 and 5e-5 of p_max);
 *  - the two runs' states (x and v of the map's journal coordinates or the
 *    rotor's nodes) within 1e-3 of the motion (measured 2.4e-4, 2.2e-4;
 *    verify_transient_expansion's
 *    bound of expansion against exact films: the checks at samples only
 *    move the renewals);
 *  - the film solves (residuals and Jacobians) of the expansion run below
 *    a tenth of the exact-sample run's (florence: 314 -> 18), a third on
 *    the short rotor run (104 -> 29: its renewals and 50-step checks);
 *  - the run's last sample exact (equal to the reference to round-off). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test.h"
#include "tpjb/io.h"
#include "tpjb/tpjb.h"
#include "verify_expansion_common.h"

#define RPM (TPJB_PI / 30.0)
#define CAP 512
#define MAXB 2
/* the bounds, in film_tol (see above) */
#define FORCE_BOUND 10.0
#define PAD_BOUND 20.0
#define P_BOUND 100.0

typedef struct {
  tpjb_transient *T;
  int nb;
  tpjb_system *ref[MAXB];     /* the exact reference (NULL: none) */
  double fs[MAXB][2];         /* the journal's force scales */
  double film_tol;
  int n_nodes, nodes[4];
  long k;
  double t[CAP], s[CAP][8];   /* journal X, Y, its rates or the nodes' x, y */
  /* worst over the samples (not the last), in film_tol / relative */
  double e_force, e_pad, e_h, e_p, e_last;
  long expanded;              /* samples compared */
} rec;

/* the reference's force scales at the map state x (rates 0) */
static void force_scales(tpjb_system *S, const tpjb_system_map *m, const double *x,
                         double rate, double fs[2], tpjb_ctx *ctx) {
  const int n = m->n;
  double *F = calloc((size_t)n, sizeof *F), *Jx = calloc((size_t)n * n, sizeof *Jx),
         *Jv = calloc((size_t)n * n, sizeof *Jv);
  tpjb_pad_eval *ev = calloc(TPJB_MAX_PADS, sizeof *ev);
  CHECK_STATUS(tpjb_system_residual(S, m, x, NULL, 0.0, F, Jx, Jv, ev, ctx), 0);
  for (int i = 0; i < 2; i++) {
    fs[i] = 0.0;
    for (int j = 0; j < n; j++)
      fs[i] += fabs(Jx[i + n * j]) * m->dof[j].x_scale +
               fabs(Jv[i + n * j]) * m->dof[j].x_scale * rate;
  }
  free(F);
  free(Jx);
  free(Jv);
  free(ev);
}

static int on_sample(const tpjb_transient_sample *smp, void *user) {
  rec *R = user;
  if (R->k >= CAP) return 0;
  R->t[R->k] = smp->t;
  if (R->n_nodes) {
    for (int j = 0; j < R->n_nodes; j++) {
      double q[4];
      tpjb_transient_rotor_node(R->T, smp->x, R->nodes[j], q);
      R->s[R->k][2 * j] = q[0];
      R->s[R->k][2 * j + 1] = q[1];
    }
  } else {
    R->s[R->k][0] = smp->x[0], R->s[R->k][1] = smp->x[1];
    R->s[R->k][2] = smp->v[0], R->s[R->k][3] = smp->v[1];
  }
  R->k++;
  for (int b = 0; b < R->nb && R->ref[b]; b++) {
    const double *xb, *vb;
    const tpjb_pad_eval *ev;
    int pad0;
    const tpjb_system_map *m = tpjb_transient_bearing_map(R->T, b, &pad0);
    tpjb_transient_bearing_last(R->T, b, &xb, &vb, &ev);
    tpjb_system *S = R->ref[b];
    const int np = tpjb_system_n_pads(S);
    double F[TPJB_SYSTEM_MAX_DOFS], W[4];
    tpjb_pad_eval er[TPJB_MAX_PADS];
    tpjb_ctx *ctx = NULL;
    tpjb_ctx_create(NULL, &ctx);
    const int st = tpjb_system_residual(S, m, xb, vb, smp->t, F, NULL, NULL, er, ctx);
    tpjb_ctx_destroy(&ctx);
    if (st < 0) return st;
    tpjb_system_load(S, smp->t, W);
    const tpjb_transient_film *f = &smp->film[b];
    /* the film force: the films' part of F (the second system carries
     * the static load the engine's leaves out or subtracts) */
    double ef = 0.0, ep = 0.0;
    for (int i = 0; i < 2; i++) {
      ef = fmax(ef, fabs(f->force[i] - (F[i] - W[i])) / R->fs[b][i]);
      for (int p = 0; p < np; p++)
        ep = fmax(ep, fabs(ev[p].Q[i] - er[p].Q[i]) / R->fs[b][i]);
    }
    double hr = INFINITY, pr = -INFINITY;
    for (int p = 0; p < np; p++) hr = fmin(hr, er[p].h_min), pr = fmax(pr, er[p].p_max);
    const double eh = fabs(f->h_min - hr) / hr, epm = fabs(f->p_max - pr) / pr;
    if (isnan(ev[0].friction_force)) { /* a sample from the expansion */
      R->expanded++;
      R->e_force = fmax(R->e_force, ef / R->film_tol);
      R->e_pad = fmax(R->e_pad, ep / R->film_tol);
      R->e_h = fmax(R->e_h, eh);
      R->e_p = fmax(R->e_p, epm / R->film_tol);
    } else {
      R->e_last = fmax(R->e_last, fmax(ef, fmax(ep, fmax(eh, epm))));
    }
  }
  return 0;
}

static long solves(const tpjb_transient_stats *s) { return s->residuals + s->jacobians; }

/* the two runs' largest difference over the exact-sample run's motion */
static double state_diff(const rec *a, const rec *b, int m) {
  double d = 0.0, s[8] = {0};
  for (long k = 0; k < b->k; k++)
    for (int i = 0; i < m; i++) s[i] = fmax(s[i], fabs(b->s[k][i] - b->s[0][i]));
  for (long k = 0; k < a->k && k < b->k; k++)
    for (int i = 0; i < m; i++) d = fmax(d, fabs(a->s[k][i] - b->s[k][i]) / s[i]);
  return d;
}

static void report(const char *what, const rec *R, const tpjb_transient_stats *st) {
  printf("  %s: %ld steps, %ld film solves (%ld residuals, %ld jacobians), %ld "
         "samples, %ld from the expansion, checks %ld, error %.3g film_tol\n",
         what, st->steps, solves(st), st->residuals, st->jacobians, st->samples,
         st->samples_expanded, st->film_checks, st->film_error);
  if (R->expanded)
    printf("    %ld samples against the exact films: force %.3g, pads %.3g film_tol f; "
           "h_min %.3g; p_max %.3g film_tol; exact samples %.3g\n",
           R->expanded, R->e_force, R->e_pad, R->e_h, R->e_p, R->e_last);
}

static void check_pair(const rec *R, const tpjb_transient_stats *st, double d, long ns,
                       long share) {
  CHECK(st[1].samples_expanded > 0);
  CHECK(st[0].samples_expanded == 0);
  CHECK(R->expanded + 1 >= st[1].samples_expanded); /* every one compared */
  CHECK(R->e_force <= FORCE_BOUND);
  CHECK(R->e_pad <= PAD_BOUND);
  CHECK(R->e_h <= 1e-12);
  CHECK(R->e_p <= P_BOUND);
  CHECK(R->e_last <= 1e-9); /* the last sample solved (round-off of the solves) */
  CHECK(d <= 1e-3);
  CHECK(solves(&st[1]) * share < solves(&st[0]));
  CHECK(st[0].samples == ns && st[1].samples == ns);
}

static void rigid(tpjb_ctx *ctx) {
  const char *sets[] = {"mesh.circumferential=30", "mesh.axial=10"};
  tpjb_case *c = malloc(sizeof *c);
  tpjb_bearing_result *res = malloc(sizeof *res);
  tpjb_bearing *b = NULL, *b2 = NULL;
  CHECK_STATUS(tpjb_io_case_read("florence-five-pad", sets, 2, c, ctx), 0);
  CHECK_STATUS(tpjb_bearing_create(c, ctx, &b), 0);
  CHECK_STATUS(tpjb_bearing_solve_static(b, ctx, res), 0);
  CHECK_STATUS(tpjb_bearing_create(c, ctx, &b2), 0);
  CHECK_STATUS(tpjb_bearing_solve_static(b2, ctx, res), 0);
  rec *R = calloc(2, sizeof *R);
  tpjb_transient_stats st[2];
  for (int e = 0; e < 2 && b && b2; e++) {
    tpjb_transient_params p;
    tpjb_transient_params_default(&p);
    p.film_model = TPJB_TRANSIENT_FILM_EXPANSION;
    p.film_tol = p.rtol;
    p.sample_films = e ? TPJB_TRANSIENT_FILM_EXPANSION : TPJB_TRANSIENT_FILM_EXACT;
    tpjb_transient *T = NULL;
    CHECK_STATUS(tpjb_transient_create(tpjb_bearing_system(b), NULL, &p, ctx, &T), 0);
    if (!T) break;
    CHECK(tpjb_transient_samples_expanded(T) == e);
    R[e].T = T;
    R[e].nb = 1;
    R[e].film_tol = p.film_tol;
    double x0[TPJB_SYSTEM_MAX_DOFS];
    tpjb_transient_base_state(T, x0);
    if (e) {
      R[e].ref[0] = tpjb_bearing_system(b2);
      const tpjb_system_map *m = tpjb_transient_bearing_map(T, 0, NULL);
      /* the engine's rate scale of a rigid journal (T4): its natural
       * frequency on the film, the mass the load's */
      double F[TPJB_SYSTEM_MAX_DOFS], Jx[TPJB_SYSTEM_MAX_DOFS * TPJB_SYSTEM_MAX_DOFS];
      tpjb_pad_eval ev[TPJB_MAX_PADS];
      CHECK_STATUS(tpjb_system_residual(R[e].ref[0], m, x0, NULL, 0.0, F, Jx, NULL, ev, ctx), 0);
      const double mj = hypot(c->operating.load[0], c->operating.load[1]) / 9.80665;
      const double rate = sqrt(0.5 * (fabs(Jx[0]) + fabs(Jx[1 + m->n])) / mj);
      force_scales(R[e].ref[0], m, x0, rate, R[e].fs[0], ctx);
    }
    x0[0] += 0.5e-6;
    x0[1] += 0.5e-6;
    CHECK_STATUS(tpjb_transient_integrate(T, 0.0, x0, NULL, 0.03, 1e-4, on_sample, &R[e],
                                          &st[e], ctx), 0);
    report(e ? "expansion samples" : "exact samples", &R[e], &st[e]);
    tpjb_transient_destroy(&T);
  }
  const double d = state_diff(&R[1], &R[0], 4);
  printf("  states (journal X, Y, X', Y') %.3e of the motion apart; film solves "
         "%ld -> %ld\n", d, solves(&st[0]), solves(&st[1]));
  check_pair(&R[1], st, d, 301, 10);
  tpjb_bearing_destroy(&b);
  tpjb_bearing_destroy(&b2);
  free(R);
  free(c);
  free(res);
}

static void rotor(tpjb_ctx *ctx) {
  tpjb_io_rotor_case *rc = malloc(sizeof *rc);
  CHECK_STATUS(ve_read_w1_coarse(rc, ctx), 0);
  tpjb_rotor *r = NULL, *r2 = NULL;
  CHECK_STATUS(tpjb_rotor_create(&rc->rotor, ctx, &r), 0);
  CHECK_STATUS(tpjb_rotor_set_speed(r, 8000.0 * RPM, ctx), 0);
  CHECK_STATUS(tpjb_rotor_create(&rc->rotor, ctx, &r2), 0);
  CHECK_STATUS(tpjb_rotor_set_speed(r2, 8000.0 * RPM, ctx), 0);
  rec *R = calloc(2, sizeof *R);
  tpjb_transient_stats st[2];
  const double rev = 2 * TPJB_PI / (8000.0 * RPM);
  for (int e = 0; e < 2 && r && r2; e++) {
    tpjb_transient_params p;
    tpjb_transient_params_default(&p);
    p.reduction = TPJB_TRANSIENT_CRAIG_BAMPTON;
    p.film_model = TPJB_TRANSIENT_FILM_EXPANSION;
    p.film_tol = p.rtol;
    p.sample_films = e ? TPJB_TRANSIENT_FILM_EXPANSION : TPJB_TRANSIENT_FILM_EXACT;
    tpjb_transient *T = NULL;
    CHECK_STATUS(tpjb_transient_rotor_create(r, &p, ctx, &T), 0);
    if (!T) break;
    R[e].T = T;
    R[e].nb = tpjb_transient_n_bearings(T);
    CHECK(R[e].nb == 2);
    R[e].film_tol = p.film_tol;
    R[e].n_nodes = 4;
    for (int j = 0; j < 4; j++) R[e].nodes[j] = tpjb_rotor_node_at(r, rc->analysis.response_at[j]);
    double *x0 = calloc((size_t)tpjb_transient_n_state(T), sizeof *x0);
    tpjb_transient_base_state(T, x0);
    if (e) {
      int b = 0;
      for (int s = 0; s < rc->rotor.n_supports && b < MAXB; s++) {
        tpjb_bearing *bb = tpjb_rotor_support_bearing(r2, s);
        if (!bb) continue;
        R[e].ref[b] = tpjb_bearing_system(bb);
        /* the scales at the bearing's base state, the rate the speed
         * (the engine's for a rotor, T4) */
        const tpjb_system_map *m = tpjb_transient_bearing_map(T, b, NULL);
        double xb[TPJB_SYSTEM_MAX_DOFS];
        tpjb_system_gather(m, tpjb_system_state_of(R[e].ref[b]), xb);
        force_scales(R[e].ref[b], m, xb, 8000.0 * RPM, R[e].fs[b], ctx);
        b++;
      }
      CHECK(b == 2);
    }
    CHECK_STATUS(tpjb_transient_integrate(T, 0.0, x0, NULL, 0.02, rev / 32, on_sample, &R[e],
                                          &st[e], ctx), 0);
    report(e ? "expansion samples" : "exact samples", &R[e], &st[e]);
    free(x0);
    tpjb_transient_destroy(&T);
  }
  const double d = state_diff(&R[1], &R[0], 8);
  printf("  states (four nodes' x, y) %.3e of the motion apart; film solves %ld -> %ld\n",
         d, solves(&st[0]), solves(&st[1]));
  check_pair(&R[1], st, d, st[0].samples, 3);
  CHECK(st[0].samples == (long)floor(0.02 / (rev / 32)) + 2 ||
        st[0].samples == (long)floor(0.02 / (rev / 32)) + 1);
  tpjb_rotor_destroy(&r);
  tpjb_rotor_destroy(&r2);
  free(R);
  free(rc);
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  printf("1. florence-five-pad, rigid journal released 0.5 um, 30 ms\n");
  rigid(ctx);
  printf("2. W1 rotor, Craig-Bampton 30 x 10, 8000 rpm, unbalance, 20 ms\n");
  rotor(ctx);
  tpjb_ctx_destroy(&ctx);
  return test_report("verify_transient_samples");
}
