/* tpjb transient: the mechanical transient of bearing systems in time,
 * docs/theory/transient.md T1-T12: a rigid journal of mass m_j on one
 * bearing (tpjb_transient_create), or a flexible rotor on its bearings
 * (tpjb_transient_rotor_create, full or Craig-Bampton reduced), with the
 * pads' tilt, pivot and pitch and their inertia, at a constant speed or a
 * piecewise-linear speed profile.
 *
 * State y = [x; v] (2n), v = x'. Residual form (transient.md T2, T6)
 *
 *   G(t, y, y') = [ x' - v ;  M v' + (C + W(t) G) v + K x - f(t) - F(x, v, t) ] = 0,
 *
 * M the structure's mass (m_j on the journal X, Y, or the rotor's) with the
 * pads' (tpjb_system_mass), F the bearing systems' generalized forces.
 * Integrated by SUNDIALS IDA (variable-order BDF, error controlled) with
 * the exact Jacobian dG/dy + cj dG/dy' (transient.md T7) in a sparse
 * matrix of fixed pattern, factorized by KLU. The module writes no file:
 * each output sample goes to a callback. Units SI. */
#ifndef TPJB_TRANSIENT_H
#define TPJB_TRANSIENT_H

#include "tpjb/core.h"
#include "tpjb/rotor.h"
#include "tpjb/supply.h"
#include "tpjb/system.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TPJB_TRANSIENT_MAX_SPEEDS 64
#define TPJB_TRANSIENT_MAX_FORCES 8

/* An external force (transient.md T9b): harmonic,
 *   f_d(t) = amplitude[d] cos(theta(t) + phase[d]),  d = X, Y,
 * theta = frequency t, or order x the shaft angle when order > 0; or, with
 * duration > 0, a half-sine impulse
 *   f_d(t) = amplitude[d] sin(pi (t - t_start) / duration)  on
 *   [t_start, t_start + duration], 0 elsewhere (phase, frequency unused). */
