/* tpjb reynolds: finite-volume solver of the generalized Reynolds equation
 * on one pad, with the Reynolds (Swift-Stieber) cavitation condition posed
 * and solved exactly as a linear complementarity problem.  overview.md §3.
 *
 * Coordinates of the solver: x along the pad in the direction of the
 * journal surface velocity (x = 0 leading edge, x = lx trailing edge),
 * z axial (z = 0 at one side, z = lz at the other; the pad layer maps
 * z in [-L/2, L/2]). Cell (i, j), i = 0..nx-1 along x, j = 0..nz-1 along
 * z, has index c = i + nx j. x-faces (i = 0..nx, j) have index i + (nx+1) j;
 * z-faces (i, j = 0..nz) have index i + nx j.
 *
 * Equation (mass conservation of cell c, kg/s):
 *   sum over faces of  q . n  dA_face  +  s_c dx dz = 0,
 *   q_x = -kx dp/dx + cx,   q_z = -kz dp/dz     (mass flux per unit width)
 * with the coefficients set by the caller on the faces:
 *   kx, kz = rho F2            (m s: rho h^3/(12 mu) for HD)
 *   cx     = rho U (h - F1/F0) (rho U h / 2 for HD), U > 0 along +x
 *   s      = d(rho h)/dt at the cell centres (squeeze), kg/(m^2 s)
 * Boundary conditions: p = p_lead on x = 0, p_trail on x = lx (unless
 * periodic in x), p_side on z = 0 and z = lz, all imposed on the boundary
 * face at half a cell from the centre. Complementarity: p >= p_cav,
 * residual r = A p - f >= 0, (p - p_cav) r = 0, solved by a primal-dual
 * active set method warm-started from the previous solve's cavitated set.
 *
 * Cost: two linear-solver paths (bc.linear_solver). Direct: the sparsity
 * pattern is analysed once (KLU); each active set iteration is one numeric
 * refactorization and one solve, or (with bc.reuse_factorization, the
 * default) a few solves with the factors of an earlier matrix as the
 * preconditioner of conjugate gradients, iterated to a relative residual
 * of 1e-15 (docs/theory/reynolds.md §3.5); a refactorization costs
 * O(n^1.5). Multigrid: conjugate gradients preconditioned by a black-box
 * multigrid V-cycle on the cell grid, whose hierarchy is built at create
 * and whose numbers are rebuilt for each new matrix, O(n) per iteration
 * with a number of iterations that does not grow with n (§3.6); the
 * default (auto) takes it from TPJB_REYNOLDS_MG_AUTO_CELLS cells on. The
 * structures of the path chosen at create (auto) are built there; a solve
 * that asks for the other path builds its structures once, at that first
 * solve. No other allocation in tpjb_reynolds_solve or
 * tpjb_reynolds_sensitivity. */
#ifndef TPJB_REYNOLDS_H
#define TPJB_REYNOLDS_H

#include "tpjb/core.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  int nx, nz;        /* cells along x and z, each >= 2 */
  double lx, lz;     /* domain lengths, m (> 0) */
  int periodic_x;    /* 1: x = 0 and x = lx are the same face (360 deg pad) */
} tpjb_reynolds_grid;

/* Linear solvers of the reduced systems (tpjb_reynolds_bc.linear_solver),
 * one X-macro list of constant, value and name (the name for an input
 * key such as solver.linear_solver):
 *   auto      multigrid on grids of at least TPJB_REYNOLDS_MG_AUTO_CELLS
 *             cells whose hierarchy is fit (cells not too anisotropic for
 *             the coarsening the grid allows), else direct
 *   direct    KLU, with reuse_factorization
 *   multigrid PCG preconditioned by a multigrid V-cycle */
#define TPJB_REYNOLDS_LINEAR_SOLVERS(X)                                       \
  X(TPJB_REYNOLDS_LINEAR_AUTO, 0, "auto")                                     \
  X(TPJB_REYNOLDS_LINEAR_DIRECT, 1, "direct")                                 \
  X(TPJB_REYNOLDS_LINEAR_MULTIGRID, 2, "multigrid")
