/* Shared helpers of the reynolds unit tests: film coefficients from a gap
 * function, an independent residual from the face fluxes, and an
 * independent reference LCP solver (projected SOR) on the same discrete
 * system, assembled here from scratch rather than through the solver. */
#ifndef TPJB_REYNOLDS_TEST_UTIL_H
#define TPJB_REYNOLDS_TEST_UTIL_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tpjb/reynolds.h"

/* Coefficient arrays of the tests. The solver takes its coefficients as
 * const inputs (tpjb_reynolds_set_coefficients copies them); each test
 * solver gets arrays of its own here, written by the test and committed
 * before every solve: test_create / test_destroy in place of the
 * library's create / destroy, test_kx ... test_s for the arrays,
 * test_solve = set the coefficients, then tpjb_reynolds_solve. */
#define TEST_MAX_SOLVERS 32
typedef struct {
  tpjb_reynolds *r;
  double *kx, *kz, *cx, *s;
} test_coefs;
static test_coefs test_coef_table[TEST_MAX_SOLVERS];

static inline test_coefs *test_coefs_of(const tpjb_reynolds *r) {
  for (int k = 0; k < TEST_MAX_SOLVERS; k++)
    if (r && test_coef_table[k].r == r) return &test_coef_table[k];
  return NULL;
}
static inline int test_create(const tpjb_reynolds_grid *g, tpjb_ctx *ctx,
                              tpjb_reynolds **out) {
  int st = tpjb_reynolds_create(g, ctx, out);
  if (st != 0 || !*out) return st;
  for (int k = 0; k < TEST_MAX_SOLVERS; k++) {
    test_coefs *t = &test_coef_table[k];
    if (t->r) continue;
    const size_t nx = (size_t)g->nx, nz = (size_t)g->nz;
    t->r = *out;
    t->kx = calloc((nx + 1) * nz, sizeof(double));
    t->cx = calloc((nx + 1) * nz, sizeof(double));
    t->kz = calloc(nx * (nz + 1), sizeof(double));
    t->s = calloc(nx * nz, sizeof(double));
    return st;
  }
  abort(); /* more live solvers than the table holds */
}
static inline void test_destroy(tpjb_reynolds **r) {
  test_coefs *t = r ? test_coefs_of(*r) : NULL;
  if (t) {
    free(t->kx);
    free(t->kz);
    free(t->cx);
    free(t->s);
    memset(t, 0, sizeof *t);
  }
  tpjb_reynolds_destroy(r);
}
static inline double *test_kx(const tpjb_reynolds *r) {
  test_coefs *t = test_coefs_of(r);
  return t ? t->kx : NULL;
}
static inline double *test_kz(const tpjb_reynolds *r) {
  test_coefs *t = test_coefs_of(r);
  return t ? t->kz : NULL;
}
static inline double *test_cx(const tpjb_reynolds *r) {
  test_coefs *t = test_coefs_of(r);
  return t ? t->cx : NULL;
}
static inline double *test_s(const tpjb_reynolds *r) {
  test_coefs *t = test_coefs_of(r);
  return t ? t->s : NULL;
}
static inline int test_solve(tpjb_reynolds *r, const tpjb_reynolds_bc *bc,
                             tpjb_ctx *ctx) {
  test_coefs *t = test_coefs_of(r);
  if (t) tpjb_reynolds_set_coefficients(r, t->kx, t->kz, t->cx, t->s, ctx);
  return tpjb_reynolds_solve(r, bc, ctx);
}

/* Gap h(x, z) in m and its derivative with respect to a parameter. */
typedef struct {
  double R, C, eps, theta0; /* journal radius, clearance, eccentricity, rad */
  double scale;             /* multiplies h (the "scale" parameter) */
  int param;                /* derivative: 0 = d/d eps, 1 = d/d scale */
} journal_film;

static inline double journal_h(const journal_film *g, double x) {
  return g->scale * g->C * (1.0 + g->eps * cos(g->theta0 + x / g->R));
}
static inline double journal_dh(const journal_film *g, double x) {
  if (g->param == 1) return g->C * (1.0 + g->eps * cos(g->theta0 + x / g->R));
  return g->scale * g->C * cos(g->theta0 + x / g->R);
}

/* HD coefficients (overview.md §3, constant mu): k = rho h^3/(12 mu),
 * c = rho U h/2 on the faces; with deriv != 0 their derivatives
 * dk = 3 k/h dh, dc = c/h dh instead.  The periodic seam face nx is a copy
 * of face 0 so both are bitwise equal. */
static inline void fill_journal(const tpjb_reynolds_grid *gr,
                                const journal_film *g, double rho, double mu,
                                double U, int deriv, double *kx, double *kz,
                                double *cx) {
  const int nx = gr->nx, nz = gr->nz;
  const double dx = gr->lx / nx;
  for (int j = 0; j < nz; j++)
    for (int i = 0; i <= nx; i++) {
      const int f = i + (nx + 1) * j;
      const int ii = (gr->periodic_x && i == nx) ? 0 : i;
      const double x = ii * dx, h = journal_h(g, x), dh = journal_dh(g, x);
      const double k = rho * h * h * h / (12.0 * mu), c = 0.5 * rho * U * h;
      if (kx) kx[f] = deriv ? 3.0 * k / h * dh : k;
      if (cx) cx[f] = deriv ? c / h * dh : c;
    }
  for (int j = 0; j <= nz; j++)
    for (int i = 0; i < nx; i++) {
      const double x = (i + 0.5) * dx, h = journal_h(g, x),
                   dh = journal_dh(g, x);
      const double k = rho * h * h * h / (12.0 * mu);
      if (kz) kz[i + nx * j] = deriv ? 3.0 * k / h * dh : k;
    }
}

