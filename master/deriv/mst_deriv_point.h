/* mst_deriv_point.h: total derivatives of one converged trimmed aeroelastic point (coupled adjoint).
 *
 * The point's state is u = (motions q of the stations, alpha, delta_e) with residuals
 *   r_q = q - S(F(q, alpha, delta_e, flight, x), x)   (Structure's motions under Aerodynamics' loads)
 *   r_t = (R_n, R_m)(F, m_wing_half(x), ...)          (Trim's normal-force and moment residuals)
 * The station interface Jacobian dr/du (about 116 x 116) is formed from the units' directional
 * derivatives and factorised densely with LAPACK. One function of interest f = sum_k w[k] out_k needs one
 * adjoint solve (dr/du)^T lambda = df/du and then df/dz = pf/pz - lambda^T pr/pz for every input z: the
 * adjoint method, because there are many inputs (8 point inputs + ~266 design variables) and one output
 * combination. Structure's mass output reaches Trim through m_wing_half, so the design's mass effect on
 * the trim is included.
 */
#ifndef MST_DERIV_POINT_H
#define MST_DERIV_POINT_H

#include <stddef.h>

#include "mst_point.h"

typedef enum { MST_DPT_MACH, MST_DPT_ALTITUDE, MST_DPT_GAMMA, MST_DPT_ACCEL, MST_DPT_NZ,
               MST_DPT_PAYLOAD, MST_DPT_FUEL, MST_DPT_THRUST, MST_DPT_N_IN } mst_dpt_in;
typedef enum { MST_DPT_DRAG, MST_DPT_LIFT, MST_DPT_ALPHA, MST_DPT_DELTA_E, MST_DPT_THRUST_REQUIRED,
               MST_DPT_N_OUT } mst_dpt_out;
/* At a converged trimmed aeroelastic point (call right after mst_point_trim returned 0 with the same
 * in and set, the units untouched since): the total derivative of f = sum_k w[k] out_k, alpha and
 * delta_e re-trimmed implicitly (trim nested), with respect to the point's inputs (d_in, indexed by
 * mst_dpt_in; d_in[MST_DPT_THRUST] is 0 when in->thrust_from_trim) and to Structure's design inputs
 * x[0..n_x-1] (d_x; may be NULL). Returns 0, or -1 with err. */
int mst_deriv_point_adjoint(mst_system *s, const mst_point_in *in, const mst_point_settings *set,
                            const double w[MST_DPT_N_OUT], double d_in[MST_DPT_N_IN], double *d_x,
                            size_t n_x, char *err, size_t err_len);

/* Notes on the above: d_in may be NULL (then neither the Mach nor the altitude column is formed: the Mach
 * one assembles the lattice's Mach derivative, 3 assemblies' worth, once per Mach number). Counts: about
 * 64 aero, 382 structure and 11 trim directional derivatives, one 122 x 122 LU, one transposed solve
 * (mst_deriv_jac.h). The load cases' criteria (direct method) are in mst_deriv_loads.h, the sampled
 * objectives and the Breguet range (adjoint) in mst_deriv_samples.h, the Newton point in
 * mst_deriv_newton.h. */

#endif
