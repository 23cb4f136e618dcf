/* mst_cmd_common.c: option parsing, logging and opening for the coupled commands. */
#include "mst_cmd_common.h"

#include "mst_design.h"
#include "mst_ssp.h"
#include "mst_unzip.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#ifndef MST_DEFAULT_FMU_DIR
#define MST_DEFAULT_FMU_DIR "fmus"
#endif

int mst_cmd_parse(int argc, char **argv, mst_cmd_opts *o, void (*help)(void))
{
    memset(o, 0, sizeof *o);
    for (int i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            help();
            return 2;
        } else if (strcmp(argv[i], "--out") == 0 && i + 1 < argc)
            o->out_dir = argv[++i];
        else if (strcmp(argv[i], "--fmu-dir") == 0 && i + 1 < argc)
            o->fmu_dir = argv[++i];
        else if (strcmp(argv[i], "--design") == 0 && i + 1 < argc)
            o->design = argv[++i];
        else if (strcmp(argv[i], "--verbose") == 0)
            o->verbose = 1;
        else if (argv[i][0] != '-' && !o->case_dir)
            o->case_dir = argv[i];
        else {
            fprintf(stderr, "aerocosim %s: unexpected argument \"%s\"\n", argv[0], argv[i]);
            help();
            return 2;
        }
    }
    if (!o->case_dir) {
        fprintf(stderr, "aerocosim %s: missing the case directory\n", argv[0]);
        help();
        return 2;
    }
    if (!o->fmu_dir) o->fmu_dir = getenv("AEROCOSIM_FMU_DIR");
    if (!o->fmu_dir) o->fmu_dir = MST_DEFAULT_FMU_DIR;
    return 0;
}

void mst_cmd_log(void *user, const char *instance, int status, const char *category, const char *message)
{
    const int verbose = user ? *(const int *)user : 0;
    static const char *const names[] = {"ok", "warning", "discard", "error", "fatal", "pending"};
    (void)category;
    if (status == 0 && !verbose) return;
    if (status == 2 && !verbose) return;
    fprintf(stderr, "[%s] %s: %s\n", instance ? instance : "-", status >= 0 && status <= 5 ? names[status] : "?", message);
}

/* The archive unpacked by mst_cmd_case_paths (one per process: a command opens one case). */
static struct {
    char *arg, *root, *case_dir, *fmu_dir;
} mst_cmd_ssp;

static void mst_cmd_ssp_cleanup(void)
{
    if (mst_cmd_ssp.root) mst_rmtree(mst_cmd_ssp.root);
    free(mst_cmd_ssp.arg);
    free(mst_cmd_ssp.root);
    free(mst_cmd_ssp.case_dir);
    free(mst_cmd_ssp.fmu_dir);
    memset(&mst_cmd_ssp, 0, sizeof mst_cmd_ssp);
}

int mst_cmd_case_paths(const char *case_arg, const char *fmu_dir, const char **case_dir, const char **fmu_dir_out)
{
    *case_dir = case_arg;
    *fmu_dir_out = fmu_dir;
    if (!mst_ssp_is_archive(case_arg)) return 0;
    if (!mst_cmd_ssp.root || strcmp(mst_cmd_ssp.arg, case_arg) != 0) {
        char err[4096];
        mst_cmd_ssp_cleanup();
        mst_cmd_ssp.root = mst_ssp_unpack(case_arg, &mst_cmd_ssp.case_dir, &mst_cmd_ssp.fmu_dir, err, sizeof err);
        if (!mst_cmd_ssp.root) {
            fprintf(stderr, "aerocosim: %s\n", err);
            return 1;
        }
        mst_cmd_ssp.arg = strdup(case_arg);
        static int registered;
        if (!registered) atexit(mst_cmd_ssp_cleanup);
        registered = 1;
    }
    *case_dir = mst_cmd_ssp.case_dir;
    *fmu_dir_out = mst_cmd_ssp.fmu_dir;
    return 0;
}

const char *mst_cmd_fmu_dir(const mst_cmd_opts *o)
{
    return mst_cmd_ssp.arg && strcmp(mst_cmd_ssp.arg, o->case_dir) == 0 ? mst_cmd_ssp.fmu_dir : o->fmu_dir;
}

int mst_cmd_open(const mst_cmd_opts *o, mst_case **c, mst_system **s)
{
    char err[4096];
    const char *case_dir, *fmu_dir;
    *s = NULL;
    *c = NULL;
    if (mst_cmd_case_paths(o->case_dir, o->fmu_dir, &case_dir, &fmu_dir)) return 1;
    *c = mst_case_load(case_dir, err, sizeof err);
    if (!*c) {
        fprintf(stderr, "aerocosim: %s\n", err);
        return 1;
    }
    mst_callbacks cb = {mst_cmd_log, (void *)&o->verbose, 0}; /* o outlives the system */
    *s = mst_system_open(*c, fmu_dir, &cb, err, sizeof err);
    if (!*s) {
        fprintf(stderr, "aerocosim: %s\n", err);
        mst_case_free(c);
        return 1;
    }
    if (o->design && mst_design_apply_file(*s, o->design, err, sizeof err)) {
        fprintf(stderr, "aerocosim: %s\n", err);
        mst_system_close(s);
        mst_case_free(c);
        return 1;
    }
    return 0;
}

static double cmd_clock(clockid_t id)
{
    struct timespec t;
    clock_gettime(id, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int mst_cmd_real_arg(const char *cmd, const char *opt, const char *v, double lo, double hi, const char *what,
                     double *out)
{
    char *end = NULL;
    const double x = strtod(v, &end);
    if (end == v || !end || *end || !(x > lo) || !(x <= hi)) {
        fprintf(stderr, "aerocosim %s: %s \"%s\": must be %s\n", cmd, opt, v, what);
        return -1;
    }
    *out = x;
    return 0;
}

double mst_cmd_now(void) { return cmd_clock(CLOCK_MONOTONIC); }

double mst_cmd_cpu_now(void) { return cmd_clock(CLOCK_PROCESS_CPUTIME_ID); }
