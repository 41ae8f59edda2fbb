/* Transient benchmarks (issue 14), wall seconds per simulated second and
 * the integrator's counters:
 *  - rigid: a rigid journal (m = |W|/g) on florence-five-pad (60 x 20),
 *    HD, released 0.5 um (X and Y) off equilibrium, 0.1 s at the default
 *    rtol 1e-6, one output sample every 0.1 ms;
 *  - cb, full: the W1 rotor (rotor-paper000-w1) at 8000 rpm with its
 *    unbalance from the static equilibrium, 32 samples a revolution,
 *    Craig-Bampton over 0.05 s and the full model over 0.01 s, its
 *    bearings on their own 60 x 20 mesh (cb, full) or on 30 x 10 (cb30).
 *
 *   bench_transient [CASE[,CASE...]|all [REPS [DURATION_S]]]
 *
 *  - jfo: a rigid journal on plain-journal under model.cavitation jfo
 *    (p_cav 30 kPa below ambient: the film ruptures and re-forms), 36 x 12
 *    cells, released (0.3, 0.2) C off the static JFO equilibrium, 0.1 s.
 *
 *  - tehd: a rigid journal on florence-five-pad-tehd (40 x 20, its pad
 *    bodies), released as rigid, 0.05 s, the pads' deformation frozen and
 *    quasi-static (transient.md T18).
 *
 *  - plant: a rigid journal with the supply plant's states on
 *    florence-five-pad (HD) and florence-five-pad-tehd (pads
 *    quasi-static), 30 x 10, a header step of 200 Pa and a release of
 *    0.5 um, 0.03 s, the plant's film blocks exact and by differences.
 *
 *  - runup: the W1 rotor (Craig-Bampton, 30 x 10) with its unbalance from
 *    the static solution at 4000 rpm along a ramp to 8000 rpm in 0.1 s,
 *    with the exact films and with the film expansion (T17c): wall and
 *    CPU medians, residuals, renewals, the response nodes' difference.
 *
 * CASE rigid, jfo, tehd, plant, cb, cb30, full, runup; all (default): all eight. REPS
 * (default 3): the median of that many runs of each case. DURATION_S
 * replaces each case's simulated time. Environment BENCH_SET=KEY=VALUE:
 * one --set override of the rigid journal's case (e.g.
 * model.cavitation=jfo). One bench/run line per case on stdout (name,
 * median wall s per simulated s, steps, film factorizations, 0), the
 * counters in words on stderr (IDA's, and the rigid journal's Reynolds
 * solvers': factorizations, triangular solves, PCG iterations on stale
 * factors). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/resource.h>

#include "bench_common.h"
#include "tpjb/io.h"
#include "tpjb/tpjb.h"

/* BENCH_FILM=expansion: the film expansion (transient.md T17), its
 * tolerance from BENCH_FILM_TOL (the API's 10 rtol without it);
 * BENCH_FILM=default: a case's default, the expansion at film_tol = rtol
 * (T17 "The default") with the samples from it (T17d), the rows named
 * with the suffix _default;
 * BENCH_COMPARE=1: one more run with the
 * exact films and the largest difference of the samples (every
 * coordinate over its scale, the rates over scale x rate) */
static void film_params(tpjb_transient_params *p) {
  const char *f = getenv("BENCH_FILM");
  if (f && !strcmp(f, "expansion")) p->film_model = TPJB_TRANSIENT_FILM_EXPANSION;
  if (f && !strcmp(f, "default")) {
    p->film_model = TPJB_TRANSIENT_FILM_EXPANSION;
    p->film_tol = p->rtol;
    p->sample_films = TPJB_TRANSIENT_FILM_EXPANSION;
  }
  const char *t = getenv("BENCH_FILM_TOL");
  if (t) p->film_tol = atof(t);
}

/* the row's name: with the suffix _default under BENCH_FILM=default */
static const char *row_name(const char *name) {
  static char buf[96];
  const char *f = getenv("BENCH_FILM");
  if (!f || strcmp(f, "default")) return name;
  snprintf(buf, sizeof buf, "%s_default", name);
  return buf;
}

