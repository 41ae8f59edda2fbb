/* tpjb io: output of the dynamic coefficients (`tpjb coeffs`) and of the
 * rigid-rotor stability (`tpjb stability`): the summary document of `run`
 * extended, terminal tables, CSV tables; files are written whole or not at
 * all (tpjb_io_write_atomic).  docs/user/cli.md "coeffs", docs/user/output.md. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "tpjb/io.h"
#include "output_impl.h"

#define RAD2DEG (180.0 / TPJB_PI)
#define HZ(w) ((w) / (2.0 * TPJB_PI))

static json_t *num(double v) { return isfinite(v) ? json_real(v) : json_null(); }

static json_t *mat2(const double a[2][2]) {
  return json_pack("[[o,o],[o,o]]", num(a[0][0]), num(a[0][1]), num(a[1][0]),
                   num(a[1][1]));
}

static json_t *matn(const double *a, int n) {
  json_t *rows = json_array();
  for (int i = 0; i < n; i++) {
    json_t *r = json_array();
    for (int j = 0; j < n; j++) json_array_append_new(r, num(a[i * n + j]));
    json_array_append_new(rows, r);
  }
  return rows;
}

static const char *perturbation_text(tpjb_level l) {
  if (l == TPJB_LEVEL_HD)
    return "linearized isothermal Reynolds equation about the equilibrium";
  if (l == TPJB_LEVEL_THD)
    return "linearized Reynolds equation about the equilibrium, "
           "temperature field frozen in the perturbation";
  return "linearized Reynolds equation about the equilibrium, temperature "
         "field and the pads' elastic deformation frozen in the perturbation "
         "(the pads move as rigid bodies on their pivots)";
}

static json_t *reduced_json(const tpjb_dyncoef_reduced *r, double speed) {
  json_t *o = json_object();
  json_object_set_new(o, "frequency_hz", num(HZ(r->Omega)));
  json_object_set_new(o, "frequency_ratio", num(speed > 0 ? r->Omega / speed : NAN));
  json_object_set_new(o, "K_N_per_m", mat2(r->K));
  json_object_set_new(o, "C_Ns_per_m", mat2(r->C));
  return o;
}

static json_t *reduced_list(const tpjb_io_coeff_point *p) {
  json_t *a = json_array();
  if (p->full)
    for (int k = 0; k < p->n_red; k++)
      json_array_append_new(a, reduced_json(&p->red[k], p->speed));
  return a;
}

static json_t *full_json(const tpjb_dyncoef_full *f) {
  json_t *o = json_object();
  json_t *dofs = json_array();
  for (int i = 0; i < f->n; i++) json_array_append_new(dofs, json_string(f->name[i]));
  json_object_set_new(o, "dofs", dofs);
  json_object_set_new(o, "K", matn(f->K, f->n));
  json_object_set_new(o, "C", matn(f->C, f->n));
  json_object_set_new(o, "M", matn(f->M, f->n));
  json_object_set_new(o, "units",
                      json_string("SI: force or moment on DOF i per unit "
                                  "displacement (m or rad), velocity, "
                                  "acceleration of DOF j; K = -dF/dq"));
  json_object_set_new(o, "perturbation", json_string(perturbation_text(f->level)));
  json_t *pads = json_array();
  for (int i = 0; i < f->n_pads; i++) {
    if (!(f->pad_mass[i] > 0.0) && !f->pad_dropped[i]) continue;
    json_t *p = json_object();
    json_object_set_new(p, "index", json_integer(i + 1));
    json_object_set_new(p, "dropped_unloaded", json_boolean(f->pad_dropped[i]));
    json_object_set_new(p, "mass_kg", num(f->pad_mass[i]));
    json_object_set_new(p, "J_tilt_kg_m2", num(f->pad_J_tilt[i]));
    json_object_set_new(p, "J_pitch_kg_m2", num(f->pad_J_pitch[i]));
    json_object_set_new(p, "m_tilt_pivot_kg_m", num(f->pad_m_tilt_pivot[i]));
    json_array_append_new(pads, p);
  }
  json_object_set_new(o, "pads", pads);
  json_object_set_new(o, "factorizations", json_integer(f->factorizations));
  json_object_set_new(o, "timing_s", num(f->time));
  return o;
}

/* The run summary as a JSON object to extend. */
static json_t *summary_object(const tpjb_case *c, const tpjb_bearing_result *r,
                              tpjb_ctx *ctx) {
  char *text = tpjb_io_summary_json(c, r, ctx);
  if (!text) return NULL;
  json_error_t err;
  json_t *o = json_loads(text, 0, &err);
  free(text);
  if (!o) TPJB_ERROR(ctx, TPJB_ERR_INTERNAL, "summary: %s", err.text);
  return o;
}

static char *dump(json_t *o, tpjb_ctx *ctx) {
  char *text = json_dumps(o, JSON_INDENT(2) | JSON_REAL_PRECISION(12));
  json_decref(o);
  if (!text) TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "summary: out of memory");
  return text;
}

