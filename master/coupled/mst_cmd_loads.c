/* mst_cmd_loads.c: `aerocosim loads <case>`: every load case of the case trimmed and aeroelastic.
 *
 * Each load case is a steady symmetric manoeuvre (gamma 0, no acceleration along the path) at its load
 * factor; the two gust cases enter as their equivalent load factor (1 + the Pratt/Prandtl increment that
 * the study lists), trimmed the same way: a quasi-static gust with the aircraft trimmed in pitch, an
 * assumption the study makes too (no gust dynamics, no pitch acceleration). Thrust = Trim's thrust
 * required. Points run in the file's order, each warm-started from the previous one.
 * Output (an mst_result_dir: DIR holds a complete result or is left as it was, and a folder that is not an
 * aerocosim result is never replaced): summary.csv (per case: alpha, delta_e, max criteria per kind,
 * KS values, tip deflection and twist, iterations), criteria.csv (every patch criterion, one column per
 * case), stations_<id>.csv (station y, cl c, motions, loads), span_load.svg (cl c vs y of every case) and
 * deformed_<id>.svg (uz and twist ry vs y) for the first case with the largest load factor.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mst_cmd_common.h"
#include "mst_commands.h"
#include "mst_point.h"
#include "mst_result_dir.h"
#include "mst_svg.h"
#include "planform.h"

#define MST_DEG (180.0 / M_PI)

void mst_cmd_loads_help(void)
{
    printf("usage: aerocosim loads <case dir> [--out DIR] [--fmu-dir DIR] [--design FILE] [--verbose]\n"
           "  Trims every load case of <case dir>/load_cases.json as a steady aeroelastic manoeuvre (gusts as\n"
           "  their load factor) and writes summary.csv, criteria.csv, stations_<id>.csv and SVG pictures into\n"
           "  DIR (default out/<case name>-loads/). FMUs from --fmu-dir, $AEROCOSIM_FMU_DIR or the build.\n"
           "  --design FILE: the wing design (design.json, e.g. from `aerocosim optimise`) instead of the FMU's.\n");
}

typedef struct mst_lc_result {
    mst_point_out pt;
    double max_stress, max_panel, max_stringer, ks[3];
    double y[PF_N_ST], clc[PF_N_ST], disp[PF_N_ST * 6], load[PF_N_ST * 6];
} mst_lc_result;

static const char *const mst_uc[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
static const char *const mst_fc[6] = {"fx", "fy", "fz", "mx", "my", "mz"};

/* Reads a list of variables by name (once resolved to value references). */
static int mst_get_names(mst_fmu *f, char names[][32], size_t n, double *v)
{
    for (size_t i = 0; i < n; ++i)
        if (mst_fmu_get_by_name(f, names[i], &v[i]) >= 3) return -1;
    return 0;
}

