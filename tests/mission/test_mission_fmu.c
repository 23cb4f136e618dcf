/* test_mission_fmu.c: Mission.fmu through the master's importer.
 *  - the reference mission (built-in polar) stepped at 300 s equals the core's one-shot flight (to 1e-7:
 *    each step restarts CVODES, rtol 1e-10 over ~60 restarts) and ends with finished = true;
 *  - FMU state rollback and serialisation reproduce a step bit for bit;
 *  - directional derivatives equal central differences through fmi2SetReal/fmi2GetReal (before the start
 *    and in several segments, drag input mode);
 *  - the step sensitivities J.* equal central differences of whole steps (rollback with FMU states) on the
 *    first step (initial fuel) and on steps containing segment switches;
 *  - a nonsensical program fails at fmi2ExitInitializationMode, an unreachable event at fmi2DoStep, both
 *    with fmi2Error and a message naming the segment.
 * Usage: test_mission_fmu <path to Mission.fmu>
 */
#include <stdlib.h>
#include <string.h>

#include "fmi2_functions.h"
#include "msn_flight.h"
#include "mst_fmu.h"
#include "test_util.h"

static char last_error[1024];

static void log_cb(void *user, const char *instance, int status, const char *category, const char *message)
{
    (void)user;
    (void)instance;
    (void)category;
    if (status >= fmi2Error && strstr(message, "segment"))
        snprintf(last_error, sizeof last_error, "%s", message);
}

static double get(mst_fmu *f, const char *name)
{
    double v = NAN;
    CHECK(mst_fmu_get_by_name(f, name, &v) == fmi2OK, name);
    return v;
}

static mst_fmu *start(const char *path, int polar, double drag)
{
    mst_callbacks cb = {log_cb, NULL, 0};
    char err[512];
    mst_fmu *f = mst_fmu_load(path, &cb, err, sizeof err);
    if (!f) {
        printf("%s\n", err);
        return NULL;
    }
    CHECK(mst_fmu_instantiate(f, "mission") == fmi2OK, "instantiate");
    CHECK(mst_fmu_setup(f, 0.0, 0, 0.0) == fmi2OK, "setup");
    CHECK(mst_fmu_set_by_name(f, "use_builtin_polar", polar) == fmi2OK, "set polar flag");
    CHECK(mst_fmu_enter_init(f) == fmi2OK, "enter init");
    CHECK(mst_fmu_set_by_name(f, "drag", drag) == fmi2OK, "set drag");
    /* the long runs need no step sensitivities (they are tested below, and cost ~10x under valgrind) */
    CHECK(mst_fmu_set_by_name(f, "step_sensitivities", 0) == fmi2OK, "sensitivities off");
    return f;
}

static const char *dd_out[] = {"gamma", "acceleration", "load_factor", "thrust", "thrust_setting", "fuel_flow",
                               "mass", "fuel", "trip_fuel"};
#define N_DD (sizeof dd_out / sizeof dd_out[0])

/* directional derivatives w.r.t. each of the given inputs against central differences */
static void check_dirder(mst_fmu *f, const char **in, const double *step, int n_in, const char *where)
{
    unsigned vo[N_DD], vi[8];
    mst_type t;
    for (size_t o = 0; o < N_DD; ++o)
        mst_fmu_vr(f, dd_out[o], &vo[o], &t);
    for (int k = 0; k < n_in; ++k) {
        CHECK(mst_fmu_vr(f, in[k], &vi[k], &t) == 0, in[k]);
        double x0, one = 1.0, dd[N_DD], op[N_DD], om[N_DD];
        mst_fmu_get_real(f, &vi[k], 1, &x0);
        CHECK(mst_fmu_dirder(f, vo, N_DD, &vi[k], 1, &one, dd) == fmi2OK, "dirder");
        /* at a bound (thrust setting 0: idle) the FMU gives the right derivative: forward difference */
        int fwd = x0 == 0.0 && strstr(in[k], ".c2") != NULL;
        double xp = x0 + step[k], xm = fwd ? x0 : x0 - step[k];
        mst_fmu_set_real(f, &vi[k], 1, &xp);
        mst_fmu_get_real(f, vo, N_DD, op);
        mst_fmu_set_real(f, &vi[k], 1, &xm);
        mst_fmu_get_real(f, vo, N_DD, om);
        mst_fmu_set_real(f, &vi[k], 1, &x0);
        for (size_t o = 0; o < N_DD; ++o) {
            double fd = (op[o] - om[o]) / ((fwd ? 1.0 : 2.0) * step[k]);
            double ref = 0.0;
            mst_fmu_get_real(f, &vo[o], 1, &ref);
            char what[128];
            snprintf(what, sizeof what, "%s: d %s / d %s", where, dd_out[o], in[k]);
            /* central differences: truncation ~step^2 f''' ~1e-9 relative, rounding 1e-16 |f|/step; the
             * forward difference at idle is exact here (fuel flow is linear in the thrust setting) */
            CHECK_REL(dd[o], fd, 1e-5, 1e-9 * fabs(ref) / step[k] + 1e-12, what);
        }
    }
}

