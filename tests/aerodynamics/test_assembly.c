/* test_assembly.c: the column assembly (vectorised, node data shared; the default) and its Mach derivative
 * against the direct pairwise horseshoe assembly, which is the formula of vlm_solve.h term by term, and
 * its complex-step derivative.
 *
 * The two differ only in rounding: reciprocal square roots multiplied instead of divided, and the legs
 * summed per node, in another order. On the A320 lattice (the FMU's spanwise division, 5 x 3 chordwise
 * panels for speed) at Mach 0.05, 0.9 and three random Mach numbers in between, the test compares
 *   - every force-point velocity entry of B (relative to the largest entry of B), and the circulation
 *     from a random right-hand side (relative to the largest circulation): bound 1e-12;
 *   - every entry of the Mach derivatives dA/dbeta and dB/dbeta (the column path's chain rule by hand
 *     against the direct path's complex step, which has no truncation error): bound 1e-12 relative to the
 *     largest entry of dA, and of B and dB together for dB. Why B: a force point sits on its own bound
 *     vortex, where dB is the nearly cancelling derivative of two trailing legs whose velocity is among the
 *     largest entries of B (about 4 x the largest dB); both methods carry a rounding error of eps times
 *     those terms there (measured: 2e-12 of the largest dB, 4e-13 of the largest B, in 22 of 3 n^2 entries);
 *     a wrong derivative term would differ by 1e-3 or more;
 *   - every model output at a random flight state with random station motions (relative to the largest
 *     magnitude of its output group, as in test_tangent.c: loads per component kind, each scalar alone,
 *     the span loads), and the directional derivatives along a random direction of all inputs (Mach
 *     included, so the Mach terms through B and dB are exercised): bound 1e-11.
 * Why these bounds: each entry is a sum of at most six Biot-Savart terms, so its rounding differs by a few
 * ulps of the largest term; the solve amplifies that by the condition number of A (about 1e2 to 1e3 on this
 * lattice), and loads add one more product. A genuine error in the new path (a missed or misplaced leg,
 * a wrong image or 1/beta scale) changes entries at 1e-3 or more.
 */
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "vlm_model.h"

#define N_OUT ((int)(sizeof(vlm_out) / sizeof(double)))
#define N_IN ((int)(sizeof(vlm_in) / sizeof(double)))

/* output groups: loads per component kind, each scalar alone, span loads (as test_tangent.c) */
static int group_of(int j)
{
    if (j < 6 * PF_N_ST) return j % 6;
    if (j >= N_OUT - PF_N_ST) return 100;
    return 10 + j;
}

/* Largest difference of a against b relative to the largest |b| of the output's group. */
static double out_diff(const vlm_out *a, const vlm_out *b)
{
    const double *pa = (const double *)a, *pb = (const double *)b;
    double gmax[128] = {0.0}, worst = 0.0;
    for (int j = 0; j < N_OUT; ++j) gmax[group_of(j) % 128] = fmax(gmax[group_of(j) % 128], fabs(pb[j]));
    for (int j = 0; j < N_OUT; ++j) {
        const double g = gmax[group_of(j) % 128];
        const double e = g > 0.0 ? fabs(pa[j] - pb[j]) / g : fabs(pa[j] - pb[j]);
        if (!(e <= worst)) worst = e;
    }
    return worst;
}

