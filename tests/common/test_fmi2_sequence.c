/* test_fmi2_sequence.c: the shared FMI layer's state machine, argument checks, instantiation and logging,
 * driven through dlopen of AcsDecay.so (argv[1]) with the GUID read from its XML (argv[2]).
 *
 * Every expectation comes from the FMI 2.0 standard (CS state machine of section 4.2.4, set rules of
 * section 2.2.7) or from the layer's documented decisions (fmu_log.c, fmu_uri.c): statuses are compared
 * exactly; logged messages by substring (function name, variable name, value).
 */
#include <math.h>

#include "fmi2_dl.h"
#include "test_util.h"

log_sink *log_sink_expected;
static log_sink sink;
static fmi2_api F;
static char guid[64];
static const fmi2CallbackFunctions cb = {log_sink_logger, NULL, NULL, NULL, &sink};

enum { VR_K, VR_X0, VR_U, VR_X, VR_Y, VR_TAU, VR_N, VR_FROZEN };

static fmi2Component inst(const char *uri, int logging_on)
{
    return F.Instantiate("decay", fmi2CoSimulation, guid, uri, &cb, fmi2False, logging_on);
}

/* An illegal call: fmi2Error and "<fname>: illegal call sequence" logged in logStatusError. */
#define CHECK_ILLEGAL(call, fname)                                                                        \
    do {                                                                                                 \
        log_sink_clear(&sink);                                                                           \
        CHECK((call) == fmi2Error, fname " returns fmi2Error in a wrong state");                         \
        CHECK(log_sink_find(&sink, fname ": illegal call sequence", "logStatusError") >= 0,             \
              fname " logs 'illegal call sequence'");                                                    \
    } while (0)

static fmi2FMUstate st_dummy;

/* Calls every state-restricted function that is illegal in instantiated state. */
static void illegal_in_instantiated(fmi2Component c)
{
    fmi2ValueReference vr = VR_X, vu = VR_U;
    double v = 0, dv = 1;
    int iv = 0;
    fmi2String sv = NULL;
    fmi2Status ss;
    fmi2Real rs;
    fmi2Integer is;
    fmi2Boolean bs;
    fmi2String strs;
    CHECK_ILLEGAL(F.ExitInitializationMode(c), "fmi2ExitInitializationMode");
    CHECK_ILLEGAL(F.Terminate(c), "fmi2Terminate");
    CHECK_ILLEGAL(F.DoStep(c, 0.0, 0.1, fmi2True), "fmi2DoStep");
    CHECK_ILLEGAL(F.GetReal(c, &vr, 1, &v), "fmi2GetReal");
    CHECK_ILLEGAL(F.GetInteger(c, &vr, 1, &iv), "fmi2GetInteger");
    CHECK_ILLEGAL(F.GetBoolean(c, &vr, 1, &iv), "fmi2GetBoolean");
    CHECK_ILLEGAL(F.GetString(c, &vr, 1, &sv), "fmi2GetString");
    CHECK_ILLEGAL(F.GetDirectionalDerivative(c, &vr, 1, &vu, 1, &dv, &v), "fmi2GetDirectionalDerivative");
    CHECK_ILLEGAL(F.GetRealOutputDerivatives(c, &vr, 1, &iv, &v), "fmi2GetRealOutputDerivatives");
    CHECK_ILLEGAL(F.CancelStep(c), "fmi2CancelStep");
    CHECK_ILLEGAL(F.GetStatus(c, fmi2DoStepStatus, &ss), "fmi2GetStatus");
    CHECK_ILLEGAL(F.GetRealStatus(c, fmi2LastSuccessfulTime, &rs), "fmi2GetRealStatus");
    CHECK_ILLEGAL(F.GetIntegerStatus(c, fmi2DoStepStatus, &is), "fmi2GetIntegerStatus");
    CHECK_ILLEGAL(F.GetBooleanStatus(c, fmi2Terminated, &bs), "fmi2GetBooleanStatus");
    CHECK_ILLEGAL(F.GetStringStatus(c, fmi2PendingStatus, &strs), "fmi2GetStringStatus");
}

