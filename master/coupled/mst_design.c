/* mst_design.c: design.json read (checked against Structure's declared bounds) and written exactly (cJSON). */
#include "mst_design.h"

#include "mst_json.h"
#include "mst_mission_design.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

cJSON *mst_json_exact_number(double v)
{
    char b[40];
    if (!isfinite(v)) return cJSON_CreateNull();
    snprintf(b, sizeof b, "%.17g", v);
    return cJSON_CreateRaw(b);
}

int mst_design_apply_file(mst_system *s, const char *path, char *err, size_t err_len)
{
    char *text = mst_json_read_text(path, NULL, err, err_len); /* regular files only, bounded */
    if (!text) return -1;
    cJSON *root = cJSON_Parse(text);
    free(text);
    int rc = -1;
    mst_fmu *st = mst_system_unit(s, MST_ROLE_STRUCTURE);
    const cJSON *ver = root ? cJSON_GetObjectItemCaseSensitive(root, "aerocosim_design") : NULL;
    const cJSON *sec = root ? cJSON_GetObjectItemCaseSensitive(root, "structure") : NULL, *e;
    if (!root) {
        snprintf(err, err_len, "design %s: not valid JSON (near \"%.20s\")", path,
                 cJSON_GetErrorPtr() ? cJSON_GetErrorPtr() : "");
        goto out;
    }
    if (!cJSON_IsNumber(ver) || ver->valueint != 1) {
        snprintf(err, err_len, "design %s: field \"aerocosim_design\" must be 1 (the format version)", path);
        goto out;
    }
    if (!cJSON_IsObject(sec)) {
        snprintf(err, err_len, "design %s: field \"structure\" must be an object of Structure inputs", path);
        goto out;
    }
    cJSON_ArrayForEach(e, root)
    {
        if (strcmp(e->string, "aerocosim_design") && strcmp(e->string, "structure") && strcmp(e->string, "mission") &&
            strcmp(e->string, "info")) {
            snprintf(err, err_len, "design %s: unknown field \"%s\" (expected aerocosim_design, structure, mission, info)",
                     path, e->string);
            goto out;
        }
    }
    if (!st) {
        snprintf(err, err_len, "design %s: the case has no structure unit to apply it to", path);
        goto out;
    }
    const mst_md *md = mst_fmu_md(st);
    cJSON_ArrayForEach(e, sec)
    {
        const mst_var *v = NULL;
        for (size_t i = 0; i < md->n_vars && !v; ++i)
            if (strcmp(md->vars[i].name, e->string) == 0) v = &md->vars[i];
        if (!v || v->causality != MST_INPUT || v->type != MST_REAL) {
            snprintf(err, err_len, "design %s: structure.%s: not a Real input of %s", path, e->string,
                     mst_fmu_path(st));
            goto out;
        }
        if (!cJSON_IsNumber(e) || !isfinite(e->valuedouble)) {
            snprintf(err, err_len, "design %s: structure.%s: value must be a finite number", path, e->string);
            goto out;
        }
        const double x = e->valuedouble;
        if ((v->has_min && x < v->min) || (v->has_max && x > v->max)) {
            snprintf(err, err_len, "design %s: structure.%s: value %.9g outside the declared range [%.9g, %.9g]%s%s", path,
                     e->string, x, v->has_min ? v->min : -INFINITY, v->has_max ? v->max : INFINITY,
                     v->unit ? " " : "", v->unit ? v->unit : "");
            goto out;
        }
        if (mst_fmu_set_real(st, &v->vr, 1, &x) >= 3) {
            snprintf(err, err_len, "design %s: structure.%s: the unit refused the value %.9g", path, e->string, x);
            goto out;
        }
    }
    rc = 0;
out:
    cJSON_Delete(root);
    return rc;
}