typedef struct {
  double at;            /* m along the rotor: a node of its mesh (rotor
                           transients); the rigid journal: unused (the
                           force acts on the journal) */
  double amplitude[2];  /* N, X and Y */
  double phase[2];      /* rad */
  double frequency;     /* rad/s, >= 0 (harmonic, order 0) */
  double order;         /* > 0: locked to the shaft angle, theta = order phi */
  double t_start;       /* s (impulse) */
  double duration;      /* s; > 0: an impulse */
} tpjb_transient_force;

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
  /* Speed profile (transient.md T8): n_speed points (t s ascending, speed
   * rad/s), linear between them, held outside; the shaft angle is its
   * integral from t = 0 (angle 0 there). n_speed = 0 (default): the
   * constant speed of the system's film conditions (rigid journal) or of
   * the rotor (tpjb_rotor_speed). */
  int n_speed;
  double speed_t[TPJB_TRANSIENT_MAX_SPEEDS];
  double speed_w[TPJB_TRANSIENT_MAX_SPEEDS];
  /* Rigid journal: an unbalance m e (kg m, default 0) at angle `phase`
   * (rad from +X in the rotation direction at shaft angle 0) on the
   * journal (T9) */
  double journal_unbalance;
  double journal_unbalance_phase;
  /* External forces (T9b) */
  int n_forces;
  tpjb_transient_force forces[TPJB_TRANSIENT_MAX_FORCES];
  /* Rotor models (tpjb_transient_rotor_create; T10-T11) */
  int reduction;        /* TPJB_TRANSIENT_FULL (default) or
                           TPJB_TRANSIENT_CRAIG_BAMPTON */
  double cutoff;        /* Craig-Bampton: keep the fixed-interface modes
                           below this frequency, rad/s; <= 0 (default): 3
                           times the highest speed of the run */
  int n_modes;          /* > 0: keep this many fixed-interface modes
                           instead of the cut-off (default 0) */
  /* A closing film (transient.md T14): the run stops with
   * TPJB_ERR_NO_SOLUTION once contact_failures trial states with a closed
   * film (h <= 0) fall within contact_window times max(t - t0, dt_out) of
   * the first of them (IDA creeping towards the wall with shrinking
   * steps). Defaults 20 and 1e-4; <= 0: the default. */
  int contact_failures;
  double contact_window;
  /* The height at which a film counts as closed, per bearing (the rigid
   * journal's [0]; a rotor's BEARING supports in support order), m: a
   * pad's h_min <= h_closed[b] is a closed film (T14), as h <= 0 always
   * is. Default 0 (the drivers set the bearings' roughness). */
  double h_closed[TPJB_ROTOR_MAX_SUPPORTS];
  /* Mass-conserving cavitation (transient.md T15): under model.cavitation
   * jfo the steps are bounded by jfo_cells times the shortest cell
   * transit dx / (omega R) of the pads at the run's highest speed (the
   * fill-fraction history is first order in time and outside the error
   * control; reynolds.md J7). Default 2; < 0: no bound. */
  double jfo_cells;
  /* Jacobian reuse (transient.md T16): IDA's Jacobian requests keep the
   * bearings' derivatives dF/dx, dF/dx' of the last film Jacobian while
   * every coordinate stays within jacobian_reuse of its scale (x_scale
   * for x, x_scale times rate_scale for v) of the state they were
   * computed at (and the speed within jacobian_reuse of theirs); the
   * structure's part and cj are always current. Default 1e-3; < 0: every
   * request evaluates the films. Not under JFO cavitation. */
  double jacobian_reuse;
  /* Rigid journal: the bearing's supply plant (supply.h, docs/theory/
   * supply.md §6; its oil rho, mu as the static solve set them), copied
   * at create. Enabled: the groove pressures (and line flows, header
   * pressure) are states of the transient, the films' edge pressures and
   * flows the coupling. NULL (default) or disabled: the pads keep their
   * edge pressures. A rotor's bearings bring their own
   * (operating.supply.plant of each bearing case). */
  const struct tpjb_supply_plant_params *plant;
  /* The films' model between exact solves (transient.md T17):
   * TPJB_TRANSIENT_FILM_EXACT (the API's default) solves the films at
   * every residual; TPJB_TRANSIENT_FILM_EXPANSION (a case's default,
   * `transient.film_model`, with film_tol = rtol: transient.md T17 "The
   * default") uses each bearing's first-order expansion F(x*, v*) +
   * dF/dx (x - x*) + dF/dv (v - v*) + dF/dW (W - W*) about an exact solve
   * (the static solution at the start, a steady orbit's centre, else the
   * state) and solves the films again (with their derivatives) between
   * steps when the expansion's estimated error, in units of the force
   * scales (the force of a change of every coordinate by its tolerance
   * scale), would exceed film_tol. Not under JFO cavitation, with a
   * supply plant's states or with elastic pads (exact there). film_tol
   * <= 0 (default): 10 rtol. */
  int film_model;
  double film_tol;
  /* The films of the output samples (transient.md T17 "Samples"):
   * TPJB_TRANSIENT_FILM_EXACT (the API's default) solves every bearing's
   * films at each sample (and checks the expansions there);
   * TPJB_TRANSIENT_FILM_EXPANSION (a case's default under the expansion,
   * `transient.sample_films`) takes a sample's force and its pads' forces
   * from the bearing's blended model at the sample's state, h_min from
   * the geometry there (exact) and p_max from the pressure's first-order
   * expansion (the films' pressure sensitivities of each model's exact
   * solve); only where the expansion runs (film_model expansion, not
   * JFO, plant or elastic pads), a sample where a model is the exact
   * films, a film within h_closed, and the run's last sample (t_end) exact
   * anyway. */
  int sample_films;
  /* The pads' elastic deformation (transient.md T18), TEHD bearings:
   * TPJB_TRANSIENT_PADS_FROZEN (default) holds the static solution's added
   * film thickness; TPJB_TRANSIENT_PADS_QUASI_STATIC makes the pressure's
   * part follow the film: pad_modes modal coordinates per pad (0: 10, the
   * face pressures of degree <= 3; at most 28) of a pressure Ritz basis
   * of the pad body (solid.h), algebraic states with the body's reduced
   * stiffness, the thermal part held; and the journal's centrifugal
   * growth follows the speed. Not with JFO; with a supply plant's states
   * (supply.md §6) the groove pressures couple to the modal rows.
   * bearing: the rigid journal's bearing (its TEHD pad bodies; NULL:
   * frozen); a rotor's bearings bring theirs. */
  int pad_elasticity;
  int pad_modes;
  const struct tpjb_bearing *bearing;
  /* TPJB_TRANSIENT_PADS_DYNAMIC: the modal coordinates second order,
   * M_q q'' + C_q q' + q = Mp (p - p_amb) with the basis' reduced mass M_q
   * and the modal damping C_q = 2 pad_damping_ratio M_q^(1/2) (every mode
   * of the basis at that ratio; default 0: none) */
  double pad_damping_ratio;
} tpjb_transient_params;

