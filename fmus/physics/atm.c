/* atm.c: ISA standard atmosphere to 20 km geopotential and the subsonic CAS/EAS/TAS/Mach conversions.
 *
 * Equations (h geopotential altitude, m; g0, R, gamma of atm.h):
 *   troposphere (h <= 11 km), lapse L = -0.0065 K/m:
 *     T = T0 + L h,  p = p0 (T/T0)^(-g0/(L R))
 *   tropopause layer (11 km < h <= 20 km), isothermal T11 = 216.65 K:
 *     T = T11,  p = p11 exp(-g0 (h - 11000)/(R T11)),  p11 = p of the troposphere formula at 11 km
 *   both: rho = p/(R T), a = sqrt(gamma R T), dp/dh = -rho g0 (hydrostatic), drho/dh = rho (dp/p - dT/T)
 *   Sutherland: mu = beta T^1.5 / (T + S), beta = 1.458e-6 kg/(m s K^0.5), S = 110.4 K (ICAO Doc 7488
 *     / ISO 2533 values), dmu/dT = mu (1.5/T - 1/(T + S)).
 *   Layer boundaries and T11 from ISO 2533:1975. p11 is computed from the troposphere formula so that
 *   p, rho are continuous at 11 km to rounding (it gives 22632.04 Pa; ISO 2533 tabulates 2.2632e4 Pa).
 *
 * Speeds (subsonic isentropic pitot, valid for M < 1 and CAS < a0; gamma = 1.4 makes the exponents
 * 3.5 = gamma/(gamma-1) and 2/7 = (gamma-1)/gamma):
 *   impact pressure from CAS:  qc = p0 [ (1 + 0.2 (cas/a0)^2)^3.5 - 1 ],  a0 = sqrt(gamma R T0)
 *   Mach from qc at p:         M^2 = 5 [ (qc/p + 1)^(2/7) - 1 ]
 *   and the reverse for Mach to CAS. EAS = TAS sqrt(rho/rho_sl) with rho_sl = p0/(R T0) (1.2249999 kg/m^3,
 *   equal to ATM_RHO0 to 2e-7; using the computed value makes EAS = TAS exactly at sea level).
 *   (x^k - 1) is evaluated as expm1(k log1p(x - 1)) so that low speeds keep full relative precision.
 *   Speeds are odd functions of each other: a negative input gives the mirrored negative output.
 *
 * Flight level: FL = pressure altitude / 100 ft; in ISA pressure altitude equals geopotential altitude.
 */
#include "atm.h"

#include <math.h>
#include <stddef.h>

#define ATM_LAPSE (-0.0065)   /* K/m, troposphere lapse rate (ISO 2533) */
#define ATM_H_TROP 11000.0    /* m, tropopause (ISO 2533) */
#define ATM_T_TROP 216.65     /* K, = T0 + L * 11000 */
#define ATM_H_MIN (-1000.0)   /* m, bottom of the valid range */
#define ATM_SUTH_BETA 1.458e-6 /* kg/(m s K^0.5), Sutherland constant (ICAO Doc 7488) */
#define ATM_SUTH_S 110.4      /* K, Sutherland temperature (ICAO Doc 7488) */

/* Troposphere pressure exponent -g0/(L R) (5.25588). */
static double atm_p_exponent(void) { return -ATM_G0 / (ATM_LAPSE * ATM_R); }

