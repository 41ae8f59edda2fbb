/* tpjb bearing: the polar search for fixed-geometry bearings
 * (docs/theory/equilibrium.md E6). Calls pads.c, newton.c, evaluate.c and
 * bearing.c (equilibrium_impl.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "equilibrium_impl.h"

/* Polar search for fixed-geometry bearings (E6): the journal position is
 * the only unknown, written e = s D(phi) (cos phi, sin phi), D(phi) the
 * journal's travel from the bearing centre to the closed film along phi
 * (at most POLAR_DMAX clearances where the film does not close), s in
 * [0, 1). On a ladder of POLAR_LEVELS closing fractions s (1/256 ...
 * 1/2, then 1 - 2^-k up to 1 - 2^-POLAR_TOP; rungs inserted halfway where
 * a branch is not followed) the attitudes phi where the film force has
 * the load's direction (F x W = 0, F.W < 0) are bracketed by a scan of
 * POLAR_NPHI attitudes and found by safeguarded regula falsi; along a
 * branch (nearest attitude on the next rung) |F| - |W| changing sign, or
 * a fold pair across it, brackets the equilibrium, bisected in s, and the
 * coupled iteration finishes from there. Pads are evaluated by the line
 * search's evaluation (pads_solve), no allocation. */
/* the limits are fields of solver.robust (tpjb_robust_params); the ladder
 * (POLAR_LOW, POLAR_TOP) and the root count size arrays and stay fixed */
#define POLAR_NPHI (B->c.solver.robust.polar_nphi)
#define POLAR_TOP 20
#define POLAR_LOW 8
#define POLAR_LEVELS (POLAR_LOW + POLAR_TOP)
#define POLAR_MAXROOTS 16
#define POLAR_DMAX (B->c.solver.robust.polar_dmax)
#define POLAR_BISECT (B->c.solver.robust.polar_bisect)
#define POLAR_RF_ITERS (B->c.solver.robust.polar_rf_iters)
#define POLAR_MAXLEVELS (POLAR_LEVELS + 16)
#define POLAR_FOLD_EXTEND (B->c.solver.robust.polar_fold_extend)

static double polar_level(int k) {
  return k < POLAR_LOW ? ldexp(1.0, k - POLAR_LOW) /* 1/256 ... 1/2 */
                       : 1.0 - ldexp(1.0, -(k - POLAR_LOW + 2));
}

/* Journal travel from the centre to the closed film along phi. */
static double polar_reach(tpjb_bearing *B, double phi) {
  const double d[2] = {cos(phi), sin(phi)};
  return tpjb__eq_closing_travel(B, d, 1, POLAR_DMAX * B->c.bearing.pads[0].Cp);
}

/* Film force at (s, phi): *cr = (F x W)/|W|^2, *fw = -F.W/|W|^2 (> 0 when
 * the force opposes the load), *fn = |F|/|W|. Returns a status. */
static int polar_eval(tpjb_bearing *B, const tpjb_pad_conditions *cond,
                      double s, double phi, double *cr, double *fw,
                      double *fn, long *evals) {
  const double *W = B->c.operating.load;
  const double W2 = W[0] * W[0] + W[1] * W[1];
  const double e = s * polar_reach(B, phi);
  B->journal[0] = e * cos(phi);
  B->journal[1] = e * sin(phi);
  const int st = tpjb__eq_pads_solve(B, cond, 0u, 0, evals);
  if (st < 0) return st;
  double F[2] = {0.0, 0.0};
  for (int i = 0; i < B->n_pads; i++) {
    F[0] += B->ev[i].Q[TPJB_Q_EX];
    F[1] += B->ev[i].Q[TPJB_Q_EY];
  }
  *cr = (F[0] * W[1] - F[1] * W[0]) / W2;
  *fw = -(F[0] * W[0] + F[1] * W[1]) / W2;
  *fn = hypot(F[0], F[1]) / sqrt(W2);
  return 0;
}

