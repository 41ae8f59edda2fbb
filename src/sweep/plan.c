/* tpjb sweep: the plan (docs/user/sweep.md): the points from the case's
 * `sweep:` section and --sweep KEY=LIST, and the points' cases (the case
 * text with the point's values as --set overrides: the same parsing and
 * checks as a file). The folder's records are records.c's, the table
 * table.c's, the computation runner.c's.
 *
 * Points: the product of the keys' values, the last key fastest. Chains:
 * runs along the last key of at most TPJB_SWEEP_CHAIN points; a solver
 * warm-starts along a chain only, so that the results do not depend on
 * how the chains are shared among threads and ranks. */
#define _POSIX_C_SOURCE 200809L
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libfyaml.h>

#include "input/input_impl.h"
#include "output/output_impl.h"
#include "sweep_impl.h"

#define MAX_VALUES 100000
#define MAX_POINTS 1000000

/* ---- small helpers -------------------------------------------------------- */

static char *dup_n(const char *s, size_t n) {
  char *d = malloc(n + 1);
  if (d) {
    memcpy(d, s, n);
    d[n] = '\0';
  }
  return d;
}
static char *dup_s(const char *s) { return dup_n(s, strlen(s)); }

static void trim(const char **s, size_t *n) {
  while (*n && isspace((unsigned char)**s)) (*s)++, (*n)--;
  while (*n && isspace((unsigned char)(*s)[*n - 1])) (*n)--;
}

static int key_add_value(sweep_key *k, const char *v, size_t n,
                         tpjb_ctx *ctx) {
  if (k->n >= MAX_VALUES)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "sweep.%s: more than %d values",
                      k->path, MAX_VALUES);
  char **nv = realloc(k->vals, (k->n + 1) * sizeof *nv);
  if (!nv) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
  k->vals = nv;
  if (!(k->vals[k->n] = dup_n(v, n)))
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
  k->n++;
  return TPJB_SUCCESS;
}

static void key_clear(sweep_key *k) {
  for (int i = 0; i < k->n; i++) free(k->vals[i]);
  free(k->vals);
  k->vals = NULL;
  k->n = 0;
}

/* A range from..to in count values (spacing linear or log); the unit of
 * `from` is kept, `to` is converted to it when it has another. */
static int key_range(sweep_key *k, const char *where, const char *from,
                     const char *to, long count, int logsp, tpjb_units **u,
                     tpjb_ctx *ctx) {
  double a, b;
  const char *ua, *ub;
  size_t la, lb;
  if (count < 1 || count > MAX_VALUES)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s: sweep.%s: count must be in [1, %d], got %ld",
                      where, k->path, MAX_VALUES, count);
  if (tpjb__units_split(from, &a, &ua, &la, ctx) ||
      tpjb__units_split(to, &b, &ub, &lb, ctx))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s: sweep.%s: from and to must be numbers with an "
                      "optional unit, got '%s' and '%s'",
                      where, k->path, from, to);
  char unit[64];
  if (la >= sizeof unit) la = sizeof unit - 1;
  memcpy(unit, ua, la);
  unit[la] = '\0';
  if (la != lb || strncmp(ua, ub, la)) {
    if (!la || !lb)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "%s: sweep.%s: give from (%s) and to (%s) both with "
                        "a unit or both without",
                        where, k->path, from, to);
    if (!*u && tpjb_units_create(ctx, u))
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s: units: %s", where,
                        tpjb_ctx_message(ctx));
    if (tpjb__units_convert_to(*u, to, unit, "value", &b, ctx))
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "%s: sweep.%s: cannot convert to = '%s' to the unit "
                        "of from ('%s')",
                        where, k->path, to, unit);
  }
  if (logsp && (!(a * b > 0)))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s: sweep.%s: log spacing needs from and to of one "
                      "sign, not zero (got %g and %g)",
                      where, k->path, a, b);
  for (long i = 0; i < count; i++) {
    double t = count > 1 ? (double)i / (double)(count - 1) : 0.0;
    double x = logsp ? a * pow(b / a, t) : a + (b - a) * t;
    if (i == count - 1 && count > 1) x = b;
    char v[128];
    snprintf(v, sizeof v, "%.12g%s%s", x, la ? " " : "", unit);
    int st = key_add_value(k, v, strlen(v), ctx);
    if (st) return st;
  }
  return TPJB_SUCCESS;
}

