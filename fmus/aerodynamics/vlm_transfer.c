/* vlm_transfer.c: station <-> strip interpolation weights and the motion and load maps of vlm_transfer.h. */
#include "vlm_transfer.h"

#include <stdlib.h>

int vlm_transfer_build(vlm_transfer *t, const vlm_geom *g, const pf_stations *st)
{
    t->n_strip = g->n_strip;
    t->i0 = malloc((size_t)g->n_strip * sizeof(int));
    t->w0 = malloc((size_t)g->n_strip * sizeof(double));
    if (!t->i0 || !t->w0) {
        vlm_transfer_free(t);
        return -1;
    }
    for (int i = 0; i < PF_N_ST; ++i)
        for (int c = 0; c < 3; ++c) t->p[i][c] = st->p[i][c];
    for (int s = 0; s < g->n_strip; ++s) {
        const vlm_strip *sp = &g->strip[s];
        t->i0[s] = -1;
        t->w0[s] = 0.0;
        if (!g->deformable[sp->surf] || sp->ym < st->p[0][1]) continue;
        int i = 0;
        while (i < PF_N_ST - 2 && sp->ym > st->p[i + 1][1]) ++i;
        const double ya = st->p[i][1], yb = st->p[i + 1][1];
        double w = (yb - sp->ym) / (yb - ya);
        if (w < 0.0) w = 0.0; /* beyond the last station: carried rigidly by it */
        t->i0[s] = i;
        t->w0[s] = w;
    }
    return 0;
}

void vlm_transfer_free(vlm_transfer *t)
{
    free(t->i0);
    free(t->w0);
    t->i0 = NULL;
    t->w0 = NULL;
}

void vlm_transfer_rotations(const vlm_transfer *t, const vlm_geom *g, const double *disp, double *theta)
{
    for (int k = 0; k < g->n_panel; ++k) {
        const int s = g->panel[k].strip, i = t->i0[s];
        for (int c = 0; c < 3; ++c)
            theta[3 * k + c] = i < 0 ? 0.0 : t->w0[s] * disp[6 * i + 3 + c] + (1.0 - t->w0[s]) * disp[6 * (i + 1) + 3 + c];
    }
}

static void cross(const double u[3], const double v[3], double w[3])
{
    w[0] = u[1] * v[2] - u[2] * v[1];
    w[1] = u[2] * v[0] - u[0] * v[2];
    w[2] = u[0] * v[1] - u[1] * v[0];
}

void vlm_transfer_displacements(const vlm_transfer *t, const vlm_geom *g, const double *disp, double *u)
{
    for (int k = 0; k < g->n_panel; ++k) {
        const int s = g->panel[k].strip, i = t->i0[s];
        for (int c = 0; c < 3; ++c) u[3 * k + c] = 0.0;
        if (i < 0) continue;
        for (int m = 0; m < 2; ++m) {
            const int ist = i + m;
            const double w = m == 0 ? t->w0[s] : 1.0 - t->w0[s];
            double d[3], rxd[3];
            for (int c = 0; c < 3; ++c) d[c] = g->panel[k].f[c] - t->p[ist][c];
            cross(&disp[6 * ist + 3], d, rxd);
            for (int c = 0; c < 3; ++c) u[3 * k + c] += w * (disp[6 * ist + c] + rxd[c]);
        }
    }
}

void vlm_transfer_loads(const vlm_transfer *t, const vlm_geom *g, const double *F, double load[PF_N_ST][6])
{
    for (int i = 0; i < PF_N_ST; ++i)
        for (int c = 0; c < 6; ++c) load[i][c] = 0.0;
    for (int k = 0; k < g->n_panel; ++k) {
        const int s = g->panel[k].strip, i = t->i0[s];
        if (i < 0) continue;
        for (int m = 0; m < 2; ++m) {
            const int ist = i + m;
            const double w = m == 0 ? t->w0[s] : 1.0 - t->w0[s];
            double d[3], dxf[3];
            for (int c = 0; c < 3; ++c) d[c] = g->panel[k].f[c] - t->p[ist][c];
            cross(d, &F[3 * k], dxf);
            for (int c = 0; c < 3; ++c) {
                load[ist][c] += w * F[3 * k + c];
                load[ist][3 + c] += w * dxf[c];
            }
        }
    }
}
