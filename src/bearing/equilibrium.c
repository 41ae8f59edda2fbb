/* tpjb bearing: pads of a bearing and the static equilibrium.
 * overview.md §8.1.
 *
 * Unknowns x: the journal centre (e_X, e_Y) unless it is given, and for
 * each tilting pad its tilt, its pivot deflection (flexible pivot) and its
 * pitch (when enabled). Residuals: the film force plus the load on the
 * journal, the tilt and pitch moments about each pivot, and each pivot's
 * film force minus its reaction. Newton on scaled variables with the exact
 * Jacobian of the discrete equations (Reynolds sensitivities on a frozen
 * cavitated set, pad.c), a step limit and a backtracking line search that
 * also rejects closed films and pads that lost their pressure wedge (the
 * spurious diverging-film root of overview.md §10).
 *
 * That coupled iteration is the fast path. A result it converges to is
 * accepted only when every loaded pad sits on a stable branch and every
 * pad held unloaded could not carry load at its lift-off tilt; otherwise,
 * and whenever it fails, the robust path solves the case again: each pad
 * brought to its own equilibrium at the journal position by a bracketed,
 * safeguarded Newton iteration on the lever of its pressure centre, and a
 * Newton iteration on the journal position alone with the stiffness of the
 * pads condensed into it (docs/theory/equilibrium.md E2-E4).
 *
 * This file is the driver on top (tpjb__bearing_solve_mech and the grid
 * sequencing); the strategies are newton.c, pads.c, robust.c and polar.c,
 * on the evaluation (evaluate.c) and the state (bearing.c), none calling
 * back up (equilibrium_impl.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "equilibrium_impl.h"

/* Grid sequencing of a cold start (no previous state): solve the same case
 * on a grid coarser by 2 in each direction (recursively), then start from
 * its journal position, pad states and cavitated sets. The fine solve then
 * needs a few Newton iterations and active-set iterations instead of a
 * cold descent, each of which costs a fine factorization. Best effort: on
 * any failure the fine solve simply starts cold. */
static void sequence_from_coarse(tpjb_bearing *B, tpjb_ctx *ctx) {
  const tpjb_case *c = &B->c;
  B->seq_ok = 0;
  if (c->mesh.nx < 24 || c->mesh.nz < 12 || (long)c->mesh.nx * c->mesh.nz < 600)
    return;
  tpjb_case cc = *c;
  cc.model.level = TPJB_LEVEL_HD; /* the mechanical start only */
  cc.mesh.nx = c->mesh.nx / 2;
  cc.mesh.nz = c->mesh.nz / 2;
  if (B->half && cc.mesh.nz % 2) cc.mesh.nz++; /* keep the mid-plane fold */
  tpjb_bearing *Bc = NULL;
  tpjb_bearing_result *rc = tpjb_malloc(ctx, sizeof *rc);
  if (!rc) return;
  if (tpjb_bearing_create(&cc, ctx, &Bc) == 0 &&
      tpjb__bearing_solve_mech(Bc, ctx, rc) == 0 && Bc->half == B->half) {
    B->seq_factorizations = rc->factorizations; /* counted in the stats */
    B->journal[0] = Bc->journal[0];
    B->journal[1] = Bc->journal[1];
    memcpy(B->pad_q, Bc->pad_q, sizeof B->pad_q);
    memcpy(B->frozen, Bc->frozen, sizeof B->frozen); /* unloaded pads */
    B->seq_ok = 1;
    B->seq_nx = cc.mesh.nx;
    B->seq_nz = cc.mesh.nz;
    memcpy(B->seq_journal, B->journal, sizeof B->seq_journal);
    memcpy(B->seq_q, B->pad_q, sizeof B->seq_q);
    memcpy(B->seq_frozen, B->frozen, sizeof B->seq_frozen);
    /* Richardson extrapolation (E2): the discretization error of the
     * state is O(h^2), so when the coarse solve itself started from a
     * grid coarser by exactly 2 again, q_fine ~ q_c + (q_c - q_cc)/4;
     * the fine Newton iteration then starts 10 to 100 times closer */
    if (Bc->seq_ok && 2 * cc.mesh.nx == c->mesh.nx &&
        2 * cc.mesh.nz == c->mesh.nz && 2 * Bc->seq_nx == cc.mesh.nx &&
        2 * Bc->seq_nz == cc.mesh.nz) {
      const double w = 0.25;
      if (!c->operating.given_position)
        for (int k = 0; k < 2; k++)
          B->journal[k] += w * (Bc->journal[k] - Bc->seq_journal[k]);
      for (int i = 0; i < B->n_pads; i++)
        if (!Bc->frozen[i] && !Bc->seq_frozen[i])
          for (int k = 0; k < 3; k++)
            B->pad_q[i][k] += w * (Bc->pad_q[i][k] - Bc->seq_q[i][k]);
    }
    B->has_state = 1;
    for (int i = 0; i < B->n_pads; i++) {
      const tpjb_film *ff = tpjb_pad_film(B->pads[i]);
      const tpjb_film *fc = tpjb_pad_film(Bc->pads[i]);
      const unsigned char *cav = tpjb_pad_cavitated(Bc->pads[i]);
      int nxf, nzf, nxc, nzc;
      tpjb_film_size(ff, &nxf, &nzf);
      tpjb_film_size(fc, &nxc, &nzc);
      double *pp = tpjb_malloc(ctx, sizeof(double) * (size_t)nxf * nzf);
      if (!pp) break;
      for (int j = 0; j < nzf; j++) {
        int jc = (int)((j + 0.5) * nzc / nzf);
        for (int k = 0; k < nxf; k++) {
          int kc = (int)((k + 0.5) * nxc / nxf);
          /* below p_cav marks a predicted cavitated cell */
          pp[k + nxf * j] = cav[kc + nxc * jc] ? c->model.p_cav - 1.0 : INFINITY;
        }
      }
      tpjb_pad_predict_pressure(B->pads[i], pp, c->model.p_cav);
      tpjb_free(ctx, pp);
    }
  }
  tpjb_free(ctx, rc);
  tpjb_bearing_destroy(&Bc);
  tpjb_ctx_clear(ctx);
}

