/* vlm_geom.h: horseshoe-vortex lattice panelling of lifting surfaces (wing, HTP) for the half model.
 *
 * Geometry (body axes: x aft, y starboard, z up; m, rad). A surface is described by a section function
 * s(y) (leading edge x, chord plane z, chord, twist, NACA 4-digit camber) and the spanwise strip edges
 * y_0 < y_1 < ... < y_ns. Each strip is a trapezoid on the flat chord plane between the leading-edge points
 * (x_le(y_j), y_j, z(y_j)) and the trailing edge; it is cut into nc uniform chordwise panels. Panel k has
 *   - a bound vortex on its quarter-chord line, from a (inboard edge) to b (outboard edge),
 *   - two trailing legs from a and b to x = +infinity, parallel to the body x axis (the wake is not
 *     aligned with the free stream; the error is O(alpha) in the induced drag and is the usual VLM one),
 *   - a control point at mid-span of its three-quarter-chord line (Pistolesi's 1/4 - 3/4 rule),
 *   - a force point at the bound-vortex midpoint (Kutta-Joukowski forces act there).
 * Twist and camber are not modelled by warping the panels but by rotating the control-point normal about
 * the strip's spanwise axis by theta = twist(y_mid) - atan(dz_c/dx(x_c)) (the classic linear VLM): a flat
 * plate at incidence theta in a stream (cos alpha, 0, sin alpha) has V.n = V sin(alpha + theta).
 * NACA 4-digit mean line (Abbott and von Doenhoff, "Theory of Wing Sections", sec. 6.4):
 *   dz_c/dx = 2 m/p^2 (p - x/c) for x/c < p,   2 m/(1 - p)^2 (p - x/c) for x/c >= p.
 * The symmetry plane y = 0 is modelled by images (vlm_solve.c) for half models (surfaces at y >= 0);
 * a full model gives the port surfaces as their own surfaces with increasing (negative) y edges.
 */
#ifndef VLM_GEOM_H
#define VLM_GEOM_H

#include <stddef.h>

#include "planform.h"

#define VLM_MAX_SURF 4

/* Section of a surface at span y (same contract as pf_wing_at / pf_htp_at). */
typedef void (*vlm_section_fn)(const void *ctx, double y, pf_section *s);

typedef struct vlm_surface_def {
    vlm_section_fn at;  /* section function */
    const void *ctx;    /* its data (e.g. a pf_wing) */
    const double *y;    /* m, ns + 1 increasing strip edges */
    int ns;             /* spanwise strips */
    int nc;             /* chordwise panels per strip */
    int incidence;      /* 1 if delta_e rotates this surface (the all-moving HTP), else 0 */
    int deformable;     /* 1 if station motions move this surface (the wing), else 0 */
} vlm_surface_def;

typedef struct vlm_panel {
    double a[3], b[3]; /* m, bound-vortex end points (inboard, outboard) */
    double c[3];       /* m, control point */
    double f[3];       /* m, force point (bound midpoint) */
    double n[3];       /* unit normal at the control point (with twist and camber) */
    double area;       /* m^2 */
    int strip;         /* strip index (global over surfaces) */
    int surf;          /* surface index */
} vlm_panel;

typedef struct vlm_strip {
    double y0, y1;     /* m, edges */
    double ym;         /* m, mid-span */
    double chord;      /* m, chord at mid-span */
    double width;      /* m, projected on the y-z plane: |(0, dy, dz)| */
    double area;       /* m^2, trapezoid area on its chord plane */
    double tc;         /* thickness / chord at mid-span */
    double sweep;      /* rad, quarter-chord sweep of the strip */
    double e[3];       /* unit spanwise axis of the strip (quarter-chord line) */
    double pa[3], pb[3]; /* m, trailing-leg origins (inboard/outboard edge at the quarter chord) */
    int first, count;  /* its panels: first .. first + count - 1 */
    int surf;
} vlm_strip;

typedef struct vlm_geom {
    int n_panel, n_strip, n_surf;
    vlm_panel *panel;
    vlm_strip *strip;
    int surf_first_strip[VLM_MAX_SURF + 1];
    int incidence[VLM_MAX_SURF];
    int deformable[VLM_MAX_SURF];
} vlm_geom;

/* Builds the lattice of n_surf surfaces. Returns 0, or -1 with a message in err (bad input or no memory).
 * The caller owns *g and frees it with vlm_geom_free. */
int vlm_geom_build(vlm_geom *g, const vlm_surface_def *defs, int n_surf, char *err, size_t err_len);
void vlm_geom_free(vlm_geom *g);

/* Strip edges: n intervals between y0 and y1, cosine-clustered towards both ends (cluster = 2), towards
 * y1 only (cluster = 1: half-cosine, fine at the tip), or uniform (cluster = 0). Writes n + 1 values. */
void vlm_spacing(double y0, double y1, int n, int cluster, double *y);

/* NACA 4-digit mean-line slope dz_c/dx at chord fraction x (m = max camber / c, p = its position). */
double vlm_camber_slope(double m, double p, double x);

#endif
