/* mst_study_run.c: study tasks as child processes (fork/exec of this binary), phases, resume, progress, signals. */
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

mst_study_task *mst_study_plan_add(mst_study_plan *p, const char *name, int phase, const char *out, const char *key,
                                   int argc, const char *const *argv)
{
    if (p->n == MST_STUDY_MAX_TASKS || argc > MST_STUDY_MAX_ARGS)
        return NULL;
    mst_study_task *t = &p->t[p->n++];
    memset(t, 0, sizeof *t);
    snprintf(t->name, sizeof t->name, "%s", name);
    t->phase = phase;
    snprintf(t->out, sizeof t->out, "%s", out);
    snprintf(t->key, sizeof t->key, "%s", key);
    snprintf(t->log, sizeof t->log, "%s.log", out);
    t->argc = argc;
    for (int i = 0; i < argc; ++i)
        snprintf(t->arg[i], sizeof t->arg[i], "%s", argv[i]);
    t->status = -1;
    return t;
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

static void progress(const mst_study_plan *p, const int *run, const double *t0, int n_run, int n_left,
                     double mean_task, double t_begin)
{
    double now = now_s(), rest = 0.0;
    char el[32], es[32];
    for (int r = 0; r < n_run; ++r) {
        const mst_study_task *t = &p->t[run[r]];
        double e = now - t0[r], left = NAN;
        int it = checkpoint_iter(t->checkpoint);
        fmt_time(e, el, sizeof el);
        if (t->max_iter > 0 && it > 0) {
            left = e / it * (t->max_iter > it ? t->max_iter - it : 0);
            fmt_time(left, es, sizeof es);
            fprintf(stderr, "study: %s: iteration %d of at most %d, elapsed %s, estimate %s left\n", t->name, it,
                    t->max_iter, el, es);
        } else
            fprintf(stderr, "study: %s: running, elapsed %s\n", t->name, el);
        if (isfinite(left) && left > rest)
            rest = left;
    }
    fmt_time(now - t_begin, el, sizeof el);
    if (n_left > 0 && mean_task > 0.0) {
        fmt_time(rest + mean_task * n_left, es, sizeof es);
        fprintf(stderr, "study: phase elapsed %s, %d tasks waiting, estimate %s left\n", el, n_left, es);
    }
}

static int run_phase(mst_study_plan *p, int phase, int jobs, int rank, int size, const char *self)
{
    int rc = MST_STUDY_OK, share = 0, queue[MST_STUDY_MAX_TASKS], nq = 0;
    for (int i = 0; i < p->n; ++i) {
        mst_study_task *t = &p->t[i];
        if (t->phase != phase)
            continue;
        if (share++ % size != rank)
            continue;
        if (mst_study_task_finished(t)) {
            fprintf(stderr, "study: %s: finished before, kept (%s)\n", t->name, t->out);
            t->status = 0;
            continue;
        }
        queue[nq++] = i;
    }
    int run[MST_STUDY_MAX_TASKS], n_run = 0, next = 0, n_done = 0;
    pid_t pids[MST_STUDY_MAX_TASKS];
    double t0[MST_STUDY_MAX_TASKS], sum_done = 0.0, t_begin = now_s(), last_print = t_begin;
    while (next < nq || n_run > 0) {
        while (!mst_study_stop && n_run < jobs && next < nq) {
            mst_study_task *t = &p->t[queue[next++]];
            pid_t pid = start(t, self);
            if (pid < 0) {
                fprintf(stderr, "study: %s: cannot start a process: %s\n", t->name, strerror(errno));
                t->status = 127;
                rc = MST_STUDY_FAILED;
                continue;
            }
            fprintf(stderr, "study: %s: started (log %s)\n", t->name, t->log);
            t->ran = 1;
            run[n_run] = (int)(t - p->t);
            pids[n_run] = pid;
            t0[n_run++] = now_s();
        }
        if (mst_study_stop && next < nq)
            next = nq; /* start nothing more */
        int st = 0;
        pid_t w = waitpid(-1, &st, WNOHANG);
        if (w > 0) {
            for (int r = 0; r < n_run; ++r)
                if (pids[r] == w) {
                    mst_study_task *t = &p->t[run[r]];
                    t->seconds = now_s() - t0[r];
                    t->status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
                    char el[32];
                    fmt_time(t->seconds, el, sizeof el);
                    if (t->status == 0) {
                        fprintf(stderr, "study: %s: done in %s\n", t->name, el);
                        sum_done += t->seconds;
                        ++n_done;
                    } else if (!mst_study_stop) {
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
        if (now_s() - last_print >= 10.0 && n_run > 0) {
            last_print = now_s();
            progress(p, run, t0, n_run, nq - next, n_done ? sum_done / n_done : 0.0, t_begin);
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
    struct sigaction sa, old_int, old_term;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
    mst_study_stop = 0;
    int rc = MST_STUDY_OK;
    for (int phase = 0; phase < MST_STUDY_N_PHASES && rc != MST_STUDY_INTERRUPTED; ++phase) {
        int r = run_phase(p, phase, jobs, rank, size, self);
        if (r != MST_STUDY_OK)
            rc = r;
        if (barrier && rc != MST_STUDY_INTERRUPTED)
            barrier();
    }
    sigaction(SIGINT, &old_int, NULL);
    sigaction(SIGTERM, &old_term, NULL);
    return rc;
}
