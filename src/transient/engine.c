/* The transient engine: a linear structure on bearing systems, integrated
 * by SUNDIALS IDA with the exact Jacobian in a sparse matrix factorized by
 * KLU. docs/theory/transient.md T2-T9.
 *
 * z = [q (ns structure coordinates); the bearings' pad coordinates] (m),
 * w = z', y = [z; w] (N = 2 m). Residual (T6)
 *   G = [ z' - w ;  M w' + (C + W(t) G) w + K z - f(t) - sum_b E_b F_b ]
 * E_b the incidence of bearing b's coordinates (journal minus pedestal,
 * its pads) in z. */
#include <ida/ida.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "tpjb/film.h"
#include "tpjb/pad.h"
#include "pad_elastic.h"
#include "transient_impl.h"

/* The horizon of the consistent initial condition in units of the rate
 * scale's time 1 / r (T2, T4): IDACalcIC's Newton step is 1e-3 of it. */
#define IC_HORIZON 100.0

void tpjb_transient_params_default(tpjb_transient_params *p) {
  memset(p, 0, sizeof *p);
  p->rtol = 1e-6;
  p->atol = 0.0;
  p->rate_scale = 0.0;
  p->journal_mass = 0.0;
  p->gravity = 9.80665;
  p->pad_inertia = 1;
  p->max_steps = 20000;
  p->h_max = 0.0;
  p->contact_failures = 20;
  p->contact_window = 1e-4;
  p->jfo_cells = 2.0;
  p->jacobian_reuse = 1e-3;
  p->n_speed = 0;
  p->reduction = TPJB_TRANSIENT_FULL;
  p->cutoff = 0.0;
  p->n_modes = 0;
  p->film_model = TPJB_TRANSIENT_FILM_EXACT;
  p->film_tol = 0.0;
  p->sample_films = TPJB_TRANSIENT_FILM_EXACT;
}

/* ---- create ------------------------------------------------------------ */

void tpjb_transient_destroy(tpjb_transient **trp) {
  if (!trp || !*trp) return;
  tpjb_transient *tr = *trp;
  tpjb_ctx *ctx = tr->actx;
  if (tr->ida) IDAFree(&tr->ida);
  if (tr->LS) SUNLinSolFree(tr->LS);
  if (tr->J) SUNMatDestroy(tr->J);
  if (tr->y) N_VDestroy(tr->y);
  if (tr->yp) N_VDestroy(tr->yp);
  if (tr->ys) N_VDestroy(tr->ys);
  if (tr->id) N_VDestroy(tr->id);
  if (tr->atol) N_VDestroy(tr->atol);
  if (tr->sun) SUNContext_Free(&tr->sun);
  for (int b = 0; b < TR_MAX_BEARINGS; b++) {
    tr_bearing *B = &tr->b[b];
    tpjb_free(ctx, B->pos);
    tpjb_free(ctx, B->F);
    tpjb_free(ctx, B->dFdx);
    tpjb_free(ctx, B->dFdv);
    tpjb_free(ctx, B->ev);
    tpjb_free(ctx, B->eJx);
    tpjb_free(ctx, B->eJv);
    tpjb_free(ctx, B->eev);
    tpjb_free(ctx, B->eblk);
    tpjb__tr_sample_destroy(B, ctx);
  }
  tpjb_free(ctx, tr->Pcp);
  tpjb_free(ctx, tr->Pri);
  tpjb_free(ctx, tr->Mv);
  tpjb_free(ctx, tr->Cv);
  tpjb_free(ctx, tr->Kv);
  tpjb_free(ctx, tr->Gv);
  tpjb_free(ctx, tr->Jcp);
  tpjb_free(ctx, tr->Jri);
  tpjb_free(ctx, tr->f0);
  tpjb_free(ctx, tr->unb_b);
  tpjb_free(ctx, tr->frc_b);
  tpjb_free(ctx, tr->x_scale);
  tpjb_free(ctx, tr->work);
  tpjb_free(ctx, tr->z0);
  tpjb_free(ctx, tr->jc_y);
  tpjb_free(ctx, tr->T);
  tpjb__tr_plant_destroy(tr);
  tpjb__tr_pe_destroy(tr);
  tpjb_free(ctx, tr);
  *trp = NULL;
}

/* Bearing b's local coordinates (T5): the journal X, Y as journal minus
 * pedestal, the pads at z = pad0 + i - 2. */
static void bearing_local(tr_bearing *B, const int jz[2], const int pz[2],
                          int pad0) {
  B->nl = 0;
  B->jz[0] = jz[0];
  B->jz[1] = jz[1];
  B->pz[0] = pz[0];
  B->pz[1] = pz[1];
  B->pad0 = pad0;
  for (int d = 0; d < 2; d++) B->loc[B->nl++] = jz[d];
  for (int d = 0; d < 2; d++)
    if (pz[d] >= 0) B->loc[B->nl++] = pz[d];
  for (int i = 0; i < B->map.n; i++) {
    const tpjb_system_dof *dof = &B->map.dof[i];
    if (dof->kind == TPJB_DOF_X || dof->kind == TPJB_DOF_Y) {
      const int d = dof->kind == TPJB_DOF_X ? 0 : 1;
      B->nc[i] = 1;
      B->ca[i][0] = d;
      B->cc[i][0] = 1.0;
      if (pz[d] >= 0) {
        int l = 2;
        while (B->loc[l] != pz[d]) l++;
        B->nc[i] = 2;
        B->ca[i][1] = l;
        B->cc[i][1] = -1.0;
      }
    } else {
      B->nc[i] = 1;
      B->ca[i][0] = B->nl;
      B->cc[i][0] = 1.0;
      B->loc[B->nl++] = pad0 + (i - 2);
    }
  }
}

