/* tpjb transient: the engine shared by the rigid journal (rigid.c) and the
 * rotor on its bearings (rotor_model.c, reduction.c): a linear structure
 * of ns coordinates with M, C, G, K on nb bearing systems, integrated by
 * IDA with a sparse Jacobian and KLU (engine.c). docs/theory/transient.md
 * T1-T12. */
#ifndef TPJB_TRANSIENT_IMPL_H
#define TPJB_TRANSIENT_IMPL_H

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include "tpjb/transient.h"

#define TR_MAX_BEARINGS TPJB_ROTOR_MAX_SUPPORTS
#define TR_MAX_UNBALANCE TPJB_ROTOR_MAX_UNBALANCE
#define TR_MAX_LOCAL (4 + 3 * TPJB_MAX_PADS)
#define TR_CHAIN 6 /* models blended at once by the film expansion (T17) */

/* One pad's part of a film expansion for the output samples (T17
 * "Samples"): its film state and rates at the model's exact solve, its
 * generalized forces there and their derivatives in q, q' and the speed */
typedef struct {
  double q[TPJB_Q_COUNT], qd[TPJB_Q_COUNT], Q[TPJB_Q_COUNT], QW[TPJB_Q_COUNT];
  double dQdq[TPJB_Q_COUNT][TPJB_Q_COUNT], dQdv[TPJB_Q_COUNT][TPJB_Q_COUNT];
} tr_pad_model;

/* One bearing system on the structure (T5): its map (journal X, Y first,
 * then the pads' coordinates), the structure coordinates its journal X, Y
 * are measured by (journal minus pedestal) and the z indices of its pads'
 * coordinates. */
