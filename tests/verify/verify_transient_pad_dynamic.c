/* The TEHD pads' elastic inertia in the mechanical transient
 * (transient.pad_elasticity dynamic, docs/theory/transient.md T18c) on the
 * rigid journal of florence-five-pad-tehd (8000 rpm, 30 x 10 film cells
 * per pad, the pad bodies 30 x 5 x 10 hexahedra):
 *
 * 1. the reduced mass: the natural frequencies of M_q against the basis'
 *    own Rayleigh-Ritz eigen-solve in the raw Ritz coordinates (K_r, M_r,
 *    solid_pressure.c: another path, 1e-9); the modal damping C_q
 *    diagonal in M_q's modes with 2 zeta omega_k (1e-12);
 * 1b. the pencil of the exact Jacobian at the equilibrium: the rotor mode
 *    with the pads' elastic inertia within 1 % of the quasi-static one's
 *    (the pads' lowest modes reported);
 * 2. the Jacobian (the q and u rows against every state and rate, the
 *    films' forces against q and u) against central differences of the
 *    residual, with modal damping;
 * 3. in vacuum (the film's load off the modal rows) a pad's lowest mode
 *    released from rest vibrates at the basis' lowest natural frequency
 *    (from the samples' three-term recurrence, 1e-6), its energy
 *    1/2 u^T M_q u + 1/2 q^T q conserved without damping; with a damping
 *    ratio the decay gives it back;
 * 4. the massless limit: the pads' density scaled by 1e-4 (the modes 100
 *    times faster than the film), the dynamic release tends to the
 *    quasi-static one; with steel the two differ (the pads' rings). */
#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "test.h"
#include "tpjb/io.h"
#include "tpjb/pad.h"
#include "tpjb/solid.h"
#include "tpjb/transient.h"
#include "transient/pad_elastic.h"
#include "transient/transient_impl.h"
#include "verify_pad_elastic_common.h"

#define MAXS 2000
#define NMOD 10

typedef struct {
  tpjb_transient *T;
  int ns, npe;
  double t[MAXS], x[MAXS][2];
  double q[MAXS][NMOD], u[MAXS][NMOD]; /* pad 1's */
  double *pe;
} rec_t;

static int record(double t, int n, const double *x, const double *v, void *user) {
  (void)n; (void)v;
  rec_t *r = user;
  if (r->ns >= MAXS) return 1;
  r->t[r->ns] = t;
  r->x[r->ns][0] = x[0];
  r->x[r->ns][1] = x[1];
  tpjb_transient_pad_states(r->T, r->pe);
  const int nq = r->npe / 2;
  for (int k = 0; k < NMOD; k++) {
    r->q[r->ns][k] = r->pe[k];
    r->u[r->ns][k] = r->npe > nq ? r->pe[nq + k] : 0.0;
  }
  if (getenv("PE_DEBUG"))
    printf("  t %.6e x %.6e %.6e q0 %.6e u0 %.6e\n", t, x[0], x[1], r->q[r->ns][0],
           r->u[r->ns][0]);
  r->ns++;
  return 0;
}

/* check 2: J against central differences of the residual off the
 * equilibrium, moving, the modes deformed and moving apart */
static void jacobian_fd(tpjb_transient *T) {
  const int m = T->m, N = T->N;
  N_Vector y, yp;
  vpe_fd_state(T, &y, &yp);
  double *yv = N_VGetArrayPointer(y), *ypv = N_VGetArrayPointer(yp);
  const double *at = N_VGetArrayPointer(T->atol);
  const int nq = T->ne / 2;
  for (int k = 2 * m; k < 2 * m + nq; k++) yv[k] *= 1.0 + 0.05 * ((k % 5) - 2);
  for (int k = 2 * m + nq; k < N; k++) /* u: the rate of a 1e-3 change at omega_1 */
    yv[k] = 0.3 * ((k % 3) - 1) * at[k] / T->p.atol;
  for (int k = 2 * m; k < N; k++) ypv[k] = 20.0 * ((k % 3) - 1) * at[k] / at[2 * m];
  vpe_jacobian_check(T, y, yp, 2.0e4, nq, " (dynamic)");
  N_VDestroy(y);
  N_VDestroy(yp);
}

static tpjb_transient *make(tpjb_system *S, tpjb_bearing *b, int mode, double zeta,
                            double rtol, tpjb_ctx *ctx) {
  tpjb_transient_params p;
  tpjb_transient_params_default(&p);
  p.pad_elasticity = mode;
  p.pad_damping_ratio = zeta;
  p.bearing = b;
  p.rtol = rtol;
  tpjb_transient *T = NULL;
  CHECK_STATUS(tpjb_transient_create(S, NULL, &p, ctx, &T), 0);
  return T;
}

