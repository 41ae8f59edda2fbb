/* tpjb transient: the rotating journal in the thermal transient
 * (journal_thermal.h; docs/theory/thermal_transient.md §8-§9): per thermal
 * step a window of the mechanical transient on the bearing's system, the
 * film's flux into the journal at the phases of its last revolution
 * averaged in the rotor frame, the n = 1 harmonic stepped over the step. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "thermal_bdf2.h"
#include "tpjb/journal_thermal.h"

struct tpjb_journal_morton {
  tpjb_journal_morton_params p;
  tpjb_journal_thermal *jt;
  int nr, dir;
  double *x_end, *v_end; /* the last window's end state (warm start) */
  int n_x;
  double *ytmp;
  tpjb_journal_morton_state s;
  /* the window in progress */
  tpjb_bearing *b;
  double speed, period, t_end; /* rad/s, s: the windows' speed and period */
  double acc[2][4];      /* flux sums of the last two revolutions */
  double z[2], zsum[2], zv[2];
  int nacc[2], status, have_end;
  double *zbuf;          /* phases x 2 */
  tpjb_ctx *ctx;
  /* the film carried in time (film_capacity, §9): per pad the fields of
   * the last two samples (Fa the latest, Fb the one before), the solve's
   * output and the BDF2 effective old field; hist of them valid (0-2) */
  int np, hist, sub;
  size_t fsz[TPJB_MAX_PADS];
  double *Fa[TPJB_MAX_PADS], *Fb[TPJB_MAX_PADS], *Fn[TPJB_MAX_PADS], *Fe[TPJB_MAX_PADS];
  double t_prev, dt_prev;
  double bal[4];         /* film balance sums over the last revolution */
  int restored;          /* 1: the carried state came from
                            tpjb_journal_morton_restore (its sizes must
                            fit the next window's) */
};

void tpjb_journal_morton_params_default(tpjb_journal_morton_params *p) {
  memset(p, 0, sizeof *p);
  p->revolutions = 4.0;
  p->phases = 16;
  p->cells = 40;
  p->film_capacity = 1;
  p->film_substeps = 2;
  tpjb_transient_params_default(&p->tp);
}

int tpjb_journal_morton_create(tpjb_bearing *b, const tpjb_journal_morton_params *p,
                               tpjb_ctx *ctx, tpjb_journal_morton **out) {
  *out = NULL;
  if (!b || !p)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "rotating journal: NULL argument");
  if (!(p->revolutions >= 2.0) || !(p->revolutions <= 1000.0) || p->phases < 4 ||
      p->phases > 1024)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "rotating journal: window %g revolutions (in [2, 1000]), "
                      "%d phases (in [4, 1024])",
                      p->revolutions, p->phases);
  if (p->film_substeps < 1 || p->film_substeps > 64 || p->phases * p->film_substeps > 4096)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "rotating journal: %d film steps per phase (in [1, 64], at most "
                      "4096 a revolution)",
                      p->film_substeps);
  if (p->film_capacity && round(p->revolutions) < 3.0)
    /* the window's first sample is its start, the carried film: the two
     * averaged revolutions must follow a stepped one */
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "rotating journal: with the film's capacity the window needs "
                      "at least 3 revolutions (got %g)",
                      p->revolutions);
  const tpjb_case *c = tpjb_bearing_case(b);
  if (c->model.level < TPJB_LEVEL_THD)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "rotating journal: needs model.level thd or tehd");
  if (!(c->operating.speed > 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "rotating journal: speed must be > 0");
  tpjb_journal_morton *m = calloc(1, sizeof *m);
  if (!m) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "rotating journal: out of memory");
  m->p = *p;
  m->nr = p->cells;
  m->dir = c->operating.direction >= 0 ? 1 : -1;
  const tpjb_material *mat = &c->tehd.journal;
  int st = tpjb_journal_thermal_create(c->bearing.R, mat->k, mat->rho * mat->c, m->nr,
                                       ctx, &m->jt);
  if (st < 0) {
    free(m);
    return st;
  }
  m->ytmp = calloc(2 * (size_t)m->nr, sizeof(double));
  m->zbuf = calloc(2 * (size_t)p->phases, sizeof(double));
  if (!m->ytmp || !m->zbuf) {
    tpjb_journal_morton_destroy(&m);
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "rotating journal: out of memory");
  }
  m->speed = c->operating.speed;
  m->period = 2.0 * TPJB_PI / m->speed;
  m->sub = p->film_capacity ? p->film_substeps : 1;
  *out = m;
  return TPJB_SUCCESS;
}

