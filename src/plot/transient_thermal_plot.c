/* tpjb plot: the thermal transient's plots (`tpjb transient -o DIR
 * --plots` with transient.thermal; docs/user/output.md "Thermal
 * transient"), drawn from DIR/transient.h5: thermal_temperatures (each
 * pad's film T_max, its sensor at TEHD, the journal, against time),
 * thermal_film (h_min and the speed against time) and, with the rotating
 * journal, thermal_morton (the journal's hot-cold dT and the hot spot's
 * phase from the high spot against time) and thermal_polar (the paths of
 * the window's 1x vector and of the hot spot's dT vector in the rotor
 * frame, start and end marked). A rotor case's transient.h5 holds a
 * series per bearing (/bearings/<name>/): each bearing's figures, named
 * <figure>_<name>, its name in the titles; with the rotating journals
 * (the Morton loop, thermal_transient.md §12) one rotor figure more,
 * thermal_rotor_morton (the bow's equivalent unbalance per bearing and the
 * rotor's 1x amplitude at the response nodes against time). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot_impl.h"
#include "tpjb/io_transient.h"

#ifdef TPJB_HAVE_PLPLOT
#include <plplot.h>

typedef struct {
  long n, np;
  double *t, *rpm, *Tj, *h, *Tmax, *Ts, *dT, *ph, *V, *hot;
  double tscale; /* s per unit of the time axis */
  const char *tlab;
  PLFLT *px, *py;
  const char *suffix; /* "" or "_<bearing>": the figures' names */
  const char *who;    /* "" or "<bearing>: ", the titles' start */
} series;

/* The figure's file name and its title with the bearing's. */
static int begin(tpjb__pic *p, const char *dir, const char *name, const char *ext,
                 const series *S, tpjb_ctx *ctx) {
  char nm[96];
  snprintf(nm, sizeof nm, "%s%s", name, S->suffix);
  return tpjb__pic_begin(p, dir, nm, ext, ctx);
}
static const char *titled(const series *S, const char *title, char *buf, size_t n) {
  snprintf(buf, n, "%s%s", S->who, title);
  return buf;
}

static void range(const double *v, long n, long stride, double scale, double *lo,
                  double *hi) {
  for (long k = 0; k < n; k++) {
    const double a = v[k * stride] * scale;
    if (!isfinite(a)) continue;
    if (a < *lo) *lo = a;
    if (a > *hi) *hi = a;
  }
}

static void finish_range(double *lo, double *hi) {
  if (!(*lo <= *hi)) *lo = 0.0, *hi = 1.0;
  if (!(*hi > *lo)) {
    const double m = fabs(*lo) > 0 ? 1e-3 * fabs(*lo) : 1e-9;
    *lo -= m;
    *hi += m;
  }
  tpjb__plot_pad_range(lo, hi, 0.05);
}

/* v (stride, scaled, offset) against time as one line; the NaN rows
 * skipped. */
static void line(const series *S, const double *v, long stride, double scale, double off,
                 int col, int style, double width) {
  long m = 0;
  for (long k = 0; k < S->n; k++) {
    const double a = v[k * stride];
    if (!isfinite(a)) continue;
    S->px[m] = S->t[k] / S->tscale;
    S->py[m++] = a * scale + off;
  }
  if (m < 2) return;
  plcol0(col);
  pllsty(style);
  plwidth(width);
  plline((PLINT)m, S->px, S->py);
  plwidth(1.0);
  pllsty(1);
  plcol0(1);
}

static void axes(const series *S, double x0, double x1, double y0, double y1, double lo,
                 double hi, const char *ylab, int last, const char *title) {
  plvpor(x0, x1, y0, y1);
  plwind(S->t[0] / S->tscale, S->t[S->n - 1] / S->tscale, lo, hi);
  plcol0(1);
  plbox(last ? "bcnst" : "bcst", 0, 0, "bcnstv", 0, 0);
  if (last) pllab(S->tlab, "", "");
  if (title) plmtex("t", 1.0, 0.5, 0.5, title);
  plmtex("l", 4.5, 0.5, 0.5, ylab);
}

