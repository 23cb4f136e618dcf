/* opt_checkpoint.c: the optimiser's checkpoint as JSON (cJSON), written through a temporary file + rename. */
#include "opt_checkpoint.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "mst_design.h"

static cJSON *opt_ck_array(const double *v, int n)
{
    cJSON *a = cJSON_CreateArray();
    for (int i = 0; a && i < n; ++i) {
        cJSON *e = mst_json_exact_number(v[i]);
        if (!e) {
            cJSON_Delete(a);
            return NULL;
        }
        cJSON_AddItemToArray(a, e);
    }
    return a;
}

int opt_checkpoint_write(const char *path, const opt_checkpoint *c, char *err, size_t err_len)
{
    cJSON *root = cJSON_CreateObject();
    int bad = !root;
    if (!bad) {
        bad |= !cJSON_AddNumberToObject(root, "n", c->n);
        bad |= !cJSON_AddNumberToObject(root, "iter", c->iter);
        cJSON *mu = mst_json_exact_number(c->mu);
        bad |= !mu;
        if (mu) cJSON_AddItemToObject(root, "mu", mu);
        bad |= !cJSON_AddNumberToObject(root, "n_extra", c->n_extra);
        cJSON *x = opt_ck_array(c->x, c->n), *h = cJSON_CreateArray();
        bad |= !x || !h;
        if (x) cJSON_AddItemToObject(root, "x", x);
        if (h) cJSON_AddItemToObject(root, "history", h);
        if (c->best_x && c->best_iter >= 0) {
            cJSON *b = opt_ck_array(c->best_x, c->n);
            bad |= !b || !cJSON_AddNumberToObject(root, "best_iter", c->best_iter);
            if (b) cJSON_AddItemToObject(root, "best_x", b);
        }
        for (int k = 0; !bad && k < c->n_hist; ++k) {
            const opt_iter *it = &c->hist[k];
            double row[8 + OPT_MAX_EXTRA] = {it->iter, it->alg_mod, it->f, it->inf_pr, it->inf_du, it->mu, it->time, it->viol};
            for (int e = 0; e < c->n_extra; ++e) row[8 + e] = it->extra[e];
            cJSON *r = opt_ck_array(row, 8 + c->n_extra);
            if (!r)
                bad = 1;
            else
                cJSON_AddItemToArray(h, r);
        }
    }
    char *text = bad ? NULL : cJSON_PrintUnformatted(root);
    cJSON_Delete(root);
    if (!text) {
        snprintf(err, err_len, "checkpoint %s: out of memory", path);
        return -1;
    }
    char tmp[4200];
    snprintf(tmp, sizeof tmp, "%s.tmp-%ld", path, (long)getpid());
    FILE *f = fopen(tmp, "w");
    int rc = 0;
    if (!f || fputs(text, f) < 0 || fflush(f) || fsync(fileno(f))) rc = -1;
    if (f && fclose(f)) rc = -1;
    free(text);
    if (rc || rename(tmp, path)) {
        snprintf(err, err_len, "checkpoint %s: cannot write: %s", path, strerror(errno));
        unlink(tmp);
        return -1;
    }
    return 0;
}

/* The numbers of a JSON array into v[0..n-1]; -1 unless it is an array of exactly n finite numbers (or
 * nulls, read as NaN, where allow_null). */
static int opt_ck_numbers(const cJSON *a, double *v, int n, int allow_null)
{
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) != n) return -1;
    int i = 0;
    const cJSON *e;
    cJSON_ArrayForEach(e, a)
    {
        if (allow_null && cJSON_IsNull(e)) {
            v[i++] = NAN;
            continue;
        }
        if (!cJSON_IsNumber(e) || !isfinite(e->valuedouble)) return -1;
        v[i++] = e->valuedouble;
    }
    return 0;
}

