/* tpjb input: the lubricant: section (docs/user/input.md "lubricant"):
 * the viscosity laws, the density models, the property polynomials. */
#define _POSIX_C_SOURCE 200809L
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "schema.h"

/* ---- lubricant ---------------------------------------------------------- */

#define VIS(name, field, kind, lo, hi, fl)                                     \
  NUM(name, tpjb_viscosity_params, field, kind, lo, hi, fl)
#define VIS_TAG                                                                \
  { "model", tpjb__read_tag, 0, 0, TPJB_QTY_NONE, 0, 0, NULL }
#define VIS_BARUS VIS("barus", barus, TPJB_QTY_INVERSE_PRESSURE, 0, INF, 0)
#define T_POS(name, T, field, fl)                                              \
  NUM(name, T, field, TPJB_QTY_TEMPERATURE, 0, INF, (fl) | LO_OPEN)

static const char *const log_names[] = {"ln", "log10"};
static const double log_values[] = {2.71828182845904523536, 10.0};
static const enum_spec log_enum = {2, log_names, NULL, log_values, 0};
static const char *const tunit_names[] = {"K", "R"};
static const double tunit_values[] = {1.0, 1.8};
static const enum_spec tunit_enum = {2, tunit_names, NULL, tunit_values, 0};

static int walther_finish(rd *r, const item *map, void *dst, const item *vals);

static const key visc_constant_keys[] = {
    VIS_TAG, VIS("mu", mu, TPJB_QTY_DYNAMIC_VISCOSITY, 0, INF, REQ | LO_OPEN),
    VIS_BARUS};
static const key visc_walther_keys[] = {
    VIS_TAG,
    VIS("nu1", nu1, TPJB_QTY_KINEMATIC_VISCOSITY, 0, INF, LO_OPEN),
    T_POS("T1", tpjb_viscosity_params, T1, 0),
    VIS("nu2", nu2, TPJB_QTY_KINEMATIC_VISCOSITY, 0, INF, LO_OPEN),
    T_POS("T2", tpjb_viscosity_params, T2, 0),
    VIS("A", A, TPJB_QTY_NONE, -INF, INF, 0),
    VIS("B", B, TPJB_QTY_NONE, 0, INF, LO_OPEN),
    {"log", tpjb__read_enum, offsetof(tpjb_viscosity_params, log_base), 0,
     TPJB_QTY_NONE, 0, 0, &log_enum},
    VIS("offset", offset, TPJB_QTY_NONE, 0, 1, HI_OPEN),
    {"temperature_unit", tpjb__read_enum,
     offsetof(tpjb_viscosity_params, temperature_scale), 0, TPJB_QTY_NONE, 0, 0,
     &tunit_enum},
    VIS_BARUS};
static const key visc_exponential_keys[] = {
    VIS_TAG, VIS("mu0", mu0, TPJB_QTY_DYNAMIC_VISCOSITY, 0, INF, REQ | LO_OPEN),
    T_POS("T0", tpjb_viscosity_params, T0, REQ),
    VIS("beta", beta, TPJB_QTY_INVERSE_TEMPERATURE, 0, INF, REQ), VIS_BARUS};
static const key visc_polynomial_keys[] = {
    VIS_TAG,
    VIS("mu0", mu0, TPJB_QTY_DYNAMIC_VISCOSITY, 0, INF, REQ | LO_OPEN),
    T_POS("T_ref", tpjb_viscosity_params, T_ref, REQ),
    VIS("p_ref", p_ref, TPJB_QTY_PRESSURE, -INF, INF, 0),
    VIS("b_p1", b_p1, TPJB_QTY_INVERSE_PRESSURE, -INF, INF, 0),
    VIS("b_t1", b_t1, TPJB_QTY_INVERSE_TEMPERATURE, -INF, INF, REQ),
    {"b_t2", tpjb__read_num_si, offsetof(tpjb_viscosity_params, b_t2), 0,
     TPJB_QTY_NONE, -INF, INF, "1/K^2"},
    VIS_BARUS};
static const section visc_constant = SECTION(visc_constant_keys, 0, NULL);
static const section visc_walther =
    SECTION(visc_walther_keys, 0, walther_finish);
static const section visc_exponential = SECTION(visc_exponential_keys, 0, NULL);
static const section visc_polynomial = SECTION(visc_polynomial_keys, 0, NULL);

static const char *const visc_names[] = {
#define TPJB_X_NAME(e, name) [e] = name,
    TPJB_VISCOSITY_LIST(TPJB_X_NAME)
#undef TPJB_X_NAME
};
static const section *const visc_secs[TPJB_VISCOSITY_COUNT] = {
    [TPJB_VISCOSITY_CONSTANT] = &visc_constant,
    [TPJB_VISCOSITY_WALTHER] = &visc_walther,
    [TPJB_VISCOSITY_EXPONENTIAL] = &visc_exponential,
    [TPJB_VISCOSITY_POLYNOMIAL] = &visc_polynomial,
};
static const variant_spec visc_variant = {
    "model",
    -1,
    TPJB_VISCOSITY_COUNT,
    visc_names,
    NULL,
    visc_secs,
    offsetof(tpjb_viscosity_params, model)};

