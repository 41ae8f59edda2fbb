/* tpjb io: results output (summary JSON, terminal table, field CSV), all
 * files written whole or not at all.  docs/user/cli.md "Summary document". */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <jansson.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tpjb/io.h"
#include "output_impl.h"

#define RAD2DEG (180.0 / TPJB_PI)
#define K2C(T) ((T)-273.15)


/* A JSON number, or null for a non-finite value (never NaN in an output). */
static json_t *num(double v) { return isfinite(v) ? json_real(v) : json_null(); }

static json_t *pair(double a, double b) {
  json_t *arr = json_array();
  json_array_append_new(arr, num(a));
  json_array_append_new(arr, num(b));
  return arr;
}

static int is_thd(const tpjb_case *c) { return c->model.level >= TPJB_LEVEL_THD; }

static double journal_temperature(const tpjb_case *c,
                                  const tpjb_bearing_result *r) {
  if (is_thd(c)) return r->T_journal;
  return isnan(c->operating.T_journal) ? tpjb_operating_supply_temperature(&c->operating)
                                       : c->operating.T_journal;
}

static double supply_temperature(const tpjb_case *c,
                                 const tpjb_bearing_result *r) {
  return is_thd(c) ? r->T_supply : tpjb_operating_supply_temperature(&c->operating);
}

static json_t *heat_json(double diss, double oil, double jour, double pad,
                         double clo) {
  json_t *h = json_object();
  json_object_set_new(h, "dissipation_W", num(diss));
  json_object_set_new(h, "oil_W", num(oil));
  json_object_set_new(h, "journal_W", num(jour));
  json_object_set_new(h, "pad_W", num(pad));
  json_object_set_new(h, "closure_W", num(clo));
  return h;
}

json_t *tpjb__warnings_json(const tpjb_warnings *w) {
  json_t *a = json_array();
  for (int i = 0; i < w->n; i++) {
    const tpjb_warning *e = &w->w[i];
    json_t *x = json_object();
    json_object_set_new(x, "code", json_string(e->code));
    json_object_set_new(x, "message", json_string(e->message));
    json_object_set_new(x, "pad", e->pad > 0 ? json_integer(e->pad) : json_null());
    json_object_set_new(x, "severity",
                        json_string(e->fatal ? "no_physical_solution" : "warning"));
    json_array_append_new(a, x);
  }
  return a;
}