/* Roots in phi of the cross product with the force against the load, in
 * [a, a + span] scanned at n + 1 points; phi and |F|/|W| of each (at most
 * POLAR_MAXROOTS). Returns the count or a negative status (NOMEM only;
 * failed points are skipped). */
static int polar_roots(tpjb_bearing *B, const tpjb_pad_conditions *cond,
                       double s, double a, double span, int n, double *rphi,
                       double *rg, long *evals) {
  int nr = 0;
  double p0 = a, c0 = 0.0, w0 = 0.0, g0 = 0.0;
  int ok0 = 0;
  for (int k = 0; k <= n && nr < POLAR_MAXROOTS; k++) {
    const double p1 = a + span * k / n;
    double c1, w1, g1;
    int st = polar_eval(B, cond, s, p1, &c1, &w1, &g1, evals);
    if (st == TPJB_ERR_NOMEM) return st;
    const int ok1 = st >= 0;
    if (ok0 && ok1 && (c0 <= 0.0) != (c1 <= 0.0) && (w0 > 0.0 || w1 > 0.0)) {
      /* regula falsi (Illinois) on [p0, p1], safeguarded: a step that
       * does not halve the bracket is followed by a bisection, so a root
       * where the direction turns steeply (the film all but closed at a
       * cell) is still resolved to 1e-13 rad within POLAR_RF_ITERS */
      double la = p0, lb = p1, ca = c0, cb = c1, pm = p0, cm, wm = 0.0,
             gm = 0.0, width = fabs(p1 - p0);
      int side = 0, good = 1, bisect = 0;
      for (int it = 0; it < POLAR_RF_ITERS; it++) {
        pm = bisect ? 0.5 * (la + lb) : (la * cb - lb * ca) / (cb - ca);
        if (!(pm > fmin(la, lb) && pm < fmax(la, lb))) pm = 0.5 * (la + lb);
        st = polar_eval(B, cond, s, pm, &cm, &wm, &gm, evals);
        if (st == TPJB_ERR_NOMEM) return st;
        if (st < 0) { good = 0; break; }
        if (fabs(cm) <= 1e-12 * gm || fabs(lb - la) < 1e-13) break;
        if ((cm <= 0.0) == (ca <= 0.0)) {
          la = pm; ca = cm;
          if (side == -1) cb *= 0.5;
          side = -1;
        } else {
          lb = pm; cb = cm;
          if (side == 1) ca *= 0.5;
          side = 1;
        }
        bisect = fabs(lb - la) > 0.5 * width;
        if (bisect) side = 0;
        width = fabs(lb - la);
      }
      /* a root, not a jump of the direction across the load's (the
       * force turning steeply where the film all but closes) */
      if (good && wm > 0.0 && fabs(cm) <= 1e-6 * gm) {
        rphi[nr] = pm;
        rg[nr] = gm;
        nr++;
      }
    }
    p0 = p1; c0 = c1; w0 = w1; g0 = g1; ok0 = ok1;
  }
  (void)g0;
  return nr;
}

static double ang_dist(double a, double b) {
  double d = fmod(fabs(a - b), 2.0 * TPJB_PI);
  return d > TPJB_PI ? 2.0 * TPJB_PI - d : d;
}

/* Index of the root of b[0..nb) nearest to a (within w), or -1. */
static int polar_nearest(double a, const double *b, int nb, double w) {
  int j = -1;
  for (int l = 0; l < nb; l++)
    if (ang_dist(b[l], a) < w &&
        (j < 0 || ang_dist(b[l], a) < ang_dist(b[j], a)))
      j = l;
  return j;
}

/* The partner of root m of rung ka on rung kb: the mutually nearest root
 * (the same branch), or -1. */
static int polar_partner(const double (*phi)[POLAR_MAXROOTS], const int *nr,
                         int ka, int m, int kb, double w) {
  const int j = polar_nearest(phi[ka][m], phi[kb], nr[kb], w);
  if (j < 0 || polar_nearest(phi[kb][j], phi[ka], nr[ka], w) != m) return -1;
  return j;
}

