/* mst_cmd_common.c: option parsing, logging and opening for the coupled commands. */
#include "mst_cmd_common.h"

#include "mst_design.h"

#include <dirent.h>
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

int mst_cmd_open(const mst_cmd_opts *o, mst_case **c, mst_system **s)
{
    char err[4096];
    *s = NULL;
    *c = mst_case_load(o->case_dir, err, sizeof err);
    if (!*c) {
        fprintf(stderr, "aerocosim: %s\n", err);
        return 1;
    }
    mst_callbacks cb = {mst_cmd_log, (void *)&o->verbose, 0}; /* o outlives the system */
    *s = mst_system_open(*c, o->fmu_dir, &cb, err, sizeof err);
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

double mst_cmd_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int mst_cmd_rmdir_flat(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) return -1;
    struct dirent *e;
    char path[4096];
    while ((e = readdir(d)) != NULL) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        unlink(path);
    }
    closedir(d);
    return rmdir(dir);
}