void tpjb_journal_morton_destroy(tpjb_journal_morton **mp) {
  if (!mp || !*mp) return;
  tpjb_journal_morton *m = *mp;
  tpjb_journal_thermal_destroy(&m->jt);
  free(m->x_end);
  free(m->v_end);
  free(m->ytmp);
  free(m->zbuf);
  for (int i = 0; i < TPJB_MAX_PADS; i++) {
    free(m->Fa[i]);
    free(m->Fb[i]);
    free(m->Fn[i]);
    free(m->Fe[i]);
  }
  free(m);
  *mp = NULL;
}

int tpjb_journal_morton_n_state(const tpjb_journal_morton *m) {
  return m ? 2 * m->nr : 0;
}

void tpjb_journal_morton_set_window(tpjb_journal_morton *m, const tpjb_transient_params *tp) {
  if (m && tp) m->p.tp = *tp;
}

int tpjb_journal_morton_cells(const tpjb_journal_morton *m) { return m ? m->nr : 0; }

int tpjb_journal_morton_set_speed(tpjb_journal_morton *m, double speed, tpjb_ctx *ctx) {
  if (!m) return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "rotating journal: NULL argument");
  if (!(speed > 0.0) || !isfinite(speed))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "rotating journal: window speed %g rad/s (must be > 0)", speed);
  if (speed == m->speed) return TPJB_SUCCESS; /* the same period, bit for bit */
  /* only the windows' period changes: the n = 1 state (the rotor frame's
   * temperature), the warm start (a whole number of turns: shaft angle 0)
   * and the film's fields (BDF2 at variable steps) carry on */
  m->speed = speed;
  m->period = 2.0 * TPJB_PI / speed;
  return TPJB_SUCCESS;
}

double tpjb_journal_morton_speed(const tpjb_journal_morton *m) { return m ? m->speed : NAN; }

const tpjb_journal_morton_state *tpjb_journal_morton_last(const tpjb_journal_morton *m) {
  return m ? &m->s : NULL;
}

static double wrap(double a) {
  while (a > TPJB_PI) a -= 2.0 * TPJB_PI;
  while (a <= -TPJB_PI) a += 2.0 * TPJB_PI;
  return a;
}

void tpjb_journal_rotor_vector_add(const double z[2], int dir, double psi, double acc[2]) {
  const double c = cos(psi), s = -(dir >= 0 ? 1.0 : -1.0) * sin(psi);
  acc[0] += z[0] * c - z[1] * s;
  acc[1] += z[0] * s + z[1] * c;
}

double tpjb_journal_hot_spot_phase(const double T1[2], const double vib[2], int dir) {
  if (!(hypot(vib[0], vib[1]) > 0.0) || !(hypot(T1[0], T1[1]) > 0.0)) return NAN;
  /* Re(T1 e^{i phi_r}) = |T1| cos(phi_r + arg T1): the hot spot is at
   * phi_r = -arg T1; the high spot at arg V (V is a position, not a
   * harmonic coefficient) */
  return wrap((dir >= 0 ? 1.0 : -1.0) * (-atan2(T1[1], T1[0]) - atan2(vib[1], vib[0])));
}

void tpjb_journal_morton_measure(const tpjb_journal_morton *m, const double *y,
                                 double *dT, double *phase) {
  double sf[2];
  tpjb_journal_thermal_surface(m->jt, y, m->s.Q1, m->s.H, sf);
  *dT = 2.0 * hypot(sf[0], sf[1]);
  *phase = tpjb_journal_hot_spot_phase(sf, m->s.vib, m->dir);
}

/* One film step at a sample (film_capacity, §9): BDF2 from the fields of
 * the two samples before (backward Euler while only one is known), the
 * flux of the solved field into f; the fields move on by one. */
