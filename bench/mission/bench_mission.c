/* bench_mission.c: times of the standalone reference mission (built-in polar, one advance to the end)
 * and of 60 s communication steps with and without the step sensitivities (8 x 70 Jacobian). Prints
 * medians over repetitions and their ratios; no assertions. */
#include "bench_clock.h"
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "msn_flight.h"


static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* whole mission stepped at h; returns wall time and the number of steps */
static double stepped(msn_solver *s, const msn_mission *m, double h, int *n_steps)
{
    msn_fstate f;
    char err[512];
    msn_fstate_init(m, &f, err, sizeof err);
    double t0 = bench_now(), t = 0.0;
    int n = 0;
    while (!f.finished && n < 100000) {
        t += h;
        if (msn_flight_advance(s, m, &f, 0.0, t, err, sizeof err) != 0) {
            printf("error: %s\n", err);
            break;
        }
        ++n;
    }
    *n_steps = n;
    return bench_now() - t0;
}

int main(void)
{
    msn_mission m;
    msn_mission_default(&m);
    m.use_polar = 1;
    msn_solver *s = NULL;
    char err[512];
    if (msn_solver_create(&s, err, sizeof err) != 0) {
        printf("%s\n", err);
        return 1;
    }
    enum { REP = 21 };
    double tm[REP];
    msn_fstate f;
    long steps = 0, rhs = 0;
    for (int r = 0; r < REP; ++r) {
        msn_fstate_init(&m, &f, err, sizeof err);
        double t0 = bench_now();
        msn_flight_run(s, &m, &f, 0.0, err, sizeof err);
        tm[r] = bench_now() - t0;
        msn_solver_stats(s, &steps, &rhs);
    }
    qsort(tm, REP, sizeof tm[0], cmp);
    printf("standalone reference mission (built-in polar, one advance): median %.3f ms (min %.3f ms), "
           "%ld CVODES steps, %ld RHS evaluations\n", tm[REP / 2] * 1e3, tm[0] * 1e3, steps, rhs);
    printf("  trip fuel %.1f kg, block time %.1f min, range %.1f km\n", m.m_fuel0 - f.y[3], f.t / 60.0,
           f.y[0] * 1e-3);
    printf("  goal: well under 20 ms -> ratio to goal %.3f\n", tm[REP / 2] / 20e-3);

    double ts[5], tn[5];
    int ns = 0, nn = 0;
    for (int r = 0; r < 5; ++r) {
        msn_solver_enable_sens(s, 0);
        tn[r] = stepped(s, &m, 60.0, &nn);
        msn_solver_enable_sens(s, 1);
        ts[r] = stepped(s, &m, 60.0, &ns);
    }
    msn_solver_enable_sens(s, 0);
    qsort(ts, 5, sizeof ts[0], cmp);
    qsort(tn, 5, sizeof tn[0], cmp);
    double per_n = tn[2] / nn, per_s = ts[2] / ns;
    printf("60 s steps (%d steps): without sensitivities %.1f us/step (mission %.2f ms), with %.1f us/step "
           "(mission %.2f ms); ratio %.1f\n", nn, per_n * 1e6, tn[2] * 1e3, per_s * 1e6, ts[2] * 1e3, per_s / per_n);
    msn_solver_free(&s);
    return 0;
}
