/* fuzz_state.c: fuzz target of FMU state deserialisation (fmi2DeSerializeFMUstate of every unit).
 *
 * The input is an edit script applied to a genuine serialised state, so that fuzzing reaches the payload
 * validation instead of stopping at the magic or the checksum: byte 0 chooses the unit (mod 4: Trim,
 * Mission, Aerodynamics, Structure) and the state (bit 2: before or after one step); then records of 6
 * bytes (u16 word index into the payload, u32 value, little-endian) overwrite 4-byte words of the payload.
 * The FNV checksum is then recomputed, as a hostile user would. The blob is deserialised; if accepted it
 * is set, every Real output read and one step taken: a state a unit accepts must be safe to use. The
 * units are dlopened from FUZZ_STAGE_DIR/<Unit> (compiled in: the build's unzipped FMUs) with fmi2_dl.h.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common/fmi2_dl.h"
#include "fmu_hash.h"
#include "fuzz_target.h"
#include "mst_md.h"

log_sink *log_sink_expected;
static log_sink fuzz_sink;
static const fmi2CallbackFunctions fuzz_cb = {log_sink_logger, NULL, NULL, NULL, &fuzz_sink};
static const char *const fuzz_units[4] = {"Trim", "Mission", "Aerodynamics", "Structure"};

typedef struct fuzz_unit {
    fmi2_api api;
    fmi2Component c;
    mst_md *md;
    fmi2FMUstate good;      /* the state to return to after each input */
    unsigned char *blob[2]; /* serialised: initialised; after one step */
    size_t n, payload;      /* blob size; offset of the payload (after the header) */
    double h;               /* s, the default step */
} fuzz_unit;

static fuzz_unit fuzz_u[4];
int fuzz_state_step = 1; /* 0: do not take the step after an accepted state (the exhaustive sweep) */

static void fuzz_free_units(void)
{
    for (int k = 0; k < 4; ++k) {
        fuzz_unit *u = &fuzz_u[k];
        if (!u->c)
            continue;
        u->api.FreeFMUstate(u->c, &u->good);
        u->api.FreeInstance(u->c);
        fmi2_dl_close(&u->api);
        free(u->blob[0]);
        free(u->blob[1]);
        mst_md_free(&u->md);
    }
}

static fuzz_unit *fuzz_unit_get(int k)
{
    fuzz_unit *u = &fuzz_u[k];
    if (u->c)
        return u;
    char so[4200], xml[4200], uri[4300], err[1024];
    snprintf(so, sizeof so, "%s/%s/binaries/linux64/%s.so", FUZZ_STAGE_DIR, fuzz_units[k], fuzz_units[k]);
    snprintf(xml, sizeof xml, "%s/%s/modelDescription.xml", FUZZ_STAGE_DIR, fuzz_units[k]);
    snprintf(uri, sizeof uri, "file://%s/%s/resources", FUZZ_STAGE_DIR, fuzz_units[k]);
    log_sink_expected = &fuzz_sink;
    if (fmi2_dl_load(&u->api, so) != 0 || !(u->md = mst_md_parse(xml, err, sizeof err)))
        abort();
    u->c = u->api.Instantiate(fuzz_units[k], fmi2CoSimulation, u->md->guid, uri, &fuzz_cb, fmi2False, fmi2False);
    if (!u->c || u->api.SetupExperiment(u->c, fmi2False, 0, 0.0, fmi2False, 0) > fmi2Warning ||
        u->api.EnterInitializationMode(u->c) > fmi2Warning || u->api.ExitInitializationMode(u->c) > fmi2Warning)
        abort();
    u->h = u->md->has_default_step ? u->md->default_step : 1.0;
    for (int w = 0; w < 2; ++w) {
        fmi2FMUstate s = NULL;
        if (w == 1 && u->api.DoStep(u->c, 0.0, u->h, fmi2True) > fmi2Warning)
            abort();
        if (u->api.GetFMUstate(u->c, &s) != fmi2OK || u->api.SerializedFMUstateSize(u->c, s, &u->n) != fmi2OK ||
            !(u->blob[w] = malloc(u->n)) || u->api.SerializeFMUstate(u->c, s, (fmi2Byte *)u->blob[w], u->n) != fmi2OK)
            abort();
        if (w == 0)
            u->good = s;
        else
            u->api.FreeFMUstate(u->c, &s);
    }
    u->payload = 62 + strlen(fuzz_units[k]); /* fmu_state.c: 62-byte header with the identifier inside */
    static int registered;
    if (!registered++)
        atexit(fuzz_free_units);
    return u;
}

size_t fuzz_state_words(int k)
{
    const fuzz_unit *u = fuzz_unit_get(k);
    return (u->n - 8 - u->payload) / 4;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    fuzz_unit *u = fuzz_unit_get(data[0] % 4);
    const int w = (data[0] >> 2) & 1;
    unsigned char *b = malloc(u->n);
    if (!b)
        return 0;
    memcpy(b, u->blob[w], u->n);
    const size_t end = u->n - 8, words = (end - u->payload) / 4;
    for (size_t i = 1; i + 6 <= size; i += 6) {
        size_t off = u->payload + 4 * ((data[i] | (size_t)data[i + 1] << 8) % words);
        memcpy(b + off, data + i + 2, 4); /* the blob is little-endian, like the script */
    }
    uint64_t h = fmu_fnv1a(FMU_FNV_BASIS, b, end);
    for (int i = 0; i < 8; ++i)
        b[end + i] = (unsigned char)(h >> (8 * i));
    fmi2FMUstate s = NULL;
    log_sink_clear(&fuzz_sink);
    if (u->api.DeSerializeFMUstate(u->c, (const fmi2Byte *)b, u->n, &s) == fmi2OK && s) {
        if (u->api.SetFMUstate(u->c, s) <= fmi2Warning) {
            for (size_t i = 0; i < u->md->n_vars; ++i)
                if (u->md->vars[i].causality == MST_OUTPUT && u->md->vars[i].type == MST_REAL) {
                    double v;
                    u->api.GetReal(u->c, &u->md->vars[i].vr, 1, &v);
                }
            if (fuzz_state_step)
                u->api.DoStep(u->c, w * u->h, u->h, fmi2True);
        }
        u->api.FreeFMUstate(u->c, &s);
    }
    free(b);
    /* back to the genuine state (an accepted nonsense state may have moved the instance to error) */
    if (u->api.SetFMUstate(u->c, u->good) > fmi2Warning)
        abort();
    return 0;
}