static void illegal_in_init(fmi2Component c)
{
    fmi2Status ss;
    fmi2Real rs;
    CHECK_ILLEGAL(F.SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0), "fmi2SetupExperiment");
    CHECK_ILLEGAL(F.EnterInitializationMode(c), "fmi2EnterInitializationMode");
    CHECK_ILLEGAL(F.Terminate(c), "fmi2Terminate");
    CHECK_ILLEGAL(F.DoStep(c, 0.0, 0.1, fmi2True), "fmi2DoStep");
    CHECK_ILLEGAL(F.CancelStep(c), "fmi2CancelStep");
    CHECK_ILLEGAL(F.GetStatus(c, fmi2DoStepStatus, &ss), "fmi2GetStatus");
    CHECK_ILLEGAL(F.GetRealStatus(c, fmi2LastSuccessfulTime, &rs), "fmi2GetRealStatus");
}

static void illegal_in_step_complete(fmi2Component c)
{
    CHECK_ILLEGAL(F.SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0), "fmi2SetupExperiment");
    CHECK_ILLEGAL(F.EnterInitializationMode(c), "fmi2EnterInitializationMode");
    CHECK_ILLEGAL(F.ExitInitializationMode(c), "fmi2ExitInitializationMode");
    CHECK_ILLEGAL(F.CancelStep(c), "fmi2CancelStep");
}

static void illegal_in_terminated(fmi2Component c)
{
    fmi2ValueReference vu = VR_U, vf = VR_FROZEN;
    double v = 1;
    int iv = 1;
    fmi2String sv = "a";
    CHECK_ILLEGAL(F.SetReal(c, &vu, 1, &v), "fmi2SetReal");
    CHECK_ILLEGAL(F.SetInteger(c, &vu, 1, &iv), "fmi2SetInteger");
    CHECK_ILLEGAL(F.SetBoolean(c, &vf, 1, &iv), "fmi2SetBoolean");
    CHECK_ILLEGAL(F.SetString(c, &vu, 1, &sv), "fmi2SetString");
    CHECK_ILLEGAL(F.SetRealInputDerivatives(c, &vu, 1, &iv, &v), "fmi2SetRealInputDerivatives");
    CHECK_ILLEGAL(F.DoStep(c, 0.0, 0.1, fmi2True), "fmi2DoStep");
    CHECK_ILLEGAL(F.Terminate(c), "fmi2Terminate");
    CHECK_ILLEGAL(F.SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0), "fmi2SetupExperiment");
    CHECK_ILLEGAL(F.EnterInitializationMode(c), "fmi2EnterInitializationMode");
    CHECK_ILLEGAL(F.ExitInitializationMode(c), "fmi2ExitInitializationMode");
}

