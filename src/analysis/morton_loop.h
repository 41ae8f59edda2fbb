/* tpjb analysis, private: the Morton loop closed in time on a rotor case
 * (docs/theory/thermal_transient.md §12, docs/theory/morton.md M10-M12).
 * At each thermal step (the extra_step hook of tpjb_thermal_set_run):
 * the rotor's synchronous response to its unbalance and to the thermal
 * bow of every Morton bearing's journal (M2-M4, from the step's effective
 * old n = 1 state), on the bearings' synchronous coefficients at the
 * step's state; each bearing's window of its mechanical transient driven
 * by the 1x force that gives it its relative orbit (M5's drive); the
 * journal's n = 1 state stepped (TT9). The verdict of the run (M12) from
 * the fitted growth of the journal's synchronous temperature vector. */
#ifndef TPJB_ANALYSIS_MORTON_LOOP_H
#define TPJB_ANALYSIS_MORTON_LOOP_H

#include "tpjb/io.h"
#include "tpjb/io_transient.h"
#include "tpjb/journal_thermal.h"
#include "tpjb/rotor.h"

#define TPJB_MORTON_LOOP_MAXB 8

typedef struct tpjb__morton_loop tpjb__morton_loop;

/* What a step leaves (at its new state), per Morton bearing b. */
typedef struct {
  double T[TPJB_MORTON_LOOP_MAXB][2];   /* K, the fixed-form T~ of T1(R)
                                           (conj for rotation +1, M5) */
  double dT[TPJB_MORTON_LOOP_MAXB];     /* K, 2 |T1(R)| */
  double phase[TPJB_MORTON_LOOP_MAXB];  /* rad, hot spot from high spot */
  double bow[TPJB_MORTON_LOOP_MAXB];    /* kg m, the bow's equivalent
                                           unbalance at the plane */
  double bow_phase[TPJB_MORTON_LOOP_MAXB]; /* rad (R24's angle) */
  double orbit[TPJB_MORTON_LOOP_MAXB][2];  /* m, the prescribed relative
                                              forward vector (X + i d Y)/2 */
  int n_resp;
  double resp[TPJB_IO_ROTOR_MAX_RESPONSE]; /* m, 1x major semi-axis */
} tpjb__morton_loop_out;

/* r: the rotor (borrowed, its bearings the thermal set's); sup: the nb
 * Morton bearings' support indices (in the set's order); mo: alpha, plane
 * and the window's revolutions/phases/cells (analysis.morton); ro: the
 * rotating_journal keys (their window fields override mo's); feedback 0:
 * the bow is reported but not fed back; resp_at: n_resp nodes (m). */
int tpjb__morton_loop_create(tpjb_rotor *r, int nb, const int *sup, const tpjb_io_morton *mo,
                             const tpjb_io_transient_rotating *ro, int feedback, int n_resp,
                             const double *resp_at, tpjb_ctx *ctx, tpjb__morton_loop **out);
void tpjb__morton_loop_destroy(tpjb__morton_loop **l);
int tpjb__morton_loop_n_state(const tpjb__morton_loop *l);
/* The extra_step hook (user = the loop; b unused: the loop's rotor). */
int tpjb__morton_loop_step(void *user, tpjb_bearing *b, double t, double dt_eff,
                           const double *y_old, double *y_new, tpjb_ctx *ctx);
const tpjb__morton_loop_out *tpjb__morton_loop_last(const tpjb__morton_loop *l);
/* Bearing b's window state (window_error, orbit_amplitude, vib, windows). */
const tpjb_journal_morton_state *tpjb__morton_loop_window(const tpjb__morton_loop *l, int b);
/* Bearing b's steady n = 1 state under its last window's flux (TT9 with
 * d/dt = 0, tpjb_journal_morton_steady): dT (K) and phase (rad). */
int tpjb__morton_loop_steady(tpjb__morton_loop *l, int b, double *dT, double *phase,
                             tpjb_ctx *ctx);
double tpjb__morton_loop_plane(const tpjb__morton_loop *l); /* m */

/* The loop's state between thermal steps, for the checkpoint
 * (thermal_transient.md §12 "Segments and resume"): the windows' journal
 * masses, each bearing's window state (tpjb_journal_morton_save: its warm
 * start, the film's fields, its counters) and the last step's outputs.
 * The n = 1 states and the bow's old state are the stepped y's, not
 * here. _save: the size (values) and, when cap is enough, v; _restore:
 * into a loop created with the same arguments (on a new rotor), whose
 * next step is then the saved loop's, bit for bit; TPJB_ERR_INPUT when v
 * does not fit. */
long tpjb__morton_loop_save(const tpjb__morton_loop *l, double *v, long cap);
int tpjb__morton_loop_restore(tpjb__morton_loop *l, const double *v, long n, tpjb_ctx *ctx);

/* The n = 1 time constant of the journal (s): R^2 / (l^2 a), l the first
 * root of l J1'(l) + Bi J1(l) = 0, Bi = H R / k (TT9's slowest mode). */
double tpjb__morton_time_constant(double R, double k, double rho_c, double H);

/* The verdict (M12) from the series t[k], z[k] = T~ (complex, 2 per row)
 * of n rows: the derivative's growth fitted over t >= (1 - frac) t_end. */
void tpjb__morton_verdict(long n, const double *t, const double *z, double frac,
                          tpjb_io_transient_morton *v);

/* The verdict along a speed profile (rpm[k] the speed of row k; NULL: at
 * one speed). The speed constant over the rows of the last part (frac):
 * tpjb__morton_verdict. Otherwise the last plateau (the rows at the final
 * speed) whole when it lasts at least min_plateau (s: the journal's n = 1
 * time constant), its reason prefixed with the plateau; shorter: undecided
 * with that reason (morton.md M12). */
void tpjb__morton_verdict_profile(long n, const double *t, const double *z,
                                  const double *rpm, double frac, double min_plateau,
                                  tpjb_io_transient_morton *v);

#endif
