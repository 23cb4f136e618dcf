/* test_atm.c: ISA atmosphere and speed conversions against tabulated ISA values, closed forms,
 * round trips and central differences.
 *
 * Reference values: ICAO Doc 7488 / ISO 2533 tables (11,000 m: rho 0.36392 kg/m^3, a 295.07 m/s; sea
 * level mu 1.7894e-5 Pa s), and the usual airline tables (250 kt CAS at 10,000 ft is M 0.4523;
 * 300 kt / M 0.78 crossover at 29,314 ft).
 */
#include <math.h>

#include "atm.h"
#include "test_util.h"

/* Central difference of a scalar function of one variable. */
typedef double (*fn1)(double x, const void *ctx);

static double cdiff(fn1 f, double x, double step, const void *ctx)
{
    return (f(x + step, ctx) - f(x - step, ctx)) / (2.0 * step);
}

static double isa_field(double h, const void *ctx)
{
    atm_state s;
    atm_isa(h, &s, NULL);
    const int k = *(const int *)ctx;
    const double v[5] = {s.T, s.p, s.rho, s.a, s.mu};
    return v[k];
}

typedef struct speed_ctx {
    double other; /* the other argument held fixed */
} speed_ctx;

static double mach_of_cas(double cas, const void *c) { return atm_mach_from_cas(cas, ((const speed_ctx *)c)->other, NULL, NULL); }
static double mach_of_h_cas(double h, const void *c) { return atm_mach_from_cas(((const speed_ctx *)c)->other, h, NULL, NULL); }
static double cas_of_mach(double m, const void *c) { return atm_cas_from_mach(m, ((const speed_ctx *)c)->other, NULL, NULL); }
static double cas_of_h_mach(double h, const void *c) { return atm_cas_from_mach(((const speed_ctx *)c)->other, h, NULL, NULL); }
static double tas_of_mach(double m, const void *c) { return atm_tas_from_mach(m, ((const speed_ctx *)c)->other, NULL, NULL); }
static double tas_of_h_mach(double h, const void *c) { return atm_tas_from_mach(((const speed_ctx *)c)->other, h, NULL, NULL); }

static void test_reference_values(void)
{
    atm_state s;
    /* Sea level: T and p are the defining constants, so they must be exact (tolerance 0). */
    CHECK(atm_isa(0.0, &s, NULL) == 0, "sea level in range");
    CHECK(s.T == ATM_T0, "T(0) exact");
    CHECK(s.p == ATM_P0, "p(0) exact");
    /* rho0 = p0/(R T0) = 1.2249999 vs the defining 1.225: the ISA constants agree to 1e-7 relative. */
    CHECK_REL(s.rho, ATM_RHO0, 1e-6, 0.0, "rho(0) = 1.225");
    /* a0 = sqrt(1.4 * 287.05287 * 288.15) = 340.294 m/s (ISA table: 340.294); 6 digits. */
    CHECK_ABS(s.a, 340.294, 5e-4, "a(0) = 340.294 m/s");
    /* mu0 = 1.7894e-5 Pa s in the ISA table (5 digits). */
    CHECK_ABS(s.mu, 1.7894e-5, 5e-10, "mu(0) = 1.7894e-5 Pa s");

    /* 11,000 m: 5 significant digits of the ISA table = half a unit in the 5th digit. */
    CHECK(atm_isa(11000.0, &s, NULL) == 0, "11 km in range");
    CHECK_ABS(s.rho, 0.36392, 0.5e-5, "rho(11 km) = 0.36392");
    CHECK_ABS(s.a, 295.07, 0.5e-2, "a(11 km) = 295.07");
    CHECK_ABS(s.T, 216.65, 1e-12, "T(11 km) = 216.65 (exact by the lapse rate, rounding only)");
    CHECK_ABS(s.p, 22632.0, 0.5, "p(11 km) = 2.2632e4 Pa (ISO 2533 table, 5 digits)");
    /* 20,000 m: ISA table p = 5474.89 Pa, rho = 0.088035 kg/m^3 (6 and 5 digits). */
    CHECK(atm_isa(20000.0, &s, NULL) == 0, "20 km in range");
    CHECK_ABS(s.p, 5474.89, 0.05, "p(20 km) = 5474.89 Pa");
    CHECK_ABS(s.rho, 0.088035, 0.5e-6, "rho(20 km) = 0.088035");
    /* Out of range: returns -1 but still fills the state by extrapolation. */
    CHECK(atm_isa(20001.0, &s, NULL) == -1, "above 20 km flagged");
    CHECK(atm_isa(-1001.0, &s, NULL) == -1, "below -1 km flagged");
    CHECK(s.T > ATM_T0 && isfinite(s.p), "extrapolated state is filled");
    CHECK(atm_isa(NAN, &s, NULL) == -1, "NaN altitude flagged");

    /* Hydrostatic balance dp/dh = -rho g0 is an identity of the model; and the ideal gas law. */
    atm_dstate ds;
    atm_isa(5000.0, &s, &ds);
    CHECK_REL(ds.dp, -s.rho * ATM_G0, 1e-14, 0.0, "dp/dh = -rho g0");
    CHECK_REL(s.p, s.rho * ATM_R * s.T, 1e-14, 0.0, "p = rho R T");
}

