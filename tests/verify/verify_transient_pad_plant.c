/* The TEHD pads' elastic deformation with the bearing's supply plant in
 * the mechanical transient (docs/theory/transient.md T18, supply.md §6) on
 * the rigid journal of florence-five-pad-tehd (8000 rpm, 30 x 10 cells per
 * pad, the pad bodies of the case), orifice feeds of 3 mm (2 mm starve
 * this case's pads: the static grooves at their floor) and drains of
 * 1.5 mm from a 1.5 bar header, grooves of 1 l:
 *
 * 1. the whole Jacobian (every row against every state and rate: the
 *    plant's rows against the modal states q, q' and u; the modal rows
 *    against the groove pressures; the blocks of either alone) against
 *    central differences of the transient's residual at a moving state
 *    off the equilibrium, the grooves and the pads' modes apart,
 *    quasi-static and dynamic, with the films' sensitivities and with the
 *    plant's blocks by differences; no derivative outside the pattern;
 * 2. a step of 200 Pa in the header pressure (quasi-static pads, 30 ms,
 *    rtol 1e-8): the run settles at the static TEHD solve at 1.502 bar,
 *    the groove pressures to 2 % of the step's change of the static
 *    solution, h_min within that change (the static solve re-solves the
 *    thermal field, which the mechanical transient holds), and nearer to
 *    it than the frozen pads' run; every sample's mass balance feed -
 *    drain + hot - draw - (V/K) dp/dt to 1e-6 of the largest draw (the
 *    integrator's tolerance), frozen and quasi-static;
 * 3. the plant's film blocks exact against by differences: fewer residual
 *    evaluations for the same run, the end states equal to the
 *    integrator's tolerance. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "test.h"
#include "tpjb/io.h"
#include "tpjb/pad.h"
#include "tpjb/transient.h"
#include "transient/pad_elastic.h"
#include "transient/transient_impl.h"

#define MAXS 1600
#define NG 5

static const char *PLANT =
    "operating.supply.plant={header_pressure: 1.5 bar, orifice_diameter: "
    "3 mm, drain_diameter: 1.5 mm, groove_volume: 1000 cm^3, tol: 1e-4 Pa}";

typedef struct {
  const tpjb_transient *T;
  int ns;
  double t[MAXS], pg[MAXS][NG], hmin[MAXS];
  double balance, flow;
} rec_t;

static int record(const tpjb_transient_sample *s, void *user) {
  rec_t *r = user;
  if (r->ns >= MAXS) return 1;
  tpjb_supply_plant_state st;
  if (tpjb_transient_supply(r->T, 0, &st) != TPJB_SUCCESS) return 1;
  const int k = r->ns++;
  r->t[k] = s->t;
  for (int i = 0; i < NG; i++) {
    r->pg[k][i] = st.groove_pressure[i];
    r->flow = fmax(r->flow, fabs(st.draw[i]));
  }
  r->hmin[k] = s->film[0].h_min;
  if (isfinite(st.balance)) r->balance = fmax(r->balance, st.balance);
  return 0;
}

/* check 1 for one transient: J against central differences; label names
 * the case */
