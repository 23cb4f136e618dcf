/* mst_study_run.c: study tasks as child processes (fork/exec of this binary), dependencies, resume, progress,
 * signals. */
#include "mst_study_run.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static volatile sig_atomic_t mst_study_stop = 0;

static void on_signal(int sig)
{
    mst_study_stop = sig;
}

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

mst_study_task *mst_study_plan_add(mst_study_plan *p, const char *name, const mst_study_task *dep, const char *out,
                                   const char *key, int argc, const char *const *argv)
{
    if (p->n == MST_STUDY_MAX_TASKS || argc > MST_STUDY_MAX_ARGS || (dep && (dep < p->t || dep >= p->t + p->n)))
        return NULL;
    mst_study_task *t = &p->t[p->n++];
    memset(t, 0, sizeof *t);
    snprintf(t->name, sizeof t->name, "%s", name);
    t->dep = dep ? (int)(dep - p->t) : -1;
    snprintf(t->out, sizeof t->out, "%s", out);
    snprintf(t->key, sizeof t->key, "%s", key);
    snprintf(t->log, sizeof t->log, "%s.log", out);
    t->argc = argc;
    for (int i = 0; i < argc; ++i)
        snprintf(t->arg[i], sizeof t->arg[i], "%s", argv[i]);
    t->status = -1;
    return t;
}

const mst_study_task *mst_study_plan_find(const mst_study_plan *p, const char *name)
{
    for (int i = 0; i < p->n; ++i)
        if (!strcmp(p->t[i].name, name))
            return &p->t[i];
    return NULL;
}

