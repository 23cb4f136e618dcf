/* mst_cmd_jig.c: `aerocosim jig <case>`: the jig twist that makes the 1 g cruise shape equal the target.
 *
 * Equations. The aero unit's wing twist is linear in y between the centreline, kink and tip sections
 * (A320.md); the jig twist j(y) is what the unstressed wing is built with. Under the 1 g loads of the jig
 * state (case.json "jig_state": Mach 0.78, FL350, mid-cruise mass, trimmed and aeroelastic) the section
 * at station i turns by ry_i, the station rotation about body y: the incidence change of a streamwise
 * section, i.e. the torsion about the swept box axis plus the bending-induced wash-out of a swept wing (the
 * aero unit turns its rigid chordwise strips by the station rotation, so ry is exactly what it sees).
 * Target: j(y_i) + ry_i = t(y_i), t the cruise-shape twist. Three parameters cannot match 20 stations: the
 * jig matches the target exactly at the side of body (where the clamped box does not turn, ry_0 = 0), the
 * kink and the tip,
 *     j_kink = t(y_kink) - ry_kink,   j_tip = t(y_tip) - ry_tip,
 *     j_centre from the straight line through (y_sob, t(y_sob)) and (y_kink, j_kink),
 * and the command reports the mismatch at the other stations. The deformation depends on the jig (the
 * span load moves), so this is a fixed point j <- F(j), iterated until the jig changes by less than
 * 1e-8 rad (each step re-trims the aeroelastic point); it contracts by about 0.1 per step (a320: 8 steps
 * from the cruise-shape twist) because the twist change is a small fraction of the load change.
 * Output: <case>/jig.json (an mst_result_file: a temporary file renamed over it), which mst_system_open
 * applies to aero.jig_twist[*]; with --out DIR, DIR/jig.json in a result folder (mst_result_dir) instead,
 * and the case is left alone. A per-station table on stdout.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mst_cmd_common.h"
#include "mst_commands.h"
#include "mst_point.h"
#include "mst_result_dir.h"
#include "planform.h"

#define MST_DEG (180.0 / M_PI)
#define MST_JIG_TOL 1e-8   /* rad: jig change at which the fixed point stops */
#define MST_JIG_MAX_IT 20

void mst_cmd_jig_help(void)
{
    printf("usage: aerocosim jig <case dir> [--out DIR] [--fmu-dir DIR] [--design FILE] [--verbose]\n"
           "  Sets the jig twist so that the trimmed aeroelastic 1 g shape at the case's jig_state equals the\n"
           "  target cruise twist at the side of body, kink and tip; writes <case dir>/jig.json, or with\n"
           "  --out DIR the result folder DIR/jig.json (the case is then not changed).\n"
           "  --design FILE: the wing design (design.json) instead of the FMU's.\n");
}

/* the target at y, linear between the three defining sections */
static double mst_lin3(const double ys[3], const double v[3], double y)
{
    if (y <= ys[1]) return v[0] + (v[1] - v[0]) * (y - ys[0]) / (ys[1] - ys[0]);
    return v[1] + (v[2] - v[1]) * (y - ys[1]) / (ys[2] - ys[1]);
}

static int mst_set_jig(mst_fmu *aero, const double j[3])
{
    char name[32];
    for (int k = 0; k < 3; ++k) {
        snprintf(name, sizeof name, "jig_twist[%d]", k);
        if (mst_fmu_set_by_name(aero, name, j[k]) >= 3) return -1;
    }
    return 0;
}

