/* tpjb input: the tehd: section (docs/user/input.md "tehd"): materials,
 * babbitt, pivot patch, journal and housing growths, the pad model. */
#define _POSIX_C_SOURCE 200809L
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "schema.h"

/* ---- tehd (pad finite elements, growths) -----------------------------------
 */

#define MAT(name, field, kind, lo, hi, fl)                                     \
  NUM(name, tpjb_material, field, kind, lo, hi, fl)
static const key material_keys[] = {
    {"preset", tpjb__read_tag, 0, 0, TPJB_QTY_NONE, 0, 0, NULL},
    MAT("E", E, TPJB_QTY_MODULUS, 0, INF, LO_OPEN),
    MAT("poisson", nu, TPJB_QTY_NONE, 0, 0.5, HI_OPEN),
    MAT("expansion", alpha, TPJB_QTY_INVERSE_TEMPERATURE, 0, 1e-3, HI_OPEN),
    MAT("conductivity", k, TPJB_QTY_CONDUCTIVITY, 0, INF, LO_OPEN),
    MAT("density", rho, TPJB_QTY_DENSITY, 0, INF, LO_OPEN),
    MAT("specific_heat", c, TPJB_QTY_SPECIFIC_HEAT, 0, INF, LO_OPEN)};
static const section material_section = SECTION(material_keys, 0, NULL);
static const char *const material_names[] = {"steel", "brass", "bronze",
                                             "babbitt"};

/* A material: a preset name, or a mapping of properties over a preset
 * (`preset:`, default steel). */
static int read_material(rd *r, const item *it, const key *k, void *dst) {
  tpjb_material *m = (tpjb_material *)((char *)dst + k->off);
  int idx = 0, st;
  if (it->v && fy_node_get_type(it->v) == FYNT_SCALAR) {
    if ((st = tpjb__match_name(r, it, material_names, 4, &idx))) return st;
    tpjb_material_preset(material_names[idx], m);
    return 0;
  }
  if ((st = tpjb__want_mapping(r, it,
                               "a material name or a mapping of E, poisson, "
                               "expansion, conductivity, density, "
                               "specific_heat")))
    return st;
  struct fy_node_pair *p = tpjb__map_pair(it->v, "preset");
  if (p) {
    item t = {fy_node_pair_value(p), fy_node_pair_key(p)};
    size_t old = tpjb__push(r, "preset");
    st = tpjb__match_name(r, &t, material_names, 4, &idx);
    tpjb__pop(r, old);
    if (st) return st;
  }
  tpjb_material_preset(material_names[idx], m);
  return tpjb__read_section(r, it, &material_section, m);
}

#define TEH(name, field, kind, lo, hi, fl)                                     \
  NUM(name, case_in, c.tehd.field, kind, lo, hi, fl)
static const key babbitt_keys[] = {
    TEH("thickness", babbitt_thickness, TPJB_QTY_LENGTH, 0, INF, 0),
    {"material", read_material, offsetof(case_in, c.tehd.babbitt), 0,
     TPJB_QTY_NONE, 0, 0, NULL}};
static const section babbitt_section = SECTION(babbitt_keys, 0, NULL);
static const key patch_keys[] = {
    TEH("angle", patch_angle, TPJB_QTY_ANGLE, 0, 1.0, 0),
    TEH("width", patch_width, TPJB_QTY_LENGTH, 0, INF, 0)};
static const section patch_section = SECTION(patch_keys, 0, NULL);
static const key journal_growth_keys[] = {
    {"thermal_growth", tpjb__read_bool,
     offsetof(case_in, c.tehd.journal_thermal), 0, TPJB_QTY_NONE, 0, 0, NULL},
    {"centrifugal_growth", tpjb__read_bool,
     offsetof(case_in, c.tehd.journal_centrifugal), 0, TPJB_QTY_NONE, 0, 0,
     NULL},
    {"material", read_material, offsetof(case_in, c.tehd.journal), 0,
     TPJB_QTY_NONE, 0, 0, NULL},
    TEH("reference_temperature", T_ref, TPJB_QTY_TEMPERATURE, 0, INF, LO_OPEN)};
static const section journal_growth_section =
    SECTION(journal_growth_keys, 0, NULL);
static const key housing_keys[] = {
    {"thermal_growth", tpjb__read_bool,
     offsetof(case_in, c.tehd.housing_thermal), 0, TPJB_QTY_NONE, 0, 0, NULL},
    TEH("expansion", housing_alpha, TPJB_QTY_INVERSE_TEMPERATURE, 0, 1e-3,
        HI_OPEN)};
static const section housing_section = SECTION(housing_keys, 0, NULL);
static const char *const reduction_names[] = {"full", "modal"};
static const int reduction_values[] = {TPJB_SOLID_FULL, TPJB_SOLID_MODAL};
static const enum_spec reduction_enum = {2, reduction_names, reduction_values,
                                         NULL, 0};
static const char *const support_names[] = {"rigid", "contact"};
static const int support_values[] = {TPJB_SOLID_SUPPORT_RIGID,
                                     TPJB_SOLID_SUPPORT_CONTACT};
static const enum_spec support_enum = {2, support_names, support_values, NULL,
                                       0};
static const key tehd_keys[] = {
    {"pad_material", read_material, offsetof(case_in, c.tehd.pad), 0,
     TPJB_QTY_NONE, 0, 0, NULL},
    {"babbitt", tpjb__read_map, 0, 0, TPJB_QTY_NONE, 0, 0, &babbitt_section},
    TEH("convection", h_conv, TPJB_QTY_HEAT_TRANSFER, 0, INF, 0),
    INT("radial_elements", case_in, c.tehd.radial, 1, 100, 0),
    {"reduction", tpjb__read_enum, offsetof(case_in, c.tehd.reduction), 0,
     TPJB_QTY_NONE, 0, 0, &reduction_enum},
    INT("modes", case_in, c.tehd.modes, 6, 200, 0),
    {"pivot_patch", tpjb__read_map, 0, 0, TPJB_QTY_NONE, 0, 0, &patch_section},
    TEH("sensor_depth", sensor_depth, TPJB_QTY_LENGTH, 0, INF, 0),
    TEH("tol", tol, TPJB_QTY_NONE, 0, 1, LO_OPEN | HI_OPEN),
    {"journal", tpjb__read_map, 0, 0, TPJB_QTY_NONE, 0, 0,
     &journal_growth_section},
    {"housing", tpjb__read_map, 0, 0, TPJB_QTY_NONE, 0, 0, &housing_section},
    TEH("film_coefficient", film_coefficient, TPJB_QTY_HEAT_TRANSFER, 0, INF,
        LO_OPEN | HI_OPEN),
    {"pivot_support", tpjb__read_enum, offsetof(case_in, c.tehd.pivot_support),
     0, TPJB_QTY_NONE, 0, 0, &support_enum}};
const section tpjb__tehd_section = SECTION(tehd_keys, 0, NULL);
