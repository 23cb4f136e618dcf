/* opt_ipopt.c: the Ipopt C-interface driver: cached evaluations, scaling, checkpoint, resume, signals.
 *
 * Ipopt options and why:
 *   hessian_approximation limited-memory: the problems give exact first derivatives only (a Hessian of a
 *     coupled aeroelastic analysis is out of reach); L-BFGS with Ipopt's default memory (6 pairs).
 *   nlp_scaling_method user-scaling: the caller scales (x to O(1), functions to O(1)); Ipopt's own
 *     gradient-based scaling would rescale the criteria again at every restart and break a resume.
 *   tol / acceptable_tol from the settings (scaled problem), max_iter = what remains of the total budget.
 *   dual_inf_tol, compl_inf_tol, acceptable_compl_inf_tol: Ipopt's defaults (1, 1e-4, 1e-2) mapped from the
 *     scaled problem to the caller's units (they are checked unscaled): without it a drag2 run whose scaled
 *     error was 5.6e-7 at iteration 185 went on to the 200-iteration limit (unscaled dual infeasibility
 *     47 against 1: N s per m of skin).
 *   mu_strategy adaptive: fewer iterations than the monotone default on the test problems and on the
 *     sizing problem, where many bounds become active (measured: bench_optimise).
 *   bound_relax_factor 0 with settings.strict_bounds (the study's problems): Ipopt's default 1e-8 relaxes a
 *     bound by 1e-8 max(1, |bound|) in the caller's units, 0.05 % of a 2e-5 m^2 minimum stringer area; an
 *     FMU refuses a value outside its declared range and, after that error, every later call (FMI 2.0's
 *     error state): a320 LC02 stopped with status -13 at iteration 87 that way (x[263] = 1.99934e-5 < 2e-5).
 *     With 0 the iterates stay strictly inside. Not for every problem: on the bounded Rosenbrock test
 *     (optimise.driver.kill) it took Ipopt from 136 iterations to beyond 200.
 * Resume: with the evaluation journal (opt_journal.h) Ipopt restarts from the run's start point with the
 * same options and the journal answers its requests, so it retraces the interrupted run exactly
 * (multipliers and L-BFGS memory included) without an analysis. Without a readable journal, the fallback:
 * Ipopt restarts at the checkpoint's x with warm_start_init_point no (the 3.11 C interface gives no
 * multipliers during the run), mu_init = the checkpoint's mu, bound_mult_init_method mu-based (z = mu /
 * slack: the central-path value), bound_push = bound_frac = 1e-10 (the checkpointed x is already
 * interior: keep it where it was).
 */
#include "opt_ipopt.h"

#include <IpStdCInterface.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "opt_checkpoint.h"
#include "opt_journal.h"

static volatile sig_atomic_t opt_signalled = 0;

static void opt_on_signal(int sig)
{
    opt_signalled = sig;
}

typedef struct opt_run {
    const opt_problem *p;
    const opt_settings *s;
    /* the value cache: f, g at xv; grad, jac at xd */
    double *xv, *xd, f, *g, *grad, *jac;
    int have_v, have_d, err_v, err_d;
    double *x_last;           /* the last x whose derivatives Ipopt asked for: the current iterate */
    double *best_x, best_f;   /* keep_best: the best feasible iterate so far */
    int best_iter;            /* its iteration, -1 none */
    opt_iter *hist;
    int n_hist, cap_hist;
    int iter0;                /* iteration number of this run's Ipopt iteration 0 */
    int ck_iter;              /* iterations up to this one are already in the history (-1: none) */
    int user_at_xv;           /* the problem's own analysis last ran at xv (not answered by the journal) */
    opt_journal *jn;          /* evaluation journal, or NULL */
    double t0, t_before;      /* clock at start, time of earlier runs */
    opt_result *r;
    char err[512];
} opt_run;

