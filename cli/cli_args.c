/* The arguments every case command shares (cli.h): [CASE], --set K=V
 * (or --set=K=V), -o DIR and --json, and the messages for a missing value
 * or an unknown option; the exit code of a status and the start of a
 * results folder, which every command uses (main.c only dispatches). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "tpjb/linalg.h"
#include "tpjb/sweep.h"

const char *cli_value(const char *cmd, int argc, char **argv, int *a) {
  if (*a + 1 >= argc) {
    fprintf(stderr, "tpjb %s: %s needs a value\n", cmd, argv[*a]);
    return NULL;
  }
  return argv[++*a];
}

int cli_common_arg(cli_args *o, int argc, char **argv, int *a) {
  const char *s = argv[*a], *v;
  if (!strcmp(s, "--json")) {
    o->json = 1;
  } else if (!strcmp(s, "--set") || !strcmp(s, "-o")) {
    if (!(v = cli_value(o->cmd, argc, argv, a))) return -1;
    if (s[1] == 'o') o->outdir = v;
    else o->sets[o->n_sets++] = v;
  } else if (!strncmp(s, "--set=", 6)) {
    o->sets[o->n_sets++] = s + 6;
  } else if (s[0] == '-' && s[1] != '\0') {
    return 0; /* the command's own option, or unknown */
  } else if (!o->source) {
    o->source = s;
  } else {
    fprintf(stderr, "tpjb %s: more than one case given ('%s')\n", o->cmd, s);
    return -1;
  }
  return 1;
}

int cli_unknown_option(const char *cmd, const char *opt) {
  fprintf(stderr, "tpjb %s: unknown option '%s' (try tpjb %s --help)\n", cmd,
          opt, cmd);
  return EXIT_USAGE;
}

void cli_print_read_warnings(const tpjb_case *c) {
  for (int i = 0; c && i < c->n_warnings && i < TPJB_CASE_MAX_WARNINGS; i++)
    fprintf(stderr, "%s\n", c->warnings[i].message);
}

int cli_case_open(const cli_args *o, tpjb_case *c, tpjb_io_output *oo,
                  tpjb_bearing **b, tpjb_ctx *ctx) {
  const char *source = o->source ? o->source : TPJB_IO_DEFAULT_CASE;
  const char *const *sets = o->sets;
  int st = oo ? tpjb_io_case_read_output(source, sets, o->n_sets, c, oo, ctx)
              : tpjb_io_case_read(source, sets, o->n_sets, c, ctx);
  if (st >= 0) st = tpjb_analysis_need_bearing(source, c, ctx);
  if (st >= 0) st = tpjb_sweep_check_case(source, sets, o->n_sets, ctx);
  if (st < 0) { /* the message names file, line, key */
    fprintf(stderr, "%s\n", tpjb_ctx_message(ctx));
    return cli_exit_code(st);
  }
  cli_print_read_warnings(c);
  st = tpjb_bearing_create(c, ctx, b);
  if (st < 0) {
    fprintf(stderr, "tpjb %s: %s\n", o->cmd, tpjb_ctx_message(ctx));
    return cli_exit_code(st);
  }
  return EXIT_OK;
}

int cli_print_json(const char *cmd, char *js, tpjb_ctx *ctx) {
  if (!js) {
    fprintf(stderr, "tpjb %s: %s\n", cmd, tpjb_ctx_message(ctx));
    return EXIT_INTERNAL;
  }
  printf("%s\n", js);
  free(js);
  return EXIT_OK;
}

int cli_parse(cli_args *o, const cli_opt *opts, int n_opts,
              void (*usage)(FILE *), int argc, char **argv) {
  for (int a = 1; a < argc; a++) {
    const char *s = argv[a];
    int r = cli_common_arg(o, argc, argv, &a);
    if (r < 0) return EXIT_USAGE;
    if (r > 0) continue;
    if (!strcmp(s, "--help") || !strcmp(s, "-h")) {
      usage(stdout);
      return CLI_HELPED;
    }
    int known = 0;
    for (int k = 0; k < n_opts; k++) {
      const cli_opt *q = &opts[k];
      const size_t len = strlen(q->name);
      if (strncmp(s, q->name, len) || (s[len] != '\0' && !(q->text && s[len] == '=')))
        continue;
      known = 1;
      if (!q->text) {
        *q->flag = q->value;
        continue;
      }
      const char *v = s[len] == '=' ? s + len + 1 : cli_value(o->cmd, argc, argv, &a);
      if (!v) return EXIT_USAGE;
      *q->text = v;
      break;
    }
    if (!known) return cli_unknown_option(o->cmd, s);
  }
  return EXIT_OK;
}

/* OpenBLAS's own call when the BLAS that LAPACK and CHOLMOD (opened on
 * first use, src/core/lazy.c) run with is OpenBLAS (Debian's libblas.so.3
 * alternative openblas-pthread); nothing with another BLAS. */
void cli_blas_single_thread(void) { tpjb__lazy_blas_threads(1); }

int cli_exit_code(int status) {
  return tpjb_analysis_exit_code(status);
}

int cli_folder_begin(const char *cmd, const char *dir, int clean,
                     tpjb_io_folder **f, tpjb_ctx *ctx) {
  char what[64];
  snprintf(what, sizeof what, "tpjb %s", cmd);
  int busy = 0;
  int st = tpjb_io_folder_hold(dir, what, 0, &busy, f, ctx);
  if (st && busy) {
    fprintf(stderr, "tpjb %s: %s: waiting for it to finish\n", cmd,
            tpjb_ctx_message(ctx));
    tpjb_ctx_clear(ctx);
    st = tpjb_io_folder_hold(dir, what, 1, NULL, f, ctx);
  }
  if (!st && clean) st = tpjb_io_folder_clean(*f, NULL, ctx);
  if (st) {
    fprintf(stderr, "tpjb %s: %s\n", cmd, tpjb_ctx_message(ctx));
    tpjb_io_folder_release(f);
    return cli_exit_code(st);
  }
  return EXIT_OK;
}
