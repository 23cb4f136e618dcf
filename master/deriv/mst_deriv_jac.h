/* mst_deriv_jac.h: the station interface Jacobian of a converged trimmed aeroelastic point, dense.
 *
 * State u = (q, alpha, delta_e): q the 120 station motions (the aero unit's disp inputs, m and rad).
 * Residuals r = (r_q, r_t):
 *   r_q = q - S_disp(F_load(q, alpha, delta_e, M, h), nz_s(alpha, nz, accel, gamma), fuel_wing, x)
 *   r_t = (R_n, R_m)(lift, drag, pitching moment, alpha, thrust, m_wing_half(x), payload, fuel, gamma,
 *                    accel, nz),  thrust = Trim's thrust_required (thrust_from_trim) or the input
 * with nz_s = nz cos(alpha) - (accel / g + sin(gamma)) sin(alpha) (mst_point.c), fuel_wing Trim's output
 * and m_wing_half Structure's mass (both connections of the case). Inputs z = (the 8 point inputs,
 * mst_dpt_in order, then Structure's design x[0..n_x-1]). Outputs y (mst_dj_y order): drag, lift,
 * alpha, delta_e, thrust_required, R_n, R_m, mass, then (with criteria) Structure's 380 per-patch
 * criteria (g_stress[e,w] e-major, then g_panel[e,p], g_stringer[e,p]) and ks_stress, ks_panel,
 * ks_stringer.
 *
 * Formed column by column from the units' forward directional derivatives (FMI 2.0 has no reverse
 * mode): aero once per motion, alpha, delta_e (and Mach, altitude with flight columns), Structure once
 * per load, nz, fuel_wing and design variable, Trim once per input; the chain rule through the
 * connections is applied here on dense matrices. r_u (122 x 122) is factorised once (LAPACK dgetrf);
 * every total derivative is then a dense solve with this factor.
 */
#ifndef MST_DERIV_JAC_H
#define MST_DERIV_JAC_H

#include <stddef.h>

#include "mst_deriv_point.h"

#define MST_DJ_NQ 120                  /* station motions: 20 stations x 6 (planform.h PF_N_ST) */
#define MST_DJ_NU (MST_DJ_NQ + 2)      /* state: motions, alpha, delta_e */
#define MST_DJ_N_CRIT 383              /* Structure's 152 + 114 + 114 per-patch criteria + 3 KS (README) */

enum { MST_DJ_Y_DRAG, MST_DJ_Y_LIFT, MST_DJ_Y_ALPHA, MST_DJ_Y_DELTA_E, MST_DJ_Y_THRUST_REQUIRED, MST_DJ_Y_RN,
       MST_DJ_Y_RM, MST_DJ_Y_MASS, MST_DJ_Y_CRIT0 };

typedef struct mst_deriv_counts {
    int aero_dirders;      /* directional-derivative calls of each unit */
    int struct_dirders;
    int trim_dirders;
    int factorisations;    /* dense LU of the interface Jacobian */
    int solves;            /* right-hand sides solved with it */
} mst_deriv_counts;

typedef struct mst_deriv_jac {
    size_t n_x;            /* design variables among the inputs */
    size_t n_z;            /* MST_DPT_N_IN + n_x */
    size_t n_y;            /* MST_DJ_Y_CRIT0, + MST_DJ_N_CRIT with criteria */
    int with_mach;         /* Mach and altitude columns formed (the Mach one assembles the lattice's d/dMach) */
    double *r_u;           /* n_u x n_u, column-major: d r / d u */
    double *r_z;           /* n_u x n_z, column-major */
    double *y_u;           /* n_y x n_u, column-major */
    double *y_z;           /* n_y x n_z, column-major */
    double y[MST_DJ_Y_CRIT0 + MST_DJ_N_CRIT]; /* output values at the point (crit only with criteria) */
    double *lu;            /* LU factor of r_u (n_u x n_u) and pivots */
    int *ipiv;
    mst_deriv_counts counts;
} mst_deriv_jac;

/* Forms the Jacobians at the converged point the units hold (right after mst_point_trim with the same in
 * and set, or after mst_point_residual for the study's untrimmed evaluation). n_x: design variables
 * (0..Structure's count); with_crit: criteria rows; with_mach: Mach and altitude columns (else zero).
 * Factorises r_u. Returns 0, or -1 with err (j is then empty and may be freed). */
