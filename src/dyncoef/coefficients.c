/* tpjb dyncoef: full and reduced dynamic coefficients.  overview.md §8.2;
 * docs/theory/coefficients.md eq. D1-D4.
 *
 * The generalized forces on the bearing's degrees of freedom and their
 * Jacobians are the bearing system's (system.h, docs/theory/
 * coefficients.md D1): K = -dF/dx, C = -dF/dx', M its pad mass matrix, at
 * the equilibrium, on the journal and the loaded tilting pads' free
 * coordinates. Pads couple only through the journal: K_pp, C_pp, M_pp are
 * block diagonal by pad, and the reduction eliminates one pad block (at
 * most 3 x 3) at a
 * time with LAPACK zgesv on stack arrays. */
#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "dyncoef_impl.h"

void tpjb_dyncoef_params_default(tpjb_dyncoef_params *p) {
  if (!p) return;
  memset(p, 0, sizeof *p);
  p->pad_inertia = 1;
  p->unloaded_tol = 1e-7;
}

void tpjb_dyncoef_pad_inertia(const tpjb_pad_params *pp, double R, double L,
                              int direction, double *m, double *J_tilt,
                              double *J_pitch, double *m_tp) {
  tpjb_pad_inertia in;
  tpjb_system_pad_inertia(pp, R, L, direction, &in);
  if (m) *m = in.m;
  if (J_tilt) *J_tilt = in.J_tilt;
  if (J_pitch) *J_pitch = in.J_pitch;
  if (m_tp) *m_tp = in.m_tp;
}

int tpjb_dyncoef_compute(tpjb_bearing *b, const tpjb_dyncoef_params *p,
                         tpjb_dyncoef_full *out, tpjb_ctx *ctx) {
  if (!b || !out)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "dyncoef: NULL argument");
  tpjb_dyncoef_params defaults;
  if (!p) {
    tpjb_dyncoef_params_default(&defaults);
    p = &defaults;
  }
  const double t0 = tpjb_wall_time();
  const tpjb_case *c = tpjb_bearing_case(b);
  const int np = tpjb_bearing_n_pads(b);
  tpjb_dyncoef_full *f = out;
  memset(f, 0, sizeof *f);
  f->speed = c->operating.speed;
  f->direction = c->operating.direction;
  f->level = c->model.level;
  f->n_pads = np;

  /* The bearing system at the equilibrium (system.h): the journal and
   * every tilting pad's free coordinates (pads held by the THD iteration
   * are fixed in the case), with dF/dx and dF/dx' from one evaluation of
   * each pad: K = -dF/dx, C = -dF/dx' (eq. D1-D3). */
  tpjb_system *S = tpjb_bearing_system(b);
  tpjb_system_map_spec spec;
  memset(&spec, 0, sizeof spec);
  spec.journal = 1;
  for (int i = 0; i < np; i++) spec.lock[i] = !c->bearing.pads[i].tilt_free;
  tpjb_system_map map;
  tpjb_system_map_build(S, &spec, &map);
  const int N = map.n;
  /* n x n column-major in fixed buffers (no allocation, as before) */
  enum { NM = TPJB_SYSTEM_MAX_DOFS * TPJB_SYSTEM_MAX_DOFS };
  double dFdx[NM], dFdxd[NM], Mf[NM];
  tpjb_pad_eval ev[TPJB_MAX_PADS];
  const long fact0 = tpjb_system_factorizations(S);
  int st = tpjb_system_residual(S, &map, NULL, NULL, 0.0, NULL, dFdx, dFdxd,
                                ev, ctx);
  f->factorizations = tpjb_system_factorizations(S) - fact0;
  if (st < 0) {
    char msg[1024];
    snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
    return TPJB_ERROR(ctx, st, "dynamic coefficients: %s", msg);
  }

  /* Unloaded tilting pads (the equilibrium's criterion, equilibrium.md E2)
   * have no tilt stiffness: leave them out. Pad inertia about the pivot,
   * eq. D5-D8, with the parameters' moments of inertia. */
  double Fs = hypot(c->operating.load[0], c->operating.load[1]);
  if (c->operating.given_position) Fs = 0.0;
  for (int i = 0; i < np; i++) Fs = fmax(Fs, fabs(ev[i].Q[TPJB_Q_PIVOT]));
  tpjb_pad_inertia inertia[TPJB_MAX_PADS];
  for (int i = 0; i < np; i++) {
    memset(&inertia[i], 0, sizeof inertia[i]);
    if (!c->bearing.pads[i].tilt_free) continue;
    tpjb_system_inertia(S, i, &inertia[i]);
    if (p->J_tilt[i] > 0.0) inertia[i].J_tilt = p->J_tilt[i];
    if (p->J_pitch[i] > 0.0) inertia[i].J_pitch = p->J_pitch[i];
    f->pad_mass[i] = inertia[i].m;
    f->pad_J_tilt[i] = inertia[i].J_tilt;
    f->pad_J_pitch[i] = inertia[i].J_pitch;
    f->pad_m_tilt_pivot[i] = inertia[i].m_tp;
    if (!(fabs(ev[i].Q[TPJB_Q_PIVOT]) >= p->unloaded_tol * Fs) || !(Fs > 0.0))
      f->pad_dropped[i] = 1;
  }
  if (p->pad_inertia) tpjb_system_mass(S, &map, inertia, Mf);
  else memset(Mf, 0, sizeof(double) * (size_t)(N * N));
  int sel[TPJB_SYSTEM_MAX_DOFS];
  for (int v = 0; v < N; v++) {
    const tpjb_system_dof *d = &map.dof[v];
    if (d->pad >= 0 && f->pad_dropped[d->pad]) continue;
    const int r = f->n++;
    sel[r] = v;
    f->kind[r] = d->kind;
    f->pad[r] = d->pad;
    snprintf(f->name[r], sizeof f->name[r], "%s", d->name);
  }
  /* row-major, eq. D2-D3; the signs of zeros as the sums give them (a
   * pad's coupling to another pad is +0, a sum over pads starts at +0) */
  const int n = f->n;
  for (int r = 0; r < n; r++)
    for (int q = 0; q < n; q++) {
      const int a = sel[r] + N * sel[q];
      const int ir = f->pad[r], iq = f->pad[q];
      const int from0 = (ir < 0 && iq < 0) ||
                        (r == q && f->kind[r] == TPJB_DOF_PIVOT);
      if (ir >= 0 && iq >= 0 && ir != iq) {
        f->K[r * n + q] = f->C[r * n + q] = 0.0;
      } else {
        f->K[r * n + q] = from0 ? 0.0 - dFdx[a] : -dFdx[a];
        f->C[r * n + q] = ir < 0 && iq < 0 ? 0.0 - dFdxd[a] : -dFdxd[a];
      }
      f->M[r * n + q] = Mf[a];
    }
  f->time = tpjb_wall_time() - t0;
  return TPJB_SUCCESS;
}

