/* tpjb io: sweeps (docs/user/sweep.md): the plan of points from the case's
 * `sweep:` section and --sweep KEY=LIST, the points' cases (the case text
 * with the point's values as --set overrides: the same parsing and checks
 * as a file), one record file per point (resumable), and the table.
 *
 *   DIR/sweep_plan.json     the plan; a rerun must find the same plan
 *   DIR/points/pNNNNNN.json one record per point: values, status, exit
 *                           code, error message, results
 *   DIR/sweep.csv, DIR/sweep.json  the table of every recorded point
 *   DIR/sweep.h5            the same table in HDF5 (output.format: hdf5)
 *   DIR/plots/sweep_*.png|svg      the sweep plots
 *
 * Points: the product of the keys' values, the last key fastest. Chains:
 * runs along the last key of at most TPJB_SWEEP_CHAIN points; a solver
 * warm-starts along a chain only, so that the results do not depend on
 * how the chains are shared among threads and ranks. */
#define _POSIX_C_SOURCE 200809L
#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <libfyaml.h>

#include "io_impl.h"
#include "post_impl.h"
#include "sweep_impl.h"

#define MAX_SWEEP_KEYS 8
#define MAX_VALUES 100000
#define MAX_POINTS 1000000
#define RAD2DEG (180.0 / TPJB_PI)
#define K2C(T) ((T)-273.15)

typedef struct {
  char path[200];
  int n;
  char **vals;
} sweep_key;

struct tpjb_io_sweep {
  char *source;
  char *text;
  size_t len;
  char **sets;
  int n_sets;
  tpjb_io_output out;
  tpjb_case base;
  int n_keys;
  sweep_key keys[MAX_SWEEP_KEYS];
  int n_points;
  int n_chains;
  int warm;
  int max_pads;
  char plan_hash[20]; /* of the plan (sweep_plan.json without version) */
  /* what the folder holds, learnt as the sweep goes (the sweep itself is
   * shared read-only by the threads; each point is one thread's) */
  struct sweep_state {
    unsigned char *done; /* n_points: 1 = a record of this plan is there */
    int dropped;         /* records found by prepare and not used */
    int other;           /* the folder held another plan */
  } *state;
};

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

static sweep_key *find_key(tpjb_io_sweep *s, const char *path, size_t n) {
  for (int i = 0; i < s->n_keys; i++)
    if (strlen(s->keys[i].path) == n && !strncmp(s->keys[i].path, path, n))
      return &s->keys[i];
  return NULL;
}

