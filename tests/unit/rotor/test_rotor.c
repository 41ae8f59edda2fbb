/* Unit tests of the rotor module: element matrices against the closed
 * form, symmetry of M, K, C and skew-symmetry of G, mass properties, the
 * static solution (force and moment balance to round-off, the closed-form
 * deflection of a uniform shaft, a statically indeterminate rotor), the
 * invariance of the eigenvalues to a renumbering of the DOFs and to
 * mirroring the rotor, and input errors. */
#include <math.h>
#include <stdlib.h>

#include "test.h"
#include "../../verify/verify_rotor_common.h"

static double asym(int n, const double *A, int skew) {
  double mx = 0.0, d = 0.0;
  for (int i = 0; i < n * n; i++) mx = fmax(mx, fabs(A[i]));
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++)
      d = fmax(d, fabs(A[i * n + j] + (skew ? 1 : -1) * A[j * n + i]));
  return mx > 0 ? d / mx : d;
}

/* a stepped rotor with everything: discs (one offset), a point mass, an
 * added-mass sleeve, three constant supports (one on a pedestal) */
static tpjb_rotor_params *stepped(int mirror) {
  tpjb_rotor_params *p = vr_params();
  static const double len[4] = {0.2, 0.5, 0.6, 0.3}, dia[4] = {0.06, 0.1, 0.12, 0.07};
  static const double din[4] = {0.0, 0.03, 0.0, 0.0};
  const double L = 1.6;
  for (int k = 0; k < 4; k++) {
    int i = mirror ? 3 - k : k;
    vr_section(p, len[i], dia[i], din[i], 3, STEEL_RHO, STEEL_E, STEEL_G);
  }
#define Z(z) (mirror ? L - (z) : (z))
  vr_disc(p, Z(0.45), 30.0, 0.4, 0.22);
  vr_disc(p, Z(0.0), 12.0, 0.10, 0.06);
  p->discs[1].offset = mirror ? 0.05 : -0.05;
  vr_disc(p, Z(1.2), 3.0, 0.0, 0.0); /* point mass */
  p->added[0] = (tpjb_rotor_added){Z(1.0), Z(1.1), 0.2, 0.12, 7800.0};
  if (mirror) {
    double t = p->added[0].from;
    p->added[0].from = p->added[0].to;
    p->added[0].to = t;
  }
  p->n_added = 1;
  tpjb_rotor_support *s;
  s = vr_support(p, Z(0.1), TPJB_SUPPORT_CONSTANT);
  s->K[0][0] = 5e7, s->K[1][1] = 8e7, s->K[0][1] = 1e7, s->K[1][0] = -2e7;
  s->C[0][0] = 2e4, s->C[1][1] = 3e4, s->C[0][1] = 1e3, s->C[1][0] = 1e3;
  s = vr_support(p, Z(0.9), TPJB_SUPPORT_CONSTANT);
  s->K[0][0] = s->K[1][1] = 1e8;
  s->C[0][0] = s->C[1][1] = 1e4;
  s = vr_support(p, Z(1.5), TPJB_SUPPORT_CONSTANT);
  s->K[0][0] = 6e7, s->K[1][1] = 9e7;
  s->C[0][0] = 1e4, s->C[1][1] = 2e4;
  s->has_pedestal = 1;
  s->pedestal = (tpjb_rotor_pedestal){{80.0, 90.0}, {2e8, 3e8}, {5e4, 6e4}};
  p->unbalance[0] = (tpjb_rotor_unbalance){Z(0.45), 1e-4, 0.3};
  p->n_unbalance = 1;
  /* a reflection z -> L - z keeps X, Y and the spin (a pseudovector along
   * z): the same direction and support coefficients */
#undef Z
  return p;
}

