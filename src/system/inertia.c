/* tpjb system: mass properties of a pad about its pivot.  overview.md §6;
 * docs/theory/coefficients.md eq. D5-D8.
 *
 * The pad is an annular sector, radii r1 = R + C_p (face) to r2 = r1 + t_p
 * (back, where the pivot sits: r2 = R_piv, the tilt lever of film.h),
 * angles psi = phi - theta_p in [a, b] measured from the pivot, axial
 * length L, density rho. With the pivot P = r2 e_r(theta_p), a tilt delta
 * rotates the pad about P by s_dir delta (film.md F1: a positive tilt
 * closes the trailing edge in both rotation directions), a pivot
 * deflection u translates it along e_r(theta_p) and a pitch chi rotates it
 * about e_t(theta_p) through P. Kinetic energy
 *   T = m u'^2/2 + m_tp u' delta' + J_tilt delta'^2/2 + J_pitch chi'^2/2
 * with (rho L times the area integrals)
 *   m       = rho L (b - a)(r2^2 - r1^2)/2
 *   J_tilt  = int rho |r - P|^2 dV
 *   J_pitch = int rho ((r - P).e_r(theta_p))^2 dV + m L^2/12
 *   m_tp    = -s_dir int rho (r - P).e_t(theta_p) dV
 * (pitch is decoupled from tilt and deflection by the mid-plane symmetry
 * of the pad). Written without cancellation (a thin pad on a large radius
 * would lose every digit to r2^2 - 2 r r2 cos(psi) + r^2): with u = r2 - r
 * and 1 - cos(psi) = 2 sin^2(psi/2),
 *   |r - P|^2 = u^2 + 2 r r2 (1 - cos psi),
 *   ((r - P).e_r)^2 = (u + r (1 - cos psi))^2,
 * the radial integrals are polynomials in t and the angular ones,
 * int 2 sin^2(psi/2) and int 4 sin^4(psi/2) over [a, b], are done by
 * 16-point Gauss-Legendre quadrature (exact to round-off for these smooth
 * integrands on at most 2 pi). */
#include <math.h>

#include "tpjb/system.h"

/* int_a^b 2 sin^2(psi/2) dpsi and int_a^b 4 sin^4(psi/2) dpsi */
static void angular(double a, double b, double *G1, double *G2) {
  static const double x[8] = {0.0950125098376374, 0.2816035507792589,
                              0.4580167776572274, 0.6178762444026438,
                              0.7554044083550030, 0.8656312023878318,
                              0.9445750230732326, 0.9894009349916499};
  static const double w[8] = {0.1894506104550685, 0.1826034150449236,
                              0.1691565193950025, 0.1495959888165767,
                              0.1246289712555339, 0.0951585116824928,
                              0.0622535239386479, 0.0271524594117541};
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  double s1 = 0.0, s2 = 0.0;
  for (int k = 0; k < 8; k++)
    for (int sg = -1; sg <= 1; sg += 2) {
      double q = sin(0.5 * (c + sg * h * x[k]));
      s1 += w[k] * 2.0 * q * q;
      s2 += w[k] * 4.0 * q * q * q * q;
    }
  *G1 = h * s1;
  *G2 = h * s2;
}

void tpjb_system_pad_inertia(const tpjb_pad_params *pp, double R, double L,
                             int direction, tpjb_pad_inertia *out) {
  const double beta = pp->arc, t = pp->thickness;
  const double r1 = R + pp->Cp, r2 = r1 + t;
  const int s = direction >= 0 ? 1 : -1;
  /* pad centre minus pivot angle: s (1/2 - offset) beta */
  const double dc = s * (0.5 - pp->offset) * beta;
  const double rho = pp->density;
  const double A = 0.5 * beta * t * (r1 + r2);                       /* area */
  const double R3 = t * (r2 * r2 + r2 * r1 + r1 * r1) / 3.0;         /* int r^2 dr */
  const double R4 = 0.25 * t * (r1 + r2) * (r1 * r1 + r2 * r2);      /* int r^3 dr */
  const double T1 = t * t * t * (r2 / 3.0 - 0.25 * t);               /* int u^2 r dr */
  const double P1 = t * t * (0.5 * r2 * r2 - 2.0 * r2 * t / 3.0 + 0.25 * t * t); /* int u r^2 dr */
  double G1, G2;
  angular(dc - 0.5 * beta, dc + 0.5 * beta, &G1, &G2);
  const double S2 = 2.0 * R3 * sin(dc) * sin(0.5 * beta); /* int r sin(psi) dA */
  double m = rho * L * A;
  double Jt = rho * L * (beta * T1 + 2.0 * r2 * R3 * G1);
  double Jp = rho * L * (beta * T1 + 2.0 * P1 * G1 + R4 * G2) + m * L * L / 12.0;
  double mtp = -s * rho * L * S2 + 0.0; /* + 0.0: no -0 in outputs */
  if (pp->mass > 0.0 && m > 0.0) { /* given mass: scale the geometry */
    double f = pp->mass / m;
    m = pp->mass;
    Jt *= f;
    Jp *= f;
    mtp *= f;
  }
  out->m = m;
  out->J_tilt = Jt;
  out->J_pitch = Jp;
  out->m_tp = mtp;
}
