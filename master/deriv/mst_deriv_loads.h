/* mst_deriv_loads.h: the load cases' criteria and their exact Jacobians w.r.t. Structure's design, in both
 * trim formulations, and OWE with its gradient.
 *
 * Criteria per load case (MST_DJ_N_CRIT = 383, the order of mst_deriv_jac.h): Structure's 380 per-patch
 * criteria g_stress, g_panel, g_stringer (each a KS over its patch's points, <= 0 feasible) and the three
 * KS aggregates. A load case's point is mst_point_in_load_case (steady manoeuvre, thrust from the trim,
 * the case file's payload and fuel held fixed when the design changes).
 *
 * Nested formulation (trimmed at every analysis): alpha_i, delta_e_i are implicit functions of x through
 * R_n = R_m = 0; dg/dx by the direct method on the 122 x 122 interface Jacobian: n_x right-hand sides
 * against 383 criteria (the adjoint would need 383), and either way the n_x structure directional
 * derivatives w.r.t. x are needed to form dr/dx (FMI 2.0 has forward derivatives only).
 * Study formulation (alpha_i, delta_e_i design variables, R_n, R_m equality constraints): the FSI alone at
 * the given (x, alpha_i, delta_e_i), no trim; g and R_i with their Jacobians w.r.t. x and (alpha_i,
 * delta_e_i) by the direct method on the motions' 120 x 120 block (n_x + 2 right-hand sides).
 * At a trimmed point the two agree: dg/dx|nested = dg/dx|study - dg/dp (dR/dp)^-1 dR/dx (deriv.loads).
 *
 * OWE = the case's m_owe_ref + 2 (m_wing_half(x) - m_wing_half_ref) (Trim's mass model, the half wing
 * mirrored), its gradient 2 dmass/dx from Structure's directional derivatives.
 */
#ifndef MST_DERIV_LOADS_H
#define MST_DERIV_LOADS_H

#include <stddef.h>

#include "mst_deriv_jac.h"

/* Station rotations per load case: rx, ry, rz of the 20 stations (station-major), the converged motions the
 * aero unit holds (mst_point refuses a state whose largest |rotation| exceeds the case's rotation_max). */
#define MST_DL_N_ROT (3 * MST_DJ_NQ / 6)

typedef struct mst_deriv_lc_result {
    size_t n_cases, n_x;
    size_t *cases;          /* indices into the case's load cases */
    double *g;              /* n_cases x 383: criteria (-), case-major */
    double *alpha, *delta_e; /* n_cases: rad (nested: the trim's; study: the given values) */
    double *residual;       /* n_cases x 2: R_n (N), R_m (N m) (nested: ~0) */
    double *rot;            /* n_cases x MST_DL_N_ROT: station rotations (rad) */
    double *drot_dx;        /* with derivatives: n_cases blocks of MST_DL_N_ROT x n_x, column-major (rad per
                               unit of x; nested: total, study: alpha and delta_e held) */
    double *drot_dp;        /* study with derivatives: n_cases blocks of MST_DL_N_ROT x 2 (alpha, delta_e) */
    /* nested (trimmed) */
    double *dg_dx;          /* n_cases blocks of 383 x n_x, column-major: total dg/dx */
    /* study (alpha_i, delta_e_i variables); NULL for the nested formulation or without derivatives */
    double *dg_dp;          /* n_cases blocks of 383 x 2 (alpha, delta_e), column-major */
    double *dr_dx;          /* n_cases blocks of 2 x n_x, column-major: d(R_n, R_m)/dx */
    double *dr_dp;          /* n_cases blocks of 2 x 2, column-major: d(R_n, R_m)/d(alpha, delta_e) */
    mst_deriv_counts counts; /* summed over the cases */
    double seconds_derivatives; /* wall time of forming and solving (not the analyses) */
    double cpu_seconds_derivatives; /* the same in CPU time of the process */
} mst_deriv_lc_result;

void mst_deriv_lc_result_free(mst_deriv_lc_result *r);

/* Nested: trims the load cases cases[0..n_cases-1] (NULL: all of the case, in order) at the design the
 * system holds, each warm-started from the previous one, with settings set; with_derivs: dg_dx. Returns 0,
 * or -1 with err naming the load case. */
int mst_deriv_loads_nested(mst_system *s, const mst_point_settings *set, const size_t *cases, size_t n_cases,
                           size_t n_x, int with_derivs, mst_deriv_lc_result *r, char *err, size_t err_len);

/* Study: the load cases at the design the system holds and the given alpha[i], delta_e[i] (rad), FSI only
 * (set->fsi_tol), no trim; g, residual and, with_derivs, dg_dx (the motions solved, alpha and delta_e
 * held), dg_dp, dr_dx, dr_dp. This is also the study's evaluation without trimming (with_derivs 0). */
int mst_deriv_loads_study(mst_system *s, const mst_point_settings *set, const size_t *cases, size_t n_cases,
                          const double *alpha, const double *delta_e, size_t n_x, int with_derivs,
                          mst_deriv_lc_result *r, char *err, size_t err_len);

/* OWE (kg) at the design the system holds and, if grad is not NULL, d OWE / dx[0..n_x-1] (kg per m or m^2). */
int mst_deriv_owe(mst_system *s, size_t n_x, double *owe, double *grad, char *err, size_t err_len);

#endif
