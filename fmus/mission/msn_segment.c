/* msn_segment.c: reference mission, program checks and the point-mass equations of one segment
 * (equations in msn_segment.h). */
#include "msn_segment.h"

#include <math.h>
#include <stdio.h>

#include "atm.h"

#define MSN_G ATM_G0
#define FL_M (100.0 * ATM_FT) /* m per flight level */

void msn_mission_default(msn_mission *m)
{
    /* SPEC.md Table 5; CAS in kt and FL converted here, once. */
    static const msn_segment ref[15] = {
        {1.1, MSN_SEG_WEIGHT_FRACTION, 0.9959, 0.0, MSN_EV_ALTITUDE, 30.0 * FL_M},
        {2.4, MSN_SEG_ACCEL, 6.096, 0.773, MSN_EV_CAS, 250.0 * ATM_KT},
        {2.5, MSN_SEG_CLIMB_CAS, 250.0 * ATM_KT, 0.587, MSN_EV_ALTITUDE, 100.0 * FL_M},
        {2.6, MSN_SEG_ACCEL, 1.524, 0.556, MSN_EV_CAS, 300.0 * ATM_KT},
        {2.7, MSN_SEG_CLIMB_CAS, 300.0 * ATM_KT, 0.641, MSN_EV_MACH, 0.76},
        {2.8, MSN_SEG_CLIMB_MACH, 0.76, 0.672, MSN_EV_ALTITUDE, 328.0 * FL_M},
        {2.9, MSN_SEG_ACCEL, 0.0, 0.678, MSN_EV_MACH, 0.78},
        {3.1, MSN_SEG_CRUISE, 0.0, 0.78, MSN_EV_FUEL_RATIO, 0.76},
        {3.2, MSN_SEG_CLIMB_RATE_MACH, 1.524, 0.78, MSN_EV_DALTITUDE, 20.0 * FL_M},
        {3.3, MSN_SEG_CRUISE, 0.0, 0.78, MSN_EV_DISTANCE, 2671.0e3},
        {4.1, MSN_SEG_CLIMB_MACH, 0.78, 0.0, MSN_EV_CAS, 300.0 * ATM_KT},
        {4.2, MSN_SEG_CLIMB_CAS, 300.0 * ATM_KT, 0.0, MSN_EV_ALTITUDE, 100.0 * FL_M},
        {4.3, MSN_SEG_ACCEL, 0.0, 0.0, MSN_EV_CAS, 250.0 * ATM_KT},
        {4.4, MSN_SEG_CLIMB_CAS, 250.0 * ATM_KT, 0.0, MSN_EV_ALTITUDE, 30.0 * FL_M},
        {5.1, MSN_SEG_WEIGHT_FRACTION, 0.9919, 0.0, MSN_EV_ALTITUDE, 0.0},
    };
    m->n_seg = 15;
    for (int j = 0; j < MSN_MAX_SEG; ++j)
        m->seg[j] = j < 15 ? ref[j] : (msn_segment){0.0, 0, 0.0, 0.0, 0, 0.0};
    msn_engine_default(&m->eng);
    m->m_oem = 42100.0;     /* A320.md */
    m->m_payload = 20000.0; /* A320.md: maximum payload */
    m->m_fuel0 = 14900.0;   /* A320.md: what MTOW 77 t leaves */
    /* Assumed typical A320 reserve (5 % contingency, 200 NM alternate, 30 min holding: about 2.5-3 t). */
    m->m_reserve = 2700.0;
    m->h0 = 0.0;
    /* A320.md (Reference mission start): the first segment starts clean at FL30 at about 200 kt, where the
     * clean wing flies at CL = m g / (q S) = 0.9959 x 77 t x g / (6.5 kPa x 122.41 m^2) = 0.95 (the units
     * have no high-lift devices; a take-off speed of 160 kt would need CL 1.4) */
    m->cas0 = 200.0 * ATM_KT;
    m->use_polar = 0;
    /* Polar: k = 1/(pi A e) with A = b^2/S = 34.07^2/122.41 = 9.48 and a cruise Oswald factor e = 0.84
     * (Raymer, Aircraft Design, 6th ed., sec. 12.6 range for swept wings); CD0 0.022 is the usual
     * A320-class clean zero-lift drag (gives (L/D)max = 1/(2 sqrt(CD0 k)) = 16.9, within the 16-18 of
     * SPEC.md). */
    m->cd0 = 0.022;
    m->k = 0.040;
    m->s_ref = 122.41; /* A320.md */
    m->ld = 17.0;      /* SPEC.md: cruise L/D about 16-18 (used only with use_polar = 2) */
    m->rtol = 1e-10;
    m->max_time = 48.0 * 3600.0;
}

