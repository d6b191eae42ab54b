/* The CSV sink: reads frames on standard input and appends them as CSV lines to a file. Usage:
 * _csv_sink FILE COLUMNS (built and started by orchestrator/results/recorder.py; the header is
 * already in FILE; orchestrator/results/csv_sink.py is the same program in Python). Built with
 * -DSLFM_CSV_LIBRARY it is instead the shared library of slfm_format_rows, with which the recorder
 * formats rows itself while this process is behind, so that both cores share the formatting.
 *
 * A frame is an 8-byte little-endian header, the payload's length in bytes with bit 63 set for
 * text, then the payload: rows of COLUMNS little-endian doubles, or whole CSV lines to copy.
 *
 * _csv_sink FILE COLUMNS RING_BYTES RING_FD ACK_FD: the payloads may instead be in a ring of
 * RING_BYTES shared with the recorder (mapped from RING_FD; a header with bit 62 set, the payload
 * not in the pipe), so that no payload is copied into the pipe and out of it again. Each payload
 * starts at the next multiple of 8 after the previous one, or at the ring's start if the header has
 * bit 61 set. After each frame (in the ring or not) this writes the count of ring bytes it is done
 * with (8 bytes, the skipped ones included) to ACK_FD, so that the recorder knows which bytes it
 * may overwrite, how far behind this is, and when the CSV is complete (it need not wait for this
 * process to exit, which takes longer).
 *
 * It ignores SIGINT and SIGTERM (a Ctrl-C reaches the whole process group) and ends when its input
 * closes, so whatever the simulation sent is on disk even if the simulation was killed: of a frame
 * cut short, the whole rows (or lines) that arrived.
 *
 * Python's repr costs ~0.6 us per value, as much as a whole co-simulation step per 27-column row,
 * more than a Python sink can keep up with. This file gives the same text in 25-30 ns (CPU per value
 * of the compiled paper loop's 30-value rows: a row costs about one and a half steps of the native
 * loop, which is why the recorder shares the work): the shortest decimal that reads back to the same double, the closest one if there are several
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
#include <stdint.h>
#include <math.h>
#include <signal.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "csv_powers.h"

__extension__ typedef unsigned __int128 u128; /* gcc and clang on 64-bit targets */
typedef unsigned long long u64;

#define MAX_TEXT 32 /* longest value text (24) with room to spare */
#define TEXT_SLACK 64 /* after a buffer's last text: render's fixed-length copies write up to 34 bytes from a value's start */
#define READ_BYTES (1 << 18) /* per read: a few of the recorder's chunks, so that what waits in the pipe shows how far behind this is */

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

/* Eight decimal digits of v < 10^8 as ASCII, most significant first, in one 64-bit word (a little-
 * endian store puts its lowest byte first): the halves, quarters and single digits are split in
 * parallel lanes, each quotient a multiply and shift that is exact in its range (10486 / 2^20 for
 * x / 100 below 10^4, 103 / 2^10 for x / 10 below 100), without a table lookup. */
static u64 eight_digits(unsigned v) {
    u64 x = (u64)(v / 10000) | (u64)(v % 10000) << 32;
    u64 hundreds = (x * 10486 >> 20) & 0x0000007F0000007FULL;
    x = hundreds | (x - hundreds * 100) << 16;
    u64 tens = (x * 103 >> 10) & 0x000F000F000F000FULL;
    return (tens | (x - tens * 10) << 8) | 0x3030303030303030ULL;
}

/* The 17 digits of x < 10^17, zero-padded, at digits[0..17). */
static void write_seventeen(char *digits, u64 x) {
    u64 high = x / 100000000ULL, low, high8;
    unsigned first = (unsigned)(high / 100000000ULL);
    digits[0] = (char)('0' + first);
    high8 = eight_digits((unsigned)(high - (u64)first * 100000000ULL));
    low = eight_digits((unsigned)(x - high * 100000000ULL));
    memcpy(digits + 1, &high8, 8);
    memcpy(digits + 9, &low, 8);
}

