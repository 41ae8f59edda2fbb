/* Pad body on the pivot's contact springs (src/solid, support CONTACT,
 * docs/theory/solid.md §3 S13b-S13c): an exact patch test of a block on
 * springs, the rigid-block limit of a pad (the spring compression F/K, not
 * in the face displacement), the stiffness update without refactorization
 * against a fresh factorization, and the bending over a soft support
 * against the rigid patch. */
#include <math.h>
#include <stdlib.h>

#include "five_pad.h"
#include "solid/solid_internal.h"
#include "test.h"

static tpjb_ctx *ctx;

/* ---- 1. block on springs over its whole back face ---------------------
 * Box 100 x 20 x 50 mm (x along the face, y through the thickness, face
 * y = 0, back y = t), uniform pressure p on the face, springs of total
 * stiffness K over the back face with area shares. The exact solution is
 * linear, so the trilinear elements reproduce it to round-off: uniaxial
 * stress sigma_yy = -p, u_y = delta + (p/E)(t - y) with the spring
 * compression delta = p A / K, u_x = nu p/E (x - x_P), u_z = nu p/E (z - z_P)
 * about the tangentially held node P. Returned: delta, and the face
 * displacement without it, p t / E, at every cell; the nodal field
 * without delta. Then the stiffness changed to 2.5 K (low-rank update,
 * no refactorization) gives p A/(2.5 K) with the same elastic field. */
/* The pad on Winkler springs of 1e8 N/m in all, their stiffness variable
 * (updated without refactorization). */
static void on_springs(tpjb_solid_params *p) {
  p->support = TPJB_SOLID_SUPPORT_CONTACT;
  p->support_stiffness = 1e8;
  p->support_variable = 1;
}

static void test_block(void) {
  tpjb_solid_params p;
  tpjb_solid_params_default(&p);
  p.thickness = 0.02;
  p.length = 0.05;
  p.n_theta = 8;
  p.n_r = 3;
  p.n_z = 4;
  p.pivot_frac = 0.5;
  p.patch_theta = 1.0; /* the whole back face */
  p.patch_z = 1.0;
  on_springs(&p);
  tpjb__solid_options o;
  tpjb__solid_options_default(&o);
  o.box = 1;
  o.box_lx = 0.1;
  tpjb_solid *s = NULL;
  CHECK_STATUS(tpjb__solid_create_ex(&p, &o, ctx, &s), 0);
  const int nc = p.n_theta * p.n_z;
  double *pr = malloc(sizeof(double) * nc), *w = malloc(sizeof(double) * nc);
  const double P = 2e6, E = p.body.E, nu = p.body.nu, A = o.box_lx * p.length;
  for (int c = 0; c < nc; c++) pr[c] = P;
  const double Ks[2] = {1e8, 2.5e8};
  for (int pass = 0; pass < 2; pass++) {
    const long f0 = tpjb_solid_stats_of(s)->factorizations;
    CHECK_STATUS(tpjb_solid_set_support_stiffness(s, Ks[pass], ctx), 0);
    CHECK(tpjb_solid_stats_of(s)->factorizations == f0); /* factorized once */
    CHECK_STATUS(tpjb_solid_deform(s, pr, 293.15, w, ctx), 0);
    const tpjb_solid_stats *ss = tpjb_solid_stats_of(s);
    const double delta = P * A / Ks[pass];
    printf("block on springs K = %.3g N/m: deflection %.12g um (exact "
           "%.12g), force %.10g N (%.10g), w %.10g um (exact %.10g)\n",
           Ks[pass], 1e6 * ss->support_deflection, 1e6 * delta,
           ss->support_force, P * A, 1e6 * w[0], 1e6 * P * p.thickness / E);
    CHECK_CLOSE(ss->support_deflection, delta, 1e-10, 0);
    CHECK_CLOSE(ss->support_force, P * A, 1e-10, 0);
    double ew = 0.0, eu = 0.0;
    for (int c = 0; c < nc; c++)
      ew = fmax(ew, fabs(w[c] - P * p.thickness / E));
    const double *u = tpjb__solid_node_displacement_local(s);
    const int nn = tpjb_solid_stats_of(s)->nodes;
    for (int n = 0; n < nn; n++) {
      double x, y, z;
      tpjb_solid_node_position(s, n, &x, &y, &z);
      const double ex[3] = {P / E * (p.thickness - y),      /* u_y */
                            nu * P / E * (x - 0.05),        /* u_x */
                            nu * P / E * (z - 0.0)};        /* u_z */
      for (int k = 0; k < 3; k++) eu = fmax(eu, fabs(u[3 * n + k] - ex[k]));
    }
    printf("  max error: face w %.3g m, nodal field %.3g m (of %.3g m)\n", ew,
           eu, P * p.thickness / E);
    /* round-off of the solve, whose unknowns are of the size of delta */
    CHECK(ew <= 1e-10 * delta);
    CHECK(eu <= 1e-10 * delta);
  }
  free(pr);
  free(w);
  tpjb_solid_destroy(&s);
}

