/* mst_study_report.c: the study's tables, figures and self-contained report.html from its tasks' folders. */
#include "mst_study_report.h"

#include "mst_json.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "mst_study_design.h"
#include "mst_study_out.h"
#include "mst_svg.h"

#include "mst_study_version.h"

#define MAX_ROWS (MST_STUDY_MAX_TASKS + 1)

typedef struct row {
    mst_study_design d;
    int ok;                 /* the design's analysis exists */
    char status[128];       /* why not, when not */
} row;

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

/* The whole file (the shared bounded reader of regular files), or NULL. */
static char *slurp(const char *path)
{
    char e[512];
    return mst_json_read_text(path, NULL, e, sizeof e);
}

/* Why a task failed, from its log (task.log beside its folder work/<dir>): the last line's text after
 * "aerocosim <command>: " up to the first ';' (e.g. "Ipopt stopped with status 2"), commas made ';' for the
 * CSV; "" when the log has none. */
static void task_reason(const char *work, const char *dir, char *buf, size_t n)
{
    char path[4300];
    snprintf(path, sizeof path, "%s/%s.log", work, dir);
    buf[0] = '\0';
    char *t = slurp(path);
    for (const char *l = t; l && *l;) {
        const size_t len = strcspn(l, "\n");
        const char *c = strncmp(l, "aerocosim ", 10) == 0 ? strstr(l, ": ") : NULL;
        if (c && (size_t)(c - l) < len)
            snprintf(buf, n, "%.*s", (int)strcspn(c + 2, ";\n"), c + 2);
        l += len + (l[len] == '\n');
    }
    for (char *q = buf; *q; ++q)
        if (*q == ',')
            *q = ';';
    free(t);
}

static int copy_file(mst_study_out *o, const char *from, const char *name, char *err, size_t err_len)
{
    char *t = slurp(from);
    if (!t) {
        snprintf(err, err_len, "cannot read %s", from);
        return -1;
    }
    FILE *f = mst_study_out_open(o, name, err, err_len);
    int rc = f ? 0 : -1;
    if (f) {
        fputs(t, f);
        rc = mst_study_out_close(f, name, err, err_len);
    }
    free(t);
    return rc;
}

/* flown rows by trip fuel, then the rows whose mission could not be flown (by OWE), then the failed ones */
static int flown(const row *r)
{
    return r->ok && !r->d.mission_error[0];
}

static int cmp_trip(const void *a, const void *b)
{
    const row *x = a, *y = b;
    if (x->ok != y->ok)
        return x->ok ? -1 : 1;
    if (flown(x) != flown(y))
        return flown(x) ? -1 : 1;
    if (!flown(x))
        return (x->d.owe > y->d.owe) - (x->d.owe < y->d.owe);
    return (x->d.trip_fuel > y->d.trip_fuel) - (x->d.trip_fuel < y->d.trip_fuel);
}

/* base.csv and base.md (fixed_profile, optimised_profile); rows sorted, rows[0..n), the changes against the
 * initial design on the fixed profile (ini); intro: the .md table's first sentence */
