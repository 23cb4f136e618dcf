/* test_mission_coupled.c: the fully coupled mission's total derivatives (mst_deriv_mission_coupled.h:
 * the trimmed aeroelastic point as the analysis, its point adjoint at every point) against central
 * differences of the whole coupled mission, on a short program (deriv.mission.coupled).
 *
 * Short program (written here; the reference mission's climb, a short cruise, the step climb, a second
 * cruise of 100 km, and the landing weight fraction in place of the descent): every one of the 12 mission
 * design variables is present. The grid is fixed (t_est of the base design); tight point settings (FSI and
 * trim 1e-13, deriv_test.h), drag loop 1e-13 and Mission's CVODES rtol 1e-12 (the case is copied to the work
 * folder with parameters.mission.solver.rtol added: the case's 1e-10 leaves ~1e-10 relative noise in trip
 * fuel, 1e-4 of the smallest differences here), so the mission's noise is far below the differences. The initial design is moved off its bounds (deriv_test.h) so a step stays feasible.
 * For Euler (N = 16) and, in the full run, Simpson (split_switches 0, N = 8), along one random direction in
 * (Structure's x, every variable on its own scale, e dx = 1e-4 x; the 12 mission variables) the directional derivatives of
 * trip fuel, range, landing fuel, take-off mass and highest altitude equal the Richardson-extrapolated
 * central difference at steps e and e/2 (e = 1e-3 of the direction: the extrapolated truncation is O(e^4))
 * to 1e-5 relative (floor 1e-6 of the function's value: highest altitude does not move with x). A second,
 * x-only direction (e dx = 1e-3 x: x alone moves trip fuel by only ~1e-8 relative at the smaller step, near
 * the analysis' noise) checks the structural chain (drag's d/dx and the OEM's 2 d m_wing_half / dx) alone.
 * Usage: test_mission_coupled <case dir> <fmu dir> <work dir> [quick]   (quick, the suite's: Euler and the
 * combined direction; the full run adds the x-only direction and Simpson, several minutes)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "deriv_test.h"
#include "mst_deriv_mission_coupled.h"
#include "mst_mission_program.h"

static const char *const short_program =
    "{\"segments\": [\n"
    " {\"id\": \"1.1\", \"kind\": \"weight_fraction\", \"wf\": 0.9959, \"end\": {\"fl\": 30}},\n"
    " {\"id\": \"2.4\", \"kind\": \"acceleration\", \"climb_rate_m_s\": 6.096, \"thrust_setting\": 0.773, \"end\": {\"cas_kt\": 250}},\n"
    " {\"id\": \"2.5\", \"kind\": \"climb_cas\", \"cas_kt\": 250, \"thrust_setting\": 0.587, \"end\": {\"fl\": 100}},\n"
    " {\"id\": \"2.6\", \"kind\": \"acceleration\", \"climb_rate_m_s\": 1.524, \"thrust_setting\": 0.556, \"end\": {\"cas_kt\": 300}},\n"
    " {\"id\": \"2.7\", \"kind\": \"climb_cas\", \"cas_kt\": 300, \"thrust_setting\": 0.641, \"end\": {\"mach\": 0.76}},\n"
    " {\"id\": \"2.8\", \"kind\": \"climb_mach\", \"mach\": 0.76, \"thrust_setting\": 0.672, \"end\": {\"fl\": 328}},\n"
    " {\"id\": \"2.9\", \"kind\": \"acceleration\", \"climb_rate_m_s\": 0.0, \"thrust_setting\": 0.678, \"end\": {\"mach\": 0.78}},\n"
    " {\"id\": \"3.1\", \"kind\": \"cruise\", \"climb_rate_m_s\": 0.0, \"mach\": 0.78, \"end\": {\"fuel_ratio\": 0.98}},\n"
    " {\"id\": \"3.2\", \"kind\": \"climb_rate_mach\", \"climb_rate_m_s\": 1.524, \"mach\": 0.78, \"end\": {\"delta_fl\": 20}},\n"
    " {\"id\": \"3.3\", \"kind\": \"cruise\", \"climb_rate_m_s\": 0.0, \"mach\": 0.78, \"end\": {\"distance_km\": 100}},\n"
    " {\"id\": \"5.1\", \"kind\": \"weight_fraction\", \"wf\": 0.9919, \"end\": {\"fl\": 0}}\n"
    "], \"start\": {\"payload_kg\": 20000, \"tow_kg\": 77000}, \"sample_points\": {\"n\": [2]}}\n";

/* the 12 mission variables' step scales (as test_mission_analytic.c) */
static const double scale[MST_DMS_N_DESIGN] = {100.0, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01,
                                               0.05,  30.0, 0.003, 20.0, 5000.0};

