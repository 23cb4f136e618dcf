/* mst_deriv_newton.c: Newton (with a reused factor) on the station interface for one trimmed aeroelastic
 * point; equations and the refresh rule in mst_deriv_newton.h. */
#include "mst_deriv_newton.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "planform.h"

#define NQ MST_DJ_NQ
#define NU MST_DJ_NU
/* Stop at 1/100 of the tolerances (scaled residual), or below them once a step no longer contracts by 4
 * (round-off: tolerances near machine precision): a chord step costs one evaluation, and stopping right
 * at the tolerance leaves the converged outputs with errors of the tolerance's size that vary from point to
 * point with the iteration count. */
#define MST_DN_STOP 1e-2

extern void dgetrs_(const char *trans, const int *n, const int *nrhs, const double *a, const int *lda,
                    const int *ipiv, double *b, const int *ldb, int *info, size_t trans_len);

static void nw_err(char *err, size_t n, const char *fmt, ...)
{
    if (!err || !n) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, n, fmt, ap);
    va_end(ap);
}

int mst_deriv_newton_open(mst_system *s, mst_deriv_newton *nw, char *err, size_t err_len)
{
    memset(nw, 0, sizeof *nw);
    nw->sys = s;
    if (!mst_system_unit(s, MST_ROLE_AERO) || !mst_system_unit(s, MST_ROLE_STRUCTURE) || !mst_system_unit(s, MST_ROLE_TRIM)) {
        nw_err(err, err_len, "Newton point: the case needs aero, structure and trim units");
        return -1;
    }
    if (mst_deriv_vrs_open(s, 0, 0, &nw->v, err, err_len)) return -1;
    if (mst_system_vr(s, MST_ROLE_TRIM, "m_total", &nw->tr_mtot) || mst_system_vr(s, MST_ROLE_TRIM, "x_cg", &nw->tr_xcg) ||
        mst_system_vr(s, MST_ROLE_STRUCTURE, "tip_deflection", &nw->st_tipd) ||
        mst_system_vr(s, MST_ROLE_STRUCTURE, "tip_twist", &nw->st_tipt) ||
        mst_fmu_get_by_name(mst_system_unit(s, MST_ROLE_TRIM), "g", &nw->g) >= 3) {
        mst_deriv_vrs_close(&nw->v);
        nw_err(err, err_len, "Newton point: trim.m_total, x_cg, g or structure.tip_deflection, tip_twist missing");
        return -1;
    }
    pf_aircraft ac;
    pf_a320(&ac);
    nw->c_ref = ac.c_ref; /* MAC (A320.md), the trim tolerance's moment scale as in mst_point.c */
    return 0;
}

void mst_deriv_newton_close(mst_deriv_newton *nw) { mst_deriv_vrs_close(&nw->v); }

/* Forms the interface Jacobian at the units' current state and keeps its factor. */
static int nw_refresh(mst_deriv_newton *nw, const mst_point_in *in, char *err, size_t err_len)
{
    mst_deriv_jac j;
    if (mst_deriv_jac_form(nw->sys, in, 0, 0, 0, &j, err, err_len)) return -1;
    memcpy(nw->lu, j.lu, sizeof nw->lu);
    memcpy(nw->ipiv, j.ipiv, sizeof nw->ipiv);
    nw->counts.aero_dirders += j.counts.aero_dirders;
    nw->counts.struct_dirders += j.counts.struct_dirders;
    nw->counts.trim_dirders += j.counts.trim_dirders;
    nw->counts.factorisations += j.counts.factorisations;
    mst_deriv_jac_free(&j);
    nw->have_lu = 1;
    return 0;
}

