/* tpjb input: the transient: section (docs/user/input.md "transient"):
 * duration, sampling, the speed (a value or a piecewise-linear profile),
 * the journal mass, the initial state and its perturbation, external
 * forces, the orbit window, checkpoints and the integrator's tolerances.
 * Read into case_in.tr (tpjb_io_transient, tpjb/io_transient.h); the
 * section's checks are in its finish, each located at its key. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "schema.h"

#define RPM_PER_RAD_S (60.0 / (2.0 * TPJB_PI))

/* A time in s ("0.1 ms", a bare number in s). */
static int get_time(rd *r, const item *it, double lo, double hi,
                    unsigned flags, double *out) {
  key k = {"time", tpjb__read_num_si, 0, flags, TPJB_QTY_NONE, lo, hi, "s"};
  return tpjb__get_number(r, it, &k, "s", 0, out);
}

static int get_speed(rd *r, const item *it, double *out) {
  key k = {"speed", tpjb__read_num, 0, 0, TPJB_QTY_SPEED, 0, INF, NULL};
  return tpjb__get_number(r, it, &k, NULL, 0, out);
}

/* speed: a value, or [[t, speed], ...] (times from 0, ascending). */
static int read_speed(rd *r, const item *it, const key *k, void *dst) {
  (void)k;
  tpjb_io_transient *t = dst;
  int st = tpjb__check_alias(r, it);
  if (st) return st;
  t->speed_given = 1;
  if (it->v && fy_node_get_type(it->v) == FYNT_SCALAR) {
    t->n_speed = 1;
    t->speed_t[0] = 0.0;
    return get_speed(r, it, &t->speed[0]);
  }
  const char *what =
      "a speed or a profile [[time, speed], ...] (e.g. [[0 s, 0 rpm], "
      "[4 s, 8000 rpm]])";
  if ((st = tpjb__want_sequence(r, it, what))) return st;
  int n = fy_node_sequence_item_count(it->v);
  if (n < 1 || n > TPJB_IO_TRANSIENT_MAX_SPEEDS)
    return FAIL(r, it, "expected 1 to %d points [time, speed], got %d",
                TPJB_IO_TRANSIENT_MAX_SPEEDS, n);
  for (int i = 0; i < n; i++) {
    item e = {fy_node_sequence_get_by_index(it->v, i), it->v};
    size_t old = tpjb__push_index(r, i + 1);
    st = tpjb__want_sequence(r, &e, "a point [time, speed]");
    if (!st && fy_node_sequence_item_count(e.v) != 2)
      st = FAIL(r, &e, "expected a point [time, speed], got %d values",
                fy_node_sequence_item_count(e.v));
    if (!st) {
      item a = {fy_node_sequence_get_by_index(e.v, 0), e.v};
      item b = {fy_node_sequence_get_by_index(e.v, 1), e.v};
      size_t o2 = tpjb__push_index(r, 1);
      st = get_time(r, &a, 0, INF, 0, &t->speed_t[i]);
      tpjb__pop(r, o2);
      if (!st && i == 0 && t->speed_t[0] != 0.0) {
        o2 = tpjb__push_index(r, 1);
        st = FAIL(r, &a, "the profile starts at 0 s, got %g s", t->speed_t[0]);
        tpjb__pop(r, o2);
      }
      if (!st && i > 0 && !(t->speed_t[i] > t->speed_t[i - 1])) {
        o2 = tpjb__push_index(r, 1);
        st = FAIL(r, &a, "times must increase: %g s after %g s", t->speed_t[i],
                  t->speed_t[i - 1]);
        tpjb__pop(r, o2);
      }
      if (!st) {
        o2 = tpjb__push_index(r, 2);
        st = get_speed(r, &b, &t->speed[i]);
        tpjb__pop(r, o2);
      }
    }
    tpjb__pop(r, old);
    if (st) return st;
  }
  t->n_speed = n;
  return 0;
}

/* A duration key (s). */
static int read_time(rd *r, const item *it, const key *k, void *dst) {
  return get_time(r, it, k->lo, k->hi, k->flags,
                  (double *)((char *)dst + k->off));
}

