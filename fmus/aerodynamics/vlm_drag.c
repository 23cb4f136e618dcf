/* vlm_drag.c: profile drag build-up and Korn wave drag (equations and sources: vlm_drag.h). */
#include "vlm_drag.h"

#include <math.h>

#include "atm.h"

#define DEG (M_PI / 180.0)

/* Exposed-area integrals of a linear-chord surface between sections a and b: area, chord-squared. */
static void trap(double ca, double cb, double span, double *S, double *C2)
{
    *S = 0.5 * (ca + cb) * span;
    *C2 = span * (ca * ca + ca * cb + cb * cb) / 3.0;
}

static double ff_surface(double tc) { return 1.0 + 0.6 / 0.4 * tc + 100.0 * tc * tc * tc * tc; }

void vlm_profile_build(vlm_profile *p, const pf_aircraft *ac)
{
    int n = 0;
    /* wing, exposed from the side of body (both sides) */
    {
        pf_section sob;
        pf_wing_at(&ac->wing, ac->wing.y_sob, &sob);
        const pf_section *k = &ac->wing.sec[1], *t = &ac->wing.sec[2];
        double S1, C1, S2, C2;
        trap(sob.chord, k->chord, k->y - sob.y, &S1, &C1);
        trap(k->chord, t->chord, t->y - k->y, &S2, &C2);
        const double S = S1 + S2, mac = (C1 + C2) / S;
        /* area-weighted t/c of the exposed wing */
        const double tc = (S1 * 0.5 * (sob.tc + k->tc) + S2 * 0.5 * (k->tc + t->tc)) / S;
        /* sweep of the 40 % chord line of the outer panel (most of the area) */
        const double dx = (t->x_le + 0.4 * t->chord) - (k->x_le + 0.4 * k->chord);
        const double lam = atan2(dx, t->y - k->y);
        p->swet[n] = 2.0 * S * (1.977 + 0.52 * tc);
        p->lref[n] = mac;
        p->ff0[n] = ff_surface(tc);
        p->cos_pow[n] = pow(cos(lam), 0.28);
        p->q[n] = 1.0;
        ++n;
    }
    /* HTP */
    {
        const pf_section *r = &ac->htp.root, *t = &ac->htp.tip;
        double S, C;
        trap(r->chord, t->chord, t->y - r->y, &S, &C);
        const double dx = (t->x_le + 0.4 * t->chord) - (r->x_le + 0.4 * r->chord);
        const double tc = 0.5 * (r->tc + t->tc);
        p->swet[n] = 2.0 * S * (1.977 + 0.52 * tc);
        p->lref[n] = C / S;
        p->ff0[n] = ff_surface(tc);
        p->cos_pow[n] = pow(cos(atan2(dx, t->y - r->y)), 0.28);
        p->q[n] = 1.04;
        ++n;
    }
    /* VTP: trapezoid of aspect ratio 1.8 and taper 0.35 (A320-like public data), one side */
    {
        const double S = ac->s_vtp, ar = 1.8, lam = 0.35;
        const double h = sqrt(ar * S), cr = 2.0 * S / (h * (1.0 + lam));
        const double mac = 2.0 / 3.0 * cr * (1.0 + lam + lam * lam) / (1.0 + lam);
        p->swet[n] = S * (1.977 + 0.52 * ac->tc_vtp);
        p->lref[n] = mac;
        p->ff0[n] = ff_surface(ac->tc_vtp);
        p->cos_pow[n] = pow(cos(35.0 * DEG), 0.28);
        p->q[n] = 1.04;
        ++n;
    }
    /* fuselage */
    {
        const double f = ac->l_fus / ac->d_fus;
        p->swet[n] = M_PI * ac->d_fus * ac->l_fus * pow(1.0 - 2.0 / f, 2.0 / 3.0) * (1.0 + 1.0 / (f * f));
        p->lref[n] = ac->l_fus;
        p->ff0[n] = 1.0 + 60.0 / (f * f * f) + f / 400.0;
        p->cos_pow[n] = 0.0;
        p->q[n] = 1.0;
        ++n;
    }
    /* nacelles */
    {
        const double f = ac->l_nac / ac->d_nac;
        p->swet[n] = ac->n_nac * M_PI * ac->d_nac * ac->l_nac;
        p->lref[n] = ac->l_nac;
        p->ff0[n] = 1.0 + 0.35 / f;
        p->cos_pow[n] = 0.0;
        p->q[n] = 1.3;
        ++n;
    }
    p->n = n;
}

double vlm_profile_drag(const vlm_profile *p, double mach, double alt, double *dD_dM, double *dD_dh)
{
    atm_state s;
    atm_dstate ds;
    atm_isa(alt, &s, &ds);
    const double V = mach * s.a, dV_dM = s.a, dV_dh = mach * ds.da;
    const double qinf = 0.5 * s.rho * V * V;
    const double dq_dM = s.rho * V * dV_dM, dq_dh = 0.5 * ds.drho * V * V + s.rho * V * dV_dh;
    /* Reynolds number per unit length and its log-derivatives */
    const double re1 = s.rho * V / s.mu;
    const double dlnre_dM = dV_dM / V, dlnre_dh = ds.drho / s.rho + dV_dh / V - ds.dmu / s.mu;
    const double cm = 1.0 + 0.144 * mach * mach, comp = pow(cm, -0.65);
    const double dlncomp_dM = -0.65 * 0.288 * mach / cm;
    double sum = 0.0, dsum_dM = 0.0, dsum_dh = 0.0;
    for (int c = 0; c < p->n; ++c) {
        const double re = re1 * p->lref[c], lg = log10(re);
        const double cf = 0.455 * pow(lg, -2.58) * comp;
        /* d ln cf / d ln Re = -2.58 / (lg ln 10) */
        const double dlncf_dlnre = -2.58 / (lg * log(10.0));
        double ff = p->ff0[c], dlnff_dM = 0.0;
        if (p->cos_pow[c] > 0.0) {
            const double mf = 1.34 * pow(mach, 0.18);
            if (mf > 1.0) {
                ff *= mf * p->cos_pow[c];
                dlnff_dM = 0.18 / mach;
            } else
                ff *= p->cos_pow[c];
        }
        const double term = cf * ff * p->q[c] * p->swet[c];
        sum += term;
        dsum_dM += term * (dlncf_dlnre * dlnre_dM + dlncomp_dM + dlnff_dM);
        dsum_dh += term * dlncf_dlnre * dlnre_dh;
    }
    const double k = 1.0 + VLM_MISC_DRAG;
    if (dD_dM) *dD_dM = k * (dq_dM * sum + qinf * dsum_dM);
    if (dD_dh) *dD_dh = k * (dq_dh * sum + qinf * dsum_dh);
    return k * qinf * sum;
}

double vlm_wave_cd(double mach, double cl, double tc, double sweep, double *dcd_dM, double *dcd_dcl)
{
    const double c = cos(sweep);
    const double mdd = VLM_KORN_KAPPA / c - tc / (c * c) - cl / (10.0 * c * c * c);
    const double mcrit = mdd - cbrt(0.1 / 80.0);
    const double x = mach - mcrit;
    if (x <= 0.0) {
        if (dcd_dM) *dcd_dM = 0.0;
        if (dcd_dcl) *dcd_dcl = 0.0;
        return 0.0;
    }
    const double x3 = x * x * x;
    if (dcd_dM) *dcd_dM = 80.0 * x3;
    if (dcd_dcl) *dcd_dcl = 80.0 * x3 / (10.0 * c * c * c);
    return 20.0 * x3 * x;
}
