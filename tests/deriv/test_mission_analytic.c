/* test_mission_analytic.c: total derivatives of the coupled mission (mst_deriv_mission.h) with an analytic
 * aerodynamic analysis, against central differences of the whole converged mission.
 *
 * The analysis: a parabolic polar with a Mach-dependent zero-lift drag, two "structural" design parameters
 * x = (x0, x1) and a weak dependence on thrust and acceleration (as the trimmed point has: thrust's moment
 * moves the trim), so that the drag/output fixed point is really iterated (in cruise thrust = drag):
 *   D = q S CD0 (1 + x0) (1 + 0.2 M^2) + k (1 + x1) L^2 / (q S) + 3e-3 T + 1e-3 m a,   L = n m g,  q = rho V^2 / 2
 * CD0, k, S: Mission.fmu's built-in polar (fmus/mission/README.md); the Mach factor and the two small terms
 * are test choices that exercise every field of the point (no physics claimed for them).
 * Checks, for Euler, Heun and Simpson with their default switch splitting (split step times then move with
 * the design) and Simpson without it, on the reference program at N = 60 steps with the grid fixed (t_est
 * of the base design): for two random directions in (12 mission design variables, OEM, x), the directional
 * derivative of trip fuel, range, landing fuel, take-off mass and highest altitude from the reverse sweep
 * equals the Richardson extrapolation (4 c(e/2) - c(e)) / 3 of the central differences c(e) = (f(p + e d) -
 * f(p - e d)) / (2 e) to 1e-5 relative (floor 1e-6 of the function's value, for derivatives near zero).
 * Tolerances: CVODES rtol 1e-12 and loop_tol 1e-14 keep the noise of f (~1e-12 relative, over e = 1e-3 of
 * the direction's scale: ~1e-9) far below the tolerance; the extrapolated truncation is O(e^4). Both
 * central differences are printed (their difference shows the O(e^2) term the extrapolation removes).
 * Also: the tape says the drag loop was active (some |dA/du| > 1e-4) and the held drags were checked
 * against the tape at every step (mst_mission.c does that; a mismatch fails the run).
 * The difference scale e is 1e-3 of the direction, or 1e-4 where the two central differences at 1e-3
 * disagree by more than 1e-4 relative: there a switch crosses a communication point within the perturbation
 * and the discrete mission has a kink (Heun with splitting, trip fuel: c(1e-3) and c(5e-4) differ by 1e-3,
 * while at 1e-4 the reverse sweep matches to 6e-9); every scheme is asserted.
 * Usage: test_mission_analytic <path to Mission.fmu> [quick]   (quick: Euler only, one direction: valgrind)
 */
#include <stdlib.h>
#include <string.h>

#include "atm.h"
#include "fmi2_types.h"
#include "mst_deriv_mission.h"
#include "mst_fmu.h"
#include "mst_mission.h"
#include "test_util.h"

typedef struct model {
    double cd0, k, s_ref; /* -, -, m^2 */
    double x[2];          /* -, the structural parameters */
} model;

#define EPS_THRUST 3e-3 /* -, drag per newton of thrust (test choice) */
#define EPS_ACCEL 1e-3  /* -, drag per newton of m a (test choice) */

static int model_eval(const model *md, const mst_mission_point *p, double *d, double dq[MST_MPT_N], double dx[2])
{
    atm_state s;
    atm_dstate ds;
    if (atm_isa(p->altitude, &s, &ds) != 0)
        return -1;
    const double qs = 0.5 * s.rho * p->tas * p->tas * md->s_ref;
    const double l = p->nz * p->mass * ATM_G0;
    const double fm = 1.0 + 0.2 * p->mach * p->mach;
    const double c0 = md->cd0 * (1.0 + md->x[0]) * fm, ki = md->k * (1.0 + md->x[1]);
    *d = qs * c0 + ki * l * l / qs + EPS_THRUST * p->thrust + EPS_ACCEL * p->mass * p->accel;
    if (dq) {
        const double dd_dqs = c0 - ki * l * l / (qs * qs), dd_dl = 2.0 * ki * l / qs;
        memset(dq, 0, MST_MPT_N * sizeof *dq);
        dq[MST_MPT_MACH] = qs * md->cd0 * (1.0 + md->x[0]) * 0.4 * p->mach;
        dq[MST_MPT_ALTITUDE] = dd_dqs * 0.5 * ds.drho * p->tas * p->tas * md->s_ref;
        dq[MST_MPT_TAS] = dd_dqs * s.rho * p->tas * md->s_ref;
        dq[MST_MPT_NZ] = dd_dl * p->mass * ATM_G0;
        dq[MST_MPT_MASS] = dd_dl * p->nz * ATM_G0 + EPS_ACCEL * p->accel;
        dq[MST_MPT_ACCEL] = EPS_ACCEL * p->mass;
        dq[MST_MPT_THRUST] = EPS_THRUST;
        dx[0] = qs * md->cd0 * fm;
        dx[1] = md->k * l * l / qs;
    }
    return 0;
}

