/* opt_study.c: the study's problems assembled from trimmed aeroelastic load cases and their total derivatives.
 *
 * Equations, scaling and sparsity: opt_study.h. Units: x in m and m^2, angles in rad, OWE in kg.
 */
#include "opt_study.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mst_deriv_loads.h"
#include "mst_deriv_mission_coupled.h"
#include "mst_deriv_samples.h"
#include "mst_mission.h"
#include "mst_mission_design.h"
#include "mst_mission_program.h"
#include "mst_point.h"
#include "opt_aggregate.h"
#include "planform.h"

static const char *const opt_obj_names[OPT_OBJ_N] = {"owe", "drag2", "drag6", "ld2", "ld6", "breguet",
                                                     "fuel", "range", "fuel+profile", "profile"};

const char *opt_objective_name(opt_objective o)
{
    return o >= 0 && o < OPT_OBJ_N ? opt_obj_names[o] : "?";
}

int opt_objective_parse(const char *name, opt_objective *o)
{
    for (int k = 0; k < OPT_OBJ_N; ++k)
        if (strcmp(name, opt_obj_names[k]) == 0) {
            *o = (opt_objective)k;
            return 0;
        }
    return -1;
}

typedef struct opt_lc {
    const mst_load_case *lc;
    double r_scale[2];        /* 1/N, 1/(N m): R_n / (m g), R_m / (m g c_ref), m the start's total mass */
} opt_lc;

struct opt_study {
    mst_system *s;
    const mst_case *c;
    opt_study_settings set;
    mst_point_settings pset;
    opt_lc *lcs;
    int n_lc;
    int n_x;                  /* Structure design variables */
    int n;                    /* n_x (+ 2 n_lc in the study's formulation) */
    int m;                    /* constraints */
    opt_agg agg;              /* the criteria rows (--constraints): rows 0..agg.n_rows-1 */
    const char **ids;         /* n_lc: the selected load cases' ids (row names) */
    int r_rot;                /* first rotation validity row (one per load case) */
    int r_res;                /* study: first trim residual row (two per load case) */
    double rot_max;           /* rad: the case's rotation_max (mst_point's validity) */
    double *x0, *lo, *up, *xs, *glo, *gup;
    int *jrow, *jcol, nnz;
    char (*names)[32];
    unsigned mass_vr;
    int n_samples;            /* sampled objectives: 2 or 6 points; 0 for owe */
    mst_deriv_samples smp;    /* the fixed sample states */
    double owe_ref, mass_ref; /* kg: Trim's m_owe_ref and m_wing_half_ref */
    size_t *idx;              /* n_lc indices of the selected load cases in the case file */
    double *alpha, *delta_e;  /* n_lc scratch: the study's trim variables (rad) */
    double viol0;             /* largest criterion of the starting design (> 0: infeasible start) */
    int viol0_row;
    int mission;              /* fuel, range, fuel+profile, profile: a mission objective and its constraints */
    int n_mv, k_mv;           /* mission variables x[k_mv .. k_mv + n_mv - 1] (the last ones; range: 1, the
                               * cruise length; fuel+profile, profile: the 12 of mst_mission_design.h) */
    int mv[MST_DMS_N_DESIGN]; /* their mission design indices (mst_dms_design_name) */
    double mv_ref[MST_DMS_N_DESIGN]; /* the program's values of all 12 (those not in x stay) */
    int n_mrow;               /* mission rows: 3, and range >= reference where the initial fuel moves */
    double range_ref;         /* m: the start's range on the reference program (fuel+profile, profile) */
    int n_struct;             /* Structure's design variables (n_x, or 0 in x for profile: held at xfix) */
    double *xfix;             /* n_struct: the structure of the start design */
    int m_lc;                 /* rows of the load cases (the mission's follow) */
    mst_mission_program prog;
    mst_mission_settings mset;/* the fixed grid: t_est of the initial design */
    double fuel0, reserve, mtow; /* kg: start.fuel_kg, start.min_landing_fuel_kg, start.tow_kg */
    double *mx;               /* n: the variables of the cached mission */
    int m_valid, m_has_grad;
    double mval[MST_DMS_N];   /* kg, m, kg, kg, m (mst_dms_fn) */
    double *mgrad;            /* MST_DMS_N rows of n_x */
    double mv_grad[MST_DMS_N][MST_DMS_N_DESIGN]; /* d / d mission variable i (SI units) */
    opt_problem p;
    char err[1024];
};

/* Sets the design into Structure; a value outside its declared range is refused here, an evaluation error,
 * without calling the FMU (which would enter FMI's error state and refuse every later call). */
static int opt_set_x(opt_study *st, const double *x)
{
    if (st->n_x == 0) return 0; /* profile: the structure stays as applied */
    for (int k = 0; k < st->n_x; ++k)
        if (!(x[k] >= st->lo[k] && x[k] <= st->up[k])) {
            snprintf(st->err, sizeof st->err, "design variable %s = %.17g outside its range [%.17g, %.17g]",
                     st->names[k], x[k], st->lo[k], st->up[k]);
            return -1;
        }
    return mst_deriv_set_design(st->s, x, (size_t)st->n_x, st->err, sizeof st->err);
}

