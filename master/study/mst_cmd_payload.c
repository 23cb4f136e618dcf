/* mst_cmd_payload.c: `aerocosim payload-range <case>`: the envelope's three corners of a design (mst_payload.h)
 * flown as coupled missions; payload_range.csv, payload_range.svg, summary.txt. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mst_cmd_common.h"
#include "mst_payload.h"
#include "mst_study_commands.h"
#include "mst_study_opts.h"
#include "mst_study_out.h"

void mst_cmd_payload_range_help(void)
{
    printf("usage: aerocosim payload-range <case dir> [--design FILE] [--out DIR] [--scheme euler|heun|simpson]\n"
           "                               [--steps N] [--reserve KG] [--fmu-dir DIR] [--verbose]\n"
           "The payload-range envelope of a design: maximum payload at MTOW, MTOW with full tanks, and the\n"
           "ferry (full tanks, no payload), each flown as the fully coupled reference mission (mission.json)\n"
           "with the second cruise's length found (secant) so that it lands with the reserve.\n"
           "  --design FILE  the structural design (design.json of `aerocosim optimise`); default the initial\n"
           "  --out DIR      results folder (default out/<case name>-payload-range), complete or not at all\n"
           "  --scheme, --steps  the missions' coupling scheme and communication steps (as `aerocosim mission`)\n"
           "  --reserve KG   the landing fuel of every corner instead of the case's reserve\n"
           "Writes payload_range.csv, payload_range.svg and summary.txt; prints the corners.\n");
}

static void progress(void *user, int corner, int flight, double cruise2, double g)
{
    static const char *const names[] = {"max_payload", "max_fuel", "ferry"};
    (void)user;
    if (isnan(g)) {
        fprintf(stderr, "payload-range: %s flight %d: second cruise %.3f km failed; retrying halfway back\n",
                names[corner], flight, cruise2 / 1000.0);
        return;
    }
    fprintf(stderr, "payload-range: %s flight %d: second cruise %.3f km, landing fuel - reserve %+.3f kg\n",
            names[corner], flight, cruise2 / 1000.0, g);
}

int mst_payload_write_folder(const char *dir, const char *case_dir, const mst_payload_result *r, const char *label,
                             char *err, size_t err_len)
{
    mst_study_out *o = mst_study_out_begin(dir, case_dir, "payload-range", err, err_len);
    if (!o)
        return -1;
    FILE *f = mst_study_out_open(o, "payload_range.csv", err, err_len);
    int rc = f ? 0 : -1;
    if (f) {
        mst_payload_write_csv(f, r);
        rc = mst_study_out_close(f, "payload_range.csv", err, err_len);
    }
    char path[4096];
    if (rc == 0 && mst_study_out_path(o, "payload_range.svg", path, sizeof path) == 0)
        rc = mst_payload_write_svg(path, &r, &label, 1, err, err_len);
    if (rc == 0 && (f = mst_study_out_open(o, "summary.txt", err, err_len)) != NULL) {
        mst_payload_print(f, r);
        rc = mst_study_out_close(f, "summary.txt", err, err_len);
    } else if (rc == 0)
        rc = -1;
    if (rc == 0)
        return mst_study_out_commit(&o, err, err_len);
    mst_study_out_abort(&o);
    return -1;
}

int mst_cmd_payload_range(int argc, char **argv)
{
    mst_study_opts so;
    mst_payload_settings set;
    mst_payload_settings_default(&set);
    int rc = mst_study_opts_parse(argc, argv, &so, mst_cmd_payload_range_help);
    if (rc != 0)
        return rc == 1 ? 0 : 2;
    set.scheme = so.scheme;
    set.n_steps = so.steps;
    set.progress = progress;
    char out_buf[4096];
    const char *out = so.c.out_dir ? so.c.out_dir : mst_study_default_out(so.c.case_dir, "payload-range", out_buf,
                                                                          sizeof out_buf);
    char err[8192];
    mst_case *c = NULL;
    mst_system *s = NULL;
    mst_mission_program prog;
    mst_payload_result r;
    rc = 1;
    if (mst_study_open(&so, &c, &s, &prog, err, sizeof err) != 0)
        goto fail;
    mst_callbacks cb = {mst_cmd_log, &so.c.verbose, 0};
    set.cb = &cb;
    if (mst_payload_range(s, &prog, &set, &r, err, sizeof err) != 0 ||
        mst_payload_write_folder(out, so.c.case_dir, &r, so.design ? so.design : "initial design", err, sizeof err) != 0)
        goto fail;
    mst_payload_print(stdout, &r);
    printf("results in %s/\n", out);
    rc = 0;
    goto done;
fail:
    fprintf(stderr, "aerocosim payload-range: %s\n", err);
    fprintf(stderr, "aerocosim payload-range: nothing written\n");
done:
    mst_system_close(&s);
    mst_case_free(&c);
    return rc;
}
