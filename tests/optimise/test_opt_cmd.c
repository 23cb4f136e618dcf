/* test_opt_cmd.c: `aerocosim optimise` on the a320 case (reduced: one load case, a few iterations) and
 * design.json, checked against independent computations.
 *
 * Usage: test_opt_cmd <a320 case dir> <fmu dir> <work dir> design|owe|converge|drag2|fuel|range|resume|sigint
 *   design  a design written by mst_design_write and applied by --design reads back bit for bit (17-digit
 *           numbers); an out-of-range value, an unknown variable and a wrong version are refused with a
 *           message naming the file, the field and the value.
 *   owe     --objective owe --load-cases LC02 --max-iter 4 (a reduced run: convergence to Ipopt's tolerance
 *           takes ~100 iterations and is measured by bench_optimise, not here): history.csv has rows 0..4,
 *           the OWE of the last iterate is below the initial 42,100 kg, and `aerocosim loads --design` on the
 *           written design.json (an independent run of the analysis) finds the largest LC02 criterion equal
 *           to the history's last max violation (when positive; relative 1e-5: FSI and trim converge to
 *           1e-9, criteria.csv prints 6 digits) or <= 1e-6 (when 0).
 *   converge --objective owe --load-cases LC02 --tol 1e-3 (one load case: ten take ~10x the CPU per
 *           iteration; with 20 L-BFGS pairs it took 173 iterations, with the default 100 it takes 94, 18 s
 *           on an idle machine; Ipopt's compl_inf_tol, 1e-4 in the unscaled objective's kg, binds rather
 *           than tol): status converged (summary.txt),
 *           OWE more than 1,000 kg below the initial 42,100 kg, the history's max violation at the optimum
 *           <= 1e-6, and an independent
 *           `aerocosim loads --design` on the written design finds every LC02 criterion <= 1e-5 (criteria.csv
 *           prints 6 digits) and its point inside the rotation validity (the loads run refuses it otherwise).
 *           Before the rotation validity row and bound_relax_factor 0, this run ended with Ipopt status -13.
 *   drag2   --objective drag2 --load-cases LC02 --max-iter 2: the sample states were saved (samples.json in
 *           the work folder, kept after the iteration limit) and the objective psi_D = sum D_i dt_i of the
 *           last iterate is below the start's (history rows 0 and 2).
 *   fuel    --objective fuel --load-cases LC02 --mission-steps 16 --max-iter 2 (Euler, reduced grid): the
 *           history's trip-fuel column is filled in every row and the last trip fuel is below the start's;
 *           `aerocosim mission --design design.json --scheme euler --steps 16` (an independent run of the
 *           mission) reproduces the history's final trip fuel within 1e-4 relative (1.3 kg): the mission
 *           command fixes its step from the flown design's estimated time, the optimiser from the initial
 *           design's (a fixed grid, for exact derivatives), so the grids differ by the relative change of
 *           T_est and the results by Euler's O(h) error times it (measured 0.085 kg after 2 iterations).
 *   range   --objective range, the same reduced run: the range (minus the objective) of the last iterate is
 *           above the start's; the cruise length (design.json's other_variables) is written into a copy of
 *           the case's mission.json and `aerocosim mission --design` on it reproduces the final range within
 *           0.5 % relative: the grids differ as for fuel, more here as the longer cruise changes T_est by ~1 %,
 *           and at 16 Euler steps (steps of ~1,200 s, longer than every climb segment) the climb and descent
 *           distances move with the grid (measured 8.2 km = 0.19 % after 2 iterations; a coarse check).
 *   resume  --max-iter 2 (results written, work folder kept), then --resume --max-iter 4: history rows 0..2
 *           equal the first run's byte for byte and the rows continue 3, 4 (no iteration repeated).
 *   sigint  a child runs the command; once its checkpoint exists the parent sends SIGINT: exit code 130,
 *           no result folder and no temporary sibling, the checkpoint readable; --resume then finishes.
 */
#include <cjson/cJSON.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "mst_case.h"
#include "mst_cleanup.h"
#include "mst_commands.h"
#include "mst_design.h"
#include "mst_system.h"
#include "opt_checkpoint.h"
#include "opt_commands.h"
#include "opt_test_csv.h"
#include "test_util.h"

