/* The transient: section (src/input/schema_transient.c): defaults, units
 * converted to SI against hand-computed values, a speed profile and its
 * linear interpolation, forces, --set overrides reaching the fields, the
 * located messages of bad input (exact text), and that `tpjb run`'s
 * reader accepts a case with the section. */
#include <stdlib.h>

#include "test.h"
#include "tpjb/io.h"
#include "tpjb/io_transient.h"
#include "tpjb/transient.h"

#define TWO_PI (2.0 * TPJB_PI)

static const char *BASE =
    "bearing: {type: tilting_pad, journal_radius: 50 mm, length: 50 mm,\n"
    "  pad_clearance: 100 um, bearing_clearance: 80 um,\n"
    "  pads: {count: 4, arc: 60 deg, first_pivot: 45 deg, offset: 0.5,\n"
    "         thickness: 10 mm, pivot: {type: rigid}}}\n"
    "lubricant: {viscosity: {model: constant, mu: 0.02}, density: 860,\n"
    "  specific_heat: 2000, conductivity: 0.13}\n"
    "operating: {speed: 6000 rpm, load: [0, -1000], supply: {temperature: 40 degC}}\n";

static int parse(const char *section, const char *const *sets, int n_sets,
                 tpjb_io_transient *t, tpjb_ctx *ctx) {
  char text[4096];
  snprintf(text, sizeof text, "%s%s", BASE, section);
  tpjb_case *c = malloc(sizeof *c);
  int st = tpjb_io_case_parse_transient(text, strlen(text), "t.yaml", sets, n_sets,
                                        c, t, ctx);
  free(c);
  return st;
}

