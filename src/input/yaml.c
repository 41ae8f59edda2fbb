/* tpjb input: the schema engine (see schema.h): locations and messages,
 * node access, the readers of numbers with units, texts, names, flags,
 * variants and sections, and the location of library messages. */
#define _POSIX_C_SOURCE 200809L
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "schema.h"

int tpjb__is_alias(struct fy_node *n) {
  return n && fy_node_is_alias(n);
}

/* The override that made node n, or NULL. */
static const origin *origin_of(const rd *r, struct fy_node *n) {
  for (int i = 0; n && i < r->n_orig; i++)
    if (n == r->orig[i].node) return &r->orig[i];
  return NULL;
}

/* Byte offset in the input where a node of the file starts: a scalar's
 * token; a collection's first entry, moved back to the '{', '[' or '-'
 * that opens it. -1 for nodes without a position (null values, empty
 * collections, nodes grafted by --set); the caller then uses the key.
 * (libfyaml 0.7 has no public start mark for collections, and
 * fy_node_report on a collection holding grafted nodes crashes.) */
static int node_pos(rd *r, struct fy_node *n, size_t *pos, int depth) {
  if (!n || depth > 64 || origin_of(r, n)) return -1;
  if (fy_node_get_type(n) == FYNT_SCALAR) {
    struct fy_token *t = fy_node_get_scalar_token(n);
    const struct fy_mark *m = t ? fy_token_start_mark(t) : NULL;
    if (!m || m->input_pos > r->len) return -1;
    *pos = m->input_pos;
    return 0;
  }
  struct fy_node *first = NULL;
  void *it = NULL;
  if (fy_node_get_type(n) == FYNT_MAPPING) {
    struct fy_node_pair *p = fy_node_mapping_iterate(n, &it);
    first = p ? fy_node_pair_key(p) : NULL;
  } else {
    first = fy_node_sequence_iterate(n, &it);
  }
  size_t q;
  if (node_pos(r, first, &q, depth + 1) != 0) return -1;
  size_t b = q;
  while (b > 0 && strchr(" \t\r\n", r->text[b - 1]))
    b--;
  char open = b > 0 ? r->text[b - 1] : '\0';
  if (open == '{' || open == '[' ||
      (open == '-' && fy_node_get_type(n) == FYNT_SEQUENCE))
    q = b - 1;
  *pos = q;
  return 0;
}

/* Line and column (1-based) of a node of the file. */
static int node_mark(rd *r, struct fy_node *n, int *line, int *col) {
  size_t pos;
  if (node_pos(r, n, &pos, 0) != 0) return -1;
  int l = 1, c = 1;
  for (size_t i = 0; i < pos; i++) {
    if (r->text[i] == '\n')
      l++, c = 1;
    else if (((unsigned char)r->text[i] & 0xc0) != 0x80)
      c++; /* UTF-8 */
  }
  *line = l;
  *col = c;
  return 0;
}

static void locate(rd *r, const item *it, char *buf, size_t size) {
  struct fy_node *cand[2] = {it ? it->v : NULL, it ? it->k : NULL};
  for (int i = 0; i < 2; i++) {
    if (!cand[i]) continue;
    const origin *o = origin_of(r, cand[i]);
    if (o) {
      snprintf(buf, size, "--set %s", o->text);
      return;
    }
    int line, col;
    if (node_mark(r, cand[i], &line, &col) == 0) {
      snprintf(buf, size, "%s:%d:%d", r->file, line, col);
      return;
    }
  }
  snprintf(buf, size, "%s:1:1", r->file);
}

/* Record "LOCATION: PATH: message" (or "LOCATION: message" without a
 * path) as TPJB_ERR_INPUT. */
int tpjb__fail_at(rd *r, const item *it, const char *path, const char *fmt,
                  ...) {
  char loc[300], msg[700];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  locate(r, it, loc, sizeof loc);
  if (path && *path)
    return TPJB_ERROR(r->ctx, TPJB_ERR_INPUT, "%s: %s: %s", loc, path, msg);
  return TPJB_ERROR(r->ctx, TPJB_ERR_INPUT, "%s: %s", loc, msg);
}

size_t tpjb__push(rd *r, const char *name) {
  size_t old = r->plen;
  snprintf(r->path + old, sizeof r->path - old, old ? ".%s" : "%s", name);
  r->plen = strlen(r->path);
  return old;
}

size_t tpjb__push_index(rd *r, int i) {
  size_t old = r->plen;
  snprintf(r->path + old, sizeof r->path - old, "[%d]", i);
  r->plen = strlen(r->path);
  return old;
}

void tpjb__pop(rd *r, size_t old) {
  r->plen = old;
  r->path[old] = '\0';
}

