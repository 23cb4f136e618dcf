/* mst_deriv_samples.c: sampled objectives and Breguet range at fixed sample states with their adjoint
 * gradients; the state file (equations and choices in mst_deriv_samples.h). */
#include "mst_deriv_samples.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mst_deriv_loads.h"

#define DS_G0 9.80665 /* m/s^2, standard gravity (the Breguet range of mst_mission_samples.c) */

/* mst_mission_samples' aerodynamic analysis, recording each point's state before analysing it. */
typedef struct ds_record {
    mst_mission_coupled *mc;
    mst_deriv_samples *smp;
    int k;
} ds_record;

static int ds_record_aero(void *user, const mst_mission_point *p, mst_mission_aero *a, char *err, size_t err_len)
{
    ds_record *r = user;
    if (r->k < MST_DS_MAX) {
        mst_deriv_sample_state *q = &r->smp->p[r->k];
        q->fuel = p->fuel;
        q->altitude = p->altitude;
        q->mach = p->mach;
        q->gamma = p->gamma;
        q->accel = p->accel;
        q->nz = p->nz;
        q->thrust = p->thrust;
        q->tas = p->tas;
        q->tsfc = p->thrust > 0.0 ? p->fuel_flow / p->thrust : NAN;
    }
    ++r->k;
    return mst_mission_coupled_aero(r->mc, p, a, err, err_len);
}

int mst_deriv_samples_from_mission(const mst_mission_result *res, mst_mission_coupled *mc, int n,
                                   mst_deriv_samples *smp, char *err, size_t err_len)
{
    memset(smp, 0, sizeof *smp);
    if (n < 1 || n > MST_DS_MAX) {
        snprintf(err, err_len, "samples: n = %d outside 1..%d", n, MST_DS_MAX);
        return -1;
    }
    mst_mission_sample s[MST_DS_MAX];
    mst_mission_breguet b;
    ds_record r = {mc, smp, 0};
    if (mst_mission_samples(res, n, ds_record_aero, &r, s, &b, err, err_len)) return -1;
    smp->n = n;
    smp->payload = res->m_payload;
    smp->m_reserve = res->m_reserve;
    smp->m1 = b.m1;
    /* b.m2 = (OEM + payload + reserve) / WF_d (mst_mission_samples.h) */
    smp->wf_descent = (res->m_oem + res->m_payload + res->m_reserve) / b.m2;
    for (int i = 0; i < n; ++i) smp->p[i].dt = s[i].dt;
    return 0;
}

