/* test_opt_driver.c: the Ipopt driver on small problems with known optima; checkpoint, kill -9, resume, SIGINT.
 *
 * Usage: test_opt_driver <work dir> <hs71|quadratic|evalerror|stopped|kill|sigint|badcheckpoint>
 *   hs71       Hock-Schittkowski 71 (the problem of Ipopt's own examples): f* = 17.0140171451792 at
 *              x* = (1, 4.7429996, 3.8211500, 1.3794083) (Hock & Schittkowski 1981; Ipopt's documented
 *              solution); relative 1e-6 on x and 1e-8 on f* (tol 1e-9 on the KKT conditions).
 *   quadratic  min sum w_i (x_i - a_i)^2, two block equality constraints c_b^T x_b = b_b (sparse Jacobian,
 *              8 of 16 entries declared): KKT in closed form x_i = a_i - lambda_b c_i / (2 w_i),
 *              lambda_b = (c_b^T a_b - b_b) / sum c_i^2 / (2 w_i); x and Ipopt's multipliers to 1e-7.
 *   evalerror  min 10 (x0 - 2)^2 + (x1 - 1)^2, the function undefined for x0 > 3 (callback error): from 0
 *              the first L-BFGS step (unit initial Hessian: step -grad = 40) lands in the error region; the
 *              run must record the error, shorten the step and still reach (2, 1) to 1e-6.
 *   stopped    min (x0 - 10)^2 + (x1 - 1)^2, x0 + x1 <= 100, keep_best set, and an ipopt.opt in the work
 *              dir that makes Ipopt give up (diverging_iterates_tol 3: status 4 on the way to x0 = 10): the
 *              driver must return status "stopped" with the best feasible iterate it kept (feasible, better
 *              than the start's f = 101, no recorded iterate better), not "failed".
 *   kill       chained Rosenbrock (n = 10, x* = 1): a child process is killed with SIGKILL after iteration
 *              6's checkpoint (and again after iteration 0's). Resumed three ways from copies of its work
 *              files:
 *              - journal intact: Ipopt retraces the run from the journal, so the result is the uninterrupted
 *                run's bit for bit (x, every history row's f and mu, the iteration count), and no
 *                evaluation is repeated: analyses + derivative evaluations run + journal answers = the
 *                uninterrupted run's count, plus at most one analysis (the state a derivative needs at the
 *                first point past the journal);
 *              - journal torn (its last 5 bytes cut, as a kill inside a write leaves it): the same bit for
 *                bit, with one journal answer fewer;
 *              - journal corrupt (header overwritten): the fallback restarts Ipopt at the checkpoint's
 *                iterate and still reaches x* (1e-6), and removes the journal it could not follow.
 *              Each resumed run starts after the killed iteration (no iteration repeated, numbers
 *              contiguous) and the history rows up to it equal the uninterrupted run's bit for bit (the
 *              checkpoint round-trips).
 *   sigint     the parent sends SIGINT to a child after its iteration 3: the child checkpoints, stops
 *              cleanly with status "interrupted" and exit code 130; the resume from it reaches x*.
 *   badcheckpoint a corrupted checkpoint is refused with a message naming the file and the field.
 */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "opt_checkpoint.h"
#include "opt_ipopt.h"
#include "test_util.h"

