/* tpjb input: the film's heat capacity in the rotating journal's windows
 * (transient.thermal.rotating_journal.film_capacity, film_substeps;
 * docs/user/input.md "transient", docs/theory/thermal_transient.md §9,
 * TT12): the reader of film_capacity and the section's check of the film
 * steps against the phases and of the capacity against the window. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>

#include "schema.h"

/* film_capacity: true or false, kept as 1 or -1 (0: not given, the
 * default of tpjb_journal_morton_params, on). */
int tpjb__read_rotating_film_capacity(rd *r, const item *it, const key *k, void *dst) {
  int on = 0;
  const key b = {k->name, tpjb__read_bool, 0, 0, TPJB_QTY_NONE, 0, 0, NULL};
  const int st = tpjb__read_bool(r, it, &b, &on);
  if (!st) *(int *)((char *)dst + k->off) = on ? 1 : -1;
  return st;
}

/* A key's failure located at its value, the path ending in its name. */
static int fail_key(rd *r, const section *s, const item *vals, const char *name,
                    const item *map, const char *msg) {
  const item *it = tpjb__val_of(s, vals, name);
  const size_t old = tpjb__push(r, name);
  const int st = FAIL(r, it ? it : map, "%s", msg);
  tpjb__pop(r, old);
  return st;
}

int tpjb__rotating_film_check(rd *r, const section *s, const item *map,
                              const tpjb_io_transient_rotating *ro, const item *vals) {
  /* the defaults of tpjb_journal_morton_params where not given */
  const int phases = ro->phases > 0 ? ro->phases : 16;
  const int sub = ro->film_substeps > 0 ? ro->film_substeps : 2;
  const double rev = ro->revolutions > 0 ? ro->revolutions : 4.0;
  char msg[200];
  if ((long)phases * sub > 4096) {
    snprintf(msg, sizeof msg,
             "%d film steps a phase interval at %d phases (expected film_substeps * "
             "phases <= 4096)",
             sub, phases);
    return fail_key(r, s, vals, "film_substeps", map, msg);
  }
  if (ro->film_capacity >= 0 && round(rev) < 3.0) {
    /* the window's first sample is the carried film: the two averaged
     * revolutions follow a stepped one (thermal_transient.md §9) */
    snprintf(msg, sizeof msg,
             "%g with the film's capacity (expected >= 2.5 to round to 3, or "
             "film_capacity false)",
             rev);
    return fail_key(r, s, vals, "window_revolutions", map, msg);
  }
  return 0;
}
