/* tpjb io: DIR/transient.h5 of `tpjb transient`, written as the run goes
 * (docs/user/output.md "Transient"):
 *
 *   /time                          [n]          s
 *   /speed_rpm                     [n]          rpm
 *   /nodes/<i>/x, y                [n]          m (attribute z_m)
 *   /bearings/<name>                            attribute samples: "exact"
 *                                               or "expansion" (T17)
 *   /bearings/<name>/journal_x, journal_y       [n]  m
 *   /bearings/<name>/force_x, force_y           [n]  N (film force)
 *   /bearings/<name>/h_min                      [n]  m
 *   /bearings/<name>/p_max                      [n]  Pa
 *   /bearings/<name>/pads/tilt, pitch           [n][pads] rad
 *   /bearings/<name>/pads/pivot                 [n][pads] m
 *   /bearings/<name>/supply/groove_pressure     [n][grooves] Pa (a plant)
 *   /bearings/<name>/supply/feed_flow, drain_flow [n][grooves] m^3/s
 *
 * Every dataset float64, chunked, extendible along time (the first
 * dimension), with a string attribute "units". Samples are appended per
 * segment and made durable by tpjb_io_transient_h5_flush (H5Fflush); a
 * resume cuts every dataset back to the checkpoint's sample count
 * (H5Dset_extent). The file is written in place (not renamed when
 * complete): it is the run's history, valid up to its last flush. The
 * default file format (superblock 0) has no open-for-write flag, so a
 * file whose writer was killed opens again. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "output_impl.h"
#include "tpjb/io_transient.h"

#ifndef TPJB_HAVE_HDF5

int tpjb_io_transient_h5_open(const char *dir,
                              const tpjb_io_transient_layout *lay, long keep,
                              tpjb_io_transient_h5 **out, tpjb_ctx *ctx) {
  (void)dir, (void)lay, (void)keep;
  *out = NULL;
  return TPJB_ERROR(ctx, TPJB_ERR_IO,
                    "transient.h5: this tpjb was built without HDF5 (install "
                    "libhdf5-dev, then rebuild)");
}
int tpjb_io_transient_h5_append(tpjb_io_transient_h5 *h,
                                const tpjb_io_transient_block *b,
                                tpjb_ctx *ctx) {
  (void)h, (void)b;
  return TPJB_ERROR(ctx, TPJB_ERR_IO, "transient.h5: built without HDF5");
}
int tpjb_io_transient_h5_flush(tpjb_io_transient_h5 *h, tpjb_ctx *ctx) {
  (void)h;
  return TPJB_ERROR(ctx, TPJB_ERR_IO, "transient.h5: built without HDF5");
}
long tpjb_io_transient_h5_samples(const tpjb_io_transient_h5 *h) {
  (void)h;
  return 0;
}
int tpjb_io_transient_h5_read(tpjb_io_transient_h5 *h, const char *name,
                              long k0, long n, double *out, tpjb_ctx *ctx) {
  (void)h, (void)name, (void)k0, (void)n, (void)out;
  return TPJB_ERROR(ctx, TPJB_ERR_IO, "transient.h5: built without HDF5");
}
int tpjb_io_transient_h5_load(const char *dir, const char *name, double **out,
                              long *rows, long *cols, tpjb_ctx *ctx) {
  (void)dir, (void)name, (void)rows, (void)cols;
  *out = NULL;
  return TPJB_ERROR(ctx, TPJB_ERR_IO, "transient.h5: built without HDF5");
}
int tpjb_io_transient_h5_close(tpjb_io_transient_h5 **h, tpjb_ctx *ctx) {
  (void)ctx;
  if (h) *h = NULL;
  return TPJB_SUCCESS;
}

#else
#include <hdf5.h>

/* Datasets: 2 global, 2 per node, 6 + 3 + 3 (a plant) per bearing. */
#define MAX_DS (2 + 2 * TPJB_IO_TRANSIENT_MAX_NODES + \
                12 * TPJB_IO_TRANSIENT_MAX_BEARINGS)
#define CHUNK 512

typedef struct {
  hid_t d;
  int cols;      /* 1, or the bearing's pads */
  int what;      /* which block array */
  int index;     /* bearing or node */
  int col0;      /* first pad (groove) column of the bearing in the block */
} ds_t;

struct tpjb_io_transient_h5 {
  hid_t f;
  char path[1200];
  tpjb_io_transient_layout lay;
  long n;
  int n_ds;
  ds_t ds[MAX_DS];
  tpjb_ctx *actx;
};

