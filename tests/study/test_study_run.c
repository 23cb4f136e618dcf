/* test_study_run.c: the study's scheduler (mst_study_run.h) on fake tasks, without the FMUs (study.run).
 *
 * The tasks are this program itself: mst_study_run execs /proc/self/exe with a task's argv, and
 * `test_study_run task EVENTS NAME OUT KEY MODE ARG` appends "start NAME" to the events file, then sleeps
 * ARG ms (MODE sleep), or waits until the events file holds the line ARG (MODE until, at most 60 s), or
 * fails (MODE fail: "end NAME", exit status 1, no key file); otherwise it writes OUT/KEY, then appends
 * "end NAME".
 * The events file's line order is the order of the events (one O_APPEND write each), so the checks are on
 * the order, never on a time threshold. Asserted:
 *  (a) no barrier, the optimisations first: jobs 2, a chain A -> B of optimisations, an independent
 *      optimisation L that ends only once B has started, and two analyses C, D planned before them all:
 *      L and A start first, B starts after A ended and before L ended (under the old phase barrier B, a task
 *      of phase 1, could start only after L, of phase 0, ended: L would have waited its 60 s and the check
 *      fails), C and D start after B (a ready optimisation before an analysis); every task done, result OK;
 *  (b) a failed dependency: F fails; G (needs F) and H (needs G) are not run and reported ("study: G: not
 *      run: F failed"), an independent I still runs, the result is MST_STUDY_FAILED;
 *  (c) resume: a task whose key file exists is not run again ("finished before, kept"), its dependent runs;
 *  (d) the MPI scheme with two ranks (two processes running the same plan, a barrier on files): every task
 *      runs once, on one rank; a level-(k+1) task starts only after every level-k task ended; dependencies
 *      across ranks are met through the key files, and a failed one on the other rank leaves its dependent
 *      not run and reported by the rank that owns it.
 * Usage: test_study_run <work dir>
 */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "mst_study_run.h"
#include "test_util.h"

static void sleep_ms(long ms)
{
    struct timespec ts = {ms / 1000, (ms % 1000) * 1000000L};
    nanosleep(&ts, NULL);
}

static void append_line(const char *file, const char *what, const char *name)
{
    char line[256];
    int n = snprintf(line, sizeof line, "%s %s\n", what, name);
    int fd = open(file, O_WRONLY | O_CREAT | O_APPEND, 0666);
    if (fd >= 0) {
        if (write(fd, line, (size_t)n) != n)
            perror("write");
        close(fd);
    }
}

/* the events file's lines (at most 256), 0-terminated each; returns their number */
static int read_events(const char *file, char ev[][80])
{
    FILE *f = fopen(file, "r");
    int n = 0;
    if (!f)
        return 0;
    while (n < 256 && fgets(ev[n], 80, f)) {
        ev[n][strcspn(ev[n], "\n")] = '\0';
        ++n;
    }
    fclose(f);
    return n;
}

/* the index of the line "what name", or -1; *count: how many such lines */
static int find_event(char ev[][80], int n, const char *what, const char *name, int *count)
{
    char line[80];
    snprintf(line, sizeof line, "%s %s", what, name);
    int at = -1, c = 0;
    for (int i = 0; i < n; ++i)
        if (!strcmp(ev[i], line)) {
            at = at < 0 ? i : at;
            ++c;
        }
    if (count)
        *count = c;
    return at;
}

/* the task: test_study_run task EVENTS NAME OUT KEY MODE ARG */
static int task_main(int argc, char **argv)
{
    if (argc != 8)
        return 2;
    const char *events = argv[2], *name = argv[3], *out = argv[4], *key = argv[5], *mode = argv[6], *arg = argv[7];
    append_line(events, "start", name);
    if (!strcmp(mode, "fail")) {
        append_line(events, "end", name);
        return 1;
    }
    if (!strcmp(mode, "sleep"))
        sleep_ms(atol(arg));
    else { /* until */
        static char ev[256][80];
        for (int k = 0; k < 3000; ++k) {
            int n = read_events(events, ev), found = 0;
            for (int i = 0; i < n && !found; ++i)
                found = !strcmp(ev[i], arg);
            if (found)
                break;
            sleep_ms(20);
        }
    }
    char path[4200];
    mkdir(out, 0777);
    snprintf(path, sizeof path, "%s/%s", out, key);
    FILE *f = fopen(path, "w");
    if (!f || fclose(f) != 0)
        return 1;
    append_line(events, "end", name);
    return 0;
}

