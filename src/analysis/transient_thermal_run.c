/* tpjb analysis: `tpjb transient` of a bearing case with
 * transient.thermal (analysis.h, docs/theory/thermal_transient.md,
 * docs/user/output.md "Thermal transient"): the bearing from cold over
 * the duration (tpjb_thermal_transient_run) at the section's speed or
 * along its speed profile, each accepted step a row of the series. The
 * run goes in segments of transient.checkpoint_interval (§4 "Runs in
 * segments"): each segment starts a new bearing from the stepping state
 * of the last, which DIR/checkpoint holds with the series so far
 * (transient.h5 rewritten with it), so that --resume takes the same
 * steps; with the rotating journal each segment's first window starts
 * from the last window's state (its warm start, the film's fields and
 * counters: tpjb_journal_morton_save/_restore), which the checkpoint's
 * morton record holds (§9 "Segments and resume"). DIR/transient.h5
 * written whole at the end, the summary's thermal part and final
 * state. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tpjb/analysis.h"
#include "tpjb/journal_thermal.h"
#include "tpjb/transient.h"
#include "rotating_film.h"
#include "transient_sump.h"
#include "transient_thermal_common.h"

struct tpjb_analysis_transient_thermal {
  tpjb_case c;
  tpjb_io_transient t;
  tpjb_analysis_transient_request rq;
  tpjb_bearing *b;
  tpjb_journal_morton *jm; /* the rotating journal (NULL: lumped) */
  tpjb_io_transient_thermal_series s;
  tpjb_io_transient_thermal_doc th;
  tpjb_io_transient_state final;
  tpjb_io_transient_doc doc;
  double Cref;
  int status; /* of the series' growth */
  tpjb_ctx *ctx;
  /* segments and checkpoints */
  tpjb_thermal_transient_state cur;   /* the stepping state at a segment's end */
  tpjb_io_transient_thermal_checkpoint ck;
  double interval, t_next;            /* s: segment length, next segment end */
  int seg_end;                        /* the last run ended a segment */
  long ck_rows;                       /* rows at the last checkpoint */
  double ck_t;                        /* s, its time */
  long windows, mech_steps;           /* the rotating journal's so far */
  /* the oil tank (transient.thermal.sump, §13) */
  tpjb_sump_params sump;
  tpjb_io_transient_sump_series ss;
  tpjb_io_transient_sump_doc sd;
};

const tpjb_io_transient_doc *
tpjb_analysis_transient_thermal_doc(const tpjb_analysis_transient_thermal *a) {
  return a ? &a->doc : NULL;
}

const tpjb_io_transient_thermal_series *
tpjb_analysis_transient_thermal_series(const tpjb_analysis_transient_thermal *a) {
  return a ? &a->s : NULL;
}

void tpjb_analysis_transient_thermal_destroy(tpjb_analysis_transient_thermal **ap) {
  if (!ap || !*ap) return;
  tpjb_journal_morton_destroy(&(*ap)->jm);
  tpjb_bearing_destroy(&(*ap)->b);
  tpjb_io_transient_thermal_series_free(&(*ap)->s);
  tpjb_io_transient_sump_series_free(&(*ap)->ss);
  tpjb_thermal_transient_state_free(&(*ap)->cur);
  free((*ap)->ck.y);
  free((*ap)->ck.loop);
  free((*ap)->ck.loop_series);
  free(*ap);
  *ap = NULL;
}

