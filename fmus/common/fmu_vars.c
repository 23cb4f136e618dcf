/* fmu_vars.c: building and checking a unit's variable table (FMI 2.0 section 2.2.7 rules), and its GUID. */
#include "fmu_vars_impl.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmu_hash.h"
#include "fmu_units.h"

static void vars_error(fmu_vars *v, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void vars_error(fmu_vars *v, const char *fmt, ...)
{
    if (v->error[0])
        return; /* keep the first error: later ones are often consequences */
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(v->error, sizeof v->error, fmt, ap);
    va_end(ap);
}

static char *dup_str(const char *s)
{
    if (!s)
        return NULL;
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

fmu_vars *fmu_vars_create(size_t state_size)
{
    fmu_vars *v = calloc(1, sizeof *v);
    if (v)
        v->state_size = state_size;
    return v;
}

void fmu_vars_free(fmu_vars **pv)
{
    if (!pv || !*pv)
        return;
    fmu_vars *v = *pv;
    for (size_t i = 0; i < v->n; ++i) {
        free(v->v[i].name);
        free(v->v[i].description);
    }
    free(v->v);
    free(v);
    *pv = NULL;
}

size_t fmu_vars_count(const fmu_vars *v) { return v ? v->n : 0; }

const char *fmu_causality_str(fmu_causality c)
{
    static const char *s[] = {"parameter", "calculatedParameter", "input", "output", "local", "independent"};
    return (unsigned)c < 6 ? s[c] : "?";
}
const char *fmu_variability_str(fmu_variability v)
{
    static const char *s[] = {"constant", "fixed", "tunable", "discrete", "continuous"};
    return (unsigned)v < 5 ? s[v] : "?";
}
const char *fmu_initial_str(fmu_initial i)
{
    static const char *s[] = {"", "exact", "approx", "calculated"};
    return (unsigned)i < 4 ? s[i] : "?";
}
const char *fmu_type_str(fmu_type t)
{
    static const char *s[] = {"Real", "Integer", "Boolean"};
    return (unsigned)t < 3 ? s[t] : "?";
}

/* FMI 2.0 table of section 2.2.7: allowed causality x variability, allowed initial and its default.
 * Returns 0 and the effective initial, or -1 with a reason. */
static int check_combination(fmu_type t, fmu_causality c, fmu_variability var, fmu_initial init, fmu_initial *eff,
                             const char **why)
{
    int ok_var = 0;
    switch (c) {
    case FMU_PARAMETER:
    case FMU_CALCULATED_PARAMETER: ok_var = var == FMU_FIXED || var == FMU_TUNABLE; break;
    case FMU_INPUT: ok_var = var == FMU_DISCRETE || var == FMU_CONTINUOUS; break;
    case FMU_OUTPUT: ok_var = var == FMU_CONSTANT || var == FMU_DISCRETE || var == FMU_CONTINUOUS; break;
    case FMU_LOCAL: ok_var = (unsigned)var <= FMU_CONTINUOUS; break;
    case FMU_INDEPENDENT: ok_var = var == FMU_CONTINUOUS; break;
    default: ok_var = 0;
    }
    if (!ok_var) {
        *why = "causality/variability combination not allowed by FMI 2.0";
        return -1;
    }
    if (t != FMU_REAL && var == FMU_CONTINUOUS) {
        *why = "only Real variables may be continuous";
        return -1;
    }
    /* allowed initial values as a bit mask over {exact, approx, calculated}, and the default */
    unsigned allowed;
    fmu_initial def;
    if (var == FMU_CONSTANT) {
        allowed = 1u << FMU_EXACT, def = FMU_EXACT;
    } else if (c == FMU_PARAMETER) {
        allowed = 1u << FMU_EXACT, def = FMU_EXACT;
    } else if (c == FMU_CALCULATED_PARAMETER || (c == FMU_LOCAL && (var == FMU_FIXED || var == FMU_TUNABLE))) {
        allowed = (1u << FMU_APPROX) | (1u << FMU_CALCULATED), def = FMU_CALCULATED;
    } else if (c == FMU_OUTPUT || c == FMU_LOCAL) {
        allowed = (1u << FMU_EXACT) | (1u << FMU_APPROX) | (1u << FMU_CALCULATED), def = FMU_CALCULATED;
    } else { /* input, independent: no initial attribute */
        allowed = 0, def = FMU_INITIAL_NONE;
    }
    if (init == FMU_INITIAL_DEFAULT) {
        *eff = def;
        return 0;
    }
    if (!(allowed & (1u << init))) {
        *why = "initial not allowed for this causality/variability by FMI 2.0";
        return -1;
    }
    *eff = init;
    return 0;
}

static size_t add_var(fmu_vars *v, fmu_type t, const char *name, size_t offset, fmu_causality c,
                      fmu_variability var, fmu_initial init, double start, const char *unit, const char *desc)
{
    size_t idx = v->n;
    if (!name || !name[0]) {
        vars_error(v, "variable %zu: empty name", idx);
        return idx;
    }
    for (size_t i = 0; i < v->n; ++i)
        if (strcmp(v->v[i].name, name) == 0) {
            vars_error(v, "variable '%s': name declared twice (value references %zu and %zu)", name, i, idx);
            return idx;
        }
    size_t size = t == FMU_REAL ? sizeof(double) : sizeof(int);
    if (offset > v->state_size || v->state_size - offset < size || offset % size != 0) {
        vars_error(v, "variable '%s': offset %zu does not fit a %s in a state of %zu bytes", name, offset,
                   fmu_type_str(t), v->state_size);
        return idx;
    }
    const char *why = NULL;
    fmu_initial eff;
    if (check_combination(t, c, var, init, &eff, &why) != 0) {
        vars_error(v, "variable '%s': causality=%s variability=%s initial=%s: %s", name, fmu_causality_str(c),
                   fmu_variability_str(var), init == FMU_INITIAL_DEFAULT ? "(default)" : fmu_initial_str(init), why);
        return idx;
    }
    long u = -1;
    if (unit) {
        u = fmu_unit_find(unit);
        if (u < 0) {
            vars_error(v, "variable '%s': unknown unit '%s' (add it to fmus/common/fmu_units.c)", name, unit);
            return idx;
        }
    }
    if (t == FMU_REAL && !isfinite(start) && (eff == FMU_EXACT || eff == FMU_APPROX || c == FMU_INPUT)) {
        vars_error(v, "variable '%s': start %g is not finite", name, start);
        return idx;
    }
    if (v->n == v->cap) {
        size_t cap = v->cap ? 2 * v->cap : 32;
        fmu_var *nv = realloc(v->v, cap * sizeof *nv);
        if (!nv) {
            vars_error(v, "variable '%s': out of memory", name);
            return idx;
        }
        v->v = nv, v->cap = cap;
    }
    fmu_var *x = &v->v[v->n];
    memset(x, 0, sizeof *x);
    x->name = dup_str(name);
    x->description = dup_str(desc);
    if (!x->name || (desc && !x->description)) {
        free(x->name);
        free(x->description);
        vars_error(v, "variable '%s': out of memory", name);
        return idx;
    }
    x->offset = offset;
    x->type = t;
    x->causality = c;
    x->variability = var;
    x->initial = eff;
    x->initial_given = init != FMU_INITIAL_DEFAULT;
    x->has_start = eff == FMU_EXACT || eff == FMU_APPROX || c == FMU_INPUT;
    x->start = x->has_start ? start : 0.0;
    x->unit = u;
    v->n++;
    return idx;
}

size_t fmu_add_real(fmu_vars *v, const char *name, size_t offset, fmu_causality c, fmu_variability var,
                    fmu_initial init, double start, const char *unit, const char *description)
{
    return add_var(v, FMU_REAL, name, offset, c, var, init, start, unit, description);
}

size_t fmu_add_integer(fmu_vars *v, const char *name, size_t offset, fmu_causality c, fmu_variability var,
                       fmu_initial init, int start, const char *description)
{
    return add_var(v, FMU_INTEGER, name, offset, c, var, init, (double)start, NULL, description);
}

size_t fmu_add_boolean(fmu_vars *v, const char *name, size_t offset, fmu_causality c, fmu_variability var,
                       fmu_initial init, int start, const char *description)
{
    return add_var(v, FMU_BOOLEAN, name, offset, c, var, init, start ? 1.0 : 0.0, NULL, description);
}

void fmu_set_range(fmu_vars *v, size_t vr, double min, double max)
{
    if (vr >= v->n) {
        vars_error(v, "fmu_set_range: value reference %zu does not exist (%zu variables)", vr, v->n);
        return;
    }
    fmu_var *x = &v->v[vr];
    if (x->type == FMU_BOOLEAN || !(min <= max)) {
        vars_error(v, "variable '%s': range [%g, %g] invalid for a %s", x->name, min, max, fmu_type_str(x->type));
        return;
    }
    if (x->has_start && (x->start < min || x->start > max)) {
        vars_error(v, "variable '%s': start %g outside [%g, %g]", x->name, x->start, min, max);
        return;
    }
    x->has_min = isfinite(min), x->has_max = isfinite(max); /* an infinite bound is no bound */
    x->min = min, x->max = max;
}

void fmu_set_display_unit(fmu_vars *v, size_t vr, const char *display_unit)
{
    if (vr >= v->n) {
        vars_error(v, "fmu_set_display_unit: value reference %zu does not exist (%zu variables)", vr, v->n);
        return;
    }
    fmu_var *x = &v->v[vr];
    const fmu_display_unit *d = fmu_display_unit_find(display_unit);
    if (!d) {
        vars_error(v, "variable '%s': unknown display unit '%s' (add it to fmus/common/fmu_units.c)", x->name,
                   display_unit ? display_unit : "(null)");
        return;
    }
    if (x->unit < 0 || strcmp(fmu_unit_at((size_t)x->unit)->name, d->unit) != 0) {
        vars_error(v, "variable '%s': display unit '%s' displays '%s', not the variable's unit '%s'", x->name,
                   d->name, d->unit, x->unit < 0 ? "(none)" : fmu_unit_at((size_t)x->unit)->name);
        return;
    }
    x->display_unit = d->name;
}

fmu_vars *fmu_vars_build(const fmu_unit *unit, char *err, size_t err_len)
{
    fmu_vars *v = fmu_vars_create(unit->state_size);
    if (!v) {
        snprintf(err, err_len, "%s: out of memory for the variable table", unit->model_identifier);
        return NULL;
    }
    if (!unit->describe) {
        snprintf(err, err_len, "%s: the unit has no describe callback", unit->model_identifier);
    } else if (unit->describe(v) != 0) {
        snprintf(err, err_len, "%s: describe failed%s%s", unit->model_identifier, v->error[0] ? ": " : "", v->error);
    } else if (v->error[0]) {
        snprintf(err, err_len, "%s: %s", unit->model_identifier, v->error);
    } else if (v->n == 0) {
        snprintf(err, err_len, "%s: the unit declares no variables", unit->model_identifier);
    } else if (v->n > 0xFFFFFFFFu) {
        snprintf(err, err_len, "%s: %zu variables exceed the value-reference range", unit->model_identifier, v->n);
    } else {
        return v;
    }
    fmu_vars_free(&v);
    return NULL;
}

static uint64_t hash_str(uint64_t h, const char *s)
{
    if (!s)
        s = "";
    return fmu_fnv1a(h, s, strlen(s) + 1); /* include the NUL so "ab","c" differs from "a","bc" */
}

static uint64_t hash_all(uint64_t h, const fmu_unit *unit, const fmu_vars *v)
{
    char num[64];
    h = hash_str(h, unit->model_identifier);
    snprintf(num, sizeof num, "%zu", unit->state_size);
    h = hash_str(h, num);
    for (size_t i = 0; i < v->n; ++i) {
        const fmu_var *x = &v->v[i];
        h = hash_str(h, x->name);
        snprintf(num, sizeof num, "%d %d %d %d %d", (int)x->type, (int)x->causality, (int)x->variability,
                 (int)x->initial, x->has_start);
        h = hash_str(h, num);
        snprintf(num, sizeof num, "%.17g", x->start);
        h = hash_str(h, num);
        h = hash_str(h, x->unit >= 0 ? fmu_unit_at((size_t)x->unit)->name : "");
        h = hash_str(h, x->display_unit);
        snprintf(num, sizeof num, "%d %.17g %d %.17g", x->has_min, x->min, x->has_max, x->max);
        h = hash_str(h, num);
    }
    return h;
}

void fmu_vars_guid(const fmu_unit *unit, const fmu_vars *v, char guid[39])
{
    /* two independent 64-bit FNV-1a streams (different prefixes) give the 128 bits of a GUID */
    uint64_t a = hash_all(FMU_FNV_BASIS, unit, v);
    uint64_t b = hash_all(fmu_fnv1a(FMU_FNV_BASIS, "aerocosim-guid-2", 16), unit, v);
    snprintf(guid, 39, "{%08x-%04x-%04x-%04x-%012llx}", (unsigned)(a >> 32), (unsigned)((a >> 16) & 0xFFFF),
             (unsigned)(a & 0xFFFF), (unsigned)(b >> 48), (unsigned long long)(b & 0xFFFFFFFFFFFFULL));
}
