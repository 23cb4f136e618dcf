/* mst_system.c: opens a case's FMUs, validates its connections and parameters against their model
 * descriptions, applies parameters and the jig twist, initialises, and transfers connected values.
 *
 * Connections are expanded once into value-reference pairs grouped by source unit, so a transfer is one
 * fmi2GetReal and one fmi2SetReal per (source, destination) pair of units. Wildcards: "a.disp[*]" matches
 * every variable "disp[<i>]<rest>" of the source unit; the destination gets "disp[<i>]<rest>" with its own
 * base name. Every connection must be Real output -> Real input.
 */
#include "mst_system.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define MST_N_ROLES 4

static const char *const mst_sys_roles[MST_N_ROLES] = {MST_ROLE_AERO, MST_ROLE_STRUCTURE, MST_ROLE_TRIM,
                                                       MST_ROLE_MISSION};

typedef struct mst_link_group {
    int from, to;           /* role indices */
    unsigned *vr_from, *vr_to;
    double *buf;
    size_t n, cap;
} mst_link_group;

struct mst_system {
    const mst_case *c;
    mst_fmu *u[MST_N_ROLES];
    mst_link_group *groups;
    size_t n_groups;
    void *cache;                 /* mst_system_set_cache */
    void (*cache_free)(void *);
};

static void mst_sys_err(char *err, size_t n, const char *fmt, ...)
{
    if (!err || !n) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, n, fmt, ap);
    va_end(ap);
}

static int mst_sys_role(const char *role)
{
    for (int i = 0; i < MST_N_ROLES; ++i)
        if (strcmp(role, mst_sys_roles[i]) == 0) return i;
    return -1;
}

static int mst_add_link(mst_system *s, int from, int to, unsigned vf, unsigned vt)
{
    mst_link_group *g = NULL;
    for (size_t i = 0; i < s->n_groups; ++i)
        if (s->groups[i].from == from && s->groups[i].to == to) g = &s->groups[i];
    if (!g) {
        mst_link_group *ng = realloc(s->groups, (s->n_groups + 1) * sizeof *ng);
        if (!ng) return -1;
        s->groups = ng;
        g = &s->groups[s->n_groups++];
        memset(g, 0, sizeof *g);
        g->from = from;
        g->to = to;
    }
    for (size_t i = 0; i < g->n; ++i)
        if (g->vr_to[i] == vt) return -2; /* an input driven twice */
    if (g->n == g->cap) {
        size_t cap = g->cap ? 2 * g->cap : 16;
        unsigned *a = realloc(g->vr_from, cap * sizeof *a);
        if (!a) return -1;
        g->vr_from = a;
        unsigned *b = realloc(g->vr_to, cap * sizeof *b);
        if (!b) return -1;
        g->vr_to = b;
        double *d = realloc(g->buf, cap * sizeof *d);
        if (!d) return -1;
        g->buf = d;
        g->cap = cap;
    }
    g->vr_from[g->n] = vf;
    g->vr_to[g->n] = vt;
    ++g->n;
    return 0;
}

