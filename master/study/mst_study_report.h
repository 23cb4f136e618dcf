/* mst_study_report.h: the study's result folder assembled from its tasks' results: fixed_profile.csv/.md
 * (objective, OWE, change of OWE, trip fuel, change of trip fuel, take-off mass, landing fuel, largest
 * criterion, feasible; sorted by trip fuel), accuracy.csv (the mission's convergence ladder of trip fuel and
 * its gradients, `mission --convergence`'s convergence_derivatives.csv) and accuracy_trip_fuel.csv, the
 * payload-range of the initial and the fuel design (CSV each, one SVG), profiles.svg (the designs'
 * flown profiles), optimised_profile.csv/.md and optimised_profiles.svg (each design on its own optimised
 * profile, mst_study_profile.h; same columns, changes against the initial design on the fixed profile), span_2g5.svg (deflection and twist along the span under 2.5 g for every design), the
 * optimisations' own design.json, history.csv and thickness maps, and report.html (self-contained: the
 * tables, every figure inline, what was run, the times, the software version). Complete or not at all.
 */
#ifndef MST_STUDY_REPORT_H
#define MST_STUDY_REPORT_H

#include <stddef.h>

#include "mst_study_run.h"

typedef struct mst_study_report_in {
    const char *case_dir;
    const char *out;            /* the result folder */
    const char *work;           /* the tasks' folders */
    const char *const *obj;     /* objectives in the order asked */
    int n_obj;
    const mst_study_plan *plan; /* what was run (names, command lines, statuses, times) */
    double seconds;             /* s, wall time of this run */
    int ranks, jobs;
    const char *command_line;   /* the study's own command line */
    int profiles;               /* 1: the profile optimisations ran (optimised_profile.*, optimised_profiles.svg) */
} mst_study_report_in;

/* Writes the folder. Returns 0, or -1 with err. */
int mst_study_report_write(const mst_study_report_in *in, char *err, size_t err_len);

#endif