/* converge: Ipopt's tol for the CI-sized run and its iteration cap (the reason: the test's header) */
#define CONVERGE_TOL "1e-3"
#define CONVERGE_MAX_ITER "300" /* a cap above the 173 iterations measured: a slower path fails, not hangs */

static const char *g_case, *g_fmu, *g_work;

static const char *g_objective = "owe";
static const char *g_more[2]; /* an option and its value added to every run (fuel: --mission-steps 16) */

static int run_optimise(const char *out, const char *extra1, const char *extra2, const char *extra3)
{
    const char *argv[20] = {"optimise", g_case, "--objective", g_objective, "--load-cases", "LC02", "--fmu-dir", g_fmu,
                            "--out", out};
    int n = 10;
    if (extra1) argv[n++] = extra1;
    if (extra2) argv[n++] = extra2;
    if (extra3) argv[n++] = extra3;
    if (g_more[0]) argv[n++] = g_more[0], argv[n++] = g_more[1];
    argv[n] = NULL;
    fflush(stdout);
    return opt_cmd_optimise(n, (char **)argv);
}

static int exists(const char *p)
{
    struct stat sb;
    return stat(p, &sb) == 0;
}

static void test_design(void)
{
    char err[4096];
    mst_case *c = mst_case_load(g_case, err, sizeof err);
    CHECK(c != NULL, "case loads");
    if (!c) return;
    mst_callbacks cb = {NULL, NULL, 0};
    mst_system *s = mst_system_open(c, g_fmu, &cb, err, sizeof err);
    CHECK(s != NULL, "system opens");
    if (!s) {
        mst_case_free(&c);
        return;
    }
    mst_fmu *st = mst_system_unit(s, MST_ROLE_STRUCTURE);
    enum { N = 266 };
    double x[N], back[N];
    char names[N][16];
    const char *np[N];
    unsigned vr[N];
    unsigned long long seed = 12345;
    for (int k = 0; k < N; ++k) {
        snprintf(names[k], sizeof names[k], "x[%d]", k);
        np[k] = names[k];
        mst_system_vr(s, MST_ROLE_STRUCTURE, names[k], &vr[k]);
        /* inside the gauges of the Structure README (1..40 mm, 20..3000 mm^2), 17 significant digits */
        const double lo = k < 152 ? 1e-3 : 2e-5, hi = k < 152 ? 4e-2 : 3e-3;
        x[k] = lo + (hi - lo) * (0.5 + 0.4 * test_rand(&seed));
    }
    char path[1024];
    snprintf(path, sizeof path, "%s/design_rt.json", g_work);
    CHECK(mst_design_write(path, np, x, N, NULL, err, sizeof err) == 0, "design written");
    CHECK(mst_design_apply_file(s, path, err, sizeof err) == 0, "design applied");
    mst_fmu_get_real(st, vr, N, back);
    int same = 1;
    for (int k = 0; k < N; ++k) same &= memcmp(&x[k], &back[k], sizeof x[k]) == 0;
    CHECK(same, "design round trip bit for bit");
    FILE *f = fopen(path, "w");
    if (f) {
        fputs("{\"aerocosim_design\": 1, \"structure\": {\"x[3]\": 0.5}}", f);
        fclose(f);
    }
    CHECK(mst_design_apply_file(s, path, err, sizeof err) != 0 && strstr(err, path) && strstr(err, "structure.x[3]") &&
              strstr(err, "0.5"),
          "out-of-range thickness refused naming file, field and value");
    printf("message: %s\n", err);
    f = fopen(path, "w");
    if (f) {
        fputs("{\"aerocosim_design\": 1, \"structure\": {\"thickness\": 0.005}}", f);
        fclose(f);
    }
    CHECK(mst_design_apply_file(s, path, err, sizeof err) != 0 && strstr(err, "structure.thickness"),
          "unknown variable refused");
    f = fopen(path, "w");
    if (f) {
        fputs("{\"aerocosim_design\": 2, \"structure\": {}}", f);
        fclose(f);
    }
    CHECK(mst_design_apply_file(s, path, err, sizeof err) != 0 && strstr(err, "aerocosim_design"),
          "wrong format version refused");
    mst_system_close(&s);
    mst_case_free(&c);
}

