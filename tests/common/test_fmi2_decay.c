/* test_fmi2_decay.c: AcsDecay through the FMI layer: lazy outputs, exact decay, directional derivatives,
 * FMU state rollback and serialisation, rejection of corrupted byte strings.
 *
 * Reference solution (closed form of x' = -k x + u with u constant on each interval):
 *   x(t) = u/k + (x(t0) - u/k) exp(-k (t - t0)),   y = 2 x + u,   dy/du = 1, dx/du = 0 at a point.
 * Tolerances: 1e-13 relative for the solution after N steps (each exact step rounds at ~1e-16, N <= 100);
 * 1e-9 relative for central differences (y is linear in u, so only rounding, ~1e-16 |y| / eps = 1e-13, is
 * left); bit-for-bit (memcmp) for restored and deserialised states, which must reproduce the same doubles.
 */
#include <math.h>
#include <stdint.h>

#include "fmi2_dl.h"
#include "test_util.h"

log_sink *log_sink_expected;
static log_sink sink;
static fmi2_api F;
static char guid[64];
static const fmi2CallbackFunctions cb = {log_sink_logger, NULL, NULL, NULL, &sink};

enum { VR_K, VR_X0, VR_U, VR_X, VR_Y, VR_TAU, VR_N, VR_FROZEN };

static fmi2Component start(double k, double x0, double u, double t0)
{
    fmi2Component c = F.Instantiate("decay", fmi2CoSimulation, guid, "file:///nonexistent/resources", &cb,
                                    fmi2False, fmi2False);
    if (!c)
        return NULL;
    fmi2ValueReference vr[3] = {VR_K, VR_X0, VR_U};
    double v[3] = {k, x0, u};
    if (F.SetReal(c, vr, 3, v) != fmi2OK || F.SetupExperiment(c, fmi2False, 0, t0, fmi2False, 0) != fmi2OK ||
        F.EnterInitializationMode(c) != fmi2OK || F.ExitInitializationMode(c) != fmi2OK) {
        F.FreeInstance(c);
        return NULL;
    }
    return c;
}

static double get1(fmi2Component c, fmi2ValueReference vr)
{
    double v = NAN;
    if (F.GetReal(c, &vr, 1, &v) != fmi2OK)
        return NAN;
    return v;
}

static int geti(fmi2Component c, fmi2ValueReference vr)
{
    int v = -1;
    F.GetInteger(c, &vr, 1, &v);
    return v;
}

static void set1(fmi2Component c, fmi2ValueReference vr, double v) { F.SetReal(c, &vr, 1, &v); }

static double closed_form(double x_start, double k, double u, double dt)
{
    return u / k + (x_start - u / k) * exp(-k * dt);
}

static void lazy_outputs(void)
{
    fmi2Component c = start(0.5, 1.5, 0.0, 0.0);
    CHECK(c != NULL, "instantiate + initialise");
    /* y = 2 x0 + u before any step; after a set of u without doStep the new y is returned */
    CHECK(get1(c, VR_Y) == 2.0 * 1.5 + 0.0, "y after init = 2 x0 (exact arithmetic)");
    set1(c, VR_U, 0.3);
    CHECK(get1(c, VR_Y) == 2.0 * 1.5 + 0.3, "get-after-set: y = 2 x0 + u without doStep");
    CHECK(get1(c, VR_X) == 1.5, "x unchanged by a set of u (a state)");
    set1(c, VR_K, 4.0);
    CHECK(get1(c, VR_TAU) == 0.25, "calculated parameter tau = 1/k follows a tunable set (1/4 exact)");
    F.FreeInstance(c);
}

