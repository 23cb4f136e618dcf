/* mst_study_run.h: the study's jobs run as processes of the same binary: N at a time locally (fork/exec),
 * and under `mpirun -np R` shared among the ranks.
 *
 * A task is a command line of `aerocosim` (optimise, payload-range, mission, the internal study-design)
 * writing one result folder complete or not at all (mst_result_dir): a task whose folder holds its key
 * file is finished and is not run again (resume). A task may depend on one earlier task of the plan (dep:
 * its index, or -1; e.g. "design fuel" on "optimise fuel", whose design.json it reads). A dependency is
 * met when it ended in this run with status 0, or, not run here, when its key file exists (finished
 * before, or by another rank). A task whose dependency failed (or was itself not run) is not started:
 * "study: design fuel: not run: optimise fuel failed", the run's result is MST_STUDY_FAILED, the other
 * tasks still run.
 *
 * Locally (size 1) there are no phases: a task starts as soon as a process slot is free and its
 * dependency is met. Order among the ready tasks: the larger expected cost first (cost, set by the
 * planner: 3 a mission-objective optimisation, 2 a sampled-objective or profile one and the accuracy
 * ladder, 1 a structural optimisation, 0 a short analysis), then the plan's order; deterministic.
 * So the optimisations start first and an analysis fills a slot only when no ready optimisation waits.
 *
 * Under MPI (size > 1) the ranks run level by level: a task's level is 0 without a dependency, its
 * dependency's level + 1 otherwise; level k + 1 starts when every rank has finished level k (the barrier
 * callback), and within a level the k-th task in the order above runs on rank k mod R (every rank
 * computes the same share). Chosen over polling another rank's key file because it needs no rule for a
 * dependency that is still running, has failed or was interrupted on another rank: after the barrier a
 * dependency of a lower level has ended everywhere, so its key file alone says whether it succeeded. The
 * price is the old idle time at the level ends under MPI only.
 *
 * Each task's stdout and stderr go to its log file. Progress (stderr, at every start and end, and every
 * 10 s): for an optimisation its iteration (read from the checkpoint the optimiser writes after every
 * iteration), elapsed time and an estimate of its rest (time per iteration times the iterations left);
 * then the number of this rank's tasks not yet started (whatever their dependencies) and a rough estimate
 * of the rest: the running tasks' rest plus the waiting tasks at the mean time of the finished ones of
 * their kind (optimisation or analysis; an optimisation not yet timed at the running ones' projected
 * totals, none printed without any; analyses before the first has ended are not counted but named: "and
 * 4 analyses not yet timed"), over the N processes, at least the longest running rest.
 * SIGINT/SIGTERM: forwarded to the running tasks (the optimiser writes its checkpoint and stops), nothing
 * more is started, the running ones are waited for, and the run returns MST_STUDY_INTERRUPTED; a later
 * run resumes (finished tasks are kept; the planner adds --resume to an optimisation whose checkpoint
 * exists).
 */
#ifndef MST_STUDY_RUN_H
#define MST_STUDY_RUN_H

#include <stddef.h>

#define MST_STUDY_MAX_TASKS 48
#define MST_STUDY_MAX_ARGS 24

typedef struct mst_study_task {
    char name[64];            /* "optimise owe", "design fuel", ... */
    int dep;                  /* index in the plan of the task it needs (lower than its own), or -1 */
    int cost;                 /* expected run time for the order: 3 .. 1 optimisations (longest 3), 0 analysis */
    char out[2048];           /* its result folder */
    char key[64];             /* file in out that marks it finished */
    char log[2100];           /* stdout + stderr */
    char checkpoint[2100];    /* optimiser checkpoint to read the iteration from, or "" */
    int max_iter;             /* iterations of an optimisation (for the estimate), 0 otherwise */
    int argc;
    char arg[MST_STUDY_MAX_ARGS][2100]; /* argv[0] is the command (optimise, ...), not the binary */
    /* filled by the run */
    int ran;                  /* 1: this process ran it (0: finished before, or another rank's) */
    int status;               /* exit status, -1 if not run here */
    double seconds;           /* s, its wall time when run here */
    int dep_failed;           /* 1: not started because its dependency failed or was not run */
} mst_study_task;

typedef struct mst_study_plan {
    mst_study_task t[MST_STUDY_MAX_TASKS];
    int n;
} mst_study_plan;

enum { MST_STUDY_OK = 0, MST_STUDY_FAILED = 1, MST_STUDY_INTERRUPTED = 130 };

/* Appends a task (args copied) depending on task dep (a task already in the plan, or NULL), cost 0 (the
 * planner sets cost and max_iter of an optimisation). Returns it, or NULL when the plan is full. */
mst_study_task *mst_study_plan_add(mst_study_plan *p, const char *name, const mst_study_task *dep, const char *out,
                                   const char *key, int argc, const char *const *argv);

/* The plan's task of that name, or NULL. */
const mst_study_task *mst_study_plan_find(const mst_study_plan *p, const char *name);

/* 1 if the task's result folder holds its key file. */
int mst_study_task_finished(const mst_study_task *t);

/* Runs the plan's unfinished tasks with jobs processes at a time, in the order above (on this rank's share:
 * rank, size; 0, 1 without MPI; barrier: called after each level when size > 1, may be NULL). Returns
 * MST_STUDY_OK when every task of this rank ended with status 0 (finished ones count), MST_STUDY_FAILED if
 * one failed or was not run for a failed dependency (the others still run), MST_STUDY_INTERRUPTED after a
 * signal. */
int mst_study_run(mst_study_plan *p, int jobs, int rank, int size, void (*barrier)(void));

#endif