char *tpjb_io_coeffs_json(const tpjb_io_coeffs *d, tpjb_ctx *ctx) {
  json_t *o = summary_object(d->c, d->point.res, ctx);
  if (!o) return NULL;
  json_object_set_new(o, "coefficients", reduced_list(&d->point));
  if (d->point.full)
    json_object_set_new(o, "coefficients_full", full_json(d->point.full));
  else
    json_object_set_new(o, "coefficients_full", json_null());
  if (d->n_speeds > 0) {
    json_t *t = json_array();
    for (int k = 0; k < d->n_speeds; k++) {
      const tpjb_io_coeff_point *p = &d->speeds[k];
      const tpjb_bearing_result *r = p->res;
      json_t *e = json_object();
      json_object_set_new(e, "speed_hz", num(HZ(p->speed)));
      json_object_set_new(e, "speed_rpm", num(60.0 * HZ(p->speed)));
      json_object_set_new(e, "status", json_string(tpjb_strerror(p->status)));
      json_object_set_new(e, "converged", json_boolean(r->converged));
      json_object_set_new(e, "iterations", json_integer(r->iterations));
      json_object_set_new(e, "e_x_m", num(r->journal[0]));
      json_object_set_new(e, "e_y_m", num(r->journal[1]));
      json_object_set_new(e, "eccentricity_ratio", num(r->eccentricity_ratio));
      json_object_set_new(e, "attitude_angle_deg", num(r->attitude_angle * RAD2DEG));
      json_object_set_new(e, "h_min_m", num(r->h_min));
      json_object_set_new(e, "power_loss_W", num(r->power_loss));
      json_object_set_new(e, "coefficients", reduced_list(p));
      json_object_set_new(e, "warnings", tpjb__warnings_json(&r->warnings));
      json_array_append_new(t, e);
    }
    json_object_set_new(o, "speed_table", t);
  }
  return dump(o, ctx);
}

static void print_reduced_header(FILE *out) {
  fprintf(out, "  %9s %7s %11s %11s %11s %11s %11s %11s %11s %11s\n", "f/Hz",
          "f/n", "Kxx/(N/m)", "Kxy", "Kyx", "Kyy", "Cxx/(Ns/m)", "Cxy", "Cyx",
          "Cyy");
}

/* the eight reduced coefficients, each %11.4g or n/a when not finite (a
 * whirl frequency so high that the pads' w^2 M overflows: the summary has
 * null there) */
static void print_kc(FILE *out, const tpjb_dyncoef_reduced *r) {
  const double v[8] = {r->K[0][0], r->K[0][1], r->K[1][0], r->K[1][1],
                       r->C[0][0], r->C[0][1], r->C[1][0], r->C[1][1]};
  for (int k = 0; k < 8; k++) {
    if (isfinite(v[k])) fprintf(out, " %11.4g", v[k]);
    else fprintf(out, " %11s", "n/a");
  }
  fprintf(out, "\n");
}

static void print_reduced(FILE *out, const tpjb_dyncoef_reduced *r, double speed) {
  fprintf(out, "  %9.4g %7.4g", HZ(r->Omega), r->Omega / speed);
  print_kc(out, r);
}

static void print_matrix(FILE *out, const char *title, const tpjb_dyncoef_full *f,
                         const double *a) {
  fprintf(out, "  %s\n  %-12s", title, "");
  for (int j = 0; j < f->n; j++) fprintf(out, " %11s", f->name[j]);
  fprintf(out, "\n");
  for (int i = 0; i < f->n; i++) {
    fprintf(out, "  %-12s", f->name[i]);
    for (int j = 0; j < f->n; j++) fprintf(out, " %11.4g", a[i * f->n + j]);
    fprintf(out, "\n");
  }
}

static void print_full(FILE *out, const tpjb_dyncoef_full *f) {
  fprintf(out, "  full matrices (%d DOFs; K = -dF/dq in N/m, N/rad, N m/m, N m/rad;"
          " C in those units times s; M in kg, kg m, kg m^2)\n", f->n);
  print_matrix(out, "K", f, f->K);
  print_matrix(out, "C", f, f->C);
  int any = 0;
  for (int k = 0; k < f->n * f->n; k++) any |= f->M[k] != 0.0;
  if (any) print_matrix(out, "M (pad inertia about the pivots)", f, f->M);
  for (int i = 0; i < f->n_pads; i++)
    if (f->pad_dropped[i])
      fprintf(out, "  pad %d is unloaded: its degrees of freedom are left out\n", i + 1);
}

void tpjb_io_coeffs_print(FILE *out, const tpjb_io_coeffs *d) {
  tpjb_io_summary_print(out, d->c, d->point.res);
  const tpjb_io_coeff_point *p = &d->point;
  if (!p->full) {
    fprintf(out, "  dynamic coefficients: not computed (%s)\n", tpjb_strerror(p->status));
  } else {
    fprintf(out, "  dynamic coefficients (%s; %ld factorizations, %.3g ms)\n",
            perturbation_text(p->full->level), p->full->factorizations,
            1e3 * p->full->time);
    print_reduced_header(out);
    for (int k = 0; k < p->n_red; k++) print_reduced(out, &p->red[k], p->speed);
    print_full(out, p->full);
  }
  if (d->n_speeds > 0) {
    fprintf(out, "  speed table (each equilibrium warm-started from the previous)\n");
    fprintf(out, "  %9s %9s %8s %9s", "speed/Hz", "rpm", "eps", "att/deg");
    fprintf(out, " %9s %11s %11s %11s %11s %11s %11s %11s %11s\n", "f/Hz",
            "Kxx/(N/m)", "Kxy", "Kyx", "Kyy", "Cxx/(Ns/m)", "Cxy", "Cyx", "Cyy");
    for (int k = 0; k < d->n_speeds; k++) {
      const tpjb_io_coeff_point *q = &d->speeds[k];
      if (!q->full) {
        fprintf(out, "  %9.4g %9.0f  %s\n", HZ(q->speed), 60 * HZ(q->speed),
                tpjb_strerror(q->status));
        continue;
      }
      for (int m = 0; m < q->n_red; m++) {
        const tpjb_dyncoef_reduced *r = &q->red[m];
        if (m == 0)
          fprintf(out, "  %9.4g %9.0f %8.4f %9.2f", HZ(q->speed), 60 * HZ(q->speed),
                  q->res->eccentricity_ratio, q->res->attitude_angle * RAD2DEG);
        else
          fprintf(out, "  %9s %9s %8s %9s", "", "", "", "");
        fprintf(out, " %9.4g", HZ(r->Omega));
        print_kc(out, r);
      }
      for (int m = 0; m < q->res->warnings.n; m++) {
        const tpjb_warning *w = &q->res->warnings.w[m];
        if (w->pad > 0)
          fprintf(out, "  %9s   warning %s (pad %d): %s\n", "", w->code, w->pad, w->message);
        else
          fprintf(out, "  %9s   warning %s: %s\n", "", w->code, w->message);
      }
    }
  }
}

