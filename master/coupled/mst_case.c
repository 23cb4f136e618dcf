/* mst_case.c: reads and validates a case directory (case.json, load_cases.json, jig.json) with cJSON.
 *
 * Validation here is what needs no FMU: unknown keys (keys starting with '_' are comments), missing or
 * mistyped entries, roles, connection syntax, values out of their physical range. What needs the model
 * descriptions (variable exists, causality, declared min/max) is checked by mst_system_open.
 * Units: input files name their unit in the key (fl, deg, kg); converted once, here, to SI.
 */
#include "mst_case.h"

#include "mst_json.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MST_FT 0.3048            /* m per ft (exact, international foot) */
#define MST_DEG (M_PI / 180.0)   /* rad per deg */
#define MST_N_ROLES 4

static const char *const mst_roles[MST_N_ROLES] = {MST_ROLE_AERO, MST_ROLE_STRUCTURE, MST_ROLE_TRIM, MST_ROLE_MISSION};

struct mst_case {
    char dir[1024];
    char file[1100];
    char fmu[MST_N_ROLES][256]; /* "" if the role is absent */
    mst_case_settings set;
    mst_case_param *params;
    size_t n_params;
    mst_case_connection *conns;
    size_t n_conns;
    mst_load_case *lcs;
    size_t n_lcs;
    char mission_file[1100];
    char jig_file[1100];
    int has_jig;
    double jig[3];            /* rad */
    double mtow, owe;         /* kg */
    int has_jig_state;
    mst_jig_state js;
    char *mission_keys;       /* settings.mission: names, '\0'-separated, with values below */
    double *mission_vals;
    size_t n_mission;
};

static void mst_errf(char *err, size_t n, const char *fmt, ...)
{
    if (!err || n == 0) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, n, fmt, ap);
    va_end(ap);
}

static int mst_role_index(const char *role)
{
    for (int i = 0; i < MST_N_ROLES; ++i)
        if (strcmp(role, mst_roles[i]) == 0) return i;
    return -1;
}

/* the one JSON reader (regular files only, bounded, error line and column) */
static cJSON *mst_parse_json(const char *path, char *err, size_t err_len)
{
    return mst_json_load(path, err, err_len);
}

/* Every key of obj must be in the NULL-terminated list `allowed` (or start with '_'). */
static int mst_check_keys(const cJSON *obj, const char *const *allowed, const char *file, const char *where, char *err,
                          size_t err_len)
{
    return mst_json_check_keys(obj, allowed, file, where, err, err_len);
}

static int mst_get_number(const cJSON *obj, const char *key, int required, double lo, double hi, double *v,
                          const char *file, const char *where, char *err, size_t err_len)
{
    const cJSON *it = cJSON_GetObjectItemCaseSensitive(obj, key);
    if (!it) {
        if (!required) return 0;
        mst_errf(err, err_len, "%s: %s: missing \"%s\"", file, where, key);
        return -1;
    }
    if (!cJSON_IsNumber(it)) {
        mst_errf(err, err_len, "%s: %s.%s: must be a number", file, where, key);
        return -1;
    }
    if (!(it->valuedouble >= lo && it->valuedouble <= hi)) {
        mst_errf(err, err_len, "%s: %s.%s: value %g outside [%g, %g]", file, where, key, it->valuedouble, lo, hi);
        return -1;
    }
    *v = it->valuedouble;
    return 0;
}

static int mst_get_string(const cJSON *obj, const char *key, int required, char *out, size_t out_len,
                          const char *file, const char *where, char *err, size_t err_len)
{
    const cJSON *it = cJSON_GetObjectItemCaseSensitive(obj, key);
    if (!it) {
        if (!required) return 0;
        mst_errf(err, err_len, "%s: %s: missing \"%s\"", file, where, key);
        return -1;
    }
    if (!cJSON_IsString(it) || strlen(it->valuestring) >= out_len || it->valuestring[0] == '\0') {
        mst_errf(err, err_len, "%s: %s.%s: must be a non-empty string shorter than %zu characters", file, where, key,
                 out_len);
        return -1;
    }
    snprintf(out, out_len, "%s", it->valuestring);
    return 0;
}

