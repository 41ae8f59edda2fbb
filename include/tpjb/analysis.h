/* tpjb analysis: the analysis sequences of the commands `tpjb run`,
 * `coeffs`, `stability` and `rotor` (docs/user/cli.md) as library
 * functions, and what each writes into a results folder, in order. The
 * CLI parses arguments, calls these and prints; the Python module calls
 * the document functions. The layer above io (case reading and writers)
 * and below sweep (docs/dev/code.md "Layers").
 *
 * Statuses as everywhere (core.h): negative an error with the located
 * message in the context, positive a warning. A result that stands with a
 * failure (not converged: TPJB_ERR_NOT_CONVERGED) is said so per call. */
#ifndef TPJB_ANALYSIS_H
#define TPJB_ANALYSIS_H

#include "tpjb/io.h"
#include "tpjb/io_transient.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Standard gravity g_n (m/s^2): the default rotor mass of the stability
 * analysis (coefficients.md D9). */
#define TPJB_STANDARD_GRAVITY 9.80665

/* The exit code a command gives for a status (docs/user/cli.md "Exit
 * codes"): 0 success or a warning, 2 bad input, 3 not converged, 4 no
 * physical solution, 5 an output cannot be written, 1 anything else. */
int tpjb_analysis_exit_code(int status);

/* ---- The case ------------------------------------------------------------ */

/* A case as a caller names it: a file path or built-in name, or its text. */
typedef struct {
  const char *source;     /* file path or built-in name (NULL: the default
                             case); with text: the name in messages */
  const char *text;       /* YAML (or JSON) text of the case, or NULL */
  const char *const *sets; /* "key.path=value" overrides */
  int n_sets;
} tpjb_analysis_in;
/* Read and check the case (tpjb_io_case_read or tpjb_io_case_parse) for
 * a command that solves a bearing: a rotor case without any tpjb bearing
 * (no bearing section, its supports coefficients, tables or rigid) is
 * refused (tpjb_analysis_need_bearing). */
int tpjb_analysis_read_case(const tpjb_analysis_in *in, tpjb_case *c, tpjb_ctx *ctx);
/* TPJB_ERR_INPUT, "SOURCE:1:1: ... run it with tpjb rotor", when the case
 * read from source holds no bearing (a rotor case whose supports are not
 * tpjb bearing cases: c->bearing.n_pads == 0); else TPJB_SUCCESS. */
int tpjb_analysis_need_bearing(const char *source, const tpjb_case *c, tpjb_ctx *ctx);

/* ---- tpjb run (documents.c, pipeline.c) ---------------------------------- */

/* The static equilibrium of b (created from c) into *res
 * (tpjb_bearing_solve_static, equilibrium.md), then, when the result
 * stands (status >= 0 or TPJB_ERR_NOT_CONVERGED), the design warnings of
 * it into res->warnings (docs/user/output.md "Warnings";
 * tpjb_warnings_fatal names one that makes the result physically
 * meaningless: exit 4). Returns the solve's status. */
int tpjb_analysis_run(const tpjb_case *c, tpjb_bearing *b, tpjb_bearing_result *res,
                      tpjb_ctx *ctx);
/* What `tpjb run -o DIR` writes, in this order (docs/user/output.md):
 * summary.json and padN.csv (tpjb_io_write_results), case.json, with
 * oo->format HDF5 results.h5, with oo->vtk the ParaView files, with
 * oo->plots the plots, with oo->report report.html (drawn from the
 * folder's files). oo NULL: the first two only. Stops at the first that
 * fails (its status; the files written before stay). The folder is the
 * caller's to hold (tpjb_io_folder_hold). */
int tpjb_analysis_write_run(const char *dir, const tpjb_case *c, const tpjb_bearing *b,
                            const tpjb_bearing_result *res, const tpjb_io_output *oo,
                            tpjb_ctx *ctx);
