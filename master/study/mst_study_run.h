/* mst_study_run.h: the study's independent jobs run as processes of the same binary: N at a time locally
 * (fork/exec), and under `mpirun -np R` shared among the ranks (task i of a phase runs on rank i mod R).
 *
 * A task is a command line of `aerocosim` (optimise, payload-range, mission, the internal study-design)
 * writing one result folder complete or not at all (mst_result_dir): a task whose folder holds its key
 * file is finished and is not run again (resume). Tasks of phase k + 1 start when every rank has finished
 * phase k (an MPI barrier; locally, when the phase's processes have all ended); phases 0 .. 2. Each task's stdout and
 * stderr go to its log file. Progress (stderr, every few seconds and at every start and end): the task,
 * for an optimisation its iteration (read from the checkpoint the optimiser writes after every
 * iteration), elapsed time, and an estimate of the rest (the running task's time per iteration times the
 * iterations left; the phase's unstarted tasks at the mean time of the finished ones).
 * SIGINT/SIGTERM: forwarded to the running tasks (the optimiser writes its checkpoint and stops), waited
 * for, and the run returns MST_STUDY_INTERRUPTED; a later run resumes.
 */
#ifndef MST_STUDY_RUN_H
#define MST_STUDY_RUN_H

#include <stddef.h>

#define MST_STUDY_MAX_TASKS 48
#define MST_STUDY_MAX_ARGS 24
#define MST_STUDY_N_PHASES 3 /* optimisations; designs analysed, profiles optimised; optimised profiles flown */

typedef struct mst_study_task {
    char name[64];            /* "optimise owe", "design fuel", ... */
    int phase;                /* 0 .. MST_STUDY_N_PHASES - 1 */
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
} mst_study_task;

typedef struct mst_study_plan {
    mst_study_task t[MST_STUDY_MAX_TASKS];
    int n;
} mst_study_plan;

enum { MST_STUDY_OK = 0, MST_STUDY_FAILED = 1, MST_STUDY_INTERRUPTED = 130 };

/* Appends a task (printf-free: args copied). Returns it, or NULL when the plan is full. */
mst_study_task *mst_study_plan_add(mst_study_plan *p, const char *name, int phase, const char *out, const char *key,
                                   int argc, const char *const *argv);

/* 1 if the task's result folder holds its key file. */
int mst_study_task_finished(const mst_study_task *t);

/* Runs the plan's unfinished tasks with jobs processes at a time (on this rank's share: rank, size; 0, 1
 * without MPI; barrier: called between phases, may be NULL). Returns MST_STUDY_OK when every task of this
 * rank ended with status 0 (finished ones count), MST_STUDY_FAILED if one failed (the others still run),
 * MST_STUDY_INTERRUPTED after a signal. */
int mst_study_run(mst_study_plan *p, int jobs, int rank, int size, void (*barrier)(void));

#endif
