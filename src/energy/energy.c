/* tpjb energy: film energy equation on one pad.  overview.md §4,
 * docs/theory/energy.md (equations E1-E12 referenced below). */
#include "tpjb/energy.h"

#include <klu.h>
#include <math.h>
#include <string.h>

#include "energy_kernels.h"
#include "tpjb/film.h"

enum { SLOT_SELF, SLOT_W, SLOT_E, SLOT_S, SLOT_N, SLOT_COUNT };

struct tpjb_energy {
  tpjb_ctx *ctx;
  const tpjb_lubricant *lub;
  tpjb_energy_grid g;
  int nx, ny, nz, nc, nfx, nfz, ns; /* ns = nx ny unknowns per slice */
  double dx, dz, dxi;
  /* temperature and properties */
  double *T;              /* nc ny */
  double *fl, *cp, *kk;   /* fluidity 1/mu, c_p, k per cell-layer */
  double *rho_c, *a2c, *bcell, *i0c, *theta; /* cells */
  double *a2x, *bx, *rhox, *Px, *Cx;         /* x-faces (+ shapes nfx ny) */
  double *a2z, *rhoz, *Pz;                   /* z-faces (+ shapes nfz ny) */
  double *flf;            /* face fluidity work, ny */
  tpjb_energy_props props;
  /* flow work */
  double *mx, *mz, *mxi;  /* layer mass flows kg/s: nfx ny, nfz ny, nc (ny+1) */
  double *Gx, *Gz;        /* pressure gradients on faces */
  double *sx;             /* fill fraction of x-faces (cavitation) */
  /* slice systems */
  int *Ap, *Ai;           /* CSC pattern of a slice */
  int *pos;               /* ns SLOT_COUNT: index into Ax (-1 none) */
  int nnz;
  double *Ax;             /* nz nnz values (one matrix per slice) */
  double *rhs0;           /* nc ny: right-hand side without neighbours */
  double *cS, *cN;        /* nc ny: coefficients of the lagged z neighbours */
  double *dJ;             /* nc ny: journal-wall conductance of the layer */
  double *rIn, *rBack;    /* nc ny: coefficients of T_inlet, T_back */
  double *b, *Tn;         /* work: ns; the solved field (nc ny) */
  double *X, *XIn, *XBack;/* responses dT/dT_journal, dT/dT_inlet, dT/dT_back */
  double bT_in, bT_back, bT_J; /* boundary temperatures of Tn */
  int pending;            /* a solve not yet committed */
  klu_common common;
  klu_symbolic *symbolic;
  klu_numeric **numeric;  /* one per slice, or one reused (one_factor) */
  int one_factor;         /* slices without keep_factors */
  /* line solver (slices without kept factors, open x; energy.md §4):
   * per slice the west/east couplings and the Thomas factors of every
   * column's tridiagonal (across-film) block */
  int line;
  double *lw, *le, *tl, *tp, *tu; /* ns each */
  double *lwk, *lb, *lx;         /* 4 ns each: work, right-hand sides, x */
  long line_sweeps, line_fallbacks;
  double *dP;             /* nc: conductance of the first layer to the given
                             pad-face temperature (W/K) */
  long factorizations;
  double src;             /* dissipation of the pending solve, W */
  double *qpad, *Tface;   /* nc: heat flux into the pad (W/m^2) and the pad
                             face temperature (K, NAN adiabatic) of the last
                             commit */
};

void tpjb_energy_bc_default(tpjb_energy_bc *bc) {
  if (!bc) return;
  memset(bc, 0, sizeof *bc);
  bc->T_inlet = bc->T_back = bc->T_side = bc->T_journal = 313.15;
  bc->T_pad = NAN;
  bc->relax = 1.0;
  bc->cross_conduction = 1;
  bc->gs_tol = 1e-6;
  bc->gs_max = 200;
}

void tpjb_energy_destroy(tpjb_energy **e) {
  if (!e || !*e) return;
  tpjb_energy *E = *e;
  if (E->numeric) {
    for (int j = 0; j < E->nz; j++)
      if (E->numeric[j]) klu_free_numeric(&E->numeric[j], &E->common);
    tpjb_free(E->ctx, E->numeric);
  }
  if (E->symbolic) klu_free_symbolic(&E->symbolic, &E->common);
  void *arrays[] = {E->T,   E->fl,   E->cp,  E->kk,   E->rho_c, E->a2c,
                    E->bcell, E->i0c, E->theta, E->a2x, E->bx,  E->rhox,
                    E->Px,  E->Cx,   E->a2z, E->rhoz, E->Pz,    E->flf,
                    E->mx,  E->mz,   E->mxi, E->Gx,   E->Gz,    E->sx,
                    E->Ap,  E->Ai,   E->pos, E->Ax,   E->rhs0,  E->cS,
                    E->cN,  E->dJ,   E->b,   E->Tn,   E->X,     E->rIn,
                    E->rBack, E->XIn, E->XBack, E->qpad, E->Tface,
                    E->dP,  E->lw,   E->le,  E->tl,   E->tp,    E->tu,
                    E->lwk, E->lb,   E->lx};
  for (size_t k = 0; k < sizeof arrays / sizeof *arrays; k++)
    tpjb_free(E->ctx, arrays[k]);
  tpjb_free(E->ctx, E);
  *e = NULL;
}

const tpjb_energy_grid *tpjb_energy_grid_of(const tpjb_energy *e) {
  return &e->g;
}
const tpjb_energy_props *tpjb_energy_props_of(const tpjb_energy *e) {
  return &e->props;
}
const double *tpjb_energy_temperature(const tpjb_energy *e) { return e->T; }
const double *tpjb_energy_solved(const tpjb_energy *e) { return e->Tn; }
size_t tpjb_energy_size(const tpjb_energy *e) {
  return (size_t)e->nc * (size_t)e->ny;
}
int tpjb_energy_set_temperature(tpjb_energy *e, const double *T,
                                tpjb_ctx *ctx) {
  if (!e || !T)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "energy: NULL argument");
  const size_t nl = tpjb_energy_size(e);
  memcpy(e->T, T, nl * sizeof(double));
  return TPJB_SUCCESS;
}
void tpjb_energy_relax(tpjb_energy *e, double omega) {
  const size_t nl = tpjb_energy_size(e);
  for (size_t m = 0; m < nl; m++) e->T[m] += omega * (e->Tn[m] - e->T[m]);
}

/* Neighbour of slice unknown n = k + ny i in a slot, or -1. */
static int neighbour(const tpjb_energy *E, int n, int slot) {
  const int ny = E->ny, nx = E->nx;
  int k = n % ny, i = n / ny;
  switch (slot) {
  case SLOT_SELF: return n;
  case SLOT_W:
    if (i > 0) return n - ny;
    return E->g.periodic_x ? k + ny * (nx - 1) : -1;
  case SLOT_E:
    if (i < nx - 1) return n + ny;
    return E->g.periodic_x ? k : -1;
  case SLOT_S: return k > 0 ? n - 1 : -1;
  default: return k < ny - 1 ? n + 1 : -1;
  }
}

