/* mst_cmd_study.c: `aerocosim study <case>`: every objective optimised (each its own `aerocosim optimise`
 * process, resumable), every design re-flown on the fixed profile with its load-case criteria and 2.5 g
 * span shape (`aerocosim study-design`), payload-range of the initial and the fuel design, the mission's
 * accuracy ladder, then the tables, figures and report.html (mst_study_report.h).
 *
 * Folders: DIR.work/ holds every task's own result folder (opt-<objective>/ with the optimiser's DIR.work
 * checkpoint beside it, design-<label>/, pr-<label>/, accuracy/) and logs; it survives a kill so that
 * --resume keeps the finished tasks and resumes a running optimisation from its checkpoint. DIR itself is
 * written only at the end, complete or not at all.
 * Dependencies (mst_study_run.h: a task starts when its dependency has succeeded, the optimisations
 * first): the optimisations, the initial design, its payload-range, the accuracy ladder and the initial
 * design's profile optimisation need nothing; each optimised design's analysis, the fuel design's
 * payload-range and each optimised design's profile optimisation need their optimisation; each optimised
 * profile's flight needs its profile optimisation (mst_study_profile.h). Under mpirun the ranks share the
 * tasks level by level; rank 0 writes DIR.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "mst_study_commands.h"
#include "mst_study_design.h"
#include "mst_study_mpi.h"
#include "mst_study_opts.h"
#include "mst_study_profile.h"
#include "mst_study_report.h"
#include "mst_study_run.h"

/* SPEC.md's objectives, in the study's order */
static const char *const mst_study_all_obj[] = {"owe", "drag2", "drag6", "ld2", "ld6", "breguet", "fuel", "range",
                                                "fuel+profile"};

void mst_cmd_study_help(void)
{
    printf("usage: aerocosim study <case dir> [--out DIR] [--jobs N] [--resume] [--objectives LIST] [--max-iter N]\n"
           "                       [--scheme S] [--steps N] [--load-cases L] [--no-accuracy] [--no-payload-range]\n"
           "                       [--no-profiles] [--reserve KG] [--fmu-dir DIR] [--verbose]\n"
           "Optimises every objective (default owe,drag2,drag6,ld2,ld6,breguet,fuel,range,fuel+profile), re-flies\n"
           "the initial and every optimised design on the fixed reference profile (same program, the initial\n"
           "design's take-off fuel) with its load-case criteria, draws the payload-range of the initial and the\n"
           "fuel design and the mission's accuracy ladder, optimises the profile alone for every design and flies\n"
           "it, and writes the tables, figures and report.html.\n"
           "  --out DIR        results (default out/<case>-study), written at the end, complete or not at all;\n"
           "                   every task's own folder and log in DIR.work/\n"
           "  --jobs N         N tasks at a time as local processes (default 1); under `mpirun -np R` the R ranks\n"
           "                   share the tasks, each running N at a time\n"
           "  --resume         keep the finished tasks of DIR.work/, resume running optimisations from their\n"
           "                   checkpoints (without it an existing DIR.work/ is refused)\n"
           "  --max-iter N     Ipopt iterations per optimisation (the optimiser's default otherwise)\n"
           "  --scheme, --steps  the missions' coupling scheme and steps (default simpson, 100)\n"
           "  --no-accuracy    skip `aerocosim mission --convergence` (minutes; for reduced studies)\n"
           "  --no-payload-range  skip the payload-range envelopes (for reduced studies)\n"
           "  --no-profiles    skip the profile optimisations and optimised_profile.* (for reduced studies)\n"
           "  --load-cases L   optimise and check only these load cases (e.g. LC01,LC02; default all)\n"
           "  --reserve KG     the minimum landing fuel of every mission; default: the initial design's landing\n"
           "                   fuel on the study's grid (the case's reserve is the same quantity on the case's\n"
           "                   default grid: on another grid the initial design would miss it by a few kg)\n"
           "Progress on stderr: each task's start and end, every 10 s the running optimisations' iteration,\n"
           "elapsed time and an estimate of the rest.\n");
}

void mst_cmd_study_design_help(void)
{
    printf("usage: aerocosim study-design <case dir> --out DIR [--design FILE] [--label L] [--scheme S] [--steps N]\n"
           "                              [--load-cases L] [--own-profile] [--reserve KG] [--fmu-dir DIR] [--verbose]\n"
           "One design of a study: OWE, every per-patch criterion of every load case, deflection and twist under\n"
           "2.5 g, and the reference mission on the fixed profile (the initial design's take-off fuel); with\n"
           "--own-profile on the design file's own mission variables (a profile optimisation's design.json).\n"
           "--reserve KG: the minimum landing fuel instead of the case's (the study passes its grid's).\n"
           "Writes design.csv, stations.csv, profile.csv into DIR (complete or not at all).\n");
}

