/* Rotor verification: the coarse "rotor mesh" of the THD rotor case
 * rotor-paper000-w1-thd against the bearing case's own mesh
 * (docs/theory/rotor.md, "Bearing mesh for rotor work").
 *
 * The case gives its two THD five-pad bearings (florence-five-pad) a
 * 30 x 10 cell, 10 layer film; the reference is the same rotor with the
 * bearings on florence-five-pad's own mesh (60 x 20 x 20), read from the
 * bearing case. Both are solved at the same speeds, going up in speed on
 * one rotor per mesh (the THD bearings warm-start along speed). Each coarse
 * mode is matched to the nearest fine mode at the same speed (distance of
 * the eigenvalues in the complex plane); lightly damped: the fine mode's
 * log dec below 1. Measured on the case's 47-speed Campbell (1000-24000
 * rpm, 199 lightly and 83 heavily damped points): lightly damped
 * frequencies median 0.043 %, at most 0.164 %; log decrements median
 * 2.45 %, at most 3.98 %; heavily damped frequencies at most 2.43 %
 * (9500 rpm, where the bearing modes enter at log dec 12). Asserted,
 * 1.2-3 times these:
 *   lightly damped frequencies: each within 0.5 %, median within 0.1 %;
 *   lightly damped log decrements: each within 6 % of the fine one; below
 *     log dec 0.05 (none here: the smallest is 0.07) within 0.003, since
 *     a relative error of a log dec near zero, the small difference of
 *     the damping and the destabilizing cross-coupling, means nothing;
 *   heavily damped frequencies: each within 3 %.
 * The differences are the discretization error of the coarse film (first
 * order, upwind energy scheme), the same at every run. The fine mesh is
 * an independent reference only if it was really used: the log
 * decrements' median difference must stay above 0.5 % (2.4 % measured).
 *
 * verify_rotor_mesh [full]: by default 6 speeds 2000-24000 rpm; `full`
 * the case's own 47-speed Campbell (1000-24000 rpm), the measurement of
 * rotor.md. */
#include <complex.h>

#include "test.h"
#include "verify_io.h"
#include "tpjb/rotor.h"

#define RPM (TPJB_PI / 30.0)
#define MAX_SPEEDS 64

/* One Campbell diagram (speeds ascending, one rotor: warm starts). */
static int campbell(const tpjb_rotor_params *p, int n_modes, int n,
                    const double *speeds, tpjb_rotor_modes *out,
                    tpjb_ctx *ctx) {
  tpjb_rotor *r = NULL;
  int st = tpjb_rotor_create(p, ctx, &r);
  tpjb_rotor_eig_params ep;
  tpjb_rotor_eig_params_default(&ep);
  ep.n_modes = n_modes;
  for (int i = 0; i < n && st == 0; i++) {
    st = tpjb_rotor_set_speed(r, speeds[i], ctx);
    if (st == 0) st = tpjb_rotor_modes_compute(r, &ep, &out[i], NULL, ctx);
  }
  if (st) fprintf(stderr, "campbell: %s\n", tpjb_ctx_message(ctx));
  tpjb_rotor_destroy(&r);
  return st;
}

static double complex root(const tpjb_rotor_mode *m) {
  return m->re + I * m->im;
}

