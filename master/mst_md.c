/* mst_md.c: parses an FMI 2.0 modelDescription.xml with libxml2 into the plain data of mst_md.h.
 *
 * Defaults follow the FMI 2.0 standard (section 2.2.7): causality "local", variability "continuous",
 * and, when `initial` is omitted, the default of the standard's causality x variability table
 * (mst_md_default_initial). The parser accepts anything well-formed whose attributes have the right
 * lexical form; rules the XSD cannot express are the checker's business (mst_check.h), so a description
 * that breaks them still parses and the checker can name every problem.
 */
#include "mst_md.h"

#include <errno.h>
#include <fcntl.h>
#include <libxml/SAX2.h>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mst_md_impl.h"

typedef struct md_parser {
    const char *path;
    char *err;
    size_t err_len;
    int failed;
} md_parser;

static void md_fail(md_parser *p, const xmlNode *node, const char *fmt, ...)
{
    if (p->failed)
        return;
    p->failed = 1;
    if (!p->err || p->err_len == 0)
        return;
    int k = snprintf(p->err, p->err_len, "%s:%ld: ", p->path, node ? (long)xmlGetLineNo(node) : 0L);
    if (k < 0 || (size_t)k >= p->err_len)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(p->err + k, p->err_len - (size_t)k, fmt, ap);
    va_end(ap);
}

static char *md_strdup(const char *s)
{
    if (!s)
        return NULL;
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

/* Attribute value as a malloc'd string, or NULL if absent. */
static char *md_attr(const xmlNode *node, const char *name)
{
    xmlChar *v = xmlGetProp(node, (const xmlChar *)name);
    if (!v)
        return NULL;
    char *s = md_strdup((const char *)v);
    xmlFree(v);
    return s;
}

static int md_is(const xmlNode *node, const char *name)
{
    return node->type == XML_ELEMENT_NODE && strcmp((const char *)node->name, name) == 0;
}

static const xmlNode *md_child(const xmlNode *node, const char *name)
{
    for (const xmlNode *c = node->children; c; c = c->next)
        if (md_is(c, name))
            return c;
    return NULL;
}

static int md_is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

/* 1 if s (surrounding white space collapsed, as XSD does for xs:double) has the lexical form of xs:double
 * (XML Schema 1.0 part 2, section 3.2.5.1): [+-]?(digits[.digits?] | .digits)([eE][+-]?digits)?, or INF,
 * -INF, NaN. strtod alone would also take 0x10, inf, nan, infinity. */
int mst_md_xsd_double_lexical(const char *s)
{
    while (md_is_space(*s))
        ++s;
    size_t n = strlen(s);
    while (n > 0 && md_is_space(s[n - 1]))
        --n;
    if ((n == 3 && !strncmp(s, "INF", 3)) || (n == 4 && !strncmp(s, "-INF", 4)) || (n == 3 && !strncmp(s, "NaN", 3)))
        return 1;
    size_t i = 0, digits = 0;
    if (i < n && (s[i] == '+' || s[i] == '-'))
        ++i;
    while (i < n && s[i] >= '0' && s[i] <= '9')
        ++i, ++digits;
    if (i < n && s[i] == '.') {
        ++i;
        while (i < n && s[i] >= '0' && s[i] <= '9')
            ++i, ++digits;
    }
    if (digits == 0)
        return 0;
    if (i < n && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < n && (s[i] == '+' || s[i] == '-'))
            ++i;
        size_t e = 0;
        while (i < n && s[i] >= '0' && s[i] <= '9')
            ++i, ++e;
        if (e == 0)
            return 0;
    }
    return i == n;
}

