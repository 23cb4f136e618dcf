/* bench_structure.c: wing-box timings: assembly + KLU factorisation, one load-set solve with criteria,
 * and the direct sensitivities of every output w.r.t. all 266 design variables (one multi-RHS solve).
 * Prints times (minimum over blocks: the machine is shared), the DOF count and ratios; no assertions. */
#include "bench_clock.h"
#include <math.h>
#include <stdio.h>
#include <time.h>

#include "fem_a320.h"

/* The machine is shared: every time is the minimum over BLOCKS blocks of the mean over a block. */
#define BLOCKS 7


int main(void)
{
    char err[256];
    static double x[FEM_NX], load[FEM_N_DOF];
    if (fem_a320_initial_design(x, err, sizeof err) != 0) {
        printf("initial design failed: %s\n", err);
        return 1;
    }
    fem_wing_def def;
    fem_a320_def(&def);
    fem_wing *w = fem_wing_create(&def, err, sizeof err);
    if (!w) {
        printf("%s\n", err);
        return 1;
    }
    pf_aircraft ac;
    pf_a320(&ac);
    fem_a320_elliptic_load(&ac.wing, 2.5, FEM_A320_MTOW, load);

    const int n_fac = 300, n_sol = 500, n_sens = 10;
    double t_fac = 1e30, t_sol = 1e30, t_sens = 1e30, t_lsens = 1e30, t_table = 1e30;
    static fem_result r;
    static fem_seed seeds[FEM_NX], lseeds[FEM_N_DOF];
    static fem_result dr[FEM_NX];
    for (int k = 0; k < FEM_NX; ++k) seeds[k].dx[k] = 1.0;
    for (int k = 0; k < FEM_N_DOF; ++k) lseeds[k].dload[k] = 1.0;
    for (int b = 0; b < BLOCKS; ++b) {
        double t0 = bench_now();
        for (int i = 0; i < n_fac; ++i) fem_wing_set_design(w, x, err, sizeof err);
        t_fac = fmin(t_fac, (bench_now() - t0) / n_fac);
        t0 = bench_now();
        for (int i = 0; i < n_sol; ++i) fem_wing_analyse(w, load, 2.5, 3000.0, &r, err, sizeof err);
        t_sol = fmin(t_sol, (bench_now() - t0) / n_sol);
        /* The first derivative call after a design change also builds the per-variable section-derivative
         * table (a per-design cost): time it apart, with a single seed. */
        t0 = bench_now();
        fem_wing_derivative(w, load, 2.5, 3000.0, &r, 1, seeds, dr, err, sizeof err);
        t_table = fmin(t_table, bench_now() - t0);
        t0 = bench_now();
        for (int i = 0; i < n_sens; ++i)
            fem_wing_derivative(w, load, 2.5, 3000.0, &r, FEM_NX, seeds, dr, err, sizeof err);
        t_sens = fmin(t_sens, (bench_now() - t0) / n_sens);
        /* One seed per station load component (d outputs / d loads). */
        t0 = bench_now();
        for (int i = 0; i < n_sens; ++i)
            fem_wing_derivative(w, load, 2.5, 3000.0, &r, FEM_N_DOF, lseeds, dr, err, sizeof err);
        t_lsens = fmin(t_lsens, (bench_now() - t0) / n_sens);
    }

    printf("structure benchmark (a320 box, %d elements, %d free DOFs, %d design variables, %d criteria)\n",
           FEM_N_ELEM, FEM_N_FREE, FEM_NX, FEM_NC);
    printf("  assembly + KLU factorisation (per design)            %9.1f us\n", 1e6 * t_fac);
    printf("  first derivative call after a design change (table + 1 seed) %9.1f us\n", 1e6 * t_table);
    printf("  load set: solve + all criteria                       %9.1f us\n", 1e6 * t_sol);
    printf("  sensitivities of all outputs, all %d design variables %9.1f us  (%.2f us per variable)\n", FEM_NX,
           1e6 * t_sens, 1e6 * t_sens / FEM_NX);
    printf("  sensitivities of all outputs, all %d station loads    %9.1f us\n", FEM_N_DOF, 1e6 * t_lsens);
    printf("  new load set with all design sensitivities           %9.3f ms  (goal < 5 ms)\n", 1e3 * (t_sol + t_sens));
    printf("  ratio sensitivities / solve %.1f, factorisation / solve %.2f\n", t_sens / t_sol, t_fac / t_sol);
    fem_wing_free(&w);
    return 0;
}