static void check_system(const vlm_geom *g, double mach, unsigned long long *seed)
{
    vlm_system sc, sd;
    char err[256];
    if (vlm_system_build_with(&sc, g, mach, 1, VLM_ASSEMBLY_COLUMNS, err, sizeof err) ||
        vlm_system_build_with(&sd, g, mach, 1, VLM_ASSEMBLY_DIRECT, err, sizeof err)) {
        printf("build failed: %s\n", err);
        ++test_n_fail;
        return;
    }
    const int n = sc.n;
    const size_t nb = 3 * (size_t)n * (size_t)n;
    double bmax = 0.0, db = 0.0;
    for (size_t k = 0; k < nb; ++k) {
        bmax = fmax(bmax, fabs(sd.B[k]));
        db = fmax(db, fabs(sc.B[k] - sd.B[k]));
    }
    double *gc = malloc(2 * (size_t)n * sizeof(double)), *gd = gc + n;
    for (int i = 0; i < n; ++i) gc[i] = gd[i] = test_rand(seed);
    vlm_system_solve(&sc, gc, 1);
    vlm_system_solve(&sd, gd, 1);
    double gmax = 0.0, dg = 0.0;
    for (int i = 0; i < n; ++i) {
        gmax = fmax(gmax, fabs(gd[i]));
        dg = fmax(dg, fabs(gc[i] - gd[i]));
    }
    printf("Mach %.4f: B entries differ by %.2e, circulations by %.2e (relative to the largest)\n", mach, db / bmax,
           dg / gmax);
    CHECK(db <= 1e-12 * bmax, "B: column assembly = direct assembly");
    CHECK(dg <= 1e-12 * gmax, "circulation: column assembly = direct assembly");
    /* Mach derivatives: the hand-differentiated column kernel against the complex step of the direct one */
    if (vlm_system_mach_derivatives(&sc, g) || vlm_system_mach_derivatives(&sd, g)) {
        printf("Mach derivatives: out of memory\n");
        ++test_n_fail;
    } else {
        double damax = 0.0, dda = 0.0, dbmax = 0.0, ddb = 0.0;
        for (size_t k = 0; k < (size_t)n * (size_t)n; ++k) {
            damax = fmax(damax, fabs(sd.dA[k]));
            dda = fmax(dda, fabs(sc.dA[k] - sd.dA[k]));
        }
        for (size_t k = 0; k < nb; ++k) {
            dbmax = fmax(dbmax, fabs(sd.dB[k]));
            ddb = fmax(ddb, fabs(sc.dB[k] - sd.dB[k]));
        }
        const double sB = fmax(dbmax, bmax);
        printf("Mach %.4f: dA/dbeta entries differ by %.2e (of the largest), dB/dbeta by %.2e (of the largest of B "
               "and dB; %.2e of the largest dB)\n", mach, dda / damax, ddb / sB, ddb / dbmax);
        CHECK(dda <= 1e-12 * damax, "dA/dbeta: column (by hand) = direct (complex step)");
        CHECK(ddb <= 1e-12 * sB, "dB/dbeta: column (by hand) = direct (complex step)");
    }
    free(gc);
    vlm_system_free(&sc);
    vlm_system_free(&sd);
}

static void check_model(vlm_model *mc, vlm_model *md, double mach, unsigned long long *seed)
{
    vlm_in x, d;
    memset(&x, 0, sizeof x);
    x.mach = mach;
    x.alt = 3000.0 + 4000.0 * (1.0 + test_rand(seed));
    x.alpha = 0.05 * test_rand(seed);
    x.delta_e = 0.03 * test_rand(seed);
    x.q = 0.05 * test_rand(seed);
    for (int i = 0; i < PF_N_ST; ++i)
        for (int c = 0; c < 6; ++c) x.disp[i][c] = 0.02 * test_rand(seed) * (c < 3 ? 10.0 : 1.0);
    double *pd = (double *)&d;
    const double scale[5] = {0.01, 100.0, 0.01, 0.01, 0.01};
    for (int i = 0; i < N_IN; ++i) pd[i] = i < 5 ? scale[i] * test_rand(seed) : 0.01 * test_rand(seed);
    vlm_out oc, od, tc, td;
    char err[256];
    if (vlm_model_eval(mc, &x, &oc, err, sizeof err) || vlm_model_eval(md, &x, &od, err, sizeof err) ||
        vlm_model_tangent(mc, &d, &tc) || vlm_model_tangent(md, &d, &td)) {
        printf("eval failed: %s\n", err);
        ++test_n_fail;
        return;
    }
    const double eo = out_diff(&oc, &od), et = out_diff(&tc, &td);
    printf("Mach %.4f: outputs differ by %.2e, directional derivatives by %.2e (relative to the group's largest)\n",
           mach, eo, et);
    CHECK(eo <= 1e-11, "outputs: column assembly = direct assembly");
    CHECK(et <= 1e-11, "directional derivatives: column assembly = direct assembly");
}

int main(void)
{
    pf_aircraft ac;
    pf_a320(&ac);
    vlm_mesh mesh;
    vlm_mesh_default(&mesh);
    mesh.nc_wing = 5;
    mesh.nc_htp = 3;
    vlm_model mc, md;
    char err[256];
    if (vlm_model_init(&mc, &ac, &mesh, err, sizeof err) || vlm_model_init(&md, &ac, &mesh, err, sizeof err)) {
        printf("%s\n", err);
        return 1;
    }
    CHECK(mc.assembly == VLM_ASSEMBLY_COLUMNS, "the model's default assembly is the column path");
    md.assembly = VLM_ASSEMBLY_DIRECT;
    unsigned long long seed = 0x5eed0a55e3b1ULL;
    double mach[5] = {0.05, 0.9, 0.0, 0.0, 0.0};
    for (int k = 2; k < 5; ++k) mach[k] = 0.475 + 0.425 * test_rand(&seed);
    for (int k = 0; k < 5; ++k) {
        check_system(&mc.g, mach[k], &seed);
        check_model(&mc, &md, mach[k], &seed);
    }
    vlm_model_free(&mc);
    vlm_model_free(&md);
    return test_summary();
}