static const char *zrow[4] = {"x", "h", "v", "m_f"};
static const char *zout[4] = {"distance", "altitude", "tas", "fuel"};

/* J.<row>.<input> after the step [t, t + h] against central differences in `input` (state rolled back) */
static void check_step_sens(mst_fmu *f, double t, double h, const char **inputs, const char **cols,
                            const double *steps, int n, const char *where)
{
    mst_fmu_state *s0 = NULL;
    unsigned vz[4], vj[4];
    mst_type ty;
    for (int r = 0; r < 4; ++r)
        mst_fmu_vr(f, zout[r], &vz[r], &ty);
    CHECK(mst_fmu_get_state(f, &s0) == fmi2OK, "get state before the step");
    CHECK(mst_fmu_do_step(f, t, h) == fmi2OK, "nominal step");
    double jac[8][4], seg_after = get(f, "segment");
    for (int k = 0; k < n; ++k) {
        char nm[96];
        for (int r = 0; r < 4; ++r) {
            snprintf(nm, sizeof nm, "J.%s.%s", zrow[r], cols[k]);
            CHECK(mst_fmu_vr(f, nm, &vj[r], &ty) == 0, nm);
        }
        mst_fmu_get_real(f, vj, 4, jac[k]);
    }
    for (int k = 0; k < n; ++k) {
        double zp[4], zm[4], zq[4], x0;
        CHECK(mst_fmu_set_state(f, s0) == fmi2OK, "roll back");
        x0 = get(f, inputs[k]);
        /* at idle (thrust setting 0, a bound) J is the right derivative: one-sided second-order
         * difference (-3 z(0) + 4 z(e) - z(2e))/(2e) */
        int one_sided = x0 == 0.0 && strstr(inputs[k], ".c2") != NULL;
        for (int sign = 0; sign < 2 + one_sided; ++sign) {
            double e = one_sided ? (sign == 0 ? steps[k] : sign == 1 ? 0.0 : 2.0 * steps[k])
                                 : (sign ? -steps[k] : steps[k]);
            CHECK(mst_fmu_set_state(f, s0) == fmi2OK, "roll back");
            CHECK(mst_fmu_set_by_name(f, inputs[k], x0 + e) == fmi2OK, "perturb input");
            CHECK(mst_fmu_do_step(f, t, h) == fmi2OK, "perturbed step");
            CHECK(get(f, "segment") == seg_after, "perturbed step ends in the same segment");
            mst_fmu_get_real(f, vz, 4, sign == 0 ? zp : sign == 1 ? zm : zq);
        }
        for (int r = 0; r < 4; ++r) {
            double fd = one_sided ? (-3.0 * zm[r] + 4.0 * zp[r] - zq[r]) / (2.0 * steps[k])
                                  : (zp[r] - zm[r]) / (2.0 * steps[k]);
            char what[160];
            snprintf(what, sizeof what, "%s: J.%s.%s", where, zrow[r], cols[k]);
            /* rtol 1e-12 flights: difference noise ~1e-12 |z|/e; truncation O(e^2) */
            CHECK_ABS(jac[k][r], fd, 1e-4 * fabs(fd) + 1e-9 * (fabs(zp[r]) + 1.0) / steps[k], what);
        }
    }
    /* leave the instance after the nominal step */
    CHECK(mst_fmu_set_state(f, s0) == fmi2OK, "roll back");
    CHECK(mst_fmu_do_step(f, t, h) == fmi2OK, "nominal step again");
    mst_fmu_free_state(f, &s0);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        printf("usage: test_mission_fmu Mission.fmu\n");
        return 2;
    }
    const char *path = argv[1];

    /* reference mission, built-in polar, 60 s steps */
    mst_fmu *f = start(path, 1, 0.0);
    if (!f)
        return test_summary();
    CHECK(mst_fmu_exit_init(f) == fmi2OK, "exit init");
    double t = 0.0, h = 300.0;
    int prev_seg = 0, order_ok = 1, steps = 0;
    mst_fmu_state *s = NULL;
    while (get(f, "finished") == 0.0 && steps < 1000) {
        if (steps == 20) /* t = 6000 s */
            CHECK(mst_fmu_get_state(f, &s) == fmi2OK, "get state");
        CHECK(mst_fmu_do_step(f, t, h) == fmi2OK, "step");
        t += h;
        ++steps;
        int seg = (int)get(f, "segment");
        order_ok &= seg >= prev_seg;
        prev_seg = seg;
    }
    CHECK(order_ok, "segment index never decreases");
    CHECK(get(f, "finished") == 1.0 && get(f, "segment") == 15.0, "all fifteen segments flown");
    msn_mission m;
    msn_mission_default(&m);
    m.use_polar = 1;
    msn_solver *sol = NULL;
    msn_fstate ref;
    char err[512];
    CHECK(msn_solver_create(&sol, err, sizeof err) == 0, "solver");
    CHECK(msn_fstate_init(&m, &ref, err, sizeof err) == 0 && msn_flight_run(sol, &m, &ref, 0.0, err, sizeof err) == 0,
          "core reference flight");
    CHECK_REL(get(f, "trip_fuel"), m.m_fuel0 - ref.y[3], 1e-7, 1.0, "trip fuel as the core's");
    CHECK_REL(get(f, "distance"), ref.y[0], 1e-7, 1.0, "range as the core's");
    CHECK_REL(get(f, "mission_time"), ref.t, 1e-7, 1.0, "block time as the core's");
    CHECK_REL(get(f, "seg[10].distance"), 2671.0e3, 1e-9, 1.0, "segment 3.3 flies its 2,671 km");
    printf("FMU: trip fuel %.3f kg, range %.4f km, time %.3f s in %d steps\n", get(f, "trip_fuel"),
           get(f, "distance") * 1e-3, get(f, "mission_time"), steps);

    /* rollback: the step after the saved state, twice, and through serialisation */
    unsigned vo[6];
    mst_type ty;
    const char *names[6] = {"altitude", "tas", "fuel", "distance", "mission_time", "thrust"};
    for (int i = 0; i < 6; ++i)
        mst_fmu_vr(f, names[i], &vo[i], &ty);
    double a[6], b[6], c[6];
    CHECK(mst_fmu_set_state(f, s) == fmi2OK, "set state");
    CHECK(mst_fmu_do_step(f, 6000.0, 60.0) == fmi2OK, "step after rollback");
    mst_fmu_get_real(f, vo, 6, a);
    CHECK(mst_fmu_set_state(f, s) == fmi2OK, "set state again");
    CHECK(mst_fmu_do_step(f, 6000.0, 60.0) == fmi2OK, "step after second rollback");
    mst_fmu_get_real(f, vo, 6, b);
    unsigned char *bytes = NULL;
    size_t nb = 0;
    mst_fmu_state *s2 = NULL;
    CHECK(mst_fmu_serialize_state(f, s, &bytes, &nb) == fmi2OK, "serialize");
    CHECK(mst_fmu_deserialize_state(f, bytes, nb, &s2) == fmi2OK, "deserialize");
    CHECK(mst_fmu_set_state(f, s2) == fmi2OK, "set deserialized state");
    CHECK(mst_fmu_do_step(f, 6000.0, 60.0) == fmi2OK, "step after deserialization");
    mst_fmu_get_real(f, vo, 6, c);
    for (int i = 0; i < 6; ++i)
        CHECK(a[i] == b[i] && a[i] == c[i], "rollback reproduces the step bit for bit");
    free(bytes);
    mst_fmu_free_state(f, &s);
    mst_fmu_free_state(f, &s2);
    mst_fmu_free(&f);

    /* directional derivatives with the drag input (45 kN held): before the start and in segments */
    f = start(path, 0, 45.0e3);
    if (!f)
        return test_summary();
    CHECK(mst_fmu_exit_init(f) == fmi2OK, "exit init (drag input)");
    {
        const char *in[] = {"drag", "m_oem", "m_fuel0", "seg[2].c1", "seg[2].c2"};
        const double st[] = {1.0, 0.1, 0.1, 1e-5, 1e-6};
        check_dirder(f, in, st, 5, "before the start (segment 2.4 equations)");
    }
    t = 0.0;
    /* 2.5 (CAS climb), 2.7, 3.1 (cruise), 3.2 (step climb), 4.2 (idle descent) */
    const int want[] = {3, 5, 8, 9, 12};
    int n_checked = 0;
    for (int w = 0; w < 5; ++w) {
        while ((int)get(f, "segment") < want[w] && get(f, "finished") == 0.0 && t < 30000.0) {
            double hh = t < 2500.0 ? 30.0 : 300.0; /* short climb segments, long cruise */
            int rc = mst_fmu_do_step(f, t, hh);
            t += hh;
            if (rc != fmi2OK) {
                printf("step failed: %s\n", last_error);
                break;
            }
        }
        if ((int)get(f, "segment") != want[w])
            continue; /* a short segment stepped over: its check is skipped */
        char c1[32], c2[32], where[64];
        snprintf(c1, sizeof c1, "seg[%d].c1", want[w]);
        snprintf(c2, sizeof c2, "seg[%d].c2", want[w]);
        snprintf(where, sizeof where, "segment %d", want[w]);
        const char *in[] = {"drag", "m_oem", c1, c2};
        const double st[] = {1.0, 0.1, 1e-5, 1e-6};
        check_dirder(f, in, st, 4, where);
        ++n_checked;
    }
    CHECK(n_checked == 5, "directional derivatives checked in all five segments");
    mst_fmu_free(&f);

    /* step sensitivities against whole-step central differences (drag input 45 kN, rtol 1e-12) */
    {
        mst_callbacks cb = {log_cb, NULL, 0};
        f = mst_fmu_load(path, &cb, err, sizeof err);
        CHECK(f != NULL, "load");
        CHECK(mst_fmu_instantiate(f, "mission") == fmi2OK && mst_fmu_setup(f, 0.0, 0, 0.0) == fmi2OK, "inst");
        CHECK(mst_fmu_set_by_name(f, "solver.rtol", 1e-12) == fmi2OK, "set rtol");
        /* the drag input (the FMU's default is the built-in polar) */
        CHECK(mst_fmu_set_by_name(f, "use_builtin_polar", 0) == fmi2OK, "drag input");
        CHECK(mst_fmu_enter_init(f) == fmi2OK, "enter init");
        CHECK(mst_fmu_set_by_name(f, "drag", 45.0e3) == fmi2OK, "set drag");
        CHECK(mst_fmu_exit_init(f) == fmi2OK, "exit init");
        CHECK(mst_fmu_set_by_name(f, "step_sensitivities", 1) == fmi2OK, "sensitivities on");
        /* first step: the take-off weight fraction and the initial fuel */
        const char *in0[] = {"m_fuel0", "seg[1].c1", "seg[1].end_value", "seg[2].c2", "drag", "m_oem"};
        const char *col0[] = {"m_f", "seg[1].c1", "seg[1].end_value", "seg[2].c2", "drag", "m_oem"};
        const double st0[] = {1.0, 1e-6, 0.5, 1e-5, 10.0, 1.0};
        check_step_sens(f, 0.0, 20.0, in0, col0, st0, 6, "first step");
        /* steps containing the ends of 2.5 (altitude), 3.1 (fuel ratio), 3.3 (distance), 4.1 (CAS) */
        msn_mission md;
        msn_mission_default(&md);
        msn_fstate rd;
        CHECK(msn_fstate_init(&md, &rd, err, sizeof err) == 0 && msn_flight_run(sol, &md, &rd, 45.0e3, err, sizeof err) == 0,
              "core flight with the drag input");
        const int ends[] = {2, 7, 9, 10};
        double tt = 20.0;
        for (int e = 0; e < 4; ++e) {
            int j = ends[e];
            double ta = floor(rd.rec[j].t1 / 20.0) * 20.0;
            /* keep the switch inside the step [ta, ta + 20], away from its ends */
            if (rd.rec[j].t1 - ta < 2.0)
                ta -= 10.0;
            else if (ta + 20.0 - rd.rec[j].t1 < 2.0)
                ta += 10.0;
            int rc = fmi2OK;
            /* fly to the window without sensitivities (tunable), then step with them */
            CHECK(mst_fmu_set_by_name(f, "step_sensitivities", 0) == fmi2OK, "sensitivities off");
            while (tt < ta - 1e-9 && rc == fmi2OK) {
                double hh = fmin(600.0, ta - tt);
                rc = mst_fmu_do_step(f, tt, hh);
                tt += hh;
            }
            CHECK(mst_fmu_set_by_name(f, "step_sensitivities", 1) == fmi2OK, "sensitivities on");
            char c2a[32], eva[32], c2b[32], where[64];
            snprintf(c2a, sizeof c2a, "seg[%d].c2", j + 1);
            snprintf(eva, sizeof eva, "seg[%d].end_value", j + 1);
            snprintf(c2b, sizeof c2b, "seg[%d].c2", j + 2);
            snprintf(where, sizeof where, "step with the end of segment %g", md.seg[j].id);
            const char *in[] = {"drag", "m_oem", c2a, eva, c2b};
            double ev = 1e-6 * fabs(md.seg[j].value) + 1e-4;
            /* the Mach of a cruise (c2) is held from the segment start: its column is zero, FD too */
            const double st[] = {10.0, 1.0, 1e-5, ev, 1e-5};
            int seg_before = (int)get(f, "segment");
            check_step_sens(f, tt, 20.0, in, in, st, 5, where);
            CHECK((int)get(f, "segment") > seg_before, "the step contains a switch");
            tt += 20.0;
        }
        mst_fmu_free(&f);
    }

    /* a nonsensical program: negative thrust setting of segment 2.5 */
    f = start(path, 1, 0.0);
    if (f) {
        last_error[0] = 0;
        CHECK(mst_fmu_set_by_name(f, "seg[3].c2", -0.1) == fmi2OK, "set thrust setting");
        CHECK(mst_fmu_exit_init(f) == fmi2Error, "bad program fails at exit init");
        CHECK(strstr(last_error, "segment 2.5") && strstr(last_error, "thrust setting -0.1"), "message names it");
        printf("bad program -> %s\n", last_error);
        mst_fmu_free(&f);
    }
    /* an unreachable event: a drag no thrust overcomes in the first climb */
    f = start(path, 0, 400.0e3);
    if (f) {
        last_error[0] = 0;
        CHECK(mst_fmu_exit_init(f) == fmi2OK, "exit init");
        int rc = fmi2OK;
        for (t = 0.0; t < 3000.0 && rc == fmi2OK; t += 60.0)
            rc = mst_fmu_do_step(f, t, 60.0);
        CHECK(rc == fmi2Error, "unreachable event fails the step");
        CHECK(strstr(last_error, "segment 2.4") && strstr(last_error, "CAS"), "message names segment and event");
        printf("unreachable -> %s\n", last_error);
        mst_fmu_free(&f);
    }
    msn_solver_free(&sol);
    return test_summary();
}
