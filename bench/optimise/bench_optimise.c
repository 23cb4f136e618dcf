/* bench_optimise.c: `aerocosim optimise` timed: setup, time per iteration and to convergence (wall and CPU).
 *
 * Usage: bench_optimise [objective (owe)] [max iterations (300)] [load cases ("all" or "LC02,...")]
 *                       [mission steps (fuel, range, fuel+profile, profile; the command's default 100; "-" for it)]
 *                       [constraints (patches|patch-ks|type-ks; the command's default)]
 * Runs the command into a scratch folder and reads its history.csv: prints iterations, OWE and (fuel) trip
 * fuel before and after, wall time per iteration and to the end, and the process CPU time (the machine is
 * shared: CPU time is the comparable number). Goals (issue 11): OWE under 2 minutes, each mission objective
 * under 10 minutes. For profile the load cases are not used (`bench_optimise profile 4 all 16`); fuel+profile
 * and profile report the last iterate's trip fuel (the command's result is the best feasible one, in its
 * summary).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_clock.h"
#include "opt_commands.h"

static double cpu_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char **argv)
{
    const char *obj = argc > 1 ? argv[1] : "owe", *iters = argc > 2 ? argv[2] : "300",
               *lcs = argc > 3 ? argv[3] : "all", *msteps = argc > 4 && strcmp(argv[4], "-") ? argv[4] : NULL,
               *cons = argc > 5 ? argv[5] : NULL;
    char out[512];
    snprintf(out, sizeof out, "bench_optimise_%s", obj);
    const char *av[16] = {"optimise", BENCH_CASE, "--objective", obj, "--fmu-dir", BENCH_FMU_DIR, "--out", out,
                          "--max-iter", iters};
    int n = 10;
    if (strcmp(lcs, "all")) {
        av[n++] = "--load-cases";
        av[n++] = lcs;
    }
    if (msteps) {
        av[n++] = "--mission-steps";
        av[n++] = msteps;
    }
    if (cons) {
        av[n++] = "--constraints";
        av[n++] = cons;
    }
    av[n] = NULL;
    const double w0 = bench_now(), c0 = cpu_now();
    const int rc = opt_cmd_optimise(n, (char **)av);
    const double wall = bench_now() - w0, cpu = cpu_now() - c0;
    if (rc != 0) {
        printf("bench_optimise %s: the command failed (exit %d) after %.1f s\n", obj, rc, wall);
        return rc == 1 ? 0 : rc; /* an unavailable objective is a result, not a benchmark failure */
    }
    char path[600], line[512];
    snprintf(path, sizeof path, "%s/history.csv", out);
    FILE *f = fopen(path, "r");
    int rows = -1;
    double t_first = 0, t_last = 0, owe_first = 0, owe_last = 0, trip_first = 0, trip_last = 0;
    while (f && fgets(line, sizeof line, f)) {
        if (rows++ < 0) continue;
        /* iteration,restoration,objective,infeasibility,ipopt_inf_pr,optimality,mu,owe_kg,trip_fuel_kg,time_s */
        char *fld[10] = {0};
        char *p = line;
        for (int k = 0; k < 10 && p; ++k) {
            fld[k] = p;
            p = strchr(p, ',');
            if (p) *p++ = '\0';
        }
        if (!fld[9]) continue;
        const double t = atof(fld[9]), owe = atof(fld[7]), trip = *fld[8] ? atof(fld[8]) : 0.0;
        if (rows == 1) t_first = t, owe_first = owe, trip_first = trip;
        t_last = t, owe_last = owe, trip_last = trip;
    }
    if (f) fclose(f);
    const int it = rows - 1;
    printf("bench_optimise %s (load cases %s, constraints %s): %d iterations, wall %.1f s (%.2f s per iteration after a %.1f s "
           "start), CPU %.1f s (%.2f s per iteration); OWE %.2f -> %.2f kg; trip fuel %.2f -> %.2f kg (0: not "
           "flown); goal: owe 120 s, mission objectives 600 s\n",
           obj, lcs, cons ? cons : "default", it, wall, it > 0 ? (t_last - t_first) / it : 0.0, t_first, cpu, it > 0 ? cpu / (it + 1) : cpu,
           owe_first, owe_last, trip_first, trip_last);
    return 0;
}
