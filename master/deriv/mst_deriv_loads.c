/* mst_deriv_loads.c: load cases' criteria with their Jacobians (nested and study formulations) and OWE;
 * the formulations and methods are stated in mst_deriv_loads.h. */
#include "mst_deriv_loads.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mst_cmd_common.h"

#define NC MST_DJ_N_CRIT

void mst_deriv_lc_result_free(mst_deriv_lc_result *r)
{
    if (!r) return;
    free(r->cases);
    free(r->g);
    free(r->alpha);
    free(r->delta_e);
    free(r->residual);
    free(r->rot);
    free(r->drot_dx);
    free(r->drot_dp);
    free(r->dg_dx);
    free(r->dg_dp);
    free(r->dr_dx);
    free(r->dr_dp);
    memset(r, 0, sizeof *r);
}

static int dl_alloc(mst_system *s, const size_t *cases, size_t n_cases, size_t n_x, int with_derivs, int study,
                    mst_deriv_lc_result *r, char *err, size_t err_len)
{
    memset(r, 0, sizeof *r);
    const mst_case *c = mst_system_case(s);
    const size_t n_all = mst_case_n_load_cases(c);
    if (!cases) n_cases = n_all;
    r->n_cases = n_cases;
    r->n_x = n_x;
    const size_t m = n_cases ? n_cases : 1, nx = n_x ? n_x : 1;
    r->cases = malloc(m * sizeof *r->cases);
    r->g = calloc(m * NC, sizeof *r->g);
    r->alpha = calloc(m, sizeof *r->alpha);
    r->delta_e = calloc(m, sizeof *r->delta_e);
    r->residual = calloc(2 * m, sizeof *r->residual);
    r->rot = calloc(m * MST_DL_N_ROT, sizeof *r->rot);
    int bad = !r->cases || !r->g || !r->alpha || !r->delta_e || !r->residual || !r->rot;
    if (with_derivs) {
        r->dg_dx = calloc(m * NC * nx, sizeof *r->dg_dx);
        r->drot_dx = calloc(m * MST_DL_N_ROT * nx, sizeof *r->drot_dx);
        bad = bad || !r->dg_dx || !r->drot_dx;
        if (study) {
            r->drot_dp = calloc(m * MST_DL_N_ROT * 2, sizeof *r->drot_dp);
            bad = bad || !r->drot_dp;
            r->dg_dp = calloc(m * NC * 2, sizeof *r->dg_dp);
            r->dr_dx = calloc(m * 2 * nx, sizeof *r->dr_dx);
            r->dr_dp = calloc(m * 4, sizeof *r->dr_dp);
            bad = bad || !r->dg_dp || !r->dr_dx || !r->dr_dp;
        }
    }
    if (bad) {
        mst_deriv_lc_result_free(r);
        snprintf(err, err_len, "load-case derivatives: out of memory");
        return -1;
    }
    for (size_t i = 0; i < n_cases; ++i) {
        r->cases[i] = cases ? cases[i] : i;
        if (r->cases[i] >= n_all) {
            snprintf(err, err_len, "load-case derivatives: load case index %zu, the case has %zu", r->cases[i], n_all);
            mst_deriv_lc_result_free(r);
            return -1;
        }
    }
    return 0;
}

/* The criteria values the structure holds, without derivatives. */
static int dl_read_criteria(mst_system *s, double *g, char *err, size_t err_len)
{
    unsigned vr[NC];
    if (mst_deriv_criteria_vrs(s, vr, err, err_len)) return -1;
    if (mst_fmu_get_real(mst_system_unit(s, MST_ROLE_STRUCTURE), vr, NC, g) >= 3) {
        snprintf(err, err_len, "load cases: reading Structure's criteria failed (see the log)");
        return -1;
    }
    return 0;
}

/* The station rotations of the converged state: the aero unit's disp[i].rx, ry, rz inputs. */
static int dl_read_rotations(mst_system *s, double *rot, char *err, size_t err_len)
{
    static const char *const rc[3] = {"rx", "ry", "rz"};
    unsigned vr[MST_DL_N_ROT];
    char name[48];
    for (int i = 0; i < MST_DL_N_ROT; ++i) {
        snprintf(name, sizeof name, "disp[%d].%s", i / 3, rc[i % 3]);
        if (mst_system_vr(s, MST_ROLE_AERO, name, &vr[i])) {
            snprintf(err, err_len, "load cases: the aero unit has no input %s", name);
            return -1;
        }
    }
    if (mst_fmu_get_real(mst_system_unit(s, MST_ROLE_AERO), vr, MST_DL_N_ROT, rot) >= 3) {
        snprintf(err, err_len, "load cases: reading the aero unit's station rotations failed (see the log)");
        return -1;
    }
    return 0;
}

