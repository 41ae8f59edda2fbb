/* tpjb input: transient.pad_elasticity (docs/user/input.md "transient",
 * docs/theory/transient.md T18): the TEHD pads' deformation frozen at the
 * static solution (default) or its pressure part quasi-static in the
 * pads' pressure basis. */
#include "schema.h"
#include "tpjb/transient.h"

static const char *const pads_names[] = {"frozen", "quasi_static", "dynamic"};
static const int pads_values[] = {TPJB_TRANSIENT_PADS_FROZEN,
                                  TPJB_TRANSIENT_PADS_QUASI_STATIC,
                                  TPJB_TRANSIENT_PADS_DYNAMIC};
const enum_spec tpjb__pad_elasticity_enum = {3, pads_names, pads_values, NULL, 0};

/* quasi_static and dynamic need the pad bodies (model.level tehd) on the
 * rigid pivot patch and the Reynolds condition (a bearing case; a rotor's bearings are checked when the transient is
 * made; the reasons: docs/theory/transient.md T18) */
int tpjb__transient_pads_check(rd *r, const section *s, const item *vals,
                               const tpjb_io_transient *t) {
  if (t->pad_elasticity == TPJB_TRANSIENT_PADS_FROZEN || t->rotor_case) return 0;
  const char *mode = t->pad_elasticity == TPJB_TRANSIENT_PADS_DYNAMIC ? "dynamic"
                                                                      : "quasi_static";
  const tpjb_case *c = &r->ci->c;
  const char *why = NULL;
  if (c->model.level != TPJB_LEVEL_TEHD)
    why = "needs the pads' bodies of model.level tehd";
  else if (c->model.cavitation == TPJB_CAVITATION_JFO)
    why = "needs model.cavitation reynolds (not jfo)";
  else if (c->tehd.pivot_support != TPJB_SOLID_SUPPORT_RIGID)
    why = "needs tehd.pivot_support rigid";
  if (!why) return 0;
  const item *it = tpjb__val_of(s, vals, "pad_elasticity");
  const size_t old = tpjb__push(r, "pad_elasticity");
  const int st = FAIL(r, it, "%s %s (expected frozen here)", mode, why);
  tpjb__pop(r, old);
  return st;
}
