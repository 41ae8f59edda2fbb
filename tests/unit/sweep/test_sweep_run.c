/* The sweep runner from C (tpjb/sweep.h): the plan, the folder's records,
 * tpjb_sweep_run and the table give the table `tpjb sweep` (argv[1])
 * writes, byte for byte; on 1 and 2 threads; interrupted by max_points and
 * resumed (the warm chain's done points solved again); with a stop flag
 * raised before the start no point is computed. */
#define _POSIX_C_SOURCE 200809L
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "test.h"
#include "tpjb/sweep.h"

static const char *SPECS[] = {"operating.load[2]=-300,-900",
                              "operating.speed=1000 rpm:6000 rpm:6"};
static const char *SETS[] = {"mesh.circumferential=16", "mesh.axial=6"};

/* The whole file (malloc'd, NUL-terminated) or NULL. */
static char *slurp(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *s = malloc((size_t)n + 1);
  if (s && fread(s, 1, (size_t)n, f) != (size_t)n) {
    free(s);
    s = NULL;
  }
  if (s) s[n] = '\0';
  fclose(f);
  return s;
}

static int same_file(const char *a, const char *b, const char *name) {
  char pa[1024], pb[1024];
  snprintf(pa, sizeof pa, "%s/%s", a, name);
  snprintf(pb, sizeof pb, "%s/%s", b, name);
  char *x = slurp(pa), *y = slurp(pb);
  int same = x && y && !strcmp(x, y);
  if (!same) fprintf(stderr, "%s and %s differ (or are missing)\n", pa, pb);
  free(x);
  free(y);
  return same;
}

/* One sweep into dir through the library: prepare, run, table. Returns
 * the run's status; *missing the points left without a record. */
static int sweep_c(const char *dir, int threads, int max_points,
                   const volatile sig_atomic_t *stop, tpjb_sweep_run_stats *rs,
                   int *missing, tpjb_ctx *ctx) {
  tpjb_sweep *s = NULL;
  tpjb_io_folder *f = NULL;
  int st = tpjb_sweep_create("plain-journal", SETS, 2, SPECS, 2, ctx, &s);
  if (!st) st = tpjb_io_folder_hold(dir, "test_sweep_run", 1, NULL, &f, ctx);
  if (!st) st = tpjb_sweep_prepare(s, f, dir, ctx);
  tpjb_sweep_run_params p;
  tpjb_sweep_run_params_default(&p);
  p.threads = threads;
  p.max_points = max_points;
  p.stop = stop;
  if (!st) st = tpjb_sweep_run(s, dir, &p, rs, ctx);
  int failed = 0, worst = 0;
  if (!st) st = tpjb_sweep_finish(s, dir, 0, missing, &failed, &worst, ctx);
  if (st) fprintf(stderr, "sweep_c %s: %s\n", dir, tpjb_ctx_message(ctx));
  CHECK(worst == 0 && failed == 0);
  tpjb_io_folder_release(&f);
  tpjb_sweep_destroy(&s);
  return st;
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: test_sweep_run TPJB\n");
    return 2;
  }
  char tmp[] = "/tmp/tpjb_sweep_run_XXXXXX";
  CHECK(mkdtemp(tmp) != NULL);
  tpjb_ctx *ctx = NULL;
  CHECK_STATUS(tpjb_ctx_create(NULL, &ctx), 0);
  char cli[1024], c1[1100], c2[1100], cr[1100], cs[1100], cmd[4096];
  snprintf(cli, sizeof cli, "%s/cli", tmp);
  snprintf(c1, sizeof c1, "%s/c1", tmp);
  snprintf(c2, sizeof c2, "%s/c2", tmp);
  snprintf(cr, sizeof cr, "%s/resumed", tmp);
  snprintf(cs, sizeof cs, "%s/stopped", tmp);
  snprintf(cmd, sizeof cmd,
           "'%s' sweep plain-journal --set %s --set %s --sweep '%s' --sweep '%s' "
           "--threads 1 --no-plots --progress off -o '%s' >/dev/null 2>&1",
           argv[1], SETS[0], SETS[1], SPECS[0], SPECS[1], cli);
  CHECK(system(cmd) == 0);

  tpjb_sweep_run_stats rs;
  int missing = -1;
  /* one thread: the CLI's table */
  CHECK_STATUS(sweep_c(c1, 1, 0, NULL, &rs, &missing, ctx), 0);
  CHECK(missing == 0 && rs.computed == 12 && rs.recorded == 12 && rs.threads == 1);
  CHECK(same_file(cli, c1, "sweep.csv"));
  CHECK(same_file(cli, c1, "sweep.json"));
  /* two threads (one per chain at most: two chains) */
  CHECK_STATUS(sweep_c(c2, 2, 0, NULL, &rs, &missing, ctx), 0);
  CHECK(missing == 0 && rs.computed == 12);
  CHECK(same_file(cli, c2, "sweep.csv"));
  /* interrupted after 3 new points, then resumed: the done points of a
   * warm chain are solved again for the next one's start */
  CHECK_STATUS(sweep_c(cr, 1, 3, NULL, &rs, &missing, ctx), 0);
  CHECK(rs.computed == 3 && rs.recorded == 3 && missing == 9);
  CHECK_STATUS(sweep_c(cr, 1, 0, NULL, &rs, &missing, ctx), 0);
  CHECK(rs.computed == 9 && rs.recorded == 12 && missing == 0);
  CHECK(same_file(cli, cr, "sweep.csv"));
  /* the stop flag raised before the start: nothing is computed */
  volatile sig_atomic_t stop = 1;
  CHECK_STATUS(sweep_c(cs, 1, 0, &stop, &rs, &missing, ctx), 0);
  CHECK(rs.computed == 0 && missing == 12);

  snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
  CHECK(system(cmd) == 0);
  tpjb_ctx_destroy(&ctx);
  return test_report("test_sweep_run");
}