static int draw_temperatures(const char *dir, const char *ext, const series *S,
                             tpjb_ctx *ctx) {
  tpjb__pic p;
  int st = begin(&p, dir, "thermal_temperatures", ext, S, ctx);
  char tb[160];
  if (st) return st;
  pladv(0);
  double lo = INFINITY, hi = -INFINITY;
  range(S->Tj, S->n, 1, 1.0, &lo, &hi);
  int sensors = 0;
  for (long i = 0; i < S->np; i++) {
    range(S->Tmax + i, S->n, S->np, 1.0, &lo, &hi);
    for (long k = 0; k < S->n && !sensors; k++) sensors = isfinite(S->Ts[k * S->np + i]);
    range(S->Ts + i, S->n, S->np, 1.0, &lo, &hi);
  }
  lo -= 273.15, hi -= 273.15;
  finish_range(&lo, &hi);
  axes(S, 0.11, 0.80, 0.11, 0.90, lo, hi, "temperature (C)", 1,
       titled(S,
              sensors ? "Temperatures: film T#dmax#u (solid), sensors (dashed), journal"
                      : "Temperatures: film T#dmax#u per pad, journal",
              tb, sizeof tb));
  for (long i = 0; i < S->np; i++) {
    line(S, S->Tmax + i, S->np, 1.0, -273.15, 2 + (int)(i % 13), 1, 1.5);
    if (sensors) line(S, S->Ts + i, S->np, 1.0, -273.15, 2 + (int)(i % 13), 2, 1.5);
  }
  line(S, S->Tj, 1, 1.0, -273.15, 1, 1, 2.5);
  plvpor(0.82, 0.99, 0.11, 0.90);
  plwind(0, 1, 0, 1);
  plschr(0, 0.7);
  for (long i = 0; i <= S->np; i++) {
    char lab[32];
    snprintf(lab, sizeof lab, i < S->np ? "pad %d" : "journal", (int)(i + 1));
    const double yy = 0.95 - 0.06 * (double)i;
    tpjb__plot_legend_swatch(0.05, 0.3, yy, i < S->np ? 2 + (int)(i % 13) : 1);
    plptex(0.35, yy, 1, 0, 0, lab);
  }
  plschr(0, 1.0);
  return tpjb__pic_end(&p, ctx);
}

/* One panel between y0 and y1 of the page of the m series v + j (a row
 * `stride` values, scaled), their range their own, series j in colour
 * col + j (xlab: the time axis labelled); x1 < 0.95 leaves room for a
 * legend. */
static void panel_of(const series *S, const double *v, long stride, long m, double scale,
                     double x1, double y0, double y1, const char *ylab, int xlab,
                     const char *title, int col) {
  double lo = INFINITY, hi = -INFINITY;
  for (long j = 0; j < m; j++) range(v + j, S->n, stride, scale, &lo, &hi);
  finish_range(&lo, &hi);
  axes(S, 0.12, x1, y0, y1, lo, hi, ylab, xlab, title);
  for (long j = 0; j < m; j++) line(S, v + j, stride, scale, 0.0, col + (int)j, 1, 1.5);
}

/* One series v (scaled) across the page in colour col. */
static void panel(const series *S, const double *v, double scale, double y0, double y1,
                  const char *ylab, int xlab, const char *title, int col) {
  panel_of(S, v, 1, 1, scale, 0.95, y0, y1, ylab, xlab, title, col);
}

/* The legend of m lines (colour col + j, label j of lab, 32 characters a
 * label) right of x0, from the top of [y0, y1] down. */
static void legend(double x0, double y0, double y1, long m, const char (*lab)[32], int col) {
  plvpor(x0, 0.99, y0, y1);
  plwind(0, 1, 0, 1);
  plschr(0, 0.7);
  for (long j = 0; j < m; j++) {
    const double yy = 0.92 - 0.12 * (double)j;
    tpjb__plot_legend_swatch(0.05, 0.3, yy, col + (int)j);
    plptex(0.35, yy, 1, 0, 0, lab[j]);
  }
  plschr(0, 1.0);
}

static int draw_film(const char *dir, const char *ext, const series *S, tpjb_ctx *ctx) {
  tpjb__pic p;
  int st = begin(&p, dir, "thermal_film", ext, S, ctx);
  if (st) return st;
  char tb[160];
  pladv(0);
  panel(S, S->h, 1e6, 0.56, 0.90, "h#dmin#u (um)", 0,
        titled(S, "Minimum film and speed", tb, sizeof tb), 2);
  panel(S, S->rpm, 1.0, 0.11, 0.45, "speed (rpm)", 1, NULL, 4);
  return tpjb__pic_end(&p, ctx);
}

static int draw_morton(const char *dir, const char *ext, const series *S, tpjb_ctx *ctx) {
  tpjb__pic p;
  int st = begin(&p, dir, "thermal_morton", ext, S, ctx);
  if (st) return st;
  char tb[160];
  pladv(0);
  panel(S, S->dT, 1.0, 0.56, 0.90, "hot - cold dT (K)", 0,
        titled(S, "Rotating journal: dT and the hot spot from the high spot", tb, sizeof tb),
        2);
  panel(S, S->ph, 180.0 / TPJB_PI, 0.11, 0.45, "phase (deg)", 1, NULL, 3);
  return tpjb__pic_end(&p, ctx);
}