static char work[256];

/* adds the fake task name (mode, arg; cost; dep: a task's name or NULL) of scenario sc */
static mst_study_task *add(mst_study_plan *p, const char *sc, const char *name, const char *dep, int cost,
                           const char *mode, const char *arg)
{
    char events[1200], out[1200];
    snprintf(events, sizeof events, "%s/%s/events.txt", work, sc);
    snprintf(out, sizeof out, "%s/%s/%s", work, sc, name);
    const char *a[] = {"task", events, name, out, "done", mode, arg};
    mst_study_task *t = mst_study_plan_add(p, name, dep ? mst_study_plan_find(p, dep) : NULL, out, "done", 7, a);
    if (t)
        t->cost = cost;
    CHECK(t != NULL && (!dep || t->dep >= 0), "task added");
    return t;
}

/* a scenario's folder with a fresh events file, its stderr log path (log may be NULL) and an empty plan */
static void scenario_dir(const char *sc, char *events, size_t n, char *log, size_t n_log, mst_study_plan *p)
{
    char d[600];
    snprintf(d, sizeof d, "%s/%s", work, sc);
    mkdir(d, 0777);
    snprintf(events, n, "%s/events.txt", d);
    unlink(events);
    if (log)
        snprintf(log, n_log, "%s/stderr.txt", d);
    memset(p, 0, sizeof *p);
}

/* runs the plan with stderr into log (read back into buf) */
static int run_logged(mst_study_plan *p, int jobs, int rank, int size, void (*barrier)(void), const char *log,
                      char *buf, size_t n)
{
    fflush(stderr);
    int saved = dup(2), fd = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0666);
    dup2(fd, 2);
    close(fd);
    int rc = mst_study_run(p, jobs, rank, size, barrier);
    fflush(stderr);
    dup2(saved, 2);
    close(saved);
    buf[0] = '\0';
    FILE *f = fopen(log, "r");
    if (f) {
        size_t k = fread(buf, 1, n - 1, f);
        buf[k] = '\0';
        fclose(f);
    }
    return rc;
}

static mst_study_plan plan;
static char ev[256][80], err[65536];

static void test_no_barrier(void)
{
    char events[1200], log[1200];
    scenario_dir("a", events, sizeof events, log, sizeof log, &plan);
    add(&plan, "a", "C", NULL, 0, "sleep", "50");
    add(&plan, "a", "D", NULL, 0, "sleep", "50");
    add(&plan, "a", "L", NULL, 2, "until", "start B");
    add(&plan, "a", "A", NULL, 2, "sleep", "100");
    add(&plan, "a", "B", "A", 2, "sleep", "50");
    int rc = run_logged(&plan, 2, 0, 1, NULL, log, err, sizeof err);
    CHECK(rc == MST_STUDY_OK, "(a) every task succeeded");
    for (int i = 0; i < plan.n; ++i)
        CHECK(plan.t[i].ran && plan.t[i].status == 0, "(a) task ran with status 0");
    int n = read_events(events, ev), c = 0;
    for (int i = 0; i < n; ++i)
        printf("(a) event %d: %s\n", i, ev[i]);
    const int sL = find_event(ev, n, "start", "L", NULL), eL = find_event(ev, n, "end", "L", NULL);
    const int sA = find_event(ev, n, "start", "A", NULL), eA = find_event(ev, n, "end", "A", NULL);
    const int sB = find_event(ev, n, "start", "B", &c), sC = find_event(ev, n, "start", "C", NULL),
              sD = find_event(ev, n, "start", "D", NULL);
    CHECK(n == 10, "(a) ten events: five starts, five ends");
    CHECK(c == 1, "(a) B started once");
    CHECK((sL == 0 && sA == 1) || (sL == 1 && sA == 0), "(a) the optimisations L and A started first");
    CHECK(sB > eA && eA >= 0, "(a) B started after its dependency A ended");
    CHECK(sB >= 0 && sB < eL, "(a) B started before L ended: no phase barrier");
    CHECK(sC > sB && sD > sB, "(a) the analyses C and D (planned first) started after the ready optimisation B");
    CHECK(strstr(err, "study: B: started") != NULL, "(a) progress line of a start");
}

