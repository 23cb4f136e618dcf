/* bench_mission_deriv.c: cost of the coupled mission's gradient (mst_deriv_mission_coupled.h) against one
 * mission analysis: the a320 reference mission, Euler at N steps (default 100), the gradient of trip fuel
 * (and the other four functions, same sweep) w.r.t. all of Structure's design variables and the 12 mission
 * variables. Prints the times, their ratio (the goal: 3 or less), and the counts: analyses, point
 * adjoints (each one interface Jacobian formed from the units' directional derivatives, one dense LU, one
 * transposed solve: mst_deriv_jac.h), Mission directional derivatives (4 per point), Mission steps with
 * step sensitivities. Also the split of the gradient's time: the flight with its recording, of which the
 * point adjoints, and the reverse sweep (wall). Wall and CPU time of the process (the machine is shared).
 * No assertions (tests/deriv/test_mission_*.c check the numbers).
 * Usage: bench_mission_deriv [case dir] [fmu dir] [N] [n_x]   (n_x: design variables, default all)
 */
#include "bench_clock.h"
#include "bench_system.h"
#include <stdio.h>
#include <stdlib.h>

#include "mst_deriv_jac.h"
#include "mst_deriv_mission_coupled.h"
#include "mst_mission_program.h"


int main(int argc, char **argv)
{
    const char *case_dir = argc > 1 ? argv[1] : BENCH_CASE, *fmu_dir = argc > 2 ? argv[2] : BENCH_FMU_DIR;
    const int n = argc > 3 ? atoi(argv[3]) : 100;
    char err[8192];
    mst_case *c;
    mst_mission_program prog;
    mst_system *s;
    if (bench_open(case_dir, fmu_dir, &c, &prog, &s))
        return 1;
    size_t n_x = mst_deriv_n_design(s);
    if (argc > 4 && (size_t)atol(argv[4]) < n_x)
        n_x = (size_t)atol(argv[4]);
    mst_mission_coupled mc;
    double t_est = 0.0;
    int rc = 1;
    if (mst_mission_coupled_prepare(s, &prog, &mc, err, sizeof err) != 0 ||
        mst_mission_estimate_time(mc.mission, NULL, &t_est, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        goto done;
    }
    mst_mission_settings set;
    mst_mission_settings_default(&set);
    set.scheme = MST_MISSION_EULER;
    set.n_steps = n;
    set.t_est = t_est;
    mst_mission_result res;
    double t0 = bench_now(), c0 = bench_cpu_now();
    if (mst_deriv_mission_coupled_fly(s, &prog, &set, NULL, mc.m_fuel0, &res, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        goto done;
    }
    const double t_an = bench_now() - t0, c_an = bench_cpu_now() - c0;
    const long an = res.n_aero_evals;
    mst_mission_result_free(&res);
    mst_deriv_mission_coupled d;
    t0 = bench_now();
    c0 = bench_cpu_now();
    if (mst_deriv_mission_coupled_run(s, &prog, &set, NULL, mc.m_fuel0, n_x, &d, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        goto done;
    }
    const double t_gr = bench_now() - t0, c_gr = bench_cpu_now() - c0;
    printf("coupled mission gradient benchmark: case %s, euler, %d steps, %zu structural + %d mission variables\n",
           case_dir, n, n_x, MST_DMS_N_DESIGN);
    printf("  one analysis:           %8.3f s wall, %8.3f s CPU  (%ld trimmed analyses, trip fuel %.4f kg)\n", t_an,
           c_an, an, d.m.value[MST_DMS_TRIP_FUEL]);
    printf("  analysis + gradient:    %8.3f s wall, %8.3f s CPU  (ratio %.2f wall, %.2f CPU; goal <= 3)\n", t_gr, c_gr,
           t_gr / t_an, c_gr / c_an);
    printf("    recorded flight        %8.3f s, of which point adjoints %.3f s (%.1f ms each)\n", d.t_analysis,
           d.t_adjoint, 1e3 * d.t_adjoint / (double)(d.m.n_points ? d.m.n_points : 1));
    printf("    reverse sweep + chain  %8.3f s\n", d.t_derivative);
    printf("  counts: %ld analyses, %ld point adjoints (interface Jacobian + 1 LU + 1 transposed solve each), "
           "%ld Mission directional derivatives, %ld Mission steps with step sensitivities\n",
           d.res.n_aero_evals, d.m.n_points, 4 * d.m.n_points, d.m.n_steps);
    printf("  d(trip fuel)/d(initial fuel) %.6f, d(trip fuel)/d(x[0]) %.3f kg/m\n",
           d.d_design[MST_DMS_TRIP_FUEL][0], n_x ? d.d_struct[0] : 0.0);
    mst_deriv_mission_coupled_free(&d);
    rc = 0;
done:
    mst_system_close(&s);
    mst_case_free(&c);
    return rc;
}
