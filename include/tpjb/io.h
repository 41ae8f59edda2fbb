/* tpjb io: reading cases (YAML + units), built-in cases, writing results.
 * docs/user/. The umbrella header of the layers that open files or parse
 * text (docs/dev/code.md "Layers"): src/input (case reading, units,
 * built-in cases), src/output (the writers, the results folder) and
 * src/plot (figures, report); each section below names the folder that
 * implements it. The drivers above (tpjb/analysis.h) and the sweep
 * (tpjb/sweep.h: its plan's section, its records) also read and write.
 *
 * Input errors are recorded in the context as TPJB_ERR_INPUT with the
 * message "FILE:LINE:COL: key.path: what was expected, got what";
 * --set overrides report "--set KEY=VALUE: key.path: ...". */
#ifndef TPJB_IO_H
#define TPJB_IO_H

#include <stdio.h>

#include "tpjb/bearing.h"
#include "tpjb/core.h"
#include "tpjb/dyncoef.h"
#include "tpjb/rotor.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Input (src/input) --------------------------------------------------- */

/* Read a case. `source` is a file path or the name of a built-in case
 * (tried first when no file of that name exists). `sets` are n_sets
 * "key.path=value" overrides applied with the same parsing and checks.
 * The result is fully checked (tpjb_case_check). */
int tpjb_io_case_read(const char *source, const char *const *sets, int n_sets,
                      tpjb_case *out, tpjb_ctx *ctx);

/* Same from text in memory; `display_name` is used in messages. */
int tpjb_io_case_parse(const char *text, size_t len, const char *display_name,
                       const char *const *sets, int n_sets, tpjb_case *out,
                       tpjb_ctx *ctx);

/* Built-in cases: count, name, one-line description, YAML text. */
int tpjb_io_builtin_count(void);
const char *tpjb_io_builtin_name(int i);
const char *tpjb_io_builtin_description(int i);
const char *tpjb_io_builtin_text(const char *name); /* NULL when unknown */
#define TPJB_IO_DEFAULT_CASE "dtu-two-pad"

/* Unit conversion of one value: "56 mm" (or a bare number, already SI)
 * to the SI unit of `kind`; see docs/user/input.md for the kinds. */
typedef enum {
  TPJB_QTY_NONE = 0,   /* dimensionless */
  TPJB_QTY_LENGTH,     /* m */
  TPJB_QTY_ANGLE,      /* rad; deg, degree, rad */
  TPJB_QTY_SPEED,      /* rad/s; Hz and rps are rev/s, rpm rev/min */
  TPJB_QTY_TEMPERATURE,/* K; degC, degF, K */
  TPJB_QTY_TEMPERATURE_DIFFERENCE, /* K */
  TPJB_QTY_FORCE,      /* N */
  TPJB_QTY_PRESSURE,   /* Pa */
  TPJB_QTY_MASS,       /* kg */
  TPJB_QTY_DENSITY,    /* kg/m^3 */
  TPJB_QTY_DYNAMIC_VISCOSITY,   /* Pa s */
  TPJB_QTY_KINEMATIC_VISCOSITY, /* m^2/s; cSt */
  TPJB_QTY_STIFFNESS,  /* N/m */
  TPJB_QTY_FLOW,       /* m^3/s */
  TPJB_QTY_SPECIFIC_HEAT, /* J/(kg K) */
  TPJB_QTY_CONDUCTIVITY,  /* W/(m K) */
  TPJB_QTY_INVERSE_TEMPERATURE, /* 1/K */
  TPJB_QTY_INVERSE_PRESSURE,    /* 1/Pa */
  TPJB_QTY_MODULUS,    /* Pa */
  TPJB_QTY_HEAT_TRANSFER, /* W/(m^2 K) */
  TPJB_QTY_INERTIA,    /* kg m^2 */
  TPJB_QTY_COUNT
} tpjb_quantity;

typedef struct tpjb_units tpjb_units;
int tpjb_units_create(tpjb_ctx *ctx, tpjb_units **out);
void tpjb_units_destroy(tpjb_units **u);
/* Convert text to SI. On error returns TPJB_ERR_INPUT with a message
 * (without location) such as "expected a length, got unit 'kg'". */
int tpjb_units_convert(tpjb_units *u, const char *text, tpjb_quantity kind,
                       double *si, tpjb_ctx *ctx);