static void test_element(void) {
  double L = 0.3, EI = 2.0, kGA = 50.0, Ke[16], Mt[16], Mr[16];
  tpjb_rotor_element(L, EI, kGA, 1.0, 0.1, Ke, Mt, Mr);
  double P = 12 * EI / (kGA * L * L), c = EI / ((1 + P) * L * L * L);
  double R[16] = {12, 6 * L, -12, 6 * L, 6 * L, (4 + P) * L * L, -6 * L,
                  (2 - P) * L * L, -12, -6 * L, 12, -6 * L, 6 * L,
                  (2 - P) * L * L, -6 * L, (4 + P) * L * L};
  for (int i = 0; i < 16; i++) CHECK_CLOSE(Ke[i], c * R[i], 1e-13, 1e-13 * c);
  /* Euler-Bernoulli consistent mass: rho A L / 420 [156 22L 54 -13L ...] */
  tpjb_rotor_element(L, EI, INFINITY, 2.0, 0.0, Ke, Mt, Mr);
  double m = 2.0 * L / 420;
  double Rm[16] = {156, 22 * L, 54, -13 * L, 22 * L, 4 * L * L, 13 * L,
                   -3 * L * L, 54, 13 * L, 156, -22 * L, -13 * L, -3 * L * L,
                   -22 * L, 4 * L * L};
  for (int i = 0; i < 16; i++) CHECK_CLOSE(Mt[i], m * Rm[i], 1e-13, 1e-15);
  tpjb_rotor_disc d;
  tpjb_rotor_disc_geometry(0.4, 0.1, 0.05, 7800.0, &d);
  double mass = 7800.0 * TPJB_PI * (0.04 - 0.0025) * 0.05;
  CHECK_CLOSE(d.mass, mass, 1e-14, 0);
  CHECK_CLOSE(d.Ip, 0.5 * mass * (0.04 + 0.0025), 1e-14, 0);
  CHECK_CLOSE(d.Id, mass * (3 * 0.0425 + 0.0025) / 12, 1e-14, 0);
}

static void test_matrices(tpjb_ctx *ctx) {
  tpjb_rotor_params *p = stepped(0);
  tpjb_rotor *r = NULL;
  CHECK_STATUS(tpjb_rotor_create(p, ctx, &r), 0);
  int n = tpjb_rotor_n_dofs(r);
  CHECK(n == 4 * tpjb_rotor_n_nodes(r) + 2);
  const double *M = tpjb_rotor_matrix(r, TPJB_ROTOR_M);
  const double *K = tpjb_rotor_matrix(r, TPJB_ROTOR_K);
  const double *C = tpjb_rotor_matrix(r, TPJB_ROTOR_C);
  const double *G = tpjb_rotor_matrix(r, TPJB_ROTOR_G);
  printf("stepped rotor: %d nodes, %d DOFs, mass %.6f kg\n",
         tpjb_rotor_n_nodes(r), n, tpjb_rotor_mass(r));
  CHECK(asym(n, M, 0) == 0.0);
  CHECK(asym(n, K, 0) < 1e-15);
  CHECK(asym(n, C, 0) == 0.0);
  CHECK(asym(n, G, 1) == 0.0);
  /* the mass: shaft volumes + discs + sleeve */
  double vol = 0.0;
  for (int k = 0; k < p->n_sections; k++) {
    const tpjb_rotor_section *s = &p->sections[k];
    vol += s->length * TPJB_PI / 4 * (pow(s->outer_diameter, 2) - pow(s->inner_diameter, 2));
  }
  double mass = STEEL_RHO * vol + 30 + 12 + 3 + 7800.0 * 0.1 * TPJB_PI / 4 * (0.04 - 0.0144);
  CHECK_CLOSE(tpjb_rotor_mass(r), mass, 1e-12, 0);
  /* the DOF map */
  int nd = tpjb_rotor_node_at(r, 0.45);
  CHECK(nd >= 0 && fabs(tpjb_rotor_node_z(r, nd) - 0.45) < 1e-12);
  CHECK(tpjb_rotor_dof(r, nd, TPJB_ROTOR_PHIY) == 4 * nd + 3);
  CHECK(tpjb_rotor_support_dof(r, 2, 1, 0) == n - 2);
  CHECK(tpjb_rotor_support_dof(r, 0, 1, 0) == -1);
  /* full system at a speed: Kt, Dt with the supports */
  CHECK_STATUS(tpjb_rotor_set_speed(r, 300.0, ctx), 0);
  double *Kt = malloc(sizeof(double) * n * n), *Dt = malloc(sizeof(double) * n * n);
  CHECK_STATUS(tpjb_rotor_assemble(r, NULL, Kt, Dt, ctx), 0);
  int s0 = tpjb_rotor_support_dof(r, 0, 0, 0);
  CHECK_CLOSE(Kt[s0 * n + s0 + 1] - K[s0 * n + s0 + 1], 1e7, 1e-12, 0);
  CHECK_CLOSE(Kt[(s0 + 1) * n + s0] - K[(s0 + 1) * n + s0], -2e7, 1e-12, 0);
  CHECK_CLOSE(Dt[s0 * n + s0 + 2] - C[s0 * n + s0 + 2], 300.0 * G[s0 * n + s0 + 2], 1e-12, 1e-12);
  free(Kt);
  free(Dt);
  tpjb_rotor_destroy(&r);
  free(p);
}

