/* The film expansion's speed term (docs/theory/transient.md T17c). */
#ifndef TPJB_TRANSIENT_EXPANSION_SPEED_H
#define TPJB_TRANSIENT_EXPANSION_SPEED_H

#include "transient_impl.h"

/* Whether the expansions carry the speed term this run (tr->fm_ws: a speed
 * profile, no bearing with elastic pads), and the speed scale's floor. */
void tpjb__tr_ws_setup(tpjb_transient *tr);
/* B->dFdW after bearing b's exact solve with derivatives at the speed W
 * (zeros without the speed term). */
int tpjb__tr_ws_derivative(tpjb_transient *tr, int b, double W, tpjb_ctx *ctx);
/* The distance of the speed W from an expansion's speed Ws in the speed
 * scale s_W = max(|Ws|, floor); 0 without the speed term. */
double tpjb__tr_ws_distance(const tpjb_transient *tr, double W, double Ws);

#endif
