/* fmu_state.c: fmi2Get/Set/FreeFMUstate and their serialisation.
 *
 * An FMU state is the unit's POD state bytes plus the layer's fmu_layer_state (state-machine state, time
 * base and step counters, dirty flag), so a restored instance continues exactly where it was saved.
 * Serialised format (all integers little-endian, doubles as their IEEE-754 bit pattern, little-endian):
 *   off 0   8 bytes  magic "ACSFMUS" + NUL
 *   off 8   u32      format version (1)
 *   off 12  38 bytes GUID of the unit ("{...}", no NUL)
 *   off 50  u32      L = length of the model identifier
 *   off 54  L bytes  model identifier
 *   54+L    u64      P = payload size = 8 * FMU_LAYER_STATE_FIELDS + state_size
 *   62+L    P bytes  payload: the layer fields in declaration order, then the state bytes
 *   62+L+P  u64      FNV-1a 64 of bytes [0, 62+L+P)
 * Deserialisation checks, in order: length, magic, version, GUID and identifier, payload size, total size,
 * checksum, then the payload itself (the checksum only detects accidents; anyone can recompute it): the
 * state-machine value, flags 0/1, counters >= 0, times finite, every declared variable in its range, and
 * the unit's own fields (unit->state_check). State blobs are trusted only after this validation; any
 * failure is fmi2Error with a message saying which field and value.
 * unit->state_restored runs after fmi2SetFMUstate (fmi2DeSerializeFMUstate only builds a state object).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmu_hash.h"
#include "fmu_instance.h"

#define SAVED_MAGIC 0x41435353544154ULL /* "ACSSTAT" */
#define SER_MAGIC "ACSFMUS"
#define SER_VERSION 1u
#define M_LIVE                                                                                              \
    (FMU_S_INSTANTIATED | FMU_S_INIT | FMU_S_STEP_COMPLETE | FMU_S_STEP_FAILED | FMU_S_STEP_CANCELED |       \
     FMU_S_TERMINATED | FMU_S_ERROR)

typedef struct fmu_saved {
    uint64_t magic;
    char guid[39];
    fmu_layer_state ls;
    size_t size;
    unsigned char *bytes;
} fmu_saved;

static fmu_saved *saved_new(size_t size)
{
    fmu_saved *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    s->bytes = calloc(1, size ? size : 1);
    if (!s->bytes) {
        free(s);
        return NULL;
    }
    s->magic = SAVED_MAGIC;
    s->size = size;
    return s;
}

static void saved_free(fmu_saved *s)
{
    s->magic = 0;
    free(s->bytes);
    free(s);
}

/* 0 if `p` is a state object of this unit, else logs and returns -1. */
static int check_saved(fmu_instance *in, const char *fname, const fmu_saved *s)
{
    if (!s) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: FMU state is NULL", fname);
        return -1;
    }
    if (s->magic != SAVED_MAGIC) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: %p is not an FMU state of this FMU (freed or foreign)", fname,
                     (const void *)s);
        return -1;
    }
    if (strcmp(s->guid, in->guid) != 0 || s->size != in->unit->state_size) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: FMU state of GUID %s does not belong to %s (GUID %s)", fname,
                     s->guid, in->unit->model_identifier, in->guid);
        return -1;
    }
    return 0;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    fmu_instance *in = c;
    if (!fmu_inst_allowed(in, "fmi2GetFMUstate", M_LIVE))
        return fmi2Error;
    if (!FMUstate) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "fmi2GetFMUstate: FMUstate pointer is NULL");
        return fmi2Error;
    }
    fmu_saved *s = *FMUstate;
    if (s) {
        if (check_saved(in, "fmi2GetFMUstate", s) != 0)
            return fmi2Error;
    } else if (!(s = saved_new(in->unit->state_size))) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "fmi2GetFMUstate: out of memory for %zu bytes",
                     in->unit->state_size);
        return fmi2Error;
    }
    memcpy(s->guid, in->guid, sizeof s->guid);
    s->ls = in->ls;
    memcpy(s->bytes, in->state, in->unit->state_size);
    *FMUstate = s;
    fmu_inst_log(in, fmi2OK, FMU_CAT_CALLS, "fmi2GetFMUstate -> %p", (void *)s);
    return fmi2OK;
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate)
{
    fmu_instance *in = c;
    if (!fmu_inst_allowed(in, "fmi2SetFMUstate", M_LIVE))
        return fmi2Error;
    const fmu_saved *s = FMUstate;
    if (check_saved(in, "fmi2SetFMUstate", s) != 0)
        return fmi2Error;
    memcpy(in->state, s->bytes, in->unit->state_size);
    in->ls = s->ls;
    if (in->unit->state_restored)
        in->unit->state_restored(in->state, in->work);
    fmu_inst_log(in, fmi2OK, FMU_CAT_CALLS, "fmi2SetFMUstate(%p)", FMUstate);
    return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    fmu_instance *in = c;
    if (!fmu_inst_allowed(in, "fmi2FreeFMUstate", M_LIVE))
        return fmi2Error;
    if (!FMUstate || !*FMUstate)
        return fmi2OK; /* freeing nothing is a no-op, as free(NULL) */
    if (check_saved(in, "fmi2FreeFMUstate", *FMUstate) != 0)
        return fmi2Error;
    saved_free(*FMUstate);
    *FMUstate = NULL;
    return fmi2OK;
}