/* Checks and adds one expanded connection from_name -> to_name. */
static int mst_link_one(mst_system *s, const mst_case_connection *k, int rf, int rt, const char *from_name,
                        const char *to_name, char *err, size_t err_len)
{
    const mst_md *mf = mst_fmu_md(s->u[rf]), *mt = mst_fmu_md(s->u[rt]);
    long i = mst_md_find(mf, from_name), j = mst_md_find(mt, to_name);
    const char *file = mst_case_file(s->c);
    if (i < 0) {
        mst_sys_err(err, err_len, "%s: connections: \"%s\": %s has no variable \"%s\"", file, k->text, k->from_role, from_name);
        return -1;
    }
    if (j < 0) {
        mst_sys_err(err, err_len, "%s: connections: \"%s\": %s has no variable \"%s\"", file, k->text, k->to_role, to_name);
        return -1;
    }
    const mst_var *vf = &mf->vars[i], *vt = &mt->vars[j];
    if (vf->causality != MST_OUTPUT) {
        mst_sys_err(err, err_len, "%s: connections: \"%s\": %s.%s has causality %s, must be output", file, k->text,
                    k->from_role, from_name, mst_causality_name(vf->causality));
        return -1;
    }
    if (vt->causality != MST_INPUT) {
        mst_sys_err(err, err_len, "%s: connections: \"%s\": %s.%s has causality %s, must be input", file, k->text,
                    k->to_role, to_name, mst_causality_name(vt->causality));
        return -1;
    }
    if (vf->type != MST_REAL || vt->type != MST_REAL) {
        mst_sys_err(err, err_len, "%s: connections: \"%s\": only Real variables can be connected", file, k->text);
        return -1;
    }
    int r = mst_add_link(s, rf, rt, vf->vr, vt->vr);
    if (r == -2) {
        mst_sys_err(err, err_len, "%s: connections: \"%s\": input %s.%s is already driven by another connection", file,
                    k->text, k->to_role, to_name);
        return -1;
    }
    if (r) return mst_sys_err(err, err_len, "out of memory"), -1;
    return 0;
}

static int mst_link_connection(mst_system *s, const mst_case_connection *k, char *err, size_t err_len)
{
    int rf = mst_sys_role(k->from_role), rt = mst_sys_role(k->to_role);
    if (rf < 0 || rt < 0 || !s->u[rf] || !s->u[rt]) {
        mst_sys_err(err, err_len, "%s: connections: \"%s\": a role has no FMU", mst_case_file(s->c), k->text);
        return -1;
    }
    if (!k->wildcard) return mst_link_one(s, k, rf, rt, k->from_var, k->to_var, err, err_len);
    const size_t bf = strlen(k->from_var) - 2, bt = strlen(k->to_var) - 2; /* keep the '[' */
    const mst_md *mf = mst_fmu_md(s->u[rf]);
    size_t n = 0;
    for (size_t v = 0; v < mf->n_vars; ++v) {
        const char *name = mf->vars[v].name;
        if (strncmp(name, k->from_var, bf) != 0 || !isdigit((unsigned char)name[bf])) continue;
        const char *p = name + bf;
        while (isdigit((unsigned char)*p)) ++p;
        if (*p != ']') continue;
        char to[300];
        snprintf(to, sizeof to, "%.*s%s", (int)bt, k->to_var, name + bf);
        if (mst_link_one(s, k, rf, rt, name, to, err, err_len)) return -1;
        ++n;
    }
    if (n == 0) {
        mst_sys_err(err, err_len, "%s: connections: \"%s\": %s has no variable matching \"%s\"", mst_case_file(s->c),
                    k->text, k->from_role, k->from_var);
        return -1;
    }
    return 0;
}

/* Parameter: exists, is a parameter (not constant), value within the declared min/max. */
static int mst_check_param(mst_system *s, const mst_case_param *p, unsigned *vr, char *err, size_t err_len)
{
    const char *file = mst_case_file(s->c);
    int r = mst_sys_role(p->role);
    const mst_md *md = mst_fmu_md(s->u[r]);
    long i = mst_md_find(md, p->name);
    if (i < 0) {
        mst_sys_err(err, err_len, "%s: parameters.%s.%s: %s has no variable \"%s\"", file, p->role, p->name,
                    md->model_identifier, p->name);
        return -1;
    }
    const mst_var *v = &md->vars[i];
    if (v->causality != MST_PARAMETER || v->variability == MST_CONSTANT) {
        mst_sys_err(err, err_len, "%s: parameters.%s.%s: causality %s, variability %s: not a settable parameter", file,
                    p->role, p->name, mst_causality_name(v->causality), mst_variability_name(v->variability));
        return -1;
    }
    if (v->has_min && p->value < v->min) {
        mst_sys_err(err, err_len, "%s: parameters.%s.%s: value %g below the declared min %g", file, p->role, p->name,
                    p->value, v->min);
        return -1;
    }
    if (v->has_max && p->value > v->max) {
        mst_sys_err(err, err_len, "%s: parameters.%s.%s: value %g above the declared max %g", file, p->role, p->name,
                    p->value, v->max);
        return -1;
    }
    *vr = v->vr;
    return 0;
}