/* r(u) with the units left at u; *scaled = the largest residual over its tolerance. */
static int nw_residual(mst_deriv_newton *nw, const mst_point_in *in, const mst_point_settings *set, const double *u,
                       double *r, double *m_total, double *scaled)
{
    mst_system *s = nw->sys;
    mst_fmu *aero = mst_system_unit(s, MST_ROLE_AERO), *st = mst_system_unit(s, MST_ROLE_STRUCTURE),
            *tr = mst_system_unit(s, MST_ROLE_TRIM);
    const double a = u[NQ];
    const double nz_s = in->nz * cos(a) - (in->accel / nw->g + sin(in->gamma)) * sin(a); /* mst_point.c */
    double g[NQ], thr = in->thrust, R[2];
    ++nw->evaluations;
    if (mst_fmu_set_real(aero, nw->v.a_known, NU, u) >= 3 || mst_fmu_set_real(tr, &nw->v.t_known[3], 1, &a) >= 3 ||
        mst_fmu_set_real(st, &nw->v.s_known[NQ], 1, &nz_s) >= 3 || mst_system_transfer(s, MST_ROLE_AERO) >= 3 ||
        mst_fmu_get_real(st, nw->v.s_out, NQ, g) >= 3 ||
        (in->thrust_from_trim && mst_fmu_get_real(tr, &nw->v.t_out[2], 1, &thr) >= 3) ||
        mst_fmu_set_real(tr, &nw->v.t_known[4], 1, &thr) >= 3 || mst_fmu_get_real(tr, nw->v.t_out, 2, R) >= 3 ||
        mst_fmu_get_real(tr, &nw->tr_mtot, 1, m_total) >= 3)
        return -1;
    double rq = 0;
    for (int i = 0; i < NQ; ++i) {
        r[i] = u[i] - g[i];
        rq = fmax(rq, fabs(r[i]));
    }
    r[NQ] = R[0];
    r[NQ + 1] = R[1];
    const double w = *m_total * nw->g;
    *scaled = fmax(rq / set->fsi_tol, fmax(fabs(R[0]) / (w * set->trim_tol), fabs(R[1]) / (w * nw->c_ref * set->trim_tol)));
    if (!isfinite(*scaled)) *scaled = INFINITY;
    return 0;
}

static double nw_max_rotation(const double *u)
{
    double m = 0;
    for (int i = 0; i < NQ / 6; ++i)
        for (int c = 3; c < 6; ++c) m = fmax(m, fabs(u[6 * i + c]));
    return m;
}

