/* test_sensitivity.c: direct-method directional derivatives of every result vs central differences.
 *
 * a320 box at a perturbed initial design (x * (1 + 0.2 r)), 2.5 g elliptic load perturbed by 10 % random
 * station loads, nz 2.5, fuel 3,000 kg. Random seeds in all inputs (x relative to x, loads to their scale,
 * nz, fuel), plus seeds in x only and loads only. Central differences with step h = 1e-5 along the seed:
 * truncation ~h^2 (1e-10) and round-off ~1e-15 / h (1e-10) both far below the 1e-6 relative tolerance,
 * measured per result group in the max norm (disp, criteria, KS, tip, mass).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fem_a320.h"
#include "test_util.h"

static fem_wing *w;
static double x0[FEM_NX], l0[FEM_N_DOF];
static const double nz0 = 2.5, f0 = 3000.0;

static void eval(const fem_seed *s, double h, fem_result *r)
{
    char err[256];
    double x[FEM_NX], l[FEM_N_DOF];
    for (int k = 0; k < FEM_NX; ++k) x[k] = x0[k] + h * s->dx[k];
    for (int k = 0; k < FEM_N_DOF; ++k) l[k] = l0[k] + h * s->dload[k];
    CHECK(fem_wing_set_design(w, x, err, sizeof err) == 0, err);
    CHECK(fem_wing_analyse(w, l, nz0 + h * s->dnz, f0 + h * s->dfuel, r, err, sizeof err) == 0, err);
}

static void group(const char *what, const double *an, const double *p, const double *m, int n, double h)
{
    double num = 0.0, den = 0.0;
    for (int i = 0; i < n; ++i) {
        const double fd = (p[i] - m[i]) / (2 * h);
        num = fmax(num, fabs(an[i] - fd));
        den = fmax(den, fabs(an[i]));
    }
    printf("%-36s max |analytic - FD| / max |analytic| = %.2e\n", what, den > 0.0 ? num / den : num);
    CHECK(den > 0.0, what);
    CHECK_ABS(num / den, 0.0, 1e-6, what);
}

int main(void)
{
    char err[256];
    fem_wing_def def;
    fem_a320_def(&def);
    w = fem_wing_create(&def, err, sizeof err);
    CHECK(w != NULL, err);
    if (!w) return test_summary();
    CHECK(fem_a320_initial_design(x0, err, sizeof err) == 0, err);
    unsigned long long rs = 987654321ULL;
    for (int k = 0; k < FEM_NX; ++k) {
        double lo, hi;
        fem_x_bounds(k, &lo, &hi);
        x0[k] = fmin(hi * 0.99, fmax(lo * 1.01, x0[k] * (1.0 + 0.2 * test_rand(&rs))));
    }
    pf_aircraft ac;
    pf_a320(&ac);
    fem_a320_elliptic_load(&ac.wing, nz0, FEM_A320_MTOW, l0);
    for (int k = 6; k < FEM_N_DOF; ++k) l0[k] += 0.1 * 2e4 * test_rand(&rs);

    static fem_seed seeds[3];
    memset(seeds, 0, sizeof seeds);
    for (int c = 0; c < 3; ++c) {
        if (c != 2)
            for (int k = 0; k < FEM_NX; ++k) seeds[c].dx[k] = x0[k] * test_rand(&rs);
        if (c != 1)
            for (int k = 0; k < FEM_N_DOF; ++k) seeds[c].dload[k] = 2e4 * test_rand(&rs);
        if (c == 0) {
            seeds[c].dnz = test_rand(&rs);
            seeds[c].dfuel = 1000.0 * test_rand(&rs);
        }
    }
    fem_result r;
    static fem_result dr[3];
    CHECK(fem_wing_set_design(w, x0, err, sizeof err) == 0, err);
    CHECK(fem_wing_analyse(w, l0, nz0, f0, &r, err, sizeof err) == 0, err);
    CHECK(fem_wing_derivative(w, l0, nz0, f0, &r, 3, seeds, dr, err, sizeof err) == 0, err);
    const double h = 1e-5;
    for (int c = 0; c < 3; ++c) {
        fem_result rp, rm;
        eval(&seeds[c], h, &rp);
        eval(&seeds[c], -h, &rm);
        char what[96];
        snprintf(what, sizeof what, "seed %d: displacements", c);
        group(what, dr[c].u, rp.u, rm.u, FEM_N_DOF, h);
        snprintf(what, sizeof what, "seed %d: von Mises criteria", c);
        group(what, dr[c].crit, rp.crit, rm.crit, FEM_NC_VM, h);
        snprintf(what, sizeof what, "seed %d: panel buckling criteria", c);
        group(what, dr[c].crit + FEM_NC_VM, rp.crit + FEM_NC_VM, rm.crit + FEM_NC_VM, FEM_NC_PANEL, h);
        snprintf(what, sizeof what, "seed %d: stringer buckling criteria", c);
        group(what, dr[c].crit + FEM_NC_VM + FEM_NC_PANEL, rp.crit + FEM_NC_VM + FEM_NC_PANEL,
              rm.crit + FEM_NC_VM + FEM_NC_PANEL, FEM_NC_STR, h);
        snprintf(what, sizeof what, "seed %d: KS aggregates", c);
        group(what, dr[c].ks, rp.ks, rm.ks, 3, h);
        snprintf(what, sizeof what, "seed %d: tip deflection", c);
        group(what, &dr[c].tip_defl, &rp.tip_defl, &rm.tip_defl, 1, h);
        snprintf(what, sizeof what, "seed %d: tip twist", c);
        group(what, &dr[c].tip_twist, &rp.tip_twist, &rm.tip_twist, 1, h);
        if (c != 2) {
            snprintf(what, sizeof what, "seed %d: mass", c);
            group(what, &dr[c].mass, &rp.mass, &rm.mass, 1, h);
        } else
            CHECK_ABS(dr[c].mass, 0.0, 0.0, "mass does not depend on loads");
    }
    fem_wing_free(&w);
    return test_summary();
}