/* The summary document of `tpjb run --json` (malloc'd JSON text in *json,
 * caller frees), and with dir the folder tpjb_analysis_write_run(oo NULL)
 * writes. Returns the status as the command has it: negative with *json
 * NULL on failure; TPJB_ERR_NOT_CONVERGED, or TPJB_ERR_NO_SOLUTION for a
 * fatal design warning, with the document; a positive warning with it. */
int tpjb_analysis_run_document(const tpjb_analysis_in *in, const char *dir,
                               char **json, tpjb_ctx *ctx);

/* ---- tpjb coeffs (documents.c, pipeline.c) ------------------------------- */

/* What `tpjb coeffs` computes: reduced coefficients (coefficients.md D4)
 * at n_freq whirl frequencies (rad/s, or with ratio[k] a ratio of the
 * running speed) at the case's operating point and at n_speeds speeds
 * (rad/s, each equilibrium warm-started from the previous one, in that
 * order). */
typedef struct {
  const double *freq;
  const int *ratio;       /* NULL: none is a ratio */
  int n_freq;             /* >= 1 */
  const double *speeds;
  int n_speeds;
  int massless_pads;      /* leave the pad inertia out of the reduction */
} tpjb_analysis_coeffs_request;

/* The steps of the coefficients, for callers that write files between
 * them (tpjb coeffs): create on a created bearing b of c (both borrowed,
 * the request copied), _point solves the operating point (with its design
 * warnings into the result's warnings) and its coefficients
 * (TPJB_ERR_NOT_CONVERGED: the document then has no coefficients), _speed
 * row i of the speed table in order (after a _point that gave
 * coefficients; tpjb_dyncoef_at_speed), _doc the document so far
 * (borrowed from k). */
typedef struct tpjb_analysis_coeffs tpjb_analysis_coeffs;
int tpjb_analysis_coeffs_create(const tpjb_case *c, tpjb_bearing *b,
                                const tpjb_analysis_coeffs_request *rq,
                                tpjb_analysis_coeffs **out, tpjb_ctx *ctx);
int tpjb_analysis_coeffs_point(tpjb_analysis_coeffs *k, tpjb_ctx *ctx);
int tpjb_analysis_coeffs_speed(tpjb_analysis_coeffs *k, int i, tpjb_ctx *ctx);
/* The whole speed table in order, as `tpjb coeffs` runs it (after a
 * _point that gave coefficients; none otherwise): a row whose status is
 * not 0 is reported through row (may be NULL; row i, its speed in rad/s,
 * its status and message); one that does not converge or has no solution
 * (TPJB_ERR_NOT_CONVERGED, TPJB_ERR_NO_SOLUTION) or a warning, and the
 * table goes on (the next row warm-started from the last equilibrium);
 * another failure stops it and is returned, with its message in ctx.
 * Otherwise TPJB_SUCCESS. */
typedef void (*tpjb_analysis_row_fn)(void *user, int row, double speed, int status,
                                     const char *message);
int tpjb_analysis_coeffs_table(tpjb_analysis_coeffs *k, tpjb_analysis_row_fn row, void *user,
                               tpjb_ctx *ctx);
const tpjb_io_coeffs *tpjb_analysis_coeffs_doc(const tpjb_analysis_coeffs *k);
void tpjb_analysis_coeffs_destroy(tpjb_analysis_coeffs **k);
/* The document of `tpjb coeffs --json` in one call (statuses as
 * tpjb_analysis_run_document; a speed table row that does not converge
 * or has no solution is reported and the table goes on). */
int tpjb_analysis_coeffs_document(const tpjb_analysis_in *in,
                                  const tpjb_analysis_coeffs_request *rq, char **json,
                                  tpjb_ctx *ctx);
/* What `tpjb coeffs -o DIR` writes after the operating point's
 * tpjb_io_write_results, in this order: the coefficient tables
 * (tpjb_io_write_coeffs), with plots the plots of the pads' fields and
 * of the coefficients (from the folder's files), with exports the tables
 * for rotor codes (TPJB_EXPORT_*, docs/user/export.md). Stops at the
 * first that fails. */
