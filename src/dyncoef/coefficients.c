/* tpjb dyncoef: full and reduced dynamic coefficients.  overview.md §8.2;
 * docs/theory/coefficients.md eq. D1-D4.
 *
 * The generalized forces on the bearing's degrees of freedom are
 *   F_X = sum_i Q_EX,i,  F_Y = sum_i Q_EY,i          (film force on the journal)
 *   F_tilt,i = Q_TILT,i,  F_pitch,i = Q_PITCH,i      (moments on pad i)
 *   F_pivot,i = Q_PIVOT,i - F_pivot(u_i)             (film push minus pivot reaction)
 * (pad.h: Q_k = int p dh/dq_k dA, by virtual work), so that
 *   K = -dF/dq,  C = -dF/dqdot,
 * both from one evaluation of each pad with its exact derivatives. Pads
 * couple only through the journal: K_pp, C_pp, M_pp are block diagonal
 * by pad, and the reduction eliminates one pad block (at most 3 x 3) at a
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

/* Film DOF (film.h) of a pad DOF kind. */
static int q_index(tpjb_dof_kind k) {
  return k == TPJB_DOF_TILT ? TPJB_Q_TILT
         : k == TPJB_DOF_PIVOT ? TPJB_Q_PIVOT
         : k == TPJB_DOF_PITCH ? TPJB_Q_PITCH
         : k == TPJB_DOF_X ? TPJB_Q_EX : TPJB_Q_EY;
}

static const char *kind_suffix(tpjb_dof_kind k) {
  return k == TPJB_DOF_TILT ? "tilt" : k == TPJB_DOF_PIVOT ? "pivot" : "pitch";
}

