/* vlm_solve.c: Biot-Savart influence of horseshoes (complex-step capable), AIC assembly, LU, Trefftz form.
 * Equations and conventions: vlm_solve.h. */
#include "vlm_solve.h"

#include <complex.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>

typedef double complex cplx;

extern void dgetrf_(const int *m, const int *n, double *a, const int *lda, int *ipiv, int *info);
extern void dgetrs_(const char *trans, const int *n, const int *nrhs, const double *a, const int *lda,
                    const int *ipiv, double *b, const int *ldb, int *info, size_t trans_len);
extern void dgemm_(const char *ta, const char *tb, const int *m, const int *n, const int *k, const double *alpha,
                   const double *a, const int *lda, const double *b, const int *ldb, const double *beta, double *c,
                   const int *ldc, size_t ta_len, size_t tb_len);
extern void dgemv_(const char *trans, const int *m, const int *n, const double *alpha, const double *a,
                   const int *lda, const double *x, const int *incx, const double *beta, double *y, const int *incy,
                   size_t trans_len);

/* The BLAS/LAPACK linked into the unit is OpenBLAS built single-threaded (cmake/Dependencies.cmake), whose
 * pool of work buffers has no lock of its own: FMI lets a host run different instances in different
 * threads, so every call into it holds this process-wide lock (uncontended: tens of nanoseconds). */
static pthread_mutex_t blas_lock = PTHREAD_MUTEX_INITIALIZER;
#define BLAS_LOCKED(call)                                                                                             \
    do {                                                                                                           \
        pthread_mutex_lock(&blas_lock);                                                                            \
        call;                                                                                                      \
        pthread_mutex_unlock(&blas_lock);                                                                          \
    } while (0)

#define VLM_H_CS 1e-20   /* complex step; any value far below sqrt(eps) works for an analytic kernel */
#define VLM_MACH_MAX 0.95

/* Velocity (times 4 pi) of the segment p1 -> p2 at p; adds to v. */
static void seg(const cplx p[3], const cplx p1[3], const cplx p2[3], cplx v[3])
{
    cplx r1[3], r2[3], r0[3];
    for (int i = 0; i < 3; ++i) {
        r1[i] = p[i] - p1[i];
        r2[i] = p[i] - p2[i];
        r0[i] = p2[i] - p1[i];
    }
    const cplx c[3] = {r1[1] * r2[2] - r1[2] * r2[1], r1[2] * r2[0] - r1[0] * r2[2], r1[0] * r2[1] - r1[1] * r2[0]};
    const cplx c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    const cplx q1 = r1[0] * r1[0] + r1[1] * r1[1] + r1[2] * r1[2], q2 = r2[0] * r2[0] + r2[1] * r2[1] + r2[2] * r2[2];
    /* On (or within round-off of) the segment's line the velocity is zero: |r1 x r2| <= 1e-10 |r1| |r2|.
     * The test must be relative to |r1| |r2|, not to the segment length: a force point on the far
     * extension of a short collinear segment (same chordwise row, straight wing panel) otherwise gets
     * round-off / round-off. */
    if (creal(c2) <= 1e-20 * creal(q1) * creal(q2)) return;
    const cplx n1 = csqrt(q1), n2 = csqrt(q2);
    const cplx k = (r0[0] * (r1[0] / n1 - r2[0] / n2) + r0[1] * (r1[1] / n1 - r2[1] / n2) +
                    r0[2] * (r1[2] / n1 - r2[2] / n2)) / c2;
    for (int i = 0; i < 3; ++i) v[i] += k * c[i];
}

/* Velocity (times 4 pi) of the semi-infinite line from a along +x at p, times sign; adds to v. */
static void semi(const cplx p[3], const cplx a[3], double sign, cplx v[3])
{
    const cplx rx = p[0] - a[0], ry = p[1] - a[1], rz = p[2] - a[2];
    const cplx d2 = ry * ry + rz * rz;
    const cplx r2 = rx * rx + d2;
    if (creal(d2) <= 1e-20 * creal(r2)) return;
    const cplx k = sign * (1.0 + rx / csqrt(r2)) / d2;
    v[1] += -k * rz;
    v[2] += k * ry;
}

/* Physical velocity at physical point x of the unit horseshoe (a, b) and its image, in the space
 * stretched by 1/beta (complex beta for the complex step). */