static void test_static(tpjb_ctx *ctx) {
  /* uniform Timoshenko shaft on two rigid supports: reactions W/2 and the
   * midspan deflection 5 w L^4/(384 EI) + w L^2/(8 kGA) */
  {
    tpjb_rotor_params *p = vr_params();
    const double L = 2.0, D = 0.1;
    vr_section(p, L, D, 0.0, 10, STEEL_RHO, STEEL_E, STEEL_G);
    vr_support(p, 0.0, TPJB_SUPPORT_RIGID);
    vr_support(p, L, TPJB_SUPPORT_RIGID);
    tpjb_rotor *r = NULL;
    CHECK_STATUS(tpjb_rotor_create(p, ctx, &r), 0);
    tpjb_rotor_static_result st;
    int n = tpjb_rotor_n_dofs(r);
    double *u = malloc(sizeof(double) * n);
    CHECK_STATUS(tpjb_rotor_static(r, &st, u, ctx), 0);
    double A = TPJB_PI * D * D / 4, I = TPJB_PI * pow(D, 4) / 64;
    double w = STEEL_RHO * A * 9.80665, W = w * L;
    double nu = STEEL_E / (2 * STEEL_G) - 1, kGA = tpjb_rotor_shear_factor(D, 0, nu) * STEEL_G * A;
    double dmid = 5 * w * pow(L, 4) / (384 * STEEL_E * I) + w * L * L / (8 * kGA);
    int mid = tpjb_rotor_node_at(r, L / 2);
    printf("uniform shaft: midspan deflection %.9e m (closed form %.9e), loads %.6f %.6f N (W/2 = %.6f)\n",
           -u[4 * mid + 1], dmid, -st.load[0][1], -st.load[1][1], W / 2);
    CHECK_CLOSE(-u[4 * mid + 1], dmid, 1e-10, 0);
    CHECK_CLOSE(-st.load[0][1], W / 2, 1e-12, 0);
    CHECK_CLOSE(-st.load[1][1], W / 2, 1e-12, 0);
    CHECK(st.residual < 1e-13 && st.moment_residual < 1e-13);
    free(u);
    tpjb_rotor_destroy(&r);
    free(p);
  }
  /* the stepped rotor on three elastic supports (indeterminate): the
   * weight balances to round-off, each load is its support's force */
  {
    tpjb_rotor_params *p = stepped(0);
    p->loads[0] = (tpjb_rotor_load){1.2, {150.0, -400.0}};
    p->n_loads = 1;
    tpjb_rotor *r = NULL;
    CHECK_STATUS(tpjb_rotor_create(p, ctx, &r), 0);
    CHECK_STATUS(tpjb_rotor_set_speed(r, 100.0, ctx), 0);
    const tpjb_rotor_static_result *st = tpjb_rotor_static_last(r);
    double sy = 0, sx = 0;
    for (int s = 0; s < 3; s++) {
      sx += st->load[s][0];
      sy += st->load[s][1];
      double f0 = p->supports[s].K[0][0] * st->journal[s][0] + p->supports[s].K[0][1] * st->journal[s][1];
      double f1 = p->supports[s].K[1][0] * st->journal[s][0] + p->supports[s].K[1][1] * st->journal[s][1];
      CHECK_CLOSE(st->load[s][0], f0, 1e-9, 1e-9 * fabs(st->load[s][1]));
      CHECK_CLOSE(st->load[s][1], f1, 1e-9, 0);
    }
    printf("indeterminate rotor: loads %.4f %.4f %.4f N, weight %.4f N, residual %.1e, moment %.1e, iterations %d\n",
           st->load[0][1], st->load[1][1], st->load[2][1], st->weight[1],
           st->residual, st->moment_residual, st->iterations);
    CHECK_CLOSE(sy, st->weight[1], 1e-13, 0);
    CHECK_CLOSE(sx, st->weight[0], 0, 1e-12 * fabs(st->weight[1]));
    CHECK(st->residual < 1e-13 && st->moment_residual < 1e-13);
    CHECK(st->converged);
    tpjb_rotor_destroy(&r);
    free(p);
  }
}

