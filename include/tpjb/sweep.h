/* tpjb sweep: many operating points of one case (docs/user/sweep.md).
 * The plan (points, chains, warm starts), the results folder's records
 * (resume), the runner that computes a process's share of the chains on
 * OpenMP threads, and the table. The layer above the analyses
 * (docs/dev/code.md "Layers"); MPI ranks are tpjb/sweep_mpi.h's.
 *
 * The results do not depend on how the points are shared: a solver
 * warm-starts along a chain only, and a resumed sweep solves again (without
 * recording) the done points of a chain that a later point's warm start
 * needs, so that it gives the results of an uninterrupted one. */
#ifndef TPJB_SWEEP_H
#define TPJB_SWEEP_H

#include <signal.h>

#include "tpjb/analysis.h"
#include "tpjb/io.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- The plan (plan.c) ------------------------------------------------
 * A plan of points: the product of every key's values (the last key
 * fastest), from the case's `sweep:` section and --sweep KEY=LIST specs
 * (LIST: "a,b,c" or "from:to:count"). Points are grouped in chains: runs
 * along the last key of at most TPJB_SWEEP_CHAIN points, the unit of warm
 * starting; chains do not depend on threads or ranks, so neither do the
 * results. */
#define TPJB_SWEEP_CHAIN 10
typedef struct tpjb_sweep tpjb_sweep;
int tpjb_sweep_create(const char *source, const char *const *sets,
                      int n_sets, const char *const *specs, int n_specs,
                      tpjb_ctx *ctx, tpjb_sweep **out);
void tpjb_sweep_destroy(tpjb_sweep **s);
/* The case's sweep: section checked as tpjb_sweep_create plans it (every
 * key, every value through the case reader, the number of points), with
 * the same messages; TPJB_SUCCESS when the case has none (tpjb check,
 * run, coeffs and stability: docs/user/input.md "sweep"). */
int tpjb_sweep_check_case(const char *source, const char *const *sets, int n_sets,
                          tpjb_ctx *ctx);
int tpjb_sweep_n_points(const tpjb_sweep *s);
int tpjb_sweep_n_keys(const tpjb_sweep *s);
const char *tpjb_sweep_key(const tpjb_sweep *s, int key);
int tpjb_sweep_n_chains(const tpjb_sweep *s);
void tpjb_sweep_chain(const tpjb_sweep *s, int chain, int *first,
                      int *n);
/* Coefficients in the table (the case's `sweep.coefficients: true` or
 * `tpjb sweep --coefficients`): each point also gets the 8 reduced
 * coefficients at its running speed (tpjb_dyncoef_compute and
 * tpjb_dyncoef_reduce at Omega = speed: what `tpjb coeffs` gives with its
 * default --freq 1x), the row columns Kxx_N_per_m .. Cyy_Ns_per_m. Part
 * of the plan (its hash): call before tpjb_sweep_prepare. */
void tpjb_sweep_set_coefficients(tpjb_sweep *s, int on);
int tpjb_sweep_coefficients(const tpjb_sweep *s);
/* 1 when points along a chain differ in an operating value only (the
 * bearing is kept and warm-started with tpjb_bearing_set_operating). */
int tpjb_sweep_warm(const tpjb_sweep *s);
/* The base case's output options. */
const tpjb_io_output *tpjb_sweep_output(const tpjb_sweep *s);
/* The checked case of point k; u: a unit system of the calling thread
 * (NULL: one is made). "KEY=VALUE, ..." of the point into label. */
int tpjb_sweep_point_case(const tpjb_sweep *s, int k, tpjb_units *u,
                          tpjb_case *out, tpjb_ctx *ctx);
void tpjb_sweep_point_label(const tpjb_sweep *s, int k, char *label,
                            size_t n);
/* ---- The folder (records.c) -------------------------------------------- */

/* DIR/sweep_plan.json: written, or compared with the one there. The
 * same plan (a resume): its point records are kept, tpjb's other files
 * removed, records not stamped with this plan's hash removed; another plan:
 * every file of tpjb's removed, the new plan written
 * (tpjb_sweep_dropped says what was not used). Call from one process,
 * holding the folder (f, from tpjb_io_folder_hold: a folder tpjb had not
 * written before is not cleared). */
int tpjb_sweep_prepare(const tpjb_sweep *s, const tpjb_io_folder *f,
                       const char *dir, tpjb_ctx *ctx);
/* After prepare: the point records found in DIR and not used (of another
 * plan, or damaged), and whether DIR held another plan (*other = 1). */
