/* tpjb rotor: static solution under gravity and the constant loads, the
 * load of each bearing and the journal positions.  docs/theory/rotor.md
 * R16-R18.
 *
 * R16  the bearing loads of a rotor on two supports follow from the shaft
 *      pinned at the journals (statically determinate: they do not depend
 *      on the support stiffness);
 * R17  with more supports (statically indeterminate) each bearing is
 *      linearized about its equilibrium at the current load,
 *        F_film(u) = -W_i - K0_i (u_j - u_p - e_i)
 *      (K0 the reduced stiffness at zero whirl frequency, e_i the journal
 *      position), the rotor solved with these springs, the loads updated
 *      W_i <- W_i + K0_i (u_j - u_p - e_i) and the bearings re-solved:
 *      Newton's method on the coupled problem;
 * R18  the deflection is the solution with the springs (for a determinate
 *      rotor its journal displacements are the bearings' e_i). */
#include <lapacke.h>
#include <math.h>
#include <string.h>

#include "rotor_impl.h"

/* Solve A_ss x = b_s for the DOF subset idx (m entries) of the n x n A;
 * x overwrites b (full-length vectors, other entries untouched). w: m x m
 * workspace. */
static int sub_solve(const tpjb_rotor *r, const double *A, const int *idx,
                     int m, double *b, double *w, tpjb_ctx *ctx) {
  const int n = r->n_dofs;
  for (int i = 0; i < m; i++)
    for (int j = 0; j < m; j++) w[i * m + j] = A[idx[i] * n + idx[j]];
  double *rhs = w + (size_t)m * m;
  for (int i = 0; i < m; i++) rhs[i] = b[idx[i]];
  /* 1-norm of the (row-major) matrix = inf-norm of its transpose */
  double anorm = 0.0;
  for (int j = 0; j < m; j++) {
    double t = 0.0;
    for (int i = 0; i < m; i++) t += fabs(w[i * m + j]);
    anorm = fmax(anorm, t);
  }
  lapack_int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, m, m, w, m, r->ipiv);
  double rcond = 0.0;
  if (info == 0) /* column-major view = A^T: its inf-norm condition */
    info = LAPACKE_dgecon_work(LAPACK_COL_MAJOR, 'I', m, w, m, anorm, &rcond,
                               r->sw, r->ipiv + r->n_dofs + 1);
  /* a rotor its supports do not hold is the case's problem (exit 2, e.g.
   * one support, or a support of zero stiffness), not an internal error */
  if (info != 0 || !(rcond > 1e-14))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "rotor: the static stiffness is singular (rcond %.1e: "
                      "the rotor needs supports that hold it in X and Y and "
                      "against tilting)",
                      rcond);
  info = LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'T', m, 1, w, m, r->ipiv, rhs, m);
  if (info != 0)
    return TPJB_ERROR(ctx, TPJB_ERR_INTERNAL, "rotor: dgetrs info %d", (int)info);
  for (int i = 0; i < m; i++) b[idx[i]] = rhs[i];
  return TPJB_SUCCESS;
}

static double shaft_weight(const tpjb_rotor *r, int dir) {
  double w = 0.0;
  for (int i = 0; i < r->n_nodes; i++) w += r->f_gravity[4 * i + dir];
  return w;
}

/* Loads of every support with the shaft pinned at all journals (R16). */
static int pinned_loads(tpjb_rotor *r, double load[][2], tpjb_ctx *ctx) {
  const int ns = r->p->n_supports, nsh = 4 * r->n_nodes;
  int *idx = r->iw, m = 0;
  int fixed[TPJB_ROTOR_MAX_SUPPORTS * 2], nf = 0;
  for (int s = 0; s < ns; s++) fixed[nf++] = r->sup[s].dof[0], fixed[nf++] = r->sup[s].dof[1];
  for (int i = 0; i < nsh; i++) {
    int f = 0;
    for (int k = 0; k < nf; k++) f |= fixed[k] == i;
    if (!f) idx[m++] = i;
  }
  double *u = r->u_static;
  memset(u, 0, (size_t)r->n_dofs * sizeof *u);
  for (int i = 0; i < m; i++) u[idx[i]] = r->f_gravity[idx[i]];
  int st = sub_solve(r, r->K, idx, m, u, r->w1, ctx);
  if (st) return st;
  const int n = r->n_dofs;
  for (int s = 0; s < ns; s++)
    for (int d = 0; d < 2; d++) {
      int i = r->sup[s].dof[d];
      double t = 0.0;
      for (int j = 0; j < nsh; j++) t += r->K[i * n + j] * u[j];
      /* reaction on the shaft R = K u - f; load on the bearing = -R */
      load[s][d] = -(t - r->f_gravity[i]);
    }
  return TPJB_SUCCESS;
}

