/* test_commands.c: `aerocosim loads` and `aerocosim jig` on a copy of the a320 case (coupled.loads,
 * coupled.jig), checked on their written results against independent relations:
 *  loads: ten rows; lift = nz m g - T sin(alpha + tilt) per case (the trim tolerance, 1e-8 of m g, plus
 *    9-digit printing); each summary maximum equals the maximum of that case's column in criteria.csv (6
 *    printed digits); every KS aggregate >= the largest patch value of its kind (KS is an upper bound of the
 *    max); the summary tip deflection is station 19's uz in stations_<id>.csv; the SVG files are complete;
 *    a failing run (a load case beyond the lattice's range) leaves the previous results untouched and no
 *    temporary directory behind.
 *  jig: after `aerocosim jig`, a fresh system (which reads jig.json) trimmed at the jig state deforms into
 *    the target twist at the side of body, kink and tip (1e-7 rad: the jig iteration stops at a 1e-8 rad
 *    change and contracts by about 0.1 per step); the committed cases/a320/jig.json equals a fresh run
 *    (1e-6 deg: it must be regenerated when the units' initial design changes).
 * Usage: test_commands <a320 case dir> <fmu dir> <work dir> loads|jig
 */
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "mst_case.h"
#include "mst_commands.h"
#include "mst_point.h"
#include "mst_system.h"
#include "planform.h"
#include "test_util.h"

