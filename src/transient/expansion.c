/* The film expansion between exact solves (docs/theory/transient.md T17):
 * each bearing's generalized force as a first-order expansion about the
 * state of an exact film solve,
 *
 *   E(x, v, t) = F*(x*, v*) - L(t*) + L(t) + dF/dx (x - x*) + dF/dv (v - v*)
 *                + dF/dW (W(t) - W*)   (the speed term, expansion_speed.c),
 *
 * L the system's load (journal rows), renewed between IDA's steps when the
 * expansion's predicted error would exceed the tolerance; each new model
 * (an expansion, or the exact films during a pause) takes over from the
 * one in use with a weight C5 in time (T17b), so that IDA sees no kink. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tpjb/pad.h"
#include "expansion_speed.h"
#include "pad_elastic.h"
#include "transient_impl.h"

/* Bearing b's coordinates and rates from z, w (T5; here, with the
 * expansion that evaluates them most, for residual.c and engine.c too). */
void tpjb__tr_bearing_gather(tr_bearing *B, const double *z, const double *w) {
  for (int i = 0; i < B->map.n; i++) {
    double x = 0.0, v = 0.0;
    for (int k = 0; k < B->nc[i]; k++) {
      const int zi = B->loc[B->ca[i][k]];
      x += B->cc[i][k] * z[zi];
      v += B->cc[i][k] * w[zi];
    }
    B->xs[i] = x;
    B->vs[i] = v;
  }
}

static int bearing_solve_at(tpjb_transient *tr, int b, const double *z,
                            double t, double W, int jac, tpjb_ctx *ctx);

/* One exact solve of bearing b at (z, w, t) with the speed W (with
 * derivatives when jac); z is y's start (the plant's states after z, w). */
int tpjb__tr_bearing_solve(tpjb_transient *tr, int b, const double *z,
                           const double *w, double t, double W, int jac,
                           tpjb_ctx *ctx) {
  tpjb__tr_bearing_gather(&tr->b[b], z, w);
  return bearing_solve_at(tr, b, z, t, W, jac, ctx);
}

/* the exact solve at B's coordinates and rates already in xs, vs */
static int bearing_solve_at(tpjb_transient *tr, int b, const double *z,
                            double t, double W, int jac, tpjb_ctx *ctx) {
  tr_bearing *B = &tr->b[b];
  if (B->plant) tpjb__tr_plant_apply(tr, b, z + 2 * tr->m);
  if (B->pe) tpjb__tr_pe_apply(tr, b, z, W); /* T18 */
  if (tr->p.n_speed > 0) {
    tpjb_pad_conditions c = B->cond;
    c.omega = W;
    tpjb_system_set_conditions(B->S, &c);
  }
  int st = tpjb_system_residual(B->S, &B->map, B->xs, B->vs, t, B->F,
                                jac ? B->dFdx : NULL, jac ? B->dFdv : NULL,
                                B->ev, ctx);
  if (st >= 0 && jac && tr->fm) st = tpjb__tr_ws_derivative(tr, b, W, ctx); /* T17c */
  if (st >= 0) { /* T17: the films near closing are exact */
    B->h_last = INFINITY;
    for (int i = 0; i < tpjb_system_n_pads(B->S); i++)
      B->h_last = fmin(B->h_last, B->ev[i].h_min);
  }
  /* a film closed at the surfaces' roughness (T14) */
  const double hc = tr->p.h_closed[b];
  for (int i = 0; st >= 0 && hc > 0.0 && i < tpjb_system_n_pads(B->S); i++)
    if (B->ev[i].h_min <= hc)
      st = TPJB_ERROR(ctx, TPJB_ERR_NO_SOLUTION,
                      "pad %d: h_min = %.5g m <= the roughness %.5g m at theta = "
                      "%.2f deg, z = %.3g m (contact)",
                      i + 1, B->ev[i].h_min, hc,
                      B->ev[i].h_min_theta * 180.0 / TPJB_PI, B->ev[i].h_min_z);
  if (st == TPJB_ERR_NO_SOLUTION && tr->nb > 1) { /* which bearing */
    char msg[1024];
    snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
    TPJB_ERROR(ctx, st, "bearing %d: %s", b + 1, msg);
  }
  return st;
}

/* the system's load on the map's rows at t (journal rows only, E1) */
static void load_rows(const tr_bearing *B, double t, double *L) {
  double W[4] = {0, 0, 0, 0};
  tpjb_system_load(B->S, t, W);
  for (int i = 0; i < B->map.n; i++)
    L[i] = B->map.dof[i].pad < 0 ? W[B->map.dof[i].kind] : 0.0;
}

/* The smooth step S(s) = sum_{j=6}^{11} C(11, j) s^j (1 - s)^(11 - j): 0 at
 * s <= 0, 1 at s >= 1, its first five derivatives 0 at both ends, so that
 * a model taking over with this weight changes the residual along the
 * solution without a kink up to the fifth derivative in time (BDF's
 * difference estimates up to order 5 see a smooth forcing). */
