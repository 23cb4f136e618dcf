/* test_climb.c: climbs at constant CAS and Mach against the energy-share factor, and idle descent.
 *
 * Energy equation: dh/dt = f (T - D) V/(m g). Closed forms of f in the ISA (Eurocontrol, User Manual for
 * the Base of Aircraft Data (BADA) Revision 3.x, sec. 3.2, kappa = 1.4, beta_T = -0.0065 K/m):
 *   constant Mach, troposphere:   f = [1 + kappa R beta_T M^2 / (2 g)]^-1;    stratosphere: f = 1
 *   constant CAS,  troposphere:   f = {1 + kappa R beta_T M^2/(2 g) + phi}^-1; stratosphere: {1 + phi}^-1
 *   phi = (1 + (kappa-1)/2 M^2)^(-1/(kappa-1)) [(1 + (kappa-1)/2 M^2)^(kappa/(kappa-1)) - 1]
 * These are derived from the isentropic CAS-Mach relation independently of our implementation, which
 * differentiates atm.c's conversions.
 * Idle descent at constant Mach in the stratosphere (f = 1, V constant) with constant drag D, idle thrust
 * set to 0 (engine.k_idle = 0) and the idle fuel flow burnt: the mass changes by under 0.1 %, so dh/dt =
 * -D V/(m g) with m the start mass gives t = dh m g/(D V), x = V cos(gamma) t to 1e-3 (the mass effect),
 * and the fuel is the idle law integrated along the linear descent: n ff0 (1 - h_mean/h_idle0) t (1e-3).
 * With the default idle thrust (7 % of T_max) the start point's sink rate is (D - k_idle T_max) V/(m g)
 * (1e-12: the same closed form) and the fuel flow max(TSFC T_idle, idle law) (1e-12).
 */
#include "atm.h"
#include "msn_flight.h"
#include "test_util.h"

static double share_factor(int cas, double mach, double h)
{
    const double k = ATM_GAMMA, bt = -0.0065;
    double tropo = h < 11000.0 ? k * ATM_R * bt * mach * mach / (2.0 * ATM_G0) : 0.0;
    if (!cas)
        return 1.0 / (1.0 + tropo);
    double b = 1.0 + 0.5 * (k - 1.0) * mach * mach;
    double phi = pow(b, -1.0 / (k - 1.0)) * (pow(b, k / (k - 1.0)) - 1.0);
    return 1.0 / (1.0 + tropo + phi);
}

