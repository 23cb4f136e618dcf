/* test_mission_polar.c: the coupled-mission stepping (mst_mission.h) on Mission.fmu alone, with a
 * master-side parabolic polar as the "aerodynamic analysis".
 *
 * Reference (exact coupling): Mission.fmu with its built-in polar D = q S (CD0 + k CL^2), CL = n m g/(q S),
 * flown in one fmi2DoStep: the drag is then evaluated continuously inside CVODES, so this is the solution
 * the coupled schemes must converge to when the master evaluates the same polar at communication points
 * and feeds it through the drag input.
 *  1. Built-in polar through the stepping (drag input ignored) equals the one-step result: only the
 *     integrator restarts differ (rtol 1e-10, ~100 restarts: 1e-7 relative).
 *  2. Conservation on a coupled run: mass lost = trip fuel = sum of the segments' fuel (1e-9 relative:
 *     three sums of the same few numbers in double precision); segment times sum to the block time and
 *     segment distances to the range (1e-9); the trapezoidal integral of fuel_flow over the time history
 *     equals the fuel burnt outside the instant weight-fraction segments within the trapezoid's own error
 *     bound computed from the data (a jump of the fuel flow at a switch inside a step: at most |jump| x
 *     step / 2, counted twice; plus 1e-3 relative for the smooth part, whose O(h^2) error at h ~ 100 s is
 *     far below that). The first row is after the 1 ms start step: its fuel is the initial fuel minus the
 *     take-off weight fraction's fuel and at most 1 ms of burn.
 *  3. Convergence to the reference (N = 320 .. 2560 steps): Euler's trip-fuel error falls at first order
 *     (order fitted over the factor 8 in [0.85, 1.2]); Heun's and Simpson's at second order (>= 1.7 over
 *     the same range); Heun's is smaller than Euler's at every N, for trip fuel and range, and Simpson's
 *     trip-fuel error smaller than Heun's (its drag mean is exact to O(h^5)). Below N ~ 300 the step is longer
 *     than the short climb accelerations (2.4, 2.6: one to two minutes, drag changing by tens of %), so the
 *     errors are not yet asymptotic there; successive ratios are printed, not asserted (the error constant
 *     of a step holding a segment switch depends on where the switch falls in it).
 *  4. Error path: an analysis that fails at t > 3000 s stops the mission with its message; no result kept.
 * Usage: test_mission_polar <path to Mission.fmu> [quick]   (quick: 1., the three schemes at N = 160 with 2., and 4.: for valgrind)
 */
#include <stdlib.h>
#include <string.h>

#include "atm.h"
#include "fmi2_types.h"
#include "mst_fmu.h"
#include "mst_mission.h"
#include "test_util.h"

typedef struct polar {
    double cd0, k, s_ref; /* -, -, m^2 */
    int calls;
    double fail_after; /* s: fail at mission times beyond this (INFINITY: never) */
} polar;

static void log_cb(void *user, const char *instance, int status, const char *category, const char *message)
{
    (void)user;
    (void)category;
    if (status >= 3)
        printf("[%s] %s\n", instance, message);
}

static int polar_drag(void *user, const mst_mission_point *p, mst_mission_aero *a, char *err, size_t n)
{
    polar *pl = user;
    ++pl->calls;
    if (p->time > pl->fail_after) {
        snprintf(err, n, "test point does not trim (alpha beyond the lattice's range)");
        return 1;
    }
    atm_state s;
    atm_dstate ds;
    if (atm_isa(p->altitude, &s, &ds) != 0) {
        snprintf(err, n, "altitude %g m outside the ISA", p->altitude);
        return 1;
    }
    double qs = 0.5 * s.rho * p->tas * p->tas * pl->s_ref;
    double l = p->nz * p->mass * ATM_G0;
    a->drag = qs * pl->cd0 + pl->k * l * l / qs;
    a->lift = l;
    a->alpha = a->delta_e = NAN;
    a->fsi_iterations = a->trim_iterations = 0;
    return 0;
}

static mst_fmu *start(const char *path, int builtin)
{
    mst_callbacks cb = {log_cb, NULL, 0};
    char err[512];
    mst_fmu *f = mst_fmu_load(path, &cb, err, sizeof err);
    if (!f) {
        printf("%s\n", err);
        return NULL;
    }
    CHECK(mst_fmu_instantiate(f, "mission") == fmi2OK, "instantiate");
    CHECK(mst_fmu_setup(f, 0.0, 0, 0.0) == fmi2OK, "setup");
    CHECK(mst_fmu_set_by_name(f, "use_builtin_polar", builtin) == fmi2OK, "polar flag");
    CHECK(mst_fmu_set_by_name(f, "step_sensitivities", 0) == fmi2OK, "sensitivities off");
    CHECK(mst_fmu_enter_init(f) == fmi2OK, "enter init");
    CHECK(mst_fmu_exit_init(f) == fmi2OK, "exit init");
    return f;
}

