/* vlm_drag.h: profile (skin friction + form) drag by component build-up and Korn-type wave drag per strip.
 *
 * Profile drag (Raymer, Aircraft Design: A Conceptual Approach, 5th ed., sec. 12.5):
 *   D_p = q_inf sum_c Cf_c FF_c Q_c S_wet,c                                            (eq. 12.24)
 *   Cf  = 0.455 / ((log10 Re)^2.58 (1 + 0.144 M^2)^0.65),  Re = rho V L / mu            (eq. 12.27,
 *         fully turbulent flat plate; no laminar run and no roughness cut-off Reynolds number)
 *   lifting surfaces: FF = [1 + 0.6/(x/c)_m (t/c) + 100 (t/c)^4] [1.34 M^0.18 cos(Lambda_m)^0.28] (eq. 12.30),
 *         (x/c)_m = 0.4 (position of maximum thickness of high-speed sections), Lambda_m the sweep of that
 *         line; the Mach factor 1.34 M^0.18 is used as max(1, .) so that M < 0.2 does not shrink FF
 *   fuselage: FF = 1 + 60/f^3 + f/400 (eq. 12.31);  nacelle: FF = 1 + 0.35/f (eq. 12.32), f = l/d
 *   interference Q (Raymer sec. 12.5.5): wing 1.0 (filleted low wing), HTP and VTP 1.04, nacelles 1.3
 *         (mounted under the wing within about one diameter), fuselage 1.0
 *   wetted areas: lifting surfaces S_wet = S_exposed (1.977 + 0.52 t/c) (Raymer eq. 7.11);
 *         fuselage (Torenbeek, Synthesis of Subsonic Airplane Design, app. F):
 *         S_wet = pi d l (1 - 2/f)^(2/3) (1 + 1/f^2); nacelles: the cylinder pi d l each
 *   leakage and protuberances: + 3 % of the sum (Raymer Table 12.9: 2 to 5 % for jet transports).
 *   Reference lengths: the surfaces' mean aerodynamic chords, the fuselage and nacelle lengths. The
 *   wing's exposed part starts at the side of body; HTP exposed from its root (the fuselage cone there is
 *   small); VTP as a trapezoid of taper 0.35 and aspect ratio 1.8 with t/c of the case (A320-like public
 *   data), sweep 35 deg at 40 % chord.
 * Wave drag per strip (Korn equation with Lock's drag rise; Mason, Configuration Aerodynamics, ch. 7;
 * Malone and Mason, J. Aircraft 32(2) 1995):
 *   M_dd   = kappa_A / cos L - (t/c) / cos^2 L - cl / (10 cos^3 L),  L = strip quarter-chord sweep
 *   M_crit = M_dd - (0.1/80)^(1/3)
 *   cd_w   = 20 (M - M_crit)^4 for M > M_crit, else 0;  kappa_A = 0.95 (supercritical sections; 0.87 for
 *            NACA 6-series: the A320 wing has supercritical sections)
 *   D_w = q_inf sum_strips cd_w c Delta s  (exposed strips only; times 2 for the whole aircraft).
 */
#ifndef VLM_DRAG_H
#define VLM_DRAG_H

#include "planform.h"

#define VLM_KORN_KAPPA 0.95
#define VLM_MISC_DRAG 0.03

/* Profile-drag geometry of the parts (precomputed from the planform). */
typedef struct vlm_profile {
    int n;             /* parts */
    double swet[8];    /* m^2 */
    double lref[8];    /* m, Reynolds length */
    double ff0[8];     /* thickness/shape part of the form factor */
    double cos_pow[8]; /* cos(Lambda_m)^0.28 for lifting surfaces, 0 for bodies (no Mach factor) */
    double q[8];       /* interference factor */
} vlm_profile;

void vlm_profile_build(vlm_profile *p, const pf_aircraft *ac);

/* Profile drag (N, whole aircraft) and its derivatives w.r.t. Mach and altitude. */
double vlm_profile_drag(const vlm_profile *p, double mach, double alt, double *dD_dM, double *dD_dh);

/* Wave-drag coefficient of one strip and its partial derivatives w.r.t. Mach and section cl. */
double vlm_wave_cd(double mach, double cl, double tc, double sweep, double *dcd_dM, double *dcd_dcl);

#endif