static int new_key(tpjb_io_sweep *s, const char *where, const char *path,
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

static int read_section(tpjb_io_sweep *s, tpjb_units **u, tpjb_ctx *ctx) {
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

static int parse_point(const tpjb_io_sweep *s, const char *const *extra,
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

static void plan_hash(tpjb_io_sweep *s);

int tpjb_io_sweep_create(const char *source, const char *const *sets,
                         int n_sets, const char *const *specs, int n_specs,
                         tpjb_ctx *ctx, tpjb_io_sweep **out) {
  *out = NULL;
  tpjb_io_sweep *s = calloc(1, sizeof *s);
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
    tpjb_io_sweep_destroy(&s);
    return st;
  }
  *out = s;
  return TPJB_SUCCESS;
}

void tpjb_io_sweep_destroy(tpjb_io_sweep **sp) {
  if (!sp || !*sp) return;
  tpjb_io_sweep *s = *sp;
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

int tpjb_io_sweep_n_points(const tpjb_io_sweep *s) { return s->n_points; }
int tpjb_io_sweep_n_keys(const tpjb_io_sweep *s) { return s->n_keys; }
const char *tpjb_io_sweep_key(const tpjb_io_sweep *s, int key) {
  return key >= 0 && key < s->n_keys ? s->keys[key].path : NULL;
}
int tpjb_io_sweep_n_chains(const tpjb_io_sweep *s) { return s->n_chains; }
int tpjb_io_sweep_warm(const tpjb_io_sweep *s) { return s->warm; }
const tpjb_io_output *tpjb_io_sweep_output(const tpjb_io_sweep *s) {
  return &s->out;
}

void tpjb_io_sweep_chain(const tpjb_io_sweep *s, int chain, int *first,
                         int *n) {
  int nl = s->keys[s->n_keys - 1].n;
  int per = (nl + TPJB_SWEEP_CHAIN - 1) / TPJB_SWEEP_CHAIN;
  int run = chain / per, seg = chain % per;
  /* segments of nearly equal length along the last key */
  int a = (int)((long)seg * nl / per), b = (int)((long)(seg + 1) * nl / per);
  *first = run * nl + a;
  *n = b - a;
}

/* Value index of key i at point k. */
static int value_index(const tpjb_io_sweep *s, int k, int i) {
  int idx = k;
  for (int j = s->n_keys - 1; j > i; j--) idx /= s->keys[j].n;
  return idx % s->keys[i].n;
}

int tpjb_io_sweep_point_case(const tpjb_io_sweep *s, int k, tpjb_units *u,
                             tpjb_case *out, tpjb_ctx *ctx) {
  if (k < 0 || k >= s->n_points)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "sweep: no point %d", k);
  char *sets[MAX_SWEEP_KEYS];
  int st = TPJB_SUCCESS;
  for (int i = 0; i < s->n_keys; i++) {
    const char *v = s->keys[i].vals[value_index(s, k, i)];
    size_t n = strlen(s->keys[i].path) + strlen(v) + 2;
    sets[i] = malloc(n);
    if (sets[i]) snprintf(sets[i], n, "%s=%s", s->keys[i].path, v);
    else st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "out of memory");
  }
  if (!st) st = parse_point(s, (const char *const *)sets, s->n_keys, u, out, NULL, ctx);
  for (int i = 0; i < s->n_keys; i++) free(sets[i]);
  return st;
}

void tpjb_io_sweep_point_label(const tpjb_io_sweep *s, int k, char *label,
                               size_t n) {
  size_t j = 0;
  label[0] = '\0';
  for (int i = 0; i < s->n_keys && j < n; i++)
    j += (size_t)snprintf(label + j, n - j, "%s%s=%s", i ? ", " : "",
                          s->keys[i].path, s->keys[i].vals[value_index(s, k, i)]);
}

/* ---- the folder ----------------------------------------------------------- */

static unsigned long long fnv1a(const char *s, size_t n) {
  unsigned long long h = 1469598103934665603ull;
  for (size_t i = 0; i < n; i++) {
    h ^= (unsigned char)s[i];
    h *= 1099511628211ull;
  }
  return h;
}

static json_t *plan_json(const tpjb_io_sweep *s, int stamped) {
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
  if (stamped) {
    json_object_set_new(o, "plan_hash", json_string(s->plan_hash));
    json_object_set_new(o, "version", json_string(TPJB_VERSION_STRING));
  }
  return o;
}

/* The plan's hash: FNV-1a of its canonical text (keys sorted, compact,
 * without the program version), so that equal plans have equal hashes. */
static void plan_hash(tpjb_io_sweep *s) {
  json_t *o = plan_json(s, 0);
  char *t = o ? json_dumps(o, JSON_COMPACT | JSON_SORT_KEYS) : NULL;
  snprintf(s->plan_hash, sizeof s->plan_hash, "%016llx",
           t ? fnv1a(t, strlen(t)) : 0ull);
  free(t);
  json_decref(o);
}

const char *tpjb_io_sweep_plan_hash(const tpjb_io_sweep *s) { return s->plan_hash; }

int tpjb_io_sweep_dropped(const tpjb_io_sweep *s, int *other) {
  if (other) *other = s->state->other;
  return s->state->dropped;
}

/* 1 when the file is the record of point k of this plan. */
static int record_valid(const tpjb_io_sweep *s, const char *path, int k) {
  json_error_t e;
  json_t *rec = json_load_file(path, 0, &e);
  const char *h = rec ? json_string_value(json_object_get(rec, "plan_hash")) : NULL;
  int ok = rec && json_is_integer(json_object_get(rec, "index")) &&
           json_integer_value(json_object_get(rec, "index")) == k && h &&
           !strcmp(h, s->plan_hash);
  json_decref(rec);
  return ok;
}

static int write_json(const char *path, json_t *o, tpjb_ctx *ctx) {
  char *t = json_dumps(o, JSON_INDENT(2) | JSON_REAL_PRECISION(17));
  if (!t) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "%s: out of memory", path);
  tpjb__sbuf b = {0};
  tpjb__sbuf_printf(&b, "%s\n", t);
  free(t);
  int st = tpjb__sbuf_write(&b, path, ctx);
  tpjb__sbuf_free(&b);
  return st;
}

