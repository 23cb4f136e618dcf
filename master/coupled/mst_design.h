/* mst_design.h: a wing design as a file (design.json): every structural design variable by name, applied to
 * the case's Structure unit by any coupled command (--design FILE) and written by `aerocosim optimise`.
 *
 * Format: {"aerocosim_design": 1, "structure": {"x[0]": 0.0042, ...}, "mission": {...}, "info": {...}}. "structure" maps
 * Structure.fmu input names (x[k], SI units as the FMU declares them: m for thicknesses, m^2 for stringer
 * areas) to values; names not given keep the FMU's start values. "info" (optional, free-form) says where
 * the design came from (objective, status, iterations) and is not read. "mission" (optional, written by
 * the profile optimisations) maps the 12 mission design variables (mst_dms_design_name, SI units as in
 * mst_mission_design.h) to values; `aerocosim mission --design` flies the case's program with them (the
 * other commands fly the fixed reference profile and read the structure only). Every value must be a finite number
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

/* Reads path's "mission" section, if any, and writes its variables into prog (the case's program, loaded):
 * each must be a finite number within mst_mission_design_bounds of prog, the error names the file, the
 * field and the value. *n_set: how many were given (0 without the section). 0, or -1 with err. */
struct mst_mission_program;
int mst_design_apply_mission_file(const char *path, struct mst_mission_program *prog, int *n_set, char *err,
                                  size_t err_len);

/* Writes a design: n Structure variables names[k] = x[k], and info (may be NULL: not owned, printed as
 * given). Writes path directly (callers write into a result folder that is swapped in whole). */
int mst_design_write(const char *path, const char *const *names, const double *x, size_t n, const struct cJSON *info,
                     char *err, size_t err_len);

/* A JSON number that reads back bit for bit: raw "%.17g" text (cJSON's own printing stops at 15 digits
 * when they compare equal within its epsilon); null for a non-finite value. */
struct cJSON *mst_json_exact_number(double v);

/* The same with mission (12 values named mst_dms_design_name, or NULL: no "mission" section). */
int mst_design_write_mission(const char *path, const char *const *names, const double *x, size_t n,
                             const double *mission, const struct cJSON *info, char *err, size_t err_len);

#endif