/* ---- Reduction --------------------------------------------------------- */

/* Z(s) and dZ/ds of eq. D4 at a complex s, eliminating the pad blocks one
 * at a time. dZ may be NULL. */
int tpjb__dyncoef_impedance(const tpjb_dyncoef_full *f, double complex s,
                            double complex Z[2][2], double complex dZ[2][2],
                            tpjb_ctx *ctx) {
  const int n = f->n;
#define KK(i, j) f->K[(i) * n + (j)]
#define CC(i, j) f->C[(i) * n + (j)]
#define MM(i, j) f->M[(i) * n + (j)]
  for (int a = 0; a < 2; a++)
    for (int e = 0; e < 2; e++) {
      Z[a][e] = KK(a, e) + s * CC(a, e);
      if (dZ) dZ[a][e] = CC(a, e);
    }
  int d0 = 2;
  while (d0 < n) {
    const int pad = f->pad[d0];
    int nb = 0;
    while (d0 + nb < n && f->pad[d0 + nb] == pad) nb++;
    /* D = K_pp + s C_pp + s^2 M_pp (column-major), E = K_pj + s C_pj,
     * B = K_jp + s C_jp; X = D^-1 E, W^T = D^-T B^T */
    lapack_complex_double D[9], DT[9], X[6], WT[6];
    lapack_int ipiv[3], ipiv2[3];
    for (int r = 0; r < nb; r++) {
      for (int q = 0; q < nb; q++) {
        double complex v = KK(d0 + r, d0 + q) + s * CC(d0 + r, d0 + q) +
                           s * s * MM(d0 + r, d0 + q);
        D[r + nb * q] = v;
        DT[q + nb * r] = v;
      }
      for (int e = 0; e < 2; e++) {
        X[r + nb * e] = KK(d0 + r, e) + s * CC(d0 + r, e);
        WT[r + nb * e] = KK(e, d0 + r) + s * CC(e, d0 + r);
      }
    }
    lapack_int info = LAPACKE_zgesv_work(LAPACK_COL_MAJOR, nb, 2, D, nb, ipiv,
                                         X, nb);
    if (info == 0 && dZ)
      info = LAPACKE_zgesv_work(LAPACK_COL_MAJOR, nb, 2, DT, nb, ipiv2, WT, nb);
    if (info != 0)
      return TPJB_ERROR(ctx, TPJB_ERR_SINGULAR,
                        "dynamic coefficients: the block of pad %d is "
                        "singular at s = %g%+gi 1/s (LAPACK zgesv info %d): "
                        "the pad has no stiffness, damping or inertia there",
                        pad + 1, creal(s), cimag(s), (int)info);
    for (int a = 0; a < 2; a++)
      for (int e = 0; e < 2; e++) {
        double complex acc = 0.0;
        for (int r = 0; r < nb; r++)
          acc += (KK(a, d0 + r) + s * CC(a, d0 + r)) * X[r + nb * e];
        Z[a][e] -= acc; /* - B D^-1 E */
        if (!dZ) continue;
        /* d(B D^-1 E)/ds = B' X - W D' X + W E', W = B D^-1 */
        double complex g = 0.0;
        for (int r = 0; r < nb; r++) {
          g += CC(a, d0 + r) * X[r + nb * e];      /* B' X */
          g += WT[r + nb * a] * CC(d0 + r, e);     /* W E' */
          for (int q = 0; q < nb; q++)             /* - W D' X */
            g -= WT[r + nb * a] *
                 (CC(d0 + r, d0 + q) + 2.0 * s * MM(d0 + r, d0 + q)) *
                 X[q + nb * e];
        }
        dZ[a][e] -= g;
      }
    d0 += nb;
  }
#undef KK
#undef CC
#undef MM
  return TPJB_SUCCESS;
}

