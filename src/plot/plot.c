/* tpjb io: plots of a results folder with PLplot's cairo driver (PNG:
 * pngcairo, SVG: svgcairo), drawn from the files of the folder so that
 * `tpjb run -o DIR --plots` and `tpjb plot DIR` give the same pictures.
 *
 *   plots/padN_pressure     unwrapped p(theta, z), MPa
 *   plots/padN_thickness    h(theta, z), um
 *   plots/padN_temperature  THD: pad-face temperature (theta, z), C
 *   plots/padN_crossfilm    THD: T(theta, y/h) at mid-length, C
 *   plots/padN_deformation  TEHD: the pad face's outward displacement, um
 *   plots/midplane          p, h, T at mid-length along all pads
 *   plots/convergence       Newton residual (and THD |dT|) per iteration
 *
 * PLplot keeps its state in globals: plots are drawn from one thread at a
 * time (the CLI draws after the solves). Each file is drawn under a
 * temporary name in plots/ and renamed when complete. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "plot_impl.h"
#include "io/sweep_impl.h"

#ifdef TPJB_HAVE_PLPLOT
#include <plplot.h>
#endif

#define PLOT_W 900
#define PLOT_H 600

int tpjb__plot_names(const tpjb__results *r, char names[][64], int max) {
  int n = 0;
#define ADD(...)                                                               \
  do {                                                                         \
    if (n < max) snprintf(names[n], 64, __VA_ARGS__);                          \
    n++;                                                                       \
  } while (0)
  ADD("midplane");
  for (int i = 0; i < r->n_pads; i++) {
    ADD("pad%d_pressure", i + 1);
    ADD("pad%d_thickness", i + 1);
    if (r->pads[i].Tf) ADD("pad%d_temperature", i + 1);
    if (r->pads[i].ny) ADD("pad%d_crossfilm", i + 1);
    if (r->pads[i].w) ADD("pad%d_deformation", i + 1);
  }
  ADD("convergence");
#undef ADD
  return n < max ? n : max;
}

int tpjb_io_is_coeffs_folder(const char *dir) {
  char path[1200];
  snprintf(path, sizeof path, "%s/coefficients.csv", dir);
  if (access(path, F_OK) == 0) return 1;
  snprintf(path, sizeof path, "%s/speed_table.csv", dir);
  return access(path, F_OK) == 0;
}

int tpjb_io_is_sweep_folder(const char *dir) {
  char path[1200];
  snprintf(path, sizeof path, "%s/sweep_plan.json", dir);
  if (access(path, F_OK) == 0) return 1;
  snprintf(path, sizeof path, "%s/sweep.json", dir);
  return access(path, F_OK) == 0;
}

/* The sweep plots of a saved sweep folder, from its files: the table of
 * sweep.json (columns, points[].row: what sweep.csv holds) and the keys'
 * values of sweep_plan.json (the groups: the combinations of the keys
 * other than the x key, numbered as tpjb sweep numbers them, so the curves
 * get the same colours and labels). */
int tpjb_io_write_sweep_folder_plots(const char *dir, unsigned formats,
                                     tpjb_ctx *ctx) {
  char path[1200];
  json_t *sw = NULL, *plan = NULL;
  json_error_t e;
  snprintf(path, sizeof path, "%s/sweep.json", dir);
  if (access(path, F_OK) != 0)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s: a sweep folder without sweep.json (no point "
                      "finished yet: rerun tpjb sweep on it)",
                      dir);
  if (!(sw = json_load_file(path, 0, &e)))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s:%d:%d: %s", path,
                      e.line > 0 ? e.line : 1, e.column > 0 ? e.column : 1, e.text);
  snprintf(path, sizeof path, "%s/sweep_plan.json", dir);
  plan = json_load_file(path, 0, &e);
  if (!plan) {
    int st = TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s:%d:%d: %s", path,
                        e.line > 0 ? e.line : 1, e.column > 0 ? e.column : 1,
                        e.text);
    json_decref(sw);
    return st;
  }
  const json_t *cols = json_object_get(sw, "columns");
  const json_t *pts = json_object_get(sw, "points");
  const json_t *keys = json_object_get(plan, "keys");
  int nk = (int)json_array_size(keys), nc = (int)json_array_size(cols);
  int np = (int)json_array_size(pts);
  tpjb__sweep_table t;
  memset(&t, 0, sizeof t);
  int st = TPJB_SUCCESS;
  if (!json_is_array(cols) || !json_is_array(pts) || !json_is_array(keys) ||
      nk == 0 || nc == 0) {
    st = TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                    "%s/sweep.json, sweep_plan.json: expected the columns, "
                    "points and keys of a tpjb sweep",
                    dir);
    goto out;
  }
  const char *cn = json_string_value(json_object_get(sw, "case"));
  snprintf(t.case_name, sizeof t.case_name, "%s", cn ? cn : "");
  /* the x key: speed when swept, else the last key (as tpjb sweep) */
  int xkey = nk - 1, ngroups = 1;
  for (int i = 0; i < nk; i++) {
    const char *k = json_string_value(json_object_get(json_array_get(keys, i), "key"));
    if (k && !strcmp(k, "operating.speed")) xkey = i;
  }
  for (int i = 0; i < nk; i++)
    if (i != xkey)
      ngroups *= (int)json_array_size(json_object_get(json_array_get(keys, i), "values"));
  if (ngroups < 1) ngroups = 1;
  t.n_cols = nc;
  t.n_groups = ngroups;
  t.cols = calloc(nc, sizeof *t.cols);
  t.v = malloc(((size_t)np + 1) * nc * sizeof *t.v);
  t.group = calloc((size_t)np + 1, sizeof *t.group);
  t.glabel = calloc(ngroups, sizeof *t.glabel);
  if (!t.cols || !t.v || !t.group || !t.glabel) {
    st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "sweep plots: out of memory");
    goto out;
  }
  for (int c = 0; c < nc; c++) {
    const char *name = json_string_value(json_array_get(cols, c));
    snprintf(t.cols[c], sizeof t.cols[c], "%s", name ? name : "");
  }
  for (int k = 0; k < np; k++) {
    const json_t *rec = json_array_get(pts, k);
    const json_t *row = json_object_get(rec, "row");
    const json_t *vals = json_object_get(rec, "values");
    for (int c = 0; c < nc; c++) {
      const json_t *x = json_is_object(row) ? json_object_get(row, t.cols[c]) : NULL;
      t.v[(size_t)k * nc + c] = json_is_boolean(x)  ? (double)json_is_true(x)
                                : json_is_number(x) ? json_number_value(x)
                                                    : NAN;
    }
    int g = 0;
    size_t j = 0;
    char label[96] = "";
    for (int i = 0; i < nk; i++) {
      if (i == xkey) continue;
      const json_t *kd = json_array_get(keys, i);
      const char *key = json_string_value(json_object_get(kd, "key"));
      const json_t *vl = json_object_get(kd, "values");
      const char *val = key ? json_string_value(json_object_get(vals, key)) : NULL;
      int vi = -1;
      for (size_t q = 0; val && q < json_array_size(vl); q++) {
        const char *v = json_string_value(json_array_get(vl, q));
        if (v && !strcmp(val, v)) vi = (int)q;
      }
      if (vi < 0) {
        st = TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "%s/sweep.json: point %d: its value of %s is not one "
                        "of sweep_plan.json's",
                        dir, k, key ? key : "(a key)");
        goto out;
      }
      g = g * (int)json_array_size(vl) + vi;
      const char *sh = strrchr(key, '.');
      if (j < sizeof label)
        j += (size_t)snprintf(label + j, sizeof label - j, "%s%s=%s", j ? ", " : "",
                              sh ? sh + 1 : key, val);
    }
    t.group[k] = g;
    if (!t.glabel[g][0]) snprintf(t.glabel[g], sizeof t.glabel[g], "%s", j ? label : "all points");
  }
  t.n_points = np;
  if (np == 0) {
    st = TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s/sweep.json: no point recorded", dir);
    goto out;
  }
  st = tpjb__sweep_plots(dir, &t, formats, ctx);
