/* test_compressibility.c: Prandtl-Glauert scaling of the lift slope.
 *
 * 1. Lifting-line estimate: a high-aspect-ratio wing (rectangular, AR 20, unswept flat plate) has
 *    CL_alpha(M) / CL_alpha(0) close to 1/beta, beta = sqrt(1 - M^2). Lifting-line theory with the
 *    section slope 2 pi / beta gives the ratio (1/beta) (1 + 2/AR) / (1 + 2/(beta AR)), i.e. 1.4 % below
 *    1/beta at M = 0.5 for AR 20; required: within 2.5 % of 1/beta (the finite-chord lattice is not a lifting
 *    line), and the lifting-line ratio itself within 1 %.
 * 2. Goethert rule, exact in linearised theory: the compressible wing equals the incompressible wing
 *    stretched by 1/beta in x, with the same circulation; so CL(M; wing) = CL(0; stretched wing) / beta,
 *    where the stretched wing's CL uses its own (1/beta larger) area. Checked on a swept, tapered,
 *    dihedral wing to 1e-9 (both sides are computed by different code paths: physical-velocity scaling at
 *    beta < 1 versus plain incompressible geometry; agreement to round-off of the two LU solves).
 *    For a planar wing the normals have no x-component, so the rule holds exactly; with dihedral too.
 */
#include "test_util.h"
#include "vlm_test_flow.h"

typedef struct trap {
    double c_root, c_tip, half_span, tan_le, tan_dih, stretch;
} trap;

static void trap_at(const void *ctx, double y, pf_section *s)
{
    const trap *t = ctx;
    const double f = fabs(y) / t->half_span;
    s->y = y;
    s->chord = (t->c_root + (t->c_tip - t->c_root) * f) * t->stretch;
    s->x_le = fabs(y) * t->tan_le * t->stretch;
    s->z = fabs(y) * t->tan_dih;
    s->tc = 0.0;
    s->twist = 0.0;
    s->camber = 0.0;
    s->camber_pos = 0.0;
    s->front_spar = s->rear_spar = 0.0;
}

static double cl(const trap *t, double mach, int ns, int nc, double alpha)
{
    double y[65];
    vlm_spacing(0.0, t->half_span, ns, 1, y);
    vlm_surface_def d = {trap_at, t, y, ns, nc, 0, 0};
    vlm_geom g;
    char err[256];
    if (vlm_geom_build(&g, &d, 1, err, sizeof err)) return NAN;
    vt_result r;
    if (vt_solve(&g, mach, 1, alpha, &r)) {
        vlm_geom_free(&g);
        return NAN;
    }
    const double c = r.lift / (0.5 * r.area);
    free(r.gamma);
    vlm_geom_free(&g);
    return c;
}

int main(void)
{
    const double alpha = 1e-4, M = 0.5, beta = sqrt(1.0 - M * M);
    trap rect = {1.0, 1.0, 10.0, 0.0, 0.0, 1.0}; /* AR 20 */
    const double r = cl(&rect, M, 40, 4, alpha) / cl(&rect, 0.0, 40, 4, alpha);
    const double ll = (1.0 / beta) * (1.0 + 2.0 / 20.0) / (1.0 + 2.0 / (beta * 20.0));
    printf("AR 20, M %.2f: CL_alpha ratio %.5f, 1/beta %.5f, lifting-line ratio %.5f\n", M, r, 1.0 / beta, ll);
    CHECK_REL(r, 1.0 / beta, 0.025, 1.0, "lift slope scales with 1/beta");
    CHECK_REL(r, ll, 0.01, 1.0, "lifting-line Prandtl-Glauert ratio");

    const double Ms[3] = {0.3, 0.6, 0.8};
    for (int i = 0; i < 3; ++i) {
        const double b = sqrt(1.0 - Ms[i] * Ms[i]);
        trap w = {3.0, 1.0, 8.0, tan(30.0 * M_PI / 180.0), tan(5.0 * M_PI / 180.0), 1.0};
        trap ws = w;
        ws.stretch = 1.0 / b;
        /* alpha 1e-8: the rule is a statement about the linear problem; the quadratic Kutta-Joukowski term
         * with the induced u (scaled 1/beta in one space, not in the other) is then ~1e-8 relative */
        const double c_comp = cl(&w, Ms[i], 12, 4, 1e-8), c_inc = cl(&ws, 0.0, 12, 4, 1e-8) / b;
        printf("Goethert M %.1f: CL %.12g, stretched incompressible / beta %.12g\n", Ms[i], c_comp, c_inc);
        CHECK_REL(c_comp, c_inc, 1e-9, 1e-30, "Goethert rule (swept, tapered, dihedral wing)");
    }
    return test_summary();
}
