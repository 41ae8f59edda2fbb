/* tpjb analysis: `tpjb transient` of a rotor case (analysis.h,
 * docs/theory/transient.md T13): the rotor of the case on its supports
 * (as tpjb rotor builds it), its static solution at the first speed, the
 * transient on it (tpjb_transient_rotor_create, full or Craig-Bampton
 * reduced as transient.rotor_reduction says) under the section's speed
 * profile and forces, integrated segment by segment as the bearing-case
 * driver does (transient_run.c): the rotor built and solved anew at the
 * start of every segment, so that a resumed run does the same arithmetic
 * as an uninterrupted one. The response nodes (analysis.response_at) go
 * to /nodes/<node>/x, y of DIR/transient.h5, every BEARING support's
 * journal and film to /bearings/<name>/..., the state to DIR/checkpoint;
 * at the end the 1x orbit of each response node over the last
 * revolutions, in the keys of tpjb rotor's unbalance_response. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "transient_common.h"

#define RPM TPJB__RPM
#define MAXN TPJB_IO_TRANSIENT_MAX_NODES
#define MAXB TPJB_IO_TRANSIENT_MAX_BEARINGS
_Static_assert(MAXB * TPJB_SUPPLY_MAX_STATE <= TPJB_IO_TRANSIENT_MAX_PLANT,
               "the checkpoint holds every bearing's plant");

struct tpjb_analysis_transient_rotor {
  tpjb__transient_run run; /* first: the drivers' common state */
  tpjb_io_rotor_case *rc;
  tpjb_case c; /* the summary's name and model */
  tpjb_rotor *r;
  tpjb_transient *tr;
  tpjb_transient_params tp;
  int support[MAXB]; /* support index of each bearing of the layout */
  tpjb_io_transient_orbit orbit[MAXN];
  tpjb_transient_reduction_report rep;
  double Cref[MAXB];                    /* m, each bearing's e / Cref */
  tpjb_io_transient_state final[MAXB];  /* each bearing at the last sample */
  tpjb_io_transient_state final_ck[MAXB]; /* at the last checkpoint */
  int have_final, have_final_ck;
  /* the bearings' supply plants' states at the last sample, the next
   * segment's start (docs/theory/supply.md §6); plant_n 0: none */
  int plant_n;
  double plant_a[MAXB * TPJB_SUPPLY_MAX_STATE];
  /* the TEHD pads' modal states at the last sample (transient.md T18) */
  int pe_n;
  double pe_a[TPJB_IO_TRANSIENT_MAX_PAD_STATES];
};
typedef struct tpjb_analysis_transient_rotor run;

void tpjb_analysis_transient_rotor_destroy(tpjb_analysis_transient_rotor **ap) {
  if (!ap || !*ap) return;
  run *a = *ap;
  tpjb__transient_run_free(&a->run);
  tpjb_transient_destroy(&a->tr);
  tpjb_rotor_destroy(&a->r);
  free(a->rc);
  free(a);
  *ap = NULL;
}

const tpjb_io_transient_doc *
tpjb_analysis_transient_rotor_doc(const tpjb_analysis_transient_rotor *a) {
  return a ? &a->run.doc : NULL;
}

/* The hash of what a run computes: each bearing support's case as read,
 * the rotor's numbers and the section's. */
