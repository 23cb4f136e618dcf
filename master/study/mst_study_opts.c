/* mst_study_opts.c: option parsing and case opening for payload-range and study. */
#include "mst_study_opts.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mst_design.h"

#ifndef MST_DEFAULT_FMU_DIR
#define MST_DEFAULT_FMU_DIR "fmus"
#endif

int mst_study_scheme_parse(const char *name, mst_mission_scheme *s)
{
    if (!strcmp(name, "euler"))
        *s = MST_MISSION_EULER;
    else if (!strcmp(name, "heun"))
        *s = MST_MISSION_HEUN;
    else if (!strcmp(name, "simpson"))
        *s = MST_MISSION_SIMPSON;
    else
        return -1;
    return 0;
}

const char *mst_study_scheme_name(mst_mission_scheme s)
{
    return s == MST_MISSION_HEUN ? "heun" : s == MST_MISSION_SIMPSON ? "simpson" : "euler";
}

static int int_arg(const char *cmd, const char *opt, const char *v, long lo, long hi, int *out)
{
    char *end = NULL;
    long x = strtol(v, &end, 10);
    if (!end || *end || x < lo || x > hi) {
        fprintf(stderr, "aerocosim %s: %s \"%s\": must be an integer in %ld..%ld\n", cmd, opt, v, lo, hi);
        return -1;
    }
    *out = (int)x;
    return 0;
}

int mst_study_opts_parse_any(int argc, char **argv, mst_study_opts *o, void (*help)(void), int study)
{
    memset(o, 0, sizeof *o);
    o->scheme = MST_MISSION_SIMPSON;
    o->steps = 100;
    o->jobs = 1;
    const char *cmd = argv[0];
    for (int i = 1; i < argc; ++i) {
        const char *a = argv[i];
        const int has = i + 1 < argc;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            help();
            return 1;
        } else if (!strcmp(a, "--out") && has)
            o->c.out_dir = argv[++i];
        else if (!strcmp(a, "--fmu-dir") && has)
            o->c.fmu_dir = argv[++i];
        else if (!strcmp(a, "--design") && has)
            o->design = argv[++i];
        else if (!strcmp(a, "--verbose"))
            o->c.verbose = 1;
        else if (!strcmp(a, "--scheme") && has) {
            if (mst_study_scheme_parse(argv[++i], &o->scheme) != 0) {
                fprintf(stderr, "aerocosim %s: --scheme \"%s\": must be euler, heun or simpson\n", cmd, argv[i]);
                return 2;
            }
        } else if (!strcmp(a, "--steps") && has) {
            if (int_arg(cmd, a, argv[++i], 1, 1000000, &o->steps) != 0)
                return 2;
        } else if (study && !strcmp(a, "--jobs") && has) {
            if (int_arg(cmd, a, argv[++i], 1, 256, &o->jobs) != 0)
                return 2;
        } else if (study && !strcmp(a, "--max-iter") && has) {
            if (int_arg(cmd, a, argv[++i], 1, 100000, &o->max_iter) != 0)
                return 2;
        } else if (!strcmp(a, "--reserve") && has) {
            if (mst_cmd_real_arg(cmd, a, argv[++i], 0.0, 1e6, "a fuel mass in kg, > 0", &o->reserve) != 0)
                return 2;
        } else if (!strcmp(a, "--load-cases") && has)
            o->load_cases = argv[++i];
        else if (study && !strcmp(a, "--resume"))
            o->resume = 1;
        else if (study && !strcmp(a, "--objectives") && has) {
            snprintf(o->obj_buf, sizeof o->obj_buf, "%s", argv[++i]);
            o->n_obj = 0;
            for (char *t = strtok(o->obj_buf, ","); t; t = strtok(NULL, ",")) {
                if (o->n_obj == MST_STUDY_MAX_OBJ) {
                    fprintf(stderr, "aerocosim %s: --objectives: at most %d\n", cmd, MST_STUDY_MAX_OBJ);
                    return 2;
                }
                o->obj[o->n_obj++] = t;
            }
            if (o->n_obj == 0) {
                fprintf(stderr, "aerocosim %s: --objectives \"%s\": empty list\n", cmd, argv[i]);
                return 2;
            }
        } else if (a[0] != '-' && !o->c.case_dir)
            o->c.case_dir = a;
        else {
            fprintf(stderr, "aerocosim %s: unexpected argument \"%s\"\n", cmd, a);
            help();
            return 2;
        }
    }
    if (!o->c.case_dir) {
        fprintf(stderr, "aerocosim %s: missing the case directory\n", cmd);
        help();
        return 2;
    }
    if (!o->c.fmu_dir)
        o->c.fmu_dir = getenv("AEROCOSIM_FMU_DIR");
    if (!o->c.fmu_dir)
        o->c.fmu_dir = MST_DEFAULT_FMU_DIR;
    return 0;
}

const char *mst_study_default_out(const char *case_dir, const char *what, char *buf, size_t len)
{
    char tmp[2048];
    snprintf(tmp, sizeof tmp, "%s", case_dir);
    size_t l = strlen(tmp);
    while (l > 1 && tmp[l - 1] == '/')
        tmp[--l] = '\0';
    const char *base = strrchr(tmp, '/');
    snprintf(buf, len, "out/%s-%s", base ? base + 1 : tmp, what);
    return buf;
}

int mst_study_open(const mst_study_opts *o, mst_case **c, mst_system **s, mst_mission_program *prog, char *err,
                   size_t err_len)
{
    *c = mst_case_load(o->c.case_dir, err, err_len);
    if (!*c)
        return -1;
    const char *mfile = mst_case_mission_file(*c);
    if (!mfile) {
        snprintf(err, err_len, "%s: the case names no mission file", mst_case_file(*c));
        return -1;
    }
    if (mst_mission_program_load(mfile, prog, err, err_len) != 0 || mst_mission_program_set_reserve(prog, o->reserve))
        return -1;
    mst_callbacks cb = {mst_cmd_log, (void *)&o->c.verbose, 0}; /* o outlives the system */
    *s = mst_system_open(*c, o->c.fmu_dir, &cb, err, err_len);
    if (!*s)
        return -1;
    if (o->design && mst_design_apply_file(*s, o->design, err, err_len) != 0)
        return -1;
    return 0;
}
