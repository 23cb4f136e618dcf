/* bench_deriv.c: times of the point solvers and of the total derivatives, with the counts of
 * factorisations, directional-derivative calls and solves beside them (issue 10, item 5).
 *
 *  (a) warm cruise sweep (Mach 0.78, FL350, 20 t payload, fuel 14,000 -> 4,000 kg in 20 points, each point
 *      warm-started from the previous one, what a mission does), Gauss-Seidel + Aitken (mst_point_trim)
 *      against Newton on the interface (mst_deriv_newton_trim, factor reused);
 *  (b) the point adjoint at the mid-cruise point (all 8 point inputs, Mach included, and the 266 design
 *      variables);
 *  (c) criteria gradients of all ten load cases w.r.t. all structural variables, nested (trimmed) and in
 *      the study's formulation (alpha_i, delta_e_i variables): the derivative time (forming + solves)
 *      apart from the analyses.
 * CPU time (clock(): the process's, both cores' contention aside) and wall time. Prints; asserts nothing.
 * Usage: bench_deriv [case dir] [fmu dir] [parts, e.g. "c" or "ab"; default all]
 */
#include "bench_clock.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_system.h"
#include "mst_cmd_common.h"
#include "mst_deriv_loads.h"
#include "mst_deriv_newton.h"
#include "mst_deriv_point.h"


static double cpu(void) { return (double)clock() / CLOCKS_PER_SEC; }

static void print_counts(const mst_deriv_counts *k)
{
    printf("      %d aero, %d structure, %d trim directional derivatives; %d factorisations; %d solves\n",
           k->aero_dirders, k->struct_dirders, k->trim_dirders, k->factorisations, k->solves);
}

