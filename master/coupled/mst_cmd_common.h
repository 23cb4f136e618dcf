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
    int verbose;
} mst_cmd_opts;

/* Parses "<case dir> [--out DIR] [--fmu-dir DIR] [--verbose]". Returns 0, or 2 after printing usage. */
int mst_cmd_parse(int argc, char **argv, mst_cmd_opts *o, void (*help)(void));

/* Logger for the importer: FMU errors and warnings on stderr (OK/discard only with verbose). */
void mst_cmd_log(void *user, const char *instance, int status, const char *category, const char *message);

/* Loads the case and opens its system; prints the error and returns non-zero on failure. */
int mst_cmd_open(const mst_cmd_opts *o, mst_case **c, mst_system **s);

/* Seconds of a monotonic clock. */
double mst_cmd_now(void);

#endif