int opt_checkpoint_read(const char *path, opt_checkpoint *c, char *err, size_t err_len)
{
    memset(c, 0, sizeof *c);
    c->best_iter = -1;
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, err_len, "checkpoint %s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *text = len >= 0 ? malloc((size_t)len + 1) : NULL;
    if (!text || fread(text, 1, (size_t)len, f) != (size_t)len) {
        fclose(f);
        free(text);
        snprintf(err, err_len, "checkpoint %s: cannot read", path);
        return -1;
    }
    fclose(f);
    text[len] = '\0';
    cJSON *root = cJSON_Parse(text);
    free(text);
    const char *field = "(not JSON)";
    if (!root) goto bad;
    const cJSON *n = cJSON_GetObjectItemCaseSensitive(root, "n"), *it = cJSON_GetObjectItemCaseSensitive(root, "iter"),
                *mu = cJSON_GetObjectItemCaseSensitive(root, "mu"),
                *ne = cJSON_GetObjectItemCaseSensitive(root, "n_extra"),
                *x = cJSON_GetObjectItemCaseSensitive(root, "x"), *h = cJSON_GetObjectItemCaseSensitive(root, "history");
    field = "n";
    if (!cJSON_IsNumber(n) || n->valueint < 1) goto bad;
    field = "iter";
    if (!cJSON_IsNumber(it) || it->valueint < 0) goto bad;
    field = "mu";
    if (!cJSON_IsNumber(mu) || !(mu->valuedouble > 0)) goto bad;
    field = "n_extra";
    if (!cJSON_IsNumber(ne) || ne->valueint < 0 || ne->valueint > OPT_MAX_EXTRA) goto bad;
    c->n = n->valueint;
    c->iter = it->valueint;
    c->mu = mu->valuedouble;
    c->n_extra = ne->valueint;
    field = "x";
    c->x = malloc((size_t)c->n * sizeof *c->x);
    if (!c->x || opt_ck_numbers(x, c->x, c->n, 0)) goto bad;
    field = "history";
    if (!cJSON_IsArray(h) || cJSON_GetArraySize(h) != c->iter + 1) goto bad;
    c->n_hist = cJSON_GetArraySize(h);
    c->hist = calloc((size_t)c->n_hist, sizeof *c->hist);
    if (!c->hist) goto bad;
    int k = 0;
    const cJSON *r;
    cJSON_ArrayForEach(r, h)
    {
        double row[8 + OPT_MAX_EXTRA];
        if (opt_ck_numbers(r, row, 8 + c->n_extra, 1) || (int)row[0] != k || !isfinite(row[2])) goto bad;
        opt_iter *o = &c->hist[k++];
        o->iter = (int)row[0];
        o->alg_mod = (int)row[1];
        o->f = row[2];
        o->inf_pr = row[3];
        o->inf_du = row[4];
        o->mu = row[5];
        o->time = row[6];
        o->viol = row[7];
        for (int e = 0; e < c->n_extra; ++e) o->extra[e] = row[8 + e];
    }
    const cJSON *bi = cJSON_GetObjectItemCaseSensitive(root, "best_iter"), *bx = cJSON_GetObjectItemCaseSensitive(root, "best_x");
    if (bi || bx) { /* optional: both or neither */
        field = "best_iter";
        if (!cJSON_IsNumber(bi) || bi->valueint < 0 || bi->valueint > c->iter) goto bad;
        field = "best_x";
        c->best_x = malloc((size_t)c->n * sizeof *c->best_x);
        if (!c->best_x || opt_ck_numbers(bx, c->best_x, c->n, 0)) goto bad;
        c->best_iter = bi->valueint;
    }
    cJSON_Delete(root);
    return 0;
bad:
    snprintf(err, err_len, "checkpoint %s: field \"%s\" missing or invalid (expected n, iter, mu, n_extra, x[n], "
             "history[iter + 1] rows of iter, alg_mod, f, inf_pr, inf_du, mu, time, viol and the extras)", path, field);
    cJSON_Delete(root);
    opt_checkpoint_free(c);
    return -1;
}

void opt_checkpoint_free(opt_checkpoint *c)
{
    free(c->x);
    free(c->hist);
    free(c->best_x);
    c->x = NULL;
    c->hist = NULL;
    c->best_x = NULL;
    c->best_iter = -1;
    c->n = c->n_hist = 0;
}
