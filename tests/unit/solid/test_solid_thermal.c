/* Conduction in the pad body (src/solid): 1D slab and annulus against
 * their analytic profiles (with the observed order), a uniformly heated
 * pad against the lumped steady temperature, the heat balance, the face
 * and point temperatures, the capacity matrix (docs/theory/solid.md §7). */
#include <stdlib.h>

#include "five_pad.h"
#include "solid/solid_internal.h"
#include "test.h"

static tpjb_ctx *ctx;

static tpjb_solid *make(const tpjb_solid_params *p,
                        const tpjb__solid_options *o) {
  tpjb_solid *s = NULL;
  if (tpjb__solid_create_ex(p, o, ctx, &s)) {
    fprintf(stderr, "create: %s\n", tpjb_ctx_message(ctx));
    exit(1);
  }
  return s;
}

/* 1. Slab 20 mm thick, flux q into the face y = 0, convection h to Ts on
 * y = t, other faces adiabatic: T(y) = Ts + q/h + q (t - y)/k, linear, so
 * the trilinear elements reproduce it to round-off. */
static void test_slab(void) {
  const double t = 0.02, k = 40.0, h = 500.0, q = 3e4, Ts = 310.0;
  tpjb_solid_params p;
  tpjb_solid_params_default(&p);
  p.thickness = t;
  p.length = 0.05;
  p.n_theta = 3;
  p.n_r = 7;
  p.n_z = 2;
  p.body.k = k;
  tpjb__solid_options o;
  tpjb__solid_options_default(&o);
  o.box = 1;
  o.box_lx = 0.04;
  for (int f = 0; f < 6; f++) o.h_face[f] = 0.0;
  o.h_face[1] = h;
  o.patch_convects = 1;
  tpjb_solid *s = make(&p, &o);
  double qf[6], Tf[6];
  for (int c = 0; c < 6; c++) qf[c] = q;
  CHECK_STATUS(tpjb_solid_thermal(s, qf, Ts, Tf, ctx), 0);
  const double *T = tpjb_solid_node_temperature(s);
  double emax = 0.0;
  for (int n = 0; n < tpjb_solid_stats_of(s)->nodes; n++) {
    double x, y, z;
    tpjb_solid_node_position(s, n, &x, &y, &z);
    emax = fmax(emax, fabs(T[n] - (Ts + q / h + q * (t - y) / k)));
  }
  printf("slab: max |T - T_exact| = %.3e K (T_face %.6f K)\n", emax, Tf[0]);
  CHECK_CLOSE(emax, 0.0, 0, 1e-9);
  CHECK_CLOSE(Tf[4], Ts + q / h + q * t / k, 1e-13, 0);
  const tpjb_solid_stats *st = tpjb_solid_stats_of(s);
  CHECK_CLOSE(st->heat_in, q * 0.04 * 0.05, 1e-13, 0);
  CHECK_CLOSE(st->heat_out, st->heat_in, 1e-12, 0);
  tpjb_solid_destroy(&s);
}

/* 2. Annular sector a = 50 mm to b = 100 mm (45 deg), flux q at r = a,
 * convection h at r = b, ends and sides adiabatic:
 * T(r) = Ts + q a/(h b) + (q a/k) ln(b/r); the nodal error falls at
 * second order. */
static double annulus_error(int nt, int nr) {
  const double a = 0.05, b = 0.1, k = 40.0, h = 800.0, q = 2e4, Ts = 300.0;
  tpjb_solid_params p;
  tpjb_solid_params_default(&p);
  p.R_face = a;
  p.thickness = b - a;
  p.arc = 0.25 * TPJB_PI;
  p.length = 0.02;
  p.n_theta = nt;
  p.n_r = nr;
  p.n_z = 1;
  p.body.k = k;
  tpjb__solid_options o;
  tpjb__solid_options_default(&o);
  for (int f = 0; f < 6; f++) o.h_face[f] = 0.0;
  o.h_face[1] = h;
  o.patch_convects = 1;
  tpjb_solid *s = make(&p, &o);
  double *qf = malloc(sizeof(double) * nt);
  for (int c = 0; c < nt; c++) qf[c] = q;
  CHECK_STATUS(tpjb_solid_thermal(s, qf, Ts, NULL, ctx), 0);
  const double *T = tpjb_solid_node_temperature(s);
  double emax = 0.0;
  for (int n = 0; n < tpjb_solid_stats_of(s)->nodes; n++) {
    double th, r, z;
    tpjb_solid_node_position(s, n, &th, &r, &z);
    const double Te = Ts + q * a / (h * b) + q * a / k * log(b / r);
    emax = fmax(emax, fabs(T[n] - Te) / (Te - Ts));
  }
  const tpjb_solid_stats *st = tpjb_solid_stats_of(s);
  CHECK_CLOSE(st->heat_out, st->heat_in, 1e-12, 0);
  free(qf);
  tpjb_solid_destroy(&s);
  return emax;
}

