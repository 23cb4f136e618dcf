/* test_fmi2_failures.c: the layer's reaction to a failing unit (AcsFail, argv[1] .so, argv[2] XML), as the
 * FMI 2.0 CS state machine prescribes: discard -> stepFailed (last successful time kept, rollback possible),
 * error -> error (getters and reset only), fatal -> fatal (only fmi2FreeInstance); calculate failing at
 * fmi2ExitInitializationMode or at a lazy get; work_create failing at instantiate; state_restored called.
 * Resources: argv[3] is the packaged resources/ directory; its acs_fail_gain.txt (3.5) is copied into a
 * fresh directory whose name has a space, passed percent-encoded: y = 3.5 u proves the decoded path
 * reaches the unit; without a resource location y = 3 u (the unit's default).
 */
#include <stdlib.h>
#include <unistd.h>

#include "fmi2_dl.h"
#include "test_util.h"

log_sink *log_sink_expected;
static log_sink sink;
static fmi2_api F;
static char guid[64];
static const fmi2CallbackFunctions cb = {log_sink_logger, NULL, NULL, NULL, &sink};

enum { VR_U, VR_Y, VR_MODE, VR_RESTORED };

static fmi2Component make(const char *name, int mode_before_init)
{
    fmi2Component c = F.Instantiate(name, fmi2CoSimulation, guid, NULL, &cb, fmi2False, fmi2False);
    if (!c)
        return NULL;
    fmi2ValueReference vm = VR_MODE;
    F.SetInteger(c, &vm, 1, &mode_before_init);
    F.SetupExperiment(c, fmi2False, 0, 0.0, fmi2False, 0);
    F.EnterInitializationMode(c);
    return c;
}

static void set_mode(fmi2Component c, int mode)
{
    fmi2ValueReference vm = VR_MODE;
    CHECK(F.SetInteger(c, &vm, 1, &mode) == fmi2OK, "set mode");
}