double tpjb__tr_smooth_step(double s) {
  if (s <= 0.0) return 0.0;
  if (s >= 1.0) return 1.0;
  static const double C11[12] = {1, 11, 55, 165, 330, 462, 462, 330, 165, 55, 11, 1};
  const double u = 1.0 - s;
  double S = 0.0, sj = pow(s, 6), uj = pow(u, 5);
  for (int j = 6; j <= 11; j++) {
    S += C11[j] * sj * uj;
    sj *= s;
    uj = j < 11 ? uj / u : 1.0;
  }
  return S;
}

/* the chain's weights at t: w_k = S_k - S_{k+1}, S_0 = 1, S_nch = 0 */
void tpjb__tr_chain_weights(const tr_bearing *B, double t, double *w) {
  double Sk = 1.0;
  for (int k = 0; k < B->nch; k++) {
    const double Sn = k + 1 < B->nch
                          ? tpjb__tr_smooth_step((t - B->ct0[k + 1]) / B->ctau[k + 1])
                          : 0.0;
    w[k] = Sk - Sn;
    Sk = Sn;
  }
}

static int chain_needs_exact(const tr_bearing *B, double t) {
  double w[TR_CHAIN];
  tpjb__tr_chain_weights(B, t, w);
  for (int k = 0; k < B->nch; k++)
    if (B->cexact[k] && w[k] != 0.0) return 1;
  return 0;
}

/* an expansion's force at B's gathered xs, vs: F0 (load excluded) about
 * x0, v0 with the derivatives Jx, Jv (n x n, column-major), plus the load
 * L, into F */
static void expansion_force(const tr_bearing *B, const double *F0,
                            const double *x0, const double *v0,
                            const double *Jx, const double *Jv,
                            const double *L, const double *FW, double dW,
                            double *F) {
  const int n = B->map.n;
  for (int i = 0; i < n; i++) F[i] = F0[i] + L[i] + FW[i] * dW; /* T17c */
  for (int j = 0; j < n; j++) {
    const double dx = B->xs[j] - x0[j], dv = B->vs[j] - v0[j];
    const double *cx = Jx + (size_t)n * j, *cv = Jv + (size_t)n * j;
    for (int i = 0; i < n; i++) F[i] += cx[i] * dx + cv[i] * dv;
  }
}

/* the chain's force at B's gathered xs, vs and t into F (Fex: the exact
 * force there, needed when an exact model weighs in) */
static void chain_force(const tr_bearing *B, double t, double W,
                        const double *Fex, double *F) {
  const int n = B->map.n;
  double L[TPJB_SYSTEM_MAX_DOFS] = {0}, w[TR_CHAIN];
  load_rows(B, t, L);
  tpjb__tr_chain_weights(B, t, w);
  for (int i = 0; i < n; i++) F[i] = 0.0;
  for (int k = 0; k < B->nch; k++) {
    if (w[k] == 0.0) continue;
    if (B->cexact[k]) {
      for (int i = 0; i < n; i++) F[i] += w[k] * Fex[i];
      continue;
    }
    const double *Jx = B->cJ + (size_t)2 * k * n * n, *Jv = Jx + (size_t)n * n;
    double Fk[TPJB_SYSTEM_MAX_DOFS];
    expansion_force(B, B->cF[k], B->cx[k], B->cv[k], Jx, Jv, L, B->cFW[k],
                    W - B->cW[k], Fk);
    for (int i = 0; i < n; i++) F[i] += w[k] * Fk[i];
  }
}

void tpjb__tr_expansion_derivs(tr_bearing *B, double t, const double **Jx,
                               const double **Jv) {
  const int n = B->map.n;
  const size_t nn = (size_t)n * (size_t)n;
  double w[TR_CHAIN];
  tpjb__tr_chain_weights(B, t, w);
  int only = -1, used = 0;
  for (int k = 0; k < B->nch; k++)
    if (w[k] != 0.0) only = k, used++;
  if (used == 1 && w[only] == 1.0) {
    *Jx = B->cexact[only] ? B->dFdx : B->cJ + 2 * only * nn;
    *Jv = B->cexact[only] ? B->dFdv : B->cJ + (2 * only + 1) * nn;
    return;
  }
  memset(B->bJx, 0, sizeof(double) * nn);
  memset(B->bJv, 0, sizeof(double) * nn);
  for (int k = 0; k < B->nch; k++) {
    if (w[k] == 0.0) continue;
    const double *ax = B->cexact[k] ? B->dFdx : B->cJ + 2 * k * nn;
    const double *av = B->cexact[k] ? B->dFdv : B->cJ + (2 * k + 1) * nn;
    for (size_t q = 0; q < nn; q++) {
      B->bJx[q] += w[k] * ax[q];
      B->bJv[q] += w[k] * av[q];
    }
  }
  *Jx = B->bJx;
  *Jv = B->bJv;
}

/* A model taking over from the chain's last one at t over tau (tau <= 0:
 * at once, the chain reset to it): the exact films (exact), or the
 * expansion about B's gathered xs, vs with the force F (load included)
 * and derivatives B->dFdx, B->dFdv. 0 when the chain is full. */