static int on_step(const tpjb_thermal_transient_sample *smp, void *user) {
  tpjb_analysis_transient_thermal *a = user;
  tpjb_io_transient_thermal_series *s = &a->s;
  if ((a->status = tpjb_io_transient_thermal_series_grow(s, a->ctx)) < 0) return 1;
  const long k = s->n;
  const tpjb_bearing_result *r = smp->res;
  const double Ts = tpjb_operating_supply_temperature(&a->c.operating);
  if (a->jm) { /* the rotating journal (thermal_transient.md §8) */
    const tpjb_journal_morton_state *ms = tpjb_journal_morton_last(a->jm);
    double dT = 0.0, ph = NAN;
    if (smp->extra) tpjb_journal_morton_measure(a->jm, smp->extra, &dT, &ph);
    s->journal_dT[k] = dT;
    s->journal_phase[k] = ph;
    s->window_error[k] = smp->extra ? ms->window_error : NAN;
    /* the rotor-frame vectors: the high spot at arg V, the hot spot at
     * arg V + d phase (= -arg T1(R), thermal_transient.md §8) */
    const double d = a->c.operating.direction >= 0 ? 1.0 : -1.0;
    const double hot = atan2(ms->vib[1], ms->vib[0]) + d * (isfinite(ph) ? ph : 0.0);
    s->orbit_1x[2 * k] = smp->extra ? ms->vib[0] : 0.0;
    s->orbit_1x[2 * k + 1] = smp->extra ? ms->vib[1] : 0.0;
    s->hot_spot[2 * k] = isfinite(ph) ? dT * cos(hot) : 0.0;
    s->hot_spot[2 * k + 1] = isfinite(ph) ? dT * sin(hot) : 0.0;
    a->th.journal_dT = dT;
    a->th.journal_phase = ph;
    a->th.window_error = ms->window_error;
    a->th.orbit_amplitude = ms->orbit_amplitude;
  }
  if (a->s.sump && (a->status = tpjb__sump_row(&a->ss, &a->sd, smp, a->ctx)) < 0) return 1;
  tpjb__thermal_row(s, &a->th, &a->final, smp, smp->speed,
                    a->c.model.level == TPJB_LEVEL_TEHD, Ts);
  if (a->rq.progress) a->rq.progress(a->rq.user, smp->t, a->t.duration);
  if (!r && a->rq.dir) { /* the cold start: a checkpoint to resume from */
    a->ck.n_hist = -1;
    a->ck.ny = 0;
    a->ck.t = 0.0;
    a->ck.n_loop = 0; /* the rotating journal's record: no window yet */
    if ((a->status = tpjb_io_transient_thermal_checkpoint_write(a->rq.dir, &a->ck, s,
                                                                a->ctx)) < 0)
      return 1;
    a->ck_rows = s->n;
  }
  if (a->rq.stop && *a->rq.stop) return 1;
  /* a segment's end (not at the end of the run) */
  if (r && smp->t >= a->t_next * (1.0 - 1e-12) &&
      smp->t < a->t.duration * (1.0 - 1e-12)) {
    a->seg_end = 1;
    return 1;
  }
  return 0;
}

/* The hash of what a run computes: the case as read and the section's
 * keys the thermal run takes. */
static void case_hash(const tpjb_case *c, const tpjb_io_transient *t, char out[17],
                      tpjb_ctx *ctx) {
  unsigned long long h = TPJB_IO_HASH_START;
  char *js = tpjb_io_case_json(c, ctx);
  if (js) h = tpjb_io_hash(h, js, strlen(js));
  free(js);
  h = tpjb__thermal_hash_section(h, t);
  snprintf(out, 17, "%016llx", h);
}

/* The window state a->ck.loop on the journal a->jm, the whole of it. */
static int window_restore(tpjb_analysis_transient_thermal *a, tpjb_ctx *ctx) {
  const long got = tpjb_journal_morton_restore(a->jm, a->ck.loop, a->ck.n_loop, ctx);
  if (got < 0) return (int)got;
  if (got != a->ck.n_loop)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "rotating journal: a saved state of %ld values, %ld of them its "
                      "window's",
                      a->ck.n_loop, got);
  return TPJB_SUCCESS;
}

/* A segment's bearing (and rotating journal) at the speed of time t0. */
static int build(tpjb_analysis_transient_thermal *a, double t0,
                 tpjb_thermal_transient_params *p, tpjb_ctx *ctx) {
  const tpjb_io_transient_thermal *th = &a->t.thermal;
  a->c.operating.speed = tpjb_io_transient_speed_at(&a->t, t0);
  int st = tpjb_bearing_create(&a->c, ctx, &a->b);
  if (st < 0) return st;
  if (th->rotating.on) { /* the journal's n = 1 in the rotor frame (§8-§9) */
    tpjb_journal_morton_params mp;
    tpjb_journal_morton_params_default(&mp);
    mp.tp.journal_unbalance = th->rotating.unbalance;
    mp.tp.journal_unbalance_phase = th->rotating.unbalance_phase;
    if (th->rotating.revolutions > 0) mp.revolutions = th->rotating.revolutions;
    if (th->rotating.phases > 0) mp.phases = th->rotating.phases;
    if (th->rotating.cells > 0) mp.cells = th->rotating.cells;
    tpjb__rotating_film_params(&th->rotating, &mp);
    if ((st = tpjb_journal_morton_create(a->b, &mp, ctx, &a->jm)) < 0) return st;
    /* the last segment's window state (in memory, or the checkpoint's):
     * the segment's first window goes on from it (§9 "Segments and
     * resume"); none at the cold start or from an older checkpoint */
    if (a->ck.n_loop > 0 && (st = window_restore(a, ctx)) < 0) return st;
    p->n_extra = tpjb_journal_morton_n_state(a->jm);
    p->extra_step = tpjb_journal_morton_step;
    p->extra_user = a->jm;
  }
  return TPJB_SUCCESS;
}

