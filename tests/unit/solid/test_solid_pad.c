/* Thermo-elastic pad (src/solid): thermal bending against the exact
 * stress-free field and the analytic curvature alpha dT / t, the rigid
 * pivot patch, pressure loads, the MODAL reduction against the full solve
 * (docs/theory/solid.md §8-§9). */
#include <stdlib.h>

#include "five_pad.h"
#include "solid/solid_internal.h"
#include "test.h"

static tpjb_ctx *ctx;

/* ---- 1. exact thermal bending ------------------------------------------
 * A temperature linear in the Cartesian coordinates, T = T_ref + theta(x),
 * theta = theta0 + g . x, gives the thermal strain alpha theta I, which is
 * compatible: the body deforms stress-free with
 *   u = alpha (theta0 x + (g . x) x - |x|^2 g / 2) + rigid motion,
 * a change of curvature of every fibre of alpha |g|.  On a statically
 * determinate support (node A on the back face at the pivot fixed, node B
 * on the face above it held tangentially, z = 0 symmetric) the FE field
 * must converge to it.  g along the pad's centre radius with g = -dT/t:
 * the face dT hotter than the back. */
typedef struct { int nt, nr; } sup_ctx;
static int isostatic(void *user, int it, int ir, int iz, const double x[3]) {
  const sup_ctx *sc = user;
  (void)x;
  int m = iz == 0 ? 4 : 0;
  if (iz == 0 && it == sc->nt / 2 && ir == sc->nr) m |= 7;
  if (iz == 0 && it == sc->nt / 2 && ir == 0) m |= 2;
  return m;
}

static void exact_u(const double *x, const double g[3], double th0,
                    double alpha, double u[3]) {
  const double gx = g[0] * x[0] + g[1] * x[1] + g[2] * x[2],
               x2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
  for (int c = 0; c < 3; c++)
    u[c] = alpha * (th0 * x[c] + gx * x[c] - 0.5 * x2 * g[c]);
}

static void test_thermal_bending_exact(int nt, int nr, double *err,
                                       double *crown, double *crown_exact) {
  tpjb_solid_params p;
  five_pad_params(&p);
  p.n_theta = nt;
  p.n_r = nr;
  sup_ctx sc = {nt, nr};
  tpjb__solid_options o;
  tpjb__solid_options_default(&o);
  o.fix = isostatic;
  o.user = &sc;
  tpjb_solid *s = NULL;
  CHECK_STATUS(tpjb__solid_create_ex(&p, &o, ctx, &s), 0);
  const double Tref = 313.15, dT = 20.0, t = p.thickness, al = p.body.alpha;
  const double tc = 0.5 * p.arc, Rb = p.R_face + t;
  const double g[3] = {-dT / t * cos(tc), -dT / t * sin(tc), 0.0};
  const double th0 = dT / t * Rb; /* theta = 0 on the back face at tc */
  const int nn = tpjb_solid_stats_of(s)->nodes;
  double *T = malloc(sizeof(double) * nn), *X = malloc(sizeof(double) * 3 * nn);
  for (int n = 0; n < nn; n++) {
    double th, r, z;
    tpjb_solid_node_position(s, n, &th, &r, &z);
    double *x = &X[3 * n];
    x[0] = r * cos(th);
    x[1] = r * sin(th);
    x[2] = z;
    T[n] = Tref + th0 + g[0] * x[0] + g[1] * x[1];
  }
  tpjb__solid_set_temperature(s, T);
  const int nc = nt * p.n_z;
  double *pz = calloc(nc, sizeof(double)), *w = calloc(nc, sizeof(double));
  CHECK_STATUS(tpjb_solid_deform(s, pz, Tref, w, ctx), 0);
  /* exact field with the rigid motion of the support: c + omega z x x */
  const int A = nt / 2 + (nt + 1) * nr, B = nt / 2;
  double uA[3], uB[3];
  exact_u(&X[3 * A], g, th0, al, uA);
  exact_u(&X[3 * B], g, th0, al, uB);
  const double eth[2] = {-sin(tc), cos(tc)}; /* theta direction at A, B */
  const double dx = X[3 * B] - X[3 * A], dy = X[3 * B + 1] - X[3 * A + 1];
  /* (u_B - u_A + omega (-dy, dx)) . eth = 0 */
  const double om = -((uB[0] - uA[0]) * eth[0] + (uB[1] - uA[1]) * eth[1]) /
                    (-dy * eth[0] + dx * eth[1]);
  const double cx = -uA[0] + om * X[3 * A + 1], cy = -uA[1] - om * X[3 * A];
  const double *uc = tpjb_solid_node_displacement(s);
  double emax = 0.0, umax = 0.0, ur_face[3] = {0, 0, 0};
  for (int n = 0; n < nn; n++) {
    double ue[3];
    const double *x = &X[3 * n];
    exact_u(x, g, th0, al, ue);
    ue[0] += cx - om * x[1];
    ue[1] += cy + om * x[0];
    for (int c = 0; c < 3; c++) {
      emax = fmax(emax, fabs(uc[3 * n + c] - ue[c]));
      umax = fmax(umax, fabs(ue[c]));
    }
    if (n < nt + 1 && (n == 0 || n == nt / 2 || n == nt)) { /* face, z = 0 */
      double th, r, z;
      tpjb_solid_node_position(s, n, &th, &r, &z);
      ur_face[n == 0 ? 0 : n == nt ? 2 : 1] = ue[0] * cos(th) + ue[1] * sin(th);
    }
  }
  *err = emax / umax;
  *crown = tpjb_solid_stats_of(s)->crowning;
  *crown_exact = ur_face[1] - 0.5 * (ur_face[0] + ur_face[2]);
  free(T);
  free(X);
  free(pz);
  free(w);
  tpjb_solid_destroy(&s);
}

