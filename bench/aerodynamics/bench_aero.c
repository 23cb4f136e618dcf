/* bench_aero.c: cost of the A320 lattice: factorisation, a new flight state, all directional derivatives.
 *
 * Prints the panel count; the time to assemble and LU-factorise the influence matrices (once per Mach
 * number); the time of the on-demand Mach-derivative (complex-step) assembly; the time per evaluation
 * with new alpha, delta_e, q and station motions at the same Mach (back-substitution, induced velocities,
 * forces, drag, loads); the time per tangent and for the 125 tangents of all inputs (the full Jacobian
 * column by column); and their ratios to one evaluation. Goal: a new flight state well under 1 ms at
 * about 500 panels. Optional argument: repetitions (default 200). The machine may be shared, so every
 * time is process CPU time (the lattice runs on one thread) and the per-state and Jacobian times are the
 * fastest of several batches.
 * The assembly is compared first: the direct pairwise horseshoe assembly (the old path) against the column
 * assembly (vectorised, trailing legs per node; the default), each with its LU, and the LU alone, in
 * the fastest of 5 (the assembly alone is the difference of two minima, so it is the noisier number), and
 * likewise the Mach-derivative assembly (complex step of the direct kernel against the column kernel
 * differentiated by hand; the fastest of 2).
 */
#include "bench_clock.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "vlm_model.h"

extern void dgetrf_(const int *m, const int *n, double *a, const int *lda, int *ipiv, int *info);

/* Fastest CPU time of 5 builds of the system at Mach 0.78 with the given assembly (LU included). */
static double time_build(const vlm_geom *g, int assembly)
{
    double best = 1e30;
    for (int r = 0; r < 5; ++r) {
        vlm_system s;
        char err[256];
        const double t0 = bench_cpu_now();
        if (vlm_system_build_with(&s, g, 0.78, 1, assembly, err, sizeof err)) {
            printf("%s\n", err);
            return -1.0;
        }
        const double t = bench_cpu_now() - t0;
        if (t < best) best = t;
        vlm_system_free(&s);
    }
    return best;
}

/* Fastest CPU time of 2 Mach-derivative assemblies (dA/dbeta, dB/dbeta) with the given method. */
static double time_dmach(const vlm_geom *g, int assembly)
{
    double best = 1e30;
    for (int r = 0; r < 2; ++r) {
        vlm_system s;
        char err[256];
        if (vlm_system_build_with(&s, g, 0.78, 1, assembly, err, sizeof err)) return -1.0;
        const double t0 = bench_cpu_now();
        const int rc = vlm_system_mach_derivatives(&s, g);
        const double t = bench_cpu_now() - t0;
        vlm_system_free(&s);
        if (rc) return -1.0;
        if (t < best) best = t;
    }
    return best;
}

/* Fastest CPU time of 5 LU factorisations (dgetrf, the linked LAPACK) of the n x n influence matrix. */
static double time_lu(const vlm_geom *g)
{
    vlm_system s;
    char err[256];
    if (vlm_system_build_with(&s, g, 0.78, 1, VLM_ASSEMBLY_COLUMNS, err, sizeof err)) return -1.0;
    const int n = s.n;
    double *a = malloc((size_t)n * (size_t)n * sizeof(double));
    int *ip = malloc((size_t)n * sizeof(int));
    double best = 1e30;
    for (int r = 0; a && ip && r < 5; ++r) {
        memcpy(a, s.lu, (size_t)n * (size_t)n * sizeof(double)); /* an LU factor is as good a test matrix */
        int info = 0;
        const double t0 = bench_cpu_now();
        dgetrf_(&n, &n, a, &n, ip, &info);
        const double t = bench_cpu_now() - t0;
        if (t < best) best = t;
    }
    free(a);
    free(ip);
    vlm_system_free(&s);
    return best;
}