/* Lay out the n significant digits at `d` (n >= 1, no trailing zero unless it is 0) times 10^exp10
 * like repr. Every copy has a fixed length, so it compiles to moves, not calls: they may write past
 * the text's end, into the room format_rows keeps after it. */
static size_t render(char *out, int negative, const char *d, int n, int exp10) {
    char *p = out;
    if (negative) *p++ = '-';
    if (exp10 >= -4 && exp10 < 16) {
        if (exp10 < 0) {
            memcpy(p, "0.000000", 8); /* "0." and -exp10 - 1 zeros */
            p += 1 - exp10;
            memcpy(p, d, 17);
            p += n;
        } else if (n <= exp10 + 1) { /* an integer: its digits, zeros, ".0" */
            memcpy(p, d, 17);
            p += n;
            for (int i = n; i <= exp10; i++) *p++ = '0';
            memcpy(p, ".0", 2);
            p += 2;
        } else {
            memcpy(p, d, 16);
            p[exp10 + 1] = '.';
            memcpy(p + exp10 + 2, d + exp10 + 1, 16);
            p += n + 1;
        }
        return (size_t)(p - out);
    }
    p[0] = d[0];
    p[1] = '.';
    memcpy(p + 2, d + 1, 16);
    p += n > 1 ? n + 1 : 1;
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

/* floor(cp * G / 2^128), with its lowest bit set if that is not an integer (round to odd); cp comes
 * shifted left so that the floor is the product's top word, without a shift of variable length.
 * The product with G is 192 bits wide; its lowest 64 are left out of the inexact test because
 * they hold G's rounding-up error (cp * 1 < 2^61), which never carries out of them when the
 * exact product is an integer, and a non-integer's fraction always shows above them (Schubfach). */
static u64 round_to_odd(u64 cp, int index) {
    u128 low = (u128)cp * G_LO[index];
    u128 mid = (u128)cp * G_HI[index] + (low >> 64);
    return (u64)(mid >> 64) | (u64)((u64)mid != 0);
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
    int h = q + BETA[index] + 3; /* 3..6: cb << h < 2^61 */
    u64 vb = round_to_odd(cb << h, index), vbl = round_to_odd(cbl << h, index);
    u64 vbr = round_to_odd(cbr << h, index);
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
    char padded[40] = {0}; /* 17 digits, and room for render's fixed-length reads (up to 33 bytes) */
    write_seventeen(padded, digits);
    return render(out, negative, padded + 17 - n, n, exp10 + n - 1);
}

/* n values (whole rows) as rows of `columns` comma-separated fields, each row ending in '\n'; `out`
 * holds MAX_TEXT bytes per value and TEXT_SLACK more. Returns the number of bytes written. */
static size_t format_rows(const double *values, size_t n, size_t columns, char *out) {
    char *p = out;
    for (size_t i = 0; i < n; i += columns) { /* whole rows: n is a multiple of columns */
        for (size_t j = 0; j < columns; j++) {
            p += format_value(p, values[i + j]);
            *p++ = ',';
        }
        p[-1] = '\n';
    }
    return (size_t)(p - out);
}

#ifdef SLFM_CSV_LIBRARY
/* The recorder's entry: the text of n values (whole rows) into out, which holds
 * slfm_text_bytes(n) bytes; returns its length. */
size_t slfm_format_rows(const double *values, size_t n, size_t columns, char *out) {
    return format_rows(values, n, columns, out);
}

size_t slfm_text_bytes(size_t n) { return n * MAX_TEXT + TEXT_SLACK; }
#else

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

#define TEXT_FLAG (1ULL << 63)
#define RING_FLAG (1ULL << 62)
#define WRAP_FLAG (1ULL << 61)
#define FLAGS (TEXT_FLAG | RING_FLAG | WRAP_FLAG)
#define FRAME_MAX (1ULL << 40) /* bytes of one frame's payload: far more than a recorder's chunk */
#define RING_MAX (1ULL << 26) /* bytes: the recorder's rings are 16 MB at most */

/* What is left of the frame being read, and its kind. */
typedef struct {
    u64 left;
    int text;
} Frame;

/* The payload bytes of at[0..n) that can be handled now: whole rows, or whole lines. */
static size_t ready(const Frame *f, const char *at, size_t n, size_t row) {
    if (n > f->left) n = (size_t)f->left;
    return f->text ? whole_lines(at, n) : n - n % row;
}

/* The ring shared with the recorder, and how far this process is through it. */
typedef struct {
    const char *base;
    u64 bytes;
    u64 done; /* ring bytes consumed since the start, the skipped ones included */
    int acks; /* where to say so */
} Ring;

/* Append text (whole lines) to the file: 0, or the exit code after a failed write, which cuts the file back to
 * its last whole line (every line that fitted stays), so what is there is a readable CSV. */
static int append(int fd, const char *path, const char *text, size_t length) {
    off_t kept = lseek(fd, 0, SEEK_END);
    size_t done;
    if (write_all(fd, text, length, &done) == 0) return 0;
    int failure = errno;
    off_t keep = kept + (off_t)whole_lines(text, done);
    if (kept >= 0 && ftruncate(fd, keep) != 0) perror("slfm csv sink: ftruncate");
    fprintf(stderr, "slfm csv sink: errno %d: cannot write %s: %s\n", failure, path, strerror(failure));
    return 3;
}

/* Say that a frame is written and how far this is through the ring. A recorder that is gone (killed) reads
 * no more: then this stops saying so and goes on writing what it was sent, which is complete in the ring. */
static void acknowledge(Ring *ring) {
    u64 done = ring->done;
    if (ring->acks >= 0 && write(ring->acks, &done, sizeof done) != (ssize_t)sizeof done) ring->acks = -1;
}

/* A frame whose payload of `length` bytes is in the ring: append it, then acknowledge it. */
static int ring_frame(Ring *ring, u64 header, u64 length, int fd, const char *path, size_t columns, char *out) {
    u64 at = (ring->done + 7) & ~7ULL, offset = at % ring->bytes;
    if (header & WRAP_FLAG) {
        at += ring->bytes - offset;
        offset = 0;
    }
    if (length > ring->bytes - offset) {
        fprintf(stderr, "slfm csv sink: a frame of %llu bytes at %llu: past the ring's end (%llu bytes)\n",
                length, offset, ring->bytes);
        return 2;
    }
    const char *payload = ring->base + offset;
    int code = header & TEXT_FLAG ? append(fd, path, payload, (size_t)length)
                                  : append(fd, path, out, format_rows((const double *)(const void *)payload,
                                                                      (size_t)length / 8, columns, out));
    if (code) return code;
    ring->done = at + length;
    acknowledge(ring);
    return 0;
}

/* A non-negative integer argument up to `most`, or -1. */
static long long number(const char *text, unsigned long long most) {
    char *end = NULL;
    errno = 0;
    unsigned long long n = strtoull(text, &end, 10);
    return *text >= '0' && *text <= '9' && *end == '\0' && errno == 0 && n <= most ? (long long)n : -1;
}

int main(int argc, char **argv) {
    long long columns = argc == 3 || argc == 6 ? number(argv[2], 1000000) : -1;
    long long ring_bytes = argc == 6 ? number(argv[3], RING_MAX) : 0;
    long long ring_fd = argc == 6 ? number(argv[4], 1 << 20) : 0, acks = argc == 6 ? number(argv[5], 1 << 20) : 0;
    if (columns <= 0 || ring_bytes < 0 || ring_fd < 0 || acks < 0 ||
        (argc == 6 && (ring_bytes < 8 * columns || ring_bytes % 8))) {
        fprintf(stderr, "usage: %s FILE COLUMNS [RING_BYTES RING_FD ACK_FD] (COLUMNS a positive integer; RING_BYTES "
                        "a multiple of 8 that holds a row)\n",
                argv[0]);
        return 2;
    }
    signal(SIGINT, SIG_IGN);
    signal(SIGTERM, SIG_IGN);
    signal(SIGXFSZ, SIG_IGN); /* past a file-size limit write() then fails with EFBIG, and the file is cut back */
    signal(SIGPIPE, SIG_IGN); /* an acknowledgement to a recorder that is gone fails with EPIPE instead */
    yield_to_the_simulation();
    Ring ring = {NULL, (u64)ring_bytes, 0, (int)acks};
    if (ring_bytes) {
#ifdef MAP_POPULATE
        int populate = MAP_POPULATE; /* the pages mapped at once, not one fault each */
#else
        int populate = 0;
#endif
        struct stat shared;
        if (fstat((int)ring_fd, &shared) != 0 || shared.st_size < ring_bytes) {
            fprintf(stderr, "slfm csv sink: descriptor %lld is no ring of %lld bytes\n", ring_fd, ring_bytes);
            return 2;
        }
        void *base = mmap(NULL, (size_t)ring_bytes, PROT_READ, MAP_SHARED | populate, (int)ring_fd, 0);
        if (base == MAP_FAILED) {
            fprintf(stderr, "slfm csv sink: cannot map the ring: %s\n", strerror(errno));
            return 1;
        }
        ring.base = base;
    }
    int fd = open(argv[1], O_WRONLY | O_APPEND);
    if (fd < 0) {
        fprintf(stderr, "slfm csv sink: cannot open %s: %s\n", argv[1], strerror(errno));
        return 1;
    }
    /* room for one read (at least one whole line of text with its header), and the text of its values or of a
     * ring's worth of rows */
    size_t row = 8 * (size_t)columns, cap = (READ_BYTES > columns * MAX_TEXT ? READ_BYTES : columns * MAX_TEXT) + 8;
    size_t rows = (size_t)(ring_bytes / row), have = 0;
    size_t most = cap / 8 > rows * (size_t)columns ? cap / 8 : rows * (size_t)columns;
    char *in = malloc(cap);
    double *values = malloc(cap);
    char *out = malloc(most * MAX_TEXT + TEXT_SLACK);
    if (!in || !values || !out) {
        fprintf(stderr, "slfm csv sink: out of memory\n");
        return 1;
    }
    Frame frame = {0, 0};
    for (;;) {
        ssize_t r = read(0, in + have, cap - have);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) break; /* end of input (or a broken pipe): every whole row is written */
        have += (size_t)r;
        size_t at = 0;
        for (;;) {
            if (frame.left == 0) {
                if (have - at < 8) break;
                u64 header;
                memcpy(&header, in + at, 8);
                at += 8;
                u64 length = header & ~FLAGS;
                int text = (header & TEXT_FLAG) != 0, in_ring = (header & RING_FLAG) != 0;
                if (length == 0 || length > FRAME_MAX || (!text && length % row) || (in_ring && !ring.base) ||
                    (header & WRAP_FLAG && !in_ring)) {
                    fprintf(stderr, "slfm csv sink: a frame header of %llu bytes of %s%s: not a frame of %lld columns\n",
                            length, text ? "text" : "rows", in_ring ? " in a ring" : "", columns);
                    return 2;
                }
                if (in_ring) {
                    int code = ring_frame(&ring, header, length, fd, argv[1], (size_t)columns, out);
                    if (code) return code;
                    continue;
                }
                frame.text = text;
                frame.left = length;
            }
            size_t n = ready(&frame, in + at, have - at, row);
            if (n == 0) break;
            const char *text = in + at;
            size_t length = n;
            if (!frame.text) { /* copied out: the doubles of a read need not be aligned */
                memcpy(values, in + at, n);
                text = out;
                length = format_rows(values, n / 8, columns, out);
            }
            int code = append(fd, argv[1], text, length);
            if (code) return code;
            at += n;
            frame.left -= n;
            if (frame.left == 0 && ring.base) acknowledge(&ring);
        }
        memmove(in, in + at, have - at);
        have -= at;
    }
    return close(fd) == 0 ? 0 : 1;
}
#endif
