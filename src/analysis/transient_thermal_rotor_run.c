/* tpjb analysis: `tpjb transient` of a rotor case with transient.thermal
 * (analysis.h, docs/theory/thermal_transient.md §11, docs/user/output.md
 * "Thermal transient"): every tpjb bearing of the rotor from cold, their
 * thermal states stepped together (tpjb_thermal_set_run: one step size,
 * one error control), each step's static solves the rotor's quasi-static
 * equilibrium with the bearings' current THD/TEHD solutions
 * (tpjb_rotor_set_speed: the loads of R16 on two supports, the coupled
 * static solution R17 on more). Each accepted step a row of every
 * bearing's series, DIR/transient.h5 written whole at the end
 * (/bearings/<name>/...), the summary's final state and thermal keys per
 * bearing. At the section's speed or along its profile (each step's
 * rotor and bearings at the speed of its end, the steps on the corners);
 * in segments of transient.checkpoint_interval as the bearing case's
 * run (§4 "Runs in segments"): each segment a new rotor from the
 * stepping state of all bearings, which DIR/checkpoint holds with every
 * bearing's series, so that --resume takes the same steps. With the
 * rotating journals (§12) each segment also a new Morton loop on the new
 * rotor, restored from the loop's state at the last segment's end
 * (tpjb__morton_loop_save, the checkpoint's morton record with the
 * loop's series), the path of --resume. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tpjb/analysis.h"
#include "tpjb/transient.h"
#include "transient_sump.h"
#include "morton_loop.h"
#include "transient_thermal_common.h"

#define MAXB TPJB_THERMAL_SET_MAX
_Static_assert(TPJB_IO_THERMAL_PARTS == TPJB_THERMAL_SET_MAX,
               "a checkpoint holds every bearing of a set");

struct tpjb_analysis_transient_thermal_rotor {
  tpjb_io_rotor_case *rc;
  tpjb_case c; /* the summary's name and model (the first bearing's) */
  tpjb_io_transient t;
  tpjb_analysis_transient_request rq;
  tpjb_rotor *r;
  double speed; /* rad/s */
  int nb;
  int support[MAXB];
  tpjb_bearing *b[MAXB]; /* the rotor's (borrowed) */
  char names[MAXB][32];
  tpjb_io_transient_thermal_series s[MAXB];
  tpjb_io_transient_thermal_doc th[MAXB];
  tpjb_io_transient_state final[MAXB];
  tpjb_rotor_static_result st; /* the last step's */
  tpjb_io_transient_doc doc;
  tpjb_io_transient_layout lay; /* the bearings' names (the plots) */
  int status; /* of the series' growth */
  tpjb_ctx *ctx;
  /* segments and checkpoints */
  tpjb_thermal_transient_state cur; /* the stepping state at a segment's end */
  tpjb_io_transient_thermal_checkpoint ck;
  double interval, t_next; /* s: segment length, next segment end */
  int seg_end;             /* the last run ended a segment */
  long ck_rows;            /* rows at the last checkpoint */
  /* the oil tank shared by the bearings (transient.thermal.sump, §13) */
  tpjb_sump_params sump;
  tpjb_io_transient_sump_series ss;
  tpjb_io_transient_sump_doc sd;
  int has_sump;
  /* the rotating journals and the loop in time (thermal_transient.md §12) */
  tpjb__morton_loop *loop;
  long cap;                       /* rows of the arrays below */
  double *bow[MAXB], *Tv[MAXB];   /* time x 2: kg m, rad; T~ (K) */
  double *resp;                   /* time x n_resp, m */
  double resp_at[TPJB_IO_ROTOR_MAX_RESPONSE];
  tpjb_io_transient_morton morton;
};
typedef struct tpjb_analysis_transient_thermal_rotor run;

const tpjb_io_transient_doc *
tpjb_analysis_transient_thermal_rotor_doc(const tpjb_analysis_transient_thermal_rotor *a) {
  return a ? &a->doc : NULL;
}

const tpjb_io_transient_thermal_series *
tpjb_analysis_transient_thermal_rotor_series(const tpjb_analysis_transient_thermal_rotor *a,
                                             int bearing) {
  return a && bearing >= 0 && bearing < a->nb ? &a->s[bearing] : NULL;
}

