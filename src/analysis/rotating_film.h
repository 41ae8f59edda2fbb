/* tpjb analysis, private: transient.thermal.rotating_journal's
 * film_capacity and film_substeps (docs/user/input.md "transient",
 * thermal_transient.md §9, TT12) into the rotating journal's parameters,
 * for both drivers (transient_thermal_run.c, morton_loop.c). */
#ifndef TPJB_ANALYSIS_ROTATING_FILM_H
#define TPJB_ANALYSIS_ROTATING_FILM_H

#include "tpjb/io_transient.h"
#include "tpjb/journal_thermal.h"

/* The keys given over mp's defaults. */
static inline void tpjb__rotating_film_params(const tpjb_io_transient_rotating *ro,
                                              tpjb_journal_morton_params *mp) {
  if (ro->film_capacity) mp->film_capacity = ro->film_capacity > 0;
  if (ro->film_substeps > 0) mp->film_substeps = ro->film_substeps;
}

#endif
