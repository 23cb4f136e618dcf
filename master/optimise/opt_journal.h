/* opt_journal.h: the optimiser's evaluation journal, for a resume that is exact.
 *
 * Every analysis (f, g at x) and every derivative evaluation (grad f, the Jacobian's nonzeros at x) that the
 * driver runs is appended to the journal as one checksummed binary record, flushed to the kernel before
 * Ipopt sees the numbers, so a kill -9 at any moment leaves every finished evaluation on file (at most the
 * record being written is torn; it is recognised by its length or checksum and dropped).
 *
 * A resume restarts Ipopt from the journal's start point with the original options and answers its
 * requests from the journal, in order, while each request is the recorded one (same kind, x equal bit for
 * bit). Ipopt is deterministic, so it retraces the interrupted run exactly: the same iterates, multipliers,
 * barrier parameter and limited-memory Hessian, without running an analysis for them. At the first
 * request the journal cannot answer (its end, or a request that differs) the file is cut there and new
 * records are appended. Layout (native byte order, this machine's doubles):
 *   header: "ACSJRNL1", int32 n, m, nnz, then x0 (n doubles), uint64 FNV-1a of all of it
 *   record: uint32 kind (1 values, 2 derivatives), int32 status (0 ok, else evaluation error),
 *           x (n doubles), payload (values: f and g, 1 + m doubles; derivatives: grad and jac, n + nnz),
 *           uint64 FNV-1a of the record's bytes before it
 */
#ifndef OPT_JOURNAL_H
#define OPT_JOURNAL_H

#include <stddef.h>

typedef struct opt_journal opt_journal;

typedef enum { OPT_JOURNAL_VALUES = 1, OPT_JOURNAL_DERIVS = 2 } opt_journal_kind;

/* Creates PATH for a new run starting at x0 (an existing file is replaced). NULL with a message naming
 * the file on failure. */
opt_journal *opt_journal_create(const char *path, int n, int m, int nnz, const double *x0, char *err, size_t err_len);

/* Opens PATH to replay: the header must match n, m and nnz; x0 receives the start point. NULL with a
 * message naming the file and what does not match. */
opt_journal *opt_journal_open(const char *path, int n, int m, int nnz, double *x0, char *err, size_t err_len);

/* While replaying: if the next record is of this kind at exactly this x, copies its status and payload
 * (values: f then g into a, b; derivatives: grad into a, jac into b) and returns 1. Otherwise ends the
 * replay (the file is cut before that record) and returns 0; from then on it always returns 0. */
int opt_journal_replay(opt_journal *j, opt_journal_kind kind, const double *x, int *status, double *a, double *b);

/* Appends a record (a: f or grad; b: g or jac; either may be NULL when the status is an error). 0, or -1
 * with a message. Appending ends a replay. */
int opt_journal_append(opt_journal *j, opt_journal_kind kind, const double *x, int status, const double *a,
                       const double *b, char *err, size_t err_len);

int opt_journal_replaying(const opt_journal *j);
long opt_journal_replayed(const opt_journal *j); /* records answered from the file so far */

void opt_journal_close(opt_journal *j);

#endif
