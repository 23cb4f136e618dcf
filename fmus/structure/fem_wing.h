/* fem_wing.h: the starboard wing box as a clamped beam: design variables, mass, loads, solve, criteria, sensitivities.
 *
 * Mesh: FEM_N_NODE nodes at the wing stations (planform.h; node 0 = clamp at the side of body), one
 * Euler-Bernoulli element (fem_beam.h) per station interval with the uniform section of its mid-span cut
 * (fem_section.h). Stiffness assembled over the free DOFs (nodes 1..) in compressed-column form and
 * factorised by SuiteSparse KLU once per design (fem_wing_set_design); the factor is reused for every load
 * set and every sensitivity solve.
 *
 * Design variables (FEM_NX = 266), patch = (element e, wall or skin panel), grouped by kind:
 *   x[e*6 + p]                 skin thickness of panel p (0..2 upper front->rear, 3..5 lower), m  (114)
 *   x[114 + e*2 + {0,1}]       front / rear spar web thickness, m                                 (38)
 *   x[152 + e*6 + p]           area of each stringer on skin panel p, m^2                        (114)
 * Bounds: thickness FEM_T_MIN..FEM_T_MAX, stringer area FEM_A_MIN..FEM_A_MAX (checked by set_design).
 *
 * Mass (half wing, kg): box = rho sum_e L_e (sum_w l_w t_w + sum_p n_p a_p); structural mass =
 * (1 + f_fast) box + ribs + secondary, where f_fast is a fastener/joint/sealant allowance on the box,
 * ribs are smeared at rib_t_eq over the enclosed area every rib_pitch, secondary is the LE/TE structure
 * (fem_a320.c documents the values). So d(mass)/dx_k = (1 + f_fast) rho V_k exactly.
 *
 * Loads (limit loads, body axes): station loads at the nodes, plus the inertia -nz g m of each element's
 * structural and fuel mass (half to each end node, on the reference axis) and of the engine (split between
 * the two stations that bracket its y, with the moment of its offset, so force and moment are exact).
 * Fuel: fuel_wing (kg) spreads over the tank elements in proportion to their usable volume (all bays fill
 * and empty together: no filling order effect on the centre of mass along the span; documented choice).
 *
 * Criteria (<= 0 feasible), each per patch as a KS aggregate over the patch's 4 points (2 element ends x
 * 2 wall end points, where the linear bending stress is extreme), KS weight rho_ks:
 *   von Mises   g = SF sqrt(s^2 + 3 tau^2) / sigma_y - 1        (every wall)
 *   panel       g = SF (-s) / s_cr + (SF tau / tau_cr)^2 - 1   (skin panels; s_cr, tau_cr of the bay
 *               b x rib pitch, simply supported: k_c = 4, k_s = 5.34 + 4 (b/a)^2; interaction R_c + R_s^2 = 1,
 *               NACA TN-3781 / Bruhn C5; tension (s > 0) is allowed to relieve the shear term)
 *   stringer    g = SF (-s) / s_e - 1, Euler column s_e = pi^2 E (I_s / A_s) / (c L_r)^2 between ribs
 *               with c = 1 (pinned ends, conservative) and a Z section of web h, flanges h/2, thickness h/10
 *               giving I_s = (5/6) A_s^2 (about its centroid, parallel to the skin).
 * Stress s = E (eps + k2 (zeta - zeta_c) - k3 (xi - xi_c)); shear flow: the closed-cell flow of the shear
 * forces (V2, V3) through the shear centre (fem_section_shear_flow, exact for the thin-walled idealisation)
 * plus the torsion flow M1 / (2 A_enc) of the torque about the shear centre; tau = q / t.
 */
#ifndef FEM_WING_H
#define FEM_WING_H

#include <stddef.h>

#include "fem_beam.h"
#include "fem_section.h"

#define FEM_N_NODE 20
#define FEM_N_ELEM (FEM_N_NODE - 1)
#define FEM_N_DOF (6 * FEM_N_NODE)
#define FEM_N_FREE (6 * (FEM_N_NODE - 1))
#define FEM_NX_SKIN (FEM_N_ELEM * FEM_N_SKIN)
#define FEM_NX_SPAR (FEM_N_ELEM * 2)
#define FEM_NX_STR (FEM_N_ELEM * FEM_N_SKIN)
#define FEM_NX (FEM_NX_SKIN + FEM_NX_SPAR + FEM_NX_STR)
#define FEM_NC_VM (FEM_N_ELEM * FEM_N_WALL)
#define FEM_NC_PANEL (FEM_N_ELEM * FEM_N_SKIN)
#define FEM_NC_STR (FEM_N_ELEM * FEM_N_SKIN)
#define FEM_NC (FEM_NC_VM + FEM_NC_PANEL + FEM_NC_STR)
#define FEM_T_MIN 1.0e-3
#define FEM_T_MAX 4.0e-2
#define FEM_A_MIN 2.0e-5
#define FEM_A_MAX 3.0e-3
#define FEM_G 9.80665 /* m/s^2, standard gravity */

typedef struct fem_material {
    double e_mod;   /* Pa */
    double g_mod;   /* Pa */
    double nu;      /* - */
    double rho;     /* kg/m^3 */
    double sigma_y; /* Pa, yield */
    double sf;      /* -, safety factor on limit loads */
} fem_material;

