/* test_fmu.c: the importer (mst_fmu.h) on the hand-written fixture FMU, and its error paths on archives made here.
 *
 * Usage: test_fmu FIXTURE.fmu MISSING_SYMBOLS.fmu WORK_DIR
 * The fixture integrates dx/dt = u - k x exactly per step, so after n steps of h from x0 the closed form
 * x(t) = x0 e^{-kt} + u/k (1 - e^{-kt}) holds to rounding: relative 1e-12 leaves room for ~n ulp of
 * accumulated rounding over the few steps taken. State save/restore must reproduce results bit for bit
 * (the same operations on the same doubles), so those checks are exact.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mst_fmu.h"
#include "mst_test_run.h"
#include "mst_test_zip.h"
#include "mst_unzip.h"
#include "test_util.h"

typedef struct log_capture {
    char all[16384];
    int n_error;
} log_capture;

static void capture(void *user, const char *instance, int status, const char *category, const char *message)
{
    log_capture *lc = user;
    size_t l = strlen(lc->all);
    snprintf(lc->all + l, sizeof lc->all - l, "[%s|%d|%s] %s\n", instance, status, category, message);
    if (status >= 3)
        ++lc->n_error;
}

static int logged(const log_capture *lc, const char *s)
{
    return strstr(lc->all, s) != NULL;
}

static double closed_form(double x0, double k, double u, double t)
{
    return x0 * exp(-k * t) + u / k * (1.0 - exp(-k * t));
}

static char g_tmp[1024]; /* the TMPDIR of this test: every importer directory goes there */

