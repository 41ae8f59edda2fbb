/* Observed convergence of the transient as the tolerance tightens (issue 14,
 * Tests): plain-journal at 7200 rpm (0.95 times its linear onset speed,
 * 7588 rpm: the rotor mode -5.8 +- 379i 1/s is weakly damped, so the
 * response stays oscillating and the phase error accumulates over the
 * run), 36 x 12 mesh, m_j = |W| / g = 509.9 kg, released 5 um (5 % of C)
 * off the equilibrium in X and Y (a mildly nonlinear orbit).
 *
 * The state at t = 0.3 s (18 periods of the whirl) for rtol 1e-4, 1e-5,
 * 1e-6, 1e-7 against a reference run at rtol 1e-9, in the norm
 * max_i |x_i - x_ref,i| / x_scale_i over the map's coordinates and
 * max_i |v_i - v_ref,i| / (x_scale_i r) over their rates (r = 1 / 1 ms):
 *
 * - the error decreases monotonically as rtol tightens, by at least 3x per
 *   decade of rtol (measured 7.5x, 13.9x, 8.5x);
 * - the observed order p of err ~ rtol^p (least squares on the four
 *   points) is in [0.7, 1.3] (measured 1.00): the error is proportional to
 *   rtol (IDA controls the local error of each step proportionally to rtol
 *   and atol = 1e-3 rtol x_scale; the global error of a stable problem
 *   follows);
 * - the reference's own error, estimated by the rtol 1e-7 error times
 *   (1e-9 / 1e-7)^p, is below 5 % of the smallest error measured.
 *
 * On a strongly damped case (florence-five-pad, rotor mode -515 +- 673i
 * 1/s) the error at one time once the perturbation has decayed is erratic
 * (ratios 1.7x, 84x, 0.8x at 5 ms): the local errors are damped out and
 * what is left at a given instant is not proportional to rtol; hence the
 * weakly damped case. The mesh (36 x 12 against the case's 72 x 24)
 * changes the film, not what is measured: every run is on the same mesh.
 *
 * The same four tolerances again with the film expansion at film_tol =
 * rtol (a case's default, transient.md T17 "The default"), against the
 * same exact reference: the same three assertions (measured errors
 * 1.07e-4, 5.3e-6, 3.7e-7, 6.3e-8, order 1.08): the expansion's error
 * scales with the tolerance, so it converges as the exact films do. On
 * this growing-and-decaying whirl the expansion pauses most steps (about
 * 80 expanded residuals a run, T17's pause rule): what is asserted is
 * that the switching between models does not spoil the convergence. */
#include "test.h"
#include "tpjb/io.h"
#include "tpjb/transient.h"
#include "verify_transient_common.h"

static const char *const SETS[] = {"mesh.circumferential=36", "mesh.axial=12", "operating.speed=7200 rpm"};

int main(void) {
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  tpjb_case *c = malloc(sizeof *c);
  tpjb_bearing_result *res = malloc(sizeof *res);
  tpjb_bearing *b = NULL;
  const double wall0 = tpjb_wall_time();
  CHECK_STATUS(tpjb_io_case_read("plain-journal", SETS, 3, c, ctx), 0);
  CHECK_STATUS(tpjb_bearing_create(c, ctx, &b), 0);
  CHECK_STATUS(tpjb_bearing_solve_static(b, ctx, res), 0);
  tpjb_system *S = tpjb_bearing_system(b);
  const double t_fix = 0.3, rate = 1e3;
  /* runs 0-3 and the reference 4 on the exact films, 5-8 the expansion */
  const double rt[9] = {1e-4, 1e-5, 1e-6, 1e-7, 1e-9, 1e-4, 1e-5, 1e-6, 1e-7};
  double xs[9][TPJB_SYSTEM_MAX_DOFS], vs[9][TPJB_SYSTEM_MAX_DOFS];
  tpjb_system_map mapc; /* a copy: the transient's map dies with it */
  const tpjb_system_map *map = &mapc;
  vt_trace *tr = vt_trace_new(8);
  int n = 0;
  for (int r = 0; r < 9; r++) {
    tpjb_transient_params tp;
    tpjb_transient_params_default(&tp);
    tp.rtol = rt[r];
    if (r > 4) {
      tp.film_model = TPJB_TRANSIENT_FILM_EXPANSION;
      tp.film_tol = rt[r];
    }
    tpjb_transient *T = NULL;
    CHECK_STATUS(tpjb_transient_create(S, NULL, &tp, ctx, &T), 0);
    mapc = *tpjb_transient_map(T);
    n = map->n;
    double x0[TPJB_SYSTEM_MAX_DOFS];
    tpjb_transient_base_state(T, x0);
    x0[0] += 5e-6;
    x0[1] += 5e-6;
    tpjb_transient_stats st;
    tr->ns = 0;
    CHECK_STATUS(tpjb_transient_run(T, 0.0, x0, NULL, t_fix, t_fix, vt_record, tr, &st,
                                    ctx), 0);
    CHECK(tr->ns == 2);
    memcpy(xs[r], tr->x + n, sizeof(double) * (size_t)n);
    memcpy(vs[r], tr->v + n, sizeof(double) * (size_t)n);
    printf("%s rtol %.0e: X %.9e m, Y %.9e m; %ld steps, %ld rejected, %ld nlfails, %ld residuals, %ld "
           "jacobians (film: %ld expanded, %ld renewals, %ld checks, %ld paused), %.2f s wall\n",
           r > 4 ? "expansion" : "exact", rt[r],
           xs[r][0], xs[r][1], st.steps, st.rejected, st.nonlinear_fails, st.residuals, st.jacobians,
           st.film_expanded, st.film_refreshes, st.film_checks, st.film_paused, st.wall);
    tpjb_transient_destroy(&T);
  }
  for (int m = 0; m < 2; m++) { /* the exact films, the expansion */
    const int o = m ? 5 : 0;
    double err[4], sl = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int r = 0; r < 4; r++) {
      double e = 0;
      for (int i = 0; i < n; i++) {
        const double xsc = map->dof[i].x_scale;
        e = fmax(e, fabs(xs[o + r][i] - xs[4][i]) / xsc);
        e = fmax(e, fabs(vs[o + r][i] - vs[4][i]) / (xsc * rate));
      }
      err[r] = e;
      const double lx = log10(rt[r]), ly = log10(e);
      sx += lx; sy += ly; sxx += lx * lx; sxy += lx * ly;
    }
    sl = (4 * sxy - sx * sy) / (4 * sxx - sx * sx);
    printf("%s films:\n", m ? "expansion" : "exact");
    for (int r = 0; r < 4; r++)
      printf("rtol %.0e: error %.3e%s", rt[r], err[r], r ? "" : "\n");
    for (int r = 1; r < 4; r++) {
      printf(" (%.1fx)\n", err[r - 1] / err[r]);
      CHECK(err[r] * 3 <= err[r - 1]);
    }
    const double ref_err = err[3] * pow(1e-2, sl);
    printf("observed order in rtol %.3f; the reference's estimated error %.2e (%.2f %% of "
           "the smallest); %.2f s wall\n", sl, ref_err, 100 * ref_err / err[3],
           tpjb_wall_time() - wall0);
    CHECK(sl >= 0.7 && sl <= 1.3);
    CHECK(ref_err < 0.05 * err[3]);
  }

  vt_trace_free(tr);
  tpjb_bearing_destroy(&b);
  free(c); free(res);
  tpjb_ctx_destroy(&ctx);
  return test_report("verify_transient_convergence");
}
