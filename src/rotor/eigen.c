/* tpjb rotor: damped eigenvalues, mode shapes, whirl direction and the
 * iteration of the bearing coefficients at each mode's own frequency.
 * docs/theory/rotor.md R19-R22.
 *
 * R19  first-order form of s^2 M + s D + K: with M = L L^T (Cholesky)
 *        A = [0 I; -M^-1 K  -M^-1 D],  eigenvalues by dgeev;
 *      with a singular M (massless DOFs) the pencil
 *        [0 I; -K -D] - s [I 0; 0 M]  by dggev, infinite roots dropped.
 * R20  eigenvector of a selected root by Newton's method on the quadratic
 *      eigenproblem T(s) x = 0, T = s^2 M + s D + K, normalized c^T x = 1:
 *        u = T(s)^-1 T'(s) x,  s <- s - 1 / (c^T u),  x <- u / (c^T u)
 *      (complex LU of the second-order n x n matrix, quadratic convergence).
 * R21  whirl: x + i y = F e^{i w t} + B e^{-i w t}, F = (X + i Y)/2,
 *      B = conj(X - i Y)/2 per node; forward fraction sum |F|^2 / sum
 *      (|F|^2 + |B|^2) (F, B swapped for clockwise spin); planar when
 *      sum ||F|^2 - |B|^2| < 0.02 sum (|F|^2 + |B|^2) (line orbits).
 * R22  coefficients at the mode's frequency: the Newton steps of R20 with
 *      D, K rebuilt from the bearings' reduced coefficients at w = Im s
 *      each step, to |ds| <= tol |s|. */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

#include "rotor_impl.h"

void tpjb_rotor_eig_params_default(tpjb_rotor_eig_params *p) {
  if (!p) return;
  p->n_modes = 6;
  p->frequency = TPJB_BEARING_FREQ_SYNCHRONOUS;
  p->tol = 1e-8;
  p->max_iter = 50;
  p->min_frequency = 1e-6;
  p->max_damping_ratio = 0.9;
}

const char *tpjb_whirl_name(tpjb_whirl w) {
  switch (w) {
  case TPJB_WHIRL_FORWARD: return "forward";
  case TPJB_WHIRL_BACKWARD: return "backward";
  case TPJB_WHIRL_MIXED: return "mixed";
  case TPJB_WHIRL_PLANAR: return "planar";
  default: return "none";
  }
}

typedef struct {
  double re, im, mag;
} root;

static int root_cmp(const void *a, const void *b) {
  const root *x = a, *y = b;
  if (x->mag != y->mag) return x->mag < y->mag ? -1 : 1;
  return (x->im > y->im) - (x->im < y->im);
}

/* Eigenvalues of s^2 M + s D + K (m x m row-major, contiguous) into re, im
 * (room for 2 m), sorted; work: room for 3 (2m)^2 + 16 m doubles. */
