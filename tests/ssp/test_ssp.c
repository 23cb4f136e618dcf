/* test_ssp.c: `aerocosim export-ssp` and an .ssp read back as a case (ssp.export, ssp.loads).
 *  export: the archive holds SystemStructure.ssd, the four FMUs, one .ssv per unit with parameters and the
 *    master's JSON files; the .ssd and .ssv files validate against the SSP 1.0 XSD (vendored, identical to
 *    ../shared/ssp-schema); the .ssd has one connection per expanded case connection (the count the
 *    system reports) and a component per role; every .ssv value equals the case's parameter bit for bit
 *    (%.17g round trip); the rebuilt case has the same parameters (exact), the same connection count and
 *    the same jig (exact).
 *  errors: an .ssv value edited to a non-number, an .ssd that is not SSP, a DTD, a missing master file and
 *    a jig in the .ssv that disagrees with jig.json are each refused with a message naming the file; an
 *    edited parameter value in an .ssv reaches the rebuilt case exactly; no temporary folder is left.
 *  loads (full mode only): `aerocosim loads` on the case folder and on the .ssp write byte-identical files.
 * Usage: test_ssp <a320 case dir> <fmu dir> <ssp xsd dir> <work dir> quick|full
 */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <libxml/parser.h>
#include <libxml/xmlschemas.h>

#include "mst_case.h"
#include "mst_commands.h"
#include "mst_ssp.h"
#include "mst_unzip.h"
#include "test_util.h"
#include "master/mst_test_zip.h"

static int validate(const char *xsd, const char *file)
{
    xmlSchemaParserCtxtPtr pc = xmlSchemaNewParserCtxt(xsd);
    xmlSchemaPtr schema = pc ? xmlSchemaParse(pc) : NULL;
    xmlSchemaValidCtxtPtr vc = schema ? xmlSchemaNewValidCtxt(schema) : NULL;
    int rc = vc ? xmlSchemaValidateFile(vc, file, 0) : -1;
    if (vc) xmlSchemaFreeValidCtxt(vc);
    if (schema) xmlSchemaFree(schema);
    if (pc) xmlSchemaFreeParserCtxt(pc);
    return rc;
}

static int count(const char *text, const char *what)
{
    int n = 0;
    for (const char *p = text; (p = strstr(p, what)) != NULL; p += strlen(what)) ++n;
    return n;
}

/* Entries of dir other than "." and ".."; with visible_only, also without the hidden ones (the result
 * folder's marker, .aerocosim-result, names the process that wrote it). */
static int n_entries(const char *dir, int visible_only)
{
    DIR *d = opendir(dir);
    if (!d) return -1;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL)
        n += visible_only ? e->d_name[0] != '.' : strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0;
    closedir(d);
    return n;
}

static int run_cmd(int (*cmd)(int, char **), const char *a0, const char *a1, const char *a2, const char *a3,
                   const char *a4, const char *a5)
{
    char *argv[7] = {(char *)a0, (char *)a1, (char *)a2, (char *)a3, (char *)a4, (char *)a5, NULL};
    int argc = 0;
    while (argc < 6 && argv[argc]) ++argc;
    return cmd(argc, argv);
}

/* An archive made of the unpacked tree of `from` with one file replaced (NULL content: left out). */
static int rezip(const char *tree, const char *out, const char *replace, const char *content)
{
    static const char *const names[] = {"SystemStructure.ssd",      "resources/aero.ssv",
                                        "resources/trim.ssv",       "resources/aerocosim/case.json",
                                        "resources/aerocosim/load_cases.json", "resources/aerocosim/mission.json",
                                        "resources/aerocosim/jig.json"};
    const char *zn[16], *zc[16];
    char *texts[16];
    int n = 0;
    for (size_t i = 0; i < sizeof names / sizeof names[0]; ++i) {
        char p[2048];
        snprintf(p, sizeof p, "%s/%s", tree, names[i]);
        int is = replace && strcmp(replace, names[i]) == 0;
        if (is && !content) continue;
        texts[n] = is ? NULL : test_read_file(p);
        zn[n] = names[i];
        zc[n] = is ? content : texts[n];
        if (!zc[n]) return -1;
        ++n;
    }
    int rc = mst_test_write_zip(out, zn, zc, n);
    for (int i = 0; i < n; ++i) free(texts[i]);
    return rc;
}

