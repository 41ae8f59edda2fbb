/* tpjb io: the `transient:` section of a case and the files of `tpjb
 * transient` (docs/user/input.md "transient", docs/user/output.md
 * "Transient"): the section's parameters (src/input/schema_transient.c),
 * DIR/transient.h5 written as the run goes (src/output/transient_h5.c),
 * the summary's "transient" document and DIR/checkpoint
 * (src/output/transient_output.c). Units SI. The driver that runs a case
 * with them is tpjb_analysis_transient_run (tpjb/analysis.h). */
#ifndef TPJB_IO_TRANSIENT_H
#define TPJB_IO_TRANSIENT_H

#include "tpjb/io.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- the transient: section (src/input/schema_transient.c) -------------- */

#define TPJB_IO_TRANSIENT_MAX_SPEEDS 64  /* points of a speed profile */
#define TPJB_IO_TRANSIENT_MAX_FORCES 16

typedef enum {
  TPJB_TRANSIENT_INITIAL_EQUILIBRIUM = 0, /* the static solution at the
                                             first speed */
  TPJB_TRANSIENT_INITIAL_REST             /* journal at the bearing centre,
                                             pads untilted, at rest */
} tpjb_transient_initial;

typedef enum {
  TPJB_TRANSIENT_FORCE_HARMONIC = 0, /* F(t) = A cos(w t + phase) per axis */
  TPJB_TRANSIENT_FORCE_IMPULSE       /* F(t) = A sin(pi (t - t0) / width)
                                        for t0 <= t <= t0 + width, else 0 */
} tpjb_transient_force_kind;

/* One external force on the rotor (forces: [...]). */
typedef struct {
  tpjb_transient_force_kind kind;
  double at;            /* m along the rotor; NAN: not given (the journal
                           of a bearing case) */
  double amplitude[2];  /* N, X and Y */
  double frequency;     /* harmonic: rad/s, or with ratio the multiple of
                           the running speed */
  int ratio;            /* 1: frequency is a ratio ("0.5x") */
  double phase;         /* rad, harmonic */
  double time;          /* s, impulse start t0 */
  double width;         /* s, impulse duration (> 0) */
} tpjb_io_transient_force;

/* transient.thermal (src/input/schema_transient_thermal.c; docs/theory/
 * thermal_transient.md): true, or a mapping of the step control; 0 in a
 * field: the default of tpjb_thermal_transient_params. */
/* transient.thermal.rotating_journal (src/input/schema_transient_morton.c;
 * docs/theory/thermal_transient.md §8-§9): the journal's n = 1
 * temperature in the rotor frame under the 1x orbit of a journal
 * unbalance; 0 in a field: the default of tpjb_journal_morton_params. */
typedef struct {
  int on;                  /* 1: the mapping is given */
  double unbalance;        /* kg m on the journal (0) */
  double unbalance_phase;  /* rad (0) */
  double revolutions;      /* mechanical window per thermal step (4) */
  int phases;              /* samples per revolution (16) */
  int cells;               /* radial cells (40) */
  int morton_feedback;     /* a rotor case: 1 (default) the thermal bow
                              fed back into the rotor; 0 reported only */
  int film_capacity;       /* the film's heat capacity in the windows
                              (TT12): 1 true, -1 false, 0 not given (on) */
  int film_substeps;       /* film steps per phase interval (2) */
} tpjb_io_transient_rotating;

/* transient.thermal.sump (src/input/schema_transient_sump.c;
 * docs/theory/thermal_transient.md §13): the oil tank whose temperature
 * is the supply temperature. NAN in a temperature: its default. */
typedef struct {
  int on;                  /* 1: the mapping is given */
  double volume;           /* m^3 of oil (>= 0; required) */
  double cooler_UA;        /* W/K (0) */
  double coolant_temperature; /* K (NAN: the supply temperature) */
  double ambient_hA;       /* W/K (0) */
  double ambient_temperature; /* K (NAN: operating.ambient_temperature) */
  double pump_power;       /* W (0) */
  double initial_temperature; /* K (NAN: the supply temperature) */
} tpjb_io_transient_sump;

