/* mission_fmu.c: the Mission.fmu adapter: maps value references to the mission core (msn_flight.h);
 * no physics here.
 *
 * Value references (in declaration order): inputs (drag, m_oem, m_fuel0, then seg[j].c1, .c2, .end_value
 * for j = 1..MSN_MAX_SEG: the mission design variables), outputs (flight state, per-segment records,
 * step sensitivities), parameters (segment program, engine, masses, polar, solver).
 * Step sensitivities J.<row>.<col> (after each fmi2DoStep): rows z = (x, h, v, m_f, seg_t0, seg_x0,
 * seg_h0, seg_m_f0), the states and the current segment's start values (carried state its end event
 * refers to); columns the same z at the step start, then the inputs held over the step (drag, m_oem,
 * seg[j].c1/c2/end_value). d/d m_fuel0 is the m_f column of the first step. Before the first step J is
 * [I | 0]. Outputs (not states) are functions of z and the inputs: their derivatives w.r.t. the inputs come
 * from fmi2GetDirectionalDerivative; w.r.t. the state (which FMI 2.0 CS cannot seed) from the point
 * Jacobian G.<output>.<state> (outputs mach, gamma, acceleration, load_factor, thrust, fuel_flow; states x, h,
 * v, m_f; with step_sensitivities on, else 0). The other point outputs are the states themselves (altitude
 * = h, tas = v, fuel = m_f, distance = x, mass = m_oem + m_payload + m_f).
 * Time: the mission clock starts at the first fmi2DoStep (mission time = FMU time - start time). Before
 * it, outputs show the start state (altitude h0, CAS cas0, fuel m_fuel0) evaluated with the first
 * integrated segment's equations; the program is checked at fmi2ExitInitializationMode. The leading
 * instant segments (the take-off weight fraction) are applied at the start of the first step.
 * CVODES memory lives in `work` (never serialised); it is re-initialised from the plain state at every
 * do_step, so a restored FMU state continues exactly.
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "atm.h"
#include "fmu_unit.h"
#include "msn_flight.h"
#include "msn_jac.h"

/* Real outputs of the flight state, in value-reference order. */
enum {
    O_ALT, O_MACH, O_TAS, O_CAS, O_GAMMA, O_ACCEL, O_NZ, O_MASS, O_FUEL, O_THRUST, O_ETA, O_FF, O_DIST, O_TIME,
    O_TRIP, O_MARGIN, O_N
};
/* Outputs with a point Jacobian G.<output>.<state> (the rest are states or have none). */
enum { G_MACH, G_GAMMA, G_ACCEL, G_NZ, G_THRUST, G_FF, MSN_NG };
static const int g_out[MSN_NG] = {O_MACH, O_GAMMA, O_ACCEL, O_NZ, O_THRUST, O_FF};

typedef struct msn_fmu_state {
    /* parameters */
    int n_seg;
    int seg_kind[MSN_MAX_SEG];
    int seg_event[MSN_MAX_SEG];
    double seg_id[MSN_MAX_SEG];
    msn_engine eng;
    double m_payload, m_reserve, h0, cas0; /* kg, kg, m, m/s */
    int use_polar;
    double cd0, k, s_ref, ld, rtol, max_time; /* -, -, m^2, -, -, s */
    /* inputs */
    double drag, m_oem, m_fuel0; /* N, kg, kg */
    double seg_c1[MSN_MAX_SEG], seg_c2[MSN_MAX_SEG], seg_value[MSN_MAX_SEG];
    /* outputs */
    double out[O_N];
    int seg_index; /* 1-based current segment (n_seg when finished) */
    int finished;
    double rec_time[MSN_MAX_SEG], rec_dist[MSN_MAX_SEG], rec_fuel[MSN_MAX_SEG]; /* s, m, kg */
    double jac[MSN_NZ][MSN_NC]; /* step sensitivities d z(end)/d col (msn_flight.h), SI */
    double gjac[MSN_NG][MSN_NY]; /* point Jacobian d output/d state at the current state, SI */
    int sens_on;                /* parameter: compute them */
    /* internal */
    int started;
    double t_origin; /* s, FMU time of the mission start */
    msn_fstate fs;
} msn_fmu_state;