static int chain_push(tr_bearing *B, int exact, double t, double tau,
                      double W, const double *F) {
  const int n = B->map.n;
  const size_t nn = (size_t)n * (size_t)n;
  if (!(tau > 0.0)) B->nch = 0;
  if (B->nch >= TR_CHAIN) return 0;
  /* the blends nested (each ends no earlier than the one before it), so
   * that every weight stays in [0, 1] */
  if (B->nch > 1) tau = fmax(tau, B->ct0[B->nch - 1] + B->ctau[B->nch - 1] - t);
  const int k = B->nch++;
  /* the storage of the samples' part (T17 "Samples"): a slot no other
   * model of the chain holds */
  for (int sl = 0; sl < TR_CHAIN; sl++) {
    int used = 0;
    for (int j = 0; j < k; j++) used |= B->cslot[j] == sl;
    if (!used) {
      B->cslot[k] = sl;
      break;
    }
  }
  B->cexact[k] = exact;
  B->ct0[k] = t;
  B->ctau[k] = tau;
  if (!exact) {
    double L[TPJB_SYSTEM_MAX_DOFS] = {0};
    load_rows(B, t, L);
    for (int i = 0; i < n; i++) B->cF[k][i] = F[i] - L[i];
    memcpy(B->cx[k], B->xs, sizeof(double) * (size_t)n);
    memcpy(B->cv[k], B->vs, sizeof(double) * (size_t)n);
    memcpy(B->cJ + 2 * k * nn, B->dFdx, sizeof(double) * nn);
    memcpy(B->cJ + (2 * k + 1) * nn, B->dFdv, sizeof(double) * nn);
    memcpy(B->cFW[k], B->dFdW, sizeof(double) * (size_t)n);
    B->cW[k] = W;
  }
  return 1;
}

/* the models whose successor has fully taken over by t dropped */
static void chain_prune(tr_bearing *B, double t) {
  const size_t nn = (size_t)B->map.n * (size_t)B->map.n;
  int drop = 0;
  while (drop + 1 < B->nch && t >= B->ct0[drop + 1] + B->ctau[drop + 1]) drop++;
  if (!drop) return;
  for (int k = drop; k < B->nch; k++) {
    const int d = k - drop;
    B->cexact[d] = B->cexact[k];
    B->cslot[d] = B->cslot[k];
    B->ct0[d] = B->ct0[k];
    B->ctau[d] = B->ctau[k];
    memcpy(B->cF[d], B->cF[k], sizeof B->cF[d]);
    memcpy(B->cx[d], B->cx[k], sizeof B->cx[d]);
    memcpy(B->cv[d], B->cv[k], sizeof B->cv[d]);
    memcpy(B->cJ + 2 * d * nn, B->cJ + 2 * k * nn, sizeof(double) * 2 * nn);
    memcpy(B->cFW[d], B->cFW[k], sizeof B->cFW[d]);
    B->cW[d] = B->cW[k];
  }
  B->nch -= drop;
}

/* B's latest expansion at its gathered xs, vs (load included) */
static void expansion_only(const tr_bearing *B, double t, double W, double *F) {
  double L[TPJB_SYSTEM_MAX_DOFS] = {0};
  load_rows(B, t, L);
  expansion_force(B, B->eF, B->ex, B->evv, B->eJx, B->eJv, L, B->eFW, W - B->eW, F);
}

int tpjb__tr_expansion_exact_free(const tpjb_transient *tr, double t) {
  if (!tr->fm) return 0;
  for (int b = 0; b < tr->nb; b++)
    if (!tr->b[b].nch || chain_needs_exact(&tr->b[b], t)) return 0;
  return 1;
}

int tpjb__tr_expansion_residual(tpjb_transient *tr, const double *z,
                                const double *w, double t, double W,
                                tpjb_ctx *ctx) {
  int solved = 0;
  for (int b = 0; b < tr->nb; b++) {
    tr_bearing *B = &tr->b[b];
    double Fex[TPJB_SYSTEM_MAX_DOFS];
    const int ex = !B->nch || chain_needs_exact(B, t);
    if (ex) {
      int st = tpjb__tr_bearing_solve(tr, b, z, w, t, W, 0, ctx);
      if (st < 0) return st;
      memcpy(Fex, B->F, sizeof(double) * (size_t)B->map.n);
      memcpy(B->fx, B->F, sizeof(double) * (size_t)B->map.n);
      B->fx_t = t;
      B->fx_valid = 1;
      solved = 1;
    } else {
      tpjb__tr_bearing_gather(B, z, w);
      B->fx_valid = 0;
    }
    if (B->nch) chain_force(B, t, W, Fex, B->F);
  }
  if (solved) tr->residuals++;
  else tr->fm_expanded++;
  return TPJB_SUCCESS;
}

/* An output sample from the models (T17d): every bearing's chain force
 * and its pads' results (expansion_sample.c) at (z, w, t), speed W. */
