/* planform.c: a320 planform data and the geometry of the shared wing description (see planform.h).
 *
 * Data source: ../shared/A320.md (sections, box, HTP, other parts), checked against SPEC.md's S_ref,
 * span and MAC by tests/physics/test_planform.c. Camber: NACA 4-digit mean line m = 0.02 at p = 0.4.
 */
#include "planform.h"

#include <math.h>
#include <stddef.h>

#define DEG (M_PI / 180.0)

static pf_section wsec(double y, double x_le, double chord, double z, double tc, double twist_deg, double fs,
                       double rs)
{
    pf_section s;
    s.y = y;
    s.x_le = x_le;
    s.z = z;
    s.chord = chord;
    s.tc = tc;
    s.twist = twist_deg * DEG;
    s.camber = 0.02;
    s.camber_pos = 0.4;
    s.front_spar = fs;
    s.rear_spar = rs;
    return s;
}

static double lerp(double a, double b, double f) { return a + (b - a) * f; }

static pf_section blend(const pf_section *a, const pf_section *b, double y)
{
    double f = (b->y > a->y) ? (y - a->y) / (b->y - a->y) : 0.0;
    pf_section s;
    s.y = y;
    s.x_le = lerp(a->x_le, b->x_le, f);
    s.z = lerp(a->z, b->z, f);
    s.chord = lerp(a->chord, b->chord, f);
    s.tc = lerp(a->tc, b->tc, f);
    s.twist = lerp(a->twist, b->twist, f);
    s.camber = lerp(a->camber, b->camber, f);
    s.camber_pos = lerp(a->camber_pos, b->camber_pos, f);
    s.front_spar = lerp(a->front_spar, b->front_spar, f);
    s.rear_spar = lerp(a->rear_spar, b->rear_spar, f);
    return s;
}

void pf_a320(pf_aircraft *ac)
{
    pf_wing *w = &ac->wing;
    /* Spar positions are given at side of body / kink / tip (11/57, 15/66, 27/56 % chord); the centreline
     * values are extrapolated linearly from side of body and kink so that the side of body gets 11/57. */
    const double y_sob = 1.98, y_kink = 6.0;
    const double f = (0.0 - y_sob) / (y_kink - y_sob);
    const double fs0 = lerp(0.11, 0.15, f), rs0 = lerp(0.57, 0.66, f);
    w->sec[0] = wsec(0.0, 12.50, 6.61, -1.20, 0.155, 3.5, fs0, rs0);
    w->sec[1] = wsec(6.0, 15.96, 3.95, -0.68, 0.125, 1.0, 0.15, 0.66);
    w->sec[2] = wsec(17.035, 21.75, 1.40, 0.29, 0.108, -1.5, 0.27, 0.56);
    w->y_sob = y_sob;

    /* HTP: 31.0 m^2, span 12.45 m, root chord 3.83 m, tip 1.15 m, quarter-chord sweep 29 deg,
     * dihedral 6 deg, root LE at x = 31.40, z = 0.60, symmetric t/c 0.10. */
    pf_htp *h = &ac->htp;
    const double bh2 = 12.45 / 2.0, cr = 3.83, ct = 1.15;
    const double x_le_tip = 31.40 + 0.25 * cr + bh2 * tan(29.0 * DEG) - 0.25 * ct;
    h->root = wsec(0.0, 31.40, cr, 0.60, 0.10, 0.0, 0.0, 0.0);
    h->tip = wsec(bh2, x_le_tip, ct, 0.60 + bh2 * tan(6.0 * DEG), 0.10, 0.0, 0.0, 0.0);
    h->root.camber = h->tip.camber = 0.0;
    h->root.camber_pos = h->tip.camber_pos = 0.0;
    h->x_pivot = 31.40 + 0.25 * cr;
    h->z_pivot = 0.60;

    ac->s_ref = 122.41; /* SPEC.md Table 1 (the planform's own area is within 0.3 %: test_planform) */
    ac->b_ref = 34.07;
    /* MAC, its station and leading edge from the planform (compound-wing method: pf_wing_reference); the
     * moment reference point is 25 % of it (A320.md: c_mac 4.179 m, x_le 16.164 m, x_ref 17.209 m) */
    pf_wing_reference(w, NULL, NULL, &ac->c_ref, &ac->y_mac, &ac->x_mac_le);
    ac->x_ref = pf_x_mac(ac, 0.25);
    ac->z_ref = 0.0;
    ac->s_vtp = 21.5;
    ac->tc_vtp = 0.10;
    ac->l_fus = 37.57;
    ac->d_fus = 3.95;
    ac->l_nac = 4.4;
    ac->d_nac = 2.0;
    ac->n_nac = 2;
}