/* Parses a double attribute; returns 1 if present and valid, 0 if absent; fails the parse if malformed. */
static int md_double(md_parser *p, const xmlNode *node, const char *name, double *v)
{
    char *s = md_attr(node, name);
    if (!s)
        return 0;
    if (!mst_md_xsd_double_lexical(s)) {
        md_fail(p, node, "%s=\"%s\" is not an xs:double (decimal or exponent form, INF, -INF or NaN)", name, s);
        free(s);
        return 0;
    }
    const char *t = s;
    while (md_is_space(*t))
        ++t;
    char *end;
    errno = 0;
    /* strtod reads INF and NaN itself; an overflowing literal is the XSD's +-INF, underflow gives 0 */
    double d = strtod(t, &end);
    while (md_is_space(*end))
        ++end;
    if (end == t || *end != '\0') {
        md_fail(p, node, "%s=\"%s\" is not a number", name, s);
        free(s);
        return 0;
    }
    free(s);
    *v = d;
    return 1;
}

static int md_bool_attr(md_parser *p, const xmlNode *node, const char *name, int *v)
{
    char *s = md_attr(node, name);
    if (!s)
        return 0;
    if (strcmp(s, "true") == 0 || strcmp(s, "1") == 0)
        *v = 1;
    else if (strcmp(s, "false") == 0 || strcmp(s, "0") == 0)
        *v = 0;
    else
        md_fail(p, node, "%s=\"%s\" is not a boolean (true/false)", name, s);
    free(s);
    return 1;
}

static int md_unsigned(md_parser *p, const xmlNode *node, const char *name, unsigned long *v)
{
    char *s = md_attr(node, name);
    if (!s)
        return 0;
    char *end;
    errno = 0;
    unsigned long u = strtoul(s, &end, 10);
    if (end == s || *end != '\0' || s[0] == '-' || errno == ERANGE || u > 0xffffffffUL) {
        md_fail(p, node, "%s=\"%s\" is not an unsigned 32-bit integer", name, s);
        free(s);
        return 0;
    }
    free(s);
    *v = u;
    return 1;
}

mst_initial mst_md_default_initial(mst_causality c, mst_variability v)
{
    /* FMI 2.0 section 2.2.7, table of initial defaults; NONE for input and independent (no initial
     * allowed) and for combinations the standard forbids (the checker reports those). */
    switch (c) {
    case MST_PARAMETER:
        return (v == MST_FIXED || v == MST_TUNABLE) ? MST_EXACT : MST_INITIAL_NONE;
    case MST_CALCULATED_PARAMETER:
        return (v == MST_FIXED || v == MST_TUNABLE) ? MST_CALCULATED : MST_INITIAL_NONE;
    case MST_INPUT:
    case MST_INDEPENDENT:
        return MST_INITIAL_NONE;
    case MST_OUTPUT:
        if (v == MST_CONSTANT)
            return MST_EXACT;
        return (v == MST_DISCRETE || v == MST_CONTINUOUS) ? MST_CALCULATED : MST_INITIAL_NONE;
    case MST_LOCAL:
        return v == MST_CONSTANT ? MST_EXACT : MST_CALCULATED;
    }
    return MST_INITIAL_NONE;
}

static const char *const md_causality_names[] = {"parameter", "calculatedParameter", "input",
                                                 "output",    "local",               "independent"};
static const char *const md_variability_names[] = {"constant", "fixed", "tunable", "discrete", "continuous"};
static const char *const md_initial_names[] = {"none", "exact", "approx", "calculated"};
static const char *const md_type_names[] = {"Real", "Integer", "Boolean", "String", "Enumeration"};

const char *mst_causality_name(mst_causality c)
{
    return (unsigned)c < 6 ? md_causality_names[c] : "?";
}
const char *mst_variability_name(mst_variability v)
{
    return (unsigned)v < 5 ? md_variability_names[v] : "?";
}
const char *mst_initial_name(mst_initial i)
{
    return (unsigned)i < 4 ? md_initial_names[i] : "?";
}
const char *mst_type_name(mst_type t)
{
    return (unsigned)t < 5 ? md_type_names[t] : "?";
}