int mst_cmd_study_design(int argc, char **argv)
{
    /* --label is this command's own option: take it out before the shared parser */
    const char *label = "initial";
    int own_profile = 0;
    char *av[64];
    int ac = 0;
    for (int i = 0; i < argc && ac < 63; ++i) {
        if (!strcmp(argv[i], "--label") && i + 1 < argc)
            label = argv[++i];
        else if (!strcmp(argv[i], "--own-profile"))
            own_profile = 1;
        else
            av[ac++] = argv[i];
    }
    mst_study_opts o;
    int rc = mst_study_opts_parse(ac, av, &o, mst_cmd_study_design_help);
    if (rc != 0)
        return rc == 1 ? 0 : 2;
    if (!o.c.out_dir) {
        fprintf(stderr, "aerocosim study-design: --out DIR is required\n");
        return 2;
    }
    char err[8192];
    if (mst_study_design_run(o.c.case_dir, o.c.fmu_dir, o.design, label, o.load_cases, o.scheme, o.steps, own_profile,
                             o.c.verbose, o.reserve, o.c.out_dir, NULL, NULL, err, sizeof err) != 0) {
        fprintf(stderr, "aerocosim study-design: %s\naerocosim study-design: nothing written\n", err);
        return 1;
    }
    return 0;
}

static void mpi_barrier(void)
{
    mst_study_mpi_barrier();
}

static int is_dir(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 && S_ISDIR(st.st_mode);
}

/* the plan of the whole study */
static int make_plan(const mst_study_opts *o, const char *const *obj, int n_obj, const char *work, int accuracy,
                     int payload_range, int profiles, mst_study_plan *p)
{
    char out[4096], steps[32], iters[32], design[4096], ck[4200];
    const char *scheme = mst_study_scheme_name(o->scheme);
    snprintf(steps, sizeof steps, "%d", o->steps);
    snprintf(iters, sizeof iters, "%d", o->max_iter);
    const char *fl[] = {"--fmu-dir", o->c.fmu_dir, "--scheme", scheme, "--steps", steps, "--reserve", o->grid_reserve};
    mst_study_task *t, *opt[MST_STUDY_MAX_TASKS], *opt_fuel = NULL;
    if (n_obj > MST_STUDY_MAX_TASKS)
        return -1;
    for (int i = 0; i < n_obj; ++i) {
        snprintf(out, sizeof out, "%s/opt-%s", work, obj[i]);
        snprintf(ck, sizeof ck, "%s.work/checkpoint.json", out);
        /* the study's mission scheme and steps for the mission and sampled objectives (and the structural
         * ones, which ignore them): a re-flight then reproduces the optimiser's mission (mst_study_design.c) */
        const char *a[24] = {"optimise", o->c.case_dir, "--objective", obj[i], "--out", out, "--fmu-dir", o->c.fmu_dir,
                             "--mission-scheme", scheme, "--mission-steps", steps, "--mission-t-est", o->grid_t_est,
                             "--mission-reserve", o->grid_reserve};
        int n = 16;
        if (o->load_cases)
            a[n++] = "--load-cases", a[n++] = o->load_cases;
        if (o->max_iter > 0)
            a[n++] = "--max-iter", a[n++] = iters;
        struct stat st;
        if (stat(ck, &st) == 0)
            a[n++] = "--resume"; /* a running optimisation continues from its checkpoint */
        char name[64];
        snprintf(name, sizeof name, "optimise %s", obj[i]);
        if (!(t = opt[i] = mst_study_plan_add(p, name, NULL, out, "design.json", n, a)))
            return -1;
        memcpy(t->checkpoint, ck, strlen(ck) < sizeof t->checkpoint ? strlen(ck) + 1 : 1);
        t->max_iter = o->max_iter > 0 ? o->max_iter : 200; /* the optimiser's default (opt_cmd.c) */
        /* expected cost, longest first (docs/study.md's measured study): fuel, range and fuel+profile fly the
         * mission with its gradient at every evaluation (about 20 min), the sampled objectives trim their
         * sample points (about 10 min), owe and breguet the load cases only (about 5 min) */
        const int mission = !strcmp(obj[i], "fuel") || !strcmp(obj[i], "range") || !strcmp(obj[i], "fuel+profile");
        t->cost = mission ? 3 : strcmp(obj[i], "owe") && strcmp(obj[i], "breguet") ? 2 : 1;
        if (!strcmp(obj[i], "fuel"))
            opt_fuel = t;
    }
    snprintf(out, sizeof out, "%s/design-initial", work);
    const char *di[] = {"study-design", o->c.case_dir, "--out", out, "--label", "initial", fl[0], fl[1], fl[2], fl[3],
                        fl[4], fl[5], fl[6], fl[7], "--load-cases", o->load_cases};
    if (!mst_study_plan_add(p, "design initial", NULL, out, "design.csv", o->load_cases ? 16 : 14, di))
        return -1;
    snprintf(out, sizeof out, "%s/pr-initial", work);
    const char *pi[] = {"payload-range", o->c.case_dir, "--out", out, fl[0], fl[1], fl[2], fl[3], fl[4], fl[5], fl[6], fl[7]};
    if (payload_range && !mst_study_plan_add(p, "payload-range initial", NULL, out, "payload_range.csv", 12, pi))
        return -1;
    if (accuracy) {
        snprintf(out, sizeof out, "%s/accuracy", work);
        const char *ma[] = {"mission", o->c.case_dir, "--convergence", "--out", out, fl[0], fl[1]};
        /* the ladder to 1,280 steps with its derivatives takes 4-8 minutes: as long as an optimisation, so it
         * is not left to the end (measured: started last, it kept one process busy after all else ended) */
        if (!(t = mst_study_plan_add(p, "accuracy ladder", NULL, out, "convergence_derivatives.csv", 7, ma)))
            return -1;
        t->cost = 2;
    }
    for (int i = 0; i < n_obj; ++i) {
        snprintf(out, sizeof out, "%s/design-%s", work, obj[i]);
        snprintf(design, sizeof design, "%s/opt-%s/design.json", work, obj[i]);
        const char *dd[] = {"study-design", o->c.case_dir, "--out", out, "--label", obj[i], "--design", design,
                            fl[0], fl[1], fl[2], fl[3], fl[4], fl[5], fl[6], fl[7], "--load-cases", o->load_cases};
        char name[64];
        snprintf(name, sizeof name, "design %s", obj[i]);
        if (!mst_study_plan_add(p, name, opt[i], out, "design.csv", o->load_cases ? 18 : 16, dd))
            return -1;
    }
    if (opt_fuel && payload_range) {
        snprintf(out, sizeof out, "%s/pr-fuel", work);
        snprintf(design, sizeof design, "%s/opt-fuel/design.json", work);
        const char *pf[] = {"payload-range", o->c.case_dir, "--out", out, "--design", design,
                            fl[0], fl[1], fl[2], fl[3], fl[4], fl[5], fl[6], fl[7]};
        if (!mst_study_plan_add(p, "payload-range fuel", opt_fuel, out, "payload_range.csv", 14, pf))
            return -1;
    }
    return profiles ? mst_study_plan_profiles(p, o, obj, n_obj, work) : 0;
}

