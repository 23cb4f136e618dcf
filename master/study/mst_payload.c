/* mst_payload.c: payload-range corners flown as coupled missions, second cruise length by safeguarded secant. */
#include "mst_payload.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "mst_case.h"
#include "mst_mission_coupled.h"

/* A segment must have a length: the shortest second cruise the root find may try. */
#define MST_PAYLOAD_L_MIN 1000.0 /* m */

void mst_payload_settings_default(mst_payload_settings *s)
{
    memset(s, 0, sizeof *s);
    s->scheme = MST_MISSION_SIMPSON;
    s->n_steps = 100;
    s->tol_kg = 0.05; /* 2e-5 of the a320 reserve: far below the scheme's own trip-fuel error at 100 steps */
    s->max_flights = 12;
}

int mst_payload_cruise2_index(const mst_mission_program *p)
{
    for (int j = p->n_seg - 1; j >= 0; --j)
        if (p->kind[j] == 5 && p->event[j] == 6) /* cruise ended by its segment distance */
            return j;
    return -1;
}

void mst_payload_corner_program(const mst_mission_program *p, const mst_payload_corner *c, mst_mission_program *q)
{
    *q = *p;
    q->payload = c->payload;
    q->tow = c->tow;
    /* the corner's own take-off fuel, whatever fixed fuel the program carries (start.fuel_kg) */
    q->has_fuel0 = 1;
    q->fuel0 = c->fuel0;
    int j = mst_payload_cruise2_index(p);
    if (j >= 0)
        q->end_value[j] = c->cruise2;
}

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int mst_payload_fly(mst_system *s, const mst_mission_program *q, const mst_payload_settings *set, double t_hint,
                    int *scaled, mst_mission_result *res, char *err, size_t err_len)
{
    mst_mission_coupled mc;
    if (mst_mission_coupled_prepare(s, q, &mc, err, err_len) != 0)
        return -1;
    mst_mission_settings ms;
    mst_mission_settings_default(&ms);
    ms.scheme = set->scheme;
    ms.n_steps = set->n_steps;
    ms.cb = set->cb;
    if (set->no_split)
        ms.split_switches = 0;
    *scaled = 0;
    if (set->t_est > 0.0)
        ms.t_est = set->t_est;
    else if (mst_mission_estimate_time(mc.mission, set->cb, &ms.t_est, err, err_len) != 0) {
        if (!(t_hint > 0.0))
            return -1;
        ms.t_est = t_hint;
        *scaled = 1;
    }
    return mst_mission_run(mc.mission, &ms, mst_mission_coupled_aero, &mc, res, err, err_len);
}

/* Take-off mass OEM + payload + fuel, rounded down until the unit's own fuel tow - payload - OEM is <= fuel
 * (the mission checks the tank capacity on that difference). */
static double tow_of(double oem, double payload, double fuel)
{
    double tow = oem + payload + fuel;
    while (tow - payload - oem > fuel)
        tow = nextafter(tow, 0.0);
    return tow;
}

/* The root find of one corner; c has payload, fuel0 and tow set and cruise2 the starting length. *slope_out:
 * dg/dL at the end (kg/m, for the next corner's start). A flight that fails after a successful one (the
 * built-in-polar time estimate can run out of fuel where the coupled flight does not) is retried halfway
 * back towards the last successful length. */
typedef struct last_flight {
    double t_per_m;          /* s/m, estimated mission time per metre of range of the last estimated flight */
    double range, cruise2;   /* m, of the last successful flight */
} last_flight;

