/* The bearings' supply plants as states of the transient's DAE
 * (docs/theory/supply.md §6): per bearing with operating.supply.plant its
 * groove pressures (and line flows, header pressure) after z and w in y,
 * their rows the plant's residual (supply.h, S3-S4) with the films' edge
 * flows; the films see the groove pressures as their edge values.
 *
 * Groove i is ahead of pad i (its leading edge) and receives the trailing
 * outflow of the pad prev[i] upstream of it (supply.md §1). The coupling's
 * Jacobian blocks: the plant's own dF/da and dF/da' (exact, supply.h), the
 * films' demand D_i = Q_draw,i - Q_hot,i and forces against the groove
 * pressures, and D against the bearing's coordinates and rates, from the
 * films' sensitivities at the evaluation of each film Jacobian (the
 * Reynolds solution is affine in the edge pressures for a fixed cavitated
 * set: one more right-hand side per edge on its factor; the edge flows are
 * linear in p and the face coefficients), by forward differences of the
 * films where no sensitivity exists (JFO). Kept with the bearing's dF/dx
 * when IDA's Jacobian is reused (T16). The films' volumetric flows are
 * turned into oil at the supply density (THD, TEHD), as the static
 * solve's. Elastic pads (T18): their coupling blocks, and those rows of the
 * groove columns, are pad_elastic.c's.
 * Work arrays allocated at create. */
#include <math.h>
#include <string.h>

#include "tpjb/pad.h"
#include "transient_impl.h"

#define G TPJB_SUPPLY_MAX_GROOVES
#define NS TPJB_SUPPLY_MAX_STATE
#define ND TPJB_SYSTEM_MAX_DOFS

typedef struct tr_plant {
  tpjb_supply_plant_params p; /* copied */
  int n, na, a0;               /* grooves (the pads), states, offset in a */
  int prev[G];                 /* pad discharging into groove i */
  double steady[NS];           /* a at the static solve's steady state */
  double start[NS], scale[NS]; /* a at the next run's start, tolerance scales */
  double pg[G];                /* groove pressures applied last */
  double a[NS];                /* the plant's states applied last */
  double lead0[G], trail0[G];  /* the pads' edge pressures found at create,
                                  restored at destroy (the system is
                                  borrowed) */
  double ap[NS];               /* a' at the sample (have_rate) */
  int have_rate;
  int nls, ls[TR_MAX_LOCAL];   /* the bearing's z indices, ascending */
  /* the coupling's derivatives at the last film Jacobian (column major) */
  double dFdp[ND * G];         /* the bearing's F_k against p_j: [k + nmap j] */
  double dDdp[G * G];          /* D_i against p_j: [i + n j] */
  double dDdx[G * ND], dDdv[G * ND]; /* D_i against x_k, v_k: [i + n k] */
  /* each pad's pressure response to its leading and trailing edge
   * pressures at the last film Jacobian (cells: [nc (2 pad + edge)]), valid
   * when exact (the Reynolds condition's sensitivities; else the
   * differences above) */
  double *dpe;
  int nc, exact;
  int fd;                      /* differences wanted (verification) */
  long fd_evals;               /* film evaluations of the differences */
  /* work */
  double Fw[ND], xw[ND], vw[ND];
  double R[NS], Jx[NS * NS], Jd[NS * NS];
  tpjb_pad_eval *evw;          /* n */
} tr_plant;

static double wrap2pi(double a) {
  a = fmod(a, 2.0 * TPJB_PI);
  return a < 0 ? a + 2.0 * TPJB_PI : a;
}

/* prev[i]: the pad whose trailing edge is nearest upstream of pad i's
 * leading edge (supply.md §1, as the static solve's) */
static void upstream_of(const tpjb_system *S, int n, int *prev) {
  const int dir = tpjb_system_direction(S);
  for (int i = 0; i < n; i++) {
    const tpjb_pad_params *pi = tpjb_pad_params_of(tpjb_system_pad(S, i));
    double best = INFINITY;
    prev[i] = i;
    for (int j = 0; j < n; j++) {
      if (j == i && n > 1) continue;
      const tpjb_pad_params *pj = tpjb_pad_params_of(tpjb_system_pad(S, j));
      const double trail = pj->theta_lead + dir * pj->arc;
      const double gap = wrap2pi(dir * (pi->theta_lead - trail));
      if (gap < best) best = gap, prev[i] = j;
    }
  }
}

