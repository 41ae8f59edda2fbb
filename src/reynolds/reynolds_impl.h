/* tpjb reynolds: private state of the finite-volume Reynolds / LCP solver.
 * docs/theory/reynolds.md gives the equations (R1)-(R12) referred to here.
 *
 * Layout (include/tpjb/reynolds.h): cell c = i + nx j; x-face i + (nx+1) j
 * between cells (i-1, j) "left" and (i, j) "right"; z-face i + nx j between
 * cells (i, j-1) "south" and (i, j) "north".  When periodic_x, x-face 0
 * joins cell (nx-1, j) to (0, j) and x-face nx is the same face (its
 * coefficients are checked equal to face 0's and otherwise ignored). */
#ifndef TPJB_REYNOLDS_IMPL_H
#define TPJB_REYNOLDS_IMPL_H

#include <klu.h>

#include "reynolds_mg.h"
#include "tpjb/reynolds.h"

/* A numeric refactorization whose cheap reciprocal condition estimate
 * (klu_rcond: min |u_ii| / max |u_ii| of the row-scaled factors) falls
 * below this is redone by klu_factor with fresh partial pivoting.  The
 * matrices here are SPD M-matrices whose scaled pivots stay O(1e-2..1), so
 * this only triggers on degenerate input (e.g. denormal coefficients). */
#define TPJB__REYNOLDS_RCOND_MIN_DEFAULT 1e-13

/* Preconditioned conjugate gradients on stale factors (reynolds.md §3.5,
 * R14): a linear system A x = b counts as solved when the true residual
 * satisfies
 *   ||b - A x||_inf <= PCG_RTOL (||A||_inf ||x||_inf + ||b||_inf),
 * 4.5 unit round-offs.  A direct KLU solve leaves 3e-17 to 6e-17 (measured)
 * and PCG reaches the same floor, so this is attainable; 1e-13 is not
 * tight enough: it let pressures differ from the direct solution by
 * 7e-12 of p_max (the error is up to cond(A) times the residual). */
/* Defaults of tpjb_reynolds_params (the macros name the defaults only;
 * the code reads r->prm). */
#define TPJB__REYNOLDS_PCG_RTOL_DEFAULT 1e-15
/* and in every row |b_c - (A x)_c| <= PCG_ROW_RTOL (sum_t |A_ct| |x_t| +
 * |b_c|): the norm-wise test alone leaves the rows of a nearly closed film
 * (coefficients h^3 up to 1e8 below the largest) a relative error of
 * PCG_RTOL times that ratio (a two-groove bearing at e/C = 0.996 stalled
 * at an equilibrium residual of 2.65e-9). */
#define TPJB__REYNOLDS_PCG_ROW_RTOL_DEFAULT 1e-13

/* Cost of one PCG iteration in klu_solves (the solve plus a product with
 * A, two dot products and three vector updates; measured 1.3-1.4) for the
 * cost model of (R15, R16). */
#define TPJB__REYNOLDS_PCG_ITER_COST 1.3

/* Periodic seam: x-face nx must equal x-face 0; the caller computes both
 * (e.g. h at theta and theta + 2 pi), so equality is tested to this
 * relative tolerance, loose for round-off, tight for a layout error. */
#define TPJB__REYNOLDS_SEAM_RTOL_DEFAULT 1e-8

/* Defaults of the multigrid path (tpjb_reynolds_bc: 0 selects them). */
#define TPJB__REYNOLDS_MG_RTOL 1e-14
#define TPJB__REYNOLDS_MG_MAX_ITER 60

/* Active-set cycling guard (reynolds.md §3.7): the sets of this many
 * preceding iterations are remembered (as Zobrist hashes and sizes). */
/* (R22) a pinned cell is released when the pressure it misses, -r_c/a_cc,
 * exceeds this fraction of the pad's pressure scale */
#define TPJB__REYNOLDS_PIN_RELEASE_DEFAULT 1e-3
#define TPJB__REYNOLDS_CYCLE_MEMORY 8

