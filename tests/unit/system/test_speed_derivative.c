/* dF/domega of a bearing system (tpjb_system_speed_derivative, the speed
 * term of the film expansion, docs/theory/transient.md T17c) against
 * central finite differences of the system's own residual in the speed of
 * its conditions, at a state off the equilibrium with rates:
 *
 *   (F(x, v; W (1 + h)) - F(x, v; W (1 - h))) / (2 h W),   h = 1e-6,
 *
 * compared in the force scales (each row over its f_scale): max |fd - d| /
 * max |d| <= 1e-6. Expected: at a fixed cavitated set and frozen
 * properties the laminar film force is linear in W (no truncation error);
 * the turbulent flow factors are smooth in Re (truncation (h)^2 ~ 1e-12);
 * round-off ~ 1e-16 |F| / (h |dF/dW| W) ~ 1e-10. A change of the
 * cavitated set within +-h W would show as an O(1) error. Cases:
 * florence-five-pad (HD, five tilting pads), plain-journal (360 deg,
 * periodic), dtu-two-pad at THD (the frozen temperature fields'
 * properties), florence-five-pad with its faces in the turbulence
 * transition band (the flow factors' Re-derivative enters); and the
 * Euler identity of a homogeneous film (florence-five-pad: laminar, zero
 * boundary pressures): the force is then linear in (W, v) jointly at a
 * fixed cavitated set, F_film = W dF/dW + dF/dv v, to round-off, and the
 * turbulent film is measurably not. */
#include <stdlib.h>

#include "test.h"
#include "tpjb/bearing.h"
#include "tpjb/io.h"
#include "tpjb/system.h"

#define NX TPJB_SYSTEM_MAX_DOFS

static double fd_case(const char *name, const char *const *sets, int ns,
                      double *euler, tpjb_ctx *ctx) {
  tpjb_case *c = malloc(sizeof *c);
  tpjb_bearing_result *res = malloc(sizeof *res);
  tpjb_pad_eval *ev = malloc(sizeof *ev * TPJB_MAX_PADS);
  double *Jv = malloc(sizeof(double) * NX * NX);
  double err = INFINITY;
  CHECK_STATUS(tpjb_io_case_read(name, sets, ns, c, ctx), 0);
  tpjb_bearing *b = NULL;
  CHECK_STATUS(tpjb_bearing_create(c, ctx, &b), 0);
  CHECK_STATUS(tpjb_bearing_solve_static(b, ctx, res), 0);
  tpjb_system *S = b ? tpjb_bearing_system(b) : NULL;
  if (S) {
    tpjb_system_map_spec spec;
    memset(&spec, 0, sizeof spec);
    spec.journal = 1;
    spec.force_scale = hypot(c->operating.load[0], c->operating.load[1]);
    tpjb_system_map map;
    tpjb_system_map_build(S, &spec, &map);
    double x[NX], v[NX], F[NX], Fp[NX], Fm[NX], d[NX];
    const tpjb_system_state *st = tpjb_system_state_of(S);
    tpjb_system_gather(&map, st, x);
    const tpjb_pad_conditions c0 = *tpjb_system_conditions(S);
    const double W = c0.omega;
    /* off the equilibrium by 2 % of the scales, rates of 5 % of scale x W */
    for (int j = 0; j < map.n; j++) {
      x[j] += 0.02 * map.dof[j].x_scale * (j % 2 ? 1.0 : -0.5);
      v[j] = 0.05 * map.dof[j].x_scale * W * (j % 3 ? 1.0 : -1.0);
    }
    CHECK_STATUS(tpjb_system_residual(S, &map, x, v, 0.0, F, NULL, Jv, ev, ctx), 0);
    CHECK_STATUS(tpjb_system_speed_derivative(S, &map, d, NULL, NULL, ctx), 0);
    const double h = 1e-6;
    tpjb_pad_conditions cp = c0, cm = c0;
    cp.omega = W * (1.0 + h);
    cm.omega = W * (1.0 - h);
    tpjb_system_set_conditions(S, &cp);
    CHECK_STATUS(tpjb_system_residual(S, &map, x, v, 0.0, Fp, NULL, NULL, ev, ctx), 0);
    tpjb_system_set_conditions(S, &cm);
    CHECK_STATUS(tpjb_system_residual(S, &map, x, v, 0.0, Fm, NULL, NULL, ev, ctx), 0);
    tpjb_system_set_conditions(S, &c0);
    double emax = 0.0, amax = 0.0, eu = 0.0, fmx = 0.0;
    double Lw[4];
    tpjb_system_load(S, 0.0, Lw);
    for (int i = 0; i < map.n; i++) {
      const double fs = map.dof[i].f_scale;
      const double fd = (Fp[i] - Fm[i]) / (2.0 * h * W);
      emax = fmax(emax, fabs(fd - d[i]) * W / fs);
      amax = fmax(amax, fabs(d[i]) * W / fs);
      /* the films' part of F: the load off the journal rows (the pivots
       * are rigid in these cases, the tilt unrestrained) */
      double Ff = F[i] - (map.dof[i].pad < 0 ? Lw[map.dof[i].kind] : 0.0);
      double lin = W * d[i];
      for (int j = 0; j < map.n; j++) lin += Jv[i + map.n * j] * v[j];
      eu = fmax(eu, fabs(Ff - lin) / fs);
      fmx = fmax(fmx, fabs(Ff) / fs);
    }
    err = emax / amax;
    if (euler) *euler = eu / fmx;
    printf("%s:", name);
    for (int k = 0; k < ns; k++) printf(" %s", sets[k]);
    printf(": %d DOFs, W %.1f rad/s, max |dF/dW| W %.4g (scaled), fd "
           "difference %.3e; Euler F - W dF/dW - dF/dv v: %.3e of F\n",
           map.n, W, amax, err, eu / fmx);
  }
  tpjb_bearing_destroy(&b);
  free(c);
  free(res);
  free(ev);
  free(Jv);
  return err;
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  const char *ff[] = {"mesh.circumferential=30", "mesh.axial=10"};
  double eu = 0.0;
  CHECK(fd_case("florence-five-pad", ff, 2, &eu, ctx) <= 1e-6);
  const char *pj[] = {"mesh.circumferential=36", "mesh.axial=12"};
  CHECK(fd_case("plain-journal", pj, 2, NULL, ctx) <= 1e-6);
  const char *th[] = {"model.level=thd", "mesh.circumferential=30", "mesh.axial=10"};
  CHECK(fd_case("dtu-two-pad", th, 3, NULL, ctx) <= 1e-6);
  const char *tu[] = {"mesh.circumferential=30", "mesh.axial=10",
                      "model.turbulence={model: ng_pan, re_lower: 20, re_upper: 2000}"};
  double eut = 0.0;
  CHECK(fd_case("florence-five-pad", tu, 3, &eut, ctx) <= 1e-6);
  /* florence-five-pad's film is homogeneous (laminar, groove and side
   * pressures 0, the Reynolds condition at p_cav = 0): Euler's identity to
   * round-off; the turbulent one is not (its factors follow Re) */
  CHECK(eu <= 1e-9);
  CHECK(eut > 1e-6);
  tpjb_ctx_destroy(&ctx);
  return test_report("test_speed_derivative");
}
