/* test_trim_fmu.c: Trim.fmu through the master's importer (and, for the FMU's own call-sequence and
 * argument checks, through its raw fmi2 entry points): outputs equal the core's, directional derivatives
 * match central differences through fmi2SetReal/fmi2GetReal, FMU state round trip and serialisation
 * reproduce outputs bit for bit, and illegal calls return fmi2Error without crashing.
 *
 * Usage: test_trim_fmu <path to Trim.fmu> [structure|importer|raw|all]
 */
#include <stdlib.h>
#include <string.h>

#include "fmi2_functions.h"
#include "mst_fmu.h"
#include "test_util.h"
#include "trim_core.h"
#include "trim_random_inputs.h"

static int n_errors_logged = 0;

static void log_cb(void *user, const char *instance, int status, const char *category, const char *message)
{
    (void)user;
    (void)instance;
    (void)category;
    (void)message;
    if (status >= fmi2Error) ++n_errors_logged;
}


static unsigned vin[TRIM_N_IN], vout[TRIM_N_OUT];

static int get_outputs(mst_fmu *f, double out[TRIM_N_OUT]) { return mst_fmu_get_real(f, vout, TRIM_N_OUT, out); }
static int set_inputs(mst_fmu *f, const double in[TRIM_N_IN]) { return mst_fmu_set_real(f, vin, TRIM_N_IN, in); }

/* Value references by name; the names are the core's. */
static void find_vrs(mst_fmu *f)
{
    for (int i = 0; i < TRIM_N_IN; ++i) {
        mst_type t;
        CHECK(mst_fmu_vr(f, trim_input_name(i), &vin[i], &t) == 0 && t == MST_REAL, "input found by name");
    }
    for (int o = 0; o < TRIM_N_OUT; ++o) {
        mst_type t;
        CHECK(mst_fmu_vr(f, trim_output_name(o), &vout[o], &t) == 0 && t == MST_REAL, "output found by name");
    }
}

