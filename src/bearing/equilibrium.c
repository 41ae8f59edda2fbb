/* tpjb bearing: pads of a bearing and the static equilibrium.
 * overview.md §8.1.
 *
 * Unknowns x: the journal centre (e_X, e_Y) unless it is given, and for
 * each tilting pad its tilt, its pivot deflection (flexible pivot) and its
 * pitch (when enabled). Residuals: the film force plus the load on the
 * journal, the tilt and pitch moments about each pivot, and each pivot's
 * film force minus its reaction. Newton on scaled variables with the exact
 * Jacobian of the discrete equations (Reynolds sensitivities on a frozen
 * cavitated set, pad.c), a step limit and a backtracking line search that
 * also rejects closed films and pads that lost their pressure wedge (the
 * spurious diverging-film root of overview.md §10).
 *
 * That coupled iteration is the fast path. A result it converges to is
 * accepted only when every loaded pad sits on a stable branch and every
 * pad held unloaded could not carry load at its lift-off tilt; otherwise,
 * and whenever it fails, the robust path solves the case again: each pad
 * brought to its own equilibrium at the journal position by a bracketed,
 * safeguarded Newton iteration on the lever of its pressure centre, and a
 * Newton iteration on the journal position alone with the stiffness of the
 * pads condensed into it (docs/theory/equilibrium.md E2-E4). */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tpjb/bearing.h"
#include "bearing_impl.h"

/* The unknowns are the entries of a map of the bearing system (system.h);
 * the residual and its Jacobian are the system's, scaled here. */
#define MAX_VARS TPJB_SYSTEM_MAX_DOFS

struct tpjb_bearing {
  tpjb_ctx *ctx;
  tpjb_case c;
  tpjb_lubricant *lub;
  int n_pads;
  tpjb_pad *pads[TPJB_MAX_PADS];
  tpjb_pad_eval ev[TPJB_MAX_PADS];
  int has_state;
  int frozen[TPJB_MAX_PADS];         /* unloaded pad: its DOFs held fixed */
  int held[TPJB_MAX_PADS];           /* tilting pad held at its state by the
                                        THD iteration (thd.md §1.3), solved
                                        as a fixed pad: c.bearing.pads[i]
                                        .tilt_free cleared meanwhile */
  int journal_fixed;                 /* journal held although the load is
                                        given (no journal unknowns) */
  tpjb_ctx *err;                     /* where the current solve reports */
  int half;                          /* pads hold the half z >= 0 */
  long seq_factorizations;           /* of the coarse solves (sequencing) */
  /* the coarse solution this bearing's cold solve started from (grid
   * sequencing), kept for the extrapolation of the next finer grid */
  int seq_ok, seq_nx, seq_nz;
  double seq_journal[2], seq_q[TPJB_MAX_PADS][3];
  int seq_frozen[TPJB_MAX_PADS];
  double journal[2];                 /* e_X, e_Y */
  double pad_q[TPJB_MAX_PADS][3];    /* tilt, pivot deflection, pitch */
  /* the bearing system (system.h) on the pads, and the unknown map */
  tpjb_system *sys;
  tpjb_system_map map;
  int nv;                            /* map.n */
  /* work */
  double J[MAX_VARS * MAX_VARS];
  double F[MAX_VARS];                /* the system's residual, N or N m */
  double r[MAX_VARS], dx[MAX_VARS], x0[MAX_VARS], x[MAX_VARS];
  /* truncated-SVD Newton step (LAPACK dgesvd), workspace sized once at
   * create: no allocation in the iterations */
  double sv[MAX_VARS], U[MAX_VARS * MAX_VARS], VT[MAX_VARS * MAX_VARS];
  double superb[MAX_VARS], tmp[MAX_VARS];
  double *lswork;
  lapack_int lslwork;
  int rank;
  struct tpjb__thd *thd;             /* THD state (thd.c), NULL for HD */
  void (*thd_destroy)(tpjb_bearing *); /* its destructor (set by thd.c) */
  /* unloaded pads and the robust path (E3, E4) */
  double force_scale;                /* Fs of build_map (residual scale) */
  double *wh;                        /* film thickness at the points of the
                                        largest pad, then Couette weights
                                        (lift-off tilt), n_wh each */
  size_t n_wh;
  int evaluated[TPJB_MAX_PADS];      /* the pad has been evaluated */
  int liftoff[TPJB_MAX_PADS];        /* the pad has a family of tilts with
                                        no pressure at all (E3) */
  double dpde[TPJB_MAX_PADS][3][2];  /* d(pad state)/d(journal) at the pad's
                                        equilibrium (robust path) */
  double save_journal[2], save_q[TPJB_MAX_PADS][3];
  int save_frozen[TPJB_MAX_PADS];
  int unstable[TPJB_MAX_PADS];       /* of the state found (check_state) */
};

struct tpjb__thd **tpjb__bearing_thd_slot(tpjb_bearing *b) { return &b->thd; }
void tpjb__bearing_set_thd_destroy(tpjb_bearing *b,
                                   void (*destroy)(tpjb_bearing *)) {
  b->thd_destroy = destroy;
}
tpjb_ctx *tpjb__bearing_ctx(const tpjb_bearing *b) { return b->ctx; }
const tpjb_lubricant *tpjb__bearing_lubricant(const tpjb_bearing *b) {
  return b->lub;
}

void tpjb_bearing_destroy(tpjb_bearing **b) {
  if (!b || !*b) return;
  tpjb_bearing *B = *b;
  if (B->thd_destroy) B->thd_destroy(B); /* the thermal client's state */
  tpjb_system_destroy(&B->sys);
  for (int i = 0; i < B->n_pads; i++) tpjb_pad_destroy(&B->pads[i]);
  tpjb_lubricant_destroy(&B->lub);
  tpjb_free(B->ctx, B->lswork);
  tpjb_free(B->ctx, B->wh);
  tpjb_free(B->ctx, B);
  *b = NULL;
}

const tpjb_case *tpjb_bearing_case(const tpjb_bearing *b) { return &b->c; }

/* HD film viscosity: at the supply temperature (docs/theory/README.md). */
static double hd_viscosity(const tpjb_bearing *B) {
  return tpjb_lubricant_viscosity(B->lub, tpjb_operating_supply_temperature(&B->c.operating), 0.0, NULL,
                                  NULL);
}

/* Film force scale mu omega R L (R/C_b)^2 of pad 1's bearing clearance. */
static double film_force_scale(const tpjb_bearing *B) {
  const tpjb_case *c = &B->c;
  const tpjb_pad_params *p0 = &c->bearing.pads[0];
  double RC = c->bearing.R / (p0->Cp * (1.0 - p0->preload));
  return hd_viscosity(B) * c->operating.speed * c->bearing.R * c->bearing.L *
         RC * RC;
}

/* Build the unknown map and scales for the current operating point: the
 * system's map (system.h) of the journal unless it is given or held, and
 * of every tilting pad that is neither frozen unloaded nor held. */
static void build_map(tpjb_bearing *B) {
  const tpjb_case *c = &B->c;
  double W = hypot(c->operating.load[0], c->operating.load[1]);
  double Fs = (!c->operating.given_position && W > 0.0) ? W
                                                        : film_force_scale(B);
  if (!(Fs > 0.0)) Fs = 1.0;
  B->force_scale = Fs;
  tpjb_system_map_spec spec;
  memset(&spec, 0, sizeof spec);
  spec.journal = !c->operating.given_position && !B->journal_fixed;
  spec.force_scale = Fs;
  for (int i = 0; i < B->n_pads; i++) spec.lock[i] = B->frozen[i] || B->held[i];
  tpjb_system_map_build(B->sys, &spec, &B->map);
  B->nv = B->map.n;
}

static double *state_slot(tpjb_bearing *B, int v) {
  const tpjb_system_dof *d = &B->map.dof[v];
  if (d->pad < 0) return &B->journal[d->kind == TPJB_DOF_X ? 0 : 1];
  return &B->pad_q[d->pad][d->kind - TPJB_DOF_TILT];
}

static void get_x(tpjb_bearing *B, double *x) {
  for (int v = 0; v < B->nv; v++) x[v] = *state_slot(B, v) / B->map.dof[v].x_scale;
}
static void set_x(tpjb_bearing *B, const double *x) {
  for (int v = 0; v < B->nv; v++) *state_slot(B, v) = x[v] * B->map.dof[v].x_scale;
}

static void pad_state(const tpjb_bearing *B, int i, double q[TPJB_Q_COUNT]) {
  q[TPJB_Q_EX] = B->journal[0];
  q[TPJB_Q_EY] = B->journal[1];
  q[TPJB_Q_AX] = B->c.operating.misalignment[0];
  q[TPJB_Q_AY] = B->c.operating.misalignment[1];
  q[TPJB_Q_TILT] = B->pad_q[i][0];
  q[TPJB_Q_PIVOT] = B->pad_q[i][1];
  q[TPJB_Q_PITCH] = B->pad_q[i][2];
}

static void conditions(const tpjb_bearing *B, tpjb_pad_conditions *cond) {
  const tpjb_case *c = &B->c;
  cond->omega = c->operating.speed;
  cond->mu = hd_viscosity(B);
  cond->rho = tpjb_lubricant_density(B->lub, tpjb_operating_supply_temperature(&c->operating), NULL);
  cond->p_side = c->model.p_ambient;
  cond->p_cav = c->model.p_cav;
  cond->cavitation = (int)c->model.cavitation;
}

/* The system's base state, conditions and load from the bearing's. */
static void sync_system(tpjb_bearing *B, const tpjb_pad_conditions *cond) {
  tpjb_system_state st;
  memset(&st, 0, sizeof st);
  st.journal[0] = B->journal[0];
  st.journal[1] = B->journal[1];
  st.journal[2] = B->c.operating.misalignment[0];
  st.journal[3] = B->c.operating.misalignment[1];
  memcpy(st.pad, B->pad_q, sizeof B->pad_q);
  tpjb_system_set_state(B->sys, &st);
  tpjb_system_set_conditions(B->sys, cond);
  const double W[4] = {B->c.operating.load[0], B->c.operating.load[1], 0.0, 0.0};
  tpjb_system_set_load(B->sys, W, NULL, NULL);
}

/* Start of the journal on flexible pivots (E2): the pivot deflections
 * that carry the load when the films are taken as rigid, the journal
 * pressing pad i's pivot by u_i = max(0, e.n_p,i): sum_i F_piv,i(u_i) n_p,i
 * = W, solved for e by Newton (a few iterations; a direction without
 * stiffness, the two-pad bearing's horizontal, is regularized). Only when
 * every pad is a tilting pad on a flexible pivot; returns 0 with e and u
 * set, or -1 (no start: the caller keeps the plain one). */
#define PIVOT_START_ITERS 40
static int pivot_start(const tpjb_bearing *B, double e[2],
                       double u[TPJB_MAX_PADS]) {
  const tpjb_case *c = &B->c;
  const double *W = c->operating.load;
  const double Wn = hypot(W[0], W[1]);
  double n[TPJB_MAX_PADS][2], k0 = 0.0;
  for (int i = 0; i < B->n_pads; i++) {
    const tpjb_pad_params *pp = &c->bearing.pads[i];
    if (!pp->tilt_free || !tpjb_pivot_is_flexible(&pp->pivot)) return -1;
    const double tp = pp->theta_lead + c->operating.direction * pp->offset * pp->arc;
    n[i][0] = cos(tp);
    n[i][1] = sin(tp);
    double k;
    tpjb_pivot_force(&pp->pivot, 0.0, &k);
    k0 = fmax(k0, k);
  }
  if (!(Wn > 0.0) || !(k0 > 0.0)) return -1;
  e[0] = W[0] / k0;
  e[1] = W[1] / k0;
  for (int it = 0; it < PIVOT_START_ITERS; it++) {
    double F[2] = {-W[0], -W[1]}, J[2][2] = {{0, 0}, {0, 0}};
    for (int i = 0; i < B->n_pads; i++) {
      const double ui = e[0] * n[i][0] + e[1] * n[i][1];
      if (!(ui > 0.0)) continue;
      double k;
      const double f = tpjb_pivot_force(&c->bearing.pads[i].pivot, ui, &k);
      for (int a = 0; a < 2; a++) {
        F[a] += f * n[i][a];
        for (int b = 0; b < 2; b++) J[a][b] += k * n[i][a] * n[i][b];
      }
    }
    if (hypot(F[0], F[1]) <= 1e-9 * Wn) {
      for (int i = 0; i < B->n_pads; i++)
        u[i] = fmax(0.0, e[0] * n[i][0] + e[1] * n[i][1]);
      return 0;
    }
    const double reg = 1e-9 * (J[0][0] + J[1][1]) + 1e-12 * k0;
    J[0][0] += reg;
    J[1][1] += reg;
    const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    if (!(det > 0.0)) return -1;
    double de0 = -(J[1][1] * F[0] - J[0][1] * F[1]) / det;
    double de1 = -(J[0][0] * F[1] - J[1][0] * F[0]) / det;
    e[0] += de0;
    e[1] += de1;
  }
  return -1;
}

/* Initial pad state: no deflection, and a tilt that puts a converging
 * wedge on the pad (slope at the pivot of -C_p max(m, 0.2) beta/2 per
 * radian of travel), the branch that carries load (overview.md §10). */
static void initial_state(tpjb_bearing *B) {
  const tpjb_case *c = &B->c;
  const tpjb_pad_params *p0 = &c->bearing.pads[0];
  double Cb = p0->Cp * (1.0 - p0->preload);
  if (c->operating.given_position) {
    B->journal[0] = c->operating.position[0];
    B->journal[1] = c->operating.position[1];
  } else {
    double W = hypot(c->operating.load[0], c->operating.load[1]);
    double f = c->bearing.type == TPJB_BEARING_FIXED ? 0.5 : 0.3;
    B->journal[0] = W > 0 ? f * Cb * c->operating.load[0] / W : 0.0;
    B->journal[1] = W > 0 ? f * Cb * c->operating.load[1] / W : 0.0;
  }
  double ep[2], up[TPJB_MAX_PADS];
  const int have_up = !c->operating.given_position && pivot_start(B, ep, up) == 0;
  if (have_up) {
    B->journal[0] += ep[0];
    B->journal[1] += ep[1];
  }
  int dir = c->operating.direction;
  memset(B->frozen, 0, sizeof B->frozen);
  for (int i = 0; i < B->n_pads; i++) {
    const tpjb_pad_params *pp = &c->bearing.pads[i];
    if (B->held[i]) continue;
    B->pad_q[i][0] = B->pad_q[i][1] = B->pad_q[i][2] = 0.0;
    if (!pp->tilt_free) continue;
    if (have_up) B->pad_q[i][1] = up[i];
    double tp = pp->theta_lead + dir * pp->offset * pp->arc;
    double Rp = c->bearing.R + pp->Cp + pp->thickness;
    double et = -B->journal[0] * sin(tp) + B->journal[1] * cos(tp); /* e.t_p */
    double m = pp->preload > 0.2 ? pp->preload : 0.2;
    B->pad_q[i][0] = (pp->Cp * m * 0.5 * pp->arc - dir * et) / Rp;
  }
  B->has_state = 1;
}

