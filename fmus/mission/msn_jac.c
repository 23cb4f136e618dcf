/* msn_jac.c: the segment equations over dual numbers (equations in msn_segment.h, method in msn_jac.h). */
#include "msn_jac.h"

#include <stdio.h>
#include <string.h>

#include "atm.h"

#define MSN_G ATM_G0

/* energy-share factor f(M) of the CAS or Mach law, as a dual through M */
static msn_dual share_factor(int cas_law, double h, msn_dual mach)
{
    const double k = ATM_GAMMA, bt = -0.0065;
    double c = h < 11000.0 ? k * ATM_R * bt / (2.0 * MSN_G) : 0.0;
    msn_dual den = dl_addc(dl_scale(dl_mul(mach, mach), c), 1.0);
    if (cas_law) {
        msn_dual b = dl_addc(dl_scale(dl_mul(mach, mach), 0.5 * (k - 1.0)), 1.0);
        msn_dual phi = dl_mul(dl_powc(b, -1.0 / (k - 1.0)), dl_addc(dl_powc(b, k / (k - 1.0)), -1.0));
        den = dl_add(den, phi);
    }
    return dl_div(dl_c(1.0), den);
}

static msn_dual drag_dual(const msn_mission *m, msn_dual din, msn_dual rho, msn_dual v, msn_dual mass, msn_dual n)
{
    if (m->use_polar == 0)
        return din;
    msn_dual l = dl_scale(dl_mul(n, mass), MSN_G);
    if (m->use_polar == 2)
        return dl_scale(l, 1.0 / m->ld);
    msn_dual qs = dl_scale(dl_mul(rho, dl_mul(v, v)), 0.5 * m->s_ref);
    return dl_add(dl_scale(qs, m->cd0), dl_scale(dl_div(dl_mul(l, l), qs), m->k));
}

static void put(double *dst, const msn_dual *a) { memcpy(dst, a->d, sizeof a->d); }