static int write_tables(mst_study_out *o, const char *base, const char *intro, const row *rows, int n,
                        const mst_study_design *ini, char *err, size_t err_len)
{
    char csv[128], md[128];
    snprintf(csv, sizeof csv, "%s.csv", base);
    snprintf(md, sizeof md, "%s.md", base);
    FILE *f = mst_study_out_open(o, csv, err, err_len);
    if (!f)
        return -1;
    fprintf(f, "objective,owe_kg,d_owe_kg,d_owe_pct,trip_fuel_kg,d_trip_fuel_kg,d_trip_fuel_pct,takeoff_kg,"
               "landing_fuel_kg,max_criterion,feasible,status\n");
    for (int i = 0; i < n; ++i) {
        const mst_study_design *d = &rows[i].d;
        if (!rows[i].ok) {
            fprintf(f, "%s,,,,,,,,,,,%s\n", d->label, rows[i].status);
            continue;
        }
        if (!flown(&rows[i])) {
            fprintf(f, "%s,%.6f,%.6f,%.6f,,,,%.6f,,%.6e,0,mission not flown: %s\n", d->label, d->owe, d->owe - ini->owe,
                    100.0 * (d->owe - ini->owe) / ini->owe, d->takeoff, d->max_criterion, d->mission_error);
            continue;
        }
        fprintf(f, "%s,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6e,%d,ok\n", d->label, d->owe, d->owe - ini->owe,
                100.0 * (d->owe - ini->owe) / ini->owe, d->trip_fuel, d->trip_fuel - ini->trip_fuel,
                100.0 * (d->trip_fuel - ini->trip_fuel) / ini->trip_fuel, d->takeoff, d->landing_fuel, d->max_criterion,
                d->feasible);
    }
    if (mst_study_out_close(f, csv, err, err_len) != 0)
        return -1;
    if (!(f = mst_study_out_open(o, md, err, err_len)))
        return -1;
    fprintf(f, "%s, sorted by trip fuel; changes against the initial design on the fixed profile (OWE %.1f kg, "
               "trip fuel %.1f kg, take-off fuel %.1f kg).\n\n",
            intro, ini->owe, ini->trip_fuel, ini->fuel0);
    fprintf(f, "| objective | OWE [kg] | dOWE [kg] | dOWE [%%] | trip fuel [kg] | dtrip [kg] | dtrip [%%] | take-off "
               "[kg] | landing fuel [kg] | max criterion | feasible |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (int i = 0; i < n; ++i) {
        const mst_study_design *d = &rows[i].d;
        if (!rows[i].ok)
            fprintf(f, "| %s | %s | | | | | | | | | |\n", d->label, rows[i].status);
        else if (!flown(&rows[i]))
            fprintf(f, "| %s | %.1f | %+.1f | %+.3f | not flown (below) | | | %.1f | | %.4f | NO |\n", d->label,
                    d->owe, d->owe - ini->owe, 100.0 * (d->owe - ini->owe) / ini->owe, d->takeoff, d->max_criterion);
        else
            fprintf(f, "| %s | %.1f | %+.1f | %+.3f | %.1f | %+.1f | %+.3f | %.1f | %.1f | %.4f | %s |\n", d->label,
                    d->owe, d->owe - ini->owe, 100.0 * (d->owe - ini->owe) / ini->owe, d->trip_fuel,
                    d->trip_fuel - ini->trip_fuel, 100.0 * (d->trip_fuel - ini->trip_fuel) / ini->trip_fuel, d->takeoff,
                    d->landing_fuel, d->max_criterion, d->feasible ? "yes" : "NO");
    }
    for (int i = 0, first = 1; i < n; ++i)
        if (rows[i].ok && !flown(&rows[i])) {
            fprintf(f, "%s- %s: the mission could not be flown (take-off mass %.1f kg, MTOW %.1f kg): %s\n",
                    first ? "\n" : "", rows[i].d.label, rows[i].d.takeoff, rows[i].d.mtow, rows[i].d.mission_error);
            first = 0;
        }
    return mst_study_out_close(f, md, err, err_len);
}

/* The rows of the designs' analyses in work/<prefix><label> (design-: fixed profile, oprof-: optimised
 * profile), the initial design first; status says why a row is missing (what of its tasks failed). */