static void test_through_importer(mst_fmu *f)
{
    const int inst_ok = mst_fmu_instantiate(f, "trim") == fmi2OK;
    CHECK(inst_ok, "instantiate");
    if (!inst_ok) return; /* nothing below can work (e.g. a stale GUID: rebuild fmu_Trim) */
    CHECK(mst_fmu_setup(f, 0.0, 0, 0.0) == fmi2OK, "setup experiment");
    CHECK(mst_fmu_enter_init(f) == fmi2OK, "enter initialization");
    CHECK(mst_fmu_exit_init(f) == fmi2OK, "exit initialization");

    trim_params p;
    trim_params_a320(&p);
    unsigned long long seed = 4242;
    /* Outputs through the FMU equal the core's: same code, same inputs, so bit for bit. */
    for (int k = 0; k < 20; ++k) {
        double in[TRIM_N_IN], out[TRIM_N_OUT], ref[TRIM_N_OUT];
        random_inputs(in, &seed);
        CHECK(set_inputs(f, in) == fmi2OK, "set inputs");
        CHECK(get_outputs(f, out) == fmi2OK, "get outputs");
        CHECK(trim_eval(&p, in, ref, NULL, NULL, 0) == 0, "core evaluates");
        for (int o = 0; o < TRIM_N_OUT; ++o) CHECK(out[o] == ref[o], trim_output_name(o));
    }

    /* Directional derivatives vs central differences through set/get along the seed direction.
     * Seed components scaled per input so that a unit step h = 1 moves each input by the core test's
     * step (1 N, 1 kg, 1e-6 rad, ...): truncation and rounding stay ~1e-8 (see test_trim_core.c).
     * Tolerance 1e-7 relative with a floor of 1e-6 of the output's scale per unit step. */
    const double step[TRIM_N_IN] = {1.0, 1.0, 1.0, 1.0, 1e-6, 1.0, 1.0, 1.0, 1e-6, 1e-6, 1e-6};
    const double out_scale[TRIM_N_OUT] = {1e5, 10.0, 1.0, 1e6, 1e6, 1e5, 1e4, 1e4};
    double worst = 0.0;
    for (int k = 0; k < 20; ++k) {
        double in[TRIM_N_IN], v[TRIM_N_IN], ip[TRIM_N_IN], im[TRIM_N_IN];
        double dv[TRIM_N_OUT], op[TRIM_N_OUT], om[TRIM_N_OUT], jac[TRIM_N_OUT][TRIM_N_IN], ref[TRIM_N_OUT];
        random_inputs(in, &seed);
        for (int i = 0; i < TRIM_N_IN; ++i) {
            v[i] = step[i] * test_rand(&seed);
            ip[i] = in[i] + v[i];
            im[i] = in[i] - v[i];
        }
        CHECK(set_inputs(f, in) == fmi2OK, "set inputs");
        CHECK(mst_fmu_dirder(f, vout, TRIM_N_OUT, vin, TRIM_N_IN, v, dv) == fmi2OK, "directional derivative");
        set_inputs(f, ip);
        get_outputs(f, op);
        set_inputs(f, im);
        get_outputs(f, om);
        trim_eval(&p, in, ref, jac, NULL, 0);
        for (int o = 0; o < TRIM_N_OUT; ++o) {
            const double fd = 0.5 * (op[o] - om[o]);
            double jv = 0.0;
            for (int i = 0; i < TRIM_N_IN; ++i) jv += jac[o][i] * v[i];
            const double fl = 1e-6 * out_scale[o] * 1e-5;
            const double e = fabs(dv[o] - fd) / fmax(fabs(fd), fl);
            if (e > worst) worst = e;
            CHECK_REL(dv[o], fd, 1e-7, fl, trim_output_name(o));
            /* the same sum as the core's Jacobian times the seed (same terms, same order) */
            CHECK(dv[o] == jv, "dirder = core Jacobian x seed");
        }
    }
    printf("FMU directional derivatives: worst relative error vs central differences %.3g\n", worst);

    /* A subset of knowns and unknowns: d(residual_moment)/d(m_ref) = 1 exactly, d(m_total)/d(lift) = 0. */
    {
        const unsigned u[2] = {vout[TRIM_OUT_RES_MOMENT], vout[TRIM_OUT_M_TOTAL]};
        const unsigned kn[2] = {vin[TRIM_IN_M_REF], vin[TRIM_IN_LIFT]};
        const double sv[2] = {1.0, 0.0};
        double d[2];
        CHECK(mst_fmu_dirder(f, u, 2, kn, 2, sv, d) == fmi2OK && d[0] == 1.0 && d[1] == 0.0, "sparse dirder");
    }

    /* FMU state round trip and serialisation: outputs reproduced bit for bit. */
    double x1[TRIM_N_IN], x2[TRIM_N_IN], y1[TRIM_N_OUT], y2[TRIM_N_OUT], y[TRIM_N_OUT], xr[TRIM_N_IN];
    random_inputs(x1, &seed);
    random_inputs(x2, &seed);
    set_inputs(f, x1);
    get_outputs(f, y1);
    mst_fmu_state *s = NULL, *s2 = NULL;
    CHECK(mst_fmu_get_state(f, &s) == fmi2OK && s, "get FMU state");
    set_inputs(f, x2);
    get_outputs(f, y2);
    CHECK(memcmp(y1, y2, sizeof y1) != 0, "a different state gives different outputs");
    CHECK(mst_fmu_set_state(f, s) == fmi2OK, "set FMU state");
    get_outputs(f, y);
    CHECK(memcmp(y, y1, sizeof y) == 0, "state round trip: outputs bit for bit");
    mst_fmu_get_real(f, vin, TRIM_N_IN, xr);
    CHECK(memcmp(xr, x1, sizeof xr) == 0, "state round trip: inputs bit for bit");
    unsigned char *bytes = NULL;
    size_t nb = 0;
    CHECK(mst_fmu_serialize_state(f, s, &bytes, &nb) == fmi2OK && bytes && nb > 0, "serialize");
    set_inputs(f, x2);
    CHECK(mst_fmu_deserialize_state(f, bytes, nb, &s2) == fmi2OK && s2, "deserialize");
    CHECK(mst_fmu_set_state(f, s2) == fmi2OK, "set deserialized state");
    get_outputs(f, y);
    CHECK(memcmp(y, y1, sizeof y) == 0, "serialised state: outputs bit for bit");
    free(bytes);
    mst_fmu_free_state(f, &s);
    mst_fmu_free_state(f, &s2);

    /* Static unit: a step advances time only; outputs unchanged. */
    CHECK(mst_fmu_do_step(f, 0.0, 0.5) == fmi2OK && mst_fmu_do_step(f, 0.5, 0.5) == fmi2OK, "do steps");
    get_outputs(f, y);
    CHECK(memcmp(y, y1, sizeof y) == 0, "outputs unchanged by doStep");
    CHECK(n_errors_logged == 0, "no error logged on the good path");
    CHECK(mst_fmu_terminate(f) == fmi2OK, "terminate");
}

