/* test_mass_loads.c: mass bookkeeping, exact mass derivatives, global equilibrium and inertia relief (a320 box).
 *
 * Checks:
 *  - box mass = rho sum_e L_e (sum_w l_w t_w + sum_p n_p a_p) from the element geometry; structural mass =
 *    (1 + f_fast) box + ribs (rho t_rib A_enc L / pitch) + secondary: 1e-12 relative (sums of the same terms
 *    in another order);
 *  - d(mass)/dx_k = (1 + f_fast) rho x element volume per unit x_k (l_w L or n_p L): 1e-12 relative, and the
 *    finite difference of the mass (linear in x, so exact up to round-off): 1e-9;
 *  - equilibrium: with arbitrary station loads, nz and fuel, the clamp reaction balances the applied loads
 *    and the inertia of structure, fuel and engine, forces and moments about node 0: 1e-9 of the load scale
 *    (round-off of the solve);
 *  - inertia relief: station loads equal to the weight distribution (node masses, engine split with its
 *    moment, built here) give zero reaction and zero displacement: 1e-9 of the weight scale.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fem_a320.h"
#include "test_util.h"

int main(void)
{
    char err[256];
    double x[FEM_NX];
    CHECK(fem_a320_initial_design(x, err, sizeof err) == 0, err);
    fem_wing_def def;
    fem_a320_def(&def);
    fem_wing *w = fem_wing_create(&def, err, sizeof err);
    CHECK(w != NULL, err);
    if (!w) return test_summary();
    CHECK(fem_wing_set_design(w, x, err, sizeof err) == 0, err);

    /* Mass from the geometry. */
    double box = 0.0, ribs = 0.0, sec = 0.0;
    for (int e = 0; e < FEM_N_ELEM; ++e) {
        const fem_sgeom *g = fem_wing_sgeom(w, e);
        const double l = fem_wing_elem(w, e)->len;
        double a = 0.0;
        for (int k = 0; k < FEM_N_WALL; ++k) a += g->len[k] * x[fem_x_index(e, k)];
        for (int p = 0; p < FEM_N_SKIN; ++p) a += g->n_str[p] * x[fem_x_index(e, FEM_N_WALL + p)];
        box += def.mat.rho * l * a;
        ribs += def.mat.rho * def.rib_t_eq * g->a_enc * l / def.rib_pitch;
        sec += def.sec_mass[e];
    }
    double load[FEM_N_DOF] = {0};
    fem_result r;
    CHECK(fem_wing_analyse(w, load, 0.0, 0.0, &r, err, sizeof err) == 0, err);
    CHECK_REL(fem_wing_box_mass(w), box, 1e-12, 0.0, "box mass = sum of element masses");
    CHECK_REL(r.mass, (1 + def.fastener_frac) * box + ribs + sec, 1e-12, 0.0, "structural mass with allowances");

    /* Mass derivative for a few design variables of each kind (unit seeds). */
    static fem_seed seeds[6];
    memset(seeds, 0, sizeof seeds);
    const int es[6] = {0, 7, 18, 3, 11, 16}, js[6] = {0, FEM_N_CP + 2, FEM_W_FRONT, FEM_W_REAR, FEM_N_WALL + 1,
                                                     FEM_N_WALL + FEM_N_CP};
    for (int c = 0; c < 6; ++c) seeds[c].dx[fem_x_index(es[c], js[c])] = 1.0;
    static fem_result dr[6];
    CHECK(fem_wing_derivative(w, load, 0.0, 0.0, &r, 6, seeds, dr, err, sizeof err) == 0, err);
    for (int c = 0; c < 6; ++c) {
        const fem_sgeom *g = fem_wing_sgeom(w, es[c]);
        const double l = fem_wing_elem(w, es[c])->len;
        const double vol = js[c] < FEM_N_WALL ? g->len[js[c]] * l : g->n_str[js[c] - FEM_N_WALL] * l;
        CHECK_REL(dr[c].mass, (1 + def.fastener_frac) * def.mat.rho * vol, 1e-12, 0.0, "dm/dx = (1+f) rho V");
        double xp[FEM_NX], xm[FEM_NX];
        memcpy(xp, x, sizeof xp);
        memcpy(xm, x, sizeof xm);
        const int k = fem_x_index(es[c], js[c]);
        /* The mass is linear in x: a large step on the upward side stays inside the bounds (some variables sit
         * on their lower bound) and keeps round-off small. */
        const double h = 0.1 * x[k];
        xp[k] += 2 * h;
        xm[k] += h;
        fem_result rp, rm;
        fem_wing_set_design(w, xp, err, sizeof err);
        fem_wing_analyse(w, load, 0.0, 0.0, &rp, err, sizeof err);
        fem_wing_set_design(w, xm, err, sizeof err);
        fem_wing_analyse(w, load, 0.0, 0.0, &rm, err, sizeof err);
        CHECK_REL(dr[c].mass, (rp.mass - rm.mass) / h, 1e-9, 0.0, "dm/dx vs finite difference (exact for linear)");
    }
    fem_wing_set_design(w, x, err, sizeof err);

    /* Equilibrium with arbitrary loads. */
    unsigned long long seed = 12345;
    const double nz = 2.1, fuel = 3100.0;
    for (int i = 1; i < FEM_N_NODE; ++i)
        for (int k = 0; k < 6; ++k) load[6 * i + k] = 2e4 * test_rand(&seed) * (k < 3 ? 1.0 : 0.5);
    CHECK(fem_wing_analyse(w, load, nz, fuel, &r, err, sizeof err) == 0, err);
    const double wt = nz * FEM_G * (r.mass + fuel + def.engine_mass);
    double f[3] = {0, 0, -wt}, m[3] = {0, 0, 0};
    double ms[FEM_N_NODE], mf[FEM_N_NODE], msum = 0.0, fsum = 0.0;
    fem_wing_node_mass(w, fuel, ms, mf);
    for (int i = 0; i < FEM_N_NODE; ++i) {
        msum += ms[i];
        fsum += mf[i];
        const double *p = def.p[i], rx = p[0] - def.p[0][0], ry = p[1] - def.p[0][1], rz = p[2] - def.p[0][2];
        const double fx = load[6 * i], fy = load[6 * i + 1], fz = load[6 * i + 2] - nz * FEM_G * (ms[i] + mf[i]);
        for (int k = 0; k < 3; ++k) {
            f[k] += load[6 * i + k];
            m[k] += load[6 * i + 3 + k];
        }
        m[0] += ry * fz - rz * fy;
        m[1] += rz * fx - rx * fz;
        m[2] += rx * fy - ry * fx;
    }
    CHECK_REL(msum, r.mass, 1e-12, 0.0, "node masses sum to the structural mass");
    CHECK_REL(fsum, fuel, 1e-12, 0.0, "node fuel masses sum to fuel_wing");
    {
        const double *pe = def.engine_p, fz = -nz * FEM_G * def.engine_mass;
        m[0] += (pe[1] - def.p[0][1]) * fz;
        m[1] -= (pe[0] - def.p[0][0]) * fz;
    }
    for (int k = 0; k < 3; ++k) CHECK_ABS(r.reaction[k] + f[k], 0.0, 1e-9 * wt, "force equilibrium");
    for (int k = 0; k < 3; ++k) CHECK_ABS(r.reaction[3 + k] + m[k], 0.0, 1e-9 * wt * 15.0, "moment equilibrium");

    /* Inertia relief: station loads = weight distribution (engine split linearly in y between the two
     * stations that bracket it, each share with its moment about its station). */
    memset(load, 0, sizeof load);
    for (int i = 0; i < FEM_N_NODE; ++i) load[6 * i + 2] = nz * FEM_G * (ms[i] + mf[i]);
    for (int i = 0; i + 1 < FEM_N_NODE; ++i)
        if (def.engine_p[1] >= def.p[i][1] && def.engine_p[1] <= def.p[i + 1][1]) {
            const double t = (def.engine_p[1] - def.p[i][1]) / (def.p[i + 1][1] - def.p[i][1]);
            for (int s = 0; s < 2; ++s) {
                const int n = i + s;
                const double fz = (s ? t : 1 - t) * nz * FEM_G * def.engine_mass;
                load[6 * n + 2] += fz;
                load[6 * n + 3] += (def.engine_p[1] - def.p[n][1]) * fz;
                load[6 * n + 4] -= (def.engine_p[0] - def.p[n][0]) * fz;
            }
            break;
        }
    CHECK(fem_wing_analyse(w, load, nz, fuel, &r, err, sizeof err) == 0, err);
    for (int k = 0; k < 6; ++k) CHECK_ABS(r.reaction[k], 0.0, 1e-9 * wt * (k < 3 ? 1.0 : 15.0), "balanced: zero reaction");
    double umax = 0.0;
    for (int k = 0; k < FEM_N_DOF; ++k) umax = fmax(umax, fabs(r.u[k]));
    CHECK_ABS(umax, 0.0, 1e-12, "balanced: no deformation (m, rad)");
    fem_wing_free(&w);
    return test_summary();
}