/* ---- Output (src/output) ------------------------------------------------ */

/* Write `size` bytes to `path` whole or not at all (temporary name in the
 * same folder, fsync, rename). */
int tpjb_io_write_atomic(const char *path, const char *data, size_t size,
                         tpjb_ctx *ctx);

/* A results folder being written (files.c; docs/user/cli.md "Results
 * folder"). One writer at a time: an exclusive lock (flock) on
 * DIR/.tpjb.lock, held until released or the process ends. DIR is created
 * when missing (its parent must exist). When another process holds it:
 * wait == 0 returns TPJB_ERR_IO with *busy = 1 (busy may be NULL) and a
 * message naming the holder (pid, command); wait != 0 blocks until it is
 * released. `what` names this holder ("tpjb sweep"). Other failures are
 * TPJB_ERR_IO (the folder cannot be created or written). */
typedef struct tpjb_io_folder tpjb_io_folder;
int tpjb_io_folder_hold(const char *dir, const char *what, int wait, int *busy,
                        tpjb_io_folder **out, tpjb_ctx *ctx);
void tpjb_io_folder_release(tpjb_io_folder **f);
/* Remove from the held folder every file tpjb writes (summary.json first;
 * the list in docs/user/cli.md), so that it holds the next result only;
 * files tpjb does not write are left alone, and a folder tpjb had not
 * written before (no .tpjb.lock, summary.json or sweep_plan.json) is left
 * as it is. *removed (may be NULL): the count. TPJB_ERR_IO when one cannot
 * be removed. */
int tpjb_io_folder_clean(const tpjb_io_folder *f, int *removed, tpjb_ctx *ctx);

/* The summary document (docs/user/cli.md) as JSON text (malloc'd, caller
 * frees with free()). */
char *tpjb_io_summary_json(const tpjb_case *c, const tpjb_bearing_result *r,
                           tpjb_ctx *ctx);

/* Human summary table. */
void tpjb_io_summary_print(FILE *out, const tpjb_case *c,
                           const tpjb_bearing_result *r);

/* Results folder: summary.json and pad<N>.csv (theta_deg, z_m, h_m, p_Pa)
 * for every pad. Creates dir when missing. */
int tpjb_io_write_results(const char *dir, const tpjb_case *c,
                          const tpjb_bearing *b, const tpjb_bearing_result *r,
                          tpjb_ctx *ctx);

/* ---- Dynamic coefficients and stability (src/output/output_coeffs.c) --- */

/* One operating point of `tpjb coeffs`: the equilibrium, the full matrices
 * and the reduced coefficients at n_red whirl frequencies (all borrowed). */
typedef struct {
  double speed;                     /* rad/s */
  int status;                       /* of the solve and coefficients */
  const tpjb_bearing_result *res;
  const tpjb_dyncoef_full *full;    /* NULL: not computed (failed solve) */
  const tpjb_dyncoef_reduced *red;
  int n_red;
} tpjb_io_coeff_point;

/* What `tpjb coeffs` reports: the case's operating point and an optional
 * speed table (n_speeds points, warm-started in that order). */
typedef struct {
  const tpjb_case *c;
  tpjb_io_coeff_point point;
  const tpjb_io_coeff_point *speeds;
  int n_speeds;
} tpjb_io_coeffs;

/* The summary document of `run` plus "coefficients" (reduced, per whirl
 * frequency: frequency_hz, frequency_ratio, K_N_per_m, C_Ns_per_m),
 * "coefficients_full" (dofs, K, C, M, pad inertia) and "speed_table"
 * (docs/user/cli.md). malloc'd text, caller frees. */
char *tpjb_io_coeffs_json(const tpjb_io_coeffs *d, tpjb_ctx *ctx);
/* Terminal tables: the run summary, reduced coefficients per frequency,
 * the full matrices with their DOF names, the speed table. */
void tpjb_io_coeffs_print(FILE *out, const tpjb_io_coeffs *d);
/* DIR/summary.json (the document above), coefficients.csv (over
 * frequency), coefficients_K.csv, coefficients_C.csv, coefficients_M.csv
 * (full matrices), and speed_table.csv when there is a speed table; each
 * file whole or not at all. Creates DIR when missing. */
int tpjb_io_write_coeffs(const char *dir, const tpjb_io_coeffs *d,
                         tpjb_ctx *ctx);
