/* The groove mixing of the supply module (docs/theory/energy.md §6): for
 * every form, the mixed temperature is the flow-weighted mean of the two
 * streams (the groove's enthalpy balance at one specific heat,
 * (Q_hot + Q_fresh) T_in = Q_hot T_hot + Q_fresh T_s) to round-off; the
 * flows of each form from their definitions (all hot oil plus the given
 * fresh flow; the orifice law; the carry-over balance and its starved
 * branch); and bad input. */
#include <math.h>

#include "test.h"
#include "tpjb/supply.h"

/* (Q_hot T_hot + Q_fresh T_s) / (Q_hot + Q_fresh), the energy balance. */
static double balance(const tpjb_supply_mix *m, double Th, double Ts) {
  return (m->Q_hot * Th + m->Q_fresh * Ts) / (m->Q_hot + m->Q_fresh);
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  CHECK_STATUS(tpjb_ctx_create(NULL, &ctx), TPJB_SUCCESS);
  tpjb_supply_params p;
  tpjb_supply_mix m;
  const double rho = 860.0, Th = 351.7, Ts = 313.15;
  const double eps = 4.0 * 2.220446049250313e-16; /* a few round-offs */

  /* paper 001: all hot oil plus the given fresh flow */
  tpjb_supply_params_default(&p);
  p.flow_per_pad = 2.5e-5;
  CHECK_STATUS(tpjb_supply_groove_mix(&p, 4e-5, 7e-5, 0.0, rho, &m, ctx),
               TPJB_SUCCESS);
  CHECK_CLOSE(m.Q_hot, 4e-5, 0.0, 0.0);
  CHECK_CLOSE(m.Q_fresh, 2.5e-5, 0.0, 0.0);
  CHECK(!m.starved);
  CHECK_CLOSE(tpjb_supply_inlet_temperature(&m, Th, Ts), balance(&m, Th, Ts),
              eps, 0.0);
  /* a negative trailing flow (reverse flow at the edge) carries no oil */
  CHECK_STATUS(tpjb_supply_groove_mix(&p, -1e-6, 7e-5, 0.0, rho, &m, ctx),
               TPJB_SUCCESS);
  CHECK(m.Q_hot == 0.0 && m.weight == 0.0);
  CHECK_CLOSE(tpjb_supply_inlet_temperature(&m, Th, Ts), Ts, 0.0, 0.0);
  /* no flow at all: the supply temperature */
  p.flow_per_pad = 0.0;
  CHECK_STATUS(tpjb_supply_groove_mix(&p, 0.0, 0.0, 0.0, rho, &m, ctx),
               TPJB_SUCCESS);
  CHECK(m.weight == 0.0);

  /* paper 000: the orifice, Q = Cd (pi d^2/4) sqrt(2 dp/rho) */
  tpjb_supply_params_default(&p);
  p.form = TPJB_MIXING_PLANT;
  p.p_supply = 1.5e5;
  p.orifice_diameter = 3e-3;
  p.discharge_coefficient = 0.62;
  const double dp = 1.5e5 - 2e4;
  const double Qo = 0.62 * 0.25 * TPJB_PI * 9e-6 * sqrt(2.0 * dp / rho);
  CHECK_STATUS(tpjb_supply_groove_mix(&p, 3e-5, 5e-5, 2e4, rho, &m, ctx),
               TPJB_SUCCESS);
  CHECK_CLOSE(m.Q_fresh, Qo, 1e-15, 0.0);
  CHECK_CLOSE(tpjb_supply_inlet_temperature(&m, Th, Ts), balance(&m, Th, Ts),
              eps, 0.0);
  /* groove at or above the supply pressure: no fresh oil, all hot */
  CHECK_STATUS(tpjb_supply_groove_mix(&p, 3e-5, 5e-5, 2e5, rho, &m, ctx),
               TPJB_SUCCESS);
  CHECK(m.Q_fresh == 0.0 && m.weight == 1.0);

  /* the carry-over balance: lambda Q_hot + Q_fresh = Q_draw */
  tpjb_supply_params_default(&p);
  p.form = TPJB_MIXING_CARRY_OVER;
  p.carry_over = 0.8;
  CHECK_STATUS(tpjb_supply_groove_mix(&p, 5e-5, 9e-5, 0.0, rho, &m, ctx),
               TPJB_SUCCESS);
  CHECK_CLOSE(m.Q_hot, 4e-5, 1e-15, 0.0);
  CHECK_CLOSE(m.Q_hot + m.Q_fresh, 9e-5, 1e-15, 0.0);
  CHECK(!m.starved);
  CHECK_CLOSE(tpjb_supply_inlet_temperature(&m, Th, Ts), balance(&m, Th, Ts),
              eps, 0.0);
  /* the draw below the carried-over oil: starved, hot oil only */
  CHECK_STATUS(tpjb_supply_groove_mix(&p, 5e-5, 3e-5, 0.0, rho, &m, ctx),
               TPJB_SUCCESS);
  CHECK(m.starved && m.weight == 1.0 && m.Q_fresh == 0.0);
  CHECK_CLOSE(tpjb_supply_inlet_temperature(&m, Th, Ts), Th, 0.0, 0.0);

  /* the balance over a range of flows and forms, to round-off */
  int worst_ok = 1;
  for (int form = 0; form < 3; form++)
    for (int a = 1; a <= 20; a++)
      for (int b = 1; b <= 20; b++) {
        tpjb_supply_params_default(&p);
        p.form = (tpjb_mixing_form)form;
        p.flow_per_pad = 1e-6 * b;
        p.p_supply = 1e4 * b;
        p.orifice_diameter = 2e-3;
        if (tpjb_supply_groove_mix(&p, 3e-6 * a, 4e-6 * b, 0.0, rho, &m, ctx))
          worst_ok = 0;
        const double T = tpjb_supply_inlet_temperature(&m, Th, Ts);
        if (m.Q_hot + m.Q_fresh > 0 &&
            !(fabs(T - balance(&m, Th, Ts)) <= eps * Th))
          worst_ok = 0;
        if (!(T >= Ts - eps * Ts && T <= Th + eps * Th)) worst_ok = 0;
      }
  CHECK(worst_ok);

  /* bad input */
  CHECK_STATUS(tpjb_supply_groove_mix(NULL, 1.0, 1.0, 0.0, rho, &m, ctx),
               TPJB_ERR_INPUT);
  p.form = (tpjb_mixing_form)7;
  CHECK_STATUS(tpjb_supply_groove_mix(&p, 1.0, 1.0, 0.0, rho, &m, ctx),
               TPJB_ERR_INPUT);
  tpjb_ctx_destroy(&ctx);
  return test_report("test_supply");
}
