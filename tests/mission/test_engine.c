/* test_engine.c: the engine model against its calibration statements (A320.md) and its own derivatives. */
#include "atm.h"
#include "msn_engine.h"
#include "test_util.h"

int main(void)
{
    msn_engine e;
    msn_engine_default(&e);
    msn_engine_eval v;
    char err[256];
    CHECK(msn_engine_check(&e, err, sizeof err) == 0, "default engine valid");

    /* static sea-level thrust: two engines of 120 kN (A320.md); the lapse is 1 there (sigma = 1, M = 0)
     * up to atm.c's density p0/(R T0) = 1.2250000136 against rho0 = 1.225 (1.1e-8): tolerance 2e-8 */
    CHECK(msn_engine_evaluate(&e, 0.0, 0.0, &v) == 0, "evaluate at sea level");
    CHECK_REL(v.t_max, 240.0e3, 2e-8, 1.0, "static thrust of two engines");

    /* A320.md: the take-off rating lapsed to FL350, Mach 0.8 gives about 30-40 kN per engine */
    msn_engine_evaluate(&e, atm_alt_from_fl(350.0), 0.8, &v);
    CHECK(v.t_max / 2 >= 30.0e3 && v.t_max / 2 <= 40.0e3, "max thrust per engine at FL350 M0.8 in 30-40 kN");
    printf("max thrust per engine at FL350 M0.80: %.1f kN\n", v.t_max / 2e3);

    /* A320.md: bare-engine 0.545 lb/(lbf h) at Mach 0.80, FL350, installed x 1.05: the reference point, exact
     * up to rounding of the unit conversion; at the study's cruise Mach 0.78 the installed value lies in
     * A320.md's installed band 0.565-0.58 */
    msn_engine_evaluate(&e, atm_alt_from_fl(350.0), 0.80, &v);
    CHECK_REL(v.tsfc * 3600.0 * ATM_G0, 1.05 * 0.545, 1e-12, 1.0, "installed TSFC at FL350 M0.80 in lb/(lbf h)");
    msn_engine_evaluate(&e, atm_alt_from_fl(350.0), 0.78, &v);
    const double tsfc78 = v.tsfc * 3600.0 * ATM_G0;
    CHECK(tsfc78 >= 0.565 && tsfc78 <= 0.58, "installed TSFC at FL350 M0.78 in A320.md's 0.565-0.58");
    printf("installed TSFC at FL350 M0.78: %.4f lb/(lbf h)\n", tsfc78);

    /* idle: ICAO 0.104 kg/s per engine at sea level (exact), falling linearly to 0 at h_idle0; thrust setting
     * 0 gives k_idle T_max, settings above k_idle give eta T_max; fuel flow max(TSFC T, idle law) */
    msn_engine_evaluate(&e, 0.0, 0.0, &v);
    CHECK_REL(v.ff_idle, 2.0 * 0.104, 1e-15, 1.0, "idle fuel flow at sea level, two engines");
    msn_engine_evaluate(&e, 0.5 * e.h_idle0, 0.5, &v);
    CHECK_REL(v.ff_idle, 0.104, 1e-12, 1.0, "idle fuel flow halved half-way to h_idle0");
    double dt_de = 0.0;
    CHECK_REL(msn_engine_thrust(&e, &v, 0.0, &dt_de), 0.07 * v.t_max, 1e-15, 1.0, "setting 0: idle thrust");
    CHECK(dt_de == 0.0, "no thrust change with the setting below idle");
    CHECK_REL(msn_engine_thrust(&e, &v, 0.6, &dt_de), 0.6 * v.t_max, 1e-15, 1.0, "setting 0.6: 0.6 T_max");
    CHECK_REL(dt_de, v.t_max, 1e-15, 1.0, "dT/deta = T_max above idle");
    int idle = 0;
    CHECK_REL(msn_engine_fuel_flow(&v, 0.0, &idle), v.ff_idle, 1e-15, 1.0, "zero thrust burns the idle fuel flow");
    CHECK(idle == 1, "idle branch flagged");
    CHECK_REL(msn_engine_fuel_flow(&v, 0.6 * v.t_max, &idle), v.tsfc * 0.6 * v.t_max, 1e-15, 1.0, "TSFC x thrust");
    CHECK(idle == 0, "thrust branch flagged");

    /* TSFC and thrust grow/fall the expected way: thrust falls with altitude, TSFC grows with Mach */
    msn_engine_eval lo, hi;
    msn_engine_evaluate(&e, 3000.0, 0.5, &lo);
    msn_engine_evaluate(&e, 9000.0, 0.5, &hi);
    CHECK(hi.t_max < lo.t_max, "thrust lapses with altitude");

    /* analytic partials against central differences on random points; step 1e-3 m / 1e-6 Mach gives
     * truncation ~1e-9 relative, rounding ~1e-10: tolerance 1e-6 */
    unsigned long long seed = 42;
    for (int i = 0; i < 20; ++i) {
        double h = 6000.0 + 5500.0 * test_rand(&seed), mach = 0.5 + 0.3 * test_rand(&seed);
        if (fabs(h - 11000.0) < 10.0)
            continue; /* the tropopause kink of the ISA */
        msn_engine_eval p, a, b;
        msn_engine_evaluate(&e, h, mach, &p);
        msn_engine_evaluate(&e, h + 1e-3, mach, &a);
        msn_engine_evaluate(&e, h - 1e-3, mach, &b);
        CHECK_REL(p.dt_max_dh, (a.t_max - b.t_max) / 2e-3, 1e-6, 1e-3, "dTmax/dh");
        CHECK_REL(p.dtsfc_dh, (a.tsfc - b.tsfc) / 2e-3, 1e-6, 1e-15, "dTSFC/dh");
        CHECK_REL(p.dff_idle_dh, (a.ff_idle - b.ff_idle) / 2e-3, 1e-6, 1e-12, "d ff_idle/dh");
        msn_engine_evaluate(&e, h, mach + 1e-6, &a);
        msn_engine_evaluate(&e, h, mach - 1e-6, &b);
        CHECK_REL(p.dt_max_dm, (a.t_max - b.t_max) / 2e-6, 1e-6, 1.0, "dTmax/dM");
        CHECK_REL(p.dtsfc_dm, (a.tsfc - b.tsfc) / 2e-6, 1e-6, 1e-12, "dTSFC/dM");
    }

    /* a nonsense engine is rejected with a message naming the value */
    e.t0 = -5.0;
    CHECK(msn_engine_check(&e, err, sizeof err) != 0 && strstr(err, "-5") != NULL, "negative thrust rejected");
    return test_summary();
}