int opt_study_owe(opt_study *st, const double *x, double *owe)
{
    double mass;
    if (opt_set_x(st, x) || mst_fmu_get_real(mst_system_unit(st->s, MST_ROLE_STRUCTURE), &st->mass_vr, 1, &mass) >= 3)
        return -1;
    *owe = st->owe_ref + 2 * (mass - st->mass_ref);
    return 0;
}

static int opt_eval_objective(opt_study *st, const double *x, double *f, double *grad);

/* The selected load cases at design x (and, in the study's formulation, the trim variables of x), with or
 * without derivatives (acs_deriv's mst_deriv_loads_*: the same analysis either way). 0, or -1 with st->err. */
static int opt_cases(opt_study *st, const double *x, int with_derivs, mst_deriv_lc_result *r)
{
    char e[4096];
    memset(r, 0, sizeof *r);
    if (opt_set_x(st, x)) return -1;
    int rc;
    if (st->set.trim == OPT_TRIM_STUDY) {
        for (int k = 0; k < st->n_lc; ++k) {
            st->alpha[k] = x[st->n_x + 2 * k];
            st->delta_e[k] = x[st->n_x + 2 * k + 1];
        }
        rc = mst_deriv_loads_study(st->s, &st->pset, st->idx, (size_t)st->n_lc, st->alpha, st->delta_e,
                                   (size_t)st->n_x, with_derivs, r, e, sizeof e);
    } else
        rc = mst_deriv_loads_nested(st->s, &st->pset, st->idx, (size_t)st->n_lc, (size_t)st->n_x, with_derivs, r, e,
                                    sizeof e);
    if (rc) snprintf(st->err, sizeof st->err, "%.1000s", e);
    return rc;
}

/* The mission at design x (fuel), values and, if need_grad, gradients over x; cached by x (Ipopt asks for
 * the derivatives at the x whose values it has). 0, or -1 with st->err. */
static int opt_mission(opt_study *st, const double *x, int need_grad)
{
    const size_t nx = (size_t)st->n_x;
    if (st->m_valid && (st->m_has_grad || !need_grad) && memcmp(st->mx, x, (size_t)st->n * sizeof *x) == 0)
        return 0;
    st->m_valid = 0;
    if (opt_set_x(st, x)) return -1;
    char e[2048];
    if (st->n_mv) { /* the program at x's mission variables (the others at the program's values) */
        double v[MST_DMS_N_DESIGN];
        memcpy(v, st->mv_ref, sizeof v);
        for (int i = 0; i < st->n_mv; ++i) v[st->mv[i]] = x[st->k_mv + i];
        if (mst_mission_design_set(&st->prog, v, st->err, sizeof st->err)) return -1;
        st->fuel0 = v[0];
    }
    int rc;
    if (need_grad) {
        mst_deriv_mission_coupled d;
        rc = mst_deriv_mission_coupled_run(st->s, &st->prog, &st->mset, &st->pset, st->fuel0, nx, &d, e, sizeof e);
        if (rc == 0) {
            memcpy(st->mval, d.m.value, sizeof st->mval);
            if (nx) memcpy(st->mgrad, d.d_struct, MST_DMS_N * nx * sizeof *st->mgrad);
            for (int k = 0; k < MST_DMS_N; ++k)
                for (int i = 0; i < st->n_mv; ++i) st->mv_grad[k][i] = d.d_design[k][st->mv[i]];
            mst_deriv_mission_coupled_free(&d);
        }
    } else {
        mst_mission_result res;
        rc = mst_deriv_mission_coupled_fly(st->s, &st->prog, &st->mset, &st->pset, st->fuel0, &res, e, sizeof e);
        if (rc == 0) { /* the values as mst_deriv_mission defines them */
            size_t i_max = 0;
            for (size_t i = 1; i < res.n_rows; ++i)
                if (res.rows[i].altitude > res.rows[i_max].altitude) i_max = i;
            st->mval[MST_DMS_TRIP_FUEL] = res.trip_fuel;
            st->mval[MST_DMS_RANGE] = res.range;
            st->mval[MST_DMS_LANDING_FUEL] = res.rows[res.n_rows - 1].fuel;
            st->mval[MST_DMS_TOW] = res.mass_start;
            st->mval[MST_DMS_MAX_ALTITUDE] = res.rows[i_max].altitude;
            mst_mission_result_free(&res);
        }
    }
    if (rc) {
        snprintf(st->err, sizeof st->err, "mission: %.1000s", e);
        return -1;
    }
    for (int k = 0; k < MST_DMS_N; ++k)
        if (!isfinite(st->mval[k])) {
            snprintf(st->err, sizeof st->err, "mission: %s is not finite", mst_dms_name[k]);
            return -1;
        }
    memcpy(st->mx, x, (size_t)st->n * sizeof *x);
    st->m_valid = 1;
    st->m_has_grad = need_grad;
    return 0;
}

/* The mission constraints (opt_study.h) from the cached mission: values into g, and, if jac is not NULL,
 * their n_x-column rows into jac (row-major). */
