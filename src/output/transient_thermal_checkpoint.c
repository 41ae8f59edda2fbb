/* tpjb io: the thermal transient's DIR/checkpoint (io_transient.h,
 * docs/user/output.md "Thermal transient"): the BDF2 stepping's state at
 * a segment's end (the pads' nodal temperatures, the journal's T0 and
 * n = 1 cells, the last three states and step sizes) and the series so
 * far; a rotor case's with every bearing's share of the state and its
 * series. Text, one record a line, every double a C99 hex float so that a
 * resumed run starts from the same bits; written whole (temporary name,
 * rename). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "output_impl.h"

#define N_SCALARS TPJB__THERMAL_SERIES_SCALARS
/* the first line: MAGIC and the format's version (1: before the Morton
 * loop's record; 2: with it, read back with or without) */
#define MAGIC "tpjb thermal transient checkpoint "
#define VERSION 2

/* The series' columns in the file's order: the scalars (the last three
 * per pad), the pads' storage, the rotating journal's five (the last two
 * of two values a row); *width: values a row. */
static int n_columns(const tpjb_io_transient_thermal_series *s) {
  return N_SCALARS + 1 + (s->rotating ? 5 : 0);
}
static double **column(tpjb_io_transient_thermal_series *s, int k, int *width) {
  const int per_pad = (k >= N_SCALARS - 3 && k < N_SCALARS) || k == N_SCALARS;
  *width = per_pad ? s->n_pads : k >= N_SCALARS + 4 ? 2 : 1;
  if (k < N_SCALARS) return tpjb__thermal_series_column(s, k);
  if (k == N_SCALARS) return &s->pad_stored;
  double **mo[5] = {&s->journal_dT, &s->journal_phase, &s->window_error, &s->orbit_1x,
                    &s->hot_spot};
  return mo[k - N_SCALARS - 1];
}

static void put(FILE *f, const double *v, size_t n) {
  for (size_t i = 0; i < n; i++) fprintf(f, i + 1 < n ? "%a " : "%a", v[i]);
  fputc('\n', f);
}

int tpjb_io_transient_thermal_checkpoint_write(
    const char *dir, const tpjb_io_transient_thermal_checkpoint *k,
    const tpjb_io_transient_thermal_series *s, tpjb_ctx *ctx) {
  int chain = 0;
  for (const tpjb_io_transient_thermal_series *q = s; q; q = q->next) chain++;
  if (!dir || !k || !s || k->ny < 0 || (k->ny > 0 && !k->y) || s->n < 1 ||
      k->n_parts < 0 || k->n_parts > TPJB_IO_THERMAL_PARTS ||
      (k->n_parts > 0 && chain < k->n_parts))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "thermal checkpoint: invalid state");
  char *text = NULL;
  size_t size = 0;
  FILE *f = open_memstream(&text, &size);
  if (!f) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "thermal checkpoint: out of memory");
  if (k->has_loop && (k->loop_width < 0 || k->n_loop < 0 || (k->n_loop > 0 && !k->loop) ||
                      (k->loop_width > 0 && !k->loop_series))) {
    fclose(f);
    free(text);
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "thermal checkpoint: invalid Morton loop state");
  }
  fprintf(f, "%s%d\ncase_hash %s\n", MAGIC, VERSION, k->case_hash);
  fprintf(f, "step %a %a %a %a %d\n", k->t, k->dt, k->h1, k->h2, k->n_hist);
  fprintf(f, "counts %ld %ld %ld %ld %ld\n", k->steps, k->rejected, k->static_iterations,
          k->windows, k->mech_steps);
  fprintf(f, "range %a %a %a\n", k->dt_min, k->dt_max, k->balance);
  if (k->n_parts > 0) { /* a rotor case's bearings */
    fprintf(f, "parts %d", k->n_parts);
    for (int i = 0; i < k->n_parts; i++)
      fprintf(f, " %ld %a", k->part_ny[i], k->part_balance[i]);
    fputc('\n', f);
  }
  fprintf(f, "y %ld\n", k->ny);
  for (int j = 0; j < 3 && k->ny > 0; j++) put(f, k->y + (size_t)j * (size_t)k->ny, (size_t)k->ny);
  const tpjb_io_transient_thermal_series *q = s;
  for (int i = 0; q && (i == 0 || i < k->n_parts); i++, q = q->next) {
    fprintf(f, "series %ld %d %d\n", q->n, q->n_pads, q->rotating);
    tpjb_io_transient_thermal_series *w = (tpjb_io_transient_thermal_series *)q;
    for (int c = 0; c < n_columns(q); c++) {
      int pp;
      const double *v = *column(w, c, &pp);
      put(f, v, (size_t)q->n * (size_t)pp);
    }
  }
  if (s->sump) { /* the oil tank's series (its first s->n rows) */
    fprintf(f, "sump %ld\n", s->n);
    for (int c = 0; c < TPJB_IO_SUMP_COLUMNS; c++)
      put(f, *tpjb_io_transient_sump_column(s->sump, c), (size_t)s->n);
  }
  if (k->has_loop) { /* the Morton loop's series and state (format 2) */
    fprintf(f, "morton %d %ld %ld\n", k->loop_width, s->n, k->n_loop);
    if (k->loop_width > 0) put(f, k->loop_series, (size_t)s->n * (size_t)k->loop_width);
    else fputc('\n', f); /* a bearing case's: no series of its own */
    put(f, k->loop, (size_t)k->n_loop);
  }
  fprintf(f, "end\n");
  if (fclose(f) != 0 || !text) {
    free(text);
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "thermal checkpoint: out of memory");
  }
  char path[1200];
  snprintf(path, sizeof path, "%s/checkpoint", dir);
  int st = tpjb_io_write_atomic(path, text, size, ctx);
  free(text);
  return st;
}