/* Looks an attribute value up in a name table; returns the index, -1 if absent, fails if unknown. */
static int md_enum_attr(md_parser *p, const xmlNode *node, const char *attr, const char *const *names, int n,
                        int first)
{
    char *s = md_attr(node, attr);
    if (!s)
        return -1;
    for (int i = first; i < n; ++i)
        if (strcmp(s, names[i]) == 0) {
            free(s);
            return i;
        }
    md_fail(p, node, "%s=\"%s\" is not a valid value", attr, s);
    free(s);
    return -1;
}

/* Grows an array by one element (zeroed); returns a pointer to it or NULL. The capacity doubles whenever
 * the count reaches a power of two, so n pushes cost O(n) (no capacity field needed). */
static void *md_push(void **arr, size_t *n, size_t elem)
{
    if (*n >= 4 ? (*n & (*n - 1)) == 0 : *n == 0) {
        size_t cap = *n ? 2 * *n : 4;
        if (cap > ((size_t)-1) / 2 / elem)
            return NULL;
        void *a = realloc(*arr, cap * elem);
        if (!a)
            return NULL;
        *arr = a;
    }
    void *a = *arr;
    void *e = (char *)a + *n * elem;
    memset(e, 0, elem);
    ++*n;
    return e;
}

static int md_ix_cmp(const void *a, const void *b)
{
    const mst_md_name_ix *x = a, *y = b;
    int c = strcmp(x->name, y->name);
    return c ? c : (x->i > y->i) - (x->i < y->i);
}

