/* The transient engine's residual and Jacobian callbacks for IDA, the
 * bearings' evaluation at a state and the reuse of their derivatives
 * across Jacobian requests. docs/theory/transient.md T6, T7, T16. */
#include <ida/ida.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "tpjb/film.h"
#include "tpjb/pad.h"
#include "pad_elastic.h"
#include "transient_impl.h"

static int callback_failed(tpjb_transient *tr, int st, double t) {
  if (st == TPJB_ERR_NO_SOLUTION) {
    /* a closed film (T14): IDA retries with a smaller step; trial states
     * that keep closing the film at the same time end the run */
    const double win =
        tr->p.contact_window * fmax(fabs(t - tr->run_t0), tr->run_dt);
    if (tr->c_n > 0 && fabs(t - tr->c_t) <= win) {
      tr->c_n++;
    } else {
      tr->c_n = 1;
      tr->c_t = t;
    }
    if (tr->c_n >= tr->p.contact_failures) {
      tr->status = st;
      tr->t_fail = t;
      return -1;
    }
  }
  if (!tr->status) {
    tr->status = st;
    tr->t_fail = t;
  }
  return st == TPJB_ERR_NO_SOLUTION ? 1 : -1;
}

/* SUNDIALS' messages (T14): kept for the engine's own message, never
 * printed; warnings dropped */
void tpjb__tr_ida_error_handler(int code, const char *module,
                              const char *function, char *msg, void *user) {
  tpjb_transient *tr = user;
  (void)module;
  if (code >= 0) return;
  snprintf(tr->ida_msg, sizeof tr->ida_msg, "%s: %s", function, msg);
}

/* Evaluate every bearing at (z, w, t) with the speed W (with derivatives
 * when jac). */
int tpjb__tr_bearings_eval(tpjb_transient *tr, const double *z, const double *w,
                         double t, double W, int jac, tpjb_ctx *ctx) {
  for (int b = 0; b < tr->nb; b++) {
    int st = tpjb__tr_bearing_solve(tr, b, z, w, t, W, jac, ctx);
    if (st < 0) return st;
    /* T18's sensitivities first: the plant's differences (JFO) evaluate
     * the films again */
    if (jac && tr->b[b].pe && (st = tpjb__tr_pe_derivs(tr, b, ctx)) < 0)
      return st;
    if (jac && tr->b[b].plant && (st = tpjb__tr_plant_derivs(tr, b, t, ctx)) < 0)
      return st;
  }
  return TPJB_SUCCESS;
}

/* The TABLE supports at the speed W (T5b): each table interpolated
 * linearly in speed (held outside), the change since the last update
 * added to the structure's K, C on the support's block (journal +,
 * pedestal +, cross -, as rotor.md R12). */
static void tables_at(tpjb_transient *tr, double W) {
  for (int q = 0; q < tr->n_tab; q++) {
    tr_table *T = &tr->tab[q];
    int k = 0;
    while (k + 1 < T->n && T->w[k + 1] < W) k++;
    double a = 0.0; /* held at the ends */
    int k1 = k;
    if (W > T->w[0] && k + 1 < T->n) {
      k1 = k + 1;
      a = (W - T->w[k]) / (T->w[k1] - T->w[k]);
      if (a > 1.0) a = 1.0;
    }
    for (int i = 0; i < 2; i++)
      for (int j = 0; j < 2; j++) {
        const double K = T->K[k][i][j] + a * (T->K[k1][i][j] - T->K[k][i][j]);
        const double C = T->C[k][i][j] + a * (T->C[k1][i][j] - T->C[k][i][j]);
        const double dK = K - T->Kc[i][j], dC = C - T->Cc[i][j];
        if (dK == 0.0 && dC == 0.0) continue;
        T->Kc[i][j] = K;
        T->Cc[i][j] = C;
        /* (journal i, journal j) +, (pedestal, pedestal) +, cross - */
        const int blocks[4][3] = {{i, j, 1}, {2 + i, 2 + j, 1}, {i, 2 + j, -1},
                                  {2 + i, j, -1}};
        for (int e = 0; e < 4; e++) {
          const int pk = T->pos[blocks[e][0]][blocks[e][1]];
          if (pk < 0) continue;
          tr->Kv[pk] += blocks[e][2] * dK;
          tr->Cv[pk] += blocks[e][2] * dC;
        }
      }
  }
}

/* f(t): the constant force and the unbalance (T9) into out (m; 0 beyond
 * ns). */
