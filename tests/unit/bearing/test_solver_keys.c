/* solver.reynolds, solver.energy, solver.solid (bearing.h): the case keys
 * reach the kernels they configure. The defaults equal the kernels' own
 * (tpjb_reynolds_params_default, tpjb_energy_params_default,
 * tpjb_solid_params_default); a value read with --set is the one each
 * pad's Reynolds solver uses; an energy or solid value outside the
 * kernel's range, set in the case struct behind the reader's back, is
 * refused by that kernel when the THD / TEHD solve builds it (so the value
 * is handed down, not dropped), and the reader refuses it with its
 * location. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "test.h"
#include "tpjb/io.h"
#include "tpjb/tpjb.h"

static tpjb_case *read_case(const char *name, const char *const *sets, int n,
                            tpjb_ctx *ctx) {
  tpjb_case *c = malloc(sizeof *c);
  CHECK_STATUS(tpjb_io_case_read(name, sets, n, c, ctx), 0);
  return c;
}

/* the solve's status and message with the case as given */
static int solve(const tpjb_case *c, tpjb_ctx *ctx) {
  tpjb_bearing *b = NULL;
  tpjb_bearing_result *res = malloc(sizeof *res);
  int st = tpjb_bearing_create(c, ctx, &b);
  if (st >= 0) st = tpjb_bearing_solve_static(b, ctx, res);
  tpjb_bearing_destroy(&b);
  free(res);
  return st;
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  CHECK_STATUS(tpjb_ctx_create(NULL, &ctx), 0);

  /* defaults */
  tpjb_case *c = read_case("dtu-two-pad", NULL, 0, ctx);
  tpjb_reynolds_params rp;
  tpjb_reynolds_params_default(&rp);
  CHECK(!memcmp(&rp, &c->solver.reynolds, sizeof rp));
  tpjb_energy_params ep;
  tpjb_energy_params_default(&ep);
  CHECK(!memcmp(&ep, &c->solver.energy, sizeof ep));
  tpjb_solid_params sp;
  tpjb_solid_params_default(&sp);
  CHECK_CLOSE(c->solver.solid.rcond_min, sp.rcond_min, 0.0, 0.0);
  CHECK_CLOSE(c->solver.solid.ritz_drop_rtol, sp.ritz_drop_rtol, 0.0, 0.0);
  free(c);

  /* a Reynolds tolerance read with --set is each pad's */
  const char *s1[] = {"solver.reynolds.pcg_row_rtol=2e-12",
                      "solver.reynolds.pin_release=0.01"};
  c = read_case("dtu-two-pad", s1, 2, ctx);
  CHECK_CLOSE(c->solver.reynolds.pcg_row_rtol, 2e-12, 0.0, 0.0);
  tpjb_bearing *b = NULL;
  CHECK_STATUS(tpjb_bearing_create(c, ctx, &b), 0);
  for (int i = 0; i < tpjb_bearing_n_pads(b); i++) {
    const tpjb_reynolds_params *q = tpjb_pad_reynolds_params(tpjb_bearing_pad(b, i));
    CHECK_CLOSE(q->pcg_row_rtol, 2e-12, 0.0, 0.0);
    CHECK_CLOSE(q->pin_release, 0.01, 0.0, 0.0);
    CHECK_CLOSE(q->pcg_rtol, rp.pcg_rtol, 0.0, 0.0);
  }
  tpjb_bearing_destroy(&b);
  /* out of the solver's range behind the reader: refused at create */
  c->solver.reynolds.rcond_min = 0.5;
  CHECK_STATUS(solve(c, ctx), TPJB_ERR_INPUT);
  CHECK(strstr(tpjb_ctx_message(ctx), "rcond_min") != NULL);
  free(c);

  /* energy: the THD solve builds its energy solvers with the case's */
  const char *s2[] = {"model.level=thd", "mesh.circumferential=12",
                      "mesh.axial=8", "mesh.film=6"};
  c = read_case("dtu-two-pad", s2, 4, ctx);
  CHECK_STATUS(solve(c, ctx) >= 0, 1);
  c->solver.energy.line_max_sweeps = 0;
  CHECK_STATUS(solve(c, ctx), TPJB_ERR_INPUT);
  CHECK(strstr(tpjb_ctx_message(ctx), "line_max_sweeps") != NULL);
  free(c);

  /* solid: a conditioning floor above the pad models' own estimate (about
   * 0.05-0.12 on this mesh) is refused by the TEHD setup */
  const char *s3[] = {"mesh.circumferential=12", "mesh.axial=8", "mesh.film=6",
                      "solver.solid.rcond_min=0.9"};
  c = read_case("florence-five-pad-tehd", s3, 4, ctx);
  CHECK_CLOSE(c->solver.solid.rcond_min, 0.9, 0.0, 0.0);
  int st = solve(c, ctx);
  CHECK(st < 0);
  free(c);
  c = read_case("florence-five-pad-tehd", s3, 3, ctx);
  CHECK(solve(c, ctx) >= 0);
  free(c);

  /* the reader: out of range with the key named */
  c = malloc(sizeof *c);
  const char *s4[] = {"solver.energy.line_stall_ratio=1"};
  CHECK_STATUS(tpjb_io_case_read("dtu-two-pad", s4, 1, c, ctx), TPJB_ERR_INPUT);
  CHECK(strstr(tpjb_ctx_message(ctx), "solver.energy.line_stall_ratio") != NULL);
  const char *s5[] = {"solver.solid.ritz_drop_rtol=0.1"};
  CHECK_STATUS(tpjb_io_case_read("dtu-two-pad", s5, 1, c, ctx), TPJB_ERR_INPUT);
  CHECK(strstr(tpjb_ctx_message(ctx), "solver.solid.ritz_drop_rtol") != NULL);
  free(c);

  tpjb_ctx_destroy(&ctx);
  return test_report("test_solver_keys");
}
