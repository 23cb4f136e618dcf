/* msn_flight.c: CVODES integration of the segment program with exact event switches (see msn_flight.h).
 *
 * Method: Adams-Moulton (non-stiff point-mass dynamics) with Newton iteration on a dense 4x4 system
 * (exact Jacobian from msn_jac.h),
 * relative tolerance m->rtol, absolute tolerances rtol x (1 km, 100 m, 10 m/s, 100 kg), the state
 * scales at which an error is negligible. Root functions (index: meaning):
 *   0: q - q_end, the end event       1: dir * dq/dt - rate_min (> 0 while the event is approached)
 *   2: h (altitude above 0)           3: m_f (fuel left)
 *   4: T_max - T (thrust-required kinds)   5: T (thrust-required kinds)   6: t_max - t (time bound)
 */
#include "msn_flight.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "atm.h"
#include "msn_jac.h"

#define MSN_NROOT 7
#define MSN_EVENT_RTOL 1e-12 /* a segment whose event is met to this at its start ends at once */

struct msn_solver {
    SUNContext ctx;
    void *cv;
    N_Vector y, atol;
    SUNMatrix a;
    SUNLinearSolver ls;
    /* the call in progress */
    const msn_mission *m;
    const msn_fstate *f;
    double drag;
    int rhs_failed;
    char rhs_err[256];
    char cv_err[256]; /* CVODES's last error message: an FMU may log only through its callback, never stderr */
    long n_steps, n_rhs;
    /* step sensitivities (msn_flight.h): S[r][c] = d z_r(end) / d col_c */
    int sens_on, sens_init;
    N_Vector *ys;         /* MSN_NC vectors of length MSN_NY: rows 0..3 of S during integration */
    double S[MSN_NZ][MSN_NC];
    double dtau[MSN_NC];  /* sensitivity of the time of the switch being processed */
};

static int required_thrust(int kind) { return kind == MSN_SEG_CRUISE || kind == MSN_SEG_CLIMB_RATE_MACH; }

/* Smallest useful rate of the event quantity. A thrust-setting climb approaches its ceiling only
 * asymptotically (the rate vanishes there), so an altitude event is declared unreachable when the climb
 * (or descent) rate falls below 100 ft/min, the service-ceiling criterion (FAR/CS 25 usage). */
#define MSN_MIN_CLIMB_RATE (100.0 * ATM_FT / 60.0) /* m/s */
static double rate_min(const msn_segment *sg)
{
    int thrust_law = sg->kind == MSN_SEG_CLIMB_CAS || sg->kind == MSN_SEG_CLIMB_MACH;
    int alt_event = sg->event == MSN_EV_ALTITUDE || sg->event == MSN_EV_DALTITUDE;
    return thrust_law && alt_event ? MSN_MIN_CLIMB_RATE : 0.0;
}

static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *ud)
{
    msn_solver *s = ud;
    msn_point p;
    const msn_segment *sg = &s->m->seg[s->f->seg];
    if (msn_point_eval(s->m, sg, &s->f->s0, s->drag, t, N_VGetArrayPointer(y), &p, s->rhs_err,
                       sizeof s->rhs_err) != 0) {
        s->rhs_failed = 1;
        return 1; /* recoverable: CVODES retries with a smaller step if a trial point left the model */
    }
    memcpy(N_VGetArrayPointer(ydot), p.dy, sizeof p.dy);
    return 0;
}

/* sensitivity right-hand sides: dS/dt = f_y S + f_p for every column (f_p of the current segment's
 * constants, the drag and the OEM) */