/* Printable, bounded copy of document text for messages. */
static void quote_text(const char *s, size_t n, char *buf, size_t size) {
  size_t j = 0, lim = size > 8 ? size - 8 : 0;
  for (size_t i = 0; i < n && j < lim; i++) {
    unsigned char ch = (unsigned char)s[i];
    if (ch == '\n') {
      buf[j++] = '\\';
      buf[j++] = 'n';
    } else if (ch < 0x20 || ch == 0x7f) {
      buf[j++] = '?';
    } else {
      buf[j++] = (char)ch;
    }
  }
  if (j >= lim && lim > 0 && n > 0) {
    memcpy(buf + j, "...", 3);
    j += 3;
  }
  buf[j] = '\0';
}
/* ======================================================================
 * Node access
 * ====================================================================== */

static int is_null(struct fy_node *n) {
  if (!n) return 1;
  if (fy_node_get_type(n) != FYNT_SCALAR || tpjb__is_alias(n)) return 0;
  if (fy_node_get_style(n) != FYNS_PLAIN) return 0;
  size_t len;
  const char *s = fy_node_get_scalar(n, &len);
  if (!s || len == 0) return 1;
  return (len == 1 && s[0] == '~') ||
         (len == 4 && (!memcmp(s, "null", 4) || !memcmp(s, "Null", 4) ||
                       !memcmp(s, "NULL", 4)));
}

const char *tpjb__type_name(struct fy_node *n) {
  if (is_null(n)) return "nothing (null)";
  switch (fy_node_get_type(n)) {
  case FYNT_MAPPING:
    return "a mapping";
  case FYNT_SEQUENCE:
    return "a list";
  default:
    return "a single value";
  }
}

int tpjb__check_alias(rd *r, const item *it) {
  if (!tpjb__is_alias(it->v)) return 0;
  char q[80];
  size_t len;
  const char *s = fy_node_get_scalar(it->v, &len);
  quote_text(s ? s : "", s ? len : 0, q, sizeof q);
  return FAIL(r, it, "aliases are not supported (*%s)", q);
}

/* The text of a scalar value in buf; errors for collections, nulls and
 * over-long values. `what` is the expectation in messages. */
int tpjb__get_text(rd *r, const item *it, const char *what, char *buf,
                   size_t size) {
  int st = tpjb__check_alias(r, it);
  if (st) return st;
  if (is_null(it->v) || fy_node_get_type(it->v) != FYNT_SCALAR)
    return FAIL(r, it, "expected %s, got %s", what, tpjb__type_name(it->v));
  size_t len;
  const char *s = fy_node_get_scalar(it->v, &len);
  if (!s) s = "", len = 0;
  if (len >= size || memchr(s, '\0', len)) {
    char q[80];
    quote_text(s, len, q, sizeof q);
    return FAIL(r, it, "expected %s, got the text '%s'", what, q);
  }
  memcpy(buf, s, len);
  buf[len] = '\0';
  return 0;
}

int tpjb__want_mapping(rd *r, const item *it, const char *what) {
  int st = tpjb__check_alias(r, it);
  if (st) return st;
  if (!it->v || fy_node_get_type(it->v) != FYNT_MAPPING)
    return FAIL(r, it, "expected %s, got %s", what, tpjb__type_name(it->v));
  return 0;
}

int tpjb__want_sequence(rd *r, const item *it, const char *what) {
  int st = tpjb__check_alias(r, it);
  if (st) return st;
  if (!it->v || fy_node_get_type(it->v) != FYNT_SEQUENCE)
    return FAIL(r, it, "expected %s, got %s", what, tpjb__type_name(it->v));
  return 0;
}

/* Key text of a pair (NULL when the key is not a plain scalar). */
static const char *key_text(struct fy_node *k, size_t *len) {
  if (!k || fy_node_get_type(k) != FYNT_SCALAR || tpjb__is_alias(k))
    return NULL;
  return fy_node_get_scalar(k, len);
}

static int key_is(struct fy_node *k, const char *name) {
  size_t len;
  const char *s = key_text(k, &len);
  return s && len == strlen(name) && !memcmp(s, name, len);
}

/* The pair of map whose key is `name`. */
struct fy_node_pair *tpjb__map_pair(struct fy_node *map, const char *name) {
  if (!map || fy_node_get_type(map) != FYNT_MAPPING) return NULL;
  void *it = NULL;
  struct fy_node_pair *p;
  while ((p = fy_node_mapping_iterate(map, &it)))
    if (key_is(fy_node_pair_key(p), name)) return p;
  return NULL;
}

/* ---- numbers ---------------------------------------------------------- */

