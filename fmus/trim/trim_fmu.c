/* trim_fmu.c: the Trim.fmu adapter: maps value references to the trim core (trim_core.h); no physics here.
 *
 * Value references: inputs 0..TRIM_N_IN-1 in trim_input order, outputs TRIM_N_IN..TRIM_N_IN+TRIM_N_OUT-1
 * in trim_output order, then the parameters. The unit is static (algebraic): outputs follow from the
 * current parameters and inputs, so do_step is NULL and the shared layer recomputes lazily.
 * Input ranges are enforced by the shared layer on fmi2SetReal; the fuel range is the default case's
 * total tank capacity (18,678 kg); the core also checks against the capacity parameters.
 */
#include <stddef.h>

#include "fmu_unit.h"
#include "trim_core.h"

#define TRIM_VR_OUT0 TRIM_N_IN
#define TRIM_VR_PAR0 (TRIM_N_IN + TRIM_N_OUT)

typedef struct trim_fmu_state {
    double in[TRIM_N_IN];   /* inputs, units of trim_input */
    double out[TRIM_N_OUT]; /* outputs, units of trim_output */
    trim_params par;        /* parameters (doubles only: POD) */
} trim_fmu_state;

typedef struct trim_var_info {
    const char *unit;
    const char *display; /* NULL: none */
    const char *description;
} trim_var_info;

static const trim_var_info trim_in_info[TRIM_N_IN] = {
    {"N", "kN", "aerodynamic lift, normal to the flight path"},
    {"N", "kN", "aerodynamic drag, along the flight path (rearward)"},
    {"N.m", "kN.m", "aerodynamic pitching moment about the reference point (x_ref, z_ref), nose up"},
    {"N", "kN", "total thrust of all engines, along the engine axis"},
    {"rad", "deg", "angle of attack of the body x axis"},
    {"kg", NULL, "payload mass"},
    {"kg", NULL, "total fuel mass (wing tanks filled first, centre tank burned first)"},
    {"kg", NULL, "half-wing structural (box) mass from the structure unit"},
    {"rad", "deg", "flight path angle, + climbing"},
    {"m/s2", NULL, "acceleration along the flight path"},
    {"1", NULL, "load factor demand normal to the path (steady flight: cos(gamma); pull-up e.g. 2.5)"},
};

static const trim_var_info trim_out_info[TRIM_N_OUT] = {
    {"kg", "t", "total mass"},
    {"m", NULL, "centre of gravity x (aft from the nose)"},
    {"m", NULL, "centre of gravity z (up from the fuselage axis)"},
    {"N", "kN", "force residual normal to the path: lift + thrust sin(alpha + tilt) - nz m g (0 when trimmed)"},
    {"N.m", "kN.m", "pitching moment about the centre of gravity, nose up (0 when trimmed)"},
    {"N", "kN", "thrust along the engine axis that balances the forces along the path"},
    {"kg", NULL, "fuel in the wing tank of one side (the structure unit's fuel_wing)"},
    {"kg", NULL, "fuel in the centre tank"},
};

/* Range of each input (the shared layer rejects sets outside). */
static const double trim_in_min[TRIM_N_IN] = {-1e8, -1e7, -1e9, -1e7, -1.5, 0.0, 0.0, 0.0, -1.5, -100.0, -10.0};
static const double trim_in_max[TRIM_N_IN] = {1e8, 1e7, 1e9, 1e7, 1.5, 1e6, 18678.0, 1e6, 1.5, 100.0, 10.0};

typedef struct trim_par_info {
    const char *name;
    size_t offset;
    const char *unit;
    const char *description;
} trim_par_info;

