/* tpjb pad: one pad's film (thickness + Reynolds) evaluated at a state of
 * the journal and the pad, with the generalized forces and their exact
 * derivatives.  overview.md §1, §3, §6.
 *
 * This is the kernel that the static equilibrium, the dynamic coefficients
 * and the transient call: all state is explicit (q, qdot in, results out),
 * the pad only keeps its grid, its factorization and the last cavitated
 * set (a warm start). No allocation in tpjb_pad_evaluate. */
#ifndef TPJB_PAD_H
#define TPJB_PAD_H

#include "tpjb/core.h"
#include "tpjb/energy.h"
#include "tpjb/film.h"
#include "tpjb/pivot.h"
#include "tpjb/reynolds.h"
#include "tpjb/turbulence.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One pad. Angles in rad, lengths in m. */
typedef struct {
  double arc;           /* beta, (0, 2 pi] */
  double theta_lead;    /* leading edge angle, from +X ccw (for cw rotation
                           the leading edge is the pad's larger angle) */
  double offset;        /* pivot position as a fraction of the arc from the
                           leading edge, [0, 1]; fixed pads: lobe centre */
  double Cp;            /* machined clearance C_p (fixed: radial clearance) */
  double preload;       /* m = 1 - C_b/C_p, [0, 1) */
  double theta_preload; /* direction of the preload offset; NAN = pivot angle */
  double thickness;     /* t_p */
  double mass;          /* kg; 0 = from geometry and density */
  double density;       /* pad material, kg/m^3 (for mass from geometry) */
  double J_tilt;        /* kg m^2 about the pivot (tilt); 0 = from geometry */
  double J_pitch;       /* kg m^2 about the pivot's tangential axis; 0 = from
                           geometry (dynamic coefficients, transients) */
  tpjb_pivot_params pivot;
  int tilt_free;        /* 1 tilting pad, 0 locked */
  int pitch_free;       /* 1 when the pitch is a degree of freedom */
  double p_lead, p_trail; /* groove pressures at the edges, Pa gauge */
  double jfo_dt_min;    /* s, JFO fill-fraction history (tpjb_pad_commit):
                           an evaluation less than this after the last
                           commit is quasi-static; default 1e-12 s, <= 0:
                           only t == t_old (docs/theory/reynolds.md §7.9) */
} tpjb_pad_params;

void tpjb_pad_params_default(tpjb_pad_params *p);

/* Film conditions of an evaluation. */
typedef struct {
  double omega;      /* journal speed, rad/s (surface speed U = omega R) */
  double mu;         /* Pa s, uniform viscosity (HD) */
  double rho;        /* kg/m^3 */
  double p_side;     /* Pa at z = +-L/2 */
  double p_cav;      /* Pa */
  int cavitation;    /* TPJB_PAD_CAVITATION_*: 0 the Reynolds condition
                        (tpjb_reynolds_solve), 1 mass-conserving JFO
                        (tpjb_reynolds_jfo_solve, reynolds.md §7) */
  tpjb_turbulence turbulence; /* film turbulence (turbulence.h; zeroed:
                                 laminar), docs/theory/turbulence.md */
} tpjb_pad_conditions;

enum { TPJB_PAD_CAVITATION_REYNOLDS = 0, TPJB_PAD_CAVITATION_JFO = 1 };

/* What to compute besides the forces. */
enum {
  TPJB_PAD_JACOBIAN = 1,   /* dQ/dq for the mask's degrees of freedom */
  TPJB_PAD_DAMPING = 2     /* dQ/dqdot for the mask's degrees of freedom */
};