const tpjb_rotor_static_result *
tpjb_analysis_transient_thermal_rotor_static(const tpjb_analysis_transient_thermal_rotor *a) {
  return a ? &a->st : NULL;
}

void tpjb_analysis_transient_thermal_rotor_destroy(tpjb_analysis_transient_thermal_rotor **ap) {
  if (!ap || !*ap) return;
  run *a = *ap;
  for (int i = 0; i < MAXB; i++) tpjb_io_transient_thermal_series_free(&a->s[i]);
  tpjb_io_transient_sump_series_free(&a->ss);
  for (int i = 0; i < MAXB; i++) {
    free(a->bow[i]);
    free(a->Tv[i]);
  }
  free(a->resp);
  free(a->ck.loop);
  free(a->ck.loop_series);
  tpjb__morton_loop_destroy(&a->loop);
  tpjb_rotor_destroy(&a->r);
  tpjb_thermal_transient_state_free(&a->cur);
  free(a->ck.y);
  free(a->rc);
  free(a);
  *ap = NULL;
}

/* The step's solves: the rotor's static solution with its bearings (each
 * bearing's solve is its implicit thermal step, set by the stepper). */
static int solve_rotor(void *user, int n, tpjb_bearing *const *b,
                       tpjb_bearing_result *const *res, tpjb_ctx *ctx) {
  run *a = user;
  /* along a profile the stepper has set every bearing's speed to the
   * step's */
  if (a->t.n_speed >= 2) a->speed = tpjb_bearing_case(b[0])->operating.speed;
  int st = tpjb_rotor_set_speed(a->r, a->speed, ctx);
  for (int i = 0; i < n; i++) { /* the results also of a failed step */
    const tpjb_bearing_result *br = tpjb_rotor_bearing_result(a->r, a->support[i]);
    if (br) memcpy(res[i], br, sizeof *res[i]);
  }
  if (st >= 0) {
    const tpjb_rotor_static_result *sr = tpjb_rotor_static_last(a->r);
    if (sr) a->st = *sr;
  }
  return st;
}

/* Bearing i's row of the series from its sample, its final state with
 * the supply plant's (the journal relative to its pedestal). */
static void row(run *a, int i, const tpjb_thermal_transient_sample *smp) {
  const tpjb_case *bc = tpjb_bearing_case(a->b[i]);
  const double w = a->t.n_speed >= 2 ? smp->speed : a->speed;
  tpjb__thermal_row(&a->s[i], &a->th[i], &a->final[i], smp, w,
                    bc->model.level == TPJB_LEVEL_TEHD,
                    tpjb_operating_supply_temperature(&bc->operating));
  if (smp->res) a->final[i].supply = smp->res->supply; /* n = 0 without a plant */
}

/* The loop's arrays as long as the series' (grown with them, doubling). */
static int loop_room(run *a) {
  if (a->s[0].cap <= a->cap) return 0;
  const long cap = a->s[0].cap;
  const int nr = a->morton.n_response > 0 ? a->morton.n_response : 1;
  double *q = realloc(a->resp, sizeof(double) * (size_t)cap * (size_t)nr);
  if (!q) return TPJB_ERROR(a->ctx, TPJB_ERR_NOMEM, "transient: out of memory");
  a->resp = q;
  for (int i = 0; i < a->nb; i++) {
    double **pp[2] = {&a->bow[i], &a->Tv[i]};
    for (int j = 0; j < 2; j++) {
      q = realloc(*pp[j], sizeof(double) * 2 * (size_t)cap);
      if (!q) return TPJB_ERROR(a->ctx, TPJB_ERR_NOMEM, "transient: out of memory");
      *pp[j] = q;
    }
    a->s[i].bow_unbalance = a->bow[i];
  }
  a->s[0].response_1x = a->resp;
  a->cap = cap;
  return 0;
}

/* The loop's series of the checkpoint (its morton record): per row each
 * bearing's bow (kg m, rad) and T~ (K), then the rotor's 1x amplitudes;
 * into a->ck (to_ck) for the series' rows, else back from it. */
