/* opt_ipopt.h: a nonlinear program solved by Ipopt (C interface, limited-memory Hessian), with a checkpoint
 * after every iteration, resume, Ctrl-C stop and evaluation errors turned into step shortening.
 *
 *   min f(x)  s.t.  g_lo <= g(x) <= g_up,  x_lo <= x <= x_up
 *
 * The problem supplies values (f, g) and derivatives (grad f, the nonzeros of the declared sparse Jacobian
 * of g) through two callbacks; the driver caches both by x, so an analysis runs once per point however
 * Ipopt orders its calls. A callback returning non-zero is an evaluation error: Ipopt cuts the step (line
 * search) or stops if it happens at an accepted point; it is never a crash or a silent value.
 *
 * Checkpoint (JSON, written through a temporary file + rename after every iteration, so a kill -9 leaves
 * the previous or the new one): the iterate x, the barrier parameter mu, the iteration number and the whole
 * history so far. Journal (opt_journal.h): every evaluation, appended as it is made. A resume with both
 * restarts Ipopt from the start point and answers its requests from the journal: Ipopt retraces the
 * interrupted run exactly (iterates, multipliers, limited-memory Hessian) without running an analysis,
 * then goes on; the history's finished rows are the checkpoint's. Without a readable journal (none asked
 * for, or lost), a resume falls back to restarting Ipopt at the checkpointed x: the Debian Ipopt (3.11) C
 * interface does not hand out the multipliers during the run (GetIpoptCurrentIterate appears in 3.14), so
 * mu_init = the checkpointed mu, the bound multipliers on the central path (z = mu / slack,
 * bound_mult_init_method mu-based), the constraint multipliers Ipopt's least-squares estimate at that
 * point, the limited-memory Hessian empty; the history continues from the checkpointed iteration.
 *
 * Signals: while opt_solve runs, SIGINT and SIGTERM set a flag; the next iteration writes its checkpoint
 * and stops Ipopt cleanly (OPT_INTERRUPTED); the previous handlers are restored on return.
 */
#ifndef OPT_IPOPT_H
#define OPT_IPOPT_H

#include <stddef.h>
#include <stdio.h>

#define OPT_MAX_EXTRA 4

typedef struct opt_problem {
    int n, m;                 /* variables, constraints */
    const double *x_lo, *x_up; /* n bounds (-/+1e19 or beyond = none) */
    const double *g_lo, *g_up; /* m bounds (equal = equality) */
    int nnz;                  /* nonzeros of dg/dx declared */
    const int *jac_row, *jac_col; /* nnz 0-based (row = constraint, col = variable) */
    double f_scale;           /* objective scaling (Ipopt minimises f_scale f); 0 means 1 */
    const double *x_scale;    /* n or NULL (Ipopt works with x_scale x) */
    const double *g_scale;    /* m or NULL */
    /* f and g (m values) at x; 0, or non-zero = evaluation error (message through opt_problem_error). */
    int (*eval)(void *user, const double *x, double *f, double *g);
    /* grad f (n) and the nnz Jacobian values in the declared order at x; 0 or non-zero as eval. */
    int (*eval_deriv)(void *user, const double *x, double *grad, double *jac);
    /* Optional: extra numbers per iteration for the history (e.g. OWE), at the accepted x. */
    int n_extra;
    const char *extra_names[OPT_MAX_EXTRA];
    int (*extra)(void *user, const double *x, double *v);
    void *user;
} opt_problem;

typedef struct opt_iter {
    int iter;                 /* continues across resumes */
    int alg_mod;              /* 0 regular, 1 restoration phase */
    double f;                 /* objective (unscaled) */
    double inf_pr;            /* Ipopt's primal infeasibility: of g(x) - s = 0 with slacks s (scaled problem) */
    double viol;              /* max violation of the constraints g_lo <= g(x) <= g_up at the iterate (unscaled) */
    double inf_du;            /* dual infeasibility (scaled problem) */
    double mu;                /* barrier parameter */
    double time;              /* s since the first run started (runs before a resume included) */
    double extra[OPT_MAX_EXTRA];
} opt_iter;

