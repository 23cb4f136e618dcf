/* deriv_test.h: what the deriv.* tests share: the quiet logger, a random design direction that keeps a
 * central-difference step inside Structure's declared bounds, tight point settings. */
#ifndef DERIV_TEST_H
#define DERIV_TEST_H

#include <stdio.h>

#include "mst_deriv_jac.h"
#include "test_util.h"

static inline void deriv_quiet_log(void *user, const char *instance, int status, const char *category,
                                   const char *message)
{
    (void)user;
    (void)category;
    if (status >= 3) fprintf(stderr, "[%s] %s\n", instance, message);
}

/* Loads the case and opens its system with the quiet logger; 0, or -1 after a failed check (both NULL). */
static inline int deriv_open(const char *case_dir, const char *fmu_dir, mst_case **c, mst_system **s)
{
    char err[4096];
    static mst_callbacks cb = {deriv_quiet_log, NULL, 0};
    *s = NULL;
    *c = mst_case_load(case_dir, err, sizeof err);
    CHECK(*c != NULL, err);
    if (!*c) return -1;
    *s = mst_system_open(*c, fmu_dir, &cb, err, sizeof err);
    CHECK(*s != NULL, err);
    if (*s) return 0;
    mst_case_free(c);
    return -1;
}

/* Moves a design off its bounds: x_k at least 1.05 x its lower bound and at most 0.95 x its upper one, so
 * central differences with relative steps up to 1e-2 stay feasible. */
static inline void deriv_interior_design(mst_system *s, double *x, size_t nx)
{
    const mst_md *md = mst_fmu_md(mst_system_unit(s, MST_ROLE_STRUCTURE));
    char name[32];
    for (size_t k = 0; k < nx; ++k) {
        snprintf(name, sizeof name, "x[%zu]", k);
        const long i = mst_md_find(md, name);
        if (i < 0) continue;
        if (md->vars[i].has_min && x[k] < 1.05 * md->vars[i].min) x[k] = 1.05 * md->vars[i].min;
        if (md->vars[i].has_max && x[k] > 0.95 * md->vars[i].max) x[k] = 0.95 * md->vars[i].max;
    }
}

/* dx_k = x_k r_k, r_k uniform in [-1, 1): every variable moves, each on its own scale. */
static inline void deriv_random_direction(const double *x, double *dx, size_t nx, unsigned long long *seed)
{
    for (size_t k = 0; k < nx; ++k) dx[k] = x[k] * test_rand(seed);
}

/* The point settings of the derivative tests: far tighter than the case's, so central differences of the
 * converged analysis carry ~1e-12 relative noise. */
static inline void deriv_tight_settings(mst_point_settings *set)
{
    mst_point_settings_default(set);
    set->fsi_tol = 1e-13;
    set->trim_tol = 1e-13;
    set->fsi_max_iter = 200;
}

#endif