int mst_deriv_jac_form(mst_system *s, const mst_point_in *in, size_t n_x, int with_crit, int with_mach,
                       mst_deriv_jac *j, char *err, size_t err_len);
void mst_deriv_jac_free(mst_deriv_jac *j);

/* Nested trim (u implicit): total dy/dz (n_y x n_z, column-major, into dydz) by the direct method,
 * n_z solves. */
int mst_deriv_jac_direct(mst_deriv_jac *j, double *dydz);
/* The same, and (dudz not NULL) the state's total derivative du/dz (MST_DJ_NU x n_z, column-major): the
 * station motions' (the validity constraint's rotations) and the trim's. */
int mst_deriv_jac_direct_state(mst_deriv_jac *j, double *dydz, double *dudz);
/* Nested trim: the gradient of w^T y (w of length n_y) w.r.t. z by one adjoint solve. */
int mst_deriv_jac_adjoint(mst_deriv_jac *j, const double *w, double *dfdz);

/* Study formulation (alpha, delta_e are inputs, only the motions are solved): the total derivative of
 * y (rows n_y) and of (R_n, R_m) w.r.t. p = (alpha, delta_e, z) (2 + n_z columns, column-major) with the
 * motions' 120 x 120 block factorised separately (counted). dydp holds n_y x (2 + n_z). */
int mst_deriv_jac_study(mst_deriv_jac *j, double *dydp);
/* The same, and (dqdp not NULL) the motions' total derivative dq/dp (MST_DJ_NQ x (2 + n_z), column-major). */
int mst_deriv_jac_study_state(mst_deriv_jac *j, double *dydp, double *dqdp);

/* Value references the interface equations use. */
typedef struct mst_deriv_vrs {
    unsigned a_known[MST_DJ_NQ + 4]; /* aero inputs: disp (120), alpha, delta_e, mach, altitude */
    unsigned a_out[MST_DJ_NQ + 3];   /* aero outputs: load (120), lift, drag, pitching_moment */
    unsigned *s_known;               /* structure inputs: load (120), nz, fuel_wing, x[0..n_x-1] */
    unsigned *s_out;                 /* structure outputs: disp (120), mass, criteria (with criteria) */
    unsigned t_known[11];            /* trim: lift, drag, m_ref, alpha, thrust, m_wing_half, payload, fuel,
                                      * gamma, accel, nz */
    unsigned t_out[4];               /* trim: residual_normal, residual_moment, thrust_required, fuel_wing */
} mst_deriv_vrs;
int mst_deriv_vrs_open(mst_system *s, size_t n_x, int with_crit, mst_deriv_vrs *v, char *err, size_t err_len);
void mst_deriv_vrs_close(mst_deriv_vrs *v);

/* Structure's design variable count (x[0], x[1], ... inputs; counted once per system). */
size_t mst_deriv_n_design(mst_system *s);

/* What the derivative layer keeps with a system (its mst_system_cache; freed by mst_system_close):
 * Structure's design count, the interface's value references and the units' dependency patterns per
 * (n_x, with_crit) (mst_deriv_jac_form), and a slot for the Newton point's solver. NULL when out of memory. */
typedef struct mst_deriv_sys_cache mst_deriv_sys_cache;
mst_deriv_sys_cache *mst_deriv_sys_cache_get(mst_system *s);
/* The Newton solver's slot (NULL until set); free_fn frees what it holds when the system closes. */
void **mst_deriv_sys_cache_newton(mst_deriv_sys_cache *c, void (*free_fn)(void *));
/* Sets Structure's design x[0..n_x-1] (m, m^2). Returns 0, or -1 with err. */
int mst_deriv_set_design(mst_system *s, const double *x, size_t n_x, char *err, size_t err_len);
int mst_deriv_get_design(mst_system *s, double *x, size_t n_x, char *err, size_t err_len);
/* Value references of Structure's x[0..n_x-1], and of its criteria in the order above (MST_DJ_N_CRIT). */
int mst_deriv_design_vrs(mst_system *s, unsigned *vr, size_t n_x, char *err, size_t err_len);
int mst_deriv_criteria_vrs(mst_system *s, unsigned vr[MST_DJ_N_CRIT], char *err, size_t err_len);

#endif