int tpjb__tr_sample_expansion(tpjb_transient *tr, const double *z,
                              const double *w, double t, double W) {
  if (!tr->fm || !tpjb__tr_expansion_exact_free(tr, t)) return 0;
  for (int b = 0; b < tr->nb; b++)
    if (!tr->b[b].pm) return 0;
  for (int b = 0; b < tr->nb; b++) {
    tr_bearing *B = &tr->b[b];
    double wk[TR_CHAIN], Fex[TPJB_SYSTEM_MAX_DOFS] = {0}, hmin;
    tpjb__tr_bearing_gather(B, z, w);
    tpjb__tr_chain_weights(B, t, wk);
    chain_force(B, t, W, Fex, B->F);
    tpjb__tr_sample_pads(B, wk, W, &hmin);
    /* a film closed (T14), or at the roughness: the exact films say so */
    if (!(hmin > 0.0) || (tr->p.h_closed[b] > 0.0 && hmin <= tr->p.h_closed[b]))
      return 0;
  }
  /* the films near closing (T17): the least height now known at each
   * sample, as from an exact solve */
  for (int b = 0; b < tr->nb; b++) {
    tr_bearing *B = &tr->b[b];
    B->h_last = INFINITY;
    for (int i = 0; i < tpjb_system_n_pads(B->S); i++)
      B->h_last = fmin(B->h_last, B->ev[i].h_min);
  }
  return 1;
}

int tpjb__tr_expansion_in_use(const tpjb_transient *tr, double W) {
  if (!tr->fm) return 0;
  for (int b = 0; b < tr->nb; b++)
    if (!tr->b[b].evalid || (!tr->fm_ws && tr->b[b].eW != W)) return 0;
  return 1;
}

/* the distance of (x, v) from the expansion point in the tolerance scales
 * (x_scale for x, x_scale r for v) */
static double distance(const tpjb_transient *tr, const tr_bearing *B,
                       const double *x, const double *v, double W) {
  double d = tpjb__tr_ws_distance(tr, W, B->eW); /* T17c */
  for (int j = 0; j < B->map.n; j++) {
    const double s = B->map.dof[j].x_scale;
    d = fmax(d, fabs(x[j] - B->ex[j]) / s);
    d = fmax(d, fabs(v[j] - B->evv[j]) / (s * tr->fm_rate));
  }
  return d;
}

/* an observed error below this fraction of the tolerance bounds the
 * curvature only (the films' own round-off dominates at small distances) */
#define NOISE_FRACTION 1e-2

/* The error of B's latest expansion against the exact force just
 * computed in B->F at B->xs, B->vs (time t): max_i |F_i - F_exp,i| / f_i,
 * and the curvature estimate it gives (e = kappa d^2). */
static double observe_force(tpjb_transient *tr, tr_bearing *B, double t,
                            const double *F, int report) {
  const int n = B->map.n;
  double Fe[TPJB_SYSTEM_MAX_DOFS], W, A, phi;
  tpjb__tr_speed(tr, t, &W, &A, &phi);
  expansion_only(B, t, W, Fe);
  double e = 0.0;
  for (int i = 0; i < n; i++) e = fmax(e, fabs(F[i] - Fe[i]) / B->efs[i]);
  const double d = distance(tr, B, B->xs, B->vs, W);
  /* the estimate follows the latest observation, falling at most by half
   * per observation (one lucky point does not drop it) */
  if (d > 0.0) {
    if (e >= NOISE_FRACTION * tr->fm_tol)
      B->ekap = fmax(e / (d * d), 0.5 * B->ekap);
    else /* within the films' round-off: a bound only */
      B->ekap = fmin(B->ekap, NOISE_FRACTION * tr->fm_tol / (d * d));
  }
  if (report && e / tr->fm_tol > tr->fm_err) tr->fm_err = e / tr->fm_tol;
  return e;
}

static double observe(tpjb_transient *tr, tr_bearing *B, double t) {
  return observe_force(tr, B, t, B->F, 1);
}

void tpjb__tr_expansion_check(tpjb_transient *tr, tr_bearing *B, double t) {
  observe(tr, B, t);
  B->esteps = 0;
  tr->fm_checks++;
}

static void set_latest(tpjb_transient *tr, tr_bearing *B, double t, double W);

/* Renew bearing b's expansion at (z, w, t), speed W: an exact solve with
 * derivatives, the latest expansion's error there observed, the new
 * expansion taking over from the model in use over tr->fm_blend (0: at
 * once). 0 and nothing solved when the chain is full. */
static int renew_at(tpjb_transient *tr, int b, const double *z, const double *w,
                    const double *xc, const double *vc, double t, double W,
                    tpjb_ctx *ctx) {
  tr_bearing *B = &tr->b[b];
  if (tr->fm_blend > 0.0 && B->nch >= TR_CHAIN) return 0;
  tr->jacobians++;
  tr->fm_refresh++;
  int st;
  if (xc) { /* at the orbit's centre: not a state of the motion, so the
               least film height of the last exact solve on it is kept */
    const double h_last = B->h_last;
    memcpy(B->xs, xc, sizeof(double) * (size_t)B->map.n);
    memcpy(B->vs, vc, sizeof(double) * (size_t)B->map.n);
    st = bearing_solve_at(tr, b, z, t, W, 1, ctx);
    B->h_last = h_last;
  } else {
    st = tpjb__tr_bearing_solve(tr, b, z, w, t, W, 1, ctx);
  }
  if (st < 0) return st;
  if (B->evalid && (tr->fm_ws || B->eW == W)) observe(tr, B, t);
  if (chain_push(B, 0, t, tr->fm_blend, W, B->F) && B->pm)
    tpjb__tr_sample_keep(tr, B, B->nch - 1); /* the samples' part */
  set_latest(tr, B, t, W);
  B->ecentre = xc != NULL; /* about a centre (the static solution, a mean) */
  B->evalid = 1;
  B->esteps = 0;
  /* the kept Jacobian of the exact residuals (T16) no longer matches the
   * bearings' derivatives */
  tr->jc_valid = 0;
  return 1;
}

