/* The bearing system (system.h): its Jacobians against central finite
 * differences of its own residual, its mass matrix against the closed-form
 * inertia of an annular sector, F = 0 at a solved equilibrium, the map and
 * a time-dependent load.
 *
 * Finite differences: every column w of dF/dx by (F(x + h e_w) - F(x - h
 * e_w)) / 2h with h = 1e-6 of the coordinate's scale (x_scale: a
 * clearance or the tilt that moves the pad edge by one), every column of
 * dF/dx' the same in the rates (h_v = h omega). Each F is a full
 * complementarity solve of the Reynolds equation. Compared in scaled
 * coordinates (J~_vw = J_vw x_w / f_v): max |J~_fd - J~| / max |J~| <=
 * 1e-5. Expected: truncation (h/l)^2 ~ 1e-12 (the film forces are smooth
 * on one cavitated set), round-off ~ 1e-16 |F| / (1e-6 |J~|) ~ 1e-10;
 * the rates enter linearly, so dF/dx' is exact to round-off. A change of
 * the cavitated set within +-h would show as an O(1) error. */
#include <stdlib.h>

#include "test.h"
#include "tpjb/bearing.h"
#include "tpjb/dyncoef.h"
#include "tpjb/io.h"
#include "tpjb/pivot.h"
#include "tpjb/system.h"

#define NX TPJB_SYSTEM_MAX_DOFS

static double scaled_error(const tpjb_system_map *m, const double *A,
                           const double *B) {
  const int n = m->n;
  double emax = 0.0, amax = 0.0;
  for (int v = 0; v < n; v++)
    for (int w = 0; w < n; w++) {
      const double s = m->dof[w].x_scale / m->dof[v].f_scale;
      amax = fmax(amax, fabs(A[v + n * w] * s));
      emax = fmax(emax, fabs((A[v + n * w] - B[v + n * w]) * s));
    }
  return emax / amax;
}

