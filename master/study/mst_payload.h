/* mst_payload.h: the payload-range envelope of a design: its three corners, each flown as the fully
 * coupled reference mission with the second cruise length found so that the aircraft lands with the reserve.
 *
 * Corners (SPEC.md "payload-range envelope", A320.md Masses and Fuel):
 *   max_payload  payload P_max, take-off at MTOW: fuel F = MTOW - OEM - P_max (<= the tank capacity);
 *   max_fuel     take-off at MTOW with full tanks: F = F_max, payload MTOW - OEM - F_max (>= 0);
 *   ferry        full tanks, no payload: take-off OEM + F_max (<= MTOW).
 * P_max is mission.json's start payload: the reference mission is the corner where maximum payload meets
 * MTOW (A320.md "Reference mission start"). F_max = 2 m_wing_tank_max + m_centre_tank_max (Trim's
 * parameters, as the coupled mission checks it). OEM is the design's (mst_mission_coupled.h).
 * Each corner flies the reference program unchanged except the end value of its last distance-ended
 * cruise (3.3 in the a320 program: the second cruise length L). Landing fuel F_L(L) = F - trip fuel(L)
 * falls with L at the cruise's specific fuel consumption (about 3 kg/km); the root of g(L) = F_L(L) - R
 * (R: the reserve, the Mission unit's m_reserve, what the reserve constraint of the optimisations uses)
 * is found by a safeguarded secant: the first step uses the slope fuel/distance of the cruise segment just
 * flown (nearly Newton), later steps the secant of the last two flights, clipped to [L_min, +inf) with
 * L_min = 1 km (a segment must have a length). Converged when |g| <= tol_kg. If even L_min lands below
 * the reserve, the corner is unreachable and that is an error naming the corner.
 * Every flight is the plain mission (mst_mission_run with the step rule of `aerocosim mission`), so a
 * corner re-flown by `aerocosim mission` with its payload, take-off mass and L reproduces its range;
 * except where the step rule's estimate (the program flown with Mission's built-in polar) runs out of fuel
 * before the coupled aircraft does: there T is scaled from an earlier flight's estimate per metre of range,
 * and the corner says so (t_est_scaled).
 * Units: kg, m, s.
 */
#ifndef MST_PAYLOAD_H
#define MST_PAYLOAD_H

#include <stddef.h>

#include "mst_mission.h"
#include "mst_mission_program.h"
#include "mst_system.h"

enum { MST_PAYLOAD_MAX_PAYLOAD = 0, MST_PAYLOAD_MAX_FUEL = 1, MST_PAYLOAD_FERRY = 2, MST_PAYLOAD_N_CORNERS = 3 };

typedef struct mst_payload_settings {
    mst_mission_scheme scheme;
    int n_steps;       /* communication steps per mission */
    double tol_kg;     /* kg, |landing fuel - reserve| ending the root find */
    int max_flights;   /* flights per corner at most */
    const mst_callbacks *cb; /* logger of the time-estimating unit (may be NULL) */
    double t_est;      /* s, > 0: the grid's mission-time estimate h = t_est / n_steps, no estimate flown
                        * (the optimiser's fixed grid); 0: estimated for each flight */
    int no_split;      /* 1: no split steps at segment switches (the optimiser's layout, mst_mission.h) */
    /* progress: called after every flight (corner index, flight number, L, landing fuel - reserve) */
    void (*progress)(void *user, int corner, int flight, double cruise2, double g);
    void *progress_user;
} mst_payload_settings;

/* Defaults: Simpson (the mission command's default), 100 steps, tol 0.05 kg, 12 flights. */
void mst_payload_settings_default(mst_payload_settings *s);

typedef struct mst_payload_corner {
    const char *name;   /* "max_payload", "max_fuel", "ferry" */
    double payload;     /* kg */
    double fuel0;       /* kg, take-off fuel */
    double tow;         /* kg, take-off mass OEM + payload + fuel0 */
    double cruise2;     /* m, second cruise length found */
    double range;       /* m, ground distance of the mission */
    double trip_fuel;   /* kg */
    double landing_fuel; /* kg, fuel0 - trip_fuel */
    double block_time;  /* s */
    int flights;        /* missions flown by the root find */
    double cruise2_flown; /* m, second cruise of the last successful flight (= cruise2 when converged) */
    double t_est;       /* s, mission-time estimate that fixed the step h = t_est / n_steps */
    int t_est_scaled;   /* 1: the built-in-polar estimate failed; t_est scaled from an earlier flight's */
} mst_payload_corner;

typedef struct mst_payload_result {
    mst_payload_corner c[MST_PAYLOAD_N_CORNERS];
    double m_oem, mtow, fuel_max, payload_max, reserve; /* kg */
    char cruise2_id[16]; /* the adjusted segment's id */
    long n_aero_evals;   /* trimmed analyses of all flights */
    double seconds;      /* wall time */
} mst_payload_result;

/* The envelope of the design currently set on the system's Structure unit, flown with program p (the
 * case's reference program). The system's Mission unit is re-prepared for every flight. Returns 0, or -1
 * with err (an impossible corner, a failed flight: the message names the corner and the masses). */
int mst_payload_range(mst_system *s, const mst_mission_program *p, const mst_payload_settings *set,
                      mst_payload_result *out, char *err, size_t err_len);

/* One plain coupled mission of program q with set's scheme and steps (the mission command's flight: fresh
 * unit, T estimated with the built-in polar unless set->t_est > 0). Where that estimate fails (the polar burns more than the
 * coupled aircraft: near the ferry corner its flight can run dry where the coupled one does not) and
 * t_hint > 0, T = t_hint instead and *scaled = 1 (`aerocosim mission` cannot fly such a mission: its
 * estimate fails too). 0, or -1 with err; res is the caller's (mst_mission_result_free). */
int mst_payload_fly(mst_system *s, const mst_mission_program *q, const mst_payload_settings *set, double t_hint,
                    int *scaled, mst_mission_result *res, char *err, size_t err_len);

/* Index of the program's segment whose end value the root find adjusts (the last cruise ended by
 * distance), or -1 if there is none. */
int mst_payload_cruise2_index(const mst_mission_program *p);

/* The program of one corner: p with its payload, take-off mass and second cruise length replaced. */
void mst_payload_corner_program(const mst_mission_program *p, const mst_payload_corner *c, mst_mission_program *q);

#endif