enum {
#define TPJB_REYNOLDS_X_(constant, value, name) constant = value,
  TPJB_REYNOLDS_LINEAR_SOLVERS(TPJB_REYNOLDS_X_)
#undef TPJB_REYNOLDS_X_
};

/* Name of a linear solver ("auto", "direct", "multigrid"), NULL if none;
 * and the value of a name, -1 if none. */
const char *tpjb_reynolds_linear_solver_name(int solver);
int tpjb_reynolds_linear_solver_of_name(const char *name);

/* Cells (nx nz) from which auto takes the multigrid path: below, KLU
 * refactorizations and solves cost less than the multigrid iterations
 * (DTU static solve with one Newton iteration on the fine grid: on 3200
 * cells per pad multigrid needs 26 % fewer instructions and 15 % less
 * wall time; docs/theory/reynolds.md §3.6, §6.2). */
#define TPJB_REYNOLDS_MG_AUTO_CELLS 3000

typedef struct {
  double p_lead;  /* Pa, Dirichlet at x = 0 (not used when periodic) */
  double p_trail; /* Pa, Dirichlet at x = lx (not used when periodic) */
  double p_side;  /* Pa, Dirichlet at z = 0 and z = lz */
  double p_cav;   /* Pa, cavitation pressure; p >= p_cav */
  int max_iter;   /* active-set iterations allowed (default 100) */
  double r_tol;   /* dual tolerance of the active-set test, >= 0: a cavitated
                     cell is released only when r_c < -r_tol a_cc p_scale
                     (a_cc = diagonal of A, p_scale = max |p - p_cav| over
                     cells and boundary values); guards against round-off
                     cycling at the cavitation boundary (default 1e-10;
                     0 = exact test) */
  int reuse_factorization; /* 1: solve each active-set system (and each
                              sensitivity) by preconditioned conjugate
                              gradients with the last numeric factorization
                              (of an earlier matrix) as the preconditioner,
                              to a relative residual of 1e-15, and
                              refactorize only when that fails or would
                              cost more; 0: refactor at every active-set
                              iteration, the original scheme (default 1) */
  int reuse_max_iter;      /* preconditioner applications allowed per linear
                              system before refactorizing, >= 1 when
                              reuse_factorization is set (default 8) */
  int linear_solver;       /* TPJB_REYNOLDS_LINEAR_*: AUTO (0, the
                              default), DIRECT or MULTIGRID */
  double mg_rtol;          /* multigrid path: a linear system counts as
                              solved when the true residual satisfies
                              ||b - A x||_inf <= mg_rtol (||A||_inf
                              ||x||_inf + ||b||_inf), in [0, 1); 0 selects
                              the default 1e-14 (45 unit round-offs; the
                              pressures then agree with the direct path to
                              about 1e-12 of p_max) */
  int mg_max_iter;         /* multigrid path: PCG iterations per linear
                              system (each one V-cycle) before the system
                              is solved by KLU instead, >= 0; 0 selects
                              the default 60 */
} tpjb_reynolds_bc;

/* all pressures 0, max_iter 100, r_tol 1e-10, reuse_factorization 1,
 * reuse_max_iter 8, linear_solver AUTO, mg_rtol 1e-14, mg_max_iter 60 */
void tpjb_reynolds_bc_default(tpjb_reynolds_bc *bc);