static void horseshoe(const double x[3], const double a[3], const double b[3], cplx beta, int image, cplx v[3])
{
    const cplx p[3] = {x[0] / beta, x[1], x[2]};
    const cplx pa[3] = {a[0] / beta, a[1], a[2]}, pb[3] = {b[0] / beta, b[1], b[2]};
    const cplx qa[3] = {a[0] / beta, -a[1], a[2]}, qb[3] = {b[0] / beta, -b[1], b[2]};
    v[0] = v[1] = v[2] = 0.0;
    seg(p, pa, pb, v);
    semi(p, pb, 1.0, v);
    semi(p, pa, -1.0, v);
    if (image) { /* infinity -> b' -> a' -> infinity */
        seg(p, qb, qa, v);
        semi(p, qa, 1.0, v);
        semi(p, qb, -1.0, v);
    }
    const double f = 1.0 / (4.0 * M_PI);
    v[0] *= f / beta;
    v[1] *= f;
    v[2] *= f;
}

/* Real-arithmetic twins of seg / semi / horseshoe (the factorisation path; same formulas and cut-offs). */
static void seg_r(const double p[3], const double p1[3], const double p2[3], double v[3])
{
    double r1[3], r2[3], r0[3];
    for (int i = 0; i < 3; ++i) {
        r1[i] = p[i] - p1[i];
        r2[i] = p[i] - p2[i];
        r0[i] = p2[i] - p1[i];
    }
    const double c[3] = {r1[1] * r2[2] - r1[2] * r2[1], r1[2] * r2[0] - r1[0] * r2[2], r1[0] * r2[1] - r1[1] * r2[0]};
    const double c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    const double q1 = r1[0] * r1[0] + r1[1] * r1[1] + r1[2] * r1[2], q2 = r2[0] * r2[0] + r2[1] * r2[1] + r2[2] * r2[2];
    if (c2 <= 1e-20 * q1 * q2) return;
    const double n1 = sqrt(q1), n2 = sqrt(q2);
    const double k = (r0[0] * (r1[0] / n1 - r2[0] / n2) + r0[1] * (r1[1] / n1 - r2[1] / n2) +
                      r0[2] * (r1[2] / n1 - r2[2] / n2)) / c2;
    for (int i = 0; i < 3; ++i) v[i] += k * c[i];
}

static void semi_r(const double p[3], const double a[3], double sign, double v[3])
{
    const double rx = p[0] - a[0], ry = p[1] - a[1], rz = p[2] - a[2];
    const double d2 = ry * ry + rz * rz, r2 = rx * rx + d2;
    if (d2 <= 1e-20 * r2) return;
    const double k = sign * (1.0 + rx / sqrt(r2)) / d2;
    v[1] += -k * rz;
    v[2] += k * ry;
}

static void horseshoe_r(const double x[3], const double a[3], const double b[3], double beta, int image, double v[3])
{
    const double p[3] = {x[0] / beta, x[1], x[2]};
    const double pa[3] = {a[0] / beta, a[1], a[2]}, pb[3] = {b[0] / beta, b[1], b[2]};
    v[0] = v[1] = v[2] = 0.0;
    seg_r(p, pa, pb, v);
    semi_r(p, pb, 1.0, v);
    semi_r(p, pa, -1.0, v);
    if (image) {
        const double qa[3] = {pa[0], -a[1], a[2]}, qb[3] = {pb[0], -b[1], b[2]};
        seg_r(p, qb, qa, v);
        semi_r(p, qa, 1.0, v);
        semi_r(p, qb, -1.0, v);
    }
    const double f = 1.0 / (4.0 * M_PI);
    v[0] *= f / beta;
    v[1] *= f;
    v[2] *= f;
}

void vlm_system_free(vlm_system *s)
{
    if (!s) return;
    free(s->lu);
    free(s->ipiv);
    free(s->dA);
    free(s->B);
    free(s->dB);
    free(s->Q);
    free(s->work);
    s->lu = s->dA = s->B = s->dB = s->Q = s->work = NULL;
    s->ipiv = NULL;
    s->n = s->ns = 0;
    s->have_d = 0;
}

/* 2-D velocity (y, z components) at (y, z) of a unit vortex along +x through (y0, z0). */
static void vort2d(double y, double z, double y0, double z0, double w[2])
{
    const double dy = y - y0, dz = z - z0, r2 = dy * dy + dz * dz;
    if (r2 <= 0.0) {
        w[0] = w[1] = 0.0;
        return;
    }
    /* x_hat x (0, dy, dz) = (0, -dz, dy) */
    w[0] = -dz / (2.0 * M_PI * r2);
    w[1] = dy / (2.0 * M_PI * r2);
}

