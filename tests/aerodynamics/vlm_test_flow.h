/* vlm_test_flow.h: the uniform-stream lattice solution the aerodynamics tests share (no model, no drag build-up).
 *
 * For a lattice g, Mach number M, angle of attack alpha (free stream e_V = (cos a, 0, sin a), V = 1 m/s,
 * rho = 1 kg/m^3): solves A Gamma = -V e_V . n, then the Kutta-Joukowski panel forces with the full local
 * velocity, and returns lift and near-field induced drag of the modelled panels, and the Trefftz-plane
 * induced drag (N with these units; CL = 2 L / (V^2 S) for the area S of the modelled panels).
 */
#ifndef VLM_TEST_FLOW_H
#define VLM_TEST_FLOW_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "vlm_geom.h"
#include "vlm_solve.h"

typedef struct vt_result {
    double lift, drag_nf, drag_tp, area;
    double *gamma; /* n_panel, malloc'd, freed by the caller */
} vt_result;

static inline int vt_solve(const vlm_geom *g, double mach, int image, double alpha, vt_result *r)
{
    vlm_system s;
    char err[256];
    if (vlm_system_build(&s, g, mach, image, err, sizeof err)) {
        printf("system build failed: %s\n", err);
        return -1;
    }
    const int n = g->n_panel;
    const double ev[3] = {cos(alpha), 0.0, sin(alpha)}, el[3] = {-sin(alpha), 0.0, cos(alpha)};
    double *gam = malloc((size_t)n * sizeof(double)), *w = calloc(3 * (size_t)n, sizeof(double));
    double *gs = malloc((size_t)g->n_strip * sizeof(double));
    for (int k = 0; k < n; ++k) {
        const double *nk = g->panel[k].n;
        gam[k] = -(ev[0] * nk[0] + ev[1] * nk[1] + ev[2] * nk[2]);
        for (int c = 0; c < 3; ++c) w[3 * k + c] = ev[c];
    }
    vlm_system_solve(&s, gam, 1);
    vlm_induced(&s, gam, w, 0);
    r->lift = r->drag_nf = r->area = 0.0;
    for (int k = 0; k < n; ++k) {
        const vlm_panel *p = &g->panel[k];
        const double l[3] = {p->b[0] - p->a[0], p->b[1] - p->a[1], p->b[2] - p->a[2]};
        const double *v = &w[3 * k];
        const double f[3] = {gam[k] * (v[1] * l[2] - v[2] * l[1]), gam[k] * (v[2] * l[0] - v[0] * l[2]),
                             gam[k] * (v[0] * l[1] - v[1] * l[0])};
        r->lift += f[0] * el[0] + f[2] * el[2];
        r->drag_nf += f[0] * ev[0] + f[2] * ev[2];
        r->area += p->area;
    }
    vlm_strip_gamma(g, gam, gs);
    r->drag_tp = 0.5 * vlm_trefftz(&s, gs, gs);
    r->gamma = gam;
    free(w);
    free(gs);
    vlm_system_free(&s);
    return 0;
}

#endif