/* The point number of a record's file name pNNNNNN.json, or -1. */
static int record_index(const char *name) {
  int k = -1, len = 0;
  if (sscanf(name, "p%6d.json%n", &k, &len) != 1 || len != (int)strlen(name) ||
      strlen(name) != 12)
    return -1;
  return k;
}

int tpjb_io_sweep_prepare(const tpjb_io_sweep *s, const tpjb_io_folder *f,
                          const char *dir, tpjb_ctx *ctx) {
  char path[1200], pts[1200];
  struct sweep_state *ss = s->state;
  ss->dropped = ss->other = 0;
  memset(ss->done, 0, (size_t)s->n_points);
  int st = tpjb__ensure_dir(dir, ctx);
  if (st) return st;
  snprintf(path, sizeof path, "%s/sweep_plan.json", dir);
  snprintf(pts, sizeof pts, "%s/points", dir);
  json_t *plan = plan_json(s, 1);
  int same = 0;
  if (access(path, F_OK) == 0) {
    json_error_t e;
    json_t *old = json_load_file(path, 0, &e);
    json_t *a = json_deep_copy(plan), *b = old ? json_deep_copy(old) : NULL;
    if (a) json_object_del(a, "version"), json_object_del(a, "plan_hash");
    if (b) json_object_del(b, "version"), json_object_del(b, "plan_hash");
    same = a && b && json_equal(a, b);
    ss->other = !same;
    json_decref(a);
    json_decref(b);
    json_decref(old);
  }
  /* the records there: kept when they are this plan's, otherwise not used */
  int had = tpjb__folder_had_result(f);
  DIR *d = had ? opendir(pts) : NULL;
  struct dirent *de;
  while (d && !st && (de = readdir(d))) {
    int k = record_index(de->d_name);
    char rf[1500];
    snprintf(rf, sizeof rf, "%s/%s", pts, de->d_name);
    if (k < 0) {
      /* the temporary file of a record being written when a run was killed */
      if (strstr(de->d_name, ".tmp") && tpjb__folder_is_own("points", de->d_name))
        unlink(rf);
      continue;
    }
    if (same && k < s->n_points && record_valid(s, rf, k)) {
      ss->done[k] = 1;
      continue;
    }
    ss->dropped++;
    if (unlink(rf) != 0 && errno != ENOENT)
      st = TPJB_ERROR(ctx, TPJB_ERR_IO,
                      "%s: cannot remove this record of another sweep plan: %s",
                      rf, strerror(errno));
  }
  if (d) closedir(d);
  /* everything else of an earlier result (the table and plots are written
   * again at the end; a run's or a rotor's files do not belong here) */
  if (!st && had) st = tpjb__folder_clean(dir, 1, NULL, ctx);
  if (!st) st = tpjb__ensure_dir(pts, ctx);
  if (!st) st = write_json(path, plan, ctx);
  json_decref(plan);
  return st;
}

static void record_path(const char *dir, int k, char *path, size_t n) {
  snprintf(path, n, "%s/points/p%06d.json", dir, k);
}

int tpjb_io_sweep_point_done(const tpjb_io_sweep *s, const char *dir, int k) {
  if (k < 0 || k >= s->n_points) return 0;
  if (s->state->done[k]) return 1;
  /* a record written since (another MPI rank's) counts once it is checked */
  char path[1200];
  record_path(dir, k, path, sizeof path);
  if (access(path, F_OK) != 0 || !record_valid(s, path, k)) return 0;
  s->state->done[k] = 1;
  return 1;
}