static int sens_rhs(int ns, sunrealtype t, N_Vector y, N_Vector ydot, N_Vector *ys, N_Vector *ysdot, void *ud,
                    N_Vector tmp1, N_Vector tmp2)
{
    (void)ydot;
    (void)tmp1;
    (void)tmp2;
    msn_solver *s = ud;
    msn_point_jac j;
    int seg = s->f->seg;
    if (msn_point_jacobian(s->m, &s->m->seg[seg], &s->f->s0, s->drag, t, N_VGetArrayPointer(y), &j, s->rhs_err,
                           sizeof s->rhs_err) != 0) {
        s->rhs_failed = 1;
        return 1;
    }
    for (int c = 0; c < ns; ++c) {
        const double *v = N_VGetArrayPointer(ys[c]);
        double *o = N_VGetArrayPointer(ysdot[c]);
        int pk = c == MSN_COL_DRAG ? MSN_D_DRAG : c == MSN_COL_OEM ? MSN_D_OEM : c == MSN_COL_C1(seg) ? MSN_D_C1
               : c == MSN_COL_C2(seg) ? MSN_D_C2 : -1;
        for (int r = 0; r < MSN_NY; ++r) {
            double a = pk >= 0 ? j.dy[r][pk] : 0.0;
            for (int k = 0; k < MSN_NY; ++k)
                a += j.dy[r][k] * v[k];
            o[r] = a;
        }
    }
    return 0;
}

/* Newton-iteration Jacobian df/dy, exact (msn_jac.h), instead of CVODES' difference quotients */
static int jac_fn(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *ud, N_Vector t1, N_Vector t2,
                  N_Vector t3)
{
    (void)fy;
    (void)t1;
    (void)t2;
    (void)t3;
    msn_solver *s = ud;
    msn_point_jac j;
    if (msn_point_jacobian(s->m, &s->m->seg[s->f->seg], &s->f->s0, s->drag, t, N_VGetArrayPointer(y), &j, s->rhs_err,
                           sizeof s->rhs_err) != 0) {
        s->rhs_failed = 1;
        return 1;
    }
    for (int r = 0; r < MSN_NY; ++r)
        for (int k = 0; k < MSN_NY; ++k)
            SM_ELEMENT_D(J, r, k) = j.dy[r][k];
    return 0;
}

static int roots(sunrealtype t, N_Vector y, sunrealtype *g, void *ud)
{
    msn_solver *s = ud;
    msn_point p;
    const msn_segment *sg = &s->m->seg[s->f->seg];
    const double *yy = N_VGetArrayPointer(y);
    if (msn_point_eval(s->m, sg, &s->f->s0, s->drag, t, yy, &p, s->rhs_err, sizeof s->rhs_err) != 0) {
        s->rhs_failed = 1;
        return -1;
    }
    g[0] = p.event_q - msn_event_target(sg);
    g[1] = s->f->dir * p.event_rate - rate_min(sg);
    g[2] = yy[1];
    g[3] = yy[3];
    g[4] = required_thrust(sg->kind) ? p.t_max - p.thrust : 1.0;
    g[5] = required_thrust(sg->kind) ? p.thrust : 1.0;
    g[6] = s->m->max_time - t;
    return 0;
}

/* CVODES's error handler: keeps the message for the error the caller reports (through the FMU's logger),
 * instead of SUNDIALS's default of printing on stderr. */
static void cv_error(int code, const char *module, const char *function, char *msg, void *data)
{
    msn_solver *s = data;
    snprintf(s->cv_err, sizeof s->cv_err, "%s %s (%d): %s", module ? module : "", function ? function : "", code,
             msg ? msg : "");
}