/* ---- serialisation ---- */

static size_t ser_size(const fmu_instance *in)
{
    return 62 + strlen(in->unit->model_identifier) + 8 * FMU_LAYER_STATE_FIELDS + in->unit->state_size + 8;
}

static void put_u64(unsigned char *p, uint64_t v)
{
    for (int i = 0; i < 8; ++i)
        p[i] = (unsigned char)(v >> (8 * i));
}
static uint64_t get_u64(const unsigned char *p)
{
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i)
        v |= (uint64_t)p[i] << (8 * i);
    return v;
}
static void put_u32(unsigned char *p, uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        p[i] = (unsigned char)(v >> (8 * i));
}
static uint32_t get_u32(const unsigned char *p)
{
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
        v |= (uint32_t)p[i] << (8 * i);
    return v;
}
static uint64_t dbits(double d)
{
    uint64_t u;
    memcpy(&u, &d, 8);
    return u;
}
static double bitsd(uint64_t u)
{
    double d;
    memcpy(&d, &u, 8);
    return d;
}

static void layer_to_words(const fmu_layer_state *ls, uint64_t w[FMU_LAYER_STATE_FIELDS])
{
    w[0] = (uint64_t)ls->fsm, w[1] = (uint64_t)ls->dirty, w[2] = (uint64_t)ls->has_stop, w[3] = (uint64_t)ls->n_cur;
    w[4] = ls->n_total, w[5] = dbits(ls->t_start), w[6] = dbits(ls->t_stop), w[7] = dbits(ls->t_base);
    w[8] = dbits(ls->h_cur), w[9] = dbits(ls->t_last_ok);
}
static void words_to_layer(const uint64_t w[FMU_LAYER_STATE_FIELDS], fmu_layer_state *ls)
{
    ls->fsm = (int64_t)w[0], ls->dirty = (int64_t)w[1], ls->has_stop = (int64_t)w[2], ls->n_cur = (int64_t)w[3];
    ls->n_total = w[4], ls->t_start = bitsd(w[5]), ls->t_stop = bitsd(w[6]), ls->t_base = bitsd(w[7]);
    ls->h_cur = bitsd(w[8]), ls->t_last_ok = bitsd(w[9]);
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size)
{
    fmu_instance *in = c;
    if (!fmu_inst_allowed(in, "fmi2SerializedFMUstateSize", M_LIVE))
        return fmi2Error;
    if (check_saved(in, "fmi2SerializedFMUstateSize", FMUstate) != 0)
        return fmi2Error;
    if (!size) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "fmi2SerializedFMUstateSize: size pointer is NULL");
        return fmi2Error;
    }
    *size = ser_size(in);
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[], size_t size)
{
    fmu_instance *in = c;
    if (!fmu_inst_allowed(in, "fmi2SerializeFMUstate", M_LIVE))
        return fmi2Error;
    const fmu_saved *s = FMUstate;
    if (check_saved(in, "fmi2SerializeFMUstate", s) != 0)
        return fmi2Error;
    size_t need = ser_size(in);
    if (!serializedState || size < need) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR,
                     "fmi2SerializeFMUstate: buffer %s of %zu bytes, need %zu (fmi2SerializedFMUstateSize)",
                     serializedState ? "too small" : "NULL", size, need);
        return fmi2Error;
    }
    unsigned char *p = (unsigned char *)serializedState;
    size_t L = strlen(in->unit->model_identifier), P = 8 * FMU_LAYER_STATE_FIELDS + in->unit->state_size;
    memcpy(p, SER_MAGIC, 8);
    put_u32(p + 8, SER_VERSION);
    memcpy(p + 12, s->guid, 38);
    put_u32(p + 50, (uint32_t)L);
    memcpy(p + 54, in->unit->model_identifier, L);
    put_u64(p + 54 + L, P);
    uint64_t w[FMU_LAYER_STATE_FIELDS];
    layer_to_words(&s->ls, w);
    for (int i = 0; i < FMU_LAYER_STATE_FIELDS; ++i)
        put_u64(p + 62 + L + 8 * (size_t)i, w[i]);
    memcpy(p + 62 + L + 8 * FMU_LAYER_STATE_FIELDS, s->bytes, in->unit->state_size);
    put_u64(p + 62 + L + P, fmu_fnv1a(FMU_FNV_BASIS, p, 62 + L + P));
    return fmi2OK;
}

