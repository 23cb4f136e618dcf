/* mst_study_design.c: a design's OWE, load-case criteria, 2.5 g span shape and fixed-profile mission. */
#include "mst_study_design.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "mst_case.h"
#include "mst_cmd_common.h"
#include "mst_deriv_jac.h"
#include "mst_deriv_mission.h"
#include "mst_design.h"
#include "mst_md.h"
#include "mst_mission_coupled.h"
#include "mst_payload.h"
#include "mst_point.h"
#include "mst_study_out.h"
#include "opt_svg_map.h"

/* Every per-patch criterion of every load case: the largest, where, and the 2.5 g case's span shape. */
/* 1 if id is in the comma-separated list (NULL: every id) */
static int selected(const char *list, const char *id)
{
    if (!list)
        return 1;
    size_t n = strlen(id);
    for (const char *p = list; (p = strstr(p, id)) != NULL; p += n)
        if ((p == list || p[-1] == ',') && (p[n] == ',' || p[n] == '\0'))
            return 1;
    return 0;
}

static int criteria(mst_system *s, const mst_case *c, const char *load_cases, mst_study_design *d, char *err,
                    size_t err_len)
{
    mst_fmu *st = mst_system_unit(s, MST_ROLE_STRUCTURE);
    const mst_md *md = mst_fmu_md(st);
    unsigned *vr = malloc((md->n_vars + 1) * sizeof *vr);
    size_t *idx = malloc((md->n_vars + 1) * sizeof *idx);
    double *g = malloc((md->n_vars + 1) * sizeof *g);
    int rc = (vr && idx && g) ? 0 : -1;
    size_t n = 0;
    for (size_t i = 0; rc == 0 && i < md->n_vars; ++i)
        if (md->vars[i].causality == MST_OUTPUT && strncmp(md->vars[i].name, "g_", 2) == 0 &&
            strchr(md->vars[i].name, '[')) {
            vr[n] = md->vars[i].vr;
            idx[n++] = i;
        }
    mst_point_settings set;
    mst_point_settings_from_case(c, &set);
    pf_aircraft ac;
    pf_a320(&ac);
    pf_stations sta;
    pf_wing_stations(&ac.wing, &sta);
    d->max_criterion = -INFINITY;
    d->lc_2g5[0] = '\0';
    for (size_t k = 0; rc == 0 && k < mst_case_n_load_cases(c); ++k) {
        const mst_load_case *l = mst_case_load_case(c, k);
        if (!selected(load_cases, l->id))
            continue;
        mst_point_in in;
        mst_point_in_load_case(l, &in);
        mst_point_out out;
        char e2[1024];
        if (mst_point_trim(s, &in, &set, &out, e2, sizeof e2) != 0 || !out.converged) {
            snprintf(err, err_len, "load case %s: %s", l->id, e2);
            rc = -1;
            break;
        }
        if (mst_fmu_get_real(st, vr, n, g) > 1) {
            snprintf(err, err_len, "load case %s: reading Structure's criteria failed", l->id);
            rc = -1;
            break;
        }
        for (size_t i = 0; i < n; ++i)
            if (g[i] > d->max_criterion) {
                d->max_criterion = g[i];
                snprintf(d->max_criterion_at, sizeof d->max_criterion_at, "%s %s", l->id, md->vars[idx[i]].name);
                for (char *q = d->max_criterion_at; *q; ++q)
                    if (*q == ',')
                        *q = ';'; /* a CSV field: "LC02 g_panel[3;1]" */
            }
        /* the span shape of the first steady 2.5 g manoeuvre (SPEC.md Table 3's sizing load factor) */
        if (!d->lc_2g5[0] && strcmp(l->kind, "manoeuvre") == 0 && fabs(l->nz - 2.5) < 1e-9) {
            snprintf(d->lc_2g5, sizeof d->lc_2g5, "%s", l->id);
            mst_fmu *aero = mst_system_unit(s, MST_ROLE_AERO);
            for (int i = 0; i < PF_N_ST && rc == 0; ++i) {
                char a[32], b[32];
                snprintf(a, sizeof a, "disp[%d].uz", i);
                snprintf(b, sizeof b, "disp[%d].ry", i);
                d->y[i] = sta.p[i][1];
                if (mst_fmu_get_by_name(aero, a, &d->uz[i]) > 1 || mst_fmu_get_by_name(aero, b, &d->ry[i]) > 1) {
                    snprintf(err, err_len, "load case %s: reading the station motions failed", l->id);
                    rc = -1;
                }
            }
        }
    }
    if (rc == 0 && (n == 0 || !isfinite(d->max_criterion))) {
        snprintf(err, err_len, "no per-patch criterion evaluated (Structure's g_*[...] outputs, load cases %s)",
                 load_cases ? load_cases : "all");
        rc = -1;
    }
    free(vr);
    free(idx);
    free(g);
    return rc;
}