int msn_solver_create(msn_solver **out, char *err, size_t n)
{
    *out = NULL;
    msn_solver *s = calloc(1, sizeof *s);
    if (!s) {
        snprintf(err, n, "mission solver: out of memory");
        return -1;
    }
    if (SUNContext_Create(NULL, &s->ctx) != 0)
        goto fail;
    s->y = N_VNew_Serial(MSN_NY, s->ctx);
    s->atol = N_VNew_Serial(MSN_NY, s->ctx);
    if (!s->y || !s->atol)
        goto fail;
    N_VConst(1.0, s->y);
    s->cv = CVodeCreate(CV_ADAMS, s->ctx);
    if (!s->cv || CVodeSetErrHandlerFn(s->cv, cv_error, s) != CV_SUCCESS || CVodeInit(s->cv, rhs, 0.0, s->y) != CV_SUCCESS)
        goto fail;
    s->a = SUNDenseMatrix(MSN_NY, MSN_NY, s->ctx);
    s->ls = SUNLinSol_Dense(s->y, s->a, s->ctx);
    if (!s->a || !s->ls || CVodeSetLinearSolver(s->cv, s->ls, s->a) != CV_SUCCESS)
        goto fail;
    if (CVodeSetJacFn(s->cv, jac_fn) != CV_SUCCESS || CVodeSetUserData(s->cv, s) != CV_SUCCESS || CVodeRootInit(s->cv, MSN_NROOT, roots) != CV_SUCCESS ||
        CVodeSetMaxNumSteps(s->cv, 200000) != CV_SUCCESS || CVodeSetNoInactiveRootWarn(s->cv) != CV_SUCCESS)
        goto fail;
    *out = s;
    return 0;
fail:
    snprintf(err, n, "mission solver: CVODES set-up failed");
    msn_solver_free(&s);
    return -1;
}

void msn_solver_free(msn_solver **ps)
{
    if (!ps || !*ps)
        return;
    msn_solver *s = *ps;
    if (s->ys)
        N_VDestroyVectorArray(s->ys, MSN_NC);
    if (s->cv)
        CVodeFree(&s->cv);
    if (s->ls)
        SUNLinSolFree(s->ls);
    if (s->a)
        SUNMatDestroy(s->a);
    if (s->y)
        N_VDestroy(s->y);
    if (s->atol)
        N_VDestroy(s->atol);
    if (s->ctx)
        SUNContext_Free(&s->ctx);
    free(s);
    *ps = NULL;
}

void msn_solver_stats(const msn_solver *s, long *n_steps, long *n_rhs)
{
    *n_steps = s->n_steps;
    *n_rhs = s->n_rhs;
}

/* "t ... s, x ... km, ..." for error messages. */
static void state_str(const msn_fstate *f, char *buf, size_t n)
{
    double h = f->y[1], v = f->y[2];
    double mach = v / atm_tas_from_mach(1.0, h, NULL, NULL);
    snprintf(buf, n, "t %.6g s, distance %.6g km, altitude %.6g m (FL %.4g), TAS %.6g m/s, Mach %.4f, CAS %.5g kt, fuel %.6g kg",
             f->t, f->y[0] * 1e-3, h, h / (100.0 * ATM_FT), v, mach, atm_cas_from_tas(v, h) / ATM_KT, f->y[3]);
}

static double event_scale(const msn_segment *sg) { return fmax(fabs(msn_event_target(sg)), 1.0); }

/* Finishes segment f->seg and enters the following ones until one needs integration (returns 1), the
 * mission is finished (0) or an error stops it (-1). `start` = 1: f->seg has not started yet.
 * `checks` = 0: stop at the first integrated segment without its start checks (they need the drag),
 * leaving it pending. */
