/* _tpjb: the CPython extension under the tpjb package (python/tpjb/).
 * Thin: each call hands a case to the library's one-call documents
 * (tpjb_analysis_run_document, _coeffs_document, _rotor_document) and returns
 * (status, JSON text or None, message); the package parses the JSON and
 * raises. The GIL is released while the library computes. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <stdlib.h>
#include <string.h>

#include "tpjb/io.h"
#include "tpjb/analysis.h"
#include "tpjb/tpjb.h"

/* The case arguments (source, text, sets) of every call. */
typedef struct {
  tpjb_analysis_in in;
  PyObject *sets_fast;
  const char **sets;
} case_args;

static void case_args_free(case_args *a) {
  free(a->sets);
  Py_XDECREF(a->sets_fast);
}

static int case_args_read(case_args *a, PyObject *source, PyObject *text, PyObject *sets) {
  memset(a, 0, sizeof *a);
  if (source != Py_None && !(a->in.source = PyUnicode_AsUTF8(source))) return -1;
  if (text != Py_None && !(a->in.text = PyUnicode_AsUTF8(text))) return -1;
  if (!(a->sets_fast = PySequence_Fast(sets, "sets must be a sequence of 'key=value' strings")))
    return -1;
  Py_ssize_t n = PySequence_Fast_GET_SIZE(a->sets_fast);
  a->sets = calloc((size_t)n + 1, sizeof *a->sets);
  if (!a->sets) {
    PyErr_NoMemory();
    return -1;
  }
  for (Py_ssize_t i = 0; i < n; i++) {
    PyObject *s = PySequence_Fast_GET_ITEM(a->sets_fast, i);
    if (!(a->sets[i] = PyUnicode_AsUTF8(s))) return -1;
  }
  a->in.sets = a->sets;
  a->in.n_sets = (int)n;
  return 0;
}

/* (status, json text or None, message) */
static PyObject *answer(int st, char *json, tpjb_ctx *ctx) {
  PyObject *r = Py_BuildValue("(izs)", st, json, st == 0 ? "" : tpjb_ctx_message(ctx));
  free(json);
  tpjb_ctx_destroy(&ctx);
  return r;
}

/* One document of the library, computed with the GIL released: the call
 * shared by run, rotor and coefficients (arg: the call's own request). */
typedef int (*document_fn)(const tpjb_analysis_in *in, const void *arg, char **json,
                           tpjb_ctx *ctx);

static PyObject *document(const case_args *a, document_fn fn, const void *arg) {
  tpjb_ctx *ctx = NULL;
  char *json = NULL;
  int st;
  if (tpjb_ctx_create(NULL, &ctx)) return PyErr_NoMemory();
  Py_BEGIN_ALLOW_THREADS
  st = fn(&a->in, arg, &json, ctx);
  Py_END_ALLOW_THREADS
  return answer(st, json, ctx);
}

static int run_fn(const tpjb_analysis_in *in, const void *dir, char **json, tpjb_ctx *ctx) {
  return tpjb_analysis_run_document(in, (const char *)dir, json, ctx);
}

static int rotor_fn(const tpjb_analysis_in *in, const void *unused, char **json,
                    tpjb_ctx *ctx) {
  (void)unused;
  return tpjb_analysis_rotor_document(in, json, ctx);
}

static int coeffs_fn(const tpjb_analysis_in *in, const void *rq, char **json,
                     tpjb_ctx *ctx) {
  return tpjb_analysis_coeffs_document(in, (const tpjb_analysis_coeffs_request *)rq, json, ctx);
}

static PyObject *py_run(PyObject *self, PyObject *args) {
  PyObject *source, *text, *sets;
  const char *dir = NULL;
  if (!PyArg_ParseTuple(args, "OOO|z", &source, &text, &sets, &dir)) return NULL;
  case_args a;
  PyObject *out = case_args_read(&a, source, text, sets) < 0 ? NULL : document(&a, run_fn, dir);
  case_args_free(&a);
  return out;
}

static PyObject *py_rotor(PyObject *self, PyObject *args) {
  PyObject *source, *text, *sets;
  if (!PyArg_ParseTuple(args, "OOO", &source, &text, &sets)) return NULL;
  case_args a;
  PyObject *out = case_args_read(&a, source, text, sets) < 0 ? NULL : document(&a, rotor_fn, NULL);
  case_args_free(&a);
  return out;
}