int tpjb_bearing_create(const tpjb_case *c, tpjb_ctx *ctx, tpjb_bearing **out) {
  int st;
  if (!c || !out)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "bearing: NULL argument");
  *out = NULL;
  st = tpjb_case_check(c, ctx);
  if (st < 0) return st;
  tpjb_bearing *B = tpjb_calloc(ctx, 1, sizeof *B);
  if (!B) return TPJB_ERR_NOMEM;
  B->ctx = ctx;
  B->err = ctx;
  B->c = *c;
  st = tpjb_lubricant_create(&c->lubricant, ctx, &B->lub);
  if (st < 0) goto fail;
  B->n_pads = c->bearing.n_pads;
  /* z-symmetry (overview.md §3: an optimisation only when the case is
   * symmetric): aligned journal, no pitch degree of freedom, even nz */
  B->half = c->mesh.z_symmetry && c->mesh.nz % 2 == 0 &&
            c->operating.misalignment[0] == 0.0 &&
            c->operating.misalignment[1] == 0.0;
  for (int i = 0; i < B->n_pads; i++)
    if (c->bearing.pads[i].pitch_free) B->half = 0;
  for (int i = 0; i < B->n_pads; i++) {
    st = tpjb_pad_create_half(&c->bearing.pads[i], c->bearing.R, c->bearing.L,
                              c->operating.direction, c->bearing.periodic,
                              c->mesh.nx, B->half ? c->mesh.nz / 2 : c->mesh.nz,
                              B->half, ctx, &B->pads[i]);
    if (st < 0) goto fail;
  }
  st = tpjb_system_create(B->n_pads, B->pads, ctx, &B->sys);
  if (st < 0) goto fail;
  {
    /* lift-off tilts (E3): work array for the film thickness at the points
     * of the largest pad; the zero-pressure family exists when the edge,
     * ambient and cavitation pressures are all 0 */
    size_t nmax = 1;
    for (int i = 0; i < B->n_pads; i++) {
      const tpjb_pad_params *pp = &c->bearing.pads[i];
      for (int at = TPJB_AT_CELLS; at <= TPJB_AT_ZFACES; at++) {
        size_t n = (size_t)tpjb_film_points(tpjb_pad_film(B->pads[i]),
                                            (tpjb_film_at)at);
        if (n > nmax) nmax = n;
      }
      B->liftoff[i] = pp->tilt_free && !c->bearing.periodic &&
                      pp->p_lead == 0.0 && pp->p_trail == 0.0 &&
                      c->model.p_ambient == 0.0 && c->model.p_cav == 0.0;
    }
    B->n_wh = nmax;
    B->wh = tpjb_malloc(ctx, 2 * sizeof(double) * nmax);
    if (!B->wh) {
      st = TPJB_ERR_NOMEM;
      goto fail;
    }
  }
  build_map(B);
  {
    /* workspace query for the largest system this bearing can have */
    double wq = 0;
    lapack_int n = MAX_VARS;
    LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'S', 'S', n, n, B->J, n, B->sv,
                        B->U, n, B->VT, n, &wq, -1);
    B->lslwork = (lapack_int)wq + 1;
    B->lswork = tpjb_malloc(ctx, sizeof(double) * (size_t)B->lslwork);
    if (!B->lswork) {
      st = TPJB_ERR_NOMEM;
      goto fail;
    }
  }
  *out = B;
  return TPJB_SUCCESS;
fail:
  tpjb_bearing_destroy(&B);
  return st;
}

int tpjb_bearing_set_operating(tpjb_bearing *b, const tpjb_operating *op,
                               tpjb_ctx *ctx) {
  tpjb_case tmp = b->c;
  tmp.operating = *op;
  int st = tpjb_case_check(&tmp, ctx);
  if (st < 0) return st;
  int mode_changed = op->given_position != b->c.operating.given_position ||
                     op->direction != b->c.operating.direction;
  if (b->half && (op->misalignment[0] != 0.0 || op->misalignment[1] != 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "operating.misalignment: this bearing was built "
                      "symmetric in z; build it with a misalignment (or "
                      "mesh.z_symmetry = 0) to change it");
  if (op->direction != b->c.operating.direction)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "operating.rotation: cannot change the rotation "
                      "direction of a built bearing");
  b->c.operating = *op;
  if (mode_changed) b->has_state = 0;
  if (op->given_position) {
    b->journal[0] = op->position[0];
    b->journal[1] = op->position[1];
  }
  build_map(b);
  return TPJB_SUCCESS;
}

/* Tilt range of tilting pad i at the current journal position, pivot
 * deflection and pitch (E3): the film is open for *lo < tilt < *hi (*lo:
 * the film closes on the leading side, *hi: on the trailing side), and for
 * tilt <= *d0 it diverges or is parallel along the motion in every cell,
 * h(x-face i+1) >= h(x-face i), so that with zero edge, ambient and
 * cavitation pressures p = 0 solves the complementarity problem exactly:
 * the pad carries nothing. *d0 = -INFINITY when no tilt does that. h is
 * linear in the tilt (overview.md §1, film.h), so all three are exact. The
 * test is on the Couette flux cx = w h of the x-faces: HD w = rho U/2 is
 * uniform and drops out; with film properties (THD, frozen during a
 * mechanical solve) w = cx/h is taken from the pad's last evaluation. */
static void tilt_range(tpjb_bearing *B, int i, double *lo, double *d0,
                       double *hi) {
  const tpjb_film *f = tpjb_pad_film(B->pads[i]);
  double q[TPJB_Q_COUNT];
  pad_state(B, i, q);
  const double t = q[TPJB_Q_TILT];
  double l = -INFINITY, u = INFINITY, z = INFINITY, zlo = -INFINITY;
  int nx, nz;
  tpjb_film_size(f, &nx, &nz);
  const double *w = NULL;
  if (B->c.model.level != TPJB_LEVEL_HD && B->evaluated[i]) {
    tpjb_energy_flow fl;
    tpjb_pad_flow(B->pads[i], &fl);
    const double *cx = tpjb_pad_couette(B->pads[i]);
    const int n = tpjb_film_points(f, TPJB_AT_XFACES);
    double *ww = B->wh + B->n_wh;
    for (int m = 0; m < n; m++) ww[m] = cx[m] / fl.hx[m];
    w = ww;
  }
  for (int at = TPJB_AT_CELLS; at <= TPJB_AT_ZFACES; at++) {
    const int n = tpjb_film_points(f, (tpjb_film_at)at);
    double *h = B->wh;
    tpjb_film_thickness(f, (tpjb_film_at)at, q, h);
    const double *g = tpjb_film_basis(f, (tpjb_film_at)at, TPJB_Q_TILT);
    for (int m = 0; m < n; m++) { /* h + (tilt - t) g > 0 */
      if (g[m] < 0.0) u = fmin(u, t - h[m] / g[m]);
      else if (g[m] > 0.0) l = fmax(l, t - h[m] / g[m]);
    }
    if (at != TPJB_AT_XFACES) continue;
    for (int j = 0; j < nz; j++) {
      for (int k = 0; k < nx; k++) { /* dh + (tilt - t) dg >= 0 */
        const int a = k + (nx + 1) * j;
        const double dh = w ? w[a + 1] * h[a + 1] - w[a] * h[a] : h[a + 1] - h[a];
        const double dg = w ? w[a + 1] * g[a + 1] - w[a] * g[a] : g[a + 1] - g[a];
        if (dg < 0.0) z = fmin(z, t - dh / dg);
        else if (dg > 0.0) zlo = fmax(zlo, t - dh / dg);
        else if (dh < 0.0) z = -INFINITY;
      }
    }
  }
  *lo = l;
  *hi = u;
  *d0 = z >= zlo ? z : -INFINITY;
}

/* An unloaded pad (E3) is held at its lift-off tilt, a hair (1e-9 of its
 * tilt range) on the side without pressure; its pivot deflection (that of
 * zero force, set when it was frozen) and pitch are kept. Pads without a
 * zero-pressure family keep the state they had when they were frozen. */
static void hold_unloaded(tpjb_bearing *B, int i) {
  if (!B->liftoff[i]) return;
  double lo, d0, hi;
  tilt_range(B, i, &lo, &d0, &hi);
  if (d0 > lo && d0 < hi) B->pad_q[i][0] = d0 - 1e-9 * (hi - d0);
}

/* Evaluate pad i at the current state, derivatives (jac) for the journal
 * (journal_mask) and the pad's own free degrees of freedom. A frozen pad
 * is first put at its unloaded state. Returns a negative status (message
 * recorded), 1 when a free tilting pad carries no pressure, else 0. */
static int evaluate_pad(tpjb_bearing *B, int i, const tpjb_pad_conditions *cond,
                        int jac, unsigned journal_mask) {
  const tpjb_pad_params *pp = &B->c.bearing.pads[i];
  unsigned m = journal_mask;
  int free_pad = pp->tilt_free && !B->frozen[i];
  if (free_pad) m |= 1u << TPJB_Q_TILT;
  if (free_pad && tpjb_pivot_is_flexible(&pp->pivot))
    m |= 1u << TPJB_Q_PIVOT;
  if (free_pad && pp->pitch_free) m |= 1u << TPJB_Q_PITCH;
  if (pp->tilt_free && B->frozen[i]) hold_unloaded(B, i);
  double q[TPJB_Q_COUNT];
  pad_state(B, i, q);
  tpjb_system_set_conditions(B->sys, cond);
  int st = tpjb_system_pad_evaluate(B->sys, i, q, NULL,
                                    jac ? TPJB_PAD_JACOBIAN : 0, m, &B->ev[i],
                                    B->err);
  if (st < 0) return st;
  B->evaluated[i] = 1;
  double pg = pp->p_lead > pp->p_trail ? pp->p_lead : pp->p_trail;
  return free_pad && !(B->ev[i].p_max > pg + 1e-9 * fabs(pg) + 1e-300);
}

static unsigned journal_mask(const tpjb_bearing *B) {
  return B->c.operating.given_position || B->journal_fixed
             ? 0u : (1u << TPJB_Q_EX) | (1u << TPJB_Q_EY);
}

/* Evaluate every pad at the current state; fill the scaled residual r and,
 * when J != NULL, the scaled Jacobian (column-major nv x nv): the system's
 * residual F and dF/dx (system.h, equilibrium.md E1) on the unknown map,
 * r_v = F_v / f_v and J_vw = dF_v/dx_w x_w / f_v with the map's scales.
 * Returns a negative status on failure (closed film, Reynolds failure) and
 * 1 when a tilting pad lost its pressure (spurious branch). */
static int evaluate(tpjb_bearing *B, double *r, double *J) {
  const tpjb_case *c = &B->c;
  tpjb_pad_conditions cond;
  conditions(B, &cond);
  for (int i = 0; i < B->n_pads; i++)
    if (c->bearing.pads[i].tilt_free && B->frozen[i]) hold_unloaded(B, i);
  sync_system(B, &cond);
  int st = tpjb_system_residual(B->sys, &B->map, NULL, NULL, 0.0, B->F, J,
                                NULL, B->ev, B->err);
  if (st < 0) return st;
  int lost = 0;
  for (int i = 0; i < B->n_pads; i++) {
    const tpjb_pad_params *pp = &c->bearing.pads[i];
    B->evaluated[i] = 1;
    double pg = pp->p_lead > pp->p_trail ? pp->p_lead : pp->p_trail;
    if (pp->tilt_free && !B->frozen[i] &&
        !(B->ev[i].p_max > pg + 1e-9 * fabs(pg) + 1e-300))
      lost = 1;
  }
  const int nv = B->nv;
  for (int v = 0; v < nv; v++) r[v] = B->F[v] / B->map.dof[v].f_scale;
  if (J)
    for (int w = 0; w < nv; w++)
      for (int v = 0; v < nv; v++)
        J[v + nv * w] = J[v + nv * w] * B->map.dof[w].x_scale /
                        B->map.dof[v].f_scale;
  return lost;
}

static double max_abs(const double *a, int n) {
  double m = 0.0;
  for (int k = 0; k < n; k++)
    if (fabs(a[k]) > m) m = fabs(a[k]);
  return m;
}
static double sumsq(const double *a, int n) {
  double s = 0.0;
  for (int k = 0; k < n; k++) s += a[k] * a[k];
  return s;
}

static void fill_result(tpjb_bearing *B, tpjb_bearing_result *res) {
  const tpjb_case *c = &B->c;
  const tpjb_pad_params *p0 = &c->bearing.pads[0];
  double Cref = c->bearing.type == TPJB_BEARING_TILTING_PAD
                    ? p0->Cp * (1.0 - p0->preload) : p0->Cp;
  res->journal[0] = B->journal[0];
  res->journal[1] = B->journal[1];
  double e = hypot(B->journal[0], B->journal[1]);
  res->eccentricity_ratio = e / Cref;
  res->film_force[0] = res->film_force[1] = 0.0;
  res->h_min = INFINITY;
  res->p_max = -INFINITY;
  res->power_loss = res->flow_lead = res->flow_trail = res->flow_side = 0.0;
  res->n_pads = B->n_pads;
  for (int i = 0; i < B->n_pads; i++) {
    const tpjb_pad_eval *ev = &B->ev[i];
    const tpjb_pad_params *pp = &c->bearing.pads[i];
    tpjb_pad_result *pr = &res->pads[i];
    memset(pr, 0, sizeof *pr);
    pr->theta_pivot = pp->theta_lead + c->operating.direction * pp->offset * pp->arc;
    pad_state(B, i, pr->q);
    memcpy(pr->Q, ev->Q, sizeof pr->Q);
    pr->pivot_force = pp->tilt_free && tpjb_pivot_is_flexible(&pp->pivot)
        ? tpjb_pivot_force(&pp->pivot, B->pad_q[i][1], NULL) : ev->Q[TPJB_Q_PIVOT];
    pr->h_min = ev->h_min; pr->h_min_theta = ev->h_min_theta; pr->h_min_z = ev->h_min_z;
    pr->p_max = ev->p_max; pr->p_max_theta = ev->p_max_theta; pr->p_max_z = ev->p_max_z;
    pr->T_max = tpjb_operating_supply_temperature(&c->operating);
    pr->friction_force = ev->friction_force;
    pr->power_loss = ev->power_loss;
    pr->cavitated_fraction = ev->cavitated_fraction;
    pr->wetted_fraction = ev->wetted_fraction;
    pr->fill_min = ev->fill_min;
    pr->flow_lead = ev->flow_lead;
    pr->flow_trail = ev->flow_trail;
    pr->flow_side = ev->flow_side;
    pr->flow_side_minus = ev->flow_side_minus;
    pr->flow_side_plus = ev->flow_side_plus;
    pr->n_cavitated = ev->n_cavitated;
    double pg = pp->p_lead > pp->p_trail ? pp->p_lead : pp->p_trail;
    pr->unloaded = B->frozen[i] || !(ev->p_max > pg);
    /* exact, but the pad would not stay there (check_state, E4) */
    pr->unstable = B->unstable[i];
    res->film_force[0] += ev->Q[TPJB_Q_EX];
    res->film_force[1] += ev->Q[TPJB_Q_EY];
    if (ev->h_min < res->h_min) res->h_min = ev->h_min;
    if (ev->p_max > res->p_max) res->p_max = ev->p_max;
    res->power_loss += ev->power_loss;
    res->flow_lead += ev->flow_lead;
    res->flow_trail += ev->flow_trail;
    res->flow_side += ev->flow_side;
  }
  res->T_max = tpjb_operating_supply_temperature(&c->operating);
  if (c->operating.given_position) {
    res->load[0] = -res->film_force[0];
    res->load[1] = -res->film_force[1];
  } else {
    res->load[0] = c->operating.load[0];
    res->load[1] = c->operating.load[1];
  }
  double W = hypot(res->load[0], res->load[1]);
  /* attitude angle: from the load direction to the journal displacement,
   * positive in the rotation direction */
  if (W > 0 && e > 0) {
    double cr = res->load[0] * B->journal[1] - res->load[1] * B->journal[0];
    double dt = res->load[0] * B->journal[0] + res->load[1] * B->journal[1];
    res->attitude_angle = c->operating.direction * atan2(cr, dt);
  } else {
    res->attitude_angle = 0.0;
  }
  double mu = hd_viscosity(B);
  double N = c->operating.speed / (2.0 * TPJB_PI);
  double R = c->bearing.R, L = c->bearing.L;
  res->mu_sommerfeld = mu;
  if (!(W > 0)) {
    res->sommerfeld = INFINITY;
  } else if (c->bearing.type == TPJB_BEARING_TILTING_PAD) {
    res->sommerfeld = 2.0 * mu * L * N * R * R * R / (W * p0->Cp * p0->Cp); /* paper 001 eq. 19 */
  } else {
    double P = W / (2.0 * R * L);
    res->sommerfeld = (R / p0->Cp) * (R / p0->Cp) * mu * N / P; /* Raimondi-Boyd */
  }
}