typedef struct {
  tpjb_system *S;            /* borrowed */
  tpjb_system_map map;       /* n = 2 + pad coordinates */
  int jz[2], pz[2];          /* z of journal X, Y; pedestal X, Y (-1) */
  int pad0;                  /* z of the first pad coordinate */
  int nl, loc[TR_MAX_LOCAL]; /* the z indices the bearing couples */
  /* system coordinate i = sum_k cc[i][k] z[loc[ca[i][k]]] (k < nc[i]) */
  int nc[TPJB_SYSTEM_MAX_DOFS], ca[TPJB_SYSTEM_MAX_DOFS][2];
  double cc[TPJB_SYSTEM_MAX_DOFS][2];
  int *pos;                  /* nl x nl: pattern index of (loc a, loc b) */
  double *F, *dFdx, *dFdv;   /* n, n x n, n x n (column-major) */
  double xs[TPJB_SYSTEM_MAX_DOFS], vs[TPJB_SYSTEM_MAX_DOFS];
  tpjb_pad_eval *ev;         /* n_pads */
  tpjb_pad_conditions cond;  /* the conditions at create (speed changed by
                                the profile) */
  int subtract_load;         /* rigid journal: the film force is F - W */
  double scale_x;            /* C_b of the map's X */
  struct tr_pe *pe;          /* its pads' elastic states (pad_elastic.c, T18) */
  struct tr_plant *plant;    /* its supply plant's states (plant_transient.c);
                                NULL: the pads keep their edge pressures */
  /* the film expansion about the last exact solve (T17): its state, the
   * speed, F there without the system's load, dF/dx, dF/dv (n x n), the
   * force scales, the curvature estimate, the pads' results there, the
   * state at the previous accepted step and the steps since the solve */
  double ex[TPJB_SYSTEM_MAX_DOFS], evv[TPJB_SYSTEM_MAX_DOFS];
  double eW, eF[TPJB_SYSTEM_MAX_DOFS], efs[TPJB_SYSTEM_MAX_DOFS];
  double *eJx, *eJv;
  double ekap;
  double px[TPJB_SYSTEM_MAX_DOFS], pv[TPJB_SYSTEM_MAX_DOFS];
  int evalid, eprev;
  long esteps;
  tpjb_pad_eval *eev;        /* n_pads */
  /* the chain of models the residual blends (T17): model 0 in full,
   * model k > 0 taking over from model k - 1 from ct0[k] over ctau[k]
   * with a weight C5 in time; each an expansion (its force without the
   * load at cx, cv and its derivatives in cJ: TR_CHAIN x (Jx, Jv), n x n
   * each) or the exact films (cexact); bJx, bJv the blended derivatives */
  int nch, cexact[TR_CHAIN];
  double ct0[TR_CHAIN], ctau[TR_CHAIN];
  double cF[TR_CHAIN][TPJB_SYSTEM_MAX_DOFS], cx[TR_CHAIN][TPJB_SYSTEM_MAX_DOFS],
      cv[TR_CHAIN][TPJB_SYSTEM_MAX_DOFS];
  double *eblk, *cJ, *bJx, *bJv; /* cJ, bJx, bJv in one allocation */
  /* the last exact force the residual solved (at xs, time fx_t) */
  double fx[TPJB_SYSTEM_MAX_DOFS], fx_t;
  int fx_valid;
  double h_last; /* the pads' least h_min at its last exact solve (T17) */
  /* the speed term of the expansion (T17c, expansion_speed.c): dF/dW of
   * the last solve with derivatives, of the latest expansion and of the
   * chain's models (their speeds cW), the speed at the previous step */
  double dFdW[TPJB_SYSTEM_MAX_DOFS], eFW[TPJB_SYSTEM_MAX_DOFS];
  double cFW[TR_CHAIN][TPJB_SYSTEM_MAX_DOFS], cW[TR_CHAIN];
  double pW;
  /* the mean of the state over the last period of the motion (T17, the
   * orbit's centre): the running block's start, its integrals of x and v,
   * its range per coordinate, the previous accepted state and time */
  double mb_t0, mb_tp, mb_sx[TPJB_SYSTEM_MAX_DOFS], mb_sv[TPJB_SYSTEM_MAX_DOFS];
  double mb_lo[2 * TPJB_SYSTEM_MAX_DOFS], mb_hi[2 * TPJB_SYSTEM_MAX_DOFS];
  double mb_xp[TPJB_SYSTEM_MAX_DOFS], mb_vp[TPJB_SYSTEM_MAX_DOFS];
  int mb_on, mb_steps;
  /* the previous block's mean (x then v) and half range; the latest
   * expansion about a centre */
  double mb_pm[2 * TPJB_SYSTEM_MAX_DOFS], mb_pr;
  int mb_pvalid, ecentre;
  /* the samples from the expansion (T17 "Samples", expansion_sample.c;
   * NULL unless sample_films is the expansion): the storage slot of each
   * chain model (cslot), per slot and pad its tr_pad_model (pm: TR_CHAIN
   * x n_pads) and its pressure fields (pf: TR_CHAIN x pf_len; pad i's at
   * pf_off[i]: p*, dp/dW, then dp/dq_l and dp/dq'_l for the pf_ncol[i]
   * coordinates l of pf_mask[i]); the dQ/dW, dp/dW of the last solve
   * with derivatives (sQW, sdpW: pointers into sfield), a cell work array */
  int cslot[TR_CHAIN];
  tr_pad_model *pm;
  double *pf, *sfield, *swork, *sdpW[TPJB_MAX_PADS];
  double sQW[TPJB_MAX_PADS][TPJB_Q_COUNT];
  long pf_len;
  long pf_off[TPJB_MAX_PADS];
  int pf_ncol[TPJB_MAX_PADS], pf_nc[TPJB_MAX_PADS];
  unsigned pf_mask[TPJB_MAX_PADS];
} tr_bearing;

/* A TABLE support of a rotor (T5b): its K, C against speed, in the
 * structure's K, C at the speed of the last update (Kv, Cv). */
typedef struct {
  int z[4];                  /* z of journal X, Y, pedestal X, Y (-1) */
  int n;                     /* table points (ascending speeds) */
  double w[TPJB_ROTOR_MAX_TABLE];
  double K[TPJB_ROTOR_MAX_TABLE][2][2], C[TPJB_ROTOR_MAX_TABLE][2][2];
  double Kc[2][2], Cc[2][2]; /* the values in Kv, Cv now */
  int pos[4][4];             /* pattern index of (z[a], z[b]); -1 */
} tr_table;

