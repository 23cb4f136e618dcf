/* fmu_md_write.c: modelDescription.xml from the variable table, so the XML and the binary cannot disagree.
 *
 * Content (FMI 2.0 section 2.2, element order of fmi2ModelDescription.xsd): root attributes, CoSimulation
 * capabilities, UnitDefinitions (only units the variables use, with every display unit the table has for
 * them), LogCategories (shared then the unit's), DefaultExperiment, ModelVariables (start written exactly
 * where FMI 2.0 requires it: initial exact/approx and inputs), ModelStructure: Outputs with dependencies
 * from unit->depends over all inputs (no depends callback: attribute omitted = depends on all),
 * InitialUnknowns = outputs with initial approx/calculated and calculated parameters, in index order,
 * without dependencies (= all knowns).
 */
#include "fmu_md_write.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fmu_instance.h"
#include "fmu_units.h"

/* Shortest of %.15g/%.16g/%.17g that reads back to the same double. */
static const char *num(char buf[32], double v)
{
    for (int prec = 15; prec <= 17; ++prec) {
        snprintf(buf, 32, "%.*g", prec, v);
        if (strtod(buf, NULL) == v)
            break;
    }
    return buf;
}

static void put_escaped(FILE *out, const char *s)
{
    for (; s && *s; ++s) {
        switch (*s) {
        case '&': fputs("&amp;", out); break;
        case '<': fputs("&lt;", out); break;
        case '>': fputs("&gt;", out); break;
        case '"': fputs("&quot;", out); break;
        case '\n': fputs("&#10;", out); break;
        default: fputc(*s, out);
        }
    }
}

static void put_attr(FILE *out, const char *name, const char *value)
{
    fprintf(out, " %s=\"", name);
    put_escaped(out, value);
    fputc('"', out);
}

static void write_units(FILE *out, const fmu_vars *v)
{
    size_t nu = fmu_unit_count();
    int *used = calloc(nu, sizeof *used), any = 0;
    if (!used)
        return;
    for (size_t i = 0; i < v->n; ++i)
        if (v->v[i].unit >= 0)
            used[v->v[i].unit] = any = 1;
    if (any) {
        fputs("  <UnitDefinitions>\n", out);
        for (size_t u = 0; u < nu; ++u) {
            if (!used[u])
                continue;
            const fmu_unit_def *d = fmu_unit_at(u);
            fprintf(out, "    <Unit name=\"");
            put_escaped(out, d->name);
            fputs("\">\n      <BaseUnit", out);
            const signed char e[8] = {d->kg, d->m, d->s, d->a, d->k, d->mol, d->cd, d->rad};
            static const char *en[8] = {"kg", "m", "s", "A", "K", "mol", "cd", "rad"};
            for (int k = 0; k < 8; ++k)
                if (e[k])
                    fprintf(out, " %s=\"%d\"", en[k], e[k]);
            fputs("/>\n", out);
            char b1[32], b2[32];
            for (size_t j = 0; j < fmu_display_unit_count(); ++j) {
                const fmu_display_unit *du = fmu_display_unit_at(j);
                if (strcmp(du->unit, d->name) != 0)
                    continue;
                fputs("      <DisplayUnit", out);
                put_attr(out, "name", du->name);
                fprintf(out, " factor=\"%s\"", num(b1, du->factor));
                if (du->offset != 0.0)
                    fprintf(out, " offset=\"%s\"", num(b2, du->offset));
                fputs("/>\n", out);
            }
            fputs("    </Unit>\n", out);
        }
        fputs("  </UnitDefinitions>\n", out);
    }
    free(used);
}

static void write_variable(FILE *out, const fmu_var *x, size_t vr)
{
    char b[32];
    fputs("    <ScalarVariable", out);
    put_attr(out, "name", x->name);
    fprintf(out, " valueReference=\"%zu\"", vr);
    if (x->description)
        put_attr(out, "description", x->description);
    fprintf(out, " causality=\"%s\" variability=\"%s\"", fmu_causality_str(x->causality),
            fmu_variability_str(x->variability));
    if (x->initial_given)
        fprintf(out, " initial=\"%s\"", fmu_initial_str(x->initial));
    fputs(">\n      <", out);
    fputs(fmu_type_str(x->type), out);
    if (x->type == FMU_REAL) {
        if (x->unit >= 0)
            put_attr(out, "unit", fmu_unit_at((size_t)x->unit)->name);
        if (x->display_unit)
            put_attr(out, "displayUnit", x->display_unit);
    }
    if (x->type != FMU_BOOLEAN) {
        if (x->has_min)
            fprintf(out, " min=\"%s\"", x->type == FMU_REAL ? num(b, x->min) : (snprintf(b, 32, "%d", (int)x->min), b));
        if (x->has_max)
            fprintf(out, " max=\"%s\"", x->type == FMU_REAL ? num(b, x->max) : (snprintf(b, 32, "%d", (int)x->max), b));
    }
    if (x->has_start) {
        if (x->type == FMU_REAL)
            fprintf(out, " start=\"%s\"", num(b, x->start));
        else if (x->type == FMU_INTEGER)
            fprintf(out, " start=\"%d\"", (int)x->start);
        else
            fprintf(out, " start=\"%s\"", x->start != 0.0 ? "true" : "false");
    }
    fputs("/>\n    </ScalarVariable>\n", out);
}

