/* test_section.c: thin-walled box section: shear centre closed form, symmetry, and exact property derivatives.
 *
 * Shear centre of a rectangular cell b x h with skins t_s, front web t_1, rear web t_2, no stringers (walls
 * carry direct stress). Derived by hand (Megson's method: open flow from a cut at the front-upper corner,
 * closing flow of zero twist, moments about the box centre), with I = 2 b t_s (h/2)^2 + (t_1 + t_2) h^3/12:
 *   M_b = -t_s h^2 b^2 / (2 I) + b h^3 (t_1 - t_2) / (24 I),   Phi = -h b^2 / (2 I) - t_s h^2 b / (2 I t_2),
 *   q_0 = -Phi / (2 b / t_s + h / t_1 + h / t_2),   xi_s = M_b + 2 b h q_0   (forward of the centre),
 * zeta_s = 0 by the up-down symmetry. (t_1 = t_2 gives xi_s = 0: check of the derivation.) Tolerance 1e-12 of
 * b: the library integrates the quadratic flows exactly (Simpson), so only round-off remains.
 * The unit-shear flows at the wall ends follow from the same derivation (see below).
 * A symmetric box with stringers has its shear centre at the centre: 1e-12 of b.
 * Property derivatives (area, centroid, inertias, J, shear centre) on an unsymmetric trapezoid with stringers vs central
 * differences, random seeds, step 1e-6 relative: error ~1e-10, tolerance 1e-7 relative (properties are
 * rational in the thicknesses, so the second-order truncation term is tiny).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fem_section.h"
#include "test_util.h"

int main(void)
{
    const double b = 1.2, h = 0.4, ts = 5e-3, t1 = 9e-3, t2 = 3e-3;
    fem_box box = {b / 2, -b / 2, h / 2, -h / 2, h / 2, -h / 2};
    fem_sgeom g;
    CHECK(fem_sgeom_init(&g, &box, 0.15) == 0, "geometry");
    double xe[FEM_N_XE];
    for (int j = 0; j < FEM_N_XE; ++j) xe[j] = j < FEM_N_SKIN ? ts : 0.0;
    xe[FEM_W_FRONT] = t1;
    xe[FEM_W_REAR] = t2;
    fem_props p;
    fem_section_props(&g, xe, &p);
    const double I = 2 * b * ts * (h / 2) * (h / 2) + (t1 + t2) * h * h * h / 12;
    CHECK_REL(p.i_zz, I, 1e-12, 0.0, "I of the rectangle");
    const double mb = -ts * h * h * b * b / (2 * I) + b * h * h * h * (t1 - t2) / (24 * I);
    const double phi = -h * b * b / (2 * I) - ts * h * h * b / (2 * I * t2);
    const double q0 = -phi / (2 * b / ts + h / t1 + h / t2);
    double xs, zs;
    fem_section_shear_centre(&g, xe, &p, &xs, &zs);
    printf("rectangle with front web %.0f mm, rear %.0f mm: shear centre xi %.6f m (hand %.6f m), zeta %.2e m\n",
           t1 * 1e3, t2 * 1e3, xs, mb + 2 * b * h * q0, zs);
    CHECK_ABS(xs, mb + 2 * b * h * q0, 1e-12 * b, "shear centre xi: hand formula");
    CHECK(xs > 0.0, "shear centre moves toward the thicker (front) web");
    CHECK_ABS(zs, 0.0, 1e-12 * b, "shear centre zeta: up-down symmetry");

    /* Unit vertical shear through the shear centre: flows at the wall end points, from the same hand
     * derivation (open flow zero on the top skin from the cut, -t_s h b / (2 I) after it; closing flow q_0):
     * top skin front end q_0, rear end q_0 - t_s h b / (2 I); front web (upward) q_0 at both ends; rear web
     * (upward) t_s h b / (2 I) - q_0 at both ends. Tolerance 1e-12 of the largest flow. */
    {
        double q[2][FEM_N_WALL][2], qb = ts * h * b / (2 * I);
        fem_section_shear_flow(&g, xe, &p, NULL, NULL, q, NULL);
        const double sc = qb + fabs(q0);
        CHECK_ABS(q[1][0][0], q0, 1e-12 * sc, "unit V3: top skin at the front spar = q_0");
        CHECK_ABS(q[1][FEM_N_CP - 1][1], q0 - qb, 1e-12 * sc, "unit V3: top skin at the rear spar");
        CHECK_ABS(q[1][FEM_W_FRONT][0], q0, 1e-12 * sc, "unit V3: front web bottom");
        CHECK_ABS(q[1][FEM_W_FRONT][1], q0, 1e-12 * sc, "unit V3: front web top");
        CHECK_ABS(q[1][FEM_W_REAR][0], qb - q0, 1e-12 * sc, "unit V3: rear web bottom");
        CHECK_ABS(q[1][FEM_W_REAR][1], qb - q0, 1e-12 * sc, "unit V3: rear web top");
        /* Continuity at the panel joints of the top skin (no boom there: flow continuous). */
        CHECK_ABS(q[1][0][1], q[1][1][0], 1e-12 * sc, "flow continuous across a panel joint");
    }

    /* Symmetric box with stringers. */
    for (int j = 0; j < FEM_N_XE; ++j) xe[j] = j < FEM_N_WALL ? 4e-3 : 2e-4;
    fem_section_props(&g, xe, &p);
    fem_section_shear_centre(&g, xe, &p, &xs, &zs);
    CHECK_ABS(xs, 0.0, 1e-12 * b, "symmetric box: shear centre at the centre (xi)");
    CHECK_ABS(zs, 0.0, 1e-12 * b, "symmetric box: shear centre at the centre (zeta)");

    /* Derivatives on an unsymmetric trapezoid. */
    fem_box tr = {0.7, -0.5, 0.25, -0.21, 0.17, -0.14};
    CHECK(fem_sgeom_init(&g, &tr, 0.15) == 0, "trapezoid");
    unsigned long long seed = 31337;
    for (int j = 0; j < FEM_N_XE; ++j) xe[j] = (j < FEM_N_WALL ? 5e-3 : 2e-4) * (1.0 + 0.5 * test_rand(&seed));
    fem_section_props(&g, xe, &p);
    for (int trial = 0; trial < 4; ++trial) {
        double dx[FEM_N_XE], xp[FEM_N_XE], xm[FEM_N_XE];
        const double hh = 1e-6;
        for (int j = 0; j < FEM_N_XE; ++j) {
            dx[j] = xe[j] * test_rand(&seed);
            xp[j] = xe[j] + hh * dx[j];
            xm[j] = xe[j] - hh * dx[j];
        }
        fem_props dp, pp, pm;
        fem_section_dprops(&g, xe, &p, dx, &dp);
        fem_section_props(&g, xp, &pp);
        fem_section_props(&g, xm, &pm);
        const double an[9] = {dp.area, dp.xi_c, dp.zeta_c, dp.i_xx, dp.i_zz, dp.i_xz, dp.j, dp.xi_s, dp.zeta_s};
        const double vp[9] = {pp.area, pp.xi_c, pp.zeta_c, pp.i_xx, pp.i_zz, pp.i_xz, pp.j, pp.xi_s, pp.zeta_s};
        const double vm[9] = {pm.area, pm.xi_c, pm.zeta_c, pm.i_xx, pm.i_zz, pm.i_xz, pm.j, pm.xi_s, pm.zeta_s};
        const double scale[9] = {p.area, 0.1, 0.1, p.i_xx, p.i_zz, p.i_zz, p.j, 0.1, 0.1}; /* m^2, m, m, m^4 ... */
        static const char *const nm[9] = {"dA", "dxi_c", "dzeta_c", "dI_xx", "dI_zz", "dI_xz", "dJ", "dxi_s", "dzeta_s"};
        for (int k = 0; k < 9; ++k) CHECK_REL(an[k], (vp[k] - vm[k]) / (2 * hh), 1e-7, 1e-3 * scale[k], nm[k]);
    }
    return test_summary();
}
