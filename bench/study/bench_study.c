/* bench_study.c: the whole study's wall time (issue 12's goal: under 30 minutes on this 2-core machine).
 *
 * Runs `aerocosim study <case> --out <dir> --jobs <N> [extra options]` once, fresh (the work folder is
 * removed first), and prints the wall time, its ratio to the 30-minute goal, and every task's time from
 * the study's report. Usage: bench_study [out dir] [jobs] [extra study options...]; defaults: the a320
 * case, /tmp/aerocosim-bench-study, 2 jobs, every objective. A reduced run:
 *   bench_study /tmp/s 2 --objectives owe --max-iter 5 --no-accuracy
 */
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "bench_clock.h"

extern char **environ;

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "/tmp/aerocosim-bench-study", *jobs = argc > 2 ? argv[2] : "2";
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s.work'", out, out);
    if (system(cmd) != 0)
        return 1;
    const char *a[64] = {BENCH_AEROCOSIM, "study", BENCH_CASE, "--out", out, "--jobs", jobs, "--fmu-dir", BENCH_FMU_DIR};
    int n = 9;
    for (int i = 3; i < argc && n < 63; ++i)
        a[n++] = argv[i];
    a[n] = NULL;
    printf("bench_study: %s", a[0]);
    for (int i = 1; i < n; ++i)
        printf(" %s", a[i]);
    printf("\n");
    fflush(stdout);
    double t0 = bench_now();
    pid_t pid;
    int st = 0;
    if (posix_spawn(&pid, a[0], NULL, NULL, (char **)a, environ) != 0 || waitpid(pid, &st, 0) != pid) {
        printf("bench_study: cannot run %s\n", a[0]);
        return 1;
    }
    double t = bench_now() - t0;
    printf("bench_study: exit status %d, wall time %.1f s = %.2f x the 30-minute goal\n",
           WIFEXITED(st) ? WEXITSTATUS(st) : -1, t, t / 1800.0);
    /* the tasks' times, from the report's table */
    snprintf(cmd, sizeof cmd, "%s/report.html", out);
    FILE *f = fopen(cmd, "r");
    char line[8192];
    while (f && fgets(line, sizeof line, f))
        if (strncmp(line, "<tr><td>", 8) == 0) {
            char *name = line + 8, *e = strstr(name, "</td>"), *last = strrchr(line, '<');
            char *tt = e ? strstr(e, "</code></td><td>") : NULL;
            if (!e || !tt || !last)
                continue;
            *e = '\0';
            char *time_cell = strstr(tt + 16, "</td><td>");
            printf("  %-28s %s", name, time_cell ? time_cell + 9 : "\n");
        }
    if (f)
        fclose(f);
    return 0;
}
