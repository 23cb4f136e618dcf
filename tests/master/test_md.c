/* test_md.c: mst_md_parse on small hand-written descriptions: FMI 2.0 defaults, every attribute, line numbers, errors.
 *
 * Expected values are the literals written in the XML files (tests/master/data) and the defaults of the
 * FMI 2.0 standard (section 2.2.7), so the comparisons are exact: a parsed decimal literal is the same
 * double as the C literal (both round-to-nearest from the same text).
 */
#include <stdio.h>
#include <string.h>

#include "mst_md.h"
#include "test_util.h"

static const mst_var *var(const mst_md *md, const char *name)
{
    long i = mst_md_find(md, name);
    return i < 0 ? NULL : &md->vars[i];
}

static void test_defaults(const char *dir)
{
    char path[1024], err[512];
    snprintf(path, sizeof path, "%s/defaults.xml", dir);
    mst_md *md = mst_md_parse(path, err, sizeof err);
    CHECK(md != NULL, "defaults.xml parses");
    if (!md) {
        printf("  %s\n", err);
        return;
    }
    CHECK(md->n_vars == 10, "10 variables");
    CHECK(strcmp(md->naming_convention, "flat") == 0, "variableNamingConvention defaults to flat");
    CHECK(md->has_cs && strcmp(md->model_identifier, "Defaults") == 0, "CoSimulation modelIdentifier");
    CHECK(!md->can_handle_variable_step && !md->can_get_set_state && !md->provides_dirder,
          "CoSimulation capability flags default to false");
    CHECK(!md->has_default_experiment, "no DefaultExperiment");
    /* (name, causality, variability, effective initial): the standard's defaults table. */
    struct {
        const char *name;
        mst_causality c;
        mst_variability v;
        mst_initial i;
        int given;
    } want[] = {
        {"plain", MST_LOCAL, MST_CONTINUOUS, MST_CALCULATED, 0},
        {"par", MST_PARAMETER, MST_TUNABLE, MST_EXACT, 0},
        {"cpar", MST_CALCULATED_PARAMETER, MST_FIXED, MST_CALCULATED, 0},
        {"in", MST_INPUT, MST_CONTINUOUS, MST_INITIAL_NONE, 0},
        {"out", MST_OUTPUT, MST_CONTINUOUS, MST_CALCULATED, 0},
        {"cout", MST_OUTPUT, MST_CONSTANT, MST_EXACT, 0},
        {"clocal", MST_LOCAL, MST_CONSTANT, MST_EXACT, 0},
        {"flocal", MST_LOCAL, MST_FIXED, MST_CALCULATED, 0},
        {"time", MST_INDEPENDENT, MST_CONTINUOUS, MST_INITIAL_NONE, 0},
        {"given", MST_OUTPUT, MST_CONTINUOUS, MST_EXACT, 1},
    };
    for (size_t k = 0; k < sizeof want / sizeof want[0]; ++k) {
        const mst_var *v = var(md, want[k].name);
        CHECK(v != NULL, want[k].name);
        if (!v)
            continue;
        CHECK(v->causality == want[k].c, want[k].name);
        CHECK(v->variability == want[k].v, want[k].name);
        CHECK(v->initial == want[k].i, want[k].name);
        CHECK(v->initial_given == want[k].given, want[k].name);
        CHECK(v->vr == k, "valueReference as written");
        CHECK(v->line == 4 + 3 * (int)(k + 1), "line number of the ScalarVariable element");
        CHECK(v->type == MST_REAL && v->description == NULL && v->unit == NULL, "Real without unit or description");
    }
    CHECK(var(md, "par")->has_start && var(md, "par")->start == 2.0, "par start");
    CHECK(!var(md, "out")->has_start, "out has no start");
    CHECK(mst_md_find(md, "nonexistent") == -1, "unknown name gives -1");
    CHECK(md->n_outputs == 0 && md->n_initial_unknowns == 0, "empty ModelStructure");
    mst_md_free(&md);
    CHECK(md == NULL, "mst_md_free sets the pointer to NULL");
}

