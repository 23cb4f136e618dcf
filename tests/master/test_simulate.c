/* test_simulate.c: `aerocosim simulate` on a decay FMU, its CSV compared with the closed form.
 *
 * Usage: test_simulate AEROCOSIM FMU WORK_DIR [fixture]
 * The FMU (the fixture MstDecay.fmu or the FMI layer's AcsDecay.fmu) has parameters k (1/s), x0, input u
 * and outputs x, y = 2x + u with x(t) = x0 e^{-kt} + u/k (1 - e^{-kt}). Both integrate exactly per step, so
 * the CSV must match the closed form to rounding: relative 1e-12 allows ~1e4 ulp, far more than the
 * rounding of 20 steps, and far less than any real error (a wrong step or time shows as >= 1e-3).
 * Times are printed with %.17g, which round-trips, so t_n = t0 + n h is compared exactly. With "fixture"
 * the run also checks the DefaultExperiment defaults (0, 2, 0.1), a shortened last step (the fixture
 * can handle variable steps) and the Integer/Boolean columns.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mst_test_run.h"
#include "test_util.h"

#define MAX_COLS 64
#define MAX_ROWS 4096

typedef struct csv {
    char *names[MAX_COLS];
    int n_cols;
    double v[MAX_ROWS][8];
    int n_rows;
} csv;

static int col(const csv *c, const char *name)
{
    for (int i = 0; i < c->n_cols; ++i)
        if (strcmp(c->names[i], name) == 0)
            return i;
    return -1;
}

/* Parses a CSV text keeping the first 8 columns' values. */
static int parse_csv(char *text, csv *c)
{
    memset(c, 0, sizeof *c);
    char *save = NULL, *line = strtok_r(text, "\n", &save);
    if (!line)
        return -1;
    for (char *s2 = NULL, *tok = strtok_r(line, ",", &s2); tok && c->n_cols < MAX_COLS; tok = strtok_r(NULL, ",", &s2))
        c->names[c->n_cols++] = tok;
    while ((line = strtok_r(NULL, "\n", &save)) && c->n_rows < MAX_ROWS) {
        int k = 0;
        for (char *s2 = NULL, *tok = strtok_r(line, ",", &s2); tok && k < 8; tok = strtok_r(NULL, ",", &s2))
            c->v[c->n_rows][k++] = strtod(tok, NULL);
        if (k != (c->n_cols < 8 ? c->n_cols : 8))
            return -1;
        ++c->n_rows;
    }
    return 0;
}

static double closed_form(double x0, double k, double u, double t)
{
    return x0 * exp(-k * t) + u / k * (1.0 - exp(-k * t));
}