int tpjb_analysis_write_coeffs(const char *dir, const tpjb_io_coeffs *doc, int plots,
                               unsigned exports, tpjb_ctx *ctx);

/* ---- tpjb stability (stability.c, pipeline.c) ---------------------------
 * A rigid rotor symmetric about mid-span on two identical bearings, in its
 * cylindrical modes (coefficients.md D9-D13): each bearing carries m/2. */

/* What `tpjb stability` computes. */
typedef struct {
  double rotor_mass;      /* kg; 0: 2 |W| / g_n, a horizontal rotor whose
                             two bearings each carry the case's load W
                             (tpjb_analysis_rotor_mass) */
  const double *freq;     /* whirl frequencies of the reduced-coefficient
                             table (rad/s, or with ratio[k] a ratio of the
                             running speed); NULL: the default 0.25, 0.5,
                             0.75, 1, 1.5, 2 x the running speed */
  const int *ratio;       /* NULL: none is a ratio */
  int n_freq;
  int onset;              /* search the onset speed (D13): 1 yes, 0 no,
                             -1 the default: for fixed-geometry bearings */
  double speed_min, speed_max; /* rad/s, the onset search's range; 0, 0:
                                  tpjb_onset_params' default */
  int massless_pads;      /* leave the pad inertia out */
} tpjb_analysis_stability_request;
void tpjb_analysis_stability_request_default(tpjb_analysis_stability_request *rq);

/* The default rotor mass m = 2 |W| / g_n (kg) of case c: W the load
 * (operating.load), or for a given journal position the film force
 * res->load of the solved equilibrium. */
double tpjb_analysis_rotor_mass(const tpjb_case *c, const tpjb_bearing_result *res);

/* The analysis in two steps (tpjb stability writes the pad fields of the
 * operating point between them, before the onset search moves the
 * bearing to other speeds): create on a created bearing b of c (both
 * borrowed); _point solves the equilibrium, the full coefficients
 * (tpjb_dyncoef_compute) and the damped eigenvalues with the pads'
 * degrees of freedom (D10), the reduced-coefficient approach at the
 * running speed and iterated to the rotor mode's frequency (D11, pads
 * only), the whirl frequency ratio of the synchronous coefficients (D12)
 * and the table over the requested frequencies (tilting pads only: a
 * fixed geometry's coefficients do not depend on the whirl frequency);
 * _onset the onset search (D13) when asked (a no-op otherwise). _doc:
 * what was computed (borrowed from s); _note: why the iterated reduced
 * approach has no answer (NULL when it has one or was not tried). */
typedef struct tpjb_analysis_stability tpjb_analysis_stability;
int tpjb_analysis_stability_create(const tpjb_case *c, tpjb_bearing *b,
                                   const tpjb_analysis_stability_request *rq,
                                   tpjb_analysis_stability **out, tpjb_ctx *ctx);
int tpjb_analysis_stability_point(tpjb_analysis_stability *s, tpjb_ctx *ctx);
int tpjb_analysis_stability_onset(tpjb_analysis_stability *s, tpjb_ctx *ctx);
const tpjb_io_stability *tpjb_analysis_stability_doc(const tpjb_analysis_stability *s);
const char *tpjb_analysis_stability_note(const tpjb_analysis_stability *s);
void tpjb_analysis_stability_destroy(tpjb_analysis_stability **s);
/* `tpjb stability` in one call, in this order (the files in
 * docs/user/output.md): create on the created bearing b of c (both
 * borrowed) into *out, _point; with dir, the pad fields of the operating
 * point (summary.json, padN.csv: tpjb_io_write_results) before _onset
 * moves the bearing to other speeds; _onset; with dir, the stability
 * files (tpjb_analysis_write_stability). After each step fn (may be NULL)
 * is called with the step, its status and its message (NULL on success;
 * for TPJB_STABILITY_POINT on success the note, or NULL), so that a
 * caller prints in order; at TPJB_STABILITY_FOLDER (before the first file,
 * status 0, message dir) it holds the folder and returns 0 to have the
 * files written or its own non-zero code to skip them. A failed create or
 * point ends the run (nothing written); a failed write ends the writing,
 * not the analysis; a failed onset search leaves the document without
 * it. *out (destroy it) holds the document also after a failed step
 * (NULL when create failed). Returns the status of the failed create or
 * point, else the point's status (a warning or 0); the later steps'
 * statuses go to fn only. */