/* Sensitivity map of an instant weight-fraction segment j on the total-derivative rows D (0..3). */
static void wf_sens(msn_solver *sv, const msn_mission *m, const msn_fstate *f, int j)
{
    const msn_segment *sg = &m->seg[j];
    double h = f->y[1], v = f->y[2], wf = sg->c1, hn = sg->value;
    double mass = m->m_oem + m->m_payload + f->y[3];
    atm_state a;
    atm_dstate da;
    atm_isa(h, &a, &da);
    double c_m, c_h, m_c, m_h, t_m, t_h;
    double cas = atm_cas_from_mach(v / a.a, h, &c_m, &c_h);
    double cas_v = c_m / a.a, cas_h = c_h - c_m * v * da.da / (a.a * a.a);
    double mn = atm_mach_from_cas(cas, hn, &m_c, &m_h);
    atm_tas_from_mach(mn, hn, &t_m, &t_h);
    double tas_cas = t_m * m_c, tas_hn = t_m * m_h + t_h;
    for (int c = 0; c < MSN_NC; ++c) {
        double dh = sv->S[1][c], dv = sv->S[2][c], dmf = sv->S[3][c];
        double dhn = c == MSN_COL_VALUE(j) ? 1.0 : 0.0;
        sv->S[3][c] = wf * dmf - (1.0 - wf) * (c == MSN_COL_OEM ? 1.0 : 0.0) + (c == MSN_COL_C1(j) ? mass : 0.0);
        sv->S[1][c] = dhn;
        sv->S[2][c] = tas_cas * (cas_v * dv + cas_h * dh) + tas_hn * dhn;
    }
}

/* Entering integrated segment B with rates f_B at the switch: S = D - f_B dtau; the segment-start rows
 * become the total derivatives of (t, x, h, m_f) at the switch. */
static void enter_sens(msn_solver *sv, const double fb[MSN_NY])
{
    for (int c = 0; c < MSN_NC; ++c) {
        sv->S[4][c] = sv->dtau[c];
        sv->S[5][c] = sv->S[0][c];
        sv->S[6][c] = sv->S[1][c];
        sv->S[7][c] = sv->S[3][c];
        for (int r = 0; r < MSN_NY; ++r)
            sv->S[r][c] -= fb[r] * sv->dtau[c];
    }
}

static int enter_segments(const msn_mission *m, msn_fstate *f, double drag, int start, int checks,
                          msn_solver *sv, char *err, size_t n)
{
    char st[320];
    if (!start) {
        f->rec[f->seg].t1 = f->t;
        f->rec[f->seg].x1 = f->y[0];
        f->rec[f->seg].mf1 = f->y[3];
        f->rec[f->seg].h1 = f->y[1];
        f->rec[f->seg].v1 = f->y[2];
        ++f->seg;
        ++f->n_switch;
    }
    while (f->seg < m->n_seg) {
        const msn_segment *sg = &m->seg[f->seg];
        msn_record *r = &f->rec[f->seg];
        r->t0 = f->t;
        r->x0 = f->y[0];
        r->mf0 = f->y[3];
        if (sg->kind == MSN_SEG_WEIGHT_FRACTION) {
            if (sv)
                wf_sens(sv, m, f, f->seg);
            double cas = atm_cas_from_tas(f->y[2], f->y[1]);
            double mass = m->m_oem + m->m_payload + f->y[3];
            f->y[3] -= (1.0 - sg->c1) * mass;
            if (f->y[3] < 0.0) {
                state_str(f, st, sizeof st);
                snprintf(err, n, "segment %g (weight fraction %g): fuel exhausted (%s)", sg->id, sg->c1, st);
                return -1;
            }
            f->y[1] = sg->value;
            f->y[2] = atm_tas_from_cas(cas, f->y[1]);
            r->t1 = f->t;
            r->x1 = f->y[0];
            r->mf1 = f->y[3];
            r->h1 = f->y[1];
            r->v1 = f->y[2];
            ++f->seg;
            ++f->n_switch;
            continue;
        }
        f->s0 = (msn_seg_start){f->t, f->y[0], f->y[1], f->y[3]};
        f->pending = 1;
        if (!checks)
            return 1;
        msn_point p;
        if (msn_point_eval(m, sg, &f->s0, drag, f->t, f->y, &p, err, n) != 0)
            return -1;
        /* the speed the segment holds must be the one it starts with (1e-3: a program check, not a
         * tolerance of the physics) */
        double held = -1.0, have = 0.0;
        if (sg->kind == MSN_SEG_CLIMB_CAS) {
            held = sg->c1;
            have = p.cas;
        } else if (sg->kind == MSN_SEG_CLIMB_MACH) {
            held = sg->c1;
            have = p.mach;
        } else if (required_thrust(sg->kind)) {
            held = sg->c2;
            have = p.mach;
        }
        if (held > 0.0 && fabs(have - held) > 1e-3 * held) {
            state_str(f, st, sizeof st);
            snprintf(err, n, "segment %g (%s): holds %s %g but starts at %g (%s)", sg->id, msn_kind_name(sg->kind),
                     sg->kind == MSN_SEG_CLIMB_CAS ? "CAS (m/s)" : "Mach", held, have, st);
            return -1;
        }
        if (required_thrust(sg->kind) && (p.thrust > p.t_max || p.thrust < 0.0)) {
            state_str(f, st, sizeof st);
            snprintf(err, n, "segment %g (%s): thrust required %g N outside [0, maximum thrust %g N] (%s)", sg->id,
                     msn_kind_name(sg->kind), p.thrust, p.t_max, st);
            return -1;
        }
        double g0 = p.event_q - msn_event_target(sg);
        if (fabs(g0) <= MSN_EVENT_RTOL * event_scale(sg)) {
            f->pending = 0;
            r->t1 = f->t;
            r->x1 = f->y[0];
            r->mf1 = f->y[3];
            r->h1 = f->y[1];
            r->v1 = f->y[2];
            ++f->seg;
            ++f->n_switch;
            continue;
        }
        if (!(p.event_rate * g0 < 0.0) || fabs(p.event_rate) <= rate_min(sg)) {
            state_str(f, st, sizeof st);
            snprintf(err, n,
                     "segment %g (%s): end event %s = %.6g cannot be reached: it is %.6g and moves %s (rate %.4g/s; "
                     "climb rate %.4g m/s, acceleration %.4g m/s^2, thrust %.6g N, drag %.6g N; %s)",
                     sg->id, msn_kind_name(sg->kind), msn_event_name(sg->event), msn_event_target(sg), p.event_q,
                     p.event_rate == 0.0 ? "not at all" : "away from it", p.event_rate, p.dy[1], p.dy[2], p.thrust,
                     p.drag, st);
            return -1;
        }
        f->dir = g0 > 0.0 ? -1.0 : 1.0;
        f->pending = 0;
        if (sv)
            enter_sens(sv, p.dy);
        return 1;
    }
    f->pending = 0;
    f->finished = 1;
    return 0;
}

