/* test_deriv_loads.c: load-case criteria Jacobians in both trim formulations and OWE (deriv.loads).
 *
 * Reduced problem: two load cases (LC01 +2.5 g at Mach 0.902, LC02 -1 g at Mach 0.78; all ten run in the
 * bench), the initial design moved off its bounds, one random design direction dx (every variable moving
 * on its own scale), tight point tolerances (deriv_test.h). Checks:
 *  - nested (trimmed): the 383 criteria's total derivative along dx equals central differences of the
 *    re-trimmed analysis (relative steps 1e-4 and 5e-5, Richardson-extrapolated: truncation O(h^4)),
 *    max over criteria of |ad - fd| / max(|fd|, 1e-3) < 1e-5 (analysis noise ~1e-12 / 5e-5 absolute; the
 *    floor: criteria are O(0.1-1));
 *  - study (alpha_i, delta_e_i held at the trimmed values): the criteria's and the residuals' derivatives
 *    along dx and along a random (dalpha, ddelta_e) equal central differences of the untrimmed analysis,
 *    same tolerance (residual floor 1e-3 m g);
 *  - the formulations agree at the trimmed point: dg/dx|nested = dg/dx - dg/dp (dR/dp)^-1 dR/dx (study) to
 *    1e-8 relative (the same exact derivatives, two routes; round-off of the 2 x 2 elimination);
 *  - the 60 station rotations (the validity constraint's, MST_DL_N_ROT): nested drot/dx, study drot/dx and
 *    drot/dp along the same directions = the same central differences, max |ad - fd| / max(|fd|, 1e-4 rad)
 *    < 1e-5 (the rotations are O(0.01-0.1 rad); the floor keeps the root stations' ~0 from dividing);
 *  - OWE: 42,100 kg at the initial design (case m_owe_ref; m_wing_half_ref is the initial mass to 1e-12) and
 *    its gradient along dx equals central differences to 1e-8 (the mass is linear in x: no truncation).
 * Usage: test_deriv_loads <case dir> <fmu dir>
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "deriv_test.h"
#include "mst_deriv_loads.h"

#define NC MST_DJ_N_CRIT

/* max_i |a_i - b_i| / max(|b_i|, floor) */
static double max_rel(const double *a, const double *b, size_t n, double floor_)
{
    double m = 0;
    size_t w = 0;
    for (size_t i = 0; i < n; ++i)
        if (fabs(a[i] - b[i]) / fmax(fabs(b[i]), floor_) > m) {
            m = fabs(a[i] - b[i]) / fmax(fabs(b[i]), floor_);
            w = i;
        }
    printf("   worst criterion %zu: %.10e vs %.10e\n", w, a[w], b[w]);
    return m;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s <case dir> <fmu dir>\n", argv[0]);
        return 2;
    }
    char err[8192];
    mst_case *c;
    mst_system *s;
    if (deriv_open(argv[1], argv[2], &c, &s)) return test_summary();
    mst_point_settings set;
    deriv_tight_settings(&set);
    const size_t nx = mst_deriv_n_design(s);
    double *x0 = malloc(nx * sizeof *x0), *xs = malloc(nx * sizeof *xs), *dx = malloc(nx * sizeof *dx);
    unsigned long long seed = 0x2545f4914f6cdd1dULL;
    mst_deriv_get_design(s, x0, nx, err, sizeof err);

    /* OWE at the initial design, then its gradient */
    double owe, owe_p, owe_m, *gowe = malloc(nx * sizeof *gowe);
    CHECK(mst_deriv_owe(s, nx, &owe, NULL, err, sizeof err) == 0, err);
    CHECK_REL(owe, 42100.0, 1e-12, 1.0, "OWE of the initial design = the case's m_owe_ref (A320.md)");
    deriv_interior_design(s, x0, nx);
    deriv_random_direction(x0, dx, nx, &seed);
    mst_deriv_set_design(s, x0, nx, err, sizeof err);
    CHECK(mst_deriv_owe(s, nx, &owe, gowe, err, sizeof err) == 0, err);
    const double h = 1e-4;
    for (size_t k = 0; k < nx; ++k) xs[k] = x0[k] + h * dx[k];
    mst_deriv_set_design(s, xs, nx, err, sizeof err);
    mst_deriv_owe(s, nx, &owe_p, NULL, err, sizeof err);
    for (size_t k = 0; k < nx; ++k) xs[k] = x0[k] - h * dx[k];
    mst_deriv_set_design(s, xs, nx, err, sizeof err);
    mst_deriv_owe(s, nx, &owe_m, NULL, err, sizeof err);
    double gd = 0;
    for (size_t k = 0; k < nx; ++k) gd += gowe[k] * dx[k];
    printf("OWE %.3f kg, dOWE.dx %.9e, central %.9e\n", owe, gd, (owe_p - owe_m) / (2 * h));
    CHECK_REL(gd, (owe_p - owe_m) / (2 * h), 1e-8, 1e-6, "dOWE/dx along dx = central differences");
    mst_deriv_set_design(s, x0, nx, err, sizeof err);

    const size_t cases[2] = {0, 1};
    mst_deriv_lc_result nest, st;
    int rc = mst_deriv_loads_nested(s, &set, cases, 2, nx, 1, &nest, err, sizeof err);
    CHECK(rc == 0, err);
    if (rc) goto done;
    printf("nested, 2 load cases: %d aero, %d structure, %d trim directional derivatives, %d factorisations, %d "
           "solves, %.3f s\n",
           nest.counts.aero_dirders, nest.counts.struct_dirders, nest.counts.trim_dirders, nest.counts.factorisations,
           nest.counts.solves, nest.seconds_derivatives);
    rc = mst_deriv_loads_study(s, &set, cases, 2, nest.alpha, nest.delta_e, nx, 1, &st, err, sizeof err);
    CHECK(rc == 0, err);
    if (rc) goto done_nest;
    /* central differences, Richardson-extrapolated (D(h) and D(h/2): the h^2 term cancels; the criteria's
     * curvature (KS rho 80, buckling ~ 1/t^2) makes plain central differences at 1e-4 err at ~5e-5) */
    static double gN[4][2 * NC], gS[4][2 * NC], rS[4][4], qN[4][2 * MST_DL_N_ROT], qS[4][2 * MST_DL_N_ROT];
    const double ts[4] = {h, -h, h / 2, -h / 2};
    for (int t = 0; t < 4; ++t) {
        mst_deriv_lc_result a1, a2;
        for (size_t k = 0; k < nx; ++k) xs[k] = x0[k] + ts[t] * dx[k];
        mst_deriv_set_design(s, xs, nx, err, sizeof err);
        CHECK(mst_deriv_loads_nested(s, &set, cases, 2, nx, 0, &a1, err, sizeof err) == 0, err);
        CHECK(mst_deriv_loads_study(s, &set, cases, 2, nest.alpha, nest.delta_e, nx, 0, &a2, err, sizeof err) == 0, err);
        if (a1.g) memcpy(gN[t], a1.g, sizeof gN[t]);
        if (a2.g) memcpy(gS[t], a2.g, sizeof gS[t]);
        if (a2.residual) memcpy(rS[t], a2.residual, sizeof rS[t]);
        if (a1.rot) memcpy(qN[t], a1.rot, sizeof qN[t]);
        if (a2.rot) memcpy(qS[t], a2.rot, sizeof qS[t]);
        mst_deriv_lc_result_free(&a1);
        mst_deriv_lc_result_free(&a2);
    }
    mst_deriv_set_design(s, x0, nx, err, sizeof err);
