/* test_hardening.c: hostile and careless inputs to the parsers: each a regression test of an issue-14 defect.
 *
 * Archives (mst_unzip): a 5,000-byte entry name (was a stack overrun), a bzip2 entry (was extracted as
 * raw bytes), the same name twice (the last won), entry count and size limits (a small archive could
 * write gigabytes), a FIFO and a folder given as the FMU (a FIFO blocked forever). Nothing may remain in
 * TMPDIR after a refusal. Descriptions (mst_md): a DOCTYPE with entities (minutes and 400 MB before),
 * xs:double lexical forms, a FIFO. Case files (mst_case, mst_mission_program): a syntax error deep in a
 * large mission.json (was a use-after-free of the text), case.json as a folder (ftell gave 2^63-1) and as
 * a FIFO, load-case ids with a comma, unknown keys in mission.json and jig.json. Every refusal must name
 * the file and the problem. An alarm bounds the whole run: a blocking open fails the test instead of
 * hanging it.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mst_case.h"
#include "mst_md.h"
#include "mst_mission_program.h"
#include "mst_test_run.h"
#include "mst_test_zip.h"
#include "mst_unzip.h"
#include "test_util.h"

static char work[1024], tmpdir[1100];

static void put(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

/* unzip must fail with a message holding want, leaving TMPDIR empty */
static void expect_unzip_error(const char *zip, const char *want, const char *what)
{
    char err[8192] = "";
    char *dir = mst_unzip_to_tmp(zip, err, sizeof err);
    CHECK(dir == NULL, what);
    if (!strstr(err, want)) printf("  message: %s\n", err);
    CHECK(strstr(err, want) != NULL, what);
    CHECK(strstr(err, zip) != NULL, "the message names the archive");
    CHECK(mst_test_count_entries(tmpdir) == 0, "nothing left in TMPDIR");
    mst_unzip_remove(&dir);
}

/* Replaces the compression method (local header offset 8, central directory offset 10) of a one-entry
 * stored archive: how a bzip2 (method 12) entry looks to a reader without bzip2. */
static int patch_method(const char *zip, unsigned method)
{
    char *b = NULL;
    FILE *f = fopen(zip, "rb");
    if (!f) return -1;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    b = malloc((size_t)n);
    if (!b || fread(b, 1, (size_t)n, f) != (size_t)n) {
        fclose(f);
        free(b);
        return -1;
    }
    fclose(f);
    int patched = 0;
    for (long i = 0; i + 12 < n; ++i) {
        if (!memcmp(b + i, "PK\3\4", 4)) b[i + 8] = (char)method, b[i + 9] = 0, ++patched;
        if (!memcmp(b + i, "PK\1\2", 4)) b[i + 10] = (char)method, b[i + 11] = 0, ++patched;
    }
    f = fopen(zip, "wb");
    int ok = f && fwrite(b, 1, (size_t)n, f) == (size_t)n;
    if (f) fclose(f);
    free(b);
    return ok && patched == 2 ? 0 : -1;
}