/* A LIST of --sweep or a scalar of the sweep section: "a, b, c" (commas
 * outside brackets and quotes) or "from:to:count". */
static int key_parse_list(sweep_key *k, const char *where, const char *s,
                          tpjb_units **u, tpjb_ctx *ctx) {
  size_t n = strlen(s);
  int depth = 0, commas = 0, colons = 0;
  char quote = 0;
  for (size_t i = 0; i < n; i++) {
    char c = s[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') quote = c;
    else if (c == '[' || c == '{') depth++;
    else if (c == ']' || c == '}') depth--;
    else if (!depth && c == ',') commas++;
    else if (!depth && c == ':') colons++;
  }
  if (!commas && colons == 2) {
    const char *c1 = strchr(s, ':'), *c2 = strchr(c1 + 1, ':');
    char *from = dup_n(s, (size_t)(c1 - s)), *to = dup_n(c1 + 1, (size_t)(c2 - c1 - 1));
    char *end;
    long count = strtol(c2 + 1, &end, 10);
    while (*end && isspace((unsigned char)*end)) end++;
    int st;
    if (!from || !to) st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
    else if (*end || end == c2 + 1)
      st = TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s: sweep.%s: a range is from:to:count with an integer "
                      "count, got '%s'",
                      where, k->path, s);
    else
      st = key_range(k, where, from, to, count, 0, u, ctx);
    free(from);
    free(to);
    return st;
  }
  const char *p = s;
  depth = 0;
  quote = 0;
  for (size_t i = 0; i <= n; i++) {
    char c = s[i];
    if (quote) {
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '"' || c == '\'') quote = c;
    else if (c == '[' || c == '{') depth++;
    else if (c == ']' || c == '}') depth--;
    if ((c == ',' && !depth) || c == '\0') {
      const char *v = p;
      size_t vn = (size_t)(s + i - p);
      trim(&v, &vn);
      if (!vn)
        return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s: sweep.%s: empty value in '%s'",
                          where, k->path, s);
      int st = key_add_value(k, v, vn, ctx);
      if (st) return st;
      p = s + i + 1;
    }
  }
  return TPJB_SUCCESS;
}

/* ---- the sweep section of the case ------------------------------------- */

static void node_where(const char *file, struct fy_node *n, char *buf,
                       size_t size) {
  struct fy_token *t = n ? fy_node_get_scalar_token(n) : NULL;
  const struct fy_mark *m = t ? fy_token_start_mark(t) : NULL;
  if (m)
    snprintf(buf, size, "%s:%d:%d", file, m->line + 1, m->column + 1);
  else
    snprintf(buf, size, "%s", file);
}

static sweep_key *find_key(tpjb_sweep *s, const char *path, size_t n) {
  for (int i = 0; i < s->n_keys; i++)
    if (strlen(s->keys[i].path) == n && !strncmp(s->keys[i].path, path, n))
      return &s->keys[i];
  return NULL;
}

static int new_key(tpjb_sweep *s, const char *where, const char *path,
                   size_t n, sweep_key **out, tpjb_ctx *ctx) {
  sweep_key *k = find_key(s, path, n);
  if (k) {
    key_clear(k);
  } else {
    if (s->n_keys >= MAX_SWEEP_KEYS)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s: sweep: at most %d keys",
                        where, MAX_SWEEP_KEYS);
    if (n == 0 || n >= sizeof s->keys[0].path)
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s: sweep: bad key path", where);
    k = &s->keys[s->n_keys++];
    memcpy(k->path, path, n);
    k->path[n] = '\0';
  }
  for (size_t i = 0; i < n; i++)
    if (!(isalnum((unsigned char)path[i]) || strchr("_.[]", path[i])))
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "%s: sweep: bad key path '%s' (names separated by "
                        "dots, list entries as name[N])",
                        where, k->path);
  if (!strcmp(k->path, "sweep") || !strncmp(k->path, "sweep.", 6) ||
      !strcmp(k->path, "output") || !strncmp(k->path, "output.", 7))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s: sweep: '%s' cannot be swept (an input key of the "
                      "bearing, lubricant, operating, model, mesh or solver)",
                      where, k->path);
  *out = k;
  return TPJB_SUCCESS;
}

static int scalar_text(struct fy_node *n, char *buf, size_t size) {
  size_t len;
  const char *t = fy_node_get_scalar(n, &len);
  if (!t || len >= size) return -1;
  memcpy(buf, t, len);
  buf[len] = '\0';
  return 0;
}

