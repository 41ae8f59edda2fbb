/* The pads' part of the output samples from the film expansion
 * (docs/theory/transient.md T17d; the bearing's force, its blended chain
 * of models T17b, in expansion.c): a sample between exact solves takes
 * each pad's generalized forces from the same blend of the pads' own
 * expansions,
 *
 *   Q(q, q', W) = sum_k w_k [Q*_k + dQ/dq (q - q*_k) + dQ/dq' (q' - q*'_k)
 *                            + dQ/dW (W - W_k)],
 *
 * the least film thickness from the geometry at the state (exact: h is
 * h0 + G q plus the pad's frozen added thickness), and p_max from the
 * pressure's first-order expansion with the Reynolds sensitivities of
 * each model's exact solve (the cavitated set frozen), clipped at p_cav:
 *
 *   p_max = max_c max(sum_k w_k [p*_k + sum_l dp/dq_l (q_l - q*_l,k)
 *                     + dp/dq'_l (q'_l - q*'_l,k) + dp/dW (W - W_k)], p_cav).
 *
 * Storage: at create, one slot per chain model (TR_CHAIN), each with
 * every pad's part; nothing allocated while running. */
#include <math.h>
#include <string.h>

#include "tpjb/pad.h"
#include "transient_impl.h"

int tpjb__tr_sample_create(tpjb_transient *tr, tr_bearing *B, tpjb_ctx *ctx) {
  (void)tr;
  const int np = tpjb_system_n_pads(B->S);
  /* the derivative masks of tpjb_system_residual: the journal's
   * coordinates for every pad, a pad's own for it */
  unsigned jmask = 0;
  for (int v = 0; v < B->map.n; v++)
    if (B->map.dof[v].pad < 0) jmask |= 1u << B->map.dof[v].kind;
  long len = 0, ncmax = 1, nsum = 0;
  for (int i = 0; i < np; i++) {
    unsigned mk = jmask;
    for (int v = 0; v < B->map.n; v++)
      if (B->map.dof[v].pad == i) mk |= 1u << B->map.dof[v].kind;
    int nq = 0;
    for (int l = 0; l < TPJB_Q_COUNT; l++) nq += (mk >> l) & 1u;
    const int nc = tpjb_pad_n_cells(tpjb_system_pad(B->S, i));
    B->pf_mask[i] = mk;
    B->pf_ncol[i] = nq;
    B->pf_nc[i] = nc;
    B->pf_off[i] = len;
    len += (long)nc * (2 + 2 * nq);
    nsum += nc;
    if (nc > ncmax) ncmax = nc;
  }
  B->pf_len = len;
  B->pm = tpjb_calloc(ctx, (size_t)TR_CHAIN * (size_t)(np > 0 ? np : 1), sizeof *B->pm);
  B->pf = tpjb_calloc(ctx, (size_t)TR_CHAIN * (size_t)(len > 0 ? len : 1), sizeof(double));
  B->sfield = tpjb_calloc(ctx, (size_t)(nsum > 0 ? nsum : 1), sizeof(double));
  B->swork = tpjb_calloc(ctx, (size_t)ncmax, sizeof(double));
  if (!B->pm || !B->pf || !B->sfield || !B->swork) return TPJB_ERR_NOMEM;
  long o = 0;
  for (int i = 0; i < np; i++) {
    B->sdpW[i] = B->sfield + o;
    o += B->pf_nc[i];
  }
  return TPJB_SUCCESS;
}

void tpjb__tr_sample_destroy(tr_bearing *B, tpjb_ctx *ctx) {
  tpjb_free(ctx, B->pm);
  tpjb_free(ctx, B->pf);
  tpjb_free(ctx, B->sfield);
  tpjb_free(ctx, B->swork);
  B->pm = NULL;
  B->pf = B->sfield = B->swork = NULL;
}

/* pad i's film state and rates at B's xs, vs */
static void pad_state(const tr_bearing *B, int i, double q[TPJB_Q_COUNT],
                      double qd[TPJB_Q_COUNT]) {
  tpjb_system_state st = *tpjb_system_state_of(B->S), rate;
  memset(&rate, 0, sizeof rate);
  tpjb_system_scatter(&B->map, B->xs, &st);
  tpjb_system_scatter(&B->map, B->vs, &rate);
  tpjb_system_pad_q(&st, i, q);
  tpjb_system_pad_q(&rate, i, qd);
}

