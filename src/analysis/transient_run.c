/* tpjb analysis: the sequence of `tpjb transient` (analysis.h,
 * docs/user/cli.md "tpjb transient", docs/theory/transient.md "Runs,
 * checkpoints and output"): a bearing case's rigid journal from the static
 * equilibrium at the first speed (or at rest at the bearing centre) with
 * the section's perturbation, under its speed profile and external forces,
 * integrated segment by segment (each a fresh tpjb_transient_integrate
 * from the state at its start, so that an uninterrupted run and a resumed
 * one do the same arithmetic; the engine's sample callback gives the
 * films of each sample), each segment's samples appended to
 * DIR/transient.h5 and flushed, then DIR/checkpoint written;
 * at the end the final state and the journal's 1x orbit over the last
 * revolutions. A rotor case runs in transient_rotor_run.c (several named
 * bearings and response nodes in the same layout). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tpjb/film.h"
#include "tpjb/pad.h"
#include "transient_common.h"

#define RPM TPJB__RPM

struct tpjb_analysis_transient {
  tpjb__transient_run run; /* first: the drivers' common state */
  tpjb_case c;
  tpjb_bearing *b;
  tpjb_bearing_result *res;
  tpjb_transient *tr;
  tpjb_system *S;
  const tpjb_system_map *map;
  double Cref;               /* m, e / Cref = eccentricity ratio */
  double F[TPJB_SYSTEM_MAX_DOFS];
  tpjb_pad_eval ev[TPJB_MAX_PADS];
  tpjb_io_transient_state final;     /* at the last sample */
  tpjb_io_transient_state final_ck;  /* at the last checkpoint */
  /* the supply plant (supply.md §6): its states and results at the last
   * sample, the next segment's start; plant_n 0: none */
  int plant_n;
  double plant_a[TPJB_SUPPLY_MAX_STATE];
  /* the pads' modal states at the last sample (transient.md T18) */
  int pe_n;
  double pe_a[TPJB_IO_TRANSIENT_MAX_PAD_STATES];
  tpjb_supply_plant_state supply;
  tpjb_io_transient_orbit orbit;
  double wall0;
};

void tpjb_analysis_transient_request_default(tpjb_analysis_transient_request *rq) {
  memset(rq, 0, sizeof *rq);
}

void tpjb_analysis_transient_destroy(tpjb_analysis_transient **ap) {
  if (!ap || !*ap) return;
  tpjb_analysis_transient *a = *ap;
  tpjb__transient_run_free(&a->run);
  tpjb_transient_destroy(&a->tr);
  tpjb_bearing_destroy(&a->b);
  free(a->res);
  free(a);
  *ap = NULL;
}

const tpjb_io_transient_doc *tpjb_analysis_transient_doc(const tpjb_analysis_transient *a) {
  return a ? &a->run.doc : NULL;
}

/* The hash of what a run computes: the case as read and the section. */
static void case_hash(const tpjb_case *c, const tpjb_io_transient *t, char out[17],
                      tpjb_ctx *ctx) {
  unsigned long long h = TPJB_IO_HASH_START;
  char *js = tpjb_io_case_json(c, ctx);
  if (js) h = tpjb_io_hash(h, js, strlen(js));
  free(js);
  char buf[512];
  int n = snprintf(buf, sizeof buf, "%a %a %d %a %d %a %a %a %a %a %d %a %a %a %ld %d",
                   t->duration, t->output_interval, t->n_speed, t->journal_mass,
                   (int)t->initial, t->displacement[0], t->displacement[1],
                   t->velocity[0], t->velocity[1], t->checkpoint_interval,
                   t->orbit_revolutions, t->rtol, t->atol, t->perturbation_at,
                   t->max_steps, t->n_forces);
  h = tpjb_io_hash(h, buf, (size_t)n);
  for (int k = 0; k < t->n_speed; k++) {
    n = snprintf(buf, sizeof buf, "%a %a", t->speed_t[k], t->speed[k]);
    h = tpjb_io_hash(h, buf, (size_t)n);
  }
  for (int k = 0; k < t->n_forces; k++) {
    const tpjb_io_transient_force *f = &t->forces[k];
    n = snprintf(buf, sizeof buf, "%d %a %a %a %a %d %a %a %a", (int)f->kind, f->at,
                 f->amplitude[0], f->amplitude[1], f->frequency, f->ratio, f->phase,
                 f->time, f->width);
    h = tpjb_io_hash(h, buf, (size_t)n);
  }
  snprintf(out, 17, "%016llx", h);
}

