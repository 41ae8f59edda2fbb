/* tpjb analysis: the Morton loop closed in time on a rotor case
 * (morton_loop.h; docs/theory/thermal_transient.md §12, docs/theory/
 * morton.md M10-M12). Each thermal step: the rotor's synchronous response
 * to its unbalance and to the bows of the Morton bearings' journals (the
 * step's effective old n = 1 states), each bearing's window driven by the
 * force that gives it its relative orbit on its synchronous coefficients,
 * its n = 1 state stepped; then the bows of the new states, their
 * equivalent unbalance and the rotor's 1x amplitude. */
#define _XOPEN_SOURCE 700 /* j0, j1 */
#include "morton_loop.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tpjb/journal_thermal.h"
#include "tpjb/thermal_bow.h"
#include "morton_orbit.h"
#include "rotating_film.h"

typedef double complex cplx;
#define MAXB TPJB_MORTON_LOOP_MAXB

struct tpjb__morton_loop {
  tpjb_rotor *r;
  int nb, sup[MAXB], feedback, d, n, np, nr;
  double alpha;
  tpjb_journal_morton *jm[MAXB];
  tpjb_journal_morton_params mp;
  double mj[MAXB]; /* the windows' journal masses (0: not yet) */
  double *qu, *q1, *qb, *q; /* 2n each; qb nb x 2n: the response to unit M_x */
  int n_resp, resp_node[TPJB_IO_ROTOR_MAX_RESPONSE];
  tpjb__morton_loop_out out;
};

static cplx cx(const double v[2]) { return v[0] + I * v[1]; }

void tpjb__morton_loop_destroy(tpjb__morton_loop **lp) {
  if (!lp || !*lp) return;
  tpjb__morton_loop *l = *lp;
  for (int b = 0; b < MAXB; b++) tpjb_journal_morton_destroy(&l->jm[b]);
  free(l->qu);
  free(l);
  *lp = NULL;
}

int tpjb__morton_loop_create(tpjb_rotor *r, int nb, const int *sup, const tpjb_io_morton *mo,
                             const tpjb_io_transient_rotating *ro, int feedback, int n_resp,
                             const double *resp_at, tpjb_ctx *ctx, tpjb__morton_loop **out) {
  *out = NULL;
  if (!r || !sup || !mo || nb < 1 || nb > MAXB || n_resp < 0 ||
      n_resp > TPJB_IO_ROTOR_MAX_RESPONSE)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "morton loop: %d bearings or a NULL argument", nb);
  tpjb__morton_loop *l = calloc(1, sizeof *l);
  if (!l) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "morton loop: out of memory");
  *out = l;
  const tpjb_rotor_params *p = tpjb_rotor_get_params(r);
  l->r = r;
  l->nb = nb;
  l->feedback = feedback;
  l->alpha = mo->alpha;
  l->d = p->direction >= 0 ? 1 : -1;
  l->n = tpjb_rotor_n_dofs(r);
  memcpy(l->sup, sup, sizeof(int) * (size_t)nb);
  /* the plane: analysis.morton.plane, else the disc nearest to the first
   * Morton bearing, else its node (M4, as morton.c) */
  const double zp = tpjb__morton_plane_z(p, sup[0], mo);
  l->np = tpjb_rotor_node_at(r, zp);
  if (l->np < 0)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "analysis.morton.plane: %g m is not a node of the rotor", zp);
  l->n_resp = n_resp;
  l->out.n_resp = n_resp;
  for (int k = 0; k < n_resp; k++) {
    l->resp_node[k] = tpjb_rotor_node_at(r, resp_at[k]);
    if (l->resp_node[k] < 0)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "analysis.response_at[%d]: %g m is not a node of the rotor", k + 1,
                        resp_at[k]);
  }
  l->qu = calloc((size_t)(nb + 3) * 2 * (size_t)l->n, sizeof(double));
  if (!l->qu) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "morton loop: out of memory");
  l->q1 = l->qu + 2 * l->n;
  l->q = l->q1 + 2 * l->n;
  l->qb = l->q + 2 * l->n;
  tpjb_journal_morton_params_default(&l->mp);
  if (mo->revolutions > 0) l->mp.revolutions = mo->revolutions;
  if (mo->phases > 0) l->mp.phases = mo->phases;
  if (mo->cells > 0) l->mp.cells = mo->cells;
  if (ro->revolutions > 0) l->mp.revolutions = ro->revolutions;
  if (ro->phases > 0) l->mp.phases = ro->phases;
  if (ro->cells > 0) l->mp.cells = ro->cells;
  tpjb__rotating_film_params(ro, &l->mp);
  l->nr = l->mp.cells;
  for (int b = 0; b < nb; b++) {
    tpjb_bearing *bb = tpjb_rotor_support_bearing(r, sup[b]);
    int st = tpjb_journal_morton_create(bb, &l->mp, ctx, &l->jm[b]);
    if (st < 0) return st;
  }
  return TPJB_SUCCESS;
}

