/* fuzz_driver.c: the bounded mutation run of a fuzz target in the normal test suite (no libFuzzer needed).
 *
 * Usage: fuzz_<target> CORPUS_DIR ITERATIONS [SEED]. Every corpus file is run as is, then ITERATIONS
 * mutants of random corpus files: bit flips, random bytes, interesting integers (0, -1, -3, 25, 100000,
 * INT_MIN, INT_MAX, NaN and infinity bit patterns), insertions and deletions of byte runs, truncation,
 * and splices of two files. A crash or sanitizer report fails the test; the run prints its count and
 * the seed, so a failure can be replayed. Deterministic for a given seed (xorshift64*).
 */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_target.h"

static unsigned long long fuzz_seed;

static unsigned long long fuzz_rand(void)
{
    fuzz_seed ^= fuzz_seed >> 12;
    fuzz_seed ^= fuzz_seed << 25;
    fuzz_seed ^= fuzz_seed >> 27;
    return fuzz_seed * 2685821657736338717ULL;
}

typedef struct fuzz_input {
    unsigned char *d;
    size_t n;
} fuzz_input;

static const unsigned int fuzz_words[] = {0u, 0xffffffffu, 0xfffffffdu /* -3 */, 25u, 100000u, 0x80000000u,
                                          0x7fffffffu, 0x7ff80000u /* NaN, high word */, 0x7ff00000u /* inf */,
                                          0xfff00000u /* -inf */, 2u, 1u};

/* One mutant of in (malloc'd, at most 2 n + 64 bytes). */
static fuzz_input fuzz_mutate(const fuzz_input *in, const fuzz_input *other)
{
    size_t cap = 2 * in->n + 64;
    fuzz_input m = {malloc(cap), in->n};
    if (!m.d)
        abort();
    memcpy(m.d, in->d, in->n);
    int ops = 1 + (int)(fuzz_rand() % 4);
    for (int k = 0; k < ops; ++k) {
        size_t at = m.n ? fuzz_rand() % m.n : 0;
        switch (fuzz_rand() % 7) {
        case 0: /* bit flip */
            if (m.n)
                m.d[at] ^= (unsigned char)(1u << (fuzz_rand() % 8));
            break;
        case 1: /* random byte */
            if (m.n)
                m.d[at] = (unsigned char)fuzz_rand();
            break;
        case 2: { /* interesting 32-bit word */
            unsigned w = fuzz_words[fuzz_rand() % (sizeof fuzz_words / sizeof *fuzz_words)];
            for (int b = 0; b < 4 && at + (size_t)b < m.n; ++b)
                m.d[at + (size_t)b] = (unsigned char)(w >> (8 * b));
            break;
        }
        case 3: { /* insert a run copied from elsewhere */
            size_t len = 1 + fuzz_rand() % 32, from = m.n ? fuzz_rand() % m.n : 0;
            if (m.n + len > cap || from + len > m.n)
                break;
            memmove(m.d + at + len, m.d + at, m.n - at);
            memmove(m.d + at, m.d + from + (from >= at ? len : 0), len);
            m.n += len;
            break;
        }
        case 4: { /* delete a run */
            size_t len = 1 + fuzz_rand() % 32;
            if (at + len <= m.n) {
                memmove(m.d + at, m.d + at + len, m.n - at - len);
                m.n -= len;
            }
            break;
        }
        case 5: /* truncate */
            m.n = at;
            break;
        default: { /* splice: the tail of another input */
            size_t from = other->n ? fuzz_rand() % other->n : 0, len = other->n - from;
            if (at + len <= cap) {
                memcpy(m.d + at, other->d + from, len);
                m.n = at + len;
            }
        }
        }
    }
    return m;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s CORPUS_DIR ITERATIONS [SEED]\n", argv[0]);
        return 2;
    }
    long iters = strtol(argv[2], NULL, 10);
    fuzz_seed = argc > 3 ? strtoull(argv[3], NULL, 0) : 0x9e3779b97f4a7c15ULL;
    fuzz_input corpus[256];
    int n = 0;
    DIR *d = opendir(argv[1]);
    for (struct dirent *e; d && (e = readdir(d)) && n < 256;) {
        if (e->d_name[0] == '.')
            continue;
        char p[4200];
        snprintf(p, sizeof p, "%s/%s", argv[1], e->d_name);
        FILE *f = fopen(p, "rb");
        if (!f)
            continue;
        fseek(f, 0, SEEK_END);
        long len = ftell(f);
        fseek(f, 0, SEEK_SET);
        corpus[n].d = malloc((size_t)(len > 0 ? len : 1));
        corpus[n].n = corpus[n].d && len > 0 ? fread(corpus[n].d, 1, (size_t)len, f) : 0;
        fclose(f);
        ++n;
    }
    if (d)
        closedir(d);
    if (n == 0) {
        fprintf(stderr, "%s: no corpus files in %s\n", argv[0], argv[1]);
        return 2;
    }
    for (int i = 0; i < n; ++i)
        LLVMFuzzerTestOneInput(corpus[i].d, corpus[i].n);
    for (long k = 0; k < iters; ++k) {
        const fuzz_input *a = &corpus[fuzz_rand() % (unsigned)n], *b = &corpus[fuzz_rand() % (unsigned)n];
        fuzz_input m = fuzz_mutate(a, b);
        LLVMFuzzerTestOneInput(m.d, m.n);
        free(m.d);
    }
    for (int i = 0; i < n; ++i)
        free(corpus[i].d);
    printf("%s: %d corpus inputs and %ld mutants (seed %s), 0 crashes\n", argv[0], n, iters,
           argc > 3 ? argv[3] : "default");
    return 0;
}
