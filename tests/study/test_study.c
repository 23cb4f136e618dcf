/* test_study.c: a reduced `aerocosim study` end to end (study.reduced): the short-program case
 * (study_test_case.h: STUDY_TEST_PROFILE_PROGRAM, with the segments of the 12 mission variables), objective
 * owe and fuel, two Ipopt iterations each on load case LC01, Euler at 8 steps.
 * Invariants (issue 12: never expected rankings):
 *  - the fuel design re-flown on the fixed profile reproduces the optimiser's own trip fuel (its history's
 *    last row, 1e-8 relative: the same grid, the initial design's step without split steps) and OWE;
 *  - the OWE design has the lowest OWE of the table, and its OWE equals the optimiser's own final OWE
 *    (history.csv's last row; the study re-derives it from Structure's mass through the mission's OEM:
 *    1e-6 kg, two evaluations of the same sum);
 *  - every row's constraints: take-off mass = OWE + payload + the initial design's fuel (the fixed-profile
 *    rule, 2e-6 kg: the CSV's 6-decimal rounding), landing fuel = take-off fuel - trip fuel (2e-6 kg); the feasible flag is exactly
 *    (largest per-patch criterion <= 0, take-off <= MTOW, landing fuel >= reserve) and the initial design is
 *    feasible, landing with exactly the study's reserve (its landing fuel on the study's grid, 2e-6 kg); the OWE design's largest criterion equals the optimiser's own constraint violation (its
 *    history, 6 digits) or is <= 0 where that is 0. (Two iterations do not make a converged design: the
 *    invariant "every optimised row is feasible" holds for converged optimisations only);
 *  - the table is sorted by trip fuel, and its changes are against the initial row (1e-6 kg);
 *  - optimised profile (every design's profile optimised alone, `optimise --objective profile`, and flown):
 *    a row for every design; the re-flown optimised profile reproduces its profile optimiser's trip fuel (the
 *    written iterate's history row, 1e-8 relative: the same grid); profile
 *    optimisation never raises a design's trip fuel (the table's row against the fixed-profile row, and the
 *    optimiser's own history: its written iterate against its iteration 0; every mission of the study is
 *    flown on one grid, the initial design's step); same OWE as the fixed row; take-off <= MTOW;
 *    landing fuel >= reserve (1 %); the feasible flag; sorted; in report.html;
 *  - report.html is self-contained (inline <svg>, no src= or external href), names the version and shows
 *    the thickness maps of the initial and the optimised designs;
 *  - --resume after a finished study reruns nothing and writes the same fixed_profile.csv byte for byte;
 *    without --resume an existing work folder is refused (exit 2) and the result is untouched;
 *  - two MPI ranks (mpirun -np 2) give the same fixed_profile.csv byte for byte as one process (this run
 *    and the kill -9 one below with --no-profiles: the profile tasks cost more than the rest of the
 *    reduced study and those checks concern the orchestration);
 *  - kill -9 of the whole study (its process group) once the initial design is done: no result folder
 *    appears; --resume keeps the finished task (its design.csv not rewritten: same modification time),
 *    completes, and its fixed_profile.csv equals the first study's byte for byte (an optimisation killed
 *    mid-run resumes from its evaluation journal exactly); the optimiser's history never repeats an
 *    iteration.
 * Usage: test_study <aerocosim> <a320 case dir> <fmu dir> <work dir>
 */
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "study_test_case.h"

extern char **environ;

static const char *exe, *fmu;
static char case_dir[2048];

/* spawns aerocosim study <case> <reduced options> --out out [extra]; pgroup: own process group */
static pid_t spawn_study(const char *mpirun, const char *out, const char *extra, const char *extra2, int pgroup)
{
    const char *a[40];
    int n = 0;
    if (mpirun) {
        a[n++] = mpirun;
        if (getuid() == 0)
            a[n++] = "--allow-run-as-root";
        a[n++] = "--oversubscribe";
        a[n++] = "-np";
        a[n++] = "2";
    }
    const char *b[] = {exe, "study", case_dir, "--objectives", "owe,fuel", "--max-iter", "2", "--load-cases", "LC01",
                       "--no-accuracy", "--no-payload-range", "--scheme", "euler", "--steps", "8", "--fmu-dir", fmu,
                       "--out", out};
    for (size_t i = 0; i < sizeof b / sizeof b[0]; ++i)
        a[n++] = b[i];
    if (extra)
        a[n++] = extra;
    if (extra2)
        a[n++] = extra2;
    if (!mpirun)
        a[n++] = "--jobs", a[n++] = "2";
    a[n] = NULL;
    posix_spawnattr_t at;
    posix_spawnattr_init(&at);
    if (pgroup) {
        posix_spawnattr_setflags(&at, POSIX_SPAWN_SETPGROUP);
        posix_spawnattr_setpgroup(&at, 0);
    }
    pid_t pid = -1;
    if (posix_spawnp(&pid, a[0], NULL, &at, (char **)a, environ) != 0)
        pid = -1;
    posix_spawnattr_destroy(&at);
    return pid;
}

