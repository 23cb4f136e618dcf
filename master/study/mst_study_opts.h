/* mst_study_opts.h: the options of the study commands (payload-range, study) and opening their case. */
#ifndef MST_STUDY_OPTS_H
#define MST_STUDY_OPTS_H

#include <stddef.h>

#include "mst_cmd_common.h"
#include "mst_mission.h"
#include "mst_mission_program.h"

#define MST_STUDY_MAX_OBJ 16

typedef struct mst_study_opts {
    mst_cmd_opts c;             /* case, --out, --fmu-dir, --verbose */
    const char *design;         /* --design FILE or NULL */
    mst_mission_scheme scheme;  /* --scheme (default simpson, as `aerocosim mission`) */
    int steps;                  /* --steps (default 100) */
    /* study only */
    int jobs;                   /* --jobs N local processes (default 1) */
    int resume;                 /* --resume */
    int max_iter;               /* --max-iter N per optimisation (0: the optimiser's default) */
    const char *load_cases;     /* --load-cases LC01,LC05: the optimisations' and designs' load cases (all) */
    int n_obj;                  /* --objectives a,b,c (default every objective of SPEC.md) */
    const char *obj[MST_STUDY_MAX_OBJ];
    char obj_buf[512];
    double reserve;             /* --reserve KG: the minimum landing fuel instead of the case's (0: the case's) */
    char grid_t_est[40];        /* the study's mission grid (mst_study_grid) as --mission-t-est's value */
    char grid_reserve[40];      /* the study's reserve on that grid (mst_study_grid) as --reserve's value */
} mst_study_opts;

/* Parses argv; with study == 0 the study-only options are refused. Returns 0, 1 after --help (printed),
 * or 2 after a usage error (printed, with help). */
int mst_study_opts_parse_any(int argc, char **argv, mst_study_opts *o, void (*help)(void), int study);
#define mst_study_opts_parse(argc, argv, o, help) mst_study_opts_parse_any(argc, argv, o, help, 0)

/* out/<last component of case_dir>-<what> into buf. */
const char *mst_study_default_out(const char *case_dir, const char *what, char *buf, size_t len);

/* Loads the case, opens its system, applies --design to Structure, reads the case's mission program.
 * 0, or -1 with err (the caller frees c and s whatever happens). */
int mst_study_open(const mst_study_opts *o, mst_case **c, mst_system **s, mst_mission_program *prog, char *err,
                   size_t err_len);

/* "euler", "heun", "simpson" -> scheme; -1 if none of them. */
int mst_study_scheme_parse(const char *name, mst_mission_scheme *s);
const char *mst_study_scheme_name(mst_mission_scheme s);

#endif