/* The state seen by the output at (t, x, v): every coordinate (the held
 * ones from the base state); the film's force and extremes from the
 * engine's sample (film) or, film NULL, from an evaluation of the system
 * (a->ev, which also gives each pad's force and extremes). */
static void fill_state(tpjb_analysis_transient *a, double t, const double *x,
                       const double *v, const tpjb_transient_film *film,
                       tpjb_io_transient_state *s) {
  const tpjb_case *c = &a->c;
  tpjb_system_state st = *tpjb_system_state_of(a->S);
  tpjb_system_scatter(a->map, x, &st);
  memset(s, 0, sizeof *s);
  s->t = t;
  s->speed = tpjb_io_transient_speed_at(&a->run.t, t);
  s->journal[0] = st.journal[0];
  s->journal[1] = st.journal[1];
  for (int i = 0; i < a->map->n; i++) {
    if (a->map->dof[i].kind == TPJB_DOF_X) s->velocity[0] = v[i];
    if (a->map->dof[i].kind == TPJB_DOF_Y) s->velocity[1] = v[i];
  }
  double e = hypot(s->journal[0], s->journal[1]);
  s->eccentricity_ratio = e / a->Cref;
  const double *W = c->operating.load;
  if (hypot(W[0], W[1]) > 0 && e > 0)
    s->attitude_angle = c->operating.direction *
                        atan2(W[0] * s->journal[1] - W[1] * s->journal[0],
                              W[0] * s->journal[0] + W[1] * s->journal[1]);
  s->n_pads = tpjb_system_n_pads(a->S);
  s->h_min = INFINITY;
  s->p_max = -INFINITY;
  for (int i = 0; i < s->n_pads; i++) {
    const tpjb_pad_params *pp = &c->bearing.pads[i];
    const tpjb_pad_eval *ev = &a->ev[i];
    s->pivot_angle[i] = pp->theta_lead + c->operating.direction * pp->offset * pp->arc;
    s->tilt[i] = st.pad[i][0];
    s->pivot[i] = st.pad[i][1];
    s->pitch[i] = st.pad[i][2];
    if (film) continue;
    s->pad_force[i][0] = ev->Q[TPJB_Q_EX];
    s->pad_force[i][1] = ev->Q[TPJB_Q_EY];
    s->pad_h_min[i] = ev->h_min;
    s->pad_p_max[i] = ev->p_max;
    s->force[0] += ev->Q[TPJB_Q_EX];
    s->force[1] += ev->Q[TPJB_Q_EY];
    if (ev->h_min < s->h_min) s->h_min = ev->h_min;
    if (ev->p_max > s->p_max) s->p_max = ev->p_max;
  }
  if (film) {
    s->force[0] = film->force[0];
    s->force[1] = film->force[1];
    s->h_min = film->h_min;
    s->p_max = film->p_max;
  }
}

/* One evaluation of the system at (t, x, v) at the profile's speed there,
 * for the pads' own forces and extremes (the final state's): the engine's
 * samples give the bearing's totals only. The system is built anew before
 * the next segment, so this evaluation does not touch a run's arithmetic. */
static int evaluate(tpjb_analysis_transient *a, double t, const double *x,
                    const double *v) {
  tpjb_pad_conditions pc = *tpjb_system_conditions(a->S);
  pc.omega = tpjb_io_transient_speed_at(&a->run.t, t);
  tpjb_system_set_conditions(a->S, &pc);
  return tpjb_system_residual(a->S, a->map, x, v, t, a->F, NULL, NULL, a->ev, a->run.ctx);
}

/* The sample callback of tpjb_transient_integrate (the film of the
 * bearing evaluated by the engine at the sample). */
