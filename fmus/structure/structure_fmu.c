/* structure_fmu.c: the Structure.fmu adapter: value references <-> the wing-box core (fem_wing.h); no physics.
 *
 * Value references (= declaration order):
 *   inputs   x[0..265] (fem_wing.h layout), load[i].fx .fy .fz .mx .my .mz (i = 0..19), nz, fuel_wing;
 *   outputs  disp[i].ux .uy .uz .rx .ry .rz, mass, g_stress[e,w] (e = 0..18, w = 0..7), g_panel[e,p],
 *            g_stringer[e,p] (p = 0..5), ks_stress, ks_panel, ks_stringer, tip_deflection, tip_twist.
 * Static unit: outputs are recomputed lazily by the shared layer after any set. The KLU factor lives in
 * `work`, keyed on the design x it was computed for (never in the serialised state); after a state restore
 * or any change of x it is refactorised before use.
 * Dependencies are exact: the box is a clamped (statically determinate) beam, so the criteria of element e
 * depend only on the design of elements >= e (own stiffness; masses outboard), the loads at stations > e,
 * nz, and fuel_wing when the tank reaches element e or beyond; no output depends on load[0] (it acts on
 * the clamp); disp[0] depends on nothing; mass only on x. The directional derivatives honour the same
 * pattern exactly: fem_wing_derivative_split differentiates the criteria of element e with the independent
 * seeds removed, in one multi-right-hand-side solve per call.
 */
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fem_a320.h"
#include "fmu_unit.h"

enum {
    ST_VR_X = 0,
    ST_VR_LOAD = FEM_NX,
    ST_VR_NZ = ST_VR_LOAD + FEM_N_DOF,
    ST_VR_FUEL,
    ST_N_IN,
    ST_VR_DISP = ST_N_IN,
    ST_VR_MASS = ST_VR_DISP + FEM_N_DOF,
    ST_VR_CRIT,
    ST_VR_KS = ST_VR_CRIT + FEM_NC,
    ST_VR_TIP_DEFL = ST_VR_KS + 3,
    ST_VR_TIP_TWIST,
    ST_N_VAR
};

typedef struct st_state {
    double x[FEM_NX];          /* m, m^2: design variables */
    double load[FEM_N_DOF];    /* N, N m: station loads */
    double nz;                 /* -, load factor */
    double fuel_wing;          /* kg, fuel in the wing tank of this side */
    double disp[FEM_N_DOF];    /* m, rad: station motions */
    double mass;               /* kg, half-wing structural mass */
    double crit[FEM_NC];       /* -, criteria per patch and kind */
    double ks[3];              /* -, KS over all patches of each kind */
    double tip_defl;           /* m */
    double tip_twist;          /* rad */
} st_state;

typedef struct st_work {
    fem_wing *w;
    int have_design;           /* factor valid for x_fac */
    double x_fac[FEM_NX];
    int have_result;           /* r valid for the inputs below */
    double load[FEM_N_DOF], nz, fuel;
    fem_result r;
} st_work;

