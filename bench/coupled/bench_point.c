/* bench_point.c: time per trimmed aeroelastic point of the a320 case and its FSI / trim iteration counts,
 * for the coupled (FSI tangent) and the rigid-aero trim Jacobian.
 *
 * Sequences: (a) a cruise sweep, Mach 0.78 FL350, fuel 14,000 -> 4,000 kg in 20 points, each warm-started
 * from the previous one (what a mission does); (b) the ten load cases in file order (warm-started from
 * the previous case); (c) the cruise point cold-started (zero motions, alpha = delta_e = 0) each time.
 * Prints times and ratios; asserts nothing.
 * Usage: bench_coupled_point [case dir] [fmu dir]
 */
#include "bench_clock.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "bench_system.h"
#include "mst_point.h"
#include "mst_system.h"



/* a copy of the case with the rigid Jacobian (same files, one setting changed) */
static int rigid_copy(const char *src, const char *dst)
{
    static const char *const files[] = {"case.json", "load_cases.json", "mission.json", "jig.json"};
    mkdir(dst, 0755);
    for (int i = 0; i < 4; ++i) {
        char p[2048];
        snprintf(p, sizeof p, "%s/%s", src, files[i]);
        FILE *f = fopen(p, "rb");
        if (!f) continue;
        char *b = malloc(1 << 20);
        size_t n = fread(b, 1, (1 << 20) - 1, f);
        fclose(f);
        b[n] = '\0';
        char *at = i == 0 ? strstr(b, "\"jacobian\": \"coupled\"") : NULL;
        snprintf(p, sizeof p, "%s/%s", dst, files[i]);
        f = fopen(p, "wb");
        if (at) {
            fwrite(b, 1, (size_t)(at - b), f);
            fputs("\"jacobian\": \"rigid\"", f);
            fputs(at + strlen("\"jacobian\": \"coupled\""), f);
        } else
            fputs(b, f);
        fclose(f);
        free(b);
    }
    return 0;
}

static void cold(mst_system *s)
{
    mst_fmu *a = mst_system_unit(s, MST_ROLE_AERO);
    char name[32];
    static const char *const uc[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
    mst_fmu_set_by_name(a, "alpha", 0);
    mst_fmu_set_by_name(a, "delta_e", 0);
    for (int i = 0; i < 20; ++i)
        for (int k = 0; k < 6; ++k) {
            snprintf(name, sizeof name, "disp[%d].%s", i, uc[k]);
            mst_fmu_set_by_name(a, name, 0);
        }
}

static int run(const char *case_dir, const char *fmu, const char *label)
{
    char err[4096];
    mst_case *c = mst_case_load(case_dir, err, sizeof err);
    if (!c) return fprintf(stderr, "%s\n", err), 1;
    mst_callbacks cb = {bench_quiet, NULL, 0};
    const double t_open = bench_now();
    mst_system *s = mst_system_open(c, fmu, &cb, err, sizeof err);
    if (!s) return fprintf(stderr, "%s\n", err), mst_case_free(&c), 1;
    printf("%s Jacobian (system open: %.3f s)\n", label, bench_now() - t_open);
    mst_point_settings set;
    mst_point_settings_from_case(c, &set);
    mst_point_out o;
    mst_point_stats st;
    /* (a) cruise sweep */
    int trim = 0, fsi = 0, sw = 0, n = 20;
    double t0 = bench_now();
    for (int k = 0; k < n; ++k) {
        mst_point_in in = {.mach = 0.78, .altitude = 10668, .nz = 1, .payload = 20000,
                           .fuel = 14000 - 10000.0 * k / (n - 1), .thrust_from_trim = 1};
        if (mst_point_trim_ex(s, &in, &set, &o, &st, err, sizeof err)) return fprintf(stderr, "%s\n", err), 1;
        trim += o.trim_iterations;
        fsi += o.fsi_iterations;
        sw += st.tangent_sweeps;
    }
    double dt = bench_now() - t0;
    printf("  (a) cruise sweep, warm:   %2d points  %7.2f ms/point  trim %.2f  FSI %.1f  tangent sweeps %.1f per point\n",
           n, 1e3 * dt / n, (double)trim / n, (double)fsi / n, (double)sw / n);
    /* (b) load cases */
    trim = fsi = sw = 0;
    n = (int)mst_case_n_load_cases(c);
    t0 = bench_now();
    for (int k = 0; k < n; ++k) {
        const mst_load_case *l = mst_case_load_case(c, (size_t)k);
        mst_point_in in = {.mach = l->mach, .altitude = l->altitude, .nz = l->nz, .payload = l->payload,
                           .fuel = l->fuel, .thrust_from_trim = 1};
        if (mst_point_trim_ex(s, &in, &set, &o, &st, err, sizeof err)) return fprintf(stderr, "%s\n", err), 1;
        trim += o.trim_iterations;
        fsi += o.fsi_iterations;
        sw += st.tangent_sweeps;
    }
    dt = bench_now() - t0;
    printf("  (b) ten load cases, warm: %2d points  %7.2f ms/point  trim %.2f  FSI %.1f  tangent sweeps %.1f per point\n",
           n, 1e3 * dt / n, (double)trim / n, (double)fsi / n, (double)sw / n);
    /* (c) cold starts */
    trim = fsi = sw = 0;
    n = 10;
    double tc = 0;
    for (int k = 0; k < n; ++k) {
        cold(s);
        mst_point_in in = {.mach = 0.78, .altitude = 10668, .nz = 1, .payload = 20000, .fuel = 8000,
                           .thrust_from_trim = 1};
        t0 = bench_now();
        if (mst_point_trim_ex(s, &in, &set, &o, &st, err, sizeof err)) return fprintf(stderr, "%s\n", err), 1;
        tc += bench_now() - t0;
        trim += o.trim_iterations;
        fsi += o.fsi_iterations;
        sw += st.tangent_sweeps;
    }
    printf("  (c) cruise point, cold:   %2d points  %7.2f ms/point  trim %.2f  FSI %.1f  tangent sweeps %.1f per point\n",
           n, 1e3 * tc / n, (double)trim / n, (double)fsi / n, (double)sw / n);
    mst_system_close(&s);
    mst_case_free(&c);
    return 0;
}

int main(int argc, char **argv)
{
    const char *case_dir = argc > 1 ? argv[1] : BENCH_CASE, *fmu = argc > 2 ? argv[2] : BENCH_FMU_DIR;
    char tmp[] = "/tmp/bench_coupled_XXXXXX";
    if (!mkdtemp(tmp)) return 1;
    rigid_copy(case_dir, tmp);
    int rc = run(case_dir, fmu, "coupled") || run(tmp, fmu, "rigid");
    static const char *const files[] = {"case.json", "load_cases.json", "mission.json", "jig.json"};
    for (int i = 0; i < 4; ++i) {
        char p[256];
        snprintf(p, sizeof p, "%s/%s", tmp, files[i]);
        remove(p);
    }
    rmdir(tmp);
    return rc;
}