int atm_isa(double h, atm_state *s, atm_dstate *ds)
{
    double T, dT, p;
    if (h <= ATM_H_TROP) {
        T = ATM_T0 + ATM_LAPSE * h;
        dT = ATM_LAPSE;
        p = ATM_P0 * pow(T / ATM_T0, atm_p_exponent());
    } else {
        const double p11 = ATM_P0 * pow(ATM_T_TROP / ATM_T0, atm_p_exponent());
        T = ATM_T_TROP;
        dT = 0.0;
        p = p11 * exp(-ATM_G0 * (h - ATM_H_TROP) / (ATM_R * ATM_T_TROP));
    }
    const double rho = p / (ATM_R * T);
    const double a = sqrt(ATM_GAMMA * ATM_R * T);
    const double mu = ATM_SUTH_BETA * T * sqrt(T) / (T + ATM_SUTH_S);
    s->T = T;
    s->p = p;
    s->rho = rho;
    s->a = a;
    s->mu = mu;
    if (ds) {
        const double dp = -rho * ATM_G0;
        ds->dT = dT;
        ds->dp = dp;
        ds->drho = rho * (dp / p - dT / T);
        ds->da = 0.5 * a / T * dT;
        ds->dmu = mu * (1.5 / T - 1.0 / (T + ATM_SUTH_S)) * dT;
    }
    return (h >= ATM_H_MIN && h <= ATM_H_MAX) ? 0 : -1; /* NaN is out of range too */
}

static double atm_a0(void) { return sqrt(ATM_GAMMA * ATM_R * ATM_T0); }

/* Impact pressure qc (Pa) from the Mach number at static pressure p, and d qc / dM. */
static double atm_qc_from_mach(double M, double p, double *dqc_dM)
{
    const double x = 0.2 * M * M;
    const double qc = p * expm1(3.5 * log1p(x));
    if (dqc_dM) *dqc_dM = p * 3.5 * pow(1.0 + x, 2.5) * 0.4 * M;
    return qc;
}

/* Mach (>= 0) from impact pressure qc at static pressure p, with dM/dqc and dM/dp. Near M = 0 the
 * derivatives use the limit of M ~ sqrt(qc 2/(gamma p)) handled by the caller (see atm_mach_from_cas). */
static double atm_mach_from_qc(double qc, double p, double *dM_dqc, double *dM_dp)
{
    const double X = qc / p;          /* X + 1 = total / static pressure */
    const double m2 = 5.0 * expm1((2.0 / 7.0) * log1p(X));
    const double M = sqrt(m2 > 0.0 ? m2 : 0.0);
    /* d(M^2)/dX = 5 (2/7) (1 + X)^(-5/7); dM = d(M^2) / (2 M). */
    const double dm2_dX = (10.0 / 7.0) * pow(1.0 + X, -5.0 / 7.0);
    const double dM_dX = M > 0.0 ? dm2_dX / (2.0 * M) : 0.0;
    if (dM_dqc) *dM_dqc = dM_dX / p;
    if (dM_dp) *dM_dp = -dM_dX * X / p;
    return M;
}

double atm_mach_from_cas(double cas, double h, double *dM_dcas, double *dM_dh)
{
    const double sgn = cas < 0.0 ? -1.0 : 1.0, c = fabs(cas);
    atm_state s;
    atm_dstate ds;
    atm_isa(h, &s, &ds);
    const double a0 = atm_a0();
    if (c == 0.0) {
        /* Limit for small speed: qc -> rho0 c^2 / 2 and M -> (c/a0) sqrt(p0/p). */
        if (dM_dcas) *dM_dcas = sqrt(ATM_P0 / s.p) / a0;
        if (dM_dh) *dM_dh = 0.0;
        return 0.0;
    }
    /* qc = p0 [ (1 + 0.2 (c/a0)^2)^3.5 - 1 ] is atm_qc_from_mach with p = p0 and M = c/a0. */
    double dqc_dM0;
    const double qc = atm_qc_from_mach(c / a0, ATM_P0, &dqc_dM0);
    double dM_dqc, dM_dp;
    const double M = atm_mach_from_qc(qc, s.p, &dM_dqc, &dM_dp);
    if (dM_dcas) *dM_dcas = dM_dqc * dqc_dM0 / a0; /* even derivative of an odd function */
    if (dM_dh) *dM_dh = sgn * dM_dp * ds.dp;
    return sgn * M;
}

