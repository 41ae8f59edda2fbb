/* tpjb analysis: what the thermal transient's drivers share
 * (transient_thermal_common.h). */
#include "transient_thermal_common.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void tpjb__thermal_params_of(const tpjb_io_transient *t, tpjb_thermal_transient_params *p) {
  const tpjb_io_transient_thermal *th = &t->thermal;
  tpjb_thermal_transient_params_default(p);
  p->duration = t->duration;
  if (th->tol > 0) p->tol = th->tol;
  if (th->first_step > 0) p->dt_first = th->first_step;
  if (th->max_step > 0) p->dt_max = th->max_step;
}

double tpjb__thermal_journal_capacity(const tpjb_case *c, double length) {
  if (!isnan(c->operating.T_journal)) return 0.0; /* held: stores nothing */
  const tpjb_material *m = &c->tehd.journal;
  return m->rho * m->c * TPJB_PI * c->bearing.R * c->bearing.R *
         (length > 0.0 ? length : c->bearing.L);
}

void tpjb__thermal_final(tpjb_io_transient_state *f, double t, double speed,
                         const tpjb_bearing_result *r) {
  memset(f, 0, sizeof *f);
  f->t = t;
  f->speed = speed;
  f->journal[0] = r->journal[0];
  f->journal[1] = r->journal[1];
  f->eccentricity_ratio = r->eccentricity_ratio;
  f->attitude_angle = r->attitude_angle;
  f->force[0] = r->film_force[0];
  f->force[1] = r->film_force[1];
  f->h_min = r->h_min;
  f->p_max = r->p_max;
  f->n_pads = r->n_pads;
  for (int k = 0; k < r->n_pads; k++) {
    const tpjb_pad_result *p = &r->pads[k];
    f->pivot_angle[k] = p->theta_pivot;
    f->tilt[k] = p->q[TPJB_Q_TILT];
    f->pitch[k] = p->q[TPJB_Q_PITCH];
    f->pivot[k] = p->q[TPJB_Q_PIVOT];
    f->pad_force[k][0] = p->Q[TPJB_Q_EX];
    f->pad_force[k][1] = p->Q[TPJB_Q_EY];
    f->pad_h_min[k] = p->h_min;
    f->pad_p_max[k] = p->p_max;
  }
}

void tpjb__thermal_row(tpjb_io_transient_thermal_series *s, tpjb_io_transient_thermal_doc *d,
                       tpjb_io_transient_state *f, const tpjb_thermal_transient_sample *smp,
                       double speed, int tehd, double Ts) {
  const long k = s->n;
  const int np = s->n_pads;
  const tpjb_bearing_result *r = smp->res;
  s->time[k] = smp->t;
  s->dt[k] = smp->dt;
  s->speed_rpm[k] = speed * 30.0 / TPJB_PI;
  s->error[k] = smp->error;
  s->T_journal[k] = smp->T_journal;
  s->stored_pads[k] = smp->stored_pads;
  s->stored_journal[k] = smp->stored_journal;
  s->journal_loss[k] = smp->journal_loss;
  s->heat_sump[k] = smp->heat_sump;
  for (int p = 0; p < np; p++) {
    s->pad_T_max[k * np + p] = smp->pad_T_max[p];
    s->pad_T_body[k * np + p] = smp->pad_T_body[p];
    s->pad_stored[k * np + p] = smp->pad_stored[p];
    s->pad_T_sensor[k * np + p] = !tehd ? NAN : r ? r->pads[p].T_sensor : Ts;
  }
  s->n++;
  if (!r) { /* the cold start: no film solved yet */
    s->journal_x[k] = s->journal_y[k] = s->h_min[k] = s->p_max[k] = NAN;
    s->clearance_change[k] = 0.0;
    s->T_max[k] = Ts;
    s->dissipation[k] = s->heat_oil[k] = s->heat_pads[k] = s->heat_journal[k] = NAN;
    return;
  }
  s->journal_x[k] = r->journal[0];
  s->journal_y[k] = r->journal[1];
  s->h_min[k] = r->h_min;
  s->p_max[k] = r->p_max;
  s->clearance_change[k] = r->clearance_change;
  s->T_max[k] = r->T_max;
  s->dissipation[k] = r->dissipation;
  s->heat_oil[k] = r->heat_oil;
  s->heat_pads[k] = r->heat_pad;
  s->heat_journal[k] = r->heat_journal;
  const double b1 = fabs(r->dissipation - r->heat_oil - r->heat_pad - r->heat_journal -
                         r->heat_closure);
  const double b2 = tehd ? fabs(r->heat_pad - smp->heat_sump - smp->stored_pads) : 0.0;
  if (b1 > d->balance) d->balance = b1;
  if (b2 > d->balance) d->balance = b2;
  d->T_journal = smp->T_journal;
  d->T_max = r->T_max;
  d->h_min = r->h_min;
  d->clearance_change = r->clearance_change;
  d->dissipation = r->dissipation;
  d->heat_oil = r->heat_oil;
  d->heat_pads = r->heat_pad;
  d->heat_journal = r->heat_journal;
  d->heat_sump = smp->heat_sump;
  d->stored_pads = smp->stored_pads;
  d->stored_journal = smp->stored_journal;
  d->energy_pads = smp->energy_pads;
  d->energy_journal = smp->energy_journal;
  for (int p = 0; p < np; p++) {
    d->pad_T_max[p] = smp->pad_T_max[p];
    d->pad_T_body[p] = smp->pad_T_body[p];
    d->pad_T_sensor[p] = tehd ? r->pads[p].T_sensor : NAN;
  }
  tpjb__thermal_final(f, smp->t, speed, r);
}

