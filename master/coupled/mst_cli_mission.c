/* mst_cli_mission.c: `aerocosim mission <case>`: the fully coupled reference mission, its sample points and
 * Breguet range, and (--convergence) trip fuel against the number of communication steps per scheme.
 *
 * Convergence table: N = 20, 40, 80, 160, 320 for Euler, Heun and Simpson, every run with the same step
 * rule h = T_est / N; the reference is Simpson at 1280 steps (4 x the largest N: once asymptotic its own
 * error is about 1/16 of Simpson's at 320). Observed order between successive N: log2(e(N) / e(2N)). The climb's
 * short segments (26..60 s) are shorter than h up to N ~ 700, so the table is pre-asymptotic for them
 * (coupled.mission.polar shows the asymptotic orders). About 12,000 trimmed analyses: minutes, with progress.
 * Derivative table (also with --convergence; mst_deriv_mission_coupled.h): for Euler, Heun and Simpson at
 * N = 20, 40, ... up to --convergence-max (default 1280), trip fuel, d(trip fuel)/d(initial fuel) and
 * d(trip fuel)/d(x[0]) (Structure's root upper-skin panel thickness, fmus/structure/README.md) by the
 * reverse sweep, their errors against Simpson at the largest N, and the time of the recorded flight and
 * the sweep; the schemes as above (switch splitting on), the initial fuel held at the case's, the grid fixed
 * by the base T_est. Each point also takes its point adjoint: the full table is hours of work on the
 * project's machine.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fmi2_types.h"
#include "mst_case.h"
#include "mst_cmd_common.h"
#include "mst_commands.h"
#include "mst_deriv_mission_coupled.h"
#include "mst_design.h"
#include "mst_mission.h"
#include "mst_mission_coupled.h"
#include "mst_mission_out.h"
#include "mst_mission_program.h"
#include "mst_mission_samples.h"
#include "mst_system.h"

#ifndef MST_DEFAULT_FMU_DIR
#define MST_DEFAULT_FMU_DIR "fmus"
#endif

void mst_cmd_mission_help(void)
{
    printf("usage: aerocosim mission <case dir> [--scheme euler|heun|simpson] [--steps N] [--out DIR] [--fmu-dir DIR]\n"
           "                         [--design FILE] [--convergence] [--convergence-max N] [--verbose]\n"
           "The fully coupled mission of the case (mission.json): Mission.fmu stepped N times, a trimmed\n"
           "aeroelastic point at every communication point feeding its drag, the structure's mass in the OEM.\n"
           "  --scheme       euler: drag held from the start of each step (as the study); heun: predictor,\n"
           "                 drag at the predicted end, rollback, re-step with the mean drag (second order);\n"
           "                 simpson (default): drag also at a half-step predictor, Simpson's mean held (second order,\n"
           "                 smaller constant, three analyses per step). heun and simpson split steps at switches\n"
           "  --steps N      communication steps per mission (default 100)\n"
           "  --out DIR      results folder (default out/<case name>-mission), written completely or not at all\n"
           "  --fmu-dir DIR  where the FMUs are (default $AEROCOSIM_FMU_DIR, else the build's fmus/)\n"
           "  --design FILE  the wing design (design.json, e.g. from `aerocosim optimise`) instead of the FMU's\n"
           "                 initial design; its \"mission\" section (a profile optimisation's) replaces the\n"
           "                 program's initial fuel, thrust settings, climb and cruise ends\n"
           "  --convergence  also trip fuel against N for the three schemes against simpson at 1280 steps, and\n"
           "                 trip fuel, d(trip fuel)/d(initial fuel), d(trip fuel)/d(x[0]) against N (20 .. the max)\n"
           "                 against simpson at the max (convergence_derivatives.csv)\n"
           "  --convergence-max N  largest N of the derivative table (default 1280, >= 20)\n"
           "Writes history.csv, segments.csv, samples_n<n>.csv, profile.svg, summary.txt (and the convergence CSVs);\n"
           "prints trip fuel, block time, range, the segment table, the sample points and Breguet ranges.\n");
}

static void cli_log(void *user, const char *instance, int status, const char *category, const char *message)
{
    const int verbose = user ? *(const int *)user : 0;
    (void)category;
    if (status < fmi2Error && !verbose)
        return;
    fprintf(stderr, "[%s] status %d: %s\n", instance ? instance : "-", status, message);
}

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Appends printf output to a growing string. */
static void sappend(char **buf, size_t *len, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int k = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (k < 0)
        return;
    char *b = realloc(*buf, *len + (size_t)k + 1);
    if (!b)
        return;
    *buf = b;
    va_start(ap, fmt);
    vsnprintf(b + *len, (size_t)k + 1, fmt, ap);
    va_end(ap);
    *len += (size_t)k;
}