/* pad i's volumetric flows as oil at the supply density (the static
 * solve's leading_edge_oil, trailing_edge_oil, supply.md §3): the films'
 * flows are volumes at their mean density (THD, TEHD), mass flows over
 * the supply density here; 1 under HD (one density) */
static double oil_factor(const tpjb_system *S, const tr_plant *P, int i) {
  const double rv = tpjb_pad_flow_density(tpjb_system_pad(S, i));
  return rv > 0.0 && P->p.rho > 0.0 ? rv / P->p.rho : 1.0;
}

/* the films' net demand of each groove from pad evaluations ev */
static void demand(const tpjb_system *S, const tr_plant *P,
                   const tpjb_pad_eval *ev, double *D, double *draw,
                   double *hot) {
  for (int i = 0; i < P->n; i++) {
    const int u = P->prev[i];
    const double dr = ev[i].flow_lead * oil_factor(S, P, i);
    const double ho = ev[u].flow_trail * oil_factor(S, P, u);
    if (D) D[i] = dr - ho;
    if (draw) draw[i] = dr;
    if (hot) hot[i] = ho;
  }
}

/* the pads' edge pressures from the groove pressures pg */
static void set_edges(tpjb_system *S, const tr_plant *P, const double *pg) {
  double lead[G], trail[G];
  for (int i = 0; i < P->n; i++) {
    const tpjb_pad_params *pp = tpjb_pad_params_of(tpjb_system_pad(S, i));
    lead[i] = pp->p_lead;
    trail[i] = pp->p_trail;
  }
  for (int i = 0; i < P->n; i++) lead[i] = pg[i], trail[P->prev[i]] = pg[i];
  for (int i = 0; i < P->n; i++)
    tpjb_pad_set_edge_pressures(tpjb_system_pad(S, i), lead[i], trail[i]);
}

int tpjb__tr_plant_create(tpjb_transient *tr, const tr_model *md,
                          tpjb_ctx *ctx) {
  tr->na = 0;
  for (int b = 0; b < md->nb; b++) {
    const tpjb_supply_plant_params *pl = md->plant[b];
    tr_bearing *B = &tr->b[b];
    B->plant = NULL;
    if (!pl || !pl->enabled) continue;
    const int n = tpjb_system_n_pads(B->S);
    if (n < 1 || n > G || n > TPJB_MAX_PADS)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "transient: bearing %d: the supply plant needs 1 to "
                        "%d pads (grooves), got %d", b + 1, G, n);
    int st = tpjb_supply_plant_check(pl, ctx);
    if (st < 0) return st;
    tr_plant *P = tpjb_calloc(ctx, 1, sizeof *P);
    if (!P) return TPJB_ERR_NOMEM;
    B->plant = P;
    P->evw = tpjb_calloc(ctx, (size_t)n, sizeof(tpjb_pad_eval));
    if (!P->evw) return TPJB_ERR_NOMEM;
    for (int i = 0; i < n; i++) {
      int fnx = 0, fnz = 0;
      tpjb_film_size(tpjb_pad_film(tpjb_system_pad(B->S, i)), &fnx, &fnz);
      if (fnx * fnz > P->nc) P->nc = fnx * fnz;
    }
    P->dpe = tpjb_calloc(ctx, (size_t)2 * n * (size_t)P->nc, sizeof(double));
    if (!P->dpe) return TPJB_ERR_NOMEM;
    P->p = *pl;
    P->n = n;
    P->na = tpjb_supply_plant_size(pl, n);
    P->a0 = tr->na;
    tr->na += P->na;
    upstream_of(B->S, n, P->prev);
    for (int i = 0; i < n; i++) {
      const tpjb_pad_params *pp = tpjb_pad_params_of(tpjb_system_pad(B->S, i));
      P->lead0[i] = pp->p_lead;
      P->trail0[i] = pp->p_trail;
    }
    /* the start: the pads' edge pressures (the static solve's plant) */
    const int ih = tpjb_supply_plant_header_index(pl, n);
    const double ph = pl->header_pressure;
    double qs = 1e-9;
    for (int i = 0; i < n; i++) {
      const double pg = tpjb_pad_params_of(tpjb_system_pad(B->S, i))->p_lead;
      P->start[i] = P->pg[i] = P->a[i] = pg;
      const double Q = tpjb_supply_feed_flow(pl, ph - pg, NULL);
      const int il = tpjb_supply_plant_line_index(pl, n, i);
      if (il >= 0) P->start[il] = Q;
      qs = fmax(qs, fabs(Q));
    }
    if (ih >= 0) P->start[ih] = ph;
    memcpy(P->steady, P->start, sizeof P->steady);
    const double ps = fmax(fabs(ph), 1e5);
    for (int k = 0; k < P->na; k++) P->scale[k] = ps;
    for (int i = 0; i < n; i++) {
      const int il = tpjb_supply_plant_line_index(pl, n, i);
      if (il >= 0) P->scale[il] = qs;
    }
    /* the bearing's z indices, ascending */
    P->nls = B->nl;
    memcpy(P->ls, B->loc, sizeof(int) * (size_t)B->nl);
    for (int a = 1; a < P->nls; a++)
      for (int c = a; c > 0 && P->ls[c - 1] > P->ls[c]; c--) {
        const int t = P->ls[c];
        P->ls[c] = P->ls[c - 1];
        P->ls[c - 1] = t;
      }
  }
  return TPJB_SUCCESS;
}