void tpjb__thermal_doc_steps(tpjb_io_transient_thermal_doc *d,
                             const tpjb_thermal_transient_stats *ts, double tol,
                             const tpjb_io_transient_thermal_series *s) {
  d->steps = ts->steps;
  d->rejected = ts->rejected;
  d->static_iterations = ts->static_iterations;
  d->dt_min = ts->dt_min;
  d->dt_max = ts->dt_max_used;
  d->tol = tol;
  d->settle_time = 0.0;
  for (long k = s->n - 1; k >= 1; k--)
    if (fabs(s->T_max[k] - d->T_max) > 0.1) {
      d->settle_time = s->time[k + 1 < s->n ? k + 1 : k];
      break;
    }
}

unsigned long long tpjb__thermal_hash_section(unsigned long long h, const tpjb_io_transient *t) {
  const tpjb_io_transient_thermal *th = &t->thermal;
  char buf[512];
  int n = snprintf(buf, sizeof buf, "thermal %a %a %d %a %a %a %a %d %a %a %a %d %d",
                   t->duration, t->checkpoint_interval, th->checkpoint_given, th->tol,
                   th->first_step, th->max_step, th->journal_length, th->rotating.on,
                   th->rotating.unbalance, th->rotating.unbalance_phase,
                   th->rotating.revolutions, th->rotating.phases, th->rotating.cells);
  h = tpjb_io_hash(h, buf, (size_t)n);
  if (th->rotating.on) { /* a rotor case's loop: the bow fed back or not (§12) */
    n = snprintf(buf, sizeof buf, "morton_feedback %d", th->rotating.morton_feedback);
    h = tpjb_io_hash(h, buf, (size_t)n);
  }
  for (int k = 0; k < t->n_speed; k++) {
    n = snprintf(buf, sizeof buf, "%a %a", t->speed_t[k], t->speed[k]);
    h = tpjb_io_hash(h, buf, (size_t)n);
  }
  if (th->rotating.film_capacity || th->rotating.film_substeps) { /* given (§9) */
    n = snprintf(buf, sizeof buf, "film %d %d", th->rotating.film_capacity,
                 th->rotating.film_substeps);
    h = tpjb_io_hash(h, buf, (size_t)n);
  }
  if (th->sump.on) { /* the oil tank (§13; a run without one hashes as before) */
    const tpjb_io_transient_sump *sm = &th->sump;
    n = snprintf(buf, sizeof buf, "sump %a %a %a %a %a %a %a", sm->volume, sm->cooler_UA,
                 sm->coolant_temperature, sm->ambient_hA, sm->ambient_temperature,
                 sm->pump_power, sm->initial_temperature);
    h = tpjb_io_hash(h, buf, (size_t)n);
  }
  return h;
}

double tpjb__thermal_interval(const tpjb_io_transient *t) {
  return t->thermal.checkpoint_given ? t->checkpoint_interval
                                     : fmax(t->duration / 10.0, 300.0);
}
