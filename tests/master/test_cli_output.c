/* test_cli_output.c: the commands' --out/--output never destroy data that is not theirs, and interrupts leave
 * nothing behind (issue 14 regressions, through the aerocosim executable).
 *
 * Refusals (each must exit non-zero before any work, name the path, and leave every byte in place):
 * loads --out a user's folder (notes.txt and a sub-folder), loads --out a file, loads --out a symlink to a
 * user's folder, mission --out the case folder, jig --out the case folder (jig --out was ignored
 * before), simulate --output /dev/full, simulate X.fmu --output X.fmu. Then check on a FIFO returns.
 * Interrupt: mission is sent SIGINT once its four FMUs are extracted into TMPDIR; it must die of SIGINT
 * with TMPDIR empty and nothing beside its --out folder. Usage:
 *   test_cli_output AEROCOSIM CASE_DIR FMU_DIR FIXTURE.fmu WORK_DIR
 */
#define _GNU_SOURCE
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "mst_test_run.h"
#include "test_util.h"

static char g_tmp[1100], g_log[1100];
static const char *g_exe;

static void put(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

static int same_text(const char *path, const char *text)
{
    char *b = test_read_file(path);
    int ok = b && strcmp(b, text) == 0;
    free(b);
    return ok;
}

/* runs argv, which must fail with want in its output and leave TMPDIR empty */
static void refused(char **argv, const char *want, const char *what)
{
    char *out = NULL;
    int rc = mst_test_run(argv, g_tmp, g_log, &out);
    CHECK(rc > 0 && rc != 126 && rc != MST_TEST_VALGRIND_RC, what);
    CHECK(out && strstr(out, want), what);
    if (!out || !strstr(out, want)) printf("  exit %d, expected \"%s\"; output:\n%s\n", rc, want, out ? out : "");
    CHECK(mst_test_count_entries(g_tmp) == 0, "nothing left in TMPDIR");
    free(out);
}

static int count_prefix(const char *dir, const char *prefix)
{
    DIR *d = opendir(dir);
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d));) n += strncmp(e->d_name, prefix, strlen(prefix)) == 0;
    if (d) closedir(d);
    return n;
}

static void test_refusals(const char *cs, const char *fmu_dir, const char *fixture, const char *work)
{
    char user[1200], notes[1300], sub[1300], file[1200], link[1200], cj[1300], fmu[1200], fifo[1200];
    snprintf(user, sizeof user, "%s/user", work);
    snprintf(notes, sizeof notes, "%s/notes.txt", user);
    snprintf(sub, sizeof sub, "%s/sub", user);
    mkdir(user, 0755);
    mkdir(sub, 0755);
    put(notes, "my notes\n");
    char *a1[] = {(char *)g_exe, "loads", (char *)cs, "--out", user, "--fmu-dir", (char *)fmu_dir, NULL};
    refused(a1, "not empty and holds no aerocosim result", "loads --out a user's folder is refused");
    CHECK(same_text(notes, "my notes\n") && mst_test_exists(sub), "the user's file and sub-folder are untouched");
    CHECK(count_prefix(work, "user.") == 0, "nothing beside the user's folder");
    snprintf(file, sizeof file, "%s/file.txt", work);
    put(file, "data\n");
    char *a2[] = {(char *)g_exe, "loads", (char *)cs, "--out", file, "--fmu-dir", (char *)fmu_dir, NULL};
    refused(a2, "is a file", "loads --out a file is refused");
    CHECK(same_text(file, "data\n") && count_prefix(work, "file.txt.") == 0, "the file is neither changed nor renamed");
    snprintf(link, sizeof link, "%s/link", work);
    CHECK(symlink(user, link) == 0, "symlink made");
    char *a3[] = {(char *)g_exe, "loads", (char *)cs, "--out", link, "--fmu-dir", (char *)fmu_dir, NULL};
    refused(a3, "symbolic link", "loads --out a symlink is refused");
    CHECK(same_text(notes, "my notes\n"), "the link's target is untouched");
    snprintf(cj, sizeof cj, "%s/case.json", cs);
    char *before = test_read_file(cj);
    char *a4[] = {(char *)g_exe, "mission", (char *)cs, "--out", (char *)cs, "--fmu-dir", (char *)fmu_dir, NULL};
    refused(a4, "case folder", "mission --out the case folder is refused");
    char *a5[] = {(char *)g_exe, "jig", (char *)cs, "--out", (char *)cs, "--fmu-dir", (char *)fmu_dir, NULL};
    refused(a5, "case folder", "jig --out is honoured: the case folder is refused");
    CHECK(before && same_text(cj, before), "case.json untouched");
    free(before);
    char *a6[] = {(char *)g_exe, "simulate", (char *)fixture, "--output", "/dev/full", NULL};
    refused(a6, "is a device", "simulate --output a device is refused");
    snprintf(fmu, sizeof fmu, "%s/X.fmu", work);
    char *orig = test_read_file(fixture);
    char cmd[2600];
    snprintf(cmd, sizeof cmd, "cp '%s' '%s'", fixture, fmu);
    CHECK(system(cmd) == 0, "FMU copied");
    struct stat s0, s1;
    stat(fmu, &s0);
    char *a7[] = {(char *)g_exe, "simulate", fmu, "--output", fmu, NULL};
    refused(a7, "is the input", "simulate X.fmu --output X.fmu is refused");
    CHECK(stat(fmu, &s1) == 0 && s1.st_size == s0.st_size && s1.st_mtime == s0.st_mtime, "the FMU is untouched");
    free(orig);
    snprintf(fifo, sizeof fifo, "%s/pipe.fmu", work);
    CHECK(mkfifo(fifo, 0600) == 0, "FIFO made");
    char *a8[] = {(char *)g_exe, "check", fifo, NULL};
    refused(a8, "not a regular file", "check on a FIFO returns with an error");
}

