/* mst_case.h: a case directory (cases/<name>/) read and validated: FMUs, connections, parameters,
 * load cases, reference mission and analysis settings.
 *
 * Format (documented in cases/README.md): case.json names the FMUs by role, the connections (name to
 * name), parameter values each with its source, and settings; load_cases.json and mission.json hold the
 * study data with units in the keys (converted once, here). Every error names the file, the entry and
 * the value: "cases/a320/case.json: parameters.trim.m_owe_ref: value -5 below the declared min 0".
 * Ownership: mst_case_load returns a case the caller frees with mst_case_free (sets it to NULL).
 */
#ifndef MST_CASE_H
#define MST_CASE_H

#include <stddef.h>

#define MST_ROLE_AERO "aero"
#define MST_ROLE_STRUCTURE "structure"
#define MST_ROLE_TRIM "trim"
#define MST_ROLE_MISSION "mission"

typedef struct mst_load_case {
    char id[16];
    char kind[16];      /* "manoeuvre" or "gust" */
    double nz;          /* - (gust: 1 + the gust increment) */
    double altitude;    /* m, from the flight level */
    double mach;        /* - */
    double payload;     /* kg */
    double fuel;        /* kg */
} mst_load_case;

typedef struct mst_case mst_case;

mst_case *mst_case_load(const char *case_dir, char *err, size_t err_len);
void mst_case_free(mst_case **c);

const char *mst_case_dir(const mst_case *c);
size_t mst_case_n_load_cases(const mst_case *c);
const mst_load_case *mst_case_load_case(const mst_case *c, size_t i);

#endif