/* A velocity [vx, vy] in m/s. */
static int read_velocity(rd *r, const item *it, const key *k, void *dst) {
  const char *what = "a list of two velocities [X, Y] (m/s)";
  int st = tpjb__want_sequence(r, it, what);
  if (st) return st;
  int n = fy_node_sequence_item_count(it->v);
  if (n != 2) return FAIL(r, it, "expected %s, got %d values", what, n);
  double *out = (double *)((char *)dst + k->off);
  key kv = {"velocity", tpjb__read_num_si, 0, 0, TPJB_QTY_NONE, -INF, INF,
            "m/s"};
  for (int i = 0; i < 2; i++) {
    item e = {fy_node_sequence_get_by_index(it->v, i), it->v};
    size_t old = tpjb__push_index(r, i + 1);
    st = tpjb__get_number(r, &e, &kv, "m/s", 0, &out[i]);
    tpjb__pop(r, old);
    if (st) return st;
  }
  return 0;
}

/* A frequency: "0.5x" (a multiple of the running speed) or a speed
 * ("50 Hz", "3000 rpm"; a bare number is rad/s). */
static int read_frequency(rd *r, const item *it, const key *k, void *dst) {
  (void)k;
  tpjb_io_transient_force *f = dst;
  char text[MAX_TEXT];
  int st = tpjb__get_text(r, it,
                          "a frequency: a ratio of the running speed (0.5x) "
                          "or a speed (50 Hz, 3000 rpm)",
                          text, sizeof text);
  if (st) return st;
  size_t n = strlen(text);
  while (n && text[n - 1] == ' ') n--;
  if (n > 1 && (text[n - 1] == 'x' || text[n - 1] == 'X')) {
    char *end;
    text[n - 1] = '\0';
    double v = strtod(text, &end);
    while (*end == ' ') end++;
    if (end == text || *end || !isfinite(v) || !(v > 0.0))
      return FAIL(r, it, "expected a ratio > 0 of the running speed (0.5x), "
                         "got '%sx'", text);
    f->frequency = v;
    f->ratio = 1;
    return 0;
  }
  key kf = {"frequency", tpjb__read_num, 0, LO_OPEN, TPJB_QTY_SPEED, 0, INF,
            NULL};
  f->ratio = 0;
  return tpjb__get_number(r, it, &kf, NULL, 0, &f->frequency);
}

/* ---- forces: [{type, at, amplitude, frequency, phase, time, width}] ---- */

static const char *const force_names[] = {"harmonic", "impulse"};
static const int force_values[] = {TPJB_TRANSIENT_FORCE_HARMONIC,
                                   TPJB_TRANSIENT_FORCE_IMPULSE};
static const enum_spec force_enum = {2, force_names, force_values, NULL, 0};

#define FRC(name, field, kind, lo, hi, fl)                                     \
  NUM(name, tpjb_io_transient_force, field, kind, lo, hi, fl)
static int force_finish(rd *r, const item *map, void *dst, const item *vals);
static const key force_keys[] = {
    {"type", tpjb__read_enum, offsetof(tpjb_io_transient_force, kind), 0,
     TPJB_QTY_NONE, 0, 0, &force_enum},
    FRC("at", at, TPJB_QTY_LENGTH, 0, INF, 0),
    {"amplitude", tpjb__read_vec2,
     offsetof(tpjb_io_transient_force, amplitude), REQ, TPJB_QTY_FORCE, -INF,
     INF, NULL},
    {"frequency", read_frequency, 0, 0, TPJB_QTY_NONE, 0, 0, NULL},
    FRC("phase", phase, TPJB_QTY_ANGLE, -INF, INF, 0),
    {"time", read_time, offsetof(tpjb_io_transient_force, time), 0,
     TPJB_QTY_NONE, 0, INF, "s"},
    {"width", read_time, offsetof(tpjb_io_transient_force, width), LO_OPEN,
     TPJB_QTY_NONE, 0, INF, "s"}};
static const section force_section = SECTION(force_keys, 0, force_finish);

static int force_finish(rd *r, const item *map, void *dst, const item *vals) {
  tpjb_io_transient_force *f = dst;
  const section *s = &force_section;
  const char *need[2][2] = {{"frequency", NULL}, {"time", "width"}};
  const char *refuse[2][3] = {{"time", "width", NULL},
                              {"frequency", "phase", NULL}};
  int k = f->kind == TPJB_TRANSIENT_FORCE_IMPULSE;
  for (int i = 0; i < 2 && need[k][i]; i++)
    if (!tpjb__val_of(s, vals, need[k][i])) {
      size_t old = tpjb__push(r, need[k][i]);
      int st = FAIL(r, map, "required key is missing (%s %s force)",
                    k ? "an" : "a", force_names[k]);
      tpjb__pop(r, old);
      return st;
    }
  for (int i = 0; i < 3 && refuse[k][i]; i++) {
    const item *v = tpjb__val_of(s, vals, refuse[k][i]);
    if (v) {
      size_t old = tpjb__push(r, refuse[k][i]);
      int st = FAIL(r, v, "not a key of a %s force (its keys: %s)",
                    force_names[k],
                    k ? "type, at, amplitude, time, width"
                      : "type, at, amplitude, frequency, phase");
      tpjb__pop(r, old);
      return st;
    }
  }
  return 0;
}