static int convergence(mst_system *s, const mst_mission_program *prog, double t_est, const mst_callbacks *cb,
                       char **csv, char **text, char *err, size_t err_len)
{
    static const int ns[] = {20, 40, 80, 160, 320};
    enum { NN = sizeof ns / sizeof ns[0] };
    const int n_ref = 4 * ns[NN - 1];
    static const mst_mission_scheme schemes[3] = {MST_MISSION_EULER, MST_MISSION_HEUN, MST_MISSION_SIMPSON};
    double trip[3][NN], secs[3][NN], ref = 0.0;
    long evals[3][NN];
    mst_mission_coupled mc;
    mst_mission_result res;
    fprintf(stderr, "convergence: reference simpson at %d steps\n", n_ref);
    if (mst_mission_coupled_fly(s, prog, MST_MISSION_SIMPSON, n_ref, t_est, 1, cb, &mc, &res, err, err_len) != 0)
        return -1;
    ref = res.trip_fuel;
    mst_mission_result_free(&res);
    for (int sc = 0; sc < 3; ++sc)
        for (int i = 0; i < NN; ++i) {
            fprintf(stderr, "convergence: %s at %d steps\n", mst_mission_scheme_name(schemes[sc]), ns[i]);
            double t0 = now_s();
            if (mst_mission_coupled_fly(s, prog, schemes[sc], ns[i], t_est, 0, cb, &mc, &res, err, err_len) != 0)
                return -1;
            secs[sc][i] = now_s() - t0;
            trip[sc][i] = res.trip_fuel;
            evals[sc][i] = res.n_aero_evals;
            mst_mission_result_free(&res);
        }
    size_t lc = 0, lt = 0;
    sappend(csv, &lc, "# reference: simpson at %d steps, trip fuel %.6f kg\n", n_ref, ref);
    sappend(csv, &lc, "scheme,steps,trip_fuel_kg,error_kg,observed_order,analyses,seconds\n");
    sappend(text, &lt, "  convergence of trip fuel (reference: simpson at %d steps, %.4f kg)\n", n_ref, ref);
    sappend(text, &lt, "  scheme  steps   trip fuel [kg]   error [kg]  order  analyses  time [s]\n");
    for (int sc = 0; sc < 3; ++sc)
        for (int i = 0; i < NN; ++i) {
            double e = fabs(trip[sc][i] - ref);
            double p = i > 0 ? log(fabs(trip[sc][i - 1] - ref) / e) / log((double)ns[i] / ns[i - 1]) : NAN;
            const char *name = mst_mission_scheme_name(schemes[sc]);
            sappend(csv, &lc, "%s,%d,%.6f,%.6e,", name, ns[i], trip[sc][i], e);
            if (isfinite(p))
                sappend(csv, &lc, "%.4f", p);
            sappend(csv, &lc, ",%ld,%.4f\n", evals[sc][i], secs[sc][i]);
            if (isfinite(p))
                sappend(text, &lt, "  %-7s %6d %16.4f %12.4e %6.2f %9ld %9.3f\n", name, ns[i], trip[sc][i], e, p,
                        evals[sc][i], secs[sc][i]);
            else
                sappend(text, &lt, "  %-7s %6d %16.4f %12.4e %6s %9ld %9.3f\n", name, ns[i], trip[sc][i], e, "-",
                        evals[sc][i], secs[sc][i]);
        }
    return (*csv && *text) ? 0 : (snprintf(err, err_len, "out of memory"), -1);
}

