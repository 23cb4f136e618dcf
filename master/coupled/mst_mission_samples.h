/* mst_mission_samples.h: the study's mission sample points and the Breguet range from them (SPEC.md).
 *
 * Cruise window [t_a, t_b]: from the start of the program's first cruise segment (Mission kind 5) to the
 * end of its last one (the step climb between them included: it is part of the cruise phase, 3.x).
 * n points at the midpoints t_i = t_a + (i + 1/2) dt of n equal intervals, dt = (t_b - t_a) / n; each point
 * carries the interval dt around it. At t_i the flight state (fuel, altitude, Mach, flight path angle,
 * thrust, fuel flow) is the simulated mission's, interpolated linearly between communication points,
 * and the point is evaluated trimmed with the analysis (mst_mission_aero_fn): D_i, L_i, L/D_i; TAS_i from
 * the mission; TSFC_i = fuel_flow_i / thrust_i (kg/(N s)).
 * Objectives (SPEC.md candidates 2, 3): psi_D = sum D_i dt_i (N s), psi_LD = sum (L/D)_i dt_i (s).
 * Breguet range (candidate 4): R = V / (g c_T) (L/D) ln(m1 / m2), V, c_T, L/D the means over the points;
 *   m1 = take-off mass x WF(take-off + climb) = the simulated mass at t_a;
 *   m2 = (OEM + payload + reserve) / WF(descent + landing), WF(descent + landing) = m_end / m(t_b) from the
 *        simulation (the landing mass with the reserve only, carried back to the start of the descent);
 *   psi = -R (minimised). g = 9.80665 m/s^2.
 */
#ifndef MST_MISSION_SAMPLES_H
#define MST_MISSION_SAMPLES_H

#include <stddef.h>

#include "mst_mission.h"

typedef struct mst_mission_sample {
    double t, dt;                       /* s */
    int segment;                        /* 1-based */
    double mass, fuel, altitude, mach;  /* kg, kg, m, - */
    double tas;                         /* m/s */
    double drag, lift, ld;              /* N, N, - */
    double tsfc;                        /* kg/(N s) */
    double alpha, delta_e;              /* rad */
} mst_mission_sample;

typedef struct mst_mission_breguet {
    int n;
    double t_a, t_b;               /* s, cruise window */
    double v, ld, tsfc;            /* means: m/s, -, kg/(N s) */
    double m1, m2;                 /* kg */
    double range;                  /* m */
    double psi_drag, psi_ld;       /* N s, s */
} mst_mission_breguet;

/* Evaluates n sample points of res into s[0..n-1] and the Breguet range. Returns 0, or -1 with err (no
 * cruise segment, an analysis that fails). */
int mst_mission_samples(const mst_mission_result *res, int n, mst_mission_aero_fn aero, void *aero_user,
                        mst_mission_sample *s, mst_mission_breguet *b, char *err, size_t err_len);

#endif