static long total_factorizations(const tpjb_bearing *B) {
  long n = 0;
  for (int i = 0; i < B->n_pads; i++)
    n += tpjb_pad_reynolds_stats(B->pads[i])->factorizations;
  return n;
}

/* A tilting pad whose film force is negligible (below
 * solver.newton.unloaded_tol, 1e-7, of the force scale) is unloaded: its tilt is then indeterminate (overview.md §10; e.g.
 * the upper pads of a bearing without preload), and Newton only creeps
 * towards the degenerate root. Hold its degrees of freedom at their values
 * and drop them from the unknowns; the pad is reported unloaded. Returns
 * the number of pads frozen now. */
static int freeze_unloaded(tpjb_bearing *B) {
  const tpjb_case *c = &B->c;
  double Fmax = 0.0;
  for (int i = 0; i < B->n_pads; i++)
    Fmax = fmax(Fmax, fabs(B->ev[i].Q[TPJB_Q_PIVOT]));
  double W = hypot(c->operating.load[0], c->operating.load[1]);
  double Fs = fmax(Fmax, c->operating.given_position ? 0.0 : W);
  int nf = 0;
  for (int i = 0; i < B->n_pads; i++) {
    if (!c->bearing.pads[i].tilt_free || B->frozen[i]) continue;
    if (fabs(B->ev[i].Q[TPJB_Q_PIVOT]) < c->solver.newton.unloaded_tol * Fs) {
      B->frozen[i] = 1;
      if (tpjb_pivot_is_flexible(&c->bearing.pads[i].pivot))
        B->pad_q[i][1] = tpjb_pivot_deflection(&c->bearing.pads[i].pivot, 0.0);
      nf++;
    }
  }
  if (nf) build_map(B);
  return nf;
}

/* Predict each pad's cavitated set at x0 + alpha dx (scaled step in B->dx)
 * from the linearized pressure of the Jacobian evaluation at x0. */
static void predict_sets(tpjb_bearing *B, double alpha) {
  for (int i = 0; i < B->n_pads; i++) {
    double dq[TPJB_Q_COUNT] = {0};
    for (int v = 0; v < B->nv; v++) {
      const tpjb_system_dof *dv = &B->map.dof[v];
      double d = alpha * B->dx[v] * dv->x_scale;
      if (dv->pad < 0 || dv->pad == i) dq[dv->kind] = d; /* kind = film q */
    }
    tpjb_pad_predict(B->pads[i], dq);
  }
}

/* Newton step dx = -J^+ r from the truncated SVD of the scaled Jacobian.
 * A direction in which the bearing has no stiffness (the horizontal of a
 * two-pad bearing with pivots on the load line: there a journal shift is
 * exactly a pad tilt, overview.md §1) makes J singular; the step is then
 * completed in the null space so that the journal moves as little as
 * possible, which keeps it where symmetry puts it instead of drifting on
 * round-off. Destroys J. Returns the LAPACK info. */
static lapack_int newton_step(tpjb_bearing *B) {
  const int n = B->nv;
  lapack_int info = LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'S', 'S', n, n, B->J,
                                        n, B->sv, B->U, n, B->VT, n,
                                        B->lswork, B->lslwork);
  if (info != 0) return info;
  double smax = B->sv[0], cut = B->c.solver.newton.svd_cut * smax;
  int rank = 0;
  for (int k = 0; k < n; k++) { /* tmp = Sigma^+ U^T (-r) */
    double d = 0;
    for (int m = 0; m < n; m++) d -= B->U[m + n * k] * B->r[m];
    B->tmp[k] = B->sv[k] > cut ? d / B->sv[k] : 0.0;
    if (B->sv[k] > cut) rank++;
  }
  for (int m = 0; m < n; m++) { /* dx = V tmp */
    double d = 0;
    for (int k = 0; k < rank; k++) d += B->VT[k + n * m] * B->tmp[k];
    B->dx[m] = d;
  }
  B->rank = rank;
  /* null-space completion: minimize the journal components of x + dx */
  int nj = 0, jv[2];
  for (int v = 0; v < n && nj < 2; v++)
    if (B->map.dof[v].pad < 0) jv[nj++] = v;
  if (rank < n && nj > 0) {
    get_x(B, B->x0);
    for (int k = rank; k < n; k++) {
      /* null vector k: row k of VT; Gram-Schmidt against earlier ones is
       * not needed since the rows of VT are orthonormal, but their journal
       * parts are not: take them one at a time on the running target */
      double a = 0, b = 0;
      for (int q = 0; q < nj; q++) {
        double nvj = B->VT[k + n * jv[q]];
        a += nvj * nvj;
        b += nvj * (B->x0[jv[q]] + B->dx[jv[q]]);
      }
      if (a < 1e-12) continue;
      double c = -b / a;
      for (int m = 0; m < n; m++) B->dx[m] += c * B->VT[k + n * m];
    }
  }
  return 0;
}

/* Step limit (E2): the largest change of a film a Newton step may make, in
 * bearing clearances: solver.newton.step_limit (0.5), for the coupled and
 * the robust iteration (B is the bearing in both). Stagnation (E2): a
 * residual above solver.newton.stall_factor tol that has not halved in
 * solver.newton.stall_iters iterations hands over to the robust path. */
#define STEP_LIMIT (B->c.solver.newton.step_limit)
/* The robust path's end state is polished by the coupled iteration (which
 * must then reach tol) when its residual is at most this (E4). */
#define POLISH_RESIDUAL 1e-6

/* Size of a step in bearing clearances C_b, measured on the films (E2):
 * de the journal step (m), du[i] each pad's pivot deflection step (m).
 * A tilting pad's film closes at its pivot by de.n_p - du (film.h: the
 * pivot basis is minus the journal's along n_p), so a journal that moves
 * with a deflecting pivot changes that film little; a pad held unloaded
 * counts only when its film closes; a fixed pad sees the whole journal
 * step. Without loaded or fixed pads, the journal step itself. */
static double film_step(const tpjb_bearing *B, const double de[2],
                        const double *du) {
  const tpjb_case *c = &B->c;
  const tpjb_pad_params *p0 = &c->bearing.pads[0];
  const double Cb = c->bearing.type == TPJB_BEARING_TILTING_PAD
                        ? p0->Cp * (1.0 - p0->preload) : p0->Cp;
  const double dj = fmax(fabs(de[0]), fabs(de[1]));
  double m = 0.0;
  int any = 0;
  for (int i = 0; i < B->n_pads; i++) {
    const tpjb_pad_params *pp = &c->bearing.pads[i];
    if (!pp->tilt_free) {
      m = fmax(m, dj);
      any = 1;
      continue;
    }
    const double tp = pp->theta_lead + c->operating.direction * pp->offset * pp->arc;
    const double close = de[0] * cos(tp) + de[1] * sin(tp) - du[i];
    if (B->frozen[i]) {
      m = fmax(m, close);
    } else {
      m = fmax(m, fabs(close));
      any = 1;
    }
  }
  return (any ? m : fmax(m, dj)) / Cb;
}

/* The convergence measure (E2): the largest scaled residual, rescaled from
 * the load to the largest force of the balance, F_ref = max(|W|, the
 * largest pad film force). Pads that push against each other with forces
 * far above the load (preload, light load) carry a round-off of their
 * forces that is a fixed fraction of those forces, not of the load. */
static double conv_norm(const tpjb_bearing *B, const double *r, int n) {
  double F = B->force_scale;
  for (int i = 0; i < B->n_pads; i++) {
    const double *Q = B->ev[i].Q;
    F = fmax(F, fmax(fabs(Q[TPJB_Q_PIVOT]), hypot(Q[TPJB_Q_EX], Q[TPJB_Q_EY])));
  }
  return max_abs(r, n) * (B->force_scale / F);
}

/* Newton iteration on the current unknown map from the current state, to
 * max |scaled residual| <= tol. hist (may be NULL) gets the residual per
 * iteration. allow_freeze: unloaded pads may be frozen near convergence.
 * Returns 0 when converged, else a negative status (message recorded). */
static int newton(tpjb_bearing *B, tpjb_ctx *ctx, double tol, int max_iter,
                  int allow_freeze, double *hist, int *iters, double *rnorm_out,
                  long *evals) {
  const tpjb_solver_params *sp = &B->c.solver;
  const tpjb_newton_params *np = &sp->newton;
  int nv = B->nv, it = 0, st;
  double rnorm = INFINITY;
  st = evaluate(B, B->r, B->J);
  (*evals)++;
  if (st < 0 || st == 1) {
    *iters = 0;
    *rnorm_out = rnorm;
    if (st == 1)
      return TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                        "a tilting pad carries no pressure at the starting "
                        "point");
    return st;
  }
  rnorm = max_abs(B->r, nv);
  double rconv = conv_norm(B, B->r, nv); /* the convergence measure */
  double recent[TPJB__NEWTON_MAX_STALL + 1]; /* last residuals (stagnation) */
  const int nrec = TPJB__NEWTON_MAX_STALL + 1;
  for (it = 0; it < max_iter; it++) {
    if (hist && it < 64) hist[it] = rconv;
    if (rconv <= tol) break;
    /* stagnation: not halved in stall_iters iterations far from
     * convergence (a pad stuck near a spurious branch); the robust path
     * takes over (E2) */
    if (it >= np->stall_iters && rnorm > np->stall_factor * tol &&
        rnorm > 0.5 * recent[(it - np->stall_iters) % nrec]) {
      st = TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                      "no progress at iteration %d, residual %.3g", it, rnorm);
      break;
    }
    recent[it % nrec] = rnorm;
    /* Newton step J dx = -r by truncated SVD (singular values below
     * svd_cut, 1e-10, of the largest dropped), see newton_step. */
    lapack_int info = newton_step(B);
    if (info != 0) {
      st = TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                      "least-squares Newton step failed (LAPACK info %d) at "
                      "iteration %d, residual %.3g", (int)info, it, rnorm);
      break;
    }
    /* step limit (E2): STEP_LIMIT on the films (journal and pivot
     * deflections, film_step) and on the scaled tilts and pitches */
    double dmax = 0.0, de[2] = {0.0, 0.0}, du[TPJB_MAX_PADS] = {0.0};
    for (int v = 0; v < nv; v++) {
      const double d = B->dx[v] * B->map.dof[v].x_scale;
      switch (B->map.dof[v].kind) {
      case TPJB_DOF_X: de[0] = d; break;
      case TPJB_DOF_Y: de[1] = d; break;
      case TPJB_DOF_PIVOT: du[B->map.dof[v].pad] = d; break;
      default: dmax = fmax(dmax, fabs(B->dx[v]));
      }
    }
    dmax = fmax(dmax, film_step(B, de, du));
    double lim = STEP_LIMIT / (dmax > STEP_LIMIT ? dmax : STEP_LIMIT);
    get_x(B, B->x0);
    double phi0 = sumsq(B->r, nv), alpha = lim;
    int accepted = 0;
    for (int bt = 0; bt <= sp->max_backtrack; bt++) {
      for (int v = 0; v < nv; v++) B->x[v] = B->x0[v] + alpha * B->dx[v];
      /* near convergence the linearized pressure predicts the cells that
       * cavitate; far from it, it is a worse start than the last set
       * (measured: more active-set iterations) */
      if (bt == 0 && alpha * dmax < np->predict_step) predict_sets(B, alpha);
      set_x(B, B->x);
      st = evaluate(B, B->r, B->J);
      (*evals)++;
      if (st < 0 && st != TPJB_ERR_NO_SOLUTION) break;
      if (st == 0 && sumsq(B->r, nv) <= (1.0 - np->armijo * alpha) * phi0) {
        accepted = 1;
        break;
      }
      alpha *= 0.5;
    }
    if (st < 0 && st != TPJB_ERR_NO_SOLUTION) break;
    if (!accepted) {
      set_x(B, B->x0);
      int st2 = evaluate(B, B->r, B->J);
      (*evals)++;
      (void)st2;
      st = TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                      "line search failed at iteration %d, residual %.3g "
                      "(tolerance %.3g)", it, rconv, tol);
      break;
    }
    st = 0;
    if (allow_freeze && max_abs(B->r, nv) < np->freeze_residual &&
        freeze_unloaded(B)) {
      nv = B->nv; /* fewer unknowns: re-evaluate */
      st = evaluate(B, B->r, B->J);
      (*evals)++;
      if (st != 0) break;
    }
    rnorm = max_abs(B->r, nv);
    rconv = conv_norm(B, B->r, nv);
    if (rconv <= tol) {
      it++;
      break;
    }
    if (alpha * max_abs(B->dx, nv) < sp->step_tol) {
      /* the step is below solver.step_tol and the residual still above
       * tol: round-off or a kink, not an equilibrium within tolerance */
      it++;
      st = TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                      "the step fell below solver.step_tol at iteration %d "
                      "with the residual %.3g above the tolerance %.3g", it,
                      rconv, tol);
      break;
    }
  }
  *iters = it;
  *rnorm_out = rconv;
  if (st < 0) return st;
  if (rconv <= tol) return 0;
  return TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                    "no convergence in %d iterations, residual %.3g "
                    "(tolerance %.3g)", max_iter, rconv, tol);
}

/* ---- the robust path (docs/theory/equilibrium.md E4) ------------------- */

/* Lift-off probe: the fraction of its tilt range above the lift-off tilt at
 * which a pad's tendency to carry load is judged. */
#define S_PROBE 1e-4

/* The tilt range of a pad as an interval of s in (0, 1): tilt = base +
 * s width, base the lift-off tilt (family) or the leading-side closure,
 * base + width the trailing-side closure. */
typedef struct {
  double base, width;
  int family; /* base is the lift-off tilt: below it the pad carries nothing */
} tilt_frame;

static int tilt_frame_of(tpjb_bearing *B, int i, tilt_frame *fr) {
  const tpjb_case *c = &B->c;
  const tpjb_pad_params *pp = &c->bearing.pads[i];
  double lo, d0, hi;
  tilt_range(B, i, &lo, &d0, &hi);
  double span = 100.0 * pp->Cp / (c->bearing.R + pp->Cp + pp->thickness);
  fr->family = B->liftoff[i] && d0 > lo && d0 < hi;
  if (!isfinite(hi)) hi = (fr->family ? d0 : lo) + span; /* pivot at an edge */
  if (!isfinite(lo)) lo = hi - span;
  fr->base = fr->family ? d0 : lo;
  fr->width = hi - fr->base;
  if (!(fr->width > 0.0))
    return TPJB_ERROR(B->err, TPJB_ERR_NO_SOLUTION,
                      "pad %d: the film closes at every tilt (journal at "
                      "%.4g, %.4g m)", i + 1, B->journal[0], B->journal[1]);
  return 0;
}

/* Evaluate tilting pad i (not frozen) at tilt base + s width, with the
 * derivatives for mask. *f: the lever of its pressure centre about the
 * pivot over R beta, M / (F R beta), which unlike the moment does not
 * vanish with the pressure (the scaled moment when F <= 0); *df: df/ds;
 * *M: the tilt moment. Returns < 0 on error, 1 when the pad carries no
 * pressure, else 0. */
static int tilt_eval(tpjb_bearing *B, int i, const tpjb_pad_conditions *cond,
                     unsigned mask, const tilt_frame *fr, double s, double *f,
                     double *df, double *M, long *evals) {
  const tpjb_case *c = &B->c;
  B->pad_q[i][0] = fr->base + s * fr->width;
  int st = evaluate_pad(B, i, cond, 1, mask);
  (*evals)++;
  if (st < 0) return st;
  const tpjb_pad_eval *ev = &B->ev[i];
  const double Rb = c->bearing.R * c->bearing.pads[i].arc;
  const double F = ev->Q[TPJB_Q_PIVOT];
  const double dM = ev->dQdq[TPJB_Q_TILT][TPJB_Q_TILT];
  const double dF = ev->dQdq[TPJB_Q_PIVOT][TPJB_Q_TILT];
  *M = ev->Q[TPJB_Q_TILT];
  if (F > 0.0) {
    *f = *M / (F * Rb);
    *df = (dM - *M / F * dF) / (F * Rb) * fr->width;
  } else {
    *f = *M / (B->force_scale * Rb);
    *df = dM / (B->force_scale * Rb) * fr->width;
  }
  return st;
}

