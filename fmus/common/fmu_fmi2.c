/* fmu_fmi2.c: the FMI 2.0 Co-Simulation entry points of every aerocosim unit: life cycle, get/set, doStep,
 * status queries and directional derivatives (FMU state functions are in fmu_state.c, logging in fmu_log.c).
 *
 * Set rules (FMI 2.0 section 2.2.7 and the CS state machine of section 4.2.4):
 *   instantiated:        variables with initial exact or approx, and inputs;
 *   initializationMode:  variables with initial exact, and inputs;
 *   stepComplete:        inputs and tunable parameters;
 * never constants, calculated parameters or anything with initial calculated (outputs, locals).
 * Get of a variable the unit computes (output, calculated parameter, local) and
 * fmi2GetDirectionalDerivative run unit->calculate first when a set or a step made outputs stale.
 * Directional derivatives: unknowns are Real outputs (and, in initialization mode, calculated parameters,
 * which are InitialUnknowns and by FMI 2.0 cannot depend on inputs, so their rows are zero); knowns are
 * Real inputs (FMI 2.0 CS allows derivatives w.r.t. inputs only, as DESIGN.md says).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmu_instance.h"

#define M_LIVE                                                                                              \
    (FMU_S_INSTANTIATED | FMU_S_INIT | FMU_S_STEP_COMPLETE | FMU_S_STEP_FAILED | FMU_S_STEP_CANCELED |       \
     FMU_S_TERMINATED | FMU_S_ERROR)
#define M_GET (FMU_S_INIT | FMU_S_STEP_COMPLETE | FMU_S_STEP_FAILED | FMU_S_STEP_CANCELED | FMU_S_TERMINATED | FMU_S_ERROR)
#define M_SET (FMU_S_INSTANTIATED | FMU_S_INIT | FMU_S_STEP_COMPLETE)
#define M_STATUS (FMU_S_STEP_COMPLETE | FMU_S_STEP_IN_PROGRESS | FMU_S_STEP_FAILED | FMU_S_TERMINATED)

static const char *fsm_name(int64_t s)
{
    switch (s) {
    case FMU_S_START: return "start";
    case FMU_S_INSTANTIATED: return "instantiated";
    case FMU_S_INIT: return "initializationMode";
    case FMU_S_STEP_COMPLETE: return "stepComplete";
    case FMU_S_STEP_IN_PROGRESS: return "stepInProgress";
    case FMU_S_STEP_FAILED: return "stepFailed";
    case FMU_S_STEP_CANCELED: return "stepCanceled";
    case FMU_S_TERMINATED: return "terminated";
    case FMU_S_ERROR: return "error";
    case FMU_S_FATAL: return "fatal";
    default: return "?";
    }
}

int fmu_inst_allowed(fmu_instance *in, const char *fname, int mask)
{
    if (!in || in->magic != FMU_INSTANCE_MAGIC)
        return 0; /* NULL or freed component: nobody to log to */
    if (!(in->ls.fsm & mask)) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: illegal call sequence (instance is in state %s)", fname,
                     fsm_name(in->ls.fsm));
        return 0;
    }
    return 1;
}

static double inst_time(const fmu_instance *in) { return in->ls.t_base + (double)in->ls.n_cur * in->ls.h_cur; }

fmi2Status fmu_inst_update(fmu_instance *in, const char *fname)
{
    if (!in->ls.dirty || !in->unit->calculate)
        return fmi2OK;
    fmu_status st = in->unit->calculate(in->state, in->work, &in->env);
    switch (st) {
    case FMU_OK: in->ls.dirty = 0; return fmi2OK;
    case FMU_WARNING: in->ls.dirty = 0; return fmi2Warning;
    case FMU_DISCARD:
        fmu_inst_log(in, fmi2Warning, FMU_CAT_WARNING, "%s: %s could not compute its outputs (discard)", fname,
                     in->unit->model_identifier);
        return fmi2Discard;
    case FMU_FATAL:
        in->ls.fsm = FMU_S_FATAL;
        fmu_inst_log(in, fmi2Fatal, FMU_CAT_ERROR, "%s: %s failed fatally computing its outputs", fname,
                     in->unit->model_identifier);
        return fmi2Fatal;
    default:
        in->ls.fsm = FMU_S_ERROR;
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: %s failed computing its outputs; instance is now in state error",
                     fname, in->unit->model_identifier);
        return fmi2Error;
    }
}

