/* mst_mission_design.h: the study's 12 mission design variables on a segment program: their values, set
 * as a whole, and the bounds that keep the program flyable (each with its reason in mst_mission_design.c).
 *
 * The variables are those of the mission derivatives (mst_dms_design_name, mst_deriv_mission.h), in SI
 * units as the program holds them: initial fuel (kg), thrust settings of 2.4 .. 2.9 (fraction of T_max),
 * climb rate of the step climb 3.2 (m/s), end-of-climb level of 2.8 (m), fuel ratio that ends cruise 3.1
 * (-), step-climb height of 3.2 (m), second cruise length 3.3 (m). Setting the initial fuel makes it the
 * program's fixed take-off fuel (has_fuel0 = 1). The design file's "mission" section (mst_design.h) holds
 * them by name.
 */
#ifndef MST_MISSION_DESIGN_H
#define MST_MISSION_DESIGN_H

#include <stddef.h>

#include "mst_deriv_mission.h"
#include "mst_mission_program.h"

/* The A320's ceiling, 39,800 ft = 12,131.04 m: the highest-altitude row of the mission objectives and the
 * upper bounds of the climb variables. Source: Airbus A320 FCOM, Limitations (LIM, general): maximum operating altitude 39,800 ft, the highest at which the
 * cabin altitude can be held at 8,000 ft (public FCOM extracts; some operators' versions state 39,100 ft) */
#define MST_CEILING_M (39800.0 * 0.3048)

/* Values of program p (v[k] named mst_dms_design_name[k]). 0, or -1 with err naming the missing segment. */
int mst_mission_design_get(const mst_mission_program *p, double v[MST_DMS_N_DESIGN], char *err, size_t err_len);

/* Writes v into p (fuel0 with has_fuel0 = 1; c1, c2, end values of the segments). 0, or -1 with err. */
int mst_mission_design_set(mst_mission_program *p, const double v[MST_DMS_N_DESIGN], char *err, size_t err_len);

/* Bounds lo[k] <= v[k] <= up[k] that keep program p flyable (the initial fuel's depend on p's reserve,
 * payload and MTOW). */
void mst_mission_design_bounds(const mst_mission_program *p, double lo[MST_DMS_N_DESIGN], double up[MST_DMS_N_DESIGN]);

/* The reason of variable k's bounds (one sentence, for tables and messages). */
const char *mst_mission_design_bound_reason(int k);

#endif
