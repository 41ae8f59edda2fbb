/* tpjb analysis: what the drivers of `tpjb transient` share
 * (transient_common.h; docs/theory/transient.md "Runs, checkpoints and
 * output"). */
#define _POSIX_C_SOURCE 200809L
#include "transient_common.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void tpjb__transient_params_of(const tpjb_io_transient *t, tpjb_transient_params *tp) {
  tpjb_transient_params_default(tp);
  tp->rtol = t->rtol;
  tp->atol = t->atol;
  tp->film_model = t->film_model; /* T17 */
  /* a case's expansion tolerance: rtol unless given (T17, "The default";
   * the API's film_tol <= 0 is 10 rtol) */
  tp->film_tol = t->film_tol > 0.0 ? t->film_tol : t->rtol;
  /* the samples' films (T17 "Samples"): the key's, else the films' */
  tp->sample_films = tpjb_io_transient_samples_expanded(t) ? TPJB_TRANSIENT_FILM_EXPANSION
                                                           : TPJB_TRANSIENT_FILM_EXACT;
  tp->pad_elasticity = t->pad_elasticity; /* T18 */
  tp->pad_damping_ratio = t->pad_damping_ratio;
  tp->journal_mass = t->journal_mass; /* the rigid journal's; a rotor's unused */
  tp->gravity = TPJB_STANDARD_GRAVITY;
  tp->max_steps = t->max_steps;
  tp->reduction = t->rotor_reduction ? TPJB_TRANSIENT_CRAIG_BAMPTON : TPJB_TRANSIENT_FULL;
  tp->cutoff = t->reduction_cutoff;
  int constant = t->n_speed <= 1;
  for (int k = 1; k < t->n_speed; k++)
    if (t->speed[k] != t->speed[0]) constant = 0;
  tp->n_speed = 0;
  if (!constant) {
    tp->n_speed = t->n_speed;
    for (int k = 0; k < t->n_speed; k++) {
      tp->speed_t[k] = t->speed_t[k];
      tp->speed_w[k] = t->speed[k];
    }
  }
  tp->n_forces = t->n_forces;
  for (int k = 0; k < t->n_forces; k++) {
    const tpjb_io_transient_force *f = &t->forces[k];
    tpjb_transient_force *g = &tp->forces[k];
    memset(g, 0, sizeof *g);
    g->at = isnan(f->at) ? 0.0 : f->at;
    g->amplitude[0] = f->amplitude[0];
    g->amplitude[1] = f->amplitude[1];
    if (f->kind == TPJB_TRANSIENT_FORCE_IMPULSE) {
      g->t_start = f->time;
      g->duration = f->width;
    } else {
      g->phase[0] = g->phase[1] = f->phase;
      if (f->ratio) g->order = f->frequency;
      else g->frequency = f->frequency;
    }
  }
}

void tpjb__transient_samples(tpjb__transient_run *a) {
  const tpjb_io_transient *t = &a->t;
  a->dt = t->output_interval;
  a->k_total = (long)floor(t->duration / a->dt * (1.0 + 1e-12));
  if (a->k_total < 1) a->k_total = 1;
  a->seg = (long)floor(t->checkpoint_interval / a->dt + 0.5);
  if (a->seg < 1) a->seg = 1;
  if (a->seg > a->k_total) a->seg = a->k_total;
}

int tpjb__transient_ring_init(tpjb__transient_run *a, int n_cols) {
  const tpjb_io_transient *t = &a->t;
  const double w_end = tpjb_io_transient_speed_at(t, (double)a->k_total * a->dt);
  a->n_ring = 0;
  a->n_cols = n_cols;
  if (!(t->orbit_revolutions > 0 && w_end > 0 && n_cols > 0)) return TPJB_SUCCESS;
  long nw = (long)floor(t->orbit_revolutions * 2.0 * TPJB_PI / (w_end * a->dt) + 0.5);
  a->n_ring = nw < a->k_total + 1 ? nw : a->k_total + 1;
  size_t m = (size_t)(a->n_ring > 0 ? a->n_ring : 1);
  a->ring_t = malloc(sizeof(double) * m);
  a->ring_x = malloc(sizeof(double) * m * (size_t)n_cols);
  a->ring_y = malloc(sizeof(double) * m * (size_t)n_cols);
  if (!a->ring_t || !a->ring_x || !a->ring_y)
    return TPJB_ERROR(a->ctx, TPJB_ERR_NOMEM, "transient: out of memory");
  return TPJB_SUCCESS;
}

void tpjb__transient_ring_free(tpjb__transient_run *a) {
  free(a->ring_t);
  free(a->ring_x);
  free(a->ring_y);
  a->ring_t = a->ring_x = a->ring_y = NULL;
}

