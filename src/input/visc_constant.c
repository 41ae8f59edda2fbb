/* tpjb input: the viscosity law `constant` (docs/theory/lubricant.md §2):
 * mu (Pa s). Its rule (mu > 0) is the law's check in src/lubricant. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>

#include "schema.h"

static int constant_finish(rd *r, const item *map, void *dst,
                           const item *vals) {
  (void)map, (void)vals;
  return tpjb__visc_check(r, dst);
}

static const key constant_keys[] = {
    VIS_TAG, VIS("mu", mu, TPJB_QTY_DYNAMIC_VISCOSITY, REQ), VIS_BARUS};
static const section constant_section =
    SECTION(constant_keys, 0, constant_finish);

static void constant_json(const tpjb_viscosity_params *v, json_t *o) {
  json_object_set_new(o, "mu_Pa_s", tpjb__json_num(v->mu));
}

const tpjb__visc_law tpjb__visc_constant = {&constant_section, constant_json};
