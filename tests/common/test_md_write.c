/* test_md_write.c: the variable table checks, unit table, GUID and modelDescription.xml writer, called
 * directly (no FMU): wrong tables fail loudly naming the culprit, the XML carries what FMI 2.0 requires,
 * generation is deterministic. argv[1]: where to write the XML of the rich test unit (validated against
 * the FMI 2.0 XSD by the next test, common.md_rich.xsd).
 *
 * Display-unit factors are compared with textbook conversions given to 9+ digits (tolerance 1e-9 for
 * those, 1e-13 where the reference is exact: ft = 0.3048 m, nmi = 1852 m, lb = 0.45359237 kg,
 * lbf = 4.4482216152605 N).
 */
#include <ctype.h>
#include <stddef.h>
#include <stdlib.h>

#include "fmu_md_write.h"
#include "fmu_units.h"
#include "fmu_vars_impl.h"
#include "test_util.h"

typedef struct rich_state {
    double p, q, a, b, o1, o2, o3, cp, loc;
    int n, flag, count, pad;
} rich_state;

/* which variant of the table to declare (0 = the valid rich unit) */
static int variant;

static int rich_describe(fmu_vars *v)
{
    size_t p = fmu_add_real(v, "p", offsetof(rich_state, p), FMU_PARAMETER, FMU_FIXED, FMU_EXACT, 0.1, "m/s",
                            "speed <&\"> escaped");
    fmu_set_display_unit(v, p, "kt");
    fmu_set_range(v, p, 0.0, 400.0);
    fmu_add_real(v, "q", offsetof(rich_state, q), FMU_PARAMETER, FMU_TUNABLE, FMU_INITIAL_DEFAULT,
                 variant == 7 ? 1.0 / 3.0 : 2.5, variant == 1 ? "furlong" : "rad", NULL);
    if (variant == 2)
        fmu_set_display_unit(v, 1, "parsec");
    if (variant == 3)
        fmu_set_display_unit(v, 1, "kt"); /* kt displays m/s, not rad */
    fmu_add_real(v, "a", offsetof(rich_state, a), FMU_INPUT, FMU_CONTINUOUS, variant == 4 ? FMU_EXACT : FMU_INITIAL_DEFAULT,
                 -1.25, "N", NULL);
    fmu_add_real(v, "b", offsetof(rich_state, b), FMU_INPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, 0.0, "N.m", NULL);
    fmu_add_real(v, "o1", offsetof(rich_state, o1), FMU_OUTPUT, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, 99.0, "kg/(N.s)",
                 NULL);
    fmu_set_display_unit(v, 4, "lb/(lbf.h)");
    fmu_add_real(v, "o2", offsetof(rich_state, o2), FMU_OUTPUT, FMU_CONTINUOUS, FMU_APPROX, 7.0, "m", NULL);
    fmu_add_real(v, "o3", offsetof(rich_state, o3), FMU_OUTPUT, FMU_DISCRETE, FMU_EXACT, 3.0, NULL, NULL);
    fmu_add_real(v, variant == 5 ? "p" : "cp", offsetof(rich_state, cp), FMU_CALCULATED_PARAMETER, FMU_FIXED,
                 FMU_INITIAL_DEFAULT, 5.0, "kg", NULL);
    fmu_add_real(v, "loc", variant == 6 ? sizeof(rich_state) : offsetof(rich_state, loc),
                 variant == 8 ? FMU_PARAMETER : FMU_LOCAL, FMU_CONTINUOUS, FMU_INITIAL_DEFAULT, 0.0, NULL, NULL);
    size_t n = fmu_add_integer(v, "n", offsetof(rich_state, n), FMU_OUTPUT,
                               variant == 9 ? FMU_CONTINUOUS : FMU_DISCRETE, FMU_INITIAL_DEFAULT, 0, NULL);
    (void)n;
    fmu_add_boolean(v, "flag", offsetof(rich_state, flag), FMU_PARAMETER, FMU_FIXED, FMU_EXACT, 1, NULL);
    fmu_add_integer(v, "count", offsetof(rich_state, count), FMU_PARAMETER, FMU_TUNABLE, FMU_EXACT, 4, NULL);
    fmu_set_range(v, 11, 0, variant == 10 ? 3 : 10);
    return 0;
}