static void display_unit(const key *k, const char **unit, double *scale) {
  *scale = 1.0;
  *unit = tpjb__units_si_symbol(k->kind);
  if (k->flags & SI_DISPLAY) return;
  if (k->kind == TPJB_QTY_ANGLE)
    *unit = "deg", *scale = DEG_PER_RAD;
  else if (k->kind == TPJB_QTY_KINEMATIC_VISCOSITY)
    *unit = "cSt", *scale = 1e6;
  else if (k->kind == TPJB_QTY_NONE)
    *unit = "";
}

/* "must be in (0, 360] deg" etc.; 0 if v (display unit) is in range. */
static int range_check(rd *r, const item *it, const key *k, double d,
                       const char *unit, int integer, const char *hint) {
  double lo = k->lo, hi = k->hi;
  int lo_open = (k->flags & LO_OPEN) != 0, hi_open = (k->flags & HI_OPEN) != 0;
  /* closed bounds tolerate the rounding of a converted value */
  double tlo = lo_open ? lo : lo - 1e-9 * fabs(lo);
  double thi = hi_open ? hi : hi + 1e-9 * fabs(hi);
  int ok = (lo_open ? d > tlo : d >= tlo) && (hi_open ? d < thi : d <= thi);
  if (ok) return 0;
  char sp[2] = {unit[0] ? ' ' : '\0', '\0'};
  char got[64];
  if (integer && fabs(d) < 1e15)
    snprintf(got, sizeof got, "%.0f", d);
  else
    snprintf(got, sizeof got, "%g%s%s", d, sp, unit);
  const char *what = integer ? "an integer " : "";
  if (isinf(lo) && isinf(hi))
    return FAIL(r, it, "must be finite, got %s%s", got, hint);
  if (isinf(hi))
    return FAIL(r, it, "must be %s%s %g%s%s, got %s%s", what,
                lo_open ? ">" : ">=", lo, sp, unit, got, hint);
  if (isinf(lo))
    return FAIL(r, it, "must be %s%s %g%s%s, got %s%s", what,
                hi_open ? "<" : "<=", hi, sp, unit, got, hint);
  return FAIL(r, it, "must be %sin %c%g, %g%c%s%s, got %s%s", what,
              lo_open ? '(' : '[', lo, hi, hi_open ? ')' : ']', sp, unit, got,
              hint);
}

static int ensure_units(rd *r, const char *text) {
  double x;
  const char *u;
  size_t ulen;
  if (r->units) return 0;
  if (tpjb__units_split(text, &x, &u, &ulen, NULL) != 0 || ulen == 0) return 0;
  return tpjb_units_create(r->ctx, &r->units);
}

/* Engineering ranges of the dimensional keys (SI, absolute values): a
 * bare number (read as SI) outside its key's range is valid but probably
 * meant in another unit ("journal_radius: 50" for 50 mm is 50 m), and
 * gets a warning naming the key and the SI value it was read as. Keys are
 * paths without list indices; a leading '*' matches the end of a path.
 * docs/user/input.md "Values and units" lists them. */