/* M_q's modes: Mq Q = Q D (D ascending; the lowest frequency last) */
static void modes(int nm, const double *Mq, double *Q, double *D) {
  double E[NMOD * NMOD] = {0};
  memcpy(Q, Mq, sizeof(double) * nm * nm);
  for (int k = 0; k < nm; k++) E[k + nm * k] = 1.0;
  CHECK(LAPACKE_dsygv(LAPACK_COL_MAJOR, 1, 'V', 'L', nm, Q, nm, E, nm, D) == 0);
}

/* the in-vacuum free vibration of pad 1's lowest mode (amplitude a, in
 * units of the q that moves the face by the clearance); *w, *zeta from the
 * recurrence x_{k+1} = c1 x_k + c2 x_{k-1} of the samples' modal
 * coordinate (exact for a damped sinusoid): r^2 = -c2, cos(wd dt) = c1 /
 * (2 r), r = exp(-zeta w dt), wd = w sqrt(1 - zeta^2); *drift: the largest
 * change of the energy over the run relative to its start */
static void vacuum(tpjb_system *S, tpjb_bearing *b, double zeta_in, rec_t *R,
                   double *w, double *zeta, double *drift, tpjb_ctx *ctx) {
  tpjb_transient *T = make(S, b, TPJB_TRANSIENT_PADS_DYNAMIC, zeta_in, 1e-10, ctx);
  tpjb__tr_pe_vacuum(T);
  const tpjb_solid_pressure_basis *bs;
  const double *Mq, *Cq;
  const int nm = tpjb__tr_pe_basis(T, 0, &bs, &Mq, &Cq);
  double Q[NMOD * NMOD], D[NMOD];
  modes(nm, Mq, Q, D);
  const double *v1 = Q + nm * (nm - 1);
  const double w1 = 1.0 / sqrt(D[nm - 1]);
  const int npe = tpjb_transient_n_pad_states(T);
  double *a0 = calloc((size_t)npe, sizeof(double));
  /* every pad's lowest mode, q = A v1 (the face's largest move 0.1 um) */
  double wmax = 0.0;
  for (int c = 0; c < bs->nc; c++) {
    double wc = 0.0;
    for (int k = 0; k < nm; k++) wc += bs->Wm[k + nm * c] * v1[k];
    wmax = fmax(wmax, fabs(wc));
  }
  const double A = 1e-7 / wmax;
  double *qs = calloc((size_t)npe, sizeof(double)); /* q_static, u = 0 */
  tpjb__tr_pe_start(T, qs, NULL);
  for (int i = 0; i < npe / (2 * nm); i++)
    for (int k = 0; k < nm; k++) a0[i * nm + k] = A * v1[k];
  for (int k = 0; k < npe; k++) a0[k] += qs[k];
  tpjb_transient_set_pad_start(T, a0);
  double x0[32];
  tpjb_transient_base_state(T, x0);
  R->T = T;
  R->npe = npe;
  R->pe = calloc((size_t)npe, sizeof(double));
  R->ns = 0;
  const double period = 2.0 * TPJB_PI / w1;
  const int st = tpjb_transient_run(T, 0.0, x0, NULL, 12.0 * period, period / 40.0,
                                   record, R, NULL, ctx);
  if (st) printf("vacuum run: %s\n", tpjb_ctx_message(ctx));
  CHECK_STATUS(st, 0);
  /* the modal coordinate s = v1^T Mq q (Mq-orthogonal projection) */
  double *s = malloc(sizeof(double) * R->ns);
  double E0 = NAN;
  *drift = 0.0;
  for (int j = 0; j < R->ns; j++) {
    double mq[NMOD] = {0}, e = 0.0;
    for (int k = 0; k < nm; k++) R->q[j][k] -= qs[k]; /* about q_static */
    for (int k = 0; k < nm; k++)
      for (int l = 0; l < nm; l++) {
        mq[k] += Mq[k + nm * l] * R->q[j][l];
        e += 0.5 * R->u[j][k] * Mq[k + nm * l] * R->u[j][l];
      }
    s[j] = 0.0;
    for (int k = 0; k < nm; k++) s[j] += v1[k] * mq[k], e += 0.5 * R->q[j][k] * R->q[j][k];
    if (j == 0) E0 = e;
    *drift = fmax(*drift, fabs(e - E0) / E0);
  }
  double M[4] = {0}, v[2] = {0};
  for (int j = 1; j + 1 < R->ns; j++) {
    const double a = s[j], c = s[j - 1], y = s[j + 1];
    M[0] += a * a, M[1] += a * c, M[3] += c * c;
    v[0] += a * y, v[1] += c * y;
  }
  M[2] = M[1];
  const double det = M[0] * M[3] - M[1] * M[2];
  const double c1 = (v[0] * M[3] - M[1] * v[1]) / det;
  const double c2 = (M[0] * v[1] - M[2] * v[0]) / det;
  const double dt = R->t[1] - R->t[0];
  const double r = sqrt(-c2), wd = acos(c1 / (2.0 * r)) / dt;
  const double sw = -log(r) / dt; /* zeta w */
  *w = sqrt(wd * wd + sw * sw);
  *zeta = sw / *w;
  printf("vacuum (zeta %.3g): %d samples, omega %.9g rad/s (basis %.9g: %.2e "
         "relative), zeta %.6g, energy drift %.3e\n", zeta_in, R->ns, *w, bs->omega1,
         fabs(*w - bs->omega1) / bs->omega1, *zeta, *drift);
  free(s);
  free(a0);
  free(qs);
  free(R->pe);
  tpjb_transient_destroy(&T);
}