typedef struct {
  int iterations;      /* active-set iterations of the last solve */
  long factorizations; /* numeric factorizations by solves and sensitivities
                          since create (the one on a model matrix inside
                          create not counted; nor those of the coarsest
                          multigrid level, 100 cells or so, one per
                          mg_setup) */
  long solves;         /* triangular solves (klu_solve) since create */
  int n_cavitated;     /* cells with p = p_cav after the last solve */
  double residual;     /* max |A p - f| over full-film cells, kg/s, last solve */
  long preconditioned_iterations; /* PCG iterations (each one klu_solve with
                                     stale factors, counted in solves too)
                                     since create, solves and sensitivities */
  long refactorizations_avoided;  /* linear systems (active-set iterations
                                     and sensitivities) solved by PCG on
                                     stale factors, without refactorizing */
  long reuse_rejected;            /* PCG attempts given up (no convergence
                                     within reuse_max_iter, stagnation or
                                     breakdown), each followed by a
                                     refactorization */
  /* multigrid path (docs/theory/reynolds.md §3.6) */
  int linear_solver;        /* path of the last solve: DIRECT or MULTIGRID
                               (0 before the first solve) */
  int mg_levels;            /* levels of the hierarchy (0: none built) */
  long mg_setups;           /* numeric rebuilds of the hierarchy (one per
                               matrix: active-set iteration) since create */
  long mg_systems;          /* linear systems solved by multigrid PCG */
  long mg_iterations;       /* PCG iterations (V-cycles) of those */
  int mg_last_iterations;   /* of the last such system */
  int mg_max_iterations;    /* largest count of one system since create */
  long mg_fallbacks;        /* systems multigrid PCG did not solve within
                               mg_max_iter (or broke down on), solved by
                               KLU instead */
  /* active-set cycling guard (docs/theory/reynolds.md §3.7) */
  long cycles_detected;     /* solves in which an active set recurred
                               (PDAS cycling), since create; each then
                               finished with monotone set updates */
  double dual_violation;    /* last solve: max over cavitated cells of
                               -r_c / (a_cc p_scale), >= 0; at most r_tol
                               unless a cycle was broken or cells are
                               pinned */
  /* cells held cavitated by the caller (tpjb_reynolds_pin_cavitated,
   * docs/theory/reynolds.md §3.8) */
  int n_pinned;             /* last solve: pinned cells */
  double pinned_pressure;   /* last solve: max over pinned cells of
                               -r_c / a_cc (held cavitated) or p_cav - p
                               (held free), Pa, >= 0: the pressure a pinned
                               cell misses (one Jacobi step; 0 when every
                               pinned cell would keep its side); at most
                               1e-3 of the largest |p - p_cav|: a cell
                               missing more is released (not degenerate) */
  long pins_released;       /* such releases since create */
} tpjb_reynolds_stats;

typedef struct tpjb_reynolds tpjb_reynolds;

/* Tolerances of the solver's numerics (docs/dev/code.md rule 11;
 * reynolds.md §3.5, §3.7, R14, R22), fixed for a solver's life unless set
 * by tpjb_reynolds_set_params.  The per-solve limits (active-set
 * iterations, r_tol, PCG and multigrid caps) are in tpjb_reynolds_bc.
 * Defaults (tpjb_reynolds_params_default) in brackets. */
typedef struct {
  /* PCG on stale factors (R14): a system counts as solved when
   * ||b - A x||_inf <= pcg_rtol (||A||_inf ||x||_inf + ||b||_inf) [1e-15,
   * 4.5 unit round-offs; range (0, 1e-6]] */
  double pcg_rtol;
  /* and in every row |b_c - (A x)_c| <= pcg_row_rtol (sum_t |A_ct| |x_t| +
   * |b_c|) [1e-13; (0, 1e-6]] */
  double pcg_row_rtol;
  /* a refactorization whose KLU reciprocal condition estimate is below
   * this is redone with fresh pivoting [1e-13; (0, 1e-3]] */
  double rcond_min;
  /* relative tolerance of the periodic seam check (face nx equal to face
   * 0) [1e-8; (0, 1e-2]] */
  double seam_rtol;
  /* (R22) a pinned cell is released when the pressure it misses, -r_c/a_cc,
   * exceeds this fraction of the pad's pressure scale [1e-3; (0, 1)] */
  double pin_release;
} tpjb_reynolds_params;

/* Fill p with the defaults above. */
void tpjb_reynolds_params_default(tpjb_reynolds_params *p);

/* Allocate the coefficient arrays and analyse the pattern. */
int tpjb_reynolds_create(const tpjb_reynolds_grid *grid, tpjb_ctx *ctx,
                         tpjb_reynolds **out);