char *tpjb_io_summary_json(const tpjb_case *c, const tpjb_bearing_result *r,
                           tpjb_ctx *ctx) {
  json_t *o = json_object();
  int tilting = c->bearing.type == TPJB_BEARING_TILTING_PAD;
  json_object_set_new(o, "case", json_string(c->name));
  json_object_set_new(o, "model", json_string(tpjb__level_name(c->model.level)));
  {
    json_t *mo = json_object();
    json_object_set_new(mo, "cavitation",
                        json_string(tpjb__cavitation_name(c->model.cavitation)));
    json_object_set_new(mo, "cavitation_pressure_Pa", num(c->model.p_cav));
    json_object_set_new(mo, "energy", json_string(tpjb__energy_name(c->model.energy)));
    json_object_set_new(mo, "mixing", json_string(tpjb__mixing_name(c->model.mixing)));
    json_object_set_new(o, "model_options", mo);
  }
  json_object_set_new(o, "bearing_type",
                      json_string(tilting ? "tilting_pad" : "fixed"));
  json_object_set_new(o, "converged", json_boolean(r->converged));
  json_object_set_new(o, "iterations", json_integer(r->iterations));
  json_object_set_new(o, "residual", num(r->residual));
  /* converged means residual <= tolerance (docs/theory/equilibrium.md E2);
   * how close a failed solve came, as the ratio */
  json_object_set_new(o, "tolerance", num(c->solver.tol));
  json_object_set_new(o, "residual_over_tolerance",
                      num(r->residual / c->solver.tol));
  json_object_set_new(o, "status", json_string(tpjb_strerror(r->status)));
  json_object_set_new(o, "speed_hz", num(c->operating.speed / (2.0 * TPJB_PI)));
  json_object_set_new(o, "speed_rpm", num(c->operating.speed * 60.0 / (2.0 * TPJB_PI)));
  json_object_set_new(o, "rotation",
                      json_string(c->operating.direction > 0 ? "ccw" : "cw"));
  json_object_set_new(o, "mode", json_string(c->operating.given_position
                                                 ? "given_position" : "given_load"));
  json_object_set_new(o, "load_N", pair(r->load[0], r->load[1]));
  json_t *j = json_object();
  json_object_set_new(j, "e_x_m", num(r->journal[0]));
  json_object_set_new(j, "e_y_m", num(r->journal[1]));
  json_object_set_new(j, "eccentricity_ratio", num(r->eccentricity_ratio));
  json_object_set_new(j, "eccentricity_reference",
                      json_string(tilting ? "bearing_clearance" : "radial_clearance"));
  json_object_set_new(j, "attitude_angle_deg", num(r->attitude_angle * RAD2DEG));
  json_object_set_new(j, "temperature_C", num(K2C(journal_temperature(c, r))));
  json_object_set_new(j, "misalignment_rad",
                      pair(c->operating.misalignment[0], c->operating.misalignment[1]));
  json_object_set_new(o, "journal", j);
  json_object_set_new(o, "sommerfeld", num(r->sommerfeld));
  json_object_set_new(o, "sommerfeld_definition",
                      json_string(tilting ? "S = 2 mu L N R^3 / (W C_p^2) (paper 001 eq. 19)"
                                          : "S = (R/C)^2 mu N / P, P = W/(2 R L)"));
  json_object_set_new(o, "sommerfeld_viscosity_Pa_s", num(r->mu_sommerfeld));
  json_object_set_new(o, "sommerfeld_temperature_C", num(K2C(supply_temperature(c, r))));
  json_object_set_new(o, "supply_temperature_C", num(K2C(supply_temperature(c, r))));
  if (is_thd(c)) {
    json_object_set_new(o, "heat_balance",
                        heat_json(r->dissipation, r->heat_oil, r->heat_journal,
                                  r->heat_pad, r->heat_closure));
    json_object_set_new(o, "effective_viscosity_Pa_s", num(r->mu_effective));
    json_object_set_new(o, "effective_temperature_C", num(K2C(r->T_effective)));
    if (c->operating.feed.arrangement != TPJB_FEED_FLOODED) { /* feed.md */
      static const char *const fa[] = {"flooded", "leading_edge_groove",
                                       "spray_bar", "evacuated"};
      json_object_set_new(o, "feed_arrangement",
                          json_string(fa[c->operating.feed.arrangement]));
    }
    if (c->model.level >= TPJB_LEVEL_TEHD) {
      json_t *te = json_object();
      json_object_set_new(te, "clearance_change_m", num(r->clearance_change));
      json_object_set_new(te, "hot_clearance_m", num(r->hot_clearance));
      json_object_set_new(te, "journal_growth_m", num(r->growth_journal));
      json_object_set_new(te, "housing_growth_m", num(r->growth_housing));
      json_object_set_new(te, "pad_setup_time_s", num(r->solid_setup_time));
      json_object_set_new(te, "reduction",
                          json_string(c->tehd.reduction == TPJB_SOLID_MODAL
                                          ? "modal" : "full"));
      if (c->tehd.reduction == TPJB_SOLID_MODAL)
        json_object_set_new(te, "modal_error", num(r->modal_error));
      json_object_set_new(o, "tehd", te);
    }
    json_object_set_new(o, "journal_temperature_from",
                        json_string(isnan(c->operating.T_journal)
                                        ? "heat_balance" : "input"));
  }
  json_object_set_new(o, "h_min_m", num(r->h_min));
  json_object_set_new(o, "p_max_Pa", num(r->p_max));
  json_object_set_new(o, "T_max_C", num(K2C(r->T_max)));
  json_object_set_new(o, "power_loss_W", num(r->power_loss));
  json_t *fl = json_object();
  json_object_set_new(fl, "leading_edge", num(r->flow_lead));
  json_object_set_new(fl, "side_leakage", num(r->flow_side));
  json_object_set_new(fl, "trailing_edge", num(r->flow_trail));
  json_object_set_new(o, "flow_m3s", fl);
  tpjb__supply_json(o, c, r); /* supply_output.c */
  json_t *pads = json_array();
  for (int i = 0; i < r->n_pads; i++) {
    const tpjb_pad_result *p = &r->pads[i];
    json_t *po = json_object();
    json_object_set_new(po, "index", json_integer(i + 1));
    double pa = fmod(p->theta_pivot * RAD2DEG, 360.0);
    if (pa < 0) pa += 360.0;
    json_object_set_new(po, "pivot_angle_deg", num(pa));
    json_object_set_new(po, "tilt_rad", num(p->q[TPJB_Q_TILT]));
    json_object_set_new(po, "pivot_deflection_m", num(p->q[TPJB_Q_PIVOT]));
    json_object_set_new(po, "pitch_rad", num(p->q[TPJB_Q_PITCH]));
    json_object_set_new(po, "force_N", pair(p->Q[TPJB_Q_EX], p->Q[TPJB_Q_EY]));
    json_object_set_new(po, "pivot_force_N", num(p->Q[TPJB_Q_PIVOT]));
    json_object_set_new(po, "tilt_moment_Nm", num(p->Q[TPJB_Q_TILT]));
    json_object_set_new(po, "pitch_moment_Nm", num(p->Q[TPJB_Q_PITCH]));
    json_object_set_new(po, "h_min_m", num(p->h_min));
    json_object_set_new(po, "h_min_at", pair(fmod(p->h_min_theta * RAD2DEG + 720.0, 360.0), p->h_min_z));
    json_object_set_new(po, "p_max_Pa", num(p->p_max));
    json_object_set_new(po, "p_max_at", pair(fmod(p->p_max_theta * RAD2DEG + 720.0, 360.0), p->p_max_z));
    json_object_set_new(po, "T_max_C", num(K2C(p->T_max)));
    if (is_thd(c)) {
      json_t *ta = pair(fmod(p->T_max_theta * RAD2DEG + 720.0, 360.0), p->T_max_z);
      json_array_append_new(ta, num(p->T_max_xi));
      json_object_set_new(po, "T_max_at", ta);
      json_object_set_new(po, "T_75_C", num(K2C(p->T_75)));
      json_object_set_new(po, "T_75_film_mean_C", num(K2C(p->T_75_film)));
      json_object_set_new(po, "inlet_temperature_C", num(K2C(p->T_inlet)));
      json_object_set_new(po, "outlet_temperature_C", num(K2C(p->T_outlet)));
      json_object_set_new(po, "heat_balance",
                          heat_json(p->dissipation, p->heat_oil, p->heat_journal,
                                    p->heat_pad, p->heat_closure));
      json_object_set_new(po, "starvation_risk", json_boolean(p->starved));
      if (c->operating.feed.arrangement != TPJB_FEED_FLOODED)
        json_object_set_new(po, "inlet_fill_fraction", num(p->inlet_fill));
      if (c->model.level >= TPJB_LEVEL_TEHD) {
        json_t *de = json_object();
        json_object_set_new(de, "w_max_m", num(p->w_max));
        json_object_set_new(de, "w_min_m", num(p->w_min));
        json_object_set_new(de, "crowning_m", num(p->crowning));
        json_object_set_new(po, "deformation", de);
        json_object_set_new(po, "T_face_max_C", num(K2C(p->T_face_max)));
        json_object_set_new(po, "T_sensor_C", num(K2C(p->T_sensor)));
        json_object_set_new(po, "heat_to_sump_W", num(p->heat_sump));
        if (c->tehd.pivot_support == TPJB_SOLID_SUPPORT_CONTACT) {
          json_t *su = json_object();
          json_object_set_new(su, "stiffness_N_m", num(p->support_stiffness));
          json_object_set_new(su, "deflection_m", num(p->support_deflection));
          json_object_set_new(po, "pivot_support", su);
        }
      }
    } else {
      json_object_set_new(po, "T_75_C", num(K2C(supply_temperature(c, r))));
      json_object_set_new(po, "inlet_temperature_C", num(K2C(supply_temperature(c, r))));
    }
    json_object_set_new(po, "friction_force_N", num(p->friction_force));
    json_object_set_new(po, "power_loss_W", num(p->power_loss));
    json_object_set_new(po, "reynolds_max", num(p->re_max));
    /* the streamers' share of the cavitated film (film.md F4) */
    json_object_set_new(po, "cavitated_fraction", num(p->cavitated_fraction));
    json_object_set_new(po, "wetted_fraction", num(p->wetted_fraction));
    json_object_set_new(po, "fill_fraction_min", num(p->fill_min));
    if (c->model.cavitation == TPJB_CAVITATION_JFO) /* reynolds.md §7.1 */
      json_object_set_new(po, "film_reforms", json_boolean(p->reforms));
    json_t *pf = json_object();
    json_object_set_new(pf, "leading_edge", num(p->flow_lead));
    json_object_set_new(pf, "trailing_edge", num(p->flow_trail));
    json_object_set_new(pf, "side_leakage", num(p->flow_side));
    json_object_set_new(pf, "side_minus_z", num(p->flow_side_minus));
    json_object_set_new(pf, "side_plus_z", num(p->flow_side_plus));
    if (is_thd(c)) {
      json_object_set_new(pf, "leading_edge_oil", num(p->flow_lead_oil));
      json_object_set_new(pf, "trailing_edge_oil", num(p->flow_trail_oil));
      if (c->operating.feed.arrangement != TPJB_FEED_FLOODED) { /* feed.md */
        json_object_set_new(pf, "fresh_oil", num(p->flow_fresh));
        json_object_set_new(pf, "carried_oil", num(p->flow_carried));
        json_object_set_new(pf, "offered_oil", num(p->flow_available));
      }
    }
    json_object_set_new(po, "flow_m3s", pf);
    json_object_set_new(po, "cavitated_cells", json_integer(p->n_cavitated));
    if (is_thd(c)) {
      json_object_set_new(po, "pinned_cells", json_integer(p->n_pinned));
      json_object_set_new(po, "pinned_pressure_Pa", num(p->pinned_pressure));
      json_object_set_new(po, "held", json_boolean(p->held));
    }
    json_object_set_new(po, "unloaded", json_boolean(p->unloaded));
    json_object_set_new(po, "unstable", json_boolean(p->unstable));
    json_array_append_new(pads, po);
  }
  json_object_set_new(o, "pads", pads);
  {
    /* design warnings (docs/user/output.md "Warnings"): the caller's list,
     * or computed here when the caller did not */
    tpjb_warnings wl = r->warnings;
    if (!wl.computed) tpjb_bearing_warnings(c, r, &wl, ctx);
    json_object_set_new(o, "warnings", tpjb__warnings_json(&wl));
  }
  json_t *stats = json_object();
  json_object_set_new(stats, "factorizations", json_integer(r->factorizations));
  json_object_set_new(stats, "film_evaluations", json_integer(r->reynolds_solves));
  json_object_set_new(stats, "unknowns", json_integer(r->unknowns));
  json_object_set_new(stats, "jacobian_rank", json_integer(r->jacobian_rank));
  json_t *hist = json_array();
  for (int k = 0; k < r->iterations + 1 && k < 64; k++)
    json_array_append_new(hist, num(r->history[k]));
  json_object_set_new(stats, "residual_history", hist);
  json_object_set_new(stats, "mesh", json_pack("{s:i,s:i,s:i}", "circumferential",
                                               c->mesh.nx, "axial", c->mesh.nz,
                                               "film", c->mesh.ny));
  if (is_thd(c)) {
    json_object_set_new(stats, "thd_iterations", json_integer(r->thd_iterations));
    json_object_set_new(stats, "energy_factorizations",
                        json_integer(r->energy_factorizations));
    json_t *th = json_array();
    for (int k = 0; k < r->thd_iterations && k < 64; k++)
      json_array_append_new(th, num(r->thd_history[k]));
    json_object_set_new(stats, "thd_history_K", th);
  }
  json_object_set_new(o, "stats", stats);
  json_object_set_new(o, "timing_s", num(r->time));
  json_object_set_new(o, "version", json_string(TPJB_VERSION_STRING));
  char *text = json_dumps(o, JSON_INDENT(2) | JSON_REAL_PRECISION(12));
  json_decref(o);
  if (!text) TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "summary: out of memory");
  return text;
}

