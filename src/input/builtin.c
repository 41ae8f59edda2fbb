/* tpjb io: the built-in cases (docs/user/cli.md, cases/README.md).
 *
 * The texts are the files cases/NAME.yaml, embedded at build time by
 * src/input/CMakeLists.txt into builtin_cases.inc (in the build tree), so the
 * built-in text and the file are the same by construction. The one-line
 * description is the file's first line, a comment "# ...". */
#include <string.h>

#include "input_impl.h"

typedef struct {
  const char *name;
  const char *description;
  const char *text;
  size_t len;
} builtin_case;

/* builtin_cases[] and BUILTIN_COUNT */
#include "builtin_cases.inc"

int tpjb_io_builtin_count(void) {
  return BUILTIN_COUNT;
}

const char *tpjb_io_builtin_name(int i) {
  return (i >= 0 && i < BUILTIN_COUNT) ? builtin_cases[i].name : NULL;
}

const char *tpjb_io_builtin_description(int i) {
  return (i >= 0 && i < BUILTIN_COUNT) ? builtin_cases[i].description : NULL;
}

static const builtin_case *find(const char *name) {
  if (!name) return NULL;
  for (int i = 0; i < BUILTIN_COUNT; i++)
    if (!strcmp(name, builtin_cases[i].name)) return &builtin_cases[i];
  return NULL;
}

const char *tpjb_io_builtin_text(const char *name) {
  const builtin_case *b = find(name);
  return b ? b->text : NULL;
}

size_t tpjb__builtin_length(const char *name) {
  const builtin_case *b = find(name);
  return b ? b->len : 0;
}