static void mst_trim_space(char *s)
{
    size_t n = strlen(s);
    while (n && (s[n - 1] == ' ' || s[n - 1] == '\t')) s[--n] = '\0';
    size_t k = 0;
    while (s[k] == ' ' || s[k] == '\t') ++k;
    memmove(s, s + k, n - k + 1);
}

/* "role.var" -> role, var; the role must be one the case's fmus name. */
static int mst_split_endpoint(const mst_case *c, char *text, char *role, size_t role_len, char *var, size_t var_len,
                              const char *entry, char *err, size_t err_len)
{
    mst_trim_space(text);
    char *dot = strchr(text, '.');
    if (!dot || dot == text || dot[1] == '\0') {
        mst_errf(err, err_len, "%s: connections: \"%s\": \"%s\" must be <role>.<variable>", c->file, entry, text);
        return -1;
    }
    *dot = '\0';
    if ((size_t)(dot - text) >= role_len || strlen(dot + 1) >= var_len) {
        mst_errf(err, err_len, "%s: connections: \"%s\": name too long", c->file, entry);
        return -1;
    }
    snprintf(role, role_len, "%s", text);
    snprintf(var, var_len, "%s", dot + 1);
    int r = mst_role_index(role);
    if (r < 0 || c->fmu[r][0] == '\0') {
        mst_errf(err, err_len, "%s: connections: \"%s\": role \"%s\" is not one of the case's fmus", c->file, entry, role);
        return -1;
    }
    return 0;
}

static int mst_parse_connections(mst_case *c, const cJSON *arr, char *err, size_t err_len)
{
    if (!cJSON_IsArray(arr)) {
        mst_errf(err, err_len, "%s: connections: must be an array of \"role.var -> role.var\" strings", c->file);
        return -1;
    }
    size_t n = (size_t)cJSON_GetArraySize(arr);
    c->conns = calloc(n ? n : 1, sizeof *c->conns);
    if (!c->conns) return mst_errf(err, err_len, "out of memory"), -1;
    for (const cJSON *it = arr->child; it; it = it->next) {
        if (!cJSON_IsString(it) || strlen(it->valuestring) >= sizeof c->conns[0].text) {
            mst_errf(err, err_len, "%s: connections[%zu]: must be a string \"role.var -> role.var\"", c->file, c->n_conns);
            return -1;
        }
        mst_case_connection *k = &c->conns[c->n_conns];
        snprintf(k->text, sizeof k->text, "%s", it->valuestring);
        char buf[300];
        snprintf(buf, sizeof buf, "%s", it->valuestring);
        char *arrow = strstr(buf, "->");
        if (!arrow) {
            mst_errf(err, err_len, "%s: connections: \"%s\": missing \"->\"", c->file, k->text);
            return -1;
        }
        *arrow = '\0';
        if (mst_split_endpoint(c, buf, k->from_role, sizeof k->from_role, k->from_var, sizeof k->from_var, k->text, err,
                               err_len) ||
            mst_split_endpoint(c, arrow + 2, k->to_role, sizeof k->to_role, k->to_var, sizeof k->to_var, k->text, err,
                               err_len))
            return -1;
        const char *wf = strstr(k->from_var, "[*]"), *wt = strstr(k->to_var, "[*]");
        if ((wf != NULL) != (wt != NULL) || (wf && strcmp(wf, "[*]") != 0) || (wt && strcmp(wt, "[*]") != 0)) {
            mst_errf(err, err_len, "%s: connections: \"%s\": a wildcard [*] must end both names", c->file, k->text);
            return -1;
        }
        k->wildcard = wf != NULL;
        if (strcmp(k->from_role, k->to_role) == 0) {
            mst_errf(err, err_len, "%s: connections: \"%s\": connects a unit to itself", c->file, k->text);
            return -1;
        }
        ++c->n_conns;
    }
    return 0;
}