static int read_forces(rd *r, const item *it, const key *k, void *dst) {
  (void)k;
  tpjb_io_transient *t = dst;
  int st = tpjb__want_sequence(
      r, it, "a list of forces {type, at, amplitude, frequency, ...}");
  if (st) return st;
  int n = fy_node_sequence_item_count(it->v);
  if (n > TPJB_IO_TRANSIENT_MAX_FORCES)
    return FAIL(r, it, "at most %d forces, got %d", TPJB_IO_TRANSIENT_MAX_FORCES,
                n);
  for (int i = 0; i < n; i++) {
    item e = {fy_node_sequence_get_by_index(it->v, i), it->v};
    tpjb_io_transient_force *f = &t->forces[i];
    memset(f, 0, sizeof *f);
    f->kind = TPJB_TRANSIENT_FORCE_HARMONIC;
    f->at = NAN;
    size_t old = tpjb__push_index(r, i + 1);
    st = tpjb__read_section(r, &e, &force_section, f);
    tpjb__pop(r, old);
    if (st) return st;
  }
  t->n_forces = n;
  return 0;
}

/* ---- the section --------------------------------------------------------- */

static const char *const initial_names[] = {"equilibrium", "rest"};
static const int initial_values[] = {TPJB_TRANSIENT_INITIAL_EQUILIBRIUM,
                                     TPJB_TRANSIENT_INITIAL_REST};
static const enum_spec initial_enum = {2, initial_names, initial_values, NULL,
                                       0};

static const char *const reduction_names[] = {"full", "craig_bampton"};
static const int reduction_values[] = {0, 1};
static const enum_spec reduction_enum = {2, reduction_names, reduction_values,
                                         NULL, 0};

static const key perturbation_keys[] = {
    {"displacement", tpjb__read_vec2, offsetof(tpjb_io_transient, displacement),
     0, TPJB_QTY_LENGTH, -INF, INF, NULL},
    {"velocity", read_velocity, offsetof(tpjb_io_transient, velocity), 0,
     TPJB_QTY_NONE, 0, 0, NULL},
    NUM("at", tpjb_io_transient, perturbation_at, TPJB_QTY_LENGTH, 0, INF, 0)};
static const section perturbation_section =
    SECTION(perturbation_keys, 0, NULL);

/* An integer key stored as a long. */
static int read_long(rd *r, const item *it, const key *k, void *dst) {
  double v;
  int st = tpjb__get_number(r, it, k, NULL, 1, &v);
  if (st) return st;
  *(long *)((char *)dst + k->off) = (long)v;
  return 0;
}

static int transient_finish(rd *r, const item *map, void *dst,
                            const item *vals);
#define TIME_KEY(name, field, fl)                                              \
  {name, read_time, offsetof(tpjb_io_transient, field), fl, TPJB_QTY_NONE, 0,  \
   INF, "s"}
