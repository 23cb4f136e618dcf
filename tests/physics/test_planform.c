/* test_planform.c: the a320 planform reproduces SPEC.md's reference values and its stations are consistent.
 *
 * Expected: S_ref 122.41 m^2, span 34.07 m, MAC 4.18 m (SPEC.md Table 1), each within 1 %.
 * MAC by the compound-wing method: against an independent closed form, the two trapezoids' own MACs
 * 2/3 c_r (1 + l + l^2)/(1 + l), stations y_a + b/3 (1 + 2 l)/(1 + l) and leading edges on their LE lines,
 * averaged with the panel areas (1e-12: the same integrals, rounding only); and against A320.md's values
 * c_mac 4.179 m at y = 6.555 m, leading edge x = 16.164 m, 25 % MAC x = 17.209 m (5e-4 m: A320.md rounds
 * to the millimetre). The reference point and pf_mac_fraction follow from them (1e-12).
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
    double sw = 0.0, sc = 0.0, sy = 0.0, sx = 0.0;
    for (int k = 0; k < 2; ++k) {
        const pf_section *a = &ac.wing.sec[k], *e = &ac.wing.sec[k + 1];
        const double bp = e->y - a->y, l = e->chord / a->chord, Sp = 0.5 * (a->chord + e->chord) * bp;
        const double cp = 2.0 / 3.0 * a->chord * (1.0 + l + l * l) / (1.0 + l);
        const double yp = a->y + bp / 3.0 * (1.0 + 2.0 * l) / (1.0 + l);
        const double xp = a->x_le + (e->x_le - a->x_le) * (yp - a->y) / bp;
        sw += Sp;
        sc += Sp * cp;
        sy += Sp * yp;
        sx += Sp * xp;
    }
    CHECK_REL(mac, sc / sw, 1e-12, 1.0, "MAC = area-weighted panel MACs");
    CHECK_REL(ymac, sy / sw, 1e-12, 1.0, "MAC station = area-weighted panel stations");
    CHECK_REL(xmac, sx / sw, 1e-12, 1.0, "MAC leading edge = area-weighted panel MAC leading edges");
    CHECK_ABS(mac, 4.179, 5e-4, "MAC 4.179 m (A320.md)");
    CHECK_ABS(ymac, 6.555, 5e-4, "MAC at y = 6.555 m (A320.md)");
    CHECK_ABS(xmac, 16.164, 5e-4, "MAC leading edge x = 16.164 m (A320.md)");
    CHECK_ABS(ac.x_ref, 17.209, 5e-4, "reference point 25 % MAC at x = 17.209 m (A320.md)");
    CHECK(ac.c_ref == mac && ac.x_mac_le == xmac && ac.y_mac == ymac, "the aircraft carries the planform's MAC");
    CHECK_REL(pf_x_mac(&ac, 0.27), xmac + 0.27 * mac, 1e-12, 1.0, "27 % MAC");
    CHECK_ABS(pf_mac_fraction(&ac, ac.x_ref), 0.25, 1e-12, "reference point at 25 % MAC");
    printf("MAC %.4f m at y = %.4f m, leading edge x = %.4f m, 25 %% MAC x = %.4f m\n", mac, ymac, xmac, ac.x_ref);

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