/* Residual r_c = net outflow + s dx dz (kg/s) from the solver's face
 * fluxes: the test's own summation, independent of the solver's. */
static inline void residual_from_fluxes(const tpjb_reynolds *r, const double *s,
                                        double *qx, double *qz, double *res) {
  const tpjb_reynolds_grid *g = tpjb_reynolds_grid_of(r);
  const int nx = g->nx, nz = g->nz;
  const double dx = g->lx / nx, dz = g->lz / nz;
  tpjb_reynolds_face_fluxes(r, qx, qz);
  for (int j = 0; j < nz; j++)
    for (int i = 0; i < nx; i++) {
      const int c = i + nx * j;
      res[c] = (qx[i + 1 + (nx + 1) * j] - qx[i + (nx + 1) * j]) * dz +
               (qz[i + nx * (j + 1)] - qz[i + nx * j]) * dx + s[c] * dx * dz;
    }
}

/* Reference: projected SOR (cells flagged in fixed, if given, held at
 * p_cav) on the 5-point system assembled here from the
 * face coefficients (diag = sum G, off = -G, Dirichlet at half a cell;
 * periodic: x-face nx must equal face 0, as fill_journal makes it),
 * iterated until the max update is below tol * max |p|.  Returns the
 * iteration count (or -1 if not converged). */
static inline int psor_reference_fixed(
    const tpjb_reynolds_grid *g, const double *kx, const double *kz,
    const double *cx, const double *s, const tpjb_reynolds_bc *bc,
    const unsigned char *fixed, double omega, double tol, int max_sweeps,
    double *p) {
  const int nx = g->nx, nz = g->nz, n = nx * nz, per = g->periodic_x;
  const double dx = g->lx / nx, dz = g->lz / nz;
  double *gw = malloc(sizeof(double) * 4 * (size_t)n); /* W E S N */
  double *d = malloc(sizeof(double) * (size_t)n);
  double *f = malloc(sizeof(double) * (size_t)n);
  int *nb = malloc(sizeof(int) * 4 * (size_t)n);
  int sweeps = -1;
  if (!gw || !d || !f || !nb) goto done;
  for (int j = 0; j < nz; j++)
    for (int i = 0; i < nx; i++) {
      const int c = i + nx * j;
      const int fw = i + (nx + 1) * j, fe = fw + 1;
      const int fs = i + nx * j, fn = fs + nx;
      const int bw = (i == 0 && !per), be = (i == nx - 1 && !per);
      const int bs = j == 0, bn = j == nz - 1;
      gw[4 * c + 0] = kx[fw] * dz / (bw ? 0.5 * dx : dx);
      gw[4 * c + 1] = kx[fe] * dz / (be ? 0.5 * dx : dx);
      gw[4 * c + 2] = kz[fs] * dx / (bs ? 0.5 * dz : dz);
      gw[4 * c + 3] = kz[fn] * dx / (bn ? 0.5 * dz : dz);
      nb[4 * c + 0] = bw ? -1 : (i == 0 ? c + nx - 1 : c - 1);
      nb[4 * c + 1] = be ? -1 : (i == nx - 1 ? c - nx + 1 : c + 1);
      nb[4 * c + 2] = bs ? -1 : c - nx;
      nb[4 * c + 3] = bn ? -1 : c + nx;
      d[c] = gw[4 * c] + gw[4 * c + 1] + gw[4 * c + 2] + gw[4 * c + 3];
      f[c] = -s[c] * dx * dz - (cx[fe] - cx[fw]) * dz;
      if (bw) f[c] += gw[4 * c + 0] * bc->p_lead;
      if (be) f[c] += gw[4 * c + 1] * bc->p_trail;
      if (bs) f[c] += gw[4 * c + 2] * bc->p_side;
      if (bn) f[c] += gw[4 * c + 3] * bc->p_side;
    }
  for (int c = 0; c < n; c++)
    p[c] = bc->p_cav > 0 ? bc->p_cav : 0.0;
  for (int c = 0; c < n && fixed; c++)
    if (fixed[c]) p[c] = bc->p_cav;
  for (int sw = 1; sw <= max_sweeps; sw++) {
    double dmax = 0.0, pmax = 0.0;
    for (int c = 0; c < n; c++) {
      if (fixed && fixed[c]) continue; /* held at p_cav */
      double acc = f[c];
      for (int q = 0; q < 4; q++)
        if (nb[4 * c + q] >= 0) acc += gw[4 * c + q] * p[nb[4 * c + q]];
      double pn = p[c] + omega * (acc / d[c] - p[c]);
      if (pn < bc->p_cav) pn = bc->p_cav; /* projection */
      dmax = fmax(dmax, fabs(pn - p[c]));
      p[c] = pn;
      pmax = fmax(pmax, fabs(pn));
    }
    if (dmax <= tol * pmax) {
      sweeps = sw;
      break;
    }
  }
done:
  free(gw);
  free(d);
  free(f);
  free(nb);
  return sweeps;
}

/* The same with no cell held. */
static inline int psor_reference(const tpjb_reynolds_grid *g, const double *kx,
                                 const double *kz, const double *cx,
                                 const double *s, const tpjb_reynolds_bc *bc,
                                 double omega, double tol, int max_sweeps,
                                 double *p) {
  return psor_reference_fixed(g, kx, kz, cx, s, bc, NULL, omega, tol,
                              max_sweeps, p);
}

#endif
