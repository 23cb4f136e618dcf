/* test_host.c: an FMI host that runs every unit's DefaultExperiment with default start values and writes all outputs.
 *
 * Built twice from this file (tests/interop/CMakeLists.txt): test_host_plain links nothing but the importer;
 * test_host_libs (ACS_HOST_LIBS) also links Debian's shared libsundials_cvode, liblapack and libklu and calls
 * each before loading any FMU, as a host such as OMSimulator does. The FMUs are loaded RTLD_LOCAL after the
 * host's libraries are in the global scope, which is where the dynamic loader looks first: a unit that left
 * CVodeCreate, dgetrf_ or klu_analyze to the loader would be bound to the host's copy (issue 13: a segfault
 * in CVodeSensInit). The two output files must be identical byte for byte (%.17g of every numeric output
 * after every step): the same numbers as the standalone run, to the last bit.
 * Each unit must also reach its stopTime with every output finite; for Mission (its default is the
 * built-in polar) the reference mission must be finished and conserve mass: mass = m_oem + m_payload + fuel
 * and trip_fuel = m_fuel0 - fuel, to 1e-9 relative (a sum of three numbers of ~1e4 kg: a few ulp).
 * usage: test_host OUT.txt X.fmu...
 */
#define _GNU_SOURCE /* dladdr, RTLD_DEFAULT */
#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mst_fmu.h"
#include "test_util.h"

#ifdef ACS_HOST_LIBS
#include <cvode/cvode.h>
#include <klu.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

extern void dgetrf_(const int *m, const int *n, double *a, const int *lda, int *ipiv, int *info);

/* The host's own use of its libraries: a CVODE integrator created and freed, a KLU analysis and an LU of
 * 2x2 matrices (the values are checked, so the libraries are really the ones linked). */
static void host_use_libraries(void)
{
    SUNContext ctx = NULL;
    CHECK(SUNContext_Create(NULL, &ctx) == 0, "host: SUNContext_Create (libsundials_cvode)");
    void *cv = ctx ? CVodeCreate(CV_BDF, ctx) : NULL;
    CHECK(cv != NULL, "host: CVodeCreate (libsundials_cvode)");
    CVodeFree(&cv);
    SUNContext_Free(&ctx);

    int ap[3] = {0, 2, 4}, ai[4] = {0, 1, 0, 1};
    double ax[4] = {4.0, 1.0, 1.0, 3.0}, b[2] = {1.0, 2.0};
    klu_common common;
    klu_defaults(&common);
    klu_symbolic *sym = klu_analyze(2, ap, ai, &common);
    klu_numeric *num = sym ? klu_factor(ap, ai, ax, sym, &common) : NULL;
    CHECK(num && klu_solve(sym, num, 2, 1, b, &common), "host: klu_solve (libklu)");
    /* [4 1; 1 3] x = [1; 2]: x = (1/11, 7/11), exact to rounding */
    CHECK_ABS(b[0], 1.0 / 11.0, 1e-15, "host: KLU solution x0");
    CHECK_ABS(b[1], 7.0 / 11.0, 1e-15, "host: KLU solution x1");
    klu_free_numeric(&num, &common);
    klu_free_symbolic(&sym, &common);

    int n = 2, ipiv[2], info = -1;
    double a[4] = {4.0, 1.0, 1.0, 3.0};
    dgetrf_(&n, &n, a, &n, ipiv, &info);
    CHECK(info == 0, "host: dgetrf_ (liblapack)");
    CHECK_ABS(a[3], 3.0 - 0.25, 1e-15, "host: LU pivot u22 = 3 - 1/4");

    /* the host's definitions are in the global scope, found before any FMU's */
    /* (Debian's liblapack.so.3 is an alternative: reference LAPACK, or OpenBLAS when it is installed) */
    static const char *const sym_lib[][3] = {{"CVodeCreate", "libsundials_cvode", "libsundials_cvode"},
                                             {"dgetrf_", "liblapack", "libopenblas"},
                                             {"klu_analyze", "libklu", "libklu"}};
    for (size_t i = 0; i < sizeof sym_lib / sizeof sym_lib[0]; ++i) {
        void *p = dlsym(RTLD_DEFAULT, sym_lib[i][0]);
        Dl_info di;
        CHECK(p && dladdr(p, &di) && di.dli_fname &&
                  (strstr(di.dli_fname, sym_lib[i][1]) || strstr(di.dli_fname, sym_lib[i][2])),
              "host: the global scope's definition comes from the host's shared library");
    }
}
#endif

static void quiet_log(void *user, const char *instance, int status, const char *category, const char *message)
{
    (void)user;
    if (status >= 2) /* discard and worse: shown, the run then fails its checks */
        fprintf(stderr, "[%s] %d: %s: %s\n", instance ? instance : "?", status, category ? category : "", message);
}