static void exact_decay(void)
{
    const double k = 0.7, x0 = 1.5, u = 0.4, h = 0.1;
    const int n = 50;
    fmi2Component c = start(k, x0, u, 2.0);
    CHECK(c != NULL, "instantiate + initialise at t0 = 2");
    int ok = 1;
    for (int i = 0; i < n; ++i)
        ok &= F.DoStep(c, 2.0 + i * h, h, fmi2True) == fmi2OK; /* master time t0 + i h, like the layer's */
    CHECK(ok, "50 steps accepted");
    CHECK_REL(get1(c, VR_X), closed_form(x0, k, u, n * h), 1e-13, 1e-300, "x after 50 steps = closed form");
    CHECK_REL(get1(c, VR_Y), 2.0 * closed_form(x0, k, u, n * h) + u, 1e-13, 1e-300, "y = 2 x + u");
    CHECK(geti(c, VR_N) == n, "n_steps counts the steps");
    double t_last = 0;
    F.GetRealStatus(c, fmi2LastSuccessfulTime, &t_last);
    CHECK(t_last == 2.0 + n * h, "time = t0 + n h, the product, not a sum of 50 roundings");

    /* variable steps, a tunable change of k and a new u: piecewise closed form */
    double x_ref = closed_form(x0, k, u, n * h), t = 2.0 + n * h;
    const double hs[] = {0.05, 0.3, 0.3, 0.001, 1.7};
    const double k2 = 2.5, u2 = -0.2;
    set1(c, VR_K, k2);
    set1(c, VR_U, u2);
    for (size_t i = 0; i < sizeof hs / sizeof hs[0]; ++i) {
        CHECK(F.DoStep(c, t, hs[i], fmi2True) == fmi2OK, "variable step accepted");
        x_ref = closed_form(x_ref, k2, u2, hs[i]);
        t += hs[i];
    }
    CHECK_REL(get1(c, VR_X), x_ref, 1e-13, 1e-300, "x after variable steps with new k, u = piecewise closed form");
    F.GetRealStatus(c, fmi2LastSuccessfulTime, &t_last);
    CHECK_REL(t_last, t, 1e-15, 1e-300, "time after variable steps = sum of steps (to rounding)");

    /* frozen: a step leaves x unchanged but counts */
    int on = 1;
    fmi2ValueReference vf = VR_FROZEN;
    double x_before = get1(c, VR_X);
    CHECK(F.SetBoolean(c, &vf, 1, &on) == fmi2OK, "freeze");
    CHECK(F.DoStep(c, t_last, 0.5, fmi2True) == fmi2OK, "frozen step");
    CHECK(get1(c, VR_X) == x_before, "frozen step keeps x");
    CHECK(geti(c, VR_N) == n + 6, "and is counted");
    CHECK(sink.env_mismatch == 0, "environment passed back unchanged");
    F.FreeInstance(c);
}

static void directional_derivatives(void)
{
    fmi2Component c = start(0.9, -0.8, 0.25, 0.0);
    CHECK(c != NULL, "instantiate");
    F.DoStep(c, 0.0, 0.3, fmi2True); /* a non-trivial x */
    unsigned long long seed = 0x9e3779b97f4a7c15ULL;
    fmi2ValueReference unk[2] = {VR_X, VR_Y}, kn[1] = {VR_U};
    for (int trial = 0; trial < 8; ++trial) {
        double u0 = 2.0 * test_rand(&seed), dv = test_rand(&seed), d[2] = {NAN, NAN};
        set1(c, VR_U, u0);
        CHECK(F.GetDirectionalDerivative(c, unk, 2, kn, 1, &dv, d) == fmi2OK, "dirder call");
        const double eps = 1e-3;
        set1(c, VR_U, u0 + eps * dv);
        double xp = get1(c, VR_X), yp = get1(c, VR_Y);
        set1(c, VR_U, u0 - eps * dv);
        double xm = get1(c, VR_X), ym = get1(c, VR_Y);
        set1(c, VR_U, u0);
        CHECK_REL(d[1], (yp - ym) / (2 * eps), 1e-9, 1e-12, "dy/du . dv vs central difference");
        CHECK_ABS(d[0], (xp - xm) / (2 * eps), 1e-12, "dx/du . dv vs central difference (both 0)");
    }
    /* a known listed twice adds up: d y = dv1 + dv2 */
    fmi2ValueReference kn2[2] = {VR_U, VR_U}, uy = VR_Y;
    double dv2[2] = {0.25, 0.5}, d1 = 0;
    CHECK(F.GetDirectionalDerivative(c, &uy, 1, kn2, 2, dv2, &d1) == fmi2OK && d1 == 0.75, "repeated known sums");
    /* wrong roles */
    fmi2ValueReference vu = VR_U, vk = VR_K, vn = VR_N;
    double dv = 1, out = 0;
    log_sink_clear(&sink);
    CHECK(F.GetDirectionalDerivative(c, &vu, 1, kn, 1, &dv, &out) == fmi2Error, "input as unknown rejected");
    CHECK(log_sink_find(&sink, "'u') is not a Real output", NULL) >= 0, "names the variable");
    CHECK(F.GetDirectionalDerivative(c, &uy, 1, &vk, 1, &dv, &out) == fmi2Error, "parameter as known rejected");
    CHECK(log_sink_find(&sink, "'k') is not a Real input", NULL) >= 0, "names the parameter");
    CHECK(F.GetDirectionalDerivative(c, &vn, 1, kn, 1, &dv, &out) == fmi2Error, "Integer output rejected");
    fmi2ValueReference bad = 1000;
    CHECK(F.GetDirectionalDerivative(c, &uy, 1, &bad, 1, &dv, &out) == fmi2Error, "unknown vr rejected");
    F.FreeInstance(c);
}