/* CSC pattern of the slice matrix (symmetric pattern: column m holds the
 * rows of m's neighbours) and the slot -> value index map. */
static int build_pattern(tpjb_energy *E) {
  const int ns = E->ns;
  int nnz = 0;
  E->Ap[0] = 0;
  for (int m = 0; m < ns; m++) {
    int rows[SLOT_COUNT], nr = 0;
    for (int s = 0; s < SLOT_COUNT; s++) {
      int r = neighbour(E, m, s);
      if (r < 0) continue;
      int dup = 0;
      for (int q = 0; q < nr; q++) dup |= rows[q] == r;
      if (!dup) rows[nr++] = r;
    }
    for (int a = 1; a < nr; a++) /* sort */
      for (int b = a; b > 0 && rows[b] < rows[b - 1]; b--) {
        int t = rows[b];
        rows[b] = rows[b - 1];
        rows[b - 1] = t;
      }
    for (int q = 0; q < nr; q++) E->Ai[nnz++] = rows[q];
    E->Ap[m + 1] = nnz;
  }
  E->nnz = nnz;
  /* A[n][m] for m = neighbour(n, slot) lives in column m at row n */
  for (int n = 0; n < ns; n++)
    for (int s = 0; s < SLOT_COUNT; s++) {
      int m = neighbour(E, n, s), at = -1;
      if (m >= 0)
        for (int q = E->Ap[m]; q < E->Ap[m + 1]; q++)
          if (E->Ai[q] == n) at = q;
      E->pos[n * SLOT_COUNT + s] = at;
    }
  return nnz;
}

int tpjb_energy_create(const tpjb_energy_grid *g, const tpjb_lubricant *lub,
                       tpjb_ctx *ctx, tpjb_energy **out) {
  if (!g || !lub || !out)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "energy: NULL argument");
  *out = NULL;
  int ny = g->form == TPJB_ENERGY_BULK ? 1 : g->ny;
  if (g->nx < 2 || g->nz < 1 || ny < 1 || !(g->lx > 0) || !(g->lz > 0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "energy: grid %d x %d x %d on %g x %g m is invalid",
                      g->nx, ny, g->nz, g->lx, g->lz);
  tpjb_energy *E = tpjb_calloc(ctx, 1, sizeof *E);
  if (!E) return TPJB_ERR_NOMEM;
  E->ctx = ctx;
  E->lub = lub;
  E->g = *g;
  E->g.ny = ny;
  E->nx = g->nx;
  E->ny = ny;
  E->nz = g->nz;
  E->nc = g->nx * g->nz;
  E->nfx = (g->nx + 1) * g->nz;
  E->nfz = g->nx * (g->nz + 1);
  E->ns = g->nx * ny;
  E->dx = g->lx / g->nx;
  E->dz = g->lz / g->nz;
  E->dxi = 1.0 / ny;
  E->one_factor = g->form == TPJB_ENERGY_SLICES && !g->keep_factors;
  E->line = E->one_factor && !g->periodic_x && ny > 1;
  const size_t nl = (size_t)E->nc * ny, nfxl = (size_t)E->nfx * ny,
               nfzl = (size_t)E->nfz * ny, nc = (size_t)E->nc;
  const size_t nfx = (size_t)E->nfx, nfz = (size_t)E->nfz, ns = (size_t)E->ns;
  int ok = 1;
#define ALLOC(p, n)                                                          \
  do {                                                                       \
    E->p = tpjb_calloc(ctx, (n), sizeof *E->p);                              \
    ok = ok && E->p;                                                         \
  } while (0)
  ALLOC(T, nl);
  ALLOC(fl, nl);
  ALLOC(cp, nl);
  ALLOC(kk, nl);
  ALLOC(rho_c, nc);
  ALLOC(a2c, nc);
  ALLOC(bcell, nc);
  ALLOC(i0c, nc);
  ALLOC(theta, nc);
  ALLOC(a2x, nfx);
  ALLOC(bx, nfx);
  ALLOC(rhox, nfx);
  ALLOC(Px, nfxl);
  ALLOC(Cx, nfxl);
  ALLOC(a2z, nfz);
  ALLOC(rhoz, nfz);
  ALLOC(Pz, nfzl);
  ALLOC(flf, 2 * (size_t)ny);
  ALLOC(mx, nfxl);
  ALLOC(mz, nfzl);
  ALLOC(mxi, nc * (size_t)(ny + 1));
  ALLOC(Gx, nfx);
  ALLOC(Gz, nfz);
  ALLOC(sx, nfx);
  ALLOC(Ap, ns + 1);
  ALLOC(Ai, ns * SLOT_COUNT);
  ALLOC(pos, ns * SLOT_COUNT);
  ALLOC(rhs0, nl);
  ALLOC(rIn, nl);
  ALLOC(rBack, nl);
  ALLOC(XIn, nl);
  ALLOC(XBack, nl);
  ALLOC(qpad, nc);
  ALLOC(dP, nc);
  ALLOC(Tface, nc);
  ALLOC(cS, nl);
  ALLOC(cN, nl);
  ALLOC(dJ, nl);
  ALLOC(b, ns);
  ALLOC(Tn, nl);
  ALLOC(X, nl);
  if (E->line) {
    ALLOC(lw, ns);
    ALLOC(le, ns);
    ALLOC(tl, ns);
    ALLOC(tp, ns);
    ALLOC(tu, ns);
    ALLOC(lwk, 4 * ns);
    ALLOC(lb, 4 * ns);
    ALLOC(lx, 4 * ns);
  }
  E->numeric = tpjb_calloc(ctx, (size_t)E->nz, sizeof *E->numeric);
  ok = ok && E->numeric;
#undef ALLOC
  if (!ok) {
    tpjb_energy_destroy(&E);
    return TPJB_ERR_NOMEM;
  }
  build_pattern(E);
  E->Ax = tpjb_calloc(ctx, (size_t)E->nnz * (size_t)E->nz, sizeof *E->Ax);
  if (!E->Ax) {
    tpjb_energy_destroy(&E);
    return TPJB_ERR_NOMEM;
  }
  klu_defaults(&E->common);
  E->symbolic = klu_analyze(E->ns, E->Ap, E->Ai, &E->common);
  if (!E->symbolic) {
    tpjb_energy_destroy(&E);
    return TPJB_ERROR(ctx, TPJB_ERR_INTERNAL, "energy: klu_analyze failed");
  }
  /* Numeric objects from a diagonally dominant model matrix: the solves
   * only refactorize (the upwind matrices are M-matrices, so diagonal
   * pivots stay stable). */
  for (int n = 0; n < E->ns; n++)
    for (int s = 0; s < SLOT_COUNT; s++) {
      int at = E->pos[n * SLOT_COUNT + s];
      if (at >= 0) E->Ax[at] = s == SLOT_SELF ? 8.0 : -1.0;
    }
  for (int j = 0; j < E->nz; j++) {
    E->numeric[j] = klu_factor(E->Ap, E->Ai, E->Ax, E->symbolic, &E->common);
    if (!E->numeric[j]) {
      tpjb_energy_destroy(&E);
      return TPJB_ERROR(ctx, TPJB_ERR_INTERNAL, "energy: klu_factor failed");
    }
    if (E->one_factor) break; /* slices are solved in turn */
  }
  E->props.a2x = E->a2x;
  E->props.bx = E->bx;
  E->props.rhox = E->rhox;
  E->props.a2z = E->a2z;
  E->props.rhoz = E->rhoz;
  E->props.a2c = E->a2c;
  E->props.bc = E->bcell;
  E->props.i0c = E->i0c;
  E->props.rhoc = E->rho_c;
  E->props.theta = E->theta;
  for (size_t c = 0; c < nc; c++) {
    E->theta[c] = 1.0;
    E->Tface[c] = NAN;
  }
  for (size_t f = 0; f < nfx; f++) E->sx[f] = 1.0;
  *out = E;
  tpjb_energy_set_uniform(E, 313.15, ctx);
  return TPJB_SUCCESS;
}

