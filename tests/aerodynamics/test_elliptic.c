/* test_elliptic.c: elliptic planform: span efficiency -> 1 under refinement; Trefftz vs near-field drag.
 *
 * Lifting-line theory (Prandtl): an untwisted flat wing of elliptic planform has an elliptic load, so
 * CDi = CL^2 / (pi AR e) with e = 1 exactly. Wing: aspect ratio 8, straight quarter-chord line,
 * c(y) = c0 sqrt(1 - (2y/b)^2), one chordwise panel (the lifting-line limit of the lattice), half-cosine
 * spanwise spacing (fine at the tip), symmetry image, alpha = 4 deg. Trefftz-plane e for
 * ns = 8, 16, 32, 64, 128 strips per half span must approach 1 monotonically (|e - 1| decreasing), and the
 * finest must be within 1 % (discretisation of the tip region and the O(alpha) wake alignment).
 * The near-field (Kutta-Joukowski at the bound vortices) induced drag must agree with the Trefftz value
 * within 1 % on the finest lattice (it is a different discretisation of the same quantity: it sees
 * the local bound-vortex velocities and the free stream at alpha, the Trefftz plane only the wake).
 */
#include "test_util.h"
#include "vlm_test_flow.h"

typedef struct ell {
    double c0, b;
} ell;

static void ell_at(const void *ctx, double y, pf_section *s)
{
    const ell *e = ctx;
    const double t = 2.0 * fabs(y) / e->b;
    s->y = y;
    s->chord = t < 1.0 ? e->c0 * sqrt(1.0 - t * t) : 0.0;
    s->x_le = -0.25 * s->chord;
    s->z = 0.0;
    s->tc = 0.0;
    s->twist = 0.0;
    s->camber = 0.0;
    s->camber_pos = 0.0;
    s->front_spar = s->rear_spar = 0.0;
}

int main(void)
{
    const double ar = 8.0, b = 10.0, alpha = 4.0 * M_PI / 180.0;
    ell w = {4.0 * b / (M_PI * ar), b}; /* S = pi b c0 / 4 = b^2 / AR */
    const double S = b * b / ar;
    double prev = 1e9, e = 0.0, dnf = 0.0, dtp = 0.0;
    int mono = 1;
    for (int ns = 8; ns <= 128; ns *= 2) {
        double y[129];
        vlm_spacing(0.0, 0.5 * b, ns, 1, y);
        vlm_surface_def d = {ell_at, &w, y, ns, 1, 0, 0};
        vlm_geom g;
        char err[256];
        if (vlm_geom_build(&g, &d, 1, err, sizeof err)) {
            printf("%s\n", err);
            return 1;
        }
        vt_result r;
        if (vt_solve(&g, 0.0, 1, alpha, &r)) return 1;
        const double cl = 2.0 * r.lift / (0.5 * S), cdi = 2.0 * r.drag_tp / (0.5 * S);
        e = cl * cl / (M_PI * ar * cdi);
        dnf = r.drag_nf;
        dtp = r.drag_tp;
        printf("ns %3d: CL %.5f  CDi(Trefftz) %.6f  CDi(near field) %.6f  e %.5f\n", ns, cl, cdi,
               2.0 * r.drag_nf / (0.5 * S), e);
        if (fabs(e - 1.0) > prev) mono = 0;
        prev = fabs(e - 1.0);
        free(r.gamma);
        vlm_geom_free(&g);
    }
    CHECK(mono, "span efficiency approaches 1 monotonically");
    CHECK_REL(e, 1.0, 0.01, 1.0, "finest span efficiency");
    CHECK_REL(dnf, dtp, 0.01, 1e-12, "near-field vs Trefftz induced drag");
    return test_summary();
}