static void test_annulus(void) {
  double e[4];
  for (int k = 0; k < 4; k++) e[k] = annulus_error(2 << k, 2 << k);
  for (int k = 0; k < 4; k++) {
    printf("annulus %2d x %2d: max relative error %.3e", 2 << k, 2 << k, e[k]);
    if (k) printf("  order %.3f", log(e[k - 1] / e[k]) / log(2.0));
    printf("\n");
  }
  const double order = log(e[2] / e[3]) / log(2.0);
  CHECK(order > 1.8 && order < 2.3);
  CHECK(e[3] < 2e-3);
}

/* The five-pad pad of paper 000 (half model, patch 7 x 3 back-face nodes). */
static void pad_params(tpjb_solid_params *p) {
  five_pad_params(p);
  p->patch_theta = 3.2 * p->arc / 40; /* columns 17..23 */
  p->patch_z = 2.5 * 0.028 / 10;      /* rows 0..2 */
}

/* 3. Pad heated uniformly on the face, very conductive (Biot number
 * h t/k = 1e-5): the body is isothermal at the lumped steady value
 * Ts + Q/(h A), A the convecting area of the meshed (polygonal) pad: back
 * face less the 6 x 2 faces of the pivot patch, both ends, the side
 * z = L/2 (z = 0 is the symmetry plane). */
static void test_uniform_pad(void) {
  tpjb_solid_params p;
  pad_params(&p);
  p.body.k = 1e5;
  tpjb_solid *s = NULL;
  CHECK_STATUS(tpjb_solid_create(&p, ctx, &s), 0);
  const double q = 5e3, Ts = 313.15, h = p.h_conv;
  const int nc = p.n_theta * p.n_z;
  double *qf = malloc(sizeof(double) * nc), *Tf = malloc(sizeof(double) * nc);
  for (int c = 0; c < nc; c++) qf[c] = q;
  CHECK_STATUS(tpjb_solid_thermal(s, qf, Ts, Tf, ctx), 0);
  const double dth = p.arc / p.n_theta, Rf = p.R_face, Rb = Rf + p.thickness;
  const double Lm = 0.5 * p.length, dz = Lm / p.n_z;
  const double back = p.n_theta * 2 * Rb * sin(0.5 * dth) * Lm -
                      6 * 2 * dz * 2 * Rb * sin(0.5 * dth);
  const double ends = 2 * p.thickness * Lm;
  const double side = p.n_theta * 0.5 * (Rb * Rb - Rf * Rf) * sin(dth);
  const double Q = q * p.n_theta * 2 * Rf * sin(0.5 * dth) * Lm;
  const double Tl = Ts + Q / (h * (back + ends + side));
  const tpjb_solid_stats *st = tpjb_solid_stats_of(s);
  CHECK(st->patch_nodes == 7 * 3);
  CHECK_CLOSE(st->heat_in, Q, 1e-12, 0);
  double dmax = 0.0;
  for (int c = 0; c < nc; c++) dmax = fmax(dmax, fabs(Tf[c] - Tl));
  printf("uniform pad: T_face %.6f K, lumped %.6f K, max |dT| %.2e K\n", Tf[0],
         Tl, dmax);
  CHECK_CLOSE(dmax / (Tl - Ts), 0.0, 0, 1e-4);
  free(qf);
  free(Tf);
  tpjb_solid_destroy(&s);
}

/* 4. Heat balance, face and point temperatures, capacity on the steel pad
 * with a film-like flux rising along the arc. */
