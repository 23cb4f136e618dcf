/* fmu_instance.h: one FMU instance of the shared FMI 2.0 CS layer (private to fmus/common).
 *
 * State machine (FMI 2.0 section 4.2.4): every fmi2 function has a bit mask of the states it may be
 * called in (FMU_MASK_* in fmu_fmi2.c); a call outside it returns fmi2Error and logs
 * "<function>: illegal call sequence" without changing the state. Argument errors (NULL, unknown value
 * reference, wrong type, out of range) likewise return fmi2Error and leave the state as it was, so an
 * importer can report and go on; only a failure of the unit itself (calculate or do_step returning
 * FMU_ERROR / FMU_FATAL) moves the instance to the error / fatal state.
 *
 * Time invariant: time = t_base + n_cur * h_cur, where (t_base, h_cur) change only when a step of a
 * different size is taken, so a run of equal steps accumulates no rounding (no repeated t += h).
 */
#ifndef FMU_INSTANCE_H
#define FMU_INSTANCE_H

#include <stdint.h>

#include "fmi2_functions.h"
#include "fmu_unit.h"
#include "fmu_vars_impl.h"

enum {
    FMU_S_START = 1 << 0,
    FMU_S_INSTANTIATED = 1 << 1,
    FMU_S_INIT = 1 << 2,
    FMU_S_STEP_COMPLETE = 1 << 3,
    FMU_S_STEP_IN_PROGRESS = 1 << 4, /* never entered: doStep is synchronous */
    FMU_S_STEP_FAILED = 1 << 5,
    FMU_S_STEP_CANCELED = 1 << 6,    /* never entered: no asynchronous steps to cancel */
    FMU_S_TERMINATED = 1 << 7,
    FMU_S_ERROR = 1 << 8,
    FMU_S_FATAL = 1 << 9
};

/* The layer's part of an FMU state. All fields 8 bytes wide (no padding), serialised field by field. */
typedef struct fmu_layer_state {
    int64_t fsm;           /* one FMU_S_* bit */
    int64_t dirty;         /* outputs stale since the last set / step */
    int64_t has_stop;
    int64_t n_cur;         /* steps of size h_cur taken since t_base */
    uint64_t n_total;      /* accepted steps since initialisation */
    double t_start, t_stop; /* s */
    double t_base, h_cur;  /* s */
    double t_last_ok;      /* s, end of the last successful step (fmi2LastSuccessfulTime) */
} fmu_layer_state;
#define FMU_LAYER_STATE_FIELDS 10

/* Logging categories: the four shared ones first, then the unit's. */
#define FMU_CAT_WARNING 0
#define FMU_CAT_ERROR 1
#define FMU_CAT_CALLS 2
#define FMU_CAT_ALL 3
#define FMU_N_SHARED_CATS 4

typedef struct fmu_instance {
    uint64_t magic;        /* FMU_INSTANCE_MAGIC while alive, to reject foreign pointers early */
    const fmu_unit *unit;
    fmu_vars *vars;
    char guid[39];
    char *instance_name;
    char *resource_dir;
    fmi2CallbackLogger logger;
    fmi2ComponentEnvironment log_env; /* handed back unchanged in every logger call */
    int logging_on;
    size_t n_cats;
    const char **cat_names; /* borrowed: shared static names and the unit's static array */
    int *cat_on;
    fmu_env env;
    void *state; /* unit->state_size bytes */
    void *work;
    fmu_layer_state ls;
} fmu_instance;

#define FMU_INSTANCE_MAGIC 0x41435346554d4931ULL /* "ACSFUMI1" */

/* Shared category names, in FMU_CAT_* order. */
extern const char *const fmu_shared_categories[FMU_N_SHARED_CATS];
/* Their descriptions for the XML. */
extern const char *const fmu_shared_category_descriptions[FMU_N_SHARED_CATS];

/* Logs a layer message. Status >= fmi2Warning goes to logStatusError/logStatusWarning, others to `cat`. */
void fmu_inst_log(fmu_instance *in, fmi2Status status, int cat, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
/* Category table set-up at instantiate; 0 or -1 (out of memory). */
int fmu_inst_init_categories(fmu_instance *in, int logging_on);

/* Returns nonzero if `c` is a live instance allowed to call `fname` in its state; else logs and returns 0. */
int fmu_inst_allowed(fmu_instance *in, const char *fname, int mask);

/* Runs unit->calculate if outputs are stale; maps FMU_ERROR/FATAL to the error/fatal state. */
fmi2Status fmu_inst_update(fmu_instance *in, const char *fname);
/* Writes every start value into the zeroed state struct. */
void fmu_inst_apply_starts(fmu_instance *in);

/* Decodes a file URI (file:///p, file:/p, file://localhost/p, percent-encoded) into a path without a
 * trailing slash. Returns a malloc'd string, or NULL with a message in err. */
char *fmu_uri_to_path(const char *uri, char *err, size_t err_len);

#endif
