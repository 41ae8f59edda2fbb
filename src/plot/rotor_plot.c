/* tpjb io: plots of a rotor results folder (`tpjb rotor -o DIR`), drawn
 * from the folder's files (summary.json, rotor_nodes.csv, campbell.csv,
 * critical_map.csv, bearing_coefficients.csv, mode_shapes.csv,
 * unbalance_response.csv) with the picture machinery of plot.c
 * (plot_impl.h: PLplot's cairo driver, PNG and SVG, 900 x 600), so that
 * `tpjb rotor -o DIR --plots` and `tpjb plot DIR` give the same pictures:
 *
 *   plots/rotor_model      the rotor as modelled (sections, discs, added
 *                          masses, bearings, unbalance, nodes) and its
 *                          static deflection
 *   plots/campbell         damped natural frequencies against speed,
 *                          forward / backward / mixed whirl, the 1x and 2x
 *                          lines, the damped critical speeds (synchronous
 *                          crossings); log decrements against speed
 *   plots/critical_map     undamped critical speeds against the support
 *                          stiffness, with the bearings' K over speed
 *   plots/mode_shapes      the mode shapes at one speed, six per page
 *                          (mode_shapes_2, ... for modes 7-12, ...)
 *   plots/bode_nodeN       unbalance response at node N: amplitude and
 *                          phase against speed, the peaks with their
 *                          amplification factors and separation margins
 *   plots/orbit_nodeN      orbit ellipses at node N at the peak speeds and
 *                          the ends of the operating range
 *
 * docs/user/output.md describes them. Only what the folder holds is drawn
 * (an analysis that did not run has no file, hence no plot). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "plot_impl.h"

#ifdef TPJB_HAVE_PLPLOT
#include <plplot.h>
#endif

int tpjb_io_is_rotor_folder(const char *dir) {
  char path[1200];
  snprintf(path, sizeof path, "%s/rotor_nodes.csv", dir);
  if (access(path, F_OK) == 0) return 1;
  snprintf(path, sizeof path, "%s/summary.json", dir);
  json_t *j = json_load_file(path, 0, NULL);
  const char *kind = j ? tpjb__jstr(j, "kind") : NULL;
  int yes = kind && !strcmp(kind, "rotor");
  json_decref(j);
  return yes;
}

#ifndef TPJB_HAVE_PLPLOT

int tpjb_io_write_rotor_plots(const char *dir, unsigned formats,
                              tpjb_ctx *ctx) {
  (void)dir, (void)formats;
  return TPJB_ERROR(ctx, TPJB_ERR_IO,
                    "plots: this tpjb was built without PLplot (install "
                    "libplplot-dev and plplot-driver-cairo, then rebuild)");
}

#else

/* ---- a CSV file read back by column name ---------------------------------- */

/* The file's text with the cells NUL-terminated in place: cell[r * cols +
 * c], row 0 the header; line[r] the file line of row r (blank lines are
 * skipped). Quoted cells ("left") are unquoted. */
typedef struct {
  char path[1200];
  char *text;
  int rows, cols; /* rows: data rows, without the header */
  char **cell;
  int *line;
} csv_t;

static void csv_free(csv_t *t) {
  free(t->text);
  free(t->cell);
  free(t->line);
  t->text = NULL;
  t->cell = NULL;
  t->line = NULL;
  t->rows = t->cols = 0;
}

/* Split a line in place at the commas; returns the number of fields and
 * stores the first max of them. */
static int split_fields(char *p, char **f, int max) {
  int n = 0;
  for (;;) {
    char *start = p, *end;
    if (*p == '"') { /* quoted: "" is a quote inside */
      start = ++p;
      char *w = p;
      while (*p && !(*p == '"' && p[1] != '"')) {
        if (*p == '"') p++;
        *w++ = *p++;
      }
      end = w;
      if (*p == '"') p++;
      while (*p && *p != ',') p++;
    } else {
      while (*p && *p != ',') p++;
      end = p;
    }
    int more = *p == ',';
    *end = '\0';
    if (n < max) f[n] = start;
    n++;
    if (!more) return n;
    p++;
  }
}

static int csv_read(const char *dir, const char *name, csv_t *t,
                    tpjb_ctx *ctx) {
  memset(t, 0, sizeof *t);
  snprintf(t->path, sizeof t->path, "%s/%s", dir, name);
  size_t len;
  int st = tpjb__read_file(t->path, &t->text, &len, ctx);
  if (st) return st;
  int nl = 1;
  for (size_t k = 0; k < len; k++) nl += t->text[k] == '\n';
  /* the header: its field count */
  char *p = t->text, *e = strchr(p, '\n');
  if (!e && !*p) {
    csv_free(t);
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s:1: no header line", t->path);
  }
  size_t hl = e ? (size_t)(e - p) : strlen(p);
  int cols = 1;
  for (size_t k = 0; k < hl; k++) cols += p[k] == ',';
  t->cols = cols;
  t->cell = malloc(sizeof *t->cell * (size_t)nl * (size_t)cols);
  t->line = malloc(sizeof *t->line * (size_t)nl);
  if (!t->cell || !t->line) {
    csv_free(t);
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "%s: out of memory", t->path);
  }
  int row = 0, lineno = 0;
  while (p && *p) {
    lineno++;
    e = strchr(p, '\n');
    if (e) *e = '\0';
    size_t n = strlen(p);
    if (n && p[n - 1] == '\r') p[--n] = '\0';
    if (n) {
      int k = split_fields(p, t->cell + (size_t)row * cols, cols);
      if (k != cols) {
        int ln = lineno;
        csv_free(t);
        return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                          "%s:%d: %d fields, expected %d (as the header)",
                          t->path, ln, k, cols);
      }
      t->line[row++] = lineno;
    }
    p = e ? e + 1 : NULL;
  }
  if (row == 0) {
    csv_free(t);
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s:1: no header line", t->path);
  }
  t->rows = row - 1;
  return TPJB_SUCCESS;
}

static const char *csv_cell(const csv_t *t, int row, int col) {
  return t->cell[(size_t)(row + 1) * t->cols + col];
}

static int csv_col(const csv_t *t, const char *name) {
  for (int c = 0; c < t->cols; c++)
    if (!strcmp(t->cell[c], name)) return c;
  return -1;
}

/* The named columns as numbers: v[row * n + k] (malloc'd), an empty cell
 * (a non-finite value) NAN. A missing column or a cell that is not a
 * number is TPJB_ERR_INPUT with the file and line. */
static int csv_numbers(const csv_t *t, const char *const *names, int n,
                       double **v, tpjb_ctx *ctx) {
  *v = NULL;
  int idx[16];
  if (n > 16) return TPJB_ERROR(ctx, TPJB_ERR_INTERNAL, "csv: too many columns");
  for (int k = 0; k < n; k++)
    if ((idx[k] = csv_col(t, names[k])) < 0)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s:1: no column '%s'", t->path,
                        names[k]);
  double *a = malloc(sizeof *a * ((size_t)t->rows * n + 1));
  if (!a) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "%s: out of memory", t->path);
  for (int r = 0; r < t->rows; r++)
    for (int k = 0; k < n; k++) {
      const char *s = csv_cell(t, r, idx[k]);
      double x = NAN;
      if (*s) {
        char *end;
        errno = 0;
        x = strtod(s, &end);
        if (end == s || *end) {
          int ln = t->line[r + 1];
          free(a);
          return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                            "%s:%d: column %d (%s): expected a number, got '%s'",
                            t->path, ln, idx[k] + 1, names[k], s);
        }
        if (!isfinite(x)) x = NAN;
      }
      a[(size_t)r * n + k] = x;
    }
  *v = a;
  return TPJB_SUCCESS;
}