static int film_step(tpjb_journal_morton *m, const tpjb_transient_sample *smp, double f[4],
                     int last_rev) {
  const double dt = smp->t - m->t_prev;
  tpjb_bearing_film_step fs;
  memset(&fs, 0, sizeof fs);
  for (int i = 0; i < m->np; i++) {
    /* TT6's form (thermal_bdf2.h): one backward-Euler step of dt_eff from
     * the effective old field Fe, or from Fa while one field is known;
     * the first slot (y_{n-2}) only says the fields are there */
    double *const y[5] = {m->Fb[i], m->Fb[i], m->Fa[i], m->Fn[i], m->Fe[i]};
    int bdf2;
    double w;
    fs.T_old[i] = tpjb__tt_step_old(y, m->fsz[i], m->hist, dt, m->dt_prev, &bdf2, &w, &fs.dt);
    fs.T_new[i] = m->Fn[i];
  }
  int st = tpjb_bearing_journal_flux_step(m->b, smp->angle, &fs, f, m->ctx);
  if (st < 0) return st;
  m->s.flux_solves++;
  for (int i = 0; i < m->np; i++) { /* Fb <- Fa <- Fn */
    double *tmp = m->Fb[i];
    m->Fb[i] = m->Fa[i];
    m->Fa[i] = m->Fn[i];
    m->Fn[i] = tmp;
  }
  m->hist = m->hist < 2 ? m->hist + 1 : 2;
  m->dt_prev = dt;
  m->t_prev = smp->t;
  m->s.film_closure = fmax(m->s.film_closure, fabs(fs.closure));
  if (last_rev) {
    m->bal[0] += fs.dissipation;
    m->bal[1] += fs.heat_out;
    m->bal[2] += fs.heat_journal;
    m->bal[3] += fs.heat_stored;
  }
  return 0;
}

/* A sample of the window: the samples of the last two revolutions (k
 * phases each, the window's end excluded: it repeats its start); with
 * the film's capacity every sample after the window's start steps the
 * film (film_substeps of them per phase interval) */
static int on_sample(const tpjb_transient_sample *smp, void *user) {
  tpjb_journal_morton *m = user;
  const int M = m->p.phases, sub = m->sub;
  const long kf = lround(smp->t / (m->period / (M * sub)));
  const long kfend = lround(m->t_end / (m->period / (M * sub)));
  const long k = kf / sub, kend = kfend / sub;
  const long r = (kend - 1 - k) / M; /* 0: the last revolution */
  const int phase_sample = kf % sub == 0;
  if (kf == kfend && smp->n == m->n_x) { /* the end state: the next window's start */
    memcpy(m->x_end, smp->x, sizeof(double) * (size_t)m->n_x);
    memcpy(m->v_end, smp->v, sizeof(double) * (size_t)m->n_x);
    m->have_end = 1;
  }
  const int counted = phase_sample && k < kend && kend - 1 - k < 2 * M;
  double f[4];
  int st = 0;
  if (m->p.film_capacity) {
    if (kf == 0) { /* the window's start: the film carried from the last one */
      m->t_prev = smp->t;
      return 0;
    }
    st = film_step(m, smp, f, counted && r == 0);
    if (st >= 0 && counted) {
      /* H: the conductance of the quasi-static film to a uniform, slow
       * change of the journal temperature (TT11, as without the film's
       * capacity). The stepped solve's own response is that of one step
       * (the film held at its old field), which grows as the step
       * shrinks: not the journal's n = 1 feedback (§9) */
      double fq[4];
      st = tpjb_bearing_journal_flux(m->b, smp->angle, fq, m->ctx);
      if (st >= 0) m->s.flux_solves++;
      f[3] = fq[3];
    }
  } else {
    if (!counted) return 0;
    st = tpjb_bearing_journal_flux(m->b, smp->angle, f, m->ctx);
    if (st >= 0) m->s.flux_solves++;
  }
  if (st < 0) {
    m->status = st;
    return 1;
  }
  if (!counted) return 0;
  for (int q = 0; q < 4; q++) m->acc[r][q] += f[q];
  m->nacc[r]++;
  if (r == 0) {
    const int ph = (int)((kend - 1 - k) % M);
    m->zbuf[2 * ph] = smp->film[0].journal[0];
    m->zbuf[2 * ph + 1] = smp->film[0].journal[1];
    m->zsum[0] += smp->film[0].journal[0];
    m->zsum[1] += smp->film[0].journal[1];
    /* the rotor-frame 1x vector: z e^{-i dir psi} */
    tpjb_journal_rotor_vector_add(smp->film[0].journal, m->dir, smp->angle, m->zv);
  }
  return 0;
}

/* The film fields of the pads (film_capacity): allocated at the first
 * window and started from the bearing's THD field (the static solve's, at
 * the window's start at rest); later windows carry them on. */