mst_system *mst_system_open(const mst_case *c, const char *fmu_dir, const mst_callbacks *cb, char *err, size_t err_len)
{
    if (err && err_len) err[0] = '\0';
    mst_system *s = calloc(1, sizeof *s);
    if (!s) return mst_sys_err(err, err_len, "out of memory"), NULL;
    s->c = c;
    const char *file = mst_case_file(c);
    for (int r = 0; r < MST_N_ROLES; ++r) {
        const char *name = mst_case_fmu_file(c, mst_sys_roles[r]);
        if (!name) continue;
        char path[2048];
        snprintf(path, sizeof path, "%s/%s", fmu_dir, name);
        struct stat st;
        if (stat(path, &st) != 0) {
            mst_sys_err(err, err_len, "%s: fmus.%s: FMU \"%s\" not found (looked for %s)", file, mst_sys_roles[r], name, path);
            goto fail;
        }
        char e2[512];
        s->u[r] = mst_fmu_load(path, cb, e2, sizeof e2);
        if (!s->u[r]) {
            mst_sys_err(err, err_len, "%s: fmus.%s: %s", file, mst_sys_roles[r], e2);
            goto fail;
        }
    }
    for (size_t i = 0; i < mst_case_n_connections(c); ++i)
        if (mst_link_connection(s, mst_case_connection_at(c, i), err, err_len)) goto fail;
    unsigned *pvr = calloc(mst_case_n_params(c) + 1, sizeof *pvr);
    if (!pvr) goto fail;
    for (size_t i = 0; i < mst_case_n_params(c); ++i)
        if (mst_check_param(s, mst_case_param_at(c, i), &pvr[i], err, err_len)) {
            free(pvr);
            goto fail;
        }
    for (int r = 0; r < MST_N_ROLES; ++r) {
        if (!s->u[r]) continue;
        /* no stop time: the static units never step far, the mission runs until its own end */
        if (mst_fmu_instantiate(s->u[r], mst_sys_roles[r]) >= 3 || mst_fmu_setup(s->u[r], 0.0, 0, 0.0) >= 3) {
            mst_sys_err(err, err_len, "%s: fmus.%s: instantiation failed (see the log)", file, mst_sys_roles[r]);
            free(pvr);
            goto fail;
        }
    }
    for (size_t i = 0; i < mst_case_n_params(c); ++i) {
        const mst_case_param *p = mst_case_param_at(c, i);
        if (mst_fmu_set_real(s->u[mst_sys_role(p->role)], &pvr[i], 1, &p->value) >= 3) {
            mst_sys_err(err, err_len, "%s: parameters.%s.%s: the FMU refused value %g", file, p->role, p->name, p->value);
            free(pvr);
            goto fail;
        }
    }
    free(pvr);
    double jig[3];
    if (mst_case_jig(c, jig))
        for (int k = 0; k < 3; ++k) {
            char name[32];
            snprintf(name, sizeof name, "jig_twist[%d]", k);
            if (mst_fmu_set_by_name(s->u[0], name, jig[k]) >= 3) {
                mst_sys_err(err, err_len, "%s: aero refused %s = %g rad", mst_case_jig_file(c), name, jig[k]);
                goto fail;
            }
        }
    for (int r = 0; r < MST_N_ROLES; ++r) {
        if (!s->u[r]) continue;
        if (mst_fmu_enter_init(s->u[r]) >= 3 || mst_fmu_exit_init(s->u[r]) >= 3) {
            mst_sys_err(err, err_len, "%s: fmus.%s: initialisation failed (see the log)", file, mst_sys_roles[r]);
            goto fail;
        }
    }
    return s;
fail:
    if (err && err[0] == '\0') mst_sys_err(err, err_len, "%s: out of memory", file);
    mst_system_close(&s);
    return NULL;
}