typedef struct {
  int on;                  /* 1: the thermal transient instead of the
                              mechanical one */
  double tol;              /* K, local error of a step (0.05) */
  double first_step;       /* s (0.05 s) */
  double max_step;         /* s (duration / 20) */
  double journal_length;   /* m, of the journal's lumped capacity rho c pi
                              R^2 l (the bearing length) */
  tpjb_io_transient_rotating rotating; /* the rotating journal */
  tpjb_io_transient_sump sump;         /* the oil tank */
  int checkpoint_given;    /* 1: transient.checkpoint_interval is the
                              section's (else the thermal run's default) */
} tpjb_io_transient_thermal;

typedef struct {
  int present;             /* 1: the case has a transient: section */
  int rotor_case;          /* 1: the case has a rotor: section */
  double duration;         /* s, > 0 (required) */
  double output_interval;  /* s, sampling of transient.h5; default
                              duration / 1000 */
  int n_speed;             /* 1: constant speed; >= 2: a piecewise-linear
                              profile through (speed_t[k], speed[k]),
                              speed_t ascending from 0, held after the
                              last point */
  double speed_t[TPJB_IO_TRANSIENT_MAX_SPEEDS];  /* s */
  double speed[TPJB_IO_TRANSIENT_MAX_SPEEDS];    /* rad/s */
  int speed_given;         /* 0: operating.speed of the case */
  double journal_mass;     /* kg; <= 0 (default): |W| / g */
  tpjb_transient_initial initial;
  double displacement[2];  /* m, perturbation of the journal X, Y */
  double velocity[2];      /* m/s */
  double perturbation_at;  /* m (rotor cases); NAN: not given */
  int n_forces;
  tpjb_io_transient_force forces[TPJB_IO_TRANSIENT_MAX_FORCES];
  int orbit_revolutions;   /* revolutions of the orbit's 1x window; 0
                              (default): 10, or as many whole revolutions
                              as the run holds when fewer */
  double checkpoint_interval; /* s; default min(duration, 0.1 s); rounded to
                              a whole number of output intervals (>= 1) */
  double rtol;             /* IDA's relative tolerance, default 1e-6 */
  double atol;             /* in units of each coordinate's scale; 0
                              (default): 1e-3 rtol (transient.h) */
  long max_steps;          /* IDA steps per output interval, default 20000 */
  int rotor_reduction;     /* rotor cases: 0 full, 1 (default) Craig-Bampton
                              (TPJB_TRANSIENT_FULL, _CRAIG_BAMPTON) */
  double reduction_cutoff; /* rad/s; 0 (default): 3 x the highest speed */
  tpjb_io_transient_thermal thermal; /* transient.thermal */
  int film_model;          /* TPJB_TRANSIENT_FILM_EXPANSION (default) or
                              _EXACT (transient.md T17) */
  double film_tol;         /* the expansion's tolerance; 0 (default):
                              rtol */
  int sample_films;        /* the output samples' films (transient.md T17
                              "Samples"): TPJB_TRANSIENT_FILM_EXPANSION or
                              _EXACT; default: film_model's */
  int pad_elasticity;      /* TPJB_TRANSIENT_PADS_FROZEN (default),
                              _QUASI_STATIC or _DYNAMIC (transient.md T18) */
  double pad_damping_ratio; /* the pads' modal damping ratio (dynamic;
                               default 0) */
} tpjb_io_transient;

void tpjb_io_transient_default(tpjb_io_transient *t);
/* Speed at time t (rad/s): the profile, linear between its points, held
 * before the first and after the last. */
/* 1 when the output samples come from the film expansion (transient.md
 * T17 "Samples"): film_model and sample_films (or its default) both the
 * expansion; the films that run may still be exact (JFO, a plant, elastic
 * pads), and with them the samples. */
int tpjb_io_transient_samples_expanded(const tpjb_io_transient *t);
double tpjb_io_transient_speed_at(const tpjb_io_transient *t, double tt);

/* Read a case (as tpjb_io_case_read: a file or a built-in name, --set
 * overrides) and its transient: section into *t (defaults when absent,
 * t->present 0). Every check of the section is located
 * ("FILE:LINE:COL: transient.KEY: ..."). */
int tpjb_io_case_read_transient(const char *source, const char *const *sets,
                                int n_sets, tpjb_case *c, tpjb_io_transient *t,
                                tpjb_ctx *ctx);