#define VR_DRAG 0
#define VR_OEM 1
#define VR_FUEL0 2
#define VR_SEG0 3 /* seg[j].c1 = VR_SEG0 + 3j, .c2 = +1, .end_value = +2 */
#define VR_OUT0 (VR_SEG0 + 3 * MSN_MAX_SEG)
#define VR_SEGIDX (VR_OUT0 + O_N)
#define VR_FINISHED (VR_SEGIDX + 1)
#define VR_REC0 (VR_FINISHED + 1)
#define VR_JAC0 (VR_REC0 + 3 * MSN_MAX_SEG)
#define VR_GJAC0 (VR_JAC0 + MSN_NZ * MSN_NC)
#define VR_PAR0 (VR_GJAC0 + MSN_NG * MSN_NY)

static const char *const z_name[MSN_NZ] = {"x", "h", "v", "m_f", "seg_t0", "seg_x0", "seg_h0", "seg_m_f0"};
static const char *const z_unit[MSN_NZ] = {"m", "m", "m/s", "kg", "s", "m", "m", "kg"};

/* name and unit of sensitivity column c */
static void col_name(int c, char *buf, size_t n, const char **unit)
{
    if (c < MSN_NZ) {
        snprintf(buf, n, "%s", z_name[c]);
        *unit = z_unit[c];
    } else if (c == MSN_COL_DRAG) {
        snprintf(buf, n, "drag");
        *unit = "N";
    } else if (c == MSN_COL_OEM) {
        snprintf(buf, n, "m_oem");
        *unit = "kg";
    } else {
        int q = c - MSN_COL_C1(0), j = q % MSN_MAX_SEG, w = q / MSN_MAX_SEG;
        snprintf(buf, n, "seg[%d].%s", j + 1, w == 0 ? "c1" : w == 1 ? "c2" : "end_value");
        *unit = NULL;
    }
}

typedef struct out_info {
    const char *name, *unit, *display, *description;
} out_info;

static const out_info out_table[O_N] = {
    {"altitude", "m", "ft", "altitude (geopotential = pressure altitude in the ISA)"},
    {"mach", "1", NULL, "Mach number"},
    {"tas", "m/s", "kt", "true air speed"},
    {"cas", "m/s", "kt", "calibrated air speed"},
    {"gamma", "rad", "deg", "flight path angle, + climbing"},
    {"acceleration", "m/s2", NULL, "acceleration along the flight path"},
    {"load_factor", "1", NULL, "load factor L/(m g) = cos(gamma)"},
    {"mass", "kg", "t", "aircraft mass m_oem + payload + fuel"},
    {"fuel", "kg", NULL, "fuel mass on board"},
    {"thrust", "N", "kN", "total thrust of all engines, along the path"},
    {"thrust_setting", "1", NULL, "thrust / maximum thrust at the current altitude and Mach"},
    {"fuel_flow", "kg/s", NULL, "fuel flow of all engines"},
    {"distance", "m", "km", "ground distance flown"},
    {"mission_time", "s", NULL, "time since the mission start"},
    {"trip_fuel", "kg", NULL, "fuel burnt since the start (m_fuel0 - fuel)"},
    {"fuel_margin", "kg", NULL, "fuel on board minus the reserve fuel (>= 0 required at landing)"},
};

static void default_state(msn_fmu_state *s)
{
    msn_mission m;
    msn_mission_default(&m);
    memset(s, 0, sizeof *s);
    s->n_seg = m.n_seg;
    for (int j = 0; j < MSN_MAX_SEG; ++j) {
        s->seg_kind[j] = m.seg[j].kind;
        s->seg_event[j] = m.seg[j].event;
        s->seg_id[j] = m.seg[j].id;
        s->seg_c1[j] = m.seg[j].c1;
        s->seg_c2[j] = m.seg[j].c2;
        s->seg_value[j] = m.seg[j].value;
    }
    s->eng = m.eng;
    s->m_payload = m.m_payload;
    s->m_reserve = m.m_reserve;
    s->h0 = m.h0;
    s->cas0 = m.cas0;
    /* The FMU's default is the built-in polar (the core's is the drag input): with default start values the
     * DefaultExperiment then flies the reference mission in any host. A drag input of 0 N, the input's
     * default, cannot reach any cruise end event. The coupled master sets use_builtin_polar = 0. */
    s->use_polar = 1;
    s->cd0 = m.cd0;
    s->k = m.k;
    s->s_ref = m.s_ref;
    s->ld = m.ld;
    s->rtol = m.rtol;
    s->max_time = m.max_time;
    s->sens_on = 1;
    for (int r = 0; r < MSN_NZ; ++r)
        s->jac[r][r] = 1.0;
    s->drag = 0.0;
    s->m_oem = m.m_oem;
    s->m_fuel0 = m.m_fuel0;
}