static void test_thermal_bending(void) {
  double e[3], c[3], ce = 0.0;
  for (int k = 0; k < 3; k++)
    test_thermal_bending_exact(20 << k, 2 + 2 * k, &e[k], &c[k], &ce);
  /* analytic: w_face(psi) = alpha (theta0 R_f - G R_f^2 cos(psi) / 2) +
   * c_n cos(psi) with the support's c_n = -alpha G R_b^2 / 2 (G = dT/t):
   * crowning = -(alpha dT / t) (R_b^2 + R_f^2)/2 (1 - cos(arc/2)), the
   * curvature change alpha dT / t seen from the pivot (thin-beam limit
   * -(alpha dT/t) R^2 (1 - cos(arc/2))) */
  tpjb_solid_params p;
  five_pad_params(&p);
  const double Rf = p.R_face, Rb = Rf + p.thickness;
  const double beam = -(1 - cos(0.5 * p.arc)) * 0.5 * (Rb * Rb + Rf * Rf) *
                      p.body.alpha * 20.0 / p.thickness;
  for (int k = 0; k < 3; k++)
    printf("thermal bending %d x %d: max |u - u_exact| / max|u| = %.3e, "
           "crowning %.6e m (exact field %.6e, formula %.6e)\n",
           20 << k, 2 + 2 * k, e[k], c[k], ce, beam);
  CHECK(e[2] < 2e-3);
  CHECK(e[2] < e[1] && e[1] < e[0]);
  CHECK_CLOSE(c[2], ce, 1e-3, 0);
  CHECK_CLOSE(ce, beam, 1e-10, 0);
}

/* ---- 2. through-thickness gradient on a thin pad, rigid pivot patch ----
 * T = T_ref + dT (R_b - r)/t (face dT hotter, back at T_ref).  In thin
 * curved-beam theory each fibre's curvature changes by alpha dT / t and,
 * with no load, the pad beyond the patch is stress-free: the patch (held
 * over the full width and 2 theta_a of arc, many thicknesses long) clamps
 * the pad, and beyond its edge the back face becomes the circle of radius
 * R_b + alpha dT R_b^2 / t tangent at the edge:
 *   crowning = -(alpha dT / t) R_b^2 (1 - cos(arc/2 - theta_a)). */
static void test_patch_crowning(double t, int nt, int nr, double *crown,
                                double *ref) {
  tpjb_solid_params p;
  five_pad_params(&p);
  p.thickness = t;
  p.length = 2 * t;
  p.n_z = 2;
  p.n_theta = nt;
  p.n_r = nr;
  const double dth = p.arc / nt;
  p.patch_theta = 4.0 * TPJB_PI / 180.0;
  p.patch_z = 0.5 * p.length;
  tpjb_solid *s = NULL;
  CHECK_STATUS(tpjb_solid_create(&p, ctx, &s), 0);
  const int nn = tpjb_solid_stats_of(s)->nodes;
  const double Tref = 313.15, dT = 10.0, Rb = p.R_face + t;
  double *T = malloc(sizeof(double) * nn);
  for (int n = 0; n < nn; n++) {
    double th, r, z;
    tpjb_solid_node_position(s, n, &th, &r, &z);
    T[n] = Tref + dT * (Rb - r) / t;
  }
  tpjb__solid_set_temperature(s, T);
  const int nc = nt * p.n_z;
  double *pz = calloc(nc, sizeof(double)), *w = calloc(nc, sizeof(double));
  CHECK_STATUS(tpjb_solid_deform(s, pz, Tref, w, ctx), 0);
  const double tha = floor(p.patch_theta / dth + 1e-9) * dth;
  *crown = tpjb_solid_stats_of(s)->crowning;
  *ref = -(p.body.alpha * dT / t) * Rb * Rb * (1 - cos(0.5 * p.arc - tha));
  free(T);
  free(pz);
  free(w);
  tpjb_solid_destroy(&s);
}