/* The same from text in memory. */
int tpjb_io_case_parse_transient(const char *text, size_t len,
                                 const char *display_name,
                                 const char *const *sets, int n_sets,
                                 tpjb_case *c, tpjb_io_transient *t,
                                 tpjb_ctx *ctx);

/* ---- samples and DIR/transient.h5 (src/output/transient_h5.c) ----------- */

#define TPJB_IO_TRANSIENT_MAX_BEARINGS 8
#define TPJB_IO_TRANSIENT_MAX_NODES 16

/* What the file holds: bearings by name (a bearing case: one, "journal")
 * with their pad counts, and response nodes (rotor cases) with their z. */
typedef struct {
  int n_bearings;
  char bearing[TPJB_IO_TRANSIENT_MAX_BEARINGS][32];
  int n_pads[TPJB_IO_TRANSIENT_MAX_BEARINGS];
  /* the grooves of each bearing's supply plant (docs/theory/supply.md §6;
   * 0: none, no supply datasets) */
  int n_grooves[TPJB_IO_TRANSIENT_MAX_BEARINGS];
  /* the samples' films (transient.md T17 "Samples"): 1 the expansion's,
   * 0 exact (each bearing group's attribute "samples") */
  int samples_expansion;
  int n_nodes;
  int node[TPJB_IO_TRANSIENT_MAX_NODES];       /* node index */
  double node_z[TPJB_IO_TRANSIENT_MAX_NODES];  /* m */
} tpjb_io_transient_layout;

/* A block of samples, row k = sample k, row-major: per-bearing values at
 * [k * n_bearings + b], per-pad values at [k * pads_total + offset of
 * bearing b + pad], node values at [k * n_nodes + j], per-groove values at
 * [k * grooves_total + offset of bearing b + groove]. Units SI. */
typedef struct {
  int n, cap, n_bearings, pads_total, n_nodes, grooves_total;
  double *time, *speed_rpm;             /* s, rpm */
  double *journal_x, *journal_y;        /* m */
  double *force_x, *force_y;            /* N, film force on the journal */
  double *h_min, *p_max;                /* m, Pa */
  double *tilt, *pitch, *pivot;         /* rad, rad, m */
  double *node_x, *node_y;              /* m */
  /* the supply plants' grooves (NULL when grooves_total is 0) */
  double *groove_pressure;              /* Pa */
  double *groove_feed, *groove_drain;   /* m^3/s: fresh feed, drain */
} tpjb_io_transient_block;

/* A block with room for cap samples of layout lay (allocated through
 * ctx); _free frees it. */
int tpjb_io_transient_block_init(tpjb_io_transient_block *b,
                                 const tpjb_io_transient_layout *lay, int cap,
                                 tpjb_ctx *ctx);
void tpjb_io_transient_block_free(tpjb_io_transient_block *b, tpjb_ctx *ctx);

/* DIR/transient.h5 being written. open: keep < 0 creates the file (an old
 * one is replaced); keep >= 0 opens the existing file and cuts every
 * dataset to its first keep samples (a resume: H5Dset_extent), failing
 * when it holds fewer or another layout. Layout (time along the first,
 * extendible dimension): /time (s), /speed_rpm, /nodes/<i>/x, y (m,
 * attribute z_m), /bearings/<name>/journal_x, journal_y (m), force_x,
 * force_y (N), h_min (m), p_max (Pa), pads/tilt, pads/pitch (rad),
 * pads/pivot (m) (time x pads), with a supply plant (lay n_grooves)
 * supply/groove_pressure (Pa), supply/feed_flow, supply/drain_flow
 * (m^3/s) (time x grooves); attribute "units" on every dataset.
 * append writes the block's samples after those in the file, flush
 * makes them durable (H5Fflush). TPJB_ERR_IO when built without HDF5 or
 * the file cannot be written. */
typedef struct tpjb_io_transient_h5 tpjb_io_transient_h5;
int tpjb_io_transient_h5_open(const char *dir,
                              const tpjb_io_transient_layout *lay, long keep,
                              tpjb_io_transient_h5 **out, tpjb_ctx *ctx);
int tpjb_io_transient_h5_append(tpjb_io_transient_h5 *h,
                                const tpjb_io_transient_block *b,
                                tpjb_ctx *ctx);
int tpjb_io_transient_h5_flush(tpjb_io_transient_h5 *h, tpjb_ctx *ctx);
/* Read n values from sample k0 of the one-dimensional dataset `name`
 * ("time", "bearings/journal/journal_x", ...) into out. */
