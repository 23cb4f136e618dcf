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

/* ---- Added by the case/system/point owner (declarations only added, none changed). ---- */

/* Analysis settings of case.json "settings" (SI after parsing; the file names units in its keys). */
typedef struct mst_case_settings {
    double fsi_tol;          /* m and rad: max change of any station motion between FSI iterations */
    int fsi_max_iter;
    double trim_tol;         /* relative: |R_n| / (m g) and |R_m| / (m g c_ref) */
    int trim_max_iter;
    double alpha_max;        /* rad: |alpha| beyond this is outside the linear lattice's range (error) */
    double delta_e_max;      /* rad: same for the HTP incidence */
    double rotation_max;     /* rad: a station rotation beyond this is outside the small-rotation transfer */
    int coupled_jacobian;    /* 1: trim Jacobian through the converged FSI (tangent sweeps); 0: rigid aero */
    int point_newton;        /* 1: the point by Newton on the station interface (master/deriv/mst_deriv_newton.h);
                              * 0: Gauss-Seidel + Aitken inside the trim Newton (mst_point.c) */
} mst_case_settings;

/* One parameter value of case.json "parameters.<role>.<name>" (value SI; "value_deg" converted). */
typedef struct mst_case_param {
    char role[16];
    char name[128];
    double value;
    char source[256];
} mst_case_param;

/* One connection "from_role.from_var -> to_role.to_var"; a name ending in "[*]" is a wildcard over the
 * index (and any ".member" after it) of every matching variable of the source unit. */
typedef struct mst_case_connection {
    char from_role[16], from_var[128];
    char to_role[16], to_var[128];
    int wildcard;
    char text[300];   /* the entry as written, for messages */
} mst_case_connection;

/* Path of case.json (for messages). */
const char *mst_case_file(const mst_case *c);
/* FMU file name of a role (relative to the fmu directory), or NULL if the case has no such role. */
const char *mst_case_fmu_file(const mst_case *c, const char *role);
const mst_case_settings *mst_case_get_settings(const mst_case *c);
size_t mst_case_n_params(const mst_case *c);
const mst_case_param *mst_case_param_at(const mst_case *c, size_t i);
size_t mst_case_n_connections(const mst_case *c);
const mst_case_connection *mst_case_connection_at(const mst_case *c, size_t i);
/* Full path of the reference mission file (mission.json), or NULL if the case names none. */
const char *mst_case_mission_file(const mst_case *c);
/* A number of case.json "settings.mission" (free-form for the mission analysis): 0 and *v if present. */
int mst_case_mission_setting(const mst_case *c, const char *key, double *v);
/* Jig twist of the wing's defining sections (centreline, kink, tip; rad) from jig.json if the case names
 * one and it exists: returns 1 and fills jig[3]; 0 if the case has no jig yet. */
int mst_case_jig(const mst_case *c, double jig[3]);
/* Full path of the jig file named by the case (whether or not it exists yet), or NULL. */
const char *mst_case_jig_file(const mst_case *c);
/* Aircraft mass data of case.json "aircraft" (kg): MTOW and OWE of the initial design. */
double mst_case_mtow(const mst_case *c);
double mst_case_owe(const mst_case *c);

/* The jig-twist state of case.json "jig_state" (A320.md: the target 1 g cruise twist at a mid-cruise
 * state). Returns 0 and fills the values (SI; target[3] in rad at centreline, kink, tip), -1 if absent. */
typedef struct mst_jig_state {
    double mach;       /* - */
    double altitude;   /* m */
    double payload;    /* kg */
    double fuel;       /* kg */
    double target[3];  /* rad */
} mst_jig_state;
int mst_case_jig_state(const mst_case *c, mst_jig_state *js);


#endif
