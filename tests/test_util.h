/* test_util.h: the few assertion macros every aerocosim test uses; each check states its tolerance.
 *
 * A test program calls the macros, then returns test_summary() from main: it prints
 * "N passed, N failed" and returns non-zero if anything failed, so ctest sees the result.
 */
#ifndef TEST_UTIL_H
#define TEST_UTIL_H

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int test_n_pass = 0, test_n_fail = 0;

/* |a - b| <= rtol * max(|b|, floor) : relative with an absolute floor for values near zero. */
#define CHECK_REL(a, b, rtol, floor_, what)                                                                 \
    do {                                                                                                   \
        double a_ = (a), b_ = (b), s_ = fabs(b_) > (floor_) ? fabs(b_) : (floor_);                         \
        if (!(fabs(a_ - b_) <= (rtol) * s_)) {                                                             \
            printf("FAIL %s:%d %s: got %.12g expected %.12g (rel err %.3g > %.3g)\n", __FILE__, __LINE__, \
                   what, a_, b_, fabs(a_ - b_) / s_, (double)(rtol));                                      \
            ++test_n_fail;                                                                                 \
        } else                                                                                             \
            ++test_n_pass;                                                                                 \
    } while (0)

#define CHECK_ABS(a, b, atol, what)                                                                         \
    do {                                                                                                   \
        double a_ = (a), b_ = (b);                                                                         \
        if (!(fabs(a_ - b_) <= (atol))) {                                                                  \
            printf("FAIL %s:%d %s: got %.12g expected %.12g (abs err %.3g > %.3g)\n", __FILE__, __LINE__, \
                   what, a_, b_, fabs(a_ - b_), (double)(atol));                                           \
            ++test_n_fail;                                                                                 \
        } else                                                                                             \
            ++test_n_pass;                                                                                 \
    } while (0)

#define CHECK(cond, what)                                                              \
    do {                                                                               \
        if (!(cond)) {                                                                 \
            printf("FAIL %s:%d %s: condition '%s' false\n", __FILE__, __LINE__, what, #cond); \
            ++test_n_fail;                                                             \
        } else                                                                         \
            ++test_n_pass;                                                             \
    } while (0)

static inline int test_summary(void)
{
    printf("%d passed, %d failed\n", test_n_pass, test_n_fail);
    return (test_n_fail == 0 && test_n_pass > 0) ? 0 : 1;
}

/* Deterministic pseudo-random numbers in [-1, 1) for random seeds (xorshift64*). */
static inline double test_rand(unsigned long long *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    unsigned long long r = *s * 2685821657736338717ULL;
    return (double)(r >> 11) / 4503599627370496.0 - 1.0;
}

/* The whole file as a NUL-terminated malloc'd string (the caller frees), or NULL if it cannot be opened.
 * A short read gives the empty string, so a truncated file is never taken for a complete one. */
static inline char *test_read_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (b && fread(b, 1, (size_t)n, f) != (size_t)n)
        n = 0;
    if (b)
        b[n] = '\0';
    fclose(f);
    return b;
}

/* How many entries beside path (in its folder) are named <base name of path><after>...: for example the
 * temporary siblings "DIR.tmp-*" of a result folder (after ".tmp") or anything "DIR.*" (after "."). */
static inline int test_siblings(const char *path, const char *after)
{
    char parent[2048];
    snprintf(parent, sizeof parent, "%s", path);
    char *s = strrchr(parent, '/');
    const char *base = s ? s + 1 : path;
    char pre[2100];
    snprintf(pre, sizeof pre, "%s%s", base, after);
    if (s) *s = '\0';
    DIR *d = opendir(s ? parent : ".");
    int n = 0;
    struct dirent *e;
    while (d && (e = readdir(d)))
        if (!strncmp(e->d_name, pre, strlen(pre))) ++n;
    if (d) closedir(d);
    return n;
}

#endif
