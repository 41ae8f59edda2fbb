/* Post-processing and sweeps (src/output: results_read.c, case_json.c, vtk.c,
 * hdf5.c; src/sweep: table.c): a results folder read back equals the solved fields;
 * results.h5 holds the same fields; a sweep plan is the product of its
 * keys with ranges in the given unit, its chains cover every point once,
 * and bad specs are TPJB_ERR_INPUT naming the key. Runs in the source
 * folder; writes under a temporary folder. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "plot/plot_impl.h"
#include "test.h"
#include "tpjb/sweep.h"

#ifdef TPJB_HAVE_HDF5
#include <hdf5.h>
#endif

static void test_folder(tpjb_ctx *ctx, const char *dir, const char *level) {
  char set_level[64];
  snprintf(set_level, sizeof set_level, "model.level=%s", level);
  const char *sets[] = {"mesh.circumferential=12", "mesh.axial=8", "mesh.film=6",
                        set_level};
  tpjb_case c;
  tpjb_io_output oo;
  CHECK_STATUS(tpjb_io_case_read_output("dtu-two-pad", sets, 4, &c, &oo, ctx), 0);
  CHECK(oo.format == TPJB_FORMAT_CSV && !oo.plots && !oo.vtk && !oo.report);
  tpjb_bearing *b = NULL;
  tpjb_bearing_result *r = calloc(1, sizeof *r);
  CHECK_STATUS(tpjb_bearing_create(&c, ctx, &b), 0);
  int st = tpjb_bearing_solve_static(b, ctx, r);
  CHECK(st >= 0);
  CHECK_STATUS(tpjb_io_write_results(dir, &c, b, r, ctx), 0);
  CHECK_STATUS(tpjb_io_write_case(dir, &c, ctx), 0);
  CHECK_STATUS(tpjb_io_write_vtk(dir, &c, b, r, ctx), 0);

  tpjb__results rr;
  CHECK_STATUS(tpjb__results_read(dir, &rr, ctx), 0);
  CHECK(rr.n_pads == 2);
  CHECK(rr.thd == (c.model.level == TPJB_LEVEL_THD));
  CHECK_CLOSE(tpjb__jnum(rr.casej, "bearing.journal_radius_m"), c.bearing.R, 1e-12, 0);
  CHECK_CLOSE(tpjb__jnum(rr.summary, "h_min_m"), r->h_min, 1e-10, 0);
  for (int i = 0; i < rr.n_pads; i++) {
    const tpjb__pad_fields *f = &rr.pads[i];
    CHECK(f->nx == 12 && f->nz == 8);
    double pmax = 0, hmin = 1;
    for (int k = 0; k < f->nx * f->nz; k++) {
      if (f->p[k] > pmax) pmax = f->p[k];
      if (f->h[k] < hmin) hmin = f->h[k];
    }
    CHECK_CLOSE(pmax, r->pads[i].p_max, 1e-9, 0);
    CHECK_CLOSE(hmin, r->pads[i].h_min, 1e-9, 0);
    CHECK((f->Tf != NULL) == rr.thd);
    CHECK((f->ny == 6) == rr.thd);
    CHECK(f->z[0] < 0 && f->z[f->nz - 1] > 0); /* the whole length */
  }
#ifdef TPJB_HAVE_HDF5
  CHECK_STATUS(tpjb_io_write_hdf5(dir, &c, b, r, ctx), 0);
  char path[1200];
  snprintf(path, sizeof path, "%s/results.h5", dir);
  hid_t h5 = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  CHECK(h5 >= 0);
  for (int i = 0; h5 >= 0 && i < rr.n_pads; i++) {
    const tpjb__pad_fields *f = &rr.pads[i];
    char name[64];
    snprintf(name, sizeof name, "/pads/pad%d/p_Pa", i + 1);
    hid_t d = H5Dopen2(h5, name, H5P_DEFAULT);
    CHECK(d >= 0);
    hid_t sp = H5Dget_space(d);
    hsize_t dims[2] = {0, 0};
    CHECK(H5Sget_simple_extent_ndims(sp) == 2);
    H5Sget_simple_extent_dims(sp, dims, NULL);
    CHECK(dims[0] == (hsize_t)f->nz && dims[1] == (hsize_t)f->nx);
    double *v = malloc((size_t)f->nx * f->nz * sizeof *v);
    CHECK(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) >= 0);
    double worst = 0;
    for (int k = 0; k < f->nx * f->nz; k++) {
      double e = fabs(v[k] - f->p[k]) / (fabs(f->p[k]) + 1.0);
      if (e > worst) worst = e;
    }
    CHECK_CLOSE(worst, 0.0, 0, 1e-8); /* padN.csv has 10 digits */
    free(v);
    H5Sclose(sp);
    H5Dclose(d);
    snprintf(name, sizeof name, "/pads/pad%d/T_C", i + 1);
    CHECK((H5Lexists(h5, name, H5P_DEFAULT) > 0) == rr.thd);
  }
  if (h5 >= 0) {
    CHECK(H5Lexists(h5, "/summary_json", H5P_DEFAULT) > 0);
    H5Fclose(h5);
  }