/* ---- Column assembly (the default path): one source horseshoe at all 2 n targets (control points, then
 * force points) in structure-of-arrays form, so that the compiler vectorises the loops over targets.
 * Same formulas and cut-offs as seg_r / semi_r. Work is shared per lattice node (a bound-vortex end point,
 * where two trailing legs start): its inverse distance 1 / |P - node| to every target, and its trailing
 * leg, serve the bound segments and horseshoes of both strips that meet there, and the image node's
 * likewise. The results differ from horseshoe_r only in rounding (1 / |r| multiplied instead of divided,
 * the legs summed in another order). The cut-off is a 0/1 factor, not a branch (branches stop the
 * vectoriser): masked lanes (points on a vortex line) get their denominators raised by 1, so no infinity
 * or NaN is ever formed, and unmasked lanes are computed as without the mask (x + 0 and 1 x are exact). */

/* Velocity (times 4 pi) of the segment p1 -> p2 at the m targets (X, Y, Z stretched), given the inverse
 * distances i1, i2 of the targets to p1 and p2; adds to vx, vy, vz. */
static void seg_col(int m, const double *restrict X, const double *restrict Y, const double *restrict Z,
                    const double p1[3], const double p2[3], const double *restrict i1, const double *restrict i2,
                    double *restrict vx, double *restrict vy, double *restrict vz)
{
    const double ax = p1[0], ay = p1[1], az = p1[2], bx = p2[0], by = p2[1], bz = p2[2];
    const double r0x = bx - ax, r0y = by - ay, r0z = bz - az;
    for (int i = 0; i < m; ++i) {
        const double r1x = X[i] - ax, r1y = Y[i] - ay, r1z = Z[i] - az;
        const double r2x = X[i] - bx, r2y = Y[i] - by, r2z = Z[i] - bz;
        const double cx = r1y * r2z - r1z * r2y, cy = r1z * r2x - r1x * r2z, cz = r1x * r2y - r1y * r2x;
        const double c2 = cx * cx + cy * cy + cz * cz;
        const double q1 = r1x * r1x + r1y * r1y + r1z * r1z, q2 = r2x * r2x + r2y * r2y + r2z * r2z;
        const double on = c2 > 1e-20 * q1 * q2 ? 1.0 : 0.0, off = 1.0 - on;
        const double k = on *
                         (r0x * (r1x * i1[i] - r2x * i2[i]) + r0y * (r1y * i1[i] - r2y * i2[i]) +
                          r0z * (r1z * i1[i] - r2z * i2[i])) /
                         (c2 + off);
        vx[i] += k * cx;
        vy[i] += k * cy;
        vz[i] += k * cz;
    }
}

/* The node kernel's geometry for a target at r = (rx, ry, rz) from the node: d2 = ry^2 + rz^2, the cut-off
 * factor on (0 on the trailing leg's line, off = 1 - on) and ir = 1 / |r| (1 for a target on the node). Inline,
 * so that the loops of node_col and node_col_d_k stay straight-line code the vectoriser takes. */
static inline void node_geom(double rx, double ry, double rz, double *d2, double *on, double *off, double *ir)
{
    *d2 = ry * ry + rz * rz;
    const double r2 = rx * rx + *d2;
    *on = *d2 > 1e-20 * r2 ? 1.0 : 0.0;
    *off = 1.0 - *on;
    *ir = 1.0 / sqrt(r2 + (r2 > 0.0 ? 0.0 : 1.0));
}

/* Per-node data at the m targets: inverse distances to the node (inv) and, with image, to its mirror
 * image in y = 0 (invq; a target on a node gets 1, never used: its segments are cut off), and the
 * trailing legs T = semi(node) - semi(image node) (ty, tz; x component 0), i.e. the leg leaving the node
 * towards +x and the reversed image leg. A horseshoe (a, b) with its image then has legs T(b) - T(a):
 * semi(b) - semi(a) + semi(a') - semi(b') as in horseshoe_r. */
static void node_col(int m, const double *restrict X, const double *restrict Y, const double *restrict Z,
                     const double node[3], int image, double *restrict inv, double *restrict invq,
                     double *restrict ty, double *restrict tz)
{
    const double ax = node[0], ay = node[1], az = node[2];
    for (int i = 0; i < m; ++i) {
        const double rx = X[i] - ax, ry = Y[i] - ay, rz = Z[i] - az;
        double d2, on, off, ir;
        node_geom(rx, ry, rz, &d2, &on, &off, &ir);
        inv[i] = ir;
        const double k = on * (1.0 + rx * ir) / (d2 + off);
        ty[i] = -k * rz;
        tz[i] = k * ry;
    }
    if (!image) return;
    for (int i = 0; i < m; ++i) {
        const double rx = X[i] - ax, ry = Y[i] + ay, rz = Z[i] - az;
        double d2, on, off, ir;
        node_geom(rx, ry, rz, &d2, &on, &off, &ir);
        invq[i] = ir;
        const double k = on * (1.0 + rx * ir) / (d2 + off);
        ty[i] += k * rz;
        tz[i] -= k * ry;
    }
}