static void case_hash(const run *a, char out[17]) {
  unsigned long long h = TPJB_IO_HASH_START;
  const tpjb_rotor_params *p = &a->rc->rotor;
  char buf[512];
  for (int s = 0; s < p->n_supports; s++) {
    if (p->supports[s].kind == TPJB_SUPPORT_BEARING) {
      char *js = tpjb_io_case_json(&p->supports[s].bearing, a->run.ctx);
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
  for (int u = 0; u < p->n_unbalance; u++) {
    int n = snprintf(buf, sizeof buf, "%a %a %a", p->unbalance[u].at, p->unbalance[u].amount,
                     p->unbalance[u].phase);
    h = tpjb_io_hash(h, buf, (size_t)n);
  }
  const tpjb_io_transient *t = &a->run.t;
  int n = snprintf(buf, sizeof buf, "%a %a %d %d %a %a %a %d %a %a %ld %d %d %a",
                   t->duration, t->output_interval, t->n_speed, (int)t->initial,
                   t->checkpoint_interval, t->rtol, t->atol, t->orbit_revolutions,
                   t->reduction_cutoff, 0.0, t->max_steps, t->n_forces, t->rotor_reduction,
                   0.0);
  h = tpjb_io_hash(h, buf, (size_t)n);
  n = snprintf(buf, sizeof buf, "%a %a %a %a %a", t->displacement[0], t->displacement[1],
               t->velocity[0], t->velocity[1], t->perturbation_at);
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
  for (int j = 0; j < a->run.lay.n_nodes; j++) {
    n = snprintf(buf, sizeof buf, "%d", a->run.lay.node[j]);
    h = tpjb_io_hash(h, buf, (size_t)n);
  }
  snprintf(out, 17, "%016llx", h);
}

/* The rotor at the first speed, its static solution and the transient on
 * it, built anew at the start of every segment. */
static int build(run *a) {
  tpjb_transient_destroy(&a->tr);
  tpjb_rotor_destroy(&a->r);
  tpjb_ctx *ctx = a->run.ctx;
  int st = tpjb_rotor_create(&a->rc->rotor, ctx, &a->r);
  if (!st) st = tpjb_rotor_set_speed(a->r, tpjb_io_transient_speed_at(&a->run.t, 0.0), ctx);
  if (!st) st = tpjb_transient_rotor_create(a->r, &a->tp, ctx, &a->tr);
  if (!st) a->rep = *tpjb_transient_reduction(a->tr);
  if (!st) tpjb__transient_resolution(&a->run, a->tr);
  if (!st && tpjb_transient_n_pad_states(a->tr) > TPJB_IO_TRANSIENT_MAX_PAD_STATES)
    st = TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient: %d pad states, at most %d (T18)",
                    tpjb_transient_n_pad_states(a->tr), TPJB_IO_TRANSIENT_MAX_PAD_STATES);
  return st;
}

/* Bearing i's state at the sample (the keys of tpjb run's summary): its
 * journal relative to the pedestal, the film's force and extremes, each
 * pad's coordinates, force and extremes from the sample's evaluation; the
 * attitude angle from the direction the film pushes against (the load it
 * carries) to the journal. */
static void final_of(const run *a, int i, double tk, const tpjb_transient_sample *smp,
                     tpjb_io_transient_state *s) {
  const tpjb_transient_film *f = &smp->film[i];
  const tpjb_rotor_support *sp = &a->rc->rotor.supports[a->support[i]];
  const tpjb_case *bc = &sp->bearing;
  const double *xb = NULL, *vb = NULL;
  const tpjb_pad_eval *ev = NULL;
  int pad0 = 0;
  const tpjb_system_map *m = tpjb_transient_bearing_map(a->tr, i, &pad0);
  tpjb_transient_bearing_last(a->tr, i, &xb, &vb, &ev);
  memset(s, 0, sizeof *s);
  s->t = tk;
  s->speed = smp->speed;
  /* the bearing's supply plant at the sample (supply.md §6; n = 0: none) */
  if (tpjb_transient_n_grooves(a->tr, i) > 0 && tpjb_transient_supply(a->tr, i, &s->supply))
    s->supply.n = 0;
  s->journal[0] = f->journal[0];
  s->journal[1] = f->journal[1];
  s->force[0] = f->force[0];
  s->force[1] = f->force[1];
  s->h_min = f->h_min;
  s->p_max = f->p_max;
  const double e = hypot(s->journal[0], s->journal[1]);
  s->eccentricity_ratio = e / a->Cref[i];
  const double W[2] = {-f->force[0], -f->force[1]};
  if (hypot(W[0], W[1]) > 0 && e > 0)
    s->attitude_angle = a->rc->rotor.direction *
                        atan2(W[0] * s->journal[1] - W[1] * s->journal[0],
                              W[0] * s->journal[0] + W[1] * s->journal[1]);
  s->n_pads = a->run.lay.n_pads[i];
  for (int d = 0; m && xb && d < m->n; d++) {
    const tpjb_system_dof *dof = &m->dof[d];
    if (dof->kind == TPJB_DOF_X) s->velocity[0] = vb[d];
    if (dof->kind == TPJB_DOF_Y) s->velocity[1] = vb[d];
    if (dof->pad < 0 || dof->pad >= s->n_pads) continue;
    if (dof->kind == TPJB_DOF_TILT) s->tilt[dof->pad] = xb[d];
    if (dof->kind == TPJB_DOF_PIVOT) s->pivot[dof->pad] = xb[d];
    if (dof->kind == TPJB_DOF_PITCH) s->pitch[dof->pad] = xb[d];
  }
  for (int p = 0; p < s->n_pads; p++) {
    const tpjb_pad_params *pp = &bc->bearing.pads[p];
    s->pivot_angle[p] = pp->theta_lead + bc->operating.direction * pp->offset * pp->arc;
    if (!ev) continue;
    s->pad_force[p][0] = ev[p].Q[TPJB_Q_EX];
    s->pad_force[p][1] = ev[p].Q[TPJB_Q_EY];
    s->pad_h_min[p] = ev[p].h_min;
    s->pad_p_max[p] = ev[p].p_max;
  }
}

static int on_sample(const tpjb_transient_sample *smp, void *user) {
  run *a = user;
  tpjb__transient_run *R = &a->run;
  if (R->skip_first) {
    R->skip_first = 0;
    return 0;
  }
  a->plant_n = tpjb_transient_n_plant_states(a->tr);
  if (a->plant_n > 0 && a->plant_n <= MAXB * TPJB_SUPPLY_MAX_STATE)
    tpjb_transient_plant_states(a->tr, a->plant_a);
  a->pe_n = tpjb_transient_n_pad_states(a->tr); /* T18 */
  if (a->pe_n > 0 && a->pe_n <= TPJB_IO_TRANSIENT_MAX_PAD_STATES)
    tpjb_transient_pad_states(a->tr, a->pe_a);
  tpjb_io_transient_block *b = &R->blk;
  const long k = R->k0 + b->n;
  const double tk = (double)k * R->dt;
  const int r = b->n, nb = R->lay.n_bearings;
  b->time[r] = tk;
  b->speed_rpm[r] = RPM(smp->speed);
  int off = 0;
  for (int i = 0; i < nb; i++) {
    const tpjb_transient_film *f = &smp->film[i];
    size_t q = (size_t)r * nb + i;
    b->journal_x[q] = f->journal[0];
    b->journal_y[q] = f->journal[1];
    b->force_x[q] = f->force[0];
    b->force_y[q] = f->force[1];
    b->h_min[q] = f->h_min;
    b->p_max[q] = f->p_max;
    /* the pads' coordinates of the bearing's map (held ones 0) */
    int pad0 = 0;
    const tpjb_system_map *m = tpjb_transient_bearing_map(a->tr, i, &pad0);
    for (int p = 0; p < R->lay.n_pads[i]; p++) {
      size_t w = (size_t)r * b->pads_total + off + p;
      b->tilt[w] = b->pitch[w] = b->pivot[w] = 0.0;
    }
    int j = pad0;
    for (int d = 0; m && d < m->n; d++) {
      const tpjb_system_dof *dof = &m->dof[d];
      if (dof->kind == TPJB_DOF_X || dof->kind == TPJB_DOF_Y || dof->kind == TPJB_DOF_AX ||
          dof->kind == TPJB_DOF_AY)
        continue;
      size_t w = (size_t)r * b->pads_total + off + dof->pad;
      if (dof->kind == TPJB_DOF_TILT) b->tilt[w] = smp->x[j];
      if (dof->kind == TPJB_DOF_PIVOT) b->pivot[w] = smp->x[j];
      if (dof->kind == TPJB_DOF_PITCH) b->pitch[w] = smp->x[j];
      j++;
    }
    off += R->lay.n_pads[i];
  }
  for (int i = 0, g0 = 0; i < nb; i++) { /* the plants' grooves (supply.md §6) */
    const int ng = R->lay.n_grooves[i];
    tpjb_supply_plant_state ps;
    if (ng <= 0) continue;
    /* a bearing with grooves has a plant: its state cannot be missing */
    if (tpjb_transient_supply(a->tr, i, &ps) || ps.n != ng)
      return TPJB_ERROR(a->run.ctx, TPJB_ERR_INTERNAL, "bearing %d: no supply plant state", i + 1);
    tpjb__transient_grooves_put(b, r, g0, ng, &ps);
    g0 += ng;
  }
  for (int i = 0; i < nb; i++) final_of(a, i, tk, smp, &a->final[i]);
  a->have_final = 1;
  for (int j = 0; j < R->lay.n_nodes; j++) {
    double q[4];
    tpjb_transient_rotor_node(a->tr, smp->x, R->lay.node[j], q);
    b->node_x[(size_t)r * R->lay.n_nodes + j] = q[0];
    b->node_y[(size_t)r * R->lay.n_nodes + j] = q[1];
  }
  b->n++;
  return tpjb__transient_sampled(R, tk, k, smp->n, smp->x, smp->v);
}

static void fill_doc(run *a, int stopped, long segments) {
  tpjb__transient_run *R = &a->run;
  tpjb__transient_doc_fill(R, &a->c, stopped, segments);
  tpjb_io_transient_doc *d = &R->doc;
  d->final = NULL;
  d->n_finals = R->k_last >= 0 && a->have_final ? R->lay.n_bearings : 0;
  d->finals = a->final;
  d->final_names = (const char (*)[32])R->lay.bearing;
  d->orbits = a->orbit;
  d->rotor = 1;
  d->reduced = a->rep.reduced;
  d->n_full = a->rep.n_full;
  d->n_reduced = a->rep.n_reduced;
  d->n_modes = a->rep.n_modes;
  d->n_compared = a->rep.n_compared;
  d->cutoff = a->rep.cutoff;
  d->reduction_error = a->rep.max_error;
  d->reduction_freq_error = a->rep.freq_error;
  if (!stopped && R->k_last >= 0 && R->n_ring > 0) {
    for (int j = 0; j < R->lay.n_nodes; j++) {
      tpjb_io_transient_orbit *o = &a->orbit[j];
      tpjb__transient_orbit(R, j, a->rc->rotor.direction, o);
      snprintf(o->name, sizeof o->name, "node %d", R->lay.node[j]);
      o->node = R->lay.node[j];
      o->z = R->lay.node_z[j];
    }
    d->n_orbits = a->orbit[0].samples > 1 ? R->lay.n_nodes : 0;
  }
}

/* The index in the state of rotor node `node`'s coordinate d (X 0, Y 1):
 * the state coordinate that alone gives it (a free DOF of the full model,
 * a boundary DOF of a Craig-Bampton reduction); -1 when none does. */
static int node_coordinate(const run *a, int node, int d) {
  const int n = a->run.n;
  double e[TPJB_IO_TRANSIENT_MAX_STATE], q[4];
  memset(e, 0, sizeof(double) * (size_t)n);
  int found = -1;
  for (int i = 0; i < n; i++) {
    e[i] = 1.0;
    if (tpjb_transient_rotor_node(a->tr, e, node, q)) return -1;
    e[i] = 0.0;
    if (q[d] == 0.0) continue;
    if (q[d] != 1.0 || found >= 0) return -1;
    found = i;
  }
  return found;
}

/* The initial state (transient.md T13): the static solution at the first
 * speed (initial: equilibrium) or the rotor undeflected on the bearing
 * centres with the pads untilted (initial: rest), at rest; then the
 * perturbation's displacement and velocity on the node at perturbation.at
 * (its X, Y coordinates of the state). */
static int initial_state(run *a, double *x0, double *v0) {
  const tpjb_io_transient *t = &a->run.t;
  const int n = a->run.n;
  tpjb_ctx *ctx = a->run.ctx;
  if (t->initial == TPJB_TRANSIENT_INITIAL_REST) memset(x0, 0, sizeof(double) * (size_t)n);
  else tpjb_transient_base_state(a->tr, x0);
  memset(v0, 0, sizeof(double) * (size_t)n);
  if (isnan(t->perturbation_at)) return TPJB_SUCCESS;
  const int node = tpjb_rotor_node_at(a->r, t->perturbation_at);
  if (node < 0)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient.perturbation.at: no rotor node at %g m (a node: a section "
                      "end, disc, bearing, unbalance, load or added-mass end)",
                      t->perturbation_at);
  for (int d = 0; d < 2; d++) {
    const int i = node_coordinate(a, node, d);
    if (i < 0)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "transient.perturbation.at: node %d at %g m does not move (a rigid "
                        "support holds it)", node, tpjb_rotor_node_z(a->r, node));
    x0[i] += t->displacement[d];
    v0[i] += t->velocity[d];
  }
  return TPJB_SUCCESS;
}

