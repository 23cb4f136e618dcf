/* test_errors.c: every unreachable event and nonsensical program stops with a clear error (segment id,
 * event, value or state) and never loops. Each case checks the return code and the key words. */
#include "atm.h"
#include "msn_flight.h"
#include "test_util.h"

static msn_solver *s;

/* flies m (polar on) and checks that it fails with a message containing every word of `keys` */
static void expect_error(msn_mission *m, const char *k1, const char *k2, const char *what)
{
    char err[768] = "";
    msn_fstate f;
    int rc = msn_fstate_init(m, &f, err, sizeof err);
    if (rc == 0)
        rc = msn_flight_run(s, m, &f, 0.0, err, sizeof err);
    printf("%s -> %s\n", what, err);
    CHECK(rc != 0, what);
    CHECK(strstr(err, k1) != NULL && strstr(err, k2) != NULL, what);
}

static void one_segment(msn_mission *m, msn_segment sg, double fl, double cas_kt)
{
    msn_mission_default(m);
    m->use_polar = 1;
    m->n_seg = 1;
    m->seg[0] = sg;
    m->h0 = atm_alt_from_fl(fl);
    m->cas0 = cas_kt * ATM_KT;
}

int main(void)
{
    char err[256];
    CHECK(msn_solver_create(&s, err, sizeof err) == 0, "solver");
    msn_mission m;
    double fl350 = atm_alt_from_fl(350.0);
    double cas078 = atm_cas_from_mach(0.78, fl350, NULL, NULL) / ATM_KT;

    /* climb rate <= 0 while climbing to a higher FL (thrust setting too low) */
    one_segment(&m, (msn_segment){2.8, MSN_SEG_CLIMB_MACH, 0.78, 0.3, MSN_EV_ALTITUDE, atm_alt_from_fl(390.0)},
                350.0, cas078);
    expect_error(&m, "segment 2.8", "cannot be reached", "climb with too little thrust");
    /* the ceiling: climb rate falls to zero on the way */
    one_segment(&m, (msn_segment){2.8, MSN_SEG_CLIMB_MACH, 0.78, 0.7, MSN_EV_ALTITUDE, atm_alt_from_fl(500.0)},
                350.0, cas078);
    expect_error(&m, "segment 2.8", "ceiling", "climb above the ceiling");
    /* speed target on the wrong side: accelerating with high thrust towards a lower CAS */
    one_segment(&m, (msn_segment){2.4, MSN_SEG_ACCEL, 0.0, 0.9, MSN_EV_CAS, 200.0 * ATM_KT}, 100.0, 250.0);
    expect_error(&m, "segment 2.4", "CAS", "speed target on the wrong side");
    /* fuel exhausted in a very long cruise */
    one_segment(&m, (msn_segment){3.3, MSN_SEG_CRUISE, 0.0, 0.78, MSN_EV_DISTANCE, 2.0e7}, 350.0, cas078);
    expect_error(&m, "segment 3.3", "fuel exhausted", "fuel exhausted");
    /* altitude below zero: an idle descent that ends on time only */
    one_segment(&m, (msn_segment){4.4, MSN_SEG_CLIMB_CAS, 250.0 * ATM_KT, 0.0, MSN_EV_TIME, 3600.0}, 30.0, 250.0);
    expect_error(&m, "segment 4.4", "altitude", "descent below sea level");
    /* thrust required above the maximum: step climb at 20 m/s */
    one_segment(&m, (msn_segment){3.2, MSN_SEG_CLIMB_RATE_MACH, 20.0, 0.78, MSN_EV_DALTITUDE, 600.0}, 350.0,
                cas078);
    expect_error(&m, "segment 3.2", "thrust required", "thrust required above maximum");
    /* fuel ratio in an idle descent: no fuel is burnt */
    one_segment(&m, (msn_segment){4.1, MSN_SEG_CLIMB_MACH, 0.78, 0.0, MSN_EV_FUEL_RATIO, 0.9}, 350.0, cas078);
    expect_error(&m, "segment 4.1", "fuel ratio", "fuel-ratio event at idle");

    /* nonsensical programs */
    one_segment(&m, (msn_segment){2.5, MSN_SEG_CLIMB_CAS, 250.0 * ATM_KT, -0.1, MSN_EV_ALTITUDE, 5000.0}, 30.0, 250.0);
    expect_error(&m, "segment 2.5", "thrust setting -0.1", "negative thrust setting");
    one_segment(&m, (msn_segment){3.1, MSN_SEG_CRUISE, 0.0, 1.2, MSN_EV_DISTANCE, 1e5}, 350.0, cas078);
    expect_error(&m, "segment 3.1", "Mach 1.2", "Mach above 1");
    one_segment(&m, (msn_segment){7.7, 9, 0.0, 0.5, MSN_EV_TIME, 10.0}, 100.0, 250.0);
    expect_error(&m, "segment 7.7", "unknown segment kind 9", "unknown kind");
    one_segment(&m, (msn_segment){7.7, MSN_SEG_ACCEL, 0.0, 0.5, 12, 10.0}, 100.0, 250.0);
    expect_error(&m, "segment 7.7", "unknown end event kind 12", "unknown event");
    one_segment(&m, (msn_segment){3.1, MSN_SEG_CRUISE, 0.0, 0.78, MSN_EV_ALTITUDE, 1e4}, 350.0, cas078);
    expect_error(&m, "segment 3.1", "cannot end on a altitude", "cruise cannot end on altitude");
    one_segment(&m, (msn_segment){1.1, MSN_SEG_WEIGHT_FRACTION, 1.5, 0.0, MSN_EV_ALTITUDE, 900.0}, 0.0, 160.0);
    expect_error(&m, "segment 1.1", "weight fraction 1.5", "weight fraction above 1");
    one_segment(&m, (msn_segment){2.5, MSN_SEG_CLIMB_CAS, 250.0 * ATM_KT, 0.6, MSN_EV_ALTITUDE, 5000.0}, 30.0, 200.0);
    expect_error(&m, "segment 2.5", "holds CAS", "constant-CAS climb entered at another CAS");
    msn_mission_default(&m);
    m.n_seg = 0;
    expect_error(&m, "number of segments 0", "", "empty program");
    msn_mission_default(&m);
    m.use_polar = 1;
    m.m_fuel0 = 3000.0;
    expect_error(&m, "fuel exhausted", "segment", "reference mission with too little fuel");
    msn_solver_free(&s);
    return test_summary();
}
