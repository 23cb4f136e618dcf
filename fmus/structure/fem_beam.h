/* fem_beam.h: 6-DOF Euler-Bernoulli beam element along a straight segment of the box reference axis.
 *
 * Equations (element frame e1 along the axis, e2 forward, e3 = e1 x e2 up; s in [0, L]):
 *   generalised strains  eps = du1c/ds (axial strain at the centroid), k1 = dth1/ds (twist rate),
 *                        k2 = dth2/ds = -d2u3/ds2, k3 = dth3/ds = d2u2/ds2 (curvatures about e2, e3);
 *   axial strain at (xi, zeta): e(xi, zeta) = eps + k2 (zeta - zeta_c) - k3 (xi - xi_c);
 *   resultants N = EA eps, M1 = GJ k1, M2 = E (I_zz k2 - I_xz k3), M3 = E (-I_xz k2 + I_xx k3);
 *   strain energy U = 1/2 int [eps k1 k2 k3] D [eps k1 k2 k3]^T ds.
 * Interpolation: linear axial and twist, cubic Hermite transverse (u2, th3) and (u3, -th2). With loads only
 * at nodes this is the exact Euler-Bernoulli solution (moments linear, shear and torque constant in an
 * element), hence the cantilever closed forms to round-off. Shear deformation is neglected (slender box:
 * span / box height > 15 everywhere on the a320 wing).
 * Node DOFs are (u, th) of the reference-axis point in body axes. The element itself lives on the section's
 * elastic lines through rigid offsets (as a NASTRAN CBEAM with neutral-axis and shear-centre offsets): the
 * axial DOF at the centroid, u1c = u1 + th2 zeta_c - th3 xi_c (extension and bending uncoupled and exact for
 * an offset centroid), the transverse DOFs at the shear centre, u2s = u2 - th1 zeta_s, u3s = u3 + th1 xi_s
 * (a shear force through the shear centre bends without twisting; the Euler-Bernoulli constraint holds
 * for the shear-centre line). Rotations are common to the rigid section.
 * Units: SI (m, rad, N, Pa).
 */
#ifndef FEM_BEAM_H
#define FEM_BEAM_H

#include "fem_section.h"

typedef struct fem_elem {
    double len;       /* m */
    double r[3][3];   /* rows e1, e2, e3 of the element frame in body axes */
} fem_elem;

/* Element frame from the two node points (m). Returns 0, or -1 if the nodes coincide or the axis is
 * parallel to body x. */
int fem_beam_frame(fem_elem *el, const double pa[3], const double pb[3]);

/* Element stiffness in body axes (12 x 12 row-major, node a DOFs 0..5, node b 6..11). */
void fem_beam_stiffness(const fem_elem *el, const fem_props *p, double e_mod, double g_mod, double *k);

/* out = (dK/dp . dp) u for body-axis element displacements u[12] (exact directional derivative). */
void fem_beam_dk_mul(const fem_elem *el, const fem_props *p, const fem_props *dp, double e_mod, double g_mod,
                     const double *u, double *out);

/* Generalised strains (eps, k1, k2, k3) at s in [0, L] from body-axis element displacements u[12]. */
void fem_beam_strain(const fem_elem *el, const fem_props *p, const double *u, double s, double g4[4]);

/* Directional derivative of fem_beam_strain for a change dp of the section and du of the displacements. */
void fem_beam_dstrain(const fem_elem *el, const fem_props *p, const fem_props *dp, const double *u,
                      const double *du, double s, double dg4[4]);

/* Fast form of fem_beam_dstrain at both ends (s = 0 and s = L) for one element: v = the element's local
 * displacements (R u, 12, from fem_beam_local) of the linearisation point, du in body axes. */
void fem_beam_local(const fem_elem *el, const double *u, double *v);
void fem_beam_dstrain_ends(const fem_elem *el, const fem_props *p, const fem_props *dp, const double *v,
                           const double *du, double dg[2][4]);

#endif
