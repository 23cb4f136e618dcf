/* test_events.c: every end-event kind lands exactly (1e-9 relative, the requirement), also when
 * several switches fall into one advance, and advancing in many small steps gives the same flight as one
 * long advance (the CVODES state is rebuilt from the plain state at each advance). */
#include "atm.h"
#include "msn_flight.h"
#include "test_util.h"

int main(void)
{
    msn_mission m;
    msn_mission_default(&m);
    m.use_polar = 1;
    /* a program using every event kind: start FL100 at 250 kt */
    m.h0 = atm_alt_from_fl(100.0);
    m.cas0 = 250.0 * ATM_KT;
    const msn_segment prog[] = {
        {1.0, MSN_SEG_ACCEL, 0.0, 0.8, MSN_EV_TIME, 20.0},
        {2.0, MSN_SEG_ACCEL, 2.0, 0.8, MSN_EV_CAS, 300.0 * ATM_KT},
        {3.0, MSN_SEG_CLIMB_CAS, 300.0 * ATM_KT, 0.8, MSN_EV_DALTITUDE, 1000.0},
        {4.0, MSN_SEG_CLIMB_CAS, 300.0 * ATM_KT, 0.8, MSN_EV_MACH, 0.72},
        {5.0, MSN_SEG_CLIMB_MACH, 0.72, 0.8, MSN_EV_ALTITUDE, 9000.0},
        {6.0, MSN_SEG_CLIMB_MACH, 0.72, 0.8, MSN_EV_DISTANCE, 5000.0},
        {7.0, MSN_SEG_CLIMB_MACH, 0.72, 0.8, MSN_EV_FUEL_RATIO, 0.995},
    };
    m.n_seg = 7;
    for (int j = 0; j < 7; ++j)
        m.seg[j] = prog[j];
    msn_solver *s = NULL;
    char err[512] = "";
    CHECK(msn_solver_create(&s, err, sizeof err) == 0, "solver");
    msn_fstate f, g;
    CHECK(msn_fstate_init(&m, &f, err, sizeof err) == 0, "init");
    int rc = msn_flight_run(s, &m, &f, 0.0, err, sizeof err);
    if (rc)
        printf("%s\n", err);
    CHECK(rc == 0 && f.finished, "program flown");
    double hs = m.h0;
    for (int j = 0; j < 7; ++j) {
        const msn_record *r = &f.rec[j];
        double q = NAN;
        switch (m.seg[j].event) {
        case MSN_EV_TIME: q = r->t1 - r->t0; break;
        case MSN_EV_CAS: q = atm_cas_from_tas(r->v1, r->h1); break;
        case MSN_EV_DALTITUDE: q = r->h1 - hs; break;
        case MSN_EV_MACH: q = atm_mach_from_tas(r->v1, r->h1); break;
        case MSN_EV_ALTITUDE: q = r->h1; break;
        case MSN_EV_DISTANCE: q = r->x1 - r->x0; break;
        case MSN_EV_FUEL_RATIO: q = r->mf1 / r->mf0; break;
        default: break;
        }
        printf("segment %g: %s %.15g (target %.15g)\n", m.seg[j].id, msn_event_name(m.seg[j].event), q,
               m.seg[j].value);
        CHECK_REL(q, m.seg[j].value, 1e-9, 1e-9, "event met at the switch");
        hs = r->h1;
    }

    /* the same program in 1 s steps (each advance re-initialises CVODES; several steps contain a switch):
     * the same flight to a tolerance set by the integration (rtol 1e-10 per step restart, ~1e3 steps) */
    CHECK(msn_fstate_init(&m, &g, err, sizeof err) == 0, "init stepped");
    double t_end = f.rec[6].t1;
    int steps = 0;
    for (double t = 0.0; !g.finished && steps < 100000; ++steps) {
        t += 1.0;
        rc = msn_flight_advance(s, &m, &g, 0.0, t, err, sizeof err);
        if (rc) {
            printf("%s\n", err);
            break;
        }
    }
    CHECK(rc == 0 && g.finished, "stepped program finishes");
    CHECK(g.n_switch == f.n_switch, "same switches");
    CHECK_REL(g.rec[6].t1, t_end, 1e-7, 1.0, "same end time stepped");
    CHECK_REL(g.rec[6].x1, f.rec[6].x1, 1e-7, 1.0, "same distance stepped");
    CHECK_REL(g.rec[6].mf1, f.rec[6].mf1, 1e-7, 1.0, "same fuel stepped");
    msn_solver_free(&s);
    return test_summary();
}