static int renew(tpjb_transient *tr, int b, const double *z, const double *w,
                 double t, double W, tpjb_ctx *ctx) {
  return renew_at(tr, b, z, w, NULL, NULL, t, W, ctx);
}

void tpjb__tr_expansion_candidate(tpjb_transient *tr, double t, double W) {
  for (int b = 0; b < tr->nb; b++)
    if (!tr->b[b].evalid) set_latest(tr, &tr->b[b], t, W);
}

/* B's latest expansion: the exact force and derivatives just computed at
 * its gathered xs, vs (time t, speed W) */
static void set_latest(tpjb_transient *tr, tr_bearing *B, double t, double W) {
  const int n = B->map.n;
  double L[TPJB_SYSTEM_MAX_DOFS] = {0};
  load_rows(B, t, L);
  for (int i = 0; i < n; i++) B->eF[i] = B->F[i] - L[i];
  memcpy(B->ex, B->xs, sizeof(double) * (size_t)n);
  memcpy(B->evv, B->vs, sizeof(double) * (size_t)n);
  memcpy(B->eJx, B->dFdx, sizeof(double) * (size_t)n * n);
  memcpy(B->eJv, B->dFdv, sizeof(double) * (size_t)n * n);
  memcpy(B->eFW, B->dFdW, sizeof(double) * (size_t)n);
  /* force scales: the force of a change of every coordinate by its
   * tolerance scale */
  for (int i = 0; i < n; i++) {
    double f = 0.0;
    for (int j = 0; j < n; j++) {
      const double s = B->map.dof[j].x_scale;
      f += fabs(B->eJx[i + n * j]) * s + fabs(B->eJv[i + n * j]) * s * tr->fm_rate;
    }
    B->efs[i] = f > 0.0 ? f : 1.0;
  }
  memcpy(B->eev, B->ev, sizeof(tpjb_pad_eval) * (size_t)tpjb_system_n_pads(B->S));
  B->eW = W;
}

/* every bearing's latest model the exact films from t, taking over over
 * tr->fm_blend */
static void go_exact(tpjb_transient *tr, double t, double tau) {
  for (int b = 0; b < tr->nb; b++) {
    tr_bearing *B = &tr->b[b];
    if (B->nch && B->cexact[B->nch - 1]) continue;
    if (!chain_push(B, 1, t, tau, 0.0, NULL)) {
      B->nch = 0; /* full: at once */
      chain_push(B, 1, t, 0.0, 0.0, NULL);
    }
    B->evalid = 0;
  }
}

/* renewed when the error predicted for the next step exceeds this
 * fraction of the tolerance */
#define RENEW_FRACTION 0.5

int tpjb__tr_expansion_init(tpjb_transient *tr, const double *y, double t,
                            int blend, tpjb_ctx *ctx) {
  double W, A, phi;
  tpjb__tr_speed(tr, t, &W, &A, &phi);
  if (!blend) tr->fm_blend = 0.0;
  tpjb__tr_ws_setup(tr); /* T17c */
  tr->fm_win_steps = tr->fm_win_renew = 0;
  for (int b = 0; b < tr->nb; b++) {
    tr_bearing *B = &tr->b[b];
    B->evalid = 0;
    B->eprev = 0;
    B->mb_on = 0;
    B->mb_pvalid = 0;
    if (!blend) /* prior: the film's nonlinearity on the clearance's scale,
                   replaced by the first observation */
      B->ekap = 1.0;
    if (blend && B->nch >= TR_CHAIN) B->nch = 0; /* full: at once */
    const double tau = tr->fm_blend;
    if (!B->nch) tr->fm_blend = 0.0;
    /* a run's start within the tolerance of an expansion about the static
     * solution (at its speed, at rest): expanded there, the centre of an
     * orbit about it (a checkpoint segment starts so without the motion's
     * history, the same in a resumed run); else at the state */
    double xb[TPJB_SYSTEM_MAX_DOFS], vb[TPJB_SYSTEM_MAX_DOFS];
    int at_base = 0;
    const double W0 = tr->p.n_speed > 0 ? tr->p.speed_w[0] : tr->speed;
    if (!blend && W == W0) {
      tpjb__tr_bearing_gather(B, y, y + tr->m);
      memcpy(xb, B->xs, sizeof xb);
      memcpy(vb, B->vs, sizeof vb);
      tpjb__tr_bearing_gather(B, tr->z0, y + tr->m);
      memset(B->vs, 0, sizeof B->vs); /* at rest */
      double d = 0.0;
      for (int j = 0; j < B->map.n; j++) {
        const double sc = B->map.dof[j].x_scale;
        d = fmax(d, fabs(xb[j] - B->xs[j]) / sc);
        d = fmax(d, fabs(vb[j] - B->vs[j]) / (sc * tr->fm_rate));
      }
      memcpy(xb, B->xs, sizeof xb);
      memcpy(vb, B->vs, sizeof vb);
      at_base = d > 0.0;
    }
    int st;
    if (at_base) {
      /* expanded at the static solution, and that expansion checked at
       * the state (an exact solve without derivatives); renewed at the
       * state when it is off there */
      st = renew_at(tr, b, y, y + tr->m, xb, vb, t, W, ctx);
      if (st >= 0) {
        tr->residuals++;
        tr->fm_checks++;
        st = tpjb__tr_bearing_solve(tr, b, y, y + tr->m, t, W, 0, ctx);
      }
      /* a candidate's error: not the model in use, not reported */
      if (st >= 0 && observe_force(tr, B, t, B->F, 0) > RENEW_FRACTION * tr->fm_tol) {
        B->evalid = 0; /* replaced at once, not observed again */
        st = renew(tr, b, y, y + tr->m, t, W, ctx);
      }
    } else {
      st = renew(tr, b, y, y + tr->m, t, W, ctx);
    }
    tr->fm_blend = tau;
    if (st < 0) return st;
  }
  return TPJB_SUCCESS;
}