static void add_dof(tpjb_dyncoef_full *f, tpjb_dof_kind k, int pad) {
  int d = f->n++;
  f->kind[d] = k;
  f->pad[d] = pad;
  if (pad < 0) snprintf(f->name[d], sizeof f->name[d], "%s", k == TPJB_DOF_X ? "X" : "Y");
  else /* pad < TPJB_MAX_PADS: at most "pad16.pivot" */
    snprintf(f->name[d], sizeof f->name[d], "pad%d.%s", (pad % 100) + 1,
             kind_suffix(k));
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

  /* One evaluation per pad with all its derivatives (journal DOFs and the
   * pad's own free DOFs). */
  tpjb_pad_eval ev;
  double dQ[TPJB_MAX_PADS][TPJB_Q_COUNT][TPJB_Q_COUNT];   /* dQ_k/dq_l */
  double dQd[TPJB_MAX_PADS][TPJB_Q_COUNT][TPJB_Q_COUNT];  /* dQ_k/dqdot_l */
  double Qpiv[TPJB_MAX_PADS];
  unsigned masks[TPJB_MAX_PADS];
  long fact0 = 0, fact1 = 0;
  for (int i = 0; i < np; i++) {
    const tpjb_pad_params *pp = &c->bearing.pads[i];
    unsigned m = (1u << TPJB_Q_EX) | (1u << TPJB_Q_EY);
    if (pp->tilt_free) {
      m |= 1u << TPJB_Q_TILT;
      if (tpjb_pivot_is_flexible(&pp->pivot)) m |= 1u << TPJB_Q_PIVOT;
      if (pp->pitch_free) m |= 1u << TPJB_Q_PITCH;
    }
    masks[i] = m;
    const tpjb_pad *pad = tpjb_bearing_pad(b, i);
    double q[TPJB_Q_COUNT];
    tpjb_bearing_pad_state(b, i, q);
    fact0 += tpjb_pad_reynolds_stats(pad)->factorizations;
    int st = tpjb_bearing_pad_evaluate(b, i, q, NULL,
                                       TPJB_PAD_JACOBIAN | TPJB_PAD_DAMPING, m,
                                       &ev, ctx);
    fact1 += tpjb_pad_reynolds_stats(pad)->factorizations;
    if (st < 0) {
      char msg[1024];
      snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
      return TPJB_ERROR(ctx, st, "dynamic coefficients: pad %d: %s", i + 1, msg);
    }
    memcpy(dQ[i], ev.dQdq, sizeof dQ[i]);
    memcpy(dQd[i], ev.dQdqdot, sizeof dQd[i]);
    Qpiv[i] = ev.Q[TPJB_Q_PIVOT];
  }
  f->factorizations = fact1 - fact0;

  /* Unloaded tilting pads (the equilibrium's criterion, equilibrium.md E2)
   * have no tilt stiffness: leave them out. */
  double Fs = hypot(c->operating.load[0], c->operating.load[1]);
  if (c->operating.given_position) Fs = 0.0;
  for (int i = 0; i < np; i++) Fs = fmax(Fs, fabs(Qpiv[i]));
  add_dof(f, TPJB_DOF_X, -1);
  add_dof(f, TPJB_DOF_Y, -1);
  for (int i = 0; i < np; i++) {
    const tpjb_pad_params *pp = &c->bearing.pads[i];
    if (!pp->tilt_free) continue;
    tpjb_dyncoef_pad_inertia(pp, c->bearing.R, c->bearing.L,
                             c->operating.direction, &f->pad_mass[i],
                             &f->pad_J_tilt[i], &f->pad_J_pitch[i],
                             &f->pad_m_tilt_pivot[i]);
    if (pp->J_tilt > 0.0) f->pad_J_tilt[i] = pp->J_tilt; /* from the case */
    if (pp->J_pitch > 0.0) f->pad_J_pitch[i] = pp->J_pitch;
    if (p->J_tilt[i] > 0.0) f->pad_J_tilt[i] = p->J_tilt[i];
    if (p->J_pitch[i] > 0.0) f->pad_J_pitch[i] = p->J_pitch[i];
    if (!(fabs(Qpiv[i]) >= p->unloaded_tol * Fs) || !(Fs > 0.0)) {
      f->pad_dropped[i] = 1;
      continue;
    }
    add_dof(f, TPJB_DOF_TILT, i);
    if (masks[i] & (1u << TPJB_Q_PIVOT)) add_dof(f, TPJB_DOF_PIVOT, i);
    if (masks[i] & (1u << TPJB_Q_PITCH)) add_dof(f, TPJB_DOF_PITCH, i);
  }

  /* Assembly, eq. D2-D3. */
  const int n = f->n;
  for (int r = 0; r < n; r++) {
    const int kr = q_index(f->kind[r]), ir = f->pad[r];
    for (int s = 0; s < n; s++) {
      const int ks = q_index(f->kind[s]), is = f->pad[s];
      double k = 0.0, cc = 0.0;
      if (ir < 0 && is < 0) { /* journal-journal: every pad */
        for (int i = 0; i < np; i++) {
          k -= dQ[i][kr][ks];
          cc -= dQd[i][kr][ks];
        }
      } else if (ir < 0) {    /* journal row, pad column */
        k = -dQ[is][kr][ks];
        cc = -dQd[is][kr][ks];
      } else if (is < 0 || is == ir) { /* pad row: its own film only */
        k = -dQ[ir][kr][ks];
        cc = -dQd[ir][kr][ks];
        if (r == s && f->kind[r] == TPJB_DOF_PIVOT) {
          double kp = 0.0; /* pivot reaction, pivot.h */
          double q[TPJB_Q_COUNT];
          tpjb_bearing_pad_state(b, ir, q);
          tpjb_pivot_force(&c->bearing.pads[ir].pivot, q[TPJB_Q_PIVOT], &kp);
          k += kp;
        }
      }
      f->K[r * n + s] = k;
      f->C[r * n + s] = cc;
    }
  }
  /* Pad inertia about the pivot, eq. D5-D8. */
  if (p->pad_inertia) {
    for (int r = 0; r < n; r++) {
      const int ir = f->pad[r];
      if (ir < 0) continue;
      for (int s = 0; s < n; s++) {
        if (f->pad[s] != ir) continue;
        tpjb_dof_kind a = f->kind[r], e = f->kind[s];
        double m = 0.0;
        if (a == e) {
          m = a == TPJB_DOF_TILT ? f->pad_J_tilt[ir]
              : a == TPJB_DOF_PIVOT ? f->pad_mass[ir] : f->pad_J_pitch[ir];
        } else if ((a == TPJB_DOF_TILT && e == TPJB_DOF_PIVOT) ||
                   (a == TPJB_DOF_PIVOT && e == TPJB_DOF_TILT)) {
          m = f->pad_m_tilt_pivot[ir];
        }
        f->M[r * n + s] = m;
      }
    }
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