int mst_design_apply_mission_file(const char *path, mst_mission_program *prog, int *n_set, char *err, size_t err_len)
{
    *n_set = 0;
    char *text = mst_json_read_text(path, NULL, err, err_len);
    if (!text) return -1;
    cJSON *root = cJSON_Parse(text);
    free(text);
    if (!root) {
        snprintf(err, err_len, "design %s: not valid JSON", path);
        return -1;
    }
    const cJSON *sec = cJSON_GetObjectItemCaseSensitive(root, "mission"), *e;
    int rc = -1;
    double v[MST_DMS_N_DESIGN], lo[MST_DMS_N_DESIGN], up[MST_DMS_N_DESIGN];
    if (!sec) {
        rc = 0; /* a structure-only design: the program stays as the case has it */
        goto out;
    }
    if (!cJSON_IsObject(sec)) {
        snprintf(err, err_len, "design %s: field \"mission\" must be an object of mission design variables", path);
        goto out;
    }
    if (mst_mission_design_get(prog, v, err, err_len)) goto out;
    mst_mission_design_bounds(prog, lo, up); /* of the case's program, before any value of the file */
    cJSON_ArrayForEach(e, sec)
    {
        int k = 0;
        while (k < MST_DMS_N_DESIGN && strcmp(mst_dms_design_name[k], e->string)) ++k;
        if (k == MST_DMS_N_DESIGN) {
            snprintf(err, err_len, "design %s: mission.%s: not a mission design variable (initial_fuel, "
                     "thrust_setting_2.4, ..., cruise_length_3.3)", path, e->string);
            goto out;
        }
        if (!cJSON_IsNumber(e) || !isfinite(e->valuedouble) || e->valuedouble < lo[k] || e->valuedouble > up[k]) {
            char *given = cJSON_PrintUnformatted(e); /* the value as written (a string, an object, ...) */
            snprintf(err, err_len, "design %s: mission.%s: value %.40s must be a number in [%.9g, %.9g] (%s)", path,
                     e->string, given ? given : "?", lo[k], up[k], mst_mission_design_bound_reason(k));
            free(given);
            goto out;
        }
        v[k] = e->valuedouble;
        ++*n_set;
    }
    rc = mst_mission_design_set(prog, v, err, err_len);
out:
    cJSON_Delete(root);
    return rc;
}

int mst_design_write(const char *path, const char *const *names, const double *x, size_t n, const cJSON *info,
                     char *err, size_t err_len)
{
    return mst_design_write_mission(path, names, x, n, NULL, info, err, err_len);
}

int mst_design_write_mission(const char *path, const char *const *names, const double *x, size_t n,
                             const double *mission, const cJSON *info, char *err, size_t err_len)
{
    cJSON *root = cJSON_CreateObject(), *sec = cJSON_CreateObject();
    int bad = !root || !sec || !cJSON_AddNumberToObject(root, "aerocosim_design", 1);
    if (root && sec) cJSON_AddItemToObject(root, "structure", sec);
    else cJSON_Delete(sec);
    for (size_t k = 0; !bad && k < n; ++k) {
        cJSON *v = mst_json_exact_number(x[k]);
        if (!v) bad = 1;
        else cJSON_AddItemToObject(sec, names[k], v);
    }
    cJSON *ms = !bad && mission ? cJSON_AddObjectToObject(root, "mission") : NULL;
    if (mission && !ms) bad = 1;
    for (int k = 0; !bad && ms && k < MST_DMS_N_DESIGN; ++k) {
        cJSON *v = mst_json_exact_number(mission[k]);
        if (!v) bad = 1;
        else cJSON_AddItemToObject(ms, mst_dms_design_name[k], v);
    }
    if (!bad && info) {
        cJSON *dup = cJSON_Duplicate(info, 1);
        if (!dup) bad = 1;
        else cJSON_AddItemToObject(root, "info", dup);
    }
    char *text = bad ? NULL : cJSON_Print(root);
    cJSON_Delete(root);
    if (!text) {
        snprintf(err, err_len, "design %s: out of memory", path);
        return -1;
    }
    FILE *f = fopen(path, "w");
    int rc = (!f || fputs(text, f) < 0 || fputc('\n', f) == EOF) ? -1 : 0;
    if (f && fclose(f)) rc = -1;
    free(text);
    if (rc) snprintf(err, err_len, "design %s: cannot write: %s", path, strerror(errno));
    return rc;
}