/* a new model takes over in BLEND_RATE / r (r the rate scale of the
 * tolerances) */
#define BLEND_RATE 3.0
/* the expansions pause (exact films) for fm_pause_len steps (from
 * PAUSE_STEPS, doubled at each pause that follows a resumption within
 * PAUSE_STEPS, at most PAUSE_MAX) when a bearing's renewal is due while
 * its chain is full of blends in progress (the motion leaves the
 * expansions faster than a new one takes over), or more than
 * PAUSE_RENEWALS of the last WINDOW_STEPS steps renewed one (a solve with
 * derivatives per renewal costs more than the exact films); resumed once
 * the exact films' derivatives of IDA's last Jacobian, as an expansion,
 * stayed within the tolerance of the exact films over the pause */
#define WINDOW_STEPS 20
#define PAUSE_RENEWALS 6
#define PAUSE_STEPS 50
#define PAUSE_MAX (64 * PAUSE_STEPS)
/* the steps between checks of an expansion that is not renewed */
#define CHECK_STEPS 50

/* a film within this factor of the height at which it counts as closed
 * (T14, h_closed) at its last exact solve: the films exact, so that the
 * closing is found at IDA's trial states as without the expansion */
#define NEAR_CLOSED 2.0

static int near_closed(const tpjb_transient *tr) {
  for (int b = 0; b < tr->nb; b++)
    if (tr->p.h_closed[b] > 0.0 && tr->b[b].h_last <= NEAR_CLOSED * tr->p.h_closed[b])
      return 1;
  return 0;
}

/* The period of the motion's mean (T17): a revolution, or the longest
 * period of the harmonic forces if longer (exact for the forces at 1x /
 * integer) */
static double mean_period(const tpjb_transient *tr, double W) {
  double T = W > 0.0 ? 2.0 * TPJB_PI / W : 0.0;
  for (int k = 0; k < tr->p.n_forces; k++) {
    const tpjb_transient_force *f = &tr->p.forces[k];
    if (f->duration > 0.0) continue;
    const double om = f->order > 0.0 ? f->order * W : f->frequency;
    if (om > 0.0) T = fmax(T, 2.0 * TPJB_PI / om);
  }
  return T;
}

/* a new block of the mean at the accepted state xs, vs of B at t */
static void mean_start(tr_bearing *B, double t) {
  const int n = B->map.n;
  B->mb_on = 1;
  B->mb_steps = 0;
  B->mb_t0 = B->mb_tp = t;
  for (int j = 0; j < n; j++) {
    B->mb_sx[j] = B->mb_sv[j] = 0.0;
    B->mb_lo[j] = B->mb_hi[j] = B->mb_xp[j] = B->xs[j];
    B->mb_lo[n + j] = B->mb_hi[n + j] = B->mb_vp[j] = B->vs[j];
  }
}

/* The mean of B's state over the block of length T: the trapezoidal
 * integral of the accepted states (xs, vs at t), the state at the block's
 * end interpolated linearly. 1 when the block completes: its mean in xm,
 * vm, its half range in the tolerance scales in *r, the next block begun
 * at its end. */