/* The derivative table: N = 20, 40, ... n_max per scheme against simpson at n_max (see the top). */
static int convergence_deriv(mst_system *s, const mst_mission_program *prog, double t_est, int n_max,
                             const mst_callbacks *cb, char **csv, char **text, char *err, size_t err_len)
{
    static const mst_mission_scheme schemes[3] = {MST_MISSION_EULER, MST_MISSION_HEUN, MST_MISSION_SIMPSON};
    enum { NMAX = 16 };
    int ns[NMAX], nn = 0;
    for (int n = 20; n <= n_max && nn < NMAX; n *= 2)
        ns[nn++] = n;
    double v[3][NMAX][3], secs[3][NMAX][2]; /* trip, d/d fuel0, d/d x[0]; flight, sweep */
    long evals[3][NMAX];
    mst_mission_coupled mc0;
    if (mst_mission_coupled_prepare(s, prog, &mc0, err, err_len) != 0)
        return -1;
    const double fuel0 = mc0.m_fuel0;
    for (int sc = 0; sc < 3; ++sc)
        for (int i = 0; i < nn; ++i) {
            fprintf(stderr, "convergence (derivatives): %s at %d steps\n", mst_mission_scheme_name(schemes[sc]), ns[i]);
            mst_mission_settings set;
            mst_mission_settings_default(&set);
            set.scheme = schemes[sc];
            set.n_steps = ns[i];
            set.t_est = t_est;
            set.cb = cb;
            mst_deriv_mission_coupled d;
            if (mst_deriv_mission_coupled_run(s, prog, &set, NULL, fuel0, 1, &d, err, err_len) != 0)
                return -1;
            v[sc][i][0] = d.m.value[MST_DMS_TRIP_FUEL];
            v[sc][i][1] = d.d_design[MST_DMS_TRIP_FUEL][0];
            v[sc][i][2] = d.d_struct[0];
            secs[sc][i][0] = d.t_analysis;
            secs[sc][i][1] = d.t_derivative;
            evals[sc][i] = d.res.n_aero_evals;
            mst_deriv_mission_coupled_free(&d);
        }
    const double *ref = v[2][nn - 1];
    size_t lc = 0, lt = 0;
    sappend(csv, &lc, "# reference: simpson at %d steps: trip fuel %.6f kg, d/d(initial fuel) %.9f, "
                      "d/d(x[0]) %.6f kg/m\n",
            ns[nn - 1], ref[0], ref[1], ref[2]);
    sappend(csv, &lc, "scheme,steps,trip_fuel_kg,error_kg,dtrip_dfuel0,error_dfuel0,dtrip_dx0_kg_per_m,error_dx0_kg_per_m,"
                      "analyses,flight_seconds,sweep_seconds\n");
    sappend(text, &lt, "\n  convergence of trip fuel and its derivatives (reference: simpson at %d steps)\n",
            ns[nn - 1]);
    sappend(text, &lt, "  scheme  steps   trip fuel [kg]   error [kg]  d/d fuel0  error      d/d x[0] [kg/m]  error      "
                       "analyses  flight [s] sweep [s]\n");
    for (int sc = 0; sc < 3; ++sc)
        for (int i = 0; i < nn; ++i) {
            const double *w = v[sc][i];
            double e[3];
            for (int k = 0; k < 3; ++k)
                e[k] = fabs(w[k] - ref[k]);
            sappend(csv, &lc, "%s,%d,%.6f,%.6e,%.9f,%.6e,%.6f,%.6e,%ld,%.4f,%.4f\n", mst_mission_scheme_name(schemes[sc]), ns[i],
                    w[0], e[0], w[1], e[1], w[2], e[2], evals[sc][i], secs[sc][i][0], secs[sc][i][1]);
            sappend(text, &lt, "  %-7s %6d %16.4f %12.4e %10.6f %10.3e %16.3f %10.3e %9ld %10.2f %9.3f\n",
                    mst_mission_scheme_name(schemes[sc]), ns[i], w[0], e[0], w[1], e[1], w[2], e[2], evals[sc][i],
                    secs[sc][i][0], secs[sc][i][1]);
        }
    return (*csv && *text) ? 0 : (snprintf(err, err_len, "out of memory"), -1);
}

