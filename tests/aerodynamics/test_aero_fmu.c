/* test_aero_fmu.c: Aerodynamics.fmu through the master's importer.
 *
 * Checks: (1) outputs equal the core's (vlm_model, same code and data: 1e-12 relative to each output
 * group's largest value, allowing only for differences in floating-point contraction between the two
 * builds); (2) fmi2GetDirectionalDerivative of every output for a random seed over all inputs (Mach
 * included) equals Richardson-extrapolated central differences through fmi2SetReal/fmi2GetReal (h = 0.1
 * in the scaled direction; 1e-6 relative, floor 1e-6 of the group's largest derivative; test_tangent.c
 * says why this difference scheme and tolerance);
 * (3) a station translation has zero derivative, as the ModelStructure declares; a single station
 * rotation seeded alone (answered from the unit's kept block of rotation tangents) equals the same seed
 * given with a second, zero-seeded input (the general tangent), 1e-12 of the largest, for every rotation
 * in reverse order and with seed 2.5 (the block is linear in the seed); (4) ModelStructure:
 * drag_friction depends on exactly mach and altitude, lift on the 5 flight inputs and the 60 station
 * rotations; (5) FMU state get/set and serialise/deserialise reproduce the outputs bit for bit;
 * (6) an input outside its range (mach 0.97) is refused with fmi2Error; (7) a new jig twist (parameter)
 * rebuilds the lattice: outputs equal the core's built with that twist; (8) fuselage parameters:
 * fuselage_cm0 = 0.02 raises Cm by exactly 0.02 (1e-12 absolute: two evaluations of the same lattice,
 * only round-off of Cm ~ 0.1 differs) and the pitching moment by q_inf S c 0.02, leaves lift unchanged and
 * keeps the Cm directional derivative equal to the one at Cm0 = 0 (Cm0 does not depend on the inputs: only
 * the moment's q_inf term changes); fuselage_length 40 m (not in memory mode: it rebuilds the lattice)
 * changes Cm by (slope(40 m) - slope(37.57 m)) alpha with the hand-computed Raymer eq. 16.25 slopes
 * (1e-10 absolute).
 * Usage: test_aero_fmu <path to Aerodynamics.fmu> [memory]
 * "memory" (the run under valgrind) skips (1) and the difference reference of (2), which only repeat
 * factorisations, and keeps one directional derivative with every input seeded (Mach included, so the
 * complex-step assembly runs) and every other call path.
 */
#include <stdlib.h>
#include <string.h>

#include "mst_fmu.h"
#include "test_util.h"
#include "vlm_model.h"

#define N_IN ((int)(sizeof(vlm_in) / sizeof(double)))
#define N_OUT ((int)(sizeof(vlm_out) / sizeof(double)))

static void log_cb(void *user, const char *instance, int status, const char *category, const char *message) {
    (void)user;
    (void)instance;
    (void)category;
    if (status >= 3 && getenv("AERO_TEST_LOG")) printf("log: %s\n", message);
}

static unsigned vin[N_IN], vout[N_OUT];

static int group_of(int j) {
    if (j < 6 * PF_N_ST)
        return j % 6;
    if (j >= N_OUT - PF_N_ST)
        return 100;
    return 10 + j;
}

static double group_max(const double *v, int j) {
    double m = 0.0;
    for (int k = 0; k < N_OUT; ++k)
        if (group_of(k) == group_of(j))
            m = fmax(m, fabs(v[k]));
    return m;
}

static int set_in(mst_fmu *f, const vlm_in *x) { return mst_fmu_set_real(f, vin, N_IN, (const double *)x); }