static int release(tpjb_system *S, tpjb_bearing *b, int mode, rec_t *R, double *xe,
                   tpjb_transient_stats *ts, tpjb_ctx *ctx) {
  tpjb_transient *T = make(S, b, mode, 0.0, 1e-8, ctx);
  double x0[32];
  tpjb_transient_base_state(T, x0);
  memcpy(xe, x0, sizeof(double) * 2);
  x0[0] += 0.5e-6;
  x0[1] += 0.5e-6;
  R->T = T;
  R->npe = tpjb_transient_n_pad_states(T);
  R->pe = calloc((size_t)R->npe + 1, sizeof(double));
  R->ns = 0;
  const int st = tpjb_transient_run(T, 0.0, x0, NULL, 10e-3, 5e-5, record, R, ts, ctx);
  if (st) printf("release: %s\n", tpjb_ctx_message(ctx));
  free(R->pe);
  tpjb_transient_destroy(&T);
  return st;
}

static double apart(const rec_t *a, const rec_t *b, const double *xe, double *amp) {
  double d = 0.0;
  *amp = 0.0;
  for (int k = 0; k < a->ns && k < b->ns; k++)
    for (int c = 0; c < 2; c++) {
      if (a->t[k] >= 5e-3) d = fmax(d, fabs(a->x[k][c] - b->x[k][c]));
      *amp = fmax(*amp, fabs(a->x[k][c] - xe[c]));
    }
  return d;
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  tpjb_case *c;
  tpjb_bearing_result *res;
  tpjb_bearing *b;
  vpe_open(NULL, &ctx, &c, &res, &b);
  rec_t *R = calloc(1, sizeof *R), *R2 = calloc(1, sizeof *R2);
  tpjb_system *S = tpjb_bearing_system(b);

  /* ---- 1. M_q against the basis' eigen-solve; C_q in M_q's modes */
  {
    const double zeta = 0.02;
    tpjb_transient *T = make(S, b, TPJB_TRANSIENT_PADS_DYNAMIC, zeta, 1e-6, ctx);
    CHECK(T->ne == 2 * 5 * NMOD && T->N == 2 * T->m + 100);
    const tpjb_solid_pressure_basis *bs;
    const double *Mq, *Cq;
    const int nm = tpjb__tr_pe_basis(T, 0, &bs, &Mq, &Cq);
    CHECK(nm == NMOD);
    double Q[NMOD * NMOD], D[NMOD];
    modes(nm, Mq, Q, D);
    const double w1 = 1.0 / sqrt(D[nm - 1]);
    printf("M_q: lowest natural frequency %.9g rad/s (%.2f Hz), the basis' "
           "%.9g rad/s: %.2e relative; highest %.1f Hz\n", w1, w1 / (2 * TPJB_PI),
           bs->omega1, fabs(w1 - bs->omega1) / bs->omega1,
           1.0 / sqrt(D[0]) / (2 * TPJB_PI));
    CHECK(fabs(w1 - bs->omega1) <= 1e-9 * bs->omega1);
    double off = 0.0, diag = 0.0;
    for (int k = 0; k < nm; k++)
      for (int l = 0; l < nm; l++) {
        double e = 0.0;
        for (int i = 0; i < nm; i++)
          for (int j = 0; j < nm; j++) e += Q[i + nm * k] * Cq[i + nm * j] * Q[j + nm * l];
        /* Q^T Cq Q = diag(2 zeta omega_k D_k) (mass-normalized: 2 zeta omega_k) */
        const double want = k == l ? 2.0 * zeta * sqrt(D[k]) : 0.0;
        off = fmax(off, fabs(e - want));
        diag = fmax(diag, fabs(want));
      }
    printf("C_q in M_q's modes: %.3e of %.3e off 2 zeta omega_k D_k\n", off, diag);
    CHECK(off <= 1e-12 * diag);
    /* ---- 2. the Jacobian */
    jacobian_fd(T);
    tpjb_transient_destroy(&T);
  }

  /* ---- 1b. the linear modes at the equilibrium: the rotor's and the
   * pads' lowest, quasi-static and dynamic */
  {
    double _Complex sr[2], sp[2];
    const int modes2[2] = {TPJB_TRANSIENT_PADS_QUASI_STATIC, TPJB_TRANSIENT_PADS_DYNAMIC};
    for (int k = 0; k < 2; k++) {
      tpjb_transient_params p;
      tpjb_transient_params_default(&p);
      p.pad_elasticity = modes2[k];
      p.bearing = b;
      p.jacobian_reuse = -1.0;
      tpjb_transient *T = NULL;
      CHECK_STATUS(tpjb_transient_create(S, NULL, &p, ctx, &T), 0);
      sr[k] = vpe_pencil(T, -700.0 + 1150.0 * I);
      sp[k] = vpe_pencil(T, -350.0 + 11360.0 * I);
      tpjb_transient_destroy(&T);
    }
    printf("rotor mode: quasi-static %.2f%+.2fi, dynamic %.2f%+.2fi 1/s; pad mode: "
           "quasi-static %.1f%+.1fi, dynamic %.1f%+.1fi 1/s\n", creal(sr[0]), cimag(sr[0]),
           creal(sr[1]), cimag(sr[1]), creal(sp[0]), cimag(sp[0]), creal(sp[1]),
           cimag(sp[1]));
    /* the elastic inertia 8.5 times above the rotor mode: a small shift */
    CHECK(cabs(sr[1] - sr[0]) <= 0.01 * cabs(sr[0]));
  }

  /* ---- 3. in vacuum */
  {
    double w, z, drift;
    vacuum(S, b, 0.0, R, &w, &z, &drift, ctx);
    tpjb_transient *T = make(S, b, TPJB_TRANSIENT_PADS_DYNAMIC, 0.0, 1e-6, ctx);
    const tpjb_solid_pressure_basis *bs;
    const double *Mq, *Cq;
    tpjb__tr_pe_basis(T, 0, &bs, &Mq, &Cq);
    const double w_basis = bs->omega1;
    tpjb_transient_destroy(&T);
    CHECK(fabs(w - w_basis) <= 1e-6 * w_basis);
    CHECK(fabs(z) <= 1e-6);
    CHECK(drift <= 1e-6);
    vacuum(S, b, 0.05, R, &w, &z, &drift, ctx);
    CHECK(fabs(w - w_basis) <= 1e-6 * w_basis);
    CHECK(fabs(z - 0.05) <= 1e-6 * 0.05);
  }

  /* ---- 4. the massless limit against quasi-static */
  {
    double xe[2], amp;
    tpjb_transient_stats tq, td;
    CHECK_STATUS(release(S, b, TPJB_TRANSIENT_PADS_QUASI_STATIC, R, xe, &tq, ctx), 0);
    CHECK_STATUS(release(S, b, TPJB_TRANSIENT_PADS_DYNAMIC, R2, xe, &td, ctx), 0);
    const double d1 = apart(R, R2, xe, &amp);
    printf("steel pads: dynamic release %.3e m from the quasi-static (5-10 ms) of %.3e m "
           "(%ld and %ld steps)\n", d1, amp, td.steps, tq.steps);
    tpjb_case *c2;
    tpjb_bearing_result *res2;
    tpjb_bearing *b2;
    vpe_scaled(ctx, c, 1.0, 1e-4, &c2, &res2, &b2);
    CHECK(fabs(res2->h_min - res->h_min) <= 1e-12 * res->h_min);
    tpjb_system *S2 = tpjb_bearing_system(b2);
    CHECK_STATUS(release(S2, b2, TPJB_TRANSIENT_PADS_QUASI_STATIC, R, xe, &tq, ctx), 0);
    CHECK_STATUS(release(S2, b2, TPJB_TRANSIENT_PADS_DYNAMIC, R2, xe, &td, ctx), 0);
    const double d4 = apart(R, R2, xe, &amp);
    printf("density x 1e-4: dynamic release %.3e m from the quasi-static (5-10 ms) of %.3e m "
           "(%ld and %ld steps)\n", d4, amp, td.steps, tq.steps);
    CHECK(R->ns == R2->ns && R->ns > 100);
    CHECK(d1 > 1e-3 * amp);
    CHECK(d4 <= 0.1 * d1);
    vpe_free(c2, res2, &b2);
  }

  free(R);
  free(R2);
  vpe_close(&ctx, c, res, &b);
  return test_report("verify_transient_pad_dynamic");
}
