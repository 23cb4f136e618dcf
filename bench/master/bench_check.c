/* bench_check.c: time of mst_md_parse and mst_check_md against the variable count (10k, 30k, 100k).
 *
 * The description has n Real parameters with unique names plus one output, a duplicate name and an
 * alias every 1,000 variables (so the name and alias rules have work). Before the sorted indexes the
 * checker compared all pairs (100k variables: 59 s); linear-logarithmic work shows as a time ratio of
 * about 10-12 from 10k to 100k. Prints the times and the ratios; no assertion (benchmarks never fail).
 */
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "bench_clock.h"
#include "mst_check.h"
#include "mst_md.h"

static size_t n_problems;
static void count(void *u, const char *w, const char *r)
{
    (void)u, (void)w, (void)r;
    ++n_problems;
}

static void write_md(const char *path, int n)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        perror(path);
        exit(1);
    }
    fprintf(f, "<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"2.0\" modelName=\"big\" guid=\"{0}\">\n"
               "<CoSimulation modelIdentifier=\"big\"/>\n<ModelVariables>\n");
    for (int i = 0; i < n; ++i)
        fprintf(f, "<ScalarVariable name=\"p%d\" valueReference=\"%d\" causality=\"parameter\" variability=\"fixed\">"
                   "<Real start=\"1\"/></ScalarVariable>\n",
                i % 1000 == 999 ? i - 1 : i, i % 1000 == 500 ? i - 1 : i);
    fprintf(f, "<ScalarVariable name=\"y\" valueReference=\"%d\" causality=\"output\"><Real/></ScalarVariable>\n", n);
    fprintf(f, "</ModelVariables>\n<ModelStructure><Outputs><Unknown index=\"%d\" dependencies=\"\"/></Outputs>"
               "<InitialUnknowns><Unknown index=\"%d\" dependencies=\"\"/></InitialUnknowns></ModelStructure>\n"
               "</fmiModelDescription>\n", n + 1, n + 1);
    fclose(f);
}

int main(void)
{
    static const int sizes[3] = {10000, 30000, 100000};
    double tp[3], tc[3];
    char path[] = "/tmp/bench_check_XXXXXX";
    int fd = mkstemp(path);
    if (fd < 0)
        return 1;
    close(fd);
    for (int k = 0; k < 3; ++k) {
        write_md(path, sizes[k]);
        char err[512];
        double t0 = bench_now();
        mst_md *md = mst_md_parse(path, err, sizeof err);
        double t1 = bench_now();
        n_problems = 0;
        if (md)
            mst_check_md(md, count, NULL);
        double t2 = bench_now();
        tp[k] = t1 - t0;
        tc[k] = t2 - t1;
        printf("%6d variables: parse %8.3f s, check %8.4f s (%zu problems)\n", sizes[k], tp[k], tc[k], n_problems);
        mst_md_free(&md);
    }
    unlink(path);
    printf("ratios 100k/10k: parse %.1f, check %.1f (linear: 10)\n", tp[2] / tp[0], tc[2] / tc[0]);
    return 0;
}
