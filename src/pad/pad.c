/* tpjb pad: one pad's film evaluated at a state.  overview.md §1, §3, §6.
 *
 * Generalized forces by virtual work: Q_k = int p dh/dq_k dA (pressure
 * does work p dh when the walls move apart), so the journal force, the
 * tilt and pitch moments and the radial pivot force are one formula, and
 * their derivatives are dQ_k/dq_l = int (dp/dq_l) g_k dA with dp/dq_l from
 * the Reynolds sensitivity (the basis g_k does not depend on q). */
#include "tpjb/pad.h"

#include <math.h>
#include <string.h>

#include "../energy/energy_kernels.h" /* the film coefficients */
#include "tpjb/turbulence.h"

struct tpjb_pad {
  tpjb_ctx *ctx;
  tpjb_pad_params pp;
  double inlet_fill; /* JFO fill fraction at the leading edge (1: flooded) */
  double inlet_film; /* JFO starved inlet: its oil film thickness, m (0: off) */
  double *lead_flux; /* nz, that inlet's Couette flux per row, kg/(m s) */
  tpjb_film *film;
  tpjb_reynolds *rey;
  int nx, nz, ncell, nfx, nfz;
  double R, L, dA;
  double *hc, *hx, *hz; /* thickness at cells, x-faces, z-faces */
  double *rate;         /* dh/dt at cells */
  double *kx, *kz, *cx, *s; /* Reynolds coefficients of the last evaluation */
  int has_rate;             /* the last evaluation had rates (s = d(rho h)/dt) */
  double *dkx, *dkz, *dcx, *ds, *dp; /* sensitivity work */
  double *qz;           /* z-face mass flux per width (side flows) */
  double *qx;           /* x-face mass flux per width (energy) */
  double *sx, *fill;    /* fill fractions of x-faces and cells (film.h) */
  const tpjb_energy_props *props; /* THD film properties, NULL = HD */
  double *wc, *wx, *wz; /* TEHD: added film thickness at cells, faces */
  int has_w;
  const double *wdot;   /* borrowed: the added thickness's rate, m/s per
                           cell (tpjb_pad_set_deformation_rate), NULL none */
  /* Newton prediction of the next cavitated set: pressure and its
   * sensitivities at the last Jacobian evaluation */
  double *p_base, *dpcol, *p_pred; /* nc, TPJB_Q_COUNT nc, nc */
  unsigned jac_mask;
  /* dp/dqdot_l of the last evaluation with TPJB_PAD_DAMPING (TPJB_Q_COUNT
   * nc) for l in damp_mask; turb_on: that evaluation's turbulence factors
   * engaged (tgx .. tdz set) */
  double *dpdcol;
  unsigned damp_mask;
  int turb_on;
  int half;             /* half grid of a z-symmetric case (film.h) */
  double p_cav_base;
  int jfo;              /* the last evaluation solved JFO (reynolds.md §7) */
  /* fill-fraction history of a transient (JFO, reynolds.md §7.9) */
  double *mh;           /* nc, rho h of the last evaluation, kg/m^2 */
  double *th_old, *mh_old; /* nc, theta and rho h at t_old */
  double *sth, *sco;    /* nc, the sources s_theta, s_const of an
                           evaluation (kg/(m^2 s)) */
  double t_old;         /* s, time of the history */
  int have_old;         /* a history is kept */
  double t_next;        /* s, time of the next evaluation ... */
  int timed;            /* ... when set (one evaluation) */
  int last_ok;          /* the last evaluation succeeded */
  /* turbulence (turbulence.md): flow factors gx, gz and their logarithmic
   * derivatives Re dg/dRe on the faces of the last evaluation */
  double *tgx, *tdx, *tgz, *tdz; /* nfx, nfx, nfz, nfz */
};

/* Defaults of a pad (everything geometric must still be set). */
void tpjb_pad_params_default(tpjb_pad_params *p) {
  if (!p) return;
  memset(p, 0, sizeof *p);
  p->arc = 0.0; /* must be set */
  p->theta_lead = 0.0;
  p->offset = 0.5;
  p->Cp = 0.0; /* must be set */
  p->preload = 0.0;
  p->theta_preload = NAN; /* toward the pivot / lobe centre */
  p->thickness = 0.0;     /* 0: lever R + C_p */
  p->mass = 0.0;          /* from geometry and density */
  p->density = 7850.0;    /* steel */
  tpjb_pivot_params_default(&p->pivot);
  p->tilt_free = 1;
  p->pitch_free = 0;
  p->p_lead = 0.0;
  p->p_trail = 0.0;
  p->jfo_dt_min = 1e-12; /* s: far below any film time scale */
}

void tpjb_pad_destroy(tpjb_pad **p) {
  if (!p || !*p) return;
  tpjb_pad *P = *p;
  tpjb_film_destroy(&P->film);
  tpjb_reynolds_destroy(&P->rey);
  double *arrays[] = {P->hc,  P->hx,     P->hz,    P->rate, P->kx, P->kz,
                      P->cx, P->s,
                      P->dkx, P->dkz,    P->dcx,   P->ds,
                      P->dp,  P->p_base,  P->dpcol, P->dpdcol,
                      P->p_pred, P->qz, P->qx, P->sx, P->fill, P->wc, P->wx, P->wz,
                      P->mh, P->th_old, P->mh_old, P->sth, P->sco,
                      P->tgx, P->tdx, P->tgz, P->tdz, P->lead_flux};
  for (size_t k = 0; k < sizeof arrays / sizeof *arrays; k++)
    tpjb_free(P->ctx, arrays[k]);
  tpjb_free(P->ctx, P);
  *p = NULL;
}

int tpjb_pad_create(const tpjb_pad_params *pp, double R, double L,
                    int direction, int periodic, int nx, int nz,
                    tpjb_ctx *ctx, tpjb_pad **out) {
  return tpjb_pad_create_half(pp, R, L, direction, periodic, nx, nz, 0, ctx,
                              out);
}