static int on_sample(const tpjb_transient_sample *smp, void *user) {
  tpjb_analysis_transient *a = user;
  if (a->run.skip_first) { /* the previous segment's last sample */
    a->run.skip_first = 0;
    return 0;
  }
  const int n = smp->n;
  const double *x = smp->x, *v = smp->v;
  const long k = a->run.k0 + a->run.blk.n;
  const double tk = (double)k * a->run.dt;
  tpjb_io_transient_state s;
  fill_state(a, tk, x, v, &smp->film[0], &s);
  tpjb_io_transient_block *b = &a->run.blk;
  const int r = b->n;
  b->time[r] = tk;
  b->speed_rpm[r] = RPM(s.speed);
  b->journal_x[r] = s.journal[0];
  b->journal_y[r] = s.journal[1];
  b->force_x[r] = s.force[0];
  b->force_y[r] = s.force[1];
  b->h_min[r] = s.h_min;
  b->p_max[r] = s.p_max;
  for (int i = 0; i < s.n_pads; i++) {
    b->tilt[(size_t)r * b->pads_total + i] = s.tilt[i];
    b->pitch[(size_t)r * b->pads_total + i] = s.pitch[i];
    b->pivot[(size_t)r * b->pads_total + i] = s.pivot[i];
  }
  b->n++;
  if (a->pe_n) tpjb_transient_pad_states(a->tr, a->pe_a); /* T18 */
  if (a->plant_n) { /* the plant at the sample */
    tpjb_transient_plant_states(a->tr, a->plant_a);
    tpjb_transient_supply(a->tr, 0, &a->supply);
    s.supply = a->supply;
    tpjb__transient_grooves_put(b, r, 0,
                                b->grooves_total < a->supply.n ? b->grooves_total
                                                               : a->supply.n,
                                &a->supply);
  }
  a->final = s;
  return tpjb__transient_sampled(&a->run, tk, k, n, x, v);
}

/* The JFO fill-fraction histories (reynolds.md J7: the history is
 * state) of the segment's system into the checkpoint, and back into the
 * system of the next segment or a resumed run, so that each segment
 * continues the previous one's history. */
static int history_save(void *user, tpjb_ctx *ctx) {
  tpjb_analysis_transient *a = user;
  tpjb_io_transient_checkpoint *k = &a->run.ck;
  const int np = tpjb_system_n_pads(a->S);
  long total = 0;
  k->n_hist = 0;
  for (int i = 0; i < np; i++) {
    const double *th, *rh;
    double t_old;
    if (!tpjb_pad_history(tpjb_system_pad(a->S, i), &t_old, &th, &rh)) return TPJB_SUCCESS;
    int nx, nz;
    tpjb_film_size(tpjb_pad_film(tpjb_system_pad(a->S, i)), &nx, &nz);
    k->hist_cells[i] = nx * nz;
    k->hist_t[i] = t_old;
    total += 2 * (long)nx * nz;
  }
  if (total > k->hist_cap) {
    double *nh = realloc(k->hist, sizeof(double) * (size_t)total);
    if (!nh) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "transient: out of memory");
    k->hist = nh;
    k->hist_cap = total;
  }
  double *h = k->hist;
  for (int i = 0; i < np; i++) {
    const double *th, *rh;
    double t_old;
    tpjb_pad_history(tpjb_system_pad(a->S, i), &t_old, &th, &rh);
    const int nc = k->hist_cells[i];
    memcpy(h, th, sizeof(double) * (size_t)nc);
    memcpy(h + nc, rh, sizeof(double) * (size_t)nc);
    h += 2 * (size_t)nc;
  }
  k->n_hist = np;
  return TPJB_SUCCESS;
}

static int history_restore(tpjb_analysis_transient *a, tpjb_ctx *ctx) {
  const tpjb_io_transient_checkpoint *k = &a->run.ck;
  if (k->n_hist <= 0) return TPJB_SUCCESS;
  const int np = tpjb_system_n_pads(a->S);
  if (k->n_hist != np)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "checkpoint: fill-fraction histories of %d pads, "
                      "the case has %d", k->n_hist, np);
  const double *h = k->hist;
  for (int i = 0; i < np; i++) {
    tpjb_pad *P = tpjb_system_pad(a->S, i);
    int nx, nz;
    tpjb_film_size(tpjb_pad_film(P), &nx, &nz);
    const int nc = k->hist_cells[i];
    if (nc != nx * nz)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "checkpoint: pad %d's fill-fraction history "
                        "has %d cells, the pad %d", i + 1, nc, nx * nz);
    int st = tpjb_pad_set_history(P, k->hist_t[i], h, h + nc, ctx);
    if (st) return st;
    h += 2 * (size_t)nc;
  }
  return TPJB_SUCCESS;
}

