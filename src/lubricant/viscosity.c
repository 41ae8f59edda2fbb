/* tpjb viscosity laws (overview.md §2; docs/theory/lubricant.md §2).
 * One table entry per TPJB_VISCOSITY_LIST value. mu without the Barus
 * factor, which tpjb_lubricant_viscosity applies to every law. */
#include <math.h>
#include <string.h>

#include "lubricant_impl.h"
#include "lubricant_kernels.h"

/* The YAML names come from TPJB_VISCOSITY_LIST only: one string per enum value,
 * viscosity_name_<ENUM>, referenced by the table through NAME(). */
#define TPJB_X_NAME(e, name) static const char viscosity_name_##e[] = name;
TPJB_VISCOSITY_LIST(TPJB_X_NAME)
#undef TPJB_X_NAME
#define NAME(e) viscosity_name_##e

#define CST 1e6 /* cSt per m^2/s */

/* ---- constant ---------------------------------------------------------- */

static int constant_check(const tpjb_viscosity_params *v, tpjb_ctx *ctx) {
  if (!(isfinite(v->mu) && v->mu > 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "lubricant.viscosity.mu: must be positive and finite "
                      "(got %g Pa s)",
                      v->mu);
  return TPJB_SUCCESS;
}

static double constant_eval(const tpjb_lubricant *l, double T, double p,
                            double *dmu_dT, double *dmu_dp) {
  (void)T;
  (void)p;
  if (dmu_dT) *dmu_dT = 0.0;
  if (dmu_dp) *dmu_dp = 0.0;
  return l->p.viscosity.mu;
}

/* ---- walther (ASTM D341 and variants) ---------------------------------- */

static int walther_check(const tpjb_viscosity_params *v, tpjb_ctx *ctx) {
  if (!(isfinite(v->log_base) && v->log_base > 1.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "lubricant.viscosity.log: base must be finite and "
                      "greater than 1 (got %g)",
                      v->log_base);
  if (!(isfinite(v->offset) && v->offset >= 0.0 && v->offset < 1.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "lubricant.viscosity.offset: must be in [0, 1) cSt "
                      "(got %g cSt)",
                      v->offset);
  if (!(isfinite(v->temperature_scale) && v->temperature_scale > 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "lubricant.viscosity.temperature_unit: scale must be "
                      "positive and finite (got %g)",
                      v->temperature_scale);
  if (!v->walther_fit) {
    if (!isfinite(v->A))
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "lubricant.viscosity.A: must be finite (got %g)", v->A);
    if (!(isfinite(v->B) && v->B > 0.0))
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "lubricant.viscosity.B: must be positive and finite "
                        "(got %g)",
                        v->B);
    return TPJB_SUCCESS;
  }
  /* fit from (nu1, T1), (nu2, T2) */
  const char *nk[2] = {"nu1", "nu2"}, *tk[2] = {"T1", "T2"};
  double nu[2] = {v->nu1, v->nu2}, T[2] = {v->T1, v->T2};
  for (int i = 0; i < 2; i++) {
    if (!(isfinite(nu[i]) && nu[i] > 0.0))
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "lubricant.viscosity.%s: must be positive and finite "
                        "(got %g m^2/s)",
                        nk[i], nu[i]);
    if (!(nu[i] * CST + v->offset > 1.0))
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "lubricant.viscosity.%s: nu + offset must exceed "
                        "1 cSt for the Walther law (got %g m^2/s, offset "
                        "%g cSt)",
                        nk[i], nu[i], v->offset);
    if (!(isfinite(T[i]) && T[i] > 0.0))
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "lubricant.viscosity.%s: must be a positive absolute "
                        "temperature (got %g K)",
                        tk[i], T[i]);
  }
  if (!(v->T2 > v->T1))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "lubricant.viscosity.T2: must be larger than T1 "
                      "(T2 = %g K, T1 = %g K)",
                      v->T2, v->T1);
  if (!(v->nu2 < v->nu1))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "lubricant.viscosity.nu2: must be smaller than nu1 "
                      "(nu2 = %g m^2/s, nu1 = %g m^2/s)",
                      v->nu2, v->nu1);
  return TPJB_SUCCESS;
}

/* (L9) Two-point fit: Y_i = log_b log_b(nu_i + offset), X_i = log_b(s T_i),
 *      B = (Y1 - Y2) / (X2 - X1),  A = Y1 + B X1. */
static void walther_prepare(tpjb_viscosity_params *v) {
  if (!v->walther_fit) return;
  double ln_b = log(v->log_base), s = v->temperature_scale;
  double Y1 = tpjb__k_walther_y(v->nu1 * CST, v->offset, ln_b);
  double Y2 = tpjb__k_walther_y(v->nu2 * CST, v->offset, ln_b);
  double X1 = log(s * v->T1) / ln_b, X2 = log(s * v->T2) / ln_b;
  v->B = (Y1 - Y2) / (X2 - X1);
  v->A = Y1 + v->B * X1;
}