static void expect_refused(const char *ssp, const char *needle, const char *what)
{
    char *cd = NULL, *fd = NULL, err[8192] = "";
    char *root = mst_ssp_unpack(ssp, &cd, &fd, err, sizeof err);
    CHECK(root == NULL && cd == NULL && fd == NULL, what);
    CHECK(strstr(err, needle) != NULL, what);
    if (!strstr(err, needle)) fprintf(stderr, "  message was: %s\n", err);
    if (root) {
        mst_rmtree(root);
        free(root);
    }
    free(cd);
    free(fd);
}

/* Same bytes in every file of dir a as in dir b (and the same number of files). */
static void same_tree(const char *a, const char *b)
{
    DIR *d = opendir(a);
    CHECK(d != NULL, "loads result folder exists");
    if (!d) return;
    struct dirent *e;
    int files = 0;
    while ((e = readdir(d)) != NULL) {
        if (e->d_name[0] == '.') continue;
        char pa[4096], pb[4096];
        snprintf(pa, sizeof pa, "%s/%s", a, e->d_name);
        snprintf(pb, sizeof pb, "%s/%s", b, e->d_name);
        char *ta = test_read_file(pa), *tb = test_read_file(pb);
        int same = ta && tb && strcmp(ta, tb) == 0;
        if (!same) fprintf(stderr, "  %s differs\n", e->d_name);
        CHECK(same, "loads: the .ssp gives byte-identical result files");
        free(ta);
        free(tb);
        ++files;
    }
    closedir(d);
    CHECK(files > 3 && files == n_entries(b, 1), "loads: the same set of result files");
}

