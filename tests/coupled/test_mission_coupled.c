/* test_mission_coupled.c: a short fully coupled mission (coupled.mission.coupled): the a320 case's four
 * FMUs with a five-segment program (take-off weight fraction, acceleration, CAS climb to Mach 0.42, a
 * 600 s cruise at Mach 0.42, an idle Mach descent to FL 30), written by this test into a work directory.
 *  - conservation: mass lost = trip fuel = sum of the segments' fuel (1e-9 relative: sums of the same
 *    few doubles); segment times and distances sum to block time and range (1e-9);
 *  - the structure's mass feeds the OEM: OEM - m_owe_ref = 2 (half-wing mass - m_wing_half_ref) to 1e-9,
 *    also after the skin design variables are scaled by 1.1 (a different half-wing mass);
 *  - trimmed points: at every communication point L + T sin(alpha + tilt) = nz m g (Trim's normal balance,
 *    1e-6: trim_tol 1e-8 with margin), and the point trimmed afresh at the row's state requires Mission's
 *    thrust along the engine axis: Trim's thrust_required = (D + m g sin gamma + m a) / cos(alpha + tilt) =
 *    Mission's thrust (1e-6; without the thrust loss in Mission's drag input they differ by 1 - cos(alpha +
 *    tilt), 1e-3 to 5e-3 here); the sample points' L/D = lift/drag of their analysis and their
 *    lift is the cruise weight within 1 % (at Mach 0.42 the thrust's normal component is < 1 %);
 *  - convergence: Euler's trip-fuel error against Heun at 48 steps halves from 6 to 12 steps (observed
 *    order in [0.5, 1.6]: few steps, not yet asymptotic), and Heun's error at 6 and 12 steps is smaller
 *    than Euler's (second order in the coupling: shown on the full mission in coupled.mission.polar);
 *  - error paths: a program with an unknown key fails naming the file, the segment and the key; a case
 *    whose points cannot trim (alpha_max 0.5 deg) stops `aerocosim mission` with the point's message and
 *    leaves no output folder; a negative start.fuel_kg fails naming the file, the key and the value;
 *  - fixed reference profile: with start.fuel_kg the heavier design takes off with that fuel and its
 *    take-off mass exceeds the MTOW by the OEM change (1e-9);
 *  - `aerocosim reserve` (not quick): rewrites only mission.json's start; fuel_kg = tow - payload - OEM of
 *    the initial design (1e-12); the mission flown again (euler, 6 steps, as the reserve was computed) from
 *    the stored values lands with exactly the stored minimum landing fuel (margin below 1e-6 kg: the same
 *    flight, values stored with %.17g).
 * Usage: test_mission_coupled <a320 case dir> <fmu dir> <work dir> [quick]  (quick: no convergence runs)
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fmi2_types.h"
#include "mst_commands.h"
#include "mst_mission.h"
#include "mst_mission_coupled.h"
#include "mst_mission_program.h"
#include "mst_mission_samples.h"
#include "test_util.h"

static const char *short_program =
    "{\n \"_doc\": \"test: a short program\",\n \"segments\": [\n"
    "  {\"id\": \"1.1\", \"kind\": \"weight_fraction\", \"wf\": 0.9959, \"end\": {\"fl\": 30}},\n"
    "  {\"id\": \"2.4\", \"kind\": \"acceleration\", \"climb_rate_m_s\": 6.096, \"thrust_setting\": 0.773, \"end\": {\"cas_kt\": 250}},\n"
    "  {\"id\": \"2.5\", \"kind\": \"climb_cas\", \"cas_kt\": 250, \"thrust_setting\": 0.587, \"end\": {\"mach\": 0.42}},\n"
    "  {\"id\": \"3.1\", \"kind\": \"cruise\", \"climb_rate_m_s\": 0.0, \"mach\": 0.42, \"end\": {\"time_s\": 600}},\n"
    "  {\"id\": \"4.1\", \"kind\": \"descent_mach\", \"mach\": 0.42, \"thrust_setting\": 0.0, \"end\": {\"fl\": 30}}\n"
    " ],\n \"start\": {\"payload_kg\": 20000, \"tow_kg\": 77000},\n \"sample_points\": {\"n\": [2]}\n}\n";

static void put(const char *dir, const char *name, const char *text)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "wb");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
    CHECK(f != NULL, path);
}

static void copy(const char *from_dir, const char *to_dir, const char *name)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/%s", from_dir, name);
    char *t = test_read_file(path);
    if (t)
        put(to_dir, name, t);
    free(t);
}

/* a case dir with the a320 files, the short program, and case.json with one replacement (or none) */
static void make_case(const char *a320, const char *dir, const char *from, const char *to)
{
    mkdir(dir, 0777);
    copy(a320, dir, "load_cases.json");
    copy(a320, dir, "jig.json");
    put(dir, "mission.json", short_program);
    char path[2048];
    snprintf(path, sizeof path, "%s/case.json", a320);
    char *t = test_read_file(path);
    CHECK(t != NULL, "read a320 case.json");
    if (!t)
        return;
    if (from) {
        char *p = strstr(t, from);
        CHECK(p != NULL, from);
        if (p) {
            size_t n = strlen(t) - strlen(from) + strlen(to) + 1;
            char *o = malloc(n);
            snprintf(o, n, "%.*s%s%s", (int)(p - t), t, to, p + strlen(from));
            free(t);
            t = o;
        }
    }
    put(dir, "case.json", t);
    free(t);
}

