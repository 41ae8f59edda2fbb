/* tpjb system: the map of degrees of freedom of a bearing, its residual
 * F(x, x', t) with dF/dx and dF/dx', and the pads' mass matrix.
 * docs/theory/equilibrium.md E1, docs/theory/coefficients.md D1-D3, D5-D8.
 *
 * Pads couple only through the journal: a pad row of dF/dx has entries in
 * the pad's own columns and the journal's, a journal row in every column;
 * both come from one tpjb_pad_evaluate per pad with the derivatives of the
 * map's coordinates (mask). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tpjb/pivot.h"
#include "tpjb/system.h"

struct tpjb_system {
  tpjb_ctx *ctx;
  int n_pads;
  tpjb_pad *pads[TPJB_MAX_PADS];        /* borrowed */
  tpjb_pad_params pp[TPJB_MAX_PADS];
  tpjb_pad_inertia inertia[TPJB_MAX_PADS];
  double R, L;
  int direction;
  double Cb;                            /* bearing clearance of pad 1 */
  tpjb_pad_conditions cond;
  double W[4];
  tpjb_system_load_fn load_fn;
  void *load_user;
  tpjb_system_state base;
  double t_commit;                      /* last commit (JFO history), NAN */
};

int tpjb_system_create(int n_pads, tpjb_pad *const *pads, tpjb_ctx *ctx,
                       tpjb_system **out) {
  if (!out || !pads || n_pads < 1 || n_pads > TPJB_MAX_PADS)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "system: %d pads, expected 1 to %d", n_pads,
                      TPJB_MAX_PADS);
  *out = NULL;
  for (int i = 0; i < n_pads; i++)
    if (!pads[i])
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "system: pad %d is NULL", i + 1);
  tpjb_system *s = tpjb_calloc(ctx, 1, sizeof *s);
  if (!s) return TPJB_ERR_NOMEM;
  s->ctx = ctx;
  s->n_pads = n_pads;
  const tpjb_film_geometry *g = tpjb_film_geometry_of(tpjb_pad_film(pads[0]));
  s->R = g->R;
  s->L = g->L;
  s->direction = g->direction;
  for (int i = 0; i < n_pads; i++) {
    s->pads[i] = pads[i];
    s->pp[i] = *tpjb_pad_params_of(pads[i]);
    tpjb_pad_inertia *in = &s->inertia[i];
    tpjb_system_pad_inertia(&s->pp[i], s->R, s->L, s->direction, in);
    if (s->pp[i].J_tilt > 0.0) in->J_tilt = s->pp[i].J_tilt; /* the case's */
    if (s->pp[i].J_pitch > 0.0) in->J_pitch = s->pp[i].J_pitch;
  }
  s->Cb = s->pp[0].Cp * (1.0 - s->pp[0].preload);
  s->t_commit = NAN;
  *out = s;
  return TPJB_SUCCESS;
}

void tpjb_system_destroy(tpjb_system **s) {
  if (!s || !*s) return;
  tpjb_free((*s)->ctx, *s);
  *s = NULL;
}

int tpjb_system_n_pads(const tpjb_system *s) { return s->n_pads; }
tpjb_pad *tpjb_system_pad(const tpjb_system *s, int i) {
  return i >= 0 && i < s->n_pads ? s->pads[i] : NULL;
}
long tpjb_system_factorizations(const tpjb_system *s) {
  long n = 0;
  for (int i = 0; i < s->n_pads; i++)
    n += tpjb_pad_reynolds_stats(s->pads[i])->factorizations;
  return n;
}

void tpjb_system_set_conditions(tpjb_system *s, const tpjb_pad_conditions *c) {
  s->cond = *c;
}
void tpjb_system_set_load(tpjb_system *s, const double *W,
                          tpjb_system_load_fn fn, void *user) {
  for (int k = 0; k < 4; k++) s->W[k] = W ? W[k] : 0.0;
  s->load_fn = fn;
  s->load_user = user;
}
void tpjb_system_load(const tpjb_system *s, double t, double W[4]) {
  if (s->load_fn) {
    s->load_fn(t, s->load_user, W);
    return;
  }
  memcpy(W, s->W, sizeof s->W);
}
void tpjb_system_set_state(tpjb_system *s, const tpjb_system_state *st) {
  s->base = *st;
}
const tpjb_system_state *tpjb_system_state_of(const tpjb_system *s) {
  return &s->base;
}
const tpjb_pad_conditions *tpjb_system_conditions(const tpjb_system *s) {
  return &s->cond;
}
int tpjb_system_direction(const tpjb_system *s) { return s->direction; }
void tpjb_system_inertia(const tpjb_system *s, int pad, tpjb_pad_inertia *out) {
  *out = s->inertia[pad];
}

