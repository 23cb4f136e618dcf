/* mst_mission_program.c: mission.json parsed (units converted once, here) and applied to Mission.fmu. */
#include "mst_mission_program.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "atm.h"
#include "fmi2_types.h"
#include "mst_json.h"

typedef struct kind_map {
    const char *name;
    int kind;
    const char *k1, *k2; /* keys of c1, c2 (NULL: none) */
} kind_map;

static const kind_map kinds[] = {
    {"weight_fraction", 1, "wf", NULL},
    {"acceleration", 2, "climb_rate_m_s", "thrust_setting"},
    {"deceleration", 2, "climb_rate_m_s", "thrust_setting"},
    {"climb_cas", 3, "cas_kt", "thrust_setting"},
    {"descent_cas", 3, "cas_kt", "thrust_setting"},
    {"climb_mach", 4, "mach", "thrust_setting"},
    {"descent_mach", 4, "mach", "thrust_setting"},
    {"cruise", 5, "climb_rate_m_s", "mach"},
    {"climb_rate_mach", 6, "climb_rate_m_s", "mach"},
};

typedef struct event_map {
    const char *key;
    int event;
    double scale; /* to SI */
} event_map;

static const event_map events[] = {
    {"fl", 1, 100.0 * ATM_FT},   {"delta_fl", 2, 100.0 * ATM_FT}, {"cas_kt", 3, ATM_KT},   {"mach", 4, 1.0},
    {"fuel_ratio", 5, 1.0},      {"distance_km", 6, 1000.0},      {"time_s", 7, 1.0},
};

/* value of a constant key converted to SI */
static double to_si(const char *key, double v)
{
    return strcmp(key, "cas_kt") == 0 ? v * ATM_KT : v;
}

static int check_range(const char *file, int j, const char *id, const char *key, double v, char *err, size_t n)
{
    double lo = -INFINITY, hi = INFINITY;
    if (strcmp(key, "thrust_setting") == 0)
        lo = 0.0, hi = 1.0;
    else if (strcmp(key, "wf") == 0 || strcmp(key, "fuel_ratio") == 0)
        lo = 0.5, hi = 1.0;
    else if (strcmp(key, "mach") == 0)
        lo = 0.05, hi = 0.95;
    else if (strcmp(key, "cas_kt") == 0)
        lo = 50.0, hi = 500.0;
    else if (strcmp(key, "climb_rate_m_s") == 0)
        lo = -30.0, hi = 30.0;
    else if (strcmp(key, "fl") == 0)
        lo = 0.0, hi = 500.0;
    else if (strcmp(key, "delta_fl") == 0)
        lo = -500.0, hi = 500.0;
    else if (strcmp(key, "distance_km") == 0 || strcmp(key, "time_s") == 0)
        lo = 0.0;
    if (!isfinite(v) || v < lo || v > hi) {
        snprintf(err, n, "%s: segments[%d] (%s): %s %g must be in [%g, %g]", file, j, id, key, v, lo, hi);
        return -1;
    }
    return 0;
}

static int get_num(const cJSON *o, const char *key, double *v)
{
    const cJSON *x = cJSON_GetObjectItemCaseSensitive(o, key);
    if (!cJSON_IsNumber(x))
        return -1;
    *v = x->valuedouble;
    return 0;
}