static int film_fields(tpjb_journal_morton *m, tpjb_bearing *b, tpjb_ctx *ctx) {
  const int np = tpjb_bearing_n_pads(b);
  if (np > TPJB_MAX_PADS) return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "rotating journal: pads");
  int fresh = np != m->np;
  for (int i = 0; i < np; i++) {
    size_t n = 0;
    if (!tpjb_bearing_film_temperature(b, i, &n) || n == 0)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "rotating journal: pad %d has no film field",
                        i + 1);
    fresh |= n != m->fsz[i] || !m->Fa[i];
  }
  if (!fresh) return 0;
  if (m->restored && m->np > 0)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "rotating journal: the restored film fields do not fit the "
                      "bearing's pads (another case's state)");
  m->np = 0;
  for (int i = 0; i < np; i++) {
    size_t n = 0;
    const double *T = tpjb_bearing_film_temperature(b, i, &n);
    free(m->Fa[i]);
    free(m->Fb[i]);
    free(m->Fn[i]);
    free(m->Fe[i]);
    m->Fa[i] = malloc(n * sizeof(double));
    m->Fb[i] = malloc(n * sizeof(double));
    m->Fn[i] = malloc(n * sizeof(double));
    m->Fe[i] = malloc(n * sizeof(double));
    m->fsz[i] = n;
    if (!m->Fa[i] || !m->Fb[i] || !m->Fn[i] || !m->Fe[i])
      return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "rotating journal: out of memory");
    memcpy(m->Fa[i], T, n * sizeof(double));
    memcpy(m->Fb[i], T, n * sizeof(double));
  }
  m->np = np;
  m->hist = 1; /* one field known: the first step is backward Euler */
  return 0;
}

int tpjb_journal_morton_step(void *user, tpjb_bearing *b, double t, double dt_eff,
                             const double *y_old, double *y_new, tpjb_ctx *ctx) {
  (void)t;
  tpjb_journal_morton *m = user;
  const int M = m->p.phases;
  /* the window at the step's speed: the bearing's, which the stepper set
   * to the profile's speed at the step's end (thermal_transient.md §4, §9) */
  int st = tpjb_journal_morton_set_speed(m, tpjb_bearing_case(b)->operating.speed, ctx);
  if (st < 0) return st;
  tpjb_system *S = tpjb_bearing_system(b);
  if (!S) return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "rotating journal: no bearing system");
  tpjb_transient *tr = NULL;
  st = tpjb_transient_create(S, NULL, &m->p.tp, ctx, &tr);
  if (st < 0) return st;
  const int n = tpjb_transient_n_state(tr);
  if (m->restored && m->x_end && m->n_x != n) {
    tpjb_transient_destroy(&tr);
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "rotating journal: a restored window state of %d values, the "
                      "bearing's window has %d (another case's state)",
                      m->n_x, n);
  }
  if (!m->x_end || m->n_x != n) {
    free(m->x_end);
    free(m->v_end);
    m->x_end = calloc((size_t)n, sizeof(double));
    m->v_end = calloc((size_t)n, sizeof(double));
    m->n_x = n;
    if (!m->x_end || !m->v_end) {
      tpjb_transient_destroy(&tr);
      return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "rotating journal: out of memory");
    }
    tpjb_transient_base_state(tr, m->x_end); /* at rest at the equilibrium */
  }
  if (m->p.film_capacity && (st = film_fields(m, b, ctx)) < 0) {
    tpjb_transient_destroy(&tr);
    return st;
  }
  memset(m->acc, 0, sizeof m->acc);
  memset(m->nacc, 0, sizeof m->nacc);
  memset(m->bal, 0, sizeof m->bal);
  m->s.film_closure = 0.0;
  m->zsum[0] = m->zsum[1] = m->zv[0] = m->zv[1] = 0.0;
  m->b = b;
  m->ctx = ctx;
  m->status = 0;
  m->have_end = 0;
  m->t_end = round(m->p.revolutions) * m->period;
  tpjb_transient_stats ts;
  /* the end state is taken from the sample at t_end (its shaft angle a
   * whole number of turns): the next window starts from it */
  st = tpjb_transient_integrate(tr, 0.0, m->x_end, m->v_end, m->t_end,
                                m->period / (M * m->sub), on_sample, m, &ts, ctx);
  if (st >= 0 && m->status < 0) st = m->status;
  m->s.mech_steps += ts.steps;
  tpjb_transient_destroy(&tr);
  if (st < 0) return st;
  if (m->nacc[0] != M || m->nacc[1] != M)
    return TPJB_ERROR(ctx, TPJB_ERR_INTERNAL,
                      "rotating journal: %d and %d samples in the window's last "
                      "revolutions (expected %d)",
                      m->nacc[0], m->nacc[1], M);
  m->s.windows++;
  m->restored = 0;
  tpjb_journal_morton_state *s = &m->s;
  s->Q0 = m->acc[0][0] / M;
  s->Q1[0] = m->acc[0][1] / M;
  s->Q1[1] = m->acc[0][2] / M;
  s->H = m->acc[0][3] / M;
  s->Q1_prev[0] = m->acc[1][1] / M;
  s->Q1_prev[1] = m->acc[1][2] / M;
  const double a1 = hypot(s->Q1[0], s->Q1[1]);
  s->window_error = a1 > 0.0 ? hypot(s->Q1[0] - s->Q1_prev[0], s->Q1[1] - s->Q1_prev[1]) / a1
                             : 0.0;
  s->film_dissipation = m->bal[0] / M;
  s->film_heat_out = m->bal[1] / M;
  s->film_heat_journal = m->bal[2] / M;
  s->film_heat_stored = m->bal[3] / M;
  s->vib[0] = m->zv[0] / M;
  s->vib[1] = m->zv[1] / M;
  s->orbit_amplitude = 0.0;
  for (int q = 0; q < M; q++)
    s->orbit_amplitude = fmax(s->orbit_amplitude,
                              hypot(m->zbuf[2 * q] - m->zsum[0] / M,
                                    m->zbuf[2 * q + 1] - m->zsum[1] / M));
  if ((st = tpjb_journal_thermal_step(m->jt, dt_eff, y_old, s->Q1, s->H, y_new, ctx)) < 0)
    return st;
  tpjb_journal_thermal_surface(m->jt, y_new, s->Q1, s->H, s->T1);
  tpjb_journal_morton_measure(m, y_new, &s->dT, &s->phase);
  return TPJB_SUCCESS;
}

