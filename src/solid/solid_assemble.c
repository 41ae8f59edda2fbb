/* tpjb solid: the sparse patterns, the element kernels' assembly into the
 * conduction (S2-S3) and stiffness (S4-S8) matrices, and the CHOLMOD
 * factorizations and solves.  Calls only solid_mesh.c. */
#include "solid_impl.h"

#include <float.h>
#include <math.h>
#include <string.h>

/* ---- sparse pattern and assembly ------------------------------------------ */

/* Upper-triangular CSC pattern (CHOLMOD stype 1) of the structured 27-node
 * stencil with ncomp unknowns per node numbered by eq (monotone in the
 * node and component; -1 none; NULL: the node number). */
cholmod_sparse *tpjb__solid_build_pattern(tpjb_solid *s, int ncomp, const int *eq,
                                     int ndof) {
  const int n1 = s->nt, n2 = s->nr, n3 = s->nz;
  size_t count = 0;
  cholmod_sparse *A = NULL;
  for (int pass = 0; pass < 2; pass++) {
    size_t nnz = 0;
    int *Ap = NULL, *Ai = NULL;
    if (pass == 1) {
      A = cholmod_allocate_sparse((size_t)ndof, (size_t)ndof, count, 1, 1, 1,
                                  CHOLMOD_REAL, &s->cc);
      if (!A) return NULL;
      Ap = A->p;
      Ai = A->i;
      Ap[0] = 0;
    }
    for (int iz = 0; iz <= n3; iz++)
      for (int ir = 0; ir <= n2; ir++)
        for (int it = 0; it <= n1; it++) {
          const int n = tpjb__solid_node_id(s, it, ir, iz);
          for (int c = 0; c < ncomp; c++) {
            const int j = eq ? eq[ncomp * n + c] : n;
            if (j < 0) continue;
            for (int dk = -1; dk <= 1; dk++)
              for (int dj = -1; dj <= 1; dj++)
                for (int di = -1; di <= 1; di++) {
                  const int a = it + di, b = ir + dj, d = iz + dk;
                  if (a < 0 || a > n1 || b < 0 || b > n2 || d < 0 || d > n3)
                    continue;
                  const int m = tpjb__solid_node_id(s, a, b, d);
                  for (int c2 = 0; c2 < ncomp; c2++) {
                    const int i = eq ? eq[ncomp * m + c2] : m;
                    if (i < 0 || i > j) continue;
                    if (pass == 1) Ai[nnz] = i;
                    nnz++;
                  }
                }
            if (pass == 1) Ap[j + 1] = (int)nnz;
          }
        }
    count = nnz;
  }
  return A;
}

static int csc_find(const int *Ap, const int *Ai, int j, int i) {
  int lo = Ap[j], hi = Ap[j + 1] - 1;
  while (lo <= hi) {
    const int mid = (lo + hi) / 2;
    if (Ai[mid] < i) lo = mid + 1;
    else if (Ai[mid] > i) hi = mid - 1;
    else return mid;
  }
  return -1; /* not reached: the pattern holds every element coupling */
}

/* Rows of an element matrix (ncols columns) from Cartesian to nodal
 * components: M <- R^T M;  columns: M <- M R (square 24 x 24). */
static void rotate_rows(double *M, int ncols, double F[8][9]) {
  for (int a = 0; a < 8; a++)
    for (int col = 0; col < ncols; col++) {
      double v[3];
      for (int d = 0; d < 3; d++)
        v[d] = F[a][3 * d] * M[ncols * (3 * a) + col] +
               F[a][3 * d + 1] * M[ncols * (3 * a + 1) + col] +
               F[a][3 * d + 2] * M[ncols * (3 * a + 2) + col];
      for (int d = 0; d < 3; d++) M[ncols * (3 * a + d) + col] = v[d];
    }
}
static void rotate_cols(double *M, double F[8][9]) {
  for (int r = 0; r < 24; r++)
    for (int b = 0; b < 8; b++) {
      double *m = &M[24 * r + 3 * b], v[3];
      for (int d = 0; d < 3; d++)
        v[d] = m[0] * F[b][3 * d] + m[1] * F[b][3 * d + 1] +
               m[2] * F[b][3 * d + 2];
      m[0] = v[0];
      m[1] = v[1];
      m[2] = v[2];
    }
}