static double get(mst_fmu *f, const char *name)
{
    double v = NAN;
    CHECK(mst_fmu_get_by_name(f, name, &v) == fmi2OK, name);
    return v;
}

typedef struct ref {
    double trip, time, range;
} ref;

static int fly(const char *path, int builtin, mst_mission_scheme scheme, int n, polar *pl, mst_mission_result *res,
               char *err, size_t err_len)
{
    mst_fmu *f = start(path, builtin);
    if (!f)
        return -1;
    pl->cd0 = get(f, "polar.cd0");
    pl->k = get(f, "polar.k");
    pl->s_ref = get(f, "polar.s_ref");
    mst_mission_settings set;
    mst_mission_settings_default(&set);
    set.scheme = scheme;
    set.n_steps = n;
    int rc = mst_mission_run(f, &set, polar_drag, pl, res, err, err_len);
    mst_fmu_free(&f);
    return rc;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        printf("usage: test_mission_polar <Mission.fmu> [quick]\n");
        return 2;
    }
    const char *path = argv[1];
    const int quick = argc > 2 && strcmp(argv[2], "quick") == 0;
    char err[4096];

    /* the exact coupling: built-in polar, one step to the end */
    ref r = {0};
    {
        mst_fmu *f = start(path, 1);
        if (!f)
            return test_summary();
        CHECK(mst_fmu_do_step(f, 0.0, get(f, "solver.max_time")) == fmi2OK, "one step");
        CHECK(get(f, "finished") == 1.0, "finished after one step");
        r.trip = get(f, "trip_fuel");
        r.time = get(f, "mission_time");
        r.range = get(f, "distance");
        mst_fmu_free(&f);
        printf("reference (built-in polar, one step): trip fuel %.6f kg, time %.3f s, range %.3f m\n", r.trip, r.time,
               r.range);
    }

    /* 1. built-in polar through the stepping */
    {
        polar pl = {0, 0, 0, 0, INFINITY};
        mst_mission_result res;
        int rc = fly(path, 1, MST_MISSION_EULER, 100, &pl, &res, err, sizeof err);
        CHECK(rc == 0, err);
        if (rc == 0) {
            /* rtol 1e-10 per CVODES run, ~100 restarts plus event localisation: 1e-7 relative */
            CHECK_REL(res.trip_fuel, r.trip, 1e-7, 1.0, "built-in polar stepped: trip fuel");
            CHECK_REL(res.block_time, r.time, 1e-7, 1.0, "built-in polar stepped: block time");
            CHECK_REL(res.range, r.range, 1e-7, 1.0, "built-in polar stepped: range");
            CHECK(res.n_steps >= 99 && res.n_steps <= 101, "about N steps (T_est from the start drag: same polar)");
        }
        mst_mission_result_free(&res);
    }

    /* 2. + 3. coupled through the drag input */
    static const int ns_full[] = {320, 640, 1280, 2560}, ns_quick[] = {160};
    const int *ns = quick ? ns_quick : ns_full;
    const int nn = quick ? 1 : 4;
    double e_trip[3][4], e_range[3][4];
    int ok = 1;
    for (int sc = 0; sc < 3 && ok; ++sc)
        for (int i = 0; i < nn && ok; ++i) {
            polar pl = {0, 0, 0, 0, INFINITY};
            mst_mission_result res;
            int rc = fly(path, 0, (mst_mission_scheme)sc, ns[i], &pl, &res, err, sizeof err);
            CHECK(rc == 0, err);
            if (rc != 0) {
                ok = 0;
                break;
            }
            e_trip[sc][i] = fabs(res.trip_fuel - r.trip);
            e_range[sc][i] = fabs(res.range - r.range);
            printf("%s N %4d: steps %4d, trip fuel %.6f kg (err %.3e), range err %.3e m, time err %.3e s, "
                   "%ld analyses\n",
                   sc == 2 ? "simps" : sc ? "heun " : "euler", ns[i], res.n_steps, res.trip_fuel, e_trip[sc][i], e_range[sc][i],
                   fabs(res.block_time - r.time), res.n_aero_evals);
            if (sc == 0 && i == 0) {
                double seg_fuel = 0.0, seg_time = 0.0, seg_dist = 0.0, wf_fuel = 0.0;
                for (int j = 0; j < res.n_seg; ++j) {
                    seg_fuel += res.seg[j].fuel;
                    seg_time += res.seg[j].time;
                    seg_dist += res.seg[j].distance;
                    if (res.seg[j].kind == 1)
                        wf_fuel += res.seg[j].fuel;
                }
                CHECK_REL(res.mass_start - res.mass_end, res.trip_fuel, 1e-9, 1.0, "mass lost = trip fuel");
                CHECK_REL(seg_fuel, res.trip_fuel, 1e-9, 1.0, "segment fuel sums to trip fuel");
                CHECK_REL(seg_time, res.block_time, 1e-9, 1.0, "segment times sum to block time");
                CHECK_REL(seg_dist, res.range, 1e-9, 1.0, "segment distances sum to range");
                CHECK_REL(res.m_fuel0 - res.rows[res.n_rows - 1].fuel, res.trip_fuel, 1e-9, 1.0,
                          "initial fuel - final fuel = trip fuel");
                /* the history starts after the take-off weight fraction (segment 1) */
                /* plus the 1 ms start step's burn: fuel flow < 3 kg/s, so 3e-3 kg */
                CHECK_ABS(res.m_fuel0 - res.rows[0].fuel, res.seg[0].fuel, 3e-3,
                          "first row's fuel = initial fuel - take-off weight-fraction fuel");
                double trap = 0.0, bound = 0.0;
                for (size_t k = 1; k < res.n_rows; ++k) {
                    const mst_mission_row *a = &res.rows[k - 1], *b = &res.rows[k];
                    double dt = b->time - a->time;
                    trap += 0.5 * (a->fuel_flow + b->fuel_flow) * dt;
                    if (a->segment != b->segment)
                        bound += fabs(b->fuel_flow - a->fuel_flow) * dt; /* a jump inside: <= |jump| dt / 2 */
                }
                printf("trapezoid of fuel_flow %.3f kg, burnt outside weight fractions %.3f kg, bound %.3f kg\n",
                       trap, res.trip_fuel - wf_fuel, bound);
                CHECK_ABS(trap, res.trip_fuel - wf_fuel, bound + 1e-3 * res.trip_fuel,
                          "integral of fuel_flow = fuel burnt in flight");
            }
            mst_mission_result_free(&res);
        }
    if (ok && !quick) {
        for (int i = 1; i < nn; ++i)
            printf("observed order N %d -> %d: euler %.3f, heun %.3f\n", ns[i - 1], ns[i],
                   log(e_trip[0][i - 1] / e_trip[0][i]) / log(2.0), log(e_trip[1][i - 1] / e_trip[1][i]) / log(2.0));
        double p_e = log(e_trip[0][0] / e_trip[0][nn - 1]) / log(8.0);
        double p_h = log(e_trip[1][0] / e_trip[1][nn - 1]) / log(8.0);
        printf("order over N %d -> %d: euler %.3f, heun %.3f\n", ns[0], ns[nn - 1], p_e, p_h);
        CHECK(p_e > 0.85 && p_e < 1.2, "euler trip fuel converges at first order");
        CHECK(p_h > 1.7, "heun trip fuel converges at second order");
        double p_s = log(e_trip[2][0] / e_trip[2][nn - 1]) / log(8.0);
        printf("simpson order over N %d -> %d: %.3f\n", ns[0], ns[nn - 1], p_s);
        CHECK(p_s > 1.7, "simpson trip fuel converges at second order");
        for (int i = 0; i < nn; ++i)
            CHECK(e_trip[2][i] < e_trip[1][i], "simpson more accurate than heun (trip fuel)");
        for (int i = 0; i < nn; ++i) {
            CHECK(e_trip[1][i] < e_trip[0][i], "heun more accurate than euler (trip fuel)");
            CHECK(e_range[1][i] < e_range[0][i], "heun more accurate than euler (range)");
        }
    }

    /* 4. a point that fails stops the mission */
    {
        polar pl = {0, 0, 0, 0, 3000.0};
        mst_mission_result res;
        err[0] = '\0';
        int rc = fly(path, 0, MST_MISSION_HEUN, 40, &pl, &res, err, sizeof err);
        CHECK(rc != 0, "failing point stops the mission");
        CHECK(strstr(err, "does not trim") != NULL, "the point's message is reported");
        CHECK(strstr(err, "segment") != NULL, "the message names the segment");
        CHECK(res.n_rows == 0 && res.rows == NULL, "no result kept");
        printf("error path: %s\n", err);
    }
    return test_summary();
}