/* eigenvalues invariant to renumbering: a random permutation of the
 * DOFs of the pencil, and the mirrored rotor (nodes numbered from the
 * other end) */
static void test_renumbering(tpjb_ctx *ctx) {
  tpjb_rotor_params *p = stepped(0), *q = stepped(1);
  tpjb_rotor *r = NULL, *rm = NULL;
  CHECK_STATUS(tpjb_rotor_create(p, ctx, &r), 0);
  CHECK_STATUS(tpjb_rotor_create(q, ctx, &rm), 0);
  CHECK_CLOSE(tpjb_rotor_mass(rm), tpjb_rotor_mass(r), 1e-13, 0);
  const double W = 800.0;
  CHECK_STATUS(tpjb_rotor_set_speed(r, W, ctx), 0);
  CHECK_STATUS(tpjb_rotor_set_speed(rm, W, ctx), 0);
  int n = tpjb_rotor_n_dofs(r);
  double *Kt = malloc(sizeof(double) * n * n), *Dt = malloc(sizeof(double) * n * n);
  double *K2 = malloc(sizeof(double) * n * n), *D2 = malloc(sizeof(double) * n * n);
  double *M2 = malloc(sizeof(double) * n * n);
  const double *M = tpjb_rotor_matrix(r, TPJB_ROTOR_M);
  CHECK_STATUS(tpjb_rotor_assemble(r, NULL, Kt, Dt, ctx), 0);
  int *perm = malloc(sizeof(int) * n);
  for (int i = 0; i < n; i++) perm[i] = i;
  srand(7);
  for (int i = n - 1; i > 0; i--) {
    int j = rand() % (i + 1), t = perm[i];
    perm[i] = perm[j];
    perm[j] = t;
  }
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      M2[i * n + j] = M[perm[i] * n + perm[j]];
      K2[i * n + j] = Kt[perm[i] * n + perm[j]];
      D2[i * n + j] = Dt[perm[i] * n + perm[j]];
    }
  double *re1 = malloc(sizeof(double) * 4 * n), *im1 = re1 + 2 * n;
  double *re2 = malloc(sizeof(double) * 4 * n), *im2 = re2 + 2 * n;
  int n1, n2;
  CHECK_STATUS(tpjb_rotor_eigenvalues(n, M, Dt, Kt, &n1, re1, im1, ctx), 0);
  CHECK_STATUS(tpjb_rotor_eigenvalues(n, M2, D2, K2, &n2, re2, im2, ctx), 0);
  CHECK(n1 == n2 && n1 == 2 * n);
  double worst = 0;
  for (int k = 0; k < 12 && k < n1; k++)
    worst = fmax(worst, hypot(re1[k] - re2[k], im1[k] - im2[k]) / hypot(re1[k], im1[k]));
  printf("renumbered DOFs: lowest 12 eigenvalues agree to %.1e\n", worst);
  CHECK(worst < 1e-10);
  tpjb_rotor_modes *a = malloc(sizeof *a), *b = malloc(sizeof *b);
  tpjb_rotor_eig_params ep;
  tpjb_rotor_eig_params_default(&ep);
  ep.n_modes = 8;
  CHECK_STATUS(tpjb_rotor_modes_compute(r, &ep, a, NULL, ctx), 0);
  CHECK_STATUS(tpjb_rotor_modes_compute(rm, &ep, b, NULL, ctx), 0);
  CHECK(a->n_modes == 8 && b->n_modes == 8);
  worst = 0;
  for (int k = 0; k < a->n_modes; k++) {
    worst = fmax(worst, hypot(a->modes[k].re - b->modes[k].re,
                              a->modes[k].im - b->modes[k].im) /
                            a->modes[k].natural_frequency);
    CHECK(a->modes[k].whirl == b->modes[k].whirl);
  }
  printf("mirrored rotor: 8 modes agree to %.1e\n", worst);
  CHECK(worst < 1e-9);
  /* the unbalance response of the mirrored rotor at the mirrored node */
  int nn = tpjb_rotor_n_nodes(r);
  double *ra = malloc(sizeof(double) * 4 * nn), *rb = malloc(sizeof(double) * 4 * nn);
  CHECK_STATUS(tpjb_rotor_unbalance_response(r, ra, ctx), 0);
  CHECK_STATUS(tpjb_rotor_unbalance_response(rm, rb, ctx), 0);
  int ia = tpjb_rotor_node_at(r, 0.45), ib = tpjb_rotor_node_at(rm, 1.6 - 0.45);
  for (int k = 0; k < 4; k++) CHECK_CLOSE(ra[4 * ia + k], rb[4 * ib + k], 1e-8, 1e-9 * hypot(ra[4 * ia], ra[4 * ia + 1]));
  /* the unbalances' load (tpjb_rotor_unbalance_load) against R24 written
   * out, F_x = m e W^2 e^{i a}, F_y = -i dir F_x, nothing elsewhere; the
   * forced response to it is the unbalance response */
  CHECK(p->n_unbalance > 0);
  double *F = calloc(2 * (size_t)n, sizeof *F), *Fref = calloc(2 * (size_t)n, sizeof *Fref);
  for (int k = 0; k < p->n_unbalance; k++) {
    const tpjb_rotor_unbalance *u = &p->unbalance[k];
    int nd = tpjb_rotor_node_at(r, u->at);
    tpjb_rotor_unbalance_load(r, nd, u->amount, u->phase, F);
    double fm = u->amount * W * W, d = p->direction >= 0 ? 1.0 : -1.0;
    int jx = tpjb_rotor_dof(r, nd, TPJB_ROTOR_X), jy = tpjb_rotor_dof(r, nd, TPJB_ROTOR_Y);
    Fref[2 * jx] += fm * cos(u->phase);
    Fref[2 * jx + 1] += fm * sin(u->phase);
    Fref[2 * jy] += d * fm * sin(u->phase);
    Fref[2 * jy + 1] += -d * fm * cos(u->phase);
  }
  double ferr = 0.0, fmax_ = 0.0;
  for (int i = 0; i < 2 * n; i++) ferr = fmax(ferr, fabs(F[i] - Fref[i])), fmax_ = fmax(fmax_, fabs(Fref[i]));
  CHECK(fmax_ > 0.0 && ferr <= 1e-14 * fmax_);
  CHECK_STATUS(tpjb_rotor_forced_response(r, F, F, ctx), 0);
  double qerr = 0.0, qmax = 0.0;
  for (int nd = 0; nd < nn; nd++)
    for (int c = 0; c < 2; c++) {
      int j = tpjb_rotor_dof(r, nd, c);
      qerr = fmax(qerr, hypot(F[2 * j] - ra[4 * nd + 2 * c], F[2 * j + 1] - ra[4 * nd + 2 * c + 1]));
      qmax = fmax(qmax, hypot(ra[4 * nd + 2 * c], ra[4 * nd + 2 * c + 1]));
    }
  CHECK(qmax > 0.0 && qerr <= 1e-12 * qmax);
  free(F);
  free(Fref);
  free(ra);
  free(rb);
  free(a);
  free(b);
  free(re1);
  free(re2);
  free(perm);
  free(Kt);
  free(Dt);
  free(K2);
  free(D2);
  free(M2);
  tpjb_rotor_destroy(&r);
  tpjb_rotor_destroy(&rm);
  free(p);
  free(q);
}