static int parse_segment(const char *file, int j, const cJSON *s, mst_mission_program *p, char *err, size_t n)
{
    const cJSON *id = cJSON_GetObjectItemCaseSensitive(s, "id"), *kind = cJSON_GetObjectItemCaseSensitive(s, "kind");
    if (!cJSON_IsObject(s) || !cJSON_IsString(id) || !cJSON_IsString(kind)) {
        snprintf(err, n, "%s: segments[%d]: needs a string \"id\" and \"kind\"", file, j);
        return -1;
    }
    char *endp = NULL;
    double idn = strtod(id->valuestring, &endp);
    if (endp == id->valuestring || *endp != '\0' || strlen(id->valuestring) >= sizeof p->id[0]) {
        snprintf(err, n, "%s: segments[%d]: id \"%s\" must be a number like \"2.4\"", file, j, id->valuestring);
        return -1;
    }
    (void)idn;
    snprintf(p->id[j], sizeof p->id[j], "%s", id->valuestring);
    const kind_map *km = NULL;
    for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; ++k)
        if (strcmp(kind->valuestring, kinds[k].name) == 0)
            km = &kinds[k];
    if (!km) {
        snprintf(err, n, "%s: segments[%d] (%s): unknown kind \"%s\"", file, j, p->id[j], kind->valuestring);
        return -1;
    }
    p->kind[j] = km->kind;
    p->c1[j] = p->c2[j] = 0.0;
    const char *keys[2] = {km->k1, km->k2};
    double *dst[2] = {&p->c1[j], &p->c2[j]};
    for (int k = 0; k < 2; ++k) {
        if (!keys[k])
            continue;
        double v;
        if (get_num(s, keys[k], &v) != 0) {
            snprintf(err, n, "%s: segments[%d] (%s): kind %s needs a number \"%s\"", file, j, p->id[j], km->name,
                     keys[k]);
            return -1;
        }
        if (check_range(file, j, p->id[j], keys[k], v, err, n) != 0)
            return -1;
        *dst[k] = to_si(keys[k], v);
    }
    if (km->kind == 5 && p->c1[j] != 0.0) {
        snprintf(err, n, "%s: segments[%d] (%s): cruise climb_rate_m_s %g must be 0", file, j, p->id[j], p->c1[j]);
        return -1;
    }
    /* every other key must be known */
    for (const cJSON *it = s->child; it; it = it->next) {
        const char *k = it->string;
        if (k[0] == '_' || !strcmp(k, "id") || !strcmp(k, "kind") || !strcmp(k, "end") ||
            (km->k1 && !strcmp(k, km->k1)) || (km->k2 && !strcmp(k, km->k2)))
            continue;
        snprintf(err, n, "%s: segments[%d] (%s): unknown key \"%s\" for kind %s", file, j, p->id[j], k, km->name);
        return -1;
    }
    const cJSON *end = cJSON_GetObjectItemCaseSensitive(s, "end");
    int n_ev = 0;
    if (cJSON_IsObject(end))
        for (const cJSON *it = end->child; it; it = it->next) {
            if (it->string[0] == '_')
                continue;
            const event_map *em = NULL;
            for (size_t k = 0; k < sizeof events / sizeof events[0]; ++k)
                if (strcmp(it->string, events[k].key) == 0)
                    em = &events[k];
            if (!em || !cJSON_IsNumber(it)) {
                snprintf(err, n, "%s: segments[%d] (%s): end: unknown event \"%s\" (or not a number)", file, j,
                         p->id[j], it->string);
                return -1;
            }
            if (check_range(file, j, p->id[j], it->string, it->valuedouble, err, n) != 0)
                return -1;
            p->event[j] = em->event;
            p->end_value[j] = it->valuedouble * em->scale;
            ++n_ev;
        }
    if (n_ev != 1) {
        snprintf(err, n, "%s: segments[%d] (%s): \"end\" must hold exactly one event (found %d)", file, j, p->id[j],
                 n_ev);
        return -1;
    }
    return 0;
}

int mst_mission_program_set_reserve(mst_mission_program *p, double reserve)
{
    if (reserve > 0.0) {
        p->has_min_landing_fuel = 1;
        p->min_landing_fuel = reserve;
    }
    return 0;
}