static void to_mission(const msn_fmu_state *s, msn_mission *m)
{
    msn_mission_default(m);
    m->n_seg = s->n_seg;
    for (int j = 0; j < MSN_MAX_SEG; ++j)
        m->seg[j] = (msn_segment){s->seg_id[j], s->seg_kind[j], s->seg_c1[j], s->seg_c2[j], s->seg_event[j],
                                  s->seg_value[j]};
    m->eng = s->eng;
    m->m_oem = s->m_oem;
    m->m_payload = s->m_payload;
    m->m_fuel0 = s->m_fuel0;
    m->m_reserve = s->m_reserve;
    m->h0 = s->h0;
    m->cas0 = s->cas0;
    m->use_polar = s->use_polar;
    m->cd0 = s->cd0;
    m->k = s->k;
    m->s_ref = s->s_ref;
    m->ld = s->ld;
    m->rtol = s->rtol;
    m->max_time = s->max_time;
}

static int add_param_real(fmu_vars *v, const char *name, size_t off, double start, const char *unit,
                          const char *desc)
{
    fmu_add_real(v, name, off, FMU_PARAMETER, FMU_FIXED, FMU_EXACT, start, unit, desc);
    return 0;
}

static int mission_describe(fmu_vars *v)
{
    msn_fmu_state d;
    default_state(&d);
    char name[64], desc[256];
    size_t vr;
    vr = fmu_add_real(v, "drag", offsetof(msn_fmu_state, drag), FMU_INPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT,
                      d.drag, "N", "trimmed aerodynamic drag, held over a step (ignored with the built-in polar)");
    fmu_set_display_unit(v, vr, "kN");
    fmu_set_range(v, vr, -1e7, 1e7);
    fmu_add_real(v, "m_oem", offsetof(msn_fmu_state, m_oem), FMU_INPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, d.m_oem,
                 "kg", "operating empty mass (from the structure side; A320.md initial design 42,100 kg)");
    fmu_set_range(v, VR_OEM, 1.0, 1e7);
    fmu_add_real(v, "m_fuel0", offsetof(msn_fmu_state, m_fuel0), FMU_INPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT,
                 d.m_fuel0, "kg", "initial fuel (design variable; read at the mission start, the first step)");
    fmu_set_range(v, VR_FUEL0, 0.0, 1e6);
    for (int j = 0; j < MSN_MAX_SEG; ++j) {
        snprintf(name, sizeof name, "seg[%d].c1", j + 1);
        snprintf(desc, sizeof desc, "segment %d first constant: weight fraction (kind 1) | climb rate m/s (2, 6) | "
                 "CAS m/s (3) | Mach (4) | climb rate 0 (5)", j + 1);
        fmu_add_real(v, name, offsetof(msn_fmu_state, seg_c1) + (size_t)j * sizeof(double), FMU_INPUT,
                     FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, d.seg_c1[j], NULL, desc);
        snprintf(name, sizeof name, "seg[%d].c2", j + 1);
        snprintf(desc, sizeof desc, "segment %d second constant: thrust setting (kinds 2, 3, 4) | Mach (5, 6) | "
                 "unused (1)", j + 1);
        fmu_add_real(v, name, offsetof(msn_fmu_state, seg_c2) + (size_t)j * sizeof(double), FMU_INPUT,
                     FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, d.seg_c2[j], NULL, desc);
        snprintf(name, sizeof name, "seg[%d].end_value", j + 1);
        snprintf(desc, sizeof desc, "segment %d end-event value, SI: altitude m (event 1), altitude change m (2), "
                 "CAS m/s (3), Mach (4), fuel ratio (5), distance m (6), time s (7)", j + 1);
        fmu_add_real(v, name, offsetof(msn_fmu_state, seg_value) + (size_t)j * sizeof(double), FMU_INPUT,
                     FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, d.seg_value[j], NULL, desc);
    }
    for (int o = 0; o < O_N; ++o) {
        vr = fmu_add_real(v, out_table[o].name, offsetof(msn_fmu_state, out) + (size_t)o * sizeof(double), FMU_OUTPUT,
                          FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, 0.0, out_table[o].unit, out_table[o].description);
        if (vr != (size_t)(VR_OUT0 + o))
            return -1;
        if (out_table[o].display)
            fmu_set_display_unit(v, vr, out_table[o].display);
    }
    vr = fmu_add_integer(v, "segment", offsetof(msn_fmu_state, seg_index), FMU_OUTPUT, FMU_DISCRETE,
                         FMU_INITIAL_DEFAULT, 0, "current segment, 1-based (n_seg after the end)");
    if (vr != VR_SEGIDX)
        return -1;
    fmu_add_boolean(v, "finished", offsetof(msn_fmu_state, finished), FMU_OUTPUT, FMU_DISCRETE, FMU_INITIAL_DEFAULT,
                    0, "true once the last segment has ended");
    for (int j = 0; j < MSN_MAX_SEG; ++j) {
        snprintf(name, sizeof name, "seg[%d].duration", j + 1);
        fmu_add_real(v, name, offsetof(msn_fmu_state, rec_time) + (size_t)j * sizeof(double), FMU_OUTPUT,
                     FMU_DISCRETE, FMU_INITIAL_DEFAULT, 0.0, "s", "time spent in the segment so far");
        snprintf(name, sizeof name, "seg[%d].distance", j + 1);
        fmu_add_real(v, name, offsetof(msn_fmu_state, rec_dist) + (size_t)j * sizeof(double), FMU_OUTPUT,
                     FMU_DISCRETE, FMU_INITIAL_DEFAULT, 0.0, "m", "distance flown in the segment so far");
        snprintf(name, sizeof name, "seg[%d].fuel_burnt", j + 1);
        vr = fmu_add_real(v, name, offsetof(msn_fmu_state, rec_fuel) + (size_t)j * sizeof(double), FMU_OUTPUT,
                          FMU_DISCRETE, FMU_INITIAL_DEFAULT, 0.0, "kg", "fuel burnt in the segment so far");
    }
    if (vr != VR_JAC0 - 1)
        return -1;
    /* step sensitivities J.<row>.<column>: d row(end of step) / d column (start-of-step state or input) */
    for (int r = 0; r < MSN_NZ; ++r)
        for (int c = 0; c < MSN_NC; ++c) {
            char cn[40];
            const char *cu;
            col_name(c, cn, sizeof cn, &cu);
            snprintf(name, sizeof name, "J.%s.%s", z_name[r], cn);
            snprintf(desc, sizeof desc, "step sensitivity d %s(end) / d %s (%s per %s)", z_name[r], cn, z_unit[r],
                     cu ? cu : "unit");
            vr = fmu_add_real(v, name, offsetof(msn_fmu_state, jac) + ((size_t)r * MSN_NC + (size_t)c) * sizeof(double),
                              FMU_OUTPUT, FMU_DISCRETE, FMU_INITIAL_DEFAULT, 0.0, NULL, desc);
        }
    if (vr != VR_GJAC0 - 1)
        return -1;
    /* point Jacobian G.<output>.<state>: d output / d state at fixed inputs (the state direction that
     * fmi2GetDirectionalDerivative cannot take in Co-Simulation) */
    for (int g = 0; g < MSN_NG; ++g)
        for (int k = 0; k < MSN_NY; ++k) {
            snprintf(name, sizeof name, "G.%s.%s", out_table[g_out[g]].name, z_name[k]);
            snprintf(desc, sizeof desc, "point Jacobian d %s / d %s at the current state (%s per %s)",
                     out_table[g_out[g]].name, z_name[k], out_table[g_out[g]].unit, z_unit[k]);
            vr = fmu_add_real(v, name, offsetof(msn_fmu_state, gjac) + ((size_t)g * MSN_NY + (size_t)k) * sizeof(double),
                              FMU_OUTPUT, FMU_DISCRETE, FMU_INITIAL_DEFAULT, 0.0, NULL, desc);
        }
    if (vr != VR_PAR0 - 1)
        return -1;

    /* parameters */
    fmu_add_integer(v, "n_seg", offsetof(msn_fmu_state, n_seg), FMU_PARAMETER, FMU_FIXED, FMU_EXACT, d.n_seg,
                    "number of segments in the program (1..20)");
    for (int j = 0; j < MSN_MAX_SEG; ++j) {
        snprintf(name, sizeof name, "seg[%d].id", j + 1);
        add_param_real(v, name, offsetof(msn_fmu_state, seg_id) + (size_t)j * sizeof(double), d.seg_id[j], NULL,
                       "segment id of the study (e.g. 2.4), for messages");
        snprintf(name, sizeof name, "seg[%d].kind", j + 1);
        fmu_add_integer(v, name, offsetof(msn_fmu_state, seg_kind) + (size_t)j * sizeof(int), FMU_PARAMETER,
                        FMU_FIXED, FMU_EXACT, d.seg_kind[j],
                        "1 weight fraction, 2 acceleration (climb rate, thrust setting), 3 climb at constant CAS, "
                        "4 climb at constant Mach, 5 cruise (thrust = drag), 6 climb at climb rate and Mach");
        snprintf(name, sizeof name, "seg[%d].event", j + 1);
        fmu_add_integer(v, name, offsetof(msn_fmu_state, seg_event) + (size_t)j * sizeof(int), FMU_PARAMETER,
                        FMU_FIXED, FMU_EXACT, d.seg_event[j],
                        "end event: 1 altitude, 2 altitude change, 3 CAS, 4 Mach, 5 fuel ratio, 6 segment distance, "
                        "7 segment time");
    }
#define EP(f, nm, u, ds) add_param_real(v, nm, offsetof(msn_fmu_state, eng.f), d.eng.f, u, ds)
    EP(n_eng, "engine.n", NULL, "number of engines");
    EP(t0, "engine.thrust_static", "N", "static thrust per engine (A320.md: 120 kN)");
    EP(n_sigma, "engine.lapse_sigma_exponent", NULL, "thrust lapse: density-ratio exponent");
    EP(a1, "engine.lapse_a1", NULL, "thrust lapse: Mach coefficient");
    EP(a2, "engine.lapse_a2", NULL, "thrust lapse: Mach^2 coefficient");
    EP(tsfc_ref, "engine.tsfc_ref", "kg/(N.s)",
       "installed TSFC at the reference point (A320.md: bare 0.545 lb/(lbf h) x 1.05 bleed and off-take)");
    EP(mach_ref, "engine.tsfc_mach_ref", NULL, "Mach of the TSFC reference point");
    EP(h_ref, "engine.tsfc_altitude_ref", "m", "altitude of the TSFC reference point (FL350)");
    EP(k_idle, "engine.idle_thrust_fraction", NULL, "idle thrust / maximum thrust (ICAO idle: 7 % of rated thrust)");
    EP(ff_idle0, "engine.idle_fuel_flow", "kg/s", "idle fuel flow per engine at sea level (ICAO: 0.104 kg/s)");
    EP(h_idle0, "engine.idle_fuel_flow_zero_altitude", "m",
       "altitude where the linear idle fuel-flow law reaches zero (BADA-style, 52,300 ft)");
#define SP(f, nm, u, ds) add_param_real(v, nm, offsetof(msn_fmu_state, f), d.f, u, ds)
    SP(m_payload, "m_payload", "kg", "payload (A320.md: maximum 20,000 kg)");
    SP(m_reserve, "m_reserve", "kg", "reserve fuel that must remain at landing (assumed typical A320 value)");
    SP(h0, "h0", "m", "altitude at the mission start");
    SP(cas0, "cas0", "m/s", "CAS at the start, the speed after take-off (about V2 + 15 kt)");
    vr = fmu_add_integer(v, "use_builtin_polar", offsetof(msn_fmu_state, use_polar), FMU_PARAMETER, FMU_FIXED,
                         FMU_EXACT, d.use_polar, "0: drag input, 1: built-in parabolic polar, 2: constant L/D");
    SP(cd0, "polar.cd0", NULL, "zero-lift drag coefficient of the built-in polar");
    SP(k, "polar.k", NULL, "induced drag factor of the built-in polar, 1/(pi A e)");
    SP(s_ref, "polar.s_ref", "m2", "reference area of the built-in polar (A320.md)");
    SP(ld, "polar.ld", NULL, "lift-to-drag ratio of use_builtin_polar = 2");
    SP(rtol, "solver.rtol", NULL, "CVODES relative tolerance");
    fmu_add_boolean(v, "step_sensitivities", offsetof(msn_fmu_state, sens_on), FMU_PARAMETER, FMU_TUNABLE, FMU_EXACT,
                    d.sens_on, "compute the step sensitivities J.* at every step (CVODES forward sensitivities; "
                    "tunable: off, J.* keep their last values)");
    SP(max_time, "solver.max_time", "s", "bound on the mission time (a mission that does not end stops here)");
    return 0;
}

