/* tpjb analysis: the sequences of `tpjb run` and `tpjb coeffs`, and the
 * documents of run, coeffs and rotor (--json) computed from a case in one
 * call, for the CLI and the bindings (the Python module) alike
 * (analysis.h). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tpjb/analysis.h"

struct tpjb_analysis_coeffs {
  tpjb_bearing *b;
  tpjb_dyncoef_params dp;
  int nf, ns;
  double *freq, *speeds;
  int *ratio;
  tpjb_bearing_result *res, *sres;
  tpjb_dyncoef_full *full, *sfull;
  tpjb_dyncoef_reduced *red, *sred;
  tpjb_io_coeff_point *rows;
  tpjb_io_coeffs doc;
};

void tpjb_analysis_coeffs_destroy(tpjb_analysis_coeffs **calc) {
  if (!calc || !*calc) return;
  tpjb_analysis_coeffs *k = *calc;
  free(k->freq);
  free(k->speeds);
  free(k->ratio);
  free(k->res);
  free(k->sres);
  free(k->full);
  free(k->sfull);
  free(k->red);
  free(k->sred);
  free(k->rows);
  free(k);
  *calc = NULL;
}

int tpjb_analysis_coeffs_create(const tpjb_case *c, tpjb_bearing *b,
                                const tpjb_analysis_coeffs_request *rq,
                                tpjb_analysis_coeffs **out, tpjb_ctx *ctx) {
  *out = NULL;
  const int nf = rq->n_freq, ns = rq->n_speeds;
  if (nf < 1 || ns < 0)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "coefficients: at least one whirl frequency is needed");
  tpjb_analysis_coeffs *k = calloc(1, sizeof *k);
  if (!k) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
  k->b = b;
  k->nf = nf;
  k->ns = ns;
  k->freq = calloc((size_t)nf, sizeof *k->freq);
  k->ratio = calloc((size_t)nf, sizeof *k->ratio);
  k->speeds = calloc((size_t)ns + 1, sizeof *k->speeds);
  k->res = calloc(1, sizeof *k->res);
  k->full = calloc(1, sizeof *k->full);
  k->red = calloc((size_t)nf, sizeof *k->red);
  k->sres = calloc((size_t)ns + 1, sizeof *k->sres);
  k->sfull = calloc((size_t)ns + 1, sizeof *k->sfull);
  k->sred = calloc((size_t)(ns + 1) * (size_t)nf, sizeof *k->sred);
  k->rows = calloc((size_t)ns + 1, sizeof *k->rows);
  if (!(k->freq && k->ratio && k->speeds && k->res && k->full && k->red &&
        k->sres && k->sfull && k->sred && k->rows)) {
    tpjb_analysis_coeffs_destroy(&k);
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
  }
  memcpy(k->freq, rq->freq, (size_t)nf * sizeof *k->freq);
  for (int i = 0; i < nf; i++) k->ratio[i] = rq->ratio ? rq->ratio[i] : 0;
  if (ns) memcpy(k->speeds, rq->speeds, (size_t)ns * sizeof *k->speeds);
  tpjb_dyncoef_params_default(&k->dp);
  k->dp.pad_inertia = !rq->massless_pads;
  k->doc.c = c;
  k->doc.point.speed = c->operating.speed;
  k->doc.point.res = k->res;
  k->doc.speeds = k->rows;
  *out = k;
  return TPJB_SUCCESS;
}

/* Reduced coefficients of f at the requested frequencies. */
static int reduce_all(const tpjb_analysis_coeffs *k, const tpjb_dyncoef_full *f,
                      tpjb_dyncoef_reduced *red, tpjb_ctx *ctx) {
  for (int i = 0; i < k->nf; i++) {
    double W = k->ratio[i] ? k->freq[i] * f->speed : k->freq[i];
    int st = tpjb_dyncoef_reduce(f, W, &red[i], ctx);
    if (st < 0) return st;
  }
  return TPJB_SUCCESS;
}

