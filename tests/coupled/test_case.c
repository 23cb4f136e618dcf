/* test_case.c: case-file validation (coupled.case): the a320 case loads with the data of SPEC.md, and each
 * kind of broken case (written by this test into a work directory from the a320 files with one edit) ends
 * with an error naming the file, the entry and the value.
 * Usage: test_case <a320 case dir> <fmu dir> <work dir>
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "mst_case.h"
#include "mst_system.h"
#include "test_util.h"

/* text with the first occurrence of `from` replaced by `to` (malloc'd), or NULL if absent */
static char *replace(const char *text, const char *from, const char *to)
{
    const char *p = strstr(text, from);
    if (!p) return NULL;
    size_t n = strlen(text) - strlen(from) + strlen(to) + 1;
    char *out = malloc(n);
    snprintf(out, n, "%.*s%s%s", (int)(p - text), text, to, p + strlen(from));
    return out;
}

static void write_file(const char *dir, const char *name, const char *text)
{
    char path[2048]; /* dir (< 1024) + name */
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "wb");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

static const char *g_case_dir, *g_fmu_dir, *g_work;
static char *g_case_json, *g_lc_json, *g_mission_json;

/* Writes the a320 case with one replacement in case.json or load_cases.json into work/name and loads it
 * (NULL with err on failure, or when the replacement's text is absent). */
static mst_case *load_edited(const char *name, int in_lc, const char *from, const char *to, char *err, size_t err_len)
{
    char dir[1024];
    snprintf(dir, sizeof dir, "%s/%s", g_work, name);
    mkdir(dir, 0755);
    char *cj = in_lc ? strdup(g_case_json) : replace(g_case_json, from, to);
    char *lj = in_lc ? replace(g_lc_json, from, to) : strdup(g_lc_json);
    CHECK(cj && lj, name);
    mst_case *c = NULL;
    if (cj && lj) {
        write_file(dir, "case.json", cj);
        write_file(dir, "load_cases.json", lj);
        write_file(dir, "mission.json", g_mission_json);
        c = mst_case_load(dir, err, err_len);
    }
    free(cj);
    free(lj);
    return c;
}

/* Writes a broken case (one replacement in case.json or load_cases.json), loads it (and opens the system
 * when `open` is set) and checks that it fails with an error containing every string of `want`. */