int tpjb__morton_loop_n_state(const tpjb__morton_loop *l) { return l ? 2 * l->nr * l->nb : 0; }

const tpjb__morton_loop_out *tpjb__morton_loop_last(const tpjb__morton_loop *l) {
  return l ? &l->out : NULL;
}

const tpjb_journal_morton_state *tpjb__morton_loop_window(const tpjb__morton_loop *l, int b) {
  return l && b >= 0 && b < l->nb ? tpjb_journal_morton_last(l->jm[b]) : NULL;
}

int tpjb__morton_loop_steady(tpjb__morton_loop *l, int b, double *dT, double *phase,
                             tpjb_ctx *ctx) {
  if (!l || b < 0 || b >= l->nb)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "morton loop: bearing %d", b + 1);
  return tpjb_journal_morton_steady(l->jm[b], dT, phase, ctx);
}

double tpjb__morton_loop_plane(const tpjb__morton_loop *l) {
  return l ? tpjb_rotor_node_z(l->r, l->np) : NAN;
}

/* the fixed-form bow M_x of bearing b's n = 1 state y (2 nr; NULL: 0) */
static cplx bow_of(const tpjb__morton_loop *l, int b, const double *y) {
  if (!y || !(l->alpha > 0.0)) return 0.0;
  const tpjb_case *c = tpjb_bearing_case(tpjb_rotor_support_bearing(l->r, l->sup[b]));
  double m[2];
  tpjb_thermal_bow_moment(l->alpha, c->bearing.R, 0.0, l->nr, y, m);
  return l->d > 0 ? cx(m) : conj(cx(m)); /* M4 */
}

/* q = qu + sum_c M_c qb_c */
static void total(tpjb__morton_loop *l, const cplx *M) {
  const int n = l->n;
  memcpy(l->q, l->qu, sizeof(double) * 2 * (size_t)n);
  for (int c = 0; c < l->nb; c++) {
    const double *qc = l->qb + (size_t)c * 2 * n;
    for (int i = 0; i < n; i++) {
      cplx z = M[c] * (qc[2 * i] + I * qc[2 * i + 1]);
      l->q[2 * i] += creal(z);
      l->q[2 * i + 1] += cimag(z);
    }
  }
}

