/* tpjb transient CASE [--set KEY=VALUE ...] [-o DIR] [--json] [--resume]
 *                     [--plots]
 * The mechanical transient of the case's transient: section
 * (tpjb_analysis_transient_run computes and writes DIR/transient.h5 and
 * DIR/checkpoint as it goes; --plots draws from transient.h5 at the
 * end); this file parses, holds the folder, catches
 * SIGINT (stop at the next sample, the files at the last checkpoint),
 * shows the progress, writes the summary and picks the exit code. */
#define _POSIX_C_SOURCE 200809L
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "tpjb/sweep.h"

static void transient_usage(FILE *out) {
  fprintf(out,
          "usage: tpjb transient CASE [--set KEY=VALUE ...] [-o DIR [--plots]] [--json] [--resume]\n"
          "  CASE      YAML file or built-in case name with a transient: section\n"
          "            (e.g. florence-five-pad-transient)\n"
          "  --set     override an input value (transient.duration=\"0.2 s\", ...)\n"
          "  -o DIR    write DIR/transient.h5 as the run goes, DIR/checkpoint after\n"
          "            each checkpoint interval, DIR/summary.json at the end\n"
          "  --json    print the summary document on stdout (nothing else)\n"
          "  --resume  with -o DIR: continue from DIR/checkpoint (same case)\n"
          "  --plots   with -o DIR: DIR/plots/ orbits, time traces, pad tilts and,\n"
          "            when the speed varies, a waterfall (.png, .svg)\n"
          "Ctrl-C stops at the next sample with the files at the last checkpoint\n"
          "(exit %d); --resume continues from there.\n",
          EXIT_INTERRUPTED);
}

static volatile int interrupted = 0;
static void on_sigint(int sig) {
  (void)sig;
  interrupted = 1;
}

static void on_progress(void *user, double t, double duration) {
  cli_progress *p = user;
  cli_progress_update(p, duration > 0 ? (int)(1000.0 * t / duration + 1e-9) : 1000);
}