/* Multigrid path: the solutions of this many sensitivities after a solve
 * are kept as the starts of the same-numbered sensitivities after the
 * next solve (the pad layer asks for them in a fixed order). */
#define TPJB__REYNOLDS_SENS_MEMORY 8

struct tpjb_reynolds {
  tpjb_ctx *ctx;           /* allocator of every array below (borrowed) */
  tpjb_reynolds_grid grid; /* copy */
  tpjb_reynolds_params prm; /* tolerances (tpjb_reynolds_set_params) */
  int n;                   /* cells nx nz */
  int nfx, nfz;            /* x-faces (nx+1) nz, z-faces nx (nz+1) */
  double dx, dz;           /* cell sizes, m */

  /* coefficients written by the caller (header layouts) */
  double *kx, *kz, *cx, *s;

  /* last successful solution (the borrowed views) */
  double *p;          /* n, Pa */
  unsigned char *cav; /* n, 1 = cavitated */
  double *qx, *qz;    /* face mass flows, kg/s (not per width) */
  tpjb_reynolds_stats stats;
  tpjb_reynolds_bc bc; /* boundary values of that solution */
  int have_solution;   /* factors match p and cav (sensitivity OK) */
  int warm;            /* next solve starts from cav (else full film) */

  /* work arrays, allocated at create (no malloc in solve/sensitivity) */
  double *gx, *gz;     /* face conductances k len / dist, m s (R4) */
  double *diag;        /* n, a_cc = sum of the cell's conductances */
  double *f0;          /* n, full-film right side f (R6) */
  double *pw, *rw;     /* n, iterate pressure and residual A p - f */
  double *qxw, *qzw;   /* face flows of the iterate */
  unsigned char *cavw; /* n, active set of the iterate */
  unsigned char *cavh; /* n, predicted start set (tpjb_reynolds_predict) */
  int hinted;          /* the next solve starts from cavh */
  unsigned char *pin;  /* n, 1 = held cavitated by the caller (R22) */
  int n_pinned;        /* cells with pin set */
  int symmetric_z0;    /* z = 0 is a symmetry plane (no flux), not p_side */

  /* 5-point CSC pattern of A (fixed; values change); built with the
   * direct path's structures (direct_setup), not for multigrid alone */
  int pattern_built;
  int nnz;
  int *Ap, *Ai;           /* n+1, nnz */
  double *Ax;             /* nnz */
  int *pos_diag;          /* n: index in Ax of a_cc */
  int *posx_lr, *posx_rl; /* nfx: Ax index of a_LR, a_RL; -1 boundary */
  int *posz_sn, *posz_ns; /* nfz: Ax index of a_SN, a_NS; -1 boundary */

  klu_common common;
  klu_symbolic *symbolic;
  klu_numeric *numeric;

  /* factorization reuse (reynolds.md §3.5) */
  int fact_solver;      /* numeric factors a matrix assembled by a solve (an SPD
                           matrix of the pattern: usable as preconditioner);
                           0 for the model matrix of create */
  int fact_current;     /* numeric factors the current Ax exactly */
  double anorm;         /* ||Ax||_inf of the current Ax */
  unsigned char *cavf;  /* n, active set of the factored matrix */
  double *gxf, *gzf;    /* face conductances of the factored matrix */
  double rho;           /* CG rate bound of the factors for the current
                           coefficients (R13); 0 when they match */
  double refactor_cost; /* flops of a refactorization / flops of a solve */
  int sens_spent;       /* PCG applications of sensitivities on this Ax */
  int sens_count;       /* sensitivities since the last solve */
  int sens_per_solve;   /* sensitivities that followed the previous solve */
  double sens_ratio;    /* ||A|| ||dp|| / ||rhs|| of the last sensitivity */
  double stale_penalty; /* applications lost to a set mismatch of the
                           factors since they were computed (R15) */
  int refresh;          /* 1: refactor at the next system, no PCG */
  double *bw;           /* n, right side of the current linear system */
  double *rr, *zz, *dd, *qq; /* n, PCG residual, preconditioned residual,
                                search direction, A times direction */

