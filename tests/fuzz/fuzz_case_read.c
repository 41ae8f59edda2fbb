/* libFuzzer target: the case reader on arbitrary bytes (docs/dev/code.md
 * rule 14). Every input must give TPJB_SUCCESS or an error with a
 * non-empty message, without crashing, leaking or reading out of bounds.
 * The first line of the input, when it starts with "#set ", is used as
 * one --set override so that the override path is fuzzed too. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "input/input_impl.h"
#include "tpjb/io.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* One unit system for the whole run (reading the database costs ms). */
static tpjb_units *units;
static tpjb_ctx *units_ctx;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (!units_ctx && tpjb_ctx_create(NULL, &units_ctx) == TPJB_SUCCESS)
    tpjb_units_create(units_ctx, &units);
  tpjb_ctx *ctx = NULL;
  if (tpjb_ctx_create(NULL, &ctx) != TPJB_SUCCESS) return 0;
  const char *text = (const char *)data;
  char set[256];
  const char *sets[1] = {set};
  int n_sets = 0;
  if (size > 5 && memcmp(text, "#set ", 5) == 0) {
    const char *nl = memchr(text, '\n', size);
    size_t n = nl ? (size_t)(nl - text) - 5 : size - 5;
    if (n < sizeof set && !memchr(text + 5, '\0', n)) {
      memcpy(set, text + 5, n);
      set[n] = '\0';
      n_sets = 1;
    }
  }
  tpjb_case *c = malloc(sizeof *c);
  if (c) {
    int st = tpjb__io_case_parse_units(text, size, "fuzz.yaml", sets, n_sets,
                                       units, c, ctx);
    if (st != TPJB_SUCCESS && tpjb_ctx_message(ctx)[0] == '\0') abort();
    /* a bearing case that reads must pass the library's check; a rotor
     * document on constant-coefficient supports has no bearing (0 pads) */
    if (st == TPJB_SUCCESS && c->bearing.n_pads > 0 &&
        tpjb_case_check(c, ctx) != TPJB_SUCCESS)
      abort();
  }
  free(c);
  tpjb_ctx_destroy(&ctx);
  return 0;
}
