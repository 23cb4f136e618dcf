/* test_sensitivity.c: direct-method directional derivatives of every result vs central differences.
 *
 * a320 box at a perturbed initial design (x * (1 + 0.2 r)), 2.5 g elliptic load perturbed by 10 % random
 * station loads, nz 2.5, fuel 3,000 kg. Random seeds in all inputs (x relative to x, loads to their scale,
 * nz, fuel), plus seeds in x only and loads only. Central differences with step h = 1e-5 along the seed:
 * truncation ~h^2 (1e-10) and round-off ~1e-15 / h (1e-10) both far below the 1e-6 relative tolerance,
 * measured per result group in the max norm (disp, criteria, KS, tip, mass).
 * fem_wing_derivative_split (the criteria of element e from the part of the seed they depend on) against the
 * same differences and the same tolerance, on the same seeds plus a seed confined to one level (the design
 * of element 7 and the loads at node 8): there the criteria of elements 8..18 must be exactly zero (the
 * cantilever moves them rigidly), and the split criteria of the other seeds must agree with
 * fem_wing_derivative's to 1e-10 of the largest (both exact; only the order of the sums differs).
 * fem_wing_derivative_motions equals fem_wing_derivative in u, mass and tip bit for bit, criteria 0. The level
 * seed's KS aggregates are not compared with differences: it moves few criteria, off the critical patches,
 * so their derivative is small and the differences' round-off (~1e-16 |KS| / h, measured 2e-6 of it at
 * h = 1e-5 and 2e-5 at 1e-6) exceeds the tolerance; the dense seeds check the split KS path.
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

    enum { N_SEED = 4, LEVEL = 7 };
    static fem_seed seeds[N_SEED];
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
    for (int j = 0; j < FEM_N_XE; ++j) {
        const int k = fem_x_index(LEVEL, j);
        seeds[3].dx[k] = x0[k] * test_rand(&rs);
    }
    for (int d = 0; d < 6; ++d) seeds[3].dload[6 * (LEVEL + 1) + d] = 2e4 * test_rand(&rs);
    fem_result r;
    static fem_result dr_full[N_SEED], dr_split[N_SEED], dr_mot[N_SEED];
    CHECK(fem_wing_set_design(w, x0, err, sizeof err) == 0, err);
    CHECK(fem_wing_analyse(w, l0, nz0, f0, &r, err, sizeof err) == 0, err);
    CHECK(fem_wing_derivative(w, l0, nz0, f0, &r, N_SEED, seeds, dr_full, err, sizeof err) == 0, err);
    CHECK(fem_wing_derivative_split(w, l0, nz0, f0, &r, N_SEED, seeds, dr_split, err, sizeof err) == 0, err);
    /* the motions-only derivative is the whole-seed one without the criteria: the same arithmetic for u,
     * mass and tip (bit for bit), criteria and KS left 0 */
    CHECK(fem_wing_derivative_motions(w, l0, nz0, f0, &r, N_SEED, seeds, dr_mot, err, sizeof err) == 0, err);
    int same = 1, crit0 = 1;
    for (int c = 0; c < N_SEED; ++c) {
        same &= memcmp(dr_mot[c].u, dr_full[c].u, sizeof dr_mot[c].u) == 0 && dr_mot[c].mass == dr_full[c].mass &&
                dr_mot[c].tip_defl == dr_full[c].tip_defl && dr_mot[c].tip_twist == dr_full[c].tip_twist;
        for (int i = 0; i < FEM_NC; ++i) crit0 &= dr_mot[c].crit[i] == 0.0;
        for (int i = 0; i < 3; ++i) crit0 &= dr_mot[c].ks[i] == 0.0;
    }
    CHECK(same, "motions-only derivative: displacements, mass, tip = the whole-seed derivative's, bit for bit");
    CHECK(crit0, "motions-only derivative: criteria and KS left 0");
    for (int c = 0; c < 3; ++c) {
        double num = 0.0, den = 0.0;
        for (int i = 0; i < FEM_NC; ++i) {
            num = fmax(num, fabs(dr_split[c].crit[i] - dr_full[c].crit[i]));
            den = fmax(den, fabs(dr_full[c].crit[i]));
        }
        CHECK_ABS(num / den, 0.0, 1e-10, "split criteria = whole-seed criteria");
    }
    int zeros = 1;
    for (int e = LEVEL + 1; e < FEM_N_ELEM; ++e) {
        for (int wl = 0; wl < FEM_N_WALL; ++wl) zeros &= dr_split[3].crit[e * FEM_N_WALL + wl] == 0.0;
        for (int p = 0; p < FEM_N_SKIN; ++p)
            zeros &= dr_split[3].crit[FEM_NC_VM + e * FEM_N_SKIN + p] == 0.0 &&
                     dr_split[3].crit[FEM_NC_VM + FEM_NC_PANEL + e * FEM_N_SKIN + p] == 0.0;
    }
    CHECK(zeros, "split: criteria outboard of the seed's level exactly zero");
    for (int c = 0; c < 2 * N_SEED; ++c) {
        const double h = 1e-5;
        const fem_result *dr = (c < N_SEED ? dr_full : dr_split) + c % N_SEED;
        const char *path = c < N_SEED ? "whole" : "split";
        fem_result rp, rm;
        eval(&seeds[c % N_SEED], h, &rp);
        eval(&seeds[c % N_SEED], -h, &rm);
        char what[96];
        snprintf(what, sizeof what, "%s seed %d: displacements", path, c % N_SEED);
        group(what, dr->u, rp.u, rm.u, FEM_N_DOF, h);
        snprintf(what, sizeof what, "%s seed %d: von Mises criteria", path, c % N_SEED);
        group(what, dr->crit, rp.crit, rm.crit, FEM_NC_VM, h);
        snprintf(what, sizeof what, "%s seed %d: panel buckling criteria", path, c % N_SEED);
        group(what, dr->crit + FEM_NC_VM, rp.crit + FEM_NC_VM, rm.crit + FEM_NC_VM, FEM_NC_PANEL, h);
        snprintf(what, sizeof what, "%s seed %d: stringer buckling criteria", path, c % N_SEED);
        group(what, dr->crit + FEM_NC_VM + FEM_NC_PANEL, rp.crit + FEM_NC_VM + FEM_NC_PANEL,
              rm.crit + FEM_NC_VM + FEM_NC_PANEL, FEM_NC_STR, h);
        snprintf(what, sizeof what, "%s seed %d: KS aggregates", path, c % N_SEED);
        if (c % N_SEED != N_SEED - 1) group(what, dr->ks, rp.ks, rm.ks, 3, h);
        snprintf(what, sizeof what, "%s seed %d: tip deflection", path, c % N_SEED);
        group(what, &dr->tip_defl, &rp.tip_defl, &rm.tip_defl, 1, h);
        snprintf(what, sizeof what, "%s seed %d: tip twist", path, c % N_SEED);
        group(what, &dr->tip_twist, &rp.tip_twist, &rm.tip_twist, 1, h);
        if (c % N_SEED != 2) {
            snprintf(what, sizeof what, "%s seed %d: mass", path, c % N_SEED);
            group(what, &dr->mass, &rp.mass, &rm.mass, 1, h);
        } else
            CHECK_ABS(dr->mass, 0.0, 0.0, "mass does not depend on loads");
    }
    fem_wing_free(&w);
    return test_summary();
}