static void test_failed_dep(void)
{
    char events[1200], log[1200];
    scenario_dir("b", events, sizeof events, log, sizeof log, &plan);
    add(&plan, "b", "F", NULL, 2, "fail", "0");
    add(&plan, "b", "G", "F", 2, "sleep", "10");
    add(&plan, "b", "H", "G", 0, "sleep", "10");
    add(&plan, "b", "I", NULL, 0, "sleep", "100");
    int rc = run_logged(&plan, 2, 0, 1, NULL, log, err, sizeof err);
    CHECK(rc == MST_STUDY_FAILED, "(b) the result is MST_STUDY_FAILED");
    CHECK(plan.t[0].ran && plan.t[0].status == 1, "(b) F ran and failed");
    for (int i = 1; i <= 2; ++i)
        CHECK(!plan.t[i].ran && plan.t[i].status == -1 && plan.t[i].dep_failed, "(b) G and H not run");
    CHECK(plan.t[3].ran && plan.t[3].status == 0, "(b) the independent I ran");
    int n = read_events(events, ev);
    CHECK(find_event(ev, n, "start", "G", NULL) < 0 && find_event(ev, n, "start", "H", NULL) < 0,
          "(b) no start of G or H");
    CHECK(find_event(ev, n, "end", "I", NULL) >= 0, "(b) I ended");
    CHECK(strstr(err, "study: G: not run: F failed\n") != NULL, "(b) G reported");
    CHECK(strstr(err, "study: H: not run: G failed\n") != NULL, "(b) H reported");
    printf("(b) stderr:\n%s", err);
}

static void test_resume(void)
{
    char events[1200], log[1200], key[2200];
    scenario_dir("c", events, sizeof events, log, sizeof log, &plan);
    mst_study_task *k = add(&plan, "c", "K", NULL, 2, "sleep", "10");
    add(&plan, "c", "K2", "K", 0, "sleep", "10");
    if (!k)
        return;
    mkdir(k->out, 0777);
    snprintf(key, sizeof key, "%s/%s", k->out, k->key);
    FILE *f = fopen(key, "w");
    CHECK(f && fclose(f) == 0, "(c) K's key file written beforehand");
    int rc = run_logged(&plan, 2, 0, 1, NULL, log, err, sizeof err);
    CHECK(rc == MST_STUDY_OK, "(c) result OK");
    CHECK(!plan.t[0].ran && plan.t[0].status == 0, "(c) K kept, not run");
    CHECK(plan.t[1].ran && plan.t[1].status == 0, "(c) K2 ran (its dependency finished before)");
    int n = read_events(events, ev);
    CHECK(find_event(ev, n, "start", "K", NULL) < 0, "(c) no start of K");
    CHECK(find_event(ev, n, "end", "K2", NULL) >= 0, "(c) K2 ended");
    CHECK(strstr(err, "study: K: finished before, kept") != NULL, "(c) K reported as kept");
}

/* two ranks: a barrier on files work/d/bar-<k>-<rank> */
static int my_rank, n_barrier;

static void file_barrier(void)
{
    char mine[1300], other[1300];
    snprintf(mine, sizeof mine, "%s/d/bar-%d-%d", work, n_barrier, my_rank);
    snprintf(other, sizeof other, "%s/d/bar-%d-%d", work, n_barrier, 1 - my_rank);
    ++n_barrier;
    FILE *f = fopen(mine, "w");
    if (f)
        fclose(f);
    struct stat st;
    for (int k = 0; k < 6000 && stat(other, &st) != 0; ++k)
        sleep_ms(20);
}