int main(int argc, char **argv)
{
    if (argc != 4 || fmi2_dl_load(&F, argv[1]) != 0 || read_guid(argv[2], guid) != 0) {
        printf("usage: %s AcsFail.so AcsFail.xml resources-dir\n", argv[0]);
        return 2;
    }
    log_sink_expected = &sink;
    fmi2ValueReference vy = VR_Y, vu = VR_U, vr = VR_RESTORED;
    double y = 0, t = -1, dv = 1, d = 0;
    int iv = 0;

    /* resources: packaged file, through a percent-encoded path with a space */
    char tmpl[] = "/tmp/acs fail XXXXXX", src[4096], dst[4200], uri[4400], line[64];
    CHECK(mkdtemp(tmpl) != NULL, "temporary resource dir");
    snprintf(src, sizeof src, "%s/acs_fail_gain.txt", argv[3]);
    snprintf(dst, sizeof dst, "%s/acs_fail_gain.txt", tmpl);
    FILE *fi = fopen(src, "r"), *fo = fopen(dst, "w");
    CHECK(fi && fo && fgets(line, sizeof line, fi) && fputs(line, fo) >= 0, "copy the packaged resource");
    if (fi)
        fclose(fi);
    if (fo)
        fclose(fo);
    const char *sp = strchr(tmpl, ' ');
    snprintf(uri, sizeof uri, "file://%.*s%%20fail%%20%s/", (int)(sp - tmpl), tmpl, sp + 6);
    fmi2Component r = F.Instantiate("res", fmi2CoSimulation, guid, uri, &cb, fmi2False, fmi2False);
    CHECK(r && F.EnterInitializationMode(r) == fmi2OK && F.ExitInitializationMode(r) == fmi2OK, "init with resources");
    CHECK(F.GetReal(r, &vy, 1, &y) == fmi2OK && y == 3.5, "gain 3.5 read from the packaged resource (y = 3.5 u, u = 1)");
    F.FreeInstance(r);
    remove(dst);
    rmdir(tmpl);

    /* work_create failure: no instance, a message */
    log_sink_clear(&sink);
    CHECK(F.Instantiate("fail_work", fmi2CoSimulation, guid, NULL, &cb, fmi2False, fmi2False) == NULL,
          "work_create failure gives NULL");
    CHECK(log_sink_find(&sink, "could not create its work data", "logStatusError") >= 0, "and says why");

    /* calculate error at exit init */
    fmi2Component c = make("exitinit", 1);
    log_sink_clear(&sink);
    CHECK(F.ExitInitializationMode(c) == fmi2Error, "exit init fails when calculate fails");
    CHECK(log_sink_find(&sink, "calculate: injected error", NULL) >= 0, "unit's own message delivered");
    CHECK(F.DoStep(c, 0, 0.1, fmi2True) == fmi2Error && log_sink_find(&sink, "fmi2DoStep: illegal call sequence", NULL) >= 0,
          "error state: doStep illegal");
    CHECK(F.GetReal(c, &vy, 1, &y) == fmi2OK, "error state: getters allowed");
    CHECK(F.Reset(c) == fmi2OK, "error state: reset allowed");
    CHECK(F.EnterInitializationMode(c) == fmi2OK && F.ExitInitializationMode(c) == fmi2OK,
          "after reset mode = 0 (start) again and init succeeds");
    CHECK(F.GetReal(c, &vy, 1, &y) == fmi2OK && y == 3.0, "y = 3 u with u start 1");
    F.FreeInstance(c);

    /* discard in doStep: stepFailed, time kept, rollback to a saved state */
    c = make("discard", 0);
    CHECK(F.ExitInitializationMode(c) == fmi2OK, "init");
    CHECK(F.DoStep(c, 0.0, 0.1, fmi2True) == fmi2OK, "step 1");
    fmi2FMUstate s = NULL;
    CHECK(F.GetFMUstate(c, &s) == fmi2OK, "save at t = 0.1");
    set_mode(c, 2);
    CHECK(F.DoStep(c, 0.1, 0.1, fmi2True) == fmi2Discard, "discarded step");
    CHECK(F.GetRealStatus(c, fmi2LastSuccessfulTime, &t) == fmi2OK && t == 0.1, "last successful time stays 0.1");
    fmi2Boolean term = 1;
    CHECK(F.GetBooleanStatus(c, fmi2Terminated, &term) == fmi2OK && term == fmi2False, "stepFailed: status queries");
    CHECK(F.DoStep(c, 0.1, 0.1, fmi2True) == fmi2Error, "stepFailed: doStep illegal");
    CHECK(F.SetReal(c, &vu, 1, &y) == fmi2Error, "stepFailed: set illegal");
    CHECK(F.GetReal(c, &vy, 1, &y) == fmi2OK, "stepFailed: get allowed");
    CHECK(F.GetInteger(c, &vr, 1, &iv) == fmi2OK && iv == 0, "no restore yet");
    CHECK(F.SetFMUstate(c, s) == fmi2OK, "rollback from stepFailed");
    CHECK(F.GetInteger(c, &vr, 1, &iv) == fmi2OK && iv == 1, "state_restored called once after set");
    CHECK(F.DoStep(c, 0.1, 0.05, fmi2True) == fmi2OK, "after rollback (mode 0 restored) a smaller step works");
    CHECK(F.GetRealStatus(c, fmi2LastSuccessfulTime, &t) == fmi2OK && t == 0.1 + 0.05, "time 0.15");
    CHECK(F.FreeFMUstate(c, &s) == fmi2OK, "free state");
    set_mode(c, 2);
    CHECK(F.DoStep(c, t, 0.1, fmi2True) == fmi2Discard, "discard again");
    CHECK(F.Terminate(c) == fmi2OK, "stepFailed: terminate allowed");
    F.FreeInstance(c);

    /* error in doStep */
    c = make("steperror", 0);
    F.ExitInitializationMode(c);
    set_mode(c, 3);
    CHECK(F.DoStep(c, 0.0, 0.1, fmi2True) == fmi2Error, "doStep error");
    CHECK(F.Terminate(c) == fmi2Error, "error state: terminate illegal");
    CHECK(F.GetFMUstate(c, &s) == fmi2OK, "error state: FMU state can be taken (for debugging)");
    F.FreeFMUstate(c, &s);
    F.FreeInstance(c);

    /* lazy calculate failing at a get, and in a directional derivative */
    c = make("lazy", 0);
    F.ExitInitializationMode(c);
    set_mode(c, 1);
    log_sink_clear(&sink);
    CHECK(F.GetReal(c, &vy, 1, &y) == fmi2Error, "get triggers a failing calculate");
    CHECK(log_sink_find(&sink, "instance is now in state error", NULL) >= 0, "error state announced");
    F.FreeInstance(c);
    c = make("dirder", 0);
    F.ExitInitializationMode(c);
    CHECK(F.GetDirectionalDerivative(c, &vy, 1, &vu, 1, &dv, &d) == fmi2OK && d == 3.0, "dy/du = 3");
    set_mode(c, 4);
    CHECK(F.GetDirectionalDerivative(c, &vy, 1, &vu, 1, &dv, &d) == fmi2Error, "dirder failure");
    CHECK(F.DoStep(c, 0, 0.1, fmi2True) == fmi2Error, "then in error state");
    F.FreeInstance(c);

    /* warning passes through, outputs still computed */
    c = make("warn", 6);
    CHECK(F.ExitInitializationMode(c) == fmi2Warning, "calculate warning at exit init");
    CHECK(F.DoStep(c, 0, 0.1, fmi2True) == fmi2OK, "still stepComplete");
    F.FreeInstance(c);

    /* fatal: nothing but fmi2FreeInstance */
    c = make("fatal", 0);
    F.ExitInitializationMode(c);
    set_mode(c, 5);
    CHECK(F.GetReal(c, &vy, 1, &y) == fmi2Fatal, "fatal calculate");
    CHECK(F.GetReal(c, &vy, 1, &y) == fmi2Error, "fatal: get illegal");
    CHECK(F.Reset(c) == fmi2Error, "fatal: reset illegal");
    CHECK(F.GetFMUstate(c, &s) == fmi2Error, "fatal: FMU state illegal");
    F.FreeInstance(c); /* frees (valgrind: no leak) */
    CHECK(sink.env_mismatch == 0, "environment passed back unchanged");
    fmi2_dl_close(&F);
    return test_summary();
}