typedef struct opt_settings {
    int max_iter;             /* total iterations, across resumes */
    double tol;               /* Ipopt tol (scaled problem) */
    double acceptable_tol;    /* Ipopt acceptable_tol; 0 = Ipopt's default */
    double theta_max_fact;    /* Ipopt theta_max_fact (the filter's ceiling on the constraint violation,
                                 relative to max(1, the start's)); 0 = Ipopt's default 1e4 */
    int lbfgs_history;        /* Ipopt limited_memory_max_history; 0 = Ipopt's default 6 */
    int strict_bounds;        /* 1: bound_relax_factor 0 (never evaluate outside x_lo..x_up: an FMU refuses
                                 it); 0: Ipopt's default relaxation 1e-8 max(1, |bound|) */
    const char *log_file;     /* Ipopt's own log (output_file), or NULL */
    const char *checkpoint;   /* checkpoint path, or NULL for none */
    const char *journal;      /* evaluation journal path (an exact resume), or NULL for none */
    int resume;               /* 1: start from the checkpoint (it must exist and match n) and the journal */
    FILE *progress;           /* one line per iteration, or NULL */
    /* > 0: return the feasible iterate (max violation <= keep_best) with the lowest objective instead of
     * Ipopt's last one (kept across resumes in the checkpoint); the last one when none is feasible. For
     * problems whose iterates wander (the profile: opt_study.h), so that an iteration limit never returns
     * a point worse than the feasible start. 0: Ipopt's last iterate. */
    double keep_best;
    /* Called after each iteration's checkpoint; returning non-zero stops like a signal (tests). */
    int (*on_iter)(void *user, const opt_iter *it);
    void *on_iter_user;
} opt_settings;

typedef enum {
    OPT_CONVERGED = 0,        /* Ipopt's tolerance reached */
    OPT_ACCEPTABLE,           /* Ipopt's acceptable level reached */
    OPT_MAX_ITER,             /* the iteration limit stopped it */
    OPT_INTERRUPTED,          /* SIGINT/SIGTERM or on_iter: checkpoint written, stopped */
    OPT_STOPPED,              /* Ipopt stopped otherwise (ipopt_status, message) with keep_best and a best
                               * feasible iterate: the result is that iterate */
    OPT_FAILED                /* anything else (message in opt_result.message) */
} opt_status;

typedef struct opt_result {
    opt_status status;
    int ipopt_status;         /* Ipopt's ApplicationReturnStatus */
    double f;                 /* objective at x */
    double *lambda;           /* m constraint multipliers at the end (malloc'd; opt_result_free) */
    opt_iter *hist;           /* iterations 0..n_hist-1 (malloc'd) */
    int n_hist;
    int n_eval_errors;        /* evaluations that failed (step cuts) */
    int n_eval, n_deriv;      /* analyses and derivative evaluations run */
    long n_replayed;          /* evaluations answered by the journal on resume */
    int start_iter;           /* iteration the run started from (0, or the checkpoint's) */
    int ipopt_iter0;          /* the iteration Ipopt's iteration 0 was: 0, or start_iter for a resume
                                 without the journal */
    int iter_x;               /* the iteration whose iterate x is (the last, or the best with keep_best) */
    double max_violation;     /* max over constraints and bounds at x (unscaled) */
    char message[512];
} opt_result;

void opt_settings_default(opt_settings *s);

/* Solves p from x (n values, overwritten with the last iterate; on resume the checkpoint's x replaces
 * it). Returns 0 when Ipopt ran (status says how it ended), -1 on a setup error (message in r). The
 * caller frees r with opt_result_free. */
int opt_solve(const opt_problem *p, const opt_settings *s, double *x, opt_result *r);
void opt_result_free(opt_result *r);

const char *opt_status_name(opt_status s);

#endif
