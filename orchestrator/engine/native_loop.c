/* The native stepping engine: the master's loop over communication points for slaves that are all
 * in-process Co-Simulation FMUs (FMI 2.0 or 3.0, scalar Float64 bindings) and built-in time signals.
 *
 * orchestrator/engine/native_engine.py lays the loop out from the Python master (the same
 * evaluation plan, connection table, slots and step multiples), fills the structures below and
 * calls slfm_loop_run between the points where Python has something to do: timed events, a flush
 * of the recorder to the CSV sink, the end of the run, a signal, a failure. The FMUs' functions are
 * called through the pointers of the very libraries the Python slaves loaded, with the slaves' own
 * value-reference arrays and buffers, so Python finds them exactly as its own hot path leaves them.
 *
 * Every value is computed with the same operations in the same order as the Python master
 * (orchestrator/engine/master.py) and the signal classes (orchestrator/slaves/signals.py), so the
 * results are the same bits; built without floating-point contraction (no fused multiply-add).
 * Nothing is allocated here: every array is Python's, made once per run.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <signal.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

typedef unsigned int vr_t; /* fmi2ValueReference and fmi3ValueReference */
typedef int (*fmi2_set_real)(void *, const vr_t *, size_t, const double *);
typedef int (*fmi2_get_real)(void *, const vr_t *, size_t, double *);
typedef int (*fmi2_do_step)(void *, double, double, int);
typedef int (*fmi3_set_float64)(void *, const vr_t *, size_t, const double *, size_t);
typedef int (*fmi3_get_float64)(void *, const vr_t *, size_t, double *, size_t);
typedef int (*fmi3_do_step)(void *, double, double, _Bool, _Bool *, _Bool *, _Bool *, double *);

/* Stage kinds (native_engine.KINDS has the same numbers). */
enum { FMI2 = 0, FMI3 = 1, CONSTANT = 2, STEP = 3, RAMP = 4, SINE = 5, TABLE_LINEAR = 6, TABLE_HOLD = 7 };

/* What slfm_loop_run returns (native_engine has the same numbers). */
enum {
    OBSERVE = 0,   /* tick k evaluated and recorded; not stepped */
    HOOKS = 1,     /* at tick k, nothing evaluated yet: Python runs its before-tick hooks first */
    FAIL_SET = 2,  /* a stage's input setter returned status > Warning */
    FAIL_GET = 3,  /* a stage's output getter returned status > Warning */
    NOT_FINITE = 4,/* a stage's output is NaN or infinite (its value is in values[]) */
    FAIL_STEP = 5, /* a stage's step returned status > Warning, or asked to terminate (FMI 3.0) */
    BAD_CALL = 6   /* the arguments break the loop's own invariants (a bug of the caller) */
};

/* One slave's part of the tick; every field 8 bytes wide, so ctypes lays it out the same. */
typedef struct {
    int64_t kind;
    int64_t multiple;
    int64_t pre_read;  /* has outputs without feedthrough: read at the start of the tick */
    int64_t post_read; /* has feedthrough outputs: read again after its inputs are set */
    int64_t out_start; /* its outputs are values[out_start .. out_start + n_out) */
    int64_t n_out;
    int64_t src_start; /* its inputs are sources src_start .. src_start + n_in */
    int64_t n_in;
    int64_t rec_start; /* recorded inputs: (position, slot) pairs rec_start .. rec_start + n_rec */
    int64_t n_rec;
    void *instance;
    union { fmi2_set_real fmi2; fmi3_set_float64 fmi3; } set;
    union { fmi2_get_real fmi2; fmi3_get_float64 fmi3; } get;
    union { fmi2_do_step fmi2; fmi3_do_step fmi3; } step;
    const vr_t *in_vr;
    double *in_buf;
    const vr_t *out_vr;
    double *out_buf;
    _Bool *terminate;    /* FMI 3.0: the slave's own terminateSimulation flag */
    double *last_time;   /* FMI 3.0: the slave's own lastSuccessfulTime */
    double p[6];         /* a signal's law */
    const double *table_t;
    const double *table_v;
    int64_t table_n;
} Stage;