/* Solve the rotor with each non-rigid support as a linear spring K0 with
 * the offset force of R17 (bearing supports) into u. */
static int spring_solve(tpjb_rotor *r, double load[][2], double *u,
                        tpjb_ctx *ctx) {
  const int n = r->n_dofs, ns = r->p->n_supports;
  double *A = r->w2;
  memcpy(A, r->K, (size_t)n * n * sizeof *A);
  memcpy(u, r->f_gravity, (size_t)n * sizeof *u);
  for (int s = 0; s < ns; s++) {
    const tpjb_rotor_support *sp = &r->p->supports[s];
    support_state *ss = &r->sup[s];
    if (sp->kind == TPJB_SUPPORT_RIGID) continue;
    tpjb__rotor_add_support_real(r, s, A, ss->K0);
    if (sp->kind == TPJB_SUPPORT_BEARING) {
      const double *e = ss->res->journal;
      for (int a = 0; a < 2; a++) {
        double f = -load[s][a] + ss->K0[a][0] * e[0] + ss->K0[a][1] * e[1];
        u[ss->dof[a]] += f;
        if (ss->ped[a] >= 0) u[ss->ped[a]] -= f;
      }
    }
  }
  for (int i = 0; i < n; i++)
    if (r->is_fixed[i]) u[i] = 0.0;
  return sub_solve(r, A, r->free, r->n_free, u, r->w1, ctx);
}

/* Relative journal displacement of support s in u. */
static void rel_disp(const tpjb_rotor *r, int s, const double *u, double d[2]) {
  const support_state *ss = &r->sup[s];
  for (int a = 0; a < 2; a++)
    d[a] = u[ss->dof[a]] - (ss->ped[a] >= 0 ? u[ss->ped[a]] : 0.0);
}

int tpjb__rotor_static_solve(tpjb_rotor *r, int update_bearings,
                             tpjb_ctx *ctx) {
  const int ns = r->p->n_supports, n = r->n_dofs;
  tpjb_rotor_static_result *o = &r->st;
  memset(o, 0, sizeof *o);
  o->n_supports = ns;
  o->weight[0] = shaft_weight(r, 0);
  o->weight[1] = shaft_weight(r, 1);
  double W = hypot(o->weight[0], o->weight[1]);
  double scale = W > 0.0 ? W : 1.0;
  double load[TPJB_ROTOR_MAX_SUPPORTS][2];
  int st;
  if (ns < 1)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "rotor.bearings: the static solution needs supports");
  if ((st = pinned_loads(r, load, ctx)) != 0) return st;
  int n_bear = 0, n_rigid = 0;
  for (int s = 0; s < ns; s++) {
    n_bear += r->p->supports[s].kind == TPJB_SUPPORT_BEARING;
    n_rigid += r->p->supports[s].kind == TPJB_SUPPORT_RIGID;
  }
  const int determinate = ns <= 2;
  double *u = r->u_static, *u2 = r->w3;
  int it = 0, converged = 0;
  double change = 0.0;
  if (n_rigid == ns) {
    /* all rigid: the pinned solution is the answer */
    converged = 1;
    it = 1;
  } else {
    for (it = 1; it <= r->p->static_max_iter; it++) {
      if (update_bearings)
        for (int s = 0; s < ns; s++)
          if (r->p->supports[s].kind == TPJB_SUPPORT_BEARING &&
              (st = tpjb__bearing_support_update(r, s, r->speed, load[s],
                                                 ctx)) != 0)
            return st;
      if ((st = spring_solve(r, load, u2, ctx)) != 0) return st;
      /* new loads (R17): bearings linearized, springs exact */
      double newload[TPJB_ROTOR_MAX_SUPPORTS][2];
      change = 0.0;
      for (int s = 0; s < ns; s++) {
        const tpjb_rotor_support *sp = &r->p->supports[s];
        const support_state *ss = &r->sup[s];
        double d[2];
        rel_disp(r, s, u2, d);
        for (int a = 0; a < 2; a++) {
          if (sp->kind == TPJB_SUPPORT_BEARING) {
            const double *e = ss->res->journal;
            newload[s][a] = load[s][a] + ss->K0[a][0] * (d[0] - e[0]) +
                            ss->K0[a][1] * (d[1] - e[1]);
          } else if (sp->kind == TPJB_SUPPORT_RIGID) {
            double t = 0.0;
            int i = ss->dof[a];
            for (int j = 0; j < n; j++) t += r->K[i * n + j] * u2[j];
            newload[s][a] = -(t - r->f_gravity[i]);
          } else {
            newload[s][a] = ss->K0[a][0] * d[0] + ss->K0[a][1] * d[1];
          }
        }
      }
      for (int s = 0; s < ns; s++)
        for (int a = 0; a < 2; a++) {
          double dl = newload[s][a] - load[s][a];
          if (r->p->supports[s].kind == TPJB_SUPPORT_BEARING && determinate)
            dl = 0.0; /* R16: the pinned loads are exact */
          else
            load[s][a] = newload[s][a];
          if (fabs(dl) > change) change = fabs(dl);
        }
      memcpy(u, u2, (size_t)n * sizeof *u);
      if (change <= r->p->static_tol * scale || n_bear == 0 ||
          (determinate && n_bear == ns)) {
        converged = 1;
        break;
      }
      if (!update_bearings) {
        converged = 1;
        break;
      }
    }
    if (it > r->p->static_max_iter) it = r->p->static_max_iter;
  }
  o->converged = converged;
  o->iterations = it;
  for (int s = 0; s < ns; s++) {
    o->load[s][0] = load[s][0];
    o->load[s][1] = load[s][1];
    if (r->p->supports[s].kind == TPJB_SUPPORT_BEARING && r->sup[s].solved) {
      o->journal[s][0] = r->sup[s].res->journal[0];
      o->journal[s][1] = r->sup[s].res->journal[1];
    } else {
      rel_disp(r, s, u, o->journal[s]);
    }
  }
  /* force and moment balance of the shaft (R16) */
  double fx = o->weight[0], fy = o->weight[1], mom = 0.0;
  for (int i = 0; i < r->n_nodes; i++)
    mom += r->z[i] * r->f_gravity[4 * i + 1] + r->f_gravity[4 * i + 3];
  for (int s = 0; s < ns; s++) {
    fx -= load[s][0];
    fy -= load[s][1];
    mom -= r->z[r->sup[s].node] * load[s][1];
  }
  o->residual = hypot(fx, fy) / scale;
  o->moment_residual = fabs(mom) / (scale * (r->length > 0 ? r->length : 1.0));
  r->have_static = 1;
  if (!converged)
    return TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                      "rotor: the bearing loads of the statically "
                      "indeterminate rotor did not converge in %d iterations "
                      "(change %g N)",
                      r->p->static_max_iter, change);
  return TPJB_SUCCESS;
}