const char *msn_kind_name(int kind)
{
    switch (kind) {
    case MSN_SEG_WEIGHT_FRACTION: return "weight fraction";
    case MSN_SEG_ACCEL: return "acceleration";
    case MSN_SEG_CLIMB_CAS: return "climb at constant CAS";
    case MSN_SEG_CLIMB_MACH: return "climb at constant Mach";
    case MSN_SEG_CRUISE: return "cruise";
    case MSN_SEG_CLIMB_RATE_MACH: return "climb at constant climb rate and Mach";
    default: return "unknown kind";
    }
}

const char *msn_event_name(int event)
{
    switch (event) {
    case MSN_EV_ALTITUDE: return "altitude";
    case MSN_EV_DALTITUDE: return "altitude change";
    case MSN_EV_CAS: return "CAS";
    case MSN_EV_MACH: return "Mach";
    case MSN_EV_FUEL_RATIO: return "fuel ratio";
    case MSN_EV_DISTANCE: return "segment distance";
    case MSN_EV_TIME: return "segment time";
    default: return "unknown event";
    }
}

/* Which end events each kind can reach (a constant-CAS climb cannot end on CAS, a cruise not on
 * altitude, ...). Bit e set: event e allowed. */
static unsigned allowed_events(int kind)
{
    const unsigned A = 1u << MSN_EV_ALTITUDE, DA = 1u << MSN_EV_DALTITUDE, C = 1u << MSN_EV_CAS,
                   M = 1u << MSN_EV_MACH, F = 1u << MSN_EV_FUEL_RATIO, X = 1u << MSN_EV_DISTANCE,
                   T = 1u << MSN_EV_TIME;
    switch (kind) {
    case MSN_SEG_WEIGHT_FRACTION: return A;
    case MSN_SEG_ACCEL: return A | DA | C | M | F | X | T;
    case MSN_SEG_CLIMB_CAS: return A | DA | M | F | X | T;
    case MSN_SEG_CLIMB_MACH: return A | DA | C | F | X | T;
    case MSN_SEG_CRUISE: return F | X | T;
    case MSN_SEG_CLIMB_RATE_MACH: return A | DA | C | F | X | T;
    default: return 0;
    }
}