static void test_mpi_levels(void)
{
    char events[1200], log[2][1200];
    scenario_dir("d", events, sizeof events, NULL, 0, &plan);
    /* levels 0: X0 Y0 Z0 W0; 1: Y1 X1 W1; 2: Z2. In the order (cost down, then the plan's) the k-th task
     * of a level runs on rank k mod 2: X0, Z0 | Y0, W0; Y1, W1 | X1; Z2 | - : Y1 needs Y0 of the other rank,
     * X1 X0 of the other, W1 the other's failed W0, Z2 the other's X1. */
    add(&plan, "d", "X0", NULL, 2, "sleep", "200");
    add(&plan, "d", "Y0", NULL, 2, "sleep", "50");
    add(&plan, "d", "Z0", NULL, 0, "sleep", "50");
    add(&plan, "d", "W0", NULL, 0, "fail", "0");
    add(&plan, "d", "Y1", "Y0", 0, "sleep", "50");
    add(&plan, "d", "X1", "X0", 0, "sleep", "50");
    add(&plan, "d", "W1", "W0", 0, "sleep", "50");
    add(&plan, "d", "Z2", "X1", 0, "sleep", "50");
    pid_t pid[2];
    for (int r = 0; r < 2; ++r) {
        snprintf(log[r], sizeof log[r], "%s/d/stderr-%d.txt", work, r);
        fflush(NULL);
        pid[r] = fork();
        if (pid[r] == 0) {
            my_rank = r;
            static char buf[65536];
            _exit(run_logged(&plan, 2, r, 2, file_barrier, log[r], buf, sizeof buf));
        }
    }
    int rc[2];
    for (int r = 0; r < 2; ++r) {
        int st = 0;
        waitpid(pid[r], &st, 0);
        rc[r] = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    }
    CHECK((rc[0] == MST_STUDY_FAILED) + (rc[1] == MST_STUDY_FAILED) >= 1 && rc[0] != -1 && rc[1] != -1 &&
              rc[0] != MST_STUDY_INTERRUPTED && rc[1] != MST_STUDY_INTERRUPTED,
          "(d) the ranks ended, one or both with MST_STUDY_FAILED (W0)");
    int n = read_events(events, ev);
    for (int i = 0; i < n; ++i)
        printf("(d) event %d: %s\n", i, ev[i]);
    const char *run[] = {"X0", "Y0", "Z0", "W0", "Y1", "X1", "Z2"};
    const int lv[] = {0, 0, 0, 0, 1, 1, 2};
    for (int i = 0; i < 7; ++i) {
        int c = 0;
        const int s = find_event(ev, n, "start", run[i], &c);
        CHECK(c == 1, "(d) every runnable task started exactly once");
        for (int j = 0; j < 7; ++j)
            if (lv[j] < lv[i]) {
                const int e = find_event(ev, n, "end", run[j], NULL);
                CHECK(e >= 0 && s > e, "(d) a task started after every task of the lower levels ended");
            }
    }
    CHECK(find_event(ev, n, "start", "W1", NULL) < 0, "(d) W1 not run (W0 failed on the other rank)");
    static char e0[65536], e1[65536];
    FILE *f;
    e0[0] = e1[0] = '\0';
    if ((f = fopen(log[0], "r"))) {
        e0[fread(e0, 1, sizeof e0 - 1, f)] = '\0';
        fclose(f);
    }
    if ((f = fopen(log[1], "r"))) {
        e1[fread(e1, 1, sizeof e1 - 1, f)] = '\0';
        fclose(f);
    }
    printf("(d) rank 0:\n%s(d) rank 1:\n%s", e0, e1);
    CHECK((strstr(e0, "study: W1: not run: W0 failed\n") != NULL) + (strstr(e1, "study: W1: not run: W0 failed\n") != NULL) == 1,
          "(d) W1 reported by one rank");
    CHECK(n_barrier == 0, "(d) the barriers were called in the ranks' processes only");
}

int main(int argc, char **argv)
{
    if (argc > 1 && !strcmp(argv[1], "task"))
        return task_main(argc, argv);
    if (argc != 2 || strlen(argv[1]) >= sizeof work) {
        fprintf(stderr, "usage: test_study_run <work dir>\n");
        return 2;
    }
    snprintf(work, sizeof work, "%s", argv[1]);
    char cmd[1100];
    snprintf(cmd, sizeof cmd, "rm -rf '%s' && mkdir -p '%s'", work, work);
    if (system(cmd) != 0)
        return 1;
    test_no_barrier();
    test_failed_dep();
    test_resume();
    test_mpi_levels();
    return test_summary();
}