typedef struct {
    int64_t n_stages;
    Stage *stages; /* in evaluation order */
    int64_t jacobi;
    int64_t decimated;
    double t0;
    double h;
    double *values;
    double *reached; /* per stage: the time its last step reached (its current communication point) */
    double *delayed;
    int64_t n_delayed;
    const int64_t *delayed_src;
    const int64_t *src_index; /* per source: index into values, or into delayed when src_delayed */
    const double *src_gain;
    const double *src_offset;
    const int64_t *src_delayed;
    const int64_t *rec_pairs; /* (position among the stage's inputs, slot) */
    /* recording: row = t, values[rec_slots[i]]...; every `decimation`-th tick */
    int64_t n_rec;
    const int64_t *rec_slots;
    int64_t decimation;
    double *rows;
    int64_t row_capacity;
    volatile int64_t row_end; /* rows written (read by a salvage from another thread) */
    /* state and outcome */
    volatile int64_t k;
    int64_t fail_stage;
    int64_t fail_status;
    int64_t fail_index;
    /* the FMU call in progress (read by another thread when the process must end while C runs) */
    volatile int64_t stage;
    volatile int64_t call; /* 0: none, 1: setting inputs, 2: getting outputs, 3: stepping */
} Loop;

/* ------------------------------------------------------------------ signals */
static volatile sig_atomic_t signalled;
static const int SIGNALS[] = {SIGINT, SIGTERM, SIGHUP};
#define N_SIGNALS 3
static struct sigaction previous[N_SIGNALS];
static int installed[N_SIGNALS];

/* Note the signal for the loop, then let the handler that was there (Python's) see it too. */
static void on_signal(int sig) {
    signalled = 1;
    for (int i = 0; i < N_SIGNALS; i++) {
        if (SIGNALS[i] == sig && installed[i] && previous[i].sa_handler != SIG_DFL &&
            previous[i].sa_handler != SIG_IGN) {
            previous[i].sa_handler(sig);
        }
    }
}

/* For the duration of a native run: a signal that has a handler (Python's) also stops the loop at
 * the next communication point; a signal left at its default or ignored is left alone. */
int slfm_signals_install(void) {
    signalled = 0;
    for (int i = 0; i < N_SIGNALS; i++) {
        installed[i] = 0;
        struct sigaction old;
        if (sigaction(SIGNALS[i], NULL, &old) != 0) return -1;
        if ((old.sa_flags & SA_SIGINFO) || old.sa_handler == SIG_DFL || old.sa_handler == SIG_IGN) continue;
        struct sigaction ours;
        memset(&ours, 0, sizeof ours);
        ours.sa_handler = on_signal;
        ours.sa_flags = old.sa_flags;
        ours.sa_mask = old.sa_mask;
        previous[i] = old;
        if (sigaction(SIGNALS[i], &ours, NULL) != 0) return -1;
        installed[i] = 1;
    }
    return 0;
}

void slfm_signals_restore(void) {
    for (int i = 0; i < N_SIGNALS; i++) {
        if (installed[i]) sigaction(SIGNALS[i], &previous[i], NULL);
        installed[i] = 0;
    }
}

/* ------------------------------------------------------------------ the tick */
/* Python's max(a, b) and min(a, b): the first argument unless the second is strictly beyond it. */
static double py_max(double a, double b) { return b > a ? b : a; }
static double py_min(double a, double b) { return b < a ? b : a; }

/* numpy.interp(x, xp, fp) for one x (finite tables of strictly increasing times). */
static double interp(double x, const double *xp, const double *fp, int64_t n) {
    if (n == 1) return fp[0];
    if (x > xp[n - 1]) return fp[n - 1];
    if (x < xp[0]) return fp[0];
    int64_t lo = 0, hi = n; /* xp[lo] <= x < xp[hi] */
    while (hi - lo > 1) {
        int64_t mid = lo + (hi - lo) / 2;
        if (x < xp[mid]) hi = mid;
        else lo = mid;
    }
    if (lo == n - 1 || x == xp[lo]) return fp[lo];
    double slope = (fp[lo + 1] - fp[lo]) / (xp[lo + 1] - xp[lo]);
    double y = slope * (x - xp[lo]) + fp[lo];
    if (isnan(y)) {
        y = slope * (x - xp[lo + 1]) + fp[lo + 1];
        if (isnan(y) && fp[lo] == fp[lo + 1]) y = fp[lo];
    }
    return y;
}

