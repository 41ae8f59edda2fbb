/* TEHD with the pad bodies on their pivots' contact springs
 * (tehd.pivot_support: contact, docs/theory/solid.md §3 S13b-S13c,
 * tehd.md §1.2) on the five-pad case at a coarse grid (20 x 10 x 10):
 *   - linear pivots K = 3e8 N/m: the springs carry K; their compression
 *     is the body's pivot deflection and equals the film model's pivot
 *     deflection F/K to the ratio of the body's face area to the film's,
 *     (R + C_p)/R = 1.0018 (the body takes the film pressure on its own,
 *     larger face), so within 0.3 %; it is not added to the film
 *     thickness (the film has it as the pivot deflection): the mean added
 *     thickness differs from the rigid patch's by the bending over the
 *     patch only, well below the compression;
 *   - Hertz spheres: the springs' stiffness is the law's dF/du at the
 *     pad's converged pivot deflection (updated each outer iteration
 *     without refactorization; the last update precedes the final
 *     equilibrium solve, so within 1e-4), and their compression is
 *     F/K_lin within 0.3 %. */
#include <math.h>
#include <stdlib.h>

#include "test.h"
#include "verify_io.h"
#include "tpjb/tpjb.h"

static tpjb_ctx *ctx;

static void run(tpjb_case *c, tpjb_bearing_result *r, const char *pivot,
                const char *support) {
  const char *sets[] = {"mesh.circumferential=20", "mesh.axial=10",
                        "mesh.film=10", pivot, support};
  verify_load(ctx, c, "florence-five-pad-tehd", sets, 5);
  CHECK_STATUS(verify_solve(ctx, c, r), 0);
}

int main(void) {
  if (tpjb_ctx_create(NULL, &ctx)) return 1;
  tpjb_case c;
  tpjb_bearing_result rig, lin, hz;
  const char *piv_lin = "bearing.pads.pivot={type: linear, stiffness: 3e8 N/m}";
  run(&c, &rig, piv_lin, "tehd.pivot_support=rigid");
  run(&c, &lin, piv_lin, "tehd.pivot_support=contact");
  printf("linear pivots: h_min %.6g um (rigid patch %.6g um), clearance "
         "change %.5g um (%.5g um)\n", 1e6 * lin.h_min, 1e6 * rig.h_min,
         1e6 * lin.clearance_change, 1e6 * rig.clearance_change);
  for (int i = 0; i < lin.n_pads; i++) {
    const tpjb_pad_result *p = &lin.pads[i];
    printf("  pad %d: springs %.4g N/m, compression %.6g um, film pivot "
           "deflection %.6g um (force %.6g N)\n", i + 1, p->support_stiffness,
           1e6 * p->support_deflection, 1e6 * p->q[TPJB_Q_PIVOT],
           p->pivot_force);
    CHECK_CLOSE(p->support_stiffness, 3e8, 1e-12, 0);
    CHECK_CLOSE(p->support_deflection, p->q[TPJB_Q_PIVOT], 3e-3, 0);
  }
  /* counted twice, the compression (11.7-17.2 um) would open the film by
   * that much more than on the rigid patch; what differs is the bending
   * the springs allow over the patch (1.6 um here): within a fifth of the
   * smallest compression */
  CHECK_CLOSE(lin.clearance_change, rig.clearance_change, 0,
              0.2 * lin.pads[2].support_deflection);
  run(&c, &hz, "bearing.pads.pivot={type: hertz_sphere, r_pivot: 20 mm, "
               "r_seat: 0}", "tehd.pivot_support=contact");
  printf("Hertz pivots: h_min %.6g um\n", 1e6 * hz.h_min);
  for (int i = 0; i < hz.n_pads; i++) {
    const tpjb_pad_result *p = &hz.pads[i];
    double k = 0.0;
    tpjb_pivot_force(&c.bearing.pads[i].pivot, p->q[TPJB_Q_PIVOT], &k);
    printf("  pad %d: springs %.6g N/m, dF/du %.6g N/m, compression %.6g "
           "um, F/K %.6g um, Hertz deflection %.6g um\n", i + 1,
           p->support_stiffness, k, 1e6 * p->support_deflection,
           1e6 * p->pivot_force / k, 1e6 * p->q[TPJB_Q_PIVOT]);
    CHECK_CLOSE(p->support_stiffness, k, 1e-4, 0);
    CHECK_CLOSE(p->support_deflection, p->pivot_force / k, 3e-3, 0);
  }
  tpjb_ctx_destroy(&ctx);
  return test_report("verify_tehd_support");
}