static const char *const journal_names[4] = {"X", "Y", "AX", "AY"};
static const char *const pad_names[3] = {"tilt", "pivot", "pitch"};

static void add(tpjb_system_map *m, tpjb_dof_kind k, int pad, double xs,
                double fs) {
  tpjb_system_dof *d = &m->dof[m->n++];
  d->kind = k;
  d->pad = pad;
  d->x_scale = xs;
  d->f_scale = fs;
  if (pad < 0) snprintf(d->name, sizeof d->name, "%s", journal_names[k]);
  else /* pad < TPJB_MAX_PADS: at most "pad16.pivot" */
    snprintf(d->name, sizeof d->name, "pad%d.%s", (pad % 100) + 1,
             pad_names[k - TPJB_DOF_TILT]);
}

void tpjb_system_map_build(const tpjb_system *s,
                           const tpjb_system_map_spec *spec,
                           tpjb_system_map *map) {
  const double Fs = spec->force_scale > 0.0 ? spec->force_scale : 1.0;
  const double hl = 0.5 * s->L;
  map->n = 0;
  if (spec->journal) {
    add(map, TPJB_DOF_X, -1, s->Cb, Fs);
    add(map, TPJB_DOF_Y, -1, s->Cb, Fs);
  }
  if (spec->slopes) {
    add(map, TPJB_DOF_AX, -1, s->Cb / hl, Fs * hl);
    add(map, TPJB_DOF_AY, -1, s->Cb / hl, Fs * hl);
  }
  for (int i = 0; i < s->n_pads; i++) {
    const tpjb_pad_params *pp = &s->pp[i];
    if (!pp->tilt_free || spec->lock[i]) continue;
    const double Rp = s->R + pp->Cp + pp->thickness;
    add(map, TPJB_DOF_TILT, i, pp->Cp / Rp, Fs * s->R * pp->arc);
    if (tpjb_pivot_is_flexible(&pp->pivot))
      add(map, TPJB_DOF_PIVOT, i, pp->Cp, Fs);
    if (pp->pitch_free) add(map, TPJB_DOF_PITCH, i, pp->Cp / hl, Fs * hl);
  }
}

static double *slot(tpjb_system_state *st, const tpjb_system_dof *d) {
  return d->pad < 0 ? &st->journal[d->kind]
                    : &st->pad[d->pad][d->kind - TPJB_DOF_TILT];
}

void tpjb_system_gather(const tpjb_system_map *map,
                        const tpjb_system_state *st, double *x) {
  for (int v = 0; v < map->n; v++) {
    const tpjb_system_dof *d = &map->dof[v];
    x[v] = d->pad < 0 ? st->journal[d->kind]
                      : st->pad[d->pad][d->kind - TPJB_DOF_TILT];
  }
}
void tpjb_system_scatter(const tpjb_system_map *map, const double *x,
                         tpjb_system_state *st) {
  for (int v = 0; v < map->n; v++) *slot(st, &map->dof[v]) = x[v];
}
void tpjb_system_pad_q(const tpjb_system_state *st, int pad,
                       double q[TPJB_Q_COUNT]) {
  for (int k = 0; k < 4; k++) q[k] = st->journal[k];
  for (int k = 0; k < 3; k++) q[TPJB_Q_TILT + k] = st->pad[pad][k];
}

