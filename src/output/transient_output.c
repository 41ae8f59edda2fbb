/* tpjb io: the summary of `tpjb transient` (the "transient" document,
 * docs/user/output.md "Transient"), its terminal table, and DIR/checkpoint
 * (the state at the last segment boundary, for --resume). Every file
 * whole or not at all (tpjb_io_write_atomic). */
#define _POSIX_C_SOURCE 200809L
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "output_impl.h"
#include "tpjb/io_transient.h"
#include "tpjb/transient.h"

#define RAD2DEG (180.0 / TPJB_PI)
#define RPM(w) ((w) * 60.0 / (2.0 * TPJB_PI))

unsigned long long tpjb_io_hash(unsigned long long h, const void *data,
                                size_t n) {
  const unsigned char *p = data;
  for (size_t i = 0; i < n; i++) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

static json_t *num(double v) { return tpjb__json_num(v); }

static json_t *pair(double a, double b) {
  json_t *arr = json_array();
  json_array_append_new(arr, num(a));
  json_array_append_new(arr, num(b));
  return arr;
}

/* ---- checkpoint ---------------------------------------------------------- */

static json_t *doubles(const double *v, int n) {
  json_t *a = json_array();
  for (int i = 0; i < n; i++) json_array_append_new(a, json_real(v[i]));
  return a;
}

int tpjb_io_transient_checkpoint_write(const char *dir,
                                       const tpjb_io_transient_checkpoint *k,
                                       tpjb_ctx *ctx) {
  if (!k || k->n < 0 || k->n > TPJB_IO_TRANSIENT_MAX_STATE || k->n_plant < 0 ||
      k->n_plant > TPJB_IO_TRANSIENT_MAX_PLANT)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "checkpoint: invalid state");
  for (int i = 0; i < k->n_plant; i++)
    if (!isfinite(k->plant[i]))
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "checkpoint: plant state %d is not finite at t = %g s", i, k->t);
  for (int i = 0; i < k->n; i++)
    if (!isfinite(k->x[i]) || !isfinite(k->v[i]))
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "checkpoint: state %d is not finite at t = %g s", i,
                        k->t);
  json_t *o = json_object();
  json_object_set_new(o, "kind", json_string("tpjb transient checkpoint"));
  json_object_set_new(o, "version", json_integer(1));
  json_object_set_new(o, "case_hash", json_string(k->case_hash));
  json_object_set_new(o, "t_s", json_real(k->t));
  json_object_set_new(o, "samples", json_integer(k->samples));
  json_object_set_new(o, "x", doubles(k->x, k->n));
  json_object_set_new(o, "v", doubles(k->v, k->n));
  json_object_set_new(
      o, "stats",
      json_pack("{s:I,s:I,s:I,s:I,s:I,s:I,s:f}", "steps", (json_int_t)k->steps,
                "rejected_steps", (json_int_t)k->rejected, "film_solves",
                (json_int_t)k->residuals, "jacobians", (json_int_t)k->jacobians,
                "jacobians_reused", (json_int_t)k->jacobians_reused,
                "factorizations", (json_int_t)k->factorizations, "wall_s",
                k->wall));
  json_t *so = json_object_get(o, "stats"); /* the film expansion's (T17) */
  json_object_set_new(so, "film_expanded", json_integer(k->film_expanded));
  json_object_set_new(so, "film_renewals", json_integer(k->film_refreshes));
  json_object_set_new(so, "film_checks", json_integer(k->film_checks));
  json_object_set_new(so, "film_error", json_real(k->film_error));
  if (k->n_hist > 0) {
    json_t *hs = json_array();
    const double *h = k->hist;
    for (int i = 0; i < k->n_hist; i++) {
      const int nc = k->hist_cells[i];
      json_array_append_new(hs, json_pack("{s:f,s:o,s:o}", "t_s", k->hist_t[i], "theta",
                                          doubles(h, nc), "rho_h_kg_m2",
                                          doubles(h + nc, nc)));
      h += 2 * (size_t)nc;
    }
    json_object_set_new(o, "jfo_history", hs);
  }
  if (k->n_plant > 0) {
    json_object_set_new(o, "supply_plant", doubles(k->plant, k->n_plant));
  }
  if (k->n_pad_states > 0) /* T18 */
    json_object_set_new(o, "pad_states", doubles(k->pad_states, k->n_pad_states));
  /* 17 significant digits: every double reads back to the same bits */
  char *text = json_dumps(o, JSON_INDENT(1) | JSON_REAL_PRECISION(17));
  json_decref(o);
  if (!text) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "checkpoint: out of memory");
  char path[1200];
  snprintf(path, sizeof path, "%s/checkpoint", dir);
  int st = tpjb_io_write_atomic(path, text, strlen(text), ctx);
  free(text);
  return st;
}

