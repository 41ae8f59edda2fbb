/* tpjb system: a bearing as a mechanical system of degrees of freedom,
 * its residual and Jacobians and the pads' mass matrix.  overview.md §1,
 * §6, §8; docs/theory/equilibrium.md E1, docs/theory/coefficients.md
 * D1-D3, D5-D8.
 *
 * The state of a bearing is the journal (centre X, Y at z = 0 and its
 * slopes dX/dz, dY/dz) and each pad's tilt, radial pivot deflection and
 * pitch. A map (tpjb_system_map) lists which of them are degrees of
 * freedom x, as typed entries {kind, pad}; the rest are held at the
 * system's base state (a given journal position, a locked or fixed pad).
 * The residual is the generalized force on each degree of freedom
 * (equilibrium.md E1, coefficients.md D1):
 *
 *   F_X = W_X(t) + sum_i Q_EX,i        F_AX = M_X(t) + sum_i Q_AX,i
 *   F_Y = W_Y(t) + sum_i Q_EY,i        F_AY = M_Y(t) + sum_i Q_AY,i
 *   F_tilt,i  = Q_TILT,i - k_theta,i delta_i     F_pitch,i = Q_PITCH,i
 *   F_pivot,i = Q_PIVOT,i - F_piv,i(u_i)          (pivot law, pivot.h)
 *
 * with k_theta,i the pivot's tilt stiffness (tpjb_pivot_params
 * tilt_stiffness, a flexure; 0: not added, docs/theory/pivot.md §10); its
 * Jacobian term -k_theta,i sits on the tilt diagonal of dF/dx. The
 * statics, the coefficients and the transient all see it here.
 *
 * with Q_k,i = int p dh/dq_k dA of pad i evaluated at the state and its
 * rates (pad.h: the squeeze term enters through dh/dt), W the external
 * load on the journal. Its Jacobians dF/dx and dF/dx' come from the same
 * pad evaluations (the exact Reynolds sensitivities); with the mass matrix
 * M of the pads (journal rows 0: the rotor adds its own) the equations of
 * motion are
 *
 *   M x'' = F(x, x', t),   static equilibrium F(x, 0, t) = 0,
 *   K = -dF/dx,  C = -dF/dx'  (the full dynamic coefficients).
 *
 * Units SI (m, rad, N, N m, s). Matrices are column-major n x n with
 * leading dimension n: A[r + n s] = dF_r/dx_s. The system borrows the
 * pads (they must outlive it) and copies everything else; an evaluation
 * allocates nothing. Degrees of freedom beyond the mechanical ones
 * (supply plant, thermal states) are further kinds of map entries. */
#ifndef TPJB_SYSTEM_H
#define TPJB_SYSTEM_H

#include "tpjb/core.h"
#include "tpjb/film.h"
#include "tpjb/pad.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TPJB_MAX_PADS 16

/* Kind of a degree of freedom: one numbering for the whole library. The
 * mechanical kinds are the film coordinates of film.h (a kind k is the
 * index q[k] of the pad's state vector). */
typedef enum {
  TPJB_DOF_X = TPJB_Q_EX,         /* journal centre X, m */
  TPJB_DOF_Y = TPJB_Q_EY,         /* journal centre Y, m */
  TPJB_DOF_AX = TPJB_Q_AX,        /* journal slope dX/dz, rad */
  TPJB_DOF_AY = TPJB_Q_AY,        /* journal slope dY/dz, rad */
  TPJB_DOF_TILT = TPJB_Q_TILT,    /* pad tilt about the pivot, +Z, rad */
  TPJB_DOF_PIVOT = TPJB_Q_PIVOT,  /* radial pivot deflection, outward, m */
  TPJB_DOF_PITCH = TPJB_Q_PITCH,  /* pad pitch, rad */
  TPJB_DOF_KIND_COUNT
} tpjb_dof_kind;

/* Journal slots 0..3 (X, Y, AX, AY) and pad slots 0..2 (tilt, pivot,
 * pitch) of a state; up to 4 + 3 TPJB_MAX_PADS degrees of freedom. */
#define TPJB_SYSTEM_MAX_DOFS (4 + 3 * TPJB_MAX_PADS)

/* One entry of the map. */
typedef struct {
  tpjb_dof_kind kind;
  int pad;          /* 0-based pad; -1 for the journal kinds */
  double x_scale;   /* typical size of the coordinate: C_b (X, Y), 2 C_b/L
                       (slopes), C_p/R_piv (tilt), C_p (pivot), 2 C_p/L
                       (pitch); m or rad */
  double f_scale;   /* typical size of its force: F_s (X, Y, pivot),
                       F_s L/2 (slopes, pitch), F_s R beta (tilt); N, N m */
  char name[16];    /* "X", "Y", "AX", "AY", "pad1.tilt", "pad1.pivot",
                       "pad1.pitch" */
} tpjb_system_dof;