/* ---- 2-4. a five-pad pad on its pivot -------------------------------- */
/* Radial resultant along the pivot direction of a uniform pressure on the
 * polygonal face (flat chord facets of width 2 R sin(dtheta/2)): the
 * reference of the spring force. */
static double radial_resultant(const tpjb_solid_params *p, double P) {
  const double dth = p->arc / p->n_theta, tc = p->pivot_frac * p->arc;
  const double dz = (p->half ? 0.5 : 1.0) * p->length / p->n_z;
  double F = 0.0;
  for (int i = 0; i < p->n_theta; i++)
    F += P * 2.0 * p->R_face * sin(0.5 * dth) * dz * p->n_z *
         cos((i + 0.5) * dth - tc);
  return F;
}

/* 2. Rigid-block limit: a pad 1e4 times stiffer than steel on springs of
 * K = 1e8 N/m (modelled half) under a uniform 2 MPa. Equilibrium of the
 * whole body makes the spring force the load's radial resultant F exactly
 * (the tangential reaction at the pivot node vanishes by symmetry), so
 * the compression is F/K for any pad, to the round-off of a system whose
 * stiffnesses span E L / K ~ 1e7 (1e-7 asserted); the pad's own
 * deformation is ~K/(E L) ~ 1e-6 of it, and the face displacement passed
 * to the film must not contain the compression: max |w| < 1e-4 F/K. The
 * stiffness changed by the update (2 K, 0.3 K): F/K again. */
static void test_rigid_block(void) {
  tpjb_solid_params p;
  five_pad_params(&p);
  p.body.E *= 1e4;
  on_springs(&p);
  tpjb_solid *s = NULL;
  CHECK_STATUS(tpjb_solid_create(&p, ctx, &s), 0);
  const int nc = p.n_theta * p.n_z;
  double *pr = malloc(sizeof(double) * nc), *w = malloc(sizeof(double) * nc);
  const double P = 2e6, F = radial_resultant(&p, P);
  for (int c = 0; c < nc; c++) pr[c] = P;
  CHECK_STATUS(tpjb_solid_deform(s, pr, 293.15, w, ctx), 0);
  const tpjb_solid_stats *ss = tpjb_solid_stats_of(s);
  double wmax = 0.0;
  for (int c = 0; c < nc; c++) wmax = fmax(wmax, fabs(w[c]));
  printf("rigid block: spring deflection %.10g um, F/K %.10g um (F %.6g "
         "N); max |w| to the film %.3g um; patch nodes %d\n",
         1e6 * ss->support_deflection, 1e6 * F / p.support_stiffness, F,
         1e6 * wmax, ss->patch_nodes);
  CHECK_CLOSE(ss->support_deflection, F / p.support_stiffness, 1e-7, 0);
  CHECK(wmax < 1e-4 * F / p.support_stiffness);
  const double K2[2] = {2e8, 3e7};
  for (int k = 0; k < 2; k++) {
    CHECK_STATUS(tpjb_solid_set_support_stiffness(s, K2[k], ctx), 0);
    CHECK_STATUS(tpjb_solid_deform(s, pr, 293.15, w, ctx), 0);
    const double d_upd = tpjb_solid_stats_of(s)->support_deflection;
    printf("  K %.3g: update deflection %.10g um, F/K %.10g um\n", K2[k],
           1e6 * d_upd, 1e6 * F / K2[k]);
    CHECK_CLOSE(d_upd, F / K2[k], 1e-7, 0);
  }
  free(pr);
  free(w);
  tpjb_solid_destroy(&s);
}

