/* test_tangent.c: the analytic tangent of every model output against central differences.
 *
 * For the A320 lattice at two flight states (M 0.78 / 10.668 km with q, delta_e and random station
 * motions; M 0.5 / 3 km, troposphere, so that the speed of sound varies with altitude), the tangent for
 * seed directions (Mach only, altitude only, alpha only, delta_e only, q only, station motions only, and
 * three random combinations of all inputs; test_rand) is compared with the Richardson-extrapolated
 * central difference (4 D(h/2) - D(h)) / 3, D(h) = (f(x + h d) - f(x - h d)) / 2h, h = 0.1 in the scaled
 * direction (inputs scaled to their natural size: Mach 0.01, altitude 100 m, angles 0.01 rad, q 0.01
 * rad/s, displacements 0.01 m / 0.01 rad, so the largest step is 1e-3 in Mach): truncation O(h^4)
 * ~1e-10, round-off ~1e-16 |f| / 1e-3. (A plain central difference with a small step is what exposed a
 * kernel bug: force points on the far extension of a collinear bound segment got round-off / round-off
 * velocities; fixed in vlm_solve.c, and the tangent agrees to ~1e-9 since.) The outputs are smooth over
 * the step (wave drag is C3 at M_crit). Required agreement: 1e-6 relative to max(|fd|, 1e-6 x the
 * largest derivative of the same output group), the floor covering components that vanish by symmetry,
 * where only round-off remains. Lattice: the FMU's spanwise division (so the same collinear and kink
 * configurations occur) with fewer chordwise panels (5 on the wing, 3 on the HTP) for a fast test.
 * The fuselage's empirical moment (vlm_body.h) is on, with a non-zero Cm0_fus = 0.03 so that its q_inf
 * term (Mach and altitude seeds) is exercised as well as its alpha slope.
 * The block forms (vlm_model_tangent_n: several directions in one multi-right-hand-side solve and one
 * matrix product; vlm_model_rotation_tangent: the 3 PF_N_ST station rotations formed together and kept)
 * are checked against the single-direction tangent above, output by output, to 1e-12 of the largest
 * |value| of the output's group: they are the same arithmetic but for the BLAS level-3 summation order.
 * The rotation block from the kept bases (the second block at a factorisation on: A^-1 R_b and B A^-1 R_b
 * combined at the state) likewise, at four re-evaluations: other alpha, delta_e, motions, q != 0 and
 * q = 0 at the same Mach, then a new Mach twice (solved, then new bases).
 */
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "vlm_model.h"

#define N_OUT ((int)(sizeof(vlm_out) / sizeof(double)))
#define N_IN ((int)(sizeof(vlm_in) / sizeof(double)))

static int eval(vlm_model *m, const vlm_in *in, vlm_out *o)
{
    char err[256];
    if (vlm_model_eval(m, in, o, err, sizeof err)) {
        printf("eval failed: %s\n", err);
        return -1;
    }
    return 0;
}

/* group of output index: loads (per component kind), each scalar alone, span loads */
static int group_of(int j)
{
    if (j < 6 * PF_N_ST) return j % 6;
    if (j >= N_OUT - PF_N_ST) return 100;
    return 10 + j;
}