/* Whether boundary face f of element (it, ir, iz) is on the boundary. */
static int on_face(const tpjb_solid *s, int f, int it, int ir, int iz) {
  switch (f) {
  case 0: return ir == 0;
  case 1: return ir == s->nr - 1;
  case 2: return it == 0;
  case 3: return it == s->nt - 1;
  case 4: return iz == 0;
  default: return iz == s->nz - 1;
  }
}

/* Convection coefficient of a boundary face group (pad rules, overview.md §6:
 * film face none, back, ends and axial sides h_conv, z = 0 none when
 * half). */
static double face_h(const tpjb_solid *s, int f) {
  if (s->o.h_face[f] >= 0.0) return s->o.h_face[f];
  if (f == 0) return 0.0;
  if (f == 4 && s->p.half) return 0.0;
  return s->p.h_conv;
}

/* Conduction (S2), capacity, Robin faces (S3), face-flux weights. */
int tpjb__solid_assemble_thermal(tpjb_solid *s, tpjb_ctx *ctx) {
  cholmod_sparse *A = s->KT;
  double *Ax = A->x;
  const int *Ap = A->p, *Ai = A->i;
  memset(Ax, 0, (size_t)Ap[s->nn] * sizeof *Ax);
  memset(s->Cx, 0, (size_t)Ap[s->nn] * sizeof *s->Cx);
  memset(s->hw, 0, (size_t)s->nn * sizeof *s->hw);
  double Ke[64], Ce[64], Xe[24];
  int nodes[8];
  for (int ir = 0; ir < s->nr; ir++) {
    const tpjb_material *m = tpjb__solid_layer_material(s, ir);
    for (int iz = 0; iz < s->nz; iz++)
      for (int it = 0; it < s->nt; it++) {
        const int e = it + s->nt * (ir + s->nr * iz);
        tpjb__solid_element_nodes(s, e, nodes);
        if (!s->cong || (it == 0 && iz == 0)) {
          tpjb__solid_element_coords(s, nodes, Xe);
          if (tpjb__hex8_conduction(Xe, m->k, m->rho * m->c, Ke, Ce))
            return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                              "solid: element (%d, %d, %d) is degenerate or "
                              "inverted", it, ir, iz);
        }
        for (int a = 0; a < 8; a++)
          for (int b = 0; b < 8; b++) {
            const int i = nodes[a], j = nodes[b];
            if (i > j) continue;
            const int q = csc_find(Ap, Ai, j, i);
            Ax[q] += Ke[8 * a + b];
            s->Cx[q] += Ce[8 * a + b];
          }
      }
  }
  /* boundary faces */
  double M[16], w[4], nA[12], Y[12], cen[3];
  for (int f = 0; f < 6; f++) {
    const double h = face_h(s, f);
    int loc[4];
    tpjb__hex8_face_nodes(f, loc);
    for (int iz = 0; iz < s->nz; iz++)
      for (int ir = 0; ir < s->nr; ir++)
        for (int it = 0; it < s->nt; it++) {
          if (!on_face(s, f, it, ir, iz)) continue;
          const int e = it + s->nt * (ir + s->nr * iz);
          tpjb__solid_element_nodes(s, e, nodes);
          tpjb__solid_element_coords(s, nodes, Xe);
          tpjb__solid_element_centre(Xe, cen);
          int fn[4];
          for (int a = 0; a < 4; a++) {
            fn[a] = nodes[loc[a]];
            memcpy(&Y[3 * a], &Xe[3 * loc[a]], 3 * sizeof(double));
          }
          if (f == 0) { /* film face cell: flux weights int N_a dA */
            tpjb__quad4_face(Y, cen, 1.0, M, w, nA);
            memcpy(&s->qw[4 * (it + s->nt * iz)], w, sizeof w);
          }
          if (!(h > 0.0)) continue;
          if (f == 1 && !s->o.patch_convects && s->patch[fn[0]] &&
              s->patch[fn[1]] && s->patch[fn[2]] && s->patch[fn[3]])
            continue; /* pivot contact: adiabatic */
          tpjb__quad4_face(Y, cen, h, M, w, nA);
          for (int a = 0; a < 4; a++) {
            s->hw[fn[a]] += w[a];
            for (int b = 0; b < 4; b++) {
              const int i = fn[a], j = fn[b];
              if (i > j) continue;
              Ax[csc_find(Ap, Ai, j, i)] += M[4 * a + b];
            }
          }
        }
  }
  double hsum = 0.0;
  for (int n = 0; n < s->nn; n++) hsum += s->hw[n];
  if (!(hsum > 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "solid: no convecting surface (h_conv = %g W/(m^2 K)): "
                      "the steady conduction problem is singular",
                      s->p.h_conv);
  return 0;
}