/* Mach derivatives of the column kernels (forward mode by hand). In the stretched space every x
 * coordinate is x / beta, so every relative vector has d r_x / d beta = s r_x with s = -1 / beta and
 * d r_y = d r_z = 0; the chain rule through the formulas of seg_col and node_col gives their exact
 * derivatives (the same cut-offs: a cut-off term has derivative 0, as in the complex step). */

/* seg_col and its derivative: adds the velocity to vx, vy, vz and d/dbeta of it to ux, uy, uz, given the
 * inverse distances i1, i2 and their derivatives j1, j2. */
static void seg_col_d(int m, const double *restrict X, const double *restrict Y, const double *restrict Z,
                      const double p1[3], const double p2[3], const double *restrict i1, const double *restrict i2,
                      const double *restrict j1, const double *restrict j2, double sb, double *restrict vx,
                      double *restrict vy, double *restrict vz, double *restrict ux, double *restrict uy,
                      double *restrict uz)
{
    const double ax = p1[0], ay = p1[1], az = p1[2], bx = p2[0], by = p2[1], bz = p2[2];
    const double r0x = bx - ax, r0y = by - ay, r0z = bz - az;
    for (int i = 0; i < m; ++i) {
        const double r1x = X[i] - ax, r1y = Y[i] - ay, r1z = Z[i] - az;
        const double r2x = X[i] - bx, r2y = Y[i] - by, r2z = Z[i] - bz;
        const double cx = r1y * r2z - r1z * r2y, cy = r1z * r2x - r1x * r2z, cz = r1x * r2y - r1y * r2x;
        const double c2 = cx * cx + cy * cy + cz * cz;
        const double q1 = r1x * r1x + r1y * r1y + r1z * r1z, q2 = r2x * r2x + r2y * r2y + r2z * r2z;
        const double on = c2 > 1e-20 * q1 * q2 ? 1.0 : 0.0, off = 1.0 - on;
        const double e1x = r1x * i1[i] - r2x * i2[i], e1y = r1y * i1[i] - r2y * i2[i], e1z = r1z * i1[i] - r2z * i2[i];
        const double num = r0x * e1x + r0y * e1y + r0z * e1z;
        /* d e1 = (s r1x i1 + r1x j1 - s r2x i2 - r2x j2, r1y j1 - r2y j2, r1z j1 - r2z j2), d r0x = s r0x */
        const double dnum = sb * r0x * e1x + r0x * (r1x * j1[i] - r2x * j2[i]) + r0y * (r1y * j1[i] - r2y * j2[i]) +
                            r0z * (r1z * j1[i] - r2z * j2[i]) + sb * r0x * (r1x * i1[i] - r2x * i2[i]);
        const double den = 1.0 / (c2 + off);
        const double k = on * num * den, dc2 = 2.0 * sb * (cy * cy + cz * cz); /* d cx = 0, d cy,z = s cy,z */
        const double dk = on * (dnum - num * den * dc2) * den;
        vx[i] += k * cx;
        vy[i] += k * cy;
        vz[i] += k * cz;
        ux[i] += dk * cx;
        uy[i] += dk * cy + k * sb * cy;
        uz[i] += dk * cz + k * sb * cz;
    }
}

/* node_col and its derivative: e holds inv, invq, ty, tz (as node_col) and then their derivatives
 * (4 more arrays of m). */
static void node_col_d_k(int m, const double *restrict X, const double *restrict Y, const double *restrict Z,
                         const double node[3], int image, double sb, double *restrict inv, double *restrict invq,
                         double *restrict ty, double *restrict tz, double *restrict dinv, double *restrict dinvq,
                         double *restrict dty, double *restrict dtz)
{
    const double ax = node[0], ay = node[1], az = node[2];
    /* the node (two loops without a branch inside, so that both vectorise) */
    for (int i = 0; i < m; ++i) {
        const double rx = X[i] - ax, ry = Y[i] - ay, rz = Z[i] - az;
        double d2, on, off, ir;
        node_geom(rx, ry, rz, &d2, &on, &off, &ir);
        const double dir = -sb * rx * rx * ir * ir * ir; /* d r2 = 2 s rx^2 */
        inv[i] = ir;
        dinv[i] = dir;
        const double den = 1.0 / (d2 + off);
        const double k = on * (1.0 + rx * ir) * den, dk = on * (sb * rx * ir + rx * dir) * den;
        ty[i] = -k * rz;
        tz[i] = k * ry;
        dty[i] = -dk * rz;
        dtz[i] = dk * ry;
    }
    if (!image) return;
    /* its image: y -> -y, the leg reversed */
    for (int i = 0; i < m; ++i) {
        const double rx = X[i] - ax, ry = Y[i] + ay, rz = Z[i] - az;
        double d2, on, off, ir;
        node_geom(rx, ry, rz, &d2, &on, &off, &ir);
        const double dir = -sb * rx * rx * ir * ir * ir;
        invq[i] = ir;
        dinvq[i] = dir;
        const double den = 1.0 / (d2 + off);
        const double k = on * (1.0 + rx * ir) * den, dk = on * (sb * rx * ir + rx * dir) * den;
        ty[i] += k * rz;
        tz[i] -= k * ry;
        dty[i] += dk * rz;
        dtz[i] -= dk * ry;
    }
}

