/* What verify_transient_expansion and verify_transient_expramp share: the
 * samples of a run (the journal's X, Y, or up to four rotor nodes' x, y),
 * the difference of two runs over the motion of the reference and the
 * film expansion's counters in words (docs/theory/transient.md T17). */
#ifndef TPJB_VERIFY_EXPANSION_COMMON_H
#define TPJB_VERIFY_EXPANSION_COMMON_H

#include <math.h>
#include <stdio.h>

#include "tpjb/io.h"
#include "tpjb/tpjb.h"

#define VE_CAP 4096

typedef struct {
  long k;
  int n, m; /* state size; coordinates kept per sample */
  const tpjb_transient *tr;
  int nodes[4], n_nodes;
  double cb; /* the journal's scale (verify_transient_expansion's case 5) */
  double v[VE_CAP][8];
} ve_trace;

/* tpjb_transient_run's sample callback (u: a ve_trace) */
static inline int ve_keep(double t, int n, const double *x, const double *v, void *u) {
  (void)t;
  (void)v;
  ve_trace *tc = u;
  if (tc->k >= VE_CAP) return 0;
  if (tc->n_nodes) {
    for (int j = 0; j < tc->n_nodes; j++) {
      double q[4];
      tpjb_transient_rotor_node(tc->tr, x, tc->nodes[j], q);
      tc->v[tc->k][2 * j] = q[0];
      tc->v[tc->k][2 * j + 1] = q[1];
    }
    tc->m = 2 * tc->n_nodes;
  } else {
    tc->v[tc->k][0] = x[0];
    tc->v[tc->k][1] = x[1];
    tc->m = 2;
  }
  tc->n = n;
  tc->k++;
  return 0;
}

/* largest |a - b| over the largest motion of b from its first sample (that
 * motion in *motion unless NULL) */
static inline double ve_rel_diff(const ve_trace *a, const ve_trace *b, double *motion) {
  double d = 0.0, s = 0.0;
  for (long k = 0; k < a->k && k < b->k; k++)
    for (int i = 0; i < b->m; i++) {
      d = fmax(d, fabs(a->v[k][i] - b->v[k][i]));
      s = fmax(s, fabs(b->v[k][i] - b->v[0][i]));
    }
  if (motion) *motion = s;
  return s > 0.0 ? d / s : INFINITY;
}

/* the built-in rotor-paper000-w1 with its bearings on 30 x 10 cells (the
 * transient verifications' coarse mesh) into rc */
static inline int ve_read_w1_coarse(tpjb_io_rotor_case *rc, tpjb_ctx *ctx) {
  const int st = tpjb_io_rotor_read("rotor-paper000-w1", NULL, 0, rc, ctx);
  for (int k = 0; !st && k < rc->rotor.n_supports; k++) {
    rc->rotor.supports[k].bearing.mesh.nx = 30;
    rc->rotor.supports[k].bearing.mesh.nz = 10;
  }
  return st;
}

static inline void ve_print_stats(const char *what, const tpjb_transient_stats *st) {
  printf("%s: %ld steps, %ld rejected, %ld residuals, %ld jacobians, %ld "
         "samples; expanded %ld, renewals %ld, checks %ld, paused %ld, error "
         "%.3g of the tolerance\n",
         what, st->steps, st->rejected, st->residuals, st->jacobians,
         st->samples, st->film_expanded, st->film_refreshes, st->film_checks,
         st->film_paused, st->film_error);
}

#endif
