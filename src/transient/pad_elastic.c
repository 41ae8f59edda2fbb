/* The pads' elastic deformation in the mechanical transient
 * (docs/theory/transient.md T18). Per TEHD pad i of a bearing, the modal
 * coordinates q_i (n modes) of the pressure basis of its body (solid.h)
 * are algebraic states of the DAE with the rows
 *
 *   r_i = q_i - Mp (p_i(x, v, q_i) - p_amb) = 0        (T18a, K_r = I)
 *
 * and the pad's added film thickness
 *
 *   w_i = w_frozen,i + Wm^T q_i - (g_c(W) - g_c(W_0)),  (T18b)
 *   w_frozen,i = w_static,i - Wm^T Mp (p_static,i - p_amb)
 *
 * (the static TEHD solution's added thickness less its pressure part in
 * the basis: the thermal part and the growths held), g_c = rho W^2 R^3
 * (1 - nu) / (4 E) the journal's centrifugal growth. Jacobian blocks: dr/dx
 * = -Mp dp/dx, dr/dv = -Mp dp/dv (the pad's sensitivities of its
 * evaluation with the Jacobian and damping), dr/dq = I - Mp dp/dw Wm^T,
 * dF/dq = int dp/dw Wm^T dh/dq dA, with dp/dw the Reynolds sensitivity to
 * an added thickness (tpjb_pad_film_sensitivity), one triangular solve per
 * mode for w and one for its rate. */
#include "pad_elastic.h"

#include <ida/ida.h>
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tpjb/bearing.h"
#include "tpjb/linalg.h"
#include "tpjb/pad.h"
#include "tpjb/solid.h"

#define PE_MAX_MODES TPJB_SOLID_PRESSURE_MAX_MODES

struct tr_pe {
  int np, nm, nc;            /* pads, modes per pad, cells per pad */
  int q0;                    /* y index of the first q: 2 m + na + offset */
  int dyn;                   /* TPJB_TRANSIENT_PADS_DYNAMIC: u = q' states */
  int nq, nst;               /* np nm; the states: nq, or 2 nq with u */
  double Mq[PE_MAX_MODES * PE_MAX_MODES]; /* the reduced mass (dyn) */
  double Cq[PE_MAX_MODES * PE_MAX_MODES]; /* 2 zeta Mq^(1/2) (dyn) */
  double wlo;                /* the lowest natural frequency in the basis */
  int given;                 /* the next run starts from start (checkpoint) */
  int vacuum;                /* the film's load off the faces (verification) */
  double *start, *last;      /* nst: the next run's start; at the last sample */
  tpjb_solid_pressure_basis basis; /* shared by the pads (one mesh) */
  const tpjb_bearing *bg;    /* borrowed: its static solution */
  double *wf, *w, *dp, *g;   /* np nc frozen part; nc work x 3 */
  double *wd;                /* np nc: each pad's dw/dt (the pads borrow it) */
  const double *qp;          /* q' of the current evaluation (NULL: 0) */
  double *qps;               /* np nm: q' at a sample between steps */
  double p_amb, gc, W0;      /* growth g_c = gc W^2, W0 the static speed */
  double qs[TPJB_MAX_PADS][PE_MAX_MODES]; /* q of the static solution */
  /* the derivatives at the last evaluation with them: per pad,
   * Aqx, Aqv (nm x n, the map's coordinates; column-major k + nm v),
   * Aqq (nm x nm), Afq (n x nm, k + n j: dF_k / dq_j) */
  double *Aqx, *Aqv, *Aqq, *Afq;
  double *Aqqd, *Afqd;       /* the same against q' (the face's squeeze) */
  /* with the bearing's supply plant (docs/theory/supply.md §6): per pad
   * the edge flows' response to q_j and q_j' (Fq, Fqd: [2 (i nm + j) + e],
   * e = 0 leading, 1 trailing) and the film rows' response to the edge
   * pressures (Aqe: [nm (2 i + e) + k], -Mp dp/dp_edge) */
  double *Fq, *Fqd, *Aqe;
  /* the pad's coupled z indices (journal, pedestal, its coordinates) */
  int nzc[TPJB_MAX_PADS], zc[TPJB_MAX_PADS][TR_MAX_LOCAL];
};

/* does bearing B's pad i couple z index zi (its journal, pedestal or own
 * coordinate)? */
static int couples(const struct tr_pe *P, int i, int zi) {
  for (int a = 0; a < P->nzc[i]; a++)
    if (P->zc[i][a] == zi) return 1;
  return 0;
}

/* the dynamic form's matrices (T18c): Mq the basis' reduced mass (K_r = I)
 * and the modal damping Cq = 2 zeta Mq^(1/2): with Mq = Q D Q^T the modes
 * are Q_k, omega_k = D_k^(-1/2), and Q^T Cq Q = diag(2 zeta omega_k D_k) */