static void fill_doc(tpjb_analysis_transient *a, int stopped, long segments) {
  tpjb__transient_run *R = &a->run;
  tpjb__transient_doc_fill(R, &a->c, stopped, segments);
  tpjb_io_transient_doc *d = &R->doc;
  d->journal_mass = a->tr ? tpjb_transient_journal_mass(a->tr) : 0.0;
  d->final = R->k_last >= 0 ? &a->final : NULL;
  d->orbits = &a->orbit;
  if (!stopped && R->k_last >= 0 && R->n_ring > 0) {
    tpjb__transient_orbit(R, 0, a->c.operating.direction, &a->orbit);
    snprintf(a->orbit.name, sizeof a->orbit.name, "%s", R->lay.bearing[0]);
    d->n_orbits = a->orbit.samples > 1 ? 1 : 0;
  }
}

/* The bearing at the first speed, its static solution and the transient
 * on its system, built anew at the start of every segment: each segment
 * then starts from the same solver state (the pads' Reynolds
 * factorizations and warm starts as the static solve leaves them), in an
 * uninterrupted run as in a resumed one, and both do the same
 * arithmetic. */
static int build(tpjb_analysis_transient *a, tpjb_ctx *ctx) {
  tpjb_transient_destroy(&a->tr);
  tpjb_bearing_destroy(&a->b);
  int st = tpjb_bearing_create(&a->c, ctx, &a->b);
  if (!st) st = tpjb_analysis_run(&a->c, a->b, a->res, ctx);
  if (st < 0) {
    if (a->run.t.initial == TPJB_TRANSIENT_INITIAL_EQUILIBRIUM || st != TPJB_ERR_NOT_CONVERGED)
      return st;
    tpjb_ctx_clear(ctx); /* at rest the equilibrium only sets the conditions */
  }
  a->S = tpjb_bearing_system(a->b);
  tpjb_transient_params tp;
  tpjb__transient_params_of(&a->run.t, &tp);
  tp.h_closed[0] = a->c.limits.roughness; /* the film closes there (T14) */
  tp.plant = &tpjb_bearing_case(a->b)->operating.plant; /* supply.md §6 */
  tp.bearing = a->b; /* its TEHD pad bodies (T18) */
  if ((st = tpjb_transient_create(a->S, NULL, &tp, ctx, &a->tr))) return st;
  a->map = tpjb_transient_map(a->tr);
  a->plant_n = tpjb_transient_n_plant_states(a->tr);
  a->pe_n = tpjb_transient_n_pad_states(a->tr); /* T18 */
  if (a->pe_n > TPJB_IO_TRANSIENT_MAX_PAD_STATES)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient: %d pad states, at most %d",
                      a->pe_n, TPJB_IO_TRANSIENT_MAX_PAD_STATES);
  tpjb__transient_resolution(&a->run, a->tr);
  return TPJB_SUCCESS;
}

/* What the engine does not run yet (the hook the rotor transient connects
 * to). */
static int supported(const tpjb_analysis_transient *a, tpjb_ctx *ctx) {
  const tpjb_io_transient *t = &a->run.t;
  if (t->rotor_case)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient: a rotor case runs with tpjb_analysis_transient_rotor_run "
                      "(this driver runs a bearing case's rigid journal)");
  if (t->n_speed > TPJB_TRANSIENT_MAX_SPEEDS)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient.speed: %d points, at most %d",
                      t->n_speed, TPJB_TRANSIENT_MAX_SPEEDS);
  if (t->n_forces > TPJB_TRANSIENT_MAX_FORCES)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient.forces: %d forces, at most %d",
                      t->n_forces, TPJB_TRANSIENT_MAX_FORCES);
  if (a->c.operating.given_position)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "operating.journal_position: a transient moves the journal under "
                      "a load: give operating.load instead");
  return TPJB_SUCCESS;
}