void tpjb_energy_set_uniform(tpjb_energy *E, double T, tpjb_ctx *ctx) {
  (void)ctx;
  const size_t nl = (size_t)E->nc * E->ny;
  for (size_t m = 0; m < nl; m++) E->T[m] = T;
  tpjb_energy_update_props(E, NULL);
}

/* Cells on the two sides of x-face (i, j) (-1 outside); periodic face nx
 * is face 0. */
static void xface_cells(const tpjb_energy *E, int i, int j, int *L, int *R) {
  const int nx = E->nx;
  int li = i - 1, ri = i;
  if (E->g.periodic_x) {
    if (li < 0) li = nx - 1;
    if (ri >= nx) ri = 0;
  }
  *L = li >= 0 ? li + nx * j : -1;
  *R = ri < nx ? ri + nx * j : -1;
}
static void zface_cells(const tpjb_energy *E, int i, int j, int *S, int *N) {
  *S = j > 0 ? i + E->nx * (j - 1) : -1;
  *N = j < E->nz ? i + E->nx * j : -1;
}

/* Face fluidity profile: mean of the adjacent cells' (one at a boundary). */
static void face_profile(const tpjb_energy *E, int a, int b, double *f) {
  const int ny = E->ny;
  for (int k = 0; k < ny; k++) {
    if (a >= 0 && b >= 0)
      f[k] = 0.5 * (E->fl[(size_t)a * ny + k] + E->fl[(size_t)b * ny + k]);
    else
      f[k] = E->fl[(size_t)(a >= 0 ? a : b) * ny + k];
  }
}

void tpjb_energy_update_props(tpjb_energy *E, const double *p) {
  const int ny = E->ny, nx = E->nx, nz = E->nz;
  for (int c = 0; c < E->nc; c++) {
    double pc = p ? p[c] : 0.0, rs = 0.0;
    for (int k = 0; k < ny; k++) {
      size_t m = (size_t)c * ny + k;
      double T = E->T[m];
      E->fl[m] = 1.0 / tpjb_lubricant_viscosity(E->lub, T, pc > 0 ? pc : 0.0,
                                                NULL, NULL);
      E->cp[m] = tpjb_lubricant_specific_heat(E->lub, T, NULL);
      E->kk[m] = tpjb_lubricant_conductivity(E->lub, T, NULL);
      rs += tpjb_lubricant_density(E->lub, T, NULL);
    }
    E->rho_c[c] = rs / ny;
    double I0, I1, I2;
    tpjb__layer_moments(E->fl + (size_t)c * ny, ny, &I0, &I1, &I2);
    E->a2c[c] = I2 - I1 * I1 / I0;
    E->bcell[c] = 1.0 - I1 / I0;
    E->i0c[c] = I0;
  }
  for (int j = 0; j < nz; j++)
    for (int i = 0; i <= nx; i++) {
      int f = i + (nx + 1) * j, L, R;
      xface_cells(E, i, j, &L, &R);
      face_profile(E, L, R, E->flf);
      double I0, I1, I2;
      tpjb__layer_moments(E->flf, ny, &I0, &I1, &I2);
      E->a2x[f] = I2 - I1 * I1 / I0;
      E->bx[f] = 1.0 - I1 / I0;
      E->rhox[f] = (L >= 0 && R >= 0) ? 0.5 * (E->rho_c[L] + E->rho_c[R])
                                      : E->rho_c[L >= 0 ? L : R];
      tpjb__layer_shapes(E->flf, ny, I0, I1, E->Px + (size_t)f * ny,
                         E->Cx + (size_t)f * ny);
    }
  for (int j = 0; j <= nz; j++)
    for (int i = 0; i < nx; i++) {
      int f = i + nx * j, S, N;
      zface_cells(E, i, j, &S, &N);
      face_profile(E, S, N, E->flf);
      double I0, I1, I2;
      tpjb__layer_moments(E->flf, ny, &I0, &I1, &I2);
      E->a2z[f] = I2 - I1 * I1 / I0;
      E->rhoz[f] = (S >= 0 && N >= 0) ? 0.5 * (E->rho_c[S] + E->rho_c[N])
                                      : E->rho_c[S >= 0 ? S : N];
      /* no Couette flow on z-faces: its shape goes to scratch */
      tpjb__layer_shapes(E->flf, ny, I0, I1, E->Pz + (size_t)f * ny,
                         E->flf + ny);
    }
}

/* Layer mass flows on the faces from the Reynolds face fluxes (E5), the
 * streamer fill fractions of cavitated cells (E6), and the flows across
 * the layer interfaces from continuity (E7). */
