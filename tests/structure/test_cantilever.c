/* test_cantilever.c: closed forms on a prismatic rectangular box cantilever (straight and swept/dihedral axis).
 *
 * Box: width b = 0.9 m, height h = 0.3 m, skins t_s = 4 mm, webs t_w = 6 mm, 9 stringers of a = 2e-4 m^2 on
 * each skin (pitch 0.1 m, 3 per panel), length L = 12 m, 19 Euler-Bernoulli elements, clamped at node 0.
 * Independent hand formulas (thin wall):
 *   I_zz = 2 b t_s (h/2)^2 + 2 t_w h^3 / 12 + 18 a (h/2)^2,  I_xx = 2 t_s b^3/12 + 2 t_w h (b/2)^2 + a sum xi^2,
 *   J = 4 (b h)^2 / (2 b / t_s + 2 h / t_w) (Bredt-Batho),  A = 2 b t_s + 2 h t_w + 18 a;
 *   tip load: w_tip = P L^3 / (3 E I); uniform load q with work-equivalent nodal loads: w_tip = q L^4 / (8 E I);
 *   tip torque: phi_tip = T L / (G J); axial: u_tip = P L / (E A);
 *   plate buckling of the skin bay (b_bay = 0.1 m, rib pitch 0.6 m, simply supported):
 *   s_cr = 4 pi^2 E / (12 (1 - nu^2)) (t/b_bay)^2, tau_cr = (5.34 + 4 (b_bay/0.6)^2) pi^2 E/(12 (1-nu^2)) (t/b_bay)^2.
 * Tolerances: the element is exact for nodal loads, so only round-off remains: 1e-9 relative (the stiffness
 * condition number is ~1e8, times 1e-16). Section sums: 1e-12 (a handful of additions).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fem_wing.h"
#include "test_util.h"

static const double BW = 0.9, BH = 0.3, TS = 4e-3, TW = 6e-3, AS = 2e-4, LEN = 12.0;
static const double E = 73.1e9, G = 27.5e9, NU = 0.33;

static void make_def(fem_wing_def *d, const double dir[3])
{
    memset(d, 0, sizeof *d);
    for (int i = 0; i < FEM_N_NODE; ++i)
        for (int k = 0; k < 3; ++k) d->p[i][k] = 10.0 * (k == 0) + LEN * i / (FEM_N_NODE - 1) * dir[k];
    for (int e = 0; e < FEM_N_ELEM; ++e) {
        d->box[e].xi_f = BW / 2;
        d->box[e].xi_r = -BW / 2;
        d->box[e].zf_up = d->box[e].zr_up = BH / 2;
        d->box[e].zf_lo = d->box[e].zr_lo = -BH / 2;
    }
    d->stringer_pitch = 0.1;
    d->rib_pitch = 0.6;
    d->ks_rho = 80.0;
    d->mat.e_mod = E;
    d->mat.g_mod = G;
    d->mat.nu = NU;
    d->mat.rho = 2780.0;
    d->mat.sigma_y = 420e6;
    d->mat.sf = 1.5;
}

static void make_x(double *x)
{
    for (int e = 0; e < FEM_N_ELEM; ++e)
        for (int j = 0; j < FEM_N_XE; ++j)
            x[fem_x_index(e, j)] = j < FEM_N_SKIN ? TS : (j < FEM_N_WALL ? TW : AS);
}

/* Local frame as documented in fem_beam.h: e1 along the axis, e2 = forward (-x) made normal to e1, e3 = e1 x e2. */
static void frame(const double d[3], double e1[3], double e2[3], double e3[3])
{
    for (int k = 0; k < 3; ++k) e1[k] = d[k];
    double c = -e1[0], v[3] = {-1.0 - c * e1[0], -c * e1[1], -c * e1[2]};
    double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int k = 0; k < 3; ++k) e2[k] = v[k] / n;
    e3[0] = e1[1] * e2[2] - e1[2] * e2[1];
    e3[1] = e1[2] * e2[0] - e1[0] * e2[2];
    e3[2] = e1[0] * e2[1] - e1[1] * e2[0];
}