static void check_dir(vlm_model *m, const vlm_in *x, const vlm_in *d, const char *what)
{
    const double h = 0.1;
    double cd[2][N_OUT];
    for (int r = 0; r < 2; ++r) {
        const double hr = r == 0 ? h : 0.5 * h;
        vlm_in xp = *x, xm = *x;
        double *pp = (double *)&xp, *pm = (double *)&xm;
        const double *pd = (const double *)d, *px = (const double *)x;
        for (int i = 0; i < N_IN; ++i) {
            pp[i] = px[i] + hr * pd[i];
            pm[i] = px[i] - hr * pd[i];
        }
        vlm_out op, om;
        if (eval(m, &xp, &op) || eval(m, &xm, &om)) {
            ++test_n_fail;
            return;
        }
        for (int j = 0; j < N_OUT; ++j) cd[r][j] = (((double *)&op)[j] - ((double *)&om)[j]) / (2.0 * hr);
    }
    vlm_out o0, dt;
    if (eval(m, x, &o0)) {
        ++test_n_fail;
        return;
    }
    vlm_model_tangent(m, d, &dt);
    const double *t = (const double *)&dt;
    double fd[N_OUT], gmax[128];
    for (int g = 0; g < 128; ++g) gmax[g] = 0.0;
    for (int j = 0; j < N_OUT; ++j) {
        fd[j] = (4.0 * cd[1][j] - cd[0][j]) / 3.0;
        const int g = group_of(j) % 128;
        gmax[g] = fmax(gmax[g], fabs(fd[j]));
    }
    double worst = 0.0;
    int jw = -1, nbad = 0;
    for (int j = 0; j < N_OUT; ++j) {
        const double floor_ = fmax(1e-6 * gmax[group_of(j) % 128], 1e-300);
        const double e = fabs(t[j] - fd[j]) / fmax(fabs(fd[j]), floor_);
        if (!(e <= 1e-6)) ++nbad;
        if (!(e <= worst)) {
            worst = e;
            jw = j;
        }
    }
    printf("%-28s worst relative error %.2e at output %d (tangent %.10g, central difference %.10g)\n", what, worst,
           jw, jw >= 0 ? t[jw] : 0.0, jw >= 0 ? fd[jw] : 0.0);
    CHECK(nbad == 0, what);
}

/* max |a - b| / max(group max |b|) over every output, with the worst output index in *jw */
static double block_error(const vlm_out *a, const vlm_out *b, int nd, int *jw)
{
    double gmax[128] = {0.0}, worst = 0.0;
    for (int d = 0; d < nd; ++d)
        for (int j = 0; j < N_OUT; ++j) {
            const int g = group_of(j) % 128;
            gmax[g] = fmax(gmax[g], fabs(((const double *)&b[d])[j]));
        }
    *jw = -1;
    for (int d = 0; d < nd; ++d)
        for (int j = 0; j < N_OUT; ++j) {
            const double e = fabs(((const double *)&a[d])[j] - ((const double *)&b[d])[j]) /
                             fmax(gmax[group_of(j) % 128], 1e-300);
            if (!(e <= worst)) {
                worst = e;
                *jw = j;
            }
        }
    return worst;
}

static void check_blocks(vlm_model *m, const vlm_in *x, const vlm_in *dirs, int nd, int state)
{
    vlm_out o0, single[9], block[9];
    if (eval(m, x, &o0)) {
        ++test_n_fail;
        return;
    }
    for (int d = 0; d < nd; ++d) vlm_model_tangent(m, &dirs[d], &single[d]);
    CHECK(vlm_model_tangent_n(m, nd, dirs, block) == 0, "vlm_model_tangent_n");
    int jw;
    double e = block_error(block, single, nd, &jw);
    printf("state %d: %d directions in one block: worst difference %.2e of the group's largest (output %d)\n", state,
           nd, e, jw);
    CHECK(e <= 1e-12, "the block tangent equals the single-direction tangents");
    vlm_out rs[3 * PF_N_ST], rb[3 * PF_N_ST];
    for (int i = 0; i < PF_N_ST; ++i)
        for (int c = 0; c < 3; ++c) {
            vlm_in d;
            memset(&d, 0, sizeof d);
            d.disp[i][3 + c] = 1.0;
            vlm_model_tangent(m, &d, &rs[3 * i + c]);
        }
    int ok = 1;
    for (int k = 3 * PF_N_ST - 1; k >= 0; --k) ok &= vlm_model_rotation_tangent(m, k / 3, k % 3, &rb[k]) == 0;
    CHECK(ok, "vlm_model_rotation_tangent");
    e = block_error(rb, rs, 3 * PF_N_ST, &jw);
    printf("state %d: the %d station-rotation tangents of the kept block: worst difference %.2e (output %d)\n", state,
           3 * PF_N_ST, e, jw);
    CHECK(e <= 1e-12, "the kept rotation tangents equal the single-direction tangents");
    /* a new evaluation drops the kept block: rotation tangents at another state are that state's; from the
     * second block at one Mach number on they come from the kept bases (vlm_model.h): at the same Mach, other
     * alpha, delta_e, motions and pitch rate (q != 0: three bases; then q = 0: two), and at a new Mach (a new
     * factorisation: solved directly once, then from new bases) */
    for (int k2 = 0; k2 < 4; ++k2) {
        vlm_in x2 = *x;
        x2.alpha += 0.01 * (k2 + 1);
        x2.delta_e -= 0.005 * k2;
        x2.q = k2 == 1 ? 0.0 : x->q;
        x2.disp[PF_N_ST / 2][3] += 0.003 * k2;
        if (k2 >= 2)
            x2.mach = x->mach - 0.02;
        if (eval(m, &x2, &o0)) {
            ++test_n_fail;
            return;
        }
        for (int k = 0; k < 3 * PF_N_ST; ++k) {
            vlm_in d;
            memset(&d, 0, sizeof d);
            d.disp[k / 3][3 + k % 3] = 1.0;
            vlm_model_tangent(m, &d, &rs[k]);
        }
        ok = 1;
        for (int k = 0; k < 3 * PF_N_ST; ++k) ok &= vlm_model_rotation_tangent(m, k / 3, k % 3, &rb[k]) == 0;
        CHECK(ok, "vlm_model_rotation_tangent after a new eval");
        e = block_error(rb, rs, 3 * PF_N_ST, &jw);
        printf("state %d, re-evaluation %d (%s, q %g, Mach %g): rotation block worst difference %.2e (output %d)\n",
               state, k2, m->rb_gen == m->sys_gen && m->rb_have[0] ? "from the kept bases" : "solved", x2.q, x2.mach, e,
               jw);
        CHECK(e <= 1e-12, "the rotation tangents after a new evaluation are the new state's");
        CHECK((k2 == 2) == !(m->rb_gen == m->sys_gen && m->rb_have[0]),
              "kept bases from the second block at a factorisation on (solved at the first at a new Mach)");
    }
    CHECK(vlm_model_rotation_tangent(m, PF_N_ST, 0, &rb[0]) == -1 && vlm_model_rotation_tangent(m, 0, 3, &rb[0]) == -1,
          "vlm_model_rotation_tangent refuses a station or axis out of range");
}