static int work_create(void **work, void *state, const fmu_env *env)
{
    (void)state;
    char err[128];
    msn_solver *s = NULL;
    if (msn_solver_create(&s, err, sizeof err) != 0) {
        fmu_log(env, FMU_ERROR, "logStatusError", "Mission: %s", err);
        return -1;
    }
    *work = s;
    return 0;
}

static void work_free(void *work)
{
    msn_solver *s = work;
    msn_solver_free(&s);
}

/* Index of the segment whose equations give the outputs, or -1 (landed / nothing to evaluate). A pending
 * segment (before the start: the first one) is represented by the first integrated segment from it. */
static int eval_segment(const msn_mission *m, const msn_fstate *f)
{
    if (f->finished || f->seg >= m->n_seg)
        return -1;
    int j = f->seg;
    while (f->pending && j < m->n_seg && m->seg[j].kind == MSN_SEG_WEIGHT_FRACTION)
        ++j;
    if (j >= m->n_seg || m->seg[j].kind == MSN_SEG_WEIGHT_FRACTION)
        return -1;
    return j;
}

static fmu_status mission_calculate(void *state, void *work, const fmu_env *env)
{
    (void)work;
    msn_fmu_state *s = state;
    msn_mission m;
    to_mission(s, &m);
    char err[512];
    if (!s->started && msn_fstate_init(&m, &s->fs, err, sizeof err) != 0) {
        fmu_log(env, FMU_ERROR, "logStatusError", "Mission: %s", err);
        return FMU_ERROR;
    }
    const msn_fstate *f = &s->fs;
    double *o = s->out;
    double mass = m.m_oem + m.m_payload + f->y[3];
    o[O_ALT] = f->y[1];
    o[O_TAS] = f->y[2];
    o[O_MACH] = atm_mach_from_tas(f->y[2], f->y[1]);
    o[O_CAS] = atm_cas_from_tas(f->y[2], f->y[1]);
    o[O_MASS] = mass;
    o[O_FUEL] = f->y[3];
    o[O_DIST] = f->y[0];
    o[O_TIME] = f->t;
    o[O_TRIP] = m.m_fuel0 - f->y[3];
    o[O_MARGIN] = f->y[3] - m.m_reserve;
    int j = eval_segment(&m, f);
    msn_point p;
    memset(&p, 0, sizeof p);
    p.n = 1.0;
    if (j >= 0 && msn_point_eval(&m, &m.seg[j], &f->s0, s->drag, f->t, f->y, &p, err, sizeof err) != 0) {
        fmu_log(env, FMU_ERROR, "logStatusError", "Mission: %s", err);
        return FMU_ERROR;
    }
    memset(s->gjac, 0, sizeof s->gjac);
    if (j >= 0 && s->sens_on) {
        msn_point_jac pj;
        if (msn_point_jacobian(&m, &m.seg[j], &f->s0, s->drag, f->t, f->y, &pj, err, sizeof err) != 0) {
            fmu_log(env, FMU_ERROR, "logStatusError", "Mission: %s", err);
            return FMU_ERROR;
        }
        const double *row[MSN_NG] = {pj.mach, pj.gamma, pj.dy[2], pj.n, pj.thrust, pj.fuel_flow};
        for (int g = 0; g < MSN_NG; ++g)
            for (int k = 0; k < MSN_NY; ++k)
                s->gjac[g][k] = row[g][MSN_D_X + k];
    }
    o[O_GAMMA] = p.gamma;
    o[O_ACCEL] = p.dy[2];
    o[O_NZ] = p.n;
    o[O_THRUST] = p.thrust;
    o[O_ETA] = p.eta;
    o[O_FF] = p.fuel_flow;
    s->seg_index = f->seg < m.n_seg ? f->seg + 1 : m.n_seg;
    s->finished = f->finished;
    for (int k = 0; k < MSN_MAX_SEG; ++k) {
        const msn_record *r = &f->rec[k];
        int done = k < f->seg, cur = k == f->seg && s->started && !f->finished;
        s->rec_time[k] = done ? r->t1 - r->t0 : cur ? f->t - r->t0 : 0.0;
        s->rec_dist[k] = done ? r->x1 - r->x0 : cur ? f->y[0] - r->x0 : 0.0;
        s->rec_fuel[k] = done ? r->mf0 - r->mf1 : cur ? r->mf0 - f->y[3] : 0.0;
    }
    return FMU_OK;
}

