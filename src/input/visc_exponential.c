/* tpjb input: the viscosity law `exponential` (docs/theory/lubricant.md
 * §2): mu0 exp(-beta (T - T0)). Its rules are the law's check in
 * src/lubricant. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>

#include "schema.h"

static int exponential_finish(rd *r, const item *map, void *dst,
                              const item *vals) {
  (void)map, (void)vals;
  return tpjb__visc_check(r, dst);
}

static const key exponential_keys[] = {
    VIS_TAG, VIS("mu0", mu0, TPJB_QTY_DYNAMIC_VISCOSITY, REQ),
    VIS("T0", T0, TPJB_QTY_TEMPERATURE, REQ),
    VIS("beta", beta, TPJB_QTY_INVERSE_TEMPERATURE, REQ), VIS_BARUS};
static const section exponential_section =
    SECTION(exponential_keys, 0, exponential_finish);

static void exponential_json(const tpjb_viscosity_params *v, json_t *o) {
  json_object_set_new(o, "mu0_Pa_s", tpjb__json_num(v->mu0));
  json_object_set_new(o, "T0_C", tpjb__json_num(v->T0 - 273.15));
  json_object_set_new(o, "beta_1_K", tpjb__json_num(v->beta));
}

const tpjb__visc_law tpjb__visc_exponential = {&exponential_section,
                                               exponential_json};