static int model_drag(void *user, const mst_mission_point *p, mst_mission_aero *a, char *err, size_t n)
{
    if (model_eval(user, p, &a->drag, NULL, NULL) != 0) {
        snprintf(err, n, "altitude %g m outside the ISA", p->altitude);
        return 1;
    }
    a->lift = p->nz * p->mass * ATM_G0;
    a->alpha = a->delta_e = NAN;
    a->fsi_iterations = a->trim_iterations = 0;
    return 0;
}

static int model_deriv(void *user, const mst_mission_point *p, const mst_mission_aero *a, double dq[MST_MPT_N],
                       double *dx, size_t n_x, char *err, size_t n)
{
    double d;
    (void)a;
    if (n_x != 2 || model_eval(user, p, &d, dq, dx) != 0) {
        snprintf(err, n, "bad point or design length %zu", n_x);
        return 1;
    }
    return 0;
}

static void log_cb(void *user, const char *instance, int status, const char *category, const char *message)
{
    (void)user;
    (void)category;
    if (status >= 3)
        printf("[%s] %s\n", instance, message);
}

/* The mission design: P (OEM, initial fuel, segment constants) and x. */
typedef struct design {
    double p[MST_MISSION_NP];
    double x[2];
} design;

static const char *const w_name[3] = {"c1", "c2", "end_value"};

/* A unit ready to fly design dz (rtol 1e-12), or NULL. */
static mst_fmu *start(const char *path, const design *dz, int n_seg)
{
    mst_callbacks cb = {log_cb, NULL, 0};
    char err[512], name[48];
    mst_fmu *f = mst_fmu_load(path, &cb, err, sizeof err);
    if (!f) {
        printf("%s\n", err);
        return NULL;
    }
    int ok = mst_fmu_instantiate(f, "mission") == fmi2OK && mst_fmu_setup(f, 0.0, 0, 0.0) == fmi2OK &&
             mst_fmu_set_by_name(f, "use_builtin_polar", 0) == fmi2OK &&
             mst_fmu_set_by_name(f, "solver.rtol", 1e-12) == fmi2OK;
    if (ok && dz) {
        ok = mst_fmu_set_by_name(f, "m_oem", dz->p[MST_MISSION_P_OEM]) == fmi2OK &&
             mst_fmu_set_by_name(f, "m_fuel0", dz->p[MST_MISSION_P_FUEL0]) == fmi2OK;
        for (int j = 0; j < n_seg && ok; ++j)
            for (int w = 0; w < 3 && ok; ++w) {
                snprintf(name, sizeof name, "seg[%d].%s", j + 1, w_name[w]);
                ok = mst_fmu_set_by_name(f, name, dz->p[MST_MISSION_P_SEG(j, w)]) == fmi2OK;
            }
    }
    ok = ok && mst_fmu_enter_init(f) == fmi2OK && mst_fmu_exit_init(f) == fmi2OK;
    CHECK(ok, "Mission unit set up with the design");
    if (!ok)
        mst_fmu_free(&f);
    return f;
}