typedef enum {
  TPJB_STABILITY_POINT,   /* create and _point */
  TPJB_STABILITY_FOLDER,  /* before the first file: the caller holds dir */
  TPJB_STABILITY_RESULTS, /* the pad fields of the operating point */
  TPJB_STABILITY_ONSET,   /* the onset search (0 when not asked) */
  TPJB_STABILITY_FILES    /* the stability files */
} tpjb_analysis_stability_step;
typedef int (*tpjb_analysis_stability_fn)(void *user,
                                          tpjb_analysis_stability_step step,
                                          int status, const char *message);
int tpjb_analysis_stability_run(const tpjb_case *c, tpjb_bearing *b,
                                const tpjb_analysis_stability_request *rq,
                                const char *dir, tpjb_analysis_stability_fn fn,
                                void *user, tpjb_analysis_stability **out,
                                tpjb_ctx *ctx);
/* What `tpjb stability -o DIR` writes after the onset search: summary.json
 * with the stability document and modes.csv (tpjb_io_write_stability).
 * The folder is the caller's to hold (tpjb_io_folder_hold). */
int tpjb_analysis_write_stability(const char *dir, const tpjb_io_stability *doc,
                                  tpjb_ctx *ctx);
/* The document of `tpjb stability --json` in one call (both steps);
 * statuses as tpjb_analysis_run_document (a failed onset search: its
 * status, with the document). */
int tpjb_analysis_stability_document(const tpjb_analysis_in *in,
                                     const tpjb_analysis_stability_request *rq,
                                     char **json, tpjb_ctx *ctx);

/* ---- tpjb rotor (rotor_analyse.c, documents.c, pipeline.c) -------------- */

/* The analyses of a rotor case as `tpjb rotor` runs them (its analysis:
 * section; rotor.md): static solution at the first speed, undamped
 * critical speed map, Campbell diagram with the damped critical speeds,
 * unbalance response with the API 684 peaks. *d borrows from *run and rc
 * (both must outlive it); destroy run after use. On failure *run is NULL
 * and *d empty. */
typedef struct tpjb_analysis_rotor tpjb_analysis_rotor;
int tpjb_analysis_rotor_run(const tpjb_io_rotor_case *rc, tpjb_analysis_rotor **run,
                            tpjb_io_rotor_results *d, tpjb_ctx *ctx);
void tpjb_analysis_rotor_destroy(tpjb_analysis_rotor **run);
/* A copy of rotor r with each tpjb bearing support replaced by a table of
 * its synchronous coefficients (K, C: 2 x 2, N/m and N s/m, at
 * tpjb_rotor_support_coefficients' frequency -1: the running speed) at
 * a->coefficient_speeds speeds evenly spaced over the unbalance speeds
 * (at most TPJB_ROTOR_MAX_TABLE), interpolated between by the table
 * support (analysis.coefficient_speeds). r's speed is left at the last
 * table speed. *out: destroy with tpjb_rotor_destroy. */
int tpjb_analysis_rotor_tabulated(tpjb_rotor *r, const tpjb_io_rotor_analysis *a,
                                  tpjb_rotor **out, tpjb_ctx *ctx);
/* API 617 Level I screening (level1.c; docs/theory/rotor.md R31-R33).
 * The anticipated cross-coupling of one stage (R31), N/m, at speed rad/s. */
