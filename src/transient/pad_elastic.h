/* The pads' elastic deformation in the mechanical transient
 * (docs/theory/transient.md T18): per TEHD pad the modal coordinates q of
 * a pressure Ritz basis of its body (solid.h, tpjb_solid_pressure_basis)
 * as states after the plant's, y = [z; w; a; q], with the rows
 * q - Mp (p(x, v, q, q') - p_amb) = 0 (quasi-static, K_r = I; q' through the
 * face's squeeze), or with dynamic also u = q' as states after the q, y =
 * [z; w; a; q; u], the rows q' - u and Mq u' + Cq u + q - Mp (p(x, v, q, u)
 * - p_amb) (T18c), and the film thickness
 * w_frozen + Wm^T q - (g_c(W) - g_c(W_0)) (g_c the journal's centrifugal
 * growth). Every function is a no-op without pad elasticity. */
#ifndef TPJB_TRANSIENT_PAD_ELASTIC_H
#define TPJB_TRANSIENT_PAD_ELASTIC_H

#include "transient_impl.h"
#include "tpjb/solid.h"

/* the bearings' states: tr->ne and each B->pe (after the plants) */
int tpjb__tr_pe_create(tpjb_transient *tr, const tr_model *md, tpjb_ctx *ctx);
void tpjb__tr_pe_destroy(tpjb_transient *tr);
/* rows of the pe states in column col of J (ascending, after the
 * structure's and the plants' rows; rows NULL: count): the z and w
 * columns, the groove pressures' (a plant's: T18d) and the pe states' */
int tpjb__tr_pe_nnz(const tpjb_transient *tr);
int tpjb__tr_pe_rows(const tpjb_transient *tr, int col, sunindextype *rows);
/* IDA's flags (differential: the face's squeeze), start values and
 * tolerances of q (y + 2m + na) */
void tpjb__tr_pe_id(const tpjb_transient *tr, double *id);
void tpjb__tr_pe_start(const tpjb_transient *tr, double *q, double *atol);
/* the rates q' of the next evaluations: yp the whole y' (NULL: q' = 0) */
void tpjb__tr_pe_rates(tpjb_transient *tr, const double *yp);
/* one Newton step on the q of y for the rows with q' = 0, after an
 * evaluation of the bearings with derivatives at y with q' = 0 (the
 * exact dr/dq); dmax: the largest change in units of the q that moves a
 * face by the clearance (engine.c iterates it at the start: the faces in
 * equilibrium with the films at the initial x, v, so that IDACalcIC
 * starts from q' ~ 0; a stiff face, whose relaxation time c/k is far
 * below the step, defeats its line search otherwise) */
int tpjb__tr_pe_newton(tpjb_transient *tr, double *y, double *dmax,
                       tpjb_ctx *ctx);
/* does the next run start from states given by tpjb_transient_set_pad_start
 * (no Newton on them: IDACalcIC finds their rates)? */
int tpjb__tr_pe_given(const tpjb_transient *tr);
/* verification: every pad's modal rows with the static film's load held
 * (r = q - q_static: the pads' free vibration about their static shape as
 * in vacuum; the films still see the faces) */
void tpjb__tr_pe_vacuum(tpjb_transient *tr);
/* bearing b's basis, its dynamic form's Mq and Cq (nm x nm); returns nm
 * (0: no pad elasticity) */
int tpjb__tr_pe_basis(const tpjb_transient *tr, int b,
                      const tpjb_solid_pressure_basis **basis,
                      const double **Mq, const double **Cq);
/* the rates q' at a sample yv at t (tr->y: IDA's y'; else interpolated) */
void tpjb__tr_pe_sample(tpjb_transient *tr, double t, N_Vector yv);
/* bearing b's pads' added film thickness from y (the whole state) at W,
 * and its rate from the q' set by tpjb__tr_pe_rates */
void tpjb__tr_pe_apply(tpjb_transient *tr, int b, const double *y, double W);
/* the derivatives at bearing b's evaluation with derivatives just made */
int tpjb__tr_pe_derivs(tpjb_transient *tr, int b, tpjb_ctx *ctx);
/* the q rows of r after the bearings' evaluation */
void tpjb__tr_pe_residual(tpjb_transient *tr, const double *y, double *r);
/* the entries of J (Ax on the pattern) */
void tpjb__tr_pe_jacobian(tpjb_transient *tr, double cj, double *Ax);

#endif
