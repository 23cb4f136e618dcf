/* bench_mission_scan.c: how smooth the discrete coupled mission is along one mission design variable (the
 * line-search view of the study's mission and profile optimisations). The a320 reference mission on a fixed
 * grid (T_est from the built-in polar at the reference program, as the study), the variable k of
 * mst_dms_design_name moved over v_k (1 + s), s in [-rel, rel] at M points; at each, trip fuel and its
 * reverse-mode derivative d(trip fuel)/d v_k. Prints every point and, between neighbours, the jump: the
 * trip-fuel difference minus the trapezoid of the two derivatives times the spacing (0 to second order for
 * a smooth function; a jump of the discrete mission shows as a value far above the spacing's square).
 * No assertions (tests/deriv check the derivatives).
 * Usage: bench_mission_scan [case dir] [fmu dir] [k] [rel] [M] [euler|heun|simpson] [N] [split 0|1]
 *        (defaults: k 11 = second cruise length, rel 1e-3, M 41, euler, 50 steps, split 0)
 */
#include "bench_clock.h"
#include "bench_system.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mst_deriv_mission_coupled.h"
#include "mst_mission_design.h"
#include "mst_mission_program.h"


int main(int argc, char **argv)
{
    const char *case_dir = argc > 1 ? argv[1] : BENCH_CASE, *fmu_dir = argc > 2 ? argv[2] : BENCH_FMU_DIR;
    const int k = argc > 3 ? atoi(argv[3]) : 11;
    const double rel = argc > 4 ? atof(argv[4]) : 1e-3;
    const int m = argc > 5 ? atoi(argv[5]) : 41;
    mst_mission_scheme scheme = MST_MISSION_EULER;
    if (argc > 6 && mst_mission_scheme_parse(argv[6], &scheme) != 0) {
        fprintf(stderr, "scheme %s: euler, heun or simpson\n", argv[6]);
        return 2;
    }
    const int n = argc > 7 ? atoi(argv[7]) : 50, split = argc > 8 ? atoi(argv[8]) : 0;
    if (k < 0 || k >= MST_DMS_N_DESIGN || m < 2 || n < 1 || !(rel > 0.0)) {
        fprintf(stderr, "bad arguments (k 0..%d, M >= 2, N >= 1, rel > 0)\n", MST_DMS_N_DESIGN - 1);
        return 2;
    }
    char err[8192];
    mst_case *c;
    mst_mission_program prog;
    mst_system *s;
    if (bench_open(case_dir, fmu_dir, &c, &prog, &s))
        return 1;
    int rc = 1;
    mst_mission_coupled mc;
    double t_est = 0.0, v0[MST_DMS_N_DESIGN], f_prev = 0.0, d_prev = 0.0, x_prev = 0.0, worst = 0.0;
    if (mst_mission_coupled_prepare(s, &prog, &mc, err, sizeof err) != 0 ||
        mst_mission_estimate_time(mc.mission, NULL, &t_est, err, sizeof err) != 0 ||
        mst_mission_design_get(&prog, v0, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        goto done;
    }
    if (k == 0)
        v0[0] = mc.m_fuel0;
    mst_mission_settings set;
    mst_mission_settings_default(&set);
    set.scheme = scheme;
    set.n_steps = n;
    set.t_est = t_est;
    set.split_switches = split;
    printf("mission scan: %s, %d steps (h %.2f s), split %d, %s from %.10g over +-%g relative, %d points\n",
           mst_mission_scheme_name(scheme), n, t_est / n, split, mst_dms_design_name[k], v0[k], rel, m);
    printf("%4s %22s %18s %16s %12s %10s\n", "i", "value", "trip fuel [kg]", "d/dv", "jump [kg]", "time [s]");
    const double t_all = bench_now();
    for (int i = 0; i < m; ++i) {
        double v[MST_DMS_N_DESIGN];
        memcpy(v, v0, sizeof v);
        v[k] = v0[k] * (1.0 + rel * (2.0 * i / (m - 1) - 1.0));
        if (mst_mission_design_set(&prog, v, err, sizeof err) != 0) {
            fprintf(stderr, "%s\n", err);
            goto done;
        }
        mst_deriv_mission_coupled d;
        const double t0 = bench_now();
        if (mst_deriv_mission_coupled_run(s, &prog, &set, NULL, v[0], 0, &d, err, sizeof err) != 0) {
            printf("%4d %22.12g  failed: %s\n", i, v[k], err);
            continue;
        }
        const double f = d.m.value[MST_DMS_TRIP_FUEL], df = d.d_design[MST_DMS_TRIP_FUEL][k];
        mst_deriv_mission_coupled_free(&d);
        if (i > 0) {
            const double jump = (f - f_prev) - 0.5 * (df + d_prev) * (v[k] - x_prev);
            worst = jump * jump > worst * worst ? jump : worst;
            printf("%4d %22.12g %18.9f %16.8g %12.3e %10.3f\n", i, v[k], f, df, jump, bench_now() - t0);
        } else
            printf("%4d %22.12g %18.9f %16.8g %12s %10.3f\n", i, v[k], f, df, "", bench_now() - t0);
        f_prev = f;
        d_prev = df;
        x_prev = v[k];
    }
    printf("largest jump %.3e kg; %.1f s in all\n", worst, bench_now() - t_all);
    rc = 0;
done:
    mst_system_close(&s);
    mst_case_free(&c);
    return rc;
}