static const struct {
  const char *path;
  double lo, hi;    /* SI */
  const char *unit; /* the unit most likely meant, for the hint */
} eng_ranges[] = {
    {"bearing.journal_radius", 1e-3, 2.0, "mm"},
    {"bearing.length", 1e-3, 2.0, "mm"},
    {"bearing.pad_clearance", 1e-6, 5e-3, "um"},
    {"bearing.clearance", 1e-6, 5e-3, "um"},
    {"bearing.bearing_clearance", 1e-6, 5e-3, "um"},
    {"bearing.pads.pad_clearance", 1e-6, 5e-3, "um"},
    {"bearing.pads.bearing_clearance", 1e-6, 5e-3, "um"},
    {"bearing.pads.thickness", 1e-3, 0.5, "mm"},
    {"bearing.pads.mass", 1e-3, 1e3, "g"},
    {"bearing.pads.density", 500.0, 2e4, "g/cm^3"},
    {"bearing.pads.pivot.stiffness", 1e4, 1e12, "MN/m"},
    {"bearing.pads.pivot.r_pivot", 1e-3, 1.0, "mm"},
    {"bearing.pads.pivot.r_seat", 1e-3, 1.0, "mm"},
    {"bearing.pads.pivot.length_contact", 1e-3, 1.0, "mm"},
    {"bearing.pads.pivot.E1", 1e9, 1e12, "GPa"},
    {"bearing.pads.pivot.E2", 1e9, 1e12, "GPa"},
    {"lubricant.viscosity.mu", 1e-4, 10.0, "mPa s"},
    {"lubricant.viscosity.mu0", 1e-4, 10.0, "mPa s"},
    {"lubricant.viscosity.nu1", 1e-6, 1e-2, "cSt"},
    {"lubricant.viscosity.nu2", 1e-6, 1e-2, "cSt"},
    {"lubricant.density", 500.0, 2000.0, "g/cm^3"},
    {"lubricant.density.rho", 500.0, 2000.0, "g/cm^3"},
    {"lubricant.density.rho0", 500.0, 2000.0, "g/cm^3"},
    {"lubricant.specific_heat", 500.0, 5000.0, "kJ/(kg K)"},
    {"lubricant.conductivity", 0.05, 1.0, "mW/(m K)"},
    {"operating.speed", 1.0, 5000.0, "rpm"},
    {"operating.supply.temperature_speed", 1.0, 5000.0, "rpm"},
    {"operating.supply.temperature_2_speed", 1.0, 5000.0, "rpm"},
    {"operating.load", 1.0, 1e7, "kN"},
    {"operating.journal_position", 0.0, 1e-2, "um"},
    {"operating.supply.pressure", 0.0, 1e7, "bar"},
    {"operating.supply.flow_per_pad", 1e-8, 1e-2, "L/min"},
    {"operating.supply.orifice_diameter", 1e-4, 0.05, "mm"},
    {"tehd.babbitt.thickness", 1e-5, 1e-2, "mm"},
    {"tehd.sensor_depth", 0.0, 0.1, "mm"},
    {"tehd.pivot_patch.width", 0.0, 0.1, "mm"},
    {"*material.E", 1e9, 1e12, "GPa"},
    {"*material.density", 1000.0, 2e4, "g/cm^3"},
    {"*material.conductivity", 0.1, 500.0, "mW/(m K)"},
    {"*material.specific_heat", 100.0, 5000.0, "kJ/(kg K)"},
    {"rotor.sections.length", 1e-3, 20.0, "mm"},
    {"rotor.sections.outer_diameter", 1e-3, 5.0, "mm"},
    {"rotor.sections.inner_diameter", 1e-3, 5.0, "mm"},
    {"rotor.discs.outer_diameter", 1e-3, 10.0, "mm"},
    {"rotor.discs.thickness", 1e-3, 5.0, "mm"},
};

/* Record a reader warning in the case (kept: the first
 * TPJB_CASE_MAX_WARNINGS). */
static void add_warning(rd *r, const char *code, int pad, const char *msg) {
  if (!r->ci) return;
  tpjb_case *c = &r->ci->c;
  if (c->n_warnings >= TPJB_CASE_MAX_WARNINGS) return;
  tpjb_case_warning *w = &c->warnings[c->n_warnings++];
  snprintf(w->code, sizeof w->code, "%s", code);
  w->pad = pad;
  size_t n = strlen(msg);
  if (n >= sizeof w->message) n = sizeof w->message - 1;
  memcpy(w->message, msg, n);
  w->message[n] = '\0';
}

/* A bare number far outside its key's engineering range: warn. */
static void bare_number_check(rd *r, const item *it, const key *k,
                              const char *text, double v) {
  char path[256];
  size_t j = 0;
  int pad = 0;
  if (!strncmp(r->path, "bearing.pads[", 13)) pad = atoi(r->path + 13);
  for (const char *p = r->path; *p && j + 1 < sizeof path; p++) {
    if (*p == '[') {
      while (*p && *p != ']')
        p++;
      if (!*p) break;
      continue;
    }
    path[j++] = *p;
  }
  path[j] = '\0';
  for (size_t i = 0; i < sizeof eng_ranges / sizeof eng_ranges[0]; i++) {
    const char *e = eng_ranges[i].path;
    int match;
    if (e[0] == '*') {
      size_t m = strlen(e + 1);
      match = j >= m && !strcmp(path + j - m, e + 1) &&
              (j == m || path[j - m - 1] == '.' || path[j - m - 1] == '_');
    } else {
      match = !strcmp(path, e);
    }
    if (!match) continue;
    double a = fabs(v);
    if (v == 0.0 || (a >= eng_ranges[i].lo && a <= eng_ranges[i].hi)) return;
    char q[80], loc[300], msg[1400], extra[64] = "";
    quote_text(text, strlen(text), q, sizeof q);
    locate(r, it, loc, sizeof loc);
    const char *si = tpjb__units_si_symbol(k->kind);
    if (k->kind == TPJB_QTY_SPEED)
      snprintf(extra, sizeof extra, " (%.5g rpm)", v * 30.0 / TPJB_PI);
    snprintf(msg, sizeof msg,
             "%s: %s: warning: the bare number %s is read as %g %s%s (a "
             "bare number is SI), far outside the usual %g to %g %s; write "
             "the unit if another was meant (e.g. '%s %s')",
             loc, r->path, q, v, si, extra, eng_ranges[i].lo, eng_ranges[i].hi,
             si, q, eng_ranges[i].unit);
    add_warning(r, "input_bare_number", pad, msg);
    return;
  }
}

