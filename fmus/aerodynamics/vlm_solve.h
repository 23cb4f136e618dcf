/* vlm_solve.h: influence matrices of the horseshoe lattice with the symmetry image and Prandtl-Glauert
 * compressibility, their LU factorisation (LAPACK dgetrf, reused for every right-hand side) and the
 * Trefftz-plane induced-drag form.
 *
 * Equations. Linearised subsonic potential flow: beta^2 phi_xx + phi_yy + phi_zz = 0, beta = sqrt(1 - M^2).
 * With xi = x / beta (Goethert / Prandtl-Glauert) it is Laplace's equation in (xi, y, z), so each horseshoe
 * is evaluated by the incompressible Biot-Savart law on the geometry stretched by 1/beta in x, and the
 * physical perturbation velocity is (u, v, w) = (U / beta, V, W) from the stretched-space velocity
 * (U, V, W). Circulation (the potential jump) is the same in both spaces, and the Kutta-Joukowski force
 * rho V x Gamma holds in linearised subsonic flow, so the forces use the physical geometry. For a 2-D
 * flat plate this gives cl_alpha = 2 pi / beta (the Prandtl-Glauert rule); see tests/aerodynamics.
 * Trust: the small-perturbation model fails once the flow turns locally supersonic (above the critical
 * Mach, about 0.7 for the A320 wing at cruise lift: shocks are not represented, only the Korn wave-drag
 * estimate of vlm_drag.h is added), and the 1/beta growth is unreliable above M ~ 0.85; the solver
 * refuses M >= 0.95 (beta -> 0).
 *
 * Boundary condition at control point i (unit normal n_i): (U_onset,i + sum_j Gamma_j v_ij) . n_i = 0,
 * i.e. A Gamma = rhs with A_ij = n_i . v_ij (v_ij: physical velocity of unit horseshoe j and its image in
 * y = 0 at control point i) and rhs_i = -U_onset,i . n_i. A depends only on the geometry and Mach; new
 * flight states (alpha, q, delta_e, structural rotations) change only rhs (see vlm_model.h).
 *
 * Unit horseshoe j (bound a -> b, legs to x = +infinity), Biot-Savart (Katz and Plotkin, Low-Speed
 * Aerodynamics, 2nd ed., eq. 10.115 and the semi-infinite limit):
 *   segment P1 -> P2 at P: v = (r1 x r2)/|r1 x r2|^2 r0 . (r1/|r1| - r2/|r2|) / (4 pi),
 *   semi-infinite from A along +x: v = (x_hat x r)/|x_hat x r|^2 (1 + r_x/|r|) / (4 pi),  r = P - A,
 *   horseshoe = segment(a, b) + semi(b) - semi(a); image: a, b mirrored, orientation reversed.
 * Points on a vortex line (|r1 x r2| <= 1e-10 |r1| |r2|, the sine of the angle the segment subtends) get
 * no velocity from it; semi-infinite lines likewise (|x_hat x r| <= 1e-10 |r|).
 *
 * Mach derivatives. dA/dbeta and dB/dbeta are computed on demand: by the column path, differentiated by hand
 * (in the stretched space every relative x coordinate is r_x = (x_P - x_A) / beta, so d r_x / d beta =
 * -r_x / beta while r_y, r_z stay; the chain rule through the kernel), and by the direct path with the
 * complex step (the kernel evaluated in complex arithmetic at beta + i h, h = 1e-20; imag / h is the
 * derivative to round-off, with no truncation or cancellation error), which is the reference of the first.
 *
 * Trefftz plane (far wake, normal to x): the trailing legs of strip s (which all panels of the strip
 * share) become 2-D vortices of strength Gamma_s = sum of its panels' Gamma at the strip edges pa, pb.
 * The induced drag of the half model is D_i = (rho/2) sum_s Gamma_s ((w_s x l_s) . x_hat) with w_s the
 * Trefftz-plane velocity at the strip midpoint and l_s the strip's y-z extent: D_i = (rho/2) G^T Q G.
 */
#ifndef VLM_SOLVE_H
#define VLM_SOLVE_H

#include <stddef.h>

#include "vlm_geom.h"