static int read_doubles(json_t *a, double *v, int n) {
  if (!json_is_array(a) || (int)json_array_size(a) != n) return -1;
  for (int i = 0; i < n; i++) {
    json_t *e = json_array_get(a, (size_t)i);
    if (!json_is_number(e)) return -1;
    v[i] = json_number_value(e);
  }
  return 0;
}

int tpjb_io_transient_checkpoint_read(const char *dir,
                                      tpjb_io_transient_checkpoint *k,
                                      tpjb_ctx *ctx) {
  char path[1200];
  snprintf(path, sizeof path, "%s/checkpoint", dir);
  double *hist = k->hist;
  long hist_cap = hist ? k->hist_cap : 0;
  memset(k, 0, sizeof *k);
  k->hist = hist;
  k->hist_cap = hist_cap;
  json_error_t err;
  json_t *o = json_load_file(path, 0, &err);
  if (!o)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s: no checkpoint to resume from (%s)", path, err.text);
  const char *kind = json_string_value(json_object_get(o, "kind"));
  const char *hash = json_string_value(json_object_get(o, "case_hash"));
  json_t *x = json_object_get(o, "x"), *v = json_object_get(o, "v");
  json_t *s = json_object_get(o, "stats");
  int n = json_is_array(x) ? (int)json_array_size(x) : -1;
  int bad = !kind || strcmp(kind, "tpjb transient checkpoint") || !hash ||
            strlen(hash) >= sizeof k->case_hash || n < 1 ||
            n > TPJB_IO_TRANSIENT_MAX_STATE ||
            !json_is_number(json_object_get(o, "t_s")) ||
            !json_is_integer(json_object_get(o, "samples")) ||
            !json_is_object(s);
  if (!bad) {
    snprintf(k->case_hash, sizeof k->case_hash, "%s", hash);
    k->t = json_number_value(json_object_get(o, "t_s"));
    k->samples = (long)json_integer_value(json_object_get(o, "samples"));
    k->n = n;
    bad = read_doubles(x, k->x, n) || read_doubles(v, k->v, n) || k->samples < 1;
    k->steps = (long)json_integer_value(json_object_get(s, "steps"));
    k->rejected = (long)json_integer_value(json_object_get(s, "rejected_steps"));
    k->residuals = (long)json_integer_value(json_object_get(s, "film_solves"));
    k->jacobians = (long)json_integer_value(json_object_get(s, "jacobians"));
    k->jacobians_reused =
        (long)json_integer_value(json_object_get(s, "jacobians_reused"));
    k->factorizations =
        (long)json_integer_value(json_object_get(s, "factorizations"));
    k->wall = json_number_value(json_object_get(s, "wall_s"));
    /* the film expansion's (T17; absent from an older checkpoint: 0) */
    k->film_expanded = (long)json_integer_value(json_object_get(s, "film_expanded"));
    k->film_refreshes = (long)json_integer_value(json_object_get(s, "film_renewals"));
    k->film_checks = (long)json_integer_value(json_object_get(s, "film_checks"));
    k->film_error = json_number_value(json_object_get(s, "film_error"));
  }
  json_t *hs = json_object_get(o, "jfo_history");
  if (!bad && hs) {
    const int np = json_is_array(hs) ? (int)json_array_size(hs) : -1;
    long total = 0;
    bad = np < 1 || np > TPJB_MAX_PADS;
    for (int i = 0; !bad && i < np; i++) {
      json_t *e = json_array_get(hs, (size_t)i);
      json_t *th = json_object_get(e, "theta");
      const int nc = json_is_array(th) ? (int)json_array_size(th) : 0;
      bad = nc < 1 || !json_is_number(json_object_get(e, "t_s"));
      k->hist_cells[i] = nc;
      total += 2 * (long)nc;
    }
    if (!bad && total > k->hist_cap) {
      double *nh = realloc(k->hist, sizeof(double) * (size_t)total);
      if (!nh) {
        json_decref(o);
        return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "checkpoint: out of memory");
      }
      k->hist = nh;
      k->hist_cap = total;
    }
    double *h = k->hist;
    for (int i = 0; !bad && i < np; i++) {
      json_t *e = json_array_get(hs, (size_t)i);
      const int nc = k->hist_cells[i];
      k->hist_t[i] = json_number_value(json_object_get(e, "t_s"));
      bad = read_doubles(json_object_get(e, "theta"), h, nc) ||
            read_doubles(json_object_get(e, "rho_h_kg_m2"), h + nc, nc);
      h += 2 * (size_t)nc;
    }
    if (!bad) k->n_hist = np;
  }
  json_t *pl = json_object_get(o, "supply_plant");
  if (!bad && pl) {
    const int na = json_is_array(pl) ? (int)json_array_size(pl) : -1;
    bad = na < 1 || na > TPJB_IO_TRANSIENT_MAX_PLANT || read_doubles(pl, k->plant, na);
    if (!bad) k->n_plant = na;
  }
  json_t *ps = json_object_get(o, "pad_states"); /* T18 */
  if (!bad && ps) {
    const int ne = json_is_array(ps) ? (int)json_array_size(ps) : -1;
    bad = ne < 1 || ne > TPJB_IO_TRANSIENT_MAX_PAD_STATES ||
          read_doubles(ps, k->pad_states, ne);
    if (!bad) k->n_pad_states = ne;
  }
  json_decref(o);
  if (bad)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s: not a checkpoint of tpjb transient (malformed)", path);
  return TPJB_SUCCESS;
}

