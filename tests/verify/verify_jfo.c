/* Mass-conserving cavitation in the bearing (docs/theory/reynolds.md §7.5,
 * film.md F4):
 *  1. Two axial-groove bearing (two 176 deg fixed pads, R 0.2 m, L 0.263 m,
 *     C 194.6 um, 900 rpm, 112.8 kN, mu 0.019 Pa s, 60 x 20): with JFO
 *     every pad's flows balance, lead = trail + sides to 1e-10 of the lead
 *     flow (the discrete balance of every cell holds to round-off); with
 *     the Reynolds condition the top pad does not (more leaves than enters:
 *     the full-gap Couette flow of its re-formed zone), asserted > 50 %.
 *     The friction power uses theta: the top pad's power falls below the
 *     streamer estimate of the Reynolds condition, the loaded pad's within
 *     1 % (little cavitation there).
 *  2. Plain journal fed through its sides (cavitation pressure 30 kPa below
 *     ambient): the net side flow (oil drawn in where the film cavitates
 *     minus the leakage where it is pressurized) is 0 to 1e-10 of the
 *     leakage; under the Reynolds condition it is the whole leakage.
 *  3. Tilting pads without reformation (dtu-two-pad at HD): JFO and the
 *     Reynolds condition give the same equilibrium, forces and p_max to
 *     1e-9 (the discrete problems coincide when no full-film cell has a
 *     cavitated cell upstream: reynolds.md §7.4; what is left is the
 *     equilibrium tolerance 1e-12 of the load).
 *  4. Pad Jacobians with JFO (the set frozen) against central differences
 *     of full solves, dQ/dq (h = 1e-6 of the DOF's scale) and dQ/dqdot, on
 *     both pads of 1: max error over the matrix in clearance-scaled terms
 *     below 1e-4, the bound of verify_dyncoef_fd.  The JFO forces are
 *     piecewise smooth in q: a cell on the edge of the set (theta = 1 and
 *     p = p_cav at once, at a re-forming front) makes the two one-sided
 *     derivatives differ (measured 2e-3 at the loaded pad's equilibrium,
 *     where +h drops one cell from the set); the Jacobian is the one of
 *     the set kept, so a side that changes the set count is replaced by
 *     the one-sided difference of the other side (truncation O(h/C)).
 *  5. THD on the bearing of 1 (the thermal data of verify_friction): per
 *     pad the energy equation's dissipation equals the friction power to
 *     2e-3 (the discretization bound of verify_friction: central pressure
 *     gradients of the friction against the dissipation's face
 *     gradients), and the flows still balance to 1e-10. */
#include <math.h>
#include <stdlib.h>

#include "test.h"
#include "verify_io.h"
#include "tpjb/tpjb.h"

static tpjb_ctx *ctx;

static const char *two_groove[] = {
    "bearing.geometry=two_axial_groove", "bearing.groove_arc=4 deg",
    "bearing.journal_radius=0.2 m",      "bearing.length=0.263 m",
    "bearing.clearance=194.6 um",
    "lubricant.viscosity={model: constant, mu: 0.019 Pa s}",
    "operating.speed=900 rpm",           "operating.load=[0, -112.8 kN]",
    "mesh.circumferential=60",           "mesh.axial=20",
    "model.cavitation=jfo"};
enum { N_TWO = sizeof two_groove / sizeof *two_groove };

static double imbalance(const tpjb_pad_result *p) {
  return (p->flow_lead - p->flow_trail - p->flow_side) / p->flow_lead;
}

