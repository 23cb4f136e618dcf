/* mst_mission_coupled.c: Mission unit set-up from mission.json and the trimmed point as the mission's drag. */
#include "mst_mission_coupled.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fmi2_types.h"

static int get_named(mst_fmu *f, const char *unit, const char *name, double *v, char *err, size_t n)
{
    if (!f || mst_fmu_get_by_name(f, name, v) > fmi2Warning) {
        snprintf(err, n, "mission: cannot read %s.%s", unit, name);
        return -1;
    }
    return 0;
}

int mst_mission_coupled_prepare(mst_system *s, const mst_mission_program *p, mst_mission_coupled *mc, char *err,
                                size_t err_len)
{
    memset(mc, 0, sizeof *mc);
    mc->sys = s;
    mc->payload = p->payload;
    const mst_case *c = mst_system_case(s);
    mst_point_settings_from_case(c, &mc->pset);
    mst_fmu *m = mst_system_unit(s, MST_ROLE_MISSION), *st = mst_system_unit(s, MST_ROLE_STRUCTURE),
            *tr = mst_system_unit(s, MST_ROLE_TRIM);
    if (!m || !st || !tr || !mst_system_unit(s, MST_ROLE_AERO)) {
        snprintf(err, err_len, "%s: the coupled mission needs the roles aero, structure, trim and mission",
                 mst_case_file(c));
        return -1;
    }
    mc->mission = m;
    if (get_named(st, "Structure", "mass", &mc->m_wing_half, err, err_len) ||
        get_named(tr, "Trim", "m_wing_half_ref", &mc->m_wing_half_ref, err, err_len) ||
        get_named(tr, "Trim", "m_owe_ref", &mc->m_owe_ref, err, err_len) ||
        get_named(tr, "Trim", "tilt", &mc->tilt, err, err_len))
        return -1;
    double cap_wing = 0.0, cap_centre = 0.0, reserve = 0.0;
    if (get_named(tr, "Trim", "m_wing_tank_max", &cap_wing, err, err_len) ||
        get_named(tr, "Trim", "m_centre_tank_max", &cap_centre, err, err_len))
        return -1;
    mc->m_oem = mc->m_owe_ref + 2.0 * (mc->m_wing_half - mc->m_wing_half_ref);
    /* A320.md: designs on the fixed reference profile take off with the initial design's fuel (start.fuel_kg);
     * without it, with what the take-off mass leaves */
    mc->m_fuel0 = p->has_fuel0 ? p->fuel0 : p->tow - p->payload - mc->m_oem;
    mc->m_tow_limit = p->tow;
    mc->m_takeoff = mc->m_oem + p->payload + mc->m_fuel0;

    if (mst_fmu_reset(m) > fmi2Warning || mst_fmu_setup(m, 0.0, 0, 0.0) > fmi2Warning) {
        snprintf(err, err_len, "mission: fmi2Reset of the Mission unit failed");
        return -1;
    }
    for (size_t i = 0; i < mst_case_n_params(c); ++i) {
        const mst_case_param *q = mst_case_param_at(c, i);
        if (strcmp(q->role, MST_ROLE_MISSION) == 0 && mst_fmu_set_by_name(m, q->name, q->value) > fmi2Warning) {
            snprintf(err, err_len, "%s: parameters.mission.%s: Mission refused %g", mst_case_file(c), q->name, q->value);
            return -1;
        }
    }
    if (mst_mission_program_apply(m, p, err, err_len) != 0)
        return -1;
    if (p->has_min_landing_fuel && mst_fmu_set_by_name(m, "m_reserve", p->min_landing_fuel) > fmi2Warning) {
        snprintf(err, err_len, "%s: start.min_landing_fuel_kg: Mission refused %g kg",
                 mst_case_mission_file(c) ? mst_case_mission_file(c) : mst_case_file(c), p->min_landing_fuel);
        return -1;
    }
    if (mst_fmu_set_by_name(m, "use_builtin_polar", 0) > fmi2Warning ||
        mst_fmu_set_by_name(m, "step_sensitivities", 0) > fmi2Warning || mst_fmu_enter_init(m) > fmi2Warning ||
        mst_fmu_set_by_name(m, "m_oem", mc->m_oem) > fmi2Warning ||
        mst_fmu_set_by_name(m, "m_fuel0", mc->m_fuel0) > fmi2Warning || mst_fmu_exit_init(m) > fmi2Warning) {
        snprintf(err, err_len, "%s: the Mission unit did not initialise with the program (see the log)",
                 mst_case_mission_file(c) ? mst_case_mission_file(c) : mst_case_file(c));
        return -1;
    }
    if (get_named(m, "Mission", "m_reserve", &reserve, err, err_len))
        return -1;
    double cap = 2.0 * cap_wing + cap_centre;
    if (!(mc->m_fuel0 > reserve) || mc->m_fuel0 > cap) {
        snprintf(err, err_len,
                 "mission: initial fuel %.1f kg (take-off %.1f - payload %.1f - OEM %.1f kg) must exceed the reserve "
                 "%.1f kg and fit the tanks (%.1f kg)",
                 mc->m_fuel0, p->tow, p->payload, mc->m_oem, reserve, cap);
        return -1;
    }
    return 0;
}

