/* tpjb plot: the rotor's mode shapes (plots/mode_shapes*), the unbalance
 * response at a node (plots/bode_nodeN) and the orbits (plots/orbit_nodeN). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <plplot.h>

#include "rotor_plot.h"

/* ---- mode_shapes ------------------------------------------------------------ */

/* The speed the mode shapes are drawn at: the Campbell speed nearest the
 * top of the operating range, else the highest speed. */
static double shapes_speed(const rfolder *f) {
  double want = isfinite(f->op[1]) ? f->op[1] : -INFINITY, best = NAN, dist = INFINITY;
  for (int i = 0; i < f->nms; i++) {
    double s = MS(f, i, MS_SPEED);
    if (!isfinite(s)) continue;
    double d = isfinite(want) ? fabs(s - want) : -s;
    if (d < dist) dist = d, best = s;
  }
  return best;
}

/* Modes at speed s: mode numbers (ascending as in the file) and their
 * first rows. Returns the count. */
static int shapes_modes(const rfolder *f, double s, int *mode, int *row, int max) {
  int n = 0;
  for (int i = 0; i < f->nms; i++) {
    if (!tpjb__rp_same_speed(MS(f, i, MS_SPEED), s)) continue;
    int m = (int)MS(f, i, MS_MODE);
    if (n && mode[n - 1] == m) continue;
    if (n == max) break;
    mode[n] = m;
    row[n++] = i;
  }
  return n;
}

int tpjb__rp_shape_pages(const rfolder *f) {
  int mode[TPJB_ROTOR_MAX_MODES], row[TPJB_ROTOR_MAX_MODES];
  double s = shapes_speed(f);
  int n = isfinite(s) ? shapes_modes(f, s, mode, row, TPJB_ROTOR_MAX_MODES) : 0;
  return (n + 5) / 6;
}