static int loop_width(const run *a) { return 4 * a->nb + a->morton.n_response; }
static int loop_series_copy(run *a, int to_ck) {
  const long rows = a->s[0].n;
  const int w = loop_width(a), nr = a->morton.n_response;
  if (to_ck) {
    double *q = realloc(a->ck.loop_series, sizeof(double) * ((size_t)rows * (size_t)w + 1));
    if (!q) return TPJB_ERROR(a->ctx, TPJB_ERR_NOMEM, "transient: out of memory");
    a->ck.loop_series = q;
  } else {
    int st = loop_room(a);
    if (st < 0) return st;
  }
  for (long k = 0; k < rows; k++) {
    double *v = a->ck.loop_series + k * w;
    for (int i = 0; i < a->nb; i++) {
      double *x[4] = {&a->bow[i][2 * k], &a->bow[i][2 * k + 1], &a->Tv[i][2 * k],
                      &a->Tv[i][2 * k + 1]};
      for (int j = 0; j < 4; j++) {
        if (to_ck) v[4 * i + j] = *x[j];
        else *x[j] = v[4 * i + j];
      }
    }
    for (int j = 0; j < nr; j++) {
      if (to_ck) v[4 * a->nb + j] = a->resp[k * nr + j];
      else a->resp[k * nr + j] = v[4 * a->nb + j];
    }
  }
  a->ck.has_loop = 1;
  a->ck.loop_width = w;
  return 0;
}

/* The loop's state between steps into a->ck.loop (a segment's end). */
static int loop_save(run *a) {
  const long n = tpjb__morton_loop_save(a->loop, NULL, 0);
  double *q = realloc(a->ck.loop, sizeof(double) * ((size_t)n + 1));
  if (!q) return TPJB_ERROR(a->ctx, TPJB_ERR_NOMEM, "transient: out of memory");
  a->ck.loop = q;
  a->ck.n_loop = tpjb__morton_loop_save(a->loop, q, n);
  return 0;
}

/* The loop on the run's (current) rotor, its state a->ck.loop when
 * there is one (a segment's start; the cold start: a new loop). */
static int loop_build(run *a, tpjb_thermal_transient_params *p) {
  tpjb__morton_loop_destroy(&a->loop);
  const tpjb_io_rotor_analysis *an = &a->rc->analysis;
  int st = tpjb__morton_loop_create(a->r, a->nb, a->support, &an->morton,
                                    &a->t.thermal.rotating, a->morton.feedback,
                                    a->morton.n_response, a->resp_at, a->ctx, &a->loop);
  if (st < 0) return st;
  p->extra_user = a->loop;
  if (a->ck.n_loop > 0) st = tpjb__morton_loop_restore(a->loop, a->ck.loop, a->ck.n_loop, a->ctx);
  return st;
}

/* The loop's row k (thermal_transient.md §12): each bearing's dT, phase,
 * window, bow and T~, the rotor's 1x amplitude (zero at the cold start). */
static int loop_row(run *a, int n, const tpjb_thermal_transient_sample *smp) {
  const long k = a->s[0].n;
  int st = loop_room(a);
  if (st < 0) return st;
  const tpjb__morton_loop_out *lo = tpjb__morton_loop_last(a->loop);
  const int on = smp[0].extra != NULL, d = tpjb_rotor_get_params(a->r)->direction >= 0 ? 1 : -1;
  for (int i = 0; i < n; i++) {
    tpjb_io_transient_thermal_series *s = &a->s[i];
    const tpjb_journal_morton_state *ms = tpjb__morton_loop_window(a->loop, i);
    const double dT = on ? lo->dT[i] : 0.0, ph = on ? lo->phase[i] : NAN;
    s->journal_dT[k] = dT;
    s->journal_phase[k] = ph;
    s->window_error[k] = on ? ms->window_error : NAN;
    /* the rotor-frame vectors as on a bearing case (§9) */
    const double hot = atan2(ms->vib[1], ms->vib[0]) + d * (isfinite(ph) ? ph : 0.0);
    s->orbit_1x[2 * k] = on ? ms->vib[0] : 0.0;
    s->orbit_1x[2 * k + 1] = on ? ms->vib[1] : 0.0;
    s->hot_spot[2 * k] = isfinite(ph) ? dT * cos(hot) : 0.0;
    s->hot_spot[2 * k + 1] = isfinite(ph) ? dT * sin(hot) : 0.0;
    a->bow[i][2 * k] = on ? lo->bow[i] : 0.0;
    a->bow[i][2 * k + 1] = on ? lo->bow_phase[i] : 0.0;
    a->Tv[i][2 * k] = on ? lo->T[i][0] : 0.0;
    a->Tv[i][2 * k + 1] = on ? lo->T[i][1] : 0.0;
    a->th[i].journal_dT = dT;
    a->th[i].journal_phase = ph;
    a->th[i].window_error = ms->window_error;
    a->th[i].orbit_amplitude = ms->orbit_amplitude;
  }
  for (int j = 0; j < a->morton.n_response; j++)
    a->resp[k * a->morton.n_response + j] = on ? lo->resp[j] : 0.0;
  return 0;
}