double tpjb_analysis_level1_qa(const tpjb_io_level1_stage *s, double speed);
/* Index of the first forward mode: the lowest (by natural frequency) with
 * forward_fraction > 0.5; -1: none. */
int tpjb_analysis_first_forward(const tpjb_rotor_modes *m);
/* Log dec and damped frequency (rad/s; may be NULL) of the first forward
 * mode of r at its current speed with the total cross-coupling Q (N/m)
 * shared over the stages as qa_stage[i] / QA; r is left without it. */
int tpjb_analysis_level1_log_dec(tpjb_rotor *r, const tpjb_io_level1 *in, const double *qa_stage,
                                 double QA, double Q, const tpjb_rotor_eig_params *ep,
                                 double *log_dec, double *frequency, tpjb_ctx *ctx);
/* The screening at in->speed (sets r's speed): QA, the log decs at 0 and
 * QA, Q0 bracketed to (hi - lo) <= tol hi, CSR = Q0 / QA, the curve and
 * the verdict. ep: the modes' parameters (n_modes, bearing frequency). */
int tpjb_analysis_level1(tpjb_rotor *r, const tpjb_io_level1 *in, const tpjb_rotor_eig_params *ep,
                         tpjb_io_level1_result *out, tpjb_ctx *ctx);
/* The Morton analysis (morton.c; docs/theory/morton.md M5-M9).
 * tpjb_analysis_morton_orbit: at r's current speed, the journal's steady
 * n = 1 temperature of bearing support s under the synchronous orbit of
 * complex amplitudes X, Y (m; the journal relative to its pedestal,
 * x = Re(X e^{i speed t})): windows of the bearing's mechanical transient
 * driven by the 1x force (K - speed^2 m_j + i speed C)(X, Y) that gives
 * that orbit on the bearing's synchronous coefficients, then the steady
 * TT9 (journal_thermal.h, tpjb_journal_morton_step with dt = INFINITY).
 * Out in the fixed-frame form (M5): T[2] the surface harmonic (conj T1(R)
 * for direction +1, T1(R) for -1), m[2] the thermal moment M2 the same
 * way, V[2] the window's measured 1x vector (fixed form), err[2] the last
 * window_error and |V - (X + i dir Y)/2| / |(X + i dir Y)/2|. */
int tpjb_analysis_morton_orbit(tpjb_rotor *r, int s, const tpjb_io_morton *in,
                               const double X[2], const double Y[2], double T[2],
                               double m[2], double V[2], double err[2], long *steps,
                               tpjb_ctx *ctx);
/* The whole analysis over in->speeds (default `speeds`): per speed the loop
 * gain matrix G, its dominant eigenvalue, the sensitivities, the closed
 * loop under the rotor's unbalance; the threshold speed. */
int tpjb_analysis_morton(tpjb_rotor *r, const tpjb_io_morton *in,
                         tpjb_io_morton_result *out, tpjb_ctx *ctx);
/* MORTON_UNSTABLE into w for each speed where the loop gain is >= 1. */
void tpjb_analysis_morton_warnings(const tpjb_io_morton_result *m, tpjb_warnings *w);
/* Eigenvalues of a complex n x n matrix (n <= TPJB_ROTOR_MAX_SUPPORTS;
 * A (re, im) row-major): lam[2 n]. */
int tpjb_analysis_morton_eig(int n, const double *A, double *lam);

/* API 684 unbalance (unbalance_api684.c; docs/theory/rotor.md R34):
 * U = 6350 W / N g mm (W kg, N rpm), returned in kg m for N in rad/s. */
double tpjb_analysis_api684_amount(double W_kg, double N);
/* Each unbalance of p flagged a->api684[i]: W (kg) = |static reaction of
 * the nearest bearing| / |g| at N = a->operating_range[1], its amount set
 * in p; W_kg[i] (TPJB_ROTOR_MAX_UNBALANCE entries) NAN for the others. */