static int write_result(const char *out, const char *case_dir, const mst_study_design *d, const mst_mission_result *res,
                        const double *xs, int nxs, char *err, size_t err_len)
{
    mst_study_out *o = mst_study_out_begin(out, case_dir, "study-design", err, err_len);
    if (!o)
        return -1;
    FILE *f = mst_study_out_open(o, "design.csv", err, err_len);
    int rc = f ? 0 : -1;
    if (f) {
        fprintf(f, "label,owe_kg,trip_fuel_kg,fuel0_kg,takeoff_kg,mtow_kg,landing_fuel_kg,reserve_kg,range_m,"
                   "block_time_s,max_criterion,max_criterion_at,feasible,seconds,lc_2g5\n");
        fprintf(f, "%s,%.9f,%.9f,%.9f,%.9f,%.6f,%.9f,%.9f,%.6f,%.6f,%.9e,%s,%d,%.3f,%s\n", d->label, d->owe, d->trip_fuel,
                d->fuel0, d->takeoff, d->mtow, d->landing_fuel, d->reserve, d->range, d->block_time, d->max_criterion,
                d->max_criterion_at, d->feasible, d->seconds, d->lc_2g5[0] ? d->lc_2g5 : "-");
        rc = mst_study_out_close(f, "design.csv", err, err_len);
    }
    if (rc == 0 && (f = mst_study_out_open(o, "stations.csv", err, err_len)) != NULL) {
        fprintf(f, "y_m,uz_m,ry_rad\n");
        for (int i = 0; i < PF_N_ST; ++i)
            fprintf(f, "%.9f,%.9e,%.9e\n", d->y[i], d->uz[i], d->ry[i]);
        rc = mst_study_out_close(f, "stations.csv", err, err_len);
    } else
        rc = -1;
    if (rc == 0 && (f = mst_study_out_open(o, "profile.csv", err, err_len)) != NULL) {
        fprintf(f, "distance_m,altitude_m,mach\n");
        for (size_t i = 0; i < res->n_rows; ++i)
            fprintf(f, "%.4f,%.4f,%.6f\n", res->rows[i].distance, res->rows[i].altitude, res->rows[i].mach);
        rc = mst_study_out_close(f, "profile.csv", err, err_len);
    } else
        rc = -1;
    if (rc == 0) { /* the design's thickness maps (the optimiser's own picture, for the initial design too) */
        char path[4200];
        rc = mst_study_out_path(o, "thickness.svg", path, sizeof path) != 0 ? -1
             : opt_svg_design_write(path, xs, nxs, err, err_len);
    }
    if (rc == 0 && d->mission_error[0]) {
        if ((f = mst_study_out_open(o, "mission_error.txt", err, err_len)) != NULL) {
            fprintf(f, "%s\n", d->mission_error);
            rc = mst_study_out_close(f, "mission_error.txt", err, err_len);
        } else
            rc = -1;
    }
    if (rc == 0)
        return mst_study_out_commit(&o, err, err_len);
    mst_study_out_abort(&o);
    return -1;
}