enum {
  W_TIME, W_SPEED, W_NODE_X, W_NODE_Y, W_JX, W_JY, W_FX, W_FY, W_HMIN,
  W_PMAX, W_TILT, W_PITCH, W_PIVOT, W_GP, W_GF, W_GD
};
static const char *const bearing_names[] = {"journal_x", "journal_y",
                                            "force_x",   "force_y",
                                            "h_min",     "p_max"};
static const char *const bearing_units[] = {"m", "m", "N", "N", "m", "Pa"};
static const char *const pad_names[] = {"pads/tilt", "pads/pitch",
                                        "pads/pivot"};
static const char *const pad_units[] = {"rad", "rad", "m"};
static const char *const groove_names[] = {"supply/groove_pressure", "supply/feed_flow",
                                           "supply/drain_flow"};
static const char *const groove_units[] = {"Pa", "m^3/s", "m^3/s"};

static int put_attr_string(hid_t obj, const char *name, const char *text) {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, strlen(text) ? strlen(text) : 1);
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
  herr_t e = a < 0 ? -1 : H5Awrite(a, t, text);
  if (a >= 0) H5Aclose(a);
  H5Sclose(sp);
  H5Tclose(t);
  return a < 0 || e < 0 ? -1 : 0;
}

static int put_attr_double(hid_t obj, const char *name, double v) {
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name, H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT);
  herr_t e = a < 0 ? -1 : H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
  if (a >= 0) H5Aclose(a);
  H5Sclose(sp);
  return a < 0 || e < 0 ? -1 : 0;
}

/* An empty extendible dataset [0][cols] (cols 1: one-dimensional). */
static hid_t make_ds(hid_t loc, const char *name, int cols, const char *units) {
  int rank = cols > 1 || cols == 0 ? 2 : 1;
  hsize_t dims[2] = {0, (hsize_t)cols}, maxd[2] = {H5S_UNLIMITED, (hsize_t)cols};
  hsize_t chunk[2] = {CHUNK, (hsize_t)(cols > 0 ? cols : 1)};
  hid_t sp = H5Screate_simple(rank, dims, maxd);
  hid_t pl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(pl, rank, chunk);
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t d = H5Dcreate2(loc, name, H5T_IEEE_F64LE, sp, lcpl, pl, H5P_DEFAULT);
  H5Pclose(lcpl);
  H5Pclose(pl);
  H5Sclose(sp);
  if (d >= 0 && put_attr_string(d, "units", units)) {
    H5Dclose(d);
    return -1;
  }
  return d;
}

/* The dataset list of a layout: names (relative to the file) and units. */
static void ds_name(const tpjb_io_transient_layout *lay, const ds_t *s,
                    char *name, size_t n, const char **units) {
  switch (s->what) {
    case W_TIME: snprintf(name, n, "time"); *units = "s"; break;
    case W_SPEED: snprintf(name, n, "speed_rpm"); *units = "rpm"; break;
    case W_NODE_X:
    case W_NODE_Y:
      snprintf(name, n, "nodes/%d/%s", lay->node[s->index],
               s->what == W_NODE_X ? "x" : "y");
      *units = "m";
      break;
    default:
      if (s->what >= W_GP) {
        snprintf(name, n, "bearings/%s/%s", lay->bearing[s->index],
                 groove_names[s->what - W_GP]);
        *units = groove_units[s->what - W_GP];
      } else if (s->what >= W_TILT) {
        snprintf(name, n, "bearings/%s/%s", lay->bearing[s->index],
                 pad_names[s->what - W_TILT]);
        *units = pad_units[s->what - W_TILT];
      } else {
        snprintf(name, n, "bearings/%s/%s", lay->bearing[s->index],
                 bearing_names[s->what - W_JX]);
        *units = bearing_units[s->what - W_JX];
      }
  }
}