int main(int argc, char **argv) {
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  tpjb_io_rotor_case *rc = malloc(sizeof *rc);
  if (tpjb_io_rotor_read("rotor-paper000-w1-thd", NULL, 0, rc, ctx)) {
    fprintf(stderr, "rotor-paper000-w1-thd: %s\n", tpjb_ctx_message(ctx));
    free(rc);
    tpjb_ctx_destroy(&ctx);
    return 1;
  }
  tpjb_case *bc = malloc(sizeof *bc);
  verify_load(ctx, bc, "florence-five-pad", NULL, 0);

  int full = argc > 1 && !strcmp(argv[1], "full");
  static const double subset[] = {2000, 6000, 10000, 14000, 18000, 24000};
  double speeds[MAX_SPEEDS];
  int n = 0;
  if (full)
    for (int i = 0; i < rc->analysis.n_speeds && n < MAX_SPEEDS; i++)
      speeds[n++] = rc->analysis.speeds[i];
  else
    for (int i = 0; i < (int)(sizeof subset / sizeof *subset); i++)
      speeds[n++] = subset[i] * RPM;
  int n_modes = rc->analysis.n_modes;

  /* the rotor mesh as read, and the reference: the bearing case's mesh */
  tpjb_rotor_params *fine = malloc(sizeof *fine);
  *fine = rc->rotor;
  int n_bearings = 0;
  for (int s = 0; s < fine->n_supports; s++) {
    if (fine->supports[s].kind != TPJB_SUPPORT_BEARING) continue;
    const tpjb_mesh_params *m = &rc->rotor.supports[s].bearing.mesh;
    CHECK(m->nx == 30 && m->nz == 10 && m->ny == 10);
    CHECK(rc->rotor.supports[s].bearing.model.level == TPJB_LEVEL_THD);
    fine->supports[s].bearing.mesh = bc->mesh;
    n_bearings++;
  }
  CHECK(n_bearings == 2);
  CHECK(bc->mesh.nx == 60 && bc->mesh.nz == 20 && bc->mesh.ny == 20);
  printf("rotor-paper000-w1-thd: %d bearings on %d x %d x %d against %d x %d "
         "x %d, %d speeds %.0f-%.0f rpm, %d modes\n",
         n_bearings, rc->rotor.supports[0].bearing.mesh.nx,
         rc->rotor.supports[0].bearing.mesh.nz,
         rc->rotor.supports[0].bearing.mesh.ny, bc->mesh.nx, bc->mesh.nz,
         bc->mesh.ny, n, speeds[0] / RPM, speeds[n - 1] / RPM, n_modes);

  /* zeroed: a failed Campbell leaves no modes to compare (and fails) */
  tpjb_rotor_modes *mc = calloc((size_t)n, sizeof *mc);
  tpjb_rotor_modes *mf = calloc((size_t)n, sizeof *mf);
  CHECK_STATUS(campbell(&rc->rotor, n_modes, n, speeds, mc, ctx), 0);
  CHECK_STATUS(campbell(fine, n_modes, n, speeds, mf, ctx), 0);

  double *ef = malloc(sizeof(double) * (size_t)(n * n_modes));
  double *ed = malloc(sizeof(double) * (size_t)(n * n_modes));
  int nl = 0, nh = 0;
  double fl_max = 0, ld_max = 0, fh_max = 0, ld_min = INFINITY;
  for (int i = 0; i < n; i++) {
    CHECK(mc[i].n_modes == n_modes && mf[i].n_modes == n_modes);
    for (int j = 0; j < mc[i].n_modes; j++) {
      const tpjb_rotor_mode *c = &mc[i].modes[j], *f = &mf[i].modes[0];
      for (int k = 1; k < mf[i].n_modes; k++)
        if (cabs(root(&mf[i].modes[k]) - root(c)) < cabs(root(f) - root(c)))
          f = &mf[i].modes[k];
      double rf = fabs(c->damped_frequency - f->damped_frequency) /
                  f->damped_frequency;
      double rd = fabs(c->log_dec - f->log_dec) / fabs(f->log_dec);
      int light = f->log_dec < 1.0;
      printf("  %5.0f rpm mode %d: %9.3f Hz log dec %8.4f (fine %9.3f Hz "
             "%8.4f) %s: frequency %.3f %%, log dec %.2f %%\n",
             speeds[i] / RPM, j + 1, c->damped_frequency / (2 * TPJB_PI),
             c->log_dec, f->damped_frequency / (2 * TPJB_PI), f->log_dec,
             light ? "light" : "heavy", 100 * rf, 100 * rd);
      if (light) {
        CHECK_CLOSE(c->damped_frequency, f->damped_frequency, 0.005, 0);
        CHECK_CLOSE(c->log_dec, f->log_dec, 0,
                    fmax(0.06 * fabs(f->log_dec), 0.003));
        ef[nl] = rf, ed[nl] = rd, nl++;
        fl_max = fmax(fl_max, rf), ld_max = fmax(ld_max, rd);
        ld_min = fmin(ld_min, f->log_dec);
      } else {
        CHECK_CLOSE(c->damped_frequency, f->damped_frequency, 0.03, 0);
        fh_max = fmax(fh_max, rf), nh++;
      }
    }
  }
  CHECK(nl > 0 && nh > 0);
  if (nl > 0) {
    double fmed = test_median(ef, nl), dmed = test_median(ed, nl);
    printf("lightly damped (%d points): frequency median %.3f %%, at most "
           "%.3f %%; log dec median %.2f %%, at most %.2f %% (smallest log "
           "dec %.4f)\n",
           nl, 100 * fmed, 100 * fl_max, 100 * dmed, 100 * ld_max, ld_min);
    CHECK(fmed <= 0.001);
    CHECK(dmed > 0.005); /* the two meshes' solutions are distinct */
  }
  printf("heavily damped (%d points): frequency at most %.3f %%\n", nh,
         100 * fh_max);

  free(ed);
  free(ef);
  free(mf);
  free(mc);
  free(fine);
  free(bc);
  free(rc);
  tpjb_ctx_destroy(&ctx);
  return test_report("verify_rotor_mesh");
}
