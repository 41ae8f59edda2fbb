/* tpjb stability [CASE] [--set KEY=VALUE ...] [--mass KG] [--freq LIST]
 *                [--onset | --no-onset] [--range LO,HI] [--massless-pads]
 *                [-o DIR] [--json]
 * Rigid symmetric rotor on two identical bearings (docs/theory/
 * coefficients.md D9-D13): damped eigenvalues with the full pad degrees of
 * freedom, log decrements, whirl frequency ratio, the reduced-coefficient
 * approach at several whirl frequencies, and the onset speed. The library
 * computes and writes, in its order (tpjb_analysis_stability_run, defaults
 * included); this file parses, holds the folder, prints and picks the
 * exit code. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "tpjb/sweep.h"

static void stability_usage(FILE *out) {
  fprintf(out,
          "usage: tpjb stability [CASE] [--set KEY=VALUE ...] [--mass KG] [--freq LIST]\n"
          "                      [--onset | --no-onset] [--range LO,HI] [--massless-pads]\n"
          "                      [-o DIR] [--json]\n"
          "  CASE            YAML file or built-in case name (default %s)\n"
          "  --mass KG       rotor mass (kg, or with a unit); each bearing carries\n"
          "                  half; default 2 |load| / g (a horizontal rotor)\n"
          "  --freq LIST     whirl frequencies of the reduced-coefficient table (log\n"
          "                  decrement against whirl frequency): ratios (0.5x), Hz or\n"
          "                  with a unit; default 0.25x,0.5x,0.75x,1x,1.5x,2x\n"
          "  --onset         search the onset speed of instability (default for\n"
          "                  fixed-geometry bearings); --no-onset skips it\n"
          "  --range LO,HI   speed range of the search (Hz or with units; default the\n"
          "                  case speed / 20 to x 20)\n"
          "  --massless-pads leave the pad inertia out\n"
          "  -o DIR          write DIR/summary.json, padN.csv, modes.csv\n"
          "  --json          print the summary document on stdout (nothing else)\n",
          TPJB_IO_DEFAULT_CASE);
}

/* What the analysis reports after each step (tpjb_analysis_stability_run):
 * printed in order; the folder held before the first file; the exit code
 * of the failures. */
typedef struct {
  tpjb_ctx *ctx;
  tpjb_io_folder **folder;
  int rc;
  int written; /* every file written */
} steps;

static int step(void *user, tpjb_analysis_stability_step s, int status, const char *msg) {
  steps *sp = user;
  switch (s) {
  case TPJB_STABILITY_POINT:
    if (status < 0)
      fprintf(stderr, "tpjb stability: %s: %s\n", tpjb_strerror(status), msg);
    else if (msg)
      fprintf(stderr, "tpjb stability: note: %s\n", msg);
    return 0;
  case TPJB_STABILITY_FOLDER: { /* the pad fields come first */
    int fr = cli_folder_begin("stability", msg, 1, sp->folder, sp->ctx);
    if (fr != EXIT_OK) sp->rc = fr, sp->written = 0;
    return fr;
  }
  case TPJB_STABILITY_RESULTS:
  case TPJB_STABILITY_FILES:
    if (status < 0) {
      fprintf(stderr, "tpjb stability: %s\n", msg);
      if (s == TPJB_STABILITY_RESULTS || sp->rc != EXIT_INTERNAL) sp->rc = cli_exit_code(status);
      sp->written = 0;
    }
    return 0;
  case TPJB_STABILITY_ONSET:
    if (status < 0) {
      fprintf(stderr, "tpjb stability: onset search: %s: %s\n", tpjb_strerror(status), msg);
      sp->rc = cli_exit_code(status);
    }
    return 0;
  }
  return 0;
}