int tpjb_io_transient_h5_read(tpjb_io_transient_h5 *h, const char *name,
                              long k0, long n, double *out, tpjb_ctx *ctx);
/* Samples in the file. */
long tpjb_io_transient_h5_samples(const tpjb_io_transient_h5 *h);
/* Closes (flushing); NULL accepted; clears the pointer. */
int tpjb_io_transient_h5_close(tpjb_io_transient_h5 **h, tpjb_ctx *ctx);

/* A one- or two-dimensional dataset of DIR/transient.h5 read whole
 * (malloc'd into *out, free() it): *rows samples of *cols values. */
int tpjb_io_transient_h5_load(const char *dir, const char *name, double **out,
                              long *rows, long *cols, tpjb_ctx *ctx);

/* The transient's plots from DIR/transient.h5 into DIR/plots/
 * (src/plot/transient_plot.c; docs/user/output.md): transient_orbit (the
 * journal's orbit), transient_traces (journal X, Y, film force, h_min
 * against time), transient_pads (each pad's tilt against time). formats:
 * TPJB_PLOT_* (0: both). TPJB_ERR_IO without PLplot or HDF5. */
int tpjb_io_write_transient_plots(const char *dir, unsigned formats,
                                  tpjb_ctx *ctx);
/* The same for the layout lay (NULL: a bearing case's, one bearing
 * "journal"): per bearing B transient_traces_B and transient_pads_B, per
 * response node N transient_orbit_node_N (a bearing case: the three names
 * above); when the speed varies, transient_waterfall (the spectrum of the
 * first response node's X, or the journal's, in windows against the
 * speed). */
int tpjb_io_write_transient_plots_layout(const char *dir,
                                         const tpjb_io_transient_layout *lay,
                                         unsigned formats, tpjb_ctx *ctx);

/* ---- checkpoint and summary (src/output/transient_output.c) ------------- */

#define TPJB_IO_TRANSIENT_MAX_STATE 256
/* the plants' states of TPJB_IO_TRANSIENT_MAX_BEARINGS bearings of up to
 * 16 grooves (supply.h TPJB_SUPPLY_MAX_STATE each) */
#define TPJB_IO_TRANSIENT_MAX_PLANT (TPJB_IO_TRANSIENT_MAX_BEARINGS * 33)
/* the pads' modal states: q and u of 10 modes per pad, 16 pads a bearing */
#define TPJB_IO_TRANSIENT_MAX_PAD_STATES (TPJB_IO_TRANSIENT_MAX_BEARINGS * 16 * 20)

/* The state of a run at a segment boundary (DIR/checkpoint, JSON, the
 * doubles written to round-trip exactly). */
typedef struct {
  char case_hash[17];   /* hex of the 64-bit hash of the case and section */
  double t;             /* s */
  long samples;         /* samples in transient.h5 up to and including t */
  int n;                /* state size (x and v, n each) */
  double x[TPJB_IO_TRANSIENT_MAX_STATE], v[TPJB_IO_TRANSIENT_MAX_STATE];
  long steps, rejected, residuals, jacobians, factorizations;
  long jacobians_reused; /* Jacobian requests answered with kept film
                            derivatives (transient.h jacobians_reused) */
  /* the film expansion's counters (transient.h film_expanded,
   * film_refreshes, film_checks) and its largest measured error over
   * film_tol (the largest of the segments'; 0: none measured) */
  long film_expanded, film_refreshes, film_checks;
  double film_error;
  double wall;          /* s, wall time of the segments so far */
  /* JFO fill-fraction histories (reynolds.md J7; tpjb_pad_history): n_hist
   * pads (0: none), pad i committed at hist_t[i] on hist_cells[i] cells,
   * its theta_old then rho_h_old in hist (2 sum hist_cells doubles,
   * heap, hist_cap of them; the owner frees it; read keeps the buffer) */
  int n_hist;
  int hist_cells[TPJB_MAX_PADS];
  double hist_t[TPJB_MAX_PADS];
  double *hist;
  long hist_cap;
  /* the supply plants' states at t (docs/theory/supply.md §6;
   * tpjb_transient_plant_states): n_plant values (0: none) */
  int n_plant;
  double plant[TPJB_IO_TRANSIENT_MAX_PLANT];
  /* the TEHD pads' modal states at t (transient.md T18;
   * tpjb_transient_pad_states): n_pad_states values (0: none) */
  int n_pad_states;
  double pad_states[TPJB_IO_TRANSIENT_MAX_PAD_STATES];
} tpjb_io_transient_checkpoint;

