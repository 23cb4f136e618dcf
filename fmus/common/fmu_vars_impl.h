/* fmu_vars_impl.h: the variable table behind fmu_vars (private to the shared FMI layer and its XML writer).
 *
 * Invariants after a successful fmu_vars_finish: names unique and non-empty; every offset lies inside the
 * state struct and is aligned for its type; causality/variability/initial is a combination FMI 2.0
 * allows; `initial` holds the effective value (the standard's default where the unit gave none);
 * has_start is set exactly where FMI 2.0 requires a start (initial exact/approx, inputs, constants).
 */
#ifndef FMU_VARS_IMPL_H
#define FMU_VARS_IMPL_H

#include <stdint.h>

#include "fmu_unit.h"

/* Effective initial where none applies (inputs, independent). */
#define FMU_INITIAL_NONE FMU_INITIAL_DEFAULT

typedef struct fmu_var {
    char *name;
    char *description; /* may be NULL */
    size_t offset;     /* bytes into the state struct */
    fmu_type type;
    fmu_causality causality;
    fmu_variability variability;
    fmu_initial initial; /* effective; FMU_INITIAL_NONE for inputs and independent */
    int initial_given;   /* the unit passed an explicit initial (written to the XML) */
    int has_start;
    double start;        /* Integer/Boolean start held exactly as double */
    long unit;           /* index in the unit table, -1 for none */
    const char *display_unit; /* static string from the table, or NULL */
    int has_min, has_max;
    double min, max;
} fmu_var;

struct fmu_vars {
    fmu_var *v;
    size_t n, cap;
    size_t state_size; /* bytes of the unit's state struct, to check offsets */
    char error[512];   /* first error met while describing; "" if none */
};

/* Creates an empty table for a state struct of `state_size` bytes; NULL on allocation failure. */
fmu_vars *fmu_vars_create(size_t state_size);
void fmu_vars_free(fmu_vars **v);
/* Runs unit->describe and checks the table. Returns the table, or NULL with a message in err. */
fmu_vars *fmu_vars_build(const fmu_unit *unit, char *err, size_t err_len);
/* "{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}" (38 chars + NUL): a hash of the model identifier, state size
 * and every attribute of every variable that the XML shows, so XML and binary agree iff tables agree. */
void fmu_vars_guid(const fmu_unit *unit, const fmu_vars *v, char guid[39]);

const char *fmu_causality_str(fmu_causality c);
const char *fmu_variability_str(fmu_variability v);
const char *fmu_initial_str(fmu_initial i);
const char *fmu_type_str(fmu_type t);

#endif