/* numpy.searchsorted(xp, x, side="right") - 1, at least 0. */
static int64_t held(double x, const double *xp, int64_t n) {
    int64_t lo = 0, hi = n; /* first index with xp[i] > x lies in [lo, hi] */
    while (lo < hi) {
        int64_t mid = lo + (hi - lo) / 2;
        if (xp[mid] > x) hi = mid;
        else lo = mid + 1;
    }
    return lo > 0 ? lo - 1 : 0;
}

static double signal_value(const Stage *st, double t) {
    const double *p = st->p;
    switch (st->kind) {
    case CONSTANT:
        return p[0];
    case STEP: /* before, after, time */
        return t >= p[2] - 1e-12 ? p[1] : p[0];
    case RAMP: /* start, stop, offset, slope */
        return p[2] + p[3] * py_min(py_max(t - p[0], 0.0), py_max(p[1] - p[0], 0.0));
    case SINE: /* start, offset, amplitude, frequency, phase */
        if (t < p[0]) return p[1];
        return p[1] + p[2] * sin(2.0 * 3.141592653589793 * p[3] * (t - p[0]) + p[4]);
    case TABLE_LINEAR:
        return interp(t, st->table_t, st->table_v, st->table_n);
    default: /* TABLE_HOLD */
        return st->table_v[held(t + 1e-12, st->table_t, st->table_n)];
    }
}

static int fail(Loop *L, int64_t stage, int code, int status, int64_t index) {
    L->fail_stage = stage;
    L->fail_status = status;
    L->fail_index = index;
    return code;
}

/* Master._read: the outputs into their slots, then the finiteness check. */
static int read_stage(Loop *L, int64_t s, double t) {
    Stage *st = &L->stages[s];
    double *out = L->values + st->out_start;
    if (st->kind == FMI2 || st->kind == FMI3) {
        L->stage = s;
        L->call = 2;
        int status = st->kind == FMI2
                         ? st->get.fmi2(st->instance, st->out_vr, (size_t)st->n_out, st->out_buf)
                         : st->get.fmi3(st->instance, st->out_vr, (size_t)st->n_out, st->out_buf, (size_t)st->n_out);
        if (status > 1) return fail(L, s, FAIL_GET, status, 0);
        memcpy(out, st->out_buf, sizeof(double) * (size_t)st->n_out);
    } else {
        out[0] = signal_value(st, t);
    }
    for (int64_t i = 0; i < st->n_out; i++) {
        if (!isfinite(out[i])) return fail(L, s, NOT_FINITE, 0, i);
    }
    return OBSERVE;
}

/* Master._inputs and the slave's set_inputs: gains, offsets and delays, recorded inputs, the setter. */
static int set_stage(Loop *L, int64_t s) {
    Stage *st = &L->stages[s];
    if (st->kind != FMI2 && st->kind != FMI3) return OBSERVE; /* a signal has no inputs */
    double *buf = st->in_buf;
    for (int64_t j = 0; j < st->n_in; j++) {
        int64_t src = st->src_start + j;
        double v = L->src_delayed[src] ? L->delayed[L->src_index[src]] : L->values[L->src_index[src]];
        double g = L->src_gain[src], o = L->src_offset[src];
        if (g != 1.0 || o != 0.0) v = g * v + o;
        buf[j] = v;
    }
    for (int64_t r = 0; r < st->n_rec; r++) {
        const int64_t *pair = L->rec_pairs + 2 * (st->rec_start + r);
        L->values[pair[1]] = buf[pair[0]];
    }
    if (st->n_in == 0) return OBSERVE;
    L->stage = s;
    L->call = 1;
    int status = st->kind == FMI2
                     ? st->set.fmi2(st->instance, st->in_vr, (size_t)st->n_in, buf)
                     : st->set.fmi3(st->instance, st->in_vr, (size_t)st->n_in, buf, (size_t)st->n_in);
    if (status > 1) return fail(L, s, FAIL_SET, status, 0);
    return OBSERVE;
}

/* Whether tick k is one of a stage's (every `multiple`-th): most stages step every tick, and a
 * 64-bit division per stage and phase (12 per tick of the paper's loop) took a fifth of this
 * file's own time in perf, a few per cent of the whole loop. */
static int active(int64_t k, int64_t multiple) { return multiple == 1 || k % multiple == 0; }