void fmu_inst_apply_starts(fmu_instance *in)
{
    memset(in->state, 0, in->unit->state_size);
    for (size_t i = 0; i < in->vars->n; ++i) {
        const fmu_var *x = &in->vars->v[i];
        if (!x->has_start)
            continue;
        char *p = (char *)in->state + x->offset;
        if (x->type == FMU_REAL)
            memcpy(p, &x->start, sizeof(double));
        else {
            int iv = (int)x->start;
            memcpy(p, &iv, sizeof(int));
        }
    }
}

static void reset_layer_state(fmu_instance *in)
{
    memset(&in->ls, 0, sizeof in->ls);
    in->ls.fsm = FMU_S_INSTANTIATED;
    in->ls.dirty = 1;
}

static void free_instance(fmu_instance *in)
{
    if (in->work && in->unit->work_free)
        in->unit->work_free(in->work);
    fmu_vars_free(&in->vars);
    free(in->state);
    free(in->instance_name);
    free(in->resource_dir);
    free(in->cat_names);
    free(in->cat_on);
    in->magic = 0;
    free(in);
}

static char *dup_str(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    (void)visible;
    if (!functions || !functions->logger)
        return NULL; /* FMI 2.0 requires a logger; without one no error could ever be reported */
    const fmu_unit *unit = &fmu_this_unit;
    fmu_instance *in = calloc(1, sizeof *in);
    if (!in) {
        functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "logStatusError",
                          "fmi2Instantiate: out of memory");
        return NULL;
    }
    in->magic = FMU_INSTANCE_MAGIC;
    in->unit = unit;
    in->logger = functions->logger;
    in->log_env = functions->componentEnvironment;
    in->instance_name = dup_str(instanceName ? instanceName : "");
    char err[640];
    if (!in->instance_name || fmu_inst_init_categories(in, loggingOn) != 0) {
        functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "logStatusError",
                          "fmi2Instantiate: out of memory");
        goto fail;
    }
    if (!instanceName || !instanceName[0]) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "fmi2Instantiate: instanceName must be a non-empty string");
        goto fail;
    }
    if (fmuType != fmi2CoSimulation) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR,
                     "fmi2Instantiate: fmuType %d is not fmi2CoSimulation (%d): %s implements Co-Simulation only",
                     (int)fmuType, (int)fmi2CoSimulation, unit->model_identifier);
        goto fail;
    }
    in->vars = fmu_vars_build(unit, err, sizeof err);
    if (!in->vars) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "fmi2Instantiate: %s", err);
        goto fail;
    }
    fmu_vars_guid(unit, in->vars, in->guid);
    if (!fmuGUID || strcmp(fmuGUID, in->guid) != 0) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR,
                     "fmi2Instantiate: GUID '%s' does not match %s's GUID '%s' (modelDescription.xml and binary differ)",
                     fmuGUID ? fmuGUID : "(null)", unit->model_identifier, in->guid);
        goto fail;
    }
    if (!fmuResourceLocation) {
        in->resource_dir = dup_str("");
    } else {
        in->resource_dir = fmu_uri_to_path(fmuResourceLocation, err, sizeof err);
        if (!in->resource_dir) {
            fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "fmi2Instantiate: %s", err);
            goto fail;
        }
    }
    in->state = calloc(1, unit->state_size ? unit->state_size : 1);
    if (!in->resource_dir || !in->state) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "fmi2Instantiate: out of memory");
        goto fail;
    }
    in->env.instance_name = in->instance_name;
    in->env.resource_dir = in->resource_dir;
    in->env.opaque = in;
    fmu_inst_apply_starts(in);
    reset_layer_state(in);
    if (unit->work_create && unit->work_create(&in->work, in->state, &in->env) != 0) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "fmi2Instantiate: %s could not create its work data",
                     unit->model_identifier);
        in->work = NULL; /* a failed create owns nothing */
        goto fail;
    }
    fmu_inst_log(in, fmi2OK, FMU_CAT_CALLS, "fmi2Instantiate: instance '%s' of %s, GUID %s, resource dir '%s'",
                 in->instance_name, unit->model_identifier, in->guid, in->resource_dir);
    return in;