/* DIR/checkpoint whole or not at all (temporary name, rename). */
int tpjb_io_transient_checkpoint_write(const char *dir,
                                       const tpjb_io_transient_checkpoint *k,
                                       tpjb_ctx *ctx);
/* Read DIR/checkpoint: TPJB_ERR_INPUT when missing or malformed. */
int tpjb_io_transient_checkpoint_read(const char *dir,
                                      tpjb_io_transient_checkpoint *k,
                                      tpjb_ctx *ctx);
/* A 64-bit FNV-1a hash of n bytes, continuing from h (start:
 * TPJB_IO_HASH_START). */
#define TPJB_IO_HASH_START 14695981039346656037ull
unsigned long long tpjb_io_hash(unsigned long long h, const void *data,
                                size_t n);

/* The state at one time, for the summary's "final" (keys of tpjb run's
 * summary where they apply). */
typedef struct {
  double t, speed;               /* s, rad/s */
  double journal[2];             /* m */
  double velocity[2];            /* m/s */
  double eccentricity_ratio;     /* e / C_b (tilting pads), e / C (fixed) */
  double attitude_angle;         /* rad, from the load to the journal,
                                    positive in the rotation direction */
  double force[2];               /* N, film force on the journal */
  double h_min, p_max;           /* m, Pa */
  int n_pads;
  double pivot_angle[TPJB_MAX_PADS];                 /* rad */
  double tilt[TPJB_MAX_PADS], pitch[TPJB_MAX_PADS];  /* rad */
  double pivot[TPJB_MAX_PADS];                       /* m */
  double pad_force[TPJB_MAX_PADS][2];                /* N */
  double pad_h_min[TPJB_MAX_PADS], pad_p_max[TPJB_MAX_PADS];
  /* the supply plant at t (docs/theory/supply.md §6; n = 0: none) */
  tpjb_supply_plant_state supply;
} tpjb_io_transient_state;

/* The 1x orbit of a node over the window (the keys of tpjb rotor's
 * unbalance_response entries, plus peak-to-peak). */
typedef struct {
  char name[32];                 /* "journal" for a bearing case */
  int node;                      /* 0 for a bearing case's journal */
  double z;                      /* m */
  double speed;                  /* rad/s, of the window */
  double window[2];              /* s, first and last sample time */
  int samples, revolutions;
  tpjb_orbit orbit;              /* from the complex amplitudes */
  double resp[4];                /* Re X, Im X, Re Y, Im Y (m) */
  double peak_to_peak[2];        /* m, X and Y over the window */
  double resolution;             /* m, the positions' absolute tolerance:
                                    an amplitude below it is noise, its
                                    phases and whirl unknown (null); 0:
                                    not known */
} tpjb_io_transient_orbit;

/* ---- the thermal transient (transient.thermal; src/output/
 * transient_thermal_output.c, docs/user/output.md "Thermal transient") --- */

/* The oil tank's series (transient.thermal.sump; src/output/
 * transient_sump_output.c, thermal_transient.md §13): one row per row of
 * the thermal series; K, W. In transient.h5 under /sump/. */
typedef struct tpjb_io_transient_sump_series {
  long n, cap;
  double *T_tank, *T_supply, *heat_in, *heat_cooler, *heat_ambient, *stored;
  double *solves; /* the step's bearing solves (the tank's iteration) */
} tpjb_io_transient_sump_series;
#define TPJB_IO_SUMP_COLUMNS 7
/* Its column k (0 .. TPJB_IO_SUMP_COLUMNS - 1, in the order above). */
double **tpjb_io_transient_sump_column(tpjb_io_transient_sump_series *s, int k);
/* Room for one more row; _free frees the columns. */
int tpjb_io_transient_sump_series_grow(tpjb_io_transient_sump_series *s, tpjb_ctx *ctx);
void tpjb_io_transient_sump_series_free(tpjb_io_transient_sump_series *s);