static int check_segment(const msn_segment *s, char *err, size_t n)
{
    const char *kn = msn_kind_name(s->kind);
    if (allowed_events(s->kind) == 0) {
        snprintf(err, n, "segment %g: unknown segment kind %d (1..6)", s->id, s->kind);
        return -1;
    }
    if (s->event < MSN_EV_ALTITUDE || s->event > MSN_EV_TIME) {
        snprintf(err, n, "segment %g (%s): unknown end event kind %d (1..7)", s->id, kn, s->event);
        return -1;
    }
    if (!(allowed_events(s->kind) & (1u << s->event))) {
        snprintf(err, n, "segment %g (%s): cannot end on a %s event", s->id, kn, msn_event_name(s->event));
        return -1;
    }
    int thrust_setting = s->kind == MSN_SEG_ACCEL || s->kind == MSN_SEG_CLIMB_CAS || s->kind == MSN_SEG_CLIMB_MACH;
    if (thrust_setting && !(s->c2 >= 0.0 && s->c2 <= 1.0)) {
        snprintf(err, n, "segment %g (%s): thrust setting %g must be in [0, 1]", s->id, kn, s->c2);
        return -1;
    }
    switch (s->kind) {
    case MSN_SEG_WEIGHT_FRACTION:
        if (!(s->c1 > 0.0 && s->c1 <= 1.0)) {
            snprintf(err, n, "segment %g (%s): weight fraction %g must be in (0, 1]", s->id, kn, s->c1);
            return -1;
        }
        break;
    case MSN_SEG_ACCEL:
    case MSN_SEG_CLIMB_RATE_MACH:
        if (!(fabs(s->c1) <= 50.0)) {
            snprintf(err, n, "segment %g (%s): climb rate %g m/s must be within +-50 m/s", s->id, kn, s->c1);
            return -1;
        }
        break;
    case MSN_SEG_CLIMB_CAS:
        if (!(s->c1 > 0.0 && s->c1 < 300.0)) {
            snprintf(err, n, "segment %g (%s): CAS %g m/s must be in (0, 300) m/s", s->id, kn, s->c1);
            return -1;
        }
        break;
    case MSN_SEG_CLIMB_MACH:
        if (!(s->c1 > 0.0 && s->c1 < 1.0)) {
            snprintf(err, n, "segment %g (%s): Mach %g must be in (0, 1)", s->id, kn, s->c1);
            return -1;
        }
        break;
    case MSN_SEG_CRUISE:
        if (s->c1 != 0.0) {
            snprintf(err, n, "segment %g (%s): climb rate %g m/s must be 0 (cruise is level)", s->id, kn, s->c1);
            return -1;
        }
        break;
    default: break;
    }
    if ((s->kind == MSN_SEG_CRUISE || s->kind == MSN_SEG_CLIMB_RATE_MACH) && !(s->c2 > 0.0 && s->c2 < 1.0)) {
        snprintf(err, n, "segment %g (%s): Mach %g must be in (0, 1)", s->id, kn, s->c2);
        return -1;
    }
    double v = s->value;
    int ok = 1;
    switch (s->event) {
    case MSN_EV_ALTITUDE: ok = v >= 0.0 && v <= ATM_H_MAX; break;
    case MSN_EV_DALTITUDE: ok = fabs(v) <= ATM_H_MAX; break;
    case MSN_EV_CAS: ok = v > 0.0 && v < 300.0; break;
    case MSN_EV_MACH: ok = v > 0.0 && v < 1.0; break;
    case MSN_EV_FUEL_RATIO: ok = v > 0.0 && v <= 1.0; break;
    case MSN_EV_DISTANCE: ok = v >= 0.0 && v <= 4.0e7; break;
    case MSN_EV_TIME: ok = v >= 0.0 && v <= 2.0e5; break;
    default: break;
    }
    if (!ok) {
        snprintf(err, n, "segment %g (%s): end value %g for the %s event is out of range", s->id, kn, v,
                 msn_event_name(s->event));
        return -1;
    }
    return 0;
}

int msn_mission_check(const msn_mission *m, char *err, size_t n)
{
    if (m->n_seg < 1 || m->n_seg > MSN_MAX_SEG) {
        snprintf(err, n, "mission: number of segments %d must be in [1, %d]", m->n_seg, MSN_MAX_SEG);
        return -1;
    }
    for (int j = 0; j < m->n_seg; ++j)
        if (check_segment(&m->seg[j], err, n) != 0)
            return -1;
    if (msn_engine_check(&m->eng, err, n) != 0)
        return -1;
    if (!(m->m_oem > 0.0) || !(m->m_payload >= 0.0) || !(m->m_fuel0 > 0.0) || !(m->m_reserve >= 0.0)) {
        snprintf(err, n, "mission: masses must be positive (OEM %g kg, payload %g kg, fuel %g kg, reserve %g kg)",
                 m->m_oem, m->m_payload, m->m_fuel0, m->m_reserve);
        return -1;
    }
    if (!(m->h0 >= 0.0 && m->h0 < ATM_H_MAX) || !(m->cas0 > 0.0 && m->cas0 < 300.0)) {
        snprintf(err, n, "mission: start altitude %g m or start CAS %g m/s out of range", m->h0, m->cas0);
        return -1;
    }
    if (m->use_polar < 0 || m->use_polar > 2 || (m->use_polar == 2 && !(m->ld > 0.0))) {
        snprintf(err, n, "mission: drag mode %d must be 0, 1 or 2 (L/D %g must be > 0)", m->use_polar, m->ld);
        return -1;
    }
    if (m->use_polar == 1 && !(m->cd0 > 0.0 && m->k >= 0.0 && m->s_ref > 0.0)) {
        snprintf(err, n, "mission: polar CD0 %g, k %g, S_ref %g m^2 must be positive", m->cd0, m->k, m->s_ref);
        return -1;
    }
    if (!(m->rtol >= 1e-14 && m->rtol <= 1e-3) || !(m->max_time > 0.0)) {
        snprintf(err, n, "mission: tolerance %g must be in [1e-14, 1e-3] and time bound %g s > 0", m->rtol,
                 m->max_time);
        return -1;
    }
    return 0;
}

