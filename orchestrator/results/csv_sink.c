/* The CSV sink: reads rows of little-endian doubles on standard input, appends them as CSV lines
 * to a file. Usage: _csv_sink FILE COLUMNS (built and started by orchestrator/results/recorder.py; the
 * header is already in FILE; orchestrator/results/csv_sink.py is the same program in Python).
 *
 * It ignores SIGINT and SIGTERM (a Ctrl-C reaches the whole process group) and ends when its input
 * closes, so whatever the simulation sent is on disk even if the simulation was killed.
 *
 * Python's repr costs ~0.6 us per value, as much as a whole co-simulation step per 27-column row,
 * more than a Python sink can keep up with. This file gives the same text in 40-50 ns (CPU per value
 * of the compiled paper loop's 30-value rows, writes included: a row costs as much as a step of the
 * native loop): the
 * shortest decimal that reads back to the same double, the closest one if there are several
 * (ties to even), laid out like repr (positional for decimal exponents -4..15, else d.ddde+XX;
 * "inf", "-inf", "nan").
 *
 * The shortest decimal is found by the interval method of R. Giulietti's Schubfach: with
 * 10^k <= ulp < 10^(k+1), the interval of reals that round to the double holds one or more
 * integers times 10^k, and at most one integer times 10^(k+1); that one, if any, is the shortest,
 * else the integer times 10^k nearest the double. The scaled values come from a 126-bit power of
 * ten (tables csv_powers.h, computed exactly in Python) with round-to-odd, which keeps every
 * comparison with a multiple of 4 exact. tests/test_csv_sink.py checks the text against repr on
 * every run; reading each value back with strtod here would more than double the cost.
 */
#ifdef __linux__
#define _GNU_SOURCE /* SCHED_IDLE */
#include <sched.h>
#else
#define _XOPEN_SOURCE 700 /* nice() */
#endif
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "csv_powers.h"

__extension__ typedef unsigned __int128 u128; /* gcc and clang on 64-bit targets */
typedef unsigned long long u64;

#define MAX_TEXT 32 /* longest value text (24) with room to spare */
#define READ_BYTES (1 << 20) /* per read: the recorder's pipe holds as much */

#define DIGITS_MAX 20 /* of a 64-bit integer */

/* The number of decimal digits of x > 0: floor(log10(2) * bit length) is the count or one less. */
static int decimal_digits(u64 x) {
    static const u64 POW10[DIGITS_MAX] = {1ULL,
                                          10ULL,
                                          100ULL,
                                          1000ULL,
                                          10000ULL,
                                          100000ULL,
                                          1000000ULL,
                                          10000000ULL,
                                          100000000ULL,
                                          1000000000ULL,
                                          10000000000ULL,
                                          100000000000ULL,
                                          1000000000000ULL,
                                          10000000000000ULL,
                                          100000000000000ULL,
                                          1000000000000000ULL,
                                          10000000000000000ULL,
                                          100000000000000000ULL,
                                          1000000000000000000ULL,
                                          10000000000000000000ULL};
    int bits = 64 - __builtin_clzll(x);
    int t = bits * 1233 >> 12; /* 1233 / 4096 = 0.30103 (log10(2) = 0.30103): exact enough for 64 bits */
    return t + (t < DIGITS_MAX && x >= POW10[t]);
}

/* Two digits at a time, and the 17 digits of a double in independent groups of at most eight, so
 * the divisions do not wait on each other one digit after another (they were half the sink's time). */
static const char PAIRS[201] = "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
                               "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
                               "8081828384858687888990919293949596979899";

static void write_pair(char *p, unsigned v) { memcpy(p, PAIRS + 2 * v, 2); }

static void write_eight(char *p, unsigned v) { /* v < 10^8, as exactly eight digits */
    unsigned hi = v / 10000, lo = v % 10000;
    write_pair(p, hi / 100);
    write_pair(p + 2, hi % 100);
    write_pair(p + 4, lo / 100);
    write_pair(p + 6, lo % 100);
}

/* The digits of x > 0, ending just before `end`. */
static void write_digits(char *end, u64 x) {
    while (x >= 100000000ULL) {
        end -= 8;
        write_eight(end, (unsigned)(x % 100000000ULL));
        x /= 100000000ULL;
    }
    unsigned r = (unsigned)x;
    while (r >= 100) {
        end -= 2;
        write_pair(end, r % 100);
        r /= 100;
    }
    if (r >= 10) write_pair(end - 2, r);
    else end[-1] = (char)('0' + r);
}