/* Exports for rotor codes (docs/user/export.md): TPJB_EXPORT_ROSS
 * DIR/ross_bearing.xlsx (what ROSS's BearingElement.from_table reads, in
 * ROSS's axes), TPJB_EXPORT_TABLE DIR/coefficient_table.csv (speed, whirl
 * frequency, each K and C term, axes and rotation stated). Rows: the
 * synchronous coefficients of each speed table row (ross) or every
 * frequency of each row (table); without a speed table the operating
 * point's frequencies. Each file whole or not at all. */
enum { TPJB_EXPORT_ROSS = 1u, TPJB_EXPORT_TABLE = 2u };
int tpjb_io_write_coeffs_export(const char *dir, const tpjb_io_coeffs *d,
                                unsigned what, tpjb_ctx *ctx);
/* 1 when DIR holds the coefficient tables of tpjb coeffs
 * (coefficients.csv or speed_table.csv), else 0. */
int tpjb_io_is_coeffs_folder(const char *dir);
/* 1 when DIR is a sweep folder of tpjb sweep -o DIR (sweep_plan.json or
 * sweep.json); tpjb_io_write_sweep_folder_plots redraws its sweep plots
 * (DIR/plots/sweep_*) from sweep.json and sweep_plan.json. */
int tpjb_io_is_sweep_folder(const char *dir);
/* The command ("transient", "envelope") whose results folder DIR is when
 * tpjb plot does not redraw that kind (its plots are drawn by the command
 * itself with --plots), else NULL (plot_folders.c). */
const char *tpjb_io_folder_unplotted(const char *dir);
int tpjb_io_write_sweep_folder_plots(const char *dir, unsigned formats,
                                     tpjb_ctx *ctx);
/* The coefficient plots of such a folder, read back from those files,
 * into DIR/plots/ (plot.c; the list in docs/user/output.md): the reduced
 * K and C against speed (a speed table) and against whirl frequency
 * (several frequencies). formats: TPJB_PLOT_* (0: both). */
/* The tolerance envelope's ranges (plot_envelope.c): DIR/plots/
 * envelope_ranges.png|svg, per quantity i (labels[i]) a bar from lo[i] to
 * hi[i] divided by nominal[i] (quantities with a zero or missing nominal
 * value are left out); formats TPJB_PLOT_* (0: both). */
int tpjb_io_write_envelope_plot(const char *dir, const char *title, int n,
                                const char *const *labels, const double *nominal,
                                const double *lo, const double *hi, unsigned formats,
                                tpjb_ctx *ctx);
int tpjb_io_write_coeffs_plots(const char *dir, unsigned formats,
                               tpjb_ctx *ctx);

/* What `tpjb stability` reports (all borrowed; NULL/0 when not computed). */
typedef struct {
  const tpjb_case *c;
  const tpjb_bearing_result *res;
  const tpjb_dyncoef_full *full;
  double mass_per_bearing;           /* kg */
  double rotor_mass;                 /* kg, 2 m_b */
  const char *mass_from;             /* "input" or "load" */
  const tpjb_stability *modes;       /* full state space (pads with inertia) */
  const tpjb_stability *sync;        /* reduced coefficients at the running speed */
  const tpjb_stability *iterated;    /* reduced at the rotor mode's frequency */
  double Omega_iterated;             /* rad/s */
  const tpjb_dyncoef_reduced *red;   /* reduced at n_red whirl frequencies */
  const tpjb_stability *red_modes;   /* the rotor on each of them */
  int n_red;
  double whirl_ratio_coeffs;         /* Lund's formula, synchronous coefficients */
  const tpjb_onset *onset;           /* NULL: not searched */
} tpjb_io_stability;

char *tpjb_io_stability_json(const tpjb_io_stability *d, tpjb_ctx *ctx);
void tpjb_io_stability_print(FILE *out, const tpjb_io_stability *d);
/* DIR/summary.json (with "stability") and modes.csv. */
int tpjb_io_write_stability(const char *dir, const tpjb_io_stability *d,
                            tpjb_ctx *ctx);

/* ---- What engineers look at: plots, VTK, report, HDF5 (src/plot, src/output)
 * docs/user/output.md describes every file. */