static int pencil_eigenvalues(int m, const double *M, const double *D,
                              const double *K, int *n_out, double *re,
                              double *im, double *work, double *wk,
                              lapack_int lw, tpjb_ctx *ctx) {
  const int n2 = 2 * m;
  const size_t N2 = (size_t)n2 * n2;
  double *A = work, *B = work + N2, *X = work + 2 * N2;
  double *ar = X + N2, *ai = ar + n2, *be = ai + n2;
  lapack_int info;
  /* Cholesky of M in B (first m x m block as scratch) */
  memcpy(B, M, (size_t)m * m * sizeof *B);
  info = m > 0 ? LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'L', m, B, m) : 0;
  int nfound = 0;
  if (info == 0) {
    /* X = M^-1 [K D]  (m x 2m) */
    for (int i = 0; i < m; i++)
      for (int j = 0; j < m; j++) {
        X[i * n2 + j] = K[i * m + j];
        X[i * n2 + m + j] = D[i * m + j];
      }
    info = LAPACKE_dpotrs(LAPACK_ROW_MAJOR, 'L', m, n2, B, m, X, n2);
    if (info != 0)
      return TPJB_ERROR(ctx, TPJB_ERR_INTERNAL, "rotor: dpotrs info %d",
                        (int)info);
    memset(A, 0, N2 * sizeof *A);
    for (int i = 0; i < m; i++) {
      A[i * n2 + m + i] = 1.0;
      for (int j = 0; j < n2; j++) A[(m + i) * n2 + j] = -X[i * n2 + j];
    }
    /* the eigenvalues of A^T (the row-major array read column-major) are
     * those of A */
    info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', n2, A, n2, ar, ai,
                              NULL, 1, NULL, 1, wk, lw);
    if (info != 0)
      return TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                        "rotor: the eigenvalue iteration (dgeev) failed "
                        "(info %d)",
                        (int)info);
    for (int i = 0; i < n2; i++) {
      re[nfound] = ar[i];
      im[nfound] = ai[i];
      nfound++;
    }
  } else {
    /* singular M: generalized form (column-major: transposes) */
    memset(A, 0, N2 * sizeof *A);
    memset(B, 0, N2 * sizeof *B);
    for (int i = 0; i < m; i++) {
      A[i * n2 + m + i] = 1.0;
      B[i * n2 + i] = 1.0;
      for (int j = 0; j < m; j++) {
        A[(m + i) * n2 + j] = -K[i * m + j];
        A[(m + i) * n2 + m + j] = -D[i * m + j];
        B[(m + i) * n2 + m + j] = M[i * m + j];
      }
    }
    info = LAPACKE_dggev_work(LAPACK_COL_MAJOR, 'N', 'N', n2, A, n2, B, n2, ar,
                              ai, be, NULL, 1, NULL, 1, wk, lw);
    if (info != 0)
      return TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                        "rotor: the eigenvalue iteration (dggev) failed "
                        "(info %d)",
                        (int)info);
    double amax = 0.0;
    for (int i = 0; i < n2; i++)
      if (fabs(be[i]) > 1e-300) {
        double a = hypot(ar[i], ai[i]) / fabs(be[i]);
        if (isfinite(a) && a > amax && fabs(be[i]) > 1e-13 * hypot(ar[i], ai[i])) amax = a;
      }
    for (int i = 0; i < n2; i++) {
      double mag = hypot(ar[i], ai[i]);
      if (!(fabs(be[i]) > 1e-13 * mag) || be[i] == 0.0) continue; /* infinite */
      double sr = ar[i] / be[i], si = ai[i] / be[i];
      if (!isfinite(sr) || !isfinite(si)) continue;
      if (hypot(sr, si) > 1e10 * (amax > 0 ? amax : 1.0)) continue;
      re[nfound] = sr;
      im[nfound] = si;
      nfound++;
    }
  }
  /* sort */
  root *rt = (root *)(void *)A; /* A is free now */
  for (int i = 0; i < nfound; i++) rt[i] = (root){re[i], im[i], hypot(re[i], im[i])};
  qsort(rt, (size_t)nfound, sizeof *rt, root_cmp);
  for (int i = 0; i < nfound; i++) re[i] = rt[i].re, im[i] = rt[i].im;
  *n_out = nfound;
  return TPJB_SUCCESS;
}

int tpjb_rotor_eigenvalues(int n, const double *M, const double *D,
                           const double *K, int *n_out, double *re, double *im,
                           tpjb_ctx *ctx) {
  if (n < 1 || !M || !D || !K || !n_out || !re || !im)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "rotor: invalid arguments");
  size_t len = 3 * (size_t)(2 * n) * (2 * n) + 16 * (size_t)n;
  lapack_int lw = tpjb__eig_lwork(n);
  double *w = tpjb_malloc(ctx, (len + (size_t)lw) * sizeof *w);
  if (!w) return TPJB_ERR_NOMEM;
  int st = pencil_eigenvalues(n, M, D, K, n_out, re, im, w, w + len, lw, ctx);
  tpjb_free(ctx, w);
  return st;
}

/* ---- the rotor's pencil on its free DOFs ---------------------------------- */

/* Free-DOF blocks of M, Kt, Dt (contiguous m x m) with the supports at
 * whirl frequency Omega (< 0: synchronous). */
