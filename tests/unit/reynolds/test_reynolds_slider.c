/* Infinitely long limit (docs/theory/reynolds.md §5.4): plane slider,
 * h = h1 - (h1 - h2) x/lx, constant mu, U along +x, p = 0 on all edges,
 * lz = 20 lx.  At the mid-plane the pressure must approach the closed-form
 * 1D slider solution
 *   p(x) = 6 mu U x (lx - x)(h1 - h2) / (lx h(x)^2 (h1 + h2)).
 *
 * Tolerance budget:
 *  - end effect: the side-boundary correction decays into the pad like
 *    exp(-kappa z), kappa^2 the first eigenvalue of -(k phi')' = kappa^2 k phi
 *    on (0, lx) (kappa = pi/lx for constant k; with the h^3 variation of
 *    this slider it stays close).  At z = lz/2 = 10 lx that is ~exp(-31)
 *    ~ 1e-14 of p_max.  The test bounds it by the spread between the
 *    mid-plane row and the rows 10 cells (2.5 lx) nearer the sides, which
 *    carry exp(-pi 7.5) ~ 6e-11 of p_max: asserted <= 1e-9 p_max.
 *  - grid error: second order, ~C dx^2 with C dx^2 = 3.6e-3 p_max at
 *    nx = 40 (the half-cell Dirichlet faces and the h^-2 peak near the
 *    trailing edge); required to show order 2 +- 0.2 on nx = 40, 80, 160,
 *    and max |p - p_1D| <= 3e-4 p_max at nx = 160, where the second-order
 *    prediction from nx = 40 is 2.3e-4 (30 % margin).
 *  - load per width W = int p dx (midpoint sum) is Richardson-extrapolated
 *    from nx = 80, 160 (O(dx^4) remainder) and must match the closed form
 *    W = 6 mu U lx^2/(h1 - h2)^2 [ln(h1/h2) - 2 (h1 - h2)/(h1 + h2)]
 *    within 1e-6. */
#include <math.h>
#include <stdio.h>

#include "test.h"
#include "tpjb/reynolds.h"
#include "reynolds_test_util.h"

static const double LX = 0.05, LZ = 1.0;    /* m (lz = 20 lx) */
static const double H1 = 40e-6, H2 = 20e-6; /* m */
static const double MU = 0.03, U = 10.0, RHO = 850.0;

static double h_of(double x) {
  return H1 - (H1 - H2) * x / LX;
}
static double p_1d(double x) {
  const double h = h_of(x);
  return 6 * MU * U * x * (LX - x) * (H1 - H2) / (LX * h * h * (H1 + H2));
}
static double w_1d(void) {
  const double d = H1 - H2;
  return 6 * MU * U * LX * LX / (d * d) * (log(H1 / H2) - 2 * d / (H1 + H2));
}

/* Solve on nx x nz; return max mid-plane error, fill load and spread. */
static double slider(int nx, int nz, double *load, double *spread, double *pmax,
                     tpjb_ctx *ctx) {
  tpjb_reynolds_grid grid = {nx, nz, LX, LZ, 0};
  tpjb_reynolds *r = NULL;
  CHECK_STATUS(test_create(&grid, ctx, &r), TPJB_SUCCESS);
  if (!r) return NAN;
  double *kx = test_kx(r), *kz = test_kz(r);
  double *cx = test_cx(r);
  const double dx = LX / nx;
  for (int j = 0; j < nz; j++)
    for (int i = 0; i <= nx; i++) {
      const double h = h_of(i * dx);
      kx[i + (nx + 1) * j] = RHO * h * h * h / (12 * MU);
      cx[i + (nx + 1) * j] = 0.5 * RHO * U * h;
    }
  for (int j = 0; j <= nz; j++)
    for (int i = 0; i < nx; i++) {
      const double h = h_of((i + 0.5) * dx);
      kz[i + nx * j] = RHO * h * h * h / (12 * MU);
    }
  tpjb_reynolds_bc bc;
  tpjb_reynolds_bc_default(&bc);
  bc.p_cav = -1e12;
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  const double *p = tpjb_reynolds_pressure(r);
  const int jm = nz / 2; /* nz odd: cell centre at z = lz/2 */
  double err = 0.0, w = 0.0, sp = 0.0, pm = 0.0;
  for (int i = 0; i < nx; i++) {
    const double pc = p[i + nx * jm];
    err = fmax(err, fabs(pc - p_1d((i + 0.5) * dx)));
    w += pc * dx;
    pm = fmax(pm, pc);
    sp = fmax(sp, fabs(pc - p[i + nx * (jm - 10)]));
    sp = fmax(sp, fabs(pc - p[i + nx * (jm + 10)]));
  }
  *load = w;
  *spread = sp;
  *pmax = pm;
  test_destroy(&r);
  return err;
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  /* closed-form load against a fine Simpson quadrature of p_1d */
  {
    const int m = 20000;
    double q = p_1d(0) + p_1d(LX);
    for (int k = 1; k < m; k++)
      q += (k % 2 ? 4 : 2) * p_1d(k * LX / m);
    q *= LX / (3.0 * m);
    CHECK_CLOSE(q, w_1d(), 1e-10, 0.0);
  }
  const int nxs[3] = {40, 80, 160}, nz = 81;
  double e[3], w[3], sp[3], pm[3];
  for (int g = 0; g < 3; g++) {
    e[g] = slider(nxs[g], nz, &w[g], &sp[g], &pm[g], ctx);
    printf("slider %3d x %d: max |p_mid - p_1D| = %.4e Pa (%.3e of p_max "
           "%.4e), mid-plane spread over +-10 rows %.2e Pa",
           nxs[g], nz, e[g], e[g] / pm[g], pm[g], sp[g]);
    if (g > 0) {
      const double order = log2(e[g - 1] / e[g]);
      printf(", order %.3f", order);
      CHECK_CLOSE(order, 2.0, 0.0, 0.2);
    }
    printf("\n");
    CHECK(sp[g] <= 1e-9 * pm[g]); /* end effect negligible at mid-plane */
  }
  CHECK(e[2] <= 3e-4 * pm[2]);
  const double wr = (4 * w[2] - w[1]) / 3; /* Richardson, O(dx^4) left */
  printf("load per width: nx=80 %.8e, nx=160 %.8e, Richardson %.8e, closed "
         "form %.8e N/m (rel. %.2e)\n",
         w[1], w[2], wr, w_1d(), fabs(wr - w_1d()) / w_1d());
  CHECK_CLOSE(wr, w_1d(), 1e-6, 0.0);
  tpjb_ctx_destroy(&ctx);
  return test_report("test_reynolds_slider");
}
