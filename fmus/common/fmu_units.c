/* fmu_units.c: the unit and display-unit tables behind UnitDefinitions.
 *
 * Every unit is SI (factor 1, offset 0 against its BaseUnit exponents), so a value crosses an interface
 * unchanged; display units only tell a tool how to show it. Display factors follow FMI 2.0
 * (display = factor * value + offset) from exact definitions:
 *   deg = 180/pi rad; kt = 1852 m / 3600 s (international knot); ft = 0.3048 m (international foot);
 *   FL = 100 ft; ft/min = 0.3048 m / 60 s; nmi = 1852 m; km = 1000 m; t = 1000 kg; kN = 1000 N;
 *   min = 60 s; h = 3600 s; lb/(lbf.h) = 1 / (g0 * 3600) kg/(N.s) with g0 = 9.80665 m/s2 (standard
 *   gravity, so the pound mass cancels against the pound force); degC = K - 273.15; bar = 1e5 Pa;
 *   hPa = 100 Pa; mm = 1e-3 m; g/cm3 = 1000 kg/m3; MPa = 1e6 Pa; GPa = 1e9 Pa.
 */
#include "fmu_units.h"

#include <string.h>

#define FMU_PI 3.14159265358979323846

/*                      name         kg  m  s  A  K mol cd rad */
static const fmu_unit_def units[] = {
    {"1", 0, 0, 0, 0, 0, 0, 0, 0},
    {"m", 0, 1, 0, 0, 0, 0, 0, 0},
    {"s", 0, 0, 1, 0, 0, 0, 0, 0},
    {"kg", 1, 0, 0, 0, 0, 0, 0, 0},
    {"K", 0, 0, 0, 0, 1, 0, 0, 0},
    {"rad", 0, 0, 0, 0, 0, 0, 0, 1},
    {"N", 1, 1, -2, 0, 0, 0, 0, 0},
    {"N.m", 1, 2, -2, 0, 0, 0, 0, 0},
    {"J", 1, 2, -2, 0, 0, 0, 0, 0},
    {"W", 1, 2, -3, 0, 0, 0, 0, 0},
    {"Pa", 1, -1, -2, 0, 0, 0, 0, 0},
    {"Pa.s", 1, -1, -1, 0, 0, 0, 0, 0},
    {"N/m", 1, 0, -2, 0, 0, 0, 0, 0},
    {"N.m/rad", 1, 2, -2, 0, 0, 0, 0, -1},
    {"N/rad", 1, 1, -2, 0, 0, 0, 0, -1},
    {"1/N", -1, -1, 2, 0, 0, 0, 0, 0},
    {"1/rad", 0, 0, 0, 0, 0, 0, 0, -1},
    {"rad/s", 0, 0, -1, 0, 0, 0, 0, 1},
    {"rad/m", 0, -1, 0, 0, 0, 0, 0, 1},
    {"m/s", 0, 1, -1, 0, 0, 0, 0, 0},
    {"m/s2", 0, 1, -2, 0, 0, 0, 0, 0},
    {"kg/s", 1, 0, -1, 0, 0, 0, 0, 0},
    {"kg/m3", 1, -3, 0, 0, 0, 0, 0, 0},
    {"kg/m2", 1, -2, 0, 0, 0, 0, 0, 0},
    {"kg/m", 1, -1, 0, 0, 0, 0, 0, 0},
    {"kg.m2", 1, 2, 0, 0, 0, 0, 0, 0},
    {"kg.m", 1, 1, 0, 0, 0, 0, 0, 0},
    {"kg/(N.s)", 0, -1, 1, 0, 0, 0, 0, 0}, /* TSFC: kg / (kg m s^-2 s) = s/m */
    {"1/s", 0, 0, -1, 0, 0, 0, 0, 0},
    {"1/m", 0, -1, 0, 0, 0, 0, 0, 0},
    {"1/K", 0, 0, 0, 0, -1, 0, 0, 0},
    {"m2", 0, 2, 0, 0, 0, 0, 0, 0},
    {"m3", 0, 3, 0, 0, 0, 0, 0, 0},
    {"m4", 0, 4, 0, 0, 0, 0, 0, 0},
    {"J/(kg.K)", 0, 2, -2, 0, -1, 0, 0, 0},
};

static const fmu_display_unit display_units[] = {
    {"deg", "rad", 180.0 / FMU_PI, 0.0},
    {"deg/s", "rad/s", 180.0 / FMU_PI, 0.0},
    {"1/deg", "1/rad", FMU_PI / 180.0, 0.0},
    {"kt", "m/s", 3600.0 / 1852.0, 0.0},
    {"km/h", "m/s", 3.6, 0.0},
    {"ft/min", "m/s", 60.0 / 0.3048, 0.0},
    {"ft", "m", 1.0 / 0.3048, 0.0},
    {"FL", "m", 1.0 / 30.48, 0.0},
    {"km", "m", 1e-3, 0.0},
    {"mm", "m", 1e3, 0.0},
    {"nmi", "m", 1.0 / 1852.0, 0.0},
    {"t", "kg", 1e-3, 0.0},
    {"kN", "N", 1e-3, 0.0},
    {"kN.m", "N.m", 1e-3, 0.0},
    {"min", "s", 1.0 / 60.0, 0.0},
    {"h", "s", 1.0 / 3600.0, 0.0},
    {"lb/(lbf.h)", "kg/(N.s)", 9.80665 * 3600.0, 0.0},
    {"degC", "K", 1.0, -273.15},
    {"hPa", "Pa", 1e-2, 0.0},
    {"bar", "Pa", 1e-5, 0.0},
    {"MPa", "Pa", 1e-6, 0.0},
    {"GPa", "Pa", 1e-9, 0.0},
    {"t/h", "kg/s", 3.6, 0.0},
    {"g/cm3", "kg/m3", 1e-3, 0.0},
};

#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

long fmu_unit_find(const char *name)
{
    if (!name)
        return -1;
    for (size_t i = 0; i < N_OF(units); ++i)
        if (strcmp(units[i].name, name) == 0)
            return (long)i;
    return -1;
}

const fmu_unit_def *fmu_unit_at(size_t i) { return i < N_OF(units) ? &units[i] : NULL; }
size_t fmu_unit_count(void) { return N_OF(units); }

const fmu_display_unit *fmu_display_unit_find(const char *name)
{
    if (!name)
        return NULL;
    for (size_t i = 0; i < N_OF(display_units); ++i)
        if (strcmp(display_units[i].name, name) == 0)
            return &display_units[i];
    return NULL;
}

const fmu_display_unit *fmu_display_unit_at(size_t i) { return i < N_OF(display_units) ? &display_units[i] : NULL; }
size_t fmu_display_unit_count(void) { return N_OF(display_units); }