int mst_cmd_study(int argc, char **argv)
{
    int accuracy = 1, payload_range = 1, profiles = 1;
    char *av[64];
    int ac = 0;
    for (int i = 0; i < argc && ac < 63; ++i) {
        if (!strcmp(argv[i], "--no-accuracy"))
            accuracy = 0;
        else if (!strcmp(argv[i], "--no-payload-range"))
            payload_range = 0;
        else if (!strcmp(argv[i], "--no-profiles"))
            profiles = 0;
        else
            av[ac++] = argv[i];
    }
    mst_study_opts o;
    int rc = mst_study_opts_parse_any(ac, av, &o, mst_cmd_study_help, 1);
    if (rc != 0)
        return rc == 1 ? 0 : 2;
    const char *const *obj = o.n_obj ? o.obj : mst_study_all_obj;
    const int n_obj = o.n_obj ? o.n_obj : (int)(sizeof mst_study_all_obj / sizeof mst_study_all_obj[0]);
    for (int i = 0; i < n_obj; ++i) {
        int known = 0;
        for (size_t k = 0; k < sizeof mst_study_all_obj / sizeof mst_study_all_obj[0]; ++k)
            known |= !strcmp(obj[i], mst_study_all_obj[k]);
        if (!known) {
            fprintf(stderr, "aerocosim study: --objectives: \"%s\" is not an objective of SPEC.md (owe, drag2, drag6, "
                            "ld2, ld6, breguet, fuel, range, fuel+profile)\n",
                    obj[i]);
            return 2;
        }
    }
    int rank = 0, size = 1;
    /* launched by mpirun (OpenMPI sets OMPI_COMM_WORLD_SIZE): the ranks share the tasks */
    mst_study_mpi_init(&argc, &argv, &rank, &size);
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    char out_buf[2048], work[2100], err[8192];
    const char *out = o.c.out_dir ? o.c.out_dir : mst_study_default_out(o.c.case_dir, "study", out_buf, sizeof out_buf);
    if (strlen(out) > 1000) {
        fprintf(stderr, "aerocosim study: --out: a path of at most 1000 characters\n");
        return 2;
    }
    snprintf(work, sizeof work, "%s.work", out);
    int existed = is_dir(work);
    mpi_barrier(); /* every rank looked before rank 0 creates it */
    rc = MST_STUDY_OK;
    if (existed && !o.resume) {
        if (rank == 0)
            fprintf(stderr, "aerocosim study: %s exists (a previous study's tasks): continue it with --resume, or "
                            "remove it\n",
                    work);
        rc = 2;
    } else if (rank == 0 && !existed) {
        char p[2100];
        snprintf(p, sizeof p, "%s", work);
        for (char *s = p + 1; *s; ++s)
            if (*s == '/') {
                *s = '\0';
                mkdir(p, 0777);
                *s = '/';
            }
        if (mkdir(work, 0777) != 0 && errno != EEXIST) {
            fprintf(stderr, "aerocosim study: cannot create %s: %s\n", work, strerror(errno));
            rc = 1;
        }
    }
    mpi_barrier();
    static mst_study_plan plan;
    memset(&plan, 0, sizeof plan);
    if (rc == MST_STUDY_OK) { /* the one mission grid of the study and its reserve (mst_study_design.h) */
        double t_grid = 0.0, reserve = 0.0;
        char e2[4096];
        if (mst_study_grid(&o, &t_grid, &reserve, e2, sizeof e2) != 0) {
            fprintf(stderr, "aerocosim study: the initial design on the study's grid: %s\n", e2);
            rc = 1;
        } else {
            snprintf(o.grid_t_est, sizeof o.grid_t_est, "%.17g", t_grid);
            /* --reserve given: the user's; otherwise the initial design's landing fuel on this grid */
            snprintf(o.grid_reserve, sizeof o.grid_reserve, "%.17g", o.reserve > 0.0 ? o.reserve : reserve);
            if (rank == 0)
                fprintf(stderr, "study: mission grid T_est %.1f s (h = %.2f s); reserve %.3f kg (%s)\n", t_grid,
                        t_grid / o.steps, o.reserve > 0.0 ? o.reserve : reserve,
                        o.reserve > 0.0 ? "--reserve" : "the initial design's landing fuel on this grid");
        }
    }
    if (rc == MST_STUDY_OK && make_plan(&o, obj, n_obj, work, accuracy, payload_range, profiles, &plan) != 0) {
        fprintf(stderr, "aerocosim study: too many tasks\n");
        rc = 1;
    }
    if (rc == MST_STUDY_OK) {
        if (rank == 0)
            fprintf(stderr, "study: %d tasks, %d objectives, %d rank(s) x %d process(es); work in %s\n", plan.n, n_obj,
                    size, o.jobs, work);
        rc = mst_study_run(&plan, o.jobs, rank, size, mpi_barrier);
    }
    if (rank == 0 && (rc == MST_STUDY_OK || rc == MST_STUDY_FAILED)) {
        clock_gettime(CLOCK_MONOTONIC, &t1);
        char cmdline[4096];
        size_t l = (size_t)snprintf(cmdline, sizeof cmdline, "aerocosim");
        for (int i = 0; i < argc && l < sizeof cmdline; ++i)
            l += (size_t)snprintf(cmdline + l, sizeof cmdline - l, " %s", argv[i]);
        mst_study_report_in in = {o.c.case_dir, out, work, obj, n_obj, &plan,
                                  (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec), size,
                                  o.jobs, cmdline, profiles};
        if (mst_study_report_write(&in, err, sizeof err) != 0) {
            fprintf(stderr, "aerocosim study: %s\naerocosim study: nothing written to %s\n", err, out);
            rc = MST_STUDY_FAILED;
        } else
            fprintf(stderr, "study: results in %s/ (%s)\n", out,
                    rc == MST_STUDY_OK ? "every task succeeded" : "SOME TASKS FAILED: see report.html");
    } else if (rank == 0 && rc == MST_STUDY_INTERRUPTED)
        fprintf(stderr, "aerocosim study: interrupted; the finished tasks and checkpoints are in %s: continue with "
                        "--resume\n",
                work);
    rc = mst_study_mpi_max(rc); /* every rank reports the worst outcome of all */
    mst_study_mpi_finalize();
    return rc;
}