/* Convert the value to SI with the key's kind (or explicit SI unit) and
 * range-check it; *si receives the SI value. */
int tpjb__get_number(rd *r, const item *it, const key *k, const char *si_unit,
                     int integer, double *si) {
  char text[MAX_TEXT], what[96];
  const char *unit;
  double scale;
  if (integer)
    snprintf(what, sizeof what, "an integer");
  else if (si_unit)
    snprintf(what, sizeof what, "a number (%s)", si_unit);
  else if (k->kind == TPJB_QTY_NONE)
    snprintf(what, sizeof what, "a number");
  else
    snprintf(what, sizeof what, "%s %s (number with unit)",
             tpjb__units_article(tpjb__units_kind_name(k->kind)),
             tpjb__units_kind_name(k->kind));
  int st = tpjb__get_text(r, it, what, text, sizeof text);
  if (st) return st;
  if ((st = ensure_units(r, text)) != 0) return st;
  double v;
  if (si_unit)
    st = tpjb__units_convert_to(r->units, text, si_unit, "value", &v, r->ctx);
  else
    st = tpjb_units_convert(r->units, text, integer ? TPJB_QTY_NONE : k->kind,
                            &v, r->ctx);
  if (st) {
    if (st != TPJB_ERR_INPUT) return st;
    char msg[600];
    snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(r->ctx));
    return FAIL(r, it, "%s", msg);
  }
  if (integer && v != floor(v)) {
    char q[80];
    quote_text(text, strlen(text), q, sizeof q);
    return FAIL(r, it, "expected an integer, got '%s'", q);
  }
  if (si_unit)
    unit = si_unit, scale = 1.0;
  else
    display_unit(k, &unit, &scale);
  /* A bare number is SI: "arc: 69" is 69 rad. Say so. */
  const char *hint = "";
  double x0;
  const char *u0;
  size_t ulen0 = 1;
  tpjb__units_split(text, &x0, &u0, &ulen0, NULL);
  if (!integer && !si_unit && k->kind == TPJB_QTY_ANGLE && ulen0 == 0 &&
      !(k->flags & SI_DISPLAY))
    hint = " (a bare number is in rad; write for example '30 deg')";
  /* A temperature needs its unit: a bare 40 would be 40 K (SI), and is
   * nearly always meant as 40 degC. */
  if (!integer && !si_unit && k->kind == TPJB_QTY_TEMPERATURE && ulen0 == 0) {
    char q[80];
    quote_text(text, strlen(text), q, sizeof q);
    return FAIL(r, it,
                "a temperature needs a unit, got the bare number %s (write "
                "for example '%s degC' or '%.10g K')",
                q, q, x0 + 273.15);
  }
  if ((st = range_check(r, it, k, v * scale, unit, integer, hint)) != 0)
    return st;
  if (!integer && !si_unit && ulen0 == 0 && k->kind != TPJB_QTY_NONE)
    bare_number_check(r, it, k, text, v);
  *si = v;
  return 0;
}

int tpjb__read_num(rd *r, const item *it, const key *k, void *dst) {
  return tpjb__get_number(r, it, k, NULL, 0, (double *)((char *)dst + k->off));
}

/* A number in an explicit SI unit (k->aux), e.g. "1/K^2". */
int tpjb__read_num_si(rd *r, const item *it, const key *k, void *dst) {
  return tpjb__get_number(r, it, k, (const char *)k->aux, 0,
                          (double *)((char *)dst + k->off));
}

int tpjb__read_int(rd *r, const item *it, const key *k, void *dst) {
  double v;
  int st = tpjb__get_number(r, it, k, NULL, 1, &v);
  if (st) return st;
  *(int *)((char *)dst + k->off) = (int)v;
  return 0;
}

/* [X, Y] */
int tpjb__read_vec2(rd *r, const item *it, const key *k, void *dst) {
  char what[96];
  snprintf(what, sizeof what, "a list of two %ss [X, Y]",
           tpjb__units_kind_name(k->kind));
  int st = tpjb__want_sequence(r, it, what);
  if (st) return st;
  int n = fy_node_sequence_item_count(it->v);
  if (n != 2) return FAIL(r, it, "expected %s, got %d values", what, n);
  double *out = (double *)((char *)dst + k->off);
  for (int i = 0; i < 2; i++) {
    item e = {fy_node_sequence_get_by_index(it->v, i), it->v};
    size_t old = tpjb__push_index(r, i + 1);
    st = tpjb__get_number(r, &e, k, NULL, 0, &out[i]);
    tpjb__pop(r, old);
    if (st) return st;
  }
  return 0;
}

