/* tpjb rotor: supports (constant, table, tpjb bearing, rigid) and their
 * coupling to the journal and pedestal.  docs/theory/rotor.md R12-R15. */
#include <math.h>
#include <string.h>

#include "rotor_impl.h"

int tpjb__rotor_supports_init(tpjb_rotor *r, tpjb_ctx *ctx) {
  for (int s = 0; s < r->p->n_supports; s++) {
    const tpjb_rotor_support *sp = &r->p->supports[s];
    support_state *ss = &r->sup[s];
    if (sp->kind == TPJB_SUPPORT_CONSTANT) {
      memcpy(ss->K, sp->K, sizeof ss->K);
      memcpy(ss->C, sp->C, sizeof ss->C);
      memcpy(ss->K0, sp->K, sizeof ss->K0);
    } else if (sp->kind == TPJB_SUPPORT_BEARING) {
      int st = tpjb__bearing_support_create(r, s, ctx);
      if (st) return st;
    }
  }
  return TPJB_SUCCESS;
}

void tpjb__rotor_supports_free(tpjb_rotor *r) {
  if (!r->p) return;
  for (int s = 0; s < r->p->n_supports; s++)
    tpjb__bearing_support_destroy(r, &r->sup[s]);
}

/* Linear interpolation in a table, held constant outside (R14). */
void tpjb__rotor_table_at(const tpjb_rotor_support *sp, double speed,
                          double K[2][2], double C[2][2]) {
  int n = sp->n_table, k = 0;
  double t = 0.0;
  if (n == 1 || speed <= sp->table_speed[0]) {
    k = 0, t = 0.0;
  } else if (speed >= sp->table_speed[n - 1]) {
    k = n - 2, t = 1.0;
  } else {
    while (k < n - 2 && speed > sp->table_speed[k + 1]) k++;
    t = (speed - sp->table_speed[k]) /
        (sp->table_speed[k + 1] - sp->table_speed[k]);
  }
  int k1 = n == 1 ? 0 : k + 1;
  for (int a = 0; a < 2; a++)
    for (int b = 0; b < 2; b++) {
      K[a][b] = (1 - t) * sp->table_K[k][a][b] + t * sp->table_K[k1][a][b];
      C[a][b] = (1 - t) * sp->table_C[k][a][b] + t * sp->table_C[k1][a][b];
    }
}

int tpjb__rotor_support_impedance(tpjb_rotor *r, int s, double Omega,
                                  double complex Z[2][2], tpjb_ctx *ctx) {
  const tpjb_rotor_support *sp = &r->p->supports[s];
  support_state *ss = &r->sup[s];
  if (Omega < 0.0) Omega = r->speed;
  if (sp->kind == TPJB_SUPPORT_BEARING) {
    if (!ss->have_full)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "rotor.bearings[%d]: no coefficients yet (set a speed "
                        "> 0 first)",
                        s + 1);
    return tpjb__bearing_support_Z(ss, Omega, Z, ctx);
  }
  double K[2][2] = {{0, 0}, {0, 0}}, C[2][2] = {{0, 0}, {0, 0}};
  if (sp->kind == TPJB_SUPPORT_CONSTANT) {
    memcpy(K, sp->K, sizeof K);
    memcpy(C, sp->C, sizeof C);
  } else if (sp->kind == TPJB_SUPPORT_TABLE) {
    tpjb__rotor_table_at(sp, r->speed, K, C);
  }
  for (int a = 0; a < 2; a++)
    for (int b = 0; b < 2; b++) Z[a][b] = K[a][b] + I * Omega * C[a][b];
  return TPJB_SUCCESS;
}

int tpjb_rotor_support_coefficients(tpjb_rotor *r, int s, double Omega,
                                    double K[2][2], double C[2][2],
                                    tpjb_ctx *ctx) {
  if (!r || s < 0 || s >= r->p->n_supports)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "rotor: no support %d", s + 1);
  const tpjb_rotor_support *sp = &r->p->supports[s];
  if (Omega < 0.0) Omega = r->speed;
  if (sp->kind == TPJB_SUPPORT_CONSTANT) {
    memcpy(K, sp->K, 4 * sizeof(double));
    memcpy(C, sp->C, 4 * sizeof(double));
    return TPJB_SUCCESS;
  }
  if (sp->kind == TPJB_SUPPORT_TABLE) {
    tpjb__rotor_table_at(sp, r->speed, K, C);
    return TPJB_SUCCESS;
  }
  if (sp->kind == TPJB_SUPPORT_RIGID) {
    memset(K, 0, 4 * sizeof(double));
    memset(C, 0, 4 * sizeof(double));
    return TPJB_SUCCESS;
  }
  support_state *ss = &r->sup[s];
  if (!ss->have_full)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "rotor.bearings[%d]: no coefficients yet (set a speed "
                      "> 0 first)",
                      s + 1);
  tpjb_dyncoef_reduced red;
  int st = tpjb_dyncoef_reduce(ss->full, Omega, &red, ctx);
  if (st < 0) return st;
  memcpy(K, red.K, 4 * sizeof(double));
  memcpy(C, red.C, 4 * sizeof(double));
  return TPJB_SUCCESS;
}

/* Journal j and pedestal p (or ground): force on the journal -B (q_j -
 * q_p), on the pedestal +B (q_j - q_p) (R12). The DOFs the support
 * couples (journal x, y, then pedestal x, y when there is one) and their
 * signs; returns their count, 2 or 4. */
static int support_dofs(const support_state *ss, int d[4], double sg[4]) {
  d[0] = ss->dof[0], d[1] = ss->dof[1], d[2] = ss->ped[0], d[3] = ss->ped[1];
  sg[0] = sg[1] = 1.0, sg[2] = sg[3] = -1.0;
  return ss->ped[0] >= 0 ? 4 : 2;
}

void tpjb__rotor_add_support_real(const tpjb_rotor *r, int s, double *A,
                                  double B[2][2]) {
  int d[4];
  double sg[4];
  const int m = support_dofs(&r->sup[s], d, sg), n = r->n_dofs;
  for (int a = 0; a < m; a++)
    for (int b = 0; b < m; b++) A[d[a] * n + d[b]] += sg[a] * sg[b] * B[a % 2][b % 2];
}

void tpjb__rotor_add_support_complex(const tpjb_rotor *r, int s,
                                     double complex *A,
                                     double complex B[2][2]) {
  int d[4];
  double sg[4];
  const int m = support_dofs(&r->sup[s], d, sg), n = r->n_dofs;
  for (int a = 0; a < m; a++)
    for (int b = 0; b < m; b++) A[d[a] * n + d[b]] += sg[a] * sg[b] * B[a % 2][b % 2];
}

const tpjb_bearing_result *tpjb_rotor_bearing_result(const tpjb_rotor *r,
                                                     int s) {
  if (!r || s < 0 || s >= r->p->n_supports) return NULL;
  return r->sup[s].solved ? r->sup[s].res : NULL;
}

const tpjb_dyncoef_full *tpjb_rotor_bearing_full(const tpjb_rotor *r, int s) {
  if (!r || s < 0 || s >= r->p->n_supports) return NULL;
  return r->sup[s].have_full ? r->sup[s].full : NULL;
}