out:
  free(t.cols);
  free(t.v);
  free(t.group);
  free(t.glabel);
  json_decref(sw);
  json_decref(plan);
  return st;
}

#ifndef TPJB_HAVE_PLPLOT

int tpjb_io_write_plots(const char *dir, unsigned formats, tpjb_ctx *ctx) {
  (void)dir, (void)formats;
  return TPJB_ERROR(ctx, TPJB_ERR_IO,
                    "plots: this tpjb was built without PLplot (install "
                    "libplplot-dev and plplot-driver-cairo, then rebuild)");
}

int tpjb__sweep_plots(const char *dir, const tpjb__sweep_table *t,
                      unsigned formats, tpjb_ctx *ctx) {
  (void)t;
  return tpjb_io_write_plots(dir, formats, ctx);
}

int tpjb_io_write_coeffs_plots(const char *dir, unsigned formats,
                               tpjb_ctx *ctx) {
  return tpjb_io_write_plots(dir, formats, ctx);
}

#else

/* ---- one picture ---------------------------------------------------------- */

typedef tpjb__pic pic; /* plot_impl.h */

static int driver_present(const char *dev) {
  const char **menu, **names;
  int n = 64;
  menu = malloc(64 * sizeof *menu);
  names = malloc(64 * sizeof *names);
  if (!menu || !names) {
    free(menu);
    free(names);
    return 0;
  }
  plgDevs(&menu, &names, &n);
  int found = 0;
  for (int i = 0; i < n; i++)
    if (names[i] && !strcmp(names[i], dev)) found = 1;
  free(menu);
  free(names);
  return found;
}

static void set_colormap(void) {
  /* viridis-like map 1 (perceptually ordered, readable in grey) */
  PLFLT pos[5] = {0.0, 0.25, 0.5, 0.75, 1.0};
  PLFLT r[5] = {68 / 255., 59 / 255., 33 / 255., 94 / 255., 253 / 255.};
  PLFLT g[5] = {1 / 255., 82 / 255., 145 / 255., 201 / 255., 231 / 255.};
  PLFLT b[5] = {84 / 255., 139 / 255., 140 / 255., 98 / 255., 37 / 255.};
  plscmap1n(256);
  plscmap1l(1, 5, pos, r, g, b, NULL);
  /* map 0: black text, then distinct line colours */
  static const int c0[][3] = {{255, 255, 255}, {0, 0, 0},     {31, 119, 180},
                              {255, 127, 14},  {44, 160, 44}, {214, 39, 40},
                              {148, 103, 189}, {140, 86, 75}, {227, 119, 194},
                              {127, 127, 127}, {188, 189, 34}, {23, 190, 207},
                              {0, 0, 128},     {128, 0, 0},   {0, 128, 0},
                              {128, 128, 0}};
  plscmap0n(16);
  for (int i = 0; i < 16; i++) plscol0(i, c0[i][0], c0[i][1], c0[i][2]);
}

static int pic_begin(pic *p, const char *dir, const char *name,
                     const char *ext, tpjb_ctx *ctx) {
  p->open = 0;
  snprintf(p->final, sizeof p->final, "%s/plots/%s.%s", dir, name, ext);
  snprintf(p->tmp, sizeof p->tmp, "%s/plots/.%s.%s.tmpXXXXXX", dir, name, ext);
  int fd = mkstemp(p->tmp);
  if (fd < 0)
    return TPJB_ERROR(ctx, TPJB_ERR_IO, "%s: cannot create: %s", p->final,
                      strerror(errno));
  close(fd);
  plsdev(!strcmp(ext, "png") ? "pngcairo" : "svgcairo");
  plsfnam(p->tmp);
  char geo[32];
  snprintf(geo, sizeof geo, "%dx%d", PLOT_W, PLOT_H);
  plsetopt("geometry", geo);
  plscolbg(255, 255, 255);
  plinit();
  set_colormap();
  plcol0(1);
  plschr(0.0, 0.9);
  p->open = 1;
  return TPJB_SUCCESS;
}

static int pic_end(pic *p, tpjb_ctx *ctx) {
  if (p->open) plend();
  p->open = 0;
  /* cairo does not report a failed write (a full disk): the file must end
   * as its format does before it is put in place */
  const char *ext = strrchr(p->final, '.');
  int st = tpjb__file_complete(p->tmp, p->final, ext ? ext + 1 : "", ctx);
  return st ? st : tpjb__file_commit(-1, p->tmp, p->final, ctx);
}

/* ---- helpers ---------------------------------------------------------------- */

/* A legend's line sample from x0 to x1 at height y in colour c (width 2),
 * leaving width 1 and colour 1 (black). */
static void legend_swatch(double x0, double x1, double y, int c) {
  PLFLT lx[2] = {x0, x1}, ly[2] = {y, y};
  plcol0(c);
  plwidth(2.0);
  plline(2, lx, ly);
  plwidth(1.0);
  plcol0(1);
}