void tpjb_reynolds_destroy(tpjb_reynolds **r);

const tpjb_reynolds_grid *tpjb_reynolds_grid_of(const tpjb_reynolds *r);

/* The coefficients of the next solves (copied; inputs, not changed):
 * kx and cx on x-faces ((nx+1) nz; when periodic, face nx must equal
 * face 0), kz on z-faces (nx (nz+1)), s on cells (nx nz); units of the
 * equation above. NULL: all 0 (no Couette flow, no squeeze). Until the
 * first call every coefficient is 0. TPJB_ERR_INPUT for a NULL solver. */
int tpjb_reynolds_set_coefficients(tpjb_reynolds *r, const double *kx,
                                   const double *kz, const double *cx,
                                   const double *s, tpjb_ctx *ctx);

/* Solve the complementarity problem with the current coefficients.
 * Returns TPJB_SUCCESS, TPJB_ERR_SINGULAR (a coefficient <= 0 or a failed
 * factorization, with the cell named) or TPJB_ERR_NOT_CONVERGED (active
 * set still changing after max_iter, with the number of changes). */
int tpjb_reynolds_solve(tpjb_reynolds *r, const tpjb_reynolds_bc *bc,
                        tpjb_ctx *ctx);

/* Make z = 0 a symmetry plane (zero flux) instead of a p_side boundary:
 * the grid then holds one half of a case symmetric in z (overview.md §3
 * allows it as an optimisation), z = lz stays at p_side. Call before the
 * first solve; kz on the faces j = 0 is then ignored. */
void tpjb_reynolds_set_symmetric_z0(tpjb_reynolds *r, int on);

/* Forget the cavitated set (next solve starts from full film). */
void tpjb_reynolds_reset(tpjb_reynolds *r);

/* Hold a cell cavitated (p = p_cav) in every later solve, whatever its
 * multiplier: for an outer iteration (THD, TEHD) whose data make a
 * degenerate cell (p ~ p_cav, r ~ 0) flip set at every outer step
 * (docs/theory/reynolds.md §3.8). The complementarity the cell then
 * misses is reported in stats.pinned_pressure. Pins stay until
 * tpjb_reynolds_unpin_all; they survive tpjb_reynolds_reset. */
int tpjb_reynolds_pin_cavitated(tpjb_reynolds *r, int cell, tpjb_ctx *ctx);
/* Pin every cell on the side of the last solve, never released: the set
 * is frozen (thd.md §1.3). A full-film cell then keeps its solved
 * pressure even below p_cav; the complementarity misses (p_cav - p, or
 * -r_c / a_cc) count in stats.pinned_pressure. */
int tpjb_reynolds_freeze_set(tpjb_reynolds *r, tpjb_ctx *ctx);
void tpjb_reynolds_unpin_all(tpjb_reynolds *r);
/* n flags, 1 = pinned (borrowed). */
const unsigned char *tpjb_reynolds_pinned(const tpjb_reynolds *r);

/* Hint for the next solve only: a predicted pressure p_pred (nx nz, e.g.
 * p + (dp/dq) dq from the sensitivities of a Newton step). The next solve
 * starts from the last cavitated set plus every cell with p_pred < p_cav,
 * which saves the active-set iterations of a moving cavitation boundary. */
void tpjb_reynolds_predict(tpjb_reynolds *r, const double *p_pred,
                           double p_cav);

/* Borrowed views valid until the next solve: pressure at the cells (Pa),
 * cavitation flags (1 = p held at p_cav). */
const double *tpjb_reynolds_pressure(const tpjb_reynolds *r);
const unsigned char *tpjb_reynolds_cavitated(const tpjb_reynolds *r);
/* Replace the solver's tolerances (copied; checked against the ranges of
 * tpjb_reynolds_params, TPJB_ERR_INPUT and nothing changed otherwise).
 * They apply from the next solve or sensitivity on. */
int tpjb_reynolds_set_params(tpjb_reynolds *r, const tpjb_reynolds_params *p,
                             tpjb_ctx *ctx);