/* Does rung ka or kb = ka + 1 hold an odd number of roots without a
 * partner on the other (a branch not followed between them)? */
static int polar_odd(const double (*phi)[POLAR_MAXROOTS], const int *nr,
                     int ka, double w) {
  for (int side = 0; side < 2; side++) {
    const int a = side ? ka + 1 : ka, b = side ? ka : ka + 1;
    int nl = 0;
    for (int m = 0; m < nr[a]; m++) nl += polar_partner(phi, nr, a, m, b, w) < 0;
    if (nl % 2) return 1;
  }
  return 0;
}

/* A branch whose force crosses the load's magnitude between (slo, plo),
 * below the load, and (shi, phu), above it: bisected in s POLAR_BISECT
 * times, the attitude re-found within win of the last; the last point in
 * *s_out, *p_out. Returns 0 or a negative status (NOMEM). */
static int polar_branch_bisect(tpjb_bearing *B, const tpjb_pad_conditions *cond,
                               double slo, double plo, double shi, double phu,
                               double win, double *s_out, double *p_out,
                               long *evals) {
  *s_out = shi;
  *p_out = phu;
  for (int b = 0; b < POLAR_BISECT; b++) {
    const double sm = 0.5 * (slo + shi);
    const double pr = plo + 0.5 * remainder(phu - plo, 2.0 * TPJB_PI);
    double rp[POLAR_MAXROOTS], rgm[POLAR_MAXROOTS];
    const int n = polar_roots(B, cond, sm, pr - win, 2.0 * win, 12, rp, rgm,
                              evals);
    if (n < 0) return n;
    int q = -1;
    for (int l = 0; l < n; l++)
      if (q < 0 || ang_dist(rp[l], pr) < ang_dist(rp[q], pr)) q = l;
    if (q < 0) break;
    if (rgm[q] < 1.0) { slo = sm; plo = rp[q]; }
    else { shi = sm; phu = rp[q]; }
    *s_out = sm;
    *p_out = rp[q];
  }
  return 0;
}

/* A fold pair across the load's magnitude: on rung s_out the roots pa
 * (below the load) and pb (above it), which have no partners on rung
 * s_in (their branches meet in a fold between). The fold is followed
 * inwards by bisection in s, keeping the pair (the roots nearest pa and
 * pb in the window spanning them) while it stays across the load's
 * magnitude; when both roots of a rung fall on one side, the crossing lies
 * on one branch between that rung and the last, bisected as a branch.
 * Where rung s_in only missed the pair (two roots within one step of its
 * attitude scan), the search goes on past it. Ends with the points to
 * start Newton from: p[0], p[1] on rung *s_at. Returns 0 or a negative
 * status. */
static int polar_fold_bisect(tpjb_bearing *B, const tpjb_pad_conditions *cond,
                             double s_in, double s_out, double pa, double pb,
                             double win, double *s_at, double p[2],
                             long *evals) {
  /* the pair found at every bisection point: rung s_in missed it (two
   * roots within one attitude step of its scan), the fold lies beyond
   * it; the bracket is moved on past s_in, twice as far each time (at
   * most POLAR_FOLD_EXTEND times) */
  for (int ext = 0; ext <= POLAR_FOLD_EXTEND; ext++) {
    int missed = 0;
    const double d = s_out - s_in;
    for (int b = 0; b < POLAR_BISECT; b++) {
      const double sm = 0.5 * (s_in + s_out);
      const double mid = pa + 0.5 * remainder(pb - pa, 2.0 * TPJB_PI);
      const double half = 0.5 * ang_dist(pa, pb) + win;
      double rp[POLAR_MAXROOTS], rgm[POLAR_MAXROOTS];
      const int n = polar_roots(B, cond, sm, mid - half, 2.0 * half, 24, rp,
                                rgm, evals);
      if (n < 0) return n;
      int ia = -1, ib = -1;
      for (int l = 0; l < n; l++)
        if (ia < 0 || ang_dist(rp[l], pa) < ang_dist(rp[ia], pa)) ia = l;
      for (int l = 0; l < n; l++)
        if (l != ia && (ib < 0 || ang_dist(rp[l], pb) < ang_dist(rp[ib], pb)))
          ib = l;
      if (ib < 0) { /* the fold lies further out */
        s_in = sm;
        missed = 1;
        continue;
      }
      if (rgm[ia] < 1.0 && !(rgm[ib] < 1.0)) { /* still across: inwards */
        s_out = sm;
        pa = rp[ia];
        pb = rp[ib];
        continue;
      }
      /* both below: the crossing is on pb's branch between sm and s_out;
       * both above: on pa's */
      const int below = rgm[ia] < 1.0;
      *s_at = s_out;
      int st = below ? polar_branch_bisect(B, cond, sm, rp[ib], s_out, pb,
                                           win, s_at, &p[0], evals)
                     : polar_branch_bisect(B, cond, s_out, pa, sm, rp[ia],
                                           win, s_at, &p[0], evals);
      p[1] = p[0];
      return st;
    }
    const double s_next = fmin(polar_level(POLAR_LEVELS - 1),
                               fmax(0.0, s_in - 2.0 * d));
    if (missed || s_next == s_in) break;
    s_out = s_in;
    s_in = s_next;
  }
  *s_at = s_out;
  p[0] = pa;
  p[1] = pb;
  return 0;
}