enum { TPJB_TRANSIENT_PADS_FROZEN = 0, TPJB_TRANSIENT_PADS_QUASI_STATIC = 1,
       TPJB_TRANSIENT_PADS_DYNAMIC = 2 };

enum { TPJB_TRANSIENT_FILM_EXACT = 0, TPJB_TRANSIENT_FILM_EXPANSION = 1 };

enum { TPJB_TRANSIENT_FULL = 0, TPJB_TRANSIENT_CRAIG_BAMPTON = 1 };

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
  long jacobians_reused; /* IDA's Jacobian requests answered with the
                            bearings' derivatives of an earlier one at a
                            nearby state (transient.md T16), without film
                            solves; not in `jacobians` */
  /* the film expansion (T17; 0 under the exact films): IDA's residuals
   * answered by the expansions (not in `residuals`), the exact solves
   * with derivatives that renewed an expansion (in `jacobians`), the
   * exact checks without derivatives (in `residuals`), and the largest
   * error of an expansion measured at an exact solve, in units of
   * film_tol (<= 1: within the tolerance) */
  long film_expanded;
  long film_refreshes;
  long film_checks;
  double film_error;
  long film_paused;      /* steps with the exact films while the expansions
                            paused (renewed at most every few steps) */
  long samples_expanded; /* samples taken from the expansion (sample_films
                            expansion; no film solve, not in residuals) */
} tpjb_transient_stats;

/* One output sample: time t (s), x (n, the map's coordinates, m or rad)
 * and v = x' (n, m/s or rad/s); both borrowed for the call. A positive
 * return stops the run (tpjb_transient_run then returns TPJB_SUCCESS with
 * stats->t_final = t); a negative one (a TPJB_ERR_*) stops it with that
 * status. */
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

/* The map of x (n = map->n; y holds 2 n values) of a rigid-journal
 * transient; of a rotor transient the map of its first bearing
 * (tpjb_transient_bearing_map). */
const tpjb_system_map *tpjb_transient_map(const tpjb_transient *tr);
/* Journal mass m_j used, kg (0 for a rotor transient). */
double tpjb_transient_journal_mass(const tpjb_transient *tr);
/* x (n = tpjb_transient_n_state) of the base state: on a solved bearing's
 * system (tpjb_bearing_system) the static equilibrium; of a rotor
 * transient the static solution (the rotor's deflection, each bearing's
 * pads), T6. */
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

/* ---- the rotor on its bearings (transient.md T5-T12) ------------------ */