static int read_rows(const mst_study_report_in *in, const char *prefix, row *rows)
{
    char dir[4200], path[4300], e2[512];
    int n = 0;
    for (int i = -1; i < in->n_obj && n < MAX_ROWS; ++i, ++n) {
        const char *label = i < 0 ? "initial" : in->obj[i];
        memset(&rows[n], 0, sizeof rows[n]);
        snprintf(dir, sizeof dir, "%s/%s%s", in->work, prefix, label);
        if (mst_study_design_read(dir, &rows[n].d, e2, sizeof e2) == 0) {
            rows[n].ok = 1;
            continue;
        }
        snprintf(rows[n].d.label, sizeof rows[n].d.label, "%s", label);
        snprintf(path, sizeof path, "%s/opt-%s/design.json", in->work, label);
        const int have_design = i < 0 || exists(path);
        snprintf(path, sizeof path, "%s/prof-%s/design.json", in->work, label);
        const int no_profile = strcmp(prefix, "oprof-") == 0 && !exists(path);
        char why[96], task[96];
        snprintf(task, sizeof task, "%s%s", !have_design ? "opt-" : no_profile ? "prof-" : prefix, label);
        task_reason(in->work, task, why, sizeof why);
        snprintf(rows[n].status, sizeof rows[n].status, "%s%s%s%s",
                 !have_design ? "optimisation failed" : no_profile ? "profile optimisation failed" : "re-flight failed",
                 why[0] ? " (" : "", why, why[0] ? ")" : "");
    }
    return n;
}

/* profiles.svg (the fixed profile) or optimised_profiles.svg (prefix oprof-): altitude against distance of
 * every design's flight; span_2g5.svg with the fixed profile's rows */
static int write_figures(mst_study_out *o, const char *work, const char *prefix, const row *rows, int n, char *err,
                         size_t err_len)
{
    const int fixed = strcmp(prefix, "design-") == 0;
    char path[4200], dir[8192];
    mst_svg_series alt[MAX_ROWS], uz[MAX_ROWS], tw[MAX_ROWS];
    double *dist[MAX_ROWS], *h[MAX_ROWS], twd[MAX_ROWS][PF_N_ST], yk[MAX_ROWS][PF_N_ST];
    int k = 0, ka = 0, rc = 0;
    for (int i = 0; i < n && rc == 0; ++i) {
        if (!rows[i].ok)
            continue;
        size_t m = 0;
        snprintf(dir, sizeof dir, "%.4000s/%s%.60s", work, prefix, rows[i].d.label);
        dist[k] = h[k] = NULL;
        if (flown(&rows[i]) && mst_study_profile_read(dir, &dist[k], &h[k], &m, err, err_len) != 0) {
            rc = -1;
            break;
        }
        for (size_t j = 0; j < m; ++j) {
            dist[k][j] /= 1000.0;
            h[k][j] /= 0.3048; /* ft */
        }
        if (flown(&rows[i]))
            alt[ka++] = (mst_svg_series){dist[k], h[k], m, rows[i].d.label};
        for (int j = 0; j < PF_N_ST; ++j) {
            twd[k][j] = rows[i].d.ry[j] * 180.0 / M_PI;
            yk[k][j] = rows[i].d.y[j];
        }
        uz[k] = (mst_svg_series){yk[k], rows[i].d.uz, PF_N_ST, rows[i].d.label};
        tw[k] = (mst_svg_series){yk[k], twd[k], PF_N_ST, rows[i].d.label};
        ++k;
    }
    if (rc == 0 && mst_study_out_path(o, fixed ? "profiles.svg" : "optimised_profiles.svg", path, sizeof path) == 0) {
        mst_svg_panel p = {"altitude [ft]", alt, (size_t)ka};
        rc = mst_svg_write(path, fixed ? "Designs flown on the fixed reference profile"
                                       : "Designs flown on their optimised mission profiles",
                           "distance [km]", &p, 1, err, err_len);
    }
    if (rc == 0 && fixed && mst_study_out_path(o, "span_2g5.svg", path, sizeof path) == 0) {
        mst_svg_panel p[2] = {{"deflection uz [m]", uz, (size_t)k}, {"twist ry [deg]", tw, (size_t)k}};
        rc = mst_svg_write(path, "Wing deflection and twist along the span under 2.5 g (first 2.5 g load case)",
                           "span y [m]", p, 2, err, err_len);
    }
    for (int i = 0; i < k; ++i) {
        free(dist[i]);
        free(h[i]);
    }
    return rc;
}

