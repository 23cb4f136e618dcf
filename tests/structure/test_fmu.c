/* test_fmu.c: Structure.fmu through the master's importer.
 *
 * Checks: outputs equal the core's for the same inputs (same code: bit for bit); directional derivatives of
 * a sample of outputs (station motions, mass, patch criteria, KS, tip) w.r.t. a sample of inputs of every
 * kind match central differences through fmi2SetReal/fmi2GetReal (random seeds, step 1e-5 relative:
 * truncation and round-off ~1e-9, tolerance 1e-6 of each output's max over the trials); pairs the model structure declares
 * independent have exactly zero derivative; FMU state get/set and serialise/deserialise reproduce the
 * outputs bit for bit; an input outside its bounds is refused with fmi2Error.
 *
 * Usage: test_structure_fmu <path to Structure.fmu>
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fem_a320.h"
#include "mst_fmu.h"
#include "test_util.h"

static int n_errors_logged = 0;

static void log_cb(void *user, const char *instance, int status, const char *category, const char *message)
{
    (void)user;
    (void)instance;
    (void)category;
    (void)message;
    if (status >= 3) ++n_errors_logged;
}

static unsigned vr_of(mst_fmu *f, const char *name)
{
    unsigned vr = 0;
    mst_type t;
    CHECK(mst_fmu_vr(f, name, &vr, &t) == 0 && t == MST_REAL, name);
    return vr;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        printf("usage: %s Structure.fmu\n", argv[0]);
        return 2;
    }
    char err[512], name[64];
    mst_callbacks cb = {log_cb, NULL, 0};
    mst_fmu *f = mst_fmu_load(argv[1], &cb, err, sizeof err);
    CHECK(f != NULL, err);
    if (!f) return test_summary();
    CHECK(mst_fmu_instantiate(f, "structure") == 0, "instantiate");
    CHECK(mst_fmu_setup(f, 0.0, 0, 0.0) == 0, "setup");
    CHECK(mst_fmu_enter_init(f) == 0, "enter init");
    CHECK(mst_fmu_exit_init(f) == 0, "exit init");

    /* Inputs: initial design (the start values), 2.5 g elliptic load, nz 2.5, fuel 4,000 kg. */
    unsigned vx[FEM_NX], vl[FEM_N_DOF], vd[FEM_N_DOF], vc[FEM_NC];
    for (int k = 0; k < FEM_NX; ++k) {
        snprintf(name, sizeof name, "x[%d]", k);
        vx[k] = vr_of(f, name);
    }
    static const char *const cf[6] = {"fx", "fy", "fz", "mx", "my", "mz"}, *const cu[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
    for (int i = 0; i < FEM_N_NODE; ++i)
        for (int c = 0; c < 6; ++c) {
            snprintf(name, sizeof name, "load[%d].%s", i, cf[c]);
            vl[6 * i + c] = vr_of(f, name);
            snprintf(name, sizeof name, "disp[%d].%s", i, cu[c]);
            vd[6 * i + c] = vr_of(f, name);
        }
    for (int e = 0; e < FEM_N_ELEM; ++e) {
        for (int w = 0; w < FEM_N_WALL; ++w) {
            snprintf(name, sizeof name, "g_stress[%d,%d]", e, w);
            vc[e * FEM_N_WALL + w] = vr_of(f, name);
        }
        for (int p = 0; p < FEM_N_SKIN; ++p) {
            snprintf(name, sizeof name, "g_panel[%d,%d]", e, p);
            vc[FEM_NC_VM + e * FEM_N_SKIN + p] = vr_of(f, name);
            snprintf(name, sizeof name, "g_stringer[%d,%d]", e, p);
            vc[FEM_NC_VM + FEM_NC_PANEL + e * FEM_N_SKIN + p] = vr_of(f, name);
        }
    }
    const unsigned v_nz = vr_of(f, "nz"), v_fuel = vr_of(f, "fuel_wing"), v_mass = vr_of(f, "mass");
    const unsigned v_ks = vr_of(f, "ks_stress"), v_tip = vr_of(f, "tip_deflection"), v_tw = vr_of(f, "tip_twist");

    double x[FEM_NX], load[FEM_N_DOF];
    CHECK(mst_fmu_get_real(f, vx, FEM_NX, x) == 0, "get x start values");
    double xref[FEM_NX];
    CHECK(fem_a320_initial_design(xref, err, sizeof err) == 0, err);
    int same = 1;
    for (int k = 0; k < FEM_NX; ++k) same &= x[k] == xref[k];
    CHECK(same, "start values are the initial design");
    pf_aircraft ac;
    pf_a320(&ac);
    fem_a320_elliptic_load(&ac.wing, 2.5, FEM_A320_MTOW, load);
    const double nz = 2.5, fuel = 4000.0;
    CHECK(mst_fmu_set_real(f, vl, FEM_N_DOF, load) == 0, "set loads");
    CHECK(mst_fmu_set_real(f, &v_nz, 1, &nz) == 0, "set nz");
    CHECK(mst_fmu_set_real(f, &v_fuel, 1, &fuel) == 0, "set fuel");

    /* Outputs equal the core's. */
    fem_wing_def def;
    fem_a320_def(&def);
    fem_wing *w = fem_wing_create(&def, err, sizeof err);
    fem_result r;
    CHECK(w && fem_wing_set_design(w, x, err, sizeof err) == 0, err);
    CHECK(fem_wing_analyse(w, load, nz, fuel, &r, err, sizeof err) == 0, err);
    double disp[FEM_N_DOF], crit[FEM_NC], mass, ks, tip, tw;
    CHECK(mst_fmu_get_real(f, vd, FEM_N_DOF, disp) == 0, "get disp");
    CHECK(mst_fmu_get_real(f, vc, FEM_NC, crit) == 0, "get criteria");
    mst_fmu_get_real(f, &v_mass, 1, &mass);
    mst_fmu_get_real(f, &v_ks, 1, &ks);
    mst_fmu_get_real(f, &v_tip, 1, &tip);
    mst_fmu_get_real(f, &v_tw, 1, &tw);
    same = mass == r.mass && ks == r.ks[0] && tip == r.tip_defl && tw == r.tip_twist;
    for (int k = 0; k < FEM_N_DOF; ++k) same &= disp[k] == r.u[k];
    for (int k = 0; k < FEM_NC; ++k) same &= crit[k] == r.crit[k];
    CHECK(same, "FMU outputs equal the core's bit for bit");
    printf("through the FMU at 2.5 g: mass %.1f kg, tip %.3f m, twist %.3f deg, ks_stress %.4f\n", mass, tip,
           tw * 180 / M_PI, ks);
    fem_wing_free(&w);

    /* Directional derivatives vs central differences. */
    enum { NK = 8, NU = 9 };
    const unsigned known[NK] = {vx[3], vx[FEM_NX_SKIN + 9], vx[FEM_NX_SKIN + FEM_NX_SPAR + 40], vl[6 * 7 + 2],
                                vl[6 * 12 + 4], vl[6 * 3 + 0], v_nz, v_fuel};
    const unsigned unknown[NU] = {vd[6 * 19 + 2], vd[6 * 10 + 4], v_mass, vc[5 * FEM_N_WALL + 0],
                                  vc[FEM_NC_VM + 2 * FEM_N_SKIN + 3], vc[FEM_NC_VM + FEM_NC_PANEL + 0], v_ks, v_tip, v_tw};
    unsigned long long seed = 777;
    double an_all[3][NU], fd_all[3][NU];
    for (int trial = 0; trial < 3; ++trial) {
        double dv[NK], base[NK], an[NU], p[NU], m[NU];
        CHECK(mst_fmu_get_real(f, known, NK, base) == 0, "get knowns");
        for (int j = 0; j < NK; ++j) dv[j] = (j < 3 ? base[j] : (j < 6 ? 2e4 : (j == 6 ? 1.0 : 1000.0))) * test_rand(&seed);
        CHECK(mst_fmu_dirder(f, unknown, NU, known, NK, dv, an) == 0, "directional derivative");
        const double h = 1e-5;
        double v[NK];
        for (int j = 0; j < NK; ++j) v[j] = base[j] + h * dv[j];
        mst_fmu_set_real(f, known, NK, v);
        mst_fmu_get_real(f, unknown, NU, p);
        for (int j = 0; j < NK; ++j) v[j] = base[j] - h * dv[j];
        mst_fmu_set_real(f, known, NK, v);
        mst_fmu_get_real(f, unknown, NU, m);
        mst_fmu_set_real(f, known, NK, base);
        for (int i = 0; i < NU; ++i) {
            an_all[trial][i] = an[i];
            fd_all[trial][i] = (p[i] - m[i]) / (2 * h);
        }
    }
    /* Per output, relative to the largest derivative over the trials (max norm, as in structure.sensitivity). */
    for (int i = 0; i < NU; ++i) {
        double scale = 0.0;
        for (int t = 0; t < 3; ++t) scale = fmax(scale, fabs(fd_all[t][i]));
        CHECK(scale > 0.0, "output has a nonzero derivative");
        for (int t = 0; t < 3; ++t) {
            snprintf(name, sizeof name, "dirder vs central difference, output %d trial %d", i, t);
            CHECK_REL(an_all[t][i], fd_all[t][i], 1e-6, scale, name);
        }
    }
    /* Declared-independent pairs have exactly zero derivative: disp[0], load[0], and criteria of an element
     * w.r.t. inboard design and inboard loads. */
    {
        const unsigned kn[3] = {vl[0 + 2], vx[2 * FEM_N_SKIN], vl[6 * 4 + 2]};
        const unsigned un[3] = {vd[2], vc[9 * FEM_N_WALL + 1], vc[FEM_NC_VM + 9 * FEM_N_SKIN]};
        const double dv[3] = {1e4, 1e-3, 1e4};
        double out[3];
        CHECK(mst_fmu_dirder(f, un, 3, kn, 3, dv, out) == 0, "dirder");
        for (int i = 0; i < 3; ++i) CHECK(out[i] == 0.0, "independent pair: exactly zero derivative");
    }

    /* FMU state round trip and serialisation. */
    mst_fmu_state *st = NULL, *st2 = NULL;
    CHECK(mst_fmu_get_state(f, &st) == 0, "get state");
    double before[FEM_N_DOF], after[FEM_N_DOF];
    mst_fmu_get_real(f, vd, FEM_N_DOF, before);
    const double x2 = x[20] * 1.3;
    CHECK(mst_fmu_set_real(f, &vx[20], 1, &x2) == 0, "change a design variable");
    mst_fmu_get_real(f, vd, FEM_N_DOF, after);
    CHECK(after[6 * 19 + 2] != before[6 * 19 + 2], "design change moves the tip");
    unsigned char *bytes = NULL;
    size_t nb = 0;
    CHECK(mst_fmu_serialize_state(f, st, &bytes, &nb) == 0, "serialise");
    CHECK(mst_fmu_set_state(f, st) == 0, "set state");
    mst_fmu_get_real(f, vd, FEM_N_DOF, after);
    CHECK(memcmp(before, after, sizeof before) == 0, "state restored: outputs bit for bit");
    mst_fmu_set_real(f, &vx[20], 1, &x2);
    CHECK(mst_fmu_deserialize_state(f, bytes, nb, &st2) == 0, "deserialise");
    CHECK(mst_fmu_set_state(f, st2) == 0, "set deserialised state");
    mst_fmu_get_real(f, vd, FEM_N_DOF, after);
    CHECK(memcmp(before, after, sizeof before) == 0, "deserialised state: outputs bit for bit");
    free(bytes);
    mst_fmu_free_state(f, &st);
    mst_fmu_free_state(f, &st2);

    /* Bounds enforced. */
    const double bad = 0.5;
    const int before_err = n_errors_logged;
    CHECK(mst_fmu_set_real(f, &vx[0], 1, &bad) >= 3, "x above its bound refused");
    CHECK(n_errors_logged > before_err, "and reported");
    mst_fmu_free(&f);
    return test_summary();
}