static void range_of(const double *v, size_t n, double *lo, double *hi) {
  *lo = INFINITY;
  *hi = -INFINITY;
  for (size_t k = 0; k < n; k++)
    if (isfinite(v[k])) {
      if (v[k] < *lo) *lo = v[k];
      if (v[k] > *hi) *hi = v[k];
    }
  if (!(*lo <= *hi)) *lo = 0, *hi = 1;
  if (*hi - *lo <= 1e-12 * fmax(fabs(*lo), fabs(*hi)) || *hi == *lo) {
    double d = fmax(fabs(*lo) * 1e-3, 1e-12);
    *lo -= d;
    *hi += d;
  }
}

static void pad_range(double *lo, double *hi, double frac) {
  double d = (*hi - *lo) * frac;
  *lo -= d;
  *hi += d;
}

/* A shaded map of v (nx x ny, v[ix + nx iy] scaled by `scale`) over
 * x in [x0, x1] (ascending or not), y in [y0, y1], with a colour bar. */
static void shade_map(const double *v, int nx, int ny, double scale,
                      const double *xs, const double *ys, const char *xlab,
                      const char *ylab, const char *title, const char *bar) {
  int rev = xs[nx - 1] < xs[0];
  PLFLT **z;
  plAlloc2dGrid(&z, nx, ny);
  size_t n = (size_t)nx * ny;
  double lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < nx; i++)
    for (int j = 0; j < ny; j++) {
      double x = v[(rev ? nx - 1 - i : i) + (size_t)nx * j] * scale;
      z[i][j] = x;
      if (x < lo) lo = x;
      if (x > hi) hi = x;
    }
  (void)n;
  if (!(hi > lo)) {
    double d = fmax(fabs(lo) * 1e-3, 1e-9);
    lo -= d;
    hi += d;
  }
  double xa = rev ? xs[nx - 1] : xs[0], xb = rev ? xs[0] : xs[nx - 1];
  double ya = ys[0], yb = ys[ny - 1];
  enum { NL = 21 };
  PLFLT clev[NL];
  for (int k = 0; k < NL; k++) clev[k] = lo + (hi - lo) * k / (NL - 1);
  pladv(0);
  plvpor(0.10, 0.80, 0.12, 0.90);
  plwind(xa, xb, ya, yb);
  plshades((const PLFLT *const *)z, nx, ny, NULL, xa, xb, ya, yb, clev, NL, 0,
           0, 0, plfill, 1, NULL, NULL);
  plcol0(1);
  plbox("bcnst", 0, 0, "bcnstv", 0, 0);
  pllab(xlab, ylab, title);
  PLFLT cw, ch;
  PLINT lopt[1] = {PL_COLORBAR_LABEL_RIGHT};
  const char *labels[1] = {bar};
  const char *axopt[1] = {"bcvtm"};
  PLFLT ticks[1] = {0.0};
  PLINT sub[1] = {0};
  PLINT nv[1] = {NL};
  PLFLT *vals[1] = {clev};
  plcolorbar(&cw, &ch, PL_COLORBAR_SHADE, PL_POSITION_RIGHT, 0.03, 0.0, 0.035,
             0.78, 0, 1, 1, 0.0, 0.0, 0, 0.0, 1, lopt, labels, 1, axopt, ticks,
             sub, nv, (const PLFLT *const *)vals);
  plFree2dGrid(z, nx, ny);
}

/* Mid-length row of a pad field: the mean of the rows nearest z = 0. */
static void midrow(const tpjb__pad_fields *f, const double *v, double *out) {
  int ja = 0, jb = 0;
  double best = INFINITY;
  for (int j = 0; j < f->nz; j++)
    if (fabs(f->z[j]) < best) best = fabs(f->z[j]), ja = j;
  jb = ja;
  for (int j = 0; j < f->nz; j++)
    if (j != ja && fabs(fabs(f->z[j]) - best) <= 1e-12 * (1 + best)) jb = j;
  for (int i = 0; i < f->nx; i++)
    out[i] = 0.5 * (v[i + (size_t)f->nx * ja] + v[i + (size_t)f->nx * jb]);
}

static double wrap360(double a) {
  double w = fmod(a, 360.0);
  return w < 0 ? w + 360.0 : w;
}

/* A polyline along theta (deg, wrapped to [0, 360)), broken at the wrap. */
static void line_wrapped(const double *theta, const double *y, int n,
                         double scale) {
  PLFLT *xs = malloc(n * sizeof *xs), *ys = malloc(n * sizeof *ys);
  if (!xs || !ys) {
    free(xs);
    free(ys);
    return;
  }
  int m = 0;
  double prev = NAN;
  int dir = n > 1 && theta[n - 1] < theta[0] ? -1 : 1;
  for (int i = 0; i < n; i++) {
    double t = wrap360(theta[i]);
    if (m > 0 && (dir > 0 ? t < prev : t > prev)) {
      plline(m, xs, ys);
      m = 0;
    }
    xs[m] = t;
    ys[m] = y[i] * scale;
    m++;
    prev = t;
  }
  if (m > 1) plline(m, xs, ys);
  free(xs);
  free(ys);
}

/* ---- the pictures ----------------------------------------------------------- */

static void title_of(const tpjb__results *r, char *buf, size_t n,
                     const char *what) {
  const char *name = tpjb__jstr(r->summary, "case");
  snprintf(buf, n, "%s - %s", what, name ? name : "");
}

static int draw_map(const tpjb__results *r, int i, int kind, const char *ext,
                    tpjb_ctx *ctx) {
  static const char *const names[] = {"pressure", "thickness", "temperature",
                                      "deformation"};
  const tpjb__pad_fields *f = &r->pads[i];
  char name[64], title[256], what[96];
  snprintf(name, sizeof name, "pad%d_%s", i + 1, names[kind]);
  pic p;
  int st = pic_begin(&p, r->dir, name, ext, ctx);
  if (st) return st;
  double *zmm = malloc(f->nz * sizeof *zmm);
  if (!zmm) {
    plend();
    unlink(p.tmp);
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "plots: out of memory");
  }
  for (int j = 0; j < f->nz; j++) zmm[j] = 1e3 * f->z[j];
  double *wf = NULL;
  if (kind == 3) {
    wf = malloc((size_t)f->nx * f->nz * sizeof *wf);
    if (!wf || !tpjb__pad_face_displacement(r, i, wf)) {
      free(wf);
      free(zmm);
      plend();
      unlink(p.tmp);
      return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "plots: out of memory");
    }
  }
  if (kind == 0) {
    snprintf(what, sizeof what, "Pad %d: pressure", i + 1);
    title_of(r, title, sizeof title, what);
    shade_map(f->p, f->nx, f->nz, 1e-6, f->theta, zmm, "#gh (deg)", "z (mm)",
              title, "p (MPa)");
  } else if (kind == 1) {
    snprintf(what, sizeof what, "Pad %d: film thickness", i + 1);
    title_of(r, title, sizeof title, what);
    shade_map(f->h, f->nx, f->nz, 1e6, f->theta, zmm, "#gh (deg)", "z (mm)",
              title, "h (µm)");
  } else if (kind == 2) {
    snprintf(what, sizeof what, "Pad %d: pad-face temperature", i + 1);
    title_of(r, title, sizeof title, what);
    shade_map(f->Tf, f->nx, f->nz, 1.0, f->theta, zmm, "#gh (deg)", "z (mm)",
              title, "T (°C)");
  } else {
    snprintf(what, sizeof what, "Pad %d: face displacement (outward)", i + 1);
    title_of(r, title, sizeof title, what);
    shade_map(wf, f->nx, f->nz, 1e6, f->theta, zmm, "#gh (deg)", "z (mm)",
              title, "w (µm)");
  }
  free(wf);
  free(zmm);
  return pic_end(&p, ctx);
}