static int mst_parse_parameters(mst_case *c, const cJSON *obj, char *err, size_t err_len)
{
    if (!cJSON_IsObject(obj)) return mst_errf(err, err_len, "%s: parameters: must be an object by role", c->file), -1;
    size_t n = 0;
    for (const cJSON *r = obj->child; r; r = r->next)
        if (cJSON_IsObject(r)) n += (size_t)cJSON_GetArraySize(r);
    c->params = calloc(n ? n : 1, sizeof *c->params);
    if (!c->params) return mst_errf(err, err_len, "out of memory"), -1;
    for (const cJSON *r = obj->child; r; r = r->next) {
        if (r->string[0] == '_') continue;
        int ri = mst_role_index(r->string);
        if (ri < 0 || c->fmu[ri][0] == '\0' || !cJSON_IsObject(r)) {
            mst_errf(err, err_len, "%s: parameters.%s: not a role of the case's fmus (or not an object)", c->file, r->string);
            return -1;
        }
        for (const cJSON *p = r->child; p; p = p->next) {
            if (p->string[0] == '_') continue;
            char where[200];
            snprintf(where, sizeof where, "parameters.%s.%s", r->string, p->string);
            static const char *const keys[] = {"value", "value_deg", "source", NULL};
            if (!cJSON_IsObject(p)) {
                mst_errf(err, err_len, "%s: %s: must be an object {\"value\": ..., \"source\": ...}", c->file, where);
                return -1;
            }
            if (mst_check_keys(p, keys, c->file, where, err, err_len)) return -1;
            mst_case_param *q = &c->params[c->n_params];
            snprintf(q->role, sizeof q->role, "%s", r->string);
            if (strlen(p->string) >= sizeof q->name) return mst_errf(err, err_len, "%s: %s: name too long", c->file, where), -1;
            snprintf(q->name, sizeof q->name, "%s", p->string);
            const int has_v = cJSON_GetObjectItemCaseSensitive(p, "value") != NULL;
            const int has_d = cJSON_GetObjectItemCaseSensitive(p, "value_deg") != NULL;
            if (has_v == has_d) {
                mst_errf(err, err_len, "%s: %s: give exactly one of \"value\" (SI) and \"value_deg\"", c->file, where);
                return -1;
            }
            double v;
            if (mst_get_number(p, has_v ? "value" : "value_deg", 1, -HUGE_VAL, HUGE_VAL, &v, c->file, where, err, err_len))
                return -1;
            q->value = has_v ? v : v * MST_DEG;
            if (mst_get_string(p, "source", 1, q->source, sizeof q->source, c->file, where, err, err_len)) return -1;
            ++c->n_params;
        }
    }
    return 0;
}