/* A whirl column: forward 1, backward -1, mixed or planar 0 (malloc'd). */
static int csv_whirl(const csv_t *t, const char *name, int **w,
                     tpjb_ctx *ctx) {
  *w = NULL;
  int c = csv_col(t, name);
  if (c < 0)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s:1: no column '%s'", t->path, name);
  int *a = malloc(sizeof *a * ((size_t)t->rows + 1));
  if (!a) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "%s: out of memory", t->path);
  for (int r = 0; r < t->rows; r++) {
    const char *s = csv_cell(t, r, c);
    if (!strcmp(s, "forward")) a[r] = 1;
    else if (!strcmp(s, "backward")) a[r] = -1;
    else if (!strcmp(s, "mixed") || !strcmp(s, "planar")) a[r] = 0;
    else {
      int ln = t->line[r + 1];
      free(a);
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "%s:%d: %s: expected forward, backward, mixed or planar, got '%s'",
                        t->path, ln, name, s);
    }
  }
  *w = a;
  return TPJB_SUCCESS;
}

/* ---- the folder read back ---------------------------------------------------- */

enum { NODE_N = 0, NODE_Z, NODE_D, NODE_XS, NODE_YS, NODE_COLS };
enum { CB_SPEED = 0, CB_MODE, CB_WD, CB_LD, CB_COLS };
enum { BC_SPEED = 0, BC_KXX, BC_KYY, BC_COLS };
enum { MS_SPEED = 0, MS_MODE, MS_NODE, MS_Z, MS_XR, MS_XI, MS_YR, MS_YI, MS_COLS };
enum {
  UR_SPEED = 0, UR_NODE, UR_Z, UR_AX, UR_PX, UR_AY, UR_PY, UR_MAJOR, UR_MINOR,
  UR_ANGLE, UR_COLS
};

typedef struct {
  char dir[1024];
  json_t *sum;
  const char *name; /* the case name (in sum) */
  double op[2];     /* operating range, rpm (NAN: none) */
  int spin;         /* +1 ccw, -1 cw */
  int nn;
  double *nodes; /* nn x NODE_COLS */
  int ncb;
  double *cb; /* ncb x CB_COLS */
  int *cbw;
  int nmap, map_modes;
  double *map; /* nmap x (1 + map_modes): k, critical speeds rpm */
  csv_t bct;   /* bearing_coefficients.csv (its names) */
  int nbc;
  double *bc;  /* nbc x BC_COLS */
  int nms;
  double *ms;  /* nms x MS_COLS */
  int nur;
  double *ur;  /* nur x UR_COLS */
  int *urw;
} rfolder;

static void rfolder_free(rfolder *f) {
  json_decref(f->sum);
  free(f->nodes);
  free(f->cb);
  free(f->cbw);
  free(f->map);
  csv_free(&f->bct);
  free(f->bc);
  free(f->ms);
  free(f->ur);
  free(f->urw);
  memset(f, 0, sizeof *f);
}

static int has_file(const char *dir, const char *name) {
  char path[1200];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  return access(path, F_OK) == 0;
}

/* DIR/NAME's named columns as numbers (csv_numbers) and, when whirl is
 * not NULL, its whirl column (csv_whirl); *rows its data rows. */
static int read_numbers(const char *dir, const char *name,
                        const char *const *h, int n, double **v, int **whirl,
                        int *rows, tpjb_ctx *ctx) {
  csv_t t;
  int st = csv_read(dir, name, &t, ctx);
  if (st) return st;
  st = csv_numbers(&t, h, n, v, ctx);
  if (!st && whirl) st = csv_whirl(&t, "whirl", whirl, ctx);
  *rows = t.rows;
  csv_free(&t);
  return st;
}

static int rfolder_read(const char *dir, rfolder *f, tpjb_ctx *ctx) {
  memset(f, 0, sizeof *f);
  if (strlen(dir) >= sizeof f->dir - 64)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s: folder name too long", dir);
  snprintf(f->dir, sizeof f->dir, "%s", dir);
  char path[1200];
  snprintf(path, sizeof path, "%s/summary.json", dir);
  if (!has_file(dir, "summary.json"))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s: not a results folder (no summary.json; write one "
                      "with tpjb rotor CASE -o %s)",
                      dir, dir);
  json_error_t je;
  f->sum = json_load_file(path, 0, &je);
  if (!f->sum || !json_is_object(f->sum)) {
    int st = TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s:%d:%d: %s", path,
                        f->sum ? 1 : (je.line > 0 ? je.line : 1),
                        f->sum ? 1 : (je.column > 0 ? je.column : 1),
                        f->sum ? "expected a JSON object" : je.text);
    rfolder_free(f);
    return st;
  }
  f->name = tpjb__jstr(f->sum, "case");
  if (!f->name) f->name = "";
  const char *rot = tpjb__jstr(f->sum, "rotor.rotation");
  f->spin = rot && !strcmp(rot, "cw") ? -1 : 1;
  f->op[0] = tpjb__jnum(f->sum, "operating_range_rpm.0");
  f->op[1] = tpjb__jnum(f->sum, "operating_range_rpm.1");
  if (!(f->op[1] > f->op[0])) f->op[0] = f->op[1] = NAN;
  csv_t t;
  int st;
  {
    static const char *const h[] = {"node", "z_m", "outer_diameter_m",
                                    "x_static_m", "y_static_m"};
    st = read_numbers(dir, "rotor_nodes.csv", h, NODE_COLS, &f->nodes, NULL,
                      &f->nn, ctx);
    if (st) goto fail;
    if (f->nn < 2) {
      st = TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s/rotor_nodes.csv: %d nodes, expected at least 2",
                      dir, f->nn);
      goto fail;
    }
  }
  if (has_file(dir, "campbell.csv")) {
    static const char *const h[] = {"speed_rpm", "mode", "damped_frequency_rpm", "log_dec"};
    st = read_numbers(dir, "campbell.csv", h, CB_COLS, &f->cb, &f->cbw, &f->ncb,
                      ctx);
    if (st) goto fail;
  }
  if (has_file(dir, "critical_map.csv")) {
    if ((st = csv_read(dir, "critical_map.csv", &t, ctx))) goto fail;
    const char *h[16];
    int n = 0;
    h[n++] = "stiffness_N_per_m";
    for (int c = 0; c < t.cols && n < 16; c++)
      if (!strncmp(t.cell[c], "mode", 4)) h[n++] = t.cell[c];
    st = csv_numbers(&t, h, n, &f->map, ctx);
    f->nmap = t.rows;
    f->map_modes = n - 1;
    csv_free(&t);
    if (st) goto fail;
  }
  if (has_file(dir, "bearing_coefficients.csv")) {
    static const char *const h[] = {"speed_rpm", "Kxx", "Kyy"};
    if ((st = csv_read(dir, "bearing_coefficients.csv", &f->bct, ctx))) goto fail;
    st = csv_numbers(&f->bct, h, BC_COLS, &f->bc, ctx);
    if (!st && csv_col(&f->bct, "bearing") < 0)
      st = TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s:1: no column 'bearing'", f->bct.path);
    f->nbc = f->bct.rows;
    if (st) goto fail;
  }
  if (has_file(dir, "mode_shapes.csv")) {
    static const char *const h[] = {"speed_rpm", "mode", "node", "z_m",
                                    "x_re",      "x_im", "y_re", "y_im"};
    st = read_numbers(dir, "mode_shapes.csv", h, MS_COLS, &f->ms, NULL, &f->nms,
                      ctx);
    if (st) goto fail;
  }
  if (has_file(dir, "unbalance_response.csv")) {
    static const char *const h[] = {"speed_rpm", "node", "z_m", "amp_x_m",
                                    "phase_x_deg", "amp_y_m", "phase_y_deg",
                                    "major_m", "minor_m", "angle_deg"};
    st = read_numbers(dir, "unbalance_response.csv", h, UR_COLS, &f->ur, &f->urw,
                      &f->nur, ctx);
    if (st) goto fail;
  }
  return TPJB_SUCCESS;
fail:
  rfolder_free(f);
  return st;
}

#define NODE(f, i, c) ((f)->nodes[(size_t)(i) * NODE_COLS + (c)])
#define CB(f, i, c) ((f)->cb[(size_t)(i) * CB_COLS + (c)])
#define BC(f, i, c) ((f)->bc[(size_t)(i) * BC_COLS + (c)])
#define MS(f, i, c) ((f)->ms[(size_t)(i) * MS_COLS + (c)])
#define UR(f, i, c) ((f)->ur[(size_t)(i) * UR_COLS + (c)])
#define MAP(f, i, c) ((f)->map[(size_t)(i) * (1 + (f)->map_modes) + (c)])