static int mean_add(const tpjb_transient *tr, tr_bearing *B, double t,
                    double T, double *xm, double *vm, double *r,
                    int *steps) {
  const int n = B->map.n;
  if (!B->mb_on || !(T > 0.0)) {
    mean_start(B, t);
    return 0;
  }
  const double te = B->mb_t0 + T;
  const double t1 = fmin(t, te), h = t1 - B->mb_tp;
  const double a = t > B->mb_tp ? (t1 - B->mb_tp) / (t - B->mb_tp) : 1.0;
  double x1[TPJB_SYSTEM_MAX_DOFS], v1[TPJB_SYSTEM_MAX_DOFS];
  for (int j = 0; j < n; j++) {
    x1[j] = B->mb_xp[j] + a * (B->xs[j] - B->mb_xp[j]);
    v1[j] = B->mb_vp[j] + a * (B->vs[j] - B->mb_vp[j]);
    B->mb_sx[j] += 0.5 * h * (B->mb_xp[j] + x1[j]);
    B->mb_sv[j] += 0.5 * h * (B->mb_vp[j] + v1[j]);
    B->mb_lo[j] = fmin(B->mb_lo[j], x1[j]);
    B->mb_hi[j] = fmax(B->mb_hi[j], x1[j]);
    B->mb_lo[n + j] = fmin(B->mb_lo[n + j], v1[j]);
    B->mb_hi[n + j] = fmax(B->mb_hi[n + j], v1[j]);
  }
  B->mb_steps++;
  if (t < te) {
    B->mb_tp = t;
    memcpy(B->mb_xp, B->xs, sizeof(double) * (size_t)n);
    memcpy(B->mb_vp, B->vs, sizeof(double) * (size_t)n);
    return 0;
  }
  *r = 0.0;
  for (int j = 0; j < n; j++) {
    const double sc = B->map.dof[j].x_scale;
    xm[j] = B->mb_sx[j] / T;
    vm[j] = B->mb_sv[j] / T;
    *r = fmax(*r, 0.5 * (B->mb_hi[j] - B->mb_lo[j]) / sc);
    *r = fmax(*r, 0.5 * (B->mb_hi[n + j] - B->mb_lo[n + j]) / (sc * tr->fm_rate));
  }
  *steps = B->mb_steps;
  /* the next block from te (the part of this step after it) */
  const double h2 = t - te;
  B->mb_on = 1;
  B->mb_steps = 0;
  B->mb_t0 = te;
  B->mb_tp = t;
  for (int j = 0; j < n; j++) {
    B->mb_sx[j] = 0.5 * h2 * (x1[j] + B->xs[j]);
    B->mb_sv[j] = 0.5 * h2 * (v1[j] + B->vs[j]);
    B->mb_lo[j] = fmin(x1[j], B->xs[j]);
    B->mb_hi[j] = fmax(x1[j], B->xs[j]);
    B->mb_lo[n + j] = fmin(v1[j], B->vs[j]);
    B->mb_hi[n + j] = fmax(v1[j], B->vs[j]);
  }
  memcpy(B->mb_xp, B->xs, sizeof(double) * (size_t)n);
  memcpy(B->mb_vp, B->vs, sizeof(double) * (size_t)n);
  return 1;
}

/* a block of the mean is used with at least this many steps in it */
#define CENTRE_STEPS 8
/* renewed at the orbit's centre when the expansion point is further from
 * it than this fraction of the orbit's half range */
#define CENTRE_FRACTION 0.1

