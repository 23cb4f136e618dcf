/* test_flat_plate.c: swept flat-plate wing of Bertin and Smith against their published lift slope.
 *
 * Bertin and Smith, Aerodynamics for Engineers (3rd ed., Example 7.2): wing of aspect ratio 5, taper 1,
 * quarter-chord sweep 45 deg, no twist, no dihedral, 4 horseshoe vortices on the half span (one chordwise,
 * bound on the quarter chord, control points at three-quarter chord, trailing legs along x, symmetry
 * image): CL_alpha = 3.443 /rad. The same lattice is built here (not the A320) and solved at a small
 * alpha (1e-4 rad, so the quadratic Kutta-Joukowski terms of the induced velocity, O(alpha), change the
 * slope by ~1e-4 only); required agreement 0.5 % (the book's rounding of the circulations is 4 digits).
 * Also: a flat plate has zero lift at zero alpha (to round-off), and with lift defined as the linear
 * slope the lattice is independent of the scale of the wing (span 1 m vs 10 m, 1e-12).
 */
#include "test_util.h"
#include "vlm_test_flow.h"

typedef struct plate {
    double chord, tan_sweep;
} plate;

static void plate_at(const void *ctx, double y, pf_section *s)
{
    const plate *p = ctx;
    s->y = y;
    s->chord = p->chord;
    s->x_le = fabs(y) * p->tan_sweep;
    s->z = 0.0;
    s->tc = 0.0;
    s->twist = 0.0;
    s->camber = 0.0;
    s->camber_pos = 0.0;
    s->front_spar = s->rear_spar = 0.0;
}

static double cl_alpha(double b, double alpha, int ns)
{
    plate p = {b / 5.0, tan(45.0 * M_PI / 180.0)};
    double y[64];
    vlm_spacing(0.0, 0.5 * b, ns, 0, y);
    vlm_surface_def d = {plate_at, &p, y, ns, 1, 0, 0};
    vlm_geom g;
    char err[256];
    if (vlm_geom_build(&g, &d, 1, err, sizeof err)) {
        printf("%s\n", err);
        return NAN;
    }
    vt_result r;
    if (vt_solve(&g, 0.0, 1, alpha, &r)) {
        vlm_geom_free(&g);
        return NAN;
    }
    /* CL = L_half / (q S_half), q = 1/2 */
    const double cl = r.lift / (0.5 * r.area);
    free(r.gamma);
    vlm_geom_free(&g);
    return alpha != 0.0 ? cl / alpha : cl;
}

int main(void)
{
    const double a = cl_alpha(1.0, 1e-4, 4);
    printf("flat plate AR 5, sweep 45 deg, 4 panels per half span: CL_alpha = %.4f /rad (Bertin-Smith 3.443)\n", a);
    CHECK_REL(a, 3.443, 0.005, 1.0, "Bertin-Smith CL_alpha");
    CHECK_ABS(cl_alpha(1.0, 0.0, 4), 0.0, 1e-14, "flat plate: no lift at zero alpha");
    CHECK_REL(cl_alpha(10.0, 1e-4, 4), a, 1e-12, 1.0, "lift slope independent of scale");
    return test_summary();
}
