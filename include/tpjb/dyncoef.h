/* tpjb dyncoef: dynamic coefficients of a bearing about its static
 * equilibrium, and the stability of a rigid symmetric rotor on two such
 * bearings.  overview.md §8.2, §8.4; docs/theory/coefficients.md.
 *
 * Full matrices (eq. D1-D3): with q the degrees of freedom of the bearing
 * (journal X, Y and, for every loaded tilting pad, its tilt, its pivot
 * deflection when the pivot is flexible and its pitch when enabled), the
 * linearized film and pivot forces about the equilibrium are
 *
 *     dF = -K dq - C dq/dt,   K = -dF/dq (+ pivot stiffness),  C = -dF/dqdot
 *
 * from the Reynolds sensitivities of the equilibrium's factorization: the
 * Jacobians of the bearing system's residual (system.h,
 * tpjb_system_residual, the one the static equilibrium solves). With the
 * pad inertia M (mass and moments of inertia about the pivot) the bearing's
 * equations of motion are M q'' + C q' + K q = f (journal rows of M are 0:
 * the rotor adds its mass).
 *
 * Reduced 2x2 impedance at the whirl frequency Omega (eq. D4):
 *
 *   Z(Omega) = K_jj + i Omega C_jj - (K_jp + i Omega C_jp)
 *              (K_pp + i Omega C_pp - Omega^2 M_pp)^-1 (K_pj + i Omega C_pj)
 *   K_red = Re Z,  C_red = Im Z / Omega   (Omega = 0: C_red = dZ/d(i Omega))
 *
 * At THD and TEHD the temperature field of the equilibrium is frozen in the
 * perturbation (the film viscosity does not respond to the motion).
 *
 * Units SI; matrices row-major with leading dimension n (K[i * n + j] =
 * K_ij: force on DOF i per unit displacement of DOF j). All state is
 * explicit: the functions read the bearing's current equilibrium and write
 * caller-owned structs; no allocation except the eigenvalue workspaces of
 * the stability functions (through the context's allocator). */
#ifndef TPJB_DYNCOEF_H
#define TPJB_DYNCOEF_H

#include "tpjb/bearing.h"
#include "tpjb/core.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TPJB_DYNCOEF_MAX_DOFS (2 + 3 * TPJB_MAX_PADS)

/* Kind of a degree of freedom: tpjb_dof_kind of system.h (TPJB_DOF_X,
 * TPJB_DOF_Y, TPJB_DOF_TILT, TPJB_DOF_PIVOT, TPJB_DOF_PITCH). */

typedef struct {
  int pad_inertia;      /* 1 (default): pad mass and moments of inertia in
                           M; 0: massless pads (M = 0) */
  double J_tilt[TPJB_MAX_PADS];  /* kg m^2 about the pivot; 0 (default):
                                    from the geometry (tpjb_dyncoef_pad_inertia) */
  double J_pitch[TPJB_MAX_PADS]; /* kg m^2 about the pivot's tangential axis;
                                    0: from the geometry */
  double unloaded_tol;  /* a tilting pad whose radial film force is below
                           this fraction of max(largest pad force, |load|)
                           is unloaded and left out (its tilt has no
                           stiffness); default 1e-7, as the equilibrium */
} tpjb_dyncoef_params;

void tpjb_dyncoef_params_default(tpjb_dyncoef_params *p);

/* Full coefficient matrices at an equilibrium. Large (about 60 kB): keep
 * it on the heap. */