static int mst_parse_settings(mst_case *c, const cJSON *obj, char *err, size_t err_len)
{
    mst_case_settings *s = &c->set;
    s->fsi_tol = 1e-9;
    s->fsi_max_iter = 50;
    s->trim_tol = 1e-9;
    s->trim_max_iter = 30;
    s->alpha_max = 15.0 * MST_DEG;
    s->delta_e_max = 15.0 * MST_DEG;
    s->rotation_max = 10.0 * MST_DEG;
    s->coupled_jacobian = 1;
    s->point_newton = 1;
    if (!obj) return 0;
    static const char *const keys[] = {"fsi_tol", "fsi_max_iter", "trim_tol", "trim_max_iter", "alpha_max_deg",
                                       "delta_e_max_deg", "rotation_max_deg", "jacobian", "point_solver", "mission", NULL};
    if (!cJSON_IsObject(obj)) return mst_errf(err, err_len, "%s: settings: must be an object", c->file), -1;
    if (mst_check_keys(obj, keys, c->file, "settings", err, err_len)) return -1;
    double fi = s->fsi_max_iter, ti = s->trim_max_iter, am = 15, dm = 15, rm = 10;
    if (mst_get_number(obj, "fsi_tol", 0, 1e-15, 1e-2, &s->fsi_tol, c->file, "settings", err, err_len) ||
        mst_get_number(obj, "fsi_max_iter", 0, 1, 10000, &fi, c->file, "settings", err, err_len) ||
        mst_get_number(obj, "trim_tol", 0, 1e-15, 1e-2, &s->trim_tol, c->file, "settings", err, err_len) ||
        mst_get_number(obj, "trim_max_iter", 0, 1, 1000, &ti, c->file, "settings", err, err_len) ||
        mst_get_number(obj, "alpha_max_deg", 0, 0.1, 45, &am, c->file, "settings", err, err_len) ||
        mst_get_number(obj, "delta_e_max_deg", 0, 0.1, 45, &dm, c->file, "settings", err, err_len) ||
        mst_get_number(obj, "rotation_max_deg", 0, 0.01, 45, &rm, c->file, "settings", err, err_len))
        return -1;
    s->fsi_max_iter = (int)fi;
    s->trim_max_iter = (int)ti;
    s->alpha_max = am * MST_DEG;
    s->delta_e_max = dm * MST_DEG;
    s->rotation_max = rm * MST_DEG;
    const cJSON *jac = cJSON_GetObjectItemCaseSensitive(obj, "jacobian");
    if (jac) {
        if (cJSON_IsString(jac) && strcmp(jac->valuestring, "coupled") == 0)
            s->coupled_jacobian = 1;
        else if (cJSON_IsString(jac) && strcmp(jac->valuestring, "rigid") == 0)
            s->coupled_jacobian = 0;
        else {
            mst_errf(err, err_len, "%s: settings.jacobian: \"%s\" must be \"coupled\" or \"rigid\"", c->file,
                     cJSON_IsString(jac) ? jac->valuestring : "(not a string)");
            return -1;
        }
    }
    const cJSON *ps = cJSON_GetObjectItemCaseSensitive(obj, "point_solver");
    if (ps) {
        if (cJSON_IsString(ps) && strcmp(ps->valuestring, "newton") == 0)
            s->point_newton = 1;
        else if (cJSON_IsString(ps) && strcmp(ps->valuestring, "gauss-seidel") == 0)
            s->point_newton = 0;
        else {
            mst_errf(err, err_len, "%s: settings.point_solver: \"%s\" must be \"newton\" or \"gauss-seidel\"", c->file,
                     cJSON_IsString(ps) ? ps->valuestring : "(not a string)");
            return -1;
        }
    }
    const cJSON *m = cJSON_GetObjectItemCaseSensitive(obj, "mission");
    if (m) {
        if (!cJSON_IsObject(m)) return mst_errf(err, err_len, "%s: settings.mission: must be an object", c->file), -1;
        size_t n = (size_t)cJSON_GetArraySize(m), len = 0;
        for (const cJSON *it = m->child; it; it = it->next) len += strlen(it->string) + 1;
        c->mission_keys = malloc(len + 1);
        c->mission_vals = malloc((n ? n : 1) * sizeof(double));
        if (!c->mission_keys || !c->mission_vals) return mst_errf(err, err_len, "out of memory"), -1;
        char *p = c->mission_keys;
        for (const cJSON *it = m->child; it; it = it->next) {
            if (it->string[0] == '_') continue;
            if (!cJSON_IsNumber(it)) {
                mst_errf(err, err_len, "%s: settings.mission.%s: must be a number", c->file, it->string);
                return -1;
            }
            strcpy(p, it->string);
            p += strlen(it->string) + 1;
            c->mission_vals[c->n_mission++] = it->valuedouble;
        }
    }
    return 0;
}

