/* tpjb input: transient.thermal (docs/user/input.md "transient",
 * docs/theory/thermal_transient.md): `thermal: true` runs the thermal
 * transient of a THD/TEHD bearing case instead of the mechanical one; a
 * mapping sets its step control (tol, first_step, max_step) and the
 * journal's heated length. A thermal transient takes a speed or a
 * speed profile (every speed > 0: the quasi-static film needs a turning
 * journal; with the rotating journal as well) and no forces; a speed of 0
 * or forces in the section are located errors here. */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "schema.h"

static int read_time_k(rd *r, const item *it, const key *k, void *dst) {
  key kk = {"time", tpjb__read_num_si, k->off, k->flags, TPJB_QTY_NONE, k->lo, k->hi,
            "s"};
  return tpjb__read_num_si(r, it, &kk, dst);
}

static int thermal_finish(rd *r, const item *map, void *dst, const item *vals);

static const key thermal_keys[] = {
    {"enabled", tpjb__read_bool, offsetof(tpjb_io_transient_thermal, on), 0,
     TPJB_QTY_NONE, 0, 0, NULL},
    NUM("tol", tpjb_io_transient_thermal, tol, TPJB_QTY_TEMPERATURE_DIFFERENCE, 1e-6, 10,
        0),
    {"first_step", read_time_k, offsetof(tpjb_io_transient_thermal, first_step), LO_OPEN,
     TPJB_QTY_NONE, 0, 1e6, NULL},
    {"max_step", read_time_k, offsetof(tpjb_io_transient_thermal, max_step), LO_OPEN,
     TPJB_QTY_NONE, 0, 1e6, NULL},
    NUM("journal_length", tpjb_io_transient_thermal, journal_length, TPJB_QTY_LENGTH, 0,
        100, LO_OPEN),
    {"rotating_journal", tpjb__read_transient_rotating,
     offsetof(tpjb_io_transient_thermal, rotating), 0, TPJB_QTY_NONE, 0, 0, NULL},
    {"sump", tpjb__read_transient_sump, offsetof(tpjb_io_transient_thermal, sump), 0,
     TPJB_QTY_NONE, 0, 0, NULL}};
static const section thermal_section = SECTION(thermal_keys, 0, thermal_finish);

/* Every speed of a profile > 0, located at the point's speed
 * (transient.speed[i][2]); a malformed point is the speed reader's. */
static int check_profile(rd *r, struct fy_node *seq) {
  char saved[sizeof r->path];
  const size_t plen = r->plen;
  memcpy(saved, r->path, sizeof saved);
  snprintf(r->path, sizeof r->path, "transient.speed");
  r->plen = strlen(r->path);
  int st = 0;
  const int n = fy_node_sequence_item_count(seq);
  for (int i = 0; i < n && !st; i++) {
    struct fy_node *e = fy_node_sequence_get_by_index(seq, i);
    if (!e || fy_node_get_type(e) != FYNT_SEQUENCE || fy_node_sequence_item_count(e) != 2)
      continue;
    item b = {fy_node_sequence_get_by_index(e, 1), e};
    size_t o1 = tpjb__push_index(r, i + 1);
    tpjb__push_index(r, 2);
    key k = {"speed", tpjb__read_num, 0, 0, TPJB_QTY_SPEED, 0, INFINITY, NULL};
    double w = 0.0;
    st = tpjb__get_number(r, &b, &k, NULL, 0, &w);
    if (!st && !(w > 0.0))
      st = FAIL(r, &b,
                "expected a speed > 0 rpm at every point of a thermal transient's "
                "profile, got %g rpm (at rest there is no film to carry the load "
                "quasi-statically; a start from rest is the mechanical transient's, "
                "initial: rest)",
                w * 30.0 / TPJB_PI);
    tpjb__pop(r, o1);
  }
  memcpy(r->path, saved, sizeof saved);
  r->plen = plen;
  return st;
}

/* A thermal transient's section: a speed or a profile of speeds > 0 (with
 * or without the rotating journal), no forces (located at the section's keys). */
static int check_siblings(rd *r, const item *it, tpjb_io_transient_thermal *th) {
  item a;
  struct fy_node *root = fy_document_root(r->fyd);
  struct fy_node_pair *tp = root ? tpjb__map_pair(root, "transient") : NULL;
  struct fy_node *tr = tp ? fy_node_pair_value(tp) : NULL;
  if (!tr || fy_node_get_type(tr) != FYNT_MAPPING) return 0;
  th->checkpoint_given = tpjb__map_pair(tr, "checkpoint_interval") != NULL;
  struct fy_node_pair *sp = tpjb__map_pair(tr, "speed");
  if (sp && fy_node_get_type(fy_node_pair_value(sp)) == FYNT_SEQUENCE) {
    /* with the rotating journal too: its windows run at each step's speed
     * (thermal_transient.md §9) */
    int st = check_profile(r, fy_node_pair_value(sp));
    if (st) return st;
  }
  const char *no[] = {"forces", "perturbation", "rotor_reduction"};
  for (int i = 0; i < 3; i++)
    if (tpjb__map_pair(tr, no[i])) {
      char path[48];
      snprintf(path, sizeof path, "transient.%s", no[i]);
      tpjb__find_path(r, path, strlen(path), &a);
      return tpjb__fail_at(r, &a, path,
                           "not in a thermal transient (transient.thermal: the "
                           "journal finds its equilibrium at each step)");
    }
  /* a rotor case: its bearings checked with the rotor
   * (schema_transient_thermal_rotor.c) */
  (void)it;
  return 0;
}

static int thermal_finish(rd *r, const item *map, void *dst, const item *vals) {
  tpjb_io_transient_thermal *th = dst;
  if (!tpjb__val_of(&thermal_section, vals, "enabled")) th->on = 1;
  return th->on ? check_siblings(r, map, th) : 0;
}

int tpjb__read_transient_thermal(rd *r, const item *it, const key *k, void *dst) {
  tpjb_io_transient_thermal *th =
      (tpjb_io_transient_thermal *)((char *)dst + k->off);
  memset(th, 0, sizeof *th);
  if (it->v && fy_node_get_type(it->v) == FYNT_SCALAR) {
    key b = {k->name, tpjb__read_bool, 0, 0, TPJB_QTY_NONE, 0, 0, NULL};
    int st = tpjb__read_bool(r, it, &b, &th->on);
    if (st) return st;
    return th->on ? check_siblings(r, it, th) : 0;
  }
  return tpjb__read_section(r, it, &thermal_section, th);
}
