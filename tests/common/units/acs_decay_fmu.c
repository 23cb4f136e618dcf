/* acs_decay_fmu.c: FMI adapter of the AcsDecay test unit (variables, derivatives, dependencies). */
#include <stddef.h>

#include "acs_decay.h"
#include "fmu_unit.h"

enum { VR_K, VR_X0, VR_U, VR_X, VR_Y, VR_TAU, VR_N, VR_FROZEN, VR_COUNT };

static int decay_describe(fmu_vars *v)
{
    fmu_add_real(v, "k", offsetof(acs_decay_state, k), FMU_PARAMETER, FMU_TUNABLE, FMU_EXACT, 0.5, "1/s",
                 "decay rate");
    fmu_set_range(v, VR_K, 1e-6, 1e6);
    fmu_add_real(v, "x0", offsetof(acs_decay_state, x0), FMU_PARAMETER, FMU_FIXED, FMU_EXACT, 1.0, NULL,
                 "initial value of x");
    fmu_set_range(v, VR_X0, -1e3, 1e3);
    fmu_add_real(v, "u", offsetof(acs_decay_state, u), FMU_INPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, 0.0, NULL,
                 "forcing, held over a step");
    fmu_add_real(v, "x", offsetof(acs_decay_state, x), FMU_OUTPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, 0.0, NULL,
                 "state: x' = -k x + u");
    fmu_add_real(v, "y", offsetof(acs_decay_state, y), FMU_OUTPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, 0.0, NULL,
                 "y = 2 x + u (direct feedthrough)");
    fmu_add_real(v, "tau", offsetof(acs_decay_state, tau), FMU_CALCULATED_PARAMETER, FMU_TUNABLE,
                 FMU_INITIAL_DEFAULT, 0.0, "s", "time constant 1/k");
    fmu_add_integer(v, "n_steps", offsetof(acs_decay_state, n_steps), FMU_OUTPUT, FMU_DISCRETE, FMU_INITIAL_DEFAULT,
                    0, "number of steps taken");
    fmu_add_boolean(v, "frozen", offsetof(acs_decay_state, frozen), FMU_PARAMETER, FMU_TUNABLE, FMU_EXACT, 0,
                    "hold x constant over steps");
    return fmu_vars_count(v) == VR_COUNT ? 0 : -1;
}

static fmu_status decay_calculate(void *state, void *work, const fmu_env *env)
{
    (void)work, (void)env;
    acs_decay_calculate(state);
    return FMU_OK;
}

static fmu_status decay_do_step(void *state, void *work, double t, double h, const fmu_env *env)
{
    (void)work, (void)t;
    acs_decay_step(state, h);
    fmu_log(env, FMU_OK, "logDecay", "step to t = %.17g, x = %.17g", t + h, ((acs_decay_state *)state)->x);
    return FMU_OK;
}

/* dy/du = 1 (y = 2 x + u), dx/du = 0 (x is a state: it responds to u only through a step). */
static fmu_status decay_dirder(void *state, void *work, const size_t *unknown, size_t n_unknown, const size_t *known,
                               size_t n_known, const double *dv_known, double *dv_unknown, const fmu_env *env)
{
    (void)state, (void)work, (void)env;
    for (size_t i = 0; i < n_unknown; ++i) {
        dv_unknown[i] = 0.0;
        if (unknown[i] == VR_Y)
            for (size_t j = 0; j < n_known; ++j)
                if (known[j] == VR_U)
                    dv_unknown[i] += dv_known[j];
    }
    return FMU_OK;
}

static int decay_depends(const fmu_vars *vars, size_t output_vr, size_t input_vr)
{
    (void)vars;
    return output_vr == VR_Y && input_vr == VR_U;
}

static const char *const decay_categories[] = {"logDecay", NULL};

const fmu_unit fmu_this_unit = {
    .model_identifier = "AcsDecay",
    .model_name = "AcsDecay",
    .description = "Test unit: x' = -k x + u integrated exactly per step, y = 2 x + u",
    .state_size = sizeof(acs_decay_state),
    .can_handle_variable_step = 1,
    .default_start = 0.0,
    .default_stop = 10.0,
    .default_step = 0.1,
    .log_categories = decay_categories,
    .describe = decay_describe,
    .calculate = decay_calculate,
    .do_step = decay_do_step,
    .directional_derivative = decay_dirder,
    .depends = decay_depends,
};