static int valid_fsm(int64_t f)
{
    return f == FMU_S_INSTANTIATED || f == FMU_S_INIT || f == FMU_S_STEP_COMPLETE || f == FMU_S_STEP_FAILED ||
           f == FMU_S_STEP_CANCELED || f == FMU_S_TERMINATED || f == FMU_S_ERROR;
}

/* The payload's fields, validated before use; NULL if valid, else why (written into buf). */
static const char *check_payload(const fmu_instance *in, const fmu_layer_state *ls, const unsigned char *bytes,
                                 char *buf, size_t n)
{
    if (!valid_fsm(ls->fsm))
        return "invalid state-machine value in the payload";
    if ((ls->dirty != 0 && ls->dirty != 1) || (ls->has_stop != 0 && ls->has_stop != 1) || ls->n_cur < 0) {
        snprintf(buf, n, "layer flags dirty %lld, has_stop %lld or step count %lld out of range", (long long)ls->dirty,
                 (long long)ls->has_stop, (long long)ls->n_cur);
        return buf;
    }
    const double t[5] = {ls->t_start, ls->t_base, ls->h_cur, ls->t_last_ok, ls->has_stop ? ls->t_stop : 0.0};
    static const char *const tn[5] = {"start time", "time base", "step size", "last successful time", "stop time"};
    for (int i = 0; i < 5; ++i)
        if (!isfinite(t[i]) || (i == 2 && t[i] < 0.0)) {
            snprintf(buf, n, "%s %g is not a finite time%s", tn[i], t[i], i == 2 ? " >= 0" : "");
            return buf;
        }
    for (size_t k = 0; k < in->vars->n; ++k) {
        const fmu_var *x = &in->vars->v[k];
        double v;
        if (x->type == FMU_REAL) {
            if (x->causality != FMU_PARAMETER && x->causality != FMU_INPUT)
                continue; /* outputs and locals may hold NaN until computed */
            memcpy(&v, bytes + x->offset, sizeof v);
            if (!isfinite(v) && !(x->has_start && !isfinite(x->start)))
                goto bad;
        } else {
            int iv;
            memcpy(&iv, bytes + x->offset, sizeof iv);
            v = iv;
            if (x->type == FMU_BOOLEAN && iv != 0 && iv != 1)
                goto bad;
        }
        if ((x->has_min && v < x->min) || (x->has_max && v > x->max))
            goto bad;
        continue;
    bad:
        snprintf(buf, n, "variable '%s' holds %g, outside its declared range [%g, %g]", x->name, v,
                 x->has_min ? x->min : -HUGE_VAL, x->has_max ? x->max : HUGE_VAL);
        return buf;
    }
    if (in->unit->state_check) {
        /* the payload sits at any offset of the caller's bytes: the unit's struct gets an aligned copy */
        void *aligned = malloc(in->unit->state_size ? in->unit->state_size : 1);
        if (!aligned)
            return "out of memory while validating the state";
        memcpy(aligned, bytes, in->unit->state_size);
        const int bad = in->unit->state_check(aligned, buf, n) != 0;
        free(aligned);
        if (bad)
            return buf;
    }
    return NULL;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *FMUstate)
{
    static const char *fn = "fmi2DeSerializeFMUstate";
    fmu_instance *in = c;
    if (!fmu_inst_allowed(in, fn, M_LIVE))
        return fmi2Error;
    if (!FMUstate || (size > 0 && !serializedState)) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: %s pointer is NULL", fn, !FMUstate ? "FMUstate" : "byte");
        return fmi2Error;
    }
    if (*FMUstate && check_saved(in, fn, *FMUstate) != 0)
        return fmi2Error;
    const unsigned char *p = (const unsigned char *)serializedState;
    size_t L = strlen(in->unit->model_identifier), P = 8 * FMU_LAYER_STATE_FIELDS + in->unit->state_size;
    size_t need = ser_size(in);
    const char *what = NULL;
    char why[256];
    if (size < 62 || memcmp(p, SER_MAGIC, 8) != 0) {
        what = size < 62 ? "too short to be an aerocosim FMU state" : "bad magic: not an aerocosim FMU state";
    } else if (get_u32(p + 8) != SER_VERSION) {
        snprintf(why, sizeof why, "format version %u, this FMU reads version %u", (unsigned)get_u32(p + 8), SER_VERSION);
        what = why;
    } else if (memcmp(p + 12, in->guid, 38) != 0 || get_u32(p + 50) != L || size < 54 + L ||
               memcmp(p + 54, in->unit->model_identifier, L) != 0) {
        snprintf(why, sizeof why, "state of another FMU (GUID %.38s), this is %s with GUID %s", (const char *)p + 12,
                 in->unit->model_identifier, in->guid);
        what = why;
    } else if (size < 62 + L || get_u64(p + 54 + L) != P) {
        snprintf(why, sizeof why, "payload size %llu, expected %zu",
                 size < 62 + L ? 0ULL : (unsigned long long)get_u64(p + 54 + L), P);
        what = why;
    } else if (size != need) {
        snprintf(why, sizeof why, "%zu bytes given, a state of %s has %zu (truncated or padded)", size,
                 in->unit->model_identifier, need);
        what = why;
    } else if (get_u64(p + 62 + L + P) != fmu_fnv1a(FMU_FNV_BASIS, p, 62 + L + P)) {
        what = "checksum mismatch: the bytes were corrupted";
    }
    uint64_t w[FMU_LAYER_STATE_FIELDS];
    fmu_layer_state ls;
    if (!what) {
        for (int i = 0; i < FMU_LAYER_STATE_FIELDS; ++i)
            w[i] = get_u64(p + 62 + L + 8 * (size_t)i);
        words_to_layer(w, &ls);
        what = check_payload(in, &ls, p + 62 + L + 8 * FMU_LAYER_STATE_FIELDS, why, sizeof why);
    }
    if (what) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: %zu bytes rejected: %s", fn, size, what);
        return fmi2Error;
    }
    fmu_saved *s = *FMUstate ? (fmu_saved *)*FMUstate : saved_new(in->unit->state_size);
    if (!s) {
        fmu_inst_log(in, fmi2Error, FMU_CAT_ERROR, "%s: out of memory", fn);
        return fmi2Error;
    }
    memcpy(s->guid, in->guid, sizeof s->guid);
    s->ls = ls;
    memcpy(s->bytes, p + 62 + L + 8 * FMU_LAYER_STATE_FIELDS, in->unit->state_size);
    *FMUstate = s;
    return fmi2OK;
}
