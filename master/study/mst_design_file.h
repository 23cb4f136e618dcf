/* mst_design_file.h: a design file (design.json, written by `aerocosim optimise`) applied to a case's system.
 *
 * Format: a JSON object whose "structure" member maps Structure input names to values ("x[17]": 0.0123,
 * SI: m and m^2); members whose name starts with "_" are comments, other top-level members (the mission
 * and trim variables of an optimisation) are not structural and are left to their users. Every name must
 * be an input of the Structure unit and every value a finite number inside the unit's bounds (the unit
 * refuses values outside them): an error names the file, the member and the value. Names and numbers are
 * all checked before anything is set (a value the unit refuses stops the rest).
 */
#ifndef MST_DESIGN_FILE_H
#define MST_DESIGN_FILE_H

#include <stddef.h>

#include "mst_system.h"

/* Sets the structural variables of path on the system's Structure unit. Returns the number set (>= 0),
 * or -1 with err. */
int mst_design_file_apply(mst_system *s, const char *path, char *err, size_t err_len);

#endif
