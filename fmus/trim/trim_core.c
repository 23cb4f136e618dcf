/* trim_core.c: mass and balance, normal-force and pitching-moment residuals, thrust required (trim_core.h).
 *
 * Equations: see trim_core.h. Partials are the analytic derivatives of those closed forms:
 *   m:      dm/dP = 1, dm/dF = 1, dm/dm_wing = 2
 *   CG:     x_cg = S_x / m  =>  dx_cg = (dS_x - x_cg dm) / m, with dS_x/dP = x_pay,
 *           dS_x/dF = 2 x_wt dfw/dF + x_ct dfc/dF, dS_x/dm_wing = 2 x_wing (z likewise)
 *   R_n:    dR/dL = 1, dR/dT = sin(a + tau), dR/da = T cos(a + tau), dR/dn_z = -m g, dR/dmass = -n_z g dm
 *   T_req:  dT/dD = 1/c, dT/dgamma = m g cos(gamma)/c, dT/da_x = m/c, dT/da = T_req tan(a + tau),
 *           dT/dmass = (g sin gamma + a_x)/c dm,  c = cos(a + tau)
 *   M_cg:   linear in M_ref, L, D, T; d/dalpha through F_a(alpha); d/dx_cg = F_z,a + T sin tau,
 *           d/dz_cg = -(F_x,a - T cos tau), chained to the mass inputs through the CG partials.
 *
 * Default parameters (trim_params_a320), sources:
 *   m_owe_ref 42,100 kg: SPEC.md Table 1 (OWE). x_owe at 25 % MAC, x_payload at 27 % MAC (A320.md), the
 *   MAC from the planform (pf_x_mac: compound-wing method, leading edge x = 16.164 m, 4.179 m).
 *   z_owe = 0 m: on the fuselage axis. Assumption: no public vertical CG of the A320 OWE; a vertical CG
 *     offset dz changes M_cg by about dz (T - D), a few kN m in cruise.
 *   x_pay = 15.29 + 0.27 * 4.18 m (27 % MAC, A320.md); z_pay = -0.3 m: assumption, passengers above the
 *     cabin floor (about +0.2 m) and bags and cargo in the lower hold (about -1.2 m), by mass roughly 2:1.
 *   centre tank 6,718 kg at x = 15.8 m (A320.md); z_ct = -1.20 m, the wing chord plane at the centreline
 *     (A320.md section table): the centre tank is the centre wing box, symmetric about the chord plane.
 *   wing tanks 5,980 kg per side, y 1.98 to 13.5 m between the spars (A320.md); CG = box volume centroid
 *     (trim_box_centroid) of the shared planform. Only the centroid uses the volume; the capacity is the
 *     given mass: the box between the spars over that span holds 10.2 m^3 (8,016 kg at 785 kg/m^3), so
 *     the 5,980 kg (7.62 m^3) tank is 75 % of it, plausible after ribs, stringers, systems and expansion
 *     space. Weighting by local box area assumes the fuel fills the tank uniformly along the span at
 *     every fuel level (a partial fill is not modelled inboard-first).
 *   fuel density 785 kg/m^3 (A320.md), informative.
 *   m_wing_half_ref 2,859.51 kg: the `mass` output of Structure.fmu for its fully-stressed initial design
 *     (fem_a320_initial_design, evaluated 2026-12-15), so that OWE is 42,100 kg for the initial design.
 *     Plausibility: an A320-class wing weighs about 8,800 kg (about 11 % of MTOW, class-II statistics such
 *     as Torenbeek's), of which the box structure is roughly 60-70 %. If the structure unit's initial
 *     sizing changes, the case must set this parameter to its new value; only differences from it enter
 *     the mass.
 *   x_wing, z_wing: box volume centroid from the side of body (1.98 m) to the tip.
 *   thrust point x = 11.3, z = -2.2 m (A320.md); tilt 0 (engine axis parallel to the body x axis).
 *   moment reference x = 16.34, z = 0 (A320.md); g = 9.80665 m/s^2 (standard gravity).
 */
#include "trim_core.h"

#include <math.h>
#include <stdio.h>