/* The description a model builder hands to tpjb__tr_create (copied). */
typedef struct {
  int ns;                    /* structure coordinates */
  const double *M, *C, *K, *G; /* ns x ns row-major (G per rad/s; NULL: 0) */
  const double *f0;          /* ns, constant force (gravity, loads), NULL 0 */
  const double *x_scale;     /* ns, typical size of each coordinate */
  int n_unb;
  double unb_amount[TR_MAX_UNBALANCE], unb_phase[TR_MAX_UNBALANCE];
  const double *unb_b;       /* n_unb x 2 x ns: the force directions X, Y of
                                each unbalance in the coordinates (T9) */
  const double *frc_b;       /* n_forces x 2 x ns: each external force's X, Y
                                directions in the coordinates (T9b) */
  int direction;             /* +1, -1 */
  double speed;              /* rad/s, when the profile is empty */
  int nb;
  tpjb_system *S[TR_MAX_BEARINGS];
  int jz[TR_MAX_BEARINGS][2], pz[TR_MAX_BEARINGS][2];
  const tpjb_system_map_spec *spec[TR_MAX_BEARINGS]; /* NULL: journal X, Y
                                and the free pads */
  int subtract_load;         /* rigid journal: keep the system's load */
  int pad_inertia;
  int n_tab;                 /* TABLE supports, their Kc, Cc in K, C */
  tr_table tab[TPJB_ROTOR_MAX_SUPPORTS];
  /* each bearing's supply plant (NULL or disabled: none), copied */
  const tpjb_supply_plant_params *plant[TR_MAX_BEARINGS];
  /* each bearing (TEHD: its pad bodies for T18; NULL: none) */
  const struct tpjb_bearing *bearing[TR_MAX_BEARINGS];
} tr_model;

struct tpjb_transient {
  tpjb_ctx *ctx, *actx;      /* running call's, create's (allocator) */
  tpjb_transient_params p;
  int ns, m, N;              /* structure, z = [q; pads] (m), y = [z; w] */
  int nb;
  tr_bearing b[TR_MAX_BEARINGS];
  /* the pattern P (m x m, CSC) and the structure's values on it */
  int nnzP;
  int *Pcp, *Pri;            /* m + 1, nnzP */
  double *Mv, *Cv, *Kv, *Gv; /* nnzP */
  /* the Jacobian's CSC pattern (N x N), copied into the matrix each time
   * (IDA zeroes it) */
  int nnzJ;
  sunindextype *Jcp, *Jri;
  double *f0, *unb_b, *x_scale, *work; /* ns; n_unb 2 ns; m; m */
  double *frc_b;             /* n_forces 2 ns */
  int n_unb, direction;
  double unb_amount[TR_MAX_UNBALANCE], unb_phase[TR_MAX_UNBALANCE];
  double speed;              /* constant speed (no profile), rad/s */
  double phi0;               /* shaft angle at the profile's t = 0 */
  tpjb_transient_film film[TR_MAX_BEARINGS];
  double *z0;                /* m: base state */
  /* rotor models: expansion to the rotor's DOFs, n_dofs x ns row-major */
  tpjb_rotor *rotor;
  int n_dofs;
  double *T;
  double m_j;
  tpjb_transient_reduction_report red;
  /* SUNDIALS */
  SUNContext sun;
  void *ida;
  N_Vector y, yp, id, atol;
  SUNMatrix J;
  SUNLinearSolver LS;
  long residuals, jacobians;
  /* the bearings' derivatives reused while the state stays near the one
   * they were computed at (T16): that state (N values), its speed, IDA's
   * nonlinear failures then, the last call's time and whether it reused */
  double *jc_y, jc_W, jc_t_last;
  int jc_valid, jc_last_reused;
  long jc_ncf, jc_reused;
  int status;
  double t_fail;
  /* a closing film (T14): the run's t0 and output interval, the first
   * closed-film trial time of the current cluster and their count */
  double run_t0, run_dt;
  double c_t;
  int c_n;
  char ida_msg[256];         /* SUNDIALS' last error message */
  int jfo;                   /* a bearing under JFO cavitation (T15) */
  int n_tab;                 /* TABLE supports following the speed (T5b) */
  tr_table tab[TPJB_ROTOR_MAX_SUPPORTS];
  N_Vector ys;               /* a sample between steps (IDAGetDky) */
  /* the supply plants' states after z and w: y = [z; w; a], N = 2 m + na
   * (plant_transient.c, docs/theory/supply.md §6) */
  int na;
  int ne;                    /* the pads' elastic states after a (T18) */
  /* the film expansion (T17): in use this run, its tolerance, the rate
   * scale of the velocities' tolerances, the counters */
  int fm;
  double fm_tol, fm_rate, fm_blend;
  long fm_expanded, fm_refresh, fm_checks;
  long fm_samples;           /* samples taken from the expansion */
  /* renewals over the last steps; the steps the expansion stays paused */
  int fm_win_steps, fm_win_renew, fm_paused;
  long fm_paused_steps;
  long fm_steps, fm_resumed, fm_pause_len; /* steps, the step of the last
                                              resumption, the last pause */
  double fm_err;
  /* T17c: the expansions carry dF/dW (a speed profile on films whose
   * speed derivative is exact), the floor of the speed scale (rad/s) */
  int fm_ws;
  double fm_ws_floor;
};