/* Hold pad i unloaded (E3) at its current pivot deflection and pitch and
 * evaluate it there. Returns 2 or < 0. */
static int set_unloaded(tpjb_bearing *B, int i, const tpjb_pad_conditions *cond,
                        unsigned mask, long *evals) {
  B->frozen[i] = 1;
  int st = evaluate_pad(B, i, cond, 1, mask);
  (*evals)++;
  return st < 0 ? st : 2;
}

/* Tilt equilibrium of tilting pad i at the current journal position, pivot
 * deflection and pitch (E4): a root of the lever f(s) where it falls
 * through zero (a stable equilibrium), by Newton steps kept inside a
 * bracket [a, b] (f(a) > 0 > f(b); b = 1, the trailing-side closure, where
 * the pressure centre runs to the trailing edge) and bisection. scan: the
 * bracket is the largest s with f > 0 on a descending ladder and the rung
 * above it, so the pad takes its most loaded stable state (a pad can have
 * two, loaded and unloaded, E3); a pad with f <= 0 on the whole ladder,
 * down to just above its lift-off tilt (S_PROBE), is unloaded. Without
 * scan the search continues from the pad's tilt (a frozen pad stays
 * unloaded while f(S_PROBE) <= 0) and scans only when it heads for
 * lift-off. Converged when |M| <= 0.1 tol of the moment's residual scale.
 * Returns 0 (loaded), 2 (unloaded) or < 0. */
static int tilt_solve(tpjb_bearing *B, int i, const tpjb_pad_conditions *cond,
                      unsigned mask, int scan, long *evals) {
  static const double ladder[] = {0.9, 0.7,  0.5,  0.35, 0.2,
                                  0.1, 0.04, 0.01, 2e-3, S_PROBE};
  const int n_ladder = (int)(sizeof ladder / sizeof *ladder);
  const tpjb_case *c = &B->c;
  const tpjb_pad_params *pp = &c->bearing.pads[i];
  const double tolM =
      0.1 * c->solver.tol * B->force_scale * c->bearing.R * pp->arc;
  const int was_frozen = B->frozen[i];
  B->frozen[i] = 0;
  tilt_frame fr;
  int st = tilt_frame_of(B, i, &fr);
  if (st < 0) return st;
  double a = 0.0, b = 1.0, s = S_PROBE, f = 0.0, df = 0.0, M = INFINITY;
  int have_a = 0, scanned = 0, need_scan = scan;
  if (!need_scan) {
    if (was_frozen && fr.family) { /* still unloaded? */
      st = tilt_eval(B, i, cond, mask, &fr, s, &f, &df, &M, evals);
      if (st < 0) return st;
      if (!(st == 0 && f > 0.0)) return set_unloaded(B, i, cond, mask, evals);
      need_scan = 1;
    } else {
      s = (B->pad_q[i][0] - fr.base) / fr.width;
      s = s < S_PROBE ? S_PROBE : s > 0.999 ? 0.999 : s;
      st = tilt_eval(B, i, cond, mask, &fr, s, &f, &df, &M, evals);
      if (st < 0) return st;
      if (st == 0 && f > 0.0) { a = s; have_a = 1; }
      else b = s;
      if (st == 1) need_scan = 1;
    }
  }
  for (int it = 0; it < 80; it++) {
    if (need_scan) {
      need_scan = 0;
      scanned = 1;
      have_a = 0;
      a = 0.0;
      b = 1.0;
      for (int k = 0; k < n_ladder && !have_a; k++) {
        s = ladder[k];
        st = tilt_eval(B, i, cond, mask, &fr, s, &f, &df, &M, evals);
        if (st < 0) return st;
        if (st == 0 && f > 0.0) { a = s; have_a = 1; }
        else b = s;
      }
      if (!have_a) {
        if (fr.family) return set_unloaded(B, i, cond, mask, evals);
        return TPJB_ERROR(B->err, TPJB_ERR_NOT_CONVERGED,
                          "pad %d: no tilt equilibrium (its pressure centre "
                          "stays behind the pivot at every open-film tilt)",
                          i + 1);
      }
    }
    if (st == 0 && fabs(M) <= tolM) return 0;
    double sn = df < 0.0 ? s - f / df : NAN;
    if (have_a) {
      if (!(b - a > 1e-15)) {
        if (st == 0 && fabs(M) <= 1e3 * tolM) return 0;
        break;
      }
      if (!(sn > a && sn < b)) sn = 0.5 * (a + b);
    } else { /* f < 0 at s = b: the root, if any, lies below */
      if (s <= 1.000001 * S_PROBE || !(df < 0.0)) {
        if (!scanned) { need_scan = 1; continue; }
        if (fr.family && s <= 1.000001 * S_PROBE)
          return set_unloaded(B, i, cond, mask, evals);
        sn = 0.5 * s;
      }
      if (!(sn > 0.25 * s)) sn = 0.25 * s;
      if (sn < S_PROBE) sn = S_PROBE;
    }
    s = sn;
    st = tilt_eval(B, i, cond, mask, &fr, s, &f, &df, &M, evals);
    if (st < 0) return st;
    if (st == 0 && f > 0.0) { a = s; have_a = 1; }
    else b = s;
  }
  return TPJB_ERROR(B->err, TPJB_ERR_NOT_CONVERGED,
                    "pad %d: tilt equilibrium not found (moment %.3g N m)",
                    i + 1, M);
}

/* Solve the n x n system A X = Bm (n <= 3, m right sides, row-major with
 * leading dimensions 3 and 2) by Gaussian elimination with partial
 * pivoting; X overwrites Bm. Returns 0, or 1 when A is singular. */
static int small_solve(int n, int m, double A[3][3], double Bm[3][2]) {
  for (int k = 0; k < n; k++) {
    int p = k;
    for (int r = k + 1; r < n; r++)
      if (fabs(A[r][k]) > fabs(A[p][k])) p = r;
    if (!(fabs(A[p][k]) > 0.0)) return 1;
    if (p != k) {
      for (int l = 0; l < n; l++) { double t = A[k][l]; A[k][l] = A[p][l]; A[p][l] = t; }
      for (int l = 0; l < m; l++) { double t = Bm[k][l]; Bm[k][l] = Bm[p][l]; Bm[p][l] = t; }
    }
    for (int r = k + 1; r < n; r++) {
      double g = A[r][k] / A[k][k];
      for (int l = k; l < n; l++) A[r][l] -= g * A[k][l];
      for (int l = 0; l < m; l++) Bm[r][l] -= g * Bm[k][l];
    }
  }
  for (int k = n - 1; k >= 0; k--)
    for (int l = 0; l < m; l++) {
      double v = Bm[k][l];
      for (int r = k + 1; r < n; r++) v -= A[k][r] * Bm[r][l];
      Bm[k][l] = v / A[k][k];
    }
  return 0;
}

/* Equilibrium of pad i at the current journal position (E4): tilting pads
 * with their pivot deflection and pitch, fixed pads just evaluated. The
 * pivot deflection and pitch take Newton steps on their residuals with the
 * tilt eliminated (re-solved by tilt_solve at every point: the reduced
 * Jacobian is the Schur complement of the tilt), the deflection kept
 * inside a bracket of its residual (film force at the pad's tilt
 * equilibrium minus pivot force, continuous and falling in u; 0 - F_piv(u)
 * where the pad is unloaded) and bisected when a step leaves it. An
 * unloaded pad ends at the deflection of zero pivot force. Returns 0
 * (loaded), 2 (unloaded) or < 0. */
static int pad_solve(tpjb_bearing *B, int i, const tpjb_pad_conditions *cond,
                     unsigned mask, int scan, long *evals) {
  const tpjb_case *c = &B->c;
  const tpjb_pad_params *pp = &c->bearing.pads[i];
  if (!pp->tilt_free) {
    int st = evaluate_pad(B, i, cond, 1, mask);
    (*evals)++;
    return st < 0 ? st : 0;
  }
  const int flex = tpjb_pivot_is_flexible(&pp->pivot);
  int st = tilt_solve(B, i, cond, mask, scan, evals);
  if (!flex && !pp->pitch_free) return st;
  const double Fs = B->force_scale, tol = 0.1 * c->solver.tol;
  const double u0 = flex ? tpjb_pivot_deflection(&pp->pivot, 0.0) : 0.0;
  int ny = 0, yk[2], yq[2];
  double ys[2], rs[2];
  if (flex) {
    yk[ny] = TPJB_Q_PIVOT; yq[ny] = 1; ys[ny] = pp->Cp; rs[ny] = Fs; ny++;
  }
  if (pp->pitch_free) {
    yk[ny] = TPJB_Q_PITCH; yq[ny] = 2; ys[ny] = pp->Cp / (0.5 * c->bearing.L);
    rs[ny] = Fs * 0.5 * c->bearing.L; ny++;
  }
  double ulo = -INFINITY, uhi = INFINITY, rn = INFINITY;
  for (int it = 0; it < 60; it++) {
    if (st < 0) return st;
    const tpjb_pad_eval *ev = &B->ev[i];
    const int unl = st == 2;
    double r[2], kp = 0.0;
    const double u = B->pad_q[i][1];
    if (flex) tpjb_pivot_force(&pp->pivot, u, &kp);
    for (int k = 0; k < ny; k++) {
      double v = unl ? 0.0 : ev->Q[yk[k]];
      if (yk[k] == TPJB_Q_PIVOT) v -= tpjb_pivot_force(&pp->pivot, u, NULL);
      r[k] = v / rs[k];
    }
    rn = fabs(r[0]);
    if (ny > 1 && fabs(r[1]) > rn) rn = fabs(r[1]);
    if (rn <= tol) {
      if (!unl) return 0;
      if (!flex || u == u0) return 2;
      B->pad_q[i][1] = u0; /* F_piv = 0 also below u0 (Hertz): take u0 */
      st = tilt_solve(B, i, cond, mask, 0, evals);
      continue;
    }
    if (flex) {
      if (r[0] > 0.0) ulo = u;
      else uhi = u;
    }
    double dy[2] = {0.0, 0.0}, dtilt = 0.0;
    if (unl) {
      /* no film force: the deflection of zero pivot force, pitch held */
      if (flex) dy[0] = (u0 - u) / ys[0];
    } else {
      const double A = ev->dQdq[TPJB_Q_TILT][TPJB_Q_TILT];
      double Jy[2][2];
      for (int k = 0; k < ny; k++)
        for (int l = 0; l < ny; l++) {
          double d = ev->dQdq[yk[k]][yk[l]];
          if (yk[k] == TPJB_Q_PIVOT && yk[l] == TPJB_Q_PIVOT) d -= kp;
          if (A != 0.0)
            d -= ev->dQdq[yk[k]][TPJB_Q_TILT] * ev->dQdq[TPJB_Q_TILT][yk[l]] / A;
          Jy[k][l] = d * ys[l] / rs[k];
        }
      double det = ny == 1 ? Jy[0][0]
                           : Jy[0][0] * Jy[1][1] - Jy[0][1] * Jy[1][0];
      if (det != 0.0 && isfinite(det)) {
        if (ny == 1) {
          dy[0] = -r[0] / Jy[0][0];
        } else {
          dy[0] = -(Jy[1][1] * r[0] - Jy[0][1] * r[1]) / det;
          dy[1] = -(Jy[0][0] * r[1] - Jy[1][0] * r[0]) / det;
        }
      }
      double dmax = fmax(fabs(dy[0]), fabs(dy[1]));
      if (dmax > 0.5) { dy[0] *= 0.5 / dmax; dy[1] *= 0.5 / dmax; }
      for (int k = 0; k < ny; k++)
        if (A != 0.0) dtilt -= ev->dQdq[TPJB_Q_TILT][yk[k]] * dy[k] * ys[k] / A;
    }
    if (flex) { /* keep the deflection inside its bracket */
      double un = u + dy[0] * ys[0];
      if (!(un > ulo && un < uhi) || un == u) {
        if (isfinite(ulo) && isfinite(uhi)) un = 0.5 * (ulo + uhi);
        else if (isfinite(ulo)) un = ulo + pp->Cp * 0.01 + 2.0 * fabs(u - ulo);
        else un = uhi - pp->Cp * 0.01 - 2.0 * fabs(uhi - u);
        dtilt = 0.0;
      }
      if (!(uhi - ulo > 1e-12 * pp->Cp)) break; /* a jump, not a root */
      dy[0] = (un - u) / ys[0];
    }
    for (int k = 0; k < ny; k++) B->pad_q[i][yq[k]] += dy[k] * ys[k];
    B->pad_q[i][0] += dtilt;
    st = tilt_solve(B, i, cond, mask, 0, evals);
  }
  return TPJB_ERROR(B->err, TPJB_ERR_NOT_CONVERGED,
                    "pad %d: pivot deflection and pitch equilibrium not "
                    "found (residual %.3g)", i + 1, rn);
}

static int pads_solve(tpjb_bearing *B, const tpjb_pad_conditions *cond,
                      unsigned mask, int scan, long *evals) {
  for (int i = 0; i < B->n_pads; i++) {
    int st = pad_solve(B, i, cond, mask, scan, evals);
    if (st < 0) return st;
  }
  return 0;
}

/* Scaled journal residual (load + film force) / Fs; returns max |.|. */
static double journal_residual(const tpjb_bearing *B, double r[2]) {
  for (int d = 0; d < 2; d++) {
    double v = B->c.operating.load[d];
    for (int i = 0; i < B->n_pads; i++) v += B->ev[i].Q[TPJB_Q_EX + d];
    r[d] = v / B->force_scale;
  }
  return fmax(fabs(r[0]), fabs(r[1]));
}

/* Stiffness of the bearing for the journal with every pad at its own
 * equilibrium (E4): K = sum over pads of D - C A^-1 Bm, A the pad block of
 * the Jacobian (tilt, pivot, pitch), Bm its journal columns, C the
 * journal rows, D = dF/de; the pad state follows the journal by
 * -A^-1 Bm (B->dpde). Unloaded pads add nothing (no pressure nearby). */
static void condensed_stiffness(tpjb_bearing *B, double K[2][2]) {
  const tpjb_case *c = &B->c;
  K[0][0] = K[0][1] = K[1][0] = K[1][1] = 0.0;
  memset(B->dpde, 0, sizeof B->dpde);
  for (int i = 0; i < B->n_pads; i++) {
    const tpjb_pad_params *pp = &c->bearing.pads[i];
    const tpjb_pad_eval *ev = &B->ev[i];
    for (int k = 0; k < 2; k++)
      for (int l = 0; l < 2; l++) K[k][l] += ev->dQdq[TPJB_Q_EX + k][TPJB_Q_EX + l];
    if (!pp->tilt_free || B->frozen[i]) continue;
    int np = 0, pk[3], pq[3];
    pk[np] = TPJB_Q_TILT; pq[np++] = 0;
    if (tpjb_pivot_is_flexible(&pp->pivot)) { pk[np] = TPJB_Q_PIVOT; pq[np++] = 1; }
    if (pp->pitch_free) { pk[np] = TPJB_Q_PITCH; pq[np++] = 2; }
    double kp = 0.0;
    if (np > 1 && pk[1] == TPJB_Q_PIVOT)
      tpjb_pivot_force(&pp->pivot, B->pad_q[i][1], &kp);
    double A[3][3], X[3][2];
    for (int a = 0; a < np; a++) {
      for (int b = 0; b < np; b++)
        A[a][b] = ev->dQdq[pk[a]][pk[b]] -
                  (pk[a] == TPJB_Q_PIVOT && pk[b] == TPJB_Q_PIVOT ? kp : 0.0);
      for (int l = 0; l < 2; l++) X[a][l] = ev->dQdq[pk[a]][TPJB_Q_EX + l];
    }
    if (small_solve(np, 2, A, X)) continue;
    for (int k = 0; k < 2; k++)
      for (int l = 0; l < 2; l++)
        for (int a = 0; a < np; a++)
          K[k][l] -= ev->dQdq[TPJB_Q_EX + k][pk[a]] * X[a][l];
    for (int a = 0; a < np; a++)
      for (int l = 0; l < 2; l++) B->dpde[i][pq[a]][l] = -X[a][l];
  }
}