void tpjb__transient_run_free(tpjb__transient_run *a) {
  tpjb_io_transient_h5_close(&a->h5, a->ctx);
  tpjb_io_transient_block_free(&a->blk, a->ctx);
  tpjb__transient_ring_free(a);
  free(a->ck.hist);
  a->ck.hist = NULL;
}

/* Row `fill` of the window: time t, column values xs[j * stride], ys. */
static void ring_push(tpjb__transient_run *a, long fill, double t, const double *xs,
                      const double *ys, size_t stride) {
  long i = fill % a->n_ring;
  a->ring_t[i] = t;
  for (int j = 0; j < a->n_cols; j++) {
    a->ring_x[(size_t)j * a->n_ring + i] = xs[(size_t)j * stride];
    a->ring_y[(size_t)j * a->n_ring + i] = ys[(size_t)j * stride];
  }
}

/* The shaft angle at tt (transient.md T8): the profile's integral from 0,
 * the speed held before the first and after the last point; w tt at a
 * constant speed. */
static double shaft_angle(const tpjb_io_transient *t, double tt) {
  int constant = t->n_speed <= 1;
  for (int k = 1; k < t->n_speed; k++)
    if (t->speed[k] != t->speed[0]) constant = 0;
  if (constant) return tpjb_io_transient_speed_at(t, tt) * tt;
  double phi = 0.0, t0 = 0.0;
  if (t->speed_t[0] > 0.0) { /* held before the first point */
    const double t1 = fmin(tt, t->speed_t[0]);
    phi += t->speed[0] * t1;
    t0 = t1;
  }
  for (int k = 1; k < t->n_speed && t0 < tt; k++) {
    if (t->speed_t[k] <= t0) continue;
    const double a = t0, b = fmin(tt, t->speed_t[k]);
    const double wa = tpjb_io_transient_speed_at(t, a), wb = tpjb_io_transient_speed_at(t, b);
    phi += 0.5 * (wa + wb) * (b - a);
    t0 = b;
  }
  if (tt > t0) phi += t->speed[t->n_speed - 1] * (tt - t0); /* held after */
  return phi;
}

void tpjb__transient_resolution(tpjb__transient_run *a, const tpjb_transient *tr) {
  const double atol = a->t.atol > 0 ? a->t.atol : 1e-3 * a->t.rtol;
  double s = INFINITY;
  for (int b = 0; b < tpjb_transient_n_bearings(tr); b++) {
    const tpjb_system_map *m = tpjb_transient_bearing_map(tr, b, NULL);
    for (int i = 0; m && i < m->n; i++)
      if (m->dof[i].kind == TPJB_DOF_X && m->dof[i].x_scale > 0)
        s = fmin(s, m->dof[i].x_scale);
  }
  a->x_resolution = isfinite(s) ? atol * s : 0.0;
}

void tpjb__transient_orbit(const tpjb__transient_run *a, int j, int direction,
                           tpjb_io_transient_orbit *o) {
  memset(o, 0, sizeof *o);
  o->resolution = a->x_resolution;
  long N = a->ring_fill < a->n_ring ? a->ring_fill : a->n_ring;
  const double w = tpjb_io_transient_speed_at(&a->t, a->t_last);
  o->speed = w;
  o->revolutions = a->t.orbit_revolutions;
  if (N < 2 || !(w > 0)) return;
  /* the window's samples in time order: the ring's oldest first */
  long first = a->ring_fill - N;
  const double *rx = a->ring_x + (size_t)j * a->n_ring, *ry = a->ring_y + (size_t)j * a->n_ring;
  double mean[2] = {0, 0}, lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (long q = 0; q < N; q++) {
    long i = (first + q) % a->n_ring;
    mean[0] += rx[i];
    mean[1] += ry[i];
  }
  mean[0] /= (double)N;
  mean[1] /= (double)N;
  double re[2] = {0, 0}, im[2] = {0, 0};
  for (long q = 0; q < N; q++) {
    long i = (first + q) % a->n_ring;
    const double phi = shaft_angle(&a->t, a->ring_t[i]);
    double c = cos(phi), s = sin(phi);
    double raw[2] = {rx[i], ry[i]};
    for (int d = 0; d < 2; d++) {
      re[d] += (raw[d] - mean[d]) * c;
      im[d] -= (raw[d] - mean[d]) * s;
      if (raw[d] < lo[d]) lo[d] = raw[d];
      if (raw[d] > hi[d]) hi[d] = raw[d];
    }
    if (q == 0) o->window[0] = a->ring_t[i];
    if (q == N - 1) o->window[1] = a->ring_t[i];
  }
  for (int d = 0; d < 2; d++) {
    o->resp[2 * d] = 2.0 * re[d] / (double)N;
    o->resp[2 * d + 1] = 2.0 * im[d] / (double)N;
    o->peak_to_peak[d] = hi[d] - lo[d];
  }
  o->samples = (int)N;
  tpjb_rotor_orbit(o->resp, direction, &o->orbit);
}