/* SIGINT to a running mission once its FMUs are extracted */
static void test_interrupt(const char *cs, const char *fmu_dir, const char *work)
{
    char out[1200];
    snprintf(out, sizeof out, "%s/mission_out", work);
    fflush(stdout);
    pid_t p = fork();
    if (p == 0) {
        setenv("TMPDIR", g_tmp, 1);
        freopen("/dev/null", "w", stdout);
        freopen(g_log, "w", stderr);
        execl(g_exe, g_exe, "mission", cs, "--out", out, "--fmu-dir", fmu_dir, (char *)NULL);
        _exit(126);
    }
    /* wait (at most 60 s) for the four extraction folders, then a little longer: the mission flies */
    int seen = 0;
    for (int i = 0; i < 6000 && seen < 4; ++i) {
        struct timespec ts = {0, 10000000};
        nanosleep(&ts, NULL);
        seen = mst_test_count_entries(g_tmp);
    }
    CHECK(seen == 4, "the mission extracted its four FMUs into TMPDIR");
    struct timespec ts = {0, 300000000};
    nanosleep(&ts, NULL);
    kill(p, SIGINT);
    int st = 0;
    waitpid(p, &st, 0);
    CHECK(WIFSIGNALED(st) && WTERMSIG(st) == SIGINT, "mission died of SIGINT");
    CHECK(mst_test_count_entries(g_tmp) == 0, "SIGINT left nothing in TMPDIR (was four folders, 14 MB)");
    CHECK(count_prefix(work, "mission_out") == 0, "no result and nothing beside it");
}

int main(int argc, char **argv)
{
    if (argc < 6) {
        fprintf(stderr, "usage: %s AEROCOSIM CASE_DIR FMU_DIR FIXTURE.fmu WORK_DIR\n", argv[0]);
        return 2;
    }
    g_exe = argv[1];
    const char *work = argv[5];
    char cmd[2400], cs[1200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s' && mkdir -p '%s/tmp'", work, work);
    if (system(cmd) != 0) return 2;
    snprintf(g_tmp, sizeof g_tmp, "%s/tmp", work);
    snprintf(g_log, sizeof g_log, "%s/log.txt", work);
    snprintf(cs, sizeof cs, "%s/case", work);
    snprintf(cmd, sizeof cmd, "cp -r '%s' '%s'", argv[2], cs);
    if (system(cmd) != 0) return 2;
    test_refusals(cs, argv[3], argv[4], work);
    if (!getenv("MST_TEST_VALGRIND")) test_interrupt(cs, argv[3], work);
    return test_summary();
}
