/* fem_section.c: thin-walled box section layout, properties and exact derivatives (see fem_section.h). */
#include "fem_section.h"

#include <math.h>
#include <string.h>

/* Adds the six area integrals of a point (weight w) or a straight segment (unit thickness) to s. */
static void point_sums(double w, const double q[2], double s[6])
{
    s[0] += w;
    s[1] += w * q[0];
    s[2] += w * q[1];
    s[3] += w * q[0] * q[0];
    s[4] += w * q[1] * q[1];
    s[5] += w * q[0] * q[1];
}

static void segment_sums(const double a[2], const double b[2], double s[6])
{
    const double l = hypot(b[0] - a[0], b[1] - a[1]);
    s[0] = l;
    s[1] = l * 0.5 * (a[0] + b[0]);
    s[2] = l * 0.5 * (a[1] + b[1]);
    s[3] = l * (a[0] * a[0] + a[0] * b[0] + b[0] * b[0]) / 3.0;
    s[4] = l * (a[1] * a[1] + a[1] * b[1] + b[1] * b[1]) / 3.0;
    s[5] = l * (2.0 * a[0] * a[1] + a[0] * b[1] + b[0] * a[1] + 2.0 * b[0] * b[1]) / 6.0;
}

int fem_sgeom_init(fem_sgeom *g, const fem_box *box, double stringer_pitch)
{
    memset(g, 0, sizeof *g);
    g->box = *box;
    g->width = box->xi_f - box->xi_r;
    g->h_front = box->zf_up - box->zf_lo;
    g->h_rear = box->zr_up - box->zr_lo;
    if (!(g->width > 0.0) || !(g->h_front > 0.0) || !(g->h_rear > 0.0) || !(stringer_pitch > 0.0)) return -1;
    const double fu[2] = {box->xi_f, box->zf_up}, ru[2] = {box->xi_r, box->zr_up};
    const double fl[2] = {box->xi_f, box->zf_lo}, rl[2] = {box->xi_r, box->zr_lo};
    for (int p = 0; p < FEM_N_CP; ++p) {
        const double f0 = (double)p / FEM_N_CP, f1 = (double)(p + 1) / FEM_N_CP;
        for (int k = 0; k < 2; ++k) {
            g->pa[p][k] = fu[k] + (ru[k] - fu[k]) * f0;
            g->pb[p][k] = fu[k] + (ru[k] - fu[k]) * f1;
            g->pa[FEM_N_CP + p][k] = fl[k] + (rl[k] - fl[k]) * f0;
            g->pb[FEM_N_CP + p][k] = fl[k] + (rl[k] - fl[k]) * f1;
        }
    }
    memcpy(g->pa[FEM_W_FRONT], fl, sizeof fl);
    memcpy(g->pb[FEM_W_FRONT], fu, sizeof fu);
    memcpy(g->pa[FEM_W_REAR], rl, sizeof rl);
    memcpy(g->pb[FEM_W_REAR], ru, sizeof ru);
    for (int w = 0; w < FEM_N_WALL; ++w) {
        segment_sums(g->pa[w], g->pb[w], g->wu[w]);
        g->len[w] = g->wu[w][0];
    }
    for (int p = 0; p < FEM_N_SKIN; ++p) {
        int n = (int)floor(g->len[p] / stringer_pitch + 0.5);
        if (n < 1) n = 1;
        g->n_str[p] = n;
        g->bay[p] = g->len[p] / n;
        for (int j = 0; j < n; ++j) {
            const double f = (j + 0.5) / n;
            const double q[2] = {g->pa[p][0] + (g->pb[p][0] - g->pa[p][0]) * f,
                                 g->pa[p][1] + (g->pb[p][1] - g->pa[p][1]) * f};
            point_sums(1.0, q, g->su[p]);
        }
    }
    /* Shoelace over the trapezoid fu -> ru -> rl -> fl (wall mid-lines). */
    const double *c[4] = {fu, ru, rl, fl};
    double a2 = 0.0;
    for (int k = 0; k < 4; ++k) a2 += c[k][0] * c[(k + 1) % 4][1] - c[(k + 1) % 4][0] * c[k][1];
    g->a_enc = 0.5 * fabs(a2);
    return 0;
}

/* Raw sums about the origin and the Bredt sum, with their derivative along dxe (dxe may be NULL). */
static void raw_sums(const fem_sgeom *g, const double *xe, const double *dxe, double s[6], double ds[6],
                     double *bredt, double *dbredt)
{
    memset(s, 0, 6 * sizeof(double));
    memset(ds, 0, 6 * sizeof(double));
    *bredt = *dbredt = 0.0;
    for (int w = 0; w < FEM_N_WALL; ++w) {
        const double t = xe[w], dt = dxe ? dxe[w] : 0.0;
        for (int k = 0; k < 6; ++k) {
            s[k] += t * g->wu[w][k];
            ds[k] += dt * g->wu[w][k];
        }
        *bredt += g->len[w] / t;
        *dbredt -= g->len[w] * dt / (t * t);
    }
    for (int p = 0; p < FEM_N_SKIN; ++p) {
        const double a = xe[FEM_N_WALL + p], da = dxe ? dxe[FEM_N_WALL + p] : 0.0;
        for (int k = 0; k < 6; ++k) {
            s[k] += a * g->su[p][k];
            ds[k] += da * g->su[p][k];
        }
    }
}

void fem_section_props(const fem_sgeom *g, const double *xe, fem_props *p)
{
    double s[6], ds[6], b, db;
    raw_sums(g, xe, NULL, s, ds, &b, &db);
    p->area = s[0];
    p->vol_per_len = s[0];
    p->xi_c = s[1] / s[0];
    p->zeta_c = s[2] / s[0];
    /* Parallel-axis shift from the origin to the centroid. */
    p->i_xx = s[3] - s[0] * p->xi_c * p->xi_c;
    p->i_zz = s[4] - s[0] * p->zeta_c * p->zeta_c;
    p->i_xz = s[5] - s[0] * p->xi_c * p->zeta_c;
    p->j = 4.0 * g->a_enc * g->a_enc / b;
}

void fem_section_dprops(const fem_sgeom *g, const double *xe, const fem_props *p, const double *dxe,
                        fem_props *dp)
{
    double s[6], ds[6], b, db;
    raw_sums(g, xe, dxe, s, ds, &b, &db);
    dp->area = ds[0];
    dp->vol_per_len = ds[0];
    dp->xi_c = (ds[1] - p->xi_c * ds[0]) / s[0];
    dp->zeta_c = (ds[2] - p->zeta_c * ds[0]) / s[0];
    /* I_c = S2 - S1^2 / A  =>  dI_c = dS2 - 2 c dS1 + c^2 dA (c = S1 / A). */
    dp->i_xx = ds[3] - 2.0 * p->xi_c * ds[1] + p->xi_c * p->xi_c * ds[0];
    dp->i_zz = ds[4] - 2.0 * p->zeta_c * ds[2] + p->zeta_c * p->zeta_c * ds[0];
    dp->i_xz = ds[5] - p->xi_c * ds[2] - p->zeta_c * ds[1] + p->xi_c * p->zeta_c * ds[0];
    dp->j = -p->j * db / b;
}