static int same_speed(double a, double b) {
  return fabs(a - b) <= 1e-9 * fmax(1.0, fabs(a));
}

/* ---- drawing helpers ------------------------------------------------------- */

/* A picture (plot_impl.h) with plain tick labels up to six digits (no
 * "x10^4" scale factor above the axis). */
static int pic_open(tpjb__pic *p, const char *dir, const char *name,
                    const char *ext, tpjb_ctx *ctx) {
  int st = tpjb__pic_begin(p, dir, name, ext, ctx);
  if (st) return st;
  plsxax(6, 0);
  plsyax(6, 0);
  return TPJB_SUCCESS;
}

/* Colour indices of map 0 (plot.c): 1 black, 2 blue, 3 orange, 4 green,
 * 5 red, 9 grey; 15 is redefined for translucent fills. */
enum { C_BLACK = 1, C_BLUE = 2, C_ORANGE = 3, C_GREEN = 4, C_RED = 5,
       C_PURPLE = 6, C_BROWN = 7, C_GREY = 9, C_FILL = 15 };

static int whirl_colour(int w) { return w > 0 ? C_BLUE : w < 0 ? C_RED : C_GREEN; }
static const char *whirl_glyph(int w) { return w > 0 ? "●" : w < 0 ? "▲" : "◆"; }
static const char *whirl_word(int w) {
  return w > 0 ? "forward" : w < 0 ? "backward" : "mixed or planar";
}

static void fill_rgba(int n, const PLFLT *x, const PLFLT *y, int r, int g,
                      int b, double a) {
  plscol0a(C_FILL, r, g, b, a);
  plcol0(C_FILL);
  plpsty(0);
  plfill(n, x, y);
  plcol0(C_BLACK);
}

static void fill_box(double x0, double x1, double y0, double y1, int r, int g,
                     int b, double a) {
  PLFLT x[4] = {x0, x1, x1, x0}, y[4] = {y0, y0, y1, y1};
  fill_rgba(4, x, y, r, g, b, a);
}

static void seg(double x0, double y0, double x1, double y1) {
  PLFLT x[2] = {x0, x1}, y[2] = {y0, y1};
  plline(2, x, y);
}

static void box_outline(double x0, double x1, double y0, double y1) {
  PLFLT x[5] = {x0, x1, x1, x0, x0}, y[5] = {y0, y0, y1, y1, y0};
  plline(5, x, y);
}

/* A glyph (a UTF-8 string) at (x, y), char height scale h. */
static void glyph(double x, double y, const char *g, double h) {
  PLFLT px = x, py = y, def, cur;
  plgchr(&def, &cur);
  plschr(0, h);
  plstring(1, &px, &py, g);
  plschr(0, cur / def);
}

/* A legend line at (x, y) of the current window: a line sample (style,
 * colour, width) and/or a glyph, then the text. */
static void legend_item(double x, double y, double w, int colour, int style,
                        double width, const char *symbol, const char *text) {
  plcol0(colour);
  if (style > 0) {
    pllsty(style);
    plwidth(width);
    seg(x, y, x + w, y);
    plwidth(1.0);
    pllsty(1);
  }
  if (symbol) glyph(x + 0.5 * w, y, symbol, 0.8);
  plcol0(C_BLACK);
  plptex(x + 1.25 * w, y, 1, 0, 0, text);
}

static void page_title(const char *what, const char *name) {
  char t[320];
  snprintf(t, sizeof t, "%s - %s", what, name);
  plvpor(0, 1, 0, 1);
  plwind(0, 1, 0, 1);
  plcol0(C_BLACK);
  plschr(0, strlen(t) > 72 ? 0.85 : 1.0);
  plptex(0.5, 0.965, 1, 0, 0.5, t);
  plschr(0, 0.9);
}

/* A centred note across the bottom of the page at height y (page
 * coordinates), characters scaled by size. */
static void page_note(double y, double size, const char *text) {
  plvpor(0, 1, 0, 1);
  plwind(0, 1, 0, 1);
  plschr(0, size);
  plcol0(C_BLACK);
  plptex(0.5, y, 1, 0, 0.5, text);
  plschr(0, 0.9);
}

/* Out of memory while drawing: free the buffers, drop the picture. */
static int pic_nomem(tpjb__pic *p, void *a, void *b, tpjb_ctx *ctx) {
  free(a);
  free(b);
  plend();
  unlink(p->tmp);
  return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "plots: out of memory");
}

/* The finite range of column c of a row-major table (rows x stride). */
static void col_range(const double *v, int rows, int stride, int c,
                      double *lo, double *hi) {
  *lo = INFINITY;
  *hi = -INFINITY;
  for (int i = 0; i < rows; i++) {
    double x = v[(size_t)i * stride + c];
    if (isfinite(x)) {
      if (x < *lo) *lo = x;
      if (x > *hi) *hi = x;
    }
  }
  if (!(*lo <= *hi)) *lo = 0, *hi = 1;
  if (*hi <= *lo) {
    double d = fmax(fabs(*lo) * 0.05, 1e-12);
    *lo -= d;
    *hi += d;
  }
}

/* ---- the rotor's geometry (summary.json, else rotor_nodes.csv) ------------- */

typedef struct {
  double a, b, Do, Di; /* m */
} shaft_seg;

typedef struct {
  double at;      /* its node (m) */
  double z, r, w; /* centre, equivalent radius and thickness (m) */
  int point;      /* a point mass (Ip = 0): drawn as a dot */
} disc_draw;

/* Shaft segments (sections, or elements from the nodes' diameters:
 * rotor_nodes.csv gives a node the diameter of the section on its left,
 * so an element takes its right node's). Returns the count (malloc'd). */
static int shaft_segments(const rfolder *f, shaft_seg **out) {
  const json_t *secs = tpjb__jget(f->sum, "rotor.sections");
  int n = json_is_array(secs) ? (int)json_array_size(secs) : 0;
  shaft_seg *s = malloc(sizeof *s * (size_t)(n > f->nn ? n : f->nn));
  *out = s;
  if (!s) return 0;
  int m = 0;
  for (int k = 0; k < n; k++) {
    const json_t *q = json_array_get(secs, k);
    shaft_seg g = {tpjb__jnum(q, "from_m"), tpjb__jnum(q, "to_m"),
                   tpjb__jnum(q, "outer_diameter_m"), tpjb__jnum(q, "inner_diameter_m")};
    if (isfinite(g.a) && isfinite(g.b) && isfinite(g.Do) && g.b > g.a) {
      if (!isfinite(g.Di)) g.Di = 0;
      s[m++] = g;
    }
  }
  if (m) return m;
  for (int i = 0; i + 1 < f->nn; i++) {
    shaft_seg g = {NODE(f, i, NODE_Z), NODE(f, i + 1, NODE_Z), NODE(f, i + 1, NODE_D), 0};
    if (isfinite(g.a) && isfinite(g.b) && isfinite(g.Do) && g.b > g.a) s[m++] = g;
  }
  return m;
}

static double radius_at(const shaft_seg *s, int n, double z) {
  double r = 0;
  for (int k = 0; k < n; k++)
    if (z >= s[k].a - 1e-12 && z <= s[k].b + 1e-12) r = fmax(r, 0.5 * s[k].Do);
  return r;
}

/* Discs as equivalent solid discs: r from Ip = m r^2 / 2, the thickness
 * from Id = m (3 r^2 + t^2) / 12 (at least 1 % of the rotor length). */
