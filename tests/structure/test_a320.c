/* test_a320.c: the a320 initial design under a Schrenk lift: mass, tip deflection and twist, feasibility.
 *
 * Lift (built here, independent of the library's elliptic sizing load): Schrenk's approximation, the mean of
 * the elliptic distribution of the same total lift and the planform-proportional one,
 *   l(y) = 1/2 [ 4 L / (pi b) sqrt(1 - (2y/b)^2) + L c(y) / S ],   L = nz m g (whole aircraft),
 * integrated over each station's strip (midpoint rule, 400 sub-strips: error < 1e-5 of the strip lift)
 * outboard of the side of body, acting at the local quarter chord (force fz, moment my about the station).
 * The fuselage carries the part inboard of the side of body. Cases (SPEC.md Table 3 load factors):
 *   1 g cruise        m 70 t (MTOW less climb and early-cruise fuel), wing fuel 4,000 kg per side
 *   2.5 g pull-up     MTOW 77 t, wing tanks full (5,980 kg)
 *   2.5 g zero fuel   62.1 t (OWE 42.1 t + max payload 20 t), wing tanks empty
 *   -1 g              MTOW, wing tanks half full
 * Expectations and their sources:
 *   - every KS criterion <= 0 in every case: the initial design must be feasible (SPEC.md);
 *   - half-wing structural mass: public A320 figures are ~8-9 t for both wings including the centre box and
 *     all secondary structure (issue 5), i.e. ~4.25 t per side. Our half wing stops at the side of body (no
 *     centre box) and is sized for static strength and stability only (no fatigue, damage tolerance,
 *     cut-outs or non-optimum factor beyond the 10 % fastener allowance), so it must come out below that
 *     and above half of it: 0.5..1.05 x 4.25 t = 2.1..4.5 t. This is a weak check (a wide band); the
 *     measured value and its ratio to the public figure are printed;
 *   - 1 g tip deflection a few % of the semi-span (1.5..8 % of 17.035 m), the 2.5 g one 2..3.5 times it
 *     (linear structure; inertia relief and load shape differ between the cases);
 *   - tip twist nose down under positive g (bending of a swept-back box washes the tip out), 1..6 deg at 2.5 g.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fem_a320.h"
#include "test_util.h"

static void schrenk(const pf_aircraft *ac, double nz, double mass, double *load)
{
    pf_stations st;
    pf_wing_stations(&ac->wing, &st);
    const double b = ac->b_ref, s = 0.5 * b, lift = nz * mass * FEM_G, sref = ac->s_ref;
    memset(load, 0, sizeof(double) * FEM_N_DOF);
    for (int i = 0; i < FEM_N_NODE; ++i) {
        const double y0 = i == 0 ? ac->wing.y_sob : 0.5 * (st.p[i - 1][1] + st.p[i][1]);
        const double y1 = i == FEM_N_NODE - 1 ? s : 0.5 * (st.p[i][1] + st.p[i + 1][1]);
        double fz = 0.0;
        for (int k = 0; k < 400; ++k) {
            const double y = y0 + (k + 0.5) * (y1 - y0) / 400, eta = 2 * y / b;
            pf_section sec;
            pf_wing_at(&ac->wing, y, &sec);
            fz += 0.5 * (4 * lift / (M_PI * b) * sqrt(1 - eta * eta) + lift * sec.chord / sref) * (y1 - y0) / 400;
        }
        pf_section sec;
        pf_wing_at(&ac->wing, st.p[i][1], &sec);
        load[6 * i + 2] = fz;
        load[6 * i + 4] = -(sec.x_le + 0.25 * sec.chord - st.p[i][0]) * fz;
    }
}

int main(void)
{
    char err[256];
    double x[FEM_NX];
    CHECK(fem_a320_initial_design(x, err, sizeof err) == 0, err);
    fem_wing_def def;
    fem_a320_def(&def);
    fem_wing *w = fem_wing_create(&def, err, sizeof err);
    CHECK(w && fem_wing_set_design(w, x, err, sizeof err) == 0, err);
    if (!w) return test_summary();
    pf_aircraft ac;
    pf_a320(&ac);
    const char *names[4] = {"1 g cruise", "2.5 g pull-up MTOW", "2.5 g zero fuel", "-1 g MTOW half fuel"};
    const double nzs[4] = {1.0, 2.5, 2.5, -1.0}, ms[4] = {70000.0, 77000.0, 62100.0, 77000.0};
    const double fuels[4] = {4000.0, 5980.0, 0.0, 2990.0};
    fem_result r[4];
    for (int c = 0; c < 4; ++c) {
        double load[FEM_N_DOF];
        schrenk(&ac, nzs[c], ms[c], load);
        CHECK(fem_wing_analyse(w, load, nzs[c], fuels[c], &r[c], err, sizeof err) == 0, err);
        printf("%-22s tip deflection %7.3f m (%4.1f %% semi-span)  tip twist %6.2f deg  KS stress %7.4f  panel %7.4f  "
               "stringer %7.4f  root bending reaction %.3g N m\n",
               names[c], r[c].tip_defl, 100 * r[c].tip_defl / 17.035, r[c].tip_twist * 180 / M_PI, r[c].ks[0], r[c].ks[1],
               r[c].ks[2], r[c].reaction[3]);
        for (int k = 0; k < 3; ++k) CHECK(r[c].ks[k] <= 0.0, "initial design feasible (KS <= 0)");
    }
    printf("half-wing structural mass %.1f kg: box %.1f (+%.0f %% fasteners), ribs %.1f, LE/TE secondary %.1f\n",
           r[0].mass, fem_wing_box_mass(w), 100 * def.fastener_frac, fem_wing_rib_mass(w), fem_wing_sec_mass(w));
    printf("  = %.2f of the public ~4.25 t per side (8-9 t both wings incl. centre box and secondary structure)\n",
           r[0].mass / 4250.0);
    CHECK(r[0].mass > 0.5 * 4250.0 && r[0].mass < 1.05 * 4250.0, "half-wing mass between half and all of the public figure");
    CHECK(r[0].tip_defl > 0.015 * 17.035 && r[0].tip_defl < 0.08 * 17.035, "1 g tip deflection a few % of semi-span");
    const double ratio = r[1].tip_defl / r[0].tip_defl;
    CHECK(ratio > 2.0 && ratio < 3.5, "2.5 g / 1 g tip deflection ratio");
    CHECK(r[1].tip_twist < -1.0 * M_PI / 180 && r[1].tip_twist > -6.0 * M_PI / 180, "2.5 g tip washout 1..6 deg");
    CHECK(r[3].tip_defl < 0.0 && r[3].tip_twist > 0.0, "-1 g: tip down, twist nose up");
    /* How far the elastic axis (shear centres) sits from the mid-box reference axis (report only). */
    double worst = 0.0;
    int we = 0;
    for (int e = 0; e < FEM_N_ELEM; ++e) {
        double xe[FEM_N_XE], xs, zs;
        for (int j = 0; j < FEM_N_XE; ++j) xe[j] = x[fem_x_index(e, j)];
        const fem_sgeom *g = fem_wing_sgeom(w, e);
        fem_section_shear_centre(g, xe, fem_wing_props(w, e), &xs, &zs);
        const double off = fabs(xs - 0.5 * (g->box.xi_f + g->box.xi_r)) / g->width;
        if (off > worst) {
            worst = off;
            we = e;
        }
    }
    printf("shear centre offset from the mid-box line: max %.1f %% of the box width (element %d)\n", 100 * worst, we);
    fem_wing_free(&w);
    return test_summary();
}
