/* tpjb input: the viscosity law `walther` (ASTM D341 and its variants;
 * docs/theory/lubricant.md §2, L9-L10): two forms, fitted from two points
 * (nu1, T1, nu2, T2) or the constants A, B; the logarithm, the offset and
 * the temperature unit. Which keys make a form is checked here; the
 * values' rules (nu + offset > 1 cSt, T2 > T1, nu2 < nu1, ...) are the
 * law's check in src/lubricant/viscosity.c, located at the key they name. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>

#include "schema.h"

static const char *const log_names[] = {"ln", "log10"};
static const double log_values[] = {2.71828182845904523536, 10.0};
static const enum_spec log_enum = {2, log_names, NULL, log_values, 0};
static const char *const tunit_names[] = {"K", "R"};
static const double tunit_values[] = {1.0, 1.8};
static const enum_spec tunit_enum = {2, tunit_names, NULL, tunit_values, 0};

static int walther_finish(rd *r, const item *map, void *dst, const item *vals);

static const key walther_keys[] = {
    VIS_TAG,
    VIS("nu1", nu1, TPJB_QTY_KINEMATIC_VISCOSITY, 0),
    VIS("T1", T1, TPJB_QTY_TEMPERATURE, 0),
    VIS("nu2", nu2, TPJB_QTY_KINEMATIC_VISCOSITY, 0),
    VIS("T2", T2, TPJB_QTY_TEMPERATURE, 0),
    VIS("A", A, TPJB_QTY_NONE, 0),
    VIS("B", B, TPJB_QTY_NONE, 0),
    {"log", tpjb__read_enum, offsetof(tpjb_viscosity_params, log_base), 0,
     TPJB_QTY_NONE, 0, 0, &log_enum},
    VIS("offset", offset, TPJB_QTY_NONE, 0),
    {"temperature_unit", tpjb__read_enum,
     offsetof(tpjb_viscosity_params, temperature_scale), 0, TPJB_QTY_NONE, 0, 0,
     &tunit_enum},
    VIS_BARUS};
static const section walther_section = SECTION(walther_keys, 0, walther_finish);

/* The form: fitted from (nu1, T1, nu2, T2) or given A, B; then the law's
 * rules. */
static int walther_finish(rd *r, const item *map, void *dst, const item *vals) {
  tpjb_viscosity_params *v = dst;
  static const char *const fit[] = {"nu1", "T1", "nu2", "T2"};
  static const char *const ab[] = {"A", "B"};
  const section *sec = &walther_section;
  const item *first_ab = NULL;
  int n_fit = 0, n_ab = 0, st;
  for (int i = 0; i < 4; i++)
    if (tpjb__val_of(sec, vals, fit[i])) n_fit++;
  for (int i = 0; i < 2; i++)
    if (tpjb__val_of(sec, vals, ab[i]))
      n_ab++, first_ab = first_ab ? first_ab : tpjb__val_of(sec, vals, ab[i]);
  if (n_fit && n_ab) {
    const char *name = tpjb__val_of(sec, vals, "A") ? "A" : "B";
    size_t old = tpjb__push(r, name);
    st = FAIL(r, first_ab,
              "give either nu1, T1, nu2, T2 (a fit) or A, B, not both");
    tpjb__pop(r, old);
    return st;
  }
  if (!n_fit && !n_ab)
    return FAIL(r, map,
                "give nu1, T1, nu2, T2 (two viscosities to fit) or "
                "the constants A, B");
  const char *const *need = n_fit ? fit : ab;
  int n_need = n_fit ? 4 : 2;
  for (int i = 0; i < n_need; i++)
    if (!tpjb__val_of(sec, vals, need[i])) {
      size_t old = tpjb__push(r, need[i]);
      st = FAIL(r, map, "required key is missing (the %s form needs %s)",
                n_fit ? "fitted" : "constant",
                n_fit ? "nu1, T1, nu2 and T2" : "A and B");
      tpjb__pop(r, old);
      return st;
    }
  v->walther_fit = n_fit ? 1 : 0;
  return tpjb__visc_check(r, v);
}

static void walther_json(const tpjb_viscosity_params *v, json_t *o) {
  if (v->walther_fit) {
    json_object_set_new(o, "nu1_m2s", tpjb__json_num(v->nu1));
    json_object_set_new(o, "T1_C", tpjb__json_num(v->T1 - 273.15));
    json_object_set_new(o, "nu2_m2s", tpjb__json_num(v->nu2));
    json_object_set_new(o, "T2_C", tpjb__json_num(v->T2 - 273.15));
  } else {
    json_object_set_new(o, "A", tpjb__json_num(v->A));
    json_object_set_new(o, "B", tpjb__json_num(v->B));
  }
  json_object_set_new(o, "offset_cSt", tpjb__json_num(v->offset));
  json_object_set_new(o, "log_base", tpjb__json_num(v->log_base));
}

const tpjb__visc_law tpjb__visc_walther = {&walther_section, walther_json};
