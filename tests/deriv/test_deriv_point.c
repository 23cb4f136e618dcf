/* test_deriv_point.c: the point's total derivatives (mst_deriv_point.h, mst_deriv_jac.h) against central
 * differences of the whole converged trimmed aeroelastic analysis (deriv.point).
 *
 * At a cruise point (thrust from the trim) and a climb point (thrust given), with tight tolerances (FSI
 * 1e-13 m/rad, trim 1e-13 relative), along random directions:
 *  - in the design x (the initial design moved off its bounds, deriv_test.h; every one of Structure's
 *    variables scaled by its own value, so all move), drag, lift,
 *    alpha, delta_e, thrust_required from the direct method equal central differences (step 1e-4 of the
 *    relative direction) to 1e-5 relative: truncation O(h^2) ~ 1e-8, the analysis' tolerance over the step
 *    ~ 1e-9;
 *  - in the point inputs (Mach, altitude, gamma, accel, nz, payload, fuel and, at the climb point, thrust)
 *    the same, one combined direction;
 *  - mst_deriv_point_adjoint with random weights equals the direct method's combination to 1e-10 (the
 *    same linear algebra, two routes) and the differences to 1e-5;
 *  - the trim residuals' total derivatives are zero (the point stays trimmed): below 1e-8 of the
 *    residuals' own scale m g along each direction.
 * Usage: test_deriv_point <case dir> <fmu dir> [quick]   (quick: cruise point, design direction only)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "deriv_test.h"
#include "mst_deriv_point.h"

static const char *const out_name[MST_DPT_N_OUT] = {"drag", "lift", "alpha", "delta_e", "thrust_required"};

/* outputs y[0..4] of the trimmed point at (in, x) */
static int point_y(mst_system *s, const mst_point_in *in, const mst_point_settings *set, const double *x, size_t nx,
                   double y[MST_DPT_N_OUT])
{
    char err[4096];
    mst_point_out o;
    if (mst_deriv_set_design(s, x, nx, err, sizeof err) || mst_point_trim(s, in, set, &o, err, sizeof err)) {
        printf("analysis failed: %s\n", err);
        return -1;
    }
    y[0] = o.drag;
    y[1] = o.lift;
    y[2] = o.alpha;
    y[3] = o.delta_e;
    y[4] = o.thrust_required;
    return 0;
}

static void in_step(const mst_point_in *a, const double *d, double h, mst_point_in *b)
{
    *b = *a;
    b->mach += h * d[MST_DPT_MACH];
    b->altitude += h * d[MST_DPT_ALTITUDE];
    b->gamma += h * d[MST_DPT_GAMMA];
    b->accel += h * d[MST_DPT_ACCEL];
    b->nz += h * d[MST_DPT_NZ];
    b->payload += h * d[MST_DPT_PAYLOAD];
    b->fuel += h * d[MST_DPT_FUEL];
    b->thrust += h * d[MST_DPT_THRUST];
}