static int wait_status(pid_t pid)
{
    int st = 0;
    if (pid < 0 || waitpid(pid, &st, 0) != pid)
        return -1;
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

static int study(const char *mpirun, const char *out, const char *extra, const char *extra2)
{
    return wait_status(spawn_study(mpirun, out, extra, extra2, 0));
}

static int exists(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0;
}

typedef struct trow {
    char label[64];
    double v[10]; /* owe, d_owe, d_owe_pct, trip, d_trip, d_trip_pct, takeoff, landing, max_crit, feasible */
    int n;
} trow;

static int read_table(const char *path, trow *r, int max)
{
    char *t = test_read_file(path);
    if (!t)
        return -1;
    int n = 0;
    char *save = NULL;
    strtok_r(t, "\n", &save); /* header */
    for (char *l = strtok_r(NULL, "\n", &save); l && n < max; l = strtok_r(NULL, "\n", &save)) {
        char *c = strchr(l, ',');
        if (!c)
            break;
        snprintf(r[n].label, sizeof r[n].label, "%.*s", (int)(c - l), l);
        r[n].n = sscanf(c + 1, "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &r[n].v[0], &r[n].v[1], &r[n].v[2], &r[n].v[3],
                        &r[n].v[4], &r[n].v[5], &r[n].v[6], &r[n].v[7], &r[n].v[8], &r[n].v[9]);
        ++n;
    }
    free(t);
    return n;
}

/* A table row's feasible flag against its own numbers: largest criterion <= 0, take-off <= MTOW, landing
 * fuel >= reserve. The table's landing fuel has 6 decimals, so within 1e-6 kg of the reserve (the initial
 * design lands with exactly the study's reserve, which the profile optimisations keep as a bound) the
 * landing condition cannot be decided from the CSV and either flag agrees with it. */
static int flag_agrees(const double *v, double mtow, double reserve)
{
    const int rest = v[8] <= 0.0 && v[6] <= mtow + 1e-6;
    if (fabs(v[7] - reserve) <= 1e-6) return v[9] == (double)rest || (v[9] == 0.0 && rest);
    return v[9] == (double)(rest && v[7] >= reserve);
}

/* design.csv of a design task: reserve (column 8), mtow (6), fuel0 (4) */
static int read_design(const char *dir, double *fuel0, double *mtow, double *reserve)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/design.csv", dir);
    char *t = test_read_file(path);
    char *l = t ? strchr(t, '\n') : NULL;
    double v[8];
    char lab[64];
    int ok = l && sscanf(l + 1, "%63[^,],%lf,%lf,%lf,%lf,%lf,%lf,%lf", lab, &v[0], &v[1], &v[2], &v[3], &v[4], &v[5],
                         &v[6]) == 8;
    free(t);
    if (!ok)
        return -1;
    *fuel0 = v[2];
    *mtow = v[4];
    *reserve = v[6];
    return 0;
}

/* the optimiser's history: last OWE, infeasibility and trip fuel (0 where not flown), and whether the iteration
 * numbers strictly increase */