int mst_deriv_samples_eval(mst_system *s, const mst_deriv_samples *smp, const mst_point_settings *set, size_t n_x,
                           mst_deriv_samples_out *out, char *err, size_t err_len)
{
    const int grad = out->d_psi_drag || out->d_psi_ld || out->d_range;
    double *g_ld = NULL, *g_d = NULL, *owe_g = NULL, *g_mean = NULL; /* d psi_LD, d psi_D, d OWE, d (L/D)_mean */
    out->psi_drag = out->psi_ld = out->range = 0.0;
    memset(&out->counts, 0, sizeof out->counts);
    if (smp->n < 1 || smp->n > MST_DS_MAX) {
        snprintf(err, err_len, "samples: n = %d outside 1..%d", smp->n, MST_DS_MAX);
        return -1;
    }
    if (grad) {
        g_ld = calloc(n_x ? n_x : 1, sizeof *g_ld);
        g_d = calloc(n_x ? n_x : 1, sizeof *g_d);
        owe_g = calloc(n_x ? n_x : 1, sizeof *owe_g);
        g_mean = calloc(n_x ? n_x : 1, sizeof *g_mean);
        if (!g_ld || !g_d || !owe_g || !g_mean) {
            free(g_ld);
            free(g_d);
            free(owe_g);
            free(g_mean);
            snprintf(err, err_len, "samples: out of memory");
            return -1;
        }
    }
    int rc = -1;
    double ld_mean = 0.0, v = 0.0, tsfc = 0.0;
    for (int i = 0; i < smp->n; ++i) {
        const mst_deriv_sample_state *q = &smp->p[i];
        const mst_point_in in = {.mach = q->mach, .altitude = q->altitude, .gamma = q->gamma, .accel = q->accel,
                                 .nz = q->nz, .payload = smp->payload, .fuel = q->fuel, .thrust = q->thrust,
                                 .thrust_from_trim = 0};
        mst_point_out o;
        char e2[4096];
        if (mst_point_trim(s, &in, set, &o, e2, sizeof e2)) {
            snprintf(err, err_len, "samples: point %d (Mach %.3f, %.0f m, fuel %.0f kg): %s", i + 1, q->mach, q->altitude,
                     q->fuel, e2);
            goto out;
        }
        out->drag[i] = o.drag;
        out->lift[i] = o.lift;
        const double ld = o.lift / o.drag;
        out->psi_drag += o.drag * q->dt;
        out->psi_ld += ld * q->dt;
        ld_mean += ld / smp->n;
        v += q->tas / smp->n;
        tsfc += q->tsfc / smp->n;
        if (!grad) continue;
        mst_deriv_jac j;
        if (mst_deriv_jac_form(s, &in, n_x, 0, 0, &j, e2, sizeof e2)) {
            snprintf(err, err_len, "samples: point %d: %s", i + 1, e2);
            goto out;
        }
        double w_d[MST_DJ_Y_CRIT0] = {0}, w_ld[MST_DJ_Y_CRIT0] = {0};
        w_d[MST_DJ_Y_DRAG] = q->dt;
        w_ld[MST_DJ_Y_LIFT] = 1.0 / o.drag;
        w_ld[MST_DJ_Y_DRAG] = -o.lift / (o.drag * o.drag);
        double *gd = malloc(j.n_z * sizeof *gd), *gl = malloc(j.n_z * sizeof *gl);
        const int bad = !gd || !gl || mst_deriv_jac_adjoint(&j, w_d, gd) || mst_deriv_jac_adjoint(&j, w_ld, gl);
        if (!bad)
            for (size_t k = 0; k < n_x; ++k) {
                g_d[k] += gd[MST_DPT_N_IN + k];
                g_ld[k] += gl[MST_DPT_N_IN + k] * q->dt;
                g_mean[k] += gl[MST_DPT_N_IN + k] / smp->n;
            }
        out->counts.aero_dirders += j.counts.aero_dirders;
        out->counts.struct_dirders += j.counts.struct_dirders;
        out->counts.trim_dirders += j.counts.trim_dirders;
        out->counts.factorisations += j.counts.factorisations;
        out->counts.solves += j.counts.solves;
        free(gd);
        free(gl);
        mst_deriv_jac_free(&j);
        if (bad) {
            snprintf(err, err_len, "samples: point %d: the adjoint solve failed", i + 1);
            goto out;
        }
    }
    if (mst_deriv_owe(s, n_x, &out->owe, grad ? owe_g : NULL, err, err_len)) goto out;
    out->m2 = (out->owe + smp->payload + smp->m_reserve) / smp->wf_descent;
    if (!(tsfc > 0.0) || !(smp->m1 > out->m2)) {
        snprintf(err, err_len, "samples: Breguet range undefined (mean TSFC %g kg/(N s), m1 %.1f kg <= m2 %.1f kg)", tsfc,
                 smp->m1, out->m2);
        goto out;
    }
    const double lnm = log(smp->m1 / out->m2);
    out->range = v / (DS_G0 * tsfc) * ld_mean * lnm;
    if (grad) {
        for (size_t k = 0; k < n_x; ++k) {
            if (out->d_psi_drag) out->d_psi_drag[k] = g_d[k];
            if (out->d_psi_ld) out->d_psi_ld[k] = g_ld[k];
            if (out->d_range)
                out->d_range[k] = out->range * (g_mean[k] / ld_mean - owe_g[k] / smp->wf_descent / (out->m2 * lnm));
        }
    }
    rc = 0;
out:
    free(g_ld);
    free(g_d);
    free(owe_g);
    free(g_mean);
    return rc;
}

/* ---- state file ---- */

static const char *const ds_pfields[] = {"fuel_kg", "altitude_m", "mach", "gamma_rad", "accel_m_s2",
                                         "nz", "thrust_N", "dt_s", "tas_m_s", "tsfc_kg_N_s"};
#define DS_NPF (sizeof ds_pfields / sizeof ds_pfields[0])

static double *ds_pfield(mst_deriv_sample_state *q, size_t f)
{
    double *const a[DS_NPF] = {&q->fuel, &q->altitude, &q->mach, &q->gamma, &q->accel,
                               &q->nz,   &q->thrust,   &q->dt,   &q->tas,   &q->tsfc};
    return a[f];
}