static int discs_of(const rfolder *f, double length, disc_draw *d, int max) {
  const json_t *a = tpjb__jget(f->sum, "rotor.discs");
  int n = 0;
  for (size_t k = 0; json_is_array(a) && k < json_array_size(a) && n < max; k++) {
    const json_t *q = json_array_get(a, k);
    double z = tpjb__jnum(q, "z_m"), m = tpjb__jnum(q, "mass_kg");
    double Ip = tpjb__jnum(q, "Ip_kg_m2"), Id = tpjb__jnum(q, "Id_kg_m2");
    double off = tpjb__jnum(q, "offset_m");
    if (!isfinite(z)) continue;
    disc_draw g = {z, z + (isfinite(off) ? off : 0), 0, 0.01 * length, 1};
    if (m > 0 && Ip > 0) {
      g.r = sqrt(2 * Ip / m);
      double t2 = isfinite(Id) ? 12 * Id / m - 3 * g.r * g.r : 0;
      g.w = fmax(t2 > 0 ? sqrt(t2) : 0, 0.01 * length);
      g.point = 0;
    }
    d[n++] = g;
  }
  return n;
}

/* Bearings: z and name from summary.json. */
static int bearings_of(const rfolder *f, double *z, const char **name, int max) {
  const json_t *a = tpjb__jget(f->sum, "rotor.bearings");
  int n = 0;
  for (size_t k = 0; json_is_array(a) && k < json_array_size(a) && n < max; k++) {
    const json_t *q = json_array_get(a, k);
    double zz = tpjb__jnum(q, "z_m");
    if (!isfinite(zz)) continue;
    z[n] = zz;
    name[n] = tpjb__jstr(q, "name");
    if (!name[n]) name[n] = "";
    n++;
  }
  return n;
}

static double rotor_length(const rfolder *f) {
  double L = tpjb__jnum(f->sum, "rotor.length_m");
  if (!(L > 0)) L = NODE(f, f->nn - 1, NODE_Z) - NODE(f, 0, NODE_Z);
  return L > 0 ? L : 1.0;
}

/* The z range of a picture of the rotor: the nodes and the discs (an
 * overhung disc sits beyond the shaft end), with a margin. */
static void z_extent(const rfolder *f, double *za, double *zb) {
  double L = rotor_length(f), z0 = NODE(f, 0, NODE_Z), z1 = NODE(f, f->nn - 1, NODE_Z);
  disc_draw d[64];
  int nd = discs_of(f, L, d, 64);
  for (int k = 0; k < nd; k++) {
    z0 = fmin(z0, d[k].z - 0.5 * d[k].w);
    z1 = fmax(z1, d[k].z + 0.5 * d[k].w);
  }
  *za = z0 - 0.04 * L;
  *zb = z1 + 0.04 * L;
}

/* The rotor outline in the current window, radii scaled by `scale` (world
 * units per metre) about y = 0: shaft walls, added masses, discs, and the
 * bearings as triangles under the shaft. `light` draws it pale (behind a
 * mode shape). */
static void draw_outline(const rfolder *f, double scale, int light,
                         double tri_h) {
  shaft_seg *s;
  int ns = shaft_segments(f, &s);
  double L = rotor_length(f);
  double alpha = light ? 0.35 : 1.0;
  const json_t *am = tpjb__jget(f->sum, "rotor.added_masses");
  for (size_t k = 0; json_is_array(am) && k < json_array_size(am); k++) {
    const json_t *q = json_array_get(am, k);
    double a = tpjb__jnum(q, "from_m"), b = tpjb__jnum(q, "to_m");
    double ro = 0.5 * tpjb__jnum(q, "outer_diameter_m");
    if (!(b > a) || !(ro > 0)) continue;
    fill_box(a, b, -ro * scale, ro * scale, 244, 196, 140, alpha);
    if (!light) {
      plcol0(C_BROWN);
      box_outline(a, b, -ro * scale, ro * scale);
    }
  }
  for (int k = 0; k < ns; k++) {
    double ro = 0.5 * s[k].Do * scale, ri = 0.5 * s[k].Di * scale;
    fill_box(s[k].a, s[k].b, ri, ro, 160, 172, 184, alpha);
    fill_box(s[k].a, s[k].b, -ro, -ri, 160, 172, 184, alpha);
    plcol0(light ? C_GREY : C_BLACK);
    box_outline(s[k].a, s[k].b, -ro, ro);
    if (ri > 0) box_outline(s[k].a, s[k].b, -ri, ri);
  }
  disc_draw d[64];
  int nd = discs_of(f, L, d, 64);
  for (int k = 0; k < nd; k++) {
    if (fabs(d[k].z - d[k].at) > 0.5 * d[k].w) { /* an offset disc: its rigid link */
      double h = 0.3 * radius_at(s, ns, d[k].at) * scale;
      fill_box(fmin(d[k].z, d[k].at), fmax(d[k].z, d[k].at), -h, h, 90, 90, 90, light ? 0.35 : 0.9);
    }
    if (d[k].point) {
      PLFLT x = d[k].z, y = 0;
      plcol0(C_PURPLE);
      plssym(0, 1.6);
      plpoin(1, &x, &y, 17);
      plssym(0, 1.0);
      continue;
    }
    double x0 = d[k].z - 0.5 * d[k].w, x1 = d[k].z + 0.5 * d[k].w;
    fill_box(x0, x1, -d[k].r * scale, d[k].r * scale, 90, 110, 170, light ? 0.35 : 0.9);
    plcol0(light ? C_GREY : C_BLACK);
    box_outline(x0, x1, -d[k].r * scale, d[k].r * scale);
  }
  double bz[16];
  const char *bn[16];
  int nb = bearings_of(f, bz, bn, 16);
  for (int k = 0; k < nb; k++) {
    double r = radius_at(s, ns, bz[k]) * scale, w = 0.012 * L;
    PLFLT x[3] = {bz[k], bz[k] - w, bz[k] + w}, y[3] = {-r, -r - tri_h, -r - tri_h};
    fill_rgba(3, x, y, 40, 40, 40, light ? 0.6 : 1.0);
  }
  free(s);
  plcol0(C_BLACK);
}

/* ---- rotor_model ------------------------------------------------------------ */