/* The rotating journal's window state at a segment's end into
 * a->ck.loop (the checkpoint's morton record, the next segment's start). */
static int window_save(tpjb_analysis_transient_thermal *a, tpjb_ctx *ctx) {
  const long n = tpjb_journal_morton_save(a->jm, NULL, 0);
  double *q = realloc(a->ck.loop, sizeof(double) * ((size_t)n + 1));
  if (!q) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "thermal transient: out of memory");
  a->ck.loop = q;
  a->ck.n_loop = tpjb_journal_morton_save(a->jm, q, n);
  return TPJB_SUCCESS;
}

/* The stepping state between the run (a->cur, the rotating journal's
 * counts, the largest heat-balance residual) and the checkpoint a->ck:
 * into the checkpoint (to_ck), else from it. */
static int state_copy(tpjb_analysis_transient_thermal *a, int to_ck, tpjb_ctx *ctx) {
  tpjb_io_transient_thermal_checkpoint *k = &a->ck;
  tpjb_thermal_transient_state *c = &a->cur;
  const long ny = to_ck ? c->ny : k->ny;
  double **dst = to_ck ? &k->y : &c->y;
  const double *src = to_ck ? c->y : k->y;
  double *y = realloc(*dst, sizeof(double) * 3 * (size_t)ny);
  if (!y) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "thermal transient: out of memory");
  *dst = y;
  memcpy(y, src, sizeof(double) * 3 * (size_t)ny);
#define MOVE(run_field, ck_field)                                                        \
  do {                                                                                   \
    if (to_ck) k->ck_field = run_field;                                                  \
    else run_field = k->ck_field;                                                        \
  } while (0)
  MOVE(c->ny, ny);
  MOVE(c->t, t);
  MOVE(c->dt, dt);
  MOVE(c->h1, h1);
  MOVE(c->h2, h2);
  MOVE(c->n_hist, n_hist);
  MOVE(c->steps, steps);
  MOVE(c->rejected, rejected);
  MOVE(c->static_iterations, static_iterations);
  MOVE(c->dt_min, dt_min);
  MOVE(c->dt_max_used, dt_max);
  MOVE(a->windows, windows);
  MOVE(a->mech_steps, mech_steps);
  MOVE(a->th.balance, balance);
#undef MOVE
  return TPJB_SUCCESS;
}

/* DIR/checkpoint at the segment's end (the state a->cur, the series so
 * far) and transient.h5 with the same rows. */
static int checkpoint(tpjb_analysis_transient_thermal *a, tpjb_ctx *ctx) {
  const tpjb_thermal_transient_state *c = &a->cur;
  int st = state_copy(a, 1, ctx);
  if (st < 0) return st;
  st = tpjb_io_transient_thermal_checkpoint_write(a->rq.dir, &a->ck, &a->s, ctx);
  if (st < 0) return st;
  if ((st = tpjb_io_write_transient_thermal_h5(a->rq.dir, &a->s, ctx)) < 0) return st;
  a->ck_rows = a->s.n;
  a->ck_t = c->t;
  return TPJB_SUCCESS;
}

