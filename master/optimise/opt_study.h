/* opt_study.h: the study's optimisation problems on a case: variables, bounds, scaling, constraints and their
 * declared sparsity, objective, evaluated through the coupled system and its total derivatives.
 *
 * Variables: Structure's design inputs x[0..n_x-1] (m, m^2), bounds = their declared min/max (minimum and
 * maximum gauges, cases/README.md), scaled by 1 / (initial value) so every scaled variable starts at 1.
 * With the study's trim formulation also alpha_i and delta_e_i of every load case (rad), bounded by the
 * case's validity limits (settings alpha_max_deg, delta_e_max_deg), scaled by 10 (0.1 rad = 1).
 *
 * Constraints, in this row order (scale 1: all are relative margins or relative residuals):
 *   1. the load cases' per-patch criteria (Structure's 152 von Mises, 114 panel and 114 stringer KS values
 *      per case) <= 0, as settings.constraints rows (opt_aggregate.h): every one (patches), a KS per patch
 *      over the load cases (patch-ks, the command's default), or a KS per case and kind (type-ks);
 *   2. one validity row per load case <= 0: a KS of its 60 station rotations against the case's
 *      rotation_max (mst_point refuses a state beyond it; stated so that Ipopt is stopped by a constraint,
 *      not by evaluation errors), its gradient from acs_deriv's state derivatives;
 *   3. study formulation: the trim residuals R_n / (m g), R_m / (m g c_ref) of each case = 0;
 *   4. the mission's rows (fuel, range), below.
 *   nested trim (default): each evaluation trims every load case (mst_point_trim); a criterion depends on
 *     every design variable (mass -> trim -> loads; stiffness -> deformation -> loads): dense rows;
 *   study: alpha_i, delta_e_i are variables; each case is an FSI solve at them (mst_point_residual); a row
 *     depends on the design and on the two trim variables of each load case among its members.
 * Objective owe: OWE = m_owe_ref + 2 (mass - m_wing_half_ref) (Trim's OWE model), kg, scaled by
 * 1 / (0.1 % of the initial OWE) (opt_study.c says why).
 * Sampled objectives (mst_deriv_samples.h): drag2 / drag6 minimise psi_D = sum D_i dt_i over 2 / 6 cruise
 * sample points, ld2 / ld6 maximise psi_LD = sum (L/D)_i dt_i, breguet maximises the Breguet range over 6
 * points; the sample states are those of the initial design's reference mission (the study's choice),
 * fixed, every point re-trimmed for each design. Scaled by 1 / (0.1 % of the start value).
 * Objective fuel: the trip fuel (kg) of the case's mission (mission.json) flown coupled, every design taking
 * off with the initial design's fuel (start.fuel_kg: a fixed profile compares wings, not missions), on the
 * fixed grid of the initial design (h = T_est / N: the derivative of a mission whose step count follows the
 * design would not exist); scaled by 1 / (0.1 % of the start value). Three more constraints, dense over x:
 * (reserve - landing fuel) / reserve <= 0 (start.min_landing_fuel_kg), (take-off mass - MTOW) / MTOW <= 0
 * (start.tow_kg), (highest altitude - ceiling) / ceiling <= 0 (A320 maximum operating altitude 39,800 ft,
 * MST_CEILING_M of mst_mission_design.h, from the FCOM limitations); relative margins, O(1) like the criteria. Values and gradients
 * from acs_deriv's mst_deriv_mission_coupled (the reverse sweep with the point adjoints).
 * Objective range: maximises the mission's range (m; minus it is minimised), with one more variable, the
 * second cruise's length (segment 3.3's end distance, m, the last variable; bounds 100-6,000 km, opt_study.c
 * says why; scaled by 1 / start value), the same fixed initial fuel, grid and three constraints (the reserve
 * row ends the cruise). No range >= reference row: the range is the objective.
 * Objective fuel+profile: the trip fuel over the structure and the 12 mission variables (initial fuel, six
 * thrust settings, step-climb rate, end-of-climb level, fuel ratio of cruise 3.1, step-climb height, cruise
 * 3.3 length; mst_mission_design.h: bounds that keep the program flyable, each with its reason), each
 * scaled by 1 / start value; the three mission rows plus (reference range - range) / reference range <= 0,
 * the reference range being the start's (the initial design on the reference program: without the row the
 * optimiser would carry less fuel and fly less far). Objective profile: the same mission variables and four
 * rows only, the structure held at the start design (--design), no load case (their criteria do not move
 * with the profile); the reference range is that design's own on the reference program, so the reference
 * program is a feasible start and the optimised profile never flies a shorter mission than it.
 * Analyses and derivatives: acs_deriv's mst_deriv_loads_nested / mst_deriv_loads_study (the dense station
 * interface Jacobian, direct method; checked against central differences by deriv.loads) and
 * mst_deriv_owe.
 * A load case that fails to converge is an evaluation error for Ipopt (it shortens the step).
 */
