/* test_cruise.c: constant-altitude, constant-Mach cruise against closed forms.
 *
 * Parabolic polar, constant TSFC c: dR/dm = -V/(c D(m)), D = A + B m^2, A = q S CD0, B = k g^2/(q S):
 *   R = V/(c sqrt(A B)) [atan(m1 sqrt(B/A)) - atan(m2 sqrt(B/A))]   (arctangent range equation)
 * Issue 3's case: rho 0.36392 kg/m^3, V 230.155 m/s (ISA 11 km, Mach 0.78), S 122.6 m^2, CD0 0.020,
 * k 0.045, 70 t -> 58 t: 4,591.5 km; that number needs c = 0.55 lb/(lbf h), which we use.
 * Constant L/D E: R = V E/(c g) ln(m1/m2) (Breguet), t = R/V.
 */
#include "atm.h"
#include "msn_flight.h"
#include "test_util.h"

static void cruise_mission(msn_mission *m, double h, double mach)
{
    msn_mission_default(m);
    m->n_seg = 1;
    m->seg[0] = (msn_segment){3.1, MSN_SEG_CRUISE, 0.0, mach, MSN_EV_FUEL_RATIO, 8000.0 / 20000.0};
    m->m_oem = 50000.0; /* 70 t at the start with 20 t fuel, 58 t at the end with 8 t left */
    m->m_payload = 0.0;
    m->m_fuel0 = 20000.0;
    m->h0 = h;
    m->cas0 = atm_cas_from_mach(mach, h, NULL, NULL);
    /* constant TSFC: the reference point is the cruise point, so sqrt(theta) and Mach factors are 1 */
    m->eng.tsfc_ref = 0.55 / (3600.0 * ATM_G0);
    m->eng.h_ref = h;
    m->eng.mach_ref = mach;
    m->rtol = 1e-13; /* the closed form is matched to 1e-6: integrate far tighter */
}

int main(void)
{
    const double g = ATM_G0, h = 11000.0;
    atm_state a;
    atm_isa(h, &a, NULL);
    double mach = 230.155 / a.a;
    msn_mission m;
    cruise_mission(&m, h, mach);
    m.use_polar = 1;
    m.cd0 = 0.020;
    m.k = 0.045;
    m.s_ref = 122.6;
    double c = m.eng.tsfc_ref;

    msn_solver *s = NULL;
    char err[512] = "";
    CHECK(msn_solver_create(&s, err, sizeof err) == 0, "solver");
    msn_fstate f;
    CHECK(msn_fstate_init(&m, &f, err, sizeof err) == 0, "init");
    int rc = msn_flight_run(s, &m, &f, 0.0, err, sizeof err);
    if (rc)
        printf("%s\n", err);
    CHECK(rc == 0 && f.finished, "cruise flown");

    /* closed form with this atmosphere's density and speed (the same physics computed independently) */
    double v = f.y[2];
    double q = 0.5 * a.rho * v * v, A = q * m.s_ref * m.cd0, B = m.k * g * g / (q * m.s_ref);
    double r = v / (c * sqrt(A * B)) * (atan(70000.0 * sqrt(B / A)) - atan(58000.0 * sqrt(B / A)));
    /* 1e-6: the requirement; the integration at rtol 1e-13 is ~1e-11 */
    CHECK_REL(f.y[0], r, 1e-6, 1.0, "arctangent range equation");
    CHECK_REL(f.t, r / v, 1e-6, 1.0, "cruise time R/V");
    CHECK_REL(f.y[3], 8000.0, 1e-9, 1.0, "end fuel at the event");
    /* the number, 4591.5 km, is printed to 5 digits (rounding 1.1e-5 relative) and uses rho
     * 0.36392, V 230.155 given to 5-6 digits */
    CHECK_REL(f.y[0], 4591.5e3, 1.2e-5, 1.0, "issue 3's 4,591.5 km");
    printf("arctangent range: %.6f km (closed form %.6f km, rel. error %.2e; rho %.6f kg/m^3, V %.4f m/s)\n",
           f.y[0] * 1e-3, r * 1e-3, fabs(f.y[0] - r) / r, a.rho, v);

    /* Breguet for constant L/D = 17 */
    cruise_mission(&m, h, mach);
    m.use_polar = 2;
    m.ld = 17.0;
    CHECK(msn_fstate_init(&m, &f, err, sizeof err) == 0, "init Breguet");
    rc = msn_flight_run(s, &m, &f, 0.0, err, sizeof err);
    CHECK(rc == 0 && f.finished, "Breguet cruise flown");
    double rb = f.y[2] * m.ld / (c * g) * log(70000.0 / 58000.0);
    /* exact closed form of the same ODE: 1e-9 leaves room for rtol 1e-13 over ~1e4 steps */
    CHECK_REL(f.y[0], rb, 1e-9, 1.0, "Breguet range");
    CHECK_REL(f.t, rb / f.y[2], 1e-9, 1.0, "Breguet time");
    printf("Breguet range: %.6f km (closed form %.6f km, rel. error %.2e)\n", f.y[0] * 1e-3, rb * 1e-3,
           fabs(f.y[0] - rb) / rb);

    /* drag input (held constant): fuel flow c D, so distance V (m1 - m2)/(c D) */
    cruise_mission(&m, h, mach);
    m.use_polar = 0;
    CHECK(msn_fstate_init(&m, &f, err, sizeof err) == 0, "init drag input");
    rc = msn_flight_run(s, &m, &f, 40.0e3, err, sizeof err);
    CHECK(rc == 0, "drag-input cruise flown");
    CHECK_REL(f.y[0], f.y[2] * 12000.0 / (c * 40.0e3), 1e-9, 1.0, "constant-drag cruise distance");
    msn_solver_free(&s);
    return test_summary();
}
