/* tpjb supply: the oil supply of a bearing's grooves. docs/theory/energy.md
 * §6 (inlet mixing), thd.md §1.1.
 *
 * Today: the mixing at each groove of the hot oil carried over from the
 * upstream pad's trailing edge with fresh supply oil, as an affine law
 *   T_inlet = w T_hot + (1 - w) T_supply,   w = Q_hot / (Q_hot + Q_fresh)
 * (paper 001's inlet mixing: the flow-weighted mean of the two streams,
 * which is the enthalpy balance of the groove at one specific heat). The
 * forms differ in which flows meet (tpjb_mixing_form). Plain values in,
 * plain values out: the THD iteration of the bearing module calls it with
 * the flows of its last energy solves.
 *
 * Next: the lumped supply plant of paper 000 (supply line, plenum and
 * groove pressures and temperatures as states with their own balances)
 * belongs here, as a state vector the bearing system adds to its
 * degrees of freedom; the mixing below becomes its groove equation. */
#ifndef TPJB_SUPPLY_H
#define TPJB_SUPPLY_H

#include "tpjb/core.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Which flows meet at a groove (the YAML model.mixing.form):
 *   SUPPLY_FLOW  paper 001: all the hot oil of the upstream pad plus a
 *                given fresh flow per groove
 *   PLANT        paper 000: all the hot oil plus fresh oil through an
 *                orifice per groove, Q = Cd (pi d^2/4) sqrt(2 dp/rho),
 *                dp = p_supply - p_groove (none when dp <= 0)
 *   CARRY_OVER   a flow balance: the pad draws Q_draw, of which a share
 *                lambda of the hot oil (carry-over) and the rest fresh;
 *                when lambda Q_hot alone exceeds the draw, the pad is fed
 *                by hot oil only (starved of fresh oil) */
typedef enum {
  TPJB_MIXING_SUPPLY_FLOW = 0,
  TPJB_MIXING_PLANT,
  TPJB_MIXING_CARRY_OVER
} tpjb_mixing_form;

typedef struct {
  tpjb_mixing_form form;
  double flow_per_pad;          /* m^3/s, >= 0 (SUPPLY_FLOW) */
  double carry_over;            /* lambda, [0, 1] (CARRY_OVER) */
  double p_supply;              /* Pa gauge (PLANT) */
  double orifice_diameter;      /* m, >= 0 (PLANT) */
  double discharge_coefficient; /* Cd, > 0 (PLANT) */
} tpjb_supply_params;

/* SUPPLY_FLOW, no flow, lambda 0.8, no orifice, Cd 0.6 */
void tpjb_supply_params_default(tpjb_supply_params *p);

/* One groove's mixing. */
typedef struct {
  double Q_hot;    /* m^3/s of hot oil entering the pad (after carry-over) */
  double Q_fresh;  /* m^3/s of fresh oil entering the pad (>= 0) */
  double weight;   /* w = Q_hot / (Q_hot + Q_fresh), [0, 1]; 0 without
                      flow; 1 when starved */
  int starved;     /* CARRY_OVER: the draw is below the carried-over oil */
} tpjb_supply_mix;

/* The mixing at the groove ahead of a pad: Q_trail the upstream pad's
 * trailing-edge outflow (m^3/s; negative counts as 0), Q_draw what the pad
 * draws at its leading edge (m^3/s), p_groove the groove's pressure (Pa
 * gauge), rho the oil density (kg/m^3, > 0). TPJB_ERR_INPUT for NULL
 * arguments or a form out of range. */
int tpjb_supply_groove_mix(const tpjb_supply_params *p, double Q_trail,
                           double Q_draw, double p_groove, double rho,
                           tpjb_supply_mix *out, tpjb_ctx *ctx);

/* The mixed temperature w T_hot + (1 - w) T_supply (K). */
double tpjb_supply_inlet_temperature(const tpjb_supply_mix *m, double T_hot,
                                     double T_supply);

#ifdef __cplusplus
}
#endif
#endif