static void opt_mission_rows(const opt_study *st, double *g, double *jac)
{
    const size_t nx = (size_t)st->n_x;
    const struct {
        int fn;
        double sign, ref;
    } row[OPT_N_MISSION_CON_MAX] = {{MST_DMS_LANDING_FUEL, -1.0, st->reserve}, {MST_DMS_TOW, 1.0, st->mtow},
                                    {MST_DMS_MAX_ALTITUDE, 1.0, MST_CEILING_M}, {MST_DMS_RANGE, -1.0, st->range_ref}};
    for (int q = 0; q < st->n_mrow; ++q) {
        g[q] = row[q].sign * (st->mval[row[q].fn] - row[q].ref) / row[q].ref;
        if (jac) {
            const size_t w = nx + (size_t)st->n_mv; /* the row's declared columns */
            for (size_t c = 0; c < nx; ++c)
                jac[(size_t)q * w + c] = row[q].sign * st->mgrad[(size_t)row[q].fn * nx + c] / row[q].ref;
            for (int i = 0; i < st->n_mv; ++i)
                jac[(size_t)q * w + nx + (size_t)i] = row[q].sign * st->mv_grad[row[q].fn][i] / row[q].ref;
        }
    }
}

double opt_study_trip_fuel(const opt_study *st, const double *x)
{
    return st->mission && st->m_valid && memcmp(st->mx, x, (size_t)st->n * sizeof *x) == 0 ? st->mval[MST_DMS_TRIP_FUEL]
                                                                                          : NAN;
}

/* Whether a criteria row (members of the aggregate) involves load case k (study: its trim columns). */
static int opt_row_has_case(const opt_study *st, int row, int k)
{
    for (int q = st->agg.start[row]; q < st->agg.start[row + 1]; ++q)
        if (st->agg.mem_case[q] == k) return 1;
    return 0;
}

/* The load cases' rows from r: criteria aggregates, rotation validity, study trim residuals; with jac not NULL
 * also their Jacobian values in the declared order (opt_study_create: each row's n_x design columns, then
 * in the study formulation the trim columns of its load cases, in case order). Returns the next value. */
static double *opt_lc_rows(opt_study *st, const mst_deriv_lc_result *r, double *g, double *jac)
{
    const size_t nx = (size_t)st->n_x, nc = MST_DJ_N_CRIT, nr = MST_DL_N_ROT;
    const int study = st->set.trim == OPT_TRIM_STUDY;
    opt_agg_eval(&st->agg, r->g, nc, g);
    for (int k = 0; k < st->n_lc; ++k) {
        g[st->r_rot + k] = opt_rotation_row(r->rot + (size_t)k * nr, (int)nr, st->rot_max, OPT_KS_RHO, NULL);
        if (study) {
            g[st->r_res + 2 * k] = r->residual[2 * k] * st->lcs[k].r_scale[0];
            g[st->r_res + 2 * k + 1] = r->residual[2 * k + 1] * st->lcs[k].r_scale[1];
        }
    }
    if (!jac) return NULL;
    double *v = jac;
    for (int row = 0; row < st->agg.n_rows; ++row) {
        opt_agg_jac(&st->agg, row, -1, r->dg_dx, nc * nx, nc, nx, v);
        v += nx;
        for (int k = 0; study && k < st->n_lc; ++k)
            if (opt_row_has_case(st, row, k)) {
                opt_agg_jac(&st->agg, row, k, r->dg_dp, nc * 2, nc, 2, v);
                v += 2;
            }
    }
    for (int k = 0; k < st->n_lc; ++k) {
        double drot[MST_DL_N_ROT];
        opt_rotation_row(r->rot + (size_t)k * nr, (int)nr, st->rot_max, OPT_KS_RHO, drot);
        const double *dx = r->drot_dx + (size_t)k * nr * nx;
        for (size_t c = 0; c < nx; ++c) {
            double a = 0.0;
            for (size_t q = 0; q < nr; ++q) a += drot[q] * dx[q + nr * c];
            *v++ = a;
        }
        for (size_t p = 0; study && p < 2; ++p) {
            double a = 0.0;
            for (size_t q = 0; q < nr; ++q) a += drot[q] * r->drot_dp[(size_t)k * nr * 2 + q + nr * p];
            *v++ = a;
        }
    }
    for (size_t k = 0; study && k < (size_t)st->n_lc; ++k)
        for (int q = 0; q < 2; ++q) {
            const double sc = st->lcs[k].r_scale[q];
            for (size_t c = 0; c < nx; ++c) *v++ = sc * r->dr_dx[k * 2 * nx + 2 * c + (size_t)q];
            *v++ = sc * r->dr_dp[k * 4 + (size_t)q];
            *v++ = sc * r->dr_dp[k * 4 + 2 + (size_t)q];
        }
    return v;
}

static int opt_eval(void *u, const double *x, double *f, double *g)
{
    opt_study *st = u;
    mst_deriv_lc_result r;
    memset(&r, 0, sizeof r);
    if (opt_eval_objective(st, x, f, NULL) || (st->n_lc && opt_cases(st, x, 0, &r))) return 1;
    opt_lc_rows(st, &r, g, NULL);
    mst_deriv_lc_result_free(&r);
    if (st->mission) opt_mission_rows(st, g + st->m_lc, NULL);
    return 0;
}

