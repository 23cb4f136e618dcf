/* mst_study_out.c: complete-or-nothing output folders of the study commands; payload-range CSV, SVG, table. */
#include "mst_study_out.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mst_cmd_common.h"
#include "mst_svg.h"

#ifdef MST_HAVE_RESULT_DIR
#include "mst_result_dir.h"
#else
#include <sys/stat.h>
#endif

struct mst_study_out {
#ifdef MST_HAVE_RESULT_DIR
    mst_result_dir *rd;
#else
    char dir[4096], tmp[4096];
#endif
};

#ifdef MST_HAVE_RESULT_DIR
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
#else
/* Without mst_result_dir: a temporary sibling renamed onto dir (a previous dir moved aside first). */
mst_study_out *mst_study_out_begin(const char *dir, const char *case_dir, const char *command, char *err,
                                   size_t err_len)
{
    (void)case_dir;
    mst_study_out *o = calloc(1, sizeof *o);
    if (!o || strlen(dir) + 16 >= sizeof o->dir) {
        snprintf(err, err_len, "%s %s: out of memory or name too long", command, dir);
        free(o);
        return NULL;
    }
    snprintf(o->dir, sizeof o->dir, "%s", dir);
    char p[4096];
    snprintf(p, sizeof p, "%s", dir);
    for (char *s = p + 1; *s; ++s)
        if (*s == '/') {
            *s = '\0';
            mkdir(p, 0777);
            *s = '/';
        }
    snprintf(o->tmp, sizeof o->tmp, "%s.tmp-XXXXXX", dir);
    if (!mkdtemp(o->tmp)) {
        snprintf(err, err_len, "%s: cannot create a temporary folder beside %s: %s", command, dir, strerror(errno));
        free(o);
        return NULL;
    }
    return o;
}

int mst_study_out_path(const mst_study_out *o, const char *name, char *path, size_t len)
{
    return snprintf(path, len, "%s/%s", o->tmp, name) < (int)len ? 0 : -1;
}

int mst_study_out_commit(mst_study_out **o, char *err, size_t err_len)
{
    mst_study_out *s = *o;
    *o = NULL;
    char old[4096 + 16];
    struct stat st;
    int had_old = 0, rc = 0;
    if (stat(s->dir, &st) == 0) {
        snprintf(old, sizeof old, "%s.old-XXXXXX", s->dir);
        if (!S_ISDIR(st.st_mode) || !mkdtemp(old) || rename(s->dir, old) != 0) {
            snprintf(err, err_len, "cannot replace %s", s->dir);
            rc = -1;
        } else
            had_old = 1;
    }
    if (rc == 0 && rename(s->tmp, s->dir) != 0) {
        snprintf(err, err_len, "cannot rename %s to %s: %s", s->tmp, s->dir, strerror(errno));
        if (had_old)
            rename(old, s->dir);
        had_old = 0;
        rc = -1;
    }
    if (rc != 0)
        mst_cmd_rmdir_flat(s->tmp);
    if (had_old)
        mst_cmd_rmdir_flat(old);
    free(s);
    return rc;
}

void mst_study_out_abort(mst_study_out **o)
{
    if (!*o)
        return;
    mst_cmd_rmdir_flat((*o)->tmp);
    free(*o);
    *o = NULL;
}
#endif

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