int tpjb__tr_expansion_step(tpjb_transient *tr, const double *y, double t,
                            tpjb_ctx *ctx) {
  const int m = tr->m;
  double W, A, phi;
  tpjb__tr_speed(tr, t, &W, &A, &phi);
  tr->fm_blend = BLEND_RATE / tr->fm_rate;
  for (int b = 0; b < tr->nb; b++) chain_prune(&tr->b[b], t);
  tr->fm_steps++;
  const int near = near_closed(tr);
  if (near && tr->fm_paused <= 0) { /* exact from here, at once */
    for (int b = 0; b < tr->nb; b++) tr->b[b].nch = 0;
    go_exact(tr, t, 0.0);
    if (tr->fm_pause_len <= 0) tr->fm_pause_len = PAUSE_STEPS;
    tr->fm_paused = tr->fm_pause_len;
    tr->fm_win_steps = tr->fm_win_renew = 0;
  }
  if (tr->fm_paused > 0) {
    tr->fm_paused_steps++;
    /* the last expansion against the exact films of the last residual
     * (the step's last iterate): resumed only where it stayed within the
     * tolerance over the pause */
    for (int b = 0; b < tr->nb; b++) {
      tr_bearing *B = &tr->b[b];
      if (B->fx_valid && (tr->fm_ws || B->eW == W) &&
          observe_force(tr, B, B->fx_t, B->fx, 0) > RENEW_FRACTION * tr->fm_tol)
        tr->fm_paused = tr->fm_pause_len;
    }
    if (near && tr->fm_paused < 2) tr->fm_paused = 2; /* held near closing */
    if (--tr->fm_paused > 0 || (A != 0.0 && !tr->fm_ws)) return TPJB_SUCCESS;
    tr->fm_resumed = tr->fm_steps;
    return tpjb__tr_expansion_init(tr, y, t, 1, ctx); /* resumed here */
  }
  if (++tr->fm_win_steps > WINDOW_STEPS)
    tr->fm_win_steps = 1, tr->fm_win_renew = 0;
  const long renew0 = tr->fm_refresh;
  /* without the speed term (T17c: elastic pads) the films are exact while
   * the speed changes; once it is constant the expansions are made at it */
  int speed_changed = 0;
  for (int b = 0; b < tr->nb; b++)
    if (!tr->b[b].evalid || (!tr->fm_ws && tr->b[b].eW != W)) speed_changed = 1;
  /* with the speed term (T17c) an expansion models the films at another
   * speed: the normal renewal logic below, the speed in the distance */
  if (A != 0.0 && !tr->fm_ws) {
    /* at once: an expansion at another speed is no model of the films */
    for (int b = 0; b < tr->nb; b++)
      if (tr->b[b].evalid) tr->b[b].nch = 0;
    go_exact(tr, t, 0.0);
    return TPJB_SUCCESS;
  }
  if (speed_changed) {
    for (int b = 0; b < tr->nb; b++) {
      int st = renew(tr, b, y, y + m, t, W, ctx);
      if (st < 0) return st;
      tr->b[b].eprev = 0;
      tr->b[b].mb_on = 0;
      tr->b[b].mb_pvalid = 0;
    }
    return TPJB_SUCCESS;
  }
  int behind = 0;
  for (int b = 0; b < tr->nb; b++) {
    tr_bearing *B = &tr->b[b];
    const int n = B->map.n;
    tpjb__tr_bearing_gather(B, y, y + m);
    /* the state one more equal step ahead (linear extrapolation from the
     * previous accepted one) */
    double xn[TPJB_SYSTEM_MAX_DOFS], vn[TPJB_SYSTEM_MAX_DOFS];
    for (int j = 0; j < n; j++) {
      xn[j] = B->eprev ? 2.0 * B->xs[j] - B->px[j] : B->xs[j];
      vn[j] = B->eprev ? 2.0 * B->vs[j] - B->pv[j] : B->vs[j];
    }
    const double Wn = B->eprev ? 2.0 * W - B->pW : W;
    const double d = fmax(distance(tr, B, B->xs, B->vs, W),
                          distance(tr, B, xn, vn, Wn));
    memcpy(B->px, B->xs, sizeof(double) * (size_t)n);
    memcpy(B->pv, B->vs, sizeof(double) * (size_t)n);
    B->pW = W;
    B->eprev = 1;
    B->esteps++;
    const long refresh_b = tr->fm_refresh;
    int st = TPJB_SUCCESS;
    if (B->ekap * d * d > RENEW_FRACTION * tr->fm_tol) {
      st = renew(tr, b, y, y + m, t, W, ctx);
    } else if (B->esteps >= CHECK_STEPS) {
      /* a check without derivatives; renewed if it is off */
      tr->residuals++;
      tr->fm_checks++;
      st = tpjb__tr_bearing_solve(tr, b, y, y + m, t, W, 0, ctx);
      if (st >= 0) {
        B->esteps = 0;
        const double e = observe(tr, B, t);
        if (e > RENEW_FRACTION * tr->fm_tol ||
            B->ekap * d * d > RENEW_FRACTION * tr->fm_tol)
          st = renew(tr, b, y, y + m, t, W, ctx);
      }
    }
    if (st < 0) return st;
    /* the orbit's centre: the expansion renewed at the mean of the last
     * period when its point is off it and the orbit lies within the
     * tolerance of an expansion there */
    double xm[TPJB_SYSTEM_MAX_DOFS], vm[TPJB_SYSTEM_MAX_DOFS], rb = 0.0;
    int nbk = 0;
    tpjb__tr_bearing_gather(B, y, y + m);
    if (mean_add(tr, B, t, mean_period(tr, W), xm, vm, &rb, &nbk)) {
      /* steady: the last two periods' means within CENTRE_FRACTION of the
       * half range of each other, their half ranges too */
      double dpm = 0.0;
      for (int j = 0; j < n; j++) {
        const double sc = B->map.dof[j].x_scale;
        dpm = fmax(dpm, fabs(xm[j] - B->mb_pm[j]) / sc);
        dpm = fmax(dpm, fabs(vm[j] - B->mb_pm[n + j]) / (sc * tr->fm_rate));
      }
      const int steady = B->mb_pvalid && nbk >= CENTRE_STEPS &&
                         dpm <= CENTRE_FRACTION * rb &&
                         fabs(rb - B->mb_pr) <= CENTRE_FRACTION * rb;
      memcpy(B->mb_pm, xm, sizeof(double) * (size_t)n);
      memcpy(B->mb_pm + n, vm, sizeof(double) * (size_t)n);
      B->mb_pr = rb;
      B->mb_pvalid = nbk >= CENTRE_STEPS;
      if (steady && !B->ecentre && tr->fm_refresh == refresh_b &&
          B->ekap * rb * rb <= RENEW_FRACTION * tr->fm_tol &&
          distance(tr, B, xm, vm, W) > CENTRE_FRACTION * rb) {
        st = renew_at(tr, b, y, y + m, xm, vm, t, W, ctx);
        if (st < 0) return st;
      }
    }
    /* due and refused: the chain is full of blends in progress */
    if (st == 0 && B->ekap * d * d > RENEW_FRACTION * tr->fm_tol) behind = 1;
  }
  if (tr->fm_refresh > renew0) tr->fm_win_renew++;
  if (tr->fm_win_renew > PAUSE_RENEWALS || behind) {
    /* the exact films from here, at once: the expansions are behind the
     * motion (a blend would keep them weighted) */
    for (int b = 0; b < tr->nb; b++) tr->b[b].nch = 0;
    go_exact(tr, t, 0.0);
    tr->fm_pause_len = tr->fm_steps - tr->fm_resumed < PAUSE_STEPS && tr->fm_pause_len > 0
                           ? 2 * tr->fm_pause_len : PAUSE_STEPS;
    if (tr->fm_pause_len > PAUSE_MAX) tr->fm_pause_len = PAUSE_MAX;
    tr->fm_paused = tr->fm_pause_len;
    tr->fm_win_steps = tr->fm_win_renew = 0;
  }
  return TPJB_SUCCESS;
}
