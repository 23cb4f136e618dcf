/* mst_cli_simulate.c: `aerocosim simulate`: runs one Co-Simulation FMU like fmusim and writes a CSV of its outputs.
 *
 * Communication points are t_n = t0 + n*h from an integer counter (never accumulated). If (t1-t0)/h is an
 * integer within 1e-9 relative, every step has size h; otherwise the last step is shortened to end at t1
 * exactly, which requires canHandleVariableCommunicationStepSize="true". The CSV goes to an mst_result_file
 * (FILE.tmp-XXXXXX renamed over FILE after the last row; FILE must be absent or a regular file other than
 * the FMU) or to memory, copied to stdout at the end, so a failed run leaves no partial result.
 * Like fmusim: a step that returns fmi2Discard with fmi2GetBooleanStatus(fmi2Terminated) true ends the run
 * normally; the last row is at fmi2LastSuccessfulTime (when it lies past the previous row) and the results
 * are kept. A description that `aerocosim check` rejects is not simulated.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "mst_check.h"
#include "mst_cli.h"
#include "mst_fmu.h"
#include "mst_result_dir.h"

static const char *const cli_status_names[] = {"OK", "Warning", "Discard", "Error", "Fatal", "Pending"};

void mst_cli_log(void *user, const char *instance, int status, const char *category, const char *message)
{
    int verbose = user ? *(const int *)user : 0;
    if (status == 0 && !verbose)
        return;
    fprintf(stderr, "[%s] %s: %s%s%s\n", instance ? instance : "?",
            (status >= 0 && status <= 5) ? cli_status_names[status] : "?", category && category[0] ? category : "",
            category && category[0] ? ": " : "", message);
}

void mst_cli_simulate_help(void)
{
    printf("usage: aerocosim simulate X.fmu [options]\n"
           "Runs an FMI 2.0 Co-Simulation FMU and writes time and all outputs as CSV.\n\n"
           "  --start-time T0     start time in s (default: DefaultExperiment startTime, else 0)\n"
           "  --stop-time T1      stop time in s (default: DefaultExperiment stopTime, else 1)\n"
           "  --step H            communication step in s (default: DefaultExperiment stepSize, else (T1-T0)/100)\n"
           "  --start NAME=VALUE  start value of an input or of any non-constant variable with initial exact or\n"
           "                      approx (parameters, outputs with initial=\"exact\", ...), once per name;\n"
           "                      Booleans as 0/1 or true/false, Strings as written\n"
           "  --output FILE.csv   write the CSV to FILE.csv (default: stdout)\n"
           "  --log               enable the FMU's debug logging; all messages go to stderr\n");
}

static int parse_double(const char *s, double *v)
{
    char *end;
    errno = 0;
    double d = strtod(s, &end);
    if (end == s || *end != '\0' || errno == ERANGE || !isfinite(d))
        return 0;
    *v = d;
    return 1;
}

typedef struct sim_start {
    const mst_var *var;
    double value;
    const char *text; /* a String's value (points into argv) */
} sim_start;