int tpjb_pad_create_half(const tpjb_pad_params *pp, double R, double L,
                         int direction, int periodic, int nx, int nz,
                         int half, tpjb_ctx *ctx, tpjb_pad **out) {
  int st;
  if (!pp || !out) return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "pad: NULL argument");
  *out = NULL;
  tpjb_pad *P = tpjb_calloc(ctx, 1, sizeof *P);
  if (P) P->inlet_fill = 1.0;
  if (!P) return TPJB_ERR_NOMEM;
  P->ctx = ctx;
  P->pp = *pp;
  P->R = R;
  P->L = L;
  P->nx = nx;
  P->nz = nz;
  tpjb_film_geometry g;
  g.R = R;
  g.L = L;
  g.theta_lead = pp->theta_lead;
  g.arc = pp->arc;
  g.direction = direction;
  g.theta_pivot = pp->theta_lead + direction * pp->offset * pp->arc;
  g.Cp = pp->Cp;
  g.preload_offset = pp->preload * pp->Cp;
  g.theta_preload = isnan(pp->theta_preload) ? g.theta_pivot : pp->theta_preload;
  g.R_pivot = R + pp->Cp + pp->thickness;
  P->half = half ? 1 : 0;
  st = tpjb_film_create_half(&g, nx, nz, P->half, ctx, &P->film);
  if (st) goto fail;
  tpjb_reynolds_grid rg = {nx, nz, R * pp->arc, P->half ? 0.5 * L : L,
                           periodic};
  st = tpjb_reynolds_create(&rg, ctx, &P->rey);
  if (st) goto fail;
  tpjb_reynolds_set_symmetric_z0(P->rey, P->half);
  P->ncell = nx * nz;
  P->nfx = (nx + 1) * nz;
  P->nfz = nx * (nz + 1);
  P->dA = tpjb_film_dx(P->film) * tpjb_film_dz(P->film);
  size_t nc = (size_t)P->ncell, nfx = (size_t)P->nfx, nfz = (size_t)P->nfz;
  P->hc = tpjb_malloc(ctx, sizeof(double) * nc);
  P->hx = tpjb_malloc(ctx, sizeof(double) * nfx);
  P->hz = tpjb_malloc(ctx, sizeof(double) * nfz);
  P->rate = tpjb_calloc(ctx, nc, sizeof(double));
  P->kx = tpjb_calloc(ctx, nfx, sizeof(double));
  P->kz = tpjb_calloc(ctx, nfz, sizeof(double));
  P->cx = tpjb_calloc(ctx, nfx, sizeof(double));
  P->s = tpjb_calloc(ctx, nc, sizeof(double));
  P->dkx = tpjb_malloc(ctx, sizeof(double) * nfx);
  P->dkz = tpjb_malloc(ctx, sizeof(double) * nfz);
  P->dcx = tpjb_malloc(ctx, sizeof(double) * nfx);
  P->ds = tpjb_malloc(ctx, sizeof(double) * nc);
  P->dp = tpjb_malloc(ctx, sizeof(double) * nc);
  P->p_base = tpjb_malloc(ctx, sizeof(double) * nc);
  P->dpcol = tpjb_malloc(ctx, sizeof(double) * nc * TPJB_Q_COUNT);
  P->dpdcol = tpjb_malloc(ctx, sizeof(double) * nc * TPJB_Q_COUNT);
  P->p_pred = tpjb_malloc(ctx, sizeof(double) * nc);
  P->qz = tpjb_malloc(ctx, sizeof(double) * nfz);
  P->qx = tpjb_malloc(ctx, sizeof(double) * nfx);
  P->sx = tpjb_malloc(ctx, sizeof(double) * nfx);
  P->fill = tpjb_malloc(ctx, sizeof(double) * nc);
  P->wc = tpjb_calloc(ctx, nc, sizeof(double));
  P->wx = tpjb_calloc(ctx, nfx, sizeof(double));
  P->wz = tpjb_calloc(ctx, nfz, sizeof(double));
  P->mh = tpjb_calloc(ctx, nc, sizeof(double));
  P->th_old = tpjb_calloc(ctx, nc, sizeof(double));
  P->mh_old = tpjb_calloc(ctx, nc, sizeof(double));
  P->sth = tpjb_calloc(ctx, nc, sizeof(double));
  P->sco = tpjb_calloc(ctx, nc, sizeof(double));
  P->tgx = tpjb_malloc(ctx, sizeof(double) * nfx);
  P->tdx = tpjb_malloc(ctx, sizeof(double) * nfx);
  P->tgz = tpjb_malloc(ctx, sizeof(double) * nfz);
  P->tdz = tpjb_malloc(ctx, sizeof(double) * nfz);
  P->lead_flux = tpjb_calloc(ctx, (size_t)nz, sizeof(double));
  if (!P->lead_flux || !P->mh || !P->th_old || !P->mh_old || !P->sth || !P->sco || !P->tgx ||
      !P->tdx || !P->tgz || !P->tdz) {
    st = TPJB_ERR_NOMEM;
    goto fail;
  }
  if (!P->hc || !P->hx || !P->hz || !P->rate || !P->kx || !P->kz ||
      !P->cx || !P->s || !P->dkx || !P->dkz ||
      !P->dcx || !P->ds || !P->dp || !P->p_base || !P->dpcol || !P->dpdcol ||
      !P->p_pred || !P->qz || !P->qx || !P->sx || !P->fill || !P->wc || !P->wx || !P->wz) {
    st = TPJB_ERR_NOMEM;
    goto fail;
  }
  *out = P;
  return TPJB_SUCCESS;
fail:
  tpjb_pad_destroy(&P);
  return st;
}