/* Elastic stiffness with incompatible modes (S5-S8) in nodal components,
 * thermal load operators H, unit face-pressure loads (S10) and the face
 * displacement weights (S11). */
int tpjb__solid_assemble_elastic(tpjb_solid *s, tpjb_ctx *ctx) {
  cholmod_sparse *A = s->KU;
  double *Ax = A->x;
  const int *Ap = A->p, *Ai = A->i;
  memset(Ax, 0, (size_t)Ap[s->nU] * sizeof *Ax);
  double Ke[576], He[192], Xe[24], D[36], F[8][9];
  int nodes[8];
  for (int ir = 0; ir < s->nr; ir++) {
    const tpjb_material *m = tpjb__solid_layer_material(s, ir);
    tpjb__iso_D(m->E, m->nu, D);
    for (int iz = 0; iz < s->nz; iz++)
      for (int it = 0; it < s->nt; it++) {
        const int e = it + s->nt * (ir + s->nr * iz);
        tpjb__solid_element_nodes(s, e, nodes);
        if (!s->cong || (it == 0 && iz == 0)) {
          tpjb__solid_element_coords(s, nodes, Xe);
          if (tpjb__hex8_im(Xe, D, m->alpha, Ke, He))
            return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                              "solid: element (%d, %d, %d) is degenerate or "
                              "inverted", it, ir, iz);
          for (int a = 0; a < 8; a++) tpjb__solid_node_frame(s, nodes[a], F[a]);
          rotate_rows(Ke, 24, F);
          rotate_cols(Ke, F);
          rotate_rows(He, 8, F);
          memcpy(&s->H[192 * (size_t)(s->cong ? ir : e)], He, sizeof He);
        }
        for (int a = 0; a < 24; a++) {
          const int i = s->eq[3 * nodes[a / 3] + a % 3];
          if (i < 0) continue;
          for (int b = 0; b < 24; b++) {
            const int j = s->eq[3 * nodes[b / 3] + b % 3];
            if (j < i) continue;
            Ax[csc_find(Ap, Ai, j, i)] += Ke[24 * a + b];
          }
        }
      }
  }
  /* CONTACT: the patch springs K_ref s_a p_a p_a^T (S13b) */
  for (int a = 0; a < s->ns; a++)
    for (int k = 0; k < 2; k++)
      for (int l = 0; l < 2; l++) {
        const int i = s->sp_eq[2 * a + k], j = s->sp_eq[2 * a + l];
        if (i < 0 || j < 0 || i > j) continue;
        Ax[csc_find(Ap, Ai, j, i)] += s->p.support_stiffness * s->sp_s[a] *
                                      s->sp_c[2 * a + k] * s->sp_c[2 * a + l];
      }
  /* face cells: pressure loads and w weights */
  int loc[4];
  tpjb__hex8_face_nodes(0, loc);
  double M[16], w[4], nA[12], Y[12], cen[3], Fa[9];
  for (int iz = 0; iz < s->nz; iz++)
    for (int it = 0; it < s->nt; it++) {
      const int c = it + s->nt * iz;
      tpjb__solid_element_nodes(s, it + s->nt * s->nr * iz, nodes);
      tpjb__solid_element_coords(s, nodes, Xe);
      tpjb__solid_element_centre(Xe, cen);
      double fc[3] = {0, 0, 0};
      for (int a = 0; a < 4; a++) {
        memcpy(&Y[3 * a], &Xe[3 * loc[a]], 3 * sizeof(double));
        for (int d = 0; d < 3; d++) fc[d] += 0.25 * Y[3 * a + d];
      }
      tpjb__quad4_face(Y, cen, 1.0, M, w, nA);
      double er[3] = {0.0, 1.0, 0.0}; /* radial direction at the cell */
      if (!s->o.box) {
        const double phi = atan2(fc[1], fc[0]);
        er[0] = cos(phi);
        er[1] = sin(phi);
      }
      for (int a = 0; a < 4; a++) {
        tpjb__solid_node_frame(s, nodes[loc[a]], Fa);
        for (int d = 0; d < 3; d++) {
          /* traction -p n: f_a = -p int N_a n dA, in nodal components */
          s->fp[12 * c + 3 * a + d] =
              -(Fa[3 * d] * nA[3 * a] + Fa[3 * d + 1] * nA[3 * a + 1] +
                Fa[3 * d + 2] * nA[3 * a + 2]);
          s->wx[12 * c + 3 * a + d] =
              0.25 * (Fa[3 * d] * er[0] + Fa[3 * d + 1] * er[1] +
                      Fa[3 * d + 2] * er[2]);
        }
      }
    }
  return 0;
}