static int free_blocks(tpjb_rotor *r, double Omega, double *Mf, double *Kf,
                       double *Df, tpjb_ctx *ctx) {
  const int n = r->n_dofs, m = r->n_free;
  double Om[TPJB_ROTOR_MAX_SUPPORTS];
  for (int s = 0; s < TPJB_ROTOR_MAX_SUPPORTS; s++) Om[s] = Omega;
  int st = tpjb_rotor_assemble(r, Om, r->w1, r->w2, ctx);
  if (st < 0) return st;
  for (int i = 0; i < m; i++)
    for (int j = 0; j < m; j++) {
      int a = r->free[i], b = r->free[j];
      if (Mf) Mf[i * m + j] = r->M[a * n + b];
      Kf[i * m + j] = r->w1[a * n + b];
      Df[i * m + j] = r->w2[a * n + b];
    }
  return TPJB_SUCCESS;
}

int tpjb__zlu_solve(int n, double complex *A, int *ipiv, double complex *b,
                    int nrhs, tpjb_ctx *ctx) {
  lapack_int info = LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n,
                                   (lapack_complex_double *)A, n,
                                   (lapack_int *)ipiv);
  if (info < 0)
    return TPJB_ERROR(ctx, TPJB_ERR_INTERNAL, "rotor: zgetrf info %d", (int)info);
  if (info > 0) return TPJB_ERR_SINGULAR;
  info = LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', n, nrhs,
                        (const lapack_complex_double *)A, n,
                        (const lapack_int *)ipiv, (lapack_complex_double *)b, n);
  if (info != 0)
    return TPJB_ERROR(ctx, TPJB_ERR_INTERNAL, "rotor: zgetrs info %d", (int)info);
  return TPJB_SUCCESS;
}

/* One Newton step of R20 at s with the blocks Mf, Kf, Df (m x m):
 * x (normalized c^T x = 1 with c = e_ic) -> x, s. Returns |ds|. */
static int newton_step(tpjb_rotor *r, int m, const double *Mf,
                       const double *Kf, const double *Df, double complex *s,
                       double complex *x, int ic, double *ds, tpjb_ctx *ctx) {
  double complex *T = r->zw, *u = r->zv, sv = *s;
  for (int attempt = 0; attempt < 3; attempt++) {
    for (int j = 0; j < m; j++)
      for (int i = 0; i < m; i++) {
        size_t k = (size_t)i * m + j;
        T[i + (size_t)j * m] = sv * sv * Mf[k] + sv * Df[k] + Kf[k];
      }
    for (int i = 0; i < m; i++) {
      double complex t = 0.0;
      for (int j = 0; j < m; j++) {
        size_t k = (size_t)i * m + j;
        t += (2.0 * sv * Mf[k] + Df[k]) * x[j];
      }
      u[i] = t;
    }
    int st = tpjb__zlu_solve(m, T, r->ipiv, u, 1, ctx);
    if (st == TPJB_ERR_SINGULAR) { /* exactly on the root: step aside */
      sv += 1e-10 * cabs(sv) * (1.0 + I);
      continue;
    }
    if (st < 0) return st;
    double complex cu = u[ic];
    if (cabs(cu) == 0.0 || !isfinite(creal(cu)) || !isfinite(cimag(cu)))
      return TPJB_ERR_SINGULAR;
    double complex snew = sv - 1.0 / cu;
    for (int i = 0; i < m; i++) x[i] = u[i] / cu;
    *ds = cabs(snew - *s);
    *s = snew;
    return TPJB_SUCCESS;
  }
  return TPJB_ERR_SINGULAR;
}

static int max_index(int m, const double complex *x) {
  int k = 0;
  double a = -1.0;
  for (int i = 0; i < m; i++)
    if (cabs(x[i]) > a) a = cabs(x[i]), k = i;
  return k;
}