static const char *const comp_f[6] = {"fx", "fy", "fz", "mx", "my", "mz"};
static const char *const comp_u[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
static const char *const unit_f[6] = {"N", "N", "N", "N.m", "N.m", "N.m"};
static const char *const unit_u[6] = {"m", "m", "m", "rad", "rad", "rad"};
static const char *const wall_name[FEM_N_WALL] = {"upper skin, front panel", "upper skin, middle panel",
                                                  "upper skin, rear panel",  "lower skin, front panel",
                                                  "lower skin, middle panel", "lower skin, rear panel",
                                                  "front spar web",          "rear spar web"};

/* Element of design variable k and its section index j. */
static void x_elem(int k, int *e, int *j)
{
    if (k < FEM_NX_SKIN) {
        *e = k / FEM_N_SKIN;
        *j = k % FEM_N_SKIN;
    } else if (k < FEM_NX_SKIN + FEM_NX_SPAR) {
        *e = (k - FEM_NX_SKIN) / 2;
        *j = FEM_N_SKIN + (k - FEM_NX_SKIN) % 2;
    } else {
        *e = (k - FEM_NX_SKIN - FEM_NX_SPAR) / FEM_N_SKIN;
        *j = FEM_N_WALL + (k - FEM_NX_SKIN - FEM_NX_SPAR) % FEM_N_SKIN;
    }
}

/* Last element that holds fuel (its inboard station lies inside the tank). */
static int tank_last_elem(void)
{
    pf_aircraft ac;
    pf_stations st;
    pf_a320(&ac);
    pf_wing_stations(&ac.wing, &st);
    int last = -1;
    for (int e = 0; e < FEM_N_ELEM; ++e)
        if (st.p[e][1] < FEM_A320_Y_TANK1 && st.p[e + 1][1] > FEM_A320_Y_TANK0) last = e;
    return last;
}

static int st_describe(fmu_vars *v)
{
    double x0[FEM_NX]; /* 2 kB: on the stack, no shared mutable state between instances */
    char err[256], name[64], desc[256];
    if (fem_a320_initial_design(x0, err, sizeof err) != 0) return -1;
    pf_aircraft ac;
    pf_stations st;
    pf_a320(&ac);
    pf_wing_stations(&ac.wing, &st);
    for (int k = 0; k < FEM_NX; ++k) {
        int e, j;
        x_elem(k, &e, &j);
        snprintf(name, sizeof name, "x[%d]", k);
        if (j < FEM_N_WALL)
            snprintf(desc, sizeof desc, "%s thickness, element %d (y %.3f..%.3f m); initial: fully-stressed sizing",
                     wall_name[j], e, st.p[e][1], st.p[e + 1][1]);
        else
            snprintf(desc, sizeof desc, "area of each stringer on the %s, element %d (y %.3f..%.3f m); initial: "
                     "fully-stressed sizing", wall_name[j - FEM_N_WALL], e, st.p[e][1], st.p[e + 1][1]);
        const size_t vr = fmu_add_real(v, name, offsetof(st_state, x) + (size_t)k * sizeof(double), FMU_INPUT,
                                       FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, x0[k], j < FEM_N_WALL ? "m" : "m2", desc);
        if (vr != (size_t)(ST_VR_X + k)) return -1;
        double lo, hi;
        fem_x_bounds(k, &lo, &hi);
        fmu_set_range(v, vr, lo, hi);
        if (j < FEM_N_WALL) fmu_set_display_unit(v, vr, "mm");
    }
    for (int i = 0; i < FEM_N_NODE; ++i)
        for (int c = 0; c < 6; ++c) {
            snprintf(name, sizeof name, "load[%d].%s", i, comp_f[c]);
            snprintf(desc, sizeof desc, "%s of the resultant aerodynamic load at wing station %d (y %.3f m), body "
                     "axes, about the station point%s", c < 3 ? "force" : "moment", i, st.p[i][1],
                     i == 0 ? " (the clamp: reacted directly, moves nothing)" : "");
            const size_t vr = fmu_add_real(v, name, offsetof(st_state, load) + (size_t)(6 * i + c) * sizeof(double),
                                           FMU_INPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, 0.0, unit_f[c], desc);
            if (vr != (size_t)(ST_VR_LOAD + 6 * i + c)) return -1;
            fmu_set_range(v, vr, -1e9, 1e9);
        }
    size_t vr = fmu_add_real(v, "nz", offsetof(st_state, nz), FMU_INPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, 1.0,
                             "1", "load factor along body z: inertia relief -nz g m of structure, fuel and engine");
    fmu_set_range(v, vr, -5.0, 10.0);
    vr = fmu_add_real(v, "fuel_wing", offsetof(st_state, fuel_wing), FMU_INPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT,
                      0.0, "kg", "fuel in this side's wing tank (y 1.98..13.5 m between the spars; bays fill in "
                      "proportion to their volume)");
    fmu_set_range(v, vr, 0.0, FEM_A320_FUEL_WING);
    if (vr != ST_VR_FUEL) return -1;
    for (int i = 0; i < FEM_N_NODE; ++i)
        for (int c = 0; c < 6; ++c) {
            snprintf(name, sizeof name, "disp[%d].%s", i, comp_u[c]);
            snprintf(desc, sizeof desc, "%s of wing station %d (y %.3f m), body axes", c < 3 ? "displacement" : "rotation",
                     i, st.p[i][1]);
            vr = fmu_add_real(v, name, offsetof(st_state, disp) + (size_t)(6 * i + c) * sizeof(double), FMU_OUTPUT,
                              FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, 0.0, unit_u[c], desc);
            if (vr != (size_t)(ST_VR_DISP + 6 * i + c)) return -1;
        }
    vr = fmu_add_real(v, "mass", offsetof(st_state, mass), FMU_OUTPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, 0.0, "kg",
                      "half-wing structural mass outboard of the side of body: box (skins, spars, stringers) + 10 % "
                      "fasteners, ribs, LE/TE secondary structure");
    if (vr != ST_VR_MASS) return -1;
    for (int kind = 0; kind < 3; ++kind) {
        const int nw = kind ? FEM_N_SKIN : FEM_N_WALL;
        for (int e = 0; e < FEM_N_ELEM; ++e)
            for (int j = 0; j < nw; ++j) {
                static const char *const kn[3] = {"g_stress", "g_panel", "g_stringer"};
                static const char *const kd[3] = {"von Mises SF s_vm / s_y - 1", "skin panel buckling "
                                                  "SF(-s)/s_cr + (SF tau/tau_cr)^2 - 1", "stringer column buckling "
                                                  "SF(-s)/s_euler - 1"};
                snprintf(name, sizeof name, "%s[%d,%d]", kn[kind], e, j);
                snprintf(desc, sizeof desc, "%s, KS over the patch (<= 0 feasible): %s, element %d", kd[kind],
                         wall_name[j], e);
                const size_t off = offsetof(st_state, crit) +
                                   (size_t)((kind == 0 ? 0 : (kind == 1 ? FEM_NC_VM : FEM_NC_VM + FEM_NC_PANEL)) +
                                            e * nw + j) * sizeof(double);
                vr = fmu_add_real(v, name, off, FMU_OUTPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, 0.0, "1", desc);
            }
    }
    if (vr != ST_VR_KS - 1) return -1;
    static const char *const ksn[3] = {"ks_stress", "ks_panel", "ks_stringer"};
    for (int kind = 0; kind < 3; ++kind)
        vr = fmu_add_real(v, ksn[kind], offsetof(st_state, ks) + (size_t)kind * sizeof(double), FMU_OUTPUT,
                          FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, 0.0, "1",
                          "KS aggregate (rho 80) of all patch criteria of this kind (<= 0 feasible)");
    vr = fmu_add_real(v, "tip_deflection", offsetof(st_state, tip_defl), FMU_OUTPUT, FMU_CONTINUOUS,
                      FMU_INITIAL_DEFAULT, 0.0, "m", "vertical (body z) displacement of the tip station");
    if (vr != ST_VR_TIP_DEFL) return -1;
    vr = fmu_add_real(v, "tip_twist", offsetof(st_state, tip_twist), FMU_OUTPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT,
                      0.0, "rad", "rotation of the tip station about body y, + nose up (streamwise twist)");
    fmu_set_display_unit(v, vr, "deg");
    return vr == ST_VR_TIP_TWIST ? 0 : -1;
}

static int st_work_create(void **work, void *state, const fmu_env *env)
{
    (void)state;
    char err[256];
    st_work *k = calloc(1, sizeof *k);
    if (!k) return -1;
    fem_wing_def def;
    fem_a320_def(&def);
    k->w = fem_wing_create(&def, err, sizeof err);
    if (!k->w) {
        fmu_log(env, FMU_ERROR, "logStatusError", "Structure: %s", err);
        free(k);
        return -1;
    }
    if (fem_wing_tank_last(k->w) != tank_last_elem()) { /* the declared pattern must be the core's */
        fmu_log(env, FMU_ERROR, "logStatusError", "Structure: tank reaches element %d in the model, %d in the "
                "declared dependencies", fem_wing_tank_last(k->w), tank_last_elem());
        fem_wing_free(&k->w);
        free(k);
        return -1;
    }
    *work = k;
    return 0;
}

static void st_work_free(void *work)
{
    st_work *k = work;
    if (!k) return;
    fem_wing_free(&k->w);
    free(k);
}

static void st_state_restored(void *state, void *work)
{
    (void)state;
    st_work *k = work;
    k->have_result = 0; /* the design key check refactorises when x changed */
}

/* Brings the factor and the result up to date with the state's inputs. */
static fmu_status st_update(st_state *s, st_work *k, const fmu_env *env)
{
    char err[256];
    if (!k->have_design || memcmp(k->x_fac, s->x, sizeof s->x) != 0) {
        k->have_design = 0;
        k->have_result = 0;
        if (fem_wing_set_design(k->w, s->x, err, sizeof err) != 0) {
            fmu_log(env, FMU_ERROR, "logStatusError", "Structure: %s", err);
            return FMU_ERROR;
        }
        memcpy(k->x_fac, s->x, sizeof s->x);
        k->have_design = 1;
    }
    if (!k->have_result || k->nz != s->nz || k->fuel != s->fuel_wing || memcmp(k->load, s->load, sizeof s->load) != 0) {
        k->have_result = 0;
        if (fem_wing_analyse(k->w, s->load, s->nz, s->fuel_wing, &k->r, err, sizeof err) != 0) {
            fmu_log(env, FMU_ERROR, "logStatusError", "Structure: %s", err);
            return FMU_ERROR;
        }
        memcpy(k->load, s->load, sizeof s->load);
        k->nz = s->nz;
        k->fuel = s->fuel_wing;
        k->have_result = 1;
    }
    return FMU_OK;
}

static fmu_status st_calculate(void *state, void *work, const fmu_env *env)
{
    st_state *s = state;
    st_work *k = work;
    const fmu_status rc = st_update(s, k, env);
    if (rc != FMU_OK) return rc;
    memcpy(s->disp, k->r.u, sizeof s->disp);
    s->mass = k->r.mass;
    memcpy(s->crit, k->r.crit, sizeof s->crit);
    memcpy(s->ks, k->r.ks, sizeof s->ks);
    s->tip_defl = k->r.tip_defl;
    s->tip_twist = k->r.tip_twist;
    return FMU_OK;
}

/* Element of a criterion output (-1 if the output is not a per-patch criterion). */
static int crit_elem(size_t vr)
{
    if (vr < ST_VR_CRIT || vr >= ST_VR_KS) return -1;
    const int c = (int)(vr - ST_VR_CRIT);
    if (c < FEM_NC_VM) return c / FEM_N_WALL;
    if (c < FEM_NC_VM + FEM_NC_PANEL) return (c - FEM_NC_VM) / FEM_N_SKIN;
    return (c - FEM_NC_VM - FEM_NC_PANEL) / FEM_N_SKIN;
}

/* Structural dependency (see the file comment); `tank_last` from tank_last_elem(). */
static int st_dep(size_t out, size_t in, int tank_last)
{
    if (out < ST_VR_DISP || out >= ST_N_VAR || in >= ST_N_IN) return 0;
    int ex = -1, node = -1, j;
    if (in < ST_VR_LOAD) x_elem((int)in, &ex, &j);
    else if (in < ST_VR_NZ) node = (int)(in - ST_VR_LOAD) / 6;
    if (out == ST_VR_MASS) return in < ST_VR_LOAD;
    if (out < ST_VR_MASS && (out - ST_VR_DISP) / 6 == 0) return 0; /* disp[0]: the clamp */
    if (node == 0) return 0;
    const int e = crit_elem(out);
    if (e < 0) return in != ST_VR_FUEL || tank_last >= 0; /* disp[i > 0], KS, tip */
    if (ex >= 0) return ex >= e;
    if (node > 0) return node > e;
    if (in == ST_VR_FUEL) return tank_last >= e;
    return 1; /* nz */
}

static int st_depends(const fmu_vars *vars, size_t output_vr, size_t input_vr)
{
    (void)vars;
    return st_dep(output_vr, input_vr, tank_last_elem()); /* no cache: no mutable global state */
}

/* Adds dv to the seed component of input vr. */
static void seed_add(fem_seed *s, size_t vr, double dv)
{
    if (vr < ST_VR_LOAD) s->dx[vr] += dv;
    else if (vr < ST_VR_NZ) s->dload[vr - ST_VR_LOAD] += dv;
    else if (vr == ST_VR_NZ) s->dnz += dv;
    else s->dfuel += dv;
}

static double result_at(const fem_result *d, size_t vr)
{
    if (vr < ST_VR_MASS) return d->u[vr - ST_VR_DISP];
    if (vr == ST_VR_MASS) return d->mass;
    if (vr < ST_VR_KS) return d->crit[vr - ST_VR_CRIT];
    if (vr < ST_VR_TIP_DEFL) return d->ks[vr - ST_VR_KS];
    if (vr == ST_VR_TIP_DEFL) return d->tip_defl;
    return d->tip_twist;
}

static fmu_status st_directional_derivative(void *state, void *work, const size_t *unknown, size_t n_unknown,
                                            const size_t *known, size_t n_known, const double *dv_known,
                                            double *dv_unknown, const fmu_env *env)
{
    st_state *s = state;
    st_work *k = work;
    fmu_status rc = st_update(s, k, env);
    if (rc != FMU_OK) return rc;
    for (size_t j = 0; j < n_known; ++j)
        if (known[j] >= ST_N_IN) {
            fmu_log(env, FMU_ERROR, "logStatusError", "Structure: value reference %zu is not an input", known[j]);
            return FMU_ERROR;
        }
    for (size_t i = 0; i < n_unknown; ++i)
        if (unknown[i] < ST_VR_DISP || unknown[i] >= ST_N_VAR) {
            fmu_log(env, FMU_ERROR, "logStatusError", "Structure: value reference %zu is not an output", unknown[i]);
            return FMU_ERROR;
        }
    fem_seed *seed = malloc(sizeof *seed);
    fem_result *d = malloc(sizeof *d);
    if (!seed || !d) {
        free(seed);
        free(d);
        fmu_log(env, FMU_ERROR, "logStatusError", "Structure: out of memory in directional derivative");
        return FMU_ERROR;
    }
    /* One call: the core differentiates the criteria of element e with the seed restricted to the inputs
     * they depend on (the same pattern as st_dep, checked at instantiation), the other outputs with the
     * whole seed; when no criterion or KS value is asked, the motions, mass and tip values alone. */
    memset(seed, 0, sizeof *seed);
    for (size_t j = 0; j < n_known; ++j) seed_add(seed, known[j], dv_known[j]);
    int criteria = 0;
    for (size_t i = 0; i < n_unknown; ++i) criteria |= unknown[i] >= ST_VR_CRIT && unknown[i] < ST_VR_TIP_DEFL;
    char err[256];
    if ((criteria ? fem_wing_derivative_split : fem_wing_derivative_motions)(k->w, s->load, s->nz, s->fuel_wing,
                                                                           &k->r, 1, seed, d, err, sizeof err) != 0) {
        fmu_log(env, FMU_ERROR, "logStatusError", "Structure: %s", err);
        rc = FMU_ERROR;
    } else
        for (size_t i = 0; i < n_unknown; ++i) dv_unknown[i] = result_at(d, unknown[i]);
    free(seed);
    free(d);
    return rc;
}

const fmu_unit fmu_this_unit = {
    .model_identifier = "Structure",
    .model_name = "aerocosim Structure",
    .description = "Starboard wing box of an A320-class aircraft as a clamped Euler-Bernoulli beam (19 elements on "
                   "the 20 wing stations): 266 patch-wise design variables (114 skin thicknesses, 38 spar web "
                   "thicknesses, 114 stringer areas), station loads with inertia relief (structure, fuel, engine), "
                   "station motions, half-wing mass, von Mises and buckling criteria with exact derivatives",
    .state_size = sizeof(st_state),
    .can_handle_variable_step = 1,
    .default_start = 0.0,
    .default_stop = 1.0,
    .default_step = 1.0,
    .log_categories = NULL,
    .describe = st_describe,
    .work_create = st_work_create,
    .work_free = st_work_free,
    .calculate = st_calculate,
    .do_step = NULL,
    .directional_derivative = st_directional_derivative,
    .depends = st_depends,
    .state_restored = st_state_restored,
};