#endif
  tpjb__results_free(&rr);
  tpjb_bearing_destroy(&b);
  free(r);
}

/* The cross-film order of every output (docs/user/output.md: xi = 0 the
 * journal surface, 1 the pad surface). With the journal held at 43 C the
 * layer next to the journal (xi = 0.5/ny, the first row of each angle of
 * padN_crossfilm.csv) is the layer nearest 43 C, and the layer next to the
 * adiabatic pad face the one nearest the pad-face temperature; results.h5's
 * T_C[l] at mid-length is padN_crossfilm.csv's layer l. */
static void test_crossfilm_order(tpjb_ctx *ctx, const char *dir) {
  const char *sets[] = {"mesh.circumferential=16", "mesh.axial=8", "mesh.film=8",
                        "model.level=thd", "operating.journal_temperature=43 degC"};
  tpjb_case c;
  CHECK_STATUS(tpjb_io_case_read("dtu-two-pad", sets, 5, &c, ctx), 0);
  tpjb_bearing *b = NULL;
  tpjb_bearing_result *r = calloc(1, sizeof *r);
  CHECK_STATUS(tpjb_bearing_create(&c, ctx, &b), 0);
  CHECK(tpjb_bearing_solve_static(b, ctx, r) >= 0);
  CHECK_CLOSE(r->T_journal - 273.15, 43.0, 0, 1e-9);
  CHECK_STATUS(tpjb_io_write_results(dir, &c, b, r, ctx), 0);
  tpjb__results rr;
  CHECK_STATUS(tpjb__results_read(dir, &rr, ctx), 0);
#ifdef TPJB_HAVE_HDF5
  CHECK_STATUS(tpjb_io_write_hdf5(dir, &c, b, r, ctx), 0);
  char path[1200];
  snprintf(path, sizeof path, "%s/results.h5", dir);
  hid_t h5 = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  CHECK(h5 >= 0);
#endif
  for (int i = 0; i < rr.n_pads; i++) {
    const tpjb__pad_fields *f = &rr.pads[i];
    CHECK(f->ny == 8);
    if (f->ny != 8) continue;
    CHECK_CLOSE(f->xi[0], 0.5 / 8, 0, 1e-12);
    int off_journal = 0, off_pad = 0;
    double spread = 0.0;
    int nxs, nzs;
    tpjb_film_size(tpjb_bearing_pad_film(b, i), &nxs, &nzs);
    int jm = tpjb_film_is_half(tpjb_bearing_pad_film(b, i)) ? 0 : nzs / 2;
    for (int ix = 0; ix < f->nx; ix++) {
      const double *T = f->Tx + (size_t)f->ny * ix;
      double Tface = tpjb_bearing_pad_face_temperature(b, i, ix + nxs * jm) - 273.15;
      for (int l = 1; l < f->ny; l++)
        if (fabs(T[l] - 43.0) < fabs(T[0] - 43.0)) off_journal++;
      if (fabs(T[0] - Tface) < fabs(T[f->ny - 1] - Tface)) off_pad++;
      if (fabs(T[f->ny - 1] - T[0]) > spread) spread = fabs(T[f->ny - 1] - T[0]);
    }
    CHECK(off_journal == 0);
    CHECK(off_pad == 0);
    CHECK(spread > 1.0); /* the film is not uniform: the order is visible */
#ifdef TPJB_HAVE_HDF5
    char name[64];
    snprintf(name, sizeof name, "/pads/pad%d/T_C", i + 1);
    hid_t d = h5 >= 0 ? H5Dopen2(h5, name, H5P_DEFAULT) : -1;
    CHECK(d >= 0);
    if (d < 0) continue;
    size_t nc = (size_t)f->nx * f->nz;
    double *v = malloc(nc * f->ny * sizeof *v);
    CHECK(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) >= 0);
    double worst = 0.0;
    for (int l = 0; l < f->ny; l++)
      for (int ix = 0; ix < f->nx; ix++) {
        double e = fabs(v[l * nc + ix + (size_t)f->nx * (f->nz / 2)] -
                        f->Tx[l + (size_t)f->ny * ix]);
        if (e > worst) worst = e;
      }
    CHECK_CLOSE(worst, 0.0, 0, 1e-5); /* the CSV has 8 digits */
    free(v);
    H5Dclose(d);
#endif
  }
