/* tpjb property polynomials (docs/theory/lubricant.md §1, L1): the check
 * of a polynomial in T - T_ref shared by the density law specific_volume
 * and the specific heat and conductivity (lubricant_impl.h). */
#include <math.h>

#include "lubricant_impl.h"

int tpjb__poly_check(const tpjb_poly *q, const char *key, const char *unit,
                     tpjb_ctx *ctx) {
  if (q->n < 1 || q->n > TPJB_POLY_MAX)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s.n: must be in 1..%d (got %d)",
                      key, TPJB_POLY_MAX, q->n);
  for (int k = 0; k < q->n; k++)
    if (!isfinite(q->c[k]))
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "%s.c[%d]: must be finite (got %g)", key, k, q->c[k]);
  if (!(q->c[0] > 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s.c[0]: the value at T_ref must be positive "
                      "(got %g %s)",
                      key, q->c[0], unit);
  if (q->n > 1 && !(isfinite(q->T_ref) && q->T_ref > 0.0))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s.T_ref: must be a positive absolute temperature "
                      "(got %g K)",
                      key, q->T_ref);
  return TPJB_SUCCESS;
}