fail:
    free_instance(in);
    return NULL;
}

void fmi2FreeInstance(fmi2Component c)
{
    fmu_instance *in = c;
    if (!in || in->magic != FMU_INSTANCE_MAGIC)
        return;
    /* allowed in every live state and, unlike the strict table, in fatal too, so memory is not leaked */
    fmu_inst_log(in, fmi2OK, FMU_CAT_CALLS, "fmi2FreeInstance");
    free_instance(in);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    fmu_instance *in = c;
    if (!fmu_inst_allowed(in, "fmi2SetupExperiment", FMU_S_INSTANTIATED))
        return fmi2Error;
    (void)toleranceDefined, (void)tolerance; /* steps are exact or controlled by the unit */
    if (!isfinite(startTime) || (stopTimeDefined && !(stopTime >= startTime))) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR,
                     "fmi2SetupExperiment: startTime %g / stopTime %g invalid (need finite start <= stop)", startTime,
                     stopTime);
        return fmi2Error;
    }
    in->ls.t_start = in->ls.t_base = in->ls.t_last_ok = startTime;
    in->ls.has_stop = stopTimeDefined ? 1 : 0;
    in->ls.t_stop = stopTimeDefined ? stopTime : 0.0;
    fmu_inst_log(in, fmi2OK, FMU_CAT_CALLS, "fmi2SetupExperiment(startTime=%.17g, stopTimeDefined=%d, stopTime=%.17g)",
                 startTime, stopTimeDefined ? 1 : 0, stopTime);
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    fmu_instance *in = c;
    if (!fmu_inst_allowed(in, "fmi2EnterInitializationMode", FMU_S_INSTANTIATED))
        return fmi2Error;
    in->ls.fsm = FMU_S_INIT;
    in->ls.dirty = 1;
    fmu_inst_log(in, fmi2OK, FMU_CAT_CALLS, "fmi2EnterInitializationMode");
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    fmu_instance *in = c;
    if (!fmu_inst_allowed(in, "fmi2ExitInitializationMode", FMU_S_INIT))
        return fmi2Error;
    fmu_inst_log(in, fmi2OK, FMU_CAT_CALLS, "fmi2ExitInitializationMode");
    in->ls.dirty = 1; /* always compute once, even without sets */
    fmi2Status st = fmu_inst_update(in, "fmi2ExitInitializationMode");
    if (st == fmi2Discard) { /* initialisation cannot be discarded: treat as an error of the unit */
        in->ls.fsm = FMU_S_ERROR;
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "fmi2ExitInitializationMode: initial outputs not computable");
        return fmi2Error;
    }
    if (st <= fmi2Warning)
        in->ls.fsm = FMU_S_STEP_COMPLETE;
    return st;
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    fmu_instance *in = c;
    if (!fmu_inst_allowed(in, "fmi2Terminate", FMU_S_STEP_COMPLETE | FMU_S_STEP_FAILED | FMU_S_STEP_CANCELED))
        return fmi2Error;
    fmu_inst_log(in, fmi2OK, FMU_CAT_CALLS, "fmi2Terminate");
    in->ls.fsm = FMU_S_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c)
{
    fmu_instance *in = c;
    if (!fmu_inst_allowed(in, "fmi2Reset", M_LIVE))
        return fmi2Error;
    fmu_inst_log(in, fmi2OK, FMU_CAT_CALLS, "fmi2Reset");
    if (in->work && in->unit->work_free)
        in->unit->work_free(in->work);
    in->work = NULL;
    fmu_inst_apply_starts(in);
    reset_layer_state(in);
    if (in->unit->work_create && in->unit->work_create(&in->work, in->state, &in->env) != 0) {
        in->work = NULL;
        in->ls.fsm = FMU_S_ERROR;
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "fmi2Reset: %s could not re-create its work data",
                     in->unit->model_identifier);
        return fmi2Error;
    }
    return fmi2OK;
}