int mst_study_design_run(const char *case_dir, const char *fmu_dir, const char *design, const char *label,
                         const char *load_cases, mst_mission_scheme scheme, int steps, int own_profile, int verbose,
                         double reserve, const char *out, mst_study_design *d_out, double *t_grid_out, char *err,
                         size_t err_len)
{
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    mst_study_design d;
    memset(&d, 0, sizeof d);
    snprintf(d.label, sizeof d.label, "%s", label);
    mst_case *c = mst_case_load(case_dir, err, err_len);
    mst_system *s = NULL;
    mst_mission_program prog;
    mst_mission_result res;
    memset(&res, 0, sizeof res);
    int rc = -1;
    if (!c)
        return -1;
    mst_callbacks cb = {mst_cmd_log, &verbose, 0};
    if (!mst_case_mission_file(c)) {
        snprintf(err, err_len, "%s: the case names no mission file", mst_case_file(c));
        goto done;
    }
    if (mst_mission_program_load(mst_case_mission_file(c), &prog, err, err_len) != 0 ||
        mst_mission_program_set_reserve(&prog, reserve) || !(s = mst_system_open(c, fmu_dir, &cb, err, err_len)))
        goto done;
    /* the initial design's take-off fuel, then the design */
    mst_mission_coupled mc;
    if (mst_mission_coupled_prepare(s, &prog, &mc, err, err_len) != 0)
        goto done;
    d.fuel0 = mc.m_fuel0;
    /* The study's one grid: h = T_est / N of the initial design on the reference program, no split steps, the
     * grid every optimisation of the study flies (it passes the same T_est with --mission-t-est), so that a
     * re-flight reproduces its optimiser's mission and every row of both tables shares h. */
    double t_grid = 0.0;
    if (mst_mission_estimate_time(mc.mission, &cb, &t_grid, err, err_len) != 0)
        goto done;
    if (design && mst_design_apply_file(s, design, err, err_len) != 0)
        goto done;
    if (own_profile) { /* the design's own profile: its 12 mission variables, its take-off fuel */
        int n_set = 0;
        if (!design || mst_design_apply_mission_file(design, &prog, &n_set, err, err_len) != 0 ||
            n_set != MST_DMS_N_DESIGN) {
            if (design && n_set != MST_DMS_N_DESIGN)
                snprintf(err, err_len, "design %s: --own-profile needs the 12 mission variables (has %d)", design, n_set);
            else if (!design)
                snprintf(err, err_len, "--own-profile needs --design FILE with a \"mission\" section");
            goto done;
        }
        d.fuel0 = prog.fuel0;
    }
    if (mst_mission_coupled_prepare(s, &prog, &mc, err, err_len) != 0)
        goto done;
    d.owe = mc.m_oem;
    d.mtow = mst_case_mtow(c);
    char e2[2048];
    if (criteria(s, c, load_cases, &d, e2, sizeof e2) != 0) {
        snprintf(err, err_len, "%s: %s", label, e2);
        goto done;
    }
    /* the fixed profile: same program, same take-off fuel */
    mst_mission_program q = prog;
    q.tow = d.owe + q.payload + d.fuel0;
    while (q.tow - q.payload - d.owe > d.fuel0)
        q.tow = nextafter(q.tow, 0.0);
    mst_payload_settings ps;
    mst_payload_settings_default(&ps);
    ps.scheme = scheme;
    ps.n_steps = steps;
    ps.cb = &cb;
    ps.t_est = t_grid;
    ps.no_split = 1;
    int scaled = 0;
    if (mst_payload_fly(s, &q, &ps, 0.0, &scaled, &res, e2, sizeof e2) != 0) {
        /* not flyable on the program: a result (the row says why), not a failure */
        mst_mission_result_free(&res);
        memset(&res, 0, sizeof res);
        for (char *ch = e2; *ch; ++ch)
            if (*ch == '\n' || *ch == '\r' || *ch == ',')
                *ch = *ch == ',' ? ';' : ' ';
        snprintf(d.mission_error, sizeof d.mission_error, "%.500s", e2);
        d.takeoff = d.owe + q.payload + d.fuel0;
        d.trip_fuel = d.landing_fuel = d.reserve = d.range = d.block_time = NAN;
        d.feasible = 0;
    } else {
        d.takeoff = res.mass_start;
        d.trip_fuel = res.trip_fuel;
        d.landing_fuel = res.m_fuel0 - res.trip_fuel;
        d.reserve = res.m_reserve;
        d.range = res.range;
        d.block_time = res.block_time;
        d.feasible = d.max_criterion <= 0.0 && d.takeoff <= d.mtow * (1.0 + 1e-12) && d.landing_fuel >= d.reserve;
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    d.seconds = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    rc = 0;
    if (out) { /* the design vector only for the folder's thickness maps */
        const size_t nxs = mst_deriv_n_design(s);
        double *xs = malloc((nxs ? nxs : 1) * sizeof *xs);
        if (!xs || mst_deriv_get_design(s, xs, nxs, err, err_len) != 0) {
            if (!xs)
                snprintf(err, err_len, "out of memory");
            free(xs);
            rc = -1;
            goto done;
        }
        rc = write_result(out, case_dir, &d, &res, xs, (int)nxs, err, err_len);
        free(xs);
    }
    if (rc == 0 && d_out) *d_out = d;
    if (rc == 0 && t_grid_out) *t_grid_out = t_grid;
done:
    mst_mission_result_free(&res);
    mst_system_close(&s);
    mst_case_free(&c);
    return rc;
}

int mst_study_design_read(const char *dir, mst_study_design *d, char *err, size_t err_len)
{
    char path[4200], line[1024];
    memset(d, 0, sizeof d[0]);
    snprintf(path, sizeof path, "%s/design.csv", dir);
    FILE *f = fopen(path, "r");
    int ok = f && fgets(line, sizeof line, f) && fgets(line, sizeof line, f);
    if (f)
        fclose(f);
    char *tok[16];
    int nt = 0;
    for (char *p = ok ? strtok(line, ",\n") : NULL; p && nt < 16; p = strtok(NULL, ",\n"))
        tok[nt++] = p;
    if (!ok || nt != 15) {
        snprintf(err, err_len, "%s: not a study design result (15 columns)", path);
        return -1;
    }
    snprintf(d->label, sizeof d->label, "%s", tok[0]);
    double *v[] = {&d->owe, &d->trip_fuel, &d->fuel0, &d->takeoff, &d->mtow, &d->landing_fuel, &d->reserve,
                   &d->range, &d->block_time, &d->max_criterion};
    for (int i = 0; i < 10; ++i)
        *v[i] = strtod(tok[i + 1], NULL);
    snprintf(d->max_criterion_at, sizeof d->max_criterion_at, "%s", tok[11]);
    d->feasible = atoi(tok[12]);
    d->seconds = strtod(tok[13], NULL);
    snprintf(d->lc_2g5, sizeof d->lc_2g5, "%s", tok[14]);
    snprintf(path, sizeof path, "%s/stations.csv", dir);
    f = fopen(path, "r");
    ok = f && fgets(line, sizeof line, f);
    for (int i = 0; ok && i < PF_N_ST; ++i)
        ok = fgets(line, sizeof line, f) && sscanf(line, "%lf,%lf,%lf", &d->y[i], &d->uz[i], &d->ry[i]) == 3;
    if (f)
        fclose(f);
    if (!ok) {
        snprintf(err, err_len, "%s: %d stations of y, uz, ry expected", path, PF_N_ST);
        return -1;
    }
    snprintf(path, sizeof path, "%s/mission_error.txt", dir);
    if ((f = fopen(path, "r")) != NULL) {
        if (!fgets(d->mission_error, sizeof d->mission_error, f) || !d->mission_error[0])
            snprintf(d->mission_error, sizeof d->mission_error, "(no message)");
        d->mission_error[strcspn(d->mission_error, "\n")] = '\0';
        fclose(f);
    }
    return 0;
}

int mst_study_profile_read(const char *dir, double **distance, double **altitude, size_t *n, char *err,
                           size_t err_len)
{
    char path[4200], line[256];
    snprintf(path, sizeof path, "%s/profile.csv", dir);
    FILE *f = fopen(path, "r");
    *distance = *altitude = NULL;
    *n = 0;
    size_t cap = 0;
    if (!f || !fgets(line, sizeof line, f)) {
        if (f)
            fclose(f);
        snprintf(err, err_len, "%s: cannot read", path);
        return -1;
    }
    double x, h, m;
    while (fgets(line, sizeof line, f) && sscanf(line, "%lf,%lf,%lf", &x, &h, &m) == 3) {
        if (*n == cap) {
            cap = cap ? 2 * cap : 256;
            double *a = realloc(*distance, cap * sizeof *a), *b = a ? realloc(*altitude, cap * sizeof *b) : NULL;
            if (a)
                *distance = a;
            if (!a || !b) {
                fclose(f);
                free(*distance);
                free(b ? b : *altitude);
                *distance = *altitude = NULL;
                snprintf(err, err_len, "%s: out of memory", path);
                return -1;
            }
            *altitude = b;
        }
        (*distance)[*n] = x;
        (*altitude)[(*n)++] = h;
    }
    fclose(f);
    return 0;
}

int mst_study_grid(const mst_study_opts *o, double *t_est, double *reserve, char *err, size_t err_len)
{
    mst_study_design d;
    if (mst_study_design_run(o->c.case_dir, o->c.fmu_dir, NULL, "initial", o->load_cases, o->scheme, o->steps, 0,
                             o->c.verbose, 0.0, NULL, &d, t_est, err, err_len) != 0)
        return -1;
    if (d.mission_error[0]) {
        snprintf(err, err_len, "the initial design cannot fly the reference program on the study's grid: %s",
                 d.mission_error);
        return -1;
    }
    *reserve = d.landing_fuel;
    return 0;
}