typedef struct outputs {
    double x, y, t;
    int n;
} outputs;

static outputs read_out(fmi2Component c)
{
    outputs o;
    memset(&o, 0, sizeof o);
    o.x = get1(c, VR_X);
    o.y = get1(c, VR_Y);
    o.n = geti(c, VR_N);
    F.GetRealStatus(c, fmi2LastSuccessfulTime, &o.t);
    return o;
}

static int same(const outputs *a, const outputs *b) { return memcmp(a, b, sizeof *a) == 0; }

static void run(fmi2Component c, int n, double h)
{
    double t = 0;
    F.GetRealStatus(c, fmi2LastSuccessfulTime, &t);
    for (int i = 0; i < n; ++i) {
        F.DoStep(c, t, h, fmi2True);
        F.GetRealStatus(c, fmi2LastSuccessfulTime, &t);
    }
}

/* Independent FNV-1a 64 (the documented checksum of the serialised format). */
static uint64_t fnv(const unsigned char *p, size_t n)
{
    uint64_t h = 14695981039346656037ULL;
    for (size_t i = 0; i < n; ++i)
        h = (h ^ p[i]) * 1099511628211ULL;
    return h;
}

static void fix_checksum(unsigned char *b, size_t n)
{
    uint64_t h = fnv(b, n - 8);
    for (int i = 0; i < 8; ++i)
        b[n - 8 + (size_t)i] = (unsigned char)(h >> (8 * i));
}