int tpjb__tr_create(const tr_model *md, const tpjb_transient_params *p,
                    tpjb_ctx *ctx, tpjb_transient **out) {
  *out = NULL;
  if (p->sample_films != TPJB_TRANSIENT_FILM_EXACT &&
      p->sample_films != TPJB_TRANSIENT_FILM_EXPANSION)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient: sample_films must be TPJB_TRANSIENT_FILM_EXACT or "
                      "_EXPANSION (got %d)", p->sample_films);
  if (!(p->rtol > 0.0 && p->rtol < 1.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient: rtol must be in (0, 1) (got %g)", p->rtol);
  if (p->n_speed < 0 || p->n_speed > TPJB_TRANSIENT_MAX_SPEEDS)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient: speed profile of %d points (0 to %d)",
                      p->n_speed, TPJB_TRANSIENT_MAX_SPEEDS);
  for (int k = 0; k < p->n_speed; k++) {
    if (!(isfinite(p->speed_w[k]) && p->speed_w[k] >= 0.0) ||
        !isfinite(p->speed_t[k]))
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "transient: speed profile point %d: (%g s, %g rad/s) "
                        "needs a finite time and a speed >= 0",
                        k + 1, p->speed_t[k], p->speed_w[k]);
    if (k > 0 && !(p->speed_t[k] > p->speed_t[k - 1]))
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "transient: speed profile times must increase (point "
                        "%d: %g s after %g s)",
                        k + 1, p->speed_t[k], p->speed_t[k - 1]);
  }
  if (p->n_forces < 0 || p->n_forces > TPJB_TRANSIENT_MAX_FORCES)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient: %d forces (0 to %d)", p->n_forces,
                      TPJB_TRANSIENT_MAX_FORCES);
  for (int k = 0; k < p->n_forces; k++) {
    const tpjb_transient_force *fc = &p->forces[k];
    int ok = isfinite(fc->amplitude[0]) && isfinite(fc->amplitude[1]) &&
             isfinite(fc->phase[0]) && isfinite(fc->phase[1]) &&
             isfinite(fc->frequency) && fc->frequency >= 0.0 &&
             isfinite(fc->order) && fc->order >= 0.0 &&
             isfinite(fc->t_start) && isfinite(fc->duration) &&
             fc->duration >= 0.0;
    if (!ok)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "transient: forces[%d]: amplitudes, phases and t_start "
                        "finite, frequency, order and duration >= 0 (got "
                        "frequency %g rad/s, order %g, duration %g s)",
                        k + 1, fc->frequency, fc->order, fc->duration);
  }
  if (md->nb > TR_MAX_BEARINGS)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient: %d bearings (max %d)",
                      md->nb, TR_MAX_BEARINGS);
  tpjb_transient *tr = tpjb_calloc(ctx, 1, sizeof *tr);
  if (!tr) return TPJB_ERR_NOMEM;
  tr->ctx = tr->actx = ctx;
  tr->p = *p;
  if (!(tr->p.atol > 0.0)) tr->p.atol = 1e-3 * tr->p.rtol;
  if (tr->p.max_steps <= 0) tr->p.max_steps = 20000;
  if (tr->p.contact_failures <= 0) tr->p.contact_failures = 20;
  if (!(tr->p.contact_window > 0.0)) tr->p.contact_window = 1e-4;
  const int ns = tr->ns = md->ns;
  tr->nb = md->nb;
  tr->direction = md->direction >= 0 ? 1 : -1;
  tr->speed = md->speed;
  tr->n_unb = md->n_unb;
  memcpy(tr->unb_amount, md->unb_amount, sizeof tr->unb_amount);
  memcpy(tr->unb_phase, md->unb_phase, sizeof tr->unb_phase);
  /* the angle is 0 at t = 0 (T8) */
  if (p->n_speed > 0) {
    double w, a, f;
    tr->phi0 = 0.0;
    tpjb__tr_speed(tr, 0.0, &w, &a, &f);
    tr->phi0 = -f;
  }

  /* bearings: maps and local coordinates, pads after the structure */
  int m = ns;
  for (int b = 0; b < md->nb; b++) {
    tr_bearing *B = &tr->b[b];
    B->S = md->S[b];
    B->subtract_load = md->subtract_load;
    B->cond = *tpjb_system_conditions(B->S);
    if (B->cond.cavitation == TPJB_PAD_CAVITATION_JFO) tr->jfo = 1;
    tpjb_system_map_spec spec;
    memset(&spec, 0, sizeof spec);
    spec.journal = 1;
    tpjb_system_map_build(B->S, md->spec[b] ? md->spec[b] : &spec, &B->map);
    bearing_local(B, md->jz[b], md->pz[b], m);
    B->scale_x = B->map.dof[0].x_scale;
    m += B->map.n - 2;
  }
  tr->m = m;
  const int pst = tpjb__tr_plant_create(tr, md, ctx); /* the plants' states */
  if (pst < 0) {
    tpjb_transient_destroy(&tr);
    return pst;
  }
  const int est = tpjb__tr_pe_create(tr, md, ctx); /* T18 */
  if (est < 0) {
    tpjb_transient_destroy(&tr);
    return est;
  }
  const int N = tr->N = 2 * m + tr->na + tr->ne;

  /* dense occupancy of the pattern (create only) */
  unsigned char *occ = tpjb_calloc(ctx, (size_t)m * (size_t)m, 1);
  double *Md = tpjb_calloc(ctx, (size_t)m * (size_t)m, sizeof(double));
  int fail = !occ || !Md;
  if (!fail) {
    for (int i = 0; i < ns; i++)
      for (int j = 0; j < ns; j++) {
        const size_t a = (size_t)i * ns + j;
        if ((md->M && md->M[a] != 0.0) || (md->C && md->C[a] != 0.0) ||
            (md->K && md->K[a] != 0.0) || (md->G && md->G[a] != 0.0))
          occ[(size_t)j * m + i] = 1;
        if (md->M) Md[(size_t)j * m + i] = md->M[a];
      }
    for (int b = 0; b < md->nb; b++) {
      tr_bearing *B = &tr->b[b];
      for (int a = 0; a < B->nl; a++)
        for (int e = 0; e < B->nl; e++)
          occ[(size_t)B->loc[e] * m + B->loc[a]] = 1;
      /* the pads' mass (D5-D8) on their coordinates */
      if (md->pad_inertia) {
        const int n = B->map.n;
        double *Mp = tpjb_calloc(ctx, (size_t)n * n, sizeof(double));
        if (!Mp) {
          fail = 1;
          break;
        }
        tpjb_system_mass(B->S, &B->map, NULL, Mp);
        for (int i = 2; i < n; i++)
          for (int k = 2; k < n; k++)
            Md[(size_t)(B->pad0 + k - 2) * m + B->pad0 + i - 2] +=
                Mp[i + n * k];
        tpjb_free(ctx, Mp);
      }
    }
    /* the TABLE supports' blocks, whatever their values at the start */
    for (int q = 0; q < md->n_tab; q++)
      for (int a = 0; a < 4; a++)
        for (int e = 0; e < 4; e++)
          if (md->tab[q].z[a] >= 0 && md->tab[q].z[e] >= 0)
            occ[(size_t)md->tab[q].z[e] * m + md->tab[q].z[a]] = 1;
    for (int i = 0; i < m; i++) occ[(size_t)i * m + i] = 1; /* diagonal */
  }
  if (!fail) {
    int nnz = 0;
    for (size_t a = 0; a < (size_t)m * m; a++) nnz += occ[a];
    tr->nnzP = nnz;
    tr->Pcp = tpjb_calloc(ctx, (size_t)m + 1, sizeof(int));
    tr->Pri = tpjb_calloc(ctx, (size_t)nnz, sizeof(int));
    tr->Mv = tpjb_calloc(ctx, (size_t)nnz, sizeof(double));
    tr->Cv = tpjb_calloc(ctx, (size_t)nnz, sizeof(double));
    tr->Kv = tpjb_calloc(ctx, (size_t)nnz, sizeof(double));
    tr->Gv = tpjb_calloc(ctx, (size_t)nnz, sizeof(double));
    tr->nnzJ = 2 * (nnz + m) + tpjb__tr_plant_nnz(tr);
    tr->nnzJ += tpjb__tr_pe_nnz(tr);
    tr->Jcp = tpjb_calloc(ctx, (size_t)N + 1, sizeof(sunindextype));
    tr->Jri = tpjb_calloc(ctx, (size_t)tr->nnzJ, sizeof(sunindextype));
    tr->f0 = tpjb_calloc(ctx, (size_t)(ns > 0 ? ns : 1), sizeof(double));
    tr->unb_b = tpjb_calloc(ctx, (size_t)(md->n_unb > 0 ? md->n_unb : 1) * 2 *
                                     (size_t)(ns > 0 ? ns : 1),
                            sizeof(double));
    tr->frc_b = tpjb_calloc(ctx, (size_t)(p->n_forces > 0 ? p->n_forces : 1) *
                                     2 * (size_t)(ns > 0 ? ns : 1),
                            sizeof(double));
    tr->x_scale = tpjb_calloc(ctx, (size_t)m, sizeof(double));
    tr->work = tpjb_calloc(ctx, (size_t)m, sizeof(double));
    tr->z0 = tpjb_calloc(ctx, (size_t)m, sizeof(double));
    tr->jc_y = tpjb_calloc(ctx, (size_t)N, sizeof(double));
    fail = !tr->Pcp || !tr->Pri || !tr->Mv || !tr->Cv || !tr->Kv || !tr->Gv ||
           !tr->Jcp || !tr->Jri || !tr->f0 || !tr->unb_b || !tr->x_scale ||
           !tr->work || !tr->z0 || !tr->frc_b || !tr->jc_y;
  }
  if (!fail) {
    int k = 0;
    for (int c = 0; c < m; c++) {
      tr->Pcp[c] = k;
      for (int r = 0; r < m; r++) {
        if (!occ[(size_t)c * m + r]) continue;
        tr->Pri[k] = r;
        tr->Mv[k] = Md[(size_t)c * m + r];
        if (r < ns && c < ns) {
          const size_t a = (size_t)r * ns + c;
          tr->Cv[k] = md->C ? md->C[a] : 0.0;
          tr->Kv[k] = md->K ? md->K[a] : 0.0;
          tr->Gv[k] = md->G ? md->G[a] : 0.0;
        }
        k++;
      }
    }
    tr->Pcp[m] = k;
    /* the TABLE supports (T5b): their pattern positions */
    tr->n_tab = md->n_tab;
    for (int q = 0; q < md->n_tab; q++) {
      tr_table *T = &tr->tab[q];
      *T = md->tab[q];
      for (int a = 0; a < 4; a++)
        for (int e = 0; e < 4; e++) {
          T->pos[a][e] = -1;
          const int r = T->z[a], c = T->z[e];
          if (r < 0 || c < 0) continue;
          for (int pk = tr->Pcp[c]; pk < tr->Pcp[c + 1]; pk++)
            if (tr->Pri[pk] == r) T->pos[a][e] = pk;
        }
    }
    /* J's pattern (T7): column c: row c then m + P(:, c), column m + c:
     * row c then m + P(:, c) */
    sunindextype q = 0;
    for (int half = 0; half < 2; half++)
      for (int c = 0; c < m; c++) {
        tr->Jcp[half * m + c] = q;
        tr->Jri[q++] = c;
        for (int kk = tr->Pcp[c]; kk < tr->Pcp[c + 1]; kk++)
          tr->Jri[q++] = m + tr->Pri[kk];
        q += tpjb__tr_plant_rows(tr, half * m + c, tr->Jri + q);
        q += tpjb__tr_pe_rows(tr, half * m + c, tr->Jri + q);
      }
    for (int c = 2 * m; c < 2 * m + tr->na; c++) { /* the plants' columns */
      tr->Jcp[c] = q;
      q += tpjb__tr_plant_rows(tr, c, tr->Jri + q);
      q += tpjb__tr_pe_rows(tr, c, tr->Jri + q); /* T18d */
    }
    for (int c = 2 * m + tr->na; c < N; c++) { /* T18 */
      tr->Jcp[c] = q;
      q += tpjb__tr_pe_rows(tr, c, tr->Jri + q);
    }
    tr->Jcp[N] = q;
    for (int b = 0; b < md->nb && !fail; b++) {
      tr_bearing *B = &tr->b[b];
      const int n = B->map.n, nl = B->nl;
      B->pos = tpjb_calloc(ctx, (size_t)nl * nl, sizeof(int));
      B->F = tpjb_calloc(ctx, (size_t)n, sizeof(double));
      B->dFdx = tpjb_calloc(ctx, (size_t)n * n, sizeof(double));
      B->dFdv = tpjb_calloc(ctx, (size_t)n * n, sizeof(double));
      const int np = tpjb_system_n_pads(B->S);
      B->ev = tpjb_calloc(ctx, (size_t)(np > 0 ? np : 1), sizeof(tpjb_pad_eval));
      B->eJx = tpjb_calloc(ctx, (size_t)n * n, sizeof(double));
      B->eJv = tpjb_calloc(ctx, (size_t)n * n, sizeof(double));
      B->eev = tpjb_calloc(ctx, (size_t)(np > 0 ? np : 1), sizeof(tpjb_pad_eval));
      B->eblk = tpjb_calloc(ctx, (2 * TR_CHAIN + 2) * (size_t)n * n, sizeof(double));
      fail = !B->pos || !B->F || !B->dFdx || !B->dFdv || !B->ev || !B->eJx ||
             !B->eJv || !B->eev || !B->eblk;
      if (!fail && tr->p.sample_films == TPJB_TRANSIENT_FILM_EXPANSION)
        fail = tpjb__tr_sample_create(tr, B, ctx) < 0; /* T17 samples */
      if (!fail) {
        B->cJ = B->eblk;
        B->bJx = B->cJ + 2 * TR_CHAIN * (size_t)n * n;
        B->bJv = B->bJx + (size_t)n * n;
      }
      for (int a = 0; a < nl && !fail; a++)
        for (int e = 0; e < nl; e++) {
          const int r = B->loc[a], c = B->loc[e];
          int kk = tr->Pcp[c];
          while (tr->Pri[kk] != r) kk++;
          B->pos[a * nl + e] = kk;
        }
    }
  }
  tpjb_free(ctx, occ);
  tpjb_free(ctx, Md);
  if (!fail) {
    if (md->f0) memcpy(tr->f0, md->f0, sizeof(double) * (size_t)ns);
    if (md->n_unb)
      memcpy(tr->unb_b, md->unb_b,
             sizeof(double) * (size_t)md->n_unb * 2 * (size_t)ns);
    if (p->n_forces && md->frc_b)
      memcpy(tr->frc_b, md->frc_b,
             sizeof(double) * (size_t)p->n_forces * 2 * (size_t)ns);
    for (int i = 0; i < ns; i++)
      tr->x_scale[i] = md->x_scale ? md->x_scale[i] : 1.0;
    for (int b = 0; b < md->nb; b++) {
      tr_bearing *B = &tr->b[b];
      tpjb_system_gather(&B->map, tpjb_system_state_of(B->S), B->xs);
      for (int i = 2; i < B->map.n; i++) {
        tr->x_scale[B->pad0 + i - 2] = B->map.dof[i].x_scale;
        tr->z0[B->pad0 + i - 2] = B->xs[i];
      }
    }
  }
  if (fail) {
    tpjb_transient_destroy(&tr);
    return TPJB_ERR_NOMEM;
  }

  fail = SUNContext_Create(NULL, &tr->sun) != 0;
  if (!fail) {
    tr->y = N_VNew_Serial(N, tr->sun);
    tr->yp = N_VNew_Serial(N, tr->sun);
    tr->ys = N_VNew_Serial(N, tr->sun);
    tr->id = N_VNew_Serial(N, tr->sun);
    tr->atol = N_VNew_Serial(N, tr->sun);
    tr->J = SUNSparseMatrix(N, N, tr->nnzJ, CSC_MAT, tr->sun);
    fail = !tr->y || !tr->yp || !tr->ys || !tr->id || !tr->atol || !tr->J;
  }
  if (!fail) {
    memcpy(SUNSparseMatrix_IndexPointers(tr->J), tr->Jcp,
           sizeof(sunindextype) * (size_t)(N + 1));
    memcpy(SUNSparseMatrix_IndexValues(tr->J), tr->Jri,
           sizeof(sunindextype) * (size_t)tr->nnzJ);
    tr->LS = SUNLinSol_KLU(tr->y, tr->J, tr->sun);
    tr->ida = IDACreate(tr->sun);
    fail = !tr->LS || !tr->ida ||
           IDASetErrHandlerFn(tr->ida, tpjb__tr_ida_error_handler, tr) != IDA_SUCCESS;
  }
  if (!fail) {
    N_VConst(0.0, tr->y);
    N_VConst(0.0, tr->yp);
    N_VConst(1.0, tr->atol);
    fail = IDAInit(tr->ida, tpjb__tr_residual, 0.0, tr->y, tr->yp) != IDA_SUCCESS ||
           IDASetUserData(tr->ida, tr) != IDA_SUCCESS ||
           IDASVtolerances(tr->ida, tr->p.rtol, tr->atol) != IDA_SUCCESS ||
           IDASetLinearSolver(tr->ida, tr->LS, tr->J) != IDA_SUCCESS ||
           IDASetJacFn(tr->ida, tpjb__tr_jacobian) != IDA_SUCCESS ||
           IDASetMaxNumSteps(tr->ida, tr->p.max_steps) != IDA_SUCCESS ||
           (tr->p.h_max > 0.0 &&
            IDASetMaxStep(tr->ida, tr->p.h_max) != IDA_SUCCESS);
  }
  /* differential components (T2): every z; w where its row of M is not
   * zero (a massless pad's velocity is algebraic) */
  if (!fail) {
    double *id = N_VGetArrayPointer(tr->id);
    for (int i = 0; i < m; i++) id[i] = 1.0, id[m + i] = 0.0;
    for (int k = 0; k < tr->nnzP; k++)
      if (tr->Mv[k] != 0.0) id[m + tr->Pri[k]] = 1.0;
    tpjb__tr_plant_id(tr, id + 2 * m);
    tpjb__tr_pe_id(tr, id + 2 * m + tr->na);
    fail = IDASetId(tr->ida, tr->id) != IDA_SUCCESS;
  }
  if (fail) {
    tpjb_transient_destroy(&tr);
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM,
                      "transient: SUNDIALS IDA set-up failed (%d states)", N);
  }
  *out = tr;
  return TPJB_SUCCESS;
}