typedef struct {
  int n;            /* degrees of freedom, in this order in x */
  tpjb_system_dof dof[TPJB_SYSTEM_MAX_DOFS];
} tpjb_system_map;

/* Which coordinates are degrees of freedom. */
typedef struct {
  int journal;      /* 1: X, Y (0: held at the base state) */
  int slopes;       /* 1: AX, AY (0: held, e.g. a given misalignment) */
  int lock[TPJB_MAX_PADS]; /* 1: the pad's tilt, pivot and pitch held;
                       fixed pads (tilt_free 0) are always held; the pivot
                       deflection is a degree of freedom only on a flexible
                       pivot, the pitch only with pitch_free */
  double force_scale; /* F_s of the f_scale fields, N (<= 0: 1 N) */
} tpjb_system_map_spec;

/* State of every coordinate, free or held. */
typedef struct {
  double journal[4];                /* X, Y (m), AX, AY (rad) */
  double pad[TPJB_MAX_PADS][3];     /* tilt (rad), pivot (m), pitch (rad) */
} tpjb_system_state;

/* Mass properties of a pad about its pivot (coefficients.md D5-D8):
 * kinetic energy T = m u'^2/2 + m_tp u' delta' + J_tilt delta'^2/2 +
 * J_pitch chi'^2/2. */
typedef struct {
  double m;         /* kg */
  double J_tilt;    /* kg m^2, about the pivot, axis +Z */
  double J_pitch;   /* kg m^2, about the pivot's tangential axis */
  double m_tp;      /* kg m, tilt-pivot coupling (0 for a centred pivot) */
} tpjb_pad_inertia;

/* From the geometry: an annular sector of arc beta, radii R + C_p to
 * R + C_p + t_p, length L, density rho, pivot on the back at the pivot
 * angle; pp->mass > 0 scales the geometric values to that mass
 * (coefficients.md D5-D8). The case's J_tilt, J_pitch are not applied
 * here (tpjb_system_inertia does). */
void tpjb_system_pad_inertia(const tpjb_pad_params *pp, double R, double L,
                             int direction, tpjb_pad_inertia *out);

/* External load on the journal at time t (s): W[0], W[1] force (N),
 * W[2], W[3] moments on the slopes (N m). */
typedef void (*tpjb_system_load_fn)(double t, void *user, double W[4]);

typedef struct tpjb_system tpjb_system;

/* A system on n_pads borrowed pads (their params, grid, journal radius,
 * length and rotation direction are taken from them). Base state 0, no
 * load, conditions to be set before an evaluation. */
int tpjb_system_create(int n_pads, tpjb_pad *const *pads, tpjb_ctx *ctx,
                       tpjb_system **out);
void tpjb_system_destroy(tpjb_system **s);

int tpjb_system_n_pads(const tpjb_system *s);
/* The borrowed pad i (NULL out of range). */
tpjb_pad *tpjb_system_pad(const tpjb_system *s, int i);
/* Reynolds factorizations of all pads so far. */
long tpjb_system_factorizations(const tpjb_system *s);

/* Film conditions of every pad's evaluation (copied). */
void tpjb_system_set_conditions(tpjb_system *s, const tpjb_pad_conditions *c);
/* The conditions as set (borrowed); the pads' rotation direction (+1 ccw,
 * -1 cw). */
const tpjb_pad_conditions *tpjb_system_conditions(const tpjb_system *s);
int tpjb_system_direction(const tpjb_system *s);
/* Constant load W[4] (as tpjb_system_load_fn; NULL: 0), or, with fn, the
 * load fn(t) (W ignored). */
void tpjb_system_set_load(tpjb_system *s, const double *W,
                          tpjb_system_load_fn fn, void *user);
/* The load at time t, W[4]. */
void tpjb_system_load(const tpjb_system *s, double t, double W[4]);
/* Base state: the values of the held coordinates, and of the free ones
 * when x is NULL (copied). */
void tpjb_system_set_state(tpjb_system *s, const tpjb_system_state *st);
const tpjb_system_state *tpjb_system_state_of(const tpjb_system *s);
/* The pad's inertia: the geometric one with the pad's J_tilt, J_pitch
 * (when > 0) in place of the geometric moments. */
void tpjb_system_inertia(const tpjb_system *s, int pad, tpjb_pad_inertia *out);

/* The map for spec: the journal (X, Y, then AX, AY) first, then pad by pad
 * tilt, pivot, pitch. */
void tpjb_system_map_build(const tpjb_system *s,
                           const tpjb_system_map_spec *spec,
                           tpjb_system_map *map);
/* x (map->n) from a state, and the state with x written into it. */
void tpjb_system_gather(const tpjb_system_map *map,
                        const tpjb_system_state *st, double *x);
void tpjb_system_scatter(const tpjb_system_map *map, const double *x,
                         tpjb_system_state *st);