static void test_unzip(void)
{
    char zip[1200], name[5001];
    setenv("TMPDIR", tmpdir, 1);
    /* a name longer than the 4,096-byte buffer */
    memset(name, 'a', 5000);
    name[5000] = '\0';
    snprintf(zip, sizeof zip, "%s/longname.fmu", work);
    const char *n1[1] = {name}, *c1[1] = {"x"};
    CHECK(mst_test_write_zip(zip, n1, c1, 1) == 0, "long-name archive written");
    expect_unzip_error(zip, "name of 5000 bytes", "a 5,000-byte entry name is refused");
    /* a bzip2 entry */
    snprintf(zip, sizeof zip, "%s/bzip2.fmu", work);
    zipFile z = zipOpen64(zip, APPEND_STATUS_CREATE);
    zipOpenNewFileInZip64(z, "modelDescription.xml", NULL, NULL, 0, NULL, 0, NULL, 0, 0, 0);
    zipWriteInFileInZip(z, "<x/>", 4);
    zipCloseFileInZip(z);
    zipClose(z, NULL);
    CHECK(patch_method(zip, 12) == 0, "method patched to 12");
    expect_unzip_error(zip, "compression method 12 (bzip2)", "a bzip2 entry is refused");
    /* the same name twice */
    snprintf(zip, sizeof zip, "%s/twice.fmu", work);
    const char *n2[2] = {"modelDescription.xml", "modelDescription.xml"}, *c2[2] = {"<a/>", "<b/>"};
    mst_test_write_zip(zip, n2, c2, 2);
    expect_unzip_error(zip, "appears twice", "two entries of one name are refused");
    /* limits: 4 MiB of zeros deflate to a few kB; the total limit stops it at 1 MiB */
    snprintf(zip, sizeof zip, "%s/bomb.fmu", work);
    char *zeros = calloc(4u << 20, 1);
    z = zipOpen64(zip, APPEND_STATUS_CREATE);
    zipOpenNewFileInZip64(z, "resources/zeros.bin", NULL, NULL, 0, NULL, 0, NULL, Z_DEFLATED, 9, 1);
    zipWriteInFileInZip(z, zeros, 4u << 20);
    zipCloseFileInZip(z);
    zipClose(z, NULL);
    free(zeros);
    struct stat st;
    CHECK(stat(zip, &st) == 0 && st.st_size < 64 * 1024, "the archive is small");
    setenv("AEROCOSIM_UNZIP_MAX_TOTAL_BYTES", "1048576", 1);
    expect_unzip_error(zip, "exceeds the limit", "extraction beyond the total limit is refused");
    unsetenv("AEROCOSIM_UNZIP_MAX_TOTAL_BYTES");
    setenv("AEROCOSIM_UNZIP_MAX_ENTRY_BYTES", "1000", 1);
    expect_unzip_error(zip, "more than the limit of 1000 per entry", "an entry declaring more than the limit");
    setenv("AEROCOSIM_UNZIP_MAX_ENTRY_BYTES", "12abc", 1);
    expect_unzip_error(zip, "AEROCOSIM_UNZIP_MAX_ENTRY_BYTES = \"12abc\"", "a malformed limit is named");
    unsetenv("AEROCOSIM_UNZIP_MAX_ENTRY_BYTES");
    char *dir = mst_unzip_to_tmp(zip, NULL, 0);
    CHECK(dir != NULL, "with the default limits the 4 MiB entry is extracted");
    mst_unzip_remove(&dir);
    CHECK(dir == NULL && mst_test_count_entries(tmpdir) == 0, "mst_unzip_remove leaves nothing");
    snprintf(zip, sizeof zip, "%s/three.fmu", work);
    const char *n3[3] = {"a", "b", "c"}, *c3[3] = {"1", "2", "3"};
    mst_test_write_zip(zip, n3, c3, 3);
    setenv("AEROCOSIM_UNZIP_MAX_ENTRIES", "2", 1);
    expect_unzip_error(zip, "more than the limit of 2", "more entries than the limit are refused");
    unsetenv("AEROCOSIM_UNZIP_MAX_ENTRIES");
    /* not a regular file */
    snprintf(zip, sizeof zip, "%s/fifo.fmu", work);
    CHECK(mkfifo(zip, 0600) == 0, "FIFO made");
    expect_unzip_error(zip, "not a regular file", "a FIFO is refused without blocking");
    expect_unzip_error(work, "not a regular file", "a folder is refused");
}

