/* msn_dual.h: forward-mode dual numbers with MSN_ND directions, for the exact Jacobians of the mission
 * equations (value v, partial derivatives d[k] w.r.t. the MSN_ND independent variables).
 * All functions are static inline: the arithmetic is the chain rule, nothing else. */
#ifndef MSN_DUAL_H
#define MSN_DUAL_H

#include <math.h>

#define MSN_ND 8 /* x, h, V, m_f, drag input, OEM, c1, c2 (msn_jac.h) */

typedef struct msn_dual {
    double v;
    double d[MSN_ND];
} msn_dual;

static inline msn_dual dl_c(double v)
{
    msn_dual r = {v, {0}};
    return r;
}
static inline msn_dual dl_var(double v, int k)
{
    msn_dual r = dl_c(v);
    r.d[k] = 1.0;
    return r;
}
/* a function value f with partials fa, fb w.r.t. two duals a, b */
static inline msn_dual dl_f2(double f, double fa, const msn_dual *a, double fb, const msn_dual *b)
{
    msn_dual r = {f, {0}};
    for (int k = 0; k < MSN_ND; ++k)
        r.d[k] = fa * a->d[k] + (b ? fb * b->d[k] : 0.0);
    return r;
}
static inline msn_dual dl_f1(double f, double fa, const msn_dual *a) { return dl_f2(f, fa, a, 0.0, NULL); }
static inline msn_dual dl_add(msn_dual a, msn_dual b)
{
    for (int k = 0; k < MSN_ND; ++k)
        a.d[k] += b.d[k];
    a.v += b.v;
    return a;
}
static inline msn_dual dl_sub(msn_dual a, msn_dual b)
{
    for (int k = 0; k < MSN_ND; ++k)
        a.d[k] -= b.d[k];
    a.v -= b.v;
    return a;
}
static inline msn_dual dl_scale(msn_dual a, double s)
{
    for (int k = 0; k < MSN_ND; ++k)
        a.d[k] *= s;
    a.v *= s;
    return a;
}
static inline msn_dual dl_addc(msn_dual a, double c)
{
    a.v += c;
    return a;
}
static inline msn_dual dl_mul(msn_dual a, msn_dual b) { return dl_f2(a.v * b.v, b.v, &a, a.v, &b); }
static inline msn_dual dl_div(msn_dual a, msn_dual b)
{
    return dl_f2(a.v / b.v, 1.0 / b.v, &a, -a.v / (b.v * b.v), &b);
}
static inline msn_dual dl_sqrt(msn_dual a)
{
    double s = sqrt(a.v);
    return dl_f1(s, 0.5 / s, &a);
}
static inline msn_dual dl_asin(msn_dual a) { return dl_f1(asin(a.v), 1.0 / sqrt(1.0 - a.v * a.v), &a); }
static inline msn_dual dl_powc(msn_dual a, double e)
{
    double p = pow(a.v, e);
    return dl_f1(p, e * p / a.v, &a);
}

#endif