void trim_box_centroid(const pf_wing *w, double y0, double y1, double *x, double *y, double *z, double *vol)
{
    /* The integrands are polynomials in y on each linear piece: A(y) is degree 4 (spar gap linear, t/c
     * linear, c^2 quadratic), A x degree 6: 4-point Gauss-Legendre (exact to degree 7) per piece. */
    static const double gx[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                 0.8611363115940526};
    static const double gw[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                 0.3478548451374538};
    double cuts[PF_N_WSEC + 1];
    int nc = 0;
    cuts[nc++] = y0;
    for (int k = 0; k < PF_N_WSEC; ++k)
        if (w->sec[k].y > y0 && w->sec[k].y < y1) cuts[nc++] = w->sec[k].y;
    cuts[nc++] = y1;
    double V = 0.0, VX = 0.0, VY = 0.0, VZ = 0.0;
    for (int k = 0; k + 1 < nc; ++k) {
        const double a = cuts[k], b = cuts[k + 1];
        for (int q = 0; q < 4; ++q) {
            const double yq = 0.5 * (a + b) + 0.5 * (b - a) * gx[q], wq = 0.5 * (b - a) * gw[q];
            pf_section s;
            pf_wing_at(w, yq, &s);
            const double A = (s.rear_spar - s.front_spar) * s.chord * s.tc * s.chord;
            const double xm = s.x_le + 0.5 * (s.front_spar + s.rear_spar) * s.chord;
            V += wq * A;
            VX += wq * A * xm;
            VY += wq * A * yq;
            VZ += wq * A * s.z;
        }
    }
    if (x) *x = VX / V;
    if (y) *y = VY / V;
    if (z) *z = VZ / V;
    if (vol) *vol = V;
}

void trim_params_a320(trim_params *p)
{
    pf_aircraft ac;
    pf_a320(&ac);
    p->m_owe_ref = 42100.0;
    p->x_owe = pf_x_mac(&ac, 0.25); /* A320.md: OWE CG at 25 % MAC */
    p->z_owe = 0.0;
    p->x_pay = pf_x_mac(&ac, 0.27); /* A320.md: payload CG at 27 % MAC */
    p->z_pay = -0.3;
    p->m_ct_max = 6718.0;
    p->x_ct = 15.8;
    p->z_ct = -1.20;
    p->m_wt_max = 5980.0;
    trim_box_centroid(&ac.wing, 1.98, 13.5, &p->x_wt, &p->y_wt, &p->z_wt, NULL);
    p->rho_fuel = 785.0;
    p->m_wing_half_ref = 2859.51;
    trim_box_centroid(&ac.wing, ac.wing.y_sob, ac.wing.sec[PF_N_WSEC - 1].y, &p->x_wing, NULL, &p->z_wing, NULL);
    p->x_thrust = 11.3;
    p->z_thrust = -2.2;
    p->tilt = 0.0;
    p->x_ref = ac.x_ref;
    p->z_ref = ac.z_ref;
    p->g = 9.80665;
}

static const char *const trim_in_names[TRIM_N_IN] = {"lift", "drag", "m_ref", "thrust", "alpha", "payload",
                                                     "fuel", "m_wing_half", "gamma", "accel", "nz"};
static const char *const trim_out_names[TRIM_N_OUT] = {"m_total", "x_cg", "z_cg", "residual_normal",
                                                       "residual_moment", "thrust_required", "fuel_wing",
                                                       "fuel_centre"};

const char *trim_input_name(int i) { return (i >= 0 && i < TRIM_N_IN) ? trim_in_names[i] : "?"; }
const char *trim_output_name(int o) { return (o >= 0 && o < TRIM_N_OUT) ? trim_out_names[o] : "?"; }

/* Bit masks of the inputs each output depends on structurally. */
#define TRIM_BIT(i) (1u << (i))
#define TRIM_MASS_BITS (TRIM_BIT(TRIM_IN_PAYLOAD) | TRIM_BIT(TRIM_IN_FUEL) | TRIM_BIT(TRIM_IN_M_WING_HALF))
static const unsigned trim_dep[TRIM_N_OUT] = {
    [TRIM_OUT_M_TOTAL] = TRIM_MASS_BITS,
    [TRIM_OUT_X_CG] = TRIM_MASS_BITS,
    [TRIM_OUT_Z_CG] = TRIM_MASS_BITS,
    [TRIM_OUT_RES_NORMAL] = TRIM_MASS_BITS | TRIM_BIT(TRIM_IN_LIFT) | TRIM_BIT(TRIM_IN_THRUST) |
                            TRIM_BIT(TRIM_IN_ALPHA) | TRIM_BIT(TRIM_IN_NZ),
    [TRIM_OUT_RES_MOMENT] = TRIM_MASS_BITS | TRIM_BIT(TRIM_IN_LIFT) | TRIM_BIT(TRIM_IN_DRAG) |
                            TRIM_BIT(TRIM_IN_M_REF) | TRIM_BIT(TRIM_IN_THRUST) | TRIM_BIT(TRIM_IN_ALPHA),
    [TRIM_OUT_THRUST_REQUIRED] = TRIM_MASS_BITS | TRIM_BIT(TRIM_IN_DRAG) | TRIM_BIT(TRIM_IN_ALPHA) |
                                 TRIM_BIT(TRIM_IN_GAMMA) | TRIM_BIT(TRIM_IN_ACCEL),
    [TRIM_OUT_FUEL_WING] = TRIM_BIT(TRIM_IN_FUEL),
    [TRIM_OUT_FUEL_CENTRE] = TRIM_BIT(TRIM_IN_FUEL),
};