static void fd_case(const char *name, const char *set, int slopes,
                    tpjb_ctx *ctx) {
  tpjb_case *c = malloc(sizeof *c);
  tpjb_bearing_result *res = malloc(sizeof *res);
  double *J = malloc(sizeof(double) * NX * NX);
  double *Jd = malloc(sizeof(double) * NX * NX);
  double *Jfd = malloc(sizeof(double) * NX * NX);
  double *Jdfd = malloc(sizeof(double) * NX * NX);
  tpjb_pad_eval *ev = malloc(sizeof *ev * TPJB_MAX_PADS);
  CHECK_STATUS(tpjb_io_case_read(name, set ? &set : NULL, set ? 1 : 0, c, ctx), 0);
  tpjb_bearing *b = NULL;
  CHECK_STATUS(tpjb_bearing_create(c, ctx, &b), 0);
  CHECK_STATUS(tpjb_bearing_solve_static(b, ctx, res), 0);
  tpjb_system *S = tpjb_bearing_system(b);
  CHECK(S != NULL);
  CHECK(tpjb_system_n_pads(S) == c->bearing.n_pads);

  /* F = 0 at the equilibrium (E1, E2): every row of the loaded pads and
   * the journal within the solver's tolerance of the largest force */
  tpjb_system_map_spec spec;
  memset(&spec, 0, sizeof spec);
  spec.journal = 1;
  spec.slopes = slopes;
  spec.force_scale = hypot(c->operating.load[0], c->operating.load[1]);
  tpjb_system_map map;
  tpjb_system_map_build(S, &spec, &map);
  double F[NX], x0[NX], x[NX], xd[NX], Fp[NX], Fm[NX];
  CHECK_STATUS(tpjb_system_residual(S, &map, NULL, NULL, 0.0, F, J, Jd, ev, ctx), 0);
  double Fref = spec.force_scale, rmax = 0.0;
  for (int i = 0; i < c->bearing.n_pads; i++)
    Fref = fmax(Fref, fabs(ev[i].Q[TPJB_Q_PIVOT]));
  for (int v = 0; v < map.n; v++) {
    const tpjb_system_dof *d = &map.dof[v];
    if (d->kind == TPJB_DOF_AX || d->kind == TPJB_DOF_AY) continue; /* not
                                          balanced: the misalignment is given */
    if (d->pad >= 0 && res->pads[d->pad].unloaded) continue;
    rmax = fmax(rmax, fabs(F[v]) / (d->f_scale / spec.force_scale * Fref));
  }
  printf("%s%s%s: %d DOFs, equilibrium residual %.3g (tol %.3g)\n", name,
         set ? " --set " : "", set ? set : "", map.n, rmax, c->solver.tol);
  CHECK(rmax <= c->solver.tol);
  /* the pads' evaluations are those of the solve */
  for (int i = 0; i < c->bearing.n_pads; i++)
    CHECK_CLOSE(ev[i].Q[TPJB_Q_EX], res->pads[i].Q[TPJB_Q_EX], 1e-12,
                1e-12 * Fref);

  /* the dynamic coefficients are these Jacobians (coefficients.md D3):
   * K = -dF/dx, C = -dF/dx' entry for entry on the same map (no pad is
   * unloaded in these cases), M the system's mass matrix */
  if (!slopes) {
    tpjb_dyncoef_full *f = malloc(sizeof *f);
    CHECK_STATUS(tpjb_dyncoef_compute(b, NULL, f, ctx), 0);
    CHECK(f->n == map.n);
    double M[NX * NX];
    tpjb_system_mass(S, &map, NULL, M);
    int same = f->n == map.n;
    for (int r = 0; same && r < map.n; r++) {
      CHECK_STR(f->name[r], map.dof[r].name);
      for (int q = 0; q < map.n; q++)
        if (f->K[r * map.n + q] != -J[r + map.n * q] ||
            f->C[r * map.n + q] != -Jd[r + map.n * q] ||
            f->M[r * map.n + q] != M[r + map.n * q])
          same = 0;
    }
    CHECK(same);
    free(f);
    CHECK_STATUS(tpjb_system_residual(S, &map, NULL, NULL, 0.0, F, J, Jd, ev, ctx), 0);
  }

  tpjb_system_gather(&map, tpjb_system_state_of(S), x0);
  const double omega = c->operating.speed;
  for (int w = 0; w < map.n; w++) {
    const double h = 1e-6 * map.dof[w].x_scale;
    memcpy(x, x0, sizeof(double) * (size_t)map.n);
    x[w] = x0[w] + h;
    CHECK_STATUS(tpjb_system_residual(S, &map, x, NULL, 0.0, Fp, NULL, NULL, ev, ctx), 0);
    x[w] = x0[w] - h;
    CHECK_STATUS(tpjb_system_residual(S, &map, x, NULL, 0.0, Fm, NULL, NULL, ev, ctx), 0);
    for (int v = 0; v < map.n; v++) Jfd[v + map.n * w] = (Fp[v] - Fm[v]) / (2 * h);
    memset(xd, 0, sizeof xd);
    xd[w] = h * omega;
    CHECK_STATUS(tpjb_system_residual(S, &map, NULL, xd, 0.0, Fp, NULL, NULL, ev, ctx), 0);
    xd[w] = -h * omega;
    CHECK_STATUS(tpjb_system_residual(S, &map, NULL, xd, 0.0, Fm, NULL, NULL, ev, ctx), 0);
    for (int v = 0; v < map.n; v++)
      Jdfd[v + map.n * w] = (Fp[v] - Fm[v]) / (2 * h * omega);
  }
  const double eK = scaled_error(&map, J, Jfd), eC = scaled_error(&map, Jd, Jdfd);
  printf("  dF/dx against differences %.3g, dF/dx' %.3g (limit 1e-5)\n", eK, eC);
  CHECK(eK <= 1e-5);
  CHECK(eC <= 1e-5);
  /* the residual at the base state is unchanged by the differences */
  CHECK_STATUS(tpjb_system_residual(S, &map, x0, NULL, 0.0, Fp, NULL, NULL, ev, ctx), 0);
  for (int v = 0; v < map.n; v++) CHECK_CLOSE(Fp[v], F[v], 0.0, 1e-9 * Fref);

  free(c);
  free(res);
  free(J);
  free(Jd);
  free(Jfd);
  free(Jdfd);
  free(ev);
  tpjb_bearing_destroy(&b);
}