/* ---- files ---------------------------------------------------------- */

static int write_string(const char *dir, const char *name, char *js, tpjb_ctx *ctx) {
  if (!js) return TPJB_ERR_NOMEM;
  tpjb__mtext t;
  int st = tpjb__mtext_open(&t, ctx);
  if (st == 0) {
    fprintf(t.f, "%s\n", js);
    st = tpjb__mtext_write(&t, dir, name, ctx);
  }
  free(js);
  return st;
}

/* A CSV number: "%.10g" (or the given format), empty when not finite (no
 * NaN in outputs). */
static void csv_num(FILE *f, const char *fmt, double v, int comma) {
  if (comma) fputc(',', f);
  if (isfinite(v)) fprintf(f, fmt, v);
}

static void csv_reduced_row(FILE *f, const tpjb_dyncoef_reduced *r, double speed) {
  const double v[10] = {HZ(r->Omega), speed > 0 ? r->Omega / speed : NAN,
                        r->K[0][0], r->K[0][1], r->K[1][0], r->K[1][1],
                        r->C[0][0], r->C[0][1], r->C[1][0], r->C[1][1]};
  for (int k = 0; k < 10; k++) csv_num(f, "%.10g", v[k], k > 0);
}

static const char *const reduced_header =
    "frequency_hz,frequency_ratio,Kxx_N_per_m,Kxy_N_per_m,Kyx_N_per_m,"
    "Kyy_N_per_m,Cxx_Ns_per_m,Cxy_Ns_per_m,Cyx_Ns_per_m,Cyy_Ns_per_m";

static int write_matrix_csv(const char *dir, const char *name,
                            const tpjb_dyncoef_full *f, const double *a,
                            tpjb_ctx *ctx) {
  tpjb__mtext t;
  int st = tpjb__mtext_open(&t, ctx);
  if (st) return st;
  fprintf(t.f, "dof");
  for (int j = 0; j < f->n; j++) fprintf(t.f, ",%s", f->name[j]);
  fprintf(t.f, "\n");
  for (int i = 0; i < f->n; i++) {
    fprintf(t.f, "%s", f->name[i]);
    for (int j = 0; j < f->n; j++) csv_num(t.f, "%.12g", a[i * f->n + j], 1);
    fprintf(t.f, "\n");
  }
  return tpjb__mtext_write(&t, dir, name, ctx);
}

int tpjb_io_write_coeffs(const char *dir, const tpjb_io_coeffs *d,
                         tpjb_ctx *ctx) {
  int st = tpjb__ensure_dir(dir, ctx);
  if (st) return st;
  st = write_string(dir, "summary.json", tpjb_io_coeffs_json(d, ctx), ctx);
  const tpjb_io_coeff_point *p = &d->point;
  if (st == 0 && p->full) {
    tpjb__mtext t;
    st = tpjb__mtext_open(&t, ctx);
    if (st == 0) {
      fprintf(t.f, "%s\n", reduced_header);
      for (int k = 0; k < p->n_red; k++) {
        csv_reduced_row(t.f, &p->red[k], p->speed);
        fprintf(t.f, "\n");
      }
      st = tpjb__mtext_write(&t, dir, "coefficients.csv", ctx);
    }
    if (st == 0) st = write_matrix_csv(dir, "coefficients_K.csv", p->full, p->full->K, ctx);
    if (st == 0) st = write_matrix_csv(dir, "coefficients_C.csv", p->full, p->full->C, ctx);
    if (st == 0) st = write_matrix_csv(dir, "coefficients_M.csv", p->full, p->full->M, ctx);
  }
  if (st == 0 && d->n_speeds > 0) {
    tpjb__mtext t;
    st = tpjb__mtext_open(&t, ctx);
    if (st == 0) {
      fprintf(t.f, "speed_hz,speed_rpm,converged,eccentricity_ratio,"
                   "attitude_angle_deg,e_x_m,e_y_m,%s\n", reduced_header);
      for (int k = 0; k < d->n_speeds; k++) {
        const tpjb_io_coeff_point *q = &d->speeds[k];
        for (int m = 0; m < (q->full ? q->n_red : 1); m++) {
          const double v[7] = {HZ(q->speed), 60 * HZ(q->speed), q->res->converged,
                               q->res->eccentricity_ratio,
                               q->res->attitude_angle * RAD2DEG, q->res->journal[0],
                               q->res->journal[1]};
          for (int j = 0; j < 7; j++) csv_num(t.f, j == 2 ? "%.0f" : "%.10g", v[j], j > 0);
          fputc(',', t.f);
          if (q->full) csv_reduced_row(t.f, &q->red[m], q->speed);
          else fprintf(t.f, ",,,,,,,,,");
          fprintf(t.f, "\n");
        }
      }
      st = tpjb__mtext_write(&t, dir, "speed_table.csv", ctx);
    }
  }
  return st;
}

