/* planform.h: the one description of the wing, HTP and wing stations that aerodynamics and structure share.
 *
 * Axes: x aft from the nose, y to starboard, z up; fuselage axis at z = 0. Lengths in m, angles in rad.
 * The wing is cranked: three defining sections (centreline of the reference trapezoid, kink, tip);
 * chord, leading edge, z, thickness, twist, camber and spar positions vary linearly in y between them.
 * Twist is the incidence to the fuselage axis about the quarter-chord line (+ nose up). The default
 * data are the a320 case (../shared/A320.md); the jig twist is a unit parameter set later by the master.
 *
 * Wing stations (the aero/structure interface of DESIGN.md): PF_N_ST points on the wing-box reference
 * axis, the line through the mid-box points (half-way between front and rear spar, on the chord plane)
 * of the side-of-body, kink and tip sections. Stations 0..PF_ST_KINK are uniform from the side of body
 * to the kink, stations PF_ST_KINK..PF_N_ST-1 uniform from the kink to the tip, so the crank is a station.
 */
#ifndef PLANFORM_H
#define PLANFORM_H

#define PF_N_ST 20    /* number of wing stations */
#define PF_ST_KINK 5  /* index of the station at the kink */
#define PF_N_WSEC 3   /* wing defining sections: centreline, kink, tip */

typedef struct pf_section {
    double y;          /* m, spanwise position */
    double x_le;       /* m, leading edge */
    double z;          /* m, chord plane (leading edge) */
    double chord;      /* m */
    double tc;         /* thickness / chord */
    double twist;      /* rad, incidence about the quarter chord, + nose up */
    double camber;     /* NACA 4-digit maximum camber / chord (0: flat plate) */
    double camber_pos; /* chordwise position of maximum camber / chord */
    double front_spar; /* chord fraction of the front spar (wing only) */
    double rear_spar;  /* chord fraction of the rear spar (wing only) */
} pf_section;

typedef struct pf_wing {
    pf_section sec[PF_N_WSEC]; /* centreline (reference trapezoid), kink, tip */
    double y_sob;              /* m, side of body: exposed wing, wing box and stations start here */
} pf_wing;

typedef struct pf_htp {
    pf_section root;  /* at y = 0 */
    pf_section tip;   /* at y = b_htp / 2 */
    double x_pivot;   /* m, delta_e rotates the whole HTP about the root quarter chord */
    double z_pivot;   /* m */
} pf_htp;

typedef struct pf_aircraft {
    pf_wing wing;
    pf_htp htp;
    double s_ref;          /* m^2, reference area (both sides) */
    double b_ref;          /* m, span */
    double c_ref;          /* m, mean aerodynamic chord (compound-wing method, from the planform) */
    double y_mac;          /* m, its spanwise station */
    double x_mac_le;       /* m, x of its leading edge */
    double x_ref, z_ref;   /* m, moment reference point (25 % MAC) */
    double s_vtp, tc_vtp;  /* m^2, - */
    double l_fus, d_fus;   /* m */
    double l_nac, d_nac;   /* m */
    int n_nac;             /* nacelles on the whole aircraft */
} pf_aircraft;

typedef struct pf_stations {
    double p[PF_N_ST][3]; /* m, station points on the box reference axis */
    double e[PF_N_ST][3]; /* unit tangent of the axis at the station (inboard segment at the kink) */
    double s[PF_N_ST];    /* m, arc length along the axis from station 0 */
} pf_stations;

/* Fills `ac` with the a320 case. */
void pf_a320(pf_aircraft *ac);

/* Wing section at span y (linear between defining sections, clamped to [0, tip]). */
void pf_wing_at(const pf_wing *w, double y, pf_section *s);
/* HTP section at span y (linear between root and tip, clamped). */
void pf_htp_at(const pf_htp *h, double y, pf_section *s);

/* Reference-trapezoid integrals over the whole span (both sides): area (m^2), span (m), mean aerodynamic
 * chord (m), its spanwise position (m) and the x of its leading edge (m), by the compound-wing method
 * (area-weighted; planform.c). Any output may be NULL. */
void pf_wing_reference(const pf_wing *w, double *area, double *span, double *mac, double *y_mac, double *x_mac);

/* x (m) of the point at `fraction` of the MAC (0.25: the quarter chord), and the MAC fraction of x: the one
 * place every CG, reference point and "% MAC" comes from. */
double pf_x_mac(const pf_aircraft *ac, double fraction);
double pf_mac_fraction(const pf_aircraft *ac, double x);

/* Station points on the wing-box reference axis. */
void pf_wing_stations(const pf_wing *w, pf_stations *st);

/* Point on the box reference axis at span y in [y_sob, tip]; tangent in e (may be NULL). */
void pf_box_axis_at(const pf_wing *w, double y, double p[3], double e[3]);

#endif