typedef struct {
  int n;                                 /* degrees of freedom, >= 2 */
  tpjb_dof_kind kind[TPJB_DYNCOEF_MAX_DOFS];
  int pad[TPJB_DYNCOEF_MAX_DOFS];        /* 0-based pad, -1 for X and Y */
  char name[TPJB_DYNCOEF_MAX_DOFS][16];  /* "X", "Y", "pad1.tilt",
                                            "pad1.pivot", "pad1.pitch" */
  double K[TPJB_DYNCOEF_MAX_DOFS * TPJB_DYNCOEF_MAX_DOFS]; /* N/m, N/rad, N m/m, N m/rad */
  double C[TPJB_DYNCOEF_MAX_DOFS * TPJB_DYNCOEF_MAX_DOFS]; /* K units times s */
  double M[TPJB_DYNCOEF_MAX_DOFS * TPJB_DYNCOEF_MAX_DOFS]; /* kg, kg m, kg m^2 */
  double speed;            /* journal speed omega at the equilibrium, rad/s */
  int direction;           /* +1 ccw, -1 cw */
  tpjb_level level;        /* THD/TEHD: temperature frozen in the perturbation */
  int n_pads;
  int pad_dropped[TPJB_MAX_PADS];  /* 1: tilting pad unloaded, its DOFs left out */
  double pad_mass[TPJB_MAX_PADS];  /* kg (tilting pads) */
  double pad_J_tilt[TPJB_MAX_PADS], pad_J_pitch[TPJB_MAX_PADS]; /* kg m^2 */
  double pad_m_tilt_pivot[TPJB_MAX_PADS]; /* kg m, tilt-pivot coupling of M */
  long factorizations;     /* Reynolds factorizations of this computation */
  double time;             /* s wall */
} tpjb_dyncoef_full;

/* Reduced coefficients at one whirl frequency. */
typedef struct {
  double Omega;            /* whirl frequency, rad/s (>= 0) */
  double K[2][2];          /* N/m, [row X|Y][col X|Y] = Re Z */
  double C[2][2];          /* N s/m, Im Z / Omega */
  double Z_re[2][2], Z_im[2][2]; /* Z(Omega), N/m */
} tpjb_dyncoef_reduced;

/* Mass properties of a pad about its pivot from the geometry: an annular
 * sector of arc beta, inner radius R + C_p, outer radius R + C_p + t_p,
 * axial length L, density rho (the curvature centre taken at the bearing
 * centre: the preload offset m C_p << R is neglected), pivot on the back
 * at the pivot angle. mass > 0 in pp: the geometric inertias are scaled by
 * mass / (geometric mass). Outputs (any may be NULL): m (kg), J_tilt
 * (about the pivot, axis +Z, kg m^2), J_pitch (about the tangential axis
 * through the pivot, kg m^2), m_tp (tilt-pivot coupling, kg m:
 * kinetic energy T = m u'^2/2 + m_tp u' delta' + J_tilt delta'^2/2;
 * 0 for a centred pivot). docs/theory/coefficients.md eq. D5-D8. */
void tpjb_dyncoef_pad_inertia(const tpjb_pad_params *pp, double R, double L,
                              int direction, double *m, double *J_tilt,
                              double *J_pitch, double *m_tp);

/* Full K, C, M at the bearing's current state, which must be a converged
 * static equilibrium (tpjb_bearing_solve_static); p NULL = defaults.
 * Re-evaluates every pad once (one Reynolds solve from the equilibrium's
 * cavitated set plus one sensitivity solve per degree of freedom for K and
 * for C). Returns TPJB_SUCCESS or the pad evaluation's error. */
int tpjb_dyncoef_compute(tpjb_bearing *b, const tpjb_dyncoef_params *p,
                         tpjb_dyncoef_full *out, tpjb_ctx *ctx);

/* Reduced coefficients at the whirl frequency Omega (rad/s, >= 0; the
 * synchronous value is f->speed). TPJB_ERR_SINGULAR when a pad block
 * K_pp + i Omega C_pp - Omega^2 M_pp is singular (message names the pad). */
int tpjb_dyncoef_reduce(const tpjb_dyncoef_full *f, double Omega,
                        tpjb_dyncoef_reduced *out, tpjb_ctx *ctx);

