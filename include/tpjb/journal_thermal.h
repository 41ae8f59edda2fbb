/* tpjb journal thermal: the journal's temperature in the rotating frame
 * (docs/theory/thermal_transient.md §8): the circumferential harmonic
 * n = 1 of the conduction in a solid cylinder of radius R, axially
 * uniform over the heated length, in the rotor's frame,
 *
 *   rho c dT1/dt = k (1/r d/dr (r dT1/dr) - T1 / r^2),
 *   k dT1/dr (R) = Q1 - H T1(R),   T1(0) = 0                    (TT9)
 *
 * T(r, phi_r) = T0 + Re(T1(r) e^{i phi_r}), T0 the lumped journal (the
 * n = 0 term, thermal_steps.c), Q1 the complex n = 1 coefficient of the
 * revolution-averaged film flux into the journal in the rotor frame
 * (W/m^2), H the revolution-averaged conductance of the film to the
 * journal surface (W/(m^2 K)). Finite volumes on nr equal radial cells
 * (TT10); the real and the imaginary part share one tridiagonal matrix.
 * No allocation after create. */
#ifndef TPJB_JOURNAL_THERMAL_H
#define TPJB_JOURNAL_THERMAL_H

#include "tpjb/bearing.h"
#include "tpjb/core.h"
#include "tpjb/transient.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct tpjb_journal_thermal tpjb_journal_thermal;

/* R (m), conductivity k (W/(m K)), rho c (J/(m^3 K)), nr >= 2 cells. */
int tpjb_journal_thermal_create(double R, double k, double rho_c, int nr,
                                tpjb_ctx *ctx, tpjb_journal_thermal **out);
void tpjb_journal_thermal_destroy(tpjb_journal_thermal **j);
int tpjb_journal_thermal_cells(const tpjb_journal_thermal *j);
/* Cell centres r_i (m), borrowed (nr). */
const double *tpjb_journal_thermal_radii(const tpjb_journal_thermal *j);

/* One backward-Euler step of size dt (s; INFINITY or <= 0: the steady
 * periodic solution, a single linear solve) from the state old (2 nr:
 * real parts then imaginary parts, K; NULL: zero) under the flux
 * harmonic Q1 = Q[0] + i Q[1] (W/m^2) and the conductance H >= 0, into
 * out (2 nr; may alias old). Returns TPJB_ERR_INPUT on bad values. */
int tpjb_journal_thermal_step(tpjb_journal_thermal *j, double dt,
                              const double *old, const double Q[2], double H,
                              double *out, tpjb_ctx *ctx);

/* The surface value T1(R) of a state (the half-cell extrapolation of the
 * boundary condition TT10c), complex into s[2]. */
void tpjb_journal_thermal_surface(const tpjb_journal_thermal *j,
                                  const double *y, const double Q[2],
                                  double H, double s[2]);

/* The harmonic balance of the last step (per radian of the cylinder and
 * per unit length, W/m, real and imaginary parts): what enters through
 * the surface R (Q1 - H T1(R)) = the storage sum rho c A_i (T_i - T_old,i)
 * / dt + the circumferential conduction k sum T_i dr / r_i (the n^2 / r^2
 * term). */
typedef struct {
  double in[2], stored[2], circ[2];
} tpjb_journal_thermal_balance;
const tpjb_journal_thermal_balance *
tpjb_journal_thermal_last_balance(const tpjb_journal_thermal *j);

/* ---- the rotating journal in the thermal transient (§8-§9) -----------
 * Each thermal step (the hook of tpjb_thermal_transient_params.extra_step)
 * runs a window of the mechanical transient (transient.h) on the bearing's
 * system at the step's static solution (its THD field frozen: viscosity
 * follows the temperatures) and at its bearing's speed (along a profile
 * the step's end speed), `revolutions` long from the end state of the
 * last window (shaft angle 0 at each window's start), samples the last
 * revolution at `phases` shaft angles, evaluates the film's flux into the
 * journal at each (tpjb_bearing_journal_flux), averages it in the rotor
 * frame and steps the n = 1 harmonic (TT9) over the step. With
 * film_capacity the film temperature is carried in time through the
 * window: each sample's energy solve is a BDF2 step (the first one of a
 * run backward Euler) of rho c_p h dT/dt from the film fields of the two
 * samples before it (§9). */
typedef struct {
  double revolutions;        /* window length, default 4 */
  int phases;                /* samples per revolution, default 16 */
  int cells;                 /* radial cells of TT10, default 40 */
  int film_capacity;         /* 1 (default): the film energy equation with
                                its time derivative rho c_p h dT/dt
                                (energy.md E8b), carried through every
                                window (and from one window to the next) by
                                BDF2 steps at the samples; 0: quasi-static
                                at each sample (the film's heat arrives at
                                once, thermal_transient.md §8); with
                                it the window is at least 3 revolutions */
  int film_substeps;         /* film steps per phase interval, default 2:
                                the film step is period / (phases
                                film_substeps), 11.25 deg of the shaft by
                                default (thermal_transient.md §9) */
  tpjb_transient_params tp;  /* the mechanical transient: its 1x force
                                (journal_unbalance, forces), tolerances */
} tpjb_journal_morton_params;

void tpjb_journal_morton_params_default(tpjb_journal_morton_params *p);

