/* mst_deriv_mission_coupled.c: the coupled mission's total derivatives (mst_deriv_mission_coupled.h). */
#include "mst_deriv_mission_coupled.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fmi2_types.h"
#include "mst_deriv_jac.h"
#include "mst_deriv_point.h"

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

typedef struct dmc_user {
    mst_mission_coupled mc;
    double t_adjoint; /* s */
} dmc_user;

int mst_deriv_mission_coupled_aero_deriv(void *user, const mst_mission_point *p, const mst_mission_aero *a,
                                         double d_point[MST_MPT_N], double *d_x, size_t n_x, char *err,
                                         size_t err_len)
{
    mst_mission_coupled *mc = user;
    mst_point_in in;
    mst_mission_coupled_point_in(mc, p, &in);
    /* f = Mission's drag input D + T (1 - cos phi), phi = alpha + tilt (mst_mission_coupled.h): its
     * linearisation dD + T sin phi dalpha + (1 - cos phi) dT; the last term is explicit in the point input T */
    const double phi = a->alpha + mc->tilt;
    double w[MST_DPT_N_OUT] = {0};
    w[MST_DPT_DRAG] = 1.0;
    w[MST_DPT_ALPHA] = p->thrust * sin(phi);
    double d_in[MST_DPT_N_IN];
    if (mst_deriv_point_adjoint(mc->sys, &in, &mc->pset, w, d_in, n_x ? d_x : NULL, n_x, err, err_len) != 0)
        return -1;
    memset(d_point, 0, MST_MPT_N * sizeof *d_point);
    d_point[MST_MPT_MACH] = d_in[MST_DPT_MACH];
    d_point[MST_MPT_ALTITUDE] = d_in[MST_DPT_ALTITUDE];
    d_point[MST_MPT_GAMMA] = d_in[MST_DPT_GAMMA];
    d_point[MST_MPT_ACCEL] = d_in[MST_DPT_ACCEL];
    d_point[MST_MPT_NZ] = d_in[MST_DPT_NZ];
    d_point[MST_MPT_FUEL] = d_in[MST_DPT_FUEL];
    d_point[MST_MPT_THRUST] = d_in[MST_DPT_THRUST] + (1.0 - cos(phi)); /* the payload is fixed: not used */
    return 0;
}

static int timed_deriv(void *user, const mst_mission_point *p, const mst_mission_aero *a, double d_point[MST_MPT_N],
                       double *d_x, size_t n_x, char *err, size_t err_len)
{
    dmc_user *u = user;
    double t0 = now_s();
    int rc = mst_deriv_mission_coupled_aero_deriv(&u->mc, p, a, d_point, d_x, n_x, err, err_len);
    u->t_adjoint += now_s() - t0;
    return rc;
}

void mst_deriv_mission_coupled_free(mst_deriv_mission_coupled *d)
{
    if (!d)
        return;
    mst_deriv_mission_free(&d->m);
    free(d->d_struct);
    mst_mission_result_free(&d->res);
    memset(d, 0, sizeof *d);
}

/* d m_wing_half / d x_k for k < n_x: Structure's mass directional derivatives. */
static int wing_mass_gradient(mst_system *s, size_t n_x, double *g, char *err, size_t err_len)
{
    mst_fmu *st = mst_system_unit(s, MST_ROLE_STRUCTURE);
    unsigned vr_m = 0, vr_x = 0;
    mst_type ty;
    char name[32];
    if (mst_fmu_vr(st, "mass", &vr_m, &ty) != 0) {
        snprintf(err, err_len, "mission derivatives: Structure has no output mass");
        return -1;
    }
    for (size_t k = 0; k < n_x; ++k) {
        snprintf(name, sizeof name, "x[%zu]", k);
        const double one = 1.0;
        if (mst_fmu_vr(st, name, &vr_x, &ty) != 0 || mst_fmu_dirder(st, &vr_m, 1, &vr_x, 1, &one, &g[k]) > fmi2Warning) {
            snprintf(err, err_len, "mission derivatives: Structure's d mass / d %s failed", name);
            return -1;
        }
    }
    return 0;
}