typedef struct {
  int n;
  long k, cap;
  double *buf; /* cap samples of 2 n */
} trace;

static int keep(double t, int n, const double *x, const double *v, void *u) {
  (void)t;
  trace *tc = u;
  if (tc->k >= tc->cap) return 0;
  memcpy(tc->buf + (size_t)tc->k * 2 * n, x, sizeof(double) * (size_t)n);
  memcpy(tc->buf + (size_t)tc->k * 2 * n + n, v, sizeof(double) * (size_t)n);
  tc->n = n;
  tc->k++;
  return 0;
}

/* the exact run's samples against tc's: the largest |x - x_exact| over the
 * largest |x_exact - x(0)| of the journal coordinates (the first two) */
static int comparing(void) {
  const char *c = getenv("BENCH_COMPARE");
  return c && !strcmp(c, "1");
}

static void compare(tpjb_transient *T, const double *x0, double te, double dt,
                    const trace *tc, tpjb_ctx *ctx) {
  if (!T || !tc->k) return;
  trace ex = {0, 0, tc->cap, calloc((size_t)tc->cap * 2 * (size_t)tc->n, sizeof(double))};
  tpjb_transient_stats st;
  if (!ex.buf || tpjb_transient_run(T, 0.0, x0, NULL, te, dt, keep, &ex, &st, ctx)) {
    free(ex.buf);
    return;
  }
  const int n = tc->n;
  double dmax = 0.0, amax = 0.0;
  for (long k = 0; k < ex.k && k < tc->k; k++)
    for (int i = 0; i < 2; i++) {
      const double a = ex.buf[(size_t)k * 2 * n + i], b = tc->buf[(size_t)k * 2 * n + i];
      dmax = fmax(dmax, fabs(a - b));
      amax = fmax(amax, fabs(a - x0[i]));
    }
  fprintf(stderr, "  against exact films (%ld steps, %ld residuals, %ld "
          "jacobians): largest coordinate difference %.3g of the largest "
          "motion %.3g\n", st.steps, st.residuals, st.jacobians, dmax / amax, amax);
  free(ex.buf);
}

static int fail(tpjb_ctx *ctx) {
  fprintf(stderr, "bench_transient: %s\n", tpjb_ctx_message(ctx));
  return 1;
}

static void report(const char *name, const char *what, int states, double w,
                   int reps, const tpjb_transient_stats *st, double te) {
  printf("%s %g %ld %ld %d\n", row_name(name), w, st->steps, st->factorizations, 0);
  fprintf(stderr,
          "%s: %s (%d states), %g s simulated: %.3f wall s per simulated s "
          "(median of %d); %ld steps, %ld rejected, %ld nonlinear fails, %ld "
          "residuals, %ld jacobians (+ %ld reused), %ld factorizations, %.2f "
          "film solves per step\n",
          name, what, states, te, w, reps, st->steps, st->rejected,
          st->nonlinear_fails, st->residuals, st->jacobians,
          st->jacobians_reused, st->factorizations,
          (double)(st->residuals + st->jacobians) / (double)st->steps);
  if (st->film_refreshes || st->film_expanded)
    fprintf(stderr, "  film expansion: %ld residuals expanded, %ld renewals, "
            "%ld checks, largest error %.3g of the tolerance\n",
            st->film_expanded, st->film_refreshes, st->film_checks,
            st->film_error);
}

/* the Reynolds solvers' counters of a system's pads over a run */
static void reynolds_counts(tpjb_system *S, long out[5]) {
  for (int k = 0; k < 5; k++) out[k] = 0;
  for (int i = 0; i < tpjb_system_n_pads(S); i++) {
    const tpjb_reynolds_stats *r = tpjb_pad_reynolds_stats(tpjb_system_pad(S, i));
    out[0] += r->factorizations;
    out[1] += r->solves;
    out[2] += r->preconditioned_iterations;
    out[3] += r->refactorizations_avoided;
    out[4] += r->reuse_rejected;
  }
}