/* v in printf format fmt, or "n/a" when not known (never "nan"); the
 * text is in buf (NA_LEN characters). */
#define NA_LEN 32
static const char *na(char *buf, const char *fmt, double v) {
  if (!isfinite(v)) return "n/a";
  snprintf(buf, NA_LEN, fmt, v);
  return buf;
}

void tpjb_io_summary_print(FILE *out, const tpjb_case *c,
                           const tpjb_bearing_result *r) {
  int tilting = c->bearing.type == TPJB_BEARING_TILTING_PAD;
  fprintf(out, "%s\n", c->name);
  /* rpm to 6 digits: a slow speed is not "0 rpm" */
  fprintf(out, "  model %s, %s bearing, %d pad%s, %.4g Hz (%.6g rpm), %s\n",
          tpjb__level_name(c->model.level), tilting ? "tilting-pad" : "fixed-geometry",
          c->bearing.n_pads, c->bearing.n_pads == 1 ? "" : "s",
          c->operating.speed / (2 * TPJB_PI),
          c->operating.speed * 60 / (2 * TPJB_PI),
          r->converged ? "converged" : "NOT CONVERGED");
  fprintf(out, "  iterations %d, residual %.2e (tolerance %.2g), %ld factorizations, %.3g ms\n",
          r->iterations, r->residual, c->solver.tol, r->factorizations,
          1e3 * r->time);
  if (!(r->residual <= c->solver.tol) && isfinite(r->residual))
    fprintf(out, "  not converged: the residual is %.3g times the tolerance\n",
            r->residual / c->solver.tol);
  fprintf(out, "  load            [%.6g, %.6g] N\n", r->load[0], r->load[1]);
  fprintf(out, "  journal         e = [%.4g, %.4g] um, eps = %.4f (e/%s), attitude %.2f deg\n",
          1e6 * r->journal[0], 1e6 * r->journal[1], r->eccentricity_ratio,
          tilting ? "C_b" : "C", r->attitude_angle * RAD2DEG);
  { /* S is infinite at zero load: not defined, n/a as in the summary's null */
    char b1[NA_LEN];
    fprintf(out, "  Sommerfeld      %s (mu = %.4g Pa s at %.1f C)\n",
            na(b1, "%.4g", r->sommerfeld), r->mu_sommerfeld,
            K2C(supply_temperature(c, r)));
  }
  if (is_thd(c)) {
    fprintf(out, "  THD             %d outer iterations, %ld energy factorizations\n",
            r->thd_iterations, r->energy_factorizations);
    char b1[NA_LEN], b2[NA_LEN], b3[NA_LEN], b4[NA_LEN], b5[NA_LEN];
    fprintf(out, "  temperatures    supply %s C, T_max %s C, journal %s C (%s)\n",
            na(b1, "%.2f", K2C(r->T_supply)), na(b2, "%.2f", K2C(r->T_max)),
            na(b3, "%.2f", K2C(r->T_journal)),
            isnan(c->operating.T_journal) ? "heat balance" : "given");
    fprintf(out, "  heat balance    dissipation %s W = oil %s + journal %s + pads %s W (closure %s W)\n",
            na(b1, "%.4g", r->dissipation), na(b2, "%.4g", r->heat_oil),
            na(b3, "%.4g", r->heat_journal), na(b4, "%.4g", r->heat_pad),
            na(b5, "%.2g", r->heat_closure));
    if (c->model.level >= TPJB_LEVEL_TEHD)
      fprintf(out, "  TEHD            clearance change %.4g um (hot C_b %.4g um), journal growth %.4g um, pads set up in %.3g s\n",
              1e6 * r->clearance_change, 1e6 * r->hot_clearance,
              1e6 * r->growth_journal, r->solid_setup_time);
    if (c->model.level >= TPJB_LEVEL_TEHD && c->tehd.reduction == TPJB_SOLID_MODAL)
      fprintf(out, "  modal pads      %d Ritz vectors, error %.2g %% of the face "
                   "displacement against the full model%s\n",
              c->tehd.modes, 100.0 * r->modal_error,
              r->modal_error > 0.02 ? " (above 2 %: raise tehd.modes, docs/theory/tehd.md 2)"
                                    : "");
  }
  {
    char b1[NA_LEN];
    fprintf(out, "  h_min           %s um\n", na(b1, "%.4g", 1e6 * r->h_min));
    fprintf(out, "  p_max           %s MPa\n", na(b1, "%.4g", 1e-6 * r->p_max));
    fprintf(out, "  power loss      %s W\n", na(b1, "%.4g", r->power_loss));
  }
  fprintf(out, "  flow            lead %.4g l/min, side %.4g l/min\n",
          6e4 * r->flow_lead, 6e4 * r->flow_side);
  tpjb__supply_text(out, r); /* supply_output.c */
  fprintf(out, "  %-4s %9s %11s %11s %10s %10s %10s %10s %10s\n", "pad", "pivot/deg",
          "tilt/urad", "u/um", "Fx/N", "Fy/N", "h_min/um", "p_max/MPa", "P/W");
  for (int i = 0; i < r->n_pads; i++) {
    const tpjb_pad_result *p = &r->pads[i];
    double pa = fmod(p->theta_pivot * RAD2DEG + 720.0, 360.0);
    fprintf(out, "  %-4d %9.2f %11.4g %11.4g %10.4g %10.4g %10.4g %10.4g %10.4g%s\n",
            i + 1, pa, 1e6 * p->q[TPJB_Q_TILT], 1e6 * p->q[TPJB_Q_PIVOT],
            p->Q[TPJB_Q_EX], p->Q[TPJB_Q_EY], 1e6 * p->h_min, 1e-6 * p->p_max,
            p->power_loss, p->unloaded ? "  unloaded" : "");
  }
  if (is_thd(c)) {
    fprintf(out, "  %-4s %9s %9s %9s %9s %10s\n", "pad", "T_in/C", "T_out/C",
            "T_max/C", "T_75/C", "diss/W");
    for (int i = 0; i < r->n_pads; i++) {
      const tpjb_pad_result *p = &r->pads[i];
      char b1[NA_LEN], b2[NA_LEN], b3[NA_LEN], b4[NA_LEN], b5[NA_LEN];
      fprintf(out, "  %-4d %9s %9s %9s %9s %10s%s\n", i + 1,
              na(b1, "%.2f", K2C(p->T_inlet)), na(b2, "%.2f", K2C(p->T_outlet)),
              na(b3, "%.2f", K2C(p->T_max)), na(b4, "%.2f", K2C(p->T_75)),
              na(b5, "%.4g", p->dissipation), p->starved ? "  starvation risk" : "");
    }
    for (int i = 0; i < r->n_pads; i++)
      if (r->pads[i].held)
        fprintf(out, "  lifting off     pad %d: its tilt and cavitation set held by the "
                     "THD iteration (film force %.3g N, tilt moment %.3g N m, "
                     "cells missing at most %.3g Pa; docs/theory/thd.md 1.3)\n",
                i + 1, hypot(r->pads[i].Q[TPJB_Q_EX], r->pads[i].Q[TPJB_Q_EY]),
                r->pads[i].Q[TPJB_Q_TILT], r->pads[i].pinned_pressure);
    for (int i = 0; i < r->n_pads; i++)
      if (r->pads[i].n_pinned > 0 && !r->pads[i].held)
        fprintf(out, "  cavitation      pad %d: %d degenerate cell%s held cavitated, "
                     "missing at most %.3g Pa (docs/theory/thd.md 1.2)\n",
                i + 1, r->pads[i].n_pinned, r->pads[i].n_pinned > 1 ? "s" : "",
                r->pads[i].pinned_pressure);
  }
}