  /* linear-solver paths (reynolds.md §3.6) */
  int auto_mg;          /* auto takes the multigrid path (fixed at create) */
  int path;             /* path of the current matrix / last solve */
  tpjb__mg *mg;         /* hierarchy, NULL until the path is first used */
  int mg_current;       /* mg's numbers belong to the current matrix */
  double *sguess;       /* SENS_MEMORY n, sensitivities of the last solves
                           (NULL until the multigrid path is built) */
  unsigned char sguess_ok[TPJB__REYNOLDS_SENS_MEMORY];
  int mg_sens_calls;    /* sensitivities since the last solve */
  double *ppred;        /* n, pressure predicted by tpjb_reynolds_predict */

  /* cycling guard (reynolds.md §3.7) */
  unsigned char *cavp;  /* n, active set before the current update */
  unsigned long long hist_hash[TPJB__REYNOLDS_CYCLE_MEMORY];
  int hist_size[TPJB__REYNOLDS_CYCLE_MEMORY];

  /* mass-conserving cavitation (reynolds_jfo.c, reynolds.md §7): its
   * values, factors and solution; NULL until the first JFO solve */
  struct tpjb__jfo *jfo;
};

/* pin values (R22): held cavitated (released when not degenerate), or
 * frozen on either side by tpjb_reynolds_freeze_set (never released) */
enum { PIN_CAV = 1, PIN_FROZEN_CAV = 2, PIN_FROZEN_FREE = 3 };

/* The direct path's 5-point pattern and positions (Ap, Ai, pos_*), built
 * once (reynolds.c); shared with the JFO solver. */
int tpjb__reynolds_pattern(tpjb_reynolds *r, tpjb_ctx *ctx);
/* Free the JFO state (called by tpjb_reynolds_destroy). */
void tpjb__jfo_destroy(tpjb_reynolds *r);

/* Shared between the module's files, lowest first: reynolds_assemble.c
 * (faces, fluxes, assembly, factorization), reynolds_linear.c (the linear
 * solves: PCG on stale factors, direct and multigrid paths); reynolds.c
 * (create, the active-set solve, sensitivities, flows) calls them, never
 * the reverse (docs/dev/code.md "Layers"). */

/* reynolds_assemble.c */
/* out_c = sum over the faces of cell c of the outward mass flow
 *         + s_c dx dz                                    (R3), kg/s
 * = (A p - f)_c of the full-film system.  Face flows (R2) use kx, kz, cx on
 * the faces; boundary faces take the half-cell gradient to the Dirichlet
 * value (R4).  Any of kx, kz, cx, s may be NULL (zero): with the derivative
 * arrays this is d(A p - f)/dq at fixed p (R12).  qx, qz (face flows along
 * +x, +z, kg/s) may be NULL. */
void tpjb__reynolds_cell_balance(const tpjb_reynolds *r, const double *kx,
                                 const double *kz, const double *cx,
                                 const double *s, const double *p,
                                 const tpjb_reynolds_bc *bc, double *qx,
                                 double *qz, double *out);
int tpjb__reynolds_direct_setup(tpjb_reynolds *r, tpjb_ctx *ctx);
/* Validate the caller's coefficients: k > 0 and finite (else the operator
 * is not an M-matrix), cx and s finite, periodic seam consistent. */
int tpjb__reynolds_check_coefficients(const tpjb_reynolds *r, tpjb_ctx *ctx);
/* Face conductances (R4) and diagonal a_cc = sum of the cell's
 * conductances, including boundary faces (R5). */
void tpjb__reynolds_face_conductances(tpjb_reynolds *r);
/* Full-film right side (R6):
 *   f_c = -s_c dx dz - (net Couette outflow of c) + sum_bnd G_b p_b */
