/* mst_study_profile.h: the study's optimised profiles: for the initial and every optimised design, a
 * profile optimisation (`optimise --objective profile --design <the design>`: the 12 mission variables,
 * the structure fixed, trip fuel objective, the mission rows) and its flight (`study-design --own-profile`
 * on the optimiser's design.json: the same analysis as the fixed-profile row, on the design's profile).
 *
 * Tasks (folders in DIR.work/): prof-<label>/ (the optimisation; checkpoint in prof-<label>.work/, resumed)
 * and oprof-<label>/ (the flight). The initial design's profile optimisation needs nothing; an optimised
 * design's needs the design's optimisation ("optimise <label>"); a flight needs its profile optimisation.
 * The optimisation flies the study's scheme and steps (heun and simpson without split steps, its fixed grid)
 * and keeps its best feasible iterate (opt_ipopt.h keep_best): the reference program is feasible, so the
 * optimised profile's trip fuel on the optimiser's grid never exceeds the fixed profile's.
 */
#ifndef MST_STUDY_PROFILE_H
#define MST_STUDY_PROFILE_H

#include "mst_study_opts.h"
#include "mst_study_run.h"

/* Adds the profile tasks of the initial design and of every objective's design to p (after the
 * objectives' "optimise <objective>" tasks). 0, or -1 when the plan is full (or an optimisation missing). */
int mst_study_plan_profiles(mst_study_plan *p, const mst_study_opts *o, const char *const *obj, int n_obj,
                            const char *work);

#endif
