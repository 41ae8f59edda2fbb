/* tpjb plot DIR [--png] [--svg] [--report]: redraw the plots of a saved
 * results folder (and its report) from the folder's files. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

static void plot_usage(FILE *out) {
  fprintf(out,
          "usage: tpjb plot DIR [--png] [--svg] [--report]\n"
          "  DIR       a results folder of tpjb run -o DIR (summary.json, padN.csv)\n"
          "  --png     PNG files only (default: PNG and SVG)\n"
          "  --svg     SVG files only\n"
          "  --report  also write DIR/report.html (rewritten anyway when present)\n"
          "Writes DIR/plots/*.png|svg. A sweep folder (tpjb sweep -o DIR: sweep_plan.json,\n"
          "sweep.json) gets its sweep plots redrawn from sweep.json (no report).\n"
          "A rotor folder (tpjb rotor -o DIR) gets the rotor plots (Campbell diagram,\n"
          "critical speed map, mode shapes, Bode plots, orbits; no report).\n");
}

/* ---- folder kind: rotor (tpjb rotor -o DIR, recognised by summary.json
 * "kind": "rotor" or rotor_nodes.csv): the rotor plots only ---- */
static int plot_rotor_folder(const char *dir, unsigned formats, int report) {
  if (report) {
    fprintf(stderr, "tpjb plot: --report: %s is a rotor results folder (no report; "
                    "its plots go to %s/plots/)\n", dir, dir);
    return EXIT_USAGE;
  }
  tpjb_ctx *ctx = NULL;
  if (tpjb_ctx_create(NULL, &ctx)) return EXIT_INTERNAL;
  int st = tpjb_io_write_rotor_plots(dir, formats, ctx), rc = EXIT_OK;
  if (st) {
    fprintf(stderr, "tpjb plot: %s\n", tpjb_ctx_message(ctx));
    rc = cli_exit_code(st);
  } else {
    printf("rotor plots written to %s/plots/\n", dir);
  }
  tpjb_ctx_destroy(&ctx);
  return rc;
}
/* ---- end of the rotor block ---- */

/* ---- folder kind: sweep (tpjb sweep -o DIR, recognised by
 * sweep_plan.json or sweep.json): the sweep plots from sweep.json ---- */
static int plot_sweep_folder(const char *dir, unsigned formats, int report) {
  if (report) {
    fprintf(stderr, "tpjb plot: --report: %s is a sweep folder (no report; "
                    "its plots go to %s/plots/)\n", dir, dir);
    return EXIT_USAGE;
  }
  tpjb_ctx *ctx = NULL;
  if (tpjb_ctx_create(NULL, &ctx)) return EXIT_INTERNAL;
  int st = tpjb_io_write_sweep_folder_plots(dir, formats, ctx), rc = EXIT_OK;
  if (st) {
    fprintf(stderr, "tpjb plot: %s\n", tpjb_ctx_message(ctx));
    rc = cli_exit_code(st);
  } else {
    printf("sweep plots written to %s/plots/\n", dir);
  }
  tpjb_ctx_destroy(&ctx);
  return rc;
}
/* ---- end of the sweep block ---- */

int cmd_plot(int argc, char **argv) {
  const char *dir = NULL;
  unsigned formats = 0;
  int report = 0;
  for (int a = 1; a < argc; a++) {
    const char *s = argv[a];
    if (!strcmp(s, "--help") || !strcmp(s, "-h")) {
      plot_usage(stdout);
      return EXIT_OK;
    } else if (!strcmp(s, "--png")) {
      formats |= TPJB_PLOT_PNG;
    } else if (!strcmp(s, "--svg")) {
      formats |= TPJB_PLOT_SVG;
    } else if (!strcmp(s, "--report")) {
      report = 1;
    } else if (s[0] == '-' && s[1]) {
      fprintf(stderr, "tpjb plot: unknown option '%s'\n", s);
      return EXIT_USAGE;
    } else if (!dir) {
      dir = s;
    } else {
      fprintf(stderr, "tpjb plot: more than one folder given ('%s')\n", s);
      return EXIT_USAGE;
    }
  }
  if (!dir) {
    fprintf(stderr, "tpjb plot: no results folder given (tpjb plot DIR)\n");
    return EXIT_USAGE;
  }
  const char *other = tpjb_io_folder_unplotted(dir);
  if (other) { /* not "summary.json: pads: expected a list of 1 to 16 pads" */
    fprintf(stderr,
            "tpjb plot: %s is a results folder of tpjb %s, which tpjb plot does "
            "not redraw (its plots are drawn by the command: tpjb %s CASE -o %s "
            "--plots)\n",
            dir, other, other, dir);
    return EXIT_USAGE;
  }
  if (tpjb_io_is_rotor_folder(dir)) /* rotor block (above) */
    return plot_rotor_folder(dir, formats, report);
  if (tpjb_io_is_sweep_folder(dir)) /* sweep block (above) */
    return plot_sweep_folder(dir, formats, report);
  tpjb_ctx *ctx = NULL;
  if (tpjb_ctx_create(NULL, &ctx)) return EXIT_INTERNAL;
  int st = tpjb_io_write_plots(dir, formats, ctx);
  /* ---- folder kind: coefficients (tpjb coeffs -o DIR, recognised by
   * coefficients.csv or speed_table.csv): also the coefficient plots ---- */
  if (st == 0 && tpjb_io_is_coeffs_folder(dir))
    st = tpjb_io_write_coeffs_plots(dir, formats, ctx);
  /* ---- end of the coefficients block ---- */
  char path[4096];
  snprintf(path, sizeof path, "%s/report.html", dir);
  if (st == 0 && (report || access(path, F_OK) == 0))
    st = tpjb_io_write_report(dir, ctx);
  int rc = EXIT_OK;
  if (st) {
    fprintf(stderr, "tpjb plot: %s\n", tpjb_ctx_message(ctx));
    rc = cli_exit_code(st);
  } else {
    printf("plots written to %s/plots/\n", dir);
  }
  tpjb_ctx_destroy(&ctx);
  return rc;
}
