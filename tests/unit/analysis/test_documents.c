/* The one-call documents (io.h "Documents"; issue 17) against the same
 * document made by the separate library calls the CLI sequences: equal
 * text (timings blanked); from text as from the file; failures: the
 * status and the located message, no document. */
#include <jansson.h>

#include "test.h"
#include "tpjb/analysis.h"
#include "tpjb/tpjb.h"

/* JSON text with every "timing_s" value removed, re-dumped. */
static char *no_timing(const char *text) {
  json_error_t e;
  json_t *o = json_loads(text, 0, &e);
  if (!o) return NULL;
  json_t *stack[64];
  int n = 0;
  stack[n++] = o;
  while (n) {
    json_t *x = stack[--n];
    if (json_is_object(x)) {
      json_object_del(x, "timing_s");
      const char *k;
      json_t *v;
      json_object_foreach(x, k, v) if (n < 64 && (json_is_object(v) || json_is_array(v))) stack[n++] = v;
    } else if (json_is_array(x)) {
      size_t i;
      json_t *v;
      json_array_foreach(x, i, v) if (n < 64 && (json_is_object(v) || json_is_array(v))) stack[n++] = v;
    }
  }
  char *s = json_dumps(o, JSON_SORT_KEYS | JSON_REAL_PRECISION(17));
  json_decref(o);
  return s;
}

static int same_json(const char *a, const char *b) {
  char *x = no_timing(a), *y = no_timing(b);
  int r = x && y && !strcmp(x, y);
  free(x);
  free(y);
  return r;
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  if (tpjb_ctx_create(NULL, &ctx)) return 1;
  /* run: the document = summary_json of read + create + solve */
  {
    tpjb_case *c = malloc(sizeof *c);
    tpjb_bearing_result *r = calloc(1, sizeof *r);
    tpjb_bearing *b = NULL;
    CHECK_STATUS(tpjb_io_case_read("florence-five-pad", NULL, 0, c, ctx), 0);
    CHECK_STATUS(tpjb_bearing_create(c, ctx, &b), 0);
    CHECK(tpjb_bearing_solve_static(b, ctx, r) >= 0);
    char *ref = tpjb_io_summary_json(c, r, ctx), *js = NULL;
    tpjb_analysis_in in = {"florence-five-pad", NULL, NULL, 0};
    CHECK(tpjb_analysis_run_document(&in, NULL, &js, ctx) >= 0);
    CHECK(js && ref && same_json(js, ref));
    /* the same case as text */
    const char *text = tpjb_io_builtin_text("florence-five-pad");
    tpjb_analysis_in tin = {"florence-five-pad", text, NULL, 0};
    char *js2 = NULL;
    CHECK(tpjb_analysis_run_document(&tin, NULL, &js2, ctx) >= 0);
    CHECK(js2 && same_json(js2, ref));
    free(js);
    free(js2);
    free(ref);
    tpjb_bearing_destroy(&b);
    free(r);
    free(c);
  }
  /* coeffs with a speed table: the document = the calc steps' document */
  {
    const double freq[2] = {0.5, 1.0}, speeds[2] = {2 * TPJB_PI * 50, 2 * TPJB_PI * 80};
    const int ratio[2] = {1, 1};
    const tpjb_analysis_coeffs_request rq = {freq, ratio, 2, speeds, 2, 0};
    tpjb_case *c = malloc(sizeof *c);
    tpjb_bearing *b = NULL;
    tpjb_analysis_coeffs *k = NULL;
    CHECK_STATUS(tpjb_io_case_read("dtu-two-pad", NULL, 0, c, ctx), 0);
    CHECK_STATUS(tpjb_bearing_create(c, ctx, &b), 0);
    CHECK_STATUS(tpjb_analysis_coeffs_create(c, b, &rq, &k, ctx), 0);
    CHECK(tpjb_analysis_coeffs_point(k, ctx) >= 0);
    CHECK_STATUS(tpjb_analysis_coeffs_speed(k, 0, ctx), 0);
    CHECK_STATUS(tpjb_analysis_coeffs_speed(k, 1, ctx), 0);
    const tpjb_io_coeffs *d = tpjb_analysis_coeffs_doc(k);
    CHECK(d->n_speeds == 2 && d->speeds[1].full && d->speeds[1].n_red == 2);
    /* the synchronous reduction at the operating point is at its speed */
    CHECK_CLOSE(d->point.red[1].Omega, c->operating.speed, 1e-15, 0);
    char *ref = tpjb_io_coeffs_json(d, ctx), *js = NULL;
    tpjb_analysis_in in = {"dtu-two-pad", NULL, NULL, 0};
    CHECK(tpjb_analysis_coeffs_document(&in, &rq, &js, ctx) >= 0);
    CHECK(js && ref && same_json(js, ref));
    free(js);
    free(ref);
    tpjb_analysis_coeffs_destroy(&k);
    tpjb_bearing_destroy(&b);
    free(c);
  }
  /* rotor: from the built-in name and from its text */
  {
    tpjb_analysis_in in = {"rotor-paper000-w1", NULL, NULL, 0};
    tpjb_analysis_in tin = {"rotor-paper000-w1", tpjb_io_builtin_text("rotor-paper000-w1"), NULL, 0};
    char *a = NULL, *b = NULL;
    CHECK(tpjb_analysis_rotor_document(&in, &a, ctx) >= 0);
    CHECK(tpjb_analysis_rotor_document(&tin, &b, ctx) >= 0);
    CHECK(a && b && same_json(a, b) && strstr(a, "\"campbell\""));
    free(a);
    free(b);
  }
  /* failures: status, no document, the located message */
  {
    const char *sets[1] = {"operating.speed=-3 kg"};
    tpjb_analysis_in in = {"dtu-two-pad", NULL, sets, 1};
    char *js = (char *)1;
    CHECK_STATUS(tpjb_analysis_run_document(&in, NULL, &js, ctx), TPJB_ERR_INPUT);
    CHECK(js == NULL && strstr(tpjb_ctx_message(ctx), "operating.speed"));
    tpjb_analysis_in bad = {NULL, "bearing:\n  type: fixed\n", NULL, 0};
    CHECK_STATUS(tpjb_analysis_rotor_document(&bad, &js, ctx), TPJB_ERR_INPUT);
    CHECK(js == NULL && !strncmp(tpjb_ctx_message(ctx), "<case text>:", 12));
    const char *nc[2] = {"solver.max_iter=1", "solver.sequencing=false"};
    tpjb_analysis_in inc = {"florence-five-pad", NULL, nc, 2};
    const double f1 = 1.0;
    const int r1 = 1;
    const tpjb_analysis_coeffs_request rq = {&f1, &r1, 1, NULL, 0, 0};
    CHECK_STATUS(tpjb_analysis_coeffs_document(&inc, &rq, &js, ctx), TPJB_ERR_NOT_CONVERGED);
    CHECK(js && strstr(js, "\"converged\": false") && strstr(js, "\"coefficients_full\": null"));
    free(js);
  }
  tpjb_ctx_destroy(&ctx);
  printf("%d checks, %d failures\n", test_checks, test_failures);
  return test_failures != 0;
}