/* The engine's "bearing K: " (1-based, a closed film) named as the case
 * names it. */
static void name_bearing(run *a) {
  tpjb_ctx *ctx = a->run.ctx;
  const char *m = tpjb_ctx_message(ctx);
  const char *p = strstr(m, "bearing ");
  int k = 0, len = 0;
  if (!p || sscanf(p, "bearing %d: %n", &k, &len) != 1 || len <= 0 || k < 1 ||
      k > a->run.lay.n_bearings)
    return;
  char msg[1024];
  snprintf(msg, sizeof msg, "%.*sbearing %s: %s", (int)(p - m), m, a->run.lay.bearing[k - 1],
           p + len);
  TPJB_ERROR(ctx, tpjb_ctx_status(ctx), "%s", msg);
}

static int refuse(const run *a, tpjb_ctx *ctx) {
  const tpjb_io_transient *t = &a->run.t;
  if (t->n_speed > TPJB_TRANSIENT_MAX_SPEEDS)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient.speed: %d points, at most %d",
                      t->n_speed, TPJB_TRANSIENT_MAX_SPEEDS);
  if (t->n_forces > TPJB_TRANSIENT_MAX_FORCES)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient.forces: %d forces, at most %d",
                      t->n_forces, TPJB_TRANSIENT_MAX_FORCES);
  if ((t->displacement[0] || t->displacement[1] || t->velocity[0] || t->velocity[1]) &&
      isnan(t->perturbation_at))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient.perturbation: a rotor case perturbs a node: give its "
                      "position along the rotor with  at:");
  if (!isnan(t->perturbation_at) && t->n_forces >= TPJB_TRANSIENT_MAX_FORCES)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient.forces: with a perturbation at a node, at most %d forces",
                      TPJB_TRANSIENT_MAX_FORCES - 1);
  if (t->journal_mass > 0)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient.journal_mass: only in a bearing case (the rotor has its mass)");
  int nb = 0;
  for (int s = 0; s < a->rc->rotor.n_supports; s++)
    if (a->rc->rotor.supports[s].kind == TPJB_SUPPORT_BEARING) nb++;
  if (nb > MAXB)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient: %d bearings, at most %d", nb, MAXB);
  if (a->rc->analysis.n_response > MAXN)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "analysis.response_at: %d nodes, at most %d",
                      a->rc->analysis.n_response, MAXN);
  return TPJB_SUCCESS;
}

