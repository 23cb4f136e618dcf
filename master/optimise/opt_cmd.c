/* opt_cmd.c: `aerocosim optimise CASE --objective ...`: Ipopt over the wing-box design, resumable, results
 * written completely or not at all.
 *
 * Work folder DIR.work/ (beside the result folder DIR): problem.json (objective, trim formulation, load
 * cases, variable count: a resume must match it), checkpoint.json (after every iteration), journal.bin
 * (every evaluation: a resume retraces the run from it exactly, opt_journal.h) and Ipopt's log of each run
 * (ipopt_from<k>.log). It survives a kill or Ctrl-C so that --resume continues; it is
 * removed once a converged result is in place (kept after an iteration limit, so a resume with a larger
 * --max-iter continues). The result DIR (design.json, history.csv, ipopt.log, convergence.svg,
 * thickness.svg, summary.txt) is written through mst_result_dir (temporary sibling, atomic swap; refuses
 * the case folder and folders that are not earlier results).
 * Exit status: 0 converged (or stopped by --max-iter: results written, status says so), 1 failure,
 * 2 usage, 130 interrupted (checkpoint written; rerun with --resume).
 */
#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mst_cmd_common.h"
#include "mst_cleanup.h"
#include "mst_design.h"
#include "mst_mission.h"
#include "mst_result_dir.h"
#include "mst_svg.h"
#include "opt_checkpoint.h"
#include "opt_commands.h"
#include "opt_ipopt.h"
#include "opt_svg_map.h"
#include "opt_study.h"

void opt_cmd_optimise_help(void)
{
    printf("usage: aerocosim optimise <case dir> --objective owe|drag2|drag6|ld2|ld6|breguet|fuel|range|fuel+profile|profile\n"
           "                          [--trim nested|study] [--design FILE] [--out DIR] [--max-iter N] [--tol T]\n"
           "                          [--load-cases LC01,LC02,...] [--constraints patches|patch-ks|type-ks]\n"
           "                          [--resume] [--fmu-dir DIR] [--verbose]\n"
           "  Minimises the objective over Structure's design variables (and, with --trim study, every load\n"
           "  case's alpha and delta_e with the trim residuals as equality constraints) subject to every\n"
           "  per-patch criterion of every load case <= 0 and every load case's station rotations within the\n"
           "  case's rotation_max_deg, with Ipopt (exact gradients, L-BFGS Hessian).\n"
           "  --design FILE   start from this design.json instead of the FMU's initial design\n"
           "  --out DIR       results (default out/<case>-optimise-<objective>): design.json, history.csv,\n"
           "                  ipopt.log, convergence.svg, thickness.svg, summary.txt; work files in DIR.work/\n"
           "  --max-iter N    total Ipopt iterations, resumes included (default 200)\n"
           "  --tol T         Ipopt's tol on the scaled KKT conditions (default 1e-6)\n"
           "  --load-cases    constrain only these load cases (default: all of load_cases.json)\n"
           "  profile: the mission variables only (initial fuel, thrust settings, climb and cruise ends), the\n"
           "  structure fixed at --design, no load case; fuel+profile: the structure and the mission variables.\n"
           "  Both write design.json's \"mission\" section: `aerocosim mission --design` flies that profile.\n"
           "  --constraints   the criteria rows: patches (each load case's every patch), patch-ks (default:\n"
           "                  per patch, a KS over the load cases), type-ks (per load case and criterion kind)\n"
           "  --mission-steps N, --mission-scheme euler|heun|simpson\n"
           "                  fuel, range, fuel+profile, profile: the mission's communication steps (default 100) and coupling scheme\n"
           "                  (default euler; heun and simpson without split steps), on the start design's grid\n"
           "  --mission-t-est S  the grid's mission-time estimate instead of the start design's (h = S / N; the\n"
           "                  study passes its initial design's, so that every design is flown on one grid)\n"
           "  --mission-reserve KG  the minimum landing fuel instead of the case's start.min_landing_fuel_kg (the\n"
           "                  study passes its initial design's landing fuel on the study's grid)\n"
           "  --resume        continue from DIR.work/checkpoint.json (after a kill, Ctrl-C or --max-iter)\n"
           "  Ctrl-C (SIGINT) or SIGTERM: the current iteration's checkpoint is written, exit status 130.\n");
}

