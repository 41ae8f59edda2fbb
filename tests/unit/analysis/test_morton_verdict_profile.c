/* The Morton verdict along a speed profile (docs/theory/morton.md M12,
 * tpjb__morton_verdict_profile) on manufactured series of the synchronous
 * temperature vector T~(t):
 *   1. the speed constant over the last third (the ramp earlier) or no
 *      speed series: the single-speed verdict, field for field;
 *   2. a ramp inside the last third and a plateau longer than the time
 *      constant: the fit over the plateau alone recovers the plateau's
 *      manufactured rate and turning (before it the series grows at
 *      another rate, which the last third's fit would mix in);
 *   3. the plateau shorter than the time constant: undecided, the reason
 *      says so, nothing fitted. */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "analysis/morton_loop.h"
#include "test.h"

enum { N = 80 };
static double t[N], z[2 * N], rpm[N];

/* rows every 1 to 3 s; 6000 rpm to t_r, a ramp of 5 s to 8000 rpm, held.
 * T~ grows at s1 before the plateau, then B e^{s2 (t - t_p)} about a new
 * fixed point (continuous at the plateau's start t_p = t_r + 5). Returns
 * the rows. */
static long series(double t_r, double complex s1, double complex s2) {
  const double tp = t_r + 5.0;
  const double complex A = 0.1 + 0.05 * I, B1 = 0.01;
  const double complex zp = A + B1 * cexp(s1 * tp), B2 = 0.02 * I;
  double tt = 0.0;
  long n = 0;
  for (int k = 0; k < N; k++) {
    t[k] = tt;
    rpm[k] = tt <= t_r ? 6000.0 : tt >= tp ? 8000.0 : 6000.0 + 400.0 * (tt - t_r);
    const double complex v = tt < tp ? A + B1 * cexp(s1 * tt)
                                     : zp - B2 + B2 * cexp(s2 * (tt - tp));
    z[2 * k] = creal(v);
    z[2 * k + 1] = cimag(v);
    n++;
    if (tt >= 150.0) break;
    double h = 1.0 + 0.025 * k;
    /* the rows land on the ramp's corners (the stepper's rule, §4) */
    if (tt < t_r && tt + h > t_r) h = t_r - tt;
    else if (tt < tp && tt + h > tp) h = tp - tt;
    tt += h;
  }
  return n;
}

static int same(const tpjb_io_transient_morton *a, const tpjb_io_transient_morton *b) {
  const int nan_eq = (isnan(a->growth_rate) && isnan(b->growth_rate)) ||
                     a->growth_rate == b->growth_rate;
  return a->verdict == b->verdict && !strcmp(a->reason, b->reason) && nan_eq &&
         a->fit_from == b->fit_from && a->fit_to == b->fit_to &&
         a->fit_points == b->fit_points && a->change == b->change;
}

int main(void) {
  tpjb_io_transient_morton v, w;
  const double complex s1 = 0.03 + 0.1 * I, s2 = -0.05 + 0.2 * I;
  /* 1. the ramp at 20-25 s: the last third (from 100 s) at one speed */
  long n = series(20.0, s1, s2);
  CHECK(t[n - 1] >= 150.0 && n < N);
  memset(&v, 0, sizeof v);
  memset(&w, 0, sizeof w);
  tpjb__morton_verdict_profile(n, t, z, rpm, 1.0 / 3.0, 31.0, &v);
  tpjb__morton_verdict(n, t, z, 1.0 / 3.0, &w);
  CHECK(same(&v, &w));
  CHECK(v.verdict == TPJB_IO_MORTON_STABLE);
  CHECK_CLOSE(v.growth_rate, creal(s2), 5e-2, 0.0);
  memset(&v, 0, sizeof v);
  tpjb__morton_verdict_profile(n, t, z, NULL, 1.0 / 3.0, 31.0, &v);
  CHECK(same(&v, &w));
  /* 2. the ramp at 100-105 s, inside the last third; the plateau 45 s */
  n = series(100.0, s1, s2);
  long kp = 0;
  while (rpm[kp] != 8000.0) kp++;
  CHECK(t[kp] == 105.0);
  memset(&v, 0, sizeof v);
  tpjb__morton_verdict_profile(n, t, z, rpm, 1.0 / 3.0, 31.0, &v);
  printf("plateau fit: %s; rate %.5g 1/s, %.5g rad/s (+- %.2g), from %g s, %ld points\n",
         v.reason, v.growth_rate, v.phase_drift, v.growth_rate_error, v.fit_from,
         v.fit_points);
  CHECK(v.verdict == TPJB_IO_MORTON_STABLE);
  CHECK(strstr(v.reason, "the last plateau (8000 rpm): converging") == v.reason);
  CHECK(v.fit_from == 105.0 && v.fit_to == t[n - 1]);
  CHECK(v.fit_points == n - 1 - kp);
  /* the chord's derivative at the midpoints (steps 2.6 to 3 s here,
   * |s h / 2| <= 0.16): the fitted rate within 2 % */
  CHECK_CLOSE(v.growth_rate, creal(s2), 2e-2, 0.0);
  CHECK_CLOSE(v.phase_drift, cimag(s2), 2e-2, 0.0);
  /* the last third's fit mixes the 6000 rpm growth in: not the plateau's */
  memset(&w, 0, sizeof w);
  tpjb__morton_verdict(n, t, z, 1.0 / 3.0, &w);
  printf("the last third instead: %s (rate %.5g)\n", w.reason, w.growth_rate);
  CHECK(!(fabs(w.growth_rate - creal(s2)) < 0.2 * fabs(creal(s2))));
  /* 3. the plateau (45 s) shorter than a time constant of 60 s */
  memset(&v, 0, sizeof v);
  tpjb__morton_verdict_profile(n, t, z, rpm, 1.0 / 3.0, 60.0, &v);
  printf("short plateau: %s\n", v.reason);
  CHECK(v.verdict == TPJB_IO_MORTON_UNDECIDED);
  CHECK(strstr(v.reason, "the speed changes in the last third") == v.reason);
  CHECK(strstr(v.reason, "shorter than the journal's n = 1 time constant 60 s") != NULL);
  CHECK(v.fit_points == 0 && isnan(v.growth_rate) && isnan(v.phase_drift));
  return test_report("test_morton_verdict_profile");
}