/* ---- summary ------------------------------------------------------------- */

static json_t *state_json(const tpjb_io_transient_state *s) {
  json_t *o = json_object();
  json_object_set_new(o, "time_s", num(s->t));
  json_object_set_new(o, "speed_rpm", num(RPM(s->speed)));
  json_t *j = json_object();
  json_object_set_new(j, "e_x_m", num(s->journal[0]));
  json_object_set_new(j, "e_y_m", num(s->journal[1]));
  json_object_set_new(j, "eccentricity_ratio", num(s->eccentricity_ratio));
  json_object_set_new(j, "attitude_angle_deg", num(s->attitude_angle * RAD2DEG));
  json_object_set_new(j, "velocity_m_s", pair(s->velocity[0], s->velocity[1]));
  json_object_set_new(o, "journal", j);
  json_object_set_new(o, "film_force_N", pair(s->force[0], s->force[1]));
  json_object_set_new(o, "h_min_m", num(s->h_min));
  json_object_set_new(o, "p_max_Pa", num(s->p_max));
  json_t *pads = json_array();
  for (int i = 0; i < s->n_pads; i++) {
    json_t *p = json_object();
    json_object_set_new(p, "index", json_integer(i + 1));
    json_object_set_new(p, "pivot_angle_deg", num(s->pivot_angle[i] * RAD2DEG));
    json_object_set_new(p, "tilt_rad", num(s->tilt[i]));
    json_object_set_new(p, "pivot_deflection_m", num(s->pivot[i]));
    json_object_set_new(p, "pitch_rad", num(s->pitch[i]));
    json_object_set_new(p, "force_N", pair(s->pad_force[i][0], s->pad_force[i][1]));
    json_object_set_new(p, "h_min_m", num(s->pad_h_min[i]));
    json_object_set_new(p, "p_max_Pa", num(s->pad_p_max[i]));
    json_array_append_new(pads, p);
  }
  json_object_set_new(o, "pads", pads);
  if (s->supply.n > 0) /* tpjb run's supply keys (supply_output.c) */
    json_object_set_new(o, "supply", tpjb__supply_state_json(&s->supply));
  return o;
}