/* ---- HS71 ---- */
static int hs71_eval(void *u, const double *x, double *f, double *g)
{
    (void)u;
    *f = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
    g[0] = x[0] * x[1] * x[2] * x[3];
    g[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
    return 0;
}

static int hs71_deriv(void *u, const double *x, double *gr, double *j)
{
    (void)u;
    gr[0] = x[0] * x[3] + x[3] * (x[0] + x[1] + x[2]);
    gr[1] = x[0] * x[3];
    gr[2] = x[0] * x[3] + 1;
    gr[3] = x[0] * (x[0] + x[1] + x[2]);
    j[0] = x[1] * x[2] * x[3];
    j[1] = x[0] * x[2] * x[3];
    j[2] = x[0] * x[1] * x[3];
    j[3] = x[0] * x[1] * x[2];
    for (int i = 0; i < 4; ++i) j[4 + i] = 2 * x[i];
    return 0;
}

static void test_hs71(void)
{
    static const double lo[4] = {1, 1, 1, 1}, up[4] = {5, 5, 5, 5}, glo[2] = {25, 40}, gup[2] = {2e19, 40};
    static const int row[8] = {0, 0, 0, 0, 1, 1, 1, 1}, col[8] = {0, 1, 2, 3, 0, 1, 2, 3};
    opt_problem p = {.n = 4, .m = 2, .x_lo = lo, .x_up = up, .g_lo = glo, .g_up = gup, .nnz = 8, .jac_row = row,
                     .jac_col = col, .eval = hs71_eval, .eval_deriv = hs71_deriv};
    opt_settings s;
    opt_settings_default(&s);
    s.tol = 1e-9;
    double x[4] = {1, 5, 5, 1};
    opt_result r;
    CHECK(opt_solve(&p, &s, x, &r) == 0, "hs71 runs");
    CHECK(r.status == OPT_CONVERGED, "hs71 converged");
    static const double xs[4] = {1.0, 4.742999637, 3.821149984, 1.379408291};
    for (int i = 0; i < 4; ++i) CHECK_REL(x[i], xs[i], 1e-6, 1e-6, "hs71 x*");
    CHECK_REL(r.f, 17.014017145179, 1e-8, 1, "hs71 f*");
    /* Ipopt relaxes the bounds by bound_relax_factor 1e-8 (relative, floor 1): x0 may sit 1e-8 below 1 */
    CHECK(r.max_violation < 2e-8, "hs71 feasible at the end");
    CHECK(r.n_hist >= 2 && r.hist[r.n_hist - 1].iter == r.n_hist - 1, "hs71 history numbered 0..k");
    printf("hs71: %d iterations, %d analyses, %d derivative evaluations\n", r.n_hist - 1, r.n_eval, r.n_deriv);
    opt_result_free(&r);
}

/* ---- block-sparse quadratic ---- */
typedef struct quad {
    double w[8], a[8], c[8], b[2];
} quad;

static int quad_eval(void *u, const double *x, double *f, double *g)
{
    const quad *q = u;
    *f = 0;
    g[0] = g[1] = 0;
    for (int i = 0; i < 8; ++i) {
        *f += q->w[i] * (x[i] - q->a[i]) * (x[i] - q->a[i]);
        g[i / 4] += q->c[i] * x[i];
    }
    return 0;
}

static int quad_deriv(void *u, const double *x, double *gr, double *j)
{
    const quad *q = u;
    for (int i = 0; i < 8; ++i) {
        gr[i] = 2 * q->w[i] * (x[i] - q->a[i]);
        j[i] = q->c[i];
    }
    return 0;
}

static void test_quadratic(void)
{
    unsigned long long seed = 0x9e3779b97f4a7c15ULL;
    quad q;
    for (int i = 0; i < 8; ++i) {
        q.w[i] = 1.5 + test_rand(&seed);         /* 0.5 .. 2.5 */
        q.a[i] = 3 * test_rand(&seed);
        q.c[i] = 2 + test_rand(&seed);           /* 1 .. 3 */
    }
    q.b[0] = 1.7;
    q.b[1] = -2.3;
    double lo[8], up[8], x[8] = {0};
    for (int i = 0; i < 8; ++i) lo[i] = -100, up[i] = 100;
    int row[8], col[8];
    for (int i = 0; i < 8; ++i) row[i] = i / 4, col[i] = i;
    opt_problem p = {.n = 8, .m = 2, .x_lo = lo, .x_up = up, .g_lo = q.b, .g_up = q.b, .nnz = 8, .jac_row = row,
                     .jac_col = col, .eval = quad_eval, .eval_deriv = quad_deriv, .user = &q};
    opt_settings s;
    opt_settings_default(&s);
    s.tol = 1e-10;
    opt_result r;
    CHECK(opt_solve(&p, &s, x, &r) == 0 && r.status == OPT_CONVERGED, "quadratic converged");
    for (int b = 0; b < 2; ++b) {
        double ca = 0, cc = 0;
        for (int i = 4 * b; i < 4 * b + 4; ++i) {
            ca += q.c[i] * q.a[i];
            cc += q.c[i] * q.c[i] / (2 * q.w[i]);
        }
        const double lam = (ca - q.b[b]) / cc;
        CHECK_REL(r.lambda[b], lam, 1e-7, 1e-3, "quadratic multiplier (Ipopt: L = f + lambda g)");
        for (int i = 4 * b; i < 4 * b + 4; ++i)
            CHECK_REL(x[i], q.a[i] - lam * q.c[i] / (2 * q.w[i]), 1e-7, 1e-3, "quadratic x*");
    }
    opt_result_free(&r);
}

/* ---- evaluation error region ---- */
static int ee_eval(void *u, const double *x, double *f, double *g)
{
    (void)u, (void)g;
    if (x[0] > 3) return 1;
    *f = 10 * (x[0] - 2) * (x[0] - 2) + (x[1] - 1) * (x[1] - 1);
    return 0;
}

static int ee_deriv(void *u, const double *x, double *gr, double *j)
{
    (void)u, (void)j;
    if (x[0] > 3) return 1;
    gr[0] = 20 * (x[0] - 2);
    gr[1] = 2 * (x[1] - 1);
    return 0;
}

static void test_evalerror(void)
{
    static const double lo[2] = {-50, -50}, up[2] = {50, 50};
    opt_problem p = {.n = 2, .m = 0, .x_lo = lo, .x_up = up, .eval = ee_eval, .eval_deriv = ee_deriv};
    opt_settings s;
    opt_settings_default(&s);
    s.tol = 1e-10;
    double x[2] = {0, 0};
    opt_result r;
    CHECK(opt_solve(&p, &s, x, &r) == 0 && r.status == OPT_CONVERGED, "evalerror converged");
    CHECK(r.n_eval_errors >= 1, "evalerror: the error region was hit and survived");
    CHECK_ABS(x[0], 2, 1e-6, "evalerror x0*");
    CHECK_ABS(x[1], 1, 1e-6, "evalerror x1*");
    printf("evalerror: %d evaluation errors, %d iterations\n", r.n_eval_errors, r.n_hist - 1);
    opt_result_free(&r);
}

/* ---- Ipopt gives up; the best feasible iterate is the result ---- */
static int st_eval(void *u, const double *x, double *f, double *g)
{
    (void)u;
    *f = (x[0] - 10) * (x[0] - 10) + (x[1] - 1) * (x[1] - 1);
    g[0] = x[0] + x[1];
    return 0;
}

static int st_deriv(void *u, const double *x, double *gr, double *j)
{
    (void)u;
    gr[0] = 2 * (x[0] - 10);
    gr[1] = 2 * (x[1] - 1);
    j[0] = j[1] = 1;
    return 0;
}

static void test_stopped(const char *dir)
{
    /* Ipopt reads ipopt.opt from the working directory: its divergence test at |x| > 3 stops it (status 4,
     * Diverging_Iterates) on the way to x0 = 10, a deterministic "gave up" */
    /* (in a folder of its own: the other tests share the work dir and must not read this ipopt.opt) */
    char sub[4096], path[4200];
    snprintf(sub, sizeof sub, "%s/stopped", dir);
    CHECK(mkdir(sub, 0777) == 0 || errno == EEXIST, "make the test's folder");
    snprintf(path, sizeof path, "%s/ipopt.opt", sub);
    FILE *f = fopen(path, "w");
    CHECK(f && fputs("diverging_iterates_tol 3\n", f) >= 0 && fclose(f) == 0, "write ipopt.opt");
    CHECK(chdir(sub) == 0, "chdir to the test's folder");
    static const double lo[2] = {-50, -50}, up[2] = {50, 50}, glo[1] = {-1e20}, gup[1] = {100};
    static const int jr[2] = {0, 0}, jc[2] = {0, 1};
    opt_problem p = {.n = 2, .m = 1, .x_lo = lo, .x_up = up, .g_lo = glo, .g_up = gup, .nnz = 2, .jac_row = jr,
                     .jac_col = jc, .eval = st_eval, .eval_deriv = st_deriv};
    opt_settings s;
    opt_settings_default(&s);
    s.keep_best = 1e-6;
    double x[2] = {0, 0};
    opt_result r;
    const int rc = opt_solve(&p, &s, x, &r);
    const double fx = (x[0] - 10) * (x[0] - 10) + (x[1] - 1) * (x[1] - 1);
    printf("stopped: status %s (Ipopt %d: %s), result iteration %d of %d, x = (%.6f, %.6f), f %.6g\n",
           opt_status_name(r.status), r.ipopt_status, r.message, r.iter_x, r.n_hist - 1, x[0], x[1], fx);
    CHECK(rc == 0 && r.status == OPT_STOPPED, "Ipopt gave up with a feasible iterate kept: status stopped");
    CHECK(r.ipopt_status == 4, "Ipopt's own status: Diverging_Iterates (4)");
    CHECK(x[0] + x[1] <= 100 && fx < 101.0, "the result is feasible and better than the start (f = 101)");
    CHECK(r.iter_x >= 0 && r.iter_x < r.n_hist && fx <= r.hist[0].f, "the result is a recorded iterate, the best");
    for (int k = 0; k < r.n_hist; ++k) CHECK(r.hist[k].f >= r.hist[r.iter_x].f, "no recorded iterate is better");
    opt_result_free(&r);
    remove("ipopt.opt");
}

/* ---- chained Rosenbrock for checkpoint / resume ---- */
#define RB_N 10
static int rb_eval(void *u, const double *x, double *f, double *g)
{
    (void)u, (void)g;
    *f = 0;
    for (int i = 0; i + 1 < RB_N; ++i)
        *f += 100 * (x[i + 1] - x[i] * x[i]) * (x[i + 1] - x[i] * x[i]) + (1 - x[i]) * (1 - x[i]);
    return 0;
}

static int rb_deriv(void *u, const double *x, double *gr, double *j)
{
    (void)u, (void)j;
    memset(gr, 0, RB_N * sizeof *gr);
    for (int i = 0; i + 1 < RB_N; ++i) {
        const double t = x[i + 1] - x[i] * x[i];
        gr[i] += -400 * t * x[i] - 2 * (1 - x[i]);
        gr[i + 1] += 200 * t;
    }
    return 0;
}

static double rb_lo[RB_N], rb_up[RB_N];
static opt_problem rb_problem(void)
{
    for (int i = 0; i < RB_N; ++i) rb_lo[i] = -5, rb_up[i] = 5;
    return (opt_problem){.n = RB_N, .m = 0, .x_lo = rb_lo, .x_up = rb_up, .eval = rb_eval, .eval_deriv = rb_deriv};
}

static void rb_start(double *x)
{
    for (int i = 0; i < RB_N; ++i) x[i] = i % 2 ? 1.0 : -1.2;
}

static int kill_at = 6;
static int kill_at_k(void *u, const opt_iter *it)
{
    (void)u;
    if (it->iter == kill_at) raise(SIGKILL);
    return 0;
}

static void check_resumed(const opt_result *r, const double *x, int from, const char *what)
{
    char m[128];
    snprintf(m, sizeof m, "%s: converged", what);
    CHECK(r->status == OPT_CONVERGED, m);
    snprintf(m, sizeof m, "%s: started from the checkpointed iteration", what);
    CHECK(r->start_iter == from, m);
    int contiguous = 1;
    for (int k = 0; k < r->n_hist; ++k) contiguous &= r->hist[k].iter == k;
    snprintf(m, sizeof m, "%s: iterations 0..k each once", what);
    CHECK(contiguous, m);
    for (int i = 0; i < RB_N; ++i) CHECK_ABS(x[i], 1, 1e-6, "resumed x* = 1");
}

/* copies the file src to dst (binary); with cut > 0 the last cut bytes are left out; 0 or -1 */
static int copy_file(const char *src, const char *dst, long cut)
{
    FILE *i = fopen(src, "rb"), *o = i ? fopen(dst, "wb") : NULL;
    int bad = !i || !o || fseek(i, 0, SEEK_END) != 0;
    long size = bad ? 0 : ftell(i) - cut;
    bad = bad || size < 0 || fseek(i, 0, SEEK_SET) != 0;
    char buf[65536];
    while (!bad && size > 0) {
        const size_t want = size < (long)sizeof buf ? (size_t)size : sizeof buf;
        bad = fread(buf, 1, want, i) != want || fwrite(buf, 1, want, o) != want;
        size -= (long)want;
    }
    if (i) fclose(i);
    if (o && fclose(o)) bad = 1;
    return bad ? -1 : 0;
}

static int same_bits(const double *a, const double *b, int n)
{
    return memcmp(a, b, (size_t)n * sizeof *a) == 0;
}

/* resumes from copies of the killed run's checkpoint and journal (how: 0 intact, 1 torn, 2 corrupt header) */
static void resume_kill(const char *dir, int how, const opt_result *full, const double *x_full, long *replayed)
{
    static const char *names[3] = {"journal intact", "journal torn", "journal corrupt"};
    char ck0[1024], jn0[1024], ck[1024], jn[1024], m[160];
    snprintf(ck0, sizeof ck0, "%s/kill_checkpoint.json", dir);
    snprintf(jn0, sizeof jn0, "%s/kill_journal.bin", dir);
    snprintf(ck, sizeof ck, "%s/kill_checkpoint_%d.json", dir, how);
    snprintf(jn, sizeof jn, "%s/kill_journal_%d.bin", dir, how);
    CHECK(copy_file(ck0, ck, 0) == 0 && copy_file(jn0, jn, how == 1 ? 5 : 0) == 0, "copy the killed run's files");
    if (how == 2) {
        FILE *f = fopen(jn, "r+b");
        CHECK(f && fputc('X', f) != EOF && fclose(f) == 0, "overwrite the journal's header");
    }
    opt_problem p = rb_problem();
    opt_settings s;
    opt_settings_default(&s);
    s.tol = 1e-8;
    s.checkpoint = ck;
    s.journal = jn;
    s.resume = 1;
    double x[RB_N];
    rb_start(x);
    opt_result r;
    snprintf(m, sizeof m, "%s: resume runs", names[how]);
    CHECK(opt_solve(&p, &s, x, &r) == 0, m);
    check_resumed(&r, x, kill_at, names[how]);
    int same = full->n_hist > kill_at && r.n_hist > kill_at;
    for (int k = 0; same && k <= kill_at; ++k)
        same = same_bits(&full->hist[k].f, &r.hist[k].f, 1) && full->hist[k].mu == r.hist[k].mu;
    snprintf(m, sizeof m, "%s: history rows 0..%d equal the uninterrupted run's bit for bit", names[how], kill_at);
    CHECK(same, m);
    if (how < 2) {
        int all = r.n_hist == full->n_hist;
        for (int k = 0; all && k < r.n_hist; ++k)
            all = same_bits(&full->hist[k].f, &r.hist[k].f, 1) && same_bits(&full->hist[k].mu, &r.hist[k].mu, 1);
        snprintf(m, sizeof m, "%s: retraced exactly: x and every history row bit for bit, %d iterations", names[how],
                 full->n_hist - 1);
        CHECK(all && same_bits(x, x_full, RB_N), m);
        const long extra = (long)r.n_eval + r.n_deriv + r.n_replayed - (full->n_eval + full->n_deriv);
        snprintf(m, sizeof m, "%s: no evaluation repeated (%ld replayed, %d + %d run, %ld beyond the uninterrupted)",
                 names[how], r.n_replayed, r.n_eval, r.n_deriv, extra);
        CHECK(r.n_replayed > 0 && extra >= 0 && extra <= 1, m);
        printf("%s\n", m);
        replayed[how] = r.n_replayed;
    } else {
        for (int i = 0; i < RB_N; ++i) CHECK_ABS(x[i], x_full[i], 1e-6, "fallback: same optimum as uninterrupted");
        CHECK(r.n_replayed == 0 && access(jn, F_OK) != 0, "fallback: nothing replayed, the unusable journal removed");
        printf("%s: fallback resumed to iteration %d (uninterrupted %d)\n", names[how], r.n_hist - 1, full->n_hist - 1);
    }
    opt_result_free(&r);
}

static void test_kill_at(const char *dir, int k)
{
    kill_at = k;
    char ck[1024], jn[1024];
    snprintf(ck, sizeof ck, "%s/kill_checkpoint.json", dir);
    snprintf(jn, sizeof jn, "%s/kill_journal.bin", dir);
    unlink(ck);
    unlink(jn);
    opt_problem p = rb_problem();
    opt_settings s;
    opt_settings_default(&s);
    s.tol = 1e-8; /* L-BFGS on Rosenbrock stalls at ~1e-9 */
    double x_full[RB_N], x[RB_N];
    rb_start(x_full);
    opt_result full;
    CHECK(opt_solve(&p, &s, x_full, &full) == 0 && full.status == OPT_CONVERGED, "rosenbrock uninterrupted");
    printf("uninterrupted: %s (%d) %s, %d iterations, %d analyses, %d derivatives\n", opt_status_name(full.status),
           full.ipopt_status, full.message, full.n_hist - 1, full.n_eval, full.n_deriv);
    s.checkpoint = ck;
    s.journal = jn;
    s.on_iter = kill_at_k;
    fflush(stdout);
    pid_t pid = fork();
    if (pid == 0) {
        rb_start(x);
        opt_result r;
        opt_solve(&p, &s, x, &r);
        _exit(3); /* not reached: killed at iteration kill_at */
    }
    int wst = 0;
    waitpid(pid, &wst, 0);
    CHECK(WIFSIGNALED(wst) && WTERMSIG(wst) == SIGKILL, "child killed by SIGKILL");
    long replayed[2] = {0, 0};
    for (int how = 0; how < 3; ++how) resume_kill(dir, how, &full, x_full, replayed);
    CHECK(replayed[1] == replayed[0] - 1, "the torn record is the only one recomputed");
    opt_result_free(&full);
}

/* killed after iteration 6, and right after iteration 0 (its checkpoint holds one history row) */
static void test_kill(const char *dir)
{
    test_kill_at(dir, 6);
    test_kill_at(dir, 0);
}

static int sig_in = -1, sig_out = -1;
static int handshake_at_3(void *u, const opt_iter *it)
{
    (void)u;
    if (it->iter != 3) return 0;
    char b = 'k';
    if (write(sig_out, &b, 1) != 1) return 1;
    while (read(sig_in, &b, 1) < 0 && errno == EINTR) {
    }
    return 0;
}

static void test_sigint(const char *dir)
{
    char ck[1024];
    snprintf(ck, sizeof ck, "%s/sigint_checkpoint.json", dir);
    unlink(ck);
    int to_parent[2], to_child[2];
    CHECK(pipe(to_parent) == 0 && pipe(to_child) == 0, "pipes");
    opt_problem p = rb_problem();
    opt_settings s;
    opt_settings_default(&s);
    s.tol = 1e-8; /* L-BFGS on Rosenbrock stalls at ~1e-9 */
    s.checkpoint = ck;
    double x[RB_N];
    fflush(stdout);
    pid_t pid = fork();
    if (pid == 0) {
        sig_out = to_parent[1];
        sig_in = to_child[0];
        s.on_iter = handshake_at_3;
        rb_start(x);
        opt_result r;
        int rc = opt_solve(&p, &s, x, &r);
        const int interrupted = rc == 0 && r.status == OPT_INTERRUPTED && r.n_hist == 4;
        opt_result_free(&r);
        _exit(interrupted ? 130 : 1);
    }
    char b;
    CHECK(read(to_parent[0], &b, 1) == 1, "child reached iteration 3");
    kill(pid, SIGINT);
    CHECK(write(to_child[1], &b, 1) == 1, "release the child");
    int wst = 0;
    waitpid(pid, &wst, 0);
    CHECK(WIFEXITED(wst) && WEXITSTATUS(wst) == 130, "SIGINT: clean stop, exit code 130, 4 history rows");
    close(to_parent[0]), close(to_parent[1]), close(to_child[0]), close(to_child[1]);
    opt_checkpoint c;
    char err[512];
    CHECK(opt_checkpoint_read(ck, &c, err, sizeof err) == 0 && c.iter == 3, "checkpoint of iteration 3 written");
    opt_checkpoint_free(&c);
    s.resume = 1;
    rb_start(x);
    opt_result r;
    CHECK(opt_solve(&p, &s, x, &r) == 0, "resume after SIGINT runs");
    check_resumed(&r, x, 3, "after SIGINT");
    opt_result_free(&r);
}

static void test_badcheckpoint(const char *dir)
{
    char ck[1024], err[512];
    snprintf(ck, sizeof ck, "%s/bad_checkpoint.json", dir);
    FILE *f = fopen(ck, "w");
    CHECK(f != NULL, "write a bad checkpoint");
    if (!f) return;
    fputs("{\"n\": 10, \"iter\": 2, \"mu\": 0.1, \"n_extra\": 0, \"x\": [1, 2, 3], \"history\": []}", f);
    fclose(f);
    opt_checkpoint c;
    CHECK(opt_checkpoint_read(ck, &c, err, sizeof err) != 0, "short x refused");
    CHECK(strstr(err, ck) && strstr(err, "\"x\""), "message names the file and the field");
    printf("message: %s\n", err);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s <work dir> <hs71|quadratic|evalerror|stopped|kill|sigint|badcheckpoint>\n", argv[0]);
        return 2;
    }
    const char *what = argv[2];
    if (strcmp(what, "hs71") == 0) test_hs71();
    else if (strcmp(what, "quadratic") == 0) test_quadratic();
    else if (strcmp(what, "evalerror") == 0) test_evalerror();
    else if (strcmp(what, "stopped") == 0) test_stopped(argv[1]);
    else if (strcmp(what, "kill") == 0) test_kill(argv[1]);
    else if (strcmp(what, "sigint") == 0) test_sigint(argv[1]);
    else if (strcmp(what, "badcheckpoint") == 0) test_badcheckpoint(argv[1]);
    else {
        fprintf(stderr, "unknown test %s\n", what);
        return 2;
    }
    return test_summary();
}