const tpjb_pad_params *tpjb_pad_params_of(const tpjb_pad *p) { return &p->pp; }
void tpjb_pad_set_edge_pressures(tpjb_pad *p, double p_lead, double p_trail) {
  p->pp.p_lead = p_lead;
  p->pp.p_trail = p_trail;
}
void tpjb_pad_set_inlet_fill(tpjb_pad *p, double theta_lead) {
  p->inlet_fill = theta_lead >= 0.0 && theta_lead <= 1.0 ? theta_lead : 1.0;
}
double tpjb_pad_inlet_fill(const tpjb_pad *p) { return p->inlet_fill; }
void tpjb_pad_set_inlet_film(tpjb_pad *p, double h) {
  p->inlet_film = h > 0.0 && isfinite(h) ? h : 0.0;
}
double tpjb_pad_inlet_film(const tpjb_pad *p) { return p->inlet_film; }
const tpjb_film *tpjb_pad_film(const tpjb_pad *p) { return p->film; }
const double *tpjb_pad_fill_fraction(const tpjb_pad *p) { return p->fill; }
const double *tpjb_pad_pressure(const tpjb_pad *p) {
  return tpjb_reynolds_pressure(p->rey);
}
const double *tpjb_pad_thickness(const tpjb_pad *p) { return p->hc; }
const tpjb_reynolds_stats *tpjb_pad_reynolds_stats(const tpjb_pad *p) {
  return tpjb_reynolds_stats_of(p->rey);
}
const double *tpjb_pad_couette(const tpjb_pad *p) { return p->cx; }
const unsigned char *tpjb_pad_cavitated(const tpjb_pad *p) {
  return tpjb_reynolds_cavitated(p->rey);
}
const unsigned char *tpjb_pad_pinned(const tpjb_pad *p) {
  return tpjb_reynolds_pinned(p->rey);
}
void tpjb_pad_predict_pressure(tpjb_pad *p, const double *p_pred,
                               double p_cav) {
  tpjb_reynolds_predict(p->rey, p_pred, p_cav);
}
int tpjb_pad_pin_cavitated(tpjb_pad *p, int cell, tpjb_ctx *ctx) {
  return tpjb_reynolds_pin_cavitated(p->rey, cell, ctx);
}
int tpjb_pad_freeze_cavitation(tpjb_pad *p, tpjb_ctx *ctx) {
  return tpjb_reynolds_freeze_set(p->rey, ctx);
}
void tpjb_pad_unpin_all(tpjb_pad *p) { tpjb_reynolds_unpin_all(p->rey); }

/* x-face m = i + (nx + 1) j and z-face m = i + nx j values of a cell field,
 * the interpolation of tpjb_pad_set_deformation */
static double xface_of(const tpjb_pad *P, const double *w, int i, int j,
                       int periodic) {
  const int nx = P->nx;
  int l = i - 1, r = i;
  if (periodic) {
    if (l < 0) l = nx - 1;
    if (r >= nx) r = 0;
  }
  const double a = l >= 0 ? w[l + nx * j] : w[r + nx * j];
  const double b = r < nx ? w[r + nx * j] : w[l + nx * j];
  return 0.5 * (a + b);
}

static double zface_of(const tpjb_pad *P, const double *w, int i, int j) {
  const int nx = P->nx, nz = P->nz;
  const int sj = j - 1 >= 0 ? j - 1 : j, nj = j < nz ? j : j - 1;
  return 0.5 * (w[i + nx * sj] + w[i + nx * nj]);
}

/* The Reynolds coefficients' response dkx, dkz, dcx to a film thickness
 * change gx, gz on the faces (temperature field frozen; turb: the
 * evaluation's turbulence factors engaged). gx, gz may be dkx, dkz. */
static void thickness_coefficients(tpjb_pad *P, const tpjb_pad_conditions *cond,
                                   int turb, const double *gx,
                                   const double *gz) {
  const tpjb_energy_props *pr = P->props;
  const double U = cond->omega * P->R;
  const double kfac = cond->rho / (12.0 * cond->mu), cfac = 0.5 * cond->rho * U;
  for (int m = 0; m < P->nfx; m++) {
    const double h = P->hx[m], g = gx[m];
    const double kf = pr ? pr->rhox[m] * pr->a2x[m] : kfac;
    const double cf = pr ? pr->rhox[m] * U * pr->bx[m] : cfac;
    P->dkx[m] = tpjb__film_poiseuille_dh(kf, h) * g; /* d(rho a2 h^3)/dh g */
    if (turb) /* d(rho a2 h^3 g(Re))/dh, Re ~ h: rho a2 h^2 (3 g + Re g') */
      P->dkx[m] = (tpjb__film_poiseuille_dh(kf, h) * P->tgx[m] +
                   kf * h * h * P->tdx[m]) * g;
    P->dcx[m] = cf * g; /* d(rho U b h)/dh g */
  }
  for (int m = 0; m < P->nfz; m++) {
    const double h = P->hz[m], g = gz[m];
    const double kf = pr ? pr->rhoz[m] * pr->a2z[m] : kfac;
    P->dkz[m] = tpjb__film_poiseuille_dh(kf, h) * g;
    if (turb)
      P->dkz[m] = (tpjb__film_poiseuille_dh(kf, h) * P->tgz[m] +
                   kf * h * h * P->tdz[m]) * g;
  }
}

/* the squeeze source rho g (cells; a thickness rate g) into out */
static void squeeze_source(const tpjb_pad *P, double rho, const double *g,
                           double *out) {
  const tpjb_energy_props *pr = P->props;
  for (int m = 0; m < P->ncell; m++) out[m] = (pr ? pr->rhoc[m] : rho) * g[m];
}

void tpjb_pad_set_deformation(tpjb_pad *P, const double *w) {
  const int nx = P->nx, nz = P->nz;
  if (!w) {
    P->has_w = 0;
    return;
  }
  const int periodic = tpjb_reynolds_grid_of(P->rey)->periodic_x;
  memcpy(P->wc, w, sizeof(double) * (size_t)P->ncell);
  for (int j = 0; j < nz; j++) /* x-faces: mean of the two cells */
    for (int i = 0; i <= nx; i++)
      P->wx[i + (nx + 1) * j] = xface_of(P, w, i, j, periodic);
  for (int j = 0; j <= nz; j++) /* z-faces */
    for (int i = 0; i < nx; i++) P->wz[i + nx * j] = zface_of(P, w, i, j);
  P->has_w = 1;
}

void tpjb_pad_set_deformation_rate(tpjb_pad *P, const double *wdot) {
  P->wdot = wdot;
}

void tpjb_pad_set_props(tpjb_pad *p, const tpjb_energy_props *props) {
  p->props = props;
}