void tpjb__reynolds_full_film_rhs(tpjb_reynolds *r, const tpjb_reynolds_bc *bc);
/* Reduced system for the active set cav (R10): free rows keep the full
 * operator but their couplings to cavitated cells move to the right side
 * (p = p_cav there); a cavitated row becomes a_cc p_c = a_cc p_cav, with its
 * couplings zeroed in both row and column, so A stays symmetric and the
 * pattern (and the pivot sequence) never change.  This part: the right
 * side. */
void tpjb__reynolds_assemble_rhs(const tpjb_reynolds *r,
                                 const unsigned char *cav, double p_cav,
                                 double *rhs);
/* The matrix of (R10) in CSC on the fixed pattern (direct path), and
 * ||A||_inf. */
void tpjb__reynolds_assemble_csc(tpjb_reynolds *r, const unsigned char *cav);
void tpjb__reynolds_assemble(tpjb_reynolds *r, const unsigned char *cav,
                             double p_cav, double *rhs);
/* The matrix of (R10) as the five-point level-0 operator of the multigrid
 * path (reynolds_mg.h: couplings cw to the west and cs to the south
 * neighbour, zero where either cell is cavitated, and the diagonal), and
 * ||A||_inf. */
void tpjb__reynolds_assemble_mg(tpjb_reynolds *r, const unsigned char *cav);
/* Numeric factorization of the current Ax on the fixed pattern: klu_refactor
 * (same pivots), accepted when it succeeds and rcond >= RCOND_MIN; otherwise
 * a fresh klu_factor with partial pivoting.  Both count in the stats. */
int tpjb__reynolds_factorize(tpjb_reynolds *r, tpjb_ctx *ctx);

/* reynolds_linear.c */
double tpjb__reynolds_norm_inf(const double *v, int n);
/* CG rate bound (R13) of the factors for the current coefficients:
 * rho = (sqrt(kappa) - 1)/(sqrt(kappa) + 1), kappa = max/min over the faces
 * of G / G_factored (a bound on cond(M^-1 A) for the same active set). */
double tpjb__reynolds_drift_rho(const tpjb_reynolds *r);
/* Solve the current system A x = b by PCG on the stale factors if allowed
 * and promising (R15).  set is A's active set, x the start, ratio0 as in
 * pcg_solve.  Returns the applications used, or a negative value:
 * refactor. */
int tpjb__reynolds_try_reuse(tpjb_reynolds *r, const tpjb_reynolds_bc *bc,
                             const unsigned char *set, const double *b,
                             double *x, double ratio0);
/* The factors now belong to the current Ax, of active set `set`. */
void tpjb__reynolds_mark_factored(tpjb_reynolds *r, const unsigned char *set);
/* Expected applications of one PCG sensitivity from 0 with the current
 * factors, for the active set `set` (R16). */
int tpjb__reynolds_predict_sensitivity(const tpjb_reynolds *r,
                                       const unsigned char *set);
int tpjb__reynolds_check_bc(const tpjb_reynolds_bc *bc, tpjb_ctx *ctx);
/* Path of a solve: the requested one, or for auto the one of create. */
int tpjb__reynolds_pick_path(const tpjb_reynolds *r,
                             const tpjb_reynolds_bc *bc);
/* Build the structures of a path not built at create (once per solver;
 * the only allocation of a solve). Allocation through the creating
 * context, errors to the caller's. */
int tpjb__reynolds_ensure_path(tpjb_reynolds *r, int path, tpjb_ctx *ctx);
/* Numbers of the hierarchy for the current level-0 operator (R18-R20). */
int tpjb__reynolds_mg_numeric(tpjb_reynolds *r, tpjb_ctx *ctx);
/* Solve the current system A x = b of active set `set` on the multigrid
 * path: PCG preconditioned by the V-cycle from the start in x (R20), to
 * mg_rtol; if that fails, KLU on the same matrix (built on first use).
 * b is not changed (it may not alias x). */