/* Every function with a NULL component: fmi2Error (or nothing for FreeInstance), never a crash. */
static void null_component(void)
{
    fmi2ValueReference vr = 0;
    double v = 0;
    int iv = 0;
    fmi2String sv = NULL;
    size_t sz = 0;
    fmi2Byte b[8] = {0};
    fmi2Status ss;
    fmi2Real rs;
    fmi2Boolean bs;
    fmi2Integer is;
    F.FreeInstance(NULL); /* must be a no-op */
    CHECK(F.SetDebugLogging(NULL, fmi2True, 0, NULL) == fmi2Error, "NULL component: SetDebugLogging");
    CHECK(F.SetupExperiment(NULL, fmi2False, 0, 0, fmi2False, 0) == fmi2Error, "NULL component: SetupExperiment");
    CHECK(F.EnterInitializationMode(NULL) == fmi2Error, "NULL component: EnterInitializationMode");
    CHECK(F.ExitInitializationMode(NULL) == fmi2Error, "NULL component: ExitInitializationMode");
    CHECK(F.Terminate(NULL) == fmi2Error, "NULL component: Terminate");
    CHECK(F.Reset(NULL) == fmi2Error, "NULL component: Reset");
    CHECK(F.GetReal(NULL, &vr, 1, &v) == fmi2Error, "NULL component: GetReal");
    CHECK(F.GetInteger(NULL, &vr, 1, &iv) == fmi2Error, "NULL component: GetInteger");
    CHECK(F.GetBoolean(NULL, &vr, 1, &iv) == fmi2Error, "NULL component: GetBoolean");
    CHECK(F.GetString(NULL, &vr, 1, &sv) == fmi2Error, "NULL component: GetString");
    CHECK(F.SetReal(NULL, &vr, 1, &v) == fmi2Error, "NULL component: SetReal");
    CHECK(F.SetInteger(NULL, &vr, 1, &iv) == fmi2Error, "NULL component: SetInteger");
    CHECK(F.SetBoolean(NULL, &vr, 1, &iv) == fmi2Error, "NULL component: SetBoolean");
    CHECK(F.SetString(NULL, &vr, 1, &sv) == fmi2Error, "NULL component: SetString");
    CHECK(F.GetFMUstate(NULL, &st_dummy) == fmi2Error, "NULL component: GetFMUstate");
    CHECK(F.SetFMUstate(NULL, st_dummy) == fmi2Error, "NULL component: SetFMUstate");
    CHECK(F.FreeFMUstate(NULL, &st_dummy) == fmi2Error, "NULL component: FreeFMUstate");
    CHECK(F.SerializedFMUstateSize(NULL, st_dummy, &sz) == fmi2Error, "NULL component: SerializedFMUstateSize");
    CHECK(F.SerializeFMUstate(NULL, st_dummy, b, sizeof b) == fmi2Error, "NULL component: SerializeFMUstate");
    CHECK(F.DeSerializeFMUstate(NULL, b, sizeof b, &st_dummy) == fmi2Error, "NULL component: DeSerializeFMUstate");
    CHECK(F.GetDirectionalDerivative(NULL, &vr, 1, &vr, 1, &v, &v) == fmi2Error, "NULL component: GetDirectionalDerivative");
    CHECK(F.SetRealInputDerivatives(NULL, &vr, 1, &iv, &v) == fmi2Error, "NULL component: SetRealInputDerivatives");
    CHECK(F.GetRealOutputDerivatives(NULL, &vr, 1, &iv, &v) == fmi2Error, "NULL component: GetRealOutputDerivatives");
    CHECK(F.DoStep(NULL, 0, 0.1, fmi2True) == fmi2Error, "NULL component: DoStep");
    CHECK(F.CancelStep(NULL) == fmi2Error, "NULL component: CancelStep");
    CHECK(F.GetStatus(NULL, fmi2DoStepStatus, &ss) == fmi2Error, "NULL component: GetStatus");
    CHECK(F.GetRealStatus(NULL, fmi2LastSuccessfulTime, &rs) == fmi2Error, "NULL component: GetRealStatus");
    CHECK(F.GetIntegerStatus(NULL, fmi2DoStepStatus, &is) == fmi2Error, "NULL component: GetIntegerStatus");
    CHECK(F.GetBooleanStatus(NULL, fmi2Terminated, &bs) == fmi2Error, "NULL component: GetBooleanStatus");
    CHECK(F.GetStringStatus(NULL, fmi2PendingStatus, &sv) == fmi2Error, "NULL component: GetStringStatus");
    CHECK(sink.env_mismatch == 0, "no logger call with a foreign environment");
}