/* Resolves and type-checks one NAME=VALUE; returns 0 and prints why on failure. */
static int parse_start(const char *fmu, const mst_md *md, const char *arg, sim_start *st)
{
    const char *eq = strchr(arg, '=');
    if (!eq || eq == arg) {
        fprintf(stderr, "aerocosim simulate: --start \"%s\": expected NAME=VALUE\n", arg);
        return 0;
    }
    size_t nl = (size_t)(eq - arg);
    char *name = malloc(nl + 1);
    if (!name)
        return 0;
    memcpy(name, arg, nl);
    name[nl] = '\0';
    long i = mst_md_find(md, name);
    if (i < 0) {
        fprintf(stderr, "aerocosim simulate: %s: --start %s: the FMU has no variable named \"%s\"\n", fmu, arg, name);
        free(name);
        return 0;
    }
    const mst_var *v = &md->vars[i];
    const char *why = NULL;
    /* FMI 2.0 (sections 2.2.7 and 4.2.4): before initialisation a host may set inputs and every variable that
     * is not constant and has initial exact or approx, whatever its causality (parameters, outputs and
     * locals with initial="exact", calculated parameters with initial="approx"). */
    if (v->variability == MST_CONSTANT)
        why = "it is a constant";
    else if (v->causality == MST_INDEPENDENT)
        why = "it is the independent variable (set the time with --start-time)";
    else if (v->causality != MST_INPUT && v->initial != MST_EXACT && v->initial != MST_APPROX)
        why = "its initial is \"calculated\" (computed by the FMU)";
    if (why) {
        fprintf(stderr, "aerocosim simulate: %s: --start %s: variable \"%s\" may not be set: %s\n", fmu, arg, name, why);
        free(name);
        return 0;
    }
    const char *val = eq + 1;
    double d = 0.0;
    if (v->type == MST_STRING) {
        free(name);
        st->var = v;
        st->text = val;
        return 1;
    }
    if (v->type == MST_BOOLEAN && (strcmp(val, "true") == 0 || strcmp(val, "false") == 0))
        d = val[0] == 't';
    else if (!parse_double(val, &d)) {
        fprintf(stderr, "aerocosim simulate: %s: --start %s: \"%s\" is not a number\n", fmu, arg, val);
        free(name);
        return 0;
    }
    if ((v->type == MST_INTEGER || v->type == MST_ENUMERATION) &&
        (d != floor(d) || d < -2147483648.0 || d > 2147483647.0)) {
        fprintf(stderr, "aerocosim simulate: %s: --start %s: \"%s\" is %s, %s is not a 32-bit integer\n", fmu, arg,
                name, mst_type_name(v->type), val);
        free(name);
        return 0;
    }
    if (v->type == MST_BOOLEAN && d != 0.0 && d != 1.0) {
        fprintf(stderr, "aerocosim simulate: %s: --start %s: \"%s\" is Boolean: use 0, 1, true or false\n", fmu, arg,
                name);
        free(name);
        return 0;
    }
    free(name);
    st->var = v;
    st->value = d;
    return 1;
}

static void csv_field(FILE *out, const char *s)
{
    if (!strpbrk(s, ",\"\n\r")) {
        fputs(s, out);
        return;
    }
    fputc('"', out);
    for (; *s; ++s) {
        if (*s == '"')
            fputc('"', out);
        fputc(*s, out);
    }
    fputc('"', out);
}

/* One CSV row: time and every output (Strings quoted when they hold a separator). Returns 0 on success. */
static int write_row(FILE *out, mst_fmu *f, const mst_md *md, double t)
{
    fprintf(out, "%.17g", t);
    for (size_t i = 0; i < md->n_vars; ++i) {
        const mst_var *v = &md->vars[i];
        if (v->causality != MST_OUTPUT)
            continue;
        if (v->type == MST_STRING) {
            const char *text = NULL;
            if (mst_fmu_get_string(f, &v->vr, 1, &text) >= 3)
                return -1;
            fputc(',', out);
            csv_field(out, text ? text : "");
            continue;
        }
        double x;
        if (mst_fmu_get_by_name(f, v->name, &x) >= 3)
            return -1;
        if (v->type == MST_REAL)
            fprintf(out, ",%.17g", x);
        else
            fprintf(out, ",%.0f", x);
    }
    fputc('\n', out);
    return ferror(out) ? -1 : 0;
}

/* The checker's rules (the same as `aerocosim check`), reported on stderr. */
static void sim_report(void *user, const char *where, const char *rule)
{
    fprintf(stderr, "aerocosim simulate: %s: %s: %s\n", (const char *)user, where, rule);
}