/* load_cases.json: the ten cases; the mass configurations resolve to payload and fuel. */
static int mst_parse_load_cases(mst_case *c, const char *path, char *err, size_t err_len)
{
    cJSON *root = mst_parse_json(path, err, err_len);
    if (!root) return -1;
    int rc = -1;
    static const char *const top[] = {"load_cases", "mass_configurations", NULL};
    if (mst_check_keys(root, top, path, "top level", err, err_len)) goto out;
    const cJSON *arr = cJSON_GetObjectItemCaseSensitive(root, "load_cases");
    const cJSON *mc = cJSON_GetObjectItemCaseSensitive(root, "mass_configurations");
    if (!cJSON_IsArray(arr) || !cJSON_IsObject(mc)) {
        mst_errf(err, err_len, "%s: needs an array \"load_cases\" and an object \"mass_configurations\"", path);
        goto out;
    }
    size_t n = (size_t)cJSON_GetArraySize(arr);
    c->lcs = calloc(n ? n : 1, sizeof *c->lcs);
    if (!c->lcs) goto out;
    for (const cJSON *it = arr->child; it; it = it->next) {
        char where[64];
        snprintf(where, sizeof where, "load_cases[%zu]", c->n_lcs);
        static const char *const keys[] = {"id", "kind", "nz", "fl", "mach", "tas_kt_study", "mass", NULL};
        if (!cJSON_IsObject(it)) {
            mst_errf(err, err_len, "%s: %s: must be an object", path, where);
            goto out;
        }
        if (mst_check_keys(it, keys, path, where, err, err_len)) goto out;
        mst_load_case *l = &c->lcs[c->n_lcs];
        char mass[64];
        double fl = 0, tas = 0;
        if (mst_get_string(it, "id", 1, l->id, sizeof l->id, path, where, err, err_len)) goto out;
        /* the id names files (stations_<id>.csv) and is a CSV field: letters, digits, '_', '-', '.' only */
        for (const char *q = l->id; *q; ++q)
            if (!((*q >= 'A' && *q <= 'Z') || (*q >= 'a' && *q <= 'z') || (*q >= '0' && *q <= '9') || *q == '_' ||
                  *q == '-' || (*q == '.' && q != l->id))) {
                mst_errf(err, err_len, "%s: %s: id \"%s\": only letters, digits, '_', '-' and '.' (not first) are "
                         "allowed", path, where, l->id);
                goto out;
            }
        for (size_t q = 0; q < c->n_lcs; ++q)
            if (strcmp(c->lcs[q].id, l->id) == 0) {
                mst_errf(err, err_len, "%s: %s: id \"%s\" appears twice", path, where, l->id);
                goto out;
            }
        snprintf(where, sizeof where, "load case %s", l->id);
        if (mst_get_string(it, "kind", 1, l->kind, sizeof l->kind, path, where, err, err_len) ||
            mst_get_number(it, "nz", 1, -4.0, 6.0, &l->nz, path, where, err, err_len) ||
            mst_get_number(it, "fl", 1, 0, 500, &fl, path, where, err, err_len) ||
            mst_get_number(it, "mach", 1, 0.05, 0.95, &l->mach, path, where, err, err_len) ||
            mst_get_number(it, "tas_kt_study", 0, 0, 1000, &tas, path, where, err, err_len) ||
            mst_get_string(it, "mass", 1, mass, sizeof mass, path, where, err, err_len))
            goto out;
        if (strcmp(l->kind, "manoeuvre") != 0 && strcmp(l->kind, "gust") != 0) {
            mst_errf(err, err_len, "%s: %s: kind \"%s\" must be \"manoeuvre\" or \"gust\"", path, where, l->kind);
            goto out;
        }
        l->altitude = fl * 100.0 * MST_FT;
        const cJSON *cfg = cJSON_GetObjectItemCaseSensitive(mc, mass);
        if (!cJSON_IsObject(cfg)) {
            mst_errf(err, err_len, "%s: %s: mass configuration \"%s\" is not in mass_configurations", path, where, mass);
            goto out;
        }
        char w2[128];
        snprintf(w2, sizeof w2, "mass_configurations.%s", mass);
        static const char *const mkeys[] = {"payload_kg", "fuel_kg", "fuel", NULL};
        if (mst_check_keys(cfg, mkeys, path, w2, err, err_len) ||
            mst_get_number(cfg, "payload_kg", 1, 0, 1e6, &l->payload, path, w2, err, err_len))
            goto out;
        const cJSON *fuel = cJSON_GetObjectItemCaseSensitive(cfg, "fuel");
        if (fuel) {
            if (!cJSON_IsString(fuel) || strcmp(fuel->valuestring, "mtow_remainder") != 0) {
                mst_errf(err, err_len, "%s: %s.fuel: only \"mtow_remainder\" is known", path, w2);
                goto out;
            }
            l->fuel = c->mtow - c->owe - l->payload;
            if (l->fuel < 0) {
                mst_errf(err, err_len, "%s: %s: MTOW %g kg leaves negative fuel %g kg", path, w2, c->mtow, l->fuel);
                goto out;
            }
        } else if (mst_get_number(cfg, "fuel_kg", 1, 0, 1e6, &l->fuel, path, w2, err, err_len))
            goto out;
        ++c->n_lcs;
    }
    rc = 0;
out:
    if (rc && err && err[0] == '\0') mst_errf(err, err_len, "%s: out of memory", path);
    cJSON_Delete(root);
    return rc;
}