static void ds_list(tpjb_io_transient_h5 *h) {
  const tpjb_io_transient_layout *lay = &h->lay;
  int k = 0;
  h->ds[k++] = (ds_t){-1, 1, W_TIME, 0, 0};
  h->ds[k++] = (ds_t){-1, 1, W_SPEED, 0, 0};
  for (int j = 0; j < lay->n_nodes; j++) {
    h->ds[k++] = (ds_t){-1, 1, W_NODE_X, j, 0};
    h->ds[k++] = (ds_t){-1, 1, W_NODE_Y, j, 0};
  }
  int col0 = 0;
  for (int b = 0; b < lay->n_bearings; b++) {
    for (int w = W_JX; w <= W_PMAX; w++) h->ds[k++] = (ds_t){-1, 1, w, b, 0};
    for (int w = W_TILT; w <= W_PIVOT; w++)
      h->ds[k++] = (ds_t){-1, lay->n_pads[b], w, b, col0};
    col0 += lay->n_pads[b];
  }
  int g0 = 0;
  for (int b = 0; b < lay->n_bearings; b++) {
    if (lay->n_grooves[b] <= 0) continue;
    for (int w = W_GP; w <= W_GD; w++) h->ds[k++] = (ds_t){-1, lay->n_grooves[b], w, b, g0};
    g0 += lay->n_grooves[b];
  }
  h->n_ds = k;
}

static void close_all(tpjb_io_transient_h5 *h) {
  for (int i = 0; i < h->n_ds; i++)
    if (h->ds[i].d >= 0) H5Dclose(h->ds[i].d);
  if (h->f >= 0) H5Fclose(h->f);
  h->f = -1;
  h->n_ds = 0;
}

int tpjb_io_transient_h5_open(const char *dir,
                              const tpjb_io_transient_layout *lay, long keep,
                              tpjb_io_transient_h5 **out, tpjb_ctx *ctx) {
  *out = NULL;
  if (!lay || lay->n_bearings < 0 ||
      lay->n_bearings > TPJB_IO_TRANSIENT_MAX_BEARINGS || lay->n_nodes < 0 ||
      lay->n_nodes > TPJB_IO_TRANSIENT_MAX_NODES)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient.h5: invalid layout");
  int st = tpjb__ensure_dir(dir, ctx);
  if (st) return st;
  tpjb_io_transient_h5 *h = tpjb_calloc(ctx, 1, sizeof *h);
  if (!h) return TPJB_ERR_NOMEM;
  h->actx = ctx;
  h->lay = *lay;
  h->f = -1;
  snprintf(h->path, sizeof h->path, "%s/transient.h5", dir);
  ds_list(h);
  for (int i = 0; i < h->n_ds; i++) h->ds[i].d = -1;
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL); /* errors are reported here */
  int bad = 0;
  char name[160];
  const char *units;
  if (keep < 0) {
    h->f = H5Fcreate(h->path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    bad = h->f < 0;
    for (int i = 0; !bad && i < h->n_ds; i++) {
      ds_name(lay, &h->ds[i], name, sizeof name, &units);
      h->ds[i].d = make_ds(h->f, name, h->ds[i].cols, units);
      bad = h->ds[i].d < 0;
    }
    for (int j = 0; !bad && j < lay->n_nodes; j++) {
      snprintf(name, sizeof name, "nodes/%d", lay->node[j]);
      hid_t g = H5Gopen2(h->f, name, H5P_DEFAULT);
      bad = g < 0 || put_attr_double(g, "z_m", lay->node_z[j]);
      if (g >= 0) H5Gclose(g);
    }
    for (int b = 0; !bad && b < lay->n_bearings; b++) { /* T17 "Samples" */
      snprintf(name, sizeof name, "bearings/%s", lay->bearing[b]);
      hid_t g = H5Gopen2(h->f, name, H5P_DEFAULT);
      bad = g < 0 || put_attr_string(g, "samples",
                                     lay->samples_expansion ? "expansion" : "exact");
      if (g >= 0) H5Gclose(g);
    }
    if (!bad) bad = H5Fflush(h->f, H5F_SCOPE_GLOBAL) < 0;
    if (bad) {
      close_all(h);
      tpjb_free(ctx, h);
      return TPJB_ERROR(ctx, TPJB_ERR_IO, "%s: cannot create (HDF5)", dir);
    }
  } else {
    h->f = H5Fopen(h->path, H5F_ACC_RDWR, H5P_DEFAULT);
    if (h->f < 0) {
      tpjb_free(ctx, h);
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "%s/transient.h5: cannot open it to resume (missing "
                        "or not an HDF5 file)",
                        dir);
    }
    for (int i = 0; i < h->n_ds; i++) {
      ds_name(lay, &h->ds[i], name, sizeof name, &units);
      h->ds[i].d = H5Dopen2(h->f, name, H5P_DEFAULT);
      hsize_t dims[2] = {0, 0};
      int rank = -1;
      if (h->ds[i].d >= 0) {
        hid_t sp = H5Dget_space(h->ds[i].d);
        rank = H5Sget_simple_extent_ndims(sp);
        if (rank >= 1 && rank <= 2) H5Sget_simple_extent_dims(sp, dims, NULL);
        H5Sclose(sp);
      }
      int want_rank = h->ds[i].cols > 1 || h->ds[i].cols == 0 ? 2 : 1;
      const char *why = NULL;
      if (h->ds[i].d < 0)
        why = "is missing";
      else if (rank != want_rank || (rank == 2 && dims[1] != (hsize_t)h->ds[i].cols))
        why = "has another shape (not this case's pads)";
      else if (dims[0] < (hsize_t)keep)
        why = "holds fewer samples than the checkpoint";
      if (!why) {
        hsize_t nd[2] = {(hsize_t)keep, dims[1]};
        if (H5Dset_extent(h->ds[i].d, nd) < 0) why = "cannot be cut back";
      }
      if (why) {
        close_all(h);
        tpjb_free(ctx, h);
        return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                          "%s/transient.h5: dataset /%s %s: cannot resume", dir,
                          name, why);
      }
    }
    if (H5Fflush(h->f, H5F_SCOPE_GLOBAL) < 0) {
      close_all(h);
      tpjb_free(ctx, h);
      return TPJB_ERROR(ctx, TPJB_ERR_IO, "%s/transient.h5: cannot write", dir);
    }
  }
  h->n = keep < 0 ? 0 : keep;
  *out = h;
  return TPJB_SUCCESS;
}