static json_t *orbit_json(const tpjb_io_transient_orbit *b) {
  const tpjb_orbit *ob = &b->orbit;
  /* below the integrator's resolution the 1x component is noise: its
   * phases and sense of whirl are unknown */
  const int resolved = !(ob->major < b->resolution);
  json_t *e = json_object();
  json_object_set_new(e, "bearing", json_string(b->name));
  json_object_set_new(e, "node", json_integer(b->node));
  json_object_set_new(e, "z_m", num(b->z));
  json_object_set_new(e, "speed_rpm", num(RPM(b->speed)));
  json_object_set_new(e, "revolutions", json_integer(b->revolutions));
  json_object_set_new(e, "samples", json_integer(b->samples));
  json_object_set_new(e, "window_s", pair(b->window[0], b->window[1]));
  json_object_set_new(e, "amplitude_m", num(ob->major));
  json_object_set_new(e, "phase_deg", resolved ? num(ob->phase_x * RAD2DEG) : json_null());
  json_object_set_new(e, "amplitude_x_m", num(ob->amp_x));
  json_object_set_new(e, "amplitude_y_m", num(ob->amp_y));
  json_object_set_new(e, "phase_y_deg", resolved ? num(ob->phase_y * RAD2DEG) : json_null());
  json_object_set_new(e, "minor_m", num(ob->minor));
  json_object_set_new(e, "ellipse_angle_deg", resolved ? num(ob->angle * RAD2DEG) : json_null());
  json_object_set_new(e, "whirl", resolved ? json_string(ob->forward ? "forward" : "backward")
                                           : json_null());
  json_object_set_new(e, "resolution_m", num(b->resolution));
  json_object_set_new(e, "peak_to_peak_m",
                      num(fmax(b->peak_to_peak[0], b->peak_to_peak[1])));
  json_object_set_new(e, "peak_to_peak_x_m", num(b->peak_to_peak[0]));
  json_object_set_new(e, "peak_to_peak_y_m", num(b->peak_to_peak[1]));
  return e;
}