static void expect_error(const char *name, int in_lc, const char *from, const char *to, int open, const char *const *want)
{
    char err[2048] = "";
    mst_case *c = load_edited(name, in_lc, from, to, err, sizeof err);
    mst_system *s = NULL;
    if (c && open) {
        mst_callbacks cb = {NULL, NULL, 0};
        s = mst_system_open(c, g_fmu_dir, &cb, err, sizeof err);
    }
    const int failed = open ? (c != NULL && s == NULL) : (c == NULL);
    printf("%s: %s\n", name, err);
    CHECK(failed, name);
    for (const char *const *w = want; *w; ++w) {
        const int has = strstr(err, *w) != NULL;
        if (!has) printf("  missing \"%s\"\n", *w);
        CHECK(has, name);
    }
    mst_system_close(&s);
    mst_case_free(&c);
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr, "usage: %s <case dir> <fmu dir> <work dir>\n", argv[0]);
        return 2;
    }
    g_case_dir = argv[1];
    g_fmu_dir = argv[2];
    g_work = argv[3];
    char path[1024];
    snprintf(path, sizeof path, "%s/case.json", g_case_dir);
    g_case_json = test_read_file(path);
    snprintf(path, sizeof path, "%s/load_cases.json", g_case_dir);
    g_lc_json = test_read_file(path);
    snprintf(path, sizeof path, "%s/mission.json", g_case_dir);
    g_mission_json = test_read_file(path);
    CHECK(g_case_json && g_lc_json && g_mission_json, "a320 case files readable");
    if (!g_case_json || !g_lc_json || !g_mission_json) return test_summary();

    /* the a320 case itself: SPEC.md Table 3 */
    char err[2048];
    mst_case *c = mst_case_load(g_case_dir, err, sizeof err);
    CHECK(c != NULL, err);
    if (c) {
        CHECK(mst_case_n_load_cases(c) == 10, "ten load cases");
        const mst_load_case *l1 = mst_case_load_case(c, 0), *l9 = mst_case_load_case(c, 8);
        /* FL127 = 12,700 ft x 0.3048 m/ft exactly; MTOW remainder 77,000 - 42,100 - 20,000 = 14,900 kg (A320.md) */
        CHECK_REL(l1->altitude, 3870.96, 1e-12, 1.0, "LC01 altitude from FL127");
        CHECK_REL(l1->fuel, 14900.0, 1e-12, 1.0, "LC01 fuel = MTOW - OWE - payload");
        CHECK_REL(l9->nz, 3.146, 1e-12, 1.0, "LC09 gust as its load factor 1 + 2.146");
        CHECK(l9->fuel == 0.0 && l9->payload == 20000.0, "LC09 zero fuel, max payload");
        CHECK(mst_case_n_connections(c) >= 7, "connections parsed");
        CHECK(mst_case_mission_file(c) != NULL, "mission file named");
        mst_case_free(&c);
        CHECK(c == NULL, "free sets NULL");
    }

    /* settings.point_solver selects the solver: "newton" (the default) sets it, "gauss-seidel" clears it */
    static const char *const solver_name[2] = {"gauss-seidel", "newton"};
    for (int nw = 0; nw < 2; ++nw) {
        char to[96], name[64];
        snprintf(to, sizeof to, "\"jacobian\": \"coupled\", \"point_solver\": \"%s\"", solver_name[nw]);
        snprintf(name, sizeof name, "point_solver_%s", solver_name[nw]);
        mst_case *cs = load_edited(name, 0, "\"jacobian\": \"coupled\"", to, err, sizeof err);
        CHECK(cs != NULL, err);
        if (cs) CHECK(mst_case_get_settings(cs)->point_newton == nw, name);
        mst_case_free(&cs);
    }
    c = mst_case_load(g_case_dir, err, sizeof err);
    CHECK(c && mst_case_get_settings(c)->point_newton == 1, "point_solver default: Newton");
    mst_case_free(&c);
    expect_error("point_solver_bad", 0, "\"jacobian\": \"coupled\"", "\"jacobian\": \"coupled\", \"point_solver\": \"jacobi\"",
                 0, (const char *const[]){"case.json", "settings.point_solver", "jacobi", NULL});

    expect_error("unknown_key", 0, "\"fmus\": {", "\"fmuz\": 1, \"fmus\": {", 0,
                 (const char *const[]){"case.json", "unknown key \"fmuz\"", NULL});
    expect_error("unknown_setting", 0, "\"fsi_tol\": 1e-10", "\"fsi_tolerance\": 1e-10", 0,
                 (const char *const[]){"case.json", "settings", "fsi_tolerance", NULL});
    expect_error("missing_role", 0, "\"trim\": \"Trim.fmu\",", "", 0,
                 (const char *const[]){"case.json", "missing FMU for role \"trim\"", NULL});
    expect_error("missing_fmu", 0, "\"Aerodynamics.fmu\"", "\"NoSuchAero.fmu\"", 1,
                 (const char *const[]){"case.json", "fmus.aero", "NoSuchAero.fmu", "not found", NULL});
    expect_error("no_variable", 0, "aero.lift -> trim.lift", "aero.lift -> trim.lifft", 1,
                 (const char *const[]){"case.json", "aero.lift -> trim.lifft", "no variable \"lifft\"", NULL});
    expect_error("wrong_causality", 0, "aero.lift -> trim.lift", "trim.lift -> aero.alpha", 1,
                 (const char *const[]){"case.json", "trim.lift", "causality input, must be output", NULL});
    expect_error("wildcard_no_match", 0, "structure.disp[*] -> aero.disp[*]", "structure.disq[*] -> aero.disp[*]", 1,
                 (const char *const[]){"case.json", "disq[*]", NULL});
    /* Trim.xml declares tilt in [-0.5, 0.5] rad */
    expect_error("out_of_range", 0, "\"g\":", "\"tilt\": {\"value\": 0.75, \"source\": \"test\"}, \"g\":", 1,
                 (const char *const[]){"case.json", "parameters.trim.tilt", "value 0.75", "above the declared max 0.5",
                                       NULL});
    expect_error("param_not_parameter", 0, "\"g\":", "\"lift\": {\"value\": 1, \"source\": \"test\"}, \"g\":", 1,
                 (const char *const[]){"parameters.trim.lift", "causality input", NULL});
    expect_error("param_no_source", 0, "\"value\": 9.80665, \"source\": \"standard gravity (ISO 80000-3)\"",
                 "\"value\": 9.80665", 0, (const char *const[]){"parameters.trim.g", "missing \"source\"", NULL});
    expect_error("lc_mach_range", 1, "\"mach\": 0.902", "\"mach\": 1.902", 0,
                 (const char *const[]){"load_cases.json", "LC01", "value 1.902", NULL});
    expect_error("lc_unknown_key", 1, "\"id\": \"LC03\",", "\"id\": \"LC03\", \"nx\": 1,", 0,
                 (const char *const[]){"load_cases.json", "load_cases[2]", "unknown key \"nx\"", NULL});
    expect_error("lc_mass_config", 1, "\"mass\": \"mtow\"", "\"mass\": \"mlw\"", 0,
                 (const char *const[]){"load_cases.json", "LC01", "\"mlw\"", NULL});
    free(g_case_json);
    free(g_lc_json);
    free(g_mission_json);
    return test_summary();
}