/* Mission flew the reference mission: finished, and mass balance (see the header). */
static void check_mission(mst_fmu *f)
{
    double finished = 0, mass = 0, fuel = 0, m_oem = 0, m_payload = 0, trip = 0, m_fuel0 = 0;
    CHECK(mst_fmu_get_by_name(f, "finished", &finished) == 0 && mst_fmu_get_by_name(f, "mass", &mass) == 0 &&
              mst_fmu_get_by_name(f, "fuel", &fuel) == 0 && mst_fmu_get_by_name(f, "m_oem", &m_oem) == 0 &&
              mst_fmu_get_by_name(f, "m_payload", &m_payload) == 0 &&
              mst_fmu_get_by_name(f, "trip_fuel", &trip) == 0 && mst_fmu_get_by_name(f, "m_fuel0", &m_fuel0) == 0,
          "Mission: outputs readable");
    CHECK(finished == 1.0, "Mission: the default experiment finishes the reference mission");
    CHECK(trip > 0.0 && fuel > 0.0, "Mission: fuel was burnt and some is left");
    CHECK_REL(mass, m_oem + m_payload + fuel, 1e-9, 1.0, "Mission: mass = m_oem + m_payload + fuel");
    CHECK_REL(trip, m_fuel0 - fuel, 1e-9, 1.0, "Mission: trip_fuel = m_fuel0 - fuel");
}

/* Runs the DefaultExperiment of one FMU (as `aerocosim check` does) and appends every output to out. */
static void run_default(const char *path, FILE *out)
{
    char err[1024];
    mst_callbacks cb = {quiet_log, NULL, 0};
    mst_fmu *f = mst_fmu_load(path, &cb, err, sizeof err);
    CHECK(f != NULL, "load the FMU");
    if (!f) {
        printf("  %s\n", err);
        return;
    }
    const mst_md *md = mst_fmu_md(f);
    const double t0 = md->default_start, t1 = md->default_stop, h = md->default_step;
    CHECK(md->has_default_stop && md->has_default_step && h > 0.0, "the unit has a DefaultExperiment");
    const long n = lround((t1 - t0) / h);
    CHECK_ABS(t0 + (double)n * h, t1, 1e-9 * fabs(t1), "stopTime is a whole number of steps");
    int ok = mst_fmu_instantiate(f, md->model_identifier) == 0 && mst_fmu_setup(f, t0, 1, t1) == 0 &&
             mst_fmu_enter_init(f) == 0 && mst_fmu_exit_init(f) == 0;
    CHECK(ok, "instantiate and initialise with default start values");
    /* the numeric outputs by type, read by value reference (as a host does, not by name) */
    unsigned *vr[3];
    size_t nv[3] = {0, 0, 0};
    for (int t = 0; t < 3; ++t)
        vr[t] = malloc((md->n_vars + 1) * sizeof(unsigned));
    for (size_t i = 0; i < md->n_vars; ++i) {
        const mst_var *v = &md->vars[i];
        if (v->causality != MST_OUTPUT)
            continue;
        const int t = v->type == MST_REAL ? 0 : (v->type == MST_INTEGER || v->type == MST_ENUMERATION) ? 1
                                              : v->type == MST_BOOLEAN                                   ? 2 : -1;
        if (t >= 0 && vr[t])
            vr[t][nv[t]++] = v->vr;
    }
    double *x = malloc((md->n_vars + 1) * sizeof(double));
    int *xi = malloc((md->n_vars + 1) * sizeof(int));
    ok = ok && vr[0] && vr[1] && vr[2] && x && xi;
    long k = 0, n_nonfinite = 0;
    for (; ok && k < n; ++k) {
        const double t = t0 + (double)k * h;
        if (mst_fmu_do_step(f, t, h) != 0)
            break;
        fprintf(out, "%s t=%.17g", md->model_identifier, t + h);
        if (mst_fmu_get_real(f, vr[0], nv[0], x) != 0)
            ++n_nonfinite;
        for (size_t i = 0; i < nv[0]; ++i) {
            n_nonfinite += !isfinite(x[i]);
            fprintf(out, " %.17g", x[i]);
        }
        for (int ty = 1; ty < 3; ++ty) {
            if ((ty == 1 ? mst_fmu_get_integer(f, vr[ty], nv[ty], xi) : mst_fmu_get_boolean(f, vr[ty], nv[ty], xi)) != 0)
                ++n_nonfinite;
            for (size_t i = 0; i < nv[ty]; ++i)
                fprintf(out, " %d", xi[i]);
        }
        fputc('\n', out);
    }
    for (int t = 0; t < 3; ++t)
        free(vr[t]);
    free(x);
    free(xi);
    printf("%s: %ld of %ld steps to t = %g s\n", md->model_identifier, k, n, t0 + (double)k * h);
    CHECK(k == n, "every step of the DefaultExperiment succeeds");
    CHECK(n_nonfinite == 0, "every output is readable and finite after every step");
    if (strcmp(md->model_identifier, "Mission") == 0)
        check_mission(f);
    mst_fmu_free(&f);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s OUT.txt X.fmu...\n", argv[0]);
        return 2;
    }
#ifdef ACS_HOST_LIBS
    host_use_libraries();
#endif
    FILE *out = fopen(argv[1], "w");
    CHECK(out != NULL, "open the output file");
    if (!out)
        return test_summary();
    for (int i = 2; i < argc; ++i)
        run_default(argv[i], out);
    CHECK(fclose(out) == 0, "write the output file");
    return test_summary();
}