static fmu_status mission_do_step(void *state, void *work, double t, double h, const fmu_env *env)
{
    msn_fmu_state *s = state;
    msn_solver *sol = work;
    msn_mission m;
    to_mission(s, &m);
    char err[768];
    if (!s->started) {
        if (msn_fstate_init(&m, &s->fs, err, sizeof err) != 0) {
            fmu_log(env, FMU_ERROR, "logStatusError", "Mission: %s", err);
            return FMU_ERROR;
        }
        s->started = 1;
        s->t_origin = t;
    }
    if (s->fs.failed) {
        fmu_log(env, FMU_ERROR, "logStatusError", "Mission: the mission stopped at an earlier error");
        return FMU_ERROR;
    }
    if (msn_solver_enable_sens(sol, s->sens_on) != 0) {
        fmu_log(env, FMU_ERROR, "logStatusError", "Mission: out of memory for the step sensitivities");
        return FMU_ERROR;
    }
    if (msn_flight_advance(sol, &m, &s->fs, s->drag, t + h - s->t_origin, err, sizeof err) != 0) {
        fmu_log(env, FMU_ERROR, "logStatusError", "Mission: %s", err);
        return FMU_ERROR;
    }
    if (s->sens_on)
        memcpy(s->jac, msn_solver_sens(sol), sizeof s->jac);
    return FMU_OK;
}