static int mst_parse_jig(mst_case *c, char *err, size_t err_len)
{
    const int ex = mst_json_file_exists(c->jig_file, err, err_len);
    if (ex <= 0) return ex; /* 0: no jig yet, the aero unit keeps its default twist */
    cJSON *root = mst_parse_json(c->jig_file, err, err_len);
    if (!root) return -1;
    int rc = -1;
    static const char *const keys[] = {"jig_twist_deg", "target_twist_deg", "iterations", "mismatch_max_deg", "state",
                                       NULL};
    if (mst_check_keys(root, keys, c->jig_file, "top level", err, err_len)) goto out;
    const cJSON *state = cJSON_GetObjectItemCaseSensitive(root, "state");
    static const char *const skeys[] = {"mach", "altitude_m", "payload_kg", "fuel_kg", "alpha_deg", "delta_e_deg",
                                        "tip_twist_deg", "tip_deflection_m", NULL};
    if (state && (!cJSON_IsObject(state) || mst_check_keys(state, skeys, c->jig_file, "state", err, err_len))) {
        if (!cJSON_IsObject(state)) mst_errf(err, err_len, "%s: state: must be an object", c->jig_file);
        goto out;
    }
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(root, "jig_twist_deg");
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) != 3) {
        mst_errf(err, err_len, "%s: jig_twist_deg: must be an array of 3 numbers (centreline, kink, tip)", c->jig_file);
        goto out;
    }
    for (int k = 0; k < 3; ++k) {
        const cJSON *v = cJSON_GetArrayItem(a, k);
        if (!cJSON_IsNumber(v) || fabs(v->valuedouble) > 20.0) {
            mst_errf(err, err_len, "%s: jig_twist_deg[%d]: value %g must be a number within +-20 deg", c->jig_file, k,
                     cJSON_IsNumber(v) ? v->valuedouble : NAN);
            goto out;
        }
        c->jig[k] = v->valuedouble * MST_DEG;
    }
    c->has_jig = 1;
    rc = 0;
out:
    cJSON_Delete(root);
    return rc;
}

static int mst_parse_jig_state(mst_case *c, const cJSON *js, char *err, size_t err_len)
{
    static const char *const keys[] = {"mach", "fl", "payload_kg", "fuel_kg", "target_twist_deg", "source", NULL};
    double fl = 0;
    char src[256];
    if (!cJSON_IsObject(js)) return mst_errf(err, err_len, "%s: jig_state: must be an object", c->file), -1;
    if (mst_check_keys(js, keys, c->file, "jig_state", err, err_len) ||
        mst_get_number(js, "mach", 1, 0.05, 0.95, &c->js.mach, c->file, "jig_state", err, err_len) ||
        mst_get_number(js, "fl", 1, 0, 500, &fl, c->file, "jig_state", err, err_len) ||
        mst_get_number(js, "payload_kg", 1, 0, 1e6, &c->js.payload, c->file, "jig_state", err, err_len) ||
        mst_get_number(js, "fuel_kg", 1, 0, 1e6, &c->js.fuel, c->file, "jig_state", err, err_len) ||
        mst_get_string(js, "source", 1, src, sizeof src, c->file, "jig_state", err, err_len))
        return -1;
    c->js.altitude = fl * 100.0 * MST_FT;
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(js, "target_twist_deg");
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) != 3) {
        mst_errf(err, err_len, "%s: jig_state.target_twist_deg: must be 3 numbers (centreline, kink, tip)", c->file);
        return -1;
    }
    for (int k = 0; k < 3; ++k) {
        const cJSON *v = cJSON_GetArrayItem(a, k);
        if (!cJSON_IsNumber(v) || fabs(v->valuedouble) > 20) {
            mst_errf(err, err_len, "%s: jig_state.target_twist_deg[%d]: must be a number within +-20 deg", c->file, k);
            return -1;
        }
        c->js.target[k] = v->valuedouble * MST_DEG;
    }
    c->has_jig_state = 1;
    return 0;
}

