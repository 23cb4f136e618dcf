/* test_symmetry.c: the half model with the symmetry image equals the full model with the port side mirrored.
 *
 * The same cambered, twisted, swept, dihedral wing is solved (a) as the starboard half with images and
 * (b) as two surfaces (port, starboard) without images, at Mach 0.6 and alpha 3 deg. The circulations of
 * the starboard panels, the lift and the Trefftz drag of (a) doubled must equal those of (b) to 1e-10
 * relative: both are exact solutions of the same linear problem, so only the round-off of the two LU
 * factorisations (condition number ~1e2-1e3) separates them.
 */
#include "test_util.h"
#include "vlm_test_flow.h"

static void wing_at(const void *ctx, double y, pf_section *s)
{
    (void)ctx;
    const double f = fabs(y) / 6.0;
    s->y = y;
    s->chord = 2.0 - 1.2 * f;
    s->x_le = fabs(y) * 0.4;
    s->z = fabs(y) * 0.08;
    s->tc = 0.12;
    s->twist = (2.0 - 4.0 * f) * M_PI / 180.0;
    s->camber = 0.02;
    s->camber_pos = 0.4;
    s->front_spar = s->rear_spar = 0.0;
}

int main(void)
{
    const int ns = 10, nc = 4;
    double ys[11], yp[11];
    vlm_spacing(0.0, 6.0, ns, 1, ys);
    for (int j = 0; j <= ns; ++j) yp[j] = -ys[ns - j];
    vlm_surface_def half = {wing_at, NULL, ys, ns, nc, 0, 0};
    vlm_surface_def full[2] = {{wing_at, NULL, yp, ns, nc, 0, 0}, {wing_at, NULL, ys, ns, nc, 0, 0}};
    vlm_geom gh, gf;
    char err[256];
    if (vlm_geom_build(&gh, &half, 1, err, sizeof err) || vlm_geom_build(&gf, full, 2, err, sizeof err)) {
        printf("%s\n", err);
        return 1;
    }
    vt_result rh, rf;
    const double alpha = 3.0 * M_PI / 180.0;
    if (vt_solve(&gh, 0.6, 1, alpha, &rh) || vt_solve(&gf, 0.6, 0, alpha, &rf)) return 1;
    printf("half x 2: L %.12g Di %.12g; full: L %.12g Di %.12g\n", 2 * rh.lift, 2 * rh.drag_tp, rf.lift, rf.drag_tp);
    CHECK_REL(2.0 * rh.lift, rf.lift, 1e-10, 1e-12, "lift: half model x 2 = full model");
    CHECK_REL(2.0 * rh.drag_tp, rf.drag_tp, 1e-10, 1e-12, "Trefftz drag: half model x 2 = full model");
    CHECK_REL(2.0 * rh.drag_nf, rf.drag_nf, 1e-10, 1e-12, "near-field drag: half model x 2 = full model");
    double maxd = 0.0, gmax = 0.0;
    const int off = ns * nc;
    for (int k = 0; k < gh.n_panel; ++k) {
        maxd = fmax(maxd, fabs(rh.gamma[k] - rf.gamma[off + k]));
        gmax = fmax(gmax, fabs(rh.gamma[k]));
        /* port panel mirrored: strip ns-1-j, same chordwise index */
        const int j = k / nc, c = k % nc, kp = (ns - 1 - j) * nc + c;
        maxd = fmax(maxd, fabs(rf.gamma[kp] - rf.gamma[off + k]));
    }
    CHECK_REL(maxd / gmax, 0.0, 1e-10, 1.0, "starboard circulations equal, port side mirrored");
    free(rh.gamma);
    free(rf.gamma);
    vlm_geom_free(&gh);
    vlm_geom_free(&gf);
    return test_summary();
}