/* ---- get / set ---- */

/* Checks pointers, value references and types; returns 0 or logs and returns -1. */
static int check_refs(fmu_instance *in, const char *fname, const fmi2ValueReference vr[], size_t n, const void *values,
                      fmu_type type)
{
    if (n > 0 && (!vr || !values)) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: %s is NULL with nvr = %zu", fname,
                     !vr ? "the value-reference array" : "the value array", n);
        return -1;
    }
    for (size_t i = 0; i < n; ++i) {
        if (vr[i] >= in->vars->n) {
            fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: unknown value reference %u (%s has %zu variables)", fname,
                         vr[i], in->unit->model_identifier, in->vars->n);
            return -1;
        }
        const fmu_var *x = &in->vars->v[vr[i]];
        if (x->type != type) {
            fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: value reference %u is '%s', a %s, not a %s", fname, vr[i],
                         x->name, fmu_type_str(x->type), fmu_type_str(type));
            return -1;
        }
    }
    return 0;
}

static int is_computed(const fmu_var *x)
{
    return x->causality == FMU_OUTPUT || x->causality == FMU_CALCULATED_PARAMETER || x->causality == FMU_LOCAL;
}

static fmi2Status get_values(fmu_instance *in, const char *fname, const fmi2ValueReference vr[], size_t n,
                             void *values, fmu_type type)
{
    if (!fmu_inst_allowed(in, fname, M_GET))
        return fmi2Error;
    if (check_refs(in, fname, vr, n, values, type) != 0)
        return fmi2Error;
    fmu_inst_log(in, fmi2OK, FMU_CAT_CALLS, "%s(nvr=%zu)", fname, n);
    fmi2Status st = fmi2OK;
    /* terminated included: a step before fmi2Terminate leaves the outputs stale until they are read */
    if (in->ls.fsm & (FMU_S_INIT | FMU_S_STEP_COMPLETE | FMU_S_STEP_FAILED | FMU_S_TERMINATED)) {
        for (size_t i = 0; i < n; ++i)
            if (is_computed(&in->vars->v[vr[i]])) {
                st = fmu_inst_update(in, fname);
                break;
            }
        if (st >= fmi2Error)
            return st;
    }
    for (size_t i = 0; i < n; ++i) {
        const char *p = (const char *)in->state + in->vars->v[vr[i]].offset;
        if (type == FMU_REAL)
            memcpy((double *)values + i, p, sizeof(double));
        else
            memcpy((int *)values + i, p, sizeof(int));
    }
    return st;
}

/* NULL if `x` may be set in state `fsm`, else the reason. */
static const char *set_forbidden(const fmu_var *x, int64_t fsm)
{
    if (x->variability == FMU_CONSTANT)
        return "it is a constant";
    if (x->causality == FMU_CALCULATED_PARAMETER)
        return "it is a calculated parameter";
    if (x->initial == FMU_CALCULATED)
        return x->causality == FMU_OUTPUT ? "it is an output (initial=calculated)" : "it has initial=calculated";
    if (x->causality == FMU_INDEPENDENT)
        return "it is the independent variable";
    switch (fsm) {
    case FMU_S_INSTANTIATED:
        return (x->initial == FMU_EXACT || x->initial == FMU_APPROX || x->causality == FMU_INPUT)
                   ? NULL
                   : "only inputs and variables with initial exact/approx may be set before initialization";
    case FMU_S_INIT:
        return (x->initial == FMU_EXACT || x->causality == FMU_INPUT)
                   ? NULL
                   : "only inputs and variables with initial=exact may be set in initialization mode";
    case FMU_S_STEP_COMPLETE:
        return (x->causality == FMU_INPUT || (x->causality == FMU_PARAMETER && x->variability == FMU_TUNABLE))
                   ? NULL
                   : "after initialization only inputs and tunable parameters may be set";
    default: return "not settable in this state";
    }
}

