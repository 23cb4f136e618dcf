/* test_jac.c: the dual-number Jacobian of the segment equations (msn_jac.h) against central differences
 * of msn_point_eval, on random points of every integrated kind and drag mode.
 * Tolerance: relative 2e-5 (central-difference truncation with the steps below is ~1e-8 relative; the
 * closed-form energy-share route of msn_jac.c and atm.c's route agree to ~1e-10), with an absolute floor
 * of 1e-7 |value|/step + 1e-12 for the rounding of the difference quotient. */
#include "atm.h"
#include "msn_jac.h"
#include "test_util.h"

typedef struct { msn_mission m; msn_segment sg; double drag; double y[MSN_NY]; } pt;

static void perturb(pt *p, int k, double e)
{
    switch (k) {
    case MSN_D_X: case MSN_D_H: case MSN_D_V: case MSN_D_MF: p->y[k] += e; break;
    case MSN_D_DRAG: p->drag += e; break;
    case MSN_D_OEM: p->m.m_oem += e; break;
    case MSN_D_C1: p->sg.c1 += e; break;
    case MSN_D_C2: p->sg.c2 += e; break;
    default: break;
    }
}

int main(void)
{
    static const double step[MSN_ND] = {1.0, 1e-2, 1e-4, 1e-2, 1e-1, 1e-2, 1e-6, 1e-7};
    unsigned long long seed = 99;
    char err[256];
    int kinds[] = {MSN_SEG_ACCEL, MSN_SEG_CLIMB_CAS, MSN_SEG_CLIMB_MACH, MSN_SEG_CRUISE, MSN_SEG_CLIMB_RATE_MACH};
    for (int trial = 0; trial < 60; ++trial) {
        pt p;
        msn_mission_default(&p.m);
        p.m.use_polar = trial % 3;
        int kind = kinds[(trial / 3) % 5];
        double h = 8000.0 + 5000.0 * test_rand(&seed);
        if (fabs(h - 11000.0) < 5.0)
            h += 20.0;
        double mach = 0.7 + 0.08 * test_rand(&seed);
        double c1 = 0.0, c2 = 0.0;
        switch (kind) {
        case MSN_SEG_ACCEL: c1 = 3.0 * test_rand(&seed); c2 = 0.7 + 0.2 * test_rand(&seed); break;
        case MSN_SEG_CLIMB_CAS: c1 = atm_cas_from_mach(mach, h, NULL, NULL); c2 = 0.75 + 0.2 * test_rand(&seed); break;
        case MSN_SEG_CLIMB_MACH: c1 = mach; c2 = 0.75 + 0.2 * test_rand(&seed); break;
        case MSN_SEG_CRUISE: c2 = mach; break;
        default: c1 = 1.5 + test_rand(&seed); c2 = mach; break;
        }
        p.sg = (msn_segment){1.0, kind, c1, c2, MSN_EV_TIME, 100.0};
        p.drag = 40.0e3 + 5.0e3 * test_rand(&seed);
        p.y[0] = 1.0e5;
        p.y[1] = h;
        p.y[2] = atm_tas_from_mach(mach, h, NULL, NULL);
        p.y[3] = 8000.0 + 3000.0 * test_rand(&seed);
        msn_seg_start s0 = {0.0, 0.0, h, 10000.0};
        msn_point_jac j;
        if (msn_point_jacobian(&p.m, &p.sg, &s0, p.drag, 0.0, p.y, &j, err, sizeof err) != 0) {
            printf("%s\n", err);
            CHECK(0, "jacobian evaluates");
            continue;
        }
        for (int k = 0; k < MSN_ND; ++k) {
            pt a = p, b = p;
            perturb(&a, k, step[k]);
            perturb(&b, k, -step[k]);
            msn_point pa, pb;
            int ra = msn_point_eval(&a.m, &a.sg, &s0, a.drag, 0.0, a.y, &pa, err, sizeof err);
            int rb = msn_point_eval(&b.m, &b.sg, &s0, b.drag, 0.0, b.y, &pb, err, sizeof err);
            CHECK(ra == 0 && rb == 0, "perturbed points evaluate");
            double e2 = 2.0 * step[k];
#define CMP(an, va, vb, val, what)                                                                            \
    CHECK_REL(an, ((va) - (vb)) / e2, 2e-5, 1e-7 * fabs(val) / step[k] + 1e-12, what)
            for (int i = 0; i < MSN_NY; ++i)
                CMP(j.dy[i][k], pa.dy[i], pb.dy[i], j.p.dy[i], "d(dy/dt)");
            CMP(j.gamma[k], pa.gamma, pb.gamma, 1.0, "d gamma");
            CMP(j.n[k], pa.n, pb.n, 1.0, "d load factor");
            CMP(j.thrust[k], pa.thrust, pb.thrust, j.p.thrust, "d thrust");
            CMP(j.eta[k], pa.eta, pb.eta, 1.0, "d thrust setting");
            CMP(j.fuel_flow[k], pa.fuel_flow, pb.fuel_flow, j.p.fuel_flow, "d fuel flow");
            CMP(j.drag[k], pa.drag, pb.drag, j.p.drag, "d drag");
            CMP(j.cas[k], pa.cas, pb.cas, j.p.cas, "d CAS");
        }
    }
    return test_summary();
}