/* The tolerances in use (borrowed, valid for the solver's life). */
const tpjb_reynolds_params *tpjb_reynolds_params_of(const tpjb_reynolds *r);
const tpjb_reynolds_stats *tpjb_reynolds_stats_of(const tpjb_reynolds *r);

/* Sensitivity of the last solution to a parameter q, with the cavitated set
 * frozen (overview.md §10): solves A dp = df/dq - (dA/dq) p with A the matrix
 * of the last solve's final active set. dkx, dkz, dcx, ds are the
 * derivatives of the coefficients (same layouts; any may be NULL for zero).
 * dp (nx nz) is 0 on cavitated cells. Direct path: one triangular solve
 * when the factors are those of A (always without reuse); otherwise
 * conjugate gradients preconditioned by the earlier factors, to the
 * solve's tolerance, or one refactorization of A and one solve when that
 * fails or costs more. Multigrid path: conjugate gradients preconditioned
 * by the V-cycle of A, to bc.mg_rtol, from the same-numbered sensitivity
 * after the previous solve (docs/theory/reynolds.md §3.5, §3.6, §4). */
int tpjb_reynolds_sensitivity(tpjb_reynolds *r, const double *dkx,
                              const double *dkz, const double *dcx,
                              const double *ds, double *dp, tpjb_ctx *ctx);

/* The same with a change of the boundary values instead: dp (nx nz, 0 on
 * cavitated cells) of the last solution to the changes d_lead, d_trail of
 * p_lead, p_trail (the solution is affine in them for a fixed cavitated
 * set; periodic grids have none: dp = 0). Same paths and cost as
 * tpjb_reynolds_sensitivity (docs/theory/supply.md §6). */
int tpjb_reynolds_boundary_sensitivity(tpjb_reynolds *r, double d_lead,
                                       double d_trail, double *dp,
                                       tpjb_ctx *ctx);

/* The change of the edge mass flows (kg/s, as tpjb_reynolds_edge_flows)
 * under a change of the coefficients dkx, dkz, dcx, of the pressure dp
 * (a sensitivity's) and of the boundary values d_lead, d_trail, to first
 * order (exact: the face flows are bilinear). Any array may be NULL (0).
 * Uses the solver's work arrays; no allocation. */
void tpjb_reynolds_edge_flow_response(tpjb_reynolds *r, const double *dkx,
                                      const double *dkz, const double *dcx,
                                      const double *dp, double d_lead,
                                      double d_trail, double *lead,
                                      double *trail, double *side);

/* Mass fluxes of the last solution through the pad edges, kg/s:
 * lead = into the pad at x = 0, trail = out at x = lx, side = out through
 * z = 0 and z = lz together (periodic: lead = trail = flux through x = 0).
 * Any pointer may be NULL. Derived from the same face fluxes as the
 * discrete equations, so lead - trail - side = sum of s dx dz over the
 * full-film cells minus the cavitated cells' residual flux. */
void tpjb_reynolds_edge_flows(const tpjb_reynolds *r, double *lead,
                              double *trail, double *side);

/* Mass flux per unit width through every x-face ((nx+1) nz) and z-face
 * (nx (nz+1)) of the last solution, kg/(m s); either may be NULL. */
void tpjb_reynolds_face_fluxes(const tpjb_reynolds *r, double *qx, double *qz);