static void check_point(mst_system *s, const char *label, const mst_point_in *in0, int with_inputs,
                        unsigned long long *seed)
{
    char err[4096], what[256];
    mst_point_settings set;
    deriv_tight_settings(&set);
    const size_t nx = mst_deriv_n_design(s);
    double *x0 = malloc(nx * sizeof *x0), *xs = malloc(nx * sizeof *xs), *dx = malloc(nx * sizeof *dx);
    mst_deriv_get_design(s, x0, nx, err, sizeof err);
    deriv_interior_design(s, x0, nx);
    deriv_random_direction(x0, dx, nx, seed);
    double y0[MST_DPT_N_OUT];
    CHECK(point_y(s, in0, &set, x0, nx, y0) == 0, "base point converges");
    mst_deriv_jac j;
    int rc = mst_deriv_jac_form(s, in0, nx, 0, with_inputs, &j, err, sizeof err);
    CHECK(rc == 0, err);
    if (rc) goto done;
    double *dydz = malloc(j.n_y * j.n_z * sizeof *dydz);
    CHECK(mst_deriv_jac_direct(&j, dydz) == 0, "direct solve");
    printf("%s: %d aero, %d structure, %d trim directional derivatives, %d factorisations, %d solves\n", label,
           j.counts.aero_dirders, j.counts.struct_dirders, j.counts.trim_dirders, j.counts.factorisations,
           j.counts.solves);
    /* adjoint with random weights, at the same point (the units untouched since the direct one) */
    double w[MST_DPT_N_OUT], *ax = malloc(nx * sizeof *ax), ain[MST_DPT_N_IN];
    for (int k = 0; k < MST_DPT_N_OUT; ++k) w[k] = test_rand(seed) / (k == 2 || k == 3 ? 1e-6 : y0[k]);
    rc = mst_deriv_point_adjoint(s, in0, &set, w, with_inputs ? ain : NULL, ax, nx, err, sizeof err);
    CHECK(rc == 0, err);
    /* design direction */
    const double h = 1e-4;
    double yp[MST_DPT_N_OUT], ym[MST_DPT_N_OUT], ad[MST_DPT_N_OUT], ad_w = 0, fd_w = 0, adj_w = 0;
    for (size_t k = 0; k < nx; ++k) xs[k] = x0[k] + h * dx[k];
    point_y(s, in0, &set, xs, nx, yp);
    for (size_t k = 0; k < nx; ++k) xs[k] = x0[k] - h * dx[k];
    point_y(s, in0, &set, xs, nx, ym);
    for (int i = 0; i < MST_DPT_N_OUT; ++i) {
        ad[i] = 0;
        for (size_t k = 0; k < nx; ++k) ad[i] += dydz[(MST_DPT_N_IN + k) * j.n_y + i] * dx[k];
        const double fd = (yp[i] - ym[i]) / (2 * h);
        printf("  d%s/dx.dx: direct %.10e  central %.10e\n", out_name[i], ad[i], fd);
        snprintf(what, sizeof what, "%s: d%s along a random design direction = central differences", label, out_name[i]);
        /* floor: 1e-6 of the output (alpha, delta_e: 1e-6 rad) when the derivative itself is near zero */
        CHECK_REL(ad[i], fd, 1e-5, 1e-6 * (i == 2 || i == 3 ? 1.0 : fabs(y0[i])), what);
        ad_w += w[i] * ad[i];
        fd_w += w[i] * fd;
    }
    for (size_t k = 0; k < nx; ++k) adj_w += ax[k] * dx[k];
    snprintf(what, sizeof what, "%s: adjoint = direct along the design direction", label);
    CHECK_REL(adj_w, ad_w, 1e-10, 1e-12, what);
    snprintf(what, sizeof what, "%s: adjoint = central differences along the design direction", label);
    CHECK_REL(adj_w, fd_w, 1e-5, 1e-9, what);
    double mg = j.y[MST_DJ_Y_LIFT];
    for (int r = MST_DJ_Y_RN; r <= MST_DJ_Y_RM; ++r) {
        double t = 0;
        for (size_t k = 0; k < nx; ++k) t += dydz[(MST_DPT_N_IN + k) * j.n_y + r] * dx[k];
        snprintf(what, sizeof what, "%s: d(trim residual %d)/dx = 0 at the trimmed point", label, r - MST_DJ_Y_RN);
        CHECK_ABS(t, 0.0, 1e-8 * mg * (r == MST_DJ_Y_RM ? 4.18 : 1.0), what);
    }
    if (with_inputs) {
        double d[MST_DPT_N_IN] = {0.01, 200.0, 0.01, 0.1, 0.05, 1000.0, 1000.0, in0->thrust_from_trim ? 0.0 : 5000.0};
        for (int k = 0; k < MST_DPT_N_IN; ++k) d[k] *= test_rand(seed);
        const double hi = 1e-3;
        mst_point_in ip, im;
        in_step(in0, d, hi, &ip);
        in_step(in0, d, -hi, &im);
        point_y(s, &ip, &set, x0, nx, yp);
        point_y(s, &im, &set, x0, nx, ym);
        ad_w = fd_w = adj_w = 0;
        for (int i = 0; i < MST_DPT_N_OUT; ++i) {
            ad[i] = 0;
            for (int k = 0; k < MST_DPT_N_IN; ++k) ad[i] += dydz[k * j.n_y + i] * d[k];
            const double fd = (yp[i] - ym[i]) / (2 * hi);
            printf("  d%s/din.d: direct %.10e  central %.10e\n", out_name[i], ad[i], fd);
            snprintf(what, sizeof what, "%s: d%s along a random point-input direction = central differences", label,
                     out_name[i]);
            CHECK_REL(ad[i], fd, 1e-5, 1e-6 * (i == 2 || i == 3 ? 1.0 : fabs(y0[i])), what);
            ad_w += w[i] * ad[i];
            fd_w += w[i] * fd;
        }
        for (int k = 0; k < MST_DPT_N_IN; ++k) adj_w += ain[k] * d[k];
        snprintf(what, sizeof what, "%s: adjoint = direct along the point-input direction", label);
        CHECK_REL(adj_w, ad_w, 1e-10, 1e-12, what);
        snprintf(what, sizeof what, "%s: adjoint = central differences along the point-input direction", label);
        CHECK_REL(adj_w, fd_w, 1e-5, 1e-9, what);
        if (in0->thrust_from_trim) CHECK(ain[MST_DPT_THRUST] == 0.0, "d_in[THRUST] is 0 with thrust from the trim");
    }
    /* leave the system at the base design */
    point_y(s, in0, &set, x0, nx, yp);
    free(dydz);
    free(ax);
    mst_deriv_jac_free(&j);
done:
    free(x0);
    free(xs);
    free(dx);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s <case dir> <fmu dir> [quick]\n", argv[0]);
        return 2;
    }
    const int quick = argc > 3 && strcmp(argv[3], "quick") == 0;
    mst_case *c;
    mst_system *s;
    if (deriv_open(argv[1], argv[2], &c, &s)) return test_summary();
    if (s) {
        unsigned long long seed = 0x9e3779b97f4a7c15ULL;
        const mst_point_in cruise = {.mach = 0.78, .altitude = 350 * 100 * 0.3048, .nz = 1.0, .payload = 20000,
                                     .fuel = 8000, .thrust_from_trim = 1};
        check_point(s, "cruise", &cruise, !quick, &seed);
        if (!quick) {
            /* a climb at a given thrust (Mission's climb segments): gamma 3 deg, accel from the excess */
            const mst_point_in climb = {.mach = 0.6, .altitude = 6000, .gamma = 0.05, .accel = 0.2,
                                        .nz = cos(0.05), .payload = 18000, .fuel = 12000, .thrust = 120000,
                                        .thrust_from_trim = 0};
            check_point(s, "climb", &climb, 1, &seed);
        }
    }
    mst_system_close(&s);
    mst_case_free(&c);
    return test_summary();
}