int main(int argc, char **argv)
{
    const int reps = argc > 1 ? atoi(argv[1]) : 200;
    vlm_model m;
    char err[256];
    if (vlm_model_init_a320(&m, err, sizeof err)) {
        printf("%s\n", err);
        return 1;
    }
    vlm_in in;
    memset(&in, 0, sizeof in);
    in.mach = 0.78;
    in.alt = 10668.0;
    in.alpha = 0.025;
    vlm_out out;
    const double t_direct = time_build(&m.g, VLM_ASSEMBLY_DIRECT), t_columns = time_build(&m.g, VLM_ASSEMBLY_COLUMNS);
    const double t_lu = time_lu(&m.g);
    const double t_dm_direct = time_dmach(&m.g, VLM_ASSEMBLY_DIRECT), t_dm_columns = time_dmach(&m.g, VLM_ASSEMBLY_COLUMNS);
    /* new Mach numbers, each with its Mach derivatives: the first in fresh memory, the others in the memory
     * of the one before (vlm_system_rebuild) */
    const int nf = 6;
    double t_fact0 = 0.0, t_dmach0 = 0.0, t_fact = 0.0, t_dmach = 0.0, t0;
    for (int k = 0; k < nf; ++k) {
        in.mach = 0.78 + 1e-3 * k;
        t0 = bench_cpu_now();
        if (vlm_model_eval(&m, &in, &out, err, sizeof err)) {
            printf("%s\n", err);
            return 1;
        }
        const double t1 = bench_cpu_now();
        vlm_system_mach_derivatives(&m.sys, &m.g);
        const double t2 = bench_cpu_now();
        *(k ? &t_fact : &t_fact0) += t1 - t0;
        *(k ? &t_dmach : &t_dmach0) += t2 - t1;
    }
    t_fact /= nf - 1;
    t_dmach /= nf - 1;

    /* the machine is shared: report the fastest of 10 batches (mean within a batch) */
    unsigned long long s = 12345;
    double t_eval = 1e30;
    for (int b = 0; b < 10; ++b) {
        t0 = bench_cpu_now();
        const int nb = reps / 10 > 1 ? reps / 10 : 1;
        for (int r = 0; r < nb; ++r) {
            s = s * 6364136223846793005ULL + 1442695040888963407ULL;
            const double u = (double)(s >> 11) / 9007199254740992.0;
            in.alpha = 0.02 + 0.02 * u;
            in.delta_e = -0.02 * u;
            in.q = 0.01 * u;
            for (int i = 0; i < PF_N_ST; ++i) in.disp[i][4] = 1e-3 * u * i;
            vlm_model_eval(&m, &in, &out, err, sizeof err);
        }
        const double t = (bench_cpu_now() - t0) / nb;
        if (t < t_eval) t_eval = t;
    }

    const int nin = (int)(sizeof(vlm_in) / sizeof(double));
    vlm_in d;
    vlm_out dout;
    double t_jac = 1e30;
    for (int b = 0; b < 5; ++b) {
        t0 = bench_cpu_now();
        for (int j = 0; j < nin; ++j) {
            memset(&d, 0, sizeof d);
            ((double *)&d)[j] = 1.0;
            vlm_model_tangent(&m, &d, &dout);
        }
        const double t = bench_cpu_now() - t0;
        if (t < t_jac) t_jac = t;
    }
    /* the 60 station-rotation tangents: one direction at a time, and as the kept block (a new evaluation
     * before each block, which drops the one before): the first block at a factorisation solved (b = 0
     * after the Mach numbers above), the later ones from the kept bases (vlm_model.h) */
    double t_rot1 = 1e30, t_rotb = 1e30, t_rots = 0.0;
    for (int b = 0; b < 5; ++b) {
        t0 = bench_cpu_now();
        for (int i = 0; i < PF_N_ST; ++i)
            for (int c = 0; c < 3; ++c) {
                memset(&d, 0, sizeof d);
                d.disp[i][3 + c] = 1.0;
                vlm_model_tangent(&m, &d, &dout);
            }
        t_rot1 = fmin(t_rot1, bench_cpu_now() - t0);
        vlm_model_eval(&m, &in, &out, err, sizeof err);
        t0 = bench_cpu_now();
        for (int k = 0; k < 3 * PF_N_ST; ++k) vlm_model_rotation_tangent(&m, k / 3, k % 3, &dout);
        if (b == 0)
            t_rots = bench_cpu_now() - t0;
        else
            t_rotb = fmin(t_rotb, bench_cpu_now() - t0);
    }
    printf("panels %d (wing %d x %d, HTP %d x %d), strips %d\n", m.g.n_panel,
           m.mesh.ns_in + m.mesh.ns_mid + m.mesh.ns_out, m.mesh.nc_wing, m.mesh.ns_htp, m.mesh.nc_htp, m.g.n_strip);
    printf("CPU time, assembly + LU, direct (old):   %9.3f ms  (assembly %.3f ms)\n", 1e3 * t_direct,
           1e3 * (t_direct - t_lu));
    printf("CPU time, assembly + LU, columns (new):  %9.3f ms  (assembly %.3f ms)\n", 1e3 * t_columns,
           1e3 * (t_columns - t_lu));
    printf("CPU time, LU alone (dgetrf):             %9.3f ms\n", 1e3 * t_lu);
    printf("ratio old / new: assembly + LU %.2f, assembly alone %.2f\n", t_direct / t_columns,
           (t_direct - t_lu) / (t_columns - t_lu));
    printf("CPU time, Mach derivatives, complex step of the direct assembly (old): %9.3f ms\n", 1e3 * t_dm_direct);
    printf("CPU time, Mach derivatives, columns by hand (new):                    %9.3f ms  (ratio %.1f)\n",
           1e3 * t_dm_columns, t_dm_direct / t_dm_columns);
    printf("assembly + LU factorisation (new Mach):  %9.3f ms  (as the model does it; %.3f ms the first, in fresh "
           "memory)\n", 1e3 * t_fact, 1e3 * t_fact0);
    printf("Mach-derivative assembly (on demand):    %9.3f ms  (%.1f x factorisation; %.3f ms the first)\n",
           1e3 * t_dmach, t_dmach / t_fact, 1e3 * t_dmach0);
    printf("new flight state (same Mach):            %9.3f ms  (factorisation / state = %.0f)\n", 1e3 * t_eval,
           t_fact / t_eval);
    printf("one directional derivative:              %9.3f ms  (%.2f x a state)\n", 1e3 * t_jac / nin,
           t_jac / nin / t_eval);
    printf("all %d directional derivatives:         %9.3f ms  (%.1f x a state)\n", nin, 1e3 * t_jac,
           t_jac / t_eval);
    printf("the %d station-rotation tangents: one at a time %.3f ms, as one block %.3f ms (the first at a Mach "
           "number: solved), %.3f ms (then from the kept bases; ratio to one at a time %.1f)\n",
           3 * PF_N_ST, 1e3 * t_rot1, 1e3 * t_rots, 1e3 * t_rotb, t_rot1 / t_rotb);
    vlm_model_free(&m);
    return 0;
}