int cmd_transient(int argc, char **argv) {
  int rc = EXIT_OK, resume = 0, plots = 0;
  const char **sets = calloc((size_t)argc + 1, sizeof *sets);
  if (!sets) return EXIT_INTERNAL;
  cli_args o = {"transient", NULL, NULL, sets, 0, 0};
  const cli_opt opts[] = {{"--resume", &resume, 1, NULL}, {"--plots", &plots, 1, NULL}};
  rc = cli_parse(&o, opts, (int)(sizeof opts / sizeof *opts), transient_usage, argc, argv);
  if (rc != EXIT_OK) {
    free(sets);
    return rc == CLI_HELPED ? EXIT_OK : rc;
  }
  if (!o.source) {
    fprintf(stderr, "tpjb transient: give a case with a transient: section (e.g. "
                    "florence-five-pad-transient)\n");
    free(sets);
    return EXIT_USAGE;
  }
  if (plots && !o.outdir) {
    fprintf(stderr, "tpjb transient: --plots needs -o DIR\n");
    free(sets);
    return EXIT_USAGE;
  }
  if (resume && !o.outdir) {
    fprintf(stderr, "tpjb transient: --resume needs -o DIR (the folder of the run)\n");
    free(sets);
    return EXIT_USAGE;
  }
  tpjb_ctx *ctx = NULL;
  if (tpjb_ctx_create(NULL, &ctx)) {
    free(sets);
    return EXIT_INTERNAL;
  }
  tpjb_case *c = malloc(sizeof *c);
  tpjb_io_transient *t = malloc(sizeof *t);
  tpjb_io_folder *folder = NULL;
  tpjb_analysis_transient *an = NULL;
  tpjb_analysis_transient_rotor *anr = NULL;
  tpjb_analysis_transient_thermal *ant = NULL;
  tpjb_analysis_transient_thermal_rotor *antr = NULL;
  tpjb_io_rotor_case *rcase = NULL;
  cli_progress prog;
  int prog_on = 0;
  struct sigaction old_sa, sa;
  int sig_set = 0;
  if (!c || !t) {
    rc = EXIT_INTERNAL;
    goto done;
  }
  int st = tpjb_io_case_read_transient(o.source, o.sets, o.n_sets, c, t, ctx);
  if (st >= 0 && !t->rotor_case)
    st = tpjb_sweep_check_case(o.source, o.sets, o.n_sets, ctx);
  if (st < 0) {
    fprintf(stderr, "%s\n", tpjb_ctx_message(ctx));
    rc = cli_exit_code(st);
    goto done;
  }
  cli_print_read_warnings(c);
  if (o.outdir && (rc = cli_folder_begin("transient", o.outdir, !resume, &folder, ctx)))
    goto done;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  sig_set = sigaction(SIGINT, &sa, &old_sa) == 0;
  tpjb_analysis_transient_request rq;
  tpjb_analysis_transient_request_default(&rq);
  rq.dir = o.outdir;
  rq.resume = resume;
  rq.stop = &interrupted;
  /* a bar on a terminal only (no lines in logs and pipes) */
  cli_progress_start(&prog, "transient", 1000, 0,
                     isatty(fileno(stderr)) ? CLI_PROGRESS_BAR : CLI_PROGRESS_OFF, stderr);
  prog_on = 1;
  rq.progress = on_progress;
  rq.user = &prog;
  if (t->rotor_case) { /* the rotor on its bearings */
    rcase = calloc(1, sizeof *rcase);
    st = rcase ? tpjb_io_rotor_read(o.source, o.sets, o.n_sets, rcase, ctx) : TPJB_ERR_NOMEM;
    if (st >= 0 && t->thermal.on) /* its bearings' thermal transient */
      st = tpjb_analysis_transient_thermal_rotor_run(rcase, t, &rq, &antr, ctx);
    else if (st >= 0)
      st = tpjb_analysis_transient_rotor_run(rcase, t, &rq, &anr, ctx);
  } else if (t->thermal.on) { /* the thermal transient */
    st = tpjb_analysis_transient_thermal_run(c, t, &rq, &ant, ctx);
  } else {
    st = tpjb_analysis_transient_run(c, t, &rq, &an, ctx);
  }
  cli_progress_end(&prog);
  prog_on = 0;
  const tpjb_io_transient_doc *doc =
      anr    ? tpjb_analysis_transient_rotor_doc(anr)
      : antr ? tpjb_analysis_transient_thermal_rotor_doc(antr)
      : ant  ? tpjb_analysis_transient_thermal_doc(ant)
             : tpjb_analysis_transient_doc(an);
  if (st < 0) {
    fprintf(stderr, "tpjb transient: %s: %s\n", tpjb_strerror(st), tpjb_ctx_message(ctx));
    rc = cli_exit_code(st);
    if (st != TPJB_ERR_NO_SOLUTION && st != TPJB_ERR_NOT_CONVERGED) goto done;
    if (!doc || doc->samples <= 0) goto done;
  }
  if (o.outdir && doc) {
    int so = tpjb_io_write_transient_summary(o.outdir, doc, ctx);
    if (so == 0 && !rcase) so = tpjb_io_write_case(o.outdir, c, ctx);
    if (so == 0 && plots && doc->samples > 1)
      so = tpjb_io_write_transient_plots_layout(o.outdir, doc->lay, 0, ctx);
    if (so < 0) {
      fprintf(stderr, "tpjb transient: %s\n", tpjb_ctx_message(ctx));
      if (rc == EXIT_OK) rc = cli_exit_code(so);
    }
  }
  if (doc && doc->stopped && st >= 0) { /* interrupted (a failure said why above) */
    fprintf(stderr,
            "tpjb transient: interrupted; the results stay at the last checkpoint, t = "
            "%.6g s (%ld samples)%s%s%s\n",
            doc->simulated, doc->samples > 0 ? doc->samples : 0,
            o.outdir ? ": continue with  tpjb transient " : "", o.outdir ? o.source : "",
            o.outdir ? " -o DIR --resume" : "");
    if (rc == EXIT_OK) rc = EXIT_INTERRUPTED;
  }
  if (o.json && doc) {
    if (cli_print_json("transient", tpjb_io_transient_json(doc, ctx), ctx) != EXIT_OK)
      rc = EXIT_INTERNAL;
  } else if (doc) {
    tpjb_io_transient_print(stdout, doc);
    if (o.outdir) printf("  results written to %s/\n", o.outdir);
  }
done:
  if (prog_on) cli_progress_end(&prog);
  if (sig_set) sigaction(SIGINT, &old_sa, NULL);
  tpjb_analysis_transient_destroy(&an); /* closes transient.h5 */
  tpjb_analysis_transient_rotor_destroy(&anr);
  tpjb_analysis_transient_thermal_destroy(&ant);
  tpjb_analysis_transient_thermal_rotor_destroy(&antr);
  free(rcase);
  tpjb_io_folder_release(&folder);
  free(c);
  free(t);
  free(sets);
  tpjb_ctx_destroy(&ctx);
  return rc;
}