static int draw_crossfilm(const tpjb__results *r, int i, const char *ext,
                          tpjb_ctx *ctx) {
  const tpjb__pad_fields *f = &r->pads[i];
  char name[64], title[256], what[96];
  snprintf(name, sizeof name, "pad%d_crossfilm", i + 1);
  pic p;
  int st = pic_begin(&p, r->dir, name, ext, ctx);
  if (st) return st;
  /* Tx[l + ny i] -> v[i + nx l] */
  double *v = malloc((size_t)f->nx * f->ny * sizeof *v);
  if (!v) {
    plend();
    unlink(p.tmp);
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "plots: out of memory");
  }
  for (int ix = 0; ix < f->nx; ix++)
    for (int l = 0; l < f->ny; l++)
      v[ix + (size_t)f->nx * l] = f->Tx[l + (size_t)f->ny * ix];
  snprintf(what, sizeof what,
           "Pad %d: temperature across the film at mid-length", i + 1);
  title_of(r, title, sizeof title, what);
  shade_map(v, f->nx, f->ny, 1.0, f->theta, f->xi, "#gh (deg)",
            "y/h (0 journal, 1 pad)", title, "T (°C)");
  free(v);
  return pic_end(&p, ctx);
}

static int draw_midplane(const tpjb__results *r, const char *ext,
                         tpjb_ctx *ctx) {
  pic p;
  int st = pic_begin(&p, r->dir, "midplane", ext, ctx);
  if (st) return st;
  int maxnx = 0;
  for (int i = 0; i < r->n_pads; i++)
    if (r->pads[i].nx > maxnx) maxnx = r->pads[i].nx;
  double *row = malloc(maxnx * sizeof *row), *row2 = malloc(maxnx * sizeof *row2);
  if (!row || !row2) {
    free(row);
    free(row2);
    plend();
    unlink(p.tmp);
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "plots: out of memory");
  }
  /* x range: the pads' angles wrapped to [0, 360) */
  double xa = 360, xb = 0;
  for (int i = 0; i < r->n_pads; i++)
    for (int k = 0; k < r->pads[i].nx; k++) {
      double t = wrap360(r->pads[i].theta[k]);
      if (t < xa) xa = t;
      if (t > xb) xb = t;
    }
  xa = floor(xa / 10) * 10;
  xb = ceil(xb / 10) * 10;
  if (!(xb > xa)) xa = 0, xb = 360;
  pladv(0);
  const char *ylab[3] = {"p (MPa)", "h (µm)", "T (°C)"};
  const double scale[3] = {1e-6, 1e6, 1.0};
  char title[256];
  title_of(r, title, sizeof title, "Mid-length profiles along the pads");
  for (int q = 0; q < 3; q++) {
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < r->n_pads; i++) {
      const tpjb__pad_fields *f = &r->pads[i];
      const double *v = q == 0 ? f->p : q == 1 ? f->h : (f->Tf ? f->Tf : NULL);
      if (!v) continue;
      double a, b;
      range_of(v, (size_t)f->nx * f->nz, &a, &b);
      if (a * scale[q] < lo) lo = a * scale[q];
      if (b * scale[q] > hi) hi = b * scale[q];
      if (q == 2 && f->Tm) {
        range_of(f->Tm, (size_t)f->nx * f->nz, &a, &b);
        if (a < lo) lo = a;
        if (b > hi) hi = b;
      }
    }
    if (q == 2 && !r->thd) { /* HD: the film is at the supply temperature */
      double T = tpjb__jnum(r->summary, "supply_temperature_C");
      lo = (isfinite(T) ? T : 0) - 1;
      hi = (isfinite(T) ? T : 0) + 1;
    }
    if (!(lo < hi)) lo = 0, hi = 1;
    pad_range(&lo, &hi, 0.05);
    if (q == 0 && lo > 0) lo = 0;
    plvpor(0.10, 0.78, 0.11 + 0.28 * (2 - q), 0.11 + 0.28 * (2 - q) + 0.24);
    plwind(xa, xb, lo, hi);
    plcol0(1);
    plbox(q == 2 ? "bcnst" : "bcst", 0, 0, "bcnstv", 0, 0);
    plmtex("l", 5.0, 0.5, 0.5, ylab[q]);
    if (q == 0) plmtex("t", 1.5, 0.5, 0.5, title);
    if (q == 2) plmtex("b", 3.0, 0.5, 0.5, "#gh (deg)");
    for (int i = 0; i < r->n_pads; i++) {
      const tpjb__pad_fields *f = &r->pads[i];
      plcol0(2 + i % 14);
      plwidth(2.0);
      if (q == 2 && !r->thd) {
        double T = tpjb__jnum(r->summary, "supply_temperature_C");
        for (int k = 0; k < f->nx; k++) row[k] = isfinite(T) ? T : 0;
        line_wrapped(f->theta, row, f->nx, 1.0);
      } else {
        const double *v = q == 0 ? f->p : q == 1 ? f->h : f->Tf;
        midrow(f, v, row);
        line_wrapped(f->theta, row, f->nx, scale[q]);
        if (q == 2 && f->Tm) {
          midrow(f, f->Tm, row2);
          pllsty(2);
          line_wrapped(f->theta, row2, f->nx, 1.0);
          pllsty(1);
        }
      }
      plwidth(1.0);
    }
  }
  /* legend: the pads' colours; THD: solid pad face, dashed film mean */
  plvpor(0.80, 0.99, 0.08, 0.95);
  plwind(0, 1, 0, 1);
  plcol0(1);
  plschr(0, 0.75);
  int n = r->n_pads;
  for (int i = 0; i < n && i < 16; i++) {
    double y = 0.95 - 0.05 * i;
    legend_swatch(0.02, 0.25, y, 2 + i % 14);
    char lab[16];
    snprintf(lab, sizeof lab, "pad %d", i + 1);
    plptex(0.3, y, 1, 0, 0, lab);
  }
  if (r->thd) {
    plptex(0.02, 0.95 - 0.05 * n - 0.04, 1, 0, 0, "T: solid pad face,");
    plptex(0.02, 0.95 - 0.05 * n - 0.08, 1, 0, 0, "dashed film mean");
  } else {
    plptex(0.02, 0.95 - 0.05 * n - 0.04, 1, 0, 0, "HD: T = supply");
  }
  plschr(0, 0.9);
  free(row);
  free(row2);
  return pic_end(&p, ctx);
}