/* Columns of the table (after index, the keys, status, exit_code, error). */
static const char *const COLS[] = {
    "converged", "iterations", "residual", "speed_hz", "speed_rpm", "load_x_N",
    "load_y_N", "e_x_m", "e_y_m", "eccentricity_ratio", "attitude_angle_deg",
    "sommerfeld", "h_min_m", "p_max_Pa", "T_max_C", "power_loss_W",
    "flow_leading_edge_m3s", "flow_trailing_edge_m3s", "flow_side_leakage_m3s",
    "journal_temperature_C", "supply_temperature_C", "thd_iterations",
    "warnings"};
#define N_COLS ((int)(sizeof COLS / sizeof COLS[0]))
static const char *const PAD_COLS[] = {"tilt_rad", "h_min_m", "p_max_Pa",
                                       "T_max_C", "T_75_C"};
#define N_PAD_COLS 5

int tpjb_io_sweep_record(const tpjb_io_sweep *s, const char *dir, int k,
                         const tpjb_case *c, int status, int exit_code,
                         const char *message, const tpjb_bearing_result *r,
                         tpjb_ctx *ctx) {
  json_t *o = json_object();
  /* the design warnings (docs/user/output.md "Warnings"); a physically
   * meaningless result is exit 4, as `tpjb run` gives it */
  tpjb_warnings wl;
  tpjb_warnings_init(&wl);
  if (r && c) {
    wl = r->warnings;
    if (!wl.computed) tpjb_bearing_warnings(c, r, &wl, ctx);
    int f = tpjb_warnings_fatal(&wl);
    if (f >= 0 && exit_code == 0) {
      status = TPJB_ERR_NO_SOLUTION;
      exit_code = 4;
      message = wl.w[f].message;
    }
  }
  json_object_set_new(o, "index", json_integer(k));
  json_object_set_new(o, "plan_hash", json_string(s->plan_hash));
  json_t *vals = json_object();
  for (int i = 0; i < s->n_keys; i++)
    json_object_set_new(vals, s->keys[i].path,
                        json_string(s->keys[i].vals[value_index(s, k, i)]));
  json_object_set_new(o, "values", vals);
  json_object_set_new(o, "status", json_string(tpjb_strerror(status)));
  json_object_set_new(o, "exit_code", json_integer(exit_code));
  json_object_set_new(o, "error", message && *message && status != TPJB_SUCCESS
                                      ? json_string(message) : json_null());
  if (r && c) {
    int thd = c->model.level >= TPJB_LEVEL_THD;
    double Ts = thd ? r->T_supply : tpjb_operating_supply_temperature(&c->operating);
    double Tj = thd ? r->T_journal : isnan(c->operating.T_journal) ? Ts : c->operating.T_journal;
    double v[N_COLS] = {
        r->converged, r->iterations, r->residual,
        c->operating.speed / (2 * TPJB_PI), c->operating.speed * 60 / (2 * TPJB_PI),
        r->load[0], r->load[1], r->journal[0], r->journal[1],
        r->eccentricity_ratio, r->attitude_angle * RAD2DEG, r->sommerfeld,
        r->h_min, r->p_max, K2C(r->T_max), r->power_loss, r->flow_lead,
        r->flow_trail, r->flow_side, K2C(Tj), K2C(Ts), r->thd_iterations,
        wl.n + wl.dropped};
    json_t *row = json_object();
    for (int i = 0; i < N_COLS; i++) {
      if (i == 0) json_object_set_new(row, COLS[i], json_boolean(r->converged));
      else if (i == 1 || i >= N_COLS - 2) /* thd_iterations, warnings */
        json_object_set_new(row, COLS[i], json_integer((json_int_t)v[i]));
      else json_object_set_new(row, COLS[i], tpjb__json_num(v[i]));
    }
    for (int p = 0; p < r->n_pads; p++) {
      const tpjb_pad_result *pr = &r->pads[p];
      double pv[N_PAD_COLS] = {pr->q[TPJB_Q_TILT], pr->h_min, pr->p_max,
                               K2C(pr->T_max), K2C(thd ? pr->T_75 : Ts)};
      for (int q = 0; q < N_PAD_COLS; q++) {
        char name[48];
        snprintf(name, sizeof name, "pad%d_%s", p + 1, PAD_COLS[q]);
        json_object_set_new(row, name, tpjb__json_num(pv[q]));
      }
    }
    json_object_set_new(o, "row", row);
    json_object_set_new(o, "warnings", tpjb__warnings_json(&wl));
  } else {
    json_object_set_new(o, "row", json_null());
  }
  char path[1200];
  record_path(dir, k, path, sizeof path);
  int st = write_json(path, o, ctx);
  json_decref(o);
  if (!st && k >= 0 && k < s->n_points) s->state->done[k] = 1;
  return st;
}