int main(void)
{
    msn_mission m;
    msn_mission_default(&m);
    char err[512] = "";
    unsigned long long seed = 7;
    /* climb rate at a point, against the closed form; random points in both ISA layers */
    for (int i = 0; i < 40; ++i) {
        int cas_law = i % 2;
        double h = 7000.0 + 6000.0 * test_rand(&seed);
        if (fabs(h - 11000.0) < 1.0)
            continue;
        double mach = 0.6 + 0.15 * test_rand(&seed);
        double v = atm_tas_from_mach(mach, h, NULL, NULL);
        double drag = 30.0e3 + 10.0e3 * test_rand(&seed), eta = 0.7 + 0.2 * test_rand(&seed);
        msn_segment sg = {9.9, cas_law ? MSN_SEG_CLIMB_CAS : MSN_SEG_CLIMB_MACH,
                          cas_law ? atm_cas_from_mach(mach, h, NULL, NULL) : mach, eta, MSN_EV_ALTITUDE, 12500.0};
        msn_seg_start s0 = {0.0, 0.0, h, 10000.0};
        double y[MSN_NY] = {0.0, h, v, 10000.0};
        msn_point p;
        CHECK(msn_point_eval(&m, &sg, &s0, drag, 0.0, y, &p, err, sizeof err) == 0, "point");
        msn_engine_eval e;
        msn_engine_evaluate(&m.eng, h, mach, &e);
        double mass = m.m_oem + m.m_payload + 10000.0;
        double hdot = share_factor(cas_law, mach, h) * (eta * e.t_max - drag) * v / (mass * ATM_G0);
        /* both are exact expressions of the same physics: rounding and atm.c's derivative accuracy only */
        CHECK_REL(p.dy[1], hdot, 1e-9, 1e-6, cas_law ? "climb rate at constant CAS" : "climb rate at constant Mach");
        /* the speed follows the law: dV/dt = (dV/dh) dh/dt, with dV/dh by central difference */
        double dh = 0.01;
        double vp = cas_law ? atm_tas_from_cas(sg.c1, h + dh) : atm_tas_from_mach(mach, h + dh, NULL, NULL);
        double vm = cas_law ? atm_tas_from_cas(sg.c1, h - dh) : atm_tas_from_mach(mach, h - dh, NULL, NULL);
        /* central difference over 2 cm: truncation ~1e-12, rounding 1e-14/0.02 m/s relative ~1e-10 */
        CHECK_REL(p.dy[2], (vp - vm) / (2 * dh) * p.dy[1], 1e-7, 1e-9, "acceleration implied by the speed law");
    }

    /* integrated climb at constant CAS 250 kt, FL100 -> FL200, drag held at 35 kN: the CAS stays 250 kt
     * (the law is integrated, V is a state: drift ~ rtol 1e-10) and the switch meets the event */
    m.n_seg = 1;
    m.seg[0] = (msn_segment){2.5, MSN_SEG_CLIMB_CAS, 250.0 * ATM_KT, 0.8, MSN_EV_ALTITUDE, atm_alt_from_fl(200.0)};
    m.h0 = atm_alt_from_fl(100.0);
    m.cas0 = 250.0 * ATM_KT;
    msn_solver *s = NULL;
    CHECK(msn_solver_create(&s, err, sizeof err) == 0, "solver");
    msn_fstate f;
    CHECK(msn_fstate_init(&m, &f, err, sizeof err) == 0, "init");
    int rc = msn_flight_run(s, &m, &f, 35.0e3, err, sizeof err);
    if (rc)
        printf("%s\n", err);
    CHECK(rc == 0, "climb flown");
    CHECK_REL(f.y[1], atm_alt_from_fl(200.0), 1e-9, 1.0, "end altitude meets the event");
    CHECK_REL(atm_cas_from_tas(f.y[2], f.y[1]), 250.0 * ATM_KT, 1e-8, 1.0, "CAS held along the climb");

    /* idle descent at Mach 0.78 in the stratosphere, FL390 -> FL370, drag 40 kN */
    double h1 = atm_alt_from_fl(390.0), h2 = atm_alt_from_fl(370.0), mach = 0.78, drag = 40.0e3;
    m.seg[0] = (msn_segment){4.1, MSN_SEG_CLIMB_MACH, mach, 0.0, MSN_EV_ALTITUDE, h2};
    m.h0 = h1;
    m.cas0 = atm_cas_from_mach(mach, h1, NULL, NULL);
    {
        msn_fstate f0;
        CHECK(msn_fstate_init(&m, &f0, err, sizeof err) == 0, "init descent point");
        msn_point p;
        double y0[4] = {0.0, h1, atm_tas_from_mach(mach, h1, NULL, NULL), m.m_fuel0};
        CHECK(msn_point_eval(&m, &m.seg[0], &f0.s0, drag, 0.0, y0, &p, err, sizeof err) == 0, "idle point");
        msn_engine_eval e;
        msn_engine_evaluate(&m.eng, h1, mach, &e);
        const double w = (m.m_oem + m.m_payload + m.m_fuel0) * ATM_G0;
        CHECK_REL(p.thrust, m.eng.k_idle * e.t_max, 1e-12, 1.0, "thrust setting 0 flies at idle thrust");
        CHECK_REL(p.dy[1], (m.eng.k_idle * e.t_max - drag) * y0[2] / w, 1e-9, 1.0, "idle sink rate (D - T_idle) V/(m g)");
        /* at FL390 TSFC x idle thrust exceeds the linear idle law: the fuel flow is the larger of the two */
        CHECK_REL(p.fuel_flow,
                  fmax(e.tsfc * m.eng.k_idle * e.t_max, m.eng.n_eng * m.eng.ff_idle0 * (1.0 - h1 / m.eng.h_idle0)),
                  1e-12, 1.0, "idle fuel flow at FL390: max(TSFC T_idle, idle law)");
    }
    m.eng.k_idle = 0.0;
    CHECK(msn_fstate_init(&m, &f, err, sizeof err) == 0, "init descent");
    rc = msn_flight_run(s, &m, &f, drag, err, sizeof err);
    if (rc)
        printf("%s\n", err);
    CHECK(rc == 0, "idle descent flown");
    double v = atm_tas_from_mach(mach, h1, NULL, NULL), mass = m.m_oem + m.m_payload + m.m_fuel0;
    double sink = drag * v / (mass * ATM_G0), t = (h1 - h2) / sink;
    double x = v * sqrt(1.0 - (sink / v) * (sink / v)) * t;
    const double fuel = m.eng.n_eng * m.eng.ff_idle0 * (1.0 - 0.5 * (h1 + h2) / m.eng.h_idle0) * t;
    CHECK_REL(m.m_fuel0 - f.y[3], fuel, 1e-3, 1e-9, "idle fuel burnt: the linear idle law integrated");
    /* constant rates but for the mass, which falls by < 0.1 %: the sink rate with it, 1e-3 */
    CHECK_REL(f.t, t, 1e-3, 1.0, "idle descent time");
    CHECK_REL(f.y[0], x, 1e-3, 1.0, "idle descent distance");
    CHECK_REL(f.y[2], v, 1e-9, 1.0, "constant TAS at constant Mach in the stratosphere");
    msn_solver_free(&s);
    return test_summary();
}