/* Gradient and the Jacobian values in the declared order (opt_lc_rows, then the mission's rows). */
static int opt_eval_deriv(void *u, const double *x, double *grad, double *jac)
{
    opt_study *st = u;
    double f;
    memset(grad, 0, (size_t)st->n * sizeof *grad);
    if (opt_eval_objective(st, x, &f, grad)) return 1;
    mst_deriv_lc_result r;
    memset(&r, 0, sizeof r);
    if (st->n_lc && opt_cases(st, x, 1, &r)) return 1;
    double *g = malloc((size_t)(st->m ? st->m : 1) * sizeof *g);
    if (!g) {
        mst_deriv_lc_result_free(&r);
        snprintf(st->err, sizeof st->err, "out of memory");
        return 1;
    }
    double *v = opt_lc_rows(st, &r, g, jac);
    mst_deriv_lc_result_free(&r);
    if (st->mission) opt_mission_rows(st, g + st->m_lc, v);
    free(g);
    return 0;
}

/* The objective at x and, if grad is not NULL, its gradient over the n_x design variables (the rest 0). */
static int opt_eval_objective(opt_study *st, const double *x, double *f, double *grad)
{
    char e[2048];
    if (st->mission) { /* trip fuel; range: minus the range (maximised) */
        if (opt_mission(st, x, grad != NULL)) return -1;
        const int range = st->set.objective == OPT_OBJ_RANGE;
        const int fn = range ? MST_DMS_RANGE : MST_DMS_TRIP_FUEL;
        const double sign = range ? -1.0 : 1.0;
        *f = sign * st->mval[fn];
        if (grad) {
            for (int k = 0; k < st->n_x; ++k) grad[k] = sign * st->mgrad[(size_t)fn * (size_t)st->n_x + (size_t)k];
            for (int i = 0; i < st->n_mv; ++i) grad[st->k_mv + i] = sign * st->mv_grad[fn][i];
        }
        return 0;
    }
    if (st->n_samples == 0) {
        if (!grad) return opt_study_owe(st, x, f) ? -1 : 0;
        if (opt_set_x(st, x) || mst_deriv_owe(st->s, (size_t)st->n_x, f, grad, e, sizeof e)) {
            snprintf(st->err, sizeof st->err, "OWE: %.1000s", e);
            return -1;
        }
        return 0;
    }
    if (opt_set_x(st, x)) return -1;
    mst_deriv_samples_out o;
    memset(&o, 0, sizeof o);
    const opt_objective obj = st->set.objective;
    double **slot = obj == OPT_OBJ_DRAG2 || obj == OPT_OBJ_DRAG6 ? &o.d_psi_drag
                    : obj == OPT_OBJ_BREGUET                    ? &o.d_range
                                                                : &o.d_psi_ld;
    if (grad) *slot = grad;
    if (mst_deriv_samples_eval(st->s, &st->smp, &st->pset, (size_t)st->n_x, &o, e, sizeof e)) {
        snprintf(st->err, sizeof st->err, "sample points: %.1000s", e);
        return -1;
    }
    /* minimise drag; maximise L/D and range (Ipopt minimises: the sign turns) */
    const double sign = slot == &o.d_psi_drag ? 1.0 : -1.0;
    *f = sign * (slot == &o.d_psi_drag ? o.psi_drag : slot == &o.d_range ? o.range : o.psi_ld);
    if (grad && sign < 0)
        for (int k = 0; k < st->n_x; ++k) grad[k] = -grad[k];
    return 0;
}

/* The fixed sample states: from the file if it exists, else from the reference mission flown with the
 * design the system holds (the initial design), then saved. 0, or -1 with err. */
static int opt_samples(opt_study *st, char *err, size_t err_len)
{
    const char *file = st->set.samples_file;
    FILE *probe = file ? fopen(file, "r") : NULL;
    if (probe) {
        fclose(probe);
        return mst_deriv_samples_load(file, &st->smp, err, err_len) ? -1 : (st->smp.n == st->n_samples ? 0 :
               (snprintf(err, err_len, "%s: %d sample points, the objective needs %d", file, st->smp.n,
                         st->n_samples), -1));
    }
    mst_mission_program prog;
    mst_mission_coupled mc;
    mst_mission_result res;
    memset(&res, 0, sizeof res);
    const char *mfile = mst_case_mission_file(st->c);
    int rc = -1;
    if (!mfile) {
        snprintf(err, err_len, "%s: the case names no mission file (the sample points need it)", mst_case_dir(st->c));
        return -1;
    }
    mst_mission_settings ms;
    mst_mission_settings_default(&ms);
    if (mst_mission_program_load(mfile, &prog, err, err_len) || mst_mission_program_set_reserve(&prog, st->set.mission_reserve) ||
        mst_mission_coupled_prepare(st->s, &prog, &mc, err, err_len) ||
        mst_mission_run(mc.mission, &ms, mst_mission_coupled_aero, &mc, &res, err, err_len) ||
        mst_deriv_samples_from_mission(&res, &mc, st->n_samples, &st->smp, err, err_len))
        goto out;
    if (file && mst_deriv_samples_save(&st->smp, file, err, err_len)) goto out;
    rc = 0;
out:
    mst_mission_result_free(&res);
    return rc;
}

