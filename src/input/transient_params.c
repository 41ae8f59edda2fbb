/* tpjb input: the transient: section's defaults and its speed profile
 * (tpjb/io_transient.h; docs/user/input.md "transient"), apart from the
 * reader (schema_transient.c) so that the case reader's entry points can
 * set the defaults without calling back into the section's file. */
#include <math.h>
#include <string.h>

#include "tpjb/io_transient.h"
#include "tpjb/transient.h"

void tpjb_io_transient_default(tpjb_io_transient *t) {
  memset(t, 0, sizeof *t);
  t->duration = NAN;
  t->output_interval = NAN;
  t->n_speed = 0;
  t->journal_mass = 0.0;
  t->initial = TPJB_TRANSIENT_INITIAL_EQUILIBRIUM;
  t->perturbation_at = NAN;
  t->orbit_revolutions = 0;
  t->checkpoint_interval = NAN;
  t->rtol = 1e-6;
  t->atol = 0.0;
  t->max_steps = 20000;
  t->rotor_reduction = 1;
  t->reduction_cutoff = 0.0;
  /* the films between exact solves: the expansion about the orbit's
   * centre, its tolerance rtol (transient.md T17, "The default") */
  t->film_model = TPJB_TRANSIENT_FILM_EXPANSION;
  t->film_tol = 0.0;
  /* the samples' films: as the films between solves unless given (T17
   * "Samples"; resolved when the section is read) */
  t->sample_films = -1;
}

int tpjb_io_transient_samples_expanded(const tpjb_io_transient *t) {
  const int sf = t->sample_films < 0 ? t->film_model : t->sample_films;
  return t->film_model == TPJB_TRANSIENT_FILM_EXPANSION && sf == TPJB_TRANSIENT_FILM_EXPANSION;
}

double tpjb_io_transient_speed_at(const tpjb_io_transient *t, double tt) {
  if (t->n_speed <= 0) return 0.0;
  if (t->n_speed == 1 || tt <= t->speed_t[0]) return t->speed[0];
  for (int k = 1; k < t->n_speed; k++)
    if (tt <= t->speed_t[k]) {
      double a = (tt - t->speed_t[k - 1]) / (t->speed_t[k] - t->speed_t[k - 1]);
      return t->speed[k - 1] + a * (t->speed[k] - t->speed[k - 1]);
    }
  return t->speed[t->n_speed - 1];
}