int mst_cmd_loads(int argc, char **argv)
{
    mst_cmd_opts o;
    if (mst_cmd_parse(argc, argv, &o, mst_cmd_loads_help)) return 2;
    char out_default[1200], err[4096] = "";
    /* an explicit --out is claimed before any work (the FMUs are not even opened): a refused folder costs
     * nothing; the default out/<case name>-loads needs the case's name (an .ssp names its case inside) */
    mst_result_dir *result = NULL;
    if (o.out_dir && !(result = mst_result_begin(o.out_dir, o.case_dir, "loads", err, sizeof err))) {
        fprintf(stderr, "aerocosim %s\n", err);
        return 1;
    }
    mst_case *c = NULL;
    mst_system *s = NULL;
    if (mst_cmd_open(&o, &c, &s)) {
        mst_result_abort(&result);
        return 1;
    }
    if (!o.out_dir) {
        const char *base = strrchr(mst_case_dir(c), '/');
        base = base ? base + 1 : mst_case_dir(c);
        snprintf(out_default, sizeof out_default, "out/%s-loads", base);
        o.out_dir = out_default;
        result = mst_result_begin(o.out_dir, o.case_dir, "loads", err, sizeof err);
    }
    int rc = 1;
    const char *tmp = NULL;
    mst_lc_result *res = NULL;
    unsigned *crit_vr = NULL;
    double *crit = NULL;
    char(*crit_name)[32] = NULL;
    const size_t n_lc = mst_case_n_load_cases(c);
    mst_fmu *aero = mst_system_unit(s, MST_ROLE_AERO), *st = mst_system_unit(s, MST_ROLE_STRUCTURE);
    if (!result) {
        fprintf(stderr, "aerocosim %s\n", err);
        goto out;
    }
    tmp = mst_result_path(result);
    /* the structure's patch criteria, in declaration order */
    const mst_md *md = mst_fmu_md(st);
    size_t n_crit = 0;
    crit_vr = malloc(md->n_vars * sizeof *crit_vr);
    crit_name = malloc(md->n_vars * sizeof *crit_name);
    res = calloc(n_lc ? n_lc : 1, sizeof *res);
    if (!crit_vr || !crit_name || !res) goto out;
    for (size_t i = 0; i < md->n_vars; ++i)
        if (md->vars[i].causality == MST_OUTPUT && strncmp(md->vars[i].name, "g_", 2) == 0 &&
            strchr(md->vars[i].name, '[')) {
            crit_vr[n_crit] = md->vars[i].vr;
            snprintf(crit_name[n_crit], sizeof crit_name[n_crit], "%s", md->vars[i].name);
            ++n_crit;
        }
    crit = malloc((n_crit ? n_crit : 1) * (n_lc ? n_lc : 1) * sizeof *crit);
    if (!crit) goto out;
    pf_aircraft ac;
    pf_a320(&ac);
    pf_stations sta;
    pf_wing_stations(&ac.wing, &sta);
    mst_point_settings set;
    mst_point_settings_from_case(c, &set);
    const double t0 = mst_cmd_now();
    for (size_t k = 0; k < n_lc; ++k) {
        const mst_load_case *l = mst_case_load_case(c, k);
        mst_point_in in;
        mst_point_in_load_case(l, &in);
        mst_lc_result *r = &res[k];
        const double t1 = mst_cmd_now();
        if (mst_point_trim(s, &in, &set, &r->pt, err, sizeof err)) {
            fprintf(stderr, "aerocosim loads: load case %s (%s, nz %g, Mach %g, %.0f m): %s\n", l->id, l->kind, l->nz,
                    l->mach, l->altitude, err);
            goto out;
        }
        double *cr = crit + k * n_crit;
        char names[PF_N_ST * 13][32];
        size_t nn = 0;
        for (int i = 0; i < PF_N_ST; ++i) {
            snprintf(names[nn++], 32, "cl_c[%d]", i);
            for (int q = 0; q < 6; ++q) snprintf(names[nn++], 32, "disp[%d].%s", i, mst_uc[q]);
            for (int q = 0; q < 6; ++q) snprintf(names[nn++], 32, "load[%d].%s", i, mst_fc[q]);
        }
        double vals[PF_N_ST * 13];
        if (mst_fmu_get_real(st, crit_vr, n_crit, cr) >= 3 || mst_get_names(aero, names, nn, vals) ||
            mst_fmu_get_by_name(st, "ks_stress", &r->ks[0]) >= 3 || mst_fmu_get_by_name(st, "ks_panel", &r->ks[1]) >= 3 ||
            mst_fmu_get_by_name(st, "ks_stringer", &r->ks[2]) >= 3) {
            fprintf(stderr, "aerocosim loads: load case %s: reading the results failed\n", l->id);
            goto out;
        }
        for (int i = 0; i < PF_N_ST; ++i) {
            r->y[i] = sta.p[i][1];
            r->clc[i] = vals[13 * i];
            for (int q = 0; q < 6; ++q) {
                r->disp[6 * i + q] = vals[13 * i + 1 + q];
                r->load[6 * i + q] = vals[13 * i + 7 + q];
            }
        }
        r->max_stress = r->max_panel = r->max_stringer = -INFINITY;
        for (size_t i = 0; i < n_crit; ++i) {
            double *m = strncmp(crit_name[i], "g_stress", 8) == 0  ? &r->max_stress
                        : strncmp(crit_name[i], "g_panel", 7) == 0 ? &r->max_panel
                                                                   : &r->max_stringer;
            if (cr[i] > *m) *m = cr[i];
        }
        fprintf(stderr, "[%zu/%zu] %s %s nz %.3f Mach %.3f h %.0f m: alpha %.3f deg, delta_e %.3f deg, trim %d, FSI %d "
                        "(%.2f s)\n",
                k + 1, n_lc, l->id, l->kind, l->nz, l->mach, l->altitude, r->pt.alpha * MST_DEG, r->pt.delta_e * MST_DEG,
                r->pt.trim_iterations, r->pt.fsi_iterations, mst_cmd_now() - t1);
    }
    /* write everything into the result folder, then swap it in */
    char path[4400];
    snprintf(path, sizeof path, "%s/summary.csv", tmp);
    FILE *f = fopen(path, "w");
    if (!f) goto write_fail;
    fprintf(f, "id,kind,nz,mach,altitude_m,payload_kg,fuel_kg,alpha_deg,delta_e_deg,lift_N,drag_N,thrust_N,m_total_kg,"
               "max_g_stress,max_g_panel,max_g_stringer,ks_stress,ks_panel,ks_stringer,tip_deflection_m,"
               "tip_twist_deg,trim_iterations,fsi_iterations\n");
    for (size_t k = 0; k < n_lc; ++k) {
        const mst_load_case *l = mst_case_load_case(c, k);
        const mst_lc_result *r = &res[k];
        fprintf(f, "%s,%s,%.6g,%.6g,%.6g,%.6g,%.6g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%d\n",
                l->id, l->kind, l->nz, l->mach, l->altitude, l->payload, l->fuel, r->pt.alpha * MST_DEG,
                r->pt.delta_e * MST_DEG, r->pt.lift, r->pt.drag, r->pt.thrust, r->pt.m_total, r->max_stress, r->max_panel,
                r->max_stringer, r->ks[0], r->ks[1], r->ks[2], r->pt.tip_deflection, r->pt.tip_twist * MST_DEG,
                r->pt.trim_iterations, r->pt.fsi_iterations);
    }
    if (fclose(f)) goto write_fail;
    snprintf(path, sizeof path, "%s/criteria.csv", tmp);
    if (!(f = fopen(path, "w"))) goto write_fail;
    fprintf(f, "criterion");
    for (size_t k = 0; k < n_lc; ++k) fprintf(f, ",%s", mst_case_load_case(c, k)->id);
    fprintf(f, ",max\n");
    for (size_t i = 0; i < n_crit; ++i) {
        double m = -INFINITY;
        fprintf(f, "\"%s\"", crit_name[i]);
        for (size_t k = 0; k < n_lc; ++k) {
            fprintf(f, ",%.6g", crit[k * n_crit + i]);
            m = fmax(m, crit[k * n_crit + i]);
        }
        fprintf(f, ",%.6g\n", m);
    }
    if (fclose(f)) goto write_fail;
    for (size_t k = 0; k < n_lc; ++k) {
        const mst_lc_result *r = &res[k];
        snprintf(path, sizeof path, "%s/stations_%s.csv", tmp, mst_case_load_case(c, k)->id);
        if (!(f = fopen(path, "w"))) goto write_fail;
        fprintf(f, "station,y_m,cl_c_m,ux_m,uy_m,uz_m,rx_rad,ry_rad,rz_rad,fx_N,fy_N,fz_N,mx_Nm,my_Nm,mz_Nm\n");
        for (int i = 0; i < PF_N_ST; ++i) {
            fprintf(f, "%d,%.6g,%.9g", i, r->y[i], r->clc[i]);
            for (int q = 0; q < 6; ++q) fprintf(f, ",%.9g", r->disp[6 * i + q]);
            for (int q = 0; q < 6; ++q) fprintf(f, ",%.9g", r->load[6 * i + q]);
            fprintf(f, "\n");
        }
        if (fclose(f)) goto write_fail;
    }
    /* pictures */
    {
        mst_svg_series *ser = calloc(n_lc ? n_lc : 1, sizeof *ser);
        char(*lab)[64] = calloc(n_lc ? n_lc : 1, sizeof *lab);
        int bad = !ser || !lab;
        for (size_t k = 0; !bad && k < n_lc; ++k) {
            const mst_load_case *l = mst_case_load_case(c, k);
            snprintf(lab[k], sizeof lab[k], "%s nz %.2f M %.2f", l->id, l->nz, l->mach);
            ser[k] = (mst_svg_series){res[k].y, res[k].clc, PF_N_ST, lab[k]};
        }
        mst_svg_panel pn = {"cl c (m)", ser, n_lc};
        snprintf(path, sizeof path, "%s/span_load.svg", tmp);
        if (!bad) bad = mst_svg_write(path, "Span load of the load cases (trimmed, aeroelastic)", "y (m)", &pn, 1, err,
                                      sizeof err) != 0;
        free(ser);
        free(lab);
        if (bad) goto write_fail;
        size_t kd = 0;
        for (size_t k = 1; k < n_lc; ++k)
            if (mst_case_load_case(c, k)->nz > mst_case_load_case(c, kd)->nz + 1e-12) kd = k;
        if (n_lc) {
            double uz[PF_N_ST], tw[PF_N_ST];
            for (int i = 0; i < PF_N_ST; ++i) {
                uz[i] = res[kd].disp[6 * i + 2];
                tw[i] = res[kd].disp[6 * i + 4] * MST_DEG;
            }
            mst_svg_series s1 = {res[kd].y, uz, PF_N_ST, "uz"}, s2 = {res[kd].y, tw, PF_N_ST, "ry (nose up +)"};
            mst_svg_panel p2[2] = {{"vertical displacement uz (m)", &s1, 1}, {"twist about body y (deg)", &s2, 1}};
            char title[128];
            snprintf(title, sizeof title, "Deformed wing, %s (nz %.3f, Mach %.3f)", mst_case_load_case(c, kd)->id,
                     mst_case_load_case(c, kd)->nz, mst_case_load_case(c, kd)->mach);
            snprintf(path, sizeof path, "%s/deformed_%s.svg", tmp, mst_case_load_case(c, kd)->id);
            if (mst_svg_write(path, title, "y (m)", p2, 2, err, sizeof err)) goto write_fail;
        }
    }
    if (mst_result_commit(&result, err, sizeof err)) {
        fprintf(stderr, "aerocosim %s\n", err);
        goto out;
    }
    printf("%-5s %-9s %6s %6s %7s %8s %8s %8s %8s %8s %8s %5s %4s\n", "case", "kind", "nz", "Mach", "h (m)", "alpha",
           "delta_e", "g_str", "g_pan", "g_strg", "tip (m)", "twist", "it");
    printf("%-5s %-9s %6s %6s %7s %8s %8s %8s %8s %8s %8s %5s %4s\n", "", "", "", "", "", "(deg)", "(deg)", "max", "max",
           "max", "", "(deg)", "");
    for (size_t k = 0; k < n_lc; ++k) {
        const mst_load_case *l = mst_case_load_case(c, k);
        const mst_lc_result *r = &res[k];
        printf("%-5s %-9s %6.3f %6.3f %7.0f %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %5.2f %2d/%d\n", l->id, l->kind, l->nz,
               l->mach, l->altitude, r->pt.alpha * MST_DEG, r->pt.delta_e * MST_DEG, r->max_stress, r->max_panel,
               r->max_stringer, r->pt.tip_deflection, r->pt.tip_twist * MST_DEG, r->pt.trim_iterations,
               r->pt.fsi_iterations);
    }
    printf("%zu load cases in %.2f s; results in %s/\n", n_lc, mst_cmd_now() - t0, o.out_dir);
    rc = 0;
    goto out;
write_fail:
    fprintf(stderr, "aerocosim loads: writing %s failed: %s\n", path, err[0] ? err : strerror(errno));
out:
    mst_result_abort(&result);
    free(crit);
    free(crit_vr);
    free(crit_name);
    free(res);
    mst_system_close(&s);
    mst_case_free(&c);
    return rc;
}