static int modal_mass(struct tr_pe *P, double zeta, tpjb_ctx *ctx) {
  const int nm = P->nm;
  double Q[PE_MAX_MODES * PE_MAX_MODES], D[PE_MAX_MODES];
  double E[PE_MAX_MODES * PE_MAX_MODES] = {0};
  memcpy(P->Mq, P->basis.Mq, sizeof(double) * (size_t)nm * nm);
  memcpy(Q, P->Mq, sizeof(double) * (size_t)nm * nm);
  for (int k = 0; k < nm; k++) E[k + nm * k] = 1.0; /* Mq Q = Q D */
  if (LAPACKE_dsygv(LAPACK_COL_MAJOR, 1, 'V', 'L', nm, Q, nm, E, nm, D) != 0 ||
      !(D[0] > 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_SINGULAR,
                      "transient: the pads' reduced mass is not positive");
  for (int k = 0; k < nm; k++)
    for (int l = 0; l < nm; l++) {
      double c = 0.0;
      for (int j = 0; j < nm; j++) c += Q[k + nm * j] * sqrt(D[j]) * Q[l + nm * j];
      P->Cq[k + nm * l] = 2.0 * zeta * c;
    }
  P->wlo = 1.0 / sqrt(D[nm - 1]); /* the largest D: the lowest mode */
  return TPJB_SUCCESS;
}

int tpjb__tr_pe_create(tpjb_transient *tr, const tr_model *md, tpjb_ctx *ctx) {
  tr->ne = 0;
  if (tr->p.pad_elasticity != TPJB_TRANSIENT_PADS_QUASI_STATIC &&
      tr->p.pad_elasticity != TPJB_TRANSIENT_PADS_DYNAMIC)
    return 0;
  const int dyn = tr->p.pad_elasticity == TPJB_TRANSIENT_PADS_DYNAMIC;
  const char *mode = dyn ? "dynamic" : "quasi_static";
  const double zeta = tr->p.pad_damping_ratio;
  if (!(zeta >= 0.0 && zeta < 1.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient: pad_damping_ratio %g (expected 0 to < 1)", zeta);
  const int nm = tr->p.pad_modes > 0 ? tr->p.pad_modes : 10;
  int any = 0;
  for (int b = 0; b < tr->nb; b++) {
    tr_bearing *B = &tr->b[b];
    const tpjb_bearing *bg = md->bearing[b];
    if (!bg || !tpjb_bearing_pad_solid(bg, 0)) continue; /* not TEHD */
    const tpjb_case *c = tpjb_bearing_case(bg);
    if (B->cond.cavitation == TPJB_PAD_CAVITATION_JFO)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "transient: pad_elasticity %s needs the "
                        "Reynolds condition (bearing %d)", mode, b + 1);
    struct tr_pe *P = tpjb_calloc(ctx, 1, sizeof *P);
    if (!P) return TPJB_ERR_NOMEM;
    B->pe = P;
    const int np = P->np = tpjb_system_n_pads(B->S);
    const tpjb_pad *p0 = tpjb_system_pad(B->S, 0);
    int fnx = 0, fnz = 0;
    tpjb_film_size(tpjb_pad_film(p0), &fnx, &fnz);
    const int nc = P->nc = fnx * fnz;
    P->nm = nm;
    P->dyn = dyn;
    P->nq = np * nm;
    P->nst = dyn ? 2 * np * nm : np * nm;
    P->p_amb = c->model.p_ambient;
    P->W0 = c->operating.speed;
    P->gc = c->tehd.journal_centrifugal
                ? c->tehd.journal.rho * pow(c->bearing.R, 3) *
                      (1.0 - c->tehd.journal.nu) / (4.0 * c->tehd.journal.E)
                : 0.0;
    const int n = B->map.n;
    P->wf = tpjb_calloc(ctx, (size_t)np * nc, sizeof(double));
    P->w = tpjb_calloc(ctx, (size_t)nc, sizeof(double));
    P->dp = tpjb_calloc(ctx, (size_t)nc, sizeof(double));
    P->g = tpjb_calloc(ctx, (size_t)nc, sizeof(double));
    P->Aqx = tpjb_calloc(ctx, (size_t)np * nm * n, sizeof(double));
    P->Aqv = tpjb_calloc(ctx, (size_t)np * nm * n, sizeof(double));
    P->Aqq = tpjb_calloc(ctx, (size_t)np * nm * nm, sizeof(double));
    P->Afq = tpjb_calloc(ctx, (size_t)np * n * nm, sizeof(double));
    P->Aqqd = tpjb_calloc(ctx, (size_t)np * nm * nm, sizeof(double));
    P->Afqd = tpjb_calloc(ctx, (size_t)np * n * nm, sizeof(double));
    P->wd = tpjb_calloc(ctx, (size_t)np * nc, sizeof(double));
    P->qps = tpjb_calloc(ctx, (size_t)np * nm, sizeof(double));
    P->start = tpjb_calloc(ctx, (size_t)P->nst, sizeof(double));
    P->last = tpjb_calloc(ctx, (size_t)P->nst, sizeof(double));
    if (B->plant) {
      P->Fq = tpjb_calloc(ctx, (size_t)np * nm * 2, sizeof(double));
      P->Fqd = tpjb_calloc(ctx, (size_t)np * nm * 2, sizeof(double));
      P->Aqe = tpjb_calloc(ctx, (size_t)np * nm * 2, sizeof(double));
      if (!P->Fq || !P->Fqd || !P->Aqe) return TPJB_ERR_NOMEM;
    }
    P->bg = bg;
    if (!P->wf || !P->w || !P->dp || !P->g || !P->Aqx || !P->Aqv || !P->Aqq ||
        !P->Afq || !P->Aqqd || !P->Afqd || !P->wd || !P->qps || !P->start ||
        !P->last)
      return TPJB_ERR_NOMEM;
    for (int i = 0; i < np; i++)
      tpjb_pad_set_deformation_rate(tpjb_system_pad(B->S, i), P->wd + (size_t)nc * i);
    { /* the films at the static state (the pads' last evaluation may be
       * another's: an earlier transient on the same system) */
      double xs[TPJB_SYSTEM_MAX_DOFS], F[TPJB_SYSTEM_MAX_DOFS];
      tpjb_pad_eval ev[TPJB_MAX_PADS];
      tpjb_system_gather(&B->map, tpjb_system_state_of(B->S), xs);
      int st = tpjb_system_residual(B->S, &B->map, xs, NULL, 0.0, F, NULL,
                                    NULL, ev, ctx);
      if (st < 0) return st;
    }
    /* the static pressure's part (gauge) of the first pad checks the basis */
    const double *ps = tpjb_pad_pressure(p0);
    for (int m = 0; m < nc; m++) P->g[m] = ps[m] - P->p_amb;
    int st = tpjb_solid_pressure_basis_build(tpjb_bearing_pad_solid(bg, 0), nm,
                                             P->g, &P->basis, ctx);
    if (st < 0) return st;
    P->wlo = P->basis.omega1;
    if (dyn && (st = modal_mass(P, zeta, ctx)) < 0) return st;
    const double *Mp = P->basis.Mp, *Wm = P->basis.Wm;
    for (int i = 0; i < np; i++) {
      const double *ws = tpjb_bearing_pad_deformation(bg, i);
      const double *pi = tpjb_pad_pressure(tpjb_system_pad(B->S, i));
      double *q = P->qs[i];
      for (int k = 0; k < nm; k++) q[k] = 0.0;
      for (int m = 0; m < nc; m++)
        for (int k = 0; k < nm; k++) q[k] += Mp[k + nm * m] * (pi[m] - P->p_amb);
      double *wf = P->wf + (size_t)nc * i;
      for (int m = 0; m < nc; m++) {
        double v = ws ? ws[m] : 0.0;
        for (int k = 0; k < nm; k++) v -= Wm[k + nm * m] * q[k];
        wf[m] = v;
      }
      /* the z indices pad i couples: the journal's (and pedestal's) and
       * its own coordinates */
      P->nzc[i] = 0;
      for (int v = 0; v < n; v++) {
        const int pv = B->map.dof[v].pad;
        if (pv >= 0 && pv != i) continue;
        for (int a = 0; a < B->nc[v]; a++) {
          const int zi = B->loc[B->ca[v][a]];
          if (!couples(P, i, zi)) P->zc[i][P->nzc[i]++] = zi;
        }
      }
      for (int a = 1; a < P->nzc[i]; a++) /* ascending */
        for (int e = a; e > 0 && P->zc[i][e - 1] > P->zc[i][e]; e--) {
          const int t = P->zc[i][e];
          P->zc[i][e] = P->zc[i][e - 1];
          P->zc[i][e - 1] = t;
        }
    }
    P->q0 = tr->ne; /* offset for now, 2 m + na added below */
    tr->ne += P->nst;
    any = 1;
  }
  for (int b = 0; any && b < tr->nb; b++)
    if (tr->b[b].pe) tr->b[b].pe->q0 += 2 * tr->m + tr->na;
  return TPJB_SUCCESS;
}

void tpjb__tr_pe_destroy(tpjb_transient *tr) {
  tpjb_ctx *ctx = tr->actx;
  for (int b = 0; b < TR_MAX_BEARINGS; b++) {
    struct tr_pe *P = tr->b[b].pe;
    if (!P) continue;
    /* the pads as the static solution left them */
    for (int i = 0; i < P->np; i++) {
      tpjb_pad *pd = tpjb_system_pad(tr->b[b].S, i);
      tpjb_pad_set_deformation_rate(pd, NULL);
      tpjb_pad_set_deformation(pd, tpjb_bearing_pad_deformation(P->bg, i));
    }
    tpjb_solid_pressure_basis_free(&P->basis, ctx);
    tpjb_free(ctx, P->wd);
    tpjb_free(ctx, P->start);
    tpjb_free(ctx, P->last);
    tpjb_free(ctx, P->qps);
    tpjb_free(ctx, P->Aqqd);
    tpjb_free(ctx, P->Afqd);
    tpjb_free(ctx, P->wf);
    tpjb_free(ctx, P->w);
    tpjb_free(ctx, P->dp);
    tpjb_free(ctx, P->g);
    tpjb_free(ctx, P->Aqx);
    tpjb_free(ctx, P->Aqv);
    tpjb_free(ctx, P->Aqq);
    tpjb_free(ctx, P->Afq);
    tpjb_free(ctx, P->Fq);
    tpjb_free(ctx, P->Fqd);
    tpjb_free(ctx, P->Aqe);
    tpjb_free(ctx, P);
    tr->b[b].pe = NULL;
  }
}

/* the bearing and pad of state row r (>= 2 m + na), its mode */
static const struct tr_pe *owner(const tpjb_transient *tr, int r, int *bo,
                                 int *pad, int *mode) {
  for (int b = 0; b < tr->nb; b++) {
    const struct tr_pe *P = tr->b[b].pe;
    if (!P || r < P->q0 || r >= P->q0 + P->nst) continue;
    const int k = (r - P->q0) % P->nq; /* q_i or u_i */
    *bo = b;
    *pad = k / P->nm;
    *mode = k % P->nm;
    return P;
  }
  return NULL;
}

int tpjb__tr_pe_nnz(const tpjb_transient *tr) {
  int k = 0;
  for (int c = 0; c < tr->N; c++) k += tpjb__tr_pe_rows(tr, c, NULL);
  return k;
}

int tpjb__tr_pe_rows(const tpjb_transient *tr, int col, sunindextype *rows) {
  if (!tr->ne) return 0;
  const int m = tr->m, qs = 2 * m + tr->na;
  int k = 0;
  if (col < 2 * m) { /* z or w column: the q rows of the pads coupling it */
    const int zi = col < m ? col : col - m;
    for (int b = 0; b < tr->nb; b++) {
      const struct tr_pe *P = tr->b[b].pe;
      if (!P) continue;
      for (int i = 0; i < P->np; i++)
        if (couples(P, i, zi)) /* the rows with the film (u's with dyn) */
          for (int j = 0; j < P->nm; j++) {
            if (rows) rows[k] = P->q0 + (P->dyn ? P->nq : 0) + i * P->nm + j;
            k++;
          }
    }
    return k;
  }
  if (col < qs) { /* a plant's column: a groove pressure's (T18d) */
    for (int b = 0; b < tr->nb; b++) {
      const struct tr_pe *P = tr->b[b].pe;
      int ng = 0, g0 = 0;
      const int *up = P ? tpjb__tr_plant_upstream(tr, b, &ng, &g0) : NULL;
      if (!up || col < g0 || col >= g0 + ng) continue;
      /* the film rows of its leading pad g and of the pad up[g]
       * discharging into it, ascending */
      const int g = col - g0;
      int pads[2] = {g, up[g]}, np = up[g] != g ? 2 : 1;
      if (np == 2 && pads[1] < pads[0]) pads[0] = up[g], pads[1] = g;
      for (int a = 0; a < np; a++)
        for (int e = 0; e < P->nm; e++) {
          if (rows) rows[k] = P->q0 + (P->dyn ? P->nq : 0) + pads[a] * P->nm + e;
          k++;
        }
    }
    return k;
  }
  int b, i, j;
  const struct tr_pe *P = owner(tr, col, &b, &i, &j);
  if (!P) return 0;
  for (int a = 0; a < P->nzc[i]; a++) { /* the forces, then q_i's rows */
    if (rows) rows[k] = m + P->zc[i][a];
    k++;
  }
  { /* the plant's groove rows the pad's edge flows enter (supply.md §6) */
    int ng = 0, g0 = 0;
    const int *up = tpjb__tr_plant_upstream(tr, b, &ng, &g0);
    for (int g = 0; up && g < ng; g++)
      if (g == i || up[g] == i) {
        if (rows) rows[k] = g0 + g;
        k++;
      }
  }
  if (P->dyn) { /* q_i,j's row (q' - u), then u_i's rows */
    if (rows) rows[k] = P->q0 + i * P->nm + j;
    k++;
  }
  for (int e = 0; e < P->nm; e++) {
    if (rows) rows[k] = P->q0 + (P->dyn ? P->nq : 0) + i * P->nm + e;
    k++;
  }
  return k;
}

void tpjb__tr_pe_id(const tpjb_transient *tr, double *id) {
  /* differential: the face's squeeze makes the rows depend on q' */
  for (int r = 0; r < tr->ne; r++) id[r] = 1.0;
}

void tpjb__tr_pe_start(const tpjb_transient *tr, double *q, double *atol) {
  const int qs = 2 * tr->m + tr->na;
  for (int b = 0; b < tr->nb; b++) {
    struct tr_pe *P = tr->b[b].pe;
    if (!P) continue;
    P->qp = NULL; /* the faces at rest until a residual sets their rates */
    for (int i = 0; i < P->np; i++)
      for (int k = 0; k < P->nm; k++) {
        const int r = P->q0 - qs + i * P->nm + k;
        if (!atol) { /* the static q, u = 0; or the given start */
          q[r] = P->given ? P->start[i * P->nm + k] : P->qs[i][k];
          if (P->dyn) q[r + P->nq] = P->given ? P->start[P->nq + i * P->nm + k] : 0.0;
          continue;
        }
        /* the q that moves the face by the clearance C_b; u: that q's
         * rate at the basis' lowest natural frequency */
        double wmax = 0.0;
        for (int c = 0; c < P->nc; c++)
          wmax = fmax(wmax, fabs(P->basis.Wm[k + P->nm * c]));
        atol[r] = tr->p.atol * tr->b[b].scale_x / (wmax > 0.0 ? wmax : 1.0);
        if (P->dyn) atol[r + P->nq] = atol[r] * P->wlo;
      }
  }
}

void tpjb__tr_pe_apply(tpjb_transient *tr, int b, const double *y, double W) {
  struct tr_pe *P = tr->b[b].pe;
  if (!P) return;
  const tr_bearing *B = &tr->b[b];
  const double dg = P->gc * (W * W - P->W0 * P->W0);
  const int nm = P->nm, nc = P->nc;
  for (int i = 0; i < P->np; i++) {
    const double *q = y + P->q0 + i * nm, *wf = P->wf + (size_t)nc * i;
    for (int c = 0; c < nc; c++) {
      const double *wm = P->basis.Wm + (size_t)nm * c;
      double v = wf[c] - dg;
      for (int k = 0; k < nm; k++) v += wm[k] * q[k];
      P->w[c] = v;
    }
    tpjb_pad_set_deformation(tpjb_system_pad(B->S, i), P->w);
    double *wd = P->wd + (size_t)nc * i; /* its rate Wm^T q' (dyn: u) */
    const double *qp = P->dyn ? y + P->q0 + P->nq + i * nm
                              : P->qp ? P->qp + i * nm : NULL;
    for (int c = 0; c < nc; c++) {
      const double *wm = P->basis.Wm + (size_t)nm * c;
      double v = 0.0;
      for (int k = 0; qp && k < nm; k++) v += wm[k] * qp[k];
      wd[c] = v;
    }
  }
}

/* the states at a sample (the checkpoint's) */
static void keep_last(tpjb_transient *tr, const double *y) {
  for (int b = 0; b < tr->nb; b++) {
    struct tr_pe *P = tr->b[b].pe;
    if (P) memcpy(P->last, y + P->q0, sizeof(double) * (size_t)P->nst);
  }
}

void tpjb__tr_pe_sample(tpjb_transient *tr, double t, N_Vector yv) {
  keep_last(tr, N_VGetArrayPointer(yv));
  if (yv == tr->y) {
    tpjb__tr_pe_rates(tr, N_VGetArrayPointer(tr->yp));
    return;
  }
  /* between steps: IDA's interpolated y' (into yv, then y again) */
  int ok = IDAGetDky(tr->ida, t, 1, yv) == IDA_SUCCESS;
  const double *d = N_VGetArrayPointer(yv);
  for (int b = 0; b < tr->nb; b++) {
    struct tr_pe *P = tr->b[b].pe;
    if (!P) continue;
    for (int k = 0; k < P->nq; k++) P->qps[k] = ok ? d[P->q0 + k] : 0.0;
    P->qp = P->qps;
  }
  IDAGetDky(tr->ida, t, 0, yv);
}

void tpjb__tr_pe_rates(tpjb_transient *tr, const double *yp) {
  for (int b = 0; b < tr->nb; b++)
    if (tr->b[b].pe) tr->b[b].pe->qp = yp ? yp + tr->b[b].pe->q0 : NULL;
}

/* acc_k = -sum_c Mp[k, c] dp_c */
static void project(const struct tr_pe *P, const double *dp, double *acc,
                    int stride) {
  for (int k = 0; k < P->nm; k++) acc[k * stride] = 0.0;
  for (int c = 0; c < P->nc; c++) {
    const double *mp = P->basis.Mp + (size_t)P->nm * c;
    for (int k = 0; k < P->nm; k++) acc[k * stride] -= mp[k] * dp[c];
  }
}

/* pad i's coupling with the plant at its evaluation with derivatives:
 * the edge flows' response to each mode's q_j (the face moved by Wm_j and
 * the pressure's response) and q_j' (the pressure's response to the
 * squeeze rho Wm_j), and the film rows' response to the edge pressures
 * -Mp dp/dp_edge (one more right-hand side each on the film's factor) */
static int plant_derivs(struct tr_pe *P, tpjb_pad *pd,
                        const tpjb_pad_conditions *cond, int i, tpjb_ctx *ctx) {
  const int nm = P->nm, nc = P->nc;
  double fl[3];
  for (int j = 0; j < nm; j++) {
    for (int c = 0; c < nc; c++) P->g[c] = P->basis.Wm[j + nm * c];
    int st = tpjb_pad_film_sensitivity(pd, cond, P->g, NULL, P->dp, NULL, ctx);
    if (st < 0) return st;
    if ((st = tpjb_pad_flow_response(pd, cond, -1, P->g, P->dp, 0.0, 0.0, fl,
                                     ctx)) < 0)
      return st;
    P->Fq[2 * (i * nm + j)] = fl[0];
    P->Fq[2 * (i * nm + j) + 1] = fl[1];
    st = tpjb_pad_film_sensitivity(pd, cond, NULL, P->g, P->dp, NULL, ctx);
    if (st < 0) return st;
    if ((st = tpjb_pad_flow_response(pd, cond, -1, NULL, P->dp, 0.0, 0.0, fl,
                                     ctx)) < 0)
      return st;
    P->Fqd[2 * (i * nm + j)] = fl[0];
    P->Fqd[2 * (i * nm + j) + 1] = fl[1];
  }
  for (int e = 0; e < 2; e++) {
    int st = tpjb_pad_edge_sensitivity(pd, e == 0, e == 1, P->dp, NULL, ctx);
    if (st < 0) return st;
    project(P, P->dp, P->Aqe + (size_t)nm * (2 * i + e), 1);
  }
  return TPJB_SUCCESS;
}

int tpjb__tr_pe_derivs(tpjb_transient *tr, int b, tpjb_ctx *ctx) {
  struct tr_pe *P = tr->b[b].pe;
  if (!P) return 0;
  tr_bearing *B = &tr->b[b];
  const tpjb_pad_conditions *cond = tpjb_system_conditions(B->S);
  const int n = B->map.n, nm = P->nm, nc = P->nc;
  for (int i = 0; i < P->np; i++) {
    tpjb_pad *pd = tpjb_system_pad(B->S, i);
    double *Aqx = P->Aqx + (size_t)nm * n * i, *Aqv = P->Aqv + (size_t)nm * n * i;
    double *Aqq = P->Aqq + (size_t)nm * nm * i, *Afq = P->Afq + (size_t)n * nm * i;
    double *Aqqd = P->Aqqd + (size_t)nm * nm * i;
    double *Afqd = P->Afqd + (size_t)n * nm * i;
    for (int v = 0; v < n; v++) {
      const int pv = B->map.dof[v].pad, l = B->map.dof[v].kind;
      if (pv >= 0 && pv != i) {
        for (int k = 0; k < nm; k++) Aqx[k + nm * v] = Aqv[k + nm * v] = 0.0;
        continue;
      }
      /* the pad's own sensitivities of its evaluation with derivatives:
       * dp/dq_l and, through the squeeze of dh/dq_l, dp/dqdot_l */
      const double *dpx = tpjb_pad_pressure_sensitivity(pd, l);
      const double *dpv = tpjb_pad_pressure_rate_sensitivity(pd, l);
      if (!dpx || !dpv)
        return TPJB_ERROR(ctx, TPJB_ERR_INTERNAL,
                          "transient: pad %d has no pressure sensitivity to %s",
                          i + 1, B->map.dof[v].name);
      project(P, dpx, Aqx + nm * v, 1);
      project(P, dpv, Aqv + nm * v, 1);
    }
    for (int j = 0; j < nm; j++) { /* a change of q_j: w by Wm_j */
      for (int c = 0; c < nc; c++) P->g[c] = P->basis.Wm[j + nm * c];
      double dQ[TPJB_Q_COUNT];
      int st = tpjb_pad_film_sensitivity(pd, cond, P->g, NULL, P->dp, dQ, ctx);
      if (st < 0) return st;
      project(P, P->dp, Aqq + nm * j, 1);
      Aqq[j + nm * j] += 1.0;
      for (int v = 0; v < n; v++) {
        const int pv = B->map.dof[v].pad;
        Afq[v + n * j] = (pv < 0 || pv == i) ? dQ[B->map.dof[v].kind] : 0.0;
      }
      /* a change of q_j': the face's squeeze rho Wm_j */
      st = tpjb_pad_film_sensitivity(pd, cond, NULL, P->g, P->dp, dQ, ctx);
      if (st < 0) return st;
      project(P, P->dp, Aqqd + nm * j, 1);
      for (int v = 0; v < n; v++) {
        const int pv = B->map.dof[v].pad;
        Afqd[v + n * j] = (pv < 0 || pv == i) ? dQ[B->map.dof[v].kind] : 0.0;
      }
    }
    if (B->plant) { /* the coupling with the plant (supply.md §6) */
      int st = plant_derivs(P, pd, cond, i, ctx);
      if (st < 0) return st;
      const double f = tpjb__tr_plant_oil_factor(tr, b, i);
      for (int k = 0; k < 2 * nm; k++) {
        P->Fq[2 * i * nm + k] *= f;
        P->Fqd[2 * i * nm + k] *= f;
      }
    }
    if (P->vacuum) { /* the rows do not see the film */
      if (P->Aqe) memset(P->Aqe + (size_t)2 * nm * i, 0, sizeof(double) * 2 * (size_t)nm);
      memset(Aqx, 0, sizeof(double) * (size_t)nm * n);
      memset(Aqv, 0, sizeof(double) * (size_t)nm * n);
      memset(Aqqd, 0, sizeof(double) * (size_t)nm * nm);
      for (int k = 0; k < nm * nm; k++) Aqq[k] = k % (nm + 1) == 0 ? 1.0 : 0.0;
    }
  }
  return TPJB_SUCCESS;
}

/* pad i's rows r = q - Mp (p - p_amb) at its last evaluation (T18a) */
static void pad_rows(const struct tr_pe *P, const tr_bearing *B, int i,
                     const double *q, double *r) {
  const double *p = tpjb_pad_pressure(tpjb_system_pad(B->S, i));
  const int nm = P->nm;
  for (int k = 0; k < nm; k++) r[k] = q[k];
  if (P->vacuum) { /* the static film's load, held */
    for (int k = 0; k < nm; k++) r[k] -= P->qs[i][k];
    return;
  }
  for (int c = 0; c < P->nc; c++) {
    const double *mp = P->basis.Mp + (size_t)nm * c, pc = p[c] - P->p_amb;
    for (int k = 0; k < nm; k++) r[k] -= mp[k] * pc;
  }
}

void tpjb__tr_pe_residual(tpjb_transient *tr, const double *y, double *r) {
  for (int b = 0; b < tr->nb; b++) {
    const struct tr_pe *P = tr->b[b].pe;
    if (!P) continue;
    const tr_bearing *B = &tr->b[b];
    const int nm = P->nm, nq = P->nq;
    for (int i = 0; i < P->np; i++) {
      const double *q = y + P->q0 + i * nm;
      if (!P->dyn) {
        pad_rows(P, B, i, q, r + P->q0 + i * nm);
        continue;
      }
      /* T18c: q' - u, and Mq u' + Cq u + q - Mp (p - p_amb) */
      const double *u = q + nq;
      const double *qd = P->qp ? P->qp + i * nm : NULL;
      const double *ud = P->qp ? P->qp + nq + i * nm : NULL;
      double *rq = r + P->q0 + i * nm, *ru = rq + nq;
      for (int k = 0; k < nm; k++) rq[k] = (qd ? qd[k] : 0.0) - u[k];
      pad_rows(P, B, i, q, ru);
      for (int j = 0; j < nm; j++) {
        const double a = ud ? ud[j] : 0.0, v = u[j];
        for (int k = 0; k < nm; k++)
          ru[k] += P->Mq[k + nm * j] * a + P->Cq[k + nm * j] * v;
      }
    }
  }
}

/* the position of (row, col) in Ax (the row is in the pattern) */
static double *entry(const tpjb_transient *tr, double *Ax, int row, int col) {
  for (sunindextype k = tr->Jcp[col]; k < tr->Jcp[col + 1]; k++)
    if (tr->Jri[k] == row) return Ax + k;
  return NULL;
}

void tpjb__tr_pe_jacobian(tpjb_transient *tr, double cj, double *Ax) {
  const int m = tr->m;
  for (int b = 0; b < tr->nb; b++) {
    const struct tr_pe *P = tr->b[b].pe;
    if (!P) continue;
    const tr_bearing *B = &tr->b[b];
    const int n = B->map.n, nm = P->nm;
    for (int i = 0; i < P->np; i++) {
      const double *Aqx = P->Aqx + (size_t)nm * n * i;
      const double *Aqv = P->Aqv + (size_t)nm * n * i;
      const double *Aqq = P->Aqq + (size_t)nm * nm * i;
      const double *Afq = P->Afq + (size_t)n * nm * i;
      const double *Aqqd = P->Aqqd + (size_t)nm * nm * i;
      const double *Afqd = P->Afqd + (size_t)n * nm * i;
      const int r0 = P->q0 + i * nm;
      const int f0 = r0 + (P->dyn ? P->nq : 0); /* the rows with the film */
      /* q rows against z and w: coordinate v = sum cc z[loc] */
      for (int v = 0; v < n; v++)
        for (int a = 0; a < B->nc[v]; a++) {
          const int zi = B->loc[B->ca[v][a]];
          const double cc = B->cc[v][a];
          if (!couples(P, i, zi)) continue;
          for (int k = 0; k < nm; k++) {
            double *ex = entry(tr, Ax, f0 + k, zi);
            double *ev = entry(tr, Ax, f0 + k, m + zi);
            if (ex) *ex += cc * Aqx[k + nm * v];
            if (ev) *ev += cc * Aqv[k + nm * v];
          }
        }
      int ng = 0, g0 = 0;
      const int *up = P->Fq ? tpjb__tr_plant_upstream(tr, b, &ng, &g0) : NULL;
      for (int g = 0; up && g < ng; g++) { /* the plant (supply.md §6) */
        const int lead = g == i, trail = up[g] == i;
        if (!lead && !trail) continue;
        /* the film rows on groove g's pressure: -Mp dp/dp_g */
        for (int k = 0; k < nm; k++) {
          double *e = entry(tr, Ax, f0 + k, g0 + g);
          if (!e) continue;
          if (lead) *e += P->Aqe[nm * (2 * i) + k];
          if (trail) *e += P->Aqe[nm * (2 * i + 1) + k];
        }
        /* groove g's row (+ D_g = lead of pad g - trail of pad up[g]) on
         * the pad's q (the face) and q' (its squeeze; u with dynamic) */
        for (int j = 0; j < nm; j++) {
          const double *fq = P->Fq + 2 * (i * nm + j);
          const double *fd = P->Fqd + 2 * (i * nm + j);
          const double dq = (lead ? fq[0] : 0.0) - (trail ? fq[1] : 0.0);
          const double dd = (lead ? fd[0] : 0.0) - (trail ? fd[1] : 0.0);
          double *e = entry(tr, Ax, g0 + g, r0 + j);
          if (e) *e += P->dyn ? dq : dq + cj * dd;
          if (P->dyn && (e = entry(tr, Ax, g0 + g, r0 + P->nq + j))) *e += dd;
        }
      }
      for (int j = 0; j < nm; j++) {
        if (P->dyn) { /* T18c: q_j and u_j = q_j' columns */
          const int cq = r0 + j, cu = r0 + P->nq + j;
          double *e = entry(tr, Ax, r0 + j, cq);
          if (e) *e = cj;
          if ((e = entry(tr, Ax, r0 + j, cu))) *e = -1.0;
          for (int k = 0; k < nm; k++) {
            if ((e = entry(tr, Ax, f0 + k, cq))) *e = Aqq[k + nm * j];
            if ((e = entry(tr, Ax, f0 + k, cu)))
              *e = cj * P->Mq[k + nm * j] + P->Cq[k + nm * j] + Aqqd[k + nm * j];
          }
          for (int v = 0; v < n; v++)
            for (int a = 0; a < B->nc[v]; a++) {
              const int fr = m + B->loc[B->ca[v][a]];
              if ((e = entry(tr, Ax, fr, cq))) *e -= B->cc[v][a] * Afq[v + n * j];
              if ((e = entry(tr, Ax, fr, cu))) *e -= B->cc[v][a] * Afqd[v + n * j];
            }
          continue;
        }
        const int col = r0 + j;
        for (int k = 0; k < nm; k++) {
          double *e = entry(tr, Ax, r0 + k, col);
          if (e) *e = Aqq[k + nm * j] + cj * Aqqd[k + nm * j];
        }
        /* the force rows: g = ... - sum cc F */
        for (int v = 0; v < n; v++) {
          const double d = Afq[v + n * j] + cj * Afqd[v + n * j];
          if (d == 0.0) continue;
          for (int a = 0; a < B->nc[v]; a++) {
            double *e = entry(tr, Ax, m + B->loc[B->ca[v][a]], col);
            if (e) *e -= B->cc[v][a] * d;
          }
        }
      }
    }
  }
}

int tpjb__tr_pe_newton(tpjb_transient *tr, double *y, double *dmax,
                       tpjb_ctx *ctx) {
  const double *at = N_VGetArrayPointer(tr->atol);
  *dmax = 0.0;
  for (int b = 0; b < tr->nb; b++) {
    const struct tr_pe *P = tr->b[b].pe;
    if (!P) continue;
    const int nm = P->nm;
    for (int i = 0; i < P->np; i++) {
      double *q = y + P->q0 + i * nm;
      double r[PE_MAX_MODES], Am[PE_MAX_MODES * PE_MAX_MODES];
      pad_rows(P, &tr->b[b], i, q, r);
      memcpy(Am, P->Aqq + (size_t)nm * nm * i, sizeof(double) * (size_t)nm * nm);
      if (tpjb__dense_solve(nm, Am, nm, r) != 0)
        return TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                          "transient: pad %d's elastic rows are singular", i + 1);
      for (int k = 0; k < nm; k++) {
        q[k] -= r[k];
        /* in units of the q that moves the face by the clearance */
        *dmax = fmax(*dmax, fabs(r[k]) * tr->p.atol / at[P->q0 + i * nm + k]);
      }
    }
  }
  return TPJB_SUCCESS;
}

int tpjb__tr_pe_given(const tpjb_transient *tr) {
  for (int b = 0; b < tr->nb; b++)
    if (tr->b[b].pe && tr->b[b].pe->given) return 1;
  return 0;
}

int tpjb_transient_n_pad_states(const tpjb_transient *tr) {
  return tr ? tr->ne : 0;
}

void tpjb_transient_pad_states(const tpjb_transient *tr, double *a) {
  if (!tr || !a) return;
  for (int b = 0, o = 0; b < tr->nb; b++) {
    const struct tr_pe *P = tr->b[b].pe;
    if (!P) continue;
    memcpy(a + o, P->last, sizeof(double) * (size_t)P->nst);
    o += P->nst;
  }
}

void tpjb_transient_set_pad_start(tpjb_transient *tr, const double *a) {
  if (!tr) return;
  for (int b = 0, o = 0; b < tr->nb; b++) {
    struct tr_pe *P = tr->b[b].pe;
    if (!P) continue;
    P->given = a != NULL;
    if (a) memcpy(P->start, a + o, sizeof(double) * (size_t)P->nst);
    o += P->nst;
  }
}

void tpjb__tr_pe_vacuum(tpjb_transient *tr) {
  for (int b = 0; b < tr->nb; b++)
    if (tr->b[b].pe) tr->b[b].pe->vacuum = 1;
}

int tpjb__tr_pe_basis(const tpjb_transient *tr, int b,
                      const tpjb_solid_pressure_basis **basis,
                      const double **Mq, const double **Cq) {
  const struct tr_pe *P = b >= 0 && b < tr->nb ? tr->b[b].pe : NULL;
  if (!P) return 0;
  *basis = &P->basis;
  *Mq = P->Mq;
  *Cq = P->Cq;
  return P->nm;
}