/* reads the owe_kg and infeasibility columns of the last history row and the row count */
static int history_last(const char *dir, double *owe, double *viol, int *rows)
{
    static char r[1000][512];
    char p[1200];
    snprintf(p, sizeof p, "%s/history.csv", dir);
    *rows = opt_test_csv_rows(p, r, 1000);
    if (*rows < 1) return -1;
    /* iteration,restoration,objective,infeasibility,ipopt_inf_pr,optimality,mu,owe_kg,... */
    const char *q = r[*rows - 1];
    for (int k = 0; k < 7 && q; ++k) {
        if (k == 3) *viol = atof(q);
        q = strchr(q, ',');
        if (q) ++q;
    }
    return q ? (*owe = atof(q), 0) : -1;
}

/* A copy of the case in dir whose load_cases.json keeps only load case id (the optimised design is sized
 * for it alone: the other cases may leave the model's validity). 0 or -1. */
static int copy_case_one_lc(const char *dir, const char *id)
{
    static const char *const files[] = {"case.json", "jig.json", "mission.json", "load_cases.json"};
    mkdir(dir, 0755);
    for (int i = 0; i < 4; ++i) {
        char src[1200], dst[1200];
        snprintf(src, sizeof src, "%s/%s", g_case, files[i]);
        snprintf(dst, sizeof dst, "%s/%s", dir, files[i]);
        char *t = test_read_file(src);
        if (!t) return -1;
        if (i == 3) {
            cJSON *root = cJSON_Parse(t);
            cJSON *lcs = root ? cJSON_GetObjectItemCaseSensitive(root, "load_cases") : NULL;
            for (int k = cJSON_GetArraySize(lcs) - 1; k >= 0; --k) {
                const cJSON *idj = cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(lcs, k), "id");
                if (!cJSON_IsString(idj) || strcmp(idj->valuestring, id)) cJSON_DeleteItemFromArray(lcs, k);
            }
            free(t);
            t = root && cJSON_GetArraySize(lcs) == 1 ? cJSON_Print(root) : NULL;
            cJSON_Delete(root);
            if (!t) return -1;
        }
        FILE *f = fopen(dst, "w");
        const int bad = !f || fputs(t, f) < 0;
        if (f) fclose(f);
        free(t);
        if (bad) return -1;
    }
    return 0;
}

/* The largest LC02 criterion of the design in dir (dir/design.json) by an independent `aerocosim loads
 * --design` on a copy of the case with LC02 only; NAN if that run failed (a failed check says so). */
static double loads_worst_lc02(const char *dir, const char *tag)
{
    char loads_out[1100], design[1100], crit[1200], lc_case[1100];
    snprintf(loads_out, sizeof loads_out, "%s/%s_loads", g_work, tag);
    snprintf(design, sizeof design, "%s/design.json", dir);
    snprintf(lc_case, sizeof lc_case, "%s/case_LC02", g_work);
    CHECK(copy_case_one_lc(lc_case, "LC02") == 0, "a copy of the case with LC02 only");
    const char *argv[] = {"loads", lc_case, "--fmu-dir", g_fmu, "--out", loads_out, "--design", design, NULL};
    fflush(stdout);
    const int ok = mst_cmd_loads(8, (char **)argv) == 0;
    CHECK(ok, "loads --design runs on the optimised design");
    snprintf(crit, sizeof crit, "%s/criteria.csv", loads_out);
    static char r[400][512];
    const int n = opt_test_csv_rows(crit, r, 400);
    CHECK(n == 380, "380 criteria rows");
    /* "name",LC02,max: the LC02 column is the first value */
    double worst = -INFINITY;
    for (int i = 0; i < n && i < 400; ++i) {
        const char *q = strstr(r[i], "\","); /* the quoted name holds a comma itself */
        if (q) worst = fmax(worst, atof(q + 2));
    }
    return ok ? worst : NAN;
}

static void test_owe(void)
{
    char out[1024];
    snprintf(out, sizeof out, "%s/owe", g_work);
    CHECK(run_optimise(out, "--max-iter", "4", NULL) == 0, "optimise owe runs");
    double owe = NAN, viol = NAN;
    int rows = 0;
    CHECK(history_last(out, &owe, &viol, &rows) == 0, "history readable");
    CHECK(rows == 5, "history rows 0..4");
    CHECK(owe < 42100.0 - 1.0, "OWE below the initial 42,100 kg by more than 1 kg");
    printf("OWE after 4 iterations: %.3f kg\n", owe);
    const double worst = loads_worst_lc02(out, "owe");
    if (viol > 0)
        CHECK_REL(worst, viol, 1e-5, 1e-6, "largest LC02 criterion (independent loads run) = the history's max violation");
    else
        CHECK(worst <= 1e-6, "every LC02 criterion <= 0 (independent loads run) as the history says");
    printf("largest LC02 criterion of the written design: %.6g (history: max violation %.6g)\n", worst, viol);
}