typedef struct {
  double Q1[2];      /* W/m^2, the rotor-frame n = 1 flux of the last window */
  double Q0, H;      /* W/m^2 mean flux, W/(m^2 K) conductance */
  double Q1_prev[2]; /* the same over the window's second-last revolution */
  double window_error; /* |Q1 - Q1_prev| / |Q1|: the window's periodicity */
  double vib[2];     /* m, the 1x forward vector in the rotor frame
                        (1/M) sum (z - mean z) e^{-i dir psi}, z = X + i Y */
  double orbit_amplitude; /* m, max |z - mean z| over the revolution */
  double T1[2];      /* K, the surface harmonic T1(R) of the step */
  double dT;         /* K, hot - cold across the journal, 2 |T1(R)| */
  double phase;      /* rad, the hot spot's rotor-frame angle from the high
                        spot (the 1x vector) in the rotation direction,
                        (-pi, pi]; negative: the hot spot lags */
  long windows, mech_steps, flux_solves;
  /* the film's heat balance over the window's last revolution (its
   * samples' mean, both halves, W; film_capacity 1): dissipation =
   * heat_out + heat_journal + heat_stored + closure at each sample */
  double film_dissipation, film_heat_out, film_heat_journal, film_heat_stored;
  double film_closure;  /* max |closure| over the window's samples, W */
} tpjb_journal_morton_state;

typedef struct tpjb_journal_morton tpjb_journal_morton;

/* b: a THD/TEHD bearing (borrowed); the conduction of tehd.journal's
 * material. n_extra = 2 cells (tpjb_journal_morton_n_state). */
int tpjb_journal_morton_create(tpjb_bearing *b, const tpjb_journal_morton_params *p,
                               tpjb_ctx *ctx, tpjb_journal_morton **out);
void tpjb_journal_morton_destroy(tpjb_journal_morton **m);
int tpjb_journal_morton_n_state(const tpjb_journal_morton *m);
/* The extra_step hook (user = the tpjb_journal_morton). */
int tpjb_journal_morton_step(void *user, tpjb_bearing *b, double t, double dt_eff,
                             const double *y_old, double *y_new, tpjb_ctx *ctx);
const tpjb_journal_morton_state *tpjb_journal_morton_last(const tpjb_journal_morton *m);
/* The next windows' mechanical transient (their 1x force, journal mass,
 * tolerances): a rotor case drives each bearing's window with the orbit
 * the rotor gives it at each thermal step (thermal_transient.md §12).
 * The window's warm start and the film's fields carry on. */
void tpjb_journal_morton_set_window(tpjb_journal_morton *m, const tpjb_transient_params *tp);
/* The windows' speed (rad/s, > 0; exit 2 otherwise): their period
 * 2 pi / speed, so their length (`revolutions` turns) and sampling
 * (`phases` a turn) follow it; the n = 1 state, the warm start and the
 * film's fields carry on (thermal_transient.md §9). Created at the
 * bearing's speed; tpjb_journal_morton_step sets it at each step to the
 * speed of the bearing it steps (the window's film turns at that speed:
 * along a profile the step's end, §4). No allocation. */
int tpjb_journal_morton_set_speed(tpjb_journal_morton *m, double speed, tpjb_ctx *ctx);
double tpjb_journal_morton_speed(const tpjb_journal_morton *m); /* rad/s */
/* The radial cells of TT10 (the state is 2 cells). */
int tpjb_journal_morton_cells(const tpjb_journal_morton *m);
/* The phase convention (thermal_transient.md §8). The high spot is the
 * rotor-fixed point that faces the thinnest film: for a synchronous
 * orbit the rotor-frame direction of the 1x displacement vector
 * V = (1/M) sum_m (z_m - mean z) e^{-i dir psi_m}, z = X + i Y.
 * tpjb_journal_rotor_vector_add adds z e^{-i dir psi} to acc (the mean is
 * removed by the sum over whole revolutions). The hot spot is the
 * maximum of Re(T1(R) e^{i phi_r}), at phi_r = -arg T1(R);
 * tpjb_journal_hot_spot_phase returns dir (-arg T1 - arg V) wrapped to
 * (-pi, pi]: the hot spot's angle from
 * the high spot in the rotation direction (negative: it lags, behind the
 * high spot); NAN when T1 or V is zero. */
void tpjb_journal_rotor_vector_add(const double z[2], int dir, double psi, double acc[2]);
double tpjb_journal_hot_spot_phase(const double T1[2], const double vib[2], int dir);
/* dT and phase of a state y (2 cells) with the last window's flux. */
void tpjb_journal_morton_measure(const tpjb_journal_morton *m, const double *y,
                                 double *dT, double *phase);
/* The frequency-domain estimate (§9): the steady periodic n = 1 solution
 * under the last window's flux and conductance (one linear solve, TT9
 * with d/dt = 0), its dT and phase. */
int tpjb_journal_morton_steady(tpjb_journal_morton *m, double *dT, double *phase,
                               tpjb_ctx *ctx);
/* What a window carries to the next (thermal_transient.md §12 "Segments
 * and resume"): the last window's end state (its warm start), the film's
 * fields of the last two samples and their step, the last state with
 * its counters. _save writes it to v when cap is enough and returns its
 * size (values; v NULL: the size only). _restore reads it back into m
 * (created on the same case, its next window then continues as m's
 * would have, bit for bit) and returns the values read; TPJB_ERR_INPUT
 * when they do not fit (the next window refuses a state of another
 * mesh). */
long tpjb_journal_morton_save(const tpjb_journal_morton *m, double *v, long cap);
long tpjb_journal_morton_restore(tpjb_journal_morton *m, const double *v, long n,
                                 tpjb_ctx *ctx);

#ifdef __cplusplus
}
#endif
#endif