/* Everything the model needs, in body axes (m, kg). */
typedef struct fem_wing_def {
    double p[FEM_N_NODE][3];        /* m, node (station) points on the reference axis */
    fem_box box[FEM_N_ELEM];        /* element section corners (section coordinates) */
    double tank_vol[FEM_N_ELEM];    /* m^3, usable fuel volume in the element (0 outside the tank) */
    double sec_mass[FEM_N_ELEM];    /* kg, LE/TE secondary structure carried by the element */
    double engine_mass;             /* kg, engine + nacelle + pylon (0: none) */
    double engine_p[3];             /* m, its centre of gravity */
    double stringer_pitch;          /* m, target stringer spacing */
    double rib_pitch;               /* m */
    double rib_t_eq;                /* m, smeared rib thickness over the enclosed area */
    double fastener_frac;           /* -, allowance on the box mass */
    double ks_rho;                  /* -, KS aggregation weight */
    double fuel_capacity;           /* kg, maximum fuel_wing */
    fem_material mat;
} fem_wing_def;

typedef struct fem_result {
    double u[FEM_N_DOF];   /* m, rad: node displacements and rotations, body axes */
    double mass;           /* kg, half-wing structural mass */
    double crit[FEM_NC];   /* -, [von Mises e*8+w | panel e*6+p | stringer e*6+p] */
    double ks[3];          /* -, KS over all patches of each kind */
    double tip_defl;       /* m, uz of the last node */
    double tip_twist;      /* rad, ry of the last node (+ nose up) */
    double reaction[6];    /* N, N m: force and moment the clamp applies to the wing, at node 0 */
} fem_result;

/* A derivative seed: changes of the inputs (same units). */
typedef struct fem_seed {
    double dx[FEM_NX];
    double dload[FEM_N_DOF];
    double dnz;
    double dfuel;
} fem_seed;

typedef struct fem_wing fem_wing;

/* Creates the model (no design yet). Returns NULL with a message in err. Owner: caller (fem_wing_free). */
fem_wing *fem_wing_create(const fem_wing_def *def, char *err, size_t err_len);
void fem_wing_free(fem_wing **w);

/* Design-variable index of section variable j (fem_section.h order) of element e, and its bounds. */
int fem_x_index(int e, int j);
void fem_x_bounds(int k, double *lo, double *hi);

/* Sets the design: checks bounds, builds sections and stiffness, factorises. Returns 0, or -1 with err. */
int fem_wing_set_design(fem_wing *w, const double *x, char *err, size_t err_len);

/* Analysis for station loads load[6 * node + dof] (N, N m), load factor nz and fuel_wing (kg). */
int fem_wing_analyse(fem_wing *w, const double *load, double nz, double fuel, fem_result *r, char *err,
                     size_t err_len);

/* Directional derivatives of every result for n seeds at the state of `r`, which must be the result of the
 * last fem_wing_analyse on w (checked; its KS weights are reused) with the same inputs: one
 * multi-right-hand-side solve with the stored factor. reaction is not differentiated. */
int fem_wing_derivative(fem_wing *w, const double *load, double nz, double fuel, const fem_result *r, int n,
                        const fem_seed *seeds, fem_result *dr, char *err, size_t err_len);

/* As fem_wing_derivative without the criteria and KS (left 0): displacements, mass and tip values only, for a
 * caller that asks no criterion (the interface Jacobian's structure columns). */
int fem_wing_derivative_motions(fem_wing *w, const double *load, double nz, double fuel, const fem_result *r, int n,
                                const fem_seed *seeds, fem_result *dr, char *err, size_t err_len);

/* As fem_wing_derivative, with the criteria of element e computed from the part of each seed they depend on:
 * the design of elements >= e, the loads at nodes > e, nz, and fuel_wing when the tank reaches element e or
 * beyond (fem_wing_tank_last). The cantilever is statically determinate, so the rest of the seed moves
 * element e rigidly and changes none of its criteria: the values equal fem_wing_derivative's up to rounding,
 * and the pairs outside that pattern come out exactly zero (what Structure.fmu declares). Cost: one
 * multi-right-hand-side solve over the seeds' non-empty levels (level l = the design of element l and the
 * loads at node l + 1; nz joins the outermost level, fuel_wing the last tank element's level) and the
 * criteria of the elements at or inboard of a seed's outermost level; u, mass, tip and ks are the whole
 * seed's. */
int fem_wing_derivative_split(fem_wing *w, const double *load, double nz, double fuel, const fem_result *r, int n,
                              const fem_seed *seeds, fem_result *dr, char *err, size_t err_len);

/* Last element holding fuel (tank_vol > 0), -1 if none. */
int fem_wing_tank_last(const fem_wing *w);

/* Node masses (kg) of structure (with allowances) and fuel, before the engine. */
void fem_wing_node_mass(const fem_wing *w, double fuel, double m_struct[FEM_N_NODE], double m_fuel[FEM_N_NODE]);

/* Axial stress s[4] and shear stress tau[4] (Pa) at the 4 criterion points of wall `wall` of element e
 * (order: element start pa, pb, element end pa, pb) for the displacements of r. */
void fem_wing_wall_stress(const fem_wing *w, const fem_result *r, int e, int wall, double s[4], double tau[4]);

/* Read-only views for tests and reports. */
const fem_wing_def *fem_wing_get_def(const fem_wing *w);
const fem_elem *fem_wing_elem(const fem_wing *w, int e);
const fem_sgeom *fem_wing_sgeom(const fem_wing *w, int e);
const fem_props *fem_wing_props(const fem_wing *w, int e);
double fem_wing_box_mass(const fem_wing *w);
double fem_wing_rib_mass(const fem_wing *w);
double fem_wing_sec_mass(const fem_wing *w);

#endif