/* ---- accessors --------------------------------------------------------- */

int tpjb_transient_bearing_last(const tpjb_transient *tr, int b, const double **x,
                                const double **v, const tpjb_pad_eval **ev) {
  if (!tr || b < 0 || b >= tr->nb) return TPJB_ERR_INPUT;
  if (x) *x = tr->b[b].xs;
  if (v) *v = tr->b[b].vs;
  if (ev) *ev = tr->b[b].ev;
  return TPJB_SUCCESS;
}

/* 1 when the film expansion runs (T17): asked for, and not under JFO, the
 * plant's states or T18's elastic pads, where the films stay exact */
static int expansion_runs(const tpjb_transient *tr) {
  return tr->p.film_model == TPJB_TRANSIENT_FILM_EXPANSION && !tr->jfo && tr->na == 0 &&
         tr->ne == 0;
}

int tpjb_transient_samples_expanded(const tpjb_transient *tr) {
  return tr && tr->p.sample_films == TPJB_TRANSIENT_FILM_EXPANSION && expansion_runs(tr);
}

int tpjb_transient_n_state(const tpjb_transient *tr) { return tr->m; }
int tpjb_transient_n_bearings(const tpjb_transient *tr) { return tr->nb; }

const tpjb_system_map *tpjb_transient_bearing_map(const tpjb_transient *tr,
                                                  int b, int *pad0) {
  if (!tr || b < 0 || b >= tr->nb) return NULL;
  if (pad0) *pad0 = tr->b[b].pad0;
  return &tr->b[b].map;
}