int tpjb_analysis_api684_resolve(tpjb_rotor_params *p, const tpjb_io_rotor_analysis *a,
                                 double *W_kg, tpjb_ctx *ctx);
/* The document of `tpjb rotor --json` in one call. */
int tpjb_analysis_rotor_document(const tpjb_analysis_in *in, char **json, tpjb_ctx *ctx);
/* What `tpjb rotor -o DIR` writes, in this order: the rotor tables and
 * summary (tpjb_io_write_rotor), with plots the rotor plots (from the
 * folder's files). */
int tpjb_analysis_write_rotor(const char *dir, const tpjb_io_rotor_results *d, int plots,
                              tpjb_ctx *ctx);

/* ---- tpjb transient (transient_run.c) ------------------------------------
 * The mechanical transient of a case's transient: section
 * (tpjb/io_transient.h, docs/theory/transient.md "Runs"): a bearing case's
 * rigid journal (one bearing, named "journal") from the static
 * equilibrium at the first speed (initial: equilibrium) or from the
 * bearing centre (initial: rest), plus the perturbation, integrated in
 * segments of checkpoint_interval, each a fresh tpjb_transient_run from
 * the state at its start; after each segment its samples go to
 * DIR/transient.h5 (appended, flushed) and the state to DIR/checkpoint.
 * Each sample costs one evaluation of the system besides the
 * integrator's (the film force, h_min and p_max at the sample). */
typedef struct {
  const char *dir;          /* results folder, held by the caller; NULL: no
                               files (no checkpoint, no resume) */
  int resume;               /* continue from DIR/checkpoint: refused
                               (TPJB_ERR_INPUT) when it was written for
                               another case or section */
  const volatile int *stop; /* nonzero (an interrupt): stop at the next
                               sample; the files stay at the last
                               checkpoint and the document says stopped */
  void (*progress)(void *user, double t, double duration); /* per sample */
  void *user;
} tpjb_analysis_transient_request;
void tpjb_analysis_transient_request_default(tpjb_analysis_transient_request *rq);

/* Run it (c and t as read by tpjb_io_case_read_transient; copied). *out
 * (destroy it) holds the document, also after a failure (what was
 * computed up to it). Returns TPJB_SUCCESS (also when stopped);
 * TPJB_ERR_INPUT for what is not yet supported (a rotor case, a speed
 * profile that is not constant, forces: the message names it) or a
 * checkpoint that does not fit; TPJB_ERR_NO_SOLUTION when a film closes
 * (the time and the pad in the message); TPJB_ERR_NOT_CONVERGED when the
 * integrator fails; TPJB_ERR_IO when a file cannot be written. */
typedef struct tpjb_analysis_transient tpjb_analysis_transient;
int tpjb_analysis_transient_run(const tpjb_case *c, const tpjb_io_transient *t,
                                const tpjb_analysis_transient_request *rq,
                                tpjb_analysis_transient **out, tpjb_ctx *ctx);
const tpjb_io_transient_doc *tpjb_analysis_transient_doc(const tpjb_analysis_transient *a);
void tpjb_analysis_transient_destroy(tpjb_analysis_transient **a);

/* The same for a rotor case (transient_rotor_run.c, transient.md T13): the
 * rotor on its supports from its static solution at the first speed
 * (tpjb_transient_rotor_create; transient.rotor_reduction), the response
 * nodes (analysis.response_at) and every BEARING support by name in
 * DIR/transient.h5, the 1x orbit of each response node in the document,
 * with the reduction's error. rc copied. */
typedef struct tpjb_analysis_transient_rotor tpjb_analysis_transient_rotor;
int tpjb_analysis_transient_rotor_run(const tpjb_io_rotor_case *rc, const tpjb_io_transient *t,
                                      const tpjb_analysis_transient_request *rq,
                                      tpjb_analysis_transient_rotor **out, tpjb_ctx *ctx);