static void expect_error(const char *section, const char *set, const char *msg,
                         tpjb_ctx *ctx) {
  tpjb_io_transient t;
  const char *sets[1] = {set};
  int st = parse(section, sets, set ? 1 : 0, &t, ctx);
  CHECK(st == TPJB_ERR_INPUT);
  CHECK_STR(tpjb_ctx_message(ctx), msg);
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  tpjb_io_transient t;

  /* no section: defaults, not present */
  CHECK_STATUS(parse("", NULL, 0, &t, ctx), 0);
  CHECK(t.present == 0);
  CHECK(t.rtol == 1e-6 && t.max_steps == 20000 && t.n_forces == 0);

  /* the least section: duration; the rest from the defaults and the case */
  CHECK_STATUS(parse("transient: {duration: 0.2 s}\n", NULL, 0, &t, ctx), 0);
  CHECK(t.present == 1 && t.rotor_case == 0);
  CHECK_CLOSE(t.duration, 0.2, 1e-15, 0);
  CHECK_CLOSE(t.output_interval, 0.2 / 1000, 1e-15, 0);
  CHECK_CLOSE(t.checkpoint_interval, 0.1, 1e-15, 0);
  CHECK(t.n_speed == 1 && t.speed_given == 0);
  CHECK_CLOSE(t.speed[0], 6000 * TWO_PI / 60, 1e-14, 0); /* operating.speed */
  /* 0.2 s at 100 rev/s: 20 revolutions, so the default 10 */
  CHECK(t.orbit_revolutions == 10);
  CHECK(t.initial == TPJB_TRANSIENT_INITIAL_EQUILIBRIUM);
  CHECK(t.rotor_reduction == 1 && t.reduction_cutoff == 0.0); /* Craig-Bampton */

  /* every key, with units */
  CHECK_STATUS(parse("transient:\n"
                     "  duration: 50 ms\n"
                     "  output_interval: 20 us\n"
                     "  speed: 3000 rpm\n"
                     "  journal_mass: 2 t\n"
                     "  initial: rest\n"
                     "  perturbation: {displacement: [0.5 um, -1 um], velocity: [1 mm/s, 0]}\n"
                     "  orbit_revolutions: 2\n"
                     "  checkpoint_interval: 5 ms\n"
                     "  rtol: 1e-8\n"
                     "  atol: 1e-9\n"
                     "  max_steps: 777\n"
                     "  rotor_reduction: full\n"
                     "  reduction_cutoff: 30000 rpm\n",
                     NULL, 0, &t, ctx), 0);
  CHECK(t.rotor_reduction == 0);
  CHECK_CLOSE(t.reduction_cutoff, 30000 * TWO_PI / 60, 1e-14, 0);
  CHECK_CLOSE(t.duration, 0.05, 1e-15, 0);
  CHECK_CLOSE(t.output_interval, 20e-6, 1e-15, 0);
  CHECK_CLOSE(t.speed[0], 3000 * TWO_PI / 60, 1e-14, 0);
  CHECK_CLOSE(t.journal_mass, 2000, 1e-15, 0);
  CHECK(t.initial == TPJB_TRANSIENT_INITIAL_REST);
  CHECK_CLOSE(t.displacement[0], 0.5e-6, 1e-15, 0);
  CHECK_CLOSE(t.displacement[1], -1e-6, 1e-15, 0);
  CHECK_CLOSE(t.velocity[0], 1e-3, 1e-15, 0);
  CHECK(t.velocity[1] == 0.0);
  CHECK(t.orbit_revolutions == 2);
  CHECK_CLOSE(t.checkpoint_interval, 5e-3, 1e-15, 0);
  CHECK(t.rtol == 1e-8 && t.atol == 1e-9 && t.max_steps == 777);

  /* a run-up profile from rest; interpolation and holding */
  CHECK_STATUS(parse("transient: {duration: 5 s, initial: rest,\n"
                     "  speed: [[0 s, 0 rpm], [4 s, 8000 rpm], [5 s, 8000 rpm]]}\n",
                     NULL, 0, &t, ctx), 0);
  CHECK(t.n_speed == 3 && t.speed_given == 1);
  CHECK_CLOSE(t.speed_t[1], 4.0, 1e-15, 0);
  CHECK_CLOSE(tpjb_io_transient_speed_at(&t, 1.0), 2000 * TWO_PI / 60, 1e-14, 0);
  CHECK_CLOSE(tpjb_io_transient_speed_at(&t, 4.5), 8000 * TWO_PI / 60, 1e-14, 0);
  CHECK_CLOSE(tpjb_io_transient_speed_at(&t, 9.0), 8000 * TWO_PI / 60, 1e-14, 0);
  CHECK(tpjb_io_transient_speed_at(&t, 0.0) == 0.0);

  /* forces */
  CHECK_STATUS(parse("transient: {duration: 1 s, forces: [\n"
                     "  {amplitude: [100 N, 0], frequency: 0.5x, phase: 90 deg},\n"
                     "  {type: harmonic, amplitude: [0, 1 kN], frequency: 50 Hz},\n"
                     "  {type: impulse, amplitude: [10, 20], time: 0.1 s, width: 1 ms}]}\n",
                     NULL, 0, &t, ctx), 0);
  CHECK(t.n_forces == 3);
  CHECK(t.forces[0].kind == TPJB_TRANSIENT_FORCE_HARMONIC && t.forces[0].ratio == 1);
  CHECK_CLOSE(t.forces[0].frequency, 0.5, 1e-15, 0);
  CHECK_CLOSE(t.forces[0].phase, TPJB_PI / 2, 1e-15, 0);
  CHECK(t.forces[1].ratio == 0);
  CHECK_CLOSE(t.forces[1].frequency, 50 * TWO_PI, 1e-14, 0); /* Hz: rev/s */
  CHECK_CLOSE(t.forces[1].amplitude[1], 1000, 1e-15, 0);
  CHECK(t.forces[2].kind == TPJB_TRANSIENT_FORCE_IMPULSE);
  CHECK_CLOSE(t.forces[2].width, 1e-3, 1e-15, 0);
  CHECK(isnan(t.forces[2].at));

  /* --set reaches the fields, also creating the section */
  {
    const char *sets[3] = {"transient.duration=0.3 s", "transient.rtol=1e-7",
                           "transient.speed=[[0, 1000 rpm], [0.1 s, 2000 rpm]]"};
    CHECK_STATUS(parse("", sets, 3, &t, ctx), 0);
    CHECK(t.present == 1);
    CHECK_CLOSE(t.duration, 0.3, 1e-15, 0);
    CHECK(t.rtol == 1e-7 && t.n_speed == 2);
    CHECK_CLOSE(t.speed[1], 2000 * TWO_PI / 60, 1e-14, 0);
  }

  /* bad input: the message located at the key, with the range */
  expect_error("transient: {output_interval: 1 ms}\n", NULL,
               "t.yaml:8:12: transient.duration: required key is missing", ctx);
  expect_error("transient: {duration: -1 s}\n", NULL,
               "t.yaml:8:23: transient.duration: must be > 0 s, got -1 s", ctx);
  expect_error("transient: {duration: 1 s, output_interval: 2 s}\n", NULL,
               "t.yaml:8:45: transient.output_interval: must be in (0, 1] s (the "
               "duration), got 2 s", ctx);
  expect_error("transient: {duration: 1 s, bogus: 1}\n", NULL,
               "t.yaml:8:28: transient.bogus: unknown key (expected one of: duration, "
               "output_interval, speed, journal_mass, initial, perturbation, forces, "
               "orbit_revolutions, checkpoint_interval, rtol, atol, max_steps, rotor_reduction, reduction_cutoff, "
               "thermal, film_model, film_tol, sample_films, pad_elasticity, pad_damping_ratio)", ctx);
  expect_error("transient: {duration: 1 s, speed: [[0, 100 rpm], [0, 200 rpm]]}\n",
               NULL,
               "t.yaml:8:51: transient.speed[2][1]: times must increase: 0 s after 0 s",
               ctx);
  expect_error("transient: {duration: 1 s, speed: [[0, 0 rpm], [1 s, 200 rpm]]}\n",
               NULL,
               "t.yaml:8:35: transient.speed: initial: equilibrium needs a speed > 0 at "
               "t = 0 (got 0 rpm); start a run-up from rest with  initial: rest", ctx);
  expect_error("transient: {duration: 10 ms, orbit_revolutions: 2}\n", NULL,
               "t.yaml:8:49: transient.orbit_revolutions: must be in [1, 1] (the whole "
               "revolutions of the duration 0.01 s at 6000 rpm), got 2", ctx);
  expect_error("transient: {duration: 1 s, rtol: 0.5}\n", NULL,
               "t.yaml:8:34: transient.rtol: must be in [1e-14, 0.1], got 0.5", ctx);
  expect_error("transient: {duration: 1 s, sample_films: cheap}\n", NULL,
               "t.yaml:8:42: transient.sample_films: expected one of exact, expansion, got "
               "'cheap'", ctx);
  /* the samples' films (T17 "Samples"): the films' model unless given */
  CHECK_STATUS(parse("transient: {duration: 1 s}\n", NULL, 0, &t, ctx), 0);
  CHECK(t.sample_films == TPJB_TRANSIENT_FILM_EXPANSION);
  CHECK(tpjb_io_transient_samples_expanded(&t) == 1);
  CHECK_STATUS(parse("transient: {duration: 1 s, film_model: exact}\n", NULL, 0, &t, ctx), 0);
  CHECK(t.sample_films == TPJB_TRANSIENT_FILM_EXACT);
  CHECK(tpjb_io_transient_samples_expanded(&t) == 0);
  CHECK_STATUS(parse("transient: {duration: 1 s, sample_films: exact}\n", NULL, 0, &t, ctx), 0);
  CHECK(t.sample_films == TPJB_TRANSIENT_FILM_EXACT && t.film_model == TPJB_TRANSIENT_FILM_EXPANSION);
  CHECK(tpjb_io_transient_samples_expanded(&t) == 0);
  {
    const char *sf[] = {"transient.sample_films=expansion"};
    CHECK_STATUS(parse("transient: {duration: 1 s, film_model: exact}\n", sf, 1, &t, ctx), 0);
    CHECK(t.sample_films == TPJB_TRANSIENT_FILM_EXPANSION);
    CHECK(tpjb_io_transient_samples_expanded(&t) == 0); /* no expansion runs */
  }
  expect_error("transient: {duration: 1 s, initial: moving}\n", NULL,
               "t.yaml:8:37: transient.initial: expected one of equilibrium, rest, got "
               "'moving'", ctx);
  expect_error("transient: {duration: 1 s, forces: [{amplitude: [1, 0]}]}\n", NULL,
               "t.yaml:8:37: transient.forces[1].frequency: required key is missing (a "
               "harmonic force)", ctx);
  expect_error("transient: {duration: 1 s, forces: [{amplitude: [1, 0], frequency: -2x}]}\n",
               NULL,
               "t.yaml:8:68: transient.forces[1].frequency: expected a ratio > 0 of the "
               "running speed (0.5x), got '-2x'", ctx);
  expect_error("transient: {duration: 1 s, forces: [{at: 1 m, amplitude: [1, 0], "
               "frequency: 1x}]}\n", NULL,
               "t.yaml:8:42: transient.forces[1].at: only in a rotor case (a bearing "
               "case's forces act on its journal)", ctx);
  expect_error("transient: {duration: 1 s}\n", "transient.checkpoint_interval=1 us",
               "--set transient.checkpoint_interval=1 us: transient.checkpoint_interval: "
               "must be >= 0.001 s (the output interval), got 1e-06 s", ctx);
  expect_error("transient: {duration: 1 s, perturbation: {velocity: [1 m, 0]}}\n", NULL,
               "t.yaml:8:54: transient.perturbation.velocity[1]: expected a value (SI unit "
               "m/s), got unit 'm'", ctx);

  /* the plain reader (tpjb run, tpjb check) accepts the section */
  {
    char text[4096];
    snprintf(text, sizeof text, "%stransient: {duration: 1 s}\n", BASE);
    tpjb_case *c = malloc(sizeof *c);
    CHECK_STATUS(tpjb_io_case_parse(text, strlen(text), "t.yaml", NULL, 0, c, ctx), 0);
    free(c);
  }
  /* the built-in case */
  {
    tpjb_case *c = malloc(sizeof *c);
    CHECK_STATUS(tpjb_io_case_read_transient("florence-five-pad-transient", NULL, 0, c,
                                             &t, ctx), 0);
    CHECK(t.present && t.orbit_revolutions == 5);
    CHECK_CLOSE(t.duration, 0.05, 1e-15, 0);
    free(c);
  }
  /* transient.thermal (schema_transient_thermal.c): true, a mapping (on
   * unless enabled: false), its values in SI, 0 = the run's default */
  CHECK_STATUS(parse("transient: {duration: 60 s}\n", NULL, 0, &t, ctx), 0);
  CHECK(t.thermal.on == 0);
  CHECK_STATUS(parse("transient: {duration: 60 s, thermal: true}\n", NULL, 0, &t, ctx), 0);
  CHECK(t.thermal.on == 1 && t.thermal.tol == 0.0 && t.thermal.max_step == 0.0);
  CHECK_STATUS(parse("transient: {duration: 1 min, thermal: {tol: 0.2 K, first_step: 10 ms, "
                     "max_step: 2 min, journal_length: 80 mm}}\n", NULL, 0, &t, ctx), 0);
  CHECK(t.thermal.on == 1);
  CHECK_CLOSE(t.thermal.tol, 0.2, 1e-15, 0);
  CHECK_CLOSE(t.thermal.first_step, 0.01, 1e-15, 0);
  CHECK_CLOSE(t.thermal.max_step, 120.0, 1e-15, 0);
  CHECK_CLOSE(t.thermal.journal_length, 0.08, 1e-15, 0);
  CHECK_STATUS(parse("transient: {duration: 60 s, thermal: {enabled: false, tol: 1 K}}\n",
                     NULL, 0, &t, ctx), 0);
  CHECK(t.thermal.on == 0);
  {
    const char *sets[1] = {"transient.thermal=true"};
    CHECK_STATUS(parse("transient: {duration: 60 s}\n", sets, 1, &t, ctx), 0);
    CHECK(t.thermal.on == 1);
  }
  expect_error("transient: {duration: 60 s, thermal: maybe}\n", NULL,
               "t.yaml:8:38: transient.thermal: expected true or false, got 'maybe'", ctx);
  expect_error("transient: {duration: 60 s, thermal: true, forces: []}\n", NULL,
               "t.yaml:8:44: transient.forces: not in a thermal transient "
               "(transient.thermal: the journal finds its equilibrium at each step)", ctx);
  /* the pads' modal damping ratio (T18; the elasticity's checks need a
   * TEHD case: the fail corpus) */
  CHECK_STATUS(parse("transient: {duration: 1 s, pad_damping_ratio: 0.02}\n", NULL, 0, &t,
                     ctx), 0);
  CHECK(t.pad_damping_ratio == 0.02 && t.pad_elasticity == 0);
  CHECK_STATUS(parse("transient: {duration: 1 s}\n", NULL, 0, &t, ctx), 0);
  CHECK(t.pad_damping_ratio == 0.0);
  expect_error("transient: {duration: 1 s, pad_damping_ratio: 1}\n", NULL,
               "t.yaml:8:47: transient.pad_damping_ratio: must be in [0, 1), got 1", ctx);
  tpjb_ctx_destroy(&ctx);
  return test_report("test_transient_keys");
}
