/* vlm_geom.c: builds the horseshoe lattice of vlm_geom.h (panels, strips, normals with twist and camber). */
#include "vlm_geom.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

void vlm_spacing(double y0, double y1, int n, int cluster, double *y)
{
    for (int j = 0; j <= n; ++j) {
        const double t = (double)j / n;
        double s;
        if (cluster == 2)
            s = 0.5 * (1.0 - cos(M_PI * t));
        else if (cluster == 1)
            s = sin(0.5 * M_PI * t);
        else
            s = t;
        y[j] = y0 + (y1 - y0) * s;
    }
    y[0] = y0;
    y[n] = y1;
}

double vlm_camber_slope(double m, double p, double x)
{
    if (m == 0.0 || p <= 0.0 || p >= 1.0) return 0.0;
    if (x < p) return 2.0 * m / (p * p) * (p - x);
    return 2.0 * m / ((1.0 - p) * (1.0 - p)) * (p - x);
}

static void cross(const double u[3], const double v[3], double w[3])
{
    w[0] = u[1] * v[2] - u[2] * v[1];
    w[1] = u[2] * v[0] - u[0] * v[2];
    w[2] = u[0] * v[1] - u[1] * v[0];
}

static double norm(const double u[3]) { return sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]); }

void vlm_geom_free(vlm_geom *g)
{
    if (!g) return;
    free(g->panel);
    free(g->strip);
    g->panel = NULL;
    g->strip = NULL;
    g->n_panel = g->n_strip = g->n_surf = 0;
}

int vlm_geom_build(vlm_geom *g, const vlm_surface_def *defs, int n_surf, char *err, size_t err_len)
{
    g->panel = NULL;
    g->strip = NULL;
    g->n_panel = g->n_strip = g->n_surf = 0;
    if (n_surf < 1 || n_surf > VLM_MAX_SURF) {
        snprintf(err, err_len, "vlm_geom_build: %d surfaces, must be 1..%d", n_surf, VLM_MAX_SURF);
        return -1;
    }
    int np = 0, ns = 0;
    for (int s = 0; s < n_surf; ++s) {
        if (defs[s].ns < 1 || defs[s].nc < 1 || !defs[s].at || !defs[s].y) {
            snprintf(err, err_len, "vlm_geom_build: surface %d: ns %d, nc %d must be >= 1 with a section function", s,
                     defs[s].ns, defs[s].nc);
            return -1;
        }
        for (int j = 0; j < defs[s].ns; ++j)
            if (!(defs[s].y[j + 1] > defs[s].y[j])) {
                snprintf(err, err_len, "vlm_geom_build: surface %d: strip edges y[%d] = %g, y[%d] = %g must increase",
                         s, j, defs[s].y[j], j + 1, defs[s].y[j + 1]);
                return -1;
            }
        np += defs[s].ns * defs[s].nc;
        ns += defs[s].ns;
    }
    g->panel = calloc((size_t)np, sizeof *g->panel);
    g->strip = calloc((size_t)ns, sizeof *g->strip);
    if (!g->panel || !g->strip) {
        vlm_geom_free(g);
        snprintf(err, err_len, "vlm_geom_build: out of memory for %d panels", np);
        return -1;
    }
    g->n_panel = np;
    g->n_strip = ns;
    g->n_surf = n_surf;
    int k = 0, js = 0;
    for (int s = 0; s < n_surf; ++s) {
        const vlm_surface_def *d = &defs[s];
        g->surf_first_strip[s] = js;
        g->incidence[s] = d->incidence;
        g->deformable[s] = d->deformable;
        for (int j = 0; j < d->ns; ++j, ++js) {
            pf_section s0, s1, sm;
            d->at(d->ctx, d->y[j], &s0);
            d->at(d->ctx, d->y[j + 1], &s1);
            d->at(d->ctx, 0.5 * (d->y[j] + d->y[j + 1]), &sm);
            vlm_strip *st = &g->strip[js];
            st->y0 = d->y[j];
            st->y1 = d->y[j + 1];
            st->ym = 0.5 * (st->y0 + st->y1);
            st->chord = 0.5 * (s0.chord + s1.chord);
            st->tc = sm.tc;
            st->surf = s;
            st->first = k;
            st->count = d->nc;
            const double dy = st->y1 - st->y0, dz = s1.z - s0.z;
            st->width = sqrt(dy * dy + dz * dz);
            st->area = st->width * st->chord;
            /* quarter-chord points of the edges */
            st->pa[0] = s0.x_le + 0.25 * s0.chord;
            st->pa[1] = st->y0;
            st->pa[2] = s0.z;
            st->pb[0] = s1.x_le + 0.25 * s1.chord;
            st->pb[1] = st->y1;
            st->pb[2] = s1.z;
            double e[3] = {st->pb[0] - st->pa[0], st->pb[1] - st->pa[1], st->pb[2] - st->pa[2]};
            const double le = norm(e);
            for (int i = 0; i < 3; ++i) st->e[i] = e[i] / le;
            st->sweep = atan2(e[0], st->width);
            /* Flat-plate normal of the strip: x-axis cross the spanwise direction projected on y-z (unit). */
            const double ex[3] = {1.0, 0.0, 0.0};
            double eyz[3] = {0.0, dy / st->width, dz / st->width}, n0[3], en0[3];
            cross(ex, eyz, n0);
            cross(eyz, n0, en0);
            const double dxi = 1.0 / d->nc;
            for (int c = 0; c < d->nc; ++c, ++k) {
                vlm_panel *p = &g->panel[k];
                const double xb = (c + 0.25) * dxi, xc = (c + 0.75) * dxi;
                p->a[0] = s0.x_le + xb * s0.chord;
                p->a[1] = st->y0;
                p->a[2] = s0.z;
                p->b[0] = s1.x_le + xb * s1.chord;
                p->b[1] = st->y1;
                p->b[2] = s1.z;
                for (int i = 0; i < 3; ++i) p->f[i] = 0.5 * (p->a[i] + p->b[i]);
                p->c[0] = 0.5 * (s0.x_le + xc * s0.chord + s1.x_le + xc * s1.chord);
                p->c[1] = st->ym;
                p->c[2] = 0.5 * (s0.z + s1.z);
                /* Incidence of the local mean line: twist minus the camber slope angle. Rotation about the
                 * spanwise axis eyz (Rodrigues; eyz . n0 = 0): n = n0 cos(theta) + (eyz x n0) sin(theta). */
                const double th = sm.twist - atan(vlm_camber_slope(sm.camber, sm.camber_pos, xc));
                for (int i = 0; i < 3; ++i) p->n[i] = n0[i] * cos(th) + en0[i] * sin(th);
                p->area = st->area * dxi;
                p->strip = js;
                p->surf = s;
            }
        }
    }
    g->surf_first_strip[n_surf] = js;
    return 0;
}