/* The summary's transient.thermal.sump: the tank's constants, its state
 * and heat flows at the end, the heats over the run (J, the trapezoidal
 * rule over the rows), the bearing solves of the tank's iteration; all
 * but the constants from the series (tpjb_io_transient_sump_doc_of). */
typedef struct tpjb_io_transient_sump_doc {
  double capacity, UA, T_coolant, hA, T_ambient, pump_power, T_initial;
  double T_tank, T_supply, heat_in, heat_cooler, heat_ambient, stored; /* end */
  double energy_in, energy_cooler, energy_ambient; /* J */
  long solves;
} tpjb_io_transient_sump_doc;
void tpjb_io_transient_sump_doc_of(tpjb_io_transient_sump_doc *d,
                                   const tpjb_io_transient_sump_series *s,
                                   const double *time);

/* Its series, one row per accepted step (row 0: the cold start), per-pad
 * values at [k * n_pads + pad]. Units SI (K, W, m, s). */
typedef struct tpjb_io_transient_thermal_series {
  long n, cap;
  int n_pads;
  double *time, *dt, *speed_rpm, *error;
  double *journal_x, *journal_y, *h_min, *p_max, *clearance_change;
  double *T_journal, *T_max;
  double *dissipation, *heat_oil, *heat_pads, *heat_journal, *heat_sump;
  double *stored_pads, *stored_journal, *journal_loss;
  double *pad_T_max, *pad_T_sensor, *pad_T_body, *pad_stored;
  /* the rotating journal (rotating 1): hot - cold difference (K), the hot
   * spot's angle from the high spot (rad), the window's periodicity */
  int rotating;
  double *journal_dT, *journal_phase, *window_error;
  /* a rotor case (thermal_transient.md §11): the bearing's name in
   * transient.h5 (empty: "journal") and the next bearing's series (NULL:
   * none; the same rows, /time and /speed_rpm written from the first) */
  char name[32];
  const struct tpjb_io_transient_thermal_series *next;
  /* time x 2, the rotor frame (thermal_transient.md §8): the window's 1x
   * vector V (m, Re and Im: the high spot at arg V) and the hot spot's
   * vector dT e^{-i arg T1(R)} (K) */
  double *orbit_1x, *hot_spot;
  /* the oil tank's (the first bearing's series holds it; NULL: none;
   * the checkpoint's reader fills it) */
  tpjb_io_transient_sump_series *sump;
  /* a rotor case's rotating journal (borrowed, owned by the run; NULL:
   * none): time x 2, the bow's equivalent unbalance (kg m, rad); on the
   * first bearing's series, time x n_response the rotor's 1x major
   * semi-axis (m) at response_at (m) */
  const double *bow_unbalance;
  int n_response;
  const double *response_1x, *response_at;
} tpjb_io_transient_thermal_series;

/* Room for one more row (grows by doubling); _free frees it. */
int tpjb_io_transient_thermal_series_grow(tpjb_io_transient_thermal_series *s,
                                          tpjb_ctx *ctx);
void tpjb_io_transient_thermal_series_free(tpjb_io_transient_thermal_series *s);
/* DIR/transient.h5 whole (temporary name, renamed): /time, /speed_rpm,
 * /bearings/journal/{journal_x, journal_y, h_min, p_max} (the mechanical
 * run's names) and /bearings/journal/thermal/{dt, error, T_journal,
 * T_max, clearance_change, dissipation, heat_oil, heat_pads,
 * heat_journal, heat_sump, stored_pads, stored_journal, journal_loss},
 * /bearings/journal/thermal/pads/{T_max, T_sensor, T_body_max, stored}
 * (time x pads); attribute "units" on each. TPJB_ERR_IO without HDF5. */
int tpjb_io_write_transient_thermal_h5(const char *dir,
                                       const tpjb_io_transient_thermal_series *s,
                                       tpjb_ctx *ctx);

/* The most bearings of a rotor case's checkpoint (TPJB_THERMAL_SET_MAX). */
#define TPJB_IO_THERMAL_PARTS 8
/* The thermal transient's DIR/checkpoint (src/output/
 * transient_thermal_checkpoint.c; docs/user/output.md "Thermal
 * transient"): the BDF2 stepping's state at a segment's end and the
 * series so far, text with every double a C99 hex float (read back to
 * the same bits), written whole (temporary name, rename). */