typedef struct opt_cmd_opts {
    mst_cmd_opts base;
    opt_study_settings study;
    int max_iter, resume;
    double tol;
} opt_cmd_opts;

static int opt_cmd_parse(int argc, char **argv, opt_cmd_opts *o)
{
    memset(o, 0, sizeof *o);
    o->max_iter = 200;
    o->tol = 1e-6;
    o->study.constraints = OPT_CON_PATCH_KS; /* master/optimise/README.md, Decisions: measured */
    int have_obj = 0;
    /* the shared options go to mst_cmd_parse; ours are taken out first */
    char **rest = malloc((size_t)(argc + 1) * sizeof *rest);
    if (!rest) return 2;
    int nr = 0;
    rest[nr++] = argv[0];
    for (int i = 1; i < argc; ++i) {
        const char *a = argv[i];
        const int has = i + 1 < argc;
        if (strcmp(a, "--objective") == 0 && has) {
            if (opt_objective_parse(argv[++i], &o->study.objective)) {
                fprintf(stderr, "aerocosim optimise: --objective \"%s\": must be owe, drag2, drag6, ld2, ld6, breguet, "
                                "fuel, range or fuel+profile\n", argv[i]);
                free(rest);
                return 2;
            }
            have_obj = 1;
        } else if (strcmp(a, "--trim") == 0 && has) {
            ++i;
            if (strcmp(argv[i], "nested") == 0) o->study.trim = OPT_TRIM_NESTED;
            else if (strcmp(argv[i], "study") == 0) o->study.trim = OPT_TRIM_STUDY;
            else {
                fprintf(stderr, "aerocosim optimise: --trim \"%s\": must be nested or study\n", argv[i]);
                free(rest);
                return 2;
            }
        } else if (strcmp(a, "--max-iter") == 0 && has) {
            char *end = NULL;
            long v = strtol(argv[++i], &end, 10);
            if (!end || *end || v < 0 || v > 100000) {
                fprintf(stderr, "aerocosim optimise: --max-iter \"%s\": must be an integer in 0..100000\n", argv[i]);
                free(rest);
                return 2;
            }
            o->max_iter = (int)v;
        } else if (strcmp(a, "--tol") == 0 && has) {
            if (mst_cmd_real_arg("optimise", a, argv[++i], 0.0, 1.0, "a number in (0, 1]", &o->tol)) {
                free(rest);
                return 2;
            }
        } else if (strcmp(a, "--mission-steps") == 0 && has) {
            char *end = NULL;
            long v = strtol(argv[++i], &end, 10);
            if (!end || *end || v < 1 || v > 100000) {
                fprintf(stderr, "aerocosim optimise: --mission-steps \"%s\": must be an integer in 1..100000\n", argv[i]);
                free(rest);
                return 2;
            }
            o->study.mission_steps = (int)v;
        } else if (strcmp(a, "--mission-t-est") == 0 && has) {
            if (mst_cmd_real_arg("optimise", a, argv[++i], 0.0, 1e7, "a time in s, > 0", &o->study.mission_t_est)) {
                free(rest);
                return 2;
            }
        } else if (strcmp(a, "--mission-reserve") == 0 && has) {
            if (mst_cmd_real_arg("optimise", a, argv[++i], 0.0, 1e6, "a fuel mass in kg, > 0",
                                 &o->study.mission_reserve)) {
                free(rest);
                return 2;
            }
        } else if (strcmp(a, "--mission-scheme") == 0 && has) {
            ++i;
            if (strcmp(argv[i], "euler") == 0) o->study.mission_scheme = MST_MISSION_EULER;
            else if (strcmp(argv[i], "heun") == 0) o->study.mission_scheme = MST_MISSION_HEUN;
            else if (strcmp(argv[i], "simpson") == 0) o->study.mission_scheme = MST_MISSION_SIMPSON;
            else {
                fprintf(stderr, "aerocosim optimise: --mission-scheme \"%s\": must be euler, heun or simpson\n", argv[i]);
                free(rest);
                return 2;
            }
        } else if (strcmp(a, "--constraints") == 0 && has) {
            if (opt_con_mode_parse(argv[++i], &o->study.constraints)) {
                fprintf(stderr, "aerocosim optimise: --constraints \"%s\": must be patches, patch-ks or type-ks\n",
                        argv[i]);
                free(rest);
                return 2;
            }
        } else if (strcmp(a, "--load-cases") == 0 && has)
            o->study.load_cases = argv[++i];
        else if (strcmp(a, "--resume") == 0)
            o->resume = 1;
        else
            rest[nr++] = argv[i];
    }
    rest[nr] = NULL;
    int rc = mst_cmd_parse(nr, rest, &o->base, opt_cmd_optimise_help);
    free(rest);
    if (rc) return rc;
    if (!have_obj) {
        fprintf(stderr, "aerocosim optimise: --objective is required\n");
        opt_cmd_optimise_help();
        return 2;
    }
    o->study.verbose = o->base.verbose;
    return 0;
}