static int read_history(const char *path, double *owe, double *viol, double *trip, int *increasing, int *rows)
{
    char *t = test_read_file(path);
    if (!t)
        return -1;
    char *save = NULL;
    strtok_r(t, "\n", &save);
    int last = -1;
    *increasing = 1;
    *rows = 0;
    for (char *l = strtok_r(NULL, "\n", &save); l; l = strtok_r(NULL, "\n", &save)) {
        int it = 0, rest = 0;
        double f, inf, pr, opt, mu, w, tf = 0.0;
        if (sscanf(l, "%d,%d,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &it, &rest, &f, &inf, &pr, &opt, &mu, &w, &tf) < 8)
            break;
        *trip = tf;
        *increasing &= it > last;
        last = it;
        *owe = w;
        *viol = inf;
        ++*rows;
    }
    free(t);
    return 0;
}

static void check_table(const char *dir, const char *work, trow *r, int *n_out)
{
    char path[4000];
    snprintf(path, sizeof path, "%s/fixed_profile.csv", dir);
    int n = read_table(path, r, 8);
    *n_out = n;
    CHECK(n == 3, "fixed_profile.csv: initial, owe and fuel rows");
    int ini = -1, owe = -1, fuel = -1;
    for (int i = 0; i < n; ++i) {
        CHECK(r[i].n == 10, r[i].label);
        if (!strcmp(r[i].label, "initial"))
            ini = i;
        if (!strcmp(r[i].label, "owe"))
            owe = i;
        if (!strcmp(r[i].label, "fuel"))
            fuel = i;
    }
    CHECK(ini >= 0 && owe >= 0 && fuel >= 0, "rows named initial, owe and fuel");
    if (ini < 0 || owe < 0 || fuel < 0 || n != 3)
        return;
    double fuel0 = 0, mtow = 0, reserve = 0;
    snprintf(path, sizeof path, "%s/design-initial", work);
    CHECK(read_design(path, &fuel0, &mtow, &reserve) == 0, "design-initial/design.csv");
    for (int i = 0; i < n; ++i) {
        const double *v = r[i].v;
        /* the CSV prints 6 decimals: each side carries up to 3 x 5e-7 kg of rounding */
        CHECK_ABS(v[1], v[0] - r[ini].v[0], 2e-6, "d_owe against the initial row");
        CHECK_ABS(v[4], v[3] - r[ini].v[3], 2e-6, "d_trip against the initial row");
        CHECK_ABS(v[6], v[0] + 20000.0 + fuel0, 2e-6, "take-off = OWE + payload + the initial design's fuel");
        CHECK_ABS(v[7], fuel0 - v[3], 2e-6, "landing fuel = take-off fuel - trip fuel");
        CHECK(flag_agrees(v, mtow, reserve), "the feasible flag agrees");
        if (i == ini) {
            CHECK(v[9] == 1.0, "the initial design is feasible");
            /* the study's reserve is the initial design's landing fuel on the study's grid (mst_study_grid):
             * the initial row lands with exactly it (the same computation; 2e-6 kg: the CSV's rounding) */
            CHECK_ABS(v[7], reserve, 2e-6, "the initial design lands with exactly the study's reserve");
        }
        if (i > 0)
            CHECK(v[3] >= r[i - 1].v[3], "sorted by trip fuel");
    }
    for (int i = 0; i < n; ++i)
        CHECK(r[owe].v[0] <= r[i].v[0], "the OWE design has the lowest OWE");
    double hist_owe = 0, viol = 0, trip = 0;
    int inc = 0, rows = 0;
    /* the fuel design re-flown on the fixed profile (the optimiser's grid: the initial design's step, no split
     * steps) reproduces the optimiser's own trip fuel (history: 10 significant digits; the point's noise) */
    snprintf(path, sizeof path, "%s/history_fuel.csv", dir);
    CHECK(read_history(path, &hist_owe, &viol, &trip, &inc, &rows) == 0 && rows >= 2, "history_fuel.csv");
    printf("fuel design: trip fuel re-flown %.6f kg, the optimiser's %.6f kg\n", r[fuel].v[3], trip);
    CHECK_REL(r[fuel].v[3], trip, 1e-8, 1e-6, "re-flown fuel design: the optimiser's own trip fuel");
    CHECK_ABS(r[fuel].v[0], hist_owe, 2e-5, "re-flown fuel design: the optimiser's own OWE");
    CHECK(inc, "fuel history iterations strictly increase");
    snprintf(path, sizeof path, "%s/history_owe.csv", dir);
    CHECK(read_history(path, &hist_owe, &viol, &trip, &inc, &rows) == 0 && rows >= 2, "history_owe.csv");
    /* history prints 10 significant digits: 1e-5 kg */
    CHECK_ABS(r[owe].v[0], hist_owe, 2e-5, "re-flown OWE design: the optimiser's own OWE");
    /* the largest criterion over the same load case, evaluated by the study and by the optimiser (6 digits) */
    if (viol > 0.0)
        CHECK_REL(r[owe].v[8], viol, 2e-6, 1e-12, "the OWE design's largest criterion = the optimiser's violation");
    else
        CHECK(r[owe].v[8] <= 0.0, "the optimiser's feasible design is feasible in the study");
    CHECK(inc, "history iterations strictly increase");
}

/* field k (0-based) of a CSV line, NAN when empty */
static double csv_field(const char *l, int k)
{
    for (int i = 0; i < k && l; ++i) {
        l = strchr(l, ',');
        if (l)
            ++l;
    }
    return l && *l && *l != ',' && *l != '\n' ? atof(l) : NAN;
}

/* The optimised-profile table against the fixed-profile one (fixed[0..nf)) and the profile optimisations'
 * own histories: the file header's invariants. */
static void check_profiles(const char *dir, const char *work, const trow *fixed, int nf)
{
    char path[4200];
    trow r[8];
    snprintf(path, sizeof path, "%s/optimised_profile.csv", dir);
    const int n = read_table(path, r, 8);
    CHECK(n == nf, "optimised_profile.csv: a row for every design");
    double fuel0 = 0, mtow = 0, reserve = 0;
    snprintf(path, sizeof path, "%s/design-initial", work);
    read_design(path, &fuel0, &mtow, &reserve);
    int ini = -1;
    for (int j = 0; j < nf; ++j)
        if (!strcmp(fixed[j].label, "initial"))
            ini = j;
    for (int i = 0; i < n && ini >= 0; ++i) {
        CHECK(r[i].n == 10, r[i].label);
        const trow *f = NULL;
        for (int j = 0; j < nf; ++j)
            if (!strcmp(fixed[j].label, r[i].label))
                f = &fixed[j];
        CHECK(f != NULL, "the optimised row's design has a fixed-profile row");
        if (!f || r[i].n != 10)
            continue;
        const double *v = r[i].v;
        printf("%s: trip fuel fixed profile %.3f kg, optimised profile %.3f kg (%+.3f kg)\n", r[i].label, f->v[3], v[3],
               v[3] - f->v[3]);
        /* the optimiser keeps its best feasible iterate (the fixed profile is one, on the study's one grid):
         * it never raises the trip fuel (the CSV's 6 decimals) */
        CHECK(v[3] <= f->v[3] * (1.0 + 1e-8) + 2e-6, "profile optimisation never raises a design's trip fuel");
        CHECK_ABS(v[0], f->v[0], 2e-6, "same structure: the optimised row's OWE = the fixed row's");
        CHECK_ABS(v[4], v[3] - fixed[ini].v[3], 2e-6, "d_trip against the initial design's fixed-profile row");
        CHECK(v[6] <= mtow + 1e-6, "optimised profile: take-off mass <= MTOW");
        CHECK(v[7] >= reserve * (1.0 - 1e-2), "optimised profile: lands with the reserve (1 %: the re-flight's grid)");
        CHECK(flag_agrees(v, mtow, reserve), "the optimised row's feasible flag agrees");
        if (i > 0)
            CHECK(v[3] >= r[i - 1].v[3], "optimised_profile.csv sorted by trip fuel");
        /* the optimiser's own numbers: design.json's iterate against iteration 0 (the fixed profile) */
        snprintf(path, sizeof path, "%s/prof-%s/design.json", work, r[i].label);
        char *dj = test_read_file(path);
        const char *q = dj ? strstr(dj, "\"iterate\":") : NULL;
        const int it = q ? atoi(q + strlen("\"iterate\":")) : -1;
        free(dj);
        snprintf(path, sizeof path, "%s/prof-%s/history.csv", work, r[i].label);
        char *h = test_read_file(path);
        const char *l0 = h ? strchr(h, '\n') : NULL, *li = l0;
        for (int k = 0; li && k < it; ++k)
            li = strchr(li + 1, '\n');
        const double t0 = l0 ? csv_field(l0 + 1, 8) : NAN, ti = li && it >= 0 ? csv_field(li + 1, 8) : NAN;
        free(h);
        printf("%s: the optimiser's trip fuel %.3f kg at iteration 0, %.3f kg at the written iterate %d\n", r[i].label, t0,
               ti, it);
        CHECK(ti <= t0, "the profile optimiser's written iterate: trip fuel <= the start's (its own grid, exact)");
        CHECK_REL(v[3], ti, 1e-8, 1e-6, "the re-flown optimised profile: its profile optimiser's trip fuel");
    }
    snprintf(path, sizeof path, "%s/report.html", dir);
    char *html = test_read_file(path);
    CHECK(html && strstr(html, "Designs flown on their optimised mission profiles") && strstr(html, "optimised profiles"),
          "report.html: the optimised-profile table and figure");
    free(html);
}

int main(int argc, char **argv)
{
    if (argc < 5) {
        printf("usage: test_study <aerocosim> <a320 case dir> <fmu dir> <work dir>\n");
        return 2;
    }
    exe = argv[1];
    fmu = argv[3];
    const char *work = argv[4];
    char a[2100], aw[2200], path[2400], b[2100], c[2100], cw[2200];
    mkdir(work, 0777);
    snprintf(case_dir, sizeof case_dir, "%s/case", work);
    study_test_make_case(argv[2], case_dir, STUDY_TEST_PROFILE_PROGRAM, NULL, NULL);
    snprintf(a, sizeof a, "%s/a", work);
    snprintf(aw, sizeof aw, "%s.work", a);
    snprintf(b, sizeof b, "%s/b", work);
    snprintf(c, sizeof c, "%s/c", work);
    snprintf(cw, sizeof cw, "%s.work", c);
    const char *rm[] = {a, aw, b, c, cw};
    for (int i = 0; i < 5; ++i) { /* leftovers of an earlier run of this test */
        char cmd[2300];
        snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s.work'", rm[i], rm[i]);
        CHECK(system(cmd) == 0, cmd);
    }

    CHECK(study(NULL, a, NULL, NULL) == 0, "reduced study runs");
    trow ra[8];
    int na = 0;
    check_table(a, aw, ra, &na);
    check_profiles(a, aw, ra, na);
    snprintf(path, sizeof path, "%s/report.html", a);
    char *html = test_read_file(path);
    CHECK(html && strstr(html, "<svg") && !strstr(html, "src=") && !strstr(html, "href=\"http") &&
              strstr(html, "aerocosim 0."),
          "report.html self-contained with inline figures and the version");
    CHECK(html && strstr(html, "Thickness map, initial design") && strstr(html, "Thickness map, owe design"),
          "report.html: the thickness maps of the initial and the optimised designs");
    snprintf(path, sizeof path, "%s/thickness_initial.svg", a);
    CHECK(exists(path), "thickness_initial.svg");
    free(html);
    snprintf(path, sizeof path, "%s/fixed_profile.csv", a);
    char *ta = test_read_file(path);

    CHECK(study(NULL, a, "--resume", NULL) == 0, "--resume of a finished study");
    char *tr = test_read_file(path);
    CHECK(ta && tr && !strcmp(ta, tr), "same fixed_profile.csv after --resume");
    free(tr);
    CHECK(study(NULL, a, NULL, NULL) == 2, "an existing work folder without --resume is refused");
    tr = test_read_file(path);
    CHECK(ta && tr && !strcmp(ta, tr), "and the result is untouched");
    free(tr);

#ifdef __SANITIZE_ADDRESS__
    /* libmpi is loaded with RTLD_DEEPBIND (mst_study_mpi.c: Ipopt's sequential MUMPS carries stub MPI
     * symbols that would shadow OpenMPI's), which AddressSanitizer's runtime refuses: the two-rank run is
     * checked in the normal and Release builds only. */
    (void)b;
    printf("two MPI ranks: not run under AddressSanitizer (RTLD_DEEPBIND)\n");
#else
    CHECK(study("mpirun", b, "--no-profiles", NULL) == 0, "two MPI ranks");
    snprintf(path, sizeof path, "%s/fixed_profile.csv", b);
    char *tb = test_read_file(path);
    CHECK(ta && tb && !strcmp(ta, tb), "two ranks give the same fixed_profile.csv as one process");
    free(tb);
#endif

    /* kill -9 of the whole study once the initial design is done */
    pid_t pid = spawn_study(NULL, c, "--no-profiles", NULL, 1);
    CHECK(pid > 0, "spawn the study to kill");
    char done[2400];
    snprintf(done, sizeof done, "%s/design-initial/design.csv", cw);
    for (int i = 0; i < 6000 && pid > 0 && !exists(done); ++i) {
        struct timespec ts = {0, 100000000L};
        nanosleep(&ts, NULL);
    }
    CHECK(exists(done), "the initial design finished before the kill");
    if (pid > 0) {
        kill(-pid, SIGKILL);
        wait_status(pid);
    }
    CHECK(!exists(c), "killed: no result folder");
    struct stat s0, s1;
    memset(&s0, 0, sizeof s0);
    memset(&s1, 0, sizeof s1);
    stat(done, &s0);
    CHECK(study(NULL, c, "--resume", "--no-profiles") == 0, "resume after kill -9");
    stat(done, &s1);
    CHECK(s0.st_mtim.tv_sec == s1.st_mtim.tv_sec && s0.st_mtim.tv_nsec == s1.st_mtim.tv_nsec,
          "the finished task was kept, not rerun");
    trow rc_[8];
    int nc = 0;
    check_table(c, cw, rc_, &nc);
    /* the killed optimisation resumes from its journal and retraces its run exactly (opt_journal.h) */
    snprintf(path, sizeof path, "%s/fixed_profile.csv", c);
    char *tc = test_read_file(path);
    CHECK(ta && tc && !strcmp(ta, tc), "resumed study: the same fixed_profile.csv byte for byte as the first");
    free(tc);
    free(ta);
    return test_summary();
}
