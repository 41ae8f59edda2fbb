/* tpjb check CASE [--set KEY=VALUE ...]: validate the input only.
 * On error stderr carries exactly the message line; exit 2. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

static void check_usage(FILE *out) {
  fprintf(out, "usage: tpjb check CASE [--set KEY=VALUE ...]\n"
               "Reads and checks the case; prints the first error as\n"
               "FILE:LINE:COL: key.path: message and exits 2.\n");
}

int cmd_check(int argc, char **argv) {
  const char **sets = calloc((size_t)argc + 1, sizeof *sets);
  int rc = EXIT_OK;
  if (!sets) return EXIT_INTERNAL;
  cli_args o = {"check", NULL, NULL, sets, 0, 0};
  rc = cli_parse(&o, NULL, 0, check_usage, argc, argv);
  if (rc == EXIT_OK && (o.outdir || o.json)) {
    fprintf(stderr, "tpjb check: -o and --json do not apply (check writes nothing)\n");
    rc = EXIT_USAGE;
  }
  if (rc == EXIT_OK && !o.source) {
    fprintf(stderr, "usage: tpjb check CASE [--set KEY=VALUE ...]\n");
    rc = EXIT_USAGE;
  }
  if (rc != EXIT_OK) {
    free(sets);
    return rc == CLI_HELPED ? EXIT_OK : rc;
  }
  const char *source = o.source;
  const int n_sets = o.n_sets;
  tpjb_ctx *ctx = NULL;
  if (tpjb_ctx_create(NULL, &ctx)) {
    free(sets);
    return EXIT_INTERNAL;
  }
  tpjb_case *c = malloc(sizeof *c);
  int st = c ? tpjb_io_case_read(source, sets, n_sets, c, ctx) : TPJB_ERR_NOMEM;
  if (st < 0) {
    fprintf(stderr, "%s\n", tpjb_ctx_message(ctx));
    rc = cli_exit_code(st);
  } else {
    printf("%s: ok (%s, %d pads, model %s)\n", source, c->name,
           c->bearing.n_pads,
           c->model.level == TPJB_LEVEL_HD ? "hd"
           : c->model.level == TPJB_LEVEL_THD ? "thd" : "tehd");
  }
  free(c);
  free(sets);
  tpjb_ctx_destroy(&ctx);
  return rc;
}