static const key transient_keys[] = {
    TIME_KEY("duration", duration, REQ | LO_OPEN),
    TIME_KEY("output_interval", output_interval, LO_OPEN),
    {"speed", read_speed, 0, 0, TPJB_QTY_NONE, 0, 0, NULL},
    NUM("journal_mass", tpjb_io_transient, journal_mass, TPJB_QTY_MASS, 0, INF,
        LO_OPEN),
    {"initial", tpjb__read_enum, offsetof(tpjb_io_transient, initial), 0,
     TPJB_QTY_NONE, 0, 0, &initial_enum},
    {"perturbation", tpjb__read_map, 0, 0, TPJB_QTY_NONE, 0, 0,
     &perturbation_section},
    {"forces", read_forces, 0, 0, TPJB_QTY_NONE, 0, 0, NULL},
    INT("orbit_revolutions", tpjb_io_transient, orbit_revolutions, 1, 1e6, 0),
    TIME_KEY("checkpoint_interval", checkpoint_interval, LO_OPEN),
    NUM("rtol", tpjb_io_transient, rtol, TPJB_QTY_NONE, 1e-14, 0.1, 0),
    NUM("atol", tpjb_io_transient, atol, TPJB_QTY_NONE, 0, 0.1, 0),
    {"max_steps", read_long, offsetof(tpjb_io_transient, max_steps), 0,
     TPJB_QTY_NONE, 1, 1e9, NULL},
    {"rotor_reduction", tpjb__read_enum, offsetof(tpjb_io_transient, rotor_reduction),
     0, TPJB_QTY_NONE, 0, 0, &reduction_enum},
    NUM("reduction_cutoff", tpjb_io_transient, reduction_cutoff, TPJB_QTY_SPEED, 0, 1e7,
        LO_OPEN),
    {"thermal", tpjb__read_transient_thermal, offsetof(tpjb_io_transient, thermal), 0,
     TPJB_QTY_NONE, 0, 0, NULL},
    {"film_model", tpjb__read_enum, offsetof(tpjb_io_transient, film_model), 0,
     TPJB_QTY_NONE, 0, 0, &tpjb__film_model_enum},
    NUM("film_tol", tpjb_io_transient, film_tol, TPJB_QTY_NONE, 1e-12, 0.1, 0),
    {"sample_films", tpjb__read_enum, offsetof(tpjb_io_transient, sample_films), 0,
     TPJB_QTY_NONE, 0, 0, &tpjb__film_model_enum}, /* T17 "Samples" */
    {"pad_elasticity", tpjb__read_enum, offsetof(tpjb_io_transient, pad_elasticity),
     0, TPJB_QTY_NONE, 0, 0, &tpjb__pad_elasticity_enum}, /* T18 */
    NUM("pad_damping_ratio", tpjb_io_transient, pad_damping_ratio, TPJB_QTY_NONE, 0,
        1, HI_OPEN)}; /* T18 */