const tpjb_io_transient_doc *
tpjb_analysis_transient_rotor_doc(const tpjb_analysis_transient_rotor *a);
void tpjb_analysis_transient_rotor_destroy(tpjb_analysis_transient_rotor **a);
/* The thermal transient of a bearing case (transient.thermal;
 * transient_thermal_run.c, docs/theory/thermal_transient.md): the bearing
 * (model.level thd or tehd) from cold over transient.duration at its
 * speed or along its speed profile (tpjb_thermal_transient_run), every
 * accepted step a row of DIR/transient.h5, the document's thermal part
 * and its final state (the keys of tpjb run's summary). In segments of
 * transient.checkpoint_interval, each from a new bearing, DIR/checkpoint
 * and transient.h5 written after each: rq->resume continues from the
 * checkpoint (TPJB_ERR_INPUT when missing or another case's) with the
 * uninterrupted run's steps; a stop (rq->stop) ends the run at the next
 * step with the files at the last checkpoint. */
typedef struct tpjb_analysis_transient_thermal tpjb_analysis_transient_thermal;
int tpjb_analysis_transient_thermal_run(const tpjb_case *c, const tpjb_io_transient *t,
                                        const tpjb_analysis_transient_request *rq,
                                        tpjb_analysis_transient_thermal **out,
                                        tpjb_ctx *ctx);
const tpjb_io_transient_doc *
tpjb_analysis_transient_thermal_doc(const tpjb_analysis_transient_thermal *a);
/* The run's series (borrowed; NULL before a run). */
const tpjb_io_transient_thermal_series *
tpjb_analysis_transient_thermal_series(const tpjb_analysis_transient_thermal *a);
void tpjb_analysis_transient_thermal_destroy(tpjb_analysis_transient_thermal **a);
/* The thermal transient of a rotor case (transient.thermal;
 * transient_thermal_rotor_run.c, docs/theory/thermal_transient.md §11):
 * every tpjb bearing of the rotor (thd or tehd) from cold at the first
 * speed, stepped together (tpjb_thermal_set_run), each step's solves the
 * rotor's static solution with its bearings (tpjb_rotor_set_speed: R16
 * on two supports, R17 on more); DIR/transient.h5 with each bearing
 * under /bearings/<name>/, the document's finals and thermals per
 * bearing. _series: bearing i's (the order of the rotor's BEARING
 * supports); _static: the rotor's static solution at the last step. */
typedef struct tpjb_analysis_transient_thermal_rotor tpjb_analysis_transient_thermal_rotor;
int tpjb_analysis_transient_thermal_rotor_run(const tpjb_io_rotor_case *rc,
                                              const tpjb_io_transient *t,
                                              const tpjb_analysis_transient_request *rq,
                                              tpjb_analysis_transient_thermal_rotor **out,
                                              tpjb_ctx *ctx);
const tpjb_io_transient_doc *
tpjb_analysis_transient_thermal_rotor_doc(const tpjb_analysis_transient_thermal_rotor *a);
const tpjb_io_transient_thermal_series *
tpjb_analysis_transient_thermal_rotor_series(const tpjb_analysis_transient_thermal_rotor *a,
                                             int bearing);
const tpjb_rotor_static_result *
tpjb_analysis_transient_thermal_rotor_static(const tpjb_analysis_transient_thermal_rotor *a);
void tpjb_analysis_transient_thermal_rotor_destroy(tpjb_analysis_transient_thermal_rotor **a);
/* ---- tpjb envelope (envelope.c) ------------------------------------------
 * The tolerance envelope of API 684 (docs/user/cli.md "tpjb envelope"):
 * the case solved at the nominal point and at every corner of the
 * envelope: section's offsets (tpjb_io_envelope; k tolerances given:
 * 2^k corners, each offset at its lower or upper value). A corner is the
 * case read again with its offsets as --set overrides (the corner's
 * sets[], which `tpjb coeffs --set` reproduces exactly): the pad
 * clearance C_p and the preload m vary independently, the bearing
 * clearance C_b = C_p (1 - m) follows; the supply temperature offset
 * moves both points of a supply temperature linear in speed. A plain
 * loop: at most 9 solves, each on another geometry (no warm start to
 * share), written in order. */