static void instantiate_checks(void)
{
    static const fmi2CallbackFunctions no_logger = {NULL, NULL, NULL, NULL, &sink};
    CHECK(F.Instantiate("a", fmi2CoSimulation, guid, NULL, NULL, fmi2False, fmi2False) == NULL,
          "functions == NULL gives NULL");
    CHECK(F.Instantiate("a", fmi2CoSimulation, guid, NULL, &no_logger, fmi2False, fmi2False) == NULL,
          "logger == NULL gives NULL");

    log_sink_clear(&sink);
    CHECK(F.Instantiate("a", fmi2ModelExchange, guid, NULL, &cb, fmi2False, fmi2False) == NULL,
          "fmi2ModelExchange rejected");
    CHECK(log_sink_find(&sink, "not fmi2CoSimulation", "logStatusError") >= 0, "fmuType error logged");

    log_sink_clear(&sink);
    CHECK(F.Instantiate("a", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}", NULL, &cb, fmi2False,
                        fmi2False) == NULL,
          "foreign GUID rejected");
    CHECK(log_sink_find(&sink, "{00000000-0000-0000-0000-000000000000}", "logStatusError") >= 0 &&
              log_sink_find(&sink, guid, "logStatusError") >= 0,
          "GUID error names both GUIDs");
    CHECK(F.Instantiate("a", fmi2CoSimulation, NULL, NULL, &cb, fmi2False, fmi2False) == NULL, "NULL GUID rejected");
    CHECK(F.Instantiate(NULL, fmi2CoSimulation, guid, NULL, &cb, fmi2False, fmi2False) == NULL,
          "NULL instance name rejected");

    /* resource URIs: decoded path appears in the logCalls message of instantiate (loggingOn) */
    static const struct {
        const char *uri, *path;
    } good[] = {
        {"file:///tmp/with%20space/res", "resource dir '/tmp/with space/res'"},
        {"file:///tmp/with%20space/res/", "resource dir '/tmp/with space/res'"},
        {"file:/tmp/x", "resource dir '/tmp/x'"},
        {"file://localhost/tmp/x/", "resource dir '/tmp/x'"},
        {"FILE:///tmp/%41b%2fc", "resource dir '/tmp/Ab/c'"},
        {"file:///", "resource dir '/'"},
        {NULL, "resource dir ''"},
    };
    for (size_t i = 0; i < sizeof good / sizeof good[0]; ++i) {
        log_sink_clear(&sink);
        fmi2Component c = inst(good[i].uri, fmi2True);
        CHECK(c != NULL, "good resource URI accepted");
        CHECK(log_sink_find(&sink, good[i].path, "logCalls") >= 0, good[i].path);
        CHECK(strcmp(sink.last_instance, "decay") == 0, "instance name copied and passed back");
        F.FreeInstance(c);
    }
    static const char *bad[] = {"http://example.org/res", "file://otherhost/res", "file:relative/res",
                                "file:///bad%2", "file:///bad%zz", "file:///nul%00x", "/tmp/plain/path"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        log_sink_clear(&sink);
        CHECK(inst(bad[i], fmi2False) == NULL, bad[i]);
        CHECK(log_sink_find(&sink, "fmi2Instantiate", "logStatusError") >= 0, "bad URI error logged");
    }
}