/* 2b. The update (Sherman-Morrison-Woodbury on the one factorization)
 * against a fresh factorization at the new stiffness, steel pad, a
 * pressure with a moment about the pivot: the same face displacement to
 * 1e-9 of its size. */
static void pressure_field(const tpjb_solid_params *p, double *pr) {
  for (int i = 0; i < p->n_theta; i++)
    for (int j = 0; j < p->n_z; j++) {
      const double x = (i + 0.5) / p->n_theta, z = (j + 0.5) / p->n_z;
      pr[i + p->n_theta * j] = 4e6 * x * (1 - x) / pow(3 - 2 * x, 3) *
                               cos(0.5 * TPJB_PI * z);
    }
}

static void test_update(void) {
  tpjb_solid_params p;
  five_pad_params(&p);
  on_springs(&p);
  tpjb_solid *s = NULL;
  CHECK_STATUS(tpjb_solid_create(&p, ctx, &s), 0);
  const int nc = p.n_theta * p.n_z;
  double *pr = malloc(sizeof(double) * nc), *w = malloc(sizeof(double) * nc),
         *w2 = malloc(sizeof(double) * nc);
  pressure_field(&p, pr);
  const double K2[2] = {5e8, 2e7};
  for (int k = 0; k < 2; k++) {
    const long f0 = tpjb_solid_stats_of(s)->factorizations;
    CHECK_STATUS(tpjb_solid_set_support_stiffness(s, K2[k], ctx), 0);
    CHECK_STATUS(tpjb_solid_deform(s, pr, 293.15, w, ctx), 0);
    CHECK(tpjb_solid_stats_of(s)->factorizations == f0);
    const double d_upd = tpjb_solid_stats_of(s)->support_deflection;
    tpjb_solid_params q = p;
    q.support_stiffness = K2[k];
    q.support_variable = 0;
    tpjb_solid *s2 = NULL;
    CHECK_STATUS(tpjb_solid_create(&q, ctx, &s2), 0);
    CHECK_STATUS(tpjb_solid_deform(s2, pr, 293.15, w2, ctx), 0);
    double e = 0.0, m = 0.0;
    for (int c = 0; c < nc; c++) {
      e = fmax(e, fabs(w[c] - w2[c]));
      m = fmax(m, fabs(w2[c]));
    }
    printf("update to K %.3g: deflection %.10g um (fresh %.10g um), w "
           "difference %.3g of %.3g m\n", K2[k], 1e6 * d_upd,
           1e6 * tpjb_solid_stats_of(s2)->support_deflection, e, m);
    CHECK_CLOSE(d_upd, tpjb_solid_stats_of(s2)->support_deflection, 1e-9, 0);
    CHECK(e <= 1e-9 * m);
    tpjb_solid_destroy(&s2);
  }
  free(pr);
  free(w);
  free(w2);
  tpjb_solid_destroy(&s);
}

/* 3. Bending over the support: a steel pad under a uniform 2 MPa. On the
 * rigid patch the back face is clamped over the patch (its radial
 * displacement there is 0) and only the arms bend; on springs the back
 * face also bends over the patch: the radial displacement of the patch
 * centre against the mean of the patch's two theta edges (mid-length),
 * exactly 0 on the rigid patch, grows as the springs soften (for soft
 * springs like 1/K: the spring pressure follows the curvature). The
 * crowning of the face is larger in magnitude on springs than on the
 * rigid patch. */