#define TPJB_ENVELOPE_MAX_POINTS 9
#define TPJB_ENVELOPE_MAX_SETS 8
/* The quantities of the table, in order: eccentricity ratio, h_min (m),
 * T_max (K; THD and TEHD only, NAN otherwise), power loss (W), the reduced
 * synchronous K (N/m) and C (N s/m) as Kxx Kxy Kyx Kyy Cxx Cxy Cyx Cyy.
 * A rotor case (the rotor analysis with every tpjb bearing at the
 * corner): instead the first two critical speeds (forward and mixed
 * synchronous crossings, rpm), the separation margins of the first two
 * unbalance peaks at the first response node (%), and the log decs of
 * the first four modes at the last Campbell speed. */
#define TPJB_ENVELOPE_N_QTY 12
typedef struct {
  int nominal;                       /* 1: the nominal point (offsets 0) */
  double offset[TPJB_ENVELOPE_N];    /* m, -, K; 0 where not given */
  char sets[TPJB_ENVELOPE_MAX_SETS][1536]; /* "key.path=value" overrides */
  int n_sets;
  int status;                        /* of the solve and coefficients */
  char message[256];                 /* when status != 0 */
  double q[TPJB_ENVELOPE_N_QTY];     /* NAN: not computed */
} tpjb_analysis_envelope_point;
typedef struct {
  tpjb_io_envelope tol;
  int thd;                           /* T_max is computed */
  int rotor;                         /* a rotor case: the rotor quantities */
  /* rotor: per rotor.bearings[] entry with a case, its nominal C_p, m,
   * T_supply, T_supply_2 */
  double bearing_nominal[TPJB_ENVELOPE_MAX_BEARINGS][4];
  int n_points;                      /* 1 + 2^k, the nominal point first */
  tpjb_analysis_envelope_point p[TPJB_ENVELOPE_MAX_POINTS];
  /* per quantity over the points that were solved: min, max and the
   * points (index into p, -1: none solved) */
  double min[TPJB_ENVELOPE_N_QTY], max[TPJB_ENVELOPE_N_QTY];
  int at_min[TPJB_ENVELOPE_N_QTY], at_max[TPJB_ENVELOPE_N_QTY];
} tpjb_analysis_envelope;
/* The names of the quantities in the table ("eccentricity_ratio",
 * "h_min_m", "T_max_C", "power_loss_W", "Kxx_N_per_m", ...; rotor:
 * "critical_speed_1_rpm", ..., "log_dec_4"). */
const char *tpjb_analysis_envelope_qty_name(int q, int rotor);
/* Read the case and its envelope, solve every point (progress, when not
 * NULL, is called after each: row, speed, status, message). TPJB_ERR_INPUT
 * for a case without tolerances; a point that does not converge or has
 * no physical solution is recorded (its status) and the others go on: the
 * worst of them is returned with the table; another failure stops. */
int tpjb_analysis_envelope_run(const tpjb_analysis_in *in, tpjb_analysis_envelope *e,
                               tpjb_analysis_row_fn progress, void *user, tpjb_ctx *ctx);
/* The document {"envelope": {tolerances, points[], ranges}} (malloc'd). */
char *tpjb_analysis_envelope_json(const tpjb_analysis_envelope *e, tpjb_ctx *ctx);
/* DIR/envelope.csv (one row per point, then min and max rows) and
 * DIR/summary.json (the document); each file whole or not at all; with
 * plots DIR/plots/envelope_ranges.png|svg (tpjb_io_write_envelope_plot:
 * the ranges against the nominal point's values). */
int tpjb_analysis_write_envelope(const char *dir, const tpjb_analysis_envelope *e, int plots,
                                 tpjb_ctx *ctx);

#ifdef __cplusplus
}
#endif
#endif