char *tpjb_io_transient_json(const tpjb_io_transient_doc *d, tpjb_ctx *ctx) {
  const tpjb_case *c = d->c;
  const tpjb_io_transient *t = d->t;
  json_t *o = json_object();
  json_object_set_new(o, "case", json_string(c->name));
  json_object_set_new(o, "kind", json_string("transient"));
  json_object_set_new(o, "model", json_string(tpjb__level_name(c->model.level)));
  json_object_set_new(o, "completed", json_boolean(!d->stopped));
  json_t *tr = json_object();
  json_object_set_new(tr, "simulated_s", num(d->simulated));
  json_object_set_new(tr, "wall_s", num(d->wall));
  json_object_set_new(tr, "steps", json_integer(d->steps));
  json_object_set_new(tr, "rejected_steps", json_integer(d->rejected));
  json_object_set_new(tr, "film_solves", json_integer(d->residuals));
  json_object_set_new(tr, "jacobians", json_integer(d->jacobians));
  json_object_set_new(tr, "jacobians_reused", json_integer(d->jacobians_reused));
  json_object_set_new(tr, "factorizations", json_integer(d->factorizations));
  { /* the films between exact solves (transient.md T17) */
    /* the model that ran: the expansion renews at least once when it is
     * on (its start, T17); exact under JFO, with a plant's states or
     * elastic pads whatever the key says */
    const int ex = d->t->film_model == TPJB_TRANSIENT_FILM_EXPANSION && d->film_refreshes > 0;
    json_t *fm = json_object();
    json_object_set_new(fm, "model", json_string(ex ? "expansion" : "exact"));
    json_object_set_new(fm, "tolerance", ex ? num(d->film_tol) : json_null());
    /* the samples' films (T17 "Samples"): the expansion's where it ran */
    json_object_set_new(fm, "samples",
                        json_string(ex && tpjb_io_transient_samples_expanded(d->t)
                                        ? "expansion" : "exact"));
    json_object_set_new(fm, "expanded_residuals", json_integer(d->film_expanded));
    json_object_set_new(fm, "renewals", json_integer(d->film_refreshes));
    json_object_set_new(fm, "checks", json_integer(d->film_checks));
    /* the largest error measured at an exact solve, over the tolerance;
     * null when none was measured (exact films, or no check yet) */
    json_object_set_new(fm, "largest_error",
                        ex && d->film_checks + d->film_refreshes > 0 ? num(d->film_error)
                                                                     : json_null());
    json_object_set_new(tr, "films", fm);
  }
  json_object_set_new(tr, "samples", json_integer(d->samples));
  json_object_set_new(tr, "segments", json_integer(d->segments));
  json_object_set_new(tr, "resumed", json_boolean(d->resumed));
  json_object_set_new(tr, "stopped", json_boolean(d->stopped));
  json_object_set_new(tr, "duration_s", num(t->duration));
  json_object_set_new(tr, "output_interval_s", num(t->output_interval));
  json_object_set_new(tr, "checkpoint_interval_s", num(t->checkpoint_interval));
  json_object_set_new(tr, "rtol", num(t->rtol));
  json_object_set_new(tr, "journal_mass_kg", num(d->journal_mass));
  json_object_set_new(tr, "initial",
                      json_string(t->initial == TPJB_TRANSIENT_INITIAL_REST
                                      ? "rest" : "equilibrium"));
  if (d->final) json_object_set_new(tr, "final", state_json(d->final));
  if (!d->final && d->n_finals > 0) { /* a rotor case: per bearing */
    json_t *fo = json_object(), *bs = json_array();
    json_object_set_new(fo, "time_s", num(d->finals[0].t));
    json_object_set_new(fo, "speed_rpm", num(RPM(d->finals[0].speed)));
    for (int b = 0; b < d->n_finals; b++) {
      json_t *e = state_json(&d->finals[b]);
      json_object_set_new(e, "bearing", json_string(d->final_names[b]));
      json_array_append_new(bs, e);
    }
    json_object_set_new(fo, "bearings", bs);
    json_object_set_new(tr, "final", fo);
  }
  json_t *orb = json_array();
  for (int i = 0; i < d->n_orbits; i++)
    json_array_append_new(orb, orbit_json(&d->orbits[i]));
  json_object_set_new(tr, "orbits", orb);
  if (d->rotor) {
    json_t *rd = json_object();
    json_object_set_new(rd, "model", json_string(d->reduced ? "craig_bampton" : "full"));
    json_object_set_new(rd, "coordinates_full", json_integer(d->n_full));
    json_object_set_new(rd, "coordinates", json_integer(d->n_reduced));
    json_object_set_new(rd, "modes", json_integer(d->n_modes));
    json_object_set_new(rd, "cutoff_rpm", num(RPM(d->cutoff)));
    json_object_set_new(rd, "eigenvalues_compared", json_integer(d->n_compared));
    json_object_set_new(rd, "eigenvalue_error", num(d->reduction_error));
    json_object_set_new(rd, "frequency_error", num(d->reduction_freq_error));
    json_object_set_new(tr, "reduction", rd);
  }
  if (d->thermal) json_object_set_new(tr, "thermal", tpjb__transient_thermal_json(d->thermal));
  if (d->n_thermals > 0) /* a rotor case's bearings (thermal_transient.md §11) */
    json_object_set_new(tr, "thermal", tpjb__transient_thermal_rotor_json(d));
  if (d->sump && json_object_get(tr, "thermal")) /* the oil tank (§13) */
    json_object_set_new(json_object_get(tr, "thermal"), "sump",
                        tpjb__transient_sump_json(d->sump));
  if (d->thermal && d->thermal->rotating)
    json_object_set_new(tr, "journal_temperature_difference",
                        tpjb__transient_journal_dT_json(d->thermal));
  if (d->morton) tpjb__transient_morton_json(tr, d); /* a rotor case's loop */
  json_object_set_new(o, "transient", tr);
  json_object_set_new(o, "version", json_string(TPJB_VERSION_STRING));
  char *text = json_dumps(o, JSON_INDENT(2) | JSON_REAL_PRECISION(15));
  json_decref(o);
  if (!text) TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "summary: out of memory");
  return text;
}