/* A semilog plot of a history array (values > 0). */
static void history_panel(const json_t *arr, double y0, double y1,
                          const char *ylab, const char *title, int bottom) {
  size_t n = json_array_size(arr);
  PLFLT *x = malloc((n + 1) * sizeof *x), *y = malloc((n + 1) * sizeof *y);
  if (!x || !y) {
    free(x);
    free(y);
    return;
  }
  int m = 0;
  double lo = INFINITY, hi = -INFINITY;
  for (size_t k = 0; k < n; k++) {
    double v = json_number_value(json_array_get(arr, k));
    if (!(v > 0) || !isfinite(v)) continue;
    x[m] = (double)k;
    y[m] = log10(v);
    if (y[m] < lo) lo = y[m];
    if (y[m] > hi) hi = y[m];
    m++;
  }
  if (!(lo <= hi)) lo = -1, hi = 0;
  lo = floor(lo) - 0.5;
  hi = ceil(hi) + 0.5;
  plvpor(0.12, 0.95, y0, y1);
  plwind(-0.5, fmax((double)n - 0.5, 1.5), lo, hi);
  plcol0(1);
  plbox(bottom ? "bcnst" : "bcst", 0, 0, "bcnstvl", 0, 0);
  plmtex("l", 5.0, 0.5, 0.5, ylab);
  if (title) plmtex("t", 1.5, 0.5, 0.5, title);
  if (bottom) plmtex("b", 3.0, 0.5, 0.5, "iteration");
  plcol0(2);
  plwidth(2.0);
  if (m > 1) plline(m, x, y);
  plpoin(m, x, y, 17);
  plwidth(1.0);
  free(x);
  free(y);
}

static int draw_convergence(const tpjb__results *r, const char *ext,
                            tpjb_ctx *ctx) {
  pic p;
  int st = pic_begin(&p, r->dir, "convergence", ext, ctx);
  if (st) return st;
  pladv(0);
  const json_t *h = tpjb__jget(r->summary, "stats.residual_history");
  const json_t *th = tpjb__jget(r->summary, "stats.thd_history_K");
  char title[256];
  title_of(r, title, sizeof title, "Convergence");
  if (json_is_array(th) && json_array_size(th) > 0) {
    history_panel(h, 0.58, 0.92, "Newton residual (scaled)", title, 0);
    history_panel(th, 0.12, 0.46, "THD max |#gDT| (K)", NULL, 1);
  } else {
    history_panel(json_is_array(h) ? h : NULL, 0.12, 0.90,
                  "Newton residual (scaled)", title, 1);
  }
  return pic_end(&p, ctx);
}

static int check_drivers(unsigned formats, tpjb_ctx *ctx) {
  if ((formats & TPJB_PLOT_PNG) && !driver_present("pngcairo"))
    return TPJB_ERROR(ctx, TPJB_ERR_IO,
                      "plots: PLplot has no pngcairo driver (install the "
                      "Debian package plplot-driver-cairo)");
  if ((formats & TPJB_PLOT_SVG) && !driver_present("svgcairo"))
    return TPJB_ERROR(ctx, TPJB_ERR_IO,
                      "plots: PLplot has no svgcairo driver (install the "
                      "Debian package plplot-driver-cairo)");
  return TPJB_SUCCESS;
}

int tpjb_io_write_plots(const char *dir, unsigned formats, tpjb_ctx *ctx) {
  if (!formats) formats = TPJB_PLOT_PNG | TPJB_PLOT_SVG;
  int st = check_drivers(formats, ctx);
  if (st) return st;
  tpjb__results r;
  st = tpjb__results_read(dir, &r, ctx);
  if (st) return st;
  char sub[1200];
  snprintf(sub, sizeof sub, "%s/plots", dir);
  st = tpjb__ensure_dir(sub, ctx);
  for (int fmt = 0; fmt < 2 && !st; fmt++) {
    if (!(formats & (1u << fmt))) continue;
    const char *ext = fmt == 0 ? "png" : "svg";
    st = draw_midplane(&r, ext, ctx);
    for (int i = 0; i < r.n_pads && !st; i++) {
      st = draw_map(&r, i, 0, ext, ctx);
      if (!st) st = draw_map(&r, i, 1, ext, ctx);
      if (!st && r.pads[i].Tf) st = draw_map(&r, i, 2, ext, ctx);
      if (!st && r.pads[i].ny) st = draw_crossfilm(&r, i, ext, ctx);
      if (!st && r.pads[i].w) st = draw_map(&r, i, 3, ext, ctx);
    }
    if (!st) st = draw_convergence(&r, ext, ctx);
  }
  tpjb__results_free(&r);
  return st;
}

/* ---- sweep plots ------------------------------------------------------------ */

/* Curves of y against x over the table's points, one curve per group of
 * tpjb__sweep_table (for a sweep: per value of the other keys), points
 * without a value left out, in the viewport vp (x0, x1, y0, y1). */
