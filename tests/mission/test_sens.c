/* test_sens.c: step sensitivities (msn_flight.h) against central differences of whole advances.
 *
 * Windows of the reference mission: the first step (instant take-off weight fraction, pending entry),
 * a step inside a segment, and a step around every integrated segment's end (a switch inside the step),
 * in drag-input mode (45 kN) and with the built-in polar. Every column of S (start state, segment start
 * values, drag, OEM, c1, c2, end value of every segment) is compared with (z(p+e) - z(p-e))/(2e).
 * Both flights use rtol 1e-12, so the difference quotient's noise is ~1e-12 |z|/e; truncation is
 * O(e^2). Tolerance 2e-5 relative with a floor 1e-9 (|z_r| + 1)/e, which covers the noise.
 */
#include "atm.h"
#include "msn_flight.h"
#include "test_util.h"

static double col_step(const msn_mission *m, int c)
{
    static const double zs[MSN_NZ] = {10.0, 0.5, 1e-2, 0.5, 0.5, 10.0, 0.5, 0.5};
    if (c < MSN_NZ)
        return zs[c];
    if (c == MSN_COL_DRAG)
        return 10.0;
    if (c == MSN_COL_OEM)
        return 1.0;
    int q = c - MSN_NZ - 2, j = q % MSN_MAX_SEG, which = q / MSN_MAX_SEG;
    if (which == 2)
        return 1e-6 * fabs(m->seg[j].value) + 1e-4;
    return m->seg[j].kind == MSN_SEG_WEIGHT_FRACTION && which == 0 ? 1e-6 : 1e-5;
}

static void perturb(msn_mission *m, msn_fstate *f, double *drag, int c, double e)
{
    if (c < MSN_NY)
        f->y[c] += e;
    else if (c == 4)
        f->s0.t += e;
    else if (c == 5)
        f->s0.x += e;
    else if (c == 6)
        f->s0.h += e;
    else if (c == 7)
        f->s0.m_f += e;
    else if (c == MSN_COL_DRAG)
        *drag += e;
    else if (c == MSN_COL_OEM)
        m->m_oem += e;
    else {
        int q = c - MSN_NZ - 2, j = q % MSN_MAX_SEG, which = q / MSN_MAX_SEG;
        if (which == 0)
            m->seg[j].c1 += e;
        else if (which == 1)
            m->seg[j].c2 += e;
        else
            m->seg[j].value += e;
    }
}

static void zvec(const msn_fstate *f, double z[MSN_NZ])
{
    for (int r = 0; r < MSN_NY; ++r)
        z[r] = f->y[r];
    z[4] = f->s0.t;
    z[5] = f->s0.x;
    z[6] = f->s0.h;
    z[7] = f->s0.m_f;
}

static int n_windows_with_switch = 0;