void mst_system_close(mst_system **s)
{
    if (!s || !*s) return;
    mst_system_set_cache(*s, NULL, NULL);
    for (int r = 0; r < MST_N_ROLES; ++r) mst_fmu_free(&(*s)->u[r]);
    for (size_t i = 0; i < (*s)->n_groups; ++i) {
        free((*s)->groups[i].vr_from);
        free((*s)->groups[i].vr_to);
        free((*s)->groups[i].buf);
    }
    free((*s)->groups);
    free(*s);
    *s = NULL;
}

mst_fmu *mst_system_unit(mst_system *s, const char *role)
{
    int r = mst_sys_role(role);
    return r >= 0 ? s->u[r] : NULL;
}

const mst_case *mst_system_case(const mst_system *s) { return s->c; }

void *mst_system_cache(const mst_system *s) { return s->cache; }

void mst_system_set_cache(mst_system *s, void *cache, void (*free_fn)(void *))
{
    if (s->cache && s->cache_free) s->cache_free(s->cache);
    s->cache = cache;
    s->cache_free = free_fn;
}

int mst_system_transfer(mst_system *s, const char *from_role)
{
    int r = mst_sys_role(from_role), worst = 0;
    if (r < 0) return 3;
    for (size_t i = 0; i < s->n_groups; ++i) {
        mst_link_group *g = &s->groups[i];
        if (g->from != r) continue;
        int st = mst_fmu_get_real(s->u[g->from], g->vr_from, g->n, g->buf);
        if (st > worst) worst = st;
        if (st >= 3) return worst;
        st = mst_fmu_set_real(s->u[g->to], g->vr_to, g->n, g->buf);
        if (st > worst) worst = st;
        if (st >= 3) return worst;
    }
    return worst;
}

int mst_system_transfer_to(mst_system *s, const char *from_role, const char *to_role)
{
    int r = mst_sys_role(from_role), t = mst_sys_role(to_role), worst = 0;
    if (r < 0 || t < 0) return 3;
    for (size_t i = 0; i < s->n_groups; ++i) {
        mst_link_group *g = &s->groups[i];
        if (g->from != r || g->to != t) continue;
        int st = mst_fmu_get_real(s->u[g->from], g->vr_from, g->n, g->buf);
        if (st > worst) worst = st;
        if (st >= 3) return worst;
        st = mst_fmu_set_real(s->u[g->to], g->vr_to, g->n, g->buf);
        if (st > worst) worst = st;
        if (st >= 3) return worst;
    }
    return worst;
}

int mst_system_vr(const mst_system *s, const char *role, const char *name, unsigned *vr)
{
    int r = mst_sys_role(role);
    if (r < 0 || !s->u[r]) return -1;
    mst_type t;
    return mst_fmu_vr(s->u[r], name, vr, &t);
}

size_t mst_system_n_links(const mst_system *s)
{
    size_t n = 0;
    for (size_t g = 0; s && g < s->n_groups; ++g) n += s->groups[g].n;
    return n;
}

int mst_system_link_at(const mst_system *s, size_t i, const char **from_role, unsigned *vr_from,
                       const char **to_role, unsigned *vr_to)
{
    for (size_t g = 0; s && g < s->n_groups; ++g) {
        const mst_link_group *k = &s->groups[g];
        if (i < k->n) {
            *from_role = mst_sys_roles[k->from];
            *to_role = mst_sys_roles[k->to];
            *vr_from = k->vr_from[i];
            *vr_to = k->vr_to[i];
            return 0;
        }
        i -= k->n;
    }
    return -1;
}