static void layer_flows(tpjb_energy *E, const tpjb_energy_flow *F, double U) {
  const int nx = E->nx, nz = E->nz, ny = E->ny;
  for (int j = 0; j < nz; j++)
    for (int i = 0; i <= nx; i++) {
      int f = i + (nx + 1) * j;
      double h = F->hx[f];
      double kx = tpjb__film_poiseuille(E->rhox[f] * E->a2x[f], h);
      double cx = tpjb__film_couette(E->rhox[f] * U * E->bx[f], h);
      /* q = -kx G + s cx, s = 1 but under JFO (the Couette share) */
      const double sf = F->fill_x ? F->fill_x[f] : 1.0;
      double G = (sf * cx - F->qx[f]) / kx;
      E->Gx[f] = G;
      double base = E->rhox[f] * h * E->dz;
      for (int k = 0; k < ny; k++) {
        size_t m = (size_t)f * ny + k;
        E->mx[m] = base * (G * h * h * E->Px[m] + sf * U * E->Cx[m]);
      }
    }
  for (int j = 0; j <= nz; j++)
    for (int i = 0; i < nx; i++) {
      int f = i + nx * j;
      double h = F->hz[f];
      double kz = tpjb__film_poiseuille(E->rhoz[f] * E->a2z[f], h);
      double G = (E->g.half && j == 0) ? 0.0 : -F->qz[f] / kz;
      E->Gz[f] = G;
      double base = E->rhoz[f] * h * E->dx;
      for (int k = 0; k < ny; k++) {
        size_t m = (size_t)f * ny + k;
        E->mz[m] = base * G * h * h * E->Pz[m];
      }
    }
  /* streamers (E6): the fill fractions of the cavitated cells, from the
   * Reynolds face fluxes (the same function as the friction's), limit the
   * layer outflows through their east faces */
  if (F->fill && F->fill_x) { /* JFO: solved, already in mx above */
    memcpy(E->theta, F->fill, sizeof(double) * (size_t)(nx * nz));
    memcpy(E->sx, F->fill_x, sizeof(double) * (size_t)E->nfx);
  } else {
    tpjb_film_fill_fraction(nx, nz, E->g.periodic_x, E->g.half, E->dx,
                            E->dz, F->qx, F->qz, F->cavitated, E->sx,
                            E->theta);
  }
  if (F->cavitated && !F->fill_x)
    for (int f = 0; f < E->nfx; f++)
      if (E->sx[f] != 1.0)
        for (int k = 0; k < ny; k++) E->mx[(size_t)f * ny + k] *= E->sx[f];
  /* continuity of each cell-layer: upward flow through its top (E7) */
  for (int j = 0; j < nz; j++)
    for (int i = 0; i < nx; i++) {
      int c = i + nx * j;
      int fw = i + (nx + 1) * j, fe = fw + 1, fs = i + nx * j, fn = fs + nx;
      double *v = E->mxi + (size_t)c * (ny + 1);
      v[0] = 0.0;
      for (int k = 0; k < ny; k++)
        v[k + 1] = v[k] + E->mx[(size_t)fw * ny + k] - E->mx[(size_t)fe * ny + k] +
                   E->mz[(size_t)fs * ny + k] - E->mz[(size_t)fn * ny + k];
    }
}

/* Conductance (W/K) from the first layer's centre to the given pad-face
 * temperature: the half layer k A / (h dxi / 2) (E9b), in series with the
 * film coefficient h_f A when h_f > 0 (E9c: the film's boundary
 * temperature T_w between them eliminated). */
static double pad_face_conductance(double k, double area, double h, double dxi,
                                   double hf) {
  const double D = k * area / (0.5 * h * dxi);
  if (!(hf > 0.0)) return D;
  const double Dh = hf * area;
  return D * Dh / (D + Dh);
}

/* Add a to A[n][slot] of slice j. */
static inline void addA(tpjb_energy *E, double *Ax, int n, int slot, double a) {
  Ax[E->pos[n * SLOT_COUNT + slot]] += a;
}

/* Assemble slice j (E8-E11): matrix, right-hand side without the lagged
 * neighbour slices, their coefficients, and the journal conductances. */