/* Journal step de = -K^+ R (scaled), truncated SVD of the 2 x 2 condensed
 * stiffness; in a direction without stiffness the journal stays where it
 * is (as newton_step). Returns the rank. */
static int journal_step(tpjb_bearing *B, double K[2][2], const double r[2],
                        double Cb, double de[2]) {
  double Js[4], s[2], U[4], VT[4];
  for (int k = 0; k < 2; k++)
    for (int l = 0; l < 2; l++) Js[k + 2 * l] = K[k][l] * Cb / B->force_scale;
  de[0] = de[1] = 0.0;
  if (LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'A', 'A', 2, 2, Js, 2, s, U, 2, VT,
                          2, B->lswork, B->lslwork) != 0)
    return 0;
  int rank = 0;
  for (int k = 0; k < 2; k++) {
    if (!(s[k] > B->c.solver.newton.svd_cut * s[0])) continue;
    rank++;
    double t = -(U[0 + 2 * k] * r[0] + U[1 + 2 * k] * r[1]) / s[k];
    de[0] += VT[k + 2 * 0] * t;
    de[1] += VT[k + 2 * 1] * t;
  }
  for (int k = rank; k < 2; k++) { /* keep the journal along the null vector */
    double x0 = B->journal[0] / Cb + de[0], y0 = B->journal[1] / Cb + de[1];
    double cn = -(VT[k + 0] * x0 + VT[k + 2] * y0);
    de[0] += cn * VT[k + 0];
    de[1] += cn * VT[k + 2];
  }
  return rank;
}

/* The robust path (E4): every pad brought to its own equilibrium at the
 * journal position (the first time by a scan of its tilt range), then
 * Newton on the journal position alone with the condensed stiffness, a
 * step limit of half a clearance and a backtracking line search on the
 * squared journal residual; at each trial position the pads start from
 * their linear prediction. Ends with a coupled evaluation: the residual
 * reported is that of E1 with every pad's state as found. hist (64 slots)
 * gets the journal residual per iteration from slot *iters on. */
static int robust_solve(tpjb_bearing *B, tpjb_ctx *ctx, double *hist,
                        int *iters, double *rnorm_out, long *evals) {
  const tpjb_case *c = &B->c;
  const tpjb_solver_params *sp = &c->solver;
  const tpjb_pad_params *p0 = &c->bearing.pads[0];
  const double Cb = c->bearing.type == TPJB_BEARING_TILTING_PAD
                        ? p0->Cp * (1.0 - p0->preload) : p0->Cp;
  tpjb_pad_conditions cond;
  conditions(B, &cond);
  build_map(B);
  const unsigned mask = journal_mask(B);
  double rn = INFINITY, r[2];
  int it = 0;
  int st = pads_solve(B, &cond, mask, 1, evals);
  while (st >= 0 && mask) {
    rn = journal_residual(B, r);
    if (*iters + it < 64) hist[*iters + it] = rn;
    if (conv_norm(B, r, 2) <= sp->tol) break;
    if (it >= sp->max_iter) {
      st = TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                      "no convergence in %d iterations, residual %.3g",
                      sp->max_iter, rn);
      break;
    }
    it++;
    double K[2][2], de[2];
    condensed_stiffness(B, K);
    B->rank = journal_step(B, K, r, Cb, de);
    /* step limit on the films, the pads following by their prediction */
    double dmax, du[TPJB_MAX_PADS];
    {
      double dem[2] = {de[0] * Cb, de[1] * Cb};
      for (int i = 0; i < B->n_pads; i++)
        du[i] = B->dpde[i][1][0] * dem[0] + B->dpde[i][1][1] * dem[1];
      dmax = film_step(B, dem, du);
    }
    double alpha = dmax > STEP_LIMIT ? STEP_LIMIT / dmax : 1.0;
    double phi0 = r[0] * r[0] + r[1] * r[1];
    memcpy(B->save_journal, B->journal, sizeof B->journal);
    memcpy(B->save_q, B->pad_q, sizeof B->save_q);
    memcpy(B->save_frozen, B->frozen, sizeof B->save_frozen);
    int accepted = 0;
    const int max_bt = sp->max_backtrack < 12 ? sp->max_backtrack : 12;
    for (int bt = 0; bt <= max_bt && !accepted; bt++, alpha *= 0.5) {
      double d[2] = {alpha * de[0] * Cb, alpha * de[1] * Cb};
      for (int k = 0; k < 2; k++) B->journal[k] = B->save_journal[k] + d[k];
      for (int i = 0; i < B->n_pads; i++) {
        B->frozen[i] = B->save_frozen[i];
        for (int a = 0; a < 3; a++)
          B->pad_q[i][a] = B->save_q[i][a] + B->dpde[i][a][0] * d[0] +
                           B->dpde[i][a][1] * d[1];
      }
      st = pads_solve(B, &cond, mask, 0, evals);
      if (st == TPJB_ERR_NO_SOLUTION || st == TPJB_ERR_NOT_CONVERGED) continue;
      if (st < 0) break;
      double rt[2];
      journal_residual(B, rt);
      if (rt[0] * rt[0] + rt[1] * rt[1] <= (1.0 - 1e-4 * alpha) * phi0)
        accepted = 1;
    }
    if (st < 0 && st != TPJB_ERR_NO_SOLUTION && st != TPJB_ERR_NOT_CONVERGED)
      break;
    if (!accepted) {
      memcpy(B->journal, B->save_journal, sizeof B->journal);
      memcpy(B->pad_q, B->save_q, sizeof B->save_q);
      memcpy(B->frozen, B->save_frozen, sizeof B->save_frozen);
      st = pads_solve(B, &cond, mask, 0, evals);
      if (st >= 0 && rn <= POLISH_RESIDUAL) break; /* polished below */
      if (st >= 0)
        st = TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                        "line search failed at iteration %d, residual %.3g "
                        "(tolerance %.3g)", it, rn, sp->tol);
      break;
    }
    st = 0;
  }
  *iters += it;
  if (st < 0) {
    *rnorm_out = rn;
    return st;
  }
  /* the coupled residual at the state found (E1), and the rank */
  build_map(B);
  st = evaluate(B, B->r, B->J);
  (*evals)++;
  if (st != 0) {
    *rnorm_out = rn;
    return st < 0 ? st : TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                                    "a tilting pad lost its pressure");
  }
  rn = conv_norm(B, B->r, B->nv);
  if (rn > sp->tol && rn <= POLISH_RESIDUAL) {
    /* the pads' own tolerances and round-off left the coupled residual a
     * little above tol: polish with the coupled iteration */
    int it2 = 0;
    st = newton(B, ctx, sp->tol, sp->max_iter, 0, NULL, &it2, &rn, evals);
    *iters += it2;
    *rnorm_out = rn;
    return st;
  }
  if (B->nv > 0) newton_step(B);
  *rnorm_out = rn;
  if (rn <= sp->tol) return 0;
  return TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                    "residual %.3g after the robust iteration", rn);
}

/* How far the journal can travel along the unit direction d before the
 * film closes at a cell centre or a face of any pad (at most cap): from
 * the current state, or with the journal centred (centred = 1). */
static double closing_travel(tpjb_bearing *B, const double d[2], int centred,
                             double cap) {
  double smax = cap;
  for (int i = 0; i < B->n_pads; i++) {
    const tpjb_film *f = tpjb_pad_film(B->pads[i]);
    double q[TPJB_Q_COUNT];
    pad_state(B, i, q);
    if (centred) q[TPJB_Q_EX] = q[TPJB_Q_EY] = 0.0;
    for (int at = TPJB_AT_CELLS; at <= TPJB_AT_ZFACES; at++) {
      const int n = tpjb_film_points(f, (tpjb_film_at)at);
      tpjb_film_thickness(f, (tpjb_film_at)at, q, B->wh);
      const double *gx = tpjb_film_basis(f, (tpjb_film_at)at, TPJB_Q_EX);
      const double *gy = tpjb_film_basis(f, (tpjb_film_at)at, TPJB_Q_EY);
      for (int m = 0; m < n; m++) {
        const double gd = gx[m] * d[0] + gy[m] * d[1];
        if (gd < 0.0) smax = fmin(smax, -B->wh[m] / gd);
      }
    }
  }
  return smax;
}

/* Load beyond the film's capacity (E6): a failed solve that ended with
 * the film nearly closed (h_min below CAPACITY_HMIN_FRACTION of the
 * clearance). The journal is moved on from there towards the closed film
 * along its displacement, in CAPACITY_PROBES steps halving the distance
 * left, the pads re-solved at each; when the film force against the load
 * stays below the load all the way, the load is beyond the film's capacity
 * there (a discrete film's capacity is finite: as h -> 0 at a face its
 * flux vanishes but the pressure stays bounded by the neighbouring cells;
 * it grows with the mesh). Rigid pivots and fixed pads only (flexible
 * pivots retreat). Restores the state; returns TPJB_ERR_NO_SOLUTION with
 * the reason, or 0. */
#define CAPACITY_HMIN_FRACTION 0.1
#define CAPACITY_PROBES 12
static int beyond_capacity(tpjb_bearing *B, tpjb_ctx *ctx, long *evals) {
  const tpjb_case *c = &B->c;
  const double *W = c->operating.load;
  const double Wn = hypot(W[0], W[1]), jn = hypot(B->journal[0], B->journal[1]);
  if (c->operating.given_position || B->journal_fixed || !(Wn > 0.0) ||
      !(jn > 0.0))
    return 0;
  const tpjb_pad_params *p0 = &c->bearing.pads[0];
  const double Cref = c->bearing.type == TPJB_BEARING_TILTING_PAD
                          ? p0->Cp * (1.0 - p0->preload) : p0->Cp;
  double hmin = INFINITY; /* over the cells and faces (the film's edges) */
  for (int i = 0; i < B->n_pads; i++) {
    const tpjb_pad_params *pp = &c->bearing.pads[i];
    if (pp->tilt_free && tpjb_pivot_is_flexible(&pp->pivot)) return 0;
    if (!B->evaluated[i]) return 0;
    const tpjb_film *f = tpjb_pad_film(B->pads[i]);
    double q[TPJB_Q_COUNT];
    pad_state(B, i, q);
    for (int at = TPJB_AT_CELLS; at <= TPJB_AT_ZFACES; at++) {
      const int n = tpjb_film_points(f, (tpjb_film_at)at);
      tpjb_film_thickness(f, (tpjb_film_at)at, q, B->wh);
      for (int m = 0; m < n; m++) hmin = fmin(hmin, B->wh[m]);
    }
  }
  if (!(hmin < CAPACITY_HMIN_FRACTION * Cref)) return 0;
  const double d[2] = {B->journal[0] / jn, B->journal[1] / jn};
  /* journal travel to the closed film along d */
  const double smax = closing_travel(B, d, 0, INFINITY);
  if (!(smax > 0.0 && isfinite(smax))) return 0;
  memcpy(B->save_journal, B->journal, sizeof B->journal);
  memcpy(B->save_q, B->pad_q, sizeof B->save_q);
  memcpy(B->save_frozen, B->frozen, sizeof B->save_frozen);
  tpjb_pad_conditions cond;
  conditions(B, &cond);
  double Fmax = -INFINITY;
  int ok = 1;
  for (int k = 1; k <= CAPACITY_PROBES && ok; k++) {
    const double s = smax * (1.0 - ldexp(1.0, -k));
    for (int a = 0; a < 2; a++) B->journal[a] = B->save_journal[a] + s * d[a];
    const int st = pads_solve(B, &cond, journal_mask(B), 1, evals);
    if (st == TPJB_ERR_NOMEM) return st;
    if (st < 0) { ok = 0; break; }
    double F = 0.0; /* the film force against the load */
    for (int i = 0; i < B->n_pads; i++)
      F -= (B->ev[i].Q[TPJB_Q_EX] * W[0] + B->ev[i].Q[TPJB_Q_EY] * W[1]) / Wn;
    Fmax = fmax(Fmax, F);
  }
  memcpy(B->journal, B->save_journal, sizeof B->journal);
  memcpy(B->pad_q, B->save_q, sizeof B->save_q);
  memcpy(B->frozen, B->save_frozen, sizeof B->save_frozen);
  build_map(B);
  int st = evaluate(B, B->r, NULL);
  (*evals)++;
  if (st < 0) return st;
  tpjb_ctx_clear(B->err);
  if (!ok || !(Fmax < Wn)) return 0;
  return TPJB_ERROR(ctx, TPJB_ERR_NO_SOLUTION,
                    "load beyond the film's capacity: the journal reached the "
                    "closed film (h_min %.3g um, %.3g of the clearance) and, "
                    "moved on towards it, the film carries at most %.4g N "
                    "against the %.4g N load (the capacity of the discrete "
                    "film grows with the mesh, here %d x %d cells per pad)",
                    1e6 * hmin, hmin / Cref, Fmax, Wn, c->mesh.nx, c->mesh.nz);
}

/* Continuation in the load magnitude (E4): when the paths above fail,
 * the load is applied in steps, W_k = s_k W, from s = CONT_START (a light
 * load, solved from the wedge start), each solve (the coupled iteration)
 * starting from the last equilibrium; a step that fails is retried from
 * that equilibrium with its factor square-rooted. The path of equilibria
 * from a light load keeps the journal on the branch that reaches the load
 * (a heavy load near a groove or a pad edge, where the iteration from the
 * wedge start ends on the closed film elsewhere). At most CONT_SOLVES
 * solves; the factor stops below CONT_MIN_FACTOR. Returns 0 with the state
 * at the full load, else the last failure (state at the last equilibrium;
 * message recorded). */