int mst_deriv_samples_save(const mst_deriv_samples *smp, const char *path, char *err, size_t err_len)
{
    char tmp[4096];
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    FILE *f = fopen(tmp, "w");
    if (!f) {
        snprintf(err, err_len, "%s: cannot write", tmp);
        return -1;
    }
    fprintf(f, "{\n  \"_doc\": \"fixed cruise sample states for the sampled objectives (master/deriv/mst_deriv_samples.h)\",\n");
    fprintf(f, "  \"n\": %d,\n  \"payload_kg\": %.17g,\n  \"m1_kg\": %.17g,\n  \"wf_descent\": %.17g,\n  \"reserve_kg\": %.17g,\n",
            smp->n, smp->payload, smp->m1, smp->wf_descent, smp->m_reserve);
    fprintf(f, "  \"points\": [\n");
    for (int i = 0; i < smp->n; ++i) {
        mst_deriv_sample_state q = smp->p[i];
        fprintf(f, "    {");
        for (size_t k = 0; k < DS_NPF; ++k) fprintf(f, "%s\"%s\": %.17g", k ? ", " : "", ds_pfields[k], *ds_pfield(&q, k));
        fprintf(f, "}%s\n", i + 1 < smp->n ? "," : "");
    }
    fprintf(f, "  ]\n}\n");
    if (fclose(f) != 0 || rename(tmp, path) != 0) {
        remove(tmp);
        snprintf(err, err_len, "%s: writing failed", path);
        return -1;
    }
    return 0;
}

static int ds_num(const cJSON *o, const char *key, const char *path, const char *where, double *v, char *err,
                  size_t err_len)
{
    const cJSON *it = cJSON_GetObjectItemCaseSensitive(o, key);
    if (!cJSON_IsNumber(it) || !isfinite(it->valuedouble)) {
        char *txt = it ? cJSON_PrintUnformatted(it) : NULL;
        snprintf(err, err_len, "%s: %s%s: %s (a finite number expected)", path, where, key, txt ? txt : "missing");
        free(txt);
        return -1;
    }
    *v = it->valuedouble;
    return 0;
}

int mst_deriv_samples_load(const char *path, mst_deriv_samples *smp, char *err, size_t err_len)
{
    memset(smp, 0, sizeof *smp);
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, err_len, "%s: cannot open", path);
        return -1;
    }
    fseek(f, 0, SEEK_END);
    const long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *buf = n >= 0 ? malloc((size_t)n + 1) : NULL;
    const int ok = buf && fread(buf, 1, (size_t)n, f) == (size_t)n;
    fclose(f);
    if (!ok) {
        free(buf);
        snprintf(err, err_len, "%s: cannot read", path);
        return -1;
    }
    buf[n] = '\0';
    cJSON *root = cJSON_Parse(buf);
    free(buf);
    int rc = -1;
    double dn = 0;
    if (!cJSON_IsObject(root)) {
        snprintf(err, err_len, "%s: not a JSON object", path);
        goto out;
    }
    if (ds_num(root, "n", path, "", &dn, err, err_len) || ds_num(root, "payload_kg", path, "", &smp->payload, err, err_len) ||
        ds_num(root, "m1_kg", path, "", &smp->m1, err, err_len) ||
        ds_num(root, "wf_descent", path, "", &smp->wf_descent, err, err_len) ||
        ds_num(root, "reserve_kg", path, "", &smp->m_reserve, err, err_len))
        goto out;
    if (dn != floor(dn) || dn < 1 || dn > MST_DS_MAX) {
        snprintf(err, err_len, "%s: n: %g (an integer in 1..%d expected)", path, dn, MST_DS_MAX);
        goto out;
    }
    if (!(smp->wf_descent > 0.0) || !(smp->m1 > 0.0)) {
        snprintf(err, err_len, "%s: %s: %g (positive expected)", path, smp->m1 > 0.0 ? "wf_descent" : "m1_kg",
                 smp->m1 > 0.0 ? smp->wf_descent : smp->m1);
        goto out;
    }
    smp->n = (int)dn;
    const cJSON *pts = cJSON_GetObjectItemCaseSensitive(root, "points");
    if (!cJSON_IsArray(pts) || cJSON_GetArraySize(pts) != smp->n) {
        snprintf(err, err_len, "%s: points: %d entries, n says %d", path, cJSON_IsArray(pts) ? cJSON_GetArraySize(pts) : 0,
                 smp->n);
        goto out;
    }
    for (int i = 0; i < smp->n; ++i) {
        const cJSON *p = cJSON_GetArrayItem(pts, i);
        char where[64];
        snprintf(where, sizeof where, "points[%d].", i);
        for (size_t k = 0; k < DS_NPF; ++k)
            if (ds_num(p, ds_pfields[k], path, where, ds_pfield(&smp->p[i], k), err, err_len)) goto out;
        if (!(smp->p[i].dt > 0.0)) {
            snprintf(err, err_len, "%s: %sdt_s: %g (positive expected)", path, where, smp->p[i].dt);
            goto out;
        }
    }
    rc = 0;
out:
    cJSON_Delete(root);
    if (rc) memset(smp, 0, sizeof *smp);
    return rc;
}
