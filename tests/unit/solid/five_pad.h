/* The five-pad pad of paper 000 shared by the solid tests: half model,
 * 40 x 5 x 10 cells, pivot at mid-arc, a 2 deg x 10 mm pivot patch. */
#ifndef TPJB_TEST_FIVE_PAD_H
#define TPJB_TEST_FIVE_PAD_H

#include "solid/solid_internal.h"

static void five_pad_params(tpjb_solid_params *p) {
  tpjb_solid_params_default(p);
  p->R_face = 0.070124;
  p->thickness = 0.019;
  p->arc = 56.3 * TPJB_PI / 180.0;
  p->length = 0.056;
  p->half = 1;
  p->n_theta = 40;
  p->n_r = 5;
  p->n_z = 10;
  p->pivot_frac = 0.5;
  p->patch_theta = 2.0 * TPJB_PI / 180.0;
  p->patch_z = 0.01;
}

#endif