static int opt_extra(void *u, const double *x, double *v)
{
    opt_study *st = u;
    if (st->mission) { /* the accepted iterate's mission is cached (its derivatives were just asked for) */
        if (opt_mission(st, x, 0)) return -1;
        v[1] = st->mval[MST_DMS_TRIP_FUEL];
    }
    return opt_study_owe(st, x, &v[0]);
}

/* fuel: the program with its fixed initial fuel, reserve and MTOW, and the fixed grid of the design the
 * system holds (the initial one). 0, or -1 with err. */
static int opt_mission_setup(opt_study *st, char *err, size_t err_len)
{
    const char *mfile = mst_case_mission_file(st->c);
    if (!mfile) {
        snprintf(err, err_len, "%s: the case names no mission file (objective fuel needs it)", mst_case_dir(st->c));
        return -1;
    }
    if (mst_mission_program_load(mfile, &st->prog, err, err_len) ||
        mst_mission_program_set_reserve(&st->prog, st->set.mission_reserve))
        return -1;
    if (!st->prog.has_fuel0 || !st->prog.has_min_landing_fuel) {
        snprintf(err, err_len, "%s: start.%s missing: objective fuel needs the fixed initial fuel and the reserve "
                 "(aerocosim reserve writes both)", mfile, st->prog.has_fuel0 ? "min_landing_fuel_kg" : "fuel_kg");
        return -1;
    }
    if (!(st->prog.tow > 0)) {
        snprintf(err, err_len, "%s: start.tow_kg = %g: must be > 0 (the MTOW constraint)", mfile, st->prog.tow);
        return -1;
    }
    st->fuel0 = st->prog.fuel0;
    st->reserve = st->prog.min_landing_fuel;
    st->mtow = st->prog.tow;
    mst_mission_settings_default(&st->mset);
    st->mset.scheme = (mst_mission_scheme)st->set.mission_scheme;
    st->mset.n_steps = st->set.mission_steps > 0 ? st->set.mission_steps : 100;
    st->mset.split_switches = 0; /* the derivative needs a fixed step layout (mst_deriv_mission.h) */
    mst_mission_coupled mc;
    if (mst_mission_coupled_prepare(st->s, &st->prog, &mc, err, err_len))
        return -1;
    if (st->set.mission_t_est > 0.0)
        st->mset.t_est = st->set.mission_t_est;
    else if (mst_mission_estimate_time(mc.mission, NULL, &st->mset.t_est, err, err_len))
        return -1;
    st->mx = malloc((size_t)st->n * sizeof *st->mx);
    st->mgrad = malloc(((size_t)st->n_x + 1) * MST_DMS_N * sizeof *st->mgrad);
    if (!st->mx || !st->mgrad) {
        snprintf(err, err_len, "out of memory");
        return -1;
    }
    return 0;
}

static int opt_select(opt_study *st, const mst_load_case *l)
{
    const char *list = st->set.load_cases;
    if (!list) return 1;
    const size_t n = strlen(l->id);
    for (const char *p = list; *p;) {
        const char *q = strchr(p, ',');
        const size_t len = q ? (size_t)(q - p) : strlen(p);
        if (len == n && strncmp(p, l->id, n) == 0) return 1;
        p += len + (q ? 1 : 0);
    }
    return 0;
}