static void test_errors(tpjb_ctx *ctx) {
  tpjb_rotor_params *p = vr_params();
  tpjb_rotor *r = NULL;
  CHECK_STATUS(tpjb_rotor_create(p, ctx, &r), TPJB_ERR_INPUT);
  CHECK_STR(tpjb_ctx_message(ctx), "rotor.sections: expected 1 to 64 sections, got 0");
  vr_section(p, 1.0, 0.1, 0.1, 2, STEEL_RHO, STEEL_E, STEEL_G);
  CHECK_STATUS(tpjb_rotor_create(p, ctx, &r), TPJB_ERR_INPUT);
  CHECK_STR(tpjb_ctx_message(ctx),
            "rotor.sections[1].inner_diameter: must be in [0, 0.1) m (the outer diameter), got 0.1 m");
  p->sections[0].inner_diameter = 0.0;
  vr_disc(p, 1.5, 1, 0, 0);
  CHECK_STATUS(tpjb_rotor_create(p, ctx, &r), TPJB_ERR_INPUT);
  CHECK_STR(tpjb_ctx_message(ctx), "rotor.discs[1].at: must be on the shaft, in [0, 1] m, got 1.5 m");
  p->n_discs = 0;
  vr_support(p, 0.5, TPJB_SUPPORT_RIGID);
  CHECK_STATUS(tpjb_rotor_create(p, ctx, &r), 0);
  tpjb_rotor_static_result st;
  CHECK_STATUS(tpjb_rotor_static(r, &st, NULL, ctx), TPJB_ERR_INPUT); /* one support: exit 2 */
  CHECK(strstr(tpjb_ctx_message(ctx), "the rotor needs supports that hold it") != NULL);
  CHECK(r != NULL);
  tpjb_rotor_destroy(&r);
  CHECK(r == NULL);
  tpjb_rotor_destroy(NULL);
  free(p);
}