typedef struct {
  double Q[TPJB_Q_COUNT];                 /* int p dh/dq_k dA */
  double dQdq[TPJB_Q_COUNT][TPJB_Q_COUNT];    /* [k][l] = dQ_k/dq_l */
  double dQdqdot[TPJB_Q_COUNT][TPJB_Q_COUNT]; /* [k][l] = dQ_k/dqdot_l */
  double h_min, h_min_theta, h_min_z;
  double p_max, p_max_theta, p_max_z;
  double friction_force, power_loss;      /* N, W, over the wetted film */
  double cavitated_fraction; /* cavitated cells / all cells */
  double wetted_fraction;    /* mean fill fraction over the pad (1: full) */
  double fill_min;           /* least fill fraction of a cavitated cell
                                (1 without cavitation) */
  int reforms;               /* JFO: cells where the cavitated film re-forms
                                inside the pad (tpjb_film_reforms,
                                reynolds.md §7.1); 0 under the Reynolds
                                condition */
  double flow_lead, flow_trail, flow_side; /* m^3/s */
  double flow_side_minus, flow_side_plus;   /* m^3/s out at z = -L/2, +L/2 */
  int n_cavitated;
  double re_max;             /* largest film Reynolds number rho U h / mu
                                over the x-faces (turbulence.md (U1)) */
  double re_transitional;    /* share of the x-faces with Re above the
                                transition band's lower end (0: laminar) */
  double film_content;       /* kg, sum of theta rho h dA over the pad (both
                                halves): the oil in the gap (JFO: theta the
                                solved fill fraction; else the fill above) */
  double jfo_dt;             /* s, step of the fill-fraction history used by
                                this evaluation (implicit Euler, reynolds.md
                                §7.9); 0: quasi-static (no history, t within
                                jfo_dt_min of the last commit, Reynolds
                                condition) */
} tpjb_pad_eval;

typedef struct tpjb_pad tpjb_pad;

/* Build the pad for a journal of radius R and length L turning in
 * `direction` (+1 ccw, -1 cw), on nx x nz cells. periodic: full 360 deg. */
int tpjb_pad_create(const tpjb_pad_params *pp, double R, double L,
                    int direction, int periodic, int nx, int nz,
                    tpjb_ctx *ctx, tpjb_pad **out);
/* The same on the half z >= 0 of a case symmetric about the mid-plane
 * (aligned journal, no pitch): nz cells over L/2, z = 0 a symmetry plane;
 * forces, flows and losses are those of the whole pad, the odd moments
 * (Q_AX, Q_AY, Q_PITCH) are 0. Only for state and rates with zero slopes
 * and pitch. */
int tpjb_pad_create_half(const tpjb_pad_params *pp, double R, double L,
                         int direction, int periodic, int nx, int nz,
                         int half, tpjb_ctx *ctx, tpjb_pad **out);
void tpjb_pad_destroy(tpjb_pad **p);

const tpjb_pad_params *tpjb_pad_params_of(const tpjb_pad *p);
/* The groove pressures at the pad's edges (Pa gauge): the supply plant's
 * coupling sets them between solves (docs/theory/supply.md). */
void tpjb_pad_set_edge_pressures(tpjb_pad *p, double p_lead, double p_trail);
/* model.cavitation jfo: the fill fraction of the oil entering at the
 * leading edge (tpjb_reynolds_jfo_params.theta_lead), [0, 1] (else 1);
 * 1 at create (a flooded inlet); a starved feed sets it (feed.h). The
 * Reynolds condition ignores it. */
void tpjb_pad_set_inlet_fill(tpjb_pad *p, double theta_lead);
double tpjb_pad_inlet_fill(const tpjb_pad *p);
/* model.cavitation jfo: a starved inlet of a given flow, as the thickness
 * h_in (m) of the oil film it carries in: each row of the leading edge
 * takes the Couette flux cx h_in / h_lead (tpjb_reynolds_jfo_params
 * .lead_flux), whatever the gap there, at most a full gap's; it replaces
 * the inlet fill, and does not change with the pad's state within a
 * mechanical solve (feed.md §5). 0 (at create): off. */
void tpjb_pad_set_inlet_film(tpjb_pad *p, double h_in);
double tpjb_pad_inlet_film(const tpjb_pad *p);
const tpjb_film *tpjb_pad_film(const tpjb_pad *p);

/* Evaluate at state q with rates qdot (NULL = at rest). `mask` is a bit
 * set (1 << k) of the degrees of freedom whose derivatives are wanted.
 * Returns TPJB_ERR_NO_SOLUTION when h <= 0 somewhere (the message gives
 * h_min and where), or the Reynolds solver's error. */