/* A transient of the rotor r (borrowed: it must outlive the transient) on
 * its supports, at the state of its last tpjb_rotor_set_speed (the static
 * solution, each bearing's equilibrium). State x = [q; pads] (n values),
 * v = x': q the rotor's free finite-element DOFs (tpjb_rotor_free_dofs, in
 * that order; with a Craig-Bampton reduction the boundary DOFs then the
 * modal coordinates, T11), then per BEARING support the pad coordinates of
 * its system's map (tilt, pivot, pitch; tpjb_transient_bearing_map).
 * Forces (T6): the static loads and gravity (as the static solution), the
 * unbalance rotating with the shaft angle (T9), the films of every BEARING
 * support (tpjb_bearing_system, its own load set to 0: the rotor carries
 * the weight; its film conditions with the speed of the profile),
 * CONSTANT and TABLE supports as linear springs and dampers at the rotor's
 * speed (under a speed profile a TABLE interpolated at the profile's speed
 * at every evaluation, T5b), RIGID supports removing their DOFs. journal_mass is not used.
 * The rotor's bearings' systems are borrowed: do not solve the rotor again
 * while the transient lives. */
int tpjb_transient_rotor_create(tpjb_rotor *r, const tpjb_transient_params *p,
                                tpjb_ctx *ctx, tpjb_transient **out);

/* Size of the state x (v has as many). */
int tpjb_transient_n_state(const tpjb_transient *tr);
/* Bearing systems: the rigid journal's 1, the rotor's BEARING supports in
 * support order. */
int tpjb_transient_n_bearings(const tpjb_transient *tr);
/* Bearing b's map (journal X, Y, then its pads' coordinates) and the
 * index in x of its first pad coordinate (*pad0, may be NULL); its X, Y
 * are the journal's displacement relative to the pedestal. */
const tpjb_system_map *tpjb_transient_bearing_map(const tpjb_transient *tr,
                                                  int b, int *pad0);
/* Rotor node `node`'s x, y (m; xy[0..1]) and slopes (xy[2..3]) from a
 * state x (the reduction expanded, T11); TPJB_ERR_INPUT for a rigid-journal
 * transient or a node out of range. */
int tpjb_transient_rotor_node(const tpjb_transient *tr, const double *x,
                              int node, double xy[4]);

/* The reduction's error (T12). */
typedef struct {
  int reduced;          /* 1 Craig-Bampton */
  int n_full, n_reduced;/* rotor coordinates before and after */
  int n_boundary, n_modes;
  double cutoff;        /* rad/s used */
  int n_compared;       /* eigenvalues compared */
  double max_error;     /* max |s_red - s_full| / |s_full| over them */
  double freq_error;    /* max relative error of the damped frequencies */
} tpjb_transient_reduction_report;
const tpjb_transient_reduction_report *
tpjb_transient_reduction(const tpjb_transient *tr);

/* Film results of one bearing at an output sample (the systems evaluated
 * at the sample's state). */
typedef struct {
  double journal[2];    /* X, Y in the bearing, m */
  double force[2];      /* film force on the journal, N */
  double h_min;         /* m, over the pads */
  double p_max;         /* Pa, over the pads */
  int h_min_pad, p_max_pad; /* 0-based pads */
} tpjb_transient_film;

/* One output sample (all borrowed for the call). */
typedef struct {
  double t;             /* s */
  double speed;         /* rad/s at t */
  double angle;         /* shaft angle, rad (T8) */
  int n;                /* state size */
  const double *x, *v;  /* n each */
  int n_bearings;
  const tpjb_transient_film *film; /* n_bearings */
} tpjb_transient_sample;

/* Nonzero return: stop (as tpjb_transient_output_fn); a negative one is
 * also the run's status (a TPJB_ERR_*). */
typedef int (*tpjb_transient_sample_fn)(const tpjb_transient_sample *s,
                                        void *user);

/* tpjb_transient_run with the sample callback: each sample also evaluates
 * every bearing's films at the sample (one residual per bearing, counted
 * in stats->residuals). */