typedef struct {
  char case_hash[17];          /* hex of the case and section's hash */
  double t, dt, h1, h2;        /* s: the state's time, the next step, the
                                  last two steps */
  int n_hist;                  /* states behind y_n (0..2); -1: the cold
                                  start (no stepping state, ny 0) */
  long ny;                     /* the state's size */
  double *y;                   /* 3 ny: y_{n-2}, y_{n-1}, y_n (malloc'd;
                                  the reader reallocates; the owner
                                  frees) */
  long steps, rejected, static_iterations;
  double dt_min, dt_max;       /* s */
  long windows, mech_steps;    /* the rotating journal's so far */
  double balance;              /* W, the summary's balance so far */
  /* a rotor case's bearings (thermal_transient.md §11): n_parts of them
   * (0: a bearing case's one), bearing i's share of y part_ny[i] (in
   * order) and its summary balance part_balance[i] (W); the series are
   * then the chain s, s->next, ... of n_parts, each written whole */
  int n_parts;
  long part_ny[TPJB_IO_THERMAL_PARTS];
  double part_balance[TPJB_IO_THERMAL_PARTS];
  /* format 2: a rotor case's Morton loop in time (thermal_transient.md
   * §12), the record `morton WIDTH ROWS N`: loop_width values a row for
   * the series' rows (loop_series, row-major) and n_loop values of the
   * loop's state between steps (loop; 0 at the cold start). A bearing
   * case's rotating journal (§9 "Segments and resume") writes the same
   * record of width 0 (its series are the series' own columns), loop its
   * window's state (tpjb_journal_morton_save). has_loop 1: written; the
   * reader keeps has_loop, loop_width and loop_optional (the caller's)
   * and refuses a checkpoint of another width, and one without the
   * record unless loop_optional (a bearing case's checkpoint written
   * before the record: has_loop 0 on return, n_loop 0). Both arrays
   * malloc'd (the reader reallocates; the owner frees; loop_series may
   * stay NULL at width 0). */
  int has_loop, loop_width, loop_optional;
  long n_loop;
  double *loop, *loop_series;
} tpjb_io_transient_thermal_checkpoint;

/* Write k and the series' rows (its n; with k->n_parts > 0 every
 * series of the chain s); read them back into k and s (each series of
 * the chain grown, its n_pads and rotating set by the caller and checked
 * against the file's, as the number of series). TPJB_ERR_INPUT when missing or malformed, TPJB_ERR_IO when
 * it cannot be written. */
int tpjb_io_transient_thermal_checkpoint_write(
    const char *dir, const tpjb_io_transient_thermal_checkpoint *k,
    const tpjb_io_transient_thermal_series *s, tpjb_ctx *ctx);
int tpjb_io_transient_thermal_checkpoint_read(const char *dir,
                                              tpjb_io_transient_thermal_checkpoint *k,
                                              tpjb_io_transient_thermal_series *s,
                                              tpjb_ctx *ctx);

/* The summary's transient.thermal. */
typedef struct {
  long steps, rejected, static_iterations;
  double dt_min, dt_max;            /* s */
  double tol;                       /* K */
  double journal_capacity;          /* J/K */
  double pad_capacity;              /* J/K, one pad body (TEHD) */
  double settle_time;               /* s: from it on T_max stays within
                                       0.1 K of its last value */
  double balance;                   /* max |dissipation - oil - pads -
                                       journal - closure| and |pads - sump -
                                       stored| over the run, W */
  double T_journal, T_max;          /* K, at the end */
  double h_min, clearance_change;   /* m */
  double dissipation, heat_oil, heat_pads, heat_journal, heat_sump; /* W */
  double stored_pads, stored_journal;                               /* W */
  double energy_pads, energy_journal; /* J stored above the supply
                                         temperature at the end */
  int n_pads;
  double pad_T_max[TPJB_MAX_PADS], pad_T_sensor[TPJB_MAX_PADS];
  double pad_T_body[TPJB_MAX_PADS]; /* K */
  /* the rotating journal (rotating 1), at the end: the summary's
   * transient.journal_temperature_difference [{bearing, dT_C, phase_deg}]
   * and its frequency-domain estimate (thermal_transient.md §9) */
  int rotating;
  double journal_dT, journal_phase;       /* K, rad */
  double journal_dT_fd, journal_phase_fd; /* K, rad */
  double orbit_amplitude, window_error;   /* m, 1 */
  long windows, mech_steps;
} tpjb_io_transient_thermal_doc;

