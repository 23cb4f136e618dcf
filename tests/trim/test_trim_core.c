/* test_trim_core.c: Trim core against hand-computed trimmed states, a fuel-burn CG hand calculation,
 * mass conservation, an independent tank-centroid integration and central differences.
 */
#include <math.h>
#include <string.h>

#include "planform.h"
#include "test_util.h"
#include "trim_core.h"
#include "trim_random_inputs.h"

/* Independent tank centroid: composite Simpson over pf_wing_at on each linear piece (n intervals),
 * written from the definition A(y) = (rs - fs) c^2 t/c, x = x_le + (fs + rs)/2 c, z = z_le. */
static void simpson_box(const pf_wing *w, double y0, double y1, double *x, double *z, double *vol)
{
    const double cuts[3] = {y0, w->sec[1].y, y1};
    double V = 0, VX = 0, VZ = 0;
    for (int k = 0; k < 2; ++k) {
        const int n = 2000;
        const double a = cuts[k], b = cuts[k + 1], h = (b - a) / n;
        for (int j = 0; j <= n; ++j) {
            const double y = a + j * h, wq = h / 3.0 * ((j == 0 || j == n) ? 1.0 : (j % 2 ? 4.0 : 2.0));
            pf_section s;
            pf_wing_at(w, y, &s);
            const double A = (s.rear_spar - s.front_spar) * s.chord * s.chord * s.tc;
            V += wq * A;
            VX += wq * A * (s.x_le + 0.5 * (s.front_spar + s.rear_spar) * s.chord);
            VZ += wq * A * s.z;
        }
    }
    *x = VX / V;
    *z = VZ / V;
    *vol = V;
}

static void base_inputs(double in[TRIM_N_IN])
{
    memset(in, 0, sizeof(double) * TRIM_N_IN);
    in[TRIM_IN_NZ] = 1.0;
    in[TRIM_IN_M_WING_HALF] = 3000.0;
}

static void test_centroid(const trim_params *p)
{
    pf_aircraft ac;
    pf_a320(&ac);
    double x, z, V;
    simpson_box(&ac.wing, 1.98, 13.5, &x, &z, &V);
    /* Simpson with 2000 intervals on degree <= 6 polynomials: error ~ (h/L)^4 ~ 1e-13, so 1e-11. */
    CHECK_REL(p->x_wt, x, 1e-11, 0.0, "wing tank centroid x (Gauss vs Simpson)");
    CHECK_REL(p->z_wt, z, 1e-11, 1.0, "wing tank centroid z");
    /* Physical plausibility: the tank is in the box, so its CG lies between the spars at the kink-ish
     * span and the fuel (5,980 kg / 785 kg/m^3 = 7.62 m^3) fits in the box volume between the spars. */
    CHECK(V * p->rho_fuel >= p->m_wt_max, "wing tank fuel fits in the box between the spars");
    CHECK(p->x_wt > 15.29 && p->x_wt < 20.0, "wing tank x centroid aft of x = 15.29 m (the box's front spar region)");
    simpson_box(&ac.wing, ac.wing.y_sob, ac.wing.sec[2].y, &x, &z, &V);
    CHECK_REL(p->x_wing, x, 1e-11, 0.0, "wing box centroid x");
    CHECK_REL(p->z_wing, z, 1e-11, 1.0, "wing box centroid z");
}

/* State 1, by hand (A320.md numbers). Zero fuel, payload 20,000 kg, initial wing, alpha = gamma = 0,
 * level unaccelerated flight (n_z = 1), D = T = 30,000 N.
 *   m    = 42,100 + 20,000                          = 62,100 kg
 *   S_x  = 42,100 * 16.335 + 20,000 * 16.4186        = 687,703.5 + 328,372 = 1,016,075.5 kg m
 *   x_cg = 1,016,075.5 / 62,100                      = 16.3619243156 m
 *   z_cg = 20,000 * (-0.3) / 62,100                  = -0.0966183575 m
 *   L    = m g = 62,100 * 9.80665                    = 608,992.965 N    (R_n = 0)
 *   T_req = D = 30,000 N
 *   M_cg = M_ref + (0 - z_cg) D - (16.34 - x_cg) L + (-2.2 - z_cg)(-T)
 *        = M_ref + D * 2.2 (z_cg cancels since T = D) + (x_cg - 16.34) L
 *        = M_ref + 66,000 + 0.0219243156 * 608,992.965 = M_ref + 66,000 + 13,351.754
 *   so M_ref = -79,351.754 N m trims it. */
