/* mst_study_design.h: one design of the study analysed: its OWE, its load-case criteria (every per-patch
 * criterion of every load case, trimmed and aeroelastic), the wing's deflection and twist along the span
 * under the first 2.5 g manoeuvre, and the reference mission flown on the fixed profile.
 *
 * Fixed profile (issue 12, A320.md "Reference mission start"): the case's program unchanged and the initial
 * design's take-off fuel F0 = tow - payload - OEM_initial (mission.json's start: MTOW with the maximum
 * payload), so the take-off mass of a design is OEM + payload + F0, which must be <= MTOW (a constraint of
 * the row, checked and reported, the mission flown either way). The landing fuel must be >= the reserve
 * (Mission's m_reserve). OWE = the design's OEM (mst_mission_coupled.h).
 * Own profile (own_profile = 1, the study's optimised profiles): the design file's "mission" section (a
 * profile optimisation's: all 12 mission variables, mst_mission_design.h) replaces the program's values and
 * its initial fuel is the take-off fuel; everything else as above.
 * Results (one folder, complete or not at all): design.csv (one row: the numbers below), stations.csv
 * (y, uz, ry of the 2.5 g case), profile.csv (distance, altitude, Mach of the flight).
 * Units: kg, m, s, rad in memory; the files name theirs.
 */
#ifndef MST_STUDY_DESIGN_H
#define MST_STUDY_DESIGN_H

#include <stddef.h>

#include "mst_mission.h"
#include "mst_study_opts.h"
#include "planform.h"

typedef struct mst_study_design {
    char label[64];         /* "initial" or the objective that produced the design */
    double owe;             /* kg */
    double trip_fuel;       /* kg, fixed profile (own profile: the design's) */
    double fuel0;           /* kg, take-off fuel (the initial design's; own profile: the design's) */
    double takeoff, mtow;   /* kg */
    double landing_fuel, reserve; /* kg */
    double range, block_time;     /* m, s */
    double max_criterion;   /* -, largest per-patch criterion over all load cases (<= 0 feasible) */
    char max_criterion_at[64]; /* "LC02 g_panel[3;1]" (the index comma as ';': a CSV field) */
    int feasible;           /* max_criterion <= 0, takeoff <= mtow, landing_fuel >= reserve */
    double seconds;         /* s, wall time of the analysis */
    char lc_2g5[16];        /* id of the load case of the span plots */
    char mission_error[512]; /* empty: the mission was flown; else why it could not be (mission fields NaN,
                              * feasible 0; mission_error.txt of the folder) */
    double y[PF_N_ST], uz[PF_N_ST], ry[PF_N_ST]; /* m, m, rad */
} mst_study_design;

/* Analyses a design (design file path, NULL = the initial design) of the case and writes the folder out.
 * A design whose fixed-profile mission cannot be flown (too heavy to climb on the program, for instance) is
 * still a result: its OWE, criteria and 2.5 g shape, take-off mass, feasible 0, the mission's message in
 * mission_error.txt, NaN in the mission's fields and an empty profile.csv; any other failure writes
 * nothing.
 * scheme, steps: the mission's; load_cases: comma-separated ids of the load cases to check (NULL: all);
 * reserve > 0: the minimum landing fuel instead of the case's. out NULL: nothing written; d_out (may be
 * NULL): the row, with the grid's T_est in *t_grid (may be NULL).
 * Returns 0, or -1 with err. */
int mst_study_design_run(const char *case_dir, const char *fmu_dir, const char *design, const char *label,
                         const char *load_cases, mst_mission_scheme scheme, int steps, int own_profile, int verbose,
                         double reserve, const char *out, mst_study_design *d_out, double *t_grid, char *err,
                         size_t err_len);

/* The study's mission grid and reserve: the mission-time estimate T_est of the case's initial design on its
 * reference program (h = T_est / N for every mission of the study: study-design computes the same value
 * itself and the optimisations get it with --mission-t-est), and that design's landing fuel on the
 * fixed profile flown on this grid, by the very computation of the study's "design initial" row
 * (mst_study_design_run), as the study's reserve: the case's reserve is the initial design's landing fuel
 * on its own default grid (A320.md, `aerocosim reserve`), and on another grid the same definition gives a
 * few kg more or less (5.7 kg at Euler 50 for the a320 case), which the initial design would then miss.
 * 0, or -1 with err. */
int mst_study_grid(const mst_study_opts *o, double *t_est, double *reserve, char *err, size_t err_len);

/* Reads design.csv and stations.csv of a folder written by mst_study_design_run. 0, or -1 with err. */
int mst_study_design_read(const char *dir, mst_study_design *d, char *err, size_t err_len);

/* Reads profile.csv: n points (malloc'd arrays, caller frees). 0, or -1 with err. */
int mst_study_profile_read(const char *dir, double **distance, double **altitude, size_t *n, char *err,
                           size_t err_len);

#endif