static void assemble_slice(tpjb_energy *E, int j, const tpjb_energy_flow *F,
                           const tpjb_energy_bc *bc, double *src_total) {
  const int nx = E->nx, ny = E->ny, nz = E->nz;
  const double dx = E->dx, dz = E->dz, dxi = E->dxi;
  const int form = E->g.form, coupled = form != TPJB_ENERGY_SLICES;
  const int walls = form != TPJB_ENERGY_BULK && bc->cross_conduction;
  double *Ax = E->Ax + (size_t)(E->one_factor ? 0 : j) * E->nnz;
  memset(Ax, 0, sizeof(double) * (size_t)E->nnz);
  const double cp_in = tpjb_lubricant_specific_heat(E->lub, bc->T_inlet, NULL);
  const double cp_back = tpjb_lubricant_specific_heat(E->lub, bc->T_back, NULL);
  const double cp_side = tpjb_lubricant_specific_heat(E->lub, bc->T_side, NULL);
  double src = 0.0;
  for (int i = 0; i < nx; i++) {
    const int c = i + nx * j;
    const int fw = i + (nx + 1) * j, fe = fw + 1, fs = i + nx * j, fn = fs + nx;
    const double h = F->hc[c], th = E->theta[c];
    const double I0 = E->i0c[c], r = 1.0 - E->bcell[c]; /* r = I1/I0 */
    const double Gc = 0.5 * (E->Gx[fw] + E->Gx[fe]);
    const double Gzc = 0.5 * (E->Gz[fs] + E->Gz[fn]);
    const double Tpad = bc->T_pad_field ? bc->T_pad_field[c] : bc->T_pad;
    const int pad_fixed = walls && !isnan(Tpad);
    for (int k = 0; k < ny; k++) {
      const int n = k + ny * i;
      const size_t m = (size_t)c * ny + k;
      const double cpo = E->cp[m];
      double diag = 0.0, rhs = 0.0, rin = 0.0, rback = 0.0;
      /* west x-face: flow along +x into the cell */
      {
        double q = E->mx[(size_t)fw * ny + k];
        int nb = (i > 0 || E->g.periodic_x) ? (i > 0 ? c - 1 : nx - 1 + nx * j) : -1;
        if (q > 0.0) {
          if (nb >= 0) addA(E, Ax, n, SLOT_W, -q * E->cp[(size_t)nb * ny + k]);
          else rin += q * cp_in;
        } else {
          diag += -q * cpo;
        }
      }
      /* east x-face */
      {
        double q = E->mx[(size_t)fe * ny + k];
        int nb = (i < nx - 1 || E->g.periodic_x) ? (i < nx - 1 ? c + 1 : nx * j) : -1;
        if (q > 0.0) {
          diag += q * cpo;
        } else {
          if (nb >= 0) addA(E, Ax, n, SLOT_E, q * E->cp[(size_t)nb * ny + k]);
          else rback += -q * cp_back;
        }
      }
      /* layer interfaces: v from continuity */
      {
        const double *v = E->mxi + (size_t)c * (ny + 1);
        double qb = v[k], qt = v[k + 1];
        if (k > 0) {
          if (qb > 0.0) addA(E, Ax, n, SLOT_S, -qb * E->cp[m - 1]);
          else diag += -qb * cpo;
        }
        if (k < ny - 1) {
          if (qt > 0.0) diag += qt * cpo;
          else addA(E, Ax, n, SLOT_N, qt * E->cp[m + 1]);
        } else if (qt > 0.0) {
          diag += qt * cpo; /* column excess leaves at its own temperature */
        } else { /* a column short of oil (film reformation after a
                    cavitated zone, the feed of a 360 deg film) draws
                    fresh oil at the supply (side) temperature */
          rhs += -qt * cp_side * bc->T_side;
        }
      }
      /* z-faces */
      double cS = 0.0, cN = 0.0;
      {
        double qs = E->mz[(size_t)fs * ny + k], qn = E->mz[(size_t)fn * ny + k];
        int side_s = j == 0 && !E->g.half, side_n = j == nz - 1;
        int sym_s = j == 0 && E->g.half;
        /* south face: flow along +z into the cell */
        if (!sym_s) {
          if (side_s) {
            if (qs > 0.0) rhs += qs * cp_side * bc->T_side;
            else diag += -qs * cpo;
          } else if (!coupled) {
            diag += -qs * cpo; /* own temperature (slice model) */
          } else if (qs > 0.0) {
            cS += qs * E->cp[m - (size_t)nx * ny];
          } else {
            diag += -qs * cpo;
          }
        }
        /* north face: flow along +z out of the cell */
        if (side_n) {
          if (qn > 0.0) diag += qn * cpo;
          else rhs += -qn * cp_side * bc->T_side;
        } else if (!coupled) {
          diag += qn * cpo;
        } else if (qn > 0.0) {
          diag += qn * cpo;
        } else {
          cN += -qn * E->cp[m + (size_t)nx * ny];
        }
      }
      /* conduction across the film (E9) */
      double dj = 0.0;
      if (k == 0) E->dP[c] = 0.0;
      if (walls) {
        const double area = dx * dz * th, kc = E->kk[m];
        if (k < ny - 1) {
          double kf = 0.5 * (kc + E->kk[m + 1]);
          double D = kf * area / (h * dxi);
          diag += D;
          addA(E, Ax, n, SLOT_N, -D);
        } else {
          dj = kc * area / (0.5 * h * dxi);
          diag += dj;
          /* dj T_journal enters through dJ */
        }
        if (k > 0) {
          double kf = 0.5 * (kc + E->kk[m - 1]);
          double D = kf * area / (h * dxi);
          diag += D;
          addA(E, Ax, n, SLOT_S, -D);
        } else if (pad_fixed) {
          double D = pad_face_conductance(kc, area, h, dxi,
                                          bc->film_coefficient);
          diag += D;
          rhs += D * Tpad;
          E->dP[c] = D;
        }
      }
      /* conduction along x within the layer (E10) */
      {
        const double kc = E->kk[m];
        int nbw = (i > 0 || E->g.periodic_x) ? (i > 0 ? c - 1 : nx - 1 + nx * j) : -1;
        int nbe = (i < nx - 1 || E->g.periodic_x) ? (i < nx - 1 ? c + 1 : nx * j) : -1;
        if (nbw >= 0 && nbw != c) {
          double kf = 0.5 * (kc + E->kk[(size_t)nbw * ny + k]);
          double D = kf * F->hx[fw] * dxi * dz * E->sx[fw] / dx;
          diag += D;
          addA(E, Ax, n, SLOT_W, -D);
        }
        if (nbe >= 0 && nbe != c) {
          double kf = 0.5 * (kc + E->kk[(size_t)nbe * ny + k]);
          double D = kf * F->hx[fe] * dxi * dz * E->sx[fe] / dx;
          diag += D;
          addA(E, Ax, n, SLOT_E, -D);
        }
      }
      /* axial conduction (3D), lagged neighbours (E11) */
      if (form == TPJB_ENERGY_3D) {
        const double kc = E->kk[m];
        if (j > 0) {
          double kf = 0.5 * (kc + E->kk[m - (size_t)nx * ny]);
          double D = kf * F->hz[fs] * dxi * dx / dz;
          diag += D;
          cS += D;
        }
        if (j < nz - 1) {
          double kf = 0.5 * (kc + E->kk[m + (size_t)nx * ny]);
          double D = kf * F->hz[fn] * dxi * dx / dz;
          diag += D;
          cN += D;
        }
      }
      /* dissipation (E4) */
      const double x0 = k * dxi, x1 = (k + 1) * dxi;
      double phi = th * dx * dz *
                   tpjb__layer_dissipation(E->fl[m], h, Gc, Gzc, bc->U, I0, r,
                                           x0, x1);
      src += phi;
      rhs += phi;
      addA(E, Ax, n, SLOT_SELF, diag);
      E->rhs0[m] = rhs;
      E->rIn[m] = rin;
      E->rBack[m] = rback;
      E->cS[m] = cS;
      E->cN[m] = cN;
      E->dJ[m] = dj;
    }
  }
  *src_total += src;
}

/* Right-hand side of slice j: w[0] rhs0 + w[1] rIn + w[2] rBack + w[3] dJ
 * plus the lagged neighbour slices of field Tf. */
static void slice_rhs(tpjb_energy *E, int j, const double w[4],
                      const double *Tf) {
  const int ns = E->ns;
  const size_t off = (size_t)j * ns, up = off + (size_t)ns;
  for (int n = 0; n < ns; n++) {
    double b = w[0] * E->rhs0[off + n] + w[1] * E->rIn[off + n] +
               w[2] * E->rBack[off + n] + w[3] * E->dJ[off + n];
    if (j > 0 && E->cS[off + n] != 0.0) b += E->cS[off + n] * Tf[off - ns + n];
    if (j < E->nz - 1 && E->cN[off + n] != 0.0) b += E->cN[off + n] * Tf[up + n];
    E->b[n] = b;
  }
}

static int factor_slice(tpjb_energy *E, int j, tpjb_ctx *ctx) {
  int s = E->one_factor ? 0 : j;
  double *Ax = E->Ax + (size_t)s * E->nnz;
  E->factorizations++;
  if (!klu_refactor(E->Ap, E->Ai, Ax, E->symbolic, E->numeric[s], &E->common) ||
      E->common.status != KLU_OK)
    return TPJB_ERROR(ctx, TPJB_ERR_SINGULAR,
                      "energy: singular slice matrix (slice %d, KLU status %d)",
                      j, E->common.status);
  return 0;
}

static void solve_slice(tpjb_energy *E, int j) {
  int s = E->one_factor ? 0 : j;
  klu_solve(E->symbolic, E->numeric[s], E->ns, 1, E->b, &E->common);
}

