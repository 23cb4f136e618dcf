/* opt_test_csv.h: reading the optimiser's CSV results in the tests (history.csv, criteria tables). */
#ifndef OPT_TEST_CSV_H
#define OPT_TEST_CSV_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Rows of a CSV file (header excluded) copied into rows[0..max-1]; returns the count (-1: unreadable). */
static inline int opt_test_csv_rows(const char *path, char rows[][512], int max)
{
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    char line[512];
    int n = -1;
    while (fgets(line, sizeof line, f)) {
        if (n >= 0 && n < max) snprintf(rows[n], 512, "%s", line);
        ++n;
    }
    fclose(f);
    return n;
}

/* Field k (0-based) of a CSV row, NAN when empty. */
static inline double opt_test_csv_field(const char *r, int k)
{
    const char *q = r;
    for (int i = 0; i < k && q; ++i) {
        q = strchr(q, ',');
        if (q) ++q;
    }
    return q && *q != ',' && *q != '\n' ? atof(q) : NAN;
}

#endif