/* Lay out the n digits of `digits` (n >= 1, no trailing zero unless it is 0) times 10^exp10 like repr:
 * the digits are written once, in place (for d.ddd and ddd.ddd one step to the right, then the
 * leading ones are moved back over the point). */
static size_t render(char *out, int negative, u64 digits, int n, int exp10) {
    char *p = out;
    if (negative) *p++ = '-';
    if (exp10 >= -4 && exp10 < 16) {
        if (exp10 < 0) {
            memcpy(p, "0.0000", (size_t)(1 - exp10)); /* "0." and -exp10 - 1 zeros */
            p += 1 - exp10;
            write_digits(p + n, digits);
            p += n;
        } else if (n <= exp10 + 1) { /* an integer: its digits, zeros, ".0" */
            write_digits(p + n, digits);
            p += n;
            for (int i = n; i <= exp10; i++) *p++ = '0';
            memcpy(p, ".0", 2);
            p += 2;
        } else {
            write_digits(p + 1 + n, digits);
            memmove(p, p + 1, (size_t)exp10 + 1);
            p[exp10 + 1] = '.';
            p += n + 1;
        }
        return (size_t)(p - out);
    }
    write_digits(p + 1 + n, digits);
    p[0] = p[1];
    if (n > 1) {
        p[1] = '.';
        p += n + 1;
    } else {
        p += 1;
    }
    *p++ = 'e';
    *p++ = exp10 < 0 ? '-' : '+';
    int e = exp10 < 0 ? -exp10 : exp10; /* at least two digits, like repr: 1e-05, 1e+16 */
    if (e >= 100) *p++ = (char)('0' + e / 100);
    *p++ = (char)('0' + e / 10 % 10);
    *p++ = (char)('0' + e % 10);
    return (size_t)(p - out);
}

static size_t copy_text(char *out, const char *text) {
    size_t n = strlen(text);
    memcpy(out, text, n);
    return n;
}

/* floor(cp * 10^-k * 2^q), with its lowest bit set if that is not an integer (round to odd).
 * The product with G is 192 bits wide; its lowest 64 are left out of the inexact test because
 * they hold G's rounding-up error (cp * 1 < 2^57), which never carries out of them when the
 * exact product is an integer, and a non-integer's fraction always shows above them (Schubfach). */
static u64 round_to_odd(u64 cp, int index, int shift) {
    u128 low = (u128)cp * G_LO[index];
    u128 mid = (u128)cp * G_HI[index] + (low >> 64);
    int s = shift - 64;
    u64 floor = (u64)(mid >> s);
    int inexact = (mid & (((u128)1 << s) - 1)) != 0;
    return floor | (u64)inexact;
}

static size_t format_value(char *out, double x) {
    if (isnan(x)) return copy_text(out, "nan");
    if (isinf(x)) return copy_text(out, x < 0 ? "-inf" : "inf");
    u64 bits;
    memcpy(&bits, &x, sizeof bits);
    int negative = (int)(bits >> 63);
    int biased = (int)((bits >> 52) & 0x7ff);
    u64 fraction = bits & ((1ULL << 52) - 1);
    if (biased == 0 && fraction == 0) return copy_text(out, negative ? "-0.0" : "0.0");
    u64 c = biased ? fraction | 1ULL << 52 : fraction;
    int q = biased ? biased - 1075 : -1074;
    int irregular = fraction == 0 && biased > 1; /* the double below is half as far as the one above */
    u64 cb = c << 2, cbr = cb + 2, cbl = irregular ? cb - 1 : cb - 2;
    int k = irregular ? K_IRREGULAR[q - Q_MIN] : K_REGULAR[q - Q_MIN];
    int index = k - K_MIN;
    int shift = 125 - BETA[index] - q;
    u64 vb = round_to_odd(cb, index, shift), vbl = round_to_odd(cbl, index, shift);
    u64 vbr = round_to_odd(cbr, index, shift);
    u64 out_bit = c & 1; /* an odd significand does not own its interval's ends (ties go to even) */
    u64 s = vb >> 2, digits;
    int exp10 = k;
    u64 sp10 = s / 10 * 10, tp10 = sp10 + 10;
    int upin = vbl + out_bit <= sp10 << 2, wpin = (tp10 << 2) + out_bit <= vbr;
    if (upin != wpin) { /* the one integer times 10^(k+1) in the interval */
        digits = (upin ? sp10 : tp10) / 10;
        exp10 = k + 1;
    } else {
        u64 t = s + 1;
        int uin = vbl + out_bit <= s << 2, win = (t << 2) + out_bit <= vbr;
        if (uin != win) {
            digits = uin ? s : t;
        } else { /* both: the nearer, ties to even */
            long long cmp = (long long)(vb - ((s + t) << 1));
            digits = cmp < 0 || (cmp == 0 && (s & 1) == 0) ? s : t;
        }
    }
    while (digits % 10 == 0) {
        digits /= 10;
        exp10++;
    }
    int n = decimal_digits(digits);
    return render(out, negative, digits, n, exp10 + n - 1);
}