int tpjb_analysis_transient_run(const tpjb_case *c, const tpjb_io_transient *t,
                                const tpjb_analysis_transient_request *rq,
                                tpjb_analysis_transient **out, tpjb_ctx *ctx) {
  *out = NULL;
  if (!c || !t || !rq)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient: NULL argument");
  if (!t->present)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient: the case has no transient section (add one with at "
                      "least  transient: {duration: 0.1 s}, or --set "
                      "transient.duration=0.1)");
  if (rq->resume && !rq->dir)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient: --resume needs the results "
                                           "folder (-o DIR)");
  tpjb_analysis_transient *a = calloc(1, sizeof *a);
  if (!a) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "transient: out of memory");
  *out = a;
  tpjb__transient_run *R = &a->run;
  a->c = *c;
  R->t = *t;
  R->rq = *rq;
  R->ctx = ctx;
  R->k_last = -1;
  a->wall0 = tpjb_wall_time();
  int st = supported(a, ctx);
  if (st) return st;
  /* the case at the first speed */
  a->c.operating.speed = tpjb_io_transient_speed_at(t, 0.0);
  const tpjb_pad_params *p0 = &a->c.bearing.pads[0];
  a->Cref = a->c.bearing.type == TPJB_BEARING_TILTING_PAD ? p0->Cp * (1.0 - p0->preload)
                                                          : p0->Cp;
  a->res = malloc(sizeof *a->res);
  if (!a->res) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "transient: out of memory");
  double wall_build = tpjb_wall_time();
  if ((st = build(a, ctx))) return st;
  wall_build = tpjb_wall_time() - wall_build;
  const int n = a->map->n;
  if (n > TPJB_IO_TRANSIENT_MAX_STATE)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient: %d states, at most %d", n,
                      TPJB_IO_TRANSIENT_MAX_STATE);
  R->n = n;
  tpjb__transient_samples(R);
  /* the layout: one bearing, "journal" */
  memset(&R->lay, 0, sizeof R->lay);
  R->lay.n_bearings = 1;
  snprintf(R->lay.bearing[0], sizeof R->lay.bearing[0], "journal");
  R->lay.n_pads[0] = tpjb_system_n_pads(a->S);
  R->lay.n_grooves[0] = tpjb_transient_n_grooves(a->tr, 0); /* supply.md §6 */
  R->lay.samples_expansion = tpjb_transient_samples_expanded(a->tr); /* T17 */
  if ((st = tpjb_io_transient_block_init(&R->blk, &R->lay, (int)R->seg + 1, ctx)))
    return st;
  /* the orbit window: whole revolutions at the final speed, the journal */
  if ((st = tpjb__transient_ring_init(R, 1))) return st;

  /* the initial state, or the checkpoint's */
  char hash[17];
  case_hash(&a->c, &R->t, hash, ctx);
  double x0[TPJB_SYSTEM_MAX_DOFS], v0[TPJB_SYSTEM_MAX_DOFS];
  long k_start = 0;
  if (rq->resume) {
    if ((st = tpjb__transient_resume(R, hash, x0, v0, &k_start))) return st;
    if ((st = history_restore(a, ctx))) return st;
    /* the plant at the checkpoint (supply.md §6) */
    if ((st = tpjb__transient_plant_resumed(R, a->plant_n, a->plant_a))) return st;
    if (R->ck.n_pad_states != a->pe_n) /* T18 */
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "%s/checkpoint: %d pad states, the case has %d: run without "
                        "--resume", rq->dir, R->ck.n_pad_states, a->pe_n);
    memcpy(a->pe_a, R->ck.pad_states, sizeof(double) * (size_t)a->pe_n);
  } else {
    memset(&R->ck, 0, sizeof R->ck);
    if (t->initial == TPJB_TRANSIENT_INITIAL_REST) {
      memset(x0, 0, sizeof x0); /* the centre, pads untilted */
    } else {
      tpjb_transient_base_state(a->tr, x0);
    }
    memset(v0, 0, sizeof v0);
    for (int i = 0; i < n; i++) {
      tpjb_dof_kind kd = a->map->dof[i].kind;
      if (kd == TPJB_DOF_X) x0[i] += t->displacement[0], v0[i] += t->velocity[0];
      if (kd == TPJB_DOF_Y) x0[i] += t->displacement[1], v0[i] += t->velocity[1];
    }
    if (rq->dir && (st = tpjb_io_transient_h5_open(rq->dir, &R->lay, -1, &R->h5, ctx)))
      return st;
  }
  snprintf(R->ck.case_hash, sizeof R->ck.case_hash, "%s", hash);

  /* the segments */
  long segments = 0;
  int stopped = 0;
  st = TPJB_SUCCESS;
  for (long ks = k_start; ks < R->k_total && !stopped; ks += R->seg) {
    long ke = ks + R->seg < R->k_total ? ks + R->seg : R->k_total;
    double wall_seg = tpjb_wall_time();
    if (ks > k_start) { /* the first segment's bearing is built above */
      if ((st = build(a, ctx))) break;
      if ((st = history_restore(a, ctx))) break;
      /* the plant continues from the last sample (supply.md §6) */
      if (a->plant_n) tpjb_transient_set_plant_start(a->tr, a->plant_a);
      if (a->pe_n) tpjb_transient_set_pad_start(a->tr, a->pe_a); /* T18 */
      wall_build = 0.0;
    }
    R->k0 = ks;
    R->skip_first = ks > 0;
    if (ks > 0) R->k0 = ks + 1, R->blk.n = 0;
    /* a resumed run's first sample is the checkpoint's: its state with
     * the pads' films (the output's until a segment is done), then the
     * bearing built anew so that the segment starts as an uninterrupted
     * run's does */
    if (ks > 0 && ks == k_start) {
      if ((st = evaluate(a, (double)ks * R->dt, x0, v0)) < 0) break;
      fill_state(a, R->t_last, x0, v0, NULL, &a->final);
      a->final_ck = a->final;
      if ((st = build(a, ctx))) break;
      if ((st = history_restore(a, ctx))) break;
      if (a->plant_n) tpjb_transient_set_plant_start(a->tr, a->plant_a);
      if (a->pe_n) tpjb_transient_set_pad_start(a->tr, a->pe_a); /* T18 */
    }
    tpjb_transient_stats ts;
    if (rq->stop && *rq->stop) {
      stopped = 1;
      break;
    }
    st = tpjb_transient_integrate(a->tr, (double)ks * R->dt, x0, v0, (double)ke * R->dt,
                                  R->dt, on_sample, a, &ts, ctx);
    if (st < 0) {
      st = tpjb__transient_failed(R, st, ks);
      break;
    }
    if (R->k_last < ke) { /* stopped at a sample by the caller */
      stopped = 1;
      R->ck.steps += ts.steps;
      R->ck.wall += ts.wall;
      break;
    }
    /* the last sample's pads (each pad's force and extremes for the
     * final state): one evaluation per segment */
    if (R->k_last >= 0) {
      if ((st = evaluate(a, R->t_last, R->x, R->v)) < 0) break;
      ts.residuals++;
      fill_state(a, R->t_last, R->x, R->v, NULL, &a->final);
      a->final.supply = a->supply;
    }
    segments++;
    ts.wall = tpjb_wall_time() - wall_seg + wall_build; /* with the build */
    tpjb__transient_plant_keep(R, a->plant_n, a->plant_a);
    R->ck.n_pad_states = a->pe_n; /* T18 */
    if (a->pe_n) memcpy(R->ck.pad_states, a->pe_a, sizeof(double) * (size_t)a->pe_n);
    st = tpjb__transient_commit(R, &ts, history_save, a);
    a->final_ck = a->final;
    if (st) break;
    memcpy(x0, R->x, sizeof(double) * (size_t)n);
    memcpy(v0, R->v, sizeof(double) * (size_t)n);
  }
  if (stopped) { /* the output stays at the last checkpoint */
    R->k_last = R->ck.samples ? R->ck.samples - 1 : -1;
    R->t_last = R->ck.t;
    a->final = a->final_ck;
  }
  fill_doc(a, stopped || st < 0, segments); /* a failed run did not complete */
  return st;
}
