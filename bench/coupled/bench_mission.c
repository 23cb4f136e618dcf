/* bench_mission.c: time of the fully coupled a320 reference mission (Euler, Heun, Simpson at 25/50/100 steps),
 * the trimmed aeroelastic analyses it needs, their FSI and trim iterations, and the time per analysis.
 * Usage: bench_coupled_mission [case dir] [fmu dir]   (defaults: the source tree's cases/a320, the build's FMUs)
 * Prints times and ratios only; no assertions (tests/coupled/test_mission_*.c check the numbers).
 */
#include "bench_clock.h"
#include "bench_system.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "mst_mission.h"
#include "mst_mission_coupled.h"
#include "mst_mission_program.h"

int main(int argc, char **argv)
{
    const char *case_dir = argc > 1 ? argv[1] : BENCH_CASE, *fmu_dir = argc > 2 ? argv[2] : BENCH_FMU_DIR;
    char err[8192];
    mst_case *c;
    mst_mission_program prog;
    mst_system *s;
    double t0 = bench_now();
    if (bench_open(case_dir, fmu_dir, &c, &prog, &s))
        return 1;
    printf("coupled mission benchmark: case %s\n", case_dir);
    printf("  system open (4 FMUs unzipped, loaded, initialised): %.3f s\n", bench_now() - t0);
    printf("  %-7s %6s %8s %10s %9s %9s %10s %10s %12s %10s\n", "scheme", "steps", "time[s]", "trip[kg]", "analyses",
           "an./step", "trim it.", "FSI it.", "ms/analysis", "FSI/trim");
    static const struct {
        mst_mission_scheme sc;
        int n;
    } runs[] = {{MST_MISSION_EULER, 25}, {MST_MISSION_EULER, 50}, {MST_MISSION_EULER, 100},
                {MST_MISSION_HEUN, 25},  {MST_MISSION_HEUN, 50},  {MST_MISSION_HEUN, 100},
                {MST_MISSION_SIMPSON, 25}, {MST_MISSION_SIMPSON, 50}, {MST_MISSION_SIMPSON, 100}};
    double t_est = 0.0, t_euler100 = NAN, t_heun100 = NAN, t_simpson100 = NAN;
    for (size_t k = 0; k < sizeof runs / sizeof runs[0]; ++k) {
        mst_mission_coupled mc;
        mst_mission_result res;
        double ta = bench_now();
        if (mst_mission_coupled_prepare(s, &prog, &mc, err, sizeof err) != 0) {
            fprintf(stderr, "%s\n", err);
            break;
        }
        mst_mission_settings set;
        mst_mission_settings_default(&set);
        set.scheme = runs[k].sc;
        set.n_steps = runs[k].n;
        set.t_est = t_est; /* the first run estimates it (one built-in-polar flight), the rest reuse it */
        if (mst_mission_run(mc.mission, &set, mst_mission_coupled_aero, &mc, &res, err, sizeof err) != 0) {
            fprintf(stderr, "%s\n", err);
            break;
        }
        double dt = bench_now() - ta;
        t_est = res.t_est;
        printf("  %-7s %6d %8.3f %10.3f %9ld %9.2f %10ld %10ld %12.2f %10.2f\n",
               runs[k].sc == MST_MISSION_HEUN ? "heun" : runs[k].sc == MST_MISSION_SIMPSON ? "simpson" : "euler", res.n_steps, dt, res.trip_fuel, res.n_aero_evals,
               (double)res.n_aero_evals / res.n_steps, res.trim_iterations, res.fsi_iterations,
               1e3 * dt / (double)res.n_aero_evals, (double)res.fsi_iterations / (double)res.trim_iterations);
        if (runs[k].n == 100)
            *(runs[k].sc == MST_MISSION_HEUN ? &t_heun100 : runs[k].sc == MST_MISSION_SIMPSON ? &t_simpson100 : &t_euler100) = dt;
        mst_mission_result_free(&res);
    }
    printf("  ratio to euler at 100 steps: heun %.2f, simpson %.2f (analyses per step, the loop's included)\n",
           t_heun100 / t_euler100, t_simpson100 / t_euler100);
    printf("  goal 'well under one second' per coupled mission: euler 100 steps takes %.1f x that second\n",
           t_euler100);
    mst_system_close(&s);
    mst_case_free(&c);
    return 0;
}