int trim_depends(int o, int i)
{
    if (o < 0 || o >= TRIM_N_OUT || i < 0 || i >= TRIM_N_IN) return 0;
    return (trim_dep[o] & TRIM_BIT(i)) != 0;
}

static int trim_fail(char *err, size_t n, const char *fmt, const char *what, double v)
{
    if (err && n) snprintf(err, n, fmt, what, v);
    return -1;
}

int trim_eval(const trim_params *p, const double in[TRIM_N_IN], double out[TRIM_N_OUT],
              double jac[TRIM_N_OUT][TRIM_N_IN], char *err, size_t err_len)
{
    for (int i = 0; i < TRIM_N_IN; ++i)
        if (!isfinite(in[i])) return trim_fail(err, err_len, "trim: input %s = %g is not finite", trim_in_names[i], in[i]);
    const double L = in[TRIM_IN_LIFT], D = in[TRIM_IN_DRAG], Mref = in[TRIM_IN_M_REF];
    const double T = in[TRIM_IN_THRUST], alpha = in[TRIM_IN_ALPHA], P = in[TRIM_IN_PAYLOAD];
    const double F = in[TRIM_IN_FUEL], mw = in[TRIM_IN_M_WING_HALF], gam = in[TRIM_IN_GAMMA];
    const double ax = in[TRIM_IN_ACCEL], nz = in[TRIM_IN_NZ];
    const double W2 = 2.0 * p->m_wt_max, F_max = W2 + p->m_ct_max;
    if (P < 0.0) return trim_fail(err, err_len, "trim: %s = %g kg must be >= 0", "payload", P);
    if (F < 0.0 || F > F_max * (1.0 + 1e-12))
        return trim_fail(err, err_len, "trim: %s = %g kg must be in [0, tank capacity]", "fuel", F);
    if (mw < 0.0) return trim_fail(err, err_len, "trim: %s = %g kg must be >= 0", "m_wing_half", mw);
    const double at = alpha + p->tilt, sat = sin(at), cat = cos(at);
    if (!(cat > 1e-6))
        return trim_fail(err, err_len, "trim: %s = %g rad puts the thrust line normal to the path", "alpha + tilt", at);

    /* Fuel split; F == 2W belongs to the wing branch (its derivative is the one reported there). */
    const int wing_branch = F <= W2;
    const double fw = wing_branch ? 0.5 * F : p->m_wt_max;
    const double fc = wing_branch ? 0.0 : F - W2;
    const double dfw = wing_branch ? 0.5 : 0.0, dfc = wing_branch ? 0.0 : 1.0;

    /* Mass and first moments. */
    const double dmw = 2.0 * (mw - p->m_wing_half_ref);
    const double m = p->m_owe_ref + dmw + P + F;
    if (!(m > 0.0)) return trim_fail(err, err_len, "trim: %s = %g kg must be > 0", "total mass", m);
    const double Sx = p->m_owe_ref * p->x_owe + dmw * p->x_wing + P * p->x_pay + 2.0 * fw * p->x_wt + fc * p->x_ct;
    const double Sz = p->m_owe_ref * p->z_owe + dmw * p->z_wing + P * p->z_pay + 2.0 * fw * p->z_wt + fc * p->z_ct;
    const double xcg = Sx / m, zcg = Sz / m;

    /* Forces in body axes. */
    const double sa = sin(alpha), ca = cos(alpha), st = sin(p->tilt), ct = cos(p->tilt);
    const double Fxa = -L * sa + D * ca, Fza = L * ca + D * sa;
    const double Fxt = -T * ct, Fzt = T * st;
    const double g = p->g, sg = sin(gam), cg = cos(gam);

    const double Rn = L + T * sat - nz * m * g;
    const double Treq = (D + m * g * sg + m * ax) / cat;
    const double Mcg = Mref + (p->z_ref - zcg) * Fxa - (p->x_ref - xcg) * Fza + (p->z_thrust - zcg) * Fxt -
                       (p->x_thrust - xcg) * Fzt;

    out[TRIM_OUT_M_TOTAL] = m;
    out[TRIM_OUT_X_CG] = xcg;
    out[TRIM_OUT_Z_CG] = zcg;
    out[TRIM_OUT_RES_NORMAL] = Rn;
    out[TRIM_OUT_RES_MOMENT] = Mcg;
    out[TRIM_OUT_THRUST_REQUIRED] = Treq;
    out[TRIM_OUT_FUEL_WING] = fw;
    out[TRIM_OUT_FUEL_CENTRE] = fc;
    if (!jac) return 0;

    for (int o = 0; o < TRIM_N_OUT; ++o)
        for (int i = 0; i < TRIM_N_IN; ++i) jac[o][i] = 0.0;

    /* Mass-input partials of m, x_cg, z_cg: index k over payload, fuel, m_wing_half. */
    const int mi[3] = {TRIM_IN_PAYLOAD, TRIM_IN_FUEL, TRIM_IN_M_WING_HALF};
    const double dm[3] = {1.0, 1.0, 2.0};
    const double dSx[3] = {p->x_pay, 2.0 * p->x_wt * dfw + p->x_ct * dfc, 2.0 * p->x_wing};
    const double dSz[3] = {p->z_pay, 2.0 * p->z_wt * dfw + p->z_ct * dfc, 2.0 * p->z_wing};
    const double dM_dxcg = Fza + Fzt, dM_dzcg = -(Fxa + Fxt);
    for (int k = 0; k < 3; ++k) {
        const int i = mi[k];
        const double dx = (dSx[k] - xcg * dm[k]) / m, dz = (dSz[k] - zcg * dm[k]) / m;
        jac[TRIM_OUT_M_TOTAL][i] = dm[k];
        jac[TRIM_OUT_X_CG][i] = dx;
        jac[TRIM_OUT_Z_CG][i] = dz;
        jac[TRIM_OUT_RES_NORMAL][i] = -nz * g * dm[k];
        jac[TRIM_OUT_THRUST_REQUIRED][i] = (g * sg + ax) / cat * dm[k];
        jac[TRIM_OUT_RES_MOMENT][i] = dM_dxcg * dx + dM_dzcg * dz;
    }
    jac[TRIM_OUT_FUEL_WING][TRIM_IN_FUEL] = dfw;
    jac[TRIM_OUT_FUEL_CENTRE][TRIM_IN_FUEL] = dfc;

    jac[TRIM_OUT_RES_NORMAL][TRIM_IN_LIFT] = 1.0;
    jac[TRIM_OUT_RES_NORMAL][TRIM_IN_THRUST] = sat;
    jac[TRIM_OUT_RES_NORMAL][TRIM_IN_ALPHA] = T * cat;
    jac[TRIM_OUT_RES_NORMAL][TRIM_IN_NZ] = -m * g;

    jac[TRIM_OUT_THRUST_REQUIRED][TRIM_IN_DRAG] = 1.0 / cat;
    jac[TRIM_OUT_THRUST_REQUIRED][TRIM_IN_ALPHA] = Treq * sat / cat;
    jac[TRIM_OUT_THRUST_REQUIRED][TRIM_IN_GAMMA] = m * g * cg / cat;
    jac[TRIM_OUT_THRUST_REQUIRED][TRIM_IN_ACCEL] = m / cat;

    const double ex = p->x_ref - xcg, ez = p->z_ref - zcg;
    jac[TRIM_OUT_RES_MOMENT][TRIM_IN_M_REF] = 1.0;
    jac[TRIM_OUT_RES_MOMENT][TRIM_IN_LIFT] = -ez * sa - ex * ca;
    jac[TRIM_OUT_RES_MOMENT][TRIM_IN_DRAG] = ez * ca - ex * sa;
    jac[TRIM_OUT_RES_MOMENT][TRIM_IN_THRUST] = -(p->z_thrust - zcg) * ct - (p->x_thrust - xcg) * st;
    /* dF_x,a/da = -L ca - D sa = -F_z,a; dF_z,a/da = -L sa + D ca = F_x,a. */
    jac[TRIM_OUT_RES_MOMENT][TRIM_IN_ALPHA] = -ez * Fza - ex * Fxa;
    return 0;
}