/* Whirl of a mode from its free-DOF vector x (R21). */
static void whirl_of(const tpjb_rotor *r, const double complex *x,
                     tpjb_rotor_mode *md) {
  double sf = 0.0, sb = 0.0, nf = 0.0, nb = 0.0, lin = 0.0;
  const double complex *full = x; /* indexed through the free map below */
  int dir = r->p->direction;
  for (int node = 0; node < r->n_nodes; node++) {
    double complex X = 0, Y = 0;
    for (int k = 0; k < r->n_free; k++) {
      if (r->free[k] == 4 * node) X = full[k];
      if (r->free[k] == 4 * node + 1) Y = full[k];
    }
    double F = cabs(X + I * Y) / 2.0, B = cabs(conj(X) + I * conj(Y)) / 2.0;
    if (dir < 0) {
      double t = F;
      F = B;
      B = t;
    }
    sf += F * F;
    sb += B * B;
    lin += fabs(F * F - B * B);
    if (F >= B) nf += F * F + B * B;
    else nb += F * F + B * B;
  }
  double tot = sf + sb;
  md->forward_fraction = tot > 0 ? sf / tot : 0.5;
  double mixed = tot > 0 ? fmin(nf, nb) / tot : 0.0;
  /* line orbits first: their sense (and so forward/backward/mixed) is
   * decided by round-off and would differ between BLAS kernels */
  if (tot > 0 && lin < 0.02 * tot) md->whirl = TPJB_WHIRL_PLANAR;
  else if (mixed > 0.1) md->whirl = TPJB_WHIRL_MIXED;
  else md->whirl = sf >= sb ? TPJB_WHIRL_FORWARD : TPJB_WHIRL_BACKWARD;
}

static void fill_mode(tpjb_rotor_mode *md, double complex s) {
  md->re = creal(s);
  md->im = cimag(s);
  md->natural_frequency = cabs(s);
  md->damped_frequency = cimag(s);
  md->log_dec = md->im > 0 ? -2.0 * TPJB_PI * md->re / md->im : INFINITY;
  md->damping_ratio = md->natural_frequency > 0 ? -md->re / md->natural_frequency : 0.0;
}

static void store_shape(const tpjb_rotor *r, const double complex *x,
                        double *shape) {
  /* expand, normalize to the largest semi-major axis 1 (R21) */
  double amax = 0.0;
  int kmax = 0;
  for (int node = 0; node < r->n_nodes; node++) {
    double complex X = 0, Y = 0;
    for (int k = 0; k < r->n_free; k++) {
      if (r->free[k] == 4 * node) X = x[k];
      if (r->free[k] == 4 * node + 1) Y = x[k];
    }
    double a = cabs(X + I * Y) / 2.0 + cabs(conj(X) + I * conj(Y)) / 2.0;
    if (a > amax) amax = a, kmax = node;
    shape[4 * node + 0] = creal(X);
    shape[4 * node + 1] = cimag(X);
    shape[4 * node + 2] = creal(Y);
    shape[4 * node + 3] = cimag(Y);
  }
  double complex X = shape[4 * kmax] + I * shape[4 * kmax + 1];
  double complex Y = shape[4 * kmax + 2] + I * shape[4 * kmax + 3];
  double complex ref = cabs(X) >= cabs(Y) ? X : Y;
  double complex f = amax > 0 && cabs(ref) > 0 ? conj(ref) / (cabs(ref) * amax) : 1.0;
  for (int node = 0; node < r->n_nodes; node++) {
    double complex a = (shape[4 * node] + I * shape[4 * node + 1]) * f;
    double complex b = (shape[4 * node + 2] + I * shape[4 * node + 3]) * f;
    shape[4 * node] = creal(a);
    shape[4 * node + 1] = cimag(a);
    shape[4 * node + 2] = creal(b);
    shape[4 * node + 3] = cimag(b);
  }
}

typedef struct {
  tpjb_rotor_mode md;
  int idx;
} mode_sort;

static int mode_cmp(const void *a, const void *b) {
  const mode_sort *x = a, *y = b;
  if (x->md.natural_frequency != y->md.natural_frequency)
    return x->md.natural_frequency < y->md.natural_frequency ? -1 : 1;
  return (x->idx > y->idx) - (x->idx < y->idx);
}