/* ---- Mass-conserving cavitation (JFO / Elrod-Adams p-theta) ------------
 * docs/theory/reynolds.md §7 (J1)-(J6). The same grid, coefficient arrays
 * (kx, kz, cx, s) and boundary values as tpjb_reynolds_solve, with the
 * fill fraction theta (oil share of the gap) as a second field:
 *   div q + source = 0,  q_x = -kx dp/dx + theta cx,  q_z = -kz dp/dz,
 *   source = theta (s + s_theta) + s_const                  (kg/(m^2 s))
 *   p >= p_cav, theta <= 1, (p - p_cav)(1 - theta) = 0,
 * the Couette flux of a face carried by the fill fraction of its upstream
 * cell (cx > 0 required: the journal moves along +x). The film ruptures
 * and re-forms where mass conservation puts it; every cell's balance
 * holds, so the edge flows balance to round-off (lead - trail - side =
 * the sources). For s = d(rho h)/dt at the cells, source = d(theta rho h)/dt
 * with d theta/dt = 0 (a quasi-static film, the dynamic coefficients); a
 * transient passes theta's time derivative through s_theta, s_const:
 * implicit Euler over dt as the pad does it (reynolds.md §7.9, pad.h),
 * rho h dtheta/dt ~ (rho h)_old (theta - theta_old)/dt: s_theta =
 * (rho h)_old/dt, s_const = -(rho h)_old theta_old/dt; a given rate:
 * s_const = rho h dtheta/dt. After a successful
 * solve tpjb_reynolds_pressure, _cavitated (theta < 1 cells), _stats_of,
 * _edge_flows and _face_fluxes report the JFO solution. KLU on the direct
 * path's pattern (analysed at the first JFO solve, refactorized after;
 * no allocation in later solves), warm-started from the last set and
 * tpjb_reynolds_predict's hint. */
typedef struct {
  double theta_lead;      /* fill fraction of the oil carried in at x = 0
                             (not periodic), [0, 1]; 1 = flooded (default) */
  const double *s_theta;  /* nx nz, kg/(m^2 s): added coefficient of theta
                             in the source, NULL = 0 (borrowed, this call) */
  const double *s_const;  /* nx nz, kg/(m^2 s): constant part of the source,
                             NULL = 0 (borrowed, this call) */
  const double *lead_flux; /* nz, kg/(m s), or NULL: a starved inlet of a
                             given flow (not periodic): row j takes in this
                             Couette flux at x = 0, replacing theta_lead cx,
                             i.e. the fill lead_flux / cx there, at most 1
                             (the excess spills); fixed, so the
                             sensitivity has no inflow change where it is
                             below a full gap's (borrowed, this call) */
} tpjb_reynolds_jfo_params;

/* theta_lead 1, no added source */
void tpjb_reynolds_jfo_params_default(tpjb_reynolds_jfo_params *jp);

/* Solve (J1)-(J3) with bc (p_lead, p_trail, p_side >= p_cav; max_iter;
 * r_tol: a cavitated cell fills when theta > 1 + r_tol) and jp (NULL =
 * defaults). Returns TPJB_SUCCESS, TPJB_ERR_INPUT (cx <= 0, a boundary
 * below p_cav, a closed 360 deg film with no supply (J6)),
 * TPJB_ERR_SINGULAR or TPJB_ERR_NOT_CONVERGED. */
int tpjb_reynolds_jfo_solve(tpjb_reynolds *r, const tpjb_reynolds_bc *bc,
                            const tpjb_reynolds_jfo_params *jp,
                            tpjb_ctx *ctx);

/* Sensitivity of the last JFO solution with its set frozen (J5): the
 * derivatives dkx, dkz, dcx (faces), ds (coefficient of theta, cells) and
 * ds_const (constant source, cells) of the coefficients, any NULL for
 * zero; out dp (nx nz, 0 on cavitated cells) and dtheta (nx nz, 0 on
 * full-film cells; may be NULL). One triangular solve with the factors of
 * the final set. */
int tpjb_reynolds_jfo_sensitivity(tpjb_reynolds *r, const double *dkx,
                                  const double *dkz, const double *dcx,
                                  const double *ds, const double *ds_const,
                                  double *dp, double *dtheta, tpjb_ctx *ctx);

/* Fill fraction of the last JFO solve at the cells (nx nz) and on the
 * x-faces ((nx+1) nz, the upstream cell's: the share of the Couette flux);
 * borrowed, NULL without a JFO solution. */
const double *tpjb_reynolds_jfo_theta(const tpjb_reynolds *r);
const double *tpjb_reynolds_jfo_face_theta(const tpjb_reynolds *r);

#ifdef __cplusplus
}
#endif
#endif