/* One panel: mode m, its rows from r0 (the nodes in order). */
static void shape_panel(const rfolder *f, double speed, int m, int r0,
                        double x0, double x1, double y0, double y1, int bottom) {
  int nn = 0;
  while (r0 + nn < f->nms && (int)MS(f, r0 + nn, MS_MODE) == m &&
         tpjb__rp_same_speed(MS(f, r0 + nn, MS_SPEED), speed))
    nn++;
  /* the Campbell row of this mode at this speed: frequency, log dec, whirl */
  double wd = NAN, ld = NAN;
  int w = 1, have_w = 0;
  for (int i = 0; i < f->ncb; i++)
    if (tpjb__rp_same_speed(CB(f, i, CB_SPEED), speed) && (int)CB(f, i, CB_MODE) == m) {
      wd = CB(f, i, CB_WD);
      ld = CB(f, i, CB_LD);
      w = f->cbw[i];
      have_w = 1;
    }
  /* orbit of each node: forward and backward circular components (R21) */
  double *amp = malloc(sizeof *amp * (size_t)(nn + 1) * 5);
  if (!amp) return;
  double *Fr = amp + nn + 1, *Fi = Fr + nn + 1, *Br = Fi + nn + 1, *Bi = Br + nn + 1;
  int ref = 0;
  for (int j = 0; j < nn; j++) {
    double xr = MS(f, r0 + j, MS_XR), xi = MS(f, r0 + j, MS_XI);
    double yr = MS(f, r0 + j, MS_YR), yi = MS(f, r0 + j, MS_YI);
    /* F = (X + iY)/2, B = conj(X - iY)/2; swapped for clockwise spin */
    double fr = 0.5 * (xr - yi), fi = 0.5 * (xi + yr);
    double br = 0.5 * (xr + yi), bi = -0.5 * (xi - yr);
    if (f->spin < 0) {
      double tr = fr, ti = fi;
      fr = br, fi = bi, br = tr, bi = ti;
    }
    Fr[j] = fr, Fi[j] = fi, Br[j] = br, Bi[j] = bi;
    amp[j] = hypot(fr, fi) + hypot(br, bi);
    if (!isfinite(amp[j])) amp[j] = 0;
    if (amp[j] > amp[ref]) ref = j;
  }
  /* the sign of each node's deflection: its dominant circular component
   * in phase (+) or in opposition (-) with that of the largest orbit */
  int fwd = have_w ? w >= 0 : hypot(Fr[ref], Fi[ref]) >= hypot(Br[ref], Bi[ref]);
  if (have_w && w == 0) fwd = hypot(Fr[ref], Fi[ref]) >= hypot(Br[ref], Bi[ref]);
  double cr = fwd ? Fr[ref] : Br[ref], ci = fwd ? Fi[ref] : Bi[ref];
  double amax = amp[ref] > 0 ? amp[ref] : 1;
  PLFLT *x = malloc(sizeof *x * (size_t)(nn + 1)), *y = malloc(sizeof *y * (size_t)(nn + 1));
  if (!x || !y) {
    free(x);
    free(y);
    free(amp);
    return;
  }
  for (int j = 0; j < nn; j++) {
    double dr = fwd ? Fr[j] : Br[j], di = fwd ? Fi[j] : Bi[j];
    double sgn = dr * cr + di * ci >= 0 ? 1.0 : -1.0;
    x[j] = MS(f, r0 + j, MS_Z);
    y[j] = sgn * amp[j] / amax;
  }
  double L = tpjb__rp_rotor_length(f), za, zb;
  tpjb__rp_z_extent(f, &za, &zb);
  plvpor(x0, x1, y0, y1);
  plwind(za, zb, -1.3, 1.3);
  /* the rotor behind, its largest radius at 0.35 */
  shaft_seg *s;
  int ns = tpjb__rp_shaft_segments(f, &s);
  double rmax = 0;
  for (int k = 0; k < ns; k++) rmax = fmax(rmax, 0.5 * s[k].Do);
  disc_draw d[64];
  int nd = tpjb__rp_discs_of(f, L, d, 64);
  for (int k = 0; k < nd; k++) rmax = fmax(rmax, d[k].r);
  free(s);
  tpjb__rp_draw_outline(f, rmax > 0 ? 0.35 / rmax : 1.0, 1, 0.18);
  plcol0(C_GREY);
  pllsty(3);
  tpjb__rp_seg(za, 0, zb, 0);
  pllsty(1);
  plcol0(C_BLACK);
  plbox(bottom ? "bcnst" : "bcst", 0, 0, "bcnstv", 0, 0);
  if (bottom) plmtex("b", 2.4, 0.5, 0.5, "z (m)");
  plcol0(tpjb__rp_whirl_colour(w));
  plwidth(2.5);
  plline(nn, x, y);
  plwidth(1.0);
  plssym(0, 0.7);
  plpoin(nn, x, y, 17);
  plssym(0, 1.0);
  char t[160];
  if (isfinite(wd))
    snprintf(t, sizeof t, "mode %d: %.0f cpm (%.1f Hz), #gd = %.3f, %s", m, wd, wd / 60,
             isfinite(ld) ? ld : 0.0, tpjb__rp_whirl_word(w));
  else
    snprintf(t, sizeof t, "mode %d", m);
  plcol0(C_BLACK);
  plschr(0, 0.7);
  plmtex("t", 0.6, 0.5, 0.5, t);
  plschr(0, 0.9);
  free(x);
  free(y);
  free(amp);
}