/* --objective owe --load-cases LC02 to Ipopt's tolerance (CONVERGE_TOL, reason at the top): converged,
 * feasible by an independent loads run, lighter than the start. */
static void test_converge(void)
{
    char out[1024], sum[1100];
    snprintf(out, sizeof out, "%s/converge", g_work);
    snprintf(sum, sizeof sum, "%s/summary.txt", out);
    g_more[0] = "--max-iter";
    g_more[1] = CONVERGE_MAX_ITER;
    CHECK(run_optimise(out, "--tol", CONVERGE_TOL, NULL) == 0, "optimise owe LC02 runs");
    g_more[0] = g_more[1] = NULL;
    char *text = test_read_file(sum);
    CHECK(text && strstr(text, "status converged"), "Ipopt converged to the tolerance (summary.txt: status converged)");
    if (text) printf("%s", text);
    free(text);
    double owe = NAN, viol = NAN;
    int rows = 0;
    CHECK(history_last(out, &owe, &viol, &rows) == 0, "history readable");
    CHECK(owe < 42100.0 - 1000.0, "OWE at the optimum more than 1,000 kg below the initial 42,100 kg");
    CHECK(viol <= 1e-6, "the history's max violation at the optimum <= 1e-6 (Ipopt's tol on the unscaled rows)");
    const double worst = loads_worst_lc02(out, "converge");
    printf("converged: %d iterations, OWE %.3f kg, max violation %.3g, largest LC02 criterion (loads --design) %.6g\n",
           rows - 1, owe, viol, worst);
    CHECK(worst <= 1e-5, "every LC02 criterion <= 1e-5 by the independent loads run (criteria.csv's 6 digits)");
}

static void test_drag2(void)
{
    char out[1024], hist[1200], smp[1200];
    snprintf(out, sizeof out, "%s/drag2", g_work);
    snprintf(hist, sizeof hist, "%s/history.csv", out);
    snprintf(smp, sizeof smp, "%s.work/samples.json", out);
    g_objective = "drag2";
    CHECK(run_optimise(out, "--max-iter", "2", NULL) == 0, "optimise drag2 runs");
    CHECK(exists(smp), "sample states saved in the work folder");
    static char r[10][512];
    CHECK(opt_test_csv_rows(hist, r, 10) == 3, "history rows 0..2");
    /* iteration,restoration,objective,...: the objective is the third field */
    const char *a = strchr(strchr(r[0], ',') + 1, ','), *b = strchr(strchr(r[2], ',') + 1, ',');
    const double f0 = atof(a + 1), f2 = atof(b + 1);
    CHECK(f2 < f0, "psi_D lower after two iterations");
    printf("psi_D %.6e -> %.6e N s\n", f0, f2);
}

static void test_fuel(void)
{
    char out[1024], hist[1200], design[1200], mout[1100], summ[1200];
    snprintf(out, sizeof out, "%s/fuel", g_work);
    snprintf(hist, sizeof hist, "%s/history.csv", out);
    g_objective = "fuel";
    g_more[0] = "--mission-steps";
    g_more[1] = "16";
    CHECK(run_optimise(out, "--max-iter", "2", NULL) == 0, "optimise fuel runs");
    static char r[10][512];
    const int n = opt_test_csv_rows(hist, r, 10);
    CHECK(n == 3, "history rows 0..2");
    if (n != 3) return;
    int filled = 1;
    for (int k = 0; k < n; ++k) filled &= isfinite(opt_test_csv_field(r[k], 8));
    CHECK(filled, "trip fuel column filled in every row");
    const double t0 = opt_test_csv_field(r[0], 8), t2 = opt_test_csv_field(r[2], 8);
    CHECK(t2 < t0, "trip fuel lower after two iterations");
    printf("trip fuel %.4f -> %.4f kg\n", t0, t2);
    snprintf(design, sizeof design, "%s/design.json", out);
    snprintf(mout, sizeof mout, "%s/fuel_mission", g_work);
    const char *argv[] = {"mission", g_case, "--fmu-dir", g_fmu, "--out", mout, "--design", design, "--scheme", "euler",
                          "--steps", "16", NULL};
    fflush(stdout);
    CHECK(mst_cmd_mission(12, (char **)argv) == 0, "mission --design runs on the optimised design");
    snprintf(summ, sizeof summ, "%s/summary.txt", mout);
    char *t = test_read_file(summ);
    const char *q = t ? strstr(t, "trip fuel") : NULL;
    const double tm = q ? atof(q + strlen("trip fuel")) : NAN;
    free(t);
    CHECK_REL(tm, t2, 1e-4, 0.0, "independent mission run reproduces the optimiser's final trip fuel (1e-4)");
    printf("independent mission: trip fuel %.4f kg (optimiser %.4f kg, difference %.4f kg)\n", tm, t2, tm - t2);
}