static void table_curves(const tpjb__sweep_table *t, int xc, int yc,
                         double xs, double ys, const char *xlab,
                         const char *ylab, const char *title, int logx,
                         const double vp[4]) {
  double xa = INFINITY, xb = -INFINITY, ya = INFINITY, yb = -INFINITY;
  for (int k = 0; k < t->n_points; k++) {
    double x = tpjb__sweep_value(t, k, xc) * xs, y = tpjb__sweep_value(t, k, yc) * ys;
    if (!isfinite(x) || !isfinite(y) || (logx && !(x > 0))) continue;
    if (logx) x = log10(x);
    if (x < xa) xa = x;
    if (x > xb) xb = x;
    if (y < ya) ya = y;
    if (y > yb) yb = y;
  }
  if (!(xa <= xb)) xa = 0, xb = 1;
  if (!(ya <= yb)) ya = 0, yb = 1;
  if (xb - xa <= 1e-12 * fmax(1, fabs(xa))) xa -= 0.5, xb += 0.5;
  if (yb - ya <= 1e-12 * fmax(1e-30, fabs(ya))) {
    double d = fmax(fabs(ya) * 0.05, 1e-12);
    ya -= d, yb += d;
  }
  pad_range(&xa, &xb, 0.04);
  pad_range(&ya, &yb, 0.06);
  plvpor(vp[0], vp[1], vp[2], vp[3]);
  plwind(xa, xb, ya, yb);
  plcol0(1);
  plbox(logx ? "bcnstl" : "bcnst", 0, 0, "bcnstv", 0, 0);
  pllab(xlab, ylab, title);
  int *idx = malloc((t->n_points + 1) * sizeof *idx);
  PLFLT *px = malloc((t->n_points + 1) * sizeof *px);
  PLFLT *py = malloc((t->n_points + 1) * sizeof *py);
  if (!idx || !px || !py) {
    free(idx);
    free(px);
    free(py);
    return;
  }
  int ng = tpjb__sweep_groups(t);
  for (int g = 0; g < ng; g++) {
    int m = tpjb__sweep_group_points(t, g, xc, idx);
    int q = 0;
    for (int a = 0; a < m; a++) {
      double x = tpjb__sweep_value(t, idx[a], xc) * xs;
      double y = tpjb__sweep_value(t, idx[a], yc) * ys;
      if (!isfinite(x) || !isfinite(y) || (logx && !(x > 0))) continue;
      px[q] = logx ? log10(x) : x;
      py[q] = y;
      q++;
    }
    plcol0(2 + g % 14);
    plwidth(2.0);
    if (q > 1) plline(q, px, py);
    plpoin(q, px, py, 17);
    plwidth(1.0);
  }
  free(idx);
  free(px);
  free(py);
}

/* The legend of the table's groups (at most 12 shown) in the viewport vp;
 * nothing for a single group unless always. */
static void table_legend(const tpjb__sweep_table *t, const double vp[4],
                         int always) {
  int ng = tpjb__sweep_groups(t);
  if (ng < 1 || (ng == 1 && !always)) return;
  plvpor(vp[0], vp[1], vp[2], vp[3]);
  plwind(0, 1, 0, 1);
  plschr(0, 0.6);
  for (int g = 0; g < ng && g < 12; g++) {
    double y = 0.97 - 0.075 * g;
    legend_swatch(0.02, 0.18, y, 2 + g % 14);
    char lab[96];
    tpjb__sweep_group_label(t, g, lab, sizeof lab);
    plptex(0.22, y, 1, 0, 0, lab);
  }
  if (ng > 12) plptex(0.02, 0.97 - 0.075 * 12, 1, 0, 0, "...");
  plschr(0, 0.9);
}

/* One sweep picture: the curves and, for several groups, their legend. */
static void sweep_panel(const tpjb__sweep_table *t, int xc, int yc,
                        double xs, double ys, const char *xlab,
                        const char *ylab, const char *title, int logx) {
  static const double plot_vp[4] = {0.12, 0.80, 0.12, 0.90};
  static const double legend_vp[4] = {0.82, 0.99, 0.12, 0.90};
  pladv(0);
  table_curves(t, xc, yc, xs, ys, xlab, ylab, title, logx, plot_vp);
  table_legend(t, legend_vp, 0);
}

int tpjb__sweep_plots(const char *dir, const tpjb__sweep_table *t,
                      unsigned formats, tpjb_ctx *ctx) {
  if (!formats) formats = TPJB_PLOT_PNG | TPJB_PLOT_SVG;
  int st = check_drivers(formats, ctx);
  if (st) return st;
  char sub[1200];
  snprintf(sub, sizeof sub, "%s/plots", dir);
  if ((st = tpjb__ensure_dir(sub, ctx))) return st;
  int cs = tpjb__sweep_col(t, "sommerfeld"), ce = tpjb__sweep_col(t, "eccentricity_ratio");
  int cx = tpjb__sweep_col(t, "e_x_m"), cy = tpjb__sweep_col(t, "e_y_m");
  int cv = tpjb__sweep_col(t, "speed_rpm");
  struct {
    const char *name, *col, *ylab, *title;
    double scale;
  } vs[] = {
      {"sweep_T_max", "T_max_C", "T#dmax#u (°C)", "Maximum film temperature", 1},
      {"sweep_h_min", "h_min_m", "h#dmin#u (µm)", "Minimum film thickness", 1e6},
      {"sweep_power_loss", "power_loss_W", "power loss (W)", "Friction power loss", 1},
      {"sweep_flow", "flow_leading_edge_m3s", "leading-edge flow (l/min)",
       "Oil flow into the pads", 6e4},
  };
  char title[256];
  const char *name = t->case_name;
  for (int fmt = 0; fmt < 2 && !st; fmt++) {
    if (!(formats & (1u << fmt))) continue;
    const char *ext = fmt == 0 ? "png" : "svg";
    pic p;
    if ((st = pic_begin(&p, dir, "sweep_eccentricity_sommerfeld", ext, ctx))) break;
    snprintf(title, sizeof title, "Eccentricity against Sommerfeld number - sweep of %s", name);
    sweep_panel(t, cs, ce, 1, 1, "Sommerfeld number S", "eccentricity ratio #ge",
                title, 1);
    if ((st = pic_end(&p, ctx))) break;
    if ((st = pic_begin(&p, dir, "sweep_locus", ext, ctx))) break;
    snprintf(title, sizeof title, "Journal locus - sweep of %s", name);
    sweep_panel(t, cx, cy, 1e6, 1e6, "e#dX#u (µm)", "e#dY#u (µm)", title, 0);
    if ((st = pic_end(&p, ctx))) break;
    for (size_t q = 0; q < sizeof vs / sizeof vs[0] && !st; q++) {
      if ((st = pic_begin(&p, dir, vs[q].name, ext, ctx))) break;
      snprintf(title, sizeof title, "%s - sweep of %s", vs[q].title, name);
      sweep_panel(t, cv, tpjb__sweep_col(t, vs[q].col), 1, vs[q].scale,
                  "speed (rpm)", vs[q].ylab, title, 0);
      st = pic_end(&p, ctx);
    }
  }
  return st;
}