int fmu_md_write(const fmu_unit *unit, FILE *out, char *err, size_t err_len)
{
    fmu_vars *v = fmu_vars_build(unit, err, err_len);
    if (!v)
        return -1;
    char guid[39], b1[32], b2[32], b3[32];
    fmu_vars_guid(unit, v, guid);

    fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription fmiVersion=\"2.0\"", out);
    put_attr(out, "modelName", unit->model_name ? unit->model_name : unit->model_identifier);
    put_attr(out, "guid", guid);
    if (unit->description)
        put_attr(out, "description", unit->description);
    fprintf(out, " generationTool=\"aerocosim\" variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">\n");

    fputs("  <CoSimulation", out);
    put_attr(out, "modelIdentifier", unit->model_identifier);
    fprintf(out,
            " canHandleVariableCommunicationStepSize=\"%s\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\""
            " providesDirectionalDerivative=\"true\" canNotUseMemoryManagementFunctions=\"true\""
            " canBeInstantiatedOnlyOncePerProcess=\"false\" canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\"/>\n",
            unit->can_handle_variable_step ? "true" : "false");

    write_units(out, v);

    fputs("  <LogCategories>\n", out);
    for (int i = 0; i < FMU_N_SHARED_CATS; ++i) {
        fputs("    <Category", out);
        put_attr(out, "name", fmu_shared_categories[i]);
        put_attr(out, "description", fmu_shared_category_descriptions[i]);
        fputs("/>\n", out);
    }
    for (const char *const *c = unit->log_categories; c && *c; ++c) {
        fputs("    <Category", out);
        put_attr(out, "name", *c);
        fputs("/>\n", out);
    }
    fputs("  </LogCategories>\n", out);

    fprintf(out, "  <DefaultExperiment startTime=\"%s\" stopTime=\"%s\" stepSize=\"%s\"/>\n",
            num(b1, unit->default_start), num(b2, unit->default_stop), num(b3, unit->default_step));

    fputs("  <ModelVariables>\n", out);
    for (size_t i = 0; i < v->n; ++i) {
        fprintf(out, "    <!-- %zu -->\n", i + 1); /* 1-based index used by ModelStructure */
        write_variable(out, &v->v[i], i);
    }
    fputs("  </ModelVariables>\n", out);

    fputs("  <ModelStructure>\n", out);
    int any = 0;
    for (size_t i = 0; i < v->n; ++i) {
        if (v->v[i].causality != FMU_OUTPUT)
            continue;
        if (!any++)
            fputs("    <Outputs>\n", out);
        fprintf(out, "      <Unknown index=\"%zu\"", i + 1);
        if (unit->depends) {
            fputs(" dependencies=\"", out);
            int first = 1;
            for (size_t j = 0; j < v->n; ++j)
                if (v->v[j].causality == FMU_INPUT && unit->depends(v, i, j)) {
                    fprintf(out, first ? "%zu" : " %zu", j + 1);
                    first = 0;
                }
            fputc('"', out);
        }
        fputs("/>\n", out);
    }
    if (any)
        fputs("    </Outputs>\n", out);
    any = 0;
    for (size_t i = 0; i < v->n; ++i) {
        const fmu_var *x = &v->v[i];
        int iu = (x->causality == FMU_OUTPUT && (x->initial == FMU_APPROX || x->initial == FMU_CALCULATED)) ||
                 x->causality == FMU_CALCULATED_PARAMETER;
        if (!iu)
            continue;
        if (!any++)
            fputs("    <InitialUnknowns>\n", out);
        fprintf(out, "      <Unknown index=\"%zu\"/>\n", i + 1);
    }
    if (any)
        fputs("    </InitialUnknowns>\n", out);
    fputs("  </ModelStructure>\n</fmiModelDescription>\n", out);
    fmu_vars_free(&v);
    if (ferror(out)) {
        snprintf(err, err_len, "%s: write error", unit->model_identifier);
        return -1;
    }
    return 0;
}