int tpjb_transient_integrate(tpjb_transient *tr, double t0, const double *x0,
                             const double *v0, double t_end, double dt_out,
                             tpjb_transient_sample_fn fn, void *user,
                             tpjb_transient_stats *stats, tpjb_ctx *ctx);

/* 1 when the runs' output samples come from the film expansion
 * (sample_films and film_model the expansion, and the expansion runs:
 * not JFO, no plant's states, no elastic pads; transient.md T17
 * "Samples"), 0 when every sample solves the films. */
int tpjb_transient_samples_expanded(const tpjb_transient *tr);

/* Bearing b's last evaluation (inside a sample callback: the sample's):
 * its map's coordinates x and rates v (n = map->n, borrowed) and its pads'
 * results (n_pads, borrowed). TPJB_ERR_INPUT for b out of range. A sample
 * from the expansion (tpjb_transient_samples_expanded) gives each pad's
 * Q, h_min, p_max and their positions; its other results are NAN. */
int tpjb_transient_bearing_last(const tpjb_transient *tr, int b,
                                const double **x, const double **v,
                                const tpjb_pad_eval **ev);

/* Bearing b's supply plant at its last evaluation (inside a sample
 * callback: the sample's; docs/theory/supply.md §6): the groove and
 * header pressures, each groove's feed, drain, hot inflow and draw, and
 * storage[i] = (V/K) dp_g/dt at the sample (NAN between IDA's steps of a
 * JFO run); balance = max |feed - drain + hot - draw - storage|.
 * TPJB_ERR_INPUT for b out of range or a bearing without a plant. */
int tpjb_transient_supply(const tpjb_transient *tr, int b,
                          struct tpjb_supply_plant_state *st);
/* Entries of the plants' states in the integrator (0 without a plant):
 * the bearings' in bearing order, each tpjb_supply_plant_size entries in
 * supply.h's order. */
int tpjb_transient_n_plant_states(const tpjb_transient *tr);
/* The grooves of bearing b's plant (its pads; 0 without a plant or b out
 * of range). */
int tpjb_transient_n_grooves(const tpjb_transient *tr, int b);
/* Those states at the last evaluation (inside a sample callback: the
 * sample's) into a (n_plant_states values); and the start of the next
 * run (a NULL: the static solve's steady state the transient was created
 * on), for a run continuing another (segments, a checkpoint). */
void tpjb_transient_plant_states(const tpjb_transient *tr, double *a);
void tpjb_transient_set_plant_start(tpjb_transient *tr, const double *a);
/* Verification and benchmarks: the plant rows' film blocks of the
 * Jacobian by forward differences of the films (on != 0) instead of the
 * films' sensitivities (default; docs/theory/supply.md §6). The
 * differences are used anyway where a sensitivity is missing (JFO). */
void tpjb_transient_set_plant_differences(tpjb_transient *tr, int on);
/* The TEHD pads' modal states (transient.md T18; 0 without pad
 * elasticity): per bearing in bearing order, its pads' q (pad-major, the
 * modes in the basis' order), with pad_elasticity dynamic then their rates
 * u in the same order. tpjb_transient_pad_states: those at the last
 * sample (inside a sample callback: the sample's) into a
 * (n_pad_states values); tpjb_transient_set_pad_start: the start of the
 * next runs (a NULL: the faces in equilibrium with the films at rest, by
 * Newton at the run's start), for a run continuing another (segments, a
 * checkpoint). */
int tpjb_transient_n_pad_states(const tpjb_transient *tr);
void tpjb_transient_pad_states(const tpjb_transient *tr, double *a);
void tpjb_transient_set_pad_start(tpjb_transient *tr, const double *a);

/* Speed (rad/s), acceleration (rad/s^2) and shaft angle (rad) at t (T8). */
void tpjb_transient_speed(const tpjb_transient *tr, double t, double *speed,
                          double *accel, double *angle);