/* Checks every row against the closed form; times against t0 + n h (the last may be t1). */
static void check_rows(const csv *c, double x0, double k, double u, double t0, double h, double t1, int n_rows,
                       const char *what)
{
    int it = col(c, "time"), ix = col(c, "x"), iy = col(c, "y");
    CHECK(it == 0 && ix > 0 && iy > 0 && ix < 8 && iy < 8, "columns time, x, y");
    if (it != 0 || ix <= 0 || iy <= 0 || ix >= 8 || iy >= 8)
        return;
    CHECK(c->n_rows == n_rows, what);
    if (c->n_rows != n_rows)
        printf("  %s: %d rows, expected %d\n", what, c->n_rows, n_rows);
    for (int r = 0; r < c->n_rows; ++r) {
        double t = c->v[r][0];
        double want_t = (r == n_rows - 1) ? t1 : t0 + r * h;
        CHECK(t == want_t || (r == n_rows - 1 && t == t0 + r * h), "time t0 + n h, last t1");
        CHECK_REL(c->v[r][ix], closed_form(x0, k, u, t - t0), 1e-12, 1e-300, "x closed form");
        CHECK_REL(c->v[r][iy], 2.0 * closed_form(x0, k, u, t - t0) + u, 1e-12, 1e-300, "y = 2x + u");
    }
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        printf("usage: test_simulate AEROCOSIM FMU WORK_DIR [fixture]\n");
        return 2;
    }
    const char *exe = argv[1], *fmu = argv[2], *work = argv[3];
    int fixture = argc > 4 && strcmp(argv[4], "fixture") == 0;
    char tmp[1024], out[1100], tmpout[1200], log[1100];
    mkdir(work, 0700);
    snprintf(tmp, sizeof tmp, "%s/tmp", work);
    mkdir(tmp, 0700);
    snprintf(out, sizeof out, "%s/out.csv", work);
    snprintf(tmpout, sizeof tmpout, "%s.tmp", out);
    snprintf(log, sizeof log, "%s/log.txt", work);
    remove(out);
    csv *c = malloc(sizeof *c);
    if (!c)
        return 1;

    /* 1: 20 steps of 0.1 to a file. */
    char *a1[] = {(char *)exe, "simulate", (char *)fmu, "--start", "k=0.7", "--start", "x0=2", "--start", "u=0.5",
                  "--start-time", "0", "--stop-time", "2", "--step", "0.1", "--output", out, NULL};
    char *text = NULL;
    int rc = mst_test_run(a1, tmp, log, &text);
    CHECK(rc == 0, "simulate to a file exits 0");
    if (rc != 0)
        printf("  output: %s\n", text ? text : "");
    free(text);
    CHECK(!mst_test_exists(tmpout), "no .tmp left");
    CHECK(mst_test_count_entries(tmp) == 0, "no temporary directory left");
    char *body = test_read_file(out);
    CHECK(body != NULL, "CSV written");
    if (body && parse_csv(body, c) == 0)
        check_rows(c, 2.0, 0.7, 0.5, 0.0, 0.1, 0.1 * 20, 21, "21 rows (t = 0, 0.1, ..., 2)");
    free(body);

    if (fixture) {
        /* 2: defaults from DefaultExperiment (0, 2, 0.1), to stdout, fixture start values k = x0 = 1, u = 0. */
        char *a2[] = {(char *)exe, "simulate", (char *)fmu, NULL};
        rc = mst_test_run(a2, tmp, log, &text);
        CHECK(rc == 0, "simulate to stdout exits 0");
        if (text && parse_csv(text, c) == 0) {
            check_rows(c, 1.0, 1.0, 0.0, 0.0, 0.1, 0.1 * 20, 21, "defaults: 21 rows");
            int in = col(c, "n_steps"), ip = col(c, "positive");
            CHECK(in > 0 && ip > 0, "Integer and Boolean columns present");
            for (int r = 0; in > 0 && ip > 0 && r < c->n_rows; ++r) {
                CHECK(c->v[r][in] == r, "n_steps counts the steps");
                CHECK(c->v[r][ip] == 1.0, "Boolean printed as 1");
            }
        } else
            CHECK(0, "stdout CSV parses");
        free(text);
        /* 3: (1.05 - 0) / 0.1 is not an integer: 10 steps of 0.1 and a last one of 0.05 ending at 1.05. */
        char *a3[] = {(char *)exe, "simulate", (char *)fmu, "--start", "k=0.25", "--start", "x0=-1", "--start", "u=2",
                      "--stop-time", "1.05", "--step", "0.1", "--output", out, NULL};
        rc = mst_test_run(a3, tmp, log, &text);
        CHECK(rc == 0, "shortened last step exits 0");
        free(text);
        body = test_read_file(out);
        if (body && parse_csv(body, c) == 0) {
            check_rows(c, -1.0, 0.25, 2.0, 0.0, 0.1, 1.05, 12, "12 rows, the last at 1.05 exactly");
            CHECK(c->n_rows == 12 && c->v[11][0] == 1.05, "last time is the stop time exactly");
        } else
            CHECK(0, "CSV of the shortened run parses");
        free(body);
        CHECK(mst_test_count_entries(tmp) == 0, "no temporary directory left");
    }
    free(c);
    return test_summary();
}