/* Moves program p and fuel by e along the 12-variable direction dv (design variable order). */
static void program_step(const mst_mission_program *p0, const int *idx, const double *dv, double e,
                         mst_mission_program *p, double *fuel0)
{
    *p = *p0;
    *fuel0 += e * dv[0];
    for (int v = 1; v < MST_DMS_N_DESIGN; ++v) {
        const int q = idx[v] - 2, j = q / 3, w = q % 3;
        double *f = w == 0 ? p->c1 : w == 1 ? p->c2 : p->end_value;
        f[j] += e * dv[v];
    }
}

/* Copies case dir src to dst with Mission's solver.rtol = 1e-12 added to its parameters. Returns 0 or -1. */
static int tight_case(const char *src, const char *dst)
{
    static const char *const files[4] = {"case.json", "load_cases.json", "mission.json", "jig.json"};
    char path[4096];
    for (int i = 0; i < 4; ++i) {
        snprintf(path, sizeof path, "%s/%s", src, files[i]);
        char *t = test_read_file(path);
        if (!t)
            return -1;
        snprintf(path, sizeof path, "%s/%s", dst, files[i]);
        FILE *f = fopen(path, "w");
        const char *key = "\"parameters\": {", *at = i == 0 ? strstr(t, key) : NULL;
        int ok = f && (i != 0 || at);
        if (ok && at) {
            fwrite(t, 1, (size_t)(at - t) + strlen(key), f);
            fputs("\n    \"mission\": {\"solver.rtol\": {\"value\": 1e-12, \"source\": \"test: tight CVODES tolerance\"}},",
                  f);
            fputs(at + strlen(key), f);
        } else if (ok)
            fputs(t, f);
        if (f)
            ok = fclose(f) == 0 && ok;
        free(t);
        if (!ok)
            return -1;
    }
    return 0;
}

static int values(mst_system *s, const mst_mission_program *p, const mst_mission_settings *set,
                  const mst_point_settings *ps, double fuel0, const double *x, size_t nx, double f[MST_DMS_N])
{
    char err[4096];
    mst_mission_result r;
    if (mst_deriv_set_design(s, x, nx, err, sizeof err) != 0 ||
        mst_deriv_mission_coupled_fly(s, p, set, ps, fuel0, &r, err, sizeof err) != 0) {
        printf("mission failed: %s\n", err);
        return -1;
    }
    mst_deriv_mission_values(&r, f);
    mst_mission_result_free(&r);
    return 0;
}