/* a bearing of case name (with the --set overrides sets) at its static
 * solution; NULL on failure (the message in ctx) */
static tpjb_bearing *static_bearing(const char *name, const char *const *sets,
                                    int ns, tpjb_ctx *ctx) {
  tpjb_case *c = malloc(sizeof *c);
  tpjb_bearing_result *res = malloc(sizeof *res);
  tpjb_bearing *b = NULL;
  if (!c || !res || tpjb_io_case_read(name, sets, ns, c, ctx) ||
      tpjb_bearing_create(c, ctx, &b) || tpjb_bearing_solve_static(b, ctx, res))
    tpjb_bearing_destroy(&b);
  free(c);
  free(res);
  return b;
}

static int want(const char *list, const char *name) {
  if (!strcmp(list, "all")) return 1;
  const size_t n = strlen(name);
  for (const char *p = list; *p;) {
    const char *e = strchr(p, ',');
    const size_t k = e ? (size_t)(e - p) : strlen(p);
    if (k == n && !strncmp(p, name, n)) return 1;
    if (!e) break;
    p = e + 1;
  }
  return 0;
}

int main(int argc, char **argv) {
  const char *list = argc > 1 ? argv[1] : "all";
  const int reps = argc > 2 ? atoi(argv[2]) : 3;
  const double dur = argc > 3 ? atof(argv[3]) : 0.0;
  if (reps < 1 || reps > 99) {
    fprintf(stderr, "bench_transient: REPS %s: 1 to 99\n", argv[2]);
    return 2;
  }
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  double w[99];
  tpjb_transient_stats st;
  memset(&st, 0, sizeof st);

  if (want(list, "rigid")) {
    tpjb_transient *T = NULL;
    tpjb_transient_params pf;
    tpjb_transient_params_default(&pf);
    film_params(&pf);
    const char *sets[4];
    int ns = 0;
    if (getenv("BENCH_SET")) sets[ns++] = getenv("BENCH_SET");
    tpjb_bearing *b = static_bearing("florence-five-pad", sets, ns, ctx);
    if (!b || tpjb_transient_create(tpjb_bearing_system(b), NULL, &pf, ctx, &T))
      return fail(ctx);
    double x0[TPJB_SYSTEM_MAX_DOFS];
    tpjb_transient_base_state(T, x0);
    x0[0] += 0.5e-6;
    x0[1] += 0.5e-6;
    const double t_end = dur > 0.0 ? dur : 0.1;
    long c0[5], c1[5];
    trace tc = {0, 0, 0, NULL};
    if (comparing()) {
      tc.cap = (long)(t_end / 1e-4) + 2;
      tc.buf = calloc((size_t)tc.cap * 2 * TPJB_SYSTEM_MAX_DOFS, sizeof(double));
    }
    for (int r = 0; r < reps; r++) {
      tc.k = 0;
      reynolds_counts(tpjb_bearing_system(b), c0);
      if (tpjb_transient_run(T, 0.0, x0, NULL, t_end, 1e-4, keep, &tc, &st, ctx))
        return fail(ctx);
      reynolds_counts(tpjb_bearing_system(b), c1);
      w[r] = st.wall / t_end;
    }
    fprintf(stderr, "  reynolds (last run): %ld factorizations, %ld solves, %ld "
            "pcg iterations, %ld systems by pcg, %ld pcg rejected\n",
            c1[0] - c0[0], c1[1] - c0[1], c1[2] - c0[2], c1[3] - c0[3],
            c1[4] - c0[4]);
    report("transient_rigid_five_pad", "rigid journal florence-five-pad 60 x 20",
           2 * tpjb_transient_n_state(T), bench_median(w, reps), reps, &st,
           t_end);
    if (comparing()) {
      tpjb_transient *Te = NULL;
      tpjb_transient_params pe;
      tpjb_transient_params_default(&pe);
      if (!tpjb_transient_create(tpjb_bearing_system(b), NULL, &pe, ctx, &Te))
        compare(Te, x0, t_end, 1e-4, &tc, ctx);
      tpjb_transient_destroy(&Te);
    }
    free(tc.buf);
    tpjb_transient_destroy(&T);
    tpjb_bearing_destroy(&b);
  }

  /* TEHD: florence-five-pad-tehd (40 x 20, its pad bodies), the pads'
   * deformation frozen and quasi-static (transient.md T18), the rigid
   * journal released 0.5 um as "rigid" */
  if (want(list, "tehd")) {
    tpjb_bearing *b = static_bearing("florence-five-pad-tehd", NULL, 0, ctx);
    if (!b) return fail(ctx);
    for (int mode = 0; mode < 2; mode++) {
      tpjb_transient *T = NULL;
      tpjb_transient_params pf;
      tpjb_transient_params_default(&pf);
      pf.pad_elasticity = mode ? TPJB_TRANSIENT_PADS_QUASI_STATIC
                               : TPJB_TRANSIENT_PADS_FROZEN;
      pf.bearing = b;
      if (tpjb_transient_create(tpjb_bearing_system(b), NULL, &pf, ctx, &T))
        return fail(ctx);
      double x0[TPJB_SYSTEM_MAX_DOFS];
      tpjb_transient_base_state(T, x0);
      x0[0] += 0.5e-6;
      x0[1] += 0.5e-6;
      const double t_end = dur > 0.0 ? dur : 0.05;
      for (int r = 0; r < reps; r++) {
        if (tpjb_transient_run(T, 0.0, x0, NULL, t_end, 1e-4, NULL, NULL, &st,
                               ctx))
          return fail(ctx);
        w[r] = st.wall / t_end;
      }
      report(mode ? "transient_tehd_quasi_static" : "transient_tehd_frozen",
             mode ? "rigid journal florence-five-pad-tehd, pads quasi-static"
                  : "rigid journal florence-five-pad-tehd, pads frozen",
             2 * tpjb_transient_n_state(T), bench_median(w, reps), reps, &st,
             t_end);
      tpjb_transient_destroy(&T);
    }
    tpjb_bearing_destroy(&b);
  }

  /* the supply plant's states (supply.md §6): a rigid journal on
   * florence-five-pad (HD) and florence-five-pad-tehd (the pads
   * quasi-static, T18), 30 x 10 cells, orifices of 2 mm (3 mm at TEHD)
   * and drains of 1.5 mm, grooves of 1 l, a header step of 200 Pa from
   * the static state with the journal released 0.5 um, 0.03 s; the
   * plant's film blocks from the films' sensitivities and by differences */
  if (want(list, "plant")) {
    for (int tehd = 0; tehd < 2; tehd++) {
      const char *sets[] = {
          "mesh.circumferential=30", "mesh.axial=10",
          tehd ? "operating.supply.plant={header_pressure: 1.5 bar, "
                 "orifice_diameter: 3 mm, drain_diameter: 1.5 mm, "
                 "groove_volume: 1000 cm^3, tol: 1e-4 Pa}"
               : "operating.supply.plant={header_pressure: 1.5 bar, "
                 "orifice_diameter: 2 mm, drain_diameter: 1.5 mm, "
                 "groove_volume: 1000 cm^3, tol: 1e-4 Pa}"};
      tpjb_bearing *b = static_bearing(
          tehd ? "florence-five-pad-tehd" : "florence-five-pad", sets, 3, ctx);
      if (!b) return fail(ctx);
      tpjb_supply_plant_params step = tpjb_bearing_case(b)->operating.plant;
      step.header_pressure += 200.0;
      for (int fd = 0; fd < 2; fd++) {
        tpjb_transient *T = NULL;
        tpjb_transient_params pp;
        tpjb_transient_params_default(&pp);
        pp.plant = &step;
        if (tehd) {
          pp.pad_elasticity = TPJB_TRANSIENT_PADS_QUASI_STATIC;
          pp.bearing = b;
        }
        if (tpjb_transient_create(tpjb_bearing_system(b), NULL, &pp, ctx, &T))
          return fail(ctx);
        tpjb_transient_set_plant_differences(T, fd);
        double x0[TPJB_SYSTEM_MAX_DOFS];
        tpjb_transient_base_state(T, x0);
        x0[0] += 0.5e-6;
        x0[1] += 0.5e-6;
        const double t_end = dur > 0.0 ? dur : 0.03;
        for (int r = 0; r < reps; r++) {
          if (tpjb_transient_run(T, 0.0, x0, NULL, t_end, 1e-4, NULL, NULL,
                                 &st, ctx))
            return fail(ctx);
          w[r] = st.wall / t_end;
        }
        char name[64], what[128];
        snprintf(name, sizeof name, "transient_plant%s_%s", tehd ? "_tehd" : "",
                 fd ? "differences" : "exact");
        snprintf(what, sizeof what, "rigid journal %s with the plant%s, film "
                 "blocks %s", tehd ? "florence-five-pad-tehd" : "florence-five-pad",
                 tehd ? ", pads quasi-static" : "",
                 fd ? "by differences" : "from the sensitivities");
        report(name, what, 2 * tpjb_transient_n_state(T), bench_median(w, reps),
               reps, &st, t_end);
        tpjb_transient_destroy(&T);
      }
      tpjb_bearing_destroy(&b);
    }
  }

  /* JFO: plain-journal under mass-conserving cavitation, the film
   * rupturing and re-forming (verify_transient_jfo's case) */
  if (want(list, "jfo")) {
    static const char *const js[] = {"mesh.circumferential=36", "mesh.axial=12",
                                     "model.cavitation=jfo",
                                     "model.cavitation_pressure=-30 kPa"};
    tpjb_transient *T = NULL;
    tpjb_bearing *b = static_bearing("plain-journal", js, 4, ctx);
    if (!b || tpjb_transient_create(tpjb_bearing_system(b), NULL, NULL, ctx, &T))
      return fail(ctx);
    double x0[TPJB_SYSTEM_MAX_DOFS];
    tpjb_transient_base_state(T, x0);
    x0[0] += 0.3 * 100e-6; /* C = 100 um */
    x0[1] += 0.2 * 100e-6;
    const double t_end = dur > 0.0 ? dur : 0.1;
    long c0[5], c1[5];
    for (int r = 0; r < reps; r++) {
      tpjb_system_forget(tpjb_bearing_system(b)); /* each run from t = 0 */
      reynolds_counts(tpjb_bearing_system(b), c0);
      if (tpjb_transient_run(T, 0.0, x0, NULL, t_end, 1e-4, NULL, NULL, &st, ctx))
        return fail(ctx);
      reynolds_counts(tpjb_bearing_system(b), c1);
      w[r] = st.wall / t_end;
    }
    fprintf(stderr, "  reynolds (last run): %ld factorizations, %ld solves, %ld "
            "gmres iterations, %ld systems by gmres, %ld gmres rejected\n",
            c1[0] - c0[0], c1[1] - c0[1], c1[2] - c0[2], c1[3] - c0[3],
            c1[4] - c0[4]);
    report("transient_jfo_plain", "rigid journal plain-journal JFO 36 x 12",
           2 * tpjb_transient_n_state(T), bench_median(w, reps), reps, &st,
           t_end);
    tpjb_transient_destroy(&T);
    tpjb_bearing_destroy(&b);
  }

  /* the W1 rotor */
  static const char *const rn[3] = {"cb", "cb30", "full"};
  for (int k = 0; k < 3; k++) {
    if (!want(list, rn[k])) continue;
    const int red = k < 2, coarse = k == 1;
    tpjb_io_rotor_case *rc = malloc(sizeof *rc);
    tpjb_rotor *r = NULL;
    tpjb_transient *T = NULL;
    const double W = 8000.0 * TPJB_PI / 30.0;
    if (tpjb_io_rotor_read("rotor-paper000-w1", NULL, 0, rc, ctx)) return fail(ctx);
    if (coarse)
      for (int s = 0; s < rc->rotor.n_supports; s++) {
        tpjb_mesh_params *m = &rc->rotor.supports[s].bearing.mesh;
        m->nx = 30, m->nz = 10;
      }
    if (tpjb_rotor_create(&rc->rotor, ctx, &r) || tpjb_rotor_set_speed(r, W, ctx))
      return fail(ctx);
    tpjb_transient_params p;
    tpjb_transient_params_default(&p);
    p.reduction = red ? TPJB_TRANSIENT_CRAIG_BAMPTON : TPJB_TRANSIENT_FULL;
    film_params(&p);
    const double te = dur > 0.0 ? dur : red ? 0.05 : 0.01;
    double *xr = NULL;
    if (tpjb_transient_rotor_create(r, &p, ctx, &T) ||
        !(xr = calloc((size_t)tpjb_transient_n_state(T), sizeof *xr)))
      return fail(ctx);
    tpjb_transient_base_state(T, xr);
    const int rr = red ? reps : 1; /* the full model: one run */
    const double dto = 2 * TPJB_PI / W / 32;
    trace tc = {0, 0, 0, NULL};
    if (comparing()) {
      tc.cap = (long)(te / dto) + 2;
      tc.buf = calloc((size_t)tc.cap * 2 * (size_t)tpjb_transient_n_state(T),
                      sizeof(double));
    }
    for (int q = 0; q < rr; q++) {
      tc.k = 0;
      if (tpjb_transient_run(T, 0.0, xr, NULL, te, dto, keep, &tc, &st, ctx))
        return fail(ctx);
      w[q] = st.wall / te;
    }
    char name[64], what[96];
    snprintf(name, sizeof name, "transient_rotor_w1_%s", rn[k]);
    snprintf(what, sizeof what, "W1 rotor 8000 rpm %s, bearings %s",
             red ? "Craig-Bampton" : "full", coarse ? "30 x 10" : "60 x 20");
    report(name, what, 2 * tpjb_transient_n_state(T), bench_median(w, rr), rr,
           &st, te);
    if (comparing()) {
      tpjb_transient *Te = NULL;
      p.film_model = TPJB_TRANSIENT_FILM_EXACT;
      if (!tpjb_transient_rotor_create(r, &p, ctx, &Te))
        compare(Te, xr, te, dto, &tc, ctx);
      tpjb_transient_destroy(&Te);
    }
    free(tc.buf);
    free(xr);
    tpjb_transient_destroy(&T);
    tpjb_rotor_destroy(&r);
    free(rc);
  }
  /* runup: the W1 rotor (Craig-Bampton, bearings on 30 x 10) with its
   * unbalance from the static solution at 4000 rpm along 40000 rpm/s to
   * 8000 rpm (0.1 s), 32 samples a revolution of 8000 rpm; the exact films
   * and the expansion with its speed term (transient.md T17c), REPS runs
   * each, the medians of wall and CPU seconds, and the largest difference
   * of the four response nodes' x, y over the exact run's largest motion */
  if (want(list, "runup")) {
    tpjb_io_rotor_case *rc = malloc(sizeof *rc);
    tpjb_rotor *r = NULL;
    const double W0 = 4000.0 * TPJB_PI / 30.0, W1 = 8000.0 * TPJB_PI / 30.0;
    const double te = dur > 0.0 ? dur : 0.1;
    if (!rc || tpjb_io_rotor_read("rotor-paper000-w1", NULL, 0, rc, ctx)) return fail(ctx);
    for (int s = 0; s < rc->rotor.n_supports; s++) {
      tpjb_mesh_params *m = &rc->rotor.supports[s].bearing.mesh;
      m->nx = 30, m->nz = 10;
    }
    if (tpjb_rotor_create(&rc->rotor, ctx, &r) || tpjb_rotor_set_speed(r, W0, ctx))
      return fail(ctx);
    const double dto = 2 * TPJB_PI / W1 / 32;
    const long cap = (long)(te / dto) + 2;
    double *nodes[2] = {calloc((size_t)cap * 8, sizeof(double)),
                        calloc((size_t)cap * 8, sizeof(double))};
    long kept[2] = {0, 0};
    for (int e = 0; e < 2; e++) {
      tpjb_transient_params p;
      tpjb_transient_params_default(&p);
      p.reduction = TPJB_TRANSIENT_CRAIG_BAMPTON;
      p.film_model = e ? TPJB_TRANSIENT_FILM_EXPANSION : TPJB_TRANSIENT_FILM_EXACT;
      const char *t = getenv("BENCH_FILM_TOL");
      if (t) p.film_tol = atof(t);
      p.n_speed = 2;
      p.speed_t[0] = 0.0, p.speed_w[0] = W0;
      p.speed_t[1] = 0.1, p.speed_w[1] = W1;
      tpjb_transient *T = NULL;
      double *xr = NULL;
      if (tpjb_transient_rotor_create(r, &p, ctx, &T) ||
          !(xr = calloc((size_t)tpjb_transient_n_state(T), sizeof *xr)))
        return fail(ctx);
      tpjb_transient_base_state(T, xr);
      const int n = tpjb_transient_n_state(T);
      trace tc = {0, 0, cap, calloc((size_t)cap * 2 * (size_t)n, sizeof(double))};
      double cpu[99];
      for (int q = 0; q < reps; q++) {
        tc.k = 0;
        struct rusage u0, u1;
        getrusage(RUSAGE_SELF, &u0);
        if (tpjb_transient_run(T, 0.0, xr, NULL, te, dto, keep, &tc, &st, ctx))
          return fail(ctx);
        getrusage(RUSAGE_SELF, &u1);
        cpu[q] = (double)(u1.ru_utime.tv_sec - u0.ru_utime.tv_sec) +
                 1e-6 * (double)(u1.ru_utime.tv_usec - u0.ru_utime.tv_usec) +
                 (double)(u1.ru_stime.tv_sec - u0.ru_stime.tv_sec) +
                 1e-6 * (double)(u1.ru_stime.tv_usec - u0.ru_stime.tv_usec);
        w[q] = st.wall;
      }
      for (long k = 0; k < tc.k; k++)
        for (int j = 0; j < 4; j++) {
          double qn[4];
          tpjb_transient_rotor_node(T, tc.buf + (size_t)k * 2 * n,
                                    tpjb_rotor_node_at(r, rc->analysis.response_at[j]), qn);
          nodes[e][k * 8 + 2 * j] = qn[0];
          nodes[e][k * 8 + 2 * j + 1] = qn[1];
        }
      kept[e] = tc.k;
      const double wm = bench_median(w, reps), cm = bench_median(cpu, reps);
      report(e ? "transient_runup_w1_expansion" : "transient_runup_w1_exact",
             e ? "W1 rotor run-up 4000 -> 8000 rpm, Craig-Bampton, 30 x 10, film expansion"
               : "W1 rotor run-up 4000 -> 8000 rpm, Craig-Bampton, 30 x 10, exact films",
             2 * n, wm / te, reps, &st, te);
      fprintf(stderr, "  run-up %s: wall %.3f s, CPU %.3f s (medians of %d); %ld "
              "residuals, %ld jacobians, %ld samples, %ld renewals, %ld paused steps\n",
              e ? "expansion" : "exact", wm, cm, reps, st.residuals, st.jacobians,
              st.samples, st.film_refreshes, st.film_paused);
      free(tc.buf);
      free(xr);
      tpjb_transient_destroy(&T);
    }
    double dmax = 0.0, amax = 0.0;
    for (long k = 0; k < kept[0] && k < kept[1]; k++)
      for (int i = 0; i < 8; i++) {
        dmax = fmax(dmax, fabs(nodes[1][k * 8 + i] - nodes[0][k * 8 + i]));
        amax = fmax(amax, fabs(nodes[0][k * 8 + i] - nodes[0][i]));
      }
    fprintf(stderr, "  run-up: the response nodes' largest difference %.3g m, %.3g "
            "of the largest motion %.3g m\n", dmax, dmax / amax, amax);
    free(nodes[0]);
    free(nodes[1]);
    tpjb_rotor_destroy(&r);
    free(rc);
  }
  tpjb_ctx_destroy(&ctx);
  return 0;
}
