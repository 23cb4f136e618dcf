/* test_deriv_newton.c: the Newton point on the station interface against Gauss-Seidel + Aitken
 * (deriv.newton).
 *
 * Both solvers at tight tolerances (FSI 1e-13 m/rad, trim 1e-13 relative) on: a warm cruise sequence (Mach
 * 0.78, FL350, fuel 12,000 / 8,000 / 4,000 kg), a climb at given thrust, and one load case (LC01, +2.5 g at
 * Mach 0.902, started from the cruise solution: a new Mach number and a far start). The converged points
 * agree: alpha and delta_e to 1e-9 rad, lift and drag to 1e-9 relative (the two converge the same discrete
 * equations; each meets the tolerances above, whose effect on these outputs is ~1e-12), tip deflection
 * to 1e-9 m; and each satisfies the trim tolerance re-read from Trim. The reused factor is exercised:
 * the second and third cruise points form no new Jacobian.
 * Usage: test_deriv_newton <case dir> <fmu dir>
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "deriv_test.h"
#include "mst_deriv_newton.h"

/* Cold start: zero motions, alpha = delta_e = 0 on the aero unit, so neither solver starts at the other's
 * answer. */
static void cold(mst_system *s)
{
    static const char *const uc[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
    mst_fmu *a = mst_system_unit(s, MST_ROLE_AERO);
    char name[32];
    mst_fmu_set_by_name(a, "alpha", 0.0);
    mst_fmu_set_by_name(a, "delta_e", 0.0);
    for (int i = 0; i < MST_DJ_NQ / 6; ++i)
        for (int k = 0; k < 6; ++k) {
            snprintf(name, sizeof name, "disp[%d].%s", i, uc[k]);
            mst_fmu_set_by_name(a, name, 0.0);
        }
}

static void compare(mst_system *s, mst_deriv_newton *nw, const mst_point_in *in, const char *label)
{
    char err[8192], what[256];
    mst_point_settings set;
    deriv_tight_settings(&set);
    mst_point_out g, n;
    set.solver = MST_POINT_SOLVER_GS;
    cold(s);
    int rc = mst_point_trim(s, in, &set, &g, err, sizeof err);
    snprintf(what, sizeof what, "%s: Gauss-Seidel converges", label);
    CHECK(rc == 0, rc ? err : what);
    const int f0 = nw->counts.factorisations;
    cold(s);
    rc = mst_deriv_newton_trim(nw, in, &set, &n, err, sizeof err);
    snprintf(what, sizeof what, "%s: Newton converges", label);
    CHECK(rc == 0, rc ? err : what);
    if (rc) return;
    printf("%s: GS alpha %.9f deg (%d trim, %d FSI it.), Newton %.9f deg (%d it., %d new factorisations); D %.6f / %.6f N\n",
           label, g.alpha * 180 / M_PI, g.trim_iterations, g.fsi_iterations, n.alpha * 180 / M_PI, n.trim_iterations,
           nw->counts.factorisations - f0, g.drag, n.drag);
    snprintf(what, sizeof what, "%s: alpha Newton = Gauss-Seidel", label);
    CHECK_ABS(n.alpha, g.alpha, 1e-9, what);
    snprintf(what, sizeof what, "%s: delta_e Newton = Gauss-Seidel", label);
    CHECK_ABS(n.delta_e, g.delta_e, 1e-9, what);
    snprintf(what, sizeof what, "%s: lift Newton = Gauss-Seidel", label);
    CHECK_REL(n.lift, g.lift, 1e-9, 1.0, what);
    snprintf(what, sizeof what, "%s: drag Newton = Gauss-Seidel", label);
    CHECK_REL(n.drag, g.drag, 1e-9, 1.0, what);
    snprintf(what, sizeof what, "%s: tip deflection Newton = Gauss-Seidel", label);
    CHECK_ABS(n.tip_deflection, g.tip_deflection, 1e-9, what);
    double rn = NAN, rm = NAN;
    mst_fmu *t = mst_system_unit(s, MST_ROLE_TRIM);
    mst_fmu_get_by_name(t, "residual_normal", &rn);
    mst_fmu_get_by_name(t, "residual_moment", &rm);
    snprintf(what, sizeof what, "%s: Newton's point is trimmed (Trim's residuals)", label);
    CHECK(fabs(rn) / (n.m_total * 9.80665) < set.trim_tol && fabs(rm) / (n.m_total * 9.80665 * 4.18) < set.trim_tol, what);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s <case dir> <fmu dir>\n", argv[0]);
        return 2;
    }
    char err[8192];
    mst_case *c;
    mst_system *s;
    if (deriv_open(argv[1], argv[2], &c, &s)) return test_summary();
    mst_deriv_newton nw;
    if (s && mst_deriv_newton_open(s, &nw, err, sizeof err) == 0) {
        mst_point_in in = {.mach = 0.78, .altitude = 350 * 100 * 0.3048, .nz = 1.0, .payload = 20000, .fuel = 12000,
                           .thrust_from_trim = 1};
        char label[64];
        for (int i = 0; i < 3; ++i) {
            in.fuel = 12000 - 4000.0 * i;
            snprintf(label, sizeof label, "cruise, fuel %.0f kg", in.fuel);
            compare(s, &nw, &in, label);
        }
        /* warm sequence: each point from the previous one's solution, the factor reused */
        mst_point_settings set;
        deriv_tight_settings(&set);
        mst_point_out o, g;
        for (int i = 0; i < 3; ++i) {
            in.fuel = 5000 + 1000.0 * i;
            const int f0 = nw.counts.factorisations;
            const int rc = mst_deriv_newton_trim(&nw, &in, &set, &o, err, sizeof err);
            CHECK(rc == 0, rc ? err : "warm Newton point converges");
            printf("warm cruise, fuel %.0f kg: %d Newton iterations, %d new factorisations\n", in.fuel, o.trim_iterations,
                   nw.counts.factorisations - f0);
            CHECK(o.trim_iterations > 0 && nw.counts.factorisations == f0,
                  "warm cruise point: Newton steps with the previous point's factor, no new Jacobian");
            set.solver = MST_POINT_SOLVER_GS;
            CHECK(mst_point_trim(s, &in, &set, &g, err, sizeof err) == 0, err);
            set.solver = MST_POINT_SOLVER_CASE;
            CHECK_ABS(o.alpha, g.alpha, 1e-9, "warm cruise: alpha Newton = Gauss-Seidel (warm from Newton's)");
            CHECK_REL(o.drag, g.drag, 1e-9, 1.0, "warm cruise: drag Newton = Gauss-Seidel");
        }
        const mst_point_in climb = {.mach = 0.6, .altitude = 6000, .gamma = 0.05, .accel = 0.2, .nz = cos(0.05),
                                    .payload = 18000, .fuel = 12000, .thrust = 120000, .thrust_from_trim = 0};
        compare(s, &nw, &climb, "climb at given thrust");
        mst_point_in lc;
        mst_point_in_load_case(mst_case_load_case(c, 0), &lc);
        compare(s, &nw, &lc, "LC01");
        mst_deriv_newton_close(&nw);
    } else if (s)
        CHECK(0, err);
    mst_system_close(&s);
    mst_case_free(&c);
    return test_summary();
}