static void test_md(void)
{
    char xml[1200], err[4096];
    static const char *const good[] = {"1", "-1.5", "+.5", "5.", "1e3", "1.5E+3", "-2e-7", " 2 ", "INF", "-INF", "NaN"};
    static const char *const bad[] = {"0x10", "inf", "nan", "infinity", "1e", ".", "", "1,5", "+-1", "e3", "+INF", "1 2"};
    for (size_t i = 0; i < sizeof good / sizeof *good; ++i) CHECK(mst_md_xsd_double_lexical(good[i]), good[i]);
    for (size_t i = 0; i < sizeof bad / sizeof *bad; ++i) CHECK(!mst_md_xsd_double_lexical(bad[i]), bad[i]);
    snprintf(xml, sizeof xml, "%s/hex.xml", work);
    put(xml, "<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"2.0\" modelName=\"m\" guid=\"g\">\n"
             "<ModelVariables><ScalarVariable name=\"p\" valueReference=\"0\" causality=\"parameter\" "
             "variability=\"fixed\"><Real start=\"0x10\"/></ScalarVariable></ModelVariables>\n</fmiModelDescription>\n");
    mst_md *md = mst_md_parse(xml, err, sizeof err);
    CHECK(md == NULL && strstr(err, "start=\"0x10\" is not an xs:double") && strstr(err, ":3:"),
          "a hexadecimal start value is refused with its line");
    mst_md_free(&md);
    /* an internal entity of 10 kB referenced 1,000 times: refused at the DOCTYPE, before any expansion */
    snprintf(xml, sizeof xml, "%s/entity.xml", work);
    FILE *f = fopen(xml, "w");
    fprintf(f, "<?xml version=\"1.0\"?>\n<!DOCTYPE fmiModelDescription [\n<!ENTITY big \"");
    for (int i = 0; i < 10000; ++i) fputc('x', f);
    fprintf(f, "\">\n]>\n<fmiModelDescription fmiVersion=\"2.0\" modelName=\"m\" guid=\"g\" description=\"");
    for (int i = 0; i < 1000; ++i) fputs("&big;", f);
    fprintf(f, "\"/>\n");
    fclose(f);
    md = mst_md_parse(xml, err, sizeof err);
    CHECK(md == NULL && strstr(err, "DOCTYPE") && strstr(err, xml), "a DTD with entities is refused");
    mst_md_free(&md);
    snprintf(xml, sizeof xml, "%s/doctype.xml", work);
    put(xml, "<?xml version=\"1.0\"?>\n<!DOCTYPE fmiModelDescription SYSTEM \"x.dtd\">\n"
             "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"m\" guid=\"g\"/>\n");
    md = mst_md_parse(xml, err, sizeof err);
    CHECK(md == NULL && strstr(err, "DOCTYPE"), "an external DTD reference is refused");
    mst_md_free(&md);
    snprintf(xml, sizeof xml, "%s/md_fifo.xml", work);
    CHECK(mkfifo(xml, 0600) == 0, "FIFO made");
    md = mst_md_parse(xml, err, sizeof err);
    CHECK(md == NULL && strstr(err, "not a regular file"), "a FIFO description is refused without blocking");
    mst_md_free(&md);
}

/* a copy of the a320 case with one text replacement in one file */
static int copy_case(const char *src, const char *dst, const char *file, const char *from, const char *to)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "rm -rf '%s' && cp -r '%s' '%s'", dst, src, dst);
    if (system(cmd) != 0) return -1;
    if (!file) return 0;
    char p[2048];
    snprintf(p, sizeof p, "%s/%s", dst, file);
    char *t = test_read_file(p);
    char *at = t ? strstr(t, from) : NULL;
    if (!at) {
        free(t);
        return -1;
    }
    FILE *f = fopen(p, "w");
    fwrite(t, 1, (size_t)(at - t), f);
    fputs(to, f);
    fputs(at + strlen(from), f);
    fclose(f);
    free(t);
    return 0;
}

static void expect_case_error(const char *dir, const char *want, const char *what)
{
    char err[8192] = "";
    mst_case *c = mst_case_load(dir, err, sizeof err);
    CHECK(c == NULL, what);
    if (!strstr(err, want)) printf("  message: %s\n", err);
    CHECK(strstr(err, want) != NULL, what);
    mst_case_free(&c);
}

