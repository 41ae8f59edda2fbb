/* The thermal transient's DIR/checkpoint (src/output/
 * transient_thermal_checkpoint.c): the stepping state and a series of
 * every column (per-pad, two-value and NaN entries included) written and
 * read back bit for bit; the cold start's checkpoint (no state); the
 * Morton loop's record (format 2) bit for bit, refused at another width,
 * by a run without the loop and missing for a run with it; format 1 read,
 * a later format refused; a series of another pad count, a truncated file
 * and a mechanical run's JSON checkpoint refused. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "test.h"
#include "tpjb/io_transient.h"

/* Every array of the series, its values a row. */
static int arrays(tpjb_io_transient_thermal_series *s, double ***a, int *w) {
  double **all[] = {&s->time,        &s->dt,           &s->speed_rpm,   &s->error,
                    &s->journal_x,   &s->journal_y,    &s->h_min,       &s->p_max,
                    &s->clearance_change, &s->T_journal, &s->T_max,     &s->dissipation,
                    &s->heat_oil,    &s->heat_pads,    &s->heat_journal, &s->heat_sump,
                    &s->stored_pads, &s->stored_journal, &s->journal_loss, &s->pad_T_max,
                    &s->pad_T_sensor, &s->pad_T_body, &s->pad_stored, &s->journal_dT,
                    &s->journal_phase, &s->window_error, &s->orbit_1x, &s->hot_spot};
  const int n = (int)(sizeof all / sizeof all[0]);
  for (int k = 0; k < n; k++) {
    a[k] = all[k];
    w[k] = (k >= 19 && k <= 22) ? s->n_pads : k >= 26 ? 2 : 1;
  }
  return n;
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  char dir[] = "/tmp/tpjb_thck_XXXXXX";
  CHECK(mkdtemp(dir) != NULL);
  tpjb_io_transient_thermal_series s, r;
  memset(&s, 0, sizeof s);
  memset(&r, 0, sizeof r);
  s.n_pads = r.n_pads = 3;
  s.rotating = r.rotating = 1;
  const long rows = 300; /* more than one growth of the reader's series */
  for (long k = 0; k < rows; k++) {
    CHECK_STATUS(tpjb_io_transient_thermal_series_grow(&s, ctx), TPJB_SUCCESS);
    double **a[32];
    int w[32];
    const int n = arrays(&s, a, w);
    for (int c = 0; c < n; c++)
      for (int j = 0; j < w[c]; j++)
        (*a[c])[k * w[c] + j] = k == 0 && c == 4 ? NAN : (1.0 + c) / 3.0 * exp(0.01 * k) - j * 1e-17;
    s.n++;
  }
  tpjb_io_transient_thermal_checkpoint k, q;
  memset(&k, 0, sizeof k);
  memset(&q, 0, sizeof q);
  snprintf(k.case_hash, sizeof k.case_hash, "0123456789abcdef");
  k.t = 123.456789012345678;
  k.dt = 1.0 / 3.0;
  k.h1 = TPJB_PI;
  k.h2 = 1e-300;
  k.n_hist = 2;
  k.ny = 1001;
  k.y = malloc(sizeof(double) * 3 * 1001);
  for (long i = 0; i < 3 * 1001; i++) k.y[i] = 313.15 + sin((double)i) * 1e3;
  k.steps = 71;
  k.rejected = 1;
  k.static_iterations = 405;
  k.dt_min = 0.025;
  k.dt_max = 90.0;
  k.windows = 36;
  k.mech_steps = 13527;
  k.balance = 2.5e-16;
  CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_write(dir, &k, &s, ctx), TPJB_SUCCESS);
  CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_read(dir, &q, &r, ctx), TPJB_SUCCESS);
  CHECK_STR(q.case_hash, k.case_hash);
  CHECK(q.t == k.t && q.dt == k.dt && q.h1 == k.h1 && q.h2 == k.h2 && q.n_hist == 2);
  CHECK(q.steps == 71 && q.rejected == 1 && q.static_iterations == 405 && q.windows == 36 &&
        q.mech_steps == 13527);
  CHECK(q.dt_min == k.dt_min && q.dt_max == k.dt_max && q.balance == k.balance);
  CHECK(q.ny == k.ny && q.y && memcmp(q.y, k.y, sizeof(double) * 3 * 1001) == 0);
  CHECK(r.n == rows);
  {
    double **a[32], **b[32];
    int w[32], wb[32];
    const int n = arrays(&s, a, w);
    arrays(&r, b, wb);
    int same = 1;
    for (int c = 0; c < n; c++)
      same &= memcmp(*a[c], *b[c], sizeof(double) * (size_t)rows * (size_t)w[c]) == 0;
    CHECK(same); /* bit for bit, the NaN too */
    CHECK(isnan(r.journal_x[0]));
  }
  /* the cold start: no state, one row */
  tpjb_io_transient_thermal_checkpoint cold;
  memset(&cold, 0, sizeof cold);
  snprintf(cold.case_hash, sizeof cold.case_hash, "fedcba9876543210");
  cold.n_hist = -1;
  const long n_all = s.n;
  s.n = 1;
  CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_write(dir, &cold, &s, ctx), TPJB_SUCCESS);
  CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_read(dir, &q, &r, ctx), TPJB_SUCCESS);
  CHECK(q.n_hist == -1 && q.ny == 0 && r.n == 1 && r.time[0] == s.time[0]);
  s.n = n_all;
  /* the Morton loop's record (format 2): written, read back bit for bit */
  {
    const int W = 11;
    const long NL = 777;
    k.has_loop = 1;
    k.loop_width = W;
    k.n_loop = NL;
    k.loop = malloc(sizeof(double) * NL);
    k.loop_series = malloc(sizeof(double) * (size_t)rows * W);
    for (long i = 0; i < NL; i++) k.loop[i] = cos((double)i) / 7.0;
    for (long i = 0; i < rows * W; i++) k.loop_series[i] = i == 5 ? NAN : sin(0.1 * i) * 1e-5;
    CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_write(dir, &k, &s, ctx), TPJB_SUCCESS);
    tpjb_io_transient_thermal_checkpoint m;
    memset(&m, 0, sizeof m);
    m.has_loop = 1;
    m.loop_width = W;
    CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_read(dir, &m, &r, ctx), TPJB_SUCCESS);
    CHECK(m.has_loop == 1 && m.loop_width == W && m.n_loop == NL && r.n == rows);
    CHECK(m.loop && memcmp(m.loop, k.loop, sizeof(double) * NL) == 0);
    CHECK(m.loop_series &&
          memcmp(m.loop_series, k.loop_series, sizeof(double) * (size_t)rows * W) == 0);
    /* another width: refused; a run without the loop: refused, named */
    m.loop_width = W + 1;
    CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_read(dir, &m, &r, ctx), TPJB_ERR_INPUT);
    m.has_loop = 0;
    CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_read(dir, &m, &r, ctx), TPJB_ERR_INPUT);
    CHECK(strstr(tpjb_ctx_message(ctx), "another case or transient section") != NULL);
    /* a run with the loop, a checkpoint without its record: refused */
    k.has_loop = 0;
    CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_write(dir, &k, &s, ctx), TPJB_SUCCESS);
    m.has_loop = 1;
    m.loop_width = W;
    CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_read(dir, &m, &r, ctx), TPJB_ERR_INPUT);
    CHECK(strstr(tpjb_ctx_message(ctx), "no state of the Morton loop") != NULL);
    CHECK(r.n == 0);
    /* a bearing case's reader (loop_optional): the same file read, as one
     * without the record (has_loop 0 on return, no state) */
    m.has_loop = m.loop_optional = 1;
    m.loop_width = 0;
    CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_read(dir, &m, &r, ctx), TPJB_SUCCESS);
    CHECK(m.has_loop == 0 && m.loop_optional == 1 && m.n_loop == 0 && r.n == rows &&
          m.t == k.t);
    m.loop_optional = 0;
    /* the format's version: 1 read (no record), a later one refused */
    char pth[256];
    snprintf(pth, sizeof pth, "%s/checkpoint", dir);
    FILE *g = fopen(pth, "r+");
    CHECK(g != NULL);
    if (g) {
      CHECK(fseek(g, (long)strlen("tpjb thermal transient checkpoint "), SEEK_SET) == 0);
      CHECK(fgetc(g) == '2');
      fseek(g, (long)strlen("tpjb thermal transient checkpoint "), SEEK_SET);
      fputc('1', g);
      fclose(g);
    }
    m.has_loop = 0;
    CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_read(dir, &m, &r, ctx), TPJB_SUCCESS);
    CHECK(r.n == rows && m.t == k.t);
    g = fopen(pth, "r+");
    if (g) {
      fseek(g, (long)strlen("tpjb thermal transient checkpoint "), SEEK_SET);
      fputc('3', g);
      fclose(g);
    }
    CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_read(dir, &m, &r, ctx), TPJB_ERR_INPUT);
    CHECK(strstr(tpjb_ctx_message(ctx), "format 3") != NULL);
    /* a bearing case's record: width 0 (no series of its own), the state
     * bit for bit; read by a reader of another width, refused */
    {
      tpjb_io_transient_thermal_checkpoint b0 = k;
      b0.has_loop = 1;
      b0.loop_width = 0;
      b0.loop_series = NULL;
      CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_write(dir, &b0, &s, ctx), TPJB_SUCCESS);
      m.has_loop = m.loop_optional = 1;
      m.loop_width = 0;
      CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_read(dir, &m, &r, ctx), TPJB_SUCCESS);
      CHECK(m.has_loop == 1 && m.n_loop == NL && r.n == rows &&
            memcmp(m.loop, k.loop, sizeof(double) * NL) == 0);
      m.loop_optional = 0;
      m.loop_width = W;
      CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_read(dir, &m, &r, ctx), TPJB_ERR_INPUT);
      b0.loop_width = -1;
      CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_write(dir, &b0, &s, ctx), TPJB_ERR_INPUT);
    }
    free(k.loop);
    free(k.loop_series);
    k.loop = k.loop_series = NULL;
    k.n_loop = 0;
    free(m.loop);
    free(m.loop_series);
    free(m.y);
  }
  /* another pad count: refused */
  CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_write(dir, &k, &s, ctx), TPJB_SUCCESS);
  r.n_pads = 5;
  CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_read(dir, &q, &r, ctx), TPJB_ERR_INPUT);
  r.n_pads = 3;
  /* truncated: refused */
  char path[256];
  snprintf(path, sizeof path, "%s/checkpoint", dir);
  FILE *f = fopen(path, "r+");
  CHECK(f != NULL);
  if (f) {
    fseek(f, 0, SEEK_END);
    const long size = ftell(f);
    fclose(f);
    CHECK(truncate(path, size / 2) == 0);
  }
  CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_read(dir, &q, &r, ctx), TPJB_ERR_INPUT);
  /* a mechanical run's checkpoint: refused, named */
  f = fopen(path, "w");
  if (f) {
    fputs("{\"kind\": \"tpjb transient checkpoint\", \"version\": 1}\n", f);
    fclose(f);
  }
  CHECK_STATUS(tpjb_io_transient_thermal_checkpoint_read(dir, &q, &r, ctx), TPJB_ERR_INPUT);
  CHECK(strstr(tpjb_ctx_message(ctx), "not a thermal transient's checkpoint") != NULL);
  unlink(path);
  rmdir(dir);
  free(k.y);
  free(q.y);
  tpjb_io_transient_thermal_series_free(&s);
  tpjb_io_transient_thermal_series_free(&r);
  tpjb_ctx_destroy(&ctx);
  return test_report("test_thermal_checkpoint");
}
