/* fem_beam.c: Euler-Bernoulli 6-DOF beam element with centroid offset (see fem_beam.h for the equations). */
#include "fem_beam.h"

#include <math.h>
#include <string.h>

int fem_beam_frame(fem_elem *el, const double pa[3], const double pb[3])
{
    double d[3] = {pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]};
    const double l = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(l > 0.0)) return -1;
    for (int k = 0; k < 3; ++k) el->r[0][k] = d[k] / l;
    /* e2: forward (-x) projected normal to e1. */
    const double c = -el->r[0][0];
    double e2[3] = {-1.0 - c * el->r[0][0], -c * el->r[0][1], -c * el->r[0][2]};
    const double n = sqrt(e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2]);
    if (!(n > 1e-9)) return -1;
    for (int k = 0; k < 3; ++k) el->r[1][k] = e2[k] / n;
    const double *a = el->r[0], *b = el->r[1];
    el->r[2][0] = a[1] * b[2] - a[2] * b[1];
    el->r[2][1] = a[2] * b[0] - a[0] * b[2];
    el->r[2][2] = a[0] * b[1] - a[1] * b[0];
    el->len = l;
    return 0;
}

/* Generalised-strain matrix B(s) (4 x 12) acting on offset local DOFs. */
static void b_matrix(double l, double s, double b[4][12])
{
    memset(b, 0, 4 * 12 * sizeof(double));
    const double x = s / l;
    const double n1 = (-6.0 + 12.0 * x) / (l * l), n2 = (-4.0 + 6.0 * x) / l;
    const double n3 = (6.0 - 12.0 * x) / (l * l), n4 = (-2.0 + 6.0 * x) / l;
    b[0][0] = -1.0 / l;
    b[0][6] = 1.0 / l;
    b[1][3] = -1.0 / l;
    b[1][9] = 1.0 / l;
    b[2][2] = -n1;
    b[2][4] = n2;
    b[2][8] = -n3;
    b[2][10] = n4;
    b[3][1] = n1;
    b[3][5] = n2;
    b[3][7] = n3;
    b[3][11] = n4;
}

static void d_matrix(const fem_props *p, double e_mod, double g_mod, double d[4][4])
{
    memset(d, 0, 16 * sizeof(double));
    d[0][0] = e_mod * p->area;
    d[1][1] = g_mod * p->j;
    d[2][2] = e_mod * p->i_zz;
    d[2][3] = d[3][2] = -e_mod * p->i_xz;
    d[3][3] = e_mod * p->i_xx;
}

/* Two-point Gauss: exact for the quadratic integrand B^T D B. */
static const double gauss_x[2] = {0.21132486540518711775, 0.78867513459481288225};

/* out = Kbar(D) v for offset local DOFs (Kbar = int B^T D B ds). */
static void kbar_mul(double l, double d[4][4], const double *v, double *out)
{
    memset(out, 0, 12 * sizeof(double));
    for (int g = 0; g < 2; ++g) {
        double b[4][12], e[4] = {0}, f[4] = {0};
        b_matrix(l, gauss_x[g] * l, b);
        for (int i = 0; i < 4; ++i)
            for (int k = 0; k < 12; ++k) e[i] += b[i][k] * v[k];
        for (int i = 0; i < 4; ++i)
            for (int k = 0; k < 4; ++k) f[i] += d[i][k] * e[k];
        for (int k = 0; k < 12; ++k)
            for (int i = 0; i < 4; ++i) out[k] += 0.5 * l * b[i][k] * f[i];
    }
}

/* Local DOFs from body-axis DOFs: v = Rblk u. */
static void to_local(const fem_elem *el, const double *u, double *v)
{
    for (int blk = 0; blk < 4; ++blk)
        for (int i = 0; i < 3; ++i) {
            double s = 0.0;
            for (int k = 0; k < 3; ++k) s += el->r[i][k] * u[3 * blk + k];
            v[3 * blk + i] = s;
        }
}

static void to_body(const fem_elem *el, const double *v, double *u)
{
    for (int blk = 0; blk < 4; ++blk)
        for (int k = 0; k < 3; ++k) {
            double s = 0.0;
            for (int i = 0; i < 3; ++i) s += el->r[i][k] * v[3 * blk + i];
            u[3 * blk + k] = s;
        }
}

/* Offset map T: vbar = T v, axial DOF at the centroid, transverse DOFs at the shear centre (rigid section:
 * u_point = u + th x d). With the offsets of p, or of dp (identity = 0) for dT. */
static void offset(const fem_props *p, const double *v, double *vbar, int identity)
{
    if (identity)
        memcpy(vbar, v, 12 * sizeof(double));
    else
        memset(vbar, 0, 12 * sizeof(double));
    for (int n = 0; n < 12; n += 6) {
        vbar[n + 0] += p->zeta_c * v[n + 4] - p->xi_c * v[n + 5];
        vbar[n + 1] -= p->zeta_s * v[n + 3];
        vbar[n + 2] += p->xi_s * v[n + 3];
    }
}

