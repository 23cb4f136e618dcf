/* test_payload.c: `aerocosim payload-range` on the reduced case (study_test_case.h), end to end (study.payload).
 *  - corner constraints, from payload_range.csv (printed to 1e-6 kg: the tolerances below are that
 *    rounding): max_payload carries the maximum payload at MTOW; max_fuel has full tanks at MTOW; ferry has
 *    full tanks, no payload and a take-off mass <= MTOW; every corner's fuel is take-off - payload - OEM
 *    (mass balance, 1e-5 kg), trip + landing fuel = take-off fuel (1e-5 kg), and the landing fuel equals the
 *    reserve within the root find's tolerance (0.05 kg) plus the rounding;
 *  - range falls with payload along the MTOW line: range(max_payload) < range(max_fuel), and the ferry
 *    (lighter, same fuel) flies further than max_fuel;
 *  - the max_fuel corner re-flown by the plain `aerocosim mission` (its payload, take-off mass and second
 *    cruise written into mission.json) reproduces the range to 1e-7 relative (the same flight up to the
 *    CSV's 1e-9 km rounding of the cruise length) and lands with the reserve (0.06 kg);
 *  - error paths: a reserve no corner can reach (14,500 kg: even a 1 km second cruise lands below it) fails
 *    naming the corner and leaves no output folder; a design file with an unknown variable or a non-number
 *    fails naming the file and the member (mst_design.h); a design that scales one skin thickness changes the OEM the
 *    envelope uses by twice the half-wing mass change (mass balance of A320.md, 1e-9 relative).
 * Usage: test_payload <a320 case dir> <fmu dir> <work dir>
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "mst_commands.h"
#include "mst_design.h"
#include "mst_payload.h"
#include "mst_study_commands.h"
#include "mst_study_opts.h"
#include "study_test_case.h"

typedef struct corner_row {
    char name[32];
    double payload, fuel, tow, cruise2_km, range_km, trip, landing, block;
    int flights;
} corner_row;

/* payload_range.csv: header comment values and the three corner rows (after zero_range). */
static int read_csv(const char *path, double *oem, double *mtow, double *tanks, double *pmax, double *reserve,
                    corner_row c[3])
{
    char *t = test_read_file(path);
    if (!t)
        return -1;
    int ok = sscanf(t, "# OEM %lf kg, MTOW %lf kg, tanks %lf kg, maximum payload %lf kg, reserve %lf kg", oem, mtow,
                    tanks, pmax, reserve) == 5;
    char *line = strstr(t, "\nmax_payload,");
    for (int i = 0; i < 3 && ok && line; ++i) {
        ++line;
        char *comma = strchr(line, ',');
        size_t n = (size_t)(comma - line);
        snprintf(c[i].name, sizeof c[i].name, "%.*s", (int)n, line);
        ok = sscanf(comma + 1, "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%d", &c[i].payload, &c[i].fuel, &c[i].tow,
                    &c[i].cruise2_km, &c[i].range_km, &c[i].trip, &c[i].landing, &c[i].block, &c[i].flights) == 9;
        line = strchr(line, '\n');
    }
    free(t);
    return ok && line ? 0 : -1;
}

static int run(int (*cmd)(int, char **), int n, const char **av)
{
    return cmd(n, (char **)av);
}