static int fly(const char *path, const design *dz, int n_seg, mst_mission_scheme sc, int split, int n, double t_est,
               mst_mission_tape *tape, double f_out[MST_DMS_N], mst_deriv_mission *dm)
{
    mst_fmu *f = start(path, dz, n_seg);
    if (!f)
        return -1;
    model md;
    md.x[0] = dz->x[0];
    md.x[1] = dz->x[1];
    int rc = mst_fmu_get_by_name(f, "polar.cd0", &md.cd0) | mst_fmu_get_by_name(f, "polar.k", &md.k) |
             mst_fmu_get_by_name(f, "polar.s_ref", &md.s_ref);
    mst_mission_settings set;
    mst_mission_settings_default(&set);
    set.scheme = sc;
    set.n_steps = n;
    set.t_est = t_est;
    set.loop_tol = 1e-14;
    set.loop_max_iter = 30;
    set.split_switches = split;
    if (tape)
        mst_mission_tape_init(tape, model_deriv, &md, 2);
    set.tape = tape;
    mst_mission_result res;
    char err[4096];
    rc = rc ? rc : mst_mission_run(f, &set, model_drag, &md, &res, err, sizeof err);
    if (rc != 0)
        printf("mission failed: %s\n", err);
    if (rc == 0) {
        mst_deriv_mission_values(&res, f_out);
        if (dm && mst_deriv_mission_reverse(tape, &res, dm, err, sizeof err) != 0) {
            printf("reverse sweep failed: %s\n", err);
            rc = -1;
        }
        mst_mission_result_free(&res);
    }
    mst_fmu_free(&f);
    CHECK(rc == 0, "mission flown");
    return rc;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        printf("usage: test_mission_analytic <Mission.fmu> [quick]\n");
        return 2;
    }
    const char *path = argv[1];
    const int quick = argc > 2 && strcmp(argv[2], "quick") == 0;
    char err[1024], name[48];

    /* the base design: the unit's reference program, x = 0 */
    design base;
    memset(&base, 0, sizeof base);
    int n_seg = 0;
    double t_est = 0.0;
    char ids[MST_MISSION_MAX_SEG][16];
    {
        mst_fmu *f = start(path, NULL, 0);
        if (!f)
            return test_summary();
        double v = 0.0;
        CHECK(mst_fmu_get_by_name(f, "n_seg", &v) == fmi2OK, "n_seg");
        n_seg = (int)v;
        CHECK(mst_fmu_get_by_name(f, "m_oem", &base.p[MST_MISSION_P_OEM]) == fmi2OK, "m_oem");
        CHECK(mst_fmu_get_by_name(f, "m_fuel0", &base.p[MST_MISSION_P_FUEL0]) == fmi2OK, "m_fuel0");
        for (int j = 0; j < n_seg; ++j) {
            for (int w = 0; w < 3; ++w) {
                snprintf(name, sizeof name, "seg[%d].%s", j + 1, w_name[w]);
                CHECK(mst_fmu_get_by_name(f, name, &base.p[MST_MISSION_P_SEG(j, w)]) == fmi2OK, name);
            }
            snprintf(name, sizeof name, "seg[%d].id", j + 1);
            CHECK(mst_fmu_get_by_name(f, name, &v) == fmi2OK, name);
            snprintf(ids[j], sizeof ids[j], "%.1f", v);
        }
        /* The test model (the built-in polar, with its extra dependences) and the installed engine with
         * its idle burn run out of fuel near the end of the full second cruise: a 30 % shorter cruise 3.3
         * keeps the program flyable, the test being about derivatives, not about the polar's range. */
        for (int j = 0; j < n_seg; ++j)
            if (strcmp(ids[j], "3.3") == 0) {
                base.p[MST_MISSION_P_SEG(j, 2)] *= 0.7;
                snprintf(name, sizeof name, "seg[%d].end_value", j + 1);
                CHECK(mst_fmu_set_by_name(f, name, base.p[MST_MISSION_P_SEG(j, 2)]) == fmi2OK, name);
            }
        CHECK(mst_mission_estimate_time(f, NULL, &t_est, err, sizeof err) == 0, err);
        mst_fmu_free(&f);
    }
    int idx[MST_DMS_N_DESIGN];
    CHECK(mst_dms_design_index((const char (*)[16])ids, n_seg, idx, err, sizeof err) == 0, err);
    /* the scale of each design variable's step: a few % of a thrust setting, tens of m of altitude, ... */
    static const double scale[MST_DMS_N_DESIGN] = {100.0, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01,
                                                   0.05,  30.0, 0.003, 20.0, 5000.0};

    unsigned long long seed = 0x5eed10ULL;
    /* Euler; Heun and Simpson with their default switch splitting; Simpson without it */
    static const struct {
        mst_mission_scheme sc;
        int split;
    } cfg[4] = {{MST_MISSION_EULER, 0}, {MST_MISSION_HEUN, 1}, {MST_MISSION_SIMPSON, 1}, {MST_MISSION_SIMPSON, 0}};
    const int n_cfg = quick ? 1 : 4, n_dir = quick ? 1 : 2;
    for (int ic = 0; ic < n_cfg; ++ic) {
        const mst_mission_scheme sc = cfg[ic].sc;
        const int split = cfg[ic].split;
        mst_mission_tape tape;
        mst_deriv_mission dm;
        double f0[MST_DMS_N];
        if (fly(path, &base, n_seg, sc, split, 60, t_est, &tape, f0, &dm) != 0) {
            mst_mission_tape_free(&tape);
            continue;
        }
        double au_max = 0.0;
        for (size_t i = 0; i < tape.n_points; ++i)
            au_max = fabs(tape.points[i].a_u) > au_max ? fabs(tape.points[i].a_u) : au_max;
        printf("scheme %d split %d: %zu steps, %zu analyses, %zu switch times on the tape, max |dA/du| %.3e; trip fuel "
               "%.6f kg\n", (int)sc, split, tape.n_steps, tape.n_points, tape.n_tau, au_max, f0[MST_DMS_TRIP_FUEL]);
        if (split)
            CHECK(tape.n_tau > 0, "steps were split at switches (their times move with the design)");
        CHECK(au_max > 1e-4, "the drag/output loop is active (the fixed point's derivative matters)");
        for (int r = 0; r < n_dir; ++r) {
            design dir;
            memset(&dir, 0, sizeof dir);
            for (int v = 0; v < MST_DMS_N_DESIGN; ++v)
                dir.p[idx[v]] = scale[v] * test_rand(&seed);
            dir.p[MST_MISSION_P_OEM] = 200.0 * test_rand(&seed);
            dir.x[0] = 0.05 * test_rand(&seed);
            dir.x[1] = 0.05 * test_rand(&seed);
            double dd[MST_DMS_N], fd[2][MST_DMS_N];
            for (int fn = 0; fn < MST_DMS_N; ++fn) {
                dd[fn] = dm.d_x[(size_t)fn * 2] * dir.x[0] + dm.d_x[(size_t)fn * 2 + 1] * dir.x[1];
                for (int q = 0; q < MST_MISSION_NP; ++q)
                    dd[fn] += dm.d_p[fn][q] * dir.p[q];
            }
            /* the differences are a valid reference only where the discrete mission is smooth at their
             * scale: a perturbation that moves a switch across a communication point changes which steps
             * are split (a kink of the discrete mission; seen with Heun at e = 1e-3, where c(e) and c(e/2)
             * differ by 1e-3 relative, and gone at 1e-4). So the first scale whose two differences agree to
             * 1e-4 relative for every function is used; a direction smooth at none is a failure. */
            int ok = 1, smooth = 0;
            double e_used = 0;
            for (int k = 0; k < 2 && ok && !smooth; ++k) {
                e_used = k == 0 ? 1e-3 : 1e-4;
                for (int h = 0; h < 2 && ok; ++h) {
                    const double e = h == 0 ? e_used : 0.5 * e_used;
                    double fp[MST_DMS_N], fm[MST_DMS_N];
                    design a = base, b = base;
                    for (int q = 0; q < MST_MISSION_NP; ++q) {
                        a.p[q] += e * dir.p[q];
                        b.p[q] -= e * dir.p[q];
                    }
                    for (int c = 0; c < 2; ++c) {
                        a.x[c] += e * dir.x[c];
                        b.x[c] -= e * dir.x[c];
                    }
                    ok = fly(path, &a, n_seg, sc, split, 60, t_est, NULL, fp, NULL) == 0 &&
                         fly(path, &b, n_seg, sc, split, 60, t_est, NULL, fm, NULL) == 0;
                    for (int fn = 0; ok && fn < MST_DMS_N; ++fn)
                        fd[h][fn] = (fp[fn] - fm[fn]) / (2.0 * e);
                }
                smooth = ok;
                for (int fn = 0; smooth && fn < MST_DMS_N; ++fn)
                    smooth = fabs(fd[0][fn] - fd[1][fn]) <= 1e-4 * fmax(fabs(fd[1][fn]), 1e-6 * fabs(f0[fn]));
            }
            snprintf(err, sizeof err, "scheme %d split %d direction %d: the mission is smooth at e = 1e-3 or 1e-4",
                     (int)sc, split, r);
            CHECK(ok && smooth, err);
            for (int fn = 0; ok && fn < MST_DMS_N; ++fn) {
                const double rich = (4.0 * fd[1][fn] - fd[0][fn]) / 3.0; /* truncation O(e^4) */
                printf("  dir %d %-16s e %.0e reverse %.10e  central(e) %.10e  central(e/2) %.10e  Richardson %.10e  "
                       "rel %.2e\n", r, mst_dms_name[fn], e_used, dd[fn], fd[0][fn], fd[1][fn], rich,
                       fabs(dd[fn] - rich) / fmax(fabs(rich), 1e-300));
                snprintf(err, sizeof err, "scheme %d split %d direction %d: d %s", (int)sc, split, r, mst_dms_name[fn]);
                CHECK_REL(dd[fn], rich, 1e-5, 1e-6 * fabs(f0[fn]), err);
            }
        }
        mst_deriv_mission_free(&dm);
        mst_mission_tape_free(&tape);
    }
    return test_summary();
}