int tpjb__rp_draw_shapes_page(const rfolder *f, int page, const char *ext,
                            tpjb_ctx *ctx) {
  int mode[TPJB_ROTOR_MAX_MODES], row[TPJB_ROTOR_MAX_MODES];
  double s = shapes_speed(f);
  int n = shapes_modes(f, s, mode, row, TPJB_ROTOR_MAX_MODES);
  int a = 6 * page, b = a + 6 < n ? a + 6 : n;
  char name[64];
  if (page == 0) snprintf(name, sizeof name, "mode_shapes");
  else snprintf(name, sizeof name, "mode_shapes_%d", page + 1);
  tpjb__pic p;
  int st = tpjb__rp_pic_open(&p, f->dir, name, ext, ctx);
  if (st) return st;
  pladv(0);
  char what[96];
  snprintf(what, sizeof what, "Mode shapes at %.0f rpm", s);
  tpjb__rp_page_title(what, f->name);
  int m = b - a, cols = m == 1 ? 1 : 2, rows = (m + cols - 1) / cols;
  double top = 0.90, bot = 0.12, gap = 0.07, h = (top - bot - gap * (rows - 1)) / rows;
  for (int k = 0; k < m; k++) {
    int r = k / cols, c = k % cols;
    double x0 = cols == 1 ? 0.08 : (c == 0 ? 0.06 : 0.54);
    double x1 = cols == 1 ? 0.97 : (c == 0 ? 0.47 : 0.95);
    double y1 = top - r * (h + gap), y0 = y1 - h;
    int last_in_col = k + cols >= m;
    shape_panel(f, s, mode[a + k], row[a + k], x0, x1, y0, y1, last_in_col);
  }
  tpjb__rp_page_note(0.012, 0.6,
            "orbit semi-major axis along the shaft, normalized to 1, signed by the phase "
            "of the dominant whirl (blue forward, red backward, green mixed or planar)");
  return tpjb__pic_end(&p, ctx);
}

/* ---- bode_nodeN, orbit_nodeN ---------------------------------------------- */

/* Response nodes in the file's order; returns the count. */
int tpjb__rp_response_nodes(const rfolder *f, int *nodes, int max) {
  int n = 0;
  for (int i = 0; i < f->nur; i++) {
    double v = UR(f, i, UR_NODE);
    if (!isfinite(v)) continue;
    int nd = (int)v, k = 0;
    while (k < n && nodes[k] != nd) k++;
    if (k == n && n < max) nodes[n++] = nd;
  }
  return n;
}

/* Rows of node nd (ascending speed as written). */
int tpjb__rp_node_rows(const rfolder *f, int nd, int *rows) {
  int n = 0;
  for (int i = 0; i < f->nur; i++)
    if ((int)UR(f, i, UR_NODE) == nd && isfinite(UR(f, i, UR_SPEED))) rows[n++] = i;
  return n;
}

static void fmt_num(char *buf, size_t n, const char *fmt, double v) {
  if (isfinite(v)) snprintf(buf, n, fmt, v);
  else snprintf(buf, n, "n/a");
}

