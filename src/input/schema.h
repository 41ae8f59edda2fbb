/* tpjb input: the schema engine shared by the reader's files (not public).
 *
 * YAML text -> libfyaml document -> --set overrides grafted into the
 * document (set.c) -> table-driven conversion into a tpjb_case (yaml.c,
 * the schema_*.c tables) -> tpjb_case_check (schema_case.c).
 *
 * Every section is a table of keys (name, reader, destination offset,
 * quantity kind, range) declared next to the checks of that section in
 * its schema_<section>.c; a section may be a variant chosen by one of its
 * keys (viscosity `model`, pivot `type`, bearing `type`, ...), each
 * variant with its own table, so an unknown key lists what the variant
 * accepts. Every error is
 *     FILE:LINE:COL: key.path: message
 * with the line and column (1-based) of the offending node; for a missing
 * key, the mapping that should hold it; for a value that came from an
 * override, "--set KEY=VALUE: key.path: message". List entries are
 * numbered from 1 in key paths: bearing.pads[2].arc, operating.load[2].
 * A library message "key.path: text" (a law's own check, tpjb_case_check)
 * is located the same way by tpjb__relocate. */
#ifndef TPJB_INPUT_SCHEMA_H
#define TPJB_INPUT_SCHEMA_H

#include <math.h>
#include <stddef.h>
#include <stdio.h>

#include <jansson.h>
#include <libfyaml.h>

#include "input_impl.h"
#include "tpjb/io_transient.h"

#define MAX_INPUT_BYTES (4u << 20) /* a case is a few kB */
#define MAX_KEYS 24                /* keys in one section table */
#define MAX_TEXT 256               /* a scalar value */
#define DEG_PER_RAD (180.0 / TPJB_PI)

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
  struct rotor_in
      *rot; /* rotor: section (schema_rotor.c, rotor_in.h, issue 7) */
  tpjb_io_transient tr; /* transient: section (schema_transient.c) */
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

typedef struct rd {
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
  /* Read a bearing case of a rotor case (rotor.bearings[i].case) with the
   * reader reading this document (case_read.c sets it; the rotor's files
   * call back through it, not into the reader's file). */
  int (*read_case)(struct rd *r, const char *text, size_t len, const char *name,
                   const char *const *sets, int n_sets, tpjb_case *out);
} rd;

/* ======================================================================
 * Locations and messages (yaml.c)
 * ====================================================================== */

/* Record "LOCATION: PATH: message" (or "LOCATION: message" without a
 * path) as TPJB_ERR_INPUT. */