/* Output options of a case (`output:` section; --plots etc. override). */
typedef enum { TPJB_FORMAT_CSV = 0, TPJB_FORMAT_HDF5 } tpjb_io_format;
typedef struct {
  tpjb_io_format format; /* hdf5: results.h5 besides the CSV files */
  int plots, vtk, report; /* 1: write them with -o DIR */
} tpjb_io_output;
/* Read a case (as tpjb_io_case_read) and its `output:` section. */
int tpjb_io_case_read_output(const char *source, const char *const *sets,
                             int n_sets, tpjb_case *out, tpjb_io_output *oo,
                             tpjb_ctx *ctx);

/* The case as read, as JSON (malloc'd) and DIR/case.json. */
char *tpjb_io_case_json(const tpjb_case *c, tpjb_ctx *ctx);
int tpjb_io_write_case(const char *dir, const tpjb_case *c, tpjb_ctx *ctx);

/* Plots of a results folder (read back from its files: summary.json,
 * padN.csv, padN_crossfilm.csv) into DIR/plots/ with PLplot (cairo):
 * formats is a set of TPJB_PLOT_* (0: both). */
enum { TPJB_PLOT_PNG = 1u, TPJB_PLOT_SVG = 2u };
int tpjb_io_write_plots(const char *dir, unsigned formats, tpjb_ctx *ctx);

/* ParaView files of the film of every pad on its 3D geometry (points at
 * radius r_journal(theta, z) + xi h, xi across the film):
 * DIR/paraview/padN_film.vts (VTK XML structured grid, point data h, p, T, xi),
 * for TEHD each pad's finite-element body DIR/paraview/padN_body.vtu
 * (unstructured hexahedra, point data temperature_C, displacement_m), and
 * DIR/results.pvd. */
int tpjb_io_write_vtk(const char *dir, const tpjb_case *c,
                      const tpjb_bearing *b, const tpjb_bearing_result *r,
                      tpjb_ctx *ctx);

/* DIR/report.html, self-contained (PNG plots embedded as data URIs), from
 * the folder's files; draws the PNG plots when missing. */
int tpjb_io_write_report(const char *dir, tpjb_ctx *ctx);

/* DIR/results.h5 (layout in docs/user/output.md); TPJB_ERR_IO when built
 * without HDF5. */
int tpjb_io_write_hdf5(const char *dir, const tpjb_case *c,
                       const tpjb_bearing *b, const tpjb_bearing_result *r,
                       tpjb_ctx *ctx);

/* ---- Rotor cases (src/input/schema_rotor.c, src/output/rotor_output.c) -
 * A case with a `rotor:` section (and optionally `analysis:`); its
 * bearings are tpjb bearing cases (rotor.bearings[i].case), constant
 * coefficients, tables or rigid. docs/user/input.md "Rotor cases". */
#define TPJB_IO_ROTOR_MAX_SPEEDS 2001
#define TPJB_IO_ROTOR_MAX_RESPONSE 16
/* API 617 Level I stability screening (analysis.level1, schema_level1.c;
 * docs/theory/rotor.md R31-R33). */
#define TPJB_IO_LEVEL1_MAX_STAGES 8
#define TPJB_IO_LEVEL1_MAX_POINTS 201
typedef struct {
  double at;              /* m, on the shaft (a node) */
  double power;           /* W, rated power of the stage */
  double diameter;        /* m, impeller diameter D_c */
  double width;           /* m, restrictive width H_c */
  double density_ratio;   /* rho_d / rho_s */
} tpjb_io_level1_stage;
typedef struct {
  double speed;           /* rad/s, N (maximum continuous speed) */
  int n_stages;
  tpjb_io_level1_stage stages[TPJB_IO_LEVEL1_MAX_STAGES];
  int points;             /* log dec curve samples (21) */
  double tol;             /* Q0 bracket width / Q0 (1e-6) */
  double min_log_dec;     /* criterion on the log dec at QA (0.1) */
  double min_ratio;       /* criterion on Q0 / QA (2) */
} tpjb_io_level1;
/* The result (src/analysis/level1.c). */
typedef struct {
  double speed;                              /* rad/s */
  int n_stages;
  double qa_stage[TPJB_IO_LEVEL1_MAX_STAGES]; /* N/m, R31 */
  double QA;                                 /* N/m, the sum */
  double log_dec_0;                          /* first forward mode, Q = 0 */
  double frequency_0;                        /* its damped frequency, rad/s */
  double Q0;                                 /* N/m (INFINITY: no root up to
                                                q_max; 0: unstable at Q = 0) */
  double Q0_lo, Q0_hi;                       /* the final bracket, N/m */
  double q_max;                              /* N/m, the bracket search bound */
  double CSR;                                /* Q0 / QA */
  double log_dec_at_QA;
  double frequency_at_QA;                    /* rad/s */
  int n_points;
  double curve_Q[TPJB_IO_LEVEL1_MAX_POINTS];       /* N/m */
  double curve_log_dec[TPJB_IO_LEVEL1_MAX_POINTS]; /* NAN: no forward mode */
  int pass;                                  /* 1: Level I met */
  int chart_check;                           /* 1: 2 <= CSR < 10 (R33 c) */
  int eig_solves;
} tpjb_io_level1_result;
/* The Morton analysis of a rotor case (analysis.morton, schema_morton.c;
 * docs/theory/morton.md, src/analysis/morton.c). */