int cmd_stability(int argc, char **argv) {
  const char *source = NULL, *outdir = NULL, *mass_text = NULL, *range_text = NULL;
  const char *freq_text = NULL; /* the library's default list */
  int json = 0, n_sets = 0, rc = EXIT_OK, massless = 0, onset_flag = -1;
  const char **sets = calloc((size_t)argc + 1, sizeof *sets);
  double freq[CLI_MAX_LIST], range[CLI_MAX_LIST];
  int ratio[CLI_MAX_LIST], nf = 0, nr = 0;
  if (!sets) return EXIT_INTERNAL;
  cli_args o = {"stability", NULL, NULL, sets, 0, 0};
  const cli_opt opts[] = {{"--massless-pads", &massless, 1, NULL},
                          {"--onset", &onset_flag, 1, NULL},
                          {"--no-onset", &onset_flag, 0, NULL},
                          {"--freq", NULL, 0, &freq_text},
                          {"--mass", NULL, 0, &mass_text},
                          {"--range", NULL, 0, &range_text}};
  rc = cli_parse(&o, opts, (int)(sizeof opts / sizeof *opts), stability_usage, argc, argv);
  if (rc != EXIT_OK) {
    free(sets);
    return rc == CLI_HELPED ? EXIT_OK : rc;
  }
  source = o.source;
  outdir = o.outdir;
  json = o.json;
  n_sets = o.n_sets;
  const int freq_given = freq_text != NULL;
  if (freq_given) rc = cli_parse_list("--freq", freq_text, 1, freq, ratio, CLI_MAX_LIST, &nf);
  if (rc == EXIT_OK && range_text) {
    rc = cli_parse_list("--range", range_text, 0, range, NULL, CLI_MAX_LIST, &nr);
    if (rc == EXIT_OK && (nr != 2 || !(range[1] > range[0]))) {
      fprintf(stderr, "tpjb stability: --range: two speeds LO,HI with LO < HI\n");
      rc = EXIT_USAGE;
    }
  }
  if (rc != EXIT_OK) {
    free(sets);
    return rc;
  }
  if (!source) source = TPJB_IO_DEFAULT_CASE;

  tpjb_ctx *ctx = NULL;
  if (tpjb_ctx_create(NULL, &ctx)) {
    free(sets);
    return EXIT_INTERNAL;
  }
  double rotor_mass = 0.0;
  if (mass_text) {
    tpjb_units *u = NULL;
    int su = tpjb_units_create(ctx, &u);
    if (su == 0) su = tpjb_units_convert(u, mass_text, TPJB_QTY_MASS, &rotor_mass, ctx);
    tpjb_units_destroy(&u);
    if (su < 0 || !(rotor_mass > 0.0) || !isfinite(rotor_mass)) {
      fprintf(stderr, "tpjb stability: --mass %s: %s\n", mass_text,
              su < 0 ? tpjb_ctx_message(ctx) : "must be > 0");
      tpjb_ctx_destroy(&ctx);
      free(sets);
      return EXIT_USAGE;
    }
  }
  tpjb_case *c = malloc(sizeof *c);
  tpjb_bearing *b = NULL;
  tpjb_io_folder *folder = NULL;
  tpjb_analysis_stability *an = NULL;
  tpjb_analysis_stability_request rq;
  tpjb_analysis_stability_request_default(&rq);
  rq.rotor_mass = mass_text ? rotor_mass : 0.0; /* 0: the library's 2 |W| / g */
  if (freq_given) {
    rq.freq = freq;
    rq.ratio = ratio;
    rq.n_freq = nf;
  }
  rq.onset = onset_flag;
  if (nr == 2) {
    rq.speed_min = range[0];
    rq.speed_max = range[1];
  }
  rq.massless_pads = massless;
  int st = c ? tpjb_io_case_read(source, sets, n_sets, c, ctx) : TPJB_ERR_NOMEM;
  if (st >= 0) st = tpjb_analysis_need_bearing(source, c, ctx);
  if (st >= 0) st = tpjb_sweep_check_case(source, sets, n_sets, ctx);
  if (st < 0) {
    fprintf(stderr, "%s\n", tpjb_ctx_message(ctx));
    rc = cli_exit_code(st);
    goto done;
  }
  cli_print_read_warnings(c);
  st = tpjb_bearing_create(c, ctx, &b);
  if (st < 0) {
    fprintf(stderr, "tpjb stability: %s: %s\n", tpjb_strerror(st), tpjb_ctx_message(ctx));
    rc = cli_exit_code(st);
    goto done;
  }
  steps sp = {ctx, &folder, EXIT_OK, 1};
  st = tpjb_analysis_stability_run(c, b, &rq, outdir, step, &sp, &an, ctx);
  if (st < 0) {
    rc = cli_exit_code(st);
    goto done;
  }
  rc = sp.rc;
  if (!sp.written) outdir = NULL; /* not "results written" */
  const tpjb_io_stability *doc = tpjb_analysis_stability_doc(an);
  /* design warnings of the operating point (docs/user/output.md "Warnings") */
  if (doc->res) tpjb_warnings_print(stderr, "tpjb stability: ", &doc->res->warnings);
  tpjb_io_folder_release(&folder);
  if (json) {
    if (cli_print_json("stability", tpjb_io_stability_json(doc, ctx), ctx) != EXIT_OK)
      rc = EXIT_INTERNAL;
  } else {
    tpjb_io_stability_print(stdout, doc);
    if (outdir) printf("  results written to %s/\n", outdir);
  }
done:
  tpjb_io_folder_release(&folder);
  tpjb_analysis_stability_destroy(&an);
  tpjb_bearing_destroy(&b);
  free(c);
  free(sets);
  tpjb_ctx_destroy(&ctx);
  return rc;
}