/* ---- text, names, flags ------------------------------------------------ */

int tpjb__read_string(rd *r, const item *it, const key *k, void *dst) {
  char text[MAX_TEXT];
  size_t cap = (size_t)k->hi; /* size of the destination array */
  int st = tpjb__get_text(r, it, "a text", text, sizeof text);
  if (st) return st;
  if (strlen(text) >= cap)
    return FAIL(r, it, "must be at most %zu characters, got %zu", cap - 1,
                strlen(text));
  memcpy((char *)dst + k->off, text, strlen(text) + 1);
  return 0;
}

static void join_names(const char *const *names, int n, unsigned mask,
                       char *buf, size_t size) {
  size_t j = 0;
  buf[0] = '\0';
  for (int i = 0; i < n && j < size; i++) {
    if (!(mask & (1u << i))) continue;
    j += (size_t)snprintf(buf + j, size - j, "%s%s", j ? ", " : "", names[i]);
  }
}

/* Index of name in names, or an error listing them. */
int tpjb__match_name(rd *r, const item *it, const char *const *names, int n,
                     int *idx) {
  char text[MAX_TEXT], list[300];
  join_names(names, n, ~0u, list, sizeof list);
  char what[340];
  snprintf(what, sizeof what, "one of %s", list);
  int st = tpjb__get_text(r, it, what, text, sizeof text);
  if (st) return st;
  for (int i = 0; i < n; i++)
    if (names[i] && !strcmp(text, names[i])) {
      *idx = i;
      return 0;
    }
  char q[80];
  quote_text(text, strlen(text), q, sizeof q);
  return FAIL(r, it, "expected one of %s, got '%s'", list, q);
}

int tpjb__read_enum(rd *r, const item *it, const key *k, void *dst) {
  const enum_spec *e = k->aux;
  int i, st = tpjb__match_name(r, it, e->names, e->n, &i);
  if (st) return st;
  if (e->available && !(e->available & (1u << i))) {
    char only[200];
    join_names(e->names, e->n, e->available, only, sizeof only);
    return FAIL(r, it, "'%s' is not available yet in this version (only %s)",
                e->names[i], only);
  }
  if (e->dvalues)
    *(double *)((char *)dst + k->off) = e->dvalues[i];
  else
    *(int *)((char *)dst + k->off) = e->values ? e->values[i] : i;
  return 0;
}

int tpjb__read_bool(rd *r, const item *it, const key *k, void *dst) {
  static const char *const t[] = {"true", "True", "TRUE"};
  static const char *const f[] = {"false", "False", "FALSE"};
  char text[MAX_TEXT];
  int st = tpjb__get_text(r, it, "true or false", text, sizeof text);
  if (st) return st;
  for (int i = 0; i < 3; i++) {
    if (!strcmp(text, t[i])) return *(int *)((char *)dst + k->off) = 1, 0;
    if (!strcmp(text, f[i])) return *(int *)((char *)dst + k->off) = 0, 0;
  }
  char q[80];
  quote_text(text, strlen(text), q, sizeof q);
  return FAIL(r, it, "expected true or false, got '%s'", q);
}

/* The tag of a variant: already read by tpjb__read_variant. */
int tpjb__read_tag(rd *r, const item *it, const key *k, void *dst) {
  (void)r, (void)it, (void)k, (void)dst;
  return 0;
}

/* ---- mappings ---------------------------------------------------------- */

int tpjb__read_map(rd *r, const item *it, const key *k, void *dst) {
  return tpjb__read_section(r, it, (const section *)k->aux,
                            (char *)dst + k->off);
}

int tpjb__read_variant(rd *r, const item *it, const key *k, void *dst) {
  const variant_spec *v = k->aux;
  char list[300], what[340];
  join_names(v->names, v->n, ~0u, list, sizeof list);
  snprintf(what, sizeof what, "a mapping with %s: %s", v->tag, list);
  int st = tpjb__want_mapping(r, it, what);
  if (st) return st;
  char *base = (char *)dst + k->off;
  struct fy_node_pair *p = tpjb__map_pair(it->v, v->tag);
  int idx = v->dflt;
  if (p) {
    item t = {fy_node_pair_value(p), fy_node_pair_key(p)};
    size_t old = tpjb__push(r, v->tag);
    st = tpjb__match_name(r, &t, v->names, v->n, &idx);
    tpjb__pop(r, old);
    if (st) return st;
  } else if (idx < 0) {
    size_t old = tpjb__push(r, v->tag);
    st = FAIL(r, it, "required key is missing (one of %s)", list);
    tpjb__pop(r, old);
    return st;
  }
  if (!v->secs[idx]) {
    size_t old = tpjb__push(r, v->tag);
    st =
        FAIL(r, it, "'%s' is not available yet in this version", v->names[idx]);
    tpjb__pop(r, old);
    return st;
  }
  int value = v->values ? v->values[idx] : idx;
  memcpy(base + v->tag_off, &value, sizeof value);
  return tpjb__read_section(r, it, v->secs[idx], base);
}