static void test_hand_state1(const trim_params *p)
{
    double in[TRIM_N_IN], out[TRIM_N_OUT];
    base_inputs(in);
    const double m = 62100.0, xcg = 1016075.5 / 62100.0, zcg = -6000.0 / 62100.0, L = 62100.0 * 9.80665;
    in[TRIM_IN_LIFT] = L;
    in[TRIM_IN_DRAG] = 30000.0;
    in[TRIM_IN_THRUST] = 30000.0;
    in[TRIM_IN_PAYLOAD] = 20000.0;
    in[TRIM_IN_M_REF] = -(30000.0 * 2.2 + (xcg - 16.34) * L);
    CHECK(trim_eval(p, in, out, NULL, NULL, 0) == 0, "state 1 evaluates");
    /* the hand values, 1e-12 (pure rounding: a handful of operations) */
    CHECK_REL(out[TRIM_OUT_M_TOTAL], m, 1e-15, 0.0, "state 1 mass");
    CHECK_REL(out[TRIM_OUT_X_CG], xcg, 1e-12, 0.0, "state 1 x_cg");
    CHECK_REL(out[TRIM_OUT_Z_CG], zcg, 1e-12, 0.0, "state 1 z_cg");
    CHECK_ABS(out[TRIM_OUT_X_CG], 16.3619243156, 1e-10, "state 1 x_cg, hand digits");
    CHECK_ABS(in[TRIM_IN_M_REF], -79351.754, 1e-3, "state 1 M_ref, hand digits");
    /* residuals zero to 1e-9 relative to the weight (N) and to weight x MAC (N m) */
    CHECK_ABS(out[TRIM_OUT_RES_NORMAL], 0.0, 1e-9 * L, "state 1 R_n = 0");
    CHECK_ABS(out[TRIM_OUT_RES_MOMENT], 0.0, 1e-9 * L * 4.18, "state 1 M_cg = 0");
    CHECK_REL(out[TRIM_OUT_THRUST_REQUIRED], 30000.0, 1e-12, 0.0, "state 1 T_req = D");
}

/* State 2: climbing, accelerating, with wing fuel and a heavier wing, alpha 0.04, gamma 0.03, tilt 0.02.
 * Built from the vector force balance (independent of R_n / T_req formulas): with pitch theta = a + g,
 * weight in body axes m g (sin theta, 0, -cos theta); path direction p = (-cos a, 0, -sin a);
 * equilibrium L l + D d + T t + W = m a_x p. The x, z components give T and L; then M_ref is minus the
 * y-moment (r x F)_y = z F_x - x F_z of L, D at the reference point and T at the thrust point about the
 * CG, the CG taken from the sum of parts with the Simpson tank centroid. */
