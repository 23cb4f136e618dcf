/* mst_mission_out.h: the coupled mission's results written into one output folder, completely or not at all.
 *
 * Files: history.csv (time, distance, altitude, Mach, TAS, mass, fuel, drag, L/D, alpha, delta_e, thrust,
 * segment, SI with the unit in each column name; drag, L/D, alpha, delta_e empty on the end row),
 * segments.csv (id, time, distance, fuel per segment), samples_n<n>.csv (one per sample set),
 * summary.txt (trip fuel, block time, range, step count, analyses, Breguet per set; the convergence table
 * when given), convergence.csv and convergence_derivatives.csv (when given), profile.svg (altitude and Mach
 * against distance). The folder is an mst_result_dir (mst_result_dir.h): written completely or not at all,
 * never over a folder that is not an aerocosim result.
 */
#ifndef MST_MISSION_OUT_H
#define MST_MISSION_OUT_H

#include <stddef.h>
#include <stdio.h>

#include "mst_mission.h"
#include "mst_result_dir.h"
#include "mst_mission_samples.h"

typedef struct mst_mission_report {
    const mst_mission_result *res;
    const char *scheme;                  /* "euler" or "heun" */
    double seconds;                      /* wall time of the mission */
    int n_sets;
    int n[4];                            /* sample counts */
    const mst_mission_sample *samples[4];
    mst_mission_breguet breguet[4];
    const char *convergence_csv;         /* the table as CSV text, or NULL */
    const char *convergence_text;        /* the table for people, or NULL */
    const char *convergence_deriv_csv;   /* the derivatives' convergence table as CSV text, or NULL */
    double m_tow_limit;                  /* kg, take-off mass limit (MTOW, start.tow_kg); 0: not reported */
} mst_mission_report;

/* Writes every file into the result *out (begun by the caller, before the mission flies, so a refused
 * folder costs nothing) and commits it; on failure aborts it. *out is NULL afterwards in every case. */
int mst_mission_write(mst_result_dir **out, const mst_mission_report *r, char *err, size_t err_len);

/* The summary text (as in summary.txt) to a stream. */
void mst_mission_print_summary(FILE *out, const mst_mission_report *r);

#endif