static void test_lifecycle(const char *fmu_path)
{
    log_capture lc = {{0}, 0};
    mst_callbacks cb = {capture, &lc, 1};
    char err[1024];
    mst_fmu *f = mst_fmu_load(fmu_path, &cb, err, sizeof err);
    CHECK(f != NULL, "fixture loads");
    if (!f) {
        printf("  %s\n", err);
        return;
    }
    CHECK(strncmp(mst_fmu_unzip_dir(f), g_tmp, strlen(g_tmp)) == 0, "unzip directory is under TMPDIR");
    CHECK(mst_test_count_entries(g_tmp) == 1, "one private directory while loaded");
    CHECK(strcmp(mst_fmu_path(f), fmu_path) == 0, "path kept");
    const mst_md *md = mst_fmu_md(f);
    CHECK(md && strcmp(md->model_identifier, "MstDecay") == 0 && md->n_vars == 7, "model description");
    CHECK(mst_fmu_symbol(f, "fmi2DoStep") != NULL && mst_fmu_symbol(f, "fmi2GetStringStatus") != NULL,
          "symbols resolved");
    CHECK(mst_fmu_symbol(f, "fmi2NoSuchFunction") == NULL, "unknown symbol name gives NULL");
    unsigned vr = 99;
    mst_type ty = MST_STRING;
    CHECK(mst_fmu_vr(f, "y", &vr, &ty) == 0 && vr == 4 && ty == MST_REAL, "vr of y");
    CHECK(mst_fmu_vr(f, "nope", &vr, &ty) == -1, "vr of an unknown name");

    /* Call sequence kept on the importer side: stepping before instantiation is refused. */
    CHECK(mst_fmu_do_step(f, 0.0, 0.1) == 3, "do_step before instantiate fails");
    CHECK(logged(&lc, "MstDecay.fmu: fmi2DoStep: illegal call sequence"), "message names the FMU and function");

    CHECK(mst_fmu_instantiate(f, "dec1") == 0, "instantiate");
    char want[2048];
    snprintf(want, sizeof want, "[dec1|0|logAll] resources at file://%s/resources\n", mst_fmu_unzip_dir(f));
    CHECK(logged(&lc, want), "resource location is the file URI of <unzip dir>/resources, via the logger");
    CHECK(mst_fmu_instantiate(f, "dec2") == 3, "a second instantiate is refused");
    CHECK(mst_fmu_setup(f, 0.0, 1, 1.0) == 0, "setup");
    const double k = 0.5, x0 = 2.0, u = 0.3;
    CHECK(mst_fmu_set_by_name(f, "k", k) == 0 && mst_fmu_set_by_name(f, "x0", x0) == 0 &&
              mst_fmu_set_by_name(f, "u", u) == 0,
          "set by name");
    lc.all[0] = '\0';
    CHECK(mst_fmu_set_by_name(f, "nope", 1.0) == 3 && logged(&lc, "\"nope\""), "unknown name is an error naming it");
    CHECK(mst_fmu_set_by_name(f, "n_steps", 1.5) == 3 && logged(&lc, "1.5 is not a 32-bit integer"),
          "non-integer value for an Integer");
    CHECK(mst_fmu_enter_init(f) == 0, "enter init");

    /* Directional derivatives in initialization mode: unknowns x, y; knowns x0, u. The fixture is linear,
     * so central differences are exact up to rounding of O(eps |x| / delta): 1e-8 relative is ample. */
    unsigned long long seed = 12345;
    const unsigned unk[2] = {3, 4}, kn[2] = {1, 2};
    for (int trial = 0; trial < 3; ++trial) {
        double dk[2] = {test_rand(&seed), test_rand(&seed)}, du[2] = {0, 0};
        CHECK(mst_fmu_dirder(f, unk, 2, kn, 2, dk, du) == 0, "dirder");
        const double delta = 1e-4;
        double base[2] = {x0, u}, plus[2], minus[2], yp[2], ym[2];
        for (int j = 0; j < 2; ++j) {
            plus[j] = base[j] + delta * dk[j];
            minus[j] = base[j] - delta * dk[j];
        }
        mst_fmu_set_real(f, kn, 2, plus);
        mst_fmu_get_real(f, unk, 2, yp);
        mst_fmu_set_real(f, kn, 2, minus);
        mst_fmu_get_real(f, unk, 2, ym);
        mst_fmu_set_real(f, kn, 2, base);
        for (int i = 0; i < 2; ++i)
            CHECK_REL(du[i], (yp[i] - ym[i]) / (2 * delta), 1e-8, 1e-8, "dirder vs central difference");
    }
    CHECK(mst_fmu_exit_init(f) == 0, "exit init");
    CHECK(logged(&lc, "[dec1|0|logAll] initialised: x = 2, k = 0.5"),
          "variadic message formatted and #r3# replaced by the variable name");

    const double h = 0.1;
    double x = 0, y = 0;
    for (int n = 0; n < 5; ++n)
        CHECK(mst_fmu_do_step(f, n * h, h) == 0, "step");
    mst_fmu_get_by_name(f, "x", &x);
    mst_fmu_get_by_name(f, "y", &y);
    CHECK_REL(x, closed_form(x0, k, u, 5 * h), 1e-12, 1e-300, "x(0.5) closed form");
    CHECK_REL(y, 2 * closed_form(x0, k, u, 5 * h) + u, 1e-12, 1e-300, "y = 2x + u");
    int iv = -1, bv = -1;
    const unsigned zero = 0;
    CHECK(mst_fmu_get_integer(f, &zero, 1, &iv) == 0 && iv == 5, "Integer output n_steps = 5");
    CHECK(mst_fmu_get_boolean(f, &zero, 1, &bv) == 0 && bv == 1, "Boolean output positive");

    /* FMU state: save at t = 0.5, run 3 steps, restore, run the same 3 steps: identical. */
    mst_fmu_state *s = NULL, *s2 = NULL;
    CHECK(mst_fmu_get_state(f, &s) == 0 && s != NULL, "get state");
    for (int n = 5; n < 8; ++n)
        mst_fmu_do_step(f, n * h, h);
    double x8 = 0, x_back = 0, x8b = 0;
    mst_fmu_get_by_name(f, "x", &x8);
    CHECK(mst_fmu_set_state(f, s) == 0, "set state");
    mst_fmu_get_by_name(f, "x", &x_back);
    CHECK(x_back == x, "restored x equals the saved x exactly");
    for (int n = 5; n < 8; ++n)
        mst_fmu_do_step(f, n * h, h);
    mst_fmu_get_by_name(f, "x", &x8b);
    CHECK(x8b == x8, "re-run after restore is bit-identical");
    unsigned char *bytes = NULL;
    size_t nb = 0;
    CHECK(mst_fmu_serialize_state(f, s, &bytes, &nb) == 0 && nb > 0, "serialize");
    CHECK(mst_fmu_deserialize_state(f, bytes, nb, &s2) == 0 && s2 != NULL, "deserialize");
    free(bytes);
    CHECK(mst_fmu_set_state(f, s2) == 0, "set deserialized state");
    mst_fmu_get_by_name(f, "x", &x_back);
    CHECK(x_back == x, "deserialized state holds the saved x");
    mst_fmu_free_state(f, &s);
    CHECK(s == NULL, "free_state sets NULL");
    /* s2 is left for mst_fmu_free to release (valgrind proves it does). */

    /* An FMU error: the fixture refuses to set an output. */
    lc.all[0] = '\0';
    const unsigned xvr = 3;
    const double one = 1.0;
    CHECK(mst_fmu_set_real(f, &xvr, 1, &one) == 3, "set an output: the FMU returns fmi2Error");
    CHECK(logged(&lc, "MstDecay.fmu: fmi2SetReal returned fmi2Error"), "message names FMU, function and status");
    CHECK(logged(&lc, "cannot set x"), "the FMU's own message reaches the logger");
    CHECK(mst_fmu_do_step(f, 0.5, h) == 3 && logged(&lc, "in the error state"), "after an error, stepping is refused");
    CHECK(mst_fmu_reset(f) == 0, "reset is allowed in the error state");
    mst_fmu_free(&f);
    CHECK(f == NULL, "mst_fmu_free sets NULL");
    CHECK(mst_test_count_entries(g_tmp) == 0, "temporary directory removed by mst_fmu_free");

    /* Free while stepping (terminate + free done by mst_fmu_free), and free right after load. */
    f = mst_fmu_load(fmu_path, &cb, err, sizeof err);
    CHECK(f && mst_fmu_instantiate(f, NULL) == 0 && mst_fmu_setup(f, 0, 0, 0) == 0 && mst_fmu_enter_init(f) == 0 &&
              mst_fmu_exit_init(f) == 0 && mst_fmu_do_step(f, 0, 0.25) == 0,
          "second instance steps");
    mst_fmu_free(&f);
    mst_fmu_free(&f); /* safe on *f == NULL */
    mst_fmu_free(NULL);
    f = mst_fmu_load(fmu_path, NULL, err, sizeof err);
    CHECK(f != NULL, "load without callbacks");
    mst_fmu_free(&f);
    CHECK(mst_test_count_entries(g_tmp) == 0, "no directory left after the second and third loads");
}