#define TRIM_PAR(field, name, unit, desc) {name, offsetof(trim_fmu_state, par.field), unit, desc}
static const trim_par_info trim_par_table[] = {
    TRIM_PAR(m_owe_ref, "m_owe_ref", "kg", "operating empty mass of the initial design (SPEC.md Table 1)"),
    TRIM_PAR(x_owe, "x_owe", "m", "OWE centre of gravity x (25 % MAC, A320.md)"),
    TRIM_PAR(z_owe, "z_owe", "m", "OWE centre of gravity z (assumed on the fuselage axis)"),
    TRIM_PAR(x_pay, "x_payload", "m", "payload centre of gravity x (27 % MAC, A320.md)"),
    TRIM_PAR(z_pay, "z_payload", "m", "payload centre of gravity z (cabin and hold, estimate)"),
    TRIM_PAR(m_ct_max, "m_centre_tank_max", "kg", "centre tank capacity (A320.md)"),
    TRIM_PAR(x_ct, "x_centre_tank", "m", "centre tank fuel centroid x (A320.md)"),
    TRIM_PAR(z_ct, "z_centre_tank", "m", "centre tank fuel centroid z (centreline chord plane)"),
    TRIM_PAR(m_wt_max, "m_wing_tank_max", "kg", "wing tank capacity per side (A320.md)"),
    TRIM_PAR(x_wt, "x_wing_tank", "m", "wing tank centroid x (box volume between spars, y 1.98..13.5 m)"),
    TRIM_PAR(z_wt, "z_wing_tank", "m", "wing tank centroid z (box volume between spars, y 1.98..13.5 m)"),
    TRIM_PAR(m_wing_half_ref, "m_wing_half_ref", "kg", "half-wing structural mass of the initial design"),
    TRIM_PAR(x_wing, "x_wing_box", "m", "wing-box centroid x, where a change of box mass sits"),
    TRIM_PAR(z_wing, "z_wing_box", "m", "wing-box centroid z"),
    TRIM_PAR(x_thrust, "x_thrust", "m", "thrust point x (A320.md)"),
    TRIM_PAR(z_thrust, "z_thrust", "m", "thrust point z (A320.md)"),
    TRIM_PAR(tilt, "tilt", "rad", "engine axis inclination, + thrust line tilted up at the front"),
    TRIM_PAR(x_ref, "x_ref", "m", "aerodynamic moment reference point x (25 % MAC, A320.md)"),
    TRIM_PAR(z_ref, "z_ref", "m", "aerodynamic moment reference point z"),
    TRIM_PAR(g, "g", "m/s2", "gravitational acceleration (standard gravity)"),
};
#define TRIM_N_PAR (sizeof trim_par_table / sizeof trim_par_table[0])

static int trim_describe(fmu_vars *v)
{
    trim_fmu_state d; /* start values */
    trim_params_a320(&d.par);
    for (int i = 0; i < TRIM_N_IN; ++i) d.in[i] = 0.0;
    d.in[TRIM_IN_NZ] = 1.0;
    d.in[TRIM_IN_M_WING_HALF] = d.par.m_wing_half_ref;

    for (int i = 0; i < TRIM_N_IN; ++i) {
        const size_t vr = fmu_add_real(v, trim_input_name(i), offsetof(trim_fmu_state, in) + (size_t)i * sizeof(double),
                                       FMU_INPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, d.in[i], trim_in_info[i].unit,
                                       trim_in_info[i].description);
        if (vr != (size_t)i) return -1;
        fmu_set_range(v, vr, trim_in_min[i], trim_in_max[i]);
        if (trim_in_info[i].display) fmu_set_display_unit(v, vr, trim_in_info[i].display);
    }
    for (int o = 0; o < TRIM_N_OUT; ++o) {
        const size_t vr = fmu_add_real(v, trim_output_name(o), offsetof(trim_fmu_state, out) + (size_t)o * sizeof(double),
                                       FMU_OUTPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, 0.0, trim_out_info[o].unit,
                                       trim_out_info[o].description);
        if (vr != (size_t)(TRIM_VR_OUT0 + o)) return -1;
        if (trim_out_info[o].display) fmu_set_display_unit(v, vr, trim_out_info[o].display);
    }
    for (size_t k = 0; k < TRIM_N_PAR; ++k) {
        const trim_par_info *p = &trim_par_table[k];
        const double start = *(const double *)((const char *)&d + p->offset);
        const size_t vr = fmu_add_real(v, p->name, p->offset, FMU_PARAMETER, FMU_FIXED, FMU_EXACT, start, p->unit,
                                       p->description);
        if (vr != TRIM_VR_PAR0 + k) return -1;
        if (p->offset == offsetof(trim_fmu_state, par.tilt)) {
            fmu_set_range(v, vr, -0.5, 0.5);
            fmu_set_display_unit(v, vr, "deg");
        }
        /* g: standard gravity 9.80665 (CGPM 1901); the range covers every place on Earth's surface and in
         * the flight envelope (9.76..9.84 m/s2, WGS-84 normal gravity) with margin; 0 or 1e308 is nonsense */
        if (p->offset == offsetof(trim_fmu_state, par.g))
            fmu_set_range(v, vr, 9.0, 10.5);
    }
    return 0;
}