static void jacobian_fd(tpjb_transient *T, const char *label) {
  const int m = T->m, N = T->N, na = T->na;
  N_Vector y = N_VNew_Serial(N, T->sun), yp = N_VNew_Serial(N, T->sun);
  N_Vector r1 = N_VNew_Serial(N, T->sun), r2 = N_VNew_Serial(N, T->sun);
  double *yv = N_VGetArrayPointer(y), *ypv = N_VGetArrayPointer(yp);
  N_VConst(0.0, y);
  tpjb_transient_base_state(T, yv);
  double *at = N_VGetArrayPointer(T->atol);
  tpjb__tr_plant_start(T, yv + 2 * m, at + 2 * m);
  tpjb__tr_pe_start(T, yv + 2 * m + na, NULL);
  tpjb__tr_pe_start(T, yv + 2 * m + na, at + 2 * m + na);
  /* off the equilibrium, moving, the grooves and the modes apart */
  yv[0] += 2e-6;
  yv[1] -= 3e-6;
  yv[m] = 1e-4;
  yv[m + 1] = -2e-4;
  for (int i = 0; i < na; i++) yv[2 * m + i] += 1500.0 * (i + 1);
  for (int k = 2 * m + na; k < N; k++) yv[k] *= 1.0 + 0.05 * ((k % 5) - 2);
  for (int i = 0; i < N; i++) ypv[i] = 1e-3 * (i % 3);
  for (int i = 0; i < na; i++) ypv[2 * m + i] = 1e5 * (i - 2);
  for (int k = 2 * m + na; k < N; k++) ypv[k] = 20.0 * ((k % 3) - 1);
  const double cj = 2.0e4;
  SUNMatrix J = SUNSparseMatrix(N, N, T->nnzJ, CSC_MAT, T->sun);
  SUNMatZero(J);
  CHECK(tpjb__tr_jacobian(0.0, cj, y, yp, r1, J, T, NULL, NULL, NULL) == 0);
  const sunindextype *Jcp = SUNSparseMatrix_IndexPointers(J);
  const sunindextype *Jri = SUNSparseMatrix_IndexValues(J);
  const double *Ax = SUNSparseMatrix_Data(J);
  double *dense = calloc((size_t)N * N, sizeof(double));
  for (int col = 0; col < N; col++)
    for (sunindextype k = Jcp[col]; k < Jcp[col + 1]; k++)
      dense[Jri[k] + (size_t)N * col] += Ax[k];
  /* blocks: 0 the plant's rows, 1 the modal rows, 2 the force rows on the
   * plant's and modal columns; each scaled by its rows' and columns'
   * tolerance scales */
  double err[3] = {0}, big[3] = {0}, cross[2] = {0};
  int outside = 0;
  for (int col = 0; col < N; col++) {
    double s;
    if (col < m) s = T->x_scale[col];
    else if (col < 2 * m) s = T->x_scale[col - m] * 1000.0;
    else s = at[col] / T->p.atol;
    const double h = 1e-5 * s;
    const double y0 = yv[col], yp0 = ypv[col];
    yv[col] = y0 + h, ypv[col] = yp0 + cj * h;
    tpjb__tr_residual(0.0, y, yp, r1, T);
    yv[col] = y0 - h, ypv[col] = yp0 - cj * h;
    tpjb__tr_residual(0.0, y, yp, r2, T);
    yv[col] = y0, ypv[col] = yp0;
    const double *a = N_VGetArrayPointer(r1), *bb = N_VGetArrayPointer(r2);
    for (int row = 0; row < N; row++) {
      const double fd = (a[row] - bb[row]) / (2.0 * h);
      const double an = dense[row + (size_t)N * col];
      const double rs = row >= 2 * m ? at[row] / T->p.atol : 1.0;
      const int blk = row >= 2 * m + na ? 1 : row >= 2 * m ? 0
                      : col >= 2 * m    ? 2 : -1;
      if (blk < 0) continue;
      err[blk] = fmax(err[blk], fabs(fd - an) * s / rs);
      big[blk] = fmax(big[blk], fabs(fd) * s / rs);
      /* the coupling of the two: the plant's rows on q, the modal rows on
       * the groove pressures */
      if (blk == 0 && col >= 2 * m + na) cross[0] = fmax(cross[0], fabs(an) * s / rs);
      if (blk == 1 && col >= 2 * m && col < 2 * m + na)
        cross[1] = fmax(cross[1], fabs(an) * s / rs);
      if (fd != 0.0 && an == 0.0) {
        int in = 0;
        for (sunindextype k = Jcp[col]; k < Jcp[col + 1]; k++) in |= Jri[k] == row;
        outside += !in && fabs(fd) * s / rs > 1e-9 * big[blk];
      }
    }
  }
  printf("jacobian %s: plant rows %.3e of %.3e, modal rows %.3e of %.3e, "
         "forces on p_g, q %.3e of %.3e (scaled); the coupling's largest "
         "entries %.3e (plant rows on q), %.3e (modal rows on p_g); %d "
         "entries outside the pattern\n",
         label, err[0], big[0], err[1], big[1], err[2], big[2], cross[0],
         cross[1], outside);
  for (int k = 0; k < 3; k++) {
    CHECK(big[k] > 0.0);
    CHECK(err[k] <= 1e-5 * big[k]);
  }
  /* the coupling is there and resolved by the check (its entries far
   * above the differences' error) */
  CHECK(cross[0] > 100.0 * err[0]);
  CHECK(cross[1] > 100.0 * err[1]);
  CHECK(outside == 0);
  free(dense);
  SUNMatDestroy(J);
  N_VDestroy(y);
  N_VDestroy(yp);
  N_VDestroy(r1);
  N_VDestroy(r2);
}

/* check 2: the header step with the pads quasi-static; fd: the plant's
 * film blocks by differences */
