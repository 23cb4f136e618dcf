/* test_check.c: the checker's API (mst_check.h): the structured-name grammar and mst_check_md on good and bad input.
 *
 * The names below are classified by hand from the grammar of FMI 2.0 section 2.2.9; the problem counts
 * are those of descriptions written to break exactly the stated rules (tests/master/data).
 */
#include <stdio.h>
#include <string.h>

#include "mst_check.h"
#include "test_util.h"

typedef struct seen {
    int n;
    char last_where[256];
} seen;

static void collect(void *user, const char *where, const char *rule)
{
    seen *s = user;
    ++s->n;
    snprintf(s->last_where, sizeof s->last_where, "%s", where);
    printf("  reported: %s: %s\n", where, rule);
}

static size_t check_file(const char *dir, const char *name, seen *s)
{
    char path[1024], err[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    mst_md *md = mst_md_parse(path, err, sizeof err);
    CHECK(md != NULL, name);
    if (!md) {
        printf("  %s\n", err);
        return 0;
    }
    memset(s, 0, sizeof *s);
    size_t n = mst_check_md(md, collect, s);
    mst_md_free(&md);
    return n;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        printf("usage: test_check DATA_DIR\n");
        return 2;
    }
    const char *good[] = {"x", "_a1", "load[3].fx", "der(x)", "der(wing.spar[2],2)", "a.b.c", "m[1,2].k",
                          "'quoted name'.x", "'it\\'s'", "der('q x')"};
    const char *bad[] = {"", "2x", "a..b", "a.", ".a", "a[", "a[]", "a[1,]", "a[x]", "der(x", "der()", "der(x,)",
                         "''", "'abc", "a b", "x[1]y", "a-b", "'bad\\q'"};
    for (size_t i = 0; i < sizeof good / sizeof good[0]; ++i)
        CHECK(mst_check_structured_name(good[i]) == 1, good[i]);
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i)
        CHECK(mst_check_structured_name(bad[i]) == 0, bad[i]);

    seen s;
    CHECK(check_file(argv[1], "check_ok.xml", &s) == 0 && s.n == 0, "a correct description has no problem");
    /* duplicate_name.xml breaks one rule once: one problem, reported for y. */
    CHECK(check_file(argv[1], "broken/duplicate_name.xml", &s) == 1 && s.n == 1 && strcmp(s.last_where, "y") == 0,
          "one problem, reported once, for y");
    /* min_above_max.xml: min > max, and start 0 is then both below min and above max: three problems. */
    CHECK(check_file(argv[1], "broken/min_above_max.xml", &s) == 3 && s.n == 3, "three bound problems for u");
    CHECK(mst_check_md(NULL, collect, &s) == 0, "NULL description: nothing to report");
    return test_summary();
}