/* engine.c */
int tpjb__tr_create(const tr_model *md, const tpjb_transient_params *p,
                    tpjb_ctx *ctx, tpjb_transient **out);
/* speed.c: speed (rad/s), its rate (rad/s^2) and the shaft angle (rad)
 * at t */
void tpjb__tr_speed(const tpjb_transient *tr, double t, double *w,
                    double *wdot, double *phi);

/* residual.c: IDA's callbacks (T6, T7) and the bearings at a state */
int tpjb__tr_residual(realtype t, N_Vector yy, N_Vector yp, N_Vector rr,
                      void *user);
int tpjb__tr_jacobian(realtype t, realtype cj, N_Vector yy, N_Vector yp,
                      N_Vector rr, SUNMatrix Jm, void *user, N_Vector t1,
                      N_Vector t2, N_Vector t3);
void tpjb__tr_ida_error_handler(int code, const char *module,
                                const char *function, char *msg, void *user);
/* bearing B's coordinates and rates from z, w (T5; expansion.c) */
void tpjb__tr_bearing_gather(tr_bearing *B, const double *z, const double *w);
/* every bearing at (z, w, t), speed W, with derivatives when jac */
int tpjb__tr_bearing_solve(tpjb_transient *tr, int b, const double *z,
                           const double *w, double t, double W, int jac,
                           tpjb_ctx *ctx);
int tpjb__tr_bearings_eval(tpjb_transient *tr, const double *z,
                           const double *w, double t, double W, int jac,
                           tpjb_ctx *ctx);
/* the bearings' derivatives just computed at (y, W) become the kept ones
 * (T16) */
void tpjb__tr_jacobian_keep(tpjb_transient *tr, const double *y, double W);
/* expansion.c (T17): every bearing's expansion made at the state y at t
 * (an exact solve with derivatives each), and the decision after an
 * accepted step at y, t: renew the expansions whose predicted error
 * exceeds the tolerance, check the ones not solved for a while */
int tpjb__tr_expansion_init(tpjb_transient *tr, const double *y, double t,
                            int blend, tpjb_ctx *ctx);
int tpjb__tr_expansion_step(tpjb_transient *tr, const double *y, double t,
                            tpjb_ctx *ctx);
/* 1 when every bearing's latest model is its expansion at speed W */
int tpjb__tr_expansion_in_use(const tpjb_transient *tr, double W);
/* the exact films' derivatives just computed for IDA's Jacobian (at t,
 * speed W) become the latest expansion of every bearing whose model is
 * exact (a candidate to resume with, T17) */
void tpjb__tr_expansion_candidate(tpjb_transient *tr, double t, double W);
/* T17b: the smooth step S(s) (0 at s <= 0, 1 at s >= 1, C5), and the
 * weights at t of B's chain of models (B->nch of them) into w */
double tpjb__tr_smooth_step(double s);
void tpjb__tr_chain_weights(const tr_bearing *B, double t, double *w);
/* 1 when no bearing's model at t needs the exact films */
int tpjb__tr_expansion_exact_free(const tpjb_transient *tr, double t);
/* the exact force just computed in B->F at B->xs, B->vs (time t)
 * against B's latest expansion: the error and the curvature estimate
 * updated (a check) */
void tpjb__tr_expansion_check(tpjb_transient *tr, tr_bearing *B, double t);
/* bearing B's model derivatives at t (the chain's blend; an exact model's
 * are B->dFdx, B->dFdv) */
