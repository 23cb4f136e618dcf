/* fmu_units.h: the table of SI units and display units that variables may name (UnitDefinitions in the XML). */
#ifndef FMU_UNITS_H
#define FMU_UNITS_H

#include <stddef.h>

/* A unit with its FMI BaseUnit exponents (kg, m, s, A, K, mol, cd, rad); factor 1, offset 0 (all SI). */
typedef struct fmu_unit_def {
    const char *name;
    signed char kg, m, s, a, k, mol, cd, rad;
} fmu_unit_def;

/* A display unit of a base unit: display = factor * value + offset (FMI 2.0 DisplayUnit convention). */
typedef struct fmu_display_unit {
    const char *name;
    const char *unit; /* the unit it displays */
    double factor, offset;
} fmu_display_unit;

/* Index of a unit by name, or -1 if unknown. */
long fmu_unit_find(const char *name);
const fmu_unit_def *fmu_unit_at(size_t i);
size_t fmu_unit_count(void);

/* Display unit by name, or NULL if unknown. */
const fmu_display_unit *fmu_display_unit_find(const char *name);
const fmu_display_unit *fmu_display_unit_at(size_t i);
size_t fmu_display_unit_count(void);

#endif