#ifndef OPT_STUDY_H
#define OPT_STUDY_H

#include <stddef.h>

#include "mst_case.h"
#include "mst_deriv_mission.h"
#include "mst_point.h"
#include "mst_system.h"
#include "opt_aggregate.h"
#include "opt_ipopt.h"

typedef enum { OPT_OBJ_OWE, OPT_OBJ_DRAG2, OPT_OBJ_DRAG6, OPT_OBJ_LD2, OPT_OBJ_LD6, OPT_OBJ_BREGUET, OPT_OBJ_FUEL,
               OPT_OBJ_RANGE, OPT_OBJ_FUEL_PROFILE, OPT_OBJ_PROFILE, OPT_OBJ_N } opt_objective;
typedef enum { OPT_TRIM_NESTED, OPT_TRIM_STUDY } opt_trim;

/* "owe", "drag2", ...: the objective's command-line name; parse returns -1 for an unknown name. */
const char *opt_objective_name(opt_objective o);
int opt_objective_parse(const char *name, opt_objective *o);

typedef struct opt_study_settings {
    opt_objective objective;
    opt_trim trim;
    const char *load_cases;   /* comma-separated ids to constrain ("LC01,LC05"), NULL for all */
    const char *samples_file; /* sampled objectives: the fixed sample states (JSON); loaded if it exists,
                                 else computed from the reference mission and saved there (NULL: not saved) */
    int mission_steps;        /* fuel, range: communication steps of the mission (0: 100) */
    int mission_scheme;       /* fuel, range: mst_mission_scheme (heun and simpson without split steps) */
    double mission_t_est;     /* s, > 0: the grid's mission-time estimate (h = t / steps); 0: the start design's */
    double mission_reserve;   /* kg, > 0: the minimum landing fuel instead of the case's start.min_landing_fuel_kg
                               * (a study on another grid than the reserve's: its own grid's); 0: the case's */
    opt_con_mode constraints; /* the load cases' criteria rows: patches, patch-ks, type-ks (opt_aggregate.h) */
    const mst_point_settings *point; /* point tolerances; NULL: the case's (tests of derivatives tighten them) */
    int verbose;
} opt_study_settings;

/* Mission constraint rows (fuel, range), after the load cases' rows; fuel+profile and profile add range >=
 * the reference range (the initial fuel moves). */
#define OPT_N_MISSION_CON 3
#define OPT_N_MISSION_CON_MAX 4

typedef struct opt_study opt_study;

/* Builds the problem on an open system (its Structure holds the starting design; the caller keeps s and
 * c alive and owns them). Trims every selected load case once at the start. NULL with err on failure
 * (an objective whose derivatives are not available says so). */
opt_study *opt_study_create(mst_system *s, const mst_case *c, const opt_study_settings *set, char *err,
                            size_t err_len);
void opt_study_free(opt_study **st);

/* The problem (valid while st lives) and its starting point (n values). */
const opt_problem *opt_study_problem(const opt_study *st);
const double *opt_study_x0(const opt_study *st);

/* Name of variable k ("x[12]", or "LC03.alpha" / "LC03.delta_e" in the study's formulation). */
const char *opt_study_var_name(const opt_study *st, int k);
/* Number of Structure design variables (the first n_x variables; 0 for profile). */
int opt_study_n_design(const opt_study *st);
/* Structure's design variables in all (266) and their values at x (for profile the start design's, fixed),
 * into xs (n_structure values). */
int opt_study_n_structure(const opt_study *st);
void opt_study_structure(const opt_study *st, const double *x, double *xs);
/* Mission variables (the last ones of x): 0, 1 (range: the cruise length), 12 (fuel+profile, profile). */
int opt_study_n_mission(const opt_study *st);
/* fuel+profile, profile: the 12 mission design variables at x (mst_dms_design_name order, SI), returns 1;
 * 0 for the other objectives (v untouched). */
int opt_study_mission_design(const opt_study *st, const double *x, double v[MST_DMS_N_DESIGN]);
/* Description of constraint j ("LC02 g_panel[3,1]"), into buf. */
void opt_study_constraint_name(const opt_study *st, int j, char *buf, size_t len);
/* OWE (kg) of design x (the first n_x variables). 0, or -1 if the structure refused x. */
int opt_study_owe(opt_study *st, const double *x, double *owe);
/* Trip fuel (kg) of the last mission flown at x (the first n_x variables) if it was flown there, else NAN. */
double opt_study_trip_fuel(const opt_study *st, const double *x);
/* The starting design's largest criteria or validity row (> 0: an infeasible start) and the row's name. */
double opt_study_initial_violation(const opt_study *st, char *name, size_t len);
/* The last evaluation's message (what failed), or "". */
const char *opt_study_error(const opt_study *st);

#endif