#define TPJB_IO_MORTON_MAX_SPEEDS 64
typedef struct {
  int n_speeds;                    /* 0: analysis.speeds */
  double speeds[TPJB_IO_MORTON_MAX_SPEEDS]; /* rad/s, ascending, > 0 */
  int n_bearings;                  /* 0: every tpjb bearing support */
  int bearing[TPJB_ROTOR_MAX_SUPPORTS]; /* support indices */
  double alpha;                    /* 1/K, the journal's thermal expansion
                                      (1.2e-5, a carbon steel) */
  int has_plane;
  double plane;                    /* m, the equivalent unbalance's plane
                                      (default: the disc nearest to the
                                      first Morton bearing, else its node) */
  double orbit;                    /* m, the unit orbits' amplitude (1e-6) */
  double revolutions;              /* window length (4) */
  int phases;                      /* samples per revolution (16) */
  int cells;                       /* radial cells of TT10 (40) */
  int windows;                     /* windows per unit orbit (2) */
} tpjb_io_morton;
/* The defaults above (no speeds, every tpjb bearing, no plane). */
void tpjb_io_morton_default(tpjb_io_morton *m);
typedef struct {
  double speed;                    /* rad/s */
  double gain, gain_phase;         /* |lambda|, arg lambda (rad): the
                                      dominant eigenvalue of G (M7) */
  double gain_real;                /* Re lambda */
  int stable;                      /* |lambda| < 1 */
  double amplification;            /* |1 / (1 - lambda)| (NAN: unstable) */
  double G[2 * TPJB_ROTOR_MAX_SUPPORTS * TPJB_ROTOR_MAX_SUPPORTS]; /* (re, im),
                                      row b, column c */
  /* per Morton bearing */
  double dT_per_m[TPJB_ROTOR_MAX_SUPPORTS];   /* K of dT per m of a circular
                                                 forward orbit (M5) */
  double hot_phase[TPJB_ROTOR_MAX_SUPPORTS];  /* rad, the hot spot from the
                                                 high spot (rotation
                                                 direction) on that orbit */
  double bow_per_K[TPJB_ROTOR_MAX_SUPPORTS];  /* kg m of equivalent
                                                 unbalance per K of dT */
  double bow_per_K_phase[TPJB_ROTOR_MAX_SUPPORTS]; /* rad from the hot spot */
  double dT_closed[TPJB_ROTOR_MAX_SUPPORTS];  /* K, the closed loop under
                                                 the case's unbalance (NAN) */
  /* the closed loop under the case's unbalance (NAN: unstable or none) */
  double bow_unbalance, bow_unbalance_phase;  /* kg m, rad */
  double response_mech, response_closed;      /* m, major semi-axis at the
                                                 plane */
  double window_error;             /* max over the windows */
  double orbit_error;              /* max |V - V_lin| / |V_lin| */
} tpjb_io_morton_point;
typedef struct {
  int n_bearings;
  int bearing[TPJB_ROTOR_MAX_SUPPORTS];
  double plane;                    /* m */
  int n_points;
  tpjb_io_morton_point pt[TPJB_IO_MORTON_MAX_SPEEDS];
  double threshold;                /* rad/s, NAN: none */
  int threshold_status;            /* 0 found, 1 below 1 at every speed,
                                      2 at or above 1 from the first */
  long windows, mech_steps;
} tpjb_io_morton_result;