static void test_full(const char *dir)
{
    char path[1024], err[512];
    snprintf(path, sizeof path, "%s/full.xml", dir);
    mst_md *md = mst_md_parse(path, err, sizeof err);
    CHECK(md != NULL, "full.xml parses");
    if (!md) {
        printf("  %s\n", err);
        return;
    }
    CHECK(strcmp(md->fmi_version, "2.0") == 0, "fmiVersion");
    CHECK(strcmp(md->model_name, "Full model") == 0, "modelName");
    CHECK(strcmp(md->guid, "{1234}") == 0, "guid");
    CHECK(strcmp(md->description, "all attributes") == 0, "description");
    CHECK(strcmp(md->generation_tool, "by hand") == 0, "generationTool");
    CHECK(strcmp(md->naming_convention, "structured") == 0, "variableNamingConvention");
    CHECK(strcmp(md->model_identifier, "FullId") == 0, "modelIdentifier");
    CHECK(md->can_handle_variable_step == 1 && md->can_get_set_state == 1 && md->can_serialize_state == 0 &&
              md->provides_dirder == 1 && md->can_not_use_memory_management == 1,
          "CoSimulation flags as written");
    CHECK(md->has_default_experiment && md->has_default_start && md->has_default_stop && md->has_default_step &&
              md->has_default_tolerance,
          "DefaultExperiment attributes present");
    CHECK(md->default_start == 0.5 && md->default_stop == 10.0 && md->default_step == 0.25 &&
              md->default_tolerance == 1e-6,
          "DefaultExperiment values");
    CHECK(md->n_log_categories == 2 && strcmp(md->log_categories[1], "logStatusError") == 0, "LogCategories");
    CHECK(md->n_units == 2 && strcmp(md->units[0].name, "m") == 0 && md->units[0].n_display == 2, "units");
    if (md->n_units == 2 && md->units[0].n_display == 2) {
        CHECK(strcmp(md->units[0].display[0].name, "ft") == 0, "display unit name");
        CHECK(md->units[0].display[0].factor == 3.280839895013123 && md->units[0].display[0].offset == 0.0,
              "display unit factor as written, offset default 0");
        CHECK(md->units[1].display[0].factor == 1.0 && md->units[1].display[0].offset == -273.15,
              "display unit factor default 1, offset as written");
    }
    const mst_var *h = var(md, "h");
    CHECK(h && strcmp(h->description, "altitude") == 0 && h->vr == 7, "h description and vr");
    CHECK(h && strcmp(h->declared_type, "Length") == 0, "declaredType");
    CHECK(h && h->unit && strcmp(h->unit, "m") == 0 && strcmp(h->display_unit, "ft") == 0,
          "unit and displayUnit inherited from the declared type");
    CHECK(h && h->has_start && h->start == 1000.5 && h->has_min && h->min == -100.0 && h->has_max && h->max == 15000.0,
          "start, min, max");
    const mst_var *n = var(md, "n");
    CHECK(n && n->type == MST_INTEGER && n->start == -4.0 && n->variability == MST_DISCRETE, "Integer start");
    const mst_var *on = var(md, "on");
    CHECK(on && on->type == MST_BOOLEAN && on->has_start && on->start == 1.0, "Boolean start true -> 1");
    const mst_var *label = var(md, "label");
    CHECK(label && label->type == MST_STRING && label->start_string && strcmp(label->start_string, "hello") == 0,
          "String start");
    const mst_var *mode = var(md, "mode");
    CHECK(mode && mode->type == MST_ENUMERATION && mode->start == 2.0, "Enumeration start");
    const mst_var *t = var(md, "load[2].T");
    CHECK(t && t->initial == MST_APPROX && t->initial_given && strcmp(t->unit, "K") == 0 &&
              strcmp(t->display_unit, "degC") == 0,
          "structured name, initial, own unit");
    CHECK(md->n_outputs == 1 && md->outputs[0].index == 6 && md->outputs[0].has_deps && md->outputs[0].n_deps == 2 &&
              md->outputs[0].deps[0] == 2 && md->outputs[0].deps[1] == 3,
          "Outputs with dependencies");
    CHECK(md->n_derivatives == 1 && !md->derivatives[0].has_deps, "Derivatives without dependencies attribute");
    CHECK(md->n_initial_unknowns == 1 && md->initial_unknowns[0].has_deps && md->initial_unknowns[0].n_deps == 0,
          "InitialUnknowns with dependencies=\"\" (depends on nothing)");
    CHECK(strcmp(mst_causality_name(MST_CALCULATED_PARAMETER), "calculatedParameter") == 0 &&
              strcmp(mst_variability_name(MST_TUNABLE), "tunable") == 0 &&
              strcmp(mst_initial_name(MST_APPROX), "approx") == 0 && strcmp(mst_type_name(MST_ENUMERATION), "Enumeration") == 0,
          "enum names are the XML spellings");
    mst_md_free(&md);
}

static void test_errors(const char *dir)
{
    char path[1024], err[512];
    snprintf(path, sizeof path, "%s/malformed.xml", dir);
    mst_md *md = mst_md_parse(path, err, sizeof err);
    CHECK(md == NULL, "malformed.xml is rejected");
    /* The element opened at line 4 is closed by the wrong tag at line 5: libxml2 reports line 5. */
    CHECK(strstr(err, "malformed.xml:5:") != NULL, "message names the file and the line");
    CHECK(strstr(err, "not well-formed") != NULL, "message says what is wrong");
    printf("  (message: %s)\n", err);
    snprintf(path, sizeof path, "%s/wrong_root.xml", dir);
    md = mst_md_parse(path, err, sizeof err);
    CHECK(md == NULL && strstr(err, "notAModelDescription") && strstr(err, "wrong_root.xml:2:"), "wrong root");
    snprintf(path, sizeof path, "%s/bad_vr.xml", dir);
    md = mst_md_parse(path, err, sizeof err);
    CHECK(md == NULL && strstr(err, "valueReference=\"zero\"") && strstr(err, "bad_vr.xml:4:"), "bad valueReference");
    snprintf(path, sizeof path, "%s/does_not_exist.xml", dir);
    md = mst_md_parse(path, err, sizeof err);
    CHECK(md == NULL && strstr(err, "does_not_exist.xml"), "missing file");
    mst_md_free(&md); /* safe on NULL */
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        printf("usage: test_md DATA_DIR\n");
        return 2;
    }
    test_defaults(argv[1]);
    test_full(argv[1]);
    test_errors(argv[1]);
    return test_summary();
}
