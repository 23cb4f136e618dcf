/* opt_checkpoint.h: the optimiser's checkpoint file: iterate, barrier parameter and history, as JSON.
 *
 * Written to PATH.tmp-<pid> and renamed over PATH, so a kill at any moment leaves the previous or the new
 * checkpoint complete. Numbers are printed with 17 significant digits: x round-trips bit for bit.
 */
#ifndef OPT_CHECKPOINT_H
#define OPT_CHECKPOINT_H

#include <stddef.h>

#include "opt_ipopt.h"

typedef struct opt_checkpoint {
    int n;                 /* variables */
    double *x;             /* n, the iterate of iteration `iter` */
    double mu;             /* barrier parameter at that iterate */
    int iter;              /* last finished iteration */
    int n_extra;           /* extra history columns */
    opt_iter *hist;        /* n_hist rows, iterations 0..iter */
    int n_hist;
    int best_iter;         /* opt_settings.keep_best: the best feasible iterate so far, -1 none (optional) */
    double *best_x;        /* n, its x (NULL when best_iter < 0) */
} opt_checkpoint;

/* Writes the checkpoint atomically. 0, or -1 with a message naming the file. */
int opt_checkpoint_write(const char *path, const opt_checkpoint *c, char *err, size_t err_len);

/* Reads and checks a checkpoint (every field present, sizes consistent). 0, or -1 with a message naming
 * the file and the field. The caller frees with opt_checkpoint_free. */
int opt_checkpoint_read(const char *path, opt_checkpoint *c, char *err, size_t err_len);

void opt_checkpoint_free(opt_checkpoint *c);

#endif