void tpjb__tr_plant_destroy(tpjb_transient *tr) {
  for (int b = 0; b < TR_MAX_BEARINGS; b++) {
    tr_plant *P = tr->b[b].plant;
    if (!P) continue;
    for (int i = 0; i < P->n; i++)
      tpjb_pad_set_edge_pressures(tpjb_system_pad(tr->b[b].S, i), P->lead0[i],
                                  P->trail0[i]);
    tpjb_free(tr->actx, P->evw);
    tpjb_free(tr->actx, P->dpe);
    tpjb_free(tr->actx, P);
    tr->b[b].plant = NULL;
  }
}

int tpjb__tr_plant_nnz(const tpjb_transient *tr) {
  int nnz = 0;
  for (int b = 0; b < tr->nb; b++) {
    const tr_plant *P = tr->b[b].plant;
    if (!P) continue;
    nnz += 3 * P->nls * P->n + P->na * P->na;
  }
  return nnz;
}

int tpjb__tr_plant_rows(const tpjb_transient *tr, int col, sunindextype *rows) {
  const int m = tr->m;
  int q = 0;
  if (col < 2 * m) { /* z or w: the groove rows of the plants it enters */
    const int c = col < m ? col : col - m;
    for (int b = 0; b < tr->nb; b++) {
      const tr_plant *P = tr->b[b].plant;
      if (!P) continue;
      int in = 0;
      for (int a = 0; a < P->nls; a++) in |= P->ls[a] == c;
      if (!in) continue;
      for (int i = 0; i < P->n; i++, q++)
        if (rows) rows[q] = 2 * m + P->a0 + i;
    }
    return q;
  }
  for (int b = 0; b < tr->nb; b++) {
    const tr_plant *P = tr->b[b].plant;
    if (!P) continue;
    const int k = col - 2 * m - P->a0;
    if (k < 0 || k >= P->na) continue;
    if (k < P->n) /* a groove pressure: the bearing's force rows */
      for (int a = 0; a < P->nls; a++, q++)
        if (rows) rows[q] = m + P->ls[a];
    for (int r = 0; r < P->na; r++, q++)
      if (rows) rows[q] = 2 * m + P->a0 + r;
  }
  return q;
}