void tpjb__tr_sample_keep(tpjb_transient *tr, tr_bearing *B, int k) {
  (void)tr;
  const int np = tpjb_system_n_pads(B->S), sl = B->cslot[k];
  for (int i = 0; i < np; i++) {
    tr_pad_model *pm = &B->pm[(size_t)sl * np + i];
    const tpjb_pad_eval *e = &B->ev[i];
    pad_state(B, i, pm->q, pm->qd);
    memcpy(pm->Q, e->Q, sizeof pm->Q);
    memcpy(pm->dQdq, e->dQdq, sizeof pm->dQdq);
    memcpy(pm->dQdv, e->dQdqdot, sizeof pm->dQdv);
    memcpy(pm->QW, B->sQW[i], sizeof pm->QW);
    const tpjb_pad *P = tpjb_system_pad(B->S, i);
    const size_t nc = (size_t)B->pf_nc[i];
    double *f = B->pf + (size_t)sl * B->pf_len + B->pf_off[i];
    memcpy(f, tpjb_pad_pressure(P), sizeof(double) * nc);
    memcpy(f + nc, B->sdpW[i], sizeof(double) * nc);
    f += 2 * nc;
    for (int l = 0; l < TPJB_Q_COUNT; l++) {
      if (!((B->pf_mask[i] >> l) & 1u)) continue;
      const double *dq = tpjb_pad_pressure_sensitivity(P, l);
      const double *dv = tpjb_pad_pressure_rate_sensitivity(P, l);
      /* a coordinate without a sensitivity (none computed): 0 */
      if (dq) memcpy(f, dq, sizeof(double) * nc);
      else memset(f, 0, sizeof(double) * nc);
      if (dv) memcpy(f + nc, dv, sizeof(double) * nc);
      else memset(f + nc, 0, sizeof(double) * nc);
      f += 2 * nc;
    }
  }
}

/* the quantities of an evaluation the samples do not model: unknown */
static void unknown_rest(tpjb_pad_eval *e) {
  for (int k = 0; k < TPJB_Q_COUNT; k++)
    for (int l = 0; l < TPJB_Q_COUNT; l++) e->dQdq[k][l] = e->dQdqdot[k][l] = NAN;
  e->friction_force = e->power_loss = NAN;
  e->cavitated_fraction = e->wetted_fraction = e->fill_min = NAN;
  e->flow_lead = e->flow_trail = e->flow_side = NAN;
  e->flow_side_minus = e->flow_side_plus = NAN;
  e->re_max = e->re_transitional = e->film_content = NAN;
  e->jfo_dt = NAN;
  e->reforms = 0;
  e->n_cavitated = 0;
}

void tpjb__tr_sample_pads(tr_bearing *B, const double *wk, double W, double *hmin) {
  const int np = tpjb_system_n_pads(B->S);
  const double p_cav = tpjb_system_conditions(B->S)->p_cav;
  *hmin = INFINITY;
  for (int i = 0; i < np; i++) {
    const tpjb_pad *P = tpjb_system_pad(B->S, i);
    const tpjb_film *fl = tpjb_pad_film(P);
    int nx = 1;
    tpjb_film_size(fl, &nx, NULL);
    double q[TPJB_Q_COUNT], qd[TPJB_Q_COUNT];
    pad_state(B, i, q, qd);
    tpjb_pad_eval *e = &B->ev[i];
    memset(e, 0, sizeof *e);
    unknown_rest(e);
    tpjb_pad_least_thickness(P, q, B->swork, &e->h_min, &e->h_min_theta, &e->h_min_z);
    *hmin = fmin(*hmin, e->h_min);
    const size_t nc = (size_t)B->pf_nc[i];
    double *pv = B->swork;
    memset(pv, 0, sizeof(double) * nc);
    for (int k = 0; k < B->nch; k++) {
      if (wk[k] == 0.0) continue;
      const int sl = B->cslot[k];
      const tr_pad_model *pm = &B->pm[(size_t)sl * np + i];
      double dq[TPJB_Q_COUNT], dv[TPJB_Q_COUNT];
      for (int l = 0; l < TPJB_Q_COUNT; l++) dq[l] = q[l] - pm->q[l], dv[l] = qd[l] - pm->qd[l];
      const double dW = W - B->cW[k];
      for (int a = 0; a < TPJB_Q_COUNT; a++) {
        double Qa = pm->Q[a] + pm->QW[a] * dW;
        for (int l = 0; l < TPJB_Q_COUNT; l++) Qa += pm->dQdq[a][l] * dq[l] + pm->dQdv[a][l] * dv[l];
        e->Q[a] += wk[k] * Qa;
      }
      const double *f = B->pf + (size_t)sl * B->pf_len + B->pf_off[i];
      for (size_t c = 0; c < nc; c++) pv[c] += wk[k] * (f[c] + f[nc + c] * dW);
      const double *col = f + 2 * nc;
      for (int l = 0; l < TPJB_Q_COUNT; l++) {
        if (!((B->pf_mask[i] >> l) & 1u)) continue;
        const double a = wk[k] * dq[l], b = wk[k] * dv[l];
        if (a != 0.0)
          for (size_t c = 0; c < nc; c++) pv[c] += a * col[c];
        if (b != 0.0)
          for (size_t c = 0; c < nc; c++) pv[c] += b * col[nc + c];
        col += 2 * nc;
      }
    }
    size_t kp = 0;
    for (size_t c = 1; c < nc; c++)
      if (pv[c] > pv[kp]) kp = c;
    e->p_max = fmax(pv[kp], p_cav);
    e->p_max_theta = tpjb_film_theta(fl, (int)(kp % (size_t)nx));
    e->p_max_z = tpjb_film_z(fl, (int)(kp / (size_t)nx));
  }
}