int tpjb_analysis_coeffs_point(tpjb_analysis_coeffs *k, tpjb_ctx *ctx) {
  int st = tpjb_bearing_solve_static(k->b, ctx, k->res);
  k->doc.point.status = st;
  if (st >= 0 || st == TPJB_ERR_NOT_CONVERGED) /* design warnings, output.md */
    tpjb_bearing_warnings(k->doc.c, k->res, &k->res->warnings, ctx);
  if (st < 0) return st; /* not converged: the document has no coefficients */
  st = tpjb_dyncoef_compute(k->b, &k->dp, k->full, ctx);
  if (st == 0) st = reduce_all(k, k->full, k->red, ctx);
  if (st < 0) return st;
  /* quasi-static under JFO where the film re-forms (reynolds.md §7.1) */
  tpjb_bearing_warnings_coefficients(k->doc.c, k->res, &k->res->warnings);
  k->doc.point.full = k->full;
  k->doc.point.red = k->red;
  k->doc.point.n_red = k->nf;
  return st;
}

int tpjb_analysis_coeffs_speed(tpjb_analysis_coeffs *k, int i, tpjb_ctx *ctx) {
  if (i < 0 || i >= k->ns || !k->doc.point.full)
    return TPJB_ERROR(ctx, TPJB_ERR_INTERNAL, "speed table row %d out of order", i);
  tpjb_io_coeff_point *p = &k->rows[i];
  p->speed = k->speeds[i];
  p->res = &k->sres[i];
  int st = tpjb_dyncoef_at_speed(k->b, k->speeds[i], &k->dp, &k->sres[i], &k->sfull[i], ctx);
  if (st == 0) st = reduce_all(k, &k->sfull[i], &k->sred[(size_t)i * k->nf], ctx);
  p->status = st;
  /* each row's design warnings at its own speed (the bearing's case now
   * holds that speed), and the JFO quasi-static one (reynolds.md §7.1) */
  if (st >= 0 || st == TPJB_ERR_NOT_CONVERGED)
    tpjb_bearing_warnings(tpjb_bearing_case(k->b), &k->sres[i], &k->sres[i].warnings, ctx);
  if (st == 0)
    tpjb_bearing_warnings_coefficients(tpjb_bearing_case(k->b), &k->sres[i], &k->sres[i].warnings);
  if (st == 0) {
    p->full = &k->sfull[i];
    p->red = &k->sred[(size_t)i * k->nf];
    p->n_red = k->nf;
  }
  k->doc.n_speeds = i + 1;
  return st;
}

int tpjb_analysis_coeffs_table(tpjb_analysis_coeffs *k, tpjb_analysis_row_fn row, void *user,
                               tpjb_ctx *ctx) {
  for (int i = 0; i < k->ns && k->doc.point.full; i++) {
    const int sk = tpjb_analysis_coeffs_speed(k, i, ctx);
    if (sk == 0) continue;
    if (row) row(user, i, k->speeds[i], sk, tpjb_ctx_message(ctx));
    if (sk < 0 && sk != TPJB_ERR_NOT_CONVERGED && sk != TPJB_ERR_NO_SOLUTION) return sk;
    tpjb_ctx_clear(ctx);
  }
  return TPJB_SUCCESS;
}

const tpjb_io_coeffs *tpjb_analysis_coeffs_doc(const tpjb_analysis_coeffs *k) {
  return &k->doc;
}

/* ---- one call per document ------------------------------------------ */

int tpjb_analysis_exit_code(int status) {
  switch (status) {
  case TPJB_SUCCESS: return 0;
  case TPJB_ERR_INPUT: return 2;
  case TPJB_ERR_NOT_CONVERGED: return 3;
  case TPJB_ERR_NO_SOLUTION: return 4;
  case TPJB_ERR_IO: return 5;
  default: return status > 0 ? 0 : 1;
  }
}

