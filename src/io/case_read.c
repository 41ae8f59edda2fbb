/* tpjb io: the case reader (docs/user/input.md).
 *
 * YAML text -> libfyaml document -> --set overrides grafted into the
 * document -> table-driven conversion into a tpjb_case -> tpjb_case_check.
 *
 * Every section is a table of keys (name, reader, destination offset,
 * quantity kind, range); a section may be a variant chosen by one of its
 * keys (viscosity `model`, pivot `type`, bearing `type`, ...), each
 * variant with its own table, so an unknown key lists what the variant
 * accepts. Every error is
 *     FILE:LINE:COL: key.path: message
 * with the line and column (1-based) of the offending node; for a missing
 * key, the mapping that should hold it; for a value that came from an
 * override, "--set KEY=VALUE: key.path: message". List entries are
 * numbered from 1 in key paths: bearing.pads[2].arc, operating.load[2]. */
#define _POSIX_C_SOURCE 200809L
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <sys/stat.h>

#include <libfyaml.h>

#include "io_impl.h"

#define MAX_INPUT_BYTES (4u << 20) /* a case is a few kB */
#define MAX_KEYS 24                /* keys in one section table */
#define MAX_TEXT 256               /* a scalar value */
#define DEG_PER_RAD (180.0 / TPJB_PI)

_Static_assert(sizeof(tpjb_bearing_type) == sizeof(int), "enum size");
_Static_assert(sizeof(tpjb_pivot_type) == sizeof(int), "enum size");
_Static_assert(sizeof(tpjb_viscosity_model) == sizeof(int), "enum size");
_Static_assert(sizeof(tpjb_density_model) == sizeof(int), "enum size");
_Static_assert(sizeof(tpjb_level) == sizeof(int), "enum size");
_Static_assert(sizeof(tpjb_cavitation) == sizeof(int), "enum size");

/* ======================================================================
 * Scratch structures: what the tables write before the case is assembled
 * ====================================================================== */

/* One pad as written (pattern or list entry); NAN = not given. */
typedef struct {
  tpjb_pad_params pad; /* thickness, mass, density, pivot, pitch */
  int count;           /* pattern */
  double arc;
  double first_pivot, first_lead;   /* pattern */
  double pivot_angle, leading_edge; /* list entry */
  double offset;
  double Cp, Cb, preload, preload_angle; /* list entry overrides */
  int pitch;
} pad_in;

typedef struct {
  double Cp, Cb, preload; /* NAN = not given */
  int geometry;           /* fixed: tpjb_fixed_geometry, -1 = none */
  int lobes;
  double groove_arc, arc, centre;
  int periodic;
  int list; /* pads given as a list */
  int n_list;
  pad_in pattern;
  pad_in pads[TPJB_MAX_PADS];
} bearing_in;

/* Keys accepted and validated now, used by later model levels. */
typedef struct {
  int energy;
  int mixing;
  double carry_over;
} model_in;

typedef struct {
  tpjb_case c;
  bearing_in b;
  model_in m;
  tpjb_io_output o; /* output: section (issue 6) */
  struct rotor_in *rot; /* rotor: section (rotor_schema.inc, issue 7) */
} case_in;

/* ======================================================================
 * Reader state, locations and messages
 * ====================================================================== */

/* A value and the key it belongs to (the key locates null values and is
 * the sequence node for list items). */
typedef struct {
  struct fy_node *v, *k;
} item;

/* A node an override grafted into the document (every node of the
 * grafted value, the new keys and the sections it created). Such nodes
 * have no position in the file and are reported as "--set KEY=VALUE". */
typedef struct {
  struct fy_node *node;
  const char *text; /* the KEY=VALUE argument */
} origin;

typedef struct {
  tpjb_ctx *ctx;
  const char *file; /* display name */
  const char *text; /* the input */
  size_t len;
  struct fy_document *fyd;
  tpjb_units *units; /* created on the first value with a unit */
  origin *orig;
  int n_orig, cap_orig;
  char path[256];
  size_t plen;
  case_in *ci;
  char name_default[128];
} rd;

