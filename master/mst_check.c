/* mst_check.c: FMI 2.0 model-description rules beyond the XSD, and the binary checks of `aerocosim check`.
 *
 * The tables below are the standard's (FMI 2.0, section 2.2.7, "combinations of variability/causality"
 * and the table of allowed `initial` values; section 2.2.8 for ModelStructure; section 2.2.9 for the
 * structured naming convention). Every rule reports the variable by name and its line in the XML.
 */
#include "mst_check.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2_functions.h"
#include "mst_md_impl.h"

typedef struct chk {
    mst_check_report report;
    void *user;
    size_t n;
} chk;

static void problem(chk *c, const char *where, const char *fmt, ...)
{
    char rule[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(rule, sizeof rule, fmt, ap);
    va_end(ap);
    ++c->n;
    if (c->report)
        c->report(c->user, where, rule);
}

/* Allowed causality x variability combinations: rows causality (mst_causality order), columns variability
 * (constant, fixed, tunable, discrete, continuous). */
static const int combo_ok[6][5] = {
    /* parameter           */ {0, 1, 1, 0, 0},
    /* calculatedParameter */ {0, 1, 1, 0, 0},
    /* input               */ {0, 0, 0, 1, 1},
    /* output              */ {1, 0, 0, 1, 1},
    /* local               */ {1, 1, 1, 1, 1},
    /* independent         */ {0, 0, 0, 0, 1},
};

/* Bit mask of the `initial` values allowed for a (legal) combination; 0: initial may not be given. */
static unsigned initial_allowed(mst_causality c, mst_variability v)
{
    const unsigned E = 1u << MST_EXACT, A = 1u << MST_APPROX, C = 1u << MST_CALCULATED;
    switch (c) {
    case MST_PARAMETER:
        return E;
    case MST_CALCULATED_PARAMETER:
        return A | C;
    case MST_INPUT:
    case MST_INDEPENDENT:
        return 0;
    case MST_OUTPUT:
    case MST_LOCAL:
        return v == MST_CONSTANT ? E : E | A | C;
    }
    return 0;
}

/* ---- structured names (FMI 2.0 section 2.2.9) ----
 * name       = identifier | "der(" identifier ["," unsignedInteger] ")"
 * identifier = b-name [arrayIndices] {"." b-name [arrayIndices]}
 * b-name     = nondigit {digit | nondigit} | q-name
 * q-name     = "'" (q-char | escape) {q-char | escape} "'"
 * arrayIndices = "[" unsignedInteger {"," unsignedInteger} "]"                                      */
static int is_nondigit(char ch)
{
    return ch == '_' || (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z');
}
static int is_digit(char ch)
{
    return ch >= '0' && ch <= '9';
}

static const char *parse_uint(const char *s)
{
    if (!is_digit(*s))
        return NULL;
    while (is_digit(*s))
        ++s;
    return s;
}

static const char *parse_bname(const char *s)
{
    if (is_nondigit(*s)) {
        while (is_nondigit(*s) || is_digit(*s))
            ++s;
        return s;
    }
    if (*s != '\'')
        return NULL;
    ++s;
    int n = 0;
    while (*s && *s != '\'') {
        if (*s == '\\') {
            if (!s[1] || !strchr("'\"?\\abfnrtv", s[1]))
                return NULL;
            s += 2;
        } else
            ++s;
        ++n;
    }
    if (*s != '\'' || n == 0)
        return NULL;
    return s + 1;
}

static const char *parse_identifier(const char *s)
{
    for (;;) {
        s = parse_bname(s);
        if (!s)
            return NULL;
        if (*s == '[') {
            do {
                s = parse_uint(s + 1);
                if (!s)
                    return NULL;
            } while (*s == ',');
            if (*s != ']')
                return NULL;
            ++s;
        }
        if (*s != '.')
            return s;
        ++s;
    }
}

int mst_check_structured_name(const char *name)
{
    if (!name)
        return 0;
    const char *s = name;
    if (strncmp(s, "der(", 4) == 0) {
        s = parse_identifier(s + 4);
        if (!s)
            return 0;
        if (*s == ',') {
            s = parse_uint(s + 1);
            if (!s)
                return 0;
        }
        return s[0] == ')' && s[1] == '\0';
    }
    s = parse_identifier(s);
    return s && *s == '\0';
}

/* ---- helpers ---- */
/* Lookups go through the parser's sorted indexes (mst_md_impl.h): the checker is O(n log n) in the
 * variable count (100k variables took 59 s with pairwise comparisons). */
static const mst_unit_def *find_unit(const mst_md *md, const char *name)
{
    const mst_md_impl *mi = mst_md_impl_of(md);
    long i = mst_md_ix_find(mi->unit_ix, mi->n_unit_ix, name);
    return i >= 0 ? &md->units[i] : NULL;
}

static void check_var(chk *c, const mst_md *md, const mst_md_impl *mi, const mst_var *v)
{
    const char *n = v->name;
    int combo = combo_ok[v->causality][v->variability];
    if (!combo)
        problem(c, n, "causality=\"%s\" with variability=\"%s\" is not an allowed combination (line %d)",
                mst_causality_name(v->causality), mst_variability_name(v->variability), v->line);
    if (v->type != MST_REAL && v->variability == MST_CONTINUOUS)
        problem(c, n, "a variable of type %s may not be continuous (variability defaults to continuous when omitted) (line %d)",
                mst_type_name(v->type), v->line);
    if (v->causality == MST_INDEPENDENT && v->type != MST_REAL)
        problem(c, n, "the independent variable must be Real, not %s (line %d)", mst_type_name(v->type), v->line);
    if (combo && v->initial_given) {
        unsigned a = initial_allowed(v->causality, v->variability);
        if (!(a & (1u << v->initial))) {
            if (a == 0)
                problem(c, n, "causality=\"%s\" may not have an initial attribute (initial=\"%s\" given) (line %d)",
                        mst_causality_name(v->causality), mst_initial_name(v->initial), v->line);
            else
                problem(c, n, "initial=\"%s\" is not allowed for causality=\"%s\", variability=\"%s\" (line %d)",
                        mst_initial_name(v->initial), mst_causality_name(v->causality),
                        mst_variability_name(v->variability), v->line);
        }
    }
    /* Start values: required for initial exact/approx and for inputs; forbidden for initial calculated
     * and for the independent variable. */
    if (v->causality == MST_INDEPENDENT && v->has_start)
        problem(c, n, "the independent variable may not have a start value (line %d)", v->line);
    else if (!v->has_start && (v->causality == MST_INPUT || v->initial == MST_EXACT || v->initial == MST_APPROX))
        problem(c, n, "a start value is required (causality=\"%s\", initial=\"%s\") (line %d)",
                mst_causality_name(v->causality), mst_initial_name(v->initial), v->line);
    else if (v->has_start && v->initial == MST_CALCULATED)
        problem(c, n, "a start value is not allowed with initial=\"calculated\"%s (line %d)",
                v->initial_given ? "" : " (the default for this causality and variability)", v->line);
    /* Bounds. */
    if (v->has_min && v->has_max && v->min > v->max)
        problem(c, n, "min=%.17g > max=%.17g (line %d)", v->min, v->max, v->line);
    if (v->has_start && v->type != MST_STRING) {
        if (v->has_min && v->start < v->min)
            problem(c, n, "start=%.17g < min=%.17g (line %d)", v->start, v->min, v->line);
        if (v->has_max && v->start > v->max)
            problem(c, n, "start=%.17g > max=%.17g (line %d)", v->start, v->max, v->line);
    }
    /* Units. */
    if (v->unit) {
        const mst_unit_def *u = find_unit(md, v->unit);
        if (!u)
            problem(c, n, "unit \"%s\" is not defined in UnitDefinitions (line %d)", v->unit, v->line);
        else if (v->display_unit) {
            int found = 0;
            for (size_t j = 0; j < u->n_display; ++j)
                found |= u->display[j].name && strcmp(u->display[j].name, v->display_unit) == 0;
            if (!found)
                problem(c, n, "displayUnit \"%s\" is not defined under unit \"%s\" in UnitDefinitions (line %d)",
                        v->display_unit, v->unit, v->line);
        }
    } else if (v->display_unit)
        problem(c, n, "displayUnit \"%s\" given without a unit (line %d)", v->display_unit, v->line);
    /* Declared type. */
    if (v->declared_type) {
        const long ti = mst_md_ix_find(mi->type_ix, mi->n_type_ix, v->declared_type);
        const mst_md_type_def *d = ti >= 0 ? &mi->type_defs[ti] : NULL;
        if (!d)
            problem(c, n, "declaredType \"%s\" is not defined in TypeDefinitions (line %d)", v->declared_type, v->line);
        else if (d->type != (int)v->type)
            problem(c, n, "declaredType \"%s\" is a %s type, the variable is %s (line %d)", v->declared_type,
                    d->type >= 0 ? mst_type_name((mst_type)d->type) : "unknown", mst_type_name(v->type), v->line);
    }
    if (md->naming_convention && strcmp(md->naming_convention, "structured") == 0 && !mst_check_structured_name(n))
        problem(c, n, "not a well-formed structured name (variableNamingConvention=\"structured\") (line %d)", v->line);
}

static void check_names_and_vrs(chk *c, const mst_md *md)
{
    const mst_md_impl *mi = mst_md_impl_of(md);
    for (size_t i = 0; i < md->n_vars; ++i) {
        const mst_var *a = &md->vars[i];
        if (mi->var_first[i] != i)
            problem(c, a->name, "name is not unique (also at line %d) (line %d)", md->vars[mi->var_first[i]].line,
                    a->line);
        /* Aliases: the first variable with the same base type and value reference is the alias base. */
        if (mi->alias_base[i] != i) {
            const mst_var *b = &md->vars[mi->alias_base[i]];
            if (a->type != b->type)
                problem(c, a->name, "valueReference %u of %s is also used by %s \"%s\" (line %d)", a->vr,
                        mst_type_name(a->type), mst_type_name(b->type), b->name, a->line);
            else if (a->variability != b->variability)
                problem(c, a->name, "alias of \"%s\" (valueReference %u) with a different variability (%s vs %s) (line %d)",
                        b->name, a->vr, mst_variability_name(a->variability), mst_variability_name(b->variability),
                        a->line);
            else if (a->has_start && b->has_start && a->variability != MST_CONSTANT)
                problem(c, a->name, "alias of \"%s\" (valueReference %u): at most one variable of an alias set "
                        "may have a start value (line %d)", b->name, a->vr, a->line);
            else if (a->has_start && b->has_start && a->start != b->start)
                problem(c, a->name, "constant alias of \"%s\" (valueReference %u) with a different start value "
                        "(%.17g vs %.17g) (line %d)", b->name, a->vr, a->start, b->start, a->line);
            else if ((a->causality == MST_INPUT || a->causality == MST_PARAMETER) &&
                     (b->causality == MST_INPUT || b->causality == MST_PARAMETER))
                problem(c, a->name, "alias of \"%s\" (valueReference %u): two variables of one alias set may not both "
                        "be inputs or parameters (line %d)", b->name, a->vr, a->line);
            else if (a->type == MST_REAL && ((a->unit == NULL) != (b->unit == NULL) ||
                                             (a->unit && strcmp(a->unit, b->unit) != 0)))
                problem(c, a->name, "alias of \"%s\" (valueReference %u) with a different unit (%s vs %s) (line %d)",
                        b->name, a->vr, a->unit ? a->unit : "none", b->unit ? b->unit : "none", a->line);
        }
    }
}

static const char *var_name(const mst_md *md, size_t index1)
{
    return (index1 >= 1 && index1 <= md->n_vars) ? md->vars[index1 - 1].name : "?";
}

/* Index range and causality of the dependencies of one list of unknowns. kind 0: Outputs/Derivatives
 * (knowns are the inputs; in CS no states), kind 1: InitialUnknowns (inputs, independent, initial exact). */
static void check_deps(chk *c, const mst_md *md, const mst_unknown *u, const char *list, int kind)
{
    char where[512];
    for (size_t d = 0; d < u->n_deps; ++d) {
        size_t k = u->deps[d];
        snprintf(where, sizeof where, "%s", var_name(md, u->index));
        if (k < 1 || k > md->n_vars) {
            problem(c, where, "ModelStructure/%s: dependency index %zu is out of range 1..%zu (line %d)", list, k,
                    md->n_vars, u->line);
            continue;
        }
        const mst_var *dv = &md->vars[k - 1];
        int ok = kind == 0 ? dv->causality == MST_INPUT
                           : (dv->causality == MST_INPUT || dv->causality == MST_INDEPENDENT || dv->initial == MST_EXACT);
        if (!ok)
            problem(c, where, "ModelStructure/%s: depends on \"%s\" (index %zu, causality=\"%s\", initial=\"%s\"), "
                    "which is not %s (line %d)", list, dv->name, k, mst_causality_name(dv->causality),
                    mst_initial_name(dv->initial),
                    kind == 0 ? "an input" : "an input, the independent variable or a variable with initial=\"exact\"",
                    u->line);
    }
}

static int index_ok(chk *c, const mst_md *md, const mst_unknown *u, const char *list)
{
    if (u->index >= 1 && u->index <= md->n_vars)
        return 1;
    problem(c, list, "ModelStructure/%s: Unknown index %zu is out of range 1..%zu (line %d)", list, u->index,
            md->n_vars, u->line);
    return 0;
}

static void check_structure(chk *c, const mst_md *md)
{
    /* Outputs: exactly the causality="output" variables, in the order of ModelVariables. */
    size_t k = 0;
    for (size_t i = 0; i < md->n_outputs; ++i) {
        const mst_unknown *u = &md->outputs[i];
        if (!index_ok(c, md, u, "Outputs"))
            continue;
        const mst_var *v = &md->vars[u->index - 1];
        if (v->causality != MST_OUTPUT)
            problem(c, v->name, "listed in ModelStructure/Outputs but has causality=\"%s\" (line %d)",
                    mst_causality_name(v->causality), u->line);
        else if (u->index <= k)
            problem(c, v->name, "ModelStructure/Outputs is not in the order of ModelVariables (line %d)", u->line);
        if (u->index > k)
            k = u->index;
        check_deps(c, md, u, "Outputs", 0);
    }
    char *listed = calloc(md->n_vars + 1, 1);
    if (!listed)
        return;
    for (size_t j = 0; j < md->n_outputs; ++j)
        if (md->outputs[j].index >= 1 && md->outputs[j].index <= md->n_vars)
            listed[md->outputs[j].index] = 1;
    for (size_t i = 0; i < md->n_vars; ++i) {
        if (md->vars[i].causality != MST_OUTPUT)
            continue;
        if (!listed[i + 1])
            problem(c, md->vars[i].name, "causality=\"output\" but not listed in ModelStructure/Outputs (line %d)",
                    md->vars[i].line);
    }
    for (size_t i = 0; i < md->n_derivatives; ++i) {
        const mst_unknown *u = &md->derivatives[i];
        if (!index_ok(c, md, u, "Derivatives"))
            continue;
        const mst_var *v = &md->vars[u->index - 1];
        if (v->type != MST_REAL)
            problem(c, v->name, "listed in ModelStructure/Derivatives but is %s, not Real (line %d)",
                    mst_type_name(v->type), u->line);
        for (size_t d = 0; d < u->n_deps; ++d)
            if (u->deps[d] < 1 || u->deps[d] > md->n_vars)
                problem(c, v->name, "ModelStructure/Derivatives: dependency index %zu is out of range 1..%zu (line %d)",
                        u->deps[d], md->n_vars, u->line);
    }
    free(listed);
    /* InitialUnknowns: exactly, in ascending index order, the outputs with initial approx/calculated, the
     * calculated parameters, and the derivatives with initial approx/calculated. */
    char *expect = calloc(md->n_vars + 1, 1);
    if (!expect)
        return;
    for (size_t i = 0; i < md->n_vars; ++i) {
        const mst_var *v = &md->vars[i];
        if ((v->causality == MST_OUTPUT && (v->initial == MST_APPROX || v->initial == MST_CALCULATED)) ||
            v->causality == MST_CALCULATED_PARAMETER)
            expect[i + 1] = 1;
    }
    for (size_t i = 0; i < md->n_derivatives; ++i) {
        size_t ix = md->derivatives[i].index;
        if (ix >= 1 && ix <= md->n_vars &&
            (md->vars[ix - 1].initial == MST_APPROX || md->vars[ix - 1].initial == MST_CALCULATED))
            expect[ix] = 1;
    }
    size_t last = 0;
    for (size_t i = 0; i < md->n_initial_unknowns; ++i) {
        const mst_unknown *u = &md->initial_unknowns[i];
        if (!index_ok(c, md, u, "InitialUnknowns"))
            continue;
        const mst_var *v = &md->vars[u->index - 1];
        if (expect[u->index] == 0)
            problem(c, v->name, "listed in ModelStructure/InitialUnknowns but is not an output or derivative with "
                    "initial approx/calculated nor a calculated parameter (causality=\"%s\", initial=\"%s\") (line %d)",
                    mst_causality_name(v->causality), mst_initial_name(v->initial), u->line);
        else if (expect[u->index] == 2)
            problem(c, v->name, "listed twice in ModelStructure/InitialUnknowns (line %d)", u->line);
        else if (u->index < last)
            problem(c, v->name, "ModelStructure/InitialUnknowns is not in ascending index order (line %d)", u->line);
        if (expect[u->index] == 1)
            expect[u->index] = 2;
        if (u->index > last)
            last = u->index;
        check_deps(c, md, u, "InitialUnknowns", 1);
    }
    for (size_t i = 1; i <= md->n_vars; ++i)
        if (expect[i] == 1)
            problem(c, md->vars[i - 1].name, "must be listed in ModelStructure/InitialUnknowns (causality=\"%s\", "
                    "initial=\"%s\") (line %d)", mst_causality_name(md->vars[i - 1].causality),
                    mst_initial_name(md->vars[i - 1].initial), md->vars[i - 1].line);
    free(expect);
}

size_t mst_check_md(const mst_md *md, mst_check_report report, void *user)
{
    chk c = {report, user, 0};
    if (!md)
        return 0;
    const mst_md_impl *mi = mst_md_impl_of(md);
    if (!md->fmi_version || strcmp(md->fmi_version, "2.0") != 0)
        problem(&c, "fmiModelDescription", "fmiVersion is \"%s\", not \"2.0\"", md->fmi_version ? md->fmi_version : "");
    if (!md->has_cs)
        problem(&c, "CoSimulation", "the model description has no CoSimulation element");
    else if (!md->model_identifier || !md->model_identifier[0])
        problem(&c, "CoSimulation", "no modelIdentifier");
    if (!mi->has_model_structure)
        problem(&c, "ModelStructure", "the model description has no ModelStructure element");
    if (md->has_default_step && !(md->default_step > 0.0))
        problem(&c, "DefaultExperiment", "stepSize=%.17g must be > 0", md->default_step);
    if (md->has_default_start && md->has_default_stop && !(md->default_stop >= md->default_start))
        problem(&c, "DefaultExperiment", "stopTime=%.17g < startTime=%.17g", md->default_stop, md->default_start);
    for (size_t i = 0; i < md->n_units; ++i)
        if (mi->unit_first[i] != i)
            problem(&c, md->units[i].name, "unit defined twice in UnitDefinitions");
    for (size_t i = 0; i < mi->n_type_defs; ++i) {
        const mst_md_type_def *d = &mi->type_defs[i];
        const char *w = d->name ? d->name : "SimpleType";
        if (mi->type_first[i] != i)
            problem(&c, w, "type defined twice in TypeDefinitions (line %d)", d->line);
        if (!d->unit) {
            if (d->display_unit)
                problem(&c, w, "displayUnit \"%s\" given without a unit (line %d)", d->display_unit, d->line);
            continue;
        }
        const mst_unit_def *u = find_unit(md, d->unit);
        if (!u) {
            problem(&c, w, "unit \"%s\" is not defined in UnitDefinitions (line %d)", d->unit, d->line);
            continue;
        }
        int found = !d->display_unit;
        for (size_t j = 0; j < u->n_display && !found; ++j)
            found = u->display[j].name && strcmp(u->display[j].name, d->display_unit) == 0;
        if (!found)
            problem(&c, w, "displayUnit \"%s\" is not defined under unit \"%s\" in UnitDefinitions (line %d)",
                    d->display_unit, d->unit, d->line);
    }
    size_t n_indep = 0;
    for (size_t i = 0; i < md->n_vars; ++i) {
        check_var(&c, md, mi, &md->vars[i]);
        if (md->vars[i].causality == MST_INDEPENDENT && ++n_indep == 2)
            problem(&c, md->vars[i].name, "a second variable with causality=\"independent\" (line %d)",
                    md->vars[i].line);
    }
    check_names_and_vrs(&c, md);
    check_structure(&c, md);
    return c.n;
}

/* ---- binary ---- */
static size_t check_experiment(mst_fmu *f, int n_steps, mst_check_report report, void *user);

size_t mst_check_binary(mst_fmu *f, int n_steps, mst_check_report report, void *user)
{
    chk c = {report, user, 0};
    static const char *const names[] = {FMI2_CS_FUNCTION_NAMES};
    const size_t n_names = sizeof names / sizeof names[0];
    const mst_md *md = mst_fmu_md(f);
    size_t n_missing = 0;
    for (size_t i = 0; i < n_names; ++i)
        if (!mst_fmu_symbol(f, names[i])) {
            problem(&c, names[i], "not exported by binaries/linux64/%s.so", md->model_identifier);
            ++n_missing;
        }
    fmi2GetTypesPlatformTYPE *tp;
    fmi2GetVersionTYPE *ver;
    void *p = mst_fmu_symbol(f, "fmi2GetTypesPlatform");
    if (p) {
        memcpy(&tp, &p, sizeof p);
        const char *s = tp();
        if (!s || strcmp(s, fmi2TypesPlatform) != 0)
            problem(&c, "fmi2GetTypesPlatform", "returned \"%s\", not \"%s\"", s ? s : "(null)", fmi2TypesPlatform);
    }
    p = mst_fmu_symbol(f, "fmi2GetVersion");
    if (p) {
        memcpy(&ver, &p, sizeof p);
        const char *s = ver();
        if (!s || strcmp(s, fmi2Version) != 0)
            problem(&c, "fmi2GetVersion", "returned \"%s\", not \"%s\"", s ? s : "(null)", fmi2Version);
    }
    if (n_missing) {
        problem(&c, "simulation", "not run: %zu fmi2 function%s missing", n_missing, n_missing > 1 ? "s" : "");
        return c.n;
    }
    return c.n + check_experiment(f, n_steps, report, user);
}

/* The whole default experiment (n_steps <= 0) or its first n_steps steps: communication points t0 + k h as
 * `aerocosim simulate` takes them (the last step shortened to end at stopTime when (t1 - t0)/h is not a
 * whole number within 1e-9 relative), stopTime passed to fmi2SetupExperiment when the description has one,
 * every numeric output read after every step and required finite. */
static size_t check_experiment(mst_fmu *f, int n_steps, mst_check_report report, void *user)
{
    chk c = {report, user, 0};
    const mst_md *md = mst_fmu_md(f);
    double t0 = md->has_default_start ? md->default_start : 0.0;
    double t1 = md->has_default_stop ? md->default_stop : t0 + 1.0;
    double h = md->has_default_step ? md->default_step : (t1 - t0) / 100.0;
    if (!(h > 0.0))
        h = 1e-3;
    const double r = (t1 - t0) / h;
    const int whole = fabs(r - floor(r + 0.5)) <= 1e-9 * fmax(1.0, fabs(r));
    const double n_total = whole ? floor(r + 0.5) : ceil(r);
    if (n_total > 1e7) {
        problem(&c, "DefaultExperiment", "%.17g steps of %.17g s from %.17g s to %.17g s: too many to simulate",
                n_total, h, t0, t1);
        return c.n;
    }
    const int n = (n_steps <= 0 || n_steps > (int)n_total) ? (int)n_total : n_steps;
    const int to_stop = md->has_default_stop && n == (int)n_total;
    int s;
    if ((s = mst_fmu_instantiate(f, md->model_identifier)) >= 3) {
        problem(&c, "fmi2Instantiate", "failed (status %d)", s);
        return c.n;
    }
    if ((s = mst_fmu_setup(f, t0, md->has_default_stop, t1)) >= 3 || (s = mst_fmu_enter_init(f)) >= 3 ||
        (s = mst_fmu_exit_init(f)) >= 3) {
        problem(&c, "initialization", "fmi2SetupExperiment/EnterInitializationMode/ExitInitializationMode returned "
                "status %d", s);
        return c.n;
    }
    for (int k = 0; k < n; ++k) {
        double t = t0 + k * h;
        double hk = (!whole && to_stop && k == n - 1) ? t1 - t : h;
        if ((s = mst_fmu_do_step(f, t, hk)) >= 2) {
            problem(&c, "fmi2DoStep", "returned status %d at t=%.17g, h=%.17g (default experiment %.17g s to %.17g s)",
                    s, t, hk, t0, t1);
            return c.n;
        }
        for (size_t i = 0; i < md->n_vars; ++i) {
            const mst_var *v = &md->vars[i];
            if (v->causality != MST_OUTPUT || v->type == MST_STRING)
                continue;
            double x = 0.0;
            if (mst_fmu_get_by_name(f, v->name, &x) >= 3)
                problem(&c, v->name, "cannot be read after fmi2DoStep at t=%.17g", t + hk);
            else if (!isfinite(x))
                problem(&c, v->name, "output is %g after fmi2DoStep at t=%.17g", x, t + hk);
        }
    }
    if ((s = mst_fmu_terminate(f)) >= 3)
        problem(&c, "fmi2Terminate", "returned status %d", s);
    return c.n;
}
