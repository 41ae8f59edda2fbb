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
          "  --vtk     with -o: DIR/vtk/padN_film.vts and DIR/results.pvd (ParaView)\n"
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
  for (int a = 1; a < argc; a++) {
    const char *s = argv[a];
    int r = cli_common_arg(&o, argc, argv, &a);
    if (r < 0) {
      free(sets);
      return EXIT_USAGE;
    } else if (r > 0) {
      continue;
    } else if (!strcmp(s, "--help") || !strcmp(s, "-h")) {
      run_usage(stdout);
      free(sets);
      return EXIT_OK;
    } else if (!strcmp(s, "--plots")) {
      flags.plots = 1;
    } else if (!strcmp(s, "--vtk")) {
      flags.vtk = 1;
    } else if (!strcmp(s, "--report")) {
      flags.report = 1;
    } else if (!strcmp(s, "--hdf5")) {
      flags.format = TPJB_FORMAT_HDF5;
    } else if (!strcmp(s, "--all")) {
      flags.plots = flags.vtk = flags.report = 1;
    } else {
      free(sets);
      return cli_unknown_option("run", s);
    }
  }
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
  int st = tpjb_bearing_solve_static(b, ctx, res);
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
  {
    char msg[1024];
    snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
    if (outdir) {
      int so = tpjb_io_write_results(outdir, c, b, res, ctx);
      /* issue 6: case.json, then what -o DIR gets from flags or output: */
      oo.plots |= flags.plots;
      oo.vtk |= flags.vtk;
      oo.report |= flags.report;
      if (flags.format) oo.format = flags.format;
      if (so >= 0) so = tpjb_io_write_case(outdir, c, ctx);
      if (so >= 0 && oo.format == TPJB_FORMAT_HDF5)
        so = tpjb_io_write_hdf5(outdir, c, b, res, ctx);
      if (so >= 0 && oo.vtk) so = tpjb_io_write_vtk(outdir, c, b, res, ctx);
      if (so >= 0 && oo.plots) so = tpjb_io_write_plots(outdir, 0, ctx);
      if (so >= 0 && oo.report) so = tpjb_io_write_report(outdir, ctx);
      if (so < 0) {
        fprintf(stderr, "tpjb run: %s\n", tpjb_ctx_message(ctx));
        if (rc == EXIT_OK) rc = cli_exit_code(so);
      }
    }
    if (json) {
      char *js = tpjb_io_summary_json(c, res, ctx);
      if (js) {
        printf("%s\n", js);
        free(js);
      } else {
        rc = EXIT_INTERNAL;
      }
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
