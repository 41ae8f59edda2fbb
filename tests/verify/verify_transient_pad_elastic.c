/* The TEHD pads' elastic deformation in the mechanical transient
 * (docs/theory/transient.md T18) on the rigid journal of
 * florence-five-pad-tehd (8000 rpm, 30 x 10 film cells per pad, the pad
 * bodies 30 x 5 x 10 hexahedra):
 *
 * 1. the Jacobian's blocks of the modal states (their rows against every
 *    state and rate, the films' forces against q and q', the faces'
 *    squeeze) against central differences of the transient's residual,
 *    also with model.turbulence ng_pan and the film below its band (the
 *    thickness sensitivities must follow the evaluation's laminar factors);
 * 2. at the equilibrium the quasi-static transient stays at the static
 *    TEHD solution: h_min within 1e-6 relative over 5 ms, the modal
 *    coordinates equal the static pressure's projection (1e-6 of their
 *    size), the residual of their rows at the start vanishes, and the run
 *    allocates nothing through the context;
 * 3. E -> very large (1e5 x steel): the quasi-static release equals the
 *    frozen one (1e-4 of the motion); with steel the two differ (reported);
 * 4. the release against the linear analysis with the same pad
 *    flexibility: the rotor mode from the pencil of the transient's exact
 *    Jacobian at the equilibrium (A + s B: J = A + c_j B) against a
 *    two-channel Prony fit of order 4 of the journal's free decay (the
 *    rotor's two near modes and the pads' modes), frozen and quasi-static
 *    (1 % in s).
 * 5. the basis: its lowest natural frequency (lumped mass; above 6.7 times
 *    the rotor mode's |s|) and its error against the full solve at the
 *    static pressure (< 2 % with 10 and 15 modes). */
#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "test.h"
#include "tpjb/io.h"
#include "tpjb/linalg.h"
#include "tpjb/pad.h"
#include "tpjb/solid.h"
#include "tpjb/transient.h"
#include "transient/pad_elastic.h"
#include "transient/transient_impl.h"
#include "verify_pad_elastic_common.h"

#define MAXS 400

typedef struct {
  int ns;
  double t[MAXS], x[MAXS][2];
} rec_t;

static int record(double t, int n, const double *x, const double *v,
                  void *user) {
  (void)n; (void)v;
  rec_t *r = user;
  if (r->ns >= MAXS) return 1;
  r->t[r->ns] = t;
  r->x[r->ns][0] = x[0];
  r->x[r->ns][1] = x[1];
  r->ns++;
  return 0;
}

/* two-channel Prony fit of order K (<= 8) of x - x_e over [t0, t1]:
 * x_{k+K} = sum_j a_j x_{k+K-1-j} by least squares (normal equations),
 * the roots z of z^K - sum a_j z^(K-1-j) (companion matrix, LAPACK), s =
 * log(z)/dt; the root with Im s > 0 nearest s_guess */
static double _Complex prony(const rec_t *R, const double *xe, double t0,
                             double t1, int K, double _Complex s_guess) {
  double M[64] = {0}, v[8] = {0};
  const double dt = R->t[1] - R->t[0];
  for (int c = 0; c < 2; c++)
    for (int k = 0; k + K < R->ns; k++) {
      if (R->t[k] < t0 || R->t[k + K] > t1) continue;
      double a[8];
      for (int j = 0; j < K; j++) a[j] = R->x[k + K - 1 - j][c] - xe[c];
      const double y = R->x[k + K][c] - xe[c];
      for (int i = 0; i < K; i++) {
        v[i] += a[i] * y;
        for (int j = 0; j < K; j++) M[i + K * j] += a[i] * a[j];
      }
    }
  if (tpjb__dense_solve(K, M, K, v) != 0) return NAN;
  double C[64] = {0}, wr[8], wi[8];
  for (int j = 0; j < K; j++) C[0 + K * j] = v[j]; /* first row: a */
  for (int i = 1; i < K; i++) C[i + K * (i - 1)] = 1.0;
  if (LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', K, C, K, wr, wi, NULL, 1,
                    NULL, 1) != 0)
    return NAN;
  double _Complex best = NAN;
  double dbest = INFINITY;
  for (int k = 0; k < K; k++) {
    double _Complex sk = clog(wr[k] + wi[k] * I) / dt;
    if (cimag(sk) <= 0.0) continue;
    if (cabs(sk - s_guess) < dbest) dbest = cabs(sk - s_guess), best = sk;
  }
  return best;
}

