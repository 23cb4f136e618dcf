/* fem_a320.c: a320 wing-box data and its fully-stressed initial design.
 *
 * Geometry: the shared planform (fmus/physics/planform.c; A320.md). Each element's section is the
 * streamwise cut at its mid-span, projected on the plane normal to the element axis. The box runs between
 * the spars (A320.md: 11/15/27 % and 57/66/56 % chord); its height at each spar is the NACA 4-digit
 * thickness of the local t/c at that chord fraction,
 *   h(x) = 10 t/c c (0.2969 sqrt(x) - 0.1260 x - 0.3516 x^2 + 0.2843 x^3 - 0.1015 x^4),
 * skins at +-h/2 about the chord plane (camber neglected: it shifts the box, not its size, by < 2 % chord).
 * Material: aluminium E 73.1 GPa, G 27.5 GPa, nu 0.33, rho 2,780 kg/m^3, yield 420 MPa, SF 1.5 (A320.md).
 * Allowances (assumptions, not calibrated to any result):
 *   ribs every 0.60 m (A320.md), smeared equivalent thickness 2.5 mm over the enclosed area (web, caps and
 *   stiffeners of a machined rib);
 *   fasteners, joints, sealant, access-hole reinforcement: 10 % of the box mass;
 *   leading/trailing-edge secondary structure incl. slats, flaps, spoilers, ailerons and their supports:
 *   30 kg/m^2 of planform area outside the box (order of magnitude of class-II component weights of
 *   transport high-lift devices and controls, e.g. Torenbeek, Synthesis of Subsonic Airplane Design, 1982).
 * Stringer pitch 0.16 m (typical transport upper-cover value); KS weight rho = 80 (KS over-estimates the
 * maximum of n values by at most ln(n)/rho: 0.017 for a patch's 4 points, 0.063 for 152 patches).
 * Engine + nacelle + pylon 3,300 kg at x 13.0, y 5.75 (A320.md), z -2.2 (thrust line; z does not enter the
 * moment of a vertical force). Wing tank y 1.98..13.5 m between the spars, 5,980 kg (A320.md): element
 * volumes scaled so that their sum holds the capacity at 785 kg/m^3 (the geometric box volume is larger:
 * its ratio is the usable fraction).
 *
 * Initial design: fully-stressed sizing. Limit cases at MTOW with empty wing tanks (least inertia relief),
 * +2.5 g and -1.0 g (SPEC.md Table 3 load factors), each with the elliptic and with the planform-proportional
 * lift. Every criterion is convex in the loads (KS of norms, squares and linear terms of stresses linear in
 * the loads), so the design then also holds any mixture of the two shapes, e.g. Schrenk's. Each iteration resizes every
 * patch by the ratio its worst criterion asks for (von Mises: t *= SF s_vm / s_y; panel buckling: t *=
 * sqrt(1 + g_panel) (s_cr ~ t^2); stringer: A *= 1 + g_str (s_e ~ A)), relaxed, clamped to the bounds;
 * 40 iterations, every patch sized to a criterion value of target - 1 = -0.15 (a 15 % margin on the
 * criteria of these idealised loads, so that the study's ten trimmed aeroelastic load cases, whose span
 * loads differ from them (HTP balance, elastic wash-out, -1 g at MTOW), stay feasible: checked by
 * coupled.loads); then thicknesses are rounded up to 0.1 mm and areas to 1 mm^2. Feasible, not optimal.
 */
#include "fem_a320.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static double naca_half(double tc, double c, double x)
{
    return 5.0 * tc * c * (0.2969 * sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - 0.1015 * x * x * x * x);
}

