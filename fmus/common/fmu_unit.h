/* fmu_unit.h: the small fixed interface through which a physics unit plugs into the shared FMI 2.0 CS layer.
 *
 * A unit (Trim, Mission, Aerodynamics, Structure, or a test unit) is a physics core that knows nothing of
 * FMI, plus a thin adapter that fills in one `fmu_unit` descriptor. The shared layer (fmus/common) owns
 * every fmi2* entry point, the call-sequence state machine, get/set by value reference, start values,
 * logging, FMU state and its serialisation, and the generation of modelDescription.xml from the
 * variable table. The adapter provides only physics: calculate, step, partial derivatives.
 *
 * Memory model. Each instance holds
 *   - `state`: one plain-old-data struct of `state_size` bytes (no pointers). Every FMI variable lives in
 *     it at the byte offset declared in the variable table (double for Real, int for Integer and Boolean).
 *     FMU state get/set/serialise copies exactly these bytes, so everything that must survive a rollback
 *     (parameters, inputs, outputs, internal states, step sensitivities) belongs here.
 *   - `work`: unit-private caches that are NOT part of the FMU state (factorisations, solver memory).
 *     `state_restored` is called after the state bytes were replaced so the unit can invalidate them.
 *
 * Value references are the indices of the variables in the table (0, 1, 2, ... in declaration order),
 * so they are unique across all types. The same table generates modelDescription.xml (committed in
 * modelDescriptions/ and checked against a fresh generation by a test), so C and XML cannot disagree.
 *
 * Ownership: the descriptor is a static const object of the unit; the table is built by the shared
 * layer per instance by calling `describe`; `work` is created by `work_create` and freed by `work_free`.
 */
#ifndef FMU_UNIT_H
#define FMU_UNIT_H

#include <stddef.h>

typedef enum { FMU_OK = 0, FMU_WARNING = 1, FMU_DISCARD = 2, FMU_ERROR = 3, FMU_FATAL = 4 } fmu_status;

typedef enum { FMU_REAL, FMU_INTEGER, FMU_BOOLEAN } fmu_type;

typedef enum {
    FMU_PARAMETER,
    FMU_CALCULATED_PARAMETER,
    FMU_INPUT,
    FMU_OUTPUT,
    FMU_LOCAL,
    FMU_INDEPENDENT
} fmu_causality;

typedef enum { FMU_CONSTANT, FMU_FIXED, FMU_TUNABLE, FMU_DISCRETE, FMU_CONTINUOUS } fmu_variability;

/* FMU_INITIAL_DEFAULT writes no `initial` attribute (the FMI default for the combination applies). */
typedef enum { FMU_INITIAL_DEFAULT, FMU_EXACT, FMU_APPROX, FMU_CALCULATED } fmu_initial;

/* Services the shared layer offers to an adapter during a call. */
typedef struct fmu_env {
    const char *instance_name;
    const char *resource_dir; /* decoded local path of resources/, no trailing slash; may be "" */
    void *opaque;             /* shared layer's instance; adapters must not touch it */
} fmu_env;

/* Logs through the importer's logger callback (never stdout/stderr). `category` must be one of the
 * categories the unit declares (or a shared one: "logStatusWarning", "logStatusError", "logCalls",
 * "logAll"); messages in a category the importer disabled are dropped. */