int msn_point_jacobian(const msn_mission *m, const msn_segment *sg, const msn_seg_start *s0, double drag,
                       double t, const double y[MSN_NY], msn_point_jac *j, char *err, size_t n)
{
    if (msn_point_eval(m, sg, s0, drag, t, y, &j->p, err, n) != 0)
        return -1;
    atm_state a;
    atm_dstate da;
    atm_isa(y[1], &a, &da);
    msn_dual h = dl_var(y[1], MSN_D_H), v = dl_var(y[2], MSN_D_V);
    msn_dual mass = dl_add(dl_var(m->m_oem + m->m_payload + y[3], MSN_D_MF), dl_var(0.0, MSN_D_OEM));
    msn_dual din = dl_var(drag, MSN_D_DRAG), c1 = dl_var(sg->c1, MSN_D_C1), c2 = dl_var(sg->c2, MSN_D_C2);
    msn_dual rho = dl_f1(a.rho, da.drho, &h), snd = dl_f1(a.a, da.da, &h);
    msn_dual mach = dl_div(v, snd);
    msn_engine_eval e;
    msn_engine_evaluate(&m->eng, y[1], mach.v, &e);
    msn_dual tmax = dl_f2(e.t_max, e.dt_max_dh, &h, e.dt_max_dm, &mach);
    msn_dual tsfc = dl_f2(e.tsfc, e.dtsfc_dh, &h, e.dtsfc_dm, &mach);
    double dcas_dm, dcas_dh;
    double cas = atm_cas_from_mach(mach.v, y[1], &dcas_dm, &dcas_dh);
    msn_dual casd = dl_f2(cas, dcas_dm, &mach, dcas_dh, &h);

    msn_dual hdot = dl_c(0.0), vdot = dl_c(0.0), thrust, sgam = dl_c(0.0), cg = dl_c(1.0), d;
    switch (sg->kind) {
    case MSN_SEG_ACCEL:
        hdot = c1;
        sgam = dl_div(hdot, v);
        cg = dl_sqrt(dl_addc(dl_scale(dl_mul(sgam, sgam), -1.0), 1.0));
        thrust = sg->c2 < m->eng.k_idle ? dl_scale(tmax, m->eng.k_idle) : dl_mul(c2, tmax);
        d = drag_dual(m, din, rho, v, mass, cg);
        vdot = dl_sub(dl_div(dl_sub(thrust, d), mass), dl_scale(sgam, MSN_G));
        break;
    case MSN_SEG_CLIMB_CAS:
    case MSN_SEG_CLIMB_MACH: {
        msn_dual f = share_factor(sg->kind == MSN_SEG_CLIMB_CAS, y[1], mach);
        thrust = sg->c2 < m->eng.k_idle ? dl_scale(tmax, m->eng.k_idle) : dl_mul(c2, tmax);
        /* F(H) = H - f (T - D(cos gamma(H))) V/(m g) = 0 at H0 = the converged climb rate; one Newton step
         * H = H0 - F/F_H with H0 constant carries the implicit derivative -F_z/F_H exactly */
        double h0 = j->p.dy[1];
        msn_dual hc = dl_c(h0);
        msn_dual s_ = dl_div(hc, v);
        msn_dual cgc = dl_sqrt(dl_addc(dl_scale(dl_mul(s_, s_), -1.0), 1.0));
        msn_dual dd = drag_dual(m, din, rho, v, mass, cgc);
        msn_dual fres = dl_sub(hc, dl_div(dl_mul(dl_mul(f, dl_sub(thrust, dd)), v), dl_scale(mass, MSN_G)));
        /* F_H = 1 + f V/(m g) dD/dn dn/dH, dn/dH = -H/(V^2 cos gamma) */
        double dd_dn = 0.0;
        if (m->use_polar == 1) {
            double qs = 0.5 * a.rho * y[2] * y[2] * m->s_ref, w = mass.v * MSN_G;
            dd_dn = 2.0 * m->k * cgc.v * w * w / qs;
        } else if (m->use_polar == 2)
            dd_dn = mass.v * MSN_G / m->ld;
        double f_h = 1.0 - f.v * y[2] / (mass.v * MSN_G) * dd_dn * h0 / (y[2] * y[2] * cgc.v);
        hdot = dl_sub(hc, dl_scale(fres, 1.0 / f_h));
        hdot.v = h0;
        sgam = dl_div(hdot, v);
        cg = dl_sqrt(dl_addc(dl_scale(dl_mul(sgam, sgam), -1.0), 1.0));
        d = drag_dual(m, din, rho, v, mass, cg);
        /* dV/dh = (1/f - 1) g/V */
        msn_dual kv = dl_div(dl_scale(dl_addc(dl_div(dl_c(1.0), f), -1.0), MSN_G), v);
        vdot = dl_mul(kv, hdot);
        break;
    }
    case MSN_SEG_CRUISE:
        d = drag_dual(m, din, rho, v, mass, dl_c(1.0));
        thrust = d;
        break;
    case MSN_SEG_CLIMB_RATE_MACH: {
        hdot = c1;
        sgam = dl_div(hdot, v);
        cg = dl_sqrt(dl_addc(dl_scale(dl_mul(sgam, sgam), -1.0), 1.0));
        msn_dual f = share_factor(0, y[1], mach);
        msn_dual kv = dl_div(dl_scale(dl_addc(dl_div(dl_c(1.0), f), -1.0), MSN_G), v);
        vdot = dl_mul(kv, hdot);
        d = drag_dual(m, din, rho, v, mass, cg);
        thrust = dl_add(d, dl_mul(mass, dl_add(dl_scale(sgam, MSN_G), vdot)));
        break;
    }
    default:
        snprintf(err, n, "segment %g: kind %d has no equations of motion", sg->id, sg->kind);
        return -1;
    }
    msn_dual xdot = dl_mul(v, cg);
    /* fuel flow max(TSFC T, ff_idle(h)) as msn_engine_fuel_flow: the branch of the value, its derivative */
    int at_idle = 0;
    msn_engine_fuel_flow(&e, thrust.v > 0.0 ? thrust.v : 0.0, &at_idle);
    msn_dual ff = at_idle ? dl_f1(e.ff_idle, e.dff_idle_dh, &h) : dl_mul(tsfc, thrust);
    msn_dual gam = dl_asin(sgam), eta = dl_div(thrust, tmax);
    put(j->dy[0], &xdot);
    put(j->dy[1], &hdot);
    put(j->dy[2], &vdot);
    msn_dual mfdot = dl_scale(ff, -1.0);
    put(j->dy[3], &mfdot);
    put(j->gamma, &gam);
    put(j->n, &cg);
    put(j->thrust, &thrust);
    put(j->eta, &eta);
    put(j->fuel_flow, &ff);
    put(j->mass, &mass);
    put(j->drag, &d);
    put(j->mach, &mach);
    put(j->cas, &casd);
    return 0;
}