int tpjb__morton_loop_step(void *user, tpjb_bearing *bu, double t, double dt_eff,
                           const double *y_old, double *y_new, tpjb_ctx *ctx) {
  (void)bu;
  tpjb__morton_loop *l = user;
  tpjb_rotor *r = l->r;
  const tpjb_rotor_params *p = tpjb_rotor_get_params(r);
  const int n = l->n, nb = l->nb, d = l->d, ns = 2 * l->nr;
  const double W = tpjb_rotor_speed(r), Ls = tpjb_rotor_length(r);
  int st;
  /* the responses at the step's state: the unbalance (R24), 1 kg m at the
   * plane, the bow of unit M_x over each bearing's heated length (M3) */
  memset(l->qu, 0, sizeof(double) * 4 * (size_t)n);
  for (int k = 0; k < p->n_unbalance; k++)
    tpjb_rotor_unbalance_load(r, tpjb_rotor_node_at(r, p->unbalance[k].at),
                              p->unbalance[k].amount, p->unbalance[k].phase, l->qu);
  tpjb_rotor_unbalance_load(r, l->np, 1.0, 0.0, l->q1);
  if ((st = tpjb_rotor_forced_response(r, l->qu, l->qu, ctx)) < 0) return st;
  if ((st = tpjb_rotor_forced_response(r, l->q1, l->q1, ctx)) < 0) return st;
  for (int c = 0; c < nb; c++) {
    const tpjb_case *bc = tpjb_bearing_case(tpjb_rotor_support_bearing(r, l->sup[c]));
    const double zc = p->supports[l->sup[c]].at, L = bc->bearing.L;
    double *qc = l->qb + (size_t)c * 2 * n, M[4];
    const double one[2] = {1.0, 0.0};
    tpjb_rotor_synchronous_xy(one, d, M);
    memset(qc, 0, sizeof(double) * 2 * (size_t)n);
    if ((st = tpjb_rotor_thermal_load(r, fmax(0.0, zc - 0.5 * L), fmin(Ls, zc + 0.5 * L), M,
                                      qc, ctx)) < 0)
      return st;
    if ((st = tpjb_rotor_forced_response(r, qc, qc, ctx)) < 0) return st;
  }
  /* the bows of the effective old states drive the windows (the splitting
   * of §12: the loop's bow lags by the step, the journal's own step is
   * implicit) */
  cplx M[MAXB] = {0};
  for (int c = 0; c < nb; c++)
    M[c] = l->feedback ? bow_of(l, c, y_old ? y_old + (size_t)c * ns : NULL) : 0.0;
  total(l, M);
  for (int b = 0; b < nb; b++) {
    tpjb_bearing *bb = tpjb_rotor_support_bearing(r, l->sup[b]);
    double K[2][2], C[2][2];
    if ((st = tpjb_rotor_support_coefficients(r, l->sup[b], -1.0, K, C, ctx)) < 0) return st;
    tpjb_transient_params tp = l->mp.tp;
    if (!(l->mj[b] > 0.0)) { /* the window's journal mass: the default |W| / g */
      tpjb_transient *tr = NULL;
      if ((st = tpjb_transient_create(tpjb_bearing_system(bb), NULL, &tp, ctx, &tr)) < 0)
        return st;
      l->mj[b] = tpjb_transient_journal_mass(tr);
      tpjb_transient_destroy(&tr);
    }
    tp.journal_mass = l->mj[b];
    cplx U[2];
    tpjb__morton_rel_orbit(r, l->sup[b], l->q, U);
    l->out.orbit[b][0] = creal(0.5 * (U[0] + I * d * U[1]));
    l->out.orbit[b][1] = cimag(0.5 * (U[0] + I * d * U[1]));
    /* the force of that orbit on the synchronous coefficients (M5) */
    tp.n_forces = 1;
    tpjb_transient_force *f = &tp.forces[0];
    memset(f, 0, sizeof *f);
    f->order = 1.0;
    for (int i = 0; i < 2; i++) {
      cplx F = (-W * W * l->mj[b]) * U[i];
      for (int j = 0; j < 2; j++) F += (K[i][j] + I * W * C[i][j]) * U[j];
      f->amplitude[i] = cabs(F);
      f->phase[i] = carg(F);
    }
    tpjb_journal_morton_set_window(l->jm[b], &tp);
    if ((st = tpjb_journal_morton_step(l->jm[b], bb, t, dt_eff,
                                       y_old ? y_old + (size_t)b * ns : NULL,
                                       y_new + (size_t)b * ns, ctx)) < 0)
      return st;
  }
  /* the outputs at the new states */
  for (int c = 0; c < nb; c++) {
    const tpjb_journal_morton_state *ms = tpjb_journal_morton_last(l->jm[c]);
    cplx T1 = cx(ms->T1), Tf = d > 0 ? conj(T1) : T1;
    l->out.T[c][0] = creal(Tf);
    l->out.T[c][1] = cimag(Tf);
    l->out.dT[c] = ms->dT;
    l->out.phase[c] = ms->phase;
    M[c] = bow_of(l, c, y_new + (size_t)c * ns);
    cplx u = M[c] * tpjb__morton_forward_at(r, l->np, l->qb + (size_t)c * 2 * n, d) /
             tpjb__morton_forward_at(r, l->np, l->q1, d);
    l->out.bow[c] = cabs(u);
    l->out.bow_phase[c] = carg(u);
    if (!l->feedback) M[c] = 0.0;
  }
  total(l, M);
  for (int k = 0; k < l->n_resp; k++) {
    int jx = tpjb_rotor_dof(r, l->resp_node[k], TPJB_ROTOR_X),
        jy = tpjb_rotor_dof(r, l->resp_node[k], TPJB_ROTOR_Y);
    double v[4] = {l->q[2 * jx], l->q[2 * jx + 1], l->q[2 * jy], l->q[2 * jy + 1]};
    tpjb_orbit o;
    tpjb_rotor_orbit(v, d, &o);
    l->out.resp[k] = o.major;
  }
  return TPJB_SUCCESS;
}