static void expect_load_error(const char *path, const char *what, const char *must_contain)
{
    char err[1024] = "";
    mst_fmu *f = mst_fmu_load(path, NULL, err, sizeof err);
    CHECK(f == NULL, what);
    CHECK(strstr(err, must_contain) != NULL, what);
    if (!strstr(err, must_contain))
        printf("  message was: %s\n", err);
    mst_fmu_free(&f);
    CHECK(mst_test_count_entries(g_tmp) == 0, "no temporary directory left after a failed load");
}

static void test_errors(const char *work)
{
    char p[1200];
    snprintf(p, sizeof p, "%s/does_not_exist.fmu", work);
    expect_load_error(p, "missing file", "does_not_exist.fmu: cannot open");

    snprintf(p, sizeof p, "%s/not_a_zip.fmu", work);
    FILE *fz = fopen(p, "w");
    CHECK(fz != NULL, "can write in WORK_DIR");
    if (!fz)
        return;
    fputs("plain text\n", fz);
    fclose(fz);
    expect_load_error(p, "not a zip", "not a zip archive");

    const char *n1[] = {"readme.txt"}, *c1[] = {"no description here\n"};
    snprintf(p, sizeof p, "%s/no_md.fmu", work);
    mst_test_write_zip(p, n1, c1, 1);
    expect_load_error(p, "zip without modelDescription.xml", "no modelDescription.xml");

    const char *n2[] = {"modelDescription.xml"}, *c2[] = {"<?xml version=\"1.0\"?>\n<fmiModelDescription>\n<a>\n"};
    snprintf(p, sizeof p, "%s/bad_xml.fmu", work);
    mst_test_write_zip(p, n2, c2, 1);
    expect_load_error(p, "not well-formed XML", "modelDescription.xml:");

    /* Zip-slip: an entry "../escaped.txt" would land in WORK_DIR (the parent of TMPDIR's child). */
    char esc[1200];
    const char *n3[] = {"modelDescription.xml", "../../escaped.txt"}, *c3[] = {"<a/>", "gotcha"};
    snprintf(p, sizeof p, "%s/slip.fmu", work);
    mst_test_write_zip(p, n3, c3, 2);
    expect_load_error(p, "zip-slip with ..", "refused");
    snprintf(esc, sizeof esc, "%s/escaped.txt", work);
    CHECK(!mst_test_exists(esc), "nothing written outside the extraction directory");
    const char *n4[] = {"/tmp/abs_escaped.txt"}, *c4[] = {"gotcha"};
    snprintf(p, sizeof p, "%s/slip_abs.fmu", work);
    mst_test_write_zip(p, n4, c4, 1);
    expect_load_error(p, "zip-slip with an absolute path", "refused");

    CHECK(mst_zip_name_safe("binaries/linux64/a.so") && mst_zip_name_safe("a..b/c") && mst_zip_name_safe("x/"),
          "ordinary names are safe");
    CHECK(!mst_zip_name_safe("../a") && !mst_zip_name_safe("a/../../b") && !mst_zip_name_safe("a/..") &&
              !mst_zip_name_safe("/etc/passwd") && !mst_zip_name_safe("C:/x") && !mst_zip_name_safe("a\\..\\b") &&
              !mst_zip_name_safe(""),
          "escaping names are refused");
}