int tpjb_journal_morton_steady(tpjb_journal_morton *m, double *dT, double *phase,
                               tpjb_ctx *ctx) {
  if (!m || !dT || !phase)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "rotating journal: NULL argument");
  int st = tpjb_journal_thermal_step(m->jt, INFINITY, NULL, m->s.Q1, m->s.H, m->ytmp, ctx);
  if (st < 0) return st;
  tpjb_journal_morton_measure(m, m->ytmp, dT, phase);
  return TPJB_SUCCESS;
}

/* ---- the carried state, for a checkpoint (thermal_transient.md §12) ---
 * Layout: version, cells, n_x, np, fsz[np], hist, dt_prev, t_prev, the
 * last state's 22 values (STATE_FIELDS), x_end[n_x], v_end[n_x], per pad
 * Fa[fsz], Fb[fsz] (the fields of the last two film samples; Fn and Fe
 * are the step's scratch). */
#define MORTON_STATE_VERSION 1.0
#define STATE_FIELDS(X)                                                                  \
  X(Q1[0]) X(Q1[1]) X(Q0) X(H) X(Q1_prev[0]) X(Q1_prev[1]) X(window_error) X(vib[0])       \
  X(vib[1]) X(orbit_amplitude) X(T1[0]) X(T1[1]) X(dT) X(phase) X(film_dissipation)       \
  X(film_heat_out) X(film_heat_journal) X(film_heat_stored) X(film_closure)

long tpjb_journal_morton_save(const tpjb_journal_morton *m, double *v, long cap) {
  if (!m) return 0;
  long n = 4 + m->np + 3 + 22 + 2 * (long)m->n_x;
  for (int i = 0; i < m->np; i++) n += 2 * (long)m->fsz[i];
  if (!v || cap < n) return n;
  long k = 0;
  v[k++] = MORTON_STATE_VERSION;
  v[k++] = m->nr;
  v[k++] = m->n_x;
  v[k++] = m->np;
  for (int i = 0; i < m->np; i++) v[k++] = (double)m->fsz[i];
  v[k++] = m->hist;
  v[k++] = m->dt_prev;
  v[k++] = m->t_prev;
#define PUT(f) v[k++] = m->s.f;
  STATE_FIELDS(PUT)
#undef PUT
  v[k++] = (double)m->s.windows;
  v[k++] = (double)m->s.mech_steps;
  v[k++] = (double)m->s.flux_solves;
  if (m->n_x > 0) {
    memcpy(v + k, m->x_end, sizeof(double) * (size_t)m->n_x);
    memcpy(v + k + m->n_x, m->v_end, sizeof(double) * (size_t)m->n_x);
    k += 2 * m->n_x;
  }
  for (int i = 0; i < m->np; i++) {
    memcpy(v + k, m->Fa[i], sizeof(double) * m->fsz[i]);
    memcpy(v + k + (long)m->fsz[i], m->Fb[i], sizeof(double) * m->fsz[i]);
    k += 2 * (long)m->fsz[i];
  }
  return k;
}