const tpjb_system_map *tpjb_transient_map(const tpjb_transient *tr) {
  return tr->nb > 0 ? &tr->b[0].map : NULL;
}

void tpjb_transient_base_state(const tpjb_transient *tr, double *x) {
  memcpy(x, tr->z0, sizeof(double) * (size_t)tr->m);
}

const tpjb_transient_reduction_report *
tpjb_transient_reduction(const tpjb_transient *tr) {
  return &tr->red;
}


/* ---- mass-conserving cavitation (T15) ---------------------------------- */

/* 1 when every pad of bearing B holds a fill-fraction history committed at
 * t (a run continuing one that ended at t, or a restored checkpoint). */
static int history_at(const tr_bearing *B, double t) {
  for (int i = 0; i < tpjb_system_n_pads(B->S); i++) {
    double t_old = NAN;
    if (!tpjb_pad_history(tpjb_system_pad(B->S, i), &t_old, NULL, NULL) ||
        t_old != t)
      return 0;
  }
  return 1;
}

/* Commit the JFO bearings' histories at the accepted state y at t (one
 * film solve per pad, J7 step 2); first: the run's start, where a history
 * already committed at t is kept. */
static int jfo_commit(tpjb_transient *tr, const double *y, double t,
                      int first, tpjb_ctx *ctx) {
  const int m = tr->m;
  double W, A, phi;
  tpjb__tr_speed(tr, t, &W, &A, &phi);
  for (int b = 0; b < tr->nb; b++) {
    tr_bearing *B = &tr->b[b];
    if (B->cond.cavitation != TPJB_PAD_CAVITATION_JFO) continue;
    if (first && history_at(B, t)) continue;
    tpjb__tr_bearing_gather(B, y, y + m);
    if (B->plant) tpjb__tr_plant_apply(tr, b, y + 2 * m);
    if (tr->p.n_speed > 0) {
      tpjb_pad_conditions c = B->cond;
      c.omega = W;
      tpjb_system_set_conditions(B->S, &c);
    }
    tr->residuals++;
    int st = tpjb_system_commit_state(B->S, &B->map, B->xs, B->vs, t, ctx);
    if (st < 0) return st;
  }
  return TPJB_SUCCESS;
}

