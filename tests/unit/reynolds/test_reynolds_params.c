/* The solver's tolerances as parameters (tpjb_reynolds_params,
 * docs/dev/code.md rule 11):
 *  - a new solver holds the documented defaults;
 *  - set_params rejects each field out of its range (zero, NaN, above the
 *    bound) with TPJB_ERR_INPUT naming the field, and changes nothing;
 *  - the fields are read: a periodic seam mismatch of 1e-6 is rejected
 *    with the default seam_rtol 1e-8 and accepted with 1e-5; setting the
 *    defaults again gives bit-identical pressures (the defaults are the
 *    former constants, answers unchanged). */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "reynolds_test_util.h"
#include "test.h"

static void defaults(tpjb_ctx *ctx) {
  tpjb_reynolds_grid g = {6, 5, 0.06, 0.05, 1};
  tpjb_reynolds *r = NULL;
  CHECK_STATUS(test_create(&g, ctx, &r), TPJB_SUCCESS);
  if (!r) return;
  const tpjb_reynolds_params *p = tpjb_reynolds_params_of(r);
  CHECK(p->pcg_rtol == 1e-15);
  CHECK(p->pcg_row_rtol == 1e-13);
  CHECK(p->rcond_min == 1e-13);
  CHECK(p->seam_rtol == 1e-8);
  CHECK(p->pin_release == 1e-3);
  tpjb_reynolds_params d;
  tpjb_reynolds_params_default(&d);
  CHECK(memcmp(&d, p, sizeof d) == 0);
  test_destroy(&r);
}

static void ranges(tpjb_ctx *ctx) {
  tpjb_reynolds_grid g = {4, 3, 0.04, 0.03, 0};
  tpjb_reynolds *r = NULL;
  CHECK_STATUS(test_create(&g, ctx, &r), TPJB_SUCCESS);
  if (!r) return;
  struct {
    size_t off;
    double v;
    const char *text;
  } bad[] = {
      {offsetof(tpjb_reynolds_params, pcg_rtol), 0.0,
       "pcg_rtol = 0 must be in (0, 1e-06]"},
      {offsetof(tpjb_reynolds_params, pcg_row_rtol), NAN, "pcg_row_rtol = nan"},
      {offsetof(tpjb_reynolds_params, rcond_min), 0.1,
       "rcond_min = 0.1 must be in (0, 0.001]"},
      {offsetof(tpjb_reynolds_params, seam_rtol), -1e-8, "seam_rtol = -1e-08"},
      {offsetof(tpjb_reynolds_params, pin_release), 1.0,
       "pin_release = 1 must be in (0, 1)"},
  };
  for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
    tpjb_reynolds_params p;
    tpjb_reynolds_params_default(&p);
    *(double *)((char *)&p + bad[k].off) = bad[k].v;
    CHECK_STATUS(tpjb_reynolds_set_params(r, &p, ctx), TPJB_ERR_INPUT);
    const char *m = tpjb_ctx_message(ctx);
    test_checks++;
    if (!strstr(m, bad[k].text)) {
      test_failures++;
      fprintf(stderr, "message \"%s\" lacks \"%s\"\n", m, bad[k].text);
    }
    tpjb_reynolds_params d;
    tpjb_reynolds_params_default(&d);
    CHECK(memcmp(&d, tpjb_reynolds_params_of(r), sizeof d) == 0);
  }
  CHECK_STATUS(tpjb_reynolds_set_params(r, NULL, ctx), TPJB_ERR_INPUT);
  test_destroy(&r);
}

static void fields_read(tpjb_ctx *ctx) {
  tpjb_reynolds_grid g = {6, 5, 0.06, 0.05, 1};
  tpjb_reynolds *r = NULL;
  CHECK_STATUS(test_create(&g, ctx, &r), TPJB_SUCCESS);
  if (!r) return;
  double *kx = test_kx(r), *kz = test_kz(r), *cx = test_cx(r);
  for (int f = 0; f < 7 * 5; f++) {
    kx[f] = 1e-10;
    cx[f] = 1e-3 * (1.0 + 0.1 * (f / 7)); /* a wedge-free shear flow */
  }
  for (int f = 0; f < 6 * 6; f++)
    kz[f] = 1e-10;
  for (int c = 0; c < 30; c++)
    test_s(r)[c] = (c % 6 < 3 ? 1e-4 : -1e-4);
  tpjb_reynolds_bc bc;
  tpjb_reynolds_bc_default(&bc);
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  double p0[30];
  memcpy(p0, tpjb_reynolds_pressure(r), sizeof p0);

  /* the defaults set again: identical answers */
  tpjb_reynolds_params p;
  tpjb_reynolds_params_default(&p);
  CHECK_STATUS(tpjb_reynolds_set_params(r, &p, ctx), TPJB_SUCCESS);
  tpjb_reynolds_reset(r);
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  CHECK(memcmp(p0, tpjb_reynolds_pressure(r), sizeof p0) == 0);

  /* seam mismatch 1e-6: rejected at 1e-8, accepted at 1e-5 */
  kx[6 + 7 * 2] = 1e-10 * (1 + 1e-6);
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_ERR_INPUT);
  p.seam_rtol = 1e-5;
  CHECK_STATUS(tpjb_reynolds_set_params(r, &p, ctx), TPJB_SUCCESS);
  CHECK_STATUS(test_solve(r, &bc, ctx), TPJB_SUCCESS);
  test_destroy(&r);
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  defaults(ctx);
  ranges(ctx);
  fields_read(ctx);
  tpjb_ctx_destroy(&ctx);
  return test_report("test_reynolds_params");
}