int main(int argc, char **argv) {
    if (argc < 2) {
        printf("usage: test_aero_fmu Aerodynamics.fmu [memory]\n");
        return 2;
    }
    const int quick = argc > 2 && strcmp(argv[2], "memory") == 0;
    mst_callbacks cb = {log_cb, NULL, 0};
    char err[512];
    mst_fmu *f = mst_fmu_load(argv[1], &cb, err, sizeof err);
    if (!f) {
        printf("load failed: %s\n", err);
        return 1;
    }
    /* value references by name, in the core's order */
    static const char *const sc_in[5] = {"mach", "altitude", "alpha", "delta_e", "q"};
    static const char *const dn[6] = {"ux", "uy", "uz", "rx", "ry", "rz"}, *const ln[6] = {"fx", "fy", "fz",
                                                                                           "mx", "my", "mz"};
    static const char *const sc_out[12] = {
        "lift", "drag", "drag_induced", "drag_induced_nearfield", "drag_friction", "drag_wave", "drag_viscous_lift", "pitching_moment", "CL",
        "CD", "Cm", "lift_htp"};
    char name[64];
    int found = 1;
    mst_type t;
    for (int i = 0; i < N_IN; ++i) {
        if (i < 5)
            snprintf(name, sizeof name, "%s", sc_in[i]);
        else
            snprintf(name, sizeof name, "disp[%d].%s", (i - 5) / 6, dn[(i - 5) % 6]);
        found &= mst_fmu_vr(f, name, &vin[i], &t) == 0;
    }
    for (int j = 0; j < N_OUT; ++j) {
        if (j < 6 * PF_N_ST)
            snprintf(name, sizeof name, "load[%d].%s", j / 6, ln[j % 6]);
        else if (j < 6 * PF_N_ST + 12)
            snprintf(name, sizeof name, "%s", sc_out[j - 6 * PF_N_ST]);
        else
            snprintf(name, sizeof name, "cl_c[%d]", j - 6 * PF_N_ST - 12);
        found &= mst_fmu_vr(f, name, &vout[j], &t) == 0;
    }
    CHECK(found, "every input and output found by name");
    CHECK(mst_fmu_instantiate(f, "aero") == 0, "instantiate");
    CHECK(mst_fmu_setup(f, 0.0, 0, 0.0) == 0, "setup");
    CHECK(mst_fmu_enter_init(f) == 0, "enter init");
    CHECK(mst_fmu_exit_init(f) == 0, "exit init");

    unsigned long long seed = 777;
    vlm_in x;
    memset(&x, 0, sizeof x);
    x.mach = 0.78;
    x.alt = 10668.0;
    x.alpha = 0.03;
    x.delta_e = -0.02;
    x.q = 0.02;
    for (int i = 0; i < PF_N_ST; ++i)
        for (int c = 0; c < 6; ++c)
            x.disp[i][c] = 0.01 * test_rand(&seed);
    CHECK(set_in(f, &x) == 0, "set inputs");
    double out[N_OUT];
    CHECK(mst_fmu_get_real(f, vout, N_OUT, out) == 0, "get outputs");

    /* (1) the core */
    if (!quick) {
        pf_aircraft ac;
        pf_a320(&ac);
        vlm_mesh mesh;
        vlm_mesh_default(&mesh);
        vlm_model m;
        if (vlm_model_init(&m, &ac, &mesh, err, sizeof err))
            return 1;
        vlm_out ref;
        CHECK(vlm_model_eval(&m, &x, &ref, err, sizeof err) == 0, "core evaluates");
        const double *pr = (const double *)&ref;
        int n_diff = 0;
        for (int j = 0; j < N_OUT; ++j)
            if (!(fabs(out[j] - pr[j]) <= 1e-12 * fmax(group_max(pr, j), 1e-300)))
                ++n_diff;
        CHECK(n_diff == 0, "FMU outputs equal the core's");
        vlm_model_free(&m);
    }

    /* (2) directional derivatives vs central differences through set/get */
    vlm_in d;
    double *pd = (double *)&d;
    const double scale[5] = {0.01, 100.0, 0.01, 0.01, 0.01};
    for (int i = 0; i < N_IN; ++i)
        pd[i] = (i < 5 ? scale[i] : 0.01) * test_rand(&seed);
    double dv[N_OUT], op[N_OUT], om[N_OUT];
    CHECK(mst_fmu_dirder(f, vout, N_OUT, vin, N_IN, pd, dv) == 0, "directional derivative");
    const double h = 0.1;
    vlm_in xp = x, xm = x;
    if (!quick) {
        double cdiff[2][N_OUT];
        for (int r = 0; r < 2; ++r) {
            const double hr = r == 0 ? h : 0.5 * h;
            for (int i = 0; i < N_IN; ++i) {
                ((double *)&xp)[i] = ((double *)&x)[i] + hr * pd[i];
                ((double *)&xm)[i] = ((double *)&x)[i] - hr * pd[i];
            }
            set_in(f, &xp);
            mst_fmu_get_real(f, vout, N_OUT, op);
            set_in(f, &xm);
            mst_fmu_get_real(f, vout, N_OUT, om);
            for (int j = 0; j < N_OUT; ++j)
                cdiff[r][j] = (op[j] - om[j]) / (2 * hr);
        }
        double fd[N_OUT], worst = 0.0;
        for (int j = 0; j < N_OUT; ++j)
            fd[j] = (4.0 * cdiff[1][j] - cdiff[0][j]) / 3.0;
        int n_bad = 0;
        for (int j = 0; j < N_OUT; ++j) {
            const double e = fabs(dv[j] - fd[j]) / fmax(fabs(fd[j]), fmax(1e-6 * group_max(fd, j), 1e-300));
            worst = fmax(worst, e);
            if (!(e <= 1e-6))
                ++n_bad;
        }
        printf("directional derivative vs central differences: worst relative error %.2e\n", worst);
        CHECK(n_bad == 0, "directional derivatives match central differences");
    } else
        for (int i = 0; i < N_IN; ++i) {
            ((double *)&xp)[i] = ((double *)&x)[i] + h * pd[i];
            ((double *)&xm)[i] = ((double *)&x)[i] - h * pd[i];
        }

    /* (3) translation: zero derivative */
    set_in(f, &x);
    const unsigned ktr = vin[5 + 6 * 10 + 2]; /* disp[10].uz */
    const double one = 1.0;
    CHECK(mst_fmu_dirder(f, vout, N_OUT, &ktr, 1, &one, dv) == 0, "derivative w.r.t. a translation");
    double mx = 0.0;
    for (int j = 0; j < N_OUT; ++j)
        mx = fmax(mx, fabs(dv[j]));
    CHECK_ABS(mx, 0.0, 0.0, "station translations do not change the aerodynamics");
    {
        double *dv1 = malloc(N_OUT * sizeof *dv1), *dv2 = malloc(N_OUT * sizeof *dv2), worst = 0.0;
        int ok = dv1 && dv2;
        for (int k = 3 * PF_N_ST - 1; ok && k >= 0; --k) {
            const unsigned kr[2] = {vin[5 + 6 * (k / 3) + 3 + k % 3], vin[2]};
            const double seed2[2] = {2.5, 0.0};
            ok = mst_fmu_dirder(f, vout, N_OUT, kr, 1, seed2, dv1) == 0 &&
                 mst_fmu_dirder(f, vout, N_OUT, kr, 2, seed2, dv2) == 0;
            double big = 0.0, diff = 0.0;
            for (int j = 0; ok && j < N_OUT; ++j) {
                big = fmax(big, fabs(dv2[j]));
                diff = fmax(diff, fabs(dv1[j] - dv2[j]));
            }
            worst = fmax(worst, diff / fmax(big, 1e-300));
        }
        printf("one rotation seeded alone vs with a second known: worst difference %.2e of the largest\n", worst);
        CHECK(ok && worst <= 1e-12, "a single-rotation seed (kept block) equals the general tangent");
        free(dv1);
        free(dv2);
    }

    /* (4) ModelStructure */
    const mst_md *md = mst_fmu_md(f);
    const long i_fr = mst_md_find(md, "drag_friction"), i_lift = mst_md_find(md, "lift");
    const long i_mach = mst_md_find(md, "mach"), i_alt = mst_md_find(md, "altitude");
    for (size_t k = 0; k < md->n_outputs; ++k) {
        const mst_unknown *u = &md->outputs[k];
        if ((long)u->index - 1 == i_fr) {
            CHECK(u->has_deps && u->n_deps == 2, "drag_friction has two dependencies");
            if (u->n_deps == 2)
                CHECK((long)u->deps[0] - 1 == i_mach && (long)u->deps[1] - 1 == i_alt, "friction: mach, altitude");
        }
        if ((long)u->index - 1 == i_lift) {
            CHECK(u->has_deps && u->n_deps == 5 + 3 * PF_N_ST, "lift: flight inputs and station rotations");
            int only_rot = 1;
            for (size_t q = 0; q < u->n_deps; ++q) {
                const char *nm = md->vars[u->deps[q] - 1].name;
                if (strstr(nm, "].u"))
                    only_rot = 0;
            }
            CHECK(only_rot, "lift does not depend on station translations");
        }
    }

    /* (5) state round trip */
    double o1[N_OUT], o2[N_OUT];
    mst_fmu_get_real(f, vout, N_OUT, o1);
    mst_fmu_state *st = NULL;
    CHECK(mst_fmu_get_state(f, &st) == 0, "get FMU state");
    set_in(f, &xp);
    mst_fmu_get_real(f, vout, N_OUT, o2);
    CHECK(o2[6 * PF_N_ST] != o1[6 * PF_N_ST], "outputs changed with the inputs");
    CHECK(mst_fmu_set_state(f, st) == 0, "set FMU state");
    mst_fmu_get_real(f, vout, N_OUT, o2);
    CHECK(memcmp(o1, o2, sizeof o1) == 0, "state round trip bit for bit");
    unsigned char *bytes = NULL;
    size_t nb = 0;
    CHECK(mst_fmu_serialize_state(f, st, &bytes, &nb) == 0, "serialise");
    mst_fmu_state *st2 = NULL;
    set_in(f, &xm);
    mst_fmu_get_real(f, vout, N_OUT, o2);
    CHECK(mst_fmu_deserialize_state(f, bytes, nb, &st2) == 0, "deserialise");
    CHECK(mst_fmu_set_state(f, st2) == 0, "set deserialised state");
    mst_fmu_get_real(f, vout, N_OUT, o2);
    CHECK(memcmp(o1, o2, sizeof o1) == 0, "serialised state round trip bit for bit");
    free(bytes);
    mst_fmu_free_state(f, &st);
    mst_fmu_free_state(f, &st2);


    /* (7) jig twist parameter: a new tip twist rebuilds the lattice; outputs equal the core's with it */
    if (!quick) {
        unsigned vtw;
        CHECK(mst_fmu_vr(f, "jig_twist[2]", &vtw, &t) == 0, "jig_twist[2] found");
        pf_aircraft ac;
        pf_a320(&ac);
        const double tw = ac.wing.sec[2].twist + 1.0 * M_PI / 180.0;
        CHECK(mst_fmu_set_real(f, &vtw, 1, &tw) == 0, "set the tip jig twist");
        set_in(f, &x);
        CHECK(mst_fmu_get_real(f, vout, N_OUT, o2) == 0, "outputs with the new twist");
        ac.wing.sec[2].twist = tw;
        vlm_mesh mesh;
        vlm_mesh_default(&mesh);
        vlm_model m;
        vlm_out ref;
        if (vlm_model_init(&m, &ac, &mesh, err, sizeof err) == 0 && vlm_model_eval(&m, &x, &ref, err, sizeof err) == 0) {
            const double *pr = (const double *)&ref;
            int nd = 0;
            for (int j = 0; j < N_OUT; ++j)
                if (!(fabs(o2[j] - pr[j]) <= 1e-12 * fmax(group_max(pr, j), 1e-300))) ++nd;
            CHECK(nd == 0, "outputs with a new jig twist equal the core's");
            CHECK(o2[6 * PF_N_ST] > o1[6 * PF_N_ST], "more tip incidence, more lift");
        } else
            CHECK(0, "core with the new twist");
        vlm_model_free(&m);
    }
    /* (8) fuselage parameters */
    {
        unsigned vcm0, vlf;
        CHECK(mst_fmu_vr(f, "fuselage_cm0", &vcm0, &t) == 0 && mst_fmu_vr(f, "fuselage_length", &vlf, &t) == 0,
              "fuselage parameters found");
        pf_aircraft ac;
        pf_a320(&ac);
        set_in(f, &x);
        double a0[N_OUT], a1[N_OUT], d0, d1;
        const int jcm = 6 * PF_N_ST + 10, jcl = 6 * PF_N_ST + 8, jm = 6 * PF_N_ST + 7, jl = 6 * PF_N_ST;
        CHECK(mst_fmu_get_real(f, vout, N_OUT, a0) == 0, "outputs at Cm0 0");
        const double one = 1.0, cm0 = 0.02, zero = 0.0;
        CHECK(mst_fmu_dirder(f, &vout[jcm], 1, &vin[2], 1, &one, &d0) == 0, "dCm/dalpha at Cm0 0");
        CHECK(mst_fmu_set_real(f, &vcm0, 1, &cm0) == 0, "set fuselage_cm0");
        CHECK(mst_fmu_get_real(f, vout, N_OUT, a1) == 0, "outputs at Cm0 0.02");
        CHECK(mst_fmu_dirder(f, &vout[jcm], 1, &vin[2], 1, &one, &d1) == 0, "dCm/dalpha at Cm0 0.02");
        const double qsc = a0[jl] / a0[jcl] * ac.c_ref; /* lift / CL = q_inf S; times c */
        CHECK_ABS(a1[jcm] - a0[jcm], cm0, 1e-12, "fuselage_cm0 adds to Cm");
        CHECK_REL(a1[jm] - a0[jm], qsc * cm0, 1e-9, 1.0, "fuselage_cm0 adds q S c Cm0 to the moment");
        CHECK(a1[jl] == a0[jl], "fuselage_cm0 leaves the lift");
        CHECK_REL(d1, d0, 1e-12, 1e-12, "dCm/dalpha independent of Cm0");
        CHECK(mst_fmu_set_real(f, &vcm0, 1, &zero) == 0, "reset fuselage_cm0");
        if (!quick) {
            const double lf = 40.0, lf0 = 37.57;
            const double x40 = (12.50 + 6.61 / 4.0) / lf, x37 = (12.50 + 6.61 / 4.0) / lf0;
            pf_aircraft pa;
            pf_a320(&pa); /* c: the planform's MAC */
            const double k = 3.95 * 3.95 / (122.41 * pa.c_ref) * 180 / M_PI; /* w_f^2 / (S c), per rad */
            const double s40 = (0.01 - 0.063 * x40 + 0.211 * x40 * x40) * k * lf;
            const double s37 = (0.01 - 0.063 * x37 + 0.211 * x37 * x37) * k * lf0;
            CHECK(mst_fmu_set_real(f, &vlf, 1, &lf) == 0, "set fuselage_length");
            CHECK(mst_fmu_get_real(f, vout, N_OUT, a1) == 0, "outputs with a 40 m fuselage");
            CHECK_ABS(a1[jcm] - a0[jcm], (s40 - s37) * x.alpha, 1e-10, "fuselage_length sets the Gilruth-White slope");
            CHECK(mst_fmu_set_real(f, &vlf, 1, &lf0) == 0, "reset fuselage_length");
        }
    }
    /* (6) range (last: an error puts the FMU in its error state) */
    const double bad = 0.97;
    CHECK(mst_fmu_set_real(f, &vin[0], 1, &bad) >= 3, "mach 0.97 refused");
    mst_fmu_free(&f);
    return test_summary();
}