int tpjb__rp_draw_bode(const rfolder *f, int nd, const int *rows, int n,
                     const char *ext, tpjb_ctx *ctx) {
  char name[64], what[128];
  snprintf(name, sizeof name, "bode_node%d", nd);
  tpjb__pic p;
  int st = tpjb__rp_pic_open(&p, f->dir, name, ext, ctx);
  if (st) return st;
  PLFLT *x = malloc(sizeof *x * (size_t)(n + 1)), *y = malloc(sizeof *y * (size_t)(n + 1));
  if (!x || !y) return tpjb__rp_pic_nomem(&p, x, y, ctx);
  pladv(0);
  snprintf(what, sizeof what, "Unbalance response at node %d (z = %.3f m)", nd,
           UR(f, rows[0], UR_Z));
  tpjb__rp_page_title(what, f->name);
  double xa = INFINITY, xb = -INFINITY, amax = 0;
  for (int k = 0; k < n; k++) {
    double s = UR(f, rows[k], UR_SPEED);
    xa = fmin(xa, s), xb = fmax(xb, s);
    for (int c = UR_AX; c <= UR_MAJOR; c++)
      if ((c == UR_AX || c == UR_AY || c == UR_MAJOR) && isfinite(UR(f, rows[k], c)))
        amax = fmax(amax, UR(f, rows[k], c));
  }
  if (!(xb > xa)) xa -= 1, xb += 1;
  if (!(amax > 0)) amax = 1e-6;
  double ya = 0, yb = 1.12 * amax * 1e6;
  /* amplitude */
  plvpor(0.10, 0.78, 0.45, 0.91);
  plwind(xa, xb, ya, yb);
  tpjb__rp_op_band(f, ya, yb);
  plcol0(C_BLACK);
  plbox("bcst", 0, 0, "bcnstv", 0, 0);
  plmtex("l", 4.5, 0.5, 0.5, "amplitude 0-peak (µm)");
  static const int cols[3] = {UR_AX, UR_AY, UR_MAJOR};
  static const int colour[3] = {C_ORANGE, C_GREEN, C_BLUE};
  for (int q = 0; q < 3; q++) {
    int m = 0;
    for (int k = 0; k < n; k++)
      if (isfinite(UR(f, rows[k], cols[q])))
        x[m] = UR(f, rows[k], UR_SPEED), y[m++] = UR(f, rows[k], cols[q]) * 1e6;
    plcol0(colour[q]);
    plwidth(q == 2 ? 2.5 : 1.2);
    plline(m, x, y);
    plwidth(1.0);
  }
  /* peaks (API 684): numbered here, listed with their amplification
   * factor and separation margin in the legend column */
  const json_t *pk = tpjb__jget(f->sum, "unbalance_peaks");
  int npk = 0;
  plschr(0, 0.62);
  for (size_t k = 0; json_is_array(pk) && k < json_array_size(pk); k++) {
    const json_t *q = json_array_get(pk, k);
    if ((int)tpjb__jnum(q, "node") != nd) continue;
    double s = tpjb__jnum(q, "speed_rpm"), a = tpjb__jnum(q, "amplitude_m") * 1e6;
    if (!isfinite(s) || !isfinite(a)) continue;
    npk++;
    plcol0(C_GREY);
    pllsty(3);
    tpjb__rp_seg(s, ya, s, a);
    pllsty(1);
    double n1 = tpjb__jnum(q, "half_power_rpm.0"), n2 = tpjb__jnum(q, "half_power_rpm.1");
    if (isfinite(n1) && isfinite(n2)) { /* half-power band */
      plcol0(C_RED);
      double yh = a / sqrt(2.0), tk = 0.015 * (yb - ya);
      tpjb__rp_seg(n1, yh, n2, yh);
      tpjb__rp_seg(n1, yh - tk, n1, yh + tk);
      tpjb__rp_seg(n2, yh - tk, n2, yh + tk);
    }
    plcol0(C_RED);
    tpjb__rp_glyph(s, a, "●", 0.5);
    char lab[16];
    snprintf(lab, sizeof lab, "%d", npk);
    plcol0(C_BLACK);
    plptex(s, a + 0.035 * (yb - ya), 1, 0, 0.5, lab);
  }
  plschr(0, 0.9);
  /* phase, unwrapped along speed */
  double pa = INFINITY, pb = -INFINITY;
  double *ph = malloc(sizeof *ph * (size_t)(n + 1) * 2);
  if (!ph) return tpjb__rp_pic_nomem(&p, x, y, ctx);
  for (int q = 0; q < 2; q++) {
    int ca = q == 0 ? UR_AX : UR_AY, cp = q == 0 ? UR_PX : UR_PY;
    double prev = NAN, shift = 0;
    for (int k = 0; k < n; k++) {
      double v = UR(f, rows[k], cp);
      if (!(UR(f, rows[k], ca) > 0) || !isfinite(v)) {
        ph[q * (n + 1) + k] = NAN;
        continue;
      }
      if (isfinite(prev)) {
        while (v + shift - prev > 180) shift -= 360;
        while (v + shift - prev < -180) shift += 360;
      }
      prev = v + shift;
      ph[q * (n + 1) + k] = prev;
      pa = fmin(pa, prev), pb = fmax(pb, prev);
    }
  }
  if (!(pa <= pb)) pa = -180, pb = 180;
  pa = 90 * floor(pa / 90 - 0.05);
  pb = 90 * ceil(pb / 90 + 0.05);
  plvpor(0.10, 0.78, 0.10, 0.38);
  plwind(xa, xb, pa, pb);
  tpjb__rp_op_band(f, pa, pb);
  plcol0(C_BLACK);
  plbox("bcnst", 0, 0, "bcnstv", 90 * ceil((pb - pa) / 720), 0);
  plmtex("b", 3.0, 0.5, 0.5, "rotor speed (rpm)");
  plmtex("l", 4.5, 0.5, 0.5, "phase (deg)");
  for (int q = 0; q < 2; q++) {
    int m = 0;
    for (int k = 0; k < n; k++) {
      double v = ph[q * (n + 1) + k];
      if (isfinite(v)) x[m] = UR(f, rows[k], UR_SPEED), y[m++] = v;
    }
    plcol0(q == 0 ? C_ORANGE : C_GREEN);
    plwidth(1.5);
    pllsty(q == 0 ? 1 : 2);
    plline(m, x, y);
    pllsty(1);
    plwidth(1.0);
  }
  free(ph);
  free(x);
  free(y);
  /* legend */
  plvpor(0.80, 0.995, 0.10, 0.91);
  plwind(0, 1, 0, 1);
  plschr(0, 0.68);
  double yy = 0.96, dy = 0.05;
  tpjb__rp_legend_item(0.02, yy, 0.14, C_BLUE, 1, 2.5, NULL, "semi-major axis");
  tpjb__rp_legend_item(0.02, yy -= dy, 0.14, C_ORANGE, 1, 1.2, NULL, "x");
  tpjb__rp_legend_item(0.02, yy -= dy, 0.14, C_GREEN, 1, 1.2, NULL, "y");
  tpjb__rp_legend_item(0.02, yy -= dy, 0.14, C_RED, 1, 1.0, NULL, "half-power band");
  if (isfinite(f->op[0])) {
    yy -= dy;
    tpjb__rp_fill_box(0.02, 0.16, yy - 0.015, yy + 0.015, 120, 170, 220, 0.35);
    plptex(0.20, yy, 1, 0, 0, "operating range");
  }
  yy -= 1.3 * dy;
  plptex(0.02, yy, 1, 0, 0, npk ? "peaks (API 684; red: SM" : "no peaks");
  if (npk) plptex(0.02, yy -= 0.7 * dy, 1, 0, 0, "below the required):");
  plschr(0, 0.58);
  int shown = 0;
  for (size_t k = 0; json_is_array(pk) && k < json_array_size(pk) && yy - 1.4 * dy > 0.36; k++) {
    const json_t *q = json_array_get(pk, k);
    if ((int)tpjb__jnum(q, "node") != nd) continue;
    double s = tpjb__jnum(q, "speed_rpm"), a = tpjb__jnum(q, "amplitude_m");
    if (!isfinite(s) || !isfinite(a)) continue;
    shown++;
    char af[32], sm[32], rq[32], lab[160];
    fmt_num(af, sizeof af, "%.1f", tpjb__jnum(q, "amplification_factor"));
    fmt_num(sm, sizeof sm, "%.1f %%", tpjb__jnum(q, "separation_margin_percent"));
    fmt_num(rq, sizeof rq, "%.1f %%", tpjb__jnum(q, "required_separation_margin_percent"));
    const json_t *meets = tpjb__jget(q, "meets_api");
    plcol0(json_is_false(meets) ? C_RED : C_BLACK);
    snprintf(lab, sizeof lab, "%d: %.0f rpm, AF %s", shown, s, af);
    plptex(0.02, yy -= 0.75 * dy, 1, 0, 0, lab);
    snprintf(lab, sizeof lab, "    SM %s (req. %s)", sm, rq);
    plptex(0.02, yy -= 0.62 * dy, 1, 0, 0, lab);
  }
  if (shown < npk) plptex(0.02, yy -= 0.7 * dy, 1, 0, 0, "(more in summary.json)");
  plcol0(C_BLACK);
  plschr(0, 0.68);
  yy = 0.30;
  tpjb__rp_legend_item(0.02, yy, 0.14, C_ORANGE, 1, 1.5, NULL, "phase of x");
  tpjb__rp_legend_item(0.02, yy -= 0.9 * dy, 0.14, C_GREEN, 2, 1.5, NULL, "phase of y");
  plptex(0.02, yy -= 0.9 * dy, 1, 0, 0, "x = a#dx#u cos(#gWt + #gf#dx#u)");
  plptex(0.02, yy -= 0.8 * dy, 1, 0, 0, "AF: amplification factor");
  plptex(0.02, yy -= 0.7 * dy, 1, 0, 0, "SM: separation margin");
  plschr(0, 0.9);
  return tpjb__pic_end(&p, ctx);
}

