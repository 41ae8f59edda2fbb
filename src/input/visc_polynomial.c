/* tpjb input: the viscosity law `polynomial` (docs/theory/lubricant.md
 * §2; paper 000 eq. 2). Its rules are the law's check in src/lubricant. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>

#include "schema.h"

static int polynomial_finish(rd *r, const item *map, void *dst,
                             const item *vals) {
  (void)map, (void)vals;
  return tpjb__visc_check(r, dst);
}

static const key polynomial_keys[] = {
    VIS_TAG,
    VIS("mu0", mu0, TPJB_QTY_DYNAMIC_VISCOSITY, REQ),
    VIS("T_ref", T_ref, TPJB_QTY_TEMPERATURE, REQ),
    VIS("p_ref", p_ref, TPJB_QTY_PRESSURE, 0),
    VIS("b_p1", b_p1, TPJB_QTY_INVERSE_PRESSURE, 0),
    VIS("b_t1", b_t1, TPJB_QTY_INVERSE_TEMPERATURE, REQ),
    {"b_t2", tpjb__read_num_si, offsetof(tpjb_viscosity_params, b_t2), 0,
     TPJB_QTY_NONE, -INF, INF, "1/K^2"},
    VIS_BARUS};
static const section polynomial_section =
    SECTION(polynomial_keys, 0, polynomial_finish);

static void polynomial_json(const tpjb_viscosity_params *v, json_t *o) {
  json_object_set_new(o, "mu0_Pa_s", tpjb__json_num(v->mu0));
  json_object_set_new(o, "T_ref_C", tpjb__json_num(v->T_ref - 273.15));
}

const tpjb__visc_law tpjb__visc_polynomial = {&polynomial_section,
                                              polynomial_json};