void tpjb__tr_plant_id(const tpjb_transient *tr, double *id) {
  for (int b = 0; b < tr->nb; b++) {
    const tr_plant *P = tr->b[b].plant;
    if (!P) continue;
    for (int k = 0; k < P->na; k++) id[P->a0 + k] = 1.0;
    const int ih = tpjb_supply_plant_header_index(&P->p, P->n);
    if (ih >= 0 && !(P->p.header_volume > 0.0)) id[P->a0 + ih] = 0.0;
  }
}

void tpjb__tr_plant_start(const tpjb_transient *tr, double *a, double *atol) {
  for (int b = 0; b < tr->nb; b++) {
    const tr_plant *P = tr->b[b].plant;
    if (!P) continue;
    for (int k = 0; k < P->na; k++) {
      if (a) a[P->a0 + k] = P->start[k];
      if (atol) atol[P->a0 + k] = tr->p.atol * P->scale[k];
    }
  }
}

void tpjb__tr_plant_apply(tpjb_transient *tr, int b, const double *a) {
  tr_bearing *B = &tr->b[b];
  tr_plant *P = B->plant;
  if (!P) return;
  for (int k = 0; k < P->na; k++) P->a[k] = a[P->a0 + k];
  for (int i = 0; i < P->n; i++) P->pg[i] = P->a[i];
  set_edges(B->S, P, P->pg);
}

/* pad k's flow changes fl (lead, trail) into the demands' column col
 * (D_i = lead of pad i - trail of pad prev[i]) */
static void add_flows(const tpjb_system *S, const tr_plant *P, int k,
                      const double *fl, double *col) {
  const double f = oil_factor(S, P, k);
  col[k] += f * fl[0];
  for (int i = 0; i < P->n; i++)
    if (P->prev[i] == k) col[i] -= f * fl[1];
}

/* The coupling's derivatives from the films' sensitivities at the
 * evaluation with derivatives just made: the flows are linear in p and in
 * the face coefficients, the pressure affine in the edge pressures (one
 * more right-hand side per edge on the Reynolds factor). Returns 1 when a
 * sensitivity is missing (JFO, or a coordinate without its pressure
 * sensitivity): the differences are used instead. */
static int exact_derivs(tpjb_transient *tr, tr_bearing *B, tr_plant *P,
                        tpjb_ctx *ctx) {
  const int n = P->n, nm = B->map.n;
  const tpjb_pad_conditions *cond = tpjb_system_conditions(B->S);
  if (cond->cavitation == TPJB_PAD_CAVITATION_JFO) return 1;
  for (int k = 0; k < n; k++) {
    const tpjb_pad *pd = tpjb_system_pad(B->S, k);
    for (int v = 0; v < nm; v++) {
      const int pv = B->map.dof[v].pad, l = B->map.dof[v].kind;
      if (pv >= 0 && pv != k) continue;
      if (!tpjb_pad_pressure_sensitivity(pd, l) ||
          !tpjb_pad_pressure_rate_sensitivity(pd, l))
        return 1;
    }
  }
  memset(P->dDdx, 0, sizeof(double) * (size_t)n * nm);
  memset(P->dDdv, 0, sizeof(double) * (size_t)n * nm);
  memset(P->dDdp, 0, sizeof(double) * (size_t)n * n);
  memset(P->dFdp, 0, sizeof(double) * (size_t)nm * n);
  for (int k = 0; k < n; k++) {
    tpjb_pad *pd = tpjb_system_pad(B->S, k);
    double fl[3];
    int st;
    /* the coordinates (the thickness and the pressure's response) and the
     * rates (the pressure's response only) */
    for (int v = 0; v < nm; v++) {
      const int pv = B->map.dof[v].pad, l = B->map.dof[v].kind;
      if (pv >= 0 && pv != k) continue;
      st = tpjb_pad_flow_response(pd, cond, l, NULL,
                                  tpjb_pad_pressure_sensitivity(pd, l), 0.0,
                                  0.0, fl, ctx);
      if (st < 0) return st;
      add_flows(B->S, P, k, fl, P->dDdx + (size_t)n * v);
      st = tpjb_pad_flow_response(pd, cond, -1, NULL,
                                  tpjb_pad_pressure_rate_sensitivity(pd, l),
                                  0.0, 0.0, fl, ctx);
      if (st < 0) return st;
      add_flows(B->S, P, k, fl, P->dDdv + (size_t)n * v);
    }
    /* the edges: the leading one is groove k, the trailing one every
     * groove j with prev[j] = k */
    for (int e = 0; e < 2; e++) {
      double dQ[TPJB_Q_COUNT];
      double *dp = P->dpe + (size_t)P->nc * (2 * k + e);
      st = tpjb_pad_edge_sensitivity(pd, e == 0, e == 1, dp, dQ, ctx);
      if (st < 0) return st;
      st = tpjb_pad_flow_response(pd, cond, -1, NULL, dp, e == 0, e == 1, fl,
                                  ctx);
      if (st < 0) return st;
      for (int j = 0; j < n; j++) {
        if (e == 0 ? j != k : P->prev[j] != k) continue;
        add_flows(B->S, P, k, fl, P->dDdp + (size_t)n * j);
        for (int v = 0; v < nm; v++) {
          const int pv = B->map.dof[v].pad;
          if (pv < 0 || pv == k) P->dFdp[v + nm * j] += dQ[B->map.dof[v].kind];
        }
      }
    }
  }
  return 0;
}