opt_study *opt_study_create(mst_system *s, const mst_case *c, const opt_study_settings *set, char *err,
                            size_t err_len)
{
    opt_study *st = calloc(1, sizeof *st);
    if (!st) {
        snprintf(err, err_len, "out of memory");
        return NULL;
    }
    st->s = s;
    st->c = c;
    st->set = *set;
    mst_point_settings_from_case(c, &st->pset);
    if (set->point) st->pset = *set->point;
    const int profile = set->objective == OPT_OBJ_PROFILE; /* mission variables only, no load case */
    st->mission = set->objective == OPT_OBJ_FUEL || set->objective == OPT_OBJ_RANGE ||
                  set->objective == OPT_OBJ_FUEL_PROFILE || profile;
    st->n_mv = set->objective == OPT_OBJ_RANGE ? 1 : set->objective == OPT_OBJ_FUEL_PROFILE || profile ? MST_DMS_N_DESIGN : 0;
    for (int i = 0; i < st->n_mv; ++i) st->mv[i] = st->n_mv == 1 ? MST_DMS_N_DESIGN - 1 : i; /* range: cruise 3.3 */
    st->n_mrow = st->n_mv == MST_DMS_N_DESIGN ? OPT_N_MISSION_CON_MAX : OPT_N_MISSION_CON;
    st->n_samples = set->objective == OPT_OBJ_OWE || st->mission                  ? 0
                    : set->objective == OPT_OBJ_DRAG2 || set->objective == OPT_OBJ_LD2 ? 2
                                                                                   : 6;
    const int study = set->trim == OPT_TRIM_STUDY;
    mst_fmu *str = mst_system_unit(s, MST_ROLE_STRUCTURE), *trim = mst_system_unit(s, MST_ROLE_TRIM);
    if (!str || !trim) {
        snprintf(err, err_len, "case %s: optimisation needs a structure and a trim unit", mst_case_dir(c));
        goto fail;
    }
    const size_t n_all = mst_case_n_load_cases(c);
    st->lcs = calloc(n_all ? n_all : 1, sizeof *st->lcs);
    st->idx = calloc(n_all ? n_all : 1, sizeof *st->idx);
    st->alpha = calloc(n_all ? n_all : 1, sizeof *st->alpha);
    st->delta_e = calloc(n_all ? n_all : 1, sizeof *st->delta_e);
    st->ids = calloc(n_all ? n_all : 1, sizeof *st->ids);
    if (!st->lcs || !st->idx || !st->alpha || !st->delta_e || !st->ids) goto oom;
    for (size_t k = 0; k < n_all; ++k) {
        const mst_load_case *l = mst_case_load_case(c, k);
        if (profile || !opt_select(st, l)) continue; /* profile: the criteria do not move with the profile */
        st->idx[st->n_lc] = k;
        st->ids[st->n_lc] = l->id;
        st->lcs[st->n_lc++].lc = l;
    }
    if (st->n_lc == 0 && !profile) {
        snprintf(err, err_len, "--load-cases \"%s\": names none of the case's load cases", set->load_cases);
        goto fail;
    }
    if (mst_system_vr(s, MST_ROLE_STRUCTURE, "mass", &st->mass_vr)) {
        snprintf(err, err_len, "Structure has no output mass");
        goto fail;
    }
    if (mst_fmu_get_by_name(trim, "m_owe_ref", &st->owe_ref) >= 3 ||
        mst_fmu_get_by_name(trim, "m_wing_half_ref", &st->mass_ref) >= 3) {
        snprintf(err, err_len, "Trim has no m_owe_ref / m_wing_half_ref");
        goto fail;
    }
    st->n_struct = (int)mst_deriv_n_design(s);
    st->n_x = profile ? 0 : st->n_struct;
    st->n = st->n_x + (study ? 2 * st->n_lc : 0);
    st->k_mv = st->n; /* the mission variables are the last ones */
    st->n += st->n_mv;
    if (opt_agg_init(&st->agg, set->constraints, st->n_lc, OPT_KS_RHO)) goto oom;
    st->rot_max = mst_case_get_settings(c)->rotation_max;
    st->r_rot = st->agg.n_rows;
    st->r_res = st->r_rot + st->n_lc;
    st->m_lc = st->r_res + (study ? 2 * st->n_lc : 0);
    st->m = st->m_lc + (st->mission ? st->n_mrow : 0);
    st->nnz = st->m_lc * st->n_x + (st->m - st->m_lc) * (st->n_x + st->n_mv);
    if (study) { /* each row's trim columns: its load cases' (opt_lc_rows) */
        for (int row = 0; row < st->agg.n_rows; ++row)
            for (int k = 0; k < st->n_lc; ++k) st->nnz += 2 * opt_row_has_case(st, row, k);
        st->nnz += 2 * st->n_lc + 2 * 2 * st->n_lc; /* rotation rows and trim residual rows: their case's */
    }
    st->x0 = malloc((size_t)st->n * sizeof *st->x0);
    st->lo = malloc((size_t)st->n * sizeof *st->lo);
    st->up = malloc((size_t)st->n * sizeof *st->up);
    st->xs = malloc((size_t)st->n * sizeof *st->xs);
    st->names = malloc((size_t)st->n * sizeof *st->names);
    st->glo = malloc((size_t)st->m * sizeof *st->glo);
    st->gup = malloc((size_t)st->m * sizeof *st->gup);
    st->jrow = malloc((size_t)st->nnz * sizeof *st->jrow);
    st->jcol = malloc((size_t)st->nnz * sizeof *st->jcol);
    st->xfix = malloc(((size_t)st->n_struct + 1) * sizeof *st->xfix);
    if (!st->xfix || !st->x0 || !st->lo || !st->up || !st->xs || !st->names || !st->glo || !st->gup || !st->jrow || !st->jcol)
        goto oom;
    if (mst_deriv_get_design(s, st->xfix, (size_t)st->n_struct, err, err_len)) goto fail;
    memcpy(st->x0, st->xfix, (size_t)st->n_x * sizeof *st->x0);
    const mst_md *md = mst_fmu_md(str);
    for (int k = 0; k < st->n_x; ++k) {
        snprintf(st->names[k], sizeof st->names[k], "x[%d]", k);
        const mst_var *v = NULL;
        for (size_t i = 0; i < md->n_vars && !v; ++i)
            if (strcmp(md->vars[i].name, st->names[k]) == 0) v = &md->vars[i];
        if (!v || !v->has_min || !v->has_max || !(v->min > 0)) {
            snprintf(err, err_len, "Structure's %s: needs a declared min > 0 and max (the gauges)", st->names[k]);
            goto fail;
        }
        st->lo[k] = v->min;
        st->up[k] = v->max;
        st->xs[k] = 1.0 / st->x0[k];
    }
    /* trim every case once: feasibility report, the study's initial alpha, delta_e, residual scales */
    double owe0;
    if (opt_study_owe(st, st->x0, &owe0)) {
        snprintf(err, err_len, "%s", st->err);
        goto fail;
    }
    st->viol0 = -INFINITY;
    if (st->n_lc) {
        const mst_case_settings *cs = mst_case_get_settings(c);
        pf_aircraft ac;
        pf_a320(&ac); /* c_ref of the shared planform: the moment residual's length scale */
        mst_deriv_lc_result r;
        char e[4096];
        if (mst_deriv_loads_nested(s, &st->pset, st->idx, (size_t)st->n_lc, (size_t)st->n_x, 0, &r, e, sizeof e)) {
            snprintf(err, err_len, "initial design: %.3000s", e);
            goto fail;
        }
        st->viol0 = -INFINITY;
        double *g0 = malloc((size_t)st->m_lc * sizeof *g0);
        if (!g0) {
            mst_deriv_lc_result_free(&r);
            goto oom;
        }
        opt_lc_rows(st, &r, g0, NULL); /* the rows Ipopt sees (the residual rows before r_scale is set: unused) */
        for (int row = 0; row < st->r_res; ++row)
            if (g0[row] > st->viol0) st->viol0 = g0[row], st->viol0_row = row;
        free(g0);
        for (int k = 0; k < st->n_lc; ++k) {
            /* Trim's total mass at the start design: OWE + payload + fuel */
            const double mg = (owe0 + st->lcs[k].lc->payload + st->lcs[k].lc->fuel) * 9.80665; /* standard gravity */
            st->lcs[k].r_scale[0] = 1.0 / mg;
            st->lcs[k].r_scale[1] = 1.0 / (mg * ac.c_ref);
            if (study) {
                const int a = st->n_x + 2 * k;
                st->x0[a] = r.alpha[k];
                st->x0[a + 1] = r.delta_e[k];
                st->lo[a] = -cs->alpha_max;
                st->up[a] = cs->alpha_max;
                st->lo[a + 1] = -cs->delta_e_max;
                st->up[a + 1] = cs->delta_e_max;
                st->xs[a] = st->xs[a + 1] = 10.0;
                snprintf(st->names[a], sizeof st->names[a], "%s.alpha", st->lcs[k].lc->id);
                snprintf(st->names[a + 1], sizeof st->names[a + 1], "%s.delta_e", st->lcs[k].lc->id);
            }
        }
        mst_deriv_lc_result_free(&r);
    }
    int q = 0;
    for (int row = 0; row < st->m_lc; ++row) { /* the order of opt_lc_rows */
        st->glo[row] = row < st->r_res ? -2e19 : 0.0; /* criteria and validity <= 0; trim residuals = 0 */
        st->gup[row] = 0.0;
        for (int cidx = 0; cidx < st->n_x; ++cidx) st->jrow[q] = row, st->jcol[q++] = cidx;
        for (int k = 0; study && k < st->n_lc; ++k) {
            const int has = row < st->r_rot ? opt_row_has_case(st, row, k)
                            : row < st->r_res ? row - st->r_rot == k
                                              : (row - st->r_res) / 2 == k;
            if (!has) continue;
            st->jrow[q] = row, st->jcol[q++] = st->n_x + 2 * k;
            st->jrow[q] = row, st->jcol[q++] = st->n_x + 2 * k + 1;
        }
    }
    for (int row = st->m_lc; row < st->m; ++row) { /* the mission's rows: dense over the design */
        st->glo[row] = -2e19;
        st->gup[row] = 0.0;
        for (int cidx = 0; cidx < st->n_x; ++cidx) st->jrow[q] = row, st->jcol[q++] = cidx;
        for (int i = 0; i < st->n_mv; ++i) st->jrow[q] = row, st->jcol[q++] = st->k_mv + i;
    }
    double f0 = owe0;
    if (st->mission) {
        fprintf(stderr, "optimise: flying the mission of the start design (%s, %d steps)\n",
                mst_mission_scheme_name(st->mset.scheme), st->set.mission_steps > 0 ? st->set.mission_steps : 100);
        if (opt_mission_setup(st, err, err_len)) goto fail;
        if (st->n_mv) {
            /* the mission variables: bounds that keep the program flyable (mst_mission_design.c gives each
             * bound's reason), scaled by 1 / start value like the structure */
            double lo[MST_DMS_N_DESIGN], up[MST_DMS_N_DESIGN];
            if (mst_mission_design_get(&st->prog, st->mv_ref, err, err_len)) goto fail;
            mst_mission_design_bounds(&st->prog, lo, up);
            for (int i = 0; i < st->n_mv; ++i) {
                const int k = st->k_mv + i, v = st->mv[i];
                st->x0[k] = st->mv_ref[v];
                st->lo[k] = lo[v];
                st->up[k] = up[v];
                st->xs[k] = 1.0 / fabs(st->x0[k]);
                snprintf(st->names[k], sizeof st->names[k], "%s%s", mst_dms_design_name[v], st->n_mv == 1 ? "_m" : "");
                if (!(st->x0[k] >= lo[v] && st->x0[k] <= up[v])) {
                    snprintf(err, err_len, "%s: the program's %s = %.9g is outside the bounds [%.9g, %.9g] (%s)",
                             mst_case_mission_file(c), mst_dms_design_name[v], st->x0[k], lo[v], up[v],
                             mst_mission_design_bound_reason(v));
                    goto fail;
                }
            }
        }
        st->range_ref = 1.0; /* replaced by the start's range below, before any row is evaluated */
        if (opt_eval_objective(st, st->x0, &f0, NULL)) {
            snprintf(err, err_len, "initial design: %s", st->err);
            goto fail;
        }
        st->range_ref = st->mval[MST_DMS_RANGE]; /* range >= the start's range (opt_study.h) */
        double gm[OPT_N_MISSION_CON_MAX];
        opt_mission_rows(st, gm, NULL);
        for (int k = 0; k < st->n_mrow; ++k)
            if (gm[k] > st->viol0) st->viol0 = gm[k], st->viol0_row = st->m_lc + k;
    }
    if (st->n_samples) {
        fprintf(stderr, "optimise: %s sample points of the reference mission (%s)\n", st->n_samples == 2 ? "2" : "6",
                set->samples_file ? set->samples_file : "not saved");
        if (opt_samples(st, err, err_len) || opt_eval_objective(st, st->x0, &f0, NULL)) {
            if (!err[0]) snprintf(err, err_len, "%s", st->err);
            goto fail;
        }
    }
    /* objective scale: 0.1 % of the start value = 1 (opt_study.h); 1 % with the 12 mission variables: at
     * 0.1 % the profile run's first iterations jumped (scaled dual infeasibility 439 at the start; trip fuel
     * 13,458 -> 13,521 -> 13,061 kg at max violation 1.8e-2 -> 13,322 kg at 6.2e-2, profile, 16 Euler
     * steps), at 1 % (dual infeasibility 43) the third iterate was feasible at 13,293 kg (measured,
     * master/optimise/README.md) */
    const double f_rel = st->n_mv == MST_DMS_N_DESIGN ? 1e-2 : 1e-3;
    st->p = (opt_problem){.n = st->n, .m = st->m, .x_lo = st->lo, .x_up = st->up, .g_lo = st->glo, .g_up = st->gup,
                          .nnz = st->nnz, .jac_row = st->jrow, .jac_col = st->jcol, .f_scale = 1.0 / (f_rel * fabs(f0)),
                          .x_scale = st->xs, .g_scale = NULL, .eval = opt_eval, .eval_deriv = opt_eval_deriv,
                          .n_extra = st->mission ? 2 : 1, .extra_names = {"OWE_kg", "trip_fuel_kg"}, .extra = opt_extra, .user = st};
    return st;
oom:
    snprintf(err, err_len, "out of memory");
fail:
    opt_study_free(&st);
    return NULL;
}