static void test_speeds(void)
{
    /* 250 kt CAS at 10,000 ft: M 0.4523, 4 digits (half a unit in the 4th). */
    const double h10k = 10000.0 * ATM_FT;
    CHECK_ABS(atm_mach_from_cas(250.0 * ATM_KT, h10k, NULL, NULL), 0.4523, 0.5e-4, "250 kt CAS at 10,000 ft");
    /* At sea level CAS = EAS = TAS (pitot relation is calibrated there); exact up to rounding. */
    CHECK_REL(atm_tas_from_cas(150.0, 0.0), 150.0, 1e-13, 0.0, "CAS = TAS at sea level");
    CHECK_REL(atm_eas_from_tas(150.0, 0.0), 150.0, 1e-15, 0.0, "EAS = TAS at sea level");
    /* Low-speed limit: CAS -> EAS as M -> 0 (compressibility correction is O(M^2): at 1 m/s < 1e-5). */
    CHECK_REL(atm_cas_from_tas(1.0, 9000.0), atm_eas_from_tas(1.0, 9000.0), 1e-5, 0.0, "CAS ~ EAS at low speed");
    /* Independent closed form of M from CAS at 9 km (written out, not through the library's helpers). */
    {
        atm_state s;
        atm_isa(9000.0, &s, NULL);
        const double a0 = sqrt(1.4 * ATM_R * ATM_T0), cas = 140.0;
        const double qc = ATM_P0 * (pow(1.0 + 0.2 * (cas / a0) * (cas / a0), 3.5) - 1.0);
        const double M = sqrt(5.0 * (pow(qc / s.p + 1.0, 2.0 / 7.0) - 1.0));
        /* 1e-13: the library uses expm1/log1p, the closed form pow; both are accurate to ~1e-15. */
        CHECK_REL(atm_mach_from_cas(cas, 9000.0, NULL, NULL), M, 1e-13, 0.0, "M from CAS closed form");
    }

    /* Crossover 300 kt / M 0.78 at 29,314 ft, within 5 ft. */
    const double hx = atm_crossover_altitude(300.0 * ATM_KT, 0.78);
    CHECK_ABS(hx / ATM_FT, 29314.0, 5.0, "300 kt / M 0.78 crossover (ft)");
    /* At the crossover both speeds agree: M(300 kt, hx) = 0.78; Newton to 1e-9 m gives |dM| < 1e-12. */
    CHECK_ABS(atm_mach_from_cas(300.0 * ATM_KT, hx, NULL, NULL), 0.78, 1e-12, "M at crossover");
    CHECK(atm_crossover_altitude(300.0 * ATM_KT, 0.2) == -1.0, "no crossover in range (M too low) -> -1");
    CHECK(atm_crossover_altitude(-1.0, 0.78) == -1.0, "negative CAS -> -1");

    /* Flight levels: FL 350 = 35,000 ft = 10,668 m exactly. */
    CHECK_REL(atm_alt_from_fl(350.0), 10668.0, 1e-15, 0.0, "FL350 in m");
    CHECK_REL(atm_fl_from_alt(atm_alt_from_fl(127.0)), 127.0, 1e-15, 0.0, "FL round trip");

    /* Round trips over random speeds and altitudes, 1e-12 relative (a few hundred ulps of room). */
    unsigned long long seed = 0x9E3779B97F4A7C15ULL;
    for (int i = 0; i < 200; ++i) {
        const double h = 10000.0 + 10000.0 * test_rand(&seed); /* 0 .. 20 km */
        const double cas = 130.0 + 70.0 * test_rand(&seed);     /* 60 .. 200 m/s, M < 1 below 20 km? */
        const double M = atm_mach_from_cas(cas, h, NULL, NULL);
        if (M >= 1.0) continue; /* outside the subsonic relations */
        CHECK_REL(atm_cas_from_mach(M, h, NULL, NULL), cas, 1e-12, 0.0, "CAS->Mach->CAS");
        const double tas = 50.0 + 250.0 * (0.5 + 0.5 * test_rand(&seed));
        CHECK_REL(atm_tas_from_eas(atm_eas_from_tas(tas, h), h), tas, 1e-12, 0.0, "TAS->EAS->TAS");
        CHECK_REL(atm_tas_from_cas(atm_cas_from_tas(tas, h), h), tas, 1e-12, 0.0, "TAS->CAS->TAS");
        CHECK_REL(atm_tas_from_mach(atm_mach_from_tas(tas, h), h, NULL, NULL), tas, 1e-12, 0.0, "TAS->M->TAS");
    }
}