static void dl_add_counts(mst_deriv_counts *a, const mst_deriv_counts *b)
{
    a->aero_dirders += b->aero_dirders;
    a->struct_dirders += b->struct_dirders;
    a->trim_dirders += b->trim_dirders;
    a->factorisations += b->factorisations;
    a->solves += b->solves;
}

/* One load case's error, prefixed with its id. */
static void dl_case_err(const mst_load_case *l, char *err, size_t err_len)
{
    char e2[4096];
    snprintf(e2, sizeof e2, "%s", err);
    snprintf(err, err_len, "load case %s (%s, nz %g, Mach %g, %.0f m): %s", l->id, l->kind, l->nz, l->mach, l->altitude, e2);
}

/* Both formulations: study = 0 trims each case (nested, direct method on the whole interface); study = 1
 * runs the FSI at the given alpha[i], delta_e[i] (direct method on the motions' block). */
static int dl_run(mst_system *s, const mst_point_settings *set, const size_t *cases, size_t n_cases,
                  const double *alpha, const double *delta_e, size_t n_x, int with_derivs, int study,
                  mst_deriv_lc_result *r, char *err, size_t err_len)
{
    if (dl_alloc(s, cases, n_cases, n_x, with_derivs, study, r, err, err_len)) return -1;
    const mst_case *c = mst_system_case(s);
    size_t i = 0;
    for (; i < r->n_cases; ++i) {
        mst_point_in in;
        mst_point_in_load_case(mst_case_load_case(c, r->cases[i]), &in);
        if (study) {
            double R[2];
            if (mst_point_residual(s, &in, set, alpha[i], delta_e[i], R, err, err_len)) goto fail;
            r->alpha[i] = alpha[i];
            r->delta_e[i] = delta_e[i];
            r->residual[2 * i] = R[0];
            r->residual[2 * i + 1] = R[1];
        } else {
            mst_point_out o;
            if (mst_point_trim(s, &in, set, &o, err, err_len)) goto fail;
            r->alpha[i] = o.alpha;
            r->delta_e[i] = o.delta_e;
            r->residual[2 * i] = o.residual_normal;
            r->residual[2 * i + 1] = o.residual_moment;
        }
        if (dl_read_rotations(s, r->rot + i * MST_DL_N_ROT, err, err_len)) goto fail;
        if (!with_derivs) {
            if (dl_read_criteria(s, r->g + i * NC, err, err_len)) goto fail;
            continue;
        }
        const double t0 = mst_cmd_now(), cpu0 = mst_cmd_cpu_now();
        mst_deriv_jac j;
        if (mst_deriv_jac_form(s, &in, n_x, 1, 0, &j, err, err_len)) goto fail;
        /* columns of dy: nested z = (8 point inputs, x); study p = (alpha, delta_e, 8 point inputs, x) */
        const size_t c0 = study ? 2 : 0, np = c0 + j.n_z;
        /* the state's rows: nested du/dz (MST_DJ_NU rows), study dq/dp (MST_DJ_NQ rows) */
        const size_t n_st = study ? MST_DJ_NQ : MST_DJ_NU;
        double *dy = malloc(j.n_y * np * sizeof *dy), *du = malloc(n_st * np * sizeof *du);
        if (!dy || !du || (study ? mst_deriv_jac_study_state(&j, dy, du) : mst_deriv_jac_direct_state(&j, dy, du))) {
            free(dy);
            free(du);
            mst_deriv_jac_free(&j);
            snprintf(err, err_len, "the %s solve failed", study ? "study-formulation" : "direct");
            goto fail;
        }
        memcpy(r->g + i * NC, j.y + MST_DJ_Y_CRIT0, NC * sizeof *r->g);
        /* rotation q of station st is motion 6 st + 3 + q */
        for (size_t c = 0; c < np; ++c) {
            double *to = c < c0 ? r->drot_dp + (i * 2 + c) * MST_DL_N_ROT
                       : c < c0 + MST_DPT_N_IN ? NULL
                                               : r->drot_dx + (i * n_x + (c - c0 - MST_DPT_N_IN)) * MST_DL_N_ROT;
            for (int q = 0; to && q < MST_DL_N_ROT; ++q) to[q] = du[c * n_st + (size_t)(6 * (q / 3) + 3 + q % 3)];
        }
        free(du);
        for (size_t p = 0; study && p < 2; ++p) {
            memcpy(r->dg_dp + i * NC * 2 + p * NC, dy + p * j.n_y + MST_DJ_Y_CRIT0, NC * sizeof(double));
            r->dr_dp[i * 4 + p * 2] = dy[p * j.n_y + MST_DJ_Y_RN];
            r->dr_dp[i * 4 + p * 2 + 1] = dy[p * j.n_y + MST_DJ_Y_RM];
        }
        for (size_t k = 0; k < n_x; ++k) {
            const double *col = dy + (c0 + MST_DPT_N_IN + k) * j.n_y;
            memcpy(r->dg_dx + i * NC * n_x + k * NC, col + MST_DJ_Y_CRIT0, NC * sizeof(double));
            if (!study) continue;
            r->dr_dx[i * 2 * n_x + 2 * k] = col[MST_DJ_Y_RN];
            r->dr_dx[i * 2 * n_x + 2 * k + 1] = col[MST_DJ_Y_RM];
        }
        dl_add_counts(&r->counts, &j.counts);
        free(dy);
        mst_deriv_jac_free(&j);
        r->seconds_derivatives += mst_cmd_now() - t0;
        r->cpu_seconds_derivatives += mst_cmd_cpu_now() - cpu0;
    }
    return 0;
fail:
    dl_case_err(mst_case_load_case(c, r->cases[i]), err, err_len);
    mst_deriv_lc_result_free(r);
    return -1;
}