#ifdef TPJB_HAVE_HDF5
  if (h5 >= 0) H5Fclose(h5);
#endif
  tpjb__results_free(&rr);
  tpjb_bearing_destroy(&b);
  free(r);
}

/* TEHD: padN.csv's w_m is read back (7 columns), and the field drawn as
 * plots/padN_deformation (tpjb__pad_face_displacement) has the extremes of
 * the summary's pads[].deformation (w_max_m, w_min_m: the solid's own face
 * displacement, computed apart from the CSV). */
static void test_tehd_folder(tpjb_ctx *ctx, const char *dir) {
  const char *sets[] = {"mesh.circumferential=12", "mesh.axial=6", "mesh.film=6"};
  tpjb_case c;
  CHECK_STATUS(tpjb_io_case_read("florence-five-pad-tehd", sets, 3, &c, ctx), 0);
  tpjb_bearing *b = NULL;
  tpjb_bearing_result *r = calloc(1, sizeof *r);
  CHECK_STATUS(tpjb_bearing_create(&c, ctx, &b), 0);
  CHECK(tpjb_bearing_solve_static(b, ctx, r) >= 0);
  CHECK_STATUS(tpjb_io_write_results(dir, &c, b, r, ctx), 0);
  tpjb__results rr;
  CHECK_STATUS(tpjb__results_read(dir, &rr, ctx), 0);
  CHECK(rr.n_pads == 5 && rr.thd);
  char names[5 * TPJB_MAX_PADS + 4][64];
  int nn = tpjb__plot_names(&rr, names, 5 * TPJB_MAX_PADS + 4), ndef = 0;
  for (int k = 0; k < nn; k++) ndef += strstr(names[k], "_deformation") != NULL;
  CHECK(ndef == 5);
  for (int i = 0; i < rr.n_pads; i++) {
    const tpjb__pad_fields *f = &rr.pads[i];
    CHECK(f->w != NULL);
    if (!f->w) continue;
    size_t nc = (size_t)f->nx * f->nz;
    double *w = malloc(nc * sizeof *w);
    CHECK(tpjb__pad_face_displacement(&rr, i, w) == 1);
    double lo = INFINITY, hi = -INFINITY;
    for (size_t k = 0; k < nc; k++) {
      if (w[k] < lo) lo = w[k];
      if (w[k] > hi) hi = w[k];
    }
    char key[64];
    snprintf(key, sizeof key, "pads.%d.deformation.w_max_m", i);
    double wmax = tpjb__jnum(rr.summary, key);
    snprintf(key, sizeof key, "pads.%d.deformation.w_min_m", i);
    double wmin = tpjb__jnum(rr.summary, key);
    /* the CSV has 10 digits; the relaxed film field and the solid's last
     * solve agree to the TEHD tolerance (measured: 1e-12 m) */
    double tol = 1e-3 * (wmax - wmin);
    CHECK_CLOSE(hi, wmax, 0, tol);
    CHECK_CLOSE(lo, wmin, 0, tol);
    CHECK(wmax - wmin > 1e-7); /* a real crowning, microns */
    free(w);
  }
  /* HD and THD folders have no w */
  CHECK(tpjb__pad_face_displacement(&rr, 7, NULL) == 0);
  tpjb__results_free(&rr);
  tpjb_bearing_destroy(&b);
  free(r);
}