static int read_section(tpjb_sweep *s, tpjb_units **u, tpjb_ctx *ctx) {
  struct fy_parse_cfg pc;
  memset(&pc, 0, sizeof pc);
  pc.flags = FYPCF_QUIET;
  struct fy_document *d = fy_document_build_from_string(&pc, s->text, s->len);
  if (!d) return TPJB_SUCCESS; /* the case reader reports syntax errors */
  struct fy_node *root = fy_document_root(d);
  struct fy_node *sw = root && fy_node_is_mapping(root)
                           ? fy_node_mapping_lookup_by_string(root, "sweep", 5)
                           : NULL;
  int st = TPJB_SUCCESS;
  void *it = NULL;
  struct fy_node_pair *p;
  while (sw && fy_node_is_mapping(sw) && !st &&
         (p = fy_node_mapping_iterate(sw, &it))) {
    struct fy_node *kn = fy_node_pair_key(p), *vn = fy_node_pair_value(p);
    char where[1200], path[200];
    node_where(s->source, kn, where, sizeof where);
    if (!kn || !fy_node_is_scalar(kn) || scalar_text(kn, path, sizeof path)) {
      st = TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s: sweep: expected key paths",
                      where);
      break;
    }
    if (!strcmp(path, "coefficients")) { /* an option of the sweep, not a key */
      char v[16];
      if (!vn || !fy_node_is_scalar(vn) || scalar_text(vn, v, sizeof v) ||
          (strcmp(v, "true") && strcmp(v, "false"))) {
        node_where(s->source, vn ? vn : kn, where, sizeof where);
        st = TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "%s: sweep.coefficients: expected true or false", where);
        break;
      }
      s->coefficients = !strcmp(v, "true");
      continue;
    }
    sweep_key *k;
    if ((st = new_key(s, where, path, strlen(path), &k, ctx))) break;
    if (vn && fy_node_is_sequence(vn)) {
      void *jt = NULL;
      struct fy_node *e;
      while (!st && (e = fy_node_sequence_iterate(vn, &jt))) {
        if (fy_node_is_scalar(e)) {
          char v[256];
          if (scalar_text(e, v, sizeof v))
            st = TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s: sweep.%s: value too long",
                            where, path);
          else
            st = key_add_value(k, v, strlen(v), ctx);
        } else {
          char *v = fy_emit_node_to_string(e, FYECF_MODE_FLOW_ONELINE | FYECF_WIDTH_INF);
          if (!v) st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
          else {
            const char *q = v;
            size_t qn = strlen(v);
            trim(&q, &qn);
            st = key_add_value(k, q, qn, ctx);
            free(v);
          }
        }
      }
    } else if (vn && fy_node_is_mapping(vn)) {
      char from[128] = "", to[128] = "", count[128] = "", spacing[128] = "linear";
      void *jt = NULL;
      struct fy_node_pair *q;
      while (!st && (q = fy_node_mapping_iterate(vn, &jt))) {
        char name[32], val[128];
        struct fy_node *qk = fy_node_pair_key(q), *qv = fy_node_pair_value(q);
        char w2[1200];
        node_where(s->source, qk, w2, sizeof w2);
        if (scalar_text(qk, name, sizeof name) || !qv || !fy_node_is_scalar(qv) ||
            scalar_text(qv, val, sizeof val)) {
          st = TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                          "%s: sweep.%s: a range is {from: A, to: B, count: N, "
                          "spacing: linear|log}",
                          w2, path);
        } else if (!strcmp(name, "from")) snprintf(from, sizeof from, "%s", val);
        else if (!strcmp(name, "to")) snprintf(to, sizeof to, "%s", val);
        else if (!strcmp(name, "count")) snprintf(count, sizeof count, "%s", val);
        else if (!strcmp(name, "spacing")) snprintf(spacing, sizeof spacing, "%s", val);
        else
          st = TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                          "%s: sweep.%s.%s: unknown key (expected one of: "
                          "from, to, count, spacing)",
                          w2, path, name);
      }
      if (!st && (!*from || !*to || !*count))
        st = TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "%s: sweep.%s: a range needs from, to and count", where,
                        path);
      if (!st && strcmp(spacing, "linear") && strcmp(spacing, "log"))
        st = TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "%s: sweep.%s.spacing: expected linear or log, got '%s'",
                        where, path, spacing);
      char *end;
      long c = strtol(count, &end, 10);
      if (!st && *end)
        st = TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "%s: sweep.%s.count: expected an integer, got '%s'",
                        where, path, count);
      if (!st) st = key_range(k, where, from, to, c, !strcmp(spacing, "log"), u, ctx);
    } else if (vn && fy_node_is_scalar(vn)) {
      char v[1024];
      if (scalar_text(vn, v, sizeof v))
        st = TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s: sweep.%s: value too long",
                        where, path);
      else
        st = key_parse_list(k, where, v, u, ctx);
    } else {
      st = TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s: sweep.%s: expected a list of values or {from, to, "
                      "count}",
                      where, path);
    }
    if (!st && k->n == 0)
      st = TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s: sweep.%s: no values", where, path);
  }
  fy_document_destroy(d);
  return st;
}