static const double *block_array(const tpjb_io_transient_block *b, int what) {
  switch (what) {
    case W_TIME: return b->time;
    case W_SPEED: return b->speed_rpm;
    case W_NODE_X: return b->node_x;
    case W_NODE_Y: return b->node_y;
    case W_JX: return b->journal_x;
    case W_JY: return b->journal_y;
    case W_FX: return b->force_x;
    case W_FY: return b->force_y;
    case W_HMIN: return b->h_min;
    case W_PMAX: return b->p_max;
    case W_TILT: return b->tilt;
    case W_PITCH: return b->pitch;
    case W_GP: return b->groove_pressure;
    case W_GF: return b->groove_feed;
    case W_GD: return b->groove_drain;
    default: return b->pivot;
  }
}

int tpjb_io_transient_h5_append(tpjb_io_transient_h5 *h,
                                const tpjb_io_transient_block *b,
                                tpjb_ctx *ctx) {
  if (!h || !b) return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient.h5: NULL");
  if (b->n <= 0) return TPJB_SUCCESS;
  int gt = 0;
  for (int i = 0; i < h->lay.n_bearings; i++)
    if (h->lay.n_grooves[i] > 0) gt += h->lay.n_grooves[i];
  if (b->grooves_total != gt)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient.h5: a block of another layout");
  const int m = b->n;
  int maxc = 1;
  for (int i = 0; i < h->n_ds; i++)
    if (h->ds[i].cols > maxc) maxc = h->ds[i].cols;
  double *buf = malloc((size_t)m * (size_t)maxc * sizeof *buf);
  if (!buf) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "transient.h5: out of memory");
  int bad = 0;
  for (int i = 0; !bad && i < h->n_ds; i++) {
    const ds_t *s = &h->ds[i];
    const double *a = block_array(b, s->what);
    int stride = s->what == W_TIME || s->what == W_SPEED ? 1
                 : s->what <= W_NODE_Y                   ? b->n_nodes
                 : s->what <= W_PMAX                     ? b->n_bearings
                 : s->what <= W_PIVOT                    ? b->pads_total
                                                         : b->grooves_total;
    int cols = s->cols;
    for (int k = 0; k < m; k++)
      for (int c = 0; c < cols; c++)
        buf[(size_t)k * cols + c] =
            a[(size_t)k * stride + (s->what >= W_TILT ? s->col0 + c : s->index)];
    int rank = cols > 1 || cols == 0 ? 2 : 1;
    hsize_t nd[2] = {(hsize_t)(h->n + m), (hsize_t)cols};
    hsize_t start[2] = {(hsize_t)h->n, 0}, count[2] = {(hsize_t)m, (hsize_t)cols};
    if (H5Dset_extent(s->d, nd) < 0) {
      bad = 1;
      break;
    }
    if (cols == 0) continue;
    hid_t fs = H5Dget_space(s->d);
    hid_t ms = H5Screate_simple(rank, count, NULL);
    bad = fs < 0 || ms < 0 ||
          H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL) < 0 ||
          H5Dwrite(s->d, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, buf) < 0;
    if (ms >= 0) H5Sclose(ms);
    if (fs >= 0) H5Sclose(fs);
  }
  free(buf);
  if (bad) return TPJB_ERROR(ctx, TPJB_ERR_IO, "%s: cannot write (HDF5)", h->path);
  h->n += m;
  return TPJB_SUCCESS;
}