int tpjb_analysis_need_bearing(const char *source, const tpjb_case *c, tpjb_ctx *ctx) {
  if (c->bearing.n_pads > 0) return TPJB_SUCCESS;
  /* the reader gives a rotor case without a bearing section its first
   * tpjb bearing case; with none the case has nothing for the bearing
   * commands (the bearing's own check would name a journal radius of 0) */
  return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                    "%s:1:1: a rotor case without a tpjb bearing (no bearing "
                    "section, and its supports are constant coefficients, "
                    "coefficient tables or rigid): no bearing to solve; run it "
                    "with tpjb rotor",
                    source ? source : TPJB_IO_DEFAULT_CASE);
}

int tpjb_analysis_read_case(const tpjb_analysis_in *in, tpjb_case *c, tpjb_ctx *ctx) {
  const char *name = in->text ? (in->source ? in->source : "<case text>")
                              : (in->source ? in->source : TPJB_IO_DEFAULT_CASE);
  int st = in->text ? tpjb_io_case_parse(in->text, strlen(in->text), name, in->sets,
                                         in->n_sets, c, ctx)
                    : tpjb_io_case_read(name, in->sets, in->n_sets, c, ctx);
  return st < 0 ? st : tpjb_analysis_need_bearing(name, c, ctx);
}

int tpjb_analysis_run(const tpjb_case *c, tpjb_bearing *b, tpjb_bearing_result *res,
                      tpjb_ctx *ctx) {
  int st = tpjb_bearing_solve_static(b, ctx, res);
  if (st >= 0 || st == TPJB_ERR_NOT_CONVERGED) { /* the result stands */
    char msg[1024];
    snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
    tpjb_bearing_warnings(c, res, &res->warnings, ctx);
    if (st != 0) TPJB_ERROR(ctx, st, "%s", msg); /* the solve's message stays */
  }
  return st;
}

/* A fatal design warning of a result that stands makes the status
 * TPJB_ERR_NO_SOLUTION with its text (the document stands, exit 4). */
static int fatal_warning(const tpjb_bearing_result *r, int st, tpjb_ctx *ctx) {
  const int f = tpjb_warnings_fatal(&r->warnings);
  if (f >= 0 && st >= 0)
    return TPJB_ERROR(ctx, TPJB_ERR_NO_SOLUTION, "no physical solution: %s: %s",
                      r->warnings.w[f].code, r->warnings.w[f].message);
  return st;
}

int tpjb_analysis_run_document(const tpjb_analysis_in *in, const char *dir, char **json,
                               tpjb_ctx *ctx) {
  *json = NULL;
  tpjb_case *c = malloc(sizeof *c);
  tpjb_bearing_result *res = calloc(1, sizeof *res);
  tpjb_bearing *b = NULL;
  int st = c && res ? tpjb_analysis_read_case(in, c, ctx)
                    : TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
  if (st >= 0) st = tpjb_bearing_create(c, ctx, &b);
  if (st >= 0) {
    st = tpjb_analysis_run(c, b, res, ctx);
    if (st >= 0 || st == TPJB_ERR_NOT_CONVERGED) { /* the summary stands */
      st = fatal_warning(res, st, ctx);
      *json = tpjb_io_summary_json(c, res, ctx);
      if (!*json) st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "summary document: out of memory");
      char msg[1024];
      snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
      int so = *json && dir ? tpjb_analysis_write_run(dir, c, b, res, NULL, ctx) : 0;
      if (so < 0) { /* the folder failed: that is the error */
        free(*json);
        *json = NULL;
        st = so;
      } else if (dir && st != 0) { /* keep the solve's message */
        TPJB_ERROR(ctx, st, "%s", msg);
      }
    }
  }
  tpjb_bearing_destroy(&b);
  free(res);
  free(c);
  return st;
}

/* The worst status of the coefficients document so far and its message:
 * a row that failed otherwise than by not converging or having no
 * solution, else no solution over not converged, else the first. */
typedef struct {
  int worst;
  char *saved;
  size_t size;
} table_worst;

