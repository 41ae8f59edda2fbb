/* tpjb check CASE [--set KEY=VALUE ...]: validate the input only.
 * On error stderr carries exactly the message line; exit 2. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "tpjb/sweep.h"

static void check_usage(FILE *out) {
  fprintf(out, "usage: tpjb check CASE [--set KEY=VALUE ...]\n"
               "Reads and checks the case; prints the first error as\n"
               "FILE:LINE:COL: key.path: message and exits 2.\n");
}

/* A rotor case: what it holds (sections, beam elements of the mesh, the
 * supports by kind); 1 when printed, 0 when the case is not a rotor case. */
static int print_rotor(const char *source, const char *const *sets,
                       int n_sets, tpjb_ctx *ctx) {
  tpjb_io_rotor_case *rc = calloc(1, sizeof *rc);
  if (!rc) return 0;
  if (tpjb_io_rotor_read(source, sets, n_sets, rc, ctx) != 0) {
    tpjb_ctx_clear(ctx);
    free(rc);
    return 0;
  }
  const tpjb_rotor_params *p = &rc->rotor;
  int kinds[4] = {0, 0, 0, 0};
  for (int i = 0; i < p->n_supports; i++)
    if ((int)p->supports[i].kind >= 0 && (int)p->supports[i].kind < 4)
      kinds[p->supports[i].kind]++;
  tpjb_rotor *rot = NULL;
  int elements = 0;
  if (tpjb_rotor_create(p, ctx, &rot) == 0)
    elements = tpjb_rotor_n_nodes(rot) - 1;
  else
    for (int i = 0; i < p->n_sections; i++)
      elements += p->sections[i].elements;
  tpjb_rotor_destroy(&rot);
  tpjb_ctx_clear(ctx);
  static const char *const names[4] = {"constant coefficients",
                                       "coefficient tables",
                                       "tpjb bearing cases", "rigid"};
  char sup[200];
  size_t j = 0;
  sup[0] = '\0';
  for (int k = 0; k < 4; k++)
    if (kinds[k] && j < sizeof sup)
      j += (size_t)snprintf(sup + j, sizeof sup - j, "%s%d %s",
                            j ? ", " : "", kinds[k], names[k]);
  printf("%s: ok (%s, rotor: %d sections, %d elements, %d discs, %d "
         "bearings: %s)\n",
         source, rc->name, p->n_sections, elements, p->n_discs,
         p->n_supports, j ? sup : "none");
  free(rc);
  return 1;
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
  /* the sweep: section as tpjb sweep would plan it (a typo in its keys or
   * a bad value is refused here, not only when the sweep starts) */
  if (st >= 0) st = tpjb_sweep_check_case(source, sets, n_sets, ctx);
  if (st < 0) {
    fprintf(stderr, "%s\n", tpjb_ctx_message(ctx));
    rc = cli_exit_code(st);
  } else {
    cli_print_read_warnings(c);
    if (!print_rotor(source, sets, n_sets, ctx))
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