static int on_step(int n, const tpjb_thermal_transient_sample *smp, void *user) {
  run *a = user;
  for (int i = 0; i < n; i++)
    if ((a->status = tpjb_io_transient_thermal_series_grow(&a->s[i], a->ctx)) < 0) return 1;
  if (a->has_sump && (a->status = tpjb__sump_row(&a->ss, &a->sd, &smp[0], a->ctx)) < 0)
    return 1;
  if (a->loop && (a->status = loop_row(a, n, smp)) < 0) return 1;
  for (int i = 0; i < n; i++) row(a, i, &smp[i]);
  if (a->rq.progress) a->rq.progress(a->rq.user, smp[0].t, a->t.duration);
  if (!smp[0].res && a->rq.dir) { /* the cold start: a checkpoint to resume from */
    a->ck.n_hist = -1;
    a->ck.ny = 0;
    a->ck.t = 0.0;
    a->ck.n_parts = n;
    for (int i = 0; i < n; i++) a->ck.part_ny[i] = 0, a->ck.part_balance[i] = 0.0;
    a->ck.n_loop = 0; /* the loop's record: its one row, no state */
    if (a->loop && (a->status = loop_series_copy(a, 1)) < 0) return 1;
    if ((a->status = tpjb_io_transient_thermal_checkpoint_write(a->rq.dir, &a->ck, &a->s[0],
                                                                a->ctx)) < 0)
      return 1;
    a->ck_rows = a->s[0].n;
  }
  if (a->rq.stop && *a->rq.stop) return 1;
  /* a segment's end (not at the end of the run) */
  if (smp[0].res && smp[0].t >= a->t_next * (1.0 - 1e-12) &&
      smp[0].t < a->t.duration * (1.0 - 1e-12)) {
    a->seg_end = 1;
    return 1;
  }
  return 0;
}

/* The hash of what a run computes: every tpjb bearing's case as read,
 * the supports, the rotor's matrices, the section's thermal keys. */
static void case_hash(run *a, char out[17]) {
  unsigned long long h = TPJB_IO_HASH_START;
  const tpjb_rotor_params *p = &a->rc->rotor;
  char buf[128];
  for (int s = 0; s < p->n_supports; s++) {
    if (p->supports[s].kind == TPJB_SUPPORT_BEARING) {
      char *js = tpjb_io_case_json(&p->supports[s].bearing, a->ctx);
      if (js) h = tpjb_io_hash(h, js, strlen(js));
      free(js);
    }
    int n = snprintf(buf, sizeof buf, "%d %a", (int)p->supports[s].kind, p->supports[s].at);
    h = tpjb_io_hash(h, buf, (size_t)n);
  }
  const double *tm = tpjb_rotor_matrix(a->r, TPJB_ROTOR_M);
  const double *tk = tpjb_rotor_matrix(a->r, TPJB_ROTOR_K);
  const int nd = tpjb_rotor_n_dofs(a->r);
  if (tm) h = tpjb_io_hash(h, tm, sizeof(double) * (size_t)nd * (size_t)nd);
  if (tk) h = tpjb_io_hash(h, tk, sizeof(double) * (size_t)nd * (size_t)nd);
  h = tpjb__thermal_hash_section(h, &a->t);
  if (a->t.thermal.rotating.on) { /* what the loop of §12 takes besides */
    const tpjb_io_morton *mo = &a->rc->analysis.morton;
    int n = snprintf(buf, sizeof buf, "morton %a %a %a %d %d %d", mo->alpha, mo->plane,
                     mo->revolutions, mo->phases, mo->cells, a->morton.n_response);
    h = tpjb_io_hash(h, buf, (size_t)n);
    for (int k = 0; k < p->n_unbalance; k++) {
      n = snprintf(buf, sizeof buf, "%a %a %a", p->unbalance[k].at, p->unbalance[k].amount,
                   p->unbalance[k].phase);
      h = tpjb_io_hash(h, buf, (size_t)n);
    }
    h = tpjb_io_hash(h, a->resp_at, sizeof(double) * (size_t)a->morton.n_response);
    const double *tg = tpjb_rotor_matrix(a->r, TPJB_ROTOR_G);
    if (tg) h = tpjb_io_hash(h, tg, sizeof(double) * (size_t)nd * (size_t)nd);
  }
  snprintf(out, 17, "%016llx", h);
}