static fmu_status trim_calculate(void *state, void *work, const fmu_env *env)
{
    (void)work;
    trim_fmu_state *s = state;
    char err[256];
    if (trim_eval(&s->par, s->in, s->out, NULL, err, sizeof err) != 0) {
        fmu_log(env, FMU_ERROR, "logStatusError", "%s", err);
        return FMU_ERROR;
    }
    return FMU_OK;
}

static fmu_status trim_directional_derivative(void *state, void *work, const size_t *unknown, size_t n_unknown,
                                              const size_t *known, size_t n_known, const double *dv_known,
                                              double *dv_unknown, const fmu_env *env)
{
    (void)work;
    trim_fmu_state *s = state;
    double out[TRIM_N_OUT], jac[TRIM_N_OUT][TRIM_N_IN];
    char err[256];
    if (trim_eval(&s->par, s->in, out, jac, err, sizeof err) != 0) {
        fmu_log(env, FMU_ERROR, "logStatusError", "%s", err);
        return FMU_ERROR;
    }
    for (size_t i = 0; i < n_unknown; ++i) {
        if (unknown[i] < TRIM_VR_OUT0 || unknown[i] >= TRIM_VR_PAR0) {
            fmu_log(env, FMU_ERROR, "logStatusError", "Trim: value reference %zu is not an output", unknown[i]);
            return FMU_ERROR;
        }
        const size_t o = unknown[i] - TRIM_VR_OUT0;
        double acc = 0.0;
        for (size_t j = 0; j < n_known; ++j) {
            if (known[j] >= TRIM_N_IN) {
                fmu_log(env, FMU_ERROR, "logStatusError", "Trim: value reference %zu is not an input", known[j]);
                return FMU_ERROR;
            }
            acc += jac[o][known[j]] * dv_known[j];
        }
        dv_unknown[i] = acc;
    }
    return FMU_OK;
}

static int trim_fmu_depends(const fmu_vars *vars, size_t output_vr, size_t input_vr)
{
    (void)vars;
    if (output_vr < TRIM_VR_OUT0 || output_vr >= TRIM_VR_PAR0 || input_vr >= TRIM_N_IN) return 0;
    return trim_depends((int)(output_vr - TRIM_VR_OUT0), (int)input_vr);
}

const fmu_unit fmu_this_unit = {
    .model_identifier = "Trim",
    .model_name = "aerocosim Trim",
    .description = "Mass and balance and longitudinal force and moment sums of an A320-class aircraft: total "
                   "mass, centre of gravity, normal-force and pitching-moment residuals, thrust required",
    .state_size = sizeof(trim_fmu_state),
    .can_handle_variable_step = 1,
    .default_start = 0.0,
    .default_stop = 1.0,
    .default_step = 1.0,
    .log_categories = NULL,
    .describe = trim_describe,
    .work_create = NULL,
    .work_free = NULL,
    .calculate = trim_calculate,
    .do_step = NULL,
    .directional_derivative = trim_directional_derivative,
    .depends = trim_fmu_depends,
    .state_restored = NULL,
};
