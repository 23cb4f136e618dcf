/* acs_fail_fmu.c: AcsFail test unit, fails on demand so the layer's error paths can be tested.
 *
 * Integer parameter `mode` (tunable): 0 all well; 1 calculate returns FMU_ERROR; 2 do_step FMU_DISCARD;
 * 3 do_step FMU_ERROR; 4 directional_derivative FMU_ERROR; 5 calculate FMU_FATAL; 6 calculate FMU_WARNING;
 * 7 do_step FMU_ERROR from t = 0.5 on (the sixth of the ten default steps). Built with ACS_FAIL_LATE it is
 * AcsLate, whose default mode is 7: its DefaultExperiment fails late with default start values, as Mission's
 * once did at t = 540 s, which a checker that simulates only the first steps does not see.
 * Output y = g u, where the gain g is read at instantiation from <resources>/acs_fail_gain.txt (packaged
 * with RESOURCES; 3.5) or is 3 when that file is absent: this tests resource packaging and the decoded
 * resource path end to end. `restored` counts state_restored calls (incremented after the state bytes were replaced,
 * so after a rollback it is the saved count + 1). work_create fails when the instance is named
 * "fail_work"; the work block (a heap counter) is freed by work_free, which valgrind checks.
 */
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmu_unit.h"

#ifdef ACS_FAIL_LATE
#define ACS_FAIL_ID "AcsLate"
#define ACS_FAIL_MODE0 7
#else
#define ACS_FAIL_ID "AcsFail"
#define ACS_FAIL_MODE0 0
#endif

typedef struct acs_fail_state {
    double u;     /* input */
    double y;     /* output 3 u */
    int mode;     /* parameter */
    int restored; /* output: state_restored calls */
} acs_fail_state;

enum { VR_U, VR_Y, VR_MODE, VR_RESTORED };

typedef struct acs_fail_work {
    long n_calculate;
    double gain; /* from the resources, see above */
} acs_fail_work;

static int fail_describe(fmu_vars *v)
{
    fmu_add_real(v, "u", offsetof(acs_fail_state, u), FMU_INPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, 1.0, NULL, NULL);
    fmu_add_real(v, "y", offsetof(acs_fail_state, y), FMU_OUTPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, 0.0, NULL, NULL);
    fmu_add_integer(v, "mode", offsetof(acs_fail_state, mode), FMU_PARAMETER, FMU_TUNABLE, FMU_EXACT, ACS_FAIL_MODE0,
                    "failure to inject (see acs_fail_fmu.c)");
    fmu_set_range(v, VR_MODE, 0, 7);
    fmu_add_integer(v, "restored", offsetof(acs_fail_state, restored), FMU_OUTPUT, FMU_DISCRETE, FMU_INITIAL_DEFAULT,
                    0, "state_restored calls");
    return 0;
}

static int fail_work_create(void **work, void *state, const fmu_env *env)
{
    (void)state;
    if (strcmp(env->instance_name, "fail_work") == 0) {
        fmu_log(env, FMU_ERROR, "logStatusError", "work_create refused for instance '%s'", env->instance_name);
        return -1;
    }
    acs_fail_work *w = calloc(1, sizeof *w);
    if (!w)
        return -1;
    w->gain = 3.0;
    char path[4096];
    snprintf(path, sizeof path, "%s/acs_fail_gain.txt", env->resource_dir);
    FILE *f = env->resource_dir[0] ? fopen(path, "r") : NULL;
    if (f) {
        if (fscanf(f, "%lf", &w->gain) != 1)
            w->gain = -1.0; /* visible to the test as a wrong y */
        fclose(f);
    }
    *work = w;
    return 0;
}

static void fail_work_free(void *work) { free(work); }

static fmu_status fail_calculate(void *state, void *work, const fmu_env *env)
{
    acs_fail_state *s = state;
    acs_fail_work *w = work;
    w->n_calculate++;
    if (s->mode == 1) {
        fmu_log(env, FMU_ERROR, "logStatusError", "calculate: injected error");
        return FMU_ERROR;
    }
    if (s->mode == 5)
        return FMU_FATAL;
    s->y = w->gain * s->u;
    return s->mode == 6 ? FMU_WARNING : FMU_OK;
}

static fmu_status fail_do_step(void *state, void *work, double t, double h, const fmu_env *env)
{
    (void)work, (void)h;
    acs_fail_state *s = state;
    if (s->mode == 7 && t >= 0.5 - 1e-12) {
        fmu_log(env, FMU_ERROR, "logStatusError", "do_step: injected late error at t = %g", t);
        return FMU_ERROR;
    }
    return s->mode == 2 ? FMU_DISCARD : s->mode == 3 ? FMU_ERROR : FMU_OK;
}

static fmu_status fail_dirder(void *state, void *work, const size_t *unknown, size_t n_unknown, const size_t *known,
                              size_t n_known, const double *dv_known, double *dv_unknown, const fmu_env *env)
{
    (void)env, (void)unknown;
    acs_fail_state *s = state;
    const acs_fail_work *w = work;
    if (s->mode == 4)
        return FMU_ERROR;
    for (size_t i = 0; i < n_unknown; ++i) {
        dv_unknown[i] = 0.0;
        for (size_t j = 0; j < n_known; ++j)
            dv_unknown[i] += known[j] == VR_U ? w->gain * dv_known[j] : 0.0;
    }
    return FMU_OK;
}

static int fail_depends(const fmu_vars *vars, size_t output_vr, size_t input_vr)
{
    (void)vars;
    return output_vr == VR_Y && input_vr == VR_U;
}

static void fail_restored(void *state, void *work)
{
    (void)work;
    ((acs_fail_state *)state)->restored++;
}

const fmu_unit fmu_this_unit = {
    .model_identifier = ACS_FAIL_ID,
    .model_name = ACS_FAIL_ID,
    .description = "Test unit that fails on demand (error paths of the FMI layer)",
    .state_size = sizeof(acs_fail_state),
    .can_handle_variable_step = 1,
    .default_start = 0.0,
    .default_stop = 1.0,
    .default_step = 0.1,
    .describe = fail_describe,
    .work_create = fail_work_create,
    .work_free = fail_work_free,
    .calculate = fail_calculate,
    .do_step = fail_do_step,
    .directional_derivative = fail_dirder,
    .depends = fail_depends,
    .state_restored = fail_restored,
};