int msn_fstate_init(const msn_mission *m, msn_fstate *f, char *err, size_t n)
{
    memset(f, 0, sizeof *f);
    if (msn_mission_check(m, err, n) != 0) {
        f->failed = 1;
        return -1;
    }
    f->t = 0.0;
    f->y[0] = 0.0;
    f->y[1] = m->h0;
    f->y[2] = atm_tas_from_cas(m->cas0, m->h0);
    f->y[3] = m->m_fuel0;
    f->seg = 0;
    /* Everything, instant segments included, is entered at the first advance (the start checks need the
     * drag; the instant segments' sensitivity jumps belong to the first step). */
    f->s0 = (msn_seg_start){0.0, 0.0, m->h0, m->m_fuel0};
    f->pending = 1;
    return 0;
}

static void set_tolerances(msn_solver *s, const msn_mission *m)
{
    double *a = N_VGetArrayPointer(s->atol);
    a[0] = m->rtol * 1e3;
    a[1] = m->rtol * 1e2;
    a[2] = m->rtol * 1e1;
    a[3] = m->rtol * 1e2;
    CVodeSVtolerances(s->cv, m->rtol, s->atol);
}

/* Newton steps on the interpolant: t <- t - g(t)/g'(t), g' from the point equations. Keeps the refined
 * time only if it lies in the last step and reduces |g|. */