/* The rows of node nd's orbits: its peaks (largest first, at most 4) and
 * the ends of the operating range, each at the nearest speed of the
 * sweep, in ascending speed, without repeats; at least the largest
 * response. Returns the count (<= 6). */
static int orbit_rows(const rfolder *f, int nd, const int *rows, int n, int *out) {
  double want[8];
  int nw = 0;
  const json_t *pk = tpjb__jget(f->sum, "unbalance_peaks");
  double amp[64], spd[64];
  int np = 0;
  for (size_t k = 0; json_is_array(pk) && k < json_array_size(pk) && np < 64; k++) {
    const json_t *q = json_array_get(pk, k);
    if ((int)tpjb__jnum(q, "node") != nd) continue;
    double s = tpjb__jnum(q, "speed_rpm"), a = tpjb__jnum(q, "amplitude_m");
    if (isfinite(s) && isfinite(a)) spd[np] = s, amp[np++] = a;
  }
  for (int t = 0; t < 4 && np > 0; t++) { /* the largest peaks */
    int best = 0;
    for (int k = 1; k < np; k++)
      if (amp[k] > amp[best]) best = k;
    if (!(amp[best] >= 0)) break;
    want[nw++] = spd[best];
    amp[best] = -1;
  }
  if (nw == 0) { /* no peak: the largest response */
    int best = 0;
    for (int k = 1; k < n; k++)
      if (UR(f, rows[k], UR_MAJOR) > UR(f, rows[best], UR_MAJOR)) best = k;
    want[nw++] = UR(f, rows[best], UR_SPEED);
  }
  if (isfinite(f->op[0])) want[nw++] = f->op[0], want[nw++] = f->op[1];
  int m = 0;
  for (int k = 0; k < nw; k++) {
    int best = -1;
    double dist = INFINITY;
    for (int i = 0; i < n; i++) {
      double d = fabs(UR(f, rows[i], UR_SPEED) - want[k]);
      if (d < dist) dist = d, best = rows[i];
    }
    if (best < 0 || !(UR(f, best, UR_MAJOR) > 0)) continue;
    int dup = 0;
    for (int j = 0; j < m; j++) dup |= out[j] == best;
    if (!dup && m < 6) out[m++] = best;
  }
  for (int i = 1; i < m; i++) /* ascending speed */
    for (int j = i; j > 0 && UR(f, out[j - 1], UR_SPEED) > UR(f, out[j], UR_SPEED); j--) {
      int t = out[j];
      out[j] = out[j - 1];
      out[j - 1] = t;
    }
  return m;
}