static fmi2Status set_values(fmu_instance *in, const char *fname, const fmi2ValueReference vr[], size_t n,
                             const void *values, fmu_type type)
{
    if (!fmu_inst_allowed(in, fname, M_SET))
        return fmi2Error;
    if (check_refs(in, fname, vr, n, values, type) != 0)
        return fmi2Error;
    /* validate everything before writing anything: a rejected call changes nothing */
    for (size_t i = 0; i < n; ++i) {
        const fmu_var *x = &in->vars->v[vr[i]];
        const char *why = set_forbidden(x, in->ls.fsm);
        if (why) {
            fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: cannot set '%s' (vr %u, %s %s) in state %s: %s", fname,
                         x->name, vr[i], fmu_causality_str(x->causality), fmu_variability_str(x->variability),
                         fsm_name(in->ls.fsm), why);
            return fmi2Error;
        }
        double v = type == FMU_REAL ? ((const double *)values)[i] : (double)((const int *)values)[i];
        if (type == FMU_REAL && isnan(v)) {
            fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: '%s' (vr %u): value is NaN", fname, x->name, vr[i]);
            return fmi2Error;
        }
        if ((x->has_min && v < x->min) || (x->has_max && v > x->max) || (type == FMU_REAL && isinf(v))) {
            fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: '%s' (vr %u): value %.17g outside [%.17g, %.17g]", fname,
                         x->name, vr[i], v, x->has_min ? x->min : -HUGE_VAL, x->has_max ? x->max : HUGE_VAL);
            return fmi2Error;
        }
    }
    for (size_t i = 0; i < n; ++i) {
        const fmu_var *x = &in->vars->v[vr[i]];
        char *p = (char *)in->state + x->offset;
        if (type == FMU_REAL)
            fmu_inst_log(in, fmi2OK, FMU_CAT_CALLS, "%s: %s = %.17g", fname, x->name, ((const double *)values)[i]);
        else
            fmu_inst_log(in, fmi2OK, FMU_CAT_CALLS, "%s: %s = %d", fname, x->name, ((const int *)values)[i]);
        if (type == FMU_REAL)
            memcpy(p, (const double *)values + i, sizeof(double));
        else {
            int iv = ((const int *)values)[i];
            if (type == FMU_BOOLEAN)
                iv = iv ? fmi2True : fmi2False;
            memcpy(p, &iv, sizeof(int));
        }
    }
    if (n > 0)
        in->ls.dirty = 1;
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    return get_values(c, "fmi2GetReal", vr, nvr, value, FMU_REAL);
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[])
{
    return get_values(c, "fmi2GetInteger", vr, nvr, value, FMU_INTEGER);
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[])
{
    return get_values(c, "fmi2GetBoolean", vr, nvr, value, FMU_BOOLEAN);
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    return set_values(c, "fmi2SetReal", vr, nvr, value, FMU_REAL);
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[])
{
    return set_values(c, "fmi2SetInteger", vr, nvr, value, FMU_INTEGER);
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[])
{
    return set_values(c, "fmi2SetBoolean", vr, nvr, value, FMU_BOOLEAN);
}

/* No unit has String variables: an empty request is fine, anything else names the first reference. */
static fmi2Status no_strings(fmu_instance *in, const char *fname, int mask, const fmi2ValueReference vr[], size_t n)
{
    if (!fmu_inst_allowed(in, fname, mask))
        return fmi2Error;
    if (n == 0)
        return fmi2OK;
    if (!vr)
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: the value-reference array is NULL with nvr = %zu", fname, n);
    else
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: value reference %u: %s has no String variables", fname, vr[0],
                     in->unit->model_identifier);
    return fmi2Error;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[])
{
    (void)value;
    return no_strings(c, "fmi2GetString", M_GET, vr, nvr);
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[])
{
    (void)value;
    return no_strings(c, "fmi2SetString", M_SET, vr, nvr);
}