/* The window's columns in the block (row r): the response nodes', or the
 * first bearing's journal when the layout has no nodes. */
static void ring_columns(const tpjb__transient_run *a, int r, const double **xs,
                         const double **ys, size_t *stride) {
  const tpjb_io_transient_block *b = &a->blk;
  if (a->lay.n_nodes > 0) {
    *xs = b->node_x + (size_t)r * b->n_nodes;
    *ys = b->node_y + (size_t)r * b->n_nodes;
    *stride = 1;
  } else {
    *xs = b->journal_x + (size_t)r * b->n_bearings;
    *ys = b->journal_y + (size_t)r * b->n_bearings;
    *stride = 1;
  }
}

int tpjb__transient_commit(tpjb__transient_run *a, const tpjb_transient_stats *ts,
                           int (*history)(void *user, tpjb_ctx *ctx), void *user) {
  tpjb_io_transient_checkpoint *k = &a->ck;
  k->steps += ts->steps;
  k->rejected += ts->rejected;
  k->residuals += ts->residuals; /* the samples' evaluations included */
  k->jacobians += ts->jacobians;
  k->jacobians_reused += ts->jacobians_reused;
  k->film_expanded += ts->film_expanded; /* T17 */
  k->film_refreshes += ts->film_refreshes;
  k->film_checks += ts->film_checks;
  k->film_error = fmax(k->film_error, ts->film_error);
  k->factorizations += ts->factorizations;
  k->wall += ts->wall;
  if (a->n_ring > 0)
    for (int r = 0; r < a->blk.n; r++) {
      const double *xs, *ys;
      size_t stride;
      ring_columns(a, r, &xs, &ys, &stride);
      ring_push(a, a->ring_fill, a->blk.time[r], xs, ys, stride);
      a->ring_fill++;
    }
  int st = TPJB_SUCCESS;
  if (a->h5) {
    st = tpjb_io_transient_h5_append(a->h5, &a->blk, a->ctx);
    if (!st) st = tpjb_io_transient_h5_flush(a->h5, a->ctx);
  }
  k->samples = a->k_last + 1;
  k->t = a->t_last;
  k->n = a->n;
  memcpy(k->x, a->x, sizeof(double) * (size_t)a->n);
  memcpy(k->v, a->v, sizeof(double) * (size_t)a->n);
  if (!st && history) st = history(user, a->ctx);
  if (!st && a->rq.dir) st = tpjb_io_transient_checkpoint_write(a->rq.dir, k, a->ctx);
  a->blk.n = 0;
  return st;
}

int tpjb__transient_failed(tpjb__transient_run *a, int st, long ks) {
  tpjb_ctx *ctx = a->ctx;
  if (!strstr(tpjb_ctx_message(ctx), "t = ")) {
    char msg[1024]; /* a film closed at the segment's start */
    snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
    st = TPJB_ERROR(ctx, st, "transient at t = %.9g s: %s", (double)ks * a->dt, msg);
  }
  if (a->h5 && a->blk.n) {
    int s2 = tpjb_io_transient_h5_append(a->h5, &a->blk, ctx);
    if (!s2) tpjb_io_transient_h5_flush(a->h5, ctx);
  }
  return st;
}