static int run_release(tpjb_system *S, tpjb_bearing *b, int mode, rec_t *R,
                       double *xe, tpjb_ctx *ctx, double _Complex *s_lin) {
  tpjb_transient_params p;
  tpjb_transient_params_default(&p);
  p.pad_elasticity = mode;
  p.bearing = b;
  p.jacobian_reuse = -1.0;
  tpjb_transient *T = NULL;
  int st = tpjb_transient_create(S, NULL, &p, ctx, &T);
  if (st) return st;
  double x0[32];
  tpjb_transient_base_state(T, x0);
  memcpy(xe, x0, sizeof(double) * 2);
  *s_lin = vpe_pencil(T, -500.0 + 700.0 * I); /* at the equilibrium */
  x0[0] += 0.5e-6;
  x0[1] += 0.5e-6;
  R->ns = 0;
  st = tpjb_transient_run(T, 0.0, x0, NULL, 15e-3, 5e-5, record, R, NULL, ctx);
  if (st) printf("release failed: %s\n", tpjb_ctx_message(ctx));
  tpjb_transient_destroy(&T);
  return st;
}

/* check 1: the Jacobian (tpjb__tr_jacobian) against central differences
 * of the residual at a state off the equilibrium, moving, the pads'
 * modal states deformed apart; label names the case in the report */
