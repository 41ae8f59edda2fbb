/* TEHD with paper 000's film coefficient h_film (tehd.film_coefficient,
 * docs/theory/tehd.md §1, energy.md E9c): the face condition
 * q = h_film (T_w - T_pad) between the film's pad-side boundary and the
 * pad face. On the five-pad case at a coarse grid (20 x 10 x 10 film
 * cells, 5 layers through the pads), iterated to thd_tol 1e-9:
 *   1. h_film -> 0 with a pad that does not deform is the THD solution
 *      with adiabatic pads;
 *   2. h_film -> infinity approaches the continuity solution, with a
 *      difference of order 1/h_film;
 *   3. the heat balance of film and pads closes. */
#include <math.h>
#include <stdlib.h>

#include "test.h"
#include "verify_io.h"
#include "tpjb/tpjb.h"

static tpjb_ctx *ctx;

#define BASE                                                                 \
  "mesh.circumferential=20", "mesh.axial=10", "mesh.film=10",                \
      "solver.thd_tol=1e-9"

static void run(tpjb_bearing_result *r, const char **extra, int n) {
  const char *sets[16] = {BASE};
  int m = 4;
  for (int k = 0; k < n; k++) sets[m++] = extra[k];
  tpjb_case c;
  verify_load(ctx, &c, "florence-five-pad-tehd", sets, m);
  CHECK_STATUS(verify_solve(ctx, &c, r), 0);
}

/* 1. The THD limit. h_film = 1e-6 W/m^2K carries ~1e-6 W into the pads
 * (1e-10 of the dissipation); the pad has no thermal expansion and
 * E = 1e6 x steel, so its face moves by p L/E ~ 1e-12 m, and the
 * journal's centrifugal growth is off: the film sees the THD geometry up
 * to ~1e-8 of h_min. T changes by that relative change of the
 * dissipation times the ~60 K rise (~1e-6 K), and the outer iterations
 * stop within 1e-9 x 60 K. Tolerances: h_min 1e-7 relative, T_max and
 * T_J 1e-5 K. */
static void test_thd_limit(void) {
  tpjb_bearing_result thd, te;
  const char *s_thd[] = {"model.level=thd"};
  run(&thd, s_thd, 1);
  const char *s_te[] = {"tehd.film_coefficient=1e-6",
                        "tehd.pad_material={preset: steel, expansion: 0, "
                        "E: 2.1e17}",
                        "tehd.journal.centrifugal_growth=false"};
  run(&te, s_te, 3);
  printf("THD limit: h_min %.10g / %.10g um, T_max %.8f / %.8f C, T_J "
         "%.8f / %.8f C, heat into the pads %.3g W, clearance change %.3g "
         "m\n", 1e6 * te.h_min, 1e6 * thd.h_min, te.T_max - 273.15,
         thd.T_max - 273.15, te.T_journal - 273.15, thd.T_journal - 273.15,
         te.heat_pad, te.clearance_change);
  CHECK_CLOSE(te.h_min, thd.h_min, 1e-7, 0);
  CHECK_CLOSE(te.T_max, thd.T_max, 0, 1e-5);
  CHECK_CLOSE(te.T_journal, thd.T_journal, 0, 1e-5);
  CHECK(fabs(te.heat_pad) < 1e-9 * te.dissipation);
  for (int i = 0; i < te.n_pads; i++)
    CHECK_CLOSE(te.pads[i].h_min, thd.pads[i].h_min, 1e-7, 0);
}

/* 2. h_film -> infinity: the face conductance of the first film layer,
 * D h A/(D + h A), tends to D like 1 - D/(h A), so the solution differs
 * from the continuity one by O(1/h_film) (D/A = k/(h dxi/2) ~ 1e5 W/m^2K
 * here). Differences at h_film = 1e5, 1e6, 1e7 of the heat into the pads,
 * the hottest pad face and h_min: observed order log10 of successive
 * ratios within [0.9, 1.1]; at 1e7 h_min within 1e-5 and the pad heat
 * within 1e-4 of continuity. */
static void test_continuity_limit(tpjb_bearing_result *cont) {
  run(cont, NULL, 0);
  const char *hs[] = {"tehd.film_coefficient=1e5",
                      "tehd.film_coefficient=1e6",
                      "tehd.film_coefficient=1e7"};
  double d[3][3];
  for (int k = 0; k < 3; k++) {
    tpjb_bearing_result r;
    run(&r, &hs[k], 1);
    d[k][0] = r.heat_pad - cont->heat_pad;
    d[k][1] = r.pads[0].T_face_max - cont->pads[0].T_face_max;
    d[k][2] = r.h_min - cont->h_min;
    printf("%s: heat into the pads %.8g W (continuity %.8g), pad 1 face "
           "T_max %.8f C (%.8f), h_min %.10g um (%.10g)\n", hs[k],
           r.heat_pad, cont->heat_pad, r.pads[0].T_face_max - 273.15,
           cont->pads[0].T_face_max - 273.15, 1e6 * r.h_min,
           1e6 * cont->h_min);
    if (k == 2) {
      CHECK_CLOSE(r.h_min, cont->h_min, 1e-5, 0);
      CHECK_CLOSE(r.heat_pad, cont->heat_pad, 1e-4, 0);
    }
  }
  for (int q = 0; q < 3; q++)
    for (int k = 0; k < 2; k++) {
      const double order = log10(d[k][q] / d[k + 1][q]);
      printf("  quantity %d: order %.4f between h_film 1e%d and 1e%d\n", q,
             order, 5 + k, 6 + k);
      CHECK(order > 0.9 && order < 1.1);
    }
}

/* 3. Heat balance. The film's: dissipation = oil + journal + pads to
 * round-off (1e-9 of it). The pads': every body conducts what enters its
 * face to the sump to round-off (the conduction rows sum to zero:
 * solid.md §4), so the sum of what they convect equals the heat the film
 * puts into them up to the last outer iteration's change of the face
 * state, below thd_tol: 1e-6 relative asserted. */
static void check_balance(const tpjb_bearing_result *r, const char *what) {
  double sump = 0.0;
  for (int i = 0; i < r->n_pads; i++) sump += r->pads[i].heat_sump;
  printf("%s: dissipation %.8g W, closure %.3g W, into the pads %.10g W, "
         "to the sump %.10g W\n", what, r->dissipation, r->heat_closure,
         r->heat_pad, sump);
  CHECK_CLOSE(r->heat_closure, 0.0, 0, 1e-9 * r->dissipation);
  CHECK_CLOSE(sump, r->heat_pad, 1e-6, 0);
  CHECK(r->heat_pad > 0.0);
}

static void test_balance(const tpjb_bearing_result *cont) {
  check_balance(cont, "continuity");
  tpjb_bearing_result r;
  const char *s[] = {"tehd.film_coefficient=2000 W/(m^2 K)"};
  run(&r, s, 1);
  check_balance(&r, "h_film 2000 W/m^2K");
  /* a weaker film coefficient lets less heat into the pads */
  CHECK(r.heat_pad < cont->heat_pad);
}

int main(void) {
  if (tpjb_ctx_create(NULL, &ctx)) return 1;
  tpjb_bearing_result cont;
  test_thd_limit();
  test_continuity_limit(&cont);
  test_balance(&cont);
  tpjb_ctx_destroy(&ctx);
  return test_report("verify_tehd_film");
}