static void ramp(double t, void *user, double W[4]) {
  const double *W0 = user;
  W[0] = W0[0] + 100.0 * t;
  W[1] = W0[1] - 50.0 * t;
  W[2] = 3.0 * t;
  W[3] = -2.0 * t;
}

static void load_and_map(tpjb_ctx *ctx) {
  const char *set = "bearing.pads.pitch=true";
  tpjb_case *c = malloc(sizeof *c);
  tpjb_bearing_result *res = malloc(sizeof *res);
  tpjb_pad_eval *ev = malloc(sizeof *ev * TPJB_MAX_PADS);
  CHECK_STATUS(tpjb_io_case_read("dtu-two-pad", &set, 1, c, ctx), 0);
  tpjb_bearing *b = NULL;
  CHECK_STATUS(tpjb_bearing_create(c, ctx, &b), 0);
  CHECK_STATUS(tpjb_bearing_solve_static(b, ctx, res), 0);
  tpjb_system *S = tpjb_bearing_system(b);
  tpjb_system_map_spec spec;
  memset(&spec, 0, sizeof spec);
  spec.journal = spec.slopes = 1;
  spec.lock[1] = 1;
  tpjb_system_map map;
  tpjb_system_map_build(S, &spec, &map);
  /* X, Y, AX, AY, pad 1 tilt, pivot, pitch; pad 2 locked */
  CHECK(map.n == 7);
  static const char *names[7] = {"X", "Y", "AX", "AY", "pad1.tilt",
                                 "pad1.pivot", "pad1.pitch"};
  for (int v = 0; v < map.n && v < 7; v++) CHECK_STR(map.dof[v].name, names[v]);
  CHECK(map.dof[4].kind == TPJB_DOF_TILT && map.dof[4].pad == 0);
  CHECK(map.dof[0].pad == -1);
  /* gather / scatter */
  double x[NX], y[NX], F0[NX], F1[NX];
  tpjb_system_state st = *tpjb_system_state_of(S);
  tpjb_system_gather(&map, &st, x);
  CHECK(x[0] == res->journal[0] && x[1] == res->journal[1]);
  CHECK(x[4] == res->pads[0].q[TPJB_Q_TILT]);
  CHECK(x[5] == res->pads[0].q[TPJB_Q_PIVOT]);
  for (int v = 0; v < map.n; v++) y[v] = x[v] + 1.0 + v;
  tpjb_system_scatter(&map, y, &st);
  CHECK(st.journal[2] == y[2] && st.pad[0][2] == y[6]);
  CHECK(st.pad[1][0] == tpjb_system_state_of(S)->pad[1][0]); /* locked */
  /* a time-dependent load moves the journal rows by W(t) - W, nothing else */
  double W0[4] = {c->operating.load[0], c->operating.load[1], 0.0, 0.0};
  CHECK_STATUS(tpjb_system_residual(S, &map, NULL, NULL, 0.0, F0, NULL, NULL, ev, ctx), 0);
  tpjb_system_set_load(S, NULL, ramp, W0);
  const double t = 0.25;
  CHECK_STATUS(tpjb_system_residual(S, &map, NULL, NULL, t, F1, NULL, NULL, ev, ctx), 0);
  double W[4];
  tpjb_system_load(S, t, W);
  CHECK(W[0] == W0[0] + 25.0 && W[3] == -0.5);
  CHECK_CLOSE(F1[0] - F0[0], 25.0, 1e-9, 0.0);
  CHECK_CLOSE(F1[1] - F0[1], -12.5, 1e-9, 0.0);
  CHECK_CLOSE(F1[2] - F0[2], 0.75, 1e-9, 0.0);
  CHECK_CLOSE(F1[3] - F0[3], -0.5, 1e-9, 0.0);
  for (int v = 4; v < map.n; v++) CHECK(F1[v] == F0[v]);
  /* the pivot row is the film force minus the pivot law (pivot.h) */
  CHECK_CLOSE(F0[5],
              ev[0].Q[TPJB_Q_PIVOT] -
                  tpjb_pivot_force(&c->bearing.pads[0].pivot, x[5], NULL),
              1e-12, 1e-9);
  free(c);
  free(res);
  free(ev);
  tpjb_bearing_destroy(&b);
}