/* Line solver of a slice (energy.md §4.1).  The slice matrix couples
 * column i (the ny layers across the film, a tridiagonal block) to the
 * columns i - 1 and i + 1 only, through the upwinded convection along x
 * and the conduction along x, which is weak against the convection
 * (Peclet numbers of 1e3 to 1e5).  Alternating block Gauss-Seidel sweeps
 * with each column solved exactly (Thomas) therefore converge to
 * round-off in a few sweeps, the backward sweeps carrying the reverse
 * flow at the leading edge: a few ns operations instead of a sparse
 * factorization with the band's fill.  The iteration converges for any
 * M-matrix (regular splitting); where it is slow (it is not expected in
 * an open pad) the slice falls back to the KLU factorization. */
static int line_prepare(tpjb_energy *E) {
  const int nx = E->nx, ny = E->ny;
  const double *Ax = E->Ax;
  for (int i = 0; i < nx; i++) {
    double piv = 1.0;
    for (int k = 0; k < ny; k++) {
      const int n = k + ny * i;
      const int *ps = E->pos + (size_t)n * SLOT_COUNT;
      double d = Ax[ps[SLOT_SELF]];
      E->lw[n] = ps[SLOT_W] >= 0 ? Ax[ps[SLOT_W]] : 0.0;
      E->le[n] = ps[SLOT_E] >= 0 ? Ax[ps[SLOT_E]] : 0.0;
      E->tu[n] = ps[SLOT_N] >= 0 ? Ax[ps[SLOT_N]] : 0.0;
      double a = k > 0 ? Ax[ps[SLOT_S]] : 0.0;
      E->tl[n] = k > 0 ? a / piv : 0.0;
      piv = d - (k > 0 ? E->tl[n] * E->tu[n - 1] : 0.0);
      if (!(piv > 0.0) || !isfinite(piv)) return -1; /* not an M-matrix */
      E->tp[n] = 1.0 / piv;
    }
  }
  return 0;
}

/* Solve the prepared slice for NR right-hand sides at once, interleaved
 * (x[n NR + r], b likewise; x holds the first guess): the Thomas
 * recurrences of the NR systems are independent, so they run side by side
 * (and vectorize) instead of waiting on each other's latency.  The number
 * of sweeps, or -1. */
enum { NR = 4 };
static int line_solve(tpjb_energy *E, const double *b, double *x) {
  const int nx = E->nx, ny = E->ny, max_sweeps = 40;
  double *w = E->lwk, dprev[NR];
  for (int r = 0; r < NR; r++) dprev[r] = INFINITY;
  for (int sweep = 0; sweep < max_sweeps; sweep++) {
    double dmax[NR] = {0}, xmax[NR] = {0};
    for (int t = 0; t < nx; t++) {
      const int i = (sweep % 2 == 0) ? t : nx - 1 - t, n0 = ny * i;
      double y[NR] = {0};
      for (int k = 0; k < ny; k++) {
        const int n = n0 + k;
        const double lw = i > 0 ? E->lw[n] : 0.0, le = i < nx - 1 ? E->le[n] : 0.0;
        const double *xw = x + (size_t)(i > 0 ? n - ny : n) * NR;
        const double *xe = x + (size_t)(i < nx - 1 ? n + ny : n) * NR;
        for (int r = 0; r < NR; r++) {
          y[r] = b[(size_t)n * NR + r] - lw * xw[r] - le * xe[r] - E->tl[n] * y[r];
          w[(size_t)n * NR + r] = y[r];
        }
      }
      double xn[NR] = {0};
      for (int k = ny - 1; k >= 0; k--) {
        const int n = n0 + k;
        double *xc = x + (size_t)n * NR;
        for (int r = 0; r < NR; r++) {
          double v = (w[(size_t)n * NR + r] - E->tu[n] * xn[r]) * E->tp[n];
          const double d = fabs(v - xc[r]), a = fabs(v);
          dmax[r] = d > dmax[r] ? d : dmax[r];
          xmax[r] = a > xmax[r] ? a : xmax[r];
          xc[r] = v;
          xn[r] = v;
        }
      }
    }
    E->line_sweeps++;
    int done = 1;
    for (int r = 0; r < NR; r++) {
      if (!isfinite(dmax[r])) return -1;
      /* converged to round-off, or stagnating there */
      done &= dmax[r] <= 1e-15 * xmax[r] ||
              (dmax[r] <= 1e-12 * xmax[r] && dmax[r] >= 0.5 * dprev[r]);
      dprev[r] = dmax[r];
    }
    if (done) return sweep + 1;
  }
  return -1;
}

/* Block Gauss-Seidel over the factorized slices for the right-hand side
 * weights w, into field F (start: its current values). */
static int sweeps(tpjb_energy *E, const double w[4], double *F, double tol,
                  int max, int *count) {
  const int nz = E->nz, ns = E->ns;
  double dmax = INFINITY;
  int sweep;
  for (sweep = 0; sweep < max && dmax > tol; sweep++) {
    dmax = 0.0;
    for (int t = 0; t < nz; t++) {
      int j = (sweep % 2 == 0) ? t : nz - 1 - t;
      slice_rhs(E, j, w, F);
      solve_slice(E, j);
      double *Fj = F + (size_t)j * ns;
      for (int n = 0; n < ns; n++) {
        double d = fabs(E->b[n] - Fj[n]);
        if (d > dmax) dmax = d;
        Fj[n] = E->b[n];
      }
    }
  }
  *count += sweep;
  return dmax <= tol ? 0 : -1;
}

/* Linear outputs of a field: numerator of the trailing mixed-mean
 * temperature and the heat into the journal (without the -T_J part). */
static void outputs(const tpjb_energy *E, const double *F, double *trail,
                    double *qj) {
  const int nx = E->nx, ny = E->ny, nz = E->nz;
  double t = 0.0, q = 0.0;
  for (int j = 0; j < nz; j++)
    for (int i = 0; i < nx; i++) {
      int c = i + nx * j, fe = i + 1 + (nx + 1) * j;
      for (int k = 0; k < ny; k++) {
        size_t m = (size_t)c * ny + k;
        if (!E->g.periodic_x && i == nx - 1) {
          double mm = E->mx[(size_t)fe * ny + k];
          if (mm > 0.0) t += mm * E->cp[m] * F[m];
        }
        if (k == ny - 1) q += E->dJ[m] * F[m];
      }
    }
  *trail = t;
  *qj = q;
}