double msn_event_target(const msn_segment *sg) { return sg->value; }

/* Drag at load factor n: the input, or the parabolic polar. */
static double drag_at(const msn_mission *m, double drag_in, double rho, double v, double mass, double n)
{
    if (m->use_polar == 0)
        return drag_in;
    if (m->use_polar == 2)
        return n * mass * MSN_G / m->ld;
    double qs = 0.5 * rho * v * v * m->s_ref;
    double l = n * mass * MSN_G;
    return qs * m->cd0 + m->k * l * l / qs;
}

int msn_point_eval(const msn_mission *m, const msn_segment *sg, const msn_seg_start *s0, double drag, double t,
                   const double y[MSN_NY], msn_point *p, char *err, size_t n)
{
    double h = y[1], v = y[2], mf = y[3];
    atm_state a;
    atm_dstate da;
    if (atm_isa(h, &a, &da) != 0) {
        snprintf(err, n, "segment %g (%s): altitude %g m outside the ISA range [-1000, 20000] m", sg->id,
                 msn_kind_name(sg->kind), h);
        return -1;
    }
    if (!(v > 0.0) || !(v < a.a)) {
        snprintf(err, n, "segment %g (%s): TAS %g m/s gives Mach %g outside (0, 1) at altitude %g m", sg->id,
                 msn_kind_name(sg->kind), v, v / a.a, h);
        return -1;
    }
    double mass = m->m_oem + m->m_payload + mf;
    double mach = v / a.a;
    double dcas_dm, dcas_dh;
    double cas = atm_cas_from_mach(mach, h, &dcas_dm, &dcas_dh);
    msn_engine_eval e;
    if (msn_engine_evaluate(&m->eng, h, mach, &e) != 0) {
        snprintf(err, n, "segment %g (%s): engine model invalid at altitude %g m, Mach %g", sg->id,
                 msn_kind_name(sg->kind), h, mach);
        return -1;
    }
    /* (dV/dh) along the segment's speed law: constant Mach: M a'; constant CAS: a (dM/dh)_CAS + M a' with
     * (dM/dh)_CAS = -(dCAS/dh)/(dCAS/dM) (implicit function theorem). */
    double kv_mach = mach * da.da;
    double kv_cas = a.a * (-dcas_dh / dcas_dm) + mach * da.da;

    double hdot = 0.0, vdot = 0.0, thrust = 0.0, sg_ = 0.0, cg = 1.0, d = 0.0;
    switch (sg->kind) {
    case MSN_SEG_ACCEL:
        hdot = sg->c1;
        sg_ = hdot / v;
        if (fabs(sg_) >= 1.0)
            goto steep;
        cg = sqrt(1.0 - sg_ * sg_);
        thrust = msn_engine_thrust(&m->eng, &e, sg->c2, NULL);
        d = drag_at(m, drag, a.rho, v, mass, cg);
        vdot = (thrust - d) / mass - MSN_G * sg_;
        break;
    case MSN_SEG_CLIMB_CAS:
    case MSN_SEG_CLIMB_MACH: {
        double kv = sg->kind == MSN_SEG_CLIMB_CAS ? kv_cas : kv_mach;
        double f = 1.0 / (1.0 + v * kv / MSN_G); /* energy-share factor */
        thrust = msn_engine_thrust(&m->eng, &e, sg->c2, NULL);
        /* The polar's induced drag depends on n = cos(gamma), gamma on the climb rate: fixed point, a
         * contraction because dD/dn * dn/dhdot is tiny for |gamma| << 1 (converges in a few passes). */
        for (int it = 0; it < 50; ++it) {
            d = drag_at(m, drag, a.rho, v, mass, cg);
            hdot = f * (thrust - d) * v / (mass * MSN_G);
            sg_ = hdot / v;
            if (fabs(sg_) >= 1.0)
                goto steep;
            double cg_new = sqrt(1.0 - sg_ * sg_);
            double dc = fabs(cg_new - cg);
            cg = cg_new;
            if (dc <= 1e-16 || !m->use_polar)
                break;
        }
        d = drag_at(m, drag, a.rho, v, mass, cg);
        hdot = f * (thrust - d) * v / (mass * MSN_G);
        sg_ = hdot / v;
        vdot = kv * hdot;
        break;
    }
    case MSN_SEG_CRUISE:
        d = drag_at(m, drag, a.rho, v, mass, 1.0);
        thrust = d;
        break;
    case MSN_SEG_CLIMB_RATE_MACH:
        hdot = sg->c1;
        sg_ = hdot / v;
        if (fabs(sg_) >= 1.0)
            goto steep;
        cg = sqrt(1.0 - sg_ * sg_);
        vdot = kv_mach * hdot;
        d = drag_at(m, drag, a.rho, v, mass, cg);
        thrust = d + mass * MSN_G * sg_ + mass * vdot;
        break;
    default:
        snprintf(err, n, "segment %g: kind %d has no equations of motion", sg->id, sg->kind);
        return -1;
    }
    p->dy[0] = v * cg;
    p->dy[1] = hdot;
    p->dy[2] = vdot;
    p->fuel_flow = msn_engine_fuel_flow(&e, thrust > 0.0 ? thrust : 0.0, NULL);
    p->dy[3] = -p->fuel_flow;
    p->mass = mass;
    p->gamma = asin(sg_);
    p->n = cg;
    p->thrust = thrust;
    p->t_max = e.t_max;
    p->eta = thrust / e.t_max;
    p->drag = d;
    p->mach = mach;
    p->cas = cas;
    /* End-event quantity and rate. dM/dt = Vdot/a - V a' hdot/a^2; dCAS/dt = CAS_M dM/dt + CAS_h hdot. */
    double mdot = vdot / a.a - v * da.da * hdot / (a.a * a.a);
    switch (sg->event) {
    case MSN_EV_ALTITUDE: p->event_q = h; p->event_rate = hdot; break;
    case MSN_EV_DALTITUDE: p->event_q = h - s0->h; p->event_rate = hdot; break;
    case MSN_EV_CAS: p->event_q = cas; p->event_rate = dcas_dm * mdot + dcas_dh * hdot; break;
    case MSN_EV_MACH: p->event_q = mach; p->event_rate = mdot; break;
    case MSN_EV_FUEL_RATIO:
        p->event_q = mf / s0->m_f;
        p->event_rate = p->dy[3] / s0->m_f;
        break;
    case MSN_EV_DISTANCE: p->event_q = y[0] - s0->x; p->event_rate = p->dy[0]; break;
    case MSN_EV_TIME: p->event_q = t - s0->t; p->event_rate = 1.0; break;
    default: p->event_q = 0.0; p->event_rate = 0.0; break;
    }
    return 0;
steep:
    snprintf(err, n, "segment %g (%s): climb rate %g m/s not below TAS %g m/s (flight path steeper than 90 deg)",
             sg->id, msn_kind_name(sg->kind), hdot, v);
    return -1;
}