/* last row's distance (m) and fuel (kg) of a mission history.csv */
static int last_row(const char *path, double *dist, double *fuel)
{
    char *t = test_read_file(path);
    if (!t)
        return -1;
    size_t l = strlen(t);
    while (l > 0 && t[l - 1] == '\n')
        t[--l] = '\0';
    char *p = strrchr(t, '\n');
    double time, alt, mach, tas, mass;
    int ok = p && sscanf(p + 1, "%lf,%lf,%lf,%lf,%lf,%lf,%lf", &time, dist, &alt, &mach, &tas, &mass, fuel) == 7;
    free(t);
    return ok ? 0 : -1;
}

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        printf("usage: test_payload <a320 case dir> <fmu dir> <work dir>\n");
        return 2;
    }
    const char *a320 = argv[1], *fmu = argv[2], *work = argv[3];
    char dir[2048], out[2048], path[2300], err[8192];
    mkdir(work, 0777);
    { /* leftovers of an earlier run (result folders this test writes or expects absent) */
        char cmd[2300];
        snprintf(cmd, sizeof cmd, "rm -rf '%s/pr' '%s/refly_out' '%s/bad_out'", work, work, work);
        CHECK(system(cmd) == 0, cmd);
    }
    snprintf(dir, sizeof dir, "%s/case", work);
    study_test_make_case(a320, dir, NULL, NULL, NULL);
    snprintf(out, sizeof out, "%s/pr", work);

    const char *av[] = {"payload-range", dir, "--fmu-dir", fmu, "--scheme", "euler", "--steps", "12", "--out", out};
    CHECK(run(mst_cmd_payload_range, 10, av) == 0, "payload-range runs");
    double oem = 0, mtow = 0, tanks = 0, pmax = 0, reserve = 0;
    corner_row c[3];
    memset(c, 0, sizeof c);
    snprintf(path, sizeof path, "%s/payload_range.csv", out);
    CHECK(read_csv(path, &oem, &mtow, &tanks, &pmax, &reserve, c) == 0, "payload_range.csv parsed");
    snprintf(path, sizeof path, "%s/payload_range.svg", out);
    CHECK(exists(path), "payload_range.svg written");
    CHECK_REL(oem, 42100.0, 1e-9, 1.0, "OEM of the initial design (A320.md)");
    CHECK_REL(mtow, 77000.0, 1e-12, 1.0, "MTOW of the case");
    CHECK_REL(tanks, 18678.0, 1e-12, 1.0, "tank capacity 2 x 5,980 + 6,718 kg (A320.md)");
    const double rtol = 0.05 + 2e-6; /* root-find tolerance + CSV rounding */
    for (int i = 0; i < 3; ++i) {
        printf("%-12s payload %.1f fuel %.1f tow %.1f cruise2 %.3f km range %.3f km landing %.4f (%d flights)\n",
               c[i].name, c[i].payload, c[i].fuel, c[i].tow, c[i].cruise2_km, c[i].range_km, c[i].landing,
               c[i].flights);
        CHECK_ABS(c[i].fuel, c[i].tow - c[i].payload - oem, 1e-5, "fuel = take-off - payload - OEM");
        CHECK_ABS(c[i].trip + c[i].landing, c[i].fuel, 1e-5, "trip + landing fuel = take-off fuel");
        CHECK_ABS(c[i].landing, reserve, rtol, "lands with the reserve");
        CHECK(c[i].fuel <= tanks + 1e-6 && c[i].tow <= mtow + 1e-6, "within the tanks and MTOW");
    }
    CHECK(!strcmp(c[0].name, "max_payload") && !strcmp(c[1].name, "max_fuel") && !strcmp(c[2].name, "ferry"),
          "corner order");
    CHECK_ABS(c[0].payload, pmax, 1e-6, "max_payload: maximum payload");
    CHECK_ABS(c[0].tow, mtow, 1e-6, "max_payload: at MTOW");
    CHECK_ABS(c[1].fuel, tanks, 1e-6, "max_fuel: full tanks");
    CHECK_ABS(c[1].tow, mtow, 1e-6, "max_fuel: at MTOW");
    CHECK_ABS(c[2].fuel, tanks, 1e-6, "ferry: full tanks");
    CHECK_ABS(c[2].payload, 0.0, 1e-6, "ferry: no payload");
    CHECK(c[0].range_km < c[1].range_km, "range falls with payload along the MTOW line");
    CHECK(c[1].range_km < c[2].range_km, "ferry flies further than max_fuel");

    /* the max_fuel corner re-flown by the mission command */
    char prog[4096], rdir[2048], rout[2048];
    const char *cr = strstr(study_test_program, "\"distance_km\": 500");
    const char *st = strstr(study_test_program, "\"start\"");
    const char *sp = strstr(study_test_program, "\"sample_points\"");
    snprintf(prog, sizeof prog, "%.*s\"distance_km\": %.9f%.*s\"start\": {\"payload_kg\": %.6f, \"tow_kg\": %.6f},\n %s",
             (int)(cr - study_test_program), study_test_program, c[1].cruise2_km,
             (int)(st - cr - strlen("\"distance_km\": 500")), cr + strlen("\"distance_km\": 500"), c[1].payload,
             c[1].tow, sp);
    snprintf(rdir, sizeof rdir, "%s/refly", work);
    study_test_make_case(a320, rdir, prog, NULL, NULL);
    snprintf(rout, sizeof rout, "%s/refly_out", work);
    const char *am[] = {"mission", rdir, "--fmu-dir", fmu, "--scheme", "euler", "--steps", "12", "--out", rout};
    CHECK(run(mst_cmd_mission, 10, am) == 0, "mission re-flies the max_fuel corner");
    double dist = 0, fuel = 0;
    snprintf(path, sizeof path, "%s/history.csv", rout);
    CHECK(last_row(path, &dist, &fuel) == 0, "history.csv read");
    CHECK_REL(dist / 1000.0, c[1].range_km, 1e-7, 1.0, "re-flown corner: same range");
    CHECK_ABS(fuel, reserve, 0.06, "re-flown corner: lands with the reserve");

    /* unreachable reserve: no folder */
    char bdir[2048], bout[2048];
    snprintf(bdir, sizeof bdir, "%s/bad_reserve", work);
    study_test_make_case(a320, bdir, NULL, "\"parameters\": {",
                         "\"parameters\": {\n    \"mission\": {\"m_reserve\": {\"value\": 14500, \"source\": \"test\"}},");
    snprintf(bout, sizeof bout, "%s/bad_out", work);
    const char *ab[] = {"payload-range", bdir, "--fmu-dir", fmu, "--scheme", "euler", "--steps", "12", "--out", bout};
    CHECK(run(mst_cmd_payload_range, 10, ab) == 1, "an unreachable reserve fails");
    CHECK(!exists(bout), "and writes nothing");

    /* design files */
    mst_study_opts o;
    const char *ao[] = {"payload-range", dir, "--fmu-dir", fmu};
    CHECK(mst_study_opts_parse_any(4, (char **)ao, &o, mst_cmd_payload_range_help, 0) == 0, "options");
    mst_case *cs = NULL;
    mst_system *s = NULL;
    mst_mission_program p;
    CHECK(mst_study_open(&o, &cs, &s, &p, err, sizeof err) == 0, err);
    if (s) {
        mst_fmu *str = mst_system_unit(s, "structure");
        double x0 = 0, m0 = 0, m1 = 0;
        CHECK(mst_fmu_get_by_name(str, "x[0]", &x0) <= 1 && mst_fmu_get_by_name(str, "mass", &m0) <= 1, "read x[0]");
        char dfile[2100];
        snprintf(dfile, sizeof dfile, "%s/bad_design.json", work);
        study_test_put(work, "bad_design.json", "{\"aerocosim_design\": 1, \"structure\": {\"no_such_var\": 1}}");
        CHECK(mst_design_apply_file(s, dfile, err, sizeof err) != 0 && strstr(err, "bad_design.json") &&
                  strstr(err, "structure.no_such_var"),
              "an unknown design variable is named");
        study_test_put(work, "bad_design.json", "{\"aerocosim_design\": 1, \"structure\": {\"x[1]\": \"thick\"}}");
        CHECK(mst_design_apply_file(s, dfile, err, sizeof err) != 0 && strstr(err, "structure.x[1]"),
              "a non-number is named");
        char text[256];
        snprintf(text, sizeof text, "{\"aerocosim_design\": 1, \"structure\": {\"x[0]\": %.17g}}", 1.2 * x0);
        study_test_put(work, "design.json", text);
        snprintf(dfile, sizeof dfile, "%s/design.json", work);
        CHECK(mst_design_apply_file(s, dfile, err, sizeof err) == 0, err);
        CHECK(mst_fmu_get_by_name(str, "mass", &m1) <= 1 && m1 > m0, "a thicker skin weighs more");
        mst_payload_settings set;
        mst_payload_settings_default(&set);
        set.max_flights = 0; /* only the set-up: OEM and the corners' masses */
        mst_payload_result r;
        CHECK(mst_payload_range(s, &p, &set, &r, err, sizeof err) != 0, "no flights allowed: fails");
        /* the envelope's OEM for the design, from the reference set-up that preceded the flights */
        CHECK(strstr(err, "after 0 flights") != NULL, err);
        CHECK_REL(r.m_oem, oem + 2.0 * (m1 - m0), 1e-9, 1.0, "design OEM = initial + 2 x half-wing change");
    }
    mst_system_close(&s);
    mst_case_free(&cs);
    return test_summary();
}
