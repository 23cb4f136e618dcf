/* mst_cli_check.c: `aerocosim check`: FMI 2.0 rules of an FMU (description and binary) or of a modelDescription.xml. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "mst_check.h"
#include "mst_cli.h"
#include "mst_unzip.h"
#include "mst_xsd.h"

/* Problems go to stdout as "<file>: <where>: <rule>". */
static void print_problem(void *user, const char *where, const char *rule)
{
    printf("%s: %s: %s\n", (const char *)user, where, rule);
}

void mst_cli_check_help(void)
{
    printf("usage: aerocosim check X.fmu\n"
           "       aerocosim check --xml modelDescription.xml\n"
           "Validates the model description against the FMI 2.0 XSD (built in: no schema path, no network),\n"
           "then checks the FMI 2.0 rules the XSD cannot express (causality/variability/initial, start values,\n"
           "unique names and value references, units, structured names, ModelStructure, min/start/max); for an\n"
           "FMU also that every fmi2 function is exported, the platform and version strings, and a\n"
           "simulation of the whole DefaultExperiment with default start values (every output finite after every\n"
           "step). Prints each problem as \"<file>: <variable>: <rule>\"; exits 1 if any is found.\n"
           "  --log   show the FMU's log messages of status OK too (stderr)\n");
}

static void summary(const char *file, const mst_md *md, const char *what)
{
    size_t n_in = 0, n_out = 0, n_par = 0;
    for (size_t i = 0; i < md->n_vars; ++i) {
        n_in += md->vars[i].causality == MST_INPUT;
        n_out += md->vars[i].causality == MST_OUTPUT;
        n_par += md->vars[i].causality == MST_PARAMETER;
    }
    printf("%s: OK: FMI %s Co-Simulation \"%s\", %zu variables (%zu parameters, %zu inputs, %zu outputs)%s\n", file,
           md->fmi_version ? md->fmi_version : "?", md->model_name ? md->model_name : "?", md->n_vars, n_par, n_in,
           n_out, what);
}

int mst_cli_check(int argc, char **argv)
{
    const char *file = NULL;
    int xml = 0, verbose = 0;
    for (int i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            mst_cli_check_help();
            return 0;
        } else if (strcmp(argv[i], "--xml") == 0)
            xml = 1;
        else if (strcmp(argv[i], "--log") == 0)
            verbose = 1;
        else if (argv[i][0] == '-') {
            fprintf(stderr, "aerocosim check: unknown option \"%s\" (see aerocosim check --help)\n", argv[i]);
            return 2;
        } else if (file) {
            fprintf(stderr, "aerocosim check: one file only (got \"%s\" and \"%s\")\n", file, argv[i]);
            return 2;
        } else
            file = argv[i];
    }
    if (!file) {
        fprintf(stderr, "aerocosim check: no file given (see aerocosim check --help)\n");
        return 2;
    }
    char err[1024];
    if (xml) {
        mst_md *md = mst_md_parse(file, err, sizeof err);
        struct stat st;
        /* the XSD first: a description the parser refuses still gets every schema violation named */
        size_t n = (md || (stat(file, &st) == 0 && S_ISREG(st.st_mode)))
                       ? mst_xsd_validate_fmi2(file, NULL, print_problem, (void *)file)
                       : 0;
        if (!md && n == 0) { /* not well-formed, unreadable, or refused for what the XSD allows */
            fprintf(stderr, "aerocosim check: %s\n", err);
            return 1;
        }
        if (md) n += mst_check_md(md, print_problem, (void *)file);
        if (n == 0)
            summary(file, md, ", valid against the FMI 2.0 XSD");
        else
            printf("%s: %zu problem%s\n", file, n, n > 1 ? "s" : "");
        mst_md_free(&md);
        return n ? 1 : 0;
    }
    mst_callbacks cb = {mst_cli_log, &verbose, verbose};
    mst_fmu *f = mst_fmu_load_lenient(file, &cb, err, sizeof err);
    if (!f) {
        /* The FMU cannot be loaded: still report the description's rules if there is a description. */
        char err2[1024], *dir = mst_unzip_to_tmp(file, err2, sizeof err2);
        size_t n = 0;
        if (dir) {
            char xml[4200];
            snprintf(xml, sizeof xml, "%s/modelDescription.xml", dir);
            mst_md *md = mst_md_parse(xml, err2, sizeof err2);
            if (md)
                n = mst_xsd_validate_fmi2(xml, NULL, print_problem, (void *)file) + mst_check_md(md, print_problem, (void *)file);
            mst_md_free(&md);
            mst_unzip_remove(&dir);
        }
        size_t fl = strlen(file);
        const char *why = (strncmp(err, file, fl) == 0 && err[fl] == ':' && err[fl + 1] == ' ') ? err + fl + 2 : err;
        printf("%s: load: %s\n", file, why);
        printf("%s: %zu problem%s\n", file, n + 1, n ? "s" : "");
        return 1;
    }
    char md_path[4200];
    snprintf(md_path, sizeof md_path, "%s/modelDescription.xml", mst_fmu_unzip_dir(f));
    size_t n = mst_xsd_validate_fmi2(md_path, NULL, print_problem, (void *)file);
    n += mst_check_md(mst_fmu_md(f), print_problem, (void *)file);
    n += mst_check_binary(f, 0, print_problem, (void *)file); /* 0: the whole DefaultExperiment */
    if (n == 0)
        summary(file, mst_fmu_md(f), ", valid against the FMI 2.0 XSD, all fmi2 functions exported, default experiment simulated");
    else
        printf("%s: %zu problem%s\n", file, n, n > 1 ? "s" : "");
    mst_fmu_free(&f);
    return n ? 1 : 0;
}