int tpjb_energy_solve(tpjb_energy *E, const tpjb_energy_flow *F,
                      const tpjb_energy_bc *bc, tpjb_energy_result *res,
                      tpjb_ctx *ctx) {
  const int nz = E->nz, ns = E->ns;
  const size_t nl = (size_t)E->nc * E->ny;
  int st = 0;
  memset(res, 0, sizeof *res);
  layer_flows(E, F, bc->U);
  double src = 0.0;
  const double wb[4] = {1.0, bc->T_inlet, bc->T_back, bc->T_journal};
  const double wi[4] = {0.0, 1.0, 0.0, 0.0}, wk[4] = {0.0, 0.0, 1.0, 0.0};
  const double wj[4] = {0.0, 0.0, 0.0, 1.0};
  if (E->g.form == TPJB_ENERGY_SLICES) { /* one pass, four right-hand sides */
    const double *ws[4] = {wb, wi, wk, wj};
    double *fs[4] = {E->Tn, E->XIn, E->XBack, E->X};
    for (int j = 0; j < nz; j++) {
      assemble_slice(E, j, F, bc, &src);
      int direct = !E->line || line_prepare(E) != 0;
      if (!direct) { /* the four systems side by side */
        const size_t off = (size_t)j * ns;
        double *B4 = E->lb, *X4 = E->lx;
        for (int q = 0; q < ns; q++) {
          const size_t m = off + (size_t)q;
          B4[q * NR + 0] = wb[0] * E->rhs0[m] + wb[1] * E->rIn[m] +
                           wb[2] * E->rBack[m] + wb[3] * E->dJ[m];
          B4[q * NR + 1] = E->rIn[m];
          B4[q * NR + 2] = E->rBack[m];
          B4[q * NR + 3] = E->dJ[m];
          for (int r = 0; r < NR; r++) X4[q * NR + r] = fs[r][m];
        }
        if (line_solve(E, B4, X4) >= 0) {
          for (int q = 0; q < ns; q++)
            for (int r = 0; r < NR; r++) fs[r][off + (size_t)q] = X4[q * NR + r];
          continue;
        }
        E->line_fallbacks++; /* slow to converge: factorize */
        direct = 1;
      }
      if ((st = factor_slice(E, j, ctx))) return st;
      for (int r = 0; r < 4; r++) {
        slice_rhs(E, j, ws[r], fs[r]);
        solve_slice(E, j);
        memcpy(fs[r] + (size_t)j * ns, E->b, sizeof(double) * (size_t)ns);
      }
    }
  } else {
    for (int j = 0; j < nz; j++) {
      assemble_slice(E, j, F, bc, &src);
      if ((st = factor_slice(E, j, ctx))) return st;
    }
    memcpy(E->Tn, E->T, sizeof(double) * nl);
    memset(E->XIn, 0, sizeof(double) * nl);
    memset(E->XBack, 0, sizeof(double) * nl);
    memset(E->X, 0, sizeof(double) * nl);
    int n = 0, bad = 0;
    bad |= sweeps(E, wb, E->Tn, bc->gs_tol, bc->gs_max, &n);
    /* responses to unit boundary changes: relative tolerance */
    bad |= sweeps(E, wi, E->XIn, 1e-3 * bc->gs_tol, bc->gs_max, &n);
    bad |= sweeps(E, wk, E->XBack, 1e-3 * bc->gs_tol, bc->gs_max, &n);
    bad |= sweeps(E, wj, E->X, 1e-3 * bc->gs_tol, bc->gs_max, &n);
    res->gs_sweeps = n;
    if (bad)
      return TPJB_ERROR(ctx, TPJB_ERR_NOT_CONVERGED,
                        "energy: block Gauss-Seidel over the slices did not "
                        "converge in %d sweeps (tolerance %.3g K)",
                        bc->gs_max, bc->gs_tol);
  }
  E->src = src;
  E->bT_in = bc->T_inlet;
  E->bT_back = bc->T_back;
  E->bT_J = bc->T_journal;
  E->pending = 1;
  /* affine dependence of the outputs on the boundary temperatures */
  double t0, q0, ti, qi, tk, qk, tj, qjj, den = 0.0;
  outputs(E, E->Tn, &t0, &q0);
  outputs(E, E->XIn, &ti, &qi);
  outputs(E, E->XBack, &tk, &qk);
  outputs(E, E->X, &tj, &qjj);
  {
    const int nx = E->nx, ny = E->ny;
    for (int j = 0; j < nz && !E->g.periodic_x; j++)
      for (int k = 0; k < ny; k++) {
        size_t m = (size_t)(nx - 1 + nx * j) * ny + k;
        double mm = E->mx[(size_t)(nx + (nx + 1) * j) * ny + k];
        if (mm > 0.0) den += mm * E->cp[m];
      }
  }
  double sj = 0.0; /* sum of the journal conductances */
  for (size_t m = 0; m < nl; m++) sj += E->dJ[m];
  res->dT_trail_dT_inlet = den > 0 ? ti / den : 0.0;
  res->dT_trail_dT_back = den > 0 ? tk / den : 0.0;
  res->dT_trail_dT_journal = den > 0 ? tj / den : 0.0;
  res->dheat_journal_dT_inlet = qi;
  res->dheat_journal_dT_back = qk;
  res->dheat_journal_dTj = qjj - sj;
  res->T_trail = den > 0 ? t0 / den : bc->T_inlet;
  res->heat_journal = q0 - sj * bc->T_journal;
  { /* mass flows through the pad ends */
    const int nx = E->nx, ny = E->ny;
    double mi = 0.0, mt = 0.0;
    for (int j = 0; j < nz; j++)
      for (int k = 0; k < ny; k++) {
        mi += E->mx[(size_t)((nx + 1) * j) * ny + k];
        mt += E->mx[(size_t)(nx + (nx + 1) * j) * ny + k];
      }
    res->mass_in = mi;
    res->mass_trail = E->g.periodic_x ? mi : mt;
  }
  res->factorizations = E->factorizations;
  res->line_sweeps = E->line_sweeps;
  res->line_fallbacks = E->line_fallbacks;
  return TPJB_SUCCESS;
}