/* ---- the state between steps (the checkpoint) -------------------------
 * Layout: version, nb, n_resp; per bearing the outputs T[2], dT, phase,
 * bow, bow_phase, orbit[2]; resp[n_resp]; per bearing mj and the length
 * of its window's state, then that state. */
#define LOOP_STATE_VERSION 1.0
#define OUT_PER_BEARING 8

long tpjb__morton_loop_save(const tpjb__morton_loop *l, double *v, long cap) {
  if (!l) return 0;
  long n = 3 + (long)OUT_PER_BEARING * l->nb + l->n_resp;
  for (int b = 0; b < l->nb; b++) n += 2 + tpjb_journal_morton_save(l->jm[b], NULL, 0);
  if (!v || cap < n) return n;
  long k = 0;
  v[k++] = LOOP_STATE_VERSION;
  v[k++] = l->nb;
  v[k++] = l->n_resp;
  const tpjb__morton_loop_out *o = &l->out;
  for (int b = 0; b < l->nb; b++) {
    const double q[OUT_PER_BEARING] = {o->T[b][0], o->T[b][1], o->dT[b],       o->phase[b],
                                       o->bow[b],  o->bow_phase[b], o->orbit[b][0],
                                       o->orbit[b][1]};
    memcpy(v + k, q, sizeof q);
    k += OUT_PER_BEARING;
  }
  for (int j = 0; j < l->n_resp; j++) v[k++] = o->resp[j];
  for (int b = 0; b < l->nb; b++) {
    const long m = tpjb_journal_morton_save(l->jm[b], NULL, 0);
    v[k++] = l->mj[b];
    v[k++] = (double)m;
    tpjb_journal_morton_save(l->jm[b], v + k, m);
    k += m;
  }
  return k;
}

int tpjb__morton_loop_restore(tpjb__morton_loop *l, const double *v, long n, tpjb_ctx *ctx) {
  if (!l || !v) return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "morton loop: NULL argument");
  const long head = 3 + (long)OUT_PER_BEARING * l->nb + l->n_resp;
  if (n < head || v[0] != LOOP_STATE_VERSION || v[1] != l->nb || v[2] != l->n_resp)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "morton loop: a saved state of %ld values for another loop (%d "
                      "bearings, %d response nodes)",
                      n, l->nb, l->n_resp);
  long k = 3;
  tpjb__morton_loop_out *o = &l->out;
  for (int b = 0; b < l->nb; b++, k += OUT_PER_BEARING) {
    const double *q = v + k;
    o->T[b][0] = q[0], o->T[b][1] = q[1], o->dT[b] = q[2], o->phase[b] = q[3];
    o->bow[b] = q[4], o->bow_phase[b] = q[5], o->orbit[b][0] = q[6], o->orbit[b][1] = q[7];
  }
  for (int j = 0; j < l->n_resp; j++) o->resp[j] = v[k++];
  for (int b = 0; b < l->nb; b++) {
    if (k + 2 > n || !(v[k + 1] >= 0.0) || v[k + 1] > (double)(n - k - 2))
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "morton loop: a truncated saved state");
    l->mj[b] = v[k];
    const long m = (long)v[k + 1];
    k += 2;
    const long got = tpjb_journal_morton_restore(l->jm[b], v + k, m, ctx);
    if (got < 0) return (int)got;
    if (got != m)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "morton loop: bearing %d's window state of %ld values, %ld read", b + 1,
                        m, got);
    k += m;
  }
  if (k != n)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "morton loop: %ld values after the saved state",
                      n - k);
  return TPJB_SUCCESS;
}