static int draw_model(const rfolder *f, const char *ext, tpjb_ctx *ctx) {
  tpjb__pic p;
  int st = pic_open(&p, f->dir, "rotor_model", ext, ctx);
  if (st) return st;
  pladv(0);
  page_title("Rotor model and static deflection", f->name);
  shaft_seg *s;
  int ns = shaft_segments(f, &s);
  double L = rotor_length(f), xa, xb;
  z_extent(f, &xa, &xb);
  double rmax = 0;
  for (int k = 0; k < ns; k++) rmax = fmax(rmax, 0.5 * s[k].Do);
  disc_draw d[64];
  int nd = discs_of(f, L, d, 64);
  for (int k = 0; k < nd; k++) rmax = fmax(rmax, d[k].r);
  if (!(rmax > 0)) rmax = 0.01 * L;
  double ymax = 1.55 * rmax * 1e3;
  /* the model: radii in mm */
  plvpor(0.09, 0.78, 0.47, 0.90);
  plwind(xa, xb, -ymax, ymax);
  plcol0(C_BLACK);
  plbox("bcst", 0, 0, "bcnstv", 0, 0);
  plmtex("l", 4.5, 0.5, 0.5, "radius (mm)");
  pllsty(3);
  plcol0(C_GREY);
  seg(xa, 0, xb, 0);
  pllsty(1);
  draw_outline(f, 1e3, 0, 0.22 * ymax);
  /* nodes: ticks on the axis, numbers along the top */
  plschr(0, 0.55);
  double zlab = -INFINITY;
  for (int i = 0; i < f->nn; i++) {
    double z = NODE(f, i, NODE_Z);
    plcol0(C_BLACK);
    seg(z, -0.04 * ymax, z, 0.04 * ymax);
    /* numbers at least 2.5 % of the width apart (and the last node) */
    int last = i == f->nn - 1;
    double sp = 0.025 * (xb - xa);
    if (last || (z - zlab >= sp && NODE(f, f->nn - 1, NODE_Z) - z >= sp)) {
      zlab = z;
      char lab[16];
      snprintf(lab, sizeof lab, "%d", (int)NODE(f, i, NODE_N));
      plptex(z, 0.90 * ymax, 1, 0, 0.5, lab);
    }
  }
  plschr(0, 0.7);
  double bz[16];
  const char *bn[16];
  int nb = bearings_of(f, bz, bn, 16);
  for (int k = 0; k < nb; k++)
    plptex(bz[k], -radius_at(s, ns, bz[k]) * 1e3 - 0.36 * ymax, 1, 0, 0.5, bn[k]);
  const json_t *ub = tpjb__jget(f->sum, "rotor.unbalance");
  for (size_t k = 0; json_is_array(ub) && k < json_array_size(ub); k++) {
    const json_t *q = json_array_get(ub, k);
    double z = tpjb__jnum(q, "z_m"), u = tpjb__jnum(q, "amount_kg_m");
    if (!isfinite(z)) continue;
    double r = radius_at(s, ns, z) * 1e3;
    for (int j = 0; j < nd; j++)
      if (fabs(d[j].z - z) <= 0.5 * d[j].w + 1e-9) r = fmax(r, d[j].r * 1e3);
    PLFLT x[3] = {z, z - 0.01 * L, z + 0.01 * L};
    PLFLT y[3] = {r + 0.02 * ymax, r + 0.14 * ymax, r + 0.14 * ymax};
    fill_rgba(3, x, y, 214, 39, 40, 1.0);
    char lab[64];
    snprintf(lab, sizeof lab, "unbalance %.3g kg m", isfinite(u) ? u : 0.0);
    plcol0(C_RED);
    double just = z - xa < 0.15 * (xb - xa) ? 0.0 : xb - z < 0.15 * (xb - xa) ? 1.0 : 0.5;
    plptex(z, r + 0.19 * ymax, 1, 0, just, lab);
  }
  plschr(0, 0.9);
  /* legend */
  plvpor(0.80, 0.99, 0.47, 0.90);
  plwind(0, 1, 0, 1);
  plschr(0, 0.7);
  double ly = 0.93;
  fill_box(0.02, 0.14, ly - 0.03, ly + 0.03, 160, 172, 184, 1.0);
  plptex(0.18, ly, 1, 0, 0, "shaft section");
  int any_point = 0, any_disc = 0;
  for (int k = 0; k < nd; k++) any_point |= d[k].point, any_disc |= !d[k].point;
  if (any_disc) {
    ly -= 0.12;
    fill_box(0.02, 0.14, ly - 0.03, ly + 0.03, 90, 110, 170, 0.9);
    plptex(0.18, ly, 1, 0, 0, "disc (equivalent)");
  }
  if (any_point) {
    ly -= 0.12;
    plcol0(C_PURPLE);
    glyph(0.08, ly, "●", 0.9);
    plcol0(C_BLACK);
    plptex(0.18, ly, 1, 0, 0, "point mass");
  }
  const json_t *am = tpjb__jget(f->sum, "rotor.added_masses");
  if (json_is_array(am) && json_array_size(am) > 0) {
    ly -= 0.12;
    fill_box(0.02, 0.14, ly - 0.03, ly + 0.03, 244, 196, 140, 1.0);
    plptex(0.18, ly, 1, 0, 0, "added mass");
  }
  if (nb) {
    ly -= 0.12;
    PLFLT x[3] = {0.08, 0.03, 0.13}, y[3] = {ly + 0.03, ly - 0.03, ly - 0.03};
    fill_rgba(3, x, y, 40, 40, 40, 1.0);
    plptex(0.18, ly, 1, 0, 0, "bearing");
  }
  if (json_is_array(ub) && json_array_size(ub) > 0) {
    ly -= 0.12;
    PLFLT ux[3] = {0.08, 0.03, 0.13}, uy[3] = {ly - 0.03, ly + 0.03, ly + 0.03};
    fill_rgba(3, ux, uy, 214, 39, 40, 1.0);
    plptex(0.18, ly, 1, 0, 0, "unbalance");
  }
  char info[96];
  snprintf(info, sizeof info, "%.1f kg, %.3f m", tpjb__jnum(f->sum, "rotor.mass_kg"), L);
  plptex(0.02, ly - 0.16, 1, 0, 0, info);
  snprintf(info, sizeof info, "%d nodes (on top)", f->nn);
  plptex(0.02, ly - 0.24, 1, 0, 0, info);
  plschr(0, 0.9);
  /* static deflection, um (mm from 1 mm on) */
  int have_static = json_is_object(tpjb__jget(f->sum, "static"));
  plvpor(0.09, 0.78, 0.10, 0.38);
  double big = 0;
  for (int i = 0; i < f->nn; i++)
    for (int c = NODE_XS; c <= NODE_YS; c++)
      if (isfinite(NODE(f, i, c))) big = fmax(big, fabs(NODE(f, i, c)));
  const double us = big >= 1e-3 ? 1e3 : 1e6;
  double lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < f->nn; i++)
    for (int c = NODE_XS; c <= NODE_YS; c++) {
      double v = NODE(f, i, c) * us;
      if (isfinite(v)) lo = fmin(lo, v), hi = fmax(hi, v);
    }
  if (!(lo <= hi)) lo = -1, hi = 1;
  lo = fmin(lo, 0);
  hi = fmax(hi, 0);
  if (hi - lo <= 1e-12) lo -= 1, hi += 1;
  tpjb__plot_pad_range(&lo, &hi, 0.08);
  plwind(xa, xb, lo, hi);
  plcol0(C_BLACK);
  plbox("bcnst", 0, 0, "bcnstv", 0, 0);
  plmtex("b", 3.0, 0.5, 0.5, "z (m)");
  plmtex("l", 4.5, 0.5, 0.5, us == 1e3 ? "deflection (mm)" : "deflection (µm)");
  for (int k = 0; k < nb; k++) {
    plcol0(C_GREY);
    pllsty(3);
    seg(bz[k], lo, bz[k], hi);
    pllsty(1);
  }
  plcol0(C_GREY);
  seg(xa, 0, xb, 0);
  if (have_static) {
    PLFLT *x = malloc(sizeof *x * f->nn), *y = malloc(sizeof *y * f->nn);
    if (x && y) {
      for (int c = NODE_YS; c >= NODE_XS; c--) {
        int m = 0;
        for (int i = 0; i < f->nn; i++)
          if (isfinite(NODE(f, i, c))) x[m] = NODE(f, i, NODE_Z), y[m++] = NODE(f, i, c) * us;
        plcol0(c == NODE_YS ? C_BLUE : C_ORANGE);
        plwidth(2.0);
        plline(m, x, y);
        plpoin(m, x, y, 17);
        plwidth(1.0);
      }
    }
    free(x);
    free(y);
    char t[96];
    snprintf(t, sizeof t, "static deflection at %.0f rpm",
             tpjb__jnum(f->sum, "static.speed_rpm"));
    plcol0(C_BLACK);
    plmtex("t", 1.0, 0.0, 0.0, t);
    plvpor(0.80, 0.99, 0.10, 0.38);
    plwind(0, 1, 0, 1);
    plschr(0, 0.7);
    legend_item(0.02, 0.80, 0.14, C_BLUE, 1, 2.0, "●", "y (vertical)");
    legend_item(0.02, 0.64, 0.14, C_ORANGE, 1, 2.0, "●", "x (horizontal)");
    legend_item(0.02, 0.48, 0.14, C_GREY, 3, 1.0, NULL, "bearings");
    plschr(0, 0.9);
  } else {
    plcol0(C_BLACK);
    plptex(0.5 * (xa + xb), 0.5 * (lo + hi), 1, 0, 0.5,
           "no static solution in this folder (analysis.run without static)");
  }
  free(s);
  return tpjb__pic_end(&p, ctx);
}

/* ---- campbell --------------------------------------------------------------- */

/* Rows of campbell.csv (or mode_shapes.csv) come in blocks of one speed:
 * first row and count of each block; returns the number of blocks. */
static int speed_blocks(const double *v, int rows, int stride, int *first,
                        int *count) {
  int nb = 0;
  for (int i = 0; i < rows; i++) {
    if (nb == 0 || !same_speed(v[(size_t)i * stride], v[(size_t)first[nb - 1] * stride])) {
      first[nb] = i;
      count[nb] = 0;
      nb++;
    }
    count[nb - 1]++;
  }
  return nb;
}