static const char *group_list(const section *sec, unsigned g, int skip,
                              char *buf, size_t size) {
  size_t j = 0;
  buf[0] = '\0';
  for (int i = 0; i < sec->n && j < size; i++)
    if ((sec->keys[i].flags & GROUP_MASK) == GROUP(g) && i != skip)
      j += (size_t)snprintf(buf + j, size - j, "%s%s", j ? ", " : "",
                            sec->keys[i].name);
  return buf;
}

int tpjb__read_section(rd *r, const item *it, const section *sec, void *dst) {
  char list[400];
  size_t j = 0;
  list[0] = '\0';
  for (int i = 0; i < sec->n && j < sizeof list; i++)
    j += (size_t)snprintf(list + j, sizeof list - j, "%s%s", i ? ", " : "",
                          sec->keys[i].name);
  char what[440];
  snprintf(what, sizeof what, "a mapping (keys: %s)", list);
  int st = tpjb__want_mapping(r, it, what);
  if (st) return st;

  item vals[MAX_KEYS];
  int order[MAX_KEYS];
  memset(vals, 0, sizeof vals);
  int count = 0;
  void *pi = NULL;
  struct fy_node_pair *p;
  while ((p = fy_node_mapping_iterate(it->v, &pi))) {
    struct fy_node *kn = fy_node_pair_key(p), *vn = fy_node_pair_value(p);
    size_t len;
    const char *name = key_text(kn, &len);
    item ki = {kn, kn};
    if (!name)
      return FAIL(r, &ki, "keys must be plain names, got %s",
                  tpjb__type_name(kn));
    int idx = -1;
    for (int i = 0; i < sec->n; i++)
      if (len == strlen(sec->keys[i].name) &&
          !memcmp(name, sec->keys[i].name, len))
        idx = i;
    if (idx < 0) {
      char q[80];
      quote_text(name, len, q, sizeof q);
      size_t old = tpjb__push(r, q);
      st = FAIL(r, &ki, "unknown key (expected one of: %s)", list);
      tpjb__pop(r, old);
      return st;
    }
    if (vals[idx].k) { /* libfyaml rejects duplicates; keep the guard */
      size_t old = tpjb__push(r, sec->keys[idx].name);
      st = FAIL(r, &ki, "duplicate key");
      tpjb__pop(r, old);
      return st;
    }
    vals[idx].v = vn;
    vals[idx].k = kn;
    order[idx] = count++;
  }
  /* alternatives: at most one key of each group; the later one is wrong */
  for (unsigned g = 1; g <= 7; g++) {
    int first = -1;
    for (int i = 0; i < sec->n; i++) {
      if ((sec->keys[i].flags & GROUP_MASK) != GROUP(g) || !vals[i].k) continue;
      if (first < 0) {
        first = i;
        continue;
      }
      int a = order[i] > order[first] ? first : i;
      int b = order[i] > order[first] ? i : first;
      size_t old = tpjb__push(r, sec->keys[b].name);
      st = FAIL(r, &vals[b], "give either %s or %s, not both",
                sec->keys[a].name, sec->keys[b].name);
      tpjb__pop(r, old);
      return st;
    }
    if (first < 0 && (sec->req_groups & (1u << g))) {
      int k0 = -1;
      for (int i = 0; i < sec->n && k0 < 0; i++)
        if ((sec->keys[i].flags & GROUP_MASK) == GROUP(g)) k0 = i;
      char others[200];
      group_list(sec, g, k0, others, sizeof others);
      size_t old = tpjb__push(r, sec->keys[k0].name);
      st = FAIL(r, it, "required key is missing (or give %s)", others);
      tpjb__pop(r, old);
      return st;
    }
  }
  for (int i = 0; i < sec->n; i++)
    if ((sec->keys[i].flags & REQ) && !vals[i].k) {
      size_t old = tpjb__push(r, sec->keys[i].name);
      st = FAIL(r, it, "required key is missing");
      tpjb__pop(r, old);
      return st;
    }
  for (int i = 0; i < sec->n; i++) {
    if (!vals[i].k) continue;
    size_t old = tpjb__push(r, sec->keys[i].name);
    st = sec->keys[i].read(r, &vals[i], &sec->keys[i], dst);
    tpjb__pop(r, old);
    if (st) return st;
  }
  return sec->finish ? sec->finish(r, it, dst, vals) : 0;
}