/* Master.evaluate without its hooks, then the recorder's row. */
static int evaluate(Loop *L, int64_t k) {
    double t = L->t0 + (double)k * L->h;
    int rc;
    if (!L->jacobi) {
        for (int64_t s = 0; s < L->n_stages; s++) {
            Stage *st = &L->stages[s];
            if (st->pre_read && active(k, st->multiple) && (rc = read_stage(L, s, t)) != OBSERVE) return rc;
        }
        for (int64_t s = 0; s < L->n_stages; s++) {
            Stage *st = &L->stages[s];
            if (!active(k, st->multiple)) continue;
            if ((rc = set_stage(L, s)) != OBSERVE) return rc;
            if (st->post_read && (rc = read_stage(L, s, t)) != OBSERVE) return rc;
        }
    } else {
        for (int64_t s = 0; s < L->n_stages; s++) {
            if (active(k, L->stages[s].multiple) && (rc = read_stage(L, s, t)) != OBSERVE) return rc;
        }
        for (int64_t s = 0; s < L->n_stages; s++) {
            if (active(k, L->stages[s].multiple) && (rc = set_stage(L, s)) != OBSERVE) return rc;
        }
    }
    if (L->rows != NULL && active(k, L->decimation)) {
        if (L->row_end >= L->row_capacity) return fail(L, -1, BAD_CALL, 0, 0);
        double *row = L->rows + L->row_end * (1 + L->n_rec);
        row[0] = t;
        for (int64_t i = 0; i < L->n_rec; i++) row[1 + i] = L->values[L->rec_slots[i]];
        L->row_end = L->row_end + 1;
    }
    return OBSERVE;
}

/* Master.advance: every active stage steps from t_k; then the delayed connections take their values. */
static int advance(Loop *L, int64_t k) {
    double t = L->t0 + (double)k * L->h;
    for (int64_t s = 0; s < L->n_stages; s++) {
        Stage *st = &L->stages[s];
        if (!active(k, st->multiple)) continue;
        double h = L->decimated ? (double)st->multiple * L->h : L->h;
        L->stage = s;
        L->call = 3;
        if (st->kind == FMI2) {
            int status = st->step.fmi2(st->instance, t, h, 1);
            if (status > 1) return fail(L, s, FAIL_STEP, status, 0);
        } else if (st->kind == FMI3) {
            _Bool event = 0, early = 0;
            int status = st->step.fmi3(st->instance, t, h, 1, &event, st->terminate, &early, st->last_time);
            if (status > 1 || *st->terminate) return fail(L, s, FAIL_STEP, status, 0);
        }
        L->reached[s] = t + h;
    }
    for (int64_t j = 0; j < L->n_delayed; j++) L->delayed[j] = L->values[L->delayed_src[j]];
    return OBSERVE;
}

/* From tick L->k: evaluate it (unless `evaluated`: then step it first), then step and evaluate the
 * following ticks until tick `observe` is evaluated (returns OBSERVE), or until a tick where Python
 * must run its hooks first, `hooks` or one after a signal (returns HOOKS, nothing of it evaluated),
 * or a failure (L->fail_* say where; L->k is the tick it happened in). */
static int run(Loop *L, int64_t observe, int64_t hooks, int64_t evaluated) {
    int64_t k = L->k;
    int rc;
    if (observe < k || (evaluated && observe == k)) return fail(L, -1, BAD_CALL, 0, 0);
    if (!evaluated) {
        if (signalled) { /* it came while Python ran: its hooks see it now */
            signalled = 0;
            return HOOKS;
        }
        goto evaluate_k;
    }
    for (;;) {
        if ((rc = advance(L, k)) != OBSERVE) return rc;
        L->k = ++k;
        if (k == hooks || signalled) {
            signalled = 0;
            return HOOKS;
        }
    evaluate_k:
        if ((rc = evaluate(L, k)) != OBSERVE) return rc;
        if (k == observe) return OBSERVE;
    }
}

int slfm_loop_run(Loop *L, int64_t observe, int64_t hooks, int64_t evaluated) {
    int rc = run(L, observe, hooks, evaluated);
    L->call = 0;
    return rc;
}

/* The row size the Python side expects, to catch a layout that does not match this file. */
int64_t slfm_loop_layout(void) { return (int64_t)(sizeof(Stage) * 1000 + sizeof(Loop)); }
