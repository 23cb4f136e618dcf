/* mst_deriv_mission_coupled.h: total derivatives of the fully coupled mission (the trimmed aeroelastic
 * point as the analysis) w.r.t. Structure's design variables x and the study's 12 mission design variables.
 *
 * The reverse sweep of mst_deriv_mission.h with, at every analysis, the point adjoint of
 * mst_deriv_point.h (f = Mission's drag input D + T (1 - cos(alpha + tilt)), mst_mission_coupled.h: one
 * adjoint of D + T sin(alpha + tilt) alpha, linearised at the point, plus the explicit (1 - cos) in d/dT;
 * its derivative w.r.t. the point's inputs and x, trim nested), called right after the trimmed point
 * converged. Structure's design reaches the mission twice: through the drag at
 * every point (stiffness changes the in-flight shape; mass changes the trim: the point adjoint's d/dx),
 * and through the OEM of Mission.fmu, m_oem = m_owe_ref + 2 (m_wing_half(x) - m_wing_half_ref) (A320.md),
 * chained with Structure's mass directional derivatives. The initial fuel is a design variable of its
 * own (A320.md: designs on the fixed profile take off with the initial design's fuel), so fixed_fuel0
 * (kg, > 0) overrides mst_mission_coupled_prepare's value and is held when x moves.
 */
#ifndef MST_DERIV_MISSION_COUPLED_H
#define MST_DERIV_MISSION_COUPLED_H

#include <stddef.h>

#include "mst_deriv_mission.h"
#include "mst_mission_coupled.h"

typedef struct mst_deriv_mission_coupled {
    mst_deriv_mission m;                            /* values; d/dP; d/dx through the drag only */
    double d_design[MST_DMS_N][MST_DMS_N_DESIGN];   /* the 12 mission design variables (mst_dms_design_name) */
    double *d_struct;                               /* MST_DMS_N rows of n_x: d/dx total (drag and OEM) */
    size_t n_x;
    mst_mission_result res;                         /* the mission flown */
    double t_analysis, t_derivative;                /* s, wall time: the flight with its recording; the
                                                     * point adjoints are inside it, timed apart */
    double t_adjoint;                               /* s, the point adjoints' share of t_analysis */
} mst_deriv_mission_coupled;

/* Prepares the system's Mission unit for program p (mst_mission_coupled_prepare), sets the initial fuel
 * to fixed_fuel0 when > 0 and the point settings to pset (NULL: the case's), flies the mission with set (set->t_est > 0, tape ignored: one is made here)
 * recording, and sweeps back. n_x: Structure's design variables taken into account (0: none; at most
 * mst_deriv_n_design). Returns 0, or -1 with err. Free with mst_deriv_mission_coupled_free. */
int mst_deriv_mission_coupled_run(mst_system *s, const mst_mission_program *p, const mst_mission_settings *set,
                                  const mst_point_settings *pset, double fixed_fuel0, size_t n_x,
                                  mst_deriv_mission_coupled *d, char *err, size_t err_len);
void mst_deriv_mission_coupled_free(mst_deriv_mission_coupled *d);

/* The same mission without recording (for differences and convergence tables): res as mst_mission_run. */
int mst_deriv_mission_coupled_fly(mst_system *s, const mst_mission_program *p, const mst_mission_settings *set,
                                  const mst_point_settings *pset, double fixed_fuel0, mst_mission_result *res,
                                  char *err, size_t err_len);

/* The analysis' derivative callback (mst_mission_aero_deriv_fn) for mst_mission_coupled_aero: user is the
 * mst_mission_coupled. */
int mst_deriv_mission_coupled_aero_deriv(void *user, const mst_mission_point *p, const mst_mission_aero *a,
                                         double d_point[MST_MPT_N], double *d_x, size_t n_x, char *err,
                                         size_t err_len);

#endif