/* Reduced impedance at a complex s = s_re + i s_im (Laplace variable):
 *   Z(s) = K_jj + s C_jj - (K_jp + s C_jp)(K_pp + s C_pp + s^2 M_pp)^-1 (K_pj + s C_pj)
 * (Z(i Omega) is tpjb_dyncoef_reduce's Z). Z_re, Z_im: 2x2, N/m. */
int tpjb_dyncoef_impedance(const tpjb_dyncoef_full *f, double s_re,
                           double s_im, double Z_re[2][2], double Z_im[2][2],
                           tpjb_ctx *ctx);

/* Speed table entry: change the bearing's speed (rad/s) keeping the rest
 * of its operating point, re-solve the equilibrium warm-started from the
 * current state, and compute the full coefficients. res and f are filled
 * (f only on a converged solve). Returns the static solve's status or the
 * coefficient computation's. */
int tpjb_dyncoef_at_speed(tpjb_bearing *b, double speed,
                          const tpjb_dyncoef_params *p,
                          tpjb_bearing_result *res, tpjb_dyncoef_full *f,
                          tpjb_ctx *ctx);

/* Lund's whirl frequency ratio of the 2x2 (K, C) of z (the threshold of a rigid
 * rotor on these coefficients: det(K - m nu^2 + i nu C) = 0):
 *   K_eq = (Kxx Cyy + Kyy Cxx - Kxy Cyx - Kyx Cxy) / (Cxx + Cyy)
 *   nu^2 = ((K_eq - Kxx)(K_eq - Kyy) - Kxy Kyx) / (Cxx Cyy - Cxy Cyx)
 * returns nu / speed (NAN when nu^2 < 0: no threshold), and K_eq (N/m) and
 * the threshold mass K_eq / nu^2 (kg) when not NULL. */
double tpjb_dyncoef_whirl_ratio(const tpjb_dyncoef_reduced *z, double speed,
                                double *K_eq, double *critical_mass);

/* ---- Rigid symmetric rotor (overview.md §8.4) ----------------------------
 *
 * A rigid rotor symmetric about its mid-span on two identical bearings,
 * cylindrical (translational) modes: each bearing carries half the rotor,
 * m_b = m/2 (for a horizontal rotor with bearing load W, m = 2 W/g). The
 * conical modes need the rotor's transverse inertia and are not treated.
 * State space of the bearing's full degrees of freedom (journal with m_b,
 * pads with their inertia) [x; v]' = A [x; v], generalized eigenproblem
 * [[I, 0], [0, M]] s z = [[0, I], [-K, -C]] z solved with LAPACK dggev
 * (massless degrees of freedom give infinite eigenvalues, dropped). */

typedef struct {
  double re, im;           /* eigenvalue s, 1/s and rad/s; im >= 0 */
  double frequency_hz;     /* im / (2 pi) */
  double log_dec;          /* -2 pi re / im (INFINITY/-INFINITY for a
                              real root s < 0 / s > 0) */
  double damping_ratio;    /* -re / |s| */
  double journal_fraction; /* kinetic energy share of the journal in the
                              mode, [0, 1] (1 with massless pads) */
  double ellipticity;      /* journal orbit minor / major semi-axis, signed:
                              > 0 forward, < 0 backward (0: real root) */
  int whirl;               /* +1 forward (with the rotation), -1 backward,
                              0 real root or planar motion (|ellipticity|
                              < 0.01: the orbit is a line) */
} tpjb_mode;

#define TPJB_MAX_MODES (2 * TPJB_DYNCOEF_MAX_DOFS)