void tpjb_io_transient_print(FILE *out, const tpjb_io_transient_doc *d) {
  fprintf(out, "tpjb transient: %s (%s)\n", d->c->name,
          d->stopped ? "stopped before the end" : "complete");
  if (d->thermal || d->n_thermals > 0) /* one sample per accepted step */
    fprintf(out, "  simulated       %.6g s of %.6g s, %ld samples (one per step)\n",
            d->simulated, d->t->duration, d->samples);
  else
    fprintf(out, "  simulated       %.6g s of %.6g s, %ld samples every %.4g ms\n",
            d->simulated, d->t->duration, d->samples, 1e3 * d->t->output_interval);
  fprintf(out, "  cost            %.3g s wall, %ld steps (%ld rejected), %ld film "
               "solves, %ld Jacobians (%ld reused)\n",
          d->wall, d->steps, d->rejected, d->residuals, d->jacobians,
          d->jacobians_reused);
  if (d->rotor)
    fprintf(out, "  rotor model     %s, %d of %d coordinates, eigenvalue error %.3g\n",
            d->reduced ? "Craig-Bampton" : "full", d->n_reduced, d->n_full,
            d->reduction_error);
  else if (!d->thermal && !d->n_thermals)
    fprintf(out, "  journal mass    %.6g kg\n", d->journal_mass);
  if (d->final) {
    const tpjb_io_transient_state *s = d->final;
    fprintf(out, "  final (t = %.6g s, %.6g rpm)\n", s->t, RPM(s->speed));
    fprintf(out, "    journal       e = [%.5g, %.5g] um, eps = %.4f, attitude %.2f deg\n",
            1e6 * s->journal[0], 1e6 * s->journal[1], s->eccentricity_ratio,
            s->attitude_angle * RAD2DEG);
    fprintf(out, "    film force    [%.6g, %.6g] N\n", s->force[0], s->force[1]);
    fprintf(out, "    h_min         %.4g um    p_max %.4g MPa\n", 1e6 * s->h_min,
            1e-6 * s->p_max);
    for (int i = 0; i < s->n_pads; i++)
      fprintf(out, "    pad %-2d        tilt %+.5e rad  pivot %+.4e m  h_min %.4g um\n",
              i + 1, s->tilt[i], s->pivot[i], 1e6 * s->pad_h_min[i]);
  }
  for (int b = 0; !d->final && b < d->n_finals; b++) {
    const tpjb_io_transient_state *s = &d->finals[b];
    if (b == 0) fprintf(out, "  final (t = %.6g s, %.6g rpm)\n", s->t, RPM(s->speed));
    fprintf(out, "    %-12s  e = [%.5g, %.5g] um, eps = %.4f, force [%.6g, %.6g] N, "
                 "h_min %.4g um, p_max %.4g MPa\n",
            d->final_names[b], 1e6 * s->journal[0], 1e6 * s->journal[1],
            s->eccentricity_ratio, s->force[0], s->force[1], 1e6 * s->h_min,
            1e-6 * s->p_max);
  }
  if (d->thermal) tpjb__transient_thermal_print(out, d->thermal);
  if (d->n_thermals > 0) tpjb__transient_thermal_rotor_print(out, d);
  if (d->sump) tpjb__transient_sump_print(out, d->sump);
  if (d->morton) tpjb__transient_morton_print(out, d);
  for (int i = 0; i < d->n_orbits; i++) {
    const tpjb_io_transient_orbit *b = &d->orbits[i];
    if (b->orbit.major < b->resolution) { /* noise: no phase, no whirl */
      fprintf(out, "  1x orbit (%s, last %d revolutions): below the resolution "
                   "%.3g um (the integrator's absolute tolerance), peak-to-peak "
                   "%.4g um\n",
              b->name, b->revolutions, 1e6 * b->resolution,
              1e6 * fmax(b->peak_to_peak[0], b->peak_to_peak[1]));
      continue;
    }
    fprintf(out, "  1x orbit (%s, last %d revolutions): major %.4g um, minor %.4g "
                 "um, phase %.2f deg, %s, peak-to-peak %.4g um\n",
            b->name, b->revolutions, 1e6 * b->orbit.major, 1e6 * b->orbit.minor,
            b->orbit.phase_x * RAD2DEG, b->orbit.forward ? "forward" : "backward",
            1e6 * fmax(b->peak_to_peak[0], b->peak_to_peak[1]));
  }
}

int tpjb_io_write_transient_summary(const char *dir,
                                    const tpjb_io_transient_doc *d,
                                    tpjb_ctx *ctx) {
  int st = tpjb__ensure_dir(dir, ctx);
  if (st) return st;
  char *js = tpjb_io_transient_json(d, ctx);
  if (!js) return TPJB_ERR_NOMEM;
  char path[1200];
  snprintf(path, sizeof path, "%s/summary.json", dir);
  st = tpjb_io_write_atomic(path, js, strlen(js), ctx);
  free(js);
  return st;
}
