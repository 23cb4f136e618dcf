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

/* Seconds of a monotonic clock. */
double mst_cmd_now(void);

/* Removes a directory holding only plain files (results written by these commands). */
int mst_cmd_rmdir_flat(const char *dir);

#endif