static void node_col_d(int m, const double *X, const double *Y, const double *Z, const double node[3], int image,
                       double sb, double *e)
{
    node_col_d_k(m, X, Y, Z, node, image, sb, e, e + m, e + 2 * m, e + 3 * m, e + 4 * m, e + 5 * m, e + 6 * m,
                 e + 7 * m);
}

/* A column's legs: v = (0, tby - tay, tbz - taz). */
static void col_legs(int m, const double *restrict tby, const double *restrict tay, const double *restrict tbz,
                     const double *restrict taz, double *restrict vx, double *restrict vy, double *restrict vz)
{
    for (int i = 0; i < m; ++i) {
        vx[i] = 0.0;
        vy[i] = tby[i] - tay[i];
        vz[i] = tbz[i] - taz[i];
    }
}

/* Scales a column's velocities (x by 1 / (4 pi beta), y and z by 1 / (4 pi), as horseshoe_r) and stores
 * the normal wash at the n control points (col) and the velocities at the n force points (bx, by, bz). */
static void col_store(int n, const double *restrict Nx, const double *restrict Ny, const double *restrict Nz,
                      const double *restrict vx, const double *restrict vy, const double *restrict vz, double fx,
                      double f, double *restrict col, double *restrict bx, double *restrict by, double *restrict bz)
{
    for (int i = 0; i < n; ++i) col[i] = Nx[i] * (vx[i] * fx) + Ny[i] * (vy[i] * f) + Nz[i] * (vz[i] * f);
    for (int i = 0; i < n; ++i) {
        bx[i] = vx[n + i] * fx;
        by[i] = vy[n + i] * f;
        bz[i] = vz[n + i] * f;
    }
}

static int same_point(const double p[3], const double q[3]) { return p[0] == q[0] && p[1] == q[1] && p[2] == q[2]; }

/* Assembles A (column-major into s->lu) and B by columns, strip by strip, or with deriv their Mach
 * derivatives dA/dbeta (column-major into s->dA) and dB/dbeta (s->dB) instead. The outboard nodes of a
 * strip are the inboard nodes of the next strip of the same surface when the points agree exactly (they
 * do for vlm_geom_build, which evaluates both from the same section call), so their node data are reused.
 * Returns 0 or -1 (no memory). */