static void put(const char *dir, const char *name, const char *text)
{
    char p[2048];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    FILE *f = fopen(p, "wb");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

/* copies case.json, load_cases.json, mission.json (not jig.json) into dir; lc_edit replaces in load cases */
static int copy_case(const char *src, const char *dir, const char *lc_from, const char *lc_to)
{
    static const char *const files[] = {"case.json", "load_cases.json", "mission.json"};
    mkdir(dir, 0755);
    char p[1024];
    snprintf(p, sizeof p, "%s/jig.json", dir);
    remove(p);
    for (int i = 0; i < 3; ++i) {
        snprintf(p, sizeof p, "%s/%s", src, files[i]);
        char *t = test_read_file(p);
        if (!t) return -1;
        if (i == 1 && lc_from) {
            char *at = strstr(t, lc_from);
            if (!at) return free(t), -1;
            size_t n = strlen(t) + strlen(lc_to) + 1;
            char *u = malloc(n);
            snprintf(u, n, "%.*s%s%s", (int)(at - t), t, lc_to, at + strlen(lc_from));
            free(t);
            t = u;
        }
        put(dir, files[i], t);
        free(t);
    }
    return 0;
}

/* column index of a CSV header name */
static int col(const char *header, const char *name)
{
    char buf[4096];
    snprintf(buf, sizeof buf, "%s", header);
    int k = 0;
    for (char *tok = strtok(buf, ",\n"); tok; tok = strtok(NULL, ",\n"), ++k)
        if (strcmp(tok, name) == 0) return k;
    return -1;
}

static double field(const char *line, int k)
{
    const char *p = line;
    for (int i = 0; i < k && p; ++i) {
        p = strchr(p, ',');
        if (p) ++p;
    }
    return p ? atof(p) : NAN;
}

static int svg_complete(const char *path)
{
    char *t = test_read_file(path);
    int ok = t && strncmp(t, "<svg", 4) == 0 && strstr(t, "</svg>\n") && strstr(t, "polyline");
    free(t);
    return ok;
}

static void quiet(void *u, const char *i, int st, const char *c, const char *m)
{
    (void)u;
    (void)c;
    if (st >= 3) fprintf(stderr, "[%s] %s\n", i, m);
}

static void test_loads(const char *src, const char *fmu, const char *work)
{
    char dir[1024], out[1100], p[2048];
    snprintf(dir, sizeof dir, "%s/loads_case", work);
    snprintf(out, sizeof out, "%s/loads_out", work);
    CHECK(copy_case(src, dir, NULL, NULL) == 0, "copy the a320 case");
    /* with the case's jig twist: the feasibility of the initial design is a property of the jig shape */
    snprintf(p, sizeof p, "%s/jig.json", src);
    char *jig = test_read_file(p);
    CHECK(jig != NULL, "the a320 case has its jig.json");
    if (jig) put(dir, "jig.json", jig);
    free(jig);
    char *argv[] = {"loads", dir, "--out", out, "--fmu-dir", (char *)fmu, NULL};
    CHECK(mst_cmd_loads(6, argv) == 0, "aerocosim loads succeeds");
    snprintf(p, sizeof p, "%s/summary.csv", out);
    char *sum = test_read_file(p);
    CHECK(sum != NULL, "summary.csv written");
    if (!sum) return;
    snprintf(p, sizeof p, "%s/criteria.csv", out);
    char *crit = test_read_file(p);
    CHECK(crit != NULL, "criteria.csv written");
    /* tilt and g from the trim unit */
    char err[2048];
    double tilt = NAN, g = NAN;
    mst_case *c = mst_case_load(dir, err, sizeof err);
    mst_callbacks cb = {quiet, NULL, 0};
    mst_system *s = c ? mst_system_open(c, fmu, &cb, err, sizeof err) : NULL;
    CHECK(s != NULL, err);
    if (s) {
        mst_fmu_get_by_name(mst_system_unit(s, MST_ROLE_TRIM), "tilt", &tilt);
        mst_fmu_get_by_name(mst_system_unit(s, MST_ROLE_TRIM), "g", &g);
    }
    mst_system_close(&s);
    mst_case_free(&c);
    const char *hdr = sum;
    const int c_id = col(hdr, "id"), c_nz = col(hdr, "nz"), c_a = col(hdr, "alpha_deg"), c_L = col(hdr, "lift_N"),
              c_T = col(hdr, "thrust_N"), c_m = col(hdr, "m_total_kg"), c_tip = col(hdr, "tip_deflection_m");
    const int c_max[3] = {col(hdr, "max_g_stress"), col(hdr, "max_g_panel"), col(hdr, "max_g_stringer")};
    const int c_ks[3] = {col(hdr, "ks_stress"), col(hdr, "ks_panel"), col(hdr, "ks_stringer")};
    CHECK(c_id == 0 && c_L > 0 && c_T > 0 && c_max[2] > 0 && c_ks[2] > 0 && c_tip > 0, "summary columns");
    static const char *const kinds[3] = {"\"g_stress[", "\"g_panel[", "\"g_stringer["};
    int rows = 0;
    for (const char *line = strchr(sum, '\n'); line && line[1]; line = strchr(line, '\n')) {
        ++line;
        ++rows;
        char id[16];
        sscanf(line, "%15[^,]", id);
        const double nz = field(line, c_nz), a = field(line, c_a) * M_PI / 180, L = field(line, c_L),
                     T = field(line, c_T), m = field(line, c_m);
        CHECK_REL(L, nz * m * g - T * sin(a + tilt), 3e-8, 1.0, id);
        /* per kind: the maximum of this case's column in criteria.csv */
        for (int k = 0; k < 3; ++k) {
            double mx = -INFINITY;
            for (const char *q = crit ? strchr(crit, '\n') : NULL; q && q[1]; q = strchr(q, '\n')) {
                ++q;
                if (strncmp(q, kinds[k], strlen(kinds[k])) == 0) {
                    /* the criterion name holds a comma: the case columns start after the closing quote */
                    const char *e = strchr(q + 1, '"');
                    mx = fmax(mx, field(e + 1, rows));
                }
            }
            CHECK_REL(field(line, c_max[k]), mx, 1e-5, 1e-6, "summary max = max over criteria.csv");
            CHECK(field(line, c_ks[k]) >= mx - 1e-6, "KS aggregate >= the largest patch value");
            /* SPEC.md: the initial design must be feasible in all ten load cases (every criterion <= 0). */
            CHECK(field(line, c_ks[k]) <= 0.0, "initial design feasible in this load case (KS <= 0)");
        }
        snprintf(p, sizeof p, "%s/stations_%s.csv", out, id);
        char *st = test_read_file(p);
        CHECK(st != NULL, "stations csv written");
        if (st) {
            const int c_uz = col(st, "uz_m");
            const char *last = st;
            for (const char *q = strchr(st, '\n'); q && q[1]; q = strchr(q, '\n')) last = ++q;
            CHECK_REL(field(last, c_uz), field(line, c_tip), 1e-8, 1e-6, "tip deflection = station 19 uz");
            free(st);
        }
    }
    CHECK(rows == 10, "ten load cases in summary.csv");
    snprintf(p, sizeof p, "%s/span_load.svg", out);
    CHECK(svg_complete(p), "span_load.svg complete");
    int n_def = 0;
    DIR *d = opendir(out);
    for (struct dirent *e; d && (e = readdir(d));) {
        if (strncmp(e->d_name, "deformed_", 9) == 0) {
            snprintf(p, sizeof p, "%s/%s", out, e->d_name);
            n_def += svg_complete(p);
        }
    }
    if (d) closedir(d);
    CHECK(n_def == 1, "one deformed-wing SVG");
    /* a failing run: LC10 replaced by a lift demand beyond the lattice's range */
    put(out, "marker.txt", "previous results\n");
    CHECK(copy_case(src, dir, "\"nz\": 2.508, \"fl\": 127, \"mach\": 0.780", "\"nz\": 6.0, \"fl\": 0, \"mach\": 0.2") == 0,
          "broken copy");
    CHECK(mst_cmd_loads(6, argv) == 1, "a load case beyond the lattice's range fails");
    snprintf(p, sizeof p, "%s/marker.txt", out);
    char *mk = test_read_file(p);
    CHECK(mk != NULL, "previous results untouched");
    free(mk);
    snprintf(p, sizeof p, "%s/summary.csv", out);
    char *sum2 = test_read_file(p);
    CHECK(sum2 && strcmp(sum2, sum) == 0, "previous summary.csv unchanged");
    free(sum2);
    int tmp_left = 0;
    d = opendir(work);
    for (struct dirent *e; d && (e = readdir(d));) tmp_left += strstr(e->d_name, ".tmp") != NULL;
    if (d) closedir(d);
    CHECK(tmp_left == 0, "no temporary directory left behind");
    free(sum);
    free(crit);
}

static void test_jig(const char *src, const char *fmu, const char *work)
{
    char dir[1024], err[4096];
    snprintf(dir, sizeof dir, "%s/jig_case", work);
    CHECK(copy_case(src, dir, NULL, NULL) == 0, "copy the a320 case");
    char *argv[] = {"jig", dir, "--fmu-dir", (char *)fmu, NULL};
    CHECK(mst_cmd_jig(4, argv) == 0, "aerocosim jig succeeds");
    mst_case *c = mst_case_load(dir, err, sizeof err);
    CHECK(c != NULL, err);
    if (!c) return;
    double jig[3], committed[3];
    CHECK(mst_case_jig(c, jig) == 1, "jig.json written and read");
    mst_jig_state js;
    CHECK(mst_case_jig_state(c, &js) == 0, "jig state");
    mst_callbacks cb = {quiet, NULL, 0};
    mst_system *s = mst_system_open(c, fmu, &cb, err, sizeof err);
    CHECK(s != NULL, err);
    if (s) {
        mst_fmu *aero = mst_system_unit(s, MST_ROLE_AERO);
        double jj;
        mst_fmu_get_by_name(aero, "jig_twist[2]", &jj);
        CHECK_REL(jj, jig[2], 1e-15, 1e-12, "mst_system_open applied jig.json to aero.jig_twist[2]");
        mst_point_settings set;
        mst_point_settings_from_case(c, &set);
        mst_point_in in = {.mach = js.mach, .altitude = js.altitude, .nz = 1.0, .payload = js.payload,
                           .fuel = js.fuel, .thrust_from_trim = 1};
        mst_point_out o;
        CHECK(mst_point_trim(s, &in, &set, &o, err, sizeof err) == 0, err);
        pf_aircraft ac;
        pf_a320(&ac);
        pf_stations sta;
        pf_wing_stations(&ac.wing, &sta);
        const int st_i[3] = {0, PF_ST_KINK, PF_N_ST - 1};
        for (int k = 0; k < 3; ++k) {
            const double y = sta.p[st_i[k]][1];
            /* linear between the defining sections (A320.md) */
            const int seg = y <= ac.wing.sec[1].y ? 0 : 1;
            const double f = (y - ac.wing.sec[seg].y) / (ac.wing.sec[seg + 1].y - ac.wing.sec[seg].y);
            const double t = js.target[seg] + f * (js.target[seg + 1] - js.target[seg]);
            const double jy = jig[seg] + f * (jig[seg + 1] - jig[seg]);
            char name[32];
            double ry;
            snprintf(name, sizeof name, "disp[%d].ry", st_i[k]);
            mst_fmu_get_by_name(aero, name, &ry);
            CHECK_ABS(jy + ry, t, 1e-7, "deformed 1 g twist = target at side of body / kink / tip");
        }
        mst_system_close(&s);
    }
    mst_case *a = mst_case_load(src, err, sizeof err);
    CHECK(a && mst_case_jig(a, committed) == 1, "committed jig.json");
    if (a)
        for (int k = 0; k < 3; ++k)
            CHECK_ABS(committed[k] * 180 / M_PI, jig[k] * 180 / M_PI, 1e-6,
                      "committed cases/a320/jig.json is current (else run aerocosim jig cases/a320)");
    mst_case_free(&a);
    mst_case_free(&c);
}

int main(int argc, char **argv)
{
    if (argc < 5) {
        fprintf(stderr, "usage: %s <case dir> <fmu dir> <work dir> loads|jig\n", argv[0]);
        return 2;
    }
    mkdir(argv[3], 0755);
    if (strcmp(argv[4], "loads") == 0) test_loads(argv[1], argv[2], argv[3]);
    if (strcmp(argv[4], "jig") == 0) test_jig(argv[1], argv[2], argv[3]);
    return test_summary();
}
