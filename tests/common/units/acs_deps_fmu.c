/* acs_deps_fmu.c: AcsDeps test unit, a 2x2 linear solve through LAPACK so that the FMU needs non-system
 * shared libraries (liblapack -> libblas -> libgfortran -> libquadmath) that packaging must bundle.
 *
 *   [2 1; 1 3] [x1; x2] = [a; 1]   =>   x1 = (3a - 1)/5,  x2 = (2 - a)/5,  dx1/da = 3/5, dx2/da = -1/5.
 * Core and adapter share this one file: the unit exists only to test packaging.
 */
#include <stddef.h>

#include "fmu_unit.h"

/* LAPACK (Fortran) prototype, declared here as the working agreement asks. */
extern void dgesv_(const int *n, const int *nrhs, double *a, const int *lda, int *ipiv, double *b, const int *ldb,
                   int *info);

typedef struct acs_deps_state {
    double a;      /* input */
    double x1, x2; /* outputs */
} acs_deps_state;

enum { VR_A, VR_X1, VR_X2 };

static int deps_describe(fmu_vars *v)
{
    fmu_add_real(v, "a", offsetof(acs_deps_state, a), FMU_INPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, 1.0, NULL,
                 "right-hand side of the first equation");
    fmu_add_real(v, "x1", offsetof(acs_deps_state, x1), FMU_OUTPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, 0.0, NULL,
                 "first unknown");
    fmu_add_real(v, "x2", offsetof(acs_deps_state, x2), FMU_OUTPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, 0.0, NULL,
                 "second unknown");
    return 0;
}

static fmu_status deps_calculate(void *state, void *work, const fmu_env *env)
{
    (void)work;
    acs_deps_state *s = state;
    double m[4] = {2.0, 1.0, 1.0, 3.0}, b[2] = {s->a, 1.0}; /* column-major, symmetric anyway */
    int n = 2, nrhs = 1, ipiv[2], info = 0;
    dgesv_(&n, &nrhs, m, &n, ipiv, b, &n, &info);
    if (info != 0) {
        fmu_log(env, FMU_ERROR, "logStatusError", "dgesv info = %d", info);
        return FMU_ERROR;
    }
    s->x1 = b[0];
    s->x2 = b[1];
    return FMU_OK;
}

static fmu_status deps_dirder(void *state, void *work, const size_t *unknown, size_t n_unknown, const size_t *known,
                              size_t n_known, const double *dv_known, double *dv_unknown, const fmu_env *env)
{
    (void)state, (void)work, (void)env;
    for (size_t i = 0; i < n_unknown; ++i) {
        double g = unknown[i] == VR_X1 ? 0.6 : -0.2;
        dv_unknown[i] = 0.0;
        for (size_t j = 0; j < n_known; ++j)
            if (known[j] == VR_A)
                dv_unknown[i] += g * dv_known[j];
    }
    return FMU_OK;
}

static int deps_depends(const fmu_vars *vars, size_t output_vr, size_t input_vr)
{
    (void)vars, (void)output_vr;
    return input_vr == VR_A;
}

const fmu_unit fmu_this_unit = {
    .model_identifier = "AcsDeps",
    .model_name = "AcsDeps",
    .description = "Packaging test unit: a 2x2 LAPACK solve, so the FMU bundles liblapack and its dependencies",
    .state_size = sizeof(acs_deps_state),
    .can_handle_variable_step = 0,
    .default_start = 0.0,
    .default_stop = 1.0,
    .default_step = 0.25,
    .describe = deps_describe,
    .calculate = deps_calculate,
    .directional_derivative = deps_dirder,
    .depends = deps_depends,
};