/* ---- the plan ------------------------------------------------------------ */

static int parse_point(const tpjb_sweep *s, const char *const *extra,
                       int n_extra, tpjb_units *u, tpjb_case *out,
                       tpjb_io_output *oo, tpjb_ctx *ctx) {
  int n = s->n_sets + n_extra;
  const char **sets = malloc((n + 1) * sizeof *sets);
  if (!sets) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
  for (int i = 0; i < s->n_sets; i++) sets[i] = s->sets[i];
  for (int i = 0; i < n_extra; i++) sets[s->n_sets + i] = extra[i];
  int st = tpjb__io_case_parse_output(s->text, s->len, s->source, sets, n, u,
                                      out, oo, ctx);
  free(sets);
  return st;
}

static void plan_hash(tpjb_sweep *s);

static int plan_create(const char *source, const char *const *sets, int n_sets,
                       const char *const *specs, int n_specs, int need_keys,
                       tpjb_ctx *ctx, tpjb_sweep **out);

int tpjb_sweep_create(const char *source, const char *const *sets,
                      int n_sets, const char *const *specs, int n_specs,
                      tpjb_ctx *ctx, tpjb_sweep **out) {
  return plan_create(source, sets, n_sets, specs, n_specs, 1, ctx, out);
}

int tpjb_sweep_check_case(const char *source, const char *const *sets, int n_sets,
                          tpjb_ctx *ctx) {
  tpjb_sweep *s = NULL;
  int st = plan_create(source, sets, n_sets, NULL, 0, 0, ctx, &s);
  tpjb_sweep_destroy(&s);
  return st;
}

/* need_keys 0: a case without a sweep: section is a plan of no points
 * (*out NULL, TPJB_SUCCESS), for tpjb_sweep_check_case */