static int get(FILE *f, double *v, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (fscanf(f, "%lf", v + i) != 1) return -1;
  return 0;
}

int tpjb_io_transient_thermal_checkpoint_read(const char *dir,
                                              tpjb_io_transient_thermal_checkpoint *k,
                                              tpjb_io_transient_thermal_series *s,
                                              tpjb_ctx *ctx) {
  char path[1200], line[128];
  snprintf(path, sizeof path, "%s/checkpoint", dir);
  double *y = k->y, *lp = k->loop, *ls = k->loop_series;
  const int want_loop = k->has_loop, width = k->loop_width, optional = k->loop_optional;
  memset(k, 0, sizeof *k);
  k->y = y, k->loop = lp, k->loop_series = ls;
  k->has_loop = want_loop, k->loop_width = width, k->loop_optional = optional;
  FILE *f = fopen(path, "r");
  if (!f)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s: no checkpoint to resume from", path);
  int bad = !fgets(line, sizeof line, f) || strncmp(line, MAGIC, strlen(MAGIC));
  int version = 0;
  if (!bad && (sscanf(line + strlen(MAGIC), "%d", &version) != 1 || version < 1 ||
               version > VERSION)) {
    fclose(f);
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s: thermal checkpoint format %d (this tpjb reads 1 to %d): run it "
                      "without --resume",
                      path, version, VERSION);
  }
  if (bad) {
    fclose(f);
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s: not a thermal transient's checkpoint (a mechanical "
                      "run's folder?)",
                      path);
  }
  long rows = 0;
  int np = 0, rot = 0;
  char tok[16] = "";
  bad = fscanf(f, " case_hash %16s", k->case_hash) != 1 ||
        fscanf(f, " step %lf %lf %lf %lf %d", &k->t, &k->dt, &k->h1, &k->h2, &k->n_hist) != 5 ||
        fscanf(f, " counts %ld %ld %ld %ld %ld", &k->steps, &k->rejected,
               &k->static_iterations, &k->windows, &k->mech_steps) != 5 ||
        fscanf(f, " range %lf %lf %lf", &k->dt_min, &k->dt_max, &k->balance) != 3 ||
        fscanf(f, " %15s", tok) != 1;
  if (!bad && !strcmp(tok, "parts")) { /* a rotor case's bearings */
    bad = fscanf(f, " %d", &k->n_parts) != 1 || k->n_parts < 1 ||
          k->n_parts > TPJB_IO_THERMAL_PARTS;
    for (int i = 0; !bad && i < k->n_parts; i++)
      bad = fscanf(f, " %ld %lf", &k->part_ny[i], &k->part_balance[i]) != 2 ||
            k->part_ny[i] < 0;
    if (!bad) bad = fscanf(f, " %15s", tok) != 1;
  }
  if (!bad)
    bad = strcmp(tok, "y") || fscanf(f, " %ld", &k->ny) != 1 || k->ny < 0 ||
          k->ny > 100000000L || k->n_hist < -1 || k->n_hist > 2 ||
          (k->n_hist >= 0) != (k->ny > 0);
  if (!bad && k->ny > 0) {
    double *q = realloc(k->y, sizeof(double) * 3 * (size_t)k->ny);
    bad = !q || get(f, q, 3 * (size_t)k->ny);
    if (q) k->y = q;
  }
  /* the series: one, or a rotor case's chain of n_parts (the caller's) */
  int chain = 0;
  for (const tpjb_io_transient_thermal_series *q = s; q; q = q->next) chain++;
  if (!bad && k->n_parts > 0 && chain != k->n_parts) bad = 1;
  int st = TPJB_SUCCESS;
  long rows0 = -1;
  tpjb_io_transient_thermal_series *q = s;
  for (int i = 0; !bad && !st && q && (i == 0 || i < k->n_parts);
       i++, q = (tpjb_io_transient_thermal_series *)q->next) {
    bad = fscanf(f, " series %ld %d %d", &rows, &np, &rot) != 3 || rows < 1 ||
          np != q->n_pads || rot != q->rotating || (rows0 >= 0 && rows != rows0);
    rows0 = rows;
    q->n = 0;
    while (!bad && q->cap < rows && !st) { /* room for the rows */
      q->n = q->cap;
      st = tpjb_io_transient_thermal_series_grow(q, ctx);
    }
    for (int c = 0; !bad && !st && c < n_columns(q); c++) {
      int pp = 0;
      double *v = *column(q, c, &pp);
      bad = get(f, v, (size_t)rows * (size_t)pp);
    }
    q->n = bad || st ? 0 : rows;
  }
  if (!bad && !st) bad = fscanf(f, " %7s", line) != 1;
  if (!bad && !st && !strcmp(line, "sump")) { /* the oil tank's series */
    long sr = 0;
    bad = !s->sump || fscanf(f, " %ld", &sr) != 1 || sr != rows;
    if (s->sump) s->sump->n = 0;
    while (!bad && s->sump->cap < rows && !st) {
      s->sump->n = s->sump->cap;
      st = tpjb_io_transient_sump_series_grow(s->sump, ctx);
    }
    for (int c = 0; !bad && !st && c < TPJB_IO_SUMP_COLUMNS; c++)
      bad = get(f, *tpjb_io_transient_sump_column(s->sump, c), (size_t)rows);
    if (!bad && !st) s->sump->n = rows;
    if (!bad && !st) bad = fscanf(f, " %7s", line) != 1;
  } else if (!bad && !st && s->sump) {
    bad = 1; /* a tank's run needs its series */
  }
  int no_loop = 0;
  if (!bad && !st && !strcmp(line, "morton")) { /* the Morton loop (format 2) */
    long lr = 0, nl = 0;
    int lw = 0;
    if (!want_loop) {
      fclose(f);
      for (q = s; q; q = (tpjb_io_transient_thermal_series *)q->next) q->n = 0;
      if (s->sump) s->sump->n = 0;
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "%s: written for another case or transient section (with the "
                        "Morton loop of transient.thermal.rotating_journal): run it "
                        "without --resume",
                        path);
    }
    bad = version < 2 || fscanf(f, " %d %ld %ld", &lw, &lr, &nl) != 3 ||
          lw != width || lr != rows || nl < 0 || nl > 100000000L;
    if (!bad) {
      double *q1 = realloc(k->loop_series, sizeof(double) * ((size_t)lr * (size_t)lw + 1));
      if (q1) k->loop_series = q1;
      double *q2 = realloc(k->loop, sizeof(double) * ((size_t)nl + 1));
      if (q2) k->loop = q2;
      if (!q1 || !q2) st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "thermal checkpoint: out of memory");
      if (!st)
        bad = get(f, k->loop_series, (size_t)lr * (size_t)lw) || get(f, k->loop, (size_t)nl);
      k->n_loop = nl;
    }
    if (!bad && !st) bad = fscanf(f, " %7s", line) != 1;
  } else if (!bad && !st && want_loop && optional) {
    k->has_loop = 0; /* a bearing case's from before the record: windows from rest */
  } else if (!bad && !st && want_loop) {
    no_loop = 1; /* a run without the loop's record: its state is not there */
  }
  if (!bad && !st) bad = strcmp(line, "end");
  fclose(f);
  if (!bad && !st && no_loop) {
    for (q = s; q; q = (tpjb_io_transient_thermal_series *)q->next) q->n = 0;
    if (s->sump) s->sump->n = 0;
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s: no state of the Morton loop (written by a run without "
                      "transient.thermal.rotating_journal, or in format %d, before "
                      "it had one): run it without --resume",
                      path, version);
  }
  if (st || bad) {
    for (q = s; q; q = (tpjb_io_transient_thermal_series *)q->next) q->n = 0;
    if (s->sump) s->sump->n = 0;
  }
  if (st) return st;
  if (bad) return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s: malformed thermal checkpoint", path);
  return TPJB_SUCCESS;
}
