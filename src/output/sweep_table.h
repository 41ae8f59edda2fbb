/* tpjb io: the sweep table as the sweep plots draw it and sweep.h5 holds
 * it (plot.c, hdf5.c; filled by the sweep module, src/sweep/table.c, and
 * by plot.c from a folder's files). Not public. The accessors are inline:
 * the plots read the table without calling up into the sweep module. */
#ifndef TPJB_SWEEP_TABLE_H
#define TPJB_SWEEP_TABLE_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tpjb/core.h"

typedef struct {
  char case_name[128];
  int n_points, n_cols;
  char (*cols)[48];   /* column names of the numeric table */
  double *v;          /* n_points x n_cols, NAN: failed point or no value */
  int *group;         /* per point: the combination of the keys other than
                         the x key (speed when swept, else the last key) */
  int n_groups;
  char (*glabel)[96]; /* per group: "operating.load[2]=-1000, ..." */
} tpjb__sweep_table;

static inline double tpjb__sweep_value(const tpjb__sweep_table *t, int point, int col) {
  if (col < 0 || col >= t->n_cols || point < 0 || point >= t->n_points) return NAN;
  return t->v[(size_t)point * t->n_cols + col];
}

/* The column named name, -1 when there is none. */
static inline int tpjb__sweep_col(const tpjb__sweep_table *t, const char *name) {
  for (int c = 0; c < t->n_cols; c++)
    if (!strcmp(t->cols[c], name)) return c;
  return -1;
}

static inline int tpjb__sweep_groups(const tpjb__sweep_table *t) { return t->n_groups; }

/* Points of group g in ascending order of column xc; returns the count. */
static inline int tpjb__sweep_group_points(const tpjb__sweep_table *t, int g, int xc,
                                           int *idx) {
  int m = 0;
  for (int k = 0; k < t->n_points; k++)
    if (t->group[k] == g) {
      double x = tpjb__sweep_value(t, k, xc);
      int a = m++;
      while (a > 0 && tpjb__sweep_value(t, idx[a - 1], xc) > x) {
        idx[a] = idx[a - 1];
        a--;
      }
      idx[a] = k;
    }
  return m;
}

static inline void tpjb__sweep_group_label(const tpjb__sweep_table *t, int g, char *buf,
                                           size_t n) {
  snprintf(buf, n, "%s", g >= 0 && g < t->n_groups ? t->glabel[g] : "");
}

/* The sweep plots (plot.c): DIR/plots/sweep_*.png|svg. */
int tpjb__sweep_plots(const char *dir, const tpjb__sweep_table *t,
                      unsigned formats, tpjb_ctx *ctx);

/* One column of the table as sweep.csv has it, for DIR/sweep.h5. */
typedef enum { TPJB__COL_INT = 0, TPJB__COL_TEXT, TPJB__COL_REAL } tpjb__col_kind;
typedef struct {
  const char *name;
  tpjb__col_kind kind;
  const int *i;          /* INT: one per row */
  const char *const *s;  /* TEXT: one per row (NULL: empty) */
  const double *v;       /* REAL: v[row * stride]; NAN: no value */
  int stride;
} tpjb__table_col;

/* DIR/sweep.h5 (hdf5.c; layout in docs/user/output.md): the case name,
 * the column names in order, one dataset per column, and for the REAL
 * columns which rows have a value. Whole or not at all; TPJB_ERR_IO when
 * built without HDF5. */
int tpjb__sweep_write_hdf5(const char *dir, const char *case_name,
                           int n_rows, const tpjb__table_col *cols,
                           int n_cols, tpjb_ctx *ctx);

#endif
