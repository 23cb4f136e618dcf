/* mst_mission_samples.c: sample points over the cruise and the Breguet range (equations in the header). */
#include "mst_mission_samples.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define MST_G0 9.80665 /* m/s^2 */
#define MST_KIND_CRUISE 5

int mst_mission_samples(const mst_mission_result *res, int n, mst_mission_aero_fn aero, void *aero_user,
                        mst_mission_sample *s, mst_mission_breguet *b, char *err, size_t err_len)
{
    memset(b, 0, sizeof *b);
    int first = -1, last = -1;
    for (int j = 0; j < res->n_seg; ++j)
        if (res->seg[j].kind == MST_KIND_CRUISE) {
            if (first < 0)
                first = j;
            last = j;
        }
    if (first < 0 || n < 1 || res->n_rows < 2) {
        snprintf(err, err_len, "samples: the program has no cruise segment (or n = %d < 1, or no history)", n);
        return -1;
    }
    b->n = n;
    b->t_a = res->seg[first].t_start;
    b->t_b = res->seg[last].t_end;
    if (!(b->t_b > b->t_a)) {
        snprintf(err, err_len, "samples: the cruise window [%g, %g] s is empty", b->t_a, b->t_b);
        return -1;
    }
    const double dt = (b->t_b - b->t_a) / n;
    for (int i = 0; i < n; ++i) {
        mst_mission_row r;
        mst_mission_interp(res, b->t_a + (i + 0.5) * dt, &r);
        mst_mission_point p = {r.time, r.mach, r.altitude, r.tas, r.gamma, r.accel,
                               r.nz,   r.mass, r.fuel,     r.thrust, r.fuel_flow, r.segment};
        mst_mission_aero a = {NAN, NAN, NAN, NAN, 0.0, 0, 0};
        char msg[2048];
        msg[0] = '\0';
        if (aero(aero_user, &p, &a, msg, sizeof msg) != 0 || !isfinite(a.drag) || !(a.drag > 0.0)) {
            snprintf(err, err_len, "samples: point %d of %d at t = %.1f s (segment %d, fuel %.1f kg) failed: %s", i + 1,
                     n, r.time, r.segment, r.fuel, msg[0] ? msg : "no positive drag");
            return -1;
        }
        mst_mission_sample *q = &s[i];
        q->t = r.time;
        q->dt = dt;
        q->segment = r.segment;
        q->mass = r.mass;
        q->fuel = r.fuel;
        q->altitude = r.altitude;
        q->mach = r.mach;
        q->tas = r.tas;
        q->drag = a.drag;
        q->lift = a.lift;
        q->ld = a.lift / a.drag;
        q->tsfc = r.thrust > 0.0 ? r.fuel_flow / r.thrust : NAN;
        q->alpha = a.alpha;
        q->delta_e = a.delta_e;
        b->v += q->tas / n;
        b->ld += q->ld / n;
        b->tsfc += q->tsfc / n;
        b->psi_drag += q->drag * dt;
        b->psi_ld += q->ld * dt;
    }
    mst_mission_row ra, rb;
    mst_mission_interp(res, b->t_a, &ra);
    mst_mission_interp(res, b->t_b, &rb);
    b->m1 = ra.mass;
    double wf_descent = res->mass_end / rb.mass;
    b->m2 = (res->m_oem + res->m_payload + res->m_reserve) / wf_descent;
    if (!(b->tsfc > 0.0) || !(b->m1 > b->m2)) {
        snprintf(err, err_len, "samples: Breguet range undefined (mean TSFC %g kg/(N s), m1 %.1f kg <= m2 %.1f kg)",
                 b->tsfc, b->m1, b->m2);
        return -1;
    }
    b->range = b->v / (MST_G0 * b->tsfc) * b->ld * log(b->m1 / b->m2);
    return 0;
}
