/* The film expansion's speed term (docs/theory/transient.md T17c): the
 * films' derivative of each bearing's generalized force in the journal
 * speed W at every exact solve with derivatives, so that an expansion
 * models the films along a speed profile,
 *
 *   E(x, v, t) = F* - L(t*) + L(t) + dF/dx (x - x*) + dF/dv (v - v*)
 *                + dF/dW (W(t) - W*),
 *
 * and the distance from the expansion point gets |W - W*| / s_W. */
#include <math.h>
#include <string.h>

#include "expansion_speed.h"

/* the speed scale's floor as a fraction of the profile's largest speed:
 * s_W = |W*| measures the speed's change relative to the expansion's, the
 * scale on which the films' force changes (F is linear in W at a fixed
 * state and active set, its derivatives in x proportional to W); the
 * floor keeps the distance finite near rest */
#define WS_FLOOR_FRACTION 1e-2

void tpjb__tr_ws_setup(tpjb_transient *tr) {
  tr->fm_ws = tr->fm && tr->p.n_speed > 0;
  for (int b = 0; b < tr->nb; b++)
    if (tr->b[b].pe) tr->fm_ws = 0; /* the deformation follows W^2 (T18) */
  double wmax = 0.0;
  for (int k = 0; k < tr->p.n_speed; k++) wmax = fmax(wmax, fabs(tr->p.speed_w[k]));
  tr->fm_ws_floor = WS_FLOOR_FRACTION * wmax;
}

int tpjb__tr_ws_derivative(tpjb_transient *tr, int b, double W, tpjb_ctx *ctx) {
  tr_bearing *B = &tr->b[b];
  memset(B->dFdW, 0, sizeof B->dFdW);
  if (B->pm) { /* the samples' part (T17 "Samples"): 0 without the term */
    memset(B->sQW, 0, sizeof B->sQW);
    for (int i = 0; i < tpjb_system_n_pads(B->S); i++)
      memset(B->sdpW[i], 0, sizeof(double) * (size_t)B->pf_nc[i]);
  }
  if (!tr->fm_ws) return TPJB_SUCCESS;
  /* a turbulent film at rest has no speed derivative of its flow factors
   * (Re = 0): the term stays 0 there, the distance renews the expansion */
  if (W == 0.0 && tpjb_turbulence_active(&B->cond.turbulence)) return TPJB_SUCCESS;
  return tpjb_system_speed_derivative(B->S, &B->map, B->dFdW, B->pm ? B->sQW : NULL,
                                      B->pm ? B->sdpW : NULL, ctx);
}

double tpjb__tr_ws_distance(const tpjb_transient *tr, double W, double Ws) {
  if (!tr->fm_ws) return 0.0;
  const double s = fmax(fabs(Ws), tr->fm_ws_floor);
  return s > 0.0 ? fabs(W - Ws) / s : 0.0;
}