int tpjb__fail_at(rd *r, const item *it, const char *path, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
/* Shorthand: at the current path. */
#define FAIL(r, it, ...) tpjb__fail_at((r), (it), (r)->path, __VA_ARGS__)
/* The key path of messages: push a name or a list index ([i], from 1);
 * pop back to the returned length. */
size_t tpjb__push(rd *r, const char *name);
size_t tpjb__push_index(rd *r, int i);
void tpjb__pop(rd *r, size_t old);
/* The deepest node of the document on a message's key path
 * ("bearing.pads[2].arc"); a last key the deepest mapping lacks is looked
 * up in the mappings above it (what a pattern's pads inherit). */
void tpjb__find_path(rd *r, const char *path, size_t n, item *out);
/* A library message "key.path: text" (status TPJB_ERR_INPUT) located at
 * the node of key.path; other statuses pass through. */
int tpjb__relocate(rd *r, int status);
/* Offset of the first byte that is not valid UTF-8, or len. */
size_t tpjb__utf8_invalid(const char *text, size_t len);

/* ---- node access (yaml.c) ------------------------------------------------ */

int tpjb__is_alias(struct fy_node *n);
const char *tpjb__type_name(struct fy_node *n); /* "a mapping", ... */
int tpjb__check_alias(rd *r, const item *it);
/* The scalar text of a value (what: the expected value, for messages). */
int tpjb__get_text(rd *r, const item *it, const char *what, char *buf,
                   size_t size);
int tpjb__want_mapping(rd *r, const item *it, const char *what);
int tpjb__want_sequence(rd *r, const item *it, const char *what);
struct fy_node_pair *tpjb__map_pair(struct fy_node *map, const char *name);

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

/* ---- the readers of key values (yaml.c) -----------------------------------
 */

/* Convert the value to SI with the key's kind (or explicit SI unit) and
 * range-check it; *si receives the SI value. */
int tpjb__get_number(rd *r, const item *it, const key *k, const char *si_unit,
                     int integer, double *si);
/* Index of the value in names, or an error listing them. */
int tpjb__match_name(rd *r, const item *it, const char *const *names, int n,
                     int *idx);
int tpjb__read_num(rd *r, const item *it, const key *k, void *dst);
int tpjb__read_num_si(rd *r, const item *it, const key *k, void *dst);
int tpjb__read_int(rd *r, const item *it, const key *k, void *dst);
int tpjb__read_vec2(rd *r, const item *it, const key *k, void *dst);
int tpjb__read_string(rd *r, const item *it, const key *k, void *dst);
int tpjb__read_enum(rd *r, const item *it, const key *k, void *dst);
int tpjb__read_bool(rd *r, const item *it, const key *k, void *dst);
int tpjb__read_tag(rd *r, const item *it, const key *k, void *dst);
int tpjb__read_map(rd *r, const item *it, const key *k, void *dst);
int tpjb__read_variant(rd *r, const item *it, const key *k, void *dst);
/* A mapping read through a section table: unknown, duplicate, missing and
 * alternative keys, then each key's reader, then the section's finish. */
int tpjb__read_section(rd *r, const item *it, const section *sec, void *dst);
/* Value item of key `name` in a section's vals (NULL when absent). */
const item *tpjb__val_of(const section *sec, const item *vals,
                         const char *name);

/* ======================================================================
 * The schema (docs/user/input.md lists it for users)
 * ====================================================================== */

#define INF INFINITY
#define NUM(name, T, field, kind, lo, hi, fl)                                  \
  { name, tpjb__read_num, offsetof(T, field), fl, kind, lo, hi, NULL }
#define INT(name, T, field, lo, hi, fl)                                        \
  { name, tpjb__read_int, offsetof(T, field), fl, TPJB_QTY_NONE, lo, hi, NULL }

/* ======================================================================
 * The sections (one schema_<section>.c each; docs/user/input.md)
 * ====================================================================== */

extern const variant_spec tpjb__bearing_variant; /* schema_bearing.c */
void tpjb__pad_in_init(pad_in *p);
extern const section tpjb__lubricant_section; /* schema_lubricant.c */
/* transient.thermal: true/false or its mapping (schema_transient_thermal.c) */
int tpjb__read_transient_thermal(rd *r, const item *it, const key *k, void *dst);
/* transient.thermal.rotating_journal (schema_transient_morton.c) */
int tpjb__read_transient_rotating(rd *r, const item *it, const key *k, void *dst);
/* schema_transient_morton_film.c: film_capacity (1 true, -1 false) and the
 * section's check of film_substeps and window_revolutions with it */
int tpjb__read_rotating_film_capacity(rd *r, const item *it, const key *k, void *dst);
int tpjb__rotating_film_check(rd *r, const section *s, const item *map,
                              const tpjb_io_transient_rotating *ro, const item *vals);
/* transient.thermal.sump (schema_transient_sump.c) */
int tpjb__read_transient_sump(rd *r, const item *it, const key *k, void *dst);
/* lubricant_preset.c: the lubricant key (a preset's keys added where not
 * given, then the section) and lubricant.preset. */
int tpjb__read_lubricant(rd *r, const item *it, const key *k, void *dst);
int tpjb__read_preset(rd *r, const item *it, const key *k, void *dst);

/* A viscosity law as the reader knows it: one visc_<law>.c per value of
 * TPJB_VISCOSITY_LIST, one line in schema_lubricant.c's registry.
 *   keys: the law's section: its keys (names, quantity kinds, required and
 *         alternative keys) and a finish that ends with tpjb__visc_check;
 *   json: its parameters in case.json's lubricant.viscosity (after
 *         "model", before "barus_1_Pa"; SI, the unit in the key).
 * The law's value rules are not in its keys' ranges: they are the law's
 * own check (src/lubricant/viscosity.c), one message per rule. */
typedef struct {
  const section *keys;
  void (*json)(const tpjb_viscosity_params *v, json_t *out);
} tpjb__visc_law;
extern const tpjb__visc_law tpjb__visc_constant;    /* visc_constant.c */
extern const tpjb__visc_law tpjb__visc_walther;     /* visc_walther.c */
extern const tpjb__visc_law tpjb__visc_exponential; /* visc_exponential.c */
extern const tpjb__visc_law tpjb__visc_polynomial;  /* visc_polynomial.c */
/* The law's rules (tpjb_viscosity_check) on the keys read, the message
 * located at the key it names. */
static inline int tpjb__visc_check(rd *r, const tpjb_viscosity_params *v) {
  return tpjb__relocate(r, tpjb_viscosity_check(v, r->ctx));
}
/* A key of a law, with no range of its own (the law checks the value). */
#define VIS(name, field, kind, fl)                                             \
  NUM(name, tpjb_viscosity_params, field, kind, -INF, INF, fl)
#define VIS_TAG                                                                \
  { "model", tpjb__read_tag, 0, 0, TPJB_QTY_NONE, 0, 0, NULL }
#define VIS_BARUS                                                              \
  NUM("barus", tpjb_viscosity_params, barus, TPJB_QTY_INVERSE_PRESSURE, 0,     \
      INF, 0)
extern const section tpjb__operating_section; /* schema_operating.c */
/* schema_supply.c: operating.supply.plant; the THD mixing default */
extern const section tpjb__supply_plant_section;
void tpjb__supply_defaults(rd *r, case_in *ci);
extern const enum_spec tpjb__rotation_enum;
extern const enum_spec tpjb__film_model_enum; /* schema_transient_film.c */
extern const enum_spec tpjb__pad_elasticity_enum; /* schema_transient_pads.c */
/* transient.pad_elasticity quasi_static against the bearing case's model
 * (schema_transient_pads.c, transient.md T18) */
int tpjb__transient_pads_check(rd *r, const section *s, const item *vals,
                               const tpjb_io_transient *t);
extern const section tpjb__model_section; /* schema_model.c */
extern const section tpjb__mesh_section;
extern const section tpjb__solver_section;
extern const section tpjb__limits_section;
extern const section tpjb__output_section;
int tpjb__read_sweep(rd *r, const item *it, const key *k, void *dst);
int tpjb__read_turbulence(rd *r, const item *it, const key *k, void *dst); /* schema_turbulence.c */
int tpjb__read_feed(rd *r, const item *it, const key *k, void *dst); /* schema_feed.c */
int tpjb__read_envelope(rd *r, const item *it, const key *k, void *dst); /* schema_envelope.c */
extern const section tpjb__tehd_section; /* schema_tehd.c */
extern const section tpjb__top_section;  /* schema_case.c: the document */
extern const section tpjb__transient_section; /* schema_transient.c */

/* --set KEY=VALUE grafted into the document (set.c). */
int tpjb__apply_set(rd *r, const char *text);

/* source.c: "the case is too large" (size -1: unknown) and the size of
 * an open regular file (-1 otherwise); the rotor's bearing cases use them. */
int tpjb__too_large(tpjb_ctx *ctx, const char *file, long long size);
long long tpjb__file_size(FILE *f);
/* A case file's text (malloc'd through ctx, NUL-terminated): 0; 1 when
 * there is no such file (not an error code); TPJB_ERR_NOMEM; or the case
 * is too large (TPJB_ERR_INPUT). */
int tpjb__read_case_text(tpjb_ctx *ctx, const char *path, char **buf,
                         size_t *len);

/* Rotor cases (schema_rotor.c: the rotor: and analysis: sections;
 * rotor_case.c: the rotor case assembled, its bearing cases read). */
extern const int tpjb__rotor_nested_tag;
/* A bearing case read for a rotor: no rotor section of its own. */
#define RO_NESTED ((struct rotor_in *)(void *)&tpjb__rotor_nested_tag)
int tpjb__ro_finish(rd *r, case_in *ci, const item *top);
/* schema_transient_thermal_rotor.c: transient.thermal on a rotor case */
int tpjb__ro_thermal_check(rd *r, const tpjb_rotor_params *p);
int tpjb__ro_read_top(rd *r, const item *top, case_in *ci);

#endif