int mst_deriv_newton_trim(mst_deriv_newton *nw, const mst_point_in *in, const mst_point_settings *set,
                          mst_point_out *out, char *err, size_t err_len)
{
    mst_system *s = nw->sys;
    mst_fmu *aero = mst_system_unit(s, MST_ROLE_AERO), *st = mst_system_unit(s, MST_ROLE_STRUCTURE),
            *tr = mst_system_unit(s, MST_ROLE_TRIM);
    const mst_case_settings *cs = mst_case_get_settings(mst_system_case(s));
    memset(out, 0, sizeof *out);
    if (mst_point_set_state(s, in, err, err_len)) return -1;
    /* the rotations the aero unit accepts (declared max of disp[0].rx), as mst_point.c */
    const mst_md *amd = mst_fmu_md(aero);
    const long ir = mst_md_find(amd, "disp[0].rx");
    const double rot_hard = ir >= 0 && amd->vars[ir].has_max ? amd->vars[ir].max : 0.5;
    double u[NU], r[NU], du[NU], m_total = 0, sc = INFINITY, sc_prev = INFINITY;
    if (mst_fmu_get_real(aero, nw->v.a_known, NU, u) >= 3) {
        nw_err(err, err_len, "Newton point: reading the aero unit's motions, alpha, delta_e failed");
        return -1;
    }
    char hist[1500] = "";
    size_t hl = 0;
    const int max_it = set->fsi_max_iter + set->trim_max_iter;
    int it = 0;
    for (;; ++it) {
        if (nw_residual(nw, in, set, u, r, &m_total, &sc)) {
            nw_err(err, err_len, "Newton point: evaluating the units at iteration %d failed (see the log);%s", it, hist);
            return -1;
        }
        if (hl + 40 < sizeof hist) hl += (size_t)snprintf(hist + hl, sizeof hist - hl, " %d:%.3g", it, sc);
        /* below the tolerances: stop at 1/100 of them, or where the steps stop contracting (round-off) */
        if (sc < MST_DN_STOP || (sc < 1.0 && it > 0 && sc > 0.25 * sc_prev)) break;
        if (it >= max_it) {
            nw_err(err, err_len, "Newton point (mach %.3f, altitude %.0f m, nz %.3f): not converged in %d iterations; "
                                 "scaled residual history:%s", in->mach, in->altitude, in->nz, max_it, hist);
            return -1;
        }
        /* a fresh Jacobian when there is none or the last step contracted too little (a new Mach number or
         * load factor alone does not force one: the chord steps tell) */
        int fresh = 0;
        if (!nw->have_lu || (it > 0 && sc > 0.25 * sc_prev)) {
            if (nw_refresh(nw, in, err, err_len)) return -1;
            fresh = 1;
        }
        sc_prev = sc;
        for (;;) {
            memcpy(du, r, sizeof du);
            const int n = NU, one = 1;
            int info = 0;
            dgetrs_("N", &n, &one, nw->lu, &n, nw->ipiv, du, &n, &info, 1);
            ++nw->counts.solves;
            if (info) {
                nw_err(err, err_len, "Newton point: the interface solve failed (info %d)", info);
                return -1;
            }
            /* stay inside the rotations the aero unit accepts: shorten the step until the iterate does */
            double t = 1.0, un[NU];
            for (int tries = 0;; ++tries) {
                for (int i = 0; i < NU; ++i) un[i] = u[i] - t * du[i];
                if (nw_max_rotation(un) <= rot_hard) break;
                if (tries == 8) {
                    nw_err(err, err_len, "Newton point: even a step of %.3g would rotate a station beyond the %.1f deg "
                                         "the aero unit accepts; scaled residual history:%s", t, rot_hard * 180 / M_PI, hist);
                    return -1;
                }
                t *= 0.5;
            }
            const int in_range = fabs(un[NQ]) <= cs->alpha_max && fabs(un[NQ + 1]) <= cs->delta_e_max;
            if (in_range && (fresh || t == 1.0)) {
                memcpy(u, un, sizeof u);
                break;
            }
            /* a reused factor from a distant point can throw the step far: form J here and step again */
            if (!fresh) {
                if (nw_refresh(nw, in, err, err_len)) return -1;
                fresh = 1;
                continue;
            }
            nw_err(err, err_len, "Newton point (mach %.3f, altitude %.0f m, nz %.3f, mass %.0f kg): the trim needs alpha "
                                 "%.2f deg, delta_e %.2f deg, beyond the lattice's range; history:%s",
                   in->mach, in->altitude, in->nz, m_total, un[NQ] * 180 / M_PI, un[NQ + 1] * 180 / M_PI, hist);
            return -1;
        }
    }
    if (nw_max_rotation(u) > cs->rotation_max) {
        nw_err(err, err_len, "Newton point (mach %.3f, altitude %.0f m, nz %.3f): the converged state rotates a station "
                             "by %.2f deg, beyond the validity %.1f deg of the small-rotation transfer",
               in->mach, in->altitude, in->nz, nw_max_rotation(u) * 180 / M_PI, cs->rotation_max * 180 / M_PI);
        return -1;
    }
    double v3[3];
    if (mst_fmu_get_real(aero, &nw->v.a_out[NQ], 3, v3) >= 3 || mst_fmu_get_real(tr, &nw->v.t_known[4], 1, &out->thrust) >= 3 ||
        mst_fmu_get_real(tr, &nw->v.t_out[2], 1, &out->thrust_required) >= 3 ||
        mst_fmu_get_real(tr, &nw->tr_xcg, 1, &out->x_cg) >= 3 || mst_fmu_get_real(st, &nw->st_tipd, 1, &out->tip_deflection) >= 3 ||
        mst_fmu_get_real(st, &nw->st_tipt, 1, &out->tip_twist) >= 3) {
        nw_err(err, err_len, "Newton point: reading the results failed (see the log)");
        return -1;
    }
    out->alpha = u[NQ];
    out->delta_e = u[NQ + 1];
    out->lift = v3[0];
    out->drag = v3[1];
    out->pitching_moment = v3[2];
    out->m_total = m_total;
    out->residual_normal = r[NQ];
    out->residual_moment = r[NQ + 1];
    out->trim_iterations = it;
    out->fsi_iterations = it; /* one aero + structure evaluation per Newton iteration */
    out->converged = 1;
    return 0;
}

static void nw_cache_free(void *p)
{
    mst_deriv_newton_close(p);
    free(p);
}

int mst_deriv_newton_trim_system(mst_system *s, const mst_point_in *in, const mst_point_settings *set,
                                 mst_point_out *out, char *err, size_t err_len)
{
    mst_deriv_sys_cache *c = mst_deriv_sys_cache_get(s);
    if (!c) return nw_err(err, err_len, "Newton point: out of memory"), -1;
    void **slot = mst_deriv_sys_cache_newton(c, nw_cache_free);
    mst_deriv_newton *nw = *slot;
    if (!nw) {
        nw = malloc(sizeof *nw);
        if (!nw) return nw_err(err, err_len, "Newton point: out of memory"), -1;
        if (mst_deriv_newton_open(s, nw, err, err_len)) return free(nw), -1;
        *slot = nw;
    }
    return mst_deriv_newton_trim(nw, in, set, out, err, err_len);
}