int tpjb_rotor_modes_compute(tpjb_rotor *r, const tpjb_rotor_eig_params *p,
                             tpjb_rotor_modes *out, double *shapes,
                             tpjb_ctx *ctx) {
  if (!r || !out) return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "rotor: NULL argument");
  tpjb_rotor_eig_params dp;
  if (!p) {
    tpjb_rotor_eig_params_default(&dp);
    p = &dp;
  }
  const double t0 = tpjb_wall_time();
  const int m = r->n_free;
  memset(out, 0, sizeof *out);
  out->speed = r->speed;
  int want = p->n_modes < 1 ? 1 : p->n_modes;
  if (want > TPJB_ROTOR_MAX_MODES) want = TPJB_ROTOR_MAX_MODES;
  const size_t mm = (size_t)m * m;
  double *Mf = r->Mf, *Kf = r->Kf, *Df = r->Df, *re = r->eig_re;
  double complex *xs = r->xs;
  double *im = re + 2 * m;
  int st = free_blocks(r, -1.0, Mf, Kf, Df, ctx);
  int nroots = 0;
  if (st == 0)
    st = pencil_eigenvalues(m, Mf, Df, Kf, &nroots, re, im, r->sw, r->lwork,
                            (lapack_int)r->lwork_len, ctx);
  out->eig_solves++;
  if (st) goto done;
  double smax = 0.0;
  for (int i = 0; i < nroots; i++) smax = fmax(smax, hypot(re[i], im[i]));
  const double fmin_ = fmax(p->min_frequency, 1e-9 * smax);
  mode_sort sel[TPJB_ROTOR_MAX_MODES];
  memset(sel, 0, sizeof sel);
  int nsel = 0;
  for (int i = 0; i < nroots; i++) {
    if (im[i] < -fmin_) continue;
    if (fabs(im[i]) <= fmin_ ||
        -re[i] >= p->max_damping_ratio * hypot(re[i], im[i])) {
      out->n_real++; /* real or overdamped (R19) */
      continue;
    }
    if (nsel < want) {
      sel[nsel].idx = nsel;
      fill_mode(&sel[nsel].md, re[i] + I * im[i]);
      nsel++;
    }
  }
  /* eigenvectors and (R22) the coefficients at each mode's frequency */
  for (int k = 0; k < nsel; k++) {
    tpjb_rotor_mode *md = &sel[k].md;
    double complex s = md->re + I * md->im, *x = xs + (size_t)k * m;
    for (int i = 0; i < m; i++) x[i] = 1.0 + 0.01 * i;
    int ic = 0;
    double ds = 0.0;
    /* two steps with the synchronous blocks: the vector */
    for (int it = 0; it < 2 && st == 0; it++) {
      st = newton_step(r, m, Mf, Kf, Df, &s, x, ic, &ds, ctx);
      out->lu_solves++;
      if (st == 0 && it == 0) {
        ic = max_index(m, x);
        double complex c = x[ic];
        for (int i = 0; i < m; i++) x[i] /= c;
      }
    }
    if (st) {
      if (st == TPJB_ERR_SINGULAR) st = 0; /* keep the dgeev value */
      else goto done;
    }
    if (p->frequency == TPJB_BEARING_FREQ_SYNCHRONOUS) {
      s = md->re + I * md->im; /* the dense solver's value */
      md->bearing_frequency = r->speed;
      md->converged = 1;
    } else {
      double *Kf2 = r->Kf2, *Df2 = r->Df2;
      int conv = 0, it;
      for (it = 1; it <= p->max_iter; it++) {
        double Om = fabs(cimag(s));
        if ((st = free_blocks(r, Om, NULL, Kf2, Df2, ctx)) != 0) break;
        st = newton_step(r, m, Mf, Kf2, Df2, &s, x, ic, &ds, ctx);
        out->lu_solves++;
        if (st) break;
        if (ds <= p->tol * cabs(s) && fabs(fabs(cimag(s)) - Om) <= p->tol * cabs(s)) {
          conv = 1;
          break;
        }
      }
      if (st == TPJB_ERR_SINGULAR) st = 0;
      if (st) goto done;
      md->iterations = it > p->max_iter ? p->max_iter : it;
      md->converged = conv;
      md->bearing_frequency = fabs(cimag(s));
      if (cimag(s) < 0) s = conj(s);
      fill_mode(md, s);
    }
    whirl_of(r, x, md);
  }
  qsort(sel, (size_t)nsel, sizeof *sel, mode_cmp);
  out->n_modes = nsel;
  for (int k = 0; k < nsel; k++) {
    out->modes[k] = sel[k].md;
    if (shapes)
      store_shape(r, xs + (size_t)sel[k].idx * m,
                  shapes + (size_t)k * r->n_nodes * 4);
  }
done:
  (void)mm;
  out->time = tpjb_wall_time() - t0;
  return st;
}