int tpjb__tr_plant_derivs(tpjb_transient *tr, int b, double t, tpjb_ctx *ctx) {
  tr_bearing *B = &tr->b[b];
  tr_plant *P = B->plant;
  if (!P) return TPJB_SUCCESS;
  const int n = P->n, nm = B->map.n;
  if (!P->fd) {
    const int ex = exact_derivs(tr, B, P, ctx);
    if (ex < 0) return ex;
    P->exact = ex == 0;
    if (P->exact) return TPJB_SUCCESS;
  } else {
    P->exact = 0;
  }
  double D0[G], D[G];
  demand(B->S, P, B->ev, D0, NULL, NULL);
  const double eps = 1.4901161193847656e-08; /* sqrt(DBL_EPSILON) */
  const double W = fabs(tpjb_system_conditions(B->S)->omega);
  memcpy(P->xw, B->xs, sizeof(double) * (size_t)nm);
  memcpy(P->vw, B->vs, sizeof(double) * (size_t)nm);
  /* the coordinates and the rates */
  for (int k = 0; k < 2 * nm; k++) {
    const int kk = k % nm, rate = k >= nm;
    double *z = rate ? P->vw : P->xw;
    const double s = B->map.dof[kk].x_scale * (rate ? fmax(W, 1.0) : 1.0);
    const double h = eps * fmax(s, fabs(z[kk]));
    const double z0 = z[kk];
    z[kk] = z0 + h;
    const double hh = z[kk] - z0;
    int st = tpjb_system_residual(B->S, &B->map, P->xw, P->vw, t, P->Fw, NULL,
                                  NULL, P->evw, ctx);
    z[kk] = z0;
    if (st < 0) return st;
    demand(B->S, P, P->evw, D, NULL, NULL);
    double *dst = rate ? P->dDdv : P->dDdx;
    for (int i = 0; i < n; i++) dst[i + n * kk] = (D[i] - D0[i]) / hh;
  }
  /* the groove pressures: affine for a fixed cavitated set */
  const double hp = 1e-4 * fmax(fabs(P->p.header_pressure), 1e5);
  double pw[G];
  memcpy(pw, P->pg, sizeof(double) * (size_t)n);
  for (int j = 0; j < n; j++) {
    pw[j] = P->pg[j] + hp;
    set_edges(B->S, P, pw);
    int st = tpjb_system_residual(B->S, &B->map, B->xs, B->vs, t, P->Fw, NULL,
                                  NULL, P->evw, ctx);
    pw[j] = P->pg[j];
    set_edges(B->S, P, pw);
    if (st < 0) return st;
    demand(B->S, P, P->evw, D, NULL, NULL);
    for (int i = 0; i < n; i++) P->dDdp[i + n * j] = (D[i] - D0[i]) / hp;
    for (int k = 0; k < nm; k++)
      P->dFdp[k + nm * j] = (P->Fw[k] - B->F[k]) / hp;
  }
  tr->residuals += 2 * nm + n;
  P->fd_evals += 2 * nm + n;
  if (B->pe) { /* the pads' fields of the base state again (T18 rows) */
    int st = tpjb_system_residual(B->S, &B->map, B->xs, B->vs, t, P->Fw, NULL,
                                  NULL, P->evw, ctx);
    if (st < 0) return st;
    tr->residuals++;
  }
  return TPJB_SUCCESS;
}

