/* tpjb lubricant: parameters, validation, the object and the property
 * evaluations (overview.md §2; docs/theory/lubricant.md). */
#include <math.h>
#include <string.h>

#include "lubricant_impl.h"
#include "lubricant_kernels.h"

void tpjb_lubricant_params_default(tpjb_lubricant_params *p) {
  if (!p) return;
  memset(p, 0, sizeof *p);
  strcpy(p->name, "ISO VG 32");

  tpjb_viscosity_params *v = &p->viscosity;
  v->model = TPJB_VISCOSITY_CONSTANT;
  v->mu = 0.03;
  /* Walther preset to ASTM D341 (log10, offset 0.7 cSt, T in K), fitted to
   * a typical ISO VG 32 (32 cSt at 40 C, 5.4 cSt at 100 C). A and B hold
   * that fit, so switching walther_fit off keeps the same oil. */
  v->log_base = 10.0;
  v->offset = 0.7;
  v->temperature_scale = 1.0;
  v->walther_fit = 1;
  v->nu1 = 32e-6;
  v->T1 = 313.15;
  v->nu2 = 5.4e-6;
  v->T2 = 373.15;
  tpjb__viscosity_law_of(TPJB_VISCOSITY_WALTHER)->prepare(v);
  /* exponential and polynomial: 0.03 Pa s at 40 C, -3 %/K */
  v->mu0 = 0.03;
  v->T0 = 313.15;
  v->beta = 0.03;
  v->T_ref = 313.15;
  v->p_ref = 0.0;
  v->b_p1 = 0.0;
  v->b_t1 = -0.03 / 2.302585092994045684; /* same slope as beta */
  v->b_t2 = 0.0;
  v->barus = 0.0;

  tpjb_density_params *d = &p->density;
  d->model = TPJB_DENSITY_CONSTANT;
  d->rho = 860.0;
  d->rho0 = 860.0;
  d->T0 = 288.15;
  d->expansion = 6.4e-4;
  d->specific_volume.n = 1;
  d->specific_volume.c[0] = 1.0 / 860.0;
  d->specific_volume.T_ref = 288.15;

  p->specific_heat.n = 1;
  p->specific_heat.c[0] = 2000.0;
  p->specific_heat.T_ref = 313.15;
  p->conductivity.n = 1;
  p->conductivity.c[0] = 0.13;
  p->conductivity.T_ref = 313.15;
}

int tpjb_lubricant_check(const tpjb_lubricant_params *p, tpjb_ctx *ctx) {
  int st;
  if (!p)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "lubricant: parameters are NULL");
  if (!memchr(p->name, '\0', sizeof p->name))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "lubricant.name: must be at most %d characters",
                      (int)sizeof p->name - 1);

  const tpjb_viscosity_params *v = &p->viscosity;
  if ((st = tpjb_viscosity_check(v, ctx)) != TPJB_SUCCESS) return st;
  if (!(isfinite(v->barus) && v->barus >= 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "lubricant.viscosity.barus: must be non-negative and "
                      "finite (got %g 1/Pa)",
                      v->barus);

  const tpjb__density_law *dl = tpjb__density_law_of((int)p->density.model);
  if (!dl)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "lubricant.density.model: unknown model (got %d)",
                      (int)p->density.model);
  if ((st = dl->check(&p->density, ctx)) != TPJB_SUCCESS) return st;

  if ((st = tpjb__poly_check(&p->specific_heat, "lubricant.specific_heat",
                             "J/(kg K)", ctx)) != TPJB_SUCCESS)
    return st;
  if ((st = tpjb__poly_check(&p->conductivity, "lubricant.conductivity",
                             "W/(m K)", ctx)) != TPJB_SUCCESS)
    return st;
  return TPJB_SUCCESS;
}