static void table_row(void *user, int row, double speed, int sk, const char *message) {
  table_worst *t = user;
  (void)row;
  if (sk >= 0) return;
  const int fatal = sk != TPJB_ERR_NOT_CONVERGED && sk != TPJB_ERR_NO_SOLUTION;
  if (fatal || t->worst >= 0 ||
      (t->worst == TPJB_ERR_NOT_CONVERGED && sk == TPJB_ERR_NO_SOLUTION)) {
    snprintf(t->saved, t->size, "speed %g Hz: %s: %s", speed / (2 * TPJB_PI),
             tpjb_strerror(sk), message);
    t->worst = sk;
  }
}

int tpjb_analysis_coeffs_document(const tpjb_analysis_in *in, const tpjb_analysis_coeffs_request *rq,
                                  char **json, tpjb_ctx *ctx) {
  *json = NULL;
  tpjb_case *c = malloc(sizeof *c);
  tpjb_bearing *b = NULL;
  tpjb_analysis_coeffs *k = NULL;
  char saved[1024] = "";
  int st = c ? tpjb_analysis_read_case(in, c, ctx) : TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
  if (st >= 0) st = tpjb_bearing_create(c, ctx, &b);
  if (st >= 0) st = tpjb_analysis_coeffs_create(c, b, rq, &k, ctx);
  if (st >= 0) {
    st = tpjb_analysis_coeffs_point(k, ctx);
    int worst = st;
    const tpjb_warnings *w = &tpjb_analysis_coeffs_doc(k)->point.res->warnings;
    const int f = st >= 0 || st == TPJB_ERR_NOT_CONVERGED ? tpjb_warnings_fatal(w) : -1;
    if (f >= 0 && worst >= 0) { /* as tpjb coeffs: exit 4, the document stands */
      snprintf(saved, sizeof saved, "no physical solution: %s: %s", w->w[f].code,
               w->w[f].message);
      worst = TPJB_ERR_NO_SOLUTION;
    }
    /* the speed table as tpjb coeffs runs it: a failed row is reported
     * with the status it has there */
    table_worst tw = {worst, saved, sizeof saved};
    if (st >= 0 && worst != TPJB_ERR_NOMEM) tpjb_analysis_coeffs_table(k, table_row, &tw, ctx);
    worst = tw.worst;
    /* the document stands unless the operating point failed otherwise
     * than by not converging, or a row failed for another reason */
    if ((st >= 0 || st == TPJB_ERR_NOT_CONVERGED) &&
        (worst >= 0 || worst == TPJB_ERR_NOT_CONVERGED || worst == TPJB_ERR_NO_SOLUTION)) {
      *json = tpjb_io_coeffs_json(tpjb_analysis_coeffs_doc(k), ctx);
      if (!*json) worst = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "coefficients document: out of memory");
    }
    if (worst < 0 && saved[0] && worst != TPJB_ERR_NOMEM)
      TPJB_ERROR(ctx, worst, "%s", saved);
    st = worst;
  }
  tpjb_analysis_coeffs_destroy(&k);
  tpjb_bearing_destroy(&b);
  free(c);
  return st;
}

int tpjb_analysis_rotor_document(const tpjb_analysis_in *in, char **json, tpjb_ctx *ctx) {
  *json = NULL;
  const double t0 = tpjb_wall_time();
  tpjb_io_rotor_case *rc = malloc(sizeof *rc);
  tpjb_analysis_rotor *run = NULL;
  tpjb_io_rotor_results d;
  int st;
  if (!rc)
    st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
  else if (in->text)
    st = tpjb_io_rotor_parse(in->text, strlen(in->text),
                             in->source ? in->source : "<case text>", in->sets,
                             in->n_sets, rc, ctx);
  else
    st = tpjb_io_rotor_read(in->source, in->sets, in->n_sets, rc, ctx);
  if (st >= 0) st = tpjb_analysis_rotor_run(rc, &run, &d, ctx);
  if (st >= 0) {
    d.timing = tpjb_wall_time() - t0;
    *json = tpjb_io_rotor_json(&d, ctx);
    if (!*json) st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "rotor document: out of memory");
  }
  tpjb_analysis_rotor_destroy(&run);
  free(rc);
  return st;
}
