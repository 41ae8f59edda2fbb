/* Manufactured solutions (docs/theory/reynolds.md §5.1, §5.2): smooth
 * p_exact, variable k(x, z) (h^3-like) and cx, the squeeze s chosen so the
 * continuous equation div(-k grad p + cx e_x) + s = 0 holds exactly.
 * Full film (p_cav very negative).  The max-norm error over the cell
 * centres must fall with observed order 2 +- 0.2 on 20x10, 40x20, 80x40
 * (and 160x80), for Dirichlet boundaries with non-zero boundary values
 * and for a periodic-x domain. */
#include <math.h>
#include <stdio.h>

#include "test.h"
#include "tpjb/reynolds.h"
#include "reynolds_test_util.h"

#define PI TPJB_PI

static const double LX = 0.06, LZ = 0.05; /* m */
static const double P0 = 2e6, PB = 1e5;   /* Pa: amplitude, boundary value */
static const double K0 = 5e-10;           /* m s  (rho h^3/(12 mu) scale) */
static const double C0 = 0.02;            /* kg/(m s) */

/* k = K0 a(X)^3 b(Z): a = 1 + 0.5 sin(2 pi X + 0.3), b = 1 + 0.3 cos(pi Z) */
static double k_of(double x, double z, double *k_x, double *k_z) {
  const double X = x / LX, Z = z / LZ;
  const double a = 1.0 + 0.5 * sin(2 * PI * X + 0.3);
  const double da = 0.5 * 2 * PI * cos(2 * PI * X + 0.3); /* d a/dX */
  const double b = 1.0 + 0.3 * cos(PI * Z), db = -0.3 * PI * sin(PI * Z);
  if (k_x) *k_x = K0 * 3 * a * a * da * b / LX;
  if (k_z) *k_z = K0 * a * a * a * db / LZ;
  return K0 * a * a * a * b;
}

/* cx and d cx/dx */
static double c_of(int periodic, double x, double z, double *c_x) {
  const double X = x / LX, Z = z / LZ, w = PI * (periodic ? 2 : 1);
  if (c_x) *c_x = C0 * (-0.5 * w * sin(w * X)) * (1 + 0.2 * Z) / LX;
  return C0 * (1 + 0.5 * cos(w * X)) * (1 + 0.2 * Z);
}

/* p_exact and its derivatives.  Dirichlet: p = PB + P0 g(X) sin(pi Z),
 * g = sin(pi X)(1 + X/2), so p = PB on all four edges.  Periodic:
 * p = PB + P0 sin(pi Z) q(X), q = 1.2 + sin(2 pi X) + 0.3 cos(4 pi X). */
static double p_of(int periodic, double x, double z, double *px, double *pz,
                   double *pxx, double *pzz) {
  const double X = x / LX, Z = z / LZ;
  double g, dg, d2g;
  if (periodic) {
    g = 1.2 + sin(2 * PI * X) + 0.3 * cos(4 * PI * X);
    dg = 2 * PI * cos(2 * PI * X) - 1.2 * PI * sin(4 * PI * X);
    d2g = -4 * PI * PI * sin(2 * PI * X) - 4.8 * PI * PI * cos(4 * PI * X);
  } else {
    g = sin(PI * X) * (1 + 0.5 * X);
    dg = PI * cos(PI * X) * (1 + 0.5 * X) + 0.5 * sin(PI * X);
    d2g = -PI * PI * sin(PI * X) * (1 + 0.5 * X) + PI * cos(PI * X);
  }
  const double sz = sin(PI * Z), cz = cos(PI * Z);
  if (px) *px = P0 * dg * sz / LX;
  if (pxx) *pxx = P0 * d2g * sz / (LX * LX);
  if (pz) *pz = P0 * g * PI * cz / LZ;
  if (pzz) *pzz = -P0 * g * PI * PI * sz / (LZ * LZ);
  return PB + P0 * g * sz;
}

