/* opt_aggregate.c: KS aggregates of the load cases' criteria and the rotation validity rows (equations,
 * sources and bounds: opt_aggregate.h). Dimensionless throughout (criteria are relative margins). */
#include "opt_aggregate.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const opt_con_names[OPT_CON_N] = {"patches", "patch-ks", "type-ks"};

const char *opt_con_mode_name(opt_con_mode m)
{
    return m >= 0 && m < OPT_CON_N ? opt_con_names[m] : "?";
}

int opt_con_mode_parse(const char *name, opt_con_mode *m)
{
    for (int k = 0; k < OPT_CON_N; ++k)
        if (strcmp(name, opt_con_names[k]) == 0) {
            *m = (opt_con_mode)k;
            return 0;
        }
    return -1;
}

/* criterion kind of i (0 von Mises, 1 panel, 2 stringer) and its first index */
static int opt_kind(int i)
{
    return i < OPT_NC_STRESS ? 0 : i < OPT_NC_STRESS + OPT_NC_PANEL ? 1 : 2;
}
static const int opt_kind_start[4] = {0, OPT_NC_STRESS, OPT_NC_STRESS + OPT_NC_PANEL, OPT_NC};

int opt_agg_init(opt_agg *a, opt_con_mode mode, int n_lc, double rho)
{
    memset(a, 0, sizeof *a);
    a->mode = mode;
    a->n_lc = n_lc;
    a->rho = rho;
    const int n_mem = n_lc * OPT_NC; /* every mode uses every criterion of every case once */
    /* no load case (the profile objective): no row */
    a->n_rows = n_lc <= 0 ? 0 : mode == OPT_CON_PATCHES ? n_mem : mode == OPT_CON_PATCH_KS ? OPT_NC : 3 * n_lc;
    const size_t n_alloc = n_mem > 0 ? (size_t)n_mem : 1;
    a->start = malloc((size_t)(a->n_rows + 1) * sizeof *a->start);
    a->mem_case = malloc(n_alloc * sizeof *a->mem_case);
    a->mem_crit = malloc(n_alloc * sizeof *a->mem_crit);
    a->w = malloc(n_alloc * sizeof *a->w);
    if (!a->start || !a->mem_case || !a->mem_crit || !a->w) {
        opt_agg_free(a);
        return -1;
    }
    int q = 0, r = 0;
    if (mode == OPT_CON_PATCH_KS)
        for (int i = 0; i < OPT_NC && n_lc > 0; ++i) {
            a->start[r++] = q;
            for (int k = 0; k < n_lc; ++k) a->mem_case[q] = k, a->mem_crit[q++] = i;
        }
    else
        for (int k = 0; k < n_lc; ++k)
            for (int i = 0; i < OPT_NC; ++i) {
                /* patches: a row per criterion; type-ks: a row at each kind's first patch */
                if (mode == OPT_CON_PATCHES || opt_kind_start[opt_kind(i)] == i) a->start[r++] = q;
                a->mem_case[q] = k, a->mem_crit[q++] = i;
            }
    a->start[r] = q;
    return 0;
}

void opt_agg_free(opt_agg *a)
{
    free(a->start);
    free(a->mem_case);
    free(a->mem_crit);
    free(a->w);
    memset(a, 0, sizeof *a);
}

double opt_ks(const double *v, int n, double rho, double *w)
{
    double vm = v[0];
    for (int j = 1; j < n; ++j) vm = fmax(vm, v[j]);
    double sum = 0.0;
    for (int j = 0; j < n; ++j) {
        const double e = exp(rho * (v[j] - vm)); /* <= 1: no overflow; w may be v (read before written) */
        sum += e;
        if (w) w[j] = e;
    }
    for (int j = 0; w && j < n; ++j) w[j] /= sum;
    return vm + log(sum) / rho;
}

void opt_agg_eval(opt_agg *a, const double *g, size_t stride, double *out)
{
    for (int r = 0; r < a->n_rows; ++r) {
        const int q0 = a->start[r], n = a->start[r + 1] - q0;
        double *v = a->w + q0; /* the members' values, replaced by their weights (opt_ks works in place) */
        for (int j = 0; j < n; ++j) v[j] = g[(size_t)a->mem_case[q0 + j] * stride + (size_t)a->mem_crit[q0 + j]];
        out[r] = n == 1 ? (v[0] = 1.0, g[(size_t)a->mem_case[q0] * stride + (size_t)a->mem_crit[q0]])
                        : opt_ks(v, n, a->rho, v);
    }
}

void opt_agg_jac(const opt_agg *a, int r, int only_case, const double *dg, size_t case_stride, size_t crit_stride,
                 size_t n_col, double *out)
{
    memset(out, 0, n_col * sizeof *out);
    for (int q = a->start[r]; q < a->start[r + 1]; ++q) {
        const double w = a->w[q];
        if (w == 0.0 || (only_case >= 0 && a->mem_case[q] != only_case)) continue; /* exp underflow: a member far below the row's maximum */
        const double *d = dg + (size_t)a->mem_case[q] * case_stride + (size_t)a->mem_crit[q];
        for (size_t c = 0; c < n_col; ++c) out[c] += w * d[crit_stride * c];
    }
}

void opt_agg_row_name(const opt_agg *a, int r, const char *const *ids, char *buf, size_t len)
{
    static const char *const kind[3] = {"g_stress", "g_panel", "g_stringer"};
    const int q = a->start[r], i = a->mem_crit[q], kd = opt_kind(i), off = i - opt_kind_start[kd],
              per = kd == 0 ? 8 : 6; /* walls per element: 8 for von Mises (6 panels + 2 webs), else 6 */
    if (a->mode == OPT_CON_PATCHES)
        snprintf(buf, len, "%s %s[%d,%d]", ids[a->mem_case[q]], kind[kd], off / per, off % per);
    else if (a->mode == OPT_CON_PATCH_KS)
        snprintf(buf, len, "%s[%d,%d] KS over %d load cases", kind[kd], off / per, off % per, a->n_lc);
    else
        snprintf(buf, len, "%s KS of %s", ids[a->mem_case[q]], kind[kd]);
}

double opt_rotation_row(const double *rot, int n_rot, double theta_max, double rho, double *drot)
{
    enum { MAX_ROT = 64 };
    double v[2 * MAX_ROT], w[2 * MAX_ROT];
    if (n_rot > MAX_ROT) n_rot = MAX_ROT; /* callers pass MST_DL_N_ROT = 60 */
    if (n_rot < 1) return -1.0;           /* no rotation: the limit is not approached */
    for (int q = 0; q < n_rot; ++q) {
        v[2 * q] = rot[q] / theta_max - 1.0;
        v[2 * q + 1] = -rot[q] / theta_max - 1.0;
    }
    const double ks = opt_ks(v, 2 * n_rot, rho, drot ? w : NULL);
    for (int q = 0; drot && q < n_rot; ++q) drot[q] = (w[2 * q] - w[2 * q + 1]) / theta_max;
    return ks;
}