static int plan_create(const char *source, const char *const *sets, int n_sets,
                       const char *const *specs, int n_specs, int need_keys,
                       tpjb_ctx *ctx, tpjb_sweep **out) {
  *out = NULL;
  tpjb_sweep *s = calloc(1, sizeof *s);
  if (!s) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
  tpjb_units *u = NULL;
  int st = tpjb__case_source(source, &s->text, &s->len, ctx);
  if (!st && !(s->source = dup_s(source)))
    st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
  if (!st && n_sets) {
    s->sets = calloc(n_sets, sizeof *s->sets);
    if (!s->sets) st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
    for (int i = 0; i < n_sets && !st; i++) {
      if (!(s->sets[i] = dup_s(sets[i])))
        st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
      s->n_sets = i + 1;
    }
  }
  /* the base case: the reader's own checks and messages first */
  if (!st && tpjb_units_create(ctx, &u)) st = TPJB_ERR_INPUT;
  if (!st) st = parse_point(s, NULL, 0, u, &s->base, &s->out, ctx);
  if (!st) st = read_section(s, &u, ctx);
  for (int i = 0; i < n_specs && !st; i++) {
    const char *eq = strchr(specs[i], '=');
    char where[300];
    snprintf(where, sizeof where, "--sweep %s", specs[i]);
    if (!eq || eq == specs[i] || !eq[1]) {
      st = TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s: expected KEY=LIST (e.g. operating.speed=\"2000 "
                      "rpm:8000 rpm:4\" or operating.load[2]=-500,-1000)",
                      where);
      break;
    }
    const char *kp = specs[i];
    size_t kn = (size_t)(eq - specs[i]);
    trim(&kp, &kn);
    sweep_key *k;
    if ((st = new_key(s, where, kp, kn, &k, ctx))) break;
    /* a key given again moves to the end: it becomes the fastest key */
    int at = (int)(k - s->keys);
    sweep_key tmp = *k;
    memmove(&s->keys[at], &s->keys[at + 1], (s->n_keys - at - 1) * sizeof tmp);
    s->keys[s->n_keys - 1] = tmp;
    k = &s->keys[s->n_keys - 1];
    st = key_parse_list(k, where, eq + 1, &u, ctx);
  }
  if (!st && s->n_keys == 0 && !need_keys) { /* nothing to check */
    tpjb_units_destroy(&u);
    tpjb_sweep_destroy(&s);
    return TPJB_SUCCESS;
  }
  if (!st && s->n_keys == 0)
    st = TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                    "%s: nothing to sweep (add a sweep: section to the case "
                    "or give --sweep KEY=LIST)",
                    source);
  /* every value of every key, alone on the base case */
  for (int i = 0; i < s->n_keys && !st; i++)
    for (int j = 0; j < s->keys[i].n && !st; j++) {
      char set[512];
      snprintf(set, sizeof set, "%s=%s", s->keys[i].path, s->keys[i].vals[j]);
      const char *e[1] = {set};
      tpjb_case c;
      st = parse_point(s, e, 1, u, &c, NULL, ctx);
      if (st) {
        char msg[900];
        snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(ctx));
        st = TPJB_ERROR(ctx, st, "%s: sweep.%s, value %d ('%s'): %s", source,
                        s->keys[i].path, j + 1, s->keys[i].vals[j], msg);
      } else if (c.bearing.n_pads > s->max_pads) {
        s->max_pads = c.bearing.n_pads;
      }
    }
  if (!st) {
    double np = 1;
    for (int i = 0; i < s->n_keys; i++) np *= s->keys[i].n;
    if (np > MAX_POINTS)
      st = TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s: sweep: %.0f points (at most %d)",
                      source, np, MAX_POINTS);
    s->n_points = (int)np;
    int nl = s->keys[s->n_keys - 1].n;
    int per = (nl + TPJB_SWEEP_CHAIN - 1) / TPJB_SWEEP_CHAIN;
    s->n_chains = s->n_points / nl * per;
    const char *last = s->keys[s->n_keys - 1].path;
    s->warm = !strncmp(last, "operating.", 10) && strncmp(last, "operating.rotation", 18);
    if (s->base.bearing.n_pads > s->max_pads) s->max_pads = s->base.bearing.n_pads;
  }
  if (!st) {
    s->state = calloc(1, sizeof *s->state);
    if (s->state) s->state->done = calloc((size_t)s->n_points, 1);
    if (!s->state || !s->state->done) st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
    else plan_hash(s);
  }
  tpjb_units_destroy(&u);
  if (st) {
    tpjb_sweep_destroy(&s);
    return st;
  }
  *out = s;
  return TPJB_SUCCESS;
}

void tpjb_sweep_destroy(tpjb_sweep **sp) {
  if (!sp || !*sp) return;
  tpjb_sweep *s = *sp;
  for (int i = 0; i < s->n_keys; i++) key_clear(&s->keys[i]);
  for (int i = 0; i < s->n_sets; i++) free(s->sets[i]);
  free(s->sets);
  free(s->text);
  free(s->source);
  if (s->state) free(s->state->done);
  free(s->state);
  free(s);
  *sp = NULL;
}

int tpjb_sweep_n_points(const tpjb_sweep *s) { return s->n_points; }
int tpjb_sweep_n_keys(const tpjb_sweep *s) { return s->n_keys; }
const char *tpjb_sweep_key(const tpjb_sweep *s, int key) {
  return key >= 0 && key < s->n_keys ? s->keys[key].path : NULL;
}
int tpjb_sweep_n_chains(const tpjb_sweep *s) { return s->n_chains; }
int tpjb_sweep_warm(const tpjb_sweep *s) { return s->warm; }
const tpjb_io_output *tpjb_sweep_output(const tpjb_sweep *s) {
  return &s->out;
}

void tpjb_sweep_chain(const tpjb_sweep *s, int chain, int *first,
                      int *n) {
  int nl = s->keys[s->n_keys - 1].n;
  int per = (nl + TPJB_SWEEP_CHAIN - 1) / TPJB_SWEEP_CHAIN;
  int run = chain / per, seg = chain % per;
  /* segments of nearly equal length along the last key */
  int a = (int)((long)seg * nl / per), b = (int)((long)(seg + 1) * nl / per);
  *first = run * nl + a;
  *n = b - a;
}