/* ModelStructure: every output listed, with exactly the inputs trim_depends declares (vr = index). */
static void test_model_structure(const mst_md *md)
{
    CHECK(md->n_outputs == TRIM_N_OUT, "all outputs in ModelStructure");
    for (size_t k = 0; k < md->n_outputs; ++k) {
        const mst_unknown *u = &md->outputs[k];
        const mst_var *ov = &md->vars[u->index - 1];
        long o = -1;
        for (int j = 0; j < TRIM_N_OUT; ++j)
            if (strcmp(ov->name, trim_output_name(j)) == 0) o = j;
        CHECK(o >= 0 && u->has_deps, "output known, dependencies given");
        if (o < 0) continue;
        int n_expected = 0;
        for (int i = 0; i < TRIM_N_IN; ++i) n_expected += trim_depends((int)o, i);
        CHECK((int)u->n_deps == n_expected, "dependency count");
        for (size_t j = 0; j < u->n_deps; ++j) {
            const mst_var *iv = &md->vars[u->deps[j] - 1];
            int i = -1;
            for (int q = 0; q < TRIM_N_IN; ++q)
                if (strcmp(iv->name, trim_input_name(q)) == 0) i = q;
            CHECK(i >= 0 && trim_depends((int)o, i), "declared dependency is structural");
        }
    }
}

/* ---- raw calls: the FMU's own checks (the importer would refuse these before calling) ---- */
static int raw_errors = 0;
static void raw_logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status, fmi2String category,
                       fmi2String message, ...)
{
    (void)env;
    (void)instance;
    (void)category;
    (void)message;
    if (status >= fmi2Error) ++raw_errors;
}

/* ISO C has no object-to-function pointer cast; POSIX guarantees the representations agree (dlsym). */
#define SYM(T, name) ((T)sym_fn(f, #name))
typedef void (*any_fn)(void);
static any_fn sym_fn(mst_fmu *f, const char *name)
{
    void *p = mst_fmu_symbol(f, name);
    any_fn fn = NULL;
    if (p) memcpy(&fn, &p, sizeof fn);
    return fn;
}

