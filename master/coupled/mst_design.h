/* mst_design.h: a wing design as a file (design.json): every structural design variable by name, applied to
 * the case's Structure unit by any coupled command (--design FILE) and written by `aerocosim optimise`.
 *
 * Format: {"aerocosim_design": 1, "structure": {"x[0]": 0.0042, ...}, "info": {...}}. "structure" maps
 * Structure.fmu input names (x[k], SI units as the FMU declares them: m for thicknesses, m^2 for stringer
 * areas) to values; names not given keep the FMU's start values. "info" (optional, free-form) says where
 * the design came from (objective, status, iterations) and is not read. Every value must be a finite number
 * inside the variable's declared min/max; an error names the file, the field and the value. Numbers are
 * written with 17 significant digits, so a written design reads back bit for bit.
 */
#ifndef MST_DESIGN_H
#define MST_DESIGN_H

#include <stddef.h>

#include "mst_system.h"

struct cJSON;

/* Reads path and sets its variables on the system's Structure unit. 0, or -1 with err. */
int mst_design_apply_file(mst_system *s, const char *path, char *err, size_t err_len);

/* Writes a design: n Structure variables names[k] = x[k], and info (may be NULL: not owned, printed as
 * given). Writes path directly (callers write into a result folder that is swapped in whole). */
int mst_design_write(const char *path, const char *const *names, const double *x, size_t n, const struct cJSON *info,
                     char *err, size_t err_len);

/* A JSON number that reads back bit for bit: raw "%.17g" text (cJSON's own printing stops at 15 digits
 * when they compare equal within its epsilon); null for a non-finite value. */
struct cJSON *mst_json_exact_number(double v);

#endif