static void log_cb(void *user, const char *instance, int status, const char *category, const char *message)
{
    (void)user;
    (void)category;
    if (status >= fmi2Error)
        printf("[%s] %s\n", instance, message);
}

static int fly(mst_system *s, const mst_mission_program *p, mst_mission_scheme sc, int n, mst_mission_coupled *mc,
               mst_mission_result *res)
{
    char err[8192];
    if (mst_mission_coupled_prepare(s, p, mc, err, sizeof err) != 0) {
        printf("prepare: %s\n", err);
        return -1;
    }
    mst_mission_settings set;
    mst_mission_settings_default(&set);
    set.scheme = sc;
    set.n_steps = n;
    int rc = mst_mission_run(mc->mission, &set, mst_mission_coupled_aero, mc, res, err, sizeof err);
    if (rc != 0)
        printf("run: %s\n", err);
    return rc;
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        printf("usage: test_mission_coupled <a320 case dir> <fmu dir> <work dir> [quick]\n");
        return 2;
    }
    const char *a320 = argv[1], *fmu_dir = argv[2], *work = argv[3];
    const int quick = argc > 4 && strcmp(argv[4], "quick") == 0;
    char dir[2048], err[8192];
    mkdir(work, 0777);
    snprintf(dir, sizeof dir, "%s/short", work);
    make_case(a320, dir, NULL, NULL);

    mst_case *c = mst_case_load(dir, err, sizeof err);
    CHECK(c != NULL, err);
    if (!c)
        return test_summary();
    mst_mission_program prog;
    CHECK(mst_mission_program_load(mst_case_mission_file(c), &prog, err, sizeof err) == 0, err);
    CHECK(prog.n_seg == 5 && prog.kind[3] == 5 && prog.event[3] == 7, "program parsed (kinds, events)");
    mst_callbacks cb = {log_cb, NULL, 0};
    mst_system *s = mst_system_open(c, fmu_dir, &cb, err, sizeof err);
    CHECK(s != NULL, err);
    if (!s) {
        mst_case_free(&c);
        return test_summary();
    }

    mst_mission_coupled mc;
    mst_mission_result res;
    int rc = fly(s, &prog, MST_MISSION_EULER, 6, &mc, &res);
    CHECK(rc == 0, "short coupled mission (euler, 6 steps)");
    if (rc == 0) {
        printf("euler 6: trip fuel %.6f kg, time %.3f s, range %.3f m, %d steps, %ld analyses, %ld FSI, %ld trim\n",
               res.trip_fuel, res.block_time, res.range, res.n_steps, res.n_aero_evals, res.fsi_iterations,
               res.trim_iterations);
        CHECK_REL(mc.m_oem - mc.m_owe_ref, 2.0 * (mc.m_wing_half - mc.m_wing_half_ref), 1e-9, 1e-6,
                  "OEM moves by twice the half-wing change");
        CHECK_REL(res.m_oem, mc.m_oem, 1e-12, 1.0, "the unit flew that OEM");
        CHECK_REL(res.m_fuel0, prog.tow - prog.payload - mc.m_oem, 1e-12, 1.0, "initial fuel = TOW - payload - OEM");
        double sf = 0.0, st = 0.0, sd = 0.0;
        for (int j = 0; j < res.n_seg; ++j) {
            sf += res.seg[j].fuel;
            st += res.seg[j].time;
            sd += res.seg[j].distance;
        }
        CHECK_REL(res.mass_start - res.mass_end, res.trip_fuel, 1e-9, 1.0, "mass lost = trip fuel");
        CHECK_REL(sf, res.trip_fuel, 1e-9, 1.0, "segment fuel sums to trip fuel");
        CHECK_REL(st, res.block_time, 1e-9, 1.0, "segment times sum to block time");
        CHECK_REL(sd, res.range, 1e-9, 1.0, "segment distances sum to range");
        CHECK(res.n_seg == 5 && strcmp(res.seg[3].id, "3.1") == 0, "segment ids from the program");
        CHECK_REL(res.seg[3].time, 600.0, 1e-9, 1.0, "cruise lasts its 600 s end event");
        double tilt = NAN;
        CHECK(mst_fmu_get_by_name(mst_system_unit(s, "trim"), "tilt", &tilt) == fmi2OK, "Trim's engine tilt");
        for (size_t i = 0; i + 1 < res.n_rows; ++i) {
            const mst_mission_row *r = &res.rows[i];
            /* Trim's normal balance L + T sin(alpha + tilt) = nz m g, solved to trim_tol 1e-8 (relative to
             * m g); the row's thrust is re-read after the drag loop, which moves it by < 1e-8 relative */
            CHECK_REL(r->lift + r->thrust * sin(r->alpha + tilt), r->nz * r->mass * 9.80665, 1e-6, 1.0,
                      "trimmed: L + T sin(alpha + tilt) = nz m g");
            /* along the path: Mission's engine thrust is what Trim requires along the engine axis,
             * (D + m g sin gamma + m a) / cos(alpha + tilt), at the row's state, the point trimmed afresh */
            mst_mission_point p = {r->time, r->mach, r->altitude, r->tas,    r->gamma,     r->accel,
                                   r->nz,   r->mass, r->fuel,     r->thrust, r->fuel_flow, r->segment};
            mst_point_in in;
            mst_point_out o;
            mst_mission_coupled_point_in(&mc, &p, &in);
            CHECK(mst_point_trim(s, &in, &mc.pset, &o, err, sizeof err) == 0 && o.converged, err);
            CHECK_REL(o.thrust_required, r->thrust, 1e-6, 1.0, "Trim's thrust required = Mission's thrust");
            CHECK_REL(r->drag - r->thrust_loss, o.drag, 1e-6, 1.0, "row's aerodynamic drag = the trimmed drag");
            if (i == 1 || i + 2 == res.n_rows)
                printf("row %zu (segment %d): T %.2f N, Trim's T_req %.2f N, alpha + tilt %.3f deg, loss %.2f N\n", i,
                       r->segment, r->thrust, o.thrust_required, (r->alpha + tilt) * 57.29577951308232, r->thrust_loss);
        }
        mst_mission_sample smp[2];
        mst_mission_breguet b;
        rc = mst_mission_samples(&res, 2, mst_mission_coupled_aero, &mc, smp, &b, err, sizeof err);
        CHECK(rc == 0, err);
        if (rc == 0) {
            CHECK_REL(b.t_a, res.seg[3].t_start, 1e-12, 1.0, "cruise window starts with 3.1");
            CHECK_REL(b.t_b - b.t_a, 600.0, 1e-9, 1.0, "cruise window is the 600 s cruise");
            for (int i = 0; i < 2; ++i) {
                CHECK_REL(smp[i].dt, 300.0, 1e-9, 1.0, "each sample carries half the cruise");
                CHECK_REL(smp[i].t, b.t_a + 150.0 + 300.0 * i, 1e-9, 1.0, "samples at the interval midpoints");
                CHECK_REL(smp[i].ld, smp[i].lift / smp[i].drag, 1e-12, 1.0, "L/D of the analysis");
                CHECK_REL(smp[i].lift, smp[i].mass * 9.80665, 1e-2, 1.0, "sample trimmed at 1 g");
            }
            /* Breguet: m2 carries the landing mass with reserve back over the simulated descent ratio */
            double m_land = res.m_oem + res.m_payload + res.m_reserve;
            CHECK(b.m2 > m_land && b.m1 > b.m2, "Breguet masses ordered: m1 > m2 > landing mass with reserve");
            printf("samples: D %.2f / %.2f N, L/D %.4f / %.4f; Breguet %.1f km\n", smp[0].drag, smp[1].drag, smp[0].ld,
                   smp[1].ld, b.range / 1000.0);
        }
        mst_mission_result_free(&res);
    }

    if (!quick) {
        double ref = NAN, e[2][2];
        if (fly(s, &prog, MST_MISSION_HEUN, 48, &mc, &res) == 0) {
            ref = res.trip_fuel;
            printf("heun 48 (reference): trip fuel %.6f kg, %ld analyses\n", ref, res.n_aero_evals);
            mst_mission_result_free(&res);
        }
        CHECK(isfinite(ref), "reference run");
        static const int ns[2] = {6, 12};
        for (int sc = 0; sc < 2 && isfinite(ref); ++sc)
            for (int i = 0; i < 2; ++i) {
                e[sc][i] = NAN;
                if (fly(s, &prog, sc ? MST_MISSION_HEUN : MST_MISSION_EULER, ns[i], &mc, &res) == 0) {
                    e[sc][i] = fabs(res.trip_fuel - ref);
                    printf("%s %d: trip fuel %.6f kg, error %.4e kg\n", sc ? "heun" : "euler", ns[i], res.trip_fuel,
                           e[sc][i]);
                    mst_mission_result_free(&res);
                }
            }
        if (isfinite(ref)) {
            double p = log(e[0][0] / e[0][1]) / log(2.0);
            printf("euler observed order 6 -> 12: %.3f\n", p);
            CHECK(p > 0.5 && p < 1.6, "euler converges at about first order to the heun reference");
            CHECK(e[1][0] < e[0][0] && e[1][1] < e[0][1], "heun closer to the reference than euler");
        }
    }

    /* the Structure's mass feeds the OEM for another design: skins 10 % thicker */
    {
        mst_fmu *st = mst_system_unit(s, "structure");
        double m0 = NAN, m1 = NAN, x;
        mst_fmu_get_by_name(st, "mass", &m0);
        const mst_md *md = mst_fmu_md(st);
        for (size_t i = 0; i < md->n_vars; ++i)
            if (md->vars[i].causality == MST_INPUT && strncmp(md->vars[i].name, "x[", 2) == 0 &&
                mst_fmu_get_by_name(st, md->vars[i].name, &x) == 0)
                mst_fmu_set_by_name(st, md->vars[i].name, 1.1 * x);
        mst_fmu_get_by_name(st, "mass", &m1);
        CHECK(m1 > m0 * 1.05, "a heavier wing after scaling the design variables");
        CHECK(mst_mission_coupled_prepare(s, &prog, &mc, err, sizeof err) == 0, err);
        CHECK_REL(mc.m_oem - mc.m_owe_ref, 2.0 * (m1 - mc.m_wing_half_ref), 1e-9, 1e-6,
                  "OEM follows the new half-wing mass x 2");
        double oem = NAN;
        mst_fmu_get_by_name(mc.mission, "m_oem", &oem);
        CHECK_REL(oem, mc.m_oem, 1e-12, 1.0, "Mission's m_oem input set");
        /* the fixed reference profile: the heavier design takes off with the initial design's fuel and its
         * take-off mass exceeds the MTOW by the OEM change (reported, not refused) */
        mst_mission_program fixed = prog;
        fixed.has_fuel0 = 1;
        fixed.fuel0 = prog.tow - prog.payload - mc.m_owe_ref;
        CHECK(mst_mission_coupled_prepare(s, &fixed, &mc, err, sizeof err) == 0, err);
        double fuel_set = NAN;
        mst_fmu_get_by_name(mc.mission, "m_fuel0", &fuel_set);
        CHECK_REL(fuel_set, fixed.fuel0, 1e-12, 1.0, "fixed initial fuel set on Mission");
        CHECK_REL(mc.m_takeoff - mc.m_tow_limit, mc.m_oem - mc.m_owe_ref, 1e-9, 1e-6,
                  "take-off mass above MTOW by the OEM change");
    }
    mst_system_close(&s);
    mst_case_free(&c);

    /* error paths */
    {
        char bad[2048];
        snprintf(bad, sizeof bad, "%s/badprog", work);
        make_case(a320, bad, NULL, NULL);
        char *t = NULL;
        size_t n = strlen(short_program) + 64;
        t = malloc(n);
        const char *k = strstr(short_program, "\"thrust_setting\": 0.587");
        snprintf(t, n, "%.*s\"thrust\": 0.5, %s", (int)(k - short_program), short_program, k);
        put(bad, "mission.json", t);
        free(t);
        char path[2100];
        snprintf(path, sizeof path, "%s/mission.json", bad);
        rc = mst_mission_program_load(path, &prog, err, sizeof err);
        CHECK(rc != 0, "unknown key refused");
        CHECK(strstr(err, "mission.json") && strstr(err, "2.5") && strstr(err, "\"thrust\""),
              "message names the file, the segment and the key");
        printf("bad program: %s\n", err);
    }
    {
        char bad[2048], out[2100];
        snprintf(bad, sizeof bad, "%s/notrim", work);
        make_case(a320, bad, "\"alpha_max_deg\": 15", "\"alpha_max_deg\": 0.5");
        snprintf(out, sizeof out, "%s/notrim-out", work);
        char *av[] = {"mission", bad, "--steps", "4", "--fmu-dir", (char *)fmu_dir, "--out", out, NULL};
        printf("expected failure follows:\n");
        fflush(stdout);
        rc = mst_cmd_mission(8, av);
        struct stat sb;
        CHECK(rc == 1, "aerocosim mission fails on a point that does not trim");
        CHECK(stat(out, &sb) != 0, "no output folder written");
        /* the same through the API: the error holds the point's own message */
        mst_case *cb2 = mst_case_load(bad, err, sizeof err);
        mst_system *s2 = cb2 ? mst_system_open(cb2, fmu_dir, &cb, err, sizeof err) : NULL;
        CHECK(s2 != NULL, err);
        if (s2 && mst_mission_program_load(mst_case_mission_file(cb2), &prog, err, sizeof err) == 0 &&
            mst_mission_coupled_prepare(s2, &prog, &mc, err, sizeof err) == 0) {
            mst_mission_settings set;
            mst_mission_settings_default(&set);
            set.n_steps = 4;
            rc = mst_mission_run(mc.mission, &set, mst_mission_coupled_aero, &mc, &res, err, sizeof err);
            CHECK(rc != 0, "run stops");
            CHECK(strstr(err, "aerodynamic analysis failed at t =") != NULL, "message names the mission point");
            CHECK(strstr(err, "alpha") != NULL, "message carries the point's reason (alpha beyond its range)");
            CHECK(res.n_rows == 0 && res.rows == NULL, "no result kept");
            printf("no-trim error: %.300s\n", err);
        }
        mst_system_close(&s2);
        mst_case_free(&cb2);
    }
    {
        char bad[2048], path[2100];
        snprintf(bad, sizeof bad, "%s/badstart", work);
        make_case(a320, bad, NULL, NULL);
        char *t = malloc(strlen(short_program) + 64);
        const char *k = strstr(short_program, "\"tow_kg\": 77000");
        sprintf(t, "%.*s\"fuel_kg\": -5, %s", (int)(k - short_program), short_program, k);
        put(bad, "mission.json", t);
        free(t);
        snprintf(path, sizeof path, "%s/mission.json", bad);
        rc = mst_mission_program_load(path, &prog, err, sizeof err);
        CHECK(rc != 0 && strstr(err, "mission.json") && strstr(err, "fuel_kg") && strstr(err, "-5"),
              "a negative start.fuel_kg is refused naming the file, the key and the value");
        printf("bad start: %s\n", err);
    }
    if (!quick) {
        /* aerocosim reserve: initial fuel = tow - payload - OEM of the initial design, minimum landing fuel =
         * its landing fuel on the program flown as `aerocosim mission` flies it; the rest of the file kept */
        char rdir[2048], path[2100];
        snprintf(rdir, sizeof rdir, "%s/reserve", work);
        make_case(a320, rdir, NULL, NULL);
        snprintf(path, sizeof path, "%s/mission.json", rdir);
        /* euler, 6 steps: the same flight is repeated below (a cheap one: the test is about the bookkeeping) */
        char *av[] = {"reserve", rdir, "--scheme", "euler", "--steps", "6", "--fmu-dir", (char *)fmu_dir, NULL};
        rc = mst_cmd_reserve(8, av);
        CHECK(rc == 0, "aerocosim reserve on the short program");
        char *after = test_read_file(path);
        const char *s0 = strstr(short_program, "\"start\""), *s1 = strstr(short_program, ",\n \"sample_points\"");
        CHECK(after && strncmp(after, short_program, (size_t)(s0 - short_program)) == 0 &&
                  strstr(after, s1) && strcmp(strstr(after, s1), s1) == 0,
              "reserve rewrites only the start object");
        free(after);
        mst_case *cr = mst_case_load(rdir, err, sizeof err);
        mst_system *sr = cr ? mst_system_open(cr, fmu_dir, &cb, err, sizeof err) : NULL;
        CHECK(sr != NULL, err);
        mst_mission_program rp;
        if (sr && mst_mission_program_load(path, &rp, err, sizeof err) == 0) {
            CHECK(rp.has_fuel0 && rp.has_min_landing_fuel, "fuel_kg and min_landing_fuel_kg stored");
            rc = mst_mission_coupled_fly(sr, &rp, MST_MISSION_EULER, 6, 0.0, 0, &cb, &mc, &res, err, sizeof err);
            CHECK(rc == 0, err);
            if (rc == 0) {
                CHECK_REL(rp.fuel0, rp.tow - rp.payload - mc.m_oem, 1e-12, 1.0, "fuel_kg = tow - payload - OEM");
                CHECK_REL(res.m_reserve, rp.min_landing_fuel, 1e-15, 1.0, "Mission's m_reserve from the case");
                /* the same flight (the reserve does not enter it) read back with %.17g: equal to round-off */
                CHECK_ABS(res.m_fuel0 - res.trip_fuel - res.m_reserve, 0.0, 1e-6,
                          "initial design's landing-fuel margin is zero");
                printf("reserve: fuel %.4f kg, min landing fuel %.4f kg, margin %.3e kg\n", rp.fuel0,
                       rp.min_landing_fuel, res.m_fuel0 - res.trip_fuel - res.m_reserve);
                mst_mission_result_free(&res);
            }
        } else
            CHECK(0, err);
        mst_system_close(&sr);
        mst_case_free(&cr);
    }
    return test_summary();
}