int main(int argc, char **argv)
{
    if (argc != 6) {
        fprintf(stderr, "usage: test_ssp <case dir> <fmu dir> <ssp xsd dir> <work dir> quick|full\n");
        return 2;
    }
    const char *case_dir = argv[1], *fmu_dir = argv[2], *xsd = argv[3], *work = argv[4];
    const int full = strcmp(argv[5], "full") == 0;
    char tmpd[2048], ssp[2048], p[4096], q[4096];
    snprintf(tmpd, sizeof tmpd, "%s/tmp", work);
    mkdir(work, 0755);
    mst_rmtree(tmpd); /* what an earlier, failed run may have left */
    mkdir(tmpd, 0700);
    setenv("TMPDIR", tmpd, 1); /* every extraction goes here: it must be empty at the end */
    snprintf(ssp, sizeof ssp, "%s/a320.ssp", work);
    remove(ssp);

    CHECK(run_cmd(mst_cmd_export_ssp, "export-ssp", case_dir, "--out", ssp, "--fmu-dir", fmu_dir) == 0, "export-ssp");
    CHECK(run_cmd(mst_cmd_export_ssp, "export-ssp", case_dir, "--out", "x.zip", NULL, NULL) == 2,
          "export-ssp: --out must name an .ssp file");
    char e[8192];
    char *tree = mst_unzip_to_tmp(ssp, e, sizeof e);
    CHECK(tree != NULL, "the archive unzips");
    if (!tree) return test_summary();

    /* schema validity */
    snprintf(p, sizeof p, "%s/SystemStructure.ssd", tree);
    snprintf(q, sizeof q, "%s/SystemStructureDescription.xsd", xsd);
    CHECK(validate(q, p) == 0, "SystemStructure.ssd is valid against the SSP 1.0 XSD");
    snprintf(q, sizeof q, "%s/SystemStructureParameterValues.xsd", xsd);
    const char *ssvs[] = {"aero", "trim"};
    for (int i = 0; i < 2; ++i) {
        snprintf(p, sizeof p, "%s/resources/%s.ssv", tree, ssvs[i]);
        CHECK(validate(q, p) == 0, "an .ssv is valid against the SSP 1.0 XSD");
    }
    const char *fmus[] = {"Aerodynamics.fmu", "Structure.fmu", "Trim.fmu", "Mission.fmu", "aerocosim/case.json",
                          "aerocosim/load_cases.json", "aerocosim/mission.json"};
    for (int i = 0; i < 7; ++i) {
        struct stat st;
        snprintf(p, sizeof p, "%s/resources/%s", tree, fmus[i]);
        CHECK(stat(p, &st) == 0 && st.st_size > 0, "the archive holds the FMUs and the master's files");
    }

    /* content against the case */
    char err[8192];
    mst_case *c = mst_case_load(case_dir, err, sizeof err);
    CHECK(c != NULL, "the a320 case loads");
    snprintf(p, sizeof p, "%s/SystemStructure.ssd", tree);
    char *ssd = test_read_file(p);
    snprintf(p, sizeof p, "%s/resources/trim.ssv", tree);
    char *trim_ssv = test_read_file(p);
    if (c && ssd && trim_ssv) {
        CHECK(count(ssd, "<ssd:Component ") == 4, "one component per role");
        /* 120 station motions + 120 station loads + the case's 6 plain connections */
        CHECK(count(ssd, "<ssd:Connection ") == 246, "every expanded connection (246 for a320)");
        for (size_t i = 0; i < mst_case_n_params(c); ++i) {
            const mst_case_param *cp = mst_case_param_at(c, i);
            if (strcmp(cp->role, "trim") != 0) continue;
            char want[512];
            snprintf(want, sizeof want, "name=\"%s\"", cp->name);
            const char *at = strstr(trim_ssv, want);
            const char *v = at ? strstr(at, "value=\"") : NULL;
            CHECK(v && strtod(v + 7, NULL) == cp->value, "an .ssv value equals the case's parameter exactly");
        }
    }

    /* read back */
    char *cd = NULL, *fd = NULL;
    char *root = mst_ssp_unpack(ssp, &cd, &fd, err, sizeof err);
    CHECK(root != NULL, "the .ssp unpacks as a case");
    if (!root) fprintf(stderr, "  %s\n", err);
    mst_case *r = root ? mst_case_load(cd, err, sizeof err) : NULL;
    CHECK(r != NULL, "the rebuilt case loads");
    if (c && r) {
        CHECK(mst_case_n_params(r) == mst_case_n_params(c), "same number of parameters");
        int same = 1;
        for (size_t i = 0; i < mst_case_n_params(c); ++i) {
            const mst_case_param *a = mst_case_param_at(c, i);
            int found = 0;
            for (size_t k = 0; k < mst_case_n_params(r); ++k) {
                const mst_case_param *b = mst_case_param_at(r, k);
                if (!strcmp(a->role, b->role) && !strcmp(a->name, b->name))
                    found = a->value == b->value && !strcmp(a->source, b->source);
            }
            same &= found;
        }
        CHECK(same, "every parameter read back exactly, with its source");
        CHECK(mst_case_n_connections(r) == 246, "the rebuilt case has the 246 expanded connections");
        double j1[3], j2[3];
        CHECK(mst_case_jig(c, j1) && mst_case_jig(r, j2) && j1[0] == j2[0] && j1[1] == j2[1] && j1[2] == j2[2],
              "same jig twist");
    }
    mst_case_free(&r);
    if (root) mst_rmtree(root);
    free(root);
    free(cd);
    free(fd);

    /* an edited parameter reaches the case; broken archives are refused */
    char edited[2048];
    snprintf(edited, sizeof edited, "%s/edited.ssp", work);
    if (trim_ssv) {
        char *at = strstr(trim_ssv, "name=\"g\"");
        char *v = at ? strstr(at, "value=\"") : NULL;
        if (v) {
            size_t pre = (size_t)(v + 7 - trim_ssv);
            const char *post = strchr(v + 7, '"');
            char *t = malloc(strlen(trim_ssv) + 64);
            snprintf(t, strlen(trim_ssv) + 64, "%.*s9.81%s", (int)pre, trim_ssv, post);
            remove(edited);
            CHECK(rezip(tree, edited, "resources/trim.ssv", t) == 0, "edited archive written");
            /* the FMUs are not needed to rebuild the case */
            root = mst_ssp_unpack(edited, &cd, &fd, err, sizeof err);
            r = root ? mst_case_load(cd, err, sizeof err) : NULL;
            double g = 0;
            for (size_t k = 0; r && k < mst_case_n_params(r); ++k)
                if (!strcmp(mst_case_param_at(r, k)->name, "g")) g = mst_case_param_at(r, k)->value;
            CHECK(g == 9.81, "a value edited in an .ssv reaches the rebuilt case exactly");
            mst_case_free(&r);
            if (root) mst_rmtree(root);
            free(root);
            free(cd);
            free(fd);
            snprintf(t, strlen(trim_ssv) + 64, "%.*s9.8x1%s", (int)pre, trim_ssv, post);
            remove(edited);
            rezip(tree, edited, "resources/trim.ssv", t);
            expect_refused(edited, "trim.ssv", "a non-number in an .ssv is refused naming the file");
            free(t);
        }
    }
    remove(edited);
    rezip(tree, edited, "SystemStructure.ssd", "<?xml version=\"1.0\"?><system/>");
    expect_refused(edited, "ssd:SystemStructureDescription", "an .ssd that is not SSP is refused");
    remove(edited);
    rezip(tree, edited, "SystemStructure.ssd",
          "<?xml version=\"1.0\"?><!DOCTYPE x [<!ENTITY a \"aaaa\">]><x>&a;</x>");
    expect_refused(edited, "document type", "a DTD in the .ssd is refused");
    remove(edited);
    rezip(tree, edited, "resources/aerocosim/case.json", NULL);
    expect_refused(edited, "case.json", "an archive without the master's case.json is refused");
    snprintf(p, sizeof p, "%s/resources/aero.ssv", tree);
    char *aero_ssv = test_read_file(p);
    char *jv = aero_ssv ? strstr(aero_ssv, "name=\"jig_twist[1]\"") : NULL;
    jv = jv ? strstr(jv, "value=\"") : NULL;
    if (jv) {
        size_t pre = (size_t)(jv + 7 - aero_ssv);
        const char *post = strchr(jv + 7, '"');
        char *t = malloc(strlen(aero_ssv) + 64);
        snprintf(t, strlen(aero_ssv) + 64, "%.*s0.01%s", (int)pre, aero_ssv, post);
        remove(edited);
        rezip(tree, edited, "resources/aero.ssv", t);
        expect_refused(edited, "jig_twist[1]", "a jig in the .ssv that disagrees with jig.json is refused");
        free(t);
    }
    CHECK(jv != NULL, "aero.ssv carries the jig twist");
    free(aero_ssv);
    free(ssd);
    free(trim_ssv);
    mst_rmtree(tree);
    free(tree);

    if (full && c) { /* loads on the folder and on the archive: byte-identical results */
        char o1[2048], o2[2048];
        snprintf(o1, sizeof o1, "%s/loads-folder", work);
        snprintf(o2, sizeof o2, "%s/loads-ssp", work);
        CHECK(run_cmd(mst_cmd_loads, "loads", case_dir, "--out", o1, "--fmu-dir", fmu_dir) == 0, "loads on the folder");
        /* in a child process: the unpacked archive is removed at its exit (atexit), checked below */
        fflush(NULL);
        pid_t pid = fork();
        if (pid == 0) exit(run_cmd(mst_cmd_loads, "loads", ssp, "--out", o2, NULL, NULL));
        int status = -1;
        waitpid(pid, &status, 0);
        CHECK(pid > 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0, "loads on the .ssp");
        same_tree(o1, o2);
    }
    mst_case_free(&c);
    CHECK(n_entries(tmpd, 0) == 0, "no temporary folder left behind");
    return test_summary();
}
