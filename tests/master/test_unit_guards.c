/* test_unit_guards.c: the units refuse nonsense instead of returning it with fmi2OK (issue 14 item 4), through
 * the importer on the built FMUs.
 *
 *  - Trim: g = 0 and g = 1e308 are refused by fmi2SetReal (declared range 9.0..10.5 m/s2); 9.80665 is taken.
 *  - Aerodynamics: a fuselage of fineness 1.5 (length 6 m, diameter 4 m, both inside their declared
 *    ranges) makes the model refuse (fmi2Error with a message) instead of NaN drag with fmi2OK.
 *  - every unit: a NaN seed to fmi2GetDirectionalDerivative is fmi2Error, not NaN with fmi2OK;
 *  - Trim: outputs read after fmi2Terminate follow the last set before the step (no stale values): the
 *    value read after terminate equals the value of a fresh instance brought to the same inputs.
 * Usage: test_unit_guards FMU_DIR
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "mst_fmu.h"
#include "test_util.h"

static int g_errors;
static void count_log(void *u, const char *inst, int status, const char *cat, const char *msg)
{
    (void)u, (void)inst, (void)cat, (void)msg;
    if (status >= 3)
        ++g_errors;
}

static mst_fmu *start(const char *dir, const char *unit)
{
    char path[4200], err[2048];
    snprintf(path, sizeof path, "%s/%s.fmu", dir, unit);
    static const mst_callbacks cb = {count_log, NULL, 0};
    mst_fmu *f = mst_fmu_load(path, &cb, err, sizeof err);
    CHECK(f != NULL, err);
    if (f && (mst_fmu_instantiate(f, unit) >= 3 || mst_fmu_setup(f, 0.0, 0, 0.0) >= 3)) mst_fmu_free(&f);
    return f;
}

static void test_trim_g(const char *dir)
{
    mst_fmu *f = start(dir, "Trim");
    if (!f) return;
    CHECK(mst_fmu_set_by_name(f, "g", 0.0) == 3, "Trim refuses g = 0");
    mst_fmu_free(&f);
    f = start(dir, "Trim");
    CHECK(f && mst_fmu_set_by_name(f, "g", 1e308) == 3, "Trim refuses g = 1e308");
    mst_fmu_free(&f);
    f = start(dir, "Trim");
    CHECK(f && mst_fmu_set_by_name(f, "g", 9.80665) == 0, "Trim takes standard gravity");
    mst_fmu_free(&f);
}

static void test_aero_fineness(const char *dir)
{
    mst_fmu *f = start(dir, "Aerodynamics");
    if (!f) return;
    CHECK(mst_fmu_set_by_name(f, "fuselage_length", 6.0) == 0 && mst_fmu_set_by_name(f, "fuselage_diameter", 4.0) == 0,
          "length 6 m and diameter 4 m are inside their declared ranges");
    int st = mst_fmu_enter_init(f);
    if (st < 3) st = mst_fmu_exit_init(f);
    double drag = 0.0;
    int sg = st < 3 ? mst_fmu_get_by_name(f, "drag", &drag) : 3;
    CHECK(st >= 3 || sg >= 3, "fineness 1.5 is refused (no drag with fmi2OK)");
    CHECK(!(st < 3 && sg < 3 && isnan(drag)), "no NaN drag with fmi2OK");
    mst_fmu_free(&f);
}

/* a NaN seed: the first Real output against the first Real input */
static void test_nan_seed(const char *dir, const char *unit)
{
    mst_fmu *f = start(dir, unit);
    if (!f) return;
    CHECK(mst_fmu_enter_init(f) < 3 && mst_fmu_exit_init(f) < 3, unit);
    const mst_md *md = mst_fmu_md(f);
    unsigned in = 0, out = 0;
    int hi = 0, ho = 0;
    for (size_t i = 0; i < md->n_vars; ++i) {
        if (!hi && md->vars[i].causality == MST_INPUT && md->vars[i].type == MST_REAL) in = md->vars[i].vr, hi = 1;
        if (!ho && md->vars[i].causality == MST_OUTPUT && md->vars[i].type == MST_REAL) out = md->vars[i].vr, ho = 1;
    }
    double seed = NAN, dv = 0.0;
    CHECK(hi && ho && mst_fmu_dirder(f, &out, 1, &in, 1, &seed, &dv) == 3, "a NaN seed is fmi2Error");
    mst_fmu_free(&f);
}

/* Trim's outputs read after fmi2Terminate reflect the inputs set before the last step */
static void test_after_terminate(const char *dir)
{
    double v[2] = {NAN, NAN};
    for (int k = 0; k < 2; ++k) {
        mst_fmu *f = start(dir, "Trim");
        if (!f) return;
        mst_fmu_enter_init(f);
        mst_fmu_exit_init(f);
        CHECK(mst_fmu_set_by_name(f, "nz", 2.0) == 0, "set nz = 2");
        if (k == 0) {
            CHECK(mst_fmu_do_step(f, 0.0, 1.0) < 2 && mst_fmu_terminate(f) < 3, "step and terminate");
        }
        mst_fmu_get_by_name(f, "residual_normal", &v[k]);
        mst_fmu_free(&f);
    }
    CHECK(isfinite(v[0]) && v[0] == v[1], "residual_normal after terminate = a fresh evaluation at nz = 2 (bit for bit: same inputs, same code)");
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s FMU_DIR\n", argv[0]);
        return 2;
    }
    test_trim_g(argv[1]);
    test_aero_fineness(argv[1]);
    static const char *const units[4] = {"Trim", "Mission", "Aerodynamics", "Structure"};
    for (int k = 0; k < 4; ++k) test_nan_seed(argv[1], units[k]);
    test_after_terminate(argv[1]);
    return test_summary();
}
