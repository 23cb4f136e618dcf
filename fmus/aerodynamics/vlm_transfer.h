/* vlm_transfer.h: the motion/load transfer between the wing stations and the lattice (conserves virtual work).
 *
 * Motion. Each chordwise section (strip) of a deformable surface moves rigidly. Its motion is linear in y
 * between the two stations that bracket the strip's mid-span y_k (weights w_i = (y_{i+1} - y_k)/(y_{i+1} - y_i),
 * w_{i+1} = 1 - w_i; the stations' y are those of pf_wing_stations); strips inboard of station 0 (the side
 * of body, where the box is clamped) do not move. With station motion (u_i, r_i) (m, rad, small rotations)
 * the point x of strip k moves by
 *     u(x) = sum_i w_ki (u_i + r_i x (x - p_i)),  and the strip rotates by theta_k = sum_i w_ki r_i.
 * Loads. A panel force F_k acting at its force point x_k is lumped onto the stations with the transpose of
 * that same map:
 *     F_i = sum_k w_ki F_k,   M_i = sum_k w_ki (x_k - p_i) x F_k   (about the station point p_i),
 * so sum_i (F_i . u_i + M_i . r_i) = sum_k F_k . u(x_k) exactly (a . (b x c) = b . (c x a)).
 * Station arrays are 6 doubles per station (motion: flat, disp[6 i + c]; loads [PF_N_ST][6]): motion (ux, uy, uz, rx, ry, rz), load (fx, fy, fz, mx, my, mz).
 */
#ifndef VLM_TRANSFER_H
#define VLM_TRANSFER_H

#include "planform.h"
#include "vlm_geom.h"

typedef struct vlm_transfer {
    int n_strip;
    int *i0;           /* per strip: lower station index, or -1 if the strip does not move */
    double *w0;        /* weight of station i0 (station i0 + 1 gets 1 - w0) */
    double p[PF_N_ST][3]; /* m, station points */
} vlm_transfer;

/* Builds the weights for the deformable surfaces of g. Returns 0 or -1 (no memory). */
int vlm_transfer_build(vlm_transfer *t, const vlm_geom *g, const pf_stations *st);
void vlm_transfer_free(vlm_transfer *t);

/* theta (3 per panel) = rotation of each panel's strip; zero for fixed strips. */
void vlm_transfer_rotations(const vlm_transfer *t, const vlm_geom *g, const double *disp, double *theta);
/* u (3 per panel) = displacement of each panel's force point. */
void vlm_transfer_displacements(const vlm_transfer *t, const vlm_geom *g, const double *disp, double *u);
/* load = the transposed map applied to the panel forces F (3 per panel, at the force points). */
void vlm_transfer_loads(const vlm_transfer *t, const vlm_geom *g, const double *F, double load[PF_N_ST][6]);

#endif
