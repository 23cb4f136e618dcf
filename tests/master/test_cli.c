/* test_cli.c: drives the `aerocosim` executable and checks exit status, messages and what is left on disk.
 *
 * Usage:
 *   test_cli expect fail|ok SUBSTRING WORK_DIR COMMAND [ARGS...]
 *       runs COMMAND with TMPDIR=WORK_DIR/tmp; passes if the exit status is non-zero (fail) or 0 (ok), the
 *       combined output contains SUBSTRING, and no temporary directory is left.
 *   test_cli errors AEROCOSIM FIXTURE.fmu WORK_DIR
 *       the error paths of `aerocosim simulate`: each must exit non-zero with a clear message and leave
 *       neither the output file, nor its .tmp, nor a temporary directory.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "mst_test_run.h"
#include "mst_test_zip.h"
#include "test_util.h"

static char g_tmp[1024], g_log[1100];

static void setup_work(const char *work)
{
    mkdir(work, 0700);
    snprintf(g_tmp, sizeof g_tmp, "%s/tmp", work);
    mkdir(g_tmp, 0700);
    snprintf(g_log, sizeof g_log, "%s/log.txt", work);
}

static int expect(int want_fail, const char *substring, char **argv)
{
    char *out = NULL;
    int rc = mst_test_run(argv, g_tmp, g_log, &out);
    CHECK(want_fail ? rc > 0 : rc == 0, want_fail ? "exit status non-zero" : "exit status 0");
    CHECK(rc != -1 && rc != 126, "the command ran and exited normally");
    CHECK(rc != MST_TEST_VALGRIND_RC, "no memory error or leak (when run under valgrind)");
    CHECK(out && strstr(out, substring), "output contains the expected text");
    CHECK(mst_test_count_entries(g_tmp) == 0, "no temporary directory left");
    if (!(want_fail ? rc > 0 : rc == 0) || !out || !strstr(out, substring)) {
        printf("  exit %d, expected text \"%s\"; output:\n%s\n", rc, substring, out ? out : "(none)");
    }
    free(out);
    return rc;
}

static void errors(const char *exe, const char *fixture, const char *work)
{
    char out[1100], tmp_out[1200], missing[1100], no_md[1100], bad_xml[1100];
    snprintf(out, sizeof out, "%s/result.csv", work);
    snprintf(tmp_out, sizeof tmp_out, "%s.tmp", out);
    snprintf(missing, sizeof missing, "%s/missing.fmu", work);
    snprintf(no_md, sizeof no_md, "%s/no_md.fmu", work);
    snprintf(bad_xml, sizeof bad_xml, "%s/bad_xml.fmu", work);
    remove(out);
    remove(no_md);
    remove(bad_xml);
    const char *n1[] = {"documentation/index.html"}, *c1[] = {"<html/>"};
    const char *n2[] = {"modelDescription.xml"},
               *c2[] = {"<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"2.0\">\n<ModelVariables>\n"};
    CHECK(mst_test_write_zip(no_md, n1, c1, 1) == 0 && mst_test_write_zip(bad_xml, n2, c2, 1) == 0, "test zips written");

    /* Under valgrind (slow) only the cases marked vg run: those that take different clean-up paths. */
    const char *vg = getenv("MST_TEST_VALGRIND");
    int under_valgrind = vg && vg[0];
    struct {
        const char *what, *text;
        int vg;
        const char *args[8];
    } cases[] = {
        {"missing file", "missing.fmu: cannot open", 0, {missing}},
        {"zip without modelDescription.xml", "no modelDescription.xml", 1, {no_md}},
        {"XML not well-formed", "modelDescription.xml:4: not well-formed XML", 1, {bad_xml}},
        {"unknown --start name", "no variable named \"nosuch\"", 1, {fixture, "--start", "nosuch=1"}},
        {"--start on an output with initial calculated", "variable \"y\" may not be set: its initial is \"calculated\"", 1,
         {fixture, "--start", "y=1"}},
        {"--start value not a number", "\"abc\" is not a number", 0, {fixture, "--start", "k=abc"}},
        {"--start on an Integer output", "\"n_steps\" may not be set", 0, {fixture, "--start", "n_steps=2"}},
        {"FMU error in initialisation", "fmi2ExitInitializationMode returned fmi2Error", 1, {fixture, "--start", "k=-1"}},
        {"negative step", "must be > 0", 0, {fixture, "--step", "-0.1"}},
        {"stop before start", "before start time", 0, {fixture, "--start-time", "3", "--stop-time", "1"}},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        if (under_valgrind && !cases[i].vg)
            continue;
        char *argv[16] = {(char *)exe, "simulate"};
        int k = 2;
        for (int j = 0; j < 8 && cases[i].args[j]; ++j)
            argv[k++] = (char *)cases[i].args[j];
        argv[k++] = "--output";
        argv[k++] = out;
        argv[k] = NULL;
        printf("case: %s\n", cases[i].what);
        expect(1, cases[i].text, argv);
        CHECK(!mst_test_exists(out), "no output file");
        CHECK(!mst_test_exists(tmp_out), "no .tmp file");
        /* nor the result file's temporary sibling result.csv.tmp-XXXXXX */
        int siblings = 0;
        DIR *d = opendir(work);
        for (struct dirent *e; d && (e = readdir(d));) siblings += strncmp(e->d_name, "result.csv.", 11) == 0;
        if (d) closedir(d);
        CHECK(siblings == 0, "no temporary sibling of the output");
    }
    if (under_valgrind)
        return;
    char *bad_opt[] = {(char *)exe, "simulate", (char *)fixture, "--frobnicate", NULL};
    CHECK(expect(1, "unknown option \"--frobnicate\"", bad_opt) == 2, "usage errors exit 2");
    char *bad_cmd[] = {(char *)exe, "fly", NULL};
    CHECK(expect(1, "unknown command \"fly\"", bad_cmd) == 2, "unknown command exits 2");
    char *help[] = {(char *)exe, "--help", NULL};
    expect(0, "simulate", help);
    char *sim_help[] = {(char *)exe, "simulate", "--help", NULL};
    expect(0, "--stop-time", sim_help);
    char *check_help[] = {(char *)exe, "help", "check", NULL};
    expect(0, "--xml", check_help);
}

int main(int argc, char **argv)
{
    if (argc >= 6 && strcmp(argv[1], "expect") == 0) {
        setup_work(argv[4]);
        expect(strcmp(argv[2], "fail") == 0, argv[3], argv + 5);
    } else if (argc == 5 && strcmp(argv[1], "errors") == 0) {
        setup_work(argv[4]);
        errors(argv[2], argv[3], argv[4]);
    } else {
        printf("usage: test_cli expect fail|ok SUBSTRING WORK_DIR COMMAND [ARGS...]\n"
               "       test_cli errors AEROCOSIM FIXTURE.fmu WORK_DIR\n");
        return 2;
    }
    return test_summary();
}
