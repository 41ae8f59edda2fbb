/* tpjb output: small helpers of the writers and of the readers of a
 * results folder: the growing text buffer, texts written whole or not at
 * all, JSON numbers and lookups, the film temperature in the order of the
 * output files. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "output_impl.h"

void tpjb__sbuf_printf(tpjb__sbuf *b, const char *fmt, ...) {
  if (b->failed) return;
  for (;;) {
    va_list ap;
    va_start(ap, fmt);
    size_t room = b->s ? b->cap - b->n : 0;
    int k = vsnprintf(b->s ? b->s + b->n : NULL, room, fmt, ap);
    va_end(ap);
    if (k < 0) {
      b->failed = 1;
      return;
    }
    if (b->s && (size_t)k < room) {
      b->n += (size_t)k;
      return;
    }
    size_t nc = b->cap ? 2 * b->cap : 65536;
    while (nc < b->n + (size_t)k + 1) nc *= 2;
    char *ns = realloc(b->s, nc);
    if (!ns) {
      b->failed = 1;
      return;
    }
    b->s = ns;
    b->cap = nc;
  }
}

void tpjb__sbuf_append(tpjb__sbuf *b, const char *data, size_t n) {
  if (b->failed) return;
  if (!b->s || b->n + n + 1 > b->cap) {
    size_t nc = b->cap ? 2 * b->cap : 65536;
    while (nc < b->n + n + 1) nc *= 2;
    char *ns = realloc(b->s, nc);
    if (!ns) {
      b->failed = 1;
      return;
    }
    b->s = ns;
    b->cap = nc;
  }
  memcpy(b->s + b->n, data, n);
  b->n += n;
  b->s[b->n] = '\0';
}

void tpjb__sbuf_free(tpjb__sbuf *b) {
  free(b->s);
  b->s = NULL;
  b->n = b->cap = 0;
  b->failed = 0;
}

int tpjb__sbuf_write(tpjb__sbuf *b, const char *path, tpjb_ctx *ctx) {
  if (b->failed)
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "%s: out of memory", path);
  return tpjb_io_write_atomic(path, b->s ? b->s : "", b->n, ctx);
}

int tpjb__mtext_open(tpjb__mtext *t, tpjb_ctx *ctx) {
  t->s = NULL;
  t->n = 0;
  t->f = open_memstream(&t->s, &t->n);
  return t->f ? TPJB_SUCCESS : TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
}

int tpjb__mtext_write(tpjb__mtext *t, const char *dir, const char *name,
                      tpjb_ctx *ctx) {
  int failed = ferror(t->f);
  if (fclose(t->f) != 0) failed = 1;
  int st;
  char path[4096];
  if (failed) {
    st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "%s/%s: out of memory", dir, name);
  } else if ((size_t)snprintf(path, sizeof path, "%s/%s", dir, name) >= sizeof path) {
    st = TPJB_ERROR(ctx, TPJB_ERR_IO, "%s: path too long", dir);
  } else {
    st = tpjb_io_write_atomic(path, t->s ? t->s : "", t->n, ctx);
  }
  free(t->s);
  t->s = NULL;
  return st;
}



json_t *tpjb__jget(const json_t *root, const char *path) {
  const json_t *cur = root;
  char seg[64];
  const char *s = path;
  while (cur && *s) {
    size_t n = strcspn(s, ".");
    if (n >= sizeof seg) return NULL;
    memcpy(seg, s, n);
    seg[n] = '\0';
    s += n;
    if (*s == '.') s++;
    if (json_is_array(cur)) {
      char *end;
      long i = strtol(seg, &end, 10);
      if (*end || i < 0) return NULL;
      cur = json_array_get(cur, (size_t)i);
    } else if (json_is_object(cur)) {
      cur = json_object_get(cur, seg);
    } else {
      return NULL;
    }
  }
  return (json_t *)cur;
}

double tpjb__jnum(const json_t *root, const char *path) {
  const json_t *v = tpjb__jget(root, path);
  return json_is_number(v) ? json_number_value(v) : NAN;
}

const char *tpjb__jstr(const json_t *root, const char *path) {
  const json_t *v = tpjb__jget(root, path);
  return json_is_string(v) ? json_string_value(v) : NULL;
}



int tpjb__film_T_of(const tpjb_bearing *b, int pad, tpjb__film_T *ft) {
  ft->ny = 0;
  ft->T = tpjb_bearing_pad_temperature(b, pad, &ft->ny);
  if (!ft->T) ft->ny = 0;
  return ft->T != NULL;
}

double tpjb__film_T_layer_C(const tpjb__film_T *ft, size_t c, int l) {
  /* energy layer ny - 1 touches the journal */
  return ft->T[c * (size_t)ft->ny + (size_t)(ft->ny - 1 - l)] - 273.15;
}

double tpjb__film_T_mean_C(const tpjb__film_T *ft, size_t c) {
  double s = 0.0;
  for (int l = 0; l < ft->ny; l++) s += ft->T[c * (size_t)ft->ny + l];
  return s / ft->ny - 273.15;
}

/* The case's model options by their YAML names (docs/user/input.md
 * "model"): one table for the summary and the case echo. */
const char *tpjb__level_name(tpjb_level l) {
  return l == TPJB_LEVEL_HD ? "hd" : l == TPJB_LEVEL_THD ? "thd" : "tehd";
}
const char *tpjb__cavitation_name(tpjb_cavitation c) {
  return c == TPJB_CAVITATION_JFO ? "jfo" : "reynolds";
}
const char *tpjb__energy_name(int form) {
  static const char *const en[] = {"slices", "3d", "bulk"};
  return form >= 0 && form < 3 ? en[form] : "slices";
}
const char *tpjb__mixing_name(int form) {
  static const char *const mx[] = {"supply_flow", "plant", "carry_over"};
  return form >= 0 && form < 3 ? mx[form] : "supply_flow";
}