int tpjb_rotor_static(tpjb_rotor *r, tpjb_rotor_static_result *out, double *u,
                      tpjb_ctx *ctx) {
  if (!r) return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "rotor: NULL rotor");
  int st = 0;
  if (!r->have_static) {
    int has_bearing = 0;
    for (int s = 0; s < r->p->n_supports; s++)
      has_bearing |= r->p->supports[s].kind == TPJB_SUPPORT_BEARING;
    if (has_bearing)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "rotor: set a speed first (tpjb bearings)");
    st = tpjb__rotor_static_solve(r, 0, ctx);
    if (st < 0) return st;
  }
  if (out) *out = r->st;
  if (u) memcpy(u, r->u_static, (size_t)r->n_dofs * sizeof *u);
  return st;
}

const tpjb_rotor_static_result *tpjb_rotor_static_last(const tpjb_rotor *r) {
  return r && r->have_static ? &r->st : NULL;
}

/* The operating speed: tabulated supports interpolated, the static
 * solution updated (with the bearings re-solved). */
int tpjb_rotor_set_speed(tpjb_rotor *r, double speed, tpjb_ctx *ctx) {
  if (!r) return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "rotor: NULL rotor");
  if (!(isfinite(speed) && speed >= 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "rotor: speed must be >= 0 rad/s, got %g rad/s", speed);
  int has_bearing = 0;
  for (int s = 0; s < r->p->n_supports; s++)
    has_bearing |= r->p->supports[s].kind == TPJB_SUPPORT_BEARING;
  if (has_bearing && !(speed > 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "rotor: a speed > 0 is needed with tpjb bearings (a "
                      "hydrodynamic film carries no load at rest)");
  r->speed = speed;
  r->have_speed = 1;
  for (int s = 0; s < r->p->n_supports; s++) {
    const tpjb_rotor_support *sp = &r->p->supports[s];
    if (sp->kind == TPJB_SUPPORT_TABLE) {
      tpjb__rotor_table_at(sp, speed, r->sup[s].K, r->sup[s].C);
      memcpy(r->sup[s].K0, r->sup[s].K, sizeof r->sup[s].K0);
    }
  }
  return tpjb__rotor_static_solve(r, 1, ctx);
}