/* API 684 peaks of analytic curves (R26-R27).
 * 1 DOF, constant force: |H|^2 = 1 / ((wn^2 - W^2)^2 + (2 z wn W)^2), peak at
 * wn sqrt(1 - 2 z^2), half-power points W^2 = wn^2 (1 - 2 z^2 -+ 2 z sqrt(1 -
 * z^2)) exactly, AF = N_c / (N_2 - N_1) -> 1 / (2 z) as z -> 0. */
static double h1(double wn, double z, double W) {
  return 1.0 / sqrt(pow(wn * wn - W * W, 2) + pow(2 * z * wn * W, 2));
}
static double af_exact(double z) {
  double u1 = 1 - 2 * z * z - 2 * z * sqrt(1 - z * z), u2 = 1 - 2 * z * z + 2 * z * sqrt(1 - z * z);
  return sqrt(1 - 2 * z * z) / (sqrt(u2) - sqrt(u1));
}

/* |sum_k a_k / (w_k^2 - W^2 + 2 i z_k w_k W)|: modal sum of 1-DOF terms */
static double h2(const double *wk, const double *zk, const double *ak, double W) {
  double re = 0.0, im = 0.0;
  for (int k = 0; k < 2; k++) {
    double d = wk[k] * wk[k] - W * W, e = 2.0 * zk[k] * wk[k] * W, q = d * d + e * e;
    re += ak[k] * d / q;
    im -= ak[k] * e / q;
  }
  return hypot(re, im);
}

