/* test_opt_aggregate.c: the KS aggregates and the rotation validity row of opt_aggregate against closed forms
 * and central differences on random seeds (no FMU).
 *
 *   ks        KS of n equal values v is v + ln(n)/rho exactly (1e-14: one log and one division); on random
 *             vectors max <= KS <= max + ln(n)/rho (the conservative bound, exact inequalities); the weights
 *             sum to 1 (1e-14) and equal central differences of KS (h 1e-6: truncation ~ rho^2 h^2 / 6 ~ 1e-9,
 *             rounding ~ 1e-16 / h ~ 1e-10; tolerance 1e-7).
 *   modes     row counts of patches / patch-ks / type-ks over 3 load cases (1,140 / 380 / 9); patches rows equal
 *             the criteria bit for bit; with g = g0 + D x linear in 4 columns, every row's opt_agg_jac equals
 *             central differences of opt_agg_eval (h 1e-6, tolerance 1e-7 as above), the case-restricted
 *             derivatives sum to the whole row's (1e-14).
 *   rotation  all rotations 0: the row is -1 + ln(120)/rho exactly (1e-14); one rotation at +-theta_max, the
 *             rest 0: the row lies in [0, ln(121... )/rho] (between the max 0 and the bound); drot against
 *             central differences on random rotations (tolerance 1e-7 / theta_max as above).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "opt_aggregate.h"
#include "test_util.h"

static void test_ks(void)
{
    const double rho = OPT_KS_RHO;
    double v[50], w[50];
    for (int k = 0; k < 50; ++k) v[k] = -0.3;
    CHECK_ABS(opt_ks(v, 50, rho, w), -0.3 + log(50.0) / rho, 1e-14, "KS of 50 equal values");
    unsigned long long seed = 11;
    for (int trial = 0; trial < 20; ++trial) {
        const int n = 2 + trial;
        double vm = -INFINITY, sw = 0;
        for (int k = 0; k < n; ++k) v[k] = 0.1 * test_rand(&seed), vm = fmax(vm, v[k]);
        const double ks = opt_ks(v, n, rho, w);
        CHECK(ks >= vm && ks <= vm + log((double)n) / rho, "max <= KS <= max + ln(n)/rho");
        for (int k = 0; k < n; ++k) sw += w[k];
        CHECK_ABS(sw, 1.0, 1e-14, "KS weights sum to 1");
        const double h = 1e-6;
        for (int k = 0; k < n; ++k) {
            const double s = v[k];
            v[k] = s + h;
            const double fp = opt_ks(v, n, rho, NULL);
            v[k] = s - h;
            const double fm = opt_ks(v, n, rho, NULL);
            v[k] = s;
            CHECK_ABS(w[k], (fp - fm) / (2 * h), 1e-7, "KS weight = central difference");
        }
    }
}

enum { NLC = 3, NCOL = 4, STRIDE = 383 };

static void criteria(const double *g0, const double *d, const double *x, double *g)
{
    for (int i = 0; i < NLC * STRIDE; ++i) {
        g[i] = g0[i];
        for (int c = 0; c < NCOL; ++c) g[i] += d[(size_t)(i / STRIDE) * STRIDE * NCOL + (size_t)(i % STRIDE) + STRIDE * (size_t)c] * x[c];
    }
}

static void test_modes(void)
{
    static double g0[NLC * STRIDE], d[NLC * STRIDE * NCOL], g[NLC * STRIDE], rows[NLC * OPT_NC], rp[NLC * OPT_NC],
        rm[NLC * OPT_NC];
    unsigned long long seed = 7;
    /* criteria spread like an optimum's: many near 0 (active), some well below */
    for (int i = 0; i < NLC * STRIDE; ++i) g0[i] = -0.05 * (1 + test_rand(&seed));
    for (size_t i = 0; i < sizeof d / sizeof *d; ++i) d[i] = 0.05 * test_rand(&seed);
    const int want[OPT_CON_N] = {NLC * OPT_NC, OPT_NC, 3 * NLC};
    for (int mode = 0; mode < OPT_CON_N; ++mode) {
        opt_agg a;
        CHECK(opt_agg_init(&a, (opt_con_mode)mode, NLC, OPT_KS_RHO) == 0, "opt_agg_init");
        CHECK(a.n_rows == want[mode], "row count of the mode");
        double x[NCOL] = {0.3, -0.2, 0.1, 0.4};
        criteria(g0, d, x, g);
        opt_agg_eval(&a, g, STRIDE, rows);
        if (mode == OPT_CON_PATCHES) {
            int same = 1;
            for (int r = 0; r < a.n_rows; ++r) same = same && rows[r] == g[(r / OPT_NC) * STRIDE + r % OPT_NC];
            CHECK(same, "patches rows are the criteria themselves");
        }
        double jac[NCOL], part[NCOL], sum[NCOL];
        int worst_ok = 1, sum_ok = 1;
        double worst = 0;
        for (int r = 0; r < a.n_rows; ++r) {
            opt_agg_eval(&a, g, STRIDE, rows); /* weights of x */
            opt_agg_jac(&a, r, -1, d, (size_t)STRIDE * NCOL, STRIDE, NCOL, jac);
            memset(sum, 0, sizeof sum);
            for (int k = 0; k < NLC; ++k) {
                opt_agg_jac(&a, r, k, d, (size_t)STRIDE * NCOL, STRIDE, NCOL, part);
                for (int c = 0; c < NCOL; ++c) sum[c] += part[c];
            }
            for (int c = 0; c < NCOL; ++c) {
                sum_ok = sum_ok && fabs(sum[c] - jac[c]) <= 1e-14;
                const double h = 1e-6, s = x[c];
                x[c] = s + h;
                criteria(g0, d, x, g);
                opt_agg_eval(&a, g, STRIDE, rp);
                x[c] = s - h;
                criteria(g0, d, x, g);
                opt_agg_eval(&a, g, STRIDE, rm);
                x[c] = s;
                criteria(g0, d, x, g);
                const double e = fabs(jac[c] - (rp[r] - rm[r]) / (2 * h));
                worst = fmax(worst, e);
                worst_ok = worst_ok && e <= 1e-7;
            }
        }
        printf("%s: %d rows, largest |jac - central difference| %.3g\n", opt_con_mode_name((opt_con_mode)mode),
               a.n_rows, worst);
        CHECK(worst_ok, "every row's derivative = central differences (1e-7)");
        CHECK(sum_ok, "the case-restricted derivatives sum to the row's");
        opt_agg_free(&a);
    }
    opt_con_mode m;
    CHECK(opt_con_mode_parse("patch-ks", &m) == 0 && m == OPT_CON_PATCH_KS && opt_con_mode_parse("ks", &m) == -1,
          "mode names parse; an unknown one is refused");
}