/* an SVG file inline (its XML declaration dropped) */
static void inline_svg(FILE *f, const char *path)
{
    char *t = slurp(path);
    if (!t) {
        fprintf(f, "<p>(figure %s missing)</p>\n", path);
        return;
    }
    const char *s = strstr(t, "<svg");
    fprintf(f, "<div class=\"fig\">%s</div>\n", s ? s : t);
    free(t);
}

static void html_text(FILE *f, const char *s)
{
    for (; *s; ++s)
        if (*s == '<')
            fputs("&lt;", f);
        else if (*s == '>')
            fputs("&gt;", f);
        else if (*s == '&')
            fputs("&amp;", f);
        else
            fputc(*s, f);
}

static void md_table_as_html(FILE *f, const char *md_path)
{
    char *t = slurp(md_path);
    if (!t)
        return;
    fputs("<table>\n", f);
    int line_no = 0;
    for (char *l = strtok(t, "\n"); l; l = strtok(NULL, "\n")) {
        if (l[0] != '|') {
            fputs("<p>", f);
            html_text(f, l);
            fputs("</p>\n", f);
            continue;
        }
        if (strncmp(l, "|---", 4) == 0)
            continue;
        const char *tag = line_no++ == 0 ? "th" : "td";
        fputs("<tr>", f);
        for (char *c = l + 1; *c;) {
            char *e = strchr(c, '|');
            if (!e)
                break;
            *e = '\0';
            fprintf(f, "<%s>", tag);
            html_text(f, c);
            fprintf(f, "</%s>", tag);
            c = e + 1;
        }
        fputs("</tr>\n", f);
    }
    fputs("</table>\n", f);
    free(t);
}