/* ---- CHOLMOD ---------------------------------------------------------------- */

int tpjb__solid_factorize(tpjb_solid *s, cholmod_sparse *A, cholmod_factor **L,
                     const char *what, double *rcond, tpjb_ctx *ctx) {
  *L = cholmod_analyze(A, &s->cc);
  if (!*L || s->cc.status < 0)
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM,
                      "solid: CHOLMOD analysis of the %s matrix failed "
                      "(status %d)", what, s->cc.status);
  if (!cholmod_factorize(A, *L, &s->cc) || s->cc.status < 0)
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM,
                      "solid: CHOLMOD factorization of the %s matrix failed "
                      "(status %d)", what, s->cc.status);
  s->st.factorizations++;
  s->st.flops_factors += s->cc.fl;
  *rcond = cholmod_rcond(*L, &s->cc);
  if (s->cc.status == CHOLMOD_NOT_POSDEF || !(*rcond > s->p.rcond_min))
    return TPJB_ERROR(ctx, TPJB_ERR_SINGULAR,
                      "solid: the %s matrix is singular (rcond %.3g, pivot "
                      "column %d of %d): %s",
                      what, *rcond, (int)(*L)->minor, (int)A->nrow,
                      A == s->KU ? "the supports leave a rigid-body motion "
                                   "free"
                                 : "no heat leaves the body");
  return 0;
}

/* x = A^-1 b with the factor: b in B->x, result in (*X)->x; the workspace
 * of the first call is reused (no allocation after it). */
int tpjb__solid_chol_solve(tpjb_solid *s, cholmod_factor *L, cholmod_dense *B,
                 cholmod_dense **Xh, cholmod_dense **Yh, cholmod_dense **Eh,
                 tpjb_ctx *ctx) {
  if (!cholmod_solve2(CHOLMOD_A, L, B, NULL, Xh, NULL, Yh, Eh, &s->cc))
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "solid: CHOLMOD solve failed "
                      "(status %d)", s->cc.status);
  return 0;
}
