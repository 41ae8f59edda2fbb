/* Helpers of the tests of the TEHD pads' deformation in the mechanical
 * transient (verify_transient_pad_elastic.c, verify_transient_pad_dynamic.c,
 * docs/theory/transient.md T18): the rigid-journal florence-five-pad-tehd
 * at its static solution, the transient's exact Jacobian as a dense
 * matrix, the pencil's mode at the equilibrium and the Jacobian against
 * central differences of the residual. Static functions (one test a
 * program); test.h's counters. */
#ifndef VERIFY_PAD_ELASTIC_COMMON_H
#define VERIFY_PAD_ELASTIC_COMMON_H

#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "test.h"
#include "tpjb/io.h"
#include "tpjb/transient.h"
#include "transient/transient_impl.h"

/* florence-five-pad-tehd at 30 x 10 film cells a pad, solved statically
 * (*ctx through the allocator al, NULL: the default). */
static void vpe_open(const tpjb_allocator *al, tpjb_ctx **ctx, tpjb_case **c,
                     tpjb_bearing_result **res, tpjb_bearing **b) {
  tpjb_ctx_create(al, ctx);
  *c = malloc(sizeof **c);
  *res = malloc(sizeof **res);
  const char *sets[] = {"mesh.circumferential=30", "mesh.axial=10"};
  *b = NULL;
  CHECK_STATUS(tpjb_io_case_read("florence-five-pad-tehd", sets, 2, *c, *ctx), 0);
  CHECK_STATUS(tpjb_bearing_create(*c, *ctx, b), 0);
  CHECK_STATUS(tpjb_bearing_solve_static(*b, *ctx, *res), 0);
}

/* The case c with the pads' Young's modulus and density scaled (E_factor,
 * rho_factor), created and solved statically in ctx. */
static void vpe_scaled(tpjb_ctx *ctx, const tpjb_case *c, double E_factor,
                       double rho_factor, tpjb_case **c2, tpjb_bearing_result **res2,
                       tpjb_bearing **b2) {
  *c2 = malloc(sizeof **c2);
  *res2 = malloc(sizeof **res2);
  **c2 = *c;
  (*c2)->tehd.pad.E *= E_factor;
  (*c2)->tehd.pad.rho *= rho_factor;
  *b2 = NULL;
  CHECK_STATUS(tpjb_bearing_create(*c2, ctx, b2), 0);
  CHECK_STATUS(tpjb_bearing_solve_static(*b2, ctx, *res2), 0);
}

/* A case, its result and bearing freed (vpe_open's, vpe_scaled's). */
static void vpe_free(tpjb_case *c, tpjb_bearing_result *res, tpjb_bearing **b) {
  tpjb_bearing_destroy(b);
  free(c);
  free(res);
}

/* vpe_open's case, bearing, result and context freed. */
static void vpe_close(tpjb_ctx **ctx, tpjb_case *c, tpjb_bearing_result *res,
                      tpjb_bearing **b) {
  vpe_free(c, res, b);
  tpjb_ctx_destroy(ctx);
}

/* the dense J = dG/dy + cj dG/dy' at (y, yp) */
static void vpe_dense_jacobian(tpjb_transient *T, double cj, N_Vector y, N_Vector yp,
                               double *dense) {
  const int N = T->N;
  SUNMatrix J = SUNSparseMatrix(N, N, T->nnzJ, CSC_MAT, T->sun);
  N_Vector r = N_VNew_Serial(N, T->sun);
  SUNMatZero(J);
  CHECK(tpjb__tr_jacobian(0.0, cj, y, yp, r, J, T, NULL, NULL, NULL) == 0);
  const sunindextype *Jcp = SUNSparseMatrix_IndexPointers(J);
  const sunindextype *Jri = SUNSparseMatrix_IndexValues(J);
  const double *Ax = SUNSparseMatrix_Data(J);
  memset(dense, 0, sizeof(double) * (size_t)N * N);
  for (int col = 0; col < N; col++)
    for (sunindextype k = Jcp[col]; k < Jcp[col + 1]; k++)
      dense[Jri[k] + (size_t)N * col] += Ax[k];
  SUNMatDestroy(J);
  N_VDestroy(r);
}

/* the finite eigenvalue of A + s B with Im s > 0 (LAPACK dggev) nearest
 * to s_guess */
static double _Complex vpe_pencil_mode(int N, const double *A, const double *B,
                                       double _Complex s_guess) {
  double *a = malloc(sizeof(double) * (size_t)N * N);
  double *b = malloc(sizeof(double) * (size_t)N * N);
  double *ar = malloc(sizeof(double) * N), *ai = malloc(sizeof(double) * N);
  double *be = malloc(sizeof(double) * N);
  for (int k = 0; k < N * N; k++) a[k] = A[k], b[k] = -B[k];
  double _Complex best = NAN;
  double dbest = INFINITY;
  if (LAPACKE_dggev(LAPACK_COL_MAJOR, 'N', 'N', N, a, N, b, N, ar, ai, be, NULL, 1,
                    NULL, 1) == 0)
    for (int k = 0; k < N; k++) {
      if (fabs(be[k]) < 1e-14 * hypot(ar[k], ai[k])) continue; /* infinite */
      const double _Complex sk = (ar[k] + ai[k] * I) / be[k];
      if (getenv("PE_DEBUG") && cabs(sk) < 3e4)
        printf("  eig %.3f%+.3fi\n", creal(sk), cimag(sk));
      if (cimag(sk) <= 0.0) continue;
      if (cabs(sk - s_guess) < dbest) dbest = cabs(sk - s_guess), best = sk;
    }
  free(a);
  free(b);
  free(ar);
  free(ai);
  free(be);
  return best;
}