static void external_force(const tpjb_transient *tr, double t, double *out) {
  const int ns = tr->ns;
  memset(out, 0, sizeof(double) * (size_t)tr->m);
  if (tr->f0) memcpy(out, tr->f0, sizeof(double) * (size_t)ns);
  double W, A, phi;
  tpjb__tr_speed(tr, t, &W, &A, &phi);
  for (int k = 0; k < tr->p.n_forces; k++) {
    const tpjb_transient_force *fc = &tr->p.forces[k];
    double g[2];
    for (int d = 0; d < 2; d++) {
      if (fc->duration > 0.0) {
        const double s = (t - fc->t_start) / fc->duration;
        g[d] = s >= 0.0 && s <= 1.0 ? fc->amplitude[d] * sin(TPJB_PI * s) : 0.0;
      } else {
        const double th = fc->order > 0.0 ? fc->order * phi : fc->frequency * t;
        g[d] = fc->amplitude[d] * cos(th + fc->phase[d]);
      }
    }
    const double *bx = tr->frc_b + (size_t)k * 2 * ns, *by = bx + ns;
    for (int i = 0; i < ns; i++) out[i] += g[0] * bx[i] + g[1] * by[i];
  }
  if (!tr->n_unb) return;
  const double d = tr->direction;
  for (int u = 0; u < tr->n_unb; u++) {
    const double th = phi + tr->unb_phase[u], c = cos(th), s = sin(th);
    const double a = tr->unb_amount[u];
    const double fx = a * (W * W * c + A * s);
    const double fy = d * a * (W * W * s - A * c);
    const double *bx = tr->unb_b + (size_t)u * 2 * ns, *by = bx + ns;
    for (int i = 0; i < ns; i++) out[i] += fx * bx[i] + fy * by[i];
  }
}

int tpjb__tr_residual(realtype t, N_Vector yy, N_Vector yp, N_Vector rr,
                       void *user) {
  tpjb_transient *tr = user;
  const int m = tr->m;
  const double *z = N_VGetArrayPointer(yy), *w = z + m;
  const double *zp = N_VGetArrayPointer(yp), *wp = zp + m;
  double *r = N_VGetArrayPointer(rr);
  double W, A, phi;
  tpjb__tr_speed(tr, t, &W, &A, &phi);
  if (tr->n_tab && tr->p.n_speed > 0) tables_at(tr, W);
  if (tr->fm) { /* T17: the expansions, the exact films where needed */
    int st = tpjb__tr_expansion_residual(tr, z, w, t, W, tr->ctx);
    if (st < 0) return callback_failed(tr, st, t);
  } else {
    tr->residuals++;
    if (tr->ne) tpjb__tr_pe_rates(tr, zp); /* T18: the faces' squeeze */
    int st = tpjb__tr_bearings_eval(tr, z, w, t, W, 0, tr->ctx);
    if (st < 0) return callback_failed(tr, st, t);
  }
  for (int i = 0; i < m; i++) r[i] = zp[i] - w[i];
  double *g = r + m;
  external_force(tr, t, tr->work);
  for (int i = 0; i < m; i++) g[i] = -tr->work[i];
  for (int c = 0; c < m; c++)
    for (int k = tr->Pcp[c]; k < tr->Pcp[c + 1]; k++)
      g[tr->Pri[k]] += tr->Mv[k] * wp[c] +
                       (tr->Cv[k] + W * tr->Gv[k]) * w[c] + tr->Kv[k] * z[c];
  for (int b = 0; b < tr->nb; b++) {
    const tr_bearing *B = &tr->b[b];
    for (int i = 0; i < B->map.n; i++)
      for (int k = 0; k < B->nc[i]; k++)
        g[B->loc[B->ca[i][k]]] -= B->cc[i][k] * B->F[i];
  }
  if (tr->na) tpjb__tr_plant_residual(tr, t, z, zp, r);
  if (tr->ne) tpjb__tr_pe_residual(tr, z, r); /* T18 */
  return 0;
}

/* The bearings' derivatives dF/dx, dF/dv of the last film Jacobian are
 * kept for this one (T16) when they were computed at a state within
 * d = jacobian_reuse of each coordinate's scale (x_scale for x,
 * x_scale r for v, as the tolerances) and of the speed, IDA had no
 * nonlinear failure since, and this call is not a retry at the time of a
 * call that reused them (the Newton iteration's own retry with a fresh
 * Jacobian). Never under JFO cavitation (its history moves the films
 * every step). */
static int jacobian_reusable(tpjb_transient *tr, double t, const double *y,
                             double W) {
  const double d = tr->p.jacobian_reuse;
  if (!tr->jc_valid || tr->jfo || !(d >= 0.0)) return 0;
  long ncf = 0;
  IDAGetNumNonlinSolvConvFails(tr->ida, &ncf);
  if (ncf != tr->jc_ncf) return 0;
  if (!(fabs(W - tr->jc_W) <= d * fabs(tr->jc_W))) return 0;
  const double *at = N_VGetArrayPointer(tr->atol);
  const double a = tr->p.atol;
  for (int i = 0; i < tr->N; i++)
    if (!(fabs(y[i] - tr->jc_y[i]) <= d * at[i] / a)) return 0;
  if (tr->jc_last_reused && t == tr->jc_t_last) return 0;
  return 1;
}