/* ---- thermal transient (docs/theory/thermal_transient.md) -------------
 * The thermal state of a THD/TEHD bearing with a rigid journal in time:
 * the pads' conduction (TEHD: the FE bodies' lumped capacity) and the
 * journal's lumped capacity, stepped by backward Euler with the step size
 * chosen by a local error estimate; the film (energy equation) and the
 * mechanical equilibrium of journal and pads quasi-static at each step
 * (one static solve, tpjb_bearing_set_thermal_step). From cold: pads and
 * journal at the supply temperature at t = 0. */
typedef struct {
  double duration;         /* s, > 0 */
  double tol;              /* K, local error of a step (max over the pads'
                              nodes and the journal), default 0.05 */
  double dt_first;         /* s, default 0.05 */
  double dt_max;           /* s, default duration / 20 */
  double journal_capacity; /* J/K; < 0 (default): rho c pi R^2 L of the
                              case's tehd.journal material */
  long max_steps;          /* accepted + rejected, default 100000 */
  double solve_tol;        /* K, each step's static solve: its outer
                              iteration's largest temperature change;
                              default tol / 10 */
  double solve_tol_film;   /* of C_b, its film thickness change; default
                              1e-5 */
  /* Extra stored states stepped with the bearing's (the rotating
   * journal, thermal_transient.md §8): after each step's static solve
   * extra_step(extra_user, b, t, dt_eff, y_old, y_new) writes the n_extra
   * new values (K) from the step's effective old ones (y_old NULL: the
   * cold start, zero); they join the error control. Default none. */
  int n_extra;
  int (*extra_step)(void *user, tpjb_bearing *b, double t, double dt_eff,
                    const double *y_old, double *y_new, tpjb_ctx *ctx);
  void *extra_user;
  /* A speed profile (thermal_transient.md §4): n_speed >= 2 points
   * (speed_t s, ascending from 0; speed_w rad/s, each > 0), linear
   * between them and held after the last; each step's static solve runs
   * at the profile's speed at the step's end (tpjb_bearing_set_operating:
   * the film, the equilibrium and the journal's centrifugal growth follow
   * it) and the steps land on the profile's corners (points where the
   * slope changes). 0 (default): the bearing's own speed throughout. */
  int n_speed;
  const double *speed_t, *speed_w;
  /* Continue from a stepping state (a checkpoint, §4 "Runs in
   * segments"): NULL (default) the cold start. end: filled with the state
   * at the last accepted step when the run stops (the callback's nonzero
   * return, or the duration reached); NULL: not. */
  const struct tpjb_thermal_transient_state *start;
  struct tpjb_thermal_transient_state *end;
  /* The oil tank (thermal_transient.md §13): its temperature T_t is the
   * supply temperature of every step's solve, stepped with the stored
   * states (the last value of the state, under the error control). NULL
   * (default): the case's fixed supply temperature. */
  const struct tpjb_sump_params *sump;
} tpjb_thermal_transient_params;

/* The most bearings of a set stepped together (tpjb_thermal_set_run). */
#define TPJB_THERMAL_SET_MAX 8

/* ---- the oil tank (sump) of a thermal transient ------------------------
 * docs/theory/thermal_transient.md §13 (src/transient/sump.c): a lumped
 * tank at one temperature T_t receiving the bearings' drains, cooled by a
 * cooler of fixed UA to a coolant, losing hA to ambient, heated by the
 * pump; its oil is the bearings' supply (T_supply = T_t):
 *   C_t dT_t/dt = Q_in + P_pump - UA (T_t - T_c) - hA (T_t - T_a)   (TS1)
 * Q_in the heat the drains carry in above T_t (each bearing's heat_oil
 * and its pads' back convection, heat_sump; THD: heat_pad). */
typedef struct tpjb_sump_params {
  double capacity;    /* J/K, rho c V of the tank's oil (>= 0; 0: no
                         storage, T_t algebraic, needs UA + hA > 0) */
  double UA;          /* W/K, the cooler (>= 0) */
  double T_coolant;   /* K */
  double hA;          /* W/K, to ambient (>= 0) */
  double T_ambient;   /* K */
  double pump_power;  /* W, the pump's heat into the oil (>= 0) */
  double T_initial;   /* K, the tank (and the cold start's pads and
                         journal) at t = 0 */
} tpjb_sump_params;

