/* tpjb plot: a rotor results folder read back for its plots: CSV files
 * by column name, summary.json, the tables the pictures draw. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <plplot.h>

#include "rotor_plot.h"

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

const char *tpjb__rp_csv_cell(const csv_t *t, int row, int col) {
  return t->cell[(size_t)(row + 1) * t->cols + col];
}

int tpjb__rp_csv_col(const csv_t *t, const char *name) {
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
    if ((idx[k] = tpjb__rp_csv_col(t, names[k])) < 0)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s:1: no column '%s'", t->path,
                        names[k]);
  double *a = malloc(sizeof *a * ((size_t)t->rows * n + 1));
  if (!a) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "%s: out of memory", t->path);
  for (int r = 0; r < t->rows; r++)
    for (int k = 0; k < n; k++) {
      const char *s = tpjb__rp_csv_cell(t, r, idx[k]);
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
  int c = tpjb__rp_csv_col(t, name);
  if (c < 0)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s:1: no column '%s'", t->path, name);
  int *a = malloc(sizeof *a * ((size_t)t->rows + 1));
  if (!a) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "%s: out of memory", t->path);
  for (int r = 0; r < t->rows; r++) {
    const char *s = tpjb__rp_csv_cell(t, r, c);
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

void tpjb__rp_rfolder_free(rfolder *f) {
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

int tpjb__rp_rfolder_read(const char *dir, rfolder *f, tpjb_ctx *ctx) {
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
    tpjb__rp_rfolder_free(f);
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
    if (!st && tpjb__rp_csv_col(&f->bct, "bearing") < 0)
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
  tpjb__rp_rfolder_free(f);
  return st;
}

int tpjb__rp_same_speed(double a, double b) {
  return fabs(a - b) <= 1e-9 * fmax(1.0, fabs(a));
}