/* Mass matrix and inertia: an annular sector r1 = R + C_p to r2 = r1 + t_p,
 * arc beta, pivot on the back at r2 (coefficients.md D5-D8), in closed
 * form about the bearing centre O and moved to the pivot P:
 *   m = rho L beta (r2^2 - r1^2)/2,  J_O = rho L beta (r2^4 - r1^4)/4,
 *   centred pivot: J_tilt = J_O - 2 m r_c r2 + m r2^2, with the centroid
 *   r_c = (2/3)(r2^3 - r1^3)/(r2^2 - r1^2) sin(beta/2)/(beta/2);
 *   J_pitch = rho L [(r2^4 - r1^4)/8 (beta + sin beta)
 *             - (4/3) r2 (r2^3 - r1^3) sin(beta/2)
 *             + r2^2 (r2^2 - r1^2) beta/2] + m L^2/12,
 *   offset pivot (angles a..b of the pad from the pivot): m_tp =
 *   -s rho L (r2^3 - r1^3)/3 (cos a - cos b). */
static void inertia(tpjb_ctx *ctx) {
  tpjb_pad_params pp;
  tpjb_pad_params_default(&pp);
  const double R = 0.05, L = 0.04, beta = 1.1;
  pp.arc = beta;
  pp.Cp = 1e-4;
  pp.thickness = 0.012;
  pp.density = 7850.0;
  pp.offset = 0.5;
  const double r1 = R + pp.Cp, r2 = r1 + pp.thickness, rho = pp.density;
  const double m = rho * L * beta * (r2 * r2 - r1 * r1) / 2;
  const double JO = rho * L * beta * (pow(r2, 4) - pow(r1, 4)) / 4;
  const double rc = 2.0 / 3.0 * (pow(r2, 3) - pow(r1, 3)) / (r2 * r2 - r1 * r1) *
                    sin(beta / 2) / (beta / 2);
  const double Jt = JO - 2 * m * rc * r2 + m * r2 * r2;
  const double Jp = rho * L * ((pow(r2, 4) - pow(r1, 4)) / 8 * (beta + sin(beta)) -
                               4.0 / 3.0 * r2 * (pow(r2, 3) - pow(r1, 3)) * sin(beta / 2) +
                               r2 * r2 * (r2 * r2 - r1 * r1) * beta / 2) +
                    m * L * L / 12;
  tpjb_pad_inertia in;
  tpjb_system_pad_inertia(&pp, R, L, 1, &in);
  CHECK_CLOSE(in.m, m, 1e-13, 0.0);
  /* J_tilt ~ m t^2/3 + ...: the closed form cancels r2^2 terms, ~1e-9 */
  CHECK_CLOSE(in.J_tilt, Jt, 1e-7, 0.0);
  CHECK_CLOSE(in.J_pitch, Jp, 1e-7, 0.0);
  CHECK_CLOSE(in.m_tp, 0.0, 0.0, 1e-15);
  pp.offset = 0.6;
  for (int s = -1; s <= 1; s += 2) {
    tpjb_system_pad_inertia(&pp, R, L, s, &in);
    const double dc = s * (0.5 - pp.offset) * beta;
    const double a = dc - beta / 2, bb = dc + beta / 2;
    const double mtp = -s * rho * L * (pow(r2, 3) - pow(r1, 3)) / 3 * (cos(a) - cos(bb));
    CHECK_CLOSE(in.m_tp, mtp, 1e-9, 0.0);
    CHECK_CLOSE(in.m, m, 1e-13, 0.0);
  }
  pp.mass = 2.0 * m; /* a given mass scales every inertia */
  tpjb_pad_inertia in2;
  tpjb_system_pad_inertia(&pp, R, L, 1, &in2);
  pp.mass = 0.0;
  tpjb_system_pad_inertia(&pp, R, L, 1, &in);
  CHECK_CLOSE(in2.m, 2.0 * in.m, 1e-15, 0.0);
  CHECK_CLOSE(in2.J_tilt, 2.0 * in.J_tilt, 1e-15, 0.0);
  CHECK_CLOSE(in2.m_tp, 2.0 * in.m_tp, 1e-15, 0.0);

  /* the mass matrix of a bearing's map: the pads' blocks, journal rows 0,
   * the case's J_pitch in place of the geometric one */
  const char *set = "bearing.pads.pitch=true";
  tpjb_case *c = malloc(sizeof *c);
  CHECK_STATUS(tpjb_io_case_read("dtu-two-pad", &set, 1, c, ctx), 0);
  c->bearing.pads[1].J_pitch = 1.25e-3;
  tpjb_bearing *b = NULL;
  CHECK_STATUS(tpjb_bearing_create(c, ctx, &b), 0);
  tpjb_system *S = tpjb_bearing_system(b);
  tpjb_system_map_spec spec;
  memset(&spec, 0, sizeof spec);
  spec.journal = 1;
  tpjb_system_map map;
  tpjb_system_map_build(S, &spec, &map);
  CHECK(map.n == 8);
  double M[NX * NX];
  tpjb_system_mass(S, &map, NULL, M);
  const int n = map.n;
  for (int i = 0; i < 2; i++) {
    tpjb_pad_inertia g;
    tpjb_system_pad_inertia(&c->bearing.pads[i], c->bearing.R, c->bearing.L,
                            c->operating.direction, &g);
    const int t0 = 2 + 3 * i; /* tilt, pivot, pitch of pad i */
    CHECK_CLOSE(M[t0 + n * t0], g.J_tilt, 1e-15, 0.0);
    CHECK_CLOSE(M[t0 + 1 + n * (t0 + 1)], g.m, 1e-15, 0.0);
    CHECK_CLOSE(M[t0 + 2 + n * (t0 + 2)], i == 1 ? 1.25e-3 : g.J_pitch, 1e-15, 0.0);
    CHECK_CLOSE(M[t0 + n * (t0 + 1)], g.m_tp, 1e-15, 0.0);
    CHECK(M[t0 + 1 + n * t0] == M[t0 + n * (t0 + 1)]);
    CHECK(M[t0 + n * (t0 + 2)] == 0.0);
  }
  double msum = 0.0;
  for (int v = 0; v < n; v++)
    for (int w = 0; w < n; w++) {
      if (v < 2 || w < 2) msum += fabs(M[v + n * w]);
      if (v >= 2 && w >= 2 && (v - 2) / 3 != (w - 2) / 3) msum += fabs(M[v + n * w]);
    }
  CHECK(msum == 0.0); /* journal rows and pad-to-pad blocks */
  free(c);
  tpjb_bearing_destroy(&b);
}

int main(void) {
  tpjb_ctx *ctx = NULL;
  if (tpjb_ctx_create(NULL, &ctx) != 0) return 1;
  fd_case("florence-five-pad", NULL, 0, ctx);
  fd_case("florence-five-pad", "bearing.pads.pitch=true", 1, ctx);
  fd_case("dtu-two-pad", "bearing.pads.pitch=true", 1, ctx);
  load_and_map(ctx);
  inertia(ctx);
  if (test_failures) fprintf(stderr, "%s\n", tpjb_ctx_message(ctx));
  tpjb_ctx_destroy(&ctx);
  return test_report("test_system");
}