/* transient.morton: the Morton loop closed in time on a rotor case
 * (docs/theory/morton.md M10-M12; src/analysis/morton_loop.c): the
 * verdict from the fitted growth of the synchronous temperature vector
 * T~ of the bearing with the largest dT over the run's last part. */
#define TPJB_IO_MORTON_STABLE 0
#define TPJB_IO_MORTON_UNSTABLE 1
#define TPJB_IO_MORTON_UNDECIDED 2
typedef struct {
  int on;                      /* 1: a rotor case's rotating journals */
  int verdict;                 /* TPJB_IO_MORTON_* */
  char reason[200];            /* why (undecided), or how it was decided */
  int bearing;                 /* the fitted bearing (0-based, the set's) */
  double growth_rate;          /* 1/s, Re s of the derivative's fit */
  double growth_rate_error;    /* 1/s, its standard error */
  double phase_drift;          /* rad/s, Im s: the vector's turning rate */
  double fit_from, fit_to;     /* s */
  long fit_points;             /* derivatives fitted */
  double change;               /* |T~(end) - T~(from)| / |T~(end)| */
  int feedback;                /* the bow fed back (1) */
  double alpha;                /* 1/K */
  double plane;                /* m, the equivalent unbalance's plane */
  int n_bearings;
  double time_constant[8];     /* s, each journal's n = 1 time constant */
  double bow[8], bow_phase[8]; /* kg m, rad at the end */
  int n_response;
  double response_at[16];      /* m */
  double response[16];         /* m, 1x major semi-axis at the end */
} tpjb_io_transient_morton;

/* What `tpjb transient` reports (all borrowed). */
typedef struct {
  const tpjb_case *c;
  const tpjb_io_transient *t;
  double simulated, wall;        /* s */
  long steps, rejected, residuals, jacobians, factorizations, samples;
  long jacobians_reused;
  long film_expanded, film_refreshes, film_checks; /* T17 (checkpoint's) */
  double film_error;             /* T17: over film_tol; 0: none measured */
  double film_tol;               /* T17: the tolerance in use */
  long segments;                 /* integrated by this process */
  int resumed;                   /* 1: continued from a checkpoint */
  int stopped;                   /* 1: stopped (interrupt) before the end */
  double journal_mass;           /* kg */
  const tpjb_io_transient_state *final;
  const tpjb_io_transient_layout *lay; /* what transient.h5 holds */
  /* rotor cases: each BEARING support's state at the end (final NULL) */
  int n_finals;
  const tpjb_io_transient_state *finals;
  const char (*final_names)[32];
  int n_orbits;
  const tpjb_io_transient_orbit *orbits;
  /* rotor cases (rotor 1): the model's reduction and its error (T12) */
  int rotor, reduced, n_full, n_reduced, n_modes, n_compared;
  double cutoff;                 /* rad/s */
  double reduction_error;        /* max relative eigenvalue error */
  double reduction_freq_error;   /* of the damped frequencies */
  /* the thermal transient (transient.thermal): its results; NULL else */
  const tpjb_io_transient_thermal_doc *thermal;
  /* a rotor case's thermal transient (thermal_transient.md §11): each
   * BEARING support's (names final_names; thermal NULL) */
  int n_thermals;
  const tpjb_io_transient_thermal_doc *thermals;
  /* the oil tank of a thermal transient (transient.thermal.sump); NULL:
   * none */
  const tpjb_io_transient_sump_doc *sump;
  /* a rotor case's rotating journals: the loop's verdict (NULL: none) */
  const tpjb_io_transient_morton *morton;
} tpjb_io_transient_doc;

/* The summary document with the key "transient" (malloc'd JSON text). */
char *tpjb_io_transient_json(const tpjb_io_transient_doc *d, tpjb_ctx *ctx);
/* A short table for the terminal. */
void tpjb_io_transient_print(FILE *out, const tpjb_io_transient_doc *d);
/* DIR/summary.json whole or not at all. */
int tpjb_io_write_transient_summary(const char *dir,
                                    const tpjb_io_transient_doc *d,
                                    tpjb_ctx *ctx);

#ifdef __cplusplus
}
#endif
#endif