/* (L10) mu = rho(T) nu(T),  dmu/dT = rho' nu + rho nu'. */
static double walther_eval(const tpjb_lubricant *l, double T, double p,
                           double *dmu_dT, double *dmu_dp) {
  (void)p;
  const tpjb_viscosity_params *v = &l->p.viscosity;
  double dnu, drho;
  double nu = tpjb__k_walther_cst(v->A, v->B, v->offset, l->ln_b,
                                  v->temperature_scale, T, &dnu) /
              CST;
  double rho = l->dens->eval(&l->p.density, T, &drho);
  if (dmu_dT) *dmu_dT = drho * nu + rho * dnu / CST;
  if (dmu_dp) *dmu_dp = 0.0;
  return rho * nu;
}

/* ---- exponential (paper 000 eq. 6) ------------------------------------- */

static int exponential_check(const tpjb_viscosity_params *v, tpjb_ctx *ctx) {
  if (!(isfinite(v->mu0) && v->mu0 > 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "lubricant.viscosity.mu0: must be positive and finite "
                      "(got %g Pa s)",
                      v->mu0);
  if (!(isfinite(v->T0) && v->T0 > 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "lubricant.viscosity.T0: must be a positive absolute "
                      "temperature (got %g K)",
                      v->T0);
  if (!(isfinite(v->beta) && v->beta >= 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "lubricant.viscosity.beta: must be non-negative and "
                      "finite (got %g 1/K)",
                      v->beta);
  return TPJB_SUCCESS;
}

static double exponential_eval(const tpjb_lubricant *l, double T, double p,
                               double *dmu_dT, double *dmu_dp) {
  (void)p;
  const tpjb_viscosity_params *v = &l->p.viscosity;
  if (dmu_dp) *dmu_dp = 0.0;
  return tpjb__k_visc_exponential(v->mu0, v->beta, v->T0, T, dmu_dT);
}

/* ---- polynomial (paper 000 eq. 2) -------------------------------------- */

static int polynomial_check(const tpjb_viscosity_params *v, tpjb_ctx *ctx) {
  if (!(isfinite(v->mu0) && v->mu0 > 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "lubricant.viscosity.mu0: must be positive and finite "
                      "(got %g Pa s)",
                      v->mu0);
  if (!(isfinite(v->T_ref) && v->T_ref > 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "lubricant.viscosity.T_ref: must be a positive absolute "
                      "temperature (got %g K)",
                      v->T_ref);
  if (!isfinite(v->p_ref))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "lubricant.viscosity.p_ref: must be finite (got %g Pa)",
                      v->p_ref);
  if (!isfinite(v->b_p1))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "lubricant.viscosity.b_p1: must be finite (got %g 1/Pa)",
                      v->b_p1);
  if (!isfinite(v->b_t1))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "lubricant.viscosity.b_t1: must be finite (got %g 1/K)",
                      v->b_t1);
  if (!isfinite(v->b_t2))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "lubricant.viscosity.b_t2: must be finite "
                      "(got %g 1/K^2)",
                      v->b_t2);
  return TPJB_SUCCESS;
}

static double polynomial_eval(const tpjb_lubricant *l, double T, double p,
                              double *dmu_dT, double *dmu_dp) {
  const tpjb_viscosity_params *v = &l->p.viscosity;
  return tpjb__k_visc_polynomial(v->mu0, v->b_p1, v->b_t1, v->b_t2, v->T_ref,
                                 v->p_ref, T, p, dmu_dT, dmu_dp);
}

/* ---- the table (docs/dev/code.md rule 3) ----------------------------- */

static const tpjb__viscosity_law viscosity_laws[TPJB_VISCOSITY_COUNT] = {
    [TPJB_VISCOSITY_CONSTANT] = {NAME(TPJB_VISCOSITY_CONSTANT), constant_check,
                                 NULL, constant_eval},
    [TPJB_VISCOSITY_WALTHER] = {NAME(TPJB_VISCOSITY_WALTHER), walther_check,
                                walther_prepare, walther_eval},
    [TPJB_VISCOSITY_EXPONENTIAL] = {NAME(TPJB_VISCOSITY_EXPONENTIAL),
                                    exponential_check, NULL, exponential_eval},
    [TPJB_VISCOSITY_POLYNOMIAL] = {NAME(TPJB_VISCOSITY_POLYNOMIAL),
                                   polynomial_check, NULL, polynomial_eval},
};

const tpjb__viscosity_law *tpjb__viscosity_law_of(int model) {
  if (model < 0 || model >= TPJB_VISCOSITY_COUNT) return NULL;
  const tpjb__viscosity_law *law = &viscosity_laws[model];
  return law->eval ? law : NULL;
}

int tpjb_viscosity_check(const tpjb_viscosity_params *v, tpjb_ctx *ctx) {
  const tpjb__viscosity_law *law = tpjb__viscosity_law_of((int)v->model);
  if (!law)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "lubricant.viscosity.model: unknown model (got %d)",
                      (int)v->model);
  return law->check(v, ctx);
}

const char *tpjb_viscosity_model_name(tpjb_viscosity_model m) {
  const tpjb__viscosity_law *law = tpjb__viscosity_law_of((int)m);
  return law ? law->name : NULL;
}

int tpjb_viscosity_model_parse(const char *name) {
  if (!name) return -1;
  for (int i = 0; i < TPJB_VISCOSITY_COUNT; i++)
    if (tpjb__viscosity_law_of(i) && strcmp(name, viscosity_laws[i].name) == 0)
      return i;
  return -1;
}