/* A segment's rotor at the speed of time t0 and its bearings. */
static int build(run *a, double t0) {
  tpjb_rotor_destroy(&a->r);
  a->speed = tpjb_io_transient_speed_at(&a->t, t0);
  int st = tpjb_rotor_create(&a->rc->rotor, a->ctx, &a->r);
  if (st < 0) return st;
  for (int i = 0; i < a->nb; i++) a->b[i] = tpjb_rotor_support_bearing(a->r, a->support[i]);
  return TPJB_SUCCESS;
}

/* The stepping state between the run (a->cur, each bearing's balance)
 * and the checkpoint a->ck: into the checkpoint (to_ck), else from it. */
static int state_copy(run *a, int to_ck) {
  tpjb_io_transient_thermal_checkpoint *k = &a->ck;
  tpjb_thermal_transient_state *c = &a->cur;
  const long ny = to_ck ? c->ny : k->ny;
  double **dst = to_ck ? &k->y : &c->y;
  const double *src = to_ck ? c->y : k->y;
  double *y = realloc(*dst, sizeof(double) * 3 * (size_t)ny);
  if (!y) return TPJB_ERROR(a->ctx, TPJB_ERR_NOMEM, "thermal transient: out of memory");
  *dst = y;
  memcpy(y, src, sizeof(double) * 3 * (size_t)ny);
  if (to_ck) {
    k->ny = c->ny, k->t = c->t, k->dt = c->dt, k->h1 = c->h1, k->h2 = c->h2;
    k->n_hist = c->n_hist, k->steps = c->steps, k->rejected = c->rejected;
    k->static_iterations = c->static_iterations;
    k->dt_min = c->dt_min, k->dt_max = c->dt_max_used;
    k->n_parts = c->n_parts;
    for (int i = 0; i < c->n_parts; i++)
      k->part_ny[i] = c->part_ny[i], k->part_balance[i] = a->th[i].balance;
  } else {
    c->ny = k->ny, c->t = k->t, c->dt = k->dt, c->h1 = k->h1, c->h2 = k->h2;
    c->n_hist = k->n_hist, c->steps = k->steps, c->rejected = k->rejected;
    c->static_iterations = k->static_iterations;
    c->dt_min = k->dt_min, c->dt_max_used = k->dt_max;
    c->n_parts = k->n_parts;
    for (int i = 0; i < k->n_parts; i++)
      c->part_ny[i] = k->part_ny[i], a->th[i].balance = k->part_balance[i];
  }
  return TPJB_SUCCESS;
}

/* DIR/checkpoint at the segment's end and transient.h5 with its rows. */
static int checkpoint(run *a) {
  int st = state_copy(a, 1);
  if (st < 0) return st;
  if (a->loop && (st = loop_series_copy(a, 1)) < 0) return st; /* its state: loop_save */
  st = tpjb_io_transient_thermal_checkpoint_write(a->rq.dir, &a->ck, &a->s[0], a->ctx);
  if (st < 0) return st;
  if ((st = tpjb_io_write_transient_thermal_h5(a->rq.dir, &a->s[0], a->ctx)) < 0) return st;
  a->ck_rows = a->s[0].n;
  return TPJB_SUCCESS;
}