/* One polar panel: the path of v (2 a row, scaled) in the complex plane
 * with equal scales, the origin's axes, rings, start (circle) and end
 * (dot). */
static void polar_panel(const series *S, const double *v, double scale, double x0,
                        double x1, const char *title, const char *unit, int col) {
  double r = 0.0;
  for (long k = 0; k < S->n; k++) r = fmax(r, scale * hypot(v[2 * k], v[2 * k + 1]));
  if (!(r > 0.0)) r = 1.0;
  r *= 1.1;
  plvpas(x0, x1, 0.12, 0.88, 1.0);
  plwind(-r, r, -r, r);
  plcol0(1);
  plbox("bcnst", 0, 0, "bcnstv", 0, 0);
  char xl[48], yl[48];
  snprintf(xl, sizeof xl, "Re (%s)", unit);
  snprintf(yl, sizeof yl, "Im (%s)", unit);
  pllab(xl, yl, title);
  pllsty(2);
  plcol0(15);
  S->px[0] = -r, S->py[0] = 0, S->px[1] = r, S->py[1] = 0;
  plline(2, S->px, S->py);
  S->px[0] = 0, S->py[0] = -r, S->px[1] = 0, S->py[1] = r;
  plline(2, S->px, S->py);
  for (int ring = 1; ring <= 2; ring++) { /* rings at r/2.2 and r/1.1 */
    const double rr = r * ring / 2.2;
    for (int j = 0; j <= 72; j++)
      S->px[j] = rr * cos(2.0 * TPJB_PI * j / 72.0), S->py[j] = rr * sin(2.0 * TPJB_PI * j / 72.0);
    plline(73, S->px, S->py);
  }
  pllsty(1);
  long m = 0, first = -1;
  for (long k = 0; k < S->n; k++) {
    if (!(hypot(v[2 * k], v[2 * k + 1]) > 0.0)) continue; /* before the first window */
    if (first < 0) first = m;
    S->px[m] = scale * v[2 * k], S->py[m++] = scale * v[2 * k + 1];
  }
  if (m > 0) {
    plcol0(col);
    plwidth(1.5);
    if (m > 1) plline((PLINT)m, S->px, S->py);
    plwidth(1.0);
    plcol0(5);
    plpoin(1, S->px + first, S->py + first, 4); /* start */
    plcol0(4);
    plpoin(1, S->px + m - 1, S->py + m - 1, 17); /* end */
  }
  plcol0(1);
}

static int draw_polar(const char *dir, const char *ext, const series *S, tpjb_ctx *ctx) {
  tpjb__pic p;
  int st = begin(&p, dir, "thermal_polar", ext, S, ctx);
  if (st) return st;
  pladv(0);
  plschr(0, 0.8);
  polar_panel(S, S->V, 1e6, 0.10, 0.49, "1x vector V (high spot)", "um", 2);
  polar_panel(S, S->hot, 1.0, 0.60, 0.99, "hot spot dT e#u-i arg T1#d", "K", 3);
  plschr(0, 1.0);
  return tpjb__pic_end(&p, ctx);
}

static int load(const char *dir, const char *name, long n, long cols, double **out,
                tpjb_ctx *ctx) {
  long rows = 0, c = 0;
  int st = tpjb_io_transient_h5_load(dir, name, out, &rows, &c, ctx);
  if (st) return st;
  if (rows != n || (cols > 0 && c != cols))
    return TPJB_ERROR(ctx, TPJB_ERR_IO, "%s/transient.h5: /%s has %ld x %ld values, "
                                        "expected %ld x %ld",
                      dir, name, rows, c, n, cols);
  return TPJB_SUCCESS;
}

/* The dataset "bearings/<name>/<rest>" into buf. */
static const char *ds(char *buf, size_t n, const char *name, const char *rest) {
  snprintf(buf, n, "bearings/%s/%s", name, rest);
  return buf;
}

int tpjb__thermal_transient_kind(const char *dir, const tpjb_io_transient_layout *lay) {
  tpjb_ctx *c = NULL;
  if (tpjb_ctx_create(NULL, &c) != TPJB_SUCCESS) return 0;
  const char *name = lay && lay->n_bearings > 0 ? lay->bearing[0] : "journal";
  char nm[128];
  double *v = NULL;
  long rows = 0, cols = 0;
  int kind = 0;
  if (tpjb_io_transient_h5_load(dir, ds(nm, sizeof nm, name, "thermal/T_journal"), &v, &rows,
                                &cols, c) == TPJB_SUCCESS) {
    free(v);
    v = NULL;
    kind = tpjb_io_transient_h5_load(dir, ds(nm, sizeof nm, name, "thermal/orbit_1x"), &v,
                                     &rows, &cols, c) == 0
               ? 2
               : 1;
    free(v);
  }
  tpjb_ctx_destroy(&c);
  return kind;
}