static int assemble_columns(vlm_system *s, const vlm_geom *g, int image, int deriv)
{
    const int n = g->n_panel, mt = 2 * n;
    int cmax = 1;
    for (int st = 0; st < g->n_strip; ++st)
        if (g->strip[st].count > cmax) cmax = g->strip[st].count;
    /* targets X Y Z (3 mt), control-point normals (3 n), one column v and its derivative (6 mt), node data
     * of the inboard and outboard edges of a strip per chordwise panel (inv, invq, ty, tz: 4 mt; with deriv
     * their derivatives: 4 mt more) */
    const size_t per_node = (deriv ? 8 : 4) * (size_t)mt;
    double *buf = malloc(((size_t)mt * 9 + 3 * (size_t)n + 2 * per_node * (size_t)cmax) * sizeof(double));
    if (!buf) return -1;
    double *X = buf, *Y = X + mt, *Z = Y + mt, *vx = Z + mt, *vy = vx + mt, *vz = vy + mt;
    double *ux = vz + mt, *uy = ux + mt, *uz = uy + mt;
    double *Nx = uz + mt, *Ny = Nx + n, *Nz = Ny + n, *Ea = Nz + n, *Eb = Ea + per_node * cmax;
    const double beta = s->beta, f = 1.0 / (4.0 * M_PI), fx = f / beta, sb = -1.0 / beta;
    for (int i = 0; i < n; ++i) {
        const vlm_panel *p = &g->panel[i];
        X[i] = p->c[0] / beta, Y[i] = p->c[1], Z[i] = p->c[2];
        X[n + i] = p->f[0] / beta, Y[n + i] = p->f[1], Z[n + i] = p->f[2];
        Nx[i] = p->n[0], Ny[i] = p->n[1], Nz[i] = p->n[2];
    }
    for (int st = 0; st < g->n_strip; ++st) {
        const vlm_strip *sp = &g->strip[st];
        const vlm_panel *pp = g->panel + sp->first;
        /* inboard node data: the previous strip's outboard data (in Ea after the swap) if the nodes agree */
        int shared = st > 0 && g->strip[st - 1].surf == sp->surf && g->strip[st - 1].count == sp->count;
        for (int k = 0; shared && k < sp->count; ++k) shared = same_point(pp[k].a, g->panel[g->strip[st - 1].first + k].b);
        for (int k = 0; k < sp->count; ++k) {
            double *ea = Ea + per_node * k, *eb = Eb + per_node * k; /* inv, invq, ty, tz (, derivatives) */
            const double a[3] = {pp[k].a[0] / beta, pp[k].a[1], pp[k].a[2]};
            const double b[3] = {pp[k].b[0] / beta, pp[k].b[1], pp[k].b[2]};
            const double qa[3] = {a[0], -a[1], a[2]}, qb[3] = {b[0], -b[1], b[2]};
            const int j = sp->first + k;
            const size_t nn = (size_t)n * (size_t)n;
            if (!deriv) {
                if (!shared) node_col(mt, X, Y, Z, a, image, ea, ea + mt, ea + 2 * mt, ea + 3 * mt);
                node_col(mt, X, Y, Z, b, image, eb, eb + mt, eb + 2 * mt, eb + 3 * mt);
                col_legs(mt, eb + 2 * mt, ea + 2 * mt, eb + 3 * mt, ea + 3 * mt, vx, vy, vz);
                seg_col(mt, X, Y, Z, a, b, ea, eb, vx, vy, vz);
                if (image) seg_col(mt, X, Y, Z, qb, qa, eb + mt, ea + mt, vx, vy, vz); /* b' -> a' */
                double *bx = s->B + (size_t)j * n;
                col_store(n, Nx, Ny, Nz, vx, vy, vz, fx, f, s->lu + (size_t)j * n, bx, bx + nn, bx + 2 * nn);
                continue;
            }
            if (!shared) node_col_d(mt, X, Y, Z, a, image, sb, ea);
            node_col_d(mt, X, Y, Z, b, image, sb, eb);
            col_legs(mt, eb + 2 * mt, ea + 2 * mt, eb + 3 * mt, ea + 3 * mt, vx, vy, vz);
            col_legs(mt, eb + 6 * mt, ea + 6 * mt, eb + 7 * mt, ea + 7 * mt, ux, uy, uz);
            seg_col_d(mt, X, Y, Z, a, b, ea, eb, ea + 4 * mt, eb + 4 * mt, sb, vx, vy, vz, ux, uy, uz);
            if (image)
                seg_col_d(mt, X, Y, Z, qb, qa, eb + mt, ea + mt, eb + 5 * mt, ea + 5 * mt, sb, vx, vy, vz, ux, uy, uz);
            /* d(vx f / beta) = (dvx - vx / beta) f / beta; y and z scale by the constant f */
            for (int i = 0; i < mt; ++i) ux[i] += sb * vx[i];
            double *bx = s->dB + (size_t)j * n;
            col_store(n, Nx, Ny, Nz, ux, uy, uz, fx, f, s->dA + (size_t)j * n, bx, bx + nn, bx + 2 * nn);
        }
        double *t = Ea;
        Ea = Eb;
        Eb = t;
    }
    free(buf);
    return 0;
}

/* The direct assembly: horseshoe_r for every (target, source) pair (the reference the column path is tested
 * against). */
static void assemble_direct(vlm_system *s, const vlm_geom *g, int image)
{
    const int n = g->n_panel;
    for (int j = 0; j < n; ++j) {
        const vlm_panel *pj = &g->panel[j];
        for (int i = 0; i < n; ++i) {
            const vlm_panel *pi = &g->panel[i];
            double v[3];
            horseshoe_r(pi->c, pj->a, pj->b, s->beta, image, v);
            s->lu[(size_t)j * n + i] = pi->n[0] * v[0] + pi->n[1] * v[1] + pi->n[2] * v[2];
            horseshoe_r(pi->f, pj->a, pj->b, s->beta, image, v);
            for (int c = 0; c < 3; ++c) s->B[((size_t)c * n + j) * n + i] = v[c];
        }
    }
}