/* ---- the work folder's problem.json: what a resume must match ---- */
static cJSON *opt_problem_json(const opt_cmd_opts *o, const char *case_dir, int n, int m)
{
    cJSON *j = cJSON_CreateObject();
    if (!j) return NULL;
    cJSON_AddStringToObject(j, "case", case_dir);
    cJSON_AddStringToObject(j, "objective", opt_objective_name(o->study.objective));
    cJSON_AddStringToObject(j, "trim", o->study.trim == OPT_TRIM_STUDY ? "study" : "nested");
    cJSON_AddStringToObject(j, "load_cases", o->study.load_cases ? o->study.load_cases : "all");
    cJSON_AddStringToObject(j, "constraints", opt_con_mode_name(o->study.constraints));
    cJSON_AddStringToObject(j, "design", o->base.design ? o->base.design : "initial");
    cJSON_AddNumberToObject(j, "mission_steps", o->study.mission_steps);
    cJSON_AddNumberToObject(j, "mission_scheme", o->study.mission_scheme);
    cJSON_AddNumberToObject(j, "mission_t_est", o->study.mission_t_est);
    cJSON_AddNumberToObject(j, "mission_reserve", o->study.mission_reserve);
    cJSON_AddNumberToObject(j, "n", n);
    cJSON_AddNumberToObject(j, "m", m);
    return j;
}

static int opt_problem_check(const char *path, const cJSON *want, char *err, size_t err_len)
{
    FILE *f = fopen(path, "rb");
    char buf[8192];
    size_t n = f ? fread(buf, 1, sizeof buf - 1, f) : 0;
    if (f) fclose(f);
    buf[n] = '\0';
    cJSON *have = f ? cJSON_Parse(buf) : NULL;
    if (!have) {
        snprintf(err, err_len, "--resume: %s missing or unreadable (nothing to resume)", path);
        return -1;
    }
    const cJSON *e;
    int rc = 0;
    cJSON_ArrayForEach(e, want)
    {
        const cJSON *h = cJSON_GetObjectItemCaseSensitive(have, e->string);
        if (!h || !cJSON_Compare(h, e, 1)) {
            char *hv = h ? cJSON_PrintUnformatted(h) : NULL, *wv = cJSON_PrintUnformatted(e);
            snprintf(err, err_len, "--resume: %s: field \"%s\" is %s, this run has %s", path, e->string,
                     hv ? hv : "(missing)", wv ? wv : "?");
            free(hv);
            free(wv);
            rc = -1;
            break;
        }
    }
    cJSON_Delete(have);
    return rc;
}

static int opt_write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f) return -1;
    int bad = fputs(text, f) < 0;
    return (fclose(f) || bad) ? -1 : 0;
}

/* Appends the ipopt_from*.log of the work folder from first_start to last_start, in iteration order, into
 * one file (a resume that retraced the run from its journal logged every iteration itself: first_start =
 * last_start then). */
static int opt_join_logs(const char *work, const char *out_path, int first_start, int last_start)
{
    FILE *o = fopen(out_path, "w");
    if (!o) return -1;
    char p[1600], buf[65536];
    for (int k = first_start; k <= last_start; ++k) {
        snprintf(p, sizeof p, "%s/ipopt_from%d.log", work, k);
        FILE *i = fopen(p, "rb");
        if (!i) continue;
        fprintf(o, "==== Ipopt run starting at iteration %d ====\n", k);
        size_t n;
        while ((n = fread(buf, 1, sizeof buf, i)) > 0) fwrite(buf, 1, n, o);
        fclose(i);
    }
    return fclose(o);
}