static void test_hand_state2(trim_params p)
{
    p.tilt = 0.02;
    pf_aircraft ac;
    pf_a320(&ac);
    double xw, zw, V, xb, zb;
    simpson_box(&ac.wing, 1.98, 13.5, &xw, &zw, &V);
    simpson_box(&ac.wing, ac.wing.y_sob, ac.wing.sec[2].y, &xb, &zb, &V);
    const double P = 15000.0, F = 9000.0, mw = 3100.0, a = 0.04, gm = 0.03, ax = 0.2, D = 42000.0;
    const double m = 42100.0 + 2.0 * 100.0 + P + F;
    const double xcg = (42100.0 * 16.335 + 200.0 * xb + P * 16.4186 + F * xw) / m;
    const double zcg = (200.0 * zb + P * -0.3 + F * zw) / m;
    const double g = 9.80665, th = a + gm;
    const double l[2] = {-sin(a), cos(a)}, d[2] = {cos(a), sin(a)}, t[2] = {-cos(p.tilt), sin(p.tilt)};
    const double Wv[2] = {m * g * sin(th), -m * g * cos(th)}, pv[2] = {-cos(a), -sin(a)};
    /* Solve [l t] [L T]^T = m a_x p - D d - W (2x2, Cramer). */
    const double r0 = m * ax * pv[0] - D * d[0] - Wv[0], r1 = m * ax * pv[1] - D * d[1] - Wv[1];
    const double det = l[0] * t[1] - t[0] * l[1];
    const double L = (r0 * t[1] - t[0] * r1) / det, T = (l[0] * r1 - r0 * l[1]) / det;
    const double Fa[2] = {L * l[0] + D * d[0], L * l[1] + D * d[1]}, Ft[2] = {T * t[0], T * t[1]};
    const double My = (0.0 - zcg) * Fa[0] - (16.34 - xcg) * Fa[1] + (-2.2 - zcg) * Ft[0] - (11.3 - xcg) * Ft[1];

    double in[TRIM_N_IN], out[TRIM_N_OUT];
    in[TRIM_IN_LIFT] = L;
    in[TRIM_IN_DRAG] = D;
    in[TRIM_IN_M_REF] = -My;
    in[TRIM_IN_THRUST] = T;
    in[TRIM_IN_ALPHA] = a;
    in[TRIM_IN_PAYLOAD] = P;
    in[TRIM_IN_FUEL] = F;
    in[TRIM_IN_M_WING_HALF] = mw;
    in[TRIM_IN_GAMMA] = gm;
    in[TRIM_IN_ACCEL] = ax;
    in[TRIM_IN_NZ] = cos(gm); /* steady (no path curvature): n_z = cos gamma */
    CHECK(trim_eval(&p, in, out, NULL, NULL, 0) == 0, "state 2 evaluates");
    CHECK_REL(out[TRIM_OUT_M_TOTAL], m, 1e-15, 0.0, "state 2 mass");
    /* CG: Simpson vs Gauss centroid differ by ~1e-13 relative; 1e-11 */
    CHECK_REL(out[TRIM_OUT_X_CG], xcg, 1e-11, 0.0, "state 2 x_cg");
    CHECK_ABS(out[TRIM_OUT_Z_CG], zcg, 1e-11, "state 2 z_cg");
    CHECK_ABS(out[TRIM_OUT_RES_NORMAL], 0.0, 1e-9 * m * g, "state 2 R_n = 0");
    CHECK_ABS(out[TRIM_OUT_RES_MOMENT], 0.0, 1e-9 * m * g * 4.18, "state 2 M_cg = 0");
    CHECK_REL(out[TRIM_OUT_THRUST_REQUIRED], T, 1e-9, 0.0, "state 2 T_req = T of the vector balance");
    CHECK_ABS(out[TRIM_OUT_FUEL_WING], 4500.0, 0.0, "state 2 fuel split: 9,000 kg all in the wing tanks");
    CHECK_ABS(out[TRIM_OUT_FUEL_CENTRE], 0.0, 0.0, "state 2 centre tank empty");
    /* A pull-up: n_z = 2.5 with the same forces leaves R_n = -(2.5 - cos gamma) m g exactly. */
    in[TRIM_IN_NZ] = 2.5;
    trim_eval(&p, in, out, NULL, NULL, 0);
    CHECK_REL(out[TRIM_OUT_RES_NORMAL], -(2.5 - cos(gm)) * m * g, 1e-9, 0.0, "pull-up normal residual");
}

/* Burning 2,000 kg from the centre tank at MTOW (payload 16,222 kg, full fuel 18,678 kg):
 * m1 = 42,100 + 16,222 + 18,678 = 77,000 kg, m2 = 75,000 kg; the burnt fuel sat at x = 15.8, z = -1.2:
 *   x2 = (m1 x1 - 2,000 * 15.8) / m2,  z2 = (m1 z1 + 2,000 * 1.2) / m2
 * and the wing tanks stay full (5,980 kg each), the centre tank goes 6,718 -> 4,718 kg. x1 itself is
 * checked against the sum of parts with the Simpson centroid. */