/* Transpose of offset: out = T^T f. */
static void offset_t(const fem_props *p, const double *f, double *out, int identity)
{
    if (identity)
        memcpy(out, f, 12 * sizeof(double));
    else
        memset(out, 0, 12 * sizeof(double));
    for (int n = 0; n < 12; n += 6) {
        out[n + 4] += p->zeta_c * f[n + 0];
        out[n + 5] -= p->xi_c * f[n + 0];
        out[n + 3] += -p->zeta_s * f[n + 1] + p->xi_s * f[n + 2];
    }
}

void fem_beam_stiffness(const fem_elem *el, const fem_props *p, double e_mod, double g_mod, double *k)
{
    double d[4][4];
    d_matrix(p, e_mod, g_mod, d);
    /* Column j of K = G^T Kbar G e_j with G = T Rblk. */
    for (int j = 0; j < 12; ++j) {
        double u[12] = {0}, v[12], vb[12], f[12], fl[12], col[12];
        u[j] = 1.0;
        to_local(el, u, v);
        offset(p, v, vb, 1);
        kbar_mul(el->len, d, vb, f);
        offset_t(p, f, fl, 1);
        to_body(el, fl, col);
        for (int i = 0; i < 12; ++i) k[12 * i + j] = col[i];
    }
    /* Symmetrise round-off so CHOLMOD sees an exactly symmetric matrix. */
    for (int i = 0; i < 12; ++i)
        for (int j = i + 1; j < 12; ++j) k[12 * i + j] = k[12 * j + i] = 0.5 * (k[12 * i + j] + k[12 * j + i]);
}

void fem_beam_dk_mul(const fem_elem *el, const fem_props *p, const fem_props *dp, double e_mod, double g_mod,
                     const double *u, double *out)
{
    double d[4][4], dd[4][4];
    d_matrix(p, e_mod, g_mod, d);
    d_matrix(dp, e_mod, g_mod, dd);
    double v[12], vb[12], dvb[12], f[12], df1[12], df2[12], r[12], t1[12], t2[12];
    to_local(el, u, v);
    offset(p, v, vb, 1);
    offset(dp, v, dvb, 0);
    /* d(G^T Kbar G) u = dT^T Kbar vb + T^T dKbar vb + T^T Kbar dT v. */
    kbar_mul(el->len, d, vb, f);
    kbar_mul(el->len, dd, vb, df1);
    kbar_mul(el->len, d, dvb, df2);
    for (int i = 0; i < 12; ++i) df1[i] += df2[i];
    offset_t(dp, f, t1, 0);
    offset_t(p, df1, t2, 1);
    for (int i = 0; i < 12; ++i) r[i] = t1[i] + t2[i];
    to_body(el, r, out);
}

void fem_beam_strain(const fem_elem *el, const fem_props *p, const double *u, double s, double g4[4])
{
    double v[12], vb[12], b[4][12];
    to_local(el, u, v);
    offset(p, v, vb, 1);
    b_matrix(el->len, s, b);
    for (int i = 0; i < 4; ++i) {
        g4[i] = 0.0;
        for (int k = 0; k < 12; ++k) g4[i] += b[i][k] * vb[k];
    }
}

void fem_beam_dstrain(const fem_elem *el, const fem_props *p, const fem_props *dp, const double *u,
                      const double *du, double s, double dg4[4])
{
    double v[12], dv[12], vb[12], dvb[12], b[4][12];
    to_local(el, u, v);
    to_local(el, du, dv);
    offset(dp, v, dvb, 0);
    offset(p, dv, vb, 1);
    b_matrix(el->len, s, b);
    for (int i = 0; i < 4; ++i) {
        dg4[i] = 0.0;
        for (int k = 0; k < 12; ++k) dg4[i] += b[i][k] * (vb[k] + dvb[k]);
    }
}

void fem_beam_local(const fem_elem *el, const double *u, double *v) { to_local(el, u, v); }

void fem_beam_dstrain_ends(const fem_elem *el, const fem_props *p, const fem_props *dp, const double *v,
                           const double *du, double dg[2][4])
{
    double dv[12], t[12], dt[12];
    to_local(el, du, dv);
    /* d(vbar) = T dv + dT v. */
    offset(p, dv, t, 1);
    offset(dp, v, dt, 0);
    for (int k = 0; k < 12; ++k) t[k] += dt[k];
    const double l = el->len, il = 1.0 / l, il2 = il * il;
    for (int end = 0; end < 2; ++end) {
        /* Hermite second derivatives at x = s / L = 0 or 1 (b_matrix). */
        const double x = (double)end;
        const double n1 = (-6.0 + 12.0 * x) * il2, n2 = (-4.0 + 6.0 * x) * il;
        const double n3 = (6.0 - 12.0 * x) * il2, n4 = (-2.0 + 6.0 * x) * il;
        dg[end][0] = (t[6] - t[0]) * il;
        dg[end][1] = (t[9] - t[3]) * il;
        dg[end][2] = -n1 * t[2] + n2 * t[4] - n3 * t[8] + n4 * t[10];
        dg[end][3] = n1 * t[1] + n2 * t[5] + n3 * t[7] + n4 * t[11];
    }
}