double atm_cas_from_mach(double mach, double h, double *dcas_dM, double *dcas_dh)
{
    const double sgn = mach < 0.0 ? -1.0 : 1.0, M = fabs(mach);
    atm_state s;
    atm_dstate ds;
    atm_isa(h, &s, &ds);
    const double a0 = atm_a0();
    if (M == 0.0) {
        if (dcas_dM) *dcas_dM = a0 * sqrt(s.p / ATM_P0);
        if (dcas_dh) *dcas_dh = 0.0;
        return 0.0;
    }
    double dqc_dM;
    const double qc = atm_qc_from_mach(M, s.p, &dqc_dM);
    const double dqc_dp = qc / s.p; /* qc is proportional to p at fixed M */
    /* cas/a0 is the "Mach" that gives qc at p0. */
    double dc_dqc, dc_dp0;
    const double c = a0 * atm_mach_from_qc(qc, ATM_P0, &dc_dqc, &dc_dp0);
    (void)dc_dp0;
    if (dcas_dM) *dcas_dM = a0 * dc_dqc * dqc_dM;
    if (dcas_dh) *dcas_dh = sgn * a0 * dc_dqc * dqc_dp * ds.dp;
    return sgn * c;
}

/* sqrt(rho(h)/rho_sl) with rho_sl = p0/(R T0). */
static double atm_sigma_sqrt(double h)
{
    atm_state s;
    atm_isa(h, &s, NULL);
    return sqrt(s.rho * ATM_R * ATM_T0 / ATM_P0);
}

double atm_eas_from_tas(double tas, double h) { return tas * atm_sigma_sqrt(h); }
double atm_tas_from_eas(double eas, double h) { return eas / atm_sigma_sqrt(h); }

double atm_tas_from_mach(double mach, double h, double *dtas_dM, double *dtas_dh)
{
    atm_state s;
    atm_dstate ds;
    atm_isa(h, &s, &ds);
    if (dtas_dM) *dtas_dM = s.a;
    if (dtas_dh) *dtas_dh = mach * ds.da;
    return mach * s.a;
}

double atm_mach_from_tas(double tas, double h)
{
    atm_state s;
    atm_isa(h, &s, NULL);
    return tas / s.a;
}

double atm_cas_from_tas(double tas, double h) { return atm_cas_from_mach(atm_mach_from_tas(tas, h), h, NULL, NULL); }

double atm_tas_from_cas(double cas, double h) { return atm_tas_from_mach(atm_mach_from_cas(cas, h, NULL, NULL), h, NULL, NULL); }

double atm_alt_from_fl(double fl) { return fl * 100.0 * ATM_FT; }
double atm_fl_from_alt(double h) { return h / (100.0 * ATM_FT); }

/* f(h) = Mach(cas, h) - mach increases strictly with h (static pressure falls at fixed qc), so a sign
 * change over [-1000 m, 20000 m] brackets exactly one root. Newton steps with the analytic dM/dh, kept
 * inside the bracket (bisection when a step leaves it or does not shrink it fast enough); stops when the
 * bracket or the step is below 1e-9 m. */
double atm_crossover_altitude(double cas, double mach)
{
    if (!(cas > 0.0) || !(mach > 0.0)) return -1.0;
    double lo = ATM_H_MIN, hi = ATM_H_MAX;
    const double flo = atm_mach_from_cas(cas, lo, NULL, NULL) - mach;
    const double fhi = atm_mach_from_cas(cas, hi, NULL, NULL) - mach;
    if (flo > 0.0 || fhi < 0.0) return -1.0;
    if (flo == 0.0) return lo;
    if (fhi == 0.0) return hi;
    double h = 0.5 * (lo + hi);
    for (int it = 0; it < 200; ++it) {
        double dM_dh;
        const double f = atm_mach_from_cas(cas, h, NULL, &dM_dh) - mach;
        if (f == 0.0) return h;
        if (f < 0.0)
            lo = h;
        else
            hi = h;
        double hn = (dM_dh > 0.0) ? h - f / dM_dh : 0.5 * (lo + hi);
        if (!(hn > lo && hn < hi)) hn = 0.5 * (lo + hi);
        const double step = fabs(hn - h);
        h = hn;
        if (step < 1e-9 || hi - lo < 1e-9) return h;
    }
    return h;
}