/* ---- the journal's n = 1 time constant ------------------------------- */

static double robin(double x, double Bi) { /* x J1'(x) + Bi J1(x) */
  return x * (j0(x) - j1(x) / x) + Bi * j1(x);
}

double tpjb__morton_time_constant(double R, double k, double rho_c, double H) {
  const double Bi = H * R / k;
  /* the first root lies between J1's first extremum (Bi = 0) and its
   * first zero (Bi -> infinity) */
  double a = 1.8411837813406593, b = 3.8317059702075123;
  /* f(a) = Bi J1(a) >= 0, f(b) = b J1'(b) < 0 */
  for (int it = 0; it < 200 && b - a > 1e-14; it++) {
    const double m = 0.5 * (a + b);
    if (robin(m, Bi) >= 0.0) a = m;
    else b = m;
  }
  const double l1 = 0.5 * (a + b);
  return R * R * rho_c / (k * l1 * l1);
}

/* ---- the verdict (M12) ------------------------------------------------ */

void tpjb__morton_verdict(long n, const double *t, const double *z, double frac,
                          tpjb_io_transient_morton *v) {
  v->verdict = TPJB_IO_MORTON_UNDECIDED;
  v->growth_rate = v->growth_rate_error = v->phase_drift = NAN;
  v->change = NAN;
  v->fit_points = 0;
  if (n < 2) {
    snprintf(v->reason, sizeof v->reason, "no thermal step");
    return;
  }
  const double te = t[n - 1], t0 = (1.0 - frac) * te;
  long k0 = 0;
  while (k0 < n - 1 && t[k0] < t0) k0++;
  if (k0 > 0 && t[k0] > t0) k0--; /* the last part includes t0 */
  v->fit_from = t[k0];
  v->fit_to = te;
  const cplx ze = z[2 * (n - 1)] + I * z[2 * (n - 1) + 1],
             zf = z[2 * k0] + I * z[2 * k0 + 1];
  v->change = cabs(ze) > 0.0 ? cabs(ze - zf) / cabs(ze) : 0.0;
  /* the derivatives between successive rows, at the midpoints: ln |d| and
   * arg d (unwrapped) fitted linearly in time */
  double St = 0, Sa = 0, Sp = 0, Stt = 0, Sta = 0, Stp = 0, prev = NAN, wrap = 0.0;
  long m = 0;
  for (long k = k0; k + 1 < n; k++) {
    const double h = t[k + 1] - t[k];
    const cplx dd = ((z[2 * (k + 1)] + I * z[2 * (k + 1) + 1]) - (z[2 * k] + I * z[2 * k + 1])) / h;
    if (!(h > 0.0) || !(cabs(dd) > 0.0)) continue;
    const double tm = t[k] + 0.5 * h, la = log(cabs(dd));
    double ph = carg(dd) + wrap;
    if (isfinite(prev)) {
      while (ph - prev > TPJB_PI) ph -= 2.0 * TPJB_PI, wrap -= 2.0 * TPJB_PI;
      while (ph - prev < -TPJB_PI) ph += 2.0 * TPJB_PI, wrap += 2.0 * TPJB_PI;
    }
    prev = ph;
    St += tm;
    Sa += la;
    Sp += ph;
    Stt += tm * tm;
    Sta += tm * la;
    Stp += tm * ph;
    m++;
  }
  v->fit_points = m;
  if (v->change < 1e-3) {
    v->verdict = TPJB_IO_MORTON_STABLE;
    snprintf(v->reason, sizeof v->reason,
             "settled: T~ changed by %.2g of its value over the last %.3g s (below 1e-3)",
             v->change, te - v->fit_from);
  }
  if (m < 5) {
    if (v->verdict != TPJB_IO_MORTON_STABLE)
      snprintf(v->reason, sizeof v->reason,
               "not enough time: %ld thermal steps in the last %.3g s (at least 5 needed); "
               "run longer",
               m, te - v->fit_from);
    return;
  }
  const double tb = St / m, D = Stt - m * tb * tb;
  if (!(D > 0.0)) return;
  const double sa = (Sta - tb * Sa) / D, sp = (Stp - tb * Sp) / D;
  /* the residual of the ln |d| fit: the slope's standard error */
  const double a0 = Sa / m - sa * tb;
  double res = 0.0;
  for (long k = k0; k + 1 < n; k++) {
    const double h = t[k + 1] - t[k];
    const cplx dd = ((z[2 * (k + 1)] + I * z[2 * (k + 1) + 1]) - (z[2 * k] + I * z[2 * k + 1])) / h;
    if (!(h > 0.0) || !(cabs(dd) > 0.0)) continue;
    const double e = log(cabs(dd)) - a0 - sa * (t[k] + 0.5 * h);
    res += e * e;
  }
  const double se = m > 2 ? sqrt(res / (double)(m - 2) / D) : INFINITY;
  v->growth_rate = sa;
  v->growth_rate_error = se;
  v->phase_drift = sp;
  if (v->verdict == TPJB_IO_MORTON_STABLE) return;
  if (sa > 3.0 * se) {
    v->verdict = TPJB_IO_MORTON_UNSTABLE;
    snprintf(v->reason, sizeof v->reason,
             "growing: the rate of T~ grows at %.3g 1/s (+- %.2g), turning %.3g deg/s",
             sa, se, sp * 180.0 / TPJB_PI);
  } else if (sa < -3.0 * se) {
    v->verdict = TPJB_IO_MORTON_STABLE;
    snprintf(v->reason, sizeof v->reason,
             "converging: the rate of T~ decays at %.3g 1/s (+- %.2g)", -sa, se);
  } else {
    snprintf(v->reason, sizeof v->reason,
             "not enough time: the fitted rate %.3g 1/s is within 3 standard errors "
             "(%.2g) of 0 over the last %.3g s; run longer",
             sa, se, te - v->fit_from);
  }
}

