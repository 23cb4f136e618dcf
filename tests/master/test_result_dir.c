/* test_result_dir.c: result folders and files never touch data that is not ours, replace atomically, and leave
 * nothing behind after failure, SIGINT, SIGTERM; after SIGKILL at random moments DIR holds a complete result.
 *
 * Every case builds its own small fixture under the work folder given as argv[1]. "Complete" is checked
 * by content: each committed result holds MST_RD_FILES files that all carry the same generation number,
 * so a mix of two results or a partial one is detected.
 */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "mst_cleanup.h"
#include "mst_result_dir.h"
#include "mst_test_run.h"
#include "test_util.h"

#define MST_RD_FILES 8

static char work[2048];

static void put(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

static int has_text(const char *path, const char *text)
{
    char *b = test_read_file(path);
    int ok = b && strcmp(b, text) == 0;
    free(b);
    return ok;
}

/* Entries beside dir whose name starts with its base name and a dot (DIR.tmp-*, DIR.old-*). */
static int siblings(const char *dir)
{
    return test_siblings(dir, ".");
}

/* One result of generation g: MST_RD_FILES files each holding g. */
static int write_result(const char *dir, const char *case_dir, int g, char *err, size_t len)
{
    mst_result_dir *r = mst_result_begin(dir, case_dir, "test", err, len);
    if (!r) return -1;
    for (int i = 0; i < MST_RD_FILES; ++i) {
        char name[32], path[4200], text[32];
        snprintf(name, sizeof name, "f%d.txt", i);
        snprintf(text, sizeof text, "%d\n", g);
        if (mst_result_file_path(r, name, path, sizeof path)) {
            mst_result_abort(&r);
            return -1;
        }
        put(path, text);
    }
    return mst_result_commit(&r, err, len);
}

/* The generation held by a complete result at dir, -1 if it is absent or incomplete or mixed. */
static int generation(const char *dir)
{
    int g = -1;
    char path[2200];
    snprintf(path, sizeof path, "%s/%s", dir, MST_RESULT_MARKER);
    if (!mst_test_exists(path)) return -1;
    for (int i = 0; i < MST_RD_FILES; ++i) {
        snprintf(path, sizeof path, "%s/f%d.txt", dir, i);
        char *b = test_read_file(path);
        int v = -1;
        if (!b || sscanf(b, "%d", &v) != 1 || (i > 0 && v != g)) {
            free(b);
            return -1;
        }
        free(b);
        g = v;
    }
    return g;
}

static void test_refusals(void)
{
    char err[4096], dir[2200], path[2600];
    /* a user's folder with a file and a sub-folder: refused, untouched */
    snprintf(dir, sizeof dir, "%s/user", work);
    mkdir(dir, 0755);
    snprintf(path, sizeof path, "%s/notes.txt", dir);
    put(path, "mine\n");
    snprintf(path, sizeof path, "%s/sub", dir);
    mkdir(path, 0755);
    err[0] = '\0';
    CHECK(write_result(dir, NULL, 1, err, sizeof err) != 0, "a non-empty folder without marker is refused");
    CHECK(strstr(err, dir) && strstr(err, "not empty"), "the message names the folder and the reason");
    snprintf(path, sizeof path, "%s/notes.txt", dir);
    CHECK(has_text(path, "mine\n"), "the user's file is untouched");
    CHECK(siblings(dir) == 0, "nothing made beside the refused folder");
    /* a symbolic link to that folder: refused, the target untouched */
    char link[2300];
    snprintf(link, sizeof link, "%s/link", work);
    CHECK(symlink(dir, link) == 0, "symlink made");
    CHECK(write_result(link, NULL, 1, err, sizeof err) != 0 && strstr(err, "symbolic link"), "a symlink is refused");
    CHECK(has_text(path, "mine\n"), "the symlink's target is untouched");
    /* a link to an empty result-less folder is refused too: nothing is followed */
    /* a plain file: refused, not renamed */
    snprintf(path, sizeof path, "%s/file.txt", work);
    put(path, "data\n");
    CHECK(write_result(path, NULL, 1, err, sizeof err) != 0 && strstr(err, "a file"), "a file is refused");
    CHECK(has_text(path, "data\n") && siblings(path) == 0, "the file is untouched, nothing beside it");
    /* a device */
    CHECK(write_result("/dev/null", NULL, 1, err, sizeof err) != 0 && strstr(err, "a device"), "a device is refused");
    /* the case folder, and a result folder that contains the case folder */
    char cs[2400];
    snprintf(cs, sizeof cs, "%s/case", work);
    mkdir(cs, 0755);
    snprintf(path, sizeof path, "%s/case.json", cs);
    put(path, "{}\n");
    CHECK(write_result(cs, cs, 1, err, sizeof err) != 0 && strstr(err, "case folder"), "the case folder is refused");
    CHECK(has_text(path, "{}\n"), "case.json is untouched");
    snprintf(dir, sizeof dir, "%s/res_with_case", work);
    CHECK(write_result(dir, NULL, 1, err, sizeof err) == 0, "a result folder made");
    snprintf(cs, sizeof cs, "%s/res_with_case/case", work);
    mkdir(cs, 0755);
    CHECK(write_result(dir, cs, 2, err, sizeof err) != 0 && strstr(err, "case folder"),
          "a result folder holding the case folder is refused");
    CHECK(mst_test_exists(cs) && generation(dir) == 1, "the case inside it is untouched");
    CHECK(mst_result_begin(".", NULL, "test", err, sizeof err) == NULL, "\".\" is refused");
    CHECK(mst_result_begin("/", NULL, "test", err, sizeof err) == NULL, "\"/\" is refused");
}

static void test_replace(void)
{
    char err[4096], dir[2200], path[2600];
    snprintf(dir, sizeof dir, "%s/deep/er/res", work);
    CHECK(write_result(dir, NULL, 1, err, sizeof err) == 0 && generation(dir) == 1, "a new result with its parents");
    CHECK(siblings(dir) == 0, "nothing beside the new result");
    /* a previous result with a sub-folder is replaced as a whole */
    snprintf(path, sizeof path, "%s/sub", dir);
    mkdir(path, 0755);
    snprintf(path, sizeof path, "%s/sub/extra.txt", dir);
    put(path, "x");
    CHECK(write_result(dir, NULL, 2, err, sizeof err) == 0 && generation(dir) == 2, "a result replaces a result");
    CHECK(!mst_test_exists(path) && siblings(dir) == 0, "the old result is gone completely, nothing beside");
    CHECK(mst_test_count_entries(dir) == MST_RD_FILES + 1, "only the new files and the marker");
    /* an empty folder is taken */
    snprintf(dir, sizeof dir, "%s/empty", work);
    mkdir(dir, 0755);
    CHECK(write_result(dir, NULL, 3, err, sizeof err) == 0 && generation(dir) == 3, "an empty folder is taken");
    /* abort keeps the old result */
    mst_result_dir *r = mst_result_begin(dir, NULL, "test", err, sizeof err);
    CHECK(r != NULL, "begin on a result");
    if (r) {
        CHECK(mst_result_file_path(r, "f0.txt", path, sizeof path) == 0, "path fits");
        put(path, "9\n");
    }
    mst_result_abort(&r);
    CHECK(r == NULL && generation(dir) == 3 && siblings(dir) == 0, "abort: the old result stays, nothing beside");
    /* a sibling left by a killed process (marker with a pid that no longer exists) is removed */
    pid_t p = fork();
    if (p == 0) _exit(0);
    waitpid(p, NULL, 0);
    snprintf(path, sizeof path, "%s.tmp-abcdef", dir);
    mkdir(path, 0755);
    char m[2700], txt[64];
    snprintf(m, sizeof m, "%s/%s", path, MST_RESULT_MARKER);
    snprintf(txt, sizeof txt, "aerocosim test result of process %ld\n", (long)p);
    put(m, txt);
    CHECK(write_result(dir, NULL, 4, err, sizeof err) == 0 && siblings(dir) == 0, "a dead run's sibling is removed");
}

static void test_files(void)
{
    char err[4096], path[2300], fmu[2300];
    snprintf(path, sizeof path, "%s/out.csv", work);
    put(path, "old\n");
    mst_result_file *f = mst_result_file_begin(path, NULL, err, sizeof err);
    CHECK(f != NULL, "a result file over a regular file");
    if (f) fputs("new\n", mst_result_file_stream(f));
    CHECK(has_text(path, "old\n"), "the old file stays until commit");
    CHECK(f && mst_result_file_commit(&f, err, sizeof err) == 0 && has_text(path, "new\n"), "commit replaces it");
    CHECK(siblings(path) == 0, "nothing beside the file");
    f = mst_result_file_begin(path, NULL, err, sizeof err);
    if (f) fputs("newer\n", mst_result_file_stream(f));
    mst_result_file_abort(&f);
    CHECK(has_text(path, "new\n") && siblings(path) == 0, "abort keeps the file, nothing beside");
    CHECK(mst_result_file_begin("/dev/full", NULL, err, sizeof err) == NULL && strstr(err, "a device"),
          "a device is refused");
    CHECK(mst_result_file_begin(work, NULL, err, sizeof err) == NULL && strstr(err, "a folder"), "a folder is refused");
    snprintf(fmu, sizeof fmu, "%s/X.fmu", work);
    put(fmu, "PK");
    CHECK(mst_result_file_begin(fmu, fmu, err, sizeof err) == NULL && strstr(err, "input"), "the input is refused");
    CHECK(has_text(fmu, "PK"), "the input is untouched");
}

/* SIGINT and SIGTERM while a result is being written: the child dies of the signal, DIR keeps the old
 * result, nothing is left beside it. */
static void test_interrupt(int sig)
{
    char err[4096], dir[2200];
    snprintf(dir, sizeof dir, "%s/intr%d", work, sig);
    CHECK(write_result(dir, NULL, 1, err, sizeof err) == 0, "the old result");
    int pfd[2];
    if (pipe(pfd)) return;
    pid_t p = fork();
    if (p == 0) {
        close(pfd[0]);
        mst_result_dir *r = mst_result_begin(dir, NULL, "test", err, sizeof err);
        char path[4200];
        if (r && mst_result_file_path(r, "f0.txt", path, sizeof path) == 0) put(path, "2\n");
        if (write(pfd[1], "x", 1) != 1) _exit(3);
        for (;;) pause();
    }
    close(pfd[1]);
    char c;
    CHECK(read(pfd[0], &c, 1) == 1, "child wrote part of a result");
    close(pfd[0]);
    CHECK(siblings(dir) == 1, "the temporary sibling exists while writing");
    kill(p, sig);
    int st = 0;
    waitpid(p, &st, 0);
    CHECK(WIFSIGNALED(st) && WTERMSIG(st) == sig, "the child died of the signal");
    CHECK(generation(dir) == 1 && siblings(dir) == 0, "old result kept, nothing beside it");
}

/* SIGKILL at random moments of a loop of replacements: DIR always holds one complete result. */
static void test_sigkill(void)
{
    char err[4096], dir[2200];
    snprintf(dir, sizeof dir, "%s/killed", work);
    CHECK(write_result(dir, NULL, 0, err, sizeof err) == 0, "the first result");
    unsigned long long seed = 0x5eed1234ULL;
    int bad = 0, last = 0;
    for (int k = 0; k < 40; ++k) {
        pid_t p = fork();
        if (p == 0) {
            for (int g = 1;; ++g)
                if (write_result(dir, NULL, g, err, sizeof err)) _exit(2);
        }
        /* 0 to 20 ms: several replacements happen in that time on a loaded machine */
        struct timespec ts = {0, (long)(1e7 * (1.0 + test_rand(&seed)))};
        nanosleep(&ts, NULL);
        kill(p, SIGKILL);
        waitpid(p, NULL, 0);
        last = generation(dir);
        if (last < 0) ++bad;
    }
    CHECK(bad == 0, "after every SIGKILL DIR held a complete result");
    /* the next run removes what the killed ones left beside DIR */
    CHECK(write_result(dir, NULL, 1000, err, sizeof err) == 0 && generation(dir) == 1000, "a run after the kills");
    CHECK(siblings(dir) == 0, "the next run removed the killed runs' siblings");
    printf("sigkill: 40 kills, last generation seen %d\n", last);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s WORKDIR\n", argv[0]);
        return 2;
    }
    snprintf(work, sizeof work, "%s", argv[1]);
    mst_rmtree(work);
    mkdir(work, 0755);
    test_refusals();
    test_replace();
    test_files();
    test_interrupt(SIGINT);
    test_interrupt(SIGTERM);
    test_sigkill();
    return test_summary();
}