/* One backward-Euler step of TS1 of size dt (> 0; INFINITY: the steady
 * state) from T_old with the drains' heat Q_in held: the new T_t (K). */
double tpjb_sump_step(const tpjb_sump_params *s, double T_old, double dt, double Q_in);
/* The heat flows at T_t (W): to the cooler UA (T_t - T_c), to ambient
 * hA (T_t - T_a). */
void tpjb_sump_losses(const tpjb_sump_params *s, double T, double *to_cooler,
                      double *to_ambient);
/* Checked: every field finite, capacity, UA, hA, pump_power >= 0, and
 * UA + hA > 0 when capacity is 0 (TPJB_ERR_INPUT naming the field). */
int tpjb_sump_check(const tpjb_sump_params *s, tpjb_ctx *ctx);
/* The drains' heat into the tank above the supply temperature (W) of
 * bearing b's solve res: heat_oil + its pads' back convection (TEHD: the
 * bodies' heat_out, both halves; THD: heat_pad). */
double tpjb_sump_heat_in(tpjb_bearing *b, const tpjb_bearing_result *res);

/* The BDF2 stepping's state at an accepted step: what a continuation
 * needs to take the same steps as the uninterrupted run. */
typedef struct tpjb_thermal_transient_state {
  double t, dt;             /* s: the last accepted step's end; the next
                               step's size */
  double h1, h2;            /* s: the last two accepted step sizes */
  int n_hist;               /* accepted states behind y_n (0..2) */
  long ny;                  /* the state's size: the pads' nodes, the
                               journal, the n_extra states */
  double *y;                /* 3 ny: y_{n-2}, y_{n-1}, y_n (malloc'd;
                               tpjb_thermal_transient_state_free) */
  long steps, rejected, static_iterations;
  double dt_min, dt_max_used; /* s */
  /* a set of bearings' (tpjb_thermal_set_run): n_parts bearings, bearing
   * i's share of y part_ny[i] values (its pads' nodes, its journal), in
   * the set's order; 0 for one bearing's run */
  int n_parts;
  long part_ny[TPJB_THERMAL_SET_MAX];
} tpjb_thermal_transient_state;
void tpjb_thermal_transient_state_free(tpjb_thermal_transient_state *s);

void tpjb_thermal_transient_params_default(tpjb_thermal_transient_params *p);

/* One accepted step (t its end). res: the step's static solve (borrowed,
 * tpjb_run's keys: h_min, T_max, T_journal, pads[].T_max, T_sensor,
 * heat flows). The heat balance of the step (W; the pads' and the
 * journal's storage C (T - T_old)/dt):
 *   dissipation = heat_oil + heat_pad + heat_journal + closure,
 *   heat_pad = heat_sump + stored_pads, heat_journal = stored_journal +
 *   journal_loss. */
typedef struct {
  double t, dt;             /* s */
  long step;                /* accepted steps so far */
  double error;             /* K, the step's error estimate (0 first) */
  const tpjb_bearing_result *res;
  double T_journal;         /* K */
  int n_pads;
  double pad_T_max[TPJB_MAX_PADS];   /* K, film (res->pads[].T_max) */
  double pad_T_body[TPJB_MAX_PADS];  /* K, hottest body node (TEHD) */
  double pad_stored[TPJB_MAX_PADS];  /* W */
  double stored_pads, stored_journal, journal_loss, heat_sump; /* W */
  double energy_pads, energy_journal; /* J, heat content above the
                                         supply temperature */
  /* the step's BDF2 form (backward Euler: dt_eff = dt, prev_weight 0):
   * the storage rates R satisfy, for the heat content E at the step ends,
   *   E_{n+1} - E_n = R dt_eff + prev_weight (E_n - E_{n-1})        */
  double dt_eff, prev_weight;
  const double *extra;      /* the n_extra extra states of the step (K) */
  double speed;             /* rad/s, of the step's static solve */
  /* the oil tank (params.sump; else NAN and 0): its temperature, the
   * supply temperature of the step's solve (T_t within the step's solve
   * tolerance), the drains' heat in (all bearings), to the cooler, to
   * ambient, its storage C_t dT_t/dt (the BDF2 rate), all W; on every
   * bearing's sample of a set the tank's (shared) */
  double T_tank, T_supply, tank_in, tank_cooler, tank_ambient, tank_stored;
  int tank_solves;          /* the step's bearing solves (the tank's
                               iteration) */
} tpjb_thermal_transient_sample;