static void test_fuel_burn(const trim_params *p)
{
    pf_aircraft ac;
    pf_a320(&ac);
    double xw, zw, V;
    simpson_box(&ac.wing, 1.98, 13.5, &xw, &zw, &V);
    double in[TRIM_N_IN], o1[TRIM_N_OUT], o2[TRIM_N_OUT];
    base_inputs(in);
    in[TRIM_IN_PAYLOAD] = 16222.0;
    in[TRIM_IN_FUEL] = 18678.0;
    trim_eval(p, in, o1, NULL, NULL, 0);
    in[TRIM_IN_FUEL] = 16678.0;
    trim_eval(p, in, o2, NULL, NULL, 0);
    const double x1 = (42100.0 * 16.335 + 16222.0 * 16.4186 + 11960.0 * xw + 6718.0 * 15.8) / 77000.0;
    CHECK_REL(o1[TRIM_OUT_M_TOTAL], 77000.0, 1e-15, 0.0, "MTOW");
    CHECK_REL(o1[TRIM_OUT_X_CG], x1, 1e-11, 0.0, "x_cg at MTOW, sum of parts");
    CHECK_REL(o2[TRIM_OUT_M_TOTAL], 75000.0, 1e-15, 0.0, "mass after the burn");
    /* a few roundings on ~1e6 kg m: 1e-13 */
    CHECK_REL(o2[TRIM_OUT_X_CG], (77000.0 * o1[TRIM_OUT_X_CG] - 2000.0 * 15.8) / 75000.0, 1e-13, 0.0,
              "x_cg after burning 2,000 kg from the centre tank");
    CHECK_ABS(o2[TRIM_OUT_Z_CG], (77000.0 * o1[TRIM_OUT_Z_CG] + 2000.0 * 1.2) / 75000.0, 1e-13,
              "z_cg after burning 2,000 kg from the centre tank");
    CHECK_ABS(o1[TRIM_OUT_FUEL_CENTRE] - o2[TRIM_OUT_FUEL_CENTRE], 2000.0, 1e-9, "centre tank burnt 2,000 kg");
    CHECK(o1[TRIM_OUT_FUEL_WING] == 5980.0 && o2[TRIM_OUT_FUEL_WING] == 5980.0, "wing tanks stay full");
    /* Burning 1,000 kg from the wing tanks (fuel 5,000 -> 4,000 kg, all in the wings, 500 kg per side). */
    in[TRIM_IN_FUEL] = 5000.0;
    trim_eval(p, in, o1, NULL, NULL, 0);
    in[TRIM_IN_FUEL] = 4000.0;
    trim_eval(p, in, o2, NULL, NULL, 0);
    CHECK_REL(o2[TRIM_OUT_X_CG], (o1[TRIM_OUT_M_TOTAL] * o1[TRIM_OUT_X_CG] - 1000.0 * xw) / o2[TRIM_OUT_M_TOTAL],
              1e-12, 0.0, "x_cg after burning 1,000 kg from the wing tanks");
    CHECK_ABS(o1[TRIM_OUT_FUEL_WING] - o2[TRIM_OUT_FUEL_WING], 500.0, 1e-12, "500 kg per side");
}

/* Mass conservation: total = OWE (with the wing change) + payload + fuel; wing + centre = fuel. */
static void test_conservation(const trim_params *p)
{
    unsigned long long seed = 77;
    for (int k = 0; k < 200; ++k) {
        double in[TRIM_N_IN], out[TRIM_N_OUT];
        base_inputs(in);
        in[TRIM_IN_PAYLOAD] = 10000.0 * (1.0 + test_rand(&seed));
        in[TRIM_IN_FUEL] = 9339.0 * (1.0 + test_rand(&seed));
        in[TRIM_IN_M_WING_HALF] = 3000.0 + 500.0 * test_rand(&seed);
        CHECK(trim_eval(p, in, out, NULL, NULL, 0) == 0, "random mass state evaluates");
        const double owe = 42100.0 + 2.0 * (in[TRIM_IN_M_WING_HALF] - 3000.0);
        /* sums of ~1e5 kg: a few ulps, 1e-14 */
        CHECK_REL(out[TRIM_OUT_M_TOTAL], owe + in[TRIM_IN_PAYLOAD] + in[TRIM_IN_FUEL], 1e-14, 0.0, "mass = sum of parts");
        CHECK_REL(2.0 * out[TRIM_OUT_FUEL_WING] + out[TRIM_OUT_FUEL_CENTRE], in[TRIM_IN_FUEL], 1e-14, 1.0, "fuel split conserves fuel");
        CHECK(out[TRIM_OUT_FUEL_WING] <= 5980.0 && out[TRIM_OUT_FUEL_CENTRE] <= 6718.0, "tanks within capacity");
        CHECK(out[TRIM_OUT_FUEL_CENTRE] == 0.0 || out[TRIM_OUT_FUEL_WING] == 5980.0, "wing tanks fill first");
    }
}


/* Central differences, steps chosen per input so that truncation (relative (h/scale)^2) and rounding
 * (eps |f| / (h |f'|)) both stay below 1e-8: 1 N on forces of ~1e5 N, 1 N m, 1e-6 rad, 1 kg on masses
 * of ~6e4 kg (the CG partials are ~1e-6 m/kg, cancel when a part sits near the CG: measured worst ~3e-8), 1e-6 rad,
 * 1e-6 m/s^2, 1e-6 on n_z. Tolerance 1e-7 relative with a floor of 1e-6 x (output scale / input
 * scale), far below any meaningful entry. Structurally zero pairs must be exactly zero both ways. */