#define CONT_START 0.03125
#define CONT_SOLVES 40
#define CONT_MIN_FACTOR 1.01
static int load_continuation(tpjb_bearing *B, tpjb_ctx *ctx, int *iters,
                             double *rnorm, long *evals) {
  tpjb_operating *op = &B->c.operating;
  const double W0[2] = {op->load[0], op->load[1]};
  const tpjb_solver_params *sp = &B->c.solver;
  double s_ok = 0.0, s = CONT_START, g = 2.0;
  double sj[2] = {0.0, 0.0}, sq[TPJB_MAX_PADS][3] = {{0.0}};
  int sf[TPJB_MAX_PADS] = {0};
  int st = TPJB_ERR_NOT_CONVERGED, n = 0, n_ok = 0;
  /* the equilibrium before the last (secant predictor) */
  double s_pv = -1.0, pj[2] = {0.0, 0.0}, pq[TPJB_MAX_PADS][3] = {{0.0}};
  double s_last = -1.0; /* the load factor of sj, sq, sf */
  int pf[TPJB_MAX_PADS] = {0}, predicted = 0;
  op->load[0] = s * W0[0];
  op->load[1] = s * W0[1];
  initial_state(B);
  for (int i = 0; i < B->n_pads; i++) tpjb_pad_reset(B->pads[i]);
  while (n < CONT_SOLVES) {
    op->load[0] = s * W0[0];
    op->load[1] = s * W0[1];
    build_map(B);
    int it = 0;
    double rn = INFINITY;
    st = newton(B, ctx, sp->tol, sp->max_iter, 1, NULL, &it, &rn, evals);
    n++;
    *iters += it;
    *rnorm = rn;
    if (st == TPJB_ERR_NOMEM) break;
    if (st == 0) {
      s_ok = s;
      if (s_ok >= 1.0) break;
      /* two steps in a row taken: the factor grows back towards 2 (a
       * single hard step must not slow the rest of the path) */
      if (++n_ok >= 2) g = fmin(2.0, g * g);
      s_pv = s_last;
      memcpy(pj, sj, sizeof pj);
      memcpy(pq, sq, sizeof pq);
      memcpy(pf, sf, sizeof pf);
      s_last = s;
      memcpy(sj, B->journal, sizeof sj);
      memcpy(sq, B->pad_q, sizeof sq);
      memcpy(sf, B->frozen, sizeof sf);
    } else {
      if (s_ok == 0.0) { /* the light load itself: lighter */
        if (s < 1e-4) break;
        s *= 0.25;
        initial_state(B);
        for (int i = 0; i < B->n_pads; i++) tpjb_pad_reset(B->pads[i]);
        continue;
      }
      memcpy(B->journal, sj, sizeof sj);
      memcpy(B->pad_q, sq, sizeof sq);
      memcpy(B->frozen, sf, sizeof sf);
      n_ok = 0;
      if (predicted) { /* the same step again from the last equilibrium */
        predicted = 0;
        continue;
      }
      g = sqrt(g);
      if (g < CONT_MIN_FACTOR) break;
    }
    s = fmin(1.0, s_ok * g);
    /* secant predictor along the path of equilibria: the state
     * extrapolated linearly in the load factor from the last two (the
     * journal and pivots of heavily loaded flexible pivots travel tens of
     * clearances, nearly in proportion to the load) */
    predicted = s_pv >= 0.0 && s_last > s_pv &&
                memcmp(pf, sf, sizeof pf) == 0;
    if (predicted) {
      const double t = (s - s_last) / (s_last - s_pv);
      for (int k = 0; k < 2; k++) B->journal[k] = sj[k] + t * (sj[k] - pj[k]);
      for (int i = 0; i < B->n_pads; i++)
        if (!sf[i])
          for (int k = 0; k < 3; k++)
            B->pad_q[i][k] = sq[i][k] + t * (sq[i][k] - pq[i][k]);
    }
  }
  op->load[0] = W0[0];
  op->load[1] = W0[1];
  build_map(B);
  if (st == 0 && s_ok >= 1.0) return 0;
  if (st == 0 || st == TPJB_ERR_NOT_CONVERGED)
    st = TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                    "continuation in the load reached %.4g of it (%d solves)",
                    s_ok, n);
  return st;
}

/* Polar search for fixed-geometry bearings (E6): the journal position is
 * the only unknown, written e = s D(phi) (cos phi, sin phi), D(phi) the
 * journal's travel from the bearing centre to the closed film along phi
 * (at most POLAR_DMAX clearances where the film does not close), s in
 * [0, 1). On a ladder of POLAR_LEVELS closing fractions s (1/256 ...
 * 1/2, then 1 - 2^-k up to 1 - 2^-POLAR_TOP; rungs inserted halfway where
 * a branch is not followed) the attitudes phi where the film force has
 * the load's direction (F x W = 0, F.W < 0) are bracketed by a scan of
 * POLAR_NPHI attitudes and found by safeguarded regula falsi; along a
 * branch (nearest attitude on the next rung) |F| - |W| changing sign, or
 * a fold pair across it, brackets the equilibrium, bisected in s, and the
 * coupled iteration finishes from there. Pads are evaluated by the line
 * search's evaluation (pads_solve), no allocation. */
#define POLAR_NPHI 72
#define POLAR_TOP 20
#define POLAR_LOW 8
#define POLAR_LEVELS (POLAR_LOW + POLAR_TOP)
#define POLAR_MAXROOTS 16
#define POLAR_DMAX 64.0
#define POLAR_BISECT 14
#define POLAR_RF_ITERS 100
#define POLAR_MAXLEVELS (POLAR_LEVELS + 16)
#define POLAR_FOLD_EXTEND 8

static double polar_level(int k) {
  return k < POLAR_LOW ? ldexp(1.0, k - POLAR_LOW) /* 1/256 ... 1/2 */
                       : 1.0 - ldexp(1.0, -(k - POLAR_LOW + 2));
}

/* Journal travel from the centre to the closed film along phi. */
static double polar_reach(tpjb_bearing *B, double phi) {
  const double d[2] = {cos(phi), sin(phi)};
  return closing_travel(B, d, 1, POLAR_DMAX * B->c.bearing.pads[0].Cp);
}

/* Film force at (s, phi): *cr = (F x W)/|W|^2, *fw = -F.W/|W|^2 (> 0 when
 * the force opposes the load), *fn = |F|/|W|. Returns a status. */
static int polar_eval(tpjb_bearing *B, const tpjb_pad_conditions *cond,
                      double s, double phi, double *cr, double *fw,
                      double *fn, long *evals) {
  const double *W = B->c.operating.load;
  const double W2 = W[0] * W[0] + W[1] * W[1];
  const double e = s * polar_reach(B, phi);
  B->journal[0] = e * cos(phi);
  B->journal[1] = e * sin(phi);
  const int st = pads_solve(B, cond, 0u, 0, evals);
  if (st < 0) return st;
  double F[2] = {0.0, 0.0};
  for (int i = 0; i < B->n_pads; i++) {
    F[0] += B->ev[i].Q[TPJB_Q_EX];
    F[1] += B->ev[i].Q[TPJB_Q_EY];
  }
  *cr = (F[0] * W[1] - F[1] * W[0]) / W2;
  *fw = -(F[0] * W[0] + F[1] * W[1]) / W2;
  *fn = hypot(F[0], F[1]) / sqrt(W2);
  return 0;
}

/* Roots in phi of the cross product with the force against the load, in
 * [a, a + span] scanned at n + 1 points; phi and |F|/|W| of each (at most
 * POLAR_MAXROOTS). Returns the count or a negative status (NOMEM only;
 * failed points are skipped). */
static int polar_roots(tpjb_bearing *B, const tpjb_pad_conditions *cond,
                       double s, double a, double span, int n, double *rphi,
                       double *rg, long *evals) {
  int nr = 0;
  double p0 = a, c0 = 0.0, w0 = 0.0, g0 = 0.0;
  int ok0 = 0;
  for (int k = 0; k <= n && nr < POLAR_MAXROOTS; k++) {
    const double p1 = a + span * k / n;
    double c1, w1, g1;
    int st = polar_eval(B, cond, s, p1, &c1, &w1, &g1, evals);
    if (st == TPJB_ERR_NOMEM) return st;
    const int ok1 = st >= 0;
    if (ok0 && ok1 && (c0 <= 0.0) != (c1 <= 0.0) && (w0 > 0.0 || w1 > 0.0)) {
      /* regula falsi (Illinois) on [p0, p1], safeguarded: a step that
       * does not halve the bracket is followed by a bisection, so a root
       * where the direction turns steeply (the film all but closed at a
       * cell) is still resolved to 1e-13 rad within POLAR_RF_ITERS */
      double la = p0, lb = p1, ca = c0, cb = c1, pm = p0, cm, wm = 0.0,
             gm = 0.0, width = fabs(p1 - p0);
      int side = 0, good = 1, bisect = 0;
      for (int it = 0; it < POLAR_RF_ITERS; it++) {
        pm = bisect ? 0.5 * (la + lb) : (la * cb - lb * ca) / (cb - ca);
        if (!(pm > fmin(la, lb) && pm < fmax(la, lb))) pm = 0.5 * (la + lb);
        st = polar_eval(B, cond, s, pm, &cm, &wm, &gm, evals);
        if (st == TPJB_ERR_NOMEM) return st;
        if (st < 0) { good = 0; break; }
        if (fabs(cm) <= 1e-12 * gm || fabs(lb - la) < 1e-13) break;
        if ((cm <= 0.0) == (ca <= 0.0)) {
          la = pm; ca = cm;
          if (side == -1) cb *= 0.5;
          side = -1;
        } else {
          lb = pm; cb = cm;
          if (side == 1) ca *= 0.5;
          side = 1;
        }
        bisect = fabs(lb - la) > 0.5 * width;
        if (bisect) side = 0;
        width = fabs(lb - la);
      }
      /* a root, not a jump of the direction across the load's (the
       * force turning steeply where the film all but closes) */
      if (good && wm > 0.0 && fabs(cm) <= 1e-6 * gm) {
        rphi[nr] = pm;
        rg[nr] = gm;
        nr++;
      }
    }
    p0 = p1; c0 = c1; w0 = w1; g0 = g1; ok0 = ok1;
  }
  (void)g0;
  return nr;
}

static double ang_dist(double a, double b) {
  double d = fmod(fabs(a - b), 2.0 * TPJB_PI);
  return d > TPJB_PI ? 2.0 * TPJB_PI - d : d;
}

/* Index of the root of b[0..nb) nearest to a (within w), or -1. */
static int polar_nearest(double a, const double *b, int nb, double w) {
  int j = -1;
  for (int l = 0; l < nb; l++)
    if (ang_dist(b[l], a) < w &&
        (j < 0 || ang_dist(b[l], a) < ang_dist(b[j], a)))
      j = l;
  return j;
}

/* The partner of root m of rung ka on rung kb: the mutually nearest root
 * (the same branch), or -1. */
static int polar_partner(const double (*phi)[POLAR_MAXROOTS], const int *nr,
                         int ka, int m, int kb, double w) {
  const int j = polar_nearest(phi[ka][m], phi[kb], nr[kb], w);
  if (j < 0 || polar_nearest(phi[kb][j], phi[ka], nr[ka], w) != m) return -1;
  return j;
}

/* Does rung ka or kb = ka + 1 hold an odd number of roots without a
 * partner on the other (a branch not followed between them)? */
static int polar_odd(const double (*phi)[POLAR_MAXROOTS], const int *nr,
                     int ka, double w) {
  for (int side = 0; side < 2; side++) {
    const int a = side ? ka + 1 : ka, b = side ? ka : ka + 1;
    int nl = 0;
    for (int m = 0; m < nr[a]; m++) nl += polar_partner(phi, nr, a, m, b, w) < 0;
    if (nl % 2) return 1;
  }
  return 0;
}

/* A branch whose force crosses the load's magnitude between (slo, plo),
 * below the load, and (shi, phu), above it: bisected in s POLAR_BISECT
 * times, the attitude re-found within win of the last; the last point in
 * *s_out, *p_out. Returns 0 or a negative status (NOMEM). */
static int polar_branch_bisect(tpjb_bearing *B, const tpjb_pad_conditions *cond,
                               double slo, double plo, double shi, double phu,
                               double win, double *s_out, double *p_out,
                               long *evals) {
  *s_out = shi;
  *p_out = phu;
  for (int b = 0; b < POLAR_BISECT; b++) {
    const double sm = 0.5 * (slo + shi);
    const double pr = plo + 0.5 * remainder(phu - plo, 2.0 * TPJB_PI);
    double rp[POLAR_MAXROOTS], rgm[POLAR_MAXROOTS];
    const int n = polar_roots(B, cond, sm, pr - win, 2.0 * win, 12, rp, rgm,
                              evals);
    if (n < 0) return n;
    int q = -1;
    for (int l = 0; l < n; l++)
      if (q < 0 || ang_dist(rp[l], pr) < ang_dist(rp[q], pr)) q = l;
    if (q < 0) break;
    if (rgm[q] < 1.0) { slo = sm; plo = rp[q]; }
    else { shi = sm; phu = rp[q]; }
    *s_out = sm;
    *p_out = rp[q];
  }
  return 0;
}

/* A fold pair across the load's magnitude: on rung s_out the roots pa
 * (below the load) and pb (above it), which have no partners on rung
 * s_in (their branches meet in a fold between). The fold is followed
 * inwards by bisection in s, keeping the pair (the roots nearest pa and
 * pb in the window spanning them) while it stays across the load's
 * magnitude; when both roots of a rung fall on one side, the crossing lies
 * on one branch between that rung and the last, bisected as a branch.
 * Where rung s_in only missed the pair (two roots within one step of its
 * attitude scan), the search goes on past it. Ends with the points to
 * start Newton from: p[0], p[1] on rung *s_at. Returns 0 or a negative
 * status. */
static int polar_fold_bisect(tpjb_bearing *B, const tpjb_pad_conditions *cond,
                             double s_in, double s_out, double pa, double pb,
                             double win, double *s_at, double p[2],
                             long *evals) {
  /* the pair found at every bisection point: rung s_in missed it (two
   * roots within one attitude step of its scan), the fold lies beyond
   * it; the bracket is moved on past s_in, twice as far each time (at
   * most POLAR_FOLD_EXTEND times) */
  for (int ext = 0; ext <= POLAR_FOLD_EXTEND; ext++) {
    int missed = 0;
    const double d = s_out - s_in;
    for (int b = 0; b < POLAR_BISECT; b++) {
      const double sm = 0.5 * (s_in + s_out);
      const double mid = pa + 0.5 * remainder(pb - pa, 2.0 * TPJB_PI);
      const double half = 0.5 * ang_dist(pa, pb) + win;
      double rp[POLAR_MAXROOTS], rgm[POLAR_MAXROOTS];
      const int n = polar_roots(B, cond, sm, mid - half, 2.0 * half, 24, rp,
                                rgm, evals);
      if (n < 0) return n;
      int ia = -1, ib = -1;
      for (int l = 0; l < n; l++)
        if (ia < 0 || ang_dist(rp[l], pa) < ang_dist(rp[ia], pa)) ia = l;
      for (int l = 0; l < n; l++)
        if (l != ia && (ib < 0 || ang_dist(rp[l], pb) < ang_dist(rp[ib], pb)))
          ib = l;
      if (ib < 0) { /* the fold lies further out */
        s_in = sm;
        missed = 1;
        continue;
      }
      if (rgm[ia] < 1.0 && !(rgm[ib] < 1.0)) { /* still across: inwards */
        s_out = sm;
        pa = rp[ia];
        pb = rp[ib];
        continue;
      }
      /* both below: the crossing is on pb's branch between sm and s_out;
       * both above: on pa's */
      const int below = rgm[ia] < 1.0;
      *s_at = s_out;
      int st = below ? polar_branch_bisect(B, cond, sm, rp[ib], s_out, pb,
                                           win, s_at, &p[0], evals)
                     : polar_branch_bisect(B, cond, s_out, pa, sm, rp[ia],
                                           win, s_at, &p[0], evals);
      p[1] = p[0];
      return st;
    }
    const double s_next = fmin(polar_level(POLAR_LEVELS - 1),
                               fmax(0.0, s_in - 2.0 * d));
    if (missed || s_next == s_in) break;
    s_out = s_in;
    s_in = s_next;
  }
  *s_at = s_out;
  p[0] = pa;
  p[1] = pb;
  return 0;
}

/* The coupled iteration (E2) from the journal at (s, phi) of the polar
 * search. Returns its status (the message cleared on failure). */
static int polar_newton(tpjb_bearing *B, tpjb_ctx *ctx, double s, double ph,
                        int *iters, double *rnorm, long *evals) {
  const double e = s * polar_reach(B, ph);
  B->journal[0] = e * cos(ph);
  B->journal[1] = e * sin(ph);
  build_map(B);
  int it = 0;
  double rn = INFINITY;
  int st = newton(B, ctx, B->c.solver.tol, B->c.solver.max_iter, 1, NULL, &it,
                  &rn, evals);
  *iters += it;
  *rnorm = rn;
  if (st != 0 && st != TPJB_ERR_NOMEM) tpjb_ctx_clear(ctx);
  return st;
}

/* The polar search above; returns 0 (converged, the state set), a
 * TPJB_ERR_NO_SOLUTION with the reason, or TPJB_ERR_NOT_CONVERGED. */