int tpjb_energy_commit(tpjb_energy *E, const tpjb_energy_flow *F,
                       const tpjb_energy_bc *bc, tpjb_energy_result *res) {
  const int nx = E->nx, ny = E->ny, nz = E->nz;
  const size_t nl = (size_t)E->nc * ny;
  if (!E->pending) return TPJB_ERR_INPUT;
  E->pending = 0;
  /* the solution at the final boundary temperatures (exact: linear) */
  const double a = bc->T_inlet - E->bT_in, bb = bc->T_back - E->bT_back,
               cj = bc->T_journal - E->bT_J;
  if (a != 0.0 || bb != 0.0 || cj != 0.0)
    for (size_t m = 0; m < nl; m++)
      E->Tn[m] += a * E->XIn[m] + bb * E->XBack[m] + cj * E->X[m];
  const double src = E->src;
  /* heat balance of the solved field Tn (before relaxation) */
  const double Tpad0 = bc->T_pad;
  const int walls = E->g.form != TPJB_ENERGY_BULK && bc->cross_conduction;
  double conv = 0.0, axial = 0.0, qj = 0.0, qp = 0.0;
  double min = 0.0, mtr = 0.0, htr = 0.0, ctr = 0.0;
  const double cp_in = tpjb_lubricant_specific_heat(E->lub, bc->T_inlet, NULL);
  const double cp_back = tpjb_lubricant_specific_heat(E->lub, bc->T_back, NULL);
  const double cp_side = tpjb_lubricant_specific_heat(E->lub, bc->T_side, NULL);
  int imax = 0;
  for (int j = 0; j < nz; j++)
    for (int i = 0; i < nx; i++) {
      int c = i + nx * j;
      int fw = i + (nx + 1) * j, fe = fw + 1, fs = i + nx * j, fn = fs + nx;
      const double h = F->hc[c], th = E->theta[c];
      const double Tpad = bc->T_pad_field ? bc->T_pad_field[c] : Tpad0;
      for (int k = 0; k < ny; k++) {
        size_t m = (size_t)c * ny + k;
        double T = E->Tn[m], cpo = E->cp[m];
        if (T > E->Tn[imax]) imax = (int)m;
        if (!E->g.periodic_x && i == 0) {
          double q = E->mx[(size_t)fw * ny + k];
          conv -= q > 0.0 ? q * cp_in * bc->T_inlet : q * cpo * T;
          min += q;
        }
        if (!E->g.periodic_x && i == nx - 1) {
          double q = E->mx[(size_t)fe * ny + k];
          double e = q > 0.0 ? q * cpo * T : q * cp_back * bc->T_back;
          conv += e;
          mtr += q;
          if (q > 0.0) {
            htr += q * cpo * T;
            ctr += q * cpo;
          }
        }
        if (E->g.periodic_x && i == 0) min += E->mx[(size_t)fw * ny + k];
        if (k == ny - 1) { /* the column residual (assemble_slice) */
          double qt = E->mxi[(size_t)c * (ny + 1) + ny];
          conv += qt > 0.0 ? qt * cpo * T : qt * cp_side * bc->T_side;
        }
        double qs = E->mz[(size_t)fs * ny + k], qn = E->mz[(size_t)fn * ny + k];
        if (j == 0 && !E->g.half)
          conv -= qs > 0.0 ? qs * cp_side * bc->T_side : qs * cpo * T;
        else if (j > 0 && E->g.form == TPJB_ENERGY_SLICES)
          axial -= qs * cpo * T;
        if (j == nz - 1)
          conv += qn > 0.0 ? qn * cpo * T : qn * cp_side * bc->T_side;
        else if (E->g.form == TPJB_ENERGY_SLICES)
          axial += qn * cpo * T;
        if (walls && k == ny - 1) {
          double dj = E->dJ[m];
          qj += dj * (T - bc->T_journal);
        }
        if (k == 0) {
          E->qpad[c] = 0.0;
          E->Tface[c] = (walls && !isnan(Tpad)) ? Tpad : NAN;
        }
        if (walls && k == 0 && !isnan(Tpad)) {
          double D = pad_face_conductance(E->kk[m], E->dx * E->dz * th, h,
                                          E->dxi, bc->film_coefficient);
          qp += D * (T - Tpad);
          E->qpad[c] = D * (T - Tpad) / (E->dx * E->dz);
        }
      }
    }
  res->dissipation = src;
  res->heat_convected = conv;
  res->heat_axial = axial;
  res->heat_journal = qj;
  res->heat_pad = qp;
  res->closure = src - conv - axial - qj - qp;
  res->mass_in = min;
  res->mass_trail = E->g.periodic_x ? min : mtr;
  res->T_trail = ctr > 0.0 ? htr / ctr : bc->T_inlet;
  res->T_max = E->Tn[imax];
  res->T_max_k = imax % ny;
  res->T_max_i = (imax / ny) % nx;
  res->T_max_j = imax / (ny * nx);
  /* relaxed update (relax <= 0: the caller relaxes, e.g. Aitken) */
  double dT = 0.0, w = bc->relax > 0.0 ? bc->relax : 0.0;
  for (size_t m = 0; m < nl; m++) {
    double d = E->Tn[m] - E->T[m];
    if (fabs(d) > dT) dT = fabs(d);
    E->T[m] += w * d;
  }
  res->dT_max = dT;
  res->factorizations = E->factorizations;
  return TPJB_SUCCESS;
}

const double *tpjb_energy_pad_flux(const tpjb_energy *E) { return E->qpad; }

int tpjb_energy_pad_response(tpjb_energy *E, const double *dT, double *dq,
                             tpjb_ctx *ctx) {
  const int nx = E->nx, ny = E->ny, nz = E->nz, ns = E->ns;
  if (E->one_factor)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "energy: pad response needs keep_factors (grid)");
  const double A = E->dx * E->dz;
  double *F = E->XIn; /* work: the response field (after the commit) */
  const size_t nl = (size_t)E->nc * ny;
  memset(F, 0, sizeof(double) * nl);
  const int coupled = E->g.form != TPJB_ENERGY_SLICES;
  const int sweeps_max = coupled ? 200 : 1;
  for (int sweep = 0; sweep < sweeps_max; sweep++) {
    double dmax = 0.0;
    for (int t = 0; t < nz; t++) {
      int j = (sweep % 2 == 0) ? t : nz - 1 - t;
      const size_t off = (size_t)j * ns;
      for (int n = 0; n < ns; n++) {
        double b = 0.0;
        if (coupled) {
          if (j > 0) b += E->cS[off + n] * F[off - ns + n];
          if (j < nz - 1) b += E->cN[off + n] * F[off + ns + n];
        }
        E->b[n] = b;
      }
      for (int i = 0; i < nx; i++) {
        int c = i + nx * j;
        E->b[ny * i] += E->dP[c] * dT[c]; /* layer 0 of column i */
      }
      solve_slice(E, j);
      for (int n = 0; n < ns; n++) {
        double d = fabs(E->b[n] - F[off + n]);
        if (d > dmax) dmax = d;
        F[off + n] = E->b[n];
      }
    }
    if (!coupled || dmax <= 1e-9 * (1.0 + dmax)) break;
  }
  for (int j = 0; j < nz; j++)
    for (int i = 0; i < nx; i++) {
      int c = i + nx * j;
      dq[c] = E->dP[c] * (F[(size_t)c * ny] - dT[c]) / A;
    }
  return TPJB_SUCCESS;
}

double tpjb_energy_pad_face(const tpjb_energy *E, int c) {
  const int ny = E->ny;
  if (!isnan(E->Tface[c])) return E->Tface[c]; /* a given face temperature */
  const double *T = E->T + (size_t)c * ny;
  if (ny < 2) return T[0];
  return (9.0 * T[0] - T[1]) / 8.0; /* zero slope at the adiabatic face */
}
