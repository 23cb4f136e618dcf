/* fmi2_dl.h: test helper that dlopens an FMU's .so, resolves every fmi2 function and records log messages.
 *
 * The logger checks that componentEnvironment comes back unchanged in every call (env_mismatch counts
 * violations) and keeps every message, so tests can assert "<function>: illegal call sequence" etc.
 */
#ifndef FMI2_DL_H
#define FMI2_DL_H

#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2_functions.h"

typedef struct fmi2_api {
    void *dl;
    fmi2GetTypesPlatformTYPE *GetTypesPlatform;
    fmi2GetVersionTYPE *GetVersion;
    fmi2SetDebugLoggingTYPE *SetDebugLogging;
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2ResetTYPE *Reset;
    fmi2GetRealTYPE *GetReal;
    fmi2GetIntegerTYPE *GetInteger;
    fmi2GetBooleanTYPE *GetBoolean;
    fmi2GetStringTYPE *GetString;
    fmi2SetRealTYPE *SetReal;
    fmi2SetIntegerTYPE *SetInteger;
    fmi2SetBooleanTYPE *SetBoolean;
    fmi2SetStringTYPE *SetString;
    fmi2GetFMUstateTYPE *GetFMUstate;
    fmi2SetFMUstateTYPE *SetFMUstate;
    fmi2FreeFMUstateTYPE *FreeFMUstate;
    fmi2SerializedFMUstateSizeTYPE *SerializedFMUstateSize;
    fmi2SerializeFMUstateTYPE *SerializeFMUstate;
    fmi2DeSerializeFMUstateTYPE *DeSerializeFMUstate;
    fmi2GetDirectionalDerivativeTYPE *GetDirectionalDerivative;
    fmi2SetRealInputDerivativesTYPE *SetRealInputDerivatives;
    fmi2GetRealOutputDerivativesTYPE *GetRealOutputDerivatives;
    fmi2DoStepTYPE *DoStep;
    fmi2CancelStepTYPE *CancelStep;
    fmi2GetStatusTYPE *GetStatus;
    fmi2GetRealStatusTYPE *GetRealStatus;
    fmi2GetIntegerStatusTYPE *GetIntegerStatus;
    fmi2GetBooleanStatusTYPE *GetBooleanStatus;
    fmi2GetStringStatusTYPE *GetStringStatus;
} fmi2_api;

/* Loads `so`; returns 0, or -1 with the dlerror / missing symbol printed. */
static inline int fmi2_dl_load(fmi2_api *a, const char *so)
{
    memset(a, 0, sizeof *a);
    a->dl = dlopen(so, RTLD_NOW | RTLD_LOCAL);
    if (!a->dl) {
        printf("dlopen %s: %s\n", so, dlerror());
        return -1;
    }
    int missing = 0;
#define FMI2_DL_LOAD(f)                                                                                     \
    do {                                                                                                   \
        void *p_ = dlsym(a->dl, "fmi2" #f);                                                                \
        if (!p_) {                                                                                         \
            printf("%s: missing fmi2%s\n", so, #f);                                                        \
            missing++;                                                                                     \
        }                                                                                                  \
        memcpy(&a->f, &p_, sizeof p_);                                                                     \
    } while (0)
    FMI2_DL_LOAD(GetTypesPlatform);
    FMI2_DL_LOAD(GetVersion);
    FMI2_DL_LOAD(SetDebugLogging);
    FMI2_DL_LOAD(Instantiate);
    FMI2_DL_LOAD(FreeInstance);
    FMI2_DL_LOAD(SetupExperiment);
    FMI2_DL_LOAD(EnterInitializationMode);
    FMI2_DL_LOAD(ExitInitializationMode);
    FMI2_DL_LOAD(Terminate);
    FMI2_DL_LOAD(Reset);
    FMI2_DL_LOAD(GetReal);
    FMI2_DL_LOAD(GetInteger);
    FMI2_DL_LOAD(GetBoolean);
    FMI2_DL_LOAD(GetString);
    FMI2_DL_LOAD(SetReal);
    FMI2_DL_LOAD(SetInteger);
    FMI2_DL_LOAD(SetBoolean);
    FMI2_DL_LOAD(SetString);
    FMI2_DL_LOAD(GetFMUstate);
    FMI2_DL_LOAD(SetFMUstate);
    FMI2_DL_LOAD(FreeFMUstate);
    FMI2_DL_LOAD(SerializedFMUstateSize);
    FMI2_DL_LOAD(SerializeFMUstate);
    FMI2_DL_LOAD(DeSerializeFMUstate);
    FMI2_DL_LOAD(GetDirectionalDerivative);
    FMI2_DL_LOAD(SetRealInputDerivatives);
    FMI2_DL_LOAD(GetRealOutputDerivatives);
    FMI2_DL_LOAD(DoStep);
    FMI2_DL_LOAD(CancelStep);
    FMI2_DL_LOAD(GetStatus);
    FMI2_DL_LOAD(GetRealStatus);
    FMI2_DL_LOAD(GetIntegerStatus);
    FMI2_DL_LOAD(GetBooleanStatus);
    FMI2_DL_LOAD(GetStringStatus);
#undef FMI2_DL_LOAD
    if (missing)
        return -1;
    return 0;
}

static inline void fmi2_dl_close(fmi2_api *a)
{
    if (a->dl)
        dlclose(a->dl);
    a->dl = NULL;
}

/* ---- log capture ---- */
#define LOG_MAX 256
typedef struct log_sink {
    char msg[LOG_MAX][600];
    char cat[LOG_MAX][64];
    int status[LOG_MAX];
    int n;            /* messages kept (the first LOG_MAX) */
    int total;        /* messages received */
    int env_mismatch; /* calls whose componentEnvironment was not this sink */
    char last_instance[64];
} log_sink;

static void log_sink_logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status, fmi2String category,
                            fmi2String message, ...)
{
    extern log_sink *log_sink_expected;
    log_sink *s = env;
    if (s != log_sink_expected) {
        if (log_sink_expected)
            log_sink_expected->env_mismatch++;
        return;
    }
    snprintf(s->last_instance, sizeof s->last_instance, "%s", instance ? instance : "(null)");
    s->total++;
    if (s->n >= LOG_MAX)
        return;
    va_list ap;
    va_start(ap, message);
    vsnprintf(s->msg[s->n], sizeof s->msg[0], message, ap);
    va_end(ap);
    snprintf(s->cat[s->n], sizeof s->cat[0], "%s", category ? category : "(null)");
    s->status[s->n] = (int)status;
    s->n++;
}

static inline void log_sink_clear(log_sink *s)
{
    s->n = 0;
    s->total = 0;
}

/* Index of the first message containing `needle` (and, if cat != NULL, in that category), or -1. */
static inline int log_sink_find(const log_sink *s, const char *needle, const char *cat)
{
    for (int i = 0; i < s->n; ++i)
        if (strstr(s->msg[i], needle) && (!cat || strcmp(s->cat[i], cat) == 0))
            return i;
    return -1;
}

/* Reads the guid="..." attribute of a modelDescription.xml into guid (39 bytes); 0 or -1. */
static inline int read_guid(const char *xml, char guid[64])
{
    FILE *f = fopen(xml, "r");
    if (!f)
        return -1;
    static char buf[1 << 16];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    const char *p = strstr(buf, " guid=\"");
    if (!p)
        return -1;
    p += 7;
    const char *q = strchr(p, '"');
    if (!q || q - p >= 63)
        return -1;
    memcpy(guid, p, (size_t)(q - p));
    guid[q - p] = '\0';
    return 0;
}

#endif