static void refine_root(msn_solver *s, const msn_mission *m, msn_fstate *f, double drag)
{
    const msn_segment *sg = &m->seg[f->seg];
    double target = msn_event_target(sg);
    double t = f->t, y[MSN_NY];
    memcpy(y, f->y, sizeof y);
    msn_point p;
    char e[8];
    if (msn_point_eval(m, sg, &f->s0, drag, t, y, &p, e, sizeof e) != 0)
        return;
    double g = p.event_q - target;
    for (int it = 0; it < 3 && g != 0.0 && p.event_rate != 0.0; ++it) {
        double tn = t - g / p.event_rate;
        if (CVodeGetDky(s->cv, tn, 0, s->y) != CV_SUCCESS)
            break;
        double yn[MSN_NY];
        memcpy(yn, N_VGetArrayPointer(s->y), sizeof yn);
        if (msn_point_eval(m, sg, &f->s0, drag, tn, yn, &p, e, sizeof e) != 0)
            break;
        double gn = p.event_q - target;
        if (!(fabs(gn) < fabs(g)))
            break;
        t = tn;
        g = gn;
        memcpy(y, yn, sizeof y);
    }
    f->t = t;
    memcpy(f->y, y, sizeof y);
}

static const char *guard_text(int i)
{
    switch (i) {
    case 1: return "the end event's rate fell to zero (or the climb rate below 100 ft/min: ceiling) before the event";
    case 2: return "altitude fell below 0";
    case 3: return "fuel exhausted";
    case 4: return "thrust required exceeds the maximum thrust";
    case 5: return "thrust required fell below zero";
    case 6: return "mission time bound exceeded";
    default: return "solver stopped";
    }
}

/* (Re)starts CVODES' forward sensitivities from rows 0..3 of S. */
static int sens_reinit(msn_solver *s)
{
    for (int c = 0; c < MSN_NC; ++c) {
        double *v = N_VGetArrayPointer(s->ys[c]);
        for (int r = 0; r < MSN_NY; ++r)
            v[r] = s->S[r][c];
    }
    if (!s->sens_init) {
        if (CVodeSensInit(s->cv, MSN_NC, CV_SIMULTANEOUS, sens_rhs, s->ys) != CV_SUCCESS ||
            CVodeSensEEtolerances(s->cv) != CV_SUCCESS || CVodeSetSensErrCon(s->cv, SUNTRUE) != CV_SUCCESS)
            return -1;
        s->sens_init = 1;
        return 0;
    }
    return CVodeSensReInit(s->cv, CV_SIMULTANEOUS, s->ys) == CV_SUCCESS ? 0 : -1;
}

static void sens_collect(msn_solver *s, double t)
{
    if (CVodeGetSensDky(s->cv, t, 0, s->ys) != CV_SUCCESS)
        return;
    for (int c = 0; c < MSN_NC; ++c) {
        const double *v = N_VGetArrayPointer(s->ys[c]);
        for (int r = 0; r < MSN_NY; ++r)
            s->S[r][c] = v[r];
    }
}

/* At an end event of segment A at the (refined) time tau: S(tau-) from CVODES, the switch-time
 * sensitivity dtau = -(g_z S + g_value)/(dg/dt), and the total derivatives D = S + f_A dtau (rows 0..3),
 * which enter_segments maps through instant segments into segment B. */
