/* mst_deriv_mission.h: total derivatives of the coupled mission's results by reverse accumulation over the
 * tape that mst_mission_run records (mst_mission.h: settings.tape).
 *
 * The discrete mission as computed is a chain of Mission.fmu steps z_out = Phi(z_in, D_hold, P) (Jacobian:
 * the unit's step sensitivities J.*) and analyses D = A(q(z, u, P), x) (q: the unit's outputs at state z and
 * drag input u; their Jacobian from the unit's point Jacobian G.* and directional derivatives; A's partials
 * from the analysis' derivative callback). A converged point solves the drag/output fixed point D = A(q(z,
 * D, P), x): dD = (A_q q_z dz + A_q q_P dP + A_x dx) / (1 - A_q q_u) (implicit function theorem; exact to
 * the loop tolerance); a predictor point (HEUN, SIMPSON) is one analysis from the guess u = a fixed
 * combination of earlier drags (the extrapolation), so its u carries their derivatives. The held drag of a
 * step is the scheme's combination (Euler: D_n; Heun: the trapezoid; Simpson: (D_n + 4 D_m + D_1) / 6); the
 * start step holds (m_oem + payload + m_fuel0) g / 17. The derivative w.r.t. the initial fuel enters
 * through the state before the first step (its m_f). One reverse sweep gives all five functions (five
 * adjoint vectors carried together): d f / d P for the mission inputs (OEM, initial fuel, every segment's
 * c1, c2, end value) and d f / d x for the analysis' design vector (its direct dependence only; the OEM's
 * dependence on the structure is the caller's chain, mst_deriv_mission_coupled.h).
 * Functions: trip fuel m_fuel0 - m_f(end) (kg), range x(end) (m), landing fuel m_f(end) (kg), take-off mass
 * m_oem + payload + m_fuel0 (kg), highest altitude: the largest altitude of the time history's rows (m; its
 * derivative is that row's, exact where the maximum is attained at one row or on a level segment).
 * The grid is fixed (settings.t_est given), as the derivative of a mission whose step count follows the
 * design would not exist; HEUN and SIMPSON are differentiated with split_switches 0.
 */
#ifndef MST_DERIV_MISSION_H
#define MST_DERIV_MISSION_H

#include <stddef.h>

#include "mst_mission.h"

typedef enum {
    MST_DMS_TRIP_FUEL, MST_DMS_RANGE, MST_DMS_LANDING_FUEL, MST_DMS_TOW, MST_DMS_MAX_ALTITUDE, MST_DMS_N
} mst_dms_fn;

extern const char *const mst_dms_name[MST_DMS_N];

typedef struct mst_deriv_mission {
    double value[MST_DMS_N];               /* kg, m, kg, kg, m */
    double d_p[MST_DMS_N][MST_MISSION_NP]; /* d f / d P (per kg, per unit of c1, c2, end value in SI) */
    double *d_x;                           /* MST_DMS_N rows of n_x: d f / d x through the analysis (owned) */
    size_t n_x;
    long n_steps, n_points;                /* the tape's steps and analyses */
} mst_deriv_mission;

/* The study's 12 mission design variables (issue 10) as indices into P: initial fuel; the thrust settings
 * (c2) of segments 2.4 .. 2.9; the climb rate (c1) of the step climb 3.2; the end-of-climb level (end value
 * of 2.8), the fuel ratio that ends cruise 3.1, the step-climb height (end value of 3.2) and the second
 * cruise's length (end value of 3.3). ids: the program's segment ids ("2.4", ...). Returns 0, or -1 with err
 * naming the missing segment. */
#define MST_DMS_N_DESIGN 12
extern const char *const mst_dms_design_name[MST_DMS_N_DESIGN];
int mst_dms_design_index(const char (*ids)[16], int n_seg, int idx[MST_DMS_N_DESIGN], char *err, size_t err_len);

/* The five functions' values from a mission's result (as the derivatives define them). */
void mst_deriv_mission_values(const mst_mission_result *res, double f[MST_DMS_N]);

/* The reverse sweep over t (recorded by the successful run that produced res). Returns 0, or -1 with err
 * (out of memory, an inconsistent tape). Free d with mst_deriv_mission_free. */
int mst_deriv_mission_reverse(const mst_mission_tape *t, const mst_mission_result *res, mst_deriv_mission *d,
                              char *err, size_t err_len);
void mst_deriv_mission_free(mst_deriv_mission *d);

#endif