/* o1 depends on b only; o2 on a and b; o3 and n on nothing */
static int rich_depends(const fmu_vars *vars, size_t out, size_t in)
{
    (void)vars;
    return (out == 4 && in == 3) || out == 5;
}

static const char *const rich_cats[] = {"logRich", NULL};

static const fmu_unit rich = {
    .model_identifier = "Rich",
    .model_name = "Rich test unit",
    .description = "every attribute kind",
    .state_size = sizeof(rich_state),
    .can_handle_variable_step = 0,
    .default_start = 0.0,
    .default_stop = 2.0,
    .default_step = 0.1,
    .log_categories = rich_cats,
    .describe = rich_describe,
    .depends = rich_depends,
};

static char *generate(const fmu_unit *u, int var, char *err, size_t err_len)
{
    variant = var;
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    int rc = fmu_md_write(u, f, err, err_len);
    fclose(f);
    if (rc != 0) {
        free(buf);
        return NULL;
    }
    return buf;
}

/* The ScalarVariable element of `name` (up to its closing tag), copied into out. */
static const char *var_xml(const char *xml, const char *name, char *out, size_t n)
{
    char key[64];
    snprintf(key, sizeof key, "<ScalarVariable name=\"%s\"", name);
    const char *p = strstr(xml, key), *q = p ? strstr(p, "</ScalarVariable>") : NULL;
    if (!p || !q || (size_t)(q - p) >= n)
        return "";
    memcpy(out, p, (size_t)(q - p));
    out[q - p] = '\0';
    return out;
}