static int write_html(mst_study_out *o, const mst_study_report_in *in, int have_acc, int n_pr, char *err,
                      size_t err_len)
{
    char path[4200];
    FILE *f = mst_study_out_open(o, "report.html", err, err_len);
    if (!f)
        return -1;
    time_t now = time(NULL);
    char when[64];
    strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S UTC", gmtime(&now));
    fprintf(f, "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>aerocosim study</title>\n<style>body{font-"
               "family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:collapse}td,th{border:1px solid "
               "#999;padding:2px 6px;text-align:right}.fig{margin:1em 0}code{font-size:90%%}</style></head><body>\n");
    fprintf(f, "<h1>aerocosim study of ");
    html_text(f, in->case_dir);
    fprintf(f, "</h1>\n<p>aerocosim %s; written %s; wall time of this run %.1f s; %d MPI rank(s) x %d local "
               "process(es).</p>\n",
            MST_STUDY_VERSION, when, in->seconds, in->ranks, in->jobs);
    fprintf(f, "<h2>Fixed profile</h2>\n");
    if (mst_study_out_path(o, "fixed_profile.md", path, sizeof path) == 0)
        md_table_as_html(f, path);
    fprintf(f, "<h2>Optimised profile</h2>\n<p>Each design's profile optimised alone (<code>optimise --objective "
               "profile</code>: the 12 mission variables, the structure fixed, trip fuel objective, landing fuel, MTOW, "
               "ceiling and range rows) and flown.</p>\n");
    if (!in->profiles)
        fputs("<p>Not run in this study (--no-profiles).</p>\n", f);
    else if (mst_study_out_path(o, "optimised_profile.md", path, sizeof path) == 0)
        md_table_as_html(f, path);
    fprintf(f, "<h2>Figures</h2>\n");
    if (mst_study_out_path(o, "profiles.svg", path, sizeof path) == 0)
        inline_svg(f, path);
    if (in->profiles && mst_study_out_path(o, "optimised_profiles.svg", path, sizeof path) == 0)
        inline_svg(f, path);
    if (mst_study_out_path(o, "span_2g5.svg", path, sizeof path) == 0)
        inline_svg(f, path);
    if (n_pr > 0 && mst_study_out_path(o, "payload_range.svg", path, sizeof path) == 0)
        inline_svg(f, path);
    else
        fputs("<p>Payload-range: not run in this study (--no-payload-range, or its tasks failed).</p>\n", f);
    for (int i = -1; i < in->n_obj; ++i) {
        char name[128];
        const char *label = i < 0 ? "initial" : in->obj[i];
        snprintf(name, sizeof name, "thickness_%s.svg", label);
        if (mst_study_out_path(o, name, path, sizeof path) == 0 && exists(path)) {
            fprintf(f, "<h3>Thickness map, %s design</h3>\n", label);
            inline_svg(f, path);
        }
    }
    fprintf(f, "<h2>Accuracy against cost of the mission integration</h2>\n");
    if (have_acc && mst_study_out_path(o, "accuracy.csv", path, sizeof path) == 0) {
        char *t = slurp(path);
        fputs("<pre>", f);
        if (t)
            html_text(f, t);
        fputs("</pre>\n", f);
        free(t);
    } else
        fputs("<p>Not run in this study (--no-accuracy).</p>\n", f);
    fprintf(f, "<h2>What was run</h2>\n<p><code>");
    html_text(f, in->command_line);
    fprintf(f, "</code></p>\n<table><tr><th>task</th><th>command</th><th>status</th><th>time [s]</th></tr>\n");
    for (int i = 0; i < in->plan->n; ++i) {
        const mst_study_task *t = &in->plan->t[i];
        fprintf(f, "<tr><td>");
        html_text(f, t->name);
        fprintf(f, "</td><td style=\"text-align:left\"><code>aerocosim");
        for (int a = 0; a < t->argc; ++a) {
            fputc(' ', f);
            html_text(f, t->arg[a]);
        }
        const char *st = t->status == 0 ? (t->ran ? "done" : "finished before (kept)") : t->status < 0 ? "other rank or not run" : "FAILED";
        fprintf(f, "</code></td><td>%s", t->dep_failed ? "not run: " : st);
        if (t->dep_failed) {
            html_text(f, in->plan->t[t->dep].name);
            fputs(" failed", f);
        }
        if (t->status > 0)
            fprintf(f, " (exit %d)", t->status);
        if (t->ran)
            fprintf(f, "</td><td>%.1f</td></tr>\n", t->seconds);
        else
            fprintf(f, "</td><td>-</td></tr>\n");
    }
    fprintf(f, "</table>\n</body></html>\n");
    return mst_study_out_close(f, "report.html", err, err_len);
}