/* ---- stability ------------------------------------------------------ */

static const char *whirl_name(int w) {
  return w > 0 ? "forward" : w < 0 ? "backward" : "none";
}
/* a root's whirl: real roots have none, planar orbits are lines */
static const char *mode_whirl(const tpjb_mode *m) {
  return m->whirl ? whirl_name(m->whirl) : m->im > 0.0 ? "planar" : "real";
}
/* %.*g of v, or "n/a" when it is not a number */
static const char *gfmt(char *buf, size_t n, int prec, double v) {
  if (isfinite(v)) snprintf(buf, n, "%.*g", prec, v);
  else snprintf(buf, n, "n/a");
  return buf;
}

static json_t *mode_json(const tpjb_mode *m) {
  json_t *o = json_object();
  json_object_set_new(o, "eigenvalue_real_1_s", num(m->re));
  json_object_set_new(o, "damped_frequency_rad_s", num(m->im));
  json_object_set_new(o, "damped_frequency_hz", num(m->frequency_hz));
  json_object_set_new(o, "natural_frequency_rad_s", num(hypot(m->re, m->im)));
  json_object_set_new(o, "log_dec", num(m->log_dec));
  json_object_set_new(o, "damping_ratio", num(m->damping_ratio));
  json_object_set_new(o, "journal_fraction", num(m->journal_fraction));
  json_object_set_new(o, "orbit_minor_to_major", num(m->ellipticity));
  json_object_set_new(o, "whirl", json_string(mode_whirl(m)));
  return o;
}

static json_t *stab_json(const tpjb_stability *s) {
  json_t *o = json_object();
  json_object_set_new(o, "stable", json_boolean(s->stable));
  json_object_set_new(o, "growth_rate_1_s", num(s->growth));
  json_object_set_new(o, "zero_roots", json_integer(s->n_zero));
  json_object_set_new(o, "zero_root_tolerance_1_s", num(s->zero_tol));
  json_object_set_new(o, "rotor_mode", s->rotor_mode >= 0
                                           ? mode_json(&s->modes[s->rotor_mode])
                                           : json_null());
  json_object_set_new(o, "backward_mode", s->backward_mode >= 0
                                              ? mode_json(&s->modes[s->backward_mode])
                                              : json_null());
  json_object_set_new(o, "whirl_frequency_ratio", num(s->whirl_ratio));
  json_t *a = json_array();
  for (int k = 0; k < s->n_modes; k++) json_array_append_new(a, mode_json(&s->modes[k]));
  json_object_set_new(o, "modes", a);
  return o;
}

static double rotor_log_dec(const tpjb_stability *s) {
  return s && s->rotor_mode >= 0 ? s->modes[s->rotor_mode].log_dec : NAN;
}
static double rotor_freq(const tpjb_stability *s) {
  return s && s->rotor_mode >= 0 ? s->modes[s->rotor_mode].im : NAN;
}

char *tpjb_io_stability_json(const tpjb_io_stability *d, tpjb_ctx *ctx) {
  json_t *o = summary_object(d->c, d->res, ctx);
  if (!o) return NULL;
  json_t *s = json_object();
  json_object_set_new(s, "model",
                      json_string("rigid rotor symmetric about mid-span on two "
                                  "identical bearings, cylindrical modes: each "
                                  "bearing carries half the rotor mass"));
  json_object_set_new(s, "rotor_mass_kg", num(d->rotor_mass));
  json_object_set_new(s, "mass_per_bearing_kg", num(d->mass_per_bearing));
  json_object_set_new(s, "mass_from", json_string(d->mass_from ? d->mass_from : "input"));
  if (d->full) {
    json_t *dofs = json_array();
    for (int i = 0; i < d->full->n; i++)
      json_array_append_new(dofs, json_string(d->full->name[i]));
    json_object_set_new(s, "dofs", dofs);
    json_object_set_new(s, "perturbation", json_string(perturbation_text(d->full->level)));
  }
  json_object_set_new(s, "authoritative", json_string("full_state_space"));
  if (d->modes) json_object_set_new(s, "full_state_space", stab_json(d->modes));
  json_object_set_new(s, "whirl_frequency_ratio_coefficients", num(d->whirl_ratio_coeffs));
  if (d->sync) json_object_set_new(s, "reduced_synchronous", stab_json(d->sync));
  if (d->iterated) {
    json_t *it = stab_json(d->iterated);
    json_object_set_new(it, "whirl_frequency_hz", num(HZ(d->Omega_iterated)));
    json_object_set_new(s, "reduced_at_mode_frequency", it);
  }
  if (d->n_red > 0) {
    json_t *a = json_array();
    for (int k = 0; k < d->n_red; k++) {
      json_t *e = reduced_json(&d->red[k], d->full ? d->full->speed : NAN);
      json_object_set_new(e, "log_dec", num(rotor_log_dec(&d->red_modes[k])));
      json_object_set_new(e, "damped_frequency_hz", num(HZ(rotor_freq(&d->red_modes[k]))));
      json_object_set_new(e, "stable", json_boolean(d->red_modes[k].stable));
      json_array_append_new(a, e);
    }
    json_object_set_new(s, "log_dec_vs_whirl_frequency", a);
  }
  if (d->onset) {
    const tpjb_onset *on = d->onset;
    json_t *e = json_object();
    json_object_set_new(e, "result", json_string(on->found == 1 ? "found"
                                                 : on->found == 0 ? "stable_over_range"
                                                                  : "unstable_over_range"));
    json_object_set_new(e, "speed_hz", num(HZ(on->speed)));
    json_object_set_new(e, "speed_rpm", num(60 * HZ(on->speed)));
    json_object_set_new(e, "whirl_frequency_ratio", num(on->whirl_ratio));
    json_object_set_new(e, "whirl_frequency_ratio_coefficients", num(on->whirl_ratio_coeffs));
    json_object_set_new(e, "eccentricity_ratio", num(on->eccentricity_ratio));
    json_object_set_new(e, "bracket_hz", json_pack("[o,o]", num(HZ(on->speed_lo)),
                                                   num(HZ(on->speed_hi))));
    json_object_set_new(e, "equilibria", json_integer(on->evaluations));
    json_object_set_new(s, "onset", e);
  }
  json_object_set_new(o, "stability", s);
  return dump(o, ctx);
}

