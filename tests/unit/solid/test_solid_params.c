/* The solid's tolerances as parameters (tpjb_solid_params rcond_min,
 * ritz_drop_rtol; docs/dev/code.md rule 11):
 *  - the defaults are the documented values;
 *  - create rejects each out of its range with TPJB_ERR_INPUT naming it;
 *  - the fields are read: an rcond_min above the pad's condition estimate
 *    turns the (sound) factorization into TPJB_ERR_SINGULAR. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "five_pad.h"
#include "test.h"

static void check_msg(tpjb_ctx *ctx, const char *text) {
  const char *m = tpjb_ctx_message(ctx);
  test_checks++;
  if (!strstr(m, text)) {
    test_failures++;
    fprintf(stderr, "message \"%s\" lacks \"%s\"\n", m, text);
  }
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  if (tpjb_ctx_create(NULL, &ctx)) return 1;
  tpjb_solid_params p;
  tpjb_solid_params_default(&p);
  CHECK(p.rcond_min == 1e-14);
  CHECK(p.ritz_drop_rtol == 1e-10);

  tpjb_solid *s = NULL;
  five_pad_params(&p);
  p.n_theta = 10;
  p.n_z = 4;
  p.rcond_min = 0.0;
  CHECK_STATUS(tpjb_solid_create(&p, ctx, &s), TPJB_ERR_INPUT);
  check_msg(ctx, "solid: rcond_min = 0 not in (0, 1)");
  CHECK(s == NULL);
  p.rcond_min = 1e-14;
  p.ritz_drop_rtol = NAN;
  CHECK_STATUS(tpjb_solid_create(&p, ctx, &s), TPJB_ERR_INPUT);
  check_msg(ctx, "solid: ritz_drop_rtol = nan not in (0, 1e-3]");
  p.ritz_drop_rtol = 1e-10;

  /* default: a sound factorization; the threshold just above / below the
   * smaller of its two condition estimates decides */
  CHECK_STATUS(tpjb_solid_create(&p, ctx, &s), TPJB_SUCCESS);
  if (!s) return 1;
  const tpjb_solid_stats *st = tpjb_solid_stats_of(s);
  const double rc = fmin(st->rcond_thermal, st->rcond_elastic);
  printf("rcond conduction %.3g, stiffness %.3g\n", st->rcond_thermal,
         st->rcond_elastic);
  tpjb_solid_destroy(&s);
  CHECK(rc > 1e-14 && rc < 0.5);
  p.rcond_min = 2.0 * rc;
  CHECK_STATUS(tpjb_solid_create(&p, ctx, &s), TPJB_ERR_SINGULAR);
  check_msg(ctx, "matrix is singular (rcond");
  CHECK(s == NULL);
  p.rcond_min = 0.5 * rc;
  CHECK_STATUS(tpjb_solid_create(&p, ctx, &s), TPJB_SUCCESS);
  tpjb_solid_destroy(&s);
  tpjb_ctx_destroy(&ctx);
  return test_report("test_solid_params");
}