void tpjb_pad_flow(tpjb_pad *P, tpjb_energy_flow *fl) {
  tpjb_reynolds_face_fluxes(P->rey, P->qx, P->qz);
  fl->hc = P->hc;
  fl->hx = P->hx;
  fl->hz = P->hz;
  fl->qx = P->qx;
  fl->qz = P->qz;
  fl->cavitated = tpjb_reynolds_cavitated(P->rey);
  fl->p = tpjb_reynolds_pressure(P->rey);
  fl->fill = P->jfo ? P->fill : NULL; /* JFO: the solved theta */
  fl->fill_x = P->jfo ? P->sx : NULL;
  fl->squeeze = P->has_rate ? P->s : NULL; /* d(rho h)/dt of the evaluation */
}

void tpjb_pad_set_time(tpjb_pad *p, double t) {
  p->t_next = t;
  p->timed = 1;
}

int tpjb_pad_commit(tpjb_pad *P, double t, tpjb_ctx *ctx) {
  if (!P->last_ok)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "pad: commit at t = %g s needs a successful "
                      "evaluation (none, or the last one failed)",
                      t);
  if (!isfinite(t))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "pad: commit time %g s", t);
  if (!P->jfo) { /* the Reynolds condition has no fill-fraction state */
    P->have_old = 0;
    return TPJB_SUCCESS;
  }
  const size_t nb = sizeof(double) * (size_t)P->ncell;
  memcpy(P->th_old, P->fill, nb);
  memcpy(P->mh_old, P->mh, nb);
  P->t_old = t;
  P->have_old = 1;
  return TPJB_SUCCESS;
}

double tpjb_pad_commit_time(const tpjb_pad *p) {
  return p->have_old ? p->t_old : NAN;
}

void tpjb_pad_forget(tpjb_pad *p) { p->have_old = 0; }

int tpjb_pad_history(const tpjb_pad *p, double *t_old,
                     const double **theta_old, const double **rho_h_old) {
  if (!p->have_old) return 0;
  if (t_old) *t_old = p->t_old;
  if (theta_old) *theta_old = p->th_old;
  if (rho_h_old) *rho_h_old = p->mh_old;
  return 1;
}

int tpjb_pad_set_history(tpjb_pad *P, double t_old, const double *theta_old,
                         const double *rho_h_old, tpjb_ctx *ctx) {
  if (!theta_old || !rho_h_old || !isfinite(t_old))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "pad: history needs theta_old, rho_h_old and a finite "
                      "time (t_old = %g s)",
                      t_old);
  for (int m = 0; m < P->ncell; m++)
    if (!(theta_old[m] >= 0.0 && theta_old[m] <= 1.0) ||
        !(rho_h_old[m] > 0.0 && isfinite(rho_h_old[m])))
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "pad: history at cell (i, j) = (%d, %d): theta_old "
                        "= %g must be in [0, 1], rho_h_old = %g kg/m^2 "
                        "positive",
                        m % P->nx, m / P->nx, theta_old[m], rho_h_old[m]);
  const size_t nb = sizeof(double) * (size_t)P->ncell;
  memcpy(P->th_old, theta_old, nb);
  memcpy(P->mh_old, rho_h_old, nb);
  P->t_old = t_old;
  P->have_old = 1;
  return TPJB_SUCCESS;
}

int tpjb_pad_set_reynolds_params(tpjb_pad *p, const tpjb_reynolds_params *rp,
                                 tpjb_ctx *ctx) {
  return tpjb_reynolds_set_params(p->rey, rp, ctx);
}

const tpjb_reynolds_params *tpjb_pad_reynolds_params(const tpjb_pad *p) {
  return tpjb_reynolds_params_of(p->rey);
}

void tpjb_pad_reset(tpjb_pad *p) {
  tpjb_reynolds_reset(p->rey);
  p->jac_mask = p->damp_mask = 0;
}

void tpjb_pad_predict(tpjb_pad *P, const double *dq) {
  if (!P->jac_mask) return;
  const int nc = P->ncell;
  memcpy(P->p_pred, P->p_base, sizeof(double) * (size_t)nc);
  for (int l = 0; l < TPJB_Q_COUNT; l++) {
    if (!(P->jac_mask & (1u << l)) || dq[l] == 0.0) continue;
    const double *d = P->dpcol + (size_t)l * nc;
    for (int m = 0; m < nc; m++) P->p_pred[m] += d[m] * dq[l]; /* p + dp/dq dq */
  }
  tpjb_reynolds_predict(P->rey, P->p_pred, P->p_cav_base);
}

static double mean(const double *a, int n) {
  double s = 0.0;
  for (int m = 0; m < n; m++) s += a[m];
  return s / n;
}

/* Smallest value of a and its index. */
static int argmin(const double *a, int n) {
  int k = 0;
  for (int m = 1; m < n; m++)
    if (a[m] < a[k]) k = m;
  return k;
}

/* On a half grid the even quantities double and the odd ones (moments
 * about the mid-plane: AX, AY, PITCH) vanish by symmetry. */
static void symmetrize(const tpjb_pad *P, double Q[TPJB_Q_COUNT]) {
  if (!P->half) return;
  for (int k = 0; k < TPJB_Q_COUNT; k++)
    Q[k] = (k == TPJB_Q_AX || k == TPJB_Q_AY || k == TPJB_Q_PITCH) ? 0.0
                                                                     : 2.0 * Q[k];
}

/* Q_k += sum_c v_c g_k(c) dA for all k. */
static void integrate_basis(const tpjb_film *f, const double *v, int n,
                            double dA, double Q[TPJB_Q_COUNT]) {
  for (int k = 0; k < TPJB_Q_COUNT; k++) {
    const double *g = tpjb_film_basis(f, TPJB_AT_CELLS, k);
    double s = 0.0;
    for (int m = 0; m < n; m++) s += v[m] * g[m];
    Q[k] = s * dA;
  }
}

/* the generalized forces Q_k = int v g_k dA of a cell field v */
static void generalized(const tpjb_pad *P, const double *v,
                        double Q[TPJB_Q_COUNT]) {
  integrate_basis(P->film, v, P->ncell, P->dA, Q);
  symmetrize(P, Q);
}

