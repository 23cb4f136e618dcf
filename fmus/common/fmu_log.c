/* fmu_log.c: log categories, fmi2SetDebugLogging and every message the layer or a unit sends to the logger.
 *
 * Delivery rule (what an FMI user expects: errors are never silent unless asked for):
 *   - a message with status >= fmi2Warning is delivered when its status category ("logStatusError" for
 *     error/fatal, "logStatusWarning" for warning) or its own category is enabled, even if debug logging
 *     is off. Both status categories start enabled, whatever loggingOn is, and stay so unless the importer
 *     disables them by name or with fmi2SetDebugLogging(c, fmi2False, 0, NULL);
 *   - a message with status fmi2OK (debug, "logCalls", unit categories) is delivered only when debug
 *     logging is on and its category or "logAll" is enabled;
 *   - loggingOn=fmi2True at instantiation enables every category.
 * The logger gets the message as a format string without arguments, so '%' is doubled.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmu_instance.h"

int fmu_inst_init_categories(fmu_instance *in, int logging_on)
{
    size_t n_unit = 0;
    const char *const *uc = in->unit->log_categories;
    while (uc && uc[n_unit])
        ++n_unit;
    in->n_cats = FMU_N_SHARED_CATS + n_unit;
    in->cat_names = calloc(in->n_cats, sizeof *in->cat_names);
    in->cat_on = calloc(in->n_cats, sizeof *in->cat_on);
    if (!in->cat_names || !in->cat_on)
        return -1;
    for (size_t i = 0; i < in->n_cats; ++i) {
        in->cat_names[i] = i < FMU_N_SHARED_CATS ? fmu_shared_categories[i] : uc[i - FMU_N_SHARED_CATS];
        in->cat_on[i] = logging_on ? 1 : 0;
    }
    in->cat_on[FMU_CAT_WARNING] = in->cat_on[FMU_CAT_ERROR] = 1;
    in->logging_on = logging_on ? 1 : 0;
    return 0;
}

static long find_category(const fmu_instance *in, const char *name)
{
    if (!name)
        return -1;
    for (size_t i = 0; i < in->n_cats; ++i)
        if (strcmp(in->cat_names[i], name) == 0)
            return (long)i;
    return -1;
}

/* cat < 0: a category the unit did not declare, shown only under logAll. */
static int delivered(const fmu_instance *in, fmi2Status status, long cat)
{
    int own = cat >= 0 && in->cat_on[cat];
    if (status >= fmi2Warning) {
        int status_cat = status >= fmi2Error ? FMU_CAT_ERROR : FMU_CAT_WARNING;
        return own || in->cat_on[status_cat] || (in->logging_on && in->cat_on[FMU_CAT_ALL]);
    }
    return in->logging_on && (own || in->cat_on[FMU_CAT_ALL]);
}

static void deliver(fmu_instance *in, fmi2Status status, const char *cat_name, const char *fmt, va_list ap)
{
    char msg[2048], esc[4096];
    vsnprintf(msg, sizeof msg, fmt, ap);
    size_t j = 0;
    for (size_t i = 0; msg[i] && j + 2 < sizeof esc; ++i) {
        if (msg[i] == '%')
            esc[j++] = '%';
        esc[j++] = msg[i];
    }
    esc[j] = '\0';
    in->logger(in->log_env, in->instance_name, status, cat_name, esc);
}

void fmu_inst_log(fmu_instance *in, fmi2Status status, int cat, const char *fmt, ...)
{
    if (!in || !in->logger || !in->cat_on)
        return;
    if (status >= fmi2Error)
        cat = FMU_CAT_ERROR;
    else if (status == fmi2Warning)
        cat = FMU_CAT_WARNING;
    if (!delivered(in, status, cat))
        return;
    va_list ap;
    va_start(ap, fmt);
    deliver(in, status, in->cat_names[cat], fmt, ap);
    va_end(ap);
}

void fmu_log(const fmu_env *env, fmu_status status, const char *category, const char *fmt, ...)
{
    if (!env || !env->opaque)
        return;
    fmu_instance *in = env->opaque;
    if (!in->logger || !in->cat_on)
        return;
    fmi2Status st = (unsigned)status <= FMU_FATAL ? (fmi2Status)status : fmi2Error;
    long cat = find_category(in, category);
    if (!delivered(in, st, cat))
        return;
    va_list ap;
    va_start(ap, fmt);
    deliver(in, st, cat >= 0 ? in->cat_names[cat] : (category ? category : "logAll"), fmt, ap);
    va_end(ap);
}

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[])
{
    fmu_instance *in = c;
    if (!fmu_inst_allowed(in, "fmi2SetDebugLogging",
                          FMU_S_INSTANTIATED | FMU_S_INIT | FMU_S_STEP_COMPLETE | FMU_S_STEP_IN_PROGRESS |
                              FMU_S_STEP_FAILED | FMU_S_STEP_CANCELED | FMU_S_TERMINATED | FMU_S_ERROR))
        return fmi2Error;
    if (nCategories > 0 && !categories) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "fmi2SetDebugLogging: categories is NULL with nCategories = %zu",
                     nCategories);
        return fmi2Error;
    }
    /* validate every name first so a bad call changes nothing */
    for (size_t i = 0; i < nCategories; ++i)
        if (find_category(in, categories[i]) < 0) {
            fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR,
                         "fmi2SetDebugLogging: unknown log category '%s' (see LogCategories in modelDescription.xml)",
                         categories[i] ? categories[i] : "(null)");
            return fmi2Error;
        }
    int on = loggingOn ? 1 : 0;
    if (nCategories == 0) {
        for (size_t i = 0; i < in->n_cats; ++i)
            in->cat_on[i] = on;
        in->logging_on = on;
    } else {
        for (size_t i = 0; i < nCategories; ++i)
            in->cat_on[find_category(in, categories[i])] = on;
        if (on)
            in->logging_on = 1;
    }
    fmu_inst_log(in, fmi2OK, FMU_CAT_CALLS, "fmi2SetDebugLogging(loggingOn=%d, nCategories=%zu)", on, nCategories);
    return fmi2OK;
}