static void print_modes(FILE *out, const tpjb_stability *s) {
  char b1[32], b2[32];
  fprintf(out, "  %4s %12s %12s %10s %9s %8s %9s %9s\n", "mode", "Re s/(1/s)",
          "f_d/Hz", "log dec", "zeta", "journal", "minor/maj", "whirl");
  for (int k = 0; k < s->n_modes; k++) {
    const tpjb_mode *m = &s->modes[k];
    fprintf(out, "  %4d %12.5g %12.5g %10s %9.4g %8.3f %9s %9s%s\n", k + 1, m->re,
            m->frequency_hz, m->im > 0.0 ? gfmt(b1, sizeof b1, 4, m->log_dec) : "n/a",
            m->damping_ratio, m->journal_fraction,
            m->im > 0.0 ? gfmt(b2, sizeof b2, 3, m->ellipticity) : "n/a", mode_whirl(m),
            k == s->rotor_mode ? "  <- rotor mode"
            : k == s->backward_mode ? "  <- backward rotor mode" : "");
  }
  if (s->n_zero)
    fprintf(out, "  %d root(s) at s = 0 (|s| <= %.2g 1/s): a direction without "
            "stiffness%s\n", s->n_zero, s->zero_tol,
            s->n_zero > 1 ? " (and without damping: s^2 = 0)" : "");
  fprintf(out, "  %s, growth rate %s 1/s\n", s->stable ? "stable" : "UNSTABLE",
          gfmt(b1, sizeof b1, 4, s->growth));
}

/* the rotor mode of one method on one line */
static void print_rotor(FILE *out, const tpjb_stability *s) {
  char b[32]; /* a growth rate of no root at all is -inf: n/a */
  if (s->rotor_mode >= 0) {
    const tpjb_mode *m = &s->modes[s->rotor_mode];
    fprintf(out, "log dec %.4g at %.4g Hz, %s whirl", m->log_dec, m->frequency_hz,
            mode_whirl(m));
    if (s->growth > m->re)
      fprintf(out, "; another root grows faster: %s (growth rate %s 1/s)\n",
              s->stable ? "stable" : "UNSTABLE", gfmt(b, sizeof b, 4, s->growth));
    else
      fprintf(out, " (%s)\n", s->stable ? "stable" : "UNSTABLE");
  } else {
    fprintf(out, "n/a: no forward or planar oscillatory journal mode "
            "(overdamped), %s (growth rate %s 1/s)\n",
            s->stable ? "stable" : "UNSTABLE", gfmt(b, sizeof b, 4, s->growth));
  }
}

