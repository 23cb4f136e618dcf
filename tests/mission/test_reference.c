/* test_reference.c: the reference mission of SPEC.md with the built-in polar flies all fifteen segments.
 *
 * Structural facts: segments in order, each ending exactly on its end event (1e-9 relative, the issue's
 * requirement), fuel never increases, time and distance never decrease. Plausibility bands for an
 * A320-class aircraft on this mission (not tuned to our output):
 *  - time to the initial cruise level (segments 2.4-2.9): 20-30 min (A320.md);
 *  - trip fuel for ~4,000-4,500 km: 11-15 t. Band from commonly quoted A320ceo figures (cruise fuel
 *    flow about 2.3-2.7 t/h at 60-75 t, climb about 1.5-2 t): about 4.9 h of cruise plus climb gives
 *    13-15 t, minus the idle descent; widened to 11-15 t. Order-of-magnitude band, not a certified
 *    performance source;
 *  - block time 4.5-6 h (4,300 km at ~450 kt cruise plus climb and descent);
 *  - cruise L/D 15-18 (SPEC.md: about 16-18, our polar's maximum 16.9 is not reached exactly at cruise CL).
 */
#include "atm.h"
#include "msn_flight.h"
#include "test_util.h"

/* the event quantity at a segment's end, recomputed from the record */
static double event_q(const msn_segment *sg, const msn_record *r, double h_start)
{
    switch (sg->event) {
    case MSN_EV_ALTITUDE: return r->h1;
    case MSN_EV_DALTITUDE: return r->h1 - h_start;
    case MSN_EV_CAS: return atm_cas_from_tas(r->v1, r->h1);
    case MSN_EV_MACH: return atm_mach_from_tas(r->v1, r->h1);
    case MSN_EV_FUEL_RATIO: return r->mf1 / r->mf0;
    case MSN_EV_DISTANCE: return r->x1 - r->x0;
    case MSN_EV_TIME: return r->t1 - r->t0;
    default: return NAN;
    }
}

int main(void)
{
    msn_mission m;
    msn_mission_default(&m);
    m.use_polar = 1;
    msn_solver *s = NULL;
    char err[512] = "";
    CHECK(msn_solver_create(&s, err, sizeof err) == 0, "solver");
    msn_fstate f;
    CHECK(msn_fstate_init(&m, &f, err, sizeof err) == 0, err);
    int rc = msn_flight_run(s, &m, &f, 0.0, err, sizeof err);
    if (rc)
        printf("%s\n", err);
    CHECK(rc == 0 && f.finished, "reference mission flown to the end");
    CHECK(f.seg == 15 && f.n_switch == 15, "all fifteen segments, each switched once");
    printf("  id  kind                                       time [s]   dist [km]  fuel [kg]\n");
    double h_start = m.h0;
    for (int j = 0; j < m.n_seg; ++j) {
        const msn_record *r = &f.rec[j];
        const msn_segment *sg = &m.seg[j];
        printf("%4.1f  %-40s %9.1f  %9.1f  %9.1f\n", sg->id, msn_kind_name(sg->kind), r->t1 - r->t0,
               (r->x1 - r->x0) * 1e-3, r->mf0 - r->mf1);
        CHECK_REL(event_q(sg, r, h_start), sg->value, 1e-9, 1e-9, "segment end meets its event");
        CHECK(r->mf1 <= r->mf0 && r->t1 >= r->t0 && r->x1 >= r->x0, "fuel monotone, time and distance advance");
        if (j > 0)
            CHECK(r->t0 == f.rec[j - 1].t1 && r->mf0 == f.rec[j - 1].mf1, "segments in order, contiguous");
        h_start = r->h1;
    }
    double trip = m.m_fuel0 - f.y[3], climb = f.rec[6].t1 - f.rec[1].t0;
    printf("trip fuel %.1f kg, block time %.1f min, range %.1f km, climb %.1f min, landing fuel %.1f kg "
           "(reserve %.0f kg)\n",
           trip, f.t / 60.0, f.y[0] * 1e-3, climb / 60.0, f.y[3], m.m_reserve);
    CHECK(climb >= 20.0 * 60.0 && climb <= 30.0 * 60.0, "time to initial cruise level 20-30 min (A320.md)");
    CHECK(trip >= 11.0e3 && trip <= 15.0e3, "trip fuel 11-15 t");
    CHECK(f.t >= 4.5 * 3600.0 && f.t <= 6.0 * 3600.0, "block time 4.5-6 h");
    /* L/D in the second cruise: thrust = drag, L = m g */
    const msn_record *c2 = &f.rec[9];
    double ff = (c2->mf0 - c2->mf1) / (c2->t1 - c2->t0);
    msn_engine_eval e;
    msn_engine_evaluate(&m.eng, c2->h1, atm_mach_from_tas(c2->v1, c2->h1), &e);
    double ld = (m.m_oem + m.m_payload + 0.5 * (c2->mf0 + c2->mf1)) * ATM_G0 / (ff / e.tsfc);
    printf("cruise L/D (segment 3.3 mean) %.2f\n", ld);
    CHECK(ld >= 15.0 && ld <= 18.0, "cruise L/D 15-18");
    msn_solver_free(&s);
    return test_summary();
}