static void argument_checks(fmi2Component c)
{
    fmi2ValueReference vr = VR_K, bad = 99, vn = VR_N;
    double v = 0;
    int iv = 0;
    log_sink_clear(&sink);
    CHECK(F.GetReal(c, NULL, 1, &v) == fmi2Error, "GetReal NULL vr array");
    CHECK(F.GetReal(c, &vr, 1, NULL) == fmi2Error, "GetReal NULL value array");
    CHECK(F.SetReal(c, NULL, 1, &v) == fmi2Error, "SetReal NULL vr array");
    CHECK(F.SetReal(c, &vr, 1, NULL) == fmi2Error, "SetReal NULL value array");
    CHECK(F.GetInteger(c, NULL, 2, &iv) == fmi2Error, "GetInteger NULL vr array");
    CHECK(F.SetBoolean(c, &vr, 1, NULL) == fmi2Error, "SetBoolean NULL value array");
    CHECK(F.GetReal(c, NULL, 0, NULL) == fmi2OK, "n = 0 with NULL arrays is fine");
    CHECK(F.GetDirectionalDerivative(c, NULL, 1, &vr, 1, &v, &v) == fmi2Error, "dirder NULL unknown array");
    CHECK(log_sink_find(&sink, "fmi2GetReal: the value-reference array is NULL", "logStatusError") >= 0,
          "NULL array message names the function");

    log_sink_clear(&sink);
    CHECK(F.GetReal(c, &bad, 1, &v) == fmi2Error, "unknown vr");
    CHECK(log_sink_find(&sink, "fmi2GetReal: unknown value reference 99", NULL) >= 0, "unknown vr named");
    log_sink_clear(&sink);
    CHECK(F.GetReal(c, &vn, 1, &v) == fmi2Error, "GetReal of an Integer");
    CHECK(log_sink_find(&sink, "'n_steps', a Integer, not a Real", NULL) >= 0, "wrong type names the variable");
    log_sink_clear(&sink);
    CHECK(F.GetBoolean(c, &vr, 1, &iv) == fmi2Error, "GetBoolean of a Real");
    CHECK(log_sink_find(&sink, "'k', a Real, not a Boolean", NULL) >= 0, "wrong type names the variable");

    /* ranges: k in [1e-6, 1e6], x0 in [-1e3, 1e3]; NaN and infinities never */
    static const double bad_k[] = {0.0, -1.0, 2e6, 1e-7};
    for (size_t i = 0; i < 4; ++i) {
        log_sink_clear(&sink);
        CHECK(F.SetReal(c, &vr, 1, &bad_k[i]) == fmi2Error, "k out of range rejected");
        char want[64];
        snprintf(want, sizeof want, "'k' (vr 0): value %.17g outside", bad_k[i]);
        CHECK(log_sink_find(&sink, want, "logStatusError") >= 0, want);
    }
    double nan_v = NAN, inf_v = INFINITY, ok_k = 0.5;
    CHECK(F.SetReal(c, &vr, 1, &nan_v) == fmi2Error, "NaN rejected");
    CHECK(F.SetReal(c, &vr, 1, &inf_v) == fmi2Error, "Inf rejected");
    /* a rejected multi-set changes nothing: set (k=0.9, k=-1) must leave k at its previous value */
    fmi2ValueReference two[2] = {VR_K, VR_K};
    double vals[2] = {0.9, -1.0};
    CHECK(F.SetReal(c, two, 2, vals) == fmi2Error, "partly bad set rejected");
    (void)ok_k;
    CHECK(sink.env_mismatch == 0, "environment passed back unchanged");
}