/* Which inputs an output depends on directly (at a fixed state): the point quantities on drag, OEM,
 * initial fuel (before the start) and the segment constants; mass on OEM and initial fuel; fuel, trip
 * fuel and margin on the initial fuel; the rest on none. */
static int mission_depends(const fmu_vars *vars, size_t out, size_t in)
{
    (void)vars;
    if (out < VR_OUT0 || out >= VR_OUT0 + O_N || in >= VR_OUT0)
        return 0;
    int o = (int)(out - VR_OUT0);
    int seg_const = in >= VR_SEG0 && (in - VR_SEG0) % 3 != 2;
    switch (o) {
    case O_GAMMA: case O_ACCEL: case O_NZ: case O_THRUST: case O_ETA: case O_FF:
        return in == VR_DRAG || in == VR_OEM || in == VR_FUEL0 || seg_const;
    case O_MASS: return in == VR_OEM || in == VR_FUEL0;
    case O_FUEL: case O_TRIP: case O_MARGIN: return in == VR_FUEL0;
    default: return 0;
    }
}

static fmu_status mission_dirder(void *state, void *work, const size_t *unknown, size_t n_unknown,
                                 const size_t *known, size_t n_known, const double *dv_known, double *dv_unknown,
                                 const fmu_env *env)
{
    (void)work;
    msn_fmu_state *s = state;
    msn_mission m;
    to_mission(s, &m);
    const msn_fstate *f = &s->fs;
    int j = eval_segment(&m, f);
    /* seed of the dual directions: the state moves only before the start (fuel = m_fuel0) */
    double dz[MSN_ND] = {0};
    double dfuel0 = 0.0;
    for (size_t i = 0; i < n_known; ++i) {
        size_t k = known[i];
        double dv = dv_known[i];
        if (k == VR_DRAG)
            dz[MSN_D_DRAG] += dv;
        else if (k == VR_OEM)
            dz[MSN_D_OEM] += dv;
        else if (k == VR_FUEL0)
            dfuel0 += dv;
        else if (j >= 0 && k >= VR_SEG0 && k < VR_OUT0) {
            size_t q = k - VR_SEG0;
            if ((int)(q / 3) == j && q % 3 == 0)
                dz[MSN_D_C1] += dv;
            else if ((int)(q / 3) == j && q % 3 == 1)
                dz[MSN_D_C2] += dv;
        }
    }
    if (!s->started)
        dz[MSN_D_MF] = dfuel0;
    msn_point_jac jac;
    memset(&jac, 0, sizeof jac);
    char err[512];
    if (j >= 0 && msn_point_jacobian(&m, &m.seg[j], &f->s0, s->drag, f->t, f->y, &jac, err, sizeof err) != 0) {
        fmu_log(env, FMU_ERROR, "logStatusError", "Mission: %s", err);
        return FMU_ERROR;
    }
    for (size_t i = 0; i < n_unknown; ++i) {
        double acc = 0.0;
        const double *row = NULL;
        size_t u = unknown[i];
        int o = u >= VR_OUT0 && u < VR_OUT0 + O_N ? (int)(u - VR_OUT0) : -1;
        switch (o) {
        case O_GAMMA: row = jac.gamma; break;
        case O_ACCEL: row = jac.dy[2]; break;
        case O_NZ: row = jac.n; break;
        case O_THRUST: row = jac.thrust; break;
        case O_ETA: row = jac.eta; break;
        case O_FF: row = jac.fuel_flow; break;
        case O_MASS: acc = dz[MSN_D_OEM] + dz[MSN_D_MF]; break;
        case O_FUEL: case O_MARGIN: acc = dz[MSN_D_MF]; break;
        case O_TRIP: acc = s->started ? dfuel0 : 0.0; break;
        default: break;
        }
        if (row && j >= 0)
            for (int k = 0; k < MSN_ND; ++k)
                acc += row[k] * dz[k];
        dv_unknown[i] = acc;
    }
    return FMU_OK;
}

