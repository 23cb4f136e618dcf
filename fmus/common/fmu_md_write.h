/* fmu_md_write.h: writes the FMI 2.0 modelDescription.xml of a unit from its variable table. */
#ifndef FMU_MD_WRITE_H
#define FMU_MD_WRITE_H

#include <stddef.h>
#include <stdio.h>

#include "fmu_unit.h"

/* Writes the XML to `out`. Deterministic: the same unit gives the same bytes (no dates, shortest
 * round-trip numbers). Returns 0, or -1 with a message in err (describe failed, unknown unit, ...). */
int fmu_md_write(const fmu_unit *unit, FILE *out, char *err, size_t err_len);

#endif
