/* The stability driver of tpjb stability (tpjb_analysis_stability_*;
 * coefficients.md D9-D13) from C: its defaults (rotor mass 2 |W| / g_n,
 * the whirl frequency list, the onset search for fixed geometry only), its
 * eigenvalues against `tpjb stability --json` (the program given as argv[1])
 * and against dyncoef's eigenvalue problem called directly. */
#define _POSIX_C_SOURCE 200809L
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test.h"
#include "tpjb/analysis.h"

/* The --json document of `CLI stability ARGS`, parsed (NULL: failed). */
static json_t *cli_json(const char *cli, const char *args) {
  char cmd[1024];
  snprintf(cmd, sizeof cmd, "'%s' stability %s --json 2>/dev/null", cli, args);
  FILE *p = popen(cmd, "r");
  if (!p) return NULL;
  json_error_t e;
  json_t *o = json_loadf(p, 0, &e);
  pclose(p);
  return o;
}

static void check_against_cli(const tpjb_io_stability *d, const json_t *cli) {
  const json_t *s = json_object_get(cli, "stability");
  CHECK(s != NULL);
  if (!s) return;
  /* the document prints 12 significant digits */
  CHECK_CLOSE(json_real_value(json_object_get(s, "rotor_mass_kg")), d->rotor_mass, 1e-11, 0);
  const json_t *modes = json_object_get(json_object_get(s, "full_state_space"), "modes");
  CHECK((int)json_array_size(modes) == d->modes->n_modes);
  for (int i = 0; i < d->modes->n_modes && i < (int)json_array_size(modes); i++) {
    const json_t *m = json_array_get(modes, (size_t)i);
    CHECK_CLOSE(json_number_value(json_object_get(m, "eigenvalue_real_1_s")),
                d->modes->modes[i].re, 1e-11, 1e-9);
    CHECK_CLOSE(json_number_value(json_object_get(m, "damped_frequency_rad_s")),
                d->modes->modes[i].im, 1e-11, 1e-9);
  }
  const json_t *tab = json_object_get(s, "log_dec_vs_whirl_frequency");
  CHECK((int)json_array_size(tab) == d->n_red);
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: test_stability_driver TPJB\n");
    return 2;
  }
  const char *cli = argv[1];
  tpjb_ctx *ctx = NULL;
  CHECK_STATUS(tpjb_ctx_create(NULL, &ctx), 0);
  tpjb_case *c = malloc(sizeof *c);
  CHECK(c != NULL);

  { /* tilting pads (the default case), every default */
    tpjb_bearing *b = NULL;
    tpjb_analysis_stability *s = NULL;
    CHECK_STATUS(tpjb_io_case_read(TPJB_IO_DEFAULT_CASE, NULL, 0, c, ctx), 0);
    CHECK_STATUS(tpjb_bearing_create(c, ctx, &b), 0);
    CHECK_STATUS(tpjb_analysis_stability_create(c, b, NULL, &s, ctx), 0);
    CHECK(tpjb_analysis_stability_point(s, ctx) >= 0);
    const tpjb_io_stability *d = tpjb_analysis_stability_doc(s);
    /* m = 2 |W| / g_n from the case's load, independently */
    const double W = hypot(c->operating.load[0], c->operating.load[1]);
    CHECK_CLOSE(d->rotor_mass, 2.0 * W / 9.80665, 1e-15, 0);
    CHECK_CLOSE(d->mass_per_bearing, W / 9.80665, 1e-15, 0);
    CHECK(!strncmp(d->mass_from, "load", 4));
    /* the default whirl frequencies 0.25 .. 2 x the running speed */
    static const double ratios[] = {0.25, 0.5, 0.75, 1.0, 1.5, 2.0};
    CHECK(d->n_red == 6);
    for (int k = 0; k < d->n_red && k < 6; k++)
      CHECK_CLOSE(d->red[k].Omega, ratios[k] * c->operating.speed, 1e-15, 0);
    /* another path: dyncoef's eigenvalue problem with m_b = |W| / g_n */
    tpjb_stability *ref = calloc(1, sizeof *ref);
    CHECK(ref != NULL);
    CHECK_STATUS(tpjb_stability_full(d->full, W / 9.80665, ref, ctx), 0);
    CHECK(ref->n_modes == d->modes->n_modes && ref->rotor_mode == d->modes->rotor_mode);
    if (ref->rotor_mode >= 0) {
      CHECK_CLOSE(ref->modes[ref->rotor_mode].re, d->modes->modes[d->modes->rotor_mode].re, 0, 0);
      CHECK_CLOSE(ref->modes[ref->rotor_mode].im, d->modes->modes[d->modes->rotor_mode].im, 0, 0);
    }
    free(ref);
    /* tilting pads: no onset search by default */
    CHECK_STATUS(tpjb_analysis_stability_onset(s, ctx), 0);
    CHECK(d->onset == NULL);
    /* the eigenvalues tpjb stability prints */
    json_t *o = cli_json(cli, "");
    CHECK(o != NULL);
    if (o) check_against_cli(d, o);
    /* the one-call document: the CLI's stability object, value for value */
    char *js = NULL;
    const tpjb_analysis_in in = {NULL, NULL, NULL, 0};
    CHECK_STATUS(tpjb_analysis_stability_document(&in, NULL, &js, ctx), 0);
    json_error_t e;
    json_t *mine = js ? json_loads(js, 0, &e) : NULL;
    CHECK(mine && o &&
          json_equal(json_object_get(mine, "stability"), json_object_get(o, "stability")));
    json_decref(mine);
    free(js);
    json_decref(o);
    tpjb_analysis_stability_destroy(&s);
    CHECK(s == NULL);
    tpjb_bearing_destroy(&b);
  }

  { /* a given mass and frequency list */
    tpjb_bearing *b = NULL;
    tpjb_analysis_stability *s = NULL;
    CHECK_STATUS(tpjb_io_case_read(TPJB_IO_DEFAULT_CASE, NULL, 0, c, ctx), 0);
    CHECK_STATUS(tpjb_bearing_create(c, ctx, &b), 0);
    tpjb_analysis_stability_request rq;
    tpjb_analysis_stability_request_default(&rq);
    const double f[2] = {1.0, 2 * TPJB_PI * 50.0};
    const int r[2] = {1, 0};
    rq.rotor_mass = 300.0;
    rq.freq = f;
    rq.ratio = r;
    rq.n_freq = 2;
    CHECK_STATUS(tpjb_analysis_stability_create(c, b, &rq, &s, ctx), 0);
    CHECK(tpjb_analysis_stability_point(s, ctx) >= 0);
    const tpjb_io_stability *d = tpjb_analysis_stability_doc(s);
    CHECK_CLOSE(d->mass_per_bearing, 150.0, 0, 0);
    CHECK_STR(d->mass_from, "input");
    CHECK(d->n_red == 2);
    if (d->n_red == 2) {
      CHECK_CLOSE(d->red[0].Omega, c->operating.speed, 1e-15, 0);
      CHECK_CLOSE(d->red[1].Omega, 2 * TPJB_PI * 50.0, 1e-15, 0);
    }
    json_t *o = cli_json(cli, "--mass 300 --freq 1x,50");
    CHECK(o != NULL);
    if (o) check_against_cli(d, o);
    json_decref(o);
    tpjb_analysis_stability_destroy(&s);
    tpjb_bearing_destroy(&b);
    rq.rotor_mass = -1.0;
    CHECK_STATUS(tpjb_analysis_stability_create(c, NULL, &rq, &s, ctx), TPJB_ERR_INPUT);
    CHECK(s == NULL);
  }

  { /* fixed geometry: no frequency table, the onset searched by default */
    tpjb_bearing *b = NULL;
    tpjb_analysis_stability *s = NULL;
    CHECK_STATUS(tpjb_io_case_read("plain-journal", NULL, 0, c, ctx), 0);
    CHECK_STATUS(tpjb_bearing_create(c, ctx, &b), 0);
    CHECK_STATUS(tpjb_analysis_stability_create(c, b, NULL, &s, ctx), 0);
    CHECK(tpjb_analysis_stability_point(s, ctx) >= 0);
    const tpjb_io_stability *d = tpjb_analysis_stability_doc(s);
    CHECK(d->n_red == 0 && d->full->n == 2);
    CHECK_CLOSE(d->rotor_mass,
                2.0 * hypot(c->operating.load[0], c->operating.load[1]) / 9.80665, 1e-15, 0);
    CHECK(tpjb_analysis_stability_onset(s, ctx) >= 0);
    CHECK(d->onset != NULL);
    json_t *o = cli_json(cli, "plain-journal");
    CHECK(o != NULL);
    if (o) {
      check_against_cli(d, o);
      const json_t *on = json_object_get(json_object_get(o, "stability"), "onset");
      if (d->onset && d->onset->found == 1)
        CHECK_CLOSE(json_number_value(json_object_get(on, "speed_hz")),
                    d->onset->speed / (2 * TPJB_PI), 1e-11, 0);
    }
    json_decref(o);
    tpjb_analysis_stability_destroy(&s);
    tpjb_bearing_destroy(&b);
  }
  free(c);
  tpjb_ctx_destroy(&ctx);
  return test_report("test_stability_driver");
}
