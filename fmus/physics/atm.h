/* atm.h: ISA standard atmosphere (to 20 km geopotential) and the compressible speed conversions.
 *
 * All quantities SI: altitude h in m (geopotential), T in K, p in Pa, rho in kg/m^3, a in m/s,
 * mu in Pa s, speeds in m/s. Sources: ISO 2533:1975 / ICAO Doc 7488 (ISA), Sutherland's law for mu;
 * the CAS/EAS/TAS/Mach relations are the subsonic isentropic pitot relations (no shock ahead of the
 * pitot), valid for M < 1 and CAS < a0.
 */
#ifndef ATM_H
#define ATM_H

#define ATM_T0 288.15         /* K, sea-level temperature */
#define ATM_P0 101325.0       /* Pa, sea-level pressure */
#define ATM_RHO0 1.225        /* kg/m^3, sea-level density */
#define ATM_G0 9.80665        /* m/s^2, standard gravity */
#define ATM_R 287.05287       /* J/(kg K), specific gas constant of dry air */
#define ATM_GAMMA 1.4         /* ratio of specific heats */
#define ATM_H_MAX 20000.0     /* m, top of the modelled range (tropopause layer ends) */
#define ATM_FT 0.3048         /* m per ft */
#define ATM_KT (1852.0 / 3600.0) /* m/s per kt */

typedef struct atm_state {
    double T;   /* K */
    double p;   /* Pa */
    double rho; /* kg/m^3 */
    double a;   /* m/s */
    double mu;  /* Pa s */
} atm_state;

/* Derivatives of the state with respect to altitude (per m). */
typedef struct atm_dstate {
    double dT, dp, drho, da, dmu;
} atm_dstate;

/* Fills `s` (and `ds` if not NULL) at altitude h. Returns 0, or -1 if h is outside [-1000 m, 20000 m]
 * (the state is still filled by extrapolating the nearest layer). */
int atm_isa(double h, atm_state *s, atm_dstate *ds);

/* Speed conversions at altitude h. Each returns the converted speed; derivatives w.r.t. the input
 * speed and altitude via the optional out-pointers (NULL to skip). */
double atm_mach_from_cas(double cas, double h, double *dM_dcas, double *dM_dh);
double atm_cas_from_mach(double mach, double h, double *dcas_dM, double *dcas_dh);
double atm_eas_from_tas(double tas, double h);
double atm_tas_from_eas(double eas, double h);
double atm_tas_from_mach(double mach, double h, double *dtas_dM, double *dtas_dh);
double atm_mach_from_tas(double tas, double h);
double atm_cas_from_tas(double tas, double h);
double atm_tas_from_cas(double cas, double h);

/* Flight level (hundreds of ft, pressure altitude = geopotential altitude in ISA) to m and back. */
double atm_alt_from_fl(double fl);
double atm_fl_from_alt(double h);

/* Altitude (m) where a given CAS equals a given Mach (the climb crossover). Returns -1 if none in range. */
double atm_crossover_altitude(double cas, double mach);

#endif