/* ---- stepping ---- */

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noSetFMUStatePriorCurrentPoint)
{
    fmu_instance *in = c;
    (void)noSetFMUStatePriorCurrentPoint;
    if (!fmu_inst_allowed(in, "fmi2DoStep", FMU_S_STEP_COMPLETE))
        return fmi2Error;
    const fmu_unit *u = in->unit;
    double now = inst_time(in);
    fmu_inst_log(in, fmi2OK, FMU_CAT_CALLS, "fmi2DoStep(currentCommunicationPoint=%.17g, communicationStepSize=%.17g)",
                 t, h);
    if (!(h > 0.0) || !isfinite(h)) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "fmi2DoStep: communicationStepSize %.17g must be finite and > 0", h);
        return fmi2Error;
    }
    /* relative 1e-12 of the larger of |time| and h: a master computing t = t0 + n h agrees to rounding */
    if (!isfinite(t) || fabs(t - now) > 1e-12 * fmax(fabs(now), h)) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR,
                     "fmi2DoStep: currentCommunicationPoint %.17g is not the instance's time %.17g", t, now);
        return fmi2Error;
    }
    double h_use = h;
    if (!u->can_handle_variable_step) {
        if (fabs(h - u->default_step) > 1e-12 * u->default_step) {
            fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR,
                         "fmi2DoStep: communicationStepSize %.17g is not the fixed step %.17g of %s "
                         "(canHandleVariableCommunicationStepSize=false)",
                         h, u->default_step, u->model_identifier);
            return fmi2Error;
        }
        h_use = u->default_step; /* snap, so time stays t_start + n * step exactly */
    }
    if (in->ls.has_stop && now + h_use > in->ls.t_stop + 1e-12 * fmax(fabs(in->ls.t_stop), h_use)) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "fmi2DoStep: step [%.17g, %.17g] ends after stopTime %.17g", now,
                     now + h_use, in->ls.t_stop);
        return fmi2Error;
    }
    fmu_status st = u->do_step ? u->do_step(in->state, in->work, now, h_use, &in->env) : FMU_OK;
    switch (st) {
    case FMU_OK:
    case FMU_WARNING:
        if (in->ls.h_cur != h_use) { /* a new step size starts a new exact run t_base + n h */
            in->ls.t_base = now;
            in->ls.h_cur = h_use;
            in->ls.n_cur = 0;
        }
        in->ls.n_cur++;
        in->ls.n_total++;
        in->ls.t_last_ok = inst_time(in);
        in->ls.dirty = 1;
        return st == FMU_OK ? fmi2OK : fmi2Warning;
    case FMU_DISCARD:
        in->ls.fsm = FMU_S_STEP_FAILED;
        fmu_inst_log(in, fmi2Warning, FMU_CAT_WARNING,
                     "fmi2DoStep: %s could not complete the step from %.17g by %.17g (discard); time stays %.17g",
                     u->model_identifier, now, h_use, now);
        return fmi2Discard;
    case FMU_FATAL:
        in->ls.fsm = FMU_S_FATAL;
        fmu_inst_log(in, fmi2Fatal, FMU_CAT_ERROR, "fmi2DoStep: %s failed fatally at t = %.17g", u->model_identifier, now);
        return fmi2Fatal;
    default:
        in->ls.fsm = FMU_S_ERROR;
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "fmi2DoStep: %s failed at t = %.17g; instance is now in state error",
                     u->model_identifier, now);
        return fmi2Error;
    }
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    /* doStep never returns fmi2Pending, so stepInProgress is never entered and this is always illegal */
    (void)fmu_inst_allowed(c, "fmi2CancelStep", FMU_S_STEP_IN_PROGRESS);
    return fmi2Error;
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)vr, (void)order, (void)value;
    fmu_instance *in = c;
    if (!fmu_inst_allowed(in, "fmi2SetRealInputDerivatives", M_SET))
        return fmi2Error;
    fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR,
                 "fmi2SetRealInputDerivatives: not supported (canInterpolateInputs=false), nvr = %zu", nvr);
    return fmi2Error;
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    (void)vr, (void)order, (void)value;
    fmu_instance *in = c;
    if (!fmu_inst_allowed(in, "fmi2GetRealOutputDerivatives",
                          FMU_S_STEP_COMPLETE | FMU_S_STEP_FAILED | FMU_S_STEP_CANCELED | FMU_S_TERMINATED | FMU_S_ERROR))
        return fmi2Error;
    fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR,
                 "fmi2GetRealOutputDerivatives: not supported (maxOutputDerivativeOrder=0), nvr = %zu", nvr);
    return fmi2Error;
}