/* The film thickness at the cells for the film state q, the pad's added
 * thickness (TEHD: deformation and growths, overview.md §1) included,
 * into h (the cells) */
static void cell_thickness(const tpjb_pad *P, const double *q, double *h) {
  tpjb_film_thickness(P->film, TPJB_AT_CELLS, q, h);
  if (P->has_w)
    for (int m = 0; m < P->ncell; m++) h[m] += P->wc[m];
}

void tpjb_pad_least_thickness(const tpjb_pad *P, const double *q, double *work,
                              double *h_min, double *theta, double *z) {
  cell_thickness(P, q, work);
  const int k = argmin(work, P->ncell);
  *h_min = work[k];
  if (theta) *theta = tpjb_film_theta(P->film, k % P->nx);
  if (z) *z = tpjb_film_z(P->film, k / P->nx);
}

int tpjb_pad_n_cells(const tpjb_pad *P) { return P->ncell; }

int tpjb_pad_evaluate(tpjb_pad *P, const double *q, const double *qdot,
                      const tpjb_pad_conditions *cond, unsigned what,
                      unsigned mask, tpjb_pad_eval *out, tpjb_ctx *ctx) {
  const int nx = P->nx, nz = P->nz, nc = P->ncell, nfx = P->nfx, nfz = P->nfz;
  const double U = cond->omega * P->R;      /* journal surface speed */
  const double mu = cond->mu, rho = cond->rho;
  const double kfac = rho / (12.0 * mu);    /* rho F2 = rho h^3/(12 mu) */
  const double cfac = 0.5 * rho * U;        /* rho U (h - F1/F0) = rho U h/2 */
  int st;
  /* the time serves this evaluation only (tpjb_pad_set_time) */
  const int timed = P->timed;
  P->timed = 0;
  P->last_ok = 0;
  P->damp_mask = 0;

  cell_thickness(P, q, P->hc);
  tpjb_film_thickness(P->film, TPJB_AT_XFACES, q, P->hx);
  tpjb_film_thickness(P->film, TPJB_AT_ZFACES, q, P->hz);
  if (P->has_w) { /* pad deformation and growths (TEHD), overview.md §1 */
    for (int m = 0; m < nfx; m++) P->hx[m] += P->wx[m];
    for (int m = 0; m < nfz; m++) P->hz[m] += P->wz[m];
  }
  /* The film must be open everywhere, faces included. */
  {
    const double *arr[3] = {P->hc, P->hx, P->hz};
    const int n[3] = {nc, nfx, nfz};
    for (int a = 0; a < 3; a++) {
      int k = argmin(arr[a], n[a]);
      if (!(arr[a][k] > 0.0)) {
        int kc = argmin(P->hc, nc);
        return TPJB_ERROR(ctx, TPJB_ERR_NO_SOLUTION,
                          "h_min = %.3g m <= 0 at theta = %.2f deg, z = %.3g m "
                          "(metal contact)",
                          P->hc[kc] < arr[a][k] ? P->hc[kc] : arr[a][k],
                          tpjb_film_theta(P->film, kc % nx) * 180.0 / TPJB_PI,
                          tpjb_film_z(P->film, kc / nx));
      }
    }
  }
  double *kx = P->kx, *kz = P->kz, *cx = P->cx, *s = P->s;
  const tpjb_energy_props *pr = P->props;
  /* rho F2 = rho a2 h^3, rho U (h - F1/F0) = rho U b h (energy_kernels.h);
   * HD: a2 = 1/(12 mu), b = 1/2 */
  for (int m = 0; m < nfx; m++) {
    kx[m] = tpjb__film_poiseuille(pr ? pr->rhox[m] * pr->a2x[m] : kfac, P->hx[m]);
    cx[m] = tpjb__film_couette(pr ? pr->rhox[m] * U * pr->bx[m] : cfac, P->hx[m]);
  }
  for (int m = 0; m < nfz; m++)
    kz[m] = tpjb__film_poiseuille(pr ? pr->rhoz[m] * pr->a2z[m] : kfac, P->hz[m]);
  int turb = tpjb_turbulence_active(&cond->turbulence);
  double re_max = 0.0;
  int n_trans = 0;
  { /* film Reynolds numbers (turbulence.md U1): Re = rho U h / mu_P with
     * mu_P = 1/(12 a2) the face's Poiseuille viscosity, so Re = 12 (rho
     * a2) U h; turbulent faces get kx gx, kz gz (U5) */
    const double Ua = fabs(U);
    for (int m = 0; m < nfx; m++) {
      const double re = 12.0 * (pr ? pr->rhox[m] * pr->a2x[m] : kfac) * Ua * P->hx[m];
      if (re > re_max) re_max = re;
    }
    if (turb) { /* a film below re_lower everywhere (x- and z-faces, the
                 * cells' Couette Re of the shear) is laminar bit for bit:
                 * its factors are skipped (turbulence.md §3) */
      double rb = re_max, r;
      r = pr ? tpjb_turbulence_re_max(nfz, pr->rhoz, pr->a2z, P->hz, 12.0 * Ua)
             : tpjb_turbulence_re_max(nfz, NULL, NULL, P->hz, 12.0 * kfac * Ua);
      if (r > rb) rb = r;
      r = pr ? tpjb_turbulence_re_max(nc, pr->rhoc, pr->i0c, P->hc, Ua)
             : tpjb_turbulence_re_max(nc, NULL, NULL, P->hc, rho * Ua / mu);
      if (r > rb) rb = r;
      turb = tpjb_turbulence_engaged(&cond->turbulence, rb);
    }
    for (int m = 0; turb && m < nfx; m++) {
      const double re = 12.0 * (pr ? pr->rhox[m] * pr->a2x[m] : kfac) * Ua * P->hx[m];
      tpjb_turbulence_factors tf;
      tpjb_turbulence_eval(&cond->turbulence, re, &tf);
      n_trans += tf.w > 0.0;
      P->tgx[m] = tf.gx;
      P->tdx[m] = tf.dgx;
      kx[m] *= tf.gx;
    }
    for (int m = 0; turb && m < nfz; m++) {
      const double re = 12.0 * (pr ? pr->rhoz[m] * pr->a2z[m] : kfac) * Ua * P->hz[m];
      tpjb_turbulence_factors tf;
      tpjb_turbulence_eval(&cond->turbulence, re, &tf);
      P->tgz[m] = tf.gz;
      P->tdz[m] = tf.dgz;
      kz[m] *= tf.gz;
    }
  }
  P->turb_on = turb;
  P->has_rate = qdot != NULL;
  if (qdot) {
    tpjb_film_rate(P->film, TPJB_AT_CELLS, qdot, P->rate);
    squeeze_source(P, rho, P->rate, s); /* d(rho h)/dt */
  } else {
    memset(s, 0, sizeof(double) * (size_t)nc);
  }
  if (P->wdot) { /* the deforming face's own squeeze (transient.md T18) */
    P->has_rate = 1;
    for (int m = 0; m < nc; m++) s[m] += (pr ? pr->rhoc[m] : rho) * P->wdot[m];
  }
  st = tpjb_reynolds_set_coefficients(P->rey, kx, kz, cx, s, ctx);
  if (st < 0) return st;
  tpjb_reynolds_bc bc;
  tpjb_reynolds_bc_default(&bc);
  bc.p_lead = P->pp.p_lead;
  bc.p_trail = P->pp.p_trail;
  bc.p_side = cond->p_side;
  bc.p_cav = cond->p_cav;
  const int jfo = cond->cavitation == TPJB_PAD_CAVITATION_JFO;
  tpjb_reynolds_jfo_params jp;
  tpjb_reynolds_jfo_params_default(&jp);
  jp.theta_lead = P->inlet_fill; /* a starved inlet (feed.h) */
  if (jfo && P->inlet_film > 0.0 && !tpjb_reynolds_grid_of(P->rey)->periodic_x) {
    /* a starved inlet of a given flow: the Couette flux of its oil film,
     * rho U b h_in / 2 per row (cx / h of the leading face: the film
     * properties are fixed during a mechanical solve, so is this flux) */
    for (int j = 0; j < P->nz; j++) {
      const int f = (P->nx + 1) * j;
      P->lead_flux[j] = cx[f] * P->inlet_film / P->hx[f];
    }
    jp.lead_flux = P->lead_flux;
  }
  double dt = 0.0;
  if (jfo) {
    for (int m = 0; m < nc; m++) /* the oil content per fill, rho h */
      P->mh[m] = (pr ? pr->rhoc[m] : rho) * P->hc[m];
    /* implicit Euler for theta (reynolds.md §7.9): d(theta rho h)/dt =
     * theta s + (rho h)_old (theta - theta_old)/dt */
    const double dtm = P->pp.jfo_dt_min > 0.0 ? P->pp.jfo_dt_min : 0.0;
    if (timed && P->have_old && P->t_next - P->t_old > dtm) {
      dt = P->t_next - P->t_old;
      for (int m = 0; m < nc; m++) {
        P->sth[m] = P->mh_old[m] / dt;
        P->sco[m] = -P->mh_old[m] * P->th_old[m] / dt;
      }
      jp.s_theta = P->sth;
      jp.s_const = P->sco;
    }
  }
  st = jfo ? tpjb_reynolds_jfo_solve(P->rey, &bc, &jp, ctx)
           : tpjb_reynolds_solve(P->rey, &bc, ctx);
  if (st < 0) return st;
  P->jfo = jfo;
  const double *p = tpjb_reynolds_pressure(P->rey);

  memset(out, 0, sizeof *out);
  out->re_max = re_max;
  out->re_transitional = (double)n_trans / nfx;
  generalized(P, p, out->Q);
  /* extremes */
  int kh = argmin(P->hc, nc);
  out->h_min = P->hc[kh];
  out->h_min_theta = tpjb_film_theta(P->film, kh % nx);
  out->h_min_z = tpjb_film_z(P->film, kh / nx);
  int kp = 0;
  for (int m = 1; m < nc; m++)
    if (p[m] > p[kp]) kp = m;
  out->p_max = p[kp];
  out->p_max_theta = tpjb_film_theta(P->film, kp % nx);
  out->p_max_z = tpjb_film_z(P->film, kp / nx);
  out->n_cavitated = tpjb_reynolds_stats_of(P->rey)->n_cavitated;
  /* flows (volumetric) */
  double ml, mt, ms;
  tpjb_reynolds_edge_flows(P->rey, &ml, &mt, &ms);
  const double w = P->half ? 2.0 : 1.0; /* both halves */
  const double rho_v = pr ? mean(pr->rhoc, nc) : rho; /* mass -> volume */
  out->flow_lead = w * ml / rho_v;
  out->flow_trail = w * mt / rho_v;
  out->flow_side = w * ms / rho_v;
  /* the two sides apart: out through z = -L/2 (faces j = 0) and z = +L/2 */
  tpjb_reynolds_face_fluxes(P->rey, P->qx, P->qz);
  {
    double sm = 0.0, sp = 0.0;
    for (int i = 0; i < nx; i++) {
      sm -= P->qz[i];
      sp += P->qz[i + nx * nz];
    }
    out->flow_side_minus = (P->half ? sp : sm) * tpjb_film_dx(P->film) / rho_v;
    out->flow_side_plus = sp * tpjb_film_dx(P->film) / rho_v;
  }
  /* Fill fractions of the cavitated cells from the Reynolds flows (the
   * same function as the energy equation's streamers, film.md F4). */
  const unsigned char *cav = tpjb_reynolds_cavitated(P->rey);
  if (jfo) { /* JFO: the solved theta (reynolds.md §7) */
    memcpy(P->fill, tpjb_reynolds_jfo_theta(P->rey), sizeof(double) * (size_t)nc);
    memcpy(P->sx, tpjb_reynolds_jfo_face_theta(P->rey), sizeof(double) * (size_t)nfx);
  } else {
    tpjb_film_fill_fraction(nx, nz, tpjb_reynolds_grid_of(P->rey)->periodic_x,
                            P->half, tpjb_film_dx(P->film),
                            tpjb_film_dz(P->film), P->qx, P->qz, cav, P->sx,
                            P->fill);
  }
  {
    int ncav = 0;
    double wet = 0.0, fmin = 1.0;
    for (int m = 0; m < nc; m++) {
      wet += P->fill[m];
      if (cav && cav[m]) {
        ncav++;
        if (P->fill[m] < fmin) fmin = P->fill[m];
      }
    }
    out->cavitated_fraction = (double)ncav / nc;
    out->wetted_fraction = wet / nc;
    out->fill_min = fmin;
    out->reforms = jfo ? tpjb_film_reforms(nx, nz,
                                           tpjb_reynolds_grid_of(P->rey)->periodic_x,
                                           cav)
                       : 0;
    double content = 0.0; /* sum theta rho h dA */
    for (int m = 0; m < nc; m++)
      content += P->fill[m] * (pr ? pr->rhoc[m] : rho) * P->hc[m];
    out->film_content = w * content * P->dA;
    out->jfo_dt = dt;
  }
  /* Shear on the journal, tau = mu U/h + (h/2) dp/dx (overview.md §3 with
   * constant mu), opposing its motion, over the wetted fraction theta of
   * each cell (theta < 1 only in cavitated cells: streamers). */
  {
    const double dx = tpjb_film_dx(P->film);
    const int periodic = tpjb_reynolds_grid_of(P->rey)->periodic_x;
    double F = 0.0;
    for (int j = 0; j < nz; j++) {
      for (int i = 0; i < nx; i++) {
        int c = i + nx * j;
        double pw, pe, dxw = dx, dxe = dx;
        if (i > 0) pw = p[c - 1];
        else if (periodic) pw = p[nx - 1 + nx * j];
        else { pw = P->pp.p_lead; dxw = 0.5 * dx; }
        if (i < nx - 1) pe = p[c + 1];
        else if (periodic) pe = p[nx * j];
        else { pe = P->pp.p_trail; dxe = 0.5 * dx; }
        double dpdx = (pe - pw) / (dxw + dxe);
        double h = P->hc[c];
        /* tau = U/F0 + (h - F1/F0) dp/dx; HD: i0 = 1/mu, b = 1/2 */
        double i0 = pr ? pr->i0c[c] : 1.0 / mu;
        if (turb) { /* tau = cf U/F0 + ... (U5), Re = rho U h i0 */
          tpjb_turbulence_factors tf;
          tpjb_turbulence_eval(&cond->turbulence,
                               (pr ? pr->rhoc[c] : rho) * fabs(U) * h * i0, &tf);
          i0 /= tf.cf;
        }
        F += P->fill[c] * (pr ? tpjb__film_shear(U, h, i0, pr->bc[c], dpdx)
                              : tpjb__film_shear(U, h, i0, 0.5, dpdx));
      }
    }
    out->friction_force = w * F * P->dA;
    out->power_loss = out->friction_force * U;
  }

  /* Derivatives with the cavitated set frozen. */
  if (what & TPJB_PAD_JACOBIAN) {
    memcpy(P->p_base, p, sizeof(double) * (size_t)nc);
    P->p_cav_base = cond->p_cav;
    P->jac_mask = mask;
    for (int l = 0; l < TPJB_Q_COUNT; l++) {
      if (!(mask & (1u << l))) continue;
      thickness_coefficients(P, cond, turb,
                             tpjb_film_basis(P->film, TPJB_AT_XFACES, l),
                             tpjb_film_basis(P->film, TPJB_AT_ZFACES, l));
      double *dpl = P->dpcol + (size_t)l * nc;
      st = jfo ? tpjb_reynolds_jfo_sensitivity(P->rey, P->dkx, P->dkz, P->dcx,
                                               NULL, NULL, dpl, NULL, ctx)
               : tpjb_reynolds_sensitivity(P->rey, P->dkx, P->dkz, P->dcx,
                                           NULL, dpl, ctx);
      if (st < 0) {
        P->jac_mask = 0;
        return st;
      }
      double col[TPJB_Q_COUNT];
      generalized(P, dpl, col);
      for (int k = 0; k < TPJB_Q_COUNT; k++) out->dQdq[k][l] = col[k];
    }
  }
  if (what & TPJB_PAD_DAMPING) {
    for (int l = 0; l < TPJB_Q_COUNT; l++) {
      if (!(mask & (1u << l))) continue;
      /* d s/d qdot */
      squeeze_source(P, rho, tpjb_film_basis(P->film, TPJB_AT_CELLS, l), P->ds);
      double *dpl = P->dpdcol + (size_t)l * nc;
      st = jfo ? tpjb_reynolds_jfo_sensitivity(P->rey, NULL, NULL, NULL, P->ds,
                                               NULL, dpl, NULL, ctx)
               : tpjb_reynolds_sensitivity(P->rey, NULL, NULL, NULL, P->ds,
                                           dpl, ctx);
      if (st < 0) return st;
      double col[TPJB_Q_COUNT];
      generalized(P, dpl, col);
      for (int k = 0; k < TPJB_Q_COUNT; k++) out->dQdqdot[k][l] = col[k];
    }
    P->damp_mask = mask;
  }
  P->last_ok = st >= 0; /* the fields a commit takes */
  return st;
}

