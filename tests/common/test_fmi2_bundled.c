/* test_fmi2_bundled.c: an unzipped AcsDeps.fmu runs with the LAPACK, BLAS and Fortran runtime it bundles.
 *
 * argv[1] = directory the FMU was unzipped into. Checks: the 2x2 solve gives the closed form
 * x1 = (3a - 1)/5, x2 = (2 - a)/5 (1e-14 relative: LU of a 2x2 well-conditioned matrix, a few roundings),
 * dx/da = (3/5, -1/5) against central differences (1e-9: linear, rounding only), and every liblapack,
 * libopenblas, libblas, libgfortran and libquadmath mapped into the process comes from the FMU's
 * binaries/linux64 (read from /proc/self/maps), i.e. DT_RPATH $ORIGIN also resolves the bundled libraries'
 * own dependencies. Which LAPACK the unit links is Debian's liblapack.so alternative (reference LAPACK with
 * libblas, or OpenBLAS when installed, which carries its BLAS): a LAPACK, libgfortran and libquadmath must
 * be among them.
 */
#include <limits.h>
#include <stdlib.h>

#include "fmi2_dl.h"
#include "test_util.h"

log_sink *log_sink_expected;
static log_sink sink;
static fmi2_api F;

int main(int argc, char **argv)
{
    if (argc != 2) {
        printf("usage: %s <unzipped AcsDeps.fmu dir>\n", argv[0]);
        return 2;
    }
    log_sink_expected = &sink;
    char so[PATH_MAX], xml[PATH_MAX], bin[PATH_MAX], guid[64], uri[PATH_MAX + 16];
    snprintf(so, sizeof so, "%s/binaries/linux64/AcsDeps.so", argv[1]);
    snprintf(xml, sizeof xml, "%s/modelDescription.xml", argv[1]);
    snprintf(uri, sizeof uri, "file://%s/resources", argv[1]);
    if (fmi2_dl_load(&F, so) != 0 || read_guid(xml, guid) != 0 || !realpath(argv[1], bin))
        return 1;
    strncat(bin, "/binaries/linux64/", sizeof bin - strlen(bin) - 1);

    const fmi2CallbackFunctions cb = {log_sink_logger, NULL, NULL, NULL, &sink};
    fmi2Component c = F.Instantiate("deps", fmi2CoSimulation, guid, uri, &cb, fmi2False, fmi2False);
    CHECK(c != NULL, "instantiate the unzipped FMU");
    if (!c)
        return test_summary();
    fmi2ValueReference va = 0, vx[2] = {1, 2};
    double a = 0.7, x[2] = {0, 0};
    CHECK(F.SetReal(c, &va, 1, &a) == fmi2OK && F.SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0) == fmi2OK &&
              F.EnterInitializationMode(c) == fmi2OK && F.ExitInitializationMode(c) == fmi2OK,
          "initialise");
    CHECK(F.GetReal(c, vx, 2, x) == fmi2OK, "get x");
    CHECK_REL(x[0], (3 * a - 1) / 5, 1e-14, 1e-300, "x1 = (3a - 1)/5");
    CHECK_REL(x[1], (2 - a) / 5, 1e-14, 1e-300, "x2 = (2 - a)/5");
    double dv = 1.0, d[2], xp[2], xm[2], eps = 1e-3, ap = a + eps, am = a - eps;
    CHECK(F.GetDirectionalDerivative(c, vx, 2, &va, 1, &dv, d) == fmi2OK, "dirder");
    F.SetReal(c, &va, 1, &ap);
    F.GetReal(c, vx, 2, xp);
    F.SetReal(c, &va, 1, &am);
    F.GetReal(c, vx, 2, xm);
    CHECK_REL(d[0], (xp[0] - xm[0]) / (2 * eps), 1e-9, 1e-12, "dx1/da vs central difference");
    CHECK_REL(d[1], (xp[1] - xm[1]) / (2 * eps), 1e-9, 1e-12, "dx2/da vs central difference");
    CHECK(F.DoStep(c, 0.0, 0.1, fmi2True) == fmi2Error, "fixed-step unit rejects h = 0.1 (step is 0.25)");
    CHECK(F.DoStep(c, 0.0, 0.25, fmi2True) == fmi2OK, "fixed step accepted");

    /* which files back the mapped libraries */
    FILE *maps = fopen("/proc/self/maps", "r");
    CHECK(maps != NULL, "read /proc/self/maps");
    int seen[5] = {0, 0, 0, 0, 0}, outside = 0;
    static const char *libs[5] = {"liblapack.so", "libopenblas.so", "libblas.so", "libgfortran.so", "libquadmath.so"};
    char line[PATH_MAX + 256];
    while (maps && fgets(line, sizeof line, maps)) {
        char *path = strchr(line, '/');
        if (!path)
            continue;
        path[strcspn(path, "\n")] = '\0';
        const char *base = strrchr(path, '/') + 1;
        for (int i = 0; i < 5; ++i)
            if (strncmp(base, libs[i], strlen(libs[i])) == 0) {
                seen[i] = 1;
                if (strncmp(path, bin, strlen(bin)) != 0) {
                    printf("mapped from outside the FMU: %s\n", path);
                    outside = 1;
                }
            }
    }
    if (maps)
        fclose(maps);
    CHECK((seen[0] || seen[1]) && seen[3] && seen[4], "a LAPACK (liblapack or libopenblas), libgfortran, libquadmath are loaded");
    CHECK(!outside, "all of them from the FMU's binaries/linux64");
    F.FreeInstance(c);
    CHECK(sink.env_mismatch == 0, "environment passed back unchanged");
    fmi2_dl_close(&F);
    return test_summary();
}