int tpjb_io_transient_h5_load(const char *dir, const char *name, double **out,
                              long *rows, long *cols, tpjb_ctx *ctx) {
  *out = NULL;
  *rows = *cols = 0;
  char path[1200];
  snprintf(path, sizeof path, "%s/transient.h5", dir);
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  hid_t d = f < 0 ? -1 : H5Dopen2(f, name, H5P_DEFAULT);
  hid_t sp = d < 0 ? -1 : H5Dget_space(d);
  int rank = sp < 0 ? -1 : H5Sget_simple_extent_ndims(sp);
  hsize_t dims[2] = {0, 1};
  int bad = rank < 1 || rank > 2 || H5Sget_simple_extent_dims(sp, dims, NULL) < 0;
  size_t n = bad ? 0 : (size_t)dims[0] * (size_t)dims[1];
  double *v = bad ? NULL : malloc((n ? n : 1) * sizeof *v);
  if (!bad && (!v || (n && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) < 0)))
    bad = 1;
  if (sp >= 0) H5Sclose(sp);
  if (d >= 0) H5Dclose(d);
  if (f >= 0) H5Fclose(f);
  if (bad) {
    free(v);
    return TPJB_ERROR(ctx, TPJB_ERR_IO, "%s: cannot read /%s", path, name);
  }
  *out = v;
  *rows = (long)dims[0];
  *cols = (long)dims[1];
  return TPJB_SUCCESS;
}

int tpjb_io_transient_h5_flush(tpjb_io_transient_h5 *h, tpjb_ctx *ctx) {
  if (!h) return TPJB_SUCCESS;
  if (H5Fflush(h->f, H5F_SCOPE_GLOBAL) < 0)
    return TPJB_ERROR(ctx, TPJB_ERR_IO, "%s: cannot write (HDF5 flush)", h->path);
  return TPJB_SUCCESS;
}

long tpjb_io_transient_h5_samples(const tpjb_io_transient_h5 *h) {
  return h ? h->n : 0;
}

int tpjb_io_transient_h5_read(tpjb_io_transient_h5 *h, const char *name,
                              long k0, long n, double *out, tpjb_ctx *ctx) {
  if (!h || k0 < 0 || n < 0 || k0 + n > h->n)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "transient.h5: samples %ld..%ld outside the file's %ld",
                      k0, k0 + n, h ? h->n : 0);
  if (n == 0) return TPJB_SUCCESS;
  hid_t d = H5Dopen2(h->f, name, H5P_DEFAULT);
  hid_t fs = d < 0 ? -1 : H5Dget_space(d);
  hsize_t start = (hsize_t)k0, count = (hsize_t)n;
  hid_t ms = H5Screate_simple(1, &count, NULL);
  int bad = d < 0 || fs < 0 || ms < 0 || H5Sget_simple_extent_ndims(fs) != 1 ||
            H5Sselect_hyperslab(fs, H5S_SELECT_SET, &start, NULL, &count, NULL) < 0 ||
            H5Dread(d, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, out) < 0;
  if (ms >= 0) H5Sclose(ms);
  if (fs >= 0) H5Sclose(fs);
  if (d >= 0) H5Dclose(d);
  if (bad) return TPJB_ERROR(ctx, TPJB_ERR_IO, "%s: cannot read /%s", h->path, name);
  return TPJB_SUCCESS;
}

int tpjb_io_transient_h5_close(tpjb_io_transient_h5 **hp, tpjb_ctx *ctx) {
  if (!hp || !*hp) return TPJB_SUCCESS;
  tpjb_io_transient_h5 *h = *hp;
  int st = TPJB_SUCCESS;
  for (int i = 0; i < h->n_ds; i++)
    if (h->ds[i].d >= 0 && H5Dclose(h->ds[i].d) < 0) st = -1;
  h->n_ds = 0;
  if (h->f >= 0 && H5Fclose(h->f) < 0) st = -1;
  h->f = -1;
  if (st) st = TPJB_ERROR(ctx, TPJB_ERR_IO, "%s: cannot write (HDF5 close)", h->path);
  tpjb_free(h->actx, h);
  *hp = NULL;
  return st;
}

#endif