void tpjb_io_stability_print(FILE *out, const tpjb_io_stability *d) {
  char b1[32], b2[32], b3[32];
  tpjb_io_summary_print(out, d->c, d->res);
  fprintf(out, "  rigid symmetric rotor, %.4g kg (%.4g kg per bearing, from %s)\n",
          d->rotor_mass, d->mass_per_bearing, d->mass_from ? d->mass_from : "input");
  if (d->modes) {
    int nd = d->full ? d->full->n : 2;
    fprintf(out, "  full state space (%d DOFs per bearing%s)\n", nd,
            nd > 2 ? ", pad inertia included" : "");
    print_modes(out, d->modes);
  }
  if (isfinite(d->whirl_ratio_coeffs))
    fprintf(out, "  whirl frequency ratio (Lund, synchronous coefficients): %.4g\n",
            d->whirl_ratio_coeffs);
  else
    fprintf(out, "  whirl frequency ratio (Lund, synchronous coefficients): none "
            "(no threshold: the cross-coupling cannot destabilize)\n");
  fprintf(out, "  rotor mode (least damped forward or planar journal mode), by method:\n");
  if (d->modes) {
    fprintf(out, "    %-48s", d->full && d->full->n > 2
                                      ? "full state space with pad DOFs (the answer):"
                                      : "full state space (the answer):");
    print_rotor(out, d->modes);
    if (d->modes->backward_mode >= 0) {
      const tpjb_mode *m = &d->modes->modes[d->modes->backward_mode];
      fprintf(out, "    (least damped backward mode: log dec %.4g at %.4g Hz)\n",
              m->log_dec, m->frequency_hz);
    }
  }
  if (d->sync) {
    fprintf(out, "    reduced 2x2 coefficients at 1x (approximation): ");
    print_rotor(out, d->sync);
  }
  if (d->iterated) {
    fprintf(out, "    reduced at its own frequency %.4g Hz (approx.): ", HZ(d->Omega_iterated));
    print_rotor(out, d->iterated);
  }
  if (d->n_red > 0) {
    fprintf(out, "  log dec of the rotor mode with the reduced coefficients at Omega "
            "(approximations):\n");
    fprintf(out, "  %9s %7s %10s %12s\n", "Omega/Hz", "ratio", "log dec", "f_d/Hz");
    for (int k = 0; k < d->n_red; k++)
      fprintf(out, "  %9.4g %7s %10s %12s\n", HZ(d->red[k].Omega),
              gfmt(b1, sizeof b1, 4, d->full ? d->red[k].Omega / d->full->speed : NAN),
              gfmt(b2, sizeof b2, 4, rotor_log_dec(&d->red_modes[k])),
              gfmt(b3, sizeof b3, 5, HZ(rotor_freq(&d->red_modes[k]))));
  }
  if (d->onset) {
    const tpjb_onset *on = d->onset;
    if (on->found == 1)
      fprintf(out, "  onset of instability: %.5g Hz (%.0f rpm), whirl frequency ratio "
              "%s (Lund formula %s), eps %.4f, %d equilibria\n",
              HZ(on->speed), 60 * HZ(on->speed), gfmt(b1, sizeof b1, 4, on->whirl_ratio),
              gfmt(b2, sizeof b2, 4, on->whirl_ratio_coeffs), on->eccentricity_ratio,
              on->evaluations);
    else
      fprintf(out, "  onset of instability: none, %s over the searched range "
              "(%d equilibria)\n", on->found == 0 ? "stable" : "unstable",
              on->evaluations);
  }
}

int tpjb_io_write_stability(const char *dir, const tpjb_io_stability *d,
                            tpjb_ctx *ctx) {
  int st = tpjb__ensure_dir(dir, ctx);
  if (st) return st;
  st = write_string(dir, "summary.json", tpjb_io_stability_json(d, ctx), ctx);
  if (st == 0 && d->modes) {
    tpjb__mtext t;
    st = tpjb__mtext_open(&t, ctx);
    if (st) return st;
    fprintf(t.f, "mode,eigenvalue_real_1_s,damped_frequency_hz,log_dec,"
                 "damping_ratio,journal_fraction,whirl,rotor_mode,"
                 "orbit_minor_to_major\n");
    for (int k = 0; k < d->modes->n_modes; k++) {
      const tpjb_mode *m = &d->modes->modes[k];
      fprintf(t.f, "%d,%.10g,%.10g,", k + 1, m->re, m->frequency_hz);
      if (isfinite(m->log_dec)) fprintf(t.f, "%.10g", m->log_dec);
      fprintf(t.f, ",%.10g,%.10g,%s,%d,%.10g\n", m->damping_ratio, m->journal_fraction,
              mode_whirl(m), k == d->modes->rotor_mode, m->ellipticity);
    }
    st = tpjb__mtext_write(&t, dir, "modes.csv", ctx);
  }
  return st;
}

/* ---- exports for rotor codes (issue 17; docs/user/export.md) -------- */

/* The rows an export gives: the synchronous (1x) reduced coefficients of
 * each speed table row that has them, or without a speed table the case's
 * operating point at each whirl frequency. */
typedef struct {
  double speed;                     /* rad/s */
  const tpjb_dyncoef_reduced *r;
} export_row;

static int export_rows(const tpjb_io_coeffs *d, int sync_only, export_row *rows,
                       int max, tpjb_ctx *ctx) {
  int n = 0;
  if (d->n_speeds > 0) {
    for (int k = 0; k < d->n_speeds; k++) {
      const tpjb_io_coeff_point *q = &d->speeds[k];
      if (!q->full) continue;
      for (int m = 0; m < q->n_red && n < max; m++) {
        if (sync_only && fabs(q->red[m].Omega - q->speed) > 1e-12 * q->speed) continue;
        rows[n++] = (export_row){q->speed, &q->red[m]};
        if (sync_only) break;
      }
    }
    if (n == 0 && sync_only)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "--export ross: the speed table has no synchronous "
                        "coefficients (give --freq with 1x)");
  } else if (d->point.full) {
    for (int m = 0; m < d->point.n_red && n < max; m++)
      rows[n++] = (export_row){d->point.speed, &d->point.red[m]};
  }
  if (n == 0)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "--export: no coefficients to export");
  return n;
}

/* A ZIP archive of stored (uncompressed) members, enough for an .xlsx. */
static unsigned long crc32_of(const char *s, size_t n) {
  unsigned long c = 0xffffffffUL;
  for (size_t i = 0; i < n; i++) {
    c ^= (unsigned char)s[i];
    for (int k = 0; k < 8; k++) c = (c >> 1) ^ (0xedb88320UL & (0UL - (c & 1UL)));
  }
  return c ^ 0xffffffffUL;
}

