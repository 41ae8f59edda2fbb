/* Helpers of the verification tests that start from built-in cases. */
#ifndef TPJB_VERIFY_IO_H
#define TPJB_VERIFY_IO_H
#include <stdio.h>
#include <stdlib.h>

#include "tpjb/io.h"
#include "tpjb/tpjb.h"

/* Read a built-in case (or file) with --set overrides; exits on error. */
static inline void verify_load(tpjb_ctx *ctx, tpjb_case *c, const char *name,
                        const char **sets, int n) {
  if (tpjb_io_case_read(name, sets, n, c, ctx) < 0) {
    fprintf(stderr, "case %s: %s\n", name, tpjb_ctx_message(ctx));
    exit(1);
  }
}

/* Create, solve statically, destroy; returns the solve's status. */
static inline int verify_solve(tpjb_ctx *ctx, const tpjb_case *c,
                        tpjb_bearing_result *r) {
  tpjb_bearing *b = NULL;
  int st = tpjb_bearing_create(c, ctx, &b);
  if (st >= 0) st = tpjb_bearing_solve_static(b, ctx, r);
  if (st < 0) fprintf(stderr, "solve %s: %s\n", c->name, tpjb_ctx_message(ctx));
  tpjb_bearing_destroy(&b);
  return st;
}
#endif