int mst_study_task_finished(const mst_study_task *t)
{
    char path[4200];
    struct stat st;
    snprintf(path, sizeof path, "%s/%s", t->out, t->key);
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

/* The optimiser's last finished iteration from its checkpoint ({"iter": k, ...}), or -1. */
static int checkpoint_iter(const char *path)
{
    FILE *f = path[0] ? fopen(path, "rb") : NULL;
    if (!f)
        return -1;
    char *buf = NULL;
    size_t cap = 0, n = 0;
    for (;;) {
        if (n + 4096 + 1 > cap) {
            char *b = realloc(buf, cap = 2 * cap + 8192);
            if (!b)
                break;
            buf = b;
        }
        size_t k = fread(buf + n, 1, 4096, f);
        n += k;
        if (k == 0)
            break;
    }
    fclose(f);
    int it = -1;
    if (buf) {
        buf[n] = '\0';
        cJSON *j = cJSON_Parse(buf);
        const cJSON *v = cJSON_GetObjectItemCaseSensitive(j, "iter");
        if (cJSON_IsNumber(v))
            it = v->valueint;
        cJSON_Delete(j);
    }
    free(buf);
    return it;
}

static pid_t start(const mst_study_task *t, const char *self)
{
    char *argv[MST_STUDY_MAX_ARGS + 2];
    argv[0] = (char *)self;
    for (int i = 0; i < t->argc; ++i)
        argv[i + 1] = (char *)t->arg[i];
    argv[t->argc + 1] = NULL;
    fflush(NULL);
    pid_t pid = fork();
    if (pid == 0) {
        int fd = open(t->log, O_WRONLY | O_CREAT | O_APPEND, 0666);
        if (fd >= 0) {
            dup2(fd, 1);
            dup2(fd, 2);
            close(fd);
        }
        signal(SIGINT, SIG_DFL);
        signal(SIGTERM, SIG_DFL);
        execv(self, argv);
        _exit(127);
    }
    return pid;
}

static void fmt_time(double s, char *buf, size_t n)
{
    long k = s > 0 ? (long)(s + 0.5) : 0;
    snprintf(buf, n, "%ld:%02ld", k / 60, k % 60);
}

/* a task's state in this run */
enum { ST_OTHER, ST_WAIT, ST_RUN, ST_OK, ST_FAIL }; /* another rank's, not started, running, ended (or kept), failed */

/* 1: task i's dependency is met, 0: not yet (waiting or running here), -1: failed or not run */
static int dep_met(const mst_study_plan *p, const int *state, int i)
{
    const int d = p->t[i].dep;
    if (d < 0)
        return 1;
    switch (state[d]) {
    case ST_WAIT:
    case ST_RUN:
        return 0;
    case ST_OK:
        return 1;
    case ST_OTHER: /* another rank's, of a lower level: it has ended (the barrier); its key file says how */
        return mst_study_task_finished(&p->t[d]) ? 1 : -1;
    default:
        return -1;
    }
}

/* Progress of this rank: the running tasks, the tasks not yet started and a rough estimate of the rest
 * (mst_study_run.h). */
static void progress(const mst_study_plan *p, const int *state, const int *run, const double *t0, int n_run, int jobs,
                     double t_begin)
{
    double now = now_s(), sum[2] = {0.0, 0.0}, proj = 0.0, rest = 0.0, longest = 0.0;
    int n_done[2] = {0, 0}, n_proj = 0, n_wait[2] = {0, 0};
    char el[32], es[32];
    for (int i = 0; i < p->n; ++i) {
        const int k = p->t[i].max_iter > 0;
        if (state[i] == ST_OK && p->t[i].ran) {
            sum[k] += p->t[i].seconds;
            ++n_done[k];
        } else if (state[i] == ST_WAIT)
            ++n_wait[k];
    }
    const double mean_ana = n_done[0] ? sum[0] / n_done[0] : 0.0;
    for (int r = 0; r < n_run; ++r) {
        const mst_study_task *t = &p->t[run[r]];
        double e = now - t0[r], left = NAN;
        int it = checkpoint_iter(t->checkpoint);
        fmt_time(e, el, sizeof el);
        if (t->max_iter > 0 && it > 0) {
            left = e / it * (t->max_iter > it ? t->max_iter - it : 0);
            proj += e / it * t->max_iter;
            ++n_proj;
            fmt_time(left, es, sizeof es);
            fprintf(stderr, "study: %s: iteration %d of at most %d, elapsed %s, estimate %s left\n", t->name, it,
                    t->max_iter, el, es);
        } else {
            fprintf(stderr, "study: %s: running, elapsed %s\n", t->name, el);
            if (t->max_iter == 0 && e < mean_ana)
                left = mean_ana - e;
        }
        if (isfinite(left)) {
            rest += left;
            longest = left > longest ? left : longest;
        }
    }
    fmt_time(now - t_begin, el, sizeof el);
    const double mean_opt = n_done[1] ? sum[1] / n_done[1] : n_proj ? proj / n_proj : NAN;
    if (n_wait[1] > 0 && !isfinite(mean_opt)) {
        fprintf(stderr, "study: elapsed %s, %d tasks waiting\n", el, n_wait[0] + n_wait[1]);
        return;
    }
    rest = (rest + (n_wait[1] ? mean_opt * n_wait[1] : 0.0) + mean_ana * n_wait[0]) / jobs;
    fmt_time(rest > longest ? rest : longest, es, sizeof es);
    if (n_wait[0] > 0 && n_done[0] == 0) /* no analysis timed yet: said, not counted */
        fprintf(stderr, "study: elapsed %s, %d tasks waiting, estimate %s left and %d analyses not yet timed\n", el,
                n_wait[0] + n_wait[1], es, n_wait[0]);
    else
        fprintf(stderr, "study: elapsed %s, %d tasks waiting, estimate %s left\n", el, n_wait[0] + n_wait[1], es);
}

/* Runs this rank's waiting tasks of the given level (-1: every level), jobs at a time: a task starts when a
 * slot is free and its dependency is met, in the order of order[]; a task whose dependency failed is not
 * started. */
static int run_tasks(mst_study_plan *p, int *state, const int *order, const int *level, int lvl, int jobs,
                     const char *self, double t_begin)
{
    int rc = MST_STUDY_OK, run[MST_STUDY_MAX_TASKS], n_run = 0;
    pid_t pids[MST_STUDY_MAX_TASKS];
    double t0[MST_STUDY_MAX_TASKS], last_print = now_s();
    for (;;) {
        /* block what cannot run, start what can (again while a block may block a dependent) */
        for (int again = 1; again && !mst_study_stop;) {
            again = 0;
            for (int k = 0; k < p->n; ++k) {
                const int i = order[k];
                mst_study_task *t = &p->t[i];
                if (state[i] != ST_WAIT || (lvl >= 0 && level[i] != lvl))
                    continue;
                const int met = dep_met(p, state, i);
                if (met < 0) {
                    fprintf(stderr, "study: %s: not run: %s failed\n", t->name, p->t[t->dep].name);
                    state[i] = ST_FAIL;
                    t->dep_failed = 1;
                    rc = MST_STUDY_FAILED;
                    again = 1;
                    continue;
                }
                if (met == 0 || n_run >= jobs)
                    continue;
                pid_t pid = start(t, self);
                if (pid < 0) {
                    fprintf(stderr, "study: %s: cannot start a process: %s\n", t->name, strerror(errno));
                    t->status = 127;
                    state[i] = ST_FAIL;
                    rc = MST_STUDY_FAILED;
                    again = 1;
                    continue;
                }
                fprintf(stderr, "study: %s: started (log %s)\n", t->name, t->log);
                t->ran = 1;
                state[i] = ST_RUN;
                run[n_run] = i;
                pids[n_run] = pid;
                t0[n_run++] = now_s();
            }
        }
        if (n_run == 0)
            break; /* every task of the level ended or was blocked (or a signal: nothing more starts) */
        int st = 0;
        pid_t w = waitpid(-1, &st, WNOHANG);
        if (w > 0) {
            for (int r = 0; r < n_run; ++r)
                if (pids[r] == w) {
                    mst_study_task *t = &p->t[run[r]];
                    t->seconds = now_s() - t0[r];
                    t->status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
                    state[run[r]] = t->status == 0 ? ST_OK : ST_FAIL;
                    char el[32];
                    fmt_time(t->seconds, el, sizeof el);
                    if (t->status == 0)
                        fprintf(stderr, "study: %s: done in %s\n", t->name, el);
                    else if (!mst_study_stop) {
                        fprintf(stderr, "study: %s: failed (exit status %d, after %s): see %s\n", t->name, t->status,
                                el, t->log);
                        rc = MST_STUDY_FAILED;
                    }
                    run[r] = run[n_run - 1];
                    pids[r] = pids[n_run - 1];
                    t0[r] = t0[n_run - 1];
                    --n_run;
                    break;
                }
            continue;
        }
        if (mst_study_stop > 1) {
            for (int r = 0; r < n_run; ++r)
                kill(pids[r], SIGTERM);
            mst_study_stop = 1; /* forwarded once; now wait for them */
            continue;
        }
        struct timespec ts = {0, 200000000L};
        nanosleep(&ts, NULL);
        if (now_s() - last_print >= 10.0) {
            last_print = now_s();
            progress(p, state, run, t0, n_run, jobs, t_begin);
        }
    }
    return mst_study_stop ? MST_STUDY_INTERRUPTED : rc;
}

int mst_study_run(mst_study_plan *p, int jobs, int rank, int size, void (*barrier)(void))
{
    char self[4096];
    ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n <= 0) {
        fprintf(stderr, "study: cannot find this program's path (/proc/self/exe): %s\n", strerror(errno));
        return MST_STUDY_FAILED;
    }
    self[n] = '\0';
    for (int i = 0; i < p->n; ++i)
        if (p->t[i].dep >= i || p->t[i].dep < -1) {
            fprintf(stderr, "study: %s: its dependency (%d) is not an earlier task of the plan\n", p->t[i].name,
                    p->t[i].dep);
            return MST_STUDY_FAILED;
        }
    struct sigaction sa, old_int, old_term;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
    mst_study_stop = 0;
    /* the order: cost down, then the plan's order (a stable insertion sort); the levels */
    int order[MST_STUDY_MAX_TASKS], level[MST_STUDY_MAX_TASKS], state[MST_STUDY_MAX_TASKS], n_level = 0;
    for (int i = 0; i < p->n; ++i) {
        int k = i;
        for (; k > 0 && p->t[order[k - 1]].cost < p->t[i].cost; --k)
            order[k] = order[k - 1];
        order[k] = i;
        level[i] = p->t[i].dep < 0 ? 0 : level[p->t[i].dep] + 1; /* dep < i (mst_study_plan_add) */
        n_level = level[i] + 1 > n_level ? level[i] + 1 : n_level;
    }
    /* this rank's share: the k-th task of a level in that order runs on rank k mod size */
    int share[MST_STUDY_MAX_TASKS] = {0};
    for (int k = 0; k < p->n; ++k)
        state[order[k]] = share[level[order[k]]]++ % size != rank ? ST_OTHER : ST_WAIT;
    for (int i = 0; i < p->n; ++i)
        if (state[i] == ST_WAIT && mst_study_task_finished(&p->t[i])) {
            fprintf(stderr, "study: %s: finished before, kept (%s)\n", p->t[i].name, p->t[i].out);
            p->t[i].status = 0;
            state[i] = ST_OK;
        }
    if (jobs < 1)
        jobs = 1;
    int rc = MST_STUDY_OK;
    const double t_begin = now_s();
    if (size <= 1)
        rc = run_tasks(p, state, order, level, -1, jobs, self, t_begin);
    else
        for (int l = 0; l < n_level && rc != MST_STUDY_INTERRUPTED; ++l) {
            int r = run_tasks(p, state, order, level, l, jobs, self, t_begin);
            if (r != MST_STUDY_OK)
                rc = r;
            if (barrier && rc != MST_STUDY_INTERRUPTED)
                barrier();
        }
    sigaction(SIGINT, &old_int, NULL);
    sigaction(SIGTERM, &old_term, NULL);
    return rc;
}
