/* What the commands write (tpjb_analysis_write_run, _write_coeffs) and
 * the status -> exit code map (tpjb_analysis_exit_code) against the table
 * of docs/user/cli.md "Exit codes": the files of each step are there
 * exactly when asked, and the run's summary.json is the document
 * tpjb_analysis_run_document returns. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "test.h"
#include "tpjb/analysis.h"

static int exists(const char *dir, const char *name) {
  char p[1200];
  snprintf(p, sizeof p, "%s/%s", dir, name);
  return access(p, F_OK) == 0;
}

static char *slurp(const char *dir, const char *name) {
  char p[1200];
  snprintf(p, sizeof p, "%s/%s", dir, name);
  FILE *f = fopen(p, "rb");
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

int main(void) {
  /* docs/user/cli.md "Exit codes" */
  const struct {
    int status, code;
  } map[] = {{TPJB_SUCCESS, 0},         {TPJB_WARN_PAD_UNLOADED, 0}, {TPJB_WARN_STARVATION, 0},
             {TPJB_ERR_NOMEM, 1},       {TPJB_ERR_INPUT, 2},         {TPJB_ERR_NOT_CONVERGED, 3},
             {TPJB_ERR_NO_SOLUTION, 4}, {TPJB_ERR_SINGULAR, 1},      {TPJB_ERR_IO, 5},
             {TPJB_ERR_INTERNAL, 1}};
  for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
    CHECK(tpjb_analysis_exit_code(map[i].status) == map[i].code);

  char tmp[] = "/tmp/tpjb_pipeline_XXXXXX";
  CHECK(mkdtemp(tmp) != NULL);
  char d1[1100], d2[1100], d3[1100];
  snprintf(d1, sizeof d1, "%s/plain", tmp);
  snprintf(d2, sizeof d2, "%s/vtk", tmp);
  snprintf(d3, sizeof d3, "%s/doc", tmp);
  tpjb_ctx *ctx = NULL;
  CHECK_STATUS(tpjb_ctx_create(NULL, &ctx), 0);
  tpjb_case *c = malloc(sizeof *c);
  tpjb_bearing_result *res = calloc(1, sizeof *res);
  tpjb_bearing *b = NULL;
  CHECK(c && res);
  CHECK_STATUS(tpjb_io_case_read("plain-journal", NULL, 0, c, ctx), 0);
  CHECK_STATUS(tpjb_bearing_create(c, ctx, &b), 0);
  CHECK(tpjb_analysis_run(c, b, res, ctx) >= 0);
  CHECK(res->warnings.computed); /* the design warnings come with the run */
  /* oo NULL: the summary, the pads, the case; nothing else */
  CHECK_STATUS(tpjb_analysis_write_run(d1, c, b, res, NULL, ctx), 0);
  CHECK(exists(d1, "summary.json") && exists(d1, "pad1.csv") && exists(d1, "case.json"));
  CHECK(!exists(d1, "results.pvd") && !exists(d1, "plots") && !exists(d1, "report.html") &&
        !exists(d1, "results.h5"));
  /* with vtk: the ParaView files too */
  const tpjb_io_output oo = {TPJB_FORMAT_CSV, 0, 1, 0};
  CHECK_STATUS(tpjb_analysis_write_run(d2, c, b, res, &oo, ctx), 0);
  CHECK(exists(d2, "results.pvd") && exists(d2, "paraview/pad1_film.vts") &&
        exists(d2, "case.json") && !exists(d2, "plots"));
  /* the one-call document writes the same summary.json it returns */
  char *js = NULL;
  const tpjb_analysis_in in = {"plain-journal", NULL, NULL, 0};
  CHECK_STATUS(tpjb_analysis_run_document(&in, d3, &js, ctx), 0);
  char *s1 = slurp(d1, "summary.json"), *s3 = slurp(d3, "summary.json");
  CHECK(s3 && js && !strncmp(s3, js, strlen(js)));
  CHECK(exists(d3, "case.json") && exists(d3, "pad1.csv"));
  /* and the same as the step-by-step run apart from its timing */
  CHECK(s1 && s3 && strstr(s1, "\"h_min_m\"") && strstr(s3, "\"h_min_m\""));
  if (s1 && s3) {
    const char *h1 = strstr(s1, "\"h_min_m\""), *h3 = strstr(s3, "\"h_min_m\"");
    CHECK(h1 && h3 && !strncmp(h1, h3, strcspn(h1, ",")));
  }
  free(s1);
  free(s3);
  free(js);
  /* a folder that cannot be made: TPJB_ERR_IO, exit 5 */
  CHECK_STATUS(tpjb_analysis_write_run("/proc/tpjb-no", c, b, res, NULL, ctx), TPJB_ERR_IO);
  tpjb_bearing_destroy(&b);
  free(res);
  free(c);
  char cmd[1200];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
  CHECK(system(cmd) == 0);
  tpjb_ctx_destroy(&ctx);
  return test_report("test_pipeline");
}