static void test_rotation(void)
{
    const double tmax = 12.0 * M_PI / 180, rho = OPT_KS_RHO;
    double rot[60] = {0}, dr[60];
    CHECK_ABS(opt_rotation_row(rot, 60, tmax, rho, dr), -1.0 + log(120.0) / rho, 1e-14, "all rotations 0");
    rot[37] = -tmax;
    const double r1 = opt_rotation_row(rot, 60, tmax, rho, dr);
    CHECK(r1 >= 0 && r1 <= log(120.0) / rho, "one rotation at the limit: 0 <= row <= ln(120)/rho");
    unsigned long long seed = 5;
    double worst = 0;
    for (int q = 0; q < 60; ++q) rot[q] = 0.8 * tmax * test_rand(&seed);
    opt_rotation_row(rot, 60, tmax, rho, dr);
    for (int q = 0; q < 60; ++q) {
        const double h = 1e-6 * tmax, s = rot[q];
        rot[q] = s + h;
        const double fp = opt_rotation_row(rot, 60, tmax, rho, NULL);
        rot[q] = s - h;
        const double fm = opt_rotation_row(rot, 60, tmax, rho, NULL);
        rot[q] = s;
        worst = fmax(worst, fabs(dr[q] - (fp - fm) / (2 * h)) * tmax);
    }
    printf("rotation row: largest |d/drot - central difference| x theta_max %.3g\n", worst);
    CHECK(worst <= 1e-7, "rotation row derivative = central differences");
}

int main(void)
{
    test_ks();
    test_modes();
    test_rotation();
    return test_summary();
}