/* The step bound of the JFO splitting: jfo_cells times the shortest cell
 * transit dx / (omega R) at the run's highest speed; 0: none. */
static double jfo_step_bound(const tpjb_transient *tr) {
  if (!(tr->p.jfo_cells > 0.0)) return 0.0;
  double w = tr->speed;
  for (int k = 0; k < tr->p.n_speed; k++) w = fmax(w, tr->p.speed_w[k]);
  double transit = INFINITY;
  for (int b = 0; b < tr->nb; b++) {
    const tr_bearing *B = &tr->b[b];
    if (B->cond.cavitation != TPJB_PAD_CAVITATION_JFO) continue;
    const double wb = fmax(w, fabs(B->cond.omega));
    for (int i = 0; i < tpjb_system_n_pads(B->S); i++) {
      const tpjb_film *f = tpjb_pad_film(tpjb_system_pad(B->S, i));
      const double U = wb * tpjb_film_geometry_of(f)->R;
      if (U > 0.0) transit = fmin(transit, tpjb_film_dx(f) / U);
    }
  }
  return isfinite(transit) ? tr->p.jfo_cells * transit : 0.0;
}

/* ---- run --------------------------------------------------------------- */

/* T18: Newton on the pads' modal states at (y, t) with q' = 0 */
static int pads_consistent(tpjb_transient *tr, double *y, double t,
                           tpjb_ctx *ctx) {
  double W, A, phi;
  tpjb__tr_speed(tr, t, &W, &A, &phi);
  for (int it = 0; it < 30; it++) {
    tpjb__tr_pe_rates(tr, NULL);
    tr->jacobians++;
    double d = 0.0;
    int st = tpjb__tr_bearings_eval(tr, y, y + tr->m, t, W, 1, ctx);
    if (st >= 0) st = tpjb__tr_pe_newton(tr, y, &d, ctx);
    if (st < 0) return st;
    if (d <= 1e-10) return TPJB_SUCCESS;
  }
  return TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                    "transient: the pads' elastic states at t = %g s did not "
                    "converge in 30 Newton steps", t);
}