static void test_derivatives(const trim_params *p)
{
    const double step[TRIM_N_IN] = {1.0, 1.0, 1.0, 1.0, 1e-6, 1.0, 1.0, 1.0, 1e-6, 1e-6, 1e-6};
    const double in_scale[TRIM_N_IN] = {1e6, 1e5, 1e5, 1e5, 1.0, 1e4, 1e4, 1e3, 1.0, 1.0, 1.0};
    const double out_scale[TRIM_N_OUT] = {1e5, 10.0, 1.0, 1e6, 1e6, 1e5, 1e4, 1e4};
    unsigned long long seed = 2024;
    double worst = 0.0;
    for (int k = 0; k < 50; ++k) {
        trim_params q = *p;
        q.tilt = 0.05 * test_rand(&seed);
        double in[TRIM_N_IN], out[TRIM_N_OUT], jac[TRIM_N_OUT][TRIM_N_IN];
        random_inputs(in, &seed);
        CHECK(trim_eval(&q, in, out, jac, NULL, 0) == 0, "random state evaluates");
        for (int i = 0; i < TRIM_N_IN; ++i) {
            double ip[TRIM_N_IN], im[TRIM_N_IN], op[TRIM_N_OUT], om[TRIM_N_OUT];
            memcpy(ip, in, sizeof ip);
            memcpy(im, in, sizeof im);
            ip[i] += step[i];
            im[i] -= step[i];
            trim_eval(&q, ip, op, NULL, NULL, 0);
            trim_eval(&q, im, om, NULL, NULL, 0);
            for (int o = 0; o < TRIM_N_OUT; ++o) {
                const double fd = (op[o] - om[o]) / (2.0 * step[i]);
                if (!trim_depends(o, i)) {
                    CHECK(jac[o][i] == 0.0 && fd == 0.0, "structurally zero partial is zero");
                    continue;
                }
                const double fl = 1e-6 * out_scale[o] / in_scale[i];
                const double e = fabs(jac[o][i] - fd) / fmax(fabs(fd), fl);
                if (e > worst) worst = e;
                CHECK_REL(jac[o][i], fd, 1e-7, fl, trim_output_name(o));
            }
        }
    }
    printf("worst relative derivative error vs central differences: %.3g\n", worst);

    /* The tank switch F = 2 W: the reported derivative is the wing branch's (left-sided). */
    double in[TRIM_N_IN], out[TRIM_N_OUT], jac[TRIM_N_OUT][TRIM_N_IN];
    base_inputs(in);
    in[TRIM_IN_FUEL] = 11960.0;
    trim_eval(p, in, out, jac, NULL, 0);
    CHECK(jac[TRIM_OUT_FUEL_WING][TRIM_IN_FUEL] == 0.5 && jac[TRIM_OUT_FUEL_CENTRE][TRIM_IN_FUEL] == 0.0,
          "switch: wing-branch derivative");
    double ol[TRIM_N_OUT];
    in[TRIM_IN_FUEL] = 11959.0;
    trim_eval(p, in, ol, NULL, NULL, 0);
    /* left difference of x_cg over 1 kg vs the analytic one-sided derivative: O(h/m) ~ 2e-5 relative */
    CHECK_REL(jac[TRIM_OUT_X_CG][TRIM_IN_FUEL], out[TRIM_OUT_X_CG] - ol[TRIM_OUT_X_CG], 1e-4, 0.0,
              "switch: x_cg derivative is the left-sided one");
}

/* Plausibility of the default data: the mass configurations of SPEC.md's load cases and the reference
 * mission start lie inside the A320's certified CG envelope, which public weight-and-balance data put
 * within about 15 % to 41 % MAC (the planform's MAC: 4.179 m from x = 16.164 m). A bound, not a value: it fails only if a
 * default CG or the tank centroid is badly wrong (e.g. a wing tank CG taken at the leading edge). */
