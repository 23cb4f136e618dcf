/* test_reference.c: the reference mission of SPEC.md with the built-in polar flies all fifteen segments. */
#include "msn_flight.h"
#include "atm.h"
#include "test_util.h"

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
    if (rc) printf("%s\n", err);
    CHECK(rc == 0, "run");
    for (int j = 0; j < m.n_seg; ++j) {
        msn_record *r = &f.rec[j];
        printf("%4.1f %-40s t %8.1f s  x %9.1f km  fuel %8.1f kg\n", m.seg[j].id, msn_kind_name(m.seg[j].kind),
               r->t1 - r->t0, (r->x1 - r->x0) * 1e-3, r->mf0 - r->mf1);
    }
    printf("trip fuel %.1f kg, time %.1f min, range %.1f km\n", m.m_fuel0 - f.y[3], f.t / 60, f.y[0] * 1e-3);
    msn_solver_free(&s);
    return test_summary();
}
