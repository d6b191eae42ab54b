/* A malloc hook for tests (LD_PRELOAD, glibc): counts the allocations made while counting is on.
 * counted_call(f, loop, a, b, c) calls the native loop's slfm_loop_run with counting on, so a test sees
 * exactly what the loop (and the FMUs it calls) allocate, and nothing of Python's own. */
#include <stddef.h>
#include <stdint.h>

extern void *__libc_malloc(size_t);
extern void *__libc_calloc(size_t, size_t);
extern void *__libc_realloc(void *, size_t);
extern void *__libc_memalign(size_t, size_t);
extern void __libc_free(void *);

static volatile int counting;
static volatile long long count;

void *malloc(size_t n) {
    if (counting) count++;
    return __libc_malloc(n);
}
void *calloc(size_t n, size_t m) {
    if (counting) count++;
    return __libc_calloc(n, m);
}
void *realloc(void *p, size_t n) {
    if (counting) count++;
    return __libc_realloc(p, n);
}
void *memalign(size_t a, size_t n) {
    if (counting) count++;
    return __libc_memalign(a, n);
}
void *aligned_alloc(size_t a, size_t n) {
    if (counting) count++;
    return __libc_memalign(a, n);
}
int posix_memalign(void **out, size_t a, size_t n) {
    if (counting) count++;
    *out = __libc_memalign(a, n);
    return *out ? 0 : 12; /* ENOMEM */
}
void free(void *p) { __libc_free(p); }

long long allocations(void) { return count; }

typedef int (*run_fn)(void *, int64_t, int64_t, int64_t);
int counted_call(run_fn f, void *loop, int64_t a, int64_t b, int64_t c) {
    counting = 1;
    int rc = f(loop, a, b, c);
    counting = 0;
    return rc;
}

void counting_on(void) { counting = 1; }
void counting_off(void) { counting = 0; }