typedef struct {
  double mass;             /* rotor mass per bearing m_b, kg */
  double speed;            /* rad/s */
  int n_modes;             /* roots with im >= 0, by increasing im */
  tpjb_mode modes[TPJB_MAX_MODES];
  int n_zero;              /* roots at s = 0, counted with multiplicity:
                              |s| <= zero_tol. 1: a direction without
                              stiffness; 2: without stiffness and damping
                              (a free direction, s^2 = 0), e.g. the
                              horizontal of a two-pad bearing with pivots
                              on the load line */
  double zero_tol;         /* 1/s: 100 sqrt(N eps) |A|_F / |B|_F of the
                              balanced pencil (coefficients.md D10): roots
                              below it are not resolved from zero */
  int rotor_mode;          /* least damped oscillatory mode with journal
                              fraction >= 0.5 that does not whirl backward
                              (forward or planar), -1 if none */
  int backward_mode;       /* least damped backward one, -1 if none */
  double growth;           /* largest real part of the finite nonzero
                              roots, 1/s (> 0 unstable) */
  int stable;              /* growth < 0 */
  double whirl_ratio;      /* im / speed of the rotor mode (NAN if none) */
} tpjb_stability;

/* Eigenvalues of the full state space with rotor mass m_b per bearing. */
int tpjb_stability_full(const tpjb_dyncoef_full *f, double m_b,
                        tpjb_stability *out, tpjb_ctx *ctx);
/* The same with constant 2x2 coefficients (K, C) for the bearing (the
 * reduced-coefficient approach: z from tpjb_dyncoef_reduce); direction
 * +1 ccw, -1 cw (for the whirl sense). */
int tpjb_stability_reduced(const tpjb_dyncoef_reduced *z, double m_b,
                           double speed, int direction, tpjb_stability *out,
                           tpjb_ctx *ctx);
/* Reduced approach at the mode's own frequency: the whirl frequency Omega
 * at which the rotor mode of the reduced coefficients Z(Omega) whirls at
 * Omega itself: a root of im(Omega) - Omega on (0, max(4 speed,
 * 2 Omega_start)], the one nearest Omega_start when there are several
 * (pass e.g. the full state space's rotor frequency). *Omega gets it and
 * out the modes there; TPJB_ERR_NOT_CONVERGED when there is none (e.g. an
 * overdamped rotor). docs/theory/coefficients.md D11. */
int tpjb_stability_reduced_iterated(const tpjb_dyncoef_full *f, double m_b,
                                    double Omega_start, tpjb_stability *out,
                                    double *Omega, tpjb_ctx *ctx);

/* Onset speed of instability: the speed where the growth rate of the
 * rigid rotor on this bearing changes sign, over [speed_min, speed_max],
 * each equilibrium warm-started from the last one. Starting at the case's
 * speed (clamped into the range), the speed is stepped by factors of
 * `step` until the sign changes, then the root is refined by the Illinois
 * (safeguarded regula falsi) method on the growth rate / speed, to a
 * relative speed tolerance rel_tol. The load stays as in the case. */
typedef struct {
  double mass;             /* m_b per bearing, kg; 0: |load| / gravity */
  double gravity;          /* 9.80665 m/s^2 */
  double speed_min, speed_max; /* rad/s; 0: case speed / 20 and x 20 */
  double step;             /* 1.25 */
  double rel_tol;          /* 1e-4 */
  int max_evals;           /* 80 */
} tpjb_onset_params;

void tpjb_onset_params_default(tpjb_onset_params *p);

typedef struct {
  int found;               /* 1: onset bracketed and refined; 0: stable over
                              the range; -1: unstable over the range */
  double speed;            /* onset speed, rad/s (found = 1) */
  double whirl_ratio;      /* im / speed of the rotor mode at the onset */
  double whirl_ratio_coeffs; /* Lund's formula with the coefficients there */
  double eccentricity_ratio; /* of the equilibrium at the onset */
  double mass;             /* m_b used, kg */
  int evaluations;         /* equilibria solved */
  double speed_lo, speed_hi; /* final bracket, rad/s (stable, unstable) */
} tpjb_onset;

/* The bearing is left at the last evaluated speed; its operating point
 * (other than the speed) is unchanged. */
int tpjb_stability_onset(tpjb_bearing *b, const tpjb_dyncoef_params *dp,
                         const tpjb_onset_params *op, tpjb_onset *out,
                         tpjb_ctx *ctx);

#ifdef __cplusplus
}
#endif
#endif