typedef int (*tpjb_thermal_transient_fn)(const tpjb_thermal_transient_sample *s,
                                         void *user);

typedef struct {
  long steps, rejected, static_iterations;
  double dt_min, dt_max_used; /* s */
  double wall;                /* s */
  double journal_capacity;    /* J/K, used */
  double pad_capacity;        /* J/K, one pad body (TEHD; 0 at THD) */
} tpjb_thermal_transient_stats;

/* Run b (model.level thd or tehd, load given) from cold over
 * p->duration; each accepted step (and the initial state, step 0, t 0,
 * res NULL) goes to fn (nonzero return: stop). The bearing is left in
 * steady mode at the last step's state. */
int tpjb_thermal_transient_run(tpjb_bearing *b,
                               const tpjb_thermal_transient_params *p,
                               tpjb_thermal_transient_fn fn, void *user,
                               tpjb_thermal_transient_stats *stats,
                               tpjb_ctx *ctx);

/* ---- the thermal transient of several bearings (a rotor's) ------------
 * docs/theory/thermal_transient.md §11: n bearings (model.level thd or
 * tehd) from cold, one step size and one error control over all of
 * them (TT7, the largest estimate over every bearing's states). At each
 * step every bearing's next static solves are its implicit step
 * (tpjb_bearing_set_thermal_step) and solve(solve_user, n, b, res) makes
 * them: a rotor's quasi-static equilibrium with its bearings (which sets
 * each one's load), writing each bearing's result to res[i]; NULL: each
 * bearing solved at its own operating.load. journal_capacity: n values
 * (J/K; < 0 or NULL: p->journal_capacity, else rho c pi R^2 L of each
 * case). fn gets the n samples of the initial state (res NULL) and of
 * each accepted step, in the bearings' order. p->n_extra extra states
 * (the rotor case's rotating journals, thermal_transient.md §12) follow
 * all bearings' states in y (and the tank's, p->sump, is last): one call
 * of p->extra_step per step (its b the first bearing) writes all of them;
 * each sample's extra points to them.
 * A speed profile (p->n_speed) sets every bearing's speed at the step's
 * end before solve is called (each one's operating.speed: a rotor's
 * solve takes it from there) and the steps land on its corners, as in
 * tpjb_thermal_transient_run; p->start / p->end continue from and leave
 * a stepping state with n_parts = n (each bearing's share of y). */
typedef int (*tpjb_thermal_set_solve_fn)(void *user, int n, tpjb_bearing *const *b,
                                         tpjb_bearing_result *const *res, tpjb_ctx *ctx);
typedef int (*tpjb_thermal_set_fn)(int n, const tpjb_thermal_transient_sample *s,
                                   void *user);
int tpjb_thermal_set_run(int n, tpjb_bearing *const *b, tpjb_thermal_set_solve_fn solve,
                         void *solve_user, const double *journal_capacity,
                         const tpjb_thermal_transient_params *p, tpjb_thermal_set_fn fn,
                         void *user, tpjb_thermal_transient_stats *stats, tpjb_ctx *ctx);

#ifdef __cplusplus
}
#endif
#endif
