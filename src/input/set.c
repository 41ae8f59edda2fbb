/* tpjb input: --set key.path=value overrides, grafted into the document
 * before it is read; the nodes they made are reported as
 * "--set KEY=VALUE" (docs/user/cli.md "Overrides"). */
#define _POSIX_C_SOURCE 200809L
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "schema.h"

/* ======================================================================
 * Overrides: --set key.path=value grafted into the document
 * ====================================================================== */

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

int tpjb__apply_set(rd *r, const char *text) {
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

  if (tpjb__utf8_invalid(text, strlen(text)) < strlen(text))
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
    struct fy_node_pair *p = tpjb__map_pair(node, name);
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
        st =
            set_fail(r, text, done, "is %s, not a list", tpjb__type_name(next));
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
                    tpjb__type_name(next), path + j + 1);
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
