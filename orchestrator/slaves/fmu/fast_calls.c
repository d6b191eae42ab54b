/* The hot path of an FMU slave bound to scalar Float64 variables, as a CPython extension.
 *
 * orchestrator/slaves/fmu/fmi2.py calls fmi2SetReal, fmi2GetReal and fmi2DoStep (or their FMI 3.0
 * counterparts) once per communication step each. Through ctypes every call converts its
 * arguments and prepares a libffi call (0.3-0.5 us), and the outputs become a list through a
 * memoryview; here one C method does the whole call with the slave's own value-reference arrays and
 * buffers (the ones ctypes and the native loop use), so a step costs a few tens of nanoseconds
 * besides the FMU's own work. orchestrator/slaves/fmu/fast_calls.py builds it into the per-user
 * cache; without a compiler or Python's headers the slave keeps its ctypes path.
 *
 * The behaviour is the ctypes path's: the same FMU calls in the same order, the GIL released while
 * the FMU runs (a watcher thread may name the call in progress: see `busy`), and everything that is
 * not the plain case goes to the slave's own Python methods: an error status to _inputs_failed,
 * _outputs_failed or _step_failed (which raise the named errors), values that are not numbers or
 * not as many as the inputs to the ctypes path (which raises as before), and an FMU not yet
 * instantiated too.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

typedef unsigned int vr_t; /* fmi2ValueReference and fmi3ValueReference */
typedef int (*fmi2_set_real)(void *, const vr_t *, size_t, const double *);
typedef int (*fmi2_get_real)(void *, const vr_t *, size_t, double *);
typedef int (*fmi2_do_step)(void *, double, double, int);
typedef int (*fmi3_set_float64)(void *, const vr_t *, size_t, const double *, size_t);
typedef int (*fmi3_get_float64)(void *, const vr_t *, size_t, double *, size_t);
typedef int (*fmi3_do_step)(void *, double, double, bool, bool *, bool *, bool *, double *);

/* The slots hold the functions' addresses as ctypes stores them; read through a union, as
 * native_loop.c reads its Stage (ISO C has no cast from an object pointer to a function pointer). */
typedef union { fmi2_set_real fmi2; fmi3_set_float64 fmi3; } SetFn;
typedef union { fmi2_get_real fmi2; fmi3_get_float64 fmi3; } GetFn;
typedef union { fmi2_do_step fmi2; fmi3_do_step fmi3; } StepFn;

enum { IDLE = 0, SETTING = 1, GETTING = 2, STEPPING = 3 }; /* `busy`: the FMU call in progress */

typedef struct {
    PyObject_HEAD
    int fmi3;
    void *const *instance; /* the slave's component handle and function pointers, read at every */
    const void *set;       /* call: they are filled when the FMU is instantiated, after binding */
    const void *get;
    const void *step;
    const vr_t *in_vr;
    double *in_buf;
    Py_ssize_t n_in;
    const vr_t *out_vr;
    double *out_buf;
    Py_ssize_t n_out;
    bool *flags[3];    /* FMI 3.0: eventHandlingNeeded, terminateSimulation, earlyReturn */
    double *last_time; /* FMI 3.0: lastSuccessfulTime */
    PyObject *slave;   /* owns every array above */
    PyObject *fallback_set, *fallback_get, *fallback_step; /* the slave's ctypes-path methods */
    volatile int busy;  /* read by another thread while the FMU runs (the GIL is released) */
    int interrupted;    /* the call a signal handler's exception came out of (IDLE: none) */
} Calls;

static PyObject *s_inputs_failed, *s_outputs_failed, *s_step_failed, *s_t;

/* slave.name(status, *more): the slave's Python method for a failed call (it raises). */
static PyObject *failed(Calls *c, PyObject *name, int status, PyObject *t, PyObject *h) {
    PyObject *code = PyLong_FromLong(status);
    if (code == NULL) return NULL;
    PyObject *r = PyObject_CallMethodObjArgs(c->slave, name, code, t, h, NULL);
    Py_DECREF(code);
    return r;
}

/* After the FMU returned: a signal that came meanwhile runs its Python handler here, while the
 * call is still known, so an interrupt raised by it is attributed to this call. */
static int signals_after(Calls *c, int call) {
    if (PyErr_CheckSignals() < 0) {
        c->interrupted = call;
        c->busy = IDLE;
        return -1;
    }
    c->busy = IDLE;
    return 0;
}