int tpjb__transient_resume(tpjb__transient_run *a, const char *hash, double *x0,
                           double *v0, long *k_start) {
  tpjb_ctx *ctx = a->ctx;
  const char *dir = a->rq.dir;
  tpjb_io_transient_checkpoint *k = &a->ck;
  int st = tpjb_io_transient_checkpoint_read(dir, k, ctx);
  if (st) return st;
  if (strcmp(k->case_hash, hash))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s/checkpoint: written for another case or transient section "
                      "(hash %s, this case %s): run without --resume to start again",
                      dir, k->case_hash, hash);
  if (k->n != a->n)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s/checkpoint: %d states, the case has %d", dir,
                      k->n, a->n);
  memcpy(x0, k->x, sizeof(double) * (size_t)a->n);
  memcpy(v0, k->v, sizeof(double) * (size_t)a->n);
  *k_start = k->samples - 1;
  if ((st = tpjb_io_transient_h5_open(dir, &a->lay, k->samples, &a->h5, ctx))) return st;
  /* the orbit window's samples before the checkpoint */
  long m = a->n_ring < k->samples ? a->n_ring : k->samples;
  if (m > 0) {
    double *tx = malloc(sizeof(double) * 3 * (size_t)m);
    if (!tx) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "transient: out of memory");
    long k0 = k->samples - m;
    st = tpjb_io_transient_h5_read(a->h5, "time", k0, m, tx, ctx);
    for (int j = 0; !st && j < a->n_cols; j++) {
      char nx[96], ny[96];
      if (a->lay.n_nodes > 0) {
        snprintf(nx, sizeof nx, "nodes/%d/x", a->lay.node[j]);
        snprintf(ny, sizeof ny, "nodes/%d/y", a->lay.node[j]);
      } else {
        snprintf(nx, sizeof nx, "bearings/%s/journal_x", a->lay.bearing[0]);
        snprintf(ny, sizeof ny, "bearings/%s/journal_y", a->lay.bearing[0]);
      }
      st = tpjb_io_transient_h5_read(a->h5, nx, k0, m, tx + m, ctx);
      if (!st) st = tpjb_io_transient_h5_read(a->h5, ny, k0, m, tx + 2 * m, ctx);
      for (long q = 0; !st && q < m; q++) {
        long i = q % a->n_ring;
        a->ring_t[i] = tx[q];
        a->ring_x[(size_t)j * a->n_ring + i] = tx[m + q];
        a->ring_y[(size_t)j * a->n_ring + i] = tx[2 * m + q];
      }
    }
    a->ring_fill = m;
    free(tx);
    if (st) return st;
  }
  a->k_last = *k_start;
  a->t_last = (double)*k_start * a->dt;
  memcpy(a->x, x0, sizeof(double) * (size_t)a->n);
  memcpy(a->v, v0, sizeof(double) * (size_t)a->n);
  return TPJB_SUCCESS;
}

void tpjb__transient_plant_keep(tpjb__transient_run *a, int n, const double *plant) {
  if (n < 0 || n > TPJB_IO_TRANSIENT_MAX_PLANT) n = 0;
  a->ck.n_plant = n;
  if (n > 0) memcpy(a->ck.plant, plant, sizeof(double) * (size_t)n);
}

int tpjb__transient_plant_resumed(tpjb__transient_run *a, int n, double *plant) {
  const tpjb_io_transient_checkpoint *k = &a->ck;
  if (k->n_plant != n)
    return TPJB_ERROR(a->ctx, TPJB_ERR_INPUT,
                      "%s/checkpoint: %d supply plant states, the case has %d: run "
                      "without --resume to start again",
                      a->rq.dir, k->n_plant, n);
  if (n > 0) memcpy(plant, k->plant, sizeof(double) * (size_t)n);
  return TPJB_SUCCESS;
}

void tpjb__transient_grooves_put(tpjb_io_transient_block *b, int r, int g0, int ng,
                                 const tpjb_supply_plant_state *ps) {
  for (int g = 0; g < ng; g++) {
    const size_t w = (size_t)r * b->grooves_total + g0 + g;
    b->groove_pressure[w] = ps->groove_pressure[g];
    b->groove_feed[w] = ps->feed[g];
    b->groove_drain[w] = ps->drain[g];
  }
}

void tpjb__transient_doc_fill(tpjb__transient_run *a, const tpjb_case *c, int stopped,
                              long segments) {
  tpjb_io_transient_doc *d = &a->doc;
  d->c = c;
  d->t = &a->t;
  d->simulated = a->t_last;
  d->wall = a->ck.wall;
  d->steps = a->ck.steps;
  d->rejected = a->ck.rejected;
  d->residuals = a->ck.residuals;
  d->jacobians = a->ck.jacobians;
  d->jacobians_reused = a->ck.jacobians_reused;
  d->film_expanded = a->ck.film_expanded; /* T17 */
  d->film_refreshes = a->ck.film_refreshes;
  d->film_checks = a->ck.film_checks;
  d->film_error = a->ck.film_error;
  d->film_tol = a->t.film_tol > 0.0 ? a->t.film_tol : a->t.rtol;
  d->factorizations = a->ck.factorizations;
  d->samples = a->k_last + 1;
  d->segments = segments;
  d->resumed = a->rq.resume;
  d->stopped = stopped;
  d->n_orbits = 0;
  d->lay = &a->lay;
}

int tpjb__transient_sampled(tpjb__transient_run *a, double tk, long k, int n,
                            const double *x, const double *v) {
  memcpy(a->x, x, sizeof(double) * (size_t)n);
  memcpy(a->v, v, sizeof(double) * (size_t)n);
  a->t_last = tk;
  a->k_last = k;
  if (a->rq.progress) a->rq.progress(a->rq.user, tk, (double)a->k_total * a->dt);
  return a->rq.stop && *a->rq.stop ? 1 : 0;
}