static double opt_clock(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

void opt_settings_default(opt_settings *s)
{
    memset(s, 0, sizeof *s);
    s->max_iter = 200;
    s->tol = 1e-6;
}

const char *opt_status_name(opt_status s)
{
    switch (s) {
    case OPT_CONVERGED: return "converged";
    case OPT_ACCEPTABLE: return "acceptable";
    case OPT_MAX_ITER: return "iteration limit";
    case OPT_INTERRUPTED: return "interrupted";
    case OPT_STOPPED: return "stopped by Ipopt at the best feasible iterate";
    default: return "failed";
    }
}

/* Appends an evaluation to the journal; a journal that cannot be written is dropped with a warning (the
 * checkpoint still allows the approximate resume), the optimisation goes on. */
static void opt_journal_record(opt_run *w, opt_journal_kind kind, const double *x, int status, const double *a,
                               const double *b)
{
    char err[600];
    if (!w->jn || opt_journal_append(w->jn, kind, x, status, a, b, err, sizeof err) == 0) return;
    if (w->s->progress) fprintf(w->s->progress, "warning: %s; the journal is dropped (a resume will be approximate)\n", err);
    opt_journal_close(w->jn);
    w->jn = NULL;
}

/* the problem's own analysis at xv into f, g */
static int opt_user_values(opt_run *w)
{
    w->r->n_eval++;
    w->user_at_xv = 1;
    int e = w->p->eval(w->p->user, w->xv, &w->f, w->g) != 0;
    if (!e && !isfinite(w->f)) e = 1;
    for (int i = 0; !e && i < w->p->m; ++i)
        if (!isfinite(w->g[i])) e = 1;
    return e;
}

static int opt_values(opt_run *w, const double *x)
{
    const int n = w->p->n;
    if (w->have_v && memcmp(x, w->xv, (size_t)n * sizeof *x) == 0) return w->err_v;
    memcpy(w->xv, x, (size_t)n * sizeof *x);
    w->have_v = 1;
    int st = 0;
    if (opt_journal_replay(w->jn, OPT_JOURNAL_VALUES, x, &st, &w->f, w->g)) {
        w->r->n_replayed++;
        w->user_at_xv = 0;
        w->err_v = st != 0;
    } else {
        w->err_v = opt_user_values(w);
        opt_journal_record(w, OPT_JOURNAL_VALUES, x, w->err_v, &w->f, w->g);
    }
    if (w->err_v) w->r->n_eval_errors++;
    return w->err_v;
}

/* the problem's analysis state at xv, for callbacks that rely on it (adjoints, history extras) */
static int opt_user_state(opt_run *w)
{
    return w->user_at_xv ? w->err_v : opt_user_values(w);
}

static int opt_derivs(opt_run *w, const double *x)
{
    const int n = w->p->n;
    memcpy(w->x_last, x, (size_t)n * sizeof *x);
    if (w->have_d && memcmp(x, w->xd, (size_t)n * sizeof *x) == 0) return w->err_d;
    memcpy(w->xd, x, (size_t)n * sizeof *x);
    w->have_d = 1;
    int st = 0;
    /* the values first, as in the recorded run: the journal's records follow the requests' order */
    if (!opt_values(w, x) && opt_journal_replay(w->jn, OPT_JOURNAL_DERIVS, x, &st, w->grad, w->jac)) {
        w->r->n_replayed++;
        w->err_d = st != 0;
        if (w->err_d) w->r->n_eval_errors++;
        return w->err_d;
    }
    w->r->n_deriv++;
    /* derivative callbacks may rely on the analysis at x having run (adjoints need its state) */
    w->err_d = opt_values(w, x) || opt_user_state(w) || w->p->eval_deriv(w->p->user, x, w->grad, w->jac) != 0;
    for (int i = 0; !w->err_d && i < n; ++i)
        if (!isfinite(w->grad[i])) w->err_d = 1;
    for (int i = 0; !w->err_d && i < w->p->nnz; ++i)
        if (!isfinite(w->jac[i])) w->err_d = 1;
    if (!w->err_v) opt_journal_record(w, OPT_JOURNAL_DERIVS, x, w->err_d, w->grad, w->jac);
    if (w->err_d) w->r->n_eval_errors++;
    return w->err_d;
}

static Bool opt_cb_f(Index n, Number *x, Bool new_x, Number *f, UserDataPtr u)
{
    opt_run *w = u;
    (void)n, (void)new_x;
    if (opt_values(w, x)) return FALSE;
    *f = w->f;
    return TRUE;
}

static Bool opt_cb_g(Index n, Number *x, Bool new_x, Index m, Number *g, UserDataPtr u)
{
    opt_run *w = u;
    (void)n, (void)new_x;
    if (opt_values(w, x)) return FALSE;
    if (m > 0) memcpy(g, w->g, (size_t)m * sizeof *g); /* g may be NULL when m = 0 */
    return TRUE;
}

static Bool opt_cb_grad(Index n, Number *x, Bool new_x, Number *grad, UserDataPtr u)
{
    opt_run *w = u;
    (void)new_x;
    if (opt_derivs(w, x)) return FALSE;
    memcpy(grad, w->grad, (size_t)n * sizeof *grad);
    return TRUE;
}

static Bool opt_cb_jac(Index n, Number *x, Bool new_x, Index m, Index nele, Index *row, Index *col, Number *v,
                       UserDataPtr u)
{
    opt_run *w = u;
    (void)n, (void)new_x, (void)m;
    if (!v) {
        if (nele > 0) {
            memcpy(row, w->p->jac_row, (size_t)nele * sizeof *row);
            memcpy(col, w->p->jac_col, (size_t)nele * sizeof *col);
        }
        return TRUE;
    }
    if (opt_derivs(w, x)) return FALSE;
    if (nele > 0) memcpy(v, w->jac, (size_t)nele * sizeof *v);
    return TRUE;
}

/* Never called with the limited-memory Hessian; the C interface wants a function. */
static Bool opt_cb_h(Index n, Number *x, Bool new_x, Number obj_factor, Index m, Number *lambda, Bool new_lambda,
                     Index nele, Index *row, Index *col, Number *v, UserDataPtr u)
{
    (void)n, (void)x, (void)new_x, (void)obj_factor, (void)m, (void)lambda, (void)new_lambda, (void)nele;
    (void)row, (void)col, (void)v, (void)u;
    return FALSE;
}

static int opt_push_hist(opt_run *w, const opt_iter *it)
{
    if (w->n_hist == w->cap_hist) {
        int cap = w->cap_hist ? 2 * w->cap_hist : 64;
        opt_iter *h = realloc(w->hist, (size_t)cap * sizeof *h);
        if (!h) return -1;
        w->hist = h;
        w->cap_hist = cap;
    }
    w->hist[w->n_hist++] = *it;
    return 0;
}

static double opt_violation(const opt_problem *p, const double *x, const double *g)
{
    double v = 0;
    for (int i = 0; i < p->n; ++i) v = fmax(v, fmax(p->x_lo[i] - x[i], x[i] - p->x_up[i]));
    for (int j = 0; g && j < p->m; ++j) v = fmax(v, fmax(p->g_lo[j] - g[j], g[j] - p->g_up[j]));
    return v;
}

static Bool opt_cb_iter(Index alg_mod, Index iter_count, Number obj, Number inf_pr, Number inf_du, Number mu,
                        Number d_norm, Number reg, Number alpha_du, Number alpha_pr, Index ls_trials, UserDataPtr u)
{
    opt_run *w = u;
    (void)d_norm, (void)reg, (void)alpha_du;
    /* iterations already in the checkpoint's history: retraced from the journal (or, in the fallback,
     * Ipopt's iteration 0 at the checkpointed iterate) */
    if (w->iter0 + iter_count <= w->ck_iter) return opt_signalled ? FALSE : TRUE;
    if (w->ck_iter >= 0 && w->iter0 + iter_count == w->ck_iter + 1 && w->s->progress)
        fprintf(w->s->progress, "resumed after iteration %d: %ld evaluations answered by the journal\n", w->ck_iter,
                opt_journal_replayed(w->jn));
    opt_iter it = {.iter = w->iter0 + iter_count, .alg_mod = alg_mod, .f = obj, .inf_pr = inf_pr, .inf_du = inf_du,
                   .mu = mu, .time = w->t_before + opt_clock() - w->t0};
    const opt_problem *p = w->p;
    /* the iterate's own values are cached: its derivatives (evaluated with them) were the last asked for */
    it.viol = opt_values(w, w->x_last) ? NAN : opt_violation(p, w->x_last, w->g);
    if (p->n_extra > 0 && p->extra && (opt_user_state(w) || p->extra(p->user, w->x_last, it.extra)))
        for (int e = 0; e < p->n_extra; ++e) it.extra[e] = NAN;
    if (opt_push_hist(w, &it)) {
        snprintf(w->err, sizeof w->err, "out of memory for the history");
        return FALSE;
    }
    if (w->s->keep_best > 0 && it.viol <= w->s->keep_best && (w->best_iter < 0 || it.f < w->best_f)) {
        memcpy(w->best_x, w->x_last, (size_t)p->n * sizeof *w->best_x);
        w->best_f = it.f;
        w->best_iter = it.iter;
    }
    if (w->s->checkpoint) {
        opt_checkpoint c = {.n = p->n, .x = w->x_last, .mu = mu, .iter = it.iter, .n_extra = p->n_extra,
                            .hist = w->hist, .n_hist = w->n_hist, .best_iter = w->best_iter,
                            .best_x = w->best_iter >= 0 ? w->best_x : NULL};
        if (opt_checkpoint_write(w->s->checkpoint, &c, w->err, sizeof w->err)) return FALSE;
    }
    if (w->s->progress) {
        fprintf(w->s->progress, "iter %4d%s f %.10g  max viol %.3e  inf_pr %.3e  inf_du %.3e  mu %.2e  step %.3g (%d cuts)",
                it.iter, alg_mod ? "r" : " ", obj, it.viol, inf_pr, inf_du, mu, alpha_pr, ls_trials > 0 ? ls_trials - 1 : 0);
        for (int e = 0; e < p->n_extra; ++e) fprintf(w->s->progress, "  %s %.8g", p->extra_names[e], it.extra[e]);
        fprintf(w->s->progress, "  %.1f s\n", it.time);
        fflush(w->s->progress);
    }
    if (w->s->on_iter && w->s->on_iter(w->s->on_iter_user, &it)) opt_signalled = -1;
    return opt_signalled ? FALSE : TRUE;
}

int opt_solve(const opt_problem *p, const opt_settings *s, double *x, opt_result *r)
{
    memset(r, 0, sizeof *r);
    opt_run w = {.p = p, .s = s, .r = r, .t0 = opt_clock(), .ck_iter = -1, .best_iter = -1};
    const size_t n = (size_t)p->n, m = (size_t)p->m;
    int rc = -1;
    IpoptProblem ip = NULL;
    opt_checkpoint ck = {0};
    struct sigaction sa, old_int, old_term;
    int handlers = 0;
    w.xv = malloc(n * sizeof *w.xv);
    w.xd = malloc(n * sizeof *w.xd);
    w.x_last = malloc(n * sizeof *w.x_last);
    w.best_x = malloc(n * sizeof *w.best_x);
    w.grad = malloc(n * sizeof *w.grad);
    w.g = malloc((m ? m : 1) * sizeof *w.g);
    w.jac = malloc((p->nnz ? (size_t)p->nnz : 1) * sizeof *w.jac);
    r->lambda = calloc(m ? m : 1, sizeof *r->lambda);
    double *zl = calloc(n, sizeof *zl), *zu = calloc(n, sizeof *zu);
    if (!w.xv || !w.xd || !w.x_last || !w.best_x || !w.grad || !w.g || !w.jac || !r->lambda || !zl || !zu) {
        snprintf(r->message, sizeof r->message, "out of memory");
        goto out;
    }
    memcpy(w.x_last, x, n * sizeof *x);
    if (s->resume) {
        if (!s->checkpoint) {
            snprintf(r->message, sizeof r->message, "resume asked for without a checkpoint file");
            goto out;
        }
        if (opt_checkpoint_read(s->checkpoint, &ck, r->message, sizeof r->message)) goto out;
        if (ck.n != p->n || ck.n_extra != p->n_extra) {
            snprintf(r->message, sizeof r->message,
                     "checkpoint %s: field \"n\" = %d (n_extra %d) does not match the problem's %d variables (%d extras)",
                     s->checkpoint, ck.n, ck.n_extra, p->n, p->n_extra);
            goto out;
        }
        for (int k = 0; k < ck.n_hist; ++k)
            if (opt_push_hist(&w, &ck.hist[k])) goto out;
        w.ck_iter = ck.iter;
        if (ck.best_iter >= 0) { /* keep_best: the best feasible iterate before the interruption */
            memcpy(w.best_x, ck.best_x, n * sizeof *x);
            w.best_iter = ck.best_iter;
            w.best_f = ck.hist[ck.best_iter].f;
        }
        w.t_before = ck.n_hist ? ck.hist[ck.n_hist - 1].time : 0;
        char jerr[600] = "no journal";
        if (s->journal) w.jn = opt_journal_open(s->journal, p->n, p->m, p->nnz, x, jerr, sizeof jerr);
        if (!w.jn) {
            /* the fallback: Ipopt restarts at the checkpointed iterate */
            memcpy(x, ck.x, n * sizeof *x);
            w.iter0 = ck.iter;
            /* a journal this run cannot follow would mislead a later resume */
            if (s->journal) unlink(s->journal);
            if (s->progress)
                fprintf(s->progress, "resume without the journal (%s): Ipopt restarts at iteration %d's iterate, "
                        "its multipliers re-estimated\n", jerr, ck.iter);
        }
        memcpy(w.x_last, x, n * sizeof *x);
    } else if (s->journal) {
        w.jn = opt_journal_create(s->journal, p->n, p->m, p->nnz, x, r->message, sizeof r->message);
        if (!w.jn) goto out;
    }
    r->start_iter = s->resume ? ck.iter : 0;
    r->ipopt_iter0 = w.iter0;
    const int remaining = s->max_iter - w.iter0;
    ip = CreateIpoptProblem(p->n, (Number *)p->x_lo, (Number *)p->x_up, p->m, (Number *)p->g_lo, (Number *)p->g_up,
                            p->nnz, 0, 0, opt_cb_f, opt_cb_g, opt_cb_grad, opt_cb_jac, opt_cb_h);
    if (!ip) {
        snprintf(r->message, sizeof r->message, "Ipopt refused the problem (n %d, m %d, nnz %d)", p->n, p->m, p->nnz);
        goto out;
    }
    AddIpoptStrOption(ip, "hessian_approximation", "limited-memory");
    AddIpoptStrOption(ip, "nlp_scaling_method", "user-scaling");
    AddIpoptStrOption(ip, "mu_strategy", "adaptive");
    if (s->strict_bounds) AddIpoptNumOption(ip, "bound_relax_factor", 0.0);
    if (s->theta_max_fact > 0) AddIpoptNumOption(ip, "theta_max_fact", s->theta_max_fact);
    if (s->lbfgs_history > 0) AddIpoptIntOption(ip, "limited_memory_max_history", s->lbfgs_history);
    AddIpoptNumOption(ip, "tol", s->tol);
    if (s->acceptable_tol > 0) AddIpoptNumOption(ip, "acceptable_tol", s->acceptable_tol);
    AddIpoptIntOption(ip, "max_iter", remaining > 0 ? remaining : 0);
    AddIpoptIntOption(ip, "print_level", 0);
    AddIpoptStrOption(ip, "sb", "yes"); /* no banner on stdout: commands print their own results there */
    if (s->log_file && !OpenIpoptOutputFile(ip, (char *)s->log_file, 5)) {
        snprintf(r->message, sizeof r->message, "cannot open Ipopt's log %s", s->log_file);
        goto out;
    }
    if (s->resume && !w.jn) {
        AddIpoptNumOption(ip, "mu_init", ck.mu);
        AddIpoptStrOption(ip, "bound_mult_init_method", "mu-based");
        AddIpoptNumOption(ip, "bound_push", 1e-10);
        AddIpoptNumOption(ip, "bound_frac", 1e-10);
    }
    {
        double *xs = NULL, *gs = NULL;
        if (p->x_scale) xs = (double *)p->x_scale;
        if (p->g_scale) gs = (double *)p->g_scale;
        const double f_scale = p->f_scale != 0 ? p->f_scale : 1.0, fs = fabs(f_scale);
        SetIpoptProblemScaling(ip, f_scale, xs, gs);
        /* Ipopt's absolute criteria (dual_inf_tol 1, compl_inf_tol 1e-4, acceptable_compl_inf_tol 1e-2 by
         * default) are on the unscaled problem, whose units make them arbitrary: d(6.7e8 N s)/d(skin m) must
         * fall below 1. Expressed in the scaled problem instead: an unscaled dual infeasibility component
         * is the scaled one times x_scale_k / f_scale, a complementarity the scaled one / f_scale. */
        double xs_max = xs ? 0.0 : 1.0; /* the scales are positive */
        for (int k = 0; xs && k < p->n; ++k) xs_max = xs[k] > xs_max ? xs[k] : xs_max;
        AddIpoptNumOption(ip, "dual_inf_tol", xs_max / fs);
        AddIpoptNumOption(ip, "compl_inf_tol", 1e-4 / fs);
        AddIpoptNumOption(ip, "acceptable_compl_inf_tol", 1e-2 / fs);
    }
    SetIntermediateCallback(ip, opt_cb_iter);
    opt_signalled = 0;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = opt_on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
    handlers = 1;
    double f_end = NAN;
    const int st = IpoptSolve(ip, x, NULL, &f_end, r->lambda, zl, zu, &w);
    r->ipopt_status = st;
    r->f = f_end;
    if (opt_signalled)
        r->status = OPT_INTERRUPTED;
    else if (st == Solve_Succeeded)
        r->status = OPT_CONVERGED;
    else if (st == Solved_To_Acceptable_Level)
        r->status = OPT_ACCEPTABLE;
    else if (st == Maximum_Iterations_Exceeded)
        r->status = OPT_MAX_ITER;
    else {
        r->status = OPT_FAILED;
        snprintf(r->message, sizeof r->message, "Ipopt stopped with status %d%s%.400s", st, w.err[0] ? ": " : "", w.err);
    }
    if (r->status == OPT_INTERRUPTED && w.err[0]) {
        r->status = OPT_FAILED;
        memcpy(r->message, w.err, sizeof r->message);
    }
    /* Ipopt gave up (local infeasibility, restoration failure, a step too small: the profile problems'
     * piecewise-smooth mission rows lead there) but a feasible iterate was kept: that is a result, not a
     * failure; the message keeps Ipopt's status for the summary */
    if (r->status == OPT_FAILED && !w.err[0] && s->keep_best > 0 && w.best_iter >= 0) r->status = OPT_STOPPED;
    r->iter_x = w.n_hist ? w.hist[w.n_hist - 1].iter : 0;
    if (s->keep_best > 0 && w.best_iter >= 0 && r->status != OPT_INTERRUPTED && r->status != OPT_FAILED) {
        memcpy(x, w.best_x, n * sizeof *x); /* the best feasible iterate instead of the last */
        r->iter_x = w.best_iter;
    }
    /* Ipopt hands back its last iterate; report the violation there from a fresh (cached) evaluation */
    r->max_violation = opt_values(&w, x) ? INFINITY : opt_violation(p, x, w.g);
    if (!opt_values(&w, x)) r->f = w.f;
    rc = 0;
out:
    if (handlers) {
        sigaction(SIGINT, &old_int, NULL);
        sigaction(SIGTERM, &old_term, NULL);
    }
    if (ip) FreeIpoptProblem(ip);
    opt_journal_close(w.jn);
    opt_checkpoint_free(&ck);
    r->hist = w.hist;
    r->n_hist = w.n_hist;
    free(w.xv);
    free(w.xd);
    free(w.x_last);
    free(w.best_x);
    free(w.grad);
    free(w.g);
    free(w.jac);
    free(zl);
    free(zu);
    return rc;
}

void opt_result_free(opt_result *r)
{
    free(r->lambda);
    free(r->hist);
    r->lambda = NULL;
    r->hist = NULL;
    r->n_hist = 0;
}
