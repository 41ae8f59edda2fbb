/* Built-in cases (src/input/builtin.c): the embedded text is the file
 * cases/NAME.yaml byte for byte, every case has a description, and every
 * case reads and passes the library check. Runs in the source folder. */
#include <stdlib.h>

#include "input/input_impl.h"
#include "test.h"

static char *slurp(const char *path, size_t *len) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  char *buf = malloc(1 << 20);
  *len = buf ? fread(buf, 1, (1 << 20) - 1, f) : 0;
  fclose(f);
  if (buf) buf[*len] = '\0';
  return buf;
}

int main(void) {
  tpjb_ctx *ctx;
  CHECK_STATUS(tpjb_ctx_create(NULL, &ctx), TPJB_SUCCESS);
  int n = tpjb_io_builtin_count();
  CHECK(n >= 3);
  int have_default = 0;
  for (int i = 0; i < n; i++) {
    const char *name = tpjb_io_builtin_name(i);
    const char *desc = tpjb_io_builtin_description(i);
    CHECK(name && desc && strlen(desc) > 10);
    CHECK(desc && desc[0] != '#' && !strchr(desc, '\n'));
    if (!name) continue;
    have_default |= !strcmp(name, TPJB_IO_DEFAULT_CASE);
    char path[256];
    snprintf(path, sizeof path, "cases/%s.yaml", name);
    size_t len = 0;
    char *file = slurp(path, &len);
    CHECK(file != NULL);
    const char *text = tpjb_io_builtin_text(name);
    CHECK(text != NULL);
    if (file && text) {
      CHECK(strlen(text) == len);
      CHECK(tpjb__builtin_length(name) == len);
      CHECK(memcmp(file, text, len) == 0);
    }
    free(file);
    tpjb_case c;
    int st = tpjb_io_case_read(name, NULL, 0, &c, ctx);
    CHECK_STATUS(st, TPJB_SUCCESS);
    if (st) fprintf(stderr, "%s: %s\n", name, tpjb_ctx_message(ctx));
    /* the file and the built-in give the same case */
    tpjb_case d;
    CHECK_STATUS(tpjb_io_case_read(path, NULL, 0, &d, ctx), TPJB_SUCCESS);
    CHECK(c.bearing.n_pads == d.bearing.n_pads);
    CHECK(c.operating.speed == d.operating.speed);
    CHECK_STR(c.name, d.name);
  }
  CHECK(have_default);
  CHECK(tpjb_io_builtin_name(n) == NULL && tpjb_io_builtin_name(-1) == NULL);
  CHECK(tpjb_io_builtin_description(n) == NULL);
  CHECK(tpjb_io_builtin_text("no-such-case") == NULL);
  CHECK(tpjb_io_builtin_text(NULL) == NULL);
  CHECK(tpjb__builtin_length("no-such-case") == 0);
  tpjb_ctx_destroy(&ctx);
  return test_report("test_builtin");
}