/* --resume: the checkpoint's state and series (a cold start's: none). */
static int resume(run *a, int *have_state) {
  char hash[17];
  memcpy(hash, a->ck.case_hash, sizeof hash); /* this run's */
  tpjb_io_transient_thermal_checkpoint *k = &a->ck;
  k->has_loop = a->loop != NULL; /* the morton record expected, of this width */
  k->loop_width = a->loop ? loop_width(a) : 0;
  int st = tpjb_io_transient_thermal_checkpoint_read(a->rq.dir, k, &a->s[0], a->ctx);
  if (st < 0) return st;
  if (strcmp(k->case_hash, hash) || k->n_parts != a->nb)
    return TPJB_ERROR(a->ctx, TPJB_ERR_INPUT,
                      "%s/checkpoint: written for another case or transient section "
                      "(hash %s, this run %s): run it without --resume",
                      a->rq.dir, k->case_hash, hash);
  a->ck_rows = a->s[0].n;
  if (k->n_hist < 0) { /* the cold start: from the beginning */
    for (int i = 0; i < a->nb; i++) a->s[i].n = 0;
    k->n_loop = 0;
    *have_state = 0;
    return TPJB_SUCCESS;
  }
  if ((st = state_copy(a, 0)) < 0) return st;
  if (a->loop && !(k->n_loop > 0))
    return TPJB_ERROR(a->ctx, TPJB_ERR_INPUT,
                      "%s/checkpoint: a stepping state without the Morton loop's: run it "
                      "without --resume",
                      a->rq.dir);
  /* the loop's series; its state restored on the segment's rotor */
  if (a->loop && (st = loop_series_copy(a, 0)) < 0) return st;
  *have_state = 1;
  return TPJB_SUCCESS;
}