static void test_raw_calls(mst_fmu *f)
{
    fmi2InstantiateTYPE *inst = SYM(fmi2InstantiateTYPE *, fmi2Instantiate);
    fmi2FreeInstanceTYPE *freei = SYM(fmi2FreeInstanceTYPE *, fmi2FreeInstance);
    fmi2SetupExperimentTYPE *setup = SYM(fmi2SetupExperimentTYPE *, fmi2SetupExperiment);
    fmi2EnterInitializationModeTYPE *enter = SYM(fmi2EnterInitializationModeTYPE *, fmi2EnterInitializationMode);
    fmi2ExitInitializationModeTYPE *exit_ = SYM(fmi2ExitInitializationModeTYPE *, fmi2ExitInitializationMode);
    fmi2DoStepTYPE *step = SYM(fmi2DoStepTYPE *, fmi2DoStep);
    fmi2GetRealTYPE *getr = SYM(fmi2GetRealTYPE *, fmi2GetReal);
    fmi2SetRealTYPE *setr = SYM(fmi2SetRealTYPE *, fmi2SetReal);
    fmi2GetDirectionalDerivativeTYPE *dd = SYM(fmi2GetDirectionalDerivativeTYPE *, fmi2GetDirectionalDerivative);
    fmi2TerminateTYPE *term = SYM(fmi2TerminateTYPE *, fmi2Terminate);
    CHECK(inst && freei && setup && enter && exit_ && step && getr && setr && dd && term, "raw symbols");
    if (!(inst && freei && setup && enter && exit_ && step && getr && setr && dd && term)) return;

    const fmi2CallbackFunctions cb = {raw_logger, calloc, free, NULL, NULL};
    char uri[4200];
    snprintf(uri, sizeof uri, "file://%s/resources", mst_fmu_unzip_dir(f));
    const char *guid = mst_fmu_md(f)->guid;
    CHECK(inst("raw", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}", uri, &cb, fmi2False, fmi2False) == NULL,
          "wrong GUID refused");
    CHECK(inst("raw", fmi2ModelExchange, guid, uri, &cb, fmi2False, fmi2False) == NULL, "Model Exchange refused");
    fmi2Component c = inst("raw", fmi2CoSimulation, guid, uri, &cb, fmi2False, fmi2False);
    CHECK(c != NULL, "raw instantiate");
    if (!c) return;

    const fmi2ValueReference out_vr = vout[TRIM_OUT_M_TOTAL], in_vr = vin[TRIM_IN_FUEL], bad_vr = 99999;
    double v = 1.0, d = 0.0;
    int e0 = raw_errors;
    CHECK(step(c, 0.0, 1.0, fmi2True) == fmi2Error, "doStep before initialization");
    CHECK(exit_(c) == fmi2Error, "exitInitializationMode before enter");
    CHECK(setup(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK, "setup");
    CHECK(enter(c) == fmi2OK, "enter initialization");
    CHECK(setr(c, &out_vr, 1, &v) == fmi2Error, "set of an output");
    CHECK(setr(c, &bad_vr, 1, &v) == fmi2Error, "set of an unknown vr");
    CHECK(getr(c, &bad_vr, 1, &v) == fmi2Error, "get of an unknown vr");
    CHECK(setr(c, NULL, 1, &v) == fmi2Error, "set with NULL vr array");
    CHECK(setr(c, &in_vr, 1, NULL) == fmi2Error, "set with NULL value array");
    CHECK(getr(c, &out_vr, 1, NULL) == fmi2Error, "get with NULL value array");
    v = 20000.0;
    CHECK(setr(c, &in_vr, 1, &v) == fmi2Error, "fuel above capacity (input range) refused");
    v = -1.0;
    CHECK(setr(c, &vin[TRIM_IN_PAYLOAD], 1, &v) == fmi2Error, "negative payload refused");
    CHECK(raw_errors > e0, "errors are logged");
    /* The instance survives argument errors: initialise and read a consistent output. */
    CHECK(exit_(c) == fmi2OK, "exit initialization after argument errors");
    double m = 0.0;
    CHECK(getr(c, &out_vr, 1, &m) == fmi2OK, "get m_total");
    /* start values: zero payload and fuel, reference wing: m_total = OWE = 42,100 kg */
    CHECK_REL(m, 42100.0, 1e-15, 0.0, "m_total at the start values");
    const double one = 1.0;
    CHECK(dd(c, &in_vr, 1, &in_vr, 1, &one, &d) == fmi2Error, "dirder with an input as unknown");
    CHECK(dd(c, &out_vr, 1, &out_vr, 1, &one, &d) == fmi2Error, "dirder with an output as known");
    CHECK(dd(c, &out_vr, 1, &bad_vr, 1, &one, &d) == fmi2Error, "dirder with an unknown vr");
    CHECK(dd(c, &out_vr, 1, &in_vr, 1, NULL, &d) == fmi2Error, "dirder with NULL seed");
    CHECK(dd(c, &out_vr, 1, &in_vr, 1, &one, &d) == fmi2OK && d == 1.0, "dirder dm/dfuel = 1 still works");
    /* FMU state arguments: NULL pointers and damaged serialisations are refused, nothing leaks. */
    {
        fmi2GetFMUstateTYPE *gs = SYM(fmi2GetFMUstateTYPE *, fmi2GetFMUstate);
        fmi2FreeFMUstateTYPE *fs = SYM(fmi2FreeFMUstateTYPE *, fmi2FreeFMUstate);
        fmi2SerializedFMUstateSizeTYPE *ssz = SYM(fmi2SerializedFMUstateSizeTYPE *, fmi2SerializedFMUstateSize);
        fmi2SerializeFMUstateTYPE *ser = SYM(fmi2SerializeFMUstateTYPE *, fmi2SerializeFMUstate);
        fmi2DeSerializeFMUstateTYPE *des = SYM(fmi2DeSerializeFMUstateTYPE *, fmi2DeSerializeFMUstate);
        fmi2SetFMUstateTYPE *ss = SYM(fmi2SetFMUstateTYPE *, fmi2SetFMUstate);
        CHECK(gs && fs && ssz && ser && des && ss, "state symbols");
        if (gs && fs && ssz && ser && des && ss) {
            fmi2FMUstate st = NULL, st2 = NULL;
            size_t n = 0;
            CHECK(gs(c, NULL) == fmi2Error, "getFMUstate(NULL)");
            CHECK(ss(c, NULL) == fmi2Error, "setFMUstate(NULL)");
            CHECK(gs(c, &st) == fmi2OK && st, "getFMUstate");
            CHECK(ssz(c, st, &n) == fmi2OK && n > 0, "serialized size");
            fmi2Byte *buf = malloc(n ? n : 1);
            CHECK(buf && ser(c, st, buf, n) == fmi2OK, "serialize");
            if (buf && n > 1) {
                CHECK(ser(c, st, buf, n - 1) == fmi2Error, "serialize into a short buffer");
                CHECK(des(c, buf, n - 1, &st2) == fmi2Error && st2 == NULL, "truncated serialisation refused");
                CHECK(des(c, NULL, n, &st2) == fmi2Error, "deserialize(NULL bytes)");
                buf[0] ^= 0x5a; /* the header (magic/GUID) no longer matches */
                CHECK(des(c, buf, n, &st2) == fmi2Error && st2 == NULL, "corrupted serialisation refused");
            }
            free(buf);
            CHECK(fs(c, &st) == fmi2OK && st == NULL, "freeFMUstate sets NULL");
        }
    }
    CHECK(enter(c) == fmi2Error, "enterInitializationMode twice");
    CHECK(step(c, 0.0, -1.0, fmi2True) == fmi2Error, "doStep with negative step");
    CHECK(step(c, 0.0, 1.0, fmi2True) == fmi2OK, "doStep after errors");
    CHECK(term(c) == fmi2OK, "terminate");
    CHECK(step(c, 1.0, 1.0, fmi2True) == fmi2Error, "doStep after terminate");
    /* Reset: back to the start values (fuel 0 again after setting it), a second run works. */
    fmi2ResetTYPE *reset = SYM(fmi2ResetTYPE *, fmi2Reset);
    CHECK(reset != NULL && reset(c) == fmi2OK, "reset");
    CHECK(dd(c, &out_vr, 1, &in_vr, 1, &one, &d) == fmi2Error, "dirder in the instantiated state refused");
    CHECK(step(c, 0.0, 1.0, fmi2True) == fmi2Error, "doStep after reset, before initialisation");
    CHECK(setup(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK && enter(c) == fmi2OK, "re-initialise");
    v = 5000.0;
    CHECK(setr(c, &in_vr, 1, &v) == fmi2OK, "set fuel");
    CHECK(exit_(c) == fmi2OK && getr(c, &out_vr, 1, &m) == fmi2OK, "second run");
    CHECK_REL(m, 47100.0, 1e-15, 0.0, "m_total = OWE + 5,000 kg fuel in the second run");
    CHECK(reset(c) == fmi2OK && enter(c) == fmi2OK && getr(c, &out_vr, 1, &m) == fmi2OK, "reset again");
    CHECK_REL(m, 42100.0, 1e-15, 0.0, "reset restores the start values");
    freei(c);
    freei(NULL); /* must not crash */
}

/* Parameters: fixed parameters set before initialisation reach the core (outputs equal the core's with
 * the same parameters, bit for bit); after initialisation they are refused. Raw calls, so the FMU's own
 * rule is what is tested. */
static void test_parameters(mst_fmu *f)
{
    fmi2InstantiateTYPE *inst = SYM(fmi2InstantiateTYPE *, fmi2Instantiate);
    fmi2FreeInstanceTYPE *freei = SYM(fmi2FreeInstanceTYPE *, fmi2FreeInstance);
    fmi2EnterInitializationModeTYPE *enter = SYM(fmi2EnterInitializationModeTYPE *, fmi2EnterInitializationMode);
    fmi2ExitInitializationModeTYPE *exit_ = SYM(fmi2ExitInitializationModeTYPE *, fmi2ExitInitializationMode);
    fmi2GetRealTYPE *getr = SYM(fmi2GetRealTYPE *, fmi2GetReal);
    fmi2SetRealTYPE *setr = SYM(fmi2SetRealTYPE *, fmi2SetReal);
    if (!(inst && freei && enter && exit_ && getr && setr)) return;
    const fmi2CallbackFunctions cb = {raw_logger, calloc, free, NULL, NULL};
    char uri[4200];
    snprintf(uri, sizeof uri, "file://%s/resources", mst_fmu_unzip_dir(f));
    fmi2Component c = inst("par", fmi2CoSimulation, mst_fmu_md(f)->guid, uri, &cb, fmi2False, fmi2False);
    CHECK(c != NULL, "instantiate for parameters");
    if (!c) return;
    trim_params p;
    trim_params_a320(&p);
    /* the start values in the XML are the core's defaults, exactly */
    unsigned vr;
    mst_type t;
    double v;
    CHECK(mst_fmu_vr(f, "x_wing_tank", &vr, &t) == 0, "x_wing_tank parameter exists");
    {
        const long k = mst_md_find(mst_fmu_md(f), "x_wing_tank");
        /* the XML round-trips doubles exactly (17 significant digits) */
        CHECK(k >= 0 && mst_fmu_md(f)->vars[k].has_start && mst_fmu_md(f)->vars[k].start == p.x_wt,
              "x_wing_tank start in the XML = core default");
    }
    CHECK(getr(c, &vr, 1, &v) == fmi2Error, "get before initialisation refused (FMI 2.0 CS)");
    struct {
        const char *name;
        double v;
        double *field;
    } set[] = {{"tilt", 0.05, &p.tilt}, {"x_owe", 16.6, &p.x_owe}, {"z_thrust", -2.0, &p.z_thrust},
               {"m_wing_half_ref", 3200.0, &p.m_wing_half_ref}, {"g", 9.81, &p.g}};
    for (size_t k = 0; k < sizeof set / sizeof set[0]; ++k) {
        CHECK(mst_fmu_vr(f, set[k].name, &vr, &t) == 0, "parameter exists");
        CHECK(setr(c, &vr, 1, &set[k].v) == fmi2OK, "set fixed parameter before initialisation");
        *set[k].field = set[k].v;
    }
    CHECK(enter(c) == fmi2OK && exit_(c) == fmi2OK, "initialise");
    unsigned long long seed = 99;
    double in[TRIM_N_IN], out[TRIM_N_OUT], ref[TRIM_N_OUT];
    random_inputs(in, &seed);
    CHECK(setr(c, vin, TRIM_N_IN, in) == fmi2OK && getr(c, vout, TRIM_N_OUT, out) == fmi2OK, "set/get");
    trim_eval(&p, in, ref, NULL, NULL, 0);
    for (int o = 0; o < TRIM_N_OUT; ++o) CHECK(out[o] == ref[o], "output with changed parameters = core");
    CHECK(mst_fmu_vr(f, "tilt", &vr, &t) == 0, "tilt");
    v = 0.0;
    CHECK(setr(c, &vr, 1, &v) == fmi2Error, "fixed parameter refused after initialisation");
    CHECK(getr(c, vout, TRIM_N_OUT, out) == fmi2OK && out[TRIM_OUT_THRUST_REQUIRED] == ref[TRIM_OUT_THRUST_REQUIRED],
          "refused set changed nothing");
    freei(c);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        printf("usage: %s Trim.fmu\n", argv[0]);
        return 2;
    }
    mst_callbacks cb = {log_cb, NULL, 0};
    char err[512];
    mst_fmu *f = mst_fmu_load(argv[1], &cb, err, sizeof err);
    CHECK(f != NULL, "load Trim.fmu");
    if (!f) {
        printf("%s\n", err);
        return test_summary();
    }
    CHECK(mst_fmu_md(f)->provides_dirder && mst_fmu_md(f)->can_get_set_state && mst_fmu_md(f)->can_serialize_state,
          "capabilities declared");
    find_vrs(f);
    const char *mode = argc > 2 ? argv[2] : "all";
    const int all = strcmp(mode, "all") == 0;
    if (all || strcmp(mode, "structure") == 0) test_model_structure(mst_fmu_md(f));
    if (all || strcmp(mode, "importer") == 0) test_through_importer(f);
    if (all || strcmp(mode, "raw") == 0) {
        test_raw_calls(f);
        test_parameters(f);
    }
    mst_fmu_free(&f);
    CHECK(f == NULL, "handle freed");
    return test_summary();
}