void opt_study_free(opt_study **pst)
{
    opt_study *st = *pst;
    if (!st) return;
    opt_agg_free(&st->agg);
    free(st->ids);
    free(st->lcs);
    free(st->x0);
    free(st->lo);
    free(st->up);
    free(st->xs);
    free(st->names);
    free(st->glo);
    free(st->gup);
    free(st->jrow);
    free(st->jcol);
    free(st->idx);
    free(st->alpha);
    free(st->delta_e);
    free(st->mx);
    free(st->mgrad);
    free(st->xfix);
    free(st);
    *pst = NULL;
}

const opt_problem *opt_study_problem(const opt_study *st)
{
    return &st->p;
}

const double *opt_study_x0(const opt_study *st)
{
    return st->x0;
}

const char *opt_study_var_name(const opt_study *st, int k)
{
    return st->names[k];
}

int opt_study_n_design(const opt_study *st)
{
    return st->n_x;
}

void opt_study_constraint_name(const opt_study *st, int j, char *buf, size_t len)
{
    if (j >= st->m_lc) {
        static const char *const mc[OPT_N_MISSION_CON_MAX] = {"mission landing fuel >= reserve",
                                                              "mission take-off mass <= MTOW",
                                                              "mission highest altitude <= ceiling",
                                                              "mission range >= reference range"};
        snprintf(buf, len, "%s", mc[j - st->m_lc]);
        return;
    }
    if (j >= st->r_res) {
        snprintf(buf, len, "%s trim residual %s", st->lcs[(j - st->r_res) / 2].lc->id, (j - st->r_res) % 2 ? "R_m" : "R_n");
        return;
    }
    if (j >= st->r_rot) {
        snprintf(buf, len, "%s station rotation <= %.1f deg (KS)", st->lcs[j - st->r_rot].lc->id, st->rot_max * 180 / M_PI);
        return;
    }
    opt_agg_row_name(&st->agg, j, st->ids, buf, len);
}

double opt_study_initial_violation(const opt_study *st, char *name, size_t len)
{
    opt_study_constraint_name(st, st->viol0_row, name, len);
    return st->viol0;
}

const char *opt_study_error(const opt_study *st)
{
    return st->err;
}

int opt_study_n_structure(const opt_study *st)
{
    return st->n_struct;
}

void opt_study_structure(const opt_study *st, const double *x, double *xs)
{
    memcpy(xs, st->xfix, (size_t)st->n_struct * sizeof *xs);
    memcpy(xs, x, (size_t)st->n_x * sizeof *xs);
}

int opt_study_n_mission(const opt_study *st)
{
    return st->n_mv;
}

int opt_study_mission_design(const opt_study *st, const double *x, double v[MST_DMS_N_DESIGN])
{
    if (st->n_mv != MST_DMS_N_DESIGN) return 0;
    memcpy(v, st->mv_ref, MST_DMS_N_DESIGN * sizeof *v);
    for (int i = 0; i < st->n_mv; ++i) v[st->mv[i]] = x[st->k_mv + i];
    return 1;
}