static int sens_switch(msn_solver *s, const msn_mission *m, const msn_fstate *f, double drag, char *err, size_t n)
{
    sens_collect(s, f->t);
    const msn_segment *sg = &m->seg[f->seg];
    msn_point_jac j;
    if (msn_point_jacobian(m, sg, &f->s0, drag, f->t, f->y, &j, err, n) != 0)
        return -1;
    double gz[MSN_NZ] = {0}; /* d g / d (x, h, V, m_f, t0, x0, h0, m_f0) */
    switch (sg->event) {
    case MSN_EV_ALTITUDE: gz[1] = 1.0; break;
    case MSN_EV_DALTITUDE: gz[1] = 1.0; gz[6] = -1.0; break;
    case MSN_EV_CAS: gz[1] = j.cas[MSN_D_H]; gz[2] = j.cas[MSN_D_V]; break;
    case MSN_EV_MACH: gz[1] = j.mach[MSN_D_H]; gz[2] = j.mach[MSN_D_V]; break;
    case MSN_EV_FUEL_RATIO:
        gz[3] = 1.0 / f->s0.m_f;
        gz[7] = -f->y[3] / (f->s0.m_f * f->s0.m_f);
        break;
    case MSN_EV_DISTANCE: gz[0] = 1.0; gz[5] = -1.0; break;
    case MSN_EV_TIME: gz[4] = -1.0; break;
    default: break;
    }
    double rate = j.p.event_rate; /* = g_y f_A + g_t */
    if (rate == 0.0) {
        snprintf(err, n, "segment %g: end event crossed with zero rate (sensitivity undefined)", sg->id);
        return -1;
    }
    for (int c = 0; c < MSN_NC; ++c) {
        double a = c == MSN_COL_VALUE(f->seg) ? -1.0 : 0.0;
        for (int r = 0; r < MSN_NZ; ++r)
            a += gz[r] * s->S[r][c];
        s->dtau[c] = -a / rate;
        for (int r = 0; r < MSN_NY; ++r)
            s->S[r][c] += j.p.dy[r] * s->dtau[c];
    }
    return 0;
}

int msn_solver_enable_sens(msn_solver *s, int on)
{
    if (on && !s->ys) {
        s->ys = N_VCloneVectorArray(MSN_NC, s->y);
        if (!s->ys)
            return -1;
    }
    if (!on && s->sens_init)
        CVodeSensToggleOff(s->cv);
    s->sens_on = on;
    return 0;
}

const double *msn_solver_sens(const msn_solver *s) { return &s->S[0][0]; }