/* The coupled iteration (E2) from the journal at (s, phi) of the polar
 * search. Returns its status (the message cleared on failure). */
static int polar_newton(tpjb_bearing *B, tpjb_ctx *ctx, double s, double ph,
                        int *iters, double *rnorm, long *evals) {
  const double e = s * polar_reach(B, ph);
  B->journal[0] = e * cos(ph);
  B->journal[1] = e * sin(ph);
  tpjb__eq_build_map(B);
  int it = 0;
  double rn = INFINITY;
  int st = tpjb__eq_newton(B, ctx, B->c.solver.tol, B->c.solver.max_iter, 1, NULL, &it,
                  &rn, evals);
  *iters += it;
  *rnorm = rn;
  if (st != 0 && st != TPJB_ERR_NOMEM) tpjb_ctx_clear(ctx);
  return st;
}

/* The polar search above; returns 0 (converged, the state set), a
 * TPJB_ERR_NO_SOLUTION with the reason, or TPJB_ERR_NOT_CONVERGED. */
int tpjb__eq_polar_solve(tpjb_bearing *B, tpjb_ctx *ctx, int *iters,
                       double *rnorm, long *evals) {
  const tpjb_case *c = &B->c;
  const double *W = c->operating.load;
  const double Wn = hypot(W[0], W[1]);
  tpjb_pad_conditions cond;
  tpjb__eq_conditions(B, &cond);
  double phi[POLAR_MAXLEVELS][POLAR_MAXROOTS], g[POLAR_MAXLEVELS][POLAR_MAXROOTS];
  double lv[POLAR_MAXLEVELS]; /* the rungs' closing fractions, ascending */
  int nr[POLAR_MAXLEVELS];
  double gmax = 0.0, gmin = INFINITY;
  int n_roots = 0, nlev = POLAR_LEVELS;
  const double wmatch = TPJB_PI / 4.0; /* the same branch on the next rung */
  B->journal_fixed = 0;
  tpjb__eq_build_map(B);
  for (int k = 0; k < POLAR_LEVELS; k++) {
    lv[k] = polar_level(k);
    const int n = polar_roots(B, &cond, lv[k], 0.0, 2.0 * TPJB_PI,
                              POLAR_NPHI, phi[k], g[k], evals);
    if (n < 0) return n;
    nr[k] = n;
  }
  /* a root without a partner on the neighbouring rung is normal at a fold
   * (they come in pairs); an odd count means a branch moved more than
   * wmatch between the rungs (the force turning fast as the film closes)
   * or ended there: a rung is inserted halfway (at most
   * POLAR_MAXLEVELS - POLAR_LEVELS of them) until the branches match */
  for (int k = 0; k + 1 < nlev && nlev < POLAR_MAXLEVELS;) {
    if (!polar_odd((const double (*)[POLAR_MAXROOTS])phi, nr, k, wmatch) ||
        !(lv[k + 1] - lv[k] > 1e-9 * lv[k + 1])) {
      k++;
      continue;
    }
    memmove(lv + k + 2, lv + k + 1, sizeof lv[0] * (size_t)(nlev - k - 1));
    memmove(phi + k + 2, phi + k + 1, sizeof phi[0] * (size_t)(nlev - k - 1));
    memmove(g + k + 2, g + k + 1, sizeof g[0] * (size_t)(nlev - k - 1));
    memmove(nr + k + 2, nr + k + 1, sizeof nr[0] * (size_t)(nlev - k - 1));
    nlev++;
    lv[k + 1] = 0.5 * (lv[k] + lv[k + 2]);
    const int n = polar_roots(B, &cond, lv[k + 1], 0.0, 2.0 * TPJB_PI,
                              POLAR_NPHI, phi[k + 1], g[k + 1], evals);
    if (n < 0) return n;
    nr[k + 1] = n;
  }
  for (int k = 0; k < nlev; k++) {
    n_roots += nr[k];
    for (int m = 0; m < nr[k]; m++) {
      gmax = fmax(gmax, g[k][m]);
      gmin = fmin(gmin, g[k][m]);
    }
  }
  /* brackets along the branches, lowest s first, then Newton */
  const double win = 3.0 * 2.0 * TPJB_PI / POLAR_NPHI;
  int crossing = 0; /* a branch may pass through |F| = |W| */
  int n_tried = 0, n_lone = 0, n_fold = 0, n_low = 0;
  double glo = 0.0, ghi = INFINITY; /* the largest below, least above 1 */
  for (int k = 0; k < nlev; k++)
    for (int m = 0; m < nr[k]; m++) {
      if (g[k][m] < 1.0) glo = fmax(glo, g[k][m]);
      else ghi = fmin(ghi, g[k][m]);
    }
  /* a branch above the load on the lowest rung may cross it below
   * (nearer the centre): no conclusion there */
  for (int m = 0; m < nr[0]; m++)
    if (g[0][m] >= 1.0) {
      crossing = 1;
      n_low++;
    }
  for (int k = 0; k + 1 < nlev; k++) {
    /* roots without a partner on the other rung were born (or end) in a
     * fold between the rungs, in pairs of neighbours: a pair across 1
     * passes through the load's magnitude on its fold */
    for (int side = 0; side < 2; side++) {
      const int ka = side ? k + 1 : k, kb = side ? k : k + 1;
      int lone[POLAR_MAXROOTS], nl = 0;
      for (int m = 0; m < nr[ka]; m++)
        if (polar_partner((const double (*)[POLAR_MAXROOTS])phi, nr, ka, m,
                          kb, wmatch) < 0)
          lone[nl++] = m;
      if (nl % 2) { /* not in pairs: no conclusion */
        crossing = 1;
        n_lone++;
      }
      for (int l = 0; l < nl; l++)
        for (int q = l + 1; q < nl; q++)
          if ((g[ka][lone[l]] < 1.0) != (g[ka][lone[q]] < 1.0)) {
            /* a fold across the load's magnitude, followed to where it
             * passes through it; Newton from there */
            crossing = 1;
            n_fold++;
            const int lo = g[ka][lone[l]] < 1.0 ? lone[l] : lone[q];
            const int hi = lo == lone[l] ? lone[q] : lone[l];
            double s_at, pf[2];
            int st = polar_fold_bisect(B, &cond, lv[kb], lv[ka], phi[ka][lo],
                                       phi[ka][hi], win, &s_at, pf, evals);
            if (st < 0) return st;
            for (int r = 0; r < (pf[1] == pf[0] ? 1 : 2); r++) {
              st = polar_newton(B, ctx, s_at, pf[r], iters, rnorm, evals);
              if (st == 0 || st == TPJB_ERR_NOMEM) return st;
            }
          }
    }
    for (int m = 0; m < nr[k + 1]; m++) {
      /* the same branch on rung k, its force across the load's magnitude
       * between the rungs (rising towards the closed film, or falling
       * where the film does not close and the journal moves away) */
      const int j = polar_partner((const double (*)[POLAR_MAXROOTS])phi, nr,
                                  k + 1, m, k, wmatch);
      if (j < 0 || (g[k][j] < 1.0) == (g[k + 1][m] < 1.0)) continue;
      crossing = 1;
      n_tried++;
      const int up = g[k][j] < 1.0; /* below the load on the inner rung */
      double s_at, p_at;
      int st = polar_branch_bisect(B, &cond, lv[up ? k : k + 1],
                                   up ? phi[k][j] : phi[k + 1][m],
                                   lv[up ? k + 1 : k],
                                   up ? phi[k + 1][m] : phi[k][j], win, &s_at,
                                   &p_at, evals);
      if (st < 0) return st;
      st = polar_newton(B, ctx, s_at, p_at, iters, rnorm, evals);
      if (st == 0 || st == TPJB_ERR_NOMEM) return st;
    }
  }
  /* a branch above the load on the outermost rung in a direction where
   * the film does not close within POLAR_DMAX clearances may cross it
   * further out: no equilibrium within that reach */
  int n_far = 0;
  double gfar = INFINITY;
  for (int m = 0; m < nr[nlev - 1]; m++)
    if (g[nlev - 1][m] >= 1.0 &&
        polar_reach(B, phi[nlev - 1][m]) >= POLAR_DMAX * c->bearing.pads[0].Cp) {
      n_far++;
      gfar = fmin(gfar, g[nlev - 1][m]);
    }
  if (!crossing && n_far)
    return TPJB_ERROR(
        ctx, TPJB_ERR_NO_SOLUTION,
        "no equilibrium within %g clearances of the bearing centre: where "
        "the film force opposes the load it still carries more than the "
        "%.4g N load (at least %.4g N) with the journal that far from the "
        "arc, where the film does not close (the film does not hold the "
        "journal within the thin film's range; %d x %d cells per pad)",
        POLAR_DMAX, Wn, gfar * Wn, c->mesh.nx, c->mesh.nz);
  if (!crossing) {
    char below[96] = "none", above[96] = "none";
    if (glo > 0.0)
      snprintf(below, sizeof below, "at most %.4g N", glo * Wn);
    if (isfinite(ghi))
      snprintf(above, sizeof above, "at least %.4g N", ghi * Wn);
    return TPJB_ERROR(
        ctx, TPJB_ERR_NO_SOLUTION,
        "no equilibrium on this mesh: %s; the journal positions where the "
        "film force opposes the load (%d found: %d eccentricities from 1/%d "
        "to 1 - 2^-%d of the journal's travel to the closed film, at most "
        "%g clearances, each scanned at %d attitudes) lie on branches whose "
        "force stays below the %.4g N load (%s) or above it (%s), none "
        "passing through it (%d x %d cells per pad)",
        n_roots == 0 ? "the film force opposes the load nowhere"
        : !isfinite(ghi) ? "load beyond the film's capacity"
                         : "the film force has the load's direction only "
                           "where it is not the load's magnitude",
        n_roots, nlev, 1 << POLAR_LOW, POLAR_TOP + 1, POLAR_DMAX, POLAR_NPHI, Wn,
        below, above, c->mesh.nx, c->mesh.nz);
  }
  return TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                    "polar search (fixed geometry, %d positions where the "
                    "film force opposes the load, carrying %.4g to %.4g of "
                    "it): the iteration from %d crossings of the load's "
                    "magnitude and %d fold pairs across it did not "
                    "converge%s%s", n_roots, gmin, gmax, n_tried, n_fold,
                    n_lone ? "; a branch ends between rungs (no "
                             "conclusion)" : "",
                    n_low ? "; a branch carries more than the load on the "
                            "innermost rung (no conclusion)" : "");
}
