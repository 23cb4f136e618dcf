/* test_transfer.c: the station <-> lattice transfer conserves virtual work, force and moment.
 *
 * On the A320 lattice (vlm_model default mesh): for random station motions (u_i, r_i) and random panel
 * forces F_k, sum_i (F_i . u_i + M_i . r_i) must equal sum_k F_k . u(x_k) (vlm_transfer.h), to round-off
 * (1e-12 relative to the sum of |terms|). The lumped loads must keep the resultant force and the moment
 * about the origin of the forces on the moving strips (sum_i F_i = sum_k F_k, sum_i (p_i x F_i + M_i) =
 * sum_k x_k x F_k; 1e-12). A uniform station translation moves every moving panel by exactly that
 * translation (the weights are a partition of unity), and strips inboard of the side of body stay put.
 */
#include <stdlib.h>

#include "test_util.h"
#include "vlm_model.h"

int main(void)
{
    vlm_model m;
    char err[256];
    if (vlm_model_init_a320(&m, err, sizeof err)) {
        printf("%s\n", err);
        return 1;
    }
    const int n = m.g.n_panel;
    double *F = malloc(3 * (size_t)n * sizeof(double)), *u = malloc(3 * (size_t)n * sizeof(double));
    unsigned long long seed = 0x5eed1234ULL;
    for (int trial = 0; trial < 5; ++trial) {
        double disp[PF_N_ST][6], load[PF_N_ST][6];
        for (int i = 0; i < PF_N_ST; ++i)
            for (int c = 0; c < 6; ++c) disp[i][c] = test_rand(&seed) * (c < 3 ? 0.5 : 0.05);
        for (int k = 0; k < 3 * n; ++k) F[k] = 1e3 * test_rand(&seed);
        vlm_transfer_loads(&m.tr, &m.g, F, load);
        vlm_transfer_displacements(&m.tr, &m.g, &disp[0][0], u);
        double w_st = 0.0, w_p = 0.0, scale = 0.0;
        for (int i = 0; i < PF_N_ST; ++i)
            for (int c = 0; c < 6; ++c) {
                w_st += load[i][c] * disp[i][c];
                scale += fabs(load[i][c] * disp[i][c]);
            }
        double fs[3] = {0, 0, 0}, fp[3] = {0, 0, 0}, ms[3] = {0, 0, 0}, mp[3] = {0, 0, 0};
        for (int k = 0; k < n; ++k) {
            for (int c = 0; c < 3; ++c) w_p += F[3 * k + c] * u[3 * k + c];
            if (m.tr.i0[m.g.panel[k].strip] < 0) continue;
            const double *x = m.g.panel[k].f, *f = &F[3 * k];
            const double xf[3] = {x[1] * f[2] - x[2] * f[1], x[2] * f[0] - x[0] * f[2], x[0] * f[1] - x[1] * f[0]};
            for (int c = 0; c < 3; ++c) {
                fp[c] += f[c];
                mp[c] += xf[c];
            }
        }
        for (int i = 0; i < PF_N_ST; ++i) {
            const double *p = m.tr.p[i], *f = load[i];
            const double pf[3] = {p[1] * f[2] - p[2] * f[1], p[2] * f[0] - p[0] * f[2], p[0] * f[1] - p[1] * f[0]};
            for (int c = 0; c < 3; ++c) {
                fs[c] += f[c];
                ms[c] += pf[c] + load[i][3 + c];
            }
        }
        CHECK_REL(w_st, w_p, 1e-12, scale, "virtual work: stations = panels");
        for (int c = 0; c < 3; ++c) {
            CHECK_REL(fs[c], fp[c], 1e-12, 1e6, "resultant force kept");
            CHECK_REL(ms[c], mp[c], 1e-12, 1e7, "resultant moment about the origin kept");
        }
    }
    /* uniform translation */
    double disp[PF_N_ST][6];
    for (int i = 0; i < PF_N_ST; ++i) {
        disp[i][0] = 0.1, disp[i][1] = -0.2, disp[i][2] = 0.3;
        disp[i][3] = disp[i][4] = disp[i][5] = 0.0;
    }
    vlm_transfer_displacements(&m.tr, &m.g, &disp[0][0], u);
    double err_moving = 0.0, err_fixed = 0.0;
    int n_fixed = 0;
    for (int k = 0; k < n; ++k) {
        const int moving = m.tr.i0[m.g.panel[k].strip] >= 0;
        for (int c = 0; c < 3; ++c) {
            if (moving)
                err_moving = fmax(err_moving, fabs(u[3 * k + c] - disp[0][c]));
            else
                err_fixed = fmax(err_fixed, fabs(u[3 * k + c]));
        }
        if (!moving) {
            ++n_fixed;
            CHECK(m.g.panel[k].f[1] < m.ac.wing.y_sob || m.g.panel[k].surf == 1, "only carry-through and HTP fixed");
        }
    }
    CHECK_ABS(err_moving, 0.0, 1e-15, "uniform translation reproduced (partition of unity)");
    CHECK_ABS(err_fixed, 0.0, 0.0, "inboard of the side of body and HTP do not move");
    CHECK(n_fixed == (m.mesh.ns_in * m.mesh.nc_wing + m.mesh.ns_htp * m.mesh.nc_htp), "fixed panel count");
    free(F);
    free(u);
    vlm_model_free(&m);
    return test_summary();
}