void pf_wing_at(const pf_wing *w, double y, pf_section *s)
{
    if (y <= w->sec[0].y) {
        *s = w->sec[0];
        s->y = y;
    } else if (y <= w->sec[1].y) {
        *s = blend(&w->sec[0], &w->sec[1], y);
    } else if (y <= w->sec[2].y) {
        *s = blend(&w->sec[1], &w->sec[2], y);
    } else {
        *s = w->sec[2];
        s->y = y;
    }
}

void pf_htp_at(const pf_htp *h, double y, pf_section *s)
{
    if (y <= h->root.y)
        *s = h->root;
    else if (y >= h->tip.y)
        *s = h->tip;
    else
        *s = blend(&h->root, &h->tip, y);
    s->y = y;
}

/* Exact integrals over the piecewise-linear chord c(y) on each panel (compound-wing method, A320.md; e.g.
 * Torenbeek, Synthesis of Subsonic Airplane Design, app. A: each trapezoid's MAC, station and MAC leading
 * edge averaged with the panel area as the weight, which equals the area-weighted integrals):
 *   S = 2 int c dy,  c_mac = (2/S) int c^2 dy,  y_mac = (2/S) int c y dy,  x_le,mac = (2/S) int c x_le dy. */
void pf_wing_reference(const pf_wing *w, double *area, double *span, double *mac, double *y_mac, double *x_mac)
{
    double S = 0.0, C2 = 0.0, CY = 0.0, CX = 0.0;
    for (int k = 0; k + 1 < PF_N_WSEC; ++k) {
        const pf_section *a = &w->sec[k], *b = &w->sec[k + 1];
        const double L = b->y - a->y;
        /* Gauss-Legendre, 3 points: exact for the (at most quadratic) polynomial integrands here. */
        static const double gx[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
        static const double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
        for (int q = 0; q < 3; ++q) {
            const double t = 0.5 * (1.0 + gx[q]), wq = 0.5 * gw[q] * L;
            const double c = lerp(a->chord, b->chord, t), y = lerp(a->y, b->y, t);
            const double x = lerp(a->x_le, b->x_le, t);
            S += wq * c;
            C2 += wq * c * c;
            CY += wq * c * y;
            CX += wq * c * x;
        }
    }
    if (area) *area = 2.0 * S;
    if (span) *span = 2.0 * w->sec[PF_N_WSEC - 1].y;
    if (mac) *mac = C2 / S;
    if (y_mac) *y_mac = CY / S;
    if (x_mac) *x_mac = CX / S;
}

double pf_x_mac(const pf_aircraft *ac, double fraction) { return ac->x_mac_le + fraction * ac->c_ref; }

double pf_mac_fraction(const pf_aircraft *ac, double x) { return (x - ac->x_mac_le) / ac->c_ref; }

static void box_point(const pf_section *s, double p[3])
{
    p[0] = s->x_le + 0.5 * (s->front_spar + s->rear_spar) * s->chord;
    p[1] = s->y;
    p[2] = s->z;
}

void pf_box_axis_at(const pf_wing *w, double y, double p[3], double e[3])
{
    pf_section a, b;
    double ya, yb;
    if (y <= w->sec[1].y) {
        ya = w->y_sob;
        yb = w->sec[1].y;
    } else {
        ya = w->sec[1].y;
        yb = w->sec[2].y;
    }
    pf_wing_at(w, ya, &a);
    pf_wing_at(w, yb, &b);
    double pa[3], pb[3];
    box_point(&a, pa);
    box_point(&b, pb);
    const double f = (y - ya) / (yb - ya);
    double d[3], n = 0.0;
    for (int i = 0; i < 3; ++i) {
        p[i] = lerp(pa[i], pb[i], f);
        d[i] = pb[i] - pa[i];
        n += d[i] * d[i];
    }
    n = sqrt(n);
    if (e)
        for (int i = 0; i < 3; ++i) e[i] = d[i] / n;
}

void pf_wing_stations(const pf_wing *w, pf_stations *st)
{
    const double y0 = w->y_sob, yk = w->sec[1].y, yt = w->sec[2].y;
    for (int i = 0; i < PF_N_ST; ++i) {
        double y;
        if (i <= PF_ST_KINK)
            y = y0 + (yk - y0) * (double)i / PF_ST_KINK;
        else
            y = yk + (yt - yk) * (double)(i - PF_ST_KINK) / (PF_N_ST - 1 - PF_ST_KINK);
        /* At the kink take the inboard segment's tangent (y just below the kink). */
        pf_box_axis_at(w, y, st->p[i], st->e[i]);
        if (i == PF_ST_KINK) {
            double pin[3];
            pf_box_axis_at(w, y - 1e-9, pin, st->e[i]);
        }
        st->s[i] = 0.0;
        if (i > 0) {
            double d2 = 0.0;
            for (int k = 0; k < 3; ++k) d2 += (st->p[i][k] - st->p[i - 1][k]) * (st->p[i][k] - st->p[i - 1][k]);
            st->s[i] = st->s[i - 1] + sqrt(d2);
        }
    }
}
