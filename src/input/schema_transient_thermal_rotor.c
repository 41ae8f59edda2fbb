/* tpjb input: transient.thermal on a rotor case (docs/user/input.md
 * "transient", docs/theory/thermal_transient.md §11), checked once the
 * rotor's bearings are read (a hook in rotor_case.c): every tpjb bearing
 * of the rotor at model.level thd or tehd, at least one of them, no
 * journal unbalance in the rotating journal (the rotor's unbalance drives
 * it, thermal_transient.md §12); each error located at the key. A speed
 * profile's points are checked with the section
 * (schema_transient_thermal.c: every speed > 0, with the rotating
 * journals too). */
#include <stdio.h>
#include <string.h>

#include "schema.h"

static int is_true(struct fy_node *n) {
  size_t len = 0;
  const char *s = n && fy_node_get_type(n) == FYNT_SCALAR ? fy_node_get_scalar(n, &len) : NULL;
  return s && ((len == 4 && (!strncmp(s, "true", 4) || !strncmp(s, "True", 4) ||
                             !strncmp(s, "TRUE", 4))));
}

int tpjb__ro_thermal_check(rd *r, const tpjb_rotor_params *p) {
  struct fy_node *root = fy_document_root(r->fyd);
  struct fy_node_pair *tp = root ? tpjb__map_pair(root, "transient") : NULL;
  struct fy_node *tr = tp ? fy_node_pair_value(tp) : NULL;
  if (!tr || fy_node_get_type(tr) != FYNT_MAPPING) return 0;
  struct fy_node_pair *hp = tpjb__map_pair(tr, "thermal");
  struct fy_node *th = hp ? fy_node_pair_value(hp) : NULL;
  if (!th) return 0;
  int on = 0;
  if (fy_node_get_type(th) == FYNT_MAPPING) {
    struct fy_node_pair *ep = tpjb__map_pair(th, "enabled");
    on = !ep || is_true(fy_node_pair_value(ep));
  } else {
    on = is_true(th);
  }
  if (!on) return 0;
  item it;
  struct fy_node_pair *rjp =
      fy_node_get_type(th) == FYNT_MAPPING ? tpjb__map_pair(th, "rotating_journal") : NULL;
  struct fy_node *rj = rjp ? fy_node_pair_value(rjp) : NULL;
  if (rj && fy_node_get_type(rj) == FYNT_MAPPING) {
    /* the rotor's unbalance drives the orbits (thermal_transient.md §12) */
    static const char *const jkeys[2] = {"unbalance", "unbalance_phase"};
    for (int k = 0; k < 2; k++) {
      if (!tpjb__map_pair(rj, jkeys[k])) continue;
      char jp[64];
      snprintf(jp, sizeof jp, "transient.thermal.rotating_journal.%s", jkeys[k]);
      tpjb__find_path(r, jp, strlen(jp), &it);
      return tpjb__fail_at(r, &it, jp,
                           "a journal unbalance is for a bearing case; on a rotor case "
                           "the orbits come from rotor.unbalance");
    }
  }
  int n_bearing = 0;
  char path[64];
  for (int s = 0; s < p->n_supports; s++) {
    const tpjb_rotor_support *sp = &p->supports[s];
    if (sp->kind != TPJB_SUPPORT_BEARING) continue;
    n_bearing++;
    if (sp->bearing.model.level >= TPJB_LEVEL_THD) continue;
    snprintf(path, sizeof path, "rotor.bearings[%d].case", s + 1);
    tpjb__find_path(r, path, strlen(path), &it);
    return tpjb__fail_at(r, &it, path,
                         "model.level is hd (%s): a thermal transient "
                         "(transient.thermal) needs thd or tehd bearings",
                         sp->name);
  }
  if (n_bearing == 0) {
    tpjb__find_path(r, "transient.thermal", 17, &it);
    return tpjb__fail_at(r, &it, "transient.thermal",
                         "the rotor has no tpjb bearing (rotor.bearings[].case): "
                         "no thermal state");
  }
  return 0;
}