static int transient_finish(rd *r, const item *map, void *dst,
                            const item *vals) {
  (void)map;
  tpjb_io_transient *t = dst;
  const section *s = &tpjb__transient_section;
  t->present = 1;
  struct fy_node *root = fy_document_root(r->fyd);
  t->rotor_case = root && tpjb__map_pair(root, "rotor") != NULL;
  int st;
  /* the samples' films: the expansion's where the films are (T17) */
  if (t->sample_films < 0) t->sample_films = t->film_model;
  /* the speed: the section's, else operating.speed (bearing cases) */
  if (!t->speed_given) {
    const tpjb_case *c = &r->ci->c;
    if (t->rotor_case && !tpjb__map_pair(root, "operating")) {
      size_t old = tpjb__push(r, "speed");
      st = FAIL(r, map, "required key is missing (a rotor case has no "
                        "operating.speed to take it from)");
      tpjb__pop(r, old);
      return st;
    }
    t->n_speed = 1;
    t->speed_t[0] = 0.0;
    t->speed[0] = c->operating.speed;
  }
  const item *di = tpjb__val_of(s, vals, "duration");
  if (isnan(t->output_interval)) t->output_interval = t->duration / 1000.0;
  const item *oi = tpjb__val_of(s, vals, "output_interval");
  if (oi && !(t->output_interval <= t->duration * (1.0 + 1e-12))) {
    size_t old = tpjb__push(r, "output_interval");
    st = FAIL(r, oi, "must be in (0, %g] s (the duration), got %g s",
              t->duration, t->output_interval);
    tpjb__pop(r, old);
    return st;
  }
  if (t->duration / t->output_interval > 1e8) {
    size_t old = tpjb__push(r, "output_interval");
    st = FAIL(r, oi ? oi : di,
              "must be >= %g s (at most 1e8 samples over the duration), got "
              "%g s",
              t->duration * 1e-8, t->output_interval);
    tpjb__pop(r, old);
    return st;
  }
  if (isnan(t->checkpoint_interval))
    t->checkpoint_interval = fmin(t->duration, 0.1);
  const item *ci = tpjb__val_of(s, vals, "checkpoint_interval");
  if (ci && !(t->checkpoint_interval >= t->output_interval * (1.0 - 1e-12))) {
    size_t old = tpjb__push(r, "checkpoint_interval");
    st = FAIL(r, ci, "must be >= %g s (the output interval), got %g s",
              t->output_interval, t->checkpoint_interval);
    tpjb__pop(r, old);
    return st;
  }
  /* equilibrium at the first speed needs a running journal */
  if (t->initial == TPJB_TRANSIENT_INITIAL_EQUILIBRIUM && !(t->speed[0] > 0.0)) {
    const item *ii = tpjb__val_of(s, vals, "initial");
    const item *si = tpjb__val_of(s, vals, "speed");
    size_t old = tpjb__push(r, ii ? "initial" : "speed");
    st = FAIL(r, ii ? ii : si ? si : map,
              "initial: equilibrium needs a speed > 0 at t = 0 (got %g rpm); "
              "start a run-up from rest with  initial: rest",
              t->speed[0] * RPM_PER_RAD_S);
    tpjb__pop(r, old);
    return st;
  }
  /* the orbit's window: whole revolutions at the final speed */
  double w_end = tpjb_io_transient_speed_at(t, t->duration);
  double avail = floor(t->duration * w_end / (2.0 * TPJB_PI) * (1.0 + 1e-12));
  const item *ri = tpjb__val_of(s, vals, "orbit_revolutions");
  if (ri && t->orbit_revolutions > avail) {
    size_t old = tpjb__push(r, "orbit_revolutions");
    if (avail < 1.0) /* not one revolution in the run: no range to offer */
      st = FAIL(r, ri,
                "the duration %g s holds no whole revolution at %g rpm (one "
                "takes %g s): lengthen transient.duration or leave "
                "orbit_revolutions out (no orbit is then reported), got %d",
                t->duration, w_end * RPM_PER_RAD_S,
                w_end > 0.0 ? 2.0 * TPJB_PI / w_end : INFINITY, t->orbit_revolutions);
    else
      st = FAIL(r, ri,
                "must be in [1, %.0f] (the whole revolutions of the duration "
                "%g s at %g rpm), got %d",
                avail, t->duration, w_end * RPM_PER_RAD_S, t->orbit_revolutions);
    tpjb__pop(r, old);
    return st;
  }
  if (!ri) t->orbit_revolutions = (int)fmin(10.0, avail);
  if (t->rotor_case) { /* a rotor case perturbs a node */
    const item *pi = tpjb__val_of(s, vals, "perturbation");
    if (pi && isnan(t->perturbation_at) &&
        (t->displacement[0] || t->displacement[1] || t->velocity[0] || t->velocity[1])) {
      size_t old = tpjb__push(r, "perturbation");
      st = FAIL(r, pi, "a rotor case perturbs a node: give its position along the rotor "
                       "with  at: (m)");
      tpjb__pop(r, old);
      return st;
    }
  }
  if (!t->rotor_case) {
    const item *pi = tpjb__val_of(s, vals, "perturbation");
    if (pi && !isnan(t->perturbation_at)) {
      size_t old = tpjb__push(r, "perturbation.at");
      item a;
      tpjb__find_path(r, "transient.perturbation.at", 25, &a);
      st = FAIL(r, &a, "only in a rotor case (a bearing case perturbs its "
                       "journal)");
      tpjb__pop(r, old);
      return st;
    }
    for (int i = 0; i < t->n_forces; i++)
      if (!isnan(t->forces[i].at)) {
        char path[64];
        snprintf(path, sizeof path, "transient.forces[%d].at", i + 1);
        item a;
        tpjb__find_path(r, path, strlen(path), &a);
        return tpjb__fail_at(r, &a, path,
                             "only in a rotor case (a bearing case's forces "
                             "act on its journal)");
      }
  }
  return tpjb__transient_pads_check(r, s, vals, t); /* T18 */
}
const section tpjb__transient_section =
    SECTION(transient_keys, 0, transient_finish);

/* ---- entry points -------------------------------------------------------- */

int tpjb_io_case_parse_transient(const char *text, size_t len,
                                 const char *display_name,
                                 const char *const *sets, int n_sets,
                                 tpjb_case *c, tpjb_io_transient *t,
                                 tpjb_ctx *ctx) {
  if (!t)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "transient case: invalid arguments");
  return tpjb__io_case_parse_transient(text, len, display_name, sets, n_sets,
                                       c, t, ctx);
}

int tpjb_io_case_read_transient(const char *source, const char *const *sets,
                                int n_sets, tpjb_case *c, tpjb_io_transient *t,
                                tpjb_ctx *ctx) {
  char *text;
  size_t len;
  int st = tpjb__case_source(source, &text, &len, ctx);
  if (st) return st;
  st = tpjb_io_case_parse_transient(text, len, source, sets, n_sets, c, t, ctx);
  free(text);
  return st;
}
