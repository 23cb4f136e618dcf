/* mst_fmu.c: the importer for any FMI 2.0 Co-Simulation FMU: unzip, parse, dlopen, call-sequence-checked wrappers.
 *
 * Invariant: f->state mirrors the FMI 2.0 CS state machine (standard section 4.2.4) on the importer side;
 * a wrapper whose call is not allowed in the current state refuses it (fmi2Error, "illegal call sequence")
 * without calling the FMU, so a misbehaving master cannot drive an FMU into undefined behaviour. A call
 * returning fmi2Error moves to the error state (only get, reset, free allowed), fmi2Fatal to the fatal
 * state (nothing but releasing our own resources: the standard forbids calling the FMU again).
 */
#include "mst_fmu.h"

#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fmi2_functions.h"
#include "mst_unzip.h"

/* Indices into the function table, in the order of FMI2_CS_FUNCTION_NAMES. */
enum {
    F_GetTypesPlatform, F_GetVersion, F_SetDebugLogging, F_Instantiate, F_FreeInstance, F_SetupExperiment,
    F_EnterInitializationMode, F_ExitInitializationMode, F_Terminate, F_Reset, F_GetReal, F_GetInteger,
    F_GetBoolean, F_GetString, F_SetReal, F_SetInteger, F_SetBoolean, F_SetString, F_GetFMUstate,
    F_SetFMUstate, F_FreeFMUstate, F_SerializedFMUstateSize, F_SerializeFMUstate, F_DeSerializeFMUstate,
    F_GetDirectionalDerivative, F_SetRealInputDerivatives, F_GetRealOutputDerivatives, F_DoStep,
    F_CancelStep, F_GetStatus, F_GetRealStatus, F_GetIntegerStatus, F_GetBooleanStatus, F_GetStringStatus,
    F_COUNT
};
static const char *const mst_fn_names[] = {FMI2_CS_FUNCTION_NAMES};
_Static_assert(sizeof mst_fn_names / sizeof mst_fn_names[0] == F_COUNT, "function table out of step");

typedef void (*mst_fnptr)(void);

/* Importer-side view of the CS state machine. */
typedef enum {
    S_NONE,         /* loaded, no instance */
    S_INSTANTIATED,
    S_INIT,         /* initialization mode */
    S_STEP,         /* slave initialized: stepping */
    S_TERMINATED,
    S_ERROR,
    S_FATAL
} mst_state;
#define B(s) (1u << (s))

static const char *const mst_state_names[] = {"not instantiated", "instantiated", "in initialization mode",
                                              "initialized (stepping)", "terminated", "in the error state",
                                              "in the fatal state"};
static const char *const mst_status_names[] = {"fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal",
                                               "fmi2Pending"};

struct mst_fmu_state {
    fmi2FMUstate s;
    mst_fmu_state *prev, *next; /* list of live states, freed by mst_fmu_free */
};

struct mst_fmu {
    char *path;          /* as given */
    const char *label;   /* basename of path, for messages */
    char *dir;           /* unzip directory */
    char *instance_name;
    mst_md *md;
    void *dl;
    mst_fnptr fn[F_COUNT];
    mst_callbacks cb;
    fmi2CallbackFunctions fmi_cb; /* must outlive the instance: FMUs keep the pointer */
    fmi2Component c;
    mst_state state;
    mst_fmu_state *states;
    char first_error[512]; /* the unit's first message with status >= fmi2Error since instantiation or reset */
};

static const char *status_name(int s)
{
    return (s >= 0 && s <= 5) ? mst_status_names[s] : "invalid status";
}