int main(int argc, char **argv)
{
    const char *case_dir = argc > 1 ? argv[1] : BENCH_CASE, *fmu_dir = argc > 2 ? argv[2] : BENCH_FMU_DIR;
    const char *parts = argc > 3 ? argv[3] : "abc";
    char err[8192];
    mst_case *c = mst_case_load(case_dir, err, sizeof err);
    if (!c) return fprintf(stderr, "%s\n", err), 1;
    int verbose = 0;
    mst_callbacks cb = {mst_cmd_log, &verbose, 0};
    mst_system *s = mst_system_open(c, fmu_dir, &cb, err, sizeof err);
    if (!s) return fprintf(stderr, "%s\n", err), mst_case_free(&c), 1;
    mst_point_settings set;
    mst_point_settings_from_case(c, &set);
    mst_point_in in = {.mach = 0.78, .altitude = 350 * 100 * 0.3048, .nz = 1.0, .payload = 20000, .fuel = 14000,
                       .thrust_from_trim = 1};
    mst_point_out o;
    printf("derivative benchmark: case %s\n", case_dir);
    /* (a) */
    mst_deriv_newton nw;
    if (mst_deriv_newton_open(s, &nw, err, sizeof err)) return fprintf(stderr, "%s\n", err), 1;
    for (int solver = 0; solver < 2 && strchr(parts, 'a'); ++solver) {
        for (int rep = 0; rep < 2; ++rep) { /* rep 0 warms the lattice (Mach) and Newton's factor */
            double t0 = bench_now(), c0 = cpu(), alpha_last = 0, drag_last = 0;
            int iters = 0, fsi = 0;
            const int ev0 = nw.evaluations;
            const mst_deriv_counts k0 = nw.counts;
            for (int i = 0; i < 20; ++i) {
                in.fuel = 14000 - 10000.0 * i / 19.0;
                set.solver = MST_POINT_SOLVER_GS;
                const int rc = solver ? mst_deriv_newton_trim(&nw, &in, &set, &o, err, sizeof err)
                                      : mst_point_trim(s, &in, &set, &o, err, sizeof err);
                set.solver = MST_POINT_SOLVER_CASE;
                if (rc) return fprintf(stderr, "%s\n", err), 1;
                iters += o.trim_iterations;
                fsi += o.fsi_iterations;
                alpha_last = o.alpha;
                drag_last = o.drag;
            }
            const double wall = (bench_now() - t0) / 20, tc = (cpu() - c0) / 20;
            if (rep == 0) continue;
            printf("  (a) warm cruise point, %s: %.2f ms wall, %.2f ms CPU per point (last: alpha %.6f deg, D %.3f N)\n",
                   solver ? "Newton (interface)" : "Gauss-Seidel + Aitken", 1e3 * wall, 1e3 * tc,
                   alpha_last * 180 / M_PI, drag_last);
            if (solver) {
                mst_deriv_counts k = nw.counts;
                k.aero_dirders -= k0.aero_dirders;
                k.struct_dirders -= k0.struct_dirders;
                k.trim_dirders -= k0.trim_dirders;
                k.factorisations -= k0.factorisations;
                k.solves -= k0.solves;
                printf("      over 20 points: %d Newton iterations, %d residual evaluations\n", iters, nw.evaluations - ev0);
                print_counts(&k);
            } else
                printf("      over 20 points: %d trim iterations, %d FSI iterations\n", iters, fsi);
        }
    }
    /* (b) */
    in.fuel = 8000;
    if (mst_point_trim(s, &in, &set, &o, err, sizeof err)) return fprintf(stderr, "%s\n", err), 1;
    if (strchr(parts, 'b')) {
        const size_t nx = mst_deriv_n_design(s);
        double w[MST_DPT_N_OUT] = {1, 0, 0, 0, 0}, d_in[MST_DPT_N_IN], *d_x = malloc(nx * sizeof *d_x);
        for (int rep = 0; rep < 2; ++rep) {
            const double t0 = bench_now(), c0 = cpu();
            if (mst_deriv_point_adjoint(s, &in, &set, w, d_in, d_x, nx, err, sizeof err))
                return fprintf(stderr, "%s\n", err), 1;
            printf("  (b) point adjoint dD/d(inputs, %zu x)%s: %.1f ms wall, %.1f ms CPU\n", nx,
                   rep ? "" : " (first: the lattice's Mach derivative assembled)", 1e3 * (bench_now() - t0),
                   1e3 * (cpu() - c0));
        }
        mst_deriv_jac j;
        if (mst_deriv_jac_form(s, &in, nx, 0, 1, &j, err, sizeof err) == 0) {
            print_counts(&j.counts);
            mst_deriv_jac_free(&j);
        }
        free(d_x);
    }
    /* (c) */
    if (strchr(parts, 'c')) {
        const size_t nx = mst_deriv_n_design(s);
        mst_deriv_lc_result r, st;
        double t0 = bench_now(), c0 = cpu();
        if (mst_deriv_loads_nested(s, &set, NULL, 0, nx, 1, &r, err, sizeof err)) return fprintf(stderr, "%s\n", err), 1;
        printf("  (c) ten load cases, nested: criteria gradients (383 x %zu each) %.2f s wall, %.2f s CPU, of %.2f s "
               "wall, %.2f s CPU total\n", nx, r.seconds_derivatives, r.cpu_seconds_derivatives, bench_now() - t0,
               cpu() - c0);
        print_counts(&r.counts);
        t0 = bench_now();
        c0 = cpu();
        if (mst_deriv_loads_study(s, &set, NULL, 0, r.alpha, r.delta_e, nx, 1, &st, err, sizeof err))
            return fprintf(stderr, "%s\n", err), 1;
        printf("      study formulation: %.2f s wall, %.2f s CPU, of %.2f s wall, %.2f s CPU total\n",
               st.seconds_derivatives, st.cpu_seconds_derivatives, bench_now() - t0, cpu() - c0);
        print_counts(&st.counts);
        mst_deriv_lc_result_free(&r);
        mst_deriv_lc_result_free(&st);
    }
    mst_deriv_newton_close(&nw);
    mst_system_close(&s);
    mst_case_free(&c);
    return 0;
}