int tpjb_system_pad_evaluate(tpjb_system *s, int i, const double *q,
                             const double *qdot, unsigned what, unsigned mask,
                             tpjb_pad_eval *ev, tpjb_ctx *ctx) {
  int st = tpjb_pad_evaluate(s->pads[i], q, qdot, &s->cond, what, mask, ev,
                             ctx);
  if (st == TPJB_ERR_NO_SOLUTION) {
    char msg[1024];
    snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
    TPJB_ERROR(ctx, st, "pad %d: %s", i + 1, msg);
  }
  return st;
}

int tpjb_system_residual(tpjb_system *s, const tpjb_system_map *map,
                         const double *x, const double *xdot, double t,
                         double *F, double *dFdx, double *dFdxdot,
                         tpjb_pad_eval *ev, tpjb_ctx *ctx) {
  const int n = map->n;
  tpjb_system_state st = s->base, rate;
  if (x) tpjb_system_scatter(map, x, &st);
  if (xdot) {
    memset(&rate, 0, sizeof rate);
    tpjb_system_scatter(map, xdot, &rate);
  }
  /* derivative masks: the journal's coordinates for every pad, a pad's
   * own for it */
  unsigned jmask = 0, pmask[TPJB_MAX_PADS] = {0};
  for (int v = 0; v < n; v++) {
    const tpjb_system_dof *d = &map->dof[v];
    if (d->pad < 0) jmask |= 1u << d->kind;
    else pmask[d->pad] |= 1u << d->kind;
  }
  const unsigned what = (dFdx ? TPJB_PAD_JACOBIAN : 0u) |
                        (dFdxdot ? TPJB_PAD_DAMPING : 0u);
  for (int i = 0; i < s->n_pads; i++) {
    double q[TPJB_Q_COUNT], qd[TPJB_Q_COUNT];
    tpjb_system_pad_q(&st, i, q);
    if (xdot) tpjb_system_pad_q(&rate, i, qd);
    tpjb_pad_set_time(s->pads[i], t); /* JFO history (pad.h) */
    int e = tpjb_system_pad_evaluate(s, i, q, xdot ? qd : NULL, what,
                                     jmask | pmask[i], &ev[i], ctx);
    if (e < 0) return e;
  }
  double W[4];
  tpjb_system_load(s, t, W);
  /* F: equilibrium.md E1 (the sums in pad order, from the load) */
  if (F)
    for (int v = 0; v < n; v++) {
      const tpjb_system_dof *d = &map->dof[v];
      const int k = d->kind, i = d->pad;
      double val;
      if (i < 0) {
        val = W[k];
        for (int p = 0; p < s->n_pads; p++) val += ev[p].Q[k];
      } else {
        val = ev[i].Q[k];
        if (k == TPJB_DOF_PIVOT)
          val -= tpjb_pivot_force(&s->pp[i].pivot, st.pad[i][1], NULL);
        if (k == TPJB_DOF_TILT && s->pp[i].pivot.tilt_stiffness != 0.0)
          val -= s->pp[i].pivot.tilt_stiffness * st.pad[i][0]; /* P15 */
      }
      F[v] = val;
    }
  for (int pass = 0; pass < 2; pass++) {
    double *A = pass == 0 ? dFdx : dFdxdot;
    if (!A) continue;
    for (int v = 0; v < n; v++) {     /* row: force v */
      const int k = map->dof[v].kind, i = map->dof[v].pad;
      double kp = 0.0;                /* pivot stiffness (dF/dx only) */
      if (pass == 0 && k == TPJB_DOF_PIVOT)
        tpjb_pivot_force(&s->pp[i].pivot, st.pad[i][1], &kp);
      for (int w = 0; w < n; w++) {   /* column: coordinate w */
        const int l = map->dof[w].kind, iw = map->dof[w].pad;
        double dd = 0.0;
        if (i < 0) {
          if (iw < 0) {
            for (int p = 0; p < s->n_pads; p++)
              dd += pass == 0 ? ev[p].dQdq[k][l] : ev[p].dQdqdot[k][l];
          } else {
            dd = pass == 0 ? ev[iw].dQdq[k][l] : ev[iw].dQdqdot[k][l];
          }
        } else {
          if (iw < 0 || iw == i)
            dd = pass == 0 ? ev[i].dQdq[k][l] : ev[i].dQdqdot[k][l];
          if (pass == 0 && k == TPJB_DOF_PIVOT && w == v) dd -= kp;
          if (pass == 0 && k == TPJB_DOF_TILT && w == v)
            dd -= s->pp[i].pivot.tilt_stiffness;
        }
        A[v + n * w] = dd;
      }
    }
  }
  return TPJB_SUCCESS;
}

