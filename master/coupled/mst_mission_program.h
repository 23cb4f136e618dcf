/* mst_mission_program.h: a case's mission.json (segment program, start masses, sample points) read,
 * validated and applied to a Mission unit.
 *
 * Format (cases/a320/mission.json): "segments": [{"id": "2.4", "kind": ..., <constants>, "end": {<event>}}],
 * "start": {"payload_kg", "tow_kg", optional "fuel_kg", "min_landing_fuel_kg"}, "sample_points": {"n": [2, 6]};
 * keys starting with "_" are comments. Start masses (A320.md, Reference mission start): tow_kg is the
 * take-off mass limit (MTOW: the payload-range corner); fuel_kg, when present, is the fixed initial fuel
 * every design takes off with on this program (the initial design's tow - payload - OEM), otherwise each
 * design takes tow - payload - its OEM; min_landing_fuel_kg, when present, is the reserve (Mission's
 * m_reserve): by default the initial design's landing fuel on this program. `aerocosim reserve <case>`
 * (mst_cmd_reserve.c) computes both and rewrites the "start" object (mst_mission_program_write_start).
 * Units are named in the keys and converted once here: fl (flight level, 100 ft), delta_fl, cas_kt,
 * distance_km, time_s, climb_rate_m_s. Kinds map to Mission.fmu's seg[j].kind (fmus/mission/README.md):
 *   weight_fraction 1 (wf) | acceleration, deceleration 2 (climb_rate_m_s, thrust_setting)
 *   climb_cas, descent_cas 3 (cas_kt, thrust_setting) | climb_mach, descent_mach 4 (mach, thrust_setting)
 *   cruise 5 (climb_rate_m_s = 0, mach) | climb_rate_mach 6 (climb_rate_m_s, mach)
 * End events map to seg[j].event: fl 1, delta_fl 2, cas_kt 3, mach 4, fuel_ratio 5, distance_km 6, time_s 7.
 * Every error names the file, the segment and the value: "cases/a320/mission.json: segments[3] (2.6):
 * thrust_setting 1.4 must be in [0, 1]".
 */
#ifndef MST_MISSION_PROGRAM_H
#define MST_MISSION_PROGRAM_H

#include <stddef.h>

#include "mst_fmu.h"
#include "mst_mission.h"

#define MST_MISSION_MAX_SAMPLE_SETS 4

typedef struct mst_mission_program {
    int n_seg;
    char id[MST_MISSION_MAX_SEG][16];
    int kind[MST_MISSION_MAX_SEG], event[MST_MISSION_MAX_SEG];
    double c1[MST_MISSION_MAX_SEG], c2[MST_MISSION_MAX_SEG], end_value[MST_MISSION_MAX_SEG]; /* SI */
    double payload; /* kg */
    double tow;     /* kg, take-off mass limit (MTOW); initial fuel = tow - payload - OEM unless has_fuel0 */
    int has_fuel0;  /* 1: start.fuel_kg given, every design takes off with fuel0 */
    double fuel0;   /* kg, fixed initial fuel */
    int has_min_landing_fuel; /* 1: start.min_landing_fuel_kg given (sets Mission's m_reserve) */
    double min_landing_fuel;  /* kg, reserve: minimum landing fuel */
    int n_sample_sets;
    int n_samples[MST_MISSION_MAX_SAMPLE_SETS];
} mst_mission_program;

/* Reads and validates path. Returns 0, or -1 with err. */
int mst_mission_program_load(const char *path, mst_mission_program *p, char *err, size_t err_len);

/* reserve > 0: the minimum landing fuel (start.min_landing_fuel_kg) set to reserve kg; 0: unchanged.
 * Returns 0 (an int so that it chains after mst_mission_program_load). */
int mst_mission_program_set_reserve(mst_mission_program *p, double reserve);

/* Sets the program on a Mission unit that is instantiated and not yet initialised (parameters n_seg,
 * seg[j].id/kind/event, inputs seg[j].c1/c2/end_value, m_payload). Returns 0, or -1 with err. */
int mst_mission_program_apply(mst_fmu *mission, const mst_mission_program *p, char *err, size_t err_len);

/* Rewrites the "start" object of the mission file at path (everything else kept byte for byte) with
 * payload, tow, fuel0 and min_landing_fuel of p and a "_doc" string doc; written to a temporary file and
 * renamed (complete or not at all). Returns 0, or -1 with err. */
int mst_mission_program_write_start(const char *path, const mst_mission_program *p, const char *doc, char *err,
                                    size_t err_len);

#endif