static void test_range(void)
{
    char out[1024], hist[1200], design[1200], mout[1100], summ[1200], mcase[1100], mfile[1200];
    snprintf(out, sizeof out, "%s/range", g_work);
    snprintf(hist, sizeof hist, "%s/history.csv", out);
    g_objective = "range";
    g_more[0] = "--mission-steps";
    g_more[1] = "16";
    CHECK(run_optimise(out, "--max-iter", "2", NULL) == 0, "optimise range runs");
    static char r[10][512];
    const int n = opt_test_csv_rows(hist, r, 10);
    CHECK(n == 3, "history rows 0..2");
    if (n != 3) return;
    /* iteration,restoration,objective,...: the objective (minus the range, m) is the third field */
    const double r0 = -atof(strchr(strchr(r[0], ',') + 1, ',') + 1), r2 = -atof(strchr(strchr(r[2], ',') + 1, ',') + 1);
    CHECK(r2 > r0, "range longer after two iterations");
    printf("range %.3f -> %.3f km\n", r0 / 1e3, r2 / 1e3);
    snprintf(design, sizeof design, "%s/design.json", out);
    char *t = test_read_file(design);
    cJSON *dj = t ? cJSON_Parse(t) : NULL;
    free(t);
    const cJSON *len = cJSON_GetObjectItemCaseSensitive(
        cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(dj, "info"), "other_variables"),
        "cruise_length_3.3_m");
    CHECK(cJSON_IsNumber(len), "design.json names the cruise length");
    const double L = cJSON_IsNumber(len) ? len->valuedouble : NAN;
    cJSON_Delete(dj);
    printf("cruise 3.3: %.3f km\n", L / 1e3);
    /* the case with that cruise length */
    snprintf(mcase, sizeof mcase, "%s/case_range", g_work);
    CHECK(copy_case_one_lc(mcase, "LC02") == 0, "a copy of the case");
    snprintf(mfile, sizeof mfile, "%s/mission.json", mcase);
    t = test_read_file(mfile);
    cJSON *mj = t ? cJSON_Parse(t) : NULL;
    free(t);
    const cJSON *seg;
    int set = 0;
    cJSON_ArrayForEach(seg, cJSON_GetObjectItemCaseSensitive(mj, "segments"))
    {
        const cJSON *id = cJSON_GetObjectItemCaseSensitive(seg, "id");
        cJSON *end = cJSON_GetObjectItemCaseSensitive(seg, "end");
        if (cJSON_IsString(id) && !strcmp(id->valuestring, "3.3") && cJSON_GetObjectItemCaseSensitive(end, "distance_km"))
            cJSON_ReplaceItemInObjectCaseSensitive(end, "distance_km", cJSON_CreateNumber(L / 1e3)), set = 1;
    }
    char *text = set ? cJSON_Print(mj) : NULL;
    cJSON_Delete(mj);
    FILE *f = text ? fopen(mfile, "w") : NULL;
    CHECK(f && fputs(text, f) >= 0, "mission.json with the optimised cruise length written");
    if (f) fclose(f);
    free(text);
    snprintf(mout, sizeof mout, "%s/range_mission", g_work);
    const char *argv[] = {"mission", mcase, "--fmu-dir", g_fmu, "--out", mout, "--design", design, "--scheme", "euler",
                          "--steps", "16", NULL};
    fflush(stdout);
    CHECK(mst_cmd_mission(12, (char **)argv) == 0, "mission --design runs on the optimised design and length");
    snprintf(summ, sizeof summ, "%s/summary.txt", mout);
    t = test_read_file(summ);
    const char *q = t ? strstr(t, "\n  range ") : NULL; /* "  range      %.3f km" (mst_mission_out.c) */
    const double rm = q ? 1e3 * atof(q + 8) : NAN;
    free(t);
    CHECK_REL(rm, r2, 5e-3, 0.0, "independent mission run reproduces the optimiser's final range (0.5 %)");
    printf("independent mission: range %.3f km (optimiser %.3f km)\n", rm / 1e3, r2 / 1e3);
}

