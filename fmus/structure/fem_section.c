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
    /* sqrt, not hypot: section coordinates are metres (no overflow or underflow to guard against), and
     * glibc 2.35 gave hypot a new symbol version, which would stop Structure.so loading on glibc 2.34
     * (RHEL 9); fmu.Structure.glibc checks it. */
    const double dx = b[0] - a[0], dz = b[1] - a[1];
    const double l = sqrt(dx * dx + dz * dz);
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

static double shear_moment(const fem_sgeom *g, const double *xe, const fem_props *p, const double *dxe,
                           const fem_props *dp, double sx, double sz, double *dmom, double qe[FEM_N_WALL][2],
                           double dqe[FEM_N_WALL][2]);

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
    fem_section_shear_centre(g, xe, p, &p->xi_s, &p->zeta_s);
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
    double dm;
    shear_moment(g, xe, p, dxe, dp, 0.0, 1.0, &dm, NULL, NULL);
    dp->xi_s = dm;
    shear_moment(g, xe, p, dxe, dp, 1.0, 0.0, &dm, NULL, NULL);
    dp->zeta_s = -dm;
}

/* Moment about the origin of the closed-cell shear flow for a unit shear (sx, sz), and its derivative along
 * (dxe, dp) when dxe != NULL (forward differentiation of every line). With qe != NULL also the flow at the
 * two end points of every wall, positive from pa to pb (and its derivative into dqe when dxe != NULL). */