void mst_mission_coupled_point_in(const mst_mission_coupled *mc, const mst_mission_point *p, mst_point_in *in)
{
    memset(in, 0, sizeof *in);
    in->mach = p->mach;
    in->altitude = p->altitude;
    in->gamma = p->gamma;
    in->accel = p->accel;
    in->nz = p->nz;
    in->payload = mc->payload;
    in->fuel = p->fuel;
    in->thrust = p->thrust;
    in->thrust_from_trim = 0;
}

int mst_mission_coupled_aero(void *user, const mst_mission_point *p, mst_mission_aero *a, char *err, size_t err_len)
{
    mst_mission_coupled *mc = user;
    mst_point_in in;
    mst_mission_coupled_point_in(mc, p, &in);
    mst_point_out out;
    memset(&out, 0, sizeof out);
    int rc = mst_point_trim(mc->sys, &in, &mc->pset, &out, err, err_len);
    a->fsi_iterations = out.fsi_iterations;
    a->trim_iterations = out.trim_iterations;
    if (rc != 0 || !out.converged)
        return rc != 0 ? rc : 1;
    a->drag = out.drag;
    a->lift = out.lift;
    a->alpha = out.alpha;
    a->delta_e = out.delta_e;
    a->thrust_loss = p->thrust * (1.0 - cos(out.alpha + mc->tilt));
    return 0;
}

const char *mst_mission_scheme_name(mst_mission_scheme s)
{
    return s == MST_MISSION_HEUN ? "heun" : s == MST_MISSION_SIMPSON ? "simpson" : "euler";
}

int mst_mission_scheme_parse(const char *name, mst_mission_scheme *s)
{
    static const mst_mission_scheme all[3] = {MST_MISSION_EULER, MST_MISSION_HEUN, MST_MISSION_SIMPSON};
    for (int k = 0; k < 3; ++k)
        if (strcmp(name, mst_mission_scheme_name(all[k])) == 0) {
            *s = all[k];
            return 0;
        }
    return -1;
}

typedef struct progress_state {
    int last; /* last tenth printed */
    const char *what;
} progress_state;

static void progress(void *user, double fraction)
{
    progress_state *p = user;
    int tenth = (int)floor(fraction * 10.0);
    if (tenth > p->last && tenth <= 10) {
        p->last = tenth;
        fprintf(stderr, "%s: %d %%\n", p->what, 10 * tenth);
    }
}

int mst_mission_coupled_fly(mst_system *s, const mst_mission_program *prog, mst_mission_scheme scheme, int n,
                            double t_est, int show_progress, const mst_callbacks *cb, mst_mission_coupled *mc,
                            mst_mission_result *res, char *err, size_t err_len)
{
    if (mst_mission_coupled_prepare(s, prog, mc, err, err_len) != 0)
        return -1;
    mst_mission_settings set;
    mst_mission_settings_default(&set);
    set.scheme = scheme;
    set.n_steps = n;
    set.t_est = t_est;
    set.cb = cb;
    char what[96];
    snprintf(what, sizeof what, "mission (%s, %d steps)", mst_mission_scheme_name(scheme), n);
    progress_state ps = {0, what};
    if (show_progress) {
        set.progress = progress;
        set.progress_user = &ps;
    }
    return mst_mission_run(mc->mission, &set, mst_mission_coupled_aero, mc, res, err, err_len);
}