/* Max-norm error of the solve on an nx x nz grid. */
static double mms_error(int periodic, int nx, int nz, tpjb_ctx *ctx) {
  tpjb_reynolds_grid grid = {nx, nz, LX, LZ, periodic};
  tpjb_reynolds *r = NULL;
  CHECK_STATUS(test_create(&grid, ctx, &r), TPJB_SUCCESS);
  if (!r) return NAN;
  double *kx = test_kx(r), *kz = test_kz(r);
  double *cx = test_cx(r), *s = test_s(r);
  const double dx = LX / nx, dz = LZ / nz;
  for (int j = 0; j < nz; j++)
    for (int i = 0; i <= nx; i++) {
      const double x = i * dx, z = (j + 0.5) * dz;
      kx[i + (nx + 1) * j] = k_of(x, z, NULL, NULL);
      cx[i + (nx + 1) * j] = c_of(periodic, x, z, NULL);
    }
  if (periodic) /* face nx is face 0: make them bitwise equal */
    for (int j = 0; j < nz; j++) {
      kx[nx + (nx + 1) * j] = kx[(nx + 1) * j];
      cx[nx + (nx + 1) * j] = cx[(nx + 1) * j];
    }
  for (int j = 0; j <= nz; j++)
    for (int i = 0; i < nx; i++)
      kz[i + nx * j] = k_of((i + 0.5) * dx, j * dz, NULL, NULL);
  for (int j = 0; j < nz; j++)
    for (int i = 0; i < nx; i++) {
      const double x = (i + 0.5) * dx, z = (j + 0.5) * dz;
      double k_x, k_z, c_x, px, pz, pxx, pzz;
      const double k = k_of(x, z, &k_x, &k_z);
      c_of(periodic, x, z, &c_x);
      p_of(periodic, x, z, &px, &pz, &pxx, &pzz);
      s[i + nx * j] = k_x * px + k * pxx + k_z * pz + k * pzz - c_x;
    }
  tpjb_reynolds_bc bc;
  tpjb_reynolds_bc_default(&bc);
  bc.p_lead = bc.p_trail = bc.p_side = PB;
  bc.p_cav = -1e12; /* no cavitation */
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  const tpjb_reynolds_stats *st = tpjb_reynolds_stats_of(r);
  CHECK(st->n_cavitated == 0);
  CHECK(st->iterations == 1);
  /* one matrix: one factorization (direct) or one multigrid setup
   * (auto takes multigrid on the 160 x 80 grid, reynolds.md §3.6) */
  if (st->linear_solver == TPJB_REYNOLDS_LINEAR_DIRECT)
    CHECK(st->factorizations == 1);
  else
    CHECK(st->mg_setups == 1 && st->factorizations == 0);
  const double *p = tpjb_reynolds_pressure(r);
  double err = 0.0;
  for (int j = 0; j < nz; j++)
    for (int i = 0; i < nx; i++) {
      const double pe = p_of(periodic, (i + 0.5) * dx, (j + 0.5) * dz, NULL,
                             NULL, NULL, NULL);
      err = fmax(err, fabs(p[i + nx * j] - pe));
    }
  test_destroy(&r);
  return err;
}

static void mms_order(int periodic, tpjb_ctx *ctx) {
  const int grids[][2] = {{20, 10}, {40, 20}, {80, 40}, {160, 80}};
  double e[4];
  for (int g = 0; g < 4; g++) {
    e[g] = mms_error(periodic, grids[g][0], grids[g][1], ctx);
    printf("MMS %-9s %3d x %-3d  max|p - p_exact| = %.4e Pa (%.3e of P0)",
           periodic ? "periodic" : "dirichlet", grids[g][0], grids[g][1], e[g],
           e[g] / P0);
    if (g > 0) {
      const double order = log2(e[g - 1] / e[g]);
      printf("  observed order %.3f", order);
      CHECK_CLOSE(order, 2.0, 0.0, 0.2);
    }
    printf("\n");
  }
  CHECK(e[3] < 1e-3 * P0);
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  mms_order(0, ctx);
  mms_order(1, ctx);
  tpjb_ctx_destroy(&ctx);
  return test_report("test_reynolds_mms");
}
