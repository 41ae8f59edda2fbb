/* The film-pad heat exchange of the TEHD iteration (docs/theory/tehd.md
 * §1) solved by SUNDIALS SPGMR against the solution of the hand-written
 * restarted GMRES it replaced: the five-pad TEHD case on a coarse grid,
 * solved from scratch; every film temperature, pad-face temperature and
 * added film thickness of every pad, and the summary results, agree with
 * the answer file written by the old solver (the same Krylov method to the
 * same tolerance, 1e-10 of the right-hand side: the outer iterations take
 * the same path and the fields agree to 1e-10 of each field's largest
 * value; temperatures relative to the supply temperature's rise).
 *   test_tehd_interface ANSWER          compare
 *   test_tehd_interface ANSWER --write  rewrite the answer file */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test.h"
#include "tpjb/io.h"
#include "tpjb/tpjb.h"

#define RTOL 1e-10

static const char *sets[] = {"mesh.circumferential=16", "mesh.axial=8",
                             "mesh.film=6", "tehd.radial_elements=2"};

/* One named field: n values. */
static void put(FILE *f, const char *name, const double *v, size_t n) {
  fprintf(f, "%s %zu\n", name, n);
  for (size_t m = 0; m < n; m++) fprintf(f, "%.17g\n", v[m]);
}

/* Compare field `name` with the next one in the answer file: max |a - b|
 * over the field <= RTOL max(|b|) (offset: subtracted from both first,
 * the supply temperature for temperatures). */
static void cmp(FILE *f, const char *name, const double *v, size_t n,
                double offset) {
  char nm[64];
  size_t nn = 0;
  if (fscanf(f, "%63s %zu", nm, &nn) != 2 || strcmp(nm, name) || nn != n) {
    printf("FAIL answer file: expected field %s of %zu values\n", name, n);
    test_failures++;
    test_checks++;
    return;
  }
  double dmax = 0.0, ref = 0.0;
  for (size_t m = 0; m < n; m++) {
    double b = 0.0;
    if (fscanf(f, "%lf", &b) != 1) b = NAN;
    if (fabs(b - offset) > ref) ref = fabs(b - offset);
    double d = fabs((v[m] - offset) - (b - offset));
    if (!(d <= dmax)) dmax = d;
  }
  test_checks++;
  if (!(dmax <= RTOL * ref)) {
    printf("FAIL %s: max difference %.3e > %.0e x %.6e\n", name, dmax, RTOL,
           ref);
    test_failures++;
  }
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: test_tehd_interface ANSWER [--write]\n");
    return 2;
  }
  const int write = argc > 2 && !strcmp(argv[2], "--write");
  tpjb_ctx *ctx = NULL;
  CHECK_STATUS(tpjb_ctx_create(NULL, &ctx), TPJB_SUCCESS);
  static tpjb_case c;
  static tpjb_bearing_result res;
  tpjb_bearing *b = NULL;
  CHECK_STATUS(tpjb_io_case_read("florence-five-pad-tehd", sets,
                                 (int)(sizeof sets / sizeof *sets), &c, ctx),
               TPJB_SUCCESS);
  CHECK_STATUS(tpjb_bearing_create(&c, ctx, &b), TPJB_SUCCESS);
  int st = tpjb_bearing_solve_static(b, ctx, &res);
  CHECK(st >= 0);
  if (st < 0) printf("  %s\n", tpjb_ctx_message(ctx));
  FILE *f = fopen(argv[1], write ? "w" : "r");
  CHECK(f != NULL);
  if (f && st >= 0) {
    const double Ts = res.T_supply;
    const double scal[] = {res.journal[0],  res.journal[1], res.T_max,
                           res.T_journal,   res.dissipation, res.heat_pad,
                           res.h_min,       res.hot_clearance,
                           res.clearance_change};
    const size_t ns = sizeof scal / sizeof *scal;
    if (write) put(f, "summary", scal, ns);
    else cmp(f, "summary", scal, ns, 0.0);
    const tpjb_film *film = tpjb_bearing_pad_film(b, 0);
    int nx, nz, ny = 0;
    tpjb_film_size(film, &nx, &nz);
    double *face = malloc(sizeof(double) * (size_t)nx * nz);
    for (int i = 0; i < res.n_pads && face; i++) {
      char name[64];
      const double *T = tpjb_bearing_pad_temperature(b, i, &ny);
      const double *w = tpjb_bearing_pad_deformation(b, i);
      for (int m = 0; m < nx * nz; m++)
        face[m] = tpjb_bearing_pad_face_temperature(b, i, m);
      const size_t nT = (size_t)nx * nz * ny, nc = (size_t)nx * nz;
      snprintf(name, sizeof name, "pad%d.T", i + 1);
      if (write) put(f, name, T, nT);
      else cmp(f, name, T, nT, Ts);
      snprintf(name, sizeof name, "pad%d.T_face", i + 1);
      if (write) put(f, name, face, nc);
      else cmp(f, name, face, nc, Ts);
      snprintf(name, sizeof name, "pad%d.w", i + 1);
      if (write) put(f, name, w, nc);
      else cmp(f, name, w, nc, 0.0);
    }
    free(face);
  }
  if (f) fclose(f);
  if (!write)
    printf("THD iterations %d, T_max %.6f C\n", res.thd_iterations,
           res.T_max - 273.15);
  tpjb_bearing_destroy(&b);
  tpjb_ctx_destroy(&ctx);
  return test_report("test_tehd_interface");
}