int tpjb_lubricant_properties_at(const tpjb_lubricant_params *params,
                                 double T, double props[4], tpjb_ctx *ctx) {
  int st = tpjb_lubricant_check(params, ctx);
  if (st != TPJB_SUCCESS) return st;
  struct tpjb_lubricant l; /* on the stack: no allocation (case checks) */
  l.p = *params;
  l.ctx = ctx;
  l.visc = tpjb__viscosity_law_of((int)params->viscosity.model);
  l.dens = tpjb__density_law_of((int)params->density.model);
  if (l.visc->prepare) l.visc->prepare(&l.p.viscosity);
  l.ln_b = (params->viscosity.model == TPJB_VISCOSITY_WALTHER)
               ? log(params->viscosity.log_base)
               : 1.0;
  props[0] = tpjb_lubricant_viscosity(&l, T, 0.0, NULL, NULL);
  props[1] = tpjb_lubricant_density(&l, T, NULL);
  props[2] = tpjb_lubricant_specific_heat(&l, T, NULL);
  props[3] = tpjb_lubricant_conductivity(&l, T, NULL);
  return TPJB_SUCCESS;
}

int tpjb_lubricant_create(const tpjb_lubricant_params *params, tpjb_ctx *ctx,
                          tpjb_lubricant **out) {
  if (!out) return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "lubricant: out is NULL");
  *out = NULL;
  if (!ctx) return TPJB_ERR_INPUT;
  int st = tpjb_lubricant_check(params, ctx);
  if (st != TPJB_SUCCESS) return st;

  tpjb_lubricant *l = tpjb_malloc(ctx, sizeof *l);
  if (!l) return TPJB_ERR_NOMEM;
  l->p = *params;
  l->ctx = ctx;
  l->visc = tpjb__viscosity_law_of((int)params->viscosity.model);
  l->dens = tpjb__density_law_of((int)params->density.model);
  if (l->visc->prepare) l->visc->prepare(&l->p.viscosity);
  l->ln_b = (params->viscosity.model == TPJB_VISCOSITY_WALTHER)
                ? log(params->viscosity.log_base)
                : 1.0;
  *out = l;
  return TPJB_SUCCESS;
}

void tpjb_lubricant_destroy(tpjb_lubricant **l) {
  if (!l || !*l) return;
  tpjb_free((*l)->ctx, *l);
  *l = NULL;
}

const tpjb_lubricant_params *tpjb_lubricant_params_of(const tpjb_lubricant *l) {
  return l ? &l->p : NULL;
}

/* (L11) mu(T, p) = mu_law(T, p) exp(barus p):
 *       dmu/dT = mu_law,T f,  dmu/dp = mu_law,p f + mu_law f,p. */
double tpjb_lubricant_viscosity(const tpjb_lubricant *l, double T, double p,
                                double *dmu_dT, double *dmu_dp) {
  double dT, dp;
  double mu = l->visc->eval(l, T, p, &dT, &dp);
  double alpha = l->p.viscosity.barus;
  if (alpha != 0.0) {
    double df;
    double f = tpjb__k_barus(alpha, p, &df);
    dp = dp * f + mu * df;
    dT *= f;
    mu *= f;
  }
  if (dmu_dT) *dmu_dT = dT;
  if (dmu_dp) *dmu_dp = dp;
  return mu;
}

/* (L12) nu = mu(T, 0) / rho(T). */
double tpjb_lubricant_kinematic(const tpjb_lubricant *l, double T) {
  double mu = tpjb_lubricant_viscosity(l, T, 0.0, NULL, NULL);
  return mu / l->dens->eval(&l->p.density, T, NULL);
}

double tpjb_lubricant_density(const tpjb_lubricant *l, double T,
                              double *drho_dT) {
  return l->dens->eval(&l->p.density, T, drho_dT);
}

double tpjb_lubricant_specific_heat(const tpjb_lubricant *l, double T,
                                    double *dcp_dT) {
  const tpjb_poly *q = &l->p.specific_heat;
  return tpjb__k_poly(q->n, q->c, q->T_ref, T, dcp_dT);
}

double tpjb_lubricant_conductivity(const tpjb_lubricant *l, double T,
                                   double *dk_dT) {
  const tpjb_poly *q = &l->p.conductivity;
  return tpjb__k_poly(q->n, q->c, q->T_ref, T, dk_dT);
}