int tpjb__tr_plant_residual(tpjb_transient *tr, double t, const double *y,
                            const double *yp, double *r) {
  const int m = tr->m;
  for (int b = 0; b < tr->nb; b++) {
    tr_bearing *B = &tr->b[b];
    tr_plant *P = B->plant;
    if (!P) continue;
    double draw[G], hot[G];
    demand(B->S, P, B->ev, NULL, draw, hot);
    const int o = 2 * m + P->a0;
    int st = tpjb_supply_plant_residual(&P->p, P->n, t, y + o, yp + o, draw,
                                        hot, r + o, NULL, NULL, tr->ctx);
    if (st < 0) return st;
  }
  return 0;
}

/* the position of (row, col) in the pattern; -1 if absent */
static sunindextype at(const tpjb_transient *tr, int row, int col) {
  for (sunindextype k = tr->Jcp[col]; k < tr->Jcp[col + 1]; k++)
    if (tr->Jri[k] == row) return k;
  return -1;
}

int tpjb__tr_plant_jacobian(tpjb_transient *tr, double t, double cj,
                            const double *y, double *Ax) {
  const int m = tr->m;
  for (int b = 0; b < tr->nb; b++) {
    tr_bearing *B = &tr->b[b];
    tr_plant *P = B->plant;
    if (!P) continue;
    const int n = P->n, na = P->na, nm = B->map.n, o = 2 * m + P->a0;
    double draw[G], hot[G];
    demand(B->S, P, B->ev, NULL, draw, hot);
    int st = tpjb_supply_plant_residual(&P->p, n, t, y + o, NULL, draw, hot,
                                        P->R, P->Jx, P->Jd, tr->ctx);
    if (st < 0) return st;
    /* the plant's block, with the films' dD/dp on the groove rows
     * (R_i = ... + D_i) */
    for (int c = 0; c < na; c++)
      for (int r = 0; r < na; r++) {
        double v = P->Jx[r + na * c] + cj * P->Jd[r + na * c];
        if (r < n && c < n) v += P->dDdp[r + n * c];
        const sunindextype k = at(tr, o + r, o + c);
        if (k >= 0) Ax[k] = v;
      }
    /* the films' forces on the groove pressures: the force rows are
     * G = ... - F (T6), bearing coordinate i = sum cc z[loc] */
    for (int j = 0; j < n; j++)
      for (int i = 0; i < nm; i++) {
        const double d = P->dFdp[i + nm * j];
        if (d == 0.0) continue;
        for (int a = 0; a < B->nc[i]; a++) {
          const sunindextype k = at(tr, m + B->loc[B->ca[i][a]], o + j);
          if (k >= 0) Ax[k] -= B->cc[i][a] * d;
        }
      }
    /* the groove rows on the coordinates and rates (dG/dw + 0 cj: the
     * films' rates are w) */
    for (int i = 0; i < n; i++)
      for (int kk = 0; kk < nm; kk++) {
        const double dx = P->dDdx[i + n * kk], dv = P->dDdv[i + n * kk];
        for (int e = 0; e < B->nc[kk]; e++) {
          const int zc = B->loc[B->ca[kk][e]];
          const double cc = B->cc[kk][e];
          const sunindextype kz = at(tr, o + i, zc), kw = at(tr, o + i, m + zc);
          if (kz >= 0) Ax[kz] += cc * dx;
          if (kw >= 0) Ax[kw] += cc * dv;
        }
      }
  }
  return 0;
}