static int polar_solve(tpjb_bearing *B, tpjb_ctx *ctx, int *iters,
                       double *rnorm, long *evals) {
  const tpjb_case *c = &B->c;
  const double *W = c->operating.load;
  const double Wn = hypot(W[0], W[1]);
  tpjb_pad_conditions cond;
  conditions(B, &cond);
  double phi[POLAR_MAXLEVELS][POLAR_MAXROOTS], g[POLAR_MAXLEVELS][POLAR_MAXROOTS];
  double lv[POLAR_MAXLEVELS]; /* the rungs' closing fractions, ascending */
  int nr[POLAR_MAXLEVELS];
  double gmax = 0.0, gmin = INFINITY;
  int n_roots = 0, nlev = POLAR_LEVELS;
  const double wmatch = TPJB_PI / 4.0; /* the same branch on the next rung */
  B->journal_fixed = 0;
  build_map(B);
  for (int k = 0; k < POLAR_LEVELS; k++) {
    lv[k] = polar_level(k);
    const int n = polar_roots(B, &cond, lv[k], 0.0, 2.0 * TPJB_PI,
                              POLAR_NPHI, phi[k], g[k], evals);
    if (n < 0) return n;
    nr[k] = n;
  }
  /* a root without a partner on the neighbouring rung is normal at a fold
   * (they come in pairs); an odd count means a branch moved more than
   * wmatch between the rungs (the force turning fast as the film closes)
   * or ended there: a rung is inserted halfway (at most
   * POLAR_MAXLEVELS - POLAR_LEVELS of them) until the branches match */
  for (int k = 0; k + 1 < nlev && nlev < POLAR_MAXLEVELS;) {
    if (!polar_odd((const double (*)[POLAR_MAXROOTS])phi, nr, k, wmatch) ||
        !(lv[k + 1] - lv[k] > 1e-9 * lv[k + 1])) {
      k++;
      continue;
    }
    memmove(lv + k + 2, lv + k + 1, sizeof lv[0] * (size_t)(nlev - k - 1));
    memmove(phi + k + 2, phi + k + 1, sizeof phi[0] * (size_t)(nlev - k - 1));
    memmove(g + k + 2, g + k + 1, sizeof g[0] * (size_t)(nlev - k - 1));
    memmove(nr + k + 2, nr + k + 1, sizeof nr[0] * (size_t)(nlev - k - 1));
    nlev++;
    lv[k + 1] = 0.5 * (lv[k] + lv[k + 2]);
    const int n = polar_roots(B, &cond, lv[k + 1], 0.0, 2.0 * TPJB_PI,
                              POLAR_NPHI, phi[k + 1], g[k + 1], evals);
    if (n < 0) return n;
    nr[k + 1] = n;
  }
  for (int k = 0; k < nlev; k++) {
    n_roots += nr[k];
    for (int m = 0; m < nr[k]; m++) {
      gmax = fmax(gmax, g[k][m]);
      gmin = fmin(gmin, g[k][m]);
    }
  }
  /* brackets along the branches, lowest s first, then Newton */
  const double win = 3.0 * 2.0 * TPJB_PI / POLAR_NPHI;
  int crossing = 0; /* a branch may pass through |F| = |W| */
  int n_tried = 0, n_lone = 0, n_fold = 0, n_low = 0;
  double glo = 0.0, ghi = INFINITY; /* the largest below, least above 1 */
  for (int k = 0; k < nlev; k++)
    for (int m = 0; m < nr[k]; m++) {
      if (g[k][m] < 1.0) glo = fmax(glo, g[k][m]);
      else ghi = fmin(ghi, g[k][m]);
    }
  /* a branch above the load on the lowest rung may cross it below
   * (nearer the centre): no conclusion there */
  for (int m = 0; m < nr[0]; m++)
    if (g[0][m] >= 1.0) {
      crossing = 1;
      n_low++;
    }
  for (int k = 0; k + 1 < nlev; k++) {
    /* roots without a partner on the other rung were born (or end) in a
     * fold between the rungs, in pairs of neighbours: a pair across 1
     * passes through the load's magnitude on its fold */
    for (int side = 0; side < 2; side++) {
      const int ka = side ? k + 1 : k, kb = side ? k : k + 1;
      int lone[POLAR_MAXROOTS], nl = 0;
      for (int m = 0; m < nr[ka]; m++)
        if (polar_partner((const double (*)[POLAR_MAXROOTS])phi, nr, ka, m,
                          kb, wmatch) < 0)
          lone[nl++] = m;
      if (nl % 2) { /* not in pairs: no conclusion */
        crossing = 1;
        n_lone++;
      }
      for (int l = 0; l < nl; l++)
        for (int q = l + 1; q < nl; q++)
          if ((g[ka][lone[l]] < 1.0) != (g[ka][lone[q]] < 1.0)) {
            /* a fold across the load's magnitude, followed to where it
             * passes through it; Newton from there */
            crossing = 1;
            n_fold++;
            const int lo = g[ka][lone[l]] < 1.0 ? lone[l] : lone[q];
            const int hi = lo == lone[l] ? lone[q] : lone[l];
            double s_at, pf[2];
            int st = polar_fold_bisect(B, &cond, lv[kb], lv[ka], phi[ka][lo],
                                       phi[ka][hi], win, &s_at, pf, evals);
            if (st < 0) return st;
            for (int r = 0; r < (pf[1] == pf[0] ? 1 : 2); r++) {
              st = polar_newton(B, ctx, s_at, pf[r], iters, rnorm, evals);
              if (st == 0 || st == TPJB_ERR_NOMEM) return st;
            }
          }
    }
    for (int m = 0; m < nr[k + 1]; m++) {
      /* the same branch on rung k, its force across the load's magnitude
       * between the rungs (rising towards the closed film, or falling
       * where the film does not close and the journal moves away) */
      const int j = polar_partner((const double (*)[POLAR_MAXROOTS])phi, nr,
                                  k + 1, m, k, wmatch);
      if (j < 0 || (g[k][j] < 1.0) == (g[k + 1][m] < 1.0)) continue;
      crossing = 1;
      n_tried++;
      const int up = g[k][j] < 1.0; /* below the load on the inner rung */
      double s_at, p_at;
      int st = polar_branch_bisect(B, &cond, lv[up ? k : k + 1],
                                   up ? phi[k][j] : phi[k + 1][m],
                                   lv[up ? k + 1 : k],
                                   up ? phi[k + 1][m] : phi[k][j], win, &s_at,
                                   &p_at, evals);
      if (st < 0) return st;
      st = polar_newton(B, ctx, s_at, p_at, iters, rnorm, evals);
      if (st == 0 || st == TPJB_ERR_NOMEM) return st;
    }
  }
  /* a branch above the load on the outermost rung in a direction where
   * the film does not close within POLAR_DMAX clearances may cross it
   * further out: no equilibrium within that reach */
  int n_far = 0;
  double gfar = INFINITY;
  for (int m = 0; m < nr[nlev - 1]; m++)
    if (g[nlev - 1][m] >= 1.0 &&
        polar_reach(B, phi[nlev - 1][m]) >= POLAR_DMAX * c->bearing.pads[0].Cp) {
      n_far++;
      gfar = fmin(gfar, g[nlev - 1][m]);
    }
  if (!crossing && n_far)
    return TPJB_ERROR(
        ctx, TPJB_ERR_NO_SOLUTION,
        "no equilibrium within %g clearances of the bearing centre: where "
        "the film force opposes the load it still carries more than the "
        "%.4g N load (at least %.4g N) with the journal that far from the "
        "arc, where the film does not close (the film does not hold the "
        "journal within the thin film's range; %d x %d cells per pad)",
        POLAR_DMAX, Wn, gfar * Wn, c->mesh.nx, c->mesh.nz);
  if (!crossing) {
    char below[96] = "none", above[96] = "none";
    if (glo > 0.0)
      snprintf(below, sizeof below, "at most %.4g N", glo * Wn);
    if (isfinite(ghi))
      snprintf(above, sizeof above, "at least %.4g N", ghi * Wn);
    return TPJB_ERROR(
        ctx, TPJB_ERR_NO_SOLUTION,
        "no equilibrium on this mesh: %s; the journal positions where the "
        "film force opposes the load (%d found: %d eccentricities from 1/%d "
        "to 1 - 2^-%d of the journal's travel to the closed film, at most "
        "%g clearances, each scanned at %d attitudes) lie on branches whose "
        "force stays below the %.4g N load (%s) or above it (%s), none "
        "passing through it (%d x %d cells per pad)",
        n_roots == 0 ? "the film force opposes the load nowhere"
        : !isfinite(ghi) ? "load beyond the film's capacity"
                         : "the film force has the load's direction only "
                           "where it is not the load's magnitude",
        n_roots, nlev, 1 << POLAR_LOW, POLAR_TOP + 1, POLAR_DMAX, POLAR_NPHI, Wn,
        below, above, c->mesh.nx, c->mesh.nz);
  }
  return TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                    "polar search (fixed geometry, %d positions where the "
                    "film force opposes the load, carrying %.4g to %.4g of "
                    "it): the iteration from %d crossings of the load's "
                    "magnitude and %d fold pairs across it did not "
                    "converge%s%s", n_roots, gmin, gmax, n_tried, n_fold,
                    n_lone ? "; a branch ends between rungs (no "
                             "conclusion)" : "",
                    n_low ? "; a branch carries more than the load on the "
                            "innermost rung (no conclusion)" : "");
}

/* Stability of each tilting pad of a converged state (E2, E4), in
 * B->unstable: a loaded pad is stable when its own tilt stiffness
 * dQ_TILT/dtilt of the last Jacobian is negative (the spurious roots of
 * overview.md §10 on nearly parallel films have it positive); a pad held
 * unloaded when just above its lift-off tilt (S_PROBE of its range) its
 * moment turns it back. The probes are followed by a coupled
 * re-evaluation. Returns the number of unstable pads. */
static int check_state(tpjb_bearing *B, long *evals) {
  const tpjb_case *c = &B->c;
  tpjb_pad_conditions cond;
  conditions(B, &cond);
  int n = 0, probed = 0;
  for (int i = 0; i < B->n_pads; i++) {
    B->unstable[i] = 0;
    if (!c->bearing.pads[i].tilt_free) continue;
    if (!B->frozen[i]) {
      B->unstable[i] = !(B->ev[i].dQdq[TPJB_Q_TILT][TPJB_Q_TILT] < 0.0);
    } else if (B->liftoff[i]) {
      tilt_frame fr;
      if (tilt_frame_of(B, i, &fr) < 0 || !fr.family) {
        B->unstable[i] = 1; /* held where it cannot lift off: not exact */
      } else {
        double f, df, M, q0 = B->pad_q[i][0];
        B->frozen[i] = 0;
        int st = tilt_eval(B, i, &cond, 0, &fr, S_PROBE, &f, &df, &M, evals);
        B->frozen[i] = 1;
        B->pad_q[i][0] = q0;
        probed = 1;
        B->unstable[i] = st != 0 || f > 0.0;
      }
    }
    n += B->unstable[i];
  }
  if (probed) {
    int st = evaluate(B, B->r, B->J);
    (*evals)++;
    if (st != 0) n++;
  }
  tpjb_ctx_clear(B->err);
  return n;
}

/* Grid sequencing of a cold start (no previous state): solve the same case
 * on a grid coarser by 2 in each direction (recursively), then start from
 * its journal position, pad states and cavitated sets. The fine solve then
 * needs a few Newton iterations and active-set iterations instead of a
 * cold descent, each of which costs a fine factorization. Best effort: on
 * any failure the fine solve simply starts cold. */
static void sequence_from_coarse(tpjb_bearing *B, tpjb_ctx *ctx) {
  const tpjb_case *c = &B->c;
  B->seq_ok = 0;
  if (c->mesh.nx < 24 || c->mesh.nz < 12 || (long)c->mesh.nx * c->mesh.nz < 600)
    return;
  tpjb_case cc = *c;
  cc.model.level = TPJB_LEVEL_HD; /* the mechanical start only */
  cc.mesh.nx = c->mesh.nx / 2;
  cc.mesh.nz = c->mesh.nz / 2;
  if (B->half && cc.mesh.nz % 2) cc.mesh.nz++; /* keep the mid-plane fold */
  tpjb_bearing *Bc = NULL;
  tpjb_bearing_result *rc = tpjb_malloc(ctx, sizeof *rc);
  if (!rc) return;
  if (tpjb_bearing_create(&cc, ctx, &Bc) == 0 &&
      tpjb__bearing_solve_mech(Bc, ctx, rc) == 0 && Bc->half == B->half) {
    B->seq_factorizations = rc->factorizations; /* counted in the stats */
    B->journal[0] = Bc->journal[0];
    B->journal[1] = Bc->journal[1];
    memcpy(B->pad_q, Bc->pad_q, sizeof B->pad_q);
    memcpy(B->frozen, Bc->frozen, sizeof B->frozen); /* unloaded pads */
    B->seq_ok = 1;
    B->seq_nx = cc.mesh.nx;
    B->seq_nz = cc.mesh.nz;
    memcpy(B->seq_journal, B->journal, sizeof B->seq_journal);
    memcpy(B->seq_q, B->pad_q, sizeof B->seq_q);
    memcpy(B->seq_frozen, B->frozen, sizeof B->seq_frozen);
    /* Richardson extrapolation (E2): the discretization error of the
     * state is O(h^2), so when the coarse solve itself started from a
     * grid coarser by exactly 2 again, q_fine ~ q_c + (q_c - q_cc)/4;
     * the fine Newton iteration then starts 10 to 100 times closer */
    if (Bc->seq_ok && 2 * cc.mesh.nx == c->mesh.nx &&
        2 * cc.mesh.nz == c->mesh.nz && 2 * Bc->seq_nx == cc.mesh.nx &&
        2 * Bc->seq_nz == cc.mesh.nz) {
      const double w = 0.25;
      if (!c->operating.given_position)
        for (int k = 0; k < 2; k++)
          B->journal[k] += w * (Bc->journal[k] - Bc->seq_journal[k]);
      for (int i = 0; i < B->n_pads; i++)
        if (!Bc->frozen[i] && !Bc->seq_frozen[i])
          for (int k = 0; k < 3; k++)
            B->pad_q[i][k] += w * (Bc->pad_q[i][k] - Bc->seq_q[i][k]);
    }
    B->has_state = 1;
    for (int i = 0; i < B->n_pads; i++) {
      const tpjb_film *ff = tpjb_pad_film(B->pads[i]);
      const tpjb_film *fc = tpjb_pad_film(Bc->pads[i]);
      const unsigned char *cav = tpjb_pad_cavitated(Bc->pads[i]);
      int nxf, nzf, nxc, nzc;
      tpjb_film_size(ff, &nxf, &nzf);
      tpjb_film_size(fc, &nxc, &nzc);
      double *pp = tpjb_malloc(ctx, sizeof(double) * (size_t)nxf * nzf);
      if (!pp) break;
      for (int j = 0; j < nzf; j++) {
        int jc = (int)((j + 0.5) * nzc / nzf);
        for (int k = 0; k < nxf; k++) {
          int kc = (int)((k + 0.5) * nxc / nxf);
          /* below p_cav marks a predicted cavitated cell */
          pp[k + nxf * j] = cav[kc + nxc * jc] ? c->model.p_cav - 1.0 : INFINITY;
        }
      }
      tpjb_pad_predict_pressure(B->pads[i], pp, c->model.p_cav);
      tpjb_free(ctx, pp);
    }
  }
  tpjb_free(ctx, rc);
  tpjb_bearing_destroy(&Bc);
  tpjb_ctx_clear(ctx);
}

/* ---- loads the bearing can carry (docs/theory/equilibrium.md E6) ------- */

/* Angles (rad) closer than this are the same direction. */
#define CONE_ANGLE_EPS 1e-9

static double wrap_2pi(double a) {
  a = fmod(a, 2.0 * TPJB_PI);
  return a < 0.0 ? a + 2.0 * TPJB_PI : a;
}

static double deg_of(double a) { return wrap_2pi(a) * 180.0 / TPJB_PI; }