static PyObject *calls_set(Calls *c, PyObject *values) {
    if (c->n_in == 0) Py_RETURN_NONE;
    SetFn fn;
    memcpy(&fn, c->set, sizeof fn);
    if (fn.fmi2 == NULL || *c->instance == NULL) return PyObject_CallOneArg(c->fallback_set, values);
    PyObject *seq = PySequence_Fast(values, "");
    if (seq == NULL || PySequence_Fast_GET_SIZE(seq) != c->n_in) {
        PyErr_Clear();
        Py_XDECREF(seq);
        return PyObject_CallOneArg(c->fallback_set, values);
    }
    PyObject **items = PySequence_Fast_ITEMS(seq);
    for (Py_ssize_t i = 0; i < c->n_in; i++) {
        double v = PyFloat_CheckExact(items[i]) ? PyFloat_AS_DOUBLE(items[i]) : PyFloat_AsDouble(items[i]);
        if (v == -1.0 && PyErr_Occurred()) {
            PyErr_Clear();
            Py_DECREF(seq);
            return PyObject_CallOneArg(c->fallback_set, values);
        }
        c->in_buf[i] = v;
    }
    Py_DECREF(seq);
    int status;
    c->interrupted = IDLE;
    c->busy = SETTING;
    Py_BEGIN_ALLOW_THREADS
    status = c->fmi3 ? fn.fmi3(*c->instance, c->in_vr, (size_t)c->n_in, c->in_buf, (size_t)c->n_in)
                     : fn.fmi2(*c->instance, c->in_vr, (size_t)c->n_in, c->in_buf);
    Py_END_ALLOW_THREADS
    if (signals_after(c, SETTING) < 0) return NULL;
    if (status > 1) return failed(c, s_inputs_failed, status, NULL, NULL);
    Py_RETURN_NONE;
}

static PyObject *calls_get(Calls *c, PyObject *unused) {
    (void)unused;
    GetFn fn;
    memcpy(&fn, c->get, sizeof fn);
    if (fn.fmi2 == NULL || *c->instance == NULL) return PyObject_CallNoArgs(c->fallback_get);
    int status;
    c->interrupted = IDLE;
    c->busy = GETTING;
    Py_BEGIN_ALLOW_THREADS
    status = c->fmi3 ? fn.fmi3(*c->instance, c->out_vr, (size_t)c->n_out, c->out_buf, (size_t)c->n_out)
                     : fn.fmi2(*c->instance, c->out_vr, (size_t)c->n_out, c->out_buf);
    Py_END_ALLOW_THREADS
    if (signals_after(c, GETTING) < 0) return NULL;
    if (status > 1) {
        PyObject *r = failed(c, s_outputs_failed, status, NULL, NULL);
        if (r == NULL) return NULL;
        Py_DECREF(r);
    }
    PyObject *out = PyList_New(c->n_out);
    if (out == NULL) return NULL;
    for (Py_ssize_t i = 0; i < c->n_out; i++) {
        PyObject *v = PyFloat_FromDouble(c->out_buf[i]);
        if (v == NULL) {
            Py_DECREF(out);
            return NULL;
        }
        PyList_SET_ITEM(out, i, v);
    }
    return out;
}

static int set_time(Calls *c, double t) {
    PyObject *v = PyFloat_FromDouble(t);
    if (v == NULL) return -1;
    int rc = PyObject_SetAttr(c->slave, s_t, v);
    Py_DECREF(v);
    return rc;
}

static PyObject *calls_step(Calls *c, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 2) {
        PyErr_Format(PyExc_TypeError, "do_step() takes 2 arguments (%zd given)", nargs);
        return NULL;
    }
    StepFn fn;
    memcpy(&fn, c->step, sizeof fn);
    double t = PyFloat_AsDouble(args[0]), h = PyFloat_AsDouble(args[1]);
    if (fn.fmi2 == NULL || *c->instance == NULL || PyErr_Occurred()) {
        PyErr_Clear();
        return PyObject_Vectorcall(c->fallback_step, args, (size_t)nargs, NULL);
    }
    int status, terminate = 0;
    c->interrupted = IDLE;
    c->busy = STEPPING;
    Py_BEGIN_ALLOW_THREADS
    if (c->fmi3) {
        status = fn.fmi3(*c->instance, t, h, true, c->flags[0], c->flags[1], c->flags[2], c->last_time);
        terminate = *c->flags[1];
    } else {
        status = fn.fmi2(*c->instance, t, h, 1);
    }
    Py_END_ALLOW_THREADS
    if (signals_after(c, STEPPING) < 0) return NULL;
    if (status > 1 || terminate) {
        if (set_time(c, t) < 0) return NULL;
        PyObject *r = failed(c, s_step_failed, status, args[0], args[1]);
        if (r == NULL) return NULL;
        Py_DECREF(r);
    }
    if (set_time(c, t + h) < 0) return NULL;
    Py_RETURN_NONE;
}

static PyObject *calls_call(Calls *c, PyObject *unused) {
    (void)unused;
    static const char *const NAMES[] = {NULL, "set_inputs", "get_outputs", "do_step"};
    int call = c->busy ? c->busy : c->interrupted;
    if (call == IDLE) Py_RETURN_NONE;
    return PyUnicode_FromString(NAMES[call]);
}

/* Calls(slave, fmi3, instance, set, get, step, in_vr, in_buf, n_in, out_vr, out_buf, n_out, event,
 * terminate, early, last_time, fallback_set, fallback_get, fallback_step): addresses as integers
 * (ctypes.addressof; 0 for the FMI 3.0 arguments of an FMI 2.0 slave). */