int tpjb_pad_evaluate(tpjb_pad *p, const double *q, const double *qdot,
                      const tpjb_pad_conditions *cond, unsigned what,
                      unsigned mask, tpjb_pad_eval *out, tpjb_ctx *ctx);

/* The least film thickness over the cells at the film state q (m), where
 * tpjb_pad_evaluate's h_min is taken (the same thickness: h = h0 + G q
 * plus the pad's added thickness of tpjb_pad_set_deformation), and its
 * position theta (rad), z (m) (either may be NULL), without a Reynolds
 * solve; work: tpjb_pad_n_cells values. */
void tpjb_pad_least_thickness(const tpjb_pad *p, const double *q, double *work,
                              double *h_min, double *theta, double *z);
/* The cells of the pad's grid (the length of its cell fields). */
int tpjb_pad_n_cells(const tpjb_pad *p);
/* Borrowed fields of the last evaluation (cells): p (Pa), h (m). */
const double *tpjb_pad_pressure(const tpjb_pad *p);
/* Fill fraction of each cell (nx nz) at the last evaluation: 1 in the full
 * film, the streamers' share in cavitated cells (film.h). Borrowed. */
const double *tpjb_pad_fill_fraction(const tpjb_pad *p);
const double *tpjb_pad_thickness(const tpjb_pad *p);
const tpjb_reynolds_stats *tpjb_pad_reynolds_stats(const tpjb_pad *p);
/* Forget the cavitated set. */
void tpjb_pad_reset(tpjb_pad *p);
/* The tolerances of the pad's Reynolds solver (tpjb_reynolds_set_params:
 * TPJB_ERR_INPUT naming the field and nothing changed when out of range),
 * and those in use. */
int tpjb_pad_set_reynolds_params(tpjb_pad *p, const tpjb_reynolds_params *rp,
                                 tpjb_ctx *ctx);
const tpjb_reynolds_params *tpjb_pad_reynolds_params(const tpjb_pad *p);

/* Film properties varying over the pad and across the film (THD,
 * energy.h; borrowed, on this pad's grid, read at each evaluation):
 * kx = rho a2 h^3, cx = rho U b h, kz = rho a2 h^3, s = rho dh/dt, journal
 * shear U/(h i0) + h b dp/dx. NULL: the uniform mu and rho of the
 * evaluation's conditions (HD). */
void tpjb_pad_set_props(tpjb_pad *p, const tpjb_energy_props *props);
/* An added film thickness w (m, nx nz cells; copied, interpolated to the
 * faces): the pad's elastic and thermal deformation minus the journal's
 * growth (TEHD, overview.md §1: + w_pad - w_journal). NULL: none. Fixed
 * during evaluations: it does not depend on q. */
void tpjb_pad_set_deformation(tpjb_pad *p, const double *w);
/* The added thickness's rate dw/dt (m/s, nx nz cells; borrowed, read at
 * every evaluation until set again; NULL: none): its squeeze rho dw/dt
 * joins that of the rates qdot (transient.md T18). */
void tpjb_pad_set_deformation_rate(tpjb_pad *p, const double *wdot);
/* The flow of the last evaluation for the energy equation (views valid
 * until the next evaluation). */
void tpjb_pad_flow(tpjb_pad *p, tpjb_energy_flow *flow);
/* Couette coefficient cx = rho U (h - F1/F0) of the last evaluation on
 * the x-faces ((nx+1) nz, kg/(m s); reynolds.h), borrowed. */
const double *tpjb_pad_couette(const tpjb_pad *p);
/* Cavitation flags (1 = p held at p_cav) and pins (1 = held by
 * tpjb_pad_pin_cavitated or tpjb_pad_freeze_cavitation) of the cells
 * (nx nz) after the last evaluation, borrowed (reynolds.h). */
const unsigned char *tpjb_pad_cavitated(const tpjb_pad *p);
const unsigned char *tpjb_pad_pinned(const tpjb_pad *p);
/* A hint for the next evaluation only: the cells with p_pred < p_cav
 * (Pa, nx nz; e.g. a coarser grid's cavitated set) join the starting
 * cavitated set (tpjb_reynolds_predict). */