/* Is the load inside the set of forces the pads' films can exert on the
 * journal (E6)? With every film pressure >= 0 a fixed pad pushes the
 * journal away from its arc: its force is -sum p n(theta_c) dA over its
 * cells, so the load it carries lies in the cone of the normals at its
 * cell centres (the arc less half a cell at each edge). A
 * tilting pad on a frictionless pivot with no tilt moment has no film
 * force along its pivot's tangent (the tilt basis is R_piv times the
 * tangential journal basis, film.h), so it carries load only along its
 * pivot direction n_p (and -n_p too when its arc reaches more than 90 deg
 * from the pivot). The loads the bearing can carry are the convex cone of
 * those directions; a load at a distance d from it leaves a residual no
 * state can bring within tolerance when d > tol |W| (sqrt 2 +
 * sum R beta / R_piv over the tilting pads) (the journal residual and each
 * pad's allowed tilt moment): TPJB_ERR_NO_SOLUTION with the reason. */
static int load_in_cone(const tpjb_bearing *B, tpjb_ctx *ctx) {
  const tpjb_case *c = &B->c;
  const double W[2] = {c->operating.load[0], c->operating.load[1]};
  const double Wn = hypot(W[0], W[1]);
  if (c->operating.given_position || !(Wn > 0.0)) return 0;
  if (c->model.p_cav < 0.0 || c->model.p_ambient < 0.0 || c->bearing.periodic)
    return 0; /* a film that can pull, or a full ring: any direction */
  const int dir = c->operating.direction;
  double lo[2 * TPJB_MAX_PADS], hi[2 * TPJB_MAX_PADS];
  int n = 0, n_tilt = 0, n_fixed = 0;
  double slack = sqrt(2.0);
  for (int i = 0; i < B->n_pads; i++) {
    const tpjb_pad_params *pp = &c->bearing.pads[i];
    if (pp->p_lead < 0.0 || pp->p_trail < 0.0) return 0;
    if (pp->arc >= 2.0 * TPJB_PI - CONE_ANGLE_EPS) return 0;
    if (pp->tilt_free || B->held[i]) {
      const double tp = pp->theta_lead + dir * pp->offset * pp->arc;
      lo[n] = hi[n] = wrap_2pi(tp);
      n++;
      if (fmax(pp->offset, 1.0 - pp->offset) * pp->arc > 0.5 * TPJB_PI) {
        lo[n] = hi[n] = wrap_2pi(tp + TPJB_PI);
        n++;
      }
      slack += c->bearing.R * pp->arc / (c->bearing.R + pp->Cp + pp->thickness);
      n_tilt++;
    } else {
      /* the discrete film's force is the sum over its cells of p n(theta_c)
       * dA: the cone of the normals at the first and last cell centres,
       * half a cell inside the arc's edges */
      int nx, nz;
      tpjb_film_size(tpjb_pad_film(B->pads[i]), &nx, &nz);
      const double hc = 0.5 * pp->arc / nx;
      const double a = dir > 0 ? pp->theta_lead : pp->theta_lead - pp->arc;
      lo[n] = wrap_2pi(a + hc);
      hi[n] = lo[n] + pp->arc - 2.0 * hc;
      n++;
      n_fixed++;
    }
  }
  /* sort by start (n <= 32), then the largest uncovered gap of the circle */
  for (int k = 1; k < n; k++)
    for (int m = k; m > 0 && lo[m] < lo[m - 1]; m--) {
      double t = lo[m]; lo[m] = lo[m - 1]; lo[m - 1] = t;
      t = hi[m]; hi[m] = hi[m - 1]; hi[m - 1] = t;
    }
  double gap = -1.0, g0 = 0.0, g1 = 0.0, reach = hi[0];
  int n_gaps_pi = 0;
  for (int k = 1; k <= n; k++) {
    const double next = k < n ? lo[k] : lo[0] + 2.0 * TPJB_PI;
    if (next > reach) {
      const double gk = next - reach;
      if (fabs(gk - TPJB_PI) <= CONE_ANGLE_EPS) n_gaps_pi++;
      if (gk > gap) { gap = gk; g0 = reach; g1 = next; }
    }
    if (k < n && hi[k] > reach) reach = hi[k];
  }
  if (reach - lo[0] >= 2.0 * TPJB_PI || gap < TPJB_PI - CONE_ANGLE_EPS)
    return 0; /* the cone is the whole plane */
  /* the cone: the complement of the gap, from g1 ccw to g0 + 2 pi */
  const double a = wrap_2pi(g1), span = g0 + 2.0 * TPJB_PI - g1;
  const double phi = atan2(W[1], W[0]);
  double d; /* distance of the load from the cone, N */
  const char *shape;
  if (span < TPJB_PI - CONE_ANGLE_EPS) { /* a sector narrower than 180 deg */
    const double da = wrap_2pi(phi - a);
    if (da <= span + CONE_ANGLE_EPS) return 0;
    const double delta = fmin(da - span, 2.0 * TPJB_PI - da);
    d = delta < 0.5 * TPJB_PI ? Wn * sin(delta) : Wn;
    shape = span < CONE_ANGLE_EPS ? "in one direction" : "within a sector";
  } else if (n_gaps_pi >= 2) { /* two opposite directions: a line */
    d = fabs(W[1] * cos(a) - W[0] * sin(a));
    shape = "along one line";
  } else { /* a closed half-plane, inward normal at a + 90 deg */
    d = fmax(0.0, -(W[0] * cos(a + 0.5 * TPJB_PI) + W[1] * sin(a + 0.5 * TPJB_PI)));
    shape = "within a half-plane";
  }
  if (!(d > c->solver.tol * Wn * slack)) return 0;
  const char *why =
      n_fixed == 0
          ? (n_tilt == 1
                 ? "a tilting pad on a frictionless pivot carries force only "
                   "along its pivot direction (its film force passes through "
                   "the pivot)"
                 : "tilting pads on frictionless pivots carry force only "
                   "along their pivot directions (each pad's film force "
                   "passes through its pivot)")
          : n_tilt == 0
                ? "a fixed arc's film (pressure >= 0) can only push the "
                  "journal away from the arc, along the normals at its cell "
                  "centres"
                : "a fixed arc's film can only push the journal away from "
                  "the arc and a tilting pad carries force only along its "
                  "pivot direction";
  char set[160];
  if (span < CONE_ANGLE_EPS)
    snprintf(set, sizeof set, "at %.4g deg", deg_of(a));
  else if (n_gaps_pi >= 2)
    snprintf(set, sizeof set, "at %.4g or %.4g deg", deg_of(a),
             deg_of(a + TPJB_PI));
  else
    snprintf(set, sizeof set, "from %.4g to %.4g deg (counter-clockwise)",
             deg_of(a), deg_of(a + span));
  return TPJB_ERROR(ctx, TPJB_ERR_NO_SOLUTION,
                    "no equilibrium: %s, so this bearing carries loads only "
                    "%s (%s); the load [%.4g, %.4g] N (at %.4g deg) "
                    "is %.4g N away from any such force",
                    why, shape, set, W[0], W[1], deg_of(phi), d);
}

/* The mechanical equilibrium with the pads' current film properties
 * (uniform HD viscosity, or a frozen THD temperature field). */
int tpjb__bearing_solve_mech(tpjb_bearing *B, tpjb_ctx *ctx,
                             tpjb_bearing_result *res) {
  const tpjb_case *c = &B->c;
  const tpjb_solver_params *sp = &c->solver;
  double t0 = tpjb_wall_time();
  long f0 = total_factorizations(B);
  long evals = 0;
  memset(res, 0, sizeof *res);
  B->err = ctx; /* allocation stays with the creating context */
  if (!(c->operating.speed > 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "operating.speed: must be > 0 for a static analysis, "
                      "got %g rad/s", c->operating.speed);
  B->seq_factorizations = 0;
  memset(B->unstable, 0, sizeof B->unstable);
  {
    int sc = load_in_cone(B, ctx); /* no equilibrium at all (E6) */
    if (sc < 0) {
      res->status = sc;
      res->residual = NAN;
      res->n_pads = B->n_pads;
      return sc;
    }
  }
  if (!B->has_state && c->solver.sequencing) sequence_from_coarse(B, ctx);
  if (!B->has_state) initial_state(B);
  if (c->operating.given_position) {
    B->journal[0] = c->operating.position[0];
    B->journal[1] = c->operating.position[1];
  }
  /* the fast path: the coupled iteration from the warm, coarse-grid or
   * wedge start (pads held unloaded by a previous solve stay so) */
  B->journal_fixed = 0;
  build_map(B);
  int st = 0, it = 0, converged = 0;
  double rnorm = INFINITY;
  st = newton(B, ctx, sp->tol, sp->max_iter, 1, res->history, &it, &rnorm,
              &evals);
  converged = st == 0 && check_state(B, &evals) == 0;
  if (!converged && st != TPJB_ERR_NOMEM) {
    /* an exact equilibrium the fast path found with a pad on an unstable
     * branch is kept for the last resort below */
    int fast_exact = st == 0;
    double fast_journal[2], fast_q[TPJB_MAX_PADS][3];
    int fast_frozen[TPJB_MAX_PADS];
    memcpy(fast_journal, B->journal, sizeof fast_journal);
    memcpy(fast_q, B->pad_q, sizeof fast_q);
    memcpy(fast_frozen, B->frozen, sizeof fast_frozen);
    /* the robust path, from the wedge start (E4) */
    initial_state(B);
    for (int i = 0; i < B->n_pads; i++) tpjb_pad_reset(B->pads[i]);
    st = robust_solve(B, ctx, res->history, &it, &rnorm, &evals);
    converged = st == 0;
    if (converged) check_state(B, &evals);
    if (!converged && st != TPJB_ERR_NOMEM && st != TPJB_ERR_NO_SOLUTION) {
      /* last resort (E4): no state with every pad stable exists near the
       * path taken (a pad's loaded branch ends in a fold, leaving a range
       * of loads without one); the equilibrium is then on a pad's unstable
       * branch, reported as such: the fast path's, or the coupled
       * iteration from where the robust one stopped */
      char msg[1024];
      snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
      int st0 = st, it3 = 0;
      double r3 = INFINITY;
      if (fast_exact) {
        memcpy(B->journal, fast_journal, sizeof B->journal);
        memcpy(B->pad_q, fast_q, sizeof B->pad_q);
        memcpy(B->frozen, fast_frozen, sizeof B->frozen);
      }
      build_map(B);
      st = newton(B, ctx, sp->tol, sp->max_iter, 1, NULL, &it3, &r3, &evals);
      converged = st == 0;
      if (converged) {
        it += it3;
        rnorm = r3;
        check_state(B, &evals);
      } else {
        st = TPJB_ERROR(ctx, st0, "%s", msg);
      }
    }
    if (!converged && st == TPJB_ERR_NOT_CONVERGED &&
        !c->operating.given_position) {
      /* continuation in the load (E4), from a light load */
      int all_fixed = 1;
      for (int i = 0; i < B->n_pads; i++)
        if (c->bearing.pads[i].tilt_free || B->held[i]) all_fixed = 0;
      char msg[1024];
      snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
      int it4 = 0;
      double r4 = INFINITY;
      /* where the paths above stopped (the capacity check below looks
       * there when the continuation fails too) */
      double end_journal[2], end_q[TPJB_MAX_PADS][3];
      int end_frozen[TPJB_MAX_PADS];
      memcpy(end_journal, B->journal, sizeof end_journal);
      memcpy(end_q, B->pad_q, sizeof end_q);
      memcpy(end_frozen, B->frozen, sizeof end_frozen);
      st = load_continuation(B, ctx, &it4, &r4, &evals);
      converged = st == 0;
      if (converged) {
        it += it4;
        rnorm = r4;
        check_state(B, &evals);
      } else if (st == TPJB_ERR_NOT_CONVERGED && all_fixed) {
        /* fixed geometry: the polar search (E6) */
        tpjb_ctx_clear(ctx);
        int it5 = 0;
        double r5 = INFINITY;
        st = polar_solve(B, ctx, &it5, &r5, &evals);
        it += it5;
        converged = st == 0;
        if (converged) {
          rnorm = r5;
          check_state(B, &evals);
        } else if (st == TPJB_ERR_NO_SOLUTION) {
          rnorm = NAN;
        } else if (st == TPJB_ERR_NOT_CONVERGED) {
          snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
        }
      }
      if (!converged && st == TPJB_ERR_NOT_CONVERGED) {
        memcpy(B->journal, end_journal, sizeof B->journal);
        memcpy(B->pad_q, end_q, sizeof B->pad_q);
        memcpy(B->frozen, end_frozen, sizeof B->frozen);
        build_map(B);
        if (evaluate(B, B->r, NULL) == TPJB_ERR_NOMEM) st = TPJB_ERR_NOMEM;
        evals++;
        if (st != TPJB_ERR_NOMEM) {
          tpjb_ctx_clear(ctx);
          st = TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED, "%s", msg);
        }
      }
    }
    if (converged) tpjb_ctx_clear(ctx); /* the failures on the way */
  }
  if (!converged) memset(B->unstable, 0, sizeof B->unstable);
  if (!converged && st == TPJB_ERR_NOT_CONVERGED) {
    char msg[1024];
    snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
    const int sc = beyond_capacity(B, ctx, &evals);
    if (sc < 0) {
      st = sc;
      rnorm = NAN;
    } else {
      TPJB_ERROR(ctx, st, "%s", msg);
    }
  }
  int nv = B->nv;
  res->iterations = it;
  res->jacobian_rank = B->rank;
  res->unknowns = nv;
  res->residual = rnorm;
  res->converged = converged;
  res->status = st;
  if (st != TPJB_ERR_NO_SOLUTION || converged) fill_result(B, res);
  res->factorizations = total_factorizations(B) - f0 + B->seq_factorizations;
  res->reynolds_solves = evals;
  res->time = tpjb_wall_time() - t0;
  if (!converged) B->has_state = 0; /* next solve starts fresh */
  return st;
}

const double *tpjb_bearing_pad_pressure(const tpjb_bearing *b, int pad) {
  return pad >= 0 && pad < b->n_pads ? tpjb_pad_pressure(b->pads[pad]) : NULL;
}
const double *tpjb_bearing_pad_thickness(const tpjb_bearing *b, int pad) {
  return pad >= 0 && pad < b->n_pads ? tpjb_pad_thickness(b->pads[pad]) : NULL;
}
const tpjb_film *tpjb_bearing_pad_film(const tpjb_bearing *b, int pad) {
  return pad >= 0 && pad < b->n_pads ? tpjb_pad_film(b->pads[pad]) : NULL;
}

int tpjb_bearing_n_pads(const tpjb_bearing *b) { return b->n_pads; }
const tpjb_pad *tpjb_bearing_pad(const tpjb_bearing *b, int pad) {
  return pad >= 0 && pad < b->n_pads ? b->pads[pad] : NULL;
}
tpjb_pad *tpjb__bearing_pad(tpjb_bearing *b, int pad) {
  return pad >= 0 && pad < b->n_pads ? b->pads[pad] : NULL;
}
int tpjb_bearing_half(const tpjb_bearing *b) { return b->half; }

int tpjb__bearing_hold_pad(tpjb_bearing *B, int i, int hold) {
  if (i < 0 || i >= B->n_pads || !B->held[i] == !hold) return 0;
  if (hold && !B->c.bearing.pads[i].tilt_free) return 0;
  B->held[i] = hold ? 1 : 0;
  B->c.bearing.pads[i].tilt_free = !hold;
  build_map(B);
  return 1;
}
void tpjb_bearing_pad_state(const tpjb_bearing *b, int pad,
                            double q[TPJB_Q_COUNT]) {
  pad_state(b, pad, q);
}
void tpjb_bearing_pad_conditions(const tpjb_bearing *b, int pad,
                                 tpjb_pad_conditions *cond) {
  (void)pad;
  conditions(b, cond);
}
tpjb_system *tpjb_bearing_system(tpjb_bearing *b) {
  tpjb_pad_conditions cond;
  conditions(b, &cond);
  sync_system(b, &cond);
  return b->sys;
}