static void test_json(const char *src)
{
    char dir[1200], p[1400], err[8192];
    /* a syntax error at line 3001 of a 100 kB mission file: reported with its line and column */
    snprintf(p, sizeof p, "%s/big_mission.json", work);
    FILE *f = fopen(p, "w");
    fprintf(f, "{\"_doc\": [\n");
    for (int i = 0; i < 3000; ++i) fprintf(f, "  \"padding line %04d padding padding\",\n", i);
    fprintf(f, "  oops]}\n");
    fclose(f);
    mst_mission_program prog;
    CHECK(mst_mission_program_load(p, &prog, err, sizeof err) != 0, "a syntax error is refused");
    CHECK(strstr(err, "line 3002, column 3: not valid JSON") != NULL, "the error names line and column");
    if (!strstr(err, "line 3002, column 3")) printf("  message: %s\n", err);
    /* case.json as a folder and as a FIFO */
    snprintf(dir, sizeof dir, "%s/case_dir", work);
    CHECK(copy_case(src, dir, NULL, NULL, NULL) == 0, "case copied");
    snprintf(p, sizeof p, "%s/case.json", dir);
    unlink(p);
    mkdir(p, 0755);
    expect_case_error(dir, "case.json: not a regular file", "case.json as a folder is refused");
    rmdir(p);
    CHECK(mkfifo(p, 0600) == 0, "FIFO made");
    expect_case_error(dir, "case.json: not a regular file", "case.json as a FIFO is refused without blocking");
    /* load-case ids that would corrupt summary.csv or name a path */
    static const char *const ids[] = {"LC,01", "LC\\n01", "../x", "LC01\\\""};
    for (size_t i = 0; i < sizeof ids / sizeof *ids; ++i) {
        char to[64];
        snprintf(to, sizeof to, "\"id\": \"%s\"", ids[i]);
        CHECK(copy_case(src, dir, "load_cases.json", "\"id\": \"LC01\"", to) == 0, "case copied");
        expect_case_error(dir, "only letters, digits", "a load-case id with a separator is refused");
    }
    CHECK(copy_case(src, dir, "load_cases.json", "\"id\": \"LC02\"", "\"id\": \"LC01\"") == 0, "case copied");
    expect_case_error(dir, "id \"LC01\" appears twice", "a repeated load-case id is refused");
    /* unknown keys */
    CHECK(copy_case(src, dir, "mission.json", "\"tow_kg\"", "\"tow_kgs\": 1, \"tow_kg\"") == 0, "case copied");
    snprintf(p, sizeof p, "%s/mission.json", dir);
    CHECK(mst_mission_program_load(p, &prog, err, sizeof err) != 0 && strstr(err, "start: unknown key \"tow_kgs\""),
          "an unknown key in mission.json start is refused");
    CHECK(copy_case(src, dir, "jig.json", "\"state\": {", "\"state\": {\"machh\": 1, ") == 0, "case copied");
    expect_case_error(dir, "state: unknown key \"machh\"", "an unknown key in jig.json state is refused");
    CHECK(copy_case(src, dir, NULL, NULL, NULL) == 0, "case copied");
    mst_case *c = mst_case_load(dir, err, sizeof err);
    CHECK(c != NULL, "the unmodified copy loads (the refusals above are the edits')");
    mst_case_free(&c);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: %s WORKDIR CASE_DIR\n", argv[0]);
        return 2;
    }
    alarm(120); /* a blocking open (FIFO) must fail the test, not hang it */
    snprintf(work, sizeof work, "%s", argv[1]);
    snprintf(tmpdir, sizeof tmpdir, "%s/tmp", work);
    char cmd[2200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", work);
    if (system(cmd) != 0) return 2;
    mkdir(work, 0755);
    mkdir(tmpdir, 0700);
    test_unzip();
    test_md();
    test_json(argv[2]);
    return test_summary();
}