/* Film state vector q (film.h, TPJB_Q_COUNT) that pad i sees in st. */
void tpjb_system_pad_q(const tpjb_system_state *st, int pad,
                       double q[TPJB_Q_COUNT]);

/* Residual F (map->n, N or N m) at x (NULL: the base state) with rates
 * xdot (NULL: at rest) at time t; dFdx, dFdxdot (n x n column-major, may
 * be NULL) its Jacobians, from one evaluation of each pad with the
 * derivatives for the map's coordinates. ev (n_pads entries, caller-owned)
 * gets each pad's evaluation (forces, derivatives, h_min, ...). Returns
 * TPJB_SUCCESS, or the first failing pad's error: TPJB_ERR_NO_SOLUTION
 * ("pad i: " and the film's message) when a film closes, or the Reynolds
 * solver's error. */
int tpjb_system_residual(tpjb_system *s, const tpjb_system_map *map,
                         const double *x, const double *xdot, double t,
                         double *F, double *dFdx, double *dFdxdot,
                         tpjb_pad_eval *ev, tpjb_ctx *ctx);
/* dF/domega (map->n, N s or N m s) at the pads' last evaluations (those of
 * the last tpjb_system_residual, at its state, rates and conditions): the
 * films' derivative in the journal speed of the conditions with each pad's
 * cavitated set and film properties frozen (tpjb_pad_speed_sensitivity;
 * transient.md T17c), the load and the pivot laws not depending on it.
 * One Reynolds sensitivity solve per pad; TPJB_ERR_INPUT under JFO.
 * dQ (n_pads rows, may be NULL): each pad's dQ/domega; dp (n_pads
 * pointers, may be NULL): each pad's dp/domega at its cells
 * (tpjb_pad_n_cells values each). */
int tpjb_system_speed_derivative(tpjb_system *s, const tpjb_system_map *map,
                                 double *dFdW, double (*dQ)[TPJB_Q_COUNT],
                                 double *const *dp, tpjb_ctx *ctx);
/* One pad at the film state q (rates qdot, NULL: at rest), what and mask
 * as tpjb_pad_evaluate, with the system's conditions; the error as above. */
int tpjb_system_pad_evaluate(tpjb_system *s, int pad, const double *q,
                             const double *qdot, unsigned what, unsigned mask,
                             tpjb_pad_eval *ev, tpjb_ctx *ctx);

/* ---- Fill-fraction history of a transient (JFO; pad.h, reynolds.md §7.9)
 * tpjb_system_residual evaluates every pad at its time t: a pad under
 * model.cavitation jfo with a history (the fill fraction and rho h of
 * the cells at the last commit t_old) discretizes theta's time derivative
 * by implicit Euler over dt = t - t_old; without one, or at t <= t_old +
 * jfo_dt_min (pad.h), the residual is the quasi-static one of the statics
 * and the dynamic coefficients. dF/dx and dF/dx' stay exact for this
 * discretization. An integrator commits after every accepted step (at its
 * end time, with the accepted state) and nothing after a rejected step;
 * Reynolds-condition pads keep no history (the calls are no-ops for them,
 * so a transient can make them unconditionally). */

/* Evaluate every pad at x (NULL: the base state), rates xdot (NULL: at
 * rest), time t, with the present history (one film solve per pad, no
 * derivatives), and commit those fields as the history at t. The call an
 * integrator makes after each accepted step, because its last residual
 * was evaluated at a Newton iterate, not at the accepted state. Returns
 * the first failing pad's error (the histories of the pads before it are
 * then already committed). */
int tpjb_system_commit_state(tpjb_system *s, const tpjb_system_map *map,
                             const double *x, const double *xdot, double t,
                             tpjb_ctx *ctx);
/* Commit each pad's last evaluation as its history at t, without a solve:
 * for a caller whose last tpjb_system_residual was at the accepted state.
 * TPJB_ERR_INPUT when a pad's last evaluation failed or none was made
 * (the pads before it are then committed). */
int tpjb_system_commit(tpjb_system *s, double t, tpjb_ctx *ctx);
/* Time of the last tpjb_system_commit or _commit_state that succeeded, s;
 * NAN before any and after forget (a pad history restored by
 * tpjb_pad_set_history does not set it). */
double tpjb_system_commit_time(const tpjb_system *s);
/* Drop every pad's history: later residuals are quasi-static. */
void tpjb_system_forget(tpjb_system *s);

/* Mass matrix M (map->n x map->n, column-major) of the map's coordinates:
 * per pad, diag(J_tilt, m, J_pitch) with m_tp between tilt and pivot;
 * journal rows and columns 0 (coefficients.md D5-D8). inertia: n_pads
 * entries to use instead of tpjb_system_inertia, or NULL. */
void tpjb_system_mass(const tpjb_system *s, const tpjb_system_map *map,
                      const tpjb_pad_inertia *inertia, double *M);

#ifdef __cplusplus
}
#endif
#endif
