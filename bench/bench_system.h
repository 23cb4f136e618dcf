/* bench_system.h: what the coupled benchmarks share: the default case and FMU folders, a logger that prints
 * the units' errors only, and the case with its mission program and its system opened in one call. */
#ifndef BENCH_SYSTEM_H
#define BENCH_SYSTEM_H

#include <stdio.h>

#include "fmi2_types.h"
#include "mst_mission_program.h"
#include "mst_system.h"

#ifndef BENCH_CASE
#define BENCH_CASE "cases/a320"
#endif
#ifndef BENCH_FMU_DIR
#define BENCH_FMU_DIR "fmus"
#endif

static inline void bench_quiet(void *user, const char *instance, int status, const char *category,
                               const char *message)
{
    (void)user;
    (void)category;
    if (status >= fmi2Error)
        fprintf(stderr, "[%s] %s\n", instance, message);
}

/* Opens case_dir's case, its mission program (into *prog, unless prog is NULL) and the system of its FMUs
 * from fmu_dir with bench_quiet. Returns 0, or 1 with the message on stderr and nothing left open. */
static inline int bench_open(const char *case_dir, const char *fmu_dir, mst_case **c, mst_mission_program *prog,
                             mst_system **s)
{
    static const mst_callbacks cb = {bench_quiet, NULL, 0};
    char err[8192];
    *s = NULL;
    *c = mst_case_load(case_dir, err, sizeof err);
    if (*c && (!prog || mst_mission_program_load(mst_case_mission_file(*c), prog, err, sizeof err) == 0) &&
        (*s = mst_system_open(*c, fmu_dir, &cb, err, sizeof err)) != NULL)
        return 0;
    fprintf(stderr, "%s\n", err);
    mst_case_free(c);
    return 1;
}

#endif
