/* mst_fmu.h: the master's importer for any FMI 2.0 Co-Simulation FMU (not only aerocosim's).
 *
 * mst_fmu_load unzips the .fmu into a private temporary directory (removed by mst_fmu_free), parses
 * modelDescription.xml (mst_md.h), dlopens binaries/linux64/<modelIdentifier>.so and resolves every fmi2
 * function. Calls are thin, call-sequence-correct wrappers: each returns the fmi2Status of the call
 * (0 = fmi2OK ... 4 = fmi2Fatal) and, for status >= fmi2Error, reports a message that names the FMU, the
 * function and the status through the callbacks' logger. The FMU's own log messages reach the same
 * logger. No global state: everything hangs off the handle and the callbacks passed in.
 *
 * Ownership: the caller owns the handle (free with mst_fmu_free); the model description and every string
 * it holds belong to the handle; FMU states belong to the handle until freed with mst_fmu_free_state.
 */
#ifndef MST_FMU_H
#define MST_FMU_H

#include <stddef.h>

#include "mst_md.h"

typedef struct mst_fmu mst_fmu;
typedef struct mst_fmu_state mst_fmu_state;

/* Logger for the master and the FMUs it loads. `status` is an fmi2Status value. */
typedef struct mst_callbacks {
    void (*log)(void *user, const char *instance, int status, const char *category, const char *message);
    void *user;
    int debug_logging; /* passed to fmi2Instantiate's loggingOn */
} mst_callbacks;

/* Loads an FMU. Returns NULL on failure with a message in err (naming the file and the problem). */
mst_fmu *mst_fmu_load(const char *fmu_path, const mst_callbacks *cb, char *err, size_t err_len);
/* Terminates (if initialised), frees the instance, dlcloses, removes the temporary directory, frees the
 * handle and sets *f to NULL. Safe on NULL and on *f == NULL. */
void mst_fmu_free(mst_fmu **f);
/* Like mst_fmu_load, but an fmi2 function the binary does not export is no error: its pointer stays NULL
 * (mst_fmu_symbol returns NULL) and a wrapper that needs it returns fmi2Error. For the checker, which
 * reports every missing function. */
mst_fmu *mst_fmu_load_lenient(const char *fmu_path, const mst_callbacks *cb, char *err, size_t err_len);

const mst_md *mst_fmu_md(const mst_fmu *f);
const char *mst_fmu_path(const mst_fmu *f);
/* The unit's own first message logged with status >= fmi2Error since its instantiation or last reset ("" if
 * none; the cause, where the messages that follow are its consequences): for a master's error text after a
 * failed call. */
const char *mst_fmu_first_error(const mst_fmu *f);
const char *mst_fmu_unzip_dir(const mst_fmu *f);
/* Looks up a function pointer by name ("fmi2DoStep"); NULL if absent. For the checker. */
void *mst_fmu_symbol(const mst_fmu *f, const char *fmi2_name);

/* Value reference and type of a variable by name; -1 if unknown (and logs nothing). */
int mst_fmu_vr(const mst_fmu *f, const char *name, unsigned *vr, mst_type *type);

/* Life cycle. instantiate passes the resource location as a file URI of <unzip dir>/resources. */
int mst_fmu_instantiate(mst_fmu *f, const char *instance_name);
int mst_fmu_setup(mst_fmu *f, double t_start, int has_stop, double t_stop);
int mst_fmu_enter_init(mst_fmu *f);
int mst_fmu_exit_init(mst_fmu *f);
int mst_fmu_do_step(mst_fmu *f, double t, double h);
int mst_fmu_terminate(mst_fmu *f);
int mst_fmu_reset(mst_fmu *f);

/* Typed access by value reference. */
int mst_fmu_get_real(mst_fmu *f, const unsigned *vr, size_t n, double *v);
int mst_fmu_set_real(mst_fmu *f, const unsigned *vr, size_t n, const double *v);
int mst_fmu_get_integer(mst_fmu *f, const unsigned *vr, size_t n, int *v);
int mst_fmu_set_integer(mst_fmu *f, const unsigned *vr, size_t n, const int *v);
int mst_fmu_get_boolean(mst_fmu *f, const unsigned *vr, size_t n, int *v);
int mst_fmu_set_boolean(mst_fmu *f, const unsigned *vr, size_t n, const int *v);

/* Strings; the values fmi2GetString returns belong to the FMU and stay valid until its next call. */
int mst_fmu_get_string(mst_fmu *f, const unsigned *vr, size_t n, const char **v);
int mst_fmu_set_string(mst_fmu *f, const unsigned *vr, size_t n, const char *const *v);

/* fmi2GetRealStatus / fmi2GetBooleanStatus for an fmi2StatusKind (fmi2LastSuccessfulTime = 2, fmi2Terminated
 * = 3); callable while stepping (after a step returned fmi2Discard) and when terminated. */
int mst_fmu_get_real_status(mst_fmu *f, int kind, double *v);
int mst_fmu_get_boolean_status(mst_fmu *f, int kind, int *v);

/* By name, any numeric type (Integer/Boolean converted to and from double). An unknown name returns
 * fmi2Error (3) with a message naming it. */
int mst_fmu_get_by_name(mst_fmu *f, const char *name, double *v);
int mst_fmu_set_by_name(mst_fmu *f, const char *name, double v);

/* fmi2GetDirectionalDerivative. */
int mst_fmu_dirder(mst_fmu *f, const unsigned *unknown, size_t n_unknown, const unsigned *known, size_t n_known,
                   const double *dv_known, double *dv_unknown);

/* FMU state: get (allocates a new state, or updates *s if not NULL), set, free; and serialisation. */
int mst_fmu_get_state(mst_fmu *f, mst_fmu_state **s);
int mst_fmu_set_state(mst_fmu *f, const mst_fmu_state *s);
void mst_fmu_free_state(mst_fmu *f, mst_fmu_state **s);
int mst_fmu_serialize_state(mst_fmu *f, const mst_fmu_state *s, unsigned char **bytes, size_t *n); /* malloc'd */
int mst_fmu_deserialize_state(mst_fmu *f, const unsigned char *bytes, size_t n, mst_fmu_state **s);

#endif