/* The rows of block b of whirl w, by damped frequency: returns the count. */
static int block_whirl(const rfolder *f, int first, int count, int w, int *idx) {
  int m = 0;
  for (int i = first; i < first + count; i++) {
    if (f->cbw[i] != w || !isfinite(CB(f, i, CB_WD))) continue;
    int j = m++;
    while (j > 0 && CB(f, idx[j - 1], CB_WD) > CB(f, i, CB_WD)) {
      idx[j] = idx[j - 1];
      j--;
    }
    idx[j] = i;
  }
  return m;
}

/* Mode lines of one panel: the j-th lowest mode of each whirl joined from
 * speed to speed; symbols by whirl. col: CB_WD or CB_LD. */
static void campbell_curves(const rfolder *f, const int *first, const int *count,
                            int nb, int col, int *ia, int *ib) {
  for (int w = 1; w >= -1; w--) {
    plcol0(whirl_colour(w));
    for (int b = 0; b + 1 < nb; b++) {
      int na = block_whirl(f, first[b], count[b], w, ia);
      int nbb = block_whirl(f, first[b + 1], count[b + 1], w, ib);
      for (int j = 0; j < na && j < nbb; j++) {
        double y0 = CB(f, ia[j], col), y1 = CB(f, ib[j], col);
        if (isfinite(y0) && isfinite(y1))
          seg(CB(f, ia[j], CB_SPEED), y0, CB(f, ib[j], CB_SPEED), y1);
      }
    }
  }
  for (int i = 0; i < f->ncb; i++) {
    PLFLT x = CB(f, i, CB_SPEED), y = CB(f, i, col);
    if (!isfinite(x) || !isfinite(y)) continue;
    plcol0(whirl_colour(f->cbw[i]));
    glyph(x, y, whirl_glyph(f->cbw[i]), 0.55);
  }
  plcol0(C_BLACK);
}

static void op_band(const rfolder *f, double lo, double hi) {
  if (isfinite(f->op[0])) fill_box(f->op[0], f->op[1], lo, hi, 120, 170, 220, 0.18);
}

static int draw_campbell(const rfolder *f, const char *ext, tpjb_ctx *ctx) {
  int *first = malloc(sizeof(int) * (size_t)(f->ncb + 1) * 4);
  if (!first) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "plots: out of memory");
  int *count = first + f->ncb + 1, *ia = count + f->ncb + 1, *ib = ia + f->ncb + 1;
  int nb = speed_blocks(f->cb, f->ncb, CB_COLS, first, count);
  tpjb__pic p;
  int st = pic_open(&p, f->dir, "campbell", ext, ctx);
  if (st) {
    free(first);
    return st;
  }
  pladv(0);
  page_title("Campbell diagram", f->name);
  double xa, xb, ylo, yhi;
  col_range(f->cb, f->ncb, CB_COLS, CB_SPEED, &xa, &xb);
  col_range(f->cb, f->ncb, CB_COLS, CB_WD, &ylo, &yhi);
  double ya = 0, yb = 1.08 * fmax(yhi, 1e-9);
  double xpad = 0.02 * (xb - xa);
  xa -= xpad;
  xb += xpad;
  int mixed = 0;
  for (int i = 0; i < f->ncb; i++) mixed |= f->cbw[i] == 0;
  /* frequencies */
  plvpor(0.09, 0.73, 0.42, 0.91);
  plwind(xa, xb, ya, yb);
  op_band(f, ya, yb);
  plcol0(C_BLACK);
  plbox("bcst", 0, 0, "bnstv", 0, 0);
  plmtex("l", 5.2, 0.5, 0.5, "damped natural frequency (rpm)");
  for (int k = 1; k <= 2; k++) { /* the 1x and 2x lines */
    plcol0(C_BLACK);
    pllsty(k == 1 ? 1 : 2);
    plwidth(k == 1 ? 1.5 : 1.0);
    seg(fmax(xa, 0), k * fmax(xa, 0), xb, k * xb);
    plwidth(1.0);
    pllsty(1);
    double xe = fmin(xb, yb / k) * (k == 1 ? 0.93 : 0.85);
    char lab[8];
    snprintf(lab, sizeof lab, "%dx", k);
    if (xe > xa) plptex(xe, k * xe, 1, k, 1.0, lab);
  }
  campbell_curves(f, first, count, nb, CB_WD, ia, ib);
  /* damped critical speeds: the synchronous crossings */
  const json_t *cx = tpjb__jget(f->sum, "synchronous_crossings");
  plschr(0, 0.7);
  for (size_t k = 0; json_is_array(cx) && k < json_array_size(cx); k++) {
    const json_t *q = json_array_get(cx, k);
    double s = tpjb__jnum(q, "speed_rpm");
    const char *w = tpjb__jstr(q, "whirl");
    if (!isfinite(s)) continue;
    plcol0(C_BLACK);
    glyph(s, s, "◯", 1.1);
    if (w && strcmp(w, "backward")) {
      char lab[32];
      snprintf(lab, sizeof lab, "%.0f rpm", s);
      plptex(s + 0.02 * (xb - xa), s - 0.06 * (yb - ya), 1, 0, 0, lab);
    }
  }
  plschr(0, 0.9);
  /* the same scale in Hz on the right */
  plwind(xa, xb, ya / 60, yb / 60);
  plcol0(C_BLACK);
  plbox("", 0, 0, "cmstv", 0, 0);
  plmtex("r", 4.0, 0.5, 0.5, "Hz");
  /* log decrements */
  double la, lb;
  col_range(f->cb, f->ncb, CB_COLS, CB_LD, &la, &lb);
  la = fmin(la, 0);
  lb = fmax(lb, 0.12);
  tpjb__plot_pad_range(&la, &lb, 0.08);
  plvpor(0.09, 0.73, 0.10, 0.38);
  plwind(xa, xb, la, lb);
  op_band(f, la, lb);
  fill_box(xa, xb, la, 0, 214, 39, 40, 0.10);
  plcol0(C_BLACK);
  plbox("bcnst", 0, 0, "bcnstv", 0, 0);
  plmtex("b", 3.0, 0.5, 0.5, "rotor speed (rpm)");
  plmtex("l", 5.2, 0.5, 0.5, "log decrement");
  plwidth(1.5);
  seg(xa, 0, xb, 0);
  plwidth(1.0);
  pllsty(2);
  plcol0(C_GREY);
  seg(xa, 0.1, xb, 0.1);
  pllsty(1);
  campbell_curves(f, first, count, nb, CB_LD, ia, ib);
  plschr(0, 0.65);
  plcol0(C_BLACK);
  plptex(xb - 0.01 * (xb - xa), 0.1 + 0.03 * (lb - la), 1, 0, 1.0, "#gd = 0.1");
  if (la < 0) plptex(xa + 0.01 * (xb - xa), 0.5 * la, 1, 0, 0, "unstable (#gd < 0)");
  plschr(0, 0.9);
  /* legend */
  plvpor(0.81, 0.995, 0.10, 0.91);
  plwind(0, 1, 0, 1);
  plschr(0, 0.68);
  double y = 0.96, dy = 0.055;
  legend_item(0.02, y, 0.14, C_BLUE, 1, 1.0, "●", "forward");
  legend_item(0.02, y -= dy, 0.14, C_RED, 1, 1.0, "▲", "backward");
  if (mixed) legend_item(0.02, y -= dy, 0.14, C_GREEN, 1, 1.0, "◆", "mixed/planar");
  legend_item(0.02, y -= dy, 0.14, C_BLACK, 1, 1.5, NULL, "1x");
  legend_item(0.02, y -= dy, 0.14, C_BLACK, 2, 1.0, NULL, "2x");
  legend_item(0.02, y -= dy, 0.14, C_BLACK, 0, 1.0, "◯", "damped critical");
  plptex(0.18, (y -= 0.8 * dy), 1, 0, 0, "speed (1x crossing)");
  if (isfinite(f->op[0])) {
    y -= dy;
    fill_box(0.02, 0.16, y - 0.015, y + 0.015, 120, 170, 220, 0.35);
    plptex(0.18, y, 1, 0, 0, "operating range");
  }
  const char *bf = tpjb__jstr(f->sum, "bearing_frequency");
  if (bf) {
    char t[64];
    snprintf(t, sizeof t, "%s", !strcmp(bf, "mode") ? "at each mode's frequency" : "at 1x (synchronous)");
    plptex(0.02, (y -= 1.4 * dy), 1, 0, 0, "bearing coefficients");
    plptex(0.02, (y -= 0.8 * dy), 1, 0, 0, t);
  }
  plschr(0, 0.9);
  free(first);
  return tpjb__pic_end(&p, ctx);
}

