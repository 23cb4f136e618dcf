/* trim_core.h: mass and balance and the longitudinal force and moment sums of a flight state (no FMI).
 *
 * Axes (DESIGN.md): body axes x aft, y starboard, z up, origin at the nose. The aircraft flies towards -x.
 * At angle of attack alpha the drag direction is d = (cos a, 0, sin a) and the lift direction
 * l = (-sin a, 0, cos a). Thrust T acts along the engine axis, tilted up by `tilt` from the -x axis,
 * t = (-cos tau, 0, sin tau), at the thrust point (x_t, z_t). Pitching moment M_y positive nose up;
 * for a force F at r, M_y about the CG = (z - z_cg) F_x - (x - x_cg) F_z.
 *
 * Mass and balance (every mass at its own CG; sums of parts):
 *   OWE      m_owe = m_owe_ref + 2 (m_wing_half - m_wing_half_ref): the structure unit gives the half-wing
 *            box mass; its change from the initial design sits at the wing-box centroid (x_wing, z_wing).
 *   fuel F   split: wing tanks filled first and burned last, centre tank burned first (A320.md):
 *              F <= 2 W:  fuel_wing = F / 2 per side, fuel_centre = 0
 *              F  > 2 W:  fuel_wing = W per side,     fuel_centre = F - 2 W
 *            W = wing tank capacity per side. The split is C0 at F = 2 W; its derivative (and that of the
 *            CG) is taken from the wing branch there, i.e. the left-sided derivative (F <= 2 W is one
 *            closed branch). Tests stay away from the switch.
 *   m = m_owe + payload + F;  x_cg = sum(m_i x_i) / m;  z_cg likewise.
 *
 * Force sums (flight path angle gamma, acceleration along the path a_x, load factor demand n_z):
 *   residual_normal  R_n = L + T sin(alpha + tau) - n_z m g        (steady flight: n_z = cos gamma)
 *   thrust_required  T_req = (D + m g sin gamma + m a_x) / cos(alpha + tau)
 *   residual_moment  M_cg = M_ref + (z_ref - z_cg) F_x,a - (x_ref - x_cg) F_z,a
 *                           + (z_t - z_cg)(-T cos tau) - (x_t - x_cg)(T sin tau)
 *                    with the aerodynamic force F_a = L l + D d acting at the moment reference point.
 *   Weight and the inertia force (m g, m a) act at the CG and give no moment about it; the pitch
 *   acceleration (q-dot) is assumed zero (a trimmed point). The thrust along the path balance is not a
 *   residual: T_req is an output, the master or mission unit compares it with the available thrust.
 *
 * Units SI: N, N m, kg, m, rad, m/s^2. Parameter defaults (trim_params_a320) and their sources are
 * documented there (trim_core.c).
 */
#ifndef TRIM_CORE_H
#define TRIM_CORE_H

#include <stddef.h>

#include "planform.h"

/* Inputs, in this order everywhere (core vectors and the FMU's input value references). */
typedef enum {
    TRIM_IN_LIFT,        /* N, aerodynamic lift L (perpendicular to the path) */
    TRIM_IN_DRAG,        /* N, aerodynamic drag D (along the path, rearward) */
    TRIM_IN_M_REF,       /* N m, aerodynamic pitching moment about the reference point, nose up */
    TRIM_IN_THRUST,      /* N, total thrust of all engines */
    TRIM_IN_ALPHA,       /* rad, angle of attack of the body x axis */
    TRIM_IN_PAYLOAD,     /* kg */
    TRIM_IN_FUEL,        /* kg, total fuel on board */
    TRIM_IN_M_WING_HALF, /* kg, half-wing structural (box) mass from the structure unit */
    TRIM_IN_GAMMA,       /* rad, flight path angle, + climbing */
    TRIM_IN_ACCEL,       /* m/s^2, acceleration along the path */
    TRIM_IN_NZ,          /* -, load factor demand normal to the path */
    TRIM_N_IN
} trim_input;

/* Outputs, in this order. */
typedef enum {
    TRIM_OUT_M_TOTAL,         /* kg */
    TRIM_OUT_X_CG,            /* m */
    TRIM_OUT_Z_CG,            /* m */
    TRIM_OUT_RES_NORMAL,      /* N, R_n (zero when trimmed) */
    TRIM_OUT_RES_MOMENT,      /* N m, M_cg (zero when trimmed) */
    TRIM_OUT_THRUST_REQUIRED, /* N */
    TRIM_OUT_FUEL_WING,       /* kg, fuel in the wing tank of one side (structure unit's fuel_wing) */
    TRIM_OUT_FUEL_CENTRE,     /* kg, fuel in the centre tank */
    TRIM_N_OUT
} trim_output;

typedef struct trim_params {
    double m_owe_ref;       /* kg, operating empty mass of the initial design */
    double x_owe, z_owe;    /* m, its centre of gravity */
    double x_pay, z_pay;    /* m, payload centre of gravity */
    double m_ct_max;        /* kg, centre tank capacity */
    double x_ct, z_ct;      /* m, centre tank fuel centroid */
    double m_wt_max;        /* kg, wing tank capacity per side */
    double x_wt, z_wt;      /* m, wing tank fuel centroid (volume centroid of the box between the spars) */
    double y_wt;            /* m, its spanwise position (informative; symmetric pair gives y_cg = 0) */
    double rho_fuel;        /* kg/m^3, fuel density (informative: the capacities are masses) */
    double m_wing_half_ref; /* kg, half-wing structural mass of the initial design */
    double x_wing, z_wing;  /* m, wing-box centroid, where a change of box mass sits */
    double x_thrust, z_thrust; /* m, thrust point */
    double tilt;            /* rad, engine axis inclination, + thrust line tilted up at the front */
    double x_ref, z_ref;    /* m, aerodynamic moment reference point */
    double g;               /* m/s^2 */
} trim_params;

/* Volume centroid and volume of the wing box between the spars over y in [y0, y1] of the (half) wing:
 * cross-section area A(y) = (rear - front spar) c * (t/c) c, centroid at the box midpoint of the chord
 * plane, x = x_le + (front + rear)/2 c, z = z(y). Exact (Gauss-Legendre on each linear piece). */
void trim_box_centroid(const pf_wing *w, double y0, double y1, double *x, double *y, double *z, double *vol);

/* Fills `p` with the a320 defaults (masses and positions of A320.md, centroids from the planform). */
void trim_params_a320(trim_params *p);

/* Evaluates every output from the inputs; with `jac` (row = output, column = input; may be NULL) the
 * analytic partials. Returns 0, or -1 with a message in err (what was wrong and the value) when an input
 * is outside its domain (negative masses, fuel above capacity, cos(alpha + tilt) <= 1e-6, n_z not
 * finite, ...); outputs are then not written. */
int trim_eval(const trim_params *p, const double in[TRIM_N_IN], double out[TRIM_N_OUT],
              double jac[TRIM_N_OUT][TRIM_N_IN], char *err, size_t err_len);

/* Structural dependency of output o on input i (1 or 0): the sparsity of `jac` for every input value
 * (an entry that is 0 structurally is 0 everywhere; the converse need not hold, e.g. fuel_wing w.r.t.
 * fuel above the tank switch). */
int trim_depends(int o, int i);

const char *trim_input_name(int i);
const char *trim_output_name(int o);

#endif