typedef struct {
  int n_speeds;
  double speeds[TPJB_IO_ROTOR_MAX_SPEEDS]; /* rad/s, ascending: Campbell */
  int n_unbalance_speeds;                  /* default: the speeds */
  double unbalance_speeds[TPJB_IO_ROTOR_MAX_SPEEDS]; /* rad/s */
  int n_modes;                             /* modes per speed, 6 */
  tpjb_bearing_frequency frequency;        /* synchronous | mode */
  int run_static, run_map, run_campbell, run_unbalance; /* analyses */
  int n_response;                          /* unbalance response nodes */
  double response_at[TPJB_IO_ROTOR_MAX_RESPONSE]; /* m (default: the
                                              unbalance and bearing nodes) */
  double operating_range[2];               /* rad/s; 0, 0: not given */
  double map_from, map_to;                 /* N/m, critical speed map */
  int map_count, map_modes;                /* 41, 4 */
  int coefficient_speeds;                  /* unbalance sweep: tpjb bearing
                                              coefficients at this many
                                              speeds, interpolated between
                                              (0: at every speed) */
  int n_api684;                            /* unbalance amounts api684 */
  int api684[TPJB_ROTOR_MAX_UNBALANCE];    /* 1: rotor.unbalance[i] has
                                              amount api684 (R34; amount 0
                                              in the case, computed by the
                                              analysis) */
  int run_level1;                          /* API 617 Level I */
  tpjb_io_level1 level1;
  int run_morton;                          /* Morton loop (morton.c) */
  tpjb_io_morton morton;
} tpjb_io_rotor_analysis;

typedef struct {
  char name[128];
  tpjb_rotor_params rotor;
  tpjb_io_rotor_analysis analysis;
  tpjb_io_output output;  /* the case's output: section (plots) */
  /* the reader's warnings: the rotor case's, then its bearing cases' */
  int n_warnings;
  tpjb_case_warning warnings[TPJB_CASE_MAX_WARNINGS];
} tpjb_io_rotor_case;

/* Read a rotor case (file or built-in name, --set overrides as for
 * tpjb_io_case_read). Bearing cases are read from their path as given,
 * then relative to the rotor case's folder, then as built-in names.
 * Large: keep `out` on the heap. A rotor case also reads through
 * tpjb_io_case_read (the case of its first tpjb bearing, or of the
 * document's own bearing section), so `tpjb check` validates it. */
int tpjb_io_rotor_read(const char *source, const char *const *sets,
                       int n_sets, tpjb_io_rotor_case *out, tpjb_ctx *ctx);

/* What `tpjb rotor` computed (all borrowed; NULL / 0 when not run). */
typedef struct {
  const tpjb_io_rotor_case *rc;
  const tpjb_rotor *rotor;
  const tpjb_rotor_static_result *st;   /* at st_speed */
  double st_speed;                      /* rad/s */
  const double *u_static;               /* n_dofs */
  int n_map;                            /* critical speed map */
  const double *map_k, *map_crit;       /* n_map, n_map x map_modes (rad/s) */
  int map_modes;
  int n_campbell;
  const tpjb_rotor_modes *campbell;     /* per speed */
  const double *shapes;                 /* n_campbell x modes x nodes x 4 */
  const double *sync_K, *sync_C;        /* n_campbell x supports x 4 (N/m,
                                           N s/m): synchronous coefficients */
  int n_crossings;
  const double *crossings;              /* rad/s: damped critical speeds */
  const int *crossing_mode;
  const tpjb_whirl *crossing_whirl;
  int n_unb;                            /* unbalance speeds */
  const double *unb_speed;              /* n_unb, rad/s */
  const double *unb_resp;               /* n_unb x n_response x 4 */
  int n_response;
  const int *response_node;
  int n_peaks;                          /* over all response nodes */
  const tpjb_rotor_peak *peaks;
  const int *peak_node;
  const tpjb_io_level1_result *level1;  /* NULL: not run */
  const tpjb_io_morton_result *morton;  /* NULL: not run */
  const double *api684_W;               /* n_unbalance, kg: the W of each
                                           api684 amount (NAN: given) */
  double api684_N;                      /* rad/s: its N */
  double timing;                        /* s */
  const tpjb_warnings *warnings;        /* the tpjb bearings' warnings on
                                           their coefficients (COEFFICIENTS_
                                           QUASI_STATIC); NULL: none */
} tpjb_io_rotor_results;