/* --resume: the checkpoint's state and series (a cold start's: none). */
static int resume(tpjb_analysis_transient_thermal *a, int *have_state, tpjb_ctx *ctx) {
  char hash[17];
  memcpy(hash, a->ck.case_hash, sizeof hash); /* this run's */
  tpjb_io_transient_thermal_checkpoint *k = &a->ck;
  /* the rotating journal's record (width 0: its series are the series'
   * columns); a checkpoint from before it is read without it */
  k->has_loop = k->loop_optional = a->jm != NULL;
  k->loop_width = 0;
  int st = tpjb_io_transient_thermal_checkpoint_read(a->rq.dir, k, &a->s, ctx);
  if (st < 0) return st;
  if (strcmp(k->case_hash, hash))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s/checkpoint: written for another case or transient section "
                      "(hash %s, this run %s): run it without --resume",
                      a->rq.dir, k->case_hash, hash);
  a->ck_rows = a->s.n;
  a->ck_t = k->t;
  if (k->n_hist < 0) { /* the cold start: from the beginning */
    a->s.n = 0;
    a->ss.n = 0;
    k->n_loop = 0;
    *have_state = 0;
    return TPJB_SUCCESS;
  }
  if ((st = state_copy(a, 0, ctx)) < 0) return st;
  if (a->jm && k->has_loop && !(k->n_loop > 0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s/checkpoint: a stepping state without the rotating journal's "
                      "window state (an empty morton record): run it without --resume",
                      a->rq.dir);
  /* the window state checked against this case's journal (the segment's
   * journal restores it again) */
  if (a->jm && k->n_loop > 0 && window_restore(a, ctx) < 0) {
    char why[256];
    snprintf(why, sizeof why, "%s", tpjb_ctx_message(ctx));
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s/checkpoint: the rotating journal's window state does not fit "
                      "this case (%s): run it without --resume",
                      a->rq.dir, why);
  }
  *have_state = 1;
  return TPJB_SUCCESS;
}