static void put16(tpjb__sbuf *b, unsigned v) {
  const char x[2] = {(char)(v & 0xff), (char)((v >> 8) & 0xff)};
  tpjb__sbuf_append(b, x, 2);
}

static void put32(tpjb__sbuf *b, unsigned long v) {
  put16(b, (unsigned)(v & 0xffff));
  put16(b, (unsigned)((v >> 16) & 0xffff));
}

typedef struct {
  const char *name;
  const char *data;
  size_t n;
} zip_member;

static void zip_archive(tpjb__sbuf *z, const zip_member *m, int nm) {
  unsigned long offset[8];
  for (int i = 0; i < nm; i++) {
    offset[i] = (unsigned long)z->n;
    put32(z, 0x04034b50UL);  /* local file header */
    put16(z, 20);            /* version needed */
    put16(z, 0);             /* flags */
    put16(z, 0);             /* stored */
    put16(z, 0);             /* time */
    put16(z, 0x21);          /* date 1980-01-01 */
    put32(z, crc32_of(m[i].data, m[i].n));
    put32(z, (unsigned long)m[i].n);
    put32(z, (unsigned long)m[i].n);
    put16(z, (unsigned)strlen(m[i].name));
    put16(z, 0);
    tpjb__sbuf_append(z, m[i].name, strlen(m[i].name));
    tpjb__sbuf_append(z, m[i].data, m[i].n);
  }
  const unsigned long cd = (unsigned long)z->n;
  for (int i = 0; i < nm; i++) {
    put32(z, 0x02014b50UL);  /* central directory entry */
    put16(z, 20);
    put16(z, 20);
    put16(z, 0);
    put16(z, 0);
    put16(z, 0);
    put16(z, 0x21);
    put32(z, crc32_of(m[i].data, m[i].n));
    put32(z, (unsigned long)m[i].n);
    put32(z, (unsigned long)m[i].n);
    put16(z, (unsigned)strlen(m[i].name));
    put16(z, 0);
    put16(z, 0);
    put16(z, 0);
    put16(z, 0);
    put32(z, 0);
    put32(z, offset[i]);
    tpjb__sbuf_append(z, m[i].name, strlen(m[i].name));
  }
  const unsigned long cd_size = (unsigned long)z->n - cd;
  put32(z, 0x06054b50UL);    /* end of central directory */
  put16(z, 0);
  put16(z, 0);
  put16(z, (unsigned)nm);
  put16(z, (unsigned)nm);
  put32(z, cd_size);
  put32(z, cd);
  put16(z, 0);
}

static void xlsx_text(tpjb__sbuf *s, char col, int row, const char *text) {
  tpjb__sbuf_printf(s, "<c r=\"%c%d\" t=\"inlineStr\"><is><t>%s</t></is></c>", col, row, text);
}

static void xlsx_num(tpjb__sbuf *s, char col, int row, double v) {
  if (isfinite(v)) tpjb__sbuf_printf(s, "<c r=\"%c%d\"><v>%.12g</v></c>", col, row, v);
}

/* DIR/ross_bearing.xlsx: the table BearingElement.from_table reads (first
 * sheet; a header row naming frequency, kxx ... cyy, a row of units, then
 * one row per frequency in rad/s, SI), in ROSS's axes (export.md). */
