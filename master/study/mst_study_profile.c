/* mst_study_profile.c: the profile optimisation and optimised-profile flight tasks of the study's plan. */
#include "mst_study_profile.h"

#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

/* The profile tasks of one design (label; design file, NULL for the initial design): its optimisation,
 * after the design's own optimisation dep (NULL for the initial design), and its flight after that. 0, or
 * -1 when the plan is full. */
static int plan_design(mst_study_plan *p, const mst_study_opts *o, const char *label, const char *design,
                       const mst_study_task *dep, const char *work)
{
    char out[4096], ck[4200], dj[4200], fly[4096], steps[32], iters[32], name[64];
    const char *scheme = mst_study_scheme_name(o->scheme);
    snprintf(steps, sizeof steps, "%d", o->steps);
    snprintf(iters, sizeof iters, "%d", o->max_iter);
    snprintf(out, sizeof out, "%s/prof-%s", work, label);
    snprintf(ck, sizeof ck, "%s.work/checkpoint.json", out);
    const char *a[24] = {"optimise", o->c.case_dir, "--objective", "profile", "--out", out, "--fmu-dir", o->c.fmu_dir,
                         "--mission-scheme", scheme, "--mission-steps", steps, "--mission-t-est", o->grid_t_est,
                         "--mission-reserve", o->grid_reserve};
    int n = 16;
    if (design)
        a[n++] = "--design", a[n++] = design;
    if (o->max_iter > 0)
        a[n++] = "--max-iter", a[n++] = iters;
    struct stat st;
    if (stat(ck, &st) == 0)
        a[n++] = "--resume"; /* a running optimisation continues from its checkpoint */
    snprintf(name, sizeof name, "profile %s", label);
    mst_study_task *t = mst_study_plan_add(p, name, dep, out, "design.json", n, a);
    if (!t)
        return -1;
    memcpy(t->checkpoint, ck, strlen(ck) < sizeof t->checkpoint ? strlen(ck) + 1 : 1);
    t->max_iter = o->max_iter > 0 ? o->max_iter : 200; /* the optimiser's default (opt_cmd.c) */
    t->cost = 2;                                       /* a mission at every evaluation: 2-6 minutes */
    snprintf(dj, sizeof dj, "%s/design.json", out);
    snprintf(fly, sizeof fly, "%s/oprof-%s", work, label);
    const char *f[] = {"study-design", o->c.case_dir, "--out", fly, "--label", label, "--design", dj, "--own-profile",
                       "--fmu-dir", o->c.fmu_dir, "--scheme", scheme, "--steps", steps, "--reserve", o->grid_reserve,
                       "--load-cases", o->load_cases};
    snprintf(name, sizeof name, "optimised profile %s", label);
    return mst_study_plan_add(p, name, t, fly, "design.csv", o->load_cases ? 19 : 17, f) ? 0 : -1;
}

int mst_study_plan_profiles(mst_study_plan *p, const mst_study_opts *o, const char *const *obj, int n_obj,
                            const char *work)
{
    char design[4200], name[64];
    if (plan_design(p, o, "initial", NULL, NULL, work))
        return -1;
    for (int i = 0; i < n_obj; ++i) {
        snprintf(design, sizeof design, "%s/opt-%s/design.json", work, obj[i]);
        snprintf(name, sizeof name, "optimise %s", obj[i]);
        const mst_study_task *opt = mst_study_plan_find(p, name);
        if (!opt || plan_design(p, o, obj[i], design, opt, work))
            return -1;
    }
    return 0;
}
