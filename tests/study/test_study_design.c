/* test_study_design.c: the study's design analysis (`aerocosim study-design`, mst_study_design_run) on a
 * design whose fixed-profile mission cannot be flown (study.design.unflyable).
 *
 * The reduced case (study_test_case.h) is analysed twice with the initial design, load case LC01, Euler at
 * 8 steps: with the short program, and with the same program whose distance-ended cruise is 30,000 km, which
 * no A320 can fly on 14,900 kg of fuel. Asserted:
 *  - the flyable run: a trip fuel, mission_error empty;
 *  - the unflyable run is a result, not a failure (status 0, the folder written): mission_error names the
 *    mission's own reason (fuel exhausted), trip fuel, landing fuel, range and block time are NaN, the row is
 *    infeasible, profile.csv holds its header only;
 *  - what does not depend on the mission is the flyable run's: OWE and the largest criterion equal (the same
 *    analyses in the same order: 1e-9 kg, 1e-12), its location and the 2.5 g shape (1e-12);
 *  - the take-off mass = OWE + payload + the initial design's take-off fuel (1e-6 kg).
 * Usage: test_study_design <a320 case dir> <fmu dir> <work dir>
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "mst_study_design.h"
#include "study_test_case.h"

static int analyse(const char *case_dir, const char *fmu, const char *out, mst_study_design *d)
{
    char err[8192];
    char cmd[4300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", out);
    CHECK(system(cmd) == 0, cmd);
    int rc = mst_study_design_run(case_dir, fmu, NULL, "initial", "LC01", MST_MISSION_EULER, 8, 0, 0, out, err,
                                  sizeof err);
    if (rc != 0)
        printf("%s\n", err);
    CHECK(rc == 0, "study-design runs");
    return rc == 0 ? mst_study_design_read(out, d, err, sizeof err) : -1;
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        printf("usage: test_study_design <a320 case dir> <fmu dir> <work dir>\n");
        return 2;
    }
    const char *a320 = argv[1], *fmu = argv[2], *work = argv[3];
    char dir[2048], bad[2048], out[2300], path[2400];
    mkdir(work, 0777);
    snprintf(dir, sizeof dir, "%s/case", work);
    study_test_make_case(a320, dir, NULL, NULL, NULL);
    const char *from = "\"end\": {\"distance_km\": 500}";
    const char *cruise = strstr(study_test_program, from);
    CHECK(cruise != NULL, "the short program has a 500 km cruise");
    if (!cruise)
        return test_summary();
    char prog[8192];
    snprintf(prog, sizeof prog, "%.*s\"end\": {\"distance_km\": 30000}%s", (int)(cruise - study_test_program),
             study_test_program, cruise + strlen(from));
    snprintf(bad, sizeof bad, "%s/case_far", work);
    study_test_make_case(a320, bad, prog, NULL, NULL);

    mst_study_design ok, far;
    snprintf(out, sizeof out, "%s/flyable", work);
    CHECK(analyse(dir, fmu, out, &ok) == 0, "flyable design read back");
    snprintf(out, sizeof out, "%s/unflyable", work);
    CHECK(analyse(bad, fmu, out, &far) == 0, "unflyable design read back");

    printf("flyable:   OWE %.3f kg, trip fuel %.3f kg, take-off %.3f kg, largest criterion %.6g at %s\n", ok.owe,
           ok.trip_fuel, ok.takeoff, ok.max_criterion, ok.max_criterion_at);
    printf("unflyable: OWE %.3f kg, take-off %.3f kg, largest criterion %.6g at %s, mission: %s\n", far.owe,
           far.takeoff, far.max_criterion, far.max_criterion_at, far.mission_error);
    CHECK(ok.mission_error[0] == '\0' && isfinite(ok.trip_fuel) && ok.trip_fuel > 0.0, "flyable: flown");
    CHECK(strstr(far.mission_error, "fuel exhausted") != NULL, "unflyable: the mission's reason (fuel exhausted)");
    CHECK(isnan(far.trip_fuel) && isnan(far.landing_fuel) && isnan(far.range) && isnan(far.block_time),
          "unflyable: no mission numbers (NaN)");
    CHECK(far.feasible == 0, "unflyable: infeasible");
    CHECK_ABS(far.owe, ok.owe, 1e-9, "OWE independent of the mission");
    CHECK_ABS(far.max_criterion, ok.max_criterion, 1e-12, "largest criterion independent of the mission");
    CHECK(strcmp(far.max_criterion_at, ok.max_criterion_at) == 0, "same location of the largest criterion");
    double dmax = 0.0;
    for (int i = 0; i < PF_N_ST; ++i)
        dmax = fmax(dmax, fmax(fabs(far.uz[i] - ok.uz[i]), fabs(far.ry[i] - ok.ry[i])));
    CHECK_ABS(dmax, 0.0, 1e-12, "2.5 g shape independent of the mission");
    CHECK_ABS(far.takeoff, far.owe + 20000.0 + far.fuel0, 1e-6, "take-off = OWE + payload + take-off fuel");
    CHECK_ABS(far.fuel0, ok.fuel0, 1e-9, "the initial design's take-off fuel");
    snprintf(path, sizeof path, "%s/profile.csv", out);
    char *t = test_read_file(path);
    CHECK(t && strcmp(t, "distance_m,altitude_m,mach\n") == 0, "profile.csv: header only");
    free(t);
    return test_summary();
}