static int solve_corner(mst_system *s, const mst_mission_program *p, int ci, int j, const mst_payload_settings *set,
                        double reserve, mst_payload_corner *c, double *slope_out, last_flight *last, long *n_evals,
                        char *err, size_t err_len)
{
    double l_prev = NAN, g_prev = NAN, l = c->cruise2, slope = NAN;
    int last_failed = 0, scaled = 0;
    double t_hint = NAN;
    for (int k = 1; k <= set->max_flights; ++k) {
        mst_mission_program q;
        c->cruise2 = l;
        mst_payload_corner_program(p, c, &q);
        mst_mission_result res;
        char e2[4096];
        if (isfinite(last->t_per_m))
            t_hint = last->t_per_m * (last->range + (l - last->cruise2));
        if (mst_payload_fly(s, &q, set, t_hint, &scaled, &res, e2, sizeof e2) != 0) {
            snprintf(err, err_len, "payload-range: corner %s (payload %.1f kg, fuel %.1f kg, take-off %.1f kg, second "
                                   "cruise %.3f km): %s",
                     c->name, c->payload, c->fuel0, c->tow, l / 1000.0, e2);
            if (!isfinite(l_prev))
                return -1;
            last_failed = 1;
            if (set->progress)
                set->progress(set->progress_user, ci, k, l, NAN);
            l = 0.5 * (l + l_prev);
            continue;
        }
        last_failed = 0;
        *n_evals += res.n_aero_evals;
        double g = res.m_fuel0 - res.trip_fuel - reserve;
        c->flights = k;
        c->range = res.range;
        c->trip_fuel = res.trip_fuel;
        c->landing_fuel = res.m_fuel0 - res.trip_fuel;
        c->block_time = res.block_time;
        c->cruise2_flown = l;
        c->t_est = res.t_est;
        c->t_est_scaled = scaled;
        if (!scaled)
            last->t_per_m = res.t_est / res.range;
        last->range = res.range;
        last->cruise2 = l;
        double seg_slope = j < res.n_seg && res.seg[j].distance > 0.0 ? -res.seg[j].fuel / res.seg[j].distance : NAN;
        mst_mission_result_free(&res);
        if (set->progress)
            set->progress(set->progress_user, ci, k, l, g);
        /* dg/dL: the secant of the last two flights, else the cruise segment's own fuel per metre */
        slope = isfinite(l_prev) && l != l_prev ? (g - g_prev) / (l - l_prev) : seg_slope;
        if (!(slope < 0.0))
            slope = isfinite(seg_slope) && seg_slope < 0.0 ? seg_slope : -3e-3; /* about 3 kg/km (a320 cruise) */
        *slope_out = slope;
        if (fabs(g) <= set->tol_kg)
            return 0;
        if (l <= MST_PAYLOAD_L_MIN && g < 0.0) {
            snprintf(err, err_len, "payload-range: corner %s (payload %.1f kg, fuel %.1f kg, take-off %.1f kg) cannot "
                                   "land with the reserve %.1f kg: with the shortest second cruise (%.0f km) it lands "
                                   "with %.1f kg",
                     c->name, c->payload, c->fuel0, c->tow, reserve, MST_PAYLOAD_L_MIN / 1000.0, g + reserve);
            return -1;
        }
        l_prev = l;
        g_prev = g;
        l = l - g / slope;
        if (l < MST_PAYLOAD_L_MIN)
            l = MST_PAYLOAD_L_MIN;
    }
    if (!last_failed)
        snprintf(err, err_len, "payload-range: corner %s: landing fuel not within %.3g kg of the reserve after %d flights",
                 c->name, set->tol_kg, set->max_flights);
    return -1;
}