int vlm_system_build(vlm_system *s, const vlm_geom *g, double mach, int image, char *err, size_t err_len)
{
    return vlm_system_build_with(s, g, mach, image, VLM_ASSEMBLY_COLUMNS, err, err_len);
}

/* 1 with a message if the Prandtl-Glauert model does not cover mach. */
static int mach_refused(double mach, char *err, size_t err_len)
{
    if (mach >= 0.0 && mach < VLM_MACH_MAX) return 0;
    snprintf(err, err_len, "vlm: Mach number %g outside [0, %g) of the Prandtl-Glauert model", mach, VLM_MACH_MAX);
    return 1;
}

/* Assembles A, B and the Trefftz form into the system's memory (allocated for g) and factorises A. On
 * failure the system is freed. */
static int system_fill(vlm_system *s, const vlm_geom *g, double mach, int image, int assembly, char *err,
                       size_t err_len)
{
    const int n = g->n_panel, ns = g->n_strip;
    s->have_d = 0;
    s->beta = sqrt(1.0 - mach * mach);
    s->image = image;
    s->assembly = assembly;
    if (assembly == VLM_ASSEMBLY_DIRECT)
        assemble_direct(s, g, image);
    else if (assemble_columns(s, g, image, 0)) {
        vlm_system_free(s);
        snprintf(err, err_len, "vlm: out of memory for the %d x %d influence matrices", n, n);
        return -1;
    }
    for (int m = 0; m < ns; ++m) {
        const vlm_strip *sm = &g->strip[m];
        const double ym = 0.5 * (sm->pa[1] + sm->pb[1]), zm = 0.5 * (sm->pa[2] + sm->pb[2]);
        const double ly = sm->pb[1] - sm->pa[1], lz = sm->pb[2] - sm->pa[2];
        for (int k = 0; k < ns; ++k) {
            const vlm_strip *sk = &g->strip[k];
            double w[2] = {0.0, 0.0}, t[2];
            vort2d(ym, zm, sk->pb[1], sk->pb[2], t);
            w[0] += t[0], w[1] += t[1];
            vort2d(ym, zm, sk->pa[1], sk->pa[2], t);
            w[0] -= t[0], w[1] -= t[1];
            if (image) {
                vort2d(ym, zm, -sk->pa[1], sk->pa[2], t);
                w[0] += t[0], w[1] += t[1];
                vort2d(ym, zm, -sk->pb[1], sk->pb[2], t);
                w[0] -= t[0], w[1] -= t[1];
            }
            /* (w x l) . x_hat with w = (0, wy, wz), l = (0, ly, lz) */
            s->Q[(size_t)m * ns + k] = w[0] * lz - w[1] * ly;
        }
    }
    int info = 0;
    BLAS_LOCKED(dgetrf_(&n, &n, s->lu, &n, s->ipiv, &info));
    if (info != 0) {
        snprintf(err, err_len, "vlm: influence matrix is singular (dgetrf info %d) for %d panels at Mach %g", info, n, mach);
        vlm_system_free(s);
        return -1;
    }
    return 0;
}

int vlm_system_build_with(vlm_system *s, const vlm_geom *g, double mach, int image, int assembly, char *err,
                          size_t err_len)
{
    s->lu = s->dA = s->B = s->dB = s->Q = s->work = NULL;
    s->ipiv = NULL;
    s->n = s->ns = 0;
    s->have_d = 0;
    if (mach_refused(mach, err, err_len))
        return -1;
    const int n = g->n_panel, ns = g->n_strip;
    const size_t nn = (size_t)n * (size_t)n;
    s->lu = malloc(nn * sizeof(double));
    s->B = malloc(3 * nn * sizeof(double));
    s->Q = malloc((size_t)ns * (size_t)ns * sizeof(double));
    s->ipiv = malloc((size_t)n * sizeof(int));
    s->work = malloc((size_t)n * sizeof(double));
    if (!s->lu || !s->B || !s->Q || !s->ipiv || !s->work) {
        vlm_system_free(s);
        snprintf(err, err_len, "vlm: out of memory for the %d x %d influence matrices", n, n);
        return -1;
    }
    s->n = n;
    s->ns = ns;
    return system_fill(s, g, mach, image, assembly, err, err_len);
}

int vlm_system_rebuild(vlm_system *s, const vlm_geom *g, double mach, int image, int assembly, char *err,
                       size_t err_len)
{
    if (!s->lu || s->n != g->n_panel || s->ns != g->n_strip) {
        vlm_system_free(s);
        return vlm_system_build_with(s, g, mach, image, assembly, err, err_len);
    }
    if (mach_refused(mach, err, err_len)) {
        vlm_system_free(s);
        return -1;
    }
    return system_fill(s, g, mach, image, assembly, err, err_len);
}