/* A sequence of floats (and optionally of 0/1 flags) as C arrays. */
static int doubles(PyObject *seq, double **v, Py_ssize_t *n) {
  PyObject *f = PySequence_Fast(seq, "expected a sequence of numbers");
  if (!f) return -1;
  *n = PySequence_Fast_GET_SIZE(f);
  *v = calloc((size_t)*n + 1, sizeof **v);
  if (!*v) {
    Py_DECREF(f);
    PyErr_NoMemory();
    return -1;
  }
  for (Py_ssize_t i = 0; i < *n; i++) {
    (*v)[i] = PyFloat_AsDouble(PySequence_Fast_GET_ITEM(f, i));
    if (PyErr_Occurred()) {
      Py_DECREF(f);
      return -1;
    }
  }
  Py_DECREF(f);
  return 0;
}

static PyObject *py_coeffs(PyObject *self, PyObject *args) {
  PyObject *source, *text, *sets, *freq, *ratio, *speeds;
  int massless = 0;
  if (!PyArg_ParseTuple(args, "OOOOOOp", &source, &text, &sets, &freq, &ratio, &speeds,
                        &massless))
    return NULL;
  double *f = NULL, *r = NULL, *s = NULL;
  int *ri = NULL;
  Py_ssize_t nf = 0, nr = 0, ns = 0;
  case_args a;
  memset(&a, 0, sizeof a);
  PyObject *out = NULL;
  if (doubles(freq, &f, &nf) < 0 || doubles(ratio, &r, &nr) < 0 || doubles(speeds, &s, &ns) < 0)
    goto done;
  if (nr != nf || nf < 1 || nf > 100000 || ns > 100000) {
    PyErr_SetString(PyExc_ValueError, "freq: one or more whirl frequencies");
    goto done;
  }
  if (!(ri = calloc((size_t)nf, sizeof *ri))) {
    PyErr_NoMemory();
    goto done;
  }
  for (Py_ssize_t i = 0; i < nf; i++) ri[i] = r[i] != 0.0;
  if (case_args_read(&a, source, text, sets) < 0) goto done;
  tpjb_analysis_coeffs_request rq = {f, ri, (int)nf, s, (int)ns, massless};
  out = document(&a, coeffs_fn, &rq);
done:
  case_args_free(&a);
  free(f);
  free(r);
  free(s);
  free(ri);
  return out;
}

static PyObject *py_cases(PyObject *self, PyObject *noargs) {
  int n = tpjb_io_builtin_count();
  PyObject *list = PyList_New(n);
  if (!list) return NULL;
  for (int i = 0; i < n; i++) {
    PyObject *t = Py_BuildValue("(ss)", tpjb_io_builtin_name(i), tpjb_io_builtin_description(i));
    if (!t) {
      Py_DECREF(list);
      return NULL;
    }
    PyList_SET_ITEM(list, i, t);
  }
  return list;
}

/* A speed with its unit ("3000 rpm", "50 Hz") in rad/s, as tpjb reads it. */
static PyObject *py_speed(PyObject *self, PyObject *args) {
  const char *text;
  if (!PyArg_ParseTuple(args, "s", &text)) return NULL;
  tpjb_ctx *ctx = NULL;
  tpjb_units *u = NULL;
  double v = 0.0;
  if (tpjb_ctx_create(NULL, &ctx)) return PyErr_NoMemory();
  int st = tpjb_units_create(ctx, &u);
  if (st >= 0) st = tpjb_units_convert(u, text, TPJB_QTY_SPEED, &v, ctx);
  PyObject *r = st < 0 ? Py_BuildValue("(is)", st, tpjb_ctx_message(ctx))
                       : Py_BuildValue("(id)", st, v);
  tpjb_units_destroy(&u);
  tpjb_ctx_destroy(&ctx);
  return r;
}

static PyObject *py_version(PyObject *self, PyObject *noargs) {
  return PyUnicode_FromString(tpjb_version());
}

static PyMethodDef methods[] = {
    {"run", py_run, METH_VARARGS, "run(source, text, sets[, dir]) -> (status, json, message); dir: also the results folder"},
    {"coeffs", py_coeffs, METH_VARARGS,
     "coeffs(source, text, sets, freq, ratio, speeds, massless) -> (status, json, message)"},
    {"rotor", py_rotor, METH_VARARGS, "rotor(source, text, sets) -> (status, json, message)"},
    {"cases", py_cases, METH_NOARGS, "cases() -> [(name, description)]"},
    {"speed", py_speed, METH_VARARGS, "speed(text) -> (status, rad/s or message)"},
    {"version", py_version, METH_NOARGS, "the library's version"},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_tpjb",
                                    "tpjb library calls (use the tpjb package)", -1,
                                    methods, NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__tpjb(void);
PyMODINIT_FUNC PyInit__tpjb(void) { return PyModule_Create(&module); }