int tpjb_dyncoef_impedance(const tpjb_dyncoef_full *f, double s_re,
                           double s_im, double Z_re[2][2], double Z_im[2][2],
                           tpjb_ctx *ctx) {
  double complex Z[2][2];
  int st = tpjb__dyncoef_impedance(f, s_re + s_im * I, Z, NULL, ctx);
  if (st < 0) return st;
  for (int a = 0; a < 2; a++)
    for (int e = 0; e < 2; e++) {
      Z_re[a][e] = creal(Z[a][e]);
      Z_im[a][e] = cimag(Z[a][e]);
    }
  return TPJB_SUCCESS;
}

int tpjb_dyncoef_reduce(const tpjb_dyncoef_full *f, double Omega,
                        tpjb_dyncoef_reduced *out, tpjb_ctx *ctx) {
  if (!(Omega >= 0.0) || !isfinite(Omega))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "whirl frequency: must be >= 0, got %g rad/s", Omega);
  double complex Z[2][2], dZ[2][2];
  int st = tpjb__dyncoef_impedance(f, Omega * I, Z, Omega > 0.0 ? NULL : dZ, ctx);
  if (st < 0) return st;
  out->Omega = Omega;
  for (int a = 0; a < 2; a++)
    for (int e = 0; e < 2; e++) {
      out->Z_re[a][e] = creal(Z[a][e]);
      out->Z_im[a][e] = cimag(Z[a][e]);
      out->K[a][e] = creal(Z[a][e]);
      /* Omega = 0: the limit of Im Z / Omega is Re dZ/ds at s = 0 */
      out->C[a][e] = Omega > 0.0 ? cimag(Z[a][e]) / Omega : creal(dZ[a][e]);
    }
  return TPJB_SUCCESS;
}

int tpjb_dyncoef_at_speed(tpjb_bearing *b, double speed,
                          const tpjb_dyncoef_params *p,
                          tpjb_bearing_result *res, tpjb_dyncoef_full *f,
                          tpjb_ctx *ctx) {
  tpjb_operating op = tpjb_bearing_case(b)->operating;
  op.speed = speed;
  int st = tpjb_bearing_set_operating(b, &op, ctx);
  if (st < 0) return st;
  st = tpjb_bearing_solve_static(b, ctx, res);
  if (st < 0) return st;
  return tpjb_dyncoef_compute(b, p, f, ctx);
}

double tpjb_dyncoef_whirl_ratio(const tpjb_dyncoef_reduced *z, double speed,
                                double *K_eq, double *critical_mass) {
  const double(*K)[2] = z->K, (*C)[2] = z->C;
  double trC = C[0][0] + C[1][1];
  double Keq = (K[0][0] * C[1][1] + K[1][1] * C[0][0] - K[0][1] * C[1][0] -
                K[1][0] * C[0][1]) / trC;
  double detC = C[0][0] * C[1][1] - C[0][1] * C[1][0];
  double nu2 = ((Keq - K[0][0]) * (Keq - K[1][1]) - K[0][1] * K[1][0]) / detC;
  if (K_eq) *K_eq = Keq;
  if (critical_mass) *critical_mass = nu2 > 0.0 ? Keq / nu2 : NAN;
  return nu2 >= 0.0 && speed > 0.0 ? sqrt(nu2) / speed : NAN;
}