int mst_cmd_mission(int argc, char **argv)
{
    const char *case_dir = NULL, *out_dir = NULL, *fmu_dir = NULL, *design = NULL;
    int steps = MST_MISSION_DEFAULT_STEPS, conv = 0, conv_max = 1280, verbose = 0;
    mst_mission_scheme scheme = MST_MISSION_DEFAULT_SCHEME;
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            mst_cmd_mission_help();
            return 0;
        } else if (!strcmp(argv[i], "--scheme") && i + 1 < argc) {
            ++i;
            if (mst_mission_scheme_parse(argv[i], &scheme) != 0) {
                fprintf(stderr, "aerocosim mission: --scheme \"%s\": must be euler, heun or simpson\n", argv[i]);
                return 2;
            }
        } else if (!strcmp(argv[i], "--steps") && i + 1 < argc) {
            char *end = NULL;
            long v = strtol(argv[++i], &end, 10);
            if (!end || *end || v < 1 || v > 1000000) {
                fprintf(stderr, "aerocosim mission: --steps \"%s\": must be an integer in 1..1000000\n", argv[i]);
                return 2;
            }
            steps = (int)v;
        } else if (!strcmp(argv[i], "--out") && i + 1 < argc)
            out_dir = argv[++i];
        else if (!strcmp(argv[i], "--fmu-dir") && i + 1 < argc)
            fmu_dir = argv[++i];
        else if (!strcmp(argv[i], "--design") && i + 1 < argc)
            design = argv[++i];
        else if (!strcmp(argv[i], "--convergence"))
            conv = 1;
        else if (!strcmp(argv[i], "--convergence-max") && i + 1 < argc) {
            char *end = NULL;
            long v = strtol(argv[++i], &end, 10);
            if (!end || *end || v < 20 || v > 100000) {
                fprintf(stderr, "aerocosim mission: --convergence-max \"%s\": must be an integer in 20..100000\n",
                        argv[i]);
                return 2;
            }
            conv_max = (int)v;
        }
        else if (!strcmp(argv[i], "--verbose"))
            verbose = 1;
        else if (argv[i][0] != '-' && !case_dir)
            case_dir = argv[i];
        else {
            fprintf(stderr, "aerocosim mission: unexpected argument \"%s\"\n", argv[i]);
            mst_cmd_mission_help();
            return 2;
        }
    }
    if (!case_dir) {
        fprintf(stderr, "aerocosim mission: missing the case directory\n");
        mst_cmd_mission_help();
        return 2;
    }
    if (!fmu_dir)
        fmu_dir = getenv("AEROCOSIM_FMU_DIR");
    if (!fmu_dir)
        fmu_dir = MST_DEFAULT_FMU_DIR;
    char out_buf[4096];
    if (!out_dir) {
        /* out/<last path component of the case>-mission */
        char tmp[2048];
        snprintf(tmp, sizeof tmp, "%s", case_dir);
        size_t l = strlen(tmp);
        while (l > 1 && tmp[l - 1] == '/')
            tmp[--l] = '\0';
        const char *base = strrchr(tmp, '/');
        snprintf(out_buf, sizeof out_buf, "out/%s-mission", base ? base + 1 : tmp);
        out_dir = out_buf;
    }

    char err[8192];
    int rc = 1;
    mst_case *c = NULL;
    mst_system *s = NULL;
    mst_mission_result res;
    memset(&res, 0, sizeof res);
    mst_mission_sample samples[MST_MISSION_MAX_SAMPLE_SETS][64];
    mst_mission_report rep;
    memset(&rep, 0, sizeof rep);
    char *csv = NULL, *text = NULL, *dcsv = NULL, *dtext = NULL, *alltext = NULL;
    mst_callbacks cb = {cli_log, &verbose, 0};
    mst_mission_program prog;
    mst_result_dir *out = mst_result_begin(out_dir, case_dir, "mission", err, sizeof err);
    if (!out)
        goto fail;

    if (mst_cmd_case_paths(case_dir, fmu_dir, &case_dir, &fmu_dir)) /* a case folder or an .ssp archive */
        return 1;
    c = mst_case_load(case_dir, err, sizeof err);
    if (!c)
        goto fail;
    const char *mfile = mst_case_mission_file(c);
    if (!mfile) {
        snprintf(err, sizeof err, "%s: the case names no mission file", mst_case_file(c));
        goto fail;
    }
    if (mst_mission_program_load(mfile, &prog, err, sizeof err) != 0)
        goto fail;
    for (int k = 0; k < prog.n_sample_sets; ++k)
        if (prog.n_samples[k] > 64) {
            snprintf(err, sizeof err, "%s: sample_points.n[%d] = %d: at most 64 here", mfile, k, prog.n_samples[k]);
            goto fail;
        }
    fprintf(stderr, "mission: opening the case %s (FMUs from %s)\n", case_dir, fmu_dir);
    s = mst_system_open(c, fmu_dir, &cb, err, sizeof err);
    if (!s || (design && mst_design_apply_file(s, design, err, sizeof err)))
        goto fail;
    int n_mission = 0; /* a profile optimisation's design: its mission variables replace the program's */
    if (design && mst_design_apply_mission_file(design, &prog, &n_mission, err, sizeof err))
        goto fail;
    if (n_mission)
        fprintf(stderr, "mission: %d mission design variable(s) from %s (initial fuel %.2f kg)\n", n_mission, design,
                prog.fuel0);
    mst_mission_coupled mc;
    double t0 = now_s();
    if (mst_mission_coupled_fly(s, &prog, scheme, steps, 0.0, 1, &cb, &mc, &res, err, sizeof err) != 0)
        goto fail;
    rep.seconds = now_s() - t0;
    rep.m_tow_limit = mc.m_tow_limit;
    rep.res = &res;
    rep.scheme = mst_mission_scheme_name(scheme);
    rep.n_sets = prog.n_sample_sets;
    for (int k = 0; k < prog.n_sample_sets; ++k) {
        rep.n[k] = prog.n_samples[k];
        rep.samples[k] = samples[k];
        if (mst_mission_samples(&res, prog.n_samples[k], mst_mission_coupled_aero, &mc, samples[k], &rep.breguet[k],
                                err, sizeof err) != 0)
            goto fail;
    }
    if (conv) {
        if (convergence(s, &prog, res.t_est, &cb, &csv, &text, err, sizeof err) != 0)
            goto fail;
        if (convergence_deriv(s, &prog, res.t_est, conv_max, &cb, &dcsv, &dtext, err, sizeof err) != 0)
            goto fail;
        size_t la = 0;
        sappend(&alltext, &la, "%s%s", text, dtext);
        rep.convergence_csv = csv;
        rep.convergence_deriv_csv = dcsv;
        rep.convergence_text = alltext ? alltext : text;
    }
    if (mst_mission_write(&out, &rep, err, sizeof err) != 0)
        goto fail;
    mst_mission_print_summary(stdout, &rep);
    printf("results in %s/\n", out_dir);
    rc = 0;
    goto done;
fail:
    fprintf(stderr, "aerocosim mission: %s\n", err);
    fprintf(stderr, "aerocosim mission: nothing written\n");
done:
    mst_result_abort(&out);
    free(csv);
    free(text);
    free(dcsv);
    free(dtext);
    free(alltext);
    mst_mission_result_free(&res);
    mst_system_close(&s);
    mst_case_free(&c);
    return rc;
}