static void header_step(tpjb_system *S, tpjb_bearing *b,
                        const tpjb_supply_plant_params *pl,
                        const tpjb_bearing_result *res,
                        const tpjb_bearing_result *res2, int fd, int mode,
                        rec_t *R, tpjb_transient_stats *ts, double *pend,
                        tpjb_ctx *ctx) {
  tpjb_supply_plant_params step = *pl;
  step.header_pressure = 1.502e5;
  tpjb_transient_params p;
  tpjb_transient_params_default(&p);
  p.plant = &step;
  p.pad_elasticity = mode;
  p.bearing = b;
  p.rtol = 1e-8;
  tpjb_transient *T = NULL;
  CHECK_STATUS(tpjb_transient_create(S, NULL, &p, ctx, &T), 0);
  if (!T) return;
  tpjb_transient_set_plant_differences(T, fd);
  double x0[TPJB_SYSTEM_MAX_DOFS];
  tpjb_transient_base_state(T, x0);
  memset(R, 0, sizeof *R);
  R->T = T;
  const double te = 0.03, dt = 2e-5;
  CHECK_STATUS(tpjb_transient_integrate(T, 0.0, x0, NULL, te, dt, record, R,
                                        ts, ctx), 0);
  printf("step run (%s%s): %ld steps, %ld residuals, %ld jacobians (%ld "
         "reused), %d samples, %.2f s\n",
         mode ? "quasi-static pads, " : "frozen pads, ",
         fd ? "film blocks by differences" : "film blocks exact", ts->steps,
         ts->residuals, ts->jacobians, ts->jacobians_reused, R->ns, ts->wall);
  CHECK(R->ns == (int)lround(te / dt) + 1);
  const int L = R->ns - 1;
  if (getenv("PP_DEBUG"))
    for (int k = 0; k < R->ns; k += 50)
      printf("  t %.2f ms: h_min %.9g m, grooves %.2f %.2f %.2f Pa\n",
             1e3 * R->t[k], R->hmin[k], R->pg[k][0], R->pg[k][1], R->pg[k][2]);
  for (int i = 0; i < NG; i++) pend[i] = R->pg[L][i];
  pend[NG] = R->hmin[L];
  printf("mass balance: max %.3e m^3/s over the samples, %.3e of the "
         "largest draw\n", R->balance, R->balance / R->flow);
  CHECK(R->balance <= 1e-6 * R->flow);
  if (fd || !mode) {
    tpjb_transient_destroy(&T);
    return;
  }
  /* against the static TEHD solve at 1.502 bar, relative to the change
   * the step makes to the static solution */
  double perr = 0.0, pchg = 0.0;
  for (int i = 0; i < NG; i++) {
    perr = fmax(perr, fabs(R->pg[L][i] - res2->supply.groove_pressure[i]));
    pchg = fmax(pchg, fabs(res2->supply.groove_pressure[i] -
                           res->supply.groove_pressure[i]));
  }
  const double herr = fabs(R->hmin[L] - res2->h_min);
  const double hchg = fabs(res2->h_min - res->h_min);
  printf("settled: groove pressures %.3e Pa from the static TEHD solve at "
         "1.502 bar (%.3e relative; the step moves them by %.3e Pa), h_min "
         "%.3e m (%.3e relative; the step moves it by %.3e m)\n",
         perr, perr / res2->supply.groove_pressure[2], pchg, herr,
         herr / res2->h_min, hchg);
  /* the static solve re-solves the thermal field at 1.502 bar (the
   * grooves' mixing with more fresh oil), the mechanical transient holds
   * it (T18): the groove pressures to 2 % of the step's change (1.1 %
   * measured), h_min to the static solution's own change (its thermal
   * part); the frozen pads' run below isolates that part */
  CHECK(perr <= 2e-2 * pchg);
  CHECK(herr <= 1.5 * hchg);
  tpjb_transient_destroy(&T);
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  tpjb_ctx_create(NULL, &ctx);
  tpjb_case *c = malloc(sizeof *c), *c2 = malloc(sizeof *c2);
  tpjb_bearing_result *res = malloc(sizeof *res), *res2 = malloc(sizeof *res2);
  rec_t *R = calloc(1, sizeof *R);
  const char *sets[] = {"mesh.circumferential=30", "mesh.axial=10", PLANT,
                        "operating.supply.plant.header_pressure=1.502 bar"};
  tpjb_bearing *b = NULL, *b2 = NULL;
  CHECK_STATUS(tpjb_io_case_read("florence-five-pad-tehd", sets, 3, c, ctx), 0);
  CHECK_STATUS(tpjb_bearing_create(c, ctx, &b), 0);
  CHECK_STATUS(tpjb_bearing_solve_static(b, ctx, res), 0);
  CHECK_STATUS(tpjb_io_case_read("florence-five-pad-tehd", sets, 4, c2, ctx), 0);
  CHECK_STATUS(tpjb_bearing_create(c2, ctx, &b2), 0);
  CHECK_STATUS(tpjb_bearing_solve_static(b2, ctx, res2), 0);
  tpjb_system *S = tpjb_bearing_system(b);
  const tpjb_supply_plant_params *pl = &tpjb_bearing_case(b)->operating.plant;
  CHECK(res->supply.n == NG && res2->supply.n == NG);
  printf("static TEHD: h_min %.9g m, grooves %.6g .. %.6g Pa at 1.5 bar; "
         "h_min %.9g m at 1.502 bar\n", res->h_min,
         res->supply.groove_pressure[0], res->supply.groove_pressure[2],
         res2->h_min);

  /* ---- 1. the Jacobian */
  const int modes[2] = {TPJB_TRANSIENT_PADS_QUASI_STATIC,
                        TPJB_TRANSIENT_PADS_DYNAMIC};
  for (int k = 0; k < 2; k++)
    for (int fd = 0; fd < 2; fd++) {
      tpjb_transient_params p;
      tpjb_transient_params_default(&p);
      p.plant = pl;
      p.pad_elasticity = modes[k];
      p.pad_damping_ratio = modes[k] == TPJB_TRANSIENT_PADS_DYNAMIC ? 0.02 : 0.0;
      p.bearing = b;
      p.jacobian_reuse = -1.0;
      tpjb_transient *T = NULL;
      CHECK_STATUS(tpjb_transient_create(S, NULL, &p, ctx, &T), 0);
      if (!T) continue;
      CHECK(T->na == NG && T->ne > 0);
      tpjb_transient_set_plant_differences(T, fd);
      char label[64];
      snprintf(label, sizeof label, "%s%s", k ? "dynamic" : "quasi-static",
               fd ? ", plant blocks by differences" : "");
      jacobian_fd(T, label);
      tpjb_transient_destroy(&T);
    }

  /* ---- 2, 3. the header step, exact and by differences; frozen pads */
  tpjb_transient_stats ts, ts_fd, ts_fr;
  double pe[NG + 1], pf[NG + 1], pz[NG + 1];
  const int QS = TPJB_TRANSIENT_PADS_QUASI_STATIC;
  header_step(S, b, pl, res, res2, 0, QS, R, &ts, pe, ctx);
  header_step(S, b, pl, res, res2, 1, QS, R, &ts_fd, pf, ctx);
  header_step(S, b, pl, res, res2, 0, TPJB_TRANSIENT_PADS_FROZEN, R, &ts_fr,
              pz, ctx);
  {
    /* the frozen pads hold the whole static deformation at 1.5 bar, the
     * quasi-static ones follow the pressure's part as the static solve at
     * 1.502 bar does: the elastic pads settle nearer to it (the remaining
     * offset is the thermal field held) */
    double dz = 0.0, off_q = 0.0, off_z = 0.0;
    for (int i = 0; i < NG; i++) {
      dz = fmax(dz, fabs(pe[i] - pz[i]));
      off_q = fmax(off_q, fabs(pe[i] - res2->supply.groove_pressure[i]));
      off_z = fmax(off_z, fabs(pz[i] - res2->supply.groove_pressure[i]));
    }
    printf("quasi-static against frozen pads settled: grooves %.3e Pa, h_min "
           "%.3e m apart; from the static solve at 1.502 bar %.3e and %.3e "
           "Pa, h_min %.3e and %.3e m\n", dz, fabs(pe[NG] - pz[NG]), off_q,
           off_z, fabs(pe[NG] - res2->h_min), fabs(pz[NG] - res2->h_min));
    CHECK(off_q < off_z);
    CHECK(fabs(pe[NG] - res2->h_min) < fabs(pz[NG] - res2->h_min));
  }
  double d = 0.0;
  for (int i = 0; i < NG; i++) d = fmax(d, fabs(pe[i] - pf[i]));
  printf("exact against differences: %ld against %ld residuals, %ld against "
         "%ld steps; the end states %.3e Pa, h_min %.3e m apart\n",
         ts.residuals, ts_fd.residuals, ts.steps, ts_fd.steps, d,
         fabs(pe[NG] - pf[NG]));
  /* both are the same DAE at rtol 1e-8: the end states agree to its
   * tolerance */
  CHECK(d <= 1e-6 * res2->supply.groove_pressure[0]);
  CHECK(ts.residuals < ts_fd.residuals);

  tpjb_bearing_destroy(&b);
  tpjb_bearing_destroy(&b2);
  free(c);
  free(c2);
  free(res);
  free(res2);
  free(R);
  tpjb_ctx_destroy(&ctx);
  return test_report("verify_transient_pad_plant");
}