/* Value item of key `name` in a section's vals (NULL when absent). */
const item *tpjb__val_of(const section *sec, const item *vals,
                         const char *name) {
  for (int i = 0; i < sec->n; i++)
    if (!strcmp(sec->keys[i].name, name)) return vals[i].k ? &vals[i] : NULL;
  return NULL;
}
/* ======================================================================
 * Library messages located at the key they name
 * ====================================================================== */

/* The deepest node of the document on a message's key path
 * ("bearing.pads[2].arc"); list indices select list entries and are
 * skipped on a pattern. A last key the deepest mapping lacks is looked up
 * in the mappings above it: "bearing.pads[1].pad_clearance" of a pattern
 * is bearing.pad_clearance, which the pads inherit. */
void tpjb__find_path(rd *r, const char *path, size_t n, item *out) {
  struct fy_node *node = fy_document_root(r->fyd);
  struct fy_node *maps[16];
  int n_maps = 0;
  out->v = node;
  out->k = NULL;
  size_t i = 0;
  while (i < n && node) {
    size_t j = i;
    while (j < n && path[j] != '.' && path[j] != '[')
      j++;
    if (j > i) {
      if (fy_node_get_type(node) != FYNT_MAPPING) return;
      char name[64];
      size_t len = j - i < sizeof name - 1 ? j - i : sizeof name - 1;
      memcpy(name, path + i, len);
      name[len] = '\0';
      if (n_maps < 16) maps[n_maps++] = node;
      struct fy_node_pair *p = tpjb__map_pair(node, name);
      for (int a = n_maps - 2; !p && a >= 0 && j == n; a--)
        p = tpjb__map_pair(maps[a], name);
      if (!p) return;
      node = fy_node_pair_value(p);
      out->v = node;
      out->k = fy_node_pair_key(p);
    }
    if (j < n && path[j] == '[') {
      int idx = atoi(path + j + 1);
      while (j < n && path[j] != ']')
        j++;
      if (j < n) j++;
      if (node && fy_node_get_type(node) == FYNT_SEQUENCE) {
        struct fy_node *e = fy_node_sequence_get_by_index(node, idx - 1);
        if (!e) return;
        out->k = node;
        out->v = node = e;
      }
    }
    if (j < n && path[j] == '.') j++;
    i = j;
  }
}

/* A library message "key.path: text" located at the node of key.path. */
int tpjb__relocate(rd *r, int status) {
  char msg[800];
  snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(r->ctx));
  if (status != TPJB_ERR_INPUT) return status;
  const char *colon = strstr(msg, ": ");
  size_t n = colon ? (size_t)(colon - msg) : 0;
  for (size_t i = 0; i < n; i++)
    if (isspace((unsigned char)msg[i])) n = 0;
  item it;
  tpjb__find_path(r, msg, n, &it);
  return tpjb__fail_at(r, &it, NULL, "%s", msg);
}

/* Offset of the first byte that is not part of valid UTF-8 (no overlong
 * forms, no surrogates, at most U+10FFFF), or len. libfyaml 0.7.12 loops
 * forever on some invalid bytes (a directive line "%\x8c"), so the text is
 * checked before it is parsed. */
size_t tpjb__utf8_invalid(const char *text, size_t len) {
  const unsigned char *s = (const unsigned char *)text;
  size_t i = 0;
  while (i < len) {
    unsigned c = s[i];
    size_t n;
    unsigned lo = 0x80, hi = 0xbf; /* range of the second byte */
    if (c < 0x80) {
      i++;
      continue;
    } else if (c >= 0xc2 && c <= 0xdf) {
      n = 2;
    } else if (c >= 0xe0 && c <= 0xef) {
      n = 3;
      if (c == 0xe0) lo = 0xa0;
      if (c == 0xed) hi = 0x9f;
    } else if (c >= 0xf0 && c <= 0xf4) {
      n = 4;
      if (c == 0xf0) lo = 0x90;
      if (c == 0xf4) hi = 0x8f;
    } else {
      return i;
    }
    if (i + n > len || s[i + 1] < lo || s[i + 1] > hi) return i;
    for (size_t k = 2; k < n; k++)
      if (s[i + k] < 0x80 || s[i + k] > 0xbf) return i;
    i += n;
  }
  return len;
}