static void orbit_panel(const rfolder *f, int row, double x0, double x1,
                        double y0, double y1) {
  double ax = UR(f, row, UR_AX) * 1e6, ay = UR(f, row, UR_AY) * 1e6;
  double px = UR(f, row, UR_PX) * TPJB_PI / 180, py = UR(f, row, UR_PY) * TPJB_PI / 180;
  double a = UR(f, row, UR_MAJOR) * 1e6, b = UR(f, row, UR_MINOR) * 1e6;
  double ang = UR(f, row, UR_ANGLE) * TPJB_PI / 180;
  double lim = 1.2 * fmax(fmax(a, fmax(ax, ay)), 1e-12);
  plvpas(x0, x1, y0, y1, 1.0);
  plwind(-lim, lim, -lim, lim);
  plcol0(C_GREY);
  pllsty(3);
  tpjb__rp_seg(-lim, 0, lim, 0);
  tpjb__rp_seg(0, -lim, 0, lim);
  pllsty(1);
  plcol0(C_BLACK);
  plschr(0, 0.6);
  plbox("bcnst", 0, 0, "bcnstv", 0, 0);
  /* the major axis of the ellipse (the file's semi-axis and angle) */
  if (isfinite(ang)) {
    plcol0(C_GREY);
    pllsty(2);
    tpjb__rp_seg(-a * cos(ang), -a * sin(ang), a * cos(ang), a * sin(ang));
    pllsty(1);
  }
  /* the orbit x = ax cos(wt + px), y = ay cos(wt + py) over a period */
  enum { NP = 181 };
  PLFLT x[NP], y[NP];
  for (int k = 0; k < NP; k++) {
    double t = 2 * TPJB_PI * k / (NP - 1);
    x[k] = ax * cos(t + px);
    y[k] = ay * cos(t + py);
  }
  int w = f->urw[row];
  plcol0(w > 0 ? C_BLUE : C_RED);
  plwidth(2.0);
  plline(NP, x, y);
  plwidth(1.0);
  /* the direction of travel: an arrow head a sixth of a period on */
  {
    double t = TPJB_PI / 3;
    double cx = ax * cos(t + px), cy = ay * cos(t + py);
    double dx = -ax * sin(t + px), dy = -ay * sin(t + py), dl = hypot(dx, dy);
    if (dl > 0) {
      dx /= dl, dy /= dl;
      double s = 0.09 * lim;
      PLFLT hx[3] = {cx + s * dx, cx - 0.6 * s * dx - 0.5 * s * dy, cx - 0.6 * s * dx + 0.5 * s * dy};
      PLFLT hy[3] = {cy + s * dy, cy - 0.6 * s * dy + 0.5 * s * dx, cy - 0.6 * s * dy - 0.5 * s * dx};
      plcol0(w > 0 ? C_BLUE : C_RED);
      plfill(3, hx, hy);
    }
  }
  /* the key phasor: the position at t = 0 (unbalance phase reference) */
  PLFLT kx = ax * cos(px), ky = ay * cos(py);
  plcol0(C_BLACK);
  plssym(0, 1.3);
  plpoin(1, &kx, &ky, 17);
  plssym(0, 1.0);
  char t[128];
  snprintf(t, sizeof t, "%.0f rpm, %s", UR(f, row, UR_SPEED), w > 0 ? "forward" : "backward");
  plschr(0, 0.7);
  plmtex("t", 2.2, 0.5, 0.5, t);
  snprintf(t, sizeof t, "a = %.3g µm, b = %.3g µm", a, isfinite(b) ? b : 0.0);
  plmtex("t", 0.8, 0.5, 0.5, t);
  plschr(0, 0.9);
}

