/* bench_trim.c: cost of one Trim core evaluation, without and with the full analytic Jacobian.
 * Prints nanoseconds per call and the Jacobian/value cost ratio (no assertions: see tests/trim). */
#include "bench_clock.h"
#include <stdio.h>
#include <time.h>

#include "trim_core.h"


int main(void)
{
    trim_params p;
    trim_params_a320(&p);
    double in[TRIM_N_IN] = {7e5, 4e4, -1e5, 8e4, 0.04, 15000.0, 14000.0, 3000.0, 0.0, 0.0, 1.0};
    double out[TRIM_N_OUT], jac[TRIM_N_OUT][TRIM_N_IN], sink = 0.0;
    const int n = 2000000;
    double t0 = bench_now();
    for (int k = 0; k < n; ++k) {
        in[TRIM_IN_FUEL] = 14000.0 - 1e-3 * (k & 1023); /* defeat hoisting */
        trim_eval(&p, in, out, NULL, NULL, 0);
        sink += out[TRIM_OUT_RES_MOMENT];
    }
    const double t_val = (bench_now() - t0) / n;
    t0 = bench_now();
    for (int k = 0; k < n; ++k) {
        in[TRIM_IN_FUEL] = 14000.0 - 1e-3 * (k & 1023);
        trim_eval(&p, in, out, jac, NULL, 0);
        sink += jac[TRIM_OUT_RES_MOMENT][TRIM_IN_ALPHA];
    }
    const double t_jac = (bench_now() - t0) / n;
    t0 = bench_now();
    const int nc = 20000;
    for (int k = 0; k < nc; ++k) trim_params_a320(&p);
    const double t_par = (bench_now() - t0) / nc;
    printf("trim_eval values only:       %8.1f ns/call\n", 1e9 * t_val);
    printf("trim_eval values + Jacobian: %8.1f ns/call (ratio %.2f; %d x %d partials)\n", 1e9 * t_jac,
           t_jac / t_val, TRIM_N_OUT, TRIM_N_IN);
    printf("trim_params_a320 (tank centroids from the planform): %8.1f ns/call\n", 1e9 * t_par);
    printf("(checksum %.6g)\n", sink);
    return 0;
}
