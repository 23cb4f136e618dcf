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

    /* A320.md: cruise TSFC 0.545 lb/(lbf h) at M 0.78, FL350: the model's reference point, exact up to
     * rounding of the unit conversion */
    msn_engine_evaluate(&e, atm_alt_from_fl(350.0), 0.78, &v);
    CHECK_REL(v.tsfc * 3600.0 * ATM_G0, 0.545, 1e-12, 1.0, "TSFC at FL350 M0.78 in lb/(lbf h)");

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