int mst_study_report_write(const mst_study_report_in *in, char *err, size_t err_len)
{
    char dir[4200], path[4300], name[256];
    static row rows[MAX_ROWS], orows[MAX_ROWS];
    mst_study_design ini;
    snprintf(dir, sizeof dir, "%s/design-initial", in->work);
    if (mst_study_design_read(dir, &ini, err, err_len) != 0)
        return -1;
    if (ini.mission_error[0]) {
        snprintf(err, err_len, "%s: the initial design's reference mission could not be flown: %s", dir,
                 ini.mission_error);
        return -1;
    }
    const int n = read_rows(in, "design-", rows), no = in->profiles ? read_rows(in, "oprof-", orows) : 0;
    qsort(rows, (size_t)n, sizeof rows[0], cmp_trip);
    qsort(orows, (size_t)no, sizeof orows[0], cmp_trip);
    mst_study_out *o = mst_study_out_begin(in->out, in->case_dir, "study", err, err_len);
    if (!o)
        return -1;
    char intro[256];
    snprintf(intro, sizeof intro, "Designs re-flown on the fixed reference profile (same program, initial design's "
                                  "take-off fuel %.1f kg)", ini.fuel0);
    int rc = write_tables(o, "fixed_profile", intro, rows, n, &ini, err, err_len);
    if (rc == 0 && in->profiles)
        rc = write_tables(o, "optimised_profile",
                          "Designs flown on their own optimised profiles (`optimise --objective profile`: the 12 "
                          "mission variables, take-off fuel included)", orows, no, &ini, err, err_len);
    if (rc == 0)
        rc = write_figures(o, in->work, "design-", rows, n, err, err_len);
    if (rc == 0 && in->profiles)
        rc = write_figures(o, in->work, "oprof-", orows, no, err, err_len);
    /* the initial design's thickness maps (the optimised designs' come with their optimisations' results) */
    snprintf(path, sizeof path, "%s/design-initial/thickness.svg", in->work);
    if (rc == 0 && exists(path))
        rc = copy_file(o, path, "thickness_initial.svg", err, err_len);
    /* the optimisations' own results */
    static const char *const own[][2] = {{"design.json", "design_%s.json"}, {"history.csv", "history_%s.csv"},
                                         {"thickness.svg", "thickness_%s.svg"}, {"summary.txt", "optimise_%s.txt"}};
    for (int i = 0; rc == 0 && i < in->n_obj; ++i)
        for (int k = 0; rc == 0 && k < 4; ++k) {
            snprintf(path, sizeof path, "%s/opt-%s/%s", in->work, in->obj[i], own[k][0]);
            snprintf(name, sizeof name, own[k][1], in->obj[i]);
            if (exists(path))
                rc = copy_file(o, path, name, err, err_len);
        }
    /* the profile optimisations' designs (flyable with `aerocosim mission --design`) and histories */
    static const char *const prof[][2] = {{"design.json", "profile_design_%s.json"},
                                          {"history.csv", "profile_history_%s.csv"}};
    for (int i = -1; rc == 0 && in->profiles && i < in->n_obj; ++i)
        for (int k = 0; rc == 0 && k < 2; ++k) {
            const char *label = i < 0 ? "initial" : in->obj[i];
            snprintf(path, sizeof path, "%s/prof-%s/%s", in->work, label, prof[k][0]);
            snprintf(name, sizeof name, prof[k][1], label);
            if (exists(path))
                rc = copy_file(o, path, name, err, err_len);
        }
    /* accuracy ladder and payload-range */
    /* accuracy.csv: the derivatives' ladder (trip fuel and gradient errors, time) of `mission --convergence`;
     * accuracy_trip_fuel.csv: its trip-fuel table of the three schemes */
    snprintf(path, sizeof path, "%s/accuracy/convergence_derivatives.csv", in->work);
    int have_acc = exists(path);
    if (rc == 0 && have_acc)
        rc = copy_file(o, path, "accuracy.csv", err, err_len);
    snprintf(path, sizeof path, "%s/accuracy/convergence.csv", in->work);
    if (rc == 0 && exists(path))
        rc = copy_file(o, path, "accuracy_trip_fuel.csv", err, err_len);
    static const char *const pr_labels[2] = {"initial", "fuel"};
    mst_payload_result pr[2];
    const mst_payload_result *prp[2];
    const char *lab[2];
    int n_pr = 0;
    for (int k = 0; rc == 0 && k < 2; ++k) {
        snprintf(path, sizeof path, "%s/pr-%s/payload_range.csv", in->work, pr_labels[k]);
        if (!exists(path))
            continue;
        if ((rc = mst_payload_read_csv(path, &pr[n_pr], err, err_len)) != 0)
            break;
        snprintf(name, sizeof name, "payload_range_%s.csv", pr_labels[k]);
        rc = copy_file(o, path, name, err, err_len);
        prp[n_pr] = &pr[n_pr];
        lab[n_pr++] = pr_labels[k];
    }
    if (rc == 0 && n_pr > 0 && mst_study_out_path(o, "payload_range.svg", path, sizeof path) == 0)
        rc = mst_payload_write_svg(path, prp, lab, (size_t)n_pr, err, err_len);
    if (rc == 0)
        rc = write_html(o, in, have_acc, n_pr, err, err_len);
    if (rc == 0)
        return mst_study_out_commit(&o, err, err_len);
    mst_study_out_abort(&o);
    return -1;
}
