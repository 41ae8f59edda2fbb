/* solver.robust (tpjb_robust_params, src/bearing/robust_params.c): the
 * defaults are the former literals of the robust path and pass
 * tpjb_case_check; each field just outside its documented range
 * (docs/user/input.md) is rejected by tpjb_case_check with TPJB_ERR_INPUT
 * and a message naming solver.robust.<key>, and the range's own bounds
 * (where closed) are accepted. */
#include "test.h"
#include "tpjb/io.h"
#include "tpjb/tpjb.h"

typedef struct {
  const char *key;
  int is_int;
  size_t off;
  double bad_lo, bad_hi; /* just outside the range (NAN: no such side) */
  double ok_lo, ok_hi;   /* inside, at a closed bound where there is one */
} field;

#define D(k, lo, hi, olo, ohi)                                                 \
  {#k, 0, offsetof(tpjb_robust_params, k), lo, hi, olo, ohi}
#define I(k, lo, hi) {#k, 1, offsetof(tpjb_robust_params, k), lo - 1, hi + 1, lo, hi}

static const field fields[] = {
    D(pressure_tol, -1e-12, 1.0, 0.0, 0.999),
    I(pivot_start_iters, 1, 1000),
    D(pivot_start_tol, 0.0, 1.0, 1e-300, 0.999),
    D(s_probe, 0.0, 0.5, 1e-12, 0.499),
    D(pad_tol, 0.0, 1.0 + 1e-12, 1e-12, 1.0),
    D(pad_accept, 0.999, 1.1e12, 1.0, 1e12),
    I(tilt_max_iter, 1, 100000),
    I(pad_max_iter, 1, 100000),
    I(max_backtrack, 0, 100),
    D(polish_residual, -1e-12, 1.0, 0.0, 0.999),
    D(capacity_hmin, -1e-12, 1.0 + 1e-12, 0.0, 1.0),
    I(capacity_probes, 1, 52),
    D(cont_start, 0.0, 1.0 + 1e-12, 1e-9, 1.0),
    I(cont_solves, 1, 100000),
    D(cont_min_factor, 1.0, 2.0, 1.0 + 1e-9, 1.999),
    D(cone_angle_eps, -1e-12, 0.1 + 1e-12, 0.0, 0.1),
    I(polar_nphi, 4, 100000),
    D(polar_dmax, 0.0, 1.1e6, 1e-9, 1e6),
    I(polar_bisect, 0, 60),
    I(polar_rf_iters, 1, 100000),
    I(polar_fold_extend, 0, 64)};

static void set(tpjb_case *c, const field *f, double v) {
  char *p = (char *)&c->solver.robust + f->off;
  if (f->is_int) *(int *)p = (int)v;
  else *(double *)p = v;
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  CHECK_STATUS(tpjb_ctx_create(NULL, &ctx), TPJB_SUCCESS);
  /* a valid case: the built-in dtu-two-pad */
  const char *text = tpjb_io_builtin_text("dtu-two-pad");
  CHECK(text != NULL);
  tpjb_case c0;
  CHECK_STATUS(tpjb_io_case_parse(text, strlen(text), "dtu-two-pad", NULL, 0,
                                  &c0, ctx),
               TPJB_SUCCESS);
  const tpjb_robust_params *r = &c0.solver.robust;
  /* the defaults: the values the robust path had as literals */
  CHECK(r->pressure_tol == 1e-9 && r->pivot_start_iters == 40 &&
        r->pivot_start_tol == 1e-9 && r->s_probe == 1e-4 &&
        r->pad_tol == 0.1 && r->pad_accept == 1e3 &&
        r->tilt_max_iter == 80 && r->pad_max_iter == 60 &&
        r->max_backtrack == 12 && r->polish_residual == 1e-6 &&
        r->capacity_hmin == 0.1 && r->capacity_probes == 12 &&
        r->cont_start == 0.03125 && r->cont_solves == 40 &&
        r->cont_min_factor == 1.01 && r->cone_angle_eps == 1e-9 &&
        r->polar_nphi == 72 && r->polar_dmax == 64.0 &&
        r->polar_bisect == 14 && r->polar_rf_iters == 100 &&
        r->polar_fold_extend == 8);
  CHECK_STATUS(tpjb_case_check(&c0, ctx), TPJB_SUCCESS);
  for (size_t k = 0; k < sizeof fields / sizeof *fields; k++) {
    const field *f = &fields[k];
    char want[80];
    snprintf(want, sizeof want, "solver.robust.%s: must be in", f->key);
    const double bad[2] = {f->bad_lo, f->bad_hi}, ok[2] = {f->ok_lo, f->ok_hi};
    for (int s = 0; s < 2; s++) {
      tpjb_case c = c0;
      set(&c, f, bad[s]);
      CHECK_STATUS(tpjb_case_check(&c, ctx), TPJB_ERR_INPUT);
      if (strncmp(tpjb_ctx_message(ctx), want, strlen(want)) != 0) {
        fprintf(stderr, "%s = %g: message \"%s\"\n", f->key, bad[s],
                tpjb_ctx_message(ctx));
        CHECK(0);
      }
      tpjb_ctx_clear(ctx);
      c = c0;
      set(&c, f, ok[s]);
      CHECK_STATUS(tpjb_case_check(&c, ctx), TPJB_SUCCESS);
      tpjb_ctx_clear(ctx);
    }
  }
  /* the case keys reach the struct (schema_solver.c), and the reader
   * rejects a value outside the range with the key's path */
  {
    const char *sets[] = {"solver.robust.cont_solves=7",
                          "solver.robust.polar_dmax=128",
                          "solver.robust.s_probe=2e-4"};
    tpjb_case c;
    CHECK_STATUS(tpjb_io_case_parse(text, strlen(text), "dtu-two-pad", sets,
                                    3, &c, ctx),
                 TPJB_SUCCESS);
    CHECK(c.solver.robust.cont_solves == 7);
    CHECK(c.solver.robust.polar_dmax == 128.0);
    CHECK(c.solver.robust.s_probe == 2e-4);
    CHECK(c.solver.robust.polar_nphi == 72); /* the others keep defaults */
    const char *bad[] = {"solver.robust.polar_bisect=61"};
    CHECK_STATUS(tpjb_io_case_parse(text, strlen(text), "dtu-two-pad", bad, 1,
                                    &c, ctx),
                 TPJB_ERR_INPUT);
    CHECK(strstr(tpjb_ctx_message(ctx), "solver.robust.polar_bisect") != NULL);
    tpjb_ctx_clear(ctx);
  }
  tpjb_ctx_destroy(&ctx);
  return test_report("test_robust_params");
}