int tpjb__sweep_value_index(const tpjb_sweep *s, int k, int i) {
  int idx = k;
  for (int j = s->n_keys - 1; j > i; j--) idx /= s->keys[j].n;
  return idx % s->keys[i].n;
}

int tpjb_sweep_point_case(const tpjb_sweep *s, int k, tpjb_units *u,
                          tpjb_case *out, tpjb_ctx *ctx) {
  if (k < 0 || k >= s->n_points)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "sweep: no point %d", k);
  char *sets[MAX_SWEEP_KEYS];
  int st = TPJB_SUCCESS;
  for (int i = 0; i < s->n_keys; i++) {
    const char *v = s->keys[i].vals[tpjb__sweep_value_index(s, k, i)];
    size_t n = strlen(s->keys[i].path) + strlen(v) + 2;
    sets[i] = malloc(n);
    if (sets[i]) snprintf(sets[i], n, "%s=%s", s->keys[i].path, v);
    else st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
  }
  if (!st) st = parse_point(s, (const char *const *)sets, s->n_keys, u, out, NULL, ctx);
  for (int i = 0; i < s->n_keys; i++) free(sets[i]);
  return st;
}

void tpjb_sweep_point_label(const tpjb_sweep *s, int k, char *label,
                            size_t n) {
  size_t j = 0;
  label[0] = '\0';
  for (int i = 0; i < s->n_keys && j < n; i++)
    j += (size_t)snprintf(label + j, n - j, "%s%s=%s", i ? ", " : "",
                          s->keys[i].path, s->keys[i].vals[tpjb__sweep_value_index(s, k, i)]);
}

/* ---- the plan's text and hash ------------------------------------------- */

static unsigned long long fnv1a(const char *s, size_t n) {
  unsigned long long h = 1469598103934665603ull;
  for (size_t i = 0; i < n; i++) {
    h ^= (unsigned char)s[i];
    h *= 1099511628211ull;
  }
  return h;
}

json_t *tpjb__sweep_plan_json(const tpjb_sweep *s, int stamped) {
  json_t *o = json_object();
  char hash[32];
  snprintf(hash, sizeof hash, "%016llx", fnv1a(s->text, s->len));
  json_object_set_new(o, "case", json_string(s->base.name));
  json_object_set_new(o, "source", json_string(s->source));
  json_object_set_new(o, "case_text_fnv1a", json_string(hash));
  json_t *sets = json_array();
  for (int i = 0; i < s->n_sets; i++) json_array_append_new(sets, json_string(s->sets[i]));
  json_object_set_new(o, "sets", sets);
  json_t *keys = json_array();
  for (int i = 0; i < s->n_keys; i++) {
    json_t *vals = json_array();
    for (int j = 0; j < s->keys[i].n; j++)
      json_array_append_new(vals, json_string(s->keys[i].vals[j]));
    json_array_append_new(keys, json_pack("{s:s,s:o}", "key", s->keys[i].path,
                                          "values", vals));
  }
  json_object_set_new(o, "keys", keys);
  json_object_set_new(o, "points", json_integer(s->n_points));
  json_object_set_new(o, "chain_length", json_integer(TPJB_SWEEP_CHAIN));
  json_object_set_new(o, "chains", json_integer(s->n_chains));
  json_object_set_new(o, "warm_start", json_boolean(s->warm));
  if (s->coefficients) json_object_set_new(o, "coefficients", json_true());
  if (stamped) {
    json_object_set_new(o, "plan_hash", json_string(s->plan_hash));
    json_object_set_new(o, "version", json_string(TPJB_VERSION_STRING));
  }
  return o;
}

/* The plan's hash: FNV-1a of its canonical text (keys sorted, compact,
 * without the program version), so that equal plans have equal hashes. */
static void plan_hash(tpjb_sweep *s) {
  json_t *o = tpjb__sweep_plan_json(s, 0);
  char *t = o ? json_dumps(o, JSON_COMPACT | JSON_SORT_KEYS) : NULL;
  snprintf(s->plan_hash, sizeof s->plan_hash, "%016llx",
           t ? fnv1a(t, strlen(t)) : 0ull);
  free(t);
  json_decref(o);
}

const char *tpjb_sweep_plan_hash(const tpjb_sweep *s) { return s->plan_hash; }

void tpjb_sweep_set_coefficients(tpjb_sweep *s, int on) {
  s->coefficients = on != 0;
  plan_hash(s);
}
int tpjb_sweep_coefficients(const tpjb_sweep *s) { return s->coefficients; }
