/* mst_study_out.c: complete-or-nothing output folders of the study commands; payload-range CSV, SVG, table. */
#include "mst_study_out.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mst_svg.h"

#include "mst_result_dir.h"

struct mst_study_out {
    mst_result_dir *rd;
};

mst_study_out *mst_study_out_begin(const char *dir, const char *case_dir, const char *command, char *err,
                                   size_t err_len)
{
    mst_study_out *o = calloc(1, sizeof *o);
    if (!o) {
        snprintf(err, err_len, "%s: out of memory", dir);
        return NULL;
    }
    o->rd = mst_result_begin(dir, case_dir, command, err, err_len);
    if (!o->rd) {
        free(o);
        return NULL;
    }
    return o;
}

int mst_study_out_path(const mst_study_out *o, const char *name, char *path, size_t len)
{
    return mst_result_file_path(o->rd, name, path, len);
}

int mst_study_out_commit(mst_study_out **o, char *err, size_t err_len)
{
    int rc = mst_result_commit(&(*o)->rd, err, err_len);
    free(*o);
    *o = NULL;
    return rc;
}

void mst_study_out_abort(mst_study_out **o)
{
    if (!*o)
        return;
    mst_result_abort(&(*o)->rd);
    free(*o);
    *o = NULL;
}

FILE *mst_study_out_open(mst_study_out *o, const char *name, char *err, size_t err_len)
{
    char path[4096];
    FILE *f = NULL;
    if (mst_study_out_path(o, name, path, sizeof path) != 0 || !(f = fopen(path, "w")))
        snprintf(err, err_len, "cannot create %s: %s", name, strerror(errno));
    return f;
}

int mst_study_out_close(FILE *f, const char *name, char *err, size_t err_len)
{
    int bad = ferror(f);
    if (fclose(f) != 0 || bad) {
        snprintf(err, err_len, "writing %s failed", name);
        return -1;
    }
    return 0;
}

int mst_payload_write_csv(FILE *f, const mst_payload_result *r)
{
    fprintf(f, "# OEM %.6f kg, MTOW %.6f kg, tanks %.6f kg, maximum payload %.6f kg, reserve %.6f kg; second cruise "
               "%s adjusted\n",
            r->m_oem, r->mtow, r->fuel_max, r->payload_max, r->reserve, r->cruise2_id);
    fprintf(f, "corner,payload_kg,fuel_kg,takeoff_kg,cruise2_km,range_km,trip_fuel_kg,landing_fuel_kg,block_time_s,"
               "flights,t_est_s,t_est_rule\n");
    fprintf(f, "zero_range,%.6f,,,,0,,,,,,\n", r->payload_max);
    for (int i = 0; i < MST_PAYLOAD_N_CORNERS; ++i) {
        const mst_payload_corner *c = &r->c[i];
        fprintf(f, "%s,%.6f,%.6f,%.6f,%.9f,%.9f,%.6f,%.6f,%.3f,%d,%.3f,%s\n", c->name, c->payload, c->fuel0,
                c->tow, c->cruise2 / 1000.0, c->range / 1000.0, c->trip_fuel, c->landing_fuel, c->block_time,
                c->flights, c->t_est, c->t_est_scaled ? "scaled" : "estimated");
    }
    return ferror(f) ? -1 : 0;
}

int mst_payload_write_svg(const char *path, const mst_payload_result *const *r, const char *const *labels, size_t n,
                          char *err, size_t err_len)
{
    enum { MAXD = 16 };
    double x[MAXD][4], y[MAXD][4];
    mst_svg_series s[MAXD];
    if (n > MAXD)
        n = MAXD;
    for (size_t k = 0; k < n; ++k) {
        x[k][0] = 0.0;
        y[k][0] = r[k]->payload_max / 1000.0;
        for (int i = 0; i < MST_PAYLOAD_N_CORNERS; ++i) {
            x[k][i + 1] = r[k]->c[i].range / 1000.0;
            y[k][i + 1] = r[k]->c[i].payload / 1000.0;
        }
        s[k].x = x[k];
        s[k].y = y[k];
        s[k].n = 4;
        s[k].label = labels ? labels[k] : NULL;
    }
    mst_svg_panel p = {"payload [t]", s, n};
    return mst_svg_write(path, "Payload-range envelope (landing with the reserve)", "range [km]", &p, 1, err, err_len);
}

void mst_payload_print(FILE *f, const mst_payload_result *r)
{
    fprintf(f, "payload-range: OEM %.1f kg, MTOW %.0f kg, tanks %.0f kg, reserve %.1f kg (%ld analyses, %.1f s)\n",
            r->m_oem, r->mtow, r->fuel_max, r->reserve, r->n_aero_evals, r->seconds);
    fprintf(f, "  corner        payload [kg]  fuel [kg]  take-off [kg]  %s [km]  range [km]  landing fuel [kg]  flights\n",
            r->cruise2_id);
    for (int i = 0; i < MST_PAYLOAD_N_CORNERS; ++i) {
        const mst_payload_corner *c = &r->c[i];
        fprintf(f, "  %-12s %13.1f %10.1f %14.1f %9.2f %11.2f %18.2f %8d\n", c->name, c->payload, c->fuel0, c->tow,
                c->cruise2 / 1000.0, c->range / 1000.0, c->landing_fuel, c->flights);
    }
}

int mst_payload_read_csv(const char *path, mst_payload_result *r, char *err, size_t err_len)
{
    static const char *const names[MST_PAYLOAD_N_CORNERS] = {"max_payload", "max_fuel", "ferry"};
    memset(r, 0, sizeof *r);
    FILE *f = fopen(path, "r");
    char line[1024];
    int ok = f && fgets(line, sizeof line, f) &&
             sscanf(line, "# OEM %lf kg, MTOW %lf kg, tanks %lf kg, maximum payload %lf kg, reserve %lf kg", &r->m_oem,
                    &r->mtow, &r->fuel_max, &r->payload_max, &r->reserve) == 5;
    int found = 0;
    while (ok && fgets(line, sizeof line, f))
        for (int i = 0; i < MST_PAYLOAD_N_CORNERS; ++i) {
            size_t l = strlen(names[i]);
            mst_payload_corner *c = &r->c[i];
            if (strncmp(line, names[i], l) == 0 && line[l] == ',' &&
                sscanf(line + l + 1, "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%d,%lf", &c->payload, &c->fuel0, &c->tow,
                       &c->cruise2, &c->range, &c->trip_fuel, &c->landing_fuel, &c->block_time, &c->flights,
                       &c->t_est) == 10) {
                c->name = names[i];
                c->cruise2 *= 1000.0;
                c->range *= 1000.0;
                found |= 1 << i;
            }
        }
    if (f)
        fclose(f);
    if (!ok || found != 7) {
        snprintf(err, err_len, "%s: not a payload-range result (header and three corners)", path);
        return -1;
    }
    return 0;
}