/* The Mission unit prepared for p, with the point settings and the initial fuel as asked. */
static int setup(mst_system *s, const mst_mission_program *p, const mst_point_settings *pset, double fixed_fuel0,
                 mst_mission_coupled *mc, char *err, size_t err_len)
{
    if (mst_mission_coupled_prepare(s, p, mc, err, err_len) != 0)
        return -1;
    if (pset)
        mc->pset = *pset;
    if (fixed_fuel0 > 0.0) {
        if (mst_fmu_set_by_name(mc->mission, "m_fuel0", fixed_fuel0) > fmi2Warning) {
            snprintf(err, err_len, "mission derivatives: Mission refused the initial fuel %g kg", fixed_fuel0);
            return -1;
        }
        mc->m_fuel0 = fixed_fuel0;
    }
    return 0;
}

int mst_deriv_mission_coupled_fly(mst_system *s, const mst_mission_program *p, const mst_mission_settings *set,
                                  const mst_point_settings *pset, double fixed_fuel0, mst_mission_result *res,
                                  char *err, size_t err_len)
{
    memset(res, 0, sizeof *res);
    mst_mission_coupled mc;
    if (setup(s, p, pset, fixed_fuel0, &mc, err, err_len) != 0)
        return -1;
    mst_mission_settings st = *set;
    st.tape = NULL;
    return mst_mission_run(mc.mission, &st, mst_mission_coupled_aero, &mc, res, err, err_len);
}

int mst_deriv_mission_coupled_run(mst_system *s, const mst_mission_program *p, const mst_mission_settings *set,
                                  const mst_point_settings *pset, double fixed_fuel0, size_t n_x,
                                  mst_deriv_mission_coupled *d, char *err, size_t err_len)
{
    memset(d, 0, sizeof *d);
    if (n_x > mst_deriv_n_design(s)) {
        snprintf(err, err_len, "mission derivatives: %zu design variables asked, Structure has %zu", n_x,
                 mst_deriv_n_design(s));
        return -1;
    }
    int idx[MST_DMS_N_DESIGN];
    if (mst_dms_design_index((const char (*)[16])p->id, p->n_seg, idx, err, err_len) != 0)
        return -1;
    dmc_user u;
    memset(&u, 0, sizeof u);
    if (setup(s, p, pset, fixed_fuel0, &u.mc, err, err_len) != 0)
        return -1;
    mst_mission_tape tape;
    mst_mission_tape_init(&tape, timed_deriv, &u, n_x);
    mst_mission_settings st = *set;
    st.tape = &tape;
    double t0 = now_s();
    int rc = mst_mission_run(u.mc.mission, &st, mst_mission_coupled_aero, &u.mc, &d->res, err, err_len);
    d->t_analysis = now_s() - t0;
    d->t_adjoint = u.t_adjoint;
    if (rc != 0) {
        mst_mission_tape_free(&tape);
        return -1;
    }
    t0 = now_s();
    double *gm = calloc(n_x ? n_x : 1, sizeof *gm);
    d->d_struct = calloc(n_x ? n_x * MST_DMS_N : 1, sizeof *d->d_struct);
    if (!gm || !d->d_struct) {
        snprintf(err, err_len, "mission derivatives: out of memory");
        rc = -1;
    }
    if (rc == 0)
        rc = mst_deriv_mission_reverse(&tape, &d->res, &d->m, err, err_len);
    if (rc == 0)
        rc = wing_mass_gradient(s, n_x, gm, err, err_len);
    if (rc == 0) {
        d->n_x = n_x;
        for (int f = 0; f < MST_DMS_N; ++f) {
            for (size_t k = 0; k < n_x; ++k) /* OEM = m_owe_ref + 2 (m_wing_half - ref) */
                d->d_struct[(size_t)f * n_x + k] =
                    d->m.d_x[(size_t)f * n_x + k] + 2.0 * gm[k] * d->m.d_p[f][MST_MISSION_P_OEM];
            for (int v = 0; v < MST_DMS_N_DESIGN; ++v)
                d->d_design[f][v] = d->m.d_p[f][idx[v]];
        }
    }
    d->t_derivative = now_s() - t0;
    free(gm);
    mst_mission_tape_free(&tape);
    if (rc != 0) {
        mst_deriv_mission_coupled_free(d);
        return -1;
    }
    return 0;
}