void fem_a320_def(fem_wing_def *def)
{
    pf_aircraft ac;
    pf_stations st;
    pf_a320(&ac);
    pf_wing_stations(&ac.wing, &st);
    memset(def, 0, sizeof *def);
    for (int i = 0; i < FEM_N_NODE; ++i)
        for (int k = 0; k < 3; ++k) def->p[i][k] = st.p[i][k];
    def->mat.e_mod = 73.1e9;
    def->mat.g_mod = 27.5e9;
    def->mat.nu = 0.33;
    def->mat.rho = 2780.0;
    def->mat.sigma_y = 420e6;
    def->mat.sf = 1.5;
    def->stringer_pitch = 0.16;
    def->rib_pitch = 0.60;
    def->rib_t_eq = 2.5e-3;
    def->fastener_frac = 0.10;
    def->ks_rho = 80.0;
    def->fuel_capacity = FEM_A320_FUEL_WING;
    def->engine_mass = 3300.0;
    def->engine_p[0] = 13.0;
    def->engine_p[1] = 5.75;
    def->engine_p[2] = -2.2;
    const double y_tank0 = FEM_A320_Y_TANK0, y_tank1 = FEM_A320_Y_TANK1, sec_areal = 30.0, rho_fuel = 785.0;
    double vol = 0.0;
    for (int e = 0; e < FEM_N_ELEM; ++e) {
        fem_elem el;
        fem_beam_frame(&el, def->p[e], def->p[e + 1]);
        const double ya = def->p[e][1], yb = def->p[e + 1][1], ym = 0.5 * (ya + yb);
        pf_section s;
        double pm[3];
        pf_wing_at(&ac.wing, ym, &s);
        pf_box_axis_at(&ac.wing, ym, pm, NULL);
        const double xf = s.x_le + s.front_spar * s.chord, xr = s.x_le + s.rear_spar * s.chord;
        const double hf = naca_half(s.tc, s.chord, s.front_spar), hr = naca_half(s.tc, s.chord, s.rear_spar);
        const double pts[4][3] = {{xf, ym, s.z + hf}, {xf, ym, s.z - hf}, {xr, ym, s.z + hr}, {xr, ym, s.z - hr}};
        double xi[4], ze[4];
        for (int k = 0; k < 4; ++k) {
            xi[k] = ze[k] = 0.0;
            for (int c = 0; c < 3; ++c) {
                xi[k] += (pts[k][c] - pm[c]) * el.r[1][c];
                ze[k] += (pts[k][c] - pm[c]) * el.r[2][c];
            }
        }
        /* Projected spar lines are not exactly vertical in the section plane: take the mean xi per spar. */
        def->box[e].xi_f = 0.5 * (xi[0] + xi[1]);
        def->box[e].zf_up = ze[0];
        def->box[e].zf_lo = ze[1];
        def->box[e].xi_r = 0.5 * (xi[2] + xi[3]);
        def->box[e].zr_up = ze[2];
        def->box[e].zr_lo = ze[3];
        def->sec_mass[e] = sec_areal * s.chord * (1.0 - (s.rear_spar - s.front_spar)) * (yb - ya);
        fem_sgeom g;
        fem_sgeom_init(&g, &def->box[e], def->stringer_pitch);
        const double lo = ya > y_tank0 ? ya : y_tank0, hi = yb < y_tank1 ? yb : y_tank1;
        def->tank_vol[e] = hi > lo ? g.a_enc * el.len * (hi - lo) / (yb - ya) : 0.0;
        vol += def->tank_vol[e];
    }
    for (int e = 0; e < FEM_N_ELEM; ++e) def->tank_vol[e] *= FEM_A320_FUEL_WING / rho_fuel / vol;
}

/* int_0^eta sqrt(1 - t^2) dt */
static double ell_int(double eta) { return 0.5 * (eta * sqrt(1.0 - eta * eta) + asin(eta)); }

void fem_a320_elliptic_load(const pf_wing *w, double nz, double mass, double *load)
{
    pf_stations st;
    pf_wing_stations(w, &st);
    const double s = w->sec[PF_N_WSEC - 1].y;
    /* Half-wing lift L/2 = nz m g / 2 = l0 s pi / 4  =>  l0 = 2 nz m g / (pi s). */
    const double l0 = 2.0 * nz * mass * FEM_G / (M_PI * s);
    memset(load, 0, sizeof(double) * FEM_N_DOF);
    for (int i = 0; i < PF_N_ST; ++i) {
        const double y0 = i == 0 ? st.p[0][1] : 0.5 * (st.p[i - 1][1] + st.p[i][1]);
        const double y1 = i == PF_N_ST - 1 ? s : 0.5 * (st.p[i][1] + st.p[i + 1][1]);
        const double fz = l0 * s * (ell_int(y1 / s) - ell_int(y0 / s));
        pf_section sec;
        pf_wing_at(w, st.p[i][1], &sec);
        const double dx = sec.x_le + 0.25 * sec.chord - st.p[i][0];
        load[6 * i + 2] = fz;
        load[6 * i + 4] = -dx * fz; /* (dx, 0, 0) x (0, 0, fz) */
    }
}

void fem_a320_chord_load(const pf_wing *w, double nz, double mass, double *load)
{
    pf_stations st;
    pf_wing_stations(w, &st);
    double area;
    pf_wing_reference(w, &area, NULL, NULL, NULL, NULL);
    const double s = w->sec[PF_N_WSEC - 1].y, q = nz * mass * FEM_G / area;
    memset(load, 0, sizeof(double) * FEM_N_DOF);
    for (int i = 0; i < PF_N_ST; ++i) {
        const double y0 = i == 0 ? st.p[0][1] : 0.5 * (st.p[i - 1][1] + st.p[i][1]);
        const double y1 = i == PF_N_ST - 1 ? s : 0.5 * (st.p[i][1] + st.p[i + 1][1]);
        /* c is linear on each side of the kink: split the strip there and use the trapezoid rule (exact). */
        const double yk = w->sec[1].y, cuts[3] = {y0, (y0 < yk && y1 > yk) ? yk : y0, y1};
        double fz = 0.0;
        for (int k = 0; k < 2; ++k) {
            pf_section a, b;
            pf_wing_at(w, cuts[k], &a);
            pf_wing_at(w, cuts[k + 1], &b);
            fz += q * 0.5 * (a.chord + b.chord) * (cuts[k + 1] - cuts[k]);
        }
        pf_section sec;
        pf_wing_at(w, st.p[i][1], &sec);
        load[6 * i + 2] = fz;
        load[6 * i + 4] = -(sec.x_le + 0.25 * sec.chord - st.p[i][0]) * fz;
    }
}

