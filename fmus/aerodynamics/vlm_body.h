/* vlm_body.h: empirical fuselage pitching moment (Gilruth-White / Raymer), added to the lattice's moment.
 *
 * The lattice models the wing (with its carry-through inside the fuselage) and the HTP only; a slender
 * body in a lifting flow carries almost no net lift but a destabilising (nose-up with alpha) Munk moment,
 * amplified by the wing's upwash ahead of it. The classical empirical form (Gilruth and White, NACA
 * Report 711, 1941; Perkins and Hage, Airplane Performance, Stability and Control, 1949, sec. 5-5;
 * Raymer, Aircraft Design: A Conceptual Approach, 5th ed., eq. 16.25 and fig. 16.14):
 *   dCm/dalpha_fus = K_f w_f^2 L_f / (S_ref c_ref)          per deg (per rad: times 180/pi)
 *   K_f(x0) = 0.01 - 0.063 x0 + 0.211 x0^2                 per deg, x0 in [0.10, 0.62]
 *   x0 = x_qc,root / L_f, the wing-root quarter chord from the nose as a fraction of the fuselage length;
 *   the root chord is the wing's centreline section (planform.h: the section the fuselage intersects).
 * The quadratic is a fit of Raymer's fig. 16.14 curve (as digitised for FAST-OAD-CS23, ONERA/ISAE-SUPAERO,
 * module fuselage pitch moment factor); outside [0.10, 0.62], the range of the figure, x0 is clamped
 * (vlm_body_build reports that it clamped). w_f is the maximum fuselage width, L_f its length.
 *   Cm_fus = Cm0_fus + dCm/dalpha_fus alpha       (alpha of the body x axis, rad)
 * Cm0_fus: the fuselage's zero-lift moment; 0 by default (axisymmetric body whose axis is the x axis, so
 * its zero-lift angle is alpha = 0; the aft-body upsweep and the nose droop of the real A320 are not
 * modelled), kept as a documented parameter.
 * Assumptions: incompressible (Raymer gives no Mach correction: the term is the same at every Mach); no
 * pitch-rate contribution of the body; the body adds no lift (so CL_alpha is unchanged and the neutral
 * point moves forward by dCm/dalpha_fus / CL_alpha MAC). The downwash of the wing at the HTP is not an
 * empirical term here: the lattice's trailing vortex sheet induces it at the HTP control points. The
 * fuselage's own effect on the tail (wake, reduced dynamic pressure) is not modelled.
 * Nacelles are left out: fig. 16.14 is a fuselage chart whose abscissa runs to 0.62, while a wing-mounted
 * nacelle lies wholly ahead of its local quarter chord (x0 > 1); no formula with a documented range was
 * found for that case, so no nacelle term is added (see README.md for the size it could have).
 * Moment (N m, nose up +) about the reference point: M_fus = q_inf S_ref c_ref Cm_fus.
 */
#ifndef VLM_BODY_H
#define VLM_BODY_H

#include <stddef.h>

#include "planform.h"

typedef struct vlm_body {
    double x0;        /* -, root quarter chord / fuselage length, after clamping to [0.10, 0.62] */
    int clamped;      /* 1 if x0 was outside the figure's range */
    double k_f;       /* 1/deg, Raymer fig. 16.14 factor at x0 */
    double cm_alpha;  /* 1/rad, dCm/dalpha of the fuselage on S_ref and c_ref */
    double cm0;       /* -, Cm of the fuselage at alpha = 0 */
} vlm_body;

/* Fuselage pitching-moment data for aircraft ac (l_fus, d_fus, wing centreline section, s_ref, c_ref) and
 * the zero-alpha increment cm0. Returns 0, or -1 with a message if a length is not positive. */
int vlm_body_build(vlm_body *b, const pf_aircraft *ac, double cm0, char *err, size_t err_len);

/* K_f of Raymer fig. 16.14 (1/deg) at x0 (clamped to [0.10, 0.62]). */
double vlm_body_kf(double x0);

#endif