int tpjb__rp_draw_orbits(const rfolder *f, int nd, const int *rows, int n,
                       const char *ext, tpjb_ctx *ctx) {
  int sel[8];
  int m = orbit_rows(f, nd, rows, n, sel);
  char name[64], what[128];
  snprintf(name, sizeof name, "orbit_node%d", nd);
  tpjb__pic p;
  int st = tpjb__rp_pic_open(&p, f->dir, name, ext, ctx);
  if (st) return st;
  pladv(0);
  snprintf(what, sizeof what, "Unbalance response orbits at node %d (z = %.3f m)", nd,
           UR(f, rows[0], UR_Z));
  tpjb__rp_page_title(what, f->name);
  int cols = m <= 3 ? (m > 0 ? m : 1) : 3, nrows = m <= 3 ? 1 : 2;
  double w = 0.92 / cols, h = (nrows == 1 ? 0.72 : 0.80) / nrows;
  for (int k = 0; k < m; k++) {
    int r = k / cols, c = k % cols;
    double x0 = 0.06 + c * w, x1 = x0 + w - 0.07;
    double y1 = (nrows == 1 ? 0.82 : 0.86) - r * h, y0 = y1 - h + 0.10;
    orbit_panel(f, sel[k], x0, x1, y0, y1);
  }
  tpjb__rp_page_note(0.02, 0.62,
            "x horizontal, y up, µm; dot: position at t = 0 (unbalance phase reference); "
            "arrow: direction of travel; dashed: major axis; a, b: semi-axes");
  return tpjb__pic_end(&p, ctx);
}