int tpjb_analysis_transient_thermal_run(const tpjb_case *c, const tpjb_io_transient *t,
                                        const tpjb_analysis_transient_request *rq,
                                        tpjb_analysis_transient_thermal **out,
                                        tpjb_ctx *ctx) {
  *out = NULL;
  if (!c || !t || !rq)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient: NULL argument");
  if (rq->resume && !rq->dir)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient.thermal: --resume needs the run's folder");
  if (c->model.level < TPJB_LEVEL_THD)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient.thermal: needs model.level thd or tehd (the case "
                      "has hd: no thermal state)");
  tpjb_analysis_transient_thermal *a = calloc(1, sizeof *a);
  if (!a) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "transient: out of memory");
  *out = a;
  a->c = *c;
  a->t = *t;
  a->rq = *rq;
  a->ctx = ctx;
  const double wall0 = tpjb_wall_time();
  const tpjb_io_transient_thermal *th = &t->thermal;
  a->interval = tpjb__thermal_interval(t); /* the segments */
  case_hash(&a->c, &a->t, a->ck.case_hash, ctx);
  tpjb_thermal_transient_params p;
  tpjb__thermal_params_of(t, &p);
  if (th->journal_length > 0)
    p.journal_capacity = tpjb__thermal_journal_capacity(&a->c, th->journal_length);
  if (t->n_speed >= 2) { /* the speed profile (§4) */
    p.n_speed = t->n_speed;
    p.speed_t = a->t.speed_t;
    p.speed_w = a->t.speed;
  }
  int st = 0;
  if (th->sump.on) { /* the oil tank (§13) */
    if ((st = tpjb__sump_setup(&th->sump, &a->c, &a->sump, &a->sd, ctx)) < 0) return st;
    p.sump = &a->sump;
    a->s.sump = &a->ss;
  }
  st = build(a, 0.0, &p, ctx);
  if (st < 0) return st;
  a->s.n_pads = tpjb_bearing_n_pads(a->b);
  if (th->rotating.on) a->s.rotating = a->th.rotating = 1;
  int have_state = 0;
  if (rq->resume && (st = resume(a, &have_state, ctx)) < 0) return st;
  a->ck.has_loop = a->jm != NULL; /* its record in every checkpoint of this run */
  a->ck.loop_width = 0;
  double t0 = have_state ? a->cur.t : 0.0;
  if (t0 > 0.0) { /* the segment's bearing as the uninterrupted run built it */
    tpjb_journal_morton_destroy(&a->jm);
    tpjb_bearing_destroy(&a->b);
  }
  a->t_next = t0 + a->interval;
  tpjb_thermal_transient_stats ts;
  memset(&ts, 0, sizeof ts);
  for (;;) { /* the segments */
    if (!a->b && (st = build(a, t0, &p, ctx)) < 0) break;
    /* the counts of the windows before the journal's own (restored) ones */
    const tpjb_journal_morton_state *ms = tpjb_journal_morton_last(a->jm);
    const long w0 = ms ? a->windows - ms->windows : 0;
    const long m0 = ms ? a->mech_steps - ms->mech_steps : 0;
    p.start = have_state ? &a->cur : NULL;
    p.end = &a->cur;
    a->seg_end = 0;
    st = tpjb_thermal_transient_run(a->b, &p, on_step, a, &ts, ctx);
    if (ms) {
      a->windows = w0 + ms->windows;
      a->mech_steps = m0 + ms->mech_steps;
    }
    if (st < 0 || a->status < 0 || !a->seg_end) break;
    have_state = 1;
    if (a->jm && (st = window_save(a, ctx)) < 0) break;
    if (rq->dir && (st = checkpoint(a, ctx)) < 0) break;
    t0 = a->cur.t;
    a->t_next = t0 + a->interval;
    tpjb_journal_morton_destroy(&a->jm);
    tpjb_bearing_destroy(&a->b);
  }
  const int stopped = st >= 0 && rq->stop && *rq->stop && a->s.n > 0 &&
                      a->s.time[a->s.n - 1] < t->duration * (1.0 - 1e-12);
  a->th.windows = a->windows;
  a->th.mech_steps = a->mech_steps;
  if (stopped && rq->dir && a->jm && a->ck_rows > 1 && a->ck.n_loop > 0) {
    /* the files stay at the checkpoint: the journal's end values its
     * state's there (the last window's), as the rows' */
    int sr = window_restore(a, ctx);
    if (sr < 0 && st >= 0) st = sr;
    const tpjb_journal_morton_state *ms = tpjb_journal_morton_last(a->jm);
    a->th.journal_dT = ms->dT;
    a->th.journal_phase = ms->phase;
    a->th.window_error = ms->window_error;
    a->th.orbit_amplitude = ms->orbit_amplitude;
    a->th.windows = a->ck.windows;
    a->th.mech_steps = a->ck.mech_steps;
  }
  if (a->jm && a->b && st >= 0 && !stopped &&
      tpjb_journal_morton_last(a->jm)->windows > 0) /* the frequency-domain
                                                        estimate at the end (§9) */
    st = tpjb_journal_morton_steady(a->jm, &a->th.journal_dT_fd, &a->th.journal_phase_fd,
                                    ctx);
  if (a->status < 0) st = a->status;
  /* stopped: the files stay at the last checkpoint (its rows) */
  if (stopped && rq->dir && a->ck_rows > 0) a->s.n = a->ck_rows;
  if (a->ss.n > a->s.n) a->ss.n = a->s.n;
  if (a->s.sump) tpjb_io_transient_sump_doc_of(&a->sd, &a->ss, a->s.time);
  /* the settle time: from it on T_max stays within 0.1 K of its end */
  tpjb_io_transient_thermal_doc *d = &a->th;
  tpjb__thermal_doc_steps(d, &ts, p.tol, &a->s);
  d->journal_capacity = ts.journal_capacity;
  d->pad_capacity = ts.pad_capacity;
  d->n_pads = a->s.n_pads;
  if (rq->dir && a->s.n > 0) {
    int so = tpjb_io_write_transient_thermal_h5(rq->dir, &a->s, ctx);
    if (so < 0 && st >= 0) st = so;
  }
  tpjb_io_transient_doc *doc = &a->doc;
  doc->c = &a->c;
  doc->t = &a->t;
  doc->simulated = a->s.n > 0 ? a->s.time[a->s.n - 1] : 0.0;
  doc->wall = tpjb_wall_time() - wall0;
  doc->steps = ts.steps;
  doc->rejected = ts.rejected;
  doc->residuals = ts.static_iterations;
  doc->samples = a->s.n;
  doc->segments = 1;
  doc->resumed = rq->resume;
  doc->stopped = stopped;
  doc->final = a->s.n > 1 ? &a->final : NULL;
  doc->thermal = &a->th;
  doc->sump = a->s.sump ? &a->sd : NULL;
  return st;
}