static void test_cg_envelope(const trim_params *p)
{
    const struct {
        const char *what;
        double payload, fuel;
    } cfg[] = {{"MTOW with max payload (reference mission start)", 20000.0, 14900.0},
               {"MTOW with full fuel", 77000.0 - 42100.0 - 18678.0, 18678.0},
               {"zero fuel, max payload", 20000.0, 0.0},
               {"half fuel, max payload", 20000.0, 9339.0},
               {"OWE only", 0.0, 0.0},
               {"OWE + full fuel", 0.0, 18678.0}};
    for (size_t k = 0; k < sizeof cfg / sizeof cfg[0]; ++k) {
        double in[TRIM_N_IN], out[TRIM_N_OUT];
        base_inputs(in);
        in[TRIM_IN_PAYLOAD] = cfg[k].payload;
        in[TRIM_IN_FUEL] = cfg[k].fuel;
        trim_eval(p, in, out, NULL, NULL, 0);
        pf_aircraft ac;
        pf_a320(&ac);
        const double mac = 100.0 * pf_mac_fraction(&ac, out[TRIM_OUT_X_CG]);
        printf("  %-48s m %8.0f kg  x_cg %.3f m = %5.1f %% MAC  z_cg %+.3f m\n", cfg[k].what,
               out[TRIM_OUT_M_TOTAL], out[TRIM_OUT_X_CG], mac, out[TRIM_OUT_Z_CG]);
        CHECK(mac > 15.0 && mac < 41.0, "CG inside the A320 envelope (15..41 % MAC)");
    }
}

static void test_bad_arguments(const trim_params *p)
{
    double in[TRIM_N_IN], out[TRIM_N_OUT];
    char err[256];
    struct {
        int i;
        double v;
        const char *word;
    } bad[] = {{TRIM_IN_PAYLOAD, -1.0, "payload"},     {TRIM_IN_FUEL, 18679.0, "fuel"},
               {TRIM_IN_FUEL, -0.5, "fuel"},           {TRIM_IN_M_WING_HALF, -3.0, "m_wing_half"},
               {TRIM_IN_LIFT, NAN, "lift"},            {TRIM_IN_NZ, INFINITY, "nz"},
               {TRIM_IN_ALPHA, M_PI / 2.0, "alpha"},   {TRIM_IN_M_WING_HALF, -19000.0, "m_wing_half"}};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
        base_inputs(in);
        in[bad[k].i] = bad[k].v;
        for (int o = 0; o < TRIM_N_OUT; ++o) out[o] = -12345.0;
        err[0] = 0;
        CHECK(trim_eval(p, in, out, NULL, err, sizeof err) == -1, "bad input rejected");
        CHECK(strstr(err, bad[k].word) != NULL, "message names the input");
        CHECK(out[0] == -12345.0, "outputs untouched on error");
    }
    /* total mass <= 0 with legal parts: a negative wing-mass change larger than OWE */
    trim_params q = *p;
    q.m_wing_half_ref = 30000.0;
    base_inputs(in);
    CHECK(trim_eval(&q, in, out, NULL, err, sizeof err) == -1 && strstr(err, "total mass"), "total mass <= 0 rejected");
    CHECK(trim_eval(p, in, out, NULL, NULL, 0) == 0, "NULL error buffer is fine");
}

int main(void)
{
    trim_params p;
    trim_params_a320(&p);
    /* The hand calculations below are written for a reference half-wing mass of 3,000 kg (a test
     * choice; the default is the structure unit's initial design). */
    p.m_wing_half_ref = 3000.0;
    /* The defaults' CG and reference positions come from the planform's MAC (A320.md): 25 % MAC for OWE and
     * reference point, 27 % for the payload (exact: the same expression). */
    pf_aircraft ac;
    pf_a320(&ac);
    CHECK(p.x_owe == pf_x_mac(&ac, 0.25) && p.x_ref == ac.x_ref && p.x_pay == pf_x_mac(&ac, 0.27),
          "OWE CG, reference point and payload CG at 25 / 25 / 27 % of the planform's MAC");
    test_cg_envelope(&p);
    /* The hand states were worked out with the earlier A320.md positions x_owe = 15.29 + 0.25 x 4.18 = 16.335,
     * x_payload = 15.29 + 0.27 x 4.18 = 16.4186 and x_ref 16.34 m (test choices: they check the trim
     * equations, not the data; the same expressions keep the derivative sweep's points bit for bit) */
    p.x_owe = 15.29 + 0.25 * 4.18;
    p.x_pay = 15.29 + 0.27 * 4.18;
    p.x_ref = 16.34;
    printf("wing tank centroid x %.4f y %.4f z %.4f m; wing box centroid x %.4f z %.4f m\n", p.x_wt, p.y_wt,
           p.z_wt, p.x_wing, p.z_wing);
    test_centroid(&p);
    test_hand_state1(&p);
    test_hand_state2(p);
    test_fuel_burn(&p);
    test_conservation(&p);
    test_derivatives(&p);
    test_bad_arguments(&p);
    return test_summary();
}