/* Central differences: steps chosen so truncation (~(step/L)^2, L the length scale) and rounding
 * (~1e-16 / (step/L)) errors are both well below 1e-7: 1 m on altitude (scale height ~6-8 km),
 * 1e-3 m/s on speeds of ~100 m/s, 1e-5 on Mach ~0.5. */
static void test_derivatives(void)
{
    unsigned long long seed = 12345;
    const char *names[5] = {"dT/dh", "dp/dh", "drho/dh", "da/dh", "dmu/dh"};
    for (int i = 0; i < 100; ++i) {
        double h = 9500.0 + 10500.0 * test_rand(&seed); /* -1 .. 20 km */
        if (fabs(h - 11000.0) < 5.0) h += 20.0;          /* the difference must not straddle the kink */
        atm_state s;
        atm_dstate ds;
        atm_isa(h, &s, &ds);
        const double d[5] = {ds.dT, ds.dp, ds.drho, ds.da, ds.dmu};
        /* floors: derivative scales times 1e-3, for dT = da = dmu = 0 in the isothermal layer */
        const double floor_[5] = {6.5e-6, 1.0e-3, 1.0e-7, 4e-6, 4e-12};
        for (int k = 0; k < 5; ++k) CHECK_REL(d[k], cdiff(isa_field, h, 1.0, &k), 1e-7, floor_[k], names[k]);

        const double cas = 130.0 + 60.0 * test_rand(&seed);
        speed_ctx c = {h};
        double dMc, dMh;
        const double M = atm_mach_from_cas(cas, h, &dMc, &dMh);
        if (M < 1.0) {
            CHECK_REL(dMc, cdiff(mach_of_cas, cas, 1e-3, &c), 1e-7, 0.0, "dM/dcas");
            speed_ctx c2 = {cas};
            CHECK_REL(dMh, cdiff(mach_of_h_cas, h, 1.0, &c2), 1e-7, 0.0, "dM/dh (CAS held)");
        }
        const double mach = 0.5 + 0.45 * test_rand(&seed);
        double dcM, dch, dtM, dth;
        atm_cas_from_mach(mach, h, &dcM, &dch);
        CHECK_REL(dcM, cdiff(cas_of_mach, mach, 1e-5, &c), 1e-7, 0.0, "dcas/dM");
        speed_ctx c3 = {mach};
        CHECK_REL(dch, cdiff(cas_of_h_mach, h, 1.0, &c3), 1e-7, 0.0, "dcas/dh (Mach held)");
        atm_tas_from_mach(mach, h, &dtM, &dth);
        CHECK_REL(dtM, cdiff(tas_of_mach, mach, 1e-5, &c), 1e-7, 0.0, "dtas/dM");
        /* dtas/dh is 0 in the isothermal layer: floor at 1e-3 of the troposphere value (~0.006 M). */
        CHECK_REL(dth, cdiff(tas_of_h_mach, h, 1.0, &c3), 1e-7, 1e-5, "dtas/dh (Mach held)");
    }
    /* Zero-speed limits of the derivatives (the general formula has 0/0 there): compare with a
     * one-sided difference over a tiny speed, where M = (c/a0) sqrt(p0/p) (1 + O(c^2)). */
    double d0;
    atm_mach_from_cas(0.0, 8000.0, &d0, NULL);
    CHECK_REL(d0, atm_mach_from_cas(1e-3, 8000.0, NULL, NULL) / 1e-3, 1e-9, 0.0, "dM/dcas at 0");
    atm_cas_from_mach(0.0, 8000.0, &d0, NULL);
    CHECK_REL(d0, atm_cas_from_mach(1e-6, 8000.0, NULL, NULL) / 1e-6, 1e-9, 0.0, "dcas/dM at 0");
}

/* Continuity at the tropopause: the two layer formulas meet at 11 km. Compare the value at 11 km
 * (troposphere branch) with the limit from above (isothermal branch, one ulp above): values agree to
 * rounding (1e-12); p and rho are C1 there (dp = -rho g) but dT, drho jump by design. */
static void test_continuity(void)
{
    atm_state a, b;
    atm_dstate da, db;
    atm_isa(11000.0, &a, &da);
    atm_isa(nextafter(11000.0, 20000.0), &b, &db);
    CHECK_REL(b.T, a.T, 1e-12, 0.0, "T continuous at 11 km");
    CHECK_REL(b.p, a.p, 1e-12, 0.0, "p continuous at 11 km");
    CHECK_REL(b.rho, a.rho, 1e-12, 0.0, "rho continuous at 11 km");
    CHECK_REL(b.a, a.a, 1e-12, 0.0, "a continuous at 11 km");
    CHECK_REL(b.mu, a.mu, 1e-12, 0.0, "mu continuous at 11 km");
    CHECK_REL(db.dp, da.dp, 1e-12, 0.0, "dp/dh continuous at 11 km");
    CHECK(da.dT == -0.0065 && db.dT == 0.0, "lapse rate switches at 11 km");
}

int main(void)
{
    test_reference_values();
    test_speeds();
    test_derivatives();
    test_continuity();
    return test_summary();
}