int msn_flight_advance(msn_solver *s, const msn_mission *m, msn_fstate *f, double drag, double t_end, char *err,
                       size_t n)
{
    char st[320];
    s->m = m;
    s->f = f;
    s->drag = drag;
    s->n_steps = s->n_rhs = 0;
    if (s->sens_on) { /* S = [I | 0]: nothing moved yet */
        memset(s->S, 0, sizeof s->S);
        memset(s->dtau, 0, sizeof s->dtau);
        for (int r = 0; r < MSN_NZ; ++r)
            s->S[r][r] = 1.0;
    }
    if (f->failed) {
        snprintf(err, n, "mission: advance after an earlier error");
        return -1;
    }
    if (f->finished)
        return 0; /* landed: the state, mission time included, is held */
    /* A pending segment is entered now, with this drag (a switch at the step start: dtau = 0). */
    if (f->pending) {
        int rc = enter_segments(m, f, drag, 1, 1, s->sens_on ? s : NULL, err, n);
        if (rc < 0) {
            f->failed = 1;
            return -1;
        }
        if (rc == 0)
            return 0;
    }
    int reinit = 1;
    for (int guard = 0; guard < 4 * MSN_MAX_SEG + 8 && f->t < t_end; ++guard) {
        if (reinit) {
            memcpy(N_VGetArrayPointer(s->y), f->y, sizeof f->y);
            if (CVodeReInit(s->cv, f->t, s->y) != CV_SUCCESS) {
                snprintf(err, n, "mission: CVodeReInit failed at t %g s", f->t);
                f->failed = 1;
                return -1;
            }
            set_tolerances(s, m);
            if (s->sens_on && sens_reinit(s) != 0) {
                snprintf(err, n, "mission: CVODES sensitivity set-up failed at t %g s", f->t);
                f->failed = 1;
                return -1;
            }
            reinit = 0;
        }
        CVodeSetStopTime(s->cv, t_end);
        s->rhs_failed = 0;
        sunrealtype tret = f->t;
        int flag = CVode(s->cv, t_end, s->y, &tret, CV_NORMAL);
        long ns = 0, nf = 0;
        CVodeGetNumSteps(s->cv, &ns);
        CVodeGetNumRhsEvals(s->cv, &nf);
        s->n_steps += ns;
        s->n_rhs += nf;
        if (flag < 0) {
            state_str(f, st, sizeof st);
            const msn_segment *sg = &m->seg[f->seg];
            snprintf(err, n, "segment %g (%s): integration failed (CVODE flag %d%s%s%s%s) after %s", sg->id,
                     msn_kind_name(sg->kind), flag, s->rhs_failed ? ": " : "", s->rhs_failed ? s->rhs_err : "",
                     s->cv_err[0] ? ": " : "", s->cv_err, st);
            f->failed = 1;
            return -1;
        }
        f->t = tret;
        memcpy(f->y, N_VGetArrayPointer(s->y), sizeof f->y);
        if (s->sens_on && flag != CV_ROOT_RETURN)
            sens_collect(s, tret);
        if (flag == CV_ROOT_RETURN) {
            int found[MSN_NROOT];
            CVodeGetRootInfo(s->cv, found);
            if (found[0] != 0) {
                refine_root(s, m, f, drag);
                if (s->sens_on && sens_switch(s, m, f, drag, err, n) != 0) {
                    f->failed = 1;
                    return -1;
                }
                int rc = enter_segments(m, f, drag, 0, 1, s->sens_on ? s : NULL, err, n);
                if (rc < 0) {
                    f->failed = 1;
                    return -1;
                }
                if (rc == 0)
                    break;
                reinit = 1;
                continue;
            }
            int which = 1;
            while (which < MSN_NROOT && found[which] == 0)
                ++which;
            const msn_segment *sg = &m->seg[f->seg];
            state_str(f, st, sizeof st);
            snprintf(err, n, "segment %g (%s): end event %s = %.6g not reached: %s (%s)", sg->id,
                     msn_kind_name(sg->kind), msn_event_name(sg->event), msn_event_target(sg), guard_text(which),
                     st);
            f->failed = 1;
            return -1;
        }
        /* CV_SUCCESS or CV_TSTOP_RETURN: at t_end */
        break;
    }
    if (!f->finished && f->t < t_end) {
        snprintf(err, n, "mission: too many segment switches within one step ending at %g s", t_end);
        f->failed = 1;
        return -1;
    }
    return 0;
}

int msn_flight_run(msn_solver *s, const msn_mission *m, msn_fstate *f, double drag, char *err, size_t n)
{
    long steps = 0, nrhs = 0;
    /* one advance to the time bound: it stops when finished (the bound root stops a mission that
     * would not finish) */
    int rc = msn_flight_advance(s, m, f, drag, m->max_time * 1.5, err, n);
    steps += s->n_steps;
    nrhs += s->n_rhs;
    if (rc == 0 && !f->finished) {
        snprintf(err, n, "mission: not finished within the time bound %g s", m->max_time);
        return -1;
    }
    s->n_steps = steps;
    s->n_rhs = nrhs;
    return rc;
}

int msn_flight_point(const msn_mission *m, const msn_fstate *f, double drag, msn_point *p, char *err, size_t n)
{
    int j = f->seg < m->n_seg ? f->seg : m->n_seg - 1;
    /* after the end (or inside an instant segment) report the last integrated segment's equations */
    while (j > 0 && m->seg[j].kind == MSN_SEG_WEIGHT_FRACTION)
        --j;
    if (m->seg[j].kind == MSN_SEG_WEIGHT_FRACTION) {
        memset(p, 0, sizeof *p);
        p->mass = m->m_oem + m->m_payload + f->y[3];
        p->n = 1.0;
        p->mach = f->y[2] / atm_tas_from_mach(1.0, f->y[1], NULL, NULL);
        p->cas = atm_cas_from_tas(f->y[2], f->y[1]);
        return 0;
    }
    return msn_point_eval(m, &m->seg[j], &f->s0, drag, f->t, f->y, p, err, n);
}