static int calls_init(Calls *c, PyObject *args, PyObject *kwargs) {
    (void)kwargs;
    PyObject *slave, *fs, *fg, *fst;
    unsigned long long a[12];
    int fmi3;
    Py_ssize_t n_in, n_out;
    if (!PyArg_ParseTuple(args, "OpKKKKKKnKKnKKKKOOO", &slave, &fmi3, &a[0], &a[1], &a[2], &a[3], &a[4], &a[5],
                          &n_in, &a[6], &a[7], &n_out, &a[8], &a[9], &a[10], &a[11], &fs, &fg, &fst))
        return -1;
    if (n_in < 0 || n_out < 0) {
        PyErr_SetString(PyExc_ValueError, "negative count");
        return -1;
    }
    c->fmi3 = fmi3;
    c->instance = (void *const *)(uintptr_t)a[0];
    c->set = (const void *)(uintptr_t)a[1];
    c->get = (const void *)(uintptr_t)a[2];
    c->step = (const void *)(uintptr_t)a[3];
    c->in_vr = (const vr_t *)(uintptr_t)a[4];
    c->in_buf = (double *)(uintptr_t)a[5];
    c->n_in = n_in;
    c->out_vr = (const vr_t *)(uintptr_t)a[6];
    c->out_buf = (double *)(uintptr_t)a[7];
    c->n_out = n_out;
    for (int i = 0; i < 3; i++) c->flags[i] = (bool *)(uintptr_t)a[8 + i];
    c->last_time = (double *)(uintptr_t)a[11];
    if (fmi3 && (!c->flags[0] || !c->flags[1] || !c->flags[2] || !c->last_time)) {
        PyErr_SetString(PyExc_ValueError, "an FMI 3.0 step needs its flags and last time");
        return -1;
    }
    Py_INCREF(slave);
    Py_INCREF(fs);
    Py_INCREF(fg);
    Py_INCREF(fst);
    Py_XSETREF(c->slave, slave);
    Py_XSETREF(c->fallback_set, fs);
    Py_XSETREF(c->fallback_get, fg);
    Py_XSETREF(c->fallback_step, fst);
    return 0;
}

static int calls_traverse(Calls *c, visitproc visit, void *arg) {
    Py_VISIT(c->slave);
    Py_VISIT(c->fallback_set);
    Py_VISIT(c->fallback_get);
    Py_VISIT(c->fallback_step);
    return 0;
}

static int calls_clear(Calls *c) {
    Py_CLEAR(c->slave);
    Py_CLEAR(c->fallback_set);
    Py_CLEAR(c->fallback_get);
    Py_CLEAR(c->fallback_step);
    return 0;
}

static void calls_dealloc(Calls *c) {
    PyObject_GC_UnTrack(c);
    calls_clear(c);
    Py_TYPE(c)->tp_free((PyObject *)c);
}

static PyMethodDef calls_methods[] = {
    {"set", (PyCFunction)calls_set, METH_O, "set_inputs(values)"},
    {"get", (PyCFunction)calls_get, METH_NOARGS, "get_outputs() -> list"},
    {"step", (PyCFunction)(void (*)(void))calls_step, METH_FASTCALL, "do_step(t, h)"},
    {"call", (PyCFunction)calls_call, METH_NOARGS,
     "The method whose FMU call runs now, or that a signal's exception came out of (None: neither)."},
    {NULL, NULL, 0, NULL}};

static PyTypeObject CallsType = {
    PyVarObject_HEAD_INIT(NULL, 0).tp_name = "_fast_calls.Calls",
    .tp_basicsize = sizeof(Calls),
    .tp_flags = Py_TPFLAGS_DEFAULT | Py_TPFLAGS_HAVE_GC,
    .tp_doc = "The hot-path calls of one bound FMU slave.",
    .tp_new = PyType_GenericNew,
    .tp_init = (initproc)calls_init,
    .tp_traverse = (traverseproc)calls_traverse,
    .tp_clear = (inquiry)calls_clear,
    .tp_dealloc = (destructor)calls_dealloc,
    .tp_methods = calls_methods,
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_fast_calls", NULL, -1, NULL, NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__fast_calls(void) {
    if (PyType_Ready(&CallsType) < 0) return NULL;
    s_inputs_failed = PyUnicode_InternFromString("_inputs_failed");
    s_outputs_failed = PyUnicode_InternFromString("_outputs_failed");
    s_step_failed = PyUnicode_InternFromString("_step_failed");
    s_t = PyUnicode_InternFromString("_t");
    if (!s_inputs_failed || !s_outputs_failed || !s_step_failed || !s_t) return NULL;
    PyObject *m = PyModule_Create(&module);
    if (m == NULL) return NULL;
    Py_INCREF(&CallsType);
    if (PyModule_AddObject(m, "Calls", (PyObject *)&CallsType) < 0) {
        Py_DECREF(&CallsType);
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