/* the pencil of the transient's exact Jacobian at the equilibrium (A + s
 * B: J = A + c_j B): the mode nearest s_guess */
static double _Complex vpe_pencil(tpjb_transient *T, double _Complex s_guess) {
  const int m = T->m, N = T->N;
  N_Vector y = N_VNew_Serial(N, T->sun), yp = N_VNew_Serial(N, T->sun);
  double *yv = N_VGetArrayPointer(y);
  N_VConst(0.0, y);
  N_VConst(0.0, yp);
  tpjb_transient_base_state(T, yv);
  tpjb__tr_pe_start(T, yv + 2 * m, NULL);
  double *A = malloc(sizeof(double) * (size_t)N * N);
  double *B = malloc(sizeof(double) * (size_t)N * N);
  vpe_dense_jacobian(T, 0.0, y, yp, A);
  vpe_dense_jacobian(T, 1.0, y, yp, B);
  for (int k = 0; k < N * N; k++) B[k] -= A[k];
  const double _Complex sm = vpe_pencil_mode(N, A, B, s_guess);
  free(A);
  free(B);
  N_VDestroy(y);
  N_VDestroy(yp);
  return sm;
}

/* The state of the Jacobian's check (new vectors *y, *yp): the base
 * state off the equilibrium (the journal displaced by (2, -3) um, moving
 * at (0.1, -0.2) mm/s), the modal states at the static pressure's
 * projection, the rates 1e-3 (i mod 3); the caller deforms the modes and
 * sets their rates. */
static void vpe_fd_state(tpjb_transient *T, N_Vector *y, N_Vector *yp) {
  const int m = T->m, N = T->N;
  *y = N_VNew_Serial(N, T->sun);
  *yp = N_VNew_Serial(N, T->sun);
  double *yv = N_VGetArrayPointer(*y), *ypv = N_VGetArrayPointer(*yp);
  N_VConst(0.0, *y);
  tpjb_transient_base_state(T, yv);
  double *at = N_VGetArrayPointer(T->atol);
  tpjb__tr_pe_start(T, yv + 2 * m, NULL);
  tpjb__tr_pe_start(T, yv + 2 * m, at + 2 * m);
  yv[0] += 2e-6;
  yv[1] -= 3e-6;
  yv[m] = 1e-4;
  yv[m + 1] = -2e-4;
  for (int i = 0; i < N; i++) ypv[i] = 1e-3 * (i % 3);
}

/* The Jacobian at (y, yp) and cj against central differences of the
 * residual, column by column (step 1e-5 of the state's scale: the
 * journal's x_scale, its velocity 1000 x_scale, the modal states' atol
 * over the tolerance): the modal rows (row >= 2m, in units of the scale
 * of the state at row + swap for the first nq of them, row - swap after:
 * swap nq when the rows of q and u hold each other's equations, else 0)
 * and the forces' rows against the modal states, each to 1e-5 of its
 * largest entry; what names the report's line. */
static void vpe_jacobian_check(tpjb_transient *T, N_Vector y, N_Vector yp, double cj,
                               int swap, const char *what) {
  const int m = T->m, N = T->N, nq = T->ne / 2;
  N_Vector r1 = N_VNew_Serial(N, T->sun), r2 = N_VNew_Serial(N, T->sun);
  double *yv = N_VGetArrayPointer(y), *ypv = N_VGetArrayPointer(yp);
  const double *at = N_VGetArrayPointer(T->atol);
  double *dense = calloc((size_t)N * N, sizeof(double));
  vpe_dense_jacobian(T, cj, y, yp, dense);
  double err_rows = 0.0, max_rows = 0.0, err_cols = 0.0, max_cols = 0.0;
  for (int col = 0; col < N; col++) {
    double s;
    if (col < m) s = T->x_scale[col];
    else if (col < 2 * m) s = T->x_scale[col - m] * 1000.0;
    else s = at[col] / T->p.atol;
    const double h = 1e-5 * s;
    const double y0 = yv[col], yp0 = ypv[col];
    yv[col] = y0 + h, ypv[col] = yp0 + cj * h;
    tpjb__tr_residual(0.0, y, yp, r1, T);
    yv[col] = y0 - h, ypv[col] = yp0 - cj * h;
    tpjb__tr_residual(0.0, y, yp, r2, T);
    yv[col] = y0, ypv[col] = yp0;
    const double *a = N_VGetArrayPointer(r1), *bb = N_VGetArrayPointer(r2);
    for (int row = 0; row < N; row++) {
      const double fd = (a[row] - bb[row]) / (2.0 * h);
      const double an = dense[row + (size_t)N * col];
      const double rs =
          row >= 2 * m ? at[row < 2 * m + nq ? row + swap : row - swap] / T->p.atol : 1.0;
      if (row >= 2 * m) {
        err_rows = fmax(err_rows, fabs(fd - an) * s / rs);
        max_rows = fmax(max_rows, fabs(fd) * s / rs);
      } else if (col >= 2 * m) {
        err_cols = fmax(err_cols, fabs(fd - an) * s);
        max_cols = fmax(max_cols, fabs(fd) * s);
      }
    }
  }
  printf("jacobian%s: modal rows %.3e of %.3e, forces on the modal states %.3e of %.3e "
         "(scaled)\n", what, err_rows, max_rows, err_cols, max_cols);
  CHECK(max_rows > 0.0 && max_cols > 0.0);
  CHECK(err_rows <= 1e-5 * max_rows);
  CHECK(err_cols <= 1e-5 * max_cols);
  free(dense);
  N_VDestroy(r1);
  N_VDestroy(r2);
}

#endif