int mst_case_jig_state(const mst_case *c, mst_jig_state *js)
{
    if (!c->has_jig_state) return -1;
    *js = c->js;
    return 0;
}

mst_case *mst_case_load(const char *case_dir, char *err, size_t err_len)
{
    if (err && err_len) err[0] = '\0';
    mst_case *c = calloc(1, sizeof *c);
    if (!c) return mst_errf(err, err_len, "out of memory"), NULL;
    size_t dl = strlen(case_dir);
    while (dl > 1 && case_dir[dl - 1] == '/') --dl;
    if (dl >= sizeof c->dir) {
        mst_errf(err, err_len, "case directory name too long");
        free(c);
        return NULL;
    }
    memcpy(c->dir, case_dir, dl);
    snprintf(c->file, sizeof c->file, "%s/case.json", c->dir);
    cJSON *root = mst_parse_json(c->file, err, err_len);
    if (!root) {
        free(c);
        return NULL;
    }
    int ok = 0;
    static const char *const top[] = {"fmus", "connections", "parameters", "load_cases", "mission", "jig", "settings",
                                      "aircraft", "jig_state", NULL};
    if (mst_check_keys(root, top, c->file, "top level", err, err_len)) goto out;
    const cJSON *fmus = cJSON_GetObjectItemCaseSensitive(root, "fmus");
    if (!cJSON_IsObject(fmus)) {
        mst_errf(err, err_len, "%s: missing object \"fmus\" (role -> FMU file)", c->file);
        goto out;
    }
    if (mst_check_keys(fmus, (const char *const[]){MST_ROLE_AERO, MST_ROLE_STRUCTURE, MST_ROLE_TRIM, MST_ROLE_MISSION, NULL},
                       c->file, "fmus", err, err_len))
        goto out;
    for (int r = 0; r < MST_N_ROLES; ++r)
        if (mst_get_string(fmus, mst_roles[r], 0, c->fmu[r], sizeof c->fmu[r], c->file, "fmus", err, err_len)) goto out;
    /* the point analyses need these three; mission is optional (load cases and jig work without it) */
    for (int r = 0; r < 3; ++r)
        if (c->fmu[r][0] == '\0') {
            mst_errf(err, err_len, "%s: fmus: missing FMU for role \"%s\"", c->file, mst_roles[r]);
            goto out;
        }
    const cJSON *ac = cJSON_GetObjectItemCaseSensitive(root, "aircraft");
    c->mtow = 77000.0;
    c->owe = 42100.0;
    if (ac) {
        if (!cJSON_IsObject(ac) ||
            mst_check_keys(ac, (const char *const[]){"mtow_kg", "owe_kg", NULL}, c->file, "aircraft", err, err_len) ||
            mst_get_number(ac, "mtow_kg", 0, 1, 1e7, &c->mtow, c->file, "aircraft", err, err_len) ||
            mst_get_number(ac, "owe_kg", 0, 1, 1e7, &c->owe, c->file, "aircraft", err, err_len)) {
            if (err && err[0] == '\0') mst_errf(err, err_len, "%s: aircraft: must be an object", c->file);
            goto out;
        }
    }
    if (mst_parse_settings(c, cJSON_GetObjectItemCaseSensitive(root, "settings"), err, err_len)) goto out;
    const cJSON *js = cJSON_GetObjectItemCaseSensitive(root, "jig_state");
    if (js && mst_parse_jig_state(c, js, err, err_len)) goto out;
    const cJSON *conns = cJSON_GetObjectItemCaseSensitive(root, "connections");
    if (!conns) {
        mst_errf(err, err_len, "%s: missing array \"connections\"", c->file);
        goto out;
    }
    if (mst_parse_connections(c, conns, err, err_len)) goto out;
    const cJSON *pars = cJSON_GetObjectItemCaseSensitive(root, "parameters");
    if (pars && mst_parse_parameters(c, pars, err, err_len)) goto out;
    char name[256];
    if (mst_get_string(root, "load_cases", 1, name, sizeof name, c->file, "top level", err, err_len)) goto out;
    char path[1400];
    snprintf(path, sizeof path, "%s/%s", c->dir, name);
    if (mst_parse_load_cases(c, path, err, err_len)) goto out;
    name[0] = '\0';
    if (mst_get_string(root, "mission", 0, name, sizeof name, c->file, "top level", err, err_len)) goto out;
    if (name[0]) {
        snprintf(c->mission_file, sizeof c->mission_file, "%s/%s", c->dir, name);
        const int ex = mst_json_file_exists(c->mission_file, err, err_len);
        if (ex < 0) goto out;
        if (ex == 0) {
            mst_errf(err, err_len, "%s: mission: file %s not found", c->file, c->mission_file);
            goto out;
        }
    }
    name[0] = '\0';
    if (mst_get_string(root, "jig", 0, name, sizeof name, c->file, "top level", err, err_len)) goto out;
    if (name[0]) {
        snprintf(c->jig_file, sizeof c->jig_file, "%s/%s", c->dir, name);
        if (mst_parse_jig(c, err, err_len)) goto out;
    }
    ok = 1;
out:
    cJSON_Delete(root);
    if (!ok) {
        if (err && err[0] == '\0') mst_errf(err, err_len, "%s: out of memory", c->file);
        mst_case_free(&c);
        return NULL;
    }
    return c;
}