static void jacobian_fd(tpjb_transient *T, const char *label) {
  const int m = T->m, N = T->N;
  N_Vector y, yp;
  vpe_fd_state(T, &y, &yp);
  double *yv = N_VGetArrayPointer(y), *ypv = N_VGetArrayPointer(yp);
  /* the pads deformed apart */
  for (int k = 2 * m; k < N; k++) yv[k] *= 1.0 + 0.05 * ((k % 5) - 2);
  for (int k = 2 * m; k < N; k++) ypv[k] = 20.0 * ((k % 3) - 1); /* q' */
  vpe_jacobian_check(T, y, yp, 2.0e4, 0, label);
  N_VDestroy(y);
  N_VDestroy(yp);
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  const tpjb_allocator counting = {test_count_malloc, test_count_calloc,
                                   test_count_free, NULL};
  tpjb_case *c;
  tpjb_bearing_result *res;
  tpjb_bearing *b;
  vpe_open(&counting, &ctx, &c, &res, &b);
  rec_t *R = calloc(1, sizeof *R), *R2 = calloc(1, sizeof *R2);
  tpjb_system *S = tpjb_bearing_system(b);
  const double hmin_static = res->h_min;
  printf("static TEHD: h_min %.9g m\n", hmin_static);

  /* ---- 5. the basis */
  {
    const tpjb_pad *p0 = tpjb_system_pad(S, 0);
    int nx, nz;
    tpjb_film_size(tpjb_pad_film(p0), &nx, &nz);
    double *pg = malloc(sizeof(double) * (size_t)nx * nz);
    const double *pp = tpjb_pad_pressure(p0);
    for (int k = 0; k < nx * nz; k++) pg[k] = pp[k] - c->model.p_ambient;
    const int nms[3] = {6, 10, 15};
    for (int kk = 0; kk < 3; kk++) {
      const int nm = nms[kk];
      tpjb_solid_pressure_basis bs;
      CHECK_STATUS(tpjb_solid_pressure_basis_build(tpjb_bearing_pad_solid(b, 0),
                                                   nm, pg, &bs, ctx), 0);
      printf("basis %d modes: error %.3e of max |w_p| %.4g m, lowest natural "
             "frequency %.1f Hz, body %.3f kg\n", nm, bs.error, bs.w_range,
             bs.omega1 / (2 * TPJB_PI), bs.mass);
      if (nm >= 10) CHECK(bs.error < 0.02);
      if (kk == 0) { /* the lumped mass: the annular sector's (system.h),
                      * half of it on the half model, to the polygon's
                      * chord ratio sin(dtheta)/dtheta (2e-4) */
        const tpjb_film_geometry *fg = tpjb_film_geometry_of(tpjb_pad_film(p0));
        const tpjb_pad_params *pr = tpjb_pad_params_of(p0);
        tpjb_pad_inertia in;
        tpjb_system_pad_inertia(pr, fg->R, fg->L, 1, &in);
        const double share = tpjb_solid_params_of(tpjb_bearing_pad_solid(b, 0))->half
                                 ? 0.5 : 1.0;
        printf("body mass %.6g kg, the sector's share %.6g kg\n", bs.mass,
               share * in.m);
        CHECK(pr->mass == 0.0 && fabs(bs.mass - share * in.m) <= 1e-3 * share * in.m);
      }
      /* ten times the rotor mode on the film (|s| ~ 1300 1/s) */
      CHECK(bs.omega1 > 10.0 * 1300.0 / 1.5);
      tpjb_solid_pressure_basis_free(&bs, ctx);
    }
    free(pg);
  }

  /* ---- 1. the Jacobian against central differences */
  {
    tpjb_transient_params p;
    tpjb_transient_params_default(&p);
    p.pad_elasticity = TPJB_TRANSIENT_PADS_QUASI_STATIC;
    p.bearing = b;
    p.jacobian_reuse = -1.0;
    tpjb_transient *T = NULL;
    CHECK_STATUS(tpjb_transient_create(S, NULL, &p, ctx, &T), 0);
    const int m = T->m, N = T->N;
    CHECK(T->ne == 5 * 10 && N == 2 * m + 50);
    N_Vector y = N_VNew_Serial(N, T->sun), yp = N_VNew_Serial(N, T->sun);
    N_Vector r1 = N_VNew_Serial(N, T->sun);
    double *yv = N_VGetArrayPointer(y);
    N_VConst(0.0, y);
    tpjb_transient_base_state(T, yv);
    double *at = N_VGetArrayPointer(T->atol);
    tpjb__tr_pe_start(T, yv + 2 * m, NULL);
    tpjb__tr_pe_start(T, yv + 2 * m, at + 2 * m);
    /* residual of the modal rows at the equilibrium (check 2) */
    N_VConst(0.0, yp);
    tpjb__tr_residual(0.0, y, yp, r1, T);
    double rq = 0.0, qmax = 0.0;
    for (int k = 2 * m; k < N; k++) {
      rq = fmax(rq, fabs(N_VGetArrayPointer(r1)[k]));
      qmax = fmax(qmax, fabs(yv[k]));
    }
    printf("equilibrium: modal rows' residual %.3e of max |q| %.3e\n", rq, qmax);
    CHECK(qmax > 0.0 && rq <= 1e-12 * qmax);
    jacobian_fd(T, "");
    N_VDestroy(y);
    N_VDestroy(yp);
    N_VDestroy(r1);

    /* ---- 2. at the equilibrium the run stays at the static solution */
    double x0[32];
    tpjb_transient_base_state(T, x0);
    double q0[64];
    tpjb__tr_pe_start(T, q0, NULL);
    const long alloc0 = test_allocs(); /* none in the integration */
    CHECK_STATUS(tpjb_transient_run(T, 0.0, x0, NULL, 5e-3, 5e-4, NULL, NULL,
                                    NULL, ctx), 0);
    printf("allocations through the context during the run: %ld\n",
           test_allocs() - alloc0);
    CHECK(test_allocs() == alloc0);
    const double *yf = N_VGetArrayPointer(T->y);
    double dq = 0.0, qm = 0.0;
    for (int k = 0; k < T->ne; k++) {
      dq = fmax(dq, fabs(yf[2 * m + k] - q0[k]));
      qm = fmax(qm, fabs(q0[k]));
    }
    double hmin = INFINITY;
    for (int i = 0; i < 5; i++) hmin = fmin(hmin, T->b[0].ev[i].h_min);
    printf("equilibrium run, 5 ms: h_min %.9g m (static %.9g m, %.2e "
           "relative), q %.2e of %.2e\n", hmin, hmin_static,
           fabs(hmin - hmin_static) / hmin_static, dq, qm);
    CHECK(fabs(hmin - hmin_static) <= 1e-6 * hmin_static);
    CHECK(dq <= 1e-6 * qm);
    tpjb_transient_destroy(&T);
  }

  /* ---- 1b. the Jacobian with the turbulence model on and the film below
   * its band (Re < re_lower everywhere at 8000 rpm: the flow factors are
   * skipped, the thickness sensitivities laminar) */
  {
    const char *ts[] = {"mesh.circumferential=30", "mesh.axial=10",
                        "model.turbulence=ng_pan"};
    tpjb_case *ct = malloc(sizeof *ct);
    tpjb_bearing_result *rt = malloc(sizeof *rt);
    tpjb_bearing *bt = NULL;
    CHECK_STATUS(tpjb_io_case_read("florence-five-pad-tehd", ts, 3, ct, ctx), 0);
    CHECK_STATUS(tpjb_bearing_create(ct, ctx, &bt), 0);
    CHECK_STATUS(tpjb_bearing_solve_static(bt, ctx, rt), 0);
    printf("ng_pan static TEHD: h_min %.9g m (laminar %.9g m)\n", rt->h_min,
           hmin_static);
    /* below the band: the laminar film's */
    CHECK(fabs(rt->h_min - hmin_static) <= 1e-6 * hmin_static);
    tpjb_transient_params p;
    tpjb_transient_params_default(&p);
    p.pad_elasticity = TPJB_TRANSIENT_PADS_QUASI_STATIC;
    p.bearing = bt;
    p.jacobian_reuse = -1.0;
    tpjb_transient *T = NULL;
    CHECK_STATUS(tpjb_transient_create(tpjb_bearing_system(bt), NULL, &p, ctx, &T), 0);
    jacobian_fd(T, " (ng_pan below its band)");
    tpjb_transient_destroy(&T);
    tpjb_bearing_destroy(&bt);
    free(ct);
    free(rt);
  }

  /* ---- 4. the release against the linearization, frozen and flexible */
  double xe[2];
  double _Complex sl_f, sl_q;
  CHECK_STATUS(run_release(S, b, TPJB_TRANSIENT_PADS_FROZEN, R, xe, ctx, &sl_f), 0);
  const double _Complex sp_f = prony(R, xe, 3e-3, 15e-3, 4, sl_f);
  CHECK_STATUS(run_release(S, b, TPJB_TRANSIENT_PADS_QUASI_STATIC, R2, xe, ctx,
                           &sl_q), 0);
  const double _Complex sp_q = prony(R2, xe, 3e-3, 15e-3, 4, sl_q);
  printf("rotor mode, frozen: pencil %.3f%+.3fi, transient %.3f%+.3fi 1/s\n",
         creal(sl_f), cimag(sl_f), creal(sp_f), cimag(sp_f));
  printf("rotor mode, quasi-static: pencil %.3f%+.3fi, transient %.3f%+.3fi "
         "1/s\n", creal(sl_q), cimag(sl_q), creal(sp_q), cimag(sp_q));
  CHECK(cabs(sp_f - sl_f) <= 0.01 * cabs(sl_f));
  CHECK(cabs(sp_q - sl_q) <= 0.01 * cabs(sl_q));
  double dmax = 0.0, amax = 0.0;
  for (int k = 0; k < R->ns && k < R2->ns; k++)
    for (int d = 0; d < 2; d++) {
      dmax = fmax(dmax, fabs(R->x[k][d] - R2->x[k][d]));
      amax = fmax(amax, fabs(R->x[k][d] - xe[d]));
    }
  printf("steel pads: quasi-static release differs from the frozen by %.3e "
         "of %.3e m\n", dmax, amax);

  /* ---- 3. E -> very large: the frozen release */
  {
    tpjb_case *c2;
    tpjb_bearing_result *res2;
    tpjb_bearing *b2;
    vpe_scaled(ctx, c, 1e5, 1.0, &c2, &res2, &b2);
    tpjb_system *S2 = tpjb_bearing_system(b2);
    double _Complex s1, s2;
    CHECK_STATUS(run_release(S2, b2, TPJB_TRANSIENT_PADS_FROZEN, R, xe, ctx, &s1), 0);
    CHECK_STATUS(run_release(S2, b2, TPJB_TRANSIENT_PADS_QUASI_STATIC, R2, xe,
                             ctx, &s2), 0);
    double d2 = 0.0, a2 = 0.0;
    for (int k = 0; k < R->ns && k < R2->ns; k++)
      for (int d = 0; d < 2; d++) {
        d2 = fmax(d2, fabs(R->x[k][d] - R2->x[k][d]));
        a2 = fmax(a2, fabs(R->x[k][d] - xe[d]));
      }
    printf("E x 1e5: quasi-static release differs from the frozen by %.3e of "
           "%.3e m; pencils %.3f%+.3fi, %.3f%+.3fi\n", d2, a2, creal(s1),
           cimag(s1), creal(s2), cimag(s2));
    CHECK(R->ns == R2->ns && R->ns > 100);
    CHECK(d2 <= 1e-4 * a2);
    CHECK(cabs(s1 - s2) <= 1e-4 * cabs(s1));
    vpe_free(c2, res2, &b2);
  }

  free(R);
  free(R2);
  vpe_close(&ctx, c, res, &b);
  return test_report("verify_transient_pad_elastic");
}