int tpjb_sweep_dropped(const tpjb_sweep *s, int *other);
/* The plan's hash (16 hex digits), stamped on every point record. */
const char *tpjb_sweep_plan_hash(const tpjb_sweep *s);
/* 1 when DIR/points/ holds the record of point k of this plan. */
int tpjb_sweep_point_done(const tpjb_sweep *s, const char *dir, int k);
/* The count of points of this plan recorded in DIR/points/. */
int tpjb_sweep_n_done(const tpjb_sweep *s, const char *dir);
/* Record point k (whole or not at all): its case, the solve's status, the
 * exit code a `tpjb run` of it would give, the message of a failure and
 * the result (NULL when there is none). */
int tpjb_sweep_record(const tpjb_sweep *s, const char *dir, int k,
                      const tpjb_case *c, int status, int exit_code,
                      const char *message, const tpjb_bearing_result *r,
                      tpjb_ctx *ctx);
/* ---- The table (table.c) ------------------------------------------------ */

/* The table of every recorded point: DIR/sweep.csv, DIR/sweep.json,
 * DIR/sweep.h5 (the base case's output.format: hdf5) and
 * (plot_formats != 0) the sweep plots; *n_missing points without a
 * record, *n_failed failed points, *worst the largest exit code. */
int tpjb_sweep_finish(const tpjb_sweep *s, const char *dir,
                      unsigned plot_formats, int *n_missing, int *n_failed,
                      int *worst, tpjb_ctx *ctx);


/* ---- The runner (runner.c) ----------------------------------------------
 * The points of one process's chains (chain q of n_chains is rank
 * q % nranks's), computed on OpenMP threads, each thread with its own
 * context, unit system, case and bearing (the library has no globals).
 * Along a chain the bearing is kept and warm-started
 * (tpjb_bearing_set_operating) when tpjb_sweep_warm(); a failed point
 * makes the next start cold. Every new point's record is written as soon
 * as it is computed (tpjb_sweep_record), with the exit code a `tpjb run`
 * of it would give (tpjb_analysis_exit_code). */
typedef struct {
  int rank, nranks;   /* this process's share of the chains (0, 1: all) */
  int threads;        /* OpenMP threads asked (0: OMP_NUM_THREADS or the
                         cores); capped by tpjb_sweep_threads */
  int max_points;     /* compute at most this many new points (0: all) */
  const volatile sig_atomic_t *stop; /* NULL, or: when nonzero, no new
                                        point is started */
  /* NULL, or called after each recorded point of rank 0 from one thread
   * with the count of recorded points (the ones found done included) */
  void (*progress)(void *user, int recorded);
  void *user;
} tpjb_sweep_run_params;
void tpjb_sweep_run_params_default(tpjb_sweep_run_params *p);

/* The thread count tpjb_sweep_run uses: the threads asked (0: OpenMP's
 * default), at most TPJB_SWEEP_THREADS_PER_CORE per core and at most one
 * per chain of this rank (the unit of work); 1 without OpenMP. What the
 * cap was made of into *info (may be NULL). */
#define TPJB_SWEEP_THREADS_PER_CORE 4
typedef struct {
  int asked;   /* threads asked (OpenMP's default when 0 was asked) */
  int cores;   /* processors OpenMP sees */
  int chains;  /* chains of this rank */
} tpjb_sweep_threads_info;
int tpjb_sweep_threads(const tpjb_sweep *s, int asked, int rank, int nranks,
                       tpjb_sweep_threads_info *info);

/* What tpjb_sweep_run did. */
typedef struct {
  int threads;     /* used */
  int computed;    /* new points computed and recorded */
  int recorded;    /* points of the plan recorded in DIR at the end, as
                      this process saw them */
  double wall;     /* s, the computation */
} tpjb_sweep_run_stats;

/* Compute this process's share of the points not yet recorded in DIR
 * (after tpjb_sweep_prepare). A point that fails is recorded with its
 * status and message and is not an error of the run. Returns
 * TPJB_SUCCESS, or TPJB_ERR_IO when a record could not be written (or
 * memory ran out; the message in ctx): the points in progress finish and
 * no new one starts. */
int tpjb_sweep_run(const tpjb_sweep *s, const char *dir,
                   const tpjb_sweep_run_params *p, tpjb_sweep_run_stats *stats,
                   tpjb_ctx *ctx);

/* DIR/sweep_run.json: how this run went (not part of the table: it
 * differs run to run; docs/user/sweep.md). */
typedef struct {
  int ranks, threads;
  int computed, recorded, failed;
  double wall_s;
} tpjb_sweep_run_info;
int tpjb_sweep_write_run_info(const char *dir, const tpjb_sweep_run_info *ri,
                              tpjb_ctx *ctx);

#ifdef __cplusplus
}
#endif
#endif
