/* tpjb transient: the mechanical transient of a bearing system, a rigid
 * journal of mass m_j on the film with the pads' tilt, pivot and pitch and
 * their inertia, integrated in time at constant speed and load.
 * docs/theory/transient.md T1-T4.
 *
 * State y = [x; v] (2n), x the map's coordinates (system.h: X, Y, then
 * pad by pad tilt, pivot, pitch), v = x'. Residual form (transient.md T2)
 *
 *   G(t, y, y') = [ x' - v ;  M_j v' - F(x, v, t) ] = 0,
 *
 * M_j the pads' mass matrix (tpjb_system_mass) with m_j on the journal
 * rows X, Y. Integrated by SUNDIALS IDA (variable-order BDF, error
 * controlled) with the exact Jacobian dG/dy + cj dG/dy' from the system's
 * dF/dx, dF/dx' (transient.md T3) and a dense direct solver. The module
 * writes no file: each output sample goes to a callback. Units SI. */
#ifndef TPJB_TRANSIENT_H
#define TPJB_TRANSIENT_H

#include "tpjb/core.h"
#include "tpjb/system.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Integration parameters (transient.md T4). */
typedef struct {
  double rtol;          /* relative tolerance of IDA's local error test;
                           default 1e-6 */
  double atol;          /* absolute tolerance in units of each coordinate's
                           scale (tpjb_system_dof.x_scale for x, x_scale
                           times rate_scale for v); <= 0 (default):
                           1e-3 rtol */
  double rate_scale;    /* 1/s; <= 0 (default): the journal's natural
                           frequency on the film at the initial state,
                           sqrt((|K_XX| + |K_YY|) / (2 m_j)) */
  double journal_mass;  /* m_j, kg; <= 0 (default): |W| / gravity, W the
                           system's load at t = 0 (the per-bearing mass of
                           the stability analysis' default rotor) */
  double gravity;       /* m/s^2, default 9.80665 */
  int pad_inertia;      /* 1 (default): the pads' mass and moments of
                           inertia (tpjb_system_mass); 0: massless pads
                           (their velocities become algebraic: an index-1
                           DAE, which IDA integrates as well) */
  long max_steps;       /* IDA steps allowed per output interval; default
                           20000 */
  double h_max;         /* largest step, s; 0 (default): no limit */
} tpjb_transient_params;

void tpjb_transient_params_default(tpjb_transient_params *p);

/* Counters of one run (docs/dev/code.md rule 10). */
typedef struct {
  long steps;            /* IDA steps taken */
  long rejected;         /* steps rejected by the error test */
  long nonlinear_fails;  /* Newton convergence failures (step retried) */
  long residuals;        /* evaluations of F (one film solve per pad) */
  long jacobians;        /* evaluations of dF/dx, dF/dx' (with the pads'
                            sensitivity solves) */
  long factorizations;   /* Reynolds factorizations of the pads */
  long samples;          /* output samples passed to the callback */
  double t_final;        /* time reached, s */
  double wall;           /* s wall clock */
} tpjb_transient_stats;

/* One output sample: time t (s), x (n, the map's coordinates, m or rad)
 * and v = x' (n, m/s or rad/s); both borrowed for the call. A nonzero
 * return stops the run (tpjb_transient_run then returns TPJB_SUCCESS with
 * stats->t_final = t). */
typedef int (*tpjb_transient_output_fn)(double t, int n, const double *x,
                                        const double *v, void *user);

typedef struct tpjb_transient tpjb_transient;

/* A transient on the system S (borrowed: it must outlive the transient;
 * its base state, film conditions and load are used as set). spec NULL:
 * the journal X, Y and every tilting pad's free coordinates (as the
 * dynamic coefficients). The journal's slopes are not yet degrees of
 * freedom of the transient (they need the rotor's transverse inertia):
 * spec->slopes = 1 is TPJB_ERR_INPUT, as a map without X and Y. p NULL:
 * defaults. Allocates everything a run needs. */
int tpjb_transient_create(tpjb_system *S, const tpjb_system_map_spec *spec,
                          const tpjb_transient_params *p, tpjb_ctx *ctx,
                          tpjb_transient **out);
/* Frees through the allocator of create's context (which must still
 * live). */
void tpjb_transient_destroy(tpjb_transient **tr);

/* The map of x (n = map->n; y holds 2 n values). */
const tpjb_system_map *tpjb_transient_map(const tpjb_transient *tr);
/* Journal mass m_j used, kg. */
double tpjb_transient_journal_mass(const tpjb_transient *tr);
/* x (n) of the system's base state: on a solved bearing's system
 * (tpjb_bearing_system) the static equilibrium. */
void tpjb_transient_base_state(const tpjb_transient *tr, double *x);

/* Integrate from t0 with x(t0) = x0, v(t0) = v0 (n each; v0 NULL: at
 * rest) to t_end > t0, calling fn (may be NULL) at t0 + k dt_out for
 * k = 0, 1, ... while <= t_end (dt_out > 0; the values interpolated by
 * IDA's polynomial, to the step's accuracy). The consistent initial
 * accelerations come from IDACalcIC. stats (may be NULL) gets the run's
 * counters. Returns TPJB_SUCCESS; TPJB_ERR_NO_SOLUTION when a film closes
 * and smaller steps do not avoid it (time and the pad in the message);
 * TPJB_ERR_NOT_CONVERGED when IDA fails (its flag and the time in the
 * message); TPJB_ERR_INPUT on bad arguments. */
int tpjb_transient_run(tpjb_transient *tr, double t0, const double *x0,
                       const double *v0, double t_end, double dt_out,
                       tpjb_transient_output_fn fn, void *user,
                       tpjb_transient_stats *stats, tpjb_ctx *ctx);

#ifdef __cplusplus
}
#endif
#endif
