/* tpjb input: transient.thermal.rotating_journal (docs/user/input.md
 * "transient", docs/theory/thermal_transient.md §8-§9): the journal's
 * temperature in the rotor frame under the 1x orbit of a journal
 * unbalance, the mechanical window and the journal's radial cells. */
#include <stddef.h>
#include <string.h>

#include "schema.h"

static const key rotating_keys[] = {
    NUM("unbalance", tpjb_io_transient_rotating, unbalance, TPJB_QTY_NONE, 0, 1e3, 0),
    NUM("unbalance_phase", tpjb_io_transient_rotating, unbalance_phase, TPJB_QTY_ANGLE,
        -360, 360, 0),
    NUM("window_revolutions", tpjb_io_transient_rotating, revolutions, TPJB_QTY_NONE, 2,
        1000, 0),
    INT("phases", tpjb_io_transient_rotating, phases, 4, 1024, 0),
    INT("cells", tpjb_io_transient_rotating, cells, 2, 10000, 0),
    /* a rotor case's loop (thermal_transient.md §12) */
    {"morton_feedback", tpjb__read_bool, offsetof(tpjb_io_transient_rotating, morton_feedback),
     0, TPJB_QTY_NONE, 0, 0, NULL},
    /* the film's heat capacity in the windows (schema_transient_morton_film.c) */
    {"film_capacity", tpjb__read_rotating_film_capacity,
     offsetof(tpjb_io_transient_rotating, film_capacity), 0, TPJB_QTY_NONE, 0, 0, NULL},
    INT("film_substeps", tpjb_io_transient_rotating, film_substeps, 1, 64, 0)};
static int rotating_finish(rd *r, const item *map, void *dst, const item *vals);
static const section rotating_section = SECTION(rotating_keys, 0, rotating_finish);
static int rotating_finish(rd *r, const item *map, void *dst, const item *vals) {
  return tpjb__rotating_film_check(r, &rotating_section, map, dst, vals);
}

int tpjb__read_transient_rotating(rd *r, const item *it, const key *k, void *dst) {
  tpjb_io_transient_rotating *ro =
      (tpjb_io_transient_rotating *)((char *)dst + k->off);
  memset(ro, 0, sizeof *ro);
  ro->on = 1;
  ro->morton_feedback = 1;
  return tpjb__read_section(r, it, &rotating_section, ro);
}
