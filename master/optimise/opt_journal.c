/* opt_journal.c: the evaluation journal (binary records with FNV-1a checksums; replay in order, cut at the
 * first request it cannot answer). */
#define _POSIX_C_SOURCE 200809L
#include "opt_journal.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

#include "fmu_hash.h"

static const char opt_journal_magic[8] = {'A', 'C', 'S', 'J', 'R', 'N', 'L', '1'};

struct opt_journal {
    FILE *f;
    char path[1024];
    int n, m, nnz;
    int replaying;
    long replayed;
    off_t pos;        /* start of the next record */
    double *buf;      /* x, then the larger payload */
};

static size_t opt_journal_payload(const opt_journal *j, opt_journal_kind kind)
{
    return kind == OPT_JOURNAL_VALUES ? 1 + (size_t)j->m : (size_t)j->n + (size_t)j->nnz;
}

static opt_journal *opt_journal_new(const char *path, int n, int m, int nnz, char *err, size_t err_len)
{
    if (!path || n <= 0 || m < 0 || nnz < 0 || strlen(path) >= sizeof ((opt_journal *)0)->path) {
        snprintf(err, err_len, "journal %s: bad arguments", path ? path : "(null)");
        return NULL;
    }
    opt_journal *j = calloc(1, sizeof *j);
    const size_t big = (size_t)n + nnz > 1 + (size_t)m ? (size_t)n + nnz : 1 + (size_t)m;
    if (j) j->buf = malloc(((size_t)n + big) * sizeof *j->buf);
    if (!j || !j->buf) {
        if (j) free(j);
        snprintf(err, err_len, "journal %s: out of memory", path);
        return NULL;
    }
    memcpy(j->path, path, strlen(path) + 1);
    j->n = n, j->m = m, j->nnz = nnz;
    return j;
}

static uint64_t opt_journal_header_hash(int n, int m, int nnz, const double *x0)
{
    const int32_t dims[3] = {n, m, nnz};
    uint64_t h = fmu_fnv1a(FMU_FNV_BASIS, opt_journal_magic, sizeof opt_journal_magic);
    h = fmu_fnv1a(h, dims, sizeof dims);
    return fmu_fnv1a(h, x0, (size_t)n * sizeof *x0);
}

opt_journal *opt_journal_create(const char *path, int n, int m, int nnz, const double *x0, char *err, size_t err_len)
{
    opt_journal *j = opt_journal_new(path, n, m, nnz, err, err_len);
    if (!j) return NULL;
    j->f = fopen(path, "w+b");
    const int32_t dims[3] = {n, m, nnz};
    const uint64_t h = opt_journal_header_hash(n, m, nnz, x0);
    if (!j->f || fwrite(opt_journal_magic, sizeof opt_journal_magic, 1, j->f) != 1 ||
        fwrite(dims, sizeof dims, 1, j->f) != 1 || fwrite(x0, sizeof *x0, (size_t)n, j->f) != (size_t)n ||
        fwrite(&h, sizeof h, 1, j->f) != 1 || fflush(j->f) != 0) {
        snprintf(err, err_len, "journal %s: cannot write: %s", path, strerror(errno));
        opt_journal_close(j);
        return NULL;
    }
    j->pos = ftello(j->f);
    return j;
}

opt_journal *opt_journal_open(const char *path, int n, int m, int nnz, double *x0, char *err, size_t err_len)
{
    opt_journal *j = opt_journal_new(path, n, m, nnz, err, err_len);
    if (!j) return NULL;
    j->f = fopen(path, "r+b");
    if (!j->f) {
        snprintf(err, err_len, "journal %s: cannot open: %s", path, strerror(errno));
        opt_journal_close(j);
        return NULL;
    }
    char magic[sizeof opt_journal_magic];
    int32_t dims[3];
    uint64_t h = 0;
    if (fread(magic, sizeof magic, 1, j->f) != 1 || memcmp(magic, opt_journal_magic, sizeof magic) != 0 ||
        fread(dims, sizeof dims, 1, j->f) != 1) {
        snprintf(err, err_len, "journal %s: not a journal of this version (header \"ACSJRNL1\" missing)", path);
        opt_journal_close(j);
        return NULL;
    }
    if (dims[0] != n || dims[1] != m || dims[2] != nnz) {
        snprintf(err, err_len, "journal %s: header n %d, m %d, nnz %d does not match the problem's %d, %d, %d", path,
                 (int)dims[0], (int)dims[1], (int)dims[2], n, m, nnz);
        opt_journal_close(j);
        return NULL;
    }
    if (fread(x0, sizeof *x0, (size_t)n, j->f) != (size_t)n || fread(&h, sizeof h, 1, j->f) != 1 ||
        h != opt_journal_header_hash(n, m, nnz, x0)) {
        snprintf(err, err_len, "journal %s: the header's start point is torn or corrupt (checksum)", path);
        opt_journal_close(j);
        return NULL;
    }
    j->pos = ftello(j->f);
    j->replaying = 1;
    return j;
}