int fem_a320_initial_design(double *x, char *err, size_t err_len)
{
    fem_wing_def def;
    fem_a320_def(&def);
    fem_wing *w = fem_wing_create(&def, err, err_len);
    if (!w) return -1;
    pf_aircraft ac;
    pf_a320(&ac);
    /* Cases: {elliptic, planform-proportional} lift x {+2.5 g, -1 g}, MTOW, empty wing tanks. */
    enum { N_CASE = 4 };
    static const double nzs[N_CASE] = {2.5, -1.0, 2.5, -1.0};
    double load[N_CASE][FEM_N_DOF];
    for (int c = 0; c < N_CASE; ++c) {
        if (c < 2) fem_a320_elliptic_load(&ac.wing, nzs[c], FEM_A320_MTOW, load[c]);
        else fem_a320_chord_load(&ac.wing, nzs[c], FEM_A320_MTOW, load[c]);
    }
    for (int k = 0; k < FEM_NX; ++k) x[k] = k < FEM_NX_SKIN + FEM_NX_SPAR ? 5e-3 : 3e-4;
    /* Each patch is sized to g = target - 1: the margin covers the KS aggregates (which exceed the maximum
     * by up to ln(n) / rho) and the difference between these idealised loads and the trimmed load cases. */
    const double target = 0.85;
    int rc = 0;
    fem_result r;
    for (int it = 0; it < 40 && rc == 0; ++it) {
        double ratio[FEM_NX];
        for (int k = 0; k < FEM_NX; ++k) ratio[k] = 0.0;
        if ((rc = fem_wing_set_design(w, x, err, err_len)) != 0) break;
        for (int c = 0; c < N_CASE && rc == 0; ++c) {
            if ((rc = fem_wing_analyse(w, load[c], nzs[c], 0.0, &r, err, err_len)) != 0) break;
            for (int e = 0; e < FEM_N_ELEM; ++e)
                for (int wl = 0; wl < FEM_N_WALL; ++wl) {
                    const int kt = fem_x_index(e, wl);
                    double q = (1.0 + r.crit[e * FEM_N_WALL + wl]) / target;
                    if (wl >= FEM_N_SKIN) {
                        /* Webs: their corner bending stress is the skins' job; size the web for shear with
                         * the von Mises room that the corner stress leaves (at least a quarter of yield). */
                        double sv[4], tv[4];
                        fem_wing_wall_stress(w, &r, e, wl, sv, tv);
                        q = 0.0;
                        for (int k = 0; k < 4; ++k) {
                            const double sa = target * def.mat.sigma_y / def.mat.sf;
                            const double room = fmax(sa * sa - sv[k] * sv[k], 0.0625 * sa * sa);
                            q = fmax(q, sqrt(3.0) * fabs(tv[k]) / sqrt(room));
                        }
                    } else {
                        const double qp = sqrt(fmax(1.0 + r.crit[FEM_NC_VM + e * FEM_N_SKIN + wl], 1e-6) / target);
                        if (qp > q) q = qp;
                        const int ka = fem_x_index(e, FEM_N_WALL + wl);
                        const double qs = (1.0 + r.crit[FEM_NC_VM + FEM_NC_PANEL + e * FEM_N_SKIN + wl]) / target;
                        if (qs > ratio[ka]) ratio[ka] = qs;
                    }
                    if (q > ratio[kt]) ratio[kt] = q;
                }
        }
        if (rc) break;
        for (int k = 0; k < FEM_NX; ++k) {
            double lo, hi;
            fem_x_bounds(k, &lo, &hi);
            const double f = pow(fmax(ratio[k], 0.05), 0.8); /* relaxed resize */
            x[k] = fmin(hi, fmax(lo, x[k] * f));
        }
    }
    if (rc == 0)
        for (int k = 0; k < FEM_NX; ++k) {
            double lo, hi;
            fem_x_bounds(k, &lo, &hi);
            const double q = k < FEM_NX_SKIN + FEM_NX_SPAR ? 1e-4 : 1e-6;
            x[k] = fmin(hi, fmax(lo, ceil(x[k] / q) * q));
        }
    fem_wing_free(&w);
    return rc;
}