void tpjb_pad_predict_pressure(tpjb_pad *p, const double *p_pred,
                               double p_cav);
/* Outer iterations (THD, TEHD; docs/theory/reynolds.md §3.8, thd.md
 * §1.2-1.3): hold cell c cavitated in every later evaluation; hold the
 * whole set of the last evaluation (frozen); release every pin. */
int tpjb_pad_pin_cavitated(tpjb_pad *p, int cell, tpjb_ctx *ctx);
int tpjb_pad_freeze_cavitation(tpjb_pad *p, tpjb_ctx *ctx);
void tpjb_pad_unpin_all(tpjb_pad *p);

/* ---- Fill-fraction history of a transient (JFO; reynolds.md §7.9) -----
 * Under model.cavitation jfo the oil content theta rho h of each cell
 * changes in time. The pad keeps the fill fraction theta_old and rho h_old
 * of the cells at the last accepted time t_old (tpjb_pad_commit); an
 * evaluation at time t (tpjb_pad_set_time) with dt = t - t_old >
 * jfo_dt_min discretizes
 *   d(theta rho h)/dt = theta d(rho h)/dt + rho h dtheta/dt
 *     ~ theta s + (rho h)_old (theta - theta_old) / dt     (implicit Euler)
 * with s = d(rho h)/dt from the rates qdot (the squeeze term of every
 * evaluation), i.e. the Reynolds solver's sources s_theta = (rho h)_old/dt,
 * s_const = -(rho h)_old theta_old/dt (reynolds.h). Without a history, or
 * at dt <= jfo_dt_min, the evaluation is the quasi-static one (statics and
 * dynamic coefficients: dtheta/dt = 0). The Jacobians dQ/dq, dQ/dqdot are
 * exact for the discretized problem (the theta columns carry the added
 * diagonal). Theta is first order in time and outside an integrator's
 * error control: a transient commits after every accepted step and
 * nothing after a rejected one. Reynolds-condition pads keep no history
 * (commit is a no-op). */

/* The time t (s) of the next evaluation only (like a prediction, it serves
 * one evaluation); an evaluation without it is quasi-static. */
void tpjb_pad_set_time(tpjb_pad *p, double t);
/* The fill fraction and rho h of the last evaluation become the history at
 * time t (s). TPJB_ERR_INPUT when the last evaluation failed or none was
 * made; a no-op (history dropped) when it used the Reynolds condition. */
int tpjb_pad_commit(tpjb_pad *p, double t, tpjb_ctx *ctx);
/* t_old of the history, s; NAN without one. */
double tpjb_pad_commit_time(const tpjb_pad *p);
/* Drop the history: later evaluations are quasi-static. */
void tpjb_pad_forget(tpjb_pad *p);
/* The history for a checkpoint: returns 1 and sets t_old (s), theta_old
 * and rho_h_old (nx nz cells, kg/m^2; borrowed, valid until the next
 * commit or set), or returns 0 without one (outputs untouched; any may be
 * NULL). */
int tpjb_pad_history(const tpjb_pad *p, double *t_old,
                     const double **theta_old, const double **rho_h_old);
/* Restore a history (copied): theta_old in [0, 1], rho_h_old > 0 and
 * finite on every cell, else TPJB_ERR_INPUT and nothing changed. */
int tpjb_pad_set_history(tpjb_pad *p, double t_old, const double *theta_old,
                         const double *rho_h_old, tpjb_ctx *ctx);

/* Before the next evaluation at q_jac + dq (q_jac: the state of the last
 * evaluation with TPJB_PAD_JACOBIAN), predict its cavitated set from the
 * linearized pressure p + (dp/dq) dq. No effect without a Jacobian. */
void tpjb_pad_predict(tpjb_pad *p, const double *dq);