static void test_patch(void) {
  const double ts[3] = {0.0028, 0.0014, 0.0007};
  double r[3];
  for (int k = 0; k < 3; k++) {
    double c, ref;
    test_patch_crowning(ts[k], 160, 2, &c, &ref);
    r[k] = c / ref;
    printf("patch crowning t/R = %.3f: %.6e m, thin clamped beam %.6e m, "
           "ratio %.5f\n", ts[k] / 0.070124, c, ref, r[k]);
  }
  /* the material over the patch's edge still bends: the effective clamp
   * edge lies about one thickness inside the patch, an O(t) excess that
   * about halves with t; extrapolated to t -> 0 (Richardson with
   * r = r0 + a t + b t^2 on the three thicknesses) the crowning is the
   * thin clamped beam's */
  const double d1 = r[0] - r[1], d2 = r[1] - r[2];
  const double r0 = r[2] - 5.0 / 3.0 * d2 + d1 / 3.0;
  printf("patch crowning: excess ratio %.3f, extrapolated ratio %.5f\n",
         d1 / d2, r0);
  CHECK(d1 / d2 > 1.5 && d1 / d2 < 2.5);
  CHECK_CLOSE(r0, 1.0, 0.02, 0);
  CHECK(r[2] > 1.0 && r[2] < 1.06);
}

/* ---- 3. MODAL against FULL ----------------------------------------------
 * The five-pad pad (40 x 5 x 20, half) with a film-like load: a pressure
 * hump peaking at 2/3 of the arc, parabolic in z (zero on the side), and
 * the temperature of a face flux rising along the arc (T_ref = sink). */
static void film_loads(const tpjb_solid_params *p, double *pr, double *q) {
  /* p: the short-bearing-like x (1 - x) / h^3 with h = 3 - 2 x (a
   * converging wedge, peak near 70 % of the arc), cos(pi z / 2) across;
   * q: exp(1.5 x) (1 - 0.3 z^2); neither in the span of the basis */
  for (int iz = 0; iz < p->n_z; iz++)
    for (int it = 0; it < p->n_theta; it++) {
      const double x = (it + 0.5) / p->n_theta, z = (iz + 0.5) / p->n_z;
      const double h = 3.0 - 2.0 * x;
      pr[it + p->n_theta * iz] =
          3e6 * 2.9 * x * (1 - x) / (h * h * h) * cos(0.5 * TPJB_PI * z);
      q[it + p->n_theta * iz] = 3e3 * exp(1.5 * x) * (1 - 0.3 * z * z);
    }
}

static double modal_error(int n_modes, int pressure, int thermal,
                          int balanced, double *wmax) {
  tpjb_solid_params p;
  five_pad_params(&p);
  p.n_z = 20;
  if (balanced) { /* pivot under the pressure centre: no moment on the patch */
    double *pr = malloc(sizeof(double) * 800), *q = malloc(sizeof(double) * 800);
    film_loads(&p, pr, q);
    double f = 0.0, m = 0.0;
    for (int c = 0; c < 800; c++) {
      f += pr[c];
      m += pr[c] * ((c % 40) + 0.5) / 40.0;
    }
    p.pivot_frac = m / f;
    free(pr);
    free(q);
  }
  p.reduction = TPJB_SOLID_MODAL;
  p.n_modes = n_modes;
  tpjb_solid *s = NULL;
  CHECK_STATUS(tpjb_solid_create(&p, ctx, &s), 0);
  const int nc = p.n_theta * p.n_z;
  double *pr = malloc(sizeof(double) * nc), *q = malloc(sizeof(double) * nc);
  film_loads(&p, pr, q);
  if (!pressure)
    for (int c = 0; c < nc; c++) pr[c] = 0.0;
  if (thermal) CHECK_STATUS(tpjb_solid_thermal(s, q, 313.15, NULL, ctx), 0);
  CHECK_STATUS(tpjb_solid_check_reduction(s, pr, 313.15, ctx), 0);
  const tpjb_solid_stats *st = tpjb_solid_stats_of(s);
  *wmax = fmax(fabs(st->w_max), fabs(st->w_min));
  const double e = st->modal_error;
  printf("modal %2d modes (%d kept), pivot %.3f %s%s: max |w_modal - w_full| / max |w| "
         "= %.3e (max |w| %.3e m, crowning %.3e m, setup %.3f s)\n",
         n_modes, st->modes, p.pivot_frac, pressure ? "pressure " : "", thermal ? "thermal" : "",
         e, *wmax, st->crowning, st->setup_time);
  free(pr);
  free(q);
  tpjb_solid_destroy(&s);
  return e;
}