static void mission_state_restored(void *state, void *work)
{
    /* nothing cached: CVODES is re-initialised from the plain state at every step */
    (void)state;
    (void)work;
}

/* State blobs are trusted only after validation (the layer checked its fields and the declared variables):
 * every index the flight code uses to address arrays, and every time and state value it integrates from. */
static int mission_state_check(const void *state, char *why, size_t n)
{
    const msn_fmu_state *s = state;
    const msn_fstate *f = &s->fs;
    if (s->n_seg < 0 || s->n_seg > MSN_MAX_SEG)
        return snprintf(why, n, "n_seg %d outside 0..%d", s->n_seg, MSN_MAX_SEG), -1;
    if (f->seg < 0 || f->seg > s->n_seg)
        return snprintf(why, n, "current segment index %d outside 0..n_seg = %d", f->seg, s->n_seg), -1;
    if (s->seg_index < 0 || s->seg_index > s->n_seg)
        return snprintf(why, n, "seg_index %d outside 0..n_seg = %d", s->seg_index, s->n_seg), -1;
    const int flags[6] = {f->finished, f->failed, f->pending, s->finished, s->started, s->sens_on};
    for (int i = 0; i < 6; ++i)
        if (flags[i] != 0 && flags[i] != 1)
            return snprintf(why, n, "flag %d holds %d, not 0 or 1", i, flags[i]), -1;
    if (f->dir != 0.0 && f->dir != 1.0 && f->dir != -1.0)
        return snprintf(why, n, "event direction %g is not -1, 0 or +1", f->dir), -1;
    if (f->n_switch < 0 || f->n_switch > 1000000)
        return snprintf(why, n, "segment switch count %d out of range", f->n_switch), -1;
    if (!isfinite(f->t) || !isfinite(s->t_origin))
        return snprintf(why, n, "mission time %g or origin %g is not finite", f->t, s->t_origin), -1;
    for (int i = 0; i < MSN_NY; ++i)
        if (!isfinite(f->y[i]))
            return snprintf(why, n, "flight state y[%d] = %g is not finite", i, f->y[i]), -1;
    return 0;
}

const fmu_unit fmu_this_unit = {
    .model_identifier = "Mission",
    .model_name = "aerocosim Mission",
    .description = "Segment-based point-mass flight mechanics of an A320-class aircraft (CVODES, exact segment "
                   "end events), twin CFM56-5B-class engine model, reference mission of the study as default",
    .state_size = sizeof(msn_fmu_state),
    .can_handle_variable_step = 1,
    .default_start = 0.0,
    .default_stop = 21600.0, /* 6 h: the reference mission takes about 5.2 h */
    .default_step = 60.0,
    .log_categories = NULL,
    .describe = mission_describe,
    .work_create = work_create,
    .work_free = work_free,
    .calculate = mission_calculate,
    .do_step = mission_do_step,
    .directional_derivative = mission_dirder,
    .depends = mission_depends,
    .state_restored = mission_state_restored,
    .state_check = mission_state_check,
};
