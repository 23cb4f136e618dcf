/* test_study_design.c: the study's design analysis (`aerocosim study-design`, mst_study_design_run) on a
 * design whose fixed-profile mission cannot be flown (study.design.unflyable).
 *
 * The a320 case's reference program (mission.json, fixed take-off fuel 14,900 kg), load case LC01, Euler at
 * 16 steps, analysed twice: the initial design, and a design with every upper- and lower-skin thickness at its
 * maximum gauge (Structure's modelDescription.xml), many tonnes heavier, which runs out of fuel on that
 * program with that fuel. Asserted:
 *  - the initial design: flown (a trip fuel, mission_error empty);
 *  - the heavy design is a result, not a failure (status 0, the folder written): mission_error holds the
 *    coupled mission's message with the Mission unit's own cause (fuel exhausted); trip fuel, landing fuel,
 *    range and block time are NaN, the row is infeasible, profile.csv holds its header only;
 *  - both folders hold the design's thickness maps (thickness.svg);
 *  - its OWE is above the initial one, its take-off mass = OWE + payload + the initial design's take-off fuel
 *    (1e-6 kg), and that take-off fuel is the initial run's (1e-9 kg).
 * Usage: test_study_design <a320 case dir> <fmu dir> <Structure modelDescription.xml> <work dir>
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "mst_md.h"
#include "mst_study_design.h"
#include "test_util.h"

static int analyse(const char *case_dir, const char *fmu, const char *design, const char *out, mst_study_design *d)
{
    char err[8192];
    char cmd[4300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", out);
    CHECK(system(cmd) == 0, cmd);
    int rc = mst_study_design_run(case_dir, fmu, design, design ? "heavy" : "initial", "LC01", MST_MISSION_EULER, 16,
                                  0, 0, 0.0, out, NULL, NULL, err, sizeof err);
    if (rc != 0)
        printf("%s\n", err);
    CHECK(rc == 0, "study-design runs");
    return rc == 0 ? mst_study_design_read(out, d, err, sizeof err) : -1;
}

/* design.json with every skin thickness (description "... skin ...") of Structure at its maximum gauge */
static int write_heavy_design(const char *md_path, const char *path)
{
    char err[1024];
    mst_md *md = mst_md_parse(md_path, err, sizeof err);
    CHECK(md != NULL, err);
    FILE *f = md ? fopen(path, "w") : NULL;
    CHECK(f != NULL, path);
    int n = 0;
    if (f) {
        fprintf(f, "{\n \"aerocosim_design\": 1,\n \"structure\": {");
        for (size_t i = 0; i < md->n_vars; ++i) {
            const mst_var *v = &md->vars[i];
            if (strncmp(v->name, "x[", 2) != 0 || !v->description || !strstr(v->description, "skin") || !v->has_max)
                continue;
            fprintf(f, "%s\n  \"%s\": %.17g", n++ ? "," : "", v->name, v->max);
        }
        fprintf(f, "\n }\n}\n");
        fclose(f);
    }
    mst_md_free(&md);
    return n;
}

int main(int argc, char **argv)
{
    if (argc < 5) {
        printf("usage: test_study_design <a320 case dir> <fmu dir> <Structure modelDescription.xml> <work dir>\n");
        return 2;
    }
    const char *a320 = argv[1], *fmu = argv[2], *xml = argv[3], *work = argv[4];
    char design[2048], out[2300], path[2400];
    mkdir(work, 0777);
    snprintf(design, sizeof design, "%s/heavy.json", work);
    const int n_skin = write_heavy_design(xml, design);
    printf("heavy design: %d skin thicknesses at their maximum gauge\n", n_skin);
    CHECK(n_skin > 50, "the skins of Structure's description found");

    mst_study_design ok, far;
    snprintf(out, sizeof out, "%s/initial", work);
    CHECK(analyse(a320, fmu, NULL, out, &ok) == 0, "initial design read back");
    snprintf(out, sizeof out, "%s/heavy", work);
    CHECK(analyse(a320, fmu, design, out, &far) == 0, "heavy design read back");

    printf("initial: OWE %.3f kg, trip fuel %.3f kg, take-off %.3f kg, landing fuel %.3f kg\n", ok.owe, ok.trip_fuel,
           ok.takeoff, ok.landing_fuel);
    printf("heavy:   OWE %.3f kg, take-off %.3f kg, largest criterion %.6g at %s, mission: %s\n", far.owe, far.takeoff,
           far.max_criterion, far.max_criterion_at, far.mission_error);
    CHECK(ok.mission_error[0] == '\0' && isfinite(ok.trip_fuel) && ok.trip_fuel > 0.0, "initial: flown");
    CHECK(strncmp(far.mission_error, "mission", 7) == 0 && strstr(far.mission_error, "fuel exhausted"),
          "heavy: the coupled mission's message, with the unit's own cause (fuel exhausted)");
    CHECK(isnan(far.trip_fuel) && isnan(far.landing_fuel) && isnan(far.range) && isnan(far.block_time),
          "heavy: no mission numbers (NaN)");
    CHECK(far.feasible == 0, "heavy: infeasible");
    CHECK(far.owe > ok.owe + 1000.0, "heavy: OWE above the initial one");
    CHECK(isfinite(far.max_criterion) && far.max_criterion_at[0], "heavy: its criteria evaluated");
    CHECK_ABS(far.fuel0, ok.fuel0, 1e-9, "the initial design's take-off fuel");
    CHECK_ABS(far.takeoff, far.owe + 20000.0 + far.fuel0, 1e-6, "take-off = OWE + payload + take-off fuel");
    for (int k = 0; k < 2; ++k) {
        snprintf(path, sizeof path, "%s/%s/thickness.svg", work, k ? "heavy" : "initial");
        char *svg = test_read_file(path);
        CHECK(svg && strstr(svg, "<svg") && strstr(svg, "upper skin thickness"), "the design's thickness maps");
        free(svg);
    }
    snprintf(path, sizeof path, "%s/profile.csv", out);
    char *t = test_read_file(path);
    CHECK(t && strcmp(t, "distance_m,altitude_m,mach\n") == 0, "profile.csv: header only");
    free(t);
    return test_summary();
}
