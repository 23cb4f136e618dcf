/* test_threads.c: lattice instances in concurrent threads give the results of a single thread.
 *
 * FMI 2.0 lets a host run different instances of a unit in different threads, and the unit's BLAS/LAPACK
 * (OpenBLAS, single-threaded build) keeps a pool of work buffers without a lock of its own; vlm_solve.c
 * holds a lock around each call. Four threads each own a vlm_model (the FMU's default lattice) and run the
 * same sequence of 12 evaluations at 4 Mach numbers (a new factorisation at each) with the 60 station
 * rotation tangents and a Mach tangent at each, while the others do the same; every output and tangent must
 * equal, bit for bit, what one thread alone computed first (the arithmetic is the same; only a corrupted
 * buffer could change it).
 */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "vlm_model.h"

#define N_THREADS 4
#define N_EVAL 12
#define N_OUT ((int)(sizeof(vlm_out) / sizeof(double)))

typedef struct job {
    vlm_out *out; /* N_EVAL x (1 value + 60 rotations + 1 Mach) */
    int failed;
} job;

static void *run(void *arg)
{
    job *jb = arg;
    vlm_model m;
    char err[256];
    if (vlm_model_init_a320(&m, err, sizeof err)) {
        jb->failed = 1;
        return NULL;
    }
    const int per = 2 + 3 * PF_N_ST;
    for (int e = 0; e < N_EVAL && !jb->failed; ++e) {
        vlm_in x;
        memset(&x, 0, sizeof x);
        x.mach = 0.3 + 0.1 * (e % 4);
        x.alt = 3000.0 + 500.0 * e;
        x.alpha = 0.02 + 0.002 * e;
        for (int i = 0; i < PF_N_ST; ++i) x.disp[i][4] = -0.001 * i;
        vlm_out *o = jb->out + (size_t)e * per;
        if (vlm_model_eval(&m, &x, &o[0], err, sizeof err)) jb->failed = 1;
        for (int k = 0; k < 3 * PF_N_ST && !jb->failed; ++k)
            if (vlm_model_rotation_tangent(&m, k / 3, k % 3, &o[1 + k])) jb->failed = 1;
        vlm_in d;
        memset(&d, 0, sizeof d);
        d.mach = 1.0;
        if (!jb->failed && vlm_model_tangent(&m, &d, &o[per - 1])) jb->failed = 1;
    }
    vlm_model_free(&m);
    return NULL;
}

int main(void)
{
    const size_t per = 2 + 3 * PF_N_ST, size = (size_t)N_EVAL * per * sizeof(vlm_out);
    job ref = {malloc(size), 0}, jobs[N_THREADS];
    CHECK(ref.out != NULL, "memory");
    if (!ref.out) return test_summary();
    run(&ref);
    CHECK(!ref.failed, "the single-thread reference runs");
    pthread_t th[N_THREADS];
    int started[N_THREADS];
    for (int t = 0; t < N_THREADS; ++t) {
        jobs[t].out = malloc(size);
        jobs[t].failed = !jobs[t].out;
        started[t] = !jobs[t].failed && pthread_create(&th[t], NULL, run, &jobs[t]) == 0;
    }
    for (int t = 0; t < N_THREADS; ++t)
        if (started[t]) pthread_join(th[t], NULL);
    for (int t = 0; t < N_THREADS; ++t) {
        CHECK(started[t] && !jobs[t].failed, "a thread runs its evaluations and tangents");
        size_t ndiff = 0;
        if (started[t] && !jobs[t].failed)
            for (size_t k = 0; k < (size_t)N_EVAL * per; ++k)
                ndiff += memcmp(&jobs[t].out[k], &ref.out[k], sizeof(vlm_out)) != 0;
        printf("thread %d: %zu of %zu outputs and tangents differ from the single thread's\n", t, ndiff,
               (size_t)N_EVAL * per);
        CHECK(ndiff == 0, "concurrent instances compute what one thread alone computes, bit for bit");
        free(jobs[t].out);
    }
    free(ref.out);
    return test_summary();
}
