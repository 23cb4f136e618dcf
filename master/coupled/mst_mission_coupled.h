/* mst_mission_coupled.h: the fully coupled mission's glue: a case's Mission unit set up from mission.json
 * with the structure's mass in its operating empty mass, and the trimmed aeroelastic point (mst_point.h)
 * as the mission's aerodynamic analysis (an mst_mission_aero_fn).
 *
 * Masses (A320.md): OEM = m_owe_ref + 2 (m_wing_half - m_wing_half_ref): the initial design's OWE moves by
 * twice the half-wing change (Trim's parameters m_owe_ref, m_wing_half_ref; Structure's output mass of the
 * current design); initial fuel = take-off mass - payload - OEM (mission.json start.tow_kg: the
 * payload-range corner); with start.fuel_kg (the fixed initial fuel of the reference profile, A320.md) every
 * design takes off with that fuel instead, and its take-off mass OEM + payload + fuel is reported against
 * tow_kg (MTOW) for the caller to constrain (a heavier wing exceeds it; the mission is still flown). The
 * initial fuel must lie in (reserve, tank capacity]; start.min_landing_fuel_kg sets Mission's m_reserve.
 * Point inputs from Mission's outputs: Mach, altitude, flight path angle, acceleration, load factor, fuel
 * on board; payload from the program; thrust: Mission's engine thrust T, which Trim takes along the engine
 * axis. Thrust direction: Mission's point-mass model puts T along the path; the analysis returns, besides
 * the trimmed drag D, the axial loss T (1 - cos(alpha + tilt)) (mst_mission_aero.thrust_loss), so Mission's
 * drag input is D + T (1 - cos(alpha + tilt)) and its along-path balance is Trim's engine-axis balance
 * T cos(alpha + tilt) = D + m g sin gamma + m a (Trim's thrust_required equals Mission's thrust at every
 * point: coupled.mission.coupled); the normal component T sin(alpha + tilt) is in Trim's lift balance. The
 * loss is about 0.1 % of the thrust in cruise (alpha + tilt about 2.5 deg) and 0.3 % in the climbs.
 */
#ifndef MST_MISSION_COUPLED_H
#define MST_MISSION_COUPLED_H

#include <stddef.h>

#include "mst_mission.h"
#include "mst_mission_program.h"
#include "mst_point.h"
#include "mst_system.h"

typedef struct mst_mission_coupled {
    mst_system *sys;         /* not owned */
    mst_fmu *mission;        /* the system's Mission unit (not owned) */
    mst_point_settings pset; /* from the case's settings */
    double payload;          /* kg */
    double m_wing_half, m_wing_half_ref, m_owe_ref; /* kg */
    double m_oem, m_fuel0;   /* kg, as set on the Mission unit */
    double m_takeoff;        /* kg, OEM + payload + initial fuel */
    double m_tow_limit;      /* kg, start.tow_kg (MTOW): m_takeoff <= m_tow_limit is the design's constraint */
    double tilt;             /* rad, Trim's engine-axis inclination (its parameter tilt) */
} mst_mission_coupled;

/* (Re)initialises the system's Mission unit for a fresh mission: fmi2Reset, the case's mission-role
 * parameters, the program of p, the drag input mode, then OEM and initial fuel as above. Call before every
 * mst_mission_run. Returns 0, or -1 with err. */
int mst_mission_coupled_prepare(mst_system *s, const mst_mission_program *p, mst_mission_coupled *mc, char *err,
                                size_t err_len);

/* The trimmed point's inputs at a mission point (as the analysis below takes them). */
void mst_mission_coupled_point_in(const mst_mission_coupled *mc, const mst_mission_point *p, mst_point_in *in);

/* The mst_mission_aero_fn: user is an mst_mission_coupled. One trimmed aeroelastic point. */
int mst_mission_coupled_aero(void *user, const mst_mission_point *p, mst_mission_aero *a, char *err, size_t err_len);

/* The scheme and step count of `aerocosim mission` and `aerocosim reserve` by default (the reserve is the
 * landing fuel of exactly the mission the mission command flies). */
#define MST_MISSION_DEFAULT_SCHEME MST_MISSION_SIMPSON
#define MST_MISSION_DEFAULT_STEPS 100

/* "euler", "heun" or "simpson". */
const char *mst_mission_scheme_name(mst_mission_scheme s);
/* The scheme of such a name: 0, or -1 if the name is none of them. */
int mst_mission_scheme_parse(const char *name, mst_mission_scheme *s);

/* One coupled mission from a fresh Mission unit: prepare, then mst_mission_run with scheme, n steps, the
 * mission-time estimate t_est (0: estimated) and, with show_progress, tenths of progress on stderr. */
int mst_mission_coupled_fly(mst_system *s, const mst_mission_program *prog, mst_mission_scheme scheme, int n,
                            double t_est, int show_progress, const mst_callbacks *cb, mst_mission_coupled *mc,
                            mst_mission_result *res, char *err, size_t err_len);

#endif
