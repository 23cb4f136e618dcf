/* mst_design_file.c: design.json's structural variables set on the Structure unit. */
#include "mst_design_file.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2_types.h"
#include "mst_case.h"

static char *read_all(const char *path, char *err, size_t err_len)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, err_len, "%s: cannot open: %s", path, strerror(errno));
        return NULL;
    }
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    while (buf) {
        n += fread(buf + n, 1, cap - n - 1, f);
        if (n < cap - 1)
            break;
        char *b = realloc(buf, cap *= 2);
        if (!b) {
            free(buf);
            buf = NULL;
        } else
            buf = b;
    }
    int bad = ferror(f);
    fclose(f);
    if (!buf || bad) {
        free(buf);
        snprintf(err, err_len, "%s: cannot read", path);
        return NULL;
    }
    buf[n] = '\0';
    return buf;
}

int mst_design_file_apply(mst_system *s, const char *path, char *err, size_t err_len)
{
    char *text = read_all(path, err, err_len);
    if (!text)
        return -1;
    cJSON *root = cJSON_Parse(text);
    free(text);
    if (!root || !cJSON_IsObject(root)) {
        snprintf(err, err_len, "%s: not a JSON object", path);
        cJSON_Delete(root);
        return -1;
    }
    const cJSON *st = cJSON_GetObjectItemCaseSensitive(root, "structure");
    mst_fmu *f = mst_system_unit(s, MST_ROLE_STRUCTURE);
    int n = 0, rc = 0;
    if (!cJSON_IsObject(st)) {
        snprintf(err, err_len, "%s: no \"structure\" object (the structural design variables by name)", path);
        rc = -1;
    } else if (!f) {
        snprintf(err, err_len, "%s: the case has no structure unit to apply the design to", path);
        rc = -1;
    }
    /* every member checked before any is set: a bad file changes nothing */
    for (const cJSON *it = rc == 0 ? st->child : NULL; it && rc == 0; it = it->next) {
        unsigned vr;
        mst_type type;
        if (it->string[0] == '_')
            continue;
        if (!cJSON_IsNumber(it) || !isfinite(it->valuedouble)) {
            snprintf(err, err_len, "%s: structure.%s: must be a finite number", path, it->string);
            rc = -1;
        } else if (mst_fmu_vr(f, it->string, &vr, &type) != 0) {
            snprintf(err, err_len, "%s: structure.%s: Structure has no such variable", path, it->string);
            rc = -1;
        }
    }
    for (const cJSON *it = rc == 0 ? st->child : NULL; it && rc == 0; it = it->next) {
        if (it->string[0] == '_')
            continue;
        if (mst_fmu_set_by_name(f, it->string, it->valuedouble) > fmi2Warning) {
            snprintf(err, err_len, "%s: structure.%s: Structure refused %.17g (outside its bounds?)", path, it->string,
                     it->valuedouble);
            rc = -1;
        } else
            ++n;
    }
    cJSON_Delete(root);
    return rc == 0 ? n : -1;
}
