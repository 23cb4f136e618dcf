/* mst_design.c: design.json read (checked against Structure's declared bounds) and written exactly (cJSON). */
#include "mst_design.h"

#include "mst_json.h"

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
        if (strcmp(e->string, "aerocosim_design") && strcmp(e->string, "structure") && strcmp(e->string, "info")) {
            snprintf(err, err_len, "design %s: unknown field \"%s\" (expected aerocosim_design, structure, info)", path,
                     e->string);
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

int mst_design_write(const char *path, const char *const *names, const double *x, size_t n, const cJSON *info,
                     char *err, size_t err_len)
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