int mst_cli_simulate(int argc, char **argv)
{
    const char *fmu = NULL, *output = NULL;
    double t0 = 0, t1 = 0, h = 0;
    int has_t0 = 0, has_t1 = 0, has_h = 0, verbose = 0;
    const char **starts = calloc((size_t)argc + 1, sizeof *starts);
    size_t n_starts = 0;
    if (!starts)
        return 1;
    for (int i = 1; i < argc; ++i) {
        const char *a = argv[i];
        int needs = strcmp(a, "--start-time") == 0 || strcmp(a, "--stop-time") == 0 || strcmp(a, "--step") == 0 ||
                    strcmp(a, "--start") == 0 || strcmp(a, "--output") == 0;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            mst_cli_simulate_help();
            free(starts);
            return 0;
        }
        if (needs && i + 1 >= argc) {
            fprintf(stderr, "aerocosim simulate: %s needs a value\n", a);
            free(starts);
            return 2;
        }
        double *num = strcmp(a, "--start-time") == 0 ? &t0 : strcmp(a, "--stop-time") == 0 ? &t1
                                                           : strcmp(a, "--step") == 0        ? &h
                                                                                             : NULL;
        if (num) {
            if (!parse_double(argv[i + 1], num)) {
                fprintf(stderr, "aerocosim simulate: %s \"%s\" is not a finite number\n", a, argv[i + 1]);
                free(starts);
                return 2;
            }
            *(num == &t0 ? &has_t0 : num == &t1 ? &has_t1 : &has_h) = 1;
            ++i;
        } else if (strcmp(a, "--start") == 0)
            starts[n_starts++] = argv[++i];
        else if (strcmp(a, "--output") == 0)
            output = argv[++i];
        else if (strcmp(a, "--log") == 0)
            verbose = 1;
        else if (a[0] == '-') {
            fprintf(stderr, "aerocosim simulate: unknown option \"%s\" (see aerocosim simulate --help)\n", a);
            free(starts);
            return 2;
        } else if (fmu) {
            fprintf(stderr, "aerocosim simulate: one FMU only (got \"%s\" and \"%s\")\n", fmu, a);
            free(starts);
            return 2;
        } else
            fmu = a;
    }
    if (!fmu) {
        fprintf(stderr, "aerocosim simulate: no FMU given (see aerocosim simulate --help)\n");
        free(starts);
        return 2;
    }

    int rc = 1;
    char err[1024];
    mst_callbacks cb = {mst_cli_log, &verbose, verbose};
    mst_fmu *f = mst_fmu_load(fmu, &cb, err, sizeof err);
    sim_start *sv = calloc(n_starts + 1, sizeof *sv);
    FILE *out = NULL;
    mst_result_file *rf = NULL;
    char *mem = NULL;
    size_t mem_n = 0;
    if (!f) {
        fprintf(stderr, "aerocosim simulate: %s\n", err);
        goto done;
    }
    if (!sv)
        goto done;
    const mst_md *md = mst_fmu_md(f);
    size_t n_problems = mst_check_md(md, sim_report, (void *)fmu);
    if (n_problems) {
        fprintf(stderr, "aerocosim simulate: %s: not simulated: the model description breaks %zu rule%s (the same "
                "as aerocosim check reports)\n", fmu, n_problems, n_problems > 1 ? "s" : "");
        goto done;
    }
    if (!has_t0)
        t0 = md->has_default_start ? md->default_start : 0.0;
    if (!has_t1)
        t1 = md->has_default_stop ? md->default_stop : 1.0;
    if (!(t1 >= t0)) {
        fprintf(stderr, "aerocosim simulate: %s: stop time %.17g is before start time %.17g\n", fmu, t1, t0);
        goto done;
    }
    if (!has_h)
        h = md->has_default_step ? md->default_step : (t1 - t0) / 100.0;
    if (!(h > 0.0)) {
        fprintf(stderr, "aerocosim simulate: %s: step %.17g must be > 0\n", fmu, h);
        goto done;
    }
    /* Number of steps: N full steps of h, plus one shortened step if (t1-t0)/h is not an integer. */
    double ratio = (t1 - t0) / h;
    double nr = floor(ratio + 0.5);
    long n_full;
    int last_short = 0;
    if (fabs(ratio - nr) <= 1e-9 * (nr > 1.0 ? nr : 1.0))
        n_full = (long)nr;
    else if (md->can_handle_variable_step) {
        n_full = (long)floor(ratio);
        last_short = 1;
    } else {
        fprintf(stderr, "aerocosim simulate: %s: (stop - start) / step = (%.17g - %.17g) / %.17g = %.17g is not an "
                "integer and the FMU cannot handle variable communication step sizes "
                "(canHandleVariableCommunicationStepSize is not true)\n", fmu, t1, t0, h, ratio);
        goto done;
    }
    if (ratio > 1e9) {
        fprintf(stderr, "aerocosim simulate: %s: %.3g steps is too many\n", fmu, ratio);
        goto done;
    }
    for (size_t i = 0; i < n_starts; ++i) {
        if (!parse_start(fmu, md, starts[i], &sv[i]))
            goto done;
        for (size_t j = 0; j < i; ++j)
            if (sv[j].var == sv[i].var) {
                fprintf(stderr, "aerocosim simulate: %s: --start %s: \"%s\" is already set by --start %s\n", fmu,
                        starts[i], sv[i].var->name, starts[j]);
                goto done;
            }
    }

    if (output) {
        if (!(rf = mst_result_file_begin(output, fmu, err, sizeof err))) {
            fprintf(stderr, "aerocosim simulate: --output: %s\n", err);
            goto done;
        }
        out = mst_result_file_stream(rf);
    } else if (!(out = open_memstream(&mem, &mem_n)))
        goto done;

    if (mst_fmu_instantiate(f, md->model_identifier) >= 3 || mst_fmu_setup(f, t0, 1, t1) >= 3)
        goto fmu_failed;
    for (size_t i = 0; i < n_starts; ++i)
        if ((sv[i].var->type == MST_STRING ? mst_fmu_set_string(f, &sv[i].var->vr, 1, &sv[i].text)
                                           : mst_fmu_set_by_name(f, sv[i].var->name, sv[i].value)) >= 3)
            goto fmu_failed;
    if (mst_fmu_enter_init(f) >= 3 || mst_fmu_exit_init(f) >= 3)
        goto fmu_failed;

    fputs("time", out);
    for (size_t i = 0; i < md->n_vars; ++i)
        if (md->vars[i].causality == MST_OUTPUT) {
            fputc(',', out);
            csv_field(out, md->vars[i].name);
        }
    fputc('\n', out);
    if (write_row(out, f, md, t0) != 0)
        goto fmu_failed;
    long n_steps = n_full + last_short;
    for (long n = 0; n < n_steps; ++n) {
        double t = t0 + (double)n * h;
        double t_next = (n + 1 == n_steps && last_short) ? t1 : t0 + (double)(n + 1) * h;
        int s = mst_fmu_do_step(f, t, t_next - t);
        int terminated = 0;
        if (s == 2 && mst_fmu_get_boolean_status(f, 3 /* fmi2Terminated */, &terminated) < 2 && terminated) {
            /* the FMU ended the simulation (as fmusim does: keep the results, last row at the last
             * successful time if the FMU got past t) */
            double t_last = t;
            if (mst_fmu_get_real_status(f, 2 /* fmi2LastSuccessfulTime */, &t_last) >= 2 || !isfinite(t_last))
                t_last = t;
            fprintf(stderr, "aerocosim simulate: %s: the FMU terminated the simulation at t=%.17g (step from t=%.17g "
                    "to t=%.17g)\n", fmu, t_last, t, t_next);
            if (t_last > t && write_row(out, f, md, t_last) != 0)
                goto fmu_failed;
            break;
        }
        if (s >= 2) {
            fprintf(stderr, "aerocosim simulate: %s: the step from t=%.17g to t=%.17g failed (%s)\n", fmu, t, t_next,
                    cli_status_names[s > 5 ? 5 : s]);
            goto done;
        }
        if (write_row(out, f, md, t_next) != 0)
            goto fmu_failed;
    }
    if (mst_fmu_terminate(f) >= 3)
        goto fmu_failed;
    if (rf) {
        out = NULL;
        if (mst_result_file_commit(&rf, err, sizeof err)) {
            fprintf(stderr, "aerocosim simulate: %s\n", err);
            goto done;
        }
    } else {
        int bad = fclose(out) != 0;
        out = NULL;
        if (bad || fwrite(mem, 1, mem_n, stdout) != mem_n || fflush(stdout) != 0) {
            fprintf(stderr, "aerocosim simulate: cannot write to stdout\n");
            goto done;
        }
    }
    rc = 0;
    goto done;
fmu_failed:
    fprintf(stderr, "aerocosim simulate: %s: simulation failed (see the messages above)\n", fmu);
done:
    if (rf)
        mst_result_file_abort(&rf);
    else if (out)
        fclose(out);
    free(mem);
    free(sv);
    free(starts);
    mst_fmu_free(&f);
    return rc;
}