/* ---- sensitivities to an added film thickness (transient.md T18) ------ */

const double *tpjb_pad_pressure_sensitivity(const tpjb_pad *P, int l) {
  if (l < 0 || l >= TPJB_Q_COUNT || !(P->jac_mask & (1u << l))) return NULL;
  return P->dpcol + (size_t)l * P->ncell;
}

const double *tpjb_pad_pressure_rate_sensitivity(const tpjb_pad *P, int l) {
  if (l < 0 || l >= TPJB_Q_COUNT || !(P->damp_mask & (1u << l))) return NULL;
  return P->dpdcol + (size_t)l * P->ncell;
}

/* dw's face values into P->dkx, P->dkz (the thickness sensitivities' and
 * the flow response's first step, before thickness_coefficients) */
static void dw_faces(tpjb_pad *P, const double *dw) {
  const int nx = P->nx, nz = P->nz;
  const int periodic = tpjb_reynolds_grid_of(P->rey)->periodic_x;
  for (int j = 0; j < nz; j++)
    for (int i = 0; i <= nx; i++) P->dkx[i + (nx + 1) * j] = xface_of(P, dw, i, j, periodic);
  for (int j = 0; j <= nz; j++)
    for (int i = 0; i < nx; i++) P->dkz[i + nx * j] = zface_of(P, dw, i, j);
}

