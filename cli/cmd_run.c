/* tpjb run [CASE] [--set KEY=VALUE ...] [-o DIR] [--json] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static void run_usage(FILE *out) {
  fprintf(out,
          "usage: tpjb run [CASE] [--set KEY=VALUE ...] [-o DIR] [--json]\n"
          "  CASE      YAML file or built-in case name (default %s)\n"
          "  --set     override an input value by its dotted key path\n"
          "  -o DIR    write DIR/summary.json and DIR/padN.csv\n"
          "  --json    print the summary document on stdout (nothing else)\n"
          "  --plots   with -o: DIR/plots/*.png|svg (PLplot)\n"
          "  --vtk     with -o: DIR/paraview/padN_film.vts and DIR/results.pvd (ParaView)\n"
          "  --report  with -o: DIR/report.html (self-contained; draws the PNG plots)\n"
          "  --hdf5    with -o: DIR/results.h5 (as output.format: hdf5)\n"
          "  --all     with -o: plots, VTK and report\n",
          TPJB_IO_DEFAULT_CASE);
}

int cmd_run(int argc, char **argv) {
  const char *outdir = NULL;
  int json = 0, rc = EXIT_OK;
  tpjb_io_output oo = {TPJB_FORMAT_CSV, 0, 0, 0}, flags = oo; /* issue 6 */
  const char **sets = calloc((size_t)argc + 1, sizeof *sets);
  if (!sets) return EXIT_INTERNAL;
  cli_args o = {"run", NULL, NULL, sets, 0, 0};
  int hdf5 = 0;
  const cli_opt opts[] = {{"--plots", &flags.plots, 1, NULL},
                          {"--vtk", &flags.vtk, 1, NULL},
                          {"--report", &flags.report, 1, NULL},
                          {"--hdf5", &hdf5, 1, NULL},
                          {"--all", &flags.plots, 1, NULL},
                          {"--all", &flags.vtk, 1, NULL},
                          {"--all", &flags.report, 1, NULL}};
  rc = cli_parse(&o, opts, (int)(sizeof opts / sizeof *opts), run_usage, argc, argv);
  if (rc != EXIT_OK) {
    free(sets);
    return rc == CLI_HELPED ? EXIT_OK : rc;
  }
  if (hdf5) flags.format = TPJB_FORMAT_HDF5;
  outdir = o.outdir;
  json = o.json;
  if (!outdir && (flags.plots || flags.vtk || flags.report || flags.format)) {
    fprintf(stderr, "tpjb run: --plots, --vtk, --report, --hdf5 and --all need -o DIR\n");
    free(sets);
    return EXIT_USAGE;
  }
  tpjb_ctx *ctx = NULL;
  if (tpjb_ctx_create(NULL, &ctx)) {
    free(sets);
    return EXIT_INTERNAL;
  }
  tpjb_case *c = malloc(sizeof *c);
  tpjb_bearing_result *res = calloc(1, sizeof *res);
  tpjb_bearing *b = NULL;
  if (!c || !res) {
    rc = EXIT_INTERNAL;
    goto done;
  }
  if ((rc = cli_case_open(&o, c, &oo, &b, ctx)) != EXIT_OK) goto done;
  int st = tpjb_analysis_run(c, b, res, ctx);
  if (st < 0 && st != TPJB_ERR_NOT_CONVERGED) {
    fprintf(stderr, "tpjb run: %s: %s\n", tpjb_strerror(st), tpjb_ctx_message(ctx));
    rc = cli_exit_code(st);
    goto done;
  }
  if (st == TPJB_ERR_NOT_CONVERGED)
    fprintf(stderr, "tpjb run: %s: %s\n", tpjb_strerror(st), tpjb_ctx_message(ctx));
  else if (st > 0) /* a warning: the results stand, the user must see it */
    fprintf(stderr, "tpjb run: warning: %s\n", tpjb_ctx_message(ctx));
  rc = cli_exit_code(st);
  /* design warnings (docs/user/output.md "Warnings"): on the terminal and
     in the summary; a physically meaningless result is exit 4 */
  tpjb_warnings_print(stderr, "tpjb run: ", &res->warnings);
  if (tpjb_warnings_fatal(&res->warnings) >= 0 && rc == EXIT_OK) rc = EXIT_NO_SOLUTION;
  {
    if (outdir) {
      /* issue 6: what -o DIR gets from the flags or the case's output: */
      oo.plots |= flags.plots;
      oo.vtk |= flags.vtk;
      oo.report |= flags.report;
      if (flags.format) oo.format = flags.format;
      tpjb_io_folder *folder = NULL;
      int fr = cli_folder_begin("run", outdir, 1, &folder, ctx);
      int so = fr == EXIT_OK ? tpjb_analysis_write_run(outdir, c, b, res, &oo, ctx)
                             : TPJB_ERR_IO;
      tpjb_io_folder_release(&folder);
      if (so < 0) {
        if (fr == EXIT_OK) fprintf(stderr, "tpjb run: %s\n", tpjb_ctx_message(ctx));
        /* the folder does not hold what the exit code would promise */
        rc = fr != EXIT_OK ? fr : cli_exit_code(so);
        outdir = NULL;
      }
    }
    if (json) {
      if (cli_print_json("run", tpjb_io_summary_json(c, res, ctx), ctx) != EXIT_OK)
        rc = EXIT_INTERNAL;
    } else {
      tpjb_io_summary_print(stdout, c, res);
      if (outdir) printf("  results written to %s/\n", outdir);
    }
  }
done:
  tpjb_bearing_destroy(&b);
  free(res);
  free(c);
  free(sets);
  tpjb_ctx_destroy(&ctx);
  return rc;
}