/* The drawing buffers (px, py: a point a sample, at least 80), the time
 * axis (s, min or h) and DIR/plots. */
static int page_setup(const char *dir, series *S, tpjb_ctx *ctx) {
  const size_t m = (size_t)(S->n > 80 ? S->n : 80);
  S->px = malloc(sizeof *S->px * m);
  S->py = malloc(sizeof *S->py * m);
  if (!S->px || !S->py) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "plots: out of memory");
  const double T = S->t[S->n - 1];
  S->tscale = T > 7200.0 ? 3600.0 : T > 600.0 ? 60.0 : 1.0;
  S->tlab = T > 7200.0 ? "time (h)" : T > 600.0 ? "time (min)" : "time (s)";
  char sub[1200];
  snprintf(sub, sizeof sub, "%s/plots", dir);
  return tpjb__ensure_dir(sub, ctx);
}

/* The time and its row count into S (at least 2 rows). */
static int load_time(const char *dir, series *S, tpjb_ctx *ctx) {
  long cols = 0;
  int st = tpjb_io_transient_h5_load(dir, "time", &S->t, &S->n, &cols, ctx);
  if (!st && S->n < 2)
    st = TPJB_ERROR(ctx, TPJB_ERR_IO, "%s/transient.h5: fewer than 2 samples to plot", dir);
  return st;
}

/* The rotor case's Morton loop (thermal_transient.md §12):
 * thermal_rotor_morton, the bow's equivalent unbalance per bearing (its
 * magnitude, g mm: bow_unbalance's first column) and the rotor's 1x
 * amplitude at the response nodes (um: /rotor/response_1x, the nodes'
 * axial positions /rotor/response_at) against time. */
static int draw_rotor_morton(const char *dir, const char *ext, const series *S,
                             const double *bow, long nb, const char (*bl)[32],
                             const double *resp, long nr, const char (*rl)[32],
                             tpjb_ctx *ctx) {
  tpjb__pic p;
  int st = tpjb__pic_begin(&p, dir, "thermal_rotor_morton", ext, ctx);
  if (st) return st;
  pladv(0);
  panel_of(S, bow, nb, nb, 1e6, 0.80, 0.56, 0.90, "bow unbalance (g mm)", 0,
           "Morton loop: the thermal bow's unbalance, the rotor's 1x amplitude", 2);
  legend(0.82, 0.56, 0.90, nb, bl, 2);
  panel_of(S, resp, nr, nr, 1e6, 0.80, 0.11, 0.45, "1x amplitude (um)", 1, NULL, 2);
  legend(0.82, 0.11, 0.45, nr, rl, 2);
  return tpjb__pic_end(&p, ctx);
}

static int rotor_plots(const char *dir, unsigned formats, const tpjb_io_transient_layout *lay,
                       tpjb_ctx *ctx) {
  series S;
  memset(&S, 0, sizeof S);
  const long nb = lay->n_bearings;
  long nr = 0, c = 0;
  double *bow = NULL, *one = NULL, *resp = NULL, *at = NULL;
  char bl[TPJB_IO_TRANSIENT_MAX_BEARINGS][32], nm[128];
  int st = load_time(dir, &S, ctx);
  if (!st) {
    bow = malloc(sizeof *bow * (size_t)(S.n * nb));
    if (!bow) st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "plots: out of memory");
  }
  for (long b = 0; b < nb && !st; b++) { /* the magnitudes, time x bearings */
    st = load(dir, ds(nm, sizeof nm, lay->bearing[b], "thermal/bow_unbalance"), S.n, 2, &one,
              ctx);
    for (long k = 0; k < S.n && !st; k++) bow[k * nb + b] = one[2 * k];
    free(one);
    one = NULL;
    snprintf(bl[b], sizeof bl[b], "%s", lay->bearing[b]);
  }
  if (!st) st = tpjb_io_transient_h5_load(dir, "rotor/response_1x", &resp, &c, &nr, ctx);
  if (!st && (c != S.n || nr < 1 || nr > 16))
    st = TPJB_ERROR(ctx, TPJB_ERR_IO, "%s/transient.h5: /rotor/response_1x has %ld x %ld "
                                      "values, expected %ld x 1..16",
                    dir, c, nr, S.n);
  if (!st) st = load(dir, "rotor/response_at", nr, 1, &at, ctx);
  char rl[16][32];
  for (long j = 0; j < nr && !st; j++) snprintf(rl[j], sizeof rl[j], "z = %.4g m", at[j]);
  if (!st) st = page_setup(dir, &S, ctx);
  for (int fmt = 0; fmt < 2 && !st; fmt++)
    if (formats & (1u << fmt))
      st = draw_rotor_morton(dir, fmt == 0 ? "png" : "svg", &S, bow, nb,
                             (const char(*)[32])bl, resp, nr, (const char(*)[32])rl, ctx);
  free(S.t);
  free(S.px);
  free(S.py);
  free(bow);
  free(resp);
  free(at);
  return st;
}