/* ---- critical_map ----------------------------------------------------------- */

static int draw_critical_map(const rfolder *f, const char *ext, tpjb_ctx *ctx) {
  tpjb__pic p;
  int st = pic_open(&p, f->dir, "critical_map", ext, ctx);
  if (st) return st;
  pladv(0);
  page_title("Undamped critical speed map (forward synchronous whirl)", f->name);
  double ka = INFINITY, kb = -INFINITY, ya = 0, yb = 0;
  for (int i = 0; i < f->nmap; i++) {
    double k = MAP(f, i, 0);
    if (k > 0) ka = fmin(ka, log10(k)), kb = fmax(kb, log10(k));
    for (int m = 1; m <= f->map_modes; m++)
      if (isfinite(MAP(f, i, m))) yb = fmax(yb, MAP(f, i, m));
  }
  if (!(ka < kb)) ka = 5, kb = 9;
  if (!(yb > 0)) yb = 1;
  yb *= 1.08;
  plvpor(0.10, 0.76, 0.11, 0.90);
  plwind(ka, kb, ya, yb);
  if (isfinite(f->op[0])) fill_box(ka, kb, f->op[0], f->op[1], 120, 170, 220, 0.18);
  plcol0(C_BLACK);
  plbox("bcnstl", 0, 0, "bcnstv", 0, 0);
  pllab("support stiffness (N/m)", "critical speed (rpm)", "");
  PLFLT *x = malloc(sizeof *x * (size_t)(f->nmap + f->nbc + 1));
  PLFLT *y = malloc(sizeof *y * (size_t)(f->nmap + f->nbc + 1));
  if (!x || !y) return pic_nomem(&p, x, y, ctx);
  for (int m = 1; m <= f->map_modes; m++) {
    int n = 0;
    for (int i = 0; i < f->nmap; i++)
      if (MAP(f, i, 0) > 0 && isfinite(MAP(f, i, m)))
        x[n] = log10(MAP(f, i, 0)), y[n++] = MAP(f, i, m);
    plcol0(2 + (m - 1) % 13);
    plwidth(2.0);
    plline(n, x, y);
    plwidth(1.0);
    plpoin(n, x, y, 17);
  }
  /* the bearings' direct stiffness over speed: where it crosses a mode's
   * line is (near) that mode's critical speed on those bearings */
  const char *names[16];
  int nnames = 0;
  int cb = csv_col(&f->bct, "bearing");
  for (int i = 0; cb >= 0 && i < f->nbc; i++) {
    const char *nm = csv_cell(&f->bct, i, cb);
    int k = 0;
    while (k < nnames && strcmp(names[k], nm)) k++;
    if (k == nnames && nnames < 16) names[nnames++] = nm;
  }
  for (int b = 0; b < nnames; b++)
    for (int c = BC_KXX; c <= BC_KYY; c++) {
      int n = 0;
      for (int i = 0; i < f->nbc; i++) {
        if (strcmp(csv_cell(&f->bct, i, cb), names[b])) continue;
        double k = BC(f, i, c), s = BC(f, i, BC_SPEED);
        if (k > 0 && isfinite(s)) x[n] = log10(k), y[n++] = s;
      }
      plcol0(b == 0 ? C_BLACK : C_GREY);
      pllsty(c == BC_KXX ? 2 : 4);
      plwidth(1.5);
      if (n > 1) plline(n, x, y);
      else if (n == 1) seg(x[0], ya, x[0], yb);
      plwidth(1.0);
      pllsty(1);
    }
  free(x);
  free(y);
  /* legend */
  plvpor(0.80, 0.995, 0.11, 0.90);
  plwind(0, 1, 0, 1);
  plschr(0, 0.7);
  double yy = 0.96, dy = 0.055;
  for (int m = 1; m <= f->map_modes; m++, yy -= dy) {
    char lab[32];
    snprintf(lab, sizeof lab, "mode %d", m);
    legend_item(0.02, yy, 0.14, 2 + (m - 1) % 13, 1, 2.0, "●", lab);
  }
  for (int b = 0; b < nnames && b < 2; b++)
    for (int c = BC_KXX; c <= BC_KYY; c++, yy -= dy) {
      char lab[64];
      snprintf(lab, sizeof lab, "%.24s %s", names[b], c == BC_KXX ? "Kxx" : "Kyy");
      legend_item(0.02, yy, 0.14, b == 0 ? C_BLACK : C_GREY, c == BC_KXX ? 2 : 4, 1.5, NULL, lab);
    }
  if (nnames) {
    plptex(0.02, yy - 0.2 * dy, 1, 0, 0, "bearing K against speed");
    yy -= dy;
  }
  if (isfinite(f->op[0])) {
    yy -= 0.5 * dy;
    fill_box(0.02, 0.16, yy - 0.015, yy + 0.015, 120, 170, 220, 0.35);
    plptex(0.20, yy, 1, 0, 0, "operating range");
  }
  plschr(0, 0.9);
  return tpjb__pic_end(&p, ctx);
}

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
    if (!same_speed(MS(f, i, MS_SPEED), s)) continue;
    int m = (int)MS(f, i, MS_MODE);
    if (n && mode[n - 1] == m) continue;
    if (n == max) break;
    mode[n] = m;
    row[n++] = i;
  }
  return n;
}