void mst_case_free(mst_case **c)
{
    if (!c || !*c) return;
    free((*c)->params);
    free((*c)->conns);
    free((*c)->lcs);
    free((*c)->mission_keys);
    free((*c)->mission_vals);
    free(*c);
    *c = NULL;
}

const char *mst_case_dir(const mst_case *c) { return c->dir; }
size_t mst_case_n_load_cases(const mst_case *c) { return c->n_lcs; }
const mst_load_case *mst_case_load_case(const mst_case *c, size_t i) { return i < c->n_lcs ? &c->lcs[i] : NULL; }
const char *mst_case_file(const mst_case *c) { return c->file; }

const char *mst_case_fmu_file(const mst_case *c, const char *role)
{
    int r = mst_role_index(role);
    return r >= 0 && c->fmu[r][0] ? c->fmu[r] : NULL;
}

const mst_case_settings *mst_case_get_settings(const mst_case *c) { return &c->set; }
size_t mst_case_n_params(const mst_case *c) { return c->n_params; }
const mst_case_param *mst_case_param_at(const mst_case *c, size_t i) { return i < c->n_params ? &c->params[i] : NULL; }
size_t mst_case_n_connections(const mst_case *c) { return c->n_conns; }
const mst_case_connection *mst_case_connection_at(const mst_case *c, size_t i)
{
    return i < c->n_conns ? &c->conns[i] : NULL;
}
const char *mst_case_mission_file(const mst_case *c) { return c->mission_file[0] ? c->mission_file : NULL; }

int mst_case_mission_setting(const mst_case *c, const char *key, double *v)
{
    const char *p = c->mission_keys;
    for (size_t i = 0; i < c->n_mission; ++i, p += strlen(p) + 1)
        if (strcmp(p, key) == 0) {
            *v = c->mission_vals[i];
            return 0;
        }
    return -1;
}

int mst_case_jig(const mst_case *c, double jig[3])
{
    if (!c->has_jig) return 0;
    memcpy(jig, c->jig, sizeof c->jig);
    return 1;
}

const char *mst_case_jig_file(const mst_case *c) { return c->jig_file[0] ? c->jig_file : NULL; }
double mst_case_mtow(const mst_case *c) { return c->mtow; }
double mst_case_owe(const mst_case *c) { return c->owe; }