static void check_direction(mst_system *s, const mst_mission_program *p0, const mst_mission_settings *set,
                            const mst_point_settings *ps, double fuel0, const double *x0, size_t nx,
                            const mst_deriv_mission_coupled *d, const int *idx, const double *dx,
                            const double *dv, const char *label)
{
    double dd[MST_DMS_N];
    for (int f = 0; f < MST_DMS_N; ++f) {
        dd[f] = 0.0;
        for (size_t k = 0; k < nx; ++k)
            dd[f] += d->d_struct[(size_t)f * nx + k] * dx[k];
        for (int v = 0; v < MST_DMS_N_DESIGN; ++v)
            dd[f] += d->d_design[f][v] * dv[v];
    }
    double *xs = malloc(nx * sizeof *xs);
    double fd[2][MST_DMS_N];
    int ok = xs != NULL;
    for (int h = 0; h < 2 && ok; ++h) {
        const double e = h == 0 ? 1e-3 : 5e-4;
        double fp[MST_DMS_N], fm[MST_DMS_N];
        for (int sg = 0; sg < 2 && ok; ++sg) {
            const double es = sg == 0 ? e : -e;
            mst_mission_program p;
            double f0 = fuel0;
            program_step(p0, idx, dv, es, &p, &f0);
            for (size_t k = 0; k < nx; ++k)
                xs[k] = x0[k] + es * dx[k];
            ok = values(s, &p, set, ps, f0, xs, nx, sg == 0 ? fp : fm) == 0;
        }
        for (int f = 0; ok && f < MST_DMS_N; ++f)
            fd[h][f] = (fp[f] - fm[f]) / (2.0 * e);
    }
    CHECK(ok, "perturbed missions flown");
    for (int f = 0; ok && f < MST_DMS_N; ++f) {
        const double rich = (4.0 * fd[1][f] - fd[0][f]) / 3.0;
        char what[160];
        printf("  %s %-16s reverse %.10e  central(e) %.10e  central(e/2) %.10e  Richardson %.10e  rel %.2e\n",
               label, mst_dms_name[f], dd[f], fd[0][f], fd[1][f], rich, fabs(dd[f] - rich) / fmax(fabs(rich), 1e-300));
        snprintf(what, sizeof what, "%s: d %s", label, mst_dms_name[f]);
        CHECK_REL(dd[f], rich, 1e-5, 1e-6 * fabs(d->m.value[f]), what);
    }
    free(xs);
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        printf("usage: test_mission_coupled <case dir> <fmu dir> <work dir> [quick]\n");
        return 2;
    }
    const int quick = argc > 4 && strcmp(argv[4], "quick") == 0;
    char err[4096], path[4096];
    snprintf(path, sizeof path, "%s/short_mission.json", argv[3]);
    FILE *fp = fopen(path, "w");
    CHECK(fp != NULL, "write the short program");
    if (!fp)
        return test_summary();
    fputs(short_program, fp);
    fclose(fp);
    mst_mission_program prog;
    CHECK(mst_mission_program_load(path, &prog, err, sizeof err) == 0, err);
    char case_dir[2048];
    snprintf(case_dir, sizeof case_dir, "%s/case_tight", argv[3]);
    mkdir(case_dir, 0755);
    CHECK(tight_case(argv[1], case_dir) == 0, "copy the case with Mission's rtol 1e-12");
    mst_case *c = mst_case_load(case_dir, err, sizeof err);
    CHECK(c != NULL, err);
    if (!c)
        return test_summary();
    mst_callbacks cb = {deriv_quiet_log, NULL, 0};
    mst_system *s = mst_system_open(c, argv[2], &cb, err, sizeof err);
    CHECK(s != NULL, err);
    if (s) {
        const size_t nx = mst_deriv_n_design(s);
        double *x0 = malloc(nx * sizeof *x0), *dx = malloc(nx * sizeof *dx), *zero = calloc(nx, sizeof *zero);
        mst_deriv_get_design(s, x0, nx, err, sizeof err);
        deriv_interior_design(s, x0, nx);
        CHECK(mst_deriv_set_design(s, x0, nx, err, sizeof err) == 0, err);
        mst_point_settings ps;
        deriv_tight_settings(&ps);
        int idx[MST_DMS_N_DESIGN];
        CHECK(mst_dms_design_index((const char (*)[16])prog.id, prog.n_seg, idx, err, sizeof err) == 0, err);
        /* the fixed grid and initial fuel of the base design */
        mst_mission_coupled mc;
        double t_est = 0.0;
        CHECK(mst_mission_coupled_prepare(s, &prog, &mc, err, sizeof err) == 0 &&
                  mst_mission_estimate_time(mc.mission, NULL, &t_est, err, sizeof err) == 0,
              err);
        const double fuel0 = mc.m_fuel0;
        unsigned long long seed = 0xdecade10ULL;
        for (int sc = 0; sc < (quick ? 1 : 2); ++sc) {
            mst_mission_settings set;
            mst_mission_settings_default(&set);
            set.scheme = sc == 0 ? MST_MISSION_EULER : MST_MISSION_SIMPSON;
            set.n_steps = sc == 0 ? 16 : 8;
            set.t_est = t_est;
            set.split_switches = 0;
            set.loop_tol = 1e-13;
            set.loop_max_iter = 30;
            mst_deriv_mission_coupled d;
            int rc = mst_deriv_mission_coupled_run(s, &prog, &set, &ps, fuel0, nx, &d, err, sizeof err);
            CHECK(rc == 0, err);
            if (rc != 0)
                continue;
            printf("%s N %d: trip fuel %.6f kg, range %.3f m; %ld steps, %ld analyses; flight with recording "
                   "%.2f s (point adjoints %.2f s), sweep %.3f s\n",
                   sc == 0 ? "euler" : "simpson", set.n_steps, d.m.value[MST_DMS_TRIP_FUEL],
                   d.m.value[MST_DMS_RANGE], d.m.n_steps, d.m.n_points, d.t_analysis, d.t_adjoint, d.t_derivative);
            double dv[MST_DMS_N_DESIGN], dv0[MST_DMS_N_DESIGN] = {0};
            for (int v = 0; v < MST_DMS_N_DESIGN; ++v)
                dv[v] = scale[v] * test_rand(&seed);
            deriv_random_direction(x0, dx, nx, &seed);
            for (size_t k = 0; k < nx; ++k)
                dx[k] *= 0.1; /* e dx = 1e-4 x: the point test's step */
            check_direction(s, &prog, &set, &ps, fuel0, x0, nx, &d, idx, dx, dv, "x and mission");
            if (!quick) {
                /* x alone moves trip fuel by ~1e-8 relative at e dx = 1e-4 x, near the analysis' noise (the e / 2
                 * difference then errs by 1e-5): ten times the step */
                for (size_t k = 0; k < nx; ++k)
                    dx[k] *= 10.0;
                check_direction(s, &prog, &set, &ps, fuel0, x0, nx, &d, idx, dx, dv0, "x only");
            }
            mst_deriv_mission_coupled_free(&d);
            CHECK(mst_deriv_set_design(s, x0, nx, err, sizeof err) == 0, err);
        }
        free(x0);
        free(dx);
        free(zero);
    }
    mst_system_close(&s);
    mst_case_free(&c);
    return test_summary();
}
