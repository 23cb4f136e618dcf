/* opt_study.c: the study's problems assembled from trimmed aeroelastic load cases and their total derivatives.
 *
 * Equations, scaling and sparsity: opt_study.h. Units: x in m and m^2, angles in rad, OWE in kg.
 */
#include "opt_study.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mst_deriv_jac.h"
#include "mst_point.h"
#include "planform.h"

#define OPT_NC 380 /* per-patch criteria of one load case: 152 von Mises + 114 panel + 114 stringer */

static const char *const opt_obj_names[OPT_OBJ_N] = {"owe", "drag2", "drag6", "ld2", "ld6", "breguet",
                                                     "fuel", "range", "fuel+profile"};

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
    mst_point_in in;
    double alpha, delta_e;    /* rad, last converged (nested) or given (study) */
    double r_scale[2];        /* 1/N, 1/(N m): R_n / (m g), R_m / (m g c_ref) at the initial trim */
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
    int per_lc;               /* constraint rows per load case: OPT_NC (+ 2 trim residuals) */
    double *x0, *lo, *up, *xs, *glo, *gup;
    int *jrow, *jcol, nnz;
    char (*names)[32];
    unsigned crit_vr[OPT_NC], mass_vr;
    double owe_ref, mass_ref; /* kg: Trim's m_owe_ref and m_wing_half_ref */
    double *dydz;             /* scratch for the derivatives of one case */
    double viol0;             /* largest criterion of the starting design (> 0: infeasible start) */
    int viol0_row;
    opt_problem p;
    char err[1024];
};

static int opt_fail(opt_study *st, const char *fmt, const char *a, const char *b)
{
    snprintf(st->err, sizeof st->err, fmt, a, b);
    return -1;
}