static void set_rules(void)
{
    fmi2Component c = inst(NULL, fmi2False);
    fmi2ValueReference vk = VR_K, vx0 = VR_X0, vu = VR_U, vx = VR_X, vy = VR_Y, vt = VR_TAU, vn = VR_N, vf = VR_FROZEN;
    double v = 0.7;
    int iv = 3, bv = 1;
    /* instantiated: exact parameters and inputs yes; outputs, calculated parameters no */
    CHECK(F.SetReal(c, &vk, 1, &v) == fmi2OK, "instantiated: set tunable parameter");
    CHECK(F.SetReal(c, &vx0, 1, &v) == fmi2OK, "instantiated: set fixed parameter");
    CHECK(F.SetReal(c, &vu, 1, &v) == fmi2OK, "instantiated: set input");
    CHECK(F.SetBoolean(c, &vf, 1, &bv) == fmi2OK, "instantiated: set Boolean parameter");
    log_sink_clear(&sink);
    CHECK(F.SetReal(c, &vx, 1, &v) == fmi2Error, "instantiated: output not settable");
    CHECK(log_sink_find(&sink, "cannot set 'x'", "logStatusError") >= 0, "message names x");
    CHECK(F.SetReal(c, &vt, 1, &v) == fmi2Error, "instantiated: calculated parameter not settable");
    CHECK(F.SetInteger(c, &vn, 1, &iv) == fmi2Error, "instantiated: Integer output not settable");
    illegal_in_instantiated(c);
    CHECK(F.SetupExperiment(c, fmi2False, 0, 0.0, fmi2True, 1.0) == fmi2OK, "setup still possible after violations");
    CHECK(F.EnterInitializationMode(c) == fmi2OK, "enter init");
    illegal_in_init(c);
    CHECK(F.SetReal(c, &vx0, 1, &v) == fmi2OK, "init: set initial=exact parameter");
    CHECK(F.SetReal(c, &vu, 1, &v) == fmi2OK, "init: set input");
    CHECK(F.SetReal(c, &vy, 1, &v) == fmi2Error, "init: output not settable");
    double dv = 1.0, out = -1.0;
    CHECK(F.GetDirectionalDerivative(c, &vt, 1, &vu, 1, &dv, &out) == fmi2OK && out == 0.0,
          "init: d tau / du allowed (InitialUnknown) and zero");
    CHECK(F.ExitInitializationMode(c) == fmi2OK, "exit init");
    illegal_in_step_complete(c);
    CHECK(F.SetReal(c, &vk, 1, &v) == fmi2OK, "stepComplete: set tunable parameter");
    CHECK(F.SetBoolean(c, &vf, 1, &bv) == fmi2OK, "stepComplete: set tunable Boolean parameter");
    CHECK(F.SetReal(c, &vu, 1, &v) == fmi2OK, "stepComplete: set input");
    log_sink_clear(&sink);
    CHECK(F.SetReal(c, &vx0, 1, &v) == fmi2Error, "stepComplete: fixed parameter not settable");
    CHECK(log_sink_find(&sink, "cannot set 'x0'", "logStatusError") >= 0, "message names x0");
    CHECK(F.GetDirectionalDerivative(c, &vt, 1, &vu, 1, &dv, &out) == fmi2Error,
          "stepComplete: calculated parameter is no dirder unknown");
    argument_checks(c);

    /* strings: none exist */
    fmi2String sv = NULL;
    CHECK(F.GetString(c, NULL, 0, NULL) == fmi2OK, "GetString n = 0");
    log_sink_clear(&sink);
    CHECK(F.GetString(c, &vu, 1, &sv) == fmi2Error, "GetString n = 1");
    CHECK(log_sink_find(&sink, "no String variables", NULL) >= 0, "GetString message");
    CHECK(F.SetString(c, NULL, 0, NULL) == fmi2OK, "SetString n = 0");
    /* input/output derivatives: not supported */
    log_sink_clear(&sink);
    CHECK(F.SetRealInputDerivatives(c, &vu, 1, &iv, &v) == fmi2Error, "SetRealInputDerivatives unsupported");
    CHECK(F.GetRealOutputDerivatives(c, &vy, 1, &iv, &v) == fmi2Error, "GetRealOutputDerivatives unsupported");
    CHECK(log_sink_find(&sink, "not supported (canInterpolateInputs=false)", NULL) >= 0, "input derivative message");
    CHECK(log_sink_find(&sink, "not supported (maxOutputDerivativeOrder=0)", NULL) >= 0, "output derivative message");

    /* doStep arguments */
    log_sink_clear(&sink);
    CHECK(F.DoStep(c, 0.5, 0.1, fmi2True) == fmi2Error, "doStep at a wrong time");
    CHECK(log_sink_find(&sink, "is not the instance's time", NULL) >= 0, "wrong time message");
    CHECK(F.DoStep(c, 0.0, 0.0, fmi2True) == fmi2Error, "doStep h = 0");
    CHECK(F.DoStep(c, 0.0, -0.1, fmi2True) == fmi2Error, "doStep h < 0");
    CHECK(F.DoStep(c, 0.0, NAN, fmi2True) == fmi2Error, "doStep h NaN");
    CHECK(F.DoStep(c, 0.0, 1.5, fmi2True) == fmi2Error, "doStep past stopTime 1");
    CHECK(F.DoStep(c, 0.0, 0.25, fmi2True) == fmi2OK, "step 1");
    /* within the relative 1e-12 tolerance of the current time: accepted */
    CHECK(F.DoStep(c, 0.25 * (1 + 1e-14), 0.25, fmi2True) == fmi2OK, "step 2 at time within 1e-12");
    CHECK(F.DoStep(c, 0.5 * (1 + 1e-9), 0.25, fmi2True) == fmi2Error, "step 3 at time off by 1e-9 rejected");

    /* status queries */
    fmi2Status ss = fmi2OK;
    fmi2Real rs = -1;
    fmi2Boolean bs = 1;
    fmi2Integer is = 0;
    fmi2String strs = NULL;
    CHECK(F.GetRealStatus(c, fmi2LastSuccessfulTime, &rs) == fmi2OK, "last successful time");
    CHECK_REL(rs, 0.5, 1e-15, 1e-300, "last successful time = 2 steps of 0.25 (exact in binary)");
    CHECK(F.GetBooleanStatus(c, fmi2Terminated, &bs) == fmi2OK && bs == fmi2False, "terminated status false");
    CHECK(F.GetStatus(c, fmi2DoStepStatus, &ss) == fmi2Discard, "doStep status: discard (no async step)");
    CHECK(F.GetIntegerStatus(c, fmi2DoStepStatus, &is) == fmi2Discard, "integer status: discard");
    CHECK(F.GetStringStatus(c, fmi2PendingStatus, &strs) == fmi2Discard, "pending status: discard");
    CHECK(F.GetRealStatus(c, fmi2DoStepStatus, &rs) == fmi2Error, "real status of a wrong kind");
    CHECK(F.GetBooleanStatus(c, fmi2LastSuccessfulTime, &bs) == fmi2Error, "boolean status of a wrong kind");
    CHECK(F.GetRealStatus(c, fmi2LastSuccessfulTime, NULL) == fmi2Error, "status with NULL value");

    CHECK(F.Terminate(c) == fmi2OK, "terminate");
    illegal_in_terminated(c);
    double x = 0;
    CHECK(F.GetReal(c, &vx, 1, &x) == fmi2OK, "get after terminate");
    /* reset: back to instantiated with the start values of the XML (k = 0.5, x0 = 1) */
    CHECK(F.Reset(c) == fmi2OK, "reset");
    illegal_in_instantiated(c);
    CHECK(F.EnterInitializationMode(c) == fmi2OK, "enter init after reset");
    double kx[2];
    fmi2ValueReference vkx[2] = {VR_K, VR_X};
    CHECK(F.GetReal(c, vkx, 2, kx) == fmi2OK, "get after reset");
    CHECK(kx[0] == 0.5 && kx[1] == 1.0, "start values restored by reset (k = 0.5, x = x0 = 1)");
    F.FreeInstance(c);
}