static void test_soft_support(void) {
  tpjb_solid_params p;
  five_pad_params(&p);
  const int nc = p.n_theta * p.n_z;
  double *pr = malloc(sizeof(double) * nc);
  for (int c = 0; c < nc; c++) pr[c] = 2e6;
  double crown[4], bend[4];
  const double Ks[3] = {1e12, 1e9, 1e8};
  for (int k = 0; k < 4; k++) {
    tpjb_solid_params q = p;
    if (k > 0) {
      q.support = TPJB_SOLID_SUPPORT_CONTACT;
      q.support_stiffness = Ks[k - 1];
    }
    tpjb_solid *s = NULL;
    CHECK_STATUS(tpjb_solid_create(&q, ctx, &s), 0);
    CHECK_STATUS(tpjb_solid_deform(s, pr, 293.15, NULL, ctx), 0);
    crown[k] = tpjb_solid_stats_of(s)->crowning;
    /* back face at mid-length: patch centre and edges (node indices) */
    const int n1 = q.n_theta + 1, itc = q.n_theta / 2;
    const double dth = q.arc / q.n_theta;
    const int ie = (int)floor(fmax(q.patch_theta, dth) / dth + 1e-9);
    const double *u = tpjb__solid_node_displacement_local(s);
    const int nb = n1 * q.n_r; /* back face, iz = 0 (mid-plane) */
    bend[k] = u[3 * (nb + itc)] -
              0.5 * (u[3 * (nb + itc - ie)] + u[3 * (nb + itc + ie)]);
    printf("%s%-8.3g crowning %.6g um, bending over the patch %.4g um, w "
           "in [%.4g, %.4g] um\n", k ? "springs K = " : "rigid patch ",
           k ? Ks[k - 1] : 0.0, 1e6 * crown[k], 1e6 * bend[k],
           1e6 * tpjb_solid_stats_of(s)->w_min,
           1e6 * tpjb_solid_stats_of(s)->w_max);
    tpjb_solid_destroy(&s);
  }
  CHECK(bend[0] == 0.0);
  for (int k = 0; k < 3; k++) CHECK(fabs(bend[k + 1]) > fabs(bend[k]));
  CHECK(fabs(crown[3]) > fabs(crown[0]));
  free(pr);
}

/* 4. MODAL on springs: the reduced stiffness follows the update
 * (Phi^T K Phi = I + dK (P^T Phi)^T S (P^T Phi)); the reduced face
 * displacement against the full solve at the new stiffness. */
static void test_modal(void) {
  tpjb_solid_params p;
  five_pad_params(&p);
  on_springs(&p);
  p.reduction = TPJB_SOLID_MODAL;
  tpjb_solid *s = NULL;
  CHECK_STATUS(tpjb_solid_create(&p, ctx, &s), 0);
  const int nc = p.n_theta * p.n_z;
  double *pr = malloc(sizeof(double) * nc);
  pressure_field(&p, pr);
  const double Ks[2] = {1e8, 4e8};
  for (int k = 0; k < 2; k++) {
    CHECK_STATUS(tpjb_solid_set_support_stiffness(s, Ks[k], ctx), 0);
    CHECK_STATUS(tpjb_solid_check_reduction(s, pr, 293.15, ctx), 0);
    printf("modal on springs K = %.3g: error %.3g\n", Ks[k],
           tpjb_solid_stats_of(s)->modal_error);
    CHECK(tpjb_solid_stats_of(s)->modal_error < 0.02);
  }
  free(pr);
  tpjb_solid_destroy(&s);
}

int main(void) {
  if (tpjb_ctx_create(NULL, &ctx)) return 1;
  test_block();
  test_rigid_block();
  test_update();
  test_soft_support();
  test_modal();
  tpjb_ctx_destroy(&ctx);
  return test_report("test_solid_support");
}
