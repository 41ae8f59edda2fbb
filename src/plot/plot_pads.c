/* tpjb plot: the pictures of a results folder with PLplot's cairo driver (PNG:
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

#ifdef TPJB_HAVE_PLPLOT
#include <plplot.h>
#endif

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

#ifndef TPJB_HAVE_PLPLOT

int tpjb_io_write_plots(const char *dir, unsigned formats, tpjb_ctx *ctx) {
  (void)dir, (void)formats;
  return TPJB_ERROR(ctx, TPJB_ERR_IO,
                    "plots: this tpjb was built without PLplot (install "
                    "libplplot-dev and plplot-driver-cairo, then rebuild)");
}

#else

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
  tpjb__pic p;
  int st = tpjb__pic_begin(&p, r->dir, name, ext, ctx);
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
  return tpjb__pic_end(&p, ctx);
}

static int draw_crossfilm(const tpjb__results *r, int i, const char *ext,
                          tpjb_ctx *ctx) {
  const tpjb__pad_fields *f = &r->pads[i];
  char name[64], title[256], what[96];
  snprintf(name, sizeof name, "pad%d_crossfilm", i + 1);
  tpjb__pic p;
  int st = tpjb__pic_begin(&p, r->dir, name, ext, ctx);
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
  return tpjb__pic_end(&p, ctx);
}

static int draw_midplane(const tpjb__results *r, const char *ext,
                         tpjb_ctx *ctx) {
  tpjb__pic p;
  int st = tpjb__pic_begin(&p, r->dir, "midplane", ext, ctx);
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
    tpjb__plot_pad_range(&lo, &hi, 0.05);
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
    tpjb__plot_legend_swatch(0.02, 0.25, y, 2 + i % 14);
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
  return tpjb__pic_end(&p, ctx);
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
  tpjb__pic p;
  int st = tpjb__pic_begin(&p, r->dir, "convergence", ext, ctx);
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
  return tpjb__pic_end(&p, ctx);
}

int tpjb_io_write_plots(const char *dir, unsigned formats, tpjb_ctx *ctx) {
  if (!formats) formats = TPJB_PLOT_PNG | TPJB_PLOT_SVG;
  int st = tpjb__plot_check_drivers(formats, ctx);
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

#endif