int vlm_system_mach_derivatives(vlm_system *s, const vlm_geom *g)
{
    if (s->have_d) return 0;
    const int n = s->n;
    const size_t nn = (size_t)n * (size_t)n;
    if (!s->dA) s->dA = malloc(nn * sizeof(double));
    if (!s->dB) s->dB = malloc(3 * nn * sizeof(double));
    if (!s->dA || !s->dB) {
        free(s->dA);
        free(s->dB);
        s->dA = s->dB = NULL;
        return -1;
    }
    if (s->assembly != VLM_ASSEMBLY_DIRECT) {
        if (assemble_columns(s, g, s->image, 1)) {
            free(s->dA);
            free(s->dB);
            s->dA = s->dB = NULL;
            return -1;
        }
        s->have_d = 1;
        return 0;
    }
    const cplx beta = s->beta + VLM_H_CS * I;
    for (int j = 0; j < n; ++j) {
        const vlm_panel *pj = &g->panel[j];
        for (int i = 0; i < n; ++i) {
            const vlm_panel *pi = &g->panel[i];
            cplx v[3];
            horseshoe(pi->c, pj->a, pj->b, beta, s->image, v);
            const cplx aij = pi->n[0] * v[0] + pi->n[1] * v[1] + pi->n[2] * v[2];
            s->dA[(size_t)j * n + i] = cimag(aij) / VLM_H_CS;
            horseshoe(pi->f, pj->a, pj->b, beta, s->image, v);
            for (int c = 0; c < 3; ++c) s->dB[((size_t)c * n + j) * n + i] = cimag(v[c]) / VLM_H_CS;
        }
    }
    s->have_d = 1;
    return 0;
}

int vlm_system_solve(const vlm_system *s, double *b, int nrhs)
{
    int info = 0;
    const char tr = 'N';
    BLAS_LOCKED(dgetrs_(&tr, &s->n, &nrhs, s->lu, &s->n, s->ipiv, b, &s->n, &info, 1));
    return info == 0 ? 0 : -1;
}

/* y (n) += M x for the column-major n x n M (BLAS dgemv). */
static void gemv_add(const double *M, const double *x, double *y, int n)
{
    const char tr = 'N';
    const double one = 1.0;
    const int inc = 1;
    BLAS_LOCKED(dgemv_(&tr, &n, &n, &one, M, &n, x, &inc, &one, y, &inc, 1));
}

void vlm_induced(const vlm_system *s, const double *gamma, double *w, int use_dB)
{
    const int n = s->n;
    const double *M = use_dB ? s->dB : s->B;
    double *t = s->work;
    for (int c = 0; c < 3; ++c) {
        for (int i = 0; i < n; ++i) t[i] = 0.0;
        gemv_add(M + (size_t)c * n * n, gamma, t, n);
        for (int i = 0; i < n; ++i) w[3 * i + c] += t[i];
    }
}

void vlm_induced_n(const vlm_system *s, const double *gamma, int nd, double *w, double *tmp, int use_dB)
{
    const int n = s->n;
    const double *M = use_dB ? s->dB : s->B;
    const char tr = 'N';
    const double one = 1.0, zero = 0.0;
    for (int c = 0; c < 3; ++c) {
        BLAS_LOCKED(dgemm_(&tr, &tr, &n, &nd, &n, &one, M + (size_t)c * n * n, &n, gamma, &n, &zero, tmp, &n, 1, 1));
        for (int d = 0; d < nd; ++d)
            for (int i = 0; i < n; ++i) w[(size_t)d * 3 * n + 3 * i + c] += tmp[(size_t)d * n + i];
    }
}

void vlm_dA_times(const vlm_system *s, const double *gamma, double *y)
{
    gemv_add(s->dA, gamma, y, s->n);
}

double vlm_trefftz(const vlm_system *s, const double *g1, const double *g2)
{
    double acc = 0.0;
    for (int m = 0; m < s->ns; ++m) {
        double r = 0.0;
        for (int k = 0; k < s->ns; ++k) r += s->Q[(size_t)m * s->ns + k] * g2[k];
        acc += g1[m] * r;
    }
    return acc;
}

void vlm_strip_gamma(const vlm_geom *g, const double *gamma, double *gs)
{
    for (int m = 0; m < g->n_strip; ++m) {
        double acc = 0.0;
        for (int k = 0; k < g->strip[m].count; ++k) acc += gamma[g->strip[m].first + k];
        gs[m] = acc;
    }
}