static void test_balance(void) {
  tpjb_solid_params p;
  pad_params(&p);
  p.babbitt_thickness = 0.0015;
  tpjb_solid *s = NULL;
  CHECK_STATUS(tpjb_solid_create(&p, ctx, &s), 0);
  const int nc = p.n_theta * p.n_z;
  double *qf = malloc(sizeof(double) * nc), *Tf = malloc(sizeof(double) * nc);
  for (int iz = 0; iz < p.n_z; iz++)
    for (int it = 0; it < p.n_theta; it++) {
      const double x = (it + 0.5) / p.n_theta, z = (iz + 0.5) / p.n_z;
      qf[it + p.n_theta * iz] = 4e4 * (0.2 + x * x) * (1.2 - z * z) - 5e3;
    }
  CHECK_STATUS(tpjb_solid_thermal(s, qf, 313.15, Tf, ctx), 0);
  const tpjb_solid_stats *st = tpjb_solid_stats_of(s);
  printf("balance: heat in %.9g W, out %.9g W, rel diff %.2e\n", st->heat_in,
         st->heat_out, fabs(st->heat_in - st->heat_out) / st->heat_in);
  CHECK_CLOSE(st->heat_out, st->heat_in, 1e-10, 0);
  const double *T = tpjb_solid_node_temperature(s);
  /* T_face is the mean of the cell's 4 face nodes = the interpolant at the
   * cell centre */
  const int it = 13, iz = 4, c = it + p.n_theta * iz;
  const double dth = p.arc / p.n_theta, dz = 0.5 * p.length / p.n_z;
  CHECK_CLOSE(tpjb_solid_temperature_at(s, (it + 0.5) * dth, p.R_face,
                                        (iz + 0.5) * dz),
              Tf[c], 1e-14, 0);
  double th, r, z;
  const int n = 7 + 41 * (3 + 6 * 5);
  tpjb_solid_node_position(s, n, &th, &r, &z);
  CHECK_CLOSE(tpjb_solid_temperature_at(s, th, r, z), T[n], 1e-14, 0);
  CHECK_CLOSE(r, p.R_face + 0.0015 + 2 * (0.019 - 0.0015) / 4, 1e-14, 0);
  /* babbitt: one layer (round(5 x 1.5 / 19) = 0 -> at least 1) */
  tpjb_solid_node_position(s, 41, &th, &r, &z);
  CHECK_CLOSE(r, p.R_face + 0.0015, 1e-14, 0);
  /* capacity: sum of the consistent matrix = int rho c dV */
  const int *Ap, *Ai;
  const double *Cx;
  const int nn = tpjb__solid_capacity(s, &Ap, &Ai, &Cx);
  double sum = 0.0;
  for (int j = 0; j < nn; j++)
    for (int q = Ap[j]; q < Ap[j + 1]; q++) sum += (Ai[q] == j ? 1 : 2) * Cx[q];
  const double Rf = p.R_face, Rb = Rf + 0.019, Ri = Rf + 0.0015;
  const double vb = p.n_theta * 0.5 * (Ri * Ri - Rf * Rf) * sin(dth) * 0.028,
               vs = p.n_theta * 0.5 * (Rb * Rb - Ri * Ri) * sin(dth) * 0.028;
  CHECK_CLOSE(sum, vb * p.babbitt.rho * p.babbitt.c + vs * p.body.rho * p.body.c,
              1e-12, 0);
  free(qf);
  free(Tf);
  tpjb_solid_destroy(&s);
}

/* 5. Invalid input: messages carry the values. */
static void test_errors(void) {
  tpjb_solid_params p;
  pad_params(&p);
  tpjb_solid *s = NULL;
  p.h_conv = 0.0;
  CHECK_STATUS(tpjb_solid_create(&p, ctx, &s), TPJB_ERR_INPUT);
  CHECK(strstr(tpjb_ctx_message(ctx), "no convecting surface") != NULL);
  CHECK(s == NULL);
  pad_params(&p);
  p.body.nu = 0.5;
  CHECK_STATUS(tpjb_solid_create(&p, ctx, &s), TPJB_ERR_INPUT);
  CHECK(strstr(tpjb_ctx_message(ctx), "nu = 0.5") != NULL);
  pad_params(&p);
  p.babbitt_thickness = 0.02;
  CHECK_STATUS(tpjb_solid_create(&p, ctx, &s), TPJB_ERR_INPUT);
  pad_params(&p);
  p.n_r = 0;
  CHECK_STATUS(tpjb_solid_create(&p, ctx, &s), TPJB_ERR_INPUT);
  pad_params(&p);
  CHECK_STATUS(tpjb_solid_create(&p, ctx, &s), 0);
  CHECK_STATUS(tpjb_solid_check_reduction(s, tpjb_solid_node_temperature(s),
                                          300.0, ctx),
               TPJB_ERR_INPUT);
  tpjb_solid_destroy(&s);
  CHECK(s == NULL);
  tpjb_solid_destroy(&s);
  tpjb_solid_destroy(NULL);
}

int main(void) {
  tpjb_ctx_create(NULL, &ctx);
  test_slab();
  test_annulus();
  test_uniform_pad();
  test_balance();
  test_errors();
  tpjb_ctx_destroy(&ctx);
  return test_report("test_solid_thermal");
}
