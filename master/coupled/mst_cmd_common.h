/* mst_cmd_common.h: what the coupled commands share: option parsing, the logger, opening case + system. */
#ifndef MST_CMD_COMMON_H
#define MST_CMD_COMMON_H

#include <stddef.h>

#include "mst_case.h"
#include "mst_system.h"

typedef struct mst_cmd_opts {
    const char *case_dir;
    const char *out_dir;   /* NULL: the command's default */
    const char *fmu_dir;   /* --fmu-dir, else $AEROCOSIM_FMU_DIR, else the build's fmus/ directory */
    const char *design;    /* --design FILE (design.json) applied to Structure after opening, or NULL */
    int verbose;
} mst_cmd_opts;

/* Parses "<case dir> [--out DIR] [--fmu-dir DIR] [--design FILE] [--verbose]". Returns 0, or 2 after printing usage. */
int mst_cmd_parse(int argc, char **argv, mst_cmd_opts *o, void (*help)(void));

/* Logger for the importer: FMU errors and warnings on stderr (OK/discard only with verbose). */
void mst_cmd_log(void *user, const char *instance, int status, const char *category, const char *message);

/* Loads the case and opens its system (then applies o->design, if any); prints the error and returns
 * non-zero on failure. */
int mst_cmd_open(const mst_cmd_opts *o, mst_case **c, mst_system **s);

/* Where the case and its FMUs are for a case argument: a case folder as given (fmu_dir unchanged), or an
 * SSP archive (FILE.ssp, master/ssp/mst_ssp.h) unpacked once into a private temporary folder that is
 * removed at exit. The returned strings live until exit. Returns 0, or 1 after printing the error. */
int mst_cmd_case_paths(const char *case_arg, const char *fmu_dir, const char **case_dir, const char **fmu_dir_out);

/* The FMU folder the command's system was opened from (the archive's resources/ for an .ssp). */
const char *mst_cmd_fmu_dir(const mst_cmd_opts *o);

/* A real option value: v parsed whole as a number in (lo, hi] into *out, 0; otherwise prints
 * "aerocosim CMD: OPT \"v\": must be WHAT" and returns -1. */
int mst_cmd_real_arg(const char *cmd, const char *opt, const char *v, double lo, double hi, const char *what,
                     double *out);

/* Seconds of a monotonic clock. */
double mst_cmd_now(void);

/* CPU seconds this process has used (CLOCK_PROCESS_CPUTIME_ID): timings on a shared machine. */
double mst_cmd_cpu_now(void);

#endif