static void test_missing_symbols(const char *path)
{
    char err[1024] = "";
    mst_fmu *f = mst_fmu_load(path, NULL, err, sizeof err);
    CHECK(f == NULL, "strict load rejects an FMU with missing functions");
    CHECK(strstr(err, "fmi2CancelStep") && strstr(err, "fmi2GetStringStatus"), "message names every missing function");
    f = mst_fmu_load_lenient(path, NULL, err, sizeof err);
    CHECK(f != NULL, "lenient load accepts it");
    CHECK(f && mst_fmu_symbol(f, "fmi2CancelStep") == NULL && mst_fmu_symbol(f, "fmi2DoStep") != NULL,
          "missing symbol is NULL, others resolved");
    mst_fmu_free(&f);
    CHECK(mst_test_count_entries(g_tmp) == 0, "no directory left");
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        printf("usage: test_fmu FIXTURE.fmu MISSING.fmu WORK_DIR\n");
        return 2;
    }
    const char *work = argv[3];
    mkdir(work, 0700);
    snprintf(g_tmp, sizeof g_tmp, "%s/tmp", work);
    mkdir(g_tmp, 0700);
    if (mst_test_count_entries(g_tmp) != 0)
        mst_rmtree(g_tmp), mkdir(g_tmp, 0700);
    setenv("TMPDIR", g_tmp, 1);
    test_lifecycle(argv[1]);
    test_errors(work);
    test_missing_symbols(argv[2]);
    return test_summary();
}