/* Summary document: "case", "rotor", "static", "critical_speed_map",
 * "campbell", "critical_speeds_rpm", "unbalance_response",
 * "unbalance_peaks" (docs/user/cli.md, output.md). malloc'd text. */
char *tpjb_io_rotor_json(const tpjb_io_rotor_results *d, tpjb_ctx *ctx);
void tpjb_io_rotor_print(FILE *out, const tpjb_io_rotor_results *d);
/* DIR/summary.json, rotor_nodes.csv, static.csv, critical_map.csv,
 * campbell.csv, mode_shapes.csv, bearing_coefficients.csv,
 * unbalance_response.csv, each whole or not at all. */
int tpjb_io_write_rotor(const char *dir, const tpjb_io_rotor_results *d,
                        tpjb_ctx *ctx);
/* 1 when DIR is a results folder of tpjb rotor (summary.json "kind":
 * "rotor", or rotor_nodes.csv), else 0. */
int tpjb_io_is_rotor_folder(const char *dir);
/* The rotor plots of such a folder, read back from its files, into
 * DIR/plots/ (rotor_plot.c; the list in docs/user/output.md): formats is
 * a set of TPJB_PLOT_* (0: both). */
int tpjb_io_write_rotor_plots(const char *dir, unsigned formats,
                              tpjb_ctx *ctx);

/* A rotor case from text in memory (display_name in messages; bearing case
 * paths relative to its folder, if it names one). */
int tpjb_io_rotor_parse(const char *text, size_t len, const char *display_name,
                        const char *const *sets, int n_sets,
                        tpjb_io_rotor_case *out, tpjb_ctx *ctx);

/* ---- Tolerance envelope (src/input/schema_envelope.c) ------------------
 * The case's `envelope:` section (docs/user/input.md "envelope"): offsets
 * [lower, upper] from the case's nominal bearing-level pad clearance C_p
 * (m), preload m (-) and supply temperature (K). The corners vary C_p and
 * m independently; the bearing clearance C_b = C_p (1 - m) follows. */
enum {
  TPJB_ENVELOPE_PAD_CLEARANCE = 0,
  TPJB_ENVELOPE_PRELOAD,
  TPJB_ENVELOPE_SUPPLY_TEMPERATURE,
  TPJB_ENVELOPE_N
};
#define TPJB_ENVELOPE_MAX_BEARINGS 8
#define TPJB_ENVELOPE_MAX_BEARING_SETS 16
typedef struct {
  int given[TPJB_ENVELOPE_N];                  /* 1: the tolerance is given */
  double lo[TPJB_ENVELOPE_N], hi[TPJB_ENVELOPE_N]; /* offsets, lo <= hi */
  double nominal[TPJB_ENVELOPE_N];             /* C_p m, m -, T_supply K */
  double T_supply_2;                           /* K, NAN: constant supply */
  /* the keys of the case that the corners override (bearing.<key>) */
  char clearance_key[16];                      /* "pad_clearance" | "clearance" */
  int has_bearing_clearance, has_preload;
  /* a rotor case: its rotor.bearings[] entries, those with a bearing case
   * and their own set: lists (the corners add theirs after them) */
  int rotor;
  int n_bearings;
  int bearing_case[TPJB_ENVELOPE_MAX_BEARINGS];
  int n_bearing_sets[TPJB_ENVELOPE_MAX_BEARINGS];
  char bearing_sets[TPJB_ENVELOPE_MAX_BEARINGS][TPJB_ENVELOPE_MAX_BEARING_SETS][256];
} tpjb_io_envelope;
/* Read the envelope: section of the case (source a file or built-in name,
 * or text; sets its --set overrides) whose nominal case c was read from
 * it with the same overrides. No section: every given[] 0. Bad
 * tolerances (lower > upper, a corner with C_p <= 0, m outside [0, 1) or
 * T <= 0 K, a pad list with its own clearance keys) are TPJB_ERR_INPUT
 * located "FILE:LINE:COL: envelope.KEY: ...". */
int tpjb_io_envelope_read(const char *source, const char *text, const char *const *sets,
                          int n_sets, const tpjb_case *c, tpjb_io_envelope *env,
                          tpjb_ctx *ctx);

#ifdef __cplusplus
}
#endif
#endif