/* A bad header is reported with the offending column's name (formatted
 * before the file's text is freed: was a use after free). */
static void put_text(const char *dir, const char *name, const char *text) {
  char path[1200];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  FILE *f = fopen(path, "w");
  CHECK(f != NULL);
  if (f) {
    fputs(text, f);
    fclose(f);
  }
}

static void test_bad_header(tpjb_ctx *ctx, const char *dir) {
  CHECK(mkdir(dir, 0755) == 0);
  put_text(dir, "summary.json", "{\"pads\": [{}]}\n");
  put_text(dir, "pad1.csv", "theta_deg,z_m,h_m,p_Pa,bogus_column\n1,2,3,4,5\n");
  tpjb__results rr;
  CHECK_STATUS(tpjb__results_read(dir, &rr, ctx), TPJB_ERR_INPUT);
  const char *msg = tpjb_ctx_message(ctx);
  CHECK(msg && strstr(msg, "pad1.csv:1: unexpected column 'bogus_column' "
                           "(expected 'T_face_C')"));
  put_text(dir, "pad1.csv", "theta_deg,z_m,h_m,p_Pa,T_face_C\n1,2,3,4,5\n");
  CHECK_STATUS(tpjb__results_read(dir, &rr, ctx), TPJB_ERR_INPUT);
  msg = tpjb_ctx_message(ctx);
  CHECK(msg && strstr(msg, "pad1.csv:1: 5 columns, expected 4, 6 or 7"));
}

/* Numbers of the report as engineers read them. */
static void test_report_number(void) {
  static const struct {
    double x, res;
    const char *want;
  } t[] = {{10000.0, 0, "10000"},         {8000.0, 1e-6, "8000"},
           {123456.7, 0, "123457"},       {43.0712, 1e-6, "43.07"},
           {43.0, 1e-6, "43"},            {0.0539678, 0, "0.05397"},
           {999.96, 0, "1000"},           {-7462.4, 1e-6, "-7462"},
           {-1.168e-11, 1e-6, "0"},       {3.161e-14, 1e-4, "0"},
           {0.0, 0, "0"},                 {2.7e-14, 0, "2.7&times;10<sup>-14</sup>"},
           {1e-9, 0, "1&times;10<sup>-9</sup>"}, {3.0e7, 1e-3, "30000000"},
           {2.5e12, 0, "2.5&times;10<sup>12</sup>"}, {NAN, 0, "n/a"},
           {INFINITY, 0, "n/a"}};
  for (size_t k = 0; k < sizeof t / sizeof t[0]; k++) {
    char buf[96];
    tpjb__report_number(buf, sizeof buf, t[k].x, t[k].res);
    if (strcmp(buf, t[k].want))
      fprintf(stderr, "report number %.17g (res %g): \"%s\", expected \"%s\"\n",
              t[k].x, t[k].res, buf, t[k].want);
    CHECK_STR(buf, t[k].want);
  }
}