/* ---- coefficient plots (tpjb coeffs -o DIR --plots) ------------------------
 * From DIR/speed_table.csv and DIR/coefficients.csv (output_coeffs.c):
 *
 *   plots/coeffs_K_speed, coeffs_C_speed          Kxx..Kyy (MN/m), Cxx..Cyy
 *       (kN s/m) against speed (rpm), one curve per whirl frequency of
 *       --freq (a speed table)
 *   plots/coeffs_K_frequency, coeffs_C_frequency  the same against the whirl
 *       frequency (Hz), one curve for the case's speed and one per speed of
 *       the speed table (several whirl frequencies)
 *
 * The table's columns: speed_rpm, frequency_hz, frequency_ratio, the
 * eight coefficients. */

static const char *const COEF_CSV[8] = {
    "Kxx_N_per_m",  "Kxy_N_per_m",  "Kyx_N_per_m",  "Kyy_N_per_m",
    "Cxx_Ns_per_m", "Cxy_Ns_per_m", "Cyx_Ns_per_m", "Cyy_Ns_per_m"};
enum { COEF_SPEED = 0, COEF_FREQ, COEF_RATIO, COEF_FIRST, COEF_COLS = COEF_FIRST + 8 };

static void coef_table_free(tpjb__sweep_table *t) {
  free(t->cols);
  free(t->v);
  free(t->group);
  free(t->glabel);
  memset(t, 0, sizeof *t);
}

static int coef_table_alloc(tpjb__sweep_table *t, const char *case_name,
                            int n_points, tpjb_ctx *ctx) {
  memset(t, 0, sizeof *t);
  snprintf(t->case_name, sizeof t->case_name, "%s", case_name);
  t->n_cols = COEF_COLS;
  t->cols = calloc(COEF_COLS, sizeof *t->cols);
  t->v = malloc(((size_t)n_points + 1) * COEF_COLS * sizeof *t->v);
  t->group = calloc((size_t)n_points + 1, sizeof *t->group);
  t->glabel = calloc((size_t)n_points + 1, sizeof *t->glabel);
  if (!t->cols || !t->v || !t->group || !t->glabel) {
    coef_table_free(t);
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "coefficient plots: out of memory");
  }
  snprintf(t->cols[COEF_SPEED], 48, "speed_rpm");
  snprintf(t->cols[COEF_FREQ], 48, "frequency_hz");
  snprintf(t->cols[COEF_RATIO], 48, "frequency_ratio");
  for (int q = 0; q < 8; q++) snprintf(t->cols[COEF_FIRST + q], 48, "%.3s", COEF_CSV[q]);
  return TPJB_SUCCESS;
}

/* Row k of the table from row r of a coefficient file (speed: its column,
 * or the given one when sc < 0). */
static void coef_row(tpjb__sweep_table *t, int k, const tpjb__csv *f, int r,
                     int sc, double speed, const int *cc, int g) {
  double *v = t->v + (size_t)k * COEF_COLS;
  v[COEF_SPEED] = sc >= 0 ? tpjb__csv_value(f, r, sc) : speed;
  v[COEF_FREQ] = tpjb__csv_value(f, r, cc[8]);
  v[COEF_RATIO] = tpjb__csv_value(f, r, cc[9]);
  for (int q = 0; q < 8; q++) v[COEF_FIRST + q] = tpjb__csv_value(f, r, cc[q]);
  t->group[k] = g;
  if (g + 1 > t->n_groups) t->n_groups = g + 1;
}

/* The columns of the coefficients (cc[0..7]), frequency_hz (cc[8]) and
 * frequency_ratio (cc[9]) of a coefficient file. */
static int coef_columns(const tpjb__csv *f, const char *path, int *cc,
                        tpjb_ctx *ctx) {
  for (int q = 0; q < 10; q++) {
    const char *name = q < 8 ? COEF_CSV[q] : q == 8 ? "frequency_hz" : "frequency_ratio";
    if ((cc[q] = tpjb__csv_col(f, name)) < 0)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s:1: no column '%s'", path, name);
  }
  return TPJB_SUCCESS;
}

/* Over the rows of group g that have coefficients: 1 when column c holds
 * one value (to 1e-9; *val gets it), 0 when it varies, -1 for no row. */
static int group_constant(const tpjb__sweep_table *t, int g, int c,
                          double *val) {
  int any = 0;
  *val = NAN;
  for (int k = 0; k < t->n_points; k++) {
    double x = tpjb__sweep_value(t, k, c);
    if (t->group[k] != g || !isfinite(x) ||
        !isfinite(tpjb__sweep_value(t, k, COEF_FIRST)))
      continue;
    if (!any) *val = x, any = 1;
    else if (fabs(x - *val) > 1e-9 * fmax(fabs(*val), 1e-300)) return 0;
  }
  return any ? 1 : -1;
}

/* One figure: the four coefficients of kind kc (0 K, 1 C) against column
 * xc, 2 x 2 panels, the legend of the curves on the right. */
static int draw_coeffs(const char *dir, const tpjb__sweep_table *t, int xc,
                       int kc, const char *name, const char *xlab,
                       const char *what, const char *ext, tpjb_ctx *ctx) {
  static const char *const sub[4] = {"xx", "xy", "yx", "yy"};
  static const double legend_vp[4] = {0.83, 0.995, 0.10, 0.88};
  pic p;
  int st = pic_begin(&p, dir, name, ext, ctx);
  if (st) return st;
  pladv(0);
  char title[300], ylab[64];
  snprintf(title, sizeof title, "%s - %s", what, t->case_name);
  plvpor(0.09, 0.80, 0.52, 0.82);
  plmtex("t", 4.2, 0.5, 0.5, title);
  plschr(0, 0.75);
  plsxax(6, 0); /* rpm and MN/m as they are, without a x10^n label */
  plsyax(6, 0);
  for (int q = 0; q < 4; q++) {
    /* the coefficient and its unit above each panel */
    const double x0 = q % 2 ? 0.52 : 0.09, y0 = q / 2 ? 0.10 : 0.52;
    const double vp[4] = {x0, x0 + 0.28, y0, y0 + 0.30};
    snprintf(ylab, sizeof ylab, "%s#d%s#u (%s)", kc ? "C" : "K", sub[q],
             kc ? "kN s/m" : "MN/m");
    table_curves(t, xc, COEF_FIRST + 4 * kc + q, 1.0, kc ? 1e-3 : 1e-6,
                 q / 2 ? xlab : "", "", ylab, 0, vp);
  }
  table_legend(t, legend_vp, 1);
  plsxax(0, 0);
  plsyax(0, 0);
  plschr(0, 0.9);
  return pic_end(&p, ctx);
}