/* The mechanical equilibrium with the pads' current film properties
 * (uniform HD viscosity, or a frozen THD temperature field). */
int tpjb__bearing_solve_mech(tpjb_bearing *B, tpjb_ctx *ctx,
                             tpjb_bearing_result *res) {
  const tpjb_case *c = &B->c;
  const tpjb_solver_params *sp = &c->solver;
  double t0 = tpjb_wall_time();
  long f0 = tpjb__eq_total_factorizations(B);
  long evals = 0;
  memset(res, 0, sizeof *res);
  B->err = ctx; /* allocation stays with the creating context */
  if (!(c->operating.speed > 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "operating.speed: must be > 0 for a static analysis, "
                      "got %g rad/s", c->operating.speed);
  B->seq_factorizations = 0;
  memset(B->unstable, 0, sizeof B->unstable);
  {
    int sc = tpjb__eq_load_in_cone(B, ctx); /* no equilibrium at all (E6) */
    if (sc < 0) {
      res->status = sc;
      res->residual = NAN;
      res->n_pads = B->n_pads;
      return sc;
    }
  }
  if (!B->has_state && c->solver.sequencing) sequence_from_coarse(B, ctx);
  if (!B->has_state) tpjb__eq_initial_state(B);
  if (c->operating.given_position) {
    B->journal[0] = c->operating.position[0];
    B->journal[1] = c->operating.position[1];
  }
  /* the fast path: the coupled iteration from the warm, coarse-grid or
   * wedge start (pads held unloaded by a previous solve stay so) */
  B->journal_fixed = 0;
  tpjb__eq_build_map(B);
  int st = 0, it = 0, converged = 0;
  double rnorm = INFINITY;
  st = tpjb__eq_newton(B, ctx, sp->tol, sp->max_iter, 1, res->history, &it, &rnorm,
              &evals);
  converged = st == 0 && tpjb__eq_check_state(B, &evals) == 0;
  if (!converged && st != TPJB_ERR_NOMEM) {
    /* an exact equilibrium the fast path found with a pad on an unstable
     * branch is kept for the last resort below */
    int fast_exact = st == 0;
    double fast_journal[2], fast_q[TPJB_MAX_PADS][3];
    int fast_frozen[TPJB_MAX_PADS];
    memcpy(fast_journal, B->journal, sizeof fast_journal);
    memcpy(fast_q, B->pad_q, sizeof fast_q);
    memcpy(fast_frozen, B->frozen, sizeof fast_frozen);
    /* the robust path, from the wedge start (E4) */
    tpjb__eq_initial_state(B);
    for (int i = 0; i < B->n_pads; i++) tpjb_pad_reset(B->pads[i]);
    st = tpjb__eq_robust_solve(B, ctx, res->history, &it, &rnorm, &evals);
    converged = st == 0;
    if (converged) tpjb__eq_check_state(B, &evals);
    if (!converged && st != TPJB_ERR_NOMEM && st != TPJB_ERR_NO_SOLUTION) {
      /* last resort (E4): no state with every pad stable exists near the
       * path taken (a pad's loaded branch ends in a fold, leaving a range
       * of loads without one); the equilibrium is then on a pad's unstable
       * branch, reported as such: the fast path's, or the coupled
       * iteration from where the robust one stopped */
      char msg[1024];
      snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
      int st0 = st, it3 = 0;
      double r3 = INFINITY;
      if (fast_exact) {
        memcpy(B->journal, fast_journal, sizeof B->journal);
        memcpy(B->pad_q, fast_q, sizeof B->pad_q);
        memcpy(B->frozen, fast_frozen, sizeof B->frozen);
      }
      tpjb__eq_build_map(B);
      st = tpjb__eq_newton(B, ctx, sp->tol, sp->max_iter, 1, NULL, &it3, &r3, &evals);
      converged = st == 0;
      if (converged) {
        it += it3;
        rnorm = r3;
        tpjb__eq_check_state(B, &evals);
      } else {
        st = TPJB_ERROR(ctx, st0, "%s", msg);
      }
    }
    if (!converged && st == TPJB_ERR_NOT_CONVERGED &&
        !c->operating.given_position) {
      /* continuation in the load (E4), from a light load */
      int all_fixed = 1;
      for (int i = 0; i < B->n_pads; i++)
        if (c->bearing.pads[i].tilt_free || B->held[i]) all_fixed = 0;
      char msg[1024];
      snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
      int it4 = 0;
      double r4 = INFINITY;
      /* where the paths above stopped (the capacity check below looks
       * there when the continuation fails too) */
      double end_journal[2], end_q[TPJB_MAX_PADS][3];
      int end_frozen[TPJB_MAX_PADS];
      memcpy(end_journal, B->journal, sizeof end_journal);
      memcpy(end_q, B->pad_q, sizeof end_q);
      memcpy(end_frozen, B->frozen, sizeof end_frozen);
      st = tpjb__eq_load_continuation(B, ctx, &it4, &r4, &evals);
      converged = st == 0;
      if (converged) {
        it += it4;
        rnorm = r4;
        tpjb__eq_check_state(B, &evals);
      } else if (st == TPJB_ERR_NOT_CONVERGED && all_fixed) {
        /* fixed geometry: the polar search (E6) */
        tpjb_ctx_clear(ctx);
        int it5 = 0;
        double r5 = INFINITY;
        st = tpjb__eq_polar_solve(B, ctx, &it5, &r5, &evals);
        it += it5;
        converged = st == 0;
        if (converged) {
          rnorm = r5;
          tpjb__eq_check_state(B, &evals);
        } else if (st == TPJB_ERR_NO_SOLUTION) {
          rnorm = NAN;
        } else if (st == TPJB_ERR_NOT_CONVERGED) {
          snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
        }
      }
      if (!converged && st == TPJB_ERR_NOT_CONVERGED) {
        memcpy(B->journal, end_journal, sizeof B->journal);
        memcpy(B->pad_q, end_q, sizeof B->pad_q);
        memcpy(B->frozen, end_frozen, sizeof B->frozen);
        tpjb__eq_build_map(B);
        if (tpjb__eq_evaluate(B, B->r, NULL) == TPJB_ERR_NOMEM) st = TPJB_ERR_NOMEM;
        evals++;
        if (st != TPJB_ERR_NOMEM) {
          tpjb_ctx_clear(ctx);
          st = TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED, "%s", msg);
        }
      }
    }
    if (converged) tpjb_ctx_clear(ctx); /* the failures on the way */
  }
  if (!converged) memset(B->unstable, 0, sizeof B->unstable);
  if (!converged && st == TPJB_ERR_NOT_CONVERGED) {
    char msg[1024];
    snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
    const int sc = tpjb__eq_beyond_capacity(B, ctx, &evals);
    if (sc < 0) {
      st = sc;
      rnorm = NAN;
    } else {
      TPJB_ERROR(ctx, st, "%s", msg);
    }
  }
  int nv = B->nv;
  res->iterations = it;
  res->jacobian_rank = B->rank;
  res->unknowns = nv;
  res->residual = rnorm;
  res->converged = converged;
  res->status = st;
  if (st != TPJB_ERR_NO_SOLUTION || converged) tpjb__eq_fill_result(B, res);
  res->factorizations = tpjb__eq_total_factorizations(B) - f0 + B->seq_factorizations;
  res->reynolds_solves = evals;
  res->time = tpjb_wall_time() - t0;
  if (!converged) B->has_state = 0; /* next solve starts fresh */
  return st;
}