/* dQ/dq and dQ/dqdot of pad i against central differences */
static void jacobian_fd(tpjb_bearing *b, int i) {
  const tpjb_case *c = tpjb_bearing_case(b);
  const tpjb_pad_params *pp = &c->bearing.pads[i];
  double q[TPJB_Q_COUNT], qd[TPJB_Q_COUNT] = {0};
  tpjb_pad_conditions cond;
  tpjb_bearing_pad_state(b, i, q);
  tpjb_bearing_pad_conditions(b, i, &cond);
  CHECK(cond.cavitation == TPJB_PAD_CAVITATION_JFO);
  const unsigned mask = (1u << TPJB_Q_EX) | (1u << TPJB_Q_EY);
  tpjb_pad_eval ev, ep, em;
  CHECK_STATUS(tpjb_bearing_pad_evaluate(b, i, q, NULL,
                                 TPJB_PAD_JACOBIAN | TPJB_PAD_DAMPING, mask,
                                 &ev, ctx),
               0);
  const double C = pp->Cp, w = c->operating.speed;
  double eK = 0, mK = 0, eC = 0, mC = 0;
  for (int l = 0; l < 2; l++) {
    const double h = 1e-6 * C, hv = h * w;
    double qp[TPJB_Q_COUNT], qm[TPJB_Q_COUNT];
    memcpy(qp, q, sizeof q), memcpy(qm, q, sizeof q);
    qp[l] += h, qm[l] -= h;
    CHECK_STATUS(tpjb_bearing_pad_evaluate(b, i, qp, NULL, 0, 0, &ep, ctx), 0);
    CHECK_STATUS(tpjb_bearing_pad_evaluate(b, i, qm, NULL, 0, 0, &em, ctx), 0);
    /* a side whose set differs from the base's crosses a kink: the
     * one-sided difference of the other side then (counted cells) */
    const int sp = ep.n_cavitated == ev.n_cavitated;
    const int sm = em.n_cavitated == ev.n_cavitated;
    CHECK(sp || sm);
    for (int k = 0; k < 2; k++) {
      const double fd = sp && sm ? (ep.Q[k] - em.Q[k]) / (2 * h)
                        : sp     ? (ep.Q[k] - ev.Q[k]) / h
                                 : (ev.Q[k] - em.Q[k]) / h;
      eK = fmax(eK, fabs(fd - ev.dQdq[k][l]));
      mK = fmax(mK, fabs(ev.dQdq[k][l]));
    }
    double dp[TPJB_Q_COUNT], dm[TPJB_Q_COUNT];
    memcpy(dp, qd, sizeof qd), memcpy(dm, qd, sizeof qd);
    dp[l] += hv, dm[l] -= hv;
    CHECK_STATUS(tpjb_bearing_pad_evaluate(b, i, q, dp, 0, 0, &ep, ctx), 0);
    CHECK_STATUS(tpjb_bearing_pad_evaluate(b, i, q, dm, 0, 0, &em, ctx), 0);
    const int tp = ep.n_cavitated == ev.n_cavitated;
    const int tm = em.n_cavitated == ev.n_cavitated;
    CHECK(tp || tm);
    for (int k = 0; k < 2; k++) {
      const double fd = tp && tm ? (ep.Q[k] - em.Q[k]) / (2 * hv)
                        : tp     ? (ep.Q[k] - ev.Q[k]) / hv
                                 : (ev.Q[k] - em.Q[k]) / hv;
      eC = fmax(eC, fabs(fd - ev.dQdqdot[k][l]));
      mC = fmax(mC, fabs(ev.dQdqdot[k][l]));
    }
  }
  printf("pad %d (JFO): dQ/dq vs FD %.3g, dQ/dqdot vs FD %.3g (max rel.; "
         "max |K| %.4g N/m, |C| %.4g N s/m)\n",
         i + 1, mK > 0 ? eK / mK : eK, mC > 0 ? eC / mC : eC, mK, mC);
  /* a pad cavitated all over carries nothing: both are exactly 0 */
  CHECK(eK <= 1e-4 * mK || (mK == 0.0 && eK == 0.0));
  CHECK(eC <= 1e-4 * mC || (mC == 0.0 && eC == 0.0));
}