int tpjb_pad_film_sensitivity(tpjb_pad *P, const tpjb_pad_conditions *cond,
                              const double *dw, const double *dwdot,
                              double *dp, double dQ[TPJB_Q_COUNT],
                              tpjb_ctx *ctx) {
  if (!P->last_ok || P->jfo)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "pad: a thickness sensitivity needs a successful "
                      "evaluation under the Reynolds condition before it");
  if (dw) { /* d(rho a2 h^3 g)/dh dw, d(rho U b h)/dh dw on the faces */
    dw_faces(P, dw);
    thickness_coefficients(P, cond, P->turb_on, P->dkx, P->dkz);
  }
  if (dwdot) squeeze_source(P, cond->rho, dwdot, P->ds);
  int st = tpjb_reynolds_sensitivity(P->rey, dw ? P->dkx : NULL,
                                     dw ? P->dkz : NULL, dw ? P->dcx : NULL,
                                     dwdot ? P->ds : NULL, dp, ctx);
  if (st < 0) return st;
  if (dQ) generalized(P, dp, dQ);
  return TPJB_SUCCESS;
}

/* dQ/domega at the last evaluation (transient.md T17c): with the cavitated
 * set and the film properties frozen, the Couette coefficient rho U b h is
 * linear in U = omega R and, on turbulent faces, the flow factors follow
 * Re ~ |U|: dkx = rho a2 h^3 (Re dg/dRe) / omega. The boundary pressures
 * do not depend on the speed. One more sensitivity solve on the factors of
 * the last solve. */