static void fmu_state(void)
{
    fmi2Component c = start(0.6, 2.0, 0.1, 0.0);
    CHECK(c != NULL, "instantiate");
    run(c, 10, 0.1);
    set1(c, VR_U, 0.35); /* saved while outputs are stale: the dirty flag must be saved too */
    fmi2FMUstate s = NULL;
    CHECK(F.GetFMUstate(c, &s) == fmi2OK && s, "get FMU state");
    outputs o1 = read_out(c);
    run(c, 10, 0.1);
    outputs o2 = read_out(c);
    CHECK(!same(&o1, &o2), "outputs moved on");
    CHECK(F.SetFMUstate(c, s) == fmi2OK, "set FMU state");
    outputs r1 = read_out(c);
    CHECK(same(&o1, &r1), "restored outputs bit for bit (x, y, n_steps, time)");
    run(c, 10, 0.1);
    outputs r2 = read_out(c);
    CHECK(same(&o2, &r2), "re-run after rollback bit for bit");
    CHECK(F.GetFMUstate(c, &s) == fmi2OK, "update an existing FMU state in place");

    /* serialisation */
    size_t n = 0;
    CHECK(F.SerializedFMUstateSize(c, s, &n) == fmi2OK && n > 0, "serialised size");
    unsigned char *b = malloc(n), *w = malloc(n + 1);
    CHECK(F.SerializeFMUstate(c, s, (fmi2Byte *)b, n) == fmi2OK, "serialise");
    CHECK(F.SerializeFMUstate(c, s, (fmi2Byte *)b, n - 1) == fmi2Error, "serialise into a short buffer rejected");
    fmi2FMUstate d = NULL;
    CHECK(F.DeSerializeFMUstate(c, (const fmi2Byte *)b, n, &d) == fmi2OK && d, "deserialise");
    run(c, 3, 0.2);
    CHECK(F.SetFMUstate(c, d) == fmi2OK, "set deserialised state");
    outputs q = read_out(c);
    CHECK(same(&q, &r2), "deserialised state reproduces outputs bit for bit");

    /* into a second instance of the same FMU */
    fmi2Component c2 = start(3.0, 0.0, 0.0, 0.0);
    fmi2FMUstate d2 = NULL;
    CHECK(F.DeSerializeFMUstate(c2, (const fmi2Byte *)b, n, &d2) == fmi2OK && F.SetFMUstate(c2, d2) == fmi2OK,
          "deserialise and set in another instance");
    outputs q2 = read_out(c2);
    CHECK(same(&q2, &r2), "other instance reproduces outputs bit for bit");
    run(c, 7, 0.05);
    run(c2, 7, 0.05);
    outputs e1 = read_out(c), e2 = read_out(c2);
    CHECK(same(&e1, &e2), "both instances continue identically");
    CHECK(get1(c2, VR_K) == 0.6, "parameters travel with the state (k)");

    /* corrupted byte strings: every single-bit flip, every truncation, one byte too many */
    int all_flips = 1, all_trunc = 1;
    for (size_t i = 0; i < n; ++i)
        for (int bit = 0; bit < 8; bit += 3) {
            memcpy(w, b, n);
            w[i] ^= (unsigned char)(1u << bit);
            fmi2FMUstate z = NULL;
            if (F.DeSerializeFMUstate(c, (const fmi2Byte *)w, n, &z) != fmi2Error || z != NULL)
                all_flips = 0;
        }
    CHECK(all_flips, "every flipped bit (0, 3, 6 of each byte) is rejected");
    for (size_t len = 0; len < n; ++len) {
        fmi2FMUstate z = NULL;
        if (F.DeSerializeFMUstate(c, (const fmi2Byte *)b, len, &z) != fmi2Error || z != NULL)
            all_trunc = 0;
    }
    CHECK(all_trunc, "every truncation is rejected");
    memcpy(w, b, n);
    w[n] = 0;
    fmi2FMUstate z = NULL;
    log_sink_clear(&sink);
    CHECK(F.DeSerializeFMUstate(c, (const fmi2Byte *)w, n + 1, &z) == fmi2Error, "one byte too many rejected");
    CHECK(log_sink_find(&sink, "truncated or padded", NULL) >= 0, "size message");
    /* messages say which check failed: re-checksummed edits reach the specific checks */
    memcpy(w, b, n);
    w[14] = (w[14] == 'a') ? 'b' : 'a'; /* inside the GUID */
    fix_checksum(w, n);
    log_sink_clear(&sink);
    CHECK(F.DeSerializeFMUstate(c, (const fmi2Byte *)w, n, &z) == fmi2Error, "foreign GUID rejected");
    CHECK(log_sink_find(&sink, "state of another FMU", NULL) >= 0, "foreign GUID message");
    memcpy(w, b, n);
    w[8] = 2; /* format version 2 */
    fix_checksum(w, n);
    log_sink_clear(&sink);
    CHECK(F.DeSerializeFMUstate(c, (const fmi2Byte *)w, n, &z) == fmi2Error, "other version rejected");
    CHECK(log_sink_find(&sink, "format version 2", NULL) >= 0, "version message");
    memcpy(w, b, n);
    w[0] = 'X';
    log_sink_clear(&sink);
    CHECK(F.DeSerializeFMUstate(c, (const fmi2Byte *)w, n, &z) == fmi2Error, "bad magic rejected");
    CHECK(log_sink_find(&sink, "bad magic", NULL) >= 0, "magic message");
    memcpy(w, b, n);
    w[n - 20] ^= 1; /* inside the state bytes */
    log_sink_clear(&sink);
    CHECK(F.DeSerializeFMUstate(c, (const fmi2Byte *)w, n, &z) == fmi2Error, "payload corruption rejected");
    CHECK(log_sink_find(&sink, "checksum mismatch", NULL) >= 0, "checksum message");
    /* a re-checksummed payload with an impossible state-machine value (first payload word) */
    size_t L = strlen("AcsDecay");
    memcpy(w, b, n);
    w[62 + L] = 0xFF;
    fix_checksum(w, n);
    log_sink_clear(&sink);
    CHECK(F.DeSerializeFMUstate(c, (const fmi2Byte *)w, n, &z) == fmi2Error, "invalid state-machine value rejected");
    CHECK(log_sink_find(&sink, "invalid state-machine value", NULL) >= 0, "state-machine message");
    /* random byte strings of random lengths, and random edits of a valid one: rejected, never a crash
     * (under valgrind/ASan any out-of-bounds read would show) */
    unsigned long long seed = 12345;
    int all_random = 1;
    for (int trial = 0; trial < 500; ++trial) {
        size_t len = (size_t)((test_rand(&seed) + 1.0) * 0.5 * (double)(n + 1));
        memcpy(w, b, n);
        if (trial % 2)
            for (size_t i = 0; i < len && i < n; ++i)
                w[i] = (unsigned char)(test_rand(&seed) * 128 + 128);
        else
            w[(size_t)((test_rand(&seed) + 1.0) * 0.5 * (double)(n - 1))] ^= 0x5A;
        if (len > n)
            len = n;
        if (trial % 2 == 0)
            len = n;
        if (F.DeSerializeFMUstate(c, (const fmi2Byte *)w, len, &z) != fmi2Error || z != NULL)
            all_random = 0;
    }
    CHECK(all_random, "500 random / randomly edited byte strings rejected");
    CHECK(F.DeSerializeFMUstate(c, NULL, n, &z) == fmi2Error, "NULL bytes rejected");
    CHECK(F.DeSerializeFMUstate(c, (const fmi2Byte *)b, n, NULL) == fmi2Error, "NULL state pointer rejected");

    /* pointers that are not FMU states of this FMU */
    uint64_t fake[16];
    memset(fake, 0, sizeof fake);
    CHECK(F.SetFMUstate(c, NULL) == fmi2Error, "set NULL state rejected");
    CHECK(F.SetFMUstate(c, fake) == fmi2Error, "set a foreign pointer rejected");
    CHECK(F.GetFMUstate(c, NULL) == fmi2Error, "get into NULL rejected");
    fmi2FMUstate none = NULL;
    CHECK(F.FreeFMUstate(c, &none) == fmi2OK, "free of NULL state is a no-op");

    CHECK(F.FreeFMUstate(c, &s) == fmi2OK && s == NULL, "free sets the pointer to NULL");
    CHECK(F.FreeFMUstate(c, &d) == fmi2OK && F.FreeFMUstate(c2, &d2) == fmi2OK, "free the rest");
    /* a state survives across Reset: restore into a reset instance */
    free(b);
    free(w);
    F.FreeInstance(c);
    F.FreeInstance(c2);
    CHECK(sink.env_mismatch == 0, "environment passed back unchanged");
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        printf("usage: %s AcsDecay.so AcsDecay.xml\n", argv[0]);
        return 2;
    }
    log_sink_expected = &sink;
    if (fmi2_dl_load(&F, argv[1]) != 0 || read_guid(argv[2], guid) != 0) {
        printf("cannot load %s / read the GUID of %s\n", argv[1], argv[2]);
        return 1;
    }
    lazy_outputs();
    exact_decay();
    directional_derivatives();
    fmu_state();
    fmi2_dl_close(&F);
    return test_summary();
}