/* The derivatives just computed at (y, W) become the kept ones. */
void tpjb__tr_jacobian_keep(tpjb_transient *tr, const double *y, double W) {
  memcpy(tr->jc_y, y, sizeof(double) * (size_t)tr->N);
  tr->jc_W = W;
  tr->jc_valid = 1;
  long ncf = 0;
  if (tr->ida) IDAGetNumNonlinSolvConvFails(tr->ida, &ncf);
  tr->jc_ncf = ncf;
}

/* J = dG/dy + cj dG/dy' (T7) */
int tpjb__tr_jacobian(realtype t, realtype cj, N_Vector yy, N_Vector yp,
                       N_Vector rr, SUNMatrix Jm, void *user, N_Vector t1,
                       N_Vector t2, N_Vector t3) {
  (void)yp; (void)rr; (void)t1; (void)t2; (void)t3;
  tpjb_transient *tr = user;
  const int m = tr->m;
  const double *z = N_VGetArrayPointer(yy), *w = z + m;
  double W, A, phi;
  tpjb__tr_speed(tr, t, &W, &A, &phi);
  if (tr->n_tab && tr->p.n_speed > 0) tables_at(tr, W);
  const int expanded = tpjb__tr_expansion_exact_free(tr, t); /* T17 */
  const int reuse = !expanded && jacobian_reusable(tr, t, z, W);
  if (expanded) {
    /* the expansions' derivatives: the exact Jacobian of their residual */
  } else if (reuse) {
    tr->jc_reused++;
  } else {
    tr->jacobians++;
    if (tr->ne) tpjb__tr_pe_rates(tr, N_VGetArrayPointer(yp)); /* T18 */
    int st = tpjb__tr_bearings_eval(tr, z, w, t, W, 1, tr->ctx);
    if (st < 0) {
      tr->jc_valid = 0;
      return callback_failed(tr, st, t);
    }
    tpjb__tr_jacobian_keep(tr, z, W);
    if (tr->fm) tpjb__tr_expansion_candidate(tr, t, W);
  }
  tr->jc_last_reused = reuse;
  tr->jc_t_last = t;
  /* IDA zeroes the matrix, its pattern included: restore it */
  memcpy(SUNSparseMatrix_IndexPointers(Jm), tr->Jcp,
         sizeof(sunindextype) * (size_t)(tr->N + 1));
  memcpy(SUNSparseMatrix_IndexValues(Jm), tr->Jri,
         sizeof(sunindextype) * (size_t)tr->nnzJ);
  double *Ax = SUNSparseMatrix_Data(Jm);
  const sunindextype *Jcp = tr->Jcp;
  for (int c = 0; c < m; c++) {
    double *az = Ax + Jcp[c], *aw = Ax + Jcp[m + c];
    az[0] = cj;
    aw[0] = -1.0;
    for (int k = tr->Pcp[c], j = 1; k < tr->Pcp[c + 1]; k++, j++) {
      az[j] = tr->Kv[k];
      aw[j] = cj * tr->Mv[k] + tr->Cv[k] + W * tr->Gv[k];
    }
  }
  for (int b = 0; b < tr->nb; b++) {
    tr_bearing *B = &tr->b[b];
    const int n = B->map.n, nl = B->nl;
    const double *Jx = B->dFdx, *Jv = B->dFdv;
    if (tr->fm && B->nch) tpjb__tr_expansion_derivs(B, t, &Jx, &Jv);
    for (int i = 0; i < n; i++)
      for (int k = 0; k < n; k++) {
        const double kx = Jx[i + n * k];
        const double kv = Jv[i + n * k];
        if (kx == 0.0 && kv == 0.0) continue;
        for (int a = 0; a < B->nc[i]; a++)
          for (int e = 0; e < B->nc[k]; e++) {
            const int la = B->ca[i][a], le = B->ca[k][e];
            const double cc = B->cc[i][a] * B->cc[k][e];
            const int pk = B->pos[la * nl + le];
            const int col = B->loc[le];
            const int j = 1 + (pk - tr->Pcp[col]);
            Ax[Jcp[col] + j] -= cc * kx;
            Ax[Jcp[m + col] + j] -= cc * kv;
          }
      }
  }
  if (tr->na) tpjb__tr_plant_jacobian(tr, t, cj, z, Ax);
  if (tr->ne) tpjb__tr_pe_jacobian(tr, cj, Ax); /* T18 */
  return 0;
}