static int shape_pages(const rfolder *f) {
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
         same_speed(MS(f, r0 + nn, MS_SPEED), speed))
    nn++;
  /* the Campbell row of this mode at this speed: frequency, log dec, whirl */
  double wd = NAN, ld = NAN;
  int w = 1, have_w = 0;
  for (int i = 0; i < f->ncb; i++)
    if (same_speed(CB(f, i, CB_SPEED), speed) && (int)CB(f, i, CB_MODE) == m) {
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
  double L = rotor_length(f), za, zb;
  z_extent(f, &za, &zb);
  plvpor(x0, x1, y0, y1);
  plwind(za, zb, -1.3, 1.3);
  /* the rotor behind, its largest radius at 0.35 */
  shaft_seg *s;
  int ns = shaft_segments(f, &s);
  double rmax = 0;
  for (int k = 0; k < ns; k++) rmax = fmax(rmax, 0.5 * s[k].Do);
  disc_draw d[64];
  int nd = discs_of(f, L, d, 64);
  for (int k = 0; k < nd; k++) rmax = fmax(rmax, d[k].r);
  free(s);
  draw_outline(f, rmax > 0 ? 0.35 / rmax : 1.0, 1, 0.18);
  plcol0(C_GREY);
  pllsty(3);
  seg(za, 0, zb, 0);
  pllsty(1);
  plcol0(C_BLACK);
  plbox(bottom ? "bcnst" : "bcst", 0, 0, "bcnstv", 0, 0);
  if (bottom) plmtex("b", 2.4, 0.5, 0.5, "z (m)");
  plcol0(whirl_colour(w));
  plwidth(2.5);
  plline(nn, x, y);
  plwidth(1.0);
  plssym(0, 0.7);
  plpoin(nn, x, y, 17);
  plssym(0, 1.0);
  char t[160];
  if (isfinite(wd))
    snprintf(t, sizeof t, "mode %d: %.0f cpm (%.1f Hz), #gd = %.3f, %s", m, wd, wd / 60,
             isfinite(ld) ? ld : 0.0, whirl_word(w));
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

static int draw_shapes_page(const rfolder *f, int page, const char *ext,
                            tpjb_ctx *ctx) {
  int mode[TPJB_ROTOR_MAX_MODES], row[TPJB_ROTOR_MAX_MODES];
  double s = shapes_speed(f);
  int n = shapes_modes(f, s, mode, row, TPJB_ROTOR_MAX_MODES);
  int a = 6 * page, b = a + 6 < n ? a + 6 : n;
  char name[64];
  if (page == 0) snprintf(name, sizeof name, "mode_shapes");
  else snprintf(name, sizeof name, "mode_shapes_%d", page + 1);
  tpjb__pic p;
  int st = pic_open(&p, f->dir, name, ext, ctx);
  if (st) return st;
  pladv(0);
  char what[96];
  snprintf(what, sizeof what, "Mode shapes at %.0f rpm", s);
  page_title(what, f->name);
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
  page_note(0.012, 0.6,
            "orbit semi-major axis along the shaft, normalized to 1, signed by the phase "
            "of the dominant whirl (blue forward, red backward, green mixed or planar)");
  return tpjb__pic_end(&p, ctx);
}

/* ---- bode_nodeN, orbit_nodeN ---------------------------------------------- */

/* Response nodes in the file's order; returns the count. */
static int response_nodes(const rfolder *f, int *nodes, int max) {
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
static int node_rows(const rfolder *f, int nd, int *rows) {
  int n = 0;
  for (int i = 0; i < f->nur; i++)
    if ((int)UR(f, i, UR_NODE) == nd && isfinite(UR(f, i, UR_SPEED))) rows[n++] = i;
  return n;
}

static void fmt_num(char *buf, size_t n, const char *fmt, double v) {
  if (isfinite(v)) snprintf(buf, n, fmt, v);
  else snprintf(buf, n, "n/a");
}

static int draw_bode(const rfolder *f, int nd, const int *rows, int n,
                     const char *ext, tpjb_ctx *ctx) {
  char name[64], what[128];
  snprintf(name, sizeof name, "bode_node%d", nd);
  tpjb__pic p;
  int st = pic_open(&p, f->dir, name, ext, ctx);
  if (st) return st;
  PLFLT *x = malloc(sizeof *x * (size_t)(n + 1)), *y = malloc(sizeof *y * (size_t)(n + 1));
  if (!x || !y) return pic_nomem(&p, x, y, ctx);
  pladv(0);
  snprintf(what, sizeof what, "Unbalance response at node %d (z = %.3f m)", nd,
           UR(f, rows[0], UR_Z));
  page_title(what, f->name);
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
  op_band(f, ya, yb);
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
    seg(s, ya, s, a);
    pllsty(1);
    double n1 = tpjb__jnum(q, "half_power_rpm.0"), n2 = tpjb__jnum(q, "half_power_rpm.1");
    if (isfinite(n1) && isfinite(n2)) { /* half-power band */
      plcol0(C_RED);
      double yh = a / sqrt(2.0), tk = 0.015 * (yb - ya);
      seg(n1, yh, n2, yh);
      seg(n1, yh - tk, n1, yh + tk);
      seg(n2, yh - tk, n2, yh + tk);
    }
    plcol0(C_RED);
    glyph(s, a, "●", 0.5);
    char lab[16];
    snprintf(lab, sizeof lab, "%d", npk);
    plcol0(C_BLACK);
    plptex(s, a + 0.035 * (yb - ya), 1, 0, 0.5, lab);
  }
  plschr(0, 0.9);
  /* phase, unwrapped along speed */
  double pa = INFINITY, pb = -INFINITY;
  double *ph = malloc(sizeof *ph * (size_t)(n + 1) * 2);
  if (!ph) return pic_nomem(&p, x, y, ctx);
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
  op_band(f, pa, pb);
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
  legend_item(0.02, yy, 0.14, C_BLUE, 1, 2.5, NULL, "semi-major axis");
  legend_item(0.02, yy -= dy, 0.14, C_ORANGE, 1, 1.2, NULL, "x");
  legend_item(0.02, yy -= dy, 0.14, C_GREEN, 1, 1.2, NULL, "y");
  legend_item(0.02, yy -= dy, 0.14, C_RED, 1, 1.0, NULL, "half-power band");
  if (isfinite(f->op[0])) {
    yy -= dy;
    fill_box(0.02, 0.16, yy - 0.015, yy + 0.015, 120, 170, 220, 0.35);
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
  legend_item(0.02, yy, 0.14, C_ORANGE, 1, 1.5, NULL, "phase of x");
  legend_item(0.02, yy -= 0.9 * dy, 0.14, C_GREEN, 2, 1.5, NULL, "phase of y");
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
  seg(-lim, 0, lim, 0);
  seg(0, -lim, 0, lim);
  pllsty(1);
  plcol0(C_BLACK);
  plschr(0, 0.6);
  plbox("bcnst", 0, 0, "bcnstv", 0, 0);
  /* the major axis of the ellipse (the file's semi-axis and angle) */
  if (isfinite(ang)) {
    plcol0(C_GREY);
    pllsty(2);
    seg(-a * cos(ang), -a * sin(ang), a * cos(ang), a * sin(ang));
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

static int draw_orbits(const rfolder *f, int nd, const int *rows, int n,
                       const char *ext, tpjb_ctx *ctx) {
  int sel[8];
  int m = orbit_rows(f, nd, rows, n, sel);
  char name[64], what[128];
  snprintf(name, sizeof name, "orbit_node%d", nd);
  tpjb__pic p;
  int st = pic_open(&p, f->dir, name, ext, ctx);
  if (st) return st;
  pladv(0);
  snprintf(what, sizeof what, "Unbalance response orbits at node %d (z = %.3f m)", nd,
           UR(f, rows[0], UR_Z));
  page_title(what, f->name);
  int cols = m <= 3 ? (m > 0 ? m : 1) : 3, nrows = m <= 3 ? 1 : 2;
  double w = 0.92 / cols, h = (nrows == 1 ? 0.72 : 0.80) / nrows;
  for (int k = 0; k < m; k++) {
    int r = k / cols, c = k % cols;
    double x0 = 0.06 + c * w, x1 = x0 + w - 0.07;
    double y1 = (nrows == 1 ? 0.82 : 0.86) - r * h, y0 = y1 - h + 0.10;
    orbit_panel(f, sel[k], x0, x1, y0, y1);
  }
  page_note(0.02, 0.62,
            "x horizontal, y up, µm; dot: position at t = 0 (unbalance phase reference); "
            "arrow: direction of travel; dashed: major axis; a, b: semi-axes");
  return tpjb__pic_end(&p, ctx);
}

/* ---- all of them ------------------------------------------------------------ */

int tpjb_io_write_rotor_plots(const char *dir, unsigned formats,
                              tpjb_ctx *ctx) {
  if (!formats) formats = TPJB_PLOT_PNG | TPJB_PLOT_SVG;
  int st = tpjb__plot_check_drivers(formats, ctx);
  if (st) return st;
  rfolder f;
  if ((st = rfolder_read(dir, &f, ctx))) return st;
  char sub[1200];
  snprintf(sub, sizeof sub, "%s/plots", dir);
  st = tpjb__ensure_dir(sub, ctx);
  int nodes[64];
  int nr = response_nodes(&f, nodes, 64);
  int *rows = malloc(sizeof *rows * (size_t)(f.nur + 1));
  if (!st && !rows) st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "plots: out of memory");
  int pages = f.nms ? shape_pages(&f) : 0;
  for (int fmt = 0; fmt < 2 && !st; fmt++) {
    if (!(formats & (1u << fmt))) continue;
    const char *ext = fmt == 0 ? "png" : "svg";
    st = draw_model(&f, ext, ctx);
    if (!st && f.ncb) st = draw_campbell(&f, ext, ctx);
    if (!st && f.nmap && f.map_modes) st = draw_critical_map(&f, ext, ctx);
    for (int pg = 0; pg < pages && !st; pg++) st = draw_shapes_page(&f, pg, ext, ctx);
    for (int k = 0; k < nr && !st; k++) {
      int n = node_rows(&f, nodes[k], rows);
      if (n == 0) continue;
      st = draw_bode(&f, nodes[k], rows, n, ext, ctx);
      if (!st) st = draw_orbits(&f, nodes[k], rows, n, ext, ctx);
    }
  }
  free(rows);
  rfolder_free(&f);
  return st;
}

#endif
