/* test_planform.c: the a320 planform reproduces SPEC.md's reference values and its stations are consistent.
 *
 * Expected: S_ref 122.41 m^2, span 34.07 m, MAC 4.18 m (SPEC.md Table 1), each within 1 %;
 * MAC at y = 4.96 m and its leading edge at x = 15.29 m (A320.md) within 2 %.
 */
#include "planform.h"
#include "test_util.h"

int main(void)
{
    pf_aircraft ac;
    pf_a320(&ac);
    double S, b, mac, ymac, xmac;
    pf_wing_reference(&ac.wing, &S, &b, &mac, &ymac, &xmac);
    CHECK_REL(S, 122.41, 0.01, 1.0, "wing reference area");
    CHECK_REL(b, 34.07, 0.01, 1.0, "span");
    CHECK_REL(mac, 4.18, 0.01, 1.0, "mean aerodynamic chord");
    CHECK_REL(ymac, 4.96, 0.02, 1.0, "spanwise MAC position");
    CHECK_REL(xmac, 15.29, 0.02, 1.0, "MAC leading edge x");

    /* Straight quarter-chord line swept 25 deg: x_qc(tip) - x_qc(0) = 17.035 tan 25 deg, within 1 %. */
    const pf_section *s0 = &ac.wing.sec[0], *st = &ac.wing.sec[2];
    double dqc = (st->x_le + 0.25 * st->chord) - (s0->x_le + 0.25 * s0->chord);
    CHECK_REL(dqc, 17.035 * tan(25.0 * M_PI / 180.0), 0.01, 1.0, "quarter-chord sweep 25 deg");

    pf_stations sta;
    pf_wing_stations(&ac.wing, &sta);
    CHECK_ABS(sta.p[0][1], 1.98, 1e-12, "station 0 at the side of body");
    CHECK_ABS(sta.p[PF_ST_KINK][1], 6.0, 1e-12, "kink station at y = 6 m");
    CHECK_ABS(sta.p[PF_N_ST - 1][1], 17.035, 1e-12, "last station at the tip");
    /* Stations lie between the spars: x between front and rear spar of the local section. */
    int inside = 1;
    for (int i = 0; i < PF_N_ST; ++i) {
        pf_section s;
        pf_wing_at(&ac.wing, sta.p[i][1], &s);
        double xf = s.x_le + s.front_spar * s.chord, xr = s.x_le + s.rear_spar * s.chord;
        if (!(sta.p[i][0] > xf && sta.p[i][0] < xr)) inside = 0;
        double n = sqrt(sta.e[i][0] * sta.e[i][0] + sta.e[i][1] * sta.e[i][1] + sta.e[i][2] * sta.e[i][2]);
        CHECK_ABS(n, 1.0, 1e-12, "unit tangent");
    }
    CHECK(inside, "every station point inside the wing box");
    /* Arc length equals the straight-line lengths of the two axis segments (piecewise linear axis). */
    double pk[3], pt[3], p0[3];
    pf_box_axis_at(&ac.wing, 1.98, p0, NULL);
    pf_box_axis_at(&ac.wing, 6.0, pk, NULL);
    pf_box_axis_at(&ac.wing, 17.035, pt, NULL);
    double l1 = sqrt(pow(pk[0] - p0[0], 2) + pow(pk[1] - p0[1], 2) + pow(pk[2] - p0[2], 2));
    double l2 = sqrt(pow(pt[0] - pk[0], 2) + pow(pt[1] - pk[1], 2) + pow(pt[2] - pk[2], 2));
    CHECK_REL(sta.s[PF_N_ST - 1], l1 + l2, 1e-12, 1.0, "axis arc length");
    return test_summary();
}