static double shear_moment(const fem_sgeom *g, const double *xe, const fem_props *p, const double *dxe,
                           const fem_props *dp, double sx, double sz, double *dmom, double qe[FEM_N_WALL][2],
                           double dqe[FEM_N_WALL][2])
{
    /* Megson's coefficients with x = xi, y = zeta: q_b = -az Q_zeta - ax Q_xi. */
    const double ixx = p->i_zz, iyy = p->i_xx, ixy = p->i_xz, det = ixx * iyy - ixy * ixy;
    const double az = (sz * iyy - sx * ixy) / det, ax = (sx * ixx - sz * ixy) / det;
    double daz = 0.0, dax = 0.0;
    if (dxe) {
        const double dixx = dp->i_zz, diyy = dp->i_xx, dixy = dp->i_xz;
        const double ddet = dixx * iyy + ixx * diyy - 2.0 * ixy * dixy;
        daz = ((sz * diyy - sx * dixy) - az * ddet) / det;
        dax = ((sx * dixx - sz * dixy) - ax * ddet) / det;
    }
    /* Contour: upper skin front -> rear, rear web top -> bottom, lower skin rear -> front, front web up. */
    static const int order[FEM_N_WALL] = {0, 1, 2, FEM_W_REAR, 5, 4, 3, FEM_W_FRONT};
    static const int reversed[FEM_N_WALL] = {0, 0, 0, 1, 1, 1, 1, 0};
    double q = 0.0, m_b = 0.0, phi = 0.0, inv_t = 0.0, a2 = 0.0;
    double dq = 0.0, dm_b = 0.0, dphi = 0.0, dinv_t = 0.0;
    const double dxc = dxe ? dp->xi_c : 0.0, dzc = dxe ? dp->zeta_c : 0.0;
    for (int k = 0; k < FEM_N_WALL; ++k) {
        const int w = order[k], rev = reversed[k];
        const double *a = rev ? g->pb[w] : g->pa[w], *b = rev ? g->pa[w] : g->pb[w];
        const double t = xe[w], len = g->len[w], dt = dxe ? dxe[w] : 0.0;
        const int n = w < FEM_N_SKIN ? g->n_str[w] : 0;
        const double area = w < FEM_N_SKIN ? xe[FEM_N_WALL + w] : 0.0;
        const double darea = (w < FEM_N_SKIN && dxe) ? dxe[FEM_N_WALL + w] : 0.0;
        const double ux = (b[0] - a[0]) / len, uz = (b[1] - a[1]) / len;
        const double arm = a[0] * uz - a[1] * ux; /* x dy - y dx per unit length, constant on the wall */
        a2 += arm * len;
        inv_t += len / t;
        dinv_t -= len * dt / (t * t);
        /* Contour-direction flow at the wall's first point (its own pa, or pb when reversed). */
        if (qe) qe[w][rev] = rev ? -q : q;
        if (qe && dxe) dqe[w][rev] = rev ? -dq : dq;
        /* Pieces between booms: boom j sits at (j + 1/2) / n of the wall (in the wall's own direction). */
        double f0 = 0.0;
        for (int j = 0; j <= n; ++j) {
            const double f1 = j < n ? (j + 0.5) / n : 1.0;
            const double l = (f1 - f0) * len;
            const double xa = a[0] + (b[0] - a[0]) * f0 - p->xi_c, za = a[1] + (b[1] - a[1]) * f0 - p->zeta_c;
            /* q(s) = q - t (az (za s + uz s^2/2) + ax (xa s + ux s^2/2)), s in [0, l]. */
            const double cm_z = za * 0.5 * l + uz * l * l / 8.0, cm_x = xa * 0.5 * l + ux * l * l / 8.0;
            const double c1_z = za * l + uz * l * l / 2.0, c1_x = xa * l + ux * l * l / 2.0;
            const double qm = q - t * (az * cm_z + ax * cm_x);
            const double q1 = q - t * (az * c1_z + ax * c1_x);
            const double iq = l * (q + 4.0 * qm + q1) / 6.0;
            m_b += arm * iq;
            phi += iq / t;
            if (dxe) {
                /* d(za) = -d(zeta_c), d(xa) = -d(xi_c). */
                const double dqm = dq - dt * (az * cm_z + ax * cm_x) -
                                   t * (daz * cm_z + dax * cm_x - az * dzc * 0.5 * l - ax * dxc * 0.5 * l);
                const double dq1 = dq - dt * (az * c1_z + ax * c1_x) - t * (daz * c1_z + dax * c1_x - az * dzc * l - ax * dxc * l);
                const double diq = l * (dq + 4.0 * dqm + dq1) / 6.0;
                dm_b += arm * diq;
                dphi += diq / t - iq * dt / (t * t);
                dq = dq1;
            }
            q = q1;
            if (j < n) {
                const double xb = a[0] + (b[0] - a[0]) * f1 - p->xi_c, zb = a[1] + (b[1] - a[1]) * f1 - p->zeta_c;
                q -= area * (az * zb + ax * xb);
                if (dxe) dq -= darea * (az * zb + ax * xb) + area * (daz * zb + dax * xb - az * dzc - ax * dxc);
            }
            f0 = f1;
        }
        if (qe) qe[w][!rev] = rev ? -q : q;
        if (qe && dxe) dqe[w][!rev] = rev ? -dq : dq;
    }
    const double q0 = -phi / inv_t;
    const double dq0 = dxe ? -dphi / inv_t + phi * dinv_t / (inv_t * inv_t) : 0.0;
    if (dxe) *dmom = dm_b + dq0 * a2;
    if (qe)
        for (int w = 0; w < FEM_N_WALL; ++w) {
            const double sg = fem_section_wall_ccw(w);
            for (int k = 0; k < 2; ++k) {
                qe[w][k] += sg * q0;
                if (dxe) dqe[w][k] += sg * dq0;
            }
        }
    return m_b + q0 * a2;
}

int fem_section_wall_ccw(int wall) { return (wall < FEM_N_CP || wall == FEM_W_FRONT) ? 1 : -1; }

void fem_section_shear_flow(const fem_sgeom *g, const double *xe, const fem_props *p, const double *dxe,
                            const fem_props *dp, double q[2][FEM_N_WALL][2], double dq[2][FEM_N_WALL][2])
{
    double dm;
    shear_moment(g, xe, p, dxe, dp, 1.0, 0.0, &dm, q[0], dxe ? dq[0] : NULL);
    shear_moment(g, xe, p, dxe, dp, 0.0, 1.0, &dm, q[1], dxe ? dq[1] : NULL);
}

void fem_section_shear_centre(const fem_sgeom *g, const double *xe, const fem_props *p, double *xi_s,
                              double *zeta_s)
{
    /* A vertical unit force at xi_s has moment xi_s about the origin; a chordwise one at zeta_s has -zeta_s. */
    *xi_s = shear_moment(g, xe, p, NULL, NULL, 0.0, 1.0, NULL, NULL, NULL);
    *zeta_s = -shear_moment(g, xe, p, NULL, NULL, 1.0, 0.0, NULL, NULL, NULL);
}
