/* The rotor on tabulated bearings (tpjb_analysis_rotor_tabulated, the
 * unbalance sweep of analysis.coefficient_speeds): at each table speed
 * the table support gives the tpjb bearing's synchronous coefficients
 * computed at that speed, between two table speeds their linear
 * interpolation; the table is clamped to TPJB_ROTOR_MAX_TABLE speeds. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test.h"
#include "tpjb/analysis.h"

int main(void) {
  tpjb_ctx *ctx = NULL;
  CHECK_STATUS(tpjb_ctx_create(NULL, &ctx), 0);
  tpjb_io_rotor_case *rc = malloc(sizeof *rc);
  CHECK(rc != NULL);
  CHECK_STATUS(tpjb_io_rotor_read("rotor-paper000-w1", NULL, 0, rc, ctx), 0);
  tpjb_rotor *r = NULL, *rt = NULL;
  CHECK_STATUS(tpjb_rotor_create(&rc->rotor, ctx, &r), 0);
  tpjb_io_rotor_analysis *a = malloc(sizeof *a);
  CHECK(a != NULL);
  *a = rc->analysis;
  a->coefficient_speeds = 3;
  CHECK_STATUS(tpjb_analysis_rotor_tabulated(r, a, &rt, ctx), 0);
  const tpjb_rotor_params *p0 = &rc->rotor, *pt = tpjb_rotor_get_params(rt);
  const double lo = a->unbalance_speeds[0];
  const double hi = a->unbalance_speeds[a->n_unbalance_speeds - 1];
  int n_bearings = 0;
  for (int s = 0; s < p0->n_supports; s++) {
    if (p0->supports[s].kind != TPJB_SUPPORT_BEARING) {
      CHECK(pt->supports[s].kind == p0->supports[s].kind);
      continue;
    }
    n_bearings++;
    CHECK(pt->supports[s].kind == TPJB_SUPPORT_TABLE && pt->supports[s].n_table == 3);
  }
  CHECK(n_bearings == 2);
  double Kt[3][TPJB_ROTOR_MAX_SUPPORTS][2][2];
  for (int k = 0; k < 3; k++) { /* the table speeds: the bearing's own values */
    const double W = lo + (hi - lo) * k / 2.0;
    CHECK_STATUS(tpjb_rotor_set_speed(r, W, ctx), 0);
    CHECK_STATUS(tpjb_rotor_set_speed(rt, W, ctx), 0);
    for (int s = 0; s < p0->n_supports; s++) {
      if (p0->supports[s].kind != TPJB_SUPPORT_BEARING) continue;
      double K[2][2], C[2][2], K2[2][2], C2[2][2];
      CHECK_STATUS(tpjb_rotor_support_coefficients(r, s, -1.0, K, C, ctx), 0);
      CHECK_STATUS(tpjb_rotor_support_coefficients(rt, s, -1.0, K2, C2, ctx), 0);
      CHECK_CLOSE(pt->supports[s].table_speed[k], W, 1e-15, 0);
      for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) {
          /* the bearing solved again from another start: its tolerance */
          CHECK_CLOSE(K2[i][j], K[i][j], 1e-6, 1e-6 * (fabs(K[0][0]) + fabs(K[1][1])));
          CHECK_CLOSE(C2[i][j], C[i][j], 1e-6, 1e-6 * (fabs(C[0][0]) + fabs(C[1][1])));
          Kt[k][s][i][j] = K2[i][j];
        }
    }
  }
  { /* a quarter of the way: the linear interpolation of the two nodes */
    const double W = lo + 0.25 * (hi - lo);
    CHECK_STATUS(tpjb_rotor_set_speed(rt, W, ctx), 0);
    for (int s = 0; s < p0->n_supports; s++) {
      if (p0->supports[s].kind != TPJB_SUPPORT_BEARING) continue;
      double K[2][2], C[2][2];
      CHECK_STATUS(tpjb_rotor_support_coefficients(rt, s, -1.0, K, C, ctx), 0);
      for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++)
          CHECK_CLOSE(K[i][j], 0.5 * (Kt[0][s][i][j] + Kt[1][s][i][j]), 1e-12,
                      1e-12 * fabs(Kt[0][s][0][0]));
    }
  }
  tpjb_rotor_destroy(&rt);
  a->coefficient_speeds = TPJB_ROTOR_MAX_TABLE + 5; /* clamped */
  a->n_unbalance_speeds = 2;
  CHECK_STATUS(tpjb_analysis_rotor_tabulated(r, a, &rt, ctx), 0);
  if (rt)
    for (int s = 0; s < p0->n_supports; s++)
      if (p0->supports[s].kind == TPJB_SUPPORT_BEARING)
        CHECK(tpjb_rotor_get_params(rt)->supports[s].n_table == TPJB_ROTOR_MAX_TABLE);
  tpjb_rotor_destroy(&rt);
  tpjb_rotor_destroy(&r);
  free(a);
  free(rc);
  tpjb_ctx_destroy(&ctx);
  return test_report("test_rotor_tabulated");
}