int mst_cmd_jig(int argc, char **argv)
{
    mst_cmd_opts o;
    if (mst_cmd_parse(argc, argv, &o, mst_cmd_jig_help)) return 2;
    char err[4096] = "", out_path[4400];
    mst_result_dir *result = NULL;
    mst_result_file *rf = NULL;
    /* --out is claimed before any work (the FMUs are not even opened): a refused folder costs nothing */
    if (o.out_dir) {
        result = mst_result_begin(o.out_dir, o.case_dir, "jig", err, sizeof err);
        if (result && mst_result_file_path(result, "jig.json", out_path, sizeof out_path)) {
            snprintf(err, sizeof err, "jig: output path too long: %s", o.out_dir);
            mst_result_abort(&result);
        }
        if (!result) {
            fprintf(stderr, "aerocosim %s\n", err);
            return 1;
        }
    }
    mst_case *c = NULL;
    mst_system *s = NULL;
    if (mst_cmd_open(&o, &c, &s)) {
        mst_result_abort(&result);
        return 1;
    }
    int rc = 1;
    mst_jig_state js;
    if (mst_case_jig_state(c, &js) || !mst_case_jig_file(c)) {
        fprintf(stderr, "aerocosim jig: %s: needs \"jig_state\" and \"jig\" entries\n", mst_case_file(c));
        goto out;
    }
    if (!o.out_dir)
        snprintf(out_path, sizeof out_path, "%s", mst_case_jig_file(c));
    rf = mst_result_file_begin(out_path, NULL, err, sizeof err);
    if (!rf) {
        fprintf(stderr, "aerocosim jig: %s\n", err);
        goto out;
    }
    mst_fmu *aero = mst_system_unit(s, MST_ROLE_AERO);
    pf_aircraft ac;
    pf_a320(&ac);
    pf_stations sta;
    pf_wing_stations(&ac.wing, &sta);
    const double ys[3] = {ac.wing.sec[0].y, ac.wing.sec[1].y, ac.wing.sec[2].y};
    const double y_sob = sta.p[0][1], y_k = sta.p[PF_ST_KINK][1], y_t = sta.p[PF_N_ST - 1][1];
    double j[3], ry[PF_N_ST];
    char name[32];
    for (int k = 0; k < 3; ++k) {
        snprintf(name, sizeof name, "jig_twist[%d]", k);
        if (mst_fmu_get_by_name(aero, name, &j[k]) >= 3) goto out;
    }
    mst_point_settings set;
    mst_point_settings_from_case(c, &set);
    mst_point_in in = {.mach = js.mach, .altitude = js.altitude, .gamma = 0, .accel = 0, .nz = 1.0,
                       .payload = js.payload, .fuel = js.fuel, .thrust = 0, .thrust_from_trim = 1};
    mst_point_out pt;
    int it = 0;
    double change = INFINITY;
    for (it = 1; it <= MST_JIG_MAX_IT; ++it) {
        if (mst_set_jig(aero, j) || mst_point_trim(s, &in, &set, &pt, err, sizeof err)) {
            fprintf(stderr, "aerocosim jig: iteration %d: %s\n", it, err[0] ? err : "setting the jig twist failed");
            goto out;
        }
        for (int i = 0; i < PF_N_ST; ++i) {
            snprintf(name, sizeof name, "disp[%d].ry", i);
            if (mst_fmu_get_by_name(aero, name, &ry[i]) >= 3) goto out;
        }
        double jn[3];
        const double t_sob = mst_lin3(ys, js.target, y_sob);
        jn[1] = mst_lin3(ys, js.target, y_k) - ry[PF_ST_KINK];
        jn[2] = mst_lin3(ys, js.target, y_t) - ry[PF_N_ST - 1];
        /* the jig line through (y_sob, t_sob - ry_0) and (y_kink, jn[1]), extended to the centreline */
        const double j_sob = t_sob - ry[0];
        jn[0] = j_sob + (jn[1] - j_sob) * (ys[0] - y_sob) / (y_k - y_sob);
        change = 0;
        for (int k = 0; k < 3; ++k) change = fmax(change, fabs(jn[k] - j[k]));
        fprintf(stderr, "jig iteration %d: alpha %.4f deg, tip ry %.4f deg, jig (%.4f, %.4f, %.4f) deg, change %.2e deg\n",
                it, pt.alpha * MST_DEG, ry[PF_N_ST - 1] * MST_DEG, jn[0] * MST_DEG, jn[1] * MST_DEG, jn[2] * MST_DEG,
                change * MST_DEG);
        const int done = change < MST_JIG_TOL;
        if (!done) memcpy(j, jn, sizeof j);
        if (done) break;
    }
    if (change >= MST_JIG_TOL) {
        fprintf(stderr, "aerocosim jig: the jig twist did not settle in %d iterations (last change %.3g deg)\n",
                MST_JIG_MAX_IT, change * MST_DEG);
        goto out;
    }
    /* j is the jig of the last trim: the shape below is the deformed shape that jig produces */
    double mismatch = 0;
    printf("%3s %8s %10s %10s %10s %10s %10s\n", "st", "y (m)", "target", "jig", "ry", "deformed", "mismatch");
    for (int i = 0; i < PF_N_ST; ++i) {
        const double y = sta.p[i][1], t = mst_lin3(ys, js.target, y), jj = mst_lin3(ys, j, y);
        mismatch = fmax(mismatch, fabs(jj + ry[i] - t));
        printf("%3d %8.3f %10.4f %10.4f %10.4f %10.4f %10.4f\n", i, y, t * MST_DEG, jj * MST_DEG, ry[i] * MST_DEG,
               (jj + ry[i]) * MST_DEG, (jj + ry[i] - t) * MST_DEG);
    }
    printf("jig twist (centreline, kink, tip): %.4f %.4f %.4f deg; %d iterations; max mismatch %.4f deg "
           "(between the matched stations); trimmed alpha %.4f deg, delta_e %.4f deg\n",
           j[0] * MST_DEG, j[1] * MST_DEG, j[2] * MST_DEG, it, mismatch * MST_DEG, pt.alpha * MST_DEG,
           pt.delta_e * MST_DEG);
    FILE *f = mst_result_file_stream(rf);
    fprintf(f,
            "{\n  \"_doc\": \"Written by 'aerocosim jig' (master/coupled/mst_cmd_jig.c): jig twist of the wing's defining "
            "sections (centreline, kink, tip) such that the trimmed aeroelastic 1 g shape of the initial design at "
            "jig_state (case.json) equals the target cruise twist at the side of body, kink and tip; the deformation "
            "twist is the station rotation about body y. Fixed for all later designs.\",\n"
            "  \"jig_twist_deg\": [%.10f, %.10f, %.10f],\n  \"target_twist_deg\": [%.10g, %.10g, %.10g],\n"
            "  \"iterations\": %d,\n  \"mismatch_max_deg\": %.6f,\n"
            "  \"state\": {\"mach\": %.4g, \"altitude_m\": %.2f, \"payload_kg\": %.1f, \"fuel_kg\": %.1f, "
            "\"alpha_deg\": %.6f, \"delta_e_deg\": %.6f, \"tip_twist_deg\": %.6f, \"tip_deflection_m\": %.6f}\n}\n",
            j[0] * MST_DEG, j[1] * MST_DEG, j[2] * MST_DEG, js.target[0] * MST_DEG, js.target[1] * MST_DEG,
            js.target[2] * MST_DEG, it, mismatch * MST_DEG, js.mach, js.altitude, js.payload, js.fuel,
            pt.alpha * MST_DEG, pt.delta_e * MST_DEG, pt.tip_twist * MST_DEG, pt.tip_deflection);
    if (mst_result_file_commit(&rf, err, sizeof err) || (result && mst_result_commit(&result, err, sizeof err))) {
        fprintf(stderr, "aerocosim jig: %s\n", err);
        goto out;
    }
    printf("wrote %s%s\n", o.out_dir ? o.out_dir : mst_case_jig_file(c), o.out_dir ? "/jig.json" : "");
    rc = 0;
out:
    mst_result_file_abort(&rf);
    mst_result_abort(&result);
    mst_system_close(&s);
    mst_case_free(&c);
    return rc;
}
