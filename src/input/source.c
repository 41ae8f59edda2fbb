/* tpjb input: whole files read (case files, with the size limit of a
 * case; the files of a results folder for its readers). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <sys/stat.h>

#include "schema.h"

int tpjb__read_file(const char *path, char **text, size_t *len, tpjb_ctx *ctx) {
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
  int err = ferror(f) ? (errno ? errno : EIO) : 0; /* before fclose */
  fclose(f);
  if (err) { /* e.g. a folder: "Is a directory", as tpjb check says */
    free(s);
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s: cannot read: %s", path, strerror(err));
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

/* "the case is too large": the file's size (-1: unknown, more than the
 * limit) and the limit. */
int tpjb__too_large(tpjb_ctx *ctx, const char *file, long long size) {
  if (size < 0)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s:1:1: the case is too large (more than %u bytes; "
                      "the limit is %u bytes = %u MiB)",
                      file, MAX_INPUT_BYTES, MAX_INPUT_BYTES,
                      MAX_INPUT_BYTES >> 20);
  return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                    "%s:1:1: the case is too large (%lld bytes = %.1f MiB; "
                    "the limit is %u bytes = %u MiB)",
                    file, size, (double)size / 1048576.0, MAX_INPUT_BYTES,
                    MAX_INPUT_BYTES >> 20);
}

/* Size of an open file: -1 when not a regular file. */
long long tpjb__file_size(FILE *f) {
  struct stat sb;
  if (fstat(fileno(f), &sb) != 0 || !S_ISREG(sb.st_mode)) return -1;
  return (long long)sb.st_size;
}

/* A case file's text (malloc'd through ctx, NUL-terminated): 0; 1 when
 * there is no such file (not an error code); TPJB_ERR_NOMEM; too large. */
int tpjb__read_case_text(tpjb_ctx *ctx, const char *path, char **buf,
                         size_t *len) {
  FILE *f = fopen(path, "rb");
  if (!f) return 1; /* no such file (not an error code) */
  size_t cap = 8192, n = 0;
  char *b = tpjb_malloc(ctx, cap + 1);
  while (b) {
    size_t got = fread(b + n, 1, cap - n, f);
    n += got;
    if (n < cap || n > MAX_INPUT_BYTES) break;
    char *nb = tpjb_malloc(ctx, 2 * cap + 1);
    if (nb) memcpy(nb, b, n);
    tpjb_free(ctx, b);
    b = nb;
    cap *= 2;
  }
  long long size = n > MAX_INPUT_BYTES ? tpjb__file_size(f) : 0;
  fclose(f);
  if (!b) return TPJB_ERR_NOMEM;
  if (n > MAX_INPUT_BYTES) {
    tpjb_free(ctx, b);
    return tpjb__too_large(ctx, path, size >= (long long)n ? size : -1);
  }
  b[n] = '\0';
  *buf = b;
  *len = n;
  return 0;
}