static int fail_status(tpjb_transient *tr, int flag, double t,
                       tpjb_ctx *ctx) {
  if (tr->status == TPJB_ERR_NO_SOLUTION) {
    char msg[1024];
    snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
    return TPJB_ERROR(ctx, TPJB_ERR_NO_SOLUTION,
                      "transient at t = %.9g s: %s", tr->t_fail, msg);
  }
  if (tr->status < 0 && flag == IDA_RES_FAIL) {
    char msg[1024];
    snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
    return TPJB_ERROR(ctx, tr->status, "transient at t = %.9g s: %s",
                      tr->t_fail, msg);
  }
  char *name = IDAGetReturnFlagName(flag); /* allocated by SUNDIALS */
  const int rc = TPJB_ERROR(
      ctx, TPJB_ERR_NOT_CONVERGED,
      "transient: IDA failed at t = %.9g s: %s (flag %d)%s%s", t,
      name ? name : "?", flag, tr->ida_msg[0] ? ": " : "", tr->ida_msg);
  free(name);
  return rc;
}

/* The films of every bearing at a sample (z, w, t): from the expansion
 * (sample_films expansion, T17 "Samples") unless exact (the run's last
 * sample) or the sample needs the exact films; else one exact solve. */
static int sample_films(tpjb_transient *tr, double t, const double *z,
                        const double *w, int exact, tpjb_ctx *ctx) {
  double W, A, phi;
  tpjb__tr_speed(tr, t, &W, &A, &phi);
  const int from_exp = tr->p.sample_films == TPJB_TRANSIENT_FILM_EXPANSION;
  if (from_exp && !exact && tpjb__tr_sample_expansion(tr, z, w, t, W)) {
    tr->fm_samples++;
  } else {
    tr->residuals++;
    int st = tpjb__tr_bearings_eval(tr, z, w, t, W, 0, ctx);
    if (st < 0) return st;
    /* T17: an exact sample checks the expansions (sample_films exact
     * only: with the expansion's samples the checks are the steps' own,
     * the same whether the run's last sample is exact or not) */
    if (!from_exp && tpjb__tr_expansion_in_use(tr, W))
      for (int b = 0; b < tr->nb; b++) tpjb__tr_expansion_check(tr, &tr->b[b], t);
  }
  for (int b = 0; b < tr->nb; b++) {
    const tr_bearing *B = &tr->b[b];
    tpjb_transient_film *f = &tr->film[b];
    double L[4] = {0, 0, 0, 0};
    if (B->subtract_load) tpjb_system_load(B->S, t, L);
    f->journal[0] = B->xs[0];
    f->journal[1] = B->xs[1];
    f->force[0] = B->F[0] - L[0];
    f->force[1] = B->F[1] - L[1];
    f->h_min = INFINITY;
    f->p_max = -INFINITY;
    for (int i = 0; i < tpjb_system_n_pads(B->S); i++) {
      if (B->ev[i].h_min < f->h_min) f->h_min = B->ev[i].h_min, f->h_min_pad = i;
      if (B->ev[i].p_max > f->p_max) f->p_max = B->ev[i].p_max, f->p_max_pad = i;
    }
  }
  return TPJB_SUCCESS;
}

typedef struct {
  tpjb_transient_output_fn fn;
  tpjb_transient_sample_fn sfn;
  void *user;
} sink;

static int emit(tpjb_transient *tr, const sink *sk, double t, N_Vector yv,
                int exact, tpjb_ctx *ctx, int *rc) {
  const int m = tr->m;
  const double *y = N_VGetArrayPointer(yv);
  if (tr->na)
    tpjb__tr_plant_sample(tr, yv == tr->y ? N_VGetArrayPointer(tr->yp) + 2 * m
                                          : NULL);
  if (tr->ne) tpjb__tr_pe_sample(tr, t, yv); /* T18: q' at the sample */
  if (sk->fn) {
    int r = sk->fn(t, m, y, y + m, sk->user);
    if (r < 0) *rc = r; /* a callback's error is the run's status */
    return r != 0;
  }
  if (!sk->sfn) return 0;
  int st = sample_films(tr, t, y, y + m, exact, ctx);
  if (st == TPJB_ERR_NO_SOLUTION) { /* a film closed at the sample (T14) */
    char msg[1024];
    snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
    st = TPJB_ERROR(ctx, st, "transient at t = %.9g s: %s", t, msg);
  }
  if (st < 0) {
    *rc = st;
    return 1;
  }
  tpjb_transient_sample s;
  s.t = t;
  double acc;
  tpjb__tr_speed(tr, t, &s.speed, &acc, &s.angle);
  s.n = m;
  s.x = y;
  s.v = y + m;
  s.n_bearings = tr->nb;
  s.film = tr->film;
  int r = sk->sfn(&s, sk->user);
  if (r < 0) *rc = r;
  return r != 0;
}

/* 1 for sample k of a run from t0 every dt to t_end when it is the last
 * (the next one beyond t_end, as the loops below decide) */
static int last_sample(double t0, long k, double dt, double t_end) {
  const double tout = t0 + (double)k * dt, next = t0 + (double)(k + 1) * dt;
  return tout >= t_end || next > t_end * (1.0 + 1e-14);
}

