/* tpjb input: the text of a case source (a file, else a built-in case)
 * and whole files read for the readers of a results folder. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "input_impl.h"

int tpjb__read_file(const char *path, char **text, size_t *len,
                    tpjb_ctx *ctx) {
  *text = NULL;
  *len = 0;
  FILE *f = fopen(path, "rb");
  if (!f)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s: cannot open: %s", path,
                      strerror(errno));
  char *s = NULL;
  size_t n = 0, cap = 0;
  int nomem = 0;
  char chunk[65536];
  size_t got;
  while ((got = fread(chunk, 1, sizeof chunk, f)) > 0 && !nomem) {
    if (n + got + 1 > cap) {
      size_t ncap = cap ? 2 * cap : 2 * sizeof chunk;
      while (ncap < n + got + 1)
        ncap *= 2;
      char *ns = realloc(s, ncap);
      if (!ns) {
        nomem = 1;
        break;
      }
      s = ns;
      cap = ncap;
    }
    memcpy(s + n, chunk, got);
    n += got;
  }
  int err = ferror(f);
  fclose(f);
  if (err) {
    free(s);
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s: cannot read", path);
  }
  if (nomem) {
    free(s);
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "%s: out of memory", path);
  }
  if (!s && !(s = malloc(1)))
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
  s[n] = '\0';
  *text = s;
  *len = n;
  return TPJB_SUCCESS;
}

/* The text of a case source: a file, else a built-in case (as
 * tpjb_io_case_read). On failure the reader's own message. */
int tpjb__case_source(const char *source, char **text, size_t *len,
                      tpjb_ctx *ctx) {
  *text = NULL;
  *len = 0;
  FILE *f = source ? fopen(source, "rb") : NULL;
  if (f) {
    fclose(f);
    return tpjb__read_file(source, text, len, ctx);
  }
  const char *b = source ? tpjb_io_builtin_text(source) : NULL;
  if (!b) { /* the reader's message (names the built-in cases) */
    tpjb_case c;
    int st = tpjb_io_case_read(source, NULL, 0, &c, ctx);
    return st ? st : TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s: cannot open", source);
  }
  size_t n = tpjb__builtin_length(source);
  char *t = malloc(n + 1);
  if (!t) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
  memcpy(t, b, n);
  t[n] = '\0';
  *text = t;
  *len = n;
  return TPJB_SUCCESS;
}

int tpjb_io_case_read_output(const char *source, const char *const *sets,
                             int n_sets, tpjb_case *out, tpjb_io_output *oo,
                             tpjb_ctx *ctx) {
  char *text;
  size_t len;
  int st = tpjb__case_source(source, &text, &len, ctx);
  if (st) return st;
  st = tpjb__io_case_parse_output(text, len, source, sets, n_sets, NULL, out,
                                  oo, ctx);
  free(text);
  return st;
}