void fmu_log(const fmu_env *env, fmu_status status, const char *category, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* ---- the variable table, built by the adapter's `describe` ---- */
typedef struct fmu_vars fmu_vars;

/* Adds a variable and returns its value reference (= its index). `name` and `description` are copied.
 * `unit` is a unit name known to the shared unit table (fmu_units.c: "m", "s", "kg", "N", "N.m", "Pa",
 * "rad", "m/s", "kg/s", "kg/m3", "K", "Pa.s", "1/s", "rad/s", "m/s2", "1/N", ...) or NULL for none.
 * `start` is used only when the combination requires or allows a start value (see FMI 2.0 table). */
size_t fmu_add_real(fmu_vars *v, const char *name, size_t offset, fmu_causality c, fmu_variability var,
                    fmu_initial init, double start, const char *unit, const char *description);
size_t fmu_add_integer(fmu_vars *v, const char *name, size_t offset, fmu_causality c, fmu_variability var,
                       fmu_initial init, int start, const char *description);
size_t fmu_add_boolean(fmu_vars *v, const char *name, size_t offset, fmu_causality c, fmu_variability var,
                       fmu_initial init, int start, const char *description);
/* Optional refinements of the last-added or a given variable. min/max are written to the XML and
 * enforced by fmi2SetReal/fmi2SetInteger (a value outside gives fmi2Error naming the variable). */
void fmu_set_range(fmu_vars *v, size_t vr, double min, double max);
void fmu_set_display_unit(fmu_vars *v, size_t vr, const char *display_unit); /* "deg", "kt", "ft", ... */
size_t fmu_vars_count(const fmu_vars *v);

/* ---- the descriptor ---- */
typedef struct fmu_unit {
    const char *model_identifier; /* also the .so name and the FMU name: "Trim" -> Trim.fmu */
    const char *model_name;
    const char *description;
    size_t state_size;            /* sizeof the unit's POD state struct */
    int can_handle_variable_step; /* CoSimulation capability flag */
    double default_start, default_stop, default_step; /* DefaultExperiment */
    const char *const *log_categories; /* unit-specific categories (NULL-terminated), may be NULL */

    /* Declares every variable in value-reference order. Returns 0, or -1 on failure. */
    int (*describe)(fmu_vars *vars);

    /* Optional: create/free unit-private caches. `state` already holds the start values. */
    int (*work_create)(void **work, void *state, const fmu_env *env);
    void (*work_free)(void *work);

    /* Recomputes every output (and calculated parameter) from parameters, inputs and internal states.
     * Called lazily by the shared layer when an output or a derivative is requested after a set, and
     * at fmi2ExitInitializationMode. Must not advance time. */
    fmu_status (*calculate)(void *state, void *work, const fmu_env *env);

    /* Optional, for dynamic units: advances internal states from t to t + h with the inputs held; the
     * shared layer calls `calculate` afterwards when outputs are requested. NULL: static unit (time only). */
    fmu_status (*do_step)(void *state, void *work, double t, double h, const fmu_env *env);

    /* Analytic directional derivatives: dv_unknown[i] = sum_j d(unknown[i])/d(known[j]) dv_known[j].
     * `unknown` are output value references, `known` input value references (validated by the shared
     * layer). Called after `calculate`, so outputs are current. */
    fmu_status (*directional_derivative)(void *state, void *work, const size_t *unknown, size_t n_unknown,
                                         const size_t *known, size_t n_known, const double *dv_known,
                                         double *dv_unknown, const fmu_env *env);

    /* Structural dependency of an output on an input (both value references) for ModelStructure.
     * Must be consistent with directional_derivative: a pair declared independent has zero derivative. */
    int (*depends)(const fmu_vars *vars, size_t output_vr, size_t input_vr);

    /* Optional: called after fmi2SetFMUstate / fmi2DeSerializeFMUstate replaced `state`. */
    void (*state_restored)(void *state, void *work);

    /* Optional: state blobs are trusted only after validation. fmi2DeSerializeFMUstate checks the layer's
     * fields (state machine, times finite, counters) and every declared variable (Integer and Boolean in
     * range, Real parameters and inputs finite and in range) itself, then calls this for the unit's
     * internal fields (indices into arrays, counts, flags, times). Returns 0 if `state` may be used, else
     * -1 with the field and its value in why. Must accept every state the unit itself produces. */
    int (*state_check)(const void *state, char *why, size_t why_len);
} fmu_unit;

/* Each FMU shared library defines exactly one descriptor with this name (hidden visibility). */
extern const fmu_unit fmu_this_unit;

#endif
