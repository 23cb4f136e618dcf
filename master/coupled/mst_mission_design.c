/* mst_mission_design.c: the 12 mission design variables read from and written into a program, and their
 * bounds with the reason of each (master/optimise/README.md tabulates them).
 */
#include "mst_mission_design.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "atm.h"

/* Usable fuel of the A320 tanks: 2 x 5,980 kg wing + 6,718 kg centre = 18,678 kg (A320.md "Fuel"). */
#define MMD_TANKS_KG 18678.0
/* The lowest end-of-climb level: FL290, one flight level above the ISA crossover of 300 kt CAS and M0.76
 * (27,994 ft: where segment 2.7 of the reference program ends), so that 2.8 still climbs. */
#define MMD_LEVEL_MIN_M (290.0 * 100.0 * ATM_FT)
/* The smallest step climb, 1,000 ft: the RVSM vertical separation minimum (ICAO Doc 9574), the smallest
 * altitude change that reaches another flight level. */
#define MMD_STEP_MIN_M (1000.0 * ATM_FT)

static const char *const mmd_reason[MST_DMS_N_DESIGN] = {
    "at least the reserve (the landing fuel is below the take-off fuel, so less could never land with the "
    "reserve); at most the tanks (18,678 kg, A320.md) and MTOW - payload (mission.json's own check)",
    "thrust settings 2.4-2.9: at most 1 (the thrust setting is a fraction of T_max, A320.md); at least 0.9 x "
    "the reference program's value (every climb segment still reaches its end at MTOW with all six at that "
    "bound: measured, master/optimise/README.md; below, the climb to FL328 runs out of excess thrust)",
    "", "", "", "", "",
    "at least 100 ft/min (Mission's unreachable-altitude criterion: slower, the step climb never ends); at most "
    "1,000 ft/min (the thrust it requires, D + m g w / V, stays below 0.75 T_max at FL350, M0.78, 70 t)",
    "at least FL290 (above the 300 kt / M0.76 crossover at FL280 where 2.7 ends, ISA); at most the ceiling minus "
    "the smallest step climb (39,800 - 1,000 ft), so the ceiling row can hold",
    "within mission.json's fuel-ratio range (0.5, its check) and 0.99 (cruise 3.1 burns at least 1 % of its "
    "start fuel: a ratio of 1 ends it at once, a segment of zero length)",
    "at least 1,000 ft (RVSM separation, ICAO Doc 9574: the smallest change to another level); at most the ceiling "
    "minus the lowest end-of-climb level (39,800 ft - FL290)",
    "at least 100 km (3.3 stays a cruise segment, longer than a climb segment's step); at most 6,000 km, beyond "
    "what the tanks fly at all (the reserve row ends the cruise, not the bound)",
};

const char *mst_mission_design_bound_reason(int k)
{
    if (k < 0 || k >= MST_DMS_N_DESIGN) return "";
    return k >= 2 && k <= 6 ? mmd_reason[1] : mmd_reason[k];
}

/* The program field behind P index q (mst_mission.h: MST_MISSION_P_FUEL0, MST_MISSION_P_SEG). */
static double *mmd_field(mst_mission_program *p, int q)
{
    if (q == MST_MISSION_P_FUEL0) return &p->fuel0;
    const int j = (q - 2) / 3, w = (q - 2) % 3;
    return w == 0 ? &p->c1[j] : w == 1 ? &p->c2[j] : &p->end_value[j];
}

/* The end events the variables assume (mst_mission_program.h): 2.8 at a level, 3.1 at a fuel ratio, 3.2
 * at a level change, 3.3 at a distance. 0, or -1 with err naming the segment. */
static int mmd_check_events(const mst_mission_program *p, char *err, size_t err_len)
{
    static const char *const id[4] = {"2.8", "3.1", "3.2", "3.3"};
    static const int event[4] = {1, 5, 2, 6};
    static const char *const key[4] = {"fl", "fuel_ratio", "delta_fl", "distance_km"};
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < p->n_seg; ++j)
            if (strcmp(p->id[j], id[k]) == 0 && p->event[j] != event[k]) {
                snprintf(err, err_len, "mission design variables: segment %s must end at \"%s\" (event %d, has %d)", id[k],
                         key[k], event[k], p->event[j]);
                return -1;
            }
    return 0;
}

int mst_mission_design_get(const mst_mission_program *p, double v[MST_DMS_N_DESIGN], char *err, size_t err_len)
{
    int idx[MST_DMS_N_DESIGN];
    if (mst_dms_design_index((const char (*)[16])p->id, p->n_seg, idx, err, err_len) || mmd_check_events(p, err, err_len))
        return -1;
    for (int k = 0; k < MST_DMS_N_DESIGN; ++k) v[k] = *mmd_field((mst_mission_program *)p, idx[k]);
    return 0;
}

int mst_mission_design_set(mst_mission_program *p, const double v[MST_DMS_N_DESIGN], char *err, size_t err_len)
{
    int idx[MST_DMS_N_DESIGN];
    if (mst_dms_design_index((const char (*)[16])p->id, p->n_seg, idx, err, err_len)) return -1;
    for (int k = 0; k < MST_DMS_N_DESIGN; ++k) *mmd_field(p, idx[k]) = v[k];
    p->has_fuel0 = 1;
    return 0;
}

void mst_mission_design_bounds(const mst_mission_program *p, double lo[MST_DMS_N_DESIGN], double up[MST_DMS_N_DESIGN])
{
    double v[MST_DMS_N_DESIGN];
    char e[256];
    if (mst_mission_design_get(p, v, e, sizeof e)) /* a program without the study's segments: no variable moves */
        for (int k = 0; k < MST_DMS_N_DESIGN; ++k) v[k] = NAN;
    lo[0] = p->has_min_landing_fuel ? p->min_landing_fuel : 0.0;
    up[0] = fmin(MMD_TANKS_KG, p->tow - p->payload);
    for (int k = 1; k <= 6; ++k) {
        lo[k] = 0.9 * v[k];
        up[k] = 1.0;
    }
    lo[7] = 100.0 * ATM_FT / 60.0;
    up[7] = 1000.0 * ATM_FT / 60.0;
    lo[8] = MMD_LEVEL_MIN_M;
    up[8] = MST_CEILING_M - MMD_STEP_MIN_M;
    lo[9] = 0.5;
    up[9] = 0.99;
    lo[10] = MMD_STEP_MIN_M;
    up[10] = MST_CEILING_M - MMD_LEVEL_MIN_M;
    lo[11] = 100e3;
    up[11] = 6000e3;
}