/* Master-side message through the user's logger. */
static void mst_log(const mst_fmu *f, int status, const char *fmt, ...)
{
    if (!f->cb.log)
        return;
    char msg[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    const char *inst = f->instance_name ? f->instance_name
                                        : (f->md && f->md->model_identifier ? f->md->model_identifier : f->label);
    f->cb.log(f->cb.user, inst, status, "master", msg);
}

/* Replaces "#<t><vr>#" (t in r,i,b,s) by the variable name and "##" by "#" (FMI 2.0 section 2.1.5). */
static void expand_refs(const mst_fmu *f, const char *in, char *out, size_t n)
{
    size_t k = 0;
    for (const char *s = in; *s && k + 1 < n;) {
        if (s[0] == '#' && s[1] == '#') {
            out[k++] = '#';
            s += 2;
            continue;
        }
        if (s[0] == '#' && s[1] && strchr("ribs", s[1]) && f->md) {
            char *end;
            unsigned long vr = strtoul(s + 2, &end, 10);
            if (end != s + 2 && *end == '#') {
                mst_type t = s[1] == 'r' ? MST_REAL : s[1] == 'i' ? MST_INTEGER : s[1] == 'b' ? MST_BOOLEAN : MST_STRING;
                const char *name = NULL;
                for (size_t i = 0; i < f->md->n_vars && !name; ++i) {
                    const mst_var *v = &f->md->vars[i];
                    mst_type vt = v->type == MST_ENUMERATION ? MST_INTEGER : v->type;
                    if (v->vr == vr && vt == t)
                        name = v->name;
                }
                if (name) {
                    size_t l = strlen(name);
                    if (k + l >= n)
                        l = n - 1 - k;
                    memcpy(out + k, name, l);
                    k += l;
                    s = end + 1;
                    continue;
                }
            }
        }
        out[k++] = *s++;
    }
    out[k] = '\0';
}

/* The logger the FMU gets: formats the variadic message and forwards it to mst_callbacks.log. */
static void mst_fmi_logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                           fmi2String category, fmi2String message, ...)
{
    mst_fmu *f = env;
    if (!f || !message || (!f->cb.log && status < fmi2Error))
        return;
    char small[1024], *buf = small;
    va_list ap;
    va_start(ap, message);
    int n = vsnprintf(small, sizeof small, message, ap);
    va_end(ap);
    if (n < 0)
        return;
    if ((size_t)n >= sizeof small) {
        buf = malloc((size_t)n + 1);
        if (!buf)
            return;
        va_start(ap, message);
        vsnprintf(buf, (size_t)n + 1, message, ap);
        va_end(ap);
    }
    size_t en = strlen(buf) * 2 + 256;
    char *expanded = malloc(en);
    if (expanded)
        expand_refs(f, buf, expanded, en);
    const char *text = expanded ? expanded : buf;
    if (status >= fmi2Error && !f->first_error[0]) /* the first: the cause, before the layer's consequences */
        snprintf(f->first_error, sizeof f->first_error, "%s", text);
    if (f->cb.log)
        f->cb.log(f->cb.user, instance ? instance : "?", (int)status, category ? category : "", text);
    free(expanded);
    if (buf != small)
        free(buf);
}