/* One bearing's figures from its series /bearings/<name>/ (suffix and
 * who: the figures' names and titles). */
static int bearing_plots(const char *dir, unsigned formats, int rotating, const char *name,
                         const char *suffix, const char *who, tpjb_ctx *ctx) {
  series S;
  memset(&S, 0, sizeof S);
  S.suffix = suffix;
  S.who = who;
  char nm[128];
  int st = load_time(dir, &S, ctx);
  if (!st) st = load(dir, "speed_rpm", S.n, 1, &S.rpm, ctx);
  if (!st) st = load(dir, ds(nm, sizeof nm, name, "thermal/T_journal"), S.n, 1, &S.Tj, ctx);
  if (!st) st = load(dir, ds(nm, sizeof nm, name, "h_min"), S.n, 1, &S.h, ctx);
  if (!st) {
    long rows = 0;
    st = tpjb_io_transient_h5_load(dir, ds(nm, sizeof nm, name, "thermal/pads/T_max"),
                                   &S.Tmax, &rows, &S.np, ctx);
    if (!st && (rows != S.n || S.np < 1))
      st = TPJB_ERROR(ctx, TPJB_ERR_IO, "%s/transient.h5: /%s has %ld rows, /time %ld", dir,
                      nm, rows, S.n);
  }
  if (!st) st = load(dir, ds(nm, sizeof nm, name, "thermal/pads/T_sensor"), S.n, S.np, &S.Ts,
                     ctx);
  if (!st && rotating) {
    st = load(dir, ds(nm, sizeof nm, name, "thermal/journal_dT"), S.n, 1, &S.dT, ctx);
    if (!st)
      st = load(dir, ds(nm, sizeof nm, name, "thermal/journal_phase"), S.n, 1, &S.ph, ctx);
    if (!st) st = load(dir, ds(nm, sizeof nm, name, "thermal/orbit_1x"), S.n, 2, &S.V, ctx);
    if (!st) st = load(dir, ds(nm, sizeof nm, name, "thermal/hot_spot"), S.n, 2, &S.hot, ctx);
  }
  if (!st) st = page_setup(dir, &S, ctx);
  for (int fmt = 0; fmt < 2 && !st; fmt++) {
    if (!(formats & (1u << fmt))) continue;
    const char *ext = fmt == 0 ? "png" : "svg";
    st = draw_temperatures(dir, ext, &S, ctx);
    if (!st) st = draw_film(dir, ext, &S, ctx);
    if (!st && rotating) st = draw_morton(dir, ext, &S, ctx);
    if (!st && rotating) st = draw_polar(dir, ext, &S, ctx);
  }
  double *all[] = {S.t, S.rpm, S.Tj, S.h, S.Tmax, S.Ts, S.dT, S.ph, S.V, S.hot};
  for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) free(all[i]);
  free(S.px);
  free(S.py);
  return st;
}

int tpjb__write_thermal_transient_plots(const char *dir, unsigned formats, int rotating,
                                        const tpjb_io_transient_layout *lay, tpjb_ctx *ctx) {
  if (!lay || lay->n_bearings < 1) /* a bearing case's journal */
    return bearing_plots(dir, formats, rotating, "journal", "", "", ctx);
  int st = TPJB_SUCCESS;
  for (int i = 0; i < lay->n_bearings && !st; i++) { /* a rotor case's bearings */
    char suffix[40], who[40];
    snprintf(suffix, sizeof suffix, "_%s", lay->bearing[i]);
    snprintf(who, sizeof who, "%s: ", lay->bearing[i]);
    st = bearing_plots(dir, formats, rotating, lay->bearing[i], suffix, who, ctx);
  }
  if (!st && rotating) st = rotor_plots(dir, formats, lay, ctx); /* the loop's (§12) */
  return st;
}

#else
typedef int tpjb__thermal_plot_none; /* built without PLplot: transient_plot.c says so */
#endif