/* S over [ta, tb] from state fa against central differences */
static void check_window(msn_solver *s, const msn_mission *m0, const msn_fstate *fa, double drag0, double tb,
                         const char *what)
{
    char err[512];
    msn_mission m = *m0;
    msn_fstate f = *fa;
    msn_solver_enable_sens(s, 1);
    int rc = msn_flight_advance(s, &m, &f, drag0, tb, err, sizeof err);
    msn_solver_enable_sens(s, 0);
    if (rc) {
        printf("%s: %s\n", what, err);
        CHECK(0, "sensitivity advance");
        return;
    }
    if (f.n_switch > fa->n_switch)
        ++n_windows_with_switch;
    double S[MSN_NZ][MSN_NC], z0[MSN_NZ];
    memcpy(S, msn_solver_sens(s), sizeof S);
    zvec(&f, z0);
    int bad = 0;
    for (int c = 0; c < MSN_NC; ++c) {
        double e = col_step(m0, c), zp[MSN_NZ], zm[MSN_NZ], zq[MSN_NZ];
        /* at idle (thrust setting 0, a bound) S is the right derivative: one-sided second-order
         * difference (-3 z(0) + 4 z(e) - z(2e))/(2e) */
        int q = c - MSN_NZ - 2;
        int one_sided = c >= MSN_COL_C2(0) && c < MSN_COL_VALUE(0) && m0->seg[q - MSN_MAX_SEG].c2 == 0.0;
        for (int sign = 0; sign < 3; ++sign) {
            msn_mission mp = *m0;
            msn_fstate fp = *fa;
            double dp = drag0;
            double ee = one_sided ? (sign == 0 ? e : sign == 1 ? 0.0 : 2.0 * e) : (sign == 0 ? e : -e);
            if (sign == 2 && !one_sided)
                break;
            perturb(&mp, &fp, &dp, c, ee);
            if (msn_flight_advance(s, &mp, &fp, dp, tb, err, sizeof err) != 0) {
                printf("%s: perturbed column %d: %s\n", what, c, err);
                CHECK(0, "perturbed advance");
                return;
            }
            CHECK(fp.seg == f.seg, "perturbation keeps the segment (no switch across the window end)");
            zvec(&fp, sign == 0 ? zp : sign == 1 ? zm : zq);
        }
        for (int r = 0; r < MSN_NZ; ++r) {
            double fd = one_sided ? (-3.0 * zm[r] + 4.0 * zp[r] - zq[r]) / (2.0 * e) : (zp[r] - zm[r]) / (2.0 * e);
            double tol = 2e-5 * fabs(fd) + 1e-9 * (fabs(z0[r]) + 1.0) / e;
            if (!(fabs(S[r][c] - fd) <= tol)) {
                if (bad++ < 6)
                    printf("%s: S[%d][%d] = %.10g, central difference %.10g\n", what, r, c, S[r][c], fd);
            }
            CHECK(fabs(S[r][c] - fd) <= tol, what);
        }
    }
}

int main(void)
{
    char err[512];
    msn_solver *s = NULL;
    CHECK(msn_solver_create(&s, err, sizeof err) == 0, "solver");
    for (int mode = 0; mode < 2; ++mode) {
        msn_mission m;
        msn_mission_default(&m);
        m.use_polar = mode;
        m.rtol = 1e-12;
        double drag = mode ? 0.0 : 45.0e3;
        msn_fstate ref, f;
        CHECK(msn_fstate_init(&m, &ref, err, sizeof err) == 0, "init");
        CHECK(msn_flight_run(s, &m, &ref, drag, err, sizeof err) == 0, "reference flight");
        /* first step, with the pending entry and the take-off weight fraction */
        msn_fstate f0;
        msn_fstate_init(&m, &f0, err, sizeof err);
        check_window(s, &m, &f0, drag, 20.0, mode ? "polar: first step" : "drag input: first step");
        /* a window around each integrated segment's end (skipping very short segments) */
        for (int j = 1; j < m.n_seg - 1; ++j) {
            if (m.seg[j].kind == MSN_SEG_WEIGHT_FRACTION)
                continue;
            double t1 = ref.rec[j].t1, len_next = ref.rec[j + 1].t1 - ref.rec[j + 1].t0;
            double ta = t1 - 5.0, tb = t1 + fmin(5.0, 0.5 * len_next);
            if (m.seg[j + 1].kind == MSN_SEG_WEIGHT_FRACTION)
                tb = t1 + 5.0; /* the last switch ends the mission: the state is held */
            if (ta <= ref.rec[j].t0)
                continue;
            msn_fstate_init(&m, &f, err, sizeof err);
            if (msn_flight_advance(s, &m, &f, drag, ta, err, sizeof err) != 0) {
                printf("%s\n", err);
                CHECK(0, "advance to the window");
                continue;
            }
            char what[96];
            snprintf(what, sizeof what, "%s: switch %g -> %g", mode ? "polar" : "drag input", m.seg[j].id,
                     m.seg[j + 1].id);
            check_window(s, &m, &f, drag, tb, what);
        }
        /* a window inside the long cruise, no switch */
        msn_fstate_init(&m, &f, err, sizeof err);
        double tc = 0.5 * (ref.rec[9].t0 + ref.rec[9].t1);
        msn_flight_advance(s, &m, &f, drag, tc, err, sizeof err);
        check_window(s, &m, &f, drag, tc + 60.0, mode ? "polar: cruise step" : "drag input: cruise step");
    }
    printf("%d windows contained a segment switch\n", n_windows_with_switch);
    CHECK(n_windows_with_switch >= 20, "most windows contain a switch");
    msn_solver_free(&s);
    return test_summary();
}