#define RICH(A, i) ((4.0 * ((A)[2][i] - (A)[3][i]) / h - ((A)[0][i] - (A)[1][i]) / (2 * h)) / 3.0)
    char what[256];
    for (size_t i = 0; i < 2; ++i) {
        const char *id = mst_case_load_case(c, cases[i])->id;
        double ad[NC], fd[NC], as[NC], fs[NC], comb[NC], ar[2] = {0, 0}, fr[2];
        const double *Jn = nest.dg_dx + i * NC * nx, *Js = st.dg_dx + i * NC * nx, *Jp = st.dg_dp + i * NC * 2;
        const double *Rx = st.dr_dx + i * 2 * nx, *Rp = st.dr_dp + i * 4;
        for (size_t q = 0; q < NC; ++q) {
            ad[q] = as[q] = 0;
            for (size_t k = 0; k < nx; ++k) {
                ad[q] += Jn[k * NC + q] * dx[k];
                as[q] += Js[k * NC + q] * dx[k];
            }
            fd[q] = RICH(gN, i * NC + q);
            fs[q] = RICH(gS, i * NC + q);
        }
        for (size_t k = 0; k < nx; ++k) {
            ar[0] += Rx[2 * k] * dx[k];
            ar[1] += Rx[2 * k + 1] * dx[k];
        }
        fr[0] = RICH(rS, 2 * i);
        fr[1] = RICH(rS, 2 * i + 1);
        /* dp/dx.dx = -(dR/dp)^-1 dR/dx.dx (column-major 2 x 2) */
        const double det = Rp[0] * Rp[3] - Rp[2] * Rp[1];
        const double dpa = -(Rp[3] * ar[0] - Rp[2] * ar[1]) / det, dpd = -(-Rp[1] * ar[0] + Rp[0] * ar[1]) / det;
        for (size_t q = 0; q < NC; ++q) comb[q] = as[q] + Jp[q] * dpa + Jp[NC + q] * dpd;
        const double e_n = max_rel(ad, fd, NC, 1e-3), e_s = max_rel(as, fs, NC, 1e-3), e_c = max_rel(comb, ad, NC, 1e-3);
        const double mg = 1e-3 * 9.80665 * 77000; /* residual floor: 1e-3 of the MTOW weight */
        printf("%s: nested max rel err %.3g, study %.3g, formulations %.3g; KS stress %.6f d %.6e; dR/dx.dx %.6e %.6e "
               "(central %.6e %.6e)\n",
               id, e_n, e_s, e_c, nest.g[i * NC + NC - 3], ad[NC - 3], ar[0], ar[1], fr[0], fr[1]);
        snprintf(what, sizeof what, "%s nested: 383 criteria along dx = central differences of the trimmed analysis", id);
        CHECK(e_n < 1e-5, what);
        snprintf(what, sizeof what, "%s study: 383 criteria along dx (alpha, delta_e held) = central differences", id);
        CHECK(e_s < 1e-5, what);
        snprintf(what, sizeof what, "%s: nested = study + dg/dp dp/dx (the two formulations agree)", id);
        CHECK(e_c < 1e-8, what);
        {
            double rn[MST_DL_N_ROT], rs[MST_DL_N_ROT], fn[MST_DL_N_ROT], fsr[MST_DL_N_ROT];
            const double *Qn = nest.drot_dx + i * MST_DL_N_ROT * nx, *Qs = st.drot_dx + i * MST_DL_N_ROT * nx;
            for (size_t q = 0; q < MST_DL_N_ROT; ++q) {
                rn[q] = rs[q] = 0;
                for (size_t k = 0; k < nx; ++k) {
                    rn[q] += Qn[k * MST_DL_N_ROT + q] * dx[k];
                    rs[q] += Qs[k * MST_DL_N_ROT + q] * dx[k];
                }
                fn[q] = RICH(qN, i * MST_DL_N_ROT + q);
                fsr[q] = RICH(qS, i * MST_DL_N_ROT + q);
            }
            const double e_rn = max_rel(rn, fn, MST_DL_N_ROT, 1e-4), e_rs = max_rel(rs, fsr, MST_DL_N_ROT, 1e-4);
            printf("%s: station rotations: nested max rel err %.3g, study %.3g (largest |rotation| %.4f rad)\n", id,
                   e_rn, e_rs, fabs(nest.rot[i * MST_DL_N_ROT + MST_DL_N_ROT - 2]));
            snprintf(what, sizeof what, "%s nested: 60 station rotations along dx = central differences", id);
            CHECK(e_rn < 1e-5, what);
            snprintf(what, sizeof what, "%s study: 60 station rotations along dx = central differences", id);
            CHECK(e_rs < 1e-5, what);
        }
        snprintf(what, sizeof what, "%s study: dR_n/dx along dx = central differences", id);
        CHECK_REL(ar[0], fr[0], 1e-5, mg, what);
        snprintf(what, sizeof what, "%s study: dR_m/dx along dx = central differences", id);
        CHECK_REL(ar[1], fr[1], 1e-5, mg * 4.18, what);
    }
    /* study: along (alpha, delta_e) */
    {
        const double dp[2] = {0.01 * test_rand(&seed), 0.01 * test_rand(&seed)}, hp = 1e-3;
        double ap[2], am[2], dp_[2], dm_[2];
        for (int i = 0; i < 2; ++i) {
            ap[i] = nest.alpha[i] + hp * dp[0];
            am[i] = nest.alpha[i] - hp * dp[0];
            dp_[i] = nest.delta_e[i] + hp * dp[1];
            dm_[i] = nest.delta_e[i] - hp * dp[1];
        }
        mst_deriv_lc_result pp, pm;
        CHECK(mst_deriv_loads_study(s, &set, cases, 2, ap, dp_, nx, 0, &pp, err, sizeof err) == 0, err);
        CHECK(mst_deriv_loads_study(s, &set, cases, 2, am, dm_, nx, 0, &pm, err, sizeof err) == 0, err);
        for (size_t i = 0; i < 2; ++i) {
            const char *id = mst_case_load_case(c, cases[i])->id;
            double ad[NC], fd[NC];
            const double *Jp = st.dg_dp + i * NC * 2, *Rp = st.dr_dp + i * 4;
            for (size_t q = 0; q < NC; ++q) {
                ad[q] = Jp[q] * dp[0] + Jp[NC + q] * dp[1];
                fd[q] = (pp.g[i * NC + q] - pm.g[i * NC + q]) / (2 * hp);
            }
            const double e = max_rel(ad, fd, NC, 1e-3);
            printf("%s study: criteria along (dalpha, ddelta_e) max rel err %.3g\n", id, e);
            {
                double aq[MST_DL_N_ROT], fq[MST_DL_N_ROT];
                const double *Qp = st.drot_dp + i * MST_DL_N_ROT * 2;
                for (size_t q = 0; q < MST_DL_N_ROT; ++q) {
                    aq[q] = Qp[q] * dp[0] + Qp[MST_DL_N_ROT + q] * dp[1];
                    fq[q] = (pp.rot[i * MST_DL_N_ROT + q] - pm.rot[i * MST_DL_N_ROT + q]) / (2 * hp);
                }
                const double eq = max_rel(aq, fq, MST_DL_N_ROT, 1e-4);
                printf("%s study: rotations along (dalpha, ddelta_e) max rel err %.3g\n", id, eq);
                snprintf(what, sizeof what, "%s study: 60 station rotations along (dalpha, ddelta_e) = central differences",
                         id);
                CHECK(eq < 1e-5, what);
            }
            snprintf(what, sizeof what, "%s study: 383 criteria along (dalpha, ddelta_e) = central differences", id);
            CHECK(e < 1e-5, what);
            for (int r = 0; r < 2; ++r) {
                const double a = Rp[r] * dp[0] + Rp[2 + r] * dp[1];
                const double f = (pp.residual[2 * i + r] - pm.residual[2 * i + r]) / (2 * hp);
                snprintf(what, sizeof what, "%s study: d%s along (dalpha, ddelta_e) = central differences", id,
                         r ? "R_m" : "R_n");
                CHECK_REL(a, f, 1e-5, 1e-3 * 9.80665 * 77000 * (r ? 4.18 : 1.0), what);
            }
        }
        mst_deriv_lc_result_free(&pp);
        mst_deriv_lc_result_free(&pm);
    }
    mst_deriv_lc_result_free(&st);
done_nest:
    mst_deriv_lc_result_free(&nest);
done:
    free(x0);
    free(xs);
    free(dx);
    free(gowe);
    mst_system_close(&s);
    mst_case_free(&c);
    return test_summary();
}