/* Ends a replay: the file is cut before the record that could not answer, and writing continues there. */
static int opt_journal_end_replay(opt_journal *j)
{
    if (!j->replaying) return 0;
    j->replaying = 0;
    if (fflush(j->f) != 0 || ftruncate(fileno(j->f), j->pos) != 0 || fseeko(j->f, j->pos, SEEK_SET) != 0) return -1;
    return 0;
}

int opt_journal_replay(opt_journal *j, opt_journal_kind kind, const double *x, int *status, double *a, double *b)
{
    if (!j || !j->replaying) return 0;
    const size_t n = (size_t)j->n, np = opt_journal_payload(j, kind);
    uint32_t k = 0;
    int32_t st = 0;
    uint64_t h = 0;
    double *xr = j->buf, *pl = j->buf + n;
    if (fread(&k, sizeof k, 1, j->f) != 1 || k != (uint32_t)kind || fread(&st, sizeof st, 1, j->f) != 1 ||
        fread(xr, sizeof *xr, n, j->f) != n || memcmp(xr, x, n * sizeof *x) != 0 ||
        fread(pl, sizeof *pl, np, j->f) != np || fread(&h, sizeof h, 1, j->f) != 1) {
        opt_journal_end_replay(j);
        return 0;
    }
    uint64_t c = fmu_fnv1a(FMU_FNV_BASIS, &k, sizeof k);
    c = fmu_fnv1a(c, &st, sizeof st);
    c = fmu_fnv1a(c, xr, n * sizeof *xr);
    c = fmu_fnv1a(c, pl, np * sizeof *pl);
    if (c != h) {
        opt_journal_end_replay(j);
        return 0;
    }
    *status = st;
    const size_t na = kind == OPT_JOURNAL_VALUES ? 1 : n;
    if (a) memcpy(a, pl, na * sizeof *a);
    if (b) memcpy(b, pl + na, (np - na) * sizeof *b);
    j->pos = ftello(j->f);
    j->replayed++;
    return 1;
}

/* writes count doubles of v, or zeros when v is NULL, into the file and the running hash */
static int opt_journal_put(opt_journal *j, const double *v, size_t count, uint64_t *h)
{
    static const double zero[64];
    while (count > 0) {
        const size_t c = v ? count : (count < 64 ? count : 64);
        const double *p = v ? v : zero;
        if (fwrite(p, sizeof *p, c, j->f) != c) return -1;
        *h = fmu_fnv1a(*h, p, c * sizeof *p);
        count -= c;
        if (v) v += c;
    }
    return 0;
}

int opt_journal_append(opt_journal *j, opt_journal_kind kind, const double *x, int status, const double *a,
                       const double *b, char *err, size_t err_len)
{
    if (!j) return 0;
    if (opt_journal_end_replay(j) != 0) {
        snprintf(err, err_len, "journal %s: cannot cut the replayed part: %s", j->path, strerror(errno));
        return -1;
    }
    const size_t n = (size_t)j->n, np = opt_journal_payload(j, kind), na = kind == OPT_JOURNAL_VALUES ? 1 : n;
    const uint32_t k = (uint32_t)kind;
    const int32_t st = status;
    uint64_t h = fmu_fnv1a(FMU_FNV_BASIS, &k, sizeof k);
    h = fmu_fnv1a(h, &st, sizeof st);
    int bad = fwrite(&k, sizeof k, 1, j->f) != 1 || fwrite(&st, sizeof st, 1, j->f) != 1 ||
              opt_journal_put(j, x, n, &h) || opt_journal_put(j, a, na, &h) || opt_journal_put(j, b, np - na, &h);
    bad = bad || fwrite(&h, sizeof h, 1, j->f) != 1 || fflush(j->f) != 0;
    if (bad) {
        snprintf(err, err_len, "journal %s: cannot append: %s", j->path, strerror(errno));
        return -1;
    }
    j->pos = ftello(j->f);
    return 0;
}

int opt_journal_replaying(const opt_journal *j)
{
    return j && j->replaying;
}

long opt_journal_replayed(const opt_journal *j)
{
    return j ? j->replayed : 0;
}

void opt_journal_close(opt_journal *j)
{
    if (!j) return;
    if (j->f) fclose(j->f);
    free(j->buf);
    free(j);
}