int tpjb_io_write_coeffs_plots(const char *dir, unsigned formats,
                               tpjb_ctx *ctx) {
  if (!formats) formats = TPJB_PLOT_PNG | TPJB_PLOT_SVG;
  char cpath[1200], spath[1200], jpath[1200];
  snprintf(cpath, sizeof cpath, "%s/coefficients.csv", dir);
  snprintf(spath, sizeof spath, "%s/speed_table.csv", dir);
  snprintf(jpath, sizeof jpath, "%s/summary.json", dir);
  int have_c = access(cpath, F_OK) == 0, have_s = access(spath, F_OK) == 0;
  if (!have_c && !have_s)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s: not a coefficients folder (no coefficients.csv or "
                      "speed_table.csv; write one with tpjb coeffs CASE -o %s)",
                      dir, dir);
  int st = check_drivers(formats, ctx);
  if (st) return st;
  /* the case's name and speed from the summary, when there is one */
  json_error_t je;
  json_t *sum = access(jpath, F_OK) == 0 ? json_load_file(jpath, 0, &je) : NULL;
  const char *cn = tpjb__jstr(sum, "case");
  char case_name[128];
  snprintf(case_name, sizeof case_name, "%s", cn ? cn : "");
  double n_rpm = tpjb__jnum(sum, "speed_rpm");
  json_decref(sum);
  tpjb__csv C = {0}, S = {0};
  int ccc[10], scc[10], ss = -1;
  if (have_c && !(st = tpjb__csv_read(cpath, &C, ctx)))
    st = coef_columns(&C, cpath, ccc, ctx);
  if (!st && have_s && !(st = tpjb__csv_read(spath, &S, ctx))) {
    st = coef_columns(&S, spath, scc, ctx);
    if (!st && (ss = tpjb__csv_col(&S, "speed_rpm")) < 0)
      st = TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s:1: no column 'speed_rpm'", spath);
  }
  tpjb__sweep_table ts = {0}, tf = {0};
  int draw_s = 0, draw_f = 0;
  /* against speed: the speed table's rows, one curve per whirl frequency
   * (the rows of one speed are the frequencies of --freq in order) */
  if (!st && S.rows > 0 && !(st = coef_table_alloc(&ts, case_name, S.rows, ctx))) {
    int nf = C.rows, m = 0;
    for (int r = 0; r < S.rows; r++) {
      int same = r > 0 && tpjb__csv_value(&S, r, ss) == tpjb__csv_value(&S, r - 1, ss);
      m = same && (nf == 0 || m + 1 < nf) ? m + 1 : 0;
      coef_row(&ts, r, &S, r, ss, NAN, scc, m);
    }
    ts.n_points = S.rows;
    for (int g = 0; g < ts.n_groups; g++) {
      double ratio, hz; /* a ratio of the running speed, or a frequency */
      int kr = group_constant(&ts, g, COEF_RATIO, &ratio);
      int kh = group_constant(&ts, g, COEF_FREQ, &hz);
      if (kr == 1 && kh == 1)
        snprintf(ts.glabel[g], 96, "f = %.4gx (%.4g Hz)", ratio, hz);
      else if (kr == 1)
        snprintf(ts.glabel[g], 96, "f = %.4gx", ratio);
      else if (kh == 1)
        snprintf(ts.glabel[g], 96, "f = %.4g Hz", hz);
      else
        snprintf(ts.glabel[g], 96, "frequency %d", g + 1);
      if (kh >= 0) draw_s = 1;
    }
  }
  /* against whirl frequency: the case's speed (coefficients.csv) and each
   * speed of the table, when there are several frequencies */
  if (!st && (C.rows > 1 || ts.n_groups > 1) &&
      !(st = coef_table_alloc(&tf, case_name, C.rows + S.rows, ctx))) {
    int k = 0, g = -1;
    if (C.rows > 1) {
      g = 0;
      for (int r = 0; r < C.rows; r++) coef_row(&tf, k++, &C, r, -1, n_rpm, ccc, g);
      if (isfinite(n_rpm)) snprintf(tf.glabel[g], 96, "n = %.6g rpm", n_rpm);
      else snprintf(tf.glabel[g], 96, "the case's speed");
    }
    if (ts.n_groups > 1)
      for (int r = 0; r < S.rows; r++) {
        if (!isfinite(tpjb__csv_value(&S, r, scc[8]))) continue; /* failed */
        if (ts.group[r] == 0) { /* the first frequency of a speed */
          g++;
          snprintf(tf.glabel[g], 96, "n = %.6g rpm",
                   tpjb__csv_value(&S, r, ss));
        }
        coef_row(&tf, k++, &S, r, ss, NAN, scc, g);
      }
    tf.n_points = k;
    tf.n_groups = g + 1;
    draw_f = 1;
  }
  if (!st && (draw_s || draw_f)) {
    char sub[1200];
    snprintf(sub, sizeof sub, "%s/plots", dir);
    st = tpjb__ensure_dir(sub, ctx);
  }
  for (int fmt = 0; fmt < 2 && !st; fmt++) {
    if (!(formats & (1u << fmt))) continue;
    const char *ext = fmt == 0 ? "png" : "svg";
    if (draw_s) {
      st = draw_coeffs(dir, &ts, COEF_SPEED, 0, "coeffs_K_speed", "speed (rpm)",
                       "Reduced stiffness against speed", ext, ctx);
      if (!st)
        st = draw_coeffs(dir, &ts, COEF_SPEED, 1, "coeffs_C_speed", "speed (rpm)",
                         "Reduced damping against speed", ext, ctx);
    }
    if (draw_f && !st) {
      st = draw_coeffs(dir, &tf, COEF_FREQ, 0, "coeffs_K_frequency",
                       "whirl frequency (Hz)",
                       "Reduced stiffness against whirl frequency", ext, ctx);
      if (!st)
        st = draw_coeffs(dir, &tf, COEF_FREQ, 1, "coeffs_C_frequency",
                         "whirl frequency (Hz)",
                         "Reduced damping against whirl frequency", ext, ctx);
    }
  }
  coef_table_free(&ts);
  coef_table_free(&tf);
  tpjb__csv_free(&C);
  tpjb__csv_free(&S);
  return st;
}


/* ---- the helpers other plot files use (plot_impl.h) ------------------------ */

int tpjb__pic_begin(tpjb__pic *p, const char *dir, const char *name,
                    const char *ext, tpjb_ctx *ctx) {
  return pic_begin(p, dir, name, ext, ctx);
}

int tpjb__pic_end(tpjb__pic *p, tpjb_ctx *ctx) { return pic_end(p, ctx); }

int tpjb__plot_check_drivers(unsigned formats, tpjb_ctx *ctx) {
  return check_drivers(formats, ctx);
}

void tpjb__plot_pad_range(double *lo, double *hi, double frac) {
  pad_range(lo, hi, frac);
}

#endif