void tpjb__tr_plant_sample(tpjb_transient *tr, const double *ap) {
  for (int b = 0; b < tr->nb; b++) {
    tr_plant *P = tr->b[b].plant;
    if (!P) continue;
    P->have_rate = ap != NULL;
    for (int k = 0; k < P->na; k++) P->ap[k] = ap ? ap[P->a0 + k] : NAN;
  }
}

int tpjb_transient_n_plant_states(const tpjb_transient *tr) {
  return tr ? tr->na : 0;
}

int tpjb_transient_n_grooves(const tpjb_transient *tr, int b) {
  if (!tr || b < 0 || b >= tr->nb || !tr->b[b].plant) return 0;
  return tr->b[b].plant->n;
}

void tpjb_transient_plant_states(const tpjb_transient *tr, double *a) {
  if (!tr || !a) return;
  for (int b = 0; b < tr->nb; b++) {
    const tr_plant *P = tr->b[b].plant;
    if (P) memcpy(a + P->a0, P->a, sizeof(double) * (size_t)P->na);
  }
}

void tpjb_transient_set_plant_start(tpjb_transient *tr, const double *a) {
  if (!tr) return;
  for (int b = 0; b < tr->nb; b++) {
    tr_plant *P = tr->b[b].plant;
    if (!P) continue;
    for (int k = 0; k < P->na; k++)
      P->start[k] = a ? a[P->a0 + k] : P->steady[k];
  }
}

int tpjb_transient_supply(const tpjb_transient *tr, int b,
                          tpjb_supply_plant_state *st) {
  if (!tr || !st || b < 0 || b >= tr->nb || !tr->b[b].plant)
    return TPJB_ERR_INPUT;
  const tr_bearing *B = &tr->b[b];
  const tr_plant *P = B->plant;
  const tpjb_supply_plant_params *pl = &P->p;
  const int n = P->n;
  memset(st, 0, sizeof *st);
  st->n = n;
  for (int i = 0; i < n; i++) st->upstream[i] = P->prev[i];
  const int ih = tpjb_supply_plant_header_index(pl, n);
  /* the states at the last evaluation */
  st->header_pressure = ih >= 0 ? P->a[ih] : pl->header_pressure;
  double draw[G], hot[G];
  demand(B->S, P, B->ev, NULL, draw, hot);
  const double C = pl->groove_volume / pl->bulk_modulus;
  for (int i = 0; i < n; i++) {
    const double pg = P->pg[i];
    st->groove_pressure[i] = pg;
    st->draw[i] = draw[i];
    st->hot[i] = hot[i];
    st->drain[i] = tpjb_supply_drain_flow(pl, pg, NULL);
    const int il = tpjb_supply_plant_line_index(pl, n, i);
    st->feed[i] = il >= 0 ? P->a[il]
                          : tpjb_supply_feed_flow(pl, st->header_pressure - pg,
                                                  NULL);
    st->storage[i] = C * P->ap[i];
    st->total_feed += st->feed[i];
    const double net =
        st->feed[i] - st->drain[i] + st->hot[i] - st->draw[i] - st->storage[i];
    st->balance = fmax(st->balance, fabs(net));
    st->starved[i] =
        st->feed[i] + fmax(st->hot[i], 0.0) < st->draw[i] * (1.0 - 1e-12);
  }
  st->converged = 1;
  st->transient = 1;
  return TPJB_SUCCESS;
}

void tpjb_transient_set_plant_differences(tpjb_transient *tr, int on) {
  if (!tr) return;
  for (int b = 0; b < tr->nb; b++)
    if (tr->b[b].plant) tr->b[b].plant->fd = on != 0;
}

const int *tpjb__tr_plant_upstream(const tpjb_transient *tr, int b, int *n,
                                   int *y0) {
  const tr_plant *P = b >= 0 && b < tr->nb ? tr->b[b].plant : NULL;
  if (!P) return NULL;
  *n = P->n;
  *y0 = 2 * tr->m + P->a0;
  return P->prev;
}

double tpjb__tr_plant_oil_factor(const tpjb_transient *tr, int b, int pad) {
  const tr_plant *P = b >= 0 && b < tr->nb ? tr->b[b].plant : NULL;
  return P ? oil_factor(tr->b[b].S, P, pad) : 1.0;
}