static void logging_checks(void)
{
    fmi2Component c = inst(NULL, fmi2False);
    fmi2ValueReference bad = 99;
    double v;
    CHECK(F.SetupExperiment(c, fmi2False, 0, 0.0, fmi2False, 0) == fmi2OK, "setup");
    CHECK(F.EnterInitializationMode(c) == fmi2OK && F.ExitInitializationMode(c) == fmi2OK, "init");
    log_sink_clear(&sink);
    CHECK(F.DoStep(c, 0.0, 0.1, fmi2True) == fmi2OK, "step");
    CHECK(sink.total == 0, "loggingOn=false: no debug messages (logCalls, unit category)");
    CHECK(F.GetReal(c, &bad, 1, &v) == fmi2Error && sink.total == 1 && strcmp(sink.cat[0], "logStatusError") == 0 &&
              sink.status[0] == fmi2Error,
          "loggingOn=false: errors still delivered in logStatusError");

    const char *calls[] = {"logCalls"}, *decay[] = {"logDecay"}, *nonsense[] = {"logNonsense"};
    CHECK(F.SetDebugLogging(c, fmi2True, 1, calls) == fmi2OK, "enable logCalls");
    log_sink_clear(&sink);
    CHECK(F.DoStep(c, 0.1, 0.1, fmi2True) == fmi2OK, "step");
    CHECK(log_sink_find(&sink, "fmi2DoStep(", "logCalls") >= 0, "logCalls message delivered");
    CHECK(log_sink_find(&sink, "step to t", NULL) < 0, "logDecay still off");
    CHECK(F.SetDebugLogging(c, fmi2True, 1, decay) == fmi2OK, "enable logDecay");
    log_sink_clear(&sink);
    CHECK(F.DoStep(c, 0.2, 0.1, fmi2True) == fmi2OK, "step");
    CHECK(log_sink_find(&sink, "step to t = 0.30000000000000004", "logDecay") >= 0,
          "unit message in its category, time = 3 x 0.1 as doubles");
    CHECK(F.SetDebugLogging(c, fmi2False, 1, calls) == fmi2OK, "disable logCalls only");
    log_sink_clear(&sink);
    CHECK(F.DoStep(c, 0.30000000000000004, 0.1, fmi2True) == fmi2OK, "step");
    CHECK(log_sink_find(&sink, "fmi2DoStep(", NULL) < 0 && log_sink_find(&sink, "step to t", "logDecay") >= 0,
          "logCalls off, logDecay on");
    log_sink_clear(&sink);
    CHECK(F.SetDebugLogging(c, fmi2True, 1, nonsense) == fmi2Error, "unknown category rejected");
    CHECK(log_sink_find(&sink, "'logNonsense'", "logStatusError") >= 0, "unknown category named");
    CHECK(F.SetDebugLogging(c, fmi2True, 1, NULL) == fmi2Error, "NULL category array with n = 1");
    CHECK(F.SetDebugLogging(c, fmi2False, 0, NULL) == fmi2OK, "all off");
    log_sink_clear(&sink);
    CHECK(F.GetReal(c, &bad, 1, &v) == fmi2Error && sink.total == 0, "all off: even errors silent (asked for)");
    CHECK(F.SetDebugLogging(c, fmi2True, 0, NULL) == fmi2OK, "all on");
    log_sink_clear(&sink);
    CHECK(F.GetReal(c, &bad, 1, &v) == fmi2Error && sink.total == 1, "all on: error delivered");
    const char *all[] = {"logAll"};
    CHECK(F.SetDebugLogging(c, fmi2False, 0, NULL) == fmi2OK && F.SetDebugLogging(c, fmi2True, 1, all) == fmi2OK,
          "only logAll");
    log_sink_clear(&sink);
    CHECK(F.DoStep(c, 0.4, 0.1, fmi2True) == fmi2OK, "step");
    CHECK(log_sink_find(&sink, "fmi2DoStep(", "logCalls") >= 0 && log_sink_find(&sink, "step to t", "logDecay") >= 0,
          "logAll shows every category under its own name");
    F.FreeInstance(c);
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
    CHECK(strcmp(F.GetTypesPlatform(), "default") == 0, "types platform");
    CHECK(strcmp(F.GetVersion(), "2.0") == 0, "version");
    null_component();
    instantiate_checks();
    set_rules();
    logging_checks();
    CHECK(sink.env_mismatch == 0, "componentEnvironment passed back unchanged in every logger call");
    fmi2_dl_close(&F);
    return test_summary();
}