int mst_mission_program_load(const char *path, mst_mission_program *p, char *err, size_t err_len)
{
    memset(p, 0, sizeof *p);
    /* the one JSON reader: regular files only, bounded, the error's line and column */
    cJSON *root = mst_json_load(path, err, err_len);
    int rc = -1;
    if (!root)
        return -1;
    for (const cJSON *it = root->child; it; it = it->next)
        if (it->string[0] != '_' && strcmp(it->string, "segments") && strcmp(it->string, "start") &&
            strcmp(it->string, "sample_points")) {
            snprintf(err, err_len, "%s: unknown key \"%s\"", path, it->string);
            goto out;
        }
    const cJSON *segs = cJSON_GetObjectItemCaseSensitive(root, "segments");
    int n = cJSON_IsArray(segs) ? cJSON_GetArraySize(segs) : 0;
    if (n < 1 || n > MST_MISSION_MAX_SEG) {
        snprintf(err, err_len, "%s: segments: %d segments, must be 1..%d", path, n, MST_MISSION_MAX_SEG);
        goto out;
    }
    p->n_seg = n;
    for (int j = 0; j < n; ++j)
        if (parse_segment(path, j, cJSON_GetArrayItem(segs, j), p, err, err_len) != 0)
            goto out;
    const cJSON *st = cJSON_GetObjectItemCaseSensitive(root, "start");
    static const char *const start_keys[] = {"payload_kg", "tow_kg", "fuel_kg", "min_landing_fuel_kg", NULL},
                             *const sp_keys[] = {"n", NULL};
    if (cJSON_IsObject(st) && mst_json_check_keys(st, start_keys, path, "start", err, err_len))
        goto out;
    if (!cJSON_IsObject(st) || get_num(st, "payload_kg", &p->payload) || get_num(st, "tow_kg", &p->tow)) {
        snprintf(err, err_len, "%s: start: needs numbers payload_kg and tow_kg", path);
        goto out;
    }
    if (!(p->payload >= 0.0) || !(p->tow > p->payload)) {
        snprintf(err, err_len, "%s: start: payload_kg %g must be >= 0 and below tow_kg %g", path, p->payload, p->tow);
        goto out;
    }
    p->has_fuel0 = cJSON_GetObjectItemCaseSensitive(st, "fuel_kg") != NULL;
    if (p->has_fuel0 && (get_num(st, "fuel_kg", &p->fuel0) || !(p->fuel0 > 0.0) || !(p->fuel0 < p->tow - p->payload))) {
        snprintf(err, err_len, "%s: start: fuel_kg %g must be a number in (0, tow_kg - payload_kg = %g)", path,
                 p->has_fuel0 ? p->fuel0 : NAN, p->tow - p->payload);
        goto out;
    }
    p->has_min_landing_fuel = cJSON_GetObjectItemCaseSensitive(st, "min_landing_fuel_kg") != NULL;
    if (p->has_min_landing_fuel &&
        (get_num(st, "min_landing_fuel_kg", &p->min_landing_fuel) || !(p->min_landing_fuel >= 0.0) ||
         (p->has_fuel0 && !(p->min_landing_fuel < p->fuel0)))) {
        snprintf(err, err_len, "%s: start: min_landing_fuel_kg %g must be a number >= 0 (and below fuel_kg)", path,
                 p->min_landing_fuel);
        goto out;
    }
    const cJSON *sp = cJSON_GetObjectItemCaseSensitive(root, "sample_points");
    if (sp) {
        if (!cJSON_IsObject(sp) || mst_json_check_keys(sp, sp_keys, path, "sample_points", err, err_len)) {
            if (!cJSON_IsObject(sp))
                snprintf(err, err_len, "%s: sample_points: must be an object", path);
            goto out;
        }
        const cJSON *ns = cJSON_GetObjectItemCaseSensitive(sp, "n");
        int m = cJSON_IsArray(ns) ? cJSON_GetArraySize(ns) : -1;
        if (m < 0 || m > MST_MISSION_MAX_SAMPLE_SETS) {
            snprintf(err, err_len, "%s: sample_points.n: must be an array of at most %d counts", path,
                     MST_MISSION_MAX_SAMPLE_SETS);
            goto out;
        }
        for (int k = 0; k < m; ++k) {
            const cJSON *x = cJSON_GetArrayItem(ns, k);
            if (!cJSON_IsNumber(x) || x->valuedouble < 1 || x->valuedouble > 1000 ||
                x->valuedouble != floor(x->valuedouble)) {
                snprintf(err, err_len, "%s: sample_points.n[%d]: %g must be an integer in 1..1000", path, k,
                         cJSON_IsNumber(x) ? x->valuedouble : NAN);
                goto out;
            }
            p->n_samples[k] = (int)x->valuedouble;
        }
        p->n_sample_sets = m;
    }
    rc = 0;
out:
    cJSON_Delete(root);
    return rc;
}