static int opt_write_results(const char *dir, const opt_cmd_opts *o, opt_study *st, const double *x,
                             const opt_result *r, double owe0, double seconds, char *err, size_t err_len,
                             const char *work)
{
    char tmp[1400], path[1600] = "";
    mst_result_dir *rd = mst_result_begin(dir, o->base.case_dir, "optimise", err, err_len);
    if (!rd) return -1;
    snprintf(tmp, sizeof tmp, "%s", mst_result_path(rd));
    const opt_problem *p = opt_study_problem(st);
    const int nx = opt_study_n_design(st), ns = opt_study_n_structure(st);
    double mission[MST_DMS_N_DESIGN];
    const int has_mission = opt_study_mission_design(st, x, mission);
    double *xst = malloc(((size_t)ns + 1) * sizeof *xst); /* the whole structure (profile: the fixed one) */
    if (!xst) goto fail_io;
    opt_study_structure(st, x, xst);
    /* design.json */
    {
        const char **names = malloc(((size_t)ns + 1) * sizeof *names);
        char (*nbuf)[16] = malloc(((size_t)ns + 1) * sizeof *nbuf);
        cJSON *info = cJSON_CreateObject();
        int bad = !names || !nbuf || !info;
        for (int k = 0; !bad && k < ns; ++k) {
            snprintf(nbuf[k], sizeof nbuf[k], "x[%d]", k); /* Structure's input names */
            names[k] = nbuf[k];
        }
        if (!bad) {
            cJSON_AddStringToObject(info, "command", "aerocosim optimise");
            cJSON_AddStringToObject(info, "objective", opt_objective_name(o->study.objective));
            cJSON_AddStringToObject(info, "trim", o->study.trim == OPT_TRIM_STUDY ? "study" : "nested");
            cJSON_AddStringToObject(info, "status", opt_status_name(r->status));
            cJSON_AddNumberToObject(info, "iterations", r->n_hist ? r->hist[r->n_hist - 1].iter : 0);
            cJSON_AddNumberToObject(info, "iterate", r->iter_x); /* whose x this is (the last or the best) */
            cJSON_AddNumberToObject(info, "owe_kg", r->n_hist ? r->hist[r->iter_x].extra[0] : NAN);
            cJSON_AddNumberToObject(info, "max_violation", r->max_violation);
            if (p->n_extra > 1) cJSON_AddNumberToObject(info, "trip_fuel_kg", r->n_hist ? r->hist[r->iter_x].extra[1] : NAN);
            const int n_other = p->n - (has_mission ? opt_study_n_mission(st) : 0); /* mission ones: own section */
            if (nx < n_other) { /* the study's trim variables (rad; every analysis re-trims) and range's cruise
                                 * length (m), for information: named by opt_study_var_name */
                cJSON *t = cJSON_CreateObject();
                for (int k = nx; t && k < n_other; ++k) cJSON_AddItemToObject(t, opt_study_var_name(st, k), mst_json_exact_number(x[k]));
                if (t) cJSON_AddItemToObject(info, "other_variables", t);
            }
            snprintf(path, sizeof path, "%s/design.json", tmp);
            bad = mst_design_write_mission(path, names, xst, (size_t)ns, has_mission ? mission : NULL, info, err,
                                           err_len) != 0;
        }
        free(names);
        free(nbuf);
        cJSON_Delete(info);
        if (bad) goto fail;
    }
    /* history.csv */
    snprintf(path, sizeof path, "%s/history.csv", tmp);
    FILE *f = fopen(path, "w");
    if (!f) goto fail_io;
    fprintf(f, "iteration,restoration,objective,infeasibility,ipopt_inf_pr,optimality,mu,owe_kg,trip_fuel_kg,time_s\n");
    for (int k = 0; k < r->n_hist; ++k) {
        const opt_iter *it = &r->hist[k];
        char trip[40] = ""; /* empty where no mission is flown */
        if (p->n_extra > 1 && isfinite(it->extra[1])) snprintf(trip, sizeof trip, "%.10g", it->extra[1]);
        fprintf(f, "%d,%d,%.12g,%.6e,%.6e,%.6e,%.6e,%.10g,%s,%.3f\n", it->iter, it->alg_mod, it->f, it->viol,
                it->inf_pr, it->inf_du, it->mu, it->extra[0], trip, it->time);
    }
    if (fclose(f)) goto fail_io;
    snprintf(path, sizeof path, "%s/ipopt.log", tmp);
    if (opt_join_logs(work, path, r->ipopt_iter0 == 0 ? r->start_iter : 0, r->start_iter)) goto fail_io;
    /* convergence.svg: objective, log10 infeasibility and optimality against the iteration */
    {
        const int nh = r->n_hist;
        double *it = malloc((size_t)(nh ? nh : 1) * 4 * sizeof *it);
        if (!it) goto fail_io;
        double *ob = it + nh, *ip = ob + nh, *du = ip + nh;
        for (int k = 0; k < nh; ++k) {
            it[k] = r->hist[k].iter;
            ob[k] = r->hist[k].extra[p->n_extra > 1 ? 1 : 0]; /* trip fuel where flown, else OWE */
            ip[k] = log10(fmax(r->hist[k].viol, 1e-16));
            du[k] = log10(fmax(r->hist[k].inf_du, 1e-16));
        }
        const int trip = p->n_extra > 1;
        mst_svg_series s1 = {it, ob, (size_t)nh, trip ? "trip fuel" : "OWE"}, s2 = {it, ip, (size_t)nh, "max constraint violation"},
                       s3 = {it, du, (size_t)nh, "dual infeasibility (scaled)"};
        mst_svg_panel pn[3] = {{trip ? "trip fuel (kg)" : "OWE (kg)", &s1, 1}, {"log10 max violation", &s2, 1}, {"log10 optimality", &s3, 1}};
        char title[256];
        snprintf(title, sizeof title, "aerocosim optimise --objective %s: convergence history",
                 opt_objective_name(o->study.objective));
        snprintf(path, sizeof path, "%s/convergence.svg", tmp);
        const int bad = mst_svg_write(path, title, "iteration", pn, 3, err, err_len) != 0;
        free(it);
        if (bad) goto fail;
    }
    /* thickness.svg: upper skin, lower skin, spar webs (mm), stringer areas (mm^2) by patch */
    snprintf(path, sizeof path, "%s/thickness.svg", tmp);
    if (opt_svg_design_write(path, xst, ns, err, err_len))
        goto fail;
    /* summary.txt */
    {
        char s[2048];
        const double owe1 = r->n_hist ? r->hist[r->iter_x].extra[0] : NAN;
        snprintf(s, sizeof s,
                 "objective %s, trim %s\nstatus %s (Ipopt %d)\niterations %d (this run from %d)\n"
                 "OWE %.3f kg -> %.3f kg (%+.3f kg)\nmax constraint violation %.3e\n"
                 "analyses %d, derivative evaluations %d, evaluation errors %d\ntime %.1f s (this run)\n",
                 opt_objective_name(o->study.objective), o->study.trim == OPT_TRIM_STUDY ? "study" : "nested",
                 opt_status_name(r->status), r->ipopt_status, r->n_hist ? r->hist[r->n_hist - 1].iter : 0,
                 r->start_iter, owe0, owe1, owe1 - owe0, r->max_violation, r->n_eval, r->n_deriv, r->n_eval_errors,
                 seconds);
        if (p->n_extra > 1 && r->n_hist) {
            const size_t l = strlen(s);
            snprintf(s + l, sizeof s - l, "trip fuel %.3f kg -> %.3f kg (%+.3f kg)%s\n", r->hist[0].extra[1],
                     r->hist[r->iter_x].extra[1], r->hist[r->iter_x].extra[1] - r->hist[0].extra[1],
                     r->iter_x != r->hist[r->n_hist - 1].iter ? " at the best feasible iterate" : "");
        }
        snprintf(path, sizeof path, "%s/summary.txt", tmp);
        if (opt_write_text(path, s)) goto fail_io;
        fputs(s, stdout);
    }
    free(xst);
    return mst_result_commit(&rd, err, err_len) ? -1 : 0;
fail_io:
    snprintf(err, err_len, "writing %.1600s failed: %s", path, strerror(errno));
fail:
    free(xst);
    mst_result_abort(&rd);
    return -1;
}