int tpjb_pad_speed_sensitivity(tpjb_pad *P, const tpjb_pad_conditions *cond,
                               double *dp, double dQ[TPJB_Q_COUNT],
                               tpjb_ctx *ctx) {
  if (!P->last_ok || P->jfo)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "pad: a speed sensitivity needs a successful "
                      "evaluation under the Reynolds condition before it");
  const double w = cond->omega;
  if (P->turb_on && w == 0.0)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "pad: a turbulent film's speed sensitivity at rest");
  const tpjb_energy_props *pr = P->props;
  const double kfac = cond->rho / (12.0 * cond->mu);
  const double cfac = 0.5 * cond->rho * P->R; /* d(rho U b)/domega, HD */
  for (int m = 0; m < P->nfx; m++) {
    const double h = P->hx[m];
    P->dcx[m] = tpjb__film_couette(pr ? pr->rhox[m] * P->R * pr->bx[m] : cfac, h);
    P->dkx[m] = P->turb_on
                    ? tpjb__film_poiseuille(pr ? pr->rhox[m] * pr->a2x[m] : kfac, h) *
                          P->tdx[m] / w
                    : 0.0;
  }
  for (int m = 0; m < P->nfz; m++)
    P->dkz[m] = P->turb_on
                    ? tpjb__film_poiseuille(pr ? pr->rhoz[m] * pr->a2z[m] : kfac,
                                            P->hz[m]) * P->tdz[m] / w
                    : 0.0;
  double *out = dp ? dp : P->dp;
  int st = tpjb_reynolds_sensitivity(P->rey, P->turb_on ? P->dkx : NULL,
                                     P->turb_on ? P->dkz : NULL, P->dcx, NULL,
                                     out, ctx);
  if (st < 0) return st;
  if (dQ) generalized(P, out, dQ);
  return TPJB_SUCCESS;
}

/* ---- the edge pressures' sensitivities and the flows' response --------
 * (docs/theory/supply.md §6) */

int tpjb_pad_edge_sensitivity(tpjb_pad *P, double d_lead, double d_trail,
                              double *dp, double dQ[TPJB_Q_COUNT],
                              tpjb_ctx *ctx) {
  if (!P->last_ok || P->jfo)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "pad: an edge-pressure sensitivity needs a successful "
                      "evaluation under the Reynolds condition before it");
  int st = tpjb_reynolds_boundary_sensitivity(P->rey, d_lead, d_trail, dp, ctx);
  if (st < 0) return st;
  if (dQ) generalized(P, dp, dQ);
  return TPJB_SUCCESS;
}

int tpjb_pad_flow_response(tpjb_pad *P, const tpjb_pad_conditions *cond, int l,
                           const double *dw, const double *dp, double d_lead,
                           double d_trail, double dflow[3], tpjb_ctx *ctx) {
  if (!P->last_ok || P->jfo)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "pad: a flow response needs a successful evaluation "
                      "under the Reynolds condition before it");
  const int thick = l >= 0 || dw;
  if (l >= 0) {
    thickness_coefficients(P, cond, P->turb_on,
                           tpjb_film_basis(P->film, TPJB_AT_XFACES, l),
                           tpjb_film_basis(P->film, TPJB_AT_ZFACES, l));
  } else if (dw) {
    dw_faces(P, dw);
    thickness_coefficients(P, cond, P->turb_on, P->dkx, P->dkz);
  }
  double ml, mt, ms;
  tpjb_reynolds_edge_flow_response(P->rey, thick ? P->dkx : NULL,
                                   thick ? P->dkz : NULL, thick ? P->dcx : NULL,
                                   dp, d_lead, d_trail, &ml, &mt, &ms);
  /* volumetric, both halves, as tpjb_pad_evaluate's flows */
  const double w = P->half ? 2.0 : 1.0;
  const double rho_v = P->props ? mean(P->props->rhoc, P->ncell) : cond->rho;
  dflow[0] = w * ml / rho_v;
  dflow[1] = w * mt / rho_v;
  dflow[2] = w * ms / rho_v;
  return TPJB_SUCCESS;
}

double tpjb_pad_flow_density(const tpjb_pad *P) {
  return P->props ? mean(P->props->rhoc, P->ncell) : 0.0;
}