static char *dupstr(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

static mst_fmu *load(const char *fmu_path, const mst_callbacks *cb, int lenient, char *err, size_t err_len)
{
    char dummy[1];
    if (!err || err_len == 0) {
        err = dummy;
        err_len = sizeof dummy;
    }
    err[0] = '\0';
    if (!fmu_path) {
        snprintf(err, err_len, "no FMU path given");
        return NULL;
    }
    mst_fmu *f = calloc(1, sizeof *f);
    if (!f || !(f->path = dupstr(fmu_path))) {
        snprintf(err, err_len, "%s: out of memory", fmu_path);
        free(f);
        return NULL;
    }
    const char *slash = strrchr(f->path, '/');
    f->label = slash ? slash + 1 : f->path;
    if (cb)
        f->cb = *cb;
    const fmi2CallbackFunctions fcb = {mst_fmi_logger, calloc, free, NULL, f};
    memcpy(&f->fmi_cb, &fcb, sizeof fcb);

    char msg[1024];
    f->dir = mst_unzip_to_tmp(fmu_path, err, err_len);
    if (!f->dir)
        goto fail;
    size_t pn = strlen(f->dir) + 512;
    char *p = malloc(pn);
    if (!p) {
        snprintf(err, err_len, "%s: out of memory", f->label);
        goto fail;
    }
    snprintf(p, pn, "%s/modelDescription.xml", f->dir);
    struct stat st;
    if (stat(p, &st) != 0) {
        snprintf(err, err_len, "%s: the archive has no modelDescription.xml at its top level", fmu_path);
        free(p);
        goto fail;
    }
    f->md = mst_md_parse(p, msg, sizeof msg);
    if (!f->md) {
        /* Name the file inside the FMU rather than our temporary path. */
        size_t dl = strlen(f->dir);
        const char *m = strncmp(msg, f->dir, dl) == 0 ? msg + dl + 1 : msg;
        snprintf(err, err_len, "%s: %s", fmu_path, m);
        free(p);
        goto fail;
    }
    if (!f->md->has_cs || !f->md->model_identifier || !f->md->model_identifier[0]) {
        snprintf(err, err_len, "%s: modelDescription.xml has no CoSimulation element with a modelIdentifier "
                 "(only Co-Simulation FMUs are supported)", fmu_path);
        free(p);
        goto fail;
    }
    if (strchr(f->md->model_identifier, '/')) {
        snprintf(err, err_len, "%s: modelIdentifier \"%s\" contains '/'", fmu_path, f->md->model_identifier);
        free(p);
        goto fail;
    }
    snprintf(p, pn, "%s/binaries/linux64/%s.so", f->dir, f->md->model_identifier);
    if (stat(p, &st) != 0) {
        snprintf(err, err_len, "%s: no binaries/linux64/%s.so in the archive (a linux64 binary is required)",
                 fmu_path, f->md->model_identifier);
        free(p);
        goto fail;
    }
    f->dl = dlopen(p, RTLD_NOW | RTLD_LOCAL);
    free(p);
    if (!f->dl) {
        const char *e = dlerror();
        snprintf(err, err_len, "%s: cannot load binaries/linux64/%s.so: %s", fmu_path, f->md->model_identifier,
                 e ? e : "dlopen failed");
        goto fail;
    }
    char missing[768] = "";
    int n_missing = 0;
    for (int i = 0; i < F_COUNT; ++i) {
        dlerror();
        void *s = dlsym(f->dl, mst_fn_names[i]);
        if (s)
            memcpy(&f->fn[i], &s, sizeof s); /* POSIX: object and function pointers have the same form */
        else {
            size_t l = strlen(missing);
            snprintf(missing + l, sizeof missing - l, "%s%s", n_missing ? ", " : "", mst_fn_names[i]);
            ++n_missing;
        }
    }
    if (n_missing && !lenient) {
        snprintf(err, err_len, "%s: binaries/linux64/%s.so does not export %s", fmu_path, f->md->model_identifier,
                 missing);
        goto fail;
    }
    f->state = S_NONE;
    return f;
fail:
    mst_fmu_free(&f);
    return NULL;
}

mst_fmu *mst_fmu_load(const char *fmu_path, const mst_callbacks *cb, char *err, size_t err_len)
{
    return load(fmu_path, cb, 0, err, err_len);
}

mst_fmu *mst_fmu_load_lenient(const char *fmu_path, const mst_callbacks *cb, char *err, size_t err_len)
{
    return load(fmu_path, cb, 1, err, err_len);
}

#define FN(f, T, I) ((T *)(f)->fn[I])

void mst_fmu_free(mst_fmu **fp)
{
    if (!fp || !*fp)
        return;
    mst_fmu *f = *fp;
    int alive = f->c && f->state != S_FATAL;
    while (f->states) {
        mst_fmu_state *s = f->states;
        f->states = s->next;
        if (alive && s->s && f->fn[F_FreeFMUstate])
            FN(f, fmi2FreeFMUstateTYPE, F_FreeFMUstate)(f->c, &s->s);
        free(s);
    }
    if (alive && f->state == S_STEP && f->fn[F_Terminate])
        FN(f, fmi2TerminateTYPE, F_Terminate)(f->c);
    if (alive && f->fn[F_FreeInstance])
        FN(f, fmi2FreeInstanceTYPE, F_FreeInstance)(f->c);
    f->c = NULL;
    if (f->dl)
        dlclose(f->dl);
    mst_unzip_remove(&f->dir);
    mst_md_free(&f->md);
    free(f->instance_name);
    free(f->path);
    free(f);
    *fp = NULL;
}

const mst_md *mst_fmu_md(const mst_fmu *f)
{
    return f ? f->md : NULL;
}
const char *mst_fmu_path(const mst_fmu *f)
{
    return f ? f->path : NULL;
}

const char *mst_fmu_first_error(const mst_fmu *f)
{
    return f ? f->first_error : "";
}
const char *mst_fmu_unzip_dir(const mst_fmu *f)
{
    return f ? f->dir : NULL;
}

void *mst_fmu_symbol(const mst_fmu *f, const char *fmi2_name)
{
    if (!f || !fmi2_name)
        return NULL;
    for (int i = 0; i < F_COUNT; ++i)
        if (strcmp(mst_fn_names[i], fmi2_name) == 0) {
            void *p;
            memcpy(&p, &f->fn[i], sizeof p);
            return p;
        }
    return NULL;
}

int mst_fmu_vr(const mst_fmu *f, const char *name, unsigned *vr, mst_type *type)
{
    long i = f ? mst_md_find(f->md, name) : -1;
    if (i < 0)
        return -1;
    if (vr)
        *vr = f->md->vars[i].vr;
    if (type)
        *type = f->md->vars[i].type;
    return 0;
}

/* Checks that function `i` may be called now and exists; logs and returns 0 if not. */
static int allowed(mst_fmu *f, int i, unsigned mask)
{
    if (!f)
        return 0;
    if (!f->fn[i]) {
        mst_log(f, 3, "%s: %s is not exported by the FMU: not called", f->label, mst_fn_names[i]);
        return 0;
    }
    if (!(mask & B(f->state))) {
        mst_log(f, 3, "%s: %s: illegal call sequence (the FMU is %s): not called", f->label, mst_fn_names[i],
                mst_state_names[f->state]);
        return 0;
    }
    return 1;
}

/* Records the status of a call: error/fatal change the state and are reported. */
static int after(mst_fmu *f, int i, int status)
{
    if (status >= fmi2Error || status < 0) {
        mst_log(f, status >= fmi2Fatal ? fmi2Fatal : fmi2Error, "%s: %s returned %s", f->label, mst_fn_names[i],
                status_name(status));
        if (f->state != S_NONE)
            f->state = status == fmi2Error ? S_ERROR : S_FATAL;
    }
    return status;
}

#define ANY_INSTANCE (B(S_INSTANTIATED) | B(S_INIT) | B(S_STEP) | B(S_TERMINATED) | B(S_ERROR))
#define GET_STATES (B(S_INIT) | B(S_STEP) | B(S_TERMINATED) | B(S_ERROR))
#define SET_STATES (B(S_INSTANTIATED) | B(S_INIT) | B(S_STEP))

/* file:// URI of <dir>/resources with every byte outside the unreserved set and '/' percent-encoded. */
static char *resource_uri(const char *dir)
{
    size_t n = strlen(dir);
    char *u = malloc(3 * n + 32);
    if (!u)
        return NULL;
    size_t k = 0;
    memcpy(u, "file://", 7);
    k = 7;
    for (const unsigned char *s = (const unsigned char *)dir; *s; ++s) {
        if ((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9') || strchr("-._~/", *s))
            u[k++] = (char)*s;
        else
            k += (size_t)sprintf(u + k, "%%%02X", *s);
    }
    strcpy(u + k, "/resources");
    return u;
}

int mst_fmu_instantiate(mst_fmu *f, const char *instance_name)
{
    if (!allowed(f, F_Instantiate, B(S_NONE)))
        return fmi2Error;
    free(f->instance_name);
    f->first_error[0] = '\0';
    f->instance_name = dupstr(instance_name ? instance_name : f->md->model_identifier);
    char *uri = resource_uri(f->dir);
    if (!f->instance_name || !uri) {
        free(uri);
        mst_log(f, fmi2Error, "%s: fmi2Instantiate: out of memory", f->label);
        return fmi2Error;
    }
    f->c = FN(f, fmi2InstantiateTYPE, F_Instantiate)(f->instance_name, fmi2CoSimulation, f->md->guid, uri,
                                                      &f->fmi_cb, fmi2False, f->cb.debug_logging ? fmi2True : fmi2False);
    free(uri);
    if (!f->c) {
        mst_log(f, fmi2Error, "%s: fmi2Instantiate returned NULL", f->label);
        return fmi2Error;
    }
    f->state = S_INSTANTIATED;
    return fmi2OK;
}

int mst_fmu_setup(mst_fmu *f, double t_start, int has_stop, double t_stop)
{
    if (!allowed(f, F_SetupExperiment, B(S_INSTANTIATED)))
        return fmi2Error;
    const mst_md *md = f->md;
    int tol = md->has_default_tolerance;
    return after(f, F_SetupExperiment,
                 FN(f, fmi2SetupExperimentTYPE, F_SetupExperiment)(f->c, tol ? fmi2True : fmi2False,
                                                                   tol ? md->default_tolerance : 0.0, t_start,
                                                                   has_stop ? fmi2True : fmi2False, t_stop));
}

int mst_fmu_enter_init(mst_fmu *f)
{
    if (!allowed(f, F_EnterInitializationMode, B(S_INSTANTIATED)))
        return fmi2Error;
    int s = FN(f, fmi2EnterInitializationModeTYPE, F_EnterInitializationMode)(f->c);
    if (s < fmi2Error)
        f->state = S_INIT;
    return after(f, F_EnterInitializationMode, s);
}

int mst_fmu_exit_init(mst_fmu *f)
{
    if (!allowed(f, F_ExitInitializationMode, B(S_INIT)))
        return fmi2Error;
    int s = FN(f, fmi2ExitInitializationModeTYPE, F_ExitInitializationMode)(f->c);
    if (s < fmi2Error)
        f->state = S_STEP;
    return after(f, F_ExitInitializationMode, s);
}

int mst_fmu_do_step(mst_fmu *f, double t, double h)
{
    if (!allowed(f, F_DoStep, B(S_STEP)))
        return fmi2Error;
    int s = FN(f, fmi2DoStepTYPE, F_DoStep)(f->c, t, h, fmi2True);
    if (s == fmi2Discard || s == fmi2Pending)
        mst_log(f, fmi2Warning, "%s: fmi2DoStep(t=%.17g, h=%.17g) returned %s", f->label, t, h, status_name(s));
    return after(f, F_DoStep, s);
}

int mst_fmu_terminate(mst_fmu *f)
{
    if (!allowed(f, F_Terminate, B(S_STEP)))
        return fmi2Error;
    int s = FN(f, fmi2TerminateTYPE, F_Terminate)(f->c);
    if (s < fmi2Error)
        f->state = S_TERMINATED;
    return after(f, F_Terminate, s);
}

int mst_fmu_reset(mst_fmu *f)
{
    if (!allowed(f, F_Reset, ANY_INSTANCE))
        return fmi2Error;
    f->first_error[0] = '\0';
    int s = FN(f, fmi2ResetTYPE, F_Reset)(f->c);
    if (s < fmi2Error)
        f->state = S_INSTANTIATED;
    return after(f, F_Reset, s);
}

/* One wrapper body for the six typed get/set functions. */
#define ACCESS(I, T, MASK, ...)                                                                              \
    do {                                                                                                     \
        if (!allowed(f, I, MASK))                                                                            \
            return fmi2Error;                                                                                \
        if (n == 0)                                                                                          \
            return fmi2OK;                                                                                   \
        return after(f, I, FN(f, T, I)(f->c, vr, n, __VA_ARGS__));                                           \
    } while (0)

int mst_fmu_get_real(mst_fmu *f, const unsigned *vr, size_t n, double *v)
{
    ACCESS(F_GetReal, fmi2GetRealTYPE, GET_STATES, v);
}
int mst_fmu_set_real(mst_fmu *f, const unsigned *vr, size_t n, const double *v)
{
    ACCESS(F_SetReal, fmi2SetRealTYPE, SET_STATES, v);
}
int mst_fmu_get_integer(mst_fmu *f, const unsigned *vr, size_t n, int *v)
{
    ACCESS(F_GetInteger, fmi2GetIntegerTYPE, GET_STATES, v);
}
int mst_fmu_set_integer(mst_fmu *f, const unsigned *vr, size_t n, const int *v)
{
    ACCESS(F_SetInteger, fmi2SetIntegerTYPE, SET_STATES, v);
}
int mst_fmu_get_boolean(mst_fmu *f, const unsigned *vr, size_t n, int *v)
{
    ACCESS(F_GetBoolean, fmi2GetBooleanTYPE, GET_STATES, v);
}
int mst_fmu_set_boolean(mst_fmu *f, const unsigned *vr, size_t n, const int *v)
{
    ACCESS(F_SetBoolean, fmi2SetBooleanTYPE, SET_STATES, v);
}

/* Strings: the pointers fmi2GetString returns belong to the FMU, valid until its next call. */
int mst_fmu_get_string(mst_fmu *f, const unsigned *vr, size_t n, const char **v)
{
    ACCESS(F_GetString, fmi2GetStringTYPE, GET_STATES, v);
}
int mst_fmu_set_string(mst_fmu *f, const unsigned *vr, size_t n, const char *const *v)
{
    ACCESS(F_SetString, fmi2SetStringTYPE, SET_STATES, v);
}

/* fmi2GetXXXStatus: after a step returned fmi2Discard (the FMU is still stepping), or when terminated. */
#define STATUS_STATES (B(S_STEP) | B(S_TERMINATED) | B(S_ERROR))
int mst_fmu_get_real_status(mst_fmu *f, int kind, double *v)
{
    if (!allowed(f, F_GetRealStatus, STATUS_STATES))
        return fmi2Error;
    fmi2Real x = 0;
    int s = FN(f, fmi2GetRealStatusTYPE, F_GetRealStatus)(f->c, (fmi2StatusKind)kind, &x);
    *v = x;
    return after(f, F_GetRealStatus, s);
}
int mst_fmu_get_boolean_status(mst_fmu *f, int kind, int *v)
{
    if (!allowed(f, F_GetBooleanStatus, STATUS_STATES))
        return fmi2Error;
    fmi2Boolean x = fmi2False;
    int s = FN(f, fmi2GetBooleanStatusTYPE, F_GetBooleanStatus)(f->c, (fmi2StatusKind)kind, &x);
    *v = x != fmi2False;
    return after(f, F_GetBooleanStatus, s);
}

static const mst_var *var_by_name(mst_fmu *f, const char *name, const char *fn)
{
    long i = f ? mst_md_find(f->md, name) : -1;
    if (i < 0) {
        if (f)
            mst_log(f, fmi2Error, "%s: %s: no variable named \"%s\"", f->label, fn, name ? name : "(null)");
        return NULL;
    }
    return &f->md->vars[i];
}

int mst_fmu_get_by_name(mst_fmu *f, const char *name, double *v)
{
    const mst_var *var = var_by_name(f, name, "get");
    if (!var)
        return fmi2Error;
    int iv = 0, s;
    switch (var->type) {
    case MST_REAL:
        return mst_fmu_get_real(f, &var->vr, 1, v);
    case MST_INTEGER:
    case MST_ENUMERATION:
        s = mst_fmu_get_integer(f, &var->vr, 1, &iv);
        *v = iv;
        return s;
    case MST_BOOLEAN:
        s = mst_fmu_get_boolean(f, &var->vr, 1, &iv);
        *v = iv ? 1.0 : 0.0;
        return s;
    default:
        mst_log(f, fmi2Error, "%s: get: variable \"%s\" is a String, not a number", f->label, name);
        return fmi2Error;
    }
}

int mst_fmu_set_by_name(mst_fmu *f, const char *name, double v)
{
    const mst_var *var = var_by_name(f, name, "set");
    if (!var)
        return fmi2Error;
    int iv;
    switch (var->type) {
    case MST_REAL:
        return mst_fmu_set_real(f, &var->vr, 1, &v);
    case MST_INTEGER:
    case MST_ENUMERATION:
        if (!(v == floor(v)) || v < -2147483648.0 || v > 2147483647.0) {
            mst_log(f, fmi2Error, "%s: set: variable \"%s\" is an %s: %.17g is not a 32-bit integer", f->label, name,
                    mst_type_name(var->type), v);
            return fmi2Error;
        }
        iv = (int)v;
        return mst_fmu_set_integer(f, &var->vr, 1, &iv);
    case MST_BOOLEAN:
        iv = v != 0.0;
        return mst_fmu_set_boolean(f, &var->vr, 1, &iv);
    default:
        mst_log(f, fmi2Error, "%s: set: variable \"%s\" is a String, not a number", f->label, name);
        return fmi2Error;
    }
}

int mst_fmu_dirder(mst_fmu *f, const unsigned *unknown, size_t n_unknown, const unsigned *known, size_t n_known,
                   const double *dv_known, double *dv_unknown)
{
    if (!allowed(f, F_GetDirectionalDerivative, GET_STATES))
        return fmi2Error;
    if (!f->md->provides_dirder) {
        mst_log(f, fmi2Error, "%s: fmi2GetDirectionalDerivative: the FMU does not declare "
                "providesDirectionalDerivative=\"true\": not called", f->label);
        return fmi2Error;
    }
    return after(f, F_GetDirectionalDerivative,
                 FN(f, fmi2GetDirectionalDerivativeTYPE, F_GetDirectionalDerivative)(f->c, unknown, n_unknown, known,
                                                                                     n_known, dv_known, dv_unknown));
}

static int state_capable(mst_fmu *f, int i, int need_serialize)
{
    if (!f->md->can_get_set_state || (need_serialize && !f->md->can_serialize_state)) {
        mst_log(f, fmi2Error, "%s: %s: the FMU does not declare %s=\"true\": not called", f->label, mst_fn_names[i],
                need_serialize && f->md->can_get_set_state ? "canSerializeFMUstate" : "canGetAndSetFMUstate");
        return 0;
    }
    return 1;
}

int mst_fmu_get_state(mst_fmu *f, mst_fmu_state **s)
{
    if (!s || !allowed(f, F_GetFMUstate, ANY_INSTANCE) || !state_capable(f, F_GetFMUstate, 0))
        return fmi2Error;
    mst_fmu_state *w = *s;
    int fresh = !w;
    if (fresh && !(w = calloc(1, sizeof *w))) {
        mst_log(f, fmi2Error, "%s: fmi2GetFMUstate: out of memory", f->label);
        return fmi2Error;
    }
    int st = FN(f, fmi2GetFMUstateTYPE, F_GetFMUstate)(f->c, &w->s);
    if (fresh) {
        if (st >= fmi2Error || !w->s) {
            free(w);
            if (st < fmi2Error) {
                mst_log(f, fmi2Error, "%s: fmi2GetFMUstate returned no state", f->label);
                return fmi2Error;
            }
        } else {
            w->next = f->states;
            if (f->states)
                f->states->prev = w;
            f->states = w;
            *s = w;
        }
    }
    return after(f, F_GetFMUstate, st);
}

int mst_fmu_set_state(mst_fmu *f, const mst_fmu_state *s)
{
    if (!s || !allowed(f, F_SetFMUstate, ANY_INSTANCE) || !state_capable(f, F_SetFMUstate, 0))
        return fmi2Error;
    return after(f, F_SetFMUstate, FN(f, fmi2SetFMUstateTYPE, F_SetFMUstate)(f->c, s->s));
}

void mst_fmu_free_state(mst_fmu *f, mst_fmu_state **s)
{
    if (!f || !s || !*s)
        return;
    mst_fmu_state *w = *s;
    if (f->c && f->state != S_FATAL && w->s && f->fn[F_FreeFMUstate])
        after(f, F_FreeFMUstate, FN(f, fmi2FreeFMUstateTYPE, F_FreeFMUstate)(f->c, &w->s));
    if (w->prev)
        w->prev->next = w->next;
    else
        f->states = w->next;
    if (w->next)
        w->next->prev = w->prev;
    free(w);
    *s = NULL;
}

int mst_fmu_serialize_state(mst_fmu *f, const mst_fmu_state *s, unsigned char **bytes, size_t *n)
{
    if (!s || !bytes || !n || !allowed(f, F_SerializedFMUstateSize, ANY_INSTANCE) ||
        !allowed(f, F_SerializeFMUstate, ANY_INSTANCE) || !state_capable(f, F_SerializeFMUstate, 1))
        return fmi2Error;
    size_t size = 0;
    int st = after(f, F_SerializedFMUstateSize,
                   FN(f, fmi2SerializedFMUstateSizeTYPE, F_SerializedFMUstateSize)(f->c, s->s, &size));
    if (st >= fmi2Error)
        return st;
    unsigned char *b = malloc(size ? size : 1);
    if (!b) {
        mst_log(f, fmi2Error, "%s: fmi2SerializeFMUstate: cannot allocate %zu bytes", f->label, size);
        return fmi2Error;
    }
    int st2 = after(f, F_SerializeFMUstate,
                    FN(f, fmi2SerializeFMUstateTYPE, F_SerializeFMUstate)(f->c, s->s, (fmi2Byte *)b, size));
    if (st2 >= fmi2Error) {
        free(b);
        return st2;
    }
    *bytes = b;
    *n = size;
    return st2 > st ? st2 : st;
}

int mst_fmu_deserialize_state(mst_fmu *f, const unsigned char *bytes, size_t n, mst_fmu_state **s)
{
    if (!s || (!bytes && n) || !allowed(f, F_DeSerializeFMUstate, ANY_INSTANCE) ||
        !state_capable(f, F_DeSerializeFMUstate, 1))
        return fmi2Error;
    fmi2FMUstate fs = NULL;
    int st = after(f, F_DeSerializeFMUstate,
                   FN(f, fmi2DeSerializeFMUstateTYPE, F_DeSerializeFMUstate)(f->c, (const fmi2Byte *)bytes, n, &fs));
    if (st >= fmi2Error)
        return st;
    if (*s) {
        /* Replace the FMU state held by *s. */
        if ((*s)->s && f->fn[F_FreeFMUstate])
            FN(f, fmi2FreeFMUstateTYPE, F_FreeFMUstate)(f->c, &(*s)->s);
        (*s)->s = fs;
        return st;
    }
    mst_fmu_state *w = calloc(1, sizeof *w);
    if (!w) {
        FN(f, fmi2FreeFMUstateTYPE, F_FreeFMUstate)(f->c, &fs);
        mst_log(f, fmi2Error, "%s: fmi2DeSerializeFMUstate: out of memory", f->label);
        return fmi2Error;
    }
    w->s = fs;
    w->next = f->states;
    if (f->states)
        f->states->prev = w;
    f->states = w;
    *s = w;
    return st;
}
