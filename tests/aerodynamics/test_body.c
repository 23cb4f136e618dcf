/* test_body.c: the fuselage's Gilruth-White pitching-moment slope against hand arithmetic (Raymer eq. 16.25).
 *
 * Independent arithmetic from the literal A320.md numbers (not from planform.c): wing centreline leading
 * edge 12.50 m, chord 6.61 m, so the root quarter chord is at 12.50 + 6.61/4 = 14.1525 m; fuselage 37.57 m
 * long, 3.95 m wide; S_ref 122.41 m^2, MAC 4.18 m.
 *   x0  = 14.1525 / 37.57                                 = 0.376697...
 *   K_f = 0.01 - 0.063 x0 + 0.211 x0^2 (fig. 16.14 fit)   = 0.016209... per deg
 *   dCm/dalpha = K_f 3.95^2 37.57 / (122.41 4.18)          per deg, x 180/pi per rad  (about 1.064 /rad)
 * Checked: the model's slope against that value to 1e-12 relative (same formula on double arithmetic,
 * evaluated along a different path: only round-off may differ, so a wrong coefficient, a per-deg/per-rad
 * slip, the wrong root section or a swapped length and diameter fail it); the lattice's Cm and pitching
 * moment change by exactly Cm_fus = Cm0 + slope alpha and q_inf S c Cm_fus when the term is switched on
 * (a comparison of two evaluations of the same lattice: 1e-12 absolute on Cm, round-off of Cm ~ 0.1);
 * the fit's clamping at the figure's ends 0.10 and 0.62 (values at the ends by hand: 0.00580 and
 * 0.0520...; 1e-15 absolute, exact decimal arithmetic up to round-off); the error path of a zero length.
 */
#include <math.h>
#include <string.h>

#include "test_util.h"
#include "vlm_model.h"

int main(void)
{
    pf_aircraft ac;
    pf_a320(&ac);
    /* the MAC is the planform's (compound-wing method, 4.179 m: test_planform) */
    const double x0 = (12.50 + 6.61 / 4.0) / 37.57;
    const double kf = 0.01 - 0.063 * x0 + 0.211 * x0 * x0;
    const double slope_deg = kf * 3.95 * 3.95 * 37.57 / (122.41 * ac.c_ref);
    const double slope = slope_deg * 180.0 / M_PI;
    printf("hand: x0 %.6f, K_f %.6f /deg, dCm/dalpha_fus %.6f /deg = %.5f /rad\n", x0, kf, slope_deg, slope);

    char err[256];
    vlm_body b;
    CHECK(vlm_body_build(&b, &ac, 0.0, err, sizeof err) == 0, "A320 fuselage data accepted");
    CHECK_REL(b.x0, x0, 1e-12, 1.0, "root quarter chord / fuselage length");
    CHECK(!b.clamped, "A320 within the range of fig. 16.14");
    CHECK_REL(b.k_f, kf, 1e-12, 1.0, "K_f of fig. 16.14");
    CHECK_REL(b.cm_alpha, slope, 1e-12, 1.0, "dCm/dalpha of the fuselage (per rad)");

    /* clamping at the ends of the figure */
    CHECK_ABS(vlm_body_kf(0.05), 0.01 - 0.0063 + 0.00211, 1e-15, "K_f clamped at x0 = 0.10");
    CHECK_ABS(vlm_body_kf(0.80), 0.01 - 0.063 * 0.62 + 0.211 * 0.3844, 1e-15, "K_f clamped at x0 = 0.62");
    pf_aircraft bad = ac;
    bad.l_fus = 0.0;
    CHECK(vlm_body_build(&b, &bad, 0.0, err, sizeof err) == -1 && strstr(err, "fuselage length 0") != NULL,
          "zero fuselage length refused with its value");

    /* the term in the model's outputs: switch it off and on on the same lattice */
    vlm_mesh mesh;
    vlm_mesh_default(&mesh);
    mesh.nc_wing = 4;
    mesh.nc_htp = 2;
    vlm_model m;
    if (vlm_model_init(&m, &ac, &mesh, err, sizeof err)) {
        printf("%s\n", err);
        return 1;
    }
    vlm_in in;
    memset(&in, 0, sizeof in);
    in.mach = 0.6;
    in.alt = 5000.0;
    in.alpha = 0.04;
    vlm_out on, off;
    const double cm0 = -0.02;
    CHECK(vlm_model_set_fuselage_cm0(&m, cm0, err, sizeof err) == 0, "Cm0 set");
    CHECK(vlm_model_eval(&m, &in, &on, err, sizeof err) == 0, "eval with the fuselage");
    const vlm_body keep = m.body;
    m.body.cm_alpha = 0.0;
    m.body.cm0 = 0.0;
    CHECK(vlm_model_eval(&m, &in, &off, err, sizeof err) == 0, "eval without the fuselage");
    m.body = keep;
    const double cm_fus = cm0 + slope * in.alpha;
    const double qinf = on.lift / (on.CL * ac.s_ref);
    CHECK_ABS(on.Cm - off.Cm, cm_fus, 1e-12, "Cm grows by Cm0 + slope alpha");
    CHECK_REL(on.moment - off.moment, qinf * ac.s_ref * ac.c_ref * cm_fus, 1e-9, 1.0, "moment grows by q S c Cm_fus");
    CHECK(on.lift == off.lift && on.drag == off.drag, "the fuselage term adds no lift or drag");
    CHECK(vlm_model_set_fuselage_cm0(&m, NAN, err, sizeof err) == -1, "NaN Cm0 refused");
    vlm_model_free(&m);
    return test_summary();
}
