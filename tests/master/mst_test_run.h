/* mst_test_run.h: helpers for the master's tests: run a command capturing its output, count directory entries. */
#ifndef MST_TEST_RUN_H
#define MST_TEST_RUN_H

#include <dirent.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

/* Exit status valgrind gives a child with a memory error or leak (MST_TEST_VALGRIND runs). */
#define MST_TEST_VALGRIND_RC 97

/* Runs argv (argv[0] a path) with TMPDIR=tmpdir (if not NULL), stdout and stderr both to out_file.
 * If the environment variable MST_TEST_VALGRIND names valgrind, the command runs under it (memcheck,
 * exit status 97 on any error or definite/indirect leak): the CLI itself is checked, not only this driver.
 * Returns the exit status, or -1 if it did not exit normally. *output receives the malloc'd output. */
static inline int mst_test_run(char *const argv[], const char *tmpdir, const char *out_file, char **output)
{
    fflush(stdout);
    pid_t pid = fork();
    if (pid < 0)
        return -1;
    if (pid == 0) {
        int fd = open(out_file, O_WRONLY | O_CREAT | O_TRUNC, 0600);
        if (fd < 0)
            _exit(125);
        dup2(fd, 1);
        dup2(fd, 2);
        close(fd);
        if (tmpdir)
            setenv("TMPDIR", tmpdir, 1);
        const char *vg = getenv("MST_TEST_VALGRIND");
        if (vg && vg[0]) {
            size_t n = 0;
            while (argv[n])
                ++n;
            char **va = calloc(n + 8, sizeof *va);
            if (!va)
                _exit(125);
            va[0] = (char *)vg;
            va[1] = "--quiet";
            va[2] = "--error-exitcode=97";
            va[3] = "--leak-check=full";
            va[4] = "--errors-for-leak-kinds=definite,indirect";
            va[5] = "--show-leak-kinds=definite,indirect";
            for (size_t i = 0; i <= n; ++i)
                va[6 + i] = argv[i];
            execv(vg, va);
            _exit(126);
        }
        execv(argv[0], argv);
        _exit(126);
    }
    int st = 0;
    if (waitpid(pid, &st, 0) != pid)
        return -1;
    if (output) {
        *output = NULL;
        FILE *f = fopen(out_file, "rb");
        if (f) {
            fseek(f, 0, SEEK_END);
            long n = ftell(f);
            fseek(f, 0, SEEK_SET);
            char *buf = malloc((size_t)(n > 0 ? n : 0) + 1);
            if (buf) {
                size_t got = fread(buf, 1, (size_t)(n > 0 ? n : 0), f);
                buf[got] = '\0';
            }
            *output = buf;
            fclose(f);
        }
    }
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* Number of entries in a directory other than . and ..; -1 if it cannot be read. */
static inline int mst_test_count_entries(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return -1;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)))
        if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0)
            ++n;
    closedir(d);
    return n;
}

static inline int mst_test_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

#endif