/* ---- Sensitivities to an added film thickness (transient.md T18) ------
 * With the cavitated set of the last evaluation frozen (it must have
 * succeeded, under the Reynolds condition), the pressure's response dp
 * (nx nz cells, Pa) to a change dw of the added film thickness (m per
 * cell, the faces interpolated as tpjb_pad_set_deformation does) and to an
 * added thickness rate dwdot (m/s per cell, the squeeze term); either may
 * be NULL. dQ (may be NULL): the generalized forces' response
 * int dp dh/dq_k dA. One Reynolds sensitivity solve, no allocation. */
int tpjb_pad_film_sensitivity(tpjb_pad *p, const tpjb_pad_conditions *cond,
                              const double *dw, const double *dwdot,
                              double *dp, double dQ[TPJB_Q_COUNT],
                              tpjb_ctx *ctx);
/* The speed sensitivity of the last evaluation (transient.md T17c): with
 * its cavitated set and film properties (viscosity, density, the THD
 * fields) frozen, the pressure's response dp (nx nz cells, Pa per rad/s;
 * may be NULL) and the generalized forces' dQ/domega (may be NULL) to the
 * journal speed cond->omega (the conditions of that evaluation): the
 * Couette term rho U b h and, on turbulent faces, the flow factors' Re.
 * The last evaluation must have succeeded under the Reynolds condition
 * (TPJB_ERR_INPUT otherwise, and for a turbulent film at omega = 0). One
 * Reynolds sensitivity solve, no allocation. */
int tpjb_pad_speed_sensitivity(tpjb_pad *p, const tpjb_pad_conditions *cond,
                               double *dp, double dQ[TPJB_Q_COUNT],
                               tpjb_ctx *ctx);
/* dp/dq_l (cells, Pa per unit of q_l) of the last evaluation with
 * TPJB_PAD_JACOBIAN for a degree of freedom l of its mask (borrowed, valid
 * until the next evaluation); NULL otherwise. */
const double *tpjb_pad_pressure_sensitivity(const tpjb_pad *p, int l);
/* dp/dqdot_l (cells, Pa per unit of qdot_l) of the last evaluation with
 * TPJB_PAD_DAMPING for l of its mask (borrowed, valid until the next
 * evaluation); NULL otherwise. */
const double *tpjb_pad_pressure_rate_sensitivity(const tpjb_pad *p, int l);

/* The density (kg/m^3) the evaluations turn the film's mass flows into
 * the volumetric flow_lead, flow_trail, flow_side with: the mean of the
 * film properties' cell densities (THD, TEHD); 0 without properties (HD:
 * the conditions' rho). */
double tpjb_pad_flow_density(const tpjb_pad *p);

/* ---- The edge pressures' sensitivities, the flows' response ----------
 * (docs/theory/supply.md §6) With the cavitated set of the last
 * evaluation frozen (successful, Reynolds condition): the pressure's
 * response dp (cells, Pa) to changes d_lead, d_trail of the edge
 * pressures (tpjb_pad_set_edge_pressures) and the generalized forces'
 * response dQ (may be NULL); one Reynolds sensitivity solve. */
int tpjb_pad_edge_sensitivity(tpjb_pad *p, double d_lead, double d_trail,
                              double *dp, double dQ[TPJB_Q_COUNT],
                              tpjb_ctx *ctx);
/* The first-order change of the last evaluation's flows dflow = (d
 * flow_lead, d flow_trail, d flow_side), m^3/s, under a change of the film
 * thickness (the basis of degree of freedom l when l >= 0, else the added
 * thickness dw per cell, else none), the pressure's response dp to it
 * (cells; NULL: none) and the edge pressures' changes d_lead, d_trail. The
 * rates change no coefficient of the flows: their dp (from
 * tpjb_pad_pressure_rate_sensitivity or a dwdot sensitivity) with l < 0
 * and dw NULL. Exact for the discretized film; no solve, no allocation. */
int tpjb_pad_flow_response(tpjb_pad *p, const tpjb_pad_conditions *cond, int l,
                           const double *dw, const double *dp, double d_lead,
                           double d_trail, double dflow[3], tpjb_ctx *ctx);

#ifdef __cplusplus
}
#endif
#endif