/* Walther: fitted from (nu1, T1, nu2, T2) or given A, B. */
static int walther_finish(rd *r, const item *map, void *dst, const item *vals) {
  tpjb_viscosity_params *v = dst;
  static const char *const fit[] = {"nu1", "T1", "nu2", "T2"};
  static const char *const ab[] = {"A", "B"};
  const item *first_fit = NULL, *first_ab = NULL;
  int n_fit = 0, n_ab = 0, st;
  for (int i = 0; i < 4; i++)
    if (tpjb__val_of(&visc_walther, vals, fit[i]))
      n_fit++, first_fit =
                   first_fit ? first_fit : tpjb__val_of(&visc_walther, vals, fit[i]);
  for (int i = 0; i < 2; i++)
    if (tpjb__val_of(&visc_walther, vals, ab[i]))
      n_ab++,
          first_ab = first_ab ? first_ab : tpjb__val_of(&visc_walther, vals, ab[i]);
  if (n_fit && n_ab) {
    const char *name = tpjb__val_of(&visc_walther, vals, "A") ? "A" : "B";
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
    if (!tpjb__val_of(&visc_walther, vals, need[i])) {
      size_t old = tpjb__push(r, need[i]);
      st = FAIL(r, map, "required key is missing (the %s form needs %s)",
                n_fit ? "fitted" : "constant",
                n_fit ? "nu1, T1, nu2 and T2" : "A and B");
      tpjb__pop(r, old);
      return st;
    }
  v->walther_fit = n_fit ? 1 : 0;
  if (n_fit) {
    if (!(v->T2 > v->T1)) {
      size_t old = tpjb__push(r, "T2");
      st = FAIL(r, tpjb__val_of(&visc_walther, vals, "T2"),
                "must be above T1 = %g K, got %g K", v->T1, v->T2);
      tpjb__pop(r, old);
      return st;
    }
    if (!(v->nu2 < v->nu1)) {
      size_t old = tpjb__push(r, "nu2");
      st = FAIL(r, tpjb__val_of(&visc_walther, vals, "nu2"),
                "must be below nu1 = %g cSt (the viscosity falls with "
                "temperature), got %g cSt",
                v->nu1 * 1e6, v->nu2 * 1e6);
      tpjb__pop(r, old);
      return st;
    }
    const char *nk[2] = {"nu1", "nu2"};
    double nu[2] = {v->nu1, v->nu2};
    for (int i = 0; i < 2; i++)
      if (!(nu[i] * 1e6 + v->offset > 1.0)) {
        size_t old = tpjb__push(r, nk[i]);
        st = FAIL(r, tpjb__val_of(&visc_walther, vals, nk[i]),
                  "must be above %g cSt for the Walther law (nu + offset > 1 "
                  "cSt), got %g cSt",
                  1.0 - v->offset, nu[i] * 1e6);
        tpjb__pop(r, old);
        return st;
      }
  }
  return 0;
}

/* density: a number (constant) or a mapping of a model. */
#define DEN(name, field, kind, lo, hi, fl)                                     \
  NUM(name, tpjb_density_params, field, kind, lo, hi, fl)
#define DEN_TAG                                                                \
  { "model", tpjb__read_tag, 0, 0, TPJB_QTY_NONE, 0, 0, NULL }
static int read_coefficients(rd *r, const item *it, const key *k, void *dst);
static const key density_constant_keys[] = {
    DEN_TAG, DEN("rho", rho, TPJB_QTY_DENSITY, 0, INF, REQ | LO_OPEN)};
static const key density_linear_keys[] = {
    DEN_TAG, DEN("rho0", rho0, TPJB_QTY_DENSITY, 0, INF, REQ | LO_OPEN),
    T_POS("T0", tpjb_density_params, T0, REQ),
    DEN("expansion", expansion, TPJB_QTY_INVERSE_TEMPERATURE, 0, 0.01,
        REQ | HI_OPEN)};
static const key density_volume_keys[] = {
    DEN_TAG,
    T_POS("T_ref", tpjb_density_params, specific_volume.T_ref, REQ),
    {"coefficients", read_coefficients,
     offsetof(tpjb_density_params, specific_volume), REQ, TPJB_QTY_NONE, 0, 0,
     NULL}};
static const section density_constant = SECTION(density_constant_keys, 0, NULL);
static const section density_linear = SECTION(density_linear_keys, 0, NULL);
static const section density_volume = SECTION(density_volume_keys, 0, NULL);
static const char *const density_names[] = {
#define TPJB_X_NAME(e, name) [e] = name,
    TPJB_DENSITY_LIST(TPJB_X_NAME)
#undef TPJB_X_NAME
};
static const section *const density_secs[TPJB_DENSITY_COUNT] = {
    [TPJB_DENSITY_CONSTANT] = &density_constant,
    [TPJB_DENSITY_LINEAR] = &density_linear,
    [TPJB_DENSITY_SPECIFIC_VOLUME] = &density_volume,
};
static const variant_spec density_variant = {
    "model",
    TPJB_DENSITY_LINEAR,
    TPJB_DENSITY_COUNT,
    density_names,
    NULL,
    density_secs,
    offsetof(tpjb_density_params, model)};

static int read_density(rd *r, const item *it, const key *k, void *dst) {
  tpjb_density_params *d = (tpjb_density_params *)((char *)dst + k->off);
  if (it->v && fy_node_get_type(it->v) == FYNT_MAPPING && !tpjb__is_alias(it->v)) {
    key kv = *k;
    kv.aux = &density_variant;
    return tpjb__read_variant(r, it, &kv, dst);
  }
  static const key rho = {"density",        tpjb__read_num, 0,   LO_OPEN,
                          TPJB_QTY_DENSITY, 0,        INF, NULL};
  int st = tpjb__get_number(r, it, &rho, NULL, 0, &d->rho);
  if (st) return st;
  d->model = TPJB_DENSITY_CONSTANT;
  return 0;
}

/* A property polynomial: coefficients [c0, c1, ...] in SI (c0 > 0). */
static int read_coefficients(rd *r, const item *it, const key *k, void *dst) {
  tpjb_poly *q = (tpjb_poly *)((char *)dst + k->off);
  char what[80];
  snprintf(what, sizeof what, "a list of 1 to %d numbers", TPJB_POLY_MAX);
  int st = tpjb__want_sequence(r, it, what);
  if (st) return st;
  int n = fy_node_sequence_item_count(it->v);
  if (n < 1 || n > TPJB_POLY_MAX)
    return FAIL(r, it, "expected %s, got %d", what, n);
  for (int i = 0; i < n; i++) {
    item e = {fy_node_sequence_get_by_index(it->v, i), it->v};
    key kc = {"c",
              tpjb__read_num,
              0,
              i == 0 ? LO_OPEN : 0,
              TPJB_QTY_NONE,
              i == 0 ? 0.0 : -INF,
              INF,
              NULL};
    size_t old = tpjb__push_index(r, i + 1);
    st = tpjb__get_number(r, &e, &kc, NULL, 0, &q->c[i]);
    tpjb__pop(r, old);
    if (st) return st;
  }
  q->n = n;
  return 0;
}

static const key poly_keys[] = {
    T_POS("T_ref", tpjb_poly, T_ref, REQ),
    {"coefficients", read_coefficients, 0, REQ, TPJB_QTY_NONE, 0, 0, NULL}};
static const section poly_section = SECTION(poly_keys, 0, NULL);

/* specific_heat, conductivity: a number or {T_ref, coefficients}. */
static int read_poly(rd *r, const item *it, const key *k, void *dst) {
  tpjb_poly *q = (tpjb_poly *)((char *)dst + k->off);
  if (it->v && fy_node_get_type(it->v) == FYNT_MAPPING && !tpjb__is_alias(it->v))
    return tpjb__read_section(r, it, &poly_section, q);
  key kv = *k;
  kv.off = 0;
  int st = tpjb__get_number(r, it, &kv, NULL, 0, &q->c[0]);
  if (st) return st;
  q->n = 1;
  return 0;
}

static int lubricant_finish(rd *r, const item *map, void *dst,
                            const item *vals);

#define LUB(name, rd_, field, kind, lo, hi, fl, aux)                           \
  { name, rd_, offsetof(tpjb_lubricant_params, field), fl, kind, lo, hi, aux }
static const key lubricant_keys[] = {
    {"name", tpjb__read_string, offsetof(tpjb_lubricant_params, name), 0,
     TPJB_QTY_NONE, 0, sizeof(((tpjb_lubricant_params *)0)->name), NULL},
    LUB("viscosity", tpjb__read_variant, viscosity, TPJB_QTY_NONE, 0, 0, REQ,
        &visc_variant),
    LUB("barus", tpjb__read_num, viscosity.barus, TPJB_QTY_INVERSE_PRESSURE, 0, INF,
        0, NULL),
    LUB("density", read_density, density, TPJB_QTY_DENSITY, 0, INF, 0, NULL),
    LUB("specific_heat", read_poly, specific_heat, TPJB_QTY_SPECIFIC_HEAT, 0,
        INF, LO_OPEN, NULL),
    LUB("conductivity", read_poly, conductivity, TPJB_QTY_CONDUCTIVITY, 0, INF,
        LO_OPEN, NULL)};
const section tpjb__lubricant_section =
    SECTION(lubricant_keys, 0, lubricant_finish);

static int lubricant_finish(rd *r, const item *map, void *dst,
                            const item *vals) {
  (void)map, (void)dst;
  const item *b = tpjb__val_of(&tpjb__lubricant_section, vals, "barus");
  const item *v = tpjb__val_of(&tpjb__lubricant_section, vals, "viscosity");
  if (b && v && tpjb__map_pair(v->v, "barus")) {
    size_t old = tpjb__push(r, "barus");
    int st = FAIL(r, b, "given twice (also as lubricant.viscosity.barus)");
    tpjb__pop(r, old);
    return st;
  }
  return 0;
}