int tpjb_analysis_transient_thermal_rotor_run(const tpjb_io_rotor_case *rc,
                                              const tpjb_io_transient *t,
                                              const tpjb_analysis_transient_request *rq,
                                              tpjb_analysis_transient_thermal_rotor **out,
                                              tpjb_ctx *ctx) {
  *out = NULL;
  if (!rc || !t || !rq) return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient: NULL argument");
  if (rq->resume && !rq->dir)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient.thermal: --resume needs the run's folder");
  run *a = calloc(1, sizeof *a);
  if (!a) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "transient: out of memory");
  *out = a;
  a->rc = malloc(sizeof *a->rc);
  if (!a->rc) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "transient: out of memory");
  *a->rc = *rc;
  a->t = *t;
  a->rq = *rq;
  a->ctx = ctx;
  a->speed = tpjb_io_transient_speed_at(t, 0.0);
  const tpjb_rotor_params *rp = &rc->rotor;
  for (int s = 0; s < rp->n_supports; s++) {
    const tpjb_rotor_support *sp = &rp->supports[s];
    if (sp->kind != TPJB_SUPPORT_BEARING) continue;
    if (a->nb >= MAXB)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "transient.thermal: at most %d tpjb bearings on the rotor", MAXB);
    if (sp->bearing.model.level < TPJB_LEVEL_THD)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "transient.thermal: rotor.bearings[%d] (%s) has model.level hd "
                        "(no thermal state); use thd or tehd",
                        s + 1, sp->name);
    if (a->nb == 0) a->c = sp->bearing;
    a->support[a->nb] = s;
    snprintf(a->names[a->nb], sizeof a->names[0], "%s", sp->name);
    a->nb++;
  }
  if (a->nb == 0)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient.thermal: the rotor has no tpjb bearing (no thermal state)");
  snprintf(a->c.name, sizeof a->c.name, "%s", rc->name);
  const double wall0 = tpjb_wall_time();
  int st = tpjb_rotor_create(&a->rc->rotor, ctx, &a->r);
  if (st < 0) return st;
  double Cj[MAXB];
  const tpjb_io_transient_thermal *th = &t->thermal;
  for (int i = 0; i < a->nb; i++) {
    a->b[i] = tpjb_rotor_support_bearing(a->r, a->support[i]);
    const tpjb_case *bc = tpjb_bearing_case(a->b[i]);
    a->s[i].n_pads = a->th[i].n_pads = tpjb_bearing_n_pads(a->b[i]);
    memcpy(a->s[i].name, a->names[i], sizeof a->s[i].name); /* both 32 chars */
    if (i > 0) a->s[i - 1].next = &a->s[i];
    /* every journal over transient.thermal.journal_length, if given */
    Cj[i] = tpjb__thermal_journal_capacity(bc, th->journal_length);
  }
  tpjb_thermal_transient_params p;
  tpjb__thermal_params_of(t, &p);
  if (th->rotating.on) { /* the rotating journals, the loop closed in time (§12) */
    const tpjb_io_rotor_analysis *an = &rc->analysis;
    tpjb_io_transient_morton *mo = &a->morton;
    mo->on = 1;
    mo->feedback = th->rotating.morton_feedback;
    mo->alpha = an->morton.alpha;
    mo->n_bearings = a->nb;
    /* analysis.response_at, else the unbalance and bearing nodes */
    int nr = 0;
    for (int k = 0; k < an->n_response && nr < TPJB_IO_ROTOR_MAX_RESPONSE; k++)
      a->resp_at[nr++] = an->response_at[k];
    if (an->n_response == 0) {
      for (int k = 0; k < rp->n_unbalance && nr < TPJB_IO_ROTOR_MAX_RESPONSE; k++)
        a->resp_at[nr++] = rp->unbalance[k].at;
      for (int k = 0; k < a->nb && nr < TPJB_IO_ROTOR_MAX_RESPONSE; k++)
        a->resp_at[nr++] = rp->supports[a->support[k]].at;
    }
    mo->n_response = nr;
    memcpy(mo->response_at, a->resp_at, sizeof(double) * (size_t)nr);
    st = tpjb__morton_loop_create(a->r, a->nb, a->support, &an->morton, &th->rotating,
                                  mo->feedback, nr, a->resp_at, ctx, &a->loop);
    if (st < 0) return st;
    mo->plane = tpjb__morton_loop_plane(a->loop);
    p.n_extra = tpjb__morton_loop_n_state(a->loop);
    p.extra_step = tpjb__morton_loop_step;
    p.extra_user = a->loop;
    for (int i = 0; i < a->nb; i++) a->s[i].rotating = a->th[i].rotating = 1;
    a->s[0].n_response = nr;
    a->s[0].response_at = a->resp_at;
  }
  if (th->sump.on) { /* one tank for the rotor's bearings (§13), of the first's oil */
    tpjb_case c0 = *tpjb_bearing_case(a->b[0]);
    if ((st = tpjb__sump_setup(&th->sump, &c0, &a->sump, &a->sd, ctx)) < 0) return st;
    p.sump = &a->sump;
    a->s[0].sump = &a->ss;
    a->has_sump = 1;
  }
  if (t->n_speed >= 2) { /* the speed profile (§4) */
    p.n_speed = t->n_speed;
    p.speed_t = a->t.speed_t;
    p.speed_w = a->t.speed;
  }
  a->lay.n_bearings = a->nb;
  for (int i = 0; i < a->nb; i++) {
    memcpy(a->lay.bearing[i], a->names[i], sizeof a->names[i]);
    a->lay.n_pads[i] = a->s[i].n_pads;
  }
  /* the segments (with the rotating journals each a new loop from the
   * last one's state, §12) */
  a->interval = tpjb__thermal_interval(t);
  case_hash(a, a->ck.case_hash);
  int have_state = 0;
  if (rq->resume && (st = resume(a, &have_state)) < 0) return st;
  double t0 = have_state ? a->cur.t : 0.0;
  a->t_next = t0 + a->interval;
  tpjb_thermal_transient_stats ts;
  memset(&ts, 0, sizeof ts);
  int built = t0 == 0.0; /* the rotor built above is the first segment's */
  for (;;) { /* the segments, each on a new rotor (and loop) */
    if (!built && (st = build(a, t0)) < 0) break;
    if (!built && a->loop && (st = loop_build(a, &p)) < 0) break;
    built = 0;
    p.start = have_state ? &a->cur : NULL;
    p.end = &a->cur;
    a->seg_end = 0;
    st = tpjb_thermal_set_run(a->nb, a->b, solve_rotor, a, Cj, &p, on_step, a, &ts, ctx);
    if (st < 0 || a->status < 0 || !a->seg_end) break;
    have_state = 1;
    if (a->loop && (st = loop_save(a)) < 0) break;
    if (rq->dir && (st = checkpoint(a)) < 0) break;
    t0 = a->cur.t;
    a->t_next = t0 + a->interval;
  }
  if (a->status < 0) st = a->status;
  const int stopped = st >= 0 && rq->stop && *rq->stop && a->s[0].n > 0 &&
                      a->s[0].time[a->s[0].n - 1] < t->duration * (1.0 - 1e-12);
  /* stopped: the files stay at the last checkpoint (its rows; the
   * loop's end values its state's there) */
  const int to_ck = stopped && rq->dir && a->ck_rows > 0;
  if (to_ck)
    for (int i = 0; i < a->nb; i++) a->s[i].n = a->ck_rows;
  if (to_ck && a->loop && a->ck.n_loop > 0 && a->ck_rows > 1) {
    int sr = tpjb__morton_loop_restore(a->loop, a->ck.loop, a->ck.n_loop, ctx);
    if (sr < 0 && st >= 0) st = sr;
  }
  if (to_ck && a->has_sump) a->ss.n = a->ck_rows;
  const long ns = a->s[0].n;
  if (a->has_sump) tpjb_io_transient_sump_doc_of(&a->sd, &a->ss, a->s[0].time);
  for (int i = 0; i < a->nb; i++) {
    tpjb_io_transient_thermal_doc *d = &a->th[i];
    const tpjb_case *bc = tpjb_bearing_case(a->b[i]);
    tpjb__thermal_doc_steps(d, &ts, p.tol, &a->s[i]);
    d->journal_capacity = Cj[i];
    d->pad_capacity = 0.0;
    if (bc->model.level == TPJB_LEVEL_TEHD && tpjb_bearing_pad_solid(a->b[i], 0))
      d->pad_capacity =
          (tpjb_bearing_half(a->b[i]) ? 2.0 : 1.0) *
          tpjb_solid_heat_capacity((tpjb_solid *)tpjb_bearing_pad_solid(a->b[i], 0), ctx);
  }
  if (a->loop && ns > 1) { /* the end values, the verdict (M12) */
    tpjb_io_transient_morton *mo = &a->morton;
    const tpjb__morton_loop_out *lo = tpjb__morton_loop_last(a->loop);
    int bmax = 0;
    for (int i = 0; i < a->nb; i++) {
      const tpjb_journal_morton_state *ms = tpjb__morton_loop_window(a->loop, i);
      tpjb_io_transient_thermal_doc *d = &a->th[i];
      d->windows = ms->windows;
      d->mech_steps = ms->mech_steps;
      /* the last row's (as loop_row; after a stop the checkpoint's) */
      d->journal_dT = lo->dT[i];
      d->journal_phase = lo->phase[i];
      d->window_error = ms->window_error;
      d->orbit_amplitude = ms->orbit_amplitude;
      const tpjb_case *bc = tpjb_bearing_case(a->b[i]);
      mo->time_constant[i] = tpjb__morton_time_constant(
          bc->bearing.R, bc->tehd.journal.k, bc->tehd.journal.rho * bc->tehd.journal.c, ms->H);
      mo->bow[i] = lo->bow[i];
      mo->bow_phase[i] = lo->bow_phase[i];
      if (lo->dT[i] > lo->dT[bmax]) bmax = i;
      /* the steady n = 1 state under the last window's flux (§9) */
      if (ms->windows > 0 && st >= 0)
        st = tpjb__morton_loop_steady(a->loop, i, &d->journal_dT_fd, &d->journal_phase_fd, ctx);
    }
    for (int j = 0; j < mo->n_response; j++) mo->response[j] = lo->resp[j];
    /* along a profile: the last third at one speed, else the last plateau
     * of at least the fitted journal's n = 1 time constant (M12) */
    tpjb__morton_verdict_profile(ns, a->s[0].time, a->Tv[bmax],
                                 a->t.n_speed >= 2 ? a->s[0].speed_rpm : NULL, 1.0 / 3.0,
                                 mo->time_constant[bmax], mo);
    mo->bearing = bmax;
    a->doc.morton = mo;
  }
  if (rq->dir && ns > 0) {
    int so = tpjb_io_write_transient_thermal_h5(rq->dir, &a->s[0], ctx);
    if (so < 0 && st >= 0) st = so;
  }
  tpjb_io_transient_doc *doc = &a->doc;
  doc->c = &a->c;
  doc->t = &a->t;
  doc->simulated = ns > 0 ? a->s[0].time[ns - 1] : 0.0;
  doc->wall = tpjb_wall_time() - wall0;
  doc->steps = ts.steps;
  doc->rejected = ts.rejected;
  doc->residuals = ts.static_iterations;
  doc->samples = ns;
  doc->segments = 1;
  doc->resumed = rq->resume;
  doc->stopped = stopped;
  doc->lay = &a->lay;
  doc->final = NULL;
  doc->n_finals = ns > 1 ? a->nb : 0;
  doc->finals = a->final;
  doc->final_names = (const char(*)[32])a->names;
  doc->n_thermals = a->nb;
  doc->thermals = a->th;
  doc->sump = a->has_sump ? &a->sd : NULL;
  return st;
}