/* n values as rows of `columns` comma-separated fields, each row ending in '\n'; `out` holds
 * MAX_TEXT bytes per value. Returns the number of bytes written. */
static size_t format_rows(const double *values, size_t n, size_t columns, char *out) {
    char *p = out;
    for (size_t i = 0; i < n; i++) {
        p += format_value(p, values[i]);
        *p++ = (i + 1) % columns ? ',' : '\n';
    }
    return (size_t)(p - out);
}

/* Write n bytes; on failure, *done holds how many made it to the file. */
static int write_all(int fd, const char *p, size_t n, size_t *done) {
    *done = 0;
    while (n) {
        ssize_t w = write(fd, p, n);
        if (w < 0) {
            if (errno == EINTR) continue;
            return -1;
        }
        p += w;
        n -= (size_t)w;
        *done += (size_t)w;
    }
    return 0;
}

/* The length of the whole lines at the start of text[0..n). */
static size_t whole_lines(const char *text, size_t n) {
    while (n && text[n - 1] != '\n') n--;
    return n;
}

/* A woken pipe reader is first placed on its writer's CPU, where it would preempt the simulation:
 * as SCHED_IDLE it runs only where nothing else wants to. Measured on the 2-core machine: streaming
 * CSV costs the paper loop 0-0.65 us per step as SCHED_IDLE, 1.1-1.3 us at nice 10. */
static void yield_to_the_simulation(void) {
#ifdef __linux__
    struct sched_param none = {0};
    if (sched_setscheduler(0, SCHED_IDLE, &none) == 0) return;
#endif
    errno = 0;
    if (nice(10) == -1 && errno) perror("slfm csv sink: nice");
}

int main(int argc, char **argv) {
    char *end = NULL;
    unsigned long columns = argc == 3 ? strtoul(argv[2], &end, 10) : 0;
    if (argc != 3 || *end != '\0' || columns == 0 || columns > 1000000) {
        fprintf(stderr, "usage: %s FILE COLUMNS (COLUMNS a positive integer)\n", argv[0]);
        return 2;
    }
    signal(SIGINT, SIG_IGN);
    signal(SIGTERM, SIG_IGN);
    signal(SIGXFSZ, SIG_IGN); /* past a file-size limit write() then fails with EFBIG, and the file is cut back */
    yield_to_the_simulation();
    int fd = open(argv[1], O_WRONLY | O_APPEND);
    if (fd < 0) {
        fprintf(stderr, "slfm csv sink: cannot open %s: %s\n", argv[1], strerror(errno));
        return 1;
    }
    size_t row = 8 * columns, rows = READ_BYTES / row > 0 ? READ_BYTES / row : 1;
    size_t cap = row * rows, have = 0;
    double *in = malloc(cap);
    char *out = malloc(columns * rows * MAX_TEXT);
    if (!in || !out) {
        fprintf(stderr, "slfm csv sink: out of memory\n");
        return 1;
    }
    for (;;) {
        ssize_t r = read(0, (char *)in + have, cap - have);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) break; /* end of input (or a broken pipe): every whole row is written */
        have += (size_t)r;
        size_t whole = have - have % row;
        if (whole == 0) continue;
        off_t kept = lseek(fd, 0, SEEK_END);
        size_t done;
        if (write_all(fd, out, format_rows(in, whole / 8, columns, out), &done)) {
            /* a full disk or a file-size limit: cut the file back to its last whole row (every row
             * that fitted stays), so what is there is a readable CSV, and say why on the way out */
            int failure = errno;
            off_t keep = kept + (off_t)whole_lines(out, done);
            if (kept >= 0 && ftruncate(fd, keep) != 0) perror("slfm csv sink: ftruncate");
            fprintf(stderr, "slfm csv sink: errno %d: cannot write %s: %s\n", failure, argv[1], strerror(failure));
            return 3;
        }
        memmove(in, (char *)in + whole, have - whole);
        have -= whole;
    }
    return close(fd) == 0 ? 0 : 1;
}
