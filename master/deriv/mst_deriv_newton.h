/* mst_deriv_newton.h: the trimmed aeroelastic point by Newton on the whole station interface: the motions q
 * with alpha and delta_e together, u = (q, alpha, delta_e), residual r(u) of mst_deriv_jac.h.
 *
 * Each iteration evaluates r at u (one aerodynamic evaluation at the current Mach number, one structural
 * solve, Trim) and steps u -= J^-1 r with the dense LU of the interface Jacobian J. J is formed
 * (mst_deriv_jac_form: one aero directional derivative per station rotation, alpha and delta_e, one
 * structure one per load, nz, fuel_wing) only when the cache has none or the scaled residual fell by less
 * than a factor 4 in the last step; otherwise the previous point's factor is reused, across points, Mach
 * numbers and load factors (a chord step: the iteration contracts by ||I - J_old^-1 J||); a reused
 * factor whose step leaves the lattice's alpha or delta_e range, or has to be shortened to stay inside the
 * aero unit's rotations, is replaced by a fresh one at the current iterate and the step is taken again. Convergence: max|r_q| < fsi_tol (m,
 * rad) and the trim residuals below trim_tol relative (mst_point.h), the same test as Gauss-Seidel's, held
 * to 1/100 of those tolerances (the chord steps are cheap; see MST_DN_STOP in the .c file).
 * Checks as in mst_point.c: alpha and delta_e within the case's lattice range, the converged rotations
 * within the small-rotation validity; a failure returns -1 with the residual history.
 */
#ifndef MST_DERIV_NEWTON_H
#define MST_DERIV_NEWTON_H

#include <stddef.h>

#include "mst_deriv_jac.h"

typedef struct mst_deriv_newton {
    mst_system *sys;       /* the system the cache belongs to (not owned) */
    mst_deriv_vrs v;
    unsigned tr_mtot, tr_xcg, st_tipd, st_tipt; /* value references of the outputs mst_point_out reports */
    double g, c_ref;       /* m/s^2, m */
    int have_lu;
    double lu[MST_DJ_NU * MST_DJ_NU];
    int ipiv[MST_DJ_NU];
    mst_deriv_counts counts; /* summed over the solves */
    int evaluations;       /* residual evaluations, summed */
} mst_deriv_newton;

/* An empty cache for system s. Returns 0, or -1 with err. */
int mst_deriv_newton_open(mst_system *s, mst_deriv_newton *nw, char *err, size_t err_len);
void mst_deriv_newton_close(mst_deriv_newton *nw);

/* Solves one point like mst_point_trim (warm start from the units' current inputs), with Newton. */
int mst_deriv_newton_trim(mst_deriv_newton *nw, const mst_point_in *in, const mst_point_settings *set,
                          mst_point_out *out, char *err, size_t err_len);

/* mst_deriv_newton_trim with the cache kept in the system (mst_system_cache; created on first use): what
 * mst_point_trim calls when the case's settings.point_solver is "newton". */
int mst_deriv_newton_trim_system(mst_system *s, const mst_point_in *in, const mst_point_settings *set,
                                 mst_point_out *out, char *err, size_t err_len);

#endif