static int opt_set_x(opt_study *st, const double *x)
{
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

/* One load case at the current design: trimmed (nested) or FSI-converged at the given alpha, delta_e
 * (study; R the trim residuals). Criteria into g[0..OPT_NC-1]. */
static int opt_case(opt_study *st, opt_lc *l, const double *ad, double *g, double R[2])
{
    char e[2048];
    mst_fmu *str = mst_system_unit(st->s, MST_ROLE_STRUCTURE);
    if (st->set.trim == OPT_TRIM_NESTED) {
        mst_point_out out;
        if (mst_point_trim(st->s, &l->in, &st->pset, &out, e, sizeof e))
            return opt_fail(st, "load case %s: %.960s", l->lc->id, e);
        l->alpha = out.alpha;
        l->delta_e = out.delta_e;
    } else {
        l->alpha = ad[0];
        l->delta_e = ad[1];
        if (mst_point_residual(st->s, &l->in, &st->pset, ad[0], ad[1], R, e, sizeof e))
            return opt_fail(st, "load case %s (study trim): %.960s", l->lc->id, e);
    }
    if (mst_fmu_get_real(str, st->crit_vr, OPT_NC, g) >= 3)
        return opt_fail(st, "load case %s: %s", l->lc->id, "reading Structure's criteria failed");
    return 0;
}

static int opt_eval(void *u, const double *x, double *f, double *g)
{
    opt_study *st = u;
    if (opt_study_owe(st, x, f)) return 1;
    for (int k = 0; k < st->n_lc; ++k) {
        double R[2] = {0, 0};
        const double *ad = st->set.trim == OPT_TRIM_STUDY ? x + st->n_x + 2 * k : NULL;
        if (opt_case(st, &st->lcs[k], ad, g + k * st->per_lc, R)) return 1;
        if (st->set.trim == OPT_TRIM_STUDY) {
            g[k * st->per_lc + OPT_NC] = R[0] * st->lcs[k].r_scale[0];
            g[k * st->per_lc + OPT_NC + 1] = R[1] * st->lcs[k].r_scale[1];
        }
    }
    return 0;
}

/* Jacobian values in the declared order: per case, row-major over its rows; nested rows span the n_x
 * design columns, study rows the n_x design columns then the case's alpha and delta_e. */
static int opt_eval_deriv(void *u, const double *x, double *grad, double *jac)
{
    opt_study *st = u;
    const int nx = st->n_x, study = st->set.trim == OPT_TRIM_STUDY;
    double *v = jac;
    if (opt_set_x(st, x)) return 1;
    memset(grad, 0, (size_t)st->n * sizeof *grad);
    for (int k = 0; k < st->n_lc; ++k) {
        opt_lc *l = &st->lcs[k];
        double gk[OPT_NC], R[2];
        /* the derivatives are those of the converged point the units hold: solve this case again */
        if (opt_case(st, l, study ? x + nx + 2 * k : NULL, gk, R)) return 1;
        mst_deriv_jac j;
        memset(&j, 0, sizeof j);
        char e[2048];
        if (mst_deriv_jac_form(st->s, &l->in, (size_t)nx, 1, 0, &j, e, sizeof e)) {
            mst_deriv_jac_free(&j);
            opt_fail(st, "load case %s derivatives: %.960s", l->lc->id, e);
            return 1;
        }
        const size_t ny = j.n_y;
        /* column c of the design block: nested dy/dz column MST_DPT_N_IN + c; study dy/dp column
         * 2 + MST_DPT_N_IN + c, alpha 0, delta_e 1 */
        const size_t c0 = study ? 2 + MST_DPT_N_IN : MST_DPT_N_IN;
        const int rc = study ? mst_deriv_jac_study(&j, st->dydz) : mst_deriv_jac_direct(&j, st->dydz);
        mst_deriv_jac_free(&j);
        if (rc) {
            opt_fail(st, "load case %s: %s", l->lc->id, "the derivative solve failed");
            return 1;
        }
        if (k == 0) /* d OWE / dx = 2 d mass / dx (mass depends on the design only) */
            for (int c = 0; c < nx; ++c) grad[c] = 2 * st->dydz[MST_DJ_Y_MASS + ny * (c0 + (size_t)c)];
        for (int r = 0; r < st->per_lc; ++r) {
            const size_t y = r < OPT_NC ? (size_t)(MST_DJ_Y_CRIT0 + r) : (size_t)(r == OPT_NC ? MST_DJ_Y_RN : MST_DJ_Y_RM);
            const double sc = r < OPT_NC ? 1.0 : l->r_scale[r - OPT_NC];
            for (int c = 0; c < nx; ++c) *v++ = sc * st->dydz[y + ny * (c0 + (size_t)c)];
            if (study) {
                *v++ = sc * st->dydz[y + ny * 0];
                *v++ = sc * st->dydz[y + ny * 1];
            }
        }
    }
    return 0;
}

static int opt_extra(void *u, const double *x, double *v)
{
    return opt_study_owe(u, x, &v[0]);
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
    if (set->objective != OPT_OBJ_OWE) {
        snprintf(err, err_len,
                 "objective %s: not available in this build (its total derivatives are not in acs_deriv yet); "
                 "available: owe",
                 opt_objective_name(set->objective));
        return NULL;
    }
    opt_study *st = calloc(1, sizeof *st);
    if (!st) {
        snprintf(err, err_len, "out of memory");
        return NULL;
    }
    st->s = s;
    st->c = c;
    st->set = *set;
    mst_point_settings_from_case(c, &st->pset);
    const int study = set->trim == OPT_TRIM_STUDY;
    mst_fmu *str = mst_system_unit(s, MST_ROLE_STRUCTURE), *trim = mst_system_unit(s, MST_ROLE_TRIM);
    if (!str || !trim) {
        snprintf(err, err_len, "case %s: optimisation needs a structure and a trim unit", mst_case_dir(c));
        goto fail;
    }
    const size_t n_all = mst_case_n_load_cases(c);
    st->lcs = calloc(n_all ? n_all : 1, sizeof *st->lcs);
    if (!st->lcs) goto oom;
    for (size_t k = 0; k < n_all; ++k) {
        const mst_load_case *l = mst_case_load_case(c, k);
        if (!opt_select(st, l)) continue;
        opt_lc *o = &st->lcs[st->n_lc++];
        o->lc = l;
        o->in = (mst_point_in){.mach = l->mach, .altitude = l->altitude, .gamma = 0, .accel = 0, .nz = l->nz,
                               .payload = l->payload, .fuel = l->fuel, .thrust = 0, .thrust_from_trim = 1};
    }
    if (st->n_lc == 0) {
        snprintf(err, err_len, "--load-cases \"%s\": names none of the case's load cases", set->load_cases);
        goto fail;
    }
    /* criteria value references, in acs_deriv's order (kind, element, wall) */
    {
        static const char *const kind[3] = {"g_stress", "g_panel", "g_stringer"};
        static const int per[3] = {8, 6, 6}; /* Structure README: 6 skin panels + 2 webs per element */
        char name[64];
        int q = 0;
        for (int kd = 0; kd < 3; ++kd)
            for (int e = 0; e < PF_N_ST - 1; ++e)
                for (int w = 0; w < per[kd]; ++w) {
                    snprintf(name, sizeof name, "%s[%d,%d]", kind[kd], e, w);
                    if (mst_system_vr(s, MST_ROLE_STRUCTURE, name, &st->crit_vr[q++])) {
                        snprintf(err, err_len, "Structure has no criterion %s", name);
                        goto fail;
                    }
                }
        if (mst_system_vr(s, MST_ROLE_STRUCTURE, "mass", &st->mass_vr)) {
            snprintf(err, err_len, "Structure has no output mass");
            goto fail;
        }
    }
    if (mst_fmu_get_by_name(trim, "m_owe_ref", &st->owe_ref) >= 3 ||
        mst_fmu_get_by_name(trim, "m_wing_half_ref", &st->mass_ref) >= 3) {
        snprintf(err, err_len, "Trim has no m_owe_ref / m_wing_half_ref");
        goto fail;
    }
    st->n_x = (int)mst_deriv_n_design(s);
    st->n = st->n_x + (study ? 2 * st->n_lc : 0);
    st->per_lc = OPT_NC + (study ? 2 : 0);
    st->m = st->per_lc * st->n_lc;
    const int row_nnz = st->n_x + (study ? 2 : 0);
    st->nnz = st->m * row_nnz;
    st->x0 = malloc((size_t)st->n * sizeof *st->x0);
    st->lo = malloc((size_t)st->n * sizeof *st->lo);
    st->up = malloc((size_t)st->n * sizeof *st->up);
    st->xs = malloc((size_t)st->n * sizeof *st->xs);
    st->names = malloc((size_t)st->n * sizeof *st->names);
    st->glo = malloc((size_t)st->m * sizeof *st->glo);
    st->gup = malloc((size_t)st->m * sizeof *st->gup);
    st->jrow = malloc((size_t)st->nnz * sizeof *st->jrow);
    st->jcol = malloc((size_t)st->nnz * sizeof *st->jcol);
    st->dydz = malloc((size_t)(MST_DJ_Y_CRIT0 + MST_DJ_N_CRIT) * (size_t)(2 + MST_DPT_N_IN + st->n_x) * sizeof *st->dydz);
    if (!st->x0 || !st->lo || !st->up || !st->xs || !st->names || !st->glo || !st->gup || !st->jrow || !st->jcol ||
        !st->dydz)
        goto oom;
    if (mst_deriv_get_design(s, st->x0, (size_t)st->n_x, err, err_len)) goto fail;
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
    {
        const mst_case_settings *cs = mst_case_get_settings(c);
        pf_aircraft ac;
        pf_a320(&ac); /* c_ref of the shared planform: the moment residual's length scale */
        opt_trim saved = st->set.trim;
        st->set.trim = OPT_TRIM_NESTED;
        double g[OPT_NC], R[2];
        st->viol0 = -INFINITY;
        for (int k = 0; k < st->n_lc; ++k) {
            if (opt_case(st, &st->lcs[k], NULL, g, R)) {
                snprintf(err, err_len, "initial design: %s", st->err);
                goto fail;
            }
            for (int r = 0; r < OPT_NC; ++r)
                if (g[r] > st->viol0) st->viol0 = g[r], st->viol0_row = k * st->per_lc + r;
            double m_tot = 0;
            mst_fmu_get_by_name(trim, "m_total", &m_tot);
            const double mg = (m_tot > 0 ? m_tot : 70000.0) * 9.80665; /* standard gravity */
            st->lcs[k].r_scale[0] = 1.0 / mg;
            st->lcs[k].r_scale[1] = 1.0 / (mg * ac.c_ref);
            if (study) {
                const int a = st->n_x + 2 * k;
                st->x0[a] = st->lcs[k].alpha;
                st->x0[a + 1] = st->lcs[k].delta_e;
                st->lo[a] = -cs->alpha_max;
                st->up[a] = cs->alpha_max;
                st->lo[a + 1] = -cs->delta_e_max;
                st->up[a + 1] = cs->delta_e_max;
                st->xs[a] = st->xs[a + 1] = 10.0;
                snprintf(st->names[a], sizeof st->names[a], "%s.alpha", st->lcs[k].lc->id);
                snprintf(st->names[a + 1], sizeof st->names[a + 1], "%s.delta_e", st->lcs[k].lc->id);
            }
        }
        st->set.trim = saved;
    }
    int q = 0;
    for (int k = 0; k < st->n_lc; ++k)
        for (int r = 0; r < st->per_lc; ++r) {
            const int row = k * st->per_lc + r;
            st->glo[row] = r < OPT_NC ? -2e19 : 0.0;
            st->gup[row] = 0.0;
            for (int cidx = 0; cidx < st->n_x; ++cidx) st->jrow[q] = row, st->jcol[q++] = cidx;
            if (study) {
                st->jrow[q] = row, st->jcol[q++] = st->n_x + 2 * k;
                st->jrow[q] = row, st->jcol[q++] = st->n_x + 2 * k + 1;
            }
        }
    double owe0;
    if (opt_study_owe(st, st->x0, &owe0)) {
        snprintf(err, err_len, "%s", st->err);
        goto fail;
    }
    st->p = (opt_problem){.n = st->n, .m = st->m, .x_lo = st->lo, .x_up = st->up, .g_lo = st->glo, .g_up = st->gup,
                          .nnz = st->nnz, .jac_row = st->jrow, .jac_col = st->jcol, .f_scale = 1.0 / (1e-3 * owe0),
                          .x_scale = st->xs, .g_scale = NULL, .eval = opt_eval, .eval_deriv = opt_eval_deriv,
                          .n_extra = 1, .extra_names = {"OWE_kg"}, .extra = opt_extra, .user = st};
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
    free(st->dydz);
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
    const int k = j / st->per_lc, r = j % st->per_lc;
    if (r >= OPT_NC) {
        snprintf(buf, len, "%s trim residual %s", st->lcs[k].lc->id, r == OPT_NC ? "R_n" : "R_m");
        return;
    }
    static const char *const kind[3] = {"g_stress", "g_panel", "g_stringer"};
    const int kd = r < 152 ? 0 : r < 266 ? 1 : 2, off = kd == 0 ? r : kd == 1 ? r - 152 : r - 266,
              per = kd == 0 ? 8 : 6;
    snprintf(buf, len, "%s %s[%d,%d]", st->lcs[k].lc->id, kind[kd], off / per, off % per);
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