int tpjb_analysis_transient_rotor_run(const tpjb_io_rotor_case *rc, const tpjb_io_transient *t,
                                      const tpjb_analysis_transient_request *rq,
                                      tpjb_analysis_transient_rotor **out, tpjb_ctx *ctx) {
  *out = NULL;
  if (!rc || !t || !rq) return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient: NULL argument");
  if (!t->present)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient: the case has no transient section");
  if (rq->resume && !rq->dir)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient: --resume needs the results folder (-o DIR)");
  run *a = calloc(1, sizeof *a);
  if (!a) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "transient: out of memory");
  *out = a;
  tpjb__transient_run *R = &a->run;
  a->rc = malloc(sizeof *a->rc);
  if (!a->rc) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "transient: out of memory");
  *a->rc = *rc;
  R->t = *t;
  R->rq = *rq;
  R->ctx = ctx;
  R->k_last = -1;
  int st = refuse(a, ctx);
  if (st) return st;
  /* the summary's case: the rotor case's name, its first bearing's model */
  for (int s = 0; s < rc->rotor.n_supports; s++)
    if (rc->rotor.supports[s].kind == TPJB_SUPPORT_BEARING) {
      a->c = rc->rotor.supports[s].bearing;
      break;
    }
  snprintf(a->c.name, sizeof a->c.name, "%s", rc->name);
  tpjb__transient_params_of(t, &a->tp);
  if (!isnan(t->perturbation_at)) {
    /* the perturbed node a coordinate of the model: a force of amplitude 0
     * there keeps it in the Craig-Bampton boundary (transient.md T13) */
    tpjb_transient_force *g = &a->tp.forces[a->tp.n_forces++];
    memset(g, 0, sizeof *g);
    g->at = t->perturbation_at;
  }
  /* each bearing's film closes at its roughness (T14) */
  for (int s = 0, b = 0; s < rc->rotor.n_supports; s++)
    if (rc->rotor.supports[s].kind == TPJB_SUPPORT_BEARING && b < TPJB_ROTOR_MAX_SUPPORTS)
      a->tp.h_closed[b++] = rc->rotor.supports[s].bearing.limits.roughness;
  double wall_build = tpjb_wall_time();
  if ((st = build(a))) return st;
  wall_build = tpjb_wall_time() - wall_build;
  R->n = tpjb_transient_n_state(a->tr);
  if (R->n > TPJB_IO_TRANSIENT_MAX_STATE)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient: %d states, at most %d (a Craig-Bampton reduction, "
                      "transient.rotor_reduction: craig_bampton, has fewer)",
                      R->n, TPJB_IO_TRANSIENT_MAX_STATE);
  tpjb__transient_samples(R);
  /* the layout: the BEARING supports by name, the response nodes */
  tpjb_io_transient_layout *L = &R->lay;
  memset(L, 0, sizeof *L);
  for (int s = 0; s < rc->rotor.n_supports; s++) {
    const tpjb_rotor_support *sp = &rc->rotor.supports[s];
    if (sp->kind != TPJB_SUPPORT_BEARING) continue;
    int b = L->n_bearings++;
    a->support[b] = s;
    if (sp->name[0]) snprintf(L->bearing[b], sizeof L->bearing[b], "%s", sp->name);
    else snprintf(L->bearing[b], sizeof L->bearing[b], "bearing %d", s + 1);
    L->n_pads[b] = sp->bearing.bearing.n_pads;
    L->n_grooves[b] = tpjb_transient_n_grooves(a->tr, b); /* supply.md §6 */
    const tpjb_pad_params *p0 = &sp->bearing.bearing.pads[0];
    a->Cref[b] = sp->bearing.bearing.type == TPJB_BEARING_TILTING_PAD
                     ? p0->Cp * (1.0 - p0->preload) : p0->Cp;
  }
  L->samples_expansion = tpjb_transient_samples_expanded(a->tr); /* T17 */
  if (L->n_bearings != tpjb_transient_n_bearings(a->tr))
    return TPJB_ERROR(ctx, TPJB_ERR_INTERNAL, "transient: %d bearings, the engine has %d",
                      L->n_bearings, tpjb_transient_n_bearings(a->tr));
  L->n_nodes = rc->analysis.n_response;
  for (int j = 0; j < L->n_nodes; j++) {
    L->node[j] = tpjb_rotor_node_at(a->r, rc->analysis.response_at[j]);
    L->node_z[j] = tpjb_rotor_node_z(a->r, L->node[j]);
  }
  if ((st = tpjb_io_transient_block_init(&R->blk, L, (int)R->seg + 1, ctx))) return st;
  if ((st = tpjb__transient_ring_init(R, L->n_nodes))) return st;
  char hash[17];
  case_hash(a, hash);
  double x0[TPJB_IO_TRANSIENT_MAX_STATE], v0[TPJB_IO_TRANSIENT_MAX_STATE];
  long k_start = 0;
  if (rq->resume) {
    if ((st = tpjb__transient_resume(R, hash, x0, v0, &k_start))) return st;
    /* the plants at the checkpoint (supply.md §6) */
    a->plant_n = tpjb_transient_n_plant_states(a->tr);
    if ((st = tpjb__transient_plant_resumed(R, a->plant_n, a->plant_a))) return st;
    if (a->plant_n > 0) tpjb_transient_set_plant_start(a->tr, a->plant_a);
    a->pe_n = tpjb_transient_n_pad_states(a->tr); /* T18 */
    if (R->ck.n_pad_states != a->pe_n)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "%s/checkpoint: %d pad states, the case has %d: run without "
                        "--resume", rq->dir, R->ck.n_pad_states, a->pe_n);
    memcpy(a->pe_a, R->ck.pad_states, sizeof(double) * (size_t)a->pe_n);
    if (a->pe_n > 0) tpjb_transient_set_pad_start(a->tr, a->pe_a);
  } else {
    memset(&R->ck, 0, sizeof R->ck);
    if ((st = initial_state(a, x0, v0))) return st;
    if (rq->dir && (st = tpjb_io_transient_h5_open(rq->dir, L, -1, &R->h5, ctx))) return st;
  }
  snprintf(R->ck.case_hash, sizeof R->ck.case_hash, "%s", hash);

  long segments = 0;
  int stopped = 0;
  st = TPJB_SUCCESS;
  for (long ks = k_start; ks < R->k_total && !stopped; ks += R->seg) {
    long ke = ks + R->seg < R->k_total ? ks + R->seg : R->k_total;
    double wall_seg = tpjb_wall_time();
    if (ks > k_start) {
      if ((st = build(a))) break;
      wall_build = 0.0;
      /* the plants continue from the last sample (supply.md §6) */
      if (a->plant_n > 0 && a->plant_n == tpjb_transient_n_plant_states(a->tr))
        tpjb_transient_set_plant_start(a->tr, a->plant_a);
      if (a->pe_n > 0 && a->pe_n == tpjb_transient_n_pad_states(a->tr)) /* T18 */
        tpjb_transient_set_pad_start(a->tr, a->pe_a);
    }
    R->k0 = ks;
    R->skip_first = ks > 0;
    if (ks > 0) R->k0 = ks + 1, R->blk.n = 0;
    if (rq->stop && *rq->stop) {
      stopped = 1;
      break;
    }
    tpjb_transient_stats ts;
    st = tpjb_transient_integrate(a->tr, (double)ks * R->dt, x0, v0, (double)ke * R->dt, R->dt,
                                  on_sample, a, &ts, ctx);
    if (st < 0) {
      name_bearing(a);
      st = tpjb__transient_failed(R, st, ks);
      break;
    }
    if (R->k_last < ke) {
      stopped = 1;
      R->ck.steps += ts.steps;
      R->ck.wall += ts.wall;
      break;
    }
    segments++;
    ts.wall = tpjb_wall_time() - wall_seg + wall_build;
    tpjb__transient_plant_keep(R, a->plant_n, a->plant_a);
    R->ck.n_pad_states = a->pe_n > 0 && a->pe_n <= TPJB_IO_TRANSIENT_MAX_PAD_STATES ? a->pe_n : 0;
    if (R->ck.n_pad_states)
      memcpy(R->ck.pad_states, a->pe_a, sizeof(double) * (size_t)a->pe_n);
    st = tpjb__transient_commit(R, &ts, NULL, NULL);
    memcpy(a->final_ck, a->final, sizeof a->final);
    a->have_final_ck = a->have_final;
    if (st) break;
    memcpy(x0, R->x, sizeof(double) * (size_t)R->n);
    memcpy(v0, R->v, sizeof(double) * (size_t)R->n);
  }
  if (stopped) {
    R->k_last = R->ck.samples ? R->ck.samples - 1 : -1;
    R->t_last = R->ck.t;
    memcpy(a->final, a->final_ck, sizeof a->final);
    a->have_final = a->have_final_ck;
  }
  fill_doc(a, stopped || st < 0, segments); /* a failed run did not complete */
  return st;
}
