/* fem_section.h: thin-walled single-cell wing-box section: layout, stiffness properties and their derivatives.
 *
 * Section plane: normal to the beam element axis e1; coordinates xi along e2 (forward, in the plane of the
 * chord) and zeta along e3 = e1 x e2 (up), origin on the box reference axis. Units: m, m^2, m^4.
 *
 * Layout (FEM_N_WALL walls, straight segments of constant thickness, mid-line geometry):
 *   walls 0..2  upper skin panels, front to rear (equal chordwise widths)
 *   walls 3..5  lower skin panels, front to rear
 *   wall  6     front spar web,   wall 7 rear spar web
 * Stringers are lumped areas on the skin panels: panel p carries n_str[p] equal stringers of area a_p at
 * (j + 1/2) / n_str of its width (bay width b = width / n_str). Stringers carry axial load only.
 *
 * Properties (thin-wall: wall bending about its own mid-line neglected, t << h):
 *   A = sum t_w l_w + sum n_p a_p;  centroid (xi_c, zeta_c) = first moments / A;
 *   I_xx = int (xi - xi_c)^2 dA, I_zz = int (zeta - zeta_c)^2 dA, I_xz = int (xi - xi_c)(zeta - zeta_c) dA;
 *   Bredt-Batho torsion constant of the closed cell J = 4 A_enc^2 / sum_w (l_w / t_w).
 * For a straight segment a->b: int xi^2 dA = t l (a^2 + a b + b^2)/3, int xi zeta dA = t l (2 a_x a_z +
 * a_x b_z + b_x a_z + 2 b_x b_z)/6 (exact for a linear coordinate along the segment).
 * Every sum is linear in the design variables, so d(property)/dx is exact by the chain rule.
 */
#ifndef FEM_SECTION_H
#define FEM_SECTION_H

#define FEM_N_CP 3                          /* chordwise panels per skin */
#define FEM_N_SKIN (2 * FEM_N_CP)           /* skin panels per section (upper then lower) */
#define FEM_N_WALL (FEM_N_SKIN + 2)         /* skin panels + front and rear spar webs */
#define FEM_W_FRONT FEM_N_SKIN              /* wall index of the front spar web */
#define FEM_W_REAR (FEM_N_SKIN + 1)         /* wall index of the rear spar web */
#define FEM_N_XE (FEM_N_WALL + FEM_N_SKIN)  /* design variables per section: wall thicknesses, stringer areas */

/* Box corners in section coordinates (m): the front spar at xi_f > xi_r (forward is +xi). */
typedef struct fem_box {
    double xi_f, xi_r;     /* m, chordwise positions of front and rear spar webs */
    double zf_up, zf_lo;   /* m, upper and lower skin at the front spar */
    double zr_up, zr_lo;   /* m, upper and lower skin at the rear spar */
} fem_box;

/* Geometry derived once from a box and a stringer pitch. */
typedef struct fem_sgeom {
    fem_box box;
    double pa[FEM_N_WALL][2], pb[FEM_N_WALL][2]; /* m, wall end points (xi, zeta) */
    double len[FEM_N_WALL];                      /* m, wall lengths */
    double wu[FEM_N_WALL][6];   /* per unit thickness: l, S_xi, S_zeta, I_xixi, I_zz, I_xiz about origin */
    int n_str[FEM_N_SKIN];      /* stringers on each skin panel */
    double su[FEM_N_SKIN][6];   /* per unit stringer area: same sums over the stringer points */
    double bay[FEM_N_SKIN];     /* m, skin bay width between stringers */
    double a_enc;               /* m^2, area enclosed by the wall mid-lines */
    double h_front, h_rear;     /* m, spar web heights */
    double width;               /* m, chordwise box width xi_f - xi_r */
} fem_sgeom;

/* Section properties (or their directional derivative, same fields). */
typedef struct fem_props {
    double area;          /* m^2, axial area */
    double xi_c, zeta_c;  /* m, centroid */
    double i_xx;          /* m^4, int (xi - xi_c)^2 dA  (chordwise bending, about e3) */
    double i_zz;          /* m^4, int (zeta - zeta_c)^2 dA (vertical bending, about e2) */
    double i_xz;          /* m^4, product of inertia about the centroid */
    double j;             /* m^4, Bredt-Batho torsion constant */
    double xi_s, zeta_s;  /* m, shear centre (fem_section_shear_centre) */
    double vol_per_len;   /* m^2, material volume per unit length incl. stringers (= area) */
} fem_props;

/* Builds the geometry; stringer count per panel = max(1, round(width / pitch)). Returns 0, or -1 if the
 * box is degenerate (non-positive width or heights). */
int fem_sgeom_init(fem_sgeom *g, const fem_box *box, double stringer_pitch);

/* Properties (shear centre included) for the section variables xe[FEM_N_XE]: xe[0..FEM_N_WALL-1] wall thicknesses (m),
 * xe[FEM_N_WALL + p] stringer area on skin panel p (m^2). Thicknesses must be > 0. */
void fem_section_props(const fem_sgeom *g, const double *xe, fem_props *p);

/* Directional derivative dp of the properties along dxe (exact, linear in dxe). */
void fem_section_dprops(const fem_sgeom *g, const double *xe, const fem_props *p, const double *dxe,
                        fem_props *dp);

/* Shear centre (xi_s, zeta_s) in section coordinates (m): the point where a transverse shear force twists
 * nothing. Closed cell: open-section shear flow q_b = -A_z Q_z - A_x Q_x (unsymmetric bending, walls and
 * stringer booms carry direct stress; Megson, Aircraft Structures, ch. 16-17) from a cut at the front-upper
 * corner, plus the closing flow q_0 = -(oint q_b / t ds) / (oint ds / t) of zero twist; the moment of q about
 * the origin gives the line of action. q_b is quadratic between booms on a straight wall, so Simpson's rule
 * integrates it exactly. fem_section_props fills p->xi_s, p->zeta_s with it (and fem_section_dprops their
 * exact derivatives, by forward differentiation of the same integration). */
void fem_section_shear_centre(const fem_sgeom *g, const double *xe, const fem_props *p, double *xi_s,
                              double *zeta_s);

/* +1 if the wall's own direction (pa -> pb) runs counterclockwise round the cell in the (xi, zeta) plane
 * (positive about e1, the sense of a positive torsion flow), -1 otherwise. */
int fem_section_wall_ccw(int wall);

/* Shear flow (N/m per N of shear) at the two end points (pa, pb) of every wall, positive from pa to pb, for a
 * unit chordwise (q[0]) and a unit vertical (q[1]) shear force acting through the shear centre (zero twist):
 * the same open + closing flow as the shear centre. With dxe != NULL also the exact derivatives dq. */
void fem_section_shear_flow(const fem_sgeom *g, const double *xe, const fem_props *p, const double *dxe,
                            const fem_props *dp, double q[2][FEM_N_WALL][2], double dq[2][FEM_N_WALL][2]);

#endif