static double dot(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void run(const double dir[3], const char *tag)
{
    char err[256], what[128];
    fem_wing_def def;
    make_def(&def, dir);
    fem_wing *w = fem_wing_create(&def, err, sizeof err);
    CHECK(w != NULL, err);
    if (!w) return;
    double x[FEM_NX];
    make_x(x);
    CHECK(fem_wing_set_design(w, x, err, sizeof err) == 0, err);

    /* Hand section properties. */
    const int nstr = 9;
    double sxi2 = 0.0;
    for (int k = 0; k < nstr; ++k) {
        const double xi = BW / 2 - (k + 0.5) * BW / nstr;
        sxi2 += 2.0 * AS * xi * xi;
    }
    const double izz = 2 * BW * TS * (BH / 2) * (BH / 2) + 2 * TW * BH * BH * BH / 12 + 2 * nstr * AS * (BH / 2) * (BH / 2);
    const double ixx = 2 * TS * BW * BW * BW / 12 + 2 * TW * BH * (BW / 2) * (BW / 2) + sxi2;
    const double jb = 4 * (BW * BH) * (BW * BH) / (2 * BW / TS + 2 * BH / TW);
    const double area = 2 * BW * TS + 2 * BH * TW + 2 * nstr * AS;
    const fem_props *p = fem_wing_props(w, 7);
    snprintf(what, sizeof what, "%s: I_zz thin-wall hand formula", tag);
    CHECK_REL(p->i_zz, izz, 1e-12, 0.0, what);
    snprintf(what, sizeof what, "%s: I_xx thin-wall hand formula", tag);
    CHECK_REL(p->i_xx, ixx, 1e-12, 0.0, what);
    snprintf(what, sizeof what, "%s: Bredt J = 4 A^2 / sum(s/t)", tag);
    CHECK_REL(p->j, jb, 1e-12, 0.0, what);
    snprintf(what, sizeof what, "%s: area", tag);
    CHECK_REL(p->area, area, 1e-12, 0.0, what);
    CHECK_ABS(p->i_xz, 0.0, 1e-12 * izz, "symmetric box: zero product of inertia");
    CHECK_ABS(p->xi_c, 0.0, 1e-15, "symmetric box: centroid on the axis (xi)");
    CHECK_ABS(p->zeta_c, 0.0, 1e-15, "symmetric box: centroid on the axis (zeta)");

    double e1[3], e2[3], e3[3];
    frame(dir, e1, e2, e3);
    const int tip = 6 * (FEM_N_NODE - 1);
    double load[FEM_N_DOF];
    fem_result r;
    const double P = 1.0e5, T = 2.0e5, le = LEN / FEM_N_ELEM;

    /* Tip force along e3 and e2, torque along e1, axial force along e1. */
    const double *dirs[4] = {e3, e2, e1, e1};
    const double expect[4] = {P * LEN * LEN * LEN / (3 * E * izz), P * LEN * LEN * LEN / (3 * E * ixx),
                              T * LEN / (G * jb), P * LEN / (E * area)};
    const char *names[4] = {"tip load P L^3/(3 E I_zz)", "chordwise tip load P L^3/(3 E I_xx)", "tip twist T L/(G J)",
                            "axial P L/(E A)"};
    for (int c = 0; c < 4; ++c) {
        memset(load, 0, sizeof load);
        for (int k = 0; k < 3; ++k) load[tip + (c == 2 ? 3 : 0) + k] = (c == 2 ? T : P) * dirs[c][k];
        CHECK(fem_wing_analyse(w, load, 0.0, 0.0, &r, err, sizeof err) == 0, err);
        const double got = dot(r.u + tip + (c == 2 ? 3 : 0), dirs[c]);
        snprintf(what, sizeof what, "%s: %s", tag, names[c]);
        CHECK_REL(got, expect[c], 1e-9, 0.0, what);
    }

    /* Uniform load q along e3 with work-equivalent nodal loads (interior moments cancel; the tip keeps
     * +q le^2/12 about e2 because th2 = -du3/ds). */
    const double q = 2.0e4;
    memset(load, 0, sizeof load);
    for (int i = 1; i < FEM_N_NODE; ++i)
        for (int k = 0; k < 3; ++k) load[6 * i + k] = (i == FEM_N_NODE - 1 ? 0.5 : 1.0) * q * le * e3[k];
    for (int k = 0; k < 3; ++k) load[tip + 3 + k] = q * le * le / 12.0 * e2[k];
    CHECK(fem_wing_analyse(w, load, 0.0, 0.0, &r, err, sizeof err) == 0, err);
    snprintf(what, sizeof what, "%s: uniform load q L^4/(8 E I)", tag);
    CHECK_REL(dot(r.u + tip, e3), q * LEN * LEN * LEN * LEN / (8 * E * izz), 1e-9, 0.0, what);
    /* Equilibrium: clamp reaction balances the total load (conservation, 1e-9 of q L). */
    double fsum[3] = {0, 0, 0};
    for (int i = 0; i < FEM_N_NODE; ++i)
        for (int k = 0; k < 3; ++k) fsum[k] += load[6 * i + k];
    for (int k = 0; k < 3; ++k) CHECK_ABS(r.reaction[k] + fsum[k], 0.0, 1e-9 * q * LEN, "reaction balances the load");

    /* Uniform bending moment M = -M0 about e2 (upper skin in compression): s = -M0 (h/2) / I_zz, tau = 0.
     * Patch criteria are the KS of 4 equal point values: g + ln(4)/rho. */
    const double m0 = 1.0e5, sf = 1.5, rho = def.ks_rho, bay = 0.1;
    memset(load, 0, sizeof load);
    for (int k = 0; k < 3; ++k) load[tip + 3 + k] = -m0 * e2[k];
    CHECK(fem_wing_analyse(w, load, 0.0, 0.0, &r, err, sizeof err) == 0, err);
    const double s = -m0 * (BH / 2) / izz, plate = M_PI * M_PI * E / (12 * (1 - NU * NU)) * (TS / bay) * (TS / bay);
    const double off = log(4.0) / rho;
    snprintf(what, sizeof what, "%s: panel compression buckling k = 4", tag);
    CHECK_REL(r.crit[FEM_NC_VM + 7 * FEM_N_SKIN + 1], sf * (-s) / (4 * plate) - 1 + off, 1e-9, 1.0, what);
    snprintf(what, sizeof what, "%s: von Mises of the upper skin", tag);
    CHECK_REL(r.crit[7 * FEM_N_WALL + 1], sf * fabs(s) / 420e6 - 1 + off, 1e-9, 1.0, what);
    const double s_e = M_PI * M_PI * E * (5.0 / 6.0) * AS / (0.6 * 0.6);
    snprintf(what, sizeof what, "%s: stringer Euler column (Z section, pinned, rib pitch)", tag);
    CHECK_REL(r.crit[FEM_NC_VM + FEM_NC_PANEL + 7 * FEM_N_SKIN + 0], sf * (-s) / s_e - 1 + off, 1e-9, 1.0, what);
    /* Lower skin in tension: the stringer criterion is negative. */
    CHECK(r.crit[FEM_NC_VM + FEM_NC_PANEL + 7 * FEM_N_SKIN + 4] < -1.0, "tension side stringers far from buckling");

    /* Pure torque: tau = T / (2 A_enc t) in the skins; panel criterion (SF tau / tau_cr)^2 - 1. */
    memset(load, 0, sizeof load);
    for (int k = 0; k < 3; ++k) load[tip + 3 + k] = T * e1[k];
    CHECK(fem_wing_analyse(w, load, 0.0, 0.0, &r, err, sizeof err) == 0, err);
    const double tau = T / (2 * BW * BH * TS), tcr = (5.34 + 4 * (bay / 0.6) * (bay / 0.6)) * plate;
    snprintf(what, sizeof what, "%s: panel shear buckling k_s = 5.34 + 4 (b/a)^2", tag);
    CHECK_REL(r.crit[FEM_NC_VM + 3 * FEM_N_SKIN + 2], (sf * tau / tcr) * (sf * tau / tcr) - 1 + off, 1e-9, 1.0, what);
    snprintf(what, sizeof what, "%s: von Mises in pure shear sqrt(3) tau", tag);
    CHECK_REL(r.crit[3 * FEM_N_WALL + FEM_W_FRONT], sf * sqrt(3.0) * T / (2 * BW * BH * TW) / 420e6 - 1 + off, 1e-9,
              1.0, what);
    fem_wing_free(&w);
}

/* Unequal webs (front 9 mm, rear 3 mm): the shear centre sits forward of the mid-box axis by xi_s (the
 * section's value; its closed form is checked in structure.section). A tip force P e3 at the node (the
 * reference axis) is a force through the shear centre plus the torque -xi_s P about e1:
 *   twist = -xi_s P L / (G J),  deflection of the shear-centre line = P L^3 / (3 E I_zz);
 * adding the torque +xi_s P e1 at the node makes the load pass through the shear centre: zero twist.
 * Tolerance 1e-9 (exact element, round-off only). */
static void run_offset(void)
{
    char err[256];
    const double dir[3] = {0.0, 1.0, 0.0};
    fem_wing_def def;
    make_def(&def, dir);
    fem_wing *w = fem_wing_create(&def, err, sizeof err);
    CHECK(w != NULL, err);
    if (!w) return;
    double x[FEM_NX];
    make_x(x);
    for (int e = 0; e < FEM_N_ELEM; ++e) {
        x[fem_x_index(e, FEM_W_FRONT)] = 9e-3;
        x[fem_x_index(e, FEM_W_REAR)] = 3e-3;
    }
    CHECK(fem_wing_set_design(w, x, err, sizeof err) == 0, err);
    const fem_props *p = fem_wing_props(w, 3);
    CHECK(p->xi_s > 0.05, "shear centre forward of the axis, toward the thick web");
    const int tip = 6 * (FEM_N_NODE - 1);
    const double P = 1e5;
    double load[FEM_N_DOF] = {0};
    fem_result r;
    load[tip + 2] = P; /* e3 = +z, e2 = -x, e1 = +y for this axis */
    CHECK(fem_wing_analyse(w, load, 0.0, 0.0, &r, err, sizeof err) == 0, err);
    CHECK_REL(r.u[tip + 4], -p->xi_s * P * LEN / (G * p->j), 1e-9, 0.0, "offset load: twist -xi_s P L/(G J)");
    CHECK_REL(r.u[tip + 2] + p->xi_s * r.u[tip + 4], P * LEN * LEN * LEN / (3 * E * p->i_zz), 1e-9, 0.0,
              "offset load: shear-centre line deflection P L^3/(3 E I)");
    load[tip + 4] = p->xi_s * P;
    CHECK(fem_wing_analyse(w, load, 0.0, 0.0, &r, err, sizeof err) == 0, err);
    CHECK_ABS(r.u[tip + 4], 0.0, 1e-9 * p->xi_s * P * LEN / (G * p->j), "load through the shear centre: no twist");
    fem_wing_free(&w);
}

int main(void)
{
    run_offset();
    const double straight[3] = {0.0, 1.0, 0.0};
    const double sw = 25.0 * M_PI / 180.0, dh = 5.0 * M_PI / 180.0;
    const double swept[3] = {sin(sw) * cos(dh), cos(sw) * cos(dh), sin(dh)};
    run(straight, "straight");
    run(swept, "swept 25 deg, dihedral 5 deg");
    return test_summary();
}