int mst_mission_program_apply(mst_fmu *f, const mst_mission_program *p, char *err, size_t err_len)
{
    char name[64];
    int st = mst_fmu_set_by_name(f, "n_seg", p->n_seg);
    if (st > fmi2Warning) {
        snprintf(err, err_len, "mission: Mission refused n_seg = %d", p->n_seg);
        return -1;
    }
    for (int j = 0; j < p->n_seg; ++j) {
        const char *field[6] = {"id", "kind", "event", "c1", "c2", "end_value"};
        double v[6] = {strtod(p->id[j], NULL), p->kind[j], p->event[j], p->c1[j], p->c2[j], p->end_value[j]};
        for (int k = 0; k < 6; ++k) {
            snprintf(name, sizeof name, "seg[%d].%s", j + 1, field[k]);
            if (mst_fmu_set_by_name(f, name, v[k]) > fmi2Warning) {
                snprintf(err, err_len, "mission: segment %s: Mission refused %s = %g", p->id[j], name, v[k]);
                return -1;
            }
        }
    }
    if (mst_fmu_set_by_name(f, "m_payload", p->payload) > fmi2Warning) {
        snprintf(err, err_len, "mission: Mission refused m_payload = %g kg", p->payload);
        return -1;
    }
    return 0;
}

/* [*b, *e) of the value of the top-level key "start" in the JSON text t (strings skipped), or -1. */
static int find_start_value(const char *t, size_t *b, size_t *e)
{
    int depth = 0, want_value = 0;
    for (size_t i = 0; t[i]; ++i) {
        const char ch = t[i];
        if (ch == '"') {
            size_t j = i + 1;
            while (t[j] && t[j] != '"')
                j += t[j] == '\\' && t[j + 1] ? 2 : 1;
            if (!t[j])
                return -1;
            if (depth == 1 && j - i - 1 == 5 && strncmp(t + i + 1, "start", 5) == 0) {
                size_t k = j + 1;
                while (t[k] == ' ' || t[k] == '\t' || t[k] == '\n' || t[k] == '\r')
                    ++k;
                if (t[k] == ':')
                    want_value = 1;
            }
            i = j;
        } else if (ch == '{' || ch == '[') {
            if (want_value && depth == 1 && ch == '{') {
                *b = i;
                want_value = 0;
                ++depth;
                /* the matching brace */
                for (size_t k = i + 1; t[k]; ++k) {
                    if (t[k] == '"') {
                        ++k;
                        while (t[k] && t[k] != '"')
                            k += t[k] == '\\' && t[k + 1] ? 2 : 1;
                        if (!t[k])
                            return -1;
                    } else if (t[k] == '{' || t[k] == '[')
                        ++depth;
                    else if ((t[k] == '}' || t[k] == ']') && --depth == 1) {
                        *e = k + 1;
                        return 0;
                    }
                }
                return -1;
            }
            ++depth;
        } else if (ch == '}' || ch == ']')
            --depth;
    }
    return -1;
}

int mst_mission_program_write_start(const char *path, const mst_mission_program *p, const char *doc, char *err,
                                    size_t err_len)
{
    char *t = mst_json_read_text(path, NULL, err, err_len);
    if (!t)
        return -1;
    size_t b = 0, e = 0;
    if (find_start_value(t, &b, &e) != 0) {
        snprintf(err, err_len, "%s: no top-level \"start\" object to rewrite", path);
        free(t);
        return -1;
    }
    cJSON *d = cJSON_CreateString(doc ? doc : "");
    char *doc_json = d ? cJSON_PrintUnformatted(d) : NULL;
    cJSON_Delete(d);
    char tmp[4200];
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    FILE *f = doc_json ? fopen(tmp, "wb") : NULL;
    if (!f) {
        snprintf(err, err_len, "%s: cannot write", tmp);
        free(doc_json);
        free(t);
        return -1;
    }
    /* %.17g: the values read back bit for bit */
    fprintf(f, "%.*s{\"_doc\": %s,\n            \"payload_kg\": %.17g, \"tow_kg\": %.17g", (int)b, t, doc_json, p->payload,
            p->tow);
    if (p->has_fuel0)
        fprintf(f, ", \"fuel_kg\": %.17g", p->fuel0);
    if (p->has_min_landing_fuel)
        fprintf(f, ", \"min_landing_fuel_kg\": %.17g", p->min_landing_fuel);
    fprintf(f, "}%s", t + e);
    free(doc_json);
    free(t);
    if (fclose(f) != 0 || rename(tmp, path) != 0) {
        snprintf(err, err_len, "%s: cannot write", path);
        remove(tmp);
        return -1;
    }
    return 0;
}