/* ---- the table ------------------------------------------------------------ */

double tpjb__sweep_value(const tpjb__sweep_table *t, int point, int col) {
  if (col < 0 || col >= t->n_cols || point < 0 || point >= t->n_points) return NAN;
  return t->v[(size_t)point * t->n_cols + col];
}

int tpjb__sweep_col(const tpjb__sweep_table *t, const char *name) {
  for (int c = 0; c < t->n_cols; c++)
    if (!strcmp(t->cols[c], name)) return c;
  return -1;
}

int tpjb__sweep_groups(const tpjb__sweep_table *t) { return t->n_groups; }

int tpjb__sweep_group_points(const tpjb__sweep_table *t, int g, int xc,
                             int *idx) {
  int m = 0;
  for (int k = 0; k < t->n_points; k++)
    if (t->group[k] == g) {
      double x = tpjb__sweep_value(t, k, xc);
      int a = m++;
      while (a > 0 && tpjb__sweep_value(t, idx[a - 1], xc) > x) {
        idx[a] = idx[a - 1];
        a--;
      }
      idx[a] = k;
    }
  return m;
}

void tpjb__sweep_group_label(const tpjb__sweep_table *t, int g, char *buf,
                             size_t n) {
  snprintf(buf, n, "%s", g >= 0 && g < t->n_groups ? t->glabel[g] : "");
}

static void csv_text(tpjb__sbuf *b, const char *s) {
  int q = strpbrk(s, ",\"\n") != NULL;
  if (!q) {
    tpjb__sbuf_printf(b, "%s", s);
    return;
  }
  tpjb__sbuf_printf(b, "\"");
  for (; *s; s++) {
    if (*s == '"') tpjb__sbuf_printf(b, "\"\"");
    else if (*s == '\n') tpjb__sbuf_printf(b, " ");
    else tpjb__sbuf_append(b, s, 1);
  }
  tpjb__sbuf_printf(b, "\"");
}