static void test_modal(void) {
  double wm;
  /* stated tolerance of the 16-mode reduction: 0.2 % of max |w| (< 0.1 um
   * on these loads), against the full solve */
  const double eu = modal_error(16, 1, 0, 0, &wm); /* moment on the patch */
  const double ep = modal_error(16, 1, 0, 1, &wm);
  const double et = modal_error(16, 0, 1, 1, &wm);
  const double eb = modal_error(16, 1, 1, 1, &wm);
  const double e32 = modal_error(32, 1, 1, 1, &wm);
  CHECK(eu < 2e-3);
  CHECK(ep < 1.5e-2); /* small, local w (0.9 um): 0.01 um absolute */
  CHECK(et < 2e-3);
  CHECK(eb < 2e-3);
  CHECK(e32 < 0.2 * eb);
}

/* ---- 4. pads sharing one factorization ----------------------------------
 * create_like gives the same answers as an independent create, with its
 * own state, and no factorization. */
static void test_create_like(void) {
  for (int red = 0; red < 2; red++) {
    tpjb_solid_params p;
    five_pad_params(&p);
    p.reduction = red ? TPJB_SOLID_MODAL : TPJB_SOLID_FULL;
    tpjb_solid *a = NULL, *b = NULL, *c = NULL;
    CHECK_STATUS(tpjb_solid_create(&p, ctx, &a), 0);
    CHECK_STATUS(tpjb_solid_create_like(a, ctx, &b), 0);
    CHECK_STATUS(tpjb_solid_create_like(b, ctx, &c), 0);
    const int nc = p.n_theta * p.n_z;
    double *pr = malloc(sizeof(double) * nc), *q = malloc(sizeof(double) * nc);
    double *wa = malloc(sizeof(double) * nc), *wb = malloc(sizeof(double) * nc);
    double *Ta = malloc(sizeof(double) * nc), *Tb = malloc(sizeof(double) * nc);
    film_loads(&p, pr, q);
    CHECK_STATUS(tpjb_solid_thermal(b, q, 313.15, Tb, ctx), 0);
    CHECK_STATUS(tpjb_solid_deform(b, pr, 313.15, wb, ctx), 0);
    /* c: another load, a: the same as b */
    CHECK_STATUS(tpjb_solid_deform(c, q, 313.15, wa, ctx), 0);
    CHECK_STATUS(tpjb_solid_thermal(a, q, 313.15, Ta, ctx), 0);
    CHECK_STATUS(tpjb_solid_deform(a, pr, 313.15, wa, ctx), 0);
    double d = 0.0;
    for (int k = 0; k < nc; k++) d = fmax(d, fabs(wa[k] - wb[k]) + fabs(Ta[k] - Tb[k]));
    CHECK_CLOSE(d, 0.0, 0, 1e-15);
    CHECK(tpjb_solid_stats_of(b)->factorizations == 0);
    CHECK(tpjb_solid_stats_of(b)->solves == (red ? 1 : 2)); /* MODAL: no elastic solve */
    CHECK_CLOSE(tpjb_solid_stats_of(b)->crowning, tpjb_solid_stats_of(a)->crowning, 1e-14, 0);
    tpjb_solid_destroy(&b);
    tpjb_solid_destroy(&c);
    tpjb_solid_destroy(&a);
    free(pr); free(q); free(wa); free(wb); free(Ta); free(Tb);
  }
}

int main(void) {
  tpjb_ctx_create(NULL, &ctx);
  test_thermal_bending();
  test_patch();
  test_modal();
  test_create_like();
  tpjb_ctx_destroy(&ctx);
  return test_report("test_solid_pad");
}