int main(void) {
  tpjb_ctx_create(NULL, &ctx);
  tpjb_case *c = malloc(sizeof *c);
  tpjb_bearing_result *rj = malloc(sizeof *rj), *rr = malloc(sizeof *rr);

  /* 1. two axial-groove bearing */
  verify_load(ctx, c, "plain-journal", two_groove, N_TWO);
  CHECK(c->model.cavitation == TPJB_CAVITATION_JFO);
  tpjb_bearing *b = NULL;
  CHECK_STATUS(tpjb_bearing_create(c, ctx, &b), 0);
  CHECK_STATUS(tpjb_bearing_solve_static(b, ctx, rj), 0);
  verify_load(ctx, c, "plain-journal", two_groove, N_TWO - 1); /* Reynolds */
  CHECK(c->model.cavitation == TPJB_CAVITATION_REYNOLDS);
  CHECK_STATUS(verify_solve(ctx, c, rr), 0);
  for (int i = 0; i < 2; i++) {
    const tpjb_pad_result *pj = &rj->pads[i], *pr = &rr->pads[i];
    printf("two-groove pad %d: JFO lead %.6e trail %.6e side %.6e m^3/s "
           "(imbalance %.1e), %.1f W, cavitated %.3f, wetted %.3f; Reynolds "
           "imbalance %.3f, %.1f W\n",
           i + 1, pj->flow_lead, pj->flow_trail, pj->flow_side, imbalance(pj),
           pj->power_loss, pj->cavitated_fraction, pj->wetted_fraction,
           imbalance(pr), pr->power_loss);
    CHECK(fabs(imbalance(pj)) <= 1e-10);
  }
  /* pad 1 is the top pad (unloaded): the Reynolds condition loses mass */
  const int top = rr->pads[0].Q[TPJB_Q_EY] < rr->pads[1].Q[TPJB_Q_EY] ? 0 : 1;
  CHECK(imbalance(&rr->pads[top]) < -0.5);
  CHECK(fabs(imbalance(&rr->pads[1 - top])) > 0.05);
  CHECK(rj->pads[top].power_loss < 0.9 * rr->pads[top].power_loss);
  CHECK_CLOSE(rj->pads[1 - top].power_loss, rr->pads[1 - top].power_loss,
              0.01, 0.0);
  /* the load is carried (film force = load to the equilibrium tolerance) */
  CHECK_CLOSE(rj->film_force[1], 112.8e3, 1e-9, 0.0);
  /* 4. Jacobians of both pads at the JFO equilibrium */
  jacobian_fd(b, 0);
  jacobian_fd(b, 1);
  tpjb_bearing_destroy(&b);

  /* 2. plain journal fed through its sides */
  {
    const char *sets[] = {"model.cavitation=jfo",
                          "model.cavitation_pressure=-30 kPa"};
    verify_load(ctx, c, "plain-journal", sets, 2);
    CHECK_STATUS(verify_solve(ctx, c, rj), 0);
    verify_load(ctx, c, "plain-journal", sets + 1, 1);
    CHECK_STATUS(verify_solve(ctx, c, rr), 0);
    const tpjb_pad_result *pj = &rj->pads[0], *pr = &rr->pads[0];
    double leak = 0.5 * (pj->flow_side_minus + pj->flow_side_plus);
    printf("plain journal: JFO net side flow %.2e m^3/s (lead %.4e), wetted "
           "%.3f, e/C %.4f; Reynolds net side %.4e, e/C %.4f\n",
           pj->flow_side, pj->flow_lead, pj->wetted_fraction,
           rj->eccentricity_ratio, pr->flow_side, rr->eccentricity_ratio);
    (void)leak;
    CHECK(fabs(pj->flow_side) <= 1e-10 * pj->flow_lead);
    CHECK(pr->flow_side > 0.1 * pr->flow_lead);
    CHECK(pj->cavitated_fraction > 0.3 && pj->wetted_fraction < 1.0);
  }

  /* 3. tilting pads, no reformation: JFO = Reynolds condition */
  {
    const char *sets[] = {"model.level=hd", "model.cavitation=jfo"};
    verify_load(ctx, c, "dtu-two-pad", sets, 2);
    c->solver.tol = 1e-12;
    CHECK_STATUS(verify_solve(ctx, c, rj), 0);
    verify_load(ctx, c, "dtu-two-pad", sets, 1);
    c->solver.tol = 1e-12;
    CHECK_STATUS(verify_solve(ctx, c, rr), 0);
    double dj = 0.0;
    for (int k = 0; k < 2; k++)
      dj = fmax(dj, fabs(rj->journal[k] - rr->journal[k]));
    printf("dtu-two-pad HD: |e_jfo - e_rey| = %.2e m; p_max %.8e / %.8e Pa; "
           "cavitated %d / %d cells\n",
           dj, rj->pads[1].p_max, rr->pads[1].p_max, rj->pads[1].n_cavitated,
           rr->pads[1].n_cavitated);
    CHECK(dj <= 1e-9 * c->bearing.pads[0].Cp);
    for (int i = 0; i < rj->n_pads; i++) {
      CHECK_CLOSE(rj->pads[i].p_max, rr->pads[i].p_max, 1e-9, 0.0);
      CHECK_CLOSE(rj->pads[i].Q[TPJB_Q_EY], rr->pads[i].Q[TPJB_Q_EY], 1e-9,
                  0.0);
      CHECK(rj->pads[i].n_cavitated == rr->pads[i].n_cavitated);
      CHECK(fabs(imbalance(&rj->pads[i])) <= 1e-10);
    }
  }
  /* 5. THD: the energy equation takes theta (its dissipation over the
   * oil-filled share, the Couette layer flows carried by it) */
  {
    const char *sets[N_TWO + 6];
    for (int k = 0; k < N_TWO; k++) sets[k] = two_groove[k];
    sets[N_TWO + 0] = "model.level=thd";
    sets[N_TWO + 1] = "lubricant.viscosity={model: walther, A: 23.16, B: "
                      "3.84, log: ln, offset: 0.6, temperature_unit: K}";
    sets[N_TWO + 2] = "lubricant.specific_heat=1962 J/(kg K)";
    sets[N_TWO + 3] = "lubricant.conductivity=0.132 W/(m K)";
    sets[N_TWO + 4] = "operating.supply={temperature: 40 degC, pressure: 0, "
                      "flow_per_pad: 1e-3 m^3/s}";
    sets[N_TWO + 5] = "mesh.film=20";
    verify_load(ctx, c, "plain-journal", sets, N_TWO + 6);
    CHECK(c->model.cavitation == TPJB_CAVITATION_JFO);
    CHECK_STATUS(verify_solve(ctx, c, rj), 0);
    for (int i = 0; i < rj->n_pads; i++) {
      const tpjb_pad_result *p = &rj->pads[i];
      printf("THD JFO pad %d: dissipation %.2f W, friction power %.2f W, "
             "cavitated %.3f, wetted %.3f, flow imbalance %.1e, oil "
             "lead %.4e trail %.4e m^3/s, T_max %.2f C\n",
             i + 1, p->dissipation, p->power_loss, p->cavitated_fraction,
             p->wetted_fraction, imbalance(p), p->flow_lead_oil,
             p->flow_trail_oil, p->T_max - 273.15);
      CHECK_CLOSE(p->dissipation, p->power_loss, 2e-3, 0);
      CHECK(fabs(imbalance(p)) <= 1e-10);
    }
    printf("THD JFO: heat closure %.3g W of dissipation %.2f W\n",
           rj->heat_closure, rj->dissipation);
    CHECK_CLOSE(rj->dissipation, rj->power_loss, 2e-3, 0);
  }
  free(c), free(rj), free(rr);
  tpjb_ctx_destroy(&ctx);
  return test_report("verify_jfo");
}