static int run(tpjb_transient *tr, double t0, const double *x0,
               const double *v0, double t_end, double dt_out, const sink *sk,
               tpjb_transient_stats *stats, tpjb_ctx *ctx) {
  if (!tr || !x0)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient: NULL argument");
  if (!(t_end > t0) || !(dt_out > 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient: need t_end > t0 and dt_out > 0 (got t0 = "
                      "%g s, t_end = %g s, dt_out = %g s)", t0, t_end, dt_out);
  const double wall0 = tpjb_wall_time();
  long fact0 = 0;
  for (int b = 0; b < tr->nb; b++) fact0 += tpjb_system_factorizations(tr->b[b].S);
  const int m = tr->m;
  tr->ctx = ctx;
  tr->status = 0;
  tr->residuals = tr->jacobians = 0;
  tr->jc_valid = tr->jc_last_reused = 0;
  tr->jc_reused = 0;
  tr->fm = expansion_runs(tr);
  tr->fm_tol = tr->p.film_tol > 0.0 ? tr->p.film_tol : 10.0 * tr->p.rtol;
  tr->fm_expanded = tr->fm_refresh = tr->fm_checks = tr->fm_samples = 0;
  tr->fm_err = 0.0;
  tr->fm_paused = 0;
  tr->fm_paused_steps = 0;
  tr->fm_steps = tr->fm_resumed = tr->fm_pause_len = 0;
  for (int b = 0; b < tr->nb; b++)
    tr->b[b].evalid = 0, tr->b[b].nch = 0, tr->b[b].h_last = INFINITY;
  tr->run_t0 = t0;
  tr->run_dt = dt_out;
  tr->c_n = 0;
  tr->ida_msg[0] = '\0';
  if (stats) memset(stats, 0, sizeof *stats);
  double *y = N_VGetArrayPointer(tr->y), *yp = N_VGetArrayPointer(tr->yp);
  memcpy(y, x0, sizeof(double) * (size_t)m);
  for (int i = 0; i < m; i++) y[m + i] = v0 ? v0[i] : 0.0;
  tpjb__tr_plant_start(tr, y + 2 * m, NULL);
  tpjb__tr_pe_start(tr, y + 2 * m + tr->na, NULL);

  /* absolute tolerances (T4) */
  double rate = tr->p.rate_scale;
  double seed = NAN; /* the speed of derivatives computed at x0 */
  if (!(rate > 0.0) && tr->ns == 2 && tr->nb == 1 && tr->m_j > 0.0) {
    /* rigid journal: its natural frequency on the film at x0 */
    tr_bearing *B = &tr->b[0];
    double W, A, phi;
    tpjb__tr_speed(tr, t0, &W, &A, &phi);
    tr->jacobians++;
    int st = tpjb__tr_bearings_eval(tr, y, y + m, t0, W, 1, ctx);
    if (st < 0) return st;
    seed = W;
    const int n = B->map.n;
    rate = sqrt(0.5 * (fabs(B->dFdx[0]) + fabs(B->dFdx[1 + n])) / tr->m_j);
  }
  if (!(rate > 0.0)) {
    /* rotor: the highest speed of the run */
    rate = tr->speed;
    for (int k = 0; k < tr->p.n_speed; k++) rate = fmax(rate, tr->p.speed_w[k]);
  }
  if (!(rate > 0.0)) rate = 1.0;
  double *at = N_VGetArrayPointer(tr->atol);
  for (int i = 0; i < m; i++) {
    at[i] = tr->p.atol * tr->x_scale[i];
    at[m + i] = at[i] * rate;
  }
  tpjb__tr_plant_start(tr, y + 2 * m, at + 2 * m);
  tpjb__tr_pe_start(tr, y + 2 * m + tr->na, at + 2 * m + tr->na);
  if (isfinite(seed)) tpjb__tr_jacobian_keep(tr, y, seed); /* after the tolerances */
  tr->fm_rate = rate;
  if (tr->fm) { /* the expansions at the initial state (T17) */
    int st = tpjb__tr_expansion_init(tr, y, t0, 0, ctx);
    if (st < 0) return st;
  }
  N_VConst(0.0, tr->yp);
  for (int i = 0; i < m; i++) yp[i] = y[m + i];
  if (tr->jfo) { /* the histories at t0 (J7 step 1) */
    int st = jfo_commit(tr, y, t0, 1, ctx);
    if (st < 0) return st;
  }
  if (tr->ne && !tpjb__tr_pe_given(tr)) { /* T18: the faces in equilibrium
                                            with the films at rest */
    int st = pads_consistent(tr, y, t0, ctx);
    if (st < 0) return st;
  }
  int flag = IDAReInit(tr->ida, t0, tr->y, tr->yp);
  tr->jc_ncf = 0; /* IDAReInit zeroes IDA's counters */
  if (flag == IDA_SUCCESS)
    flag = IDASVtolerances(tr->ida, tr->p.rtol, tr->atol);
  if (flag == IDA_SUCCESS) {
    /* IDACalcIC takes its Newton step h as 1e-3 of the distance to t1: the
     * first sample, but at most IC_HORIZON / rate, so that h stays below
     * the system's time scale 1 / rate (T2: with a 100 s output interval
     * h = 0.1 s is hundreds of the journal's periods on the film, and the
     * initial condition failed at t = 0) */
    const double t1 = t0 + fmin(fmin(dt_out, t_end - t0), IC_HORIZON / rate);
    flag = IDACalcIC(tr->ida, IDA_YA_YDP_INIT, t1);
    if (flag == IDA_SUCCESS) flag = IDAGetConsistentIC(tr->ida, tr->y, tr->yp);
  }
  if (flag != IDA_SUCCESS) return fail_status(tr, flag, t0, ctx);
  if (tr->fm) { /* the consistent state may have moved the algebraic rates */
    int st = tpjb__tr_expansion_step(tr, y, t0, ctx);
    if (st < 0) return st;
  }
  IDASetStopTime(tr->ida, t_end);
  /* impulses (T9b): steps of at most a tenth of the shortest pulse until
   * the last pulse has passed, so that none is stepped over */
  double h_pulse = INFINITY, t_pulse_end = -INFINITY;
  for (int k = 0; k < tr->p.n_forces; k++) {
    const tpjb_transient_force *fc = &tr->p.forces[k];
    if (fc->duration > 0.0 && fc->t_start + fc->duration > t0) {
      h_pulse = fmin(h_pulse, 0.1 * fc->duration);
      t_pulse_end = fmax(t_pulse_end, fc->t_start + fc->duration);
    }
  }
  double h_user = tr->p.h_max > 0.0 ? tr->p.h_max : 0.0;
  if (tr->jfo) {
    const double hj = jfo_step_bound(tr);
    if (hj > 0.0) h_user = h_user > 0.0 ? fmin(h_user, hj) : hj;
    IDASetMaxStep(tr->ida, h_user);
  }
  int limited = 0;
  if (isfinite(h_pulse)) {
    IDASetMaxStep(tr->ida, h_user > 0.0 ? fmin(h_user, h_pulse) : h_pulse);
    limited = 1;
  }

  int rc = TPJB_SUCCESS, stop = 0;
  double t = t0;
  long samples = 0;
  if (sk->fn || sk->sfn) {
    samples++;
    stop = emit(tr, sk, t0, tr->y, 0, ctx, &rc);
  }
  if (tr->jfo || tr->fm) {
    /* single steps, the histories committed after each (J7 step 2) or the
     * film expansions checked (T17), the samples interpolated between
     * them */
    long k = 1;
    while (!stop) {
      flag = IDASolve(tr->ida, t_end, &t, tr->y, tr->yp, IDA_ONE_STEP);
      if (flag < 0) {
        rc = fail_status(tr, flag, t, ctx);
        break;
      }
      if (tr->status) {
        tr->status = 0;
        tpjb_ctx_clear(ctx);
      }
      const int last = flag == IDA_TSTOP_RETURN || t >= t_end;
      for (; !stop; k++) {
        double tout = t0 + (double)k * dt_out;
        if (tout > t_end * (1.0 + 1e-14)) break;
        if (tout > t_end) tout = t_end;
        if (tout > t && !(last && tout >= t_end)) break;
        N_Vector yv = tr->y;
        if (tout < t) {
          yv = tr->ys;
          flag = IDAGetDky(tr->ida, tout, 0, yv);
          if (flag < 0) {
            rc = fail_status(tr, flag, tout, ctx);
            stop = 1;
            break;
          }
        }
        if (sk->fn || sk->sfn) {
          samples++;
          /* the run's last sample exact (the state a summary reports) */
          stop = emit(tr, sk, tout < t ? tout : t, yv, last_sample(t0, k, dt_out, t_end),
                      ctx, &rc);
        }
      }
      if (rc) break;
      int st = tr->jfo ? jfo_commit(tr, y, t, 0, ctx)
                       : tpjb__tr_expansion_step(tr, y, t, ctx);
      if (st < 0) {
        char msg[1024];
        snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
        rc = TPJB_ERROR(ctx, st, "transient at t = %.9g s: %s", t, msg);
        break;
      }
      if (limited && t >= t_pulse_end) {
        IDASetMaxStep(tr->ida, h_user);
        limited = 0;
      }
      if (last) break;
    }
  }
  for (long k = 1; !tr->jfo && !tr->fm && !stop; k++) {
    double tout = t0 + (double)k * dt_out;
    if (tout > t_end * (1.0 + 1e-14)) break;
    if (tout > t_end) tout = t_end;
    flag = IDASolve(tr->ida, tout, &t, tr->y, tr->yp, IDA_NORMAL);
    if (flag < 0) {
      rc = fail_status(tr, flag, t, ctx);
      break;
    }
    if (tr->status) {
      tr->status = 0;
      tpjb_ctx_clear(ctx);
    }
    if (limited && t >= t_pulse_end) {
      IDASetMaxStep(tr->ida, h_user); /* 0: no limit */
      limited = 0;
    }
    if (sk->fn || sk->sfn) {
      samples++;
      stop = emit(tr, sk, t, tr->y, last_sample(t0, k, dt_out, t_end), ctx, &rc);
    }
    if (tout >= t_end) break;
  }
  if (limited) IDASetMaxStep(tr->ida, h_user);
  /* the systems keep the conditions they came with */
  if (tr->p.n_speed > 0)
    for (int b = 0; b < tr->nb; b++)
      tpjb_system_set_conditions(tr->b[b].S, &tr->b[b].cond);
  if (stats) {
    long v = 0;
    IDAGetNumSteps(tr->ida, &v);
    stats->steps = v;
    IDAGetNumErrTestFails(tr->ida, &v);
    stats->rejected = v;
    IDAGetNumNonlinSolvConvFails(tr->ida, &v);
    stats->nonlinear_fails = v;
    stats->residuals = tr->residuals;
    stats->jacobians = tr->jacobians;
    stats->jacobians_reused = tr->jc_reused;
    stats->film_expanded = tr->fm_expanded;
    stats->film_refreshes = tr->fm_refresh;
    stats->film_checks = tr->fm_checks;
    stats->film_error = tr->fm_err;
    stats->film_paused = tr->fm_paused_steps;
    stats->samples_expanded = tr->fm_samples;
    long f = 0;
    for (int b = 0; b < tr->nb; b++) f += tpjb_system_factorizations(tr->b[b].S);
    stats->factorizations = f - fact0;
    stats->samples = samples;
    stats->t_final = t;
    stats->wall = tpjb_wall_time() - wall0;
  }
  return rc;
}

int tpjb_transient_run(tpjb_transient *tr, double t0, const double *x0,
                       const double *v0, double t_end, double dt_out,
                       tpjb_transient_output_fn fn, void *user,
                       tpjb_transient_stats *stats, tpjb_ctx *ctx) {
  sink sk = {fn, NULL, user};
  return run(tr, t0, x0, v0, t_end, dt_out, &sk, stats, ctx);
}

int tpjb_transient_integrate(tpjb_transient *tr, double t0, const double *x0,
                             const double *v0, double t_end, double dt_out,
                             tpjb_transient_sample_fn fn, void *user,
                             tpjb_transient_stats *stats, tpjb_ctx *ctx) {
  sink sk = {NULL, fn, user};
  return run(tr, t0, x0, v0, t_end, dt_out, &sk, stats, ctx);
}