/* ---- the verdict along a speed profile (M12) --------------------------- */

void tpjb__morton_verdict_profile(long n, const double *t, const double *z,
                                  const double *rpm, double frac, double min_plateau,
                                  tpjb_io_transient_morton *v) {
  const double *speed = rpm;
  if (n < 2 || !speed) {
    tpjb__morton_verdict(n, t, z, frac, v);
    return;
  }
  const double te = t[n - 1], t0 = (1.0 - frac) * te, we = speed[n - 1];
  const double tolw = 1e-12 * fabs(we);
  /* the first row of the last plateau: the rows at the final speed */
  long kp = n - 1;
  while (kp > 0 && fabs(speed[kp - 1] - we) <= tolw) kp--;
  /* the fit of the last third takes its rows from t0 and the one before
   * (tpjb__morton_verdict): constant speed over them, the fit as at one
   * speed (bit for bit) */
  long k0 = 0;
  while (k0 < n - 1 && t[k0] < t0) k0++;
  if (k0 > 0 && t[k0] > t0) k0--;
  if (kp <= k0) {
    tpjb__morton_verdict(n, t, z, frac, v);
    return;
  }
  const double len = te - t[kp];
  if (len >= min_plateau) { /* the last plateau whole */
    tpjb__morton_verdict(n - kp, t + kp, z + 2 * kp, 1.0, v);
    char r[sizeof v->reason];
    memcpy(r, v->reason, sizeof r);
    r[sizeof r - 1] = '\0';
    const int k = snprintf(v->reason, sizeof v->reason, "the last plateau (%.6g rpm): ", we);
    if (k > 0 && (size_t)k < sizeof v->reason) {
      const size_t room = sizeof v->reason - (size_t)k - 1, lr = strlen(r);
      const size_t c = lr < room ? lr : room;
      memcpy(v->reason + k, r, c);
      v->reason[(size_t)k + c] = '\0';
    }
    return;
  }
  tpjb__morton_verdict(n, t, z, frac, v); /* the change, for the record */
  v->verdict = TPJB_IO_MORTON_UNDECIDED;
  v->growth_rate = v->growth_rate_error = v->phase_drift = NAN;
  v->fit_points = 0;
  snprintf(v->reason, sizeof v->reason,
           "the speed changes in the last third; the last plateau (%.6g rpm from "
           "%.4g s) is %.3g s, shorter than the journal's n = 1 time constant "
           "%.3g s: hold the speed longer",
           we, t[kp], len, min_plateau);
}