int mst_payload_range(mst_system *s, const mst_mission_program *p, const mst_payload_settings *set,
                      mst_payload_result *out, char *err, size_t err_len)
{
    memset(out, 0, sizeof *out);
    double t0 = now_s();
    const mst_case *cs = mst_system_case(s);
    int j = mst_payload_cruise2_index(p);
    if (j < 0) {
        snprintf(err, err_len, "payload-range: %s has no cruise ended by a distance (the second cruise to adjust)",
                 mst_case_mission_file(cs) ? mst_case_mission_file(cs) : "the program");
        return -1;
    }
    snprintf(out->cruise2_id, sizeof out->cruise2_id, "%s", p->id[j]);
    /* the design's OEM and the reserve, from the reference program's set-up */
    mst_mission_coupled mc;
    if (mst_mission_coupled_prepare(s, p, &mc, err, err_len) != 0)
        return -1;
    mst_fmu *tr = mst_system_unit(s, MST_ROLE_TRIM);
    double cap_wing = 0.0, cap_centre = 0.0;
    if (mst_fmu_get_by_name(tr, "m_wing_tank_max", &cap_wing) > 1 ||
        mst_fmu_get_by_name(tr, "m_centre_tank_max", &cap_centre) > 1 ||
        mst_fmu_get_by_name(mc.mission, "m_reserve", &out->reserve) > 1) {
        snprintf(err, err_len, "payload-range: cannot read the tank capacities (Trim) or the reserve (Mission)");
        return -1;
    }
    out->m_oem = mc.m_oem;
    out->mtow = mst_case_mtow(cs);
    out->fuel_max = 2.0 * cap_wing + cap_centre;
    out->payload_max = p->payload;
    const double oem = out->m_oem, mtow = out->mtow, fmax = out->fuel_max, pmax = out->payload_max;

    mst_payload_corner *a = &out->c[MST_PAYLOAD_MAX_PAYLOAD], *b = &out->c[MST_PAYLOAD_MAX_FUEL],
                       *f = &out->c[MST_PAYLOAD_FERRY];
    a->name = "max_payload";
    a->payload = pmax;
    a->fuel0 = mtow - oem - pmax;
    a->tow = mtow;
    b->name = "max_fuel";
    b->fuel0 = fmax;
    b->payload = mtow - oem - fmax;
    while (mtow - b->payload - oem > fmax) /* the unit's fuel tow - payload - OEM within the tanks */
        b->payload = nextafter(b->payload, INFINITY);
    b->tow = mtow;
    f->name = "ferry";
    f->payload = 0.0;
    f->fuel0 = fmax;
    f->tow = tow_of(oem, 0.0, fmax);
    if (!(a->fuel0 > out->reserve) || a->fuel0 > fmax) {
        snprintf(err, err_len, "payload-range: corner max_payload: fuel %.1f kg (MTOW %.1f - OEM %.1f - payload %.1f "
                               "kg) must exceed the reserve %.1f kg and fit the tanks (%.1f kg)",
                 a->fuel0, mtow, oem, pmax, out->reserve, fmax);
        return -1;
    }
    if (b->payload < 0.0 || b->payload > pmax) {
        snprintf(err, err_len, "payload-range: corner max_fuel: payload %.1f kg (MTOW %.1f - OEM %.1f - tanks %.1f kg) "
                               "must lie in [0, %.1f] kg",
                 b->payload, mtow, oem, fmax, pmax);
        return -1;
    }
    /* starts: the reference length; the next corner from the previous one, its extra fuel spent at the
     * previous corner's final dg/dL (the ferry has max_fuel's fuel: it starts from max_fuel's length) */
    double slope = NAN, l0 = p->end_value[j];
    last_flight last = {NAN, NAN, NAN};
    for (int ci = 0; ci < MST_PAYLOAD_N_CORNERS; ++ci) {
        if (ci > 0) {
            const mst_payload_corner *pc = &out->c[ci - 1];
            l0 = pc->cruise2 - (out->c[ci].fuel0 - pc->fuel0) / slope;
        }
        out->c[ci].cruise2 = l0 > MST_PAYLOAD_L_MIN ? l0 : MST_PAYLOAD_L_MIN;
        if (solve_corner(s, p, ci, j, set, out->reserve, &out->c[ci], &slope, &last, &out->n_aero_evals, err,
                         err_len) != 0)
            return -1;
    }
    out->seconds = now_s() - t0;
    return 0;
}