long mst_md_ix_find(const mst_md_name_ix *ix, size_t n, const char *name)
{
    size_t lo = 0, hi = n;
    while (lo < hi) { /* the first entry >= name */
        size_t mid = lo + (hi - lo) / 2;
        if (strcmp(ix[mid].name, name) < 0)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo < n && strcmp(ix[lo].name, name) == 0 ? (long)ix[lo].i : -1;
}

int mst_md_vr_space(mst_type t)
{
    return t == MST_ENUMERATION ? MST_INTEGER : (int)t;
}

/* Sorts the names of n owners (name_at(owner, k)) into *ix and fills first[k] (the first owner with the
 * same name, k itself when unique or unnamed). Returns 0, or -1 out of memory. */
static int md_build_ix(const void *owners, size_t n, const char *(*name_at)(const void *, size_t), mst_md_name_ix **ix,
                       size_t *n_ix, size_t **first)
{
    *ix = malloc((n ? n : 1) * sizeof **ix);
    *first = malloc((n ? n : 1) * sizeof **first);
    if (!*ix || !*first)
        return -1;
    size_t m = 0;
    for (size_t k = 0; k < n; ++k) {
        (*first)[k] = k;
        const char *nm = name_at(owners, k);
        if (nm)
            (*ix)[m++] = (mst_md_name_ix){nm, k};
    }
    qsort(*ix, m, sizeof **ix, md_ix_cmp);
    for (size_t a = 0; a < m;) {
        size_t b = a + 1;
        while (b < m && strcmp((*ix)[b].name, (*ix)[a].name) == 0)
            (*first)[(*ix)[b++].i] = (*ix)[a].i;
        a = b;
    }
    *n_ix = m;
    return 0;
}

static const char *md_var_name_at(const void *o, size_t k) { return ((const mst_var *)o)[k].name; }
static const char *md_unit_name_at(const void *o, size_t k) { return ((const mst_unit_def *)o)[k].name; }
static const char *md_type_name_at(const void *o, size_t k) { return ((const mst_md_type_def *)o)[k].name; }

typedef struct md_vr_key {
    int space;
    unsigned vr;
    size_t i;
} md_vr_key;

static int md_vr_cmp(const void *a, const void *b)
{
    const md_vr_key *x = a, *y = b;
    if (x->space != y->space)
        return x->space < y->space ? -1 : 1;
    if (x->vr != y->vr)
        return x->vr < y->vr ? -1 : 1;
    return (x->i > y->i) - (x->i < y->i);
}

/* The variable indexes and alias bases, once every variable is parsed. */
static int md_build_var_ix(mst_md_impl *m)
{
    const mst_md *md = &m->md;
    if (md_build_ix(md->vars, md->n_vars, md_var_name_at, &m->var_ix, &m->n_var_ix, &m->var_first))
        return -1;
    m->alias_base = malloc((md->n_vars ? md->n_vars : 1) * sizeof *m->alias_base);
    md_vr_key *k = malloc((md->n_vars ? md->n_vars : 1) * sizeof *k);
    if (!m->alias_base || !k) {
        free(k);
        return -1;
    }
    for (size_t i = 0; i < md->n_vars; ++i)
        k[i] = (md_vr_key){mst_md_vr_space(md->vars[i].type), md->vars[i].vr, i};
    qsort(k, md->n_vars, sizeof *k, md_vr_cmp);
    for (size_t a = 0; a < md->n_vars;) {
        size_t b = a;
        while (b < md->n_vars && k[b].space == k[a].space && k[b].vr == k[a].vr)
            m->alias_base[k[b++].i] = k[a].i;
        a = b;
    }
    free(k);
    return 0;
}

static void md_parse_type_defs(md_parser *p, mst_md_impl *m, const xmlNode *td)
{
    for (const xmlNode *st = td->children; st && !p->failed; st = st->next) {
        if (!md_is(st, "SimpleType"))
            continue;
        mst_md_type_def *d = md_push((void **)&m->type_defs, &m->n_type_defs, sizeof *d);
        if (!d) {
            md_fail(p, st, "out of memory");
            return;
        }
        d->name = md_attr(st, "name");
        d->line = (int)xmlGetLineNo(st);
        d->type = -1;
        for (const xmlNode *c = st->children; c; c = c->next) {
            for (int t = 0; t < 5; ++t)
                if (md_is(c, md_type_names[t])) {
                    d->type = t;
                    d->unit = md_attr(c, "unit");
                    d->display_unit = md_attr(c, "displayUnit");
                }
        }
    }
}

static void md_parse_units(md_parser *p, mst_md *md, const xmlNode *ud)
{
    for (const xmlNode *u = ud->children; u && !p->failed; u = u->next) {
        if (!md_is(u, "Unit"))
            continue;
        mst_unit_def *d = md_push((void **)&md->units, &md->n_units, sizeof *d);
        if (!d) {
            md_fail(p, u, "out of memory");
            return;
        }
        d->name = md_attr(u, "name");
        if (!d->name)
            md_fail(p, u, "Unit without a name");
        for (const xmlNode *c = u->children; c && !p->failed; c = c->next) {
            if (!md_is(c, "DisplayUnit"))
                continue;
            mst_display_unit *du = md_push((void **)&d->display, &d->n_display, sizeof *du);
            if (!du) {
                md_fail(p, c, "out of memory");
                return;
            }
            du->name = md_attr(c, "name");
            du->factor = 1.0;
            du->offset = 0.0;
            md_double(p, c, "factor", &du->factor);
            md_double(p, c, "offset", &du->offset);
            if (!du->name)
                md_fail(p, c, "DisplayUnit without a name");
        }
    }
}

static void md_parse_var(md_parser *p, mst_md_impl *m, const xmlNode *sv)
{
    mst_md *md = &m->md;
    mst_var *v = md_push((void **)&md->vars, &md->n_vars, sizeof *v);
    if (!v) {
        md_fail(p, sv, "out of memory");
        return;
    }
    v->line = (int)xmlGetLineNo(sv);
    v->name = md_attr(sv, "name");
    if (!v->name) {
        md_fail(p, sv, "ScalarVariable without a name");
        return;
    }
    v->description = md_attr(sv, "description");
    unsigned long vr = 0;
    if (!md_unsigned(p, sv, "valueReference", &vr) && !p->failed)
        md_fail(p, sv, "variable \"%s\" has no valueReference", v->name);
    v->vr = (unsigned)vr;
    int c = md_enum_attr(p, sv, "causality", md_causality_names, 6, 0);
    v->causality = c < 0 ? MST_LOCAL : (mst_causality)c;
    int va = md_enum_attr(p, sv, "variability", md_variability_names, 5, 0);
    v->variability = va < 0 ? MST_CONTINUOUS : (mst_variability)va;
    int in = md_enum_attr(p, sv, "initial", md_initial_names, 4, 1);
    v->initial_given = in >= 0;
    v->initial = in >= 0 ? (mst_initial)in : mst_md_default_initial(v->causality, v->variability);

    const xmlNode *tn = NULL;
    int t = -1;
    for (const xmlNode *ch = sv->children; ch && t < 0; ch = ch->next)
        for (int k = 0; k < 5; ++k)
            if (md_is(ch, md_type_names[k])) {
                t = k;
                tn = ch;
                break;
            }
    if (t < 0) {
        md_fail(p, sv, "variable \"%s\" has no type element (Real, Integer, Boolean, String, Enumeration)",
                v->name);
        return;
    }
    v->type = (mst_type)t;
    v->declared_type = md_attr(tn, "declaredType");
    v->unit = md_attr(tn, "unit");
    v->display_unit = md_attr(tn, "displayUnit");
    /* A Real without its own unit takes its declared type's unit (FMI 2.0 section 2.2.3). */
    long ti = v->declared_type && v->type == MST_REAL ? mst_md_ix_find(m->type_ix, m->n_type_ix, v->declared_type) : -1;
    if (ti >= 0) {
        const mst_md_type_def *d = &m->type_defs[ti];
        if (!v->unit && d->unit)
            v->unit = md_strdup(d->unit);
        if (!v->display_unit && d->display_unit)
            v->display_unit = md_strdup(d->display_unit);
    }
    v->has_min = md_double(p, tn, "min", &v->min);
    v->has_max = md_double(p, tn, "max", &v->max);
    if (v->type == MST_STRING) {
        v->start_string = md_attr(tn, "start");
        v->has_start = v->start_string != NULL;
    } else if (v->type == MST_BOOLEAN) {
        int b = 0;
        v->has_start = md_bool_attr(p, tn, "start", &b);
        v->start = b;
    } else {
        v->has_start = md_double(p, tn, "start", &v->start);
        if (v->has_start && v->type != MST_REAL && v->start != floor(v->start))
            md_fail(p, tn, "variable \"%s\": start=\"%.17g\" is not an integer", v->name, v->start);
    }
}

static void md_parse_unknowns(md_parser *p, const xmlNode *list, mst_unknown **out, size_t *n)
{
    for (const xmlNode *u = list->children; u && !p->failed; u = u->next) {
        if (!md_is(u, "Unknown"))
            continue;
        mst_unknown *k = md_push((void **)out, n, sizeof *k);
        if (!k) {
            md_fail(p, u, "out of memory");
            return;
        }
        k->line = (int)xmlGetLineNo(u);
        unsigned long idx = 0;
        if (!md_unsigned(p, u, "index", &idx) && !p->failed)
            md_fail(p, u, "Unknown without an index");
        k->index = idx;
        char *deps = md_attr(u, "dependencies");
        if (!deps)
            continue;
        k->has_deps = 1;
        for (char *s = deps; *s && !p->failed;) {
            while (*s == ' ' || *s == '\t' || *s == '\n' || *s == '\r')
                ++s;
            if (!*s)
                break;
            char *end;
            errno = 0;
            unsigned long d = strtoul(s, &end, 10);
            if (end == s || *s == '-' || errno == ERANGE ||
                (*end && *end != ' ' && *end != '\t' && *end != '\n' && *end != '\r')) {
                md_fail(p, u, "dependencies=\"%s\" is not a list of indices", deps);
                break;
            }
            size_t *slot = md_push((void **)&k->deps, &k->n_deps, sizeof *slot);
            if (!slot) {
                md_fail(p, u, "out of memory");
                break;
            }
            *slot = d;
            s = end;
        }
        free(deps);
    }
}

static void md_parse_root(md_parser *p, mst_md_impl *m, const xmlNode *root)
{
    mst_md *md = &m->md;
    md->fmi_version = md_attr(root, "fmiVersion");
    md->model_name = md_attr(root, "modelName");
    md->guid = md_attr(root, "guid");
    md->description = md_attr(root, "description");
    md->generation_tool = md_attr(root, "generationTool");
    md->naming_convention = md_attr(root, "variableNamingConvention");
    if (!md->naming_convention)
        md->naming_convention = md_strdup("flat");

    const xmlNode *cs = md_child(root, "CoSimulation");
    if (cs) {
        md->has_cs = 1;
        md->model_identifier = md_attr(cs, "modelIdentifier");
        md_bool_attr(p, cs, "canHandleVariableCommunicationStepSize", &md->can_handle_variable_step);
        md_bool_attr(p, cs, "canGetAndSetFMUstate", &md->can_get_set_state);
        md_bool_attr(p, cs, "canSerializeFMUstate", &md->can_serialize_state);
        md_bool_attr(p, cs, "providesDirectionalDerivative", &md->provides_dirder);
        md_bool_attr(p, cs, "canNotUseMemoryManagementFunctions", &md->can_not_use_memory_management);
    }
    const xmlNode *de = md_child(root, "DefaultExperiment");
    if (de) {
        md->has_default_experiment = 1;
        md->has_default_start = md_double(p, de, "startTime", &md->default_start);
        md->has_default_stop = md_double(p, de, "stopTime", &md->default_stop);
        md->has_default_step = md_double(p, de, "stepSize", &md->default_step);
        md->has_default_tolerance = md_double(p, de, "tolerance", &md->default_tolerance);
    }
    const xmlNode *lc = md_child(root, "LogCategories");
    for (const xmlNode *c = lc ? lc->children : NULL; c && !p->failed; c = c->next) {
        if (!md_is(c, "Category"))
            continue;
        char **slot = md_push((void **)&md->log_categories, &md->n_log_categories, sizeof *slot);
        if (!slot) {
            md_fail(p, c, "out of memory");
            return;
        }
        *slot = md_attr(c, "name");
    }
    const xmlNode *ud = md_child(root, "UnitDefinitions");
    if (ud)
        md_parse_units(p, md, ud);
    const xmlNode *td = md_child(root, "TypeDefinitions");
    if (td)
        md_parse_type_defs(p, m, td);
    if (!p->failed && (md_build_ix(md->units, md->n_units, md_unit_name_at, &m->unit_ix, &m->n_unit_ix, &m->unit_first) ||
                       md_build_ix(m->type_defs, m->n_type_defs, md_type_name_at, &m->type_ix, &m->n_type_ix,
                                   &m->type_first)))
        md_fail(p, root, "out of memory");
    const xmlNode *mv = md_child(root, "ModelVariables");
    for (const xmlNode *c = mv ? mv->children : NULL; c && !p->failed; c = c->next)
        if (md_is(c, "ScalarVariable"))
            md_parse_var(p, m, c);
    if (!p->failed && md_build_var_ix(m))
        md_fail(p, root, "out of memory");
    const xmlNode *ms = md_child(root, "ModelStructure");
    if (ms) {
        m->has_model_structure = 1;
        const xmlNode *o = md_child(ms, "Outputs"), *d = md_child(ms, "Derivatives"),
                      *iu = md_child(ms, "InitialUnknowns");
        if (o)
            md_parse_unknowns(p, o, &md->outputs, &md->n_outputs);
        if (d)
            md_parse_unknowns(p, d, &md->derivatives, &md->n_derivatives);
        if (iu)
            md_parse_unknowns(p, iu, &md->initial_unknowns, &md->n_initial_unknowns);
    }
}

/* Keeps the first parse error (libxml2 goes on after it and its last error is often a consequence). The
 * handler is set on this parser's SAX block only, so there is no global state. */
typedef struct md_first_error {
    int set;
    int dtd; /* the parse was stopped at a DOCTYPE or entity declaration */
    int line;
    char msg[512];
} md_first_error;

static void md_on_error(void *data, xmlErrorPtr e)
{
    xmlParserCtxtPtr ctxt = data;
    md_first_error *fe = ctxt ? ctxt->_private : NULL;
    if (!fe || fe->set || !e || e->level < XML_ERR_ERROR)
        return;
    fe->set = 1;
    fe->line = e->line;
    snprintf(fe->msg, sizeof fe->msg, "%s", e->message ? e->message : "error");
    size_t n = strlen(fe->msg);
    while (n > 0 && (fe->msg[n - 1] == '\n' || fe->msg[n - 1] == '\r'))
        fe->msg[--n] = '\0';
}

/* A DOCTYPE (internal subset, entity declarations) stops the parse: an FMI description never needs one,
 * and entities are the way to make a small file expand without bound. */
static void md_on_dtd(void *data, const xmlChar *name, const xmlChar *ext_id, const xmlChar *sys_id)
{
    xmlParserCtxtPtr ctxt = data;
    (void)name;
    (void)ext_id;
    (void)sys_id;
    md_first_error *fe = ctxt ? ctxt->_private : NULL;
    if (fe && !fe->dtd) {
        fe->set = 1;
        fe->dtd = 1;
        fe->line = xmlSAX2GetLineNumber(ctxt);
        snprintf(fe->msg, sizeof fe->msg, "a DOCTYPE declaration (DTD) is not allowed in a modelDescription.xml");
    }
    xmlStopParser(ctxt);
}

static void md_on_entity(void *data, const xmlChar *name, int type, const xmlChar *public_id, const xmlChar *system_id,
                         xmlChar *content)
{
    (void)type;
    (void)public_id;
    (void)system_id;
    (void)content;
    (void)name;
    md_on_dtd(data, NULL, NULL, NULL);
}

/* libxml2 reports some errors (encoding conversion) through its generic handler, which prints on stderr
 * whatever the parser options say; this one drops them (the parse still fails with its own message). */
static void md_silent(void *ctx, const char *msg, ...)
{
    (void)ctx;
    (void)msg;
}

mst_md *mst_md_parse(const char *xml_path, char *err, size_t err_len)
{
    md_parser p = {xml_path, err, err_len, 0};
    if (err && err_len)
        err[0] = '\0';
    /* only a regular file: a FIFO would block the checker forever */
    int fd = open(xml_path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        if (err && err_len)
            snprintf(err, err_len, "%s: cannot open: %s", xml_path, strerror(errno));
        return NULL;
    }
    struct stat st;
    int reg = fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
    close(fd);
    if (!reg) {
        if (err && err_len)
            snprintf(err, err_len, "%s: not a regular file", xml_path);
        return NULL;
    }
    /* the one piece of libxml2 state that is global: set to the same silent handler on every call */
    xmlSetGenericErrorFunc(NULL, md_silent);
    xmlParserCtxtPtr ctxt = xmlNewParserCtxt();
    if (!ctxt) {
        md_fail(&p, NULL, "cannot create an XML parser (out of memory)");
        return NULL;
    }
    md_first_error first = {0, 0, 0, ""};
    ctxt->_private = &first;
    ctxt->userData = ctxt;
    if (ctxt->sax) {
        ctxt->sax->initialized = XML_SAX2_MAGIC;
        ctxt->sax->serror = md_on_error;
        ctxt->sax->internalSubset = md_on_dtd;
        ctxt->sax->externalSubset = md_on_dtd;
        ctxt->sax->entityDecl = md_on_entity;
    }
    /* NOERROR/NOWARNING: libxml2 must not print; the error is read back from the context. NONET: a
     * description never makes us touch the network. */
    xmlDocPtr doc = xmlCtxtReadFile(ctxt, xml_path, NULL, XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
    if (!doc || first.dtd) {
        const xmlError *e = xmlCtxtGetLastError(ctxt);
        if (doc)
            xmlFreeDoc(doc);
        if (err && err_len) {
            if (first.dtd)
                snprintf(err, err_len, "%s:%d: %s", xml_path, first.line, first.msg);
            else if (first.set)
                snprintf(err, err_len, "%s:%d: not well-formed XML: %s", xml_path, first.line, first.msg);
            else if (e && e->message) {
                char msg[512];
                snprintf(msg, sizeof msg, "%s", e->message);
                size_t n = strlen(msg);
                while (n > 0 && (msg[n - 1] == '\n' || msg[n - 1] == '\r'))
                    msg[--n] = '\0';
                snprintf(err, err_len, "%s:%d: not well-formed XML: %s", xml_path, e->line, msg);
            } else
                snprintf(err, err_len, "%s: cannot read the file", xml_path);
        }
        xmlFreeParserCtxt(ctxt);
        return NULL;
    }
    xmlNode *root = xmlDocGetRootElement(doc);
    if (!root || !md_is(root, "fmiModelDescription")) {
        md_fail(&p, root, "the root element is <%s>, not <fmiModelDescription>",
                root ? (const char *)root->name : "(none)");
        xmlFreeDoc(doc);
        xmlFreeParserCtxt(ctxt);
        return NULL;
    }
    mst_md_impl *m = calloc(1, sizeof *m);
    if (!m) {
        md_fail(&p, root, "out of memory");
        xmlFreeDoc(doc);
        xmlFreeParserCtxt(ctxt);
        return NULL;
    }
    md_parse_root(&p, m, root);
    xmlFreeDoc(doc);
    xmlFreeParserCtxt(ctxt);
    mst_md *md = &m->md;
    if (p.failed) {
        mst_md_free(&md);
        return NULL;
    }
    return md;
}

static void md_free_unknowns(mst_unknown *u, size_t n)
{
    for (size_t i = 0; i < n; ++i)
        free(u[i].deps);
    free(u);
}

void mst_md_free(mst_md **mdp)
{
    if (!mdp || !*mdp)
        return;
    mst_md_impl *m = (mst_md_impl *)*mdp; /* md is the first member */
    mst_md *md = &m->md;
    free(md->fmi_version);
    free(md->model_name);
    free(md->guid);
    free(md->description);
    free(md->generation_tool);
    free(md->naming_convention);
    free(md->model_identifier);
    for (size_t i = 0; i < md->n_log_categories; ++i)
        free(md->log_categories[i]);
    free(md->log_categories);
    for (size_t i = 0; i < md->n_units; ++i) {
        for (size_t j = 0; j < md->units[i].n_display; ++j)
            free(md->units[i].display[j].name);
        free(md->units[i].display);
        free(md->units[i].name);
    }
    free(md->units);
    for (size_t i = 0; i < md->n_vars; ++i) {
        mst_var *v = &md->vars[i];
        free(v->name);
        free(v->description);
        free(v->start_string);
        free(v->declared_type);
        free(v->unit);
        free(v->display_unit);
    }
    free(md->vars);
    md_free_unknowns(md->outputs, md->n_outputs);
    md_free_unknowns(md->derivatives, md->n_derivatives);
    md_free_unknowns(md->initial_unknowns, md->n_initial_unknowns);
    for (size_t i = 0; i < m->n_type_defs; ++i) {
        free(m->type_defs[i].name);
        free(m->type_defs[i].unit);
        free(m->type_defs[i].display_unit);
    }
    free(m->type_defs);
    free(m->var_ix);
    free(m->unit_ix);
    free(m->type_ix);
    free(m->var_first);
    free(m->unit_first);
    free(m->type_first);
    free(m->alias_base);
    free(m);
    *mdp = NULL;
}

long mst_md_find(const mst_md *md, const char *name)
{
    if (!md || !name)
        return -1;
    const mst_md_impl *m = mst_md_impl_of(md);
    return mst_md_ix_find(m->var_ix, m->n_var_ix, name);
}

const mst_md_impl *mst_md_impl_of(const mst_md *md)
{
    return (const mst_md_impl *)md;
}