static void bad_tables(void)
{
    static const struct {
        int variant;
        const char *needle;
    } cases[] = {
        {1, "unknown unit 'furlong'"},
        {2, "unknown display unit 'parsec'"},
        {3, "display unit 'kt' displays 'm/s', not the variable's unit 'rad'"},
        {4, "variable 'a': causality=input variability=continuous initial=exact"},
        {5, "variable 'p': name declared twice"},
        {6, "variable 'loc': offset"},
        {7, NULL}, /* valid: only a different start */
        {8, "variable 'loc': causality=parameter variability=continuous"},
        {9, "only Real variables may be continuous"},
        {10, "variable 'count': start 4 outside [0, 3]"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        char err[640] = "";
        char *xml = generate(&rich, cases[i].variant, err, sizeof err);
        if (cases[i].needle) {
            CHECK(xml == NULL, cases[i].needle);
            if (!strstr(err, cases[i].needle) || !strstr(err, "Rich"))
                printf("  message was: %s\n", err);
            CHECK(strstr(err, cases[i].needle) != NULL && strstr(err, "Rich") != NULL, "message names the culprit");
        } else {
            CHECK(xml != NULL, "variant with another start is valid");
        }
        free(xml);
    }
}

static int is_guid(const char *g)
{
    if (strlen(g) != 38 || g[0] != '{' || g[37] != '}')
        return 0;
    for (int i = 1; i < 37; ++i) {
        int dash = i == 9 || i == 14 || i == 19 || i == 24;
        if (dash ? g[i] != '-' : !isxdigit((unsigned char)g[i]))
            return 0;
    }
    return 1;
}

static void guid_checks(void)
{
    char err[640], g0[39], g7[39];
    variant = 0;
    fmu_vars *v = fmu_vars_build(&rich, err, sizeof err);
    variant = 7;
    fmu_vars *w = fmu_vars_build(&rich, err, sizeof err);
    CHECK(v && w, "tables build");
    if (!v || !w)
        return;
    fmu_vars_guid(&rich, v, g0);
    fmu_vars_guid(&rich, w, g7);
    CHECK(is_guid(g0) && is_guid(g7), "GUID format {8-4-4-4-12 hex}");
    CHECK(strcmp(g0, g7) != 0, "a changed start value changes the GUID");
    char g0b[39];
    fmu_vars_guid(&rich, v, g0b);
    CHECK(strcmp(g0, g0b) == 0, "GUID deterministic");
    CHECK(v->v[1].initial == FMU_EXACT && v->v[4].initial == FMU_CALCULATED && v->v[7].initial == FMU_CALCULATED &&
              v->v[8].initial == FMU_CALCULATED,
          "effective initial: tunable parameter exact; output, calculated parameter, local calculated (FMI table)");
    CHECK(v->v[2].has_start && !v->v[4].has_start && v->v[5].has_start && !v->v[7].has_start,
          "start kept for inputs/approx, dropped for calculated");
    fmu_vars_free(&v);
    fmu_vars_free(&w);
    CHECK(v == NULL, "free sets the pointer to NULL");
}

static void xml_checks(const char *out_path)
{
    char err[640], buf[2048];
    char *x1 = generate(&rich, 0, err, sizeof err), *x2 = generate(&rich, 0, err, sizeof err);
    CHECK(x1 && x2, "rich unit generates");
    if (!x1 || !x2)
        return;
    CHECK(strcmp(x1, x2) == 0, "two generations are byte-identical");
    CHECK(strstr(x1, "description=\"speed &lt;&amp;&quot;&gt; escaped\"") != NULL, "XML escaping of descriptions");
    CHECK(strstr(x1, "canHandleVariableCommunicationStepSize=\"false\"") != NULL, "fixed-step capability");
    CHECK(strstr(x1, "<DefaultExperiment startTime=\"0\" stopTime=\"2\" stepSize=\"0.1\"/>") != NULL,
          "default experiment, shortest round-trip numbers");
    CHECK(strstr(var_xml(x1, "p", buf, sizeof buf), "unit=\"m/s\" displayUnit=\"kt\" min=\"0\" max=\"400\" start=\"0.1\"") !=
              NULL,
          "parameter: unit, display unit, range, start");
    CHECK(strstr(var_xml(x1, "q", buf, sizeof buf), "initial=") == NULL, "default initial not written");
    CHECK(strstr(var_xml(x1, "a", buf, sizeof buf), "start=\"-1.25\"") != NULL, "input start written");
    CHECK(strstr(var_xml(x1, "o1", buf, sizeof buf), "start=") == NULL, "calculated output: no start");
    CHECK(strstr(var_xml(x1, "o2", buf, sizeof buf), "initial=\"approx\"") != NULL &&
              strstr(buf, "start=\"7\"") != NULL,
          "approx output: initial and start");
    CHECK(strstr(var_xml(x1, "cp", buf, sizeof buf), "start=") == NULL, "calculated parameter: no start");
    CHECK(strstr(var_xml(x1, "flag", buf, sizeof buf), "<Boolean start=\"true\"/>") != NULL, "Boolean start");
    CHECK(strstr(var_xml(x1, "count", buf, sizeof buf), "<Integer min=\"0\" max=\"10\" start=\"4\"/>") != NULL,
          "Integer range and start");
    /* ModelStructure: 1-based indices; a=3, b=4, o1=5, o2=6, o3=7, cp=8, n=10 */
    CHECK(strstr(x1, "<Unknown index=\"5\" dependencies=\"4\"/>") != NULL, "o1 depends on b only");
    CHECK(strstr(x1, "<Unknown index=\"6\" dependencies=\"3 4\"/>") != NULL, "o2 depends on a and b");
    CHECK(strstr(x1, "<Unknown index=\"7\" dependencies=\"\"/>") != NULL, "o3 depends on no input");
    const char *iu = strstr(x1, "<InitialUnknowns>");
    CHECK(iu && strstr(iu, "<Unknown index=\"5\"/>\n      <Unknown index=\"6\"/>\n      <Unknown index=\"8\"/>\n"
                           "      <Unknown index=\"10\"/>\n    </InitialUnknowns>") != NULL,
          "InitialUnknowns: calculated/approx outputs and calculated parameters in index order, not o3 (exact)");
    /* units: only those used, with display units */
    CHECK(strstr(x1, "<Unit name=\"m/s\">\n      <BaseUnit m=\"1\" s=\"-1\"/>") != NULL, "BaseUnit exponents of m/s");
    CHECK(strstr(x1, "<Unit name=\"kg/(N.s)\">\n      <BaseUnit m=\"-1\" s=\"1\"/>") != NULL,
          "TSFC unit kg/(N.s) = s/m");
    CHECK(strstr(x1, "<Unit name=\"Pa\">") == NULL, "unused units omitted");
    CHECK(strstr(x1, "<Category name=\"logRich\"/>") != NULL && strstr(x1, "<Category name=\"logCalls\"") != NULL,
          "log categories: shared and the unit's");
    FILE *f = fopen(out_path, "w");
    CHECK(f != NULL, "write the XML for the XSD test");
    if (f) {
        fputs(x1, f);
        fclose(f);
    }
    free(x1);
    free(x2);
}

static void unit_table(void)
{
    CHECK(fmu_unit_find("furlong") < 0 && fmu_unit_find(NULL) < 0, "unknown units not found");
    static const char *need[] = {"1", "m", "s", "kg", "N", "N.m", "Pa", "Pa.s", "rad", "rad/s", "m/s", "m/s2",
                                 "kg/s", "kg/m3", "K", "1/s", "1/m", "m2", "m3", "m4", "N/m", "kg/(N.s)", "J", "1/N"};
    int all = 1;
    for (size_t i = 0; i < sizeof need / sizeof need[0]; ++i)
        if (fmu_unit_find(need[i]) < 0) {
            printf("missing unit %s\n", need[i]);
            all = 0;
        }
    CHECK(all, "every unit the brief lists is in the table");
    const fmu_unit_def *n = fmu_unit_at((size_t)fmu_unit_find("N"));
    CHECK(n->kg == 1 && n->m == 1 && n->s == -2, "N = kg m s-2");
    const fmu_unit_def *pas = fmu_unit_at((size_t)fmu_unit_find("Pa.s"));
    CHECK(pas->kg == 1 && pas->m == -1 && pas->s == -1, "Pa.s = kg m-1 s-1");
    /* display = factor * SI value: factor * (SI value of one display unit) must be 1 */
    CHECK_REL(fmu_display_unit_find("kt")->factor * 0.514444444, 1.0, 1e-9, 1e-300, "kt (0.514444444 m/s)");
    CHECK_REL(fmu_display_unit_find("ft")->factor * 0.3048, 1.0, 1e-15, 1e-300, "ft (0.3048 m exact)");
    CHECK_REL(fmu_display_unit_find("FL")->factor * 30.48, 1.0, 1e-15, 1e-300, "FL (100 ft)");
    CHECK_REL(fmu_display_unit_find("ft/min")->factor * 0.00508, 1.0, 1e-15, 1e-300, "ft/min (0.00508 m/s)");
    CHECK_REL(fmu_display_unit_find("nmi")->factor * 1852.0, 1.0, 1e-15, 1e-300, "nmi (1852 m)");
    CHECK_REL(fmu_display_unit_find("km")->factor * 1000.0, 1.0, 1e-15, 1e-300, "km");
    CHECK_REL(fmu_display_unit_find("deg")->factor, 57.2957795131, 1e-11, 1e-300, "deg per rad");
    CHECK_REL(fmu_display_unit_find("t")->factor * 1000.0, 1.0, 1e-15, 1e-300, "t");
    CHECK_REL(fmu_display_unit_find("kN")->factor * 1000.0, 1.0, 1e-15, 1e-300, "kN");
    CHECK_REL(fmu_display_unit_find("min")->factor * 60.0, 1.0, 1e-15, 1e-300, "min");
    CHECK_REL(fmu_display_unit_find("h")->factor * 3600.0, 1.0, 1e-15, 1e-300, "h");
    /* TSFC: 1 lb/(lbf h) = 0.45359237 kg / (4.4482216152605 N * 3600 s), via the pound-force in newtons */
    CHECK_REL(fmu_display_unit_find("lb/(lbf.h)")->factor * 0.45359237 / (4.4482216152605 * 3600.0), 1.0, 1e-13,
              1e-300, "lb/(lbf.h)");
    CHECK_REL(fmu_display_unit_find("degC")->offset, -273.15, 1e-15, 1e-300, "degC offset");
    int consistent = 1;
    for (size_t i = 0; i < fmu_display_unit_count(); ++i)
        if (fmu_unit_find(fmu_display_unit_at(i)->unit) < 0)
            consistent = 0;
    CHECK(consistent, "every display unit displays a unit of the table");
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        printf("usage: %s out.xml\n", argv[0]);
        return 2;
    }
    unit_table();
    bad_tables();
    guid_checks();
    xml_checks(argv[1]);
    return test_summary();
}