static int is_alias(struct fy_node *n) {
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
#if defined(__GNUC__)
__attribute__((format(printf, 4, 5)))
#endif
static int
fail_at(rd *r, const item *it, const char *path, const char *fmt, ...) {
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

/* Shorthand: at the current path. */
#define FAIL(r, it, ...) fail_at((r), (it), (r)->path, __VA_ARGS__)

static size_t push(rd *r, const char *name) {
  size_t old = r->plen;
  snprintf(r->path + old, sizeof r->path - old, old ? ".%s" : "%s", name);
  r->plen = strlen(r->path);
  return old;
}

static size_t push_index(rd *r, int i) {
  size_t old = r->plen;
  snprintf(r->path + old, sizeof r->path - old, "[%d]", i);
  r->plen = strlen(r->path);
  return old;
}

static void pop(rd *r, size_t old) {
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
  if (fy_node_get_type(n) != FYNT_SCALAR || is_alias(n)) return 0;
  if (fy_node_get_style(n) != FYNS_PLAIN) return 0;
  size_t len;
  const char *s = fy_node_get_scalar(n, &len);
  if (!s || len == 0) return 1;
  return (len == 1 && s[0] == '~') ||
         (len == 4 && (!memcmp(s, "null", 4) || !memcmp(s, "Null", 4) ||
                       !memcmp(s, "NULL", 4)));
}

static const char *type_name(struct fy_node *n) {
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

static int check_alias(rd *r, const item *it) {
  if (!is_alias(it->v)) return 0;
  char q[80];
  size_t len;
  const char *s = fy_node_get_scalar(it->v, &len);
  quote_text(s ? s : "", s ? len : 0, q, sizeof q);
  return FAIL(r, it, "aliases are not supported (*%s)", q);
}

/* The text of a scalar value in buf; errors for collections, nulls and
 * over-long values. `what` is the expectation in messages. */
static int get_text(rd *r, const item *it, const char *what, char *buf,
                    size_t size) {
  int st = check_alias(r, it);
  if (st) return st;
  if (is_null(it->v) || fy_node_get_type(it->v) != FYNT_SCALAR)
    return FAIL(r, it, "expected %s, got %s", what, type_name(it->v));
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

static int want_mapping(rd *r, const item *it, const char *what) {
  int st = check_alias(r, it);
  if (st) return st;
  if (!it->v || fy_node_get_type(it->v) != FYNT_MAPPING)
    return FAIL(r, it, "expected %s, got %s", what, type_name(it->v));
  return 0;
}

static int want_sequence(rd *r, const item *it, const char *what) {
  int st = check_alias(r, it);
  if (st) return st;
  if (!it->v || fy_node_get_type(it->v) != FYNT_SEQUENCE)
    return FAIL(r, it, "expected %s, got %s", what, type_name(it->v));
  return 0;
}

/* Key text of a pair (NULL when the key is not a plain scalar). */
static const char *key_text(struct fy_node *k, size_t *len) {
  if (!k || fy_node_get_type(k) != FYNT_SCALAR || is_alias(k)) return NULL;
  return fy_node_get_scalar(k, len);
}

static int key_is(struct fy_node *k, const char *name) {
  size_t len;
  const char *s = key_text(k, &len);
  return s && len == strlen(name) && !memcmp(s, name, len);
}

/* The pair of map whose key is `name`. */
static struct fy_node_pair *map_pair(struct fy_node *map, const char *name) {
  if (!map || fy_node_get_type(map) != FYNT_MAPPING) return NULL;
  void *it = NULL;
  struct fy_node_pair *p;
  while ((p = fy_node_mapping_iterate(map, &it)))
    if (key_is(fy_node_pair_key(p), name)) return p;
  return NULL;
}

/* ======================================================================
 * Key tables
 * ====================================================================== */

typedef struct key key;
typedef int (*read_fn)(rd *r, const item *it, const key *k, void *dst);

enum {
  REQ = 1u << 0,        /* required */
  LO_OPEN = 1u << 1,    /* (lo, ... */
  HI_OPEN = 1u << 2,    /* ..., hi) */
  SI_DISPLAY = 1u << 3, /* show the range in SI even for angles */
  GROUP_SHIFT = 4,      /* alternatives: at most one key of a group */
  GROUP_MASK = 7u << GROUP_SHIFT
};
#define GROUP(g) ((unsigned)(g) << GROUP_SHIFT)

struct key {
  const char *name;
  read_fn read;
  size_t off; /* destination, from the section's base */
  unsigned flags;
  tpjb_quantity kind; /* numbers */
  double lo, hi;      /* range, in the display unit of the kind */
  const void *aux;    /* sub-section, variant, enum, SI unit text */
};

typedef struct section {
  const key *keys;
  int n;
  unsigned req_groups; /* bit g set: one key of group g is required */
  int (*finish)(rd *r, const item *map, void *dst, const item *vals);
} section;

typedef struct {
  int n;
  const char *const *names;
  const int *values;     /* stored as int, or */
  const double *dvalues; /* stored as double when set */
  unsigned available;    /* bit i: names[i] is implemented */
} enum_spec;

typedef struct {
  const char *tag; /* the key that picks the variant */
  int dflt;        /* variant when the tag is absent; -1: required */
  int n;
  const char *const *names;
  const int *values;
  const section *const *secs;
  size_t tag_off; /* where the value goes, from the variant's base */
} variant_spec;

#define NKEYS(a) ((int)(sizeof(a) / sizeof((a)[0])))
#define SECTION(keys, groups, fin)                                             \
  { keys, NKEYS(keys), groups, fin }

static int read_section(rd *r, const item *it, const section *sec, void *dst);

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
             loc, r->path, q, v, si, extra, eng_ranges[i].lo,
             eng_ranges[i].hi, si, q, eng_ranges[i].unit);
    add_warning(r, "input_bare_number", pad, msg);
    return;
  }
}

/* Convert the value to SI with the key's kind (or explicit SI unit) and
 * range-check it; *si receives the SI value. */
static int get_number(rd *r, const item *it, const key *k, const char *si_unit,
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
  int st = get_text(r, it, what, text, sizeof text);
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

static int read_num(rd *r, const item *it, const key *k, void *dst) {
  return get_number(r, it, k, NULL, 0, (double *)((char *)dst + k->off));
}

/* A number in an explicit SI unit (k->aux), e.g. "1/K^2". */
static int read_num_si(rd *r, const item *it, const key *k, void *dst) {
  return get_number(r, it, k, (const char *)k->aux, 0,
                    (double *)((char *)dst + k->off));
}

static int read_int(rd *r, const item *it, const key *k, void *dst) {
  double v;
  int st = get_number(r, it, k, NULL, 1, &v);
  if (st) return st;
  *(int *)((char *)dst + k->off) = (int)v;
  return 0;
}

/* [X, Y] */
static int read_vec2(rd *r, const item *it, const key *k, void *dst) {
  char what[96];
  snprintf(what, sizeof what, "a list of two %ss [X, Y]",
           tpjb__units_kind_name(k->kind));
  int st = want_sequence(r, it, what);
  if (st) return st;
  int n = fy_node_sequence_item_count(it->v);
  if (n != 2) return FAIL(r, it, "expected %s, got %d values", what, n);
  double *out = (double *)((char *)dst + k->off);
  for (int i = 0; i < 2; i++) {
    item e = {fy_node_sequence_get_by_index(it->v, i), it->v};
    size_t old = push_index(r, i + 1);
    st = get_number(r, &e, k, NULL, 0, &out[i]);
    pop(r, old);
    if (st) return st;
  }
  return 0;
}

/* ---- text, names, flags ------------------------------------------------ */

static int read_string(rd *r, const item *it, const key *k, void *dst) {
  char text[MAX_TEXT];
  size_t cap = (size_t)k->hi; /* size of the destination array */
  int st = get_text(r, it, "a text", text, sizeof text);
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
static int match_name(rd *r, const item *it, const char *const *names, int n,
                      int *idx) {
  char text[MAX_TEXT], list[300];
  join_names(names, n, ~0u, list, sizeof list);
  char what[340];
  snprintf(what, sizeof what, "one of %s", list);
  int st = get_text(r, it, what, text, sizeof text);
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

static int read_enum(rd *r, const item *it, const key *k, void *dst) {
  const enum_spec *e = k->aux;
  int i, st = match_name(r, it, e->names, e->n, &i);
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

static int read_bool(rd *r, const item *it, const key *k, void *dst) {
  static const char *const t[] = {"true", "True", "TRUE"};
  static const char *const f[] = {"false", "False", "FALSE"};
  char text[MAX_TEXT];
  int st = get_text(r, it, "true or false", text, sizeof text);
  if (st) return st;
  for (int i = 0; i < 3; i++) {
    if (!strcmp(text, t[i])) return *(int *)((char *)dst + k->off) = 1, 0;
    if (!strcmp(text, f[i])) return *(int *)((char *)dst + k->off) = 0, 0;
  }
  char q[80];
  quote_text(text, strlen(text), q, sizeof q);
  return FAIL(r, it, "expected true or false, got '%s'", q);
}

/* The tag of a variant: already read by read_variant. */
static int read_tag(rd *r, const item *it, const key *k, void *dst) {
  (void)r, (void)it, (void)k, (void)dst;
  return 0;
}

/* ---- mappings ---------------------------------------------------------- */

static int read_map(rd *r, const item *it, const key *k, void *dst) {
  return read_section(r, it, (const section *)k->aux, (char *)dst + k->off);
}

static int read_variant(rd *r, const item *it, const key *k, void *dst) {
  const variant_spec *v = k->aux;
  char list[300], what[340];
  join_names(v->names, v->n, ~0u, list, sizeof list);
  snprintf(what, sizeof what, "a mapping with %s: %s", v->tag, list);
  int st = want_mapping(r, it, what);
  if (st) return st;
  char *base = (char *)dst + k->off;
  struct fy_node_pair *p = map_pair(it->v, v->tag);
  int idx = v->dflt;
  if (p) {
    item t = {fy_node_pair_value(p), fy_node_pair_key(p)};
    size_t old = push(r, v->tag);
    st = match_name(r, &t, v->names, v->n, &idx);
    pop(r, old);
    if (st) return st;
  } else if (idx < 0) {
    size_t old = push(r, v->tag);
    st = FAIL(r, it, "required key is missing (one of %s)", list);
    pop(r, old);
    return st;
  }
  if (!v->secs[idx]) {
    size_t old = push(r, v->tag);
    st =
        FAIL(r, it, "'%s' is not available yet in this version", v->names[idx]);
    pop(r, old);
    return st;
  }
  int value = v->values ? v->values[idx] : idx;
  memcpy(base + v->tag_off, &value, sizeof value);
  return read_section(r, it, v->secs[idx], base);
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

static int read_section(rd *r, const item *it, const section *sec, void *dst) {
  char list[400];
  size_t j = 0;
  list[0] = '\0';
  for (int i = 0; i < sec->n && j < sizeof list; i++)
    j += (size_t)snprintf(list + j, sizeof list - j, "%s%s", i ? ", " : "",
                          sec->keys[i].name);
  char what[440];
  snprintf(what, sizeof what, "a mapping (keys: %s)", list);
  int st = want_mapping(r, it, what);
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
      return FAIL(r, &ki, "keys must be plain names, got %s", type_name(kn));
    int idx = -1;
    for (int i = 0; i < sec->n; i++)
      if (len == strlen(sec->keys[i].name) &&
          !memcmp(name, sec->keys[i].name, len))
        idx = i;
    if (idx < 0) {
      char q[80];
      quote_text(name, len, q, sizeof q);
      size_t old = push(r, q);
      st = FAIL(r, &ki, "unknown key (expected one of: %s)", list);
      pop(r, old);
      return st;
    }
    if (vals[idx].k) { /* libfyaml rejects duplicates; keep the guard */
      size_t old = push(r, sec->keys[idx].name);
      st = FAIL(r, &ki, "duplicate key");
      pop(r, old);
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
      size_t old = push(r, sec->keys[b].name);
      st = FAIL(r, &vals[b], "give either %s or %s, not both",
                sec->keys[a].name, sec->keys[b].name);
      pop(r, old);
      return st;
    }
    if (first < 0 && (sec->req_groups & (1u << g))) {
      int k0 = -1;
      for (int i = 0; i < sec->n && k0 < 0; i++)
        if ((sec->keys[i].flags & GROUP_MASK) == GROUP(g)) k0 = i;
      char others[200];
      group_list(sec, g, k0, others, sizeof others);
      size_t old = push(r, sec->keys[k0].name);
      st = FAIL(r, it, "required key is missing (or give %s)", others);
      pop(r, old);
      return st;
    }
  }
  for (int i = 0; i < sec->n; i++)
    if ((sec->keys[i].flags & REQ) && !vals[i].k) {
      size_t old = push(r, sec->keys[i].name);
      st = FAIL(r, it, "required key is missing");
      pop(r, old);
      return st;
    }
  for (int i = 0; i < sec->n; i++) {
    if (!vals[i].k) continue;
    size_t old = push(r, sec->keys[i].name);
    st = sec->keys[i].read(r, &vals[i], &sec->keys[i], dst);
    pop(r, old);
    if (st) return st;
  }
  return sec->finish ? sec->finish(r, it, dst, vals) : 0;
}

/* Value item of key `name` in a section's vals (NULL when absent). */
static const item *val_of(const section *sec, const item *vals,
                          const char *name) {
  for (int i = 0; i < sec->n; i++)
    if (!strcmp(sec->keys[i].name, name)) return vals[i].k ? &vals[i] : NULL;
  return NULL;
}

/* ======================================================================
 * The schema (docs/user/input.md lists it for users)
 * ====================================================================== */

#define INF INFINITY
#define NUM(name, T, field, kind, lo, hi, fl)                                  \
  { name, read_num, offsetof(T, field), fl, kind, lo, hi, NULL }
#define INT(name, T, field, lo, hi, fl)                                        \
  { name, read_int, offsetof(T, field), fl, TPJB_QTY_NONE, lo, hi, NULL }

/* ---- pivot (bearing.pads.pivot) ----------------------------------------- */

#define PIV(name, field, kind, lo, hi, fl)                                     \
  NUM(name, tpjb_pivot_params, field, kind, lo, hi, fl)
#define PIVOT_TAG                                                              \
  { "type", read_tag, 0, 0, TPJB_QTY_NONE, 0, 0, NULL }
#define HERTZ_KEYS                                                             \
  PIV("r_pivot", r_pivot, TPJB_QTY_LENGTH, 0, INF, REQ | LO_OPEN),             \
      PIV("r_seat", r_seat, TPJB_QTY_LENGTH, 0, INF, 0),                       \
      PIV("E1", E1, TPJB_QTY_MODULUS, 0, INF, LO_OPEN),                        \
      PIV("nu1", nu1, TPJB_QTY_NONE, 0, 0.5, HI_OPEN),                         \
      PIV("E2", E2, TPJB_QTY_MODULUS, 0, INF, LO_OPEN),                        \
      PIV("nu2", nu2, TPJB_QTY_NONE, 0, 0.5, HI_OPEN),                         \
      PIV("preload_force", preload_force, TPJB_QTY_FORCE, 0, INF, 0)

static const key pivot_rigid_keys[] = {PIVOT_TAG};
static const key pivot_linear_keys[] = {
    PIVOT_TAG,
    PIV("stiffness", stiffness, TPJB_QTY_STIFFNESS, 0, INF, REQ | LO_OPEN)};
static const key pivot_sphere_keys[] = {PIVOT_TAG, HERTZ_KEYS};
static const key pivot_cylinder_keys[] = {PIVOT_TAG, HERTZ_KEYS,
                                          PIV("length_contact", length_contact,
                                              TPJB_QTY_LENGTH, 0, INF,
                                              REQ | LO_OPEN)};
static const section pivot_rigid = SECTION(pivot_rigid_keys, 0, NULL);
static const section pivot_linear = SECTION(pivot_linear_keys, 0, NULL);
static const section pivot_sphere = SECTION(pivot_sphere_keys, 0, NULL);
static const section pivot_cylinder = SECTION(pivot_cylinder_keys, 0, NULL);

static const char *const pivot_names[] = {
#define TPJB_X_NAME(e, name) [e] = name,
    TPJB_PIVOT_LIST(TPJB_X_NAME)
#undef TPJB_X_NAME
};
static const section *const pivot_secs[TPJB_PIVOT_COUNT] = {
    [TPJB_PIVOT_RIGID] = &pivot_rigid,
    [TPJB_PIVOT_LINEAR] = &pivot_linear,
    [TPJB_PIVOT_HERTZ_SPHERE] = &pivot_sphere,
    [TPJB_PIVOT_HERTZ_CYLINDER] = &pivot_cylinder,
};
static const variant_spec pivot_variant = {"type",
                                           -1,
                                           TPJB_PIVOT_COUNT,
                                           pivot_names,
                                           NULL,
                                           pivot_secs,
                                           offsetof(tpjb_pivot_params, type)};

/* ---- pads --------------------------------------------------------------- */

#define PAD(name, field, kind, lo, hi, fl)                                     \
  NUM(name, pad_in, field, kind, lo, hi, fl)
#define PAD_ARC PAD("arc", arc, TPJB_QTY_ANGLE, 0, 360, REQ | LO_OPEN)
#define PAD_OFFSET PAD("offset", offset, TPJB_QTY_NONE, 0, 1, 0)
#define PAD_THICKNESS                                                          \
  PAD("thickness", pad.thickness, TPJB_QTY_LENGTH, 0, INF, LO_OPEN)
#define PAD_MASS PAD("mass", pad.mass, TPJB_QTY_MASS, 0, INF, LO_OPEN)
#define PAD_DENSITY                                                            \
  PAD("density", pad.density, TPJB_QTY_DENSITY, 0, INF, LO_OPEN),              \
      PAD("inertia_tilt", pad.J_tilt, TPJB_QTY_INERTIA, 0, INF, 0),            \
      PAD("inertia_pitch", pad.J_pitch, TPJB_QTY_INERTIA, 0, INF, 0)
#define PAD_PIVOT                                                              \
  {                                                                            \
    "pivot", read_variant, offsetof(pad_in, pad.pivot), 0, TPJB_QTY_NONE, 0,   \
        0, &pivot_variant                                                      \
  }
#define PAD_PITCH                                                              \
  { "pitch", read_bool, offsetof(pad_in, pitch), 0, TPJB_QTY_NONE, 0, 0, NULL }
#define ANGLE(name, field, fl) PAD(name, field, TPJB_QTY_ANGLE, -360, 360, fl)
#define PAD_CLEARANCES                                                         \
  PAD("pad_clearance", Cp, TPJB_QTY_LENGTH, 0, INF, LO_OPEN),                  \
      PAD("bearing_clearance", Cb, TPJB_QTY_LENGTH, 0, INF, LO_OPEN),          \
      PAD("preload", preload, TPJB_QTY_NONE, 0, 1, HI_OPEN)

static const key tilting_pattern_keys[] = {
    INT("count", pad_in, count, 1, TPJB_MAX_PADS, REQ),
    PAD_ARC,
    ANGLE("first_pivot", first_pivot, GROUP(1)),
    ANGLE("first_leading_edge", first_lead, GROUP(1)),
    PAD_OFFSET,
    PAD_THICKNESS,
    PAD_MASS,
    PAD_DENSITY,
    PAD_PIVOT,
    PAD_PITCH};
static const key fixed_pattern_keys[] = {
    INT("count", pad_in, count, 1, TPJB_MAX_PADS, REQ), PAD_ARC,
    ANGLE("first_leading_edge", first_lead, REQ), PAD_OFFSET, PAD_THICKNESS};
static const key tilting_pad_keys[] = {
    PAD_ARC,
    ANGLE("pivot_angle", pivot_angle, GROUP(1)),
    ANGLE("leading_edge", leading_edge, GROUP(1)),
    PAD_OFFSET,
    PAD_CLEARANCES,
    PAD_THICKNESS,
    PAD_MASS,
    PAD_DENSITY,
    PAD_PIVOT,
    PAD_PITCH};
static const key fixed_pad_keys[] = {
    PAD_ARC,        ANGLE("leading_edge", leading_edge, REQ), PAD_OFFSET,
    PAD_CLEARANCES, ANGLE("preload_angle", preload_angle, 0), PAD_THICKNESS};

static int tilting_pad_finish(rd *r, const item *map, void *dst,
                              const item *vals);
static int fixed_pad_finish(rd *r, const item *map, void *dst,
                            const item *vals);
static const section tilting_pattern =
    SECTION(tilting_pattern_keys, 1u << 1, NULL);
static const section fixed_pattern = SECTION(fixed_pattern_keys, 0, NULL);
static const section tilting_pad =
    SECTION(tilting_pad_keys, 1u << 1, tilting_pad_finish);
static const section fixed_pad = SECTION(fixed_pad_keys, 0, fixed_pad_finish);

/* Pad clearance C_p, bearing (assembled) clearance C_b and preload
 * m = 1 - C_b/C_p: any two define the third; all three must agree, within
 * |C_p (1 - m) - C_b| <= CLEARANCE_AGREE C_b (data sheets round the
 * preload to two digits). Given two clearances, the preload follows from
 * them (*m = NAN); given C_b and m, *Cp = C_b/(1 - m). `need_cp`: C_p
 * must result (the bearing's own keys; a pad may inherit it). */
#define CLEARANCE_AGREE 0.01
static const struct section bearing_fixed;
static int clearances(rd *r, const item *map, const section *sec,
                      const item *vals, const char *cp_name, double *Cp,
                      double *Cb, double *m, int need_cp) {
  const item *icp = val_of(sec, vals, cp_name);
  if (!icp && strcmp(cp_name, "pad_clearance"))
    icp = val_of(sec, vals, "pad_clearance");
  const item *icb = val_of(sec, vals, "bearing_clearance");
  const item *im = val_of(sec, vals, "preload");
  int st;
  if (icp && icb && im) {
    double cb = *Cp * (1.0 - *m);
    if (!(fabs(cb - *Cb) <= CLEARANCE_AGREE * *Cb)) {
      size_t old = push(r, "preload");
      st = FAIL(r, im,
                "pad_clearance %g m, bearing_clearance %g m and preload %g "
                "disagree: 1 - C_b/C_p = %.4g (C_p (1 - m) = %g m against "
                "C_b, more than %g %% apart); give two of them, or three "
                "that agree",
                *Cp, *Cb, *m, 1.0 - *Cb / *Cp, cb, 100.0 * CLEARANCE_AGREE);
      pop(r, old);
      return st;
    }
    *m = NAN; /* the preload of the two clearances */
  } else if (!icp && icb && im) {
    *Cp = *Cb / (1.0 - *m);
    *m = NAN;
  } else if (!icp && need_cp) {
    int alt = val_of(sec, vals, "clearance") == NULL &&
              sec == &bearing_fixed; /* fixed: pad_clearance or clearance */
    size_t old = push(r, cp_name);
    st = FAIL(r, map,
              "required key is missing (give %s%s, or two of %s, "
              "bearing_clearance and preload)",
              cp_name, alt ? " or clearance" : "", cp_name);
    pop(r, old);
    return st;
  }
  return 0;
}

static int pad_finish(rd *r, const item *map, pad_in *p, const item *vals,
                      const section *sec) {
  return clearances(r, map, sec, vals, "pad_clearance", &p->Cp, &p->Cb,
                    &p->preload, 0);
}
static int tilting_pad_finish(rd *r, const item *map, void *dst,
                              const item *vals) {
  return pad_finish(r, map, dst, vals, &tilting_pad);
}
static int fixed_pad_finish(rd *r, const item *map, void *dst,
                            const item *vals) {
  return pad_finish(r, map, dst, vals, &fixed_pad);
}

static void pad_in_init(pad_in *p) {
  memset(p, 0, sizeof *p);
  tpjb_pad_params_default(&p->pad);
  p->count = 0;
  p->arc = p->first_pivot = p->first_lead = NAN;
  p->pivot_angle = p->leading_edge = NAN;
  p->offset = 0.5;
  p->Cp = p->Cb = p->preload = p->preload_angle = NAN;
  p->pitch = 0;
}

/* bearing.pads: a pattern (mapping) or a list of per-pad mappings. */
static int read_pads(rd *r, const item *it, const key *k, void *dst) {
  (void)k;
  case_in *ci = dst;
  bearing_in *b = &ci->b;
  int fixed = ci->c.bearing.type == TPJB_BEARING_FIXED;
  int st = check_alias(r, it);
  if (st) return st;
  if (it->v && fy_node_get_type(it->v) == FYNT_MAPPING) {
    b->list = 0;
    pad_in_init(&b->pattern);
    st = read_section(r, it, fixed ? &fixed_pattern : &tilting_pattern,
                      &b->pattern);
    b->pattern.pad.pitch_free = b->pattern.pitch;
    return st;
  }
  if (!it->v || fy_node_get_type(it->v) != FYNT_SEQUENCE)
    return FAIL(r, it,
                "expected a pattern (a mapping with count, arc, ...) or a "
                "list of pads, got %s",
                type_name(it->v));
  int n = fy_node_sequence_item_count(it->v);
  if (n < 1 || n > TPJB_MAX_PADS)
    return FAIL(r, it, "expected 1 to %d pads, got %d", TPJB_MAX_PADS, n);
  b->list = 1;
  b->n_list = n;
  for (int i = 0; i < n; i++) {
    item e = {fy_node_sequence_get_by_index(it->v, i), it->v};
    pad_in *p = &b->pads[i];
    pad_in_init(p);
    size_t old = push_index(r, i + 1);
    st = read_section(r, &e, fixed ? &fixed_pad : &tilting_pad, p);
    pop(r, old);
    if (st) return st;
    p->pad.pitch_free = p->pitch;
  }
  return 0;
}

/* ---- bearing ------------------------------------------------------------ */

static const char *const geometry_names[] = {
#define TPJB_X_NAME(e, name) [e] = name,
    TPJB_FIXED_GEOMETRY_LIST(TPJB_X_NAME)
#undef TPJB_X_NAME
};
static const enum_spec geometry_enum = {TPJB_FIXED_GEOMETRY_COUNT,
                                        geometry_names, NULL, NULL, 0};
static const char *const circumferential_names[] = {"bounded", "periodic"};
static const enum_spec circumferential_enum = {2, circumferential_names, NULL,
                                               NULL, 0};

#define BRG(name, field, kind, lo, hi, fl)                                     \
  NUM(name, case_in, field, kind, lo, hi, fl)
#define BEARING_TAG                                                            \
  { "type", read_tag, 0, 0, TPJB_QTY_NONE, 0, 0, NULL }
#define BEARING_SIZE                                                           \
  BRG("journal_radius", c.bearing.R, TPJB_QTY_LENGTH, 0, INF, REQ | LO_OPEN),  \
      BRG("length", c.bearing.L, TPJB_QTY_LENGTH, 0, INF, REQ | LO_OPEN)
#define BEARING_PRELOAD                                                        \
  BRG("bearing_clearance", b.Cb, TPJB_QTY_LENGTH, 0, INF, LO_OPEN),            \
      BRG("preload", b.preload, TPJB_QTY_NONE, 0, 1, HI_OPEN)
#define BEARING_PADS(fl)                                                       \
  { "pads", read_pads, 0, fl, TPJB_QTY_NONE, 0, 0, NULL }

static int bearing_finish(rd *r, const item *map, void *dst, const item *vals);

#define BEARING_ROUGHNESS /* the warnings' film parameter (warnings.h) */ \
  BRG("roughness", c.limits.roughness, TPJB_QTY_LENGTH, 0, 1e-3, 0)
static const key tilting_keys[] = {
    BEARING_TAG, BEARING_SIZE, BEARING_ROUGHNESS,
    BRG("pad_clearance", b.Cp, TPJB_QTY_LENGTH, 0, INF, LO_OPEN),
    BEARING_PRELOAD, BEARING_PADS(REQ)};
static const key fixed_keys[] = {
    BEARING_TAG,
    BEARING_SIZE,
    BEARING_ROUGHNESS,
    BRG("pad_clearance", b.Cp, TPJB_QTY_LENGTH, 0, INF, LO_OPEN | GROUP(1)),
    BRG("clearance", b.Cp, TPJB_QTY_LENGTH, 0, INF, LO_OPEN | GROUP(1)),
    BEARING_PRELOAD,
    BEARING_PADS(GROUP(3)),
    {"geometry", read_enum, offsetof(case_in, b.geometry), GROUP(3),
     TPJB_QTY_NONE, 0, 0, &geometry_enum},
    INT("lobes", case_in, b.lobes, 2, TPJB_MAX_PADS, 0),
    BRG("groove_arc", b.groove_arc, TPJB_QTY_ANGLE, 0, 180, HI_OPEN),
    BRG("arc", b.arc, TPJB_QTY_ANGLE, 0, 360, LO_OPEN),
    BRG("centre", b.centre, TPJB_QTY_ANGLE, -360, 360, 0),
    {"circumferential", read_enum, offsetof(case_in, b.periodic), 0,
     TPJB_QTY_NONE, 0, 0, &circumferential_enum}};
static const section bearing_tilting = SECTION(tilting_keys, 0, bearing_finish);
static const section bearing_fixed =
    SECTION(fixed_keys, 1u << 3, bearing_finish);

static const char *const bearing_type_names[] = {"tilting_pad", "fixed"};
static const int bearing_type_values[] = {TPJB_BEARING_TILTING_PAD,
                                          TPJB_BEARING_FIXED};
static const section *const bearing_secs[] = {&bearing_tilting, &bearing_fixed};
static const variant_spec bearing_variant = {"type",
                                             0,
                                             2,
                                             bearing_type_names,
                                             bearing_type_values,
                                             bearing_secs,
                                             offsetof(case_in, c.bearing.type)};

/* Geometry-dependent keys of a fixed bearing. */
static int bearing_finish(rd *r, const item *map, void *dst, const item *vals) {
  case_in *ci = dst;
  bearing_in *b = &ci->b;
  int fixed = ci->c.bearing.type == TPJB_BEARING_FIXED;
  const section *sec = fixed ? &bearing_fixed : &bearing_tilting;
  const item *cb = val_of(sec, vals, "bearing_clearance");
  int st;
  const char *cp_name =
      fixed && val_of(sec, vals, "clearance") ? "clearance" : "pad_clearance";
  if ((st = clearances(r, map, sec, vals, cp_name, &b->Cp, &b->Cb,
                       &b->preload, 1)) != 0)
    return st;
  if (cb && !(b->Cb <= b->Cp)) {
    size_t old = push(r, "bearing_clearance");
    st = FAIL(r, cb,
              "must be <= the pad clearance %g m (preload 1 - C_b/C_p "
              ">= 0), got %g m",
              b->Cp, b->Cb);
    pop(r, old);
    return st;
  }
  if (!fixed || b->geometry < 0) {
    static const char *const geo_only[] = {"lobes", "groove_arc", "arc",
                                           "centre"};
    for (int i = 0; fixed && i < 4; i++) {
      const item *x = val_of(sec, vals, geo_only[i]);
      if (x) {
        size_t old = push(r, geo_only[i]);
        st = FAIL(r, x, "only used with bearing.geometry");
        pop(r, old);
        return st;
      }
    }
    return 0;
  }
  /* which keys each geometry uses (1) or needs (2) */
  enum { G_LOBES, G_GROOVE, G_ARC, G_CENTRE, G_PRELOAD, G_CIRC, G_N };
  static const char *const names[G_N] = {
      "lobes", "groove_arc", "arc", "centre", "preload", "circumferential"};
  static const unsigned char use[TPJB_FIXED_GEOMETRY_COUNT][G_N] = {
      [TPJB_FIXED_PLAIN] = {0, 0, 0, 0, 0, 0},
      [TPJB_FIXED_PARTIAL_ARC] = {0, 0, 2, 1, 1, 0},
      [TPJB_FIXED_TWO_AXIAL_GROOVE] = {0, 2, 0, 1, 0, 0},
      [TPJB_FIXED_ELLIPTICAL] = {0, 2, 0, 1, 2, 0},
      [TPJB_FIXED_OFFSET_HALVES] = {0, 2, 0, 1, 2, 0},
      [TPJB_FIXED_MULTI_LOBE] = {2, 2, 0, 1, 2, 0},
  };
  const char *gname = geometry_names[b->geometry];
  for (int g = 0; g < G_N; g++) {
    const item *x = val_of(sec, vals, names[g]);
    if (g == G_PRELOAD && !x) x = val_of(sec, vals, "bearing_clearance");
    const char *kname = x && g == G_PRELOAD && !val_of(sec, vals, "preload")
                            ? "bearing_clearance"
                            : names[g];
    if (x && !use[b->geometry][g]) {
      size_t old = push(r, kname);
      st = FAIL(r, x, "not used by geometry %s", gname);
      pop(r, old);
      return st;
    }
    if (!x && use[b->geometry][g] == 2) {
      size_t old = push(r, names[g]);
      st = FAIL(r, map, "required key for geometry %s is missing%s", gname,
                g == G_PRELOAD ? " (or give bearing_clearance)" : "");
      pop(r, old);
      return st;
    }
  }
  if (!val_of(sec, vals, "centre"))
    b->centre =
        (b->geometry == TPJB_FIXED_PARTIAL_ARC ? 270.0 : 90.0) / DEG_PER_RAD;
  return 0;
}

/* ---- lubricant ---------------------------------------------------------- */

#define VIS(name, field, kind, lo, hi, fl)                                     \
  NUM(name, tpjb_viscosity_params, field, kind, lo, hi, fl)
#define VIS_TAG                                                                \
  { "model", read_tag, 0, 0, TPJB_QTY_NONE, 0, 0, NULL }
#define VIS_BARUS VIS("barus", barus, TPJB_QTY_INVERSE_PRESSURE, 0, INF, 0)
#define T_POS(name, T, field, fl)                                              \
  NUM(name, T, field, TPJB_QTY_TEMPERATURE, 0, INF, (fl) | LO_OPEN)

static const char *const log_names[] = {"ln", "log10"};
static const double log_values[] = {2.71828182845904523536, 10.0};
static const enum_spec log_enum = {2, log_names, NULL, log_values, 0};
static const char *const tunit_names[] = {"K", "R"};
static const double tunit_values[] = {1.0, 1.8};
static const enum_spec tunit_enum = {2, tunit_names, NULL, tunit_values, 0};

static int walther_finish(rd *r, const item *map, void *dst, const item *vals);

static const key visc_constant_keys[] = {
    VIS_TAG, VIS("mu", mu, TPJB_QTY_DYNAMIC_VISCOSITY, 0, INF, REQ | LO_OPEN),
    VIS_BARUS};
static const key visc_walther_keys[] = {
    VIS_TAG,
    VIS("nu1", nu1, TPJB_QTY_KINEMATIC_VISCOSITY, 0, INF, LO_OPEN),
    T_POS("T1", tpjb_viscosity_params, T1, 0),
    VIS("nu2", nu2, TPJB_QTY_KINEMATIC_VISCOSITY, 0, INF, LO_OPEN),
    T_POS("T2", tpjb_viscosity_params, T2, 0),
    VIS("A", A, TPJB_QTY_NONE, -INF, INF, 0),
    VIS("B", B, TPJB_QTY_NONE, 0, INF, LO_OPEN),
    {"log", read_enum, offsetof(tpjb_viscosity_params, log_base), 0,
     TPJB_QTY_NONE, 0, 0, &log_enum},
    VIS("offset", offset, TPJB_QTY_NONE, 0, 1, HI_OPEN),
    {"temperature_unit", read_enum,
     offsetof(tpjb_viscosity_params, temperature_scale), 0, TPJB_QTY_NONE, 0, 0,
     &tunit_enum},
    VIS_BARUS};
static const key visc_exponential_keys[] = {
    VIS_TAG, VIS("mu0", mu0, TPJB_QTY_DYNAMIC_VISCOSITY, 0, INF, REQ | LO_OPEN),
    T_POS("T0", tpjb_viscosity_params, T0, REQ),
    VIS("beta", beta, TPJB_QTY_INVERSE_TEMPERATURE, 0, INF, REQ), VIS_BARUS};
static const key visc_polynomial_keys[] = {
    VIS_TAG,
    VIS("mu0", mu0, TPJB_QTY_DYNAMIC_VISCOSITY, 0, INF, REQ | LO_OPEN),
    T_POS("T_ref", tpjb_viscosity_params, T_ref, REQ),
    VIS("p_ref", p_ref, TPJB_QTY_PRESSURE, -INF, INF, 0),
    VIS("b_p1", b_p1, TPJB_QTY_INVERSE_PRESSURE, -INF, INF, 0),
    VIS("b_t1", b_t1, TPJB_QTY_INVERSE_TEMPERATURE, -INF, INF, REQ),
    {"b_t2", read_num_si, offsetof(tpjb_viscosity_params, b_t2), 0,
     TPJB_QTY_NONE, -INF, INF, "1/K^2"},
    VIS_BARUS};
static const section visc_constant = SECTION(visc_constant_keys, 0, NULL);
static const section visc_walther =
    SECTION(visc_walther_keys, 0, walther_finish);
static const section visc_exponential = SECTION(visc_exponential_keys, 0, NULL);
static const section visc_polynomial = SECTION(visc_polynomial_keys, 0, NULL);

static const char *const visc_names[] = {
#define TPJB_X_NAME(e, name) [e] = name,
    TPJB_VISCOSITY_LIST(TPJB_X_NAME)
#undef TPJB_X_NAME
};
static const section *const visc_secs[TPJB_VISCOSITY_COUNT] = {
    [TPJB_VISCOSITY_CONSTANT] = &visc_constant,
    [TPJB_VISCOSITY_WALTHER] = &visc_walther,
    [TPJB_VISCOSITY_EXPONENTIAL] = &visc_exponential,
    [TPJB_VISCOSITY_POLYNOMIAL] = &visc_polynomial,
};
static const variant_spec visc_variant = {
    "model",
    -1,
    TPJB_VISCOSITY_COUNT,
    visc_names,
    NULL,
    visc_secs,
    offsetof(tpjb_viscosity_params, model)};

/* Walther: fitted from (nu1, T1, nu2, T2) or given A, B. */
static int walther_finish(rd *r, const item *map, void *dst, const item *vals) {
  tpjb_viscosity_params *v = dst;
  static const char *const fit[] = {"nu1", "T1", "nu2", "T2"};
  static const char *const ab[] = {"A", "B"};
  const item *first_fit = NULL, *first_ab = NULL;
  int n_fit = 0, n_ab = 0, st;
  for (int i = 0; i < 4; i++)
    if (val_of(&visc_walther, vals, fit[i]))
      n_fit++, first_fit =
                   first_fit ? first_fit : val_of(&visc_walther, vals, fit[i]);
  for (int i = 0; i < 2; i++)
    if (val_of(&visc_walther, vals, ab[i]))
      n_ab++,
          first_ab = first_ab ? first_ab : val_of(&visc_walther, vals, ab[i]);
  if (n_fit && n_ab) {
    const char *name = val_of(&visc_walther, vals, "A") ? "A" : "B";
    size_t old = push(r, name);
    st = FAIL(r, first_ab,
              "give either nu1, T1, nu2, T2 (a fit) or A, B, not both");
    pop(r, old);
    return st;
  }
  if (!n_fit && !n_ab)
    return FAIL(r, map,
                "give nu1, T1, nu2, T2 (two viscosities to fit) or "
                "the constants A, B");
  const char *const *need = n_fit ? fit : ab;
  int n_need = n_fit ? 4 : 2;
  for (int i = 0; i < n_need; i++)
    if (!val_of(&visc_walther, vals, need[i])) {
      size_t old = push(r, need[i]);
      st = FAIL(r, map, "required key is missing (the %s form needs %s)",
                n_fit ? "fitted" : "constant",
                n_fit ? "nu1, T1, nu2 and T2" : "A and B");
      pop(r, old);
      return st;
    }
  v->walther_fit = n_fit ? 1 : 0;
  if (n_fit) {
    if (!(v->T2 > v->T1)) {
      size_t old = push(r, "T2");
      st = FAIL(r, val_of(&visc_walther, vals, "T2"),
                "must be above T1 = %g K, got %g K", v->T1, v->T2);
      pop(r, old);
      return st;
    }
    if (!(v->nu2 < v->nu1)) {
      size_t old = push(r, "nu2");
      st = FAIL(r, val_of(&visc_walther, vals, "nu2"),
                "must be below nu1 = %g cSt (the viscosity falls with "
                "temperature), got %g cSt",
                v->nu1 * 1e6, v->nu2 * 1e6);
      pop(r, old);
      return st;
    }
    const char *nk[2] = {"nu1", "nu2"};
    double nu[2] = {v->nu1, v->nu2};
    for (int i = 0; i < 2; i++)
      if (!(nu[i] * 1e6 + v->offset > 1.0)) {
        size_t old = push(r, nk[i]);
        st = FAIL(r, val_of(&visc_walther, vals, nk[i]),
                  "must be above %g cSt for the Walther law (nu + offset > 1 "
                  "cSt), got %g cSt",
                  1.0 - v->offset, nu[i] * 1e6);
        pop(r, old);
        return st;
      }
  }
  return 0;
}

/* density: a number (constant) or a mapping of a model. */
#define DEN(name, field, kind, lo, hi, fl)                                     \
  NUM(name, tpjb_density_params, field, kind, lo, hi, fl)
#define DEN_TAG                                                                \
  { "model", read_tag, 0, 0, TPJB_QTY_NONE, 0, 0, NULL }
static int read_coefficients(rd *r, const item *it, const key *k, void *dst);
static const key density_constant_keys[] = {
    DEN_TAG, DEN("rho", rho, TPJB_QTY_DENSITY, 0, INF, REQ | LO_OPEN)};
static const key density_linear_keys[] = {
    DEN_TAG, DEN("rho0", rho0, TPJB_QTY_DENSITY, 0, INF, REQ | LO_OPEN),
    T_POS("T0", tpjb_density_params, T0, REQ),
    DEN("expansion", expansion, TPJB_QTY_INVERSE_TEMPERATURE, 0, 0.01,
        REQ | HI_OPEN)};
static const key density_volume_keys[] = {
    DEN_TAG,
    T_POS("T_ref", tpjb_density_params, specific_volume.T_ref, REQ),
    {"coefficients", read_coefficients,
     offsetof(tpjb_density_params, specific_volume), REQ, TPJB_QTY_NONE, 0, 0,
     NULL}};
static const section density_constant = SECTION(density_constant_keys, 0, NULL);
static const section density_linear = SECTION(density_linear_keys, 0, NULL);
static const section density_volume = SECTION(density_volume_keys, 0, NULL);
static const char *const density_names[] = {
#define TPJB_X_NAME(e, name) [e] = name,
    TPJB_DENSITY_LIST(TPJB_X_NAME)
#undef TPJB_X_NAME
};
static const section *const density_secs[TPJB_DENSITY_COUNT] = {
    [TPJB_DENSITY_CONSTANT] = &density_constant,
    [TPJB_DENSITY_LINEAR] = &density_linear,
    [TPJB_DENSITY_SPECIFIC_VOLUME] = &density_volume,
};
static const variant_spec density_variant = {
    "model",
    TPJB_DENSITY_LINEAR,
    TPJB_DENSITY_COUNT,
    density_names,
    NULL,
    density_secs,
    offsetof(tpjb_density_params, model)};

static int read_density(rd *r, const item *it, const key *k, void *dst) {
  tpjb_density_params *d = (tpjb_density_params *)((char *)dst + k->off);
  if (it->v && fy_node_get_type(it->v) == FYNT_MAPPING && !is_alias(it->v)) {
    key kv = *k;
    kv.aux = &density_variant;
    return read_variant(r, it, &kv, dst);
  }
  static const key rho = {"density",        read_num, 0,   LO_OPEN,
                          TPJB_QTY_DENSITY, 0,        INF, NULL};
  int st = get_number(r, it, &rho, NULL, 0, &d->rho);
  if (st) return st;
  d->model = TPJB_DENSITY_CONSTANT;
  return 0;
}

/* A property polynomial: coefficients [c0, c1, ...] in SI (c0 > 0). */
static int read_coefficients(rd *r, const item *it, const key *k, void *dst) {
  tpjb_poly *q = (tpjb_poly *)((char *)dst + k->off);
  char what[80];
  snprintf(what, sizeof what, "a list of 1 to %d numbers", TPJB_POLY_MAX);
  int st = want_sequence(r, it, what);
  if (st) return st;
  int n = fy_node_sequence_item_count(it->v);
  if (n < 1 || n > TPJB_POLY_MAX)
    return FAIL(r, it, "expected %s, got %d", what, n);
  for (int i = 0; i < n; i++) {
    item e = {fy_node_sequence_get_by_index(it->v, i), it->v};
    key kc = {"c",
              read_num,
              0,
              i == 0 ? LO_OPEN : 0,
              TPJB_QTY_NONE,
              i == 0 ? 0.0 : -INF,
              INF,
              NULL};
    size_t old = push_index(r, i + 1);
    st = get_number(r, &e, &kc, NULL, 0, &q->c[i]);
    pop(r, old);
    if (st) return st;
  }
  q->n = n;
  return 0;
}

static const key poly_keys[] = {
    T_POS("T_ref", tpjb_poly, T_ref, REQ),
    {"coefficients", read_coefficients, 0, REQ, TPJB_QTY_NONE, 0, 0, NULL}};
static const section poly_section = SECTION(poly_keys, 0, NULL);

/* specific_heat, conductivity: a number or {T_ref, coefficients}. */
static int read_poly(rd *r, const item *it, const key *k, void *dst) {
  tpjb_poly *q = (tpjb_poly *)((char *)dst + k->off);
  if (it->v && fy_node_get_type(it->v) == FYNT_MAPPING && !is_alias(it->v))
    return read_section(r, it, &poly_section, q);
  key kv = *k;
  kv.off = 0;
  int st = get_number(r, it, &kv, NULL, 0, &q->c[0]);
  if (st) return st;
  q->n = 1;
  return 0;
}

static int lubricant_finish(rd *r, const item *map, void *dst,
                            const item *vals);

#define LUB(name, rd_, field, kind, lo, hi, fl, aux)                           \
  { name, rd_, offsetof(tpjb_lubricant_params, field), fl, kind, lo, hi, aux }
static const key lubricant_keys[] = {
    {"name", read_string, offsetof(tpjb_lubricant_params, name), 0,
     TPJB_QTY_NONE, 0, sizeof(((tpjb_lubricant_params *)0)->name), NULL},
    LUB("viscosity", read_variant, viscosity, TPJB_QTY_NONE, 0, 0, REQ,
        &visc_variant),
    LUB("barus", read_num, viscosity.barus, TPJB_QTY_INVERSE_PRESSURE, 0, INF,
        0, NULL),
    LUB("density", read_density, density, TPJB_QTY_DENSITY, 0, INF, 0, NULL),
    LUB("specific_heat", read_poly, specific_heat, TPJB_QTY_SPECIFIC_HEAT, 0,
        INF, LO_OPEN, NULL),
    LUB("conductivity", read_poly, conductivity, TPJB_QTY_CONDUCTIVITY, 0, INF,
        LO_OPEN, NULL)};
static const section lubricant_section =
    SECTION(lubricant_keys, 0, lubricant_finish);

static int lubricant_finish(rd *r, const item *map, void *dst,
                            const item *vals) {
  (void)map, (void)dst;
  const item *b = val_of(&lubricant_section, vals, "barus");
  const item *v = val_of(&lubricant_section, vals, "viscosity");
  if (b && v && map_pair(v->v, "barus")) {
    size_t old = push(r, "barus");
    int st = FAIL(r, b, "given twice (also as lubricant.viscosity.barus)");
    pop(r, old);
    return st;
  }
  return 0;
}

/* ---- operating ------------------------------------------------------------
 */

#define OPR(name, field, kind, lo, hi, fl)                                     \
  NUM(name, case_in, c.operating.field, kind, lo, hi, fl)
#define VEC(name, field, kind, lo, hi, fl)                                     \
  {                                                                            \
    name, read_vec2, offsetof(case_in, c.operating.field), fl, kind, lo, hi,   \
        NULL                                                                   \
  }

static const char *const rotation_names[] = {"ccw", "cw"};
static const int rotation_values[] = {1, -1};
static const enum_spec rotation_enum = {2, rotation_names, rotation_values,
                                        NULL, 0};

static const key supply_keys[] = {
    OPR("temperature", T_supply, TPJB_QTY_TEMPERATURE, 0, INF, LO_OPEN),
    OPR("pressure", p_supply, TPJB_QTY_PRESSURE, -101325, INF, 0),
    OPR("flow_per_pad", flow_per_pad, TPJB_QTY_FLOW, 0, INF, 0),
    OPR("temperature_speed", supply_speed_1, TPJB_QTY_SPEED, 0, INF, 0),
    OPR("temperature_2", T_supply_2, TPJB_QTY_TEMPERATURE, 0, INF, LO_OPEN),
    OPR("temperature_2_speed", supply_speed_2, TPJB_QTY_SPEED, 0, INF, 0),
    OPR("orifice_diameter", orifice_diameter, TPJB_QTY_LENGTH, 0, INF, 0),
    OPR("discharge_coefficient", discharge_coefficient, TPJB_QTY_NONE, 0, 1,
        LO_OPEN)};
static const section supply_section = SECTION(supply_keys, 0, NULL);

/* journal_temperature: a temperature or "adiabatic" (NAN). */
static int read_journal_temperature(rd *r, const item *it, const key *k,
                                    void *dst) {
  double *out = (double *)((char *)dst + k->off);
  if (it->v && fy_node_get_type(it->v) == FYNT_SCALAR && !is_alias(it->v)) {
    size_t len;
    const char *s = fy_node_get_scalar(it->v, &len);
    if (s && len == 9 && !memcmp(s, "adiabatic", 9)) {
      *out = NAN;
      return 0;
    }
  }
  return get_number(r, it, k, NULL, 0, out);
}

static int operating_finish(rd *r, const item *map, void *dst,
                            const item *vals);
static const key operating_keys[] = {
    OPR("speed", speed, TPJB_QTY_SPEED, 0, INF, REQ | LO_OPEN),
    VEC("load", load, TPJB_QTY_FORCE, -INF, INF, GROUP(1)),
    VEC("journal_position", position, TPJB_QTY_LENGTH, -INF, INF, GROUP(1)),
    VEC("misalignment", misalignment, TPJB_QTY_ANGLE, -0.1, 0.1, SI_DISPLAY),
    {"rotation", read_enum, offsetof(case_in, c.operating.direction), 0,
     TPJB_QTY_NONE, 0, 0, &rotation_enum},
    {"supply", read_map, 0, 0, TPJB_QTY_NONE, 0, 0, &supply_section},
    {"journal_temperature", read_journal_temperature,
     offsetof(case_in, c.operating.T_journal), LO_OPEN, TPJB_QTY_TEMPERATURE, 0,
     INF, NULL},
    /* with an adiabatic journal: its loss through the rotor (thd.md 1.4) */
    OPR("journal_heat_loss", journal_loss, TPJB_QTY_HEAT_TRANSFER, 0, 1e6, 0),
    OPR("ambient_temperature", T_ambient, TPJB_QTY_TEMPERATURE, 0, INF,
        LO_OPEN)};
static const section operating_section =
    SECTION(operating_keys, 1u << 1, operating_finish);

static int operating_finish(rd *r, const item *map, void *dst,
                            const item *vals) {
  (void)r, (void)map;
  case_in *ci = dst;
  ci->c.operating.given_position =
      val_of(&operating_section, vals, "journal_position") != NULL;
  return 0;
}

/* ---- model, mesh, solver ----------------------------------------------------
 */

static const char *const level_names[] = {"hd", "thd", "tehd"};
static const int level_values[] = {TPJB_LEVEL_HD, TPJB_LEVEL_THD,
                                   TPJB_LEVEL_TEHD};
static const enum_spec level_enum = {3, level_names, level_values, NULL, 7u};
static const char *const cavitation_names[] = {"reynolds", "jfo"};
static const int cavitation_values[] = {TPJB_CAVITATION_REYNOLDS,
                                        TPJB_CAVITATION_JFO};
static const enum_spec cavitation_enum = {2, cavitation_names,
                                          cavitation_values, NULL, 3u};
static const char *const energy_names[] = {"slices", "3d", "bulk"};
static const enum_spec energy_enum = {3, energy_names, NULL, NULL, 0};

#define MIX_TAG                                                                \
  { "form", read_tag, 0, 0, TPJB_QTY_NONE, 0, 0, NULL }
static const key mixing_plain_keys[] = {MIX_TAG};
static const key mixing_carry_keys[] = {
    MIX_TAG, NUM("carry_over", model_in, carry_over, TPJB_QTY_NONE, 0, 1, REQ)};
static const section mixing_plain = SECTION(mixing_plain_keys, 0, NULL);
static const section mixing_carry = SECTION(mixing_carry_keys, 0, NULL);
static const char *const mixing_names[] = {"supply_flow", "plant",
                                           "carry_over"};
static const section *const mixing_secs[] = {&mixing_plain, &mixing_plain,
                                             &mixing_carry};
static const variant_spec mixing_variant = {
    "form", -1, 3, mixing_names, NULL, mixing_secs, offsetof(model_in, mixing)};

static const key model_keys[] = {
    {"level", read_enum, offsetof(case_in, c.model.level), 0, TPJB_QTY_NONE, 0,
     0, &level_enum},
    {"cavitation", read_enum, offsetof(case_in, c.model.cavitation), 0,
     TPJB_QTY_NONE, 0, 0, &cavitation_enum},
    NUM("cavitation_pressure", case_in, c.model.p_cav, TPJB_QTY_PRESSURE,
        -101325, 0, 0),
    {"energy", read_enum, offsetof(case_in, m.energy), 0, TPJB_QTY_NONE, 0, 0,
     &energy_enum},
    {"mixing", read_variant, offsetof(case_in, m), 0, TPJB_QTY_NONE, 0, 0,
     &mixing_variant}};
static const section model_section = SECTION(model_keys, 0, NULL);

static const key mesh_keys[] = {
    INT("circumferential", case_in, c.mesh.nx, 4, 2000, 0),
    INT("axial", case_in, c.mesh.nz, 4, 2000, 0),
    INT("film", case_in, c.mesh.ny, 4, 2000, 0),
    {"z_symmetry", read_bool, offsetof(case_in, c.mesh.z_symmetry), 0,
     TPJB_QTY_NONE, 0, 0, NULL}};
static const section mesh_section = SECTION(mesh_keys, 0, NULL);

static const key solver_keys[] = {
    NUM("tol", case_in, c.solver.tol, TPJB_QTY_NONE, 0, 1, LO_OPEN | HI_OPEN),
    NUM("step_tol", case_in, c.solver.step_tol, TPJB_QTY_NONE, 0, 1,
        LO_OPEN | HI_OPEN),
    INT("max_iter", case_in, c.solver.max_iter, 1, 10000, 0),
    INT("max_backtrack", case_in, c.solver.max_backtrack, 0, 100, 0),
    {"sequencing", read_bool, offsetof(case_in, c.solver.sequencing), 0,
     TPJB_QTY_NONE, 0, 0, NULL},
    NUM("thd_tol", case_in, c.solver.thd_tol, TPJB_QTY_NONE, 0, 1,
        LO_OPEN | HI_OPEN),
    INT("thd_max_iter", case_in, c.solver.thd_max_iter, 1, 10000, 0),
    NUM("thd_relax", case_in, c.solver.thd_relax, TPJB_QTY_NONE, 0, 1,
        LO_OPEN)};
static const section solver_section = SECTION(solver_keys, 0, NULL);

/* ---- tehd (pad finite elements, growths) -----------------------------------
 */

#define MAT(name, field, kind, lo, hi, fl)                                     \
  NUM(name, tpjb_material, field, kind, lo, hi, fl)
static const key material_keys[] = {
    {"preset", read_tag, 0, 0, TPJB_QTY_NONE, 0, 0, NULL},
    MAT("E", E, TPJB_QTY_MODULUS, 0, INF, LO_OPEN),
    MAT("poisson", nu, TPJB_QTY_NONE, 0, 0.5, HI_OPEN),
    MAT("expansion", alpha, TPJB_QTY_INVERSE_TEMPERATURE, 0, 1e-3, HI_OPEN),
    MAT("conductivity", k, TPJB_QTY_CONDUCTIVITY, 0, INF, LO_OPEN),
    MAT("density", rho, TPJB_QTY_DENSITY, 0, INF, LO_OPEN),
    MAT("specific_heat", c, TPJB_QTY_SPECIFIC_HEAT, 0, INF, LO_OPEN)};
static const section material_section = SECTION(material_keys, 0, NULL);
static const char *const material_names[] = {"steel", "brass", "bronze",
                                             "babbitt"};

/* A material: a preset name, or a mapping of properties over a preset
 * (`preset:`, default steel). */
static int read_material(rd *r, const item *it, const key *k, void *dst) {
  tpjb_material *m = (tpjb_material *)((char *)dst + k->off);
  int idx = 0, st;
  if (it->v && fy_node_get_type(it->v) == FYNT_SCALAR) {
    if ((st = match_name(r, it, material_names, 4, &idx))) return st;
    tpjb_material_preset(material_names[idx], m);
    return 0;
  }
  if ((st = want_mapping(r, it, "a material name or a mapping of E, poisson, "
                                "expansion, conductivity, density, "
                                "specific_heat")))
    return st;
  struct fy_node_pair *p = map_pair(it->v, "preset");
  if (p) {
    item t = {fy_node_pair_value(p), fy_node_pair_key(p)};
    size_t old = push(r, "preset");
    st = match_name(r, &t, material_names, 4, &idx);
    pop(r, old);
    if (st) return st;
  }
  tpjb_material_preset(material_names[idx], m);
  return read_section(r, it, &material_section, m);
}

#define TEH(name, field, kind, lo, hi, fl)                                     \
  NUM(name, case_in, c.tehd.field, kind, lo, hi, fl)
static const key babbitt_keys[] = {
    TEH("thickness", babbitt_thickness, TPJB_QTY_LENGTH, 0, INF, 0),
    {"material", read_material, offsetof(case_in, c.tehd.babbitt), 0,
     TPJB_QTY_NONE, 0, 0, NULL}};
static const section babbitt_section = SECTION(babbitt_keys, 0, NULL);
static const key patch_keys[] = {
    TEH("angle", patch_angle, TPJB_QTY_ANGLE, 0, 1.0, 0),
    TEH("width", patch_width, TPJB_QTY_LENGTH, 0, INF, 0)};
static const section patch_section = SECTION(patch_keys, 0, NULL);
static const key journal_growth_keys[] = {
    {"thermal_growth", read_bool, offsetof(case_in, c.tehd.journal_thermal), 0,
     TPJB_QTY_NONE, 0, 0, NULL},
    {"centrifugal_growth", read_bool,
     offsetof(case_in, c.tehd.journal_centrifugal), 0, TPJB_QTY_NONE, 0, 0,
     NULL},
    {"material", read_material, offsetof(case_in, c.tehd.journal), 0,
     TPJB_QTY_NONE, 0, 0, NULL},
    TEH("reference_temperature", T_ref, TPJB_QTY_TEMPERATURE, 0, INF, LO_OPEN)};
static const section journal_growth_section =
    SECTION(journal_growth_keys, 0, NULL);
static const key housing_keys[] = {
    {"thermal_growth", read_bool, offsetof(case_in, c.tehd.housing_thermal), 0,
     TPJB_QTY_NONE, 0, 0, NULL},
    TEH("expansion", housing_alpha, TPJB_QTY_INVERSE_TEMPERATURE, 0, 1e-3,
        HI_OPEN)};
static const section housing_section = SECTION(housing_keys, 0, NULL);
static const char *const reduction_names[] = {"full", "modal"};
static const int reduction_values[] = {TPJB_SOLID_FULL, TPJB_SOLID_MODAL};
static const enum_spec reduction_enum = {2, reduction_names, reduction_values,
                                         NULL, 0};
static const char *const support_names[] = {"rigid", "contact"};
static const int support_values[] = {TPJB_SOLID_SUPPORT_RIGID,
                                     TPJB_SOLID_SUPPORT_CONTACT};
static const enum_spec support_enum = {2, support_names, support_values, NULL,
                                       0};
static const key tehd_keys[] = {
    {"pad_material", read_material, offsetof(case_in, c.tehd.pad), 0,
     TPJB_QTY_NONE, 0, 0, NULL},
    {"babbitt", read_map, 0, 0, TPJB_QTY_NONE, 0, 0, &babbitt_section},
    TEH("convection", h_conv, TPJB_QTY_HEAT_TRANSFER, 0, INF, 0),
    INT("radial_elements", case_in, c.tehd.radial, 1, 100, 0),
    {"reduction", read_enum, offsetof(case_in, c.tehd.reduction), 0,
     TPJB_QTY_NONE, 0, 0, &reduction_enum},
    INT("modes", case_in, c.tehd.modes, 6, 200, 0),
    {"pivot_patch", read_map, 0, 0, TPJB_QTY_NONE, 0, 0, &patch_section},
    TEH("sensor_depth", sensor_depth, TPJB_QTY_LENGTH, 0, INF, 0),
    TEH("tol", tol, TPJB_QTY_NONE, 0, 1, LO_OPEN | HI_OPEN),
    {"journal", read_map, 0, 0, TPJB_QTY_NONE, 0, 0, &journal_growth_section},
    {"housing", read_map, 0, 0, TPJB_QTY_NONE, 0, 0, &housing_section},
    TEH("film_coefficient", film_coefficient, TPJB_QTY_HEAT_TRANSFER, 0, INF,
        LO_OPEN | HI_OPEN),
    {"pivot_support", read_enum, offsetof(case_in, c.tehd.pivot_support), 0,
     TPJB_QTY_NONE, 0, 0, &support_enum}};
static const section tehd_section = SECTION(tehd_keys, 0, NULL);

/* ---- limits: the design limits of the warnings (warnings.h,
 * docs/user/input.md "Design limits") --------------------------------------- */

#define LIM(name, field, kind, lo, hi, fl)                                     \
  NUM(name, case_in, c.limits.field, kind, lo, hi, fl)
static const key limits_keys[] = {
    LIM("film_parameter", film_parameter_min, TPJB_QTY_NONE, 1, 1000, 0),
    LIM("max_pressure", p_max, TPJB_QTY_PRESSURE, 0, INF, LO_OPEN),
    LIM("max_temperature", T_max, TPJB_QTY_TEMPERATURE, 0, INF, LO_OPEN),
    LIM("decomposition_temperature", T_decomposition, TPJB_QTY_TEMPERATURE, 0,
        INF, LO_OPEN),
    LIM("max_specific_load", specific_load_max, TPJB_QTY_PRESSURE, 0, INF,
        LO_OPEN),
    LIM("min_length_ratio", LD_min, TPJB_QTY_NONE, 0, INF, 0),
    LIM("max_length_ratio", LD_max, TPJB_QTY_NONE, 0, INF, LO_OPEN),
    LIM("min_clearance_ratio", clearance_ratio_min, TPJB_QTY_NONE, 0, 1, 0),
    LIM("max_clearance_ratio", clearance_ratio_max, TPJB_QTY_NONE, 0, 1,
        LO_OPEN)};
static const section limits_section = SECTION(limits_keys, 0, NULL);

/* ---- output, sweep (docs/user/output.md, docs/user/sweep.md) ----------------
 */

static const char *const format_names[] = {"csv", "hdf5"};
static const enum_spec format_enum = {2, format_names, NULL, NULL, 0};
static const key output_keys[] = {
    {"format", read_enum, offsetof(case_in, o.format), 0, TPJB_QTY_NONE, 0, 0,
     &format_enum},
    {"plots", read_bool, offsetof(case_in, o.plots), 0, TPJB_QTY_NONE, 0, 0,
     NULL},
    {"vtk", read_bool, offsetof(case_in, o.vtk), 0, TPJB_QTY_NONE, 0, 0, NULL},
    {"report", read_bool, offsetof(case_in, o.report), 0, TPJB_QTY_NONE, 0, 0,
     NULL}};
static const section output_section = SECTION(output_keys, 0, NULL);

/* sweep: a mapping of key paths to value lists or ranges, read and checked
 * by the sweep planner (sweep.c); `tpjb run` of the case ignores it. */
static int read_sweep(rd *r, const item *it, const key *k, void *dst) {
  (void)k, (void)dst;
  return want_mapping(r, it,
                      "a mapping of key paths to lists or {from, to, count}");
}

static int too_large(tpjb_ctx *ctx, const char *file, long long size);
static long long file_size(FILE *f);

/* ---- rotor cases (issue 7) ------------------------------------------------- */
#include "rotor_schema.inc"

/* ---- the document -----------------------------------------------------------
 */

static int assemble(rd *r, const item *map, void *dst, const item *vals);

static const key top_keys[] = {
    {"name", read_string, offsetof(case_in, c.name), 0, TPJB_QTY_NONE, 0,
     sizeof(((tpjb_case *)0)->name), NULL},
    {"bearing", read_variant, 0, REQ, TPJB_QTY_NONE, 0, 0, &bearing_variant},
    {"lubricant", read_map, offsetof(case_in, c.lubricant), REQ, TPJB_QTY_NONE,
     0, 0, &lubricant_section},
    {"operating", read_map, 0, REQ, TPJB_QTY_NONE, 0, 0, &operating_section},
    {"model", read_map, 0, 0, TPJB_QTY_NONE, 0, 0, &model_section},
    {"mesh", read_map, 0, 0, TPJB_QTY_NONE, 0, 0, &mesh_section},
    {"solver", read_map, 0, 0, TPJB_QTY_NONE, 0, 0, &solver_section},
    {"tehd", read_map, 0, 0, TPJB_QTY_NONE, 0, 0, &tehd_section},
    {"output", read_map, 0, 0, TPJB_QTY_NONE, 0, 0, &output_section},
    {"limits", read_map, 0, 0, TPJB_QTY_NONE, 0, 0, &limits_section},
    {"sweep", read_sweep, 0, 0, TPJB_QTY_NONE, 0, 0, NULL}};
static const section top_section = SECTION(top_keys, 0, assemble);

/* ======================================================================
 * Assembly and the library check
 * ====================================================================== */

/* The deepest node of the document on a message's key path
 * ("bearing.pads[2].arc"); list indices select list entries and are
 * skipped on a pattern. A last key the deepest mapping lacks is looked up
 * in the mappings above it: "bearing.pads[1].pad_clearance" of a pattern
 * is bearing.pad_clearance, which the pads inherit. */
static void find_path(rd *r, const char *path, size_t n, item *out) {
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
      struct fy_node_pair *p = map_pair(node, name);
      for (int a = n_maps - 2; !p && a >= 0 && j == n; a--)
        p = map_pair(maps[a], name);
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
static int relocate(rd *r, int status) {
  char msg[800];
  snprintf(msg, sizeof msg, "%s", tpjb_ctx_message(r->ctx));
  if (status != TPJB_ERR_INPUT) return status;
  const char *colon = strstr(msg, ": ");
  size_t n = colon ? (size_t)(colon - msg) : 0;
  for (size_t i = 0; i < n; i++)
    if (isspace((unsigned char)msg[i])) n = 0;
  item it;
  find_path(r, msg, n, &it);
  return fail_at(r, &it, NULL, "%s", msg);
}

static double wrap_angle(double a) {
  double w = fmod(a, 2.0 * TPJB_PI);
  return w < 0.0 ? w + 2.0 * TPJB_PI : w;
}

static int assemble(rd *r, const item *map, void *dst, const item *vals) {
  (void)map, (void)vals;
  case_in *ci = dst;
  tpjb_case *c = &ci->c;
  bearing_in *b = &ci->b;
  tpjb_bearing_params *bp = &c->bearing;
  if (ci->rot && ci->rot != RO_NESTED && ci->rot->active &&
      ci->rot->no_bearing)
    return ro_finish(r, ci, map);
  int dir = c->operating.direction;
  int fixed = bp->type == TPJB_BEARING_FIXED;
  double m = !isnan(b->preload) ? b->preload
             : !isnan(b->Cb)    ? 1.0 - b->Cb / b->Cp
                                : 0.0;
  int st;
  if (b->geometry >= 0) {
    tpjb_pad_params_default(&bp->pads[0]);
    bp->pads[0].Cp = b->Cp;
    bp->pads[0].preload = m;
    tpjb_fixed_layout lay = {(tpjb_fixed_geometry)b->geometry,
                             b->lobes,
                             b->arc,
                             b->groove_arc,
                             b->centre,
                             m,
                             dir};
    if ((st = tpjb_bearing_layout_fixed(&lay, bp, r->ctx)) != 0)
      return relocate(r, st);
  } else if (!b->list) {
    const pad_in *p = &b->pattern;
    bp->pads[0] = p->pad;
    bp->pads[0].Cp = b->Cp;
    bp->pads[0].preload = m;
    double first = !isnan(p->first_pivot)
                       ? p->first_pivot
                       : p->first_lead + dir * p->offset * p->arc;
    st = tpjb_bearing_layout_tilting(p->count, p->arc, first, p->offset, dir,
                                     bp, r->ctx);
    if (st) return relocate(r, st);
  } else {
    for (int i = 0; i < b->n_list; i++) {
      const pad_in *p = &b->pads[i];
      tpjb_pad_params *q = &bp->pads[i];
      *q = p->pad;
      q->arc = p->arc;
      q->offset = p->offset;
      q->theta_lead = wrap_angle(
          !isnan(p->leading_edge) ? p->leading_edge
                                  : p->pivot_angle - dir * p->offset * p->arc);
      q->Cp = !isnan(p->Cp) ? p->Cp : b->Cp;
      if (!isnan(p->preload))
        q->preload = p->preload;
      else if (!isnan(p->Cb) || (isnan(b->preload) && !isnan(b->Cb))) {
        double Cb = !isnan(p->Cb) ? p->Cb : b->Cb;
        if (!(Cb <= q->Cp)) {
          char path[64];
          snprintf(path, sizeof path, "bearing.pads[%d].%s", i + 1,
                   !isnan(p->Cb) ? "bearing_clearance" : "pad_clearance");
          item it;
          find_path(r, path, strlen(path), &it);
          return fail_at(r, &it, path,
                         "the bearing clearance %g m is larger than the pad "
                         "clearance %g m (negative preload)",
                         Cb, q->Cp);
        }
        q->preload = 1.0 - Cb / q->Cp;
      } else {
        q->preload = m;
      }
      q->theta_preload =
          isnan(p->preload_angle) ? NAN : wrap_angle(p->preload_angle);
      q->tilt_free = 1;
    }
    bp->n_pads = b->n_list;
  }
  if (b->geometry < 0) bp->periodic = b->periodic; /* plain sets its own */
  if (fixed)
    for (int i = 0; i < bp->n_pads; i++) {
      bp->pads[i].tilt_free = 0;
      bp->pads[i].pitch_free = 0;
    }
  if (c->name[0] == '\0')
    snprintf(c->name, sizeof c->name, "%s", r->name_default);
  c->model.energy = (tpjb_energy_form)ci->m.energy;
  c->model.mixing = (tpjb_mixing_form)ci->m.mixing;
  c->model.carry_over = ci->m.carry_over;
  if ((st = tpjb_case_check(c, r->ctx)) != 0) return relocate(r, st);
  if (ci->rot) return ro_finish(r, ci, map);
  return 0;
}

/* ======================================================================
 * Overrides: --set key.path=value grafted into the document
 * ====================================================================== */

static size_t utf8_invalid(const char *text, size_t len);

/* Parse one segment "name" or "name[3]" of a key path. */
static int path_segment(const char *s, size_t n, char *name, size_t size,
                        int *index) {
  size_t j = 0;
  while (j < n && (isalnum((unsigned char)s[j]) || s[j] == '_'))
    j++;
  if (j == 0 || j >= size) return -1;
  memcpy(name, s, j);
  name[j] = '\0';
  *index = 0;
  if (j == n) return 0;
  if (s[j] != '[') return -1;
  char *end;
  long v = strtol(s + j + 1, &end, 10);
  if (end == s + j + 1 || *end != ']' || (size_t)(end - s) != n - 1 || v < 1 ||
      v > 1000)
    return -1;
  *index = (int)v;
  return 0;
}

static int set_fail(rd *r, const char *text, const char *path, const char *fmt,
                    ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
static int set_fail(rd *r, const char *text, const char *path, const char *fmt,
                    ...) {
  char msg[600];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  if (path && *path)
    return TPJB_ERROR(r->ctx, TPJB_ERR_INPUT, "--set %s: %s: %s", text, path,
                      msg);
  return TPJB_ERROR(r->ctx, TPJB_ERR_INPUT, "--set %s: %s", text, msg);
}

/* Count of collected errors of the document's diagnostic object and the
 * message of the last one. */
static int diag_errors(struct fy_document *fyd, char *last, size_t size) {
  struct fy_diag *d = fy_document_get_diag(fyd);
  int n = 0;
  if (!d) return 0;
  void *it = NULL;
  struct fy_diag_error *e;
  while ((e = fy_diag_errors_iterate(d, &it))) {
    n++;
    if (last) snprintf(last, size, "%s", e->msg ? e->msg : "error");
  }
  fy_diag_unref(d);
  return n;
}

/* Record node n and everything below it as made by override `text`. */
static int record(rd *r, struct fy_node *n, const char *text, int depth) {
  if (!n || depth > 64) return 0;
  if (r->n_orig == r->cap_orig) {
    int cap = r->cap_orig ? 2 * r->cap_orig : 32;
    origin *o = tpjb_malloc(r->ctx, (size_t)cap * sizeof *o);
    if (!o) return TPJB_ERR_NOMEM;
    if (r->n_orig) memcpy(o, r->orig, (size_t)r->n_orig * sizeof *o);
    tpjb_free(r->ctx, r->orig);
    r->orig = o;
    r->cap_orig = cap;
  }
  r->orig[r->n_orig++] = (origin){n, text};
  int st = 0;
  void *it = NULL;
  if (fy_node_get_type(n) == FYNT_MAPPING) {
    struct fy_node_pair *p;
    while (!st && (p = fy_node_mapping_iterate(n, &it))) {
      st = record(r, fy_node_pair_key(p), text, depth + 1);
      if (!st) st = record(r, fy_node_pair_value(p), text, depth + 1);
    }
  } else if (fy_node_get_type(n) == FYNT_SEQUENCE) {
    struct fy_node *x;
    while (!st && (x = fy_node_sequence_iterate(n, &it)))
      st = record(r, x, text, depth + 1);
  }
  return st;
}

/* Forget a subtree about to be freed (its addresses may be reused). */
static void forget(rd *r, struct fy_node *n, int depth) {
  if (!n || depth > 64) return;
  for (int i = 0; i < r->n_orig; i++)
    if (r->orig[i].node == n) r->orig[i].node = NULL;
  void *it = NULL;
  if (fy_node_get_type(n) == FYNT_MAPPING) {
    struct fy_node_pair *p;
    while ((p = fy_node_mapping_iterate(n, &it))) {
      forget(r, fy_node_pair_key(p), depth + 1);
      forget(r, fy_node_pair_value(p), depth + 1);
    }
  } else if (fy_node_get_type(n) == FYNT_SEQUENCE) {
    struct fy_node *x;
    while ((x = fy_node_sequence_iterate(n, &it)))
      forget(r, x, depth + 1);
  }
}

static int apply_set(rd *r, const char *text) {
  const char *eq = strchr(text, '=');
  if (!eq || eq == text)
    return set_fail(r, text, NULL,
                    "expected KEY=VALUE (e.g. operating.speed=\"30 Hz\")");
  size_t klen = (size_t)(eq - text);
  char path[200];
  if (klen >= sizeof path)
    return set_fail(r, text, NULL, "the key path is too long");
  memcpy(path, text, klen);
  path[klen] = '\0';
  const char *value = eq + 1;
  size_t vlen = strlen(value);

  if (utf8_invalid(text, strlen(text)) < strlen(text))
    return set_fail(r, "(KEY=VALUE)", NULL, "not valid UTF-8 text");
  if (strchr(text, '\t'))
    return set_fail(r, text, NULL, "tab character (use spaces)");
  /* The value as YAML (flow): "[0, -700]", "30 Hz", "{type: rigid}". */
  char diag_msg[300] = "";
  int before = diag_errors(r->fyd, NULL, 0);
  struct fy_node *vn =
      vlen ? fy_node_build_from_string(r->fyd, value, vlen) : NULL;
  if (!vn) {
    if (diag_errors(r->fyd, diag_msg, sizeof diag_msg) > before)
      return set_fail(r, text, path, "cannot read the value as YAML: %s",
                      diag_msg);
    return set_fail(r, text, path, "missing value after '='");
  }

  struct fy_node *node = fy_document_root(r->fyd);
  char done[200] = "";
  size_t i = 0;
  int st = 0;
  while (1) {
    size_t j = i;
    while (j < klen && path[j] != '.')
      j++;
    char name[64];
    int index;
    if (path_segment(path + i, j - i, name, sizeof name, &index) != 0) {
      st = set_fail(r, text, NULL,
                    "bad key path '%s' (names separated by dots, list "
                    "entries as name[N] from 1)",
                    path);
      goto out;
    }
    size_t dl = strlen(done);
    snprintf(done + dl, sizeof done - dl, "%s%s", dl ? "." : "", name);
    int last = j >= klen;
    if (fy_node_get_type(node) != FYNT_MAPPING) {
      st = set_fail(r, text, NULL,
                    "cannot set '%s': its parent is not a "
                    "mapping",
                    done);
      goto out;
    }
    struct fy_node_pair *p = map_pair(node, name);
    if (last && !index) {
      if (p) {
        forget(r, fy_node_pair_value(p), 0);
        if (fy_node_pair_set_value(p, vn) != 0) goto nomem;
        if (record(r, vn, text, 0)) goto nomem_owned;
      } else {
        struct fy_node *kn =
            fy_node_create_scalar_copy(r->fyd, name, strlen(name));
        if (!kn || fy_node_mapping_append(node, kn, vn) != 0) goto nomem;
        if (record(r, kn, text, 0) || record(r, vn, text, 0)) goto nomem_owned;
      }
      vn = NULL; /* owned by the document now */
      break;
    }
    if (!p) {
      if (index) {
        st = set_fail(r, text, done, "not in the case (cannot index it)");
        goto out;
      }
      /* a missing section: created, and reported as made by this --set */
      struct fy_node *kn =
          fy_node_create_scalar_copy(r->fyd, name, strlen(name));
      struct fy_node *mn = fy_node_create_mapping(r->fyd);
      if (!kn || !mn || fy_node_mapping_append(node, kn, mn) != 0) goto nomem;
      if (record(r, kn, text, 0) || record(r, mn, text, 0)) goto nomem;
      node = mn;
      i = j + 1;
      continue;
    }
    struct fy_node *next = fy_node_pair_value(p);
    if (index) {
      size_t dl2 = strlen(done);
      snprintf(done + dl2, sizeof done - dl2, "[%d]", index);
      if (!next || fy_node_get_type(next) != FYNT_SEQUENCE) {
        st = set_fail(r, text, done, "is %s, not a list", type_name(next));
        goto out;
      }
      struct fy_node *e = fy_node_sequence_get_by_index(next, index - 1);
      if (!e) {
        st = set_fail(r, text, done, "the list has %d entries",
                      fy_node_sequence_item_count(next));
        goto out;
      }
      if (last) {
        if (fy_node_sequence_insert_before(next, e, vn) != 0) goto nomem;
        struct fy_node *owned = vn;
        vn = NULL; /* owned by the document now */
        forget(r, e, 0);
        fy_node_free(fy_node_sequence_remove(next, e));
        if (record(r, owned, text, 0)) goto nomem_owned;
        break;
      }
      next = e;
    }
    if (!next || fy_node_get_type(next) != FYNT_MAPPING) {
      st = set_fail(r, text, done,
                    "is %s, not a mapping (cannot set '%s' "
                    "inside it)",
                    type_name(next), path + j + 1);
      goto out;
    }
    node = next;
    i = j + 1;
  }
out:
  if (vn) fy_node_free(vn);
  return st;
nomem:
  if (vn) fy_node_free(vn);
nomem_owned:
  return TPJB_ERROR(r->ctx, TPJB_ERR_NOMEM, "--set %s: out of memory", text);
}

/* ======================================================================
 * Entry points
 * ====================================================================== */

static void stem_of(const char *source, char *buf, size_t size) {
  const char *base = strrchr(source, '/');
  base = base ? base + 1 : source;
  size_t n = strlen(base);
  if (n > 5 && !strcmp(base + n - 5, ".yaml"))
    n -= 5;
  else if (n > 4 && !strcmp(base + n - 4, ".yml"))
    n -= 4;
  if (n >= size) n = size - 1;
  memcpy(buf, base, n);
  buf[n] = '\0';
}

/* Offset of the first byte that is not part of valid UTF-8 (no overlong
 * forms, no surrogates, at most U+10FFFF), or len. libfyaml 0.7.12 loops
 * forever on some invalid bytes (a directive line "%\x8c"), so the text is
 * checked before it is parsed. */
static size_t utf8_invalid(const char *text, size_t len) {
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

/* The first collected YAML error as "FILE:LINE:COL: message". */
static int syntax_error(rd *r, struct fy_diag *d) {
  void *it = NULL;
  struct fy_diag_error *e;
  while ((e = fy_diag_errors_iterate(d, &it)))
    if (e->type >= FYET_ERROR)
      return TPJB_ERROR(r->ctx, TPJB_ERR_INPUT, "%s:%d:%d: %s", r->file,
                        e->line > 0 ? e->line : 1,
                        e->column > 0 ? e->column : 1,
                        e->msg ? e->msg : "YAML syntax error");
  return TPJB_ERROR(r->ctx, TPJB_ERR_INPUT, "%s:1:1: YAML syntax error",
                    r->file);
}

/* "the case is too large": the file's size (-1: unknown, more than the
 * limit) and the limit. */
static int too_large(tpjb_ctx *ctx, const char *file, long long size) {
  if (size < 0)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s:1:1: the case is too large (more than %u bytes; "
                      "the limit is %u bytes = %u MiB)",
                      file, MAX_INPUT_BYTES, MAX_INPUT_BYTES,
                      MAX_INPUT_BYTES >> 20);
  return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                    "%s:1:1: the case is too large (%lld bytes = %.1f MiB; "
                    "the limit is %u bytes = %u MiB)",
                    file, size, (double)size / 1048576.0, MAX_INPUT_BYTES,
                    MAX_INPUT_BYTES >> 20);
}

/* Size of an open file: -1 when not a regular file. */
static long long file_size(FILE *f) {
  struct stat sb;
  if (fstat(fileno(f), &sb) != 0 || !S_ISREG(sb.st_mode)) return -1;
  return (long long)sb.st_size;
}

int tpjb_io_case_parse(const char *text, size_t len, const char *display_name,
                       const char *const *sets, int n_sets, tpjb_case *out,
                       tpjb_ctx *ctx) {
  return tpjb__io_case_parse_units(text, len, display_name, sets, n_sets, NULL,
                                   out, ctx);
}

int tpjb__io_case_parse_units(const char *text, size_t len,
                              const char *display_name, const char *const *sets,
                              int n_sets, tpjb_units *units, tpjb_case *out,
                              tpjb_ctx *ctx) {
  return tpjb__io_case_parse_output(text, len, display_name, sets, n_sets,
                                    units, out, NULL, ctx);
}

int tpjb__io_case_parse_output(const char *text, size_t len,
                               const char *display_name,
                               const char *const *sets, int n_sets,
                               tpjb_units *units, tpjb_case *out,
                               tpjb_io_output *oo, tpjb_ctx *ctx) {
  return tpjb__io_case_parse_rotor(text, len, display_name, sets, n_sets,
                                   units, out, oo, NULL, ctx);
}

int tpjb__io_case_parse_rotor(const char *text, size_t len,
                              const char *display_name,
                              const char *const *sets, int n_sets,
                              tpjb_units *units, tpjb_case *out,
                              tpjb_io_output *oo, struct rotor_in *rot,
                              tpjb_ctx *ctx) {
  if (!out || (!text && len) || n_sets < 0 || (n_sets && !sets))
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "case: invalid arguments");
  rd r;
  memset(&r, 0, sizeof r);
  r.ctx = ctx;
  r.units = units; /* borrowed when given */
  r.file = display_name ? display_name : "<input>";
  r.text = len ? text : "";
  r.len = len;
  stem_of(r.file, r.name_default, sizeof r.name_default);
  if (len > MAX_INPUT_BYTES)
    return too_large(ctx, r.file, (long long)len);
  /* Text checks before libfyaml sees it: valid UTF-8, no NUL and no tab
   * (libfyaml 0.7.12 loops on some invalid bytes and crashes on some tab
   * placements, e.g. "? a:<TAB>:"; YAML indents with spaces anyway). */
  size_t bad = len ? utf8_invalid(text, len) : 0;
  for (size_t i = 0; i < bad; i++)
    if (text[i] == '\0' || text[i] == '\t') bad = i;
  if (bad < len) {
    int line = 1, col = 1;
    for (size_t i = 0; i < bad; i++) {
      if (text[i] == '\n')
        line++, col = 1;
      else if (((unsigned char)text[i] & 0xc0) != 0x80)
        col++;
    }
    unsigned char ch = (unsigned char)text[bad];
    if (ch == '\t')
      return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                        "%s:%d:%d: tab character (indent and separate with "
                        "spaces)",
                        r.file, line, col);
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s:%d:%d: byte 0x%02x is not %s (a case is UTF-8 text)",
                      r.file, line, col, ch,
                      ch ? "valid UTF-8" : "allowed in text");
  }

  struct fy_diag_cfg dc;
  fy_diag_cfg_default(&dc);
  dc.fp = NULL;
  dc.output_fn = NULL;
  dc.colorize = false;
  struct fy_diag *diag = fy_diag_create(&dc);
  if (!diag) return TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "case: out of memory");
  fy_diag_set_collect_errors(diag, true);
  struct fy_parse_cfg pc;
  memset(&pc, 0, sizeof pc);
  pc.flags = FYPCF_QUIET;
  pc.diag = diag;
  struct fy_parser *fyp = fy_parser_create(&pc);
  struct fy_document *extra = NULL;
  case_in *ci = NULL;
  int st = 0;
  if (!fyp || fy_parser_set_string(fyp, len ? text : "", len) != 0) {
    st = TPJB_ERROR(ctx, TPJB_ERR_NOMEM, "case: out of memory");
    goto done;
  }
  r.fyd = fy_parse_load_document(fyp);
  if (fy_diag_got_error(diag)) {
    st = syntax_error(&r, diag);
    goto done;
  }
  struct fy_node *root = r.fyd ? fy_document_root(r.fyd) : NULL;
  if (!root) {
    st = TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                    "%s:1:1: the case is empty (expected a mapping with the "
                    "sections bearing, lubricant, operating, ...)",
                    r.file);
    goto done;
  }
  extra = fy_parse_load_document(fyp);
  if (fy_diag_got_error(diag)) {
    st = syntax_error(&r, diag);
    goto done;
  }
  if (extra) {
    int line = 1, col = 1;
    struct fy_document_state *ds = fy_document_get_document_state(extra);
    const struct fy_mark *mk = ds ? fy_document_state_start_mark(ds) : NULL;
    if (mk) line = mk->line + 1, col = mk->column + 1;
    st = TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                    "%s:%d:%d: a second YAML document (a case is one "
                    "document; remove the '---')",
                    r.file, line, col);
    goto done;
  }
  item top = {root, NULL};
  if (is_alias(root) || fy_node_get_type(root) != FYNT_MAPPING) {
    st = fail_at(&r, &top, NULL,
                 "expected a mapping with the sections bearing, lubricant, "
                 "operating, ..., got %s",
                 type_name(root));
    goto done;
  }
  ci = tpjb_calloc(ctx, 1, sizeof *ci);
  if (!ci) {
    st = TPJB_ERR_NOMEM;
    goto done;
  }
  for (int i = 0; i < n_sets; i++) {
    if (!sets[i]) continue;
    if ((st = apply_set(&r, sets[i])) != 0) goto done;
  }
  tpjb_case_default(&ci->c);
  /* The reader's defaults of the optional lubricant keys (documented in
   * docs/user/input.md), independent of the library's default oil. */
  tpjb_lubricant_params *lp = &ci->c.lubricant;
  lp->name[0] = '\0';
  lp->viscosity.barus = 0.0;
  lp->viscosity.log_base = 10.0; /* ASTM D341 */
  lp->viscosity.offset = 0.7;
  lp->viscosity.temperature_scale = 1.0;
  lp->viscosity.p_ref = 0.0;
  lp->viscosity.b_p1 = 0.0;
  lp->viscosity.b_t2 = 0.0;
  pad_in_init(&ci->b.pattern);
  ci->b.Cp = ci->b.Cb = ci->b.preload = NAN;
  ci->b.geometry = -1;
  ci->b.lobes = 0;
  ci->b.groove_arc = 0.0;
  ci->b.arc = NAN;
  ci->b.centre = NAN;
  ci->m.energy = 0;
  ci->m.mixing = 0;
  ci->m.carry_over = NAN;
  r.ci = ci;
  ci->rot = rot;
  st = ro_read_top(&r, &top, ci);
  if (st == 0) {
    *out = ci->c;
    if (oo) *oo = ci->o;
    tpjb_ctx_clear(ctx);
  }
done:
  if (!units) tpjb_units_destroy(&r.units);
  if (ci) tpjb_free(ctx, ci);
  if (r.orig) tpjb_free(ctx, r.orig);
  if (extra) fy_parse_document_destroy(fyp, extra);
  if (r.fyd) fy_parse_document_destroy(fyp, r.fyd);
  if (fyp) fy_parser_destroy(fyp);
  fy_diag_destroy(diag);
  return st;
}

int tpjb_io_case_read(const char *source, const char *const *sets, int n_sets,
                      tpjb_case *out, tpjb_ctx *ctx) {
  if (!source || !out)
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT, "case: no source given");
  FILE *f = fopen(source, "rb");
  if (!f) {
    int err = errno;
    const char *text = tpjb_io_builtin_text(source);
    if (text)
      return tpjb_io_case_parse(text, tpjb__builtin_length(source), source,
                                sets, n_sets, out, ctx);
    char names[600];
    size_t j = 0;
    names[0] = '\0';
    for (int i = 0; i < tpjb_io_builtin_count() && j < sizeof names; i++)
      j += (size_t)snprintf(names + j, sizeof names - j, "%s%s", i ? ", " : "",
                            tpjb_io_builtin_name(i));
    return TPJB_ERROR(ctx, TPJB_ERR_INPUT,
                      "%s: cannot open: %s (and no built-in case has this "
                      "name: %s)",
                      source, strerror(err), names);
  }
  char *buf = NULL;
  size_t len = 0, cap = 0;
  int st = 0;
  for (;;) {
    if (len == cap) {
      if (cap > MAX_INPUT_BYTES) break;
      size_t ncap = cap ? 2 * cap : 8192;
      char *nb = tpjb_malloc(ctx, ncap + 1);
      if (!nb) {
        st = TPJB_ERR_NOMEM;
        break;
      }
      if (len) memcpy(nb, buf, len);
      tpjb_free(ctx, buf);
      buf = nb;
      cap = ncap;
    }
    size_t got = fread(buf + len, 1, cap - len, f);
    len += got;
    if (got == 0) break;
  }
  if (!st && ferror(f))
    st = TPJB_ERROR(ctx, TPJB_ERR_INPUT, "%s: cannot read: %s", source,
                    strerror(errno));
  if (!st && len > MAX_INPUT_BYTES) {
    long long size = file_size(f);
    st = too_large(ctx, source, size >= (long long)len ? size : -1);
  }
  fclose(f);
  if (!st) st = tpjb_io_case_parse(buf, len, source, sets, n_sets, out, ctx);
  tpjb_free(ctx, buf);
  return st;
}