void tpjb__tr_expansion_derivs(tr_bearing *B, double t, const double **Jx,
                               const double **Jv);
/* every bearing's force at (z, w, t), speed W, from its chain of models,
 * the exact films solved where a model needs them (T17) */
int tpjb__tr_expansion_residual(tpjb_transient *tr, const double *z,
                                const double *w, double t, double W,
                                tpjb_ctx *ctx);

/* every bearing's force, pads' forces, h_min, p_max at an output sample
 * (z, w, t), speed W, from its chain of models (T17d) into B->F, B->xs,
 * B->vs, B->ev: 1 done, 0 when the sample needs the exact films (a model
 * is the exact films, or a film within h_closed) */
int tpjb__tr_sample_expansion(tpjb_transient *tr, const double *z,
                              const double *w, double t, double W);
/* expansion_sample.c: the pads' part of the output samples from the
 * expansion (T17d). The storage of bearing B (sample_films expansion; at
 * create, every size fixed), its release; a new expansion just pushed as
 * chain model k (its exact solve with derivatives just made at B's xs,
 * vs): its pads' part kept; B's pads at its gathered xs, vs, speed W,
 * from the chain's models with the weights wk into B->ev, the least h
 * over the pads into *hmin. */
int tpjb__tr_sample_create(tpjb_transient *tr, tr_bearing *B, tpjb_ctx *ctx);
void tpjb__tr_sample_destroy(tr_bearing *B, tpjb_ctx *ctx);
void tpjb__tr_sample_keep(tpjb_transient *tr, tr_bearing *B, int k);
void tpjb__tr_sample_pads(tr_bearing *B, const double *wk, double W, double *hmin);

/* plant_transient.c: the bearings' supply plants as states of the DAE
 * (docs/theory/supply.md §6). Every function is a no-op without one. */
/* the plants of md's bearings: tr->na and each B->plant (after the
 * bearings' maps are built, before the pattern) */
int tpjb__tr_plant_create(tpjb_transient *tr, const tr_model *md,
                          tpjb_ctx *ctx);
void tpjb__tr_plant_destroy(tpjb_transient *tr);
/* entries the plants add to the Jacobian's pattern; the rows they add to
 * column col of J (0 <= col < N, after the structure's, ascending) into
 * rows (may be NULL: counted only) */
int tpjb__tr_plant_nnz(const tpjb_transient *tr);
int tpjb__tr_plant_rows(const tpjb_transient *tr, int col, sunindextype *rows);
/* the differential flags of a (id + 2 m); the start of a and its
 * absolute tolerances (atol NULL: not set) */
void tpjb__tr_plant_id(const tpjb_transient *tr, double *id);
void tpjb__tr_plant_start(const tpjb_transient *tr, double *a, double *atol);
/* bearing b's pads' edge pressures from a (y + 2 m) */
void tpjb__tr_plant_apply(tpjb_transient *tr, int b, const double *a);
/* the coupling's derivatives at bearing b's evaluation just made (its
 * films' flows and forces against the groove pressures, its flows against
 * its coordinates and rates): from the films' sensitivities (Reynolds
 * condition), forward differences of the films otherwise (JFO) */
int tpjb__tr_plant_derivs(tpjb_transient *tr, int b, double t, tpjb_ctx *ctx);
/* the plants' rows r[2 m ..] at (y, y', t) after the bearings' evaluation */
int tpjb__tr_plant_residual(tpjb_transient *tr, double t, const double *y,
                            const double *yp, double *r);
/* the plants' entries of J = dG/dy + cj dG/dy' (Ax of the pattern) */
int tpjb__tr_plant_jacobian(tpjb_transient *tr, double t, double cj,
                            const double *y, double *Ax);
/* the rates of a at the sample being emitted (NULL: unknown) */
void tpjb__tr_plant_sample(tpjb_transient *tr, const double *ap);
/* bearing b's plant: upstream[g] the pad discharging into groove g (NULL:
 * no plant), its n grooves and the y index of groove 0's pressure */
const int *tpjb__tr_plant_upstream(const tpjb_transient *tr, int b, int *n,
                                   int *y0);
/* the factor turning pad's films' volumetric flows into the plant's (oil
 * at the supply density; 1 under HD) */
double tpjb__tr_plant_oil_factor(const tpjb_transient *tr, int b, int pad);

#endif