/* A growing text buffer for CSV output. */
typedef struct {
  char *s;
  size_t n, cap;
  int failed;
} buf_t;

static void buf_printf(buf_t *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
static void buf_printf(buf_t *b, const char *fmt, ...) {
  if (b->failed) return;
  for (;;) {
    va_list ap;
    va_start(ap, fmt);
    int k = vsnprintf(b->s ? b->s + b->n : NULL, b->s ? b->cap - b->n : 0, fmt, ap);
    va_end(ap);
    if (k < 0) { b->failed = 1; return; }
    if (b->s && b->n + (size_t)k < b->cap) { b->n += (size_t)k; return; }
    size_t nc = b->cap ? 2 * b->cap : 65536;
    while (nc < b->n + (size_t)k + 1) nc *= 2;
    char *ns = realloc(b->s, nc);
    if (!ns) { b->failed = 1; return; }
    b->s = ns;
    b->cap = nc;
  }
}

int tpjb_io_write_results(const char *dir, const tpjb_case *c,
                          const tpjb_bearing *b, const tpjb_bearing_result *r,
                          tpjb_ctx *ctx) {
  int st = tpjb__ensure_dir(dir, ctx);
  if (st) return st;
  size_t dl = strlen(dir) + 32;
  char *path = malloc(dl);
  if (!path) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
  for (int i = 0; i < r->n_pads && st == 0; i++) {
    const tpjb_film *f = tpjb_bearing_pad_film(b, i);
    const double *p = tpjb_bearing_pad_pressure(b, i);
    const double *h = tpjb_bearing_pad_thickness(b, i);
    int nx, nz;
    tpjb_film_size(f, &nx, &nz);
    buf_t bf = {0};
    tpjb__film_T ft;
    int Tf = tpjb__film_T_of(b, i, &ft), nyT = ft.ny;
    const double *wd = tpjb_bearing_pad_deformation(b, i);
    /* model.cavitation jfo: the solved fill fraction, the last column */
    const double *fill = c->model.cavitation == TPJB_CAVITATION_JFO
                             ? tpjb_pad_fill_fraction(tpjb_bearing_pad(b, i))
                             : NULL;
    buf_printf(&bf, "%s%s\n",
               Tf ? (wd ? "theta_deg,z_m,h_m,p_Pa,T_face_C,T_mean_C,w_m"
                        : "theta_deg,z_m,h_m,p_Pa,T_face_C,T_mean_C")
                  : "theta_deg,z_m,h_m,p_Pa",
               fill ? ",fill_fraction" : "");
    /* a z-symmetric solve holds z >= 0: mirror it to the whole length */
    int half = tpjb_film_is_half(f), rows = half ? 2 * nz : nz;
    for (int row = 0; row < rows; row++) {
      int jz = half ? (row < nz ? nz - 1 - row : row - nz) : row;
      double z = tpjb_film_z(f, jz) * (half && row < nz ? -1.0 : 1.0);
      for (int ix = 0; ix < nx; ix++) {
        int k = ix + nx * jz;
        buf_printf(&bf, "%.10g,%.10g,%.10g,%.10g",
                   tpjb_film_theta(f, ix) * RAD2DEG, z, h[k], p[k]);
        if (Tf) {
          buf_printf(&bf, ",%.8g,%.8g",
                     K2C(tpjb_bearing_pad_face_temperature(b, i, k)),
                     tpjb__film_T_mean_C(&ft, (size_t)k));
          if (wd) buf_printf(&bf, ",%.10g", wd[k]);
        }
        if (fill) buf_printf(&bf, ",%.10g", fill[k]);
        buf_printf(&bf, "\n");
      }
    }
    if (bf.failed) st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
    else {
      snprintf(path, dl, "%s/pad%d.csv", dir, i + 1);
      st = tpjb_io_write_atomic(path, bf.s, bf.n, ctx);
    }
    free(bf.s);
    if (Tf && st == 0) { /* cross-film temperature at mid-length (paper 001
                            fig. 13): the slice nearest z = 0 */
      buf_t bc = {0};
      int jm = half ? 0 : nz / 2;
      buf_printf(&bc, "theta_deg,xi,y_m,T_C\n");
      for (int ix = 0; ix < nx; ix++) {
        int k = ix + nx * jm;
        for (int l = 0; l < nyT; l++) {
          double xi = (l + 0.5) / nyT;
          buf_printf(&bc, "%.10g,%.6g,%.6g,%.8g\n", tpjb_film_theta(f, ix) * RAD2DEG,
                     xi, xi * h[k], tpjb__film_T_layer_C(&ft, (size_t)k, l));
        }
      }
      if (bc.failed) st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
      else {
        snprintf(path, dl, "%s/pad%d_crossfilm.csv", dir, i + 1);
        st = tpjb_io_write_atomic(path, bc.s, bc.n, ctx);
      }
      free(bc.s);
    }
  }
  if (st == 0) {
    char *js = tpjb_io_summary_json(c, r, ctx);
    if (!js) st = TPJB_ERR_NOMEM;
    else {
      snprintf(path, dl, "%s/summary.json", dir);
      size_t n = strlen(js);
      char *withnl = realloc(js, n + 2);
      if (withnl) { js = withnl; js[n++] = '\n'; js[n] = 0; }
      st = tpjb_io_write_atomic(path, js, n, ctx);
      free(js);
    }
  }
  free(path);
  return st;
}