/* a count stored as a double: an integer in [lo, hi] */
static int count_of(double x, long lo, long hi, long *out) {
  if (!(x >= (double)lo && x <= (double)hi) || x != floor(x)) return -1;
  *out = (long)x;
  return 0;
}

long tpjb_journal_morton_restore(tpjb_journal_morton *m, const double *v, long n,
                                 tpjb_ctx *ctx) {
  if (!m || !v)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "rotating journal: NULL argument");
  long nr = 0, nx = 0, np = 0, hist = 0, fsz[TPJB_MAX_PADS] = {0};
  int bad = n < 4 || v[0] != MORTON_STATE_VERSION || count_of(v[1], 0, 100000, &nr) ||
            nr != m->nr || count_of(v[2], 0, 100000000L, &nx) ||
            count_of(v[3], 0, TPJB_MAX_PADS, &np) || n < 4 + np + 3 + 22;
  long need = 4 + np + 3 + 22 + 2 * nx;
  for (int i = 0; !bad && i < np; i++) {
    bad = count_of(v[4 + i], 1, 100000000L, &fsz[i]);
    need += 2 * fsz[i];
  }
  if (!bad) bad = n < need || count_of(v[4 + np], 0, 2, &hist);
  if (bad)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "rotating journal: a saved state of %ld values that does not fit "
                      "(%d cells)",
                      n, m->nr);
  /* the room first, then the values (a failed allocation leaves m as
   * created) */
  double *x = NULL, *xv = NULL, *F[2][TPJB_MAX_PADS] = {{0}}, *G[2][TPJB_MAX_PADS] = {{0}};
  int nomem = 0;
  if (nx > 0) {
    x = malloc(sizeof(double) * (size_t)nx);
    xv = malloc(sizeof(double) * (size_t)nx);
    nomem |= !x || !xv;
  }
  for (int i = 0; i < np; i++)
    for (int j = 0; j < 2; j++) {
      F[j][i] = malloc(sizeof(double) * (size_t)fsz[i]);
      G[j][i] = malloc(sizeof(double) * (size_t)fsz[i]);
      nomem |= !F[j][i] || !G[j][i];
    }
  if (nomem) {
    free(x);
    free(xv);
    for (int i = 0; i < np; i++)
      for (int j = 0; j < 2; j++) free(F[j][i]), free(G[j][i]);
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "rotating journal: out of memory");
  }
  free(m->x_end);
  free(m->v_end);
  for (int i = 0; i < TPJB_MAX_PADS; i++) {
    free(m->Fa[i]), free(m->Fb[i]), free(m->Fn[i]), free(m->Fe[i]);
    m->Fa[i] = m->Fb[i] = m->Fn[i] = m->Fe[i] = NULL;
    m->fsz[i] = 0;
  }
  long k = 4 + np;
  m->hist = (int)hist;
  k++;
  m->dt_prev = v[k++];
  m->t_prev = v[k++];
#define GET(f) m->s.f = v[k++];
  STATE_FIELDS(GET)
#undef GET
  m->s.windows = (long)v[k++];
  m->s.mech_steps = (long)v[k++];
  m->s.flux_solves = (long)v[k++];
  m->x_end = x;
  m->v_end = xv;
  m->n_x = (int)nx;
  if (nx > 0) {
    memcpy(x, v + k, sizeof(double) * (size_t)nx);
    memcpy(xv, v + k + nx, sizeof(double) * (size_t)nx);
    k += 2 * nx;
  }
  m->np = (int)np;
  for (int i = 0; i < np; i++) {
    m->fsz[i] = (size_t)fsz[i];
    m->Fa[i] = F[0][i];
    m->Fb[i] = F[1][i];
    m->Fn[i] = G[0][i];
    m->Fe[i] = G[1][i];
    memcpy(m->Fa[i], v + k, sizeof(double) * m->fsz[i]);
    memcpy(m->Fb[i], v + k + fsz[i], sizeof(double) * m->fsz[i]);
    k += 2 * fsz[i];
  }
  m->restored = 1;
  return k;
}