int mst_deriv_loads_nested(mst_system *s, const mst_point_settings *set, const size_t *cases, size_t n_cases,
                           size_t n_x, int with_derivs, mst_deriv_lc_result *r, char *err, size_t err_len)
{
    return dl_run(s, set, cases, n_cases, NULL, NULL, n_x, with_derivs, 0, r, err, err_len);
}

int mst_deriv_loads_study(mst_system *s, const mst_point_settings *set, const size_t *cases, size_t n_cases,
                          const double *alpha, const double *delta_e, size_t n_x, int with_derivs,
                          mst_deriv_lc_result *r, char *err, size_t err_len)
{
    return dl_run(s, set, cases, n_cases, alpha, delta_e, n_x, with_derivs, 1, r, err, err_len);
}

int mst_deriv_owe(mst_system *s, size_t n_x, double *owe, double *grad, char *err, size_t err_len)
{
    mst_fmu *st = mst_system_unit(s, MST_ROLE_STRUCTURE), *t = mst_system_unit(s, MST_ROLE_TRIM);
    double mass, ref, wref;
    if (!st || !t || mst_fmu_get_by_name(st, "mass", &mass) >= 3 || mst_fmu_get_by_name(t, "m_owe_ref", &ref) >= 3 ||
        mst_fmu_get_by_name(t, "m_wing_half_ref", &wref) >= 3) {
        snprintf(err, err_len, "OWE: reading structure.mass, trim.m_owe_ref or trim.m_wing_half_ref failed");
        return -1;
    }
    *owe = ref + 2.0 * (mass - wref); /* Trim's m_total model (fmus/trim/README.md) */
    if (!grad) return 0;
    unsigned *vr = malloc((n_x ? n_x : 1) * sizeof *vr), vm;
    int rc = vr && mst_deriv_design_vrs(s, vr, n_x, err, err_len) == 0 &&
                     mst_system_vr(s, MST_ROLE_STRUCTURE, "mass", &vm) == 0
                 ? 0
                 : -1;
    const double one = 1.0;
    for (size_t k = 0; rc == 0 && k < n_x; ++k) {
        if (mst_fmu_dirder(st, &vm, 1, &vr[k], 1, &one, &grad[k]) >= 3) {
            snprintf(err, err_len, "OWE: Structure's directional derivative of mass w.r.t. x[%zu] failed", k);
            rc = -1;
        }
        grad[k] *= 2.0;
    }
    if (rc && err[0] == '\0') snprintf(err, err_len, "OWE: out of memory");
    free(vr);
    return rc;
}