int tpjb_io_sweep_finish(const tpjb_io_sweep *s, const char *dir,
                         unsigned plot_formats, int *n_missing, int *n_failed,
                         int *worst, tpjb_ctx *ctx) {
  *n_missing = *n_failed = *worst = 0;
  int npc = s->max_pads * N_PAD_COLS;
  int ncols = N_COLS + npc;
  tpjb__sweep_table t;
  memset(&t, 0, sizeof t);
  snprintf(t.case_name, sizeof t.case_name, "%s", s->base.name);
  t.n_cols = ncols;
  t.cols = calloc(ncols, sizeof *t.cols);
  t.v = malloc((size_t)s->n_points * ncols * sizeof *t.v);
  t.group = calloc(s->n_points, sizeof *t.group);
  int *ids = calloc(s->n_points, sizeof *ids);
  /* the text and integer columns per recorded row, for sweep.h5 (the
   * strings are borrowed from the plan and the records) */
  int h5 = s->out.format == TPJB_FORMAT_HDF5;
  int *codes = h5 ? calloc(s->n_points, sizeof *codes) : NULL;
  const char **texts = h5 ? calloc((size_t)s->n_points * (s->n_keys + 2), sizeof *texts)
                          : NULL;
  if (!t.cols || !t.v || !t.group || !ids || (h5 && (!codes || !texts))) {
    free(t.cols);
    free(t.v);
    free(t.group);
    free(ids);
    free(codes);
    free(texts);
    return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "sweep table: out of memory");
  }
  for (int c = 0; c < N_COLS; c++) snprintf(t.cols[c], 48, "%s", COLS[c]);
  for (int p = 0; p < s->max_pads; p++)
    for (int q = 0; q < N_PAD_COLS; q++)
      snprintf(t.cols[N_COLS + p * N_PAD_COLS + q], 48, "pad%d_%s", p + 1, PAD_COLS[q]);
  /* the x key of the plots: speed when swept, else the last key; groups:
   * the combinations of the other keys */
  int xkey = s->n_keys - 1;
  for (int i = 0; i < s->n_keys; i++)
    if (!strcmp(s->keys[i].path, "operating.speed")) xkey = i;
  int ngroups = 1;
  for (int i = 0; i < s->n_keys; i++)
    if (i != xkey) ngroups *= s->keys[i].n;
  t.n_groups = ngroups;
  t.glabel = calloc(ngroups, sizeof *t.glabel);

  tpjb__sbuf csv = {0};
  tpjb__sbuf_printf(&csv, "index");
  for (int i = 0; i < s->n_keys; i++) {
    tpjb__sbuf_printf(&csv, ",");
    csv_text(&csv, s->keys[i].path);
  }
  tpjb__sbuf_printf(&csv, ",status,exit_code,error");
  for (int c = 0; c < ncols; c++) tpjb__sbuf_printf(&csv, ",%s", t.cols[c]);
  tpjb__sbuf_printf(&csv, "\n");
  json_t *points = json_array();
  int st = TPJB_SUCCESS, m = 0;
  for (int k = 0; k < s->n_points && !st; k++) {
    char path[1200];
    record_path(dir, k, path, sizeof path);
    if (access(path, F_OK) != 0) {
      (*n_missing)++;
      continue;
    }
    json_error_t e;
    json_t *rec = json_load_file(path, 0, &e);
    const char *rh = rec ? json_string_value(json_object_get(rec, "plan_hash")) : NULL;
    if (!rec || json_integer_value(json_object_get(rec, "index")) != k || !rh ||
        strcmp(rh, s->plan_hash)) {
      /* not this plan's record of point k: not used (the next run drops
       * it and computes the point) */
      json_decref(rec);
      (*n_missing)++;
      continue;
    }
    int code = (int)json_integer_value(json_object_get(rec, "exit_code"));
    const char *status = json_string_value(json_object_get(rec, "status"));
    const char *err = json_string_value(json_object_get(rec, "error"));
    json_t *row = json_object_get(rec, "row");
    if (code) (*n_failed)++;
    if (code > *worst) *worst = code;
    tpjb__sbuf_printf(&csv, "%d", k);
    for (int i = 0; i < s->n_keys; i++) {
      tpjb__sbuf_printf(&csv, ",");
      csv_text(&csv, s->keys[i].vals[value_index(s, k, i)]);
    }
    tpjb__sbuf_printf(&csv, ",%s,%d,", status ? status : "", code);
    if (err) csv_text(&csv, err);
    for (int c = 0; c < ncols; c++) {
      json_t *x = json_is_object(row) ? json_object_get(row, t.cols[c]) : NULL;
      double v = json_is_boolean(x) ? (double)json_is_true(x)
                 : json_is_number(x) ? json_number_value(x) : NAN;
      t.v[(size_t)m * ncols + c] = v;
      if (json_is_boolean(x)) tpjb__sbuf_printf(&csv, ",%s", json_is_true(x) ? "true" : "false");
      else if (json_is_integer(x)) tpjb__sbuf_printf(&csv, ",%lld", (long long)json_integer_value(x));
      else if (isfinite(v)) tpjb__sbuf_printf(&csv, ",%.10g", v);
      else tpjb__sbuf_printf(&csv, ",");
    }
    tpjb__sbuf_printf(&csv, "\n");
    int g = 0;
    for (int i = 0; i < s->n_keys; i++)
      if (i != xkey) g = g * s->keys[i].n + value_index(s, k, i);
    t.group[m] = g;
    if (t.glabel && !t.glabel[g][0]) {
      size_t j = 0;
      for (int i = 0; i < s->n_keys && j < 96; i++)
        if (i != xkey)
        {
          const char *sh = strrchr(s->keys[i].path, '.'); /* short name */
          j += (size_t)snprintf(t.glabel[g] + j, 96 - j, "%s%s=%s", j ? ", " : "",
                                sh ? sh + 1 : s->keys[i].path,
                                s->keys[i].vals[value_index(s, k, i)]);
        }
      if (!j) snprintf(t.glabel[g], 96, "all points");
    }
    ids[m] = k;
    if (h5) {
      codes[m] = code;
      for (int i = 0; i < s->n_keys; i++)
        texts[(size_t)i * s->n_points + m] = s->keys[i].vals[value_index(s, k, i)];
      texts[(size_t)s->n_keys * s->n_points + m] = status;
      texts[(size_t)(s->n_keys + 1) * s->n_points + m] = err;
    }
    m++;
    json_array_append_new(points, rec); /* keeps status and err alive */
  }
  t.n_points = m;
  if (!st) {
    char path[1200];
    snprintf(path, sizeof path, "%s/sweep.csv", dir);
    st = tpjb__sbuf_write(&csv, path, ctx);
  }
  if (!st && h5) { /* the same columns, in the order of sweep.csv */
    int nh = 1 + s->n_keys + 3 + ncols;
    tpjb__table_col *hc = calloc(nh, sizeof *hc);
    if (!hc) {
      st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "sweep table: out of memory");
    } else {
      int q = 0;
      hc[q++] = (tpjb__table_col){"index", TPJB__COL_INT, ids, NULL, NULL, 0};
      for (int i = 0; i < s->n_keys; i++)
        hc[q++] = (tpjb__table_col){s->keys[i].path, TPJB__COL_TEXT, NULL,
                                    texts + (size_t)i * s->n_points, NULL, 0};
      hc[q++] = (tpjb__table_col){"status", TPJB__COL_TEXT, NULL,
                                  texts + (size_t)s->n_keys * s->n_points, NULL, 0};
      hc[q++] = (tpjb__table_col){"exit_code", TPJB__COL_INT, codes, NULL, NULL, 0};
      hc[q++] = (tpjb__table_col){"error", TPJB__COL_TEXT, NULL,
                                  texts + (size_t)(s->n_keys + 1) * s->n_points, NULL, 0};
      for (int c = 0; c < ncols; c++)
        hc[q++] = (tpjb__table_col){t.cols[c], TPJB__COL_REAL, NULL, NULL, t.v + c, ncols};
      st = tpjb__sweep_write_hdf5(dir, s->base.name, m, hc, q, ctx);
      free(hc);
    }
  }
  if (!st) {
    json_t *o = json_object();
    json_object_set_new(o, "case", json_string(s->base.name));
    json_t *keys = json_array();
    for (int i = 0; i < s->n_keys; i++) json_array_append_new(keys, json_string(s->keys[i].path));
    json_object_set_new(o, "keys", keys);
    json_object_set_new(o, "points_planned", json_integer(s->n_points));
    json_object_set_new(o, "points_recorded", json_integer(m));
    json_object_set_new(o, "points_failed", json_integer(*n_failed));
    json_t *cols = json_array();
    for (int c = 0; c < ncols; c++) json_array_append_new(cols, json_string(t.cols[c]));
    json_object_set_new(o, "columns", cols);
    json_object_set_new(o, "points", points);
    points = NULL;
    char path[1200];
    snprintf(path, sizeof path, "%s/sweep.json", dir);
    st = write_json(path, o, ctx);
    json_decref(o);
  }
  json_decref(points);
  tpjb__sbuf_free(&csv);
  if (!st && plot_formats && m > 0 && t.glabel)
    st = tpjb__sweep_plots(dir, &t, plot_formats, ctx);
  free(t.cols);
  free(t.v);
  free(t.group);
  free(t.glabel);
  free(ids);
  free(codes);
  free(texts);
  return st;
}