static void test_resume(void)
{
    char out[1024], hist[1200], work[1100];
    snprintf(out, sizeof out, "%s/resume", g_work);
    snprintf(hist, sizeof hist, "%s/history.csv", out);
    snprintf(work, sizeof work, "%s.work", out);
    CHECK(run_optimise(out, "--max-iter", "2", NULL) == 0, "first run to iteration 2");
    CHECK(exists(work), "work folder kept after the iteration limit");
    static char a[10][512], b[10][512];
    CHECK(opt_test_csv_rows(hist, a, 10) == 3, "3 rows after the first run");
    CHECK(run_optimise(out, "--max-iter", "4", "--resume") == 0, "resumed run to iteration 4");
    CHECK(opt_test_csv_rows(hist, b, 10) == 5, "5 rows after the resume");
    int same = 1;
    for (int k = 0; k < 3; ++k) same &= strcmp(a[k], b[k]) == 0;
    CHECK(same, "rows 0..2 unchanged by the resume");
    CHECK(atoi(b[3]) == 3 && atoi(b[4]) == 4, "rows continue 3, 4");
}

static void test_sigint(void)
{
    char out[1024], ck[1200], work[1100];
    snprintf(out, sizeof out, "%s/sigint", g_work);
    snprintf(work, sizeof work, "%s.work", out);
    snprintf(ck, sizeof ck, "%s/checkpoint.json", work);
    fflush(stdout);
    pid_t pid = fork();
    if (pid == 0) _exit(run_optimise(out, "--max-iter", "40", NULL));
    const struct timespec pause = {0, 50000000}; /* 50 ms */
    for (int t = 0; t < 6000 && !exists(ck); ++t) nanosleep(&pause, NULL);
    CHECK(exists(ck), "checkpoint appeared");
    kill(pid, SIGINT);
    int wst = 0;
    waitpid(pid, &wst, 0);
    CHECK(WIFEXITED(wst) && WEXITSTATUS(wst) == 130, "exit status 130 after SIGINT");
    CHECK(!exists(out), "no result folder after the interrupt");
    CHECK(test_siblings(out, ".tmp") == 0, "no temporary folder left beside it");
    opt_checkpoint c;
    char err[512];
    CHECK(opt_checkpoint_read(ck, &c, err, sizeof err) == 0, "checkpoint readable");
    const int it = c.iter;
    opt_checkpoint_free(&c);
    char mi[16];
    snprintf(mi, sizeof mi, "%d", it + 1);
    CHECK(run_optimise(out, "--max-iter", mi, "--resume") == 0, "resume after SIGINT finishes");
    CHECK(exists(out), "results written by the resumed run");
}

int main(int argc, char **argv)
{
    if (argc < 5) {
        fprintf(stderr, "usage: %s <case dir> <fmu dir> <work dir> design|owe|converge|drag2|fuel|range|resume|sigint\n", argv[0]);
        return 2;
    }
    g_case = argv[1];
    g_fmu = argv[2];
    g_work = argv[3];
    mst_rmtree(g_work); /* every run starts from nothing: results of an earlier run would be refused or read */
    mkdir(g_work, 0755);
    if (!strcmp(argv[4], "design")) test_design();
    else if (!strcmp(argv[4], "owe")) test_owe();
    else if (!strcmp(argv[4], "resume")) test_resume();
    else if (!strcmp(argv[4], "drag2")) test_drag2();
    else if (!strcmp(argv[4], "converge")) test_converge();
    else if (!strcmp(argv[4], "fuel")) test_fuel();
    else if (!strcmp(argv[4], "range")) test_range();
    else if (!strcmp(argv[4], "sigint")) test_sigint();
    else return 2;
    return test_summary();
}