int main(void)
{
    pf_aircraft ac;
    pf_a320(&ac);
    vlm_mesh mesh;
    vlm_mesh_default(&mesh);
    mesh.nc_wing = 5;
    mesh.nc_htp = 3;
    vlm_model m;
    char err[256];
    if (vlm_model_init(&m, &ac, &mesh, err, sizeof err)) {
        printf("%s\n", err);
        return 1;
    }
    if (vlm_model_set_fuselage_cm0(&m, 0.03, err, sizeof err)) {
        printf("%s\n", err);
        vlm_model_free(&m);
        return 1;
    }
    unsigned long long seed = 0xabcdef12345ULL;
    const double scale[5] = {0.01, 100.0, 0.01, 0.01, 0.01};
    for (int state = 0; state < 2; ++state) {
        vlm_in x;
        memset(&x, 0, sizeof x);
        x.mach = state == 0 ? 0.78 : 0.5;
        x.alt = state == 0 ? 10668.0 : 3000.0;
        x.alpha = 0.03;
        x.delta_e = -0.02;
        x.q = 0.05;
        for (int i = 0; i < PF_N_ST; ++i)
            for (int c = 0; c < 6; ++c) x.disp[i][c] = 0.02 * test_rand(&seed) * (c < 3 ? 10.0 : 1.0);
        static const char *names[6] = {"mach", "altitude", "alpha", "delta_e", "q", "station motions"};
        vlm_in dirs[9];
        for (int k = 0; k < 9; ++k) {
            vlm_in d;
            memset(&d, 0, sizeof d);
            double *pd = (double *)&d;
            if (k < 5)
                pd[k] = scale[k];
            else if (k == 5) {
                for (int i = 0; i < PF_N_ST; ++i)
                    for (int c = 0; c < 6; ++c) d.disp[i][c] = 0.01 * test_rand(&seed);
            } else {
                for (int i = 0; i < 5; ++i) pd[i] = scale[i] * test_rand(&seed);
                for (int i = 0; i < PF_N_ST; ++i)
                    for (int c = 0; c < 6; ++c) d.disp[i][c] = 0.01 * test_rand(&seed);
            }
            char what[64];
            snprintf(what, sizeof what, "state %d: %s", state, k < 6 ? names[k] : "random all inputs");
            check_dir(&m, &x, &d, what);
            dirs[k] = d;
        }
        check_blocks(&m, &x, dirs, 9, state);
    }
    vlm_model_free(&m);
    return test_summary();
}