/* ---- status ---- */

static int status_args(fmu_instance *in, const char *fname, const void *value)
{
    if (!fmu_inst_allowed(in, fname, M_STATUS))
        return -1;
    if (!value) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: value pointer is NULL", fname);
        return -1;
    }
    return 0;
}

static fmi2Status bad_kind(fmu_instance *in, const char *fname, fmi2StatusKind s)
{
    fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: status kind %d is not defined for this function", fname, (int)s);
    return fmi2Error;
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{
    fmu_instance *in = c;
    if (status_args(in, "fmi2GetStatus", value) != 0)
        return fmi2Error;
    if (s != fmi2DoStepStatus)
        return bad_kind(in, "fmi2GetStatus", s);
    fmu_inst_log(in, fmi2Warning, FMU_CAT_WARNING,
                 "fmi2GetStatus(fmi2DoStepStatus): no asynchronous step exists (fmi2DoStep never returns fmi2Pending)");
    return fmi2Discard;
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    fmu_instance *in = c;
    if (status_args(in, "fmi2GetRealStatus", value) != 0)
        return fmi2Error;
    if (s != fmi2LastSuccessfulTime)
        return bad_kind(in, "fmi2GetRealStatus", s);
    *value = in->ls.t_last_ok;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{
    fmu_instance *in = c;
    if (status_args(in, "fmi2GetIntegerStatus", value) != 0)
        return fmi2Error;
    fmu_inst_log(in, fmi2Warning, FMU_CAT_WARNING, "fmi2GetIntegerStatus: FMI 2.0 defines no Integer status (kind %d)",
                 (int)s);
    return fmi2Discard;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{
    fmu_instance *in = c;
    if (status_args(in, "fmi2GetBooleanStatus", value) != 0)
        return fmi2Error;
    if (s != fmi2Terminated)
        return bad_kind(in, "fmi2GetBooleanStatus", s);
    *value = fmi2False; /* units never ask the master to end the simulation */
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{
    fmu_instance *in = c;
    if (status_args(in, "fmi2GetStringStatus", value) != 0)
        return fmi2Error;
    if (s != fmi2PendingStatus)
        return bad_kind(in, "fmi2GetStringStatus", s);
    fmu_inst_log(in, fmi2Warning, FMU_CAT_WARNING, "fmi2GetStringStatus(fmi2PendingStatus): no step is pending");
    return fmi2Discard;
}

/* ---- directional derivatives ---- */

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[], size_t nUnknown,
                                        const fmi2ValueReference vKnown_ref[], size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[])
{
    static const char *fn = "fmi2GetDirectionalDerivative";
    fmu_instance *in = c;
    if (!fmu_inst_allowed(in, fn, M_GET))
        return fmi2Error;
    if ((nUnknown > 0 && (!vUnknown_ref || !dvUnknown)) || (nKnown > 0 && (!vKnown_ref || !dvKnown))) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: NULL array with nUnknown = %zu, nKnown = %zu", fn, nUnknown,
                     nKnown);
        return fmi2Error;
    }
    if (!in->unit->directional_derivative) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: %s provides no directional derivatives", fn,
                     in->unit->model_identifier);
        return fmi2Error;
    }
    size_t n_out = 0;
    for (size_t i = 0; i < nUnknown; ++i) {
        unsigned r = vUnknown_ref[i];
        const fmu_var *x = r < in->vars->n ? &in->vars->v[r] : NULL;
        int ok = x && x->type == FMU_REAL &&
                 (x->causality == FMU_OUTPUT || (x->causality == FMU_CALCULATED_PARAMETER && in->ls.fsm == FMU_S_INIT));
        if (!ok) {
            fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR,
                         "%s: unknown %zu: value reference %u%s%s%s is not a Real output%s", fn, i, r, x ? " ('" : "",
                         x ? x->name : "", x ? "')" : " (no such variable)",
                         in->ls.fsm == FMU_S_INIT ? " or calculated parameter" : "");
            return fmi2Error;
        }
        n_out += x->causality == FMU_OUTPUT;
    }
    for (size_t j = 0; j < nKnown; ++j) {
        unsigned r = vKnown_ref[j];
        const fmu_var *x = r < in->vars->n ? &in->vars->v[r] : NULL;
        if (!x || x->type != FMU_REAL || x->causality != FMU_INPUT) {
            fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: known %zu: value reference %u%s%s%s is not a Real input", fn,
                         j, r, x ? " ('" : "", x ? x->name : "", x ? "')" : " (no such variable)");
            return fmi2Error;
        }
    }
    if (nUnknown == 0)
        return fmi2OK;
    for (size_t j = 0; j < nKnown; ++j)
        if (!isfinite(dvKnown[j])) {
            fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: seed dvKnown[%zu] = %g for '%s' is not finite", fn, j,
                         dvKnown[j], in->vars->v[vKnown_ref[j]].name);
            return fmi2Error;
        }
    const int live = FMU_S_INIT | FMU_S_STEP_COMPLETE | FMU_S_STEP_FAILED | FMU_S_TERMINATED;
    fmi2Status st = (in->ls.fsm & live) ? fmu_inst_update(in, fn) : fmi2OK;
    if (st >= fmi2Discard)
        return st;
    /* calculated parameters cannot depend on inputs: their rows are zero; the unit sees outputs only */
    size_t *unk = calloc(n_out ? n_out : 1, sizeof *unk);
    size_t *kn = calloc(nKnown ? nKnown : 1, sizeof *kn);
    double *dv = calloc(n_out ? n_out : 1, sizeof *dv);
    if (!unk || !kn || !dv) {
        free(unk), free(kn), free(dv);
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: out of memory", fn);
        return fmi2Error;
    }
    for (size_t i = 0, k = 0; i < nUnknown; ++i)
        if (in->vars->v[vUnknown_ref[i]].causality == FMU_OUTPUT)
            unk[k++] = vUnknown_ref[i];
    for (size_t j = 0; j < nKnown; ++j)
        kn[j] = vKnown_ref[j];
    fmu_status us = n_out ? in->unit->directional_derivative(in->state, in->work, unk, n_out, kn, nKnown, dvKnown, dv,
                                                             &in->env)
                          : FMU_OK;
    for (size_t i = 0, k = 0; i < nUnknown; ++i)
        dvUnknown[i] = in->vars->v[vUnknown_ref[i]].causality == FMU_OUTPUT ? dv[k++] : 0.0;
    free(unk), free(kn), free(dv);
    if (us == FMU_OK || us == FMU_WARNING)
        return us == FMU_OK ? st : fmi2Warning;
    if (us == FMU_DISCARD) {
        fmu_inst_log(in, fmi2Warning, FMU_CAT_WARNING, "%s: %s could not compute the derivatives (discard)", fn,
                     in->unit->model_identifier);
        return fmi2Discard;
    }
    in->ls.fsm = us == FMU_FATAL ? FMU_S_FATAL : FMU_S_ERROR;
    fmu_inst_log(in, us == FMU_FATAL ? fmi2Fatal : fmi2Error, FMU_CAT_ERROR,
                 "%s: %s failed computing the derivatives; instance is now in state %s", fn, in->unit->model_identifier,
                 fsm_name(in->ls.fsm));
    return us == FMU_FATAL ? fmi2Fatal : fmi2Error;
}