int tpjb_system_commit(tpjb_system *s, double t, tpjb_ctx *ctx) {
  for (int i = 0; i < s->n_pads; i++) {
    const int st = tpjb_pad_commit(s->pads[i], t, ctx);
    if (st < 0) return st;
  }
  s->t_commit = t;
  return TPJB_SUCCESS;
}

int tpjb_system_commit_state(tpjb_system *s, const tpjb_system_map *map,
                             const double *x, const double *xdot, double t,
                             tpjb_ctx *ctx) {
  tpjb_system_state st = s->base, rate;
  if (x) tpjb_system_scatter(map, x, &st);
  if (xdot) {
    memset(&rate, 0, sizeof rate);
    tpjb_system_scatter(map, xdot, &rate);
  }
  for (int i = 0; i < s->n_pads; i++) {
    double q[TPJB_Q_COUNT], qd[TPJB_Q_COUNT];
    tpjb_pad_eval ev;
    tpjb_system_pad_q(&st, i, q);
    if (xdot) tpjb_system_pad_q(&rate, i, qd);
    tpjb_pad_set_time(s->pads[i], t);
    int e = tpjb_system_pad_evaluate(s, i, q, xdot ? qd : NULL, 0u, 0u, &ev,
                                     ctx);
    if (e >= 0) e = tpjb_pad_commit(s->pads[i], t, ctx);
    if (e < 0) return e;
  }
  s->t_commit = t;
  return TPJB_SUCCESS;
}

double tpjb_system_commit_time(const tpjb_system *s) { return s->t_commit; }

void tpjb_system_forget(tpjb_system *s) {
  for (int i = 0; i < s->n_pads; i++) tpjb_pad_forget(s->pads[i]);
  s->t_commit = NAN;
}

void tpjb_system_mass(const tpjb_system *s, const tpjb_system_map *map,
                      const tpjb_pad_inertia *inertia, double *M) {
  const int n = map->n;
  for (int v = 0; v < n; v++) {
    const int a = map->dof[v].kind, i = map->dof[v].pad;
    for (int w = 0; w < n; w++) {
      const int e = map->dof[w].kind;
      double m = 0.0;
      if (i >= 0 && map->dof[w].pad == i) {
        const tpjb_pad_inertia *in = inertia ? &inertia[i] : &s->inertia[i];
        if (a == e)
          m = a == TPJB_DOF_TILT ? in->J_tilt
              : a == TPJB_DOF_PIVOT ? in->m : in->J_pitch;
        else if ((a == TPJB_DOF_TILT && e == TPJB_DOF_PIVOT) ||
                 (a == TPJB_DOF_PIVOT && e == TPJB_DOF_TILT))
          m = in->m_tp;
      }
      M[v + n * w] = m;
    }
  }
}

int tpjb_system_speed_derivative(tpjb_system *s, const tpjb_system_map *map,
                                 double *dFdW, double (*dQp)[TPJB_Q_COUNT],
                                 double *const *dp, tpjb_ctx *ctx) {
  double dQl[TPJB_MAX_PADS][TPJB_Q_COUNT];
  double (*dQ)[TPJB_Q_COUNT] = dQp ? dQp : dQl;
  for (int i = 0; i < s->n_pads; i++) {
    const int st = tpjb_pad_speed_sensitivity(s->pads[i], &s->cond, dp ? dp[i] : NULL,
                                              dQ[i], ctx);
    if (st < 0) return st;
  }
  /* the films' part of F only: the load and the pivot laws do not depend
   * on the speed */
  for (int v = 0; v < map->n; v++) {
    const int k = map->dof[v].kind, i = map->dof[v].pad;
    double d = 0.0;
    if (i < 0)
      for (int p = 0; p < s->n_pads; p++) d += dQ[p][k];
    else
      d = dQ[i][k];
    dFdW[v] = d;
  }
  return TPJB_SUCCESS;
}