static void test_plan(tpjb_ctx *ctx) {
  const char *specs[] = {"operating.speed=1000 rpm:3000 rpm:3",
                         "operating.load[2]=-100, -200,-300,-400"};
  const char *sets[] = {"mesh.circumferential=12"};
  tpjb_sweep *s = NULL;
  CHECK_STATUS(tpjb_sweep_create("plain-journal", sets, 1, specs, 2, ctx, &s), 0);
  if (!s) return;
  CHECK(tpjb_sweep_n_points(s) == 12);
  CHECK(tpjb_sweep_n_keys(s) == 2);
  CHECK_STR(tpjb_sweep_key(s, 1), "operating.load[2]");
  CHECK(tpjb_sweep_warm(s));
  char label[256];
  tpjb_sweep_point_label(s, 5, label, sizeof label);
  CHECK_STR(label, "operating.speed=2000 rpm, operating.load[2]=-200");
  /* chains: along the last key, every point exactly once */
  int seen[12] = {0};
  for (int ch = 0; ch < tpjb_sweep_n_chains(s); ch++) {
    int first, n;
    tpjb_sweep_chain(s, ch, &first, &n);
    CHECK(n >= 1 && n <= TPJB_SWEEP_CHAIN);
    CHECK(first / 4 == (first + n - 1) / 4); /* one value of the speed */
    for (int j = 0; j < n; j++) seen[first + j]++;
  }
  for (int k = 0; k < 12; k++) CHECK(seen[k] == 1);
  tpjb_case c;
  CHECK_STATUS(tpjb_sweep_point_case(s, 11, NULL, &c, ctx), 0);
  CHECK_CLOSE(c.operating.speed, 3000 * 2 * TPJB_PI / 60, 1e-12, 0);
  CHECK_CLOSE(c.operating.load[1], -400, 1e-12, 0);
  CHECK(c.mesh.nx == 12);
  tpjb_sweep_destroy(&s);
  CHECK(s == NULL);

  /* a long last key is cut into chains of at most TPJB_SWEEP_CHAIN */
  const char *one[] = {"operating.speed=1:25:25"};
  CHECK_STATUS(tpjb_sweep_create("plain-journal", NULL, 0, one, 1, ctx, &s), 0);
  if (s) {
    CHECK(tpjb_sweep_n_chains(s) == 3);
    int total = 0;
    for (int ch = 0; ch < 3; ch++) {
      int first, n;
      tpjb_sweep_chain(s, ch, &first, &n);
      CHECK(first == total);
      total += n;
    }
    CHECK(total == 25);
    tpjb_sweep_destroy(&s);
  }
  /* a non-operating last key: no warm start */
  const char *mesh[] = {"mesh.circumferential=8,16"};
  CHECK_STATUS(tpjb_sweep_create("plain-journal", NULL, 0, mesh, 1, ctx, &s), 0);
  if (s) CHECK(!tpjb_sweep_warm(s));
  tpjb_sweep_destroy(&s);

  /* bad specs */
  const char *bad[][1] = {{"operating.speed"},
                          {"operating.speed=1 Hz:2 kg:3"},
                          {"operating.speed=10,,20"},
                          {"operating.speed=1:2:0"},
                          {"output.format=csv"},
                          {"bearing.length=-1 mm"}};
  const char *want[] = {"expected KEY=LIST", "cannot convert", "empty value",
                        "count must be", "cannot be swept", "bearing.length"};
  for (int i = 0; i < 6; i++) {
    CHECK_STATUS(tpjb_sweep_create("plain-journal", NULL, 0, bad[i], 1, ctx, &s),
                                   TPJB_ERR_INPUT);
    CHECK(s == NULL);
    const char *m = tpjb_ctx_message(ctx);
    if (!strstr(m, want[i])) {
      fprintf(stderr, "spec '%s': message '%s' lacks '%s'\n", bad[i][0], m, want[i]);
      CHECK(0);
    }
  }
  CHECK_STATUS(tpjb_sweep_create("plain-journal", NULL, 0, NULL, 0, ctx, &s),
                                 TPJB_ERR_INPUT);
}

int main(void) {
  tpjb_ctx *ctx;
  CHECK_STATUS(tpjb_ctx_create(NULL, &ctx), TPJB_SUCCESS);
  char tmpl[] = "/tmp/tpjb_test_post_XXXXXX";
  char *dir = mkdtemp(tmpl);
  CHECK(dir != NULL);
  if (dir) {
    char d1[256], d2[256];
    snprintf(d1, sizeof d1, "%s/hd", dir);
    snprintf(d2, sizeof d2, "%s/thd", dir);
    test_folder(ctx, d1, "hd");
    test_folder(ctx, d2, "thd");
    snprintf(d2, sizeof d2, "%s/cross", dir);
    test_crossfilm_order(ctx, d2);
    snprintf(d2, sizeof d2, "%s/tehd", dir);
    test_tehd_folder(ctx, d2);
    snprintf(d2, sizeof d2, "%s/badhead", dir);
    test_bad_header(ctx, d2);
    char cmd[512];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0) fprintf(stderr, "could not remove %s\n", dir);
  }
  /* a folder that is not one */
  tpjb__results rr;
  CHECK_STATUS(tpjb__results_read("/nonexistent-folder", &rr, ctx), TPJB_ERR_INPUT);
  test_plan(ctx);
  test_report_number();
  tpjb_ctx_destroy(&ctx);
  return test_report("test_post");
}
