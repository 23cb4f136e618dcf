/* test_deriv_samples.c: the sampled objectives, the Breguet range and their gradients at fixed sample
 * states, and the state file (deriv.samples).
 *
 * The case's reference mission flown coupled with Euler at 20 steps (reduced; the states only need to be a
 * mission's), then n = 2 and n = 6 sample states recorded from it. Checks:
 *  - at the design that flew the mission, the objectives re-evaluated from the fixed states equal
 *    mst_mission_samples' (the same points re-trimmed: drag per point and psi_D to 1e-7 relative, the
 *    Breguet range to 1e-7: the trim tolerance 1e-8 of the case);
 *  - the state file round trip is exact (every field bit for bit: 17 significant digits), and a broken file
 *    fails with a message naming the file and the field;
 *  - d psi_D, d psi_LD, d R along a random design direction (design moved off its bounds, tight tolerances)
 *    equal central differences of the re-trimmed objectives to 1e-5 relative (step 1e-4: truncation ~1e-8).
 * Usage: test_deriv_samples <case dir> <fmu dir> <work dir>
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "deriv_test.h"
#include "mst_deriv_samples.h"
#include "mst_mission_program.h"

static void check_gradients(mst_system *s, const mst_deriv_samples *smp, const double *x0, const double *dx, size_t nx)
{
    char err[8192], what[256];
    mst_point_settings set;
    deriv_tight_settings(&set);
    double *xs = malloc(nx * sizeof *xs), *gd = malloc(nx * sizeof *gd), *gl = malloc(nx * sizeof *gl),
           *gr = malloc(nx * sizeof *gr);
    mst_deriv_samples_out o = {.d_psi_drag = gd, .d_psi_ld = gl, .d_range = gr}, op = {0}, om = {0};
    mst_deriv_set_design(s, x0, nx, err, sizeof err);
    int rc = mst_deriv_samples_eval(s, smp, &set, nx, &o, err, sizeof err);
    CHECK(rc == 0, err);
    const double h = 1e-4;
    for (size_t k = 0; k < nx; ++k) xs[k] = x0[k] + h * dx[k];
    mst_deriv_set_design(s, xs, nx, err, sizeof err);
    CHECK(mst_deriv_samples_eval(s, smp, &set, nx, &op, err, sizeof err) == 0, err);
    for (size_t k = 0; k < nx; ++k) xs[k] = x0[k] - h * dx[k];
    mst_deriv_set_design(s, xs, nx, err, sizeof err);
    CHECK(mst_deriv_samples_eval(s, smp, &set, nx, &om, err, sizeof err) == 0, err);
    mst_deriv_set_design(s, x0, nx, err, sizeof err);
    if (rc == 0) {
        double a[3] = {0, 0, 0};
        for (size_t k = 0; k < nx; ++k) {
            a[0] += gd[k] * dx[k];
            a[1] += gl[k] * dx[k];
            a[2] += gr[k] * dx[k];
        }
        const double f[3] = {(op.psi_drag - om.psi_drag) / (2 * h), (op.psi_ld - om.psi_ld) / (2 * h),
                             (op.range - om.range) / (2 * h)};
        const double v[3] = {o.psi_drag, o.psi_ld, o.range};
        static const char *const nm[3] = {"psi_D", "psi_LD", "Breguet range"};
        printf("n = %d: psi_D %.6e N s, psi_LD %.6e s, R %.3f km; %d aero, %d structure dirders, %d factorisations, "
               "%d solves\n",
               smp->n, o.psi_drag, o.psi_ld, o.range / 1000, o.counts.aero_dirders, o.counts.struct_dirders,
               o.counts.factorisations, o.counts.solves);
        for (int i = 0; i < 3; ++i) {
            printf("  d%s.dx: adjoint %.10e central %.10e\n", nm[i], a[i], f[i]);
            snprintf(what, sizeof what, "n = %d: d%s along a random design direction = central differences", smp->n,
                     nm[i]);
            CHECK_REL(a[i], f[i], 1e-5, 1e-7 * fabs(v[i]), what);
        }
    }
    free(xs);
    free(gd);
    free(gl);
    free(gr);
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr, "usage: %s <case dir> <fmu dir> <work dir>\n", argv[0]);
        return 2;
    }
    char err[8192], path[4096];
    mkdir(argv[3], 0777);
    mst_case *c;
    mst_system *s;
    if (deriv_open(argv[1], argv[2], &c, &s)) return test_summary();
    mst_mission_program prog;
    int rc = mst_mission_program_load(mst_case_mission_file(c), &prog, err, sizeof err);
    CHECK(rc == 0, err);
    mst_mission_coupled mc;
    mst_mission_result res;
    memset(&res, 0, sizeof res);
    if (rc == 0) {
        rc = mst_mission_coupled_prepare(s, &prog, &mc, err, sizeof err);
        CHECK(rc == 0, err);
    }
    if (rc == 0) {
        mst_mission_settings ms;
        mst_mission_settings_default(&ms);
        ms.n_steps = 20;
        rc = mst_mission_run(mc.mission, &ms, mst_mission_coupled_aero, &mc, &res, err, sizeof err);
        CHECK(rc == 0, err);
    }
    if (rc) goto done;
    const size_t nx = mst_deriv_n_design(s);
    double *x0 = malloc(nx * sizeof *x0), *dx = malloc(nx * sizeof *dx);
    unsigned long long seed = 0x853c49e6748fea9bULL;
    mst_deriv_get_design(s, x0, nx, err, sizeof err);
    for (int pass = 0; pass < 2; ++pass) {
        const int n = pass ? 6 : 2;
        mst_deriv_samples smp, back;
        mst_mission_sample ref[MST_DS_MAX];
        mst_mission_breguet b;
        rc = mst_mission_samples(&res, n, mst_mission_coupled_aero, &mc, ref, &b, err, sizeof err);
        CHECK(rc == 0, err);
        rc = rc ? rc : mst_deriv_samples_from_mission(&res, &mc, n, &smp, err, sizeof err);
        CHECK(rc == 0, err);
        if (rc) continue;
        /* the same points re-trimmed from the fixed states at the design that flew them */
        mst_deriv_samples_out o = {0};
        CHECK(mst_deriv_samples_eval(s, &smp, &mc.pset, nx, &o, err, sizeof err) == 0, err);
        for (int i = 0; i < n; ++i) CHECK_REL(o.drag[i], ref[i].drag, 1e-7, 1.0, "point drag = mst_mission_samples'");
        CHECK_REL(o.psi_drag, b.psi_drag, 1e-7, 1.0, "psi_D = mst_mission_samples'");
        CHECK_REL(o.psi_ld, b.psi_ld, 1e-7, 1.0, "psi_LD = mst_mission_samples'");
        CHECK_REL(o.range, b.range, 1e-7, 1.0, "Breguet range = mst_mission_samples'");
        CHECK_REL(o.m2, b.m2, 1e-12, 1.0, "m2 from OWE and the descent fraction = mst_mission_samples'");
        printf("n = %d: Breguet %.3f km (mst_mission_samples %.3f km)\n", n, o.range / 1000, b.range / 1000);
        /* state file */
        snprintf(path, sizeof path, "%s/samples_%d.json", argv[3], n);
        CHECK(mst_deriv_samples_save(&smp, path, err, sizeof err) == 0, err);
        CHECK(mst_deriv_samples_load(path, &back, err, sizeof err) == 0, err);
        CHECK(memcmp(&smp, &back, sizeof smp) == 0 || (smp.n == back.n && memcmp(smp.p, back.p, sizeof smp.p) == 0 &&
                                                         smp.m1 == back.m1 && smp.wf_descent == back.wf_descent &&
                                                         smp.payload == back.payload && smp.m_reserve == back.m_reserve),
              "state file round trip is exact");
        if (pass == 0) {
            FILE *f = fopen(path, "r+");
            char text[16384];
            size_t len = f ? fread(text, 1, sizeof text - 1, f) : 0;
            text[len] = '\0';
            if (f) fclose(f);
            /* the second point's Mach number becomes a string */
            char *p = strstr(text, "\"mach\": "), *q = p ? strstr(p + 1, "\"mach\": ") : NULL, bad[16384];
            if (q) {
                const char *rest = strchr(q, ',');
                snprintf(bad, sizeof bad, "%.*s\"mach\": \"x\"%s", (int)(q - text), text, rest ? rest : "");
                snprintf(text, sizeof text, "%s", bad);
            }
            snprintf(path, sizeof path, "%s/samples_bad.json", argv[3]);
            f = fopen(path, "w");
            if (f) {
                fputs(text, f);
                fclose(f);
            }
            rc = mst_deriv_samples_load(path, &back, err, sizeof err);
            printf("broken file: %s\n", err);
            CHECK(rc != 0 && strstr(err, "samples_bad.json") && strstr(err, "points[1].mach"),
                  "a broken state file names the file and the field");
        }
        /* gradients at an interior design */
        double *xi = malloc(nx * sizeof *xi);
        memcpy(xi, x0, nx * sizeof *xi);
        deriv_interior_design(s, xi, nx);
        deriv_random_direction(xi, dx, nx, &seed);
        check_gradients(s, &smp, xi, dx, nx);
        free(xi);
        mst_deriv_set_design(s, x0, nx, err, sizeof err);
    }
    free(x0);
    free(dx);
done:
    mst_mission_result_free(&res);
    mst_system_close(&s);
    mst_case_free(&c);
    return test_summary();
}