typedef struct vlm_system {
    int n;          /* panels */
    int ns;         /* strips */
    double beta;    /* sqrt(1 - M^2) of the factorisation */
    double *lu;     /* n x n, column-major LU of A (dgetrf) */
    int *ipiv;
    int image;      /* 1: symmetry images included */
    int assembly;   /* VLM_ASSEMBLY_*: how A, B and their Mach derivatives are assembled */
    double *dA;     /* n x n, column-major dA/dbeta; NULL until vlm_system_mach_derivatives */
    int have_d;     /* dA, dB hold this Mach number's derivatives (their memory outlives a rebuild) */
    double *B;      /* 3 x n x n, by columns: B[(c n + j) n + i] = component c of v at force point i of unit Gamma_j */
    double *dB;     /* its derivative w.r.t. beta; NULL until vlm_system_mach_derivatives */
    double *Q;      /* ns x ns, row-major Trefftz form */
    double *work;   /* n, scratch of vlm_induced */
} vlm_system;

/* Assembly methods. COLUMNS (the default): one source horseshoe at all targets at a time, in loops the
 * compiler vectorises, with the inverse distances and trailing legs evaluated once per lattice node
 * (shared by the two strips that meet there); it equals DIRECT up to rounding. DIRECT: the horseshoe formula for every
 * (target, source) pair, kept as the reference the default is tested and benchmarked against. */
enum { VLM_ASSEMBLY_COLUMNS = 0, VLM_ASSEMBLY_DIRECT = 1 };

/* Assembles and factorises for Mach number mach (0 <= mach < 0.95); image = 1 adds the mirror image in
 * y = 0 of every horseshoe (half model), 0 models exactly the panels given (full model). Returns 0, or -1 with a message. The
 * caller frees with vlm_system_free. vlm_system_build uses VLM_ASSEMBLY_COLUMNS. */
int vlm_system_build(vlm_system *s, const vlm_geom *g, double mach, int image, char *err, size_t err_len);
int vlm_system_build_with(vlm_system *s, const vlm_geom *g, double mach, int image, int assembly, char *err,
                          size_t err_len);
void vlm_system_free(vlm_system *s);
/* Re-assembles and factorises at a new Mach number in the memory of s (built before for the same lattice,
 * or zeroed: then as vlm_system_build_with), so a new Mach number touches no fresh pages; the Mach
 * derivatives are marked stale (vlm_system_mach_derivatives re-assembles them in their memory). On failure
 * s is freed. */
int vlm_system_rebuild(vlm_system *s, const vlm_geom *g, double mach, int image, int assembly, char *err,
                       size_t err_len);

/* Computes dA/dbeta and dB/dbeta if not yet there, with the system's assembly method (columns, by hand:
 * about 3 times the real column assembly; direct, complex step: about 10 times the real direct one, 8 to
 * 11 times the column derivative; bench_aero), so it is done only when a Mach derivative is asked for.
 * Returns 0 or -1 (no memory). */
int vlm_system_mach_derivatives(vlm_system *s, const vlm_geom *g);

/* Solves A x = b in place for nrhs right-hand sides stored one after another (n each). */
int vlm_system_solve(const vlm_system *s, double *b, int nrhs);

/* w (3 n, force-point velocities, interleaved x y z per panel) += B gamma; with use_dB, w += dB gamma
 * (requires vlm_system_mach_derivatives). */
void vlm_induced(const vlm_system *s, const double *gamma, double *w, int use_dB);
/* vlm_induced for nd circulations at once: gamma n x nd (column d at gamma + d n), w 3n per direction (at
 * w + 3 n d), tmp n x nd scratch; one matrix product (dgemm) per velocity component. */
void vlm_induced_n(const vlm_system *s, const double *gamma, int nd, double *w, double *tmp, int use_dB);
/* y (n) += dA/dbeta gamma (requires vlm_system_mach_derivatives). */
void vlm_dA_times(const vlm_system *s, const double *gamma, double *y);
/* Trefftz form g1^T Q g2 over strip circulations. */
double vlm_trefftz(const vlm_system *s, const double *g1, const double *g2);
/* Strip circulations: gs[s] = sum of gamma over the panels of strip s. */
void vlm_strip_gamma(const vlm_geom *g, const double *gamma, double *gs);

#endif