int opt_cmd_optimise(int argc, char **argv)
{
    opt_cmd_opts o;
    int prc = opt_cmd_parse(argc, argv, &o);
    if (prc) return prc;
    char out_default[1200], work[1300], ck[1400], log[1500], prob[1400], journal[1400], err[8192] = "";
    if (!o.base.out_dir) {
        char tmp[1024];
        snprintf(tmp, sizeof tmp, "%s", o.base.case_dir);
        size_t l = strlen(tmp);
        while (l > 1 && tmp[l - 1] == '/') tmp[--l] = '\0';
        const char *base = strrchr(tmp, '/');
        mkdir("out", 0755);
        snprintf(out_default, sizeof out_default, "out/%s-optimise-%s", base ? base + 1 : tmp,
                 opt_objective_name(o.study.objective));
        o.base.out_dir = out_default;
    }
    snprintf(work, sizeof work, "%s.work", o.base.out_dir);
    snprintf(ck, sizeof ck, "%s/checkpoint.json", work);
    snprintf(prob, sizeof prob, "%s/problem.json", work);
    snprintf(journal, sizeof journal, "%s/journal.bin", work);
    mst_case *c = NULL;
    mst_system *s = NULL;
    opt_study *st = NULL;
    opt_result r;
    memset(&r, 0, sizeof r);
    double *x = NULL;
    cJSON *pj = NULL;
    int rc = 1;
    const double t0 = mst_cmd_now();
    if (mst_cmd_open(&o.base, &c, &s)) return 1;
    char samples[1500];
    snprintf(samples, sizeof samples, "%s/samples.json", work);
    o.study.samples_file = samples;
    if (!o.resume) { /* a fresh start: the work folder of an earlier run goes */
        struct stat sb;
        if ((stat(work, &sb) == 0 && mst_rmtree(work)) || mkdir(work, 0755)) {
            fprintf(stderr, "aerocosim optimise: cannot make a fresh work folder %s: %s\n", work, strerror(errno));
            goto out;
        }
    }
    fprintf(stderr, "optimise: setting up %s (objective %s, trim %s): trimming the load cases of the start design\n",
            o.base.case_dir, opt_objective_name(o.study.objective), o.study.trim == OPT_TRIM_STUDY ? "study" : "nested");
    st = opt_study_create(s, c, &o.study, err, sizeof err);
    if (!st) {
        fprintf(stderr, "aerocosim optimise: %s\n", err);
        goto out;
    }
    const opt_problem *p = opt_study_problem(st);
    double owe0;
    x = malloc((size_t)p->n * sizeof *x);
    if (!x || opt_study_owe(st, opt_study_x0(st), &owe0)) {
        fprintf(stderr, "aerocosim optimise: %s\n", x ? opt_study_error(st) : "out of memory");
        goto out;
    }
    memcpy(x, opt_study_x0(st), (size_t)p->n * sizeof *x);
    {
        char cname[128];
        const double v0 = opt_study_initial_violation(st, cname, sizeof cname);
        if (v0 > 0)
            fprintf(stderr, "optimise: infeasible start: %s = %.4g > 0 (largest violation); Ipopt starts from it\n",
                    cname, v0);
        fprintf(stderr, "optimise: %d variables, %d constraints (%d Jacobian nonzeros), start OWE %.3f kg, largest "
                        "criterion %s = %.4g\n",
                p->n, p->m, p->nnz, owe0, cname, v0);
    }
    pj = opt_problem_json(&o, o.base.case_dir, p->n, p->m);
    if (!pj) goto out;
    if (o.resume) {
        if (opt_problem_check(prob, pj, err, sizeof err)) {
            fprintf(stderr, "aerocosim optimise: %s\n", err);
            goto out;
        }
    } else {
        char *text = cJSON_Print(pj);
        if (!text || opt_write_text(prob, text)) {
            fprintf(stderr, "aerocosim optimise: cannot create the work folder %s: %s\n", work, strerror(errno));
            free(text);
            goto out;
        }
        free(text);
    }
    int start = 0;
    if (o.resume) {
        opt_checkpoint cp;
        if (opt_checkpoint_read(ck, &cp, err, sizeof err)) {
            fprintf(stderr, "aerocosim optimise: --resume: %s\n", err);
            goto out;
        }
        start = cp.iter;
        opt_checkpoint_free(&cp);
    }
    snprintf(log, sizeof log, "%s/ipopt_from%d.log", work, start);
    opt_settings set;
    opt_settings_default(&set);
    set.max_iter = o.max_iter;
    set.tol = o.tol;
    set.log_file = log;
    set.checkpoint = ck;
    set.journal = journal;
    set.resume = o.resume;
    set.progress = stderr;
    /* As many L-BFGS pairs as variables (full memory; Ipopt's default is 6). Measured (master/optimise/
     * README.md), owe on all ten load cases: converged (Ipopt 0) in 174 iterations, 40,785.223 kg, with 266
     * pairs; not converged after 300 with 100 (40,786 kg, wandering after iteration ~225) or 20 (40,854 kg,
     * mu stuck near 1e-2); LC02 alone in 94 iterations with 100 or 266 against 149 with 20 (the same
     * 39,549.920 kg). The filter's ceiling stays Ipopt's: theta_max_fact 1 (a near-feasible path) was
     * measured on LC02: 41,387 kg after 22 iterations against 39,654 kg after 40 with the default, whose
     * intermediate iterates violate the criteria by up to 3 but recover. */
    set.lbfgs_history = p->n;
    /* profile objectives: the discrete mission is only piecewise smooth in the program (a segment switch
     * crossing a grid point moves the held drag; opt_study.h) and the iterates wander in and out of the
     * mission rows, so the result is the best feasible iterate (the reference program is one) */
    if (o.study.objective == OPT_OBJ_PROFILE || o.study.objective == OPT_OBJ_FUEL_PROFILE) set.keep_best = 1e-6;
    set.strict_bounds = 1; /* Structure refuses a design outside its gauges (opt_ipopt.c) */
    const double t1 = mst_cmd_now();
    if (opt_solve(p, &set, x, &r)) {
        fprintf(stderr, "aerocosim optimise: %s\n", r.message);
        goto out;
    }
    const double secs = mst_cmd_now() - t1;
    fprintf(stderr, "optimise: %s after iteration %d (%.1f s, %d analyses, %d derivative evaluations, %d evaluation "
                    "errors)\n",
            opt_status_name(r.status), r.n_hist ? r.hist[r.n_hist - 1].iter : 0, secs, r.n_eval, r.n_deriv,
            r.n_eval_errors);
    if (r.n_hist && r.iter_x != r.hist[r.n_hist - 1].iter)
        fprintf(stderr, "optimise: the result is iteration %d's iterate (the best feasible one)\n", r.iter_x);
    if (r.status == OPT_INTERRUPTED) {
        fprintf(stderr, "optimise: interrupted; the checkpoint of iteration %d is in %s: continue with --resume\n",
                r.n_hist ? r.hist[r.n_hist - 1].iter : 0, ck);
        rc = 130;
        goto out;
    }
    if (r.status == OPT_STOPPED)
        fprintf(stderr, "optimise: %s%s%s; the result is the best feasible iterate (iteration %d)\n", r.message,
                opt_study_error(st)[0] ? "; last analysis: " : "", opt_study_error(st), r.iter_x);
    if (r.status == OPT_FAILED) {
        fprintf(stderr, "aerocosim optimise: %s%s%s\n", r.message, opt_study_error(st)[0] ? "; last analysis: " : "",
                opt_study_error(st));
        goto out;
    }
    if (opt_write_results(o.base.out_dir, &o, st, x, &r, owe0, secs, err, sizeof err, work)) {
        fprintf(stderr, "aerocosim optimise: %s\n", err);
        goto out;
    }
    if (r.status == OPT_CONVERGED || r.status == OPT_ACCEPTABLE) mst_rmtree(work);
    printf("results in %s/ (%.1f s in all)\n", o.base.out_dir, mst_cmd_now() - t0);
    rc = 0;
out:
    cJSON_Delete(pj);
    opt_result_free(&r);
    free(x);
    opt_study_free(&st);
    mst_system_close(&s);
    mst_case_free(&c);
    return rc;
}