static void test_peaks(void) {
  enum { N = 20001 };
  static double w[N], a[N];
  tpjb_rotor_peak pk[8];
  /* 1 DOF: zeta 0.01, 0.05, 0.1; sampled every 1e-4 wn up to 2 wn */
  const double zs[] = {0.01, 0.05, 0.1}, wn = 300.0;
  for (int q = 0; q < 3; q++) {
    for (int i = 0; i < N; i++) {
      w[i] = 2.0 * wn * i / (N - 1);
      a[i] = h1(wn, zs[q], w[i]);
    }
    int np = tpjb_rotor_peaks(N, w, a, 0.0, 0.0, 8, pk);
    CHECK(np == 1);
    CHECK(pk[0].af_status == TPJB_AF_DETERMINED);
    /* linear interpolation of the half-power points: relative error
     * ~ (dW / band)^2 / 8 < 1e-5 here */
    CHECK_CLOSE(pk[0].af, af_exact(zs[q]), 2e-5, 0);
    CHECK_CLOSE(pk[0].af, 1.0 / (2 * zs[q]), 2 * zs[q], 0);
    CHECK_CLOSE(pk[0].speed, wn * sqrt(1 - 2 * zs[q] * zs[q]), 1e-7, 0);
  }
  /* 2 DOF in modal form, |H| = |H_1 + H_2| with well separated modes
   * (100 and 300 rad/s, zeta 0.02 and 0.05): each AF ~ 1 / (2 zeta) */
  for (int i = 0; i < N; i++) {
    w[i] = 500.0 * i / (N - 1);
    const double wk[2] = {100.0, 300.0}, zk[2] = {0.02, 0.05}, ak[2] = {1.0, 9.0};
    a[i] = h2(wk, zk, ak, w[i]);
  }
  int np = tpjb_rotor_peaks(N, w, a, 200.0, 220.0, 8, pk);
  CHECK(np == 2);
  CHECK(pk[0].af_status == TPJB_AF_DETERMINED && pk[1].af_status == TPJB_AF_DETERMINED);
  CHECK_CLOSE(pk[0].af, 1 / 0.04, 0.05, 0);
  CHECK_CLOSE(pk[1].af, 1 / 0.10, 0.1, 0);
  /* the requirement: below the range min(16, 17 (1 - 1 / (AF - 1.5))) */
  CHECK_CLOSE(pk[0].sm_required, 16.0, 1e-12, 0);
  CHECK_CLOSE(pk[1].sm_required, fmin(26.0, 10.0 + 17.0 * (1 - 1 / (pk[1].af - 1.5))), 1e-12, 0);
  CHECK(pk[0].sm_conservative == 0 && pk[0].meets == 1);
  /* a small peak on the flank of a 2.9 times higher one (modes at 270 and
   * 300 rad/s, zeta 0.06 and 0.015; the valley between them at 0.72 of the
   * small peak): the small one never falls to its half-power level before
   * the valley; its band must not run past it (formerly: N_2 beyond the big
   * peak, AF ~ 2, no margin required) */
  for (int i = 0; i < N; i++) {
    w[i] = 500.0 * i / (N - 1);
    const double wk[2] = {270.0, 300.0}, zk[2] = {0.06, 0.015}, ak[2] = {1.0, 1.0};
    a[i] = h2(wk, zk, ak, w[i]);
  }
  np = tpjb_rotor_peaks(N, w, a, 300.0, 320.0, 8, pk);
  CHECK(np == 2);
  if (np == 2) {
    CHECK(pk[1].amplitude > 2.0 * pk[0].amplitude);
    CHECK(pk[0].af_status == TPJB_AF_VALLEY);
    CHECK(!isfinite(pk[0].af) && !isfinite(pk[0].N2) && pk[0].N1 < pk[0].speed);
    CHECK(pk[0].sm_conservative == 1);
    CHECK_CLOSE(pk[0].sm_required, 16.0, 0, 0); /* below the range: worst case */
    CHECK_CLOSE(pk[0].sm, 100.0 * (300.0 - pk[0].speed) / 300.0, 1e-12, 0);
    CHECK(pk[0].meets == 0);                    /* 11.4 % < 16 % */
    CHECK(pk[1].af_status == TPJB_AF_DETERMINED);
    CHECK(pk[1].N1 > pk[0].speed);              /* its band stays on its side */
  }
  /* a curve that ends before the half-power level */
  np = tpjb_rotor_peaks(12050, w, a, 0.0, 0.0, 8, pk); /* to 301.25 rad/s */
  CHECK(np >= 1 && pk[np - 1].af_status == TPJB_AF_END && !isfinite(pk[np - 1].af));
  CHECK(pk[0].meets == -1 && !isfinite(pk[0].sm));
}

int main(void) {
  tpjb_ctx *ctx;
  CHECK_STATUS(tpjb_ctx_create(NULL, &ctx), 0);
  test_element();
  test_matrices(ctx);
  test_static(ctx);
  test_renumbering(ctx);
  test_errors(ctx);
  test_peaks();
  tpjb_ctx_destroy(&ctx);
  return test_report("test_rotor");
}