int tpjb__reynolds_mg_system(tpjb_reynolds *r, const tpjb_reynolds_bc *bc,
                             const unsigned char *set, const double *b,
                             double *x, tpjb_ctx *ctx);
/* Start of the first system of a solve on the multigrid path, into pw:
 * the last solution, or the prediction of tpjb_reynolds_predict when that
 * has the smaller residual (both exact on the cavitated rows). */
void tpjb__reynolds_mg_start(tpjb_reynolds *r, int hinted, double p_cav);
/* One active-set system on the direct path (R10, R13-R16): PCG on stale
 * factors when allowed and promising, else refactorization and one solve.
 * The iterate goes to r->pw. */
int tpjb__reynolds_direct_system(tpjb_reynolds *r, const tpjb_reynolds_bc *bc,
                                 int it, int *reuse, tpjb_ctx *ctx);

/* Face-to-cell maps of the 5-point stencil, shared by the Reynolds-condition
 * assembly and JFO (reynolds_assemble.c, reynolds_jfo.c). */
/* Cells on either side of x-face (i, j): *L (at x - dx/2) and *R (at
 * x + dx/2), -1 for the Dirichlet side of a boundary face.  Returns 0 for
 * the periodic alias face i = nx (not a face of its own), else 1. */
static inline int tpjb__reynolds_xface_cells(const tpjb_reynolds *r, int i, int j,
                                             int *L, int *R) {
  const int nx = r->grid.nx;
  if (r->grid.periodic_x) {
    if (i == nx) return 0;
    *L = (i == 0 ? nx - 1 : i - 1) + nx * j; /* wrap: x = 0 == x = lx */
    *R = i + nx * j;
    return 1;
  }
  *L = i > 0 ? i - 1 + nx * j : -1;
  *R = i < nx ? i + nx * j : -1;
  return 1;
}

/* Cells on either side of z-face (i, j): *S (z - dz/2), *N (z + dz/2). */
static inline void tpjb__reynolds_zface_cells(const tpjb_reynolds *r, int i, int j,
                                              int *S, int *N) {
  const int nx = r->grid.nx, nz = r->grid.nz;
  *S = j > 0 ? i + nx * (j - 1) : -1;
  *N = j < nz ? i + nx * j : -1;
}

/* Zobrist key of a cell for the set hashes of the cycling guard (R21):
 * the hash of a set is the XOR of its cells' keys, updated per change. */
static inline unsigned long long tpjb__reynolds_set_key(int c) {
  unsigned long long z = ((unsigned long long)c + 1ull) * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull; /* splitmix64 finalizer */
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/* The cycling guard of an active-set update (R21), for the Reynolds
 * condition and JFO alike: when the updated set cur (hash *hash, size
 * *size, *changes cells changed from prev) equals one of the last nhist
 * sets of the history, the cells this update released from prev re-enter
 * (hash, size and changes follow) and 1 is returned: from then on the
 * caller lets cells only enter. 0: no recurrence, nothing changed. */
static inline int tpjb__reynolds_cycle_guard(
    const unsigned char *prev, unsigned char *cur, int n,
    const unsigned long long *hist_hash, const int *hist_size, int nhist,
    unsigned long long *hash, int *size, int *changes) {
  int seen = 0;
  const int m = nhist < TPJB__REYNOLDS_CYCLE_MEMORY ? nhist : TPJB__REYNOLDS_CYCLE_MEMORY;
  for (int q = 0; q < m; q++) seen |= hist_hash[q] == *hash && hist_size[q] == *size;
  if (!seen) return 0;
  for (int c = 0; c < n; c++)
    if (prev[c] && !cur[c]) {
      cur[c] = 1;
      (*changes)--;
      *hash ^= tpjb__reynolds_set_key(c);
      (*size)++;
    }
  return 1;
}

#endif