static int write_ross(const char *dir, const tpjb_io_coeffs *d, tpjb_ctx *ctx) {
  export_row rows[4096];
  int n = export_rows(d, 1, rows, 4096, ctx);
  if (n < 0) return n;
  const double s = d->c->operating.direction > 0 ? 1.0 : -1.0; /* cw: x mirrored */
  static const char *const head[9] = {"frequency", "kxx", "kxy", "kyx", "kyy",
                                      "cxx", "cxy", "cyx", "cyy"};
  static const char *const unit[9] = {"rad/s", "N/m", "N/m", "N/m", "N/m",
                                      "N*s/m", "N*s/m", "N*s/m", "N*s/m"};
  tpjb__sbuf sh = {0}, z = {0};
  tpjb__sbuf_printf(&sh, "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"yes\"?>\n"
                         "<worksheet xmlns=\"http://schemas.openxmlformats.org/"
                         "spreadsheetml/2006/main\"><sheetData>");
  tpjb__sbuf_printf(&sh, "<row r=\"1\">");
  for (int j = 0; j < 9; j++) xlsx_text(&sh, (char)('A' + j), 1, head[j]);
  tpjb__sbuf_printf(&sh, "</row><row r=\"2\">");
  for (int j = 0; j < 9; j++) xlsx_text(&sh, (char)('A' + j), 2, unit[j]);
  tpjb__sbuf_printf(&sh, "</row>");
  for (int i = 0; i < n; i++) {
    const tpjb_dyncoef_reduced *r = rows[i].r;
    /* the speed (rad/s) of a speed table row, else the whirl frequency */
    const double v[9] = {d->n_speeds > 0 ? rows[i].speed : r->Omega,
                         r->K[0][0], s * r->K[0][1], s * r->K[1][0], r->K[1][1],
                         r->C[0][0], s * r->C[0][1], s * r->C[1][0], r->C[1][1]};
    tpjb__sbuf_printf(&sh, "<row r=\"%d\">", i + 3);
    for (int j = 0; j < 9; j++) xlsx_num(&sh, (char)('A' + j), i + 3, v[j]);
    tpjb__sbuf_printf(&sh, "</row>");
  }
  tpjb__sbuf_printf(&sh, "</sheetData></worksheet>\n");
  static const char types[] =
      "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"yes\"?>\n"
      "<Types xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\">"
      "<Default Extension=\"rels\" ContentType=\"application/"
      "vnd.openxmlformats-package.relationships+xml\"/>"
      "<Default Extension=\"xml\" ContentType=\"application/xml\"/>"
      "<Override PartName=\"/xl/workbook.xml\" ContentType=\"application/"
      "vnd.openxmlformats-officedocument.spreadsheetml.sheet.main+xml\"/>"
      "<Override PartName=\"/xl/worksheets/sheet1.xml\" ContentType=\"application/"
      "vnd.openxmlformats-officedocument.spreadsheetml.worksheet+xml\"/></Types>\n";
  static const char rels[] =
      "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"yes\"?>\n"
      "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">"
      "<Relationship Id=\"rId1\" Type=\"http://schemas.openxmlformats.org/officeDocument/"
      "2006/relationships/officeDocument\" Target=\"xl/workbook.xml\"/></Relationships>\n";
  static const char book[] =
      "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"yes\"?>\n"
      "<workbook xmlns=\"http://schemas.openxmlformats.org/spreadsheetml/2006/main\" "
      "xmlns:r=\"http://schemas.openxmlformats.org/officeDocument/2006/relationships\">"
      "<sheets><sheet name=\"bearing\" sheetId=\"1\" r:id=\"rId1\"/></sheets></workbook>\n";
  static const char book_rels[] =
      "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"yes\"?>\n"
      "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">"
      "<Relationship Id=\"rId1\" Type=\"http://schemas.openxmlformats.org/officeDocument/"
      "2006/relationships/worksheet\" Target=\"worksheets/sheet1.xml\"/></Relationships>\n";
  int st = 0;
  if (sh.failed) {
    st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "ross_bearing.xlsx: out of memory");
  } else {
    const zip_member m[5] = {{"[Content_Types].xml", types, sizeof types - 1},
                             {"_rels/.rels", rels, sizeof rels - 1},
                             {"xl/workbook.xml", book, sizeof book - 1},
                             {"xl/_rels/workbook.xml.rels", book_rels, sizeof book_rels - 1},
                             {"xl/worksheets/sheet1.xml", sh.s, sh.n}};
    zip_archive(&z, m, 5);
    char path[4096];
    snprintf(path, sizeof path, "%s/ross_bearing.xlsx", dir);
    st = tpjb__sbuf_write(&z, path, ctx);
  }
  tpjb__sbuf_free(&sh);
  tpjb__sbuf_free(&z);
  return st;
}

/* DIR/coefficient_table.csv: the documented table for other rotor codes
 * (export.md): '#' lines stating case, axes, rotation and signs, then one
 * row per speed and whirl frequency, units in the column names. */
static int write_table(const char *dir, const tpjb_io_coeffs *d, tpjb_ctx *ctx) {
  export_row rows[4096];
  int n = export_rows(d, 0, rows, 4096, ctx);
  if (n < 0) return n;
  tpjb__mtext t;
  int st = tpjb__mtext_open(&t, ctx);
  if (st) return st;
  const int ccw = d->c->operating.direction > 0;
  fprintf(t.f,
          "# tpjb %s coefficient table: %s\n"
          "# axes: X horizontal, Y vertical up, Z along the shaft (right-handed); "
          "rotation %s: the journal spins %s\n"
          "# K = -dF/dq, C = -dF/dq': F the film force on the journal, q its "
          "displacement; Kxy: force along X per displacement along Y\n"
          "# reduced to the journal at the whirl frequency frequency_hz "
          "(pad degrees of freedom condensed)\n",
          tpjb_version(), d->c->name, ccw ? "ccw" : "cw",
          ccw ? "about +Z (from +X towards +Y)" : "about -Z (from +X towards -Y)");
  fprintf(t.f, "speed_rpm,speed_hz,frequency_hz,Kxx_N_per_m,Kxy_N_per_m,Kyx_N_per_m,"
               "Kyy_N_per_m,Cxx_Ns_per_m,Cxy_Ns_per_m,Cyx_Ns_per_m,Cyy_Ns_per_m\n");
  for (int i = 0; i < n; i++) {
    const tpjb_dyncoef_reduced *r = rows[i].r;
    const double v[11] = {60 * HZ(rows[i].speed), HZ(rows[i].speed), HZ(r->Omega),
                          r->K[0][0], r->K[0][1], r->K[1][0], r->K[1][1],
                          r->C[0][0], r->C[0][1], r->C[1][0], r->C[1][1]};
    for (int j = 0; j < 11; j++) csv_num(t.f, "%.12g", v[j], j > 0);
    fputc('\n', t.f);
  }
  return tpjb__mtext_write(&t, dir, "coefficient_table.csv", ctx);
}

int tpjb_io_write_coeffs_export(const char *dir, const tpjb_io_coeffs *d,
                                unsigned what, tpjb_ctx *ctx) {
  int st = tpjb__ensure_dir(dir, ctx);
  if (st == 0 && (what & TPJB_EXPORT_ROSS)) st = write_ross(dir, d, ctx);
  if (st == 0 && (what & TPJB_EXPORT_TABLE)) st = write_table(dir, d, ctx);
  return st;
}
